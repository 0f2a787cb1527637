//! Optional reserve torques: off by default (the paper has none); when on, every frame becomes
//! solvable, and movements the muscles could already perform barely use them.

use sitstand::config::{Objective, Scenario};
use sitstand::muscle::table::MuscleTable;
use sitstand::muscle::MuscleParameters;
use sitstand::study::nominal::{column, solve_all};
use sitstand::study::solve::{ObjectiveSet, Stop};
use sitstand::study::PreparedStudy;

#[test]
fn reserves_make_every_movement_solvable_without_changing_the_solvable_ones() {
    let table = MuscleTable::embedded_default();
    let off = Scenario::paper_default();
    assert!(!off.optimisation.reserves_enabled);
    let on =
        Scenario::from_overrides_str("[optimisation]\nreserves_enabled = true\n", "t").unwrap();
    let (p_off, p_on) = (
        PreparedStudy::new(&off, &table),
        PreparedStudy::new(&on, &table),
    );
    let params = MuscleParameters::from_scenario(&off);
    for objective in Objective::ALL {
        let one = ObjectiveSet::single(objective);
        let without = column(&solve_all(&p_off, &params, one, Stop::Never), 0);
        let with = column(&solve_all(&p_on, &params, one, Stop::Never), 0);
        assert!(
            without.iter().any(|o| !o.feasible),
            "the nominal study has unsolvable movements"
        );
        assert!(
            with.iter().all(|o| o.feasible),
            "{objective:?}: reserves leave a frame unsolved"
        );
        for (a, b) in without.iter().zip(&with) {
            if a.feasible {
                let rel = (a.peak_hjcf_n - b.peak_hjcf_n).abs() / a.peak_hjcf_n;
                assert!(
                    rel < 1e-3,
                    "{objective:?}: peak HJCF moved by {rel:e} with reserves"
                );
            }
        }
    }
}
