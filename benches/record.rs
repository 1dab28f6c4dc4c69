//! The batch record function over 10⁴ points (`record::grid`, rayon on every core): the
//! pure-Rust side of the Python package's speed figure (issue #18; the README's "From
//! Python" benchmark row). `python/benchmarks/bench_matrices.py` times the same points
//! through `skewwind.matrices` and through the CLI.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use skewwind::coefficients;
use skewwind::formulation;
use skewwind::record::{grid, Point};
use std::hint::black_box;

/// The benchmark's points: β = −90° … 90° (100 values) × θ = −10° … 10° (100 values),
/// U = 30 m/s — the grid `bench_matrices.py` passes to `skewwind.matrices`.
fn points() -> Vec<Point> {
    let mut pts = Vec::with_capacity(10_000);
    for i in 0..100 {
        for j in 0..100 {
            let beta = -90.0 + 180.0 * f64::from(i) / 99.0;
            let theta = -10.0 + 20.0 * f64::from(j) / 99.0;
            pts.push(Point::new(beta, theta, 30.0));
        }
    }
    pts
}

fn record_grid(c: &mut Criterion) {
    let f = formulation::by_id("costa3d").expect("costa3d");
    let model = coefficients::load("example").expect("example model");
    let pts = points();
    let mut g = c.benchmark_group("record_grid");
    g.sample_size(10);
    g.throughput(Throughput::Elements(pts.len() as u64));
    g.bench_function("grid_1e4_costa3d_example", |b| {
        b.iter(|| {
            let r = grid(f, model.as_ref(), black_box(&pts));
            assert!(r.iter().all(Result::is_ok));
            r
        })
    });
    g.bench_function("grid_1e4_costa3d_example_plus_serde_value", |b| {
        b.iter(|| {
            let r = grid(f, model.as_ref(), black_box(&pts));
            r.into_iter()
                .map(|m| serde_json::to_value(m.expect("valid point")).expect("json"))
                .collect::<Vec<_>>()
        })
    });
    g.finish();
}

criterion_group!(benches, record_grid);
criterion_main!(benches);
