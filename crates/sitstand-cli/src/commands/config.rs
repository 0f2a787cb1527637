//! `sitstand config`: the embedded default scenario, or the effective one for a file.

use std::path::Path;

use crate::common::{load_scenario, Result};

pub fn run(config: Option<&Path>) -> Result<()> {
    let preset = load_scenario(None)?;
    match config {
        None if preset.preset.is_literature() => print!("{}", sitstand::api::DEFAULT_TOML),
        None => {
            println!(
                "# effective scenario: the embedded default under the {} preset",
                preset.preset.key()
            );
            print!("{}", preset.to_toml_string());
        }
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
