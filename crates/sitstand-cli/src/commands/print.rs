//! Lines several commands print.

use sitstand::api::MovementResults;

/// The seat-off posture of a movement and whether the paper's filters adopt it.
pub fn posture_line(m: &MovementResults) {
    let d = m.first();
    let p = d.posture.expect("a computed movement has its posture");
    let q = p.angles.expect("reachable");
    println!(
        "seat-off hip {:.1}°, knee {:.1}°, ankle {:.1}°; {}{}",
        q.hip().to_degrees(),
        q.knee().to_degrees(),
        q.ankle().to_degrees(),
        if p.adopted() {
            "adopted".to_string()
        } else {
            format!("not adopted ({})", p.rejections.to_key_string())
        },
        if d.normal { ", normal" } else { "" }
    );
}

/// The objective's outcome: the peak contact force, or why the movement is not solvable.
pub fn outcome(m: &MovementResults) {
    let detail = m.first();
    let body = &m.body;
    let o = &detail.outcome;
    let objective = detail.objective;
    if o.feasible {
        println!(
            "{}: peak hip contact force {:.1} N/kg ({:.2} BW) at t = {:.2} s",
            objective.symbol(),
            o.peak_hjcf_n / body.mass_kg,
            o.peak_hjcf_n / (body.mass_kg * body.gravity_m_per_s2),
            o.peak_hjcf_time_s
        );
    } else if let Some(w) = o.worst_shortfall {
        println!(
            "{}: not solvable: {} frames infeasible; worst at t = {:.2} s, {}",
            objective.symbol(),
            o.infeasible_frames,
            w.time_s,
            w.describe()
        );
    }
}
