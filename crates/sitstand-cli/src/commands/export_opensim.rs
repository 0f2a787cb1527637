//! `sitstand export-opensim`: one movement as OpenSim files (model, motion, inverse dynamics,
//! muscle forces, hip contact force, and the motion on gait10dof18musc). See docs/opensim.md.

use sitstand::api::{self, ExportRequest, MovementRequest, RunId};

use super::print;
use crate::args::ExportArgs;
use crate::common::{commit, destination, load_scenario, Result};

pub fn run(a: ExportArgs) -> Result<()> {
    let scenario = load_scenario(a.config.config.as_deref())?;
    let request = ExportRequest {
        movement: MovementRequest::new(a.posture.hip_x_cm, a.posture.trunk_deg)
            .with_objective(a.objective.objective.into()),
        time_step_s: a.time_step_s,
    };
    let dest = destination(
        &a.out.out,
        a.out.overwrite,
        RunId::new("export-opensim", &scenario, &request),
    )?;
    let export = api::export_opensim(&scenario, &request)?;
    let files = sitstand_report::files::export_opensim(&export)?;
    commit(&files, &dest)?;
    let d = export.movement.first();
    let q = d
        .posture
        .and_then(|p| p.angles)
        .expect("an exported movement is reachable");
    println!(
        "exported {} frames ({} s apart): seat-off hip {:.1}°, knee {:.1}°, ankle {:.1}°",
        d.frames.len(),
        export.time_step_s,
        q.hip().to_degrees(),
        q.knee().to_degrees(),
        q.ankle().to_degrees()
    );
    print::outcome(&export.movement);
    Ok(())
}
