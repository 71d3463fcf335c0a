//! Writes every sentence the crate's writers emit, for a spread of values (edge cases and a
//! deterministic pseudo-random voyage), one per line, to the file named by the first argument
//! (or stdout). `tests/pynmea2_check.py` parses the result with pynmea2.
//!
//! `cargo run --release -p autopilot-nmea --example emit_sentences -- out.nmea`

use std::io::Write;

use autopilot_core::io::{Command, Mode, StatusFlags};
use autopilot_nmea::field::{Date, UtcTime};
use autopilot_nmea::sentences::water::BodySpeed;
use autopilot_nmea::sentences::{
    FixMode, Gga, Gns, Hdt, Rmc, Rot, Rpm, RpmSource, Rsa, Ths, Vbw, Vhw, Vtg,
};
use autopilot_nmea::writer::alerts::{
    Acn, Alc, AlcEntry, AlertCategory, AlertCommand, AlertId, AlertPriority, AlertState, Alf, Arc,
};
use autopilot_nmea::writer::orders::{Htd, HtdLimits, Prc, Ror, Trc};
use autopilot_nmea::writer::route::{RouteMode, Rte, Txt, Wpl};
use autopilot_nmea::writer::{Emit, talker, write};

/// A small deterministic generator (64-bit LCG, Knuth's MMIX constants).
struct Lcg(u64);

impl Lcg {
    fn unit(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

fn emit<E: Emit>(
    out: &mut Vec<String>,
    t: [u8; 2],
    s: &E,
) -> Result<(), Box<dyn std::error::Error>> {
    let mut buf = [0u8; 82];
    let n = write(t, s, &mut buf)?;
    let line = std::str::from_utf8(buf.get(..n).ok_or("length")?)?;
    out.push(line.trim_end().to_string());
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut lines = Vec::new();
    let mut rng = Lcg(0x5eed);
    let limits = HtdLimits {
        rudder_limit_rad: 35f32.to_radians(),
        off_heading_limit_rad: 10f32.to_radians(),
        off_track_limit_m: 100.0,
    };
    for i in 0..300u32 {
        // Edge cases first, then a random spread over the globe and the ship's ranges.
        let (lat, lon) = match i {
            0 => (30.62, 122.07),
            1 => (-33.999_999_9, -70.000_000_1),
            2 => (0.0, 0.0),
            3 => (89.999_999, 179.999_999),
            4 => (-89.999_999, -179.999_999),
            _ => (rng.range(-80.0, 80.0), rng.range(-180.0, 180.0)),
        };
        let heading = match i {
            0 => 0.0,
            1 => -1e-7,
            2 => std::f64::consts::TAU - 1e-7,
            _ => rng.range(-std::f64::consts::PI, std::f64::consts::TAU),
        } as f32;
        let sog = if i == 0 {
            0.0
        } else {
            rng.range(0.0, 12.0) as f32
        };
        let time = UtcTime::new(i % 24, (i * 7) % 60, (i * 13) % 60, (i * 37) % 1000);
        let mode = [
            FixMode::Autonomous,
            FixMode::Differential,
            FixMode::RtkFixed,
            FixMode::RtkFloat,
            FixMode::Precise,
        ][(i % 5) as usize];
        let rmc = Rmc {
            time,
            lat_deg: lat,
            lon_deg: lon,
            sog_mps: Some(sog),
            cog_rad: if i == 0 {
                None
            } else {
                Some(rng.range(0.0, std::f64::consts::TAU) as f32)
            },
            date: Some(Date {
                day: (i % 28 + 1) as u8,
                month: (i % 12 + 1) as u8,
                year_of_century: 26,
            }),
            magnetic_variation_rad: if i % 2 == 0 {
                None
            } else {
                Some(rng.range(-0.3, 0.3) as f32)
            },
            mode: Some(mode),
            nav_status: None,
        };
        emit(&mut lines, talker::GPS, &rmc)?;
        let gga = Gga {
            time,
            lat_deg: lat,
            lon_deg: lon,
            mode,
            satellites: Some((i % 24) as u8),
            hdop: Some(rng.range(0.5, 3.0) as f32),
            altitude_m: Some(rng.range(-20.0, 60.0) as f32),
            geoid_separation_m: Some(rng.range(-50.0, 50.0) as f32),
            dgps_age_s: if mode == FixMode::Differential {
                Some(1.0)
            } else {
                None
            },
            dgps_station: if mode == FixMode::Differential {
                Some((i % 1024) as u16)
            } else {
                None
            },
        };
        emit(&mut lines, talker::GPS, &gga)?;
        let gns = Gns {
            time,
            lat_deg: lat,
            lon_deg: lon,
            mode,
            system_modes: [mode.to_char(), b'A', b'N', b'N', 0, 0, 0, 0],
            systems: 4,
            satellites: Some((i % 30) as u8),
            hdop: Some(1.1),
            altitude_m: Some(12.5),
            geoid_separation_m: Some(9.0),
        };
        emit(&mut lines, talker::GNSS, &gns)?;
        let vtg = Vtg {
            cog_rad: rmc.cog_rad,
            cog_magnetic_rad: None,
            sog_mps: sog,
            mode: Some(mode),
        };
        emit(&mut lines, talker::GPS, &vtg)?;
        emit(
            &mut lines,
            talker::GYRO,
            &Hdt {
                heading_rad: heading,
            },
        )?;
        emit(
            &mut lines,
            talker::GYRO,
            &Ths {
                heading_rad: heading,
                mode: FixMode::Autonomous,
            },
        )?;
        let rot = rng.range(-0.05, 0.05) as f32;
        emit(&mut lines, talker::RATE_OF_TURN, &Rot { rate_radps: rot })?;
        emit(
            &mut lines,
            talker::DOPPLER_LOG,
            &Vhw {
                heading_true_rad: Some(heading),
                heading_magnetic_rad: None,
                stw_mps: sog,
            },
        )?;
        let vbw = Vbw {
            water: Some(BodySpeed {
                longitudinal_mps: sog,
                transverse_mps: rng.range(-1.0, 1.0) as f32,
            }),
            ground: if i % 3 == 0 {
                None
            } else {
                Some(BodySpeed {
                    longitudinal_mps: sog,
                    transverse_mps: rng.range(-1.0, 1.0) as f32,
                })
            },
            stern_transverse_water_mps: None,
            stern_transverse_ground_mps: None,
        };
        emit(&mut lines, talker::DOPPLER_LOG, &vbw)?;
        let rudder = rng.range(-0.61, 0.61) as f32;
        emit(
            &mut lines,
            *b"RC",
            &Rsa {
                starboard_rad: Some(rudder),
                port_rad: None,
            },
        )?;
        let shaft = rng.range(-1.5, 2.0) as f32;
        emit(
            &mut lines,
            talker::ENGINE_ROOM,
            &Rpm {
                source: RpmSource::Shaft,
                number: 0,
                speed_rps: shaft,
                pitch_percent: None,
            },
        )?;

        let cmd = Command {
            time_us: u64::from(i) * 100_000,
            rudder_order_rad: rudder,
            shaft_order_rps: shaft,
            mode: if i % 17 == 0 {
                Mode::Failsafe
            } else {
                Mode::Transit
            },
            active_leg: 0,
            cross_track_m: rng.range(-300.0, 300.0) as f32,
            heading_desired_rad: rng.range(-std::f64::consts::PI, std::f64::consts::PI) as f32,
            speed_desired_mps: 6.0,
            status: if i % 5 == 0 {
                StatusFlags::RUDDER_SATURATED
            } else {
                StatusFlags::empty()
            },
            ..Command::default()
        };
        emit(&mut lines, talker::AUTOPILOT, &Ror::from_command(&cmd))?;
        emit(&mut lines, talker::AUTOPILOT, &Prc::from_command(&cmd))?;
        // The bow-thruster order (D-NMEA-28): −100 … 100 % in 1 % steps, and a non-finite one
        // (mode V) now and then.
        let thruster = if i % 23 == 0 {
            f32::NAN
        } else {
            ((i * 37) % 201) as f32 / 100.0 - 1.0
        };
        emit(
            &mut lines,
            talker::AUTOPILOT,
            &Trc::from_command(&Command {
                bow_thruster_order: thruster,
                ..cmd
            }),
        )?;
        // The bus clock and the controller's status (D-NMEA-11, D-NMEA-12).
        let unix_us = 1_780_272_000_000_000u64 + u64::from(i) * 3_723_450_000;
        let zda = autopilot_nmea::sentences::clock::Zda::from_unix_us(unix_us).ok_or("date")?;
        emit(&mut lines, *b"ZC", &zda)?;
        let status = autopilot_nmea::sentences::orders::ControllerStatus::from_command(&Command {
            time_us: u64::from(i) * 1_000_000,
            ..cmd
        });
        let mut buf = [0u8; 82];
        let n = autopilot_nmea::sentences::orders::write_status(&status, &mut buf)?;
        lines.push(
            std::str::from_utf8(buf.get(..n).ok_or("length")?)?
                .trim_end()
                .to_string(),
        );
        emit(
            &mut lines,
            talker::AUTOPILOT,
            &Htd::from_command(&cmd, Some(heading), &limits),
        )?;
        let id = AlertId {
            manufacturer: Some(*b"XAP"),
            identifier: 10_000 + i % 5,
            instance: 1 + i % 3,
        };
        let states = [
            AlertState::ActiveUnacknowledged,
            AlertState::Acknowledged,
            AlertState::Silenced,
            AlertState::RectifiedUnacknowledged,
            AlertState::Normal,
        ];
        emit(
            &mut lines,
            talker::AUTOPILOT,
            &Alf {
                sequence: (i % 10) as u8,
                time,
                category: AlertCategory::B,
                priority: if i % 2 == 0 {
                    AlertPriority::Alarm
                } else {
                    AlertPriority::Warning
                },
                state: states[(i % 5) as usize],
                id,
                revision: (i % 99 + 1) as u8,
                escalation: (i % 10) as u8,
                text: b"OFF TRACK",
            },
        )?;
        let entries = [
            AlcEntry { id, revision: 1 },
            AlcEntry {
                id: AlertId { instance: 2, ..id },
                revision: 7,
            },
            AlcEntry {
                id: AlertId {
                    identifier: 9_999_999,
                    instance: 999_999,
                    ..id
                },
                revision: 99,
            },
        ];
        emit(
            &mut lines,
            talker::AUTOPILOT,
            &Alc {
                total: 1 + (i % 3) as u8,
                number: 1 + (i % 3) as u8,
                sequence: (i % 100) as u8,
                entries: &entries[..(i % 4) as usize],
            },
        )?;
        emit(
            &mut lines,
            *b"CA",
            &Acn {
                time,
                id,
                command: AlertCommand::Acknowledge,
            },
        )?;
        let commands = [
            AlertCommand::Acknowledge,
            AlertCommand::Request,
            AlertCommand::ResponsibilityTransfer,
            AlertCommand::Silence,
        ];
        emit(
            &mut lines,
            talker::AUTOPILOT,
            &Arc {
                time,
                id,
                command: commands[(i % 4) as usize],
            },
        )?;
        // Route exchange: the waypoint at this position, a route sentence naming it.
        let name = format!("WP{i:03}");
        emit(
            &mut lines,
            *b"EC",
            &Wpl {
                lat_deg: lat,
                lon_deg: lon,
                id: name.as_bytes(),
            },
        )?;
        let names: Vec<String> = (0..1 + i % 10)
            .map(|k| format!("WP{:03}", (i + k) % 300))
            .collect();
        let ids: Vec<&[u8]> = names.iter().map(|n| n.as_bytes()).collect();
        emit(
            &mut lines,
            *b"EC",
            &Rte {
                total: 1 + (i % 3) as u8,
                number: 1,
                mode: if i % 7 == 0 {
                    RouteMode::Working
                } else {
                    RouteMode::Complete
                },
                route_id: b"R1",
                waypoints: &ids,
            },
        )?;
    }
    for text in [
        &b"ROUTE ACCEPTED"[..],
        b"ROUTE REJECTED WAYPOINT OUT OF FRAME",
    ] {
        emit(
            &mut lines,
            talker::AUTOPILOT,
            &Txt {
                identifier: 21,
                text,
            },
        )?;
    }
    node_session(&mut lines)?;
    let text = lines.join("\n") + "\n";
    match std::env::args().nth(1) {
        Some(path) => std::fs::write(&path, text).map_err(|e| format!("{path}: {e}"))?,
        None => std::io::stdout().write_all(text.as_bytes())?,
    }
    Ok(())
}

/// What the NMEA node itself writes on a bus: a route in (TXT back), a voyage with sensor
/// drop-outs (ROR, PRC, HTD, ALF as the sensor-failure alert is raised and rectified, ALC every
/// 30 s, `$PXAPS`), alert commands (ALF back, ARC for refused ones).
fn node_session(lines: &mut Vec<String>) -> Result<(), Box<dyn std::error::Error>> {
    use autopilot_core::autopilot::AutopilotParams;
    use autopilot_nmea::aggregate::AggregatorConfig;
    use autopilot_nmea::bam::ALERTS;
    use autopilot_nmea::geo::{Geodetic, LocalFrame};
    use autopilot_nmea::node::{NmeaNode, NodeConfig};
    use autopilot_nmea::sentences::Policy;
    let origin = Geodetic::new(30.617, 122.067);
    let mut node = NmeaNode::awaiting_route(
        NodeConfig {
            aggregator: AggregatorConfig::new(origin),
            policy: Policy {
                accept_simulator: true,
                ..Policy::default()
            },
            control_period_us: 1_000_000,
        },
        AutopilotParams::default(),
    )?;
    let frame = LocalFrame::new(origin).map_err(|e| format!("{e:?}"))?;
    let mut input = Vec::new();
    let names = ["WP0", "WP1", "BERTH"];
    for (name, (n, e)) in names
        .iter()
        .zip([(-3000.0, 0.0), (-1000.0, 150.0), (0.0, 0.0)])
    {
        let p = frame.to_geodetic(n, e).map_err(|e| format!("{e:?}"))?;
        emit(
            &mut input,
            *b"EC",
            &Wpl {
                lat_deg: p.lat_deg,
                lon_deg: p.lon_deg,
                id: name.as_bytes(),
            },
        )?;
    }
    let ids: Vec<&[u8]> = names.iter().map(|n| n.as_bytes()).collect();
    emit(
        &mut input,
        *b"EC",
        &Rte {
            total: 1,
            number: 1,
            mode: RouteMode::Complete,
            route_id: b"R1",
            waypoints: &ids,
        },
    )?;
    let start = 1_780_272_000_000_000u64;
    for t in 0..95u64 {
        let zda = autopilot_nmea::sentences::clock::Zda::from_unix_us(start + t * 1_000_000)
            .ok_or("date")?;
        emit(&mut input, *b"ZC", &zda)?;
        // Sensors 3 km south of the berth heading north, with drop-outs.
        if t % 20 < 15 {
            let p = frame
                .to_geodetic(-3000.0, 0.0)
                .map_err(|e| format!("{e:?}"))?;
            emit(
                &mut input,
                *b"GP",
                &Gga {
                    time: Some(zda.time),
                    lat_deg: p.lat_deg,
                    lon_deg: p.lon_deg,
                    mode: FixMode::Simulator,
                    satellites: None,
                    hdop: None,
                    altitude_m: None,
                    geoid_separation_m: None,
                    dgps_age_s: None,
                    dgps_station: None,
                },
            )?;
            emit(&mut input, *b"HE", &Hdt { heading_rad: 0.0 })?;
            emit(&mut input, *b"HE", &Rot { rate_radps: 0.0 })?;
            emit(
                &mut input,
                *b"VD",
                &Vbw {
                    water: Some(BodySpeed {
                        longitudinal_mps: 5.0,
                        transverse_mps: 0.0,
                    }),
                    ground: Some(BodySpeed {
                        longitudinal_mps: 5.0,
                        transverse_mps: 0.0,
                    }),
                    stern_transverse_water_mps: None,
                    stern_transverse_ground_mps: None,
                },
            )?;
        }
        if t % 20 == 17 {
            // The bridge silences, acknowledges, and names an alert the node does not have.
            for (k, command) in [
                (3, AlertCommand::Silence),
                (3, AlertCommand::Acknowledge),
                (3, AlertCommand::Request),
            ] {
                emit(
                    &mut input,
                    *b"CA",
                    &Acn {
                        time: Some(zda.time),
                        id: ALERTS[k].id(),
                        command,
                    },
                )?;
            }
            emit(
                &mut input,
                *b"CA",
                &Acn {
                    time: Some(zda.time),
                    id: AlertId {
                        identifier: 10_999,
                        ..ALERTS[0].id()
                    },
                    command: AlertCommand::Acknowledge,
                },
            )?;
        }
    }
    let mut out = Vec::new();
    for line in &input {
        node.receive(format!("{line}\r\n").as_bytes(), &mut |s: &[u8]| {
            out.push(String::from_utf8_lossy(s).trim_end().to_string())
        });
    }
    for kind in ["TXT", "ROR", "PRC", "HTD", "ALF", "ALC", "ARC", "XAPS"] {
        if !out.iter().any(|l| l.contains(kind)) {
            return Err(format!("the node session wrote no {kind}").into());
        }
    }
    lines.extend(out);
    Ok(())
}
