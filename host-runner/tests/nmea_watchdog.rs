//! The served NMEA node (`host-runner serve --nmea`, the node of the `nmea-*` links) keeps a
//! watchdog on its own wall clock (D-NMEA-27): a bus that falls silent gets the failsafe orders
//! and the LINK LOST alert within the failsafe limit, over a real TCP socket.

use std::time::{Duration, Instant};

use autopilot_core::autopilot::AutopilotParams;
use autopilot_core::io::{AlarmFlags, Mode};
use autopilot_core::route::{Route, Waypoint};
use autopilot_nmea::aggregate::AggregatorConfig;
use autopilot_nmea::geo::Geodetic;
use autopilot_nmea::node::{NmeaNode, NodeConfig};
use autopilot_nmea::sentence::Sentence;
use autopilot_nmea::sentences::Policy;
use autopilot_nmea::sentences::orders::parse_status;
use host_runner::link::Link;
use host_runner::link::tcp::TcpLink;
use host_runner::sil::nmea_node::{NodeClock, serve_until_idle};

fn line(body: &str) -> String {
    let x = body.bytes().fold(0u8, |a, b| a ^ b);
    format!("${body}*{x:02X}\r\n")
}

fn zda(t_s: u32) -> String {
    line(&format!("ZCZDA,0000{t_s:02}.00,01,06,2026,00,00"))
}

/// One sensor tick 3 km south of the origin, heading north at 5 m/s.
fn sensors() -> String {
    [
        "GPGGA,000000.00,3035.39542,N,12204.02000,E,8,,,,M,,M,,",
        "HEHDT,000.00,T",
        "HEROT,0.0,A",
        "VDVBW,9.72,0.00,A,9.72,0.00,A,,V,,V",
        "IIRSA,0.0,A,,V",
        "ERRPM,S,0,90.0,,A",
    ]
    .iter()
    .map(|b| line(b))
    .collect()
}

#[test]
fn the_served_node_sends_the_failsafe_orders_when_the_bus_falls_silent() {
    let mut params = AutopilotParams::default();
    // One control period (1 s) of silence trips the watchdog: the test waits about a second.
    params.limits.failsafe_after_steps = 1;
    let route = Route::new(&[Waypoint::new(-3000.0, 0.0), Waypoint::new(0.0, 0.0)]).unwrap();
    let node = NmeaNode::new(
        NodeConfig {
            aggregator: AggregatorConfig::new(Geodetic::new(30.617, 122.067)),
            policy: Policy {
                accept_simulator: true,
                ..Policy::default()
            },
            control_period_us: 1_000_000,
        },
        params,
        route,
    )
    .unwrap();
    let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let address = listener.local_addr().unwrap().to_string();
    let server = std::thread::spawn(move || {
        let link = TcpLink::accept(&listener).unwrap();
        serve_until_idle(link, node, Some(Duration::from_secs(10)), NodeClock::Wall)
    });
    let mut bus = TcpLink::connect(&address, Duration::from_secs(5)).unwrap();
    let mut text = String::new();
    for t in 0..4 {
        text += &zda(t);
        text += &sensors();
    }
    bus.send(text.as_bytes()).unwrap();
    // Read until the bus has been silent for 2.5 s of wall time.
    let mut got = Vec::new();
    let mut buf = [0u8; 4096];
    let start = Instant::now();
    while start.elapsed() < Duration::from_millis(2500) {
        let n = bus.recv(&mut buf, Duration::from_millis(100)).unwrap();
        got.extend_from_slice(&buf[..n]);
    }
    drop(bus);
    // The node's service ends cleanly with the link.
    let node = server.join().unwrap().unwrap();
    assert_eq!(node.counters().watchdog_trips, 1);
    let text = String::from_utf8_lossy(&got);
    let statuses: Vec<_> = text
        .lines()
        .filter(|l| l.starts_with("$PXAPS"))
        .map(|l| parse_status(&Sentence::parse_line(l.as_bytes()).unwrap()).unwrap())
        .collect();
    // Three steps on the bus clock (instants 0, 1, 2), then failsafe from the silence.
    assert!(statuses.len() >= 4, "{text}");
    assert!(
        statuses[..3].iter().all(|s| s.mode != Mode::Failsafe as u8),
        "{text}"
    );
    let failsafe = &statuses[3..];
    assert!(
        failsafe.iter().all(|s| s.mode == Mode::Failsafe as u8
            && s.alarms & AlarmFlags::LINK_LOST.bits() != 0),
        "{text}"
    );
    // Once per period of silence, not more: about two in 2.5 s after the trip at 1 s.
    assert!(
        failsafe.len() <= 3,
        "{} failsafe steps: {text}",
        failsafe.len()
    );
    assert!(
        text.lines()
            .any(|l| l.starts_with("$AGALF") && l.contains("LINK LOST")),
        "{text}"
    );
}
