//! The twin check: the firmware in QEMU and an in-process [`AutopilotNode`] (the SIL node) get
//! exactly the same bytes, step after step, and must answer with exactly the same bytes.
//!
//! The loop is closed through the MMG plant (`plant-sim`, B-573): the in-process node's command
//! drives the ship, whose state becomes the next measurement frame for both nodes. Because every
//! reply frame is compared byte for byte (postcard encodes the f32 fields bit for bit), one
//! differing bit in one command anywhere in the run fails the check at that step. This is the
//! PIL property "the board does exactly what the simulator did", checked directly, without
//! going through a trace file.

use std::fmt;
use std::time::{Duration, Instant};

use autopilot_core::autopilot::{AutopilotParams, GuidanceLaw};
use autopilot_core::io::{Command, Mode, StatusFlags};
use autopilot_core::link::{
    FrameDecoder, FrameMeta, FromAutopilot, MAX_FRAME_LEN, RouteUpload, SessionStart, ToAutopilot,
    encode_frame_with,
};
use autopilot_core::node::{AutopilotNode, DEFAULT_CONTROL_PERIOD_US};
use autopilot_core::route::Waypoint;
use host_runner::sil::ship::ShipPlant;
use host_runner::sil::{Plant, measurement};
use plant_sim::{Current, InitialConditions, Simulator};

use qemu_process::{Qemu, QemuError};

/// Longest wait for the firmware's reply to one frame.
pub const REPLY_TIMEOUT: Duration = Duration::from_secs(5);

/// A berthing approach for the twin check: the B-573 starts on the first leg 600 m north of the
/// origin at 1.5 m/s, within the approach distance D_ref (1720 m) of the berth at the end of a
/// 20° dog-leg, under a 0.3 m/s cross current. At the node's default control period (1 s) it is
/// in `Approach` from the first step, reverses the propeller (`Braking`, Q1 → Q2) after about a
/// hundred steps and goes astern (Q3/Q4) within the first thousand (the exact steps move with the
/// core's tuning); `pil-twin` prints the step at which each mode first appears, and
/// scripts/pil.sh checks that `Astern` is reached.
#[derive(Clone, Debug)]
pub struct TwinScenario {
    /// Waypoints, NED metres; the last is the berth.
    pub waypoints: Vec<Waypoint>,
    /// Initial ship state.
    pub initial: InitialConditions,
    /// Current.
    pub current: Current,
    /// Control steps to run.
    pub steps: usize,
    /// Every this many steps the measurement carries a NaN heading with the x86 default-NaN bit
    /// pattern (`0xffc0_0000`; ARM's is `0x7fc0_0000`) and the next one a NaN surge speed: the
    /// rejection path must answer identically, and a NaN leaking into a command would show its
    /// platform's bits. `None`: clean measurements only.
    pub nan_every: Option<usize>,
    /// The guidance law of the parameters sent (track control, the default, or the paper's
    /// method, whose astern phase covers the four-quadrant feed-forward).
    pub guidance: GuidanceLaw,
}

impl TwinScenario {
    /// The default twin scenario with `steps` control steps.
    pub fn berthing(steps: usize) -> Self {
        Self {
            waypoints: vec![
                Waypoint::new(0.0, 0.0),
                Waypoint::new(400.0, 0.0),
                Waypoint::new(870.0, 171.0),
            ],
            initial: InitialConditions {
                north_m: 600.0,
                east_m: 15.0,
                heading_rad: 0.05,
                surge_water_mps: 1.5,
                shaft_speed_rps: 0.4,
                ..InitialConditions::default()
            },
            current: Current::toward_deg(0.3, 120.0),
            steps,
            nan_every: Some(97),
            guidance: GuidanceLaw::default(),
        }
    }
}

/// What a passed twin run covered.
#[derive(Clone, Debug, Default)]
pub struct TwinReport {
    /// Frames sent to both nodes.
    pub frames: u64,
    /// Measurement steps compared.
    pub steps: u64,
    /// Reply bytes compared.
    pub reply_bytes: u64,
    /// Modes the autopilot went through with the step each first appeared at.
    pub modes: Vec<(Mode, u64)>,
    /// Commands that reported a rejected input.
    pub rejected_inputs: u64,
    /// Wall time of the run.
    pub elapsed: Duration,
}

/// Why the twin check failed.
#[derive(Debug)]
pub enum TwinError {
    /// QEMU failed (see the inner error).
    Qemu(QemuError),
    /// The B-573 could not be loaded.
    Ship(plant_sim::ship::ShipError),
    /// The simulator refused its set-up.
    Simulator(plant_sim::SimError),
    /// The firmware sent no (complete) reply within [`REPLY_TIMEOUT`].
    NoReply {
        /// Frame number (0-based) that went unanswered.
        frame: u64,
        /// Bytes the firmware had sent of its reply.
        got: Vec<u8>,
    },
    /// The replies differ.
    Mismatch {
        /// Frame number (0-based).
        frame: u64,
        /// The in-process node's reply.
        host: Vec<u8>,
        /// The firmware's reply.
        target: Vec<u8>,
    },
    /// A frame did not encode (a core bug, not a PIL finding).
    Encode(autopilot_core::link::EncodeError),
    /// The in-process node did not answer as the protocol says (a core bug, not a PIL finding);
    /// the text names the message and the answer.
    Protocol(String),
}

impl fmt::Display for TwinError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Qemu(e) => write!(f, "{e}"),
            Self::Ship(e) => write!(f, "plant set-up failed: {e}"),
            Self::Simulator(e) => write!(f, "plant set-up failed: {e}"),
            Self::NoReply { frame, got } => write!(
                f,
                "frame {frame}: the firmware did not reply within {REPLY_TIMEOUT:?} (got {} bytes: {got:02x?})",
                got.len()
            ),
            Self::Mismatch {
                frame,
                host,
                target,
            } => write!(
                f,
                "frame {frame}: the firmware's reply differs from the in-process node's\n  host:   {host:02x?} = {:?}\n  target: {target:02x?} = {:?}",
                decode(host),
                decode(target)
            ),
            Self::Encode(e) => write!(f, "in-process node: encode: {e}"),
            Self::Protocol(e) => write!(f, "in-process node: {e}"),
        }
    }
}

impl std::error::Error for TwinError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Qemu(e) => Some(e),
            Self::Ship(e) => Some(e),
            Self::Simulator(e) => Some(e),
            Self::Encode(e) => Some(e),
            _ => None,
        }
    }
}

impl From<QemuError> for TwinError {
    fn from(e: QemuError) -> Self {
        Self::Qemu(e)
    }
}

fn decode(frame: &[u8]) -> Option<FromAutopilot> {
    let mut decoder = FrameDecoder::<FromAutopilot>::new();
    frame
        .iter()
        .find_map(|&b| decoder.push(b))
        .and_then(Result::ok)
        .map(|(_, m)| m)
}

/// The two nodes and the frame counter.
struct Twin<'q> {
    host: AutopilotNode,
    target: &'q mut Qemu,
    seq: u32,
    /// The session the nodes opened at `Start` (both nodes pick the same id: same salt, nonce
    /// and session count; a different one would show as differing reply bytes).
    session: u32,
    report: TwinReport,
}

impl Twin<'_> {
    /// Sends `msg` to both nodes and returns the (identical) reply.
    fn exchange(&mut self, msg: &ToAutopilot) -> Result<FromAutopilot, TwinError> {
        let mut frame = [0u8; MAX_FRAME_LEN];
        let meta = FrameMeta {
            session: self.session,
            seq: self.seq,
        };
        let len = encode_frame_with(msg, meta, None, &mut frame).map_err(TwinError::Encode)?;
        self.seq = self.seq.wrapping_add(1);
        let frame = &frame[..len];
        let mut host_reply = Vec::new();
        self.host
            .receive(frame, &mut |out: &[u8]| host_reply.extend_from_slice(out));
        self.target.send(frame)?;
        let target_reply = self.read_reply(host_reply.len())?;
        let n = self.report.frames;
        self.report.frames += 1;
        if target_reply != host_reply {
            return Err(TwinError::Mismatch {
                frame: n,
                host: host_reply,
                target: target_reply,
            });
        }
        self.report.reply_bytes += host_reply.len() as u64;
        decode(&host_reply)
            .ok_or_else(|| TwinError::Protocol(format!("no decodable reply to {msg:?}")))
    }

    /// Reads the firmware's reply: `expected` bytes (the host's reply length) or, if the target
    /// sends more, everything up to a short quiet period (so extra bytes are compared too).
    fn read_reply(&mut self, expected: usize) -> Result<Vec<u8>, TwinError> {
        let mut got = Vec::with_capacity(expected);
        let mut buf = [0u8; 512];
        let deadline = Instant::now() + REPLY_TIMEOUT;
        while got.len() < expected {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return Err(TwinError::NoReply {
                    frame: self.report.frames,
                    got,
                });
            }
            let n = self.target.recv(&mut buf, left)?;
            got.extend_from_slice(&buf[..n]);
        }
        Ok(got)
    }
}

/// Runs the twin check (see the module documentation) against a started QEMU.
pub fn run(target: &mut Qemu, scenario: &TwinScenario) -> Result<TwinReport, TwinError> {
    let started = Instant::now();
    let period_us = DEFAULT_CONTROL_PERIOD_US.get();
    let ship = plant_sim::ships::by_name("b573").map_err(TwinError::Ship)?;
    let mut sim = Simulator::new(ship, scenario.current, f64::from(period_us) / 1e6)
        .map_err(TwinError::Simulator)?;
    sim.set_initial(&scenario.initial)
        .map_err(TwinError::Simulator)?;
    // The SIL loop's own plant wrapper and f64 → f32 measurement builder: the twin check feeds
    // the nodes exactly what a SIL run would.
    let mut plant = ShipPlant::new(sim);

    let mut twin = Twin {
        host: AutopilotNode::default(),
        target,
        seq: 0,
        session: 0,
        report: TwinReport::default(),
    };
    let mut waypoints = heapless::Vec::new();
    for w in &scenario.waypoints {
        waypoints
            .push(*w)
            .map_err(|_| TwinError::Protocol("route too long".into()))?;
    }
    // The session first; the configuration and the start inside it (D-LINK-10).
    for msg in [
        ToAutopilot::Open(SessionStart {
            control_period_us: period_us,
            nonce: 0x7717_0000_0000_0001,
        }),
        ToAutopilot::SetParams({
            let mut p = AutopilotParams::default();
            p.track.guidance_law = scenario.guidance;
            p
        }),
        ToAutopilot::RouteUpload(RouteUpload { waypoints }),
        ToAutopilot::Start,
    ] {
        match twin.exchange(&msg)? {
            FromAutopilot::Ack { .. } => twin.session = twin.host.session_id(),
            other => {
                return Err(TwinError::Protocol(format!(
                    "{msg:?} answered with {other:?}"
                )));
            }
        }
    }
    for k in 0..scenario.steps {
        let time_us = k as u64 * u64::from(period_us);
        let mut meas = measurement(&plant.sample(), time_us);
        if let Some(every) = scenario.nan_every.filter(|&e| e > 1) {
            match k % every {
                0 if k > 0 => meas.heading_rad = f32::from_bits(0xffc0_0000),
                1 if k > 1 => meas.surge_mps = f32::from_bits(0xffc0_0000),
                _ => {}
            }
        }
        let command: Command = match twin.exchange(&ToAutopilot::Measurement(meas))? {
            FromAutopilot::Command(c) => c,
            other => {
                return Err(TwinError::Protocol(format!(
                    "measurement {k} answered with {other:?}"
                )));
            }
        };
        if command.status.contains(StatusFlags::INPUT_REJECTED) {
            twin.report.rejected_inputs += 1;
        }
        if !twin.report.modes.iter().any(|(m, _)| *m == command.mode) {
            twin.report.modes.push((command.mode, twin.report.steps));
        }
        twin.report.steps += 1;
        plant.step(
            f64::from(command.rudder_order_rad),
            f64::from(command.shaft_order_rps),
        );
    }
    // A heartbeat at the end compares the node counters (frames ok / rejected) too.
    twin.exchange(&ToAutopilot::Heartbeat { time_us: u64::MAX })?;
    twin.report.elapsed = started.elapsed();
    Ok(twin.report)
}
