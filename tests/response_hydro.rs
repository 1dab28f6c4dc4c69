//! The response with pontoon hydrodynamics from a database (issue 22 item 3;
//! `derivations/response.md` § 18), on the Bjørnafjord model with synthetic databases whose
//! answers are known:
//!
//! * the modal projection $`\sum_{ij}B_{ij}G_{ij}`$ equals $`\Phi^TC_{Hydro}\Phi`$ of the global
//!   assembly of the same pontoon damping (`BridgeModel::hydrodynamic_damping`, a second route);
//! * a frequency-independent database with the calibrated added mass and no damping
//!   reproduces the constant model, fixed-period and frequency-dependent alike;
//! * a frequency-independent damping gives the same response added per bin as in the basis;
//! * the frequency dependence is used: radiation damping in pontoon pitch (bridge torsion)
//!   at the torsional mode's 0.19 Hz stabilises the 280° run that flutters without it, and the
//!   same damping at 0.01–0.1 Hz does not.

use faer::Mat;
use nalgebra::Matrix6;
use skewwind::bridge::hydro_db::HydroDatabase;
use skewwind::coefficients;
use skewwind::formulation::{self, Section};
use skewwind::response::guard::GuardStatus;
use skewwind::response::hydro::{HydroModel, ModalHydro};
use skewwind::response::{
    self, Aero, BridgeBase, Coupling, FrequencyGrid, HydroDamping, RunConfig, Variant, Weights,
};
use skewwind::wind::TABLE12;
use std::sync::Arc;

const MODES: usize = 40;

/// costa3d with `6dof` on `model`: the runs of this file.
fn aero_of(model: &dyn coefficients::DynModel) -> Aero<'_> {
    Aero {
        formulation: formulation::by_id("costa3d").unwrap(),
        model,
        section: Section::default(),
        variant: Variant::Full6,
    }
}

/// The shipped database, frequency-dependent (the default `--hydro`).
fn shipped_fd() -> HydroModel {
    skewwind::response::hydro::parse_hydro(
        "frequency-dependent",
        0.0,
        1.0,
        1025.0,
        skewwind::response::hydro::SHIPPED,
    )
    .unwrap()
}

fn mat_json(m: &Matrix6<f64>) -> String {
    let rows: Vec<String> = (0..6)
        .map(|i| {
            let r: Vec<String> = (0..6).map(|j| format!("{:e}", m[(i, j)])).collect();
            format!("[{}]", r.join(","))
        })
        .collect();
    format!("[{}]", rows.join(","))
}

/// A database on 0.001–1 Hz (log-spaced) with A(ω) = `a`, B(ω) = `b(f)` (f in Hz).
fn database(a: Matrix6<f64>, b: &dyn Fn(f64) -> Matrix6<f64>) -> Arc<HydroDatabase> {
    let f: Vec<f64> = (0..=60)
        .map(|k| 10f64.powf(-3.0 + 3.0 * k as f64 / 60.0))
        .collect();
    let tau = std::f64::consts::TAU;
    let text = format!(
        r#"{{"format": "skewwind-hydro", "version": 1, "dofs": ["x","y","z","rx","ry","rz"],
  "omega_rad_s": [{}], "added_mass": [{}], "damping": [{}]}}"#,
        f.iter()
            .map(|x| format!("{:e}", tau * x))
            .collect::<Vec<_>>()
            .join(","),
        f.iter().map(|_| mat_json(&a)).collect::<Vec<_>>().join(","),
        f.iter()
            .map(|x| mat_json(&b(*x)))
            .collect::<Vec<_>>()
            .join(",")
    );
    Arc::new(HydroDatabase::from_json_str(&text, "synthetic.json").unwrap())
}

fn calibrated() -> Matrix6<f64> {
    let base = BridgeBase::thesis(1).unwrap();
    Matrix6::from_diagonal(&nalgebra::Vector6::from(base.model.hydro.added_mass))
}

fn cfg(allow: bool) -> RunConfig {
    RunConfig {
        wind: TABLE12,
        inclination: 0.0,
        grid: FrequencyGrid::uniform(0.002, 0.5, 200, Weights::Author).unwrap(),
        check_grid: false,
        coupling: Coupling::Cqc,
        spectra_nodes: Vec::new(),
        allow_unstable: allow,
    }
}

fn max_rel(a: &[[f64; 6]], b: &[[f64; 6]]) -> f64 {
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| {
            x.iter()
                .zip(y)
                .map(|(p, q)| (p - q).abs() / q.abs().max(1e-30))
        })
        .fold(0.0, f64::max)
}

fn run(base: &BridgeBase, hm: &HydroModel, dir: f64, allow: bool) -> response::DirectionResult {
    let model = coefficients::load("bjornafjord-constrained").unwrap();
    let aero = aero_of(model.as_ref());
    let p = base.problem_with(hm).unwrap();
    response::run_direction(&p, &aero, &cfg(allow), dir).unwrap()
}

#[test]
fn the_modal_projection_equals_the_global_assembly_of_the_same_damping() {
    let mut base = BridgeBase::thesis(MODES).unwrap();
    let b = [3e5, 4e5, 6e6, 2e8, 9e9, 1e8];
    base.model.hydro.potential_damping = b;
    let c = base.model.hydrodynamic_damping();
    let sh = &base.modes.shapes;
    let n = MODES;
    let cphi = Mat::from_fn(c.nrows(), n, |i, k| {
        (0..c.ncols()).map(|j| c[(i, j)] * sh[(j, k)]).sum::<f64>()
    });
    let want = Mat::from_fn(n, n, |k, l| {
        (0..c.nrows())
            .map(|i| sh[(i, k)] * cphi[(i, l)])
            .sum::<f64>()
    });
    let g = &base.model.geometry;
    let rows: Vec<Mat<f64>> = (0..g.n_pontoons())
        .map(|q| {
            let node = g.pontoon_node_index(q);
            Mat::from_fn(6, n, |d, k| sh[(6 * node + d, k)])
        })
        .collect();
    let db = database(calibrated(), &|_| Matrix6::zeros());
    let mh = ModalHydro::new(db, &rows, &g.pontoon_frames, calibrated()).unwrap();
    let got = mh.project(&Matrix6::from_diagonal(&nalgebra::Vector6::from(b)));
    let scale = (0..n).map(|k| want[(k, k)].abs()).fold(0.0, f64::max);
    let err = (0..n)
        .flat_map(|i| (0..n).map(move |j| (i, j)))
        .map(|(i, j)| (got[(i, j)] - want[(i, j)]).abs())
        .fold(0.0, f64::max);
    assert!(scale > 0.0 && err < 1e-10 * scale, "{err:e} of {scale:e}");
}

#[test]
fn a_frequency_independent_database_reproduces_the_constant_model_and_adds_damping_alike() {
    let constant = HydroModel::Constant(HydroDamping { zeta: 0.0 });
    let base_c = BridgeBase::with_hydro(MODES, &constant).unwrap();
    let r_c = run(&base_c, &constant, 340.0, false);
    let db0 = database(calibrated(), &|_| Matrix6::zeros());
    for hm in [
        HydroModel::FixedPeriods(db0.clone()),
        HydroModel::FrequencyDependent(db0.clone()),
    ] {
        let base = BridgeBase::with_hydro(MODES, &hm).unwrap();
        let r = run(&base, &hm, 340.0, false);
        let e = max_rel(&r.sigma, &r_c.sigma);
        assert!(e < 1e-8, "{}: {e:e}", hm.label());
        assert!((r.stability.min_zeta - r_c.stability.min_zeta).abs() < 1e-9);
    }
    // a constant damping: in the basis (fixed periods) or per bin (frequency-dependent)
    let b = Matrix6::from_diagonal(&nalgebra::Vector6::new(3e5, 4e5, 6e6, 2e8, 9e9, 1e8));
    let db1 = database(calibrated(), &|_| b);
    let fp = HydroModel::FixedPeriods(db1.clone());
    let fd = HydroModel::FrequencyDependent(db1);
    let base = BridgeBase::with_hydro(MODES, &fp).unwrap();
    let (r1, r2) = (run(&base, &fp, 340.0, false), run(&base, &fd, 340.0, false));
    let e = max_rel(&r2.sigma, &r1.sigma);
    assert!(e < 1e-8, "{e:e}");
    // and it changes the response (the check can fail)
    assert!(max_rel(&r1.sigma, &r_c.sigma) > 1e-3);
    // the p-k refined least damping equals the constant system's (B does not depend on ω)
    assert!(
        (r2.stability.min_zeta - r1.stability.min_zeta).abs() < 1e-6,
        "{} vs {}",
        r2.stability.min_zeta,
        r1.stability.min_zeta
    );
}

#[test]
fn radiation_damping_at_the_torsional_frequency_stabilises_the_run_and_elsewhere_does_not() {
    let constant = HydroModel::Constant(HydroDamping { zeta: 0.0 });
    let base = BridgeBase::with_hydro(MODES, &constant).unwrap();
    assert_eq!(
        run(&base, &constant, 280.0, true).stability.status,
        GuardStatus::Unstable
    );
    // pontoon pitch (bridge torsion) and heave damping, in a band
    let band = |lo: f64, hi: f64| {
        move |f: f64| {
            let on = if f >= lo && f <= hi { 1.0 } else { 0.0 };
            Matrix6::from_diagonal(&nalgebra::Vector6::new(
                0.0,
                0.0,
                2e6 * on,
                0.0,
                3e9 * on,
                0.0,
            ))
        }
    };
    let hi_band = band(0.15, 0.25);
    let lo_band = band(0.01, 0.1);
    let fd_hi = HydroModel::FrequencyDependent(database(calibrated(), &hi_band));
    let fd_lo = HydroModel::FrequencyDependent(database(calibrated(), &lo_band));
    let base_fd = BridgeBase::with_hydro(MODES, &fd_hi).unwrap();
    let r_hi = run(&base_fd, &fd_hi, 280.0, true);
    let r_lo = run(&base_fd, &fd_lo, 280.0, true);
    assert_ne!(
        r_hi.stability.status,
        GuardStatus::Unstable,
        "{}",
        r_hi.stability.describe()
    );
    assert!(r_hi.stability.min_zeta > 0.0);
    assert_eq!(
        r_lo.stability.status,
        GuardStatus::Unstable,
        "{}",
        r_lo.stability.describe()
    );
    // refused without --allow-unstable, with a critical speed below 33.4 m/s
    let model = coefficients::load("bjornafjord-constrained").unwrap();
    let aero = aero_of(model.as_ref());
    let p = base_fd.problem_with(&fd_lo).unwrap();
    let e = response::run_direction(&p, &aero, &cfg(false), 280.0).unwrap_err();
    let c = r_lo.stability.critical.expect("a critical speed");
    assert!(c.u < TABLE12.u && c.u > 20.0, "{}", c.u);
    assert!(e.to_string().contains("critical speed"), "{e}");
}

/// The guard's p-k screening (`guard::fd_least_damped` with `screened`) refines in full only
/// the candidates whose one-sided Rayleigh estimate is near the least; on the shipped
/// database it must give the same least damped root as refining every candidate, at the
/// run's speed and at U/0.85 on the ray, and it must skip some candidates (or it tests
/// nothing). Checked on 100 modes over 36 directions with `examples/fd_phases.rs --compare`
/// (104 of 108 cases equal to the last digit; the 4 others, at 50 m/s, leave the table
/// in both).
#[test]
fn the_screened_p_k_finds_the_same_least_damped_root_as_refining_every_candidate() {
    let hm = shipped_fd();
    let base = BridgeBase::with_hydro(MODES, &hm).unwrap();
    let p = base.problem_with(&hm).unwrap();
    let h = p.hydro.as_deref().expect("frequency-dependent problem");
    let model = coefficients::load("bjornafjord-constrained").unwrap();
    let aero = aero_of(model.as_ref());
    let mut skipped = 0;
    for dir in [280.0, 100.0, 340.0, 10.0] {
        let bg = skewwind::wind::cardinal_to_beta_g(dir).unwrap();
        let t = skewwind::wind::t_gs_gw(bg.to_radians(), 0.0);
        let asm = response::assemble(&p, &aero, &TABLE12, &t).unwrap();
        let run = response::modal_matrices(&p, &asm, Coupling::Cqc);
        let qs = response::guard::ray(&run, &p.base.structural, TABLE12.u).unwrap();
        for u in [TABLE12.u, TABLE12.u / 0.85] {
            let m = qs.at(u);
            let ((z1, l1, k1), c1) = response::guard::fd_least_damped_counted(&m, h, true).unwrap();
            let ((z0, l0, k0), c0) =
                response::guard::fd_least_damped_counted(&m, h, false).unwrap();
            let (cands, refined, cands0, refined0) =
                (c1.candidates, c1.refined, c0.candidates, c0.refined);
            assert_eq!(c1.outside_table, 0, "{dir}° at {u} m/s");
            assert_eq!(cands, cands0);
            assert_eq!(refined0, cands0, "the reference refines every candidate");
            assert!(refined <= cands);
            skipped += cands - refined;
            assert_eq!(k1, k0, "{dir}° at {u} m/s: least damped mode");
            assert!(
                (z1 - z0).abs() <= 1e-12 && (l1 - l0).norm() <= 1e-9 * l0.norm(),
                "{dir}° at {u} m/s: screened {z1:e} {l1}, every candidate {z0:e} {l0}"
            );
        }
    }
    assert!(
        skipped > 20,
        "the screening skipped only {skipped} candidates"
    );
}

/// `stability --hydro frequency-dependent` (the p-k scan of `guard::fd_critical`): with a
/// frequency-independent database holding the calibrated added mass and no damping it must
/// find the constant model's critical speed (the mode tracker of `stability::direction`) at
/// 280°, flutter of the same mode; with the database's damping in the torsional band it must
/// find the run stable past that speed.
#[test]
fn the_frequency_dependent_stability_search_finds_the_constant_models_critical_speed() {
    use skewwind::modal::{SearchOptions, Stability};
    use skewwind::stability::direction::analyse_direction;
    let model = coefficients::load("bjornafjord-constrained").unwrap();
    let aero = aero_of(model.as_ref());
    let opt = SearchOptions {
        u_max: 60.0,
        du: 1.0,
        u_tol: 1e-4,
    };
    let constant = HydroModel::Constant(HydroDamping { zeta: 0.0 });
    let base_c = BridgeBase::with_hydro(MODES, &constant).unwrap();
    let p_c = base_c.problem_with(&constant).unwrap();
    let r_c = analyse_direction(&p_c, &aero, 280.0, &opt).unwrap();
    assert!(r_c.hydro_pk.is_none());
    let Stability::Unstable(c_c) = &r_c.stability else {
        panic!("the constant model is stable at 280°: {:?}", r_c.stability)
    };
    assert!((25.0..40.0).contains(&c_c.u), "{}", c_c.u);
    let fd0 = HydroModel::FrequencyDependent(database(calibrated(), &|_| Matrix6::zeros()));
    let base0 = BridgeBase::with_hydro(MODES, &fd0).unwrap();
    let p0 = base0.problem_with(&fd0).unwrap();
    let r0 = analyse_direction(&p0, &aero, 280.0, &opt).unwrap();
    let s0 = r0.hydro_pk.as_ref().expect("the p-k search ran");
    assert_eq!(s0.beyond_table, 0, "the synthetic table covers 0.001–1 Hz");
    let Stability::Unstable(c0) = &r0.stability else {
        panic!("the p-k search found 280° stable: {:?}", r0.stability)
    };
    assert!(
        (c0.u - c_c.u).abs() < 1e-3,
        "p-k {} m/s, tracker {} m/s",
        c0.u,
        c_c.u
    );
    assert_eq!(c0.root.dominant().0, c_c.root.dominant().0);
    assert!((c0.frequency_hz() - c_c.frequency_hz()).abs() < 1e-3 * c_c.frequency_hz());
    // the least damping curve crosses zero at the critical speed
    let last = s0.curve.last().unwrap();
    assert!(
        last.1 <= 0.0 && last.0 >= c0.u && last.0 - c0.u <= 1.0,
        "{last:?}"
    );
    // pontoon pitch and heave damping at the torsional mode's band moves it past c_c.u
    let hi_band = |f: f64| {
        let bump = (-((f - 0.19) / 0.04).powi(2)).exp();
        Matrix6::from_diagonal(&nalgebra::Vector6::new(
            0.0,
            0.0,
            2e6 * bump,
            0.0,
            2e9 * bump,
            0.0,
        ))
    };
    let fd_hi = HydroModel::FrequencyDependent(database(calibrated(), &hi_band));
    let base_hi = BridgeBase::with_hydro(MODES, &fd_hi).unwrap();
    let p_hi = base_hi.problem_with(&fd_hi).unwrap();
    let r_hi = analyse_direction(&p_hi, &aero, 280.0, &opt).unwrap();
    let u_hi = r_hi.stability.critical_u().unwrap_or(f64::INFINITY);
    assert!(u_hi > c_c.u + 2.0, "{u_hi} against {}", c_c.u);
}

/// A root whose p-k refinement leaves the database's frequencies is judged on the start
/// system (never on extrapolated matrices) and counted: a table ending at 0.21 Hz (it must
/// hold the fixed periods, 5 s at most) under 60 modes reaching above it.
#[test]
fn a_root_leaving_the_table_is_judged_on_the_start_system_and_counted() {
    let f: Vec<f64> = (0..=30)
        .map(|k| 10f64.powf(-3.0 + 0.21f64.log10().mul_add(1.0, 3.0) * k as f64 / 30.0))
        .collect();
    let a = calibrated();
    let text = format!(
        r#"{{"format": "skewwind-hydro", "version": 1, "dofs": ["x","y","z","rx","ry","rz"],
  "omega_rad_s": [{}], "added_mass": [{}], "damping": [{}]}}"#,
        f.iter()
            .map(|x| format!("{:e}", std::f64::consts::TAU * x))
            .collect::<Vec<_>>()
            .join(","),
        f.iter().map(|_| mat_json(&a)).collect::<Vec<_>>().join(","),
        f.iter()
            .map(|_| mat_json(&Matrix6::zeros()))
            .collect::<Vec<_>>()
            .join(",")
    );
    let db = Arc::new(HydroDatabase::from_json_str(&text, "short.json").unwrap());
    let hm = HydroModel::FrequencyDependent(db);
    let base = BridgeBase::with_hydro(60, &hm).unwrap();
    let top = base.modes.omega2.last().unwrap().sqrt() / std::f64::consts::TAU;
    assert!(top > 0.21, "mode 60 at {top} Hz");
    let p = base.problem_with(&hm).unwrap();
    let h = p.hydro.as_deref().unwrap();
    let ((z, _, _), c) =
        response::guard::fd_least_damped_counted(&p.base.structural, h, false).unwrap();
    assert!(c.outside_table > 0, "{c:?}");
    assert!(c.outside_table <= c.refined);
    // no damping and the basis' own added mass: every root is the structural one, so the
    // least damping equals the start system's
    let start = skewwind::modal::eigen::state_eigen(&p.base.structural).unwrap();
    let z0 = start.iter().map(|r| r.zeta()).fold(f64::INFINITY, f64::min);
    assert!((z - z0).abs() < 1e-9, "{z} against {z0}");
}

/// Table 9's cut-offs above the database's 0.7 Hz are not run with frequency-dependent
/// hydrodynamics (never extrapolated), each with its reason; the others are.
#[test]
fn table_9_rows_beyond_the_database_are_not_run_and_say_why() {
    let hm = shipped_fd();
    let base = BridgeBase::with_hydro(4, &hm).unwrap();
    let p = base.problem_with(&hm).unwrap();
    let model = coefficients::load("bjornafjord-constrained").unwrap();
    let aero = aero_of(model.as_ref());
    let rows =
        response::sensitivity::run(9, &p, &aero, &cfg(true), Weights::Author, &|_, _| {}).unwrap();
    assert_eq!(rows.len(), 6);
    for r in &rows {
        if r.value > 0.7 {
            assert!(
                r.ours.iter().all(|x| x.is_nan()),
                "{}: {:?}",
                r.value,
                r.ours
            );
            let n = r.note.as_deref().unwrap_or("");
            assert!(n.contains("pontoon_bem.json") && n.contains("0.7"), "{n}");
        } else {
            assert!(r.note.is_none(), "{}: {:?}", r.value, r.note);
            assert!(
                r.ours.iter().all(|x| x.is_finite() && *x > 0.0),
                "{:?}",
                r.ours
            );
        }
    }
    let md = response::sensitivity::to_markdown(9, &rows);
    assert!(
        md.contains("Not run, 0.75:") && md.contains("Not run, 2:"),
        "{md}"
    );
}
