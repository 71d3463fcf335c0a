//! A GPX route applied to a scenario (`berth --route FILE.gpx`, D-RUN-42).

use super::error::ScenarioError;
use super::geo::{GeoSettings, invalid};

/// `scenario` sailing the GPX `route` instead of its own waypoints (`--route`, D-RUN-42): the
/// route's last point, the berth, becomes the geographic origin (so a boundary given relative
/// to the berth keeps its meaning); the ship starts at the first point making good the first
/// leg's course (crabbed into the current), at the scenario's speed and shaft; turn radii are
/// the autopilot's default.
pub fn with_route(
    scenario: &super::Scenario,
    route: &crate::geography::gpx_route::GpxRoute,
) -> Result<super::Scenario, ScenarioError> {
    let berth = route
        .points
        .last()
        .ok_or_else(|| invalid("route", "the GPX route is empty"))?
        .position;
    let geo = GeoSettings {
        origin: berth,
        origin_name: route
            .points
            .last()
            .and_then(|p| p.name.clone())
            .or_else(|| route.name.clone()),
    };
    let frame = geo.frame();
    let mut waypoints = Vec::with_capacity(route.points.len());
    for (i, p) in route.points.iter().enumerate() {
        let (north_m, east_m) = frame
            .to_north_east(p.position)
            .map_err(|e| invalid(&format!("route point {i}"), e.to_string()))?;
        waypoints.push(crate::geometry::WaypointM {
            north_m,
            east_m,
            turn_radius_m: 0.0,
        });
    }
    for (k, pair) in waypoints.windows(2).enumerate() {
        let len = (pair[1].north_m - pair[0].north_m).hypot(pair[1].east_m - pair[0].east_m);
        if len < 1.0 {
            return Err(invalid(
                &format!("route point {}", k + 1),
                format!("leg {k} is {len:.3} m long; route points must be at least 1 m apart"),
            ));
        }
    }
    super::route::core_route(&waypoints).map_err(|e| invalid("route", e.to_string()))?;
    let mut s = scenario.clone();
    s.waypoints = waypoints;
    s.start_on_first_leg();
    if !super::boundary_contains(&s.sim.boundary, s.initial.north_m, s.initial.east_m) {
        return Err(invalid(
            "sim.boundary",
            "the GPX route's first point is outside the scenario's boundary",
        ));
    }
    s.geo = Some(geo);
    if let Some(name) = &route.name {
        s.name = format!(
            "{}-{}",
            s.name,
            name.replace(|c: char| !c.is_ascii_alphanumeric(), "_")
        );
    }
    Ok(s)
}
