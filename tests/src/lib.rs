//! Helpers shared by the workspace-level tests (`sil-tests`): scenarios with a chosen link, and
//! the core's `AutopilotNode` served on a TCP listener or a pseudo-terminal in a thread, the way
//! an external autopilot (a board, an emulator) would sit on the other end.

use std::net::TcpListener;
use std::num::NonZeroU32;
use std::thread::JoinHandle;

use autopilot_core::node::AutopilotNode;
use host_runner::link::{LinkSpec, TcpLink};
use host_runner::scenario::Scenario;
use host_runner::sil::SideError;

/// The embedded default scenario with `link`.
pub fn default_with(link: LinkSpec) -> Scenario {
    let mut s = Scenario::default_berthing();
    s.link.spec = link;
    s
}

/// How a voyage ended, for a test's failure list: `label: stop reason after T s, D m from the
/// berth`.
pub fn how_it_ended(label: &str, out: &host_runner::record::RunOutcome) -> String {
    format!(
        "{label}: {} after {:.0} s, {:.0} m from the berth",
        out.stop_reason.as_str(),
        out.duration_s(),
        out.final_distance_to_berth_m
    )
}

/// A node with the scenario's control period.
pub fn node_for(s: &Scenario) -> AutopilotNode {
    let us = (s.sim.dt_s * 1e6).round() as u32;
    AutopilotNode::new(NonZeroU32::new(us).unwrap_or(NonZeroU32::MIN))
}

/// Serves one connection of a node on a fresh 127.0.0.1 port; returns the address and the
/// thread (which ends with the node when the host closes the connection).
pub fn serve_tcp_once(
    node: AutopilotNode,
) -> (String, JoinHandle<Result<AutopilotNode, SideError>>) {
    let listener = TcpListener::bind("127.0.0.1:0").expect("bind 127.0.0.1:0");
    let addr = listener.local_addr().expect("local addr").to_string();
    let handle = std::thread::spawn(move || {
        let link = TcpLink::accept(&listener)?;
        host_runner::sil::peer::serve(link, node)
    });
    (addr, handle)
}

/// The README's code blocks, compiled and run as doctests so the README's API example cannot rot.
#[doc = include_str!("../../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
