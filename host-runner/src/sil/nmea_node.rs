//! The autopilot's NMEA node ([`autopilot_nmea::node::NmeaNode`]) served in this process on a
//! real link, so that every sentence crosses a loopback TCP socket (`nmea-tcp:ADDR`) or a
//! pseudo-terminal pair (`nmea-serial:pty`) (D-RUN-44).

use std::net::TcpListener;
use std::thread::JoinHandle;
use std::time::Duration;

use autopilot_nmea::aggregate::AggregatorConfig;
use autopilot_nmea::geo::Geodetic;
use autopilot_nmea::node::{NmeaNode, NodeConfig};
use autopilot_nmea::sentences::Policy;

use super::nmea_side::Finisher;
use super::side::SideError;
use crate::link::{Link, LinkError, SerialLink, TcpLink};
use crate::scenario::{Scenario, ScenarioError};

/// The node of a scenario: its autopilot parameters, the local frame about its `[geo]
/// origin`, simulator data accepted (the emulated sensors say `S`, D-NMEA-03), the default age
/// limits (D-NMEA-07) and the scenario's control period. It has no route: the ship's side
/// sends it as WPL + RTE (D-RUN-61).
pub fn node_for(scenario: &Scenario) -> Result<NmeaNode, ScenarioError> {
    let geo = scenario.geo.as_ref().ok_or_else(|| ScenarioError::Invalid {
        field: "geo.origin".into(),
        reason: "an NMEA link needs the scenario's geographic origin ([geo] origin = { lat_deg, lon_deg })".into(),
    })?;
    let config = NodeConfig {
        aggregator: AggregatorConfig::new(Geodetic::new(geo.origin.lat_deg, geo.origin.lon_deg)),
        policy: Policy {
            accept_simulator: true,
            ..Policy::default()
        },
        control_period_us: (scenario.sim.dt_s * 1e6).round() as u64,
    };
    NmeaNode::awaiting_route(config, scenario.autopilot).map_err(|e| ScenarioError::Invalid {
        field: "autopilot".into(),
        reason: e.to_string(),
    })
}

/// Serves `node` on `link` until the link ends; returns the node (its counters).
///
/// Any link error ends the service, as the ship closing its end does: the ship's side, which
/// judges the run, sees a failure during the run as missing replies (D-RUN-06), and at the end
/// of a run a pseudo-terminal reports the closed master as a read error (EIO) or a failed
/// drain of the last reply, which must not fail a finished run.
///
/// The node gets no clock of its own here: the SIL `nmea-*` links run it in lockstep with the
/// scenario, whose runs must not depend on the wall clock (D-NMEA-27).
pub fn serve<L: Link>(link: L, node: NmeaNode) -> Result<NmeaNode, SideError> {
    serve_until_idle(link, node, None, NodeClock::None)
}

/// The clock a served node's watchdog runs on (D-NMEA-27).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NodeClock {
    /// None: no watchdog (the SIL links).
    None,
    /// The wall clock, as a node on a ship's bus (`host-runner serve --nmea`).
    Wall,
}

/// As [`serve`], also ending when no byte arrived for `idle` (`host-runner serve --nmea`,
/// D-RUN-22), with the node's watchdog on `clock`.
pub fn serve_until_idle<L: Link>(
    mut link: L,
    mut node: NmeaNode,
    idle: Option<Duration>,
    clock: NodeClock,
) -> Result<NmeaNode, SideError> {
    let mut buf = [0u8; 1024];
    let started = std::time::Instant::now();
    let mut last = started;
    let now_us = || u64::try_from(started.elapsed().as_micros()).unwrap_or(u64::MAX);
    loop {
        let mut replies: Vec<Vec<u8>> = Vec::new();
        // Before the read (which may wait) and after the bytes it brought, so a step's time on
        // the watchdog's clock is the time it ran.
        if clock == NodeClock::Wall {
            node.tick(now_us(), &mut |s: &[u8]| replies.push(s.to_vec()));
        }
        let Ok(n) = link.recv(&mut buf, Duration::from_millis(200)) else {
            return Ok(node);
        };
        if n > 0 {
            last = std::time::Instant::now();
        } else if idle.is_some_and(|d| last.elapsed() >= d) {
            return Ok(node);
        }
        if clock == NodeClock::Wall {
            node.tick(now_us(), &mut |s: &[u8]| replies.push(s.to_vec()));
        }
        node.receive(buf.get(..n).unwrap_or(&[]), &mut |s: &[u8]| {
            replies.push(s.to_vec())
        });
        for r in replies {
            if link.send(&r).is_err() {
                return Ok(node);
            }
        }
    }
}

fn finisher(handle: JoinHandle<Result<NmeaNode, SideError>>) -> Finisher {
    Box::new(move || {
        let node = handle.join().map_err(|_| SideError::NodeThread)??;
        let c = node.counters();
        Ok(u64::from(c.frame_errors) + u64::from(c.rejected) + u64::from(c.clock_rejected))
    })
}

/// Serves `node` on a TCP listener bound at `address` (port 0: any free port) in a thread and
/// connects to it; returns the ship's end and what waits for the node at the end.
pub fn spawn_tcp(
    address: &str,
    node: NmeaNode,
    timeout: Duration,
) -> Result<(TcpLink, Finisher), LinkError> {
    let listener = TcpListener::bind(address).map_err(|e| LinkError::BadAddress {
        address: address.to_string(),
        reason: format!("cannot listen there: {e}"),
    })?;
    let local = listener.local_addr()?;
    let handle = std::thread::spawn(move || -> Result<NmeaNode, SideError> {
        let link = TcpLink::accept(&listener)?;
        serve(link, node)
    });
    let host = TcpLink::connect(&local.to_string(), timeout)?;
    Ok((host, finisher(handle)))
}

/// Serves `node` on the slave end of a pseudo-terminal pair in a thread; returns the master
/// end (the ship's) and what waits for the node at the end.
#[cfg(unix)]
pub fn spawn_pty(node: NmeaNode) -> Result<(SerialLink, Finisher), LinkError> {
    let (master, slave) = SerialLink::pty_pair()?;
    let handle = std::thread::spawn(move || serve(slave, node));
    Ok((master, finisher(handle)))
}
