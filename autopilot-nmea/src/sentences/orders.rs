//! The autopilot's orders read back by the ship side (the steering gear and the engine
//! control): ROR, PRC and TRC, HTD (read by the bridge side), the layouts [`crate::writer::orders`] writes (D-NMEA-04), and the
//! controller's status sentence `$PXAPS` (D-NMEA-12).

use super::position::take;
use crate::error::{Reject, RejectReason};
use crate::field;
use crate::sentence::{Address, Sentence};
use crate::units::{RPS_PER_RPM, deg_to_rad};
use crate::writer::orders::{
    CommandSource, Htd, M_PER_NMI, Prc, Ror, RpmDemand, SentenceStatus, SteeringMode, Trc, TurnMode,
};
use crate::writer::{Emit, SentenceWriter};

fn source(c: Option<u8>, n: u8) -> Result<CommandSource, Reject> {
    Ok(match c {
        Some(b'B') => CommandSource::Bridge,
        Some(b'P') => CommandSource::PortWing,
        Some(b'S') => CommandSource::StarboardWing,
        Some(b'C') => CommandSource::EngineControlRoom,
        Some(b'E') => CommandSource::EngineSide,
        Some(b'W') => CommandSource::Wing,
        None => return Err(Reject::new(RejectReason::FieldMissing, n)),
        Some(_) => return Err(Reject::new(RejectReason::FieldMalformed, n)),
    })
}

fn order(v: &[u8], status: &[u8], n: u8) -> Result<Option<f32>, Reject> {
    let valid = field::status(status, n + 1)?;
    match field::number(v, n)? {
        Some(d) if valid && d.abs() <= super::steering::RUDDER_ANGLE_LIMIT_DEG => {
            Ok(Some(deg_to_rad(d)))
        }
        Some(_) if valid => Err(Reject::new(RejectReason::OutOfRange, n)),
        None if valid => Err(Reject::new(RejectReason::FieldMissing, n)),
        _ => Ok(None),
    }
}

/// Parses a framed ROR sentence (`$--ROR,x.x,A,x.x,A,a`): an order whose status is V is absent.
pub fn parse_ror(sentence: &Sentence) -> Result<Ror, Reject> {
    if sentence.formatter() != Some(*b"ROR") {
        return Err(Reject::new(RejectReason::Unsupported, 0));
    }
    let [s, ss, p, ps, src] = take::<5>(sentence.fields());
    Ok(Ror {
        starboard_rad: order(s, ss, 1)?,
        port_rad: order(p, ps, 3)?,
        source: source(field::character(src, 5)?, 5)?,
    })
}

/// Parses a framed PRC sentence (`$--PRC,x.x,A,x.x,a,x.x,a,a,x`).
pub fn parse_prc(sentence: &Sentence) -> Result<Prc, Reject> {
    if sentence.formatter() != Some(*b"PRC") {
        return Err(Reject::new(RejectReason::Unsupported, 0));
    }
    let [
        lever,
        lever_status,
        rpm,
        rpm_mode,
        pitch,
        pitch_mode,
        loc,
        shaft,
    ] = take::<8>(sentence.fields());
    let lever_valid = field::status(lever_status, 2)?;
    let lever_percent = match field::number(lever, 1)? {
        Some(v) if lever_valid => Some(v as f32),
        _ => None,
    };
    let rpm = demand(rpm, rpm_mode, 3)?;
    let pitch_percent = match (field::character(pitch_mode, 6)?, field::number(pitch, 5)?) {
        (Some(b'P'), Some(v)) => Some(v as f32),
        _ => None,
    };
    let shaft_number = field::unsigned(shaft, 8)?.unwrap_or(0);
    Ok(Prc {
        lever_percent,
        rpm,
        pitch_percent,
        location: source(field::character(loc, 7)?, 7)?,
        shaft_number: u8::try_from(shaft_number)
            .map_err(|_| Reject::new(RejectReason::OutOfRange, 8))?,
    })
}

/// An RPM demand (field `n`) and its mode indicator (field `n + 1`): P per cent, R rev/min,
/// V (or null) invalid.
fn demand(value: &[u8], mode: &[u8], n: u8) -> Result<RpmDemand, Reject> {
    Ok(
        match (field::character(mode, n + 1)?, field::number(value, n)?) {
            (Some(b'V') | None, _) => RpmDemand::Invalid,
            (Some(b'R'), Some(v)) => RpmDemand::RevPerMin(v as f32),
            (Some(b'P'), Some(v)) => RpmDemand::Percent(v as f32),
            (Some(b'R' | b'P'), None) => return Err(Reject::new(RejectReason::FieldMissing, n)),
            (Some(_), _) => return Err(Reject::new(RejectReason::FieldMalformed, n + 1)),
        },
    )
}

/// Largest per-cent demand TRC may carry (the thruster's full thrust).
pub const TRC_PERCENT_LIMIT: f64 = 100.0;

/// Parses a framed TRC sentence (`$--TRC,x,x.x,a,x.x,a,x.x,a,a`, D-NMEA-28). A thruster
/// number missing or outside 1 … 255, a per-cent demand beyond ±100 %, an unknown mode
/// indicator, a demand or pitch missing under mode P or R, an azimuth outside [0, 360)°, a
/// missing operating location or status flag are refused with the field's number (the first
/// bad field).
pub fn parse_trc(sentence: &Sentence) -> Result<Trc, Reject> {
    if sentence.formatter() != Some(*b"TRC") {
        return Err(Reject::new(RejectReason::Unsupported, 0));
    }
    let [
        number,
        rpm,
        rpm_mode,
        pitch,
        pitch_mode,
        azimuth,
        loc,
        status,
    ] = take::<8>(sentence.fields());
    let thruster_number = match field::unsigned(number, 1)? {
        None => return Err(Reject::new(RejectReason::FieldMissing, 1)),
        Some(v) => match u8::try_from(v) {
            Ok(n) if n > 0 => n,
            _ => return Err(Reject::new(RejectReason::OutOfRange, 1)),
        },
    };
    let rpm = demand(rpm, rpm_mode, 2)?;
    if let RpmDemand::Percent(p) = rpm
        && f64::from(p.abs()) > TRC_PERCENT_LIMIT
    {
        return Err(Reject::new(RejectReason::OutOfRange, 2));
    }
    // Pitch in per cent is kept; in degrees (D) or invalid (V, null) it is not.
    let pitch_percent = match (field::character(pitch_mode, 5)?, field::number(pitch, 4)?) {
        (Some(b'P'), Some(v)) => Some(v as f32),
        (Some(b'P'), None) => return Err(Reject::new(RejectReason::FieldMissing, 4)),
        (Some(b'D' | b'V') | None, _) => None,
        (Some(_), _) => return Err(Reject::new(RejectReason::FieldMalformed, 5)),
    };
    let azimuth_deg = match field::number(azimuth, 6)? {
        Some(a) if (0.0..360.0).contains(&a) => Some(a as f32),
        Some(_) => return Err(Reject::new(RejectReason::OutOfRange, 6)),
        None => None,
    };
    let location = source(field::character(loc, 7)?, 7)?;
    let status = match field::character(status, 8)? {
        Some(b'C') => SentenceStatus::Command,
        Some(b'R') => SentenceStatus::Report,
        None => return Err(Reject::new(RejectReason::FieldMissing, 8)),
        Some(_) => return Err(Reject::new(RejectReason::FieldMalformed, 8)),
    };
    Ok(Trc {
        thruster_number,
        rpm,
        pitch_percent,
        azimuth_deg,
        location,
        status,
    })
}

impl Prc {
    /// The shaft-speed demand in rev/s, if it is given in rev/min.
    pub fn shaft_rps(&self) -> Option<f32> {
        match self.rpm {
            RpmDemand::RevPerMin(r) => Some((f64::from(r) * RPS_PER_RPM) as f32),
            RpmDemand::Percent(_) | RpmDemand::Invalid => None,
        }
    }
}

/// The manufacturer mnemonic of this autopilot's proprietary sentences (`$PXAP…`, D-NMEA-12).
pub const MANUFACTURER: [u8; 3] = *b"XAP";

/// `$PXAPS`: the track controller's state at one control instant, which no approved sentence
/// carries (D-NMEA-12). Fields: 1 control instant, µs on the autopilot's clock (since its first
/// ZDA), 2 mode (the core's `Mode` as a number, 0 idle … 6 failsafe), 3 active leg,
/// 4 cross-track error, m (0.01, positive to starboard), 5 desired heading, degrees (0.01,
/// −180 … 180), 6 desired speed, m/s (0.001), 7 status bits (hex), 8 alarm bits (hex),
/// 9 estimated current north, m/s (0.001), 10 east, m/s (0.001). Written after the ROR and
/// PRC of the same instant: it closes the reply.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerStatus {
    /// The control instant, µs.
    pub time_us: u64,
    /// Mode number.
    pub mode: u8,
    /// Active leg.
    pub active_leg: u8,
    /// Cross-track error, m.
    pub cross_track_m: f32,
    /// Desired heading, rad.
    pub heading_desired_rad: f32,
    /// Desired speed, m/s.
    pub speed_desired_mps: f32,
    /// Status bits.
    pub status: u16,
    /// Alarm bits.
    pub alarms: u16,
    /// Estimated current north, m/s.
    pub current_north_mps: f32,
    /// Estimated current east, m/s.
    pub current_east_mps: f32,
}

impl ControllerStatus {
    /// The status of a command.
    pub fn from_command(cmd: &autopilot_core::io::Command) -> ControllerStatus {
        ControllerStatus {
            time_us: cmd.time_us,
            mode: cmd.mode as u8,
            active_leg: cmd.active_leg,
            cross_track_m: cmd.cross_track_m,
            heading_desired_rad: cmd.heading_desired_rad,
            speed_desired_mps: cmd.speed_desired_mps,
            status: cmd.status.bits(),
            alarms: cmd.alarms.bits(),
            current_north_mps: cmd.current_north_mps,
            current_east_mps: cmd.current_east_mps,
        }
    }
}

fn hex16(w: &mut SentenceWriter<'_>, v: u16) {
    let mut digits = [0u8; 4];
    for (i, d) in digits.iter_mut().enumerate() {
        *d = crate::checksum::hex_digit(((v >> (12 - 4 * i)) & 0xF) as u8);
    }
    w.text(&digits);
}

impl Emit for ControllerStatus {
    // Written as talker "PX" + formatter "APS" = the proprietary address `PXAPS`.
    const FORMATTER: [u8; 3] = *b"APS";
    fn fields(&self, w: &mut SentenceWriter<'_>) {
        w.uint64(self.time_us, 1);
        w.uint(u32::from(self.mode), 1);
        w.uint(u32::from(self.active_leg), 1);
        w.fixed(f64::from(self.cross_track_m), 2);
        w.fixed(crate::units::rad_to_deg(self.heading_desired_rad), 2);
        w.fixed(f64::from(self.speed_desired_mps), 3);
        hex16(w, self.status);
        hex16(w, self.alarms);
        w.fixed(f64::from(self.current_north_mps), 3);
        w.fixed(f64::from(self.current_east_mps), 3);
    }
}

/// Writes a [`ControllerStatus`] as `$PXAPS…`.
pub fn write_status(
    status: &ControllerStatus,
    out: &mut [u8],
) -> Result<usize, crate::writer::WriteError> {
    crate::writer::write([b'P', MANUFACTURER[0]], status, out)
}

fn hex_field(v: &[u8], n: u8) -> Result<u16, Reject> {
    if v.is_empty() || v.len() > 4 {
        return Err(Reject::new(RejectReason::FieldMalformed, n));
    }
    let mut x = 0u16;
    for &b in v {
        let d = match b {
            b'0'..=b'9' => b - b'0',
            b'A'..=b'F' => b - b'A' + 10,
            b'a'..=b'f' => b - b'a' + 10,
            _ => return Err(Reject::new(RejectReason::FieldMalformed, n)),
        };
        x = (x << 4) | u16::from(d);
    }
    Ok(x)
}

/// Parses a framed `$PXAPS` sentence.
pub fn parse_status(sentence: &Sentence) -> Result<ControllerStatus, Reject> {
    let unsupported = Reject::new(RejectReason::Unsupported, 0);
    if sentence.address()
        != (Address::Proprietary {
            manufacturer: MANUFACTURER,
        })
        || sentence.body().get(4) != Some(&b'S')
        || sentence.body().get(5) != Some(&b',')
    {
        return Err(unsupported);
    }
    let [t, mode, leg, xte, psi, u, st, al, cn, ce] = take::<10>(sentence.fields());
    let req = |v: &[u8], n: u8| -> Result<f64, Reject> { field::required_number(v, n) };
    let time = field::decimal(t, 1)?.ok_or(Reject::new(RejectReason::FieldMissing, 1))?;
    if time.negative || time.scale != 0 {
        return Err(Reject::new(RejectReason::FieldMalformed, 1));
    }
    let small = |v: &[u8], n: u8| -> Result<u8, Reject> {
        let x = field::unsigned(v, n)?.ok_or(Reject::new(RejectReason::FieldMissing, n))?;
        u8::try_from(x).map_err(|_| Reject::new(RejectReason::OutOfRange, n))
    };
    Ok(ControllerStatus {
        time_us: time.mantissa,
        mode: small(mode, 2)?,
        active_leg: small(leg, 3)?,
        cross_track_m: req(xte, 4)? as f32,
        heading_desired_rad: deg_to_rad(req(psi, 5)?),
        speed_desired_mps: req(u, 6)? as f32,
        status: hex_field(st, 7)?,
        alarms: hex_field(al, 8)?,
        current_north_mps: req(cn, 9)? as f32,
        current_east_mps: req(ce, 10)? as f32,
    })
}

fn opt_deg(v: &[u8], n: u8) -> Result<Option<f32>, Reject> {
    Ok(field::number(v, n)?.map(deg_to_rad))
}

fn bearing_rad(v: &[u8], n: u8) -> Result<Option<f32>, Reject> {
    match field::number(v, n)? {
        Some(d) if (0.0..360.0).contains(&d) => Ok(Some(deg_to_rad(d))),
        Some(_) => Err(Reject::new(RejectReason::OutOfRange, n)),
        None => Ok(None),
    }
}

/// Parses a framed HTD sentence (the layout [`Htd`] writes, D-NMEA-04).
pub fn parse_htd(sentence: &Sentence) -> Result<Htd, Reject> {
    if sentence.formatter() != Some(*b"HTD") {
        return Err(Reject::new(RejectReason::Unsupported, 0));
    }
    let [
        over,
        rudder,
        direction,
        mode,
        turn,
        rudder_limit,
        off_heading,
        radius,
        rate,
        heading_to_steer,
        off_track,
        track,
        reference,
        rudder_status,
        heading_status,
        track_status,
        heading,
    ] = take::<17>(sentence.fields());
    let rudder_rad = match (field::number(rudder, 2)?, field::character(direction, 3)?) {
        (Some(d), Some(b'L')) => Some(-deg_to_rad(d)),
        (Some(d), Some(b'R')) => Some(deg_to_rad(d)),
        (None, None) => None,
        (Some(_), None) => return Err(Reject::new(RejectReason::FieldMissing, 3)),
        _ => return Err(Reject::new(RejectReason::FieldMalformed, 3)),
    };
    let steering_mode = match field::character(mode, 4)? {
        Some(b'M') => SteeringMode::Manual,
        Some(b'S') => SteeringMode::StandAlone,
        Some(b'H') => SteeringMode::Heading,
        Some(b'T') => SteeringMode::Track,
        Some(b'R') => SteeringMode::Rudder,
        Some(_) => return Err(Reject::new(RejectReason::FieldMalformed, 4)),
        None => return Err(Reject::new(RejectReason::FieldMissing, 4)),
    };
    let turn_mode = match field::character(turn, 5)? {
        Some(b'R') => TurnMode::Radius,
        Some(b'T') => TurnMode::Rate,
        Some(b'N') => TurnMode::NotControlled,
        Some(_) => return Err(Reject::new(RejectReason::FieldMalformed, 5)),
        None => return Err(Reject::new(RejectReason::FieldMissing, 5)),
    };
    let true_heading_reference = match field::character(reference, 13)? {
        Some(b'T') => true,
        Some(b'M') => false,
        Some(_) => return Err(Reject::new(RejectReason::FieldMalformed, 13)),
        None => return Err(Reject::new(RejectReason::FieldMissing, 13)),
    };
    Ok(Htd {
        override_active: field::status(over, 1)?,
        rudder_rad,
        steering_mode,
        turn_mode,
        rudder_limit_rad: opt_deg(rudder_limit, 6)?,
        off_heading_limit_rad: opt_deg(off_heading, 7)?,
        turn_radius_m: field::number(radius, 8)?.map(|r| (r * M_PER_NMI) as f32),
        turn_rate_radps: field::number(rate, 9)?.map(|r| deg_to_rad(r / 60.0)),
        heading_to_steer_rad: bearing_rad(heading_to_steer, 10)?,
        off_track_limit_m: field::number(off_track, 11)?.map(|m| (m * M_PER_NMI) as f32),
        track_rad: bearing_rad(track, 12)?,
        true_heading_reference,
        rudder_within_limit: field::status(rudder_status, 14)?,
        off_heading_ok: field::status(heading_status, 15)?,
        off_track_ok: field::status(track_status, 16)?,
        heading_rad: bearing_rad(heading, 17)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::writer::write;
    use autopilot_core::io::{Command, Mode};

    fn line(buf: &[u8]) -> Sentence {
        Sentence::parse_line(buf).unwrap()
    }

    #[test]
    fn ror_prc_status_round_trip_within_the_written_resolution() {
        let cmd = Command {
            time_us: 12_345_000_000,
            rudder_order_rad: -0.123_456,
            shaft_order_rps: 1.234_567,
            mode: Mode::Approach,
            active_leg: 4,
            cross_track_m: -3.456,
            heading_desired_rad: -2.5,
            speed_desired_mps: 1.2345,
            alarms: autopilot_core::io::AlarmFlags::from_bits_retain(0x0105),
            ..Command::default()
        };
        let mut buf = [0u8; 82];
        let n = write(*b"AG", &Ror::from_command(&cmd), &mut buf).unwrap();
        let ror = parse_ror(&line(&buf[..n])).unwrap();
        let r = ror.starboard_rad.unwrap();
        assert!((r.to_degrees() - cmd.rudder_order_rad.to_degrees()).abs() <= 0.05 + 1e-4);
        assert_eq!(ror.port_rad, None);
        let n = write(*b"AG", &Prc::from_command(&cmd), &mut buf).unwrap();
        let prc = parse_prc(&line(&buf[..n])).unwrap();
        let rps = prc.shaft_rps().unwrap();
        assert!(((rps - cmd.shaft_order_rps) * 60.0).abs() <= 0.05 + 1e-4);
        let n = write_status(&ControllerStatus::from_command(&cmd), &mut buf).unwrap();
        assert!(buf.starts_with(b"$PXAPS,12345000000,2,4,-3.46,-143.24,1.235,0000,0105,"));
        let st = parse_status(&line(&buf[..n])).unwrap();
        assert_eq!(st.time_us, cmd.time_us);
        assert_eq!((st.mode, st.active_leg, st.alarms), (2, 4, 0x0105));
        assert!((st.cross_track_m - cmd.cross_track_m).abs() <= 0.005 + 1e-6);
        assert!(
            (st.heading_desired_rad - cmd.heading_desired_rad).abs()
                <= 0.005f32.to_radians() + 1e-6
        );
    }

    #[test]
    fn trc_carries_the_bow_thruster_order_in_per_cent_to_starboard() {
        let mut buf = [0u8; 82];
        for (order, text) in [
            (0.4567f32, "$AGTRC,1,45.7,P,,V,,B,C*"),
            (-1.0, "$AGTRC,1,-100.0,P,,V,,B,C*"),
            (0.0, "$AGTRC,1,0.0,P,,V,,B,C*"),
        ] {
            let cmd = Command {
                bow_thruster_order: order,
                ..Command::default()
            };
            let n = write(*b"AG", &Trc::from_command(&cmd), &mut buf).unwrap();
            let written = core::str::from_utf8(&buf[..n]).unwrap();
            assert!(written.starts_with(text), "{written}");
            let trc = parse_trc(&line(&buf[..n])).unwrap();
            let back = trc.order_fraction().unwrap();
            assert!((back - order).abs() <= 0.0005 + 1e-6, "{order} → {back}");
            assert_eq!(trc.thruster_number, 1);
            assert_eq!((trc.pitch_percent, trc.azimuth_deg), (None, None));
        }
        // A non-finite order is no demand (V), and no order for the thruster.
        let cmd = Command {
            bow_thruster_order: f32::NAN,
            ..Command::default()
        };
        let n = write(*b"AG", &Trc::from_command(&cmd), &mut buf).unwrap();
        assert!(buf[..n].starts_with(b"$AGTRC,1,,V,,V,,B,C*"));
        assert_eq!(
            parse_trc(&line(&buf[..n])).unwrap().order_fraction(),
            Some(0.0)
        );
    }

    #[test]
    fn trc_reports_and_bad_fields_are_no_orders() {
        let with_checksum = |body: &str| {
            let sum = body.bytes().skip(1).fold(0u8, |a, b| a ^ b);
            let mut s = [0u8; 82];
            let text = std::format!("{body}*{sum:02X}");
            s[..text.len()].copy_from_slice(text.as_bytes());
            Sentence::parse_line(&s[..text.len()]).unwrap()
        };
        // A status report (R) and a demand in rev/min are not per-cent commands.
        let report = parse_trc(&with_checksum("$AGTRC,1,20.0,P,,V,,B,R")).unwrap();
        assert_eq!(report.status, SentenceStatus::Report);
        assert_eq!(report.order_fraction(), None);
        let rpm = parse_trc(&with_checksum("$AGTRC,1,300.0,R,,V,,B,C")).unwrap();
        assert_eq!(rpm.rpm, RpmDemand::RevPerMin(300.0));
        assert_eq!(rpm.order_fraction(), None);
        // An azimuth thruster's direction is read.
        let az = parse_trc(&with_checksum("$AGTRC,2,50.0,P,10.0,P,270.5,P,C")).unwrap();
        assert_eq!(az.azimuth_deg, Some(270.5));
        assert_eq!(az.pitch_percent, Some(10.0));
        assert_eq!(az.location, CommandSource::PortWing);
        for (body, field) in [
            ("$AGTRC,,20.0,P,,V,,B,C", 1),
            ("$AGTRC,300,20.0,P,,V,,B,C", 1),
            ("$AGTRC,0,20.0,P,,V,,B,C", 1),
            ("$AGTRC,1,20.0,P,,X,,B,C", 5),
            ("$AGTRC,1,20.0,P,,P,,B,C", 4),
            ("$AGTRC,1,20.0,P,,V,,,X", 7),
            ("$AGTRC,1,120.0,P,,V,,B,C", 2),
            ("$AGTRC,1,20.0,X,,V,,B,C", 3),
            ("$AGTRC,1,,P,,V,,B,C", 2),
            ("$AGTRC,1,20.0,P,,V,360.0,B,C", 6),
            ("$AGTRC,1,20.0,P,,V,,,C", 7),
            ("$AGTRC,1,20.0,P,,V,,B,", 8),
            ("$AGTRC,1,20.0,P,,V,,B,X", 8),
        ] {
            let e = parse_trc(&with_checksum(body)).unwrap_err();
            assert_eq!(e.field, field, "{body}: {e:?}");
        }
        assert!(parse_trc(&with_checksum("$AGROR,,V,,V,B")).is_err());
    }

    #[test]
    fn failsafe_rudder_order_is_absent_and_bad_fields_are_refused() {
        let s = line(b"$AGROR,,V,,V,B*27");
        assert_eq!(parse_ror(&s).map(|r| r.starboard_rad), Ok(None));
        assert!(parse_ror(&line(b"$AGROR,95.0,A,,V,B*22")).is_err());
        assert!(parse_prc(&line(b"$AGPRC,,V,10.0,X,,V,B,0*72")).is_err());
    }
}
