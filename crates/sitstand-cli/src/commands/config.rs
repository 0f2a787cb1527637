//! `sitstand config`: the embedded default scenario, the effective one for a file, or the
//! limits of every input (`--limits`).

use std::path::Path;

use crate::common::{load_scenario, Result};

pub fn run(config: Option<&Path>, limits: bool) -> Result<()> {
    if limits {
        print!("{}", sitstand::api::limits::LIMITS_TEXT);
        return Ok(());
    }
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
