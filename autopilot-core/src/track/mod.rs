//! Track control (guidance law `Track`): follows the planned track of legs and arcs with the
//! set and drift of the current compensated, turns on a planned radius from a wheel-over
//! point, and berths by heading into the current; raises the track-control alarms.
//!
//! # One step
//!
//! ```text
//!  position ──► projection on the planned track (geometry): y_e, χ_p, s_go, κ ahead
//!  s_go     ──► along-track speed over ground u_a (stopping profile, position hold)
//!  y_e      ──► lateral speed over ground v_l (LOS, integral LOS)        ┐
//!  V_g,d = u_a·t_p + v_l·n_p  ── minus the estimated current ĉ ──► w_d  ┘ (velocity triangle)
//!  w_d      ──► ψ_d = direction of w_d (ahead) or of −w_d (sternway), u_w,d = ±|w_d|
//!  κ ahead  ──► rudder feed-forward δ_ff = U·κ(s + L_wo) / K(U)  (wheel-over lead L_wo)
//! ```
//!
//! The heading PD and the speed PI of `control` then act on ψ_d and on the speed **through the
//! water** u_w,d (and, for a ship with a bow thruster, the thruster on the heading at low speed,
//! `control::thruster`, D-TRK-22), with gains from the ship's Nomoto model scheduled with speed
//! ([`NomotoModel`]). Decisions D-TRK-01 … D-TRK-24 (docs/decisions/track.md) give the choices
//! and their sources.
//!
//! # Why one velocity law covers transit, approach and hold
//!
//! A single-screw ship without thrusters holds a position over ground only by heading into the
//! current with way through the water for the rudder (ferry glide). The velocity triangle gives
//! exactly that: as the stopping profile takes u_a to zero at the berth, V_g,d → 0 and
//! w_d → −ĉ, so the heading turns into the current and the shaft holds the ship at the current's
//! speed through the water. On the legs the same triangle is the crab-angle compensation of the
//! current. Past the berth, or short of it, the profile's sign makes the ship come back. In
//! calm water w_d → 0 and the rudder goes midships below the steering speed; set off the track
//! there (by the wind in slack water), the lateral correction alone would be too slow to steer,
//! so beyond the hold radius it is raised to the re-approach speed (D-TRK-19).

pub mod current;
pub mod geometry;

use nalgebra::Vector2;

use self::current::CurrentEstimator;
use self::geometry::PlannedTrack;
use crate::io::{AlarmFlags, Measurement, Mode, ValidFlags};
use crate::math;
use crate::route::Route;

/// Look-ahead distance Δ of the LOS law at transit speed, in ship lengths (D-TRK-03).
pub const LOOKAHEAD_TRANSIT_LPP: f32 = 2.0;
/// Look-ahead distance Δ at rest, in ship lengths (D-TRK-03).
pub const LOOKAHEAD_REST_LPP: f32 = 1.0;
/// Gain σ of the integral LOS term (Børhaug et al. 2008), − (D-TRK-03).
pub const ILOS_GAIN: f32 = 0.1;
/// Bound of the integral LOS correction σ·y_int as a fraction of Δ (tan 15°).
pub const ILOS_BOUND: f32 = 0.268;
/// Lowest lateral speed over ground the lateral law asks for per unit of atan(y_e/Δ), m/s
/// (D-TRK-06: PIANC berthing speeds of large ships are 0.1-0.3 m/s).
pub const LATERAL_SPEED_MIN_MPS: f32 = 0.2;
/// Steering needs |u_w| ≥ this fraction of the transit speed (D-TRK-07: rudder lift ∝ U², so
/// at 5 % of the service speed it has 0.25 % of its service value).
pub const STEERING_SPEED_FRACTION: f32 = 0.05;
/// Gain scheduling uses U ≥ this fraction of the Nomoto reference speed (D-TRK-05).
pub const SCHEDULE_SPEED_FRACTION: f32 = 0.1;
/// The position loops (along-track hold, lateral correction) are this many times slower than
/// the heading loop at the present speed: T_pos ≥ CASCADE_SEPARATION / ω_n = 2·T(U)
/// (D-TRK-06).
pub const CASCADE_SEPARATION: f32 = 4.0;
/// Closed-loop heading bandwidth ω_n·T (D-TRK-05).
pub const HEADING_BANDWIDTH_TIMES_T: f32 = 2.0;
/// Closed-loop heading damping ζ (D-TRK-05).
pub const HEADING_DAMPING: f32 = 0.9;
/// Early course-change indication this long before the wheel-over point, s (D-TRK-09).
pub const EARLY_WARNING_S: f32 = 60.0;
/// Time constant of the position hold near the berth, s (the berthing module's
/// `HOLD_TIME_CONSTANT_S`: four times the speed loop's closed-loop time constant).
pub const HOLD_TIME_CONSTANT_S: f32 = crate::berthing::HOLD_TIME_CONSTANT_S;
/// The rudder feed-forward is limited to this fraction of the rudder limit, so the PD keeps
/// authority (D-TRK-02).
pub const FEEDFORWARD_RUDDER_FRACTION: f32 = 2.0 / 3.0;
/// Course over ground is compared with the track only above this fraction of the transit
/// speed (below it COG is not defined well enough for an alarm).
pub const COURSE_ALARM_SPEED_FRACTION: f32 = 0.25;
/// Holding is reported within this many ship lengths of the berth at rest.
pub const HOLD_RADIUS_LPP: f32 = 0.25;
/// Lateral speed over ground of a re-approach one ship length or more off the track, as a
/// fraction of the transit speed (D-TRK-19; nearer the track it is scaled by y_e/Δ): the rudder
/// has (1/4)² = 6 % of its service lift there, and hard over the ships of D-TRK-17 turn at about
/// a tenth of a degree per second at that speed (B-573 0.11°/s at 1.5 m/s). A tenth of the
/// transit speed was measured and did not bring the ships back (D-TRK-19).
pub const REAPPROACH_SPEED_FRACTION: f32 = 0.25;
/// Largest sideslip through the water used in the course correction, rad (20°; beyond it
/// the ship is not under way in the sense of a course controller).
pub const MAX_SIDESLIP_RAD: f32 = 0.349_065_85;
/// Sternway is used only when the wanted water velocity lies within this angle of the stern,
/// rad (30°).
pub const STERNWAY_CONE_RAD: f32 = core::f32::consts::FRAC_PI_6;
/// Hysteresis of the ahead/astern choice around 90° between heading and water velocity, rad
/// (10°).
pub const STERNWAY_HYSTERESIS_RAD: f32 = 0.174_532_93;

/// First-order Nomoto model T·ṙ + r = K·δ of the ship at a reference speed, scheduled with
/// speed as K ∝ U/L, T ∝ L/U (Nomoto et al. 1957; Fossen 2021 §7.2): K·T is speed-invariant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NomotoModel {
    /// K at the reference speed, 1/s.
    pub k_per_s: f32,
    /// T at the reference speed, s.
    pub t_s: f32,
    /// Reference speed through the water, m/s.
    pub speed_mps: f32,
}

impl NomotoModel {
    /// (K, T) at speed `u_mps` (floored at [`SCHEDULE_SPEED_FRACTION`] of the reference).
    pub fn at(&self, u_mps: f32) -> (f32, f32) {
        let u = u_mps.abs().max(SCHEDULE_SPEED_FRACTION * self.speed_mps);
        let ratio = u / self.speed_mps;
        (self.k_per_s * ratio, self.t_s / ratio)
    }

    /// Heading PD gains (K_p, K_d) by pole placement at ω_n = 2/T, ζ = 0.9 (D-TRK-05):
    /// K_p = T·ω_n²/K = 4/(K·T) (speed-invariant), K_d = (2ζ·ω_n·T − 1)/K ∝ 1/U.
    pub fn pd_gains(&self, u_mps: f32) -> (f32, f32) {
        let (k, t) = self.at(u_mps);
        let wn = HEADING_BANDWIDTH_TIMES_T / t;
        (t * wn * wn / k, (2.0 * HEADING_DAMPING * wn * t - 1.0) / k)
    }

    /// Steady turning radius at rudder angle `rudder_rad` (> 0): R = U/(K(U)·δ), m, which is
    /// speed-invariant (D-TRK-02).
    pub fn turn_radius_m(&self, rudder_rad: f32) -> f32 {
        self.speed_mps / (self.k_per_s * rudder_rad)
    }
}

/// Parameters of track control (a view of `AutopilotParams`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackParams {
    /// L_pp, m.
    pub lpp_m: f32,
    /// Transit speed through the water, m/s.
    pub transit_speed_mps: f32,
    /// Distance along the track to the berth where the stopping profile starts, m.
    pub d_ref_m: f32,
    /// At-rest threshold over ground, m/s.
    pub rest_speed_mps: f32,
    /// Largest sternway through the water the plan uses, m/s.
    pub astern_speed_mps: f32,
    /// The ship's Nomoto model.
    pub nomoto: NomotoModel,
    /// Rudder limit, rad.
    pub rudder_limit_rad: f32,
    /// Steering-gear rate, rad/s.
    pub rudder_rate_radps: f32,
    /// Planned rudder of a default turn, rad.
    pub turn_rudder_rad: f32,
    /// Cross-track alarm limit, m.
    pub cross_track_limit_m: f32,
    /// Course-difference alarm limit, rad.
    pub course_limit_rad: f32,
    /// The bow thruster, if the ship has one (D-TRK-22).
    pub bow_thruster: Option<crate::control::thruster::BowThrusterModel>,
}

impl TrackParams {
    /// Stopping deceleration along the track a = u_t²/(2·D_ref), m/s².
    pub fn decel_mps2(&self) -> f32 {
        self.transit_speed_mps * self.transit_speed_mps / (2.0 * self.d_ref_m)
    }

    /// Speed through the water below which the rudder is midships, m/s.
    pub fn steering_speed_mps(&self) -> f32 {
        STEERING_SPEED_FRACTION * self.transit_speed_mps
    }

    /// Default radius of a planned turn: the steady radius at the planned rudder, m.
    pub fn default_turn_radius_m(&self) -> f32 {
        self.nomoto.turn_radius_m(self.turn_rudder_rad)
    }
}

/// How the rudder acts this step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Steering {
    /// Way ahead through the water: the heading loop with its normal sign.
    Ahead,
    /// Sternway through the water: the rudder force reverses, so does the loop.
    Astern,
    /// Too slow through the water for the rudder: midships.
    Midships,
}

/// What track control hands to the heading and speed loops for one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackOutput {
    /// Desired heading ψ_d, rad, wrapped.
    pub heading_desired_rad: f32,
    /// The desired heading jumped (ahead/astern change): no derivative this step.
    pub heading_jumped: bool,
    /// Rudder feed-forward δ_ff, rad (0 unless steering ahead).
    pub rudder_feedforward_rad: f32,
    /// How the rudder acts.
    pub steering: Steering,
    /// Heading PD gains (K_p, K_d) scheduled for this speed.
    pub heading_gains: (f32, f32),
    /// Desired speed through the water after the rate limit, m/s (negative astern).
    pub speed_water_desired_mps: f32,
    /// Its slope, m/s².
    pub accel_desired_mps2: f32,
    /// Speed through the water used by the speed loop, m/s.
    pub speed_water_mps: f32,
    /// Signed cross-track error from the planned track, m.
    pub cross_track_m: f32,
    /// Track course at the projection, rad.
    pub track_course_rad: f32,
    /// Path distance still to go to the berth, m.
    pub to_go_m: f32,
    /// Straight-line distance to the berth, m.
    pub distance_to_berth_m: f32,
    /// Index of the route leg the active element belongs to.
    pub active_leg: usize,
    /// The active element changed this step.
    pub switched: bool,
    /// Speed over ground, m/s.
    pub speed_ground_mps: f32,
    /// Alarms raised by track control (the autopilot adds the input ones).
    pub alarms: AlarmFlags,
    /// Bow-thruster order, fraction of full thrust (positive pushes the bow to starboard; 0
    /// without a thruster, D-TRK-22).
    pub bow_thruster_order: f32,
}

/// Track control state (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct TrackControl {
    track: PlannedTrack,
    active: usize,
    ilos_m: f32,
    current: CurrentEstimator,
    /// The rate-limited speed order of the last step, m/s; +∞ before the first. A bare f32, not
    /// an `Option<f32>`: four bytes more in `TrackControl` made the firmware keep another copy
    /// of it on the stack (+3.8 KB, over the RAM budget of D-CORE-01).
    speed_d_mps: f32,
    astern: bool,
    drift: DriftEstimator,
    reapproach: bool,
}

impl TrackControl {
    /// Track control on the planned track of `route` for `params`.
    pub fn new(route: &Route, params: &TrackParams) -> Self {
        Self {
            track: PlannedTrack::new(route, params.default_turn_radius_m()),
            active: 0,
            ilos_m: 0.0,
            current: CurrentEstimator::new(),
            speed_d_mps: f32::INFINITY,
            astern: false,
            drift: DriftEstimator::new(),
            reapproach: false,
        }
    }

    /// Back to the start of the track, estimates cleared.
    pub fn reset(&mut self) {
        self.active = 0;
        self.ilos_m = 0.0;
        self.current.reset();
        self.speed_d_mps = f32::INFINITY;
        self.astern = false;
        self.drift = DriftEstimator::new();
        self.reapproach = false;
    }

    /// The planned track.
    pub fn track(&self) -> &PlannedTrack {
        &self.track
    }

    /// The current estimate (north, east), m/s.
    pub fn current_mps(&self) -> (f32, f32) {
        self.current.current_mps()
    }

    /// One step with an accepted measurement `m` over `dt_s` (> 0).
    pub fn update(&mut self, p: &TrackParams, m: &Measurement, dt_s: f32) -> TrackOutput {
        let mut alarms = AlarmFlags::empty();
        let psi = m.heading_rad;
        let log_ok = m.valid.contains(ValidFlags::WATER_VELOCITY)
            && m.surge_water_mps.abs() <= 2.0 * p.transit_speed_mps + 10.0
            && m.sway_water_mps.abs() <= 2.0 * p.transit_speed_mps + 10.0;
        if log_ok {
            self.current.update(
                (m.surge_mps, m.sway_mps),
                (m.surge_water_mps, m.sway_water_mps),
                psi,
                dt_s,
            );
        } else {
            alarms |= AlarmFlags::SENSOR_FAILURE;
        }
        let (c_n, c_e) = self.current.current_mps();
        let c = Vector2::new(c_n, c_e);
        // Velocity through the water: the log, or over ground less the current estimate.
        let (u_w, v_w) = if log_ok {
            (m.surge_water_mps, m.sway_water_mps)
        } else {
            let (cx, cy) = self.current.body_mps(psi);
            (m.surge_mps - cx, m.sway_mps - cy)
        };
        let speed_ground = math::hypot(m.surge_mps, m.sway_mps);

        // --- projection on the planned track ---
        let before = self.active;
        let last = self.track.last_index();
        let mut proj = None;
        for _ in 0..4 {
            let Some(e) = self.track.element(self.active) else {
                break;
            };
            let pr = e.project(m.north_m, m.east_m);
            if pr.along_m >= e.length_m && self.active < last {
                self.active += 1;
                continue;
            }
            proj = Some((pr, *e));
            break;
        }
        let (pr, el) = match proj {
            Some(x) => x,
            None => match self.track.element(self.active) {
                Some(e) => (e.project(m.north_m, m.east_m), *e),
                None => return self.idle_output(m, u_w, speed_ground, alarms),
            },
        };
        let switched = self.active != before;
        let s_path = el.s0_m + pr.along_m;
        let to_go = self.track.length_m() - s_path;
        let berth = self
            .track
            .element(last)
            .map_or(Vector2::new(0.0, 0.0), |e| e.point_at(e.length_m));
        let distance_to_berth = math::hypot(berth.x - m.north_m, berth.y - m.east_m);
        let y_e = pr.cross_m;
        let chi_p = pr.course_rad;
        let lead_m = self.lead_m(p, u_w, speed_ground);
        let window_m = lead_m.max(1.0);
        let sm = self.track.smoothed(s_path, window_m, chi_p);
        let chi_ref = sm.course_rad;
        let t_p = Vector2::new(math::cos(chi_ref), math::sin(chi_ref));
        let n_p = Vector2::new(-t_p.y, t_p.x);

        // --- along-track speed over ground (stopping profile and position hold) ---
        let a = p.decel_mps2();
        let s_abs = to_go.abs();
        let hold_s = self.position_time_constant_s(p, u_w);
        let u_along_mag = p
            .transit_speed_mps
            .min(math::sqrt(2.0 * a * s_abs))
            .min(s_abs / hold_s);
        let u_along = if to_go >= 0.0 {
            u_along_mag
        } else {
            -u_along_mag.min(p.astern_speed_mps)
        };

        // --- lateral speed over ground (LOS with integral action) ---
        let frac = math::clamp(u_along.abs() / p.transit_speed_mps, 0.0, 1.0);
        let delta =
            p.lpp_m * (LOOKAHEAD_REST_LPP + (LOOKAHEAD_TRANSIT_LPP - LOOKAHEAD_REST_LPP) * frac);
        let steer_speed = p.steering_speed_mps();
        let y_tot = y_e + ILOS_GAIN * self.ilos_m;
        if y_e.abs() < delta && speed_ground > steer_speed {
            let rate = delta * speed_ground * y_e / (y_tot * y_tot + delta * delta);
            let bound = ILOS_BOUND * delta / ILOS_GAIN;
            self.ilos_m = math::clamp(self.ilos_m + rate * dt_s, -bound, bound);
        }
        let y_tot = y_e + ILOS_GAIN * self.ilos_m;
        let lat_ref = u_along.abs().max(LATERAL_SPEED_MIN_MPS.min(delta / hold_s));
        let v_lat = -math::clamp(y_tot / delta, -1.0, 1.0) * lat_ref;
        let mut v_ground_d = t_p * u_along + n_p * v_lat;

        // --- velocity triangle: the water velocity that makes good V_g,d ---
        let mut w = water_velocity(v_ground_d, c, p.transit_speed_mps);
        // Re-approach (D-TRK-19): set off the track beyond the hold radius with a wanted water
        // velocity too slow for the rudder (slack water, the wind setting the ship off), the
        // ship would lie with the rudder midships and drift. Come back at the re-approach
        // speed (in the LOS shape, scaled by y_e/Δ up to Δ), which steers, until within half
        // the hold radius (hysteresis), and let the stopping profile take the way off again.
        let enter = HOLD_RADIUS_LPP * p.lpp_m;
        let leave = if self.reapproach { 0.5 * enter } else { enter };
        self.reapproach = math::hypot(w.x, w.y) < steer_speed && y_e.abs() > leave;
        if self.reapproach {
            let v_re = REAPPROACH_SPEED_FRACTION * p.transit_speed_mps;
            let v_lat = -math::clamp(y_tot / delta, -1.0, 1.0) * lat_ref.max(v_re);
            v_ground_d = t_p * u_along + n_p * v_lat;
            w = water_velocity(v_ground_d, c, p.transit_speed_mps);
        }
        let w_speed = math::hypot(w.x, w.y);
        let c_speed = math::hypot(c.x, c.y);
        // At rest in a current a ship with a bow thruster is turned to stem it (D-TRK-22): the
        // heading at which the current cannot set it off.
        let stems = p.bow_thruster.is_some() && c_speed > p.rest_speed_mps;
        // Below the steering speed the triangle's direction carries no heading information
        // (calm water at rest): keep the track's course, ahead (D-TRK-07), or stem the current.
        let psi_w = if w_speed >= steer_speed {
            let min_ground = (2.0 * c_speed).max(COURSE_ALARM_SPEED_FRACTION * p.transit_speed_mps);
            crab_for_actual_speed(v_ground_d, c, math::hypot(u_w, v_w), min_ground)
                .unwrap_or(math::atan2(w.y, w.x))
        } else if stems {
            math::atan2(-c.y, -c.x)
        } else {
            chi_ref
        };
        // Sternway only for a small move straight astern (the water velocity wanted within
        // STERNWAY_CONE_RAD of the stern): a ship going astern is directionally unstable and its
        // rudder weak, so every larger change of direction is a turn ahead (D-TRK-07).
        let astern_off = math::wrap_pi(psi_w + core::f32::consts::PI - psi).abs();
        let was_astern = self.astern;
        self.astern = if w_speed > p.astern_speed_mps || w_speed < steer_speed {
            false
        } else if self.astern {
            astern_off < STERNWAY_CONE_RAD + STERNWAY_HYSTERESIS_RAD
        } else {
            astern_off < STERNWAY_CONE_RAD
        };
        // Sideslip through the water β_w = atan2(v_w, u_w): the water velocity points ψ + β_w,
        // so the heading that puts it along w_d is ψ_w − β_w (course control, D-TRK-04).
        let sideslip = if u_w > p.steering_speed_mps() {
            self.drift.update(v_w, m.yaw_rate_radps, dt_s);
            if let Some(t) = p.bow_thruster {
                // As fast as the thruster's heading loop, which turns the ship onto the
                // compensated heading at low speed (D-TRK-24).
                self.drift.update_leeway(
                    v_w,
                    m.yaw_rate_radps,
                    dt_s,
                    t.heading_time_constant_s(),
                    p.lpp_m,
                );
            }
            // In a steady turn the sway is ρ·r: the drift the planned yaw rate r_ref = U_g·κ̄
            // will bring, not the sway of the moment (that would feed the yaw back into the
            // heading order). Before the first turn has given ρ, the measured sway (D-TRK-13).
            let v_ref = match self.drift.sway_per_yaw_rate_m(p.lpp_m) {
                // The leeway is compensated where the bow thruster holds the heading (its
                // weight, D-TRK-24): a rudder without way cannot hold the heading that would
                // stem it, and the order would only swing.
                Some(rho) => match p.bow_thruster {
                    Some(t) => {
                        rho * speed_ground * sm.curvature_per_m
                            + t.weight(u_w) * self.drift.leeway_mps()
                    }
                    None => rho * speed_ground * sm.curvature_per_m,
                },
                None => v_w,
            };
            math::clamp(math::atan2(v_ref, u_w), -MAX_SIDESLIP_RAD, MAX_SIDESLIP_RAD)
        } else {
            0.0
        };
        let psi_d = if self.astern {
            math::wrap_pi(psi_w + core::f32::consts::PI)
        } else {
            math::wrap_pi(psi_w - sideslip)
        };
        // The speed order is w_d's component along the bow of the chosen heading (negative:
        // sternway), so a small w_d behind the ship backs it instead of driving it ahead.
        let u_w_target = w.x * math::cos(psi_d) + w.y * math::sin(psi_d);

        // --- steering and gains ---
        let steering = if u_w >= steer_speed {
            Steering::Ahead
        } else if u_w <= -steer_speed {
            Steering::Astern
        } else {
            Steering::Midships
        };
        let gains = p.nomoto.pd_gains(u_w);
        let (k_u, _) = p.nomoto.at(u_w);
        let ff_limit = FEEDFORWARD_RUDDER_FRACTION * p.rudder_limit_rad;
        let rudder_ff = if steering == Steering::Ahead && !self.astern {
            // δ_ff = (T·ṙ_ref + r_ref)/K with r_ref = U·κ̄ over the window W = U·T:
            // T·ṙ_ref = T·U²·(κ₊ − κ₋)/W = U·(κ₊ − κ₋). In a current the heading (the
            // direction of w = V_g − c) turns at U_g²·κ·(w·t)/|w|² while the ground track turns
            // at U_g·κ: the factor g below (1 in still water, D-TRK-04).
            let g = if w_speed > steer_speed {
                math::clamp(
                    speed_ground * (w.x * t_p.x + w.y * t_p.y) / (w_speed * w_speed),
                    0.0,
                    3.0,
                )
            } else {
                1.0
            };
            let r_terms = g
                * speed_ground
                * (sm.curvature_per_m + sm.curvature_ahead_per_m - sm.curvature_behind_per_m);
            math::clamp(r_terms / k_u, -ff_limit, ff_limit)
        } else {
            0.0
        };
        let kappa_ahead = sm.curvature_ahead_per_m;

        // --- bow thruster at low speed through the water (D-TRK-22) ---
        // It turns the ship to the heading the rudder is given; at rest in slack water it is
        // off (any heading holds there).
        let bow_thruster_order = match p.bow_thruster {
            Some(t) if w_speed >= steer_speed || stems => {
                t.order(math::wrap_pi(psi_d - psi), m.yaw_rate_radps, u_w)
            }
            _ => 0.0,
        };

        // --- speed order through the water, rate-limited at the stopping deceleration ---
        let previous = if self.speed_d_mps == f32::INFINITY {
            math::clamp(u_w, -p.astern_speed_mps, p.transit_speed_mps)
        } else {
            self.speed_d_mps
        };
        let max_change = a * dt_s;
        let speed_d = previous + math::clamp(u_w_target - previous, -max_change, max_change);
        self.speed_d_mps = speed_d;

        // --- alarms ---
        if y_e.abs() > p.cross_track_limit_m {
            alarms |= AlarmFlags::CROSS_TRACK;
        }
        if speed_ground > COURSE_ALARM_SPEED_FRACTION * p.transit_speed_mps {
            let cog = psi + math::atan2(m.sway_mps, m.surge_mps);
            if math::wrap_pi(cog - chi_p).abs() > p.course_limit_rad {
                alarms |= AlarmFlags::COURSE_DIFFERENCE;
            }
        }
        if steering == Steering::Midships
            && math::hypot(v_ground_d.x, v_ground_d.y) > p.rest_speed_mps
        {
            alarms |= AlarmFlags::LOW_SPEED;
        }
        if el.is_arc() || kappa_ahead != 0.0 {
            alarms |= AlarmFlags::COURSE_CHANGE;
        } else if let Some(s_arc) = self.track.next_arc_start_m(self.active) {
            let to_wheel_over = s_arc - 0.5 * lead_m - s_path;
            if to_wheel_over > 0.0 && to_wheel_over <= speed_ground * EARLY_WARNING_S {
                alarms |= AlarmFlags::EARLY_COURSE_CHANGE;
            }
        }

        TrackOutput {
            heading_desired_rad: psi_d,
            heading_jumped: was_astern != self.astern,
            rudder_feedforward_rad: rudder_ff,
            steering,
            heading_gains: gains,
            speed_water_desired_mps: speed_d,
            accel_desired_mps2: (speed_d - previous) / dt_s,
            speed_water_mps: u_w,
            cross_track_m: y_e,
            track_course_rad: chi_p,
            to_go_m: to_go,
            distance_to_berth_m: distance_to_berth,
            active_leg: el.leg,
            switched,
            speed_ground_mps: speed_ground,
            alarms,
            bow_thruster_order,
        }
    }

    /// Time constant of the position hold at speed through the water `u_w`, s: at least
    /// [`HOLD_TIME_CONSTANT_S`] (the speed loop's separation) and [`CASCADE_SEPARATION`] times
    /// the heading loop's 1/ω_n = T(U)/2, so the position loop never outruns the steering at low
    /// speed, where the Nomoto time constant grows as 1/U (D-TRK-06).
    fn position_time_constant_s(&self, p: &TrackParams, u_w: f32) -> f32 {
        let (_, t_u) = p.nomoto.at(u_w);
        HOLD_TIME_CONSTANT_S.max(CASCADE_SEPARATION * t_u / HEADING_BANDWIDTH_TIMES_T)
    }

    /// The wheel-over window W = U·(T(U) + δ_turn/(2·rate)), m (D-TRK-03): one Nomoto time
    /// constant of travel plus half the rudder's travel time to the planned turn rudder.
    fn lead_m(&self, p: &TrackParams, u_w: f32, speed_ground: f32) -> f32 {
        let (_, t_u) = p.nomoto.at(u_w);
        speed_ground * (t_u + p.turn_rudder_rad / (2.0 * p.rudder_rate_radps.max(1e-3)))
    }

    fn idle_output(&self, m: &Measurement, u_w: f32, v: f32, alarms: AlarmFlags) -> TrackOutput {
        TrackOutput {
            heading_desired_rad: m.heading_rad,
            heading_jumped: true,
            rudder_feedforward_rad: 0.0,
            steering: Steering::Midships,
            heading_gains: (0.0, 0.0),
            speed_water_desired_mps: 0.0,
            accel_desired_mps2: 0.0,
            speed_water_mps: u_w,
            cross_track_m: 0.0,
            track_course_rad: m.heading_rad,
            to_go_m: 0.0,
            distance_to_berth_m: 0.0,
            active_leg: 0,
            switched: false,
            speed_ground_mps: v,
            alarms,
            bow_thruster_order: 0.0,
        }
    }

    /// The mode label of a step (reporting only; the law above does not depend on it).
    pub fn mode(p: &TrackParams, out: &TrackOutput, shaft_order_rps: f32) -> Mode {
        if out.distance_to_berth_m <= HOLD_RADIUS_LPP * p.lpp_m
            && out.speed_ground_mps < 2.0 * p.rest_speed_mps
        {
            Mode::Holding
        } else if out.speed_water_desired_mps < 0.0 {
            Mode::Astern
        } else if shaft_order_rps < 0.0 && out.speed_water_mps > 0.0 {
            Mode::Braking
        } else if out.to_go_m <= p.d_ref_m {
            Mode::Approach
        } else {
            Mode::Transit
        }
    }
}

/// On-board estimate of the ship's sway per unit yaw rate through the water, ρ = v_w/r, m
/// (−ρ is the pivot point's distance forward of the reference point: in a steady turn the hull
/// moves along the arc at the pivot point, so the drift angle is β = atan(ρ·r/u)).
/// Least squares over every turn flown so far (D-TRK-13).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriftEstimator {
    s_vr: f32,
    s_rr: f32,
    leeway_mps: f32,
}

/// Yaw rate below which a sample carries no drift information, rad/s (0.1°/s).
pub const DRIFT_MIN_YAW_RATE_RADPS: f32 = 0.001_745_329;
/// Σr²·Δt needed before ρ is used, rad²/s: a minute of turning at 0.5°/s (a course change of
/// 30°, the smallest planned turn worth the name), D-TRK-13.
pub const DRIFT_MIN_INFORMATION: f32 = 60.0 * 0.008_726_646 * 0.008_726_646;

impl DriftEstimator {
    /// No turn flown yet.
    pub const fn new() -> Self {
        Self {
            s_vr: 0.0,
            s_rr: 0.0,
            leeway_mps: 0.0,
        }
    }

    /// The sway through the water the yaw rate does not explain, low-passed: the leeway (the
    /// wind's), m/s (D-TRK-24).
    pub fn leeway_mps(&self) -> f32 {
        self.leeway_mps
    }

    /// One sample of sway through the water `v_mps` and yaw rate `r_radps` over `dt_s`.
    pub fn update(&mut self, v_mps: f32, r_radps: f32, dt_s: f32) {
        if r_radps.abs() >= DRIFT_MIN_YAW_RATE_RADPS && v_mps.is_finite() && r_radps.is_finite() {
            self.s_vr += v_mps * r_radps * dt_s;
            self.s_rr += r_radps * r_radps * dt_s;
        }
    }

    /// One sample of the leeway: the sway through the water `v_mps` that the yaw rate
    /// `r_radps` does not explain (v − ρ·r, ρ bounded to ±`lpp_m`), low-passed with time
    /// constant `time_constant_s`; taken only while the ship is not turning (|r| below
    /// [`DRIFT_MIN_YAW_RATE_RADPS`]: a thruster turning the ship at rest sways it about another
    /// pivot than the rudder does, which ρ does not describe), and not before ρ is known
    /// (D-TRK-24).
    pub fn update_leeway(
        &mut self,
        v_mps: f32,
        r_radps: f32,
        dt_s: f32,
        time_constant_s: f32,
        lpp_m: f32,
    ) {
        if let Some(rho) = self.sway_per_yaw_rate_m(lpp_m)
            && v_mps.is_finite()
            && r_radps.abs() < DRIFT_MIN_YAW_RATE_RADPS
            && time_constant_s > 0.0
        {
            let residual = v_mps - rho * r_radps;
            let k = math::clamp(dt_s / time_constant_s, 0.0, 1.0);
            self.leeway_mps += (residual - self.leeway_mps) * k;
        }
    }

    /// ρ = Σv·r/Σr², m, bounded to ±L; `None` until [`DRIFT_MIN_INFORMATION`] of turning has
    /// been seen.
    pub fn sway_per_yaw_rate_m(&self, lpp_m: f32) -> Option<f32> {
        (self.s_rr >= DRIFT_MIN_INFORMATION)
            .then(|| math::clamp(self.s_vr / self.s_rr, -lpp_m, lpp_m))
    }
}

impl Default for DriftEstimator {
    fn default() -> Self {
        Self::new()
    }
}

/// The heading of the water velocity that makes good the direction of `v_ground` at the speed
/// through the water the ship has now, `speed_water_mps` (the crab angle of the velocity
/// triangle, ψ = χ − asin(c⊥/U_w), D-TRK-04). It keeps the ground track on the intended
/// direction while the speed loop still lags its order (during a stop). `None` where it does
/// not apply: no direction to make good, too slow, a cross current the ship cannot stem, or a
/// current so strong along the track that the ship would move backwards over ground.
pub fn crab_for_actual_speed(
    v_ground: Vector2<f32>,
    c: Vector2<f32>,
    speed_water_mps: f32,
    min_speed_mps: f32,
) -> Option<f32> {
    let g = math::hypot(v_ground.x, v_ground.y);
    if g < min_speed_mps || speed_water_mps < min_speed_mps {
        return None;
    }
    let e = v_ground / g;
    let n = Vector2::new(-e.y, e.x);
    let c_par = c.dot(&e);
    let c_perp = c.dot(&n);
    if c_perp.abs() >= speed_water_mps {
        return None;
    }
    let s = c_perp / speed_water_mps;
    let cos_crab = math::sqrt(1.0 - s * s);
    if speed_water_mps * cos_crab + c_par <= 0.0 {
        return None;
    }
    let chi = math::atan2(e.y, e.x);
    Some(math::wrap_pi(chi - math::atan2(s, cos_crab)))
}

/// The water velocity w (NED, m/s) that makes good the ground velocity `v_ground` in the
/// current `c`, with |w| ≤ `max_mps` (D-TRK-04). Where |V_g − c| is out of reach, the ship keeps
/// the direction of V_g at the largest ground speed the triangle allows with |w| = max; where
/// even that is impossible (a cross current stronger than the ship), it stems the current.
pub fn water_velocity(v_ground: Vector2<f32>, c: Vector2<f32>, max_mps: f32) -> Vector2<f32> {
    let w = v_ground - c;
    let w_norm = math::hypot(w.x, w.y);
    if w_norm <= max_mps {
        return w;
    }
    let g = math::hypot(v_ground.x, v_ground.y);
    if g > 0.0 {
        let e = v_ground / g;
        let n = Vector2::new(-e.y, e.x);
        let c_par = c.dot(&e);
        let c_perp = c.dot(&n);
        if c_perp.abs() < max_mps {
            let along = c_par + math::sqrt(max_mps * max_mps - c_perp * c_perp);
            if along > 0.0 {
                return e * along.min(g) - c;
            }
        }
    }
    w * (max_mps / w_norm)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::route::Waypoint;

    #[test]
    fn nomoto_scheduling_keeps_kp_and_scales_kd_with_speed() {
        let nm = NomotoModel {
            k_per_s: 0.0562,
            t_s: 40.8,
            speed_mps: 6.4,
        };
        let (kp, kd) = nm.pd_gains(6.4);
        // K_p = 4/(K T) = 1.744, K_d = (4·0.9 − 1)/K = 46.26 s.
        assert!((kp - 1.744).abs() < 0.01, "{kp}");
        assert!((kd - 46.26).abs() < 0.1, "{kd}");
        let (kp2, kd2) = nm.pd_gains(3.2);
        assert!((kp2 - kp).abs() < 1e-4);
        assert!((kd2 - 2.0 * kd).abs() < 0.1);
        // Floor: below a tenth of the reference speed the gains stop growing.
        assert_eq!(nm.pd_gains(0.1), nm.pd_gains(0.64));
        // R = U/(K δ) at 10°: 6.4/(0.0562·0.1745) = 652 m.
        assert!((nm.turn_radius_m(0.174_533) - 652.5).abs() < 1.0);
    }

    #[test]
    fn the_drift_estimate_is_the_sway_per_yaw_rate_of_the_turns_flown() {
        let mut d = DriftEstimator::new();
        // Straight running carries no information; neither does a turn shorter than a minute
        // at 0.5°/s.
        for _ in 0..100 {
            d.update(0.3, 0.0, 1.0);
        }
        assert_eq!(d.sway_per_yaw_rate_m(172.0), None);
        let r = 0.0087;
        for _ in 0..30 {
            d.update(-55.0 * r, r, 1.0);
        }
        assert_eq!(d.sway_per_yaw_rate_m(172.0), None);
        // A port turn gives the same ratio (the pivot point does not depend on the side).
        for _ in 0..60 {
            d.update(55.0 * r, -r, 1.0);
        }
        let rho = d.sway_per_yaw_rate_m(172.0).unwrap();
        assert!((rho + 55.0).abs() < 1e-3, "{rho}");
        // Bounded to ±L_pp.
        let mut e = DriftEstimator::new();
        for _ in 0..100 {
            e.update(-5.0, r, 1.0);
        }
        assert_eq!(e.sway_per_yaw_rate_m(172.0), Some(-172.0));
    }

    #[test]
    fn the_leeway_is_the_sway_the_yaw_rate_does_not_explain() {
        let mut d = DriftEstimator::new();
        let r = 0.0087;
        // Before ρ is known there is no leeway estimate.
        d.update_leeway(0.3, 0.0, 1.0, 50.0, 172.0);
        assert_eq!(d.leeway_mps(), 0.0);
        for _ in 0..90 {
            d.update(-55.0 * r, r, 1.0);
        }
        // Straight running with a steady sway of 0.2 m/s: after five time constants within 1 %.
        for _ in 0..250 {
            d.update_leeway(0.2, 0.0, 1.0, 50.0, 172.0);
        }
        assert!((d.leeway_mps() - 0.2).abs() < 0.002, "{}", d.leeway_mps());
        // A slow swing (0.06°/s) with the sway it explains plus 0.05 m/s of leeway.
        let slow = 0.001;
        for _ in 0..500 {
            d.update_leeway(-55.0 * slow + 0.05, slow, 1.0, 50.0, 172.0);
        }
        assert!((d.leeway_mps() - 0.05).abs() < 0.001, "{}", d.leeway_mps());
        // While turning (0.5°/s), non-finite samples and a non-positive time constant: nothing.
        let before = d.leeway_mps();
        d.update_leeway(-55.0 * r + 0.3, r, 1.0, 50.0, 172.0);
        d.update_leeway(f32::NAN, 0.0, 1.0, 50.0, 172.0);
        d.update_leeway(0.2, f32::INFINITY, 1.0, 50.0, 172.0);
        d.update_leeway(0.2, 0.0, 1.0, 0.0, 172.0);
        assert_eq!(d.leeway_mps(), before);
    }

    /// A ship at rest at the berth stemming a current of 0.7 m/s toward north (heading south,
    /// 0.7 m/s ahead through the water), set sideways through the water by `leeway_mps` (the
    /// wind), after 400 s: the heading order.
    fn heading_order_at_the_berth_with_leeway(thruster: bool, leeway_mps: f32) -> f32 {
        let (mut tc, mut p, mut m) = at_rest_off_the_final_leg(0.0);
        if thruster {
            p.bow_thruster = Some(crate::control::thruster::BowThrusterModel {
                yaw_accel_radps2: 1.1e-4,
                time_constant_s: 10.0,
                fade_speed_mps: 2.0,
            });
        }
        // ρ from a turn flown earlier.
        let r = 0.0087;
        for _ in 0..90 {
            tc.drift.update(-55.0 * r, r, 1.0);
        }
        m.surge_water_mps = 0.7;
        m.sway_water_mps = leeway_mps;
        m.surge_mps = 0.0;
        m.sway_mps = leeway_mps;
        let mut out = tc.update(&p, &m, 1.0);
        for _ in 0..400 {
            out = tc.update(&p, &m, 1.0);
        }
        out.heading_desired_rad
    }

    #[test]
    fn with_a_bow_thruster_the_heading_order_compensates_the_leeway_at_low_speed() {
        // The thruster's weight is 1 at 0.7 m/s (fade speed 2 m/s): the order turns the bow by
        // atan(0.1/0.7) = 8.1° so that the water velocity points where the triangle wants it.
        let still = heading_order_at_the_berth_with_leeway(true, 0.0);
        let set = heading_order_at_the_berth_with_leeway(true, 0.1);
        let shift = math::wrap_pi(set - still);
        let expected = -math::atan2(0.1, 0.7);
        assert!(
            (shift - expected).abs() < 0.01,
            "{shift} against {expected}"
        );
        // Without a thruster the rudder cannot hold that heading at rest: no compensation.
        let plain_still = heading_order_at_the_berth_with_leeway(false, 0.0);
        let plain_set = heading_order_at_the_berth_with_leeway(false, 0.1);
        assert!(math::wrap_pi(plain_set - plain_still).abs() < 1e-6);
    }

    /// A ship at rest in slack water, set 100 m off the final leg (0.58 L of the B-573's
    /// defaults, beyond the hold radius), sits level with the berth.
    fn at_rest_off_the_final_leg(east_m: f32) -> (TrackControl, TrackParams, Measurement) {
        let params = crate::params::AutopilotParams::default();
        let p = params.track_params();
        let wp = |north_m, east_m| Waypoint {
            north_m,
            east_m,
            turn_radius_m: 0.0,
        };
        let route = Route::new(&[wp(3000.0, 0.0), wp(0.0, 0.0)]).unwrap();
        let tc = TrackControl::new(&route, &p);
        let m = Measurement {
            time_us: 0,
            north_m: 0.0,
            east_m,
            heading_rad: core::f32::consts::PI,
            surge_mps: 0.0,
            sway_mps: 0.0,
            yaw_rate_radps: 0.0,
            rudder_rad: 0.0,
            shaft_rps: 0.0,
            valid: ValidFlags::all(),
            surge_water_mps: 0.0,
            sway_water_mps: 0.0,
        };
        (tc, p, m)
    }

    #[test]
    fn set_off_the_track_in_slack_water_the_ship_re_approaches_with_steerage() {
        // 100 m east of a southbound final leg: the track is to the west (starboard, the
        // ship heading south). The plain lateral law would ask for 0.2 m/s, below the
        // steering speed, and leave the rudder midships; the re-approach asks for the
        // re-approach speed toward the track (D-TRK-19).
        let (mut tc, p, m) = at_rest_off_the_final_leg(100.0);
        let out = tc.update(&p, &m, 1.0);
        let v_re = REAPPROACH_SPEED_FRACTION * p.transit_speed_mps;
        assert!(v_re > 2.0 * p.steering_speed_mps());
        // The heading order points at the track (west, −90°) within the along-track share.
        let west = -core::f32::consts::FRAC_PI_2;
        assert!(
            math::wrap_pi(out.heading_desired_rad - west).abs() < 0.35,
            "ψ_d = {}°",
            out.heading_desired_rad.to_degrees()
        );
        // The speed order starts its ramp ahead (rate-limited from rest at the stopping
        // deceleration); a few minutes later it has reached the re-approach speed.
        assert!(out.speed_water_desired_mps > 0.0);
        let mut last = out;
        for _ in 0..300 {
            last = tc.update(&p, &m, 1.0);
        }
        // The LOS shape scales it by y_e/Δ (Δ = 1 L at rest): 100/172 of v_re, 0.93 m/s.
        let expected = v_re * (100.0 / (LOOKAHEAD_REST_LPP * p.lpp_m)).min(1.0);
        assert!(expected > 2.0 * p.steering_speed_mps());
        assert!(
            (last.speed_water_desired_mps - expected).abs() < 0.05 * expected,
            "{} against {expected}",
            last.speed_water_desired_mps
        );
        // Hysteresis: once re-approaching, the ship keeps coming inside the hold radius (at 0.9
        // of it the LOS-shaped request, v_re·y_e/Δ, still steers; from Δ·u_steer/v_re = 0.2 L
        // inward it no longer does, and the heading order falls back to the track's course).
        let r_hold = HOLD_RADIUS_LPP * p.lpp_m;
        let inside = Measurement {
            east_m: 0.9 * r_hold,
            ..m
        };
        let mut out = tc.update(&p, &inside, 1.0);
        for _ in 0..100 {
            out = tc.update(&p, &inside, 1.0);
        }
        let west = -core::f32::consts::FRAC_PI_2;
        assert!(
            math::wrap_pi(out.heading_desired_rad - west).abs() < 0.35,
            "still coming back at 0.9 of the hold radius: ψ_d = {}°",
            out.heading_desired_rad.to_degrees()
        );
        let nearly = Measurement {
            east_m: 0.4 * r_hold,
            ..m
        };
        let out = tc.update(&p, &nearly, 1.0);
        assert!(
            math::wrap_pi(out.heading_desired_rad - core::f32::consts::PI).abs() < 1e-3,
            "back on the track's course within half the hold radius: {}°",
            out.heading_desired_rad.to_degrees()
        );
        // Within the hold radius the ordinary hold stays: no re-approach.
        let (mut tc, p, m) = at_rest_off_the_final_leg(0.5 * HOLD_RADIUS_LPP * p.lpp_m);
        for _ in 0..300 {
            last = tc.update(&p, &m, 1.0);
        }
        assert!(
            last.speed_water_desired_mps < p.steering_speed_mps(),
            "{last:?}"
        );
    }

    #[test]
    fn the_velocity_triangle_crabs_into_a_cross_current() {
        // Make good 5 m/s north in a 1 m/s current toward east: steer west of north by
        // asin(1/5.1) — here |w| = √(25 + 1) = 5.10 < 6.4, so w = (5, −1).
        let w = water_velocity(Vector2::new(5.0, 0.0), Vector2::new(0.0, 1.0), 6.4);
        assert!((w - Vector2::new(5.0, -1.0)).norm() < 1e-5);
        // Out of reach: 8 m/s north asked, 6.4 m/s available: keep north, crab asin(1/6.4).
        let w = water_velocity(Vector2::new(8.0, 0.0), Vector2::new(0.0, 1.0), 6.4);
        assert!((math::hypot(w.x, w.y) - 6.4).abs() < 1e-3);
        let g = w + Vector2::new(0.0, 1.0);
        assert!(g.y.abs() < 1e-4 && g.x > 6.0, "{g:?}");
        // At rest over ground: stem the current.
        let w = water_velocity(Vector2::new(0.0, 0.0), Vector2::new(-1.0, 0.0), 6.4);
        assert!((w - Vector2::new(1.0, 0.0)).norm() < 1e-6);
    }
}
