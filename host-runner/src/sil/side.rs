//! How the SIL loop reaches the autopilot: directly (the in-process reference) or through bytes
//! on a [`Link`] with the core's wire protocol, exactly as a bridge computer would.

use std::time::Duration;

use autopilot_core::autopilot::{Autopilot, AutopilotParams};
use autopilot_core::io::{Command, Measurement, StatusFlags};
use autopilot_core::link::{
    Acked, FrameDecoder, FrameMeta, FromAutopilot, MAX_FRAME_LEN, NackReason, RouteUpload,
    SessionStart, SigningKey, ToAutopilot, encode_frame_with,
};
use autopilot_core::node::DEFAULT_CONTROL_PERIOD_US;
use autopilot_core::route::Route;

use super::audit::RecentFrames;
use crate::link::{Link, LinkError, LinkStats};

/// What went wrong talking to the autopilot.
#[derive(Debug, thiserror::Error)]
pub enum SideError {
    /// The link failed.
    #[error(transparent)]
    Link(#[from] LinkError),
    /// The autopilot refused the route or the parameters.
    #[error("the autopilot refused the {what}: {reason}")]
    Refused {
        /// `route`, `parameters` or `start`.
        what: &'static str,
        /// Its reason.
        reason: String,
    },
    /// The node lost the session being configured, or what was uploaded in it, before `Start`
    /// (it restarted, or a reconnect reached a fresh node): answered `NoSession` or `NotReady`;
    /// the upload is repeated in a new session.
    #[error("the autopilot lost the {what} before the start (it restarted)")]
    SessionLost {
        /// What it lacks.
        what: &'static str,
    },
    /// No acknowledgement after every retry.
    #[error("no acknowledgement of the {what} from the autopilot after {tries} tries")]
    NoAck {
        /// What was sent.
        what: &'static str,
        /// How many times.
        tries: u32,
    },
    /// The core could not build the autopilot (in-process mode).
    #[error("autopilot parameters: {0}")]
    Params(#[source] autopilot_core::autopilot::ParamError),
    /// A message did not encode (a protocol bug).
    #[error("cannot encode a frame: {0}")]
    Encode(#[source] autopilot_core::link::EncodeError),
    /// An emulated NMEA sensor could not write its sentence.
    #[error(transparent)]
    Sensor(Box<super::nmea_sensors::SensorError>),
    /// The NMEA autopilot refused the route sent as WPL + RTE, or did not answer it.
    #[error("the NMEA autopilot did not take the route: {0}")]
    RouteRefused(String),
    /// The ship has a bow thruster, and the NMEA autopilot answers without a TRC for it
    /// (D-NMEA-28): it was not commissioned with the thruster.
    #[error(
        "the NMEA autopilot sends no thruster order (TRC) for the ship's bow thruster: {replies} \
         complete replies without one; serve it with the same ship (`serve --nmea --scenario`)"
    )]
    NoThrusterOrder {
        /// Complete replies without a TRC.
        replies: u32,
    },
    /// The thread serving the in-process autopilot node panicked.
    #[error("the in-process autopilot node's thread ended abnormally")]
    NodeThread,
}

/// The autopilot as the loop sees it.
pub trait AutopilotSide {
    /// Gives one measurement, returns the command answering it (`None`: none arrived in time).
    fn exchange(&mut self, meas: &Measurement, dt_s: f32) -> Result<Option<Command>, SideError>;
    /// As [`exchange`](Self::exchange), with the plant's own (f64) state the measurement was
    /// taken from, for sides that emulate sensors from it (the NMEA links) or report it.
    fn exchange_sample(
        &mut self,
        sample: &crate::record::PlantSample,
        meas: &Measurement,
        dt_s: f32,
    ) -> Result<Option<Command>, SideError> {
        let _ = sample;
        self.exchange(meas, dt_s)
    }
    /// Statistics so far.
    fn stats(&self) -> LinkStats;
    /// Called once after the last step (e.g. to fetch the node's counters and say stop).
    fn finish(&mut self) -> Result<(), SideError> {
        Ok(())
    }
    /// What the bridge read of the autopilot's alerts (NMEA links only).
    fn bridge_alerts(&self) -> Option<crate::record::BridgeAlerts> {
        None
    }
}

/// The reference: `Autopilot::step` called directly, no bytes.
#[derive(Debug)]
pub struct InProcessSide {
    autopilot: Autopilot,
}

impl InProcessSide {
    /// Builds the autopilot.
    pub fn new(params: AutopilotParams, route: Route) -> Result<Self, SideError> {
        Ok(Self {
            autopilot: Autopilot::new(params, route).map_err(SideError::Params)?,
        })
    }
}

impl AutopilotSide for InProcessSide {
    fn exchange(&mut self, meas: &Measurement, dt_s: f32) -> Result<Option<Command>, SideError> {
        Ok(Some(self.autopilot.step(Some(meas), dt_s)))
    }
    fn stats(&self) -> LinkStats {
        LinkStats::default()
    }
}

/// The far end of the link when it runs in this process: it is given the chance to read and
/// answer after every host send (lockstep), and exposes its counters.
pub trait LocalPeer {
    /// Reads whatever arrived on its end of the link and writes its answers.
    fn service(&mut self) -> Result<(), SideError>;
    /// Gives the node its clock, µs in the loop's time base (D-CORE-11); whatever it sends
    /// (the watchdog's failsafe orders) goes onto the link.
    fn tick(&mut self, now_us: u64) -> Result<(), SideError>;
    /// Frames its decoder rejected.
    fn frames_rejected(&self) -> u64;
    /// Messages its decoder accepted, with their sequence numbers, since the last call.
    fn take_accepted(&mut self) -> Vec<(u32, ToAutopilot)>;
    /// Messages it sent, with their sequence numbers, since the last call.
    fn take_sent(&mut self) -> Vec<(u32, FromAutopilot)>;
}

/// Tries of each upload request (parameters, route, start) before the host gives up: enough for
/// loss bursts of tens of frames (a 30 % Gilbert–Elliott loss with bursts of 8 frames fails 50
/// tries with a probability of the order of 10⁻³, D-RUN-23); a try costs one reply timeout on
/// a real link.
pub const UPLOAD_TRIES: u32 = 50;

/// The host end of the wire protocol over any [`Link`].
pub struct LinkSide<L: Link> {
    link: L,
    decoder: FrameDecoder<FromAutopilot>,
    seq: u32,
    timeout: Duration,
    retries: u32,
    peer: Option<Box<dyn LocalPeer + Send>>,
    sent: RecentFrames<ToAutopilot>,
    peer_sent: RecentFrames<FromAutopilot>,
    stats: LinkStats,
    inbox: Vec<FromAutopilot>,
    /// Control steps begun (the next measurement's step).
    step: u64,
    /// What was uploaded, to upload again to a node that lost it (a restart).
    uploaded: Option<(AutopilotParams, Route)>,
    session: u32,
    key: Option<SigningKey>,
    control_period_us: u32,
    nonce: u64,
}

/// A fresh session nonce from the standard library's randomly keyed hasher (D-LINK-02).
pub fn fresh_nonce() -> u64 {
    use std::hash::{BuildHasher, Hasher};
    let mut h = std::collections::hash_map::RandomState::new().build_hasher();
    h.write_u128(
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos()),
    );
    h.finish()
}

impl<L: Link> LinkSide<L> {
    /// A host end over `link`; `peer` is the in-process autopilot node behind it, if any.
    /// `timeout` is the longest wait for a reply on a real link.
    pub fn new(link: L, peer: Option<Box<dyn LocalPeer + Send>>, timeout: Duration) -> Self {
        Self {
            link,
            decoder: FrameDecoder::new(),
            seq: 0,
            timeout,
            retries: UPLOAD_TRIES,
            peer,
            sent: RecentFrames::default(),
            peer_sent: RecentFrames::default(),
            stats: LinkStats::default(),
            inbox: Vec::new(),
            step: 0,
            uploaded: None,
            session: 0,
            key: None,
            control_period_us: DEFAULT_CONTROL_PERIOD_US.get(),
            nonce: fresh_nonce(),
        }
    }

    /// The control period proposed at `Open`, µs (default: the core's default period).
    pub fn with_control_period_us(mut self, control_period_us: u32) -> Self {
        self.control_period_us = control_period_us;
        self
    }

    /// Signs every frame with `key` and accepts only replies signed with it (D-LINK-04).
    pub fn with_signing_key(mut self, key: Option<SigningKey>) -> Self {
        self.decoder.set_key(key.clone());
        self.key = key;
        self
    }

    /// The session id the autopilot chose (0 before `Open` was acknowledged).
    pub fn session(&self) -> u32 {
        self.session
    }

    /// The link (e.g. to read its fault counters).
    pub fn link(&self) -> &L {
        &self.link
    }

    /// Uploads parameters and route and starts the autopilot, each confirmed by its ack.
    ///
    /// A node that lost the parameters or the route before the start (a restart, a reconnect to
    /// a fresh node) is uploaded to again, up to the retry count (D-RUN-23).
    pub fn upload(&mut self, params: &AutopilotParams, route: &Route) -> Result<(), SideError> {
        self.uploaded = Some((*params, route.clone()));
        let mut lost = None;
        for _ in 0..self.retries {
            match self.upload_once(params, route) {
                Err(e @ SideError::SessionLost { .. }) => lost = Some(e),
                other => return other,
            }
        }
        Err(lost.unwrap_or(SideError::NoAck {
            what: "start",
            tries: self.retries,
        }))
    }

    /// Opens a session, loads parameters and route inside it and starts it (D-LINK-10).
    fn upload_once(&mut self, params: &AutopilotParams, route: &Route) -> Result<(), SideError> {
        // `Open` goes outside any session; its ack's header carries the new session's id, which
        // every later frame carries.
        self.session = 0;
        let open = SessionStart {
            control_period_us: self.control_period_us,
            nonce: self.nonce,
        };
        self.request(ToAutopilot::Open(open), Acked::Open, "session")?;
        self.request(ToAutopilot::SetParams(*params), Acked::Params, "parameters")?;
        let mut waypoints = heapless::Vec::new();
        for wp in route.waypoints() {
            // The route fits: it came from a `Route` of the same capacity.
            let _ = waypoints.push(*wp);
        }
        self.request(
            ToAutopilot::RouteUpload(RouteUpload { waypoints }),
            Acked::Route,
            "route",
        )?;
        self.request(ToAutopilot::Start, Acked::Start, "start")
    }

    fn send(&mut self, msg: ToAutopilot) -> Result<u32, SideError> {
        self.seq = self.seq.wrapping_add(1);
        let mut buf = [0u8; MAX_FRAME_LEN];
        let meta = FrameMeta {
            session: self.session,
            seq: self.seq,
        };
        let n = encode_frame_with(&msg, meta, self.key.as_ref(), &mut buf)
            .map_err(SideError::Encode)?;
        self.link.send(buf.get(..n).unwrap_or(&[]))?;
        self.stats.frames_sent += 1;
        if self.peer.is_some() {
            self.sent.insert(self.seq, msg);
        }
        Ok(self.seq)
    }

    /// Lets the local peer run, then collects every frame that has arrived. On a real link it
    /// waits up to the timeout for `done` to become true.
    fn receive(&mut self, done: &mut dyn FnMut(&FromAutopilot) -> bool) -> Result<(), SideError> {
        if let Some(peer) = self.peer.as_mut() {
            peer.service()?;
            self.audit();
        }
        let deadline = std::time::Instant::now() + self.timeout;
        let mut buf = [0u8; 512];
        loop {
            let wait = if self.link.is_lockstep() {
                Duration::ZERO
            } else {
                deadline.saturating_duration_since(std::time::Instant::now())
            };
            let n = self.link.recv(&mut buf, wait)?;
            let mut finished = false;
            for result in self.decoder.feed(buf.get(..n).unwrap_or(&[])) {
                match result {
                    Ok((header, msg)) => {
                        self.stats.frames_received += 1;
                        if matches!(
                            msg,
                            FromAutopilot::Ack {
                                what: Acked::Open,
                                ..
                            }
                        ) {
                            // The session the node opened (D-LINK-02, D-LINK-10); every copy
                            // of this host's Open names the same one.
                            self.session = header.session;
                        }
                        if self.peer.is_some() && self.peer_sent.get(header.seq) != Some(&msg) {
                            self.stats.corrupt_frames_accepted += 1;
                        }
                        finished |= done(&msg);
                        self.inbox.push(msg);
                    }
                    Err(_) => self.stats.host_frames_rejected += 1,
                }
            }
            // The deadline holds whether or not bytes arrive: a peer trickling garbage (or
            // anything but the awaited reply) cannot hold the host past its timeout (D-RUN-20).
            let expired = !self.link.is_lockstep() && std::time::Instant::now() >= deadline;
            if finished || expired || (n == 0 && self.link.is_lockstep()) {
                return Ok(());
            }
        }
    }

    /// Compares what the peer accepted with what the host sent, and records what it sent.
    fn audit(&mut self) {
        let Some(peer) = self.peer.as_mut() else {
            return;
        };
        for (seq, msg) in peer.take_accepted() {
            if self.sent.get(seq) != Some(&msg) {
                self.stats.corrupt_frames_accepted += 1;
            }
        }
        for (seq, msg) in peer.take_sent() {
            self.peer_sent.insert(seq, msg);
        }
        self.stats.node_frames_rejected = peer.frames_rejected();
    }

    /// Sends `msg` until its ack arrives (at most `retries` times). Retrying is safe: setting
    /// parameters or a route twice is idempotent, and a `Start` whose ack was lost is answered
    /// `Nack{Running}` on the retry, which therefore counts as its ack.
    fn request(
        &mut self,
        msg: ToAutopilot,
        want: Acked,
        what: &'static str,
    ) -> Result<(), SideError> {
        for attempt in 0..self.retries {
            let seq = self.send(msg.clone())?;
            self.inbox.clear();
            self.receive(&mut |m| {
                matches!(m, FromAutopilot::Ack { seq: s, .. } | FromAutopilot::Nack { seq: s, .. } if *s == seq)
            })?;
            for m in self.inbox.drain(..) {
                match m {
                    FromAutopilot::Ack { seq: s, what: w } if s == seq && w == want => {
                        return Ok(());
                    }
                    FromAutopilot::Nack {
                        seq: s,
                        reason: NackReason::Running,
                    } if s == seq && attempt > 0 && want == Acked::Start => return Ok(()),
                    FromAutopilot::Nack {
                        seq: s,
                        reason: NackReason::NoSession,
                    } if s == seq => {
                        // The node lost the session we opened (a restart): open it again.
                        return Err(SideError::SessionLost { what: "session" });
                    }
                    FromAutopilot::Nack {
                        seq: s,
                        reason: NackReason::NotReady { params_missing, .. },
                    } if s == seq && want == Acked::Start => {
                        return Err(SideError::SessionLost {
                            what: if params_missing {
                                "parameters"
                            } else {
                                "route"
                            },
                        });
                    }
                    FromAutopilot::Nack { seq: s, reason } if s == seq => {
                        return Err(SideError::Refused {
                            what,
                            reason: nack_text(&reason),
                        });
                    }
                    _ => {}
                }
            }
        }
        Err(SideError::NoAck {
            what,
            tries: self.retries,
        })
    }
}

impl<L: Link> LinkSide<L> {
    /// The node answered a measurement with `NotStarted`: it lost its session (a restart, or a
    /// reconnect to a fresh node). Upload parameters and route again and start it (D-RUN-23);
    /// when the acks do not come through (a lossy link), try again at the next such nack.
    fn restore_session(&mut self) -> Result<(), SideError> {
        let Some((params, route)) = self.uploaded.clone() else {
            return Ok(());
        };
        // The node has no session: open a new one and configure it inside (D-LINK-10).
        self.session = 0;
        match self.upload(&params, &route) {
            Ok(()) => {
                self.stats.sessions_restored += 1;
                Ok(())
            }
            Err(SideError::NoAck { .. }) => Ok(()),
            Err(e) => Err(e),
        }
    }
}

/// A readable reason of a nack.
pub fn nack_text(reason: &NackReason) -> String {
    match reason {
        NackReason::Route(e) => e.to_string(),
        NackReason::Params(p) => p.to_string(),
        NackReason::PeriodMismatch { node_period_us } => format!(
            "the autopilot runs every {node_period_us} µs; the host proposed another control period (sim.dt_s)"
        ),
        other => format!("{other:?}"),
    }
}

impl<L: Link> AutopilotSide for LinkSide<L> {
    fn exchange(&mut self, meas: &Measurement, _dt_s: f32) -> Result<Option<Command>, SideError> {
        self.link.begin_period(self.step);
        self.step += 1;
        if let Some(peer) = self.peer.as_mut() {
            // The in-process node's clock is the loop's time (D-CORE-11).
            peer.tick(meas.time_us)?;
        }
        let seq = self.send(ToAutopilot::Measurement(*meas))?;
        self.inbox.clear();
        let t = meas.time_us;
        self.receive(&mut |m| {
            matches!(m, FromAutopilot::Command(c) if c.time_us == t)
                || matches!(m, FromAutopilot::Nack { seq: s, reason: NackReason::NotStarted } if *s == seq)
        })?;
        let mut answer = None;
        let mut not_started = false;
        let mut failsafe = None;
        for m in self.inbox.drain(..) {
            match m {
                FromAutopilot::Command(c) if c.time_us == t && answer.is_none() => {
                    answer = Some(c);
                }
                FromAutopilot::Command(c) if c.status.contains(StatusFlags::LINK_LOST) => {
                    // The watchdog's own failsafe orders: obeyed (D-CORE-11).
                    self.stats.failsafe_orders_received += 1;
                    failsafe = Some(c);
                }
                FromAutopilot::Command(_) => self.stats.replies_stale += 1,
                FromAutopilot::Nack {
                    reason: NackReason::NotStarted,
                    ..
                } => not_started = true,
                _ => {}
            }
        }
        let answer = answer.or(failsafe);
        if answer.is_none() {
            self.stats.replies_missing += 1;
        }
        if not_started && answer.is_none() {
            self.restore_session()?;
        }
        Ok(answer)
    }

    fn stats(&self) -> LinkStats {
        self.stats
    }

    fn finish(&mut self) -> Result<(), SideError> {
        if self.peer.is_none() {
            // Ask a remote autopilot for its counters (best effort over a lossy link).
            for _ in 0..3 {
                self.send(ToAutopilot::Heartbeat { time_us: 0 })?;
                self.inbox.clear();
                self.receive(&mut |m| matches!(m, FromAutopilot::Heartbeat(_)))?;
                let status = self.inbox.iter().find_map(|m| match m {
                    FromAutopilot::Heartbeat(s) => Some(*s),
                    _ => None,
                });
                if let Some(s) = status {
                    self.stats.node_frames_rejected = u64::from(s.frames_rejected);
                    break;
                }
            }
        }
        Ok(())
    }
}
