//! What a rise's checks found, typed — each kind with the numbers behind it — and the same kind
//! over a recording's rises and legs grouped into one line.
//!
//! A five-rise recording whose feet rock a little gives the foot warning for every rise and leg:
//! each rise keeps its own lines (`rise_K/movement.json`), and the recording says it once per
//! kind (`recording.json`, the printout, `recordings.html`, the server's recording page):
//!
//! ```text
//! foot not flat (pitch beyond 5°; …): right in rises 1–5: median +5.4…+8.5°, range up to 13.6°; left in rises 1, 3: …
//! ```

use serde::{Deserialize, Serialize};

use super::coordinates::Side;
use super::phases::STOP_SPEED_RAD_PER_S;

/// Foot pitch beyond which a warning is given (deg): its median over a rise, or its range.
pub const FOOT_WARN_DEG: f64 = 5.0;
/// Foot pitch beyond which a leg is left out of the rise (and the rise refused when no leg
/// remains): the planar model's flat foot does not hold (deg).
pub const FOOT_REFUSE_DEG: f64 = 20.0;
/// Out-of-plane angle beyond which a warning is given (deg).
pub const OUT_OF_PLANE_WARN_DEG: f64 = 15.0;

/// One finding of a rise's checks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum RiseWarning {
    /// The hip already moves up at the recording's first frame (`first_s`).
    StartsDuringRise { first_s: f64 },
    /// The recording ends before the body stops.
    EndsDuringRise,
    /// The joints never slow below [`STOP_SPEED_RAD_PER_S`] before the sit-down: the rise ends
    /// where they are slowest.
    JointsDoNotStop {
        least_speed_rad_per_s: f64,
        end_s: f64,
    },
    /// The foot's pitch over the rise (deg) beyond [`FOOT_WARN_DEG`] (median or range).
    FootNotFlat {
        side: Side,
        median_deg: f64,
        min_deg: f64,
        max_deg: f64,
    },
    /// An out-of-plane coordinate beyond [`OUT_OF_PLANE_WARN_DEG`] (largest |angle|, deg).
    OutOfPlane { column: String, max_abs_deg: f64 },
    /// A leg left out of the rise: its foot is far from flat (beyond the refusal limit).
    LegNotAnalysed {
        side: Side,
        median_deg: f64,
        range_deg: f64,
    },
    /// The peak contact force after seat-off lies above the in-vivo range
    /// ([`super::plausibility`]): its warning in full, the leg and the peak (body weights).
    AboveInVivo {
        side: Side,
        peak_body_weights: f64,
        text: String,
    },
}

const FOOT_WHY: &str =
    "the planar model keeps the foot flat and orients the shank from the pelvis, hip and knee";
const OUT_OF_PLANE_WHY: &str = "the planar model ignores out-of-plane rotations";
const LEG_OUT_WHY: &str = "a raised heel, a foot off the floor, or an offset pelvis tilt or ankle angle; the planar model keeps the foot flat on the floor";

impl RiseWarning {
    /// The warning as rise `index` alone states it (`rise_K/movement.json`).
    pub fn text(&self, index: usize) -> String {
        match self {
            RiseWarning::StartsDuringRise { first_s } => format!(
                "rise {index}: the recording starts during the rise (the hip already moves up at {first_s:.2} s); seat-off is taken as the first frame"
            ),
            RiseWarning::EndsDuringRise => format!(
                "rise {index}: the recording ends during the rise; its end is the last frame"
            ),
            RiseWarning::JointsDoNotStop {
                least_speed_rad_per_s,
                end_s,
            } => format!(
                "rise {index}: the joints do not slow below {STOP_SPEED_RAD_PER_S} rad/s before the sit-down (a brief stand, or swaying); the rise ends where they are slowest, {least_speed_rad_per_s:.2} rad/s at {end_s:.2} s"
            ),
            RiseWarning::FootNotFlat {
                side,
                median_deg,
                min_deg,
                max_deg,
            } => format!(
                "rise {index}, {} foot not flat: pitch median {median_deg:+.1}°, range {:.1}° ({min_deg:+.1}° to {max_deg:+.1}°) beyond {FOOT_WARN_DEG}°; {FOOT_WHY}",
                side.key(),
                max_deg - min_deg
            ),
            RiseWarning::OutOfPlane {
                column,
                max_abs_deg,
            } => format!(
                "rise {index}: {column} reaches {max_abs_deg:.1}° (beyond {OUT_OF_PLANE_WARN_DEG}°): {OUT_OF_PLANE_WHY}"
            ),
            RiseWarning::LegNotAnalysed {
                side,
                median_deg,
                range_deg,
            } => format!(
                "rise {index}, {} leg not analysed: its foot is far from flat (pitch median {median_deg:+.1}°, range {range_deg:.1}°, beyond {}°: {LEG_OUT_WHY})",
                side.key(),
                FOOT_REFUSE_DEG
            ),
            RiseWarning::AboveInVivo { text, .. } => text.clone(),
        }
    }

    /// The kind's rank (the order of the grouped lines).
    fn rank(&self) -> u8 {
        match self {
            RiseWarning::StartsDuringRise { .. } => 0,
            RiseWarning::EndsDuringRise => 1,
            RiseWarning::JointsDoNotStop { .. } => 2,
            RiseWarning::FootNotFlat { .. } => 3,
            RiseWarning::OutOfPlane { .. } => 4,
            RiseWarning::LegNotAnalysed { .. } => 5,
            RiseWarning::AboveInVivo { .. } => 6,
        }
    }
}

/// Rise numbers as text: "rise 3", "rises 1–5", "rises 1, 3–4".
pub fn rise_list(rises: &[usize]) -> String {
    let mut r = rises.to_vec();
    r.sort_unstable();
    r.dedup();
    let mut parts = Vec::new();
    let mut i = 0;
    while i < r.len() {
        let mut j = i;
        while j + 1 < r.len() && r[j + 1] == r[j] + 1 {
            j += 1;
        }
        parts.push(match j - i {
            0 => r[i].to_string(),
            1 => format!("{}, {}", r[i], r[j]),
            _ => format!("{}–{}", r[i], r[j]),
        });
        i = j + 1;
    }
    format!(
        "{} {}",
        if r.len() == 1 { "rise" } else { "rises" },
        parts.join(", ")
    )
}

fn span(lo: f64, hi: f64, signed: bool) -> String {
    let f = |x: f64| {
        if signed {
            format!("{x:+.1}")
        } else {
            format!("{x:.1}")
        }
    };
    if (hi - lo).abs() < 0.05 {
        format!("{}°", f(lo))
    } else {
        format!("{}…{}°", f(lo), f(hi))
    }
}

fn fold(v: impl Iterator<Item = f64>) -> (f64, f64) {
    v.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    })
}

/// Per side, the rises a side's warnings of one kind apply to and the span of their number
/// (`value` picks the side and the number), each side's part written by `part`.
fn per_side(
    of: &[(usize, &RiseWarning)],
    value: impl Fn(&RiseWarning) -> Option<(Side, f64)>,
    part: impl Fn(Side, &str, f64, f64) -> String,
) -> Vec<String> {
    Side::BOTH
        .iter()
        .filter_map(|&s| {
            let hits: Vec<(usize, f64)> = of
                .iter()
                .filter_map(|(i, w)| {
                    value(w)
                        .filter(|(side, _)| *side == s)
                        .map(|(_, v)| (*i, v))
                })
                .collect();
            if hits.is_empty() {
                return None;
            }
            let (lo, hi) = fold(hits.iter().map(|h| h.1));
            let rises: Vec<usize> = hits.iter().map(|h| h.0).collect();
            Some(part(s, &rise_list(&rises), lo, hi))
        })
        .collect()
}

/// One line per kind of warning over `rises` (each rise's number and its warnings), naming the
/// rises and legs (or coordinates) it applies to and the span of its numbers.
pub fn grouped<'a>(rises: impl IntoIterator<Item = (usize, &'a [RiseWarning])>) -> Vec<String> {
    let all: Vec<(usize, &RiseWarning)> = rises
        .into_iter()
        .flat_map(|(i, w)| w.iter().map(move |w| (i, w)))
        .collect();
    let mut ranks: Vec<u8> = all.iter().map(|(_, w)| w.rank()).collect();
    ranks.sort_unstable();
    ranks.dedup();
    let mut out = Vec::new();
    for rank in ranks {
        let of: Vec<(usize, &RiseWarning)> = all
            .iter()
            .copied()
            .filter(|(_, w)| w.rank() == rank)
            .collect();
        let indices: Vec<usize> = of.iter().map(|(i, _)| *i).collect();
        let line = match of[0].1 {
            RiseWarning::StartsDuringRise { .. } | RiseWarning::EndsDuringRise => {
                if of.len() == 1 {
                    of[0].1.text(of[0].0)
                } else {
                    // Cannot happen for one recording (only its first and last rise), but kept
                    // whole rather than lost.
                    of.iter()
                        .map(|(i, w)| w.text(*i))
                        .collect::<Vec<_>>()
                        .join("; ")
                }
            }
            RiseWarning::JointsDoNotStop { .. } => {
                let (lo, hi) = fold(of.iter().filter_map(|(_, w)| match w {
                    RiseWarning::JointsDoNotStop {
                        least_speed_rad_per_s,
                        ..
                    } => Some(*least_speed_rad_per_s),
                    _ => None,
                }));
                let speeds = if hi - lo < 0.005 {
                    format!("{lo:.2} rad/s")
                } else {
                    format!("{lo:.2}…{hi:.2} rad/s")
                };
                format!(
                    "the joints do not slow below {STOP_SPEED_RAD_PER_S} rad/s before the sit-down (a brief stand, or swaying) in {}: each rise ends where they are slowest ({speeds})",
                    rise_list(&indices)
                )
            }
            RiseWarning::FootNotFlat { .. } => {
                let parts: Vec<String> = Side::BOTH
                    .iter()
                    .filter_map(|&s| {
                        let feet: Vec<(usize, f64, f64)> = of
                            .iter()
                            .filter_map(|(i, w)| match w {
                                RiseWarning::FootNotFlat {
                                    side,
                                    median_deg,
                                    min_deg,
                                    max_deg,
                                } if *side == s => Some((*i, *median_deg, max_deg - min_deg)),
                                _ => None,
                            })
                            .collect();
                        if feet.is_empty() {
                            return None;
                        }
                        let (m0, m1) = fold(feet.iter().map(|f| f.1));
                        let (_, r1) = fold(feet.iter().map(|f| f.2));
                        let rises: Vec<usize> = feet.iter().map(|f| f.0).collect();
                        Some(format!(
                            "{} in {}: median {}, range up to {r1:.1}°",
                            s.key(),
                            rise_list(&rises),
                            span(m0, m1, true)
                        ))
                    })
                    .collect();
                format!(
                    "foot not flat (pitch median or range beyond {FOOT_WARN_DEG}°; {FOOT_WHY}): {}",
                    parts.join("; ")
                )
            }
            RiseWarning::OutOfPlane { .. } => {
                let mut columns: Vec<&str> = Vec::new();
                for (_, w) in &of {
                    if let RiseWarning::OutOfPlane { column, .. } = w {
                        if !columns.contains(&column.as_str()) {
                            columns.push(column);
                        }
                    }
                }
                let parts: Vec<String> = columns
                    .iter()
                    .map(|c| {
                        let hits: Vec<(usize, f64)> = of
                            .iter()
                            .filter_map(|(i, w)| match w {
                                RiseWarning::OutOfPlane {
                                    column,
                                    max_abs_deg,
                                } if column == c => Some((*i, *max_abs_deg)),
                                _ => None,
                            })
                            .collect();
                        let (lo, hi) = fold(hits.iter().map(|h| h.1));
                        let rises: Vec<usize> = hits.iter().map(|h| h.0).collect();
                        format!("{c} in {} ({})", rise_list(&rises), span(lo, hi, false))
                    })
                    .collect();
                format!(
                    "out-of-plane rotations beyond {OUT_OF_PLANE_WARN_DEG}° ({OUT_OF_PLANE_WHY}): {}",
                    parts.join(", ")
                )
            }
            RiseWarning::LegNotAnalysed { .. } => {
                let parts = per_side(
                    &of,
                    |w| match w {
                        RiseWarning::LegNotAnalysed {
                            side, median_deg, ..
                        } => Some((*side, *median_deg)),
                        _ => None,
                    },
                    |s, rises, lo, hi| {
                        format!(
                            "{} leg in {rises} (foot pitch median {})",
                            s.key(),
                            span(lo, hi, true)
                        )
                    },
                );
                format!(
                    "legs not analysed, their foot far from flat (beyond {}°: {LEG_OUT_WHY}): {}",
                    FOOT_REFUSE_DEG,
                    parts.join("; ")
                )
            }
            RiseWarning::AboveInVivo { .. } => {
                let parts = per_side(
                    &of,
                    |w| match w {
                        RiseWarning::AboveInVivo {
                            side,
                            peak_body_weights,
                            ..
                        } => Some((*side, *peak_body_weights)),
                        _ => None,
                    },
                    |s, rises, lo, hi| format!("{} hip in {rises} ({lo:.2}–{hi:.2} BW)", s.key()),
                );
                let (lo, hi) = super::plausibility::IN_VIVO_STS_BODY_WEIGHTS;
                format!(
                    "peak hip contact force after seat-off above the {lo}–{hi} body weights that instrumented implants measure rising from a chair (Bergmann et al. 2001): {}; each rise's movement.json names the frames and the muscles at their limit",
                    parts.join("; ")
                )
            }
        };
        out.push(line);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn foot(side: Side, median_deg: f64, range: f64) -> RiseWarning {
        RiseWarning::FootNotFlat {
            side,
            median_deg,
            min_deg: median_deg - range / 2.0,
            max_deg: median_deg + range / 2.0,
        }
    }

    #[test]
    fn rise_lists_join_runs() {
        assert_eq!(rise_list(&[3]), "rise 3");
        assert_eq!(rise_list(&[1, 2, 3, 4, 5]), "rises 1–5");
        assert_eq!(rise_list(&[4, 1, 3]), "rises 1, 3, 4");
        assert_eq!(rise_list(&[1, 3, 4, 5, 7]), "rises 1, 3–5, 7");
    }

    #[test]
    fn regression_the_same_warning_for_every_rise_and_leg_is_one_line_per_kind() {
        // Five rises, both feet rocking, two out-of-plane coordinates beyond the limit: 16
        // per-rise warnings used to be printed; the recording says each kind once.
        let rises: Vec<Vec<RiseWarning>> = (1..=5)
            .map(|i| {
                let mut w = vec![foot(Side::Right, 5.0 + i as f64 * 0.5, 10.0 + i as f64)];
                if i % 2 == 1 {
                    w.push(foot(Side::Left, 4.0, 12.0));
                }
                if i <= 2 {
                    w.push(RiseWarning::OutOfPlane {
                        column: "subtalar_angle_r".into(),
                        max_abs_deg: 30.0 + i as f64,
                    });
                }
                w
            })
            .collect();
        let total: usize = rises.iter().map(Vec::len).sum();
        assert_eq!(total, 10);
        let lines = grouped(rises.iter().enumerate().map(|(k, w)| (k + 1, w.as_slice())));
        assert_eq!(lines.len(), 2, "{lines:#?}");
        assert_eq!(
            lines[0],
            format!("foot not flat (pitch median or range beyond 5°; {FOOT_WHY}): right in rises 1–5: median +5.5…+7.5°, range up to 15.0°; left in rises 1, 3, 5: median +4.0°, range up to 12.0°")
        );
        assert_eq!(
            lines[1],
            format!("out-of-plane rotations beyond 15° ({OUT_OF_PLANE_WHY}): subtalar_angle_r in rises 1, 2 (31.0…32.0°)")
        );
        // Each rise keeps its own lines, as before.
        assert_eq!(
            rises[0][0].text(1),
            format!("rise 1, right foot not flat: pitch median +5.5°, range 11.0° (+0.0° to +11.0°) beyond 5°; {FOOT_WHY}")
        );
        assert!(grouped(std::iter::empty()).is_empty());
    }

    #[test]
    fn a_warning_of_one_rise_reads_as_before() {
        let w = [RiseWarning::StartsDuringRise { first_s: 0.0 }];
        assert_eq!(
            grouped([(1, &w[..])]),
            ["rise 1: the recording starts during the rise (the hip already moves up at 0.00 s); seat-off is taken as the first frame"]
        );
    }
}
