//! Property tests of the quasi-static flutter derivatives (eqs 104–117) and of
//! K_Ae / C_Ae (eqs 173–174).

use nalgebra::{Matrix3, Matrix6, Vector2, Vector3, Vector6};
use proptest::prelude::*;
use skewwind::audit::{registry, rel_err, Sample};
use skewwind::coefficients::{c_gw, load};
use skewwind::flutter::checks::{sample_frame, ELEMENT_L};
use skewwind::flutter::*;
use skewwind::formulation::costa3d::flutter::{
    derivatives_closed_form, derivatives_from_printed_matrices,
};
use skewwind::formulation::costa3d::motion::*;
use skewwind::formulation::costa3d::COSTA3D;
use skewwind::formulation::kinematics::{c_gw_jet, closed_form_from_jet, rotation_vector_matrix};
use skewwind::formulation::normal::classic_normal_wind;
use skewwind::formulation::{Section, Setting};
use skewwind::frames::MeanWind;
use skewwind::scalar::jacobian;

mod common;
use common::sample_strategy;

const TOL: f64 = 1e-10;

fn idx(name: &str) -> usize {
    NAMES.iter().position(|n| *n == name).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn closed_forms_109_117_match_the_ad_derivatives(s in sample_strategy()) {
        let st = s.setting();
        let e = derivatives_jacobian(&COSTA3D, &st).unwrap();
        let p = derivatives_closed_form(&st).unwrap();
        let scale = e.norm();
        prop_assert!(scale > 1e-3);
        for (i, name) in NAMES.iter().enumerate() {
            prop_assert!((p.0[i] - e.0[i]).abs() <= TOL * scale, "{} at {}", name, s.label());
        }
        // the thesis' zeros (i = 2, 4, 6) are zero
        for n in ["P2", "P4", "P6", "H2", "H4", "H6", "A2", "A4", "A6"] {
            prop_assert!(e.0[idx(n)].abs() <= 1e-14 * scale, "{n}");
        }
        // and the printed A matrices (eqs 101–103) give the same derivatives
        let q = derivatives_from_printed_matrices(&st).unwrap();
        prop_assert!(rel_err(&q.0, &e.0) <= TOL);
    }

    #[test]
    fn k_cancels(s in sample_strategy(), k1 in 0.05f64..5.0, k2 in 0.05f64..5.0) {
        let st = s.setting();
        let d = derivatives_jacobian(&COSTA3D, &st).unwrap();
        let (a1, b1) = scanlan_matrices(&d, k1, st.section, st.wind.u()).unwrap();
        let (a2, b2) = scanlan_matrices(&d, k2, st.section, st.wind.u()).unwrap();
        prop_assert!(rel_err(a1.as_slice(), a2.as_slice()) <= 1e-13);
        prop_assert!(rel_err(b1.as_slice(), b2.as_slice()) <= 1e-13);
        // The rebuilt eq 107–108 matrices are the (y, z, rx) block of T_LsGw A T_GwLs.
        let ad = to_ls(&a_delta_gw_jacobian(&st).unwrap(), &st.wind);
        let add = to_ls(&a_deltadot_gw_jacobian(&st).unwrap(), &st.wind);
        let blk = |m: &Matrix6<f64>| m.fixed_view::<3, 3>(1, 1).into_owned();
        prop_assert!(rel_err(blk(&a1).as_slice(), blk(&ad).as_slice()) <= 1e-13);
        prop_assert!(rel_err(blk(&b1).as_slice(), blk(&add).as_slice()) <= 1e-13);
        // X* itself does scale with 1/k or 1/k²: P1*(k) k = const.
        let p1 = |k: f64| d.0[0] / k;
        prop_assert!((p1(k1) * k1 - p1(k2) * k2).abs() <= 1e-12 * d.0[0].abs().max(1.0));
    }

    #[test]
    fn k_ae_and_c_ae_properties(s in sample_strategy()) {
        let st = s.setting();
        let f = sample_frame(&s);
        let ka = k_ae(&a_delta_gw_jacobian(&st).unwrap(), &f, &st.wind, ELEMENT_L).unwrap();
        let ca = c_ae(&a_deltadot_gw_jacobian(&st).unwrap(), &f, &st.wind, ELEMENT_L).unwrap();
        let t = skewwind::frames::block6(&t_gs_gw(&f, &st.wind));
        // Rigid translations produce no stiffness force, rotation rates no damping force.
        for k in 0..3 {
            let mut tr = Vector6::zeros();
            tr.fixed_rows_mut::<3>(0).copy_from(&t.fixed_view::<3, 3>(0, 0).column(k));
            prop_assert!((ka * tr).norm() <= 1e-12 * ka.norm());
            let mut rr = Vector6::zeros();
            rr.fixed_rows_mut::<3>(3).copy_from(&t.fixed_view::<3, 3>(0, 0).column(k));
            prop_assert!((ca * rr).norm() <= 1e-12 * ca.norm());
        }
        // Invariants of a change of the global frame: trace and Frobenius norm.
        let f2 = rotation_vector_matrix(&Vector3::new(0.3, -0.8, 1.9)) * f;
        let ka2 = k_ae(&a_delta_gw_jacobian(&st).unwrap(), &f2, &st.wind, ELEMENT_L).unwrap();
        prop_assert!((ka2.trace() - ka.trace()).abs() <= 1e-12 * ka.norm());
        prop_assert!((ka2.norm() - ka.norm()).abs() <= 1e-12 * ka.norm());
        // K_Ae ∝ U², C_Ae ∝ U.
        let st2 = Setting { wind: MeanWind::new(st.wind.beta(), st.wind.theta(), 2.0 * st.wind.u()).unwrap(), ..st };
        let ka3 = k_ae(&a_delta_gw_jacobian(&st2).unwrap(), &f, &st2.wind, ELEMENT_L).unwrap();
        let ca3 = c_ae(&a_deltadot_gw_jacobian(&st2).unwrap(), &f, &st2.wind, ELEMENT_L).unwrap();
        prop_assert!(rel_err(ka3.as_slice(), (ka * 4.0).as_slice()) <= 1e-12);
        prop_assert!(rel_err(ca3.as_slice(), (ca * 2.0).as_slice()) <= 1e-12);
    }
}

#[test]
fn k_ae_and_c_ae_are_not_symmetric_in_general() {
    let s = Sample::trig(0.6, 0.15, 35.0, 3).unwrap();
    let st = s.setting();
    let f = Matrix3::identity();
    let ka = k_ae(&a_delta_gw_jacobian(&st).unwrap(), &f, &st.wind, 10.0).unwrap();
    let ca = c_ae(&a_deltadot_gw_jacobian(&st).unwrap(), &f, &st.wind, 10.0).unwrap();
    let asym_k = (ka - ka.transpose()).norm() / ka.norm();
    let asym_c = (ca - ca.transpose()).norm() / ca.norm();
    assert!(asym_k > 0.1, "K_Ae asymmetry {asym_k}");
    assert!(asym_c > 0.1, "C_Ae asymmetry {asym_c}");
    // The zero translational columns of A_Δ make K_Ae rank-deficient (rank ≤ 3), so it is
    // never symmetric unless its rotational rows vanish on translations too.
    let sv = ka.svd(false, false).singular_values;
    assert!(sv[3] <= 1e-12 * sv[0]);
}

#[test]
fn c_ae_drag_damping_at_normal_wind_is_rho_u_b_cd() {
    let model = load("example").unwrap();
    let st = Setting {
        wind: MeanWind::from_degrees(0.0, 0.0, 30.0).unwrap(),
        section: Section::default(),
        model: model.as_ref(),
    };
    let ca = c_ae(
        &a_deltadot_gw_jacobian(&st).unwrap(),
        &Matrix3::identity(),
        &st.wind,
        2.0,
    )
    .unwrap();
    // Gs = Ls here; at β = 0 the mean wind is along y: C_Ae[y, y] = L ρ U B C_D with C_D = C_y.
    let cd = model.value(0.0, 0.0).unwrap()[1];
    let expected = 2.0 * 1.25 * 30.0 * 31.0 * cd;
    assert!(
        (ca[(1, 1)] - expected).abs() < 1e-9 * expected,
        "{} vs {expected}",
        ca[(1, 1)]
    );
    assert!(ca[(1, 1)] > 0.0);
}

/// The classic normal-wind forms (thesis eq 39), stated independently from the coefficient
/// model in wind axes: C_D, C_L, C_M and their α-slopes, α = θ at β = 0.
fn classic_from_model(model: &dyn skewwind::coefficients::DynModel) -> [(&'static str, f64); 9] {
    let (v, j) = jacobian::<2, 6, _>(|x| c_gw(model, x[0], x[1]), &Vector2::new(0.0, 0.0)).unwrap();
    let (cd, cl, cm) = (v[0], v[2], v[4]);
    let (dd, dl, dm) = (j[(0, 1)], j[(2, 1)], j[(4, 1)]);
    // At β = θ = 0: Xu = y, Zw = z, Yv = −x, so C_M = C_rYv = −C_rx.
    let ls = model.value(0.0, 0.0).unwrap();
    assert!((cd - ls[1]).abs() < 1e-15 && (cl - ls[2]).abs() < 1e-15 && (cm + ls[3]).abs() < 1e-15);
    [
        ("P1", -2.0 * cd),
        ("P5", cl - dd),
        ("P3", dd),
        ("H1", -(dl + cd)),
        ("H5", -2.0 * cl),
        ("H3", dl),
        ("A1", -dm),
        ("A5", -2.0 * cm),
        ("A3", dm),
    ]
}

#[test]
fn scanlan_convention_reduces_to_the_classic_forms_at_normal_wind() {
    let example = load("example").unwrap();
    let models: Vec<std::sync::Arc<dyn skewwind::coefficients::DynModel>> = vec![
        example,
        std::sync::Arc::new(skewwind::coefficients::TrigModel::random(42)),
        std::sync::Arc::new(skewwind::coefficients::TrigModel::random(7)),
    ];
    for m in &models {
        let st = Setting {
            wind: MeanWind::from_degrees(0.0, 0.0, 25.0).unwrap(),
            section: Section::default(),
            model: m.as_ref(),
        };
        let d = derivatives_jacobian(&COSTA3D, &st)
            .unwrap()
            .in_convention(Convention::Scanlan, 0.0);
        let cf = derivatives_closed_form(&st)
            .unwrap()
            .in_convention(Convention::Scanlan, 0.0);
        for (name, want) in classic_from_model(m.as_ref()) {
            let got = d.get(name).unwrap();
            assert!(
                (got - want).abs() < 1e-12,
                "{name}: {got} vs classic {want}"
            );
            assert!(
                (cf.get(name).unwrap() - want).abs() < 1e-12,
                "{name} closed form"
            );
        }
        let classic = classic_normal_wind(&c_gw_jet(&st).unwrap());
        assert!(rel_err(&classic.0, &d.0) < 1e-12);
        // the thesis convention differs exactly by the sign map
        let t = derivatives_jacobian(&COSTA3D, &st).unwrap();
        assert!((t.get("P3").unwrap() + d.get("P3").unwrap()).abs() < 1e-14);
        assert!((t.get("A5").unwrap() + d.get("A5").unwrap()).abs() < 1e-14);
        assert_eq!(t.get("A3").unwrap(), d.get("A3").unwrap());
        assert_eq!(t.get("H1").unwrap(), d.get("H1").unwrap());
    }
}

#[test]
fn the_sign_map() {
    let flipped: Vec<&str> = (0..18)
        .filter(|&i| Convention::Scanlan.sign(i) < 0.0)
        .map(|i| NAMES[i])
        .collect();
    assert_eq!(flipped, ["P2", "P3", "H2", "H3", "A1", "A4", "A5", "A6"]);
    let d = FlutterDerivatives(std::array::from_fn(|i| i as f64 + 1.0));
    assert_eq!(
        d.in_convention(Convention::Scanlan, 0.0)
            .in_convention(Convention::Scanlan, 0.0),
        d
    );
    assert_eq!(d.in_convention(Convention::Thesis, 0.0), d);
}

#[test]
fn skew_wind_puts_forces_outside_the_scanlan_layout() {
    // The thesis: Scanlan's 3-DOF layout "could be incomplete for skew winds".
    let s = Sample::trig(0.7, 0.2, 30.0, 9).unwrap();
    let st = s.setting();
    let add = to_ls(&a_deltadot_gw_jacobian(&st).unwrap(), &st.wind);
    let outside: f64 = (0..6)
        .flat_map(|r| (0..6).map(move |c| (r, c)))
        .filter(|&(r, c)| !((1..=3).contains(&r) && (1..=3).contains(&c)))
        .map(|(r, c)| add[(r, c)].powi(2))
        .sum::<f64>()
        .sqrt();
    assert!(outside > 0.1 * add.norm());
}

#[test]
fn mutations_of_printed_derivatives_are_caught() {
    let s = Sample::trig(0.9, -0.3, 20.0, 13).unwrap();
    let st = s.setting();
    let e = derivatives_jacobian(&COSTA3D, &st).unwrap();
    let jet = c_gw_jet(&st).unwrap();
    let p = closed_form_from_jet(st.wind.beta(), st.wind.theta(), &jet);
    let scale = e.norm();
    assert!((p.0[idx("H1")] - e.0[idx("H1")]).abs() <= TOL * scale);
    // eq 112 with C_Xu (cos²θ − 1) instead of (cos²θ − 2)
    let h1_bad = p.0[idx("H1")] + jet.c[0];
    assert!((h1_bad - e.0[idx("H1")]).abs() > 1e3 * TOL * scale);
    // eq 110 with the sign of the C'θ_Yv sinβ cosβ term flipped
    let (sb, cb) = st.wind.beta().sin_cos();
    let p3_bad = p.0[idx("P3")] - 2.0 * jet.d_theta[1] * sb * cb;
    assert!((p3_bad - e.0[idx("P3")]).abs() > 1e3 * TOL * scale);
    // and the registered check measures the true printed form as exact
    let c = registry::by_id("flutter.H1_eq112").unwrap();
    assert!(c.at(&s).unwrap().unwrap().printed <= TOL);
}

#[test]
fn element_matrices_reject_bad_input() {
    let s = Sample::trig(0.1, 0.1, 10.0, 1).unwrap();
    let a = Matrix6::identity();
    assert!(k_ae(&a, &(Matrix3::identity() * 2.0), &s.wind, 1.0).is_err());
    assert!(k_ae(&a, &Matrix3::identity(), &s.wind, 0.0).is_err());
    assert!(c_ae(&a, &Matrix3::identity(), &s.wind, f64::NAN).is_err());
    let d = FlutterDerivatives([1.0; 18]);
    assert!(scanlan_matrices(&d, 0.0, Section::default(), 10.0).is_err());
    assert!(beta_grid_deg(0.0).is_err());
    assert_eq!(beta_grid_deg(5.0).unwrap().len(), 37);
}
