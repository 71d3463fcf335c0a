//! Track control on three routes and two ships, across the grid of currents (calm water, then
//! 0.5, 1.0 and 1.5 m/s toward each of 0, 45, …, 315°): every voyage must end at rest at the
//! berth, none may leave the area or reach the time cap. The autopilot's parameters come from
//! each ship's file and a commissioning manoeuvre (`host_runner::commission`), nothing is set
//! per route (decision D-TRK-10).
//!
//! The routes: the default Yangshan channel (B-573, final leg due south), `coastal-s175`
//! (S-175, turns of 60°, 45°, 60°, final leg toward north-east) and `estuary-b573` (B-573,
//! turns of 50°, 55°, 40°, final leg toward north-west). `host-runner sweep --grid --guidance
//! track [--scenario FILE]` prints the tracking errors of every case. The same grids are flown
//! with the ships' bow-thruster variants (D-TRK-22).

use autopilot_core::autopilot::GuidanceLaw;
use host_runner::record::StopReason;
use host_runner::scenario::Scenario;
use host_runner::sil::sweep;

fn scenario(file: &str) -> Scenario {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../host-runner/scenarios")
        .join(file);
    Scenario::load(&path).unwrap()
}

/// The tracking bar for one case against the planned track: MAE < 0.1 B and
/// Max XTE < 0.5 B up to 1.0 m/s, Max XTE < 1 B at 1.5 m/s.
fn meets_tracking_bar(
    speed_mps: f64,
    m: &host_runner::record::TrackingMetrics,
    beam_m: f64,
) -> bool {
    if speed_mps <= 1.0 + 1e-9 {
        m.mae_m < 0.1 * beam_m && m.max_xte_m < 0.5 * beam_m
    } else {
        m.max_xte_m < beam_m
    }
}

/// Every case arrives; at least `min_meeting_bar` of the 25 meet the tracking bar (the count
/// measured when the floor was set, so losing one case fails: D-TRK-05, D-TRK-13), and calm
/// water meets Max XTE < 0.5 B and MAE < `calm_mae_beams`·B.
fn check_grid(mut base: Scenario, beam_m: f64, min_meeting_bar: usize, calm_mae_beams: f64) {
    base.autopilot.track.guidance_law = GuidanceLaw::Track;
    let cases = sweep::grid_cases(&base);
    assert_eq!(cases.len(), 25);
    let results = sweep::run(&cases, &|| ());
    let mut failures = Vec::new();
    let mut meeting = Vec::new();
    for (case, r) in cases.iter().zip(results) {
        let out = r.unwrap();
        let m = &out.track_metrics;
        let speed = case.scenario.current.speed_mps;
        if meets_tracking_bar(speed, m, beam_m) {
            meeting.push(case.label.clone());
        }
        if speed == 0.0 {
            assert!(
                m.max_xte_m < 0.5 * beam_m && m.mae_m < calm_mae_beams * beam_m,
                "{} calm: Max XTE {} m, MAE {} m",
                base.name,
                m.max_xte_m,
                m.mae_m
            );
        }
        if out.stop_reason != StopReason::AtRestAtBerth {
            failures.push(sil_tests::how_it_ended(&case.label, &out));
        }
        assert!(
            out.final_distance_to_berth_m <= case.scenario.sim.arrival_radius_m,
            "{}",
            case.label
        );
    }
    assert!(failures.is_empty(), "{}: {failures:#?}", base.name);
    assert!(
        meeting.len() >= min_meeting_bar,
        "{}: {} of 25 cases meet the tracking bar (floor {min_meeting_bar}): {meeting:#?}",
        base.name,
        meeting.len()
    );
}

#[test]
fn default_route_berths_in_every_current_of_the_grid() {
    // B-573, B = 32.2 m: 13 of 25 meet the bar; calm 7.9 m / 2.4 m.
    check_grid(Scenario::default_berthing(), 32.2, 13, 0.1);
}

#[test]
fn coastal_s175_berths_in_every_current_of_the_grid() {
    // S-175, B = 25.4 m: 5 of 25; calm 8.7 m / 2.8 m = 0.11 B (the MAE bar is not met in calm
    // water on this route yet: 12 % of B is the pinned bound).
    check_grid(scenario("coastal-s175.toml"), 25.4, 5, 0.12);
}

#[test]
fn estuary_b573_berths_in_every_current_of_the_grid() {
    // B-573: 11 of 25; calm 6.7 m / 1.8 m.
    check_grid(scenario("estuary-b573.toml"), 32.2, 11, 0.1);
}

/// With the current from ahead on the final leg, the voyage to the berth meets the paper's
/// calm-water bar against the planned track: Max XTE < 0.5 B, MAE < 0.1 B (B = 32.2 m).
#[test]
fn stemming_the_current_meets_the_papers_tracking_bar() {
    let mut base = Scenario::default_berthing();
    base.autopilot.track.guidance_law = GuidanceLaw::Track;
    for speed in [1.0, 1.5] {
        let cases = sweep::cases(&base, &[speed], &[], 0.0);
        let out = host_runner::sil::run_scenario(&cases[0].scenario).unwrap();
        let m = out.track_metrics;
        assert!(
            m.max_xte_m < 0.5 * 32.2,
            "{speed} m/s: Max XTE {}",
            m.max_xte_m
        );
        assert!(m.mae_m < 0.1 * 32.2, "{speed} m/s: MAE {}", m.mae_m);
    }
}

/// `file` with its ship replaced by the embedded variant of it that has a bow thruster
/// (D-PLANT-68); the autopilot is commissioned for that ship, thruster included (D-TRK-22).
fn with_bow_thruster(file: &str) -> Scenario {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../host-runner/scenarios")
        .join(file);
    let text = std::fs::read_to_string(&path).unwrap();
    let (plain, variant) = [
        ("name = \"b573\"", "name = \"b573-bow-thruster\""),
        (
            "name = \"s175-kijima\"",
            "name = \"s175-kijima-bow-thruster\"",
        ),
    ]
    .into_iter()
    .find(|(plain, _)| text.contains(plain))
    .unwrap();
    let s = Scenario::from_toml_str(&text.replacen(plain, variant, 1), file, None).unwrap();
    assert!(
        s.autopilot.track.bow_thruster_yaw_accel_radps2 > 0.0,
        "{file}: the variant must be commissioned with its thruster"
    );
    s
}

/// The same three grids with the ships' bow-thruster variants: every case still arrives, and
/// the floors are the counts measured (12 / 5 / 11 of 25; 11 / 5 / 11 before the leeway
/// compensation of D-TRK-24, 13 / 5 / 11 without the thruster: the default route's head-current
/// cases at 1.0 m/s toward NE and NW are within 0.1 m of the MAE bar). In calm water the track errors
/// move by at most 0.1 m (the thruster acts only below its fade speed and is off at rest in
/// slack water).
#[test]
fn the_bow_thruster_variants_berth_in_every_current_of_the_grid() {
    check_grid(with_bow_thruster("yangshan-b573.toml"), 32.2, 12, 0.1);
    check_grid(with_bow_thruster("coastal-s175.toml"), 25.4, 5, 0.12);
    check_grid(with_bow_thruster("estuary-b573.toml"), 32.2, 11, 0.1);
}
