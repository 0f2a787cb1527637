//! Numbers reported by Inai et al. 2018 (and the previous studies its Table 2 cites), for
//! comparison only: nothing in the simulation reads them.

/// A value reported by the paper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reported {
    /// Stable key (matches the summary field it is compared with).
    pub key: &'static str,
    pub label: &'static str,
    pub unit: &'static str,
    pub value: f64,
    /// SD, where the paper gives one.
    pub sd: Option<f64>,
    /// Where the paper states it.
    pub source: &'static str,
    /// Values of previous (mostly experimental) studies the paper compares with.
    pub previous: &'static [(f64, &'static str)],
}

const fn r(
    key: &'static str,
    label: &'static str,
    unit: &'static str,
    value: f64,
    source: &'static str,
) -> Reported {
    Reported {
        key,
        label,
        unit,
        value,
        sd: None,
        source,
        previous: &[],
    }
}

/// Counts and mean seat-off angles (Methods).
pub const POSTURES_GENERATED: Reported = r(
    "postures_generated",
    "Seat-off postures generated",
    "",
    2911.0,
    "Methods",
);
pub const MOVEMENTS_ADOPTED: Reported = r(
    "movements_adopted",
    "Movements adopted",
    "",
    718.0,
    "Methods",
);
pub const MOVEMENTS_NORMAL: Reported = r(
    "movements_normal",
    "Normal movements (hip 93 ± 8°)",
    "",
    110.0,
    "Methods",
);
pub const MEAN_SEAT_OFF_HIP: Reported = r(
    "mean_seat_off_angles_deg.hip",
    "Mean seat-off hip flexion",
    "deg",
    120.0,
    "Methods",
);
pub const MEAN_SEAT_OFF_KNEE: Reported = r(
    "mean_seat_off_angles_deg.knee",
    "Mean seat-off knee flexion",
    "deg",
    109.0,
    "Methods",
);
pub const MEAN_SEAT_OFF_ANKLE: Reported = r(
    "mean_seat_off_angles_deg.ankle",
    "Mean seat-off ankle dorsiflexion",
    "deg",
    35.0,
    "Methods",
);

/// Table 2, joint moments (static components, N·m/kg), with Yoshioka et al. 2007's values.
pub const MIN_PEAK_HIP_STATIC: Reported = Reported {
    previous: &[(0.24, "Yoshioka et al. 2007")],
    ..r(
        "table2_static.min_peak_hip_extension_nm_per_kg",
        "Minimum peak hip extension moment (static)",
        "N·m/kg",
        0.24,
        "Table 2",
    )
};
pub const MIN_PEAK_KNEE_STATIC: Reported = Reported {
    previous: &[(0.51, "Yoshioka et al. 2007")],
    ..r(
        "table2_static.min_peak_knee_extension_nm_per_kg",
        "Minimum peak knee extension moment (static)",
        "N·m/kg",
        0.47,
        "Table 2",
    )
};
pub const MIN_PEAK_ANKLE_STATIC: Reported = Reported {
    previous: &[(0.02, "Yoshioka et al. 2007")],
    ..r(
        "table2_static.min_peak_ankle_plantarflexion_nm_per_kg",
        "Minimum peak ankle plantarflexion moment (static)",
        "N·m/kg",
        -0.07,
        "Table 2",
    )
};
pub const MEAN_SUM_PEAK_HIP_KNEE_STATIC: Reported = Reported {
    previous: &[(1.53, "Yoshioka et al. 2007")],
    ..r(
        "table2_static.mean_sum_peak_hip_knee_nm_per_kg",
        "Sum of peak hip and knee moments, all movements (static)",
        "N·m/kg",
        1.51,
        "Table 2",
    )
};
/// Table 2, normal movements, full dynamics.
pub const NORMAL_PEAK_HIP_MOMENT: Reported = Reported {
    sd: Some(0.10),
    previous: &[
        (0.71, "Inai et al. 2018a (0.16)"),
        (0.62, "Doorenbosch et al. 1994 (0.12)"),
    ],
    ..r(
        "normal_peak_hip_extension_moment_nm_per_kg",
        "Peak hip extension moment, normal movements",
        "N·m/kg",
        0.52,
        "Table 2",
    )
};

/// Table 2, mean peak muscle forces (N/kg): all movements, with Yoshioka et al. 2012.
pub const ALL_GLUTEUS_MAXIMUS: Reported = Reported {
    previous: &[(5.6, "Yoshioka et al. 2012")],
    ..r(
        "mean_peak_muscle_force_n_per_kg.all.gluteus_maximus",
        "Gluteus maximus, all movements",
        "N/kg",
        19.0,
        "Table 2",
    )
};
pub const ALL_HAMSTRINGS: Reported = Reported {
    previous: &[(7.8, "Yoshioka et al. 2012")],
    ..r(
        "mean_peak_muscle_force_n_per_kg.all.hamstrings",
        "Hamstrings, all movements",
        "N/kg",
        25.8,
        "Table 2",
    )
};
pub const ALL_QUADRICEPS: Reported = Reported {
    previous: &[(36.5, "Yoshioka et al. 2012")],
    ..r(
        "mean_peak_muscle_force_n_per_kg.all.quadriceps",
        "Quadriceps (vastus + rectus femoris), all movements",
        "N/kg",
        37.6,
        "Table 2",
    )
};
pub const ALL_EXTENSOR_SUM: Reported = Reported {
    previous: &[(44.7, "Yoshioka et al. 2012")],
    ..r(
        "mean_peak_muscle_force_n_per_kg.all.extensor_sum",
        "Sum of hip and knee extensor peaks, all movements",
        "N/kg",
        82.4,
        "Table 2",
    )
};
/// Table 2, mean peak muscle forces (N/kg): normal movements.
pub const NORMAL_GLUTEUS_MAXIMUS: Reported = r(
    "mean_peak_muscle_force_n_per_kg.normal.gluteus_maximus",
    "Gluteus maximus, normal movements",
    "N/kg",
    16.9,
    "Table 2",
);
pub const NORMAL_HAMSTRINGS: Reported = r(
    "mean_peak_muscle_force_n_per_kg.normal.hamstrings",
    "Hamstrings, normal movements",
    "N/kg",
    7.0,
    "Table 2",
);
pub const NORMAL_QUADRICEPS: Reported = r(
    "mean_peak_muscle_force_n_per_kg.normal.quadriceps",
    "Quadriceps, normal movements",
    "N/kg",
    32.4,
    "Table 2",
);
pub const NORMAL_EXTENSOR_SUM: Reported = r(
    "mean_peak_muscle_force_n_per_kg.normal.extensor_sum",
    "Sum of hip and knee extensor peaks, normal movements",
    "N/kg",
    56.3,
    "Table 2",
);
/// Table 2, mean peak hip joint contact force of the normal movements (N/kg), with the in-vivo
/// measurements the paper cites.
pub const NORMAL_PEAK_HJCF: Reported = Reported {
    previous: &[
        (19.2, "Bergmann et al. 2001, in vivo, 0.5 m seat"),
        (21.3, "Bergmann et al. 2016, in vivo, 0.45 m seat"),
        (19.6, "Stansfield et al. 2003, in vivo"),
    ],
    ..r(
        "normal_peak_hjcf_n_per_kg",
        "Mean peak hip joint contact force, normal movements",
        "N/kg",
        26.3,
        "Table 2",
    )
};

/// Sensitivity analysis (Results): solutions and optimal solutions per objective.
pub const SENSITIVITY_SOLUTIONS: f64 = 7180.0;
pub const SENSITIVITY_OPTIMAL_J1: f64 = 6617.0;
pub const SENSITIVITY_OPTIMAL_J2: f64 = 5850.0;

/// Moment arms of Table 1 (m, sitstand's signs: positive = extension / plantarflexion),
/// `[muscle][joint]` in [`crate::muscle_id::Muscle::ALL`] × [`crate::joint::Joint::ALL`] order.
pub const TABLE1_MOMENT_ARMS_M: [[f64; 3]; 8] = [
    [-0.022, 0.0, 0.0],
    [0.027, 0.0, 0.0],
    [0.0, 0.044, 0.0],
    [-0.014, 0.044, 0.0],
    [0.011, -0.028, 0.0],
    [0.0, 0.0, -0.043],
    [0.0, 0.0, 0.026],
    [0.0, -0.022, 0.031],
];
/// PCSA of Table 1 (Handsfield et al. 2014): mean and SD, cm².
pub const TABLE1_PCSA_CM2: [(f64, f64); 8] = [
    (28.9, 6.9),
    (46.8, 8.7),
    (157.4, 31.5),
    (34.8, 7.4),
    (73.0, 16.3),
    (15.8, 2.9),
    (124.1, 24.9),
    (73.1, 16.0),
];

/// Objective-independent rows of the comparison, in the order printed.
pub const MOVEMENT_ROWS: [Reported; 11] = [
    POSTURES_GENERATED,
    MOVEMENTS_ADOPTED,
    MOVEMENTS_NORMAL,
    MEAN_SEAT_OFF_HIP,
    MEAN_SEAT_OFF_KNEE,
    MEAN_SEAT_OFF_ANKLE,
    MIN_PEAK_HIP_STATIC,
    MIN_PEAK_KNEE_STATIC,
    MIN_PEAK_ANKLE_STATIC,
    MEAN_SUM_PEAK_HIP_KNEE_STATIC,
    NORMAL_PEAK_HIP_MOMENT,
];

/// Rows that depend on the objective (the paper does not say which objective Table 2 used).
pub const OBJECTIVE_ROWS: [Reported; 9] = [
    ALL_GLUTEUS_MAXIMUS,
    ALL_HAMSTRINGS,
    ALL_QUADRICEPS,
    ALL_EXTENSOR_SUM,
    NORMAL_GLUTEUS_MAXIMUS,
    NORMAL_HAMSTRINGS,
    NORMAL_QUADRICEPS,
    NORMAL_EXTENSOR_SUM,
    NORMAL_PEAK_HJCF,
];
