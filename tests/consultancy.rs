//! The consultancy model (seed 002) on the formulation interface: its frames, readings,
//! coefficient mapping, non-linear model and printed linear forms over the whole domain;
//! the relations to costa3d; the error table (golden) against an independent prediction;
//! the CLI record; bad input; and proof that the checks can fail.

use nalgebra::{Matrix2, Matrix3, Matrix6x3, Vector3};
use num_dual::DualNum;
use proptest::prelude::*;
use skewwind::audit::{self, rel_err, Run, Sample, Status};
use skewwind::coefficients::{load, DynModel, Polynomial};
use skewwind::formulation::consultancy::{
    self, checks, frames, table, Projected, Reading, CONSULTANCY, CONSULTANCY_NORMAL_PLANE,
};
use skewwind::formulation::{
    by_id, costa3d, kinematics, ActiveInputs, DynFormulation, Section, SelfExcited, Setting,
};
use skewwind::frames::{normal_plane::side, r_x, r_y, r_z, MeanWind};
use skewwind::Error;
use std::f64::consts::PI;
use std::process::Command;

mod common;
use common::sample_strategy;

fn setting<'a>(model: &'a dyn DynModel, beta: f64, theta: f64, u: f64) -> Setting<'a> {
    Setting {
        wind: MeanWind::from_degrees(beta, theta, u).unwrap(),
        section: Section::default(),
        model,
    }
}

fn orientation(a: f64, b: f64, g: f64) -> Matrix3<f64> {
    r_z(a) * r_y(b) * r_x(g)
}

/// Whether a reading other than the default is well-conditioned at the sample.
fn conditioned(r: Reading, s: &Sample) -> bool {
    r == Reading::Inclination || s.wind.beta().cos().abs() >= checks::VARIANT_MIN_COS_BETA
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Every check of every reading holds at random points: the printed form within τ, or,
    /// for a declared erratum, its correction.
    #[test]
    fn every_consultancy_check_holds_over_the_domain(s in sample_strategy()) {
        for r in Reading::ALL {
            for check in checks::for_reading(r) {
                if !matches!(check.run, Run::MeanWind(_)) {
                    continue; // the draws check runs in the audit test below
                }
                if let Some(m) = check.at(&s).unwrap() {
                    let e = if check.erratum.is_some() { m.corrected.unwrap() } else { m.printed };
                    prop_assert!(e <= check.tolerance, "{} at {}: {:e}", check.id, s.label(), e);
                }
            }
        }
    }

    /// The non-linear model built literally in G (printed rotations, ψ rules, the reading's
    /// angles from U_N) equals the Ls/Gw force, for every reading and a random element, at
    /// finite turbulence.
    #[test]
    fn the_literal_g_construction_is_the_ls_force(
        s in sample_strategy(),
        a in -PI..PI, b in -1.2f64..1.2, g in -PI..PI,
        k in 0.0f64..0.2,
    ) {
        let st = s.setting();
        let t = orientation(a, b, g);
        let turb = s.direction * (k * s.wind.u());
        for r in Reading::ALL {
            if !conditioned(r, &s) {
                continue;
            }
            let lit = frames::force_gw_literal(&st, r, &t, &turb);
            let ls = consultancy::force_gw_turbulence(&st, r, &turb);
            match (lit, ls) {
                (Ok(x), Ok(y)) => prop_assert!(rel_err(x.as_slice(), y.as_slice()) < 1e-10, "{r} at {}", s.label()),
                // the turbulent wind crossed the normal plane: both refuse it
                (Err(Error::OutsideDomain { .. }), Err(Error::OutsideDomain { .. })) => {}
                (x, y) => prop_assert!(false, "{r}: {x:?} vs {y:?}"),
            }
        }
    }

    /// Reading invariance: the four readings change the coordinates of the coefficient
    /// functions, not the physical coefficient, so the non-linear force and its Jacobian are
    /// the same; only the printed form differs.
    #[test]
    fn the_non_linear_model_does_not_depend_on_the_reading(s in sample_strategy()) {
        let st = s.setting();
        let j0 = consultancy::a_b_gw_jacobian(&st, Reading::Inclination).unwrap();
        let f0 = consultancy::mean_force_gw(&st, Reading::Inclination).unwrap();
        for r in Reading::ALL {
            if !conditioned(r, &s) {
                continue;
            }
            let j = consultancy::a_b_gw_jacobian(&st, r).unwrap();
            let f = consultancy::mean_force_gw(&st, r).unwrap();
            prop_assert!(rel_err(j.as_slice(), j0.as_slice()) < 1e-10, "{r}");
            prop_assert!(rel_err(f.as_slice(), f0.as_slice()) < 1e-12, "{r}");
        }
    }

    /// The second route to the exact Jacobian: Costa's eq 90 evaluated on the projected Ls
    /// model T_LsLw P T_LwLs C_Ls; and the comparison hook for costa3d: Costa's A_b minus the
    /// consultancy's is eq 90 on the part the 2D assumption drops (eq 90 is linear in the jet).
    #[test]
    fn the_exact_jacobian_is_eq90_of_the_projected_model(s in sample_strategy()) {
        let st = s.setting();
        let p = Projected::new(s.model.as_ref());
        let sp = Setting { model: &p, ..st };
        let j = CONSULTANCY.a_b_gw_jacobian(&st).unwrap();
        let e90 = costa3d::a_b_gw_printed(&sp).unwrap();
        prop_assert!(rel_err(j.as_slice(), e90.as_slice()) < 1e-10);
        let full = kinematics::c_gw_jet(&st).unwrap();
        let proj = kinematics::c_gw_jet(&sp).unwrap();
        let dropped = skewwind::coefficients::Jet {
            c: full.c - proj.c,
            d_beta: full.d_beta - proj.d_beta,
            d_theta: full.d_theta - proj.d_theta,
        };
        let diff = costa3d::a_b_gw_jacobian(&st).unwrap() - j;
        let pred = kinematics::a_b_gw_from_jet(&st, &dropped);
        prop_assert!((diff - pred).norm() <= 1e-10 * costa3d::a_b_gw_jacobian(&st).unwrap().norm());
        // the projection leaves exactly C_Yv = C_rXu = C_rZw = 0 in the wind system
        for k in [1usize, 3, 5] {
            prop_assert!(proj.c[k].abs() <= 1e-12 * proj.c.norm());
        }
    }

    /// Relative wind and node rotation: the motion Jacobians of the non-linear model are the
    /// quasi-steady damping -A_b and Costa's eq 101 on the projected model (not reported:
    /// the report neglects the self-excited forces).
    #[test]
    fn the_motion_jacobians_are_those_of_the_projected_model(s in sample_strategy()) {
        let st = s.setting();
        let lin = CONSULTANCY.linearise(&st).unwrap();
        let p = Projected::new(s.model.as_ref());
        let sp = Setting { model: &p, ..st };
        let ad = costa3d::motion::a_delta_gw_printed(&sp).unwrap();
        prop_assert!(rel_err(lin.a_delta.as_slice(), ad.as_slice()) < 1e-10);
        let mut add = nalgebra::Matrix6::zeros();
        add.fixed_view_mut::<6, 3>(0, 0).copy_from(&(-lin.a_b));
        prop_assert!(rel_err(lin.a_deltadot.as_slice(), add.as_slice()) < 1e-12);
        prop_assert!(rel_err(lin.a_b.as_slice(), CONSULTANCY.a_b_gw_jacobian(&st).unwrap().as_slice()) < 1e-12);
    }

    /// The closed-form J_R of each reading equals the AD Jacobian of its angles in Costa's
    /// (θ, β), and the inverse map returns Costa's angles.
    #[test]
    fn reading_angles_their_jacobians_and_inverses(s in sample_strategy()) {
        use nalgebra::SVector;
        let (b, t) = (s.wind.beta(), s.wind.theta());
        let sd = side(b);
        for r in Reading::ALL {
            if !conditioned(r, &s) {
                continue;
            }
            let (_, jac) = skewwind::scalar::jacobian::<2, 2, _>(
                |x: SVector<num_dual::DualSVec64<2>, 2>| {
                    // x = (θ, β); the unit wind of that direction in Ls
                    let (st, ct) = (x[0].sin(), x[0].cos());
                    let u = Vector3::new(-ct * x[1].sin(), ct * x[1].cos(), st);
                    r.angles(&u, sd).map(|(al, be)| SVector::<_, 2>::new(al, be))
                },
                &SVector::<f64, 2>::new(t, b),
            ).unwrap();
            let closed = r.jacobian_closed(b, t);
            prop_assert!((jac - closed).norm() <= 1e-11 * closed.norm(), "{r}: {jac} vs {closed}");
            let u = s.wind.t_ls_gw() * Vector3::new(1.0, 0.0, 0.0);
            let (al, be) = r.angles(&u, sd).unwrap();
            let (bc, tc) = r.to_costa(al, be, sd).unwrap();
            prop_assert!((bc - b).abs() < 1e-12 && (tc - t).abs() < 1e-12, "{r}: ({bc}, {tc}) vs ({b}, {t})");
        }
    }
}

/// An independent J_R (not the library's): the Sec. 4 closed forms.
fn j_r(r: Reading, beta: f64, theta: f64) -> Matrix2<f64> {
    let sgn = if beta.cos() >= 0.0 { 1.0 } else { -1.0 };
    let d2 = (theta.cos() * beta.cos()).powi(2) + theta.sin().powi(2);
    let a = match r {
        Reading::NormalPlane | Reading::NormalPlaneSweep => [
            beta.cos().abs() / d2,
            sgn * beta.sin() * theta.sin() * theta.cos() / d2,
        ],
        _ => [1.0, 0.0],
    };
    let b = match r {
        Reading::InclinationSweep | Reading::NormalPlaneSweep => [
            -sgn * theta.sin() * beta.sin() / d2.sqrt(),
            theta.cos() * beta.cos().abs() / d2.sqrt(),
        ],
        _ => [0.0, 1.0],
    };
    Matrix2::new(a[0], a[1], b[0], b[1])
}

/// The printed − exact difference predicted by the derivation (Sec. 6) and the exact
/// matrix by Costa's eq 90 on the projected model, both in coefficient units (B = 1,
/// ½ρU = 1), from costa3d's eqs 85–87 jet: nothing of the consultancy module but the
/// projection.
fn predicted(r: Reading, st: &Setting) -> (Matrix6x3<f64>, Matrix6x3<f64>) {
    let p = Projected::new(st.model);
    let sp = Setting { model: &p, ..*st };
    let jet = kinematics::c_gw_jet(&sp).unwrap();
    let (b, t) = (st.wind.beta(), st.wind.theta());
    let jinv = j_r(r, b, t).try_inverse().unwrap();
    let mut d = Matrix6x3::zeros();
    for k in [0usize, 2, 4] {
        let g = nalgebra::RowVector2::new(jet.d_theta[k], jet.d_beta[k]) * jinv;
        d[(k, 2)] = g[0] - jet.d_theta[k];
        d[(k, 1)] = g[1] - jet.d_beta[k] / t.cos();
    }
    d[(1, 1)] = jet.c[2] * t.tan();
    d[(5, 1)] = -jet.c[4] * t.tan();
    let q = 0.5 * st.section.rho() * st.wind.u();
    let bb = st.section.b();
    let mut e = costa3d::a_b_gw_printed(&sp).unwrap() / q;
    for row in 0..6 {
        let k = if row < 3 { bb } else { bb * bb };
        for col in 0..3 {
            e[(row, col)] /= k;
        }
    }
    (d, e)
}

/// At θ = 0 the printed model is exact under the inclination readings; under the
/// normal-plane readings its w-column slopes carry |cos β| (Sec. 6): the four readings
/// compared entry by entry.
#[test]
fn the_four_readings_at_theta_zero() {
    let m = Polynomial::example().unwrap();
    for beta in [0.0, 20.0, 45.0, 70.0, 135.0, -160.0] {
        let st = setting(&m, beta, 0.0, 30.0);
        let j = CONSULTANCY.a_b_gw_jacobian(&st).unwrap();
        for r in Reading::ALL {
            let p = consultancy::a_b_gw_closed_form(&st, r).unwrap();
            let err = rel_err(p.as_slice(), j.as_slice());
            if r.normal_plane_alpha() && beta != 0.0 {
                // the lift slope: printed |cos β| ∂θ c_Z + c_X against exact ∂θ c_Z + c_X
                let jet = consultancy::c_fm_jet(&st, Reading::Inclination).unwrap();
                let q = 0.5 * st.section.rho() * 30.0;
                let cb = beta.to_radians().cos().abs();
                let want = q * (cb * jet.d_alpha[2] + jet.c[0]);
                assert!(
                    (p[(2, 2)] - want).abs() <= 1e-10 * want.abs(),
                    "{r} β {beta}"
                );
                assert!(err > 1e-3, "{r} β {beta}: {err:e}");
            } else {
                assert!(err < 1e-12, "{r} β {beta}: {err:e}");
            }
        }
    }
}

/// At θ ≠ 0 no reading makes the printed model exact: the roll entries are the same for all.
#[test]
fn no_reading_is_exact_at_theta_nonzero() {
    let m = Polynomial::example().unwrap();
    for beta in [0.0, 30.0, 150.0] {
        let st = setting(&m, beta, 5.0, 30.0);
        let j = CONSULTANCY.a_b_gw_jacobian(&st).unwrap();
        let jet = consultancy::c_fm_jet(&st, Reading::Inclination).unwrap();
        let q = 0.5 * st.section.rho() * 30.0;
        let t5 = 5f64.to_radians().tan();
        for r in Reading::ALL {
            let p = consultancy::a_b_gw_closed_form(&st, r).unwrap();
            let d = p - j;
            assert!((d[(1, 1)] - q * jet.c[2] * t5).abs() <= 1e-9 * q * jet.c[2].abs());
            assert!((d[(5, 1)] + q * jet.c[4] * t5).abs() <= 1e-9 * q * jet.c[4].abs());
        }
    }
}

/// The error tables: every number equals the independent prediction (eq 90 on the
/// projected model and the Sec. 6 difference with an independent J_R).
#[test]
fn error_table_numbers_equal_the_prediction() {
    let mut cells = 0;
    for (name, r, table) in table::all_tables().unwrap() {
        let model = load(name).unwrap();
        for c in table {
            let st = setting(model.as_ref(), c.beta_deg, c.theta_deg, table::TABLE_U);
            if r != Reading::Inclination && c.beta_deg == 90.0 {
                assert!(c.error.is_err(), "{name} {r} β 90 is undefined");
                continue;
            }
            let e = c.error.as_ref().unwrap();
            let (d, ex) = predicted(r, &st);
            let frob = d.norm() / ex.norm();
            assert!(
                (e.frobenius - frob).abs() <= 1e-9 * frob + 1e-14,
                "{name} {r} {c:?}: {frob:e}"
            );
            match e.worst {
                None => assert!(frob < table::EXACT_BELOW * 10.0, "{name} {r} {c:?}"),
                Some((col, share, w)) => {
                    let dmax = d.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
                    let dw = d[(w.row, w.col)];
                    assert!(dw.abs() >= dmax * (1.0 - 1e-9), "{name} {r} {c:?}");
                    assert!(
                        ((w.printed - w.exact) - dw).abs() <= 1e-9 * dmax,
                        "{name} {r} {c:?}"
                    );
                    assert!(
                        (w.exact - ex[(w.row, w.col)]).abs() <= 1e-9 * ex.norm(),
                        "{name} {r} {c:?}"
                    );
                    let share_p = d.column(col).norm() / ex.norm();
                    assert!(
                        (share - share_p).abs() <= 1e-9 * share_p,
                        "{name} {r} {c:?}"
                    );
                    let best = (0..3).map(|k| d.column(k).norm()).fold(0.0_f64, f64::max);
                    assert!(d.column(col).norm() >= best * (1.0 - 1e-9));
                }
            }
            cells += 1;
        }
    }
    // 2 models × (65 + 3 × 60) defined cells
    assert_eq!(cells, 2 * (65 + 3 * 60));
}

#[test]
fn error_table_golden() {
    let text = table::golden_text().unwrap();
    assert_eq!(
        text.lines().filter(|l| l.starts_with("beta=")).count(),
        2 * 4 * 65
    );
    let mut s = insta::Settings::clone_current();
    s.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/golden"));
    s.set_prepend_module_to_snapshot(false);
    s.bind(|| insta::assert_snapshot!("consultancy_error_table", text));
}

/// Static W is Costa's Gw; the explicit node-angle form of ψ3 equals the vector form.
#[test]
fn static_w_is_gw_and_the_third_rotation_has_its_explicit_form() {
    for (b, t) in [
        (0.0, 0.0),
        (37.0, -12.0),
        (-150.0, 60.0),
        (90.0, 5.0),
        (180.0, -79.0),
    ] {
        let w = MeanWind::from_degrees(b, t, 20.0).unwrap();
        assert!((consultancy::t_gw_w(&w) - Matrix3::identity()).norm() < 1e-14);
        let st_model = Polynomial::example().unwrap();
        let st = Setting {
            wind: w,
            section: Section::default(),
            model: &st_model,
        };
        assert!(
            (DynFormulation::t_gw_native(&CONSULTANCY, &st).unwrap() - Matrix3::identity()).norm()
                < 1e-14
        );
    }
    for k in 0..50 {
        let x = k as f64;
        let phi = [
            (0.7 * x).sin() * 3.0,
            0.3 + (x * 0.37).cos().abs() * 2.5,
            (1.3 * x).cos() * 3.0,
        ];
        let (p1, p2) = ((0.9 * x).cos() * 3.0, (0.5 * x).sin() * 1.4);
        let t_gn = frames::t_g_n(phi).transpose();
        let x_n = t_gn.column(0).into_owned();
        let psi3 = frames::third_rotation_angle(p1, p2, &x_n).unwrap();
        let (s2, c2) = phi[1].sin_cos();
        let (s3, c3) = phi[2].sin_cos();
        let dl = phi[0] - p1;
        let e1 = c2 * c3 * dl.sin() + s3 * dl.cos();
        let e2 = -p2.sin() * (c2 * c3 * dl.cos() - s3 * dl.sin()) - p2.cos() * s2 * c3;
        let explicit = (-e1).atan2(e2);
        let d = (psi3 - explicit + PI).rem_euclid(2.0 * PI) - PI;
        assert!(d.abs() < 1e-12, "{psi3} vs {explicit}");
        // Y_W ⊥ x_N and Z_W · x_N > 0
        let t_gw = frames::t_g_w([p1, p2, psi3]).transpose();
        assert!(t_gw.column(1).dot(&x_n).abs() < 1e-14);
        assert!(t_gw.column(2).dot(&x_n) > 0.0);
    }
}

/// Drag is normalised by H (S3.2-1): C_D scales as B/H and the force does not change.
#[test]
fn the_force_does_not_depend_on_h_and_c_d_scales_as_b_over_h() {
    let m = Polynomial::example().unwrap();
    let base = setting(&m, 25.0, 3.0, 30.0);
    let tall = Setting {
        section: Section::new(1.25, 31.0, 7.0).unwrap(),
        ..base
    };
    let a = Vector3::new(2.0, -3.0, 1.5);
    for r in Reading::ALL {
        let f1 = consultancy::force_gw_turbulence(&base, r, &a).unwrap();
        let f2 = consultancy::force_gw_turbulence(&tall, r, &a).unwrap();
        assert!(rel_err(f2.as_slice(), f1.as_slice()) < 1e-14);
    }
    let (b, t) = (25f64.to_radians(), 3f64.to_radians());
    let c1 = consultancy::c_dlm_costa(&base, b, t).unwrap();
    let c2 = consultancy::c_dlm_costa(&tall, b, t).unwrap();
    assert!(
        (c1[0] / c2[0] - 2.0).abs() < 1e-14,
        "C_D halves when H doubles"
    );
    assert_eq!((c1[1], c1[2]), (c2[1], c2[2]));
    // and C_D = (B/H) C_Xu of Costa's wind-system drag
    let clw = skewwind::coefficients::c_lw(&m, b, t).unwrap();
    assert!((c1[0] - clw[0] * 31.0 / 3.5).abs() < 1e-14);
    // the dimensional vector: [H C_D, 0, B C_L, 0, B² C_M, 0] = P B C_Lw
    let cf = consultancy::c_fm_from_dlm(&base.section, &c1);
    let want = [31.0 * clw[0], 0.0, 31.0 * clw[2], 0.0, 961.0 * clw[4], 0.0];
    assert!(rel_err(cf.as_slice(), &want) < 1e-14);
}

/// The interface: ids, variants, declared inputs, self-excited forces neglected.
#[test]
fn the_formulations_and_their_declarations() {
    let ids = skewwind::formulation::ids();
    for r in Reading::ALL {
        let id = if r == Reading::Inclination {
            "consultancy".to_string()
        } else {
            format!("consultancy-{}", r.id())
        };
        assert!(ids.contains(&id.as_str()), "{id}");
        let f = by_id(&id).unwrap();
        let i = f.info();
        assert_eq!(i.source, "consultancy");
        assert_eq!(
            i.variant_of,
            (r != Reading::Inclination).then_some("consultancy")
        );
        assert_eq!(i.inputs, ActiveInputs::QuasiStatic);
        assert!(matches!(i.self_excited, SelfExcited::Neglected(why) if why.contains("Sec. 2.5")));
        assert_eq!(consultancy::of(r).reading(), r);
    }
    let Err(e) = by_id("consultancy-normal") else {
        panic!("an unknown variant was found")
    };
    assert!(matches!(e, Error::UnknownFormulation { .. }));
    let msg = e.to_string();
    assert!(
        msg.contains("consultancy-normal-plane") && msg.contains("consultancy-inclination-sweep"),
        "{msg}"
    );
}

/// Bad input: a typed error, never a panic or a NaN.
#[test]
fn bad_input_is_a_clear_error() {
    let m = Polynomial::example().unwrap();
    // a variant at β = ±90°, where its reading is undefined
    let st = setting(&m, 90.0, 2.0, 30.0);
    for f in [
        &CONSULTANCY_NORMAL_PLANE as &dyn DynFormulation,
        &consultancy::CONSULTANCY_NORMAL_PLANE_SWEEP,
    ] {
        let e = f.a_b_gw_jacobian(&st).unwrap_err();
        assert!(matches!(e, Error::OutsideDomain { .. }), "{e}");
        assert!(e.to_string().contains("undefined"), "{e}");
    }
    assert!(CONSULTANCY.a_b_gw_jacobian(&st).is_ok());
    // θ = ±90° and U = 0 are refused before any formulation sees them
    assert!(MeanWind::from_degrees(0.0, 90.0, 30.0).is_err());
    assert!(MeanWind::from_degrees(0.0, 0.0, 0.0).is_err());
    // the inverse of inclination-sweep off the wind's range
    let e = Reading::InclinationSweep
        .to_costa(1.2, 1.0, 1.0)
        .unwrap_err();
    assert!(matches!(e, Error::OutsideDomain { .. }), "{e}");
    // a wind on the other side of the normal plane
    assert!(Reading::NormalPlane
        .angles(&Vector3::new(0.1, -1.0, 0.0), 1.0)
        .is_err());
    // frames
    assert!(matches!(
        frames::wind_rotation_angles(&Vector3::new(0.0, 0.0, 3.0)),
        Err(Error::VerticalWind)
    ));
    assert!(matches!(
        frames::wind_rotation_angles(&Vector3::<f64>::zeros()),
        Err(Error::ZeroWind)
    ));
    assert!(matches!(
        frames::wind_rotation_angles(&Vector3::new(f64::NAN, 0.0, 1.0)),
        Err(Error::NonFinite { .. })
    ));
    let z = Vector3::new(0.0, 0.0, 1.0);
    assert!(matches!(
        frames::third_rotation_angle(0.3, PI / 2.0, &z),
        Err(Error::VerticalWind)
    ));
    assert!(matches!(
        frames::wind_axes(&Vector3::new(0.0, 0.0, 2.0), &z),
        Err(Error::VerticalWind)
    ));
    assert!(matches!(
        frames::node_angles(&r_y(PI / 2.0)),
        Err(Error::Invalid(_))
    ));
}

/// The checks can fail: mutations of the printed forms are caught.
#[test]
fn mutations_are_caught() {
    let m = Polynomial::example().unwrap();
    let st = setting(&m, 30.0, 7.0, 30.0);
    let j = CONSULTANCY.a_b_gw_jacobian(&st).unwrap();
    // the derived form without 1/cos θ, or without the roll terms, is not the Jacobian
    let d = consultancy::a_b_w_derived(&st).unwrap();
    assert!(rel_err(d.as_slice(), j.as_slice()) < 1e-12);
    let ct = 7f64.to_radians().cos();
    let mut no_sec = d;
    for k in [0usize, 2, 4] {
        no_sec[(k, 1)] *= ct;
    }
    assert!(rel_err(no_sec.as_slice(), j.as_slice()) > 1e-5);
    let mut no_roll = d;
    no_roll[(5, 1)] = 0.0;
    assert!(rel_err(no_roll.as_slice(), j.as_slice()) > 1e-4);
    // with the node system's sign of the second rotation, X_W is not the wind
    let u_g = Vector3::new(3.0, -4.0, 2.0);
    let (p1, p2) = frames::wind_rotation_angles(&u_g).unwrap();
    let good = frames::t_g_w([p1, p2, 0.4]) * u_g;
    let bad = frames::t_2w(0.4) * frames::t_12_node(p2) * frames::t_g1(p1) * u_g;
    assert!((good - Vector3::new(u_g.norm(), 0.0, 0.0)).norm() < 1e-14);
    assert!((bad - Vector3::new(u_g.norm(), 0.0, 0.0)).norm() > 1.0);
    // a wrong sign in S2.2.1-3 breaks the intrinsic Z-Y-Z form
    let phi = [0.3, 1.1, -0.7];
    let intrinsic = (r_z(phi[0]) * r_y(phi[1]) * r_z(phi[2])).transpose();
    assert!((frames::t_g_n(phi) - intrinsic).norm() < 1e-14);
    let flipped = frames::t_2n(phi[2]) * frames::t_12_wind(phi[1]) * frames::t_g1(phi[0]);
    assert!((flipped - intrinsic).norm() > 0.1);
}

#[test]
fn the_audit_passes_with_the_declared_statuses() {
    let set = audit::SampleSet::new(audit::sample::DEFAULT_SEED, 48).unwrap();
    let cs: Vec<_> = Reading::ALL
        .iter()
        .flat_map(|r| checks::for_reading(*r).iter())
        .collect();
    for r in audit::run_checks(&cs, &set.samples, &set.draws) {
        let expected = if r.check.erratum.is_some() {
            Status::Erratum
        } else {
            Status::Exact
        };
        assert_eq!(r.status, expected, "{}: {:?}", r.check.id, r.errors);
        // a variant's checks audit nothing: the register speaks for the adopted reading
        if !r.check.id.starts_with("consultancy.") {
            assert!(r.check.audits.is_empty(), "{}", r.check.id);
        }
        // every refuted row passes at θ = 0 and fails at some θ ≠ 0 sample
        if r.check.erratum.is_some() {
            assert!(r.max_printed > 1e-3, "{}", r.check.id);
        }
    }
}

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_skewwind"))
        .args(args)
        .output()
        .expect("binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn rows(v: &serde_json::Value) -> Matrix6x3<f64> {
    let mut m = Matrix6x3::zeros();
    for (r, row) in v.as_array().unwrap().iter().enumerate() {
        for (c, x) in row.as_array().unwrap().iter().enumerate() {
            m[(r, c)] = x.as_f64().unwrap();
        }
    }
    m
}

/// `matrices --formulation consultancy`: the printed linear model as `A_b_Gw_closed_form`,
/// the exact Jacobian of its non-linear model as `A_b_Gw_jacobian`, the motion matrices and
/// flutter derivatives null with the reason; the printed F_Y, v entry off by q C_FZ tan θ.
#[test]
fn matrices_cli_gives_the_printed_and_the_exact_model() {
    let (code, out, err) = run(&[
        "matrices",
        "--beta",
        "30",
        "--theta",
        "5",
        "--u",
        "30",
        "--coefficients",
        "example",
        "--formulation",
        "consultancy",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["formulation"], "consultancy");
    let m = Polynomial::example().unwrap();
    let st = setting(&m, 30.0, 5.0, 30.0);
    let p = rows(&v["A_b_Gw_closed_form"]);
    let j = rows(&v["A_b_Gw_jacobian"]);
    let p_lib = consultancy::a_b_gw_closed_form(&st, Reading::Inclination).unwrap();
    let j_lib = consultancy::a_b_gw_jacobian(&st, Reading::Inclination).unwrap();
    assert!(rel_err(p.as_slice(), p_lib.as_slice()) < 1e-15);
    assert!(rel_err(j.as_slice(), j_lib.as_slice()) < 1e-15);
    let jet = consultancy::c_fm_jet(&st, Reading::Inclination).unwrap();
    let q = 0.5 * 1.25 * 30.0;
    let want = q * jet.c[2] * 5f64.to_radians().tan();
    assert!(((p - j)[(1, 1)] - want).abs() <= 1e-9 * want.abs());
    for key in [
        "A_delta_Gw_jacobian",
        "A_delta_Gw_closed_form",
        "A_deltadot_Gw_jacobian",
        "A_deltadot_Gw_closed_form",
        "flutter_derivatives",
    ] {
        assert!(v[key].is_null(), "{key}");
        assert!(
            v["notes"][key].as_str().unwrap().contains("self-excited"),
            "{key}"
        );
    }
    // at θ = 0 the printed model is the exact one
    let (_, out0, _) = run(&[
        "matrices",
        "--beta",
        "30",
        "--theta",
        "0",
        "--u",
        "30",
        "--coefficients",
        "example",
        "--formulation",
        "consultancy",
    ]);
    let v0: serde_json::Value = serde_json::from_str(&out0).unwrap();
    let (p0, j0) = (
        rows(&v0["A_b_Gw_closed_form"]),
        rows(&v0["A_b_Gw_jacobian"]),
    );
    assert!(rel_err(p0.as_slice(), j0.as_slice()) < 1e-12);
}

#[test]
fn an_unknown_variant_is_a_clear_cli_error() {
    let (code, out, err) = run(&[
        "matrices",
        "--beta",
        "30",
        "--theta",
        "5",
        "--u",
        "30",
        "--coefficients",
        "example",
        "--formulation",
        "consultancy-normal",
    ]);
    assert_eq!(code, 2, "{out}");
    assert!(
        err.contains("unknown formulation") && err.contains("consultancy-normal-plane"),
        "{err}"
    );
    // a variant outside its domain
    let (code, _, err) = run(&[
        "matrices",
        "--beta",
        "90",
        "--theta",
        "5",
        "--u",
        "30",
        "--coefficients",
        "example",
        "--formulation",
        "consultancy-normal-plane",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("undefined"), "{err}");
}

/// The printed forms of S2.3.2-6, -7 and -12, retyped from seed 002 (lines 121, 123, 137)
/// with literal numbers and evaluated here, at a finite turbulence, against the library's
/// printed-form functions: the checks compare them with the exact forms only to first
/// order at a = 0, so this pins what they cannot see (the value of the atan forms and the
/// second-order entries of the left form, e.g. −Sβ′Sα′).
#[test]
fn the_printed_atan_forms_and_t_wp_w_at_a_hand_computed_point() {
    let m = Polynomial::example().unwrap();
    let st = setting(&m, 30.0, 7.0, 30.0);
    let a = Vector3::new(2.0, -3.0, 1.5);
    // line 121: α′ = atan(w/(U+u)) ≈ w/U, U = 30, (u, v, w) = (2, −3, 1.5)
    let (alpha_atan, alpha_lin) = consultancy::alpha_prime_printed(&st, &a);
    assert!((alpha_atan - (1.5f64 / 32.0).atan()).abs() < 1e-15);
    assert!((alpha_atan - 0.046_840_712_915_969_654).abs() < 1e-15);
    assert!((alpha_lin - 0.05).abs() < 1e-15);
    // line 123: β′ = atan(v/(U+u)) ≈ v/U
    let (beta_atan, beta_lin) = consultancy::beta_prime_printed(&st, &a);
    assert!((beta_atan - (-3.0f64 / 32.0).atan()).abs() < 1e-15);
    assert!((beta_atan + 0.093_476_781_158_589_47).abs() < 1e-15);
    assert!((beta_lin + 0.1).abs() < 1e-15);
    // line 137, left: [Cβ′Cα′, −Sβ′, −Cβ′Sα′; Sβ′Cα′, Cβ′, −Sβ′Sα′; Sα′, 0, Cα′] at
    // α′ = 0.3, β′ = −0.2
    let (sa, ca) = (0.3f64.sin(), 0.3f64.cos());
    let (sb, cb) = ((-0.2f64).sin(), (-0.2f64).cos());
    #[rustfmt::skip]
    let left = Matrix3::new(
        cb * ca, -sb, -cb * sa,
        sb * ca, cb, -sb * sa,
        sa, 0.0, ca,
    );
    let got = consultancy::t_wp_w_printed(0.3, -0.2);
    assert!((got - left).norm() < 1e-15, "{got} vs {left}");
    // the same with the numbers (Cα′ = 0.955336…, Sα′ = 0.295520…, Cβ′ = 0.980067…,
    // Sβ′ = −0.198669…): the (2,3) entry −Sβ′Sα′ = +0.058711…
    assert!((got[(1, 2)] - 0.058_710_801_693_826_52).abs() < 1e-15);
    assert!((got[(0, 0)] - 0.936_293_363_584_199_2).abs() < 1e-15);
    // and it is R_Z(β′) R_Y(−α′) (the register's evidence)
    assert!((got - r_z(-0.2) * r_y(-0.3)).norm() < 1e-15);
    // line 137, right: [1, −v/U, −w/U; v/U, 1, 0; w/U, 0, 1]
    #[rustfmt::skip]
    let right = Matrix3::new(
        1.0, 0.1, -0.05,
        -0.1, 1.0, 0.0,
        0.05, 0.0, 1.0,
    );
    let got = consultancy::t_wp_w_printed_linear(&st, &a);
    assert!((got - right).norm() < 1e-15, "{got} vs {right}");
}
