//! Criterion benches of the arm's dynamics and integrators (paper arm).
//!
//! Run: `cargo bench -p arm_dyn --bench dynamics -- --warm-up-time 1 --measurement-time 3`.
//! Goals: forward dynamics <= 40 ns, one RK4 step <= 200 ns (median).

use std::hint::black_box;

use arm_dyn::integrate::rk4::Rk4;
use arm_dyn::integrate::semi_implicit_euler::SemiImplicitEuler;
use arm_dyn::integrate::Integrator;
use arm_dyn::model::arm::TwoLinkArm;
use arm_dyn::{ArmState, Vec2};
use criterion::{criterion_group, criterion_main, Criterion};

fn bench_dynamics(c: &mut Criterion) {
    let arm = TwoLinkArm::paper();
    let q = Vec2::new(1.0, 0.3);
    let qdot = Vec2::new(-0.4, 0.7);
    let tau = Vec2::new(12.0, -3.0);
    let qddot = Vec2::new(0.5, -1.2);
    let state = ArmState::new(q, qdot);
    let h = 1e-3;

    c.bench_function("forward_dynamics_paper", |b| {
        b.iter(|| black_box(&arm).forward_dynamics(black_box(q), black_box(qdot), black_box(tau)))
    });
    c.bench_function("mass_matrix_paper", |b| {
        b.iter(|| black_box(&arm).mass_matrix(black_box(q)))
    });
    c.bench_function("inverse_dynamics_paper", |b| {
        b.iter(|| black_box(&arm).inverse_dynamics(black_box(q), black_box(qdot), black_box(qddot)))
    });
    c.bench_function("rk4_step_paper", |b| {
        b.iter(|| black_box(&arm).step(&Rk4, black_box(&state), black_box(tau), black_box(h)))
    });
    c.bench_function("semi_implicit_euler_step_paper", |b| {
        b.iter(|| {
            black_box(&arm).step(
                &SemiImplicitEuler,
                black_box(&state),
                black_box(tau),
                black_box(h),
            )
        })
    });
    // The same RK4 step through the trait's closure interface, as a simulator calls it.
    c.bench_function("rk4_step_closure_paper", |b| {
        b.iter(|| {
            let arm = black_box(&arm);
            let tau = black_box(tau);
            Rk4.step(black_box(&state), black_box(h), |s| {
                arm.forward_dynamics(s.q, s.qdot, tau)
            })
        })
    });
}

criterion_group!(benches, bench_dynamics);
criterion_main!(benches);
