//! The command line (clap). `host-runner` with no subcommand is `host-runner berth`.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

use crate::link::{FaultConfig, LinkSpec};

/// Software-in-the-loop runs of the berthing autopilot against the MMG ship model.
#[derive(Debug, Parser)]
#[command(name = "host-runner", version, about, propagate_version = true)]
pub struct Cli {
    /// What to run (default: `berth` with the embedded Yangshan B-573 scenario).
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a berthing voyage (default: the embedded B-573 at Yangshan Port).
    Berth(BerthArgs),
    /// IMO turning circle of a ship (MSC.137(76)).
    Turning(TurningArgs),
    /// IMO zig-zag test of a ship.
    Zigzag(ZigzagArgs),
    /// Crash stop (full astern) of a ship.
    Stop(StopArgs),
    /// Arrival rates of the voyage through a lossy link over many seeds, with Wilson 95 %
    /// intervals: 30 % frame loss, and drop/corrupt/duplicate/delay at 10 % each.
    LinkLoss(LinkLossArgs),
    /// A set of voyages in parallel: current speeds and directions (the paper's Table 4).
    Sweep(SweepArgs),
    /// List the embedded ships and their particulars.
    Ships(ShipsArgs),
    /// Serve the autopilot node on a TCP address, for `berth --link tcp:ADDR` from elsewhere.
    Serve(ServeArgs),
    /// Print the embedded default scenario (a documented starting point: `host-runner scenario > my.toml`).
    Scenario,
    /// A Monte Carlo campaign: many voyages with sampled current, hand-over point, hull
    /// derivatives, … (default: the embedded spec, `--print-spec`); shardable across processes.
    Campaign(CampaignArgs),
    /// Join the folders of a sharded campaign into one (its summary.json equals a single run's).
    CampaignMerge(CampaignMergeArgs),
}

/// `campaign`.
#[derive(Debug, Args, Clone, Default)]
pub struct CampaignArgs {
    /// Campaign spec TOML (default: the embedded spec, see --print-spec).
    #[arg(long, value_name = "FILE")]
    pub spec: Option<PathBuf>,
    /// Number of voyages (default: the spec's `voyages`).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    pub n: Option<u64>,
    /// Campaign seed (default: the spec's `seed`); voyage i is a function of (seed, i) alone.
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// Run shard K of M (K = 0 … M−1); also read from Slurm (SLURM_ARRAY_TASK_ID/COUNT) and
    /// Kubernetes Indexed Jobs (JOB_COMPLETION_INDEX); the shard writes into DIR/shard-K-of-M.
    #[arg(long, value_name = "K/M")]
    pub shard: Option<crate::campaign::Shard>,
    /// Number of shards M, for a Kubernetes Indexed Job's JOB_COMPLETION_INDEX (or
    /// HOST_RUNNER_SHARD_COUNT).
    #[arg(long, value_name = "M", value_parser = clap::value_parser!(u64).range(1..))]
    pub shard_count: Option<u64>,
    /// Output folder.
    #[arg(long, value_name = "DIR", default_value = "campaign")]
    pub out: PathBuf,
    /// Guidance law of every voyage (sets `autopilot.track.guidance_law`; default: the scenario's).
    #[arg(long, value_name = "LAW")]
    pub guidance: Option<GuidanceArg>,
    /// Complete an interrupted campaign in DIR: run only the voyages its journal lacks.
    #[arg(long)]
    pub resume: bool,
    /// Run voyage INDEX alone, with its trace, plots and sampled scenario in --out.
    #[arg(long, value_name = "INDEX")]
    pub replay: Option<u64>,
    /// Print the embedded default spec and exit.
    #[arg(long)]
    pub print_spec: bool,
    /// Do not draw the plots.
    #[arg(long)]
    pub no_plots: bool,
    /// Print the summary as JSON.
    #[arg(long)]
    pub json: bool,
}

/// `campaign-merge`.
#[derive(Debug, Args, Clone)]
pub struct CampaignMergeArgs {
    /// Output folder of the merged campaign.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// The shards' folders (`campaign --shard K/M --out X` writes X/shard-K-of-M).
    #[arg(value_name = "SHARD_DIR", required = true)]
    pub shards: Vec<PathBuf>,
    /// Do not draw the plots.
    #[arg(long)]
    pub no_plots: bool,
}

/// `berth`.
#[derive(Debug, Args, Default, Clone)]
pub struct BerthArgs {
    /// Scenario TOML file (default: the embedded Yangshan B-573 scenario).
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// Override the current speed, m/s (at most 10 m/s, D-RUN-25).
    #[arg(long, value_name = "MPS", value_parser = current_speed, allow_negative_numbers = true)]
    pub current_speed: Option<f64>,
    /// Override the current direction (toward), degrees clockwise from north, in [−360, 360].
    #[arg(long, value_name = "DEG", value_parser = direction_deg, allow_negative_numbers = true)]
    pub current_dir: Option<f64>,
    /// Override the mean wind speed at 10 m, m/s (0 … 60; keeps the scenario's direction and
    /// gusts, or blows from north, steady, if the scenario has no `[wind]`).
    #[arg(long, value_name = "MPS", value_parser = wind_speed, allow_negative_numbers = true)]
    pub wind_speed: Option<f64>,
    /// Override the direction the wind blows from, degrees true (clockwise from north).
    #[arg(long, value_name = "DEG", value_parser = direction_deg, allow_negative_numbers = true)]
    pub wind_from: Option<f64>,
    /// Override the water depth, m (at least 1.2 × the ship's draught, D-PLANT-25).
    #[arg(long, value_name = "M", value_parser = positive, allow_negative_numbers = true)]
    pub depth: Option<f64>,
    /// Guidance law: `track` (planned-radius turns, current compensation, berthing into the
    /// current; the default, D-TRK-01) or `paper` (the method of Chen et al. 2026).
    /// Overrides the scenario's `autopilot.track.guidance_law`.
    #[arg(long, value_name = "LAW")]
    pub guidance: Option<GuidanceArg>,
    /// Link: `mem`, `inproc`, `tcp:HOST:PORT`, `serial:PATH[@BAUD]`, `qemu[:ELF]` (the
    /// autopilot firmware in QEMU; default ELF: firmware/mps2-an386, built by scripts/pil.sh),
    /// `nmea-remote:HOST:PORT` (an NMEA autopilot listening there, e.g. `serve --nmea`),
    /// `nmea-tcp:HOST:PORT` (NMEA 0183 sentences to the in-process NMEA node served there; port
    /// 0 = any) or `nmea-serial:pty|PATH[@BAUD]`.
    #[arg(long, value_name = "LINK")]
    pub link: Option<LinkSpec>,
    /// A GPX route (`<rte>` of `<rtept>`, as OpenCPN exports it) replacing the scenario's
    /// waypoints; its last point is the berth and the frame's geographic origin.
    #[arg(long, value_name = "FILE.gpx")]
    pub route: Option<PathBuf>,
    /// Stream own-ship sentences (RMC GGA VTG HDT ROT, AIS !AIVDO) to a chart plotter:
    /// `udp:HOST:PORT`.
    #[arg(long, value_name = "udp:HOST:PORT")]
    pub nmea_out: Option<crate::sil::own_ship::NmeaOutSpec>,
    /// Pace of `--nmea-out`: `sim` (as fast as the run) or `wall[:FACTOR]` (FACTOR simulated
    /// seconds per wall second).
    #[arg(long, value_name = "PACE", default_value = "sim")]
    pub nmea_pace: crate::sil::own_ship::Pace,
    /// Faults injected on the link, replacing the scenario's `[link.faults]`:
    /// `drop=0.3,corrupt=0.1,duplicate=0.1,delay=0.1,burst=8,outage=400+600` (probabilities per
    /// frame; mean burst length in frames; an outage from step 400 for 600 steps; also insert,
    /// delete, delimiter, truncate, split, latency_ms, jitter_ms, reset, restart).
    #[arg(long, value_name = "K=V,…")]
    pub faults: Option<FaultConfig>,
    /// Seed of the faults (replaces the scenario's `sim.seed`).
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,
    /// Output directory for trace.csv, metrics.json, the plots and (for a scenario on the
    /// chart) track.gpx and track.geojson.
    #[arg(long, value_name = "DIR", default_value = "out")]
    pub out: PathBuf,
    /// Do not draw the plots.
    #[arg(long)]
    pub no_plots: bool,
    /// Print one JSON object instead of the summary.
    #[arg(long)]
    pub json: bool,
}

/// Which ship a manoeuvre uses.
#[derive(Debug, Args, Clone)]
#[group(required = true, multiple = false)]
pub struct ShipChoice {
    /// An embedded ship (`host-runner ships`).
    #[arg(long, value_name = "NAME")]
    pub ship: Option<String>,
    /// A ship TOML file.
    #[arg(long, value_name = "FILE")]
    pub ship_file: Option<PathBuf>,
}

/// Turning direction.
#[derive(Debug, Clone, Copy, ValueEnum, PartialEq, Eq)]
pub enum Side {
    /// Rudder to starboard.
    Starboard,
    /// Rudder to port.
    Port,
}

/// `turning`.
#[derive(Debug, Args)]
pub struct TurningArgs {
    /// The ship.
    #[command(flatten)]
    pub ship: ShipChoice,
    /// Rudder angle, degrees (IMO: 35).
    #[arg(long, value_name = "DEG", default_value_t = 35.0, value_parser = rudder_deg)]
    pub rudder_deg: f64,
    /// Turning side.
    #[arg(long, value_enum, default_value_t = Side::Starboard)]
    pub side: Side,
    /// Approach speed, m/s (default: the ship file's test speed).
    #[arg(long, value_name = "MPS", value_parser = ship_speed)]
    pub speed: Option<f64>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// `zigzag`.
#[derive(Debug, Args)]
pub struct ZigzagArgs {
    /// The ship.
    #[command(flatten)]
    pub ship: ShipChoice,
    /// Rudder and heading switch angle, degrees: 10 or 20.
    #[arg(long, value_name = "DEG", value_parser = zigzag_angle)]
    pub angle: f64,
    /// Approach speed, m/s (default: the ship file's test speed).
    #[arg(long, value_name = "MPS", value_parser = ship_speed)]
    pub speed: Option<f64>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// `stop`.
#[derive(Debug, Args)]
pub struct StopArgs {
    /// The ship.
    #[command(flatten)]
    pub ship: ShipChoice,
    /// Approach speed, m/s (default: the ship file's test speed).
    #[arg(long, value_name = "MPS", value_parser = ship_speed)]
    pub speed: Option<f64>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// A guidance law on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum GuidanceArg {
    /// Track control (the default).
    Track,
    /// The paper's method.
    Paper,
}

impl GuidanceArg {
    /// The name in files and on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            GuidanceArg::Track => "track",
            GuidanceArg::Paper => "paper",
        }
    }
}

impl From<GuidanceArg> for autopilot_core::autopilot::GuidanceLaw {
    fn from(g: GuidanceArg) -> Self {
        match g {
            GuidanceArg::Track => Self::Track,
            GuidanceArg::Paper => Self::Paper,
        }
    }
}

/// `sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Base scenario (default: the embedded one); its current is replaced per case.
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// Current speeds toward north, m/s (comma separated).
    #[arg(long, value_name = "MPS,…", value_delimiter = ',', default_values_t = [0.0, 0.5, 1.0, 1.5], value_parser = current_speed, allow_negative_numbers = true)]
    pub speeds: Vec<f64>,
    /// Directions (toward, degrees) for the direction cases at --direction-speed.
    #[arg(long, value_name = "DEG,…", value_delimiter = ',', default_values_t = [0.0, 180.0, 90.0, 270.0], value_parser = direction_deg, allow_negative_numbers = true)]
    pub directions: Vec<f64>,
    /// Current speed of the direction cases, m/s.
    #[arg(long, value_name = "MPS", default_value_t = 1.0, value_parser = current_speed, allow_negative_numbers = true)]
    pub direction_speed: f64,
    /// Link of every case (mem or inproc).
    #[arg(long, value_name = "LINK")]
    pub link: Option<LinkSpec>,
    /// The full grid instead of the paper's cases: calm water, then 0.5, 1.0 and 1.5 m/s
    /// toward each of 0, 45, …, 315° (25 voyages).
    #[arg(long, conflicts_with_all = ["generated", "speeds", "directions", "direction_speed"])]
    pub grid: bool,
    /// N voyages on generated routes instead of the paper's cases: 3-5 legs of 4-9 L_pp (the
    /// final one 9-12 L_pp), course changes of 10-60° either way, the first course and the
    /// current's direction uniform, its speed uniform up to --max-current (D-TRK-21). The
    /// scenario gives the ship, the autopilot and the settings; there is no boundary.
    /// Without --out only each voyage's figures are kept; with it, each case's trace and plots.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=10_000),
          conflicts_with_all = ["speeds", "directions", "direction_speed"])]
    pub generated: Option<u64>,
    /// Seed of the generated routes: case i is a function of (seed, i) alone.
    #[arg(long, value_name = "SEED", default_value_t = 1, requires = "generated")]
    pub route_seed: u64,
    /// Fastest current of the generated cases, m/s.
    #[arg(long, value_name = "MPS", default_value_t = 1.5, value_parser = current_speed, requires = "generated", allow_negative_numbers = true)]
    pub max_current: f64,
    /// Guidance law of every case (`track` or `paper`; default: the scenario's).
    #[arg(long, value_name = "LAW")]
    pub guidance: Option<GuidanceArg>,
    /// Faults injected on every case's link, replacing the scenario's `[link.faults]` (the
    /// form of `berth --faults`).
    #[arg(long, value_name = "K=V,…")]
    pub faults: Option<FaultConfig>,
    /// Seed of the faults (replaces the scenario's `sim.seed`).
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,
    /// Write each case's outputs under `DIR/<case>/`.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print one JSON object per case (one per line).
    #[arg(long)]
    pub json: bool,
}

/// `link-loss`.
#[derive(Debug, Args)]
pub struct LinkLossArgs {
    /// Scenario (default: the embedded one); its link faults are replaced per campaign.
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// Seeds per campaign (sim.seed = 1 ..= N).
    #[arg(long, value_name = "N", default_value_t = 100)]
    pub seeds: u64,
    /// A fault campaign to fly instead of the two default ones, in the `--faults` form of
    /// `berth` (`drop=0.3,burst=8`); repeat for several.
    #[arg(long, value_name = "K=V,…")]
    pub faults: Vec<FaultConfig>,
}

/// `ships`.
#[derive(Debug, Args)]
pub struct ShipsArgs {
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// `serve`.
#[derive(Debug, Args)]
pub struct ServeArgs {
    /// Control period the node expects between measurements, ms (the runner sends one per
    /// `sim.dt_s`; 1000 ms for the default scenario).
    #[arg(long, value_name = "MS", default_value_t = 1000, value_parser = clap::value_parser!(u32).range(1..))]
    pub period_ms: u32,
    /// Address to listen on (a loopback address unless --allow-remote).
    #[arg(long, value_name = "HOST:PORT", default_value = "127.0.0.1:5760")]
    pub listen: String,
    /// Allow a --listen address other than loopback (the node has no authentication).
    #[arg(long)]
    pub allow_remote: bool,
    /// Drop a client that sends no intact frame for this long, s (D-RUN-22).
    #[arg(long, value_name = "S", default_value_t = 30.0, value_parser = positive)]
    pub idle_timeout_s: f64,
    /// Faults injected on the node's side of each connection (the `--faults` keys of `berth`;
    /// `restart=P` restarts the node, losing its state).
    #[arg(long, value_name = "K=V,…")]
    pub faults: Option<FaultConfig>,
    /// Seed of the injected faults.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub seed: u64,
    /// Serve one connection and exit (default: serve connections one after another).
    #[arg(long)]
    pub once: bool,
    /// Shared signing key, 64 hex digits: every frame must be signed with it (HMAC-SHA-256-128,
    /// D-LINK-04), as the scenario's `[link] signing_key_hex` does on the host side.
    #[arg(long, value_name = "HEX", value_parser = signing_key)]
    pub signing_key_hex: Option<[u8; 32]>,
    /// Serve the NMEA 0183 autopilot (`autopilot_nmea::node::NmeaNode`) instead of the frame
    /// node: sentences in, ROR/PRC/(TRC)/HTD/alerts out, its route from WPL + RTE; the client is
    /// `berth --link nmea-remote:HOST:PORT` (D-RUN-63).
    #[arg(long, conflicts_with_all = ["signing_key_hex", "faults", "period_ms"])]
    pub nmea: bool,
    /// With `--nmea`: the scenario whose autopilot parameters, geographic origin and control
    /// period the NMEA node is commissioned with (default: the embedded Yangshan scenario).
    #[arg(long, value_name = "FILE", requires = "nmea")]
    pub scenario: Option<std::path::PathBuf>,
}

fn signing_key(s: &str) -> Result<[u8; 32], String> {
    crate::scenario::parse_key_hex(s)
}

fn parse_f64(s: &str) -> Result<f64, String> {
    s.trim()
        .parse::<f64>()
        .map_err(|_| format!("`{s}` is not a number"))
        .and_then(|x| {
            if x.is_finite() {
                Ok(x)
            } else {
                Err(format!("`{s}` is not finite"))
            }
        })
}

fn non_negative(s: &str) -> Result<f64, String> {
    let x = parse_f64(s)?;
    if x >= 0.0 {
        Ok(x)
    } else {
        Err(format!("{x} must be ≥ 0"))
    }
}

fn wind_speed(s: &str) -> Result<f64, String> {
    let x = parse_f64(s)?;
    let max = crate::scenario::environment::MAX_WIND_MPS;
    if (0.0..=max).contains(&x) {
        Ok(x)
    } else {
        Err(format!("{x} must be within 0 … {max} m/s"))
    }
}

/// A current speed: in [0, `MAX_CURRENT_SPEED_MPS`] (D-RUN-25).
fn current_speed(s: &str) -> Result<f64, String> {
    let x = non_negative(s)?;
    let max = crate::scenario::MAX_CURRENT_SPEED_MPS;
    if x <= max {
        Ok(x)
    } else {
        Err(format!(
            "{} m/s is beyond any tidal current; at most {max} m/s",
            s.trim()
        ))
    }
}

/// A direction in degrees, in [−360, 360].
fn direction_deg(s: &str) -> Result<f64, String> {
    let x = parse_f64(s)?;
    if x.abs() <= 360.0 {
        Ok(x)
    } else {
        Err(format!("{}° is outside [−360, 360]", s.trim()))
    }
}

/// A ship's speed through the water: in (0, `MAX_PLAUSIBLE_SPEED_MPS`] (D-RUN-25).
fn ship_speed(s: &str) -> Result<f64, String> {
    let x = positive(s)?;
    let max = crate::record::divergence::MAX_PLAUSIBLE_SPEED_MPS;
    if x <= max {
        Ok(x)
    } else {
        Err(format!(
            "{} m/s is faster than any ship; at most {max} m/s",
            s.trim()
        ))
    }
}

fn positive(s: &str) -> Result<f64, String> {
    let x = parse_f64(s)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(format!("{x} must be > 0"))
    }
}

fn rudder_deg(s: &str) -> Result<f64, String> {
    let x = parse_f64(s)?;
    if x > 0.0 && x <= 45.0 {
        Ok(x)
    } else {
        Err(format!("{x}° is outside (0, 45]"))
    }
}

fn zigzag_angle(s: &str) -> Result<f64, String> {
    let x = parse_f64(s)?;
    if x == 10.0 || x == 20.0 {
        Ok(x)
    } else {
        Err(format!("{x}: the IMO zig-zag angles are 10 and 20"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn clap_definition_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn no_subcommand_means_berth() {
        let cli = Cli::try_parse_from(["host-runner"]).unwrap();
        assert!(cli.command.is_none());
    }

    #[test]
    fn berth_flags_parse() {
        let cli = Cli::try_parse_from([
            "host-runner",
            "berth",
            "--current-speed",
            "0.5",
            "--current-dir",
            "-90",
            "--link",
            "tcp:127.0.0.1:5760",
            "--json",
        ])
        .unwrap();
        let Some(Command::Berth(b)) = cli.command else {
            panic!()
        };
        assert_eq!(b.current_speed, Some(0.5));
        assert_eq!(b.current_dir, Some(-90.0));
        let cli = Cli::try_parse_from([
            "host-runner",
            "berth",
            "--wind-speed",
            "10",
            "--wind-from",
            "-90",
            "--depth",
            "15.5",
        ])
        .unwrap();
        let Some(Command::Berth(w)) = cli.command else {
            panic!()
        };
        assert_eq!(
            (w.wind_speed, w.wind_from, w.depth),
            (Some(10.0), Some(-90.0), Some(15.5))
        );
        assert_eq!(b.link, Some(LinkSpec::Tcp("127.0.0.1:5760".into())));
        assert!(b.json);
    }

    #[test]
    fn bad_flag_values_are_refused() {
        for args in [
            vec!["host-runner", "berth", "--current-speed", "-1"],
            vec!["host-runner", "berth", "--current-speed", "fast"],
            vec!["host-runner", "berth", "--wind-speed", "-3"],
            vec!["host-runner", "berth", "--wind-speed", "80"],
            vec!["host-runner", "berth", "--wind-speed", "NaN"],
            vec!["host-runner", "berth", "--wind-from", "inf"],
            vec!["host-runner", "berth", "--depth", "0"],
            vec!["host-runner", "berth", "--depth", "-12"],
            vec!["host-runner", "berth", "--current-speed", "1e308"],
            vec!["host-runner", "berth", "--current-dir", "1e308"],
            vec!["host-runner", "sweep", "--speeds", "0,1e308"],
            vec!["host-runner", "stop", "--ship", "b573", "--speed", "1e9"],
            vec!["host-runner", "berth", "--faults", "drop=2"],
            vec!["host-runner", "berth", "--seed", "-1"],
            vec!["host-runner", "berth", "--link", "udp:x"],
            vec!["host-runner", "zigzag", "--ship", "S-175", "--angle", "15"],
            vec![
                "host-runner",
                "turning",
                "--ship",
                "S-175",
                "--ship-file",
                "x.toml",
            ],
            vec!["host-runner", "turning"],
            vec!["host-runner", "turning", "--ship", "S-175", "--side", "aft"],
        ] {
            assert!(Cli::try_parse_from(&args).is_err(), "{args:?}");
        }
    }
}
