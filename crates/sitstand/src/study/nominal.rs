//! The nominal study \[P\]: every adopted movement solved with every configured objective, all
//! objectives in one pass per movement ([`MovementSolver`]).

use rayon::prelude::*;

use super::curves::{curve_frames, CurveRecorder, StudyCurves};
use super::prepare::PreparedStudy;
use super::solve::{MovementOutcome, MovementSolver, ObjectiveSet, Outcomes, Stop};
use crate::config::{Objective, Scenario};
use crate::control::{Cancelled, Control};
use crate::muscle::table::MuscleTable;
use crate::muscle::MuscleParameters;

/// Outcomes of one objective, one per adopted movement (in [`PreparedStudy::adopted`] order).
#[derive(Debug, Clone)]
pub struct ObjectiveOutcomes {
    pub objective: Objective,
    pub movements: Vec<MovementOutcome>,
}

/// A finished nominal study.
#[derive(Debug, Clone)]
pub struct NominalStudy {
    pub prepared: PreparedStudy,
    pub params: MuscleParameters,
    /// SHA-256 of the muscle table file.
    pub table_digest: String,
    /// Name of the muscle table's source (file name or embedded).
    pub table_name: String,
    pub objectives: Vec<ObjectiveOutcomes>,
    /// The curves the report's movement inspector plays.
    pub curves: StudyCurves,
}

impl NominalStudy {
    /// Prepares and solves a (validated) scenario.
    pub fn run(scenario: &Scenario, table: &MuscleTable) -> NominalStudy {
        Self::run_controlled(scenario, table, &Control::default())
            .expect("a study without a cancellation flag runs to the end")
    }

    /// [`NominalStudy::run`] under run control: cancellation is checked per movement; progress
    /// counts movements prepared, then movements solved (`total` = 2 × adopted movements).
    pub fn run_controlled(
        scenario: &Scenario,
        table: &MuscleTable,
        control: &Control,
    ) -> Result<NominalStudy, Cancelled> {
        let set = ObjectiveSet::of(&scenario.optimisation)
            .expect("a validated scenario lists each objective once");
        let prepared = PreparedStudy::new_controlled(scenario, table, control)?;
        let n = prepared.movements() as u64;
        control.report(n, 2 * n);
        let params = MuscleParameters::from_scenario(scenario);
        let frames = curve_frames(prepared.frames_per_movement);
        let config = &scenario.optimisation;
        let solved: Vec<Option<(Outcomes, _)>> = (0..prepared.movements())
            .into_par_iter()
            .map(|k| {
                if control.is_cancelled() {
                    return None;
                }
                let mut solver = MovementSolver::new(config, set);
                let mut curves = CurveRecorder::new(&frames, set.len());
                let out = solver.solve_visiting(prepared.frames(k), &params, Stop::Never, |v| {
                    curves.visit(&v)
                });
                Some((out, curves.finish(&out)))
            })
            .collect();
        control.check()?;
        let mut objectives: Vec<ObjectiveOutcomes> = set
            .as_slice()
            .iter()
            .map(|&objective| ObjectiveOutcomes {
                objective,
                movements: Vec::with_capacity(solved.len()),
            })
            .collect();
        let mut movement_curves = Vec::with_capacity(solved.len());
        for s in solved {
            let (out, curves) = s.ok_or(Cancelled)?;
            for (o, m) in objectives.iter_mut().zip(out.as_slice()) {
                o.movements.push(*m);
            }
            movement_curves.push(curves);
        }
        control.report(2 * n, 2 * n);
        let times_s = frames
            .iter()
            .map(|&i| scenario.movement.time_s(i))
            .collect();
        Ok(NominalStudy {
            params,
            table_digest: table.digest().to_string(),
            table_name: table.source_name.clone(),
            objectives,
            curves: StudyCurves {
                frames,
                times_s,
                movements: movement_curves,
            },
            prepared,
        })
    }

    /// Outcomes of one objective, if it was run.
    pub fn outcomes(&self, objective: Objective) -> Option<&[MovementOutcome]> {
        self.objectives
            .iter()
            .find(|o| o.objective == objective)
            .map(|o| o.movements.as_slice())
    }
}

/// Solves every adopted movement for a set of objectives and one parameter set, in parallel, one
/// [`MovementSolver`] per movement (warm starts never cross movements), so results are identical
/// whatever the thread count. One [`Outcomes`] per adopted movement.
pub fn solve_all(
    prepared: &PreparedStudy,
    params: &MuscleParameters,
    objectives: ObjectiveSet,
    stop: Stop,
) -> Vec<Outcomes> {
    let config = &prepared.scenario.optimisation;
    (0..prepared.movements())
        .into_par_iter()
        .map(|k| MovementSolver::new(config, objectives).solve(prepared.frames(k), params, stop))
        .collect()
}

/// The outcomes of objective number `o` of the set [`solve_all`] solved.
pub fn column(outcomes: &[Outcomes], o: usize) -> Vec<MovementOutcome> {
    outcomes.iter().map(|x| x.as_slice()[o]).collect()
}
