//! Track control on generated routes (decision D-TRK-21): 3-5 legs, course changes of 10-60°
//! either way, final legs in every direction, currents of 0-1.5 m/s toward every direction,
//! for the B-573 (the default scenario) and the S-175 (`coastal-s175`), nothing set per route.
//! `host-runner sweep --generated N [--scenario FILE]` prints the same cases.
//!
//! Asserted, with the margins stated: every voyage in slack water (under 0.05 m/s) and in a
//! current of 0.6 m/s or more comes to rest at the berth; no voyage in any current strays
//! (ends within 1 km of the berth, its voyage to the berth within 20 B of the planned track:
//! bounds well beyond the errors measured, which a ship not handed on along its planned track
//! exceeds).
//! Between those currents the hold has no steerage (D-TRK-21): the counts that berth there are
//! pinned at the values measured when the floor was set, so losing one fails.

use autopilot_core::autopilot::GuidanceLaw;
use host_runner::record::StopReason;
use host_runner::scenario::Scenario;
use host_runner::sil::{generated, sweep};

/// Seed of the generated routes.
const SEED: u64 = 1;
/// Cases per ship.
const CASES: usize = 300;

fn scenario(file: &str) -> Scenario {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../host-runner/scenarios")
        .join(file);
    Scenario::load(&path).unwrap()
}

/// Runs the generated cases on `base`'s ship and checks the module's claims; `weak_floor` is
/// the number of voyages in currents of 0.05-0.6 m/s that must still berth.
fn check(mut base: Scenario, beam_m: f64, weak_floor: usize) {
    base.autopilot.track.guidance_law = GuidanceLaw::Track;
    let cases = generated::generated_cases(&base, CASES, SEED, 1.5);
    let results = sweep::run_figures(&cases, &|| ());
    let mut failures = Vec::new();
    let (mut weak, mut weak_berthed) = (0, 0);
    for (case, r) in cases.iter().zip(results) {
        let out = r.unwrap();
        let speed = case.scenario.current.speed_mps;
        let berthed = out.stop_reason == StopReason::AtRestAtBerth;
        assert!(
            out.final_distance_to_berth_m < 1000.0,
            "{}: ended {:.0} m from the berth",
            case.label,
            out.final_distance_to_berth_m
        );
        assert!(
            out.track_metrics.max_xte_m < 20.0 * beam_m,
            "{}: {:.0} m off the planned track",
            case.label,
            out.track_metrics.max_xte_m
        );
        if (0.05..0.6).contains(&speed) {
            weak += 1;
            weak_berthed += usize::from(berthed);
        } else if !berthed {
            failures.push(sil_tests::how_it_ended(&case.label, &out));
        }
    }
    assert!(failures.is_empty(), "{}: {failures:#?}", base.name);
    eprintln!(
        "{}: {weak_berthed} of {weak} weak-current voyages berth",
        base.name
    );
    assert!(
        weak_berthed >= weak_floor,
        "{}: {weak_berthed} of {weak} voyages in currents of 0.05-0.6 m/s berth (floor {weak_floor})",
        base.name
    );
}

#[test]
fn b573_berths_on_generated_routes() {
    // 125 of the 300 cases have 0.05-0.6 m/s; 113 of them berth (measured 2026-12-15; the
    // largest deviation from the planned track is 111 m, the farthest end 92 m).
    check(Scenario::default_berthing(), 32.2, 113);
}

#[test]
fn s175_berths_on_generated_routes() {
    // 125 of the 300 cases have 0.05-0.6 m/s; 90 of them berth (measured 2026-12-15; the
    // largest deviation from the planned track is 285 m, the farthest end 714 m).
    check(scenario("coastal-s175.toml"), 25.4, 90);
}

/// `coastal-s175` with the ship `ship` instead of its S-175.
fn coastal_with(ship: &str) -> Scenario {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../host-runner/scenarios/coastal-s175.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.contains("name = \"s175-kijima\""));
    let text = text.replace("name = \"s175-kijima\"", &format!("name = \"{ship}\""));
    Scenario::from_toml_str(&text, &path.display().to_string(), None).unwrap()
}

#[test]
fn a_bow_thruster_lets_the_s175_hold_in_weak_currents() {
    // D-TRK-22: the same 300 routes with the S-175's bow-thruster variant (D-PLANT-68). In
    // 0.05-0.6 m/s, where the S-175 alone berths 90 of 125, the thruster turns it into the
    // current at rest: 120 of 125 berth (measured 2026-12-15; 122 before the leeway
    // compensation of D-TRK-24, which costs two of these windless voyages and gains 101 of
    // 2,000 in the windy campaign); slack water and 0.6 m/s and more still all berth.
    let s = coastal_with("s175-kijima-bow-thruster");
    assert!(s.autopilot.track.bow_thruster_yaw_accel_radps2 > 0.0);
    check(s, 25.4, 120);
}

#[test]
fn route_45_of_the_s175_berths_with_the_thruster_turning_it_into_the_current() {
    // D-TRK-21's example: 0.34 m/s toward 132°. The S-175 alone reaches the berth 39° off the
    // current and wanders until the time cap; with its bow thruster it is turned into the
    // current at rest and comes to rest there. The trace carries the thruster's columns.
    for (ship, berths) in [("s175-kijima", false), ("s175-kijima-bow-thruster", true)] {
        let cases = generated::generated_cases(&coastal_with(ship), 46, SEED, 1.5);
        let case = &cases[45];
        assert!(case.label.starts_with("route-45-0.34"), "{}", case.label);
        let out = host_runner::sil::run_scenario(&case.scenario).unwrap();
        assert_eq!(
            out.stop_reason == StopReason::AtRestAtBerth,
            berths,
            "{}",
            sil_tests::how_it_ended(ship, &out)
        );
        let csv = out.trace.to_csv();
        let header = csv.lines().next().unwrap();
        assert_eq!(
            header.ends_with(",bow_thruster_order,bow_thruster_fraction"),
            berths,
            "{header}"
        );
        if berths {
            let used = out
                .trace
                .rows
                .iter()
                .filter_map(|r| r.bow_thruster)
                .any(|t| t.order.abs() > 0.5 && t.fraction.abs() > 0.3);
            assert!(used, "{ship}: the thruster was never used");
        }
    }
}
