//! A corrupting link: with 5 % of the frames corrupted (one bit flipped, both directions) the
//! voyage still arrives, the decoders reject the corrupted frames, and no corrupted frame is
//! ever accepted (the audit compares every accepted frame with what was sent under its
//! sequence number).

use host_runner::link::{FaultConfig, LinkSpec};
use host_runner::record::StopReason;
use host_runner::sil::run_scenario;
use sil_tests::default_with;

#[test]
fn five_percent_corruption_still_arrives_and_nothing_corrupt_is_accepted() {
    let mut s = default_with(LinkSpec::Mem);
    s.link.faults = FaultConfig {
        corrupt_prob: 0.05,
        ..FaultConfig::default()
    };
    let out = run_scenario(&s).unwrap();
    assert_eq!(
        out.stop_reason,
        StopReason::AtRestAtBerth,
        "did not arrive: {:?}",
        out.link
    );
    assert!(out.link.frames_rejected() > 0);
    assert_eq!(out.link.corrupt_frames_accepted, 0);
    // A period loses its command when its measurement or its command frame is hit:
    // p = 1 − 0.95² = 9.75 %; over N ≈ 1000+ periods the binomial sd is < 1 %, so 6–14 %.
    let n = out.trace.rows.len() as f64;
    let missing = out.link.replies_missing as f64 / n;
    assert!(
        (0.06..0.14).contains(&missing),
        "missing replies {missing:.3} of periods"
    );
    // A period without a fresh command holds the previous orders, never invents new ones.
    let rows = &out.trace.rows;
    let held: Vec<_> = rows.windows(2).filter(|w| !w[1].command_fresh).collect();
    assert_eq!(held.len() as u64, out.link.replies_missing);
    for w in held {
        assert_eq!(
            (w[1].rudder_order_rad, w[1].shaft_order_rps),
            (w[0].rudder_order_rad, w[0].shaft_order_rps),
            "t = {} s",
            w[1].t_s
        );
    }
}

#[test]
fn faults_are_reproducible_from_the_seed() {
    let mut s = default_with(LinkSpec::Mem);
    s.link.faults = FaultConfig {
        drop_prob: 0.02,
        corrupt_prob: 0.02,
        duplicate_prob: 0.02,
        delay_prob: 0.02,
        ..FaultConfig::default()
    };
    let a = run_scenario(&s).unwrap();
    let b = run_scenario(&s).unwrap();
    assert_eq!(a.trace_sha256, b.trace_sha256);
    // Every fault decision is the seed's. The session id is fresh each run (D-LINK-02), so
    // the bytes of every frame differ between the two runs, and a corrupted byte that happens
    // to become the frame delimiter in one run splits that frame in two there: the decoders'
    // rejection counts may differ by such splits, nothing else may.
    let same = |l: &host_runner::link::stats::LinkStats| {
        let mut l = *l;
        l.host_frames_rejected = 0;
        l.node_frames_rejected = 0;
        l
    };
    assert_eq!(same(&a.link), same(&b.link));
    for (x, y) in [
        (a.link.host_frames_rejected, b.link.host_frames_rejected),
        (a.link.node_frames_rejected, b.link.node_frames_rejected),
    ] {
        assert!(x.abs_diff(y) <= 1 + x / 50, "rejections {x} and {y}");
    }
    s.sim.seed += 1;
    let c = run_scenario(&s).unwrap();
    assert_ne!(a.link, c.link, "another seed, other faults");
    assert_eq!(c.link.corrupt_frames_accepted, 0);
    assert!(
        c.link.replies_stale > 0,
        "delayed and duplicated replies are recognised as stale"
    );
}

/// Regression: when the ack of `Start` was lost, the retried `Start` is answered
/// `Nack{Running}`; that must count as started, not as a refusal.
#[test]
fn a_lost_start_ack_is_recovered_by_the_retry() {
    use std::time::Duration;

    use host_runner::link::{Link, LinkError, MemPipe};
    use host_runner::scenario::route::core_route;
    use host_runner::sil::peer::NodePeer;
    use host_runner::sil::{AutopilotSide, LinkSide, measurement};

    /// Loses the `n`-th non-empty chunk received (1-based).
    struct LoseNth {
        inner: MemPipe,
        n: usize,
        seen: usize,
    }
    impl Link for LoseNth {
        fn send(&mut self, bytes: &[u8]) -> Result<(), LinkError> {
            self.inner.send(bytes)
        }
        fn recv(&mut self, buf: &mut [u8], t: Duration) -> Result<usize, LinkError> {
            let k = self.inner.recv(buf, t)?;
            if k > 0 {
                self.seen += 1;
                if self.seen == self.n {
                    return Ok(0);
                }
            }
            Ok(k)
        }
        fn is_lockstep(&self) -> bool {
            true
        }
    }

    let s = default_with(LinkSpec::Mem);
    let (host, node_end) = MemPipe::pair();
    let peer = NodePeer::new(sil_tests::node_for(&s), node_end);
    // Chunks received: 1 = params ack, 2 = route ack, 3 = start ack (lost).
    let link = LoseNth {
        inner: host,
        n: 3,
        seen: 0,
    };
    let mut side = LinkSide::new(link, Some(Box::new(peer)), Duration::from_secs(1));
    side.upload(&s.autopilot, &core_route(&s.waypoints).unwrap())
        .unwrap();
    // The autopilot is running: a measurement is answered by a command.
    let m = measurement(&host_runner::record::PlantSample::default(), 0);
    assert!(side.exchange(&m, 1.0).unwrap().is_some());
}
