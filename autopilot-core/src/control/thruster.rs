//! Heading by the bow thruster at low speed through the water (decision D-TRK-22).
//!
//! At rest the ship's yaw under the thruster is a double integrator behind the thruster's lag:
//! ṙ = b·τ_a, τ̇_a = (τ − τ_a)/T_T, with b the yaw acceleration at full thrust and T_T the
//! thrust lag, both identified on the plant by a commissioning manoeuvre (host-runner
//! `commission`). The law is a cascade:
//!
//! ```text
//! rate order    r_d = sign(e)·min(|e|/T_ψ, √(b·|e|/2))   T_ψ = 2.5·T_r
//! thrust order  τ   = w(u)·(r_d − r)/(b·T_r)            T_r = 2·T_T (ζ ≈ 0.7 with the lag)
//! weight        w(u) = clamp(2·(1 − |u|/u_f), 0, 1)      full below u_f/2, none from u_f
//! ```
//!
//! √(b·|e|/2) is the rate from which a quarter of the thrust stops the swing exactly at the
//! ordered heading (r²/(2·b/4) = |e|): under way the thruster's side force is down to half of its
//! value at rest (the ship file's curve, D-PLANT-68), and half of that is left for the wind, the
//! current and the lag. Near the ordered heading the rate order is linear; with the thrust lag,
//! the rate loop and the heading loop the ship at rest follows
//! T_T·T_r·ψ⃛ + T_r·ψ̈ + ψ̇ + ψ/T_ψ = ψ_d/T_ψ, whose poles at T_r = 2·T_T, T_ψ = 2.5·T_r are a
//! real one at −0.38/T_T and a pair at ζ = 0.60 (about 10 % overshoot).
//! u_f is the speed through the water at which the thruster has lost half its effect (the ship
//! file's); above it the rudder alone steers.

use crate::math;

/// The rate loop is this many times slower than the thruster's lag: ζ = ½·√(T_r/T_T) ≈ 0.71.
pub const RATE_LOOP_LAG_RATIO: f32 = 2.0;
/// The heading loop is this many times slower than the rate loop (module docs).
pub const HEADING_LOOP_SEPARATION: f32 = 2.5;
/// Share of the thrust at rest the rate order leaves for stopping the swing (module docs).
pub const BRAKING_SHARE: f32 = 0.25;

/// What the autopilot knows of a bow thruster (from its commissioning, D-TRK-22).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BowThrusterModel {
    /// Yaw acceleration at rest under full thrust b, rad/s² (> 0).
    pub yaw_accel_radps2: f32,
    /// Thrust lag T_T, s (> 0).
    pub time_constant_s: f32,
    /// Speed through the water at which the thruster has lost half its effect u_f, m/s (> 0).
    pub fade_speed_mps: f32,
}

impl BowThrusterModel {
    /// Time constant of the heading loop at rest T_ψ = 2.5·T_r = 5·T_T, s (module docs).
    pub fn heading_time_constant_s(&self) -> f32 {
        HEADING_LOOP_SEPARATION * RATE_LOOP_LAG_RATIO * self.time_constant_s
    }

    /// The weight w(u) of the thruster at speed through the water `speed_water_mps` (module
    /// docs): 1 below u_f/2, 0 from u_f (and for a non-finite speed: `math::clamp` takes NaN
    /// to its lower bound).
    pub fn weight(&self, speed_water_mps: f32) -> f32 {
        math::clamp(
            2.0 * (1.0 - speed_water_mps.abs() / self.fade_speed_mps),
            0.0,
            1.0,
        )
    }

    /// The thrust order τ ∈ [−1, 1] (positive pushes the bow to starboard) for heading error
    /// `error_rad` (ordered minus actual, wrapped), yaw rate `yaw_rate_radps` and speed through
    /// the water `speed_water_mps` (module docs).
    pub fn order(&self, error_rad: f32, yaw_rate_radps: f32, speed_water_mps: f32) -> f32 {
        let b = self.yaw_accel_radps2;
        if !(b > 0.0 && self.time_constant_s > 0.0 && self.fade_speed_mps > 0.0) {
            return 0.0;
        }
        let weight = self.weight(speed_water_mps);
        if weight == 0.0 {
            return 0.0;
        }
        let t_r = RATE_LOOP_LAG_RATIO * self.time_constant_s;
        let t_psi = self.heading_time_constant_s();
        let linear = error_rad.abs() / t_psi;
        let braking = math::sqrt(2.0 * BRAKING_SHARE * b * error_rad.abs());
        let rate = if linear < braking { linear } else { braking };
        let rate_d = if error_rad < 0.0 { -rate } else { rate };
        let order = weight * (rate_d - yaw_rate_radps) / (b * t_r);
        // A non-finite order (a non-finite error or yaw rate) is no order: clamping NaN would
        // give full thrust one way.
        if order.is_finite() {
            math::clamp(order, -1.0, 1.0)
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> BowThrusterModel {
        BowThrusterModel {
            yaw_accel_radps2: 1.5e-4,
            time_constant_s: 10.0,
            fade_speed_mps: 2.0,
        }
    }

    /// The ship at rest: ṙ = b·τ_a behind the lag, Euler at 0.1 s.
    fn turn(m: &BowThrusterModel, error0: f32, seconds: u32) -> (f32, f32, f32) {
        let (mut psi, mut r, mut tau_a, mut peak) = (0.0f32, 0.0f32, 0.0f32, 0.0f32);
        let dt = 0.1;
        for _ in 0..seconds * 10 {
            let tau = m.order(error0 - psi, r, 0.0);
            tau_a += (tau - tau_a) * dt / m.time_constant_s;
            r += m.yaw_accel_radps2 * tau_a * dt;
            psi += r * dt;
            peak = peak.max(psi);
        }
        (psi, r, peak)
    }

    #[test]
    fn at_rest_it_turns_the_ship_onto_the_ordered_heading_without_a_large_overshoot() {
        let m = model();
        for deg in [10.0f32, 45.0, 90.0, 170.0] {
            let e0 = deg.to_radians();
            let (psi, r, peak) = turn(&m, e0, 1200);
            assert!(
                (psi - e0).abs() < 0.01 * e0 + 0.002,
                "{deg}°: ended at {psi}"
            );
            assert!(r.abs() < 1e-4, "{deg}°: still turning at {r} rad/s");
            assert!(peak - e0 < 0.1 * e0 + 0.01, "{deg}°: overshoot to {peak}");
        }
    }

    #[test]
    fn the_order_has_the_error_s_sign_is_bounded_and_fades_out_with_speed() {
        let m = model();
        assert!(m.order(0.5, 0.0, 0.0) > 0.0);
        assert!(m.order(-0.5, 0.0, 0.0) < 0.0);
        assert_eq!(m.order(3.0, -0.1, 0.0), 1.0);
        assert_eq!(m.order(-3.0, 0.1, 0.0), -1.0);
        let full = m.order(0.05, 0.0, 0.0);
        assert_eq!(m.order(0.05, 0.0, 1.0), full, "full weight below u_f/2");
        assert!((m.order(0.05, 0.0, 1.5) - 0.5 * full).abs() < 1e-6);
        assert_eq!(m.order(0.05, 0.0, 2.0), 0.0);
        assert_eq!(m.order(0.05, 0.0, -2.5), 0.0, "astern too");
        assert_eq!(m.weight(f32::NAN), 0.0);
        assert_eq!(m.weight(f32::INFINITY), 0.0);
        // Turning toward the order faster than the braking rate: the thruster checks the swing.
        assert!(m.order(0.01, 0.01, 0.0) < 0.0);
    }

    #[test]
    fn no_thruster_no_order() {
        let m = BowThrusterModel {
            yaw_accel_radps2: 0.0,
            ..model()
        };
        assert_eq!(m.order(1.0, 0.0, 0.0), 0.0);
        let nan = BowThrusterModel {
            yaw_accel_radps2: f32::NAN,
            ..model()
        };
        assert_eq!(nan.order(1.0, 0.0, 0.0), 0.0);
        for bad in [
            BowThrusterModel {
                time_constant_s: 0.0,
                ..model()
            },
            BowThrusterModel {
                fade_speed_mps: f32::NAN,
                ..model()
            },
        ] {
            assert_eq!(bad.order(1.0, 0.0, 0.0), 0.0, "{bad:?}");
        }
        // Non-finite inputs give no order, not full thrust one way.
        assert_eq!(model().order(f32::NAN, 0.0, 0.0), 0.0);
        assert_eq!(model().order(0.5, f32::NAN, 0.0), 0.0);
        assert_eq!(model().order(0.5, 0.0, f32::NAN), 0.0);
    }
}
