//! `sitstand analyze`: recordings (OpenSim motion or storage files of full-body models, OpenCap,
//! or sitstand's exports) through the recording analysis of the library
//! (`sitstand::recording`): every rise, both legs, with the checks and the paper's map. One
//! recording with `--motion FILE` (its folder is `--out`), or many (`FILES_OR_FOLDERS…`: one
//! folder each under `--out`, analysed in parallel, plus `recordings.csv` and
//! `recordings.html`). See docs/measured.md.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;

use rayon::prelude::*;

use sitstand::api::{
    self, Control, Destination, MomentSource, MotionInput, OutputSet, PersonRequest,
    RecordingOptions, RecordingRequest, RecordingResults, RunId, Scenario, Staging, Subject,
};
use sitstand_report::files::{self, RiseRow};

use crate::args::AnalyzeArgs;
use crate::common::{
    commit, destination, interrupt_flag, load_scenario, progress_bar, set_threads, Failure, Result,
};

/// One recording to analyse.
#[derive(Debug, Clone)]
struct Job {
    name: String,
    motion: PathBuf,
    grf: Option<PathBuf>,
    /// `--plate` (for a recording with a force file).
    plates: Vec<api::PlateChoice>,
    /// `--opensim-joint-reaction`: the person's own OpenSim result, beside sitstand's peaks.
    opensim: Option<PathBuf>,
}

impl Job {
    fn request(&self) -> Result<RecordingRequest> {
        Ok(RecordingRequest {
            name: self.name.clone(),
            motion: MotionInput::read_recording(&self.motion)?,
            grf: self
                .grf
                .as_deref()
                .map(|g| MotionInput::read_as(g, "force"))
                .transpose()?,
            plates: if self.grf.is_some() {
                self.plates.clone()
            } else {
                Vec::new()
            },
            opensim_joint_reaction: self
                .opensim
                .as_deref()
                .map(|p| MotionInput::read_as(p, "OpenSim joint reaction"))
                .transpose()?,
        })
    }
}

/// The line printed for a recording.
fn describe(r: &RecordingResults) -> String {
    let a = &r.analysis;
    let mass = a.body.mass_kg;
    let mut line = format!(
        "{}: {} ({}), {} frames at {:.1} Hz, {} rise(s)",
        r.source.name,
        a.mapping.set.key(),
        a.mapping.chosen_by,
        a.kinematics.time_s.len(),
        a.kinematics.sample_rate_hz,
        a.rises.len()
    );
    for p in crate::common::plate_lines(&a.plates) {
        line.push_str(&format!("\n  {p}"));
    }
    if let Some(v) = &r.video {
        line.push_str(&format!(
            "\n  video: {} side ({}), {} of {} frames seen, {:.1} frames/s, roll {:.1}°, {}; angle noise trunk {:.1}°, thigh {:.1}°, shank {:.1}°; low-pass {} Hz",
            v.side.key(),
            v.side_chosen_by,
            v.seen_frames,
            v.frames,
            v.frame_rate_hz,
            v.roll_deg,
            v.obliquity_deg.map_or("obliquity not estimated (the far side is not seen)".to_string(), |o| format!(
                "≈ {o:.0}° from side-on (joint angles within ±{:.1}°)",
                v.expected_joint_error_deg
            )),
            v.noise.trunk_deg,
            v.noise.thigh_deg,
            v.noise.shank_deg,
            v.lowpass_cutoff_hz
        ));
    }
    for rise in &a.rises {
        let rule = rise.phase.rule.describe();
        line.push_str(&format!(
            "\n  rise {}: seat-off {:.2} s ({rule}), end {:.2} s{};",
            rise.index,
            rise.phase.seat_off_s,
            rise.phase.end_s,
            if rise.legs.iter().any(|l| l.moments == MomentSource::BottomUp) {
                format!(
                    "; analysed from the forward lean at {:.2} s, each leg's moments from its force plate",
                    rise.phase.analysis_start_s
                )
            } else if rise.frames_before_seat_off > 0 {
                format!(
                    "; the {} frames since {} are not analysed (up to seat-off the seat carries part of the body)",
                    rise.frames_before_seat_off,
                    if rise.index == 1 { "the start" } else { "the previous rise" }
                )
            } else {
                String::new()
            }
        ));
        for leg in &rise.legs {
            let o = &leg.detail.outcome;
            line.push_str(&format!(
                " {} (seat-off hip flexion {:.1}°, {}) {}",
                leg.side.key(),
                leg.seat_off.hip_flexion_deg,
                if leg.seat_off.in_normal_window {
                    "in the normal window"
                } else {
                    "outside the normal window"
                },
                if o.feasible {
                    format!("peak HJCF {:.1} N/kg", o.peak_hjcf_n / mass)
                } else {
                    format!("not solvable in {} frames", o.infeasible_frames)
                }
            ));
            if let Some(p) = &leg.plausibility {
                let (lo, hi) = p.in_vivo_body_weights;
                line.push_str(&format!(
                    ", after seat-off {:.2} BW ({} the in-vivo {lo}–{hi} BW{})",
                    p.peak_body_weights,
                    p.verdict.key(),
                    p.opensim_peak_body_weights
                        .map_or(String::new(), |o| format!("; OpenSim {o:.2} BW"))
                ));
            }
        }
    }
    line
}

/// What one recording gives: its files, its rows, its warnings and a line to print.
struct Done {
    files: OutputSet,
    rows: Vec<RiseRow>,
    warnings: Vec<String>,
    line: String,
}

fn analyse(
    job: &Job,
    subject: &Subject,
    options: &RecordingOptions,
    figures: bool,
) -> Result<Done> {
    let r = api::analyze_motion(subject, &job.request()?, options)?;
    Ok(Done {
        files: files::analyze(&r, figures)?,
        rows: files::recording_rows(&r),
        warnings: r.warnings(),
        line: describe(&r),
    })
}

/// Whether a file is a recording: a motion or storage file, a `.trc`, or a CSV or JSON file
/// whose beginning is a keypoint file's (`sitstand::recording::keypoints::readers`).
fn is_motion(p: &Path) -> bool {
    let ext = p
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    match ext.as_str() {
        "mot" | "sto" | "trc" => true,
        "csv" | "json" => {
            // `*_keypoints.json` are OpenPose frames: their folder is the recording.
            !api::is_openpose_frame(p) && begins_like_keypoints(p)
        }
        _ => false,
    }
}

/// The first 64 kB of `p` recognised as keypoints.
fn begins_like_keypoints(p: &Path) -> bool {
    use std::io::Read;
    let mut head = Vec::new();
    let ok = std::fs::File::open(p)
        .and_then(|f| f.take(64 * 1024).read_to_end(&mut head))
        .is_ok();
    ok && api::KeypointSeries::looks_like(&String::from_utf8_lossy(&head))
}

/// A folder of OpenPose frames (`*_keypoints.json`): one recording.
fn is_openpose_folder(dir: &Path) -> bool {
    std::fs::read_dir(dir).is_ok_and(|mut entries| {
        entries.any(|e| e.is_ok_and(|e| api::is_openpose_frame(&e.path())))
    })
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) -> Result<()> {
    if is_openpose_folder(dir) {
        out.push(dir.to_path_buf());
        return Ok(());
    }
    let entries = std::fs::read_dir(dir)
        .map_err(|e| Failure::Input(format!("cannot read folder '{}': {e}", dir.display())))?;
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    paths.sort();
    for p in paths {
        if p.is_dir() {
            walk(&p, out)?;
        } else if is_motion(&p) {
            out.push(p);
        }
    }
    Ok(())
}

fn stem(p: &Path) -> String {
    if p.is_dir() {
        return p
            .file_name()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
    }
    p.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// The recordings of FILES_OR_FOLDERS: motion files, each with its `NAME_grf` force file when
/// one lies beside it; names from the file stems, made unique.
fn collect(inputs: &[PathBuf]) -> Result<Vec<Job>> {
    let mut files = Vec::new();
    for i in inputs {
        if i.is_dir() {
            walk(i, &mut files)?;
        } else if i.is_file() {
            files.push(i.clone());
        } else {
            return Err(Failure::Input(format!(
                "'{}' is neither a file nor a folder",
                i.display()
            )));
        }
    }
    let mut seen = BTreeSet::new();
    files.retain(|f| seen.insert(f.clone()));
    let (forces, motions): (Vec<PathBuf>, Vec<PathBuf>) =
        files.into_iter().partition(|f| stem(f).ends_with("_grf"));
    let mut jobs: Vec<Job> = Vec::new();
    let mut names = BTreeSet::new();
    for m in &motions {
        let grf = forces
            .iter()
            .find(|g| g.parent() == m.parent() && stem(g) == format!("{}_grf", stem(m)))
            .cloned();
        let mut name = stem(m);
        if names.contains(&name) {
            let parent = m
                .parent()
                .and_then(|p| p.file_name())
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            name = format!("{parent}_{name}");
        }
        let base = name.clone();
        let mut k = 2;
        while names.contains(&name) {
            name = format!("{base}-{k}");
            k += 1;
        }
        names.insert(name.clone());
        jobs.push(Job {
            name,
            motion: m.clone(),
            grf,
            plates: Vec::new(),
            opensim: None,
        });
    }
    for g in &forces {
        if !jobs.iter().any(|j| j.grf.as_ref() == Some(g)) {
            return Err(Failure::Input(format!(
                "force file '{}' has no motion file beside it (expected '{}.mot' or '.sto' in the same folder)",
                g.display(),
                stem(g).trim_end_matches("_grf")
            )));
        }
    }
    if jobs.is_empty() {
        return Err(Failure::Input(
            "no recordings (.mot or .sto motion files, keypoint files, OpenPose folders) in the given files and folders".into(),
        ));
    }
    Ok(jobs)
}

/// The person of `--height-m`, `--mass-kg` and `--model` on the scenario `base` (shared with
/// `advise --from-motion`, which has loaded it already).
pub fn the_subject(
    base: &Scenario,
    height_m: Option<f64>,
    mass_kg: Option<f64>,
    model: Option<&Path>,
) -> Result<Subject> {
    let model = model
        .map(|m| MotionInput::read_as(m, "model"))
        .transpose()?;
    Ok(api::subject(
        base,
        &PersonRequest {
            height_m,
            mass_kg,
            model,
        },
    )?)
}

pub fn run(a: AnalyzeArgs) -> Result<()> {
    let subject = the_subject(
        &load_scenario(a.config.config.as_deref())?,
        a.height_m,
        a.mass_kg,
        a.model.as_deref(),
    )?;
    set_threads(a.threads.threads)?;
    let plates = crate::common::plate_choices(&a.plate)?;
    let options = RecordingOptions {
        objective: a.objective.objective.into(),
        trials: a.trials,
        from_s: a.from_s,
        to_s: a.to_s,
        paper_map: true,
        video: a.video.options(),
    };
    let figures = !a.no_figures;
    let shown = |p: &Path| p.display().to_string();
    let request = serde_json::json!({
        "inputs": a.inputs.iter().map(|p| shown(p)).collect::<Vec<_>>(),
        "motion": a.motion.as_deref().map(shown),
        "grf": a.grf.as_deref().map(shown),
        "model": a.model.as_deref().map(shown),
        "height_m": a.height_m,
        "mass_kg": a.mass_kg,
        "from_s": a.from_s,
        "to_s": a.to_s,
        "trials": options.trials,
        "objective": options.objective,
        "figures": figures,
    });
    // `--plate` and the video options in the run's identity only when given (runs without
    // them keep theirs).
    let mut request = request;
    for (key, v) in [
        (
            "side",
            a.video
                .side
                .map(|s| serde_json::json!(format!("{s:?}").to_lowercase())),
        ),
        (
            "frame_rate_hz",
            a.video.frame_rate_hz.map(|v| serde_json::json!(v)),
        ),
        (
            "keypoint_cutoff_hz",
            a.video.keypoint_cutoff_hz.map(|v| serde_json::json!(v)),
        ),
    ] {
        if let Some(v) = v {
            request[key] = v;
        }
    }
    if let Some(p) = api::plates_identity(&plates) {
        request["plate"] = p;
    }
    let dest = destination(
        &a.out.out,
        a.out.overwrite,
        RunId::new("analyze", &subject.person.scenario, &request),
    )?;
    match (&a.motion, a.inputs.is_empty()) {
        (Some(m), true) => {
            let job = Job {
                name: stem(m),
                motion: m.clone(),
                grf: a.grf.clone(),
                plates: plates.clone(),
                opensim: a.opensim_joint_reaction.clone(),
            };
            let done = analyse(&job, &subject, &options, figures)?;
            commit(&done.files, &dest)?;
            for w in &done.warnings {
                eprintln!("sitstand: warning: {}: {w}", job.name);
            }
            println!("{}", done.line);
            Ok(())
        }
        (None, false) => batch(&a, &dest, &subject, &options, figures, &plates),
        _ => Err(Failure::Input(
            "give the recordings as FILES_OR_FOLDERS, or one with --motion FILE".into(),
        )),
    }
}

/// A recording of the batch: written to the staging folder (what the summary needs of it), or
/// failed, with its reason.
enum Staged {
    Written {
        rows: Vec<RiseRow>,
        warnings: Vec<String>,
        line: String,
    },
    Failed(Failure),
}

fn batch(
    a: &AnalyzeArgs,
    dest: &Destination,
    subject: &Subject,
    options: &RecordingOptions,
    figures: bool,
    plates: &[api::PlateChoice],
) -> Result<()> {
    let mut jobs = collect(&a.inputs)?;
    for j in &mut jobs {
        j.plates = plates.to_vec();
    }
    if let Some(g) = &a.grf {
        if jobs.len() != 1 {
            return Err(Failure::Input(format!(
                "--grf is for one recording ({} given); name force files NAME_grf.mot beside NAME.mot instead",
                jobs.len()
            )));
        }
        jobs[0].grf = Some(g.clone());
    }
    if let Some(o) = &a.opensim_joint_reaction {
        if jobs.len() != 1 {
            return Err(Failure::Input(format!(
                "--opensim-joint-reaction is for one recording ({} given)",
                jobs.len()
            )));
        }
        jobs[0].opensim = Some(o.clone());
    }
    let stop = interrupt_flag();
    // Every recording that succeeds has its files put in the result folder's staging area as
    // they are made; a recording that fails is listed with its reason. The folder replaces --out
    // as a whole, with its manifest, once every recording is done (sitstand::output::Staging):
    // when at least one succeeded (exit 3 if any failed), never when none did (exit 2).
    let staging = Staging::begin(dest)?;
    let bar = progress_bar("recordings", false);
    bar.set_length(jobs.len() as u64);
    let results: Vec<Result<Staged>> = jobs
        .par_iter()
        .map(|job| {
            if stop.load(Ordering::SeqCst) {
                return Err(Failure::Interrupted);
            }
            let done = match analyse(job, subject, options, figures) {
                Ok(d) => d,
                Err(Failure::Interrupted) => return Err(Failure::Interrupted),
                Err(f) => {
                    bar.inc(1);
                    return Ok(Staged::Failed(f));
                }
            };
            // A recording's files that cannot be staged: a failure while writing, which stops
            // the batch (nothing written), not a bad recording.
            for rel in done.files.paths() {
                let bytes = done.files.get(rel).expect("a listed file");
                staging.add(&Path::new(&job.name).join(rel), bytes)?;
            }
            bar.inc(1);
            Ok(Staged::Written {
                rows: done.rows,
                warnings: done.warnings,
                line: done.line,
            })
        })
        .collect();
    bar.finish_and_clear();
    if stop.load(Ordering::SeqCst) {
        drop(staging);
        return Err(Failure::Interrupted);
    }
    let mut staged = Vec::new();
    for r in results {
        match r {
            Ok(s) => staged.push(s),
            Err(f) => {
                drop(staging);
                return Err(f);
            }
        }
    }
    // (name, message, bad input) of each recording that failed.
    let failures: Vec<(String, String, bool)> = jobs
        .iter()
        .zip(&staged)
        .filter_map(|(j, s)| match s {
            Staged::Failed(f) => {
                Some((j.name.clone(), f.message(), matches!(f, Failure::Input(_))))
            }
            Staged::Written { .. } => None,
        })
        .collect();
    if failures.len() == jobs.len() {
        drop(staging);
        let input = failures.iter().any(|f| f.2);
        let text = failures
            .iter()
            .map(|f| f.1.clone())
            .collect::<Vec<_>>()
            .join("\nsitstand: error: ");
        let text = format!(
            "{text}\nsitstand: error: {} of {} recordings failed; nothing was written",
            failures.len(),
            jobs.len()
        );
        return Err(if input {
            Failure::Input(text)
        } else {
            Failure::Runtime(text)
        });
    }
    let mut all_rows = Vec::new();
    let mut warnings = Vec::new();
    for (job, s) in jobs.iter().zip(staged) {
        match s {
            Staged::Written {
                rows,
                warnings: w,
                line,
            } => {
                all_rows.extend(rows);
                for w in w {
                    eprintln!("sitstand: warning: {}: {w}", job.name);
                    warnings.push((job.name.clone(), w));
                }
                println!("{line}");
            }
            Staged::Failed(f) => {
                all_rows.push(RiseRow::failed(
                    &job.name,
                    &job.motion.display().to_string(),
                    &f.message(),
                ));
                println!("{}: failed: {}", job.name, f.message());
            }
        }
    }
    let files = files::recordings_page(&all_rows, &warnings)?;
    for rel in files.paths() {
        staging.add(rel, files.get(rel).expect("a listed file"))?;
    }
    staging.commit(&Control::default().with_cancel(&stop))?;
    let written = jobs.len() - failures.len();
    eprintln!(
        "wrote {written} recording folder(s) under {}",
        a.out.out.display()
    );
    if failures.is_empty() {
        return Ok(());
    }
    let text = failures
        .iter()
        .map(|(name, message, _)| format!("{name}: {message}"))
        .collect::<Vec<_>>()
        .join("\nsitstand: error: ");
    Err(Failure::Partial(format!(
        "{text}\nsitstand: error: {} of {} recordings failed (status 'failed' in recordings.csv, listed in recordings.html); the other {written} were written",
        failures.len(),
        jobs.len()
    )))
}
