//! What `sitstand analyze --model FILE.osim` takes from a (scaled) OpenSim 4 model: the total
//! mass, and the sagittal joint-centre geometry of the right leg — thigh length (hip centre to
//! knee centre), shank length (knee centre to ankle centre) and, when the model has a pelvis, the
//! hip centre in the pelvis frame — all at the coordinates' default values.
//!
//! A joint centre on a body is the origin of the joint's frame attached to that body: the
//! `PhysicalOffsetFrame`'s translation, plus — on the parent side of a `CustomJoint` — its
//! `SpatialTransform` translations at the default coordinate values (`axis × f(q₀)`, rotated by
//! the offset frame's body-fixed X-Y-Z orientation). The thigh is the body the hip and knee
//! joints share, the shank the one the knee and ankle share, whichever side of each joint it
//! is on. Joints are found by name: `hip_r`, the one whose name contains `knee_r`
//! (`knee_r`, `walker_knee_r`), `ankle_r`. Supported transform functions: `Constant`,
//! `LinearFunction`, `SimmSpline`/`NaturalCubicSpline` (OpenSim's cubic through the knots),
//! `PolynomialFunction`, `MultiplierFunction`. OpenSim 3 files (`Version` < 40000) are refused:
//! open and save them in OpenSim 4 first.

use nalgebra::{Rotation3, Vector3};
use roxmltree::{Document, Node};
use thiserror::Error;

use super::gait10dof18musc::SimmSpline;

/// The model's geometry as sitstand uses it (m, kg; sagittal x forward, y up, body frames).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct OsimBody {
    /// The `Model` element's name.
    pub model_name: String,
    pub total_mass_kg: f64,
    /// Hip centre to knee centre, sagittal projection (x, y).
    pub thigh_length_m: f64,
    /// Knee centre to ankle centre, sagittal projection.
    pub shank_length_m: f64,
    /// Hip centre in the pelvis frame (x, y), when the hip's other body is named `pelvis`.
    pub hip_in_pelvis_m: Option<[f64; 2]>,
    /// Knee centre relative to the hip centre in the thigh frame (x, y).
    pub knee_from_hip_m: [f64; 2],
    /// Ankle centre relative to the knee centre in the shank frame (x, y).
    pub ankle_from_knee_m: [f64; 2],
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum OsimError {
    #[error("not an XML document: {0}")]
    Xml(String),
    #[error("no <OpenSimDocument> with a <Model>")]
    NotAModel,
    #[error("OpenSim 3 model format (Version {0}); open and save the model in OpenSim 4 first")]
    OldFormat(u32),
    #[error("no joint named {0} (looked for hip_r, *knee_r*, ankle_r)")]
    MissingJoint(&'static str),
    #[error("joints {0} and {1} share no body")]
    NotChained(String, String),
    #[error("joint '{joint}': {message}")]
    Joint { joint: String, message: String },
    #[error("body '{body}': {message}")]
    Body { body: String, message: String },
    #[error("the model has no bodies with mass")]
    NoMass,
}

fn child<'a, 'i>(n: Node<'a, 'i>, name: &str) -> Option<Node<'a, 'i>> {
    n.children().find(|c| c.has_tag_name(name))
}

fn text<'a>(n: Node<'a, '_>, name: &str) -> Option<&'a str> {
    child(n, name).and_then(|c| c.text())
}

fn numbers(s: &str) -> Result<Vec<f64>, String> {
    s.split_whitespace()
        .map(|v| {
            v.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("'{v}' is not a finite number"))
        })
        .collect()
}

fn vec3(s: &str) -> Result<Vector3<f64>, String> {
    let v = numbers(s)?;
    if v.len() != 3 {
        return Err(format!("'{s}' is not three numbers"));
    }
    Ok(Vector3::new(v[0], v[1], v[2]))
}

/// OpenSim's body-fixed X-Y-Z rotation of `orientation` (rad).
fn body_fixed_xyz(o: Vector3<f64>) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Vector3::x_axis(), o.x)
        * Rotation3::from_axis_angle(&Vector3::y_axis(), o.y)
        * Rotation3::from_axis_angle(&Vector3::z_axis(), o.z)
}

/// An OpenSim function of one variable, at `x`.
fn evaluate(f: Node, x: f64) -> Result<f64, String> {
    let tag = f.tag_name().name();
    match tag {
        "Constant" => Ok(numbers(text(f, "value").unwrap_or("0"))?
            .first()
            .copied()
            .unwrap_or(0.0)),
        "LinearFunction" => {
            let c = numbers(text(f, "coefficients").unwrap_or("1 0"))?;
            match c.as_slice() {
                [a, b] => Ok(a * x + b),
                _ => Err("LinearFunction needs two coefficients".into()),
            }
        }
        "PolynomialFunction" => {
            let c = numbers(text(f, "coefficients").unwrap_or("0"))?;
            Ok(c.iter().fold(0.0, |acc, &ci| acc * x + ci))
        }
        "SimmSpline" | "NaturalCubicSpline" => {
            let xs = numbers(text(f, "x").unwrap_or(""))?;
            let ys = numbers(text(f, "y").unwrap_or(""))?;
            if xs.len() < 2 || xs.len() != ys.len() || xs.windows(2).any(|w| w[1] <= w[0]) {
                return Err(format!("{tag} needs ≥ 2 increasing x knots, one y each"));
            }
            Ok(SimmSpline::new(&xs, &ys).value(x))
        }
        "MultiplierFunction" => {
            let scale = numbers(text(f, "scale").unwrap_or("1"))?
                .first()
                .copied()
                .unwrap_or(1.0);
            let inner = child(f, "function")
                .and_then(|c| c.children().find(|n| n.is_element()))
                .ok_or("MultiplierFunction without a function")?;
            Ok(scale * evaluate(inner, x)?)
        }
        other => Err(format!("transform function {other} is not supported")),
    }
}

/// One joint as read: each frame's body and the joint centre in that body's frame.
struct JointFrames {
    name: String,
    parent: (String, Vector3<f64>),
    child: (String, Vector3<f64>),
}

/// The body a `socket_parent` path names (`/bodyset/femur_r` → `femur_r`, `/ground` → `ground`).
fn body_of(path: &str) -> String {
    path.rsplit('/').next().unwrap_or(path).to_string()
}

fn read_joint(j: Node) -> Result<JointFrames, String> {
    let name = j.attribute("name").unwrap_or("").to_string();
    let parent_name = text(j, "socket_parent_frame").ok_or("no socket_parent_frame")?;
    let child_name = text(j, "socket_child_frame").ok_or("no socket_child_frame")?;
    let frames = child(j, "frames").ok_or("no <frames> (offset frames)")?;
    let frame = |want: &str| -> Result<(String, Vector3<f64>, Vector3<f64>), String> {
        let f = frames
            .children()
            .find(|f| f.attribute("name") == Some(want))
            .ok_or_else(|| format!("no frame '{want}'"))?;
        let body = body_of(text(f, "socket_parent").ok_or("offset frame without socket_parent")?);
        let t = vec3(text(f, "translation").unwrap_or("0 0 0"))?;
        let o = vec3(text(f, "orientation").unwrap_or("0 0 0"))?;
        Ok((body, t, o))
    };
    let (pb, pt, po) = frame(parent_name)?;
    let (cb, ct, _) = frame(child_name)?;
    // Default coordinate values of this joint.
    let mut defaults: Vec<(String, f64)> = Vec::new();
    if let Some(cs) = child(j, "coordinates") {
        for c in cs.children().filter(|c| c.has_tag_name("Coordinate")) {
            let v = numbers(text(c, "default_value").unwrap_or("0"))?
                .first()
                .copied()
                .unwrap_or(0.0);
            defaults.push((c.attribute("name").unwrap_or("").to_string(), v));
        }
    }
    // Spatial-transform translation at the defaults, in the parent offset frame.
    let mut shift = Vector3::zeros();
    if let Some(st) = child(j, "SpatialTransform") {
        for axis in st.children().filter(|a| a.has_tag_name("TransformAxis")) {
            if !axis
                .attribute("name")
                .is_some_and(|n| n.starts_with("translation"))
            {
                continue;
            }
            let coords: Vec<&str> = text(axis, "coordinates")
                .unwrap_or("")
                .split_whitespace()
                .collect();
            let x = match coords.as_slice() {
                [] => 0.0,
                [c] => defaults
                    .iter()
                    .find(|(n, _)| n == c)
                    .map_or(0.0, |(_, v)| *v),
                _ => return Err("a translation driven by several coordinates".into()),
            };
            let dir = vec3(text(axis, "axis").unwrap_or("0 0 0"))?;
            let f = axis
                .children()
                .find(|n| n.is_element() && !["coordinates", "axis"].contains(&n.tag_name().name()))
                .map(|f| evaluate(f, x))
                .transpose()?
                .unwrap_or(0.0);
            shift += dir * f;
        }
    }
    Ok(JointFrames {
        name,
        parent: (pb, pt + body_fixed_xyz(po) * shift),
        child: (cb, ct),
    })
}

/// Reads the geometry and mass of an OpenSim 4 model's text.
pub fn read_osim(source: &str) -> Result<OsimBody, OsimError> {
    let doc = Document::parse(source).map_err(|e| OsimError::Xml(e.to_string()))?;
    let root = doc.root_element();
    if !root.has_tag_name("OpenSimDocument") {
        return Err(OsimError::NotAModel);
    }
    let version: u32 = root
        .attribute("Version")
        .and_then(|v| v.parse().ok())
        .unwrap_or(0);
    if version < 40000 {
        return Err(OsimError::OldFormat(version));
    }
    let model = child(root, "Model").ok_or(OsimError::NotAModel)?;
    let mut total = 0.0;
    if let Some(objects) = child(model, "BodySet").and_then(|b| child(b, "objects")) {
        for b in objects.children().filter(|b| b.has_tag_name("Body")) {
            let name = b.attribute("name").unwrap_or("").to_string();
            let m = numbers(text(b, "mass").unwrap_or("0"))
                .map_err(|message| OsimError::Body {
                    body: name.clone(),
                    message,
                })?
                .first()
                .copied()
                .unwrap_or(0.0);
            if m < 0.0 {
                return Err(OsimError::Body {
                    body: name,
                    message: format!("negative mass {m}"),
                });
            }
            total += m;
        }
    }
    if total <= 0.0 {
        return Err(OsimError::NoMass);
    }
    let joints: Vec<Node> = child(model, "JointSet")
        .and_then(|j| child(j, "objects"))
        .map(|o| o.children().filter(|n| n.is_element()).collect())
        .unwrap_or_default();
    let find =
        |label: &'static str, pred: &dyn Fn(&str) -> bool| -> Result<JointFrames, OsimError> {
            let j = joints
                .iter()
                .find(|j| j.attribute("name").is_some_and(pred))
                .ok_or(OsimError::MissingJoint(label))?;
            read_joint(*j).map_err(|message| OsimError::Joint {
                joint: j.attribute("name").unwrap_or("").to_string(),
                message,
            })
        };
    let hip = find("hip_r", &|n| n == "hip_r")?;
    let knee = find("knee_r", &|n| n.contains("knee_r") && !n.contains("patell"))?;
    let ankle = find("ankle_r", &|n| n == "ankle_r")?;
    // The centre of `j` on `body`, if `body` is one of its sides.
    let on = |j: &JointFrames, body: &str| -> Option<Vector3<f64>> {
        if j.parent.0 == body {
            Some(j.parent.1)
        } else if j.child.0 == body {
            Some(j.child.1)
        } else {
            None
        }
    };
    let shared = |a: &JointFrames, b: &JointFrames| -> Result<String, OsimError> {
        [&a.parent.0, &a.child.0]
            .into_iter()
            .find(|n| *n == &b.parent.0 || *n == &b.child.0)
            .cloned()
            .ok_or_else(|| OsimError::NotChained(a.name.clone(), b.name.clone()))
    };
    let thigh = shared(&hip, &knee)?;
    let shank = shared(&knee, &ankle)?;
    let planar = |v: Vector3<f64>| [v.x, v.y];
    let knee_from_hip = on(&knee, &thigh).unwrap() - on(&hip, &thigh).unwrap();
    let ankle_from_knee = on(&ankle, &shank).unwrap() - on(&knee, &shank).unwrap();
    let other_of_hip = if hip.parent.0 == thigh {
        &hip.child
    } else {
        &hip.parent
    };
    Ok(OsimBody {
        model_name: model.attribute("name").unwrap_or("").to_string(),
        total_mass_kg: total,
        thigh_length_m: knee_from_hip.x.hypot(knee_from_hip.y),
        shank_length_m: ankle_from_knee.x.hypot(ankle_from_knee.y),
        hip_in_pelvis_m: (other_of_hip.0 == "pelvis").then(|| planar(other_of_hip.1)),
        knee_from_hip_m: planar(knee_from_hip),
        ankle_from_knee_m: planar(ankle_from_knee),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A two-segment leg with a spline-driven knee translation, written here (no shared model).
    fn leg(knee_spatial: &str) -> String {
        format!(
            r#"<?xml version="1.0"?>
<OpenSimDocument Version="40600"><Model name="tiny">
<BodySet><objects>
<Body name="pelvis"><mass>10</mass></Body>
<Body name="femur_r"><mass>8</mass></Body>
<Body name="tibia_r"><mass>3.5</mass></Body>
<Body name="talus_r"><mass>0.5</mass></Body>
</objects></BodySet>
<JointSet><objects>
<PinJoint name="hip_r"><socket_parent_frame>p</socket_parent_frame><socket_child_frame>c</socket_child_frame>
<frames><PhysicalOffsetFrame name="p"><socket_parent>/bodyset/pelvis</socket_parent><translation>-0.05 -0.08 0.08</translation></PhysicalOffsetFrame>
<PhysicalOffsetFrame name="c"><socket_parent>/bodyset/femur_r</socket_parent><translation>0 0 0</translation></PhysicalOffsetFrame></frames></PinJoint>
<CustomJoint name="walker_knee_r"><socket_parent_frame>p</socket_parent_frame><socket_child_frame>c</socket_child_frame>
<coordinates><Coordinate name="knee_angle_r"><default_value>0.5</default_value></Coordinate></coordinates>
<frames><PhysicalOffsetFrame name="p"><socket_parent>/bodyset/femur_r</socket_parent><translation>0 -0.4 0</translation></PhysicalOffsetFrame>
<PhysicalOffsetFrame name="c"><socket_parent>/bodyset/tibia_r</socket_parent><translation>0 0.01 0</translation></PhysicalOffsetFrame></frames>
{knee_spatial}</CustomJoint>
<PinJoint name="ankle_r"><socket_parent_frame>p</socket_parent_frame><socket_child_frame>c</socket_child_frame>
<frames><PhysicalOffsetFrame name="p"><socket_parent>/bodyset/tibia_r</socket_parent><translation>0 -0.41 0</translation></PhysicalOffsetFrame>
<PhysicalOffsetFrame name="c"><socket_parent>/bodyset/talus_r</socket_parent><translation>0 0 0</translation></PhysicalOffsetFrame></frames></PinJoint>
</objects></JointSet></Model></OpenSimDocument>"#
        )
    }

    #[test]
    fn lengths_come_from_joint_centres_at_the_default_pose() {
        let spatial = r#"<SpatialTransform>
<TransformAxis name="rotation1"><coordinates>knee_angle_r</coordinates><axis>0 0 1</axis><LinearFunction name="function"><coefficients>1 0</coefficients></LinearFunction></TransformAxis>
<TransformAxis name="translation2"><coordinates>knee_angle_r</coordinates><axis>0 1 0</axis><LinearFunction name="function"><coefficients>0.02 0</coefficients></LinearFunction></TransformAxis>
<TransformAxis name="translation1"><coordinates></coordinates><axis>1 0 0</axis><Constant name="function"><value>0.003</value></Constant></TransformAxis>
</SpatialTransform>"#;
        let b = read_osim(&leg(spatial)).unwrap();
        assert_eq!(b.model_name, "tiny");
        assert!((b.total_mass_kg - 22.0).abs() < 1e-12);
        // Knee centre in the femur: (0.003, −0.4 + 0.02 × 0.5).
        assert!((b.knee_from_hip_m[0] - 0.003).abs() < 1e-12);
        assert!((b.knee_from_hip_m[1] + 0.39).abs() < 1e-12);
        assert!((b.thigh_length_m - 0.003f64.hypot(0.39)).abs() < 1e-12);
        // Ankle (−0.41) minus knee (0.01) in the tibia.
        assert!((b.shank_length_m - 0.42).abs() < 1e-12);
        assert_eq!(b.hip_in_pelvis_m, Some([-0.05, -0.08]));
    }

    #[test]
    fn refuses_old_formats_and_missing_joints() {
        let old = leg("").replace("40600", "30000");
        assert_eq!(read_osim(&old), Err(OsimError::OldFormat(30000)));
        let no_ankle = leg("").replace("ankle_r", "foot_r");
        assert_eq!(
            read_osim(&no_ankle),
            Err(OsimError::MissingJoint("ankle_r"))
        );
        assert!(matches!(read_osim("not xml"), Err(OsimError::Xml(_))));
        let bad = leg(
            r#"<SpatialTransform><TransformAxis name="translation1"><coordinates>knee_angle_r</coordinates><axis>1 0 0</axis><StepFunction name="function"/></TransformAxis></SpatialTransform>"#,
        );
        let e = read_osim(&bad).unwrap_err();
        assert!(e.to_string().contains("StepFunction"), "{e}");
    }
}
