//! Property tests: no byte stream makes the reader, parsers or aggregator panic; the counters
//! add up; every writer's output is read back to the value written, within its resolution; a
//! sentence corrupted in one byte is never accepted with different data.

use autopilot_nmea::aggregate::{Aggregator, AggregatorConfig};
use autopilot_nmea::field::UtcTime;
use autopilot_nmea::geo::Geodetic;
use autopilot_nmea::reader::SentenceReader;
use autopilot_nmea::sentence::Sentence;
use autopilot_nmea::sentences::orders::parse_trc;
use autopilot_nmea::sentences::water::BodySpeed;
use autopilot_nmea::sentences::{
    DecodeError, Decoder, FixMode, Gga, Hdt, Parsed, Policy, Rmc, Rot, Rpm, RpmSource, Rsa, Ths,
    Vbw, Vhw, Vtg, parse,
};
use autopilot_nmea::writer::orders::Trc;
use autopilot_nmea::writer::{Emit, write};
use proptest::prelude::*;

const KNOT: f64 = 1852.0 / 3600.0;

fn emit<E: Emit>(s: &E) -> Vec<u8> {
    let mut buf = [0u8; 82];
    let n = write(*b"GP", s, &mut buf).expect("writable");
    buf[..n].to_vec()
}

fn read(bytes: &[u8]) -> Parsed {
    let s = Sentence::parse_line(bytes).expect("framed");
    parse(&s, &Policy::default()).expect("parsed")
}

/// Smallest difference between two angles, rad.
fn angle_diff(a: f32, b: f32) -> f64 {
    let d = (f64::from(a) - f64::from(b)).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

fn near_sentence_bytes() -> impl Strategy<Value = Vec<u8>> {
    // Mostly sentence-like characters so the parsers are reached, plus any byte.
    let alphabet = prop_oneof![
        8 => prop::sample::select(b"$!*,.-+0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ\r\n".to_vec()),
        1 => any::<u8>(),
    ];
    prop::collection::vec(alphabet, 0..600)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn any_byte_stream_never_panics_and_the_counts_add_up(
        bytes in prop_oneof![prop::collection::vec(any::<u8>(), 0..600), near_sentence_bytes()],
        seeds in prop::collection::vec((0usize..11, "[0-9A-Z.,\\-]{0,60}"), 0..8),
    ) {
        // Raw bytes, then well-framed sentences with arbitrary fields (correct checksums, so
        // the parsers see them).
        let mut stream = bytes.clone();
        let heads = ["GPGGA", "GPRMC", "GNGNS", "GPVTG", "HEHDT", "GPTHS", "TIROT", "VWVHW", "VDVBW", "RCRSA", "ERRPM"];
        for (h, fields) in &seeds {
            let body = format!("{},{}", heads[*h], fields);
            let c = autopilot_nmea::checksum::xor(body.as_bytes());
            stream.extend_from_slice(format!("${body}*{c:02X}\r\n").as_bytes());
        }
        let mut d = Decoder::new(Policy::default());
        let mut agg = Aggregator::new(AggregatorConfig::new(Geodetic::new(30.62, 122.07))).unwrap();
        let (mut ok, mut frame, mut rej) = (0u32, 0u32, 0u32);
        for (i, &b) in stream.iter().enumerate() {
            match d.push(b) {
                Some(Ok(p)) => { ok += 1; agg.ingest(&p, i as u64 * 1000); }
                Some(Err(DecodeError::Frame(_))) => frame += 1,
                Some(Err(DecodeError::Reject(_))) => rej += 1,
                None => {}
            }
        }
        let m = agg.measurement(stream.len() as u64 * 1000);
        prop_assert_eq!(m.valid.bits() & !0b11_1111, 0);
        prop_assert_eq!(d.reject_counts().accepted, ok);
        prop_assert_eq!(d.reject_counts().refused_total(), rej);
        prop_assert_eq!(d.frame_counts().refused_total(), frame);
        prop_assert_eq!(d.frame_counts().accepted, ok + rej);
    }

    #[test]
    fn one_corrupted_byte_is_never_accepted_as_other_data(
        lat in -89.9f64..89.9, lon in -179.9f64..179.9, pos in 1usize..60, flip in 1u8..=255,
    ) {
        let rmc = Rmc { time: UtcTime::new(1, 2, 3, 450), lat_deg: lat, lon_deg: lon, sog_mps: Some(3.0),
            cog_rad: Some(1.0), date: None, magnetic_variation_rad: None, mode: Some(FixMode::Autonomous), nav_status: None };
        let good = emit(&rmc);
        let mut bad = good.clone();
        let i = pos.min(bad.len() - 6);
        bad[i] ^= flip;
        let mut r = SentenceReader::new();
        let outcomes: Vec<_> = bad.iter().filter_map(|&b| r.push(b)).collect();
        // XOR checksum: any single-byte change of the body changes the XOR, so it is refused.
        prop_assert!(outcomes.iter().all(|o| o.is_err()), "{:?}", String::from_utf8_lossy(&bad));
    }

    #[test]
    fn rmc_gga_round_trip(lat in -90.0f64..=90.0, lon in -180.0f64..=180.0, sog in 0.0f32..30.0,
                          cog in 0.0f32..std::f32::consts::TAU, ms in 0u32..86_400_000) {
        let time = UtcTime::new(ms / 3_600_000, (ms / 60_000) % 60, (ms / 1000) % 60, ms % 1000);
        let rmc = Rmc { time, lat_deg: lat, lon_deg: lon, sog_mps: Some(sog), cog_rad: Some(cog), date: None,
            magnetic_variation_rad: None, mode: Some(FixMode::Differential), nav_status: None };
        let Parsed::Rmc(back) = read(&emit(&rmc)) else { panic!() };
        // 1e-5 minute = 1.67e-7 degree: half of it is the rounding bound.
        prop_assert!((back.lat_deg - lat).abs() <= 0.5e-5 / 60.0 + 1e-12);
        prop_assert!((back.lon_deg - lon).abs() <= 0.5e-5 / 60.0 + 1e-12);
        prop_assert!((f64::from(back.sog_mps.unwrap()) - f64::from(sog)).abs() <= 0.005 * KNOT + 1e-6);
        prop_assert!(angle_diff(back.cog_rad.unwrap(), cog) <= 0.005f64.to_radians() + 1e-6);
        prop_assert_eq!(back.time.map(|t| t.ms_of_day / 10), time.map(|t| t.ms_of_day / 10));
        prop_assert_eq!(back.mode, Some(FixMode::Differential));

        let gga = Gga { time, lat_deg: lat, lon_deg: lon, mode: FixMode::RtkFixed, satellites: Some(12), hdop: Some(0.8),
            altitude_m: Some(15.3), geoid_separation_m: Some(-2.1), dgps_age_s: Some(1.5), dgps_station: Some(17) };
        let Parsed::Gga(g) = read(&emit(&gga)) else { panic!() };
        prop_assert!((g.lat_deg - lat).abs() <= 0.5e-5 / 60.0 + 1e-12);
        prop_assert_eq!((g.mode, g.satellites, g.dgps_station), (FixMode::RtkFixed, Some(12), Some(17)));
        prop_assert_eq!(g.altitude_m, Some(15.3));
    }

    #[test]
    fn heading_motion_and_steering_round_trip(h in -10.0f32..10.0, sog in 0.0f32..30.0, rot in -0.2f32..0.2,
            rudder in -0.7f32..0.7, shaft in -3.0f32..3.0, u in -10.0f32..10.0, v in -3.0f32..3.0) {
        let Parsed::Hdt(hd) = read(&emit(&Hdt { heading_rad: h })) else { panic!() };
        prop_assert!(angle_diff(hd.heading_rad, h) <= 0.005f64.to_radians() + 1e-6);
        let Parsed::Ths(th) = read(&emit(&Ths { heading_rad: h, mode: FixMode::Autonomous })) else { panic!() };
        prop_assert!(angle_diff(th.heading_rad, h) <= 0.005f64.to_radians() + 1e-6);
        let Parsed::Vtg(vt) = read(&emit(&Vtg { cog_rad: Some(h.rem_euclid(std::f32::consts::TAU)), cog_magnetic_rad: None, sog_mps: sog, mode: Some(FixMode::Autonomous) })) else { panic!() };
        prop_assert!((f64::from(vt.sog_mps) - f64::from(sog)).abs() <= 0.005 * KNOT + 1e-6);
        let Parsed::Rot(ro) = read(&emit(&Rot { rate_radps: rot })) else { panic!() };
        prop_assert!((f64::from(ro.rate_radps) - f64::from(rot)).abs() <= 0.05f64.to_radians() / 60.0 + 1e-7);
        let Parsed::Rsa(rs) = read(&emit(&Rsa { starboard_rad: Some(rudder), port_rad: None })) else { panic!() };
        prop_assert!((f64::from(rs.starboard_rad.unwrap()) - f64::from(rudder)).abs() <= 0.05f64.to_radians() + 1e-6);
        prop_assert_eq!(rs.port_rad, None);
        let Parsed::Rpm(rp) = read(&emit(&Rpm { source: RpmSource::Shaft, number: 0, speed_rps: shaft, pitch_percent: None })) else { panic!() };
        prop_assert!((f64::from(rp.speed_rps) - f64::from(shaft)).abs() <= 0.05 / 60.0 + 1e-6);
        let Parsed::Vhw(vh) = read(&emit(&Vhw { heading_true_rad: None, heading_magnetic_rad: None, stw_mps: u.abs() })) else { panic!() };
        prop_assert!((f64::from(vh.stw_mps) - f64::from(u.abs())).abs() <= 0.005 * KNOT + 1e-6);
        let body = BodySpeed { longitudinal_mps: u, transverse_mps: v };
        let Parsed::Vbw(vb) = read(&emit(&Vbw { water: None, ground: Some(body), stern_transverse_water_mps: None, stern_transverse_ground_mps: None })) else { panic!() };
        let g = vb.ground.unwrap();
        prop_assert!((f64::from(g.longitudinal_mps) - f64::from(u)).abs() <= 0.005 * KNOT + 1e-6);
        prop_assert!((f64::from(g.transverse_mps) - f64::from(v)).abs() <= 0.005 * KNOT + 1e-6);
        prop_assert!(vb.water.is_none());
    }

    /// The bow-thruster order in TRC (D-NMEA-28): any order in [−1, 1] reads back within the
    /// 0.1 % the sentence carries; beyond ±1 it is sent as full thrust.
    #[test]
    fn trc_round_trip(order in -1.5f32..1.5) {
        let cmd = autopilot_core::io::Command { bow_thruster_order: order, ..Default::default() };
        let bytes = emit(&Trc::from_command(&cmd));
        let sentence = Sentence::parse_line(&bytes).unwrap();
        let trc = parse_trc(&sentence).unwrap();
        let back = trc.order_fraction().unwrap();
        prop_assert!((back - order.clamp(-1.0, 1.0)).abs() <= 0.0005 + 1e-6, "{} → {}", order, back);
    }
}

#[test]
fn writers_refuse_what_they_cannot_send() {
    use autopilot_nmea::writer::WriteError;
    let mut buf = [0u8; 82];
    assert_eq!(
        write(
            *b"GP",
            &Hdt {
                heading_rad: f32::NAN
            },
            &mut buf
        ),
        Err(WriteError::NotFinite(1))
    );
    assert_eq!(
        write(*b"gp", &Hdt { heading_rad: 0.0 }, &mut buf),
        Err(WriteError::BadTalker)
    );
    let mut small = [0u8; 10];
    assert_eq!(
        write(*b"GP", &Hdt { heading_rad: 0.0 }, &mut small),
        Err(WriteError::BufferTooSmall)
    );
    let far = Rmc {
        time: None,
        lat_deg: 91.0,
        lon_deg: 0.0,
        sog_mps: None,
        cog_rad: None,
        date: None,
        magnetic_variation_rad: None,
        mode: None,
        nav_status: None,
    };
    assert_eq!(
        write(*b"GP", &far, &mut buf),
        Err(WriteError::OutOfRange(3))
    );
    let fast = Vtg {
        cog_rad: None,
        cog_magnetic_rad: None,
        sog_mps: -1.0,
        mode: None,
    };
    assert_eq!(
        write(*b"GP", &fast, &mut buf),
        Err(WriteError::OutOfRange(5))
    );
    let text = autopilot_nmea::writer::alerts::Alf {
        sequence: 0,
        time: None,
        category: autopilot_nmea::writer::alerts::AlertCategory::A,
        priority: autopilot_nmea::writer::alerts::AlertPriority::Alarm,
        state: autopilot_nmea::writer::alerts::AlertState::ActiveUnacknowledged,
        id: autopilot_nmea::writer::alerts::AlertId {
            manufacturer: None,
            identifier: 123,
            instance: 0,
        },
        revision: 1,
        escalation: 0,
        text: b"BAD*TEXT",
    };
    assert_eq!(
        write(*b"AG", &text, &mut buf),
        Err(WriteError::InvalidText(13))
    );
    let long = autopilot_nmea::writer::alerts::Alf {
        text: &[b'A'; 60],
        ..text
    };
    assert_eq!(
        write(*b"AG", &long, &mut buf),
        Err(WriteError::BufferTooSmall)
    );
    let mut big = [0u8; 200];
    assert_eq!(write(*b"AG", &long, &mut big), Err(WriteError::TooLong));
}

#[test]
fn bearings_round_to_000_not_360_and_minutes_carry() {
    let mut buf = [0u8; 82];
    let n = write(*b"HE", &Hdt { heading_rad: -1e-7 }, &mut buf).unwrap();
    assert_eq!(&buf[..n], b"$HEHDT,000.00,T*1F\r\n");
    let rmc = Rmc {
        time: None,
        lat_deg: 10.0 - 1e-9,
        lon_deg: -(20.0 - 1e-9),
        sog_mps: None,
        cog_rad: None,
        date: None,
        magnetic_variation_rad: None,
        mode: Some(FixMode::Autonomous),
        nav_status: None,
    };
    let n = write(*b"GP", &rmc, &mut buf).unwrap();
    let s = std::str::from_utf8(&buf[..n]).unwrap();
    assert!(
        s.starts_with("$GPRMC,,A,1000.00000,N,02000.00000,W,"),
        "{s}"
    );
}

#[test]
fn own_ship_set_reads_back_through_the_decoder() {
    use autopilot_nmea::writer::own_ship::{OwnShip, write_own_ship};
    let ship = OwnShip {
        time: UtcTime::new(8, 30, 15, 250),
        date: None,
        position: Geodetic::new(30.6236, 122.0691),
        sog_mps: 6.4,
        cog_rad: 0.52,
        heading_rad: 0.5,
        rate_of_turn_radps: -0.004,
        mode: FixMode::Differential,
    };
    let mut buf = [0u8; 5 * 82];
    let n = write_own_ship(&ship, *b"GN", *b"HE", &mut buf).unwrap();
    let mut d = Decoder::new(Policy::default());
    let kinds: Vec<_> = buf[..n]
        .iter()
        .filter_map(|&b| d.push(b))
        .map(|r| r.map(|p| std::mem::discriminant(&p)))
        .collect();
    assert_eq!(kinds.len(), 5);
    assert!(kinds.iter().all(Result::is_ok));
    let mut small = [0u8; 200];
    assert_eq!(
        write_own_ship(&ship, *b"GN", *b"HE", &mut small),
        Err(autopilot_nmea::writer::WriteError::BufferTooSmall)
    );
}
