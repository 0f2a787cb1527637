//! Lines several commands print (their words are the library's: `sitstand::api::text`).

use sitstand::api::MovementResults;

/// The movement's seat-off posture and its objective's outcome: the peak contact force, or why
/// the movement is not solvable.
pub fn outcome(m: &MovementResults) {
    print!(
        "{}",
        sitstand::api::text::movement_text(m.first(), &m.body, &m.scenario.model_line())
    );
}
