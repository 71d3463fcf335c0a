//! `berth --link nmea-tcp` against the frame link (D-RUN-47): the same voyage with the
//! autopilot fed NMEA 0183 sentences from the emulated sensor suite over a loopback TCP socket
//! must reach the same outcome as with postcard frames, within the sensor-rate and
//! quantisation effects (positions 1e-5′ ≈ 1.9 cm, headings 0.01°, speeds 0.01 kn ≈ 5 mm/s, rate
//! of turn 0.1°/min, rudder 0.1°, shaft 0.1 rev/min, and the orders back in ROR 0.1° and PRC
//! 0.1 rev/min). Measured gaps are printed (`--nocapture`) and bounded by the tolerances below.

use host_runner::geography::GeoPoint;
use host_runner::link::LinkSpec;
use host_runner::record::RunOutcome;
use host_runner::scenario::Scenario;
use host_runner::scenario::geo::GeoSettings;
use host_runner::sil::run_scenario;

/// Tolerances of the comparison (D-RUN-47).
/// Arrival (first reaching the berth) and, for a voyage that settles, time to rest at the
/// berth: within 5 control periods.
const TIME_TOL_S: f64 = 5.0;
/// Maximum path deviation over the voyage: within 1 m (of 30–100 m).
const MAX_XTE_TOL_M: f64 = 1.0;
/// Final position: within 2 m of the frame link's (the arrival radius is 43 m).
const FINAL_POS_TOL_M: f64 = 2.0;

fn scenario(file: Option<&str>) -> Scenario {
    let mut s = match file {
        None => Scenario::default_berthing(),
        Some(f) => Scenario::load(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("scenarios")
                .join(f),
        )
        .unwrap(),
    };
    if s.geo.is_none() {
        // The schematic scenarios are placed at the default berth's origin (only labels).
        s.geo = Some(GeoSettings {
            origin: GeoPoint {
                lat_deg: 30.617,
                lon_deg: 122.067,
            },
            origin_name: None,
        });
    }
    s
}

struct Gap {
    arrival_s: f64,
    duration_s: f64,
    max_xte_m: f64,
    final_position_m: f64,
}

fn gap(frame: &RunOutcome, nmea: &RunOutcome) -> Gap {
    let (a, b) = (frame.final_sample, nmea.final_sample);
    Gap {
        arrival_s: (frame.reached_berth_s.unwrap() - nmea.reached_berth_s.unwrap()).abs(),
        duration_s: (frame.trace.rows.last().unwrap().t_s - nmea.trace.rows.last().unwrap().t_s)
            .abs(),
        max_xte_m: (frame.voyage_metrics.max_xte_m - nmea.voyage_metrics.max_xte_m).abs(),
        final_position_m: (a.north_m - b.north_m).hypot(a.east_m - b.east_m),
    }
}

/// How the end of the voyage is compared.
#[derive(Clone, Copy, PartialEq)]
enum Ending {
    /// The ship settles at the berth: time to rest and final position within the tolerances.
    Settles,
    /// The ship holds near the edge of the arrival circle for thousands of seconds before the
    /// rest condition holds (the track-control test routes end 24–42 m from the berth with a
    /// 43 m arrival radius): both runs must end at rest at the berth; how long the holding
    /// lasts and where inside the circle the ship stops are reported, not bounded.
    HoldsAtTheEdge,
}

/// The voyage of `s` on the frame link (`mem`) and over `nmea-tcp`.
fn both_links(s: &Scenario) -> (RunOutcome, RunOutcome) {
    let mut frame_s = s.clone();
    frame_s.link.spec = LinkSpec::Mem;
    let mut nmea_s = s.clone();
    nmea_s.link.spec = LinkSpec::NmeaTcp("127.0.0.1:0".into());
    (
        run_scenario(&frame_s).unwrap(),
        run_scenario(&nmea_s).unwrap(),
    )
}

fn compare(label: &str, s: Scenario, ending: Ending) {
    let (frame, nmea) = both_links(&s);
    compare_outcomes(label, &frame, &nmea, ending);
}

fn compare_outcomes(label: &str, frame: &RunOutcome, nmea: &RunOutcome, ending: Ending) {
    assert_eq!(frame.stop_reason, nmea.stop_reason, "{label}");
    assert_eq!(nmea.link.replies_missing, 0, "{label}");
    assert_eq!(nmea.link.frames_rejected(), 0, "{label}: refused sentences");
    let g = gap(frame, nmea);
    println!(
        "{label}: frame link arrival {:.0} s, rest {:.0} s, max path deviation {:.3} m, final {:.2} m from the berth | NMEA gaps: arrival {:.0} s, rest {:.0} s, max deviation {:.3} m, final position {:.3} m",
        frame.reached_berth_s.unwrap(),
        frame.trace.rows.last().unwrap().t_s,
        frame.voyage_metrics.max_xte_m,
        frame.final_distance_to_berth_m,
        g.arrival_s,
        g.duration_s,
        g.max_xte_m,
        g.final_position_m,
    );
    assert!(
        g.arrival_s <= TIME_TOL_S,
        "{label}: arrival {} s apart",
        g.arrival_s
    );
    assert!(
        g.max_xte_m <= MAX_XTE_TOL_M,
        "{label}: max deviation {} m apart",
        g.max_xte_m
    );
    assert_eq!(
        nmea.stop_reason,
        host_runner::record::StopReason::AtRestAtBerth,
        "{label}"
    );
    if ending == Ending::Settles {
        assert!(
            g.duration_s <= TIME_TOL_S,
            "{label}: rest {} s apart",
            g.duration_s
        );
        assert!(
            g.final_position_m <= FINAL_POS_TOL_M,
            "{label}: final position {} m apart",
            g.final_position_m
        );
    }
    // Not the same run: the NMEA quantisation must show (the comparison can fail).
    assert_ne!(frame.trace_sha256, nmea.trace_sha256, "{label}");
    alerts_match(label, frame, nmea, ending);
}

/// The bridge's alerts (D-RUN-60): over NMEA the alarm counts come from the ALF sentences and
/// equal the rising edges of the alarm bits the same run's `$PXAPS` reported; for a voyage that
/// settles they equal the frame link's too (for one that holds at the edge of the arrival
/// circle for thousands of seconds, the two runs differ by more than quantisation and an alarm
/// near its limit may fire once more or less: within 1 per alarm). One HTD per control period,
/// one cyclic list every 30 s (D-NMEA-23), every status sentence readable.
fn alerts_match(label: &str, frame: &RunOutcome, nmea: &RunOutcome, ending: Ending) {
    let b = nmea
        .bridge_alerts
        .as_ref()
        .expect("an NMEA run reports its alerts");
    println!(
        "{label}: alarms frame {:?} | NMEA (from ALF) {:?}; sentences {:?}, {} changes, at most {} listed",
        frame.alarm_counts, nmea.alarm_counts, b.sentences, b.changes, b.max_listed
    );
    assert!(frame.bridge_alerts.is_none());
    for (name, &count) in &nmea.alarm_counts {
        let by_bits = b.raised_by_status_bits.get(name).copied().unwrap_or(0);
        assert_eq!(
            count, by_bits,
            "{label}: {name}: ALF against the status bits"
        );
    }
    if ending == Ending::Settles {
        assert_eq!(frame.alarm_counts, nmea.alarm_counts, "{label}");
    } else {
        for (name, &count) in &nmea.alarm_counts {
            assert!(
                count.abs_diff(frame.alarm_counts[name]) <= 1,
                "{label}: {name}"
            );
        }
    }
    assert_eq!(b.unreadable, 0, "{label}");
    let steps = nmea.trace_rows;
    assert_eq!(b.sentences.get("HTD"), Some(&steps), "{label}");
    let last_s = nmea.duration_s() as u64;
    let lists = last_s / 30 + 1;
    let alc = b.sentences.get("ALC").copied().unwrap_or(0);
    // One sentence per list while at most 3 alerts are listed (3 entries per ALC).
    assert!(
        alc >= lists && alc <= 3 * lists,
        "{label}: {alc} ALC for {lists} lists"
    );
    let raised: u64 = nmea.alarm_counts.values().sum();
    // Each raise is one ALF, and so is each rectification.
    assert!(
        b.sentences.get("ALF").copied().unwrap_or(0) + 1 >= 2 * raised,
        "{label}"
    );
    assert_eq!(
        b.sentences.get("TXT"),
        Some(&1),
        "{label}: the route's answer"
    );
}

#[test]
fn alarms_in_a_1_mps_cross_current_reach_the_bridge_as_on_the_frame_link() {
    let mut s = scenario(None);
    s.current.speed_mps = 1.0;
    s.current.toward_rad = 90f64.to_radians();
    let mut frame_s = s.clone();
    frame_s.link.spec = LinkSpec::Mem;
    let mut nmea_s = s;
    nmea_s.link.spec = LinkSpec::NmeaTcp("127.0.0.1:0".into());
    let frame = run_scenario(&frame_s).unwrap();
    let nmea = run_scenario(&nmea_s).unwrap();
    assert!(
        frame.alarm_counts["cross_track"] >= 1,
        "the cross current must raise the off-track alarm: {:?}",
        frame.alarm_counts
    );
    alerts_match(
        "yangshan-b573, 1 m/s toward 090 (track guidance)",
        &frame,
        &nmea,
        Ending::Settles,
    );
    // Rectified alerts nobody acknowledged stay listed: the last list is not empty.
    assert!(nmea.bridge_alerts.unwrap().last_listed >= 1);
}

#[test]
fn default_voyage_with_the_papers_guidance_over_nmea_matches_the_frame_link() {
    compare(
        "yangshan-b573 (the paper's guidance)",
        scenario(None).with_paper_guidance(),
        Ending::Settles,
    );
}

#[test]
fn default_voyage_with_a_10_hz_gnss_matches_the_frame_link() {
    let mut s = scenario(None);
    s.nmea.periods.gnss_us = 100_000;
    compare("yangshan-b573, GNSS 10 Hz", s, Ending::Settles);
}

/// The track-control test routes (D-TRK-10), flown with the default guidance, track control.
fn track_scenario(file: &str) -> Scenario {
    let s = scenario(Some(file));
    assert_eq!(
        s.autopilot.track.guidance_law,
        autopilot_core::autopilot::GuidanceLaw::Track
    );
    s
}

#[test]
fn coastal_s175_over_nmea_matches_the_frame_link() {
    compare(
        "coastal-s175 (track guidance)",
        track_scenario("coastal-s175.toml"),
        Ending::HoldsAtTheEdge,
    );
}

#[test]
fn estuary_b573_over_nmea_matches_the_frame_link() {
    compare(
        "estuary-b573 (track guidance)",
        track_scenario("estuary-b573.toml"),
        Ending::HoldsAtTheEdge,
    );
}

#[test]
fn default_voyage_over_nmea_matches_the_frame_link() {
    compare(
        "yangshan-b573 (track guidance, the default)",
        scenario(None),
        Ending::Settles,
    );
}

/// A route WPL + RTE cannot carry (a planned turn radius) is refused before the voyage with an
/// error that names the waypoint (D-RUN-61), not sailed with the radius silently dropped.
#[test]
fn a_route_with_turn_radii_is_refused_for_an_nmea_link() {
    let mut s = scenario(None);
    s.waypoints[1].turn_radius_m = 300.0;
    s.link.spec = LinkSpec::NmeaTcp("127.0.0.1:0".into());
    let err = match run_scenario(&s) {
        Ok(_) => panic!("a route with a turn radius sailed over NMEA"),
        Err(e) => e.to_string(),
    };
    assert!(err.contains("waypoint 1 has a turn radius"), "{err}");
}

/// The default scenario with the B-573 variant that has a bow thruster, in a current.
fn thruster_scenario(speed_mps: f64, toward_deg: f64) -> Scenario {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/yangshan-b573.toml");
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace("name = \"b573\"", "name = \"b573-bow-thruster\"");
    let mut s = Scenario::from_toml_str(&text, "yangshan with a thruster", None).unwrap();
    assert!(s.autopilot.track.bow_thruster_yaw_accel_radps2 > 0.0);
    s.current.speed_mps = speed_mps;
    s.current.toward_rad = toward_deg.to_radians();
    s
}

/// The bow-thruster order crosses the NMEA link in TRC (D-NMEA-28): the voyage of the PIL
/// thruster check (0.3 m/s toward east, where the thruster turns the ship at the berth) over
/// NMEA matches the frame link within the tolerances, and the thruster is used as much.
#[test]
fn a_ship_with_a_bow_thruster_is_steered_over_nmea_with_trc_as_on_the_frame_link() {
    let (frame, nmea) = both_links(&thruster_scenario(0.3, 90.0));
    let hard = |o: &RunOutcome| {
        o.trace
            .rows
            .iter()
            .filter(|r| r.bow_thruster.is_some_and(|b| b.order.abs() > 0.5))
            .count()
    };
    let (hard_frame, hard_nmea) = (hard(&frame), hard(&nmea));
    println!("steps above half thrust: frame link {hard_frame}, NMEA {hard_nmea}");
    assert!(
        hard_frame > 10,
        "the check needs a voyage that uses the thruster"
    );
    assert!(
        hard_nmea.abs_diff(hard_frame) * 5 <= hard_frame,
        "the thruster was used {hard_nmea} steps over NMEA, {hard_frame} on the frame link"
    );
    // Every TRC order reached the thruster: the NMEA run's plant followed orders of the same
    // size as the frame link's at every step, within the 0.1 % of TRC and the voyages' gap.
    let gap = frame
        .trace
        .rows
        .iter()
        .zip(&nmea.trace.rows)
        .map(|(a, b)| (a.bow_thruster.unwrap().order - b.bow_thruster.unwrap().order).abs())
        .sum::<f64>()
        / frame.trace.rows.len() as f64;
    println!("mean |order difference| {gap:.4}");
    assert!(gap < 0.05, "mean order difference {gap}");
    compare_outcomes(
        "yangshan-b573 with a bow thruster, 0.3 m/s toward E",
        &frame,
        &nmea,
        Ending::Settles,
    );
}

#[test]
fn thruster_parameters_for_a_ship_without_one_are_refused_where_they_are_given() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/yangshan-b573.toml");
    // Thruster parameters for a ship without a thruster are refused where they are given.
    let plain = std::fs::read_to_string(&path).unwrap().replace(
        "\n[autopilot]\n",
        "\n[autopilot]\ntrack.bow_thruster_yaw_accel_radps2 = 1e-4\ntrack.bow_thruster_time_constant_s = 10.0\ntrack.bow_thruster_fade_speed_mps = 2.0\n",
    );
    let e = Scenario::from_toml_str(&plain, "yangshan", None)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("autopilot.track.bow_thruster_yaw_accel_radps2")
            && e.contains("without a bow thruster"),
        "{e}"
    );
}
