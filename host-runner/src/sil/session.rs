//! Running a scenario end to end: a [`Session`] holds what one run needs (the scenario, its
//! plant, the orders the plant starts with, the core's route); it uploads route and parameters
//! to the autopilot side and runs the lockstep loop.
//!
//! | `link.spec` | the autopilot | bytes |
//! |---|---|---|
//! | `inproc` | `Autopilot::step` called directly (the reference) | none |
//! | `mem` (default) | the core's `AutopilotNode` in this process, behind a `MemPipe` | COBS/CRC frames, lockstep |
//! | `tcp:HOST:PORT` | whatever listens there (`host-runner serve`, a board, an emulator) | frames over TCP |
//! | `serial:PATH` | whatever is on the line | frames over the serial line |
//! | `qemu[:ELF]` | the autopilot firmware (`firmware/mps2-an386`) in QEMU, Cortex-M4F | frames over the emulated UART0 |
//! | `nmea-tcp:HOST:PORT` | `autopilot_nmea::node::NmeaNode` in a thread, on a TCP listener at HOST:PORT | NMEA 0183 sentences over loopback TCP |
//! | `nmea-remote:HOST:PORT` | an NMEA autopilot listening there (`host-runner serve --nmea`, a board) | NMEA 0183 sentences over TCP |
//! | `nmea-serial:pty` / `nmea-serial:PATH` | the same node on a pseudo-terminal pair / an NMEA autopilot on the line | NMEA 0183 sentences over a tty |
//!
//! Every link but `inproc` passes through the seeded [`FaultInjector`] (transparent when the
//! scenario's `[link.faults]` are all zero).

use std::num::NonZeroU32;
use std::path::PathBuf;
use std::time::Duration;

use autopilot_core::node::{AutopilotNode, DEFAULT_CONTROL_PERIOD_US};
use plant_sim::ship::Ship;
use plant_sim::{Current, InitialConditions, Simulator};

use autopilot_core::route::Route;

use super::nmea_node::{node_for, spawn_pty, spawn_tcp};
use super::nmea_route::route_sentences;
use super::nmea_sensors::SensorSuite;
use super::nmea_side::{Finisher, NmeaSide};
use super::own_ship::{NmeaOutSpec, OwnShipOut, Pace, WithOwnShipOut};
use super::peer::{NodePeer, NodeRestarts};
use super::run::{InitialOrders, run_loop};
use super::ship::{PlantWind, ShipLoadError, ShipPlant, plant_ship, steady_shaft_rps};
use super::side::{AutopilotSide, InProcessSide, LinkSide, LocalPeer, SideError};
use crate::link::{
    FaultInjector, Link, LinkError, LinkSpec, MemPipe, QemuLink, SerialLink, TcpLink,
};
use crate::record::{KeepRows, Recording, RunOutcome};
use crate::scenario::route::core_route;
use crate::scenario::{Scenario, ScenarioError};

/// Why a run could not be done.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The scenario is invalid.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// The ship cannot be loaded.
    #[error(transparent)]
    Ship(#[from] ShipLoadError),
    /// The simulator refused a setting.
    #[error("simulator: {0}")]
    Simulator(#[source] plant_sim::SimError),
    /// The link failed.
    #[error(transparent)]
    Link(#[from] LinkError),
    /// The autopilot side failed (refused upload, no ack, link error during the run).
    #[error(transparent)]
    Side(#[from] SideError),
    /// The trace file could not be written.
    #[error(transparent)]
    Trace(#[from] crate::record::TraceFileError),
}

impl From<super::run::LoopError> for RunError {
    fn from(e: super::run::LoopError) -> Self {
        match e {
            super::run::LoopError::Side(e) => RunError::Side(e),
            super::run::LoopError::Trace(e) => RunError::Trace(e),
        }
    }
}

/// The ship simulator set up as the scenario says, and the orders it starts with.
pub fn build_plant(scenario: &Scenario) -> Result<(ShipPlant, InitialOrders), RunError> {
    build_plant_with_ship(scenario, plant_ship(scenario)?)
}

/// The heading that makes good `course_rad` at `surge_water_mps` through the water in the
/// current: ψ = χ − asin(c⊥/u_r), c⊥ the current's component to starboard of the course (the
/// velocity triangle, D-TRK-11). Where the cross current is as fast as the ship, the course.
pub fn crab_heading_rad(
    course_rad: f64,
    current: &crate::scenario::CurrentSpec,
    surge_water_mps: f64,
) -> f64 {
    let (cn, ce) = (
        current.speed_mps * current.toward_rad.cos(),
        current.speed_mps * current.toward_rad.sin(),
    );
    let c_perp = -course_rad.sin() * cn + course_rad.cos() * ce;
    if surge_water_mps > c_perp.abs() {
        course_rad - (c_perp / surge_water_mps).asin()
    } else {
        course_rad
    }
}

/// The ship simulator for `ship` (in place of the scenario's own), set up with the scenario's
/// initial state, current, wind, water depth and step, and the orders it starts with.
pub fn build_plant_with_ship(
    scenario: &Scenario,
    ship: Ship,
) -> Result<(ShipPlant, InitialOrders), RunError> {
    crate::scenario::check_environment(&ship, scenario.wind.as_ref(), scenario.water_depth_m)?;
    let ship = match scenario.water_depth_m {
        Some(h) => ship
            .in_water_depth_by(h, scenario.water_method)
            .map_err(|e| ScenarioError::Invalid {
                field: "water.depth_m".into(),
                reason: e.to_string(),
            })?,
        None => ship,
    };
    let i = scenario.initial;
    let shaft = i
        .shaft_rps
        .unwrap_or_else(|| steady_shaft_rps(&ship, i.surge_water_mps));
    let current = Current {
        speed_mps: scenario.current.speed_mps,
        direction_toward_rad: scenario.current.toward_rad,
    };
    let mut sim = Simulator::new(ship, current, scenario.sim.dt_s).map_err(RunError::Simulator)?;
    let heading_rad = if i.crab_into_current {
        crab_heading_rad(i.heading_rad, &scenario.current, i.surge_water_mps)
    } else {
        i.heading_rad
    };
    sim.set_initial(&InitialConditions {
        north_m: i.north_m,
        east_m: i.east_m,
        heading_rad,
        surge_water_mps: i.surge_water_mps,
        sway_water_mps: i.sway_water_mps,
        yaw_rate_radps: i.yaw_rate_radps,
        rudder_angle_rad: i.rudder_rad,
        shaft_speed_rps: shaft,
    })
    .map_err(RunError::Simulator)?;
    let held = sim.held_orders();
    let plant = match &scenario.wind {
        None => ShipPlant::new(sim),
        Some(w) => {
            ShipPlant::with_wind(sim, PlantWind::new(w, scenario.sim.seed, scenario.sim.dt_s))
                .map_err(RunError::Simulator)?
        }
    };
    Ok((
        plant,
        InitialOrders {
            rudder_rad: held.rudder_angle_rad,
            shaft_rps: held.shaft_speed_rps,
        },
    ))
}

/// One run being set up: the scenario, its plant and the orders the plant starts with, and the
/// core's route. The autopilot's parameters and the link's timeout are the scenario's.
#[derive(Debug, Clone)]
pub struct Session<'a> {
    /// The scenario.
    pub scenario: &'a Scenario,
    /// The ship simulator, set to the initial state.
    pub plant: ShipPlant,
    /// What the plant holds until the first command.
    pub initial_orders: InitialOrders,
    /// The route in the core's f32 form.
    pub route: Route,
    /// What the run records beyond its figures (the trace file, the rows kept; D-RUN-65).
    pub recording: Recording,
}

impl<'a> Session<'a> {
    /// The session of `scenario` with its own ship (scaled by its `[ship.scale]`).
    pub fn new(scenario: &'a Scenario) -> Result<Self, RunError> {
        Self::with_ship(scenario, plant_ship(scenario)?)
    }

    /// The session of `scenario` with `ship` as the plant instead of the scenario's own ship.
    pub fn with_ship(scenario: &'a Scenario, ship: Ship) -> Result<Self, RunError> {
        let (plant, initial_orders) = build_plant_with_ship(scenario, ship)?;
        let route = core_route(&scenario.waypoints).map_err(|e| ScenarioError::Invalid {
            field: "route.waypoints".into(),
            reason: e.to_string(),
        })?;
        Ok(Self {
            scenario,
            plant,
            initial_orders,
            route,
            recording: Recording::default(),
        })
    }

    /// The same session streaming its trace to `path` (created or truncated) as it runs.
    pub fn with_trace_file(mut self, path: impl Into<PathBuf>) -> Self {
        self.recording.trace_file = Some(path.into());
        self
    }

    /// The same session keeping `keep` of its rows in memory.
    pub fn keeping(mut self, keep: KeepRows) -> Self {
        self.recording.keep = keep;
        self
    }

    /// The reply timeout of the scenario's link.
    pub fn timeout(&self) -> Duration {
        Duration::from_secs_f64(self.scenario.link.timeout_s)
    }

    /// Runs with `Autopilot::step` called directly, no bytes (the reference).
    pub fn run_in_process(self) -> Result<RunOutcome, RunError> {
        self.run_in_process_observed(None)
    }

    fn run_in_process_observed(mut self, out: Option<OwnShipOut>) -> Result<RunOutcome, RunError> {
        let mut side = InProcessSide::new(self.scenario.autopilot, self.route.clone())?;
        self.drive(&mut side, out)
    }

    /// The loop with `side`, through the own-ship output if there is one.
    fn drive(
        &mut self,
        side: &mut dyn AutopilotSide,
        out: Option<OwnShipOut>,
    ) -> Result<RunOutcome, RunError> {
        Ok(match out {
            Some(out) => run_loop(
                self.scenario,
                &mut self.plant,
                &mut WithOwnShipOut { inner: side, out },
                self.initial_orders,
                &self.recording,
            )?,
            None => run_loop(
                self.scenario,
                &mut self.plant,
                side,
                self.initial_orders,
                &self.recording,
            )?,
        })
    }

    /// Runs over an already built link (e.g. one end of a pty pair in a test), with an optional
    /// in-process peer behind it: uploads parameters and route, then runs the loop.
    pub fn run_over<L: Link>(
        self,
        link: L,
        peer: Option<Box<dyn LocalPeer + Send>>,
    ) -> Result<RunOutcome, RunError> {
        self.run_over_observed(link, peer, None)
    }

    fn run_over_observed<L: Link>(
        mut self,
        link: L,
        peer: Option<Box<dyn LocalPeer + Send>>,
        out: Option<OwnShipOut>,
    ) -> Result<RunOutcome, RunError> {
        let key = self
            .scenario
            .link
            .signing_key
            .map(autopilot_core::link::SigningKey::new);
        let mut side = LinkSide::new(link, peer, self.timeout())
            .with_control_period_us(control_period_us(self.scenario)?.get())
            .with_signing_key(key);
        side.upload(&self.scenario.autopilot, &self.route)?;
        self.drive(&mut side, out)
    }

    /// The NMEA sensor suite of the scenario (needs its `[geo] origin`).
    pub fn sensor_suite(&self) -> Result<SensorSuite, RunError> {
        let geo = self.scenario.geo.as_ref().ok_or_else(|| ScenarioError::Invalid {
            field: "geo.origin".into(),
            reason: "NMEA sentences need the scenario's geographic origin ([geo] origin = { lat_deg, lon_deg })".into(),
        })?;
        Ok(SensorSuite::new(
            self.scenario.nmea.clone(),
            geo.frame(),
            u64::from(control_period_us(self.scenario)?.get()),
        ))
    }

    /// Runs over an NMEA link built by the caller (`finisher`: what shuts down the node behind
    /// it), behind the scenario's fault injector.
    pub fn run_nmea_over<L: Link>(
        mut self,
        link: L,
        finisher: Option<Finisher>,
        out: Option<OwnShipOut>,
    ) -> Result<RunOutcome, RunError> {
        let link = FaultInjector::new(link, self.scenario.link.faults, self.scenario.sim.seed);
        let frame = self.geo_frame("an NMEA link")?;
        let route = route_sentences(&self.route, &frame).map_err(|e| ScenarioError::Invalid {
            field: "route.waypoints".into(),
            reason: e.to_string(),
        })?;
        let mut side = NmeaSide::new(link, self.sensor_suite()?, self.timeout(), finisher)
            .with_route(route)
            .with_bow_thruster(self.scenario.autopilot.track.bow_thruster_yaw_accel_radps2 > 0.0);
        self.drive(&mut side, out)
    }

    /// The scenario's local frame at its geographic origin, which `user` needs.
    fn geo_frame(&self, user: &str) -> Result<crate::geography::LocalFrame, ScenarioError> {
        self.scenario
            .geo
            .as_ref()
            .map(|g| g.frame())
            .ok_or_else(|| ScenarioError::Invalid {
                field: "geo.origin".into(),
                reason: format!("{user} needs the scenario's geographic origin"),
            })
    }

    /// The own-ship output to `spec` for this scenario.
    pub fn own_ship_out(&self, spec: &NmeaOutSpec, pace: Pace) -> Result<OwnShipOut, RunError> {
        let suite = self.sensor_suite()?;
        let frame = self.geo_frame("--nmea-out")?;
        Ok(OwnShipOut::open(
            spec,
            frame,
            suite,
            self.scenario.nmea.mmsi,
            self.scenario.nmea.out_mode,
            pace,
        )?)
    }

    /// Runs with the link the scenario names, behind the seeded fault injector.
    pub fn run(self) -> Result<RunOutcome, RunError> {
        self.run_observed(None)
    }

    /// As [`run`](Self::run), streaming own-ship sentences to `out` at every step.
    pub fn run_observed(self, out: Option<OwnShipOut>) -> Result<RunOutcome, RunError> {
        let scenario = self.scenario;
        // Every link but `inproc` is bytes behind the same fault injector and the same loop;
        // only how the raw link is opened (and whether an in-process node serves it) differs.
        let (raw, peer): (Box<dyn Link>, Option<Box<dyn LocalPeer + Send>>) = match &scenario
            .link
            .spec
        {
            LinkSpec::InProcess => return self.run_in_process_observed(out),
            LinkSpec::NmeaTcp(addr) => {
                let node = node_for(scenario)?;
                let (link, finisher) = spawn_tcp(addr, node, self.timeout())?;
                return self.run_nmea_over(link, Some(finisher), out);
            }
            LinkSpec::NmeaRemote(addr) => {
                let link = TcpLink::connect(addr, self.timeout())?;
                return self.run_nmea_over(link, None, out);
            }
            LinkSpec::NmeaSerial { path, baud } => {
                if path == "pty" {
                    let node = node_for(scenario)?;
                    let (link, finisher) = spawn_pty(node)?;
                    return self.run_nmea_over(link, Some(finisher), out);
                }
                let link = SerialLink::open(path, *baud)?;
                return self.run_nmea_over(link, None, out);
            }
            LinkSpec::Mem => {
                let (host_end, node_end) = MemPipe::pair();
                let node = AutopilotNode::new(control_period_us(scenario)?)
                    .with_session_salt(super::side::fresh_nonce());
                let key = scenario
                    .link
                    .signing_key
                    .map(autopilot_core::link::SigningKey::new);
                let restarts =
                    NodeRestarts::new(scenario.link.faults.restart_prob, scenario.sim.seed);
                (
                    Box::new(host_end),
                    Some(Box::new(
                        NodePeer::new(node, node_end)
                            .with_signing_key(key)
                            .with_restarts(restarts),
                    )),
                )
            }
            _ if scenario.link.faults.restart_prob > 0.0 => {
                return Err(remote_restart(&scenario.link.spec).into());
            }
            LinkSpec::Tcp(addr) => (Box::new(TcpLink::connect(addr, self.timeout())?), None),
            LinkSpec::Qemu(elf) => {
                // The firmware's node runs at the core's default control period; a scenario
                // with another step would be stepped with a different dt on the target.
                let period = control_period_us(scenario)?;
                if period != DEFAULT_CONTROL_PERIOD_US {
                    return Err(ScenarioError::Invalid {
                            field: "sim.dt_s".into(),
                            reason: format!(
                                "the QEMU firmware's autopilot runs every {DEFAULT_CONTROL_PERIOD_US} µs; this scenario steps every {period} µs"
                            ),
                        }
                        .into());
                }
                if scenario.link.signing_key.is_some() {
                    return Err(ScenarioError::Invalid {
                        field: "link.signing_key_hex".into(),
                        reason: "the QEMU firmware has no signing key provisioned; sign only links to a keyed node (mem, or serve --signing-key-hex)".into(),
                    }
                    .into());
                }
                let elf = elf
                    .clone()
                    .unwrap_or_else(|| PathBuf::from(crate::link::qemu::DEFAULT_FIRMWARE_ELF));
                (Box::new(QemuLink::spawn(&elf)?), None)
            }
            LinkSpec::Serial { path, baud } => (Box::new(SerialLink::open(path, *baud)?), None),
        };
        let link = FaultInjector::new(raw, scenario.link.faults, scenario.sim.seed);
        self.run_over_observed(link, peer, out)
    }
}

/// A node restart asked for on a link whose node the host does not run.
fn remote_restart(spec: &LinkSpec) -> ScenarioError {
    ScenarioError::Invalid {
        field: "link.faults.restart_prob".into(),
        reason: format!(
            "the node behind `{spec}` runs elsewhere and only restarts on its own side (`host-runner serve --faults restart=P`); the host restarts only the in-process node of the mem link"
        ),
    }
}

/// The control period in µs as the node wants it.
fn control_period_us(scenario: &Scenario) -> Result<NonZeroU32, RunError> {
    let us = (scenario.sim.dt_s * 1e6).round();
    if us > f64::from(u32::MAX) {
        return Err(ScenarioError::Invalid {
            field: "sim.dt_s".into(),
            reason: format!(
                "{} s is longer than the protocol's 4294 s",
                scenario.sim.dt_s
            ),
        }
        .into());
    }
    NonZeroU32::new(us as u32).ok_or_else(|| {
        ScenarioError::Invalid {
            field: "sim.dt_s".into(),
            reason: "rounds to 0 µs".into(),
        }
        .into()
    })
}

/// Runs `scenario` with the link it names.
pub fn run_scenario(scenario: &Scenario) -> Result<RunOutcome, RunError> {
    Session::new(scenario)?.run()
}

/// Runs `scenario` with the link it names, but with `ship` as the plant instead of the
/// scenario's own ship. The autopilot's parameters stay the scenario's: only the "true" ship
/// changes, as in a sensitivity study of model uncertainty (the paper's eq. 9).
pub fn run_scenario_with_ship(scenario: &Scenario, ship: Ship) -> Result<RunOutcome, RunError> {
    Session::with_ship(scenario, ship)?.run()
}

/// Runs `scenario` over `link` to an autopilot somewhere else (TCP, serial, a test thread),
/// behind the scenario's fault injector.
pub fn run_scenario_over<L: Link>(scenario: &Scenario, link: L) -> Result<RunOutcome, RunError> {
    if scenario.link.faults.restart_prob > 0.0 {
        return Err(remote_restart(&scenario.link.spec).into());
    }
    let link = FaultInjector::new(link, scenario.link.faults, scenario.sim.seed);
    Session::new(scenario)?.run_over(link, None)
}
