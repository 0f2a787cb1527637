//! # sitstand
//!
//! Musculoskeletal simulation of the sit-to-stand (STS) movement: a reproduction of the computer
//! simulation of Inai, Takabayashi, Edama & Kubo (2018), *Effect of hip joint angle at seat-off on
//! hip joint contact force during sit-to-stand movement*, BioMedical Engineering OnLine 17:177.
//!
//! **The front door is [`api`]**: one function per command (`run_study`, `run_movement`,
//! `run_sensitivity`, `run_sweep`, `advise`, `analyze_motion`, …), the scenario, typed results,
//! run control and one error type. The command line, the Python package and the web server are
//! shells over it (docs/api.md).
//!
//! Data flows one way:
//! [`config`] → [`body`] → [`posture`] → [`trajectory`] → [`dynamics`] → [`muscle`] and
//! [`optim`] (static optimisation) → [`contact`] → [`study`] (the nominal study, the movement
//! solver, typed results), [`sensitivity`], [`whatif`] (sweeps, advice) → [`output`] and
//! [`interop`] (OpenSim files) → [`recording`] (measured recordings end to end) → [`api`].
//! No module uses a module later in the chain, and no modules import each other (a test checks
//! both on the source, `tests/module_order.rs`). The identifiers [`joint::Joint`] and
//! [`muscle_id::Muscle`] live in leaf modules ([`joint`], [`muscle_id`]) that every stage may use,
//! from the configuration on ([`muscle`] re-exports `Muscle`); so do run control ([`control`]),
//! the way tables are written ([`csv_format`], [`table`]) and the bounded reader of input files
//! ([`input`]: regular files only, each kind with a size limit); [`paper`] holds the paper's
//! numbers for comparison only.
//!
//! Units are SI inside (m, kg, s, N, rad); degrees appear only at the edges (configuration,
//! CSV headers, printed tables), and every such name says so (`hip_flexion_deg`).

pub mod api;
pub mod body;
pub mod config;
pub mod contact;
pub mod control;
pub mod csv_format;
pub mod dynamics;
pub mod input;
pub mod interop;
pub mod joint;
pub mod muscle;
pub mod muscle_id;
pub mod optim;
pub mod output;
pub mod paper;
pub mod posture;
pub mod recording;
pub mod sensitivity;
pub mod study;
pub mod table;
pub mod trajectory;
pub mod whatif;
