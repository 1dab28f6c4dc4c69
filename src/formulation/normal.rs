//! The normal-wind buffeting theory of the thesis' Ch. 2 (eqs 1–39) as a formulation.
//!
//! **Domain.** The theory is stated for a mean wind normal to the element: β = 0°, and
//! β = 180° "by symmetry". In the element's frames the local normal-wind system
//! Lnw $`(D, A, L)`$ of eq. (7) is then the element's global wind system Gw:
//! $`T_{LsLnw} = T_{LsGw}(0, \theta) = (R_z(\pi/2)R_y(-\theta))`$ at β = 0, and Lnw := Gw(180°) at
//! β = 180°, where eqs 124–128 of the 2D approach give the same system with S = −1. So
//! outputs in Gw are the theory's own Lnw components. At any other β evaluation is
//! [`crate::Error::OutsideDomain`].
//!
//! **Non-linear definition** (eqs 23–33, per unit length). The theory keeps the along-wind
//! and vertical turbulence u, w (v is neglected, eq. 8), the rotation $`\Delta_M`$ about A
//! and the velocities $`\dot\Delta_D`$, $`\dot\Delta_L`$; in Gw these are $`u, w, \Delta_{rYv},
//! \dot\Delta_{Xu}, \dot\Delta_{Zw}`$. With $`S = \operatorname{sgn}\cos\beta`$:
//! ```math
//! \tilde{\tilde u} = u - \dot\Delta_D,\quad \tilde{\tilde w} = w - \dot\Delta_L,\quad
//! \tilde{\tilde U}^2 = (U + \tilde{\tilde u})^2 + \tilde{\tilde w}^2\quad(23\text{–}25),\qquad
//! \Delta_{rx} = -S\Delta_M\quad(29),
//! ```
//! ```math
//! \tilde{\tilde U}_{Ls\approx} = R_x(\Delta_{rx})^T\,T_{LsLnw}\,[U + \tilde{\tilde u}, 0, \tilde{\tilde w}]^T\ (27, 28),\qquad
//! \tilde{\tilde\theta} = \arcsin(\tilde{\tilde U}_{z\approx}/\tilde{\tilde U})\ (26),
//! ```
//! ```math
//! \tilde{\tilde f}_{ad,Ls} = R_x(\Delta_{rx})\,T_{Ls\approx Lnw\approx}(\tilde{\tilde\theta})\,\tfrac12\rho\tilde{\tilde U}^2
//! \boldsymbol B_{Lnw}\,C_{Lnw}(\tilde{\tilde\theta})\quad(30\text{–}32),\qquad \boldsymbol B_{Lnw} = \operatorname{diag}(H, 0, B, 0, B^2, 0),
//! ```
//! rotated to Lnw = Gw by $`T_{LnwLs}`$ (eq. 38). The coefficients $`C_{Lnw} = [C_D, 0, C_L, 0,
//! C_M, 0]^T`$ are those of the mean wind axes at the element's own β (eq. 4): the model's
//! Gw coefficients $`C_{Xu}, C_{Zw}, C_{rYv}`$ at (β, α), with the drag normalised by H,
//! $`C_D = (B/H)\,C_{Xu}`$ (eq. 4's normalisation; [`crate::setting::Section::h`]). H cancels
//! in every force and matrix (it enters only as $`HC_D`$). A D-normalised drag (a
//! textbook $`C_D(D)`$) is not an input here: it is converted once, where the data enter
//! ([`crate::windtunnel::from_depth_normalised`], the normal-wind point file of `fit`).
//!
//! **Printed linear forms**: eq. (22) ($`A_{b}`$), eq. (39) ($`A_\Delta`$, $`A_{\dot\Delta}`$), and
//! their intermediate linearisations eqs 18–21 and 34–37. The flutter derivatives are those
//! of the printed eq. 39 matrices laid out by eqs 104–108; their classic quasi-steady form
//! ([`classic_normal_wind`]) holds in the wind axes Lnw at every θ and in the element's Ls
//! axes, where skewwind extracts flutter derivatives, at θ = 0 only (a frame difference,
//! not an erratum: `derivations/normal-wind.md`).

pub mod checks;

use super::{
    ActiveInputs, CoefficientInput, Equations, FlutterDerivatives, Form, Formulation, Info, Motion,
    SelfExcited, Setting,
};
use crate::check::Check;
use crate::coefficients::{c_gw, Approach, DynModel, Jet};
use crate::error::{Error, Result};
use crate::formulation::scanlan::{extract, to_ls, Convention};
use crate::frames::{apply, block6, r_x, t_gw_ls, t_ls_gw};
use crate::scalar::{c, jacobian, Real};
use nalgebra::{Matrix3, Matrix6, Matrix6x3, SVector, Vector3, Vector6};
use num_dual::DualSVec64;
use std::f64::consts::PI;

/// The element's β for the theory: 0 or π (the domain; an error elsewhere).
pub fn normal_beta(s: &Setting) -> Result<f64> {
    let b = s.wind.beta();
    if b.sin().abs() <= 1e-12 {
        Ok(if b.cos() > 0.0 { 0.0 } else { PI })
    } else {
        Err(Error::OutsideDomain {
            formulation: "normal",
            message: "the normal-wind theory (Ch. 2) is defined only for a mean wind normal to \
                      the element, β = 0° or 180° (use costa3d, costa2d or cosine for a \
                      skew wind)"
                .into(),
        })
    }
}

/// $`S = \operatorname{sgn}\cos\beta`$: +1 at β = 0, −1 at β = 180°.
fn side(beta_n: f64) -> f64 {
    if beta_n == 0.0 {
        1.0
    } else {
        -1.0
    }
}

/// Eq. (7) as printed (at β = 0):
/// ```math
/// T_{LnwLs} = \left(R_z(\pi/2)\,R_y(-\theta)\right)^T = \begin{bmatrix}0 & \cos\theta & \sin\theta\\ -1 & 0 & 0\\
/// 0 & -\sin\theta & \cos\theta\end{bmatrix}.
/// ```
pub fn t_lnw_ls_eq7<D: Real>(theta: D) -> Matrix3<D> {
    let (st, ct) = (theta.sin(), theta.cos());
    let (z, o) = (c::<D>(0.0), c::<D>(1.0));
    Matrix3::new(z, ct, st, -o, z, z, z, -st, ct)
}

/// Eq. (12)'s matrix as printed: $`T_{LsLnw} = T_{LnwLs}^T`$ (β = 0).
pub fn t_ls_lnw_eq12<D: Real>(theta: D) -> Matrix3<D> {
    let (st, ct) = (theta.sin(), theta.cos());
    let (z, o) = (c::<D>(0.0), c::<D>(1.0));
    Matrix3::new(z, -o, z, ct, z, -st, st, z, ct)
}

/// $`T_{LsLnw}`$ at the element's β ∈ {0, π} and an angle α: $`T_{LsGw}(\beta, \alpha)`$ (Lnw is Gw;
/// at β = 0 this is eq. 12's matrix, at α = θ̃̃ eq. 32's).
pub fn t_ls_lnw<D: Real>(beta_n: f64, alpha: D) -> Matrix3<D> {
    t_ls_gw(c::<D>(beta_n), alpha)
}

/// Eq. (4): $`C_{Lnw}(\alpha) = [C_D, 0, C_L, 0, C_M, 0]^T`$ at the element's β, from the model's
/// Gw coefficients at (β, α) ($`C_D = (B/H)C_{Xu}`$, $`C_L = C_{Zw}`$, $`C_M = C_{rYv}`$).
pub fn c_lnw<D: Real>(s: &Setting, beta_n: f64, alpha: D) -> Result<Vector6<D>> {
    let g = c_gw(s.model, c::<D>(beta_n), alpha)?;
    let z = c::<D>(0.0);
    let bh = s.section.b() / s.section.h();
    Ok(Vector6::new(g[0] * bh, z, g[2], z, g[4], z))
}

/// $`\boldsymbol B_{Lnw}\,v = (Hv_D, 0, Bv_L, 0, B^2v_M, 0)`$ (eq. 4).
pub fn scale_b_lnw<D: Real>(s: &Setting, v: &Vector6<D>) -> Vector6<D> {
    let (b, h) = (s.section.b(), s.section.h());
    let z = c::<D>(0.0);
    Vector6::new(v[0] * h, z, v[2] * b, z, v[4] * (b * b), z)
}

/// $`C_{Lnw}(\theta)`$ and $`C'_{Lnw}(\theta) = \partial C_{Lnw}/\partial\theta`$ at the mean wind (by AD
/// of [`c_lnw`] in θ).
pub fn c_lnw_jet(s: &Setting) -> Result<(Vector6<f64>, Vector6<f64>)> {
    let bn = normal_beta(s)?;
    let (v, j) = jacobian::<1, 6, Error>(
        |x: SVector<DualSVec64<1>, 1>| c_lnw(s, bn, x[0]),
        &SVector::<f64, 1>::new(s.wind.theta()),
    )?;
    Ok((v, j.column(0).into()))
}

/// Eqs (3), (10) with eq. (12): the Ls force of the instantaneous wind at β = β_n with the
/// Ls coefficients, $`\tilde F_{ad,Ls} = \tfrac12\rho\tilde U^2\boldsymbol B\,C_{Ls}(\tilde\theta)`$
/// (per unit length; eq. 3's $`\boldsymbol B = \operatorname{diag}(0, B, B, B^2, 0, 0)`$, θ̃ by eq. 11).
pub fn force_ls_eq10<D: Real>(s: &Setting, a: &Vector3<D>) -> Result<Vector6<D>> {
    let bn = normal_beta(s)?;
    let u = Vector3::new(a[0] + c::<D>(s.wind.u()), c::<D>(0.0), a[2]);
    let u2 = u[0] * u[0] + u[2] * u[2];
    let u_ls = apply(&t_ls_lnw::<f64>(bn, s.wind.theta()), &u);
    let th = (u_ls[2] / u2.sqrt()).asin();
    let cl = crate::coefficients::c_ls(s.model, c::<D>(bn), th)?;
    let (b, z) = (s.section.b(), c::<D>(0.0));
    let q = u2 * (0.5 * s.section.rho());
    Ok(Vector6::new(z, cl[1] * b, cl[2] * b, cl[3] * (b * b), z, z) * q)
}

/// Eqs (13)–(15), (8), (9), (11): the same force through the instantaneous normal-wind
/// system, $`\tilde F_{ad,Ls} = T_{LsLnw}T_{LnwLnw\sim}\,\tfrac12\rho\tilde U^2\boldsymbol B_{Lnw}
/// C_{Lnw}(\tilde\theta)`$ with $`T_{LnwLnw\sim} = (R_y(\tilde\theta)R_y(-\theta))^T`$ (eq. 15).
pub fn force_ls_eq13<D: Real>(s: &Setting, a: &Vector3<D>) -> Result<Vector6<D>> {
    let bn = normal_beta(s)?;
    let th0 = s.wind.theta();
    let u = Vector3::new(a[0] + c::<D>(s.wind.u()), c::<D>(0.0), a[2]);
    let u2 = u[0] * u[0] + u[2] * u[2];
    let u_ls = apply(&t_ls_lnw::<f64>(bn, th0), &u);
    let th = (u_ls[2] / u2.sqrt()).asin();
    let t = t_ls_lnw::<f64>(bn, th0).map(c::<D>) * t_lnw_lnwt_eq15(th - c::<D>(th0));
    let f = scale_b_lnw(s, &c_lnw(s, bn, th)?) * (u2 * (0.5 * s.section.rho()));
    Ok(block6(&t) * f)
}

/// Eq. (15) as printed: $`T_{LnwLnw\sim} = \begin{bmatrix}\cos\Delta\tilde\theta&0&-\sin\Delta\tilde\theta\\0&1&0\\
/// \sin\Delta\tilde\theta&0&\cos\Delta\tilde\theta\end{bmatrix}`$.
pub fn t_lnw_lnwt_eq15<D: Real>(dtheta: D) -> Matrix3<D> {
    let (s, co) = (dtheta.sin(), dtheta.cos());
    let (z, o) = (c::<D>(0.0), c::<D>(1.0));
    Matrix3::new(co, z, -s, z, o, z, s, z, co)
}

/// Eqs (23)–(25): the relative along-wind and vertical velocities and the speed,
/// $`(U + \tilde{\tilde u},\ \tilde{\tilde w},\ \tilde{\tilde U}^2)`$ with $`\tilde{\tilde u} = u - \dot\Delta_D`$,
/// $`\tilde{\tilde w} = w - \dot\Delta_L`$ (Lnw = Gw components).
pub fn relative_wind_eq23_25<D: Real>(s: &Setting, m: &Motion<D>) -> (D, D, D) {
    let uu = c::<D>(s.wind.u()) + m.a[0] - m.delta_dot[0];
    let ww = m.a[2] - m.delta_dot[2];
    (uu, ww, uu * uu + ww * ww)
}

/// Eq. (28) as printed: $`T_{Ls\approx Ls} = R_x(\Delta_{rx})^T = \begin{bmatrix}1&0&0\\0&\cos\Delta_{rx}&\sin\Delta_{rx}\\
/// 0&-\sin\Delta_{rx}&\cos\Delta_{rx}\end{bmatrix}`$.
pub fn t_lsd_ls_eq28<D: Real>(d_rx: D) -> Matrix3<D> {
    let (s, co) = (d_rx.sin(), d_rx.cos());
    let (z, o) = (c::<D>(0.0), c::<D>(1.0));
    Matrix3::new(o, z, z, z, co, s, z, -s, co)
}

/// Eq. (29), at either side of the element: $`\Delta_{rx} = -S\Delta_M`$ ($`A = -S\,x`$; at β = 0
/// the printed $`\Delta_{rx} = -\Delta_M`$), with $`\Delta_M = \Delta_{rYv}`$.
pub fn delta_rx_eq29<D: Real>(s: &Setting, m: &Motion<D>) -> Result<D> {
    Ok(m.delta[4] * (-side(normal_beta(s)?)))
}

/// Eq. (27): $`\tilde{\tilde U}_{Ls\approx} = T_{Ls\approx Ls}\,T_{LsLnw}\,[U + \tilde{\tilde u}, 0, \tilde{\tilde w}]^T`$.
pub fn relative_wind_lsd_eq27<D: Real>(s: &Setting, m: &Motion<D>) -> Result<Vector3<D>> {
    let bn = normal_beta(s)?;
    let (uu, ww, _) = relative_wind_eq23_25(s, m);
    let u_ls = apply(
        &t_ls_lnw::<f64>(bn, s.wind.theta()),
        &Vector3::new(uu, c::<D>(0.0), ww),
    );
    Ok(t_lsd_ls_eq28(delta_rx_eq29(s, m)?) * u_ls)
}

/// Eq. (26): $`\tilde{\tilde\theta} = \arcsin(\tilde{\tilde U}_{z\approx}/\tilde{\tilde U})`$.
pub fn theta_eq26<D: Real>(s: &Setting, m: &Motion<D>) -> Result<D> {
    let (_, _, u2) = relative_wind_eq23_25(s, m);
    Ok((relative_wind_lsd_eq27(s, m)?[2] / u2.sqrt()).asin())
}

/// Eq. (32) as printed (β = 0): $`T_{Ls\approx Lnw\approx} = (R_y(\tilde{\tilde\theta})R_z(-\pi/2))^T =
/// \begin{bmatrix}0&-1&0\\ \cos\tilde{\tilde\theta}&0&-\sin\tilde{\tilde\theta}\\ \sin\tilde{\tilde\theta}&0&\cos\tilde{\tilde\theta}\end{bmatrix}`$.
pub fn t_lsd_lnwd_eq32<D: Real>(theta_tt: D) -> Matrix3<D> {
    t_ls_lnw_eq12(theta_tt)
}

/// Eq. (31): $`T_{LsLnw\approx} = T_{Ls\approx Ls}^T\,T_{Ls\approx Lnw\approx}`$ (at the element's side: at
/// β = 180° the Ls~~ → Lnw~~ matrix is $`T_{LsGw}(180°, \tilde{\tilde\theta})`$).
pub fn t_ls_lnwd_eq31<D: Real>(s: &Setting, m: &Motion<D>) -> Result<Matrix3<D>> {
    let bn = normal_beta(s)?;
    let th = theta_eq26(s, m)?;
    Ok(t_lsd_ls_eq28(delta_rx_eq29(s, m)?).transpose() * t_ls_lnw(bn, th))
}

/// Eqs (30)–(33), (38): the aerodynamic force per unit length in Lnw = Gw,
/// $`\tilde{\tilde f}_{ad} = T_{LnwLs}\,T_{LsLnw\approx}\,\tfrac12\rho\tilde{\tilde U}^2\boldsymbol B_{Lnw}C_{Lnw}(\tilde{\tilde\theta})`$.
/// With Δ = Δ̇ = 0 it is eq. (13)'s force.
pub fn force_gw_eq30<D: Real>(s: &Setting, m: &Motion<D>) -> Result<Vector6<D>> {
    let bn = normal_beta(s)?;
    let (_, _, u2) = relative_wind_eq23_25(s, m);
    let th = theta_eq26(s, m)?;
    let f = scale_b_lnw(s, &c_lnw(s, bn, th)?) * (u2 * (0.5 * s.section.rho()));
    let f_ls = block6(&t_ls_lnwd_eq31(s, m)?) * f;
    Ok(block6(&t_gw_ls::<f64>(bn, s.wind.theta()).map(c::<D>)) * f_ls)
}

/// The mean force $`f_{mean,Lnw} = \tfrac12\rho U^2\boldsymbol B_{Lnw}C_{Lnw}(\theta)`$ (eqs 4, 17, 33).
pub fn mean_force(s: &Setting) -> Result<Vector6<f64>> {
    let bn = normal_beta(s)?;
    let u = s.wind.u();
    Ok(scale_b_lnw(s, &c_lnw(s, bn, s.wind.theta())?) * (0.5 * s.section.rho() * u * u))
}

/// Eq. (1): the dynamic pressure $`q = \tfrac12\rho U^2`$.
pub fn dynamic_pressure_eq1(rho: f64, u: f64) -> f64 {
    0.5 * rho * u * u
}

/// Eq. (2) per component, with the thesis' reference areas (Sec. 2.2: $`A_{ref} = LB`$ for
/// every force and $`LB^2`$ for the moments, here per unit length L = 1):
/// $`F_{mean,i} = q\,A_{ref,i}\,C_i(\theta)`$ for the components i = y, z, rx the normal-wind
/// analysis keeps (x, ry, rz are neglected, Sec. 2.2), in Ls, with the Ls coefficients at
/// β = 0° or 180°.
pub fn mean_force_ls_eq2(s: &Setting) -> Result<Vector6<f64>> {
    let bn = normal_beta(s)?;
    let q = dynamic_pressure_eq1(s.section.rho(), s.wind.u());
    let c = s.model.value(bn, s.wind.theta())?;
    let b = s.section.b();
    Ok(Vector6::new(
        0.0,
        q * b * c[1],
        q * b * c[2],
        q * b * b * c[3],
        0.0,
        0.0,
    ))
}

/// Eq. (18) as printed: $`\tilde U^2 \approx U^2 + 2Uu`$.
pub fn u2_eq18<D: Real>(s: &Setting, a: &Vector3<D>) -> D {
    let u = s.wind.u();
    c::<D>(u * u) + a[0] * (2.0 * u)
}

/// Eq. (19) as printed: $`\Delta\tilde\theta \approx w/U`$.
pub fn dtheta_eq19<D: Real>(s: &Setting, a: &Vector3<D>) -> D {
    a[2] / s.wind.u()
}

/// Eqs (11), (12), (16) exactly: $`\Delta\tilde\theta = \arcsin(\tilde U_z/\tilde U) - \theta`$ with
/// $`\tilde U_{Ls}`$ by eq. 12's printed matrix (at β = 0; at 180° its Gw(180°) counterpart).
pub fn dtheta_exact<D: Real>(s: &Setting, a: &Vector3<D>) -> Result<D> {
    let bn = normal_beta(s)?;
    let th0 = s.wind.theta();
    let u = Vector3::new(a[0] + c::<D>(s.wind.u()), c::<D>(0.0), a[2]);
    let t = if bn == 0.0 {
        t_ls_lnw_eq12(th0)
    } else {
        t_ls_lnw::<f64>(bn, th0)
    };
    let u_ls = apply(&t, &u);
    let u2 = u[0] * u[0] + u[2] * u[2];
    Ok((u_ls[2] / u2.sqrt()).asin() - c::<D>(th0))
}

/// Eq. (20) as printed: $`T_{LnwLnw\sim} \approx \begin{bmatrix}1&0&-w/U\\0&1&0\\w/U&0&1\end{bmatrix}`$.
pub fn t_eq20<D: Real>(s: &Setting, a: &Vector3<D>) -> Matrix3<D> {
    rotation_y_linear(a[2] / s.wind.u())
}

fn rotation_y_linear<D: Real>(x: D) -> Matrix3<D> {
    let (z, o) = (c::<D>(0.0), c::<D>(1.0));
    Matrix3::new(o, z, -x, z, o, z, x, z, o)
}

/// Eq. (21) as printed: $`C_{Lnw}(\tilde\theta) \approx C_{Lnw}(\theta) + C'_{Lnw}(\theta)\,\Delta\tilde\theta`$, with
/// eq. (19)'s $`\Delta\tilde\theta`$.
pub fn c_eq21<D: Real>(s: &Setting, a: &Vector3<D>) -> Result<Vector6<D>> {
    let (c0, d) = c_lnw_jet(s)?;
    let dt = dtheta_eq19(s, a);
    Ok(Vector6::from_fn(|k, _| dt * d[k] + c0[k]))
}

/// Eq. (22) as printed (χ = 1), in Lnw = Gw, with the v column of zeros:
/// ```math
/// A_b = \tfrac12\rho U\begin{bmatrix}
/// 2HC_D & 0 & HC_D' - BC_L\\ 0&0&0\\ 2BC_L & 0 & BC_L' + HC_D\\ 0&0&0\\ 2B^2C_M & 0 & B^2C_M'\\ 0&0&0\end{bmatrix}.
/// ```
pub fn a_b_eq22(s: &Setting) -> Result<Matrix6x3<f64>> {
    let (cc, d) = c_lnw_jet(s)?;
    let (b, h) = (s.section.b(), s.section.h());
    let k = 0.5 * s.section.rho() * s.wind.u();
    let (cd, cl, cm) = (cc[0], cc[2], cc[4]);
    let (dd, dl, dm) = (d[0], d[2], d[4]);
    let mut a = Matrix6x3::zeros();
    a[(0, 0)] = 2.0 * h * cd;
    a[(0, 2)] = h * dd - b * cl;
    a[(2, 0)] = 2.0 * b * cl;
    a[(2, 2)] = b * dl + h * cd;
    a[(4, 0)] = 2.0 * b * b * cm;
    a[(4, 2)] = b * b * dm;
    Ok(a * k)
}

/// Eq. (34) as printed: $`\tilde{\tilde U}^2 \approx U^2 + 2U\tilde{\tilde u}`$.
pub fn u2_eq34<D: Real>(s: &Setting, m: &Motion<D>) -> D {
    let u = s.wind.u();
    c::<D>(u * u) + (m.a[0] - m.delta_dot[0]) * (2.0 * u)
}

/// Eq. (35) as printed: $`\tilde{\tilde\theta} \approx \theta + \tilde{\tilde w}/U + \Delta_M`$.
pub fn theta_eq35<D: Real>(s: &Setting, m: &Motion<D>) -> D {
    c::<D>(s.wind.theta()) + (m.a[2] - m.delta_dot[2]) / s.wind.u() + m.delta[4]
}

/// $`T_{LnwLnw\approx} = T_{LnwLs}\,T_{LsLnw\approx}`$ exactly (eqs 31–32, 36's left member).
pub fn t_lnw_lnwd_exact<D: Real>(s: &Setting, m: &Motion<D>) -> Result<Matrix3<D>> {
    let bn = normal_beta(s)?;
    Ok(t_ls_lnw::<f64>(bn, s.wind.theta()).transpose().map(c::<D>) * t_ls_lnwd_eq31(s, m)?)
}

/// Eq. (36) as printed: $`T_{LnwLnw\approx} \approx \begin{bmatrix}1&0&-\tilde{\tilde w}/U\\0&1&0\\ \tilde{\tilde w}/U&0&1\end{bmatrix}`$
/// (no $`\Delta_M`$: the rotation of the girder leaves the relative-wind axes unchanged).
pub fn t_eq36<D: Real>(s: &Setting, m: &Motion<D>) -> Matrix3<D> {
    rotation_y_linear((m.a[2] - m.delta_dot[2]) / s.wind.u())
}

/// Eq. (37) as printed: $`C_{Lnw}(\tilde{\tilde\theta}) \approx C_{Lnw}(\theta) + C'_{Lnw}(\theta)\,\Delta\tilde{\tilde\theta}`$ with
/// eq. (35)'s $`\Delta\tilde{\tilde\theta}`$.
pub fn c_eq37<D: Real>(s: &Setting, m: &Motion<D>) -> Result<Vector6<D>> {
    let (c0, d) = c_lnw_jet(s)?;
    let dt = theta_eq35(s, m) - c::<D>(s.wind.theta());
    Ok(Vector6::from_fn(|k, _| dt * d[k] + c0[k]))
}

/// Eq. (39) as printed, the displacement part: $`A_\Delta`$ (6×6, Lnw = Gw) whose only
/// non-zero column is $`\Delta_M`$ ($`= \Delta_{rYv}`$): $`\tfrac12\rho U^2[HC_D', 0, BC_L', 0, B^2C_M', 0]^T`$.
pub fn a_delta_eq39(s: &Setting) -> Result<Matrix6<f64>> {
    let (_, d) = c_lnw_jet(s)?;
    let (b, h) = (s.section.b(), s.section.h());
    let q = 0.5 * s.section.rho() * s.wind.u().powi(2);
    let mut a = Matrix6::zeros();
    a[(0, 4)] = q * h * d[0];
    a[(2, 4)] = q * b * d[2];
    a[(4, 4)] = q * b * b * d[4];
    Ok(a)
}

/// Eq. (39) as printed, the velocity part: $`A_{\dot\Delta}`$ with columns $`\dot\Delta_D`$, $`\dot\Delta_L`$
/// equal to minus eq. (22)'s u and w columns.
pub fn a_deltadot_eq39(s: &Setting) -> Result<Matrix6<f64>> {
    let ab = a_b_eq22(s)?;
    let mut a = Matrix6::zeros();
    for r in 0..6 {
        a[(r, 0)] = -ab[(r, 0)];
        a[(r, 2)] = -ab[(r, 2)];
    }
    Ok(a)
}

/// The classic quasi-steady normal-wind derivatives of eq. (39) in the **Scanlan**
/// convention and the wind axes (D, L, M):
/// $`kP_1^* = -2C_D`$, $`kP_5^* = C_L - C_D'`$, $`k^2P_3^* = C_D'`$,
/// $`kH_1^* = -(C_L' + C_D)`$, $`kH_5^* = -2C_L`$, $`k^2H_3^* = C_L'`$,
/// $`kA_1^* = -C_M'`$, $`kA_5^* = -2C_M`$, $`k^2A_3^* = C_M'`$, all others 0,
/// with the B-normalised wind-axis coefficients $`C_D = C_{Xu}`$, $`C_L = C_{Zw}`$, $`C_M = C_{rYv}`$ of
/// `j_gw` and $`' = \partial/\partial\theta`$ (a drag normalised by H enters as $`(H/B)C_D^H`$).
pub fn classic_normal_wind(j_gw: &Jet) -> FlutterDerivatives {
    let (cd, cl, cm) = (j_gw.c[0], j_gw.c[2], j_gw.c[4]);
    let (dd, dl, dm) = (j_gw.d_theta[0], j_gw.d_theta[2], j_gw.d_theta[4]);
    FlutterDerivatives([
        -2.0 * cd,
        0.0,
        dd,
        0.0,
        cl - dd,
        0.0,
        -(dl + cd),
        0.0,
        dl,
        0.0,
        -2.0 * cl,
        0.0,
        -dm,
        0.0,
        dm,
        0.0,
        -2.0 * cm,
        0.0,
    ])
}

/// The 18 derivatives read in the wind axes Lnw (Scanlan's $`p = \Delta_D`$, $`h = \Delta_L`$,
/// $`\alpha = \Delta_M`$; forces D, L, moment M), Scanlan convention: eqs 107–108's layout applied to
/// the Gw (= Lnw) matrices as if D, L, M were y, z, −rx. At θ = 0 and β = 0 these are the
/// element-axis derivatives; elsewhere they differ by the rotation between the axes.
pub fn wind_axes_derivatives(
    a_delta: &Matrix6<f64>,
    a_deltadot: &Matrix6<f64>,
    s: &Setting,
) -> FlutterDerivatives {
    let p = block6(&t_ls_gw(0.0, 0.0));
    extract(
        &(p * a_delta * p.transpose()),
        &(p * a_deltadot * p.transpose()),
        s.section,
        s.wind.u(),
    )
    .in_convention(Convention::Scanlan, 0.0)
}

/// The normal-wind formulation.
#[derive(Clone, Copy, Debug, Default)]
pub struct Normal;

/// The instance in [`crate::formulation::ALL`].
pub static NORMAL: Normal = Normal;

static INFO: Info = Info {
    id: "normal",
    variant_of: None,
    title: "the normal-wind buffeting theory (mean wind normal to the element)",
    source: "costa2023",
    citation: "B. M. Costa, Skew wind buffeting of long-span bridges (PhD thesis, NTNU, 2023), \
               Ch. 2, eqs 1-39",
    native_system: "Lnw (= Gw at beta = 0 and 180 deg)",
    reference: "the non-linear force of eqs 23-33: 1/2 rho U~~^2 B_Lnw C_Lnw(theta~~) of the \
                relative wind (u, w, Delta_M, Delta_D', Delta_L'; v neglected) seen from the \
                girder rotated by Delta_M, with C_D normalised by H",
    domain: "beta = 0 or 180 deg only (a mean wind normal to the element), any theta in \
             ]-90, 90[ deg; elsewhere an error",
    coefficients: CoefficientInput::Bivariate,
    self_excited: SelfExcited::Modelled,
    inputs: ActiveInputs::QuasiStatic,
    equations: Equations {
        force: "eqs 23-33",
        turbulence: "eqs 8-17",
        a_b: "eq 22",
        a_delta: "eq 39",
        a_deltadot: "eq 39",
        flutter: "eqs 104-108 applied to eq 39",
    },
};

impl Formulation for Normal {
    fn info(&self) -> &Info {
        &INFO
    }
    fn check_domain(&self, s: &Setting) -> Result<()> {
        normal_beta(s).map(|_| ())
    }
    fn check_model(&self, model: &dyn DynModel) -> Result<()> {
        if model.model_approach() == Approach::Cosine {
            return Err(Error::Model {
                model: model.model_name(),
                message: "is cosine-mapped (eq. 212), a skew-wind mapping; the normal-wind theory \
                          reads the coefficients of the wind normal to the element: give it a \
                          bivariate model or a 2d coefficient file"
                    .into(),
            });
        }
        Ok(())
    }
    fn force_gw<D: Real>(&self, s: &Setting, m: &Motion<D>) -> Result<Vector6<D>> {
        force_gw_eq30(s, m)
    }
    fn a_b_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6x3<f64>>> {
        Ok(Form::Printed(a_b_eq22(s)?))
    }
    fn a_delta_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6<f64>>> {
        Ok(Form::Printed(a_delta_eq39(s)?))
    }
    fn a_deltadot_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6<f64>>> {
        Ok(Form::Printed(a_deltadot_eq39(s)?))
    }
    fn flutter_printed(&self, s: &Setting) -> Result<Form<FlutterDerivatives>> {
        let ad = to_ls(&a_delta_eq39(s)?, &s.wind);
        let add = to_ls(&a_deltadot_eq39(s)?, &s.wind);
        Ok(Form::Printed(extract(&ad, &add, s.section, s.wind.u())))
    }
    fn checks(&self) -> Vec<&'static Check> {
        checks::CHECKS.iter().collect()
    }
}
