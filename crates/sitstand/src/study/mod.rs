//! Studies: the nominal study of the paper and the machinery shared by sensitivity analyses and
//! what-if sweeps (preparation once, then fast solves per parameter set).

pub mod compare;
pub mod curves;
pub mod detail;
pub mod featured;
pub mod headline;
pub mod nominal;
pub mod prepare;
pub mod results;
pub mod solve;
pub mod stats;
pub mod summary;

pub use nominal::NominalStudy;
pub use prepare::PreparedStudy;
pub use results::StudyResults;
pub use summary::Summary;

use crate::config::Scenario;
use crate::muscle::table::{MuscleTable, MuscleTableError};

/// The muscle table a scenario names (`muscles.table`), or the embedded default when it names none.
pub fn load_table(scenario: &Scenario) -> Result<MuscleTable, MuscleTableError> {
    if scenario.muscles.table.is_empty() {
        Ok(MuscleTable::embedded_default())
    } else {
        MuscleTable::from_file(&scenario.muscles.table)
    }
}
