//! The relations between the approaches (issue 12, item 4; `derivations/cosine-rule.md`),
//! each with the size of the difference: the 3D approach fed with eq 211 against costa2d,
//! cosine against costa2d at θ = 0, and normal, costa3d and costa2d at β = 0; the band rule
//! of the 2D formulations near β = ±90°; the sign of the axial force; bad input.

use nalgebra::{Matrix6, Matrix6x3, SVector, Vector3, Vector6};
use num_dual::DualSVec64;
use skewwind::audit::rel_err;
use skewwind::coefficients::{c_gw, c_ls, load, CoefficientModel, DynModel};
use skewwind::flutter::derivatives_jacobian;
use skewwind::formulation::cosine::COSINE;
use skewwind::formulation::costa2d::checks::{assemble_ls_closed_form, edge_state_printed};
use skewwind::formulation::costa2d::{
    band, curves, force_gw_delta, printed_gw_2d, Eq211Mapped, COSTA2D, COSTA2D1D,
};
use skewwind::formulation::costa3d::COSTA3D;
use skewwind::formulation::normal::NORMAL;
use skewwind::formulation::{DynFormulation, Form, Linearisation, Motion, Section, Setting};
use skewwind::frames::normal_plane::{theta_yz, u_yz_sq_ratio};
use skewwind::frames::MeanWind;
use skewwind::scalar::{c, jacobian, Real};
use skewwind::Error;

fn at<'a>(model: &'a dyn DynModel, beta: f64, theta: f64, u: f64) -> Setting<'a> {
    Setting {
        wind: MeanWind::from_degrees(beta, theta, u).unwrap(),
        section: Section::default(),
        model,
    }
}

fn with_model<'a>(s: &Setting, model: &'a dyn DynModel) -> Setting<'a> {
    Setting {
        wind: s.wind,
        section: s.section,
        model,
    }
}

/// A finite motion: 10 % turbulence and velocities, 0.05 rad of rotation.
fn finite_motion(u: f64) -> Motion<f64> {
    let d = Vector3::new(0.6, -0.5, 0.62);
    Motion {
        a: d * (0.1 * u),
        delta: Vector6::new(0.3, -0.2, 0.1, 0.05 * d[1], 0.05 * d[2], 0.05 * d[0]),
        delta_dot: Vector6::new(d[2], d[0], d[1], 0.1, -0.2, 0.3) * (0.1 * u),
    }
}

fn models() -> Vec<(&'static str, std::sync::Arc<dyn DynModel>)> {
    ["bjornafjord-constrained", "example", "bjornafjord-2d"]
        .into_iter()
        .map(|n| (n, load(n).unwrap()))
        .collect()
}

fn stack(l: &Linearisation) -> Vec<f64> {
    l.stacked().as_slice().to_vec()
}

/// Relation (a): costa3d fed with eq 211 (+ the eq 213 mirror) is costa2d, non-linearly, on
/// both sides of the girder, for the three curve sources; the Jacobians and the printed
/// forms too.
#[test]
fn relation_a_eq211_fed_to_3d_is_costa2d() {
    for (name, m) in models() {
        let mapped = Eq211Mapped::new(m.as_ref());
        for beta in [10.0, 35.0, 60.0, 72.0, 110.0, 145.0, -30.0, -120.0, 180.0] {
            for theta in [-6.0, 0.0, 4.0] {
                let st = at(m.as_ref(), beta, theta, 30.0);
                assert!(!band::in_band(&st.wind), "{beta} {theta}");
                let s3 = with_model(&st, &mapped);
                let fm = finite_motion(30.0);
                let f2 = COSTA2D.force(&st, &fm).unwrap();
                let f3 = COSTA3D.force(&s3, &fm).unwrap();
                let e = rel_err(f2.as_slice(), f3.as_slice());
                assert!(e < 1e-12, "{name} β {beta} θ {theta}: force {e:e}");
                let (l2, l3) = (
                    COSTA2D.linearise(&st).unwrap(),
                    COSTA3D.linearise(&s3).unwrap(),
                );
                let e = rel_err(&stack(&l2), &stack(&l3));
                assert!(e < 1e-12, "{name} β {beta} θ {theta}: Jacobians {e:e}");
                let (ab, ad, add) = printed_gw_2d(&st).unwrap();
                let p3: Vec<f64> = [
                    COSTA3D
                        .a_b_gw_printed(&s3)
                        .unwrap()
                        .printed()
                        .unwrap()
                        .as_slice(),
                    COSTA3D
                        .a_delta_gw_printed(&s3)
                        .unwrap()
                        .printed()
                        .unwrap()
                        .as_slice(),
                    COSTA3D
                        .a_deltadot_gw_printed(&s3)
                        .unwrap()
                        .printed()
                        .unwrap()
                        .as_slice(),
                ]
                .concat();
                let p2: Vec<f64> = [ab.as_slice(), ad.as_slice(), add.as_slice()].concat();
                let e = rel_err(&p2, &p3);
                assert!(
                    e < 1e-12,
                    "{name} β {beta} θ {theta}: eq 140/154 vs eq 90/101 {e:e}"
                );
            }
        }
    }
}

/// Relation (a) at an instant where the turbulence flips the side of the wind
/// ($`\tilde S \ne S`$): a lateral gust of half the mean speed at β = 72°, where
/// $`U_y = 0.31U`$. The forces stay equal (the mirror gives the sign).
#[test]
fn relation_a_holds_when_the_gust_flips_the_side() {
    let m = load("bjornafjord-constrained").unwrap();
    let mapped = Eq211Mapped::new(m.as_ref());
    for (beta, theta) in [(72.0, 0.0), (72.0, 3.0), (-110.0, -2.0)] {
        let st = at(m.as_ref(), beta, theta, 30.0);
        let s3 = with_model(&st, &mapped);
        let gust = Motion::turbulence(Vector3::new(1.5, 15.0, 1.5));
        let uy = (st.wind.t_ls_gw() * (Vector3::new(30.0, 0.0, 0.0) + gust.a))[1];
        assert!(
            uy * st.wind.beta().cos() < 0.0,
            "the gust flips the side at {beta}"
        );
        let f2 = COSTA2D.force(&st, &gust).unwrap();
        let f3 = COSTA3D.force(&s3, &gust).unwrap();
        assert!(rel_err(f2.as_slice(), f3.as_slice()) < 1e-12, "{beta}");
    }
}

/// Eq. 211 without the eq 213 mirror: the y and rx parts keep the β = 0 sign.
#[derive(Debug)]
struct Eq211NoMirror<'a>(&'a dyn DynModel);

impl CoefficientModel for Eq211NoMirror<'_> {
    fn name(&self) -> String {
        "eq 211 without the mirror".into()
    }
    fn c_ls<D: Real>(&self, beta: D, theta: D) -> skewwind::Result<Vector6<D>> {
        let cv = curves(self.0, theta_yz(beta, theta))?;
        let q = u_yz_sq_ratio(beta, theta);
        let z = c::<D>(0.0);
        Ok(Vector6::new(z, cv[0] * q, cv[1] * q, cv[2] * q, z, z))
    }
}

/// Relation (a′): without the mirror, at cos β < 0 the 3D image differs from costa2d by
/// exactly $`\operatorname{blk}(T_{GwLs})\tfrac12\rho U_{yz}^2[0, 2BC_{y0}, 0, 2B^2C_{rx0}, 0, 0]^T(\theta_{yz})`$ in the
/// mean force, about twice the force (relative size 2.0).
#[test]
fn relation_a_without_the_mirror_differs_by_the_mirrored_parts() {
    let m = load("bjornafjord-constrained").unwrap();
    let nm = Eq211NoMirror(m.as_ref());
    for (beta, theta) in [(140.0, 0.0), (160.0, 3.0), (-130.0, -4.0)] {
        let st = at(m.as_ref(), beta, theta, 30.0);
        let s3 = with_model(&st, &nm);
        let f2 = COSTA2D.linearise(&st).unwrap().f0;
        let f3 = COSTA3D.linearise(&s3).unwrap().f0;
        let (b, t) = (st.wind.beta(), st.wind.theta());
        let ty = theta_yz(b, t);
        let cv = curves(m.as_ref(), ty).unwrap();
        let q = 0.5 * 1.25 * 30.0 * 30.0 * u_yz_sq_ratio(b, t);
        let bb = st.section.b();
        let d_ls = Vector6::new(0.0, 2.0 * bb * cv[0], 0.0, 2.0 * bb * bb * cv[2], 0.0, 0.0) * q;
        let d_gw = skewwind::frames::block6(&st.wind.t_gw_ls()) * d_ls;
        let e = rel_err((f3 - f2).as_slice(), d_gw.as_slice());
        assert!(e < 1e-12, "{beta}: {e:e}");
        let size = (f3 - f2).norm() / f2.norm();
        assert!(size > 1.5 && size < 2.5, "{beta}: relative size {size}");
    }
}

/// The Ls mean coefficients $`C_{k0}(0)`$ and $`C'_{k0}(0)`$ (k = y, z, rx) of the β = 0 curves.
fn curves_jet(m: &dyn DynModel) -> ([f64; 3], [f64; 3]) {
    let (v, j) = jacobian::<1, 3, Error>(
        |x: SVector<DualSVec64<1>, 1>| {
            let cv = curves(m, x[0])?;
            Ok(nalgebra::Vector3::new(cv[0], cv[1], cv[2]))
        },
        &SVector::<f64, 1>::new(0.0),
    )
    .unwrap();
    ([v[0], v[1], v[2]], [j[0], j[1], j[2]])
}

/// Relation (b): cosine against costa2d at θ = 0. Equal coefficient values (Sec. 5.5.3), but
/// the w column of A_b of costa2d is 1/|cos β| times cosine's; the u, v columns are equal;
/// in A_Δ the rX_u and rZ_w columns are equal and the rY_v column minus U·(the w column of
/// A_b) is equal; P5, H1, A1 are in the ratio 1/|cos β|, P1, H5, A5 equal, and all 18
/// follow the closed forms of the page.
#[test]
fn relation_b_cosine_vs_costa2d_at_theta_0() {
    for (name, m) in models() {
        let (c0, d0) = curves_jet(m.as_ref());
        for beta in [10.0, 30.0, 50.0, 70.0, 120.0, 160.0, -40.0] {
            let st = at(m.as_ref(), beta, 0.0, 30.0);
            let (l2, lc) = (
                COSTA2D.linearise(&st).unwrap(),
                COSINE.linearise(&st).unwrap(),
            );
            let cb = st.wind.beta().cos();
            let r = 1.0 / cb.abs();
            let scale = lc.a_b.norm();
            for col in [0, 1] {
                let e = (l2.a_b.column(col) - lc.a_b.column(col)).norm() / scale;
                assert!(e < 1e-12, "{name} {beta}: A_b column {col}: {e:e}");
            }
            let e = (l2.a_b.column(2) - lc.a_b.column(2) * r).norm() / scale;
            assert!(e < 1e-12, "{name} {beta}: w column ratio {e:e}");
            let sd = lc.a_delta.norm();
            for col in [3, 5] {
                let e = (l2.a_delta.column(col) - lc.a_delta.column(col)).norm() / sd;
                assert!(e < 1e-12, "{name} {beta}: A_Δ column {col}: {e:e}");
            }
            let rest2 = l2.a_delta.column(4) - l2.a_b.column(2) * 30.0;
            let restc = lc.a_delta.column(4) - lc.a_b.column(2) * 30.0;
            assert!(
                (rest2 - restc).norm() / sd < 1e-12,
                "{name} {beta}: A_Δ rY_v"
            );
            let e = (l2.a_deltadot - lc.a_deltadot).column(2).norm();
            assert!(e > 0.0 || (r - 1.0).abs() < 1e-12);
            // Flutter derivatives (thesis convention, k-free).
            let f2 = derivatives_jacobian(&COSTA2D, &st).unwrap().0;
            let fc = derivatives_jacobian(&COSINE, &st).unwrap().0;
            let big = fc.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
            for i in [4usize, 6, 12] {
                assert!(
                    (f2[i] - fc[i] * r).abs() <= 1e-12 * big,
                    "{name} {beta}: FD {i}"
                );
            }
            for i in [0usize, 10, 16] {
                assert!(
                    (f2[i] - fc[i]).abs() <= 1e-12 * big,
                    "{name} {beta}: FD {i}"
                );
            }
            let a = cb.abs();
            let (cy, cz, crx) = (c0[0], c0[1], c0[2]);
            let (dy, dz, drx) = (d0[0], d0[1], d0[2]);
            let mut want2 = [0.0; 18];
            let mut wantc = [0.0; 18];
            want2[0] = -2.0 * a * cy;
            want2[10] = -2.0 * cb * cz;
            want2[16] = -2.0 * a * crx;
            wantc[0] = want2[0];
            wantc[10] = want2[10];
            wantc[16] = want2[16];
            want2[4] = -cb * dy;
            wantc[4] = -cb * a * dy;
            want2[6] = -a * dz;
            wantc[6] = -cb * cb * dz;
            want2[12] = -cb * drx;
            wantc[12] = -cb * a * drx;
            want2[2] = -cb * cb * (cz + dy);
            wantc[2] = -cb * cb * cz - cb * cb * a * dy;
            want2[8] = cb * a * (cy - dz);
            wantc[8] = cb * a * cy - cb.powi(3) * dz;
            want2[14] = -cb * cb * drx;
            wantc[14] = -cb * cb * a * drx;
            let e2 = rel_err(&f2, &want2);
            let ec = rel_err(&fc, &wantc);
            assert!(
                e2 < 1e-12 && ec < 1e-12,
                "{name} {beta}: closed forms {e2:e} {ec:e}"
            );
        }
    }
}

/// The pinned ratios of relation (b): the w column of A_b, costa2d over cosine, at θ = 0.
#[test]
fn relation_b_pinned_ratios() {
    let m = load("bjornafjord-constrained").unwrap();
    for (beta, want) in [(10.0, 1.01543), (30.0, 1.15470), (70.0, 2.92380)] {
        let st = at(m.as_ref(), beta, 0.0, 30.0);
        let (l2, lc) = (
            COSTA2D.linearise(&st).unwrap(),
            COSINE.linearise(&st).unwrap(),
        );
        let ratio = l2.a_b[(2, 2)] / lc.a_b[(2, 2)];
        assert!((ratio - want).abs() < 1e-5, "{beta}: {ratio}");
    }
    // At 85°, inside the band, with the band rule off (the thesis' 2D force).
    let st = at(m.as_ref(), 85.0, 0.0, 30.0);
    let l2 = skewwind::formulation::at_rest::linearise(|mm| force_gw_delta(&st, mm, false, 0.0))
        .unwrap();
    let ratio = l2.a_b[(2, 2)] / COSINE.linearise(&st).unwrap().a_b[(2, 2)];
    assert!((ratio - 11.4737).abs() < 1e-4, "85: {ratio}");
}

/// Relation (b′): at β = 0 cosine and costa2d are equal at every θ.
#[test]
fn relation_b_cosine_is_costa2d_at_beta_0() {
    for (name, m) in models() {
        for theta in [-8.0, -3.0, 0.0, 2.0, 7.0] {
            let st = at(m.as_ref(), 0.0, theta, 30.0);
            let e = rel_err(
                &stack(&COSTA2D.linearise(&st).unwrap()),
                &stack(&COSINE.linearise(&st).unwrap()),
            );
            assert!(e < 1e-13, "{name} θ {theta}: {e:e}");
        }
    }
}

/// Relation (c), normal against costa2d at β = 0: equal A_b and A_Δ̇; A_Δ differs by the
/// four rotations of the 2D force about D and L that Ch. 2 does not model.
#[test]
fn relation_c_normal_vs_costa2d() {
    for (name, m) in models() {
        for theta in [-5.0, 0.0, 3.0] {
            let st = at(m.as_ref(), 0.0, theta, 30.0);
            let (ln, l2) = (
                NORMAL.linearise(&st).unwrap(),
                COSTA2D.linearise(&st).unwrap(),
            );
            assert!(
                rel_err(ln.a_b.as_slice(), l2.a_b.as_slice()) < 1e-13,
                "{name}"
            );
            assert!(rel_err(ln.a_deltadot.as_slice(), l2.a_deltadot.as_slice()) < 1e-13);
            let g = c_gw(m.as_ref(), 0.0, st.wind.theta()).unwrap();
            let (cd, cl, cm) = (g[0], g[2], g[4]);
            let b = st.section.b();
            let q = 0.5 * 1.25 * 900.0;
            let mut want = Matrix6::<f64>::zeros();
            want[(1, 3)] = -q * b * cl;
            want[(5, 3)] = q * b * b * cm;
            want[(1, 5)] = q * b * cd;
            want[(3, 5)] = -q * b * b * cm;
            let diff = l2.a_delta - ln.a_delta;
            let e = (diff - want).norm() / l2.a_delta.norm();
            assert!(e < 1e-13, "{name} θ {theta}: {e:e}");
            if name == "example" && theta == 0.0 {
                let mx = l2.a_delta.abs().max();
                let sizes = [
                    diff[(1, 3)].abs() / mx,
                    diff[(5, 3)].abs() / mx,
                    diff[(1, 5)].abs() / mx,
                    diff[(3, 5)].abs() / mx,
                ];
                for (s, w) in sizes.iter().zip([3.2e-3, 2.0e-2, 3.2e-2, 2.0e-2]) {
                    assert!((s / w - 1.0).abs() < 0.05, "{sizes:?}");
                }
            }
        }
    }
}

/// $`\partial_\beta C_{Ls}`$ at (0, θ).
fn d_beta(m: &dyn DynModel, theta: f64) -> Vector6<f64> {
    let (_, j) = jacobian::<1, 6, Error>(
        |x: SVector<DualSVec64<1>, 1>| c_ls(m, x[0], c(theta)),
        &SVector::<f64, 1>::new(0.0),
    )
    .unwrap();
    j.column(0).into()
}

/// Relation (c), costa3d against costa2d at β = 0 for a model with the eq 213 symmetry: the
/// difference is the lateral and yaw block of the β-derivatives, nothing else.
#[test]
fn relation_c_costa3d_vs_costa2d() {
    let m = load("bjornafjord-constrained").unwrap();
    for theta in [-7.0, 0.0, 5.0, 15.0] {
        let st = at(m.as_ref(), 0.0, theta, 30.0);
        let (l3, l2) = (
            COSTA3D.linearise(&st).unwrap(),
            COSTA2D.linearise(&st).unwrap(),
        );
        let t = st.wind.theta();
        let db = d_beta(m.as_ref(), t);
        let b = st.section.b();
        let k = 0.5 * 1.25 * 30.0;
        let v = Vector6::new(
            0.0,
            -b * db[0] / t.cos(),
            0.0,
            b * b * (db[4] + t.tan() * db[5]),
            0.0,
            b * b * (db[5] - t.tan() * db[4]),
        ) * k;
        let mut want = Linearisation {
            f0: Vector6::zeros(),
            a_b: Matrix6x3::zeros(),
            a_delta: Matrix6::zeros(),
            a_deltadot: Matrix6::zeros(),
        };
        want.a_b.set_column(1, &v);
        want.a_delta.set_column(5, &(-v * 30.0));
        want.a_deltadot.set_column(1, &(-v));
        let got: Vec<f64> = (l3.stacked() - l2.stacked()).as_slice().to_vec();
        let e = rel_err(&got, &stack(&want));
        assert!(e < 1e-11, "θ {theta}: {e:e}");
        assert!((l3.f0 - l2.f0).norm() <= 1e-12 * l3.f0.norm());
        if theta == 0.0 || theta == 5.0 {
            let size = v[3].abs() / l3.a_b.abs().max();
            let want = if theta == 0.0 { 0.24 } else { 0.62 };
            assert!((size - want).abs() < 0.01, "θ {theta}: (rX_u, v) {size}");
        }
    }
}

/// Relation (c): the 18 flutter derivatives of normal, costa3d, costa2d and cosine are equal
/// at β = 0, for every model.
#[test]
fn relation_c_flutter_derivatives_agree_at_beta_0() {
    for (name, m) in models() {
        for theta in [-8.0, 0.0, 4.0, 12.0] {
            let st = at(m.as_ref(), 0.0, theta, 30.0);
            let r = derivatives_jacobian(&COSTA3D, &st).unwrap().0;
            for f in [&NORMAL as &dyn DynFormulation, &COSTA2D, &COSINE] {
                let d = derivatives_jacobian(f, &st).unwrap().0;
                let e = rel_err(&d, &r);
                assert!(e < 1e-12, "{name} θ {theta} {}: {e:e}", f.info().id);
            }
        }
    }
}

/// The normal non-linear force equals costa2d's on the normal theory's inputs
/// $`(u, w, \Delta_M, \dot\Delta_D, \dot\Delta_L)`$, at β = 0 and 180° (constrained fit).
#[test]
fn normal_force_is_costa2d_on_its_inputs() {
    let m = load("bjornafjord-constrained").unwrap();
    for beta in [0.0, 180.0] {
        for theta in [-4.0, 0.0, 6.0] {
            let st = at(m.as_ref(), beta, theta, 30.0);
            let mm = Motion {
                a: Vector3::new(2.0, 0.0, -1.5),
                delta: Vector6::new(0.0, 0.0, 0.0, 0.0, 0.03, 0.0),
                delta_dot: Vector6::new(-1.0, 0.0, 0.8, 0.0, 0.0, 0.0),
            };
            let e = rel_err(
                NORMAL.force(&st, &mm).unwrap().as_slice(),
                COSTA2D.force(&st, &mm).unwrap().as_slice(),
            );
            assert!(e < 1e-12, "β {beta} θ {theta}: {e:e}");
        }
    }
}

/// The band rule at its edge equals the thesis' forms (eqs 134, 140–142 at the edge's mean
/// wind, assembled by the Ls closed form), and inside the band the formulation's matrices
/// are the interpolation.
#[test]
fn band_rule_equals_the_thesis_forms_at_the_edges() {
    let m = load("bjornafjord-constrained").unwrap();
    for theta in [0.0_f64, 3.0, 10.0] {
        let ct = theta.to_radians().cos();
        let edge = (band::BAND_DELTA / ct).acos().to_degrees();
        // Just outside the edge the thesis' printed forms; just inside the band rule.
        let out = at(m.as_ref(), edge - 1e-6, theta, 30.0);
        let inn = at(m.as_ref(), edge + 1e-6, theta, 30.0);
        assert!(!band::in_band(&out.wind) && band::in_band(&inn.wind));
        let (ab, ad, add) = printed_gw_2d(&out).unwrap();
        let li = COSTA2D.linearise(&inn).unwrap();
        let scale = ab.norm();
        assert!((ab - li.a_b).norm() / scale < 1e-6, "θ {theta}");
        assert!((ad - li.a_delta).norm() / ad.norm() < 1e-6);
        assert!((add - li.a_deltadot).norm() / add.norm() < 1e-6);
        // The band rule rebuilt from the printed forms at the two edges (the audit's check).
        let (fp, jp) = edge_state_printed(&inn, 1.0, band::BAND_DELTA).unwrap();
        let (fm, jm) = edge_state_printed(&inn, -1.0, band::BAND_DELTA).unwrap();
        let u = 30.0;
        let uy = u * inn.wind.theta().cos() * inn.wind.beta().cos();
        let w = 0.5 * (1.0 + uy / (band::BAND_DELTA * u));
        let want =
            assemble_ls_closed_form(&inn, &(fp * w + fm * (1.0 - w)), &(jp * w + jm * (1.0 - w)));
        assert!(rel_err(&stack(&li), &stack(&want)) < 1e-12);
    }
}

/// Continuity of the band rule: steps of 1e-7 rad across the band edge and across 90° change
/// the matrices and the flutter derivatives by O(1e-7) of their β = 0 size.
#[test]
fn band_rule_is_continuous_across_the_edges_and_90() {
    for name in ["bjornafjord-constrained", "bjornafjord-2d"] {
        let m = load(name).unwrap();
        for theta in [0.0_f64, 3.0, 10.0] {
            let ct = theta.to_radians().cos();
            let edge = (band::BAND_DELTA / ct).acos().to_degrees();
            let s0 = at(m.as_ref(), 0.0, theta, 30.0);
            let l0 = stack(&COSTA2D.linearise(&s0).unwrap());
            let n0 = l0.iter().map(|x| x * x).sum::<f64>().sqrt();
            let fd0 = derivatives_jacobian(&COSTA2D, &s0).unwrap().norm();
            let step = 1e-7_f64.to_degrees();
            for b in [edge, 90.0, 180.0 - edge, -edge, -90.0] {
                for f in [&COSTA2D as &dyn DynFormulation, &COSTA2D1D] {
                    if name == "bjornafjord-2d" && f.info().id == "costa2d1d" {
                        continue; // a 2D file has no axial coefficient
                    }
                    let (a, c) = (
                        at(m.as_ref(), b - step, theta, 30.0),
                        at(m.as_ref(), b + step, theta, 30.0),
                    );
                    let (la, lc) = (
                        stack(&f.linearise(&a).unwrap()),
                        stack(&f.linearise(&c).unwrap()),
                    );
                    let d = la
                        .iter()
                        .zip(&lc)
                        .map(|(x, y)| (x - y).powi(2))
                        .sum::<f64>()
                        .sqrt();
                    assert!(
                        d / n0 < 1e-5,
                        "{name} θ {theta} β {b} {}: {:e}",
                        f.info().id,
                        d / n0
                    );
                    let (fa, fc) = (
                        derivatives_jacobian(f, &a).unwrap(),
                        derivatives_jacobian(f, &c).unwrap(),
                    );
                    let dd = rel_err(&fa.0, &fc.0) * fc.norm() / fd0;
                    assert!(dd < 1e-5, "{name} θ {theta} β {b}: FD {dd:e}");
                }
            }
        }
    }
}

/// With the band switched off (δ = 0) the thesis' forms hold everywhere, also where the
/// formulation uses the band rule; with it on, the printed forms are absent inside and the
/// point is flagged.
#[test]
fn band_off_is_the_thesis_everywhere_and_band_points_are_flagged() {
    let m = load("bjornafjord-constrained").unwrap();
    for (beta, theta) in [(80.0, 2.0), (85.0, -3.0), (-95.0, 1.0), (100.0, 5.0)] {
        let st = at(m.as_ref(), beta, theta, 30.0);
        assert!(band::in_band(&st.wind));
        let lin =
            skewwind::formulation::at_rest::linearise(|mm| force_gw_delta(&st, mm, false, 0.0))
                .unwrap();
        let (ab, ad, add) = printed_gw_2d(&st).unwrap();
        let p: Vec<f64> = [ab.as_slice(), ad.as_slice(), add.as_slice()].concat();
        let j: Vec<f64> = [
            lin.a_b.as_slice(),
            lin.a_delta.as_slice(),
            lin.a_deltadot.as_slice(),
        ]
        .concat();
        assert!(rel_err(&p, &j) < 1e-10, "{beta} {theta}");
        assert!(matches!(
            COSTA2D.a_b_gw_printed(&st).unwrap(),
            Form::Absent(_)
        ));
        let flags = COSTA2D.flags(&st).unwrap();
        assert!(flags.iter().any(|f| f.id == "in_band"), "{flags:?}");
    }
    let out = at(m.as_ref(), 30.0, 2.0, 30.0);
    assert!(COSTA2D.flags(&out).unwrap().is_empty());
}

/// The band width: δ = 0.25 is |β ∓ 90°| < 14.48° at θ = 0; the 2σ rule of the page gives
/// 0.238 for I_u = 0.14, I_v = 0.84 I_u, and 0.233 for the thesis' Table 12 intensities.
#[test]
fn band_width() {
    let half = 90.0 - (band::BAND_DELTA).acos().to_degrees();
    assert!((half - 14.4775).abs() < 1e-3, "{half}");
    assert!((band::band_delta(2.0, 0.14, 0.84 * 0.14) - 0.238).abs() < 1e-3);
    assert!((band::band_delta(2.0, 0.137, 0.115) - 0.233).abs() < 1e-3);
}

/// A wind along +x (β = −90°, θ = 0) pushes the girder along +x: the mean axial force of
/// costa2d1d is +½ρBC_xU² with C_x = |C_x(−90°, 0)| > 0, and a gust u > 0 increases it.
#[test]
fn a_wind_along_x_pushes_the_girder_along_x() {
    let m = load("bjornafjord-constrained").unwrap();
    let st = at(m.as_ref(), -90.0, 0.0, 30.0);
    let cx = m.value(-std::f64::consts::FRAC_PI_2, 0.0).unwrap()[0].abs();
    assert!((cx - 0.025480).abs() < 1e-6, "{cx}");
    let lin = COSTA2D1D.linearise(&st).unwrap();
    // At β = −90° the along-wind axis X_u is +x: f0[0] is the force along +x.
    let x_ls = st.wind.t_ls_gw() * Vector3::new(1.0, 0.0, 0.0);
    assert!((x_ls - Vector3::new(1.0, 0.0, 0.0)).norm() < 1e-12);
    let want = 0.5 * 1.25 * 31.0 * cx * 900.0;
    assert!(
        (lin.f0[0] - want).abs() < 1e-9 * want,
        "{} vs {want}",
        lin.f0[0]
    );
    assert!((want - 444.0).abs() < 1.0);
    assert!(lin.a_b[(0, 0)] > 0.0);
    // A gust u = +5 m/s adds ½ρBC_x(35² − 30²) = +160.4 N/m along +x.
    let rest = COSTA2D1D.force(&st, &Motion::<f64>::rest()).unwrap();
    let gust = COSTA2D1D
        .force(&st, &Motion::turbulence(Vector3::new(5.0, 0.0, 0.0)))
        .unwrap();
    assert!(
        (gust[0] - rest[0] - 160.4).abs() < 0.05,
        "{}",
        gust[0] - rest[0]
    );
    // costa2d has no axial force.
    assert!(COSTA2D.linearise(&st).unwrap().f0[0].abs() < 1e-9);
}

/// costa2d does not depend on the drag reference height H.
#[test]
fn costa2d_is_independent_of_h() {
    let m = load("example").unwrap();
    for (beta, theta) in [(20.0, 3.0), (140.0, -2.0), (85.0, 1.0)] {
        let st = at(m.as_ref(), beta, theta, 30.0);
        let st2 = Setting {
            section: Section::new(1.25, 31.0, 11.0).unwrap(),
            ..st
        };
        for f in [&COSTA2D as &dyn DynFormulation, &COSTA2D1D] {
            let e = rel_err(
                &stack(&f.linearise(&st).unwrap()),
                &stack(&f.linearise(&st2).unwrap()),
            );
            assert!(e < 1e-13, "{beta} {}: {e:e}", f.info().id);
        }
    }
}

/// Bad input: normal off β = 0°/180°, cosine on a cosine-mapped model, costa2d1d on a 2D
/// file (no axial coefficient), the 2D formulations on a cosine file.
#[test]
fn bad_input_is_a_typed_error() {
    let m = load("bjornafjord-constrained").unwrap();
    let st = at(m.as_ref(), 30.0, 2.0, 30.0);
    let e = NORMAL.linearise(&st).unwrap_err();
    assert!(matches!(e, Error::OutsideDomain { .. }), "{e}");
    assert!(e.to_string().contains("β = 0° or 180°"), "{e}");
    assert!(NORMAL.linearise(&at(m.as_ref(), 180.0, 2.0, 30.0)).is_ok());
    let cos = load("bjornafjord-cosine").unwrap();
    let e = COSINE
        .linearise(&at(cos.as_ref(), 30.0, 2.0, 30.0))
        .unwrap_err();
    assert!(e.to_string().contains("twice"), "{e}");
    for f in [&COSTA2D as &dyn DynFormulation, &COSTA2D1D, &NORMAL] {
        let e = f.linearise(&at(cos.as_ref(), 0.0, 2.0, 30.0)).unwrap_err();
        assert!(matches!(e, Error::Model { .. }), "{} {e}", f.info().id);
    }
    let two = load("bjornafjord-2d").unwrap();
    let e = COSTA2D1D
        .linearise(&at(two.as_ref(), 30.0, 2.0, 30.0))
        .unwrap_err();
    assert!(e.to_string().contains("axial"), "{e}");
    assert!(COSTA2D
        .linearise(&at(two.as_ref(), 30.0, 2.0, 30.0))
        .is_ok());
}

/// The figures quoted on the side-by-side page (`derivations/approaches.md`): mean / median /
/// max over the grid of the relative Frobenius error against costa3d, of A_b,Gw, of
/// B⁻¹A_b,Gw and of the 18 flutter derivatives (the Python cross-implementation of the
/// research step gave the same numbers).
#[test]
fn side_by_side_figures() {
    use skewwind::approaches::Errors;
    let want: [(&str, &str, [[f64; 3]; 3]); 6] = [
        (
            "bjornafjord-constrained",
            "costa2d",
            [
                [0.776, 0.932, 1.017],
                [0.628, 0.633, 1.683],
                [0.549, 0.419, 2.425],
            ],
        ),
        (
            "bjornafjord-constrained",
            "cosine",
            [
                [0.776, 0.932, 1.000],
                [0.649, 0.731, 1.404],
                [0.580, 0.631, 1.878],
            ],
        ),
        (
            "bjornafjord-constrained",
            "normal",
            [
                [0.368, 0.311, 0.719],
                [0.097, 0.118, 0.140],
                [0.0, 0.0, 0.0],
            ],
        ),
        (
            "example",
            "costa2d",
            [
                [0.340, 0.263, 0.912],
                [0.375, 0.348, 0.769],
                [0.282, 0.205, 0.731],
            ],
        ),
        (
            "example",
            "cosine",
            [
                [0.481, 0.460, 0.991],
                [0.490, 0.482, 0.980],
                [0.440, 0.409, 0.977],
            ],
        ),
        (
            "example",
            "normal",
            [
                [0.052, 0.051, 0.054],
                [0.017, 0.016, 0.017],
                [0.0, 0.0, 0.0],
            ],
        ),
    ];
    for (model, id, w) in want {
        let m = load(model).unwrap();
        let g = skewwind::approaches::grid(
            skewwind::formulation::by_id(id).unwrap(),
            &COSTA3D,
            m.as_ref(),
        )
        .unwrap();
        for (s, ws) in g.stats().iter().zip(w) {
            let got = [s.mean, s.median, s.max];
            for (x, y) in got.iter().zip(ws) {
                assert!((x - y).abs() < 5.1e-4, "{model} {id}: {got:?} vs {ws:?}");
            }
        }
        // costa2d1d is costa2d to 3 digits in this measure (the axial part is small in A_b).
        if id == "costa2d" {
            let g1 = skewwind::approaches::grid(&COSTA2D1D, &COSTA3D, m.as_ref()).unwrap();
            for (a, b) in g1.stats().iter().zip(g.stats()) {
                assert!((a.mean - b.mean).abs() < 5e-4, "{model}: {a:?} vs {b:?}");
                assert!(
                    (a.median - b.median).abs() < 5e-4,
                    "{model}: {a:?} vs {b:?}"
                );
                assert!((a.max - b.max).abs() < 5e-4, "{model}: {a:?} vs {b:?}");
            }
            assert_eq!(g.flagged().get("in_band"), Some(&10));
        }
        if id == "normal" {
            assert_eq!(g.in_domain(), 5);
            // At β = 0 normal has costa3d's flutter derivatives (rounding only).
            assert!(g.stats()[2].max <= 1e-14, "{model}: {:?}", g.stats()[2]);
        }
        if model == "bjornafjord-constrained" && id != "normal" {
            // From β = 40° on, the mean over θ of both errors lies in [0.78, 1.02].
            for pick in [|e: &Errors| e.a_b, |e: &Errors| e.flutter] {
                for (beta, v) in g.mean_over_theta(pick) {
                    if beta >= 40.0 {
                        assert!((0.78..=1.02).contains(&v), "{id} β {beta}: {v}");
                    }
                }
            }
        }
        if model == "bjornafjord-constrained" && id == "costa2d" {
            // The largest flutter-derivative error is at β = 45°, θ = −5°, where the norm of
            // costa3d's 18 derivatives is 1.47 (5.10 to 5.72 at β = 0).
            let (at_max, _) = g
                .points
                .iter()
                .filter_map(|(p, e)| e.as_ref().map(|e| (*p, e.flutter)))
                .fold(((0.0, 0.0), f64::MIN), |a, b| if b.1 > a.1 { b } else { a });
            assert_eq!(at_max, (45.0, -5.0));
            let norm = |beta: f64, theta: f64| {
                let d = derivatives_jacobian(&COSTA3D, &at(m.as_ref(), beta, theta, 30.0))
                    .unwrap()
                    .0;
                d.iter().map(|x| x * x).sum::<f64>().sqrt()
            };
            assert!((norm(45.0, -5.0) - 1.474).abs() < 1e-3);
            assert!((norm(0.0, -10.0) - 5.096).abs() < 1e-3);
            assert!((norm(0.0, 10.0) - 5.716).abs() < 1e-3);
        }
    }
}

/// Mutations: a 1 % change of one entry of a printed form is caught by its comparison with
/// the AD Jacobian (eq 22 of normal, eqs 140–141 and 154 of costa2d, eq 167 of the axial
/// part): unmutated, the printed form is the AD Jacobian to 1e-12; with any one non-zero entry
/// changed by 1 %, the relative Frobenius error exceeds 1e-6. The number of entries mutated
/// is pinned, so that the test cannot pass on an empty selection.
#[test]
fn a_one_percent_change_of_a_printed_entry_is_caught() {
    use skewwind::formulation::costa2d::axial::{a_delta_axial_eq167, axial_cx, axial_force_ls};
    use skewwind::formulation::costa2d::{a_b_lnw_gw_eq141, a_delta_gw_eq154, mean_plane, Reading};
    use skewwind::formulation::normal::a_b_eq22;
    let m = load("example").unwrap();
    let st0 = at(m.as_ref(), 0.0, 3.0, 30.0);
    let st = at(m.as_ref(), 35.0, 3.0, 30.0);
    // Mutates each selected entry of `p` in turn; returns how many were mutated.
    let mutate = |name: &str, p: &[f64], j: &[f64], keep: &dyn Fn(f64) -> bool| -> usize {
        let e0 = rel_err(p, j);
        assert!(e0 < 1e-12, "{name} unmutated: {e0:e}");
        let mut n = 0;
        for k in (0..p.len()).filter(|&k| keep(p[k])) {
            let mut q = p.to_vec();
            q[k] *= 1.01;
            let e = rel_err(&q, j);
            assert!(e > 1e-6, "{name} entry {k}: {e:e}");
            n += 1;
        }
        n
    };
    // Eq 22 against normal's AD A_b at β = 0: the six entries D, L, M × u, w.
    let p = a_b_eq22(&st0).unwrap();
    let j = NORMAL.linearise(&st0).unwrap().a_b;
    let n = mutate("eq 22", p.as_slice(), j.as_slice(), &|x| x != 0.0);
    assert_eq!(n, 6);
    // Eq 141 (eq 140 rotated by T_LnwGw) against costa2d's AD A_b in Lnw rows.
    let mp = mean_plane(&st).unwrap();
    let p = a_b_lnw_gw_eq141(&st, &mp, false);
    let j = skewwind::frames::block6(&mp.t_lnw_gw) * COSTA2D.linearise(&st).unwrap().a_b;
    let n = mutate("eq 141", p.as_slice(), j.as_slice(), &|x| x.abs() > 1e-9);
    assert_eq!(n, 9);
    // Eq 154 in Gw against the AD A_Δ: the entries above 1e-3 of the largest.
    let p = a_delta_gw_eq154(&st, &mp, Reading::Lnw);
    let j = COSTA2D.linearise(&st).unwrap().a_delta;
    let big = p.abs().max();
    let n = mutate("eq 154", p.as_slice(), j.as_slice(), &|x| {
        x.abs() > 1e-3 * big
    });
    assert_eq!(n, 15);
    // Eq 167 against the AD A_Δ of the axial part alone (its Ls force, columns in Gw).
    let cx = axial_cx(m.as_ref()).unwrap();
    let p = a_delta_axial_eq167(&st, cx);
    let l =
        skewwind::formulation::at_rest::linearise(|mm| Ok(axial_force_ls(&st, cx, mm))).unwrap();
    let j = l.a_delta * skewwind::frames::block6(&st.wind.t_gw_ls());
    let n = mutate("eq 167", p.as_slice(), j.as_slice(), &|x| x != 0.0);
    assert_eq!(n, 4);
}

/// Eqs 207–209 and eqs 1–2 (the mean loads as printed) against each formulation's mean force
/// at rest, in Ls, with the numbers the audit checks cannot show: the three approaches'
/// loads differ at a skew wind (so equal values are not a coincidence of the mapping), a
/// printed form with U in place of U_yz or B in place of B² for the moment is caught, and the
/// 2D and cosine loads have no x, ry, rz part.
#[test]
fn mean_loads_as_printed_eqs_1_2_207_209() {
    use skewwind::formulation::normal::mean_force_ls_eq2;
    use skewwind::formulation::relations::{mean_load_ls_printed, MeanLoadApproach as A};
    let m = load("bjornafjord-constrained").unwrap();
    let st = at(m.as_ref(), 35.0, 2.0, 30.0);
    let t = skewwind::frames::block6(&st.wind.t_ls_gw());
    let rest = Motion::<f64>::rest();
    let mut loads = Vec::new();
    for (a, f) in [
        (A::ThreeD, &COSTA3D as &dyn DynFormulation),
        (A::CosineRule, &COSINE),
        (A::TwoD, &COSTA2D),
    ] {
        let p = mean_load_ls_printed(a, &st).unwrap();
        let e = t * f.force(&st, &rest).unwrap();
        assert!(
            rel_err(p.as_slice(), e.as_slice()) < 1e-12,
            "{a:?}: {p} vs {e}"
        );
        loads.push(p);
    }
    assert!(rel_err(loads[1].as_slice(), loads[0].as_slice()) > 0.05);
    assert!(rel_err(loads[2].as_slice(), loads[1].as_slice()) > 1e-3);
    for l in &loads[1..] {
        assert_eq!((l[0], l[4], l[5]), (0.0, 0.0, 0.0));
    }
    // U in place of U_yz in eq 207 (the cosine rule's speed without its cos²β): caught.
    let q_ratio = u_yz_sq_ratio(st.wind.beta(), st.wind.theta());
    assert!((q_ratio - 0.6716).abs() < 1e-3, "{q_ratio}");
    let wrong = loads[2] / q_ratio;
    let e2 = t * COSTA2D.force(&st, &rest).unwrap();
    assert!(rel_err(wrong.as_slice(), e2.as_slice()) > 0.4);
    // eq 2 at β = 0: exact; B in place of B² for the moment: caught.
    let st0 = at(m.as_ref(), 0.0, 2.0, 30.0);
    let t0 = skewwind::frames::block6(&st0.wind.t_ls_gw());
    let p = mean_force_ls_eq2(&st0).unwrap();
    let e = t0 * NORMAL.force(&st0, &rest).unwrap();
    assert!(rel_err(p.as_slice(), e.as_slice()) < 1e-12);
    let mut w = p;
    w[3] /= st0.section.b();
    assert!(rel_err(w.as_slice(), e.as_slice()) > 1e-3);
    assert!(mean_force_ls_eq2(&at(m.as_ref(), 30.0, 2.0, 30.0)).is_err());
}

/// The example model with a NaN axial coefficient C_x: only the 3D approach reads it, so
/// of the mean loads' three pairs only the 3D one has a NaN error.
#[derive(Debug)]
struct NanAxial(std::sync::Arc<dyn DynModel>);
impl CoefficientModel for NanAxial {
    fn name(&self) -> String {
        format!("{} with C_x = NaN", self.0.model_name())
    }
    fn c_ls<D: Real>(&self, beta: D, theta: D) -> skewwind::Result<Vector6<D>> {
        let mut v = c_ls(self.0.as_ref(), beta, theta)?;
        v[0] = c::<D>(f64::NAN);
        Ok(v)
    }
}

/// A NaN error fails the relation checks: `relations.mean_loads_eq207_209` reduces its
/// three pairs NaN-keeping (`check::max_err`), where `f64::max` kept the finite cosine and 2D
/// errors and passed the check.
#[test]
fn a_nan_error_fails_the_mean_load_relation_check() {
    use skewwind::audit::{run_check, sample::Sample, Status};
    use skewwind::formulation::relations::CHECKS;
    let check = CHECKS
        .iter()
        .find(|c| c.id == "relations.mean_loads_eq207_209")
        .unwrap();
    let base = load("example").unwrap();
    let wind = MeanWind::from_degrees(35.0, 2.0, 30.0).unwrap();
    let good = Sample::with_model(wind, base.clone(), false);
    let bad = Sample::with_model(wind, std::sync::Arc::new(NanAxial(base)), false);
    // the same wind on the example model: exact (the 2D, cosine and 3D pairs all evaluated)
    assert!(!skewwind::formulation::costa2d::band::in_band(&wind));
    let e = check.at(&good).unwrap().unwrap().printed;
    assert!(e < 1e-12, "{e}");
    assert_eq!(
        run_check(check, std::slice::from_ref(&good), &[]).status,
        Status::Exact
    );
    // the NaN of the 3D pair is kept: an infinite error, a failed check
    let m = check.at(&bad).unwrap().unwrap();
    assert_eq!(m.printed, f64::INFINITY);
    let r = run_check(check, std::slice::from_ref(&bad), &[]);
    assert_eq!(r.status, Status::Failed, "{:?}", r.errors);
    assert!(r.errors.is_empty(), "{:?}", r.errors);
}

/// Relation (a′) at cos β > 0: without the mirror the 3D image is still costa2d while the
/// turbulence does not flip the side (1 % turbulence, |cos β| ≥ 0.2), and differs by the
/// mirrored parts, of the size of the force, at an instant when a lateral gust flips it.
#[test]
fn relation_a_without_the_mirror_holds_until_the_side_flips() {
    let m = load("bjornafjord-constrained").unwrap();
    let nm = Eq211NoMirror(m.as_ref());
    for beta in [0.0, 20.0, 45.0, 65.0, 75.0, -50.0] {
        for theta in [-4.0, 0.0, 3.0] {
            let st = at(m.as_ref(), beta, theta, 30.0);
            let s3 = with_model(&st, &nm);
            let d = Vector3::new(0.6, -0.5, 0.62);
            let small = Motion::turbulence(d * (0.3 / d.norm()));
            let e = rel_err(
                COSTA2D.force(&st, &small).unwrap().as_slice(),
                COSTA3D.force(&s3, &small).unwrap().as_slice(),
            );
            assert!(e < 1e-12, "{beta} {theta}: {e:e}");
        }
    }
    let st = at(m.as_ref(), 72.0, 0.0, 30.0);
    let s3 = with_model(&st, &nm);
    let gust = Motion::turbulence(Vector3::new(1.5, 15.0, 1.5));
    let e = rel_err(
        COSTA2D.force(&st, &gust).unwrap().as_slice(),
        COSTA3D.force(&s3, &gust).unwrap().as_slice(),
    );
    assert!(e > 1.0 && e < 2.5, "{e}");
}

/// The Ls closed form of the 2D linearisation ("An equivalent closed form in Ls"), with the
/// plane state (F, J) of the element's own (U_y, U_z) read from the printed forms (eqs 134,
/// 142) at β = 0° or 180°, is the AD linearisation of costa2d and its printed eqs 140–156.
#[test]
fn ls_closed_form_is_the_2d_linearisation() {
    for (name, m) in models() {
        for beta in [10.0, 35.0, 60.0, 72.0, 110.0, 145.0, -30.0, -120.0, 180.0] {
            for theta in [-6.0, 0.0, 4.0] {
                let st = at(m.as_ref(), beta, theta, 30.0);
                let (b, t) = (st.wind.beta(), st.wind.theta());
                let delta = t.cos() * b.cos().abs();
                let (f, j) = edge_state_printed(&st, b.cos().signum(), delta).unwrap();
                let want = assemble_ls_closed_form(&st, &f, &j);
                let lin = COSTA2D.linearise(&st).unwrap();
                let (ab, ad, add) = printed_gw_2d(&st).unwrap();
                let p: Vec<f64> = [ab.as_slice(), ad.as_slice(), add.as_slice()].concat();
                let e = rel_err(&stack(&want), &stack(&lin));
                let ep = rel_err(&stack(&want), &p);
                assert!(
                    e < 1e-12 && ep < 1e-12,
                    "{name} {beta} {theta}: {e:e} {ep:e}"
                );
                assert!(rel_err(want.f0.as_slice(), lin.f0.as_slice()) < 1e-12);
            }
        }
    }
}

/// The remainder of the printed linear forms (eqs 22 and 39 for normal, eqs 141, 154, 156
/// for costa2d), with turbulence, Δ and Δ̇ scaled together by ε, is of second order: its
/// log–log slope between ε = 0.08 and 0.005 is 2.
#[test]
fn second_order_slopes_of_eqs_39_and_152() {
    let m = load("bjornafjord-constrained").unwrap();
    let fm = finite_motion(30.0);
    let rest = Motion::<f64>::rest();
    let slope = |f: &dyn DynFormulation, st: &Setting, jm: Vector6<f64>| {
        let f0 = f.force(st, &rest).unwrap();
        let r = |e: f64| (f.force(st, &rest.along(&fm, e)).unwrap() - f0 - jm * e).norm();
        (r(0.08) / r(0.005)).ln() / 16.0_f64.ln()
    };
    let st = at(m.as_ref(), 0.0, 4.0, 30.0);
    let jm = skewwind::formulation::normal::a_b_eq22(&st).unwrap() * fm.a
        + skewwind::formulation::normal::a_delta_eq39(&st).unwrap() * fm.delta
        + skewwind::formulation::normal::a_deltadot_eq39(&st).unwrap() * fm.delta_dot;
    let sn = slope(&NORMAL, &st, jm);
    let st = at(m.as_ref(), 34.0, 6.0, 30.0);
    let (ab, ad, add) = printed_gw_2d(&st).unwrap();
    let s2 = slope(
        &COSTA2D,
        &st,
        ab * fm.a + ad * fm.delta + add * fm.delta_dot,
    );
    assert!(
        (sn - 2.0).abs() < 0.01 && (s2 - 2.0).abs() < 0.01,
        "{sn} {s2}"
    );
}

/// The normal formulation's flutter derivatives extracted in the Ls body axes are the classic
/// wind-axes forms only at θ = 0: at θ = 17° the example model's kP1* is not −2C_D.
#[test]
fn normal_ls_derivatives_differ_from_the_wind_axes_forms_off_theta_0() {
    let m = load("example").unwrap();
    let st = at(m.as_ref(), 0.0, 17.0, 30.0);
    let kp1 = derivatives_jacobian(&NORMAL, &st).unwrap().0[0];
    let cd = c_gw(m.as_ref(), 0.0, st.wind.theta()).unwrap()[0];
    assert!((kp1 + 1.867).abs() < 1e-3, "{kp1}");
    assert!((2.0 * cd - 2.511).abs() < 1e-3, "{cd}");
}
