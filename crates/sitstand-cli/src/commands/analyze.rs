//! `sitstand analyze`: measured joint angles from an OpenSim motion or storage file, filtered and
//! differentiated, through inverse dynamics, static optimisation and contact force; writes what
//! `sitstand movement` writes. See docs/opensim.md.

use sitstand::api::{self, MotionInput};

use super::print;
use crate::args::AnalyzeArgs;
use crate::common::{commit, load_scenario, Result};

pub fn run(a: AnalyzeArgs) -> Result<()> {
    let scenario = load_scenario(a.config.config.as_deref())?;
    let motion = MotionInput::read(&a.motion)?;
    let r = api::analyze_motion(&scenario, &motion, a.objective.objective.into())?;
    for w in &r.source.warnings {
        eprintln!("sitstand: warning: {w}");
    }
    let files = sitstand_report::files::analyze(&r)?;
    commit(&files, &a.out.out)?;
    let s = &r.source;
    println!(
        "analysed {} frames at {:.1} Hz from '{}'; {}",
        s.frames,
        s.sample_rate_hz,
        s.motion_file,
        match &s.lowpass {
            Some(f) => format!(
                "low-pass {} Hz, zero-lag order {}, {} padding",
                f.cutoff_hz, f.order, f.padding
            ),
            None => "no filtering".into(),
        }
    );
    print::outcome(&r.movement);
    Ok(())
}
