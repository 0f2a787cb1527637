//! # sitstand
//!
//! Musculoskeletal simulation of the sit-to-stand (STS) movement: a reproduction of the computer
//! simulation of Inai, Takabayashi, Edama & Kubo (2018), *Effect of hip joint angle at seat-off on
//! hip joint contact force during sit-to-stand movement*, BioMedical Engineering OnLine 17:177.
//!
//! Data flows one way:
//! [`config`] → [`body`] → [`posture`] → [`trajectory`] → [`dynamics`] → [`muscle`] and
//! [`optim`] (static optimisation) → [`contact`] → [`study`] (the nominal study), [`sensitivity`],
//! [`whatif`] (sweeps, advice) → [`output`] and [`interop`] (OpenSim files).
//! No module uses a module later in the chain; the identifiers of [`joint`] and
//! [`muscle::Muscle`] are shared by all, and [`paper`] holds the paper's numbers for comparison only.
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
pub mod interop;
pub mod joint;
pub mod muscle;
pub mod optim;
pub mod output;
pub mod paper;
pub mod posture;
pub mod sensitivity;
pub mod study;
pub mod trajectory;
pub mod whatif;
