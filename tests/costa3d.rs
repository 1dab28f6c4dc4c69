//! Properties of Costa's 3D turbulence buffeting (eqs 73–90) over the whole domain, and
//! proof that the checks can fail.

use nalgebra::{Matrix6x3, Vector3};
use proptest::prelude::*;
use skewwind::audit::{self, rel_err, Sample, Status};
use skewwind::coefficients::{DynModel, Jet, Polynomial};
use skewwind::formulation::costa3d::{self, checks::CHECKS};
use skewwind::formulation::kinematics;
use skewwind::formulation::{Section, Setting};
use skewwind::frames::MeanWind;
use std::f64::consts::PI;

fn sample() -> impl Strategy<Value = Sample> {
    (-PI..PI, -80.0f64..=80.0, 1.0f64..80.0, any::<u64>())
        .prop_map(|(b, t, u, seed)| Sample::trig(b, t.to_radians(), u, seed).unwrap())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// Every Costa 3D check holds at random points of the domain with random smooth models.
    #[test]
    fn every_costa3d_check_holds_over_the_domain(s in sample()) {
        for check in CHECKS {
            if let Some(m) = check.at(&s).unwrap() {
                prop_assert!(m.printed <= check.tolerance, "{} at {}: {:e}", check.id, s.label(), m.printed);
            }
        }
    }

    /// Eq. (90) equals the AD Jacobian of eqs 73–78 to 1e-10 of its norm.
    #[test]
    fn eq90_equals_the_ad_jacobian(s in sample()) {
        let st = s.setting();
        let j = costa3d::a_b_gw_jacobian(&st).unwrap();
        let p = costa3d::a_b_gw_printed(&st).unwrap();
        prop_assert!(rel_err(p.as_slice(), j.as_slice()) < 1e-10);
    }
}

#[test]
fn the_audit_passes_at_its_default_sample_set() {
    let set = audit::SampleSet::new(audit::sample::DEFAULT_SEED, 64).unwrap();
    for r in audit::run_all(&set) {
        // exact, or the declared erratum reproduced with an exact correction
        let expected = if r.check.erratum.is_some() {
            Status::Erratum
        } else {
            Status::Exact
        };
        assert_eq!(r.status, expected, "{}: {:?}", r.check.id, r.errors);
        assert!(r.points > 0);
    }
}

fn example_setting(model: &dyn DynModel, beta: f64, theta: f64) -> Setting<'_> {
    Setting {
        wind: MeanWind::from_degrees(beta, theta, 30.0).unwrap(),
        section: Section::default(),
        model,
    }
}

/// A check that cannot fail proves nothing: corrupt one printed entry and the measure
/// jumps many orders of magnitude above the tolerance.
#[test]
fn a_wrong_entry_in_eq90_is_caught() {
    let m = Polynomial::example().unwrap();
    let st = example_setting(&m, 30.0, 5.0);
    let j = costa3d::a_b_gw_jacobian(&st).unwrap();
    let jet = kinematics::c_gw_jet(&st).unwrap();
    for (r, c) in [(0, 1), (1, 1), (2, 1), (4, 1), (5, 2)] {
        let mut wrong = kinematics::a_b_gw_from_jet(&st, &jet);
        wrong[(r, c)] *= 1.01;
        let e = rel_err(wrong.as_slice(), j.as_slice());
        assert!(e > 1e-6, "entry ({r},{c}): {e:e}");
    }
}

/// A plausible misreading of eq. (90) — Ls derivatives in place of the Gw ones (eqs 85–87) —
/// fails the audit: the conversion of eqs 86–87 is essential, not cosmetic.
#[test]
fn eq90_with_ls_instead_of_gw_coefficients_is_wrong() {
    let m = Polynomial::example().unwrap();
    let st = example_setting(&m, 30.0, 5.0);
    let j = costa3d::a_b_gw_jacobian(&st).unwrap();
    let ls: Jet = m.jet(st.wind.beta(), st.wind.theta()).unwrap();
    let wrong: Matrix6x3<f64> = kinematics::a_b_gw_from_jet(&st, &ls);
    assert!(rel_err(wrong.as_slice(), j.as_slice()) > 1e-2);
}

/// The second-order check measured directly: the remainder of eq. 90 over ε² is ½ aᵀHa
/// to well inside the tolerance, and a printed A_b,Gw wrong by 1e-4 (relative) fails it
/// by orders of magnitude.
#[test]
fn the_remainder_of_eq90_is_half_the_hessian() {
    use skewwind::formulation::{second_order, Motion};
    let s = Sample::trig(0.7, 0.3, 25.0, 11).unwrap();
    let st = s.setting();
    let a = s.direction * (0.1 * s.wind.u());
    let m = Motion::turbulence(a);
    let jp = costa3d::a_b_gw_printed(&st).unwrap();
    let (e, eps) = second_order::remainder_error(&costa3d::COSTA3D, &st, &m, &(jp * a)).unwrap();
    assert!(e < 1e-2 * second_order::TOLERANCE, "{e}");
    assert!(eps > 0.0 && eps < 0.1);
    let wrong = jp * (1.0 + 1e-4);
    let (e, _) = second_order::remainder_error(&costa3d::COSTA3D, &st, &m, &(wrong * a)).unwrap();
    assert!(e > 1e2 * second_order::TOLERANCE, "{e}");
}

/// At β = 0, θ = 0 eq. (90) reduces to the classic normal-wind (Davenport) buffeting
/// matrix in wind axes: with the wind-axis drag C_D(θ) = C_Xu(θ), lift C_L(θ) = C_Zw(θ) and
/// moment C_M(θ) = C_rYv(θ) (the Gw coefficients as functions of the inclination θ, which
/// at β = 0 is the angle of attack), the (u, w) block reads
/// ½ρUB [[2C_D, C_D' − C_L], [2C_L, C_L' + C_D]] and ½ρUB² [2C_M, C_M'] for the moment.
/// In body axes (Ls) the same entries are ½ρUB [[2C_y, C_y'], [2C_z, C_z']]: the axis
/// rotation C_Xu' = C_y' + C_z cancels the −C_L.
#[test]
fn normal_wind_reduction() {
    use skewwind::coefficients::c_gw;
    use skewwind::scalar::jacobian;
    let m = Polynomial::example().unwrap();
    let st = example_setting(&m, 0.0, 0.0);
    let a = costa3d::a_b_gw_jacobian(&st).unwrap();
    // Wind-axis coefficients and their θ-derivatives by AD of T_GwLs(0, θ) C_Ls(0, θ).
    let (g, dg) = jacobian::<1, 6, skewwind::Error>(
        |t| c_gw(&m as &dyn DynModel, t[0] * 0.0, t[0]),
        &nalgebra::SVector::<f64, 1>::new(0.0),
    )
    .unwrap();
    let (cd, cl, cm) = (g[0], g[2], g[4]);
    let (cd1, cl1, cm1) = (dg[(0, 0)], dg[(2, 0)], dg[(4, 0)]);
    let (b, k) = (31.0, 0.5 * 1.25 * 30.0 * 31.0);
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-10 * y.abs().max(1.0);
    assert!(close(a[(0, 0)], k * 2.0 * cd));
    assert!(close(a[(0, 2)], k * (cd1 - cl)));
    assert!(close(a[(2, 0)], k * 2.0 * cl));
    assert!(close(a[(2, 2)], k * (cl1 + cd)));
    assert!(close(a[(4, 0)], k * b * 2.0 * cm));
    assert!(close(a[(4, 2)], k * b * cm1));
    // Body axes: C_Ls = [C_x, C_y, C_z, C_rx, ...]; at β = 0, X_u = y, Z_w = z, Y_v = −x.
    let ls = m.jet(0.0, 0.0).unwrap();
    assert!(close(a[(0, 2)], k * ls.d_theta[1]));
    assert!(close(a[(2, 2)], k * ls.d_theta[2]));
    assert!(close(a[(4, 2)], -k * b * ls.d_theta[3]));
    assert!(close(cm, -ls.c[3]));
}

#[test]
fn bad_input_is_an_error() {
    use skewwind::Error;
    assert!(matches!(
        Section::new(0.0, 31.0, 3.5),
        Err(Error::NonPositive { .. })
    ));
    assert!(matches!(
        Section::new(1.25, f64::INFINITY, 3.5),
        Err(Error::NonFinite { .. })
    ));
    let m = Polynomial::example().unwrap();
    // A wind that turns the instantaneous vector vertical: a clear error, not NaN.
    let st = example_setting(&m, 0.0, 0.0);
    let a = Vector3::new(-30.0, 0.0, 5.0);
    assert!(matches!(
        costa3d::buffeting_force_gw(&st, &a),
        Err(Error::VerticalWind)
    ));
}
