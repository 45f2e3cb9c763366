//! A 20 s simulation of docs/design.md section 5's Case 2 (`scenarios/paper_case2.toml`) with
//! the fuzzy controller at 1 kHz, RK4, one substep: 20 000 control ticks, each with a
//! `sense`, the controller, the torque post-processing, one RK4 step followed by the
//! contact checks, the end-effector distance and the metrics. The run is fixed-length
//! (`stop_on_settle = false`, `stop_on_stall = false`): recording every tick into a fresh
//! trajectory (`record`, the plain `Simulator::run`), recording into a reused one
//! (`record_reused_buffer`, `Simulator::run_reusing`), and with recording off (`no_record`,
//! metrics only). Target: median <= 10 ms with recording.
//!
//! `cargo bench -p arm_dyn --bench simulation -- --warm-up-time 1 --measurement-time 5`
//!
//! On a shared, loaded machine criterion's wall-clock medians include the time the process
//! waits for a core; `CPU_TIME=1` also prints the process CPU time per run (from
//! `/proc/self/stat`, 10 ms resolution over 100 runs) before each benchmark.

use arm_dyn::scenario::Scenario;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::path::PathBuf;

fn case2(record: bool) -> Scenario {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/paper_case2.toml");
    let mut s = Scenario::from_file(&path).expect("paper_case2.toml");
    s.sim.duration = 20.0;
    s.sim.stop_on_settle = false;
    s.sim.stop_on_stall = false;
    s.sim.record = record;
    s
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("simulate_case2_20s_1khz_rk4");
    for (label, record) in [("record", true), ("no_record", false)] {
        let sim = case2(record).simulator().expect("valid scenario");
        let r = sim.run();
        assert_eq!(r.metrics.ticks, 20_000);
        assert_eq!(r.trajectory.len(), if record { 20_001 } else { 0 });
        if std::env::var("CPU_TIME").is_ok() {
            // utime, field 14 of /proc/self/stat, in clock ticks of 10 ms.
            let utime = || {
                let st = std::fs::read_to_string("/proc/self/stat").unwrap();
                let f: Vec<&str> = st.rsplit(')').next().unwrap().split_whitespace().collect();
                f[11].parse::<f64>().unwrap() / 100.0
            };
            let n = 100;
            let t0 = utime();
            let w0 = std::time::Instant::now();
            for _ in 0..n {
                black_box(sim.run());
            }
            eprintln!(
                "{label}: cpu {:.2} ms/run, wall {:.2} ms/run",
                (utime() - t0) * 1e3 / n as f64,
                w0.elapsed().as_secs_f64() * 1e3 / n as f64
            );
        }
        g.bench_function(label, |b| b.iter(|| black_box(sim.run())));
        if record {
            // The same run recording into the previous run's storage (Simulator::run_reusing):
            // no allocation, no first-touch page faults.
            let mut buffer = sim.run().trajectory;
            g.bench_function("record_reused_buffer", |b| {
                b.iter(|| {
                    let r = sim.run_reusing(std::mem::take(&mut buffer));
                    black_box(&r.metrics);
                    buffer = r.trajectory;
                })
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
