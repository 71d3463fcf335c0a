//! The autopilot on an NMEA 0183 bus: sentences in; ROR, PRC (TRC for a ship with a bow
//! thruster), HTD, the alerts (ALF, ALC) and `$PXAPS` out, stepped on the bus's clock (D-NMEA-11); its route from WPL + RTE (D-NMEA-20);
//! its alerts commanded by ACN (D-NMEA-22 … 25). The same code runs in the host runner's
//! in-process NMEA node and in the firmware's NMEA build.
//!
//! ```text
//!  bytes ─► SentenceReader ─┬─ ZDA ───► clock (µs since the first ZDA)
//!                           ├─ WPL, RTE ─► RouteAssembler ─► route loaded / refused ─► TXT
//!                           ├─ ACN ───► AlertManager ─► ALF (changed) or ARC (refused)
//!                           └─ other ─► Decoder::parse ─► Aggregator::ingest(.., clock)
//!  ZDA(τ) with τ past the pending control instant c:
//!      Aggregator::measurement(c) ─► Autopilot::step ─► ROR, PRC, (TRC), HTD,
//!      ALF of every alert that changed, ALC when due (every 30 s), $PXAPS ─► tx
//! ```
//!
//! **Clock.** The node has no clock of its own on the bus: the sensor suite's ZDA sentences
//! set it. A sentence is stamped with the time of the latest ZDA before it. The first ZDA starts
//! the control schedule (instant 0); the step of instant c runs when a ZDA later than c arrives,
//! so that every sentence of instant c (sent after the ZDA of c) is in it. A ZDA that does not
//! advance the clock is counted and ignored; a jump over several control instants runs one step
//! (at the pending instant, with the data it has: stale data then fail the age limits) and
//! resumes at the next instant after the new clock.
//!
//! **Watchdog (D-NMEA-27).** The bus clock stops with the bus. A host that calls
//! [`NmeaNode::tick`] with a clock of its own (the firmware's timer, the runner's loop) gives the
//! node a watchdog: once a route is loaded and a step has run, no step for
//! `limits.failsafe_after_steps` control periods of that clock makes the node send the failsafe
//! orders (rudder midships, the failsafe shaft speed; mode failsafe) with the LINK LOST alarm
//! (its ALF), and again every period while the bus stays silent. The first ZDA after the
//! silence restarts the control schedule at the next instant after it, so the data held from
//! before the silence steer nothing; then, as the frame node (D-CORE-11),
//! [`RECOVERY_MEASUREMENTS`](autopilot_core::node::RECOVERY_MEASUREMENTS) accepted steps in a
//! row are answered with the failsafe orders until
//! the last, which steers again with `StatusFlags::LINK_RECOVERED`, and the alarm is rectified.
//! A step whose measurement the autopilot does not accept does not feed the watchdog (dead
//! sensors on a live bus trip it too). A host that never calls `tick` has no watchdog.
//!
//! **Route.** A node built with [`NmeaNode::awaiting_route`] has no route: until one is loaded
//! it answers every control instant with the idle orders (rudder midships, the failsafe shaft
//! speed, mode idle). A complete RTE message whose waypoints are all known is loaded while the
//! autopilot is idle or holding at the berth, and refused while it steers a voyage
//! (D-NMEA-21); either way a TXT sentence says what happened.

use autopilot_core::autopilot::{Autopilot, AutopilotParams, ParamError};
use autopilot_core::io::{AlarmFlags, Command, Measurement, Mode, StatusFlags, ValidFlags};
use autopilot_core::link::LinkState;
use autopilot_core::node::{RecoveryStep, recovery_step};
use autopilot_core::route::Route;

use crate::aggregate::{Aggregator, AggregatorConfig, ConfigError};
use crate::bam::{ALERTS, AcnOutcome, AlertManager};
use crate::field::UtcTime;
use crate::reader::SentenceReader;
use crate::route_exchange::{RouteAssembler, RouteEvent, RouteRejection};
use crate::sentence::Sentence;
use crate::sentences::orders::{ControllerStatus, write_status};
use crate::sentences::{Decoder, Parsed, Policy};
use crate::writer::alerts::{ALC_MAX_ENTRIES, Alc, Alf, Arc};
use crate::writer::orders::{Htd, HtdLimits, Prc, Ror, SteeringMode, Trc};
use crate::writer::route::Txt;
use crate::writer::{Emit, write};

/// Text identifier of the node's route reports in TXT (D-NMEA-21).
pub const ROUTE_TEXT_ID: u8 = 21;

/// Talker identifier of the autopilot's sentences (`AG`: autopilot, general).
pub const AUTOPILOT_TALKER: [u8; 2] = *b"AG";

/// How a node is set up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NodeConfig {
    /// The aggregator (origin, antenna, age limits).
    pub aggregator: AggregatorConfig,
    /// Which mode indicators are accepted.
    pub policy: Policy,
    /// The control period, µs (> 0).
    pub control_period_us: u64,
}

/// Why a node cannot be built.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NodeError {
    /// The aggregator configuration is invalid.
    Aggregator(ConfigError),
    /// The autopilot refused its parameters or route.
    Autopilot(ParamError),
    /// The control period is zero.
    Period,
    /// The route is invalid.
    Route(autopilot_core::route::RouteError),
}

impl core::fmt::Display for NodeError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            NodeError::Aggregator(e) => write!(f, "aggregator: {e:?}"),
            NodeError::Autopilot(e) => write!(f, "autopilot: {e}"),
            NodeError::Period => f.write_str("the control period must be positive"),
            NodeError::Route(e) => write!(f, "route: {e}"),
        }
    }
}

impl core::error::Error for NodeError {}

/// Counters of a node (saturating).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NodeCounters {
    /// Sentences framed (checksum good).
    pub sentences: u32,
    /// Candidate sentences the reader refused (framing, checksum).
    pub frame_errors: u32,
    /// Framed sentences whose data were refused or that are not parsed.
    pub rejected: u32,
    /// ZDA sentences that set the clock.
    pub clock_ticks: u32,
    /// ZDA sentences refused or not advancing the clock.
    pub clock_rejected: u32,
    /// Control steps run.
    pub steps: u32,
    /// Reply sentences that could not be written.
    pub write_errors: u32,
    /// WPL and RTE sentences read.
    pub route_sentences: u32,
    /// Routes loaded from the bridge.
    pub routes_accepted: u32,
    /// Route messages or waypoints refused (each reported in a TXT).
    pub routes_rejected: u32,
    /// The last refusal, if any.
    pub last_route_rejection: Option<RouteRejection>,
    /// Times the watchdog found the bus silent (D-NMEA-27).
    pub watchdog_trips: u32,
    /// Failsafe steps sent while the bus was silent.
    pub failsafe_steps: u32,
    /// Steps on the bus clock that ended a silence.
    pub recoveries: u32,
}

/// The watchdog's state, on the clock of [`NmeaNode::tick`] (D-NMEA-27).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Watchdog {
    /// The latest time `tick` gave, µs (monotonic: a smaller value is taken as the last).
    now_us: Option<u64>,
    /// The own-clock time of the last step whose measurement the autopilot accepted.
    fed_at_us: Option<u64>,
    /// Nominal, lost (failsafe orders every period) or recovering (valid steps again, fewer
    /// than [`RECOVERY_MEASUREMENTS`](autopilot_core::node::RECOVERY_MEASUREMENTS) in a row: still
    /// the failsafe orders).
    state: LinkState,
    /// Accepted steps in a row since the loss.
    valid_in_a_row: u16,
    /// The bus clock has not run since the trip: its next ZDA starts a new schedule.
    resync: bool,
    /// When the next failsafe step is due.
    next_send_us: u64,
}

/// The autopilot behind an NMEA byte stream.
#[derive(Clone, Debug)]
pub struct NmeaNode {
    reader: SentenceReader,
    decoder: Decoder,
    aggregator: Aggregator,
    autopilot: Autopilot,
    /// A route has been loaded (commissioned or from the bridge).
    route_loaded: bool,
    alerts: AlertManager,
    routes: RouteAssembler,
    period_us: core::num::NonZeroU64,
    epoch_us: Option<u64>,
    clock_us: u64,
    next_control_us: u64,
    counters: NodeCounters,
    last: Option<Command>,
    watchdog: Watchdog,
}

fn bump(c: &mut u32) {
    *c = c.saturating_add(1);
}

impl NmeaNode {
    /// A node running `params` on `route` (commissioned with its route).
    pub fn new(
        config: NodeConfig,
        params: AutopilotParams,
        route: Route,
    ) -> Result<Self, NodeError> {
        Self::build(config, Autopilot::new(params, route), true)
    }

    /// A node running `params` that takes its route from the bridge (WPL + RTE, D-NMEA-20).
    ///
    /// The autopilot is built (and its parameters validated) now, on a two-waypoint
    /// placeholder route it never steers on: until a route is loaded the node answers with the
    /// idle orders (D-NMEA-21); a route from the bridge then replaces the placeholder
    /// (`Autopilot::replace_route`, as if built on it).
    pub fn awaiting_route(config: NodeConfig, params: AutopilotParams) -> Result<Self, NodeError> {
        let placeholder = Route::new(&[
            autopilot_core::route::Waypoint::new(0.0, 0.0),
            autopilot_core::route::Waypoint::new(1000.0, 0.0),
        ])
        .map_err(NodeError::Route)?;
        Self::build(config, Autopilot::new(params, placeholder), false)
    }

    fn build(
        config: NodeConfig,
        autopilot: Result<Autopilot, ParamError>,
        route_loaded: bool,
    ) -> Result<Self, NodeError> {
        let Some(period_us) = core::num::NonZeroU64::new(config.control_period_us) else {
            return Err(NodeError::Period);
        };
        Ok(NmeaNode {
            reader: SentenceReader::new(),
            decoder: Decoder::new(config.policy),
            aggregator: Aggregator::new(config.aggregator).map_err(NodeError::Aggregator)?,
            autopilot: autopilot.map_err(NodeError::Autopilot)?,
            route_loaded,
            alerts: AlertManager::new(),
            routes: RouteAssembler::new(),
            period_us,
            epoch_us: None,
            clock_us: 0,
            next_control_us: 0,
            counters: NodeCounters::default(),
            last: None,
            watchdog: Watchdog::default(),
        })
    }

    /// Feeds bytes; reply sentences go to `tx`, one call per sentence.
    pub fn receive(&mut self, bytes: &[u8], tx: &mut impl FnMut(&[u8])) {
        for &b in bytes {
            self.receive_byte(b, tx);
        }
    }

    /// Feeds one byte.
    pub fn receive_byte(&mut self, byte: u8, tx: &mut impl FnMut(&[u8])) {
        let sentence = match self.reader.push(byte) {
            None => return,
            Some(Err(_)) => {
                bump(&mut self.counters.frame_errors);
                return;
            }
            Some(Ok(s)) => s,
        };
        bump(&mut self.counters.sentences);
        match sentence.formatter() {
            Some(f) if f == *b"ZDA" => {
                match crate::sentences::clock::parse(&sentence) {
                    Ok(zda) => self.on_clock(zda.unix_us(), tx),
                    Err(_) => bump(&mut self.counters.clock_rejected),
                }
                return;
            }
            Some(f) if f == *b"WPL" || f == *b"RTE" => {
                self.on_route_sentence(&sentence, tx);
                return;
            }
            _ => {}
        }
        match self.decoder.parse(&sentence) {
            Ok(Parsed::Acn(acn)) => self.on_alert_command(&acn, tx),
            Ok(parsed) if self.epoch_us.is_some() => self.aggregator.ingest(&parsed, self.clock_us),
            // Before the first ZDA the node has no time to stamp data with.
            Ok(_) | Err(_) => bump(&mut self.counters.rejected),
        }
    }

    fn on_route_sentence(&mut self, sentence: &Sentence, tx: &mut impl FnMut(&[u8])) {
        bump(&mut self.counters.route_sentences);
        let event = if sentence.formatter() == Some(*b"WPL") {
            match crate::sentences::route::parse_wpl_sentence(sentence) {
                Ok(wpl) => self.routes.waypoint(&wpl, self.aggregator.frame()),
                Err(_) => RouteEvent::Rejected(RouteRejection::BadName),
            }
        } else {
            match crate::sentences::route::parse_rte(sentence) {
                Ok(rte) => self.routes.route(rte),
                Err(_) => RouteEvent::Rejected(RouteRejection::OutOfSequence),
            }
        };
        let outcome = match event {
            RouteEvent::Pending => return,
            RouteEvent::Complete(route) => self.load_route(route),
            RouteEvent::Rejected(r) => Err(r),
        };
        let mut buf = [0u8; crate::sentence::MAX_SENTENCE_LEN];
        let written = match outcome {
            Ok(()) => {
                bump(&mut self.counters.routes_accepted);
                write(
                    AUTOPILOT_TALKER,
                    &Txt {
                        identifier: ROUTE_TEXT_ID,
                        text: b"ROUTE ACCEPTED",
                    },
                    &mut buf,
                )
            }
            Err(r) => {
                bump(&mut self.counters.routes_rejected);
                self.counters.last_route_rejection = Some(r);
                write(
                    AUTOPILOT_TALKER,
                    &Txt {
                        identifier: ROUTE_TEXT_ID,
                        text: r.text(),
                    },
                    &mut buf,
                )
            }
        };
        self.emit(written, &buf, tx);
    }

    /// Loads `route` unless a voyage is being steered (D-NMEA-21).
    fn load_route(&mut self, route: Route) -> Result<(), RouteRejection> {
        if self.route_loaded && !matches!(self.autopilot.mode(), Mode::Idle | Mode::Holding) {
            return Err(RouteRejection::Underway);
        }
        self.autopilot.replace_route(route);
        self.route_loaded = true;
        Ok(())
    }

    fn utc_of(&self, t_us: u64) -> Option<UtcTime> {
        let epoch = self.epoch_us?;
        crate::sentences::clock::Zda::from_unix_us(epoch.saturating_add(t_us)).map(|z| z.time)
    }

    fn on_alert_command(&mut self, acn: &crate::writer::alerts::Acn, tx: &mut impl FnMut(&[u8])) {
        let now = self.clock_us;
        match self.alerts.command(&acn.id, acn.command, now) {
            Ok(AcnOutcome::Changed(k) | AcnOutcome::Repeat(k)) => self.emit_alf(k, tx),
            Err(_) => {
                let arc = Arc {
                    time: self.utc_of(now),
                    id: acn.id,
                    command: acn.command,
                };
                self.emit_sentence(&arc, tx);
            }
        }
    }

    fn emit_sentence<E: Emit>(&mut self, sentence: &E, tx: &mut impl FnMut(&[u8])) {
        let mut buf = [0u8; crate::sentence::MAX_SENTENCE_LEN];
        let written = write(AUTOPILOT_TALKER, sentence, &mut buf);
        self.emit(written, &buf, tx);
    }

    fn emit_alf(&mut self, k: usize, tx: &mut impl FnMut(&[u8])) {
        let (Some(&slot), Some(d)) = (self.alerts.slot(k), ALERTS.get(k)) else {
            return;
        };
        let alf = Alf {
            sequence: self.alerts.next_alf_sequence(),
            time: self.utc_of(slot.changed_us),
            category: d.category,
            priority: d.priority,
            state: slot.state,
            id: d.id(),
            revision: slot.revision,
            escalation: 0,
            text: d.text,
        };
        self.emit_sentence(&alf, tx);
    }

    fn emit_alc(&mut self, sequence: u8, tx: &mut impl FnMut(&[u8])) {
        let (entries, n) = self.alerts.listed();
        let listed = entries.get(..n).unwrap_or(&[]);
        let total = AlertManager::alc_sentences(n);
        for number in 0..total {
            let from = number * ALC_MAX_ENTRIES;
            let chunk = listed
                .get(from..listed.len().min(from + ALC_MAX_ENTRIES))
                .unwrap_or(&[]);
            let alc = Alc {
                total: total as u8,
                number: number as u8 + 1,
                sequence,
                entries: chunk,
            };
            self.emit_sentence(&alc, tx);
        }
    }

    /// HTD of a step (D-NMEA-26): the controller's mode, limits, orders and the vessel heading.
    fn htd(&self, cmd: &Command, meas: &Measurement) -> Htd {
        let p = self.autopilot.params();
        let heading = (meas.valid.contains(ValidFlags::HEADING) && meas.heading_rad.is_finite())
            .then_some(meas.heading_rad);
        let limits = HtdLimits {
            rudder_limit_rad: p.heading.rudder_limit_rad,
            off_heading_limit_rad: p.track.course_limit_rad,
            off_track_limit_m: p.track.cross_track_limit_m,
        };
        let track_rad = self
            .route()
            .and_then(|r| r.leg(usize::from(cmd.active_leg)))
            .map(|(a, b)| libm::atan2f(b.east_m - a.east_m, b.north_m - a.north_m));
        let steering_mode = match cmd.mode {
            Mode::Transit | Mode::Approach => SteeringMode::Track,
            Mode::Braking | Mode::Astern | Mode::Holding => SteeringMode::StandAlone,
            Mode::Idle | Mode::Failsafe => SteeringMode::Rudder,
        };
        let mut htd = Htd::from_command(cmd, heading, &limits);
        htd.steering_mode = steering_mode;
        htd.track_rad = track_rad;
        if !cmd.heading_desired_rad.is_finite() {
            htd.heading_to_steer_rad = None;
        }
        htd
    }

    fn on_clock(&mut self, unix_us: u64, tx: &mut impl FnMut(&[u8])) {
        let Some(epoch) = self.epoch_us else {
            self.epoch_us = Some(unix_us);
            self.clock_us = 0;
            self.next_control_us = 0;
            bump(&mut self.counters.clock_ticks);
            return;
        };
        let Some(t) = unix_us.checked_sub(epoch).filter(|&t| t > self.clock_us) else {
            bump(&mut self.counters.clock_rejected);
            return;
        };
        bump(&mut self.counters.clock_ticks);
        if core::mem::take(&mut self.watchdog.resync) {
            // The first ZDA after the bus fell silent: the pending instant lies before the
            // silence and the data held for it are the silence's; the schedule resumes at the
            // first instant after this clock, on data that arrive from now on (D-NMEA-27).
            let p = self.period_us.get();
            self.next_control_us = (t / p).saturating_add(1).saturating_mul(p);
            self.clock_us = t;
            return;
        }
        if self.next_control_us < t && self.next_control_us <= self.clock_us {
            let c = self.next_control_us;
            self.step(c, tx);
            // The next instant after the new clock's previous value (one step per ZDA).
            let p = self.period_us.get();
            let behind = self.clock_us.saturating_sub(c) / self.period_us;
            self.next_control_us = c.saturating_add(behind.saturating_add(1).saturating_mul(p));
        }
        self.clock_us = t;
    }

    /// The node's own clock, `now_us` µs in a time base of its own (monotonic; a smaller value
    /// than the last is taken as the last). Call it at least once per control period. When the
    /// bus clock has run no step for `limits.failsafe_after_steps` periods of this clock (once a
    /// route is loaded and a step has run), the failsafe orders go to `tx`, then once per
    /// period while the bus stays silent (D-NMEA-27).
    pub fn tick(&mut self, now_us: u64, tx: &mut impl FnMut(&[u8])) {
        let now = self.watchdog.now_us.map_or(now_us, |last| last.max(now_us));
        self.watchdog.now_us = Some(now);
        let Some(fed_at) = self.watchdog.fed_at_us else {
            return;
        };
        if !self.route_loaded {
            return;
        }
        let period = self.period_us.get();
        let limit = u64::from(self.autopilot.params().limits.failsafe_after_steps)
            .max(1)
            .saturating_mul(period);
        let due = match self.watchdog.state {
            LinkState::Nominal if now.saturating_sub(fed_at) >= limit => {
                self.watchdog.state = LinkState::Lost;
                self.watchdog.valid_in_a_row = 0;
                self.watchdog.resync = true;
                bump(&mut self.counters.watchdog_trips);
                true
            }
            LinkState::Nominal => false,
            LinkState::Lost | LinkState::Recovering => now >= self.watchdog.next_send_us,
        };
        if due {
            // The bus time stands at its last value while the bus is silent (the alerts and the
            // status are stamped with it; the next step on the bus clock is later).
            let bus_now = self.clock_us;
            let meas = self.aggregator.measurement(bus_now);
            self.emit_failsafe(&meas, bus_now, tx);
        }
    }

    /// The failsafe orders of the watchdog (LINK LOST), stamped `bus_now`.
    fn emit_failsafe(&mut self, meas: &Measurement, bus_now: u64, tx: &mut impl FnMut(&[u8])) {
        if let Some(now) = self.watchdog.now_us {
            self.watchdog.next_send_us = now.saturating_add(self.period_us.get());
        }
        let mut cmd = self.autopilot.failsafe_command(bus_now);
        cmd.status |= StatusFlags::LINK_LOST;
        cmd.alarms |= AlarmFlags::LINK_LOST;
        bump(&mut self.counters.failsafe_steps);
        self.emit_step(&cmd, meas, bus_now, tx);
    }

    /// The watchdog's state: nominal, lost (the bus fell silent: failsafe orders) or
    /// recovering (valid steps again, fewer than
    /// [`RECOVERY_MEASUREMENTS`](autopilot_core::node::RECOVERY_MEASUREMENTS) in a row).
    pub const fn link_state(&self) -> LinkState {
        self.watchdog.state
    }

    fn step(&mut self, now_us: u64, tx: &mut impl FnMut(&[u8])) {
        let meas = self.aggregator.measurement(now_us);
        let dt_s = autopilot_core::node::dt_s_from_us(self.period_us.get());
        let accepted = self.route_loaded && self.autopilot.accepts(&meas, dt_s);
        if accepted {
            self.watchdog.fed_at_us = self.watchdog.now_us;
        }
        // After a loss, RECOVERY_MEASUREMENTS accepted steps in a row before steering again,
        // each answered with the failsafe orders until then (as the frame node, D-CORE-11).
        let recovered = match recovery_step(
            &mut self.watchdog.state,
            &mut self.watchdog.valid_in_a_row,
            accepted,
        ) {
            RecoveryStep::Steer => false,
            RecoveryStep::Recovered => {
                bump(&mut self.counters.recoveries);
                true
            }
            RecoveryStep::Failsafe => {
                bump(&mut self.counters.steps);
                self.emit_failsafe(&meas, now_us, tx);
                return;
            }
        };
        let mut cmd = if self.route_loaded {
            self.autopilot.step(Some(&meas), dt_s)
        } else {
            // No route yet: the idle orders.
            Command {
                time_us: now_us,
                rudder_order_rad: 0.0,
                shaft_order_rps: self.autopilot.params().limits.failsafe_shaft_rps,
                mode: Mode::Idle,
                ..Command::default()
            }
        };
        if recovered {
            cmd.status |= StatusFlags::LINK_RECOVERED;
        }
        bump(&mut self.counters.steps);
        self.emit_step(&cmd, &meas, now_us, tx);
    }

    /// The sentences of a step: ROR, PRC, TRC (a ship with a bow thruster), HTD, the alerts that changed, ALC when due, `$PXAPS`.
    fn emit_step(
        &mut self,
        cmd: &Command,
        meas: &Measurement,
        now_us: u64,
        tx: &mut impl FnMut(&[u8]),
    ) {
        let cmd = *cmd;
        self.last = Some(cmd);
        self.emit_sentence(&Ror::from_command(&cmd), tx);
        self.emit_sentence(&Prc::from_command(&cmd), tx);
        if self.autopilot.params().track.bow_thruster_yaw_accel_radps2 > 0.0 {
            // The bow-thruster order of a ship that has one (D-NMEA-28).
            self.emit_sentence(&Trc::from_command(&cmd), tx);
        }
        let htd = self.htd(&cmd, meas);
        self.emit_sentence(&htd, tx);
        let changed = self.alerts.update(cmd.alarms, now_us);
        for k in changed.slots() {
            self.emit_alf(k, tx);
        }
        if let Some(sequence) = self.alerts.alc_due(now_us) {
            self.emit_alc(sequence, tx);
        }
        let mut buf = [0u8; crate::sentence::MAX_SENTENCE_LEN];
        let status = write_status(&ControllerStatus::from_command(&cmd), &mut buf);
        self.emit(status, &buf, tx);
    }

    fn emit(
        &mut self,
        written: Result<usize, crate::writer::WriteError>,
        buf: &[u8],
        tx: &mut impl FnMut(&[u8]),
    ) {
        match written.ok().and_then(|n| buf.get(..n)) {
            Some(s) => tx(s),
            None => bump(&mut self.counters.write_errors),
        }
    }

    /// The counters.
    pub const fn counters(&self) -> &NodeCounters {
        &self.counters
    }

    /// The aggregator (its per-quantity counts).
    pub const fn aggregator(&self) -> &Aggregator {
        &self.aggregator
    }

    /// The decoder (its refusal counts).
    pub const fn decoder(&self) -> &Decoder {
        &self.decoder
    }

    /// The alert states and counters.
    pub const fn alerts(&self) -> &AlertManager {
        &self.alerts
    }

    /// The route in use (`None` before one is loaded).
    pub fn route(&self) -> Option<&Route> {
        self.route_loaded.then(|| self.autopilot.route())
    }

    /// The last command stepped.
    pub const fn last_command(&self) -> Option<&Command> {
        self.last.as_ref()
    }

    /// The clock, µs since the first ZDA (`None` before it).
    pub fn clock_us(&self) -> Option<u64> {
        self.epoch_us.map(|_| self.clock_us)
    }
}
