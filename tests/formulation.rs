//! The formulation interface: the list, ids and errors, the drivers (Jacobians, Hessians,
//! third derivatives) against independent computations, and the declared active inputs.

use nalgebra::{SMatrix, Vector3};
use proptest::prelude::*;
use skewwind::audit::{rel_err, Sample};
use skewwind::coefficients::load;
use skewwind::formulation::{
    self, by_id, cosine::COSINE, costa3d::COSTA3D, ActiveInputs, DynFormulation, Motion, Setting,
    ALL, MOTION_INPUTS,
};
use skewwind::frames::MeanWind;
use skewwind::Error;

mod common;
use common::sample_strategy;

#[test]
fn the_list_has_unique_ids_and_by_id_finds_each() {
    let ids = formulation::ids();
    assert!(ids.contains(&"costa3d") && ids.contains(&"cosine"));
    let set: std::collections::BTreeSet<_> = ids.iter().collect();
    assert_eq!(set.len(), ids.len());
    for f in ALL {
        assert_eq!(by_id(f.info().id).unwrap().info().id, f.info().id);
        assert!(!f.info().citation.is_empty() && !f.info().reference.is_empty());
    }
    assert_eq!(
        formulation::default_formulation().info().id,
        formulation::DEFAULT_ID
    );
}

#[test]
fn an_unknown_id_lists_the_valid_ones() {
    let Err(e) = by_id("zhu-typo") else {
        panic!("found")
    };
    assert!(matches!(e, Error::UnknownFormulation { .. }));
    let msg = e.to_string();
    for id in formulation::ids() {
        assert!(msg.contains(id), "{msg}");
    }
}

/// Central differences of `f` along stacked input `k` at rest, step `h` (scaled input).
fn central<F: Fn(&Motion<f64>) -> SMatrix<f64, 6, MOTION_INPUTS>>(
    f: F,
    k: usize,
    h: f64,
) -> SMatrix<f64, 6, MOTION_INPUTS> {
    let plus = Motion::from_inputs(|i| if i == k { h } else { 0.0 });
    let minus = Motion::from_inputs(|i| if i == k { -h } else { 0.0 });
    (f(&plus) - f(&minus)) / (2.0 * h)
}

/// The step of input `k` for central differences: 1e-4 of its natural size.
fn step(st: &Setting, k: usize) -> f64 {
    let u = st.wind.u();
    match k {
        0..=2 | 9..=11 => 1e-4 * u,
        _ => 1e-4,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// The Hessian by second-order duals equals central differences of the AD Jacobian
    /// (the Jacobian itself by first-order duals, at the displaced points).
    #[test]
    fn hessian_equals_central_differences_of_the_jacobian(s in sample_strategy()) {
        let st = s.setting();
        let q = COSTA3D.quadratic(&st).unwrap();
        let jac_at = |m: &Motion<f64>| -> SMatrix<f64, 6, MOTION_INPUTS> {
            // The Jacobian at a displaced point, by directional first derivatives.
            let mut j = SMatrix::<f64, 6, MOTION_INPUTS>::zeros();
            for c in 0..MOTION_INPUTS {
                let d = Motion::from_inputs(|i| if i == c { 1.0 } else { 0.0 });
                let [_, d1, _, _] = COSTA3D.along(&st, m, &d).unwrap();
                j.set_column(c, &d1);
            }
            j
        };
        for k in formulation::QUASI_STATIC_INPUTS {
            let h = step(&st, k);
            let fd = central(jac_at, k, h);
            for r in 0..6 {
                let row_ad: Vec<f64> = (0..MOTION_INPUTS).map(|c| q.hessians[r][(k, c)]).collect();
                let row_fd: Vec<f64> = (0..MOTION_INPUTS).map(|c| fd[(r, c)]).collect();
                let scale = q.hessians[r].norm().max(1e-300);
                let err = row_ad.iter().zip(&row_fd).map(|(a, b)| (a - b).powi(2)).sum::<f64>().sqrt() / scale;
                prop_assert!(err < 1e-5, "H[{r}] row {k}: {err:e} at {}", s.label());
            }
        }
        // symmetric, and its Jacobian is the linearisation's
        for r in 0..6 {
            prop_assert!((q.hessians[r] - q.hessians[r].transpose()).norm() <= 1e-12 * q.hessians[r].norm().max(1.0));
        }
        let lin = COSTA3D.linearise(&st).unwrap();
        prop_assert!(rel_err(q.jacobian.as_slice(), lin.stacked().as_slice()) < 1e-13);
    }

    /// The turbulence-only Hessian equals the turbulence block of the full one, and the
    /// fast turbulence path equals the motion force at rest.
    #[test]
    fn turbulence_hessian_and_fast_path(s in sample_strategy()) {
        for f in [&COSTA3D as &dyn DynFormulation, &COSINE] {
            let st = s.setting();
            let qt = f.quadratic_turbulence(&st).unwrap();
            let (f0, j, h) = (qt.f0, qt.jacobian, qt.hessians);
            let q = f.quadratic(&st).unwrap();
            prop_assert!(rel_err(f0.as_slice(), q.f0.as_slice()) < 1e-13);
            let jb = f.a_b_gw_jacobian(&st).unwrap();
            prop_assert!(rel_err(j.as_slice(), jb.as_slice()) < 1e-12);
            for (hr, qr) in h.iter().zip(&q.hessians) {
                let blk = qr.fixed_view::<3, 3>(0, 0).into_owned();
                prop_assert!(rel_err(hr.as_slice(), blk.as_slice()) < 1e-11);
            }
            let a = s.direction * (0.2 * s.wind.u());
            let fast = formulation::kinematics::quasi_steady::aero_force_gw_eq73(&st, &a);
            if f.info().id == "costa3d" {
                let slow = f.force(&st, &Motion::turbulence(a)).unwrap();
                prop_assert!(rel_err(fast.unwrap().as_slice(), slow.as_slice()) < 1e-12);
            }
        }
    }

    /// The third derivative along a direction equals the mixed third derivative with the
    /// direction three times, and central differences of the second.
    #[test]
    fn third_derivatives_agree(s in sample_strategy()) {
        let st = s.setting();
        let d = Motion::turbulence(s.direction * (0.1 * s.wind.u()));
        let rest = Motion::<f64>::rest();
        let [_, _, _, f3] = COSTA3D.along(&st, &rest, &d).unwrap();
        let m3 = COSTA3D.mixed3(&st, &rest, [&d, &d, &d]).unwrap();
        prop_assert!(rel_err(m3.as_slice(), f3.as_slice()) < 1e-12);
        let h = 1e-4;
        let [_, _, f2p, _] = COSTA3D.along(&st, &rest.along(&d, h), &d).unwrap();
        let [_, _, f2m, _] = COSTA3D.along(&st, &rest.along(&d, -h), &d).unwrap();
        let fd = (f2p - f2m) / (2.0 * h);
        prop_assert!((fd - f3).norm() <= 1e-5 * (f3.norm() + 1e-3 * fd.norm().max(1e-30)) + 1e-9, "{} vs {}", fd, f3);
    }

    /// The quasi-static declaration: the 6 undeclared inputs (translations, rotation
    /// rates) leave the force unchanged to first and second order.
    #[test]
    fn undeclared_inputs_do_not_act(s in sample_strategy()) {
        for f in ALL {
            if f.info().inputs != ActiveInputs::QuasiStatic {
                continue;
            }
            // A formulation with a restricted domain (normal: β = 0°, 180°) is taken at the
            // sample's θ and U at β = 0.
            let at0 = MeanWind::new(0.0, s.wind.theta(), s.wind.u()).unwrap();
            let st = match f.validate(&s.setting()) {
                Err(Error::OutsideDomain { .. }) => Setting { wind: at0, ..s.setting() },
                _ => s.setting(),
            };
            let rest = Motion::<f64>::rest();
            let scale = f.linearise(&st).unwrap().stacked().norm();
            for k in (0..MOTION_INPUTS).filter(|k| !formulation::QUASI_STATIC_INPUTS.contains(k)) {
                let d = Motion::from_inputs(|i| if i == k { 1.0 } else { 0.0 });
                let [_, d1, d2, _] = f.along(&st, &rest, &d).unwrap();
                prop_assert!(d1.norm() <= 1e-14 * scale && d2.norm() <= 1e-14 * scale, "{} input {k}", f.info().id);
            }
        }
    }
}

#[test]
fn cosine_refuses_a_cosine_mapped_model_and_accepts_others() {
    let m = load("bjornafjord-cosine").unwrap();
    let st = Setting {
        wind: MeanWind::from_degrees(30.0, 2.0, 30.0).unwrap(),
        section: Default::default(),
        model: m.as_ref(),
    };
    let e = COSINE.a_b_gw_jacobian(&st).unwrap_err().to_string();
    assert!(e.contains("already cosine-mapped"), "{e}");
    assert!(COSTA3D.a_b_gw_jacobian(&st).is_ok());
    let m2 = load("bjornafjord-constrained").unwrap();
    let st2 = Setting {
        model: m2.as_ref(),
        ..st
    };
    assert!(COSINE.a_b_gw_jacobian(&st2).is_ok());
}

/// The cosine formulation is costa3d fed with eq 212's coefficients. The shipped 2D and
/// cosine fits share their β = 0 curves (both are univariate fits of the same five
/// β = 0 points), so costa3d on the cosine-mapped file equals the cosine formulation on
/// the 2D file, everywhere: a check of the mapping that shares no code with it.
#[test]
fn cosine_on_the_2d_fit_is_costa3d_on_the_cosine_fit() {
    let m2d = load("bjornafjord-2d").unwrap();
    let mcos = load("bjornafjord-cosine").unwrap();
    for beta in [0.0, 17.0, 44.0, 89.0, 120.0, -150.0] {
        for theta in [-4.0, 0.0, 2.5] {
            let wind = MeanWind::from_degrees(beta, theta, 30.0).unwrap();
            let a = Setting {
                wind,
                section: Default::default(),
                model: mcos.as_ref(),
            };
            let b = Setting {
                wind,
                section: Default::default(),
                model: m2d.as_ref(),
            };
            let la = COSTA3D.linearise(&a).unwrap();
            let lb = COSINE.linearise(&b).unwrap();
            assert!(
                rel_err(lb.stacked().as_slice(), la.stacked().as_slice()) < 1e-12,
                "β {beta}, θ {theta}"
            );
            let pa = COSTA3D.flutter_printed(&a).unwrap().printed().unwrap();
            let pb = COSINE.flutter_printed(&b).unwrap().printed().unwrap();
            assert!(rel_err(&pb.0, &pa.0) < 1e-12);
        }
    }
}

/// The cosine formulation's printed A_b,Gw (eq 90 with eq 212) equals its AD Jacobian.
#[test]
fn cosine_printed_forms_are_its_jacobians() {
    for (b, t, seed) in [(0.0, 0.1, 3), (0.8, -0.2, 4), (2.9, 0.4, 5)] {
        let z = Sample::trig(b, t, 20.0, seed).unwrap();
        let st = z.setting();
        let j = COSINE.a_b_gw_jacobian(&st).unwrap();
        let p = COSINE.a_b_gw_printed(&st).unwrap().printed().unwrap();
        assert!(rel_err(p.as_slice(), j.as_slice()) < 1e-10);
        let lin = COSINE.linearise(&st).unwrap();
        let pd = COSINE.a_delta_gw_printed(&st).unwrap().printed().unwrap();
        assert!(rel_err(pd.as_slice(), lin.a_delta.as_slice()) < 1e-10);
    }
    let _ = Vector3::<f64>::zeros();
}
