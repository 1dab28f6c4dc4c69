//! Element frames and matrices of the response (issue 13 item 2; `derivations/response.md`
//! §§ 3–5): the roll γ between the element's own wind frame and the global one, and the
//! loads and aeroelastic matrices of a rolled, pitched element against the AD Jacobian of
//! the non-linear force written directly in that element's frame.

use nalgebra::{Matrix3, Matrix6, Matrix6x3, SVector, Vector3};
use num_dual::DualSVec64;
use skewwind::bridge::GeometryParams;
use skewwind::coefficients::{self, c_ls};
use skewwind::formulation::{self, Section};
use skewwind::frames::{angles_from_wind, r_x, r_y, r_z};
use skewwind::response::{element_matrices, element_wind, Aero, Variant};
use skewwind::scalar::{c, jacobian};
use skewwind::wind;

fn rel(a: &[f64], b: &[f64]) -> f64 {
    let d: f64 = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt();
    let n: f64 = b.iter().map(|y| y * y).sum::<f64>().sqrt();
    d / n.max(1e-300)
}

#[test]
fn level_elements_have_no_roll_at_any_inclination() {
    let g = GeometryParams::default().generate().unwrap();
    for dir in (0..360).step_by(7) {
        for theta_g in [0.0f64, 3.0, -5.0] {
            let bg = wind::cardinal_to_beta_g(dir as f64).unwrap().to_radians();
            let t = wind::t_gs_gw(bg, theta_g.to_radians());
            for fr in &g.girder_element_frames {
                let ew = element_wind(fr, &t, 33.4).unwrap();
                assert!(ew.gamma.abs() < 1e-14, "gamma {}", ew.gamma);
                assert!((ew.wind.theta() - theta_g.to_radians()).abs() < 1e-14);
                assert!((ew.t_gwp_gw - Matrix3::identity()).norm() < 1e-14);
            }
        }
    }
}

fn rolled_frame(yaw: f64, pitch: f64, roll: f64) -> Matrix3<f64> {
    // element axes: a level element at `yaw`, pitched about its y axis, rolled about its x
    // axis; rows are the axes in Gs
    (r_z(yaw) * r_y(pitch) * r_x(roll)).transpose()
}

#[test]
fn the_wind_frames_differ_by_a_roll_about_xu() {
    for (k, (yaw, pitch, roll)) in [
        (0.3, 0.2, 0.4),
        (-1.1, -0.3, 1.2),
        (2.0, 0.05, -0.7),
        (0.0, 0.0, 0.25),
    ]
    .into_iter()
    .enumerate()
    {
        let fr = rolled_frame(yaw, pitch, roll);
        let t = wind::t_gs_gw(0.4 + k as f64, 0.05 * k as f64);
        let ew = element_wind(&fr, &t, 30.0).unwrap();
        assert!((ew.t_gwp_gw - r_x(ew.gamma)).norm() < 1e-14, "{k}");
        assert!(ew.gamma.abs() > 1e-3, "a rolled frame has a roll: {k}");
        // and the element's own wind frame keeps Y_v' in the element's xy-plane
        let y_ls = fr * ew.t_gs_gwp.column(1);
        assert!(y_ls.z.abs() < 1e-14);
    }
}

/// The non-linear quasi-steady force on an element of frame `fr` (= T_LsGs), per unit
/// length, in Gs, written out directly: the relative wind of the displaced, moving element
/// seen in its rotated axes, ½ρŨ²B C_Ls(β̃, θ̃), rotated back with the element. Inputs:
/// x = [u, v, w (Gw); rotation vector (Gs); translational velocity (Gs)].
fn physical_force(
    fr: &Matrix3<f64>,
    t_gs_gw: &Matrix3<f64>,
    u: f64,
    model: &dyn coefficients::DynModel,
    sec: Section,
    x: SVector<DualSVec64<9>, 9>,
) -> skewwind::Result<SVector<DualSVec64<9>, 12>> {
    type D = DualSVec64<9>;
    let tg = t_gs_gw.map(c::<D>);
    let a = Vector3::new(x[0] + c::<D>(u), x[1], x[2]);
    let r = Vector3::new(x[3], x[4], x[5]);
    let vel = Vector3::new(x[6], x[7], x[8]);
    let u_gs = tg * a - vel;
    // Q = I + [r]x: exact to first order
    let o = c::<D>(1.0);
    let q = Matrix3::new(o, -r.z, r.y, r.z, o, -r.x, -r.y, r.x, o);
    let frd = fr.map(c::<D>);
    let u_ls = frd * q.transpose() * u_gs;
    let ang = angles_from_wind(&u_ls)?;
    let qd = ang.speed * ang.speed * (0.5 * sec.rho());
    let cl = c_ls(model, ang.beta, ang.theta)?;
    let f = sec.scale_b(&cl) * qd;
    let back = q * frd.transpose();
    let fg = back * Vector3::new(f[0], f[1], f[2]);
    let mg = back * Vector3::new(f[3], f[4], f[5]);
    let mut out = SVector::<D, 12>::from_element(c::<D>(0.0));
    for i in 0..3 {
        out[i] = fg[i];
        out[3 + i] = mg[i];
    }
    Ok(out)
}

#[test]
fn rolled_element_matrices_equal_the_ad_jacobian_of_the_force_in_its_frame() {
    let model = coefficients::load("bjornafjord-constrained").unwrap();
    let sec = Section::default();
    let f = formulation::by_id("costa3d").unwrap();
    let (u, len) = (33.4, 25.0);
    let cases = [
        (0.3, 0.2, 0.4, 120.0, 0.0),
        (-1.1, -0.3, 1.2, 280.0, 3.0),
        (2.0, 0.05, -0.7, 10.0, -4.0),
        (0.7, 0.0, 0.0, 340.0, 2.0),
    ];
    for (yaw, pitch, roll, dir, theta_deg) in cases {
        let fr = rolled_frame(yaw, pitch, roll);
        let t = wind::t_gs_gw(
            wind::cardinal_to_beta_g(dir).unwrap().to_radians(),
            f64::to_radians(theta_deg),
        );
        let (_, j) = jacobian::<9, 12, _>(
            |x| physical_force(&fr, &t, u, model.as_ref(), sec, x),
            &SVector::zeros(),
        )
        .unwrap();
        let p_ref: Matrix6x3<f64> = j.fixed_view::<6, 3>(0, 0) * len;
        let mut k_ref = Matrix6::<f64>::zeros();
        let mut c_ref = Matrix6::<f64>::zeros();
        k_ref
            .fixed_view_mut::<6, 3>(0, 3)
            .copy_from(&(j.fixed_view::<6, 3>(0, 3) * -len));
        c_ref
            .fixed_view_mut::<6, 3>(0, 0)
            .copy_from(&(j.fixed_view::<6, 3>(0, 6) * -len));
        let aero = Aero {
            formulation: f,
            model: model.as_ref(),
            section: sec,
            variant: Variant::Full6,
        };
        let m = element_matrices(&fr, len, &t, u, &aero).unwrap();
        assert!(m.wind.gamma.abs() > 1e-3 || roll == 0.0);
        let (ep, ek, ec) = (
            rel(m.p.as_slice(), p_ref.as_slice()),
            rel(m.k_ae.as_slice(), k_ref.as_slice()),
            rel(m.c_ae.as_slice(), c_ref.as_slice()),
        );
        assert!(
            ep < 1e-12 && ek < 1e-12 && ec < 1e-12,
            "P {ep:e} K {ek:e} C {ec:e}"
        );
        // dropping the roll (the closed forms in Gw' read as if Gw' were Gw) is wrong
        if m.wind.gamma.abs() > 1e-3 {
            let wrong = m.p * m.wind.t_gwp_gw.transpose();
            assert!(rel(wrong.as_slice(), p_ref.as_slice()) > 1e-3);
        }
        // 3-DOF Scanlan form: the same matrices in Ls restricted to y, z, rx
        let aero3 = Aero {
            variant: Variant::parse("3dof-costa").unwrap(),
            ..aero
        };
        let m3 = element_matrices(&fr, len, &t, u, &aero3).unwrap();
        let tl = skewwind::frames::block6(&fr);
        let restrict = |a: &Matrix6<f64>| {
            let mut l = tl * a * tl.transpose();
            for i in 0..6 {
                for jj in 0..6 {
                    if !(1..=3).contains(&i) || !(1..=3).contains(&jj) {
                        l[(i, jj)] = 0.0;
                    }
                }
            }
            tl.transpose() * l * tl
        };
        assert!(rel(m3.k_ae.as_slice(), restrict(&k_ref).as_slice()) < 1e-10);
        assert!(rel(m3.c_ae.as_slice(), restrict(&c_ref).as_slice()) < 1e-10);
        assert_eq!(m3.p, m.p);
        let m0 = element_matrices(
            &fr,
            len,
            &t,
            u,
            &Aero {
                variant: Variant::None,
                ..aero
            },
        )
        .unwrap();
        assert_eq!(m0.k_ae, Matrix6::zeros());
        assert_eq!(m0.c_ae, Matrix6::zeros());
    }
}

#[test]
fn variants_parse_and_pairs_are_checked() {
    use skewwind::response::variant::{scanlan_names, supported_variants};
    assert_eq!(Variant::parse("none").unwrap().label(), "none");
    assert_eq!(Variant::parse("6dof").unwrap().label(), "6dof");
    assert_eq!(Variant::parse("3dof-costa").unwrap().label(), "3dof-costa");
    assert_eq!(
        Variant::parse("3dof-costa3d").unwrap().label(),
        "3dof-costa"
    );
    let e = Variant::parse("7dof").unwrap_err().to_string();
    assert!(e.contains("unknown self-excited variant"), "{e}");
    let e = Variant::parse("3dof-nosuch").unwrap_err().to_string();
    assert!(e.contains("no formulation \"nosuch\""), "{e}");
    if formulation::by_id("zhu").is_err() {
        let e = Variant::parse("3dof-zhu").unwrap_err().to_string();
        assert!(e.contains("zhu"), "{e}");
    }
    assert!(scanlan_names().contains(&"3dof-costa".to_string()));
    // one 3-DOF variant per formulation that models the self-excited forces and is not a
    // variant of another: none for costa2d1d and zhu-p5fix (variants of costa2d and zhu)
    // nor for the consultancy readings (they neglect the self-excited forces)
    assert_eq!(
        scanlan_names(),
        [
            "3dof-costa",
            "3dof-normal",
            "3dof-costa2d",
            "3dof-cosine",
            "3dof-zhu"
        ]
    );
    // every formulation supports none; 6dof iff it models the self-excited forces
    for f in formulation::ALL {
        let v = supported_variants(*f);
        assert_eq!(v[0], Variant::None);
        let models = matches!(f.info().self_excited, formulation::SelfExcited::Modelled);
        assert_eq!(v.contains(&Variant::Full6), models, "{}", f.info().id);
        for x in &v {
            assert!(x.check_pair(*f).is_ok());
        }
    }
    let costa = formulation::by_id("costa3d").unwrap();
    let names: Vec<String> = supported_variants(costa)
        .iter()
        .map(|v| v.label())
        .collect();
    assert!(
        names.starts_with(&["none".to_string(), "6dof".to_string()]),
        "{names:?}"
    );
    assert!(names.contains(&"3dof-costa".to_string()));
}

/// A model that is not finite beyond |β| = 60°.
#[derive(Debug)]
struct Blows;
impl coefficients::CoefficientModel for Blows {
    fn name(&self) -> String {
        "blows up beyond 60 deg".into()
    }
    fn c_ls<D: skewwind::scalar::Real>(
        &self,
        b: D,
        _t: D,
    ) -> skewwind::Result<nalgebra::Vector6<D>> {
        let v = if b.re().abs() > 60f64.to_radians() {
            f64::NAN
        } else {
            0.1
        };
        Ok(nalgebra::Vector6::from_element(c::<D>(v)))
    }
}

#[test]
fn a_bad_frame_or_a_non_finite_model_is_a_clear_error() {
    let model = coefficients::load("bjornafjord-constrained").unwrap();
    let aero = Aero {
        formulation: formulation::default_formulation(),
        model: model.as_ref(),
        section: Section::default(),
        variant: Variant::Full6,
    };
    let t = wind::t_gs_gw(0.3, 0.0);
    // a reflection is not a rotation
    let bad = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0));
    let e = element_matrices(&bad, 25.0, &t, 33.4, &aero)
        .unwrap_err()
        .to_string();
    assert!(e.contains("not a rotation"), "{e}");
    let sheared = Matrix3::new(1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0);
    assert!(element_matrices(&sheared, 25.0, &t, 33.4, &aero).is_err());
    // a model that is not finite at the element's beta names the angles
    let blows = Blows;
    let a2 = Aero {
        model: &blows,
        ..aero
    };
    let ok = element_matrices(
        &Matrix3::identity(),
        25.0,
        &wind::t_gs_gw(0.0, 0.0),
        33.4,
        &a2,
    );
    assert!(ok.is_ok());
    let e = element_matrices(
        &Matrix3::identity(),
        25.0,
        &wind::t_gs_gw(1.3, 0.0),
        33.4,
        &a2,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("not finite") && e.contains("β ="), "{e}");
    // through the assembly, the error names the girder element
    let g = GeometryParams::default().generate().unwrap();
    let girder = skewwind::response::Girder {
        nodes: g.girder_nodes.clone(),
        node_frames: g.girder_node_frames.clone(),
        elements: (0..g.n_girder_nodes() - 1)
            .map(|e| skewwind::response::GirderElement {
                nodes: [e, e + 1],
                frame: g.girder_element_frames[e],
                length: 25.0,
            })
            .collect(),
    };
    let n = g.n_girder_nodes();
    let rows = faer::Mat::from_fn(6 * n, 1, |r, _| if r % 6 == 1 { 1e-3 } else { 0.0 });
    let one = |v: f64| faer::Mat::from_fn(1, 1, |_, _| v);
    let problem = skewwind::response::ResponseProblem {
        girder,
        base: skewwind::response::ModalBase {
            omega: vec![0.06],
            phi: rows.clone(),
            phi_local: rows,
            structural: skewwind::response::ModalMatrices {
                m: one(1.0),
                c: one(0.001),
                k: one(0.0036),
            },
        },
        hydro: None,
    };
    let e = skewwind::response::assemble(&problem, &a2, &wind::TABLE12, &wind::t_gs_gw(1.3, 0.0))
        .unwrap_err()
        .to_string();
    assert!(e.contains("girder element"), "{e}");
}
