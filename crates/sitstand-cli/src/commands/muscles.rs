//! `sitstand muscles [--json]`: the muscle table in use beside the paper's Table 1.

use std::path::Path;

use sitstand::api;

use crate::common::{load_scenario, Result};

pub fn run(config: Option<&Path>, json: bool) -> Result<()> {
    let report = api::muscle_report(&load_scenario(config)?)?;
    if json {
        println!(
            "{}",
            serde_json::to_string_pretty(&report).expect("the muscle report serialises")
        );
    } else {
        print!("{report}");
    }
    Ok(())
}
