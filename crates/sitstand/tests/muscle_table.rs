//! Tests of the committed muscle fibre-length tables (`data/muscles/*.json`) and of the loader's
//! validation (`sitstand::muscle::table`).

use std::path::PathBuf;

use serde_json::Value;
use sha2::{Digest, Sha256};
use sitstand::joint::{Joint, JointAngles};
use sitstand::muscle::table::{MuscleTable, MuscleTableError, PAPER_TABLE1_MOMENT_ARMS_M};
use sitstand::muscle::Muscle;

fn data_path(file: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/muscles")
        .join(file)
}

const TABLE_FILES: [&str; 2] = ["rajagopal2016.json", "rajagopal_lai_uhlrich2023.json"];

fn committed_tables() -> Vec<MuscleTable> {
    TABLE_FILES
        .iter()
        .map(|f| {
            MuscleTable::from_file(data_path(f)).unwrap_or_else(|e| panic!("{f} must load: {e}"))
        })
        .collect()
}

fn default_text() -> String {
    std::fs::read_to_string(data_path("rajagopal2016.json")).unwrap()
}

/// Full posture with the group's joints at `angles` and the other joints at `other`.
fn posture(joints: &[Joint], angles: &[f64], other: f64) -> JointAngles {
    let mut q = [other; 3];
    for (j, a) in joints.iter().zip(angles) {
        q[j.index()] = *a;
    }
    JointAngles(q)
}

fn deg(x: f64) -> f64 {
    x.to_radians()
}

/// Sit-to-stand postures θ = s·θ_SO from seat-off postures in the paper's windows (hip 85–145°,
/// knee 95–120°, ankle 15–45°), not clipped: the quadratics extrapolate where the model's range
/// ends, as they must in the simulation.
fn sts_postures() -> Vec<JointAngles> {
    let mut out = Vec::new();
    for h in (85..=145).step_by(10) {
        for k in (95..=120).step_by(5) {
            for a in (15..=45).step_by(10) {
                let so = JointAngles::new(deg(h as f64), deg(k as f64), deg(a as f64));
                for i in 0..=20 {
                    out.push(so.scaled(i as f64 / 20.0));
                }
            }
        }
    }
    out
}

#[test]
fn both_committed_tables_load_and_digest_their_bytes() {
    for (f, t) in TABLE_FILES.iter().zip(committed_tables()) {
        let bytes = std::fs::read(data_path(f)).unwrap();
        let want: String = Sha256::digest(&bytes)
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect();
        assert_eq!(t.digest(), want, "{f}");
        assert_eq!(
            t.definition, "equilibrium",
            "{f}: committed tables use the default"
        );
        assert_eq!(t.groups().len(), 8);
        for (m, g) in Muscle::ALL.iter().zip(t.groups()) {
            assert_eq!(g.muscle, *m);
            assert_eq!(g.joints, m.joints());
        }
    }
    let t = committed_tables();
    assert_eq!(t[0].source.model_file, "Rajagopal2016.osim");
    assert_eq!(t[1].source.model_file, "RajagopalLaiUhlrich2023.osim");
    // The high-flexion model's knee range is 0–140°, read from the model.
    let (_, knee_hi) = t[1].fit_domain_rad(Joint::Knee);
    assert!(
        (knee_hi.to_degrees() - 140.0).abs() < 1e-3,
        "{}",
        knee_hi.to_degrees()
    );
    let (_, knee_hi) = t[0].fit_domain_rad(Joint::Knee);
    assert!((knee_hi.to_degrees() - 120.0).abs() < 1e-3);
}

#[test]
fn embedded_default_is_the_committed_rajagopal2016_table() {
    let embedded = MuscleTable::embedded_default();
    let file = MuscleTable::from_file(data_path("rajagopal2016.json")).unwrap();
    assert_eq!(embedded.digest(), file.digest());
    assert_eq!(embedded.groups(), file.groups());
}

#[test]
fn fits_reproduce_their_stored_check_points() {
    for t in committed_tables() {
        for g in t.groups() {
            assert!(!g.check_points.is_empty());
            for c in &g.check_points {
                // The other joints must not matter: set them to an arbitrary 0.7 rad.
                let q = posture(&g.joints, &c.angles_rad, 0.7);
                let fit = t.fibre_length_ratio(g.muscle, &q);
                assert!(
                    (fit - c.fit).abs() < 1e-8,
                    "{} {:?}: Rust {fit} vs generator {}",
                    g.muscle.key(),
                    c.angles_rad,
                    c.fit
                );
                let err = (fit - c.model).abs();
                assert!(
                    err <= g.fit_error.valid_range.max_abs + 1e-8,
                    "{} {:?}: |fit - model| {err} exceeds the stored max {}",
                    g.muscle.key(),
                    c.angles_rad,
                    g.fit_error.valid_range.max_abs
                );
            }
        }
    }
}

#[test]
fn fit_quality_is_as_documented() {
    // docs/muscles.md: one-joint RMS below 0.01, two-joint below 0.06 on the valid range and
    // below 0.025 on the sit-to-stand region.
    for t in committed_tables() {
        for g in t.groups() {
            let e = &g.fit_error;
            let (valid, sts) = if g.joints.len() == 1 {
                (0.01, 0.01)
            } else {
                (0.06, 0.025)
            };
            assert!(e.valid_range.rms < valid, "{} {:?}", g.muscle.key(), e);
            assert!(e.sts_region.rms < sts, "{} {:?}", g.muscle.key(), e);
            assert!(e.sts_region.points > 50 && e.valid_range.points > 40);
        }
    }
}

#[test]
fn fibre_length_ratio_is_plausible_over_the_sts_region() {
    // Over the unclipped STS region the quadratics extrapolate (hip to 145°, ankle to 45°):
    // Rajagopal2016 gives iliopsoas down to 0.39 and gluteus maximus up to 1.64 at hip 145°
    // (docs/muscles.md). Anything outside (0.3, 1.8), or a flat curve, means a broken table.
    for t in committed_tables() {
        for m in Muscle::ALL {
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for q in sts_postures() {
                let l = t.fibre_length_ratio(m, &q);
                lo = lo.min(l);
                hi = hi.max(l);
            }
            assert!(
                lo > 0.3 && hi < 1.8 && hi - lo > 0.05,
                "{} {}: L~ over STS in [{lo}, {hi}]",
                t.source_name,
                m.key()
            );
        }
        // Standing: every muscle within 40 % of its optimal length.
        let standing = t.fibre_length_ratios(&JointAngles::default());
        for (m, l) in Muscle::ALL.iter().zip(standing) {
            assert!((l - 1.0).abs() < 0.4, "{} standing {l}", m.key());
        }
    }
}

#[test]
fn slopes_agree_in_sign_with_table1_moment_arms() {
    // A muscle with a positive (extensor / plantarflexor) moment arm lengthens as the joint
    // flexes / dorsiflexes: ∂L̃/∂θ has the sign of the moment arm (paper-spec §6.2). Checked at
    // the middle of the STS movement from the mean seat-off posture.
    let q = JointAngles::new(deg(120.0), deg(109.0), deg(35.0)).scaled(0.5);
    for t in committed_tables() {
        for m in Muscle::ALL {
            for j in m.joints() {
                let mut v = [0.0; 3];
                v[j.index()] = 1.0;
                let (_, slope) = t.fibre_length_ratio_rate(m, &q, &JointAngles(v));
                let r = PAPER_TABLE1_MOMENT_ARMS_M[m.index()][j.index()];
                assert!(
                    slope * r > 0.0,
                    "{} {}: slope {slope}, r {r}",
                    m.key(),
                    j.key()
                );
            }
        }
    }
}

#[test]
fn rate_matches_finite_difference_along_a_path() {
    for t in committed_tables() {
        for m in Muscle::ALL {
            for (i, q) in sts_postures().iter().enumerate().step_by(37) {
                // Velocity of the cosine path through q, scaled, plus a non-proportional part.
                let v = JointAngles([
                    -1.3 * q.hip() - 0.2,
                    -0.9 * q.knee() + 0.3,
                    -0.7 * q.ankle() + 0.1 * (i % 3) as f64,
                ]);
                let h = 1e-6;
                let plus = JointAngles([
                    q.0[0] + h * v.0[0],
                    q.0[1] + h * v.0[1],
                    q.0[2] + h * v.0[2],
                ]);
                let minus = JointAngles([
                    q.0[0] - h * v.0[0],
                    q.0[1] - h * v.0[1],
                    q.0[2] - h * v.0[2],
                ]);
                let fd =
                    (t.fibre_length_ratio(m, &plus) - t.fibre_length_ratio(m, &minus)) / (2.0 * h);
                let (l, rate) = t.fibre_length_ratio_rate(m, q, &v);
                assert_eq!(l, t.fibre_length_ratio(m, q));
                assert!(
                    (rate - fd).abs() < 1e-7,
                    "{} at {q:?}: {rate} vs {fd}",
                    m.key()
                );
            }
        }
    }
}

/// muscle-geometry.md: OpenSim (Rajagopal2016, F0-weighted) moment arms at hip 120°, knee 109°,
/// ankle 35°, magnitudes in m; the signs are those of Table 1.
const OPENSIM_FIGURES_M: [(Muscle, Joint, f64); 11] = [
    (Muscle::Iliopsoas, Joint::Hip, 0.0060),
    (Muscle::GluteusMaximus, Joint::Hip, 0.0232),
    (Muscle::Vastus, Joint::Knee, 0.0214),
    (Muscle::RectusFemoris, Joint::Hip, 0.0168),
    (Muscle::RectusFemoris, Joint::Knee, 0.0221),
    (Muscle::Hamstrings, Joint::Hip, 0.0135),
    (Muscle::Hamstrings, Joint::Knee, 0.0294),
    (Muscle::TibialisAnterior, Joint::Ankle, 0.0409),
    (Muscle::Soleus, Joint::Ankle, 0.0267),
    (Muscle::Gastrocnemius, Joint::Knee, 0.0234),
    (Muscle::Gastrocnemius, Joint::Ankle, 0.0317),
];

#[test]
fn default_table_moment_arms_match_the_proof_run_within_1mm() {
    let t = MuscleTable::embedded_default();
    assert_eq!(t.moment_arm_posture_deg.hip, 120.0);
    assert_eq!(t.moment_arm_posture_deg.knee, 109.0);
    assert_eq!(t.moment_arm_posture_deg.ankle, 35.0);
    let arms = t.opensim_moment_arms_m();
    for (m, j, magnitude) in OPENSIM_FIGURES_M {
        let sign = PAPER_TABLE1_MOMENT_ARMS_M[m.index()][j.index()].signum();
        let got = arms[m.index()][j.index()];
        assert!(
            (got - sign * magnitude).abs() < 0.001,
            "{} {}: {got} vs {}",
            m.key(),
            j.key(),
            sign * magnitude
        );
    }
    // Joints a group does not cross have no moment arm.
    for m in Muscle::ALL {
        for j in Joint::ALL {
            if !m.joints().contains(&j) {
                assert!(
                    arms[m.index()][j.index()].abs() < 1e-9,
                    "{} {}",
                    m.key(),
                    j.key()
                );
            }
        }
    }
}

#[test]
fn group_parameters_are_the_f0_weighted_members() {
    for t in committed_tables() {
        for g in t.groups() {
            let f0: f64 = g.members.iter().map(|m| m.max_isometric_force_n).sum();
            assert!((f0 - g.max_isometric_force_n).abs() < 1e-6 * f0);
            let lo: f64 = g
                .members
                .iter()
                .map(|m| m.weight * m.optimal_fibre_length_m)
                .sum();
            assert!((lo - g.optimal_fibre_length_m).abs() < 1e-8);
            for m in &g.members {
                assert!((m.weight - m.max_isometric_force_n / f0).abs() < 1e-8);
            }
            assert!((g.max_contraction_velocity_lo_per_s - 10.0).abs() < 1e-9);
        }
    }
    // PCSA = F0 / 60 N/cm² (muscle-geometry.md): 40.8, 55.6, 159.9, 36.5, 68.4, 20.5, 103.2, 78.2.
    let pcsa = [40.8, 55.6, 159.9, 36.5, 68.4, 20.5, 103.2, 78.2];
    let t = MuscleTable::embedded_default();
    for (g, want) in t.groups().iter().zip(pcsa) {
        assert!(
            (g.max_isometric_force_n / 60.0 - want).abs() < 0.06,
            "{}",
            g.muscle.key()
        );
    }
}

#[test]
fn report_lists_every_group_beside_table1() {
    let t = MuscleTable::embedded_default();
    let r = t.report();
    let json: Value = serde_json::to_value(&r).unwrap();
    assert_eq!(json["groups"].as_array().unwrap().len(), 8);
    assert_eq!(json["groups"][2]["muscle"], "vastus");
    assert_eq!(json["groups"][2]["paper_moment_arms_m"]["knee"], 0.044);
    let text = r.to_string();
    for m in Muscle::ALL {
        assert!(text.contains(m.key()), "{text}");
    }
    assert!(text.contains("vaslat_r"));
    assert!(text.contains("+0.0440"), "{text}");
    // The whole table serialises too (for `--json` of more detail).
    let full = serde_json::to_value(&t).unwrap();
    assert_eq!(full["groups"][0]["members"][0]["name"], "iliacus_r");
}

// ---- malformed tables ----------------------------------------------------------------------

fn load_modified(edit: impl FnOnce(&mut Value)) -> Result<MuscleTable, MuscleTableError> {
    let mut v: Value = serde_json::from_str(&default_text()).unwrap();
    edit(&mut v);
    MuscleTable::from_json_str("bad.json", &serde_json::to_string_pretty(&v).unwrap())
}

fn group_mut<'a>(v: &'a mut Value, key: &str) -> &'a mut Value {
    v["groups"]
        .as_array_mut()
        .unwrap()
        .iter_mut()
        .find(|g| g["muscle"] == key)
        .unwrap()
}

fn expect_error(r: Result<MuscleTable, MuscleTableError>, parts: &[&str]) -> String {
    let msg = match r {
        Ok(_) => panic!("expected an error containing {parts:?}"),
        Err(e) => e.to_string(),
    };
    for p in parts {
        assert!(msg.contains(p), "{msg:?} should contain {p:?}");
    }
    msg
}

#[test]
fn missing_group_is_named() {
    let r = load_modified(|v| {
        v["groups"]
            .as_array_mut()
            .unwrap()
            .retain(|g| g["muscle"] != "soleus");
    });
    expect_error(r, &["muscle table 'bad.json'", "group 'soleus'", "missing"]);
}

#[test]
fn unknown_and_duplicate_groups_are_rejected() {
    let r = load_modified(|v| group_mut(v, "soleus")["muscle"] = "gluteus_medius".into());
    expect_error(
        r,
        &[
            "group 'gluteus_medius'",
            "field 'muscle'",
            "unknown variant `gluteus_medius`, expected one of `iliopsoas`,",
        ],
    );
    let r = load_modified(|v| {
        let dup = group_mut(v, "vastus").clone();
        v["groups"].as_array_mut().unwrap().push(dup);
    });
    expect_error(r, &["group 'vastus'", "more than once"]);
}

#[test]
fn wrong_term_count_is_named() {
    let r = load_modified(|v| {
        group_mut(v, "vastus")["coefficients"] = serde_json::json!([1.0, 0.1, 0.2, 0.3, 0.4, 0.5]);
    });
    let msg = expect_error(r, &[]);
    assert_eq!(
        msg,
        "muscle table 'bad.json': group 'vastus': field 'coefficients': expected 3 terms for joints [knee], found 6"
    );
    let r = load_modified(|v| {
        group_mut(v, "gastrocnemius")["coefficients"] = serde_json::json!([1.0, 0.1, 0.2]);
    });
    expect_error(
        r,
        &[
            "group 'gastrocnemius'",
            "expected 6 terms for joints [knee, ankle], found 3",
        ],
    );
}

#[test]
fn wrong_joints_or_term_order_is_rejected() {
    let r = load_modified(|v| group_mut(v, "vastus")["joints"] = serde_json::json!(["hip"]));
    expect_error(
        r,
        &[
            "group 'vastus'",
            "field 'joints'",
            "expected [knee]",
            "found [hip]",
        ],
    );
    let r = load_modified(|v| {
        group_mut(v, "rectus_femoris")["joints"] = serde_json::json!(["knee", "hip"]);
    });
    expect_error(
        r,
        &[
            "group 'rectus_femoris'",
            "field 'joints'",
            "expected [hip, knee]",
        ],
    );
    let r = load_modified(|v| {
        group_mut(v, "hamstrings")["joints"] = serde_json::json!(["hip", "elbow"])
    });
    expect_error(
        r,
        &[
            "group 'hamstrings'",
            "field 'joints[1]'",
            "unknown variant `elbow`, expected one of `hip`, `knee`, `ankle`",
        ],
    );
    let r = load_modified(|v| {
        group_mut(v, "gastrocnemius")["terms"] =
            serde_json::json!(["1", "ankle", "knee", "ankle^2", "knee^2", "knee*ankle"]);
    });
    expect_error(
        r,
        &[
            "group 'gastrocnemius'",
            "field 'terms'",
            "coefficient order",
        ],
    );
}

#[test]
fn non_numbers_and_out_of_range_numbers_are_errors() {
    // null and a string where a number belongs.
    let r = load_modified(|v| group_mut(v, "soleus")["coefficients"][1] = Value::Null);
    expect_error(
        r,
        &[
            "group 'soleus'",
            "field 'coefficients[1]'",
            "invalid type: null, expected f64",
            "at line",
        ],
    );
    let r = load_modified(|v| group_mut(v, "soleus")["optimal_fibre_length_m"] = "NaN".into());
    expect_error(
        r,
        &[
            "group 'soleus'",
            "field 'optimal_fibre_length_m'",
            "invalid type: string \"NaN\"",
        ],
    );
    // JSON has no NaN or infinity; 1e999 overflows f64 and a bare NaN is not JSON at all.
    let text = default_text();
    let needle = "\"coefficients\": [";
    let at = text.find(needle).unwrap() + needle.len();
    let huge = format!("{}1e999, {}", &text[..at], &text[at..]);
    let r = MuscleTable::from_json_str("huge.json", &huge);
    expect_error(r, &["muscle table 'huge.json'", "not valid JSON"]);
    let nan = format!("{}NaN, {}", &text[..at], &text[at..]);
    expect_error(
        MuscleTable::from_json_str("nan.json", &nan),
        &["'nan.json'", "not valid JSON"],
    );
    // A finite but impossible value: negative or zero lengths and forces.
    let r = load_modified(|v| group_mut(v, "vastus")["tendon_slack_length_m"] = (-0.2).into());
    expect_error(
        r,
        &[
            "group 'vastus'",
            "field 'tendon_slack_length_m'",
            "must be positive",
        ],
    );
    let r = load_modified(|v| {
        group_mut(v, "vastus")["members"][1]["max_isometric_force_n"] = 0.0.into();
    });
    expect_error(
        r,
        &[
            "group 'vastus'",
            "field 'members[1].max_isometric_force_n'",
            "must be positive",
        ],
    );
}

#[test]
fn other_malformations_are_errors() {
    let r = load_modified(|v| {
        group_mut(v, "iliopsoas")
            .as_object_mut()
            .unwrap()
            .remove("coefficients");
    });
    expect_error(r, &["group 'iliopsoas'", "missing field `coefficients`"]);
    let r = load_modified(|v| group_mut(v, "iliopsoas")["coeficients"] = serde_json::json!([1.0]));
    expect_error(
        r,
        &["group 'iliopsoas'", "field 'coeficients'", "unknown field"],
    );
    let r = load_modified(|v| group_mut(v, "iliopsoas")["members"] = serde_json::json!([]));
    expect_error(
        r,
        &[
            "group 'iliopsoas'",
            "field 'members'",
            "at least one member",
        ],
    );
    let r = load_modified(|v| group_mut(v, "iliopsoas")["members"][0]["weight"] = 0.9.into());
    expect_error(r, &["group 'iliopsoas'", "weights must sum to 1"]);
    let r = load_modified(|v| v["format_version"] = 2.into());
    expect_error(r, &["field 'format_version'", "found 2"]);
    let r = load_modified(|v| v["format"] = "something-else".into());
    expect_error(r, &["field 'format'"]);
    let r = load_modified(|v| v["fit"]["domain_rad"]["knee"] = serde_json::json!([1.0, 0.5]));
    expect_error(r, &["field 'fit.domain_rad.knee'", "low < high"]);
    let r = load_modified(|v| v["groups"] = serde_json::json!({}));
    expect_error(
        r,
        &["field 'groups'", "invalid type: map, expected a sequence"],
    );
    let r = load_modified(|v| {
        group_mut(v, "soleus")["fit_error"]["sts_region"]["rms"] = 0.5.into();
    });
    expect_error(
        r,
        &[
            "group 'soleus'",
            "field 'fit_error.sts_region.rms'",
            "exceeds max_abs",
        ],
    );
    expect_error(
        MuscleTable::from_json_str("empty.json", ""),
        &["'empty.json'", "not valid JSON"],
    );
    expect_error(
        MuscleTable::from_json_str("list.json", "[1, 2]"),
        &["'list.json'", "expected an object"],
    );
    let missing = data_path("no_such_table.json");
    let e = MuscleTable::from_file(&missing).unwrap_err();
    assert!(matches!(e, MuscleTableError::Io { .. }));
    assert!(e.to_string().contains("no_such_table.json"), "{e}");
}

/// Found by the fuzz targets (tests/fuzz_loaders.rs): a fit domain of 1e300 rad was accepted and
/// the fibre length evaluated to -inf inside it.
#[test]
fn a_fit_domain_of_1e300_rad_is_refused() {
    let r = load_modified(|v| v["fit"]["domain_rad"]["ankle"] = serde_json::json!([-0.17, 1e300]));
    expect_error(
        r,
        &[
            "field 'fit.domain_rad.ankle'",
            "allowed: within [-3.1416, 3.1416] rad",
        ],
    );
}

/// Finite but huge values (a coefficient of 1e300, a force of 1e308 N) gave infinite fibre
/// lengths and forces downstream; each is refused with its bound.
#[test]
fn huge_coefficients_and_forces_in_a_muscle_table_are_refused() {
    let r = load_modified(|v| group_mut(v, "vastus")["coefficients"][2] = 1e300.into());
    expect_error(
        r,
        &[
            "group 'vastus'",
            "field 'coefficients'",
            "allowed: within ±5",
        ],
    );
    let r = load_modified(|v| group_mut(v, "soleus")["max_isometric_force_n"] = 1e308.into());
    expect_error(
        r,
        &[
            "group 'soleus'",
            "field 'max_isometric_force_n'",
            "allowed: (0, 100000]",
        ],
    );
    let r = load_modified(|v| {
        group_mut(v, "soleus")["members"][0]["tendon_slack_length_m"] = 3.0.into()
    });
    expect_error(
        r,
        &[
            "field 'members[0].tendon_slack_length_m'",
            "allowed: (0, 1]",
        ],
    );
    let r = load_modified(|v| v["angles"]["ankle_sagittal_factor"] = 1e9.into());
    expect_error(
        r,
        &["field 'angles.ankle_sagittal_factor'", "allowed: (0, 2]"],
    );
}
