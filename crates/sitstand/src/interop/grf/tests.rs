use super::*;

fn table(labels: &[&str], rows: &[Vec<f64>]) -> (StoTable, Layout) {
    let mut t = StoTable::new(
        "grf",
        Some(false),
        labels.iter().map(|s| s.to_string()).collect(),
    );
    for (i, r) in rows.iter().enumerate() {
        t.push_row(i as f64 * 0.01, r);
    }
    (
        t,
        Layout {
            endheader_line: 5,
            labels_line: 6,
            first_row_line: 7,
        },
    )
}

/// Labels `{prefix}_{vx,vy,vz,px,py,pz}` for each prefix, and a row per load
/// `(fx, fy, px, pz)` of each plate (py = 0, fz = 0).
fn plates(prefixes: &[&str], loads: &[[f64; 4]]) -> (Vec<String>, Vec<f64>) {
    let mut labels = Vec::new();
    let mut row = Vec::new();
    for (p, [fx, fy, px, pz]) in prefixes.iter().zip(loads) {
        for s in ["vx", "vy", "vz", "px", "py", "pz"] {
            labels.push(format!("{p}_{s}"));
        }
        row.extend([*fx, *fy, 0.0, *px, 0.0, *pz]);
    }
    (labels, row)
}

fn read(labels: &[String], rows: &[Vec<f64>]) -> Result<GroundReactions, GrfError> {
    let l: Vec<&str> = labels.iter().map(String::as_str).collect();
    let (t, layout) = table(&l, rows);
    ground_reactions(&t, &layout)
}

#[test]
fn opensim_classic_names_and_torques() {
    let labels = [
        "ground_force_vx",
        "ground_force_vy",
        "ground_force_vz",
        "ground_force_px",
        "ground_force_py",
        "ground_force_pz",
        "1_ground_force_vx",
        "1_ground_force_vy",
        "1_ground_force_vz",
        "1_ground_force_px",
        "1_ground_force_py",
        "1_ground_force_pz",
        "ground_torque_x",
        "ground_torque_y",
        "ground_torque_z",
        "1_ground_torque_x",
        "1_ground_torque_y",
        "1_ground_torque_z",
    ];
    let row = vec![
        10.0, 300.0, 0.0, 0.1, 0.0, -0.1, -5.0, 320.0, 0.0, 0.12, 0.0, 0.09, 0.0, 0.0, 2.0, 0.0,
        0.0, -1.0,
    ];
    let (t, l) = table(&labels, &[row.clone(), row]);
    let g = ground_reactions(&t, &l).unwrap();
    let p: Vec<&str> = g.plates.iter().map(|p| p.prefix.as_str()).collect();
    assert_eq!(p, ["ground_force", "1_ground_force"]);
    assert!(g.plates.iter().all(|p| p.label.is_none() && !p.empty));
    // M = p_x F_y − p_y F_x + T_z.
    assert!((g.plates[0].moment_z_nm[0] - (0.1 * 300.0 + 2.0)).abs() < 1e-12);
    assert!((g.plates[1].moment_z_nm[0] - (0.12 * 320.0 - 1.0)).abs() < 1e-12);
    assert_eq!(g.plates[1].centre_of_pressure_m, Some([0.12, 0.0]));
    assert_eq!(g.plates[1].centre_of_pressure_z_m, Some(0.09));
}

#[test]
fn addbiomechanics_names_say_the_side() {
    let labels = [
        "ground_force_calcn_r_vx",
        "ground_force_calcn_r_vy",
        "ground_force_calcn_r_px",
        "ground_force_calcn_r_py",
        "ground_force_calcn_r_mz",
        "ground_force_calcn_l_vx",
        "ground_force_calcn_l_vy",
        "ground_force_calcn_l_px",
        "ground_force_calcn_l_py",
    ];
    let (t, l) = table(
        &labels,
        &[vec![1.0, 100.0, 0.2, 0.0, 3.0, 2.0, 90.0, 0.1, 0.0]],
    );
    let g = ground_reactions(&t, &l).unwrap();
    assert_eq!(g.plates[0].label, Some(PlateLabel::Right));
    assert_eq!(g.plates[1].label, Some(PlateLabel::Left));
    assert!((g.plates[0].moment_z_nm[0] - (20.0 + 3.0)).abs() < 1e-12);
    // No _pz: no lateral position.
    assert_eq!(g.plates[0].centre_of_pressure_z_m, None);
}

#[test]
fn every_naming_style_is_recognised() {
    for (prefix, label) in [
        ("ground_force_1", None),
        ("1_ground_force", None),
        ("ground_force", None),
        ("R_ground_force", Some(PlateLabel::Right)),
        ("ground_force_r", Some(PlateLabel::Right)),
        ("ground_force_calcn_r", Some(PlateLabel::Right)),
        ("ground_force_right", Some(PlateLabel::Right)),
        ("L_ground_force", Some(PlateLabel::Left)),
        ("ground_force_calcn_l", Some(PlateLabel::Left)),
        ("pelvis_force", Some(PlateLabel::Seat)),
        ("chair_ground_force", Some(PlateLabel::Seat)),
        ("seat", Some(PlateLabel::Seat)),
        ("Bench_force", Some(PlateLabel::Seat)),
        ("stool_force", Some(PlateLabel::Seat)),
        // Two places in one name say nothing.
        ("chair_r_force", None),
        ("force_r_l", None),
    ] {
        let (labels, row) = plates(&[prefix], &[[1.0, 300.0, 0.1, 0.1]]);
        let g = read(&labels, &[row]).unwrap_or_else(|e| panic!("{prefix}: {e}"));
        assert_eq!(g.plates.len(), 1, "{prefix}");
        assert_eq!(g.plates[0].prefix, prefix);
        assert_eq!(g.plates[0].label, label, "{prefix}");
        assert_eq!(label_of(prefix), label, "{prefix}");
    }
    // Tokens only: "left" inside a word is not a side, nor "l" inside "pelvis_list".
    assert_eq!(label_of("leftover_force"), None);
    assert_eq!(label_of("ground_force_10"), None);
}

#[test]
fn flattened_c3d_tables_and_osimc3d_names_are_read() {
    // C3DFileAdapter's f1, m1, p1 flattened with the default suffixes _1 _2 _3 …
    let labels = [
        "f1_1", "f1_2", "f1_3", "m1_1", "m1_2", "m1_3", "p1_1", "p1_2", "p1_3", "f2_x", "f2_y",
        "f2_z", "p2_x", "p2_y", "p2_z",
    ];
    let row = vec![
        5.0, 400.0, 0.0, 0.0, 0.0, 1.5, 0.2, 0.0, 0.1, 0.0, 350.0, 0.0, 0.25, 0.0, -0.1,
    ];
    let (t, l) = table(&labels, &[row]);
    let g = ground_reactions(&t, &l).unwrap();
    let p: Vec<&str> = g.plates.iter().map(|p| p.prefix.as_str()).collect();
    assert_eq!(p, ["f1", "f2"]);
    assert!((g.plates[0].moment_z_nm[0] - (0.2 * 400.0 + 1.5)).abs() < 1e-12);
    assert_eq!(g.plates[1].centre_of_pressure_z_m, Some(-0.1));
    // … and osimC3D's renaming: ground_force_N_v*, ground_force_N_p*, ground_moment_N_m*.
    let labels = [
        "ground_force_1_vx",
        "ground_force_1_vy",
        "ground_force_1_px",
        "ground_force_1_py",
        "ground_moment_1_mx",
        "ground_moment_1_my",
        "ground_moment_1_mz",
    ];
    let (t, l) = table(&labels, &[vec![0.0, 500.0, 0.3, 0.0, 0.0, 0.0, -2.0]]);
    let g = ground_reactions(&t, &l).unwrap();
    assert_eq!(g.plates.len(), 1);
    assert!((g.plates[0].moment_z_nm[0] - (0.3 * 500.0 - 2.0)).abs() < 1e-12);
}

#[test]
fn regression_a_three_plate_file_with_an_empty_plate_is_read() {
    // The lab's file: plates numbered 1–3, plate 3 all zeros (sitstand refused "one or two").
    let (labels, row) = plates(
        &["ground_force_1", "ground_force_2", "ground_force_3"],
        &[
            [-3.0, 300.0, -0.28, -0.45],
            [-3.0, 310.0, -0.28, -0.76],
            [0.0; 4],
        ],
    );
    let g = read(&labels, &[row.clone(), row]).unwrap();
    assert_eq!(g.plates.len(), 3);
    assert_eq!(
        g.plates.iter().map(|p| p.empty).collect::<Vec<_>>(),
        [false, false, true]
    );
    assert_eq!(g.loaded().count(), 2);
    assert_eq!(g.plates[2].centre_of_pressure_m, None);
}

#[test]
fn empty_means_small_and_negligible_beside_the_largest() {
    let rows = |small: f64, large: f64| {
        let (labels, row) = plates(
            &["a", "b"],
            &[[0.0, large, 0.1, 0.1], [0.0, small, 0.1, -0.1]],
        );
        read(&labels, &[row]).unwrap()
    };
    // 15 N beside 400 N: below 20 N and below 5 % (20 N): empty.
    assert!(rows(15.0, 400.0).plates[1].empty);
    // 15 N beside 100 N: below 20 N but 15 % of the largest: a load.
    assert!(!rows(15.0, 100.0).plates[1].empty);
    // 25 N beside 1000 N: negligible, but above 20 N: a load.
    assert!(!rows(25.0, 1000.0).plates[1].empty);
    // No plate reaches 20 N: refused.
    let (labels, row) = plates(&["a", "b"], &[[0.0, 10.0, 0.1, 0.1], [0.0; 4]]);
    let e = read(&labels, &[row]).unwrap_err();
    assert!(matches!(e, GrfError::NoLoad { line: 6, .. }), "{e}");
    assert!(e.to_string().contains("no plate carries load"), "{e}");
}

#[test]
fn the_centre_of_pressure_is_the_median_over_the_loaded_rows() {
    // Loaded rows: F_y ≥ ¼ of the peak (400 N → 100 N); the unloaded row's point is noise.
    let (labels, _) = plates(&["p"], &[[0.0; 4]]);
    let rows = vec![
        vec![0.0, 400.0, 0.0, 0.10, 0.0, 0.2],
        vec![0.0, 300.0, 0.0, 0.12, 0.0, 0.2],
        vec![0.0, 200.0, 0.0, 0.50, 0.0, 0.2],
        vec![0.0, 5.0, 0.0, 9.0, 0.0, -5.0],
    ];
    let g = read(&labels, &rows).unwrap();
    assert_eq!(g.plates[0].loaded_rows, 3);
    assert_eq!(g.plates[0].centre_of_pressure_m, Some([0.12, 0.0]));
    assert_eq!(g.plates[0].centre_of_pressure_z_m, Some(0.2));
}

#[test]
fn bad_force_files_say_what_is_wrong() {
    let (t, l) = table(&["knee_angle_r"], &[vec![1.0]]);
    assert!(matches!(
        ground_reactions(&t, &l),
        Err(GrfError::NoPlates { line: 6, .. })
    ));
    let (t, l) = table(&["f_vx", "f_vy", "f_px"], &[vec![1.0, 2.0, 3.0]]);
    let e = ground_reactions(&t, &l).unwrap_err();
    assert!(e.to_string().contains("plate 'f'"), "{e}");
    assert!(e.to_string().contains("no point y"), "{e}");
    let (t, l) = table(
        &["f_vx", "f_vy", "f_px", "f_py"],
        &[vec![1.0, 200.0, 0.1, 0.0], vec![1.0, 200.0, 120.0, 0.0]],
    );
    let e = ground_reactions(&t, &l).unwrap_err();
    assert!(
        matches!(
            e,
            GrfError::Millimetres {
                line: 8,
                column: 4,
                ..
            }
        ),
        "{e}"
    );
    // Two spellings of one column.
    let (t, l) = table(
        &["f1_1", "f1_2", "p1_1", "p1_2", "f1_y"],
        &[vec![0.0, 300.0, 0.0, 0.0, 300.0]],
    );
    let e = ground_reactions(&t, &l).unwrap_err();
    assert!(matches!(e, GrfError::Duplicate { .. }), "{e}");
    assert!(e.to_string().contains("'f1_2' and 'f1_y'"), "{e}");
    // A load pushing down: Z-up, or the force on the plate.
    let (t, l) = table(
        &["f_vx", "f_vy", "f_px", "f_py"],
        &[vec![0.0, -500.0, 0.1, 0.0]],
    );
    let e = ground_reactions(&t, &l).unwrap_err();
    assert!(matches!(e, GrfError::NotUpward { .. }), "{e}");
    // A force in another unit (or not a force).
    let (t, l) = table(
        &["f_vx", "f_vy", "f_px", "f_py"],
        &[vec![0.0, 500.0, 0.1, 0.0], vec![0.0, 5e5, 0.1, 0.0]],
    );
    let e = ground_reactions(&t, &l).unwrap_err();
    assert!(
        matches!(
            e,
            GrfError::TooLarge {
                line: 8,
                column: 3,
                ..
            }
        ),
        "{e}"
    );
    // A torque alone is no plate.
    let (t, l) = table(&["ground_torque_x", "ground_torque_y"], &[vec![0.0, 0.0]]);
    assert!(matches!(
        ground_reactions(&t, &l),
        Err(GrfError::NoPlates { .. })
    ));
}

#[test]
fn any_number_of_plates() {
    let names: Vec<String> = (1..=6).map(|i| format!("ground_force_{i}")).collect();
    let n: Vec<&str> = names.iter().map(String::as_str).collect();
    let loads: Vec<[f64; 4]> = (0..6).map(|i| [0.0, 100.0 * i as f64, 0.1, 0.0]).collect();
    let (labels, row) = plates(&n, &loads);
    let g = read(&labels, &[row]).unwrap();
    assert_eq!(g.plates.len(), 6);
    assert!(g.plates[0].empty && g.plates[1..].iter().all(|p| !p.empty));
}
