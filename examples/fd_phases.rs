//! Where the time of one frequency-dependent direction goes (issue 22 item 5): the
//! assembly, the stability guard and the spectral integration, timed apart (wall clock,
//! one thread; a rough profile beside the criterion benchmark `response/direction_280_128_fd`).
use skewwind::coefficients;
use skewwind::formulation::{self, Section};
use skewwind::response::cli::GRID_128;
use skewwind::response::hydro::{parse_hydro, SHIPPED};
use skewwind::response::{
    assemble, guard, modal_matrices, solve, Aero, BridgeBase, Coupling, FrequencyGrid, Variant,
    Weights,
};
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let hm = parse_hydro("frequency-dependent", 0.0, 1.0, 1025.0, SHIPPED)?;
    let t0 = Instant::now();
    let base = BridgeBase::with_hydro(100, &hm)?;
    let problem = base.problem_with(&hm)?;
    println!("base + problem: {:.3} s", t0.elapsed().as_secs_f64());
    let model = coefficients::load("bjornafjord-constrained")?;
    let aero = Aero {
        formulation: formulation::default_formulation(),
        model: model.as_ref(),
        section: Section::default(),
        variant: Variant::Full6,
    };
    let grid = FrequencyGrid::from_csv(GRID_128, "grid", Weights::Author)?;
    let beta_g = skewwind::wind::cardinal_to_beta_g(280.0)?;
    let t = skewwind::wind::t_gs_gw(beta_g.to_radians(), 0.0);
    let reps = 3;
    let t0 = Instant::now();
    let mut asm = None;
    for _ in 0..reps {
        asm = Some(assemble(&problem, &aero, &skewwind::wind::TABLE12, &t)?);
    }
    let asm = asm.ok_or("no assembly")?;
    println!(
        "assemble: {:.3} s",
        t0.elapsed().as_secs_f64() / reps as f64
    );
    let modal = modal_matrices(&problem, &asm, Coupling::Cqc);
    let h = problem.hydro.as_deref().ok_or("no hydro")?;
    let t0 = Instant::now();
    for _ in 0..reps {
        guard::check_frequency_dependent(&modal, &problem.base.structural, 33.4, h)?;
    }
    println!("guard: {:.3} s", t0.elapsed().as_secs_f64() / reps as f64);
    let t0 = Instant::now();
    for _ in 0..reps {
        guard::check(&modal, &problem.base.structural, 33.4)?;
    }
    println!(
        "guard (constant-matrix check, for scale): {:.3} s",
        t0.elapsed().as_secs_f64() / reps as f64
    );
    let t0 = Instant::now();
    for _ in 0..reps {
        guard::fd_least_damped(&modal, h, false)?;
    }
    println!(
        "least damped, every candidate refined: {:.3} s",
        t0.elapsed().as_secs_f64() / reps as f64
    );
    let t0 = Instant::now();
    for _ in 0..reps {
        guard::fd_least_damped(&modal, h, true)?;
    }
    println!(
        "least damped, screened: {:.3} s",
        t0.elapsed().as_secs_f64() / reps as f64
    );
    if std::env::args().any(|a| a == "--compare") {
        let mut worst: f64 = 0.0;
        for d in (0..36).map(|k| 10.0 * k as f64) {
            let bg = skewwind::wind::cardinal_to_beta_g(d)?;
            let tt = skewwind::wind::t_gs_gw(bg.to_radians(), 0.0);
            let a2 = assemble(&problem, &aero, &skewwind::wind::TABLE12, &tt)?;
            let m2 = modal_matrices(&problem, &a2, Coupling::Cqc);
            let qs = guard::ray(&m2, &problem.base.structural, 33.4)?;
            for u in [33.4, 33.4 / 0.85, 50.0] {
                let mm = qs.at(u);
                let (r1, r0) = (
                    guard::fd_least_damped(&mm, h, true),
                    guard::fd_least_damped(&mm, h, false),
                );
                let (Ok((z1, _, k1)), Ok((z0, _, k0))) = (&r1, &r0) else {
                    println!(
                        "dir {d} U {u:.2}: screened {:?} exhaustive {:?}",
                        r1.map(|r| r.0),
                        r0.map(|r| r.0)
                    );
                    continue;
                };
                worst = worst.max((z1 - z0).abs());
                println!("dir {d} U {u:.2}: screened {z1:.6e} (mode {k1}) exhaustive {z0:.6e} (mode {k0})");
            }
        }
        println!("worst |dzeta| {worst:e}");
    }
    // `--critical D1,D2,…`: the least damping ratio along the quasi-steady ray at each
    // direction (5 m/s steps to 90 m/s, then a bisection of the first sign change), with the
    // frequency-dependent hydrodynamics (the stability page's figure)
    if let Some(pos) = std::env::args().position(|a| a == "--critical") {
        let list = std::env::args()
            .nth(pos + 1)
            .ok_or("--critical needs directions")?;
        for d in list.split(',') {
            let d: f64 = d.parse()?;
            let bg = skewwind::wind::cardinal_to_beta_g(d)?;
            let tt = skewwind::wind::t_gs_gw(bg.to_radians(), 0.0);
            let a2 = assemble(&problem, &aero, &skewwind::wind::TABLE12, &tt)?;
            let m2 = modal_matrices(&problem, &a2, Coupling::Cqc);
            let qs = guard::ray(&m2, &problem.base.structural, 33.4)?;
            let z = |u: f64| guard::fd_least_damped(&qs.at(u), h, true);
            let mut prev = 30.0;
            let mut found = None;
            let mut u = 35.0;
            while u <= 90.0 {
                match z(u) {
                    Ok((zz, l, k)) => {
                        println!(
                            "dir {d} U {u}: zeta {zz:.4e} mode {k} f {:.4} Hz",
                            l.im.abs() / std::f64::consts::TAU
                        );
                        if zz <= 0.0 {
                            found = Some((prev, u));
                            break;
                        }
                    }
                    Err(e) => {
                        println!("dir {d} U {u}: {e}");
                        break;
                    }
                }
                prev = u;
                u += 5.0;
            }
            if let Some((mut lo, mut hi)) = found {
                for _ in 0..20 {
                    let mid = 0.5 * (lo + hi);
                    if z(mid)?.0 <= 0.0 {
                        hi = mid
                    } else {
                        lo = mid
                    }
                }
                let (_, l, k) = z(hi)?;
                println!(
                    "dir {d}: U_cr = {hi:.2} m/s, mode {k}, {:.4} Hz",
                    l.im.abs() / std::f64::consts::TAU
                );
            } else {
                println!("dir {d}: no crossing found up to {prev} m/s");
            }
        }
    }
    let load = |f: f64, out: &mut faer::Mat<f64>| asm.load.fill(f, out);
    let t0 = Instant::now();
    for _ in 0..reps {
        solve::integrate_with(&modal, Some(h), &grid, &load, None)?;
    }
    println!(
        "integrate (fd): {:.3} s",
        t0.elapsed().as_secs_f64() / reps as f64
    );
    let t0 = Instant::now();
    for _ in 0..reps {
        solve::integrate_with(&modal, None, &grid, &load, None)?;
    }
    println!(
        "integrate (no hydro increments): {:.3} s",
        t0.elapsed().as_secs_f64() / reps as f64
    );
    Ok(())
}
