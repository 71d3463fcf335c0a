//! Generated routes: voyages on routes nobody laid out by hand, in currents of any speed and
//! direction (decision D-TRK-21). The issue's acceptance says the autopilot "will be tried on
//! other routes (turns up to 60°, final legs in any direction) and other ships"; this is that
//! trial, reproducible from a seed, on the scenario's ship.
//!
//! # The routes
//!
//! Scaled on the ship's L_pp (from its commissioned parameters), for case `i` of seed `s` (a
//! PCG stream of its own per case, so case `i` does not depend on how many are generated):
//!
//! | item | rule |
//! |---|---|
//! | legs | 3, 4 or 5 |
//! | first leg course | uniform in [0°, 360°) |
//! | course change at each interior waypoint | ±(uniform in [10°, 60°]), either side |
//! | leg length | uniform in [4, 9]·L_pp; the final leg [9, 12]·L_pp |
//! | current | speed uniform in [0, `max_current_mps`], toward uniform in [0°, 360°) |
//!
//! The berth (last waypoint) is the origin. The ship starts at the first waypoint making good
//! the first leg's course at the scenario's speed (crabbed into the current, D-TRK-11); turn
//! radii are the autopilot's default (D-TRK-02), cut back to fit where a leg is too short for
//! them, as on a navigator's tight route: a turn may use half of each leg beside it, so on
//! legs of 4 L the B-573's 689 m radius keeps its size up to a turn of 53° (a tangent length
//! of 2 L), the S-175's 1006 m up to 38°. The final leg is about the stopping distance
//! D_ref = 10 L. There is no boundary: a voyage ends at the berth or at the time cap, and how
//! far it strayed is in its outcome.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;

use crate::geometry::WaypointM;
use crate::link::prng::SplitMix64;
use crate::scenario::{Boundary, CurrentSpec, Scenario};
use crate::sil::sweep::SweepCase;

/// Legs of a generated route: at least.
pub const MIN_LEGS: usize = 3;
/// Legs of a generated route: at most.
pub const MAX_LEGS: usize = 5;
/// Smallest course change at an interior waypoint, degrees.
pub const MIN_TURN_DEG: f64 = 10.0;
/// Largest course change at an interior waypoint, degrees (the "turns up to 60°").
pub const MAX_TURN_DEG: f64 = 60.0;
/// Length of a leg before the final one, in ship lengths: [min, max].
pub const LEG_LPP: [f64; 2] = [4.0, 9.0];
/// Length of the final leg, in ship lengths: [min, max].
pub const FINAL_LEG_LPP: [f64; 2] = [9.0, 12.0];

/// The generated route and current of case `index` of `seed` for a ship of `lpp_m`.
pub fn route_and_current(
    seed: u64,
    index: u64,
    lpp_m: f64,
    max_current_mps: f64,
) -> (Vec<WaypointM>, CurrentSpec) {
    // The seed is hashed before the index is mixed in, so no (seed, i) pair repeats another's
    // stream for another seed.
    let hashed = SplitMix64::new(seed).next_u64();
    let mut mix = SplitMix64::new(hashed.wrapping_add(index.wrapping_mul(0x9E37_79B9_7F4A_7C15)));
    let mut rng = Pcg64Mcg::seed_from_u64(mix.next_u64());
    let legs = rng.random_range(MIN_LEGS..=MAX_LEGS);
    let mut course = rng.random_range(0.0..std::f64::consts::TAU);
    let mut points = vec![(0.0f64, 0.0f64)];
    for k in 0..legs {
        if k > 0 {
            let turn = rng.random_range(MIN_TURN_DEG..=MAX_TURN_DEG).to_radians();
            course += if rng.random_bool(0.5) { turn } else { -turn };
        }
        let [lo, hi] = if k + 1 == legs {
            FINAL_LEG_LPP
        } else {
            LEG_LPP
        };
        let length = rng.random_range(lo..=hi) * lpp_m;
        let (n, e) = points[points.len() - 1];
        points.push((n + length * course.cos(), e + length * course.sin()));
    }
    let (bn, be) = points[points.len() - 1];
    let waypoints = points
        .iter()
        .map(|&(n, e)| WaypointM {
            north_m: n - bn,
            east_m: e - be,
            turn_radius_m: 0.0,
        })
        .collect();
    let current = CurrentSpec {
        speed_mps: rng.random_range(0.0..=max_current_mps),
        toward_rad: rng.random_range(0.0..std::f64::consts::TAU),
    };
    (waypoints, current)
}

/// A direction in whole degrees, 0 … 359 (359.6° is 0°, not 360°).
pub fn whole_degrees(rad: f64) -> u16 {
    // The cast saturates; a finite direction rounds to 0 … 360 and 360 wraps to 0.
    (rad.to_degrees().rem_euclid(360.0).round() as u16) % 360
}

/// `n` cases on generated routes (module docs), cases `0..n` of `seed`, on `base`'s ship,
/// autopilot, speed and settings. Labels: `route-<i>-<speed>-toward-<deg>`.
pub fn generated_cases(
    base: &Scenario,
    n: usize,
    seed: u64,
    max_current_mps: f64,
) -> Vec<SweepCase> {
    let lpp_m = f64::from(base.autopilot.guidance.lpp_m);
    (0..n as u64)
        .map(|i| {
            let (waypoints, current) = route_and_current(seed, i, lpp_m, max_current_mps);
            let mut s = base.clone();
            s.waypoints = waypoints;
            s.start_on_first_leg();
            s.current = current;
            s.sim.boundary = Boundary::default();
            // Positions on a chart would be those of the base scenario's origin: none.
            s.geo = None;
            let label = format!(
                "route-{i}-{:.2}-toward-{:03}",
                current.speed_mps,
                whole_degrees(current.toward_rad)
            );
            s.name = format!("{}-{label}", base.name);
            SweepCase { label, scenario: s }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn routes_follow_the_stated_rules_and_are_a_function_of_seed_and_index() {
        let lpp = 172.0;
        for i in 0..200 {
            let (w, c) = route_and_current(7, i, lpp, 1.5);
            assert_eq!((w, c), route_and_current(7, i, lpp, 1.5), "case {i}");
            let (w, c) = route_and_current(7, i, lpp, 1.5);
            assert!((MIN_LEGS + 1..=MAX_LEGS + 1).contains(&w.len()));
            let last = w[w.len() - 1];
            assert_eq!((last.north_m, last.east_m), (0.0, 0.0));
            assert!((0.0..=1.5).contains(&c.speed_mps));
            let legs: Vec<(f64, f64)> = w
                .windows(2)
                .map(|p| {
                    let (dn, de) = (p[1].north_m - p[0].north_m, p[1].east_m - p[0].east_m);
                    (dn.hypot(de), de.atan2(dn))
                })
                .collect();
            for (k, &(len, _)) in legs.iter().enumerate() {
                let [lo, hi] = if k + 1 == legs.len() {
                    FINAL_LEG_LPP
                } else {
                    LEG_LPP
                };
                assert!(
                    len >= lo * lpp - 1e-6 && len <= hi * lpp + 1e-6,
                    "{i}/{k}: {len}"
                );
            }
            for p in legs.windows(2) {
                let turn = (p[1].1 - p[0].1 + std::f64::consts::PI)
                    .rem_euclid(std::f64::consts::TAU)
                    - std::f64::consts::PI;
                let deg = turn.abs().to_degrees();
                assert!(
                    (MIN_TURN_DEG - 1e-9..=MAX_TURN_DEG + 1e-9).contains(&deg),
                    "{deg}"
                );
            }
        }
        // Another seed, other routes; case 1 of one seed is not case 0 of another.
        assert_ne!(
            route_and_current(7, 0, lpp, 1.5),
            route_and_current(8, 0, lpp, 1.5)
        );
        assert_ne!(
            route_and_current(0, 1, lpp, 1.5),
            route_and_current(0x9E37_79B9_7F4A_7C15, 0, lpp, 1.5)
        );
    }

    #[test]
    fn directions_print_in_whole_degrees_below_360() {
        assert_eq!(whole_degrees(359.6f64.to_radians()), 0);
        assert_eq!(whole_degrees((-0.4f64).to_radians()), 0);
        assert_eq!(whole_degrees(90.2f64.to_radians()), 90);
        assert_eq!(whole_degrees((-90.0f64).to_radians()), 270);
        assert_eq!(whole_degrees(f64::NAN), 0);
    }
}
