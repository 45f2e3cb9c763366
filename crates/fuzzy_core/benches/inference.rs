//! One evaluation of the paper FIS (fast path and full 30-rule evaluation, f64
//! and f32; the same grid behind the runtime-sized `DynSugenoGrid`) and a batch of
//! 1M evaluations.
//!
//! Inputs cycle through a precomputed array of 1024 pseudo-random points covering
//! the whole universe (both signs of `d`, saturated regions, signed zeros), and
//! pass through `black_box`, so neither the inputs nor the branch pattern are
//! constant.
//!
//! Single evaluations use flat sampling with many short samples (about 3 ms each
//! for a 3 s measurement): on a shared machine a long sample nearly always
//! includes time the benchmark was descheduled, which inflates every sample; with
//! short ones the median is the cost of the evaluation itself.
//!
//! Run: `cargo bench -p fuzzy_core --bench inference -- --warm-up-time 1 --measurement-time 3`

use criterion::measurement::WallTime;
use criterion::{
    criterion_group, criterion_main, BatchSize, BenchmarkGroup, Criterion, SamplingMode, Throughput,
};
use fuzzy_core::{paper_rule_base, DynSugenoGrid, PaperFis};
use std::hint::black_box;

const N: usize = 1024;
const E: f64 = 1.5;
const DM: f64 = 0.05;
const DF: f64 = 0.15;

/// Deterministic xorshift inputs in [-1.3 E, 1.3 E] x [-1.3 Df, 1.3 Df].
fn inputs(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut s = 0x9E37_79B9_7F4A_7C15_u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let mut e = Vec::with_capacity(n);
    let mut d = Vec::with_capacity(n);
    for k in 0..n {
        e.push(1.3 * E * next());
        d.push(match k % 64 {
            0 => 0.0,
            1 => -0.0,
            _ => 1.3 * DF * next(),
        });
    }
    (e, d)
}

fn one_eval<T: num_traits::Float>(
    c: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    fis: PaperFis<T>,
    e: &[T],
    d: &[T],
    full: bool,
) {
    let mut k = 0usize;
    c.bench_function(name, |b| {
        b.iter(|| {
            k = (k + 1) & (N - 1);
            let fis = black_box(&fis);
            let (x, y) = (black_box(e[k]), black_box(d[k]));
            if full {
                fis.eval_full(x, y)
            } else {
                fis.eval(x, y)
            }
        })
    });
}

fn bench(c: &mut Criterion) {
    let (e, d) = inputs(N);
    let e32: Vec<f32> = e.iter().map(|&x| x as f32).collect();
    let d32: Vec<f32> = d.iter().map(|&x| x as f32).collect();
    let fis = paper_rule_base(E, DM, DF).unwrap();
    let fis32 = paper_rule_base(E as f32, DM as f32, DF as f32).unwrap();

    let mut single = c.benchmark_group("paper_fis");
    single.sampling_mode(SamplingMode::Flat).sample_size(1000);
    one_eval(&mut single, "fast/f64", fis, &e, &d, false);
    one_eval(&mut single, "fast/f32", fis32, &e32, &d32, false);
    one_eval(&mut single, "full/f64", fis, &e, &d, true);
    one_eval(&mut single, "full/f32", fis32, &e32, &d32, true);
    let mut k = 0usize;
    single.bench_function("grid_generic_fast/f64", |b| {
        b.iter(|| {
            k = (k + 1) & (N - 1);
            black_box(fis.grid()).eval(black_box(e[k]), black_box(d[k]))
        })
    });
    // The same 5 x 6 grid size-erased: one virtual call on top of the engine's.
    let dynamic = DynSugenoGrid::from(*fis.grid());
    let mut k = 0usize;
    single.bench_function("dyn_grid_fast/f64", |b| {
        b.iter(|| {
            k = (k + 1) & (N - 1);
            black_box(&dynamic).eval(black_box(e[k]), black_box(d[k]))
        })
    });
    let mut k = 0usize;
    single.bench_function("dyn_grid_full/f64", |b| {
        b.iter(|| {
            k = (k + 1) & (N - 1);
            black_box(&dynamic).eval_full(black_box(e[k]), black_box(d[k]))
        })
    });
    single.finish();

    let m = 1_000_000;
    let (e, d) = inputs(m);
    let mut out = vec![0.0; m];
    let mut group = c.benchmark_group("paper_fis/batch_1M");
    group.throughput(Throughput::Elements(m as u64));
    group.sample_size(20);
    group.bench_function("eval_slice/f64", |b| {
        b.iter_batched_ref(
            || (),
            |()| {
                black_box(&fis)
                    .eval_slice(black_box(&e), black_box(&d), &mut out)
                    .unwrap();
                black_box(out[m - 1])
            },
            BatchSize::PerIteration,
        )
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
