//! What-if studies: the paper's study repeated over a range of configuration values
//! ([`sweep`]), and the movement of least hip contact force for one person's body, chair,
//! hip-flexion range and strength ([`advise()`]).
//!
//! - [`keys`]: which values can change, and how seat height maps to the seat-off hip height.
//! - [`sweep`]: a full [`crate::study::PreparedStudy`] per value, summarised by
//!   [`crate::study::headline::Headline`], with intervals over the sensitivity analysis's random
//!   parameter sets; [`output`] writes `sweep.csv` and `sweep.json`; [`sweep_shard`]: the trials
//!   of a sweep in shards, merged into exactly the single run.
//! - [`search`]: movements evaluated one by one without storing frames (allocation-free,
//!   parallel, deterministic), the engine of [`advise()`] and of fine grids; [`refine`]: the
//!   coarse-to-fine search; [`interval`]: one movement under random parameter sets;
//!   [`explain`]: which constraint rules every movement out; [`advice`]: the request and the
//!   answer as data; [`summary`]: the plain-language advice ([`Advice::summary_lines`]).

pub mod advice;
pub mod advise;
pub mod explain;
pub mod interval;
pub mod keys;
pub mod limits;
pub mod output;
pub mod refine;
pub mod search;
pub mod summary;
pub mod sweep;
pub mod sweep_shard;

pub use advice::DEFAULT_ADVICE_TRIALS;
pub use advise::{advise, Advice, AdviceRequest, StrengthGroup};
pub use keys::HipOffsetRule;
pub use search::{Candidate, Evaluator, Lattice};
pub use sweep::{SweepPlan, SweepResult};

/// The sweeps' comparison with published findings (a part of [`sweep`]).
pub use sweep::literature;
