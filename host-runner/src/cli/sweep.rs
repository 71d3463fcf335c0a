//! `host-runner sweep`: voyages that differ in the current, in parallel, as one table.

use std::io::Write;

use super::args::SweepArgs;
use super::berth::scenario_from;
use super::error::CliError;
use crate::geometry::compass;
use crate::link::LinkSpec;
use crate::record::Summary;
use crate::scenario::ScenarioError;
use crate::sil::generated;
use crate::sil::sweep::{self, SweepCase};

/// `host-runner sweep`; real links are refused, one external autopilot serves one case
/// (D-RUN-12).
pub fn run(a: &SweepArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let mut base = scenario_from(a.scenario.as_deref())?;
    if let Some(l) = &a.link {
        if !matches!(l, LinkSpec::Mem | LinkSpec::InProcess) {
            return Err(ScenarioError::Invalid {
                field: "--link".into(),
                reason: format!(
                    "a sweep runs cases in parallel; `{l}` can serve only one (use mem or inproc)"
                ),
            }
            .into());
        }
        base.link.spec = l.clone();
    }
    if let Some(g) = a.guidance {
        base.autopilot.track.guidance_law = g.into();
    }
    if let Some(f) = a.faults {
        base.link.faults = f;
    }
    if let Some(seed) = a.seed {
        base.sim.seed = seed;
    }
    let cases = if a.grid {
        sweep::grid_cases(&base)
    } else if let Some(n) = a.generated {
        generated::generated_cases(&base, n as usize, a.route_seed, a.max_current)
    } else {
        sweep::cases(&base, &a.speeds, &a.directions, a.direction_speed)
    };
    let bar = indicatif::ProgressBar::new(cases.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} cases, {elapsed}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar.set_prefix("sweep");
    let results = match &a.out {
        Some(dir) => sweep::run_to(&cases, dir, &|| bar.inc(1)),
        // Many generated voyages: their figures only, not their rows (D-RUN-65).
        None if a.generated.is_some() => sweep::run_figures(&cases, &|| bar.inc(1)),
        None => sweep::run(&cases, &|| bar.inc(1)),
    };
    bar.finish_and_clear();

    let mut rows = Vec::new();
    let mut failed = 0;
    for (case, r) in cases.into_iter().zip(results) {
        let summary = match r {
            Ok(outcome) => {
                if outcome.divergence.is_some() {
                    // Reported in its row; a diverged case is a failed case.
                    failed += 1;
                }
                if let Some(dir) = &a.out {
                    crate::output::write_run(
                        &dir.join(&case.label),
                        &case.scenario,
                        &outcome,
                        true,
                    )?;
                }
                Ok(Summary::new(&case.scenario, &outcome))
            }
            Err(e) => {
                failed += 1;
                Err(e.to_string())
            }
        };
        rows.push((case, summary));
    }
    if a.json {
        for (case, s) in &rows {
            match s {
                Ok(s) => writeln!(out, "{}", s.to_json())?,
                Err(e) => writeln!(
                    out,
                    "{}",
                    serde_json::json!({ "scenario": case.scenario.name, "error": e })
                )?,
            }
        }
    } else if a.generated.is_some() {
        write!(out, "{}", generated_table(&rows))?;
    } else {
        write!(out, "{}", table(&rows))?;
    }
    if failed > 0 {
        return Err(CliError::Sweep {
            failed,
            total: rows.len(),
        });
    }
    Ok(())
}

/// The table in the form of the paper's Table 4 (one row per case).
pub fn table(rows: &[(SweepCase, Result<Summary, String>)]) -> String {
    let mut s = String::new();
    s.push_str("Cross-track errors (eq. 21-23; XTE = deviation from the route path) of the voyage from the initial point to the berth (the paper's Table 4).\n\n");
    s.push_str("| V_c (m/s) | toward | Max XTE (m) | RMSE (m) | MAE (m) | track Max XTE (m) | track MAE (m) | to berth (s) | arrived | stop reason | duration (s) |\n");
    s.push_str("|---:|:---:|---:|---:|---:|---:|---:|---:|:---:|:---|---:|\n");
    for (case, r) in rows {
        let c = case.scenario.current;
        let toward = c.toward_rad.to_degrees();
        match r {
            Ok(m) => s.push_str(&format!(
                "| {:.1} | {} ({:03.0}°) | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {} | {} | {} | {:.0} |\n",
                c.speed_mps,
                compass(toward),
                toward,
                m.voyage_max_xte_m,
                m.voyage_rmse_m,
                m.voyage_mae_m,
                m.track_max_xte_m,
                m.track_mae_m,
                m.reached_berth_s
                    .map_or("never".to_string(), |t| format!("{t:.0}")),
                if m.arrived { "yes" } else { "no" },
                m.stop_reason,
                m.duration_s,
            )),
            Err(e) => s.push_str(&format!(
                "| {:.1} | {} ({:03.0}°) | error: {e} |\n",
                c.speed_mps,
                compass(toward),
                toward
            )),
        }
    }
    s
}

/// Bands of current speed in the summary of generated cases, m/s (upper bounds).
const CURRENT_BANDS_MPS: [f64; 4] = [0.1, 0.5, 1.0, f64::INFINITY];

/// The table of generated cases (one row per route), then arrivals by band of current speed.
pub fn generated_table(rows: &[(SweepCase, Result<Summary, String>)]) -> String {
    let mut s = String::new();
    s.push_str("Voyages on generated routes (D-TRK-21); track errors of the voyage to the berth, against the planned track.\n\n");
    s.push_str("| case | legs | V_c (m/s) | toward | track Max XTE (m) | track MAE (m) | arrived | stop reason | duration (s) | final distance (m) |\n");
    s.push_str("|:---|---:|---:|:---:|---:|---:|:---:|:---|---:|---:|\n");
    let mut bands = [(0usize, 0usize); CURRENT_BANDS_MPS.len()];
    for (case, r) in rows {
        let c = case.scenario.current;
        let toward = generated::whole_degrees(c.toward_rad);
        let legs = case.scenario.waypoints.len().saturating_sub(1);
        let band = CURRENT_BANDS_MPS
            .iter()
            .position(|&hi| c.speed_mps < hi)
            .unwrap_or(CURRENT_BANDS_MPS.len() - 1);
        bands[band].1 += 1;
        match r {
            Ok(m) => {
                if m.arrived {
                    bands[band].0 += 1;
                }
                s.push_str(&format!(
                    "| {} | {legs} | {:.2} | {} ({toward:03}°) | {:.2} | {:.2} | {} | {} | {:.0} | {:.0} |\n",
                    case.label,
                    c.speed_mps,
                    compass(f64::from(toward)),
                    m.track_max_xte_m,
                    m.track_mae_m,
                    if m.arrived { "yes" } else { "no" },
                    m.stop_reason,
                    m.duration_s,
                    m.final_distance_to_berth_m,
                ));
            }
            Err(e) => s.push_str(&format!("| {} | {legs} | error: {e} |\n", case.label)),
        }
    }
    s.push_str("\nArrived at rest at the berth, by current speed:\n\n| V_c (m/s) | arrived |\n|---|---:|\n");
    let mut lo = 0.0;
    for (hi, (ok, n)) in CURRENT_BANDS_MPS.iter().zip(bands) {
        let range = if hi.is_finite() {
            format!("{lo:.1} to {hi:.1}")
        } else {
            format!("{lo:.1} and more")
        };
        s.push_str(&format!("| {range} | {ok} of {n} |\n"));
        lo = *hi;
    }
    s
}
