use super::*;
use crate::interop::grf::label_of;

const N: usize = 10;

fn plate(prefix: &str, x: f64, z: Option<f64>, fy: f64) -> Plate {
    Plate {
        prefix: prefix.into(),
        label: label_of(prefix),
        force_x_n: vec![0.0; N],
        force_y_n: vec![fy; N],
        moment_z_nm: vec![x * fy; N],
        peak_force_n: fy,
        empty: fy == 0.0,
        loaded_rows: if fy > 0.0 { N } else { 0 },
        centre_of_pressure_m: (fy > 0.0).then_some([x, 0.0]),
        centre_of_pressure_z_m: if fy > 0.0 { z } else { None },
    }
}

fn grf(plates: Vec<Plate>) -> GroundReactions {
    GroundReactions {
        time_s: (0..N).map(|i| i as f64 * 0.01).collect(),
        plates,
    }
}

/// Ankles at x = 0, hips 0.40 m behind them, pelvis at z = −0.6 (when given); the foot from
/// 0.05 m behind the ankle to 0.20 m ahead.
fn place(pelvis_z: bool) -> Placement {
    Placement {
        ankles_x_m: vec![(Side::Right, vec![0.0; N]), (Side::Left, vec![0.0; N])],
        hip_x_m: vec![-0.40; N],
        pelvis_z_m: pelvis_z.then(|| vec![-0.6; N]),
        heel_x_m: -0.05,
        toe_x_m: 0.20,
    }
}

fn run(
    plates: Vec<Plate>,
    pelvis_z: bool,
    given: &[PlateChoice],
) -> Result<Vec<PlateAssignment>, PlateError> {
    let g = grf(plates);
    let fy: Vec<Vec<f64>> = g.plates.iter().map(|p| p.force_y_n.clone()).collect();
    assign(&g, &fy, &place(pelvis_z), given)
}

fn sides(a: &[PlateAssignment]) -> Vec<PlateRole> {
    a.iter().map(|p| p.side).collect()
}

#[test]
fn numbered_feet_plates_go_by_the_pelvis_and_the_empty_one_is_ignored() {
    // The lab's layout: plate 1 at z −0.45 (right of the pelvis at −0.6), plate 2 at −0.76.
    let a = run(
        vec![
            plate("ground_force_1", 0.02, Some(-0.45), 300.0),
            plate("ground_force_2", 0.03, Some(-0.76), 310.0),
            plate("ground_force_3", 0.0, Some(0.0), 0.0),
        ],
        true,
        &[],
    )
    .unwrap();
    assert_eq!(
        sides(&a),
        [PlateRole::Right, PlateRole::Left, PlateRole::Ignored]
    );
    assert_eq!(a[0].rule, PlateRule::Position);
    assert_eq!(a[2].rule, PlateRule::Empty);
    assert!(
        a[0].reason.contains("0.02 m ahead of the right ankle")
            && a[0].reason.contains("0.15 m right of the pelvis"),
        "{}",
        a[0].reason
    );
    assert!(a[2].reason.contains("below 20 N"), "{}", a[2].reason);
}

#[test]
fn without_pelvis_tz_the_plates_relative_z_decides() {
    let a = run(
        vec![
            plate("a", 0.0, Some(-0.1), 300.0),
            plate("b", 0.0, Some(0.1), 300.0),
        ],
        false,
        &[],
    )
    .unwrap();
    assert_eq!(sides(&a), [PlateRole::Left, PlateRole::Right]);
    assert!(a[1].reason.contains("midline"), "{}", a[1].reason);
    // Two plates at one z, no pelvis: both under both feet (summed, each leg half).
    let a = run(
        vec![
            plate("heels", -0.02, Some(0.0), 300.0),
            plate("toes", 0.15, Some(0.0), 300.0),
        ],
        false,
        &[],
    )
    .unwrap();
    assert_eq!(sides(&a), [PlateRole::Both, PlateRole::Both]);
    // No z at all: one plate is under both feet; two cannot be told apart.
    let a = run(vec![plate("f", 0.05, None, 600.0)], false, &[]).unwrap();
    assert_eq!(sides(&a), [PlateRole::Both]);
    let e = run(
        vec![plate("a", 0.05, None, 300.0), plate("b", 0.05, None, 300.0)],
        false,
        &[],
    )
    .unwrap_err();
    assert!(matches!(e, PlateError::Undecided { .. }), "{e}");
    assert_eq!(e.prefix(), "a");
    // … unless their names say.
    let a = run(
        vec![
            plate("ground_force_r", 0.05, None, 300.0),
            plate("ground_force_l", 0.05, None, 300.0),
        ],
        false,
        &[],
    )
    .unwrap();
    assert_eq!(sides(&a), [PlateRole::Right, PlateRole::Left]);
    assert_eq!(a[0].rule, PlateRule::Named);
}

#[test]
fn regression_right_left_and_chair_plates_are_read() {
    // r/l feet plates and a chair plate under the pelvis (sitstand refused three plates).
    let a = run(
        vec![
            plate("ground_force_r", 0.05, Some(-0.45), 250.0),
            plate("ground_force_l", 0.05, Some(-0.75), 250.0),
            plate("chair_ground_force", -0.35, Some(-0.6), 400.0),
        ],
        true,
        &[],
    )
    .unwrap();
    assert_eq!(
        sides(&a),
        [PlateRole::Right, PlateRole::Left, PlateRole::Seat]
    );
    assert!(a[2].reason.contains("from the hips"), "{}", a[2].reason);
    // An unnamed plate there is the seat too, and so is pelvis_force.
    let a = run(
        vec![
            plate("1_ground_force", 0.05, Some(-0.45), 250.0),
            plate("2_ground_force", 0.05, Some(-0.75), 250.0),
            plate("pelvis_force", -0.45, Some(-0.6), 400.0),
            plate("3_ground_force", -0.42, Some(-0.6), 100.0),
        ],
        true,
        &[],
    )
    .unwrap();
    assert_eq!(
        sides(&a),
        [
            PlateRole::Right,
            PlateRole::Left,
            PlateRole::Seat,
            PlateRole::Seat
        ]
    );
}

#[test]
fn a_name_that_contradicts_the_position_is_an_error_naming_the_plate() {
    for (plates, prefix, text) in [
        (
            vec![
                plate("ground_force_l", 0.0, Some(-0.45), 300.0),
                plate("ground_force_r", 0.0, Some(-0.75), 300.0),
            ],
            "ground_force_l",
            "named for the left foot but lies under the right foot",
        ),
        (
            vec![plate("chair", 0.05, Some(-0.6), 300.0)],
            "chair",
            "named for the seat but lies under the feet",
        ),
        (
            vec![plate("R_ground_force", -0.40, Some(-0.6), 300.0)],
            "R_ground_force",
            "named for the right foot but lies under the seat",
        ),
    ] {
        let e = run(plates, true, &[]).unwrap_err();
        assert!(matches!(e, PlateError::Contradicts { .. }), "{e}");
        assert_eq!(e.prefix(), prefix);
        assert!(e.to_string().contains(text), "{e}");
        assert!(
            e.to_string().starts_with(&format!("plate '{prefix}'")),
            "{e}"
        );
    }
    // A side name on a plate between the feet decides.
    let a = run(
        vec![plate("ground_force_r", 0.0, Some(-0.61), 300.0)],
        true,
        &[],
    )
    .unwrap();
    assert_eq!((a[0].side, a[0].rule), (PlateRole::Right, PlateRule::Named));
}

#[test]
fn a_plate_that_position_cannot_place_is_an_error_unless_named_or_given() {
    // 0.15 m behind the heels, 0.20 m ahead of the hips: neither foot nor pelvis.
    let p = || vec![plate("ground_force_4", -0.20, Some(-0.6), 300.0)];
    let e = run(p(), true, &[]).unwrap_err();
    assert!(matches!(e, PlateError::Undecided { .. }), "{e}");
    assert!(e.to_string().contains("'ground_force_4'"), "{e}");
    assert!(e.to_string().contains("behind the heels"), "{e}");
    // Ahead of the toes (a handrail?).
    let e = run(vec![plate("h", 0.6, Some(-0.6), 300.0)], true, &[]).unwrap_err();
    assert!(e.to_string().contains("ahead of the toes"), "{e}");
    // Given, it goes where it is told.
    let given = [PlateChoice::parse("ground_force_4=seat").unwrap()];
    let a = run(p(), true, &given).unwrap();
    assert_eq!((a[0].side, a[0].rule), (PlateRole::Seat, PlateRule::Given));
    // A seat name decides.
    let a = run(vec![plate("bench", -0.20, Some(-0.6), 300.0)], true, &[]).unwrap();
    assert_eq!((a[0].side, a[0].rule), (PlateRole::Seat, PlateRule::Named));
}

#[test]
fn plates_under_one_foot_are_summed_and_a_shared_plate_beside_one_foot_is_not_decided() {
    let a = run(
        vec![
            plate("a", -0.02, Some(-0.45), 200.0),
            plate("b", 0.15, Some(-0.46), 100.0),
            plate("c", 0.0, Some(-0.75), 300.0),
        ],
        true,
        &[],
    )
    .unwrap();
    assert_eq!(
        sides(&a),
        [PlateRole::Right, PlateRole::Right, PlateRole::Left]
    );
    let e = run(
        vec![
            plate("mid", 0.0, Some(-0.6), 300.0),
            plate("r", 0.0, Some(-0.45), 300.0),
        ],
        true,
        &[],
    )
    .unwrap_err();
    assert_eq!(e.prefix(), "mid");
    assert!(e.to_string().contains("under the right foot alone"), "{e}");
}

#[test]
fn given_places_override_and_must_name_a_plate_of_the_file() {
    let a = run(
        vec![
            plate("ground_force_1", 0.0, Some(-0.45), 300.0),
            plate("ground_force_2", 0.0, Some(-0.75), 300.0),
        ],
        true,
        &[PlateChoice::parse("ground_force_2=ignore").unwrap()],
    )
    .unwrap();
    assert_eq!(sides(&a), [PlateRole::Right, PlateRole::Ignored]);
    let e = run(
        vec![plate("ground_force_1", 0.0, Some(-0.45), 300.0)],
        true,
        &[PlateChoice::parse("ground_force_9=seat").unwrap()],
    )
    .unwrap_err();
    assert!(matches!(e, PlateError::Unknown { .. }), "{e}");
    assert!(e.to_string().contains("ground_force_1"), "{e}");
}

#[test]
fn plate_choices_parse_or_say_what_is_allowed() {
    assert_eq!(
        PlateChoice::parse(" f1 = Seat ").unwrap(),
        PlateChoice {
            prefix: "f1".into(),
            role: PlateRole::Seat
        }
    );
    for bad in ["f1", "=seat", "f1=hand"] {
        let e = PlateChoice::parse(bad).unwrap_err();
        assert!(e.contains(PlateRole::ALLOWED) || e.contains("empty"), "{e}");
    }
    for r in [
        PlateRole::Right,
        PlateRole::Left,
        PlateRole::Both,
        PlateRole::Seat,
        PlateRole::Ignored,
    ] {
        assert_eq!(PlateRole::parse(r.key()), Some(r));
    }
}
