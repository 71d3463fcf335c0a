//! The byte-level autopilot: what the firmware runs and what the SIL runner talks to. Bytes of
//! [`ToAutopilot`] frames in, bytes of [`FromAutopilot`] frames out, and a clock input
//! ([`AutopilotNode::tick`]) for the watchdog.
//!
//! ```text
//!   host ──frames──► AutopilotNode::receive ──► FrameDecoder ──► session ──► Autopilot::step
//!   host ◄─frames─── tx(&[u8]) ◄── encode_frame ◄── one reply per intact request ◄──┘
//!   timer ──► AutopilotNode::tick(now_us) ──► watchdog ──► failsafe Command (unsolicited)
//! ```
//!
//! # Session protocol
//!
//! | host sends | node state | node does | reply |
//! |---|---|---|---|
//! | `Open(s)` (session 0) | not running | checks `s.control_period_us`; drops anything loaded; picks the session id (the same `s.nonce` as the open session's: keeps that session) | `Ack{Open}` (its header carries the session id) / `Nack{PeriodMismatch}` |
//! | `SetParams(p)` | session open, not running | `p.validate()`; keeps `p` if valid | `Ack{Params}` / `Nack{Params(reason)}` |
//! | `RouteUpload(w)` | session open, not running | `Route::from_vec(w)`; keeps it if valid | `Ack{Route}` / `Nack{Route(RouteError)}` |
//! | `Start` | session open, not running | `Autopilot::new(params, route)` of this session | `Ack{Start}` / `Nack{NotReady{..}}` / `Nack{Params(..)}` (also when `max_dt_s` < 1.5 T) |
//! | `SetParams`, `RouteUpload`, `Start` | no session | nothing | `Nack{NoSession}` |
//! | `Measurement(m)` | running | steps the autopilot (timing below) | `Command(step output)` |
//! | `Measurement(m)` | running, `m.time_us` ≤ previous (within `max_dt_s`) | nothing | `Nack{TimeNotIncreasing}` |
//! | `Measurement(m)` | running, `m.time_us` jumped by more than `max_dt_s` | counts it towards a re-synchronisation | `Nack{TimeJump}` |
//! | `Measurement(m)` | not running | nothing | `Nack{NotStarted}` |
//! | `Open`, `SetParams`, `RouteUpload`, `Start` | running | nothing | `Nack{Running}` (send `Stop` first) |
//! | `Stop` | any | ends the session: drops the autopilot and the session's parameters and route | `Ack{Stop}` |
//! | `Heartbeat{time_us}` | any | nothing | `Heartbeat(NodeStatus)`, `time_us` echoed |
//!
//! * **Exactly one reply per admitted frame**, and none for a rejected one (bad COBS, CRC,
//!   version, schema, direction, signature, length or message; another session; a duplicate or
//!   older sequence number): the host sees no answer, holds its last command and may repeat.
//!   A rejected frame is never acted on; it is counted in [`NodeStats`] by reason.
//! * A nack changes nothing: a refused route or parameter set leaves the previous one loaded.
//! * Acks and nacks carry the `seq` of the request's frame header; the node numbers its own
//!   frames from 0, wrapping. A command names its measurement by `time_us`.
//!
//! # Session and sequence (D-LINK-02, D-LINK-10)
//!
//! `Open` carries the host's control period and a nonce. The node refuses a period other than
//! its own, then drops whatever was loaded, picks the session id from the nonce, its salt
//! ([`AutopilotNode::with_session_salt`]) and its count of sessions, and every later frame of
//! the session (both ways) carries it in the header: the parameters, the route, `Start`, the
//! measurements and `Stop`. Configuration exists only inside the session it was loaded in, so a
//! configuration frame captured from one session and replayed into another is rejected (its
//! header names the old session) and cannot change what the node starts with. Frames of another
//! session than the open one are rejected unanswered (`rejected_session`); with no session open,
//! a frame of any session that changes nothing is answered (a measurement `Nack{NotStarted}`, a
//! configuration request `Nack{NoSession}`, a heartbeat, a stop), so a host whose node restarted
//! learns that it must open a session again. Inside the session the sequence numbers must
//! increase: a repeated one (a duplicate) or an older one (a replay, a late frame) is rejected
//! and counted, a gap is counted as lost frames. With a signing key
//! ([`AutopilotNode::set_signing_key`]) every frame must carry a valid HMAC-SHA-256-128 tag, so
//! none of this can be forged (`link::sign`).
//!
//! # Timing of the control steps (D-CORE-12)
//!
//! The step length comes from the measurements' time stamps (the sender's clock). With T the
//! nominal control period given to [`AutopilotNode::new`] and Δ = `time_us − previous time_us`:
//!
//! * the first measurement of a time base (after `Start`, after the watchdog tripped, after a
//!   re-synchronisation) is stepped with `dt_s` = T;
//! * otherwise with `dt_s` = Δ: profiles, rate limiters and integrators advance with measured
//!   time, whatever number of frames was lost on the way (round(Δ/T) − 1 periods are counted as
//!   missed in [`NodeStats::missed_periods`]);
//! * a Δ ≤ 0 within `max_dt_s` is `Nack{TimeNotIncreasing}`; a jump forward or back by more than
//!   `max_dt_s` is `Nack{TimeJump}` and does not move the time base, so one wild time stamp
//!   cannot latch the node. [`RESYNC_MEASUREMENTS`] jumped measurements in a row that are
//!   consistent among themselves (each 0 < Δ ≤ `max_dt_s` after the previous) make the node
//!   adopt the new time base: the last of them is stepped as the first of a time base and its
//!   command carries [`StatusFlags::TIME_RESYNC`];
//! * µs become seconds by [`dt_s_from_us`] (`us as f32 / 1e6`), the same on every target.
//!
//! # Watchdog (D-CORE-11)
//!
//! [`AutopilotNode::tick`] gives the node its own clock (the firmware's timer, the host's loop
//! in its time base). When no measurement the autopilot accepts has arrived for
//! `failsafe_after_steps` periods of that clock, the node goes to [`LinkState::Lost`]: it sends
//! the failsafe orders ([`Autopilot::failsafe_command`]: rudder midships, shaft at
//! `failsafe_shaft_rps`, [`StatusFlags::LINK_LOST`], [`AlarmFlags::LINK_LOST`]) at once and
//! then every period, drops its time base and reports the state in heartbeats. Recovery needs
//! [`RECOVERY_MEASUREMENTS`] accepted measurements in a row; until then each is answered with
//! the failsafe orders ([`LinkState::Recovering`]), the last is stepped as the first of a time
//! base and its command carries [`StatusFlags::LINK_RECOVERED`]. A node that is never ticked
//! has no watchdog (the autopilot's own failsafe on rejected input still works).
//!
//! Time and memory: the node holds its decoder buffer and one reply buffer (each
//! [`MAX_FRAME_LEN`] bytes), the loaded parameters and route and the autopilot, all inline.
//! Handling a frame or a tick costs at most one autopilot step.

use core::num::NonZeroU32;

use crate::autopilot::{Autopilot, AutopilotParams};
use crate::io::{AlarmFlags, Command, Measurement, StatusFlags};
use crate::link::{
    Acked, DecodeError, FrameDecoder, FrameMeta, FromAutopilot, Header, LinkState, MAX_FRAME_LEN,
    NackReason, NodeStatus, ParamReject, SessionStart, SessionState, SigningKey, ToAutopilot,
    encode_frame_with,
};
use crate::route::Route;

/// The nominal control period of [`AutopilotNode::default`]: 1 000 000 µs = 1 s, the paper's
/// controller update (once per 1 s RK4 step: paper §4.1; D-CORE-02 and
/// ambiguity 29, decided as zero-order hold). A host on another period is refused at `Start`
/// (`Nack{PeriodMismatch}`); a node for another period is made with [`AutopilotNode::new`].
pub const DEFAULT_CONTROL_PERIOD_US: NonZeroU32 = match NonZeroU32::new(1_000_000) {
    Some(period) => period,
    None => NonZeroU32::MIN,
};

/// Accepted measurements in a row that end the watchdog's failsafe (D-CORE-11): two to
/// measure one interval of the new stream, a third to confirm it, so that one stray frame (a
/// late or repeated one that got through) cannot end the failsafe.
pub const RECOVERY_MEASUREMENTS: u16 = 3;

/// Jumped measurements in a row, consistent among themselves, that make the node adopt their
/// time base (D-CORE-12); the same reasoning as [`RECOVERY_MEASUREMENTS`].
pub const RESYNC_MEASUREMENTS: u16 = 3;

/// Converts a time difference in µs to the `dt_s` handed to [`Autopilot::step`]:
/// `us as f32 / 1e6`. Two IEEE-754 operations (u64 → f32 rounds to nearest even, then one
/// division), so the result is identical on host and target. A host that wants to reproduce
/// the node's steps calls this function.
pub fn dt_s_from_us(us: u64) -> f32 {
    us as f32 / 1.0e6
}

/// Counters of the node, all wrapping.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct NodeStats {
    /// Frames received intact and handled.
    pub frames_ok: u32,
    /// Frames rejected: longer than the decoder buffer.
    pub rejected_oversized: u32,
    /// Frames rejected: invalid COBS.
    pub rejected_cobs: u32,
    /// Frames rejected: too short.
    pub rejected_truncated: u32,
    /// Frames rejected: CRC mismatch.
    pub rejected_bad_crc: u32,
    /// Frames rejected: another protocol version.
    pub rejected_version: u32,
    /// Frames rejected: good CRC but not a valid message.
    pub rejected_malformed: u32,
    /// Frames rejected: travelling the other way (the node's own replies, echoed).
    pub rejected_direction: u32,
    /// Frames rejected: built from other message definitions (schema hash).
    pub rejected_schema: u32,
    /// Frames rejected: unsigned with a key, signed without one, or a bad signature.
    pub rejected_signature: u32,
    /// Frames rejected: of another session than the running one.
    pub rejected_session: u32,
    /// Frames rejected: the sequence number of the previous frame again (a duplicate).
    pub rejected_duplicate: u32,
    /// Frames rejected: an older sequence number (a replay or a late frame).
    pub rejected_stale: u32,
    /// Frames missing in the incoming sequence (gaps in `seq` inside a session).
    pub frames_lost: u32,
    /// Measurements refused for a time jump beyond `max_dt_s`.
    pub time_jumps: u32,
    /// New time bases adopted after a jump.
    pub time_resyncs: u32,
    /// Times the watchdog went to the failsafe.
    pub watchdog_trips: u32,
    /// Times the watchdog recovered.
    pub recoveries: u32,
    /// Failsafe commands the watchdog sent on its own (not answers to measurements).
    pub failsafe_commands_sent: u32,
    /// Nacks sent.
    pub nacks_sent: u32,
    /// Commands sent.
    pub commands_sent: u32,
    /// Control periods stepped without a measurement because their frames were missing.
    pub missed_periods: u32,
    /// Replies that could not be encoded (cannot happen with this protocol's messages).
    pub encode_errors: u32,
}

impl NodeStats {
    /// Frames rejected by the decoder, all reasons.
    pub fn frames_rejected(&self) -> u32 {
        self.rejected_oversized
            .wrapping_add(self.rejected_cobs)
            .wrapping_add(self.rejected_truncated)
            .wrapping_add(self.rejected_bad_crc)
            .wrapping_add(self.rejected_version)
            .wrapping_add(self.rejected_malformed)
            .wrapping_add(self.rejected_direction)
            .wrapping_add(self.rejected_schema)
            .wrapping_add(self.rejected_signature)
            .wrapping_add(self.rejected_session)
            .wrapping_add(self.rejected_duplicate)
            .wrapping_add(self.rejected_stale)
    }

    fn count_rejected(&mut self, e: DecodeError) {
        let counter = match e {
            DecodeError::Oversized => &mut self.rejected_oversized,
            DecodeError::Cobs => &mut self.rejected_cobs,
            DecodeError::Truncated => &mut self.rejected_truncated,
            DecodeError::BadCrc => &mut self.rejected_bad_crc,
            DecodeError::UnsupportedVersion(_) => &mut self.rejected_version,
            DecodeError::Malformed(_) => &mut self.rejected_malformed,
            DecodeError::WrongDirection(_) => &mut self.rejected_direction,
            DecodeError::SchemaMismatch(_) => &mut self.rejected_schema,
            DecodeError::Unsigned
            | DecodeError::UnexpectedSignature
            | DecodeError::BadSignature => &mut self.rejected_signature,
        };
        bump(counter);
    }
}

fn bump(counter: &mut u32) {
    *counter = counter.wrapping_add(1);
}

/// The watchdog's state besides [`LinkState`] (D-CORE-11).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Watchdog {
    state: LinkState,
    /// The node's clock at the last tick, µs (`None`: never ticked, no watchdog).
    now_us: Option<u64>,
    /// The node's clock when the last accepted measurement arrived (or the session started).
    fed_at_us: Option<u64>,
    /// When the next failsafe command is due while lost.
    next_send_us: u64,
    /// Accepted measurements in a row while recovering.
    valid_in_a_row: u16,
}

/// A time stamp stream the node may switch to (D-CORE-12).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct JumpCandidate {
    last_time_us: u64,
    in_a_row: u16,
}

/// The autopilot behind a byte link (see the module docs for the session protocol).
#[derive(Clone, Debug)]
pub struct AutopilotNode {
    decoder: FrameDecoder<ToAutopilot>,
    tx_buf: [u8; MAX_FRAME_LEN],
    tx_seq: u32,
    control_period_us: NonZeroU32,
    params: Option<AutopilotParams>,
    route: Option<Route>,
    autopilot: Option<Autopilot>,
    last_time_us: Option<u64>,
    jump: Option<JumpCandidate>,
    watchdog: Watchdog,
    /// Status bits for the next command (re-synchronised, recovered).
    pending_status: StatusFlags,
    session_id: u32,
    /// The nonce of the `Open` that opened the session.
    session_nonce: u64,
    session_salt: u64,
    sessions_started: u32,
    rx_seq: Option<u32>,
    stats: NodeStats,
}

impl Default for AutopilotNode {
    /// A node with the [`DEFAULT_CONTROL_PERIOD_US`] nominal period.
    fn default() -> Self {
        Self::new(DEFAULT_CONTROL_PERIOD_US)
    }
}

impl AutopilotNode {
    /// A node with nothing loaded, expecting a measurement every `control_period_us`.
    pub fn new(control_period_us: NonZeroU32) -> Self {
        Self {
            decoder: FrameDecoder::new(),
            tx_buf: [0; MAX_FRAME_LEN],
            tx_seq: 0,
            control_period_us,
            params: None,
            route: None,
            autopilot: None,
            last_time_us: None,
            jump: None,
            watchdog: Watchdog::default(),
            pending_status: StatusFlags::empty(),
            session_id: 0,
            session_nonce: 0,
            session_salt: 0,
            sessions_started: 0,
            rx_seq: None,
            stats: NodeStats::default(),
        }
    }

    /// The node with `salt` mixed into every session id (D-LINK-02). Give each node instance
    /// (each boot, each served connection) a fresh salt from an entropy source (a board's TRNG,
    /// e.g. the STM32F4 RNG peripheral): then a whole captured session, `Open` included,
    /// replays into a session of another id. A node without one (salt 0, the QEMU board) opens
    /// the same ids after every reboot; D-LINK-11 records that risk and its mitigation.
    pub fn with_session_salt(mut self, salt: u64) -> Self {
        self.session_salt = salt;
        self
    }

    /// Sets the shared signing key (`None`: unsigned frames). With a key every frame must be
    /// signed with it and every reply is (D-LINK-04).
    pub fn set_signing_key(&mut self, key: Option<SigningKey>) {
        self.decoder.set_key(key);
    }

    /// The session id of the running session (0: none).
    pub fn session_id(&self) -> u32 {
        self.session_id
    }

    /// The watchdog's state.
    pub fn link_state(&self) -> LinkState {
        self.watchdog.state
    }

    /// The node's clock: `now_us` µs in its own time base (monotonic; a smaller value than the
    /// last is taken as the last). Call it at least once per control period (the firmware's
    /// timer, the host loop). When the watchdog trips or, while lost, once per period, a
    /// failsafe command frame is handed to `tx` (D-CORE-11).
    pub fn tick(&mut self, now_us: u64, tx: &mut impl FnMut(&[u8])) {
        let now = self.watchdog.now_us.map_or(now_us, |last| last.max(now_us));
        self.watchdog.now_us = Some(now);
        let Some(autopilot) = self.autopilot.as_ref() else {
            return;
        };
        let period = u64::from(self.control_period_us.get());
        let fed_at = *self.watchdog.fed_at_us.get_or_insert(now);
        let limit =
            u64::from(autopilot.params().limits.failsafe_after_steps).saturating_mul(period);
        let due = match self.watchdog.state {
            LinkState::Nominal if now.saturating_sub(fed_at) >= limit => {
                self.watchdog.state = LinkState::Lost;
                self.watchdog.valid_in_a_row = 0;
                self.last_time_us = None;
                self.jump = None;
                bump(&mut self.stats.watchdog_trips);
                true
            }
            LinkState::Nominal => false,
            LinkState::Lost | LinkState::Recovering => now >= self.watchdog.next_send_us,
        };
        if due {
            self.watchdog.next_send_us = now.saturating_add(period);
            if let Some(cmd) = self.failsafe_command(None) {
                bump(&mut self.stats.failsafe_commands_sent);
                self.send(&FromAutopilot::Command(cmd), tx);
            }
        }
    }

    /// The watchdog's failsafe orders, naming the measurement `time_us` (else the last one).
    fn failsafe_command(&mut self, time_us: Option<u64>) -> Option<Command> {
        let autopilot = self.autopilot.as_mut()?;
        let t = time_us.or(self.last_time_us).unwrap_or(0);
        let mut cmd = autopilot.failsafe_command(t);
        cmd.status |= StatusFlags::LINK_LOST;
        cmd.alarms |= AlarmFlags::LINK_LOST;
        Some(cmd)
    }

    /// Takes received bytes (any split: partial frames, several frames, garbage) and hands each
    /// reply frame, delimiters included, to `tx` as soon as it is encoded.
    pub fn receive(&mut self, bytes: &[u8], tx: &mut impl FnMut(&[u8])) {
        for &byte in bytes {
            self.receive_byte(byte, tx);
        }
    }

    /// Takes one received byte (for a UART interrupt or polling loop); see [`Self::receive`].
    pub fn receive_byte(&mut self, byte: u8, tx: &mut impl FnMut(&[u8])) {
        match self.decoder.push(byte) {
            None => {}
            Some(Err(e)) => self.stats.count_rejected(e),
            Some(Ok((header, msg))) => {
                let in_session = self.session_id != 0 && header.session == self.session_id;
                if self.admit(&header, &msg, in_session) {
                    bump(&mut self.stats.frames_ok);
                    let reply = self.handle(header.seq, msg, in_session);
                    self.send(&reply, tx);
                }
            }
        }
    }

    /// The session state.
    pub fn session(&self) -> SessionState {
        if self.autopilot.is_some() {
            SessionState::Running
        } else if self.params.is_some() && self.route.is_some() {
            SessionState::Ready
        } else {
            SessionState::Configuring
        }
    }

    /// The counters.
    pub fn stats(&self) -> &NodeStats {
        &self.stats
    }

    /// The nominal control period, µs.
    pub fn control_period_us(&self) -> NonZeroU32 {
        self.control_period_us
    }

    /// The loaded parameters, if any.
    pub fn params(&self) -> Option<&AutopilotParams> {
        self.params.as_ref()
    }

    /// The loaded route, if any.
    pub fn route(&self) -> Option<&Route> {
        self.route.as_ref()
    }

    /// The running autopilot, if started.
    pub fn autopilot(&self) -> Option<&Autopilot> {
        self.autopilot.as_ref()
    }

    /// Time stamp of the last measurement stepped since `Start`, µs.
    pub fn last_time_us(&self) -> Option<u64> {
        self.last_time_us
    }

    /// The session and sequence checks (module docs); counts what it rejects.
    fn admit(&mut self, header: &Header, msg: &ToAutopilot, in_session: bool) -> bool {
        if !in_session {
            let open = self.session_id != 0;
            let admitted = match msg {
                // A host that does not know the id yet opens a session or probes.
                ToAutopilot::Open(_) => header.session == 0,
                ToAutopilot::Heartbeat { .. } => header.session == 0 || !open,
                // With no session open, of any session: what changes nothing here, answered so
                // that a host whose node restarted learns it must open a session again
                // (D-LINK-02, D-LINK-10). While a session is open, never: a replayed frame of
                // an older session is refused and changes nothing.
                ToAutopilot::Measurement(_)
                | ToAutopilot::Stop
                | ToAutopilot::SetParams(_)
                | ToAutopilot::RouteUpload(_)
                | ToAutopilot::Start => !open,
            };
            if !admitted {
                bump(&mut self.stats.rejected_session);
            }
            return admitted;
        }
        if let Some(last) = self.rx_seq {
            let ahead = header.seq.wrapping_sub(last);
            if ahead == 0 {
                bump(&mut self.stats.rejected_duplicate);
                return false;
            }
            if ahead > u32::MAX / 2 {
                bump(&mut self.stats.rejected_stale);
                return false;
            }
            self.stats.frames_lost = self.stats.frames_lost.wrapping_add(ahead.wrapping_sub(1));
        }
        self.rx_seq = Some(header.seq);
        true
    }

    fn send(&mut self, reply: &FromAutopilot, tx: &mut impl FnMut(&[u8])) {
        let meta = FrameMeta {
            session: self.session_id,
            seq: self.tx_seq,
        };
        match encode_frame_with(reply, meta, self.decoder.key(), &mut self.tx_buf) {
            Ok(n) => {
                self.tx_seq = self.tx_seq.wrapping_add(1);
                match reply {
                    FromAutopilot::Nack { .. } => {
                        self.stats.nacks_sent = self.stats.nacks_sent.wrapping_add(1);
                    }
                    FromAutopilot::Command(_) => {
                        self.stats.commands_sent = self.stats.commands_sent.wrapping_add(1);
                    }
                    FromAutopilot::Ack { .. } | FromAutopilot::Heartbeat(_) => {}
                }
                if let Some(frame) = self.tx_buf.get(..n) {
                    tx(frame);
                }
            }
            Err(_) => self.stats.encode_errors = self.stats.encode_errors.wrapping_add(1),
        }
    }

    fn handle(&mut self, seq: u32, msg: ToAutopilot, in_session: bool) -> FromAutopilot {
        let running = self.autopilot.is_some();
        let nack = |reason| FromAutopilot::Nack { seq, reason };
        let ack = |what| FromAutopilot::Ack { seq, what };
        match msg {
            ToAutopilot::Measurement(m) => self.on_measurement(seq, &m),
            ToAutopilot::Open(_)
            | ToAutopilot::RouteUpload(_)
            | ToAutopilot::SetParams(_)
            | ToAutopilot::Start
                if running =>
            {
                nack(NackReason::Running)
            }
            ToAutopilot::Open(request) => self.open(seq, request, ack(Acked::Open)),
            ToAutopilot::RouteUpload(_) | ToAutopilot::SetParams(_) | ToAutopilot::Start
                if !in_session =>
            {
                nack(NackReason::NoSession)
            }
            ToAutopilot::RouteUpload(upload) => match Route::from_vec(upload.waypoints) {
                Ok(route) => {
                    self.route = Some(route);
                    ack(Acked::Route)
                }
                Err(e) => nack(NackReason::Route(e)),
            },
            ToAutopilot::SetParams(params) => match params.validate() {
                Ok(()) => {
                    self.params = Some(params);
                    ack(Acked::Params)
                }
                Err(e) => nack(NackReason::Params((&e).into())),
            },
            ToAutopilot::Start => self.start(seq, ack(Acked::Start)),
            ToAutopilot::Stop => {
                if in_session {
                    self.close_session();
                }
                ack(Acked::Stop)
            }
            ToAutopilot::Heartbeat { time_us } => FromAutopilot::Heartbeat(NodeStatus {
                echo_time_us: time_us,
                session: self.session(),
                frames_ok: self.stats.frames_ok,
                frames_rejected: self.stats.frames_rejected(),
                link: self.watchdog.state,
                watchdog_trips: self.stats.watchdog_trips,
                frames_lost: self.stats.frames_lost,
            }),
        }
    }

    /// Forgets the time base, the jump candidate, the pending status bits and the watchdog's
    /// state (its clock stays).
    fn reset_time_base(&mut self) {
        self.last_time_us = None;
        self.jump = None;
        self.pending_status = StatusFlags::empty();
        self.watchdog = Watchdog {
            now_us: self.watchdog.now_us,
            ..Watchdog::default()
        };
    }

    /// Ends the session: the autopilot and the configuration loaded in it go (D-LINK-10).
    fn close_session(&mut self) {
        self.autopilot = None;
        self.params = None;
        self.route = None;
        self.session_id = 0;
        self.rx_seq = None;
        self.reset_time_base();
    }

    /// `Open`: the period check, then a new session with nothing loaded (module docs).
    fn open(&mut self, seq: u32, request: SessionStart, ok: FromAutopilot) -> FromAutopilot {
        if request.control_period_us != self.control_period_us.get() {
            return FromAutopilot::Nack {
                seq,
                reason: NackReason::PeriodMismatch {
                    node_period_us: self.control_period_us.get(),
                },
            };
        }
        if self.session_id != 0 && request.nonce == self.session_nonce {
            // The host's own `Open` again (a retry whose first ack was lost, a duplicate or a
            // late copy): the same session, nothing dropped, so the order in which copies
            // arrive does not matter (D-LINK-10).
            return ok;
        }
        self.close_session();
        self.session_nonce = request.nonce;
        self.sessions_started = self.sessions_started.wrapping_add(1);
        self.session_id = session_id(request.nonce, self.session_salt, self.sessions_started);
        self.rx_seq = Some(seq);
        ok
    }

    /// `Start`: the autopilot from this session's parameters and route (module docs).
    fn start(&mut self, seq: u32, ok: FromAutopilot) -> FromAutopilot {
        let nack = |reason| FromAutopilot::Nack { seq, reason };
        match (&self.params, &self.route) {
            (Some(params), Some(_)) if !self.period_fits(params) => {
                nack(NackReason::Params(ParamReject::new(
                    "max_dt_s",
                    params.limits.max_dt_s,
                    "at least 1.5 x the node's control period",
                )))
            }
            (Some(params), Some(route)) => match Autopilot::new(*params, route.clone()) {
                Ok(autopilot) => {
                    self.autopilot = Some(autopilot);
                    self.reset_time_base();
                    self.watchdog.fed_at_us = self.watchdog.now_us;
                    ok
                }
                Err(e) => nack(NackReason::Params((&e).into())),
            },
            (params, route) => nack(NackReason::NotReady {
                params_missing: params.is_none(),
                route_missing: route.is_none(),
            }),
        }
    }

    /// The steps the node makes last at most 1.5 T (see the module docs); an autopilot whose
    /// `max_dt_s` is shorter would reject every measurement.
    fn period_fits(&self, params: &AutopilotParams) -> bool {
        let longest_s = dt_s_from_us(u64::from(self.control_period_us.get()) * 3 / 2);
        longest_s <= params.limits.max_dt_s
    }

    fn on_measurement(&mut self, seq: u32, m: &Measurement) -> FromAutopilot {
        let nack = |reason| FromAutopilot::Nack { seq, reason };
        let Some(autopilot) = self.autopilot.as_ref() else {
            return nack(NackReason::NotStarted);
        };
        let max_dt_s = autopilot.params().limits.max_dt_s;
        let period_us = u64::from(self.control_period_us.get());
        let period_s = dt_s_from_us(period_us);
        // The step length, or why there is none (D-CORE-12).
        let dt_s = match self.last_time_us {
            None => period_s,
            Some(last_time_us) if m.time_us > last_time_us => {
                let gap_us = m.time_us.saturating_sub(last_time_us);
                let dt_s = dt_s_from_us(gap_us);
                if dt_s > max_dt_s {
                    return self.time_jump(seq, m, last_time_us, max_dt_s);
                }
                let periods = gap_us.saturating_add(period_us / 2) / period_us;
                let missed = u32::try_from(periods.saturating_sub(1)).unwrap_or(u32::MAX);
                self.stats.missed_periods = self.stats.missed_periods.wrapping_add(missed);
                dt_s
            }
            Some(last_time_us) => {
                if dt_s_from_us(last_time_us.saturating_sub(m.time_us)) > max_dt_s {
                    return self.time_jump(seq, m, last_time_us, max_dt_s);
                }
                return nack(NackReason::TimeNotIncreasing { last_time_us });
            }
        };
        self.jump = None;
        self.last_time_us = Some(m.time_us);
        self.step(m, dt_s)
    }

    /// A measurement `max_dt_s` or more away from the time base: refused, and counted towards
    /// adopting its stream as the new time base (D-CORE-12).
    fn time_jump(
        &mut self,
        seq: u32,
        m: &Measurement,
        last_time_us: u64,
        max_dt_s: f32,
    ) -> FromAutopilot {
        bump(&mut self.stats.time_jumps);
        let in_a_row = match self.jump {
            Some(c)
                if m.time_us > c.last_time_us
                    && dt_s_from_us(m.time_us.saturating_sub(c.last_time_us)) <= max_dt_s =>
            {
                c.in_a_row.saturating_add(1)
            }
            _ => 1,
        };
        if in_a_row >= RESYNC_MEASUREMENTS {
            self.jump = None;
            self.last_time_us = Some(m.time_us);
            bump(&mut self.stats.time_resyncs);
            self.pending_status |= StatusFlags::TIME_RESYNC;
            let period_s = dt_s_from_us(u64::from(self.control_period_us.get()));
            return self.step(m, period_s);
        }
        self.jump = Some(JumpCandidate {
            last_time_us: m.time_us,
            in_a_row,
        });
        FromAutopilot::Nack {
            seq,
            reason: NackReason::TimeJump { last_time_us },
        }
    }

    /// Steps the autopilot with a timed measurement, through the watchdog (D-CORE-11).
    fn step(&mut self, m: &Measurement, dt_s: f32) -> FromAutopilot {
        let Some(autopilot) = self.autopilot.as_mut() else {
            return FromAutopilot::Command(Command::default());
        };
        let accepted = autopilot.accepts(m, dt_s);
        if accepted {
            self.watchdog.fed_at_us = self.watchdog.now_us;
        }
        match recovery_step(
            &mut self.watchdog.state,
            &mut self.watchdog.valid_in_a_row,
            accepted,
        ) {
            RecoveryStep::Steer => {}
            RecoveryStep::Recovered => {
                bump(&mut self.stats.recoveries);
                self.pending_status |= StatusFlags::LINK_RECOVERED;
            }
            RecoveryStep::Failsafe => {
                let cmd = self.failsafe_command(Some(m.time_us));
                return FromAutopilot::Command(cmd.unwrap_or_default());
            }
        }
        let Some(autopilot) = self.autopilot.as_mut() else {
            return FromAutopilot::Command(Command::default());
        };
        let mut cmd = autopilot.step(Some(m), dt_s);
        cmd.status |= core::mem::take(&mut self.pending_status);
        FromAutopilot::Command(cmd)
    }
}

/// What the watchdog makes of one step (D-CORE-11).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RecoveryStep {
    /// Nominal: steer.
    Steer,
    /// The [`RECOVERY_MEASUREMENTS`]-th accepted step in a row after a loss: steer again and say
    /// so (`StatusFlags::LINK_RECOVERED`).
    Recovered,
    /// Lost, or recovering with fewer accepted steps in a row: the failsafe orders.
    Failsafe,
}

/// The recovery rule after a loss, shared by the frame node and the NMEA node (D-CORE-11,
/// D-NMEA-27): [`RECOVERY_MEASUREMENTS`] accepted measurements in a row, each answered with the
/// failsafe orders until the last; a rejected one starts the count again. Updates `state` and
/// `valid_in_a_row`.
pub fn recovery_step(
    state: &mut LinkState,
    valid_in_a_row: &mut u16,
    accepted: bool,
) -> RecoveryStep {
    match *state {
        LinkState::Nominal => RecoveryStep::Steer,
        LinkState::Lost | LinkState::Recovering if accepted => {
            *valid_in_a_row = valid_in_a_row.saturating_add(1);
            if *valid_in_a_row < RECOVERY_MEASUREMENTS {
                *state = LinkState::Recovering;
                RecoveryStep::Failsafe
            } else {
                *state = LinkState::Nominal;
                *valid_in_a_row = 0;
                RecoveryStep::Recovered
            }
        }
        LinkState::Lost | LinkState::Recovering => {
            *valid_in_a_row = 0;
            RecoveryStep::Failsafe
        }
    }
}

/// The session id: SplitMix64's finaliser (Steele, Lea & Flood 2014) over the host's nonce,
/// the node's salt and its session count; never 0, which means "no session" (D-LINK-02).
fn session_id(nonce: u64, salt: u64, count: u32) -> u32 {
    let mut z = nonce ^ salt.rotate_left(32) ^ u64::from(count).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    let folded = (z ^ (z >> 32)) & 0xFFFF_FFFF;
    u32::try_from(folded).unwrap_or(1).max(1)
}
