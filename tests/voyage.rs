//! The default voyage (B-573 at Yangshan Port, 1.0 m/s current toward north, final leg due south
//! stemming it) over the default in-memory link: it must arrive and stop at the berth (with the
//! default guidance, track control); with the paper's guidance the propeller is taken through
//! all four quadrants in the order of the paper's Fig. 12 and never beyond the −2 rev/s astern
//! limit; the end-game must be steady (guidance never asks for a
//! crab, the holding shaft does not cycle); and it must stay so for currents a little off the
//! default (0.9–1.1 m/s, ±5°).

use autopilot_core::io::Mode;
use host_runner::link::LinkSpec;
use host_runner::record::{RunOutcome, StopReason};
use host_runner::scenario::Scenario;
use host_runner::sil::run_scenario;
use host_runner::sil::sweep;
use sil_tests::default_with;

/// L_pp of the B-573, m.
const LPP_M: f64 = 172.0;

/// "At the berth": midship within a quarter ship length (43 m) of waypoint 5, the default
/// scenario's arrival radius (see its `[sim]` comment for why a quarter length).
const BERTH_TOLERANCE_M: f64 = 0.25 * LPP_M;

/// The berth circle of eq. 16 at d → 0, R₀(0) = 0.1 L_pp: the default voyage ends inside it.
const BERTH_CIRCLE_M: f64 = 0.1 * LPP_M;

fn summary(out: &RunOutcome) -> String {
    format!(
        "stop {:?} after {} s, final speed {:.3} m/s, {:.1} m from the berth, quadrants {:?}",
        out.stop_reason,
        out.duration_s(),
        out.final_sample.speed_over_ground_mps(),
        out.final_distance_to_berth_m,
        out.quadrants_visited()
    )
}

#[test]
fn default_voyage_arrives_and_stops_at_the_berth() {
    let out = run_scenario(&default_with(LinkSpec::Mem)).unwrap();
    let summary = summary(&out);
    assert_eq!(out.stop_reason, StopReason::AtRestAtBerth, "{summary}");
    assert!(out.final_sample.speed_over_ground_mps() < 0.1, "{summary}");
    assert!(out.final_distance_to_berth_m < BERTH_CIRCLE_M, "{summary}");
    // Well inside the paper's 10 000 s cap.
    assert!(out.duration_s() < 2500.0, "{summary}");
}

#[test]
fn berthing_crosses_the_four_quadrants_in_order_within_the_astern_limit() {
    let out = run_scenario(&default_with(LinkSpec::Mem).with_paper_guidance()).unwrap();
    assert_eq!(out.quadrants_visited(), vec![1, 2, 3, 4]);
    // The shaft never goes below the paper's −2 rev/s astern limit (§4.3), and the rudder never
    // beyond 35°.
    assert!(
        out.min_shaft_rps() >= -2.0,
        "min shaft {} rev/s",
        out.min_shaft_rps()
    );
    assert!(
        out.min_shaft_rps() < -1.0,
        "the propeller was really reversed"
    );
    assert!(out.max_abs_rudder_deg() <= 35.0 + 1e-9);
}

#[test]
fn every_waypoint_leg_is_visited_in_order() {
    let out = run_scenario(&default_with(LinkSpec::Mem)).unwrap();
    let mut legs: Vec<u8> = out.trace.rows.iter().map(|r| r.active_leg).collect();
    legs.dedup();
    assert_eq!(
        legs,
        vec![0, 1, 2, 3, 4],
        "legs in order, none skipped, none revisited"
    );
}

/// The paper's guidance: near the berth R₀(d) shrinks below the cross-track error, where the pure circle law would ask
/// for a heading 90° off the leg. With the look-ahead floor the desired
/// heading on the final leg (course 180°) stays within atan(y_e/L_pp) of it, and the ship is
/// held on the leg: no row of the end-game more than 30° off the leg, and no rudder hard over
/// for more than a minute at a time.
#[test]
fn end_game_guidance_is_bounded_and_the_rudder_not_pinned() {
    let out = run_scenario(&default_with(LinkSpec::Mem).with_paper_guidance()).unwrap();
    let end_game = out.trace.rows.iter().filter(|r| {
        matches!(
            r.mode,
            Mode::Approach | Mode::Braking | Mode::Astern | Mode::Holding
        )
    });
    let mut pinned_s = 0.0f64;
    let mut longest_pinned_s = 0.0f64;
    for r in end_game {
        let off_leg = (r.heading_desired_rad.to_degrees().abs() - 180.0).abs();
        assert!(
            off_leg < 30.0,
            "t = {} s: ψ_d {off_leg:.1}° off the leg",
            r.t_s
        );
        if r.rudder_order_rad.to_degrees().abs() > 34.0 {
            pinned_s += 1.0;
        } else {
            pinned_s = 0.0;
        }
        longest_pinned_s = longest_pinned_s.max(pinned_s);
    }
    assert!(
        longest_pinned_s <= 60.0,
        "rudder hard over {longest_pinned_s} s in a row"
    );
}

/// Holding at the berth must not make the shaft swing between ahead and astern. Holding for 20
/// minutes: after the first 5 minutes of holding (the transient of the mode change), the shaft
/// order stays ahead (stemming the current, Q1) and within a band of
/// 0.1 rev/s, and the ship within the berth circle.
#[test]
fn holding_at_the_berth_is_steady() {
    let mut s = default_with(LinkSpec::Mem);
    s.sim.arrival_hold_s = 1200.0;
    let out = run_scenario(&s).unwrap();
    assert_eq!(
        out.stop_reason,
        StopReason::AtRestAtBerth,
        "{}",
        summary(&out)
    );
    let rows = &out.trace.rows;
    let start = rows
        .iter()
        .position(|r| r.mode == Mode::Holding)
        .expect("holding reached");
    let settled: Vec<_> = rows[start + 300..].iter().collect();
    assert!(settled.len() > 600, "{} settled rows", settled.len());
    let (lo, hi) = settled.iter().fold((f64::MAX, f64::MIN), |(lo, hi), r| {
        (lo.min(r.shaft_order_rps), hi.max(r.shaft_order_rps))
    });
    assert!(lo > 0.0, "shaft astern while holding: {lo} rev/s");
    assert!(hi - lo < 0.1, "shaft order band {lo:.3} … {hi:.3} rev/s");
    for r in settled {
        let d = r.north_m.hypot(r.east_m); // the berth is the origin
        assert!(
            d < BERTH_CIRCLE_M,
            "t = {} s: {d:.1} m from the berth",
            r.t_s
        );
        assert_eq!(r.quadrant, 1, "t = {} s", r.t_s);
    }
}

/// The arrival of the paper's method is not a knife edge: currents of 0.9–1.1 m/s toward north
/// and 1.0 m/s toward 5° either side of north all arrive within a quarter ship length, through
/// Q1 → Q2 → Q3 → Q4, within the astern limit.
#[test]
fn arrival_is_robust_to_the_current_near_the_default() {
    let base = Scenario::default_berthing().with_paper_guidance();
    let cases = sweep::cases(&base, &[0.9, 0.95, 1.05, 1.1], &[5.0, 355.0], 1.0);
    assert_eq!(cases.len(), 6);
    let outs = sweep::run(&cases, &|| {});
    for (case, out) in cases.iter().zip(outs) {
        let out = out.unwrap();
        let summary = format!("{}: {}", case.label, summary(&out));
        assert_eq!(out.stop_reason, StopReason::AtRestAtBerth, "{summary}");
        assert!(out.final_sample.speed_over_ground_mps() < 0.1, "{summary}");
        assert!(
            out.final_distance_to_berth_m < BERTH_TOLERANCE_M,
            "{summary}"
        );
        assert_eq!(out.quadrants_visited(), vec![1, 2, 3, 4], "{summary}");
        assert!(out.min_shaft_rps() >= -2.0, "{summary}");
    }
}
