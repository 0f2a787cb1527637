//! Best-of-N timing of the `frame_qp` bench set, for before/after comparisons on a loaded
//! machine, where criterion's means swing with the other processes but the fastest pass of many
//! stays put; and a fixed amount of work for instruction counts.
//!
//! ```text
//! cargo run --release -p sitstand-qp --example best_of [-- <passes>]
//! valgrind --tool=cachegrind --cache-sim=no target/release/examples/best_of 20
//! ```
//!
//! The set is the bench's: 200 realistic sit-to-stand frames (seed 2018, 100 per objective, J1
//! and J2, about 13 % infeasible). Each pass solves the whole set once cold (warm starts off)
//! and once warm-started in sequence; the fastest pass of each kind is printed per frame.
#![allow(clippy::needless_range_loop, dead_code)]
#[path = "../tests/common/mod.rs"]
mod common;

use common::*;
use sitstand_qp::{Settings, Solver};
use std::hint::black_box;
use std::time::Instant;

fn main() {
    let passes: usize = match std::env::args().nth(1) {
        None => 1000,
        Some(s) => s.parse().unwrap_or_else(|_| {
            eprintln!("usage: best_of [passes]");
            std::process::exit(2)
        }),
    };
    let mut rng = rng_from(2018);
    let mut set = Vec::new();
    for obj in [Objective::J1, Objective::J2] {
        for _ in 0..100 {
            set.push(sts_problem(&mut rng, obj));
        }
    }
    let cold_settings = Settings {
        warm_start: false,
        ..Settings::default()
    };
    let (mut best_cold, mut best_warm) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..passes {
        for (settings, best) in [
            (cold_settings, &mut best_cold),
            (Settings::default(), &mut best_warm),
        ] {
            let mut solver = Solver::<3, 8>::new(settings).expect("valid settings");
            let t = Instant::now();
            for p in &set {
                black_box(solver.solve(black_box(p)).expect("well-formed problem"));
            }
            *best = best.min(t.elapsed().as_secs_f64());
        }
    }
    let per_frame_us = |s: f64| s / set.len() as f64 * 1e6;
    println!(
        "best of {passes} passes over {} frames: cold {:.3} µs per frame, warm-started {:.3} µs",
        set.len(),
        per_frame_us(best_cold),
        per_frame_us(best_warm)
    );
}
