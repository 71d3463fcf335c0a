//! The planned track: the route's legs joined by circular arcs of a planned radius, tangent to
//! both legs at every interior waypoint (IMO MSC.74(69) Annex 2 §5.1.8: turns on a preset
//! radius; decision D-TRK-02).
//!
//! # Geometry of one turn
//!
//! ```text
//!            W_k                    Δχ = wrap(χ_out − χ_in)   (positive: starboard turn)
//!   ───A─────●                      T  = R·tan(|Δχ|/2)         (tangent length)
//!       ╲    │                      A  = W_k − T·t_in,   B = W_k + T·t_out
//!        ╲   B                      C  = A + sign(Δχ)·R·n_in   (n: starboard normal)
//!         C  │                      arc length R·|Δχ|, curvature κ = sign(Δχ)/R
//! ```
//!
//! The track is the sequence line₀, arc₁, line₁, …, arc_{n−2}, line_{n−2}: it ends at the berth
//! with the final leg's direction. Every element is stored with its start point, course, length
//! and path distance from the start ([`Element`]); projecting a position onto an element gives
//! the along-track distance, the signed cross-track error (positive to starboard of the track,
//! ARCHITECTURE.md) and the track course there.

use nalgebra::Vector2;

use crate::math;
use crate::route::{MIN_TURN_RAD, ROUTE_CAPACITY, Route, max_turn_radius_m, turn_at};

/// Most elements a track can have: a line per leg and an arc per interior waypoint.
pub const MAX_ELEMENTS: usize = 2 * ROUTE_CAPACITY - 3;

/// One straight line or circular arc of the planned track.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Element {
    /// Start point (north, east), m.
    pub start: Vector2<f32>,
    /// Track course at the start, rad.
    pub course_rad: f32,
    /// Unit vector of the start course (north, east).
    pub unit: Vector2<f32>,
    /// Length along the track, m (≥ 0).
    pub length_m: f32,
    /// Path distance of the start from the track's start, m.
    pub s0_m: f32,
    /// Curvature, 1/m: 0 on a line, sign(Δχ)/R on an arc (positive turning to starboard).
    pub curvature_per_m: f32,
    /// Centre of the arc (north, east), m; the start point on a line.
    pub center: Vector2<f32>,
    /// Route leg the element belongs to (an arc belongs to the leg it turns onto).
    pub leg: usize,
}

/// Where a position lies relative to one element.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    /// Along-track distance from the element's start, m (may be < 0 or > length).
    pub along_m: f32,
    /// Signed cross-track error, m, positive to starboard of the track.
    pub cross_m: f32,
    /// Track course at the projection (clamped to the element), rad.
    pub course_rad: f32,
}

fn starboard_normal(unit: Vector2<f32>) -> Vector2<f32> {
    Vector2::new(-unit.y, unit.x)
}

/// Unit vector from `a` to `b` (north if they coincide).
fn unit_between(a: Vector2<f32>, b: Vector2<f32>) -> Vector2<f32> {
    let d = b - a;
    let len = math::hypot(d.x, d.y);
    if len > 0.0 {
        d / len
    } else {
        Vector2::new(1.0, 0.0)
    }
}

impl Element {
    /// The straight part of a leg from `start` to `end`, both on the leg, in the leg's direction
    /// `unit`. Its length is the distance along the leg, at least 0: where the arcs on both
    /// sides of a leg share it (each tangent length half the leg) the line has no length, and
    /// f32 rounding may put `end` a little before `start`; a direction taken from the two points
    /// would then be reversed (or undefined), and a ship on it would never be handed on.
    fn line(
        start: Vector2<f32>,
        end: Vector2<f32>,
        unit: Vector2<f32>,
        s0_m: f32,
        leg: usize,
    ) -> Self {
        let length_m = (end - start).dot(&unit).max(0.0);
        Self {
            start,
            course_rad: math::atan2(unit.y, unit.x),
            unit,
            length_m,
            s0_m,
            curvature_per_m: 0.0,
            center: start,
            leg,
        }
    }

    /// True on an arc.
    pub fn is_arc(&self) -> bool {
        self.curvature_per_m != 0.0
    }

    /// Projects the point (`north_m`, `east_m`) onto this element.
    pub fn project(&self, north_m: f32, east_m: f32) -> Projection {
        let p = Vector2::new(north_m, east_m);
        if !self.is_arc() {
            let d = p - self.start;
            return Projection {
                along_m: d.dot(&self.unit),
                cross_m: d.dot(&starboard_normal(self.unit)),
                course_rad: self.course_rad,
            };
        }
        let sign = if self.curvature_per_m > 0.0 {
            1.0
        } else {
            -1.0
        };
        let radius = 1.0 / self.curvature_per_m.abs();
        let r0 = self.start - self.center;
        let r = p - self.center;
        let rho = math::hypot(r.x, r.y);
        // Signed angle from the start radius to the ship's radius, positive in the turn's sense
        // (both the heading and the radius angle atan2(E, N) grow in a starboard turn).
        let phi = math::wrap_pi(math::atan2(r.y, r.x) - math::atan2(r0.y, r0.x));
        let theta = sign * phi;
        let sweep = self.length_m / radius;
        Projection {
            along_m: radius * theta,
            cross_m: sign * (radius - rho),
            course_rad: math::wrap_pi(self.course_rad + sign * math::clamp(theta, 0.0, sweep)),
        }
    }

    /// The point at along-track distance `along_m` from the start (clamped to the element).
    pub fn point_at(&self, along_m: f32) -> Vector2<f32> {
        let s = math::clamp(along_m, 0.0, self.length_m);
        if !self.is_arc() {
            return self.start + self.unit * s;
        }
        let sign = if self.curvature_per_m > 0.0 {
            1.0
        } else {
            -1.0
        };
        let radius = 1.0 / self.curvature_per_m.abs();
        let r0 = self.start - self.center;
        let a = math::atan2(r0.y, r0.x) + sign * s / radius;
        self.center + Vector2::new(math::cos(a), math::sin(a)) * radius
    }
}

/// The track averaged over a window ([`PlannedTrack::smoothed`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Smoothed {
    /// Mean course, rad, wrapped.
    pub course_rad: f32,
    /// Mean curvature κ̄, 1/m.
    pub curvature_per_m: f32,
    /// Curvature at the window's front end, 1/m.
    pub curvature_ahead_per_m: f32,
    /// Curvature at the window's rear end, 1/m.
    pub curvature_behind_per_m: f32,
}

/// The planned track of a route (module docs), fixed capacity, no allocation.
#[derive(Clone, Debug, PartialEq)]
pub struct PlannedTrack {
    elements: heapless::Vec<Element, MAX_ELEMENTS>,
    length_m: f32,
}

/// Radius of the turn at interior waypoint `k`: the waypoint's own, or `default_radius_m`
/// limited to what fits ([`max_turn_radius_m`]). 0 where the course does not change.
pub fn turn_radius_m(route: &Route, k: usize, default_radius_m: f32) -> f32 {
    let wps = route.waypoints();
    let (Some(wp), Some(max)) = (wps.get(k), max_turn_radius_m(wps, k)) else {
        return 0.0;
    };
    if !max.is_finite() {
        return 0.0;
    }
    if wp.turn_radius_m > 0.0 {
        wp.turn_radius_m.min(max)
    } else {
        default_radius_m.min(max)
    }
}

impl PlannedTrack {
    /// The track of `route` with arcs of the waypoints' radii, or `default_radius_m` (> 0)
    /// where a waypoint gives none.
    pub fn new(route: &Route, default_radius_m: f32) -> Self {
        let wps = route.waypoints();
        let n = wps.len();
        let mut elements: heapless::Vec<Element, MAX_ELEMENTS> = heapless::Vec::new();
        let mut s = 0.0f32;
        let mut line_start = wps.first().map_or(Vector2::new(0.0, 0.0), |w| {
            Vector2::new(w.north_m, w.east_m)
        });
        for k in 1..n {
            let (Some(w), Some(w_prev)) = (wps.get(k), wps.get(k - 1)) else {
                break;
            };
            let wk = Vector2::new(w.north_m, w.east_m);
            let unit_in = unit_between(Vector2::new(w_prev.north_m, w_prev.east_m), wk);
            let radius = turn_radius_m(route, k, default_radius_m);
            let turn = turn_at(wps, k).map_or(0.0, |t| t.0);
            if k + 1 < n && radius > 0.0 && turn.abs() >= MIN_TURN_RAD {
                let half = 0.5 * turn.abs();
                let tangent = radius * math::sin(half) / math::cos(half);
                let a = wk - unit_in * tangent;
                let line = Element::line(line_start, a, unit_in, s, k - 1);
                s += line.length_m;
                let _ = elements.push(line);
                let sign = if turn > 0.0 { 1.0 } else { -1.0 };
                let arc = Element {
                    start: a,
                    course_rad: math::atan2(unit_in.y, unit_in.x),
                    unit: unit_in,
                    length_m: radius * turn.abs(),
                    s0_m: s,
                    curvature_per_m: sign / radius,
                    center: a + starboard_normal(unit_in) * (sign * radius),
                    leg: k,
                };
                s += arc.length_m;
                let _ = elements.push(arc);
                let unit_out = wps.get(k + 1).map_or(unit_in, |b| {
                    unit_between(wk, Vector2::new(b.north_m, b.east_m))
                });
                line_start = wk + unit_out * tangent;
            } else if k + 1 < n {
                let line = Element::line(line_start, wk, unit_in, s, k - 1);
                s += line.length_m;
                let _ = elements.push(line);
                line_start = wk;
            } else {
                let line = Element::line(line_start, wk, unit_in, s, k - 1);
                s += line.length_m;
                let _ = elements.push(line);
            }
        }
        Self {
            elements,
            length_m: s,
        }
    }

    /// The elements in order.
    pub fn elements(&self) -> &[Element] {
        &self.elements
    }

    /// Total length from the start to the berth, m.
    pub fn length_m(&self) -> f32 {
        self.length_m
    }

    /// Element `i`, if any.
    pub fn element(&self, i: usize) -> Option<&Element> {
        self.elements.get(i)
    }

    /// Index of the last element (the final line to the berth).
    pub fn last_index(&self) -> usize {
        self.elements.len().saturating_sub(1)
    }

    /// Curvature of the track at path distance `s_m` (0 outside), 1/m, searching from element
    /// `from` on.
    pub fn curvature_at(&self, from: usize, s_m: f32) -> f32 {
        for e in self.elements.iter().skip(from) {
            if s_m < e.s0_m {
                return 0.0;
            }
            if s_m < e.s0_m + e.length_m {
                return e.curvature_per_m;
            }
        }
        0.0
    }

    /// Course of the track at path distance `s_m` (the first course before the start, the
    /// last after the end), rad, unwrapped relative to `reference_rad`: the result lies within π
    /// of it.
    fn course_near(&self, s_m: f32, reference_rad: f32) -> f32 {
        let mut course = self.elements.first().map_or(0.0, |e| e.course_rad);
        for e in &self.elements {
            if s_m < e.s0_m {
                break;
            }
            let along = math::clamp(s_m - e.s0_m, 0.0, e.length_m);
            course = e.course_rad + e.curvature_per_m * along;
        }
        reference_rad + math::wrap_pi(course - reference_rad)
    }

    /// The track smoothed over a window of length `window_m` (> 0) centred at path distance
    /// `s_m` (D-TRK-03): the mean course (within π of `reference_rad`), the mean curvature, and
    /// the curvatures at the window's two ends. A ship that turns with the yaw rate U·κ̄ and
    /// its derivative follows this smoothed track: the window is the ship's wheel-over lead.
    pub fn smoothed(&self, s_m: f32, window_m: f32, reference_rad: f32) -> Smoothed {
        let a = s_m - 0.5 * window_m;
        let b = s_m + 0.5 * window_m;
        let mut sum_course = 0.0;
        let mut sum_kappa = 0.0;
        let mut covered = 0.0;
        for e in &self.elements {
            let lo = a.max(e.s0_m);
            let hi = b.min(e.s0_m + e.length_m);
            if hi <= lo {
                continue;
            }
            let mid = 0.5 * (lo + hi);
            let course_mid = e.course_rad + e.curvature_per_m * (mid - e.s0_m);
            let course_mid = reference_rad + math::wrap_pi(course_mid - reference_rad);
            sum_course += course_mid * (hi - lo);
            sum_kappa += e.curvature_per_m * (hi - lo);
            covered += hi - lo;
        }
        // Outside the track the course is extended straight.
        let rest = window_m - covered;
        if rest > 0.0 {
            let before = (self.elements.first().map_or(0.0, |e| e.s0_m) - a).max(0.0);
            let after = rest - before.min(rest);
            sum_course += self.course_near(a, reference_rad) * before.min(rest);
            sum_course += self.course_near(b, reference_rad) * after;
        }
        Smoothed {
            course_rad: math::wrap_pi(sum_course / window_m),
            curvature_per_m: sum_kappa / window_m,
            curvature_ahead_per_m: self.curvature_at(0, b),
            curvature_behind_per_m: self.curvature_at(0, a),
        }
    }

    /// Path distance of the start of the next arc at or after element `from`, m.
    pub fn next_arc_start_m(&self, from: usize) -> Option<f32> {
        self.elements
            .iter()
            .skip(from)
            .find(|e| e.is_arc())
            .map(|e| e.s0_m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::route::Waypoint;

    use crate::math::{ATAN2_ABS_ERROR_RAD, SIN_COS_ABS_ERROR};

    /// m: f32 rounding at km coordinates plus the backend's trig error over a 1 km lever
    /// (0.05 m with libm, 5 m with micromath).
    const TOL: f32 = 0.05 + 1000.0 * (ATAN2_ABS_ERROR_RAD + SIN_COS_ABS_ERROR);
    /// rad: the backend's atan2 error, twice, and f32 rounding.
    const ANG: f32 = 1e-4 + 2.0 * ATAN2_ABS_ERROR_RAD;

    fn l_route() -> Route {
        // North 2000 m, then east 2000 m: a 90° starboard turn at (2000, 0).
        Route::new(&[
            Waypoint::new(0.0, 0.0),
            Waypoint::new(2000.0, 0.0),
            Waypoint::new(2000.0, 2000.0),
        ])
        .unwrap()
    }

    #[test]
    fn a_right_angle_turn_is_a_quarter_circle_tangent_to_both_legs() {
        let t = PlannedTrack::new(&l_route(), 500.0);
        let e = t.elements();
        assert_eq!(e.len(), 3);
        // Line to (1500, 0), arc centre (1500, 500), line from (2000, 500).
        assert!((e[0].length_m - 1500.0).abs() < TOL);
        assert!(e[1].is_arc() && (e[1].curvature_per_m - 1.0 / 500.0).abs() < 1e-7);
        assert!((e[1].center - Vector2::new(1500.0, 500.0)).norm() < TOL);
        let quarter = 500.0 * core::f32::consts::FRAC_PI_2;
        assert!((e[1].length_m - quarter).abs() < TOL);
        assert!((e[2].start - Vector2::new(2000.0, 500.0)).norm() < TOL);
        assert!((e[2].length_m - 1500.0).abs() < TOL);
        assert!((t.length_m() - (3000.0 + quarter)).abs() < 0.2);
        // The arc's end point is the next line's start (tangent continuity).
        assert!((e[1].point_at(e[1].length_m) - e[2].start).norm() < TOL);
    }

    #[test]
    fn projection_on_the_arc_gives_signed_cross_track_and_course() {
        let t = PlannedTrack::new(&l_route(), 500.0);
        let arc = t.elements()[1];
        // Halfway round (45°): the track point is C + 500·(cos 135°... ) in NED terms.
        let mid = arc.point_at(0.5 * arc.length_m);
        let p = arc.project(mid.x, mid.y);
        assert!((p.along_m - 0.5 * arc.length_m).abs() < TOL);
        assert!(p.cross_m.abs() < TOL);
        assert!((p.course_rad - core::f32::consts::FRAC_PI_4).abs() < ANG);
        // 20 m toward the centre is to starboard in a starboard turn: +20.
        let towards_c = (arc.center - mid).normalize();
        let q = mid + towards_c * 20.0;
        let p = arc.project(q.x, q.y);
        assert!((p.cross_m - 20.0).abs() < TOL, "{p:?}");
        // Port turn: mirrored route, 20 m toward the centre is to port: −20.
        let r = Route::new(&[
            Waypoint::new(0.0, 0.0),
            Waypoint::new(2000.0, 0.0),
            Waypoint::new(2000.0, -2000.0),
        ])
        .unwrap();
        let arc = PlannedTrack::new(&r, 500.0).elements()[1];
        assert!(arc.curvature_per_m < 0.0);
        let mid = arc.point_at(0.5 * arc.length_m);
        let q = mid + (arc.center - mid).normalize() * 20.0;
        let p = arc.project(q.x, q.y);
        assert!((p.cross_m + 20.0).abs() < TOL, "{p:?}");
        assert!((p.course_rad + core::f32::consts::FRAC_PI_4).abs() < ANG);
    }

    #[test]
    fn radii_are_limited_to_what_fits_and_given_radii_are_kept() {
        // First leg 2000 m (all usable), last 2000 m (half): T ≤ 1000 m → R ≤ 1000 m at 90°.
        assert!((turn_radius_m(&l_route(), 1, 5000.0) - 1000.0).abs() < 0.1);
        let r = Route::new(&[
            Waypoint::new(0.0, 0.0),
            Waypoint::new(2000.0, 0.0).with_turn_radius(300.0),
            Waypoint::new(2000.0, 2000.0),
        ])
        .unwrap();
        assert_eq!(turn_radius_m(&r, 1, 800.0), 300.0);
        // Straight on: no arc.
        let r = Route::new(&[
            Waypoint::new(0.0, 0.0),
            Waypoint::new(1000.0, 0.0),
            Waypoint::new(2000.0, 0.0),
        ])
        .unwrap();
        let t = PlannedTrack::new(&r, 500.0);
        assert!(t.elements().iter().all(|e| !e.is_arc()));
        assert!((t.length_m() - 2000.0).abs() < TOL);
    }

    #[test]
    fn the_smoothed_track_ramps_the_curvature_over_the_window() {
        let t = PlannedTrack::new(&l_route(), 500.0);
        // Window 200 m centred on the arc start (s = 1500): half on the arc.
        let sm = t.smoothed(1500.0, 200.0, 0.0);
        assert!((sm.curvature_per_m - 0.5 / 500.0).abs() < 1e-6, "{sm:?}");
        assert!((sm.curvature_ahead_per_m - 1.0 / 500.0).abs() < 1e-7);
        assert_eq!(sm.curvature_behind_per_m, 0.0);
        // Mean course: half at 0, half rising to 100/500 rad: (0 + 0.1)/2 = 0.05 rad.
        assert!((sm.course_rad - 0.05).abs() < 1e-4, "{sm:?}");
        // On a straight part far from the turn: the leg course, no curvature.
        let sm = t.smoothed(500.0, 200.0, 0.0);
        assert!(sm.course_rad.abs() < 1e-6 && sm.curvature_per_m == 0.0);
        // Before the start and beyond the berth the track is extended straight.
        let sm = t.smoothed(t.length_m() + 50.0, 400.0, 1.5);
        assert!(
            (sm.course_rad - core::f32::consts::FRAC_PI_2).abs() < 1e-4,
            "{sm:?}"
        );
    }

    #[test]
    fn curvature_and_next_arc_lookups() {
        let t = PlannedTrack::new(&l_route(), 500.0);
        assert_eq!(t.curvature_at(0, 100.0), 0.0);
        assert!((t.curvature_at(0, 1600.0) - 1.0 / 500.0).abs() < 1e-7);
        assert_eq!(t.curvature_at(0, 1e6), 0.0);
        assert!((t.next_arc_start_m(0).unwrap() - 1500.0).abs() < TOL);
        assert_eq!(t.next_arc_start_m(2), None);
    }

    /// The route of a generated test case where two turns share the leg between them exactly
    /// (each arc's tangent length is half the leg), so the line between the arcs has no length.
    fn shared_leg_route() -> Route {
        Route::new(&[
            Waypoint::new(470.9, -3069.8),
            Waypoint::new(-181.5, -3354.4),
            Waypoint::new(-922.5, -2847.6),
            Waypoint::new(-1035.5, -1682.7),
            Waypoint::new(0.0, 0.0),
        ])
        .unwrap()
    }

    #[test]
    fn every_line_runs_along_its_leg_even_where_two_arcs_meet() {
        // Default radius 1006 m (the S-175's) is reduced to fit: both turns beside the 898 m
        // leg use half of it, so the line between them has no length. Its course must still be
        // the leg's: a ship projected on a line of another course would never be handed on to
        // the next element.
        let route = shared_leg_route();
        let t = PlannedTrack::new(&route, 1006.0);
        let wps = route.waypoints();
        assert!(
            t.elements()
                .iter()
                .any(|e| !e.is_arc() && e.leg == 1 && e.length_m < 0.01),
            "the case of a line with no length: {:?}",
            t.elements()
        );
        for e in t.elements().iter().filter(|e| !e.is_arc()) {
            let (a, b) = (wps[e.leg], wps[e.leg + 1]);
            let leg_course = math::atan2(b.east_m - a.east_m, b.north_m - a.north_m);
            assert!(
                math::wrap_pi(e.course_rad - leg_course).abs() < ANG,
                "line of leg {}: course {} against the leg's {}",
                e.leg,
                e.course_rad,
                leg_course
            );
        }
        // The path distances chain: each element starts where the previous one ends.
        for w in t.elements().windows(2) {
            assert!((w[1].s0_m - (w[0].s0_m + w[0].length_m)).abs() < 1e-2);
            assert!((w[0].point_at(w[0].length_m) - w[1].start).norm() < TOL);
        }
    }

    #[test]
    fn a_line_whose_end_lies_behind_its_start_has_no_length_and_the_legs_course() {
        let unit = Vector2::new(-0.8, 0.6);
        let start = Vector2::new(100.0, 200.0);
        let e = Element::line(start, start - unit * 1e-3, unit, 0.0, 1);
        assert_eq!(e.length_m, 0.0);
        assert!((e.course_rad - math::atan2(0.6, -0.8)).abs() < ANG, "{e:?}");
        // A ship just beyond it projects past its end, so it is handed on.
        let p = e.project(start.x + unit.x, start.y + unit.y);
        assert!(p.along_m >= e.length_m, "{p:?}");
    }
}
