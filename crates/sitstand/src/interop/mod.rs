//! OpenSim interoperability: sitstand's body as an OpenSim model, movements and results in
//! OpenSim's motion/storage formats, and measured motions from OpenSim read back for analysis.
//!
//! - [`sto`]: `.mot`/`.sto` writer (legacy version-1 header) and reader (both header versions);
//! - [`osim`]: the model writer (two legs, each carrying half the HAT, so that OpenSim's inverse
//!   dynamics is sitstand's per-leg inverse dynamics);
//! - [`mapping`]: column names and signs of joint angles (gait10dof18musc, Rajagopal, sitstand);
//! - [`gait10dof18musc`]: a movement in the coordinates of OpenSim's gait10dof18musc model;
//! - [`filter`]: zero-lag Butterworth low-pass and finite-difference derivatives;
//! - [`measured`]: measured joint angles → joint states for [`crate::study::detail::detail_from_states`];
//! - [`osim_read`]: mass and leg geometry of a (scaled) OpenSim model;
//! - [`grf`]: ground reactions (force plates) from an external-loads file;
//! - [`export`]: the files of `sitstand export-opensim`.
//!
//! Conventions are documented in `docs/opensim.md`.

pub mod export;
pub mod filter;
pub mod gait10dof18musc;
pub mod grf;
pub mod mapping;
pub mod measured;
pub mod osim;
pub mod osim_read;
pub mod sto;
