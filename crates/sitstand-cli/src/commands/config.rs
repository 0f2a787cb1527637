//! `sitstand config`: the embedded default scenario, or the effective one for a file.

use std::path::Path;

use crate::common::{load_scenario, Result};

pub fn run(config: Option<&Path>) -> Result<()> {
    match config {
        None => print!("{}", sitstand::api::DEFAULT_TOML),
        Some(path) => {
            let s = load_scenario(Some(path))?;
            println!(
                "# effective scenario: the embedded default overridden by {}",
                path.display()
            );
            print!("{}", s.to_toml_string());
        }
    }
    Ok(())
}
