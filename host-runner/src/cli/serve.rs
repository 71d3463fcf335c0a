//! `host-runner serve`: the core's node behind a TCP listener, one session at a time; with
//! `--nmea`, the NMEA 0183 autopilot (`autopilot_nmea::node::NmeaNode`) instead (D-RUN-63).
//!
//! Each connection gets a fresh node (a new session). A connection that resets, closes, sends
//! garbage or fails in any way ends its session only; the server goes on with the next one. A
//! client that sends no intact frame for `--idle-timeout-s` is dropped, so an idle client cannot
//! starve the others (D-RUN-22). The listener stays on a loopback address unless
//! `--allow-remote` is given: the protocol has no authentication of its own.

use std::io::Write;
use std::net::{SocketAddr, TcpListener, ToSocketAddrs};
use std::num::NonZeroU32;
use std::time::Duration;

use super::args::ServeArgs;
use super::error::CliError;
use crate::link::{FaultInjector, LinkError, TcpLink};
use crate::sil::RunError;
use crate::sil::peer::{NodeRestarts, serve_with};

/// The address to bind: `listen` resolved, loopback unless `allow_remote`.
pub fn listen_address(listen: &str, allow_remote: bool) -> Result<SocketAddr, CliError> {
    let bad = |reason: String| {
        CliError::Run(RunError::Link(LinkError::BadAddress {
            address: listen.to_string(),
            reason,
        }))
    };
    let addr = listen
        .to_socket_addrs()
        .map_err(|e| bad(e.to_string()))?
        .next()
        .ok_or_else(|| bad("the address resolved to nothing".into()))?;
    if !allow_remote && !addr.ip().is_loopback() {
        return Err(CliError::NotLoopback {
            address: listen.to_string(),
            ip: addr.ip(),
        });
    }
    Ok(addr)
}

/// `host-runner serve --nmea`: a fresh NMEA node (no route: it takes the client's WPL + RTE)
/// per connection, commissioned from the scenario.
fn run_nmea(a: &ServeArgs, listener: TcpListener, out: &mut dyn Write) -> Result<(), CliError> {
    let scenario = match &a.scenario {
        Some(path) => crate::scenario::Scenario::load(path).map_err(RunError::Scenario)?,
        None => crate::scenario::Scenario::default_berthing(),
    };
    // The node is built once to check the configuration before the first client.
    crate::sil::nmea_node::node_for(&scenario).map_err(RunError::Scenario)?;
    let idle = Duration::from_secs_f64(a.idle_timeout_s);
    loop {
        let Some(link) = accept(&listener, out)? else {
            continue;
        };
        let peer = link.peer();
        writeln!(out, "connection from {peer}")?;
        let node = crate::sil::nmea_node::node_for(&scenario).map_err(RunError::Scenario)?;
        match crate::sil::nmea_node::serve_until_idle(
            link,
            node,
            Some(idle),
            crate::sil::nmea_node::NodeClock::Wall,
        ) {
            Ok(node) => {
                let c = node.counters();
                writeln!(
                    out,
                    "closed {peer}: {} sentences, {} refused, {} steps, routes {} accepted / {} refused, {} alerts raised",
                    c.sentences,
                    u64::from(c.frame_errors) + u64::from(c.rejected) + u64::from(c.clock_rejected),
                    c.steps,
                    c.routes_accepted,
                    c.routes_rejected,
                    node.alerts().counters().raised
                )?;
            }
            Err(e) => writeln!(out, "closed {peer}: {e}")?,
        }
        out.flush()?;
        if a.once {
            return Ok(());
        }
    }
}

/// `host-runner serve`.
pub fn run(a: &ServeArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let addr = listen_address(&a.listen, a.allow_remote)?;
    let listener = TcpListener::bind(addr).map_err(|e| {
        RunError::Link(LinkError::BadAddress {
            address: a.listen.clone(),
            reason: e.to_string(),
        })
    })?;
    let local = listener
        .local_addr()
        .map_err(LinkError::Io)
        .map_err(RunError::Link)?;
    if a.nmea {
        writeln!(out, "NMEA autopilot listening on nmea-remote:{local}")?;
        out.flush()?;
        return run_nmea(a, listener, out);
    }
    writeln!(out, "autopilot node listening on tcp:{local}")?;
    out.flush()?;
    let period = NonZeroU32::new(a.period_ms.saturating_mul(1000)).unwrap_or(NonZeroU32::MIN);
    let idle = Duration::from_secs_f64(a.idle_timeout_s);
    let faults = a.faults.unwrap_or_default();
    let mut restarts = NodeRestarts::new(faults.restart_prob, a.seed);
    let mut session = 0u64;
    loop {
        let Some(link) = accept(&listener, out)? else {
            continue;
        };
        session += 1;
        let peer = link.peer();
        writeln!(out, "connection from {peer}")?;
        // A fresh salt per connection: a recorded session replays into another session id
        // (D-LINK-02).
        let mut node = autopilot_core::node::AutopilotNode::new(period)
            .with_session_salt(crate::sil::side::fresh_nonce());
        node.set_signing_key(a.signing_key_hex.map(autopilot_core::link::SigningKey::new));
        let link = FaultInjector::new(link, faults, a.seed.wrapping_add(session));
        match serve_with(link, node, &mut restarts, Some(idle)) {
            Ok(node) => {
                let st = node.stats();
                writeln!(
                    out,
                    "closed {peer}: {} frames handled, {} rejected, {} commands sent",
                    st.frames_ok,
                    st.frames_rejected(),
                    st.commands_sent
                )?;
            }
            Err(e) => writeln!(out, "closed {peer}: {e}")?,
        }
        out.flush()?;
        if a.once {
            return Ok(());
        }
    }
}

/// The next client's link, or `None` after a failed accept (reported on `out`): a connection
/// reset before it was accepted, or out of descriptors, is not this server's end; it waits a
/// moment (no busy loop on EMFILE) and the caller goes on.
fn accept(listener: &TcpListener, out: &mut dyn Write) -> Result<Option<TcpLink>, CliError> {
    match listener
        .accept()
        .map_err(LinkError::Io)
        .and_then(|(s, _)| TcpLink::from_stream(s))
    {
        Ok(link) => Ok(Some(link)),
        Err(e) => {
            writeln!(out, "accept failed: {e}")?;
            std::thread::sleep(Duration::from_millis(10));
            Ok(None)
        }
    }
}
