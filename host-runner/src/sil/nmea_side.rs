//! The ship's end of an NMEA 0183 link (D-RUN-44): at the start the route goes to the
//! autopilot as WPL + RTE and its TXT answer is awaited (D-RUN-61); every control period the
//! emulated sensor suite ([`super::sensors`]) sends its sentences, the autopilot answers with
//! ROR (rudder order), PRC (shaft order), TRC for a ship with a bow thruster (its order,
//! D-NMEA-28), HTD (its controller state), ALF for every alert that changed, ALC every 30 s and
//! `$PXAPS` (its state), and the steering gear, the engine control and the thruster control
//! take the orders from ROR, PRC and TRC only. The bridge's view of the alerts (raised per alert,
//! from ALF) is what the run reports as its alarm counts (D-RUN-60).
//!
//! One period, for the control instant t_k (ticks τ are the sensors' sample times, see
//! [`super::sensors`]):
//!
//! ```text
//!  for every tick τ in (t_{k−1}, t_k]:  ZDA(τ) (unless already sent), the sentences due at τ
//!  ZDA(next tick after t_k)             the bus clock passes t_k: the autopilot steps for t_k
//!  ◄── ROR, PRC, (TRC), $PXAPS(t_k)     wait (up to the link timeout) for the status of t_k
//! ```
//!
//! A ROR whose order status is V (the core's failsafe) is taken as midships, the order the
//! core gives in failsafe; a reply without a ROR or a PRC with a rev/min demand, or (for a ship
//! with a bow thruster) without a TRC command in per cent, counts as missing, and the plant
//! holds the last orders (D-RUN-06).

use std::time::{Duration, Instant};

use std::collections::BTreeMap;

use autopilot_core::io::{AlarmFlags, Command, Measurement, Mode, StatusFlags};
use autopilot_nmea::bam::ALERTS;
use autopilot_nmea::node::ROUTE_TEXT_ID;
use autopilot_nmea::reader::SentenceReader;
use autopilot_nmea::sentence::Sentence;
use autopilot_nmea::sentences::alert::{parse_alc, parse_alf};
use autopilot_nmea::sentences::orders::{parse_htd, parse_prc, parse_ror, parse_status, parse_trc};
use autopilot_nmea::sentences::route::parse_txt;
use autopilot_nmea::writer::alerts::{AlertId, AlertState};
use autopilot_nmea::writer::orders::BOW_THRUSTER_NUMBER;

use super::nmea_sensors::{SensorError, SensorSuite, interpolate};
use super::side::{AutopilotSide, SideError};
use crate::link::{Link, LinkError, LinkStats};
use crate::record::{BridgeAlerts, PlantSample};

/// How often the route is sent when no answer comes (a lost sentence on a faulty link).
pub const ROUTE_TRIES: u32 = 3;

/// Waits for the in-process node behind the link when the run ends.
pub type Finisher = Box<dyn FnOnce() -> Result<u64, SideError> + Send>;

/// The host end of an NMEA link.
pub struct NmeaSide<L: Link> {
    link: Option<L>,
    suite: SensorSuite,
    reader: SentenceReader,
    previous: Option<(u64, PlantSample)>,
    last_clock_us: Option<u64>,
    timeout: Duration,
    stats: LinkStats,
    orders: ReplyOrders,
    bytes_sent: u64,
    finisher: Option<Finisher>,
    route: Option<Vec<u8>>,
    route_answer: Option<String>,
    alerts: BridgeAlerts,
    alert_states: BTreeMap<(Option<[u8; 3]>, u32, u32), AlertState>,
    alc_listed: u64,
    status_alarms: AlarmFlags,
}

/// The report name of an alert: the core's alarm name for the autopilot's own alerts
/// (`autopilot_nmea::bam::ALERTS`), else `MMM-identifier-instance`.
pub fn alert_name(id: &AlertId) -> String {
    if let Some(d) = ALERTS.iter().find(|d| d.id() == *id) {
        if let Some((_, name)) = AlarmFlags::NAMED.iter().find(|(f, _)| *f == d.flag) {
            return (*name).to_string();
        }
        if d.flag == AlarmFlags::LINK_LOST {
            return "link_lost".to_string();
        }
    }
    let m = id
        .manufacturer
        .map(|m| String::from_utf8_lossy(&m).into_owned())
        .unwrap_or_default();
    format!("{m}-{}-{}", id.identifier, id.instance)
}

fn mode_of(n: u8) -> Mode {
    match n {
        1 => Mode::Transit,
        2 => Mode::Approach,
        3 => Mode::Braking,
        4 => Mode::Astern,
        5 => Mode::Holding,
        6 => Mode::Failsafe,
        _ => Mode::Idle,
    }
}

impl From<SensorError> for SideError {
    fn from(e: SensorError) -> Self {
        SideError::Sensor(Box::new(e))
    }
}

impl<L: Link> NmeaSide<L> {
    /// The host end over `link`; `finisher`, if any, is called after the last step (it shuts
    /// down an in-process node and returns its count of refused sentences).
    pub fn new(link: L, suite: SensorSuite, timeout: Duration, finisher: Option<Finisher>) -> Self {
        NmeaSide {
            link: Some(link),
            suite,
            reader: SentenceReader::new(),
            previous: None,
            last_clock_us: None,
            timeout,
            stats: LinkStats::default(),
            orders: ReplyOrders::default(),
            bytes_sent: 0,
            finisher,
            route: None,
            route_answer: None,
            alerts: BridgeAlerts::default(),
            alert_states: BTreeMap::new(),
            alc_listed: 0,
            status_alarms: AlarmFlags::empty(),
        }
    }

    /// The ship has a bow thruster: every reply must carry its order in a TRC command
    /// (D-NMEA-28), else it counts as missing.
    pub fn with_bow_thruster(mut self, has_one: bool) -> Self {
        self.orders.bow_thruster = has_one;
        self
    }

    /// Sends `sentences` (the route as WPL + RTE, [`super::nmea_route`]) before the first
    /// period and requires the autopilot's TXT "ROUTE ACCEPTED" (D-RUN-61).
    pub fn with_route(mut self, sentences: Vec<u8>) -> Self {
        self.route = Some(sentences);
        self
    }

    fn upload_route(&mut self) -> Result<(), SideError> {
        let Some(route) = self.route.take() else {
            return Ok(());
        };
        for _ in 0..ROUTE_TRIES {
            self.send(&route)?;
            if let Some(text) = self.await_route_answer()? {
                return if text == "ROUTE ACCEPTED" {
                    Ok(())
                } else {
                    Err(SideError::RouteRefused(text))
                };
            }
        }
        Err(SideError::RouteRefused(format!(
            "no TXT answer to the WPL + RTE route in {ROUTE_TRIES} tries of {:?}",
            self.timeout
        )))
    }

    /// The text of the node's route answer, or `None` when none came within the timeout.
    fn await_route_answer(&mut self) -> Result<Option<String>, SideError> {
        let deadline = Instant::now() + self.timeout;
        let mut buf = [0u8; 512];
        loop {
            if let Some(text) = self.route_answer.take() {
                return Ok(Some(text));
            }
            let wait = deadline.saturating_duration_since(Instant::now());
            let link = self.link.as_mut().ok_or(LinkError::Closed)?;
            let lockstep = link.is_lockstep();
            let n = link.recv(&mut buf, if lockstep { Duration::ZERO } else { wait })?;
            for &b in buf.get(..n).unwrap_or(&[]) {
                if let Some(Ok(sentence)) = self.reader.push(b) {
                    self.stats.frames_received += 1;
                    self.observe(&sentence);
                }
            }
            if n == 0 && self.route_answer.is_none() && (lockstep || Instant::now() >= deadline) {
                return Ok(None);
            }
        }
    }

    fn count(&mut self, formatter: &str) {
        *self
            .alerts
            .sentences
            .entry(formatter.to_string())
            .or_insert(0) += 1;
    }

    /// Reads the status and alert sentences (HTD, ALF, ALC, ARC, TXT); false for others.
    fn observe(&mut self, sentence: &Sentence) -> bool {
        match sentence.formatter().as_ref().map(|f| &f[..]) {
            Some(b"HTD") => {
                self.count("HTD");
                if parse_htd(sentence).is_err() {
                    self.alerts.unreadable += 1;
                }
            }
            Some(b"ALF") => {
                self.count("ALF");
                match parse_alf(sentence) {
                    Ok(alf) => {
                        let key = (alf.id.manufacturer, alf.id.identifier, alf.id.instance);
                        let before = self.alert_states.insert(key, alf.state);
                        if before != Some(alf.state) {
                            self.alerts.changes += 1;
                        }
                        let was_quiet = matches!(
                            before,
                            None | Some(AlertState::Normal | AlertState::RectifiedUnacknowledged)
                        );
                        if alf.state == AlertState::ActiveUnacknowledged && was_quiet {
                            *self.alerts.raised.entry(alert_name(&alf.id)).or_insert(0) += 1;
                        }
                    }
                    Err(_) => self.alerts.unreadable += 1,
                }
            }
            Some(b"ALC") => {
                self.count("ALC");
                match parse_alc(sentence) {
                    Ok(alc) => {
                        if alc.number == 1 {
                            self.alc_listed = 0;
                        }
                        self.alc_listed += alc.entries().len() as u64;
                        if alc.number == alc.total {
                            self.alerts.last_listed = self.alc_listed;
                            self.alerts.max_listed = self.alerts.max_listed.max(self.alc_listed);
                        }
                    }
                    Err(_) => self.alerts.unreadable += 1,
                }
            }
            Some(b"ARC") => self.count("ARC"),
            Some(b"TXT") => {
                self.count("TXT");
                if let Ok(t) = parse_txt(sentence)
                    && t.identifier == ROUTE_TEXT_ID
                {
                    self.route_answer = Some(String::from_utf8_lossy(t.text).into_owned());
                }
            }
            _ => return false,
        }
        true
    }

    /// Bytes sent to the autopilot so far.
    pub fn bytes_sent(&self) -> u64 {
        self.bytes_sent
    }

    fn send(&mut self, bytes: &[u8]) -> Result<(), SideError> {
        let link = self.link.as_mut().ok_or(LinkError::Closed)?;
        // One sentence per send, so a fault injector acts on whole sentences.
        for line in bytes.split_inclusive(|&b| b == b'\n') {
            link.send(line)?;
            self.stats.frames_sent += 1;
        }
        self.bytes_sent += bytes.len() as u64;
        Ok(())
    }

    fn tick(&mut self, t_us: u64, s: &PlantSample) -> Result<(), SideError> {
        let mut out = Vec::with_capacity(512);
        if self.last_clock_us != Some(t_us) {
            self.suite.clock(t_us, &mut out)?;
            self.last_clock_us = Some(t_us);
        }
        self.suite
            .sentences(t_us, s, self.suite.due(t_us), &mut out)?;
        self.send(&out)
    }

    /// Waits for the `$PXAPS` of `t_us`; returns the command it closes.
    fn reply(&mut self, t_us: u64) -> Result<Option<Command>, SideError> {
        let deadline = Instant::now() + self.timeout;
        let mut buf = [0u8; 512];
        loop {
            let wait = deadline.saturating_duration_since(Instant::now());
            let link = self.link.as_mut().ok_or(LinkError::Closed)?;
            let lockstep = link.is_lockstep();
            let n = link.recv(&mut buf, if lockstep { Duration::ZERO } else { wait })?;
            for &b in buf.get(..n).unwrap_or(&[]) {
                let Some(framed) = self.reader.push(b) else {
                    continue;
                };
                let Ok(sentence) = framed else {
                    self.stats.host_frames_rejected += 1;
                    continue;
                };
                self.stats.frames_received += 1;
                if self.orders.offer(&sentence) {
                    continue;
                }
                if let Ok(st) = parse_status(&sentence) {
                    if st.time_us != t_us {
                        // A late reply: its orders steer nothing and count for nothing.
                        self.orders.discard();
                        self.stats.replies_stale += 1;
                        continue;
                    }
                    let orders = self.orders.close()?;
                    let alarms = AlarmFlags::from_bits_retain(st.alarms);
                    for (bit, name) in AlarmFlags::NAMED {
                        if alarms.contains(bit) && !self.status_alarms.contains(bit) {
                            *self
                                .alerts
                                .raised_by_status_bits
                                .entry(name.to_string())
                                .or_insert(0) += 1;
                        }
                    }
                    self.status_alarms = alarms;
                    let Some(Orders {
                        rudder,
                        shaft,
                        thruster,
                    }) = orders
                    else {
                        continue;
                    };
                    return Ok(Some(Command {
                        time_us: st.time_us,
                        rudder_order_rad: rudder,
                        shaft_order_rps: shaft,
                        mode: mode_of(st.mode),
                        active_leg: st.active_leg,
                        cross_track_m: st.cross_track_m,
                        heading_desired_rad: st.heading_desired_rad,
                        speed_desired_mps: st.speed_desired_mps,
                        status: StatusFlags::from_bits_retain(st.status),
                        alarms: AlarmFlags::from_bits_retain(st.alarms),
                        current_north_mps: st.current_north_mps,
                        current_east_mps: st.current_east_mps,
                        bow_thruster_order: thruster,
                    }));
                } else if !self.observe(&sentence) {
                    self.stats.host_frames_rejected += 1;
                }
            }
            if n == 0 && (lockstep || Instant::now() >= deadline) {
                return Ok(None);
            }
        }
    }
}

/// Complete replies without a TRC, none ever seen, after which a thruster ship's side gives
/// up: the autopilot at the other end was not commissioned with the ship's bow thruster.
pub const REPLIES_WITHOUT_TRC_LIMIT: u32 = 5;

/// The orders of one reply.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Orders {
    rudder: f32,
    shaft: f32,
    thruster: f32,
}

/// The orders of the reply being read: ROR, PRC and (a ship with a bow thruster) TRC, closed by
/// the `$PXAPS` of the step (D-NMEA-28).
#[derive(Debug, Default)]
struct ReplyOrders {
    /// The ship has a bow thruster: its order is required in every reply.
    bow_thruster: bool,
    ror: Option<f32>,
    prc: Option<f32>,
    trc: Option<f32>,
    trc_seen: bool,
    without_trc: u32,
}

impl ReplyOrders {
    /// Takes `sentence` if it is one of the orders (true), else leaves it (false). A ROR opens a
    /// reply (it is the first sentence of one): what is left of an earlier reply whose
    /// `$PXAPS` was lost is dropped. The bow thruster (number 1) takes a TRC command in per cent;
    /// a demand with mode V means no thrust; a status report, a demand in rev/min or another
    /// thruster's TRC is no order for it and leaves what the reply already gave.
    fn offer(&mut self, sentence: &Sentence) -> bool {
        if let Ok(r) = parse_ror(sentence) {
            self.prc = None;
            self.trc = None;
            self.ror = Some(r.starboard_rad.unwrap_or(0.0));
        } else if let Ok(p) = parse_prc(sentence) {
            self.prc = p.shaft_rps();
        } else if let Ok(t) = parse_trc(sentence) {
            if t.thruster_number == BOW_THRUSTER_NUMBER
                && let Some(order) = t.order_fraction()
            {
                self.trc = Some(order);
            }
        } else {
            return false;
        }
        true
    }

    /// The orders read so far belong to a late reply: dropped.
    fn discard(&mut self) {
        (self.ror, self.prc, self.trc) = (None, None, None);
    }

    /// The reply's `$PXAPS` arrived: its orders, `None` when one is missing (ROR, a PRC in
    /// rev/min, and for a thruster ship a usable TRC). A thruster ship's side that has had
    /// [`REPLIES_WITHOUT_TRC_LIMIT`] complete replies in a row without a TRC, and never one
    /// with it, fails with the reason instead of steering the ship without its thruster.
    fn close(&mut self) -> Result<Option<Orders>, SideError> {
        let (ror, prc, trc) = (self.ror.take(), self.prc.take(), self.trc.take());
        let (Some(rudder), Some(shaft)) = (ror, prc) else {
            return Ok(None);
        };
        if !self.bow_thruster {
            // A TRC to a ship without a thruster is nobody's order.
            return Ok(Some(Orders {
                rudder,
                shaft,
                thruster: 0.0,
            }));
        }
        let Some(thruster) = trc else {
            self.without_trc += 1;
            if !self.trc_seen && self.without_trc >= REPLIES_WITHOUT_TRC_LIMIT {
                return Err(SideError::NoThrusterOrder {
                    replies: self.without_trc,
                });
            }
            return Ok(None);
        };
        self.trc_seen = true;
        self.without_trc = 0;
        Ok(Some(Orders {
            rudder,
            shaft,
            thruster,
        }))
    }
}

fn sample_of(m: &Measurement) -> PlantSample {
    PlantSample {
        north_m: f64::from(m.north_m),
        east_m: f64::from(m.east_m),
        heading_rad: f64::from(m.heading_rad),
        surge_mps: f64::from(m.surge_mps),
        sway_mps: f64::from(m.sway_mps),
        surge_water_mps: f64::from(m.surge_water_mps),
        sway_water_mps: f64::from(m.sway_water_mps),
        yaw_rate_radps: f64::from(m.yaw_rate_radps),
        rudder_rad: f64::from(m.rudder_rad),
        shaft_rps: f64::from(m.shaft_rps),
        ..PlantSample::default()
    }
}

impl<L: Link> AutopilotSide for NmeaSide<L> {
    fn exchange(&mut self, meas: &Measurement, dt_s: f32) -> Result<Option<Command>, SideError> {
        self.exchange_sample(&sample_of(meas), meas, dt_s)
    }

    fn exchange_sample(
        &mut self,
        sample: &PlantSample,
        meas: &Measurement,
        _dt_s: f32,
    ) -> Result<Option<Command>, SideError> {
        self.upload_route()?;
        let t_k = meas.time_us;
        if let Some((t_prev, prev)) = self.previous {
            let h_us = t_k.saturating_sub(t_prev);
            let mut tau = self.suite.next_tick(t_prev);
            while tau < t_k {
                let theta = (tau - t_prev) as f64 / h_us as f64;
                let s = interpolate(&prev, sample, theta, h_us as f64 * 1e-6);
                self.tick(tau, &s)?;
                tau = self.suite.next_tick(tau);
            }
        }
        self.tick(t_k, sample)?;
        self.previous = Some((t_k, *sample));
        // The clock passes t_k: the autopilot steps.
        let next = self.suite.next_tick(t_k);
        let mut out = Vec::with_capacity(40);
        self.suite.clock(next, &mut out)?;
        self.last_clock_us = Some(next);
        self.send(&out)?;
        let answer = self.reply(t_k)?;
        if answer.is_none() {
            self.stats.replies_missing += 1;
        }
        Ok(answer)
    }

    fn stats(&self) -> LinkStats {
        self.stats
    }

    fn bridge_alerts(&self) -> Option<BridgeAlerts> {
        Some(self.alerts.clone())
    }

    fn finish(&mut self) -> Result<(), SideError> {
        // Close the link, then let the node behind it (if in process) report.
        self.link = None;
        if let Some(f) = self.finisher.take() {
            self.stats.node_frames_rejected = f()?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use autopilot_nmea::writer::orders::{Prc, Ror, Trc};
    use autopilot_nmea::writer::{Emit, write};

    fn sentence<E: Emit>(e: &E) -> Vec<u8> {
        let mut buf = [0u8; 82];
        let n = write(*b"AG", e, &mut buf).unwrap();
        buf[..n].to_vec()
    }

    fn text(body: &str) -> Vec<u8> {
        let x = body.bytes().skip(1).fold(0u8, |a, b| a ^ b);
        format!("{body}*{x:02X}\r\n").into_bytes()
    }

    /// One reply: the sentences offered in order, then the `$PXAPS` closing it.
    fn reply(o: &mut ReplyOrders, sentences: &[Vec<u8>]) -> Result<Option<Orders>, SideError> {
        for s in sentences {
            assert!(o.offer(&Sentence::parse_line(s).unwrap()), "not an order");
        }
        o.close()
    }

    fn command(thruster: f32) -> Command {
        Command {
            rudder_order_rad: 0.1,
            shaft_order_rps: 1.0,
            bow_thruster_order: thruster,
            ..Command::default()
        }
    }

    #[test]
    fn a_thruster_ship_takes_the_trc_order_and_needs_it_in_every_reply() {
        let mut o = ReplyOrders {
            bow_thruster: true,
            ..ReplyOrders::default()
        };
        let c = command(-0.25);
        let (ror, prc, trc) = (
            sentence(&Ror::from_command(&c)),
            sentence(&Prc::from_command(&c)),
            sentence(&Trc::from_command(&c)),
        );
        let got = reply(&mut o, &[ror.clone(), prc.clone(), trc.clone()])
            .unwrap()
            .unwrap();
        assert!((got.thruster + 0.25).abs() < 1e-6);
        assert!((got.rudder - 0.1).abs() < 1e-3 && (got.shaft - 1.0).abs() < 1e-3);
        // A reply without its TRC is incomplete (the plant holds the last orders), never an
        // error once a TRC has been seen.
        for _ in 0..2 * REPLIES_WITHOUT_TRC_LIMIT {
            assert_eq!(reply(&mut o, &[ror.clone(), prc.clone()]).unwrap(), None);
        }
        // Mode V is no thrust; a status report, a demand in rev/min and a stern thruster's
        // TRC are no order for the bow thruster and leave the reply's order as it was.
        let v = text("$AGTRC,1,,V,,V,,B,C");
        assert_eq!(
            reply(&mut o, &[ror.clone(), prc.clone(), v])
                .unwrap()
                .unwrap()
                .thruster,
            0.0
        );
        for other in [
            text("$AGTRC,1,50.0,P,,V,,B,R"),
            text("$AGTRC,1,300.0,R,,V,,B,C"),
            text("$AGTRC,2,50.0,P,,V,,B,C"),
        ] {
            let got = reply(
                &mut o,
                &[ror.clone(), prc.clone(), trc.clone(), other.clone()],
            );
            assert!((got.unwrap().unwrap().thruster + 0.25).abs() < 1e-6);
            assert_eq!(
                reply(&mut o, &[ror.clone(), prc.clone(), other]).unwrap(),
                None
            );
        }
        // A new ROR opens a reply: a TRC left from one whose `$PXAPS` was lost does not count.
        assert!(o.offer(&Sentence::parse_line(&trc).unwrap()));
        assert_eq!(reply(&mut o, &[ror, prc]).unwrap(), None);
    }

    #[test]
    fn a_node_that_never_sends_trc_to_a_thruster_ship_is_an_error_naming_the_cause() {
        let mut o = ReplyOrders {
            bow_thruster: true,
            ..ReplyOrders::default()
        };
        let c = command(0.5);
        let (ror, prc) = (
            sentence(&Ror::from_command(&c)),
            sentence(&Prc::from_command(&c)),
        );
        for _ in 1..REPLIES_WITHOUT_TRC_LIMIT {
            assert_eq!(reply(&mut o, &[ror.clone(), prc.clone()]).unwrap(), None);
        }
        let e = reply(&mut o, &[ror, prc]).unwrap_err().to_string();
        assert!(e.contains("TRC") && e.contains("bow thruster"), "{e}");
    }

    #[test]
    fn a_ship_without_a_thruster_ignores_trc() {
        let mut o = ReplyOrders::default();
        let c = command(0.8);
        let got = reply(
            &mut o,
            &[
                sentence(&Ror::from_command(&c)),
                sentence(&Prc::from_command(&c)),
                sentence(&Trc::from_command(&c)),
            ],
        )
        .unwrap()
        .unwrap();
        assert_eq!(got.thruster, 0.0);
        let got = reply(
            &mut o,
            &[
                sentence(&Ror::from_command(&c)),
                sentence(&Prc::from_command(&c)),
            ],
        );
        assert!(got.unwrap().is_some(), "no TRC needed");
    }
}
