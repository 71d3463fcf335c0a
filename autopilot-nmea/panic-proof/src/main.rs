//! Everything autopilot-nmea offers, on opaque inputs the optimiser cannot see through
//! (`black_box`): the decoder on any byte stream, the aggregator and the core measurement, the
//! local frame both ways, and every writer. Built with `panic-never`, this binary links only if
//! none of it contains a panicking path for any input.
#![no_std]
#![no_main]

use core::hint::black_box;

use autopilot_core::io::Command;
use autopilot_nmea::aggregate::{Aggregator, AggregatorConfig};
use autopilot_nmea::geo::{Geodetic, LocalFrame};
use autopilot_nmea::sentences::{Decoder, Parsed, Policy};
use autopilot_nmea::writer::alerts::{
    Acn, Alc, AlcEntry, AlertCategory, AlertCommand, AlertId, AlertPriority, AlertState, Alf,
};
use autopilot_nmea::writer::orders::{Htd, HtdLimits, Prc, Ror, Trc};
use autopilot_nmea::writer::{Emit, write};
use cortex_m_rt::entry;
#[cfg(not(feature = "panic-never"))]
use panic_halt as _;
#[cfg(feature = "panic-never")]
use panic_never as _;

fn emit<E: Emit>(e: &E) {
    let mut out = [0u8; 82];
    let talker: [u8; 2] = black_box(*b"AG");
    let _ = black_box(write(talker, e, black_box(&mut out)));
}

#[entry]
fn main() -> ! {
    let origin: Geodetic = black_box(Geodetic::new(30.62, 122.07));
    let policy: Policy = black_box(Policy::default());
    let max_len: usize = black_box(82);
    let mut decoder = Decoder::with_max_len(policy, max_len);
    let Ok(mut agg) = Aggregator::new(AggregatorConfig::new(origin)) else {
        loop {
            cortex_m::asm::wfi();
        }
    };
    loop {
        let bytes: [u8; 256] = black_box([0u8; 256]);
        let now: u64 = black_box(0);
        let mut last: Option<Parsed> = None;
        for &b in bytes.iter() {
            if let Some(Ok(p)) = decoder.push(b) {
                agg.ingest(&p, now);
                last = Some(p);
            }
        }
        black_box(agg.measurement(now));
        black_box(decoder.frame_counts());
        if let Some(p) = last {
            match p {
                Parsed::Gga(x) => emit(&x),
                Parsed::Rmc(x) => emit(&x),
                Parsed::Gns(x) => emit(&x),
                Parsed::Vtg(x) => emit(&x),
                Parsed::Hdt(x) => emit(&x),
                Parsed::Ths(x) => emit(&x),
                Parsed::Rot(x) => emit(&x),
                Parsed::Vhw(x) => emit(&x),
                Parsed::Vbw(x) => emit(&x),
                Parsed::Rsa(x) => emit(&x),
                Parsed::Rpm(x) => emit(&x),
                Parsed::Acn(x) => emit(&x),
            }
        }
        if let Ok(frame) = LocalFrame::new(black_box(origin)) {
            let p: Geodetic = black_box(Geodetic::new(30.7, 122.1));
            black_box(frame.to_ned(p).ok());
            black_box(frame.to_geodetic(black_box(1000.0), black_box(-500.0)).ok());
        }
        let cmd: Command = black_box(Command::default());
        emit(&Ror::from_command(&cmd));
        emit(&Prc::from_command(&cmd));
        emit(&Trc::from_command(&cmd));
        let limits: HtdLimits = black_box(HtdLimits {
            rudder_limit_rad: 0.6,
            off_heading_limit_rad: 0.2,
            off_track_limit_m: 100.0,
        });
        emit(&Htd::from_command(&cmd, black_box(Some(0.3)), &limits));
        let id: AlertId = black_box(AlertId {
            manufacturer: Some(*b"XAP"),
            identifier: 10_001,
            instance: 1,
        });
        let text: &[u8] = black_box(b"OFF TRACK");
        emit(&Alf {
            sequence: black_box(3),
            time: None,
            category: AlertCategory::B,
            priority: AlertPriority::Alarm,
            state: AlertState::ActiveUnacknowledged,
            id,
            revision: black_box(1),
            escalation: black_box(0),
            text,
        });
        let entries: [AlcEntry; 2] = black_box([AlcEntry { id, revision: 1 }; 2]);
        let n: usize = black_box(2);
        emit(&Alc {
            total: 1,
            number: 1,
            sequence: 0,
            entries: entries.get(..n).unwrap_or(&[]),
        });
        emit(&Acn {
            time: None,
            id,
            command: AlertCommand::Acknowledge,
        });
        bus(black_box(&bytes));
        #[cfg(feature = "canary")]
        canary();
    }
}

/// The NMEA node, the ZDA clock, the order parsers and the status sentence (D-NMEA-11/12).
#[inline(never)]
fn bus(bytes: &[u8]) {
    use autopilot_core::autopilot::AutopilotParams;
    use autopilot_core::route::{Route, Waypoint};
    use autopilot_nmea::node::{NmeaNode, NodeConfig};
    use autopilot_nmea::reader::SentenceReader;
    use autopilot_nmea::sentences::{clock, orders};
    let wps: [Waypoint; 2] = black_box([Waypoint::new(0.0, 0.0), Waypoint::new(1000.0, 0.0)]);
    let origin: Geodetic = black_box(Geodetic::new(30.62, 122.07));
    if let Ok(route) = Route::new(&wps) {
        let config = NodeConfig {
            aggregator: AggregatorConfig::new(origin),
            policy: black_box(Policy::default()),
            control_period_us: black_box(1_000_000),
        };
        if let Ok(mut node) = NmeaNode::new(config, black_box(AutopilotParams::default()), route)
        {
            node.receive(bytes, &mut |s: &[u8]| {
                black_box(s);
            });
            black_box(node.counters());
        }
    }
    // A node that takes its route from the bus (WPL + RTE), and its alert management.
    let config = NodeConfig {
        aggregator: AggregatorConfig::new(origin),
        policy: black_box(Policy::default()),
        control_period_us: black_box(1_000_000),
    };
    if let Ok(mut node) = NmeaNode::awaiting_route(config, black_box(AutopilotParams::default())) {
        node.receive(bytes, &mut |s: &[u8]| {
            black_box(s);
        });
        black_box(node.counters());
        black_box(node.route());
        black_box(node.alerts().listed());
    }
    let mut alerts = autopilot_nmea::bam::AlertManager::new();
    let flags = autopilot_core::io::AlarmFlags::from_bits_retain(black_box(0x7f));
    black_box(alerts.update(flags, black_box(5)));
    let id = black_box(autopilot_nmea::bam::ALERTS[0].id());
    black_box(alerts.command(&id, black_box(AlertCommand::Silence), black_box(7)).ok());
    black_box(alerts.alc_due(black_box(40_000_000)));
    let mut reader = SentenceReader::new();
    for &b in bytes {
        if let Some(Ok(s)) = reader.push(b) {
            black_box(clock::parse(&s).ok());
            black_box(orders::parse_ror(&s).ok());
            black_box(orders::parse_prc(&s).ok());
            if let Ok(trc) = orders::parse_trc(&s) {
                black_box(trc.order_fraction());
                emit(&trc);
            }
            if let Ok(st) = orders::parse_status(&s) {
                let mut out = [0u8; 82];
                black_box(orders::write_status(&st, &mut out).ok());
            }
            black_box(orders::parse_htd(&s).ok());
            if let Ok(alf) = autopilot_nmea::sentences::alert::parse_alf(&s) {
                emit(&alf);
            }
            if let Ok(alc) = autopilot_nmea::sentences::alert::parse_alc(&s) {
                emit(&Alc {
                    total: alc.total,
                    number: alc.number,
                    sequence: alc.sequence,
                    entries: alc.entries(),
                });
            }
            if let Ok(arc) = autopilot_nmea::sentences::alert::parse_arc(&s) {
                emit(&arc);
            }
            if let Ok(t) = autopilot_nmea::sentences::route::parse_txt(&s) {
                emit(&autopilot_nmea::writer::route::Txt {
                    identifier: t.identifier,
                    text: t.text,
                });
            }
            if let Ok(w) = autopilot_nmea::sentences::route::parse_wpl_sentence(&s) {
                emit(&w);
            }
            if let Ok(r) = autopilot_nmea::sentences::route::parse_rte(&s) {
                let mut ids: [&[u8]; 8] = [&[]; 8];
                for (slot, w) in ids.iter_mut().zip(r.waypoints.clone()) {
                    *slot = w;
                }
                emit(&autopilot_nmea::writer::route::Rte {
                    total: r.total,
                    number: r.number,
                    mode: r.mode,
                    route_id: r.route_id,
                    waypoints: &ids,
                });
            }
            if let Ok(z) = clock::parse(&s) {
                emit(&z);
                black_box(clock::Zda::from_unix_us(black_box(z.unix_us())));
            }
        }
    }
}

/// A deliberate panicking branch (an index the optimiser cannot prove in bounds).
#[cfg(feature = "canary")]
#[allow(clippy::indexing_slicing)]
fn canary() {
    let a: [u8; 4] = black_box([1, 2, 3, 4]);
    let i: usize = black_box(7);
    black_box(a[i]);
}
