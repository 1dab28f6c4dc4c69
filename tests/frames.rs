//! Properties of the frames and angles (eqs 43–60, 75–76).

use approx::assert_relative_eq;
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use skewwind::frames::*;
use std::f64::consts::PI;

fn assert_rotation(m: &Matrix3<f64>) {
    assert_relative_eq!(m * m.transpose(), Matrix3::identity(), epsilon = 1e-13);
    assert_relative_eq!(m.determinant(), 1.0, epsilon = 1e-13);
}

fn beta() -> impl Strategy<Value = f64> {
    (-PI..PI).prop_map(wrap_beta)
}
fn theta() -> impl Strategy<Value = f64> {
    (-80.0f64..=80.0).prop_map(f64::to_radians)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn elemental_rotations_are_proper_orthogonal(g in -10.0f64..10.0) {
        assert_rotation(&r_x(g));
        assert_rotation(&r_y(g));
        assert_rotation(&r_z(g));
    }

    #[test]
    fn eq49_product_equals_explicit_matrix(b in beta(), t in theta()) {
        assert_relative_eq!(t_gw_gs(b, t), t_gw_gs_printed(b, t), epsilon = 1e-14);
        assert_rotation(&t_gw_ls(b, t));
    }

    #[test]
    fn mean_wind_axis_in_ls_has_the_defining_angles(b in beta(), t in theta(), u in 1.0f64..80.0) {
        // Eq. (52) then eqs (56), (58): the angles of T_LsGw [U, 0, 0] are (β, θ) in every quadrant.
        let ang = angles_from_wind(&(t_ls_gw(b, t) * Vector3::new(u, 0.0, 0.0))).unwrap();
        let d = (ang.beta - b).rem_euclid(2.0 * PI);
        prop_assert!(d.min(2.0 * PI - d) < 1e-12, "β {} vs {}", ang.beta, b);
        prop_assert!(ang.beta > -PI && ang.beta <= PI);
        prop_assert!((ang.theta - t).abs() < 1e-12);
        prop_assert!((ang.speed - u).abs() < 1e-12 * u);
    }

    #[test]
    fn lw_system_equals_gw_at_the_mean_angles(b in beta(), t in theta()) {
        // Eq. (71) at zero turbulence: Lw~ = Gw, so T_GwLw~ (eq 75) is the identity.
        assert_relative_eq!(t_gw_lw(&t_gw_ls(b, t), b, t), Matrix3::identity(), epsilon = 1e-14);
        assert_rotation(&t_ls_lw(b, t));
    }

    #[test]
    fn lw_y_axis_lies_in_the_element_xy_plane(b in beta(), t in theta()) {
        // Eq. (71): Y_U~ ∥ xy-plane, Z_U~ · z > 0.
        let m = t_ls_lw(b, t);
        prop_assert!(m[(2, 1)].abs() < 1e-14);
        prop_assert!(m[(2, 2)] > 0.0);
    }

    #[test]
    fn printed_arccos_form_agrees_off_the_seams(b in beta(), t in theta()) {
        let w = t_ls_gw(b, t) * Vector3::new(1.0, 0.0, 0.0);
        prop_assume!(w[0].abs() > 1e-9);
        let d = (beta_printed_arccos_sgn(&w) - b).rem_euclid(2.0 * PI);
        prop_assert!(d.min(2.0 * PI - d) < 1e-7);
    }
}

#[test]
fn beta_signs_follow_the_definition() {
    // Section 3.4: β > 0 when the wind's xy-projection points along −x.
    let a = angles_from_wind(&Vector3::new(-1.0, 1.0, 0.0)).unwrap();
    assert_relative_eq!(a.beta, PI / 4.0, epsilon = 1e-15);
    let a = angles_from_wind(&Vector3::new(1.0, -1.0, 0.0)).unwrap();
    assert_relative_eq!(a.beta, -3.0 * PI / 4.0, epsilon = 1e-15);
    let a = angles_from_wind(&Vector3::new(0.0, -1.0, 0.0)).unwrap();
    assert_eq!(a.beta, PI);
    let a = angles_from_wind(&Vector3::new(0.0, 1.0, 1.0)).unwrap();
    assert_relative_eq!(a.theta, PI / 4.0, epsilon = 1e-15);
}

#[test]
fn degenerate_winds_are_errors_not_nan() {
    use skewwind::Error;
    assert!(matches!(
        angles_from_wind(&Vector3::new(0.0, 0.0, 0.0)),
        Err(Error::ZeroWind)
    ));
    assert!(matches!(
        angles_from_wind(&Vector3::new(0.0, 0.0, 3.0)),
        Err(Error::VerticalWind)
    ));
    assert!(matches!(
        angles_from_wind(&Vector3::new(f64::NAN, 0.0, 3.0)),
        Err(Error::NonFinite { .. })
    ));
}
