//! `host-runner`: software-in-the-loop (SIL) runs of the berthing autopilot (`autopilot-core`)
//! against the MMG ship simulator (`plant-sim`), joined the way a bridge computer is joined to a
//! ship: through bytes on a serial-like channel.
//!
//! # What a run is
//!
//! Lockstep at the control period `sim.dt_s` (1 s, the paper's RK4 step), no wall clock:
//!
//! 1. the plant's true state (f64) becomes a [`Measurement`](autopilot_core::io::Measurement)
//!    (f32, as from a real sensor; velocities over ground, position of midship);
//! 2. it is encoded with the core's own `encode_frame` (postcard + CRC-32 + COBS) and sent over a
//!    [`link::Link`]; on the far end the core's byte-level
//!    [`AutopilotNode`](autopilot_core::node::AutopilotNode) decodes it, steps the autopilot and
//!    sends a command frame back;
//! 3. the plant applies the command over the next step (rudder, shaft and, for a ship with a
//!    bow thruster, the thruster's order, D-TRK-22); when no command arrived (a fault) it holds
//!    the last one.
//!
//! A session is opened first and the route and the parameters are uploaded inside it (`Open`,
//! `SetParams`, `RouteUpload`, `Start`, each confirmed by the node's ack; a nack is an error
//! naming the node's reason; D-LINK-10). The run stops at
//! the first of: **at rest at the berth** (speed over ground < `sim.arrival_speed_mps` within
//! `sim.arrival_radius_m` of the last waypoint for `sim.arrival_hold_s`), **leaving the
//! boundary** (`[sim.boundary]`, the paper's 4300 m), or the **time cap** (10 000 s); a plant
//! whose state becomes non-finite or implausible ends it as **diverged** (D-RUN-25; `berth`
//! exits 1). The reason is reported ([`record::StopReason`]).
//!
//! Links ([`link`]): `mem` (in-memory pipe to an in-process node, default), `inproc` (no bytes:
//! `Autopilot::step` called directly, the reference), `tcp:HOST:PORT`, `serial:PATH[@BAUD]`,
//! `qemu[:ELF]` (the autopilot firmware on an emulated Cortex-M4F, processor-in-the-loop),
//! each (but `inproc`) behind a seeded [`link::FaultInjector`] (drop, corrupt, duplicate,
//! delay, Gilbert–Elliott bursts, timed outages, byte faults, splitting, latency, resets, node
//! restarts). `nmea-tcp:ADDR` and `nmea-serial:pty|PATH` feed the autopilot IEC 61162-1 (NMEA 0183)
//! sentences from an emulated sensor suite instead of frames ([`sil::nmea_sensors`],
//! [`sil::nmea_side`], [`sil::nmea_node`]; the order of a ship's bow thruster in TRC, D-NMEA-28); `--nmea-out udp:ADDR` streams own-ship sentences and
//! an AIS report to a chart plotter ([`sil::own_ship`]). On a clean link the SIL trace is bit-identical to the in-process reference
//! (`tests/sil_equivalence.rs`).
//!
//! # Command line
//!
//! ```text
//! host-runner                       # = host-runner berth with the embedded default
//! host-runner berth [--scenario FILE] [--current-speed MPS] [--current-dir DEG]
//!                   [--link mem|inproc|tcp:ADDR|serial:PATH[@BAUD]|qemu[:ELF]|nmea-tcp:ADDR|nmea-serial:pty|PATH[@BAUD]]
//!                   [--route FILE.gpx] [--nmea-out udp:HOST:PORT [--nmea-pace sim|wall[:FACTOR]]]
//!                   [--faults K=V,…] [--seed N]
//!                   [--out DIR] [--no-plots] [--json]
//! host-runner turning --ship NAME | --ship-file FILE [--rudder-deg 35] [--side starboard|port] [--speed MPS] [--json]
//! host-runner zigzag  --ship NAME | --ship-file FILE --angle 10|20 [--speed MPS] [--json]
//! host-runner stop    --ship NAME | --ship-file FILE [--speed MPS] [--json]
//! host-runner sweep [--scenario FILE] [--speeds 0,0.5,1,1.5] [--directions 0,180,90,270]
//!                   [--direction-speed 1.0] [--link mem|inproc] [--faults K=V,…] [--seed N] [--out DIR] [--json]
//!                   [--grid | --generated N [--route-seed S] [--max-current V]] [--guidance track|paper]
//! host-runner ships [--json]
//! host-runner serve [--listen 127.0.0.1:5760] [--allow-remote] [--period-ms 1000] [--idle-timeout-s 30]
//!                   [--faults K=V,…] [--seed N] [--signing-key-hex HEX] [--once]
//! host-runner link-loss [--seeds 100] [--scenario FILE]   # arrival rates through lossy links
//! host-runner scenario              # print the embedded default scenario TOML
//! host-runner campaign [--spec FILE] [--n N] [--seed S] [--shard K/M] [--shard-count M] [--out DIR]
//!                      [--guidance track|paper] [--resume] [--replay INDEX] [--print-spec] [--no-plots] [--json]
//! host-runner campaign-merge --out DIR SHARD_DIR...
//! ```
//!
//! `campaign` runs a Monte Carlo campaign ([`campaign`]: spec, sampling, shards) and writes its
//! folder ([`output::campaign`]); `campaign-merge` joins the folders of a sharded one.
//!
//! `berth` writes `DIR/trace.csv` (one row per step, unit-suffixed headers, fixed decimals),
//! `DIR/metrics.json` (the [`record::Summary`], also printed by `--json`) and three SVG plots
//! (`trajectory.svg`, `time_histories.svg`, `quadrants.svg`, like the paper's Figs. 8–12).
//! Bad input gives one line `error: …` naming the problem and exit code 1 (bad flags: clap's
//! usage error, exit code 2); never a panic.
//!
//! `serve` runs the core's node behind a TCP listener, so `berth --link tcp:127.0.0.1:5760`
//! from another terminal exercises the TCP path end to end; its `--period-ms` must equal the
//! scenario's `sim.dt_s` (checked at `Start`: `Nack{PeriodMismatch}`, D-LINK-02).
//!
//! # Library, in layers
//!
//! Each folder is one layer and uses only the layers above it in this list:
//!
//! | layer | what |
//! |---|---|
//! | [`geometry`] | waypoints on the north-east plane, compass names |
//! | [`geography`] | WGS-84 ↔ the local frame (`map_3d`), GPX routes |
//! | [`link`] | byte links (mem, TCP, serial, QEMU), the fault injector, link counters |
//! | [`scenario`] | the scenario file, the `[autopilot]` overrides, the core route it builds, the optional `[wind]`, `[water]`, `[sensors]` ([`scenario::environment`]) |
//! | [`record`] | what a run leaves: trace, tracking metrics (paper eq. 20–23), outcome, summary |
//! | [`sil`] | the lockstep loop, plant and autopilot sides, the measurement builder and the seeded [`sil::SensorModel`], the random streams, the NMEA sensor suite and node, the in-process peer, a [`sil::Session`] per run, sweeps, generated routes ([`sil::generated`]) |
//! | [`campaign`] | Monte Carlo campaigns: spec over scenario key paths, counter-based draws, shards, rows, summary |
//! | [`output`] | files of a run (`trace.csv`, `metrics.json`) and SVG plots |
//! | [`cli`] | the command line, one file per subcommand |
//!
//! - [`scenario::Scenario`]: `load(path)`, `from_toml_str(..)`, `default_berthing()`; every
//!   error names the field.
//! - [`sil::run_scenario`]`(&Scenario) -> Result<`[`record::RunOutcome`]`, `[`sil::RunError`]`>`;
//!   [`sil::run_scenario_over`] for a link built by the caller (a pty pair, a socket);
//!   [`sil::Session`] for a run set up step by step.
//! - [`record::RunOutcome`]: the trace's SHA-256 and file (streamed as the run goes by the
//!   [`record::RunRecorder`], D-RUN-65), a bounded copy of the rows as a [`record::Trace`], the
//!   [`record::TrackingMetrics`] (paper eq. 20–23, computed by the host in f64 from the plant
//!   state and the route, independently of the autopilot's own f32 cross-track error), the stop
//!   reason and the [`link::LinkStats`].
//! - [`output::write_run`], [`output::plots`], [`sil::sweep`], [`cli::execute`] (the CLI in-process).
//!
//! # The default scenario
//!
//! `scenarios/yangshan-b573.toml` (embedded): the B-573 berthing at Yangshan Port on a schematic
//! channel (the paper gives no coordinates), current 1.0 m/s toward north. The file documents
//! each number; in short (north, east in m, origin at the berth):
//!
//! | point | position | next leg |
//! |---|---|---|
//! | initial (WP0) | (4300, −250) | 135.0°, 849 m |
//! | WP1 | (3700, 350) | 164.1°, 728 m (turn +29°) |
//! | WP2 | (3000, 550) | 209.7°, 806 m (turn +46°) |
//! | WP3 | (2300, 150) | 192.1°, 716 m (turn −18°) |
//! | WP4 | (1600, 0) | 180.0°, 1600 m (turn −12°), the final approach |
//! | WP5, the berth | (0, 0) | boundary at north −500 m |
//!
//! Legs ≥ 700 m (4 L) and turns ≤ 46° suit a 172 m ship turning on ≈ 600 m at 35° rudder; the
//! route spans the paper's 4.3 km; the channel legs are oblique to the current (so it sets the
//! ship off track, as in the paper's Table 4) and the final approach **stems** it (heading due
//! south into the northward current): at rest over ground the ship keeps way through the water
//! and its rudder works, the seamanlike way to berth a single-screw ship without tugs. The
//! scenario sets the heading gains from a Nomoto fit of the plant (`tests/heading_gains.rs`),
//! an overrun of 1.5 L_pp and an arrival radius of 0.25 L_pp; the file gives the reasons.
//!
//! # Not supported
//!
//! Wind, waves, sensor noise or latency models (the measurement is the true state rounded to
//! f32; on the NMEA links, to the sentences' resolutions), more than one autopilot per run on a real link, PNG plots (SVG only).

pub mod campaign;
pub mod cli;
pub mod commission;
pub mod geography;
pub mod geometry;
pub mod link;
pub mod output;
pub mod record;
pub mod scenario;
pub mod sil;
