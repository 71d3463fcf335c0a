//! The autopilot's orders and controller state: ROR (rudder order), PRC (propulsion remote
//! control, the shaft-speed order), TRC (thruster control, the bow-thruster order of a ship that
//! has one, D-NMEA-28), HTD (heading/track control data).

use autopilot_core::io::{Command, Mode, StatusFlags};

use super::{Emit, SentenceWriter};
use crate::units::{RPS_PER_RPM, rad_to_bearing_deg, rad_to_deg};

/// Where a command comes from (ROR field 5, PRC field 7).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CommandSource {
    /// `B`: bridge.
    Bridge,
    /// `P`: port wing.
    PortWing,
    /// `S`: starboard wing.
    StarboardWing,
    /// `C`: engine control room.
    EngineControlRoom,
    /// `E`: engine side / local.
    EngineSide,
    /// `W`: wing (port or starboard not specified).
    Wing,
}

impl CommandSource {
    const fn to_char(self) -> u8 {
        match self {
            CommandSource::Bridge => b'B',
            CommandSource::PortWing => b'P',
            CommandSource::StarboardWing => b'S',
            CommandSource::EngineControlRoom => b'C',
            CommandSource::EngineSide => b'E',
            CommandSource::Wing => b'W',
        }
    }
}

/// ROR, rudder order status.
///
/// `$--ROR,x.x,A,x.x,A,a*hh`: 1 starboard (or single) rudder order, degrees, "−" = bow turns to
/// port, 2 status, 3 port rudder order, 4 status, 5 command source location (B/P/S/C/E/W).
/// NMEA 0183 v3.0+ / IEC 61162-1 ed. 4+ layout.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ror {
    /// Starboard or single rudder order, rad, positive = starboard helm; `None` = status V.
    pub starboard_rad: Option<f32>,
    /// Port rudder order, rad; `None` (status V) for a single rudder.
    pub port_rad: Option<f32>,
    /// Command source.
    pub source: CommandSource,
}

impl Ror {
    /// The single-rudder order of an autopilot command (status V in failsafe, when the order is
    /// "midships because the sensors failed", not a steering decision).
    pub fn from_command(cmd: &Command) -> Ror {
        let valid = cmd.mode != Mode::Failsafe && cmd.rudder_order_rad.is_finite();
        Ror {
            starboard_rad: valid.then_some(cmd.rudder_order_rad),
            port_rad: None,
            source: CommandSource::Bridge,
        }
    }
}

impl Emit for Ror {
    const FORMATTER: [u8; 3] = *b"ROR";
    fn fields(&self, w: &mut SentenceWriter<'_>) {
        for order in [self.starboard_rad, self.port_rad] {
            match order {
                Some(r) => {
                    w.fixed(rad_to_deg(r), 1);
                    w.status(true);
                }
                None => {
                    w.null();
                    w.status(false);
                }
            }
        }
        w.char(self.source.to_char());
    }
}

/// How a PRC demand is expressed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RpmDemand {
    /// Per cent of maximum (`P`).
    Percent(f32),
    /// Revolutions per minute (`R`).
    RevPerMin(f32),
    /// No demand (`V`).
    Invalid,
}

/// PRC, propulsion remote control status.
///
/// `$--PRC,x.x,A,x.x,a,x.x,a,a,x*hh`: 1 lever demand position, % (−100 … 100, "−" astern),
/// 2 lever demand status, 3 RPM demand value, 4 RPM mode indicator (P per cent, R rev/min,
/// V invalid), 5 pitch demand value, 6 pitch mode indicator (P per cent, D degrees, V invalid),
/// 7 operating location (B/P/S/C/E/W), 8 number of engine or propeller shaft (0 = single or
/// centre line). NMEA 0183 v4.0+ / IEC 61162-1 ed. 4+ layout.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prc {
    /// Lever demand, % (`None` = status V).
    pub lever_percent: Option<f32>,
    /// Shaft-speed demand.
    pub rpm: RpmDemand,
    /// Pitch demand, % of maximum (`None` for a fixed-pitch propeller: mode V).
    pub pitch_percent: Option<f32>,
    /// Operating location.
    pub location: CommandSource,
    /// Engine or shaft number.
    pub shaft_number: u8,
}

impl Prc {
    /// The shaft-speed order of an autopilot command for shaft 0 (fixed-pitch propeller: the
    /// demand is in rev/min; no lever, no pitch). In failsafe the demand is still the failsafe
    /// shaft speed the core orders, so it is sent.
    pub fn from_command(cmd: &Command) -> Prc {
        let rpm = if cmd.shaft_order_rps.is_finite() {
            RpmDemand::RevPerMin((f64::from(cmd.shaft_order_rps) / RPS_PER_RPM) as f32)
        } else {
            RpmDemand::Invalid
        };
        Prc {
            lever_percent: None,
            rpm,
            pitch_percent: None,
            location: CommandSource::Bridge,
            shaft_number: 0,
        }
    }
}

impl Emit for Prc {
    const FORMATTER: [u8; 3] = *b"PRC";
    fn fields(&self, w: &mut SentenceWriter<'_>) {
        w.opt_fixed(self.lever_percent.map(f64::from), 1);
        w.status(self.lever_percent.is_some());
        write_demand(w, self.rpm);
        write_pitch(w, self.pitch_percent);
        w.char(self.location.to_char());
        w.uint(u32::from(self.shaft_number), 1);
    }
}

/// Number of the bow thruster in TRC field 1 (odd numbers are bow thrusters, even ones stern
/// thrusters; a ship with one bow thruster calls it 1).
pub const BOW_THRUSTER_NUMBER: u8 = 1;

/// What a TRC sentence is (field 8, the sentence status flag).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SentenceStatus {
    /// `C`: a command to change the settings.
    Command,
    /// `R`: a report of the present settings (the reply to a query); not a command.
    Report,
}

/// TRC, thruster control data.
///
/// `$--TRC,x,x.x,a,x.x,a,x.x,a,a*hh`: 1 number of the thruster (odd bow, even stern), 2 RPM
/// demand value, "−" = port, 3 RPM mode indicator (P per cent of the maximum, R rev/min,
/// V invalid), 4 pitch demand value, "−" = port, 5 pitch mode indicator (P per cent, D degrees,
/// V invalid), 6 azimuth demand, degrees 0 … 359.9 (null for a tunnel thruster), 7 operating
/// location (B/P/S/C/E/W), 8 sentence status flag (C command, R status report). NMEA 0183
/// v4.0+ / IEC 61162-1 ed. 4+ layout (D-NMEA-04, D-NMEA-28).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trc {
    /// Thruster number.
    pub thruster_number: u8,
    /// The demand: per cent of full thrust, positive to starboard, for a fixed-pitch tunnel
    /// thruster whose speed sets the thrust.
    pub rpm: RpmDemand,
    /// Pitch demand, % (`None` for a fixed-pitch thruster: mode V).
    pub pitch_percent: Option<f32>,
    /// Azimuth demand, degrees (`None` for a tunnel thruster).
    pub azimuth_deg: Option<f32>,
    /// Operating location.
    pub location: CommandSource,
    /// Command or report.
    pub status: SentenceStatus,
}

impl Trc {
    /// The bow-thruster order of an autopilot command: per cent of full thrust, "−" = port
    /// (the core's order is a fraction, positive pushing the bow to starboard), as a command
    /// from the bridge. A non-finite order is sent as invalid (V), which the thruster control
    /// takes as no thrust.
    pub fn from_command(cmd: &Command) -> Trc {
        let rpm = if cmd.bow_thruster_order.is_finite() {
            RpmDemand::Percent(100.0 * cmd.bow_thruster_order.clamp(-1.0, 1.0))
        } else {
            RpmDemand::Invalid
        };
        Trc {
            thruster_number: BOW_THRUSTER_NUMBER,
            rpm,
            pitch_percent: None,
            azimuth_deg: None,
            location: CommandSource::Bridge,
            status: SentenceStatus::Command,
        }
    }

    /// The thrust order as a fraction of full thrust (positive to starboard), if this is a
    /// command in per cent, 0 for a command whose demand is invalid (mode V: no thrust);
    /// `None` for a report (not a command) or a demand in rev/min (the thruster's rev/min at
    /// full thrust is not known here).
    pub fn order_fraction(&self) -> Option<f32> {
        match (self.status, self.rpm) {
            (SentenceStatus::Command, RpmDemand::Percent(p)) if p.is_finite() => {
                Some((p / 100.0).clamp(-1.0, 1.0))
            }
            (SentenceStatus::Command, RpmDemand::Invalid) => Some(0.0),
            _ => None,
        }
    }
}

impl Emit for Trc {
    const FORMATTER: [u8; 3] = *b"TRC";
    fn fields(&self, w: &mut SentenceWriter<'_>) {
        w.uint(u32::from(self.thruster_number), 1);
        write_demand(w, self.rpm);
        write_pitch(w, self.pitch_percent);
        match self.azimuth_deg {
            Some(a) => w.bearing_deg(f64::from(a), 1, 3),
            None => w.null(),
        }
        w.char(self.location.to_char());
        w.char(match self.status {
            SentenceStatus::Command => b'C',
            SentenceStatus::Report => b'R',
        });
    }
}

/// A pitch demand in per cent and its mode indicator, or null with mode V (PRC fields 5-6, TRC
/// fields 4-5).
fn write_pitch(w: &mut SentenceWriter<'_>, pitch_percent: Option<f32>) {
    match pitch_percent {
        Some(p) => {
            w.fixed(f64::from(p), 1);
            w.char(b'P');
        }
        None => {
            w.null();
            w.char(b'V');
        }
    }
}

/// An RPM demand and its mode indicator (PRC fields 3-4, TRC fields 2-3).
fn write_demand(w: &mut SentenceWriter<'_>, demand: RpmDemand) {
    match demand {
        RpmDemand::Percent(p) => {
            w.fixed(f64::from(p), 1);
            w.char(b'P');
        }
        RpmDemand::RevPerMin(r) => {
            w.fixed(f64::from(r), 1);
            w.char(b'R');
        }
        RpmDemand::Invalid => {
            w.null();
            w.char(b'V');
        }
    }
}

/// HTD selected steering mode (field 4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SteeringMode {
    /// `M`: manual steering.
    Manual,
    /// `S`: stand-alone heading control.
    StandAlone,
    /// `H`: heading control, heading-to-steer from an external source.
    Heading,
    /// `T`: track control.
    Track,
    /// `R`: direct rudder control.
    Rudder,
}

impl SteeringMode {
    const fn to_char(self) -> u8 {
        match self {
            SteeringMode::Manual => b'M',
            SteeringMode::StandAlone => b'S',
            SteeringMode::Heading => b'H',
            SteeringMode::Track => b'T',
            SteeringMode::Rudder => b'R',
        }
    }
}

/// HTD turn mode (field 5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TurnMode {
    /// `R`: radius controlled.
    Radius,
    /// `T`: turn rate controlled.
    Rate,
    /// `N`: turn not controlled.
    NotControlled,
}

/// Metres in a nautical mile.
pub const M_PER_NMI: f64 = 1852.0;

/// HTD, heading/track control data.
///
/// `$--HTD,A,x.x,a,a,a,x.x,x.x,x.x,x.x,x.x,x.x,x.x,a,A,A,A,x.x*hh`: 1 override (A in use),
/// 2 commanded rudder angle, degrees, 3 commanded rudder direction L/R, 4 selected steering
/// mode, 5 turn mode, 6 commanded rudder limit, degrees, 7 commanded off-heading limit,
/// degrees, 8 commanded radius of turn, n.mi., 9 commanded rate of turn, °/min,
/// 10 commanded heading to steer, degrees, 11 commanded off-track limit, n.mi.,
/// 12 commanded track, degrees, 13 heading reference in use T/M, 14 rudder status
/// (A within limits, V limit reached), 15 off-heading status, 16 off-track status,
/// 17 vessel heading, degrees. NMEA 0183 v3.0+ / IEC 61162-1 ed. 3+ layout.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Htd {
    /// Override in use (manual override of the controller).
    pub override_active: bool,
    /// Commanded rudder angle, rad, positive starboard (field 2 magnitude, field 3 L/R).
    pub rudder_rad: Option<f32>,
    /// Selected steering mode.
    pub steering_mode: SteeringMode,
    /// Turn mode.
    pub turn_mode: TurnMode,
    /// Commanded rudder limit, rad.
    pub rudder_limit_rad: Option<f32>,
    /// Commanded off-heading limit, rad.
    pub off_heading_limit_rad: Option<f32>,
    /// Commanded radius of turn, m.
    pub turn_radius_m: Option<f32>,
    /// Commanded rate of turn, rad/s.
    pub turn_rate_radps: Option<f32>,
    /// Heading to steer, rad.
    pub heading_to_steer_rad: Option<f32>,
    /// Off-track limit, m.
    pub off_track_limit_m: Option<f32>,
    /// Commanded track, rad.
    pub track_rad: Option<f32>,
    /// Heading reference true (else magnetic).
    pub true_heading_reference: bool,
    /// Rudder within its limit.
    pub rudder_within_limit: bool,
    /// Heading within the off-heading limit.
    pub off_heading_ok: bool,
    /// Cross-track error within the off-track limit.
    pub off_track_ok: bool,
    /// Vessel heading, rad.
    pub heading_rad: Option<f32>,
}

/// The limits an HTD reports alongside a command (from the autopilot's parameters).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HtdLimits {
    /// Rudder limit, rad.
    pub rudder_limit_rad: f32,
    /// Off-heading alarm limit, rad.
    pub off_heading_limit_rad: f32,
    /// Off-track alarm limit, m.
    pub off_track_limit_m: f32,
}

impl Htd {
    /// The controller state after `cmd`, at vessel heading `heading_rad`: track control,
    /// turn not rate/radius controlled (the core's LOS guidance steers legs, not turns).
    pub fn from_command(cmd: &Command, heading_rad: Option<f32>, limits: &HtdLimits) -> Htd {
        let off_heading_ok = match heading_rad {
            Some(h) => {
                let e = libm::remainderf(cmd.heading_desired_rad - h, core::f32::consts::TAU);
                e.abs() <= limits.off_heading_limit_rad
            }
            None => false,
        };
        Htd {
            override_active: false,
            rudder_rad: Some(cmd.rudder_order_rad),
            steering_mode: SteeringMode::Track,
            turn_mode: TurnMode::NotControlled,
            rudder_limit_rad: Some(limits.rudder_limit_rad),
            off_heading_limit_rad: Some(limits.off_heading_limit_rad),
            turn_radius_m: None,
            turn_rate_radps: None,
            heading_to_steer_rad: Some(cmd.heading_desired_rad),
            off_track_limit_m: Some(limits.off_track_limit_m),
            track_rad: None,
            true_heading_reference: true,
            rudder_within_limit: !cmd.status.contains(StatusFlags::RUDDER_SATURATED),
            off_heading_ok,
            off_track_ok: cmd.cross_track_m.abs() <= limits.off_track_limit_m,
            heading_rad,
        }
    }
}

fn opt_bearing(w: &mut SentenceWriter<'_>, r: Option<f32>) {
    match r {
        Some(r) => w.bearing_deg(rad_to_bearing_deg(r), 1, 1),
        None => w.null(),
    }
}

fn opt_unsigned(w: &mut SentenceWriter<'_>, v: Option<f64>, decimals: u8) {
    match v {
        Some(v) => w.unsigned_fixed(v, decimals),
        None => w.null(),
    }
}

impl Emit for Htd {
    const FORMATTER: [u8; 3] = *b"HTD";
    fn fields(&self, w: &mut SentenceWriter<'_>) {
        w.status(self.override_active);
        match self.rudder_rad {
            Some(r) => {
                w.fixed(rad_to_deg(r).abs(), 1);
                w.char(if r < 0.0 { b'L' } else { b'R' });
            }
            None => {
                w.null();
                w.null();
            }
        }
        w.char(self.steering_mode.to_char());
        w.char(match self.turn_mode {
            TurnMode::Radius => b'R',
            TurnMode::Rate => b'T',
            TurnMode::NotControlled => b'N',
        });
        opt_unsigned(w, self.rudder_limit_rad.map(rad_to_deg), 1);
        opt_unsigned(w, self.off_heading_limit_rad.map(rad_to_deg), 1);
        opt_unsigned(w, self.turn_radius_m.map(|m| f64::from(m) / M_PER_NMI), 2);
        w.opt_fixed(self.turn_rate_radps.map(|r| rad_to_deg(r) * 60.0), 1);
        opt_bearing(w, self.heading_to_steer_rad);
        opt_unsigned(
            w,
            self.off_track_limit_m.map(|m| f64::from(m) / M_PER_NMI),
            3,
        );
        opt_bearing(w, self.track_rad);
        w.char(if self.true_heading_reference {
            b'T'
        } else {
            b'M'
        });
        w.status(self.rudder_within_limit);
        w.status(self.off_heading_ok);
        w.status(self.off_track_ok);
        opt_bearing(w, self.heading_rad);
    }
}
