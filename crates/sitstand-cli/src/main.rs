//! `sitstand`: a thin command-line shell over the sitstand library.

mod args;
mod commands;
mod common;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let cli = args::Cli::parse();
    common::install_signal_handler();
    match commands::run(cli) {
        Ok(()) if common::check_interrupt(&common::interrupt_flag()).is_err() => {
            eprintln!("sitstand: interrupted; the results had been written completely");
            ExitCode::from(130)
        }
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("sitstand: error: {}", f.message());
            ExitCode::from(f.exit_code())
        }
    }
}
