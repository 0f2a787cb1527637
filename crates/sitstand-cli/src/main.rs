//! `sitstand`: a thin command-line shell over the sitstand library.

mod args;
mod commands;
mod common;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let cli = args::Cli::parse();
    // The web server stops on its own signals (it drains its requests and exits 0); every
    // other command gets the one interruption policy of common::install_signal_handler.
    if !matches!(cli.command, args::Command::Serve(_)) {
        common::install_signal_handler();
    }
    common::set_preset(cli.preset.map(Into::into));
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
