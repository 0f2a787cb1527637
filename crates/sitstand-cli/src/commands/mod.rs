//! One module per subcommand: each parses its arguments, calls the library's front door
//! (`sitstand::api`), builds its files with `sitstand_report::files`, commits them and prints.

mod advise;
mod analyze;
mod config;
mod export_opensim;
mod merge;
mod movement;
mod muscles;
mod print;
mod reproduce;
mod sensitivity;
mod serve;
mod sweep;

use crate::args::{Cli, Command};
use crate::common::Result;

pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Reproduce(a) => reproduce::run(a),
        Command::Movement(a) => movement::run(a),
        Command::Sensitivity(a) => sensitivity::run(a),
        Command::ExportOpensim(a) => export_opensim::run(a),
        Command::Analyze(a) => analyze::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Advise(a) => advise::run(a),
        Command::MergeSensitivity(a) => merge::sensitivity(a),
        Command::MergeSweep(a) => merge::sweep(a),
        Command::Serve(a) => serve::run(a),
        Command::Config { config, limits } => config::run(config.as_deref(), limits),
        Command::Muscles { config, json } => muscles::run(config.config.as_deref(), json),
    }
}
