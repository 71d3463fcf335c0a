//! The NMEA node on its bus clock (D-NMEA-11): sentences before the first ZDA are refused, the
//! step of a control instant runs when a later ZDA arrives and answers with ROR, PRC, HTD, the
//! alerts and `$PXAPS` of that instant, a ZDA that does not advance the clock is counted and ignored, and
//! stale data put the autopilot in failsafe as a NaN measurement would.

use autopilot_core::autopilot::AutopilotParams;
use autopilot_core::route::{Route, Waypoint};
use autopilot_nmea::aggregate::AggregatorConfig;
use autopilot_nmea::geo::Geodetic;
use autopilot_nmea::node::{NmeaNode, NodeConfig};
use autopilot_nmea::sentence::Sentence;
use autopilot_nmea::sentences::Policy;
use autopilot_nmea::sentences::orders::parse_status;

const ORIGIN: Geodetic = Geodetic::new(30.617, 122.067);

fn node() -> NmeaNode {
    node_with(AutopilotParams::default())
}

fn node_with(params: AutopilotParams) -> NmeaNode {
    let route = Route::new(&[Waypoint::new(-3000.0, 0.0), Waypoint::new(0.0, 0.0)]).unwrap();
    NmeaNode::new(
        NodeConfig {
            aggregator: AggregatorConfig::new(ORIGIN),
            policy: Policy {
                accept_simulator: true,
                ..Policy::default()
            },
            control_period_us: 1_000_000,
        },
        params,
        route,
    )
    .unwrap()
}

fn zda(t_s: f64) -> String {
    let cs = (t_s * 100.0).round() as u64;
    let body = format!("ZCZDA,0000{:02}.{:02},01,06,2026,00,00", cs / 100, cs % 100);
    let x = body.bytes().fold(0u8, |a, b| a ^ b);
    format!("${body}*{x:02X}\r\n")
}

fn line(body: &str) -> String {
    let x = body.bytes().fold(0u8, |a, b| a ^ b);
    format!("${body}*{x:02X}\r\n")
}

/// A full sensor tick 3 km south of the origin, heading north at 5 m/s.
fn sensors() -> String {
    [
        "GPGGA,000000.00,3035.39542,N,12204.02000,E,8,,,,M,,M,,",
        "GPRMC,000000.00,V,3035.39542,N,12204.02000,E,9.72,000.00,010626,,,S,V",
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

fn feed(n: &mut NmeaNode, text: &str) -> Vec<String> {
    let mut out = Vec::new();
    n.receive(text.as_bytes(), &mut |s: &[u8]| {
        out.push(String::from_utf8_lossy(s).into_owned())
    });
    out
}

#[test]
fn steps_once_the_clock_passes_the_instant_and_answers_for_it() {
    let mut n = node();
    // Before any ZDA: refused (no time to stamp with), no step.
    assert!(feed(&mut n, &sensors()).is_empty());
    assert_eq!(n.counters().rejected, 7);
    assert!(feed(&mut n, &zda(0.0)).is_empty());
    assert!(feed(&mut n, &sensors()).is_empty());
    // The next tick's ZDA: the step of instant 0.
    let replies = feed(&mut n, &zda(0.1));
    // ROR, PRC, HTD, the first cyclic alert list (empty: no alarm yet), `$PXAPS` last.
    let kinds: Vec<&str> = replies.iter().map(|r| &r[..6]).collect();
    assert_eq!(
        kinds,
        ["$AGROR", "$AGPRC", "$AGHTD", "$AGALC", "$PXAPS"],
        "{replies:?}"
    );
    assert!(
        replies[3].starts_with("$AGALC,01,01,00,0*"),
        "{}",
        replies[3]
    );
    let st = parse_status(&Sentence::parse_line(replies[4].as_bytes()).unwrap()).unwrap();
    assert_eq!(st.time_us, 0);
    assert_eq!(st.mode, 1, "transit on fresh data");
    assert_eq!(
        n.aggregator()
            .counts(autopilot_nmea::aggregate::Quantity::Position)
            .fresh,
        1
    );
    // Ticks inside the period do not step; a ZDA that goes back is counted and ignored.
    assert!(feed(&mut n, &zda(0.5)).is_empty());
    assert!(feed(&mut n, &zda(0.4)).is_empty());
    assert_eq!(n.counters().clock_rejected, 1);
    assert!(feed(&mut n, &zda(1.0)).is_empty());
    // Instant 1 s with the 0 s data: the heading (0.25 s limit) is stale, the position
    // (2.5 s) still fresh, and the core is told (its status differs from the fresh step's).
    let fresh_status = st.status;
    let replies = feed(&mut n, &zda(1.1));
    let st =
        parse_status(&Sentence::parse_line(replies.last().unwrap().as_bytes()).unwrap()).unwrap();
    assert_eq!(st.time_us, 1_000_000);
    use autopilot_nmea::aggregate::Quantity;
    assert_eq!(n.aggregator().counts(Quantity::Heading).stale, 1);
    assert_eq!(n.aggregator().counts(Quantity::Position).fresh, 2);
    assert_ne!(
        st.status, fresh_status,
        "the stale heading must reach the core"
    );
    assert_eq!(n.counters().steps, 2);
}

/// A sensor tick as [`sensors`], but nearly at rest (0.2 kn) with the heading 020°, 20° off the
/// track's course (north): the bow thruster's work (D-TRK-22).
fn slow_sensors_heading_20() -> String {
    [
        "GPGGA,000000.00,3035.39542,N,12204.02000,E,8,,,,M,,M,,",
        "GPRMC,000000.00,V,3035.39542,N,12204.02000,E,0.20,020.00,010626,,,S,V",
        "HEHDT,020.00,T",
        "HEROT,0.0,A",
        "VDVBW,0.20,0.00,A,0.20,0.00,A,,V,,V",
        "IIRSA,0.0,A,,V",
        "ERRPM,S,0,10.0,,A",
    ]
    .iter()
    .map(|b| line(b))
    .collect()
}

/// A ship with a bow thruster gets its order in a TRC command after PRC at every step
/// (D-NMEA-28): the core's order in per cent, here turning the bow to port toward the track's
/// course; in failsafe (the watchdog's trip) the order is 0. A ship without one gets no TRC
/// (the exact sequence above).
#[test]
fn a_ship_with_a_bow_thruster_gets_a_trc_command_every_step() {
    use autopilot_core::io::Mode;
    use autopilot_nmea::sentences::orders::parse_trc;
    let mut params = AutopilotParams::default();
    params.track.bow_thruster_yaw_accel_radps2 = 1.1e-4;
    params.track.bow_thruster_time_constant_s = 10.0;
    params.track.bow_thruster_fade_speed_mps = 2.0;
    let limit = params.limits.failsafe_after_steps as usize;
    let mut n = node_with(params);
    let trc_of = |replies: &[String]| {
        let kinds: Vec<&str> = replies.iter().map(|r| &r[..6]).collect();
        assert_eq!(
            &kinds[..4],
            ["$AGROR", "$AGPRC", "$AGTRC", "$AGHTD"],
            "{replies:?}"
        );
        assert!(replies[2].starts_with("$AGTRC,1,"), "{}", replies[2]);
        assert!(replies[2].contains(",P,,V,,B,C*"), "{}", replies[2]);
        parse_trc(&Sentence::parse_line(replies[2].as_bytes()).unwrap())
            .unwrap()
            .order_fraction()
            .unwrap()
    };
    for k in 0..2 {
        tick(&mut n, 100.0 + k as f64);
        feed(&mut n, &zda(k as f64));
        feed(&mut n, &slow_sensors_heading_20());
        let replies = feed(&mut n, &zda(k as f64 + 0.1));
        let sent = trc_of(&replies);
        let order = n.last_command().unwrap().bow_thruster_order;
        assert!(
            order < -0.05,
            "step {k}: the bow goes to port, order {order}"
        );
        assert!(
            (sent - order).abs() <= 0.0005 + 1e-6,
            "step {k}: {sent} against {order}"
        );
    }
    // The bus falls silent: the watchdog's failsafe orders stop the thruster.
    for k in 1..limit {
        assert!(tick(&mut n, 101.0 + k as f64).is_empty());
    }
    let tripped = tick(&mut n, 101.0 + limit as f64);
    assert_eq!(
        status_of(&tripped).mode,
        Mode::Failsafe as u8,
        "{tripped:?}"
    );
    assert_eq!(trc_of(&tripped), 0.0);
}

#[test]
fn rmc_status_v_counts_only_for_an_accepted_simulator_mode() {
    use autopilot_nmea::sentences::{Parsed, parse};
    let rmc = Sentence::parse_line(
        line("GPRMC,000000.00,V,3035.39542,N,12204.02000,E,9.72,000.00,010626,,,S,V").as_bytes(),
    )
    .unwrap();
    let sim = Policy {
        accept_simulator: true,
        ..Policy::default()
    };
    assert!(matches!(parse(&rmc, &sim), Ok(Parsed::Rmc(_))));
    assert!(parse(&rmc, &Policy::default()).is_err());
    let no_mode = Sentence::parse_line(
        line("GPRMC,000000.00,V,3035.39542,N,12204.02000,E,9.72,000.00,010626,,").as_bytes(),
    )
    .unwrap();
    assert!(
        parse(&no_mode, &sim).is_err(),
        "V without a mode is never data"
    );
}

/// The `$PXAPS` status of a step's replies.
fn status_of(replies: &[String]) -> autopilot_nmea::sentences::orders::ControllerStatus {
    let last = replies
        .iter()
        .rev()
        .find(|r| r.starts_with("$PXAPS"))
        .expect("a status sentence");
    parse_status(&Sentence::parse_line(last.as_bytes()).unwrap()).unwrap()
}

/// Ticks of the node's own clock at `t_s`, seconds.
fn tick(n: &mut NmeaNode, t_s: f64) -> Vec<String> {
    let mut out = Vec::new();
    n.tick((t_s * 1e6) as u64, &mut |s: &[u8]| {
        out.push(String::from_utf8_lossy(s).into_owned())
    });
    out
}

#[test]
fn a_silent_bus_gets_the_failsafe_orders_by_the_nodes_own_clock_and_steering_resumes() {
    use autopilot_core::io::{AlarmFlags, Mode, StatusFlags};
    use autopilot_core::link::LinkState;
    use autopilot_core::node::RECOVERY_MEASUREMENTS;
    let mut n = node();
    let limit = AutopilotParams::default().limits.failsafe_after_steps as usize;
    // Before any step the watchdog has nothing to guard, however long the silence.
    assert!(tick(&mut n, 0.0).is_empty());
    assert!(tick(&mut n, 100.0).is_empty());
    // Ten periods of bus traffic, the own clock ticking beside it (another time base); the
    // sensors of the last instant are sent too, just before the bus falls silent.
    let own = |k: usize| 100.0 + k as f64;
    for k in 0..=10 {
        tick(&mut n, own(k));
        feed(&mut n, &zda(k as f64));
        feed(&mut n, &sensors());
    }
    assert_eq!(n.link_state(), LinkState::Nominal);
    // Silent from own 110 s: nothing for `limit` − 1 periods, the failsafe orders with the
    // LINK LOST alarm at `limit`.
    for k in 1..limit {
        assert!(tick(&mut n, own(10 + k)).is_empty(), "period {k}");
    }
    let tripped = tick(&mut n, own(10 + limit));
    let st = status_of(&tripped);
    assert_eq!(st.mode, Mode::Failsafe as u8, "{tripped:?}");
    assert_ne!(st.alarms & AlarmFlags::LINK_LOST.bits(), 0, "{tripped:?}");
    assert!(
        tripped
            .iter()
            .any(|r| r.starts_with("$AGALF") && r.contains("LINK LOST")),
        "{tripped:?}"
    );
    assert_eq!(n.link_state(), LinkState::Lost);
    assert_eq!(n.counters().watchdog_trips, 1);
    // Once per period while silent, not at every tick.
    assert!(tick(&mut n, own(10 + limit) + 0.5).is_empty());
    assert!(!tick(&mut n, own(11 + limit)).is_empty());
    assert_eq!(n.counters().failsafe_steps, 2);
    // The bus clock comes back alone, long after: the data held from before the silence must
    // not steer the ship. Its first ZDA only restarts the schedule.
    let back = 40usize;
    assert!(feed(&mut n, &zda(back as f64)).is_empty());
    assert_eq!(n.link_state(), LinkState::Lost);
    // With data again: RECOVERY_MEASUREMENTS accepted steps in a row, the failsafe orders until
    // the last, which steers and says LINK_RECOVERED; the alert is then rectified.
    let mut outcomes = Vec::new();
    let mut states = Vec::new();
    for k in 0..=RECOVERY_MEASUREMENTS as usize {
        tick(&mut n, own(back + k));
        let replies = feed(&mut n, &sensors());
        assert!(replies.is_empty());
        outcomes.push(feed(&mut n, &zda((back + k + 1) as f64)));
        states.push(n.link_state());
    }
    // The first of those ZDAs only passes the instant the schedule restarted at.
    assert!(outcomes[0].is_empty(), "{:?}", outcomes[0]);
    let steps = &outcomes[1..];
    for (k, r) in steps.iter().enumerate() {
        let st = status_of(r);
        if k + 1 < RECOVERY_MEASUREMENTS as usize {
            assert_eq!(st.mode, Mode::Failsafe as u8, "step {k}: {r:?}");
            assert_eq!(states[k + 1], LinkState::Recovering);
        } else {
            assert_ne!(st.mode, Mode::Failsafe as u8, "step {k}: {r:?}");
            assert_ne!(st.status & StatusFlags::LINK_RECOVERED.bits(), 0, "{r:?}");
            assert_eq!(st.alarms & AlarmFlags::LINK_LOST.bits(), 0, "{r:?}");
            assert!(
                r.iter().any(|l| l.starts_with("$AGALF")
                    && l.contains(",U,")
                    && l.contains("LINK LOST")),
                "the rectified alert is announced: {r:?}"
            );
        }
    }
    assert_eq!(n.link_state(), LinkState::Nominal);
    assert_eq!(n.counters().recoveries, 1);
}
