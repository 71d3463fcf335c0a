//! The Monte Carlo section: the paper's autopilot and our track control under the embedded
//! default campaign spec of `host-runner campaign` (current speed and direction, hand-over point,
//! hull derivatives ±10 %), the success probability with its Wilson 95 % interval and the
//! percentiles of the errors (D-PAPER-14 … D-PAPER-16). The paper makes no probabilistic claim,
//! so nothing here is compared with it.

use std::fmt::Write as _;
use std::sync::atomic::AtomicBool;

use host_runner::campaign::runner::run_voyages;
use host_runner::campaign::summary::Distribution;
use host_runner::campaign::{CampaignSpec, CampaignSummary};
use host_runner::scenario::ShipCache;

use crate::errors::ReportError;
use crate::render::{f, image};

/// Voyages per guidance law (D-PAPER-14: a Wilson half-width of at most ±3.1 % and about 15 s of
/// CPU for both laws in the report's regeneration in CI).
pub const VOYAGES: u64 = 1000;
/// The campaign seed (the spec's own).
pub const SEED: u64 = 1;
/// The guidance laws compared, as `--guidance` names them.
pub const LAWS: [&str; 2] = ["paper", "track"];

/// Both campaigns' summaries (the values of the `summary.json` that
/// `host-runner campaign --n 1000 --seed 1 --guidance LAW` writes).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MonteCarlo {
    /// Voyages per law.
    pub voyages: u64,
    /// Seed.
    pub seed: u64,
    /// One summary per law of [`LAWS`], in that order.
    pub campaigns: Vec<CampaignSummary>,
}

/// A campaign that failed.
#[derive(Debug, thiserror::Error)]
pub enum MonteCarloError {
    /// The embedded spec is unusable.
    #[error("Monte Carlo campaign: {0}")]
    Spec(#[from] host_runner::campaign::SpecError),
    /// A voyage failed.
    #[error("Monte Carlo campaign: {0}")]
    Voyage(#[from] host_runner::campaign::runner::VoyageError),
}

/// The rows of each campaign (for the plots), in the order of [`LAWS`].
pub type MonteCarloRows = Vec<Vec<host_runner::campaign::VoyageRow>>;

/// Runs both campaigns (rayon inside each).
pub fn run() -> Result<(MonteCarlo, MonteCarloRows), ReportError> {
    let indices: Vec<u64> = (0..VOYAGES).collect();
    let mut campaigns = Vec::new();
    let mut all_rows = Vec::new();
    for law in LAWS {
        let spec = CampaignSpec::default_spec()
            .and_then(|s| {
                s.with_fixed(
                    "autopilot.track.guidance_law",
                    toml::Value::String(law.into()),
                )
            })
            .map_err(MonteCarloError::from)?;
        let stop = AtomicBool::new(false);
        let rows = run_voyages(&spec, SEED, &indices, &ShipCache::default(), &stop, &|_| {})
            .map_err(MonteCarloError::from)?;
        campaigns.push(CampaignSummary::new(&spec, SEED, VOYAGES, Some(law), &rows));
        all_rows.push(rows);
    }
    Ok((
        MonteCarlo {
            voyages: VOYAGES,
            seed: SEED,
            campaigns,
        },
        all_rows,
    ))
}

/// The plot file of law `law`'s success against the current speed.
pub fn success_speed_file(law: &str) -> String {
    format!("monte_carlo_success_speed_{law}.svg")
}

/// Writes the success-against-current-speed plot of each law into `dir`.
pub fn write_plots(dir: &std::path::Path, rows: &MonteCarloRows) -> Result<(), ReportError> {
    for (law, rows) in LAWS.iter().zip(rows) {
        let points: Vec<(f64, bool)> = rows
            .iter()
            .filter_map(|r| {
                r.inputs
                    .get("current.speed_mps")
                    .and_then(|v| v.as_f64())
                    .map(|x| (x, r.arrived))
            })
            .collect();
        host_runner::output::campaign::plots::success_against(
            &dir.join(success_speed_file(law)),
            &format!("Monte Carlo, {law} guidance: success against the current speed"),
            "current speed (m/s)",
            &points,
        )?;
    }
    Ok(())
}

fn p(d: &Distribution, q: &str, decimals: usize) -> String {
    d.percentiles
        .get(q)
        .map_or("—".to_string(), |v| f(*v, decimals))
}

/// The report's section 10.
pub fn render(s: &mut String, m: &MonteCarlo) {
    let _ = writeln!(
        s,
        "\n## 10. Monte Carlo campaign: success probability and error percentiles\n\n\
         {} voyages per autopilot of the embedded default spec of `host-runner campaign` \
         (`host-runner campaign --print-spec`, D-CAMP-06), seed {}: the default voyage with the \
         parameters below drawn per voyage (`ship.scale.*` scale the plant's hull derivatives; the \
         autopilot keeps the parameters commissioned for the ship as filed). Success = the voyage \
         ends at rest at the berth. The interval is Wilson's 95 % score interval; percentiles are \
         nearest-rank over all voyages (time to the berth: over those that reached it). The paper \
         reports single voyages only; nothing here is compared with it (D-PAPER-14 … D-PAPER-16). \
         Each row's numbers are those of the `summary.json` that \
         `host-runner campaign --n {} --seed {} --guidance LAW` writes (the same rows and summary \
         code; `summary.json` here holds them in full).\n",
        m.voyages, m.seed, m.voyages, m.seed
    );
    if let Some(c) = m.campaigns.first() {
        let _ = writeln!(s, "| parameter (scenario key) | distribution |\n|---|---|");
        for (key, dist) in c
            .spec
            .params
            .iter()
            .filter(|(k, _)| k != "autopilot.track.guidance_law")
        {
            let _ = writeln!(s, "| `{key}` | {dist} |");
        }
        let _ = writeln!(s);
    }
    let _ = writeln!(
        s,
        "| autopilot | success | Wilson 95 % | stop reasons | track Max XTE p50 / p95 / p99 / max (m) | track RMSE p50 / p95 (m) | route Max XTE p50 / p95 (m) | time to berth p50 / p95 (s) |"
    );
    let _ = writeln!(s, "|---|---:|:---:|---|---:|---:|---:|---:|");
    for c in &m.campaigns {
        let law = c.guidance.as_deref().unwrap_or("scenario");
        let name = if law == "paper" {
            "the paper's (`--guidance paper`)"
        } else {
            "track control (the default, `--guidance track`)"
        };
        let reasons: Vec<String> = c
            .stop_reasons
            .iter()
            .map(|(k, v)| format!("{k} {v}"))
            .collect();
        let _ = writeln!(
            s,
            "| {name} | {} of {} = {} | [{}, {}] | {} | {} / {} / {} / {} | {} / {} | {} / {} | {} / {} |",
            c.success.successes,
            c.success.voyages,
            f(c.success.probability, 3),
            f(c.success.wilson95_low, 3),
            f(c.success.wilson95_high, 3),
            reasons.join(", "),
            p(&c.track_max_xte_m, "p50", 1),
            p(&c.track_max_xte_m, "p95", 1),
            p(&c.track_max_xte_m, "p99", 1),
            p(&c.track_max_xte_m, "p100", 1),
            p(&c.track_rmse_m, "p50", 1),
            p(&c.track_rmse_m, "p95", 1),
            p(&c.voyage_max_xte_m, "p50", 1),
            p(&c.voyage_max_xte_m, "p95", 1),
            p(&c.time_to_berth_s, "p50", 0),
            p(&c.time_to_berth_s, "p95", 0),
        );
    }
    let _ = writeln!(
        s,
        "\nThe worst voyage of each, to fly again (from the campaign's output folder):\n"
    );
    for c in &m.campaigns {
        if let Some(w) = c.worst.first() {
            let _ = writeln!(
                s,
                "- {}: voyage {} ({}, track Max XTE {} m): `{}`",
                c.guidance.as_deref().unwrap_or("scenario"),
                w.index,
                w.stop_reason,
                f(w.track_max_xte_m, 1),
                w.replay
            );
        }
    }
    for law in LAWS {
        image(
            s,
            &success_speed_file(law),
            &format!("{law}: success against the current speed"),
        );
    }
}
