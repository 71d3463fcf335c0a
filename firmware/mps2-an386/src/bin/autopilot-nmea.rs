//! The autopilot firmware's NMEA 0183 build (feature `nmea`): bytes from UART0 go to
//! `autopilot_nmea::node::NmeaNode` one at a time (sensor sentences, the ZDA bus clock, the
//! route as WPL + RTE, alert commands ACN), and every sentence it writes (ROR, PRC, HTD, ALF,
//! ALC, ARC, TXT, `$PXAPS`) goes back out on UART0 (D-NMEA-11, D-NMEA-20 … 26). The node is
//! commissioned at build time with the parameters and frame origin of
//! `firmware/nmea-twin/nmea_twin_config.rs` (D-RUN-49) and takes its route from the bridge
//! (D-RUN-62). No heap; the node lives in `.bss`. The board's SysTick clock drives the node's
//! watchdog (`NmeaNode::tick` every loop pass): a silent bus gets the failsafe orders
//! (D-NMEA-27).
#![no_std]
#![no_main]

use autopilot_core::autopilot::AutopilotParams;
use autopilot_nmea::aggregate::AggregatorConfig;
use autopilot_nmea::geo::Geodetic;
use autopilot_nmea::node::{NmeaNode, NodeConfig};
use autopilot_nmea::sentences::Policy;
use cortex_m_rt::entry;
use firmware_mps2_an386::clock::Clock;
use firmware_mps2_an386::{boot, report};

include!("../../../nmea-twin/nmea_twin_config.rs");

fn node() -> Option<NmeaNode> {
    let config = NodeConfig {
        aggregator: AggregatorConfig::new(Geodetic::new(
            NMEA_TWIN_ORIGIN_DEG.0,
            NMEA_TWIN_ORIGIN_DEG.1,
        )),
        policy: Policy {
            accept_simulator: true,
            ..Policy::default()
        },
        control_period_us: NMEA_TWIN_PERIOD_US,
    };
    NmeaNode::awaiting_route(config, AutopilotParams::default()).ok()
}

#[entry]
fn main() -> ! {
    let mut board = boot::boot();
    let Some(built) = node() else {
        report::fail_with("the NMEA node's configuration is invalid");
    };
    let Some(node) = cortex_m::singleton!(: Option<NmeaNode> = None) else {
        report::fail_with("NMEA node already created");
    };
    let node = node.insert(built);
    let mut clock = Clock::start(&board.ticks);
    let uart = &mut board.uart;
    loop {
        node.tick(clock.now_us(&board.ticks), &mut |sentence| {
            uart.write_all(sentence)
        });
        if let Some(byte) = uart.try_read() {
            node.receive_byte(byte, &mut |sentence| uart.write_all(sentence));
        }
    }
}
