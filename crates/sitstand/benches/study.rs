//! The nominal study and a sensitivity trial, timed (`cargo bench -p sitstand --bench study`).
//! `nominal_study_both_objectives` is the study's solve (grid, filters, kinematics, inverse
//! dynamics, both objectives in one pass, the report's curves recorded on the way).

use std::sync::atomic::AtomicBool;

use criterion::{criterion_group, criterion_main, Criterion};
use sitstand::config::{Objective, Scenario};
use sitstand::control::Control;
use sitstand::muscle::table::MuscleTable;
use sitstand::muscle::MuscleParameters;
use sitstand::study::nominal::solve_all;
use sitstand::study::solve::{ObjectiveSet, Stop};
use sitstand::study::{NominalStudy, PreparedStudy, StudyResults};

fn benches(c: &mut Criterion) {
    let scenario = Scenario::paper_default();
    let table = MuscleTable::embedded_default();
    let prepared = PreparedStudy::new(&scenario, &table);
    let params = MuscleParameters::from_scenario(&scenario);
    let mut g = c.benchmark_group("study");
    g.sample_size(20);
    g.bench_function("nominal_study_both_objectives", |b| {
        b.iter(|| NominalStudy::run(&scenario, &table))
    });
    // Everything `sitstand reproduce` computes before drawing: the study, its summary and
    // comparison, the featured movements frame by frame (StudyResults).
    g.bench_function("run_study_results", |b| {
        b.iter(|| StudyResults::run(&scenario, &table, &Control::default()).unwrap())
    });
    g.bench_function("prepare", |b| {
        b.iter(|| PreparedStudy::new(&scenario, &table))
    });
    for obj in Objective::ALL {
        g.bench_function(format!("solve_all_{}", obj.key()), |b| {
            b.iter(|| solve_all(&prepared, &params, ObjectiveSet::single(obj), Stop::Never))
        });
    }
    // Both objectives in one pass (F_MAX once per frame) against the two passes above.
    g.bench_function("solve_all_both_objectives_one_pass", |b| {
        b.iter(|| solve_all(&prepared, &params, ObjectiveSet::all(), Stop::Never))
    });
    g.bench_function("sensitivity_trial_both_objectives", |b| {
        b.iter(|| {
            sitstand::sensitivity::run(&prepared, &params, 1, &|_| {}, &AtomicBool::new(false))
        })
    });
    g.finish();
}

criterion_group!(study, benches);
criterion_main!(study);
