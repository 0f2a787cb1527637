//! `sitstand movement`: one movement frame by frame.

use sitstand::api::{self, MovementRequest, RunId};

use super::print;

use crate::args::MovementArgs;
use crate::common::{commit, destination, load_scenario, Result};

pub fn run(a: MovementArgs) -> Result<()> {
    let scenario = load_scenario(a.config.config.as_deref())?;
    let request = MovementRequest::new(a.posture.hip_x_cm, a.posture.trunk_deg)
        .with_objective(a.objective.objective.into());
    let dest = destination(
        &a.out.out,
        a.out.overwrite,
        RunId::new("movement", &scenario, &request),
    )?;
    let m = api::run_movement(&scenario, &request)?;
    let files = sitstand_report::files::movement(&m)?;
    commit(&files, &dest)?;
    print::outcome(&m);
    Ok(())
}
