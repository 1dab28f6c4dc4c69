//! Criterion benchmarks of the buffeting response (issue 13 item 8): one direction of the
//! Bjørnafjord bridge with 100 modes, the committed 128-bin equal-area grid and the full
//! self-excited forces (`6dof`), with the model, its modes and the grid prepared outside
//! the timed closure; the same with the frequency-dependent pontoon hydrodynamics of the
//! shipped BEM database (issue 22 item 5: the default since then) and its stability guard
//! alone; the 4096-bin uniform reference; and the scaling in bins and modes.
//!
//! Run one group at a time on a shared machine, e.g.
//! `cargo bench --bench response -- direction_280_128`.

use criterion::{criterion_group, criterion_main, Criterion};
use skewwind::coefficients;
use skewwind::formulation::{self, Section};
use skewwind::response::cli::GRID_128;
use skewwind::response::hydro::{parse_hydro, SHIPPED};
use skewwind::response::{
    assemble, guard, modal_matrices, run_direction, Aero, BridgeBase, Coupling, FrequencyGrid,
    HydroDamping, RunConfig, Variant, Weights,
};

fn bench_response(c: &mut Criterion) {
    let base = BridgeBase::thesis(400).unwrap_or_else(|e| panic!("bridge: {e}"));
    let full = base
        .problem(HydroDamping { zeta: 0.0 })
        .unwrap_or_else(|e| panic!("problem: {e}"));
    let problem = full.truncated(100).unwrap_or_else(|e| panic!("{e}"));
    let model = coefficients::load("bjornafjord-constrained").unwrap_or_else(|e| panic!("{e}"));
    let aero = Aero {
        formulation: formulation::default_formulation(),
        model: model.as_ref(),
        section: Section::default(),
        variant: Variant::Full6,
    };
    let grid = FrequencyGrid::from_csv(GRID_128, "grid", Weights::Author)
        .unwrap_or_else(|e| panic!("{e}"));
    let cfg = |grid: FrequencyGrid| RunConfig {
        wind: skewwind::wind::TABLE12,
        inclination: 0.0,
        grid,
        check_grid: false,
        coupling: Coupling::Cqc,
        spectra_nodes: Vec::new(),
        allow_unstable: true,
    };
    let mut g = c.benchmark_group("response");
    g.sample_size(10);
    let c128 = cfg(grid);
    // the default model: the shipped database, frequency-dependent (eq. 179)
    let hm = parse_hydro("frequency-dependent", 0.0, 1.0, 1025.0, SHIPPED)
        .unwrap_or_else(|e| panic!("hydro: {e}"));
    let base_fd = BridgeBase::with_hydro(100, &hm).unwrap_or_else(|e| panic!("bridge: {e}"));
    let problem_fd = base_fd
        .problem_with(&hm)
        .unwrap_or_else(|e| panic!("problem: {e}"));
    g.bench_function("direction_280_128_equal_area_6dof_fd", |b| {
        b.iter(|| {
            std::hint::black_box(
                run_direction(&problem_fd, &aero, &c128, 280.0).map(|r| r.sigma[100][1]),
            )
        })
    });
    {
        let beta_g = skewwind::wind::cardinal_to_beta_g(280.0).unwrap_or_else(|e| panic!("{e}"));
        let t = skewwind::wind::t_gs_gw(beta_g.to_radians(), 0.0);
        let asm = assemble(&problem_fd, &aero, &skewwind::wind::TABLE12, &t)
            .unwrap_or_else(|e| panic!("{e}"));
        let modal = modal_matrices(&problem_fd, &asm, Coupling::Cqc);
        let h = problem_fd
            .hydro
            .as_deref()
            .unwrap_or_else(|| panic!("no hydro"));
        g.bench_function("guard_280_fd", |b| {
            b.iter(|| {
                std::hint::black_box(
                    guard::check_frequency_dependent(&modal, &problem_fd.base.structural, 33.4, h)
                        .map(|m| m.min_zeta),
                )
            })
        });
    }
    g.bench_function("direction_280_128_equal_area_6dof", |b| {
        b.iter(|| {
            std::hint::black_box(
                run_direction(&problem, &aero, &c128, 280.0).map(|r| r.sigma[100][1]),
            )
        })
    });
    let c4096 =
        cfg(FrequencyGrid::uniform(0.002, 0.5, 4096, Weights::Author)
            .unwrap_or_else(|e| panic!("{e}")));
    g.bench_function("direction_280_4096_uniform_6dof", |b| {
        b.iter(|| {
            std::hint::black_box(
                run_direction(&problem, &aero, &c4096, 280.0).map(|r| r.sigma[100][1]),
            )
        })
    });
    for k in [64usize, 256, 1024] {
        let ck = cfg(FrequencyGrid::uniform(0.002, 0.5, k, Weights::Author)
            .unwrap_or_else(|e| panic!("{e}")));
        g.bench_function(format!("bins_{k}_modes_100"), |b| {
            b.iter(|| {
                std::hint::black_box(
                    run_direction(&problem, &aero, &ck, 280.0).map(|r| r.sigma[100][1]),
                )
            })
        });
    }
    let c128 = cfg(FrequencyGrid::from_csv(GRID_128, "grid", Weights::Author)
        .unwrap_or_else(|e| panic!("{e}")));
    for n in [25usize, 50, 200, 400] {
        let p = full.truncated(n).unwrap_or_else(|e| panic!("{e}"));
        g.bench_function(format!("bins_128_modes_{n}"), |b| {
            b.iter(|| {
                std::hint::black_box(
                    run_direction(&p, &aero, &c128, 280.0).map(|r| r.sigma[100][1]),
                )
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench_response);
criterion_main!(benches);
