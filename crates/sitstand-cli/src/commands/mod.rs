//! One module per subcommand.

mod advise;
mod analyze;
mod config;
mod export_opensim;
mod movement;
mod movement_files;
mod muscles;
mod recording_files;
mod recordings_page;
mod reproduce;
mod sensitivity;
mod sweep;

use crate::args::{Cli, Command};
use crate::common::Result;

pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Reproduce {
            config,
            out,
            threads,
        } => reproduce::run(config.as_deref(), &out, threads),
        Command::Movement {
            hip_x_cm,
            trunk_deg,
            config,
            objective,
            out,
        } => movement::run(
            config.as_deref(),
            hip_x_cm,
            trunk_deg,
            objective.into(),
            &out,
        ),
        Command::Sensitivity {
            config,
            trials,
            seed,
            threads,
            out,
            quiet,
        } => sensitivity::run(sensitivity::Options {
            config: config.as_deref(),
            trials,
            seed,
            threads,
            out: &out,
            quiet,
        }),
        Command::ExportOpensim {
            hip_x_cm,
            trunk_deg,
            config,
            objective,
            time_step_s,
            out,
        } => export_opensim::run(export_opensim::Options {
            config: config.as_deref(),
            hip_x_cm,
            trunk_deg,
            objective: objective.into(),
            time_step_s,
            out: &out,
        }),
        Command::Analyze(a) => analyze::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Advise(a) => advise::run(a),
        Command::Config { config } => config::run(config.as_deref()),
        Command::Muscles { config, json } => muscles::run(config.as_deref(), json),
    }
}
