//! The NMEA node on any input (D-NMEA-11, 20 … 26): each line of the fuzzer's data is framed as
//! a sentence with a valid checksum (so the parsers, the route exchange, the alert commands and
//! the clock are reached, not only the framing), after a fixed preamble that loads a route and
//! starts the clock; the node's own clock (its watchdog, D-NMEA-27) ticks 0.7 s per line. Never
//! panics; everything the node writes is a valid sentence of at most 82 characters that frames
//! again with a good checksum.
#![no_main]

use autopilot_core::autopilot::AutopilotParams;
use autopilot_nmea::aggregate::AggregatorConfig;
use autopilot_nmea::geo::Geodetic;
use autopilot_nmea::node::{NmeaNode, NodeConfig};
use autopilot_nmea::reader::SentenceReader;
use autopilot_nmea::sentences::Policy;
use libfuzzer_sys::fuzz_target;

fn frame(body: &[u8], out: &mut Vec<u8>) {
    let x = body.iter().fold(0u8, |a, b| a ^ b);
    out.push(b'$');
    out.extend_from_slice(body);
    out.extend_from_slice(format!("*{x:02X}\r\n").as_bytes());
}

const PREAMBLE: [&[u8]; 5] = [
    b"ECWPL,3035.39542,N,12204.02000,E,WP0",
    b"ECWPL,3036.20000,N,12204.02000,E,WP1",
    b"ECWPL,3037.02000,N,12204.02000,E,WP2",
    b"ECRTE,1,1,c,R1,WP0,WP1,WP2",
    b"ZCZDA,000000.00,01,06,2026,00,00",
];

fuzz_target!(|data: &[u8]| {
    let config = NodeConfig {
        aggregator: AggregatorConfig::new(Geodetic::new(30.617, 122.067)),
        policy: Policy {
            accept_simulator: true,
            ..Policy::default()
        },
        control_period_us: 1_000_000,
    };
    let Ok(mut node) = NmeaNode::awaiting_route(config, AutopilotParams::default()) else {
        return;
    };
    let mut preamble = Vec::new();
    for p in PREAMBLE {
        frame(p, &mut preamble);
    }
    let mut check = |s: &[u8]| {
        assert!(s.len() <= 82, "{} bytes", s.len());
        let mut r = SentenceReader::new();
        let framed: Vec<_> = s.iter().filter_map(|&b| r.push(b)).collect();
        assert!(
            matches!(framed.as_slice(), [Ok(_)]),
            "the node wrote {:?}",
            String::from_utf8_lossy(s)
        );
    };
    node.receive(&preamble, &mut check);
    // The node's own clock advances 0.7 s per line (D-NMEA-27), so inputs without ZDA lines
    // reach the watchdog's failsafe steps and the recovery.
    for (k, line) in data.split(|&b| b == b'\n').enumerate() {
        node.tick(k as u64 * 700_000, &mut check);
        let mut input = Vec::new();
        frame(line, &mut input);
        node.receive(&input, &mut check);
    }
    assert!(node.counters().routes_accepted >= 1, "the preamble's route");
    assert_eq!(node.counters().write_errors, 0);
});
