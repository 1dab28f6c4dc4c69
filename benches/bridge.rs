//! Criterion benchmarks of the floating-bridge model: assembly of K and M
//! (1500 DOFs) and the dense 100-mode eigen-solution (Cholesky reduction +
//! symmetric eigensolver, faer).

use criterion::{criterion_group, criterion_main, Criterion};
use skewwind::bridge::BridgeModel;

fn bench_bridge(c: &mut Criterion) {
    c.bench_function("bridge_assembly", |b| {
        b.iter(|| std::hint::black_box(BridgeModel::thesis().map(|m| m.n_dofs())))
    });
    let model = match BridgeModel::thesis() {
        Ok(m) => m,
        Err(e) => panic!("model: {e}"),
    };
    let mut g = c.benchmark_group("bridge_eigen");
    g.sample_size(10);
    g.bench_function("modes_100", |b| {
        b.iter(|| std::hint::black_box(model.modes(100).map(|m| m.omega2[0])))
    });
    g.finish();
}

criterion_group!(benches, bench_bridge);
criterion_main!(benches);
