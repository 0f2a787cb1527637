//! Command-line arguments (the raw layer; the front door validates them). Arguments several
//! commands share are one struct each, flattened into the commands that take them.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};
use sitstand::api::Objective;

/// Musculoskeletal simulation of the sit-to-stand movement (Inai et al. 2018, and beyond).
#[derive(Debug, Parser)]
#[command(name = "sitstand", version, about, long_about = None)]
pub struct Cli {
    /// Start every command from a named preset: `literature` (default: literature parameter
    /// values, force–length width γ = 0.45) or `paper-calibrated` (γ = 0.8, fitted to reproduce
    /// the paper's contact forces, not a published value; its results are labelled so).
    /// `--config FILE` overrides on top of it.
    #[arg(long, global = true, value_enum, value_name = "PRESET")]
    pub preset: Option<PresetArg>,
    #[command(subcommand)]
    pub command: Command,
}

/// `--preset`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PresetArg {
    /// Literature parameter values (the default).
    Literature,
    /// The force–length curve widened to γ = 0.8 to reproduce the paper (VALIDATION.md §3).
    PaperCalibrated,
}

impl From<PresetArg> for sitstand::api::Preset {
    fn from(p: PresetArg) -> Self {
        match p {
            PresetArg::Literature => sitstand::api::Preset::Literature,
            PresetArg::PaperCalibrated => sitstand::api::Preset::PaperCalibrated,
        }
    }
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run the paper's whole study and compare with its numbers.
    Reproduce(ReproduceArgs),
    /// Compute one movement frame by frame.
    Movement(MovementArgs),
    /// Sensitivity analysis: random parameter sets through the whole study, both objectives.
    Sensitivity(SensitivityArgs),
    /// Export one movement to OpenSim: model.osim (sitstand's body), motion.mot, inverse
    /// dynamics, muscle forces, hip contact force, and the motion on gait10dof18musc.
    ExportOpensim(ExportArgs),
    /// Analyse recordings (OpenSim motion .mot or storage .sto files: full-body models, OpenCap,
    /// sitstand's exports): every rise, both legs, muscle forces and hip contact force.
    Analyze(AnalyzeArgs),
    /// What-if: the whole study repeated while one or two configuration values step through a
    /// range (writes sweep.csv, sweep.json and a figure per parameter).
    Sweep(SweepArgs),
    /// The movement of least hip contact force for one person's body, seat, hip-flexion range
    /// and strength, in plain language (writes advice.json and figures).
    Advise(AdviseArgs),
    /// Merge the shards of a sensitivity run (`sensitivity --trials-range`) into exactly the
    /// single run's files: sensitivity.json, trials.csv, movements_uncertainty.csv.
    MergeSensitivity(MergeArgs),
    /// Merge the shards of a sweep's trials (`sweep --trials N --trials-range`) into exactly the
    /// single sweep's files.
    MergeSweep(MergeArgs),
    /// A local web application: a patient's advice, the study explored live, a recording
    /// analysed, and the JSON API behind them (docs/serve.md). Ctrl-C stops it.
    Serve(ServeArgs),
    /// Print the embedded default scenario (every parameter, documented), or the limits of
    /// every input.
    Config {
        /// Print the effective scenario after applying this file instead.
        #[arg(long)]
        config: Option<PathBuf>,
        /// Print every key's allowed and plausible range, the counts and the file limits
        /// (errors beyond an allowed range, warnings outside a plausible one).
        #[arg(long, conflicts_with = "config")]
        limits: bool,
    },
    /// Print the muscle table in use: groups, members, fit quality, moment arms.
    Muscles {
        #[command(flatten)]
        config: ConfigArg,
        /// Machine-readable output.
        #[arg(long)]
        json: bool,
    },
}

/// `--config FILE`.
#[derive(Debug, Args)]
pub struct ConfigArg {
    /// Scenario file overriding any subset of the defaults (see `sitstand config`).
    #[arg(long)]
    pub config: Option<PathBuf>,
}

/// `--out DIR`, required, and `--overwrite`.
#[derive(Debug, Args)]
pub struct OutArg {
    /// Result folder (created if missing; written as a whole or not at all; checked before the
    /// run). It holds one run: a folder of another run's results is replaced only with
    /// --overwrite, and one holding other files never.
    #[arg(long)]
    pub out: PathBuf,
    /// Replace the results of another run in --out (the whole folder).
    #[arg(long)]
    pub overwrite: bool,
}

/// `--out DIR`, `results` by default, and `--overwrite`.
#[derive(Debug, Args)]
pub struct ResultsOutArg {
    /// Result folder (created if missing; written as a whole or not at all; checked before the
    /// run). It holds one run: a folder of another run's results is replaced only with
    /// --overwrite, and one holding other files never.
    #[arg(long, default_value = "results")]
    pub out: PathBuf,
    /// Replace the results of another run in --out (the whole folder).
    #[arg(long)]
    pub overwrite: bool,
}

/// `--threads N`.
#[derive(Debug, Args)]
pub struct ThreadsArg {
    /// Worker threads (default: one per core). Results do not depend on it.
    #[arg(long, allow_hyphen_values = true)]
    pub threads: Option<usize>,
}

/// `--hip-x-cm X --trunk-deg T`: a seat-off posture.
#[derive(Debug, Args)]
pub struct PostureArgs {
    /// Hip joint position behind the ankle at seat-off, cm.
    #[arg(long, allow_hyphen_values = true)]
    pub hip_x_cm: f64,
    /// Trunk lean from vertical at seat-off, degrees (forward positive).
    #[arg(long, allow_hyphen_values = true)]
    pub trunk_deg: f64,
}

/// `--objective J`.
#[derive(Debug, Args)]
pub struct ObjectiveArgs {
    /// Static-optimisation objective.
    #[arg(long, value_enum, default_value_t = ObjectiveArg::ActivationSquared)]
    pub objective: ObjectiveArg,
}

/// `--trials-range START..STOP`.
#[derive(Debug, Args)]
pub struct TrialsRangeArg {
    /// Only trials START..STOP of the run (a shard; 0-based, STOP excluded): writes
    /// sensitivity_shard.json (sweep_shard.json for a sweep) for `sitstand merge-sensitivity`
    /// (`merge-sweep`), which gives exactly the single run's files.
    #[arg(long, value_name = "START..STOP")]
    pub trials_range: Option<String>,
}

/// `sitstand merge-sensitivity` and `merge-sweep`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The shards' output directories (or their shard files), in any order.
    #[arg(value_name = "DIR", required = true)]
    pub shards: Vec<PathBuf>,
    #[command(flatten)]
    pub out: ResultsOutArg,
}

/// `--quiet`.
#[derive(Debug, Args)]
pub struct QuietArg {
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ObjectiveArg {
    /// J1 = Σ (F/F_MAX)²
    ActivationSquared,
    /// J2 = Σ (F/PCSA)²
    StressSquared,
}

impl From<ObjectiveArg> for Objective {
    fn from(o: ObjectiveArg) -> Self {
        match o {
            ObjectiveArg::ActivationSquared => Objective::ActivationSquared,
            ObjectiveArg::StressSquared => Objective::StressSquared,
        }
    }
}

/// `sitstand reproduce`.
#[derive(Debug, Args)]
pub struct ReproduceArgs {
    #[command(flatten)]
    pub config: ConfigArg,
    #[command(flatten)]
    pub out: ResultsOutArg,
    #[command(flatten)]
    pub threads: ThreadsArg,
}

/// `sitstand movement`.
#[derive(Debug, Args)]
pub struct MovementArgs {
    #[command(flatten)]
    pub posture: PostureArgs,
    #[command(flatten)]
    pub config: ConfigArg,
    #[command(flatten)]
    pub objective: ObjectiveArgs,
    #[command(flatten)]
    pub out: OutArg,
}

/// `sitstand sensitivity`.
#[derive(Debug, Args)]
pub struct SensitivityArgs {
    #[command(flatten)]
    pub config: ConfigArg,
    /// Number of random parameter sets (default: the scenario's, 10 as in the paper).
    #[arg(long, allow_hyphen_values = true)]
    pub trials: Option<u32>,
    /// RNG seed, 0 to 2^63 − 1 (default: the scenario's).
    #[arg(long, allow_hyphen_values = true)]
    pub seed: Option<u64>,
    #[command(flatten)]
    pub shard: TrialsRangeArg,
    #[command(flatten)]
    pub threads: ThreadsArg,
    #[command(flatten)]
    pub out: ResultsOutArg,
    #[command(flatten)]
    pub quiet: QuietArg,
}

/// `sitstand export-opensim`.
#[derive(Debug, Args)]
pub struct ExportArgs {
    #[command(flatten)]
    pub posture: PostureArgs,
    #[command(flatten)]
    pub config: ConfigArg,
    #[command(flatten)]
    pub objective: ObjectiveArgs,
    /// Frame spacing, s (default 0.001, replacing the scenario's: OpenSim's spline
    /// differentiation needs fine sampling at the ends; see docs/opensim.md).
    #[arg(long, allow_hyphen_values = true)]
    pub time_step_s: Option<f64>,
    #[command(flatten)]
    pub out: OutArg,
}

/// `sitstand sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// NAME=FROM:TO:STEP (or NAME=VALUE), NAME any numeric key of `sitstand config`, e.g.
    /// chair.seat_height_m=0.35:0.55:0.05, movement.duration_s=0.5:4:0.25,
    /// muscles.gluteus_maximus.strength_scale=0.4:1:0.2, postures.max_hip_flexion_deg=85:145:5.
    /// Give it twice for a two-parameter grid.
    #[arg(long = "param", value_name = "NAME=FROM:TO:STEP", required = true)]
    pub params: Vec<String>,
    /// Random parameter sets per value (as in `sitstand sensitivity`), for intervals.
    #[arg(long, allow_hyphen_values = true)]
    pub trials: Option<u32>,
    #[command(flatten)]
    pub shard: TrialsRangeArg,
    #[command(flatten)]
    pub config: ConfigArg,
    #[command(flatten)]
    pub out: OutArg,
    #[command(flatten)]
    pub threads: ThreadsArg,
    /// Keep chair.hip_above_seat_m constant when body.height_m changes (default: scale it with
    /// height, like every other body length).
    #[arg(long)]
    pub fixed_hip_offset: bool,
    #[command(flatten)]
    pub quiet: QuietArg,
}

/// `sitstand advise`.
#[derive(Debug, Args)]
pub struct AdviseArgs {
    /// A recording of the person rising (as `sitstand analyze` reads): the seat from its seat-off
    /// hip height, and each rise beside the advice (writes from_motion.json too).
    #[arg(long)]
    pub from_motion: Option<PathBuf>,
    /// With --from-motion: a scaled OpenSim model of the person (mass, thigh and shank).
    #[arg(long, requires = "from_motion")]
    pub model: Option<PathBuf>,
    /// With --from-motion: the recording's ground reactions (as `analyze --grf`), for seat-off
    /// from the force.
    #[arg(long, requires = "from_motion")]
    pub grf: Option<PathBuf>,
    /// With --grf: PREFIX=right|left|seat|both|ignore puts the force file's plate PREFIX there,
    /// whatever its position or name says (as `analyze --plate`); repeatable.
    #[arg(long = "plate", value_name = "PREFIX=ROLE", requires = "grf")]
    pub plate: Vec<String>,
    /// With --from-motion: one rise from this time (s) instead of every rise found.
    #[arg(long, requires = "from_motion", allow_hyphen_values = true)]
    pub from_s: Option<f64>,
    /// … to this time (s).
    #[arg(long, requires = "from_motion", allow_hyphen_values = true)]
    pub to_s: Option<f64>,
    /// Body height, m (default: the scenario's, 1.74).
    #[arg(long, allow_hyphen_values = true)]
    pub height_m: Option<f64>,
    /// Body mass, kg (default: 73.8).
    #[arg(long, allow_hyphen_values = true)]
    pub mass_kg: Option<f64>,
    /// Seat height, m (default: 0.40).
    #[arg(long, allow_hyphen_values = true)]
    pub seat_height_m: Option<f64>,
    /// The most hip flexion the person can reach, degrees (default: no limit).
    #[arg(long, allow_hyphen_values = true)]
    pub max_hip_flexion_deg: Option<f64>,
    /// Movement time from seat-off to standing, s (default: the scenario's, 1.55).
    #[arg(long)]
    pub movement_duration_s: Option<f64>,
    /// GROUP=SCALE: multiplies the maximum force of a muscle group (all, hip_extensors,
    /// knee_extensors, plantarflexors, or one muscle such as gluteus_maximus); repeatable.
    #[arg(long = "strength", value_name = "GROUP=SCALE")]
    pub strength: Vec<String>,
    /// Random model-parameter sets (muscle size, moment arms, force–length properties, drawn as
    /// in `sitstand sensitivity`) the advised movement is solved under, for the 5–95 % interval
    /// of its peak force and how many of them can perform it (default: 100; 0 = no interval).
    #[arg(long, allow_hyphen_values = true)]
    pub trials: Option<u32>,
    #[command(flatten)]
    pub objective: ObjectiveArgs,
    /// Step of the fine search around the best grid movements: hip position, cm (default: 0.25,
    /// or the grid's step when finer; allowed: 1/10 of the grid's step up to that step).
    #[arg(long, allow_hyphen_values = true)]
    pub fine_step_cm: Option<f64>,
    /// … and trunk lean, degrees (default and range likewise).
    #[arg(long, allow_hyphen_values = true)]
    pub fine_step_deg: Option<f64>,
    /// Search the whole fine lattice instead of refining around the best grid movements.
    #[arg(long)]
    pub exhaustive: bool,
    /// Keep chair.hip_above_seat_m constant when --height-m changes it (default: scale it).
    #[arg(long)]
    pub fixed_hip_offset: bool,
    #[command(flatten)]
    pub config: ConfigArg,
    #[command(flatten)]
    pub out: OutArg,
    #[command(flatten)]
    pub threads: ThreadsArg,
}

/// `sitstand analyze`.
#[derive(Debug, Args)]
pub struct AnalyzeArgs {
    /// Motion files, a video's keypoint files (sitstand's CSV or JSON, Sports2D/Pose2Sim .trc,
    /// a folder of OpenPose *_keypoints.json; recognised by content, docs/video.md), or folders
    /// of them (every .mot/.sto/.trc and keypoint file inside, recursively; NAME_grf.mot or
    /// NAME_grf.sto beside NAME.mot is its force file). Writes one folder per recording under
    /// --out, and recordings.csv and recordings.html. Every recording that succeeds is written;
    /// each one that fails is listed with its reason (status `failed` in recordings.csv). Exit
    /// status: 0 every recording analysed; 3 some failed, the others written; 2 none analysed or
    /// bad input, nothing written.
    #[arg(value_name = "FILES_OR_FOLDERS")]
    pub inputs: Vec<std::path::PathBuf>,
    /// One motion file, its results straight into --out (instead of FILES_OR_FOLDERS).
    #[arg(long, conflicts_with = "inputs")]
    pub motion: Option<PathBuf>,
    /// Ground reactions (OpenSim external-loads .mot/.sto, any number of plates) for one
    /// recording: seat-off from the force, bottom-up inverse dynamics beside sitstand's, and the
    /// residual. Each plate goes to the foot or seat its centre of pressure lies under; empty
    /// plates are ignored (docs/measured.md).
    #[arg(long)]
    pub grf: Option<PathBuf>,
    /// The person's own OpenSim static optimisation for one recording: its JointReaction
    /// result (`…_ReactionLoads.sto`, forces hip_r_on_…_fx/fy/fz and hip_l_…): each rise's peak
    /// hip reaction there goes beside sitstand's and the implants' range.
    #[arg(long, value_name = "FILE")]
    pub opensim_joint_reaction: Option<PathBuf>,
    /// PREFIX=right|left|seat|both|ignore: puts the force file's plate PREFIX (e.g.
    /// ground_force_3) there, whatever its position or name says; repeatable. Applies to every
    /// force file of the run.
    #[arg(long = "plate", value_name = "PREFIX=ROLE")]
    pub plate: Vec<String>,
    /// A scaled OpenSim model of the person (total mass; thigh and shank from joint centres).
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Body height, m (default: the scenario's, or estimated from --model).
    #[arg(long, allow_hyphen_values = true)]
    pub height_m: Option<f64>,
    /// Body mass, kg (default: the scenario's, or --model's).
    #[arg(long, allow_hyphen_values = true)]
    pub mass_kg: Option<f64>,
    /// Analyse one rise from this time (s) instead of finding the rises.
    #[arg(long, allow_hyphen_values = true)]
    pub from_s: Option<f64>,
    /// … to this time (s).
    #[arg(long, allow_hyphen_values = true)]
    pub to_s: Option<f64>,
    /// Random parameter sets for the interval of each peak contact force (default: the
    /// scenario's sensitivity.trials; 0 = none).
    #[arg(long, allow_hyphen_values = true)]
    pub trials: Option<u32>,
    /// No per-rise figures (the recordings page keeps its own).
    #[arg(long)]
    pub no_figures: bool,
    #[command(flatten)]
    pub video: VideoArgs,
    #[command(flatten)]
    pub config: ConfigArg,
    #[command(flatten)]
    pub objective: ObjectiveArgs,
    #[command(flatten)]
    pub out: OutArg,
    #[command(flatten)]
    pub threads: ThreadsArg,
}

/// How a video's keypoints are read (keypoint files only; docs/video.md).
#[derive(Debug, Clone, Args)]
pub struct VideoArgs {
    /// The side of the person to analyse in keypoint files (default: the one nearer the
    /// camera, by the pose estimator's visibility).
    #[arg(long, value_enum)]
    pub side: Option<SideArg>,
    /// Frame rate of OpenPose frames, Hz (their files carry no time).
    #[arg(long, allow_hyphen_values = true)]
    pub frame_rate_hz: Option<f64>,
    /// Low-pass cutoff of keypoints' angles, Hz (default 4, or the scenario's
    /// analyze.lowpass_cutoff_hz when lower).
    #[arg(long, allow_hyphen_values = true)]
    pub keypoint_cutoff_hz: Option<f64>,
}

impl VideoArgs {
    pub fn options(&self) -> sitstand::api::VideoOptions {
        sitstand::api::VideoOptions {
            side: self.side.map(|s| match s {
                SideArg::Right => sitstand::api::Side::Right,
                SideArg::Left => sitstand::api::Side::Left,
            }),
            frame_rate_hz: self.frame_rate_hz,
            lowpass_cutoff_hz: self.keypoint_cutoff_hz,
        }
    }
}

/// A side of the body.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SideArg {
    Right,
    Left,
}

/// `sitstand serve`.
#[derive(Debug, Args)]
pub struct ServeArgs {
    /// Address to listen on. The default answers this machine only; any other address (e.g.
    /// 0.0.0.0) makes the application reachable from the network (a warning says so).
    #[arg(long, default_value = "127.0.0.1")]
    pub bind: std::net::IpAddr,
    /// Port (0: any free port; the URL printed says which).
    #[arg(long, default_value_t = 8080)]
    pub port: u16,
    /// Computations running at once (default: one per core).
    #[arg(long)]
    pub workers: Option<usize>,
    /// Requests waiting beyond those running; more are answered 503 (busy) with Retry-After.
    #[arg(long, default_value_t = 32)]
    pub queue: usize,
    /// Time limit of one request in seconds, waiting included.
    #[arg(long, default_value_t = 20.0)]
    pub time_limit_s: f64,
    /// Largest recording upload, MB (motion and force files together).
    #[arg(long, default_value_t = 32.0)]
    pub max_upload_mb: f64,
    /// Memory for answers to identical requests, MB (0: no cache). Nothing is kept on disk.
    #[arg(long, default_value_t = 64.0)]
    pub cache_mb: f64,
    /// Largest body of POST /api/keypoints (a video's keypoints from the recording page), MB.
    #[arg(long, default_value_t = 16.0)]
    pub max_keypoints_mb: f64,
    /// Folder of @mediapipe/pose's files for the recording page's videos (scripts/pose-assets.sh
    /// fills it). Default: $SITSTAND_POSE_ASSETS, else pose-assets/ beside the executable.
    #[arg(long, value_name = "DIR")]
    pub pose_assets: Option<std::path::PathBuf>,
    #[command(flatten)]
    pub threads: ThreadsArg,
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    /// Issue 13, point 7: no `--help` line without a description, in any command.
    #[test]
    fn every_command_and_argument_has_a_description() {
        fn walk(cmd: &clap::Command, path: &str, missing: &mut Vec<String>) {
            for a in cmd.get_arguments() {
                let id = a.get_id().as_str();
                if matches!(id, "help" | "version") {
                    continue;
                }
                let help = a.get_help().map(|h| h.to_string()).unwrap_or_default();
                if help.trim().is_empty() {
                    missing.push(format!("{path} --{id}"));
                }
            }
            for sub in cmd.get_subcommands() {
                if sub.get_name() == "help" {
                    continue;
                }
                let about = sub.get_about().map(|h| h.to_string()).unwrap_or_default();
                if about.trim().is_empty() {
                    missing.push(format!("{path} {}", sub.get_name()));
                }
                walk(sub, &format!("{path} {}", sub.get_name()), missing);
            }
        }
        let cmd = super::Cli::command();
        cmd.clone().debug_assert();
        let mut missing = Vec::new();
        walk(&cmd, "sitstand", &mut missing);
        assert!(missing.is_empty(), "without a description: {missing:?}");
    }
}
