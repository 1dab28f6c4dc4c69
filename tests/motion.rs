//! Property tests of the motion-dependent forces (eqs 61–72, 91–103).

use nalgebra::{Matrix6, SVector, Vector3, Vector6};
use proptest::prelude::*;
use skewwind::audit::{registry, rel_err, Sample};
use skewwind::formulation::costa3d::motion::*;
use skewwind::formulation::costa3d::{a_b_gw_jacobian, buffeting_force_gw};
use skewwind::formulation::kinematics::relative::*;
use skewwind::formulation::kinematics::rotation::*;
use skewwind::scalar::jacobian;

mod common;
use common::sample_strategy;

const TOL: f64 = 1e-10;

fn run(id: &str, s: &Sample) -> f64 {
    let c = registry::by_id(id).expect("registered");
    c.at(s).expect("evaluates").map_or(0.0, |m| m.printed)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn printed_motion_forms_are_exact_to_first_order(s in sample_strategy()) {
        for id in [
            "costa3d_motion.beta_tt",
            "costa3d_motion.theta_tt",
            "costa3d_motion.T_GwLw_tt",
            "costa3d_motion.U2_tt",
            "costa3d_motion.A_delta_Gw",
            "costa3d_motion.A_deltadot_Gw",
            "costa3d_motion.eq103_claim",
            "costa3d_motion.f_ad_eq91_forms",
        ] {
            let e = run(id, &s);
            prop_assert!(e <= TOL, "{id}: {e} at {}", s.label());
        }
    }

    #[test]
    fn translations_and_rotation_rates_do_not_enter(s in sample_strategy()) {
        let st = s.setting();
        let ad = a_delta_gw_jacobian(&st).unwrap();
        let add = a_deltadot_gw_jacobian(&st).unwrap();
        let scale = ad.norm().max(add.norm());
        for r in 0..6 {
            for k in 0..3 {
                prop_assert!(ad[(r, k)].abs() <= 1e-14 * scale);
                prop_assert!(add[(r, 3 + k)].abs() <= 1e-14 * scale);
            }
        }
        // Row f_Xu of A_Δ has no Δ_rXu term (eq 101: rolling about the wind changes nothing along it).
        prop_assert!(ad[(0, 3)].abs() <= 1e-12 * scale);
    }

    #[test]
    fn rotation_parametrisations_agree_to_first_order_only(s in sample_strategy()) {
        let st = s.setting();
        let jv = a_delta_gw_jacobian_with(&st, Rotation::Vector).unwrap();
        let j67 = a_delta_gw_jacobian_with(&st, Rotation::Eq67).unwrap();
        prop_assert!(rel_err(j67.as_slice(), jv.as_slice()) <= TOL);
        // At a finite rotation they differ, by O(r²).
        let r = Vector3::new(0.03, -0.02, 0.04) ;
        let a = rotation_vector_matrix(&r).transpose();
        let b = t_lsd_ls_eq67(&r);
        let d = (a - b).norm();
        prop_assert!(d > 1e-5 && d < 5.0 * r.norm_squared());
    }

    #[test]
    fn at_rest_the_motion_force_reduces_to_the_turbulence_force(s in sample_strategy()) {
        let st = s.setting();
        let a = s.direction * (0.1 * s.wind.u());
        let f1 = motion_buffeting_force_gw(&st, &Motion::turbulence(a)).unwrap();
        let f2 = buffeting_force_gw(&st, &a).unwrap();
        prop_assert!(rel_err(f1.as_slice(), f2.as_slice()) <= 1e-12);
        // and the turbulence Jacobian of the motion force is A_b,Gw
        let (_, j) = jacobian::<3, 6, _>(
            |x: SVector<_, 3>| motion_buffeting_force_gw(&st, &Motion::turbulence(x)),
            &SVector::<f64, 3>::zeros(),
        ).unwrap();
        let ab = a_b_gw_jacobian(&st).unwrap();
        prop_assert!(rel_err(j.as_slice(), ab.as_slice()) <= TOL);
    }

    #[test]
    fn a_translational_velocity_is_a_turbulence_of_opposite_sign(s in sample_strategy()) {
        // Exact, not only linear: Δ̇ = −a gives the same relative wind (eqs 61–63).
        let st = s.setting();
        let a = s.direction * (0.15 * s.wind.u());
        let f1 = motion_buffeting_force_gw(&st, &Motion::turbulence(a)).unwrap();
        let f2 = motion_buffeting_force_gw(
            &st,
            &Motion::moving(Vector6::new(-a[0], -a[1], -a[2], 0.3, -0.2, 0.1)),
        ).unwrap();
        prop_assert!(rel_err(f2.as_slice(), f1.as_slice()) <= 1e-12);
    }
}

#[test]
fn second_order_remainder_over_the_special_points() {
    let set = skewwind::audit::SampleSet::new(7, 20).unwrap();
    let c = registry::by_id("costa3d_motion.second_order").unwrap();
    let r = skewwind::audit::run_check(c, &set.samples, &set.draws);
    assert_eq!(r.status, skewwind::audit::Status::Exact, "{r:?}");
    assert!(r.points > 40);
}

#[test]
fn a_small_rotation_matches_eq68_to_second_order() {
    let r = Vector3::new(1e-3, -2e-3, 1.5e-3);
    let exact = rotation_vector_matrix(&r).transpose();
    let lin = t_lsd_ls_eq68(&r);
    assert!((exact - lin).norm() < r.norm_squared());
    assert!((exact - lin).norm() > 0.1 * r.norm_squared());
    // exp([r]×) is a rotation: orthonormal with unit determinant
    let big = rotation_vector_matrix(&Vector3::<f64>::new(0.7, -1.1, 0.4));
    assert!((big * big.transpose() - nalgebra::Matrix3::identity()).norm() < 1e-14);
    assert!((big.determinant() - 1.0).abs() < 1e-14);
    // rotating about r leaves r fixed
    let axis = Vector3::new(0.7, -1.1, 0.4);
    assert!((big * axis - axis).norm() < 1e-14);
}

#[test]
fn mutation_a_delta_entry_is_caught() {
    let s = Sample::trig(0.4, 0.2, 30.0, 11).unwrap();
    let st = s.setting();
    let j = a_delta_gw_jacobian(&st).unwrap();
    let p = a_delta_gw_printed(&st).unwrap();
    assert!(rel_err(p.as_slice(), j.as_slice()) <= TOL);
    // Flip the sign of the −B C_Zw entry (row f_Yv, column Δ_rXu), as a misprint would.
    let mut m: Matrix6<f64> = p;
    m[(1, 3)] = -m[(1, 3)];
    assert!(rel_err(m.as_slice(), j.as_slice()) > 1e3 * TOL);
    // Drop the sin θ term of the (f_Zw, Δ_rZw) entry.
    let mut m2 = p;
    let jet = skewwind::formulation::kinematics::linear::c_gw_jet(&st).unwrap();
    let q = 0.5 * st.section.rho() * st.wind.u().powi(2) * st.section.b();
    m2[(2, 5)] += q * jet.c[1] * st.wind.theta().sin() / st.wind.theta().cos();
    assert!(rel_err(m2.as_slice(), j.as_slice()) > 1e3 * TOL);
}

#[test]
fn mutation_eq96_and_eq94_are_caught() {
    let s = Sample::trig(-2.0, 0.5, 12.0, 5).unwrap();
    let st = s.setting();
    // the exact and printed angle derivative w.r.t. Δ_rZw
    let (_, je) = jacobian::<6, 1, _>(
        |d: SVector<_, 6>| {
            Ok::<_, skewwind::Error>(SVector::<_, 1>::new(
                relative_angles(&st, &Motion::displaced(d), Rotation::Vector)?.beta,
            ))
        },
        &SVector::<f64, 6>::zeros(),
    )
    .unwrap();
    let ct = st.wind.theta().cos();
    assert!((je[(0, 5)] + 1.0 / ct).abs() < 1e-12);
    // a printed −Δ_rZw (without 1/cos θ) would be off by far more than τ
    assert!((je[(0, 5)] + 1.0).abs() > 1e-2);
    // eq 96 with (2,3) entry −Δ_rXu − Δ_rZw tan θ (sign slip) differs from the exact map
    let (_, jt) = jacobian::<6, 1, _>(
        |d: SVector<_, 6>| {
            Ok::<_, skewwind::Error>(SVector::<_, 1>::new(
                t_gw_lwd_exact(&st, &Motion::displaced(d), Rotation::Vector)?[(1, 2)],
            ))
        },
        &SVector::<f64, 6>::zeros(),
    )
    .unwrap();
    let tt = st.wind.theta().tan();
    assert!((jt[(0, 5)] - tt).abs() < 1e-12);
    assert!((jt[(0, 5)] + tt).abs() > 1e-2);
    assert!((jt[(0, 3)] + 1.0).abs() < 1e-12);
}
