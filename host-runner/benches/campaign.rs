//! The cost of a campaign of the embedded default spec (D-CAMP-09, D-CAMP-20): the first N
//! voyages (indices 0 … N − 1, seed 1; N = 1000, or `CAMPAIGN_BENCH_VOYAGES`) run as
//! `host-runner campaign` runs them (ship commissioned once, in-process autopilot, no files),
//! in a rayon pool of 2 threads (the 2-core machine) and of 1 thread (the per-voyage cost), for
//! the spec's guidance (the scenario's default: track control), and in the pool of 2 for the
//! paper's method.
//!
//! Criterion reports the wall time of N voyages. The machine is shared, so each benchmark also
//! prints the CPU time (user + system of the whole process, from `/proc/self/stat`) per
//! voyage over all its iterations, which the load does not stretch, and the wall time it
//! implies for 10,000 voyages on two free cores (10,000 × CPU per voyage / 2). The voyages of
//! a campaign are independent draws, so N of them are a sample of its mean cost.

use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use host_runner::campaign::CampaignSpec;
use host_runner::campaign::runner::run_voyages;
use host_runner::scenario::ShipCache;

/// Voyages per iteration unless `CAMPAIGN_BENCH_VOYAGES` says otherwise.
const DEFAULT_VOYAGES: u64 = 1000;

/// Clock ticks per second of `/proc/<pid>/stat` (Linux's USER_HZ, 100 on every architecture
/// it supports for this interface).
const USER_HZ: f64 = 100.0;

/// User + system CPU time of this process so far (all threads), from `/proc/self/stat`
/// (fields 14 and 15, after the parenthesised command name), or `None` off Linux.
fn process_cpu() -> Option<Duration> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    let after = &stat[stat.rfind(')')? + 2..];
    let mut fields = after.split_whitespace();
    // after the name: state is field 3, utime field 14, stime field 15
    let utime: f64 = fields.nth(11)?.parse().ok()?;
    let stime: f64 = fields.next()?.parse().ok()?;
    Some(Duration::from_secs_f64((utime + stime) / USER_HZ))
}

fn voyages() -> u64 {
    std::env::var("CAMPAIGN_BENCH_VOYAGES")
        .ok()
        .and_then(|v| v.parse().ok())
        .filter(|&n| n > 0)
        .unwrap_or(DEFAULT_VOYAGES)
}

fn spec(guidance: Option<&str>) -> CampaignSpec {
    let spec = match CampaignSpec::default_spec() {
        Ok(s) => s,
        Err(e) => panic!("the embedded spec: {e}"),
    };
    match guidance {
        Some(g) => spec
            .with_fixed(
                "autopilot.track.guidance_law",
                toml::Value::String(g.into()),
            )
            .unwrap_or_else(|e| panic!("{e}")),
        None => spec,
    }
}

fn bench(c: &mut Criterion) {
    let n = voyages();
    let indices: Vec<u64> = (0..n).collect();
    let mut g = c.benchmark_group("campaign_default_spec");
    g.throughput(Throughput::Elements(n));
    for (law, guidance) in [("track", None), ("paper", Some("paper"))] {
        let spec = spec(guidance);
        for threads in [2usize, 1] {
            if law == "paper" && threads == 1 {
                // the per-voyage cost of the paper's method is the 2-thread CPU time already
                continue;
            }
            let pool = match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
                Ok(p) => p,
                Err(e) => panic!("a rayon pool of {threads}: {e}"),
            };
            let stop = AtomicBool::new(false);
            let (mut cpu_total, mut voyages_total) = (Duration::ZERO, 0u64);
            let name = format!(
                "{law}_{n}_voyages_{threads}_thread{}",
                if threads == 1 { "" } else { "s" }
            );
            g.bench_function(&name, |b| {
                b.iter_custom(|iters| {
                    let mut wall = Duration::ZERO;
                    for _ in 0..iters {
                        let cpu0 = process_cpu();
                        let t0 = Instant::now();
                        // A fresh cache per campaign: the one commissioning run is part of its
                        // cost.
                        let rows = pool.install(|| {
                            let ships = ShipCache::default();
                            run_voyages(&spec, 1, &indices, &ships, &stop, &|_| {})
                        });
                        wall += t0.elapsed();
                        if let (Some(a), Some(b)) = (cpu0, process_cpu()) {
                            cpu_total += b.saturating_sub(a);
                            voyages_total += n;
                        }
                        match rows {
                            Ok(r) => assert_eq!(r.len() as u64, n),
                            Err(e) => panic!("{e}"),
                        }
                    }
                    wall
                })
            });
            if voyages_total > 0 {
                let per = cpu_total.as_secs_f64() / voyages_total as f64;
                println!(
                    "{name}: CPU (user + sys) {:.2} ms per voyage over {voyages_total} voyages; 10,000 voyages on 2 free cores ≈ {:.0} s",
                    1e3 * per,
                    per * 10_000.0 / 2.0
                );
            }
        }
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).warm_up_time(Duration::from_millis(1));
    targets = bench
}
criterion_main!(benches);
