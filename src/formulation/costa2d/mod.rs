//! The 2D approach of the thesis' Sec. 3.6 (eqs 118–156) and its 1D axial part (eqs
//! 157–169), as two formulations: `costa2d` and `costa2d1d` (2D + 1D).
//!
//! **Assumption.** The 3D wind–structure interaction splits into a 2D problem in the plane
//! normal to the girder, where only the wind's yz projection acts, with the coefficients
//! of a wind normal to the girder at the projected angle of attack θ_yz; and (for
//! `costa2d1d`) a 1D axial drag along the girder.
//!
//! **Coefficients** (the 2D curves). The normal-plane drag, lift and moment are the
//! β = 0 Ls curves $`C_{y0}(\alpha) = C_y(0, \alpha)`$, $`C_{z0}(\alpha)`$, $`C_{rx0}(\alpha)`$ of the
//! coefficient model ([`curves`]): a `"model": "2d"` coefficient file gives them directly
//! (its value at β = 0 is its curve), a bivariate Ls model gives its β = 0 curves. The same
//! curves serve both sides of the element (S = ±1): the section's xz-plane symmetry, the
//! assumption of eq. 213. A `"cosine"` file is refused (it is already a skew-wind mapping).
//! In Lnw (eq. 4 at β = 0): $`C_D = (B/H)(\cos\alpha\,C_{y0} + \sin\alpha\,C_{z0})`$,
//! $`C_L = -\sin\alpha\,C_{y0} + \cos\alpha\,C_{z0}`$, $`C_M = -C_{rx0}`$ ([`c_lnw`]); H cancels.
//!
//! **Non-linear definition** (eqs 120–134, 143–147). The relative wind seen from the
//! rotated element, $`\tilde{\tilde U}_{Ls\approx} = R^T T_{LsGw}\tilde{\tilde U}_{Gw}`$ (eqs 61–66, the
//! rotation by the rotation vector as in costa3d), projects onto the element's yz plane:
//! $`\tilde{\tilde U}_{yz}`$, $`\tilde{\tilde\theta}_{yz} = \operatorname{atan2}(\tilde{\tilde U}_z, |\tilde{\tilde U}_y|)`$ and
//! $`\tilde{\tilde S} = \operatorname{sgn}\tilde{\tilde U}_y`$ (eqs 122–123, 127); the force is
//! ```math
//! \tilde{\tilde f}_{ad,Gw} = T_{GwLs}\,R\,T_{Ls\approx Lnw\approx}\,\tfrac12\rho\tilde{\tilde U}_{yz}^2\boldsymbol B_{Lnw}
//! C_{Lnw}(\tilde{\tilde\theta}_{yz})\quad(132,\ 143\text{–}144),
//! ```
//! which in Ls components is the plane force ([`plane_force`])
//! $`\tfrac12\rho\tilde{\tilde U}_{yz}^2[0,\ \tilde{\tilde S}BC_{y0},\ BC_{z0},\ \tilde{\tilde S}B^2C_{rx0},\ 0,\ 0]^T(\tilde{\tilde\theta}_{yz})`$,
//! a function of $`(\tilde{\tilde U}_{y\approx}, \tilde{\tilde U}_{z\approx})`$ alone. Both forms are coded
//! ([`force_gw_eq132`], [`force_gw_ls_form`]) and audited equal.
//!
//! **Printed linear forms**: eqs 135–142 ($`A_{b,Lnw}`$, [`a_b_lnw_eq140`]) and 148–156
//! ($`A_{\Delta,Lnw}`$, $`A_{\dot\Delta,Lnw}`$), transformed to Gw by $`T_{GwLnw} = T_{GwLs}T_{LsLnw}`$;
//! the axial part in [`axial`].
//!
//! **The ±90° band** ([`band`]). Near β = ±90° the linearisation breaks down (Sec. 3.6.2.2,
//! "Limitation"). Inside the band $`\cos\theta\,|\cos\beta| < \delta`$, δ = [`band::BAND_DELTA`],
//! the 2D part is the band rule's: its mean force and Jacobian interpolated linearly in
//! $`U_y`$ between the band edges $`U_y = \pm\delta U`$. The axial part is kept. Points in the
//! band are flagged (`in_band`), and the printed forms are absent there.

pub mod axial;
pub mod axial_checks;
pub mod band;
pub mod checks;

use super::kinematics::{relative_wind_gw, rotation_vector_matrix};
use super::{
    ActiveInputs, CoefficientInput, Equations, Flag, FlutterDerivatives, Form, Formulation, Info,
    Motion, SelfExcited, Setting,
};
use crate::check::{Check, Restriction};
use crate::coefficients::{c_ls, symmetry, Approach, CoefficientModel, DynModel};
use crate::error::{Error, Result};
use crate::formulation::scanlan::{extract, to_ls};
use crate::frames::normal_plane::{
    self, abs, mean_projection, project, t_lnw_gw, t_ls_lnw, theta_yz, u_yz_sq_ratio,
};
use crate::frames::{apply, block6, MeanWind};
use crate::scalar::{atan2, c, jacobian, Real};
use nalgebra::{Matrix3, Matrix3x2, Matrix6, Matrix6x3, SVector, Vector3, Vector6};
use num_dual::DualSVec64;
use std::f64::consts::FRAC_PI_2;

/// The β = 0 Ls curves at angle α: $`[C_{y0}, C_{z0}, C_{rx0}](\alpha)`$, eq. (207)'s
/// $`C_i(\beta = 0°, \theta_{yz})`$ (for a 2D coefficient file, its curves).
pub fn curves<D: Real>(model: &dyn DynModel, alpha: D) -> Result<[D; 3]> {
    let v = c_ls(model, c::<D>(0.0), alpha)?;
    Ok([v[1], v[2], v[3]])
}

/// Eq. (4) at β = 0 on the 2D curves:
/// $`C_{Lnw}(\alpha) = [C_D, 0, C_L, 0, C_M, 0]^T`$ with $`C_D = (B/H)(\cos\alpha C_{y0} + \sin\alpha C_{z0})`$
/// (drag normalised by H), $`C_L = -\sin\alpha C_{y0} + \cos\alpha C_{z0}`$, $`C_M = -C_{rx0}`$.
pub fn c_lnw<D: Real>(s: &Setting, alpha: D) -> Result<Vector6<D>> {
    let [cy, cz, crx] = curves(s.model, alpha)?;
    let (sa, ca) = (alpha.sin(), alpha.cos());
    let bh = s.section.b() / s.section.h();
    let z = c::<D>(0.0);
    Ok(Vector6::new(
        (cy * ca + cz * sa) * bh,
        z,
        cz * ca - cy * sa,
        z,
        -crx,
        z,
    ))
}

/// $`\boldsymbol B_{Lnw}\,v`$ with $`\boldsymbol B_{Lnw} = \operatorname{diag}(H, 0, B, 0, B^2, 0)`$ (eq. 133).
pub fn scale_b_lnw<D: Real>(s: &Setting, v: &Vector6<D>) -> Vector6<D> {
    let (b, h) = (s.section.b(), s.section.h());
    let z = c::<D>(0.0);
    Vector6::new(v[0] * h, z, v[2] * b, z, v[4] * (b * b), z)
}

/// The 2D force per unit length of a normal-plane wind $`(U_y, U_z)`$ in the element's
/// (possibly rotated) Ls components, $`(F_y, F_z, M_x)`$:
/// ```math
/// F = \tfrac12\rho(U_y^2 + U_z^2)\,[S\,BC_{y0},\ BC_{z0},\ S\,B^2C_{rx0}](\theta_{yz}),\qquad
/// \theta_{yz} = \operatorname{atan2}(U_z, |U_y|),\ S = \operatorname{sgn}U_y
/// ```
/// (eqs 133, 143 in Ls: $`T_{LsLnw}(\theta_{yz}, S)\boldsymbol B_{Lnw}C_{Lnw}(\theta_{yz})`$ mirrors y and rx
/// for S = −1). Zero for $`U_y = U_z = 0`$ (a wind along the element).
pub fn plane_force<D: Real>(s: &Setting, uy: D, uz: D) -> Result<Vector3<D>> {
    let z = c::<D>(0.0);
    if uy.re() == 0.0 && uz.re() == 0.0 {
        return Ok(Vector3::new(z, z, z));
    }
    let side = if uy.re() < 0.0 { -1.0 } else { 1.0 };
    let alpha = atan2(uz, abs(uy));
    let [cy, cz, crx] = curves(s.model, alpha)?;
    let b = s.section.b();
    let q = (uy * uy + uz * uz) * (0.5 * s.section.rho());
    Ok(Vector3::new(
        q * cy * (b * side),
        q * cz * b,
        q * crx * (b * b * side),
    ))
}

/// The plane force and its Jacobian $`J = \partial F/\partial(U_y, U_z)`$ at a normal-plane wind
/// (by AD of [`plane_force`]): the "plane state" the band rule interpolates.
pub fn plane_state(s: &Setting, uy: f64, uz: f64) -> Result<(Vector3<f64>, Matrix3x2<f64>)> {
    let (f, j) = jacobian::<2, 3, Error>(
        |x: SVector<DualSVec64<2>, 2>| plane_force(s, x[0], x[1]),
        &SVector::<f64, 2>::new(uy, uz),
    )?;
    Ok((f, j))
}

/// The relative wind in the rotated element $`\tilde{\tilde U}_{Ls\approx} = R^T T_{LsGw}\tilde{\tilde U}_{Gw}`$
/// (eqs 61–66) and the element rotation $`R = T_{LsLs\approx} = \exp([T_{LsGw}\Delta_{r,Gw}]_\times)`$.
pub fn relative_wind_rotated<D: Real>(s: &Setting, m: &Motion<D>) -> (Vector3<D>, Matrix3<D>) {
    let t = s.wind.t_ls_gw();
    let r = rotation_vector_matrix(&apply(&t, &m.rotation_gw()));
    let u = r.transpose() * apply(&t, &relative_wind_gw(s, m));
    (u, r)
}

/// A force and moment given in the rotated element's Ls~~, in Gw: $`T_{GwLs}R\,(f, m)`$.
pub fn rotated_to_gw<D: Real>(
    s: &Setting,
    r: &Matrix3<D>,
    f: Vector3<D>,
    mo: Vector3<D>,
) -> Vector6<D> {
    let t = s.wind.t_gw_ls();
    let (fg, mg) = (apply(&t, &(r * f)), apply(&t, &(r * mo)));
    Vector6::new(fg[0], fg[1], fg[2], mg[0], mg[1], mg[2])
}

/// The 2D force in Gw by its Ls form (the thesis definition, no band rule): the
/// [`plane_force`] of the relative wind in the rotated element, rotated back.
pub fn force_gw_ls_form<D: Real>(s: &Setting, m: &Motion<D>) -> Result<Vector6<D>> {
    let (u, r) = relative_wind_rotated(s, m);
    let f = plane_force(s, u[1], u[2])?;
    let z = c::<D>(0.0);
    Ok(rotated_to_gw(
        s,
        &r,
        Vector3::new(z, f[0], f[1]),
        Vector3::new(f[2], z, z),
    ))
}

/// Eqs (133), (129), (121)–(122): the turbulence force in the mean Lnw axes,
/// $`\tilde f_{ad,Lnw} = T_{LnwLnw\sim}\tfrac12\rho\tilde U_{yz}^2\boldsymbol B_{Lnw}C_{Lnw}(\tilde\theta_{yz})`$ with
/// $`T_{LnwLnw\sim} = T_{LnwLs}T_{LsLnw\sim}`$ (eq. 129's system at the instantaneous side S̃).
pub fn force_lnw_eq133<D: Real>(s: &Setting, a: &Vector3<D>) -> Result<Vector6<D>> {
    let (ty, _, side) = mean_projection(s.wind.beta(), s.wind.theta())?;
    let u = apply(
        &s.wind.t_ls_gw(),
        &Vector3::new(a[0] + c::<D>(s.wind.u()), a[1], a[2]),
    );
    let p = project(&u)?;
    let t = t_ls_lnw::<f64>(ty, side).transpose().map(c::<D>) * t_ls_lnw(p.theta_yz, p.side);
    let f = scale_b_lnw(s, &c_lnw(s, p.theta_yz)?) * (p.u_yz * p.u_yz * (0.5 * s.section.rho()));
    Ok(block6(&t) * f)
}

/// Eqs (143)–(144), (130), (122)–(123): the force with motion in the mean Lnw axes,
/// $`\tilde{\tilde f}_{ad,Lnw} = T_{LnwLs}\,T_{LsLs\approx}\,T_{Ls\approx Lnw\approx}\,\tfrac12\rho\tilde{\tilde U}_{yz}^2
/// \boldsymbol B_{Lnw}C_{Lnw}(\tilde{\tilde\theta}_{yz})`$.
pub fn force_lnw_eq143<D: Real>(s: &Setting, m: &Motion<D>) -> Result<Vector6<D>> {
    let (ty, _, side) = mean_projection(s.wind.beta(), s.wind.theta())?;
    let (u, r) = relative_wind_rotated(s, m);
    let p = project(&u)?;
    let t = t_ls_lnw::<f64>(ty, side).transpose().map(c::<D>) * r * t_ls_lnw(p.theta_yz, p.side);
    let f = scale_b_lnw(s, &c_lnw(s, p.theta_yz)?) * (p.u_yz * p.u_yz * (0.5 * s.section.rho()));
    Ok(block6(&t) * f)
}

/// Eq. (132): $`\tilde{\tilde f}_{ad,Gw} = T_{GwLs}\,T_{LsLnw}\,\tilde{\tilde f}_{ad,Lnw}`$ (eq. 143's force).
pub fn force_gw_eq132<D: Real>(s: &Setting, m: &Motion<D>) -> Result<Vector6<D>> {
    let t = t_gw_lnw(s)?;
    Ok(block6(&t.map(c::<D>)) * force_lnw_eq143(s, m)?)
}

/// $`T_{GwLnw} = T_{GwLs}\,T_{LsLnw}`$ at the mean wind (cos β ≠ 0).
pub fn t_gw_lnw(s: &Setting) -> Result<Matrix3<f64>> {
    Ok(t_lnw_gw(s.wind.beta(), s.wind.theta())?.transpose())
}

/// Eq. (134)'s mean force in Lnw: $`f_{mean,Lnw} = \tfrac12\rho U_{yz}^2\boldsymbol B_{Lnw}C_{Lnw}(\theta_{yz})`$.
pub fn mean_force_lnw(s: &Setting) -> Result<Vector6<f64>> {
    let (ty, r, _) = mean_projection(s.wind.beta(), s.wind.theta())?;
    let uyz = r * s.wind.u();
    Ok(scale_b_lnw(s, &c_lnw(s, ty)?) * (0.5 * s.section.rho() * uyz * uyz))
}

/// Eq. (211) with the eq. (213) mirror: a model's 2D-approach image as a bivariate field,
/// $`C^{2D}(\beta,\theta) = T_{sym}\,[0, C_{y0}, C_{z0}, C_{rx0}, 0, 0]^T(\theta_{yz})\,U_{yz}^2/U^2`$ with
/// θ_yz, U_yz at β* (eqs 205, 210). Fed to the 3D force it is the 2D force (relation (a),
/// `derivations/cosine-rule.md`). Singular at β* = 90°, θ ≠ 0 (an error).
#[derive(Clone, Copy, Debug)]
pub struct Eq211Mapped<'a> {
    base: &'a dyn DynModel,
}

impl<'a> Eq211Mapped<'a> {
    /// The 2D-approach image of `base`'s β = 0 curves.
    pub fn new(base: &'a dyn DynModel) -> Self {
        Self { base }
    }
}

impl CoefficientModel for Eq211Mapped<'_> {
    fn name(&self) -> String {
        format!("2D approach (eq 211) of {}", self.base.model_name())
    }
    fn c_ls<D: Real>(&self, beta: D, theta: D) -> Result<Vector6<D>> {
        let (bs, t) = symmetry::reduce(beta)?;
        let z = c::<D>(0.0);
        if (bs.re() - FRAC_PI_2).abs() <= 1e-12 {
            if theta.re().abs() > 1e-12 {
                return Err(Error::Model {
                    model: self.name(),
                    message: "eq. 211 is singular at β = ±90° with θ ≠ 0".into(),
                });
            }
            return Ok(Vector6::new(z, z, z, z, z, z));
        }
        let cv = curves(self.base, theta_yz(bs, theta))?;
        let q = u_yz_sq_ratio(bs, theta);
        Ok(Vector6::new(
            z,
            cv[0] * q * t[1],
            cv[1] * q * t[2],
            cv[2] * q * t[3],
            z,
            z,
        ))
    }
    fn approach(&self) -> Approach {
        Approach::TwoD
    }
}

/// The mean normal-plane state the printed forms are evaluated at.
#[derive(Clone, Copy, Debug)]
pub struct MeanPlane {
    /// θ_yz (eq. 205).
    pub theta_yz: f64,
    /// U_yz (eq. 210).
    pub u_yz: f64,
    /// S (eq. 127).
    pub side: f64,
    /// $`C_{Lnw}(\theta_{yz})`$ (C_D normalised by H).
    pub c: Vector6<f64>,
    /// $`C'_{Lnw}(\theta_{yz}) = \partial C_{Lnw}/\partial\theta_{yz}`$.
    pub dc: Vector6<f64>,
    /// $`T_{LnwGw}`$ (eq. 131).
    pub t_lnw_gw: Matrix3<f64>,
    /// $`T_{LsLnw}`$ (eq. 128).
    pub t_ls_lnw: Matrix3<f64>,
    /// $`k = S\sin\beta\cos\theta\,U/U_{yz}`$ (eq. 154).
    pub k: f64,
}

/// The mean state of the printed forms (an error at cos β = 0).
pub fn mean_plane(s: &Setting) -> Result<MeanPlane> {
    let (b, t, u) = (s.wind.beta(), s.wind.theta(), s.wind.u());
    let (ty, r, side) = mean_projection(b, t)?;
    let (cv, j) = jacobian::<1, 6, Error>(
        |x: SVector<DualSVec64<1>, 1>| c_lnw(s, x[0]),
        &SVector::<f64, 1>::new(ty),
    )?;
    let u_yz = r * u;
    Ok(MeanPlane {
        theta_yz: ty,
        u_yz,
        side,
        c: cv,
        dc: j.column(0).into(),
        t_lnw_gw: t_lnw_gw(b, t)?,
        t_ls_lnw: t_ls_lnw(ty, side),
        k: side * b.sin() * t.cos() * u / u_yz,
    })
}

/// The motion's Lnw components: relative turbulence $`\tilde{\tilde a}_{Lnw} = a_{Lnw} - \dot\Delta_{Lnw}`$
/// (translations, eqs 145–147) and rotations $`(\Delta_{rD}, \Delta_M, \Delta_{rL})`$.
pub fn lnw_inputs<D: Real>(p: &MeanPlane, m: &Motion<D>) -> (Vector3<D>, Vector3<D>) {
    let rel = Vector3::new(
        m.a[0] - m.delta_dot[0],
        m.a[1] - m.delta_dot[1],
        m.a[2] - m.delta_dot[2],
    );
    (
        apply(&p.t_lnw_gw, &rel),
        apply(&p.t_lnw_gw, &m.rotation_gw()),
    )
}

/// Eq. (135) as printed: $`\tilde U_{yz}^2 \approx U_{yz}^2 + 2U_{yz}a_D`$.
pub fn u2_eq135<D: Real>(p: &MeanPlane, a: &Vector3<D>) -> D {
    let ad = apply(&p.t_lnw_gw, a)[0];
    c::<D>(p.u_yz * p.u_yz) + ad * (2.0 * p.u_yz)
}

/// Eq. (136) as printed: $`\tilde\theta_{yz} \approx \theta_{yz} + a_L/U_{yz}`$.
pub fn theta_eq136<D: Real>(p: &MeanPlane, a: &Vector3<D>) -> D {
    c::<D>(p.theta_yz) + apply(&p.t_lnw_gw, a)[2] / p.u_yz
}

fn rotation_y_linear<D: Real>(x: D) -> Matrix3<D> {
    let (z, o) = (c::<D>(0.0), c::<D>(1.0));
    Matrix3::new(o, z, -x, z, o, z, x, z, o)
}

/// Eq. (137) as printed: $`T_{LnwLnw\sim} \approx \begin{bmatrix}1&0&-\Delta\tilde\theta_{yz}\\0&1&0\\ \Delta\tilde\theta_{yz}&0&1\end{bmatrix}`$
/// with eq. 136's $`\Delta\tilde\theta_{yz} = a_L/U_{yz}`$.
pub fn t_eq137<D: Real>(p: &MeanPlane, a: &Vector3<D>) -> Matrix3<D> {
    rotation_y_linear(theta_eq136(p, a) - c::<D>(p.theta_yz))
}

/// Eq. (138) as printed: $`C_{Lnw}(\tilde\theta_{yz}) \approx C_{Lnw} + C'_{Lnw}\,\Delta\tilde\theta_{yz}`$.
pub fn c_eq138<D: Real>(p: &MeanPlane, a: &Vector3<D>) -> Vector6<D> {
    let dt = theta_eq136(p, a) - c::<D>(p.theta_yz);
    Vector6::from_fn(|k, _| dt * p.dc[k] + p.c[k])
}

/// The exact turbulence quantities eqs 135–138 linearise: $`(\tilde U_{yz}^2, \tilde\theta_{yz}, T_{LnwLnw\sim})`$
/// of the instantaneous wind (the side S̃ of eq. 129 at the instant).
pub fn turbulence_plane<D: Real>(
    s: &Setting,
    p: &MeanPlane,
    a: &Vector3<D>,
) -> Result<(D, D, Matrix3<D>)> {
    let u = apply(
        &s.wind.t_ls_gw(),
        &Vector3::new(a[0] + c::<D>(s.wind.u()), a[1], a[2]),
    );
    let pr = project(&u)?;
    let t = p.t_ls_lnw.transpose().map(c::<D>) * t_ls_lnw(pr.theta_yz, pr.side);
    Ok((pr.u_yz * pr.u_yz, pr.theta_yz, t))
}

/// The exact quantities eqs 148–151 linearise: $`(\tilde{\tilde U}_{yz}^2, \tilde{\tilde\theta}_{yz}, T_{LnwLnw\approx})`$
/// of the relative wind in the rotated element (eqs 122–123, 130, 144).
pub fn motion_plane<D: Real>(
    s: &Setting,
    p: &MeanPlane,
    m: &Motion<D>,
) -> Result<(D, D, Matrix3<D>)> {
    let (u, r) = relative_wind_rotated(s, m);
    let pr = project(&u)?;
    let t = p.t_ls_lnw.transpose().map(c::<D>) * r * t_ls_lnw(pr.theta_yz, pr.side);
    Ok((pr.u_yz * pr.u_yz, pr.theta_yz, t))
}

/// Which rotation components the garbled `Δ_r?` glyphs of eqs 148–150 and 153–154 are
/// read as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reading {
    /// The Lnw rotations $`\Delta_{rD}`$, $`\Delta_{rL}`$ of eq. 152's $`\Delta_{Lnw}`$ (and "SS" = SU in
    /// eqs 148–149, SH / SB in eq. 154): exact.
    Lnw,
    /// The Ls rotations $`\Delta_{ry}`$ (for rD) and $`\Delta_{rz}`$ (for rL): the other reading
    /// of the glyphs, ruled out by the audit (it agrees only at θ = 0, S = +1).
    Ls,
}

/// The (rD, rL) rotations of a reading.
fn rot_dl<D: Real>(s: &Setting, p: &MeanPlane, m: &Motion<D>, reading: Reading) -> (D, D) {
    match reading {
        Reading::Lnw => {
            let r = apply(&p.t_lnw_gw, &m.rotation_gw());
            (r[0], r[2])
        }
        Reading::Ls => {
            let r = apply(&s.wind.t_ls_gw(), &m.rotation_gw());
            (r[1], r[2])
        }
    }
}

/// Eq. (148) as printed: $`\tilde{\tilde U}_{yz}^2 \approx U_{yz}\left(U_{yz} + 2\tilde{\tilde a}_D + 2SU\Delta_{rL}\sin\beta\cos\theta\right)`$.
pub fn u2_eq148<D: Real>(s: &Setting, p: &MeanPlane, m: &Motion<D>, reading: Reading) -> D {
    let (rel, _) = lnw_inputs(p, m);
    let (_, rl) = rot_dl(s, p, m, reading);
    let (b, t, u) = (s.wind.beta(), s.wind.theta(), s.wind.u());
    (rel[0] * 2.0 + rl * (2.0 * p.side * u * b.sin() * t.cos()) + c::<D>(p.u_yz)) * p.u_yz
}

/// Eq. (149) as printed:
/// $`\tilde{\tilde\theta}_{yz} \approx \theta_{yz} + \Delta_M + \left(\tilde{\tilde a}_L - SU\Delta_{rD}\sin\beta\cos\theta\right)/U_{yz}`$.
pub fn theta_eq149<D: Real>(s: &Setting, p: &MeanPlane, m: &Motion<D>, reading: Reading) -> D {
    let (rel, rot) = lnw_inputs(p, m);
    let (rd, _) = rot_dl(s, p, m, reading);
    let (b, t, u) = (s.wind.beta(), s.wind.theta(), s.wind.u());
    c::<D>(p.theta_yz) + rot[1] + (rel[2] - rd * (p.side * u * b.sin() * t.cos())) / p.u_yz
}

/// Eq. (150) as printed:
/// ```math
/// T_{LnwLnw\approx} \approx \begin{bmatrix}1 & -\Delta_{rL} & -\Delta\tilde{\tilde\theta}_{yz} + \Delta_M\\
/// \Delta_{rL} & 1 & -\Delta_{rD}\\ \Delta\tilde{\tilde\theta}_{yz} - \Delta_M & \Delta_{rD} & 1\end{bmatrix}
/// ```
/// with eq. 149's $`\Delta\tilde{\tilde\theta}_{yz}`$.
pub fn t_eq150<D: Real>(s: &Setting, p: &MeanPlane, m: &Motion<D>, reading: Reading) -> Matrix3<D> {
    let (_, rot) = lnw_inputs(p, m);
    let (rd, rl) = rot_dl(s, p, m, reading);
    let x = theta_eq149(s, p, m, reading) - c::<D>(p.theta_yz) - rot[1];
    let o = c::<D>(1.0);
    Matrix3::new(o, -rl, -x, rl, o, -rd, x, rd, o)
}

/// Eq. (151) as printed: $`C_{Lnw}(\tilde{\tilde\theta}_{yz}) \approx C_{Lnw} + C'_{Lnw}\,\Delta\tilde{\tilde\theta}_{yz}`$.
pub fn c_eq151<D: Real>(s: &Setting, p: &MeanPlane, m: &Motion<D>) -> Vector6<D> {
    let dt = theta_eq149(s, p, m, Reading::Lnw) - c::<D>(p.theta_yz);
    Vector6::from_fn(|k, _| dt * p.dc[k] + p.c[k])
}

/// Eq. (140) as printed (χ = 1): $`A_{b,Lnw}`$ (6×3, inputs $`a_{Lnw} = (a_D, a_A, a_L)`$),
/// ```math
/// A_{b,Lnw} = \tfrac12\rho U_{yz}\begin{bmatrix}
/// 2HC_D & 0 & HC_D' - BC_L\\ 0&0&0\\ 2BC_L & 0 & BC_L' + HC_D\\ 0&0&0\\ 2B^2C_M & 0 & B^2C_M'\\ 0&0&0\end{bmatrix}.
/// ```
pub fn a_b_lnw_eq140(s: &Setting, p: &MeanPlane) -> Matrix6x3<f64> {
    let (b, h) = (s.section.b(), s.section.h());
    let k = 0.5 * s.section.rho() * p.u_yz;
    let (cd, cl, cm) = (p.c[0], p.c[2], p.c[4]);
    let (dd, dl, dm) = (p.dc[0], p.dc[2], p.dc[4]);
    let mut a = Matrix6x3::zeros();
    a[(0, 0)] = 2.0 * h * cd;
    a[(0, 2)] = h * dd - b * cl;
    a[(2, 0)] = 2.0 * b * cl;
    a[(2, 2)] = b * dl + h * cd;
    a[(4, 0)] = 2.0 * b * b * cm;
    a[(4, 2)] = b * b * dm;
    a * k
}

/// Eq. (141): $`A_{b,LnwGw} = A_{b,Lnw}T_{LnwLs}T_{LsGw} = A_{b,Lnw}T_{LnwGw}`$ (forces in Lnw, inputs
/// $`a_{Gw}`$). `literal` applies the middle member's $`T_{LnwGw}`$ to $`a_{Lnw}`$, as its last
/// vector is printed (clarification `costa2023-eq141-agw`).
pub fn a_b_lnw_gw_eq141(s: &Setting, p: &MeanPlane, literal: bool) -> Matrix6x3<f64> {
    let a = a_b_lnw_eq140(s, p) * p.t_lnw_gw;
    if literal {
        a * p.t_lnw_gw
    } else {
        a
    }
}

/// Eq. (142): $`A_{b,LsGw} = T_{LsLnw}A_{b,LnwGw}`$ (forces in Ls, inputs $`a_{Gw}`$).
pub fn a_b_ls_gw_eq142(s: &Setting, p: &MeanPlane) -> Matrix6x3<f64> {
    block6(&p.t_ls_lnw) * a_b_lnw_gw_eq141(s, p, false)
}

/// Eqs (153)–(154) as printed: $`A_{\Delta,Lnw} = [\,0\ 0\ 0\ A_{\Delta rD}\ A_{\Delta M}\ A_{\Delta rL}\,]`$
/// (inputs $`\Delta_{Lnw}`$), with $`k = S\sin\beta\cos\theta\,U/U_{yz}`$:
/// ```math
/// [A_{\Delta rD}\ A_{\Delta M}\ A_{\Delta rL}] = \tfrac12\rho U_{yz}^2\begin{bmatrix}
/// k(BC_L - HC_D') & HC_D' & 2kHC_D\\ -BC_L & 0 & HC_D\\ -k(HC_D + BC_L') & BC_L' & 2kBC_L\\
/// 0 & 0 & -B^2C_M\\ -kB^2C_M' & B^2C_M' & 2kB^2C_M\\ B^2C_M & 0 & 0\end{bmatrix}.
/// ```
pub fn a_delta_lnw_eq154(s: &Setting, p: &MeanPlane) -> Matrix6<f64> {
    let (b, h) = (s.section.b(), s.section.h());
    let q = 0.5 * s.section.rho() * p.u_yz * p.u_yz;
    let (cd, cl, cm) = (p.c[0], p.c[2], p.c[4]);
    let (dd, dl, dm) = (p.dc[0], p.dc[2], p.dc[4]);
    let k = p.k;
    let b2 = b * b;
    let cols = [
        [
            k * (b * cl - h * dd),
            -b * cl,
            -k * (h * cd + b * dl),
            0.0,
            -k * b2 * dm,
            b2 * cm,
        ],
        [h * dd, 0.0, b * dl, 0.0, b2 * dm, 0.0],
        [
            2.0 * k * h * cd,
            h * cd,
            2.0 * k * b * cl,
            -b2 * cm,
            2.0 * k * b2 * cm,
            0.0,
        ],
    ];
    let mut a = Matrix6::zeros();
    for (j, col) in cols.iter().enumerate() {
        for (r, v) in col.iter().enumerate() {
            a[(r, 3 + j)] = q * v;
        }
    }
    a
}

/// Eqs (155)–(156) as printed: $`A_{\dot\Delta,Lnw} = [\,-A_{b,Lnw}(\chi = 1)\ \ 0\,]`$ (inputs $`\dot\Delta_{Lnw}`$).
pub fn a_deltadot_lnw_eq156(s: &Setting, p: &MeanPlane) -> Matrix6<f64> {
    let ab = a_b_lnw_eq140(s, p);
    let mut a = Matrix6::zeros();
    a.fixed_view_mut::<6, 3>(0, 0).copy_from(&(-ab));
    a
}

/// $`A_{\Delta,Gw}`$ of a reading of eq. (154): $`\operatorname{blk}(T_{GwLnw})\,A_{\Delta,Lnw}`$ applied to the
/// rotations the reading names (Lnw: $`\operatorname{blk}(T_{LnwGw})\Delta_{Gw}`$; Ls: $`\Delta_{ry}, \Delta_M, \Delta_{rz}`$).
pub fn a_delta_gw_eq154(s: &Setting, p: &MeanPlane, reading: Reading) -> Matrix6<f64> {
    let a = a_delta_lnw_eq154(s, p);
    let t_in = match reading {
        Reading::Lnw => p.t_lnw_gw,
        Reading::Ls => {
            let ls = s.wind.t_ls_gw();
            Matrix3::from_rows(&[ls.row(1), p.t_lnw_gw.row(1), ls.row(2)])
        }
    };
    block6(&p.t_lnw_gw.transpose()) * a * block6(&t_in)
}

/// The 2D part's printed $`A_{b,Gw}`$, $`A_{\Delta,Gw}`$, $`A_{\dot\Delta,Gw}`$ (eqs 141, 154, 156 in Gw).
pub fn printed_gw_2d(s: &Setting) -> Result<(Matrix6x3<f64>, Matrix6<f64>, Matrix6<f64>)> {
    let p = mean_plane(s)?;
    let t_gw_lnw = block6(&p.t_lnw_gw.transpose());
    let t_lnw_gw6 = block6(&p.t_lnw_gw);
    Ok((
        t_gw_lnw * a_b_lnw_gw_eq141(s, &p, false),
        a_delta_gw_eq154(s, &p, Reading::Lnw),
        t_gw_lnw * a_deltadot_lnw_eq156(s, &p) * t_lnw_gw6,
    ))
}

/// Why the printed forms are absent inside the band.
pub const BAND_ABSENT: &str =
    "inside the ±90° band (cos θ |cos β| < 0.25) the thesis' linear forms \
    do not apply (Sec. 3.6.2.2, Limitation); the formulation's matrices there are the band rule's";

/// Costa's 2D approach, optionally with the 1D axial part.
#[derive(Clone, Copy, Debug)]
pub struct Costa2d {
    axial: bool,
}

/// `costa2d`, the instance in [`crate::formulation::ALL`].
pub static COSTA2D: Costa2d = Costa2d { axial: false };
/// `costa2d1d` (2D + 1D axial), the instance in [`crate::formulation::ALL`].
pub static COSTA2D1D: Costa2d = Costa2d { axial: true };

const COEFFICIENTS_NOTE: &str = "the 2D curves C_y(0, a), C_z(0, a), C_rx(0, a) at the projected \
    angle of attack: a \"2d\" coefficient file gives them directly, a bivariate Ls model its \
    beta = 0 curves; a \"cosine\" file is refused";

static INFO_2D: Info = Info {
    id: "costa2d",
    variant_of: None,
    title: "the 2D approach: normal-plane projection of the wind with the beta = 0 curves",
    source: "costa2023",
    citation: "B. M. Costa, Skew wind buffeting of long-span bridges (PhD thesis, NTNU, 2023), \
               Sec. 3.6.1-3.6.3, eqs 118-156",
    native_system: "Lnw (local normal wind: D, A, L)",
    reference: "the non-linear 2D force of eqs 120-134, 143-147: 1/2 rho U~~_yz^2 B_Lnw \
                C_Lnw(theta~~_yz) of the relative wind projected onto the rotated element's \
                yz plane (side S~~ per instant), with C_D normalised by H; inside the band \
                cos(theta)|cos(beta)| < 0.25 its mean force and Jacobian interpolated in U_y \
                between the band edges",
    domain: "every mean wind: beta in ]-180, 180] deg, theta in ]-90, 90[ deg; the band \
             cos(theta)|cos(beta)| < 0.25 around beta = +-90 deg by the band rule (flagged)",
    coefficients: CoefficientInput::Curves2D,
    self_excited: SelfExcited::Modelled,
    inputs: ActiveInputs::QuasiStatic,
    equations: Equations {
        force: "eqs 143-147 (with eqs 118-132)",
        turbulence: "eqs 132-134",
        a_b: "eqs 140-141",
        a_delta: "eqs 152-154",
        a_deltadot: "eqs 155-156",
        flutter: "eqs 104-108 applied to eqs 154, 156",
    },
};

static INFO_2D1D: Info = Info {
    id: "costa2d1d",
    variant_of: Some("costa2d"),
    title: "the 2D approach plus the 1D axial drag along the girder",
    source: "costa2023",
    citation: "B. M. Costa, Skew wind buffeting of long-span bridges (PhD thesis, NTNU, 2023), \
               Sec. 3.6, eqs 118-169",
    native_system: "Lnw (the 2D part) and Ls (the axial part)",
    reference: "costa2d's force plus the axial force of eqs 157-159, 1/2 rho B C_x U~~_x|U~~_x| \
                along the rotated element axis, C_x = |C_x(-90 deg, 0)| of the model",
    domain: "every mean wind, as costa2d (the band rule applies to the 2D part only)",
    coefficients: CoefficientInput::Curves2D,
    self_excited: SelfExcited::Modelled,
    inputs: ActiveInputs::QuasiStatic,
    equations: Equations {
        force: "eqs 143-147 and 159",
        turbulence: "eqs 132-134 and 158",
        a_b: "eqs 140-141 and 165",
        a_delta: "eqs 152-154 and 167",
        a_deltadot: "eqs 155-156 and 169",
        flutter: "eqs 104-108 applied to eqs 154, 156, 167, 169",
    },
};

impl Costa2d {
    /// Whether the axial part is included.
    pub fn has_axial(&self) -> bool {
        self.axial
    }
}

/// The force of a 2D formulation with the band rule at width `delta` (δ = 0: the thesis
/// definition everywhere), with or without the axial part: what the formulations compute
/// at δ = [`band::BAND_DELTA`].
pub fn force_gw_delta<D: Real>(
    s: &Setting,
    m: &Motion<D>,
    axial_part: bool,
    delta: f64,
) -> Result<Vector6<D>> {
    let (u, r) = relative_wind_rotated(s, m);
    let f = match band::band_state(s, delta)? {
        Some(b) => b.force(u[1], u[2]),
        None => plane_force(s, u[1], u[2])?,
    };
    let fx = if axial_part {
        axial::axial_force(s, axial::axial_cx(s.model)?, u[0])
    } else {
        c::<D>(0.0)
    };
    let z = c::<D>(0.0);
    Ok(rotated_to_gw(
        s,
        &r,
        Vector3::new(fx, f[0], f[1]),
        Vector3::new(f[2], z, z),
    ))
}

impl Formulation for Costa2d {
    fn info(&self) -> &Info {
        if self.axial {
            &INFO_2D1D
        } else {
            &INFO_2D
        }
    }
    fn check_model(&self, model: &dyn DynModel) -> Result<()> {
        match model.model_approach() {
            Approach::Cosine => Err(Error::Model {
                model: model.model_name(),
                message: format!(
                    "is cosine-mapped (eq. 212), a skew-wind mapping of its own: the 2D approach \
                     takes {COEFFICIENTS_NOTE}"
                ),
            }),
            Approach::TwoD if self.axial => Err(Error::Model {
                model: model.model_name(),
                message: "is a 2D coefficient file: it has no axial coefficient C_x, which \
                          costa2d1d reads as |C_x(-90°, 0)| of a bivariate model; use costa2d \
                          with this file, or a bivariate model"
                    .into(),
            }),
            _ => Ok(()),
        }
    }
    /// The β = 0 curves at the mean projected angle θ_yz (inside the band: at the band
    /// edges' θ_yz = atan2(U_z, δU), where the band rule evaluates them), and for costa2d1d
    /// the axial coefficient at (−90°, 0).
    fn model_points(&self, s: &Setting) -> Result<Vec<(f64, f64)>> {
        let (b, t) = (s.wind.beta(), s.wind.theta());
        let alpha = if band::in_band(&s.wind) {
            atan2(t.sin(), band::BAND_DELTA)
        } else {
            theta_yz(b, t)
        };
        let mut points = vec![(0.0, alpha)];
        if self.axial {
            points.push((-FRAC_PI_2, 0.0));
        }
        Ok(points)
    }
    fn force_gw<D: Real>(&self, s: &Setting, m: &Motion<D>) -> Result<Vector6<D>> {
        force_gw_delta(s, m, self.axial, band::BAND_DELTA)
    }
    fn t_gw_native(&self, s: &Setting) -> Matrix3<f64> {
        t_gw_lnw(s).unwrap_or_else(|_| s.wind.t_gw_ls())
    }
    fn a_b_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6x3<f64>>> {
        if band::in_band(&s.wind) {
            return Ok(Form::Absent(BAND_ABSENT));
        }
        let (mut ab, _, _) = printed_gw_2d(s)?;
        if self.axial {
            ab += axial::printed_gw(s)?.0;
        }
        Ok(Form::Printed(ab))
    }
    fn a_delta_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6<f64>>> {
        if band::in_band(&s.wind) {
            return Ok(Form::Absent(BAND_ABSENT));
        }
        let (_, mut ad, _) = printed_gw_2d(s)?;
        if self.axial {
            ad += axial::printed_gw(s)?.1;
        }
        Ok(Form::Printed(ad))
    }
    fn a_deltadot_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6<f64>>> {
        if band::in_band(&s.wind) {
            return Ok(Form::Absent(BAND_ABSENT));
        }
        let (_, _, add) = printed_gw_2d(s)?;
        let add = if self.axial {
            add + axial::printed_gw(s)?.2
        } else {
            add
        };
        Ok(Form::Printed(add))
    }
    fn flutter_printed(&self, s: &Setting) -> Result<Form<FlutterDerivatives>> {
        let (Form::Printed(ad), Form::Printed(add)) = (
            Formulation::a_delta_gw_printed(self, s)?,
            Formulation::a_deltadot_gw_printed(self, s)?,
        ) else {
            return Ok(Form::Absent(BAND_ABSENT));
        };
        Ok(Form::Printed(extract(
            &to_ls(&ad, &s.wind),
            &to_ls(&add, &s.wind),
            s.section,
            s.wind.u(),
        )))
    }
    fn checks(&self) -> Vec<&'static Check> {
        if self.axial {
            axial_checks::CHECKS.iter().collect()
        } else {
            checks::CHECKS.iter().collect()
        }
    }
    fn restrictions(&self) -> Vec<&'static Restriction> {
        if self.axial {
            vec![&axial_checks::NEAR_ZERO_UX, &band::BAND_RESTRICTION_1D]
        } else {
            vec![&band::BAND_RESTRICTION]
        }
    }
    fn flags(&self, s: &Setting) -> Result<Vec<Flag>> {
        let mut out = Vec::new();
        if let Some(f) = band::band_flag(&s.wind) {
            out.push(f);
        }
        if self.axial {
            if let Some(f) = axial::asymmetry_flag(s.model)? {
                out.push(f);
            }
        }
        Ok(out)
    }
}

/// The in-band test of a mean wind, for any consumer that sweeps elements (see
/// [`band::in_band`], [`band::band_elements`]).
pub fn is_in_band(wind: &MeanWind) -> bool {
    band::in_band(wind)
}
