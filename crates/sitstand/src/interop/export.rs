//! The files of `sitstand export-opensim`: sitstand's model, one movement's coordinates and its
//! results, in OpenSim's formats.
//!
//! | file | content |
//! |---|---|
//! | `model.osim` | [`super::osim`]: two legs, each carrying half the HAT |
//! | `motion.mot` | the model's six coordinates (degrees) |
//! | `inverse_dynamics.sto` | `<coord>_moment` per coordinate (N·m, per leg, OpenSim signs) |
//! | `muscle_forces.sto` | static-optimisation force per muscle (N, right leg) |
//! | `hip_contact_force.sto` | Eq. 7 hip contact force (N, right leg; convention in the header) |
//! | `motion_gait10dof18musc.mot` | the movement in gait10dof18musc's coordinates ([`super::gait10dof18musc`]) |

use super::gait10dof18musc;
use super::mapping::{ExportCoordinate, EXPORT_COORDINATES, SIDES};
use super::osim::model_xml;
use super::sto::{StoTable, StoWriteError};
use crate::body::BodyModel;
use crate::csv_format::decimal;
use crate::muscle::Muscle;
use crate::output::OutputSet;
use crate::study::detail::MovementDetail;

/// gait10dof18musc's name of each sitstand muscle group (right leg), in [`Muscle::ALL`] order.
pub const GAIT10DOF18MUSC_MUSCLES: [&str; 8] = [
    "iliopsoas_r",
    "glut_max_r",
    "vasti_r",
    "rect_fem_r",
    "hamstrings_r",
    "tib_ant_r",
    "soleus_r",
    "gastroc_r",
];

/// Labels of `hip_contact_force.sto`.
pub const HIP_CONTACT_LABELS: [&str; 4] = [
    "hip_r_on_femur_r_in_ground_fx",
    "hip_r_on_femur_r_in_ground_fy",
    "hip_r_on_femur_r_in_ground_fz",
    "hip_r_contact_force_magnitude",
];

/// The model's coordinate names, right side then left, in [`super::mapping::EXPORT_COORDINATES`]
/// order.
pub fn coordinate_names() -> Vec<String> {
    SIDES
        .iter()
        .flat_map(|s| EXPORT_COORDINATES.iter().map(move |c| c.name(s)))
        .collect()
}

/// Every export file of `detail` (a movement of `body`); `description` (one line, no '=')
/// identifies the movement in each file's header.
pub fn opensim_files(
    body: &BodyModel,
    detail: &MovementDetail,
    description: &str,
) -> Result<OutputSet, StoWriteError> {
    let mut files = OutputSet::new();
    files.add("model.osim", model_xml(body, description).into_bytes());
    files.add(
        "motion.mot",
        motion_table(detail, description)
            .to_sto_string()?
            .into_bytes(),
    );
    files.add(
        "inverse_dynamics.sto",
        inverse_dynamics_table(detail, description)
            .to_sto_string()?
            .into_bytes(),
    );
    files.add(
        "muscle_forces.sto",
        muscle_forces_table(detail, description)
            .to_sto_string()?
            .into_bytes(),
    );
    files.add(
        "hip_contact_force.sto",
        hip_contact_table(detail, description)
            .to_sto_string()?
            .into_bytes(),
    );
    files.add(
        "motion_gait10dof18musc.mot",
        gait10dof18musc_table(detail, description)
            .to_sto_string()?
            .into_bytes(),
    );
    Ok(files)
}

/// `motion.mot`: the exported model's coordinates in degrees, both legs alike.
pub fn motion_table(detail: &MovementDetail, description: &str) -> StoTable {
    let mut t = StoTable::new("Coordinates", Some(true), coordinate_names());
    t.comments = vec![
        format!("sitstand movement: {description}"),
        "Coordinates of the sitstand model (model.osim), degrees: hip_flexion (flexion +), knee_angle (knee flexion -), ankle_angle (dorsiflexion +); both legs alike".into(),
    ];
    push_both_legs(&mut t, detail, |c, f| c.value(&f.angles_rad).to_degrees());
    t
}

/// `inverse_dynamics.sto`: sitstand's per-leg moments as OpenSim's generalized forces.
pub fn inverse_dynamics_table(detail: &MovementDetail, description: &str) -> StoTable {
    let labels = coordinate_names()
        .into_iter()
        .map(|c| format!("{c}_moment"))
        .collect();
    let mut t = StoTable::new("Inverse Dynamics Generalized Forces", Some(false), labels);
    t.comments = vec![
        format!("sitstand inverse dynamics, per leg (each leg carries half the HAT): {description}"),
        "Units N m. OpenSim signs (generalized force along each coordinate of model.osim): hip_flexion_moment is minus the hip extension moment, knee_angle_moment is the knee extension moment, ankle_angle_moment is minus the ankle plantarflexion moment; both legs alike".into(),
    ];
    push_both_legs(&mut t, detail, |c, f| c.generalized_force(&f.moments_nm));
    t
}

/// One row per frame: `value(coordinate, frame)` for every exported coordinate, the same for
/// both legs (the model's column order: each side's coordinates in turn).
fn push_both_legs(
    t: &mut StoTable,
    detail: &MovementDetail,
    value: impl Fn(&ExportCoordinate, &crate::study::detail::FrameDetail) -> f64,
) {
    for f in &detail.frames {
        let row: Vec<f64> = SIDES
            .iter()
            .flat_map(|_| EXPORT_COORDINATES.iter().map(|c| value(c, f)))
            .collect();
        t.push_row(decimal(f.time_s), &row);
    }
}

fn feasibility_comment(detail: &MovementDetail) -> String {
    let bad: Vec<&crate::study::detail::FrameDetail> =
        detail.frames.iter().filter(|f| !f.feasible()).collect();
    match bad.first() {
        None => "Every frame solved to optimality".into(),
        Some(first) => format!(
            "{} of {} frames have no optimal solution (first at t {} s); their forces are the closest the muscles can come",
            bad.len(),
            detail.frames.len(),
            first.time_s
        ),
    }
}

/// `muscle_forces.sto`: static-optimisation contractile-element forces, right leg.
pub fn muscle_forces_table(detail: &MovementDetail, description: &str) -> StoTable {
    let labels = GAIT10DOF18MUSC_MUSCLES.map(String::from).to_vec();
    let mut t = StoTable::new("Static Optimization forces", Some(false), labels);
    t.comments = vec![
        format!(
            "sitstand static optimisation, objective {} ({}), right leg: {description}",
            detail.objective.symbol(),
            detail.objective.key()
        ),
        format!(
            "Units N. Columns are sitstand's muscle groups under gait10dof18musc's names: {}",
            Muscle::ALL
                .iter()
                .zip(GAIT10DOF18MUSC_MUSCLES)
                .map(|(m, n)| format!("{n} is {}", m.key()))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        feasibility_comment(detail),
    ];
    for f in &detail.frames {
        t.push_row(decimal(f.time_s), &f.forces_n);
    }
    t
}

/// `hip_contact_force.sto`: the Eq. 7 contact force on the femoral head, right leg.
pub fn hip_contact_table(detail: &MovementDetail, description: &str) -> StoTable {
    let labels = HIP_CONTACT_LABELS.map(String::from).to_vec();
    let mut t = StoTable::new("Hip joint contact force", Some(false), labels);
    t.comments = vec![
        format!("sitstand hip joint contact force (Inai et al. 2018, Eq. 7), right leg, objective {}: {description}", detail.objective.symbol()),
        "Convention: force of the pelvis (acetabulum) on the femoral head, in the ground frame (X forward, Y up, Z right), N; it is minus the femoral head's force on the pelvis, which is sitstand's hip_contact_force_x_n and hip_contact_force_y_n (frames.csv): the hip joint force from inverse dynamics (thigh on HAT) minus the pulls of iliopsoas, gluteus maximus, rectus femoris and hamstrings on the pelvis along their lines of action (muscles.json)".into(),
        "hip_r_contact_force_magnitude is the paper's HJCF, the norm of the vector; this is not OpenSim's JointReaction analysis".into(),
        feasibility_comment(detail),
    ];
    for f in &detail.frames {
        t.push_row(
            decimal(f.time_s),
            &[-f.hjcf_n[0], -f.hjcf_n[1], 0.0, f.hjcf_magnitude_n],
        );
    }
    t
}

/// `motion_gait10dof18musc.mot`: the movement on OpenSim's gait10dof18musc model.
pub fn gait10dof18musc_table(detail: &MovementDetail, description: &str) -> StoTable {
    let labels = gait10dof18musc::LABELS.map(String::from).to_vec();
    let mut t = StoTable::new("Coordinates", Some(true), labels);
    t.comments = vec![
        format!("sitstand movement on OpenSim's gait10dof18musc model: {description}"),
        "Rotations in degrees, pelvis_tx and pelvis_ty in m. The HAT is one segment, so lumbar_extension is 0 and pelvis_tilt is minus the trunk lean; the pelvis is placed so that both tali stay where they are in the model's default standing pose (pelvis_ty 0.95 m)".into(),
    ];
    for f in &detail.frames {
        let c = gait10dof18musc::coordinates(&f.angles_rad);
        let row: Vec<f64> = c
            .iter()
            .zip(gait10dof18musc::ROTATIONAL)
            .map(|(&v, rot)| if rot { v.to_degrees() } else { v })
            .collect();
        t.push_row(decimal(f.time_s), &row);
    }
    t
}
