//! Zhu's formulation (seed 001) and the thesis' Table 1 claims about it: properties over the
//! whole (β, θ) domain, the conversions both ways, the eq 2 range, the relations to the
//! present theory with the size of each difference, the interface, bad input, and mutation
//! tests proving that the checks can fail.

use nalgebra::{Matrix3, Matrix6x3, SVector, Vector3, Vector6};
use num_dual::{DualNum, DualSVec64};
use proptest::prelude::*;
use skewwind::audit::{self, rel_err, SampleSet, Status};
use skewwind::coefficients::{DynModel, Jet, Polynomial};
use skewwind::formulation::costa3d::{self, COSTA3D};
use skewwind::formulation::kinematics;
use skewwind::formulation::scanlan::{FlutterDerivatives, NAMES};
use skewwind::formulation::zhu::checks::{self as zc, CHECKS};
use skewwind::formulation::zhu::flutter::{self as zf, P5Variant};
use skewwind::formulation::zhu::motion as zm;
use skewwind::formulation::zhu::{self, Eq8Reading, ZhuAxes, ZHU, ZHU_P5FIX};
use skewwind::formulation::{by_id, DynFormulation, Form, Motion, Section, Setting};
use skewwind::frames::{t_ls_gw, MeanWind};
use skewwind::scalar::jacobian;
use skewwind::Error;
use std::f64::consts::PI;

mod common;
use common::sample_strategy;

fn deg(x: f64) -> f64 {
    x.to_radians()
}

fn setting(model: &dyn DynModel, beta_deg: f64, theta_deg: f64) -> Setting<'_> {
    Setting {
        wind: MeanWind::from_degrees(beta_deg, theta_deg, 30.0).unwrap(),
        section: Section::default(),
        model,
    }
}

fn p() -> Matrix3<f64> {
    zhu::t_gw_lwbar::<f64>()
}

/// A small sample set: the special points (β = 0°, ±90°, 180°, 45°, −135° at θ = 0°, ±80°,
/// 7°; the example and fitted models) and 40 random ones.
fn small_set() -> SampleSet {
    SampleSet::new(11, 40).unwrap()
}

// ----- every check, over the domain ------------------------------------------------------

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Every mean-wind Zhu check holds at random points with random smooth models: the
    /// exact ones within τ, the documented ones on their corrected side.
    #[test]
    fn every_zhu_check_holds_over_the_domain(s in sample_strategy()) {
        for check in CHECKS {
            let Ok(out) = check.at(&s) else { continue }; // a check that takes draws
            if let Some(m) = out {
                let e = if check.erratum.is_some() { m.corrected.unwrap() } else { m.printed };
                prop_assert!(e <= check.tolerance, "{} at {}: {:e}", check.id, s.label(), e);
            }
        }
    }

    /// Ls → Zhu → Ls is the identity for values and jets, in Costa's angles and in Zhu's own
    /// (both orientations of p), and matches the explicit forms of the Zhu page.
    #[test]
    fn coefficient_conversion_round_trips(s in sample_strategy()) {
        let (b, t) = (s.wind.beta(), s.wind.theta());
        let c = s.model.value(b, t).unwrap();
        let z = zhu::zhu_from_ls(&c, b, t);
        prop_assert!(rel_err(zhu::ls_from_zhu(&z, b, t).as_slice(), c.as_slice()) < 1e-14);
        let ax = zhu::zhu_axes(&s.wind);
        let back = zhu::ls_from_zhu_axes(&z, ax.beta_bar, ax.theta_bar, ax.s);
        prop_assert!(rel_err(back.as_slice(), c.as_slice()) < 1e-13);
        let (sb, cb) = b.sin_cos();
        let (st, ct) = t.sin_cos();
        for o in [0usize, 3] {
            let (x, y, zz) = (c[o], c[o + 1], c[o + 2]);
            let explicit = [
                cb * x + sb * y,
                -sb * ct * x + cb * ct * y + st * zz,
                sb * st * x - cb * st * y + ct * zz,
            ];
            prop_assert!(rel_err(&explicit, &[z[o], z[o + 1], z[o + 2]]) < 1e-13);
        }
        let jl = s.model.jet(b, t).unwrap();
        let jz = zhu::zhu_jet_from_ls(&jl, b, t);
        let jb = zhu::ls_jet_from_zhu(&jz, b, t);
        for (u, v) in [(jb.c, jl.c), (jb.d_beta, jl.d_beta), (jb.d_theta, jl.d_theta)] {
            prop_assert!(rel_err(u.as_slice(), v.as_slice()) < 1e-12);
        }
        // Zhu's jet by AD in his own angles = P6ᵀ of the Gw jet of eqs 85–87
        let ja = zhu::zhu_jet(&s.setting()).unwrap();
        for (u, v) in [(ja.c, jz.c), (ja.d_beta, jz.d_beta), (ja.d_theta, jz.d_theta)] {
            prop_assert!(rel_err(u.as_slice(), v.as_slice()) < 1e-12, "{}", s.label());
        }
    }

    /// Table 1 rows 2 and 5: Lw̄ is Gw relabelled by the constant P for every (β, θ, s), and
    /// T_LrGw is the eq 49 form in Zhu's angles, entry by entry as on the Zhu page.
    #[test]
    fn lwbar_is_gw_relabelled_and_t_lr_gw_is_eq49_in_zhu_angles(s in sample_strategy()) {
        let ax = zhu::zhu_axes(&s.wind);
        prop_assert!((ax.t_gw_lwbar() - p()).norm() < 1e-14);
        let t_ls_lwbar = s.wind.t_ls_gw() * p();
        prop_assert!((s.wind.t_gw_ls() * t_ls_lwbar - p()).norm() < 1e-14);
        prop_assert!((ax.t_lr_gw - t_ls_gw(ax.beta_bar, ax.theta_bar)).norm() < 1e-14);
        let (sb, cb) = ax.beta_bar.sin_cos();
        let (st, ct) = ax.theta_bar.sin_cos();
        let explicit = Matrix3::new(-sb * ct, -cb, sb * st, cb * ct, -sb, -cb * st, st, 0.0, ct);
        prop_assert!((ax.t_lr_gw - explicit).norm() < 1e-14);
        prop_assert!(ax.beta_bar.abs() <= PI / 2.0 + 1e-15);
        prop_assert!(ax.satisfies_eq8_condition());
    }

    /// Table 1 row 4: the instantaneous local wind system is Lw~ relabelled,
    /// T_Lw̄Lw~ = Pᵀ T_GwLw~ P at finite turbulence.
    #[test]
    fn lwtilde_is_lw_relabelled(s in sample_strategy()) {
        let st = s.setting();
        let ax = zhu::zhu_axes(&s.wind);
        let a = s.direction * (0.1 * s.wind.u());
        let ang = zhu::instantaneous_angles(&st, &ax, &a).unwrap();
        let zt = zhu::t_lwbar_lwtilde(&ax, &ang);
        let ct = kinematics::t_gw_lw_exact(&st, &a).unwrap();
        prop_assert!((zt - p().transpose() * ct * p()).norm() < 1e-12, "{}", s.label());
    }

    /// Zhu's s_i linearisation of T_Lw̄Lw~ (Table 1 row 6) is exact to first order for a
    /// general, rolled T_LrGw; for the element's own Gw it is Pᵀ·eq 82·P.
    #[test]
    fn s_i_linearisation_is_exact_to_first_order(s in sample_strategy(), psi in -1.2f64..1.2) {
        let st = s.setting();
        let ax = ZhuAxes::rolled(&s.wind, psi).unwrap();
        let flat = |m: &Matrix3<DualSVec64<3>>| SVector::<DualSVec64<3>, 9>::from_fn(|k, _| m[(k / 3, k % 3)]);
        let (ve, je) = jacobian::<3, 9, Error>(|a| {
            let ang = zhu::instantaneous_angles(&st, &ax, &a)?;
            Ok(flat(&zhu::t_lwbar_lwtilde(&ax, &ang)))
        }, &SVector::zeros()).unwrap();
        let (vp, jp) = jacobian::<3, 9, Error>(|a| {
            Ok(flat(&zhu::t_lwbar_lwtilde_linear(&ax.t_lr_gw, st.wind.u(), &a)))
        }, &SVector::zeros()).unwrap();
        prop_assert!((ve - vp).norm() < 1e-13);
        prop_assert!((je - jp).norm() <= 1e-10 * je.norm().max(1e-300), "{}", s.label());
        let own = zhu::zhu_axes(&s.wind);
        let a = Vector3::new(0.3, -0.7, 0.4);
        let lin = zhu::t_lwbar_lwtilde_linear(&own.t_lr_gw, st.wind.u(), &a);
        let eq82 = p().transpose() * kinematics::t_gw_lw_linear(&st, &a) * p();
        prop_assert!((lin - eq82).norm() < 1e-12);
    }

    /// Zhu's non-linear turbulence force is his own at rest of the element, and his
    /// formulation's Jacobians are the present theory's (the motion part is costa3d's
    /// relative-wind force; the turbulence part equals eq 74, claim a).
    #[test]
    fn zhu_jacobians_are_costa3d_jacobians(s in sample_strategy()) {
        let st = s.setting();
        let a = s.direction * (0.1 * s.wind.u());
        let own = ZHU.force(&st, &Motion::turbulence(a)).unwrap();
        let direct = zhu::aero_force_gw(&st, &zhu::zhu_axes(&s.wind), &a).unwrap();
        prop_assert_eq!(own, direct);
        let lz = ZHU.linearise(&st).unwrap();
        let lc = COSTA3D.linearise(&st).unwrap();
        prop_assert!(rel_err(lz.a_b.as_slice(), lc.a_b.as_slice()) < 1e-12);
        prop_assert!(rel_err(lz.a_delta.as_slice(), lc.a_delta.as_slice()) < 1e-12);
        prop_assert!(rel_err(lz.a_deltadot.as_slice(), lc.a_deltadot.as_slice()) < 1e-12);
        prop_assert!(rel_err(lz.f0.as_slice(), lc.f0.as_slice()) < 1e-13);
    }

    /// The ε map is the half-turn parity of Costa's own closed forms (eqs 109–117):
    /// X*(β̄) ε = X*(β) with the same Gw coefficients.
    #[test]
    fn epsilon_is_the_parity_of_eqs_109_117(s in sample_strategy()) {
        let (b, t) = (s.wind.beta(), s.wind.theta());
        let (bb, sgn) = zhu::beta_bar_exact(b);
        let jet = kinematics::c_gw_jet(&s.setting()).unwrap();
        let at_b = kinematics::closed_form_from_jet(b, t, &jet);
        let at_bb = zf::to_ls_convention(&kinematics::closed_form_from_jet(bb, t, &jet), sgn);
        prop_assert!(rel_err(&at_bb.0, &at_b.0) < 1e-12);
    }
}

// ----- eq. 2 over ]−180°, 180°] -----------------------------------------------------------

/// Without Zhu's re-orientation of p, eq 2's arcsin folds the yaw about ±90°: it returns
/// sgnβ·180° − β for |β| > 90°; with it, the true yaw from the re-oriented p.
#[test]
fn eq2_folds_without_the_p_flip_and_is_exact_with_it() {
    for k in -179..=180 {
        let b = f64::from(k);
        for theta in [-40.0, 0.0, 25.0] {
            let w = MeanWind::from_degrees(b, theta, 20.0).unwrap();
            let (fold, th) = zhu::eq2_arcsin(&w.t_ls_gw());
            let expected = if b.abs() <= 90.0 {
                b
            } else {
                b.signum() * 180.0 - b
            };
            assert!(
                (fold.to_degrees() - expected).abs() < 1e-6,
                "β {b}: {}",
                fold.to_degrees()
            );
            assert!((th.to_degrees() - theta).abs() < 1e-9);
            let ax = zhu::zhu_axes(&w);
            let (bb, _) = zhu::mean_angles_eq2(&ax.t_lr_gw).unwrap();
            assert!((bb - ax.beta_bar).abs() < 1e-7, "β {b}");
            let want = if b.abs() <= 90.0 {
                b
            } else {
                b - b.signum() * 180.0
            };
            assert!((bb.to_degrees() - want).abs() < 1e-6, "β {b}");
        }
    }
    for (b, want) in [
        (-150.0, 30.0),
        (120.0, -60.0),
        (180.0, 0.0),
        (91.0, -89.0),
        (-91.0, 89.0),
    ] {
        let ax = zhu::zhu_axes(&MeanWind::from_degrees(b, 3.0, 20.0).unwrap());
        assert!((ax.beta_bar.to_degrees() - want).abs() < 1e-12, "β {b}");
        assert_eq!(ax.s, -1.0);
    }
    for b in [90.0, -90.0, 0.0, 45.0] {
        assert_eq!(
            zhu::zhu_axes(&MeanWind::from_degrees(b, 0.0, 20.0).unwrap()).s,
            1.0
        );
    }
}

/// Eq. 2 refuses a p-axis pointing against the wind (a typed error that says what Zhu's
/// convention does and gives the true yaw), rather than folding it silently.
#[test]
fn eq2_refuses_a_p_axis_against_the_wind() {
    let t = MeanWind::from_degrees(120.0, 5.0, 20.0).unwrap().t_ls_gw();
    match zhu::mean_angles_eq2(&t) {
        Err(Error::ZhuYawOutOfRange { beta_bar_deg }) => {
            assert!((beta_bar_deg - 120.0).abs() < 1e-9)
        }
        other => panic!("{other:?}"),
    }
    let msg = zhu::mean_angles_eq2(&t).unwrap_err().to_string();
    assert!(msg.contains("p-axis") && msg.contains("zhu_axes"), "{msg}");
    let mut bad = t;
    bad[(0, 0)] = f64::NAN;
    assert!(matches!(
        zhu::mean_angles_eq2(&bad),
        Err(Error::NonFinite { .. })
    ));
}

/// The folded arcsin yaw has the wrong sign of derivative: at β = 120° in a fixed qph its
/// ∂/∂v is minus eq 3's (which is Costa's +1/(U cos θ) of eq 80), and with the flip Zhu's
/// β(t) has the right one.
#[test]
fn the_folded_yaw_has_the_wrong_sign_and_the_flip_fixes_it() {
    let m = Polynomial::example().unwrap();
    let st = setting(&m, 120.0, 10.0);
    let (u, ct) = (st.wind.u(), st.wind.theta().cos());
    let t = st.wind.t_ls_gw();
    let (_, jf) = jacobian::<3, 1, Error>(
        |a| {
            let v = t.map(DualSVec64::<3>::from_re)
                * Vector3::new(a[0] + DualSVec64::from_re(u), a[1], a[2]);
            Ok(SVector::<_, 1>::new(
                (-v[0] / (v[0] * v[0] + v[1] * v[1]).sqrt()).asin(),
            ))
        },
        &SVector::zeros(),
    )
    .unwrap();
    let eq3 = zhu::delta_beta_eq3(&t, u, &Vector3::new(0.0, 1.0, 0.0));
    assert!((eq3 - 1.0 / (u * ct)).abs() < 1e-14);
    assert!(
        (jf[(0, 1)] + eq3).abs() < 1e-14,
        "{} vs {}",
        jf[(0, 1)],
        eq3
    );
    let ax = zhu::zhu_axes(&st.wind);
    let (_, jz) = jacobian::<3, 1, Error>(
        |a| {
            Ok(SVector::<_, 1>::new(
                zhu::instantaneous_angles(&st, &ax, &a)?.beta,
            ))
        },
        &SVector::zeros(),
    )
    .unwrap();
    let (_, jc) = jacobian::<3, 1, Error>(
        |a| {
            Ok(SVector::<_, 1>::new(
                kinematics::instantaneous_angles(&st, &a)?.beta,
            ))
        },
        &SVector::zeros(),
    )
    .unwrap();
    assert!((jz[(0, 1)] - 1.0 / (u * ct)).abs() < 1e-14);
    assert!((jz - jc).norm() < 1e-14);
}

/// Winds from behind (|β| > 90°), where Zhu's convention re-orients p: the interface gives
/// forces of the right sign, equal to the present theory's, and his own functions refuse a
/// yaw beyond 90° with a typed error.
#[test]
fn winds_from_behind_have_the_right_sign() {
    let m = Polynomial::example().unwrap();
    for (b, t) in [(120.0, 5.0), (-150.0, -8.0), (180.0, 0.0), (135.0, 40.0)] {
        let st = setting(&m, b, t);
        let zp = ZHU.a_b_gw_printed(&st).unwrap().printed().unwrap();
        let cp = costa3d::a_b_gw_printed(&st).unwrap();
        assert!(rel_err(zp.as_slice(), cp.as_slice()) < 1e-12, "β {b}");
        let a = Vector3::new(1.5, -2.0, 0.8);
        let fz = ZHU.force(&st, &Motion::turbulence(a)).unwrap();
        let fc = COSTA3D.force(&st, &Motion::turbulence(a)).unwrap();
        assert!(rel_err(fz.as_slice(), fc.as_slice()) < 1e-12, "β {b}");
        let fdz = ZHU.flutter_printed(&st).unwrap().printed().unwrap();
        let fdc = costa3d::flutter::derivatives_closed_form(&st).unwrap();
        // damping derivatives (not P5, whose printed typo is the one difference) agree
        for i in [0, 6, 10, 12, 16] {
            assert!(
                (fdz.0[i] - fdc.0[i]).abs() < 1e-12 * fdc.norm(),
                "β {b} {}",
                NAMES[i]
            );
        }
    }
    let j = zhu::zhu_jet(&setting(&m, 30.0, 0.0)).unwrap();
    for bb in [deg(120.0), deg(-91.0)] {
        assert!(matches!(
            zf::eq5_16(bb, 0.0, &j, P5Variant::Corrected),
            Err(Error::ZhuYawOutOfRange { .. })
        ));
    }
    assert!(zf::eq5_16(deg(90.0), 0.0, &j, P5Variant::Corrected).is_ok());
    // the arcsin instantaneous yaw refuses a wind with no positive p component
    let st = setting(&m, 120.0, 0.0);
    let fixed = ZhuAxes {
        s: 1.0,
        beta_bar: deg(60.0),
        t_lr_gw: st.wind.t_ls_gw(),
        ..zhu::zhu_axes(&st.wind)
    };
    assert!(matches!(
        zhu::instantaneous_beta_arcsin(&st, &fixed, &Vector3::<f64>::zeros()),
        Err(Error::ZhuYawOutOfRange { .. })
    ));
}

// ----- eq. 8 -----------------------------------------------------------------------------

/// Eq. 8 is a special case: for a general element (Gw rolled about X_u against qph,
/// t_32 ≠ 0) it is refused with a typed error, and rightly — there the exact matrix (the
/// AD Jacobian of Zhu's general force) differs from it by the order of the roll.
#[test]
fn eq8_is_refused_outside_its_condition() {
    let m = Polynomial::example().unwrap();
    let st = setting(&m, 25.0, 4.0);
    let own = zhu::zhu_axes(&st.wind);
    let eq8 = zhu::a_b_lwbar_eq8(&st).unwrap();
    assert_eq!(zhu::a_b_lwbar_eq8_at(&st, &own).unwrap(), eq8);
    let j0 = zhu::a_b_lwbar_jacobian(&st, &own).unwrap();
    assert!(rel_err(eq8.as_slice(), j0.as_slice()) < 1e-12);
    for psi in [0.05, -0.2, 0.6] {
        let ax = ZhuAxes::rolled(&st.wind, psi).unwrap();
        assert!(!ax.satisfies_eq8_condition());
        let e = zhu::a_b_lwbar_eq8_at(&st, &ax).unwrap_err();
        assert!(matches!(e, Error::OutsideDomain { .. }), "{e}");
        assert!(e.to_string().contains("t_32"), "{e}");
        let j = zhu::a_b_lwbar_jacobian(&st, &ax).unwrap();
        let err = rel_err(eq8.as_slice(), j.as_slice());
        assert!(
            err > 0.1 * psi.abs() && err < 3.0 * psi.abs(),
            "ψ {psi}: {err:e}"
        );
    }
    assert!(ZhuAxes::rolled(&st.wind, 2.0).is_err());
    assert!(ZhuAxes::rolled(&st.wind, f64::NAN).is_err());
}

/// The rejected readings of eq 8's garbled subscripts fail at every sample by orders of
/// magnitude; the recommended one is exact; and one corrupted entry is caught.
#[test]
fn eq8_readings_and_entries_are_mutation_tested() {
    let set = small_set();
    let mut worst = [0.0f64; 3];
    let mut best_wrong = [f64::INFINITY; 2];
    for s in &set.samples {
        let ok = zc::a_b_eq8_error(s, Eq8Reading::Recommended).unwrap();
        let e22 = zc::a_b_eq8_error(s, Eq8Reading::Entry22AsDrag).unwrap();
        let emq = zc::a_b_eq8_error(s, Eq8Reading::MqAsPitch).unwrap();
        worst[0] = worst[0].max(ok);
        worst[1] = worst[1].max(e22);
        worst[2] = worst[2].max(emq);
        best_wrong[0] = best_wrong[0].min(e22);
        best_wrong[1] = best_wrong[1].min(emq);
    }
    assert!(worst[0] < 1e-12, "{worst:?}");
    // each wrong reading fails at every sample, at least five orders above τ = 1e-10
    assert!(
        best_wrong[0] > 1e-6 && best_wrong[1] > 1e-2,
        "{best_wrong:?}"
    );
    let s = &set.samples[set.samples.len() - 1];
    let st = s.setting();
    let good = zhu::p6() * zhu::a_b_lwbar_eq8(&st).unwrap();
    for (r, c) in [(0, 1), (1, 2), (2, 0), (3, 1), (5, 2)] {
        let mut wrong: Matrix6x3<f64> = good;
        wrong[(r, c)] *= 1.01;
        assert!(zc::a_b_gw_error(s, &wrong).unwrap() > 1e-6, "({r},{c})");
    }
}

/// The p flip is not cosmetic: evaluating Zhu's coefficients at eq 2's folded yaw (qph kept
/// = Ls for a wind from behind) gives a wrong A_b at every such sample.
#[test]
fn eq8_at_the_folded_yaw_fails() {
    let set = small_set();
    let mut n = 0;
    for s in set.samples.iter().filter(|s| s.wind.beta().cos() < -0.05) {
        let st = s.setting();
        let (fold, _) = zhu::eq2_arcsin(&s.wind.t_ls_gw());
        let folded = ZhuAxes {
            s: 1.0,
            beta_bar: fold,
            beta: fold,
            t_lr_gw: t_ls_gw(fold, s.wind.theta()),
            ..zhu::zhu_axes(&s.wind)
        };
        let (v, j) = jacobian::<2, 6, Error>(
            |x| zhu::coefficients(s.model.as_ref(), &folded, x[0], x[1]),
            &SVector::<f64, 2>::new(fold, s.wind.theta()),
        )
        .unwrap();
        let jet = Jet {
            c: v,
            d_beta: j.column(0).into(),
            d_theta: j.column(1).into(),
        };
        let wrong = zhu::p6()
            * zhu::a_b_lwbar_from_jet(
                st.section,
                st.wind.u(),
                st.wind.theta(),
                &jet,
                Eq8Reading::Recommended,
            );
        let e = zc::a_b_gw_error(s, &wrong).unwrap();
        assert!(e > 1e-4, "{}: {e:e}", s.label());
        n += 1;
    }
    assert!(n > 10);
}

// ----- eqs 12-13 ---------------------------------------------------------------------------

/// The eq 12–13 layout identity holds at every draw, and a swapped slot or a wrong sign
/// factor breaks it.
#[test]
fn eq12_13_layout_holds_and_mutations_break_it() {
    for d in audit::sample::draws(5, 30) {
        assert!(zc::se_layout_error(&d).unwrap() < 1e-13);
    }
    let fd = FlutterDerivatives(std::array::from_fn(|i| 0.3 + i as f64));
    let sec = Section::default();
    let (a_s, a_d) = zf::se_matrices_eq12_13(&fd, 0.7, sec, 25.0).unwrap();
    let (ad, add) = skewwind::formulation::scanlan::scanlan_matrices(
        &zf::to_ls_convention(&fd, -1.0),
        0.7,
        sec,
        25.0,
    )
    .unwrap();
    let blk = |m: &nalgebra::Matrix6<f64>| m.fixed_view::<3, 3>(1, 1).into_owned();
    assert!((zf::zhu_block_to_ls(&a_s, -1.0) - blk(&ad)).norm() < 1e-9 * blk(&ad).norm());
    assert!((zf::zhu_block_to_ls(&a_d, -1.0) - blk(&add)).norm() < 1e-9 * blk(&add).norm());
    // wrong s in the axis map
    assert!((zf::zhu_block_to_ls(&a_d, 1.0) - blk(&add)).norm() > 1e-3 * blk(&add).norm());
    // P4 and P6 swapped in A_S: far above the check's τ = 1e-10 (the B²A3 entry dominates
    // the norm)
    let mut sw = a_s;
    sw.swap((1, 1), (1, 2));
    assert!((zf::zhu_block_to_ls(&sw, -1.0) - blk(&ad)).norm() > 1e-5 * blk(&ad).norm());
    assert!(zf::se_matrices_eq12_13(&fd, 0.0, sec, 25.0).is_err());
}

// ----- Table 1, point by point, with sizes -----------------------------------------------

/// Claim (a): the turbulence matrices agree once in the same system and coefficient
/// convention; in Zhu's own bookkeeping eq 8 = P6ᵀ · eq 90.
#[test]
fn claim_a_eq8_is_eq90_relabelled() {
    let m = Polynomial::example().unwrap();
    for (b, t) in [
        (0.0, 0.0),
        (30.0, 5.0),
        (-75.0, -10.0),
        (150.0, 3.0),
        (180.0, 0.0),
    ] {
        let st = setting(&m, b, t);
        let eq8 = zhu::a_b_lwbar_eq8(&st).unwrap();
        let eq90 = costa3d::a_b_gw_printed(&st).unwrap();
        assert!(rel_err(eq8.as_slice(), (zhu::p6().transpose() * eq90).as_slice()) < 1e-13);
    }
}

/// Claim (b), sized for the example model (values of `derivations/zhu-comparison.md` §7.3,
/// computed there independently in 40-digit arithmetic): Costa's k²P3*, k²H3*, k²A3* and
/// Zhu minus Costa.
#[test]
fn claim_b_sizes_for_the_example_model() {
    let m = Polynomial::example().unwrap();
    #[rustfmt::skip]
    let table = [
        // β, θ, P3, ΔP3, H3, ΔH3, A3, ΔA3
        (0.0, 0.0, 0.0500, 0.0, -2.0000, 0.0, -1.0000, 0.0),
        (30.0, 0.0, 0.0279, 0.0243, -1.6169, -0.2294, -0.8470, 0.0111),
        (60.0, 0.0, -0.0250, 0.0668, -0.6113, -0.5708, -0.4561, 0.0212),
        (90.0, 0.0, -0.0753, 0.0753, 0.5001, -0.5001, 0.0000, 0.0000),
        (120.0, 0.0, -0.0873, 0.0421, 1.1153, -0.1027, 0.3245, -0.0334),
        (30.0, 5.0, -0.3406, 0.0793, -1.5826, -0.2287, -0.8350, 0.0112),
        (60.0, 5.0, -0.3041, 0.2157, -0.5888, -0.5710, -0.4485, 0.0207),
        (90.0, 5.0, -0.2336, 0.2336, 0.5058, -0.5058, 0.0016, -0.0016),
    ];
    for (b, t, p3, dp3, h3, dh3, a3, da3) in table {
        let st = setting(&m, b, t);
        let costa = skewwind::flutter::derivatives_jacobian(&ZHU, &st).unwrap();
        let zhu = ZHU.flutter_printed(&st).unwrap().printed().unwrap();
        for (i, want, dwant) in [(2, p3, dp3), (8, h3, dh3), (14, a3, da3)] {
            assert!(
                (costa.0[i] - want).abs() < 6e-5,
                "β {b} θ {t} {}: {}",
                NAMES[i],
                costa.0[i]
            );
            let d = zhu.0[i] - costa.0[i];
            assert!((d - dwant).abs() < 6e-5, "β {b} θ {t} Δ{}: {d}", NAMES[i]);
        }
    }
}

/// Claim (b) as issue 11 words it is refuted: at θ = 0 the three differ by
/// C_Zw sin²β, C_Yv sinβ, C_rZw sinβcosβ; they agree at β = 0° and 180° for every θ; and
/// only the yaw-error part of the stiffness difference vanishes at θ = 0.
#[test]
fn claim_b_agree_at_theta_0_is_refuted() {
    let m = Polynomial::example().unwrap();
    for b in [20.0, 60.0, 100.0, -45.0, 150.0] {
        let st = setting(&m, b, 0.0);
        let e = skewwind::flutter::derivatives_jacobian(&COSTA3D, &st).unwrap();
        let z = ZHU.flutter_printed(&st).unwrap().printed().unwrap();
        let gw = kinematics::c_gw_jet(&st).unwrap();
        let (sb, cb) = deg(b).sin_cos();
        let want = [gw.c[2] * sb * sb, gw.c[1] * sb, gw.c[5] * sb * cb];
        for (k, i) in [2usize, 8, 14].iter().enumerate() {
            let d = z.0[*i] - e.0[*i];
            assert!((d - want[k]).abs() < 1e-10 * e.norm(), "β {b}");
        }
        assert!((z.0[8] - e.0[8]).abs() > 0.05, "β {b}: H3 differs at θ = 0");
        let (yaw, missing_t) = zm::a_delta_gw_difference_parts(&st, &gw);
        assert!(yaw.norm() == 0.0 && missing_t.norm() > 0.0);
    }
    for b in [0.0, 180.0] {
        for t in [-10.0, 0.0, 7.0] {
            let st = setting(&m, b, t);
            let e = skewwind::flutter::derivatives_jacobian(&COSTA3D, &st).unwrap();
            let z = ZHU.flutter_printed(&st).unwrap().printed().unwrap();
            for i in [2usize, 8, 14] {
                assert!((z.0[i] - e.0[i]).abs() < 1e-12 * e.norm(), "β {b} θ {t}");
            }
        }
    }
    // the check reports it as a refuted claim, with an exact corrected side
    let check = CHECKS
        .iter()
        .find(|c| c.id == "zhu.claim_b_theta0")
        .unwrap();
    let r = audit::run_check(check, &small_set().samples, &[]);
    assert_eq!(r.status, Status::Erratum);
    assert_eq!(r.label(), "refuted claim");
    assert!(r.max_printed > 0.1 && r.max_corrected.unwrap() < 1e-12);
}

/// Zhu's stiffness error is the rank-one term of §7.2: exact for a rotation about the
/// element's z, wrong for rotations about x (sin β ≠ 0) and y (cos β ≠ 0); each part of the
/// diagnosis is needed (dropping either fails).
#[test]
fn stiffness_difference_is_rank_one_and_both_parts_are_needed() {
    let set = small_set();
    let (mut drop_yaw, mut drop_t) = (0.0f64, 0.0f64);
    for s in &set.samples {
        let st = s.setting();
        let gw = kinematics::c_gw_jet(&st).unwrap();
        let (yaw, missing_t) = zm::a_delta_gw_difference_parts(&st, &gw);
        assert!(zc::a_delta_difference_error(s, &(yaw + missing_t)).unwrap() < 1e-12);
        drop_yaw = drop_yaw.max(zc::a_delta_difference_error(s, &missing_t).unwrap());
        drop_t = drop_t.max(zc::a_delta_difference_error(s, &yaw).unwrap());
    }
    assert!(drop_yaw > 1e-2 && drop_t > 1e-2, "{drop_yaw:e} {drop_t:e}");
    let m = Polynomial::example().unwrap();
    let st = setting(&m, 35.0, 8.0);
    let diff = zm::a_delta_gw_reconstructed(&st).unwrap()
        - costa3d::motion::a_delta_gw_jacobian(&st).unwrap();
    let t = st.wind.t_gw_ls();
    let rot = |r_ls: Vector3<f64>| {
        let r = t * r_ls;
        Vector6::new(0.0, 0.0, 0.0, r[0], r[1], r[2])
    };
    let scale = costa3d::motion::a_delta_gw_jacobian(&st).unwrap().norm();
    assert!((diff * rot(Vector3::z())).norm() < 1e-12 * scale);
    assert!((diff * rot(Vector3::x())).norm() > 1e-3 * scale);
    assert!((diff * rot(Vector3::y())).norm() > 1e-3 * scale);
    // the applied error is ½ρU²B d φ with φ of eq 96
    let r = rot(Vector3::new(0.01, -0.02, 0.03));
    let phi = zm::roll_phi(&st, &Motion::displaced(r));
    let (sb, cb) = st.wind.beta().sin_cos();
    let ct = st.wind.theta().cos();
    assert!((phi - (cb * -0.02 - sb * 0.01) / ct).abs() < 1e-15);
}

/// Zhu's β~~ is wrong by tanθ(sinβ Δr_x − cosβ Δr_y) and exact at θ = 0 (Table 1's
/// "Δr_z ≠ Δr_Zw/cos θ, for θ ≠ 0"); his θ~~ is exact for rotations.
#[test]
fn the_yaw_error_of_eq5_12b() {
    let m = Polynomial::example().unwrap();
    for (b, t) in [(30.0, 0.0), (30.0, 10.0), (-120.0, -6.0), (80.0, 20.0)] {
        let st = setting(&m, b, t);
        let r_ls = Vector3::new(0.3, -0.5, 0.7);
        let r_gw = st.wind.t_gw_ls() * r_ls;
        let mo = Motion::displaced(Vector6::new(0.0, 0.0, 0.0, r_gw[0], r_gw[1], r_gw[2]));
        let zhu = zm::beta_tt_reconstructed(&st, &mo) - st.wind.beta();
        let exact = kinematics::beta_tt_linear(&st, &mo) - st.wind.beta();
        let (sb, cb) = deg(b).sin_cos();
        let want = deg(t).tan() * (sb * r_ls[0] - cb * r_ls[1]);
        assert!((zhu - exact - want).abs() < 1e-14, "β {b} θ {t}");
        let th = zm::theta_tt_reconstructed(&st, &mo);
        assert!((th - kinematics::theta_tt_linear(&st, &mo)).abs() < 1e-15);
    }
}

/// Claim (c), sized for the example model (values of §7.5): printed minus corrected kP5*
/// in Ls, with Costa's kP5* beside it.
#[test]
fn claim_c_sizes_for_the_example_model() {
    let m = Polynomial::example().unwrap();
    // β, θ, Δ and its last printed digit, Costa's kP5* and its last digit
    for (b, t, delta, dtol, p5, ptol) in [
        (30.0, 0.0, -0.0048, 5e-5, 0.1445, 5e-5),
        (60.0, 0.0, -0.048, 5e-4, 0.128, 5e-4),
        (90.0, 0.0, -0.101, 5e-4, 0.101, 5e-4),
        (120.0, 0.0, -0.023, 5e-4, 0.062, 5e-4),
        (90.0, -10.0, -0.374, 5e-4, 0.562, 5e-4),
        (120.0, -10.0, -0.155, 5e-4, 0.387, 5e-4),
    ] {
        let st = setting(&m, b, t);
        let pr = ZHU.flutter_printed(&st).unwrap().printed().unwrap();
        let co = ZHU_P5FIX.flutter_printed(&st).unwrap().printed().unwrap();
        let costa = costa3d::flutter::derivatives_closed_form(&st).unwrap();
        let d = pr.0[4] - co.0[4];
        assert!((d - delta).abs() <= dtol, "β {b} θ {t}: {d}");
        assert!((co.0[4] - costa.0[4]).abs() < 1e-12, "corrected = eq 111");
        assert!(
            (costa.0[4] - p5).abs() <= ptol,
            "β {b} θ {t}: {}",
            costa.0[4]
        );
        let gw = kinematics::c_gw_jet(&st).unwrap();
        assert!((d - zf::p5_typo_effect(st.wind.beta(), st.wind.theta(), &gw)).abs() < 1e-13);
    }
    // no effect at β = 0°, 180°, or where |β| = |θ|
    for (b, t) in [(0.0, 5.0), (180.0, -3.0), (20.0, 20.0)] {
        let st = setting(&m, b, t);
        let pr = ZHU.flutter_printed(&st).unwrap().printed().unwrap();
        let co = ZHU_P5FIX.flutter_printed(&st).unwrap().printed().unwrap();
        assert!((pr.0[4] - co.0[4]).abs() < 1e-15, "β {b} θ {t}");
    }
}

/// The typo has to be evaluated in Zhu's axes: evaluated at Costa's β directly (the
/// half-turn parity that holds for every correct term), its effect would differ for winds
/// from behind — a mutation of claim (c) that the check catches.
#[test]
fn claim_c_check_catches_a_typo_effect_computed_in_the_wrong_axes() {
    let set = small_set();
    let mut worst = 0.0f64;
    for s in set.samples.iter().filter(|s| s.wind.beta().cos() < -0.1) {
        let gw = kinematics::c_gw_jet(&s.setting()).unwrap();
        let (b, t) = (s.wind.beta(), s.wind.theta());
        let wrong = gw.d_theta[1] * b.sin() * (b.cos() - t.cos());
        worst = worst.max(zc::p5_typo_error(s, wrong).unwrap());
        let right = zf::p5_typo_effect(b, t, &gw);
        assert!(zc::p5_typo_error(s, right).unwrap() < 1e-12);
    }
    assert!(worst > 1e-2, "{worst:e}");
}

/// Claim (d): the damping is the present theory's, by construction, as a matrix and in
/// derivatives; and the second route to Zhu's derivatives (his matrices) has P5* correct.
#[test]
fn claim_d_damping_is_unaffected() {
    let m = Polynomial::example().unwrap();
    for (b, t) in [(0.0, 0.0), (40.0, -7.0), (-100.0, 12.0), (170.0, 3.0)] {
        let st = setting(&m, b, t);
        let zd = zm::a_deltadot_gw_reconstructed(&st).unwrap();
        let cd = costa3d::motion::a_deltadot_gw_jacobian(&st).unwrap();
        assert!(rel_err(zd.as_slice(), cd.as_slice()) < 1e-12);
        let from_m = zf::derivatives_from_reconstructed(&st).unwrap();
        let co = ZHU_P5FIX.flutter_printed(&st).unwrap().printed().unwrap();
        assert!(rel_err(&from_m.0, &co.0) < 1e-12, "β {b}");
        let e = skewwind::flutter::derivatives_jacobian(&ZHU, &st).unwrap();
        for i in zc::DAMPING {
            assert!(
                (co.0[i] - e.0[i]).abs() < 1e-12 * e.norm(),
                "β {b} {}",
                NAMES[i]
            );
        }
    }
}

/// A wrong ε (Zhu's derivatives taken as Ls values for a wind from behind) is caught by the
/// axis-flip check.
#[test]
fn a_wrong_axis_map_is_caught() {
    let set = small_set();
    let mut n = 0;
    for s in set.samples.iter().filter(|s| s.wind.beta().cos() < -0.1) {
        let st = s.setting();
        let ax = zhu::zhu_axes(&s.wind);
        let d = zf::eq5_16(
            ax.beta_bar,
            ax.theta_bar,
            &zhu::zhu_jet(&st).unwrap(),
            P5Variant::Corrected,
        )
        .unwrap();
        assert!(zc::axis_flip_error(s, &zf::to_ls_convention(&d, ax.s)).unwrap() < 1e-12);
        assert!(zc::axis_flip_error(s, &d).unwrap() > 1e-3, "{}", s.label());
        n += 1;
    }
    assert!(n > 5);
}

/// The erratum checks reproduce their errata by orders of magnitude (so a check whose
/// printed form were right would fail its declared erratum), and the claim checks fail on a
/// perturbed closed form.
#[test]
fn erratum_checks_reproduce_and_claim_checks_can_fail() {
    let set = small_set();
    let results = audit::run_checks(&CHECKS.iter().collect::<Vec<_>>(), &set.samples, &set.draws);
    for r in &results {
        let expected = if r.check.erratum.is_some() {
            Status::Erratum
        } else {
            Status::Exact
        };
        assert_eq!(r.status, expected, "{}: {:?}", r.check.id, r.errors);
        if r.check.erratum.is_some() {
            assert!(r.max_printed > 1e-3, "{}: {:e}", r.check.id, r.max_printed);
        }
    }
    // claim (b) sized, with one term of §7.3 dropped (the C_Yv of ΔH3)
    let mut worst = 0.0f64;
    for s in &set.samples {
        let st = s.setting();
        let gw = kinematics::c_gw_jet(&st).unwrap();
        let mut exp = zc::expected_stiffness_difference(s.wind.beta(), s.wind.theta(), &gw);
        exp.0[8] -= gw.c[1] * s.wind.beta().sin();
        let z = ZHU.flutter_printed(&st).unwrap().printed().unwrap();
        worst = worst.max(zc::difference_error(s, &z, &exp, &zc::STIFFNESS).unwrap());
    }
    assert!(worst > 1e-3, "{worst:e}");
}

// ----- the interface ------------------------------------------------------------------------

/// Both Zhu formulations are in the list, the variant names its base, and `matrices` gives
/// the same keys as costa3d's with every form present; the variants differ only in P5*.
#[test]
fn the_interface_gives_the_same_record_keys() {
    let z = by_id("zhu").unwrap();
    let v = by_id("zhu-p5fix").unwrap();
    assert_eq!(v.info().variant_of, Some("zhu"));
    assert_eq!(z.info().source, "xuzhu");
    assert!(z.info().reference.contains("no non-linear motion model"));
    let m = Polynomial::example().unwrap();
    let st = setting(&m, 130.0, -4.0);
    let rz = skewwind::record::matrices(z, &st, 130.0, -4.0).unwrap();
    let rc = skewwind::record::matrices(&COSTA3D, &st, 130.0, -4.0).unwrap();
    let jz = serde_json::to_value(&rz).unwrap();
    let jc = serde_json::to_value(&rc).unwrap();
    let keys = |j: &serde_json::Value| j.as_object().unwrap().keys().cloned().collect::<Vec<_>>();
    assert_eq!(keys(&jz), keys(&jc));
    assert!(rz.notes.is_empty(), "{:?}", rz.notes);
    for k in [
        "A_b_Gw_closed_form",
        "A_delta_Gw_closed_form",
        "A_deltadot_Gw_closed_form",
    ] {
        assert!(!jz[k].is_null(), "{k}");
    }
    assert_eq!(rz.A_b_Gw_jacobian.len(), 6);
    let rv = skewwind::record::matrices(v, &st, 130.0, -4.0).unwrap();
    let (fz, fv) = (
        rz.flutter_derivatives.unwrap(),
        rv.flutter_derivatives.unwrap(),
    );
    for n in NAMES {
        let (a, b) = (fz[n], fv[n]);
        assert_eq!(a.jacobian, b.jacobian);
        if n == "P5" {
            assert!((a.closed_form.unwrap() - b.closed_form.unwrap()).abs() > 1e-3);
        } else {
            assert_eq!(a.closed_form, b.closed_form, "{n}");
        }
    }
    assert_eq!(
        v.t_gw_native(&st).unwrap(),
        p(),
        "native system Lw̄ to Gw is P"
    );
    let t = skewwind::flutter::table(
        z,
        &m,
        Section::default(),
        0.0,
        45.0,
        skewwind::formulation::scanlan::Convention::Thesis,
        skewwind::flutter::TableFormat::Csv,
    )
    .unwrap();
    assert!(t.lines().count() >= 5, "{t}");
    assert!(matches!(
        ZHU.a_delta_gw_printed(&st).unwrap(),
        Form::Printed(_)
    ));
}

/// The register lists the Zhu errata, clarifications and the refuted claim, and seed 001's
/// coverage is eqs 2, 3, 4, 8, 12, 13: 6 of 13.
#[test]
fn the_register_and_the_coverage() {
    let set = SampleSet::new(3, 4).unwrap();
    let results = audit::run_all(&set);
    let page = audit::register::errata_markdown(&results).unwrap();
    for id in [
        "xuzhu-eq2-convention",
        "xuzhu-eq8-entry22",
        "xuzhu-eq8-mq",
        "zhu2002-eq5-12b-beta",
        "zhu2002-eq5-13-stiffness",
        "zhu2002-eq5-16-p3-h3-a3",
        "zhu2002-eq5-16c-p5",
        "table1-claim-b-theta0",
    ] {
        assert!(page.contains(&format!("{{#{id}}}")), "{id}");
    }
    assert!(page.contains("reconstructed"));
    let cov = audit::register::coverage(&results).unwrap();
    let xz = cov.iter().find(|(n, _, _)| n.contains("Xu & Zhu")).unwrap();
    assert_eq!((xz.1, xz.2), (6, 13));
}

// ----- the command line -------------------------------------------------------------------

fn run(args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_skewwind"))
        .args(args)
        .output()
        .expect("binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// `matrices --formulation zhu` prints the same keys as costa3d's, its Jacobians equal to
/// costa3d's and its A_b closed form (eq 8) equal to costa3d's (eq 90); `flutter` works for
/// both Zhu ids; a mistyped id is a clear error.
#[test]
fn the_command_line_takes_the_zhu_formulations() {
    let ex = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/coefficients/example.json"
    );
    let args = |f: &'static str| {
        [
            "matrices",
            "--beta",
            "150",
            "--theta",
            "2",
            "--u",
            "30",
            "--coefficients",
            ex,
            "--formulation",
            f,
        ]
    };
    let (cz, oz, ez) = run(&args("zhu"));
    let (cc, oc, _) = run(&args("costa3d"));
    assert_eq!((cz, cc), (0, 0), "{ez}");
    let vz: serde_json::Value = serde_json::from_str(&oz).unwrap();
    let vc: serde_json::Value = serde_json::from_str(&oc).unwrap();
    assert_eq!(vz["formulation"], "zhu");
    let keys = |v: &serde_json::Value| v.as_object().unwrap().keys().cloned().collect::<Vec<_>>();
    assert_eq!(keys(&vz), keys(&vc));
    let flat = |v: &serde_json::Value| -> Vec<f64> {
        v.as_array()
            .unwrap()
            .iter()
            .flat_map(|r| r.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()))
            .collect()
    };
    for k in [
        "A_b_Gw_jacobian",
        "A_b_Gw_closed_form",
        "A_delta_Gw_jacobian",
        "A_deltadot_Gw_closed_form",
    ] {
        assert!(rel_err(&flat(&vz[k]), &flat(&vc[k])) < 1e-12, "{k}");
    }
    assert!(
        rel_err(
            &flat(&vz["A_delta_Gw_closed_form"]),
            &flat(&vc["A_delta_Gw_closed_form"])
        ) > 1e-3
    );
    for f in ["zhu", "zhu-p5fix"] {
        let (c, out, err) = run(&[
            "flutter",
            "--formulation",
            f,
            "--coefficients",
            ex,
            "--theta",
            "-3",
            "--beta-step",
            "30",
        ]);
        assert_eq!(c, 0, "{err}");
        assert!(out.lines().count() > 7, "{out}");
    }
    let (c, _, err) = run(&[
        "matrices",
        "--beta",
        "0",
        "--theta",
        "0",
        "--u",
        "30",
        "--formulation",
        "zhu-p5",
        "--coefficients",
        ex,
    ]);
    assert_ne!(c, 0);
    assert!(
        err.contains("zhu-p5fix") && err.contains("unknown formulation"),
        "{err}"
    );
}
