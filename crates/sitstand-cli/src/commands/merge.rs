//! `sitstand merge-sensitivity DIR…` and `merge-sweep DIR…`: shards into the single run's files.

use sitstand::api::{self, Control, SensitivityShard, SweepShard};

use crate::args::MergeArgs;
use crate::common::{commit, destination, Failure, Result};

pub fn sensitivity(a: MergeArgs) -> Result<()> {
    let shards = a
        .shards
        .iter()
        .map(|p| SensitivityShard::read(p).map_err(Failure::Input))
        .collect::<Result<Vec<_>>>()?;
    let dest = destination(
        &a.out.out,
        a.out.overwrite,
        api::merged_sensitivity_run(&shards)?,
    )?;
    let results = api::merge_sensitivity(&shards, &Control::default())?;
    commit(&sitstand_report::files::sensitivity(&results), &dest)?;
    let model_line = shards[0].scenario().map_err(Failure::Input)?.model_line();
    super::sensitivity::print_summary(&results, &model_line);
    Ok(())
}

pub fn sweep(a: MergeArgs) -> Result<()> {
    let shards = a
        .shards
        .iter()
        .map(|p| SweepShard::read(p).map_err(Failure::Input))
        .collect::<Result<Vec<_>>>()?;
    let dest = destination(&a.out.out, a.out.overwrite, api::merged_sweep_run(&shards)?)?;
    let result = api::merge_sweep(&shards)?;
    commit(&sitstand_report::files::sweep(&result)?, &dest)?;
    print!("{}", api::sweep_text(&result));
    Ok(())
}
