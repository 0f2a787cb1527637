//! The OpenAPI 3.0 document of the API (`GET /api/openapi.json`). Written out here, next to the
//! request types of [`crate::inputs`] it describes; the tests check that every route is in it,
//! that its examples are accepted, and (schemathesis, scripts/test.sh) that the server answers
//! every request it allows without a server error and as it says.

use serde_json::{json, Value};
use sitstand::api::{Preset, StrengthGroup};

use crate::inputs::MAX_TRIALS;
use crate::Limits;

fn number(description: &str) -> Value {
    json!({"type": "number", "nullable": true, "description": description})
}

fn strength() -> Value {
    let props: serde_json::Map<String, Value> = StrengthGroup::names()
        .into_iter()
        .map(|n| (n.to_string(), json!({"type": "number"})))
        .collect();
    json!({
        "type": "object",
        "description": "Scale of the maximum force (F_MAX) of a muscle group or one muscle; 1 = the paper's. Applied broadest first: `all`, then the groups (hip_extensors = gluteus maximus + hamstrings, knee_extensors = vastus + rectus femoris, plantarflexors = soleus + gastrocnemius), then single muscles. Allowed range: the configuration's for muscles.<muscle>.strength_scale.",
        "properties": props,
        "additionalProperties": false
    })
}

fn objective() -> Value {
    json!({"type": "string", "nullable": true, "enum": ["activation_squared", "stress_squared", null],
           "description": "Static-optimisation objective: J1 = Σ (F/F_MAX)² (default) or J2 = Σ (F/PCSA)²."})
}

fn preset() -> Value {
    let names: Vec<Value> = Preset::ALL
        .iter()
        .map(|p| json!(p.key()))
        .chain([Value::Null])
        .collect();
    json!({"type": "string", "nullable": true, "enum": names,
           "description": format!("The scenario's preset (--preset): `literature` (default: literature parameter values, force–length width 0.45) or `paper-calibrated` (the force–length width {} fitted to reproduce the paper's contact forces, not a published value; its results are labelled so: advice.json's and summary.json's `preset` and `model`, the figures' model label).", sitstand::api::PAPER_CALIBRATED_WIDTH)})
}

fn trials(what: &str) -> Value {
    json!({"type": "integer", "nullable": true, "minimum": 0, "maximum": MAX_TRIALS,
           "description": format!("Random model-parameter sets (the sensitivity analysis's draws) for {what}. The server allows at most {MAX_TRIALS}.")})
}

fn file() -> Value {
    json!({
        "type": "object",
        "required": ["name", "text"],
        "additionalProperties": false,
        "properties": {
            "name": {"type": "string", "minLength": 1, "maxLength": crate::inputs::MAX_NAME_CHARS,
                     "description": "The file's name, shown in messages (never opened)."},
            "text": {"type": "string", "description": "The file's text."}
        }
    })
}

fn error_responses(upload_limit: usize) -> Value {
    json!({
        "400": {"description": "Bad input: the message names the field and what is allowed (the CLI's message).",
                "content": {"application/json": {"schema": {"$ref": "#/components/schemas/Error"}}}},
        "413": {"description": format!("The body is larger than the limit ({upload_limit} bytes)."),
                "content": {"application/json": {"schema": {"$ref": "#/components/schemas/Error"}}}},
        "503": {"description": "Busy (every worker computing and the queue full) or the time limit passed: try again after Retry-After seconds.",
                "headers": {"Retry-After": {"schema": {"type": "integer"}, "description": "Seconds to wait."}},
                "content": {"application/json": {"schema": {"$ref": "#/components/schemas/Error"}}}}
    })
}

fn post(summary: &str, description: &str, input: &str, output: &str, limit: usize) -> Value {
    let mut responses = error_responses(limit);
    responses["200"] = json!({
        "description": "The result.",
        "content": {"application/json": {"schema": {"$ref": format!("#/components/schemas/{output}")}}}
    });
    json!({
        "post": {
            "summary": summary,
            "description": description,
            "requestBody": {
                "required": true,
                "content": {"application/json": {"schema": {"$ref": format!("#/components/schemas/{input}")}}}
            },
            "responses": responses
        }
    })
}

fn get(summary: &str, output: &str) -> Value {
    json!({
        "get": {
            "summary": summary,
            "responses": {"200": {"description": "OK", "content": {"application/json": {"schema": {"$ref": format!("#/components/schemas/{output}")}}}}}
        }
    })
}

fn object(required: &[&str], description: &str) -> Value {
    let props: serde_json::Map<String, Value> = required
        .iter()
        .map(|k| (k.to_string(), json!({})))
        .collect();
    json!({"type": "object", "required": required, "properties": props, "description": description})
}

fn keypoints_path(limits: &Limits) -> Value {
    let mut p = post(
        "A video's keypoints (sitstand analyze KEYPOINTS.csv, advise --from-motion)",
        "A side-view video's keypoints, estimated in the browser (the recording page) or by any BlazePose runner, in sitstand's JSON form: turned into the planar model's joint angles (the side facing the camera, the camera's roll and scale, the expected angle error: `video`), then analysed as a recording (each rise per leg, the paper's map, the advice), the answer as /api/recording's.",
        "KeypointsInput", "RecordingAnswer", limits.max_keypoints_bytes);
    p["post"]["responses"]["422"] = json!({
        "description": format!("More than {} frames (the server's limit; the CLI reads more).", crate::inputs::MAX_KEYPOINT_FRAMES),
        "content": {"application/json": {"schema": {"$ref": "#/components/schemas/Error"}}}
    });
    p
}

/// The example of `POST /api/keypoints`: a person standing still for a second, seen from the
/// left (too short for a rise: the answer is a 400 naming why).
fn keypoints_example() -> Value {
    let frames: Vec<Value> = (0..10)
        .map(|i| {
            let mut points = vec![Value::Null; 33];
            for (k, (x, y)) in [
                (11, (540.0, 500.0)),
                (23, (540.0, 950.0)),
                (25, (545.0, 1350.0)),
                (27, (540.0, 1750.0)),
                (29, (500.0, 1790.0)),
                (31, (640.0, 1800.0)),
            ] {
                points[k] = json!([x, y, 0.99]);
            }
            json!({"time_s": f64::from(i) / 30.0, "points": points})
        })
        .collect();
    json!({"keypoints": {"format": "sitstand-keypoints", "version": 1, "model": "blazepose", "image_width_px": 1080, "image_height_px": 1920, "frames": frames}, "name": "standing.mp4", "side": "left", "height_m": 1.7})
}

fn keypoints_input_schema() -> Value {
    json!({
        "type": "object",
        "additionalProperties": false,
        "required": ["keypoints"],
        "properties": {
            "keypoints": {"$ref": "#/components/schemas/Keypoints"},
            "name": {"type": "string", "nullable": true, "minLength": 1, "maxLength": crate::inputs::MAX_NAME_CHARS,
                     "description": "The video's name (shown in messages; default `video`)."},
            "side": {"type": "string", "nullable": true, "enum": ["left", "right", null],
                     "description": "The person's side facing the camera (--side; default: the more visible)."},
            "height_m": number("Body height, m (default 1.74); it also sets the video's scale."),
            "mass_kg": number("Body mass, kg (default 73.8)."),
            "objective": objective(),
            "trials": trials("each rise's peak-force interval (default 10)"),
            "seat_height_m": number("For the advice: the seat (default: from the recording's seat-off hip height)."),
            "max_hip_flexion_deg": number("For the advice: the hip-flexion limit, °."),
            "strength": strength()
        },
        "example": keypoints_example()
    })
}

fn keypoints_schema() -> Value {
    json!({
        "type": "object",
        "additionalProperties": false,
        "required": ["format", "version", "frames"],
        "description": "sitstand keypoints, JSON (docs/video.md): BlazePose's 33 landmarks per frame in image pixels (x to the right, y down, origin top-left) with their visibility.",
        "properties": {
            "format": {"type": "string", "enum": ["sitstand-keypoints"]},
            "version": {"type": "integer", "enum": [1]},
            "model": {"type": "string", "description": "The pose model (`blazepose`)."},
            "image_width_px": {"type": "number", "nullable": true, "exclusiveMinimum": true, "minimum": 0},
            "image_height_px": {"type": "number", "nullable": true, "exclusiveMinimum": true, "minimum": 0},
            "frames": {
                "type": "array",
                "minItems": 1,
                "maxItems": crate::inputs::MAX_KEYPOINT_FRAMES,
                "items": {
                    "type": "object",
                    "additionalProperties": false,
                    "required": ["time_s", "points"],
                    "properties": {
                        "time_s": {"type": "number", "description": "The frame's time, s (increasing)."},
                        "points": {"type": "array", "minItems": 33, "maxItems": 33,
                                   "items": {"type": "array", "nullable": true, "minItems": 3, "maxItems": 3, "items": {"type": "number"}},
                                   "description": "The 33 landmarks in BlazePose's order, each [x_px, y_px, visibility 0–1] or null when missing."}
                    }
                }
            }
        }
    })
}

/// The document, with the server's limits.
pub fn document(limits: &Limits) -> Value {
    json!({
        "openapi": "3.0.3",
        "info": {
            "title": "sitstand",
            "version": env!("CARGO_PKG_VERSION"),
            "description": "The JSON API of `sitstand serve`: the same front door (sitstand::api) and the same numbers as the command line. Forces are per hip (N), angles in degrees, lengths in metres unless a field names another unit. A field left out keeps the paper's value (the CLI's default). Nothing is stored."
        },
        "paths": {
            "/api/advice": post(
                "A person's advice (sitstand advise)",
                "The movement of least peak hip contact force this person can perform: where to put the feet, how far to lean, the expected peak force (with its interval when trials > 0), the typical normal movement for comparison, or which constraint rules every movement out. `advice` is advice.json of `sitstand advise` with the same inputs (`command`).",
                "AdviceInput", "AdviceAnswer", limits.max_body_bytes),
            "/api/study": post(
                "The paper's study under other conditions (sitstand reproduce)",
                "The whole study (2,911 seat-off postures on the paper's grid, 756 on the coarse one) with the body, seat, movement time, strength, force–length width and objectives given: summary.json, comparison.json (every number of the paper beside sitstand's) and Figs 5a–d.",
                "StudyInput", "StudyAnswer", limits.max_body_bytes),
            "/api/recording": post(
                "A recording (sitstand analyze --motion, advise --from-motion)",
                "An OpenSim motion (.mot/.sto text) and optionally its ground reactions: each rise found and analysed per leg (recording.json, rise_K/movement.json, the rows of recordings.csv), placed on the paper's map, and the advice for the recording's person and seat.",
                "RecordingInput", "RecordingAnswer", limits.max_upload_bytes),
            "/api/keypoints": keypoints_path(limits),
            "/api/defaults": get("The form's defaults (the paper's person), strength groups and the server's limits", "Defaults"),
            "/api/health": get("Whether the server runs", "Health"),
            "/api/openapi.json": get("This document", "Document")
        },
        "components": {
            "schemas": {
                "AdviceInput": {
                    "type": "object",
                    "additionalProperties": false,
                    "properties": {
                        "height_m": number("Body height, m (--height-m; default 1.74)."),
                        "mass_kg": number("Body mass, kg (--mass-kg; default 73.8)."),
                        "seat_height_m": number("Seat height, m (--seat-height-m; default 0.40)."),
                        "max_hip_flexion_deg": number("The most hip flexion the person can reach, ° (--max-hip-flexion-deg; default 180 = no limit)."),
                        "movement_duration_s": number("Movement time from seat-off to standing, s (--movement-duration-s; default 1.55)."),
                        "strength": strength(),
                        "objective": objective(),
                        "trials": trials("the interval of the expected peak force (default 100, as `sitstand advise`; 0: no interval)"),
                        "fixed_hip_offset": {"type": "boolean", "description": "Keep chair.hip_above_seat_m when the height changes (--fixed-hip-offset)."},
                        "preset": preset()
                    },
                    "example": {"height_m": 1.62, "mass_kg": 68, "seat_height_m": 0.45, "max_hip_flexion_deg": 100, "strength": {"hip_extensors": 0.8}, "trials": 10}
                },
                "StudyInput": {
                    "type": "object",
                    "additionalProperties": false,
                    "properties": {
                        "height_m": number("Body height, m."),
                        "mass_kg": number("Body mass, kg."),
                        "seat_height_m": number("Seat height, m."),
                        "movement_duration_s": number("Movement time, s."),
                        "strength": strength(),
                        "force_length_width": number("Width of the Gaussian active force–length curve (muscles.force_length.width; default 0.45, or the preset's); given, it overrides the preset's width."),
                        "objective": {"type": "string", "nullable": true, "enum": ["activation_squared", "stress_squared", "both", null],
                                      "description": "One objective, or both (default, as the paper)."},
                        "grid": {"type": "string", "nullable": true, "enum": ["paper", "coarse", null],
                                 "description": "Seat-off grid: `paper` 1 cm × 1° (default) or `coarse` 2 cm × 2° (a quarter of the work)."},
                        "fixed_hip_offset": {"type": "boolean"},
                        "preset": preset()
                    },
                    "example": {"seat_height_m": 0.45, "force_length_width": 0.6, "grid": "coarse"}
                },
                "File": file(),
                "RecordingInput": {
                    "type": "object",
                    "additionalProperties": false,
                    "required": ["motion"],
                    "properties": {
                        "motion": {"$ref": "#/components/schemas/File"},
                        "grf": {"allOf": [{"$ref": "#/components/schemas/File"}], "nullable": true, "description": "Ground reactions (OpenSim external loads, any number of plates): --grf."},
                        "model": {"allOf": [{"$ref": "#/components/schemas/File"}], "nullable": true, "description": "A scaled OpenSim 4 model of the person: --model."},
                        "height_m": number("Body height, m (default: the model's estimate or 1.74)."),
                        "mass_kg": number("Body mass, kg (default: the model's or 73.8)."),
                        "objective": objective(),
                        "trials": trials("each rise's peak-force interval (default 10)"),
                        "seat_height_m": number("For the advice: the seat (default: from the recording's seat-off hip height)."),
                        "max_hip_flexion_deg": number("For the advice: the hip-flexion limit, °."),
                        "strength": strength(),
                        "plates": {"type": "object", "additionalProperties": {"type": "string", "enum": ["right", "left", "seat", "both", "ignore"]}, "description": "The force file's plates given a place, prefix → right|left|seat|both|ignore, over their position and name: --plate PREFIX=ROLE."}
                    }
                },
                "KeypointsInput": keypoints_input_schema(),
                "Keypoints": keypoints_schema(),
                "Error": {
                    "type": "object",
                    "required": ["error", "kind"],
                    "properties": {
                        "error": {"type": "string", "description": "What is wrong and what is allowed."},
                        "kind": {"type": "string", "enum": ["input", "unavailable", "internal"]},
                        "argument": {"type": "string", "description": "The request field the error is about."}
                    }
                },
                "AdviceAnswer": object(&["advice", "command", "figures"], "advice: advice.json; command: the same on the command line; advised/typical: the movements frame by frame (time, stick figure, contact force); figures: SVG documents."),
                "StudyAnswer": object(&["summary", "comparison", "conditions", "figures"], "summary: summary.json; comparison: comparison.json; conditions: what ran; figures: Figs 5a–d as SVG."),
                "RecordingAnswer": object(&["recording", "rises", "rows", "warnings", "figures", "advice", "command"], "recording: recording.json; rises: rise_K/movement.json; rows: recordings.csv's rows; figures: the rises on the paper's map (SVG); advice: advice.json and from_motion.json of advise --from-motion; video: for keypoints, what was read from them (side, roll, scale, obliquity, expected angle error, noise), else null."),
                "Defaults": object(&["height_m", "mass_kg", "seat_height_m", "strength_groups", "limits"], "The paper's person and the server's limits."),
                "Health": object(&["status"], "`ok` while the server runs."),
                "Document": object(&["openapi", "paths"], "An OpenAPI 3.0 document.")
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::inputs::{parse, AdviceInput, StudyInput};

    #[test]
    fn the_examples_are_accepted_requests() {
        let d = document(&Limits::default());
        let s = &d["components"]["schemas"];
        let a: AdviceInput = parse(s["AdviceInput"]["example"].to_string().as_bytes()).unwrap();
        a.request().unwrap();
        let st: StudyInput = parse(s["StudyInput"]["example"].to_string().as_bytes()).unwrap();
        st.request().unwrap();
    }

    #[test]
    fn the_keypoints_example_is_a_request_and_every_field_is_documented() {
        let d = document(&Limits::default());
        let s = &d["components"]["schemas"];
        let k: crate::inputs::KeypointsInput =
            parse(s["KeypointsInput"]["example"].to_string().as_bytes()).unwrap();
        let series = k.series().unwrap();
        assert_eq!(series.frames.len(), 10);
        k.options().unwrap();
        let value = serde_json::to_value(&k).unwrap();
        let documented = s["KeypointsInput"]["properties"].as_object().unwrap();
        for key in value.as_object().unwrap().keys() {
            assert!(
                documented.contains_key(key),
                "KeypointsInput.{key} is not documented"
            );
        }
        assert_eq!(documented.len(), value.as_object().unwrap().len());
        assert!(d["paths"]["/api/keypoints"]["post"]["responses"]["422"].is_object());
    }

    #[test]
    fn every_input_field_is_documented() {
        let d = document(&Limits::default());
        let s = &d["components"]["schemas"];
        for (schema, value) in [
            (
                "AdviceInput",
                serde_json::to_value(AdviceInput::default()).unwrap(),
            ),
            (
                "StudyInput",
                serde_json::to_value(StudyInput::default()).unwrap(),
            ),
        ] {
            for k in value.as_object().unwrap().keys() {
                assert!(
                    s[schema]["properties"].get(k).is_some(),
                    "{schema}.{k} is not documented"
                );
            }
            for k in s[schema]["properties"].as_object().unwrap().keys() {
                assert!(
                    value.get(k).is_some(),
                    "{schema}.{k} is documented but not read"
                );
            }
        }
    }
}
