//! The sweep runs its cases in parallel; every case must come out exactly as when run alone
//! (no shared state between runs), and the default set is the paper's seven current cases,
//! flown here with the paper's guidance.
//! The cases with the current along the final leg (toward north, stemmed by the ship on the
//! final leg due south) arrive; the others are reported as they come out (the runner's
//! `arrived`), since holding a single-screw ship at rest in a following or beam current without
//! tugs or thrusters is not possible in general.

use host_runner::record::StopReason;
use host_runner::scenario::Scenario;
use host_runner::sil::run_scenario;
use host_runner::sil::sweep;

#[test]
fn parallel_sweep_equals_each_case_run_alone() {
    let base = Scenario::default_berthing().with_paper_guidance();
    let cases = sweep::cases(
        &base,
        &[0.0, 0.5, 1.0, 1.5],
        &[0.0, 180.0, 90.0, 270.0],
        1.0,
    );
    assert_eq!(cases.len(), 7);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let parallel = sweep::run(&cases, &|| {
        done.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    });
    assert_eq!(done.into_inner(), 7, "one progress tick per case");
    for (case, par) in cases.iter().zip(parallel) {
        let par = par.unwrap();
        let alone = run_scenario(&case.scenario).unwrap();
        assert_eq!(par.trace_sha256, alone.trace_sha256, "{}", case.label);
        assert_eq!(par.stop_reason, alone.stop_reason, "{}", case.label);
        if case.scenario.current.toward_rad == 0.0 {
            assert_eq!(
                par.stop_reason,
                StopReason::AtRestAtBerth,
                "{}: the current along the final leg must not stop the berthing",
                case.label
            );
            assert_eq!(par.quadrants_visited(), vec![1, 2, 3, 4], "{}", case.label);
            assert!(par.min_shaft_rps() >= -2.0, "{}", case.label);
        }
    }
}
