//! What a result folder holds: one run, named by its manifest (`manifest.json`).
//!
//! A run is identified by the command that made it, the digest of the scenario it was given and
//! its request (the command's arguments, as JSON) — [`RunId`]. Every committed folder carries a
//! [`Manifest`]: that identity, the sitstand version, and every file of the set with its size
//! and SHA-256. The manifest is what lets a later run tell a re-run of the same thing (replaced
//! without asking) from another run's results (kept unless the caller asks to overwrite them),
//! and a folder of sitstand's results from one holding anything else (never replaced).

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::config::Scenario;

/// The manifest's file name, at the top of every result folder.
pub const MANIFEST: &str = "manifest.json";
/// The manifest's `format` value.
pub const MANIFEST_FORMAT: &str = "sitstand-result-folder";
/// The manifest format this version writes and reads.
pub const MANIFEST_VERSION: u32 = 1;

/// Which run made a set of files: the command, the scenario and the request.
///
/// ```
/// use sitstand::api::{MovementRequest, RunId, Scenario};
///
/// let s = Scenario::paper_default();
/// let a = RunId::new("movement", &s, &MovementRequest::new(14.0, 11.0));
/// let b = RunId::new("movement", &s, &MovementRequest::new(20.0, 11.0));
/// assert_eq!(a.scenario_digest, s.digest());
/// assert!(a.same_run(&a.clone()) && !a.same_run(&b));
/// assert_eq!(a.request["hip_x_cm"], 14.0);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunId {
    /// The command, as the command line names it (`reproduce`, `movement`, …).
    pub command: String,
    /// [`Scenario::digest`] of the scenario the run was given (before its request applied).
    pub scenario_digest: String,
    /// [`Scenario::study_digest`]: the same without the `[sensitivity]` table.
    pub study_digest: String,
    /// The request (the command's arguments) as JSON; `null` for a command without one.
    pub request: serde_json::Value,
    /// Commands whose runs of the same study this run may be written over without `overwrite`,
    /// carrying their files (a study joins a sensitivity run of itself: the report draws its
    /// intervals). Not part of the manifest.
    #[serde(skip)]
    pub joins: Vec<String>,
}

impl RunId {
    /// The run of `command` on `scenario` with `request` (anything serialisable; `&()` for none).
    pub fn new(command: &str, scenario: &Scenario, request: &impl Serialize) -> RunId {
        RunId {
            command: command.to_string(),
            scenario_digest: scenario.digest(),
            study_digest: scenario.study_digest(),
            request: serde_json::to_value(request).unwrap_or(serde_json::Value::Null),
            joins: Vec::new(),
        }
    }

    /// The same run, which may also be written over a run of `command` of the same study.
    pub fn joining(mut self, command: &str) -> RunId {
        self.joins.push(command.to_string());
        self
    }

    /// Whether `other` is the same run: same command, scenario and request.
    pub fn same_run(&self, other: &RunId) -> bool {
        self.command == other.command
            && self.scenario_digest == other.scenario_digest
            && self.request == other.request
    }

    /// Whether this run may replace the folder of `existing` without being asked to overwrite:
    /// a re-run of the same run, or a run it joins.
    pub fn may_follow(&self, existing: &RunId) -> bool {
        self.same_run(existing)
            || (self.joins.contains(&existing.command)
                && self.study_digest == existing.study_digest)
    }

    /// A short description for messages: "a `sensitivity` run, scenario 1a2b3c4d5e6f…".
    pub fn describe(&self) -> String {
        format!(
            "a `{}` run, scenario {}…",
            self.command,
            self.scenario_digest
                .get(..12)
                .unwrap_or(&self.scenario_digest)
        )
    }
}

/// One file of a result folder.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ManifestFile {
    /// Relative path, `/`-separated.
    pub path: String,
    pub bytes: u64,
    /// SHA-256 of the bytes, hex.
    pub sha256: String,
}

impl ManifestFile {
    pub fn of(path: &str, bytes: &[u8]) -> ManifestFile {
        ManifestFile {
            path: path.to_string(),
            bytes: bytes.len() as u64,
            sha256: format!("{:x}", Sha256::digest(bytes)),
        }
    }
}

/// `manifest.json`: the run that wrote a folder and every file it holds (sorted by path).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    pub format: String,
    pub format_version: u32,
    pub sitstand_version: String,
    #[serde(flatten)]
    pub run: RunId,
    pub files: Vec<ManifestFile>,
}

impl Manifest {
    /// The manifest of `run` holding `files` (sorted here by path).
    pub fn new(run: &RunId, mut files: Vec<ManifestFile>) -> Manifest {
        files.sort_by(|a, b| a.path.cmp(&b.path));
        Manifest {
            format: MANIFEST_FORMAT.to_string(),
            format_version: MANIFEST_VERSION,
            sitstand_version: env!("CARGO_PKG_VERSION").to_string(),
            run: run.clone(),
            files,
        }
    }

    /// Its bytes: pretty JSON with a final newline (deterministic).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut bytes = serde_json::to_vec_pretty(self).expect("a manifest serialises");
        bytes.push(b'\n');
        bytes
    }

    /// Parses a manifest; `None` for anything that is not one this version understands.
    pub fn parse(text: &str) -> Option<Manifest> {
        let m: Manifest = serde_json::from_str(text).ok()?;
        (m.format == MANIFEST_FORMAT && m.format_version == MANIFEST_VERSION).then_some(m)
    }
}
