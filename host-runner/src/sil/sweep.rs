//! A set of voyages that differ only in the current, run in parallel (rayon): by default the
//! paper's intensity cases (0, 0.5, 1.0, 1.5 m/s toward north, its Table 4 and Fig. 9) and
//! direction cases (1.0 m/s toward N, S, E, W, its Fig. 10).

use rayon::prelude::*;

use std::path::Path;

use crate::record::recorder::{TRACE_FILE, TraceFileError};
use crate::record::{KeepRows, RunOutcome};
use crate::scenario::{CurrentSpec, Scenario};
use crate::sil::session::{RunError, Session};

/// One case of a sweep.
#[derive(Debug, Clone)]
pub struct SweepCase {
    /// Label, e.g. `speed-1.0-toward-000`.
    pub label: String,
    /// The scenario with this case's current.
    pub scenario: Scenario,
}

/// The cases: `speeds` toward north, then each of `directions` at `direction_speed` (a
/// direction case equal to an intensity case is not repeated).
pub fn cases(
    base: &Scenario,
    speeds: &[f64],
    directions_deg: &[f64],
    direction_speed: f64,
) -> Vec<SweepCase> {
    let mut out: Vec<SweepCase> = Vec::new();
    let mut push = |speed: f64, toward_deg: f64| {
        let toward = toward_deg.rem_euclid(360.0);
        // One decimal as in the paper's table, more only when needed (0.95 stays 0.95: two
        // distinct cases never share a label).
        let tenths = format!("{speed:.1}");
        let speed_text = if tenths.parse::<f64>() == Ok(speed) {
            tenths
        } else {
            format!("{speed}")
        };
        let label = format!("speed-{speed_text}-toward-{toward:03.0}");
        if out.iter().any(|c| c.label == label) {
            return;
        }
        let mut scenario = base.clone();
        scenario.current = CurrentSpec {
            speed_mps: speed,
            toward_rad: toward.to_radians(),
        };
        scenario.name = format!("{}-{label}", base.name);
        out.push(SweepCase { label, scenario });
    };
    for &s in speeds {
        push(s, 0.0);
    }
    for &d in directions_deg {
        push(direction_speed, d);
    }
    out
}

/// The grid of track control's acceptance: calm water, then each of [`GRID_SPEEDS_MPS`]
/// toward each of [`GRID_DIRECTIONS_DEG`].
pub fn grid_cases(base: &Scenario) -> Vec<SweepCase> {
    let mut out = cases(base, &[0.0], &[], 0.0);
    for &v in &GRID_SPEEDS_MPS {
        out.extend(cases(base, &[], &GRID_DIRECTIONS_DEG, v));
    }
    out
}

/// Current speeds of the grid, m/s.
pub const GRID_SPEEDS_MPS: [f64; 3] = [0.5, 1.0, 1.5];
/// Directions (toward) of the grid, degrees.
pub const GRID_DIRECTIONS_DEG: [f64; 8] = [0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0];

/// Runs every case in parallel; `done` is called once per finished case (for a progress bar).
/// Results come back in the order of `cases`.
pub fn run(cases: &[SweepCase], done: &(dyn Fn() + Sync)) -> Vec<Result<RunOutcome, RunError>> {
    run_keeping(cases, KeepRows::Bounded, done)
}

/// As [`run`], keeping only each voyage's figures, not its rows ([`KeepRows::None`]: the
/// trace is neither kept nor hashed), for sweeps of many voyages.
pub fn run_figures(
    cases: &[SweepCase],
    done: &(dyn Fn() + Sync),
) -> Vec<Result<RunOutcome, RunError>> {
    run_keeping(cases, KeepRows::None, done)
}

fn run_keeping(
    cases: &[SweepCase],
    keep: KeepRows,
    done: &(dyn Fn() + Sync),
) -> Vec<Result<RunOutcome, RunError>> {
    cases
        .par_iter()
        .map(|c| {
            let r = Session::new(&c.scenario).and_then(|s| s.keeping(keep).run());
            done();
            r
        })
        .collect()
}

/// As [`run`], each case streaming its trace to `dir/<label>/trace.csv` as it runs (D-RUN-65).
pub fn run_to(
    cases: &[SweepCase],
    dir: &Path,
    done: &(dyn Fn() + Sync),
) -> Vec<Result<RunOutcome, RunError>> {
    cases
        .par_iter()
        .map(|c| {
            let case_dir = dir.join(&c.label);
            let r = std::fs::create_dir_all(&case_dir)
                .map_err(|source| {
                    RunError::Trace(TraceFileError {
                        path: case_dir.clone(),
                        source,
                    })
                })
                .and_then(|()| Session::new(&c.scenario))
                .and_then(|s| s.with_trace_file(case_dir.join(TRACE_FILE)).run());
            done();
            r
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_cases_are_the_papers_seven() {
        let base = Scenario::default_berthing();
        let c = cases(
            &base,
            &[0.0, 0.5, 1.0, 1.5],
            &[0.0, 180.0, 90.0, 270.0],
            1.0,
        );
        let labels: Vec<&str> = c.iter().map(|c| c.label.as_str()).collect();
        assert_eq!(
            labels,
            [
                "speed-0.0-toward-000",
                "speed-0.5-toward-000",
                "speed-1.0-toward-000",
                "speed-1.5-toward-000",
                "speed-1.0-toward-180",
                "speed-1.0-toward-090",
                "speed-1.0-toward-270",
            ]
        );
        assert_eq!(c[4].scenario.current.toward_rad, std::f64::consts::PI);
    }

    #[test]
    fn close_speeds_are_distinct_cases() {
        let base = Scenario::default_berthing();
        let c = cases(&base, &[0.9, 0.95, 1.0, 1.05, 1.0], &[], 1.0);
        let labels: Vec<&str> = c.iter().map(|c| c.label.as_str()).collect();
        assert_eq!(
            labels,
            [
                "speed-0.9-toward-000",
                "speed-0.95-toward-000",
                "speed-1.0-toward-000",
                "speed-1.05-toward-000",
            ]
        );
    }

    #[test]
    fn the_grid_is_calm_water_and_eight_directions_at_three_speeds() {
        let c = grid_cases(&Scenario::default_berthing());
        assert_eq!(c.len(), 25);
        assert_eq!(c[0].label, "speed-0.0-toward-000");
        assert_eq!(c[1].label, "speed-0.5-toward-000");
        assert_eq!(c[24].label, "speed-1.5-toward-315");
    }
}
