//! The default campaign (current, wind with gusts, shallow water, hull derivatives ±10 %,
//! sensor errors; `host-runner campaign --print-spec`) with the B-573 and with its bow-thruster
//! variant, voyage for voyage: the ship with the thruster must berth more often than the ship
//! without it, by at least 1 % of the voyages (measured on these 1,000: 941 against 892).
//! Without the leeway compensation at low speed (D-TRK-24) it did not (890 against 892): the
//! thruster held the heading the velocity triangle ordered, the wind set the ship sideways at
//! that heading, and 215 of 2,000 voyages held 60–330 m off the berth until the time cap
//! (1,785 berthed against the plain ship's 1,808).

use host_runner::campaign::runner::run_voyage;
use host_runner::campaign::spec::CampaignSpec;
use host_runner::record::StopReason;
use host_runner::scenario::ship::ShipCache;

/// Voyages of the campaign (seed 1) flown for each ship.
const VOYAGES: u64 = 1000;

fn berthed(spec: &CampaignSpec) -> Vec<bool> {
    let ships = ShipCache::default();
    let half = VOYAGES / 2;
    let run = |range: std::ops::Range<u64>| {
        range
            .map(|i| {
                let v = run_voyage(spec, 1, i, &ships).unwrap();
                v.outcome.stop_reason == StopReason::AtRestAtBerth
            })
            .collect::<Vec<_>>()
    };
    std::thread::scope(|s| {
        let first = s.spawn(|| run(0..half));
        let second = run(half..VOYAGES);
        let mut all = first.join().unwrap();
        all.extend(second);
        all
    })
}

#[test]
fn with_its_bow_thruster_the_b573_berths_more_often_in_wind() {
    let plain = CampaignSpec::default_spec().unwrap();
    let thruster = plain
        .clone()
        .with_fixed("ship.name", toml::Value::String("b573-bow-thruster".into()))
        .unwrap();
    let (a, b) = (berthed(&plain), berthed(&thruster));
    let count = |v: &[bool]| v.iter().filter(|&&x| x).count();
    let only_plain = a.iter().zip(&b).filter(|(x, y)| **x && !**y).count();
    let only_thruster = a.iter().zip(&b).filter(|(x, y)| !**x && **y).count();
    println!(
        "berthed of {VOYAGES}: plain {}, with the thruster {} (only plain {only_plain}, only with \
         the thruster {only_thruster})",
        count(&a),
        count(&b)
    );
    assert!(
        count(&b) >= count(&a) + (VOYAGES / 100) as usize,
        "with the thruster {} of {VOYAGES} berth, without {}",
        count(&b),
        count(&a)
    );
}
