//! Audit checks of the normal-wind theory (Ch. 2, eqs 3–39).
//!
//! The theory exists at β = 0° and 180° only, so every check takes the sample's θ, U and
//! coefficient model and evaluates at both β (the sample's own β is not used), with a drag
//! reference height H drawn per sample from {0.7, 3.5, 31} m (every result must be
//! independent of it). The motion is restricted to the theory's inputs
//! $`(u, w, \Delta_M, \dot\Delta_D, \dot\Delta_L)`$ wherever the reference is a 3D quantity.

use super::*;
use crate::check::{max_err, rel_err, Check, Measure, Measured, Run, Sample};
use crate::coefficients::{c_ls, CoefficientModel};
use crate::formulation::at_rest::{self, value_and_jacobians, D6};
use crate::formulation::kinematics::{
    self, relative_angles, relative_wind_lsd, t_gw_lwd_exact, u2_tt_exact, Rotation,
};
use crate::formulation::{scanlan, second_order, DynFormulation};
use crate::frames::{r_y, r_z, MeanWind};
use crate::setting::{Section, DEFAULT_B, DEFAULT_RHO};
use rand::Rng;
use std::f64::consts::FRAC_PI_2;

const TOL: f64 = 1e-10;

/// The drag reference heights drawn by the checks (m).
pub const HEIGHTS: [f64; 3] = [0.7, 3.5, 31.0];

/// The sample's θ, U and model at β = 0° and 180°, with a random H.
fn settings(s: &Sample) -> Result<[Setting<'_>; 2]> {
    let h = HEIGHTS[s.rng().random_range(0..HEIGHTS.len())];
    let section = Section::new(DEFAULT_RHO, DEFAULT_B, h)?;
    let at = |b: f64| -> Result<Setting<'_>> {
        Ok(Setting {
            wind: MeanWind::new(b, s.wind.theta(), s.wind.u())?,
            section,
            model: s.model.as_ref(),
        })
    };
    Ok([at(0.0)?, at(PI)?])
}

/// The largest error of `f`'s (printed, reference) lists over both sides.
fn both(
    s: &Sample,
    f: impl Fn(&Setting) -> Result<(Vec<f64>, Vec<f64>)>,
) -> Result<Option<Measured>> {
    let mut worst = 0.0_f64;
    for st in settings(s)? {
        let (p, e) = f(&st)?;
        worst = max_err([worst, rel_err(&p, &e)]);
    }
    Ok(Some(Measured::printed(worst)))
}

/// The motion restricted to the inputs the normal-wind theory keeps:
/// $`u, w, \Delta_M = \Delta_{rYv}, \dot\Delta_D = \dot\Delta_{Xu}, \dot\Delta_L = \dot\Delta_{Zw}`$.
pub fn restrict<D: Real>(m: &Motion<D>) -> Motion<D> {
    let keep = [0usize, 2, 7, 9, 11];
    Motion::from_inputs(|i| {
        if keep.contains(&i) {
            m.input(i)
        } else {
            c::<D>(0.0)
        }
    })
}

fn flat3<D: Real>(m: &Matrix3<D>) -> SVector<D, 9> {
    SVector::<D, 9>::from_fn(|k, _| m[(k / 3, k % 3)])
}

/// A model with the components eq. (3)'s $`\boldsymbol B`$ drops (x, ry, rz) set to zero. A yaw
/// just below −180° (the 3D angles of a wind along −y, up to rounding) is read at +180°,
/// the branch the normal theory's β = 180° is, so a model that is not periodic in β is
/// evaluated on one side of its ±180° seam.
#[derive(Debug)]
struct Masked<'a>(&'a dyn DynModel);

impl CoefficientModel for Masked<'_> {
    fn name(&self) -> String {
        format!("{} without x, ry, rz", self.0.model_name())
    }
    fn c_ls<D: Real>(&self, beta: D, theta: D) -> Result<Vector6<D>> {
        let beta = if beta.re() < -3.0 {
            beta + c::<D>(2.0 * PI)
        } else {
            beta
        };
        let v = c_ls(self.0, beta, theta)?;
        let z = c::<D>(0.0);
        Ok(Vector6::new(z, v[1], v[2], v[3], z, z))
    }
}

/// The scale of a finite input whose flow angle moves by at most `turn` rad at scale 1:
/// 1, or less near |θ| = 90° so that the instantaneous inclination stays at most half-way
/// to ±90°. Beyond ±90° the wind comes from the other side of the girder: eq. 11's arcsin
/// (and the theory, which keeps β = 0) no longer describes it, while the 3D angles do.
fn finite_scale(s: &Sample, turn: f64) -> f64 {
    ((FRAC_PI_2 - s.wind.theta().abs()) / (2.0 * turn)).min(1.0)
}

/// A finite turbulence of 20 % of U in the theory's plane (v = 0), along the sample's
/// direction (scaled down near |θ| = 90°, [`finite_scale`]).
fn finite_turbulence(s: &Sample) -> Vector3<f64> {
    let d = s.direction;
    Vector3::new(d[0], 0.0, d[2]) * (0.2 * s.wind.u() * finite_scale(s, 0.2))
}

/// A finite motion in the theory's inputs: 10 % turbulence and velocities, 0.05 rad of
/// rotation (scaled down near |θ| = 90°, [`finite_scale`]).
fn finite_motion(s: &Sample) -> Motion<f64> {
    let d = s.direction;
    let u = s.wind.u();
    let k = finite_scale(s, 0.25);
    restrict(&Motion {
        a: d * (0.1 * u * k),
        delta: Vector6::new(0.0, 0.0, 0.0, 0.0, 0.05 * d[1] * k, 0.0),
        delta_dot: Vector6::new(d[2], 0.0, d[1], 0.0, 0.0, 0.0) * (0.1 * u * k),
    })
}

fn check_t_eq7(s: &Sample) -> Result<Option<Measured>> {
    let th = s.wind.theta();
    let e7 = t_lnw_ls_eq7(th);
    let product = (r_z(FRAC_PI_2) * r_y(-th)).transpose();
    let gw = t_ls_gw(0.0, th).transpose();
    let e12 = t_ls_lnw_eq12(th);
    // Eq. (5): the 6-DOF block applies eq. 7 to forces and moments alike.
    let v = Vector6::new(0.3, -1.1, 0.7, 2.0, -0.4, 0.9);
    let b5 = block6(&e7) * v;
    let b5_ref = Vector6::new(
        (e7 * v.fixed_rows::<3>(0))[0],
        (e7 * v.fixed_rows::<3>(0))[1],
        (e7 * v.fixed_rows::<3>(0))[2],
        (e7 * v.fixed_rows::<3>(3))[0],
        (e7 * v.fixed_rows::<3>(3))[1],
        (e7 * v.fixed_rows::<3>(3))[2],
    );
    // At 180°: Lnw = Gw(180°), a proper rotation with D along the wind and A along +x.
    let t180 = t_ls_gw(PI, th);
    let d180 = Vector3::new(0.0, -th.cos(), th.sin());
    let a180 = Vector3::new(1.0, 0.0, 0.0);
    let mut p: Vec<f64> = e7
        .iter()
        .chain(e7.iter())
        .chain(e12.iter())
        .copied()
        .collect();
    let mut e: Vec<f64> = product
        .iter()
        .chain(gw.iter())
        .chain(e7.transpose().iter())
        .copied()
        .collect();
    p.extend(b5.iter());
    e.extend(b5_ref.iter());
    p.extend(t180.column(0).iter().chain(t180.column(1).iter()));
    e.extend(d180.iter().chain(a180.iter()));
    p.push(t180.determinant());
    e.push(1.0);
    Ok(Some(Measured::printed(rel_err(&p, &e))))
}

fn check_eq10_vs_eq13(s: &Sample) -> Result<Option<Measured>> {
    let a = finite_turbulence(s);
    both(s, |st| {
        let bn = normal_beta(st)?;
        let f13 = force_ls_eq13(st, &a)?;
        let f10 = force_ls_eq10(st, &a)?;
        // Eqs (3)–(4) at a = 0: T_LnwLs F_mean,Ls = ½ρU² B_Lnw C_Lnw.
        let u = st.wind.u();
        let cl = st.model.value(bn, st.wind.theta())?;
        let b = st.section.b();
        let f3 = Vector6::new(0.0, cl[1] * b, cl[2] * b, cl[3] * b * b, 0.0, 0.0)
            * (0.5 * st.section.rho() * u * u);
        let f4 = mean_force(st)?;
        let f3_lnw = block6(&t_ls_lnw::<f64>(bn, st.wind.theta()).transpose()) * f3;
        let p: Vec<f64> = f13.iter().chain(f4.iter()).copied().collect();
        let e: Vec<f64> = f10.iter().chain(f3_lnw.iter()).copied().collect();
        Ok((p, e))
    })
}

fn check_u2_eq18(s: &Sample) -> Result<Option<Measured>> {
    both(s, |st| {
        let p = at_rest::value_and_jacobians::<2>(|m| {
            let m = restrict(m);
            let u = c::<D6>(st.wind.u()) + m.a[0];
            Ok(SVector::<D6, 2>::new(
                u2_eq18(st, &m.a),
                u * u + m.a[2] * m.a[2],
            ))
        })?;
        let e = at_rest::value_and_jacobians::<2>(|m| {
            let m = restrict(m);
            let x = kinematics::u2_exact(st, &m.a);
            Ok(SVector::<D6, 2>::new(x, x))
        })?;
        Ok((p, e))
    })
}

fn check_theta_eq19(s: &Sample) -> Result<Option<Measured>> {
    let af = finite_turbulence(s);
    both(s, |st| {
        let mut p = at_rest::scalar(|m| Ok(dtheta_eq19(st, &restrict(m).a)))?;
        let mut e = at_rest::scalar(|m| {
            let a = restrict(m).a;
            Ok(crate::scalar::atan2(a[2], a[0] + c::<D6>(st.wind.u())))
        })?;
        // Eqs (11), (12), (16) at a finite turbulence: the angle of (U+u, 0, w) from D.
        p.push(dtheta_exact(st, &af)?);
        e.push(af[2].atan2(st.wind.u() + af[0]));
        Ok((p, e))
    })
}

/// Eq. (14)–(15)'s exact $`T_{LnwLnw\sim}`$: $`T_{LnwLs}T_{LsLnw\sim}`$ with $`T_{LsLnw\sim} = T_{LsGw}(\beta,\tilde\theta)`$.
fn t_lnw_lnwt_exact<D: Real>(st: &Setting, a: &Vector3<D>) -> Result<Matrix3<D>> {
    let bn = normal_beta(st)?;
    let th = dtheta_exact(st, a)? + c::<D>(st.wind.theta());
    Ok(t_ls_lnw::<f64>(bn, st.wind.theta()).transpose().map(c::<D>) * t_ls_lnw(bn, th))
}

fn check_t_eq20(s: &Sample) -> Result<Option<Measured>> {
    let af = finite_turbulence(s);
    both(s, |st| {
        let bn = normal_beta(st)?;
        let mut p = at_rest::matrix3(|m| Ok(t_eq20(st, &restrict(m).a)))?;
        let mut e = at_rest::matrix3(|m| t_lnw_lnwt_exact(st, &restrict(m).a))?;
        // Eq. (15) explicit and eq. (14)'s chain at a finite turbulence.
        let dt = dtheta_exact(st, &af)?;
        let e15 = t_lnw_lnwt_eq15(dt);
        let prod15 = (r_y(st.wind.theta() + dt) * r_y(-st.wind.theta())).transpose();
        let chain14 = t_ls_lnw::<f64>(bn, st.wind.theta()) * e15;
        let direct = t_ls_lnw::<f64>(bn, st.wind.theta() + dt);
        p.extend(e15.iter().chain(chain14.iter()));
        e.extend(prod15.iter().chain(direct.iter()));
        Ok((p, e))
    })
}

fn check_c_eq21(s: &Sample) -> Result<Option<Measured>> {
    both(s, |st| {
        let bn = normal_beta(st)?;
        let p = value_and_jacobians::<6>(|m| c_eq21(st, &restrict(m).a))?;
        let e = value_and_jacobians::<6>(|m| {
            let th = dtheta_exact(st, &restrict(m).a)? + c::<D6>(st.wind.theta());
            c_lnw(st, bn, th)
        })?;
        Ok((p, e))
    })
}

/// $`\partial\tilde F_{b,Lnw}/\partial a`$ of eqs (13), (17) by AD.
fn a_b_by_ad(st: &Setting) -> Result<Matrix6x3<f64>> {
    let bn = normal_beta(st)?;
    let t = block6(&t_ls_lnw::<f64>(bn, st.wind.theta()).transpose());
    let (_, j) = jacobian::<3, 6, Error>(
        |a: SVector<DualSVec64<3>, 3>| {
            let mean = mean_force(st)?.map(c::<DualSVec64<3>>);
            Ok(t.map(c::<DualSVec64<3>>) * force_ls_eq13(st, &a)? - mean)
        },
        &SVector::<f64, 3>::zeros(),
    )?;
    Ok(j)
}

fn check_a_b_eq22(s: &Sample) -> Result<Option<Measured>> {
    both(s, |st| {
        Ok((
            a_b_eq22(st)?.as_slice().to_vec(),
            a_b_by_ad(st)?.as_slice().to_vec(),
        ))
    })
}

fn check_relative_eq23_25(s: &Sample) -> Result<Option<Measured>> {
    both(s, |st| {
        let p = value_and_jacobians::<4>(|m| {
            let (uu, ww, u2) = relative_wind_eq23_25(st, &restrict(m));
            Ok(SVector::<D6, 4>::new(uu, c::<D6>(0.0), ww, u2))
        })?;
        let e = value_and_jacobians::<4>(|m| {
            let m = restrict(m);
            let w = kinematics::relative_wind_gw(st, &m);
            Ok(SVector::<D6, 4>::new(w[0], w[1], w[2], u2_tt_exact(st, &m)))
        })?;
        Ok((p, e))
    })
}

fn check_rotation_eq27_29(s: &Sample) -> Result<Option<Measured>> {
    let fm = finite_motion(s);
    both(s, |st| {
        let mut p = value_and_jacobians::<3>(|m| relative_wind_lsd_eq27(st, &restrict(m)))?;
        let mut e = value_and_jacobians::<3>(|m| {
            Ok(relative_wind_lsd(st, &restrict(m), Rotation::Vector))
        })?;
        // At a finite motion (eq. 28's explicit matrix against the rotation vector).
        p.extend(relative_wind_lsd_eq27(st, &fm)?.iter());
        e.extend(relative_wind_lsd(st, &fm, Rotation::Vector).iter());
        let g = delta_rx_eq29(st, &fm)?;
        p.extend(t_lsd_ls_eq28(g).iter());
        e.extend(r_x(g).transpose().iter());
        Ok((p, e))
    })
}

fn check_theta_eq35(s: &Sample) -> Result<Option<Measured>> {
    both(s, |st| {
        let p = value_and_jacobians::<2>(|m| {
            let m = restrict(m);
            Ok(SVector::<D6, 2>::new(
                theta_eq26(st, &m)?,
                theta_eq35(st, &m),
            ))
        })?;
        let e = value_and_jacobians::<2>(|m| {
            let th = relative_angles(st, &restrict(m), Rotation::Vector)?.theta;
            Ok(SVector::<D6, 2>::new(th, th))
        })?;
        Ok((p, e))
    })
}

fn check_t_eq36(s: &Sample) -> Result<Option<Measured>> {
    both(s, |st| {
        let p = value_and_jacobians::<18>(|m| {
            let m = restrict(m);
            let a = flat3(&t_eq36(st, &m));
            let b = flat3(&t_lnw_lnwd_exact(st, &m)?);
            Ok(SVector::<D6, 18>::from_fn(|k, _| {
                if k < 9 {
                    a[k]
                } else {
                    b[k - 9]
                }
            }))
        })?;
        let e = value_and_jacobians::<18>(|m| {
            let t = flat3(&t_gw_lwd_exact(st, &restrict(m), Rotation::Vector)?);
            Ok(SVector::<D6, 18>::from_fn(|k, _| t[k % 9]))
        })?;
        // Eq. (32) explicit against its rotations, at the sample's θ.
        let th = st.wind.theta();
        let mut p = p;
        let mut e = e;
        p.extend(t_lsd_lnwd_eq32(th).iter());
        e.extend((r_y(th) * r_z(-FRAC_PI_2)).transpose().iter());
        Ok((p, e))
    })
}

fn check_u2_eq34(s: &Sample) -> Result<Option<Measured>> {
    both(s, |st| {
        let p = at_rest::scalar(|m| Ok(u2_eq34(st, &restrict(m))))?;
        let e = at_rest::scalar(|m| Ok(u2_tt_exact(st, &restrict(m))))?;
        Ok((p, e))
    })
}

fn check_c_eq37(s: &Sample) -> Result<Option<Measured>> {
    both(s, |st| {
        let bn = normal_beta(st)?;
        let p = value_and_jacobians::<6>(|m| c_eq37(st, &restrict(m)))?;
        let e = value_and_jacobians::<6>(|m| c_lnw(st, bn, theta_eq26(st, &restrict(m))?))?;
        Ok((p, e))
    })
}

fn printed_stack(st: &Setting) -> Result<Vec<f64>> {
    let mut out: Vec<f64> = a_b_eq22(st)?.as_slice().to_vec();
    out.extend(a_delta_eq39(st)?.as_slice());
    out.extend(a_deltadot_eq39(st)?.as_slice());
    Ok(out)
}

fn ad_stack(st: &Setting) -> Result<Vec<f64>> {
    let lin = NORMAL.linearise(st)?;
    let mut out: Vec<f64> = lin.a_b.as_slice().to_vec();
    out.extend(lin.a_delta.as_slice());
    out.extend(lin.a_deltadot.as_slice());
    Ok(out)
}

fn check_a_motion_eq39(s: &Sample) -> Result<Option<Measured>> {
    both(s, |st| Ok((printed_stack(st)?, ad_stack(st)?)))
}

fn check_eq30_vs_3d(s: &Sample) -> Result<Option<Measured>> {
    let fm = finite_motion(s);
    let ft = Motion::turbulence(finite_turbulence(s));
    both(s, |st| {
        let bn = normal_beta(st)?;
        let masked = Masked(st.model);
        let s3 = Setting {
            model: &masked,
            ..*st
        };
        let mean3 = kinematics::mean_force_gw(&s3)?;
        let mean = mean_force(st)?;
        let f30 = force_gw_eq30(st, &fm)? - mean;
        let f3 = kinematics::motion_force_gw(&s3, &fm)? - mean3;
        // Eq. (13) (turbulence alone), rotated to Lnw.
        let t = block6(&t_ls_lnw::<f64>(bn, st.wind.theta()).transpose());
        let f13 = t * force_ls_eq13(st, &ft.a)? - mean;
        let f3t = kinematics::motion_force_gw(&s3, &ft)? - mean3;
        let p: Vec<f64> = f30
            .iter()
            .chain(f13.iter())
            .chain(mean.iter())
            .copied()
            .collect();
        let e: Vec<f64> = f3
            .iter()
            .chain(f3t.iter())
            .chain(mean3.iter())
            .copied()
            .collect();
        Ok((p, e))
    })
}

/// The sign flips of the element-axis (Ls) derivatives at β = 180° relative to the wind-axis
/// ones at θ = 0: those odd under β → 180° − β (P5, P6, H2, H3, H5, H6, A1, A4).
pub const ODD_UNDER_Y_MIRROR: [usize; 8] = [4, 5, 7, 8, 10, 11, 12, 15];

/// The wind-axis Gw jet $`(C, \partial_\theta C)`$ at the setting (β ∈ {0, π}), by AD in θ.
fn gw_jet_theta(st: &Setting) -> Result<Jet> {
    let bn = normal_beta(st)?;
    let (v, j) = jacobian::<1, 6, Error>(
        |x: SVector<DualSVec64<1>, 1>| c_gw(st.model, c::<DualSVec64<1>>(bn), x[0]),
        &SVector::<f64, 1>::new(st.wind.theta()),
    )?;
    Ok(Jet {
        c: v,
        d_beta: Vector6::zeros(),
        d_theta: j.column(0).into(),
    })
}

fn check_flutter_eq39(s: &Sample) -> Result<Option<Measured>> {
    let mut worst = 0.0_f64;
    for st in settings(s)? {
        let bn = normal_beta(&st)?;
        let lin = NORMAL.linearise(&st)?;
        // In the wind axes, at the sample's θ.
        let w = wind_axes_derivatives(&lin.a_delta, &lin.a_deltadot, &st);
        let classic = classic_normal_wind(&gw_jet_theta(&st)?);
        worst = max_err([worst, rel_err(&w.0, &classic.0)]);
        // In the element's Ls axes, at θ = 0 (180°: the odd ones change sign).
        let st0 = Setting {
            wind: MeanWind::new(bn, 0.0, st.wind.u())?,
            ..st
        };
        let l = scanlan::from_linearisation(&NORMAL.linearise(&st0)?, &st0)
            .in_convention(Convention::Scanlan, bn);
        let mut classic0 = classic_normal_wind(&gw_jet_theta(&st0)?);
        if bn != 0.0 {
            for i in ODD_UNDER_Y_MIRROR {
                classic0.0[i] = -classic0.0[i];
            }
        }
        worst = max_err([worst, rel_err(&l.0, &classic0.0)]);
    }
    Ok(Some(Measured::printed(worst)))
}

fn check_h_invariance(s: &Sample) -> Result<Option<Measured>> {
    both(s, |st| {
        let at = |k: f64| -> Result<Vec<f64>> {
            ad_stack(&Setting {
                section: Section::new(st.section.rho(), st.section.b(), st.section.h() * k)?,
                ..*st
            })
        };
        let a = ad_stack(st)?;
        let p: Vec<f64> = a.iter().chain(&a).copied().collect();
        let e: Vec<f64> = at(2.0)?.into_iter().chain(at(0.2)?).collect();
        Ok((p, e))
    })
}

fn check_second_order(s: &Sample) -> Result<Option<Measured>> {
    let mut worst = 0.0_f64;
    for st in settings(s)? {
        let m = finite_motion(s);
        let jp_m = a_b_eq22(&st)? * m.a
            + a_delta_eq39(&st)? * m.delta
            + a_deltadot_eq39(&st)? * m.delta_dot;
        let (e, _) = second_order::remainder_error(&NORMAL, &st, &m, &jp_m)?;
        worst = max_err([worst, e]);
    }
    Ok(Some(Measured::printed(worst)))
}

/// The normal-wind checks.
/// Eqs 1–2 (scalar, per component) vs the formulation's mean force at rest in Ls.
fn check_mean_eq1_2(s: &Sample) -> Result<Option<Measured>> {
    both(s, |st| {
        let t = crate::frames::block6(&st.wind.t_ls_gw());
        let f = t * NORMAL.force(st, &Motion::<f64>::rest())?;
        Ok((
            mean_force_ls_eq2(st)?.as_slice().to_vec(),
            f.as_slice().to_vec(),
        ))
    })
}

pub static CHECKS: &[Check] = &[
    Check {
        id: "normal.T_LnwLs_eq7",
        source: "costa2023",
        audits: &["5", "6", "7", "12"],
        uses: &["43", "49"],
        compares: "eq 7's explicit T_LnwLs vs (R_z(π/2)R_y(−θ))ᵀ and vs T_GwLs(0,θ) (Lnw = Gw at β = 0); eq 12's matrix vs eq 7ᵀ; eq 5's block form (its zero blocks, eq 6) on a 6-vector; at β = 180° Lnw = Gw(180°): D along U, A = +x, det = +1",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::t_lnw_ls_eq7", "formulation::normal::t_ls_lnw_eq12"],
        run: Run::MeanWind(check_t_eq7),
    },
    Check {
        id: "normal.mean_force_eq1_2",
        source: "costa2023",
        audits: &["1", "2"],
        uses: &["3", "4", "7"],
        compares: "at β ∈ {0°, 180°}, random H: eq 2 per component, q A_ref C_i with q by eq 1 and A_ref = LB (LB² for the moment), for i = y, z, rx (x, ry, rz neglected) vs the formulation's mean force at rest (eqs 3–4 with the H-normalised drag) in Ls",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::mean_force_ls_eq2", "formulation::normal::dynamic_pressure_eq1"],
        run: Run::MeanWind(check_mean_eq1_2),
    },
    Check {
        id: "normal.f_eq10_vs_eq13",
        source: "costa2023",
        audits: &["3", "4", "10", "11", "13", "14"],
        uses: &["8", "9", "12", "15"],
        compares: "at β ∈ {0°, 180°}, random H: the non-linear force by eq 13 (Lnw~ coefficients, H-normalised drag, T_LsLnw T_LnwLnw~) vs eq 10 (Ls coefficients at θ~ of eq 11) at 20 % turbulence (v = 0); the mean force by eq 4 vs eq 3 rotated by T_LnwLs",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::force_ls_eq13", "formulation::normal::force_ls_eq10", "formulation::normal::mean_force"],
        run: Run::MeanWind(check_eq10_vs_eq13),
    },
    Check {
        id: "normal.U2_eq18",
        source: "costa2023",
        audits: &["8", "9", "18"],
        uses: &["51", "60"],
        compares: "at β ∈ {0°, 180°}: U~² ≈ U² + 2Uu (eq 18) and (U+u)² + w² (eqs 8–9) vs the 3D U~² = |U_Gw + a|² (eq 60) on (u, w): value and Jacobians",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::u2_eq18"],
        run: Run::MeanWind(check_u2_eq18),
    },
    Check {
        id: "normal.theta_eq19",
        source: "costa2023",
        audits: &["11", "12", "16", "19"],
        uses: &[],
        compares: "at β ∈ {0°, 180°}: Δθ~ ≈ w/U (eq 19) vs the angle atan2(w, U+u) of (U+u, 0, w) from D: value and Jacobian; Δθ~ = arcsin(U~_z/U~) − θ by eqs 11, 12, 16 vs that angle at 20 % turbulence",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::dtheta_eq19", "formulation::normal::dtheta_exact"],
        run: Run::MeanWind(check_theta_eq19),
    },
    Check {
        id: "normal.T_eq20",
        source: "costa2023",
        audits: &["14", "15", "20"],
        uses: &["11"],
        compares: "at β ∈ {0°, 180°}: eq 20 vs T_LnwLnw~ = T_LnwLs T_LsGw(β, θ~): value and Jacobian; eq 15 explicit vs (R_y(θ~)R_y(−θ))ᵀ and eq 14's chain T_LsLnw T_LnwLnw~ vs T_LsGw(β, θ~), at 20 % turbulence",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::t_eq20", "formulation::normal::t_lnw_lnwt_eq15"],
        run: Run::MeanWind(check_t_eq20),
    },
    Check {
        id: "normal.C_eq21",
        source: "costa2023",
        audits: &["21"],
        uses: &["4", "19"],
        compares: "at β ∈ {0°, 180°}: C_Lnw(θ~) (eq 4 at the exact θ~) vs C_Lnw + C'_Lnw w/U (eq 21): value and Jacobian",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::c_eq21", "formulation::normal::c_lnw"],
        run: Run::MeanWind(check_c_eq21),
    },
    Check {
        id: "normal.A_b_eq22",
        source: "costa2023",
        audits: &["17", "22"],
        uses: &["13"],
        compares: "at β ∈ {0°, 180°}, random H: AD of the buffeting force F~_b = F~_ad − F_mean (eqs 13, 17) w.r.t. (u, v, w), in Lnw vs eq 22 (χ = 1; the v column 0)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::a_b_eq22"],
        run: Run::MeanWind(check_a_b_eq22),
    },
    Check {
        id: "normal.relative_wind_eq23_25",
        source: "costa2023",
        audits: &["23", "24", "25"],
        uses: &["61", "62", "63", "64", "65"],
        compares: "at β ∈ {0°, 180°}, on (u, w, Δ_M, Δ̇_D, Δ̇_L): (U + u − Δ̇_D, 0, w − Δ̇_L) and U~~² (eqs 23–25) vs the 3D relative wind (eqs 61–65): value and Jacobians",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::relative_wind_eq23_25"],
        run: Run::MeanWind(check_relative_eq23_25),
    },
    Check {
        id: "normal.rotation_eq27_29",
        source: "costa2023",
        audits: &["27", "28", "29"],
        uses: &["66", "67"],
        compares: "at β ∈ {0°, 180°}: U~~_Ls≈ = R_x(Δ_rx)ᵀ T_LsLnw (U+u~~, 0, w~~) with Δ_rx = −SΔ_M (eqs 27–29) vs the 3D relative wind in the rotated element (eq 66, rotation vector Δ_M Y_v): value and Jacobians, and at a finite motion; eq 28 vs R_x(Δ_rx)ᵀ",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::relative_wind_lsd_eq27", "formulation::normal::t_lsd_ls_eq28", "formulation::normal::delta_rx_eq29"],
        run: Run::MeanWind(check_rotation_eq27_29),
    },
    Check {
        id: "normal.theta_eq35",
        source: "costa2023",
        audits: &["26", "35"],
        uses: &["69"],
        compares: "at β ∈ {0°, 180°}: θ~~ by eq 26 and by eq 35 (θ + w~~/U + Δ_M) vs θ~~ of the 3D relative wind (eq 69): value and Jacobians",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::theta_eq26", "formulation::normal::theta_eq35"],
        run: Run::MeanWind(check_theta_eq35),
    },
    Check {
        id: "normal.T_eq36",
        source: "costa2023",
        audits: &["31", "32", "36"],
        uses: &["92", "93"],
        compares: "at β ∈ {0°, 180°}: eq 36 and the chain T_LnwLs T_LsLs≈ T_Ls≈Lnw≈ (eqs 31–32) vs the 3D relative-wind axes T_GwLw≈ (eqs 92–93; Lnw = Gw, Lnw≈ = Lw≈ at β~~ = β): value and Jacobians (Δ_M column 0); eq 32 explicit vs (R_y(θ~~)R_z(−π/2))ᵀ",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::t_eq36", "formulation::normal::t_lnw_lnwd_exact", "formulation::normal::t_lsd_lnwd_eq32"],
        run: Run::MeanWind(check_t_eq36),
    },
    Check {
        id: "normal.U2_eq34",
        source: "costa2023",
        audits: &["34"],
        uses: &["64"],
        compares: "at β ∈ {0°, 180°}: U~~² ≈ U² + 2Uu~~ (eq 34) vs the 3D U~~² (eq 64): value and Jacobians",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::u2_eq34"],
        run: Run::MeanWind(check_u2_eq34),
    },
    Check {
        id: "normal.C_eq37",
        source: "costa2023",
        audits: &["37"],
        uses: &["4", "26", "35"],
        compares: "at β ∈ {0°, 180°}: C_Lnw(θ~~) (eq 26's θ~~) vs C_Lnw + C'_Lnw Δθ~~ with eq 35's Δθ~~ (eq 37): value and Jacobians",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::c_eq37"],
        run: Run::MeanWind(check_c_eq37),
    },
    Check {
        id: "normal.A_motion_eq39",
        source: "costa2023",
        audits: &["38", "39"],
        uses: &["22", "30", "33"],
        compares: "at β ∈ {0°, 180°}, random H: the AD Jacobians of the non-linear eq 30 − F_mean (eq 33) in Lnw (eq 38) w.r.t. a, Δ, Δ̇ vs eq 22 and eq 39's Δ_M, Δ̇_D, Δ̇_L columns (all 18 + 36 + 36 entries)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::a_delta_eq39", "formulation::normal::a_deltadot_eq39", "formulation::normal::a_b_eq22"],
        run: Run::MeanWind(check_a_motion_eq39),
    },
    Check {
        id: "normal.f_eq30_vs_3d",
        source: "costa2023",
        audits: &["13", "30", "31", "33"],
        uses: &["3", "61", "91"],
        compares: "at β ∈ {0°, 180°}: the non-linear buffeting force of eqs 30–33 at a finite (u, w, Δ_M, Δ̇_D, Δ̇_L), and of eq 13 at a finite (u, w), vs the 3D force (eqs 61–72, 91–93) of the model with C_x, C_ry, C_rz set to 0 (eq 3's B); and the mean forces",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::force_gw_eq30", "formulation::normal::force_ls_eq13"],
        run: Run::MeanWind(check_eq30_vs_3d),
    },
    Check {
        id: "normal.flutter_eq39",
        source: "costa2023",
        audits: &["39"],
        uses: &["104", "107", "108"],
        compares: "the 18 AD derivatives of the normal formulation read in the wind axes (D, L, M), Scanlan convention, vs the classic quasi-steady forms of eq 39 (kP1 = −2C_D, …) at the sample's θ, β ∈ {0°, 180°}; and read in the element's Ls axes at θ = 0 (at 180°: P5, P6, H2, H3, H5, H6, A1, A4 negated)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::classic_normal_wind", "formulation::normal::wind_axes_derivatives"],
        run: Run::MeanWind(check_flutter_eq39),
    },
    Check {
        id: "normal.H_invariance",
        source: "costa2023",
        audits: &[],
        uses: &["4", "22", "39"],
        compares: "at β ∈ {0°, 180°}: the AD matrices A_b, A_Δ, A_Δ̇ at H vs at 2H and 0.2H (H enters only as H·C_D with C_D = (B/H)C_Xu)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::c_lnw"],
        run: Run::MeanWind(check_h_invariance),
    },
    Check {
        id: "normal.second_order",
        source: "costa2023",
        audits: &[],
        uses: &["22", "30", "39"],
        compares: "at β ∈ {0°, 180°}: remainder (f~~(εm) − f~~(0) − ε(eqs 22, 39)m − ε³/6 D³f)/ε² vs ½ mᵀHm (AD, third-order dual) along a finite (u, w, Δ_M, Δ̇_D, Δ̇_L), ε for a 1e-3 rad flow-angle step",
        measure: Measure::Relative,
        tolerance: second_order::TOLERANCE,
        erratum: None,
        code: &["formulation::second_order::remainder_error", "formulation::normal::a_delta_eq39"],
        run: Run::MeanWind(check_second_order),
    },
];
