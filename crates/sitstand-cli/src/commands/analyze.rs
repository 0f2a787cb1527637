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

use sitstand::api::{Control, RunId, Staging};
use sitstand::interop::osim_read::read_osim;
use sitstand::interop::sto::{Layout, StoLimits, StoTable};
use sitstand::muscle::table::MuscleTable;
use sitstand::output::OutputSet;
use sitstand::recording::analysis::{
    analyze_recording, AnalysisOptions, RecordingAnalysis, RecordingError, RecordingInput,
};
use sitstand::recording::phases::SeatOffRule;
use sitstand::recording::{person, Person};

use super::recording_files::{recording_output, rows, RiseRow, Source};
use super::recordings_page::page;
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
}

fn read_table(path: &Path, what: &str) -> Result<(StoTable, Layout)> {
    let shown = path.display();
    // Bounded, regular files only (sitstand::input); a force file may hold more rows.
    let (limit, rows) = if what == "force" {
        (&sitstand::input::FORCE, &StoLimits::FORCE)
    } else {
        (&sitstand::input::MOTION, &StoLimits::MOTION)
    };
    let text =
        sitstand::input::read_text(path, limit).map_err(|e| Failure::Input(e.to_string()))?;
    StoTable::parse_limited(&text, rows)
        .map_err(|e| Failure::Input(format!("{what} file '{shown}', {e}")))
}

/// An OpenSim model file, bounded (sitstand::input).
fn read_model(path: &Path) -> Result<sitstand::interop::osim_read::OsimBody> {
    let text = sitstand::input::read_text(path, &sitstand::input::MODEL)
        .map_err(|e| Failure::Input(e.to_string()))?;
    read_osim(&text).map_err(|e| Failure::Input(format!("model file '{}': {e}", path.display())))
}

/// The message of an analysis error, naming the file it is about.
fn describe(e: &RecordingError, job: &Job) -> String {
    let (what, path) = if e.in_force_file() {
        ("force", job.grf.as_deref().unwrap_or(&job.motion))
    } else {
        ("motion", job.motion.as_path())
    };
    let text = e.to_string();
    let sep = if text.starts_with("line ") {
        ", "
    } else {
        ": "
    };
    format!("{what} file '{}'{sep}{text}", path.display())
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
    person: &Person,
    table: &MuscleTable,
    options: &AnalysisOptions,
    figures: bool,
) -> Result<Done> {
    let motion = read_table(&job.motion, "motion")?;
    let grf = job
        .grf
        .as_deref()
        .map(|g| read_table(g, "force"))
        .transpose()?;
    let a: RecordingAnalysis = analyze_recording(
        person,
        table,
        &RecordingInput {
            motion: &motion.0,
            motion_layout: &motion.1,
            grf: grf.as_ref().map(|(t, l)| (t, l)),
        },
        options,
    )
    .map_err(|e| Failure::Input(describe(&e, job)))?;
    let motion_file = job.motion.display().to_string();
    let grf_file = job.grf.as_ref().map(|g| g.display().to_string());
    let source = Source {
        name: &job.name,
        motion_file: &motion_file,
        grf_file: grf_file.as_deref(),
        table_name: &motion.0.name,
        in_degrees: motion.0.in_degrees,
    };
    let files = recording_output(&source, person, table, &a, figures)?;
    let r = rows(&source, &a);
    let mass = a.body.mass_kg;
    let mut line = format!(
        "{}: {} ({}), {} frames at {:.1} Hz, {} rise(s)",
        job.name,
        a.mapping.set.key(),
        a.mapping.chosen_by,
        a.kinematics.time_s.len(),
        a.kinematics.sample_rate_hz,
        a.rises.len()
    );
    for rise in &a.rises {
        let rule = match rise.phase.rule {
            SeatOffRule::HipSpeed => "from the hip's speed",
            SeatOffRule::SeatShare => "from the force file",
            SeatOffRule::Given => "given",
        };
        line.push_str(&format!(
            "\n  rise {}: seat-off {:.2} s ({rule}), end {:.2} s{};",
            rise.index,
            rise.phase.seat_off_s,
            rise.phase.end_s,
            if rise.frames_before_seat_off > 0 {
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
                " {} {}",
                leg.side.key(),
                if o.feasible {
                    format!("peak HJCF {:.1} N/kg", o.peak_hjcf_n / mass)
                } else {
                    format!("not solvable in {} frames", o.infeasible_frames)
                }
            ));
        }
    }
    let warnings = a
        .warnings
        .iter()
        .chain(a.rises.iter().flat_map(|r| r.warnings.iter()))
        .cloned()
        .collect();
    Ok(Done {
        files,
        rows: r,
        warnings,
        line,
    })
}

fn is_motion(p: &Path) -> bool {
    p.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("mot") || e.eq_ignore_ascii_case("sto"))
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) -> Result<()> {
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
            "no motion files (.mot or .sto) in the given files and folders".into(),
        ));
    }
    Ok(jobs)
}

/// The person of `--height-m`, `--mass-kg` and `--model`.
fn the_person(a: &AnalyzeArgs) -> Result<Person> {
    let base = load_scenario(a.config.config.as_deref())?;
    let model = match &a.model {
        Some(path) => Some((path.display().to_string(), read_model(path)?)),
        None => None,
    };
    person(
        &base,
        a.height_m,
        a.mass_kg,
        model.as_ref().map(|(p, m)| (p.as_str(), m)),
    )
    .map_err(|e| {
        Failure::Input(format!(
            "the person (--height-m, --mass-kg{}): {e}",
            if a.model.is_some() { ", --model" } else { "" }
        ))
    })
}

pub fn run(a: AnalyzeArgs) -> Result<()> {
    let person = the_person(&a)?;
    let table =
        sitstand::study::load_table(&person.scenario).map_err(|e| Failure::Input(e.to_string()))?;
    set_threads(a.threads.threads)?;
    let trials = a.trials.unwrap_or(person.scenario.sensitivity.trials);
    if trials > 10_000 {
        return Err(Failure::Input(format!(
            "--trials {trials} is out of range; allowed: 0..=10000"
        )));
    }
    for (name, v) in [("--from-s", a.from_s), ("--to-s", a.to_s)] {
        if v.is_some_and(|v| !v.is_finite()) {
            return Err(Failure::Input(format!(
                "{name} must be a finite time in seconds"
            )));
        }
    }
    let options = AnalysisOptions {
        objective: a.objective.objective.into(),
        trials,
        from_s: a.from_s,
        to_s: a.to_s,
        paper_map: true,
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
        "trials": trials,
        "objective": options.objective,
        "figures": figures,
    });
    let dest = destination(
        &a.out.out,
        a.out.overwrite,
        RunId::new("analyze", &person.scenario, &request),
    )?;
    match (&a.motion, a.inputs.is_empty()) {
        (Some(m), true) => {
            let job = Job {
                name: stem(m),
                motion: m.clone(),
                grf: a.grf.clone(),
            };
            let done = analyse(&job, &person, &table, &options, figures)?;
            commit(&done.files, &dest)?;
            for w in &done.warnings {
                eprintln!("sitstand: warning: {}: {w}", job.name);
            }
            println!("{}", done.line);
            Ok(())
        }
        (None, false) => batch(&a, &dest, &person, &table, &options, figures),
        _ => Err(Failure::Input(
            "give the recordings as FILES_OR_FOLDERS, or one with --motion FILE".into(),
        )),
    }
}

/// A recording written to the staging folder: what the summary needs of it.
struct Staged {
    rows: Vec<RiseRow>,
    warnings: Vec<String>,
    line: String,
}

fn batch(
    a: &AnalyzeArgs,
    dest: &sitstand::api::Destination,
    person: &Person,
    table: &MuscleTable,
    options: &AnalysisOptions,
    figures: bool,
) -> Result<()> {
    let mut jobs = collect(&a.inputs)?;
    if let Some(g) = &a.grf {
        if jobs.len() != 1 {
            return Err(Failure::Input(format!(
                "--grf is for one recording ({} given); name force files NAME_grf.mot beside NAME.mot instead",
                jobs.len()
            )));
        }
        jobs[0].grf = Some(g.clone());
    }
    let stop = interrupt_flag();
    // Every recording's files go to the result folder's staging area as they are made; the
    // folder replaces --out as a whole, with its manifest, once every recording has succeeded
    // (sitstand::output::Staging).
    let staging = Staging::begin(dest)?;
    let bar = progress_bar("recordings", false);
    bar.set_length(jobs.len() as u64);
    let results: Vec<Result<Staged>> = jobs
        .par_iter()
        .map(|job| {
            if stop.load(Ordering::SeqCst) {
                return Err(Failure::Interrupted);
            }
            let done = analyse(job, person, table, options, figures)?;
            for rel in done.files.paths() {
                let bytes = done.files.get(rel).expect("a listed file");
                staging.add(&Path::new(&job.name).join(rel), bytes)?;
            }
            bar.inc(1);
            Ok(Staged {
                rows: done.rows,
                warnings: done.warnings,
                line: done.line,
            })
        })
        .collect();
    bar.finish_and_clear();
    let failures: Vec<&Failure> = results.iter().filter_map(|r| r.as_ref().err()).collect();
    if !failures.is_empty() {
        drop(staging);
        if stop.load(Ordering::SeqCst) {
            return Err(Failure::Interrupted);
        }
        let input = failures.iter().any(|f| matches!(f, Failure::Input(_)));
        let text = failures
            .iter()
            .map(|f| f.message())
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
    for (job, r) in jobs.iter().zip(results) {
        let Staged {
            rows,
            warnings: w,
            line,
        } = r.expect("failures handled above");
        all_rows.extend(rows);
        for w in w {
            eprintln!("sitstand: warning: {}: {w}", job.name);
            warnings.push((job.name.clone(), w));
        }
        println!("{line}");
    }
    let files = page(&all_rows, &warnings)?;
    for rel in files.paths() {
        staging.add(rel, files.get(rel).expect("a listed file"))?;
    }
    staging.commit(&Control::default().with_cancel(&stop))?;
    eprintln!(
        "wrote {} recording folder(s) under {}",
        jobs.len(),
        a.out.out.display()
    );
    Ok(())
}

/// `advise --from-motion`: the person (height, mass, model) and the analysed recording.
pub fn recording_for_advice(
    base: &sitstand::config::Scenario,
    motion: &Path,
    model: Option<&Path>,
    request: &sitstand::whatif::AdviceRequest,
) -> Result<(Person, MuscleTable, RecordingAnalysis)> {
    let model = model
        .map(
            |path| -> Result<(String, sitstand::interop::osim_read::OsimBody)> {
                Ok((path.display().to_string(), read_model(path)?))
            },
        )
        .transpose()?;
    let person = person(
        base,
        request.height_m,
        request.mass_kg,
        model.as_ref().map(|(p, m)| (p.as_str(), m)),
    )
    .map_err(|e| Failure::Input(format!("the person (--height-m, --mass-kg, --model): {e}")))?;
    let table =
        sitstand::study::load_table(&person.scenario).map_err(|e| Failure::Input(e.to_string()))?;
    let job = Job {
        name: stem(motion),
        motion: motion.to_path_buf(),
        grf: None,
    };
    let m = read_table(motion, "motion")?;
    let a = analyze_recording(
        &person,
        &table,
        &RecordingInput {
            motion: &m.0,
            motion_layout: &m.1,
            grf: None,
        },
        &AnalysisOptions {
            objective: request.objective,
            trials: 0,
            from_s: None,
            to_s: None,
            paper_map: false,
        },
    )
    .map_err(|e| Failure::Input(describe(&e, &job)))?;
    for w in a
        .warnings
        .iter()
        .chain(a.rises.iter().flat_map(|r| r.warnings.iter()))
    {
        eprintln!("sitstand: warning: {}: {w}", job.name);
    }
    Ok((person, table, a))
}
