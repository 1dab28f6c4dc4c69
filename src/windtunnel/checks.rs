//! Audit checks of the wind-tunnel chapter (Costa 2023, Ch. 5): the rig's angles
//! (eqs 202–205, 210), the 2D and cosine-rule mappings (eqs 207–208, 211–212), the
//! symmetry extension (eq. 213), the Table 20 constraints of the shipped fit and the
//! least-squares set-up (eqs 214–217).
//!
//! Each printed form is compared with an independent construction: wind vectors rotated
//! by [`crate::frames::r_x`] / [`crate::frames::r_z`] and read back by
//! [`crate::frames::angles_from_wind`], the geometric yz projection, the mirror
//! symmetries, and forward-mode AD (never finite differences) for derivatives.

use super::angles;
use super::fit::{self, TABLE20_MAP};
use crate::check::{rel_err, Check, Draw, Measure, Measured, Run, Sample};
use crate::coefficients::polynomial::eq214;
use crate::coefficients::symmetry;
use crate::coefficients::term::Term;
use crate::coefficients::DynModel;
use crate::error::Result;
use crate::frames::normal_plane;
use crate::frames::{angles_from_wind, r_x, r_z, wrap_beta};
use crate::scalar::jacobian;
use nalgebra::{SVector, Vector3, Vector6};
use num_dual::DualSVec64;
use rand::Rng;
use std::f64::consts::{FRAC_PI_2, PI};
use std::sync::{Arc, OnceLock};

/// Tolerance of the angle and mapping checks (rounding only: every form is closed).
const TOL: f64 = 1e-12;
/// Tolerance of the Table 20 check (residual relative to the coefficient scale).
const TOL_FIT: f64 = 1e-10;
/// Largest |β_{rx=0}|, |rx| drawn (deg): eqs (202)–(203) hold on ]−90°, 90°[.
const RIG_MAX_DEG: f64 = 85.0;
/// $`U_{yz}/U`$ below which the yz projection is (nearly) degenerate: eq. (205)'s
/// $`1-\sin^2\beta\cos^2\theta`$ cancels there, so samples closer to β = ±90°, θ = 0 are
/// outside the domain of the printed-vs-geometric comparison (not an error of the form).
const MIN_UYZ: f64 = 0.05;
/// Distance (rad) from the joins β = 0, ±90°, 180° below which eq. (213) of a generic
/// (unconstrained) base model is not continuous, so the mirror check skips the sample.
const JOIN_MARGIN: f64 = 1e-6;

/// The rig's wind in the rolled girder's Ls system: the wind $`(0, 1, 0)`$ yawed by
/// $`R_z(\beta_{rx=0})`$, then seen from the girder rolled by $`R_x(rx)`$,
/// $`U = R_x(rx)^T R_z(\beta_{rx=0})\,(0, 1, 0)^T`$.
pub fn rig_wind(beta_rx0: f64, rx: f64) -> Vector3<f64> {
    r_x(rx).transpose() * r_z(beta_rx0) * Vector3::new(0.0, 1.0, 0.0)
}

/// The mean wind of (β, θ, U) in Ls built by rotations,
/// $`U_{Ls} = R_z(\beta)R_x(\theta)\,(0, U, 0)^T = U(-\cos\theta\sin\beta, \cos\theta\cos\beta, \sin\theta)`$.
pub fn wind_ls(beta: f64, theta: f64, u: f64) -> Vector3<f64> {
    r_z(beta) * r_x(theta) * Vector3::new(0.0, u, 0.0)
}

/// The printed rig map, eqs (202)–(204): (β_{rx=0}, rx) → (β, θ, θ_yz).
pub type RigMap = fn(f64, f64) -> (f64, f64, f64);

/// Eqs (202)–(204) as printed ([`angles::beta_theta_from_rig`], [`angles::theta_yz_rig`]):
/// $`\beta = \arctan\frac{\tan\beta_{rx=0}}{\cos rx}`$, $`\theta = -\arcsin(\cos\beta_{rx=0}\sin rx)`$,
/// $`\theta_{yz} = -rx`$.
pub fn rig_printed(beta_rx0: f64, rx: f64) -> (f64, f64, f64) {
    let (b, t) = angles::beta_theta_from_rig(beta_rx0, rx);
    (b, t, angles::theta_yz_rig(rx))
}

/// Error of a rig map against [`rig_wind`] read back by eqs (56)–(59) (atan2 form) and
/// $`\theta_{yz} = \operatorname{atan2}(U_z, U_y)`$, at four random rig settings of the sample.
pub fn rig_angles_error(s: &Draw, printed: RigMap) -> Result<f64> {
    let mut rng = s.rng();
    let lim = RIG_MAX_DEG.to_radians();
    let mut worst = 0.0_f64;
    for _ in 0..4 {
        let b0 = rng.random_range(-lim..=lim);
        let rx = rng.random_range(-lim..=lim);
        let w = rig_wind(b0, rx);
        let a = angles_from_wind(&w)?;
        let exact = [a.beta, a.theta, w[2].atan2(w[1])];
        let (b, t, ty) = printed(b0, rx);
        worst = worst.max(rel_err(&[b, t, ty], &exact));
    }
    Ok(worst)
}

fn check_rig(s: &Draw) -> Result<Option<Measured>> {
    Ok(Some(Measured::printed(rig_angles_error(s, rig_printed)?)))
}

/// The printed yz-projection map, eqs (205) and (210): (β, θ) → (θ_yz, U_yz/U).
pub type YzMap = fn(f64, f64) -> Option<(f64, f64)>;

/// Eqs (205) and (210) as printed ([`normal_plane::theta_yz_printed`], [`normal_plane::u_yz_ratio_printed`]):
/// $`\theta_{yz} = \arcsin\frac{\sin\theta}{\sqrt{1-\sin^2\beta\cos^2\theta}}`$,
/// $`U_{yz}/U = \sqrt{1-\sin^2\beta\cos^2\theta}`$.
pub fn yz_printed(beta: f64, theta: f64) -> Option<(f64, f64)> {
    Some((
        normal_plane::theta_yz_printed(beta, theta)?,
        normal_plane::u_yz_ratio_printed(beta, theta),
    ))
}

/// The yz projection of [`wind_ls`]: $`\theta_{yz} = \arcsin(U_z/U_{yz})`$,
/// $`U_{yz} = \sqrt{U_y^2+U_z^2}`$ (θ_yz ∈ [−90°, 90°], the range of eq. 205's arcsin).
pub fn yz_geometric(beta: f64, theta: f64, u: f64) -> (f64, f64) {
    let w = wind_ls(beta, theta, u);
    let uyz = w[1].hypot(w[2]);
    ((w[2] / uyz).asin(), uyz)
}

/// Error of a yz map against [`yz_geometric`] at the sample's wind; `None` near the
/// degenerate projection (see `MIN_UYZ`).
pub fn theta_yz_error(s: &Sample, printed: YzMap) -> Result<Option<f64>> {
    let (b, t, u) = (s.wind.beta(), s.wind.theta(), s.wind.u());
    let (ty, uyz) = yz_geometric(b, t, u);
    if uyz / u < MIN_UYZ {
        return Ok(None);
    }
    let Some((pt, pu)) = printed(b, t) else {
        return Ok(Some(f64::INFINITY));
    };
    // The arcsin's argument, not the angle: near θ_yz = ±90° (β = ±90°, θ ≠ 0) arcsin
    // turns a rounding of the argument into an angle error of its square root, a
    // conditioning of eq. (205)'s form, not an error in it (θ_yz ∈ [−90°, 90°] on both
    // sides, so equal sines are equal angles).
    Ok(Some(rel_err(&[pt.sin(), pu], &[ty.sin(), uyz / u])))
}

fn check_yz(s: &Sample) -> Result<Option<Measured>> {
    Ok(theta_yz_error(s, yz_printed)?.map(Measured::printed))
}

/// Three univariate curves $`C_i(\beta = 0, \cdot)`$ for i = y, z, rx (cubics, coefficients
/// in [−1, 1]) drawn from the sample's generator.
fn random_curves(s: &Sample) -> [[f64; 4]; 3] {
    let mut rng = s.rng();
    let mut out = [[0.0; 4]; 3];
    for curve in out.iter_mut() {
        for c in curve.iter_mut() {
            *c = rng.random_range(-1.0..1.0);
        }
    }
    out
}

fn curve_at(c: &[f64; 4], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, a| acc * x + a)
}

/// Eq. (211) as printed, with eqs (205) and (210) as printed:
/// $`C_i^{2D}(\beta,\theta) = C_i(0,\theta_{yz})\,U_{yz}^2/U^2`$ for i = y, z, rx, 0 for
/// x, ry, rz (β in [0°, 90°]; beyond, eq. 213 applies). `curves[m]` are the ascending
/// coefficients of $`C_i(0,\cdot)`$ for i = y, z, rx.
pub fn c_2d_printed(curves: &[[f64; 4]; 3], beta: f64, theta: f64) -> Option<Vector6<f64>> {
    let ty = normal_plane::theta_yz_printed(beta, theta)?;
    let q = normal_plane::u_yz_ratio_printed(beta, theta).powi(2);
    let mut out = Vector6::zeros();
    for (m, k) in [1, 2, 3].into_iter().enumerate() {
        out[k] = curve_at(&curves[m], ty) * q;
    }
    Some(out)
}

/// Eq. (212) as printed: $`C_i^{Cos}(\beta,\theta) = C_i(0,\theta)\cos^2\beta`$ for i = y, z,
/// rx, 0 for x, ry, rz.
pub fn c_cosine_printed(curves: &[[f64; 4]; 3], beta: f64, theta: f64) -> Vector6<f64> {
    let mut out = Vector6::zeros();
    for (m, k) in [1, 2, 3].into_iter().enumerate() {
        out[k] = curve_at(&curves[m], theta) * beta.cos().powi(2);
    }
    out
}

/// The 2D approach by its definition, eq. (207) renormalised by $`\tfrac12\rho B U^2`$:
/// the force $`\tfrac12\rho B U_{yz}^2 C_i(0, \theta_{yz})`$ of the geometric yz projection
/// of [`wind_ls`], divided by $`\tfrac12\rho B U^2`$.
fn c_2d_definition(curves: &[[f64; 4]; 3], beta: f64, theta: f64, u: f64) -> Vector6<f64> {
    let (rho, b) = (1.25, 1.0);
    let (ty, uyz) = yz_geometric(beta, theta, u);
    let mut out = Vector6::zeros();
    for (m, k) in [1, 2, 3].into_iter().enumerate() {
        let f = 0.5 * rho * b * uyz * uyz * curve_at(&curves[m], ty);
        out[k] = f / (0.5 * rho * b * u * u);
    }
    out
}

fn check_2d(s: &Sample) -> Result<Option<Measured>> {
    let (bs, _) = symmetry::reduce(s.wind.beta())?;
    let (t, u) = (s.wind.theta(), s.wind.u());
    let (ty, uyz) = yz_geometric(bs, t, u);
    // Off the singular line β* = 90°, θ ≠ 0 (θ_yz = ±90°, where eq. 205's arcsin is
    // ill-conditioned and the 2D approach itself is discontinuous, Sec. 5.5.2).
    if uyz / u < MIN_UYZ || ty.cos() < MIN_UYZ {
        return Ok(None);
    }
    let curves = random_curves(s);
    let exact = c_2d_definition(&curves, bs, t, u);
    Ok(Some(Measured::printed(
        match c_2d_printed(&curves, bs, t) {
            Some(p) => rel_err(p.as_slice(), exact.as_slice()),
            None => f64::INFINITY,
        },
    )))
}

fn check_cosine(s: &Sample) -> Result<Option<Measured>> {
    // "The Cosine rule is identical to the 2D approach when θ = 0" (Sec. 5.5.3).
    let (bs, _) = symmetry::reduce(s.wind.beta())?;
    let u = s.wind.u();
    if yz_geometric(bs, 0.0, u).1 / u < MIN_UYZ {
        return Ok(None);
    }
    let curves = random_curves(s);
    let exact = c_2d_definition(&curves, bs, 0.0, u);
    let p = c_cosine_printed(&curves, bs, 0.0);
    Ok(Some(Measured::printed(rel_err(
        p.as_slice(),
        exact.as_slice(),
    ))))
}

/// Eq. (213) around a base model: $`C_{Ls}(\beta,\theta) = T_{sym}\,C_{Ls}(\beta^*,\theta)`$.
pub fn extend_eq213(base: &dyn DynModel, beta: f64, theta: f64) -> Result<Vector6<f64>> {
    let (bs, t) = symmetry::reduce(beta)?;
    let v = base.value(bs, theta)?;
    Ok(Vector6::from_fn(|k, _| t[k] * v[k]))
}

fn check_symmetry(s: &Sample) -> Result<Option<Measured>> {
    let (b, t) = (s.wind.beta(), s.wind.theta());
    let near = |x: f64| (b - x).abs() < JOIN_MARGIN;
    if near(0.0) || near(FRAC_PI_2) || near(-FRAC_PI_2) || near(PI) || near(-PI) {
        return Ok(None);
    }
    let m = s.model.as_ref();
    let e = extend_eq213(m, b, t)?;
    let e_mx = extend_eq213(m, wrap_beta(-b), t)?;
    let e_my = extend_eq213(m, wrap_beta(PI - b), t)?;
    let (bs, _) = symmetry::reduce(b)?;
    // β*: the smallest angle between the line of U_xy and the y axis.
    let w = wind_ls(b, t, 1.0);
    let bs_geo = w[0].abs().atan2(w[1].abs());
    let mut printed: Vec<f64> = e_mx.iter().chain(e_my.iter()).copied().collect();
    let mut exact: Vec<f64> = (0..6)
        .map(|k| symmetry::T_X[k] * e[k])
        .chain((0..6).map(|k| symmetry::T_Y[k] * e[k]))
        .collect();
    if (0.0..=FRAC_PI_2).contains(&b) {
        printed.extend(e.iter());
        exact.extend(m.value(b, t)?.iter());
    }
    printed.push(bs);
    exact.push(bs_geo);
    Ok(Some(Measured::printed(rel_err(&printed, &exact))))
}

struct Constrained {
    model: Arc<dyn DynModel>,
    /// $`\sum_{ij}|c_{ij}|(\pi/2)^{i+j}`$ per component: a bound of |P| on the domain.
    scale: [f64; 6],
}

/// The scale of each component's Table 20 residuals: $`\sum_{ij} |c_{ij}| (\pi/2)^{i+j}`$,
/// the largest value a term can reach on the fitting domain.
pub fn constraint_scale(fitted: &crate::coefficients::fitted::FittedModel) -> [f64; 6] {
    let mut scale = [0.0; 6];
    for (k, sc) in scale.iter_mut().enumerate() {
        *sc = fitted
            .terms(k)
            .iter()
            .map(|t| t.c.abs() * FRAC_PI_2.powi((t.i + t.j) as i32))
            .sum::<f64>()
            .max(f64::MIN_POSITIVE);
    }
    scale
}

fn constrained() -> Result<&'static Constrained> {
    static CELL: OnceLock<Constrained> = OnceLock::new();
    if let Some(c) = CELL.get() {
        return Ok(c);
    }
    let fitted =
        crate::coefficients::builtin::fitted("bjornafjord-constrained").ok_or_else(|| {
            crate::Error::Invalid("the shipped fit bjornafjord-constrained is missing".into())
        })??;
    let scale = constraint_scale(&fitted);
    Ok(CELL.get_or_init(|| Constrained {
        model: Arc::new(fitted),
        scale,
    }))
}

/// The largest Table 20 residual of `model` (relative to `scale`) over every constraint
/// of [`TABLE20_MAP`] ([`fit::Constraint::residual`]), at a random θ ∈ [−90°, 90°] on
/// the β lines and β ∈ [0°, 90°] on the θ lines, both from `rng`; ∂P/∂β by AD.
pub fn table20_residual(model: &dyn DynModel, scale: &[f64; 6], rng: &mut impl Rng) -> Result<f64> {
    let th = rng.random_range(-FRAC_PI_2..=FRAC_PI_2);
    let be = rng.random_range(0.0..=FRAC_PI_2);
    let mut worst = 0.0_f64;
    for (k, rows) in TABLE20_MAP.iter().enumerate() {
        for c in rows.iter() {
            let free = match c.locus {
                fit::Locus::Beta(_) => th,
                fit::Locus::Theta(_) => be,
                fit::Locus::Point(..) => 0.0,
            };
            worst = worst.max(c.residual(model, k, free)?.abs() / scale[k]);
        }
    }
    Ok(worst)
}

fn check_table20(s: &Draw) -> Result<Option<Measured>> {
    let c = constrained()?;
    let mut rng = s.rng();
    Ok(Some(Measured::printed(table20_residual(
        c.model.as_ref(),
        &c.scale,
        &mut rng,
    )?)))
}

/// Eq. (214) as printed (maximum 2nd degree):
/// $`P = c_{00} + c_{01}\theta + c_{02}\theta^2 + c_{10}\beta + c_{11}\beta\theta + c_{12}\beta\theta^2 + c_{20}\beta^2 + c_{21}\beta^2\theta + c_{22}\beta^2\theta^2`$,
/// with `c[i][j]` = $`c_{ij}`$.
pub fn poly_eq214<D: crate::scalar::Real>(c: &[[D; 3]; 3], beta: D, theta: D) -> D {
    let (b, t) = (beta, theta);
    c[0][0]
        + c[0][1] * t
        + c[0][2] * t * t
        + c[1][0] * b
        + c[1][1] * b * t
        + c[1][2] * b * t * t
        + c[2][0] * b * b
        + c[2][1] * b * b * t
        + c[2][2] * b * b * t * t
}

/// Eq. (215) as printed: one row of the design matrix,
/// $`[1, \theta_k, \theta_k^2, \beta_k, \beta_k\theta_k, \beta_k\theta_k^2, \beta_k^2, \beta_k^2\theta_k, \beta_k^2\theta_k^2]`$.
pub fn design_row_eq215(beta: f64, theta: f64) -> [f64; 9] {
    let (b, t) = (beta, theta);
    [
        1.0,
        t,
        t * t,
        b,
        b * t,
        b * t * t,
        b * b,
        b * b * t,
        b * b * t * t,
    ]
}

/// Eq. (216) as printed: $`x = [c_{00}, c_{01}, c_{02}, c_{10}, c_{11}, c_{12}, c_{20}, c_{21}, c_{22}]^T`$.
pub fn unknowns_eq216(c: &[[f64; 3]; 3]) -> [f64; 9] {
    [
        c[0][0], c[0][1], c[0][2], c[1][0], c[1][1], c[1][2], c[2][0], c[2][1], c[2][2],
    ]
}

fn check_lsq(s: &Draw) -> Result<Option<Measured>> {
    let mut rng = s.rng();
    let mut c = [[0.0; 3]; 3];
    for row in c.iter_mut() {
        for v in row.iter_mut() {
            *v = rng.random_range(-1.0..1.0);
        }
    }
    const M: usize = 5;
    let pts: Vec<(f64, f64, f64)> = (0..M)
        .map(|_| {
            (
                rng.random_range(0.0..=FRAC_PI_2),
                rng.random_range(-FRAC_PI_2..=FRAC_PI_2),
                rng.random_range(-1.0..1.0),
            )
        })
        .collect();
    // Definition: P = Σ_{i,j ≤ 2} c_ij β^i θ^j, objective Σ_k (P(β_k, θ_k) − C_k)², its
    // gradient in c by AD (unknowns ordered as eq. 216, i.e. c_ij at 3i + j).
    let x0 = SVector::<f64, 9>::from_fn(|n, _| c[n / 3][n % 3]);
    let sum_def = |x: &SVector<DualSVec64<9>, 9>, b: f64, t: f64| {
        let mut p = DualSVec64::<9>::from_re(0.0);
        for i in 0..3 {
            for j in 0..3 {
                p += x[3 * i + j] * (b.powi(i as i32) * t.powi(j as i32));
            }
        }
        p
    };
    let (f, g) = jacobian::<9, 1, _>(
        |x| {
            let mut acc = DualSVec64::<9>::from_re(0.0);
            for &(b, t, ck) in &pts {
                let r = sum_def(&x, b, t) - ck;
                acc += r * r;
            }
            Ok::<_, crate::error::Error>(SVector::<_, 1>::new(acc))
        },
        &x0,
    )?;
    let _ = f;
    // The definition, eq. (214)'s general form (`coefficients::polynomial::eq214`).
    let terms: Vec<Term> = (0..9)
        .map(|n| Term {
            i: (n / 3) as u32,
            j: (n % 3) as u32,
            c: c[n / 3][n % 3],
        })
        .collect();
    let mut exact: Vec<f64> = pts.iter().map(|&(b, t, _)| eq214(&terms, b, t)).collect();
    exact.extend(pts.iter().map(|&(b, t, _)| {
        let cd = c.map(|r| r.map(DualSVec64::<9>::from_re));
        poly_eq214(&cd, DualSVec64::from_re(b), DualSVec64::from_re(t)).re
    }));
    exact.extend(g.iter());
    // Printed: A x (eqs 215–216) against b (eq. 217), then eq. (214) itself, then the
    // printed gradient 2 (A x − b)^T A.
    let x = unknowns_eq216(&c);
    let ax: Vec<f64> = pts
        .iter()
        .map(|&(b, t, _)| {
            design_row_eq215(b, t)
                .iter()
                .zip(&x)
                .map(|(a, v)| a * v)
                .sum()
        })
        .collect();
    let mut printed = ax.clone();
    printed.extend(pts.iter().map(|&(b, t, _)| poly_eq214(&c, b, t)));
    let mut grad = [0.0; 9];
    for (k, &(b, t, ck)) in pts.iter().enumerate() {
        let row = design_row_eq215(b, t);
        for n in 0..9 {
            grad[n] += 2.0 * (ax[k] - ck) * row[n];
        }
    }
    printed.extend(grad);
    Ok(Some(Measured::printed(rel_err(&printed, &exact))))
}

/// The wind-tunnel checks.
pub static CHECKS: &[Check] = &[
    Check {
        id: "windtunnel.rig_angles_eq202_204",
        source: "costa2023",
        audits: &["202", "203", "204"],
        uses: &["56", "58"],
        compares: "β, θ, θ_yz of the rig (4 random β_rx0, rx ∈ [−85°, 85°] per sample) by eqs 202–204 vs the wind R_x(rx)ᵀR_z(β_rx0)(0,1,0) read back by eqs 56–59 and atan2(U_z, U_y) (rad)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["windtunnel::checks::rig_printed", "windtunnel::angles::beta_theta_from_rig", "windtunnel::angles::theta_yz_rig"],
        run: Run::Draws(check_rig),
    },
    Check {
        id: "windtunnel.theta_yz_eq205_210",
        source: "costa2023",
        audits: &["205", "210"],
        uses: &[],
        compares: "θ_yz, U_yz/U by eqs 205, 210 vs the yz projection of U_Ls = R_z(β)R_x(θ)(0,U,0): arcsin(U_z/U_yz), U_yz = |(U_y, U_z)| (sines of θ_yz compared; skipped where U_yz/U < 0.05)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["frames::normal_plane::theta_yz_printed", "frames::normal_plane::u_yz_ratio_printed"],
        run: Run::MeanWind(check_yz),
    },
    Check {
        id: "windtunnel.two_d_eq211",
        source: "costa2023",
        audits: &["211"],
        uses: &["205", "207", "210"],
        compares: "C^2D at β* by eq 211 (with printed eqs 205, 210; random cubic C_i(0,·)) vs eq 207's force ½ρB U_yz² C_i(0, θ_yz) of the geometric yz projection / ½ρBU² (skipped where U_yz/U < 0.05 or cos θ_yz < 0.05: the singular line β* = 90°, θ ≠ 0)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["windtunnel::checks::c_2d_printed"],
        run: Run::MeanWind(check_2d),
    },
    Check {
        id: "windtunnel.cosine_rule_eq212",
        source: "costa2023",
        audits: &["212"],
        uses: &["207", "208"],
        compares: "C^Cos at (β*, θ = 0) by eq 212 vs the 2D approach's definition (eq 207 / ½ρBU², geometric projection): \"identical to the 2D approach when θ = 0\" (Sec. 5.5.3)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["windtunnel::checks::c_cosine_printed"],
        run: Run::MeanWind(check_cosine),
    },
    Check {
        id: "windtunnel.symmetry_eq213",
        source: "costa2023",
        audits: &["213"],
        uses: &[],
        compares: "eq 213 extension of the sample's model: C(−β) = T_x C(β), C(180°−β) = T_y C(β), C = base on [0°, 90°], β* = smallest angle between U_xy and y (joins β = 0, ±90°, 180° skipped)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["coefficients::symmetry::reduce", "windtunnel::checks::extend_eq213"],
        run: Run::MeanWind(check_symmetry),
    },
    Check {
        id: "windtunnel.table20_constraints",
        source: "costa2023",
        audits: &[],
        uses: &[],
        compares: "every Table 20 constraint (our column reading, fit::TABLE20_MAP) of the shipped bjornafjord-constrained fit at random θ, β; ∂P/∂β by AD; residual / Σ|c_ij|(π/2)^(i+j)",
        measure: Measure::Relative,
        tolerance: TOL_FIT,
        erratum: None,
        code: &["windtunnel::fit::TABLE20", "windtunnel::fit::Constraint::rows", "windtunnel::fit::fit_polynomial"],
        run: Run::Draws(check_table20),
    },
    Check {
        id: "windtunnel.lsq_eq214_217",
        source: "costa2023",
        audits: &["214", "215", "216", "217"],
        uses: &[],
        compares: "eq 214 and A x (eqs 215–216) at 5 random points vs Σ c_ij β^i θ^j; printed gradient 2(Ax − b)ᵀA (b by eq 217) vs AD of Σ_k (P_k − C_k)²",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["windtunnel::checks::poly_eq214", "windtunnel::checks::design_row_eq215", "windtunnel::checks::unknowns_eq216"],
        run: Run::Draws(check_lsq),
    },
];
