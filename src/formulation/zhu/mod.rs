//! Zhu's skew-wind buffeting theory as Xu and Zhu publish it (seed 001, eqs 1–13), on the
//! formulation interface, with his motion-dependent model (Zhu 2002, eqs 5-12b, 5-13, 5-16)
//! reconstructed from the thesis' Table 1 ([`motion`], [`flutter`]).
//!
//! **His systems** (Sec. 2.2). Per element a local reference system $`qph`$ and a local mean
//! wind system $`\bar q\bar p\bar h`$; the global wind system Gw $`(X_u, Y_v, Z_w)`$. Read with
//! Costa's element system Ls $`(x, y, z)`$ and $`s = \operatorname{sgn}\cos\beta`$ ($`+1`$ at
//! $`\cos\beta = 0`$; `derivations/zhu.md` gives the evidence for each step):
//! ```math
//! T_{LrLs} = \operatorname{diag}(s, s, 1),\qquad
//! \bar\beta = \beta - \tfrac{1-s}{2}\,\pi\,\operatorname{sgn}\beta \in [-90°, 90°],\qquad \bar\theta = \theta,
//! ```
//! so $`qph`$ is Ls turned by π about $`z`$ when the wind comes from behind (his "p-axis
//! dependent on the mean wind such that $`\bar\beta \le 90°`$"), and
//! ```math
//! T_{GwL\bar w} = \boldsymbol P = \begin{bmatrix}0&1&0\\-1&0&0\\0&0&1\end{bmatrix}:
//! \quad \bar q = -Y_v,\ \bar p = X_u,\ \bar h = Z_w ,
//! ```
//! a constant relabelling of Gw. His coefficients are the $`\bar q\bar p\bar h`$ components
//! $`C_{Zhu} = [C_{C\bar q}, C_{D\bar p}, C_{L\bar h}, C_{M\bar\alpha}, C_{M\bar\gamma}, C_{M\bar\phi}]
//! = \boldsymbol P_6^T C_{Gw} = [-C_{Yv}, C_{Xu}, C_{Zw}, -C_{rYv}, C_{rXu}, C_{rZw}]`$.
//!
//! **Inputs and outputs** are the interface's: Costa's (β, θ, U) in Ls and an Ls coefficient
//! model in, Gw forces out. The conversion to his axes and coefficients happens here
//! ([`zhu_axes`], [`coefficients`], [`zhu_from_ls`], [`ls_from_zhu`]).
//!
//! **Non-linear force.** Turbulence: his own definition (Sec. 2.2), the transient wind
//! $`V = T_{LrGw}[U+u, v, w]^T`$, its angles β(t), θ(t) in $`qph`$ and his coefficients at
//! them, the force turned from $`\tilde q\tilde p\tilde h`$ to $`\bar q\bar p\bar h`$
//! ([`aero_force_lwbar`]). Motion: Zhu prints no non-linear motion model, so the exact
//! reference of his motion-dependent linear forms is the present theory's relative-wind
//! force (costa2023 eqs 61–72, 91–93), added for the Δ, Δ̇ dependence
//! ([`Zhu`]'s `force_gw`). So his Jacobians are costa3d's; his *printed* forms carry the
//! differences: eq 8 for $`A_b`$, the reconstructed $`A_\Delta`$ and $`A_{\dot\Delta}`$, and eq 5-16.

pub mod checks;
pub mod flutter;
pub mod motion;

use super::kinematics::{motion_force_gw_eq91, Rotation};
use super::{
    ActiveInputs, CoefficientInput, Equations, FlutterDerivatives, Form, Formulation, Info, Motion,
    SelfExcited, Setting,
};
use crate::check::Check;
use crate::coefficients::{c_ls, gw_derivatives_eq85_87, ls_derivatives_eq86_87, DynModel, Jet};
use crate::error::{Error, Result};
use crate::frames::{block6, r_x, t_gw_ls, t_ls_gw, MeanWind, WindAngles};
use crate::scalar::{atan2, c, jacobian, Real};
use crate::setting::Section;
use flutter::P5Variant;
use nalgebra::{Matrix3, Matrix6, Matrix6x3, SVector, Vector2, Vector3, Vector6};
use num_dual::DualSVec64;
use std::f64::consts::PI;

/// $`T_{GwL\bar w} = \boldsymbol P`$: the components of Zhu's mean local wind system
/// $`\bar q\bar p\bar h`$ to Gw (columns $`\bar q = -Y_v`$, $`\bar p = X_u`$, $`\bar h = Z_w`$), on any
/// scalar.
pub fn t_gw_lwbar<D: Real>() -> Matrix3<D> {
    let (o, z) = (c::<D>(1.0), c::<D>(0.0));
    Matrix3::new(z, o, z, -o, z, z, z, z, o)
}

/// $`\boldsymbol P_6 = \operatorname{diag}(\boldsymbol P, \boldsymbol P)`$ (eq. 43's 6-DOF block form).
pub fn p6() -> Matrix6<f64> {
    block6(&t_gw_lwbar::<f64>())
}

/// Zhu's orientation of the p-axis: $`s = \operatorname{sgn}\cos\beta`$, $`+1`$ where
/// $`\cos\beta = 0`$ (there either orientation gives the same $`|\bar\beta| = 90°`$).
pub fn orientation(beta: f64) -> f64 {
    if beta.cos() >= 0.0 {
        1.0
    } else {
        -1.0
    }
}

/// Zhu's mean yaw from Costa's β: $`\bar\beta = \beta - \tfrac{1-s}{2}\pi\operatorname{sgn}\beta`$,
/// the true yaw of the wind measured from his re-oriented $`p`$ (reference of eq. 2),
/// and $`s`$. β = ±90° gives ±90° with s = +1, β = 180° gives 0 with s = −1.
pub fn beta_bar_exact(beta: f64) -> (f64, f64) {
    let s = orientation(beta);
    if s > 0.0 {
        (beta, s)
    } else if beta > 0.0 {
        (beta - PI, s)
    } else {
        (beta + PI, s)
    }
}

/// $`T_{LrLs} = \operatorname{diag}(s, s, 1)`$: Ls turned by π about $`z`$ when $`s = -1`$.
pub fn t_lr_ls(s: f64) -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::new(s, s, 1.0))
}

/// Zhu's axes of one element.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ZhuAxes {
    /// Costa's β of the mean wind in the element's Ls (rad).
    pub beta: f64,
    /// Costa's θ (rad).
    pub theta: f64,
    /// The p-axis orientation $`s`$ ([`orientation`]).
    pub s: f64,
    /// $`\bar\beta`$, the mean yaw in $`qph`$ (rad), in [−π/2, π/2].
    pub beta_bar: f64,
    /// $`\bar\theta`$, the mean inclination in $`qph`$ (rad) (= θ).
    pub theta_bar: f64,
    /// The roll ψ of Gw about $`X_u`$ relative to the element's own Gw (0 through the
    /// interface; see [`ZhuAxes::rolled`]).
    pub roll: f64,
    /// $`T_{LrGw}`$, whose entries are the $`t_{ij}`$ of eqs 2–4.
    pub t_lr_gw: Matrix3<f64>,
}

/// Zhu's axes for the mean wind of an element given in Costa's Ls:
/// $`T_{LrGw} = T_{LrLs}\,T_{LsGw}(\beta,\theta) = T_{LsGw}(\bar\beta, \bar\theta)`$, with Gw the
/// element's own (its $`Y_v`$ in the element's $`xy`$-plane, the case eq. 8 is stated for).
/// Every β of ]−180°, 180°] is accepted: beyond |β| = 90° Zhu's convention re-orients $`p`$.
pub fn zhu_axes(wind: &MeanWind) -> ZhuAxes {
    let (beta_bar, s) = beta_bar_exact(wind.beta());
    ZhuAxes {
        beta: wind.beta(),
        theta: wind.theta(),
        s,
        beta_bar,
        theta_bar: wind.theta(),
        roll: 0.0,
        t_lr_gw: t_lr_ls(s) * wind.t_ls_gw(),
    }
}

impl ZhuAxes {
    /// A general element: Zhu's axes with the global wind system rolled by ψ about $`X_u`$
    /// relative to the element's own Gw, $`T_{LrGw} = T_{LrLs}T_{LsGw}(\beta,\theta)R_X(\psi)`$ (an
    /// element inclined or rolled against the global structural system, whose $`Y_v`$ stays
    /// horizontal). The mean angles are unchanged; the $`t_{ij}`$ of eqs 3–4 are general, and
    /// eq. 8's condition fails for ψ ≠ 0. |ψ| < 90° keeps $`Z_w`$ upward.
    pub fn rolled(wind: &MeanWind, psi: f64) -> Result<Self> {
        if !(psi.is_finite() && psi.abs() < 0.5 * PI) {
            return Err(Error::Invalid(format!(
                "roll ψ = {psi} rad must be finite and within ]-90°, 90°[ (Z_w upward)"
            )));
        }
        let mut a = zhu_axes(wind);
        a.roll = psi;
        a.t_lr_gw *= r_x(psi);
        Ok(a)
    }
    /// $`T_{LrL\bar w} = T_{LsGw}(\bar\beta,\bar\theta)\,\boldsymbol P`$: the mean local wind axes
    /// in $`qph`$ ($`\bar p`$ along the mean wind, $`\bar q`$ in the $`qp`$-plane).
    pub fn t_lr_lwbar(&self) -> Matrix3<f64> {
        t_ls_gw(self.beta_bar, self.theta_bar) * t_gw_lwbar::<f64>()
    }
    /// $`T_{GwL\bar w} = T_{GwLr}\,T_{LrL\bar w}`$: $`\boldsymbol P`$ for the element's own Gw
    /// (ψ = 0), and $`R_X(\psi)^T\boldsymbol P`$ for a rolled one.
    pub fn t_gw_lwbar(&self) -> Matrix3<f64> {
        self.t_lr_gw.transpose() * self.t_lr_lwbar()
    }
    /// Eq. 8's condition, "the local reference coordinate system is the same as the global
    /// structural one": Gw's $`Y_v`$ lies in the element's $`qp`$-plane ($`t_{32} = 0`$, $`t_{33} > 0`$),
    /// so that $`T_{LrGw} = T_{LsGw}(\bar\beta, \bar\theta)`$.
    pub fn satisfies_eq8_condition(&self) -> bool {
        self.t_lr_gw[(2, 1)].abs() <= 1e-12 && self.t_lr_gw[(2, 2)] > 0.0
    }
}

/// Eq. (2) exactly as printed, for any $`t_{ij}`$:
/// $`\bar\beta = \sin^{-1}\!\left(-t_{11}/\sqrt{t_{11}^2+t_{21}^2}\right)`$, $`\bar\theta = \sin^{-1}(t_{31})`$.
///
/// Without Zhu's orientation of $`p`$ ($`t_{21} \ge 0`$) the arcsin folds the yaw:
/// $`\sin^{-1}(\sin\beta) = \operatorname{sgn}\beta\cdot180° - \beta`$ for |β| > 90°. Use
/// [`mean_angles_eq2`], which refuses that case.
pub fn eq2_arcsin(t: &Matrix3<f64>) -> (f64, f64) {
    let (t11, t21, t31) = (t[(0, 0)], t[(1, 0)], t[(2, 0)]);
    let r = (t11 * t11 + t21 * t21).sqrt();
    (
        (-t11 / r).clamp(-1.0, 1.0).asin(),
        t31.clamp(-1.0, 1.0).asin(),
    )
}

/// Eq. (2) under Zhu's convention: the mean yaw and inclination in $`qph`$ from the
/// $`t_{ij}`$ of $`T_{LrGw}`$, with $`p`$ oriented so that the wind has a non-negative $`p`$
/// component. A matrix with $`t_{21} < 0`$ is refused ([`Error::ZhuYawOutOfRange`], giving the
/// true yaw from that $`p`$): eq. 2 would fold it silently.
pub fn mean_angles_eq2(t: &Matrix3<f64>) -> Result<(f64, f64)> {
    let (t11, t21) = (t[(0, 0)], t[(1, 0)]);
    for v in t.iter() {
        crate::error::finite("t_ij", *v)?;
    }
    if t11 * t11 + t21 * t21 <= 1e-30 {
        return Err(Error::VerticalWind);
    }
    if t21 < 0.0 {
        return Err(Error::ZhuYawOutOfRange {
            beta_bar_deg: f64::atan2(-t11, t21).to_degrees(),
        });
    }
    Ok(eq2_arcsin(t))
}

/// Eq. (3), as printed (for the $`t_{ij}`$ of a rotation whose mean wind is not vertical,
/// $`t_{11}^2 + t_{21}^2 > 0`$, which [`mean_angles_eq2`] checks):
/// ```math
/// \Delta\beta(t) \approx \frac{t_{11}t_{22}-t_{12}t_{21}}{t_{11}^2+t_{21}^2}\,\frac{v}{\bar U}
/// + \frac{t_{11}t_{23}-t_{13}t_{21}}{t_{11}^2+t_{21}^2}\,\frac{w}{\bar U}.
/// ```
pub fn delta_beta_eq3<D: Real>(t: &Matrix3<f64>, u_mean: f64, a: &Vector3<D>) -> D {
    let r2 = t[(0, 0)].powi(2) + t[(1, 0)].powi(2);
    let kv = (t[(0, 0)] * t[(1, 1)] - t[(0, 1)] * t[(1, 0)]) / r2;
    let kw = (t[(0, 0)] * t[(1, 2)] - t[(0, 2)] * t[(1, 0)]) / r2;
    (a[1] * kv + a[2] * kw) / u_mean
}

/// Eq. (4), as printed:
/// ```math
/// \Delta\theta(t) \approx \frac{t_{32}}{\sqrt{t_{11}^2+t_{21}^2}}\,\frac{v}{\bar U}
/// + \frac{t_{33}}{\sqrt{t_{11}^2+t_{21}^2}}\,\frac{w}{\bar U}.
/// ```
pub fn delta_theta_eq4<D: Real>(t: &Matrix3<f64>, u_mean: f64, a: &Vector3<D>) -> D {
    let r = (t[(0, 0)].powi(2) + t[(1, 0)].powi(2)).sqrt();
    (a[1] * (t[(2, 1)] / r) + a[2] * (t[(2, 2)] / r)) / u_mean
}

/// The six expressions $`s_i`$ of the $`t_{ij}`$ that thesis Table 1 (row "linearization of
/// the aerodynamic loads") says Zhu's $`T_{L\bar wL\tilde w}`$ is written with, with
/// $`r = \sqrt{t_{11}^2+t_{21}^2}`$: $`s_1 = (t_{11}t_{22}-t_{21}t_{12})/r`$, $`s_2 = s_1/r`$,
/// $`s_3 = t_{32}/r`$, $`s_4 = (t_{11}t_{23}-t_{21}t_{13})/r`$, $`s_5 = s_4/r`$, $`s_6 = t_{33}/r`$
/// (Zhu 2002, known through the thesis author's transcription; not printed in seed 001).
pub fn s_expressions(t: &Matrix3<f64>) -> [f64; 6] {
    let r = (t[(0, 0)].powi(2) + t[(1, 0)].powi(2)).sqrt();
    let s1 = (t[(0, 0)] * t[(1, 1)] - t[(1, 0)] * t[(0, 1)]) / r;
    let s4 = (t[(0, 0)] * t[(1, 2)] - t[(1, 0)] * t[(0, 2)]) / r;
    [s1, s1 / r, t[(2, 1)] / r, s4, s4 / r, t[(2, 2)] / r]
}

/// Zhu's linearised $`T_{L\bar wL\tilde w}`$ in the $`s_i`$ ([`s_expressions`]):
/// ```math
/// T_{L\bar wL\tilde w} \approx I + T_v\frac{v}{\bar U} + T_w\frac{w}{\bar U},\quad
/// T_v = \begin{bmatrix}0&-s_1&s_2t_{31}\\s_1&0&-s_3\\-s_2t_{31}&s_3&0\end{bmatrix},\quad
/// T_w = \begin{bmatrix}0&-s_4&s_5t_{31}\\s_4&0&-s_6\\-s_5t_{31}&s_6&0\end{bmatrix}.
/// ```
pub fn t_lwbar_lwtilde_linear<D: Real>(
    t: &Matrix3<f64>,
    u_mean: f64,
    a: &Vector3<D>,
) -> Matrix3<D> {
    let s = s_expressions(t);
    let t31 = t[(2, 0)];
    let (v, w) = (a[1] / u_mean, a[2] / u_mean);
    let o = c::<D>(1.0);
    let e = |k1: f64, k2: f64| v * k1 + w * k2;
    Matrix3::new(
        o,
        -e(s[0], s[3]),
        e(s[1] * t31, s[4] * t31),
        e(s[0], s[3]),
        o,
        -e(s[2], s[5]),
        -e(s[1] * t31, s[4] * t31),
        e(s[2], s[5]),
        o,
    )
}

// ----- coefficients -----------------------------------------------------------------

fn apply_blocks(t: &Matrix3<f64>, v: &Vector6<f64>) -> Vector6<f64> {
    block6(t) * v
}

/// Ls → Zhu: $`C_{Zhu} = \boldsymbol P_6^T\,T_{GwLs}(\beta,\theta)\,C_{Ls}`$ (Costa's β; the result
/// does not depend on $`s`$):
/// ```math
/// \begin{gathered}
/// C_{C\bar q} = \cos\beta\,C_x + \sin\beta\,C_y,\\
/// C_{D\bar p} = -\sin\beta\cos\theta\,C_x + \cos\beta\cos\theta\,C_y + \sin\theta\,C_z,\\
/// C_{L\bar h} = \sin\beta\sin\theta\,C_x - \cos\beta\sin\theta\,C_y + \cos\theta\,C_z,
/// \end{gathered}
/// ```
/// and the same for the moments ($`C_{M\bar\alpha}, C_{M\bar\gamma}, C_{M\bar\phi}`$ from $`C_{rx}, C_{ry}, C_{rz}`$).
pub fn zhu_from_ls(c_ls: &Vector6<f64>, beta: f64, theta: f64) -> Vector6<f64> {
    apply_blocks(
        &(t_gw_lwbar::<f64>().transpose() * t_gw_ls(beta, theta)),
        c_ls,
    )
}

/// Zhu → Ls: $`C_{Ls} = T_{LsGw}(\beta,\theta)\,\boldsymbol P_6\,C_{Zhu}`$, the inverse of
/// [`zhu_from_ls`] (Costa's β).
pub fn ls_from_zhu(c_zhu: &Vector6<f64>, beta: f64, theta: f64) -> Vector6<f64> {
    apply_blocks(&(t_ls_gw(beta, theta) * t_gw_lwbar::<f64>()), c_zhu)
}

/// Zhu → Ls in his own angles: $`C_{Ls} = T_{LsLr}(s)\,T_{LsGw}(\bar\beta,\bar\theta)\,\boldsymbol P_6\,C_{Zhu}`$.
///
/// For a *measured* Zhu table on $`\bar\beta \in [-90°, 90°]`$ used for winds from both sides
/// ($`s = \pm1`$), this assumes that the section maps onto itself under a half-turn about the
/// vertical; the direction the audit uses (Ls → Zhu) needs no such assumption.
pub fn ls_from_zhu_axes(
    c_zhu: &Vector6<f64>,
    beta_bar: f64,
    theta_bar: f64,
    s: f64,
) -> Vector6<f64> {
    apply_blocks(
        &(t_lr_ls(s) * t_ls_gw(beta_bar, theta_bar) * t_gw_lwbar::<f64>()),
        c_zhu,
    )
}

/// Ls jet → Zhu jet: $`C_{Zhu}`$, $`C'^\beta_{Zhu}`$, $`C'^\theta_{Zhu}`$ at (β, θ) from the Ls
/// coefficients and their derivatives, through eqs 85–87 ($`\boldsymbol P_6^T`$ of the Gw jet;
/// $`\bar\beta - \beta`$ is locally constant, so the derivatives in his angles are those in Costa's).
pub fn zhu_jet_from_ls(ls: &Jet, beta: f64, theta: f64) -> Jet {
    zhu_jet_from_gw(&gw_derivatives_eq85_87(beta, theta, ls))
}

/// Zhu jet → Ls jet, the inverse of [`zhu_jet_from_ls`] (eqs 86–87 on $`\boldsymbol P_6`$ of the jet).
pub fn ls_jet_from_zhu(zhu: &Jet, beta: f64, theta: f64) -> Jet {
    ls_derivatives_eq86_87(beta, theta, &gw_jet_from_zhu(zhu))
}

/// $`\boldsymbol P_6^T`$ applied to each vector of a Gw jet.
pub fn zhu_jet_from_gw(gw: &Jet) -> Jet {
    let p = p6().transpose();
    Jet {
        c: p * gw.c,
        d_beta: p * gw.d_beta,
        d_theta: p * gw.d_theta,
    }
}

/// $`\boldsymbol P_6`$ applied to each vector of a Zhu jet (his coefficients in Gw components).
pub fn gw_jet_from_zhu(zhu: &Jet) -> Jet {
    let p = p6();
    Jet {
        c: p * zhu.c,
        d_beta: p * zhu.d_beta,
        d_theta: p * zhu.d_theta,
    }
}

fn wrap_dual<D: Real>(b: D) -> D {
    if b.re() > PI {
        b - c::<D>(2.0 * PI)
    } else if b.re() <= -PI {
        b + c::<D>(2.0 * PI)
    } else {
        b
    }
}

/// Zhu's coefficient set as a function of his angles $`(b, t)`$ in $`qph`$ near the element's
/// mean ones, from an Ls model, on any scalar:
/// ```math
/// C_{Zhu}(b, t) = \boldsymbol P_6^T\,T_{GwLs}(\beta_b, t)\,C_{Ls}(\beta_b, t),\qquad
/// \beta_b = b - \bar\beta + \beta \pmod{2\pi},
/// ```
/// the $`\tilde q\tilde p\tilde h`$ components of the section's coefficients for a wind at
/// $`(b, t)`$ in $`qph`$ (his $`qph`$ stays fixed while the wind turns). At $`b = \bar\beta`$ the
/// model is evaluated at Costa's β exactly, where costa3d evaluates it.
pub fn coefficients<D: Real>(
    model: &dyn DynModel,
    axes: &ZhuAxes,
    b: D,
    t: D,
) -> Result<Vector6<D>> {
    let beta_b = wrap_dual(b - c::<D>(axes.beta_bar) + c::<D>(axes.beta));
    let m = t_gw_lwbar::<D>().transpose() * t_gw_ls(beta_b, t);
    Ok(block6(&m) * c_ls(model, beta_b, t)?)
}

/// $`C_{Zhu}`$ and its derivatives in his angles at $`(\bar\beta, \bar\theta)`$, by AD of
/// [`coefficients`]: what eq. 8 and eq. 5-16 take.
pub fn zhu_jet(st: &Setting) -> Result<Jet> {
    let axes = zhu_axes(&st.wind);
    let (v, j) = jacobian::<2, 6, _>(
        |x: SVector<DualSVec64<2>, 2>| coefficients(st.model, &axes, x[0], x[1]),
        &Vector2::new(axes.beta_bar, axes.theta_bar),
    )?;
    Ok(Jet {
        c: v,
        d_beta: j.column(0).into(),
        d_theta: j.column(1).into(),
    })
}

// ----- the non-linear turbulence force --------------------------------------------

/// The transient wind in $`qph`$: $`V = T_{LrGw}\,[\bar U + u, v, w]^T`$.
pub fn wind_lr<D: Real>(st: &Setting, axes: &ZhuAxes, a: &Vector3<D>) -> Vector3<D> {
    let u_gw = Vector3::new(a[0] + c::<D>(st.wind.u()), a[1], a[2]);
    axes.t_lr_gw.map(c::<D>) * u_gw
}

/// Zhu's instantaneous angles of $`V`$ in $`qph`$ (Sec. 2.2, eq. 2's definitions applied to
/// $`V`$): $`\beta(t) = \operatorname{atan2}(-V_q, V_p)`$ (eq. 2's arcsin form wherever
/// $`V_p > 0`$, with exact derivatives everywhere; not wrapped: his $`\bar\beta`$ is within
/// ±90°), $`\theta(t) = \sin^{-1}(V_h/\lVert V\rVert)`$ and $`\lVert V\rVert`$.
pub fn instantaneous_angles<D: Real>(
    st: &Setting,
    axes: &ZhuAxes,
    a: &Vector3<D>,
) -> Result<WindAngles<D>> {
    let v = wind_lr(st, axes, a);
    let (vq, vp, vh) = (v[0], v[1], v[2]);
    let speed = (vq * vq + vp * vp + vh * vh).sqrt();
    if !speed.re().is_finite() {
        return Err(Error::NonFinite {
            name: "wind vector",
            value: speed.re(),
        });
    }
    if speed.re() == 0.0 {
        return Err(Error::ZeroWind);
    }
    if (vq * vq + vp * vp).re() <= (speed.re() * 1e-15).powi(2) {
        return Err(Error::VerticalWind);
    }
    Ok(WindAngles {
        beta: atan2(-vq, vp),
        theta: (vh / speed).asin(),
        speed,
    })
}

/// Eq. (2)'s arcsin form applied to the transient wind,
/// $`\beta(t) = \sin^{-1}\!\left(-V_q/\sqrt{V_q^2 + V_p^2}\right)`$: Zhu's definition as printed,
/// valid while the wind keeps a positive $`p`$ component (an error otherwise).
pub fn instantaneous_beta_arcsin<D: Real>(
    st: &Setting,
    axes: &ZhuAxes,
    a: &Vector3<D>,
) -> Result<D> {
    let v = wind_lr(st, axes, a);
    if v[1].re() <= 0.0 {
        return Err(Error::ZhuYawOutOfRange {
            beta_bar_deg: f64::atan2(-v[0].re(), v[1].re()).to_degrees(),
        });
    }
    Ok((-v[0] / (v[0] * v[0] + v[1] * v[1]).sqrt()).asin())
}

/// $`T_{L\bar wL\tilde w} = (T_{LrL\bar w})^T\,T_{LrL\tilde w}`$ with
/// $`T_{LrL\tilde w} = T_{LsGw}(\beta(t), \theta(t))\,\boldsymbol P`$: the instantaneous local wind
/// system $`\tilde q\tilde p\tilde h`$ ($`\tilde p`$ along $`V`$, Table 1) in the mean one.
pub fn t_lwbar_lwtilde<D: Real>(axes: &ZhuAxes, ang: &WindAngles<D>) -> Matrix3<D> {
    let t_lr_lwt = t_ls_gw(ang.beta, ang.theta) * t_gw_lwbar::<D>();
    axes.t_lr_lwbar().transpose().map(c::<D>) * t_lr_lwt
}

/// Zhu's non-linear aerodynamic force on the element, in $`\bar q\bar p\bar h`$:
/// ```math
/// \bar f_{ad} = T_{L\bar wL\tilde w}\,\tfrac12\rho\lVert V\rVert^2\boldsymbol B\,C_{Zhu}(\beta(t), \theta(t))
/// ```
/// (Sec. 2.2: "the aerodynamic forces … due to the transient wind speed V(t) … as the
/// function of Δβ(t), Δθ(t), u, v, w, Ū and the aerodynamic coefficients").
pub fn aero_force_lwbar<D: Real>(
    st: &Setting,
    axes: &ZhuAxes,
    a: &Vector3<D>,
) -> Result<Vector6<D>> {
    let ang = instantaneous_angles(st, axes, a)?;
    let q = ang.speed * ang.speed * (0.5 * st.section.rho());
    let f_lwt = st.section.b_matrix::<D>() * coefficients(st.model, axes, ang.beta, ang.theta)? * q;
    Ok(block6(&t_lwbar_lwtilde(axes, &ang)) * f_lwt)
}

/// [`aero_force_lwbar`] in Gw: $`T_{GwL\bar w}\,\bar f_{ad}`$ ($`\boldsymbol P_6\,\bar f_{ad}`$ for
/// the element's own Gw).
pub fn aero_force_gw<D: Real>(st: &Setting, axes: &ZhuAxes, a: &Vector3<D>) -> Result<Vector6<D>> {
    Ok(block6(&axes.t_gw_lwbar().map(c::<D>)) * aero_force_lwbar(st, axes, a)?)
}

/// The mean force in $`\bar q\bar p\bar h`$: $`\tfrac12\rho\bar U^2\boldsymbol B\,C_{Zhu}(\bar\beta,\bar\theta)`$.
pub fn mean_force_lwbar(st: &Setting, axes: &ZhuAxes) -> Result<Vector6<f64>> {
    let u = st.wind.u();
    let cz = coefficients::<f64>(st.model, axes, axes.beta_bar, axes.theta_bar)?;
    Ok(st.section.b_matrix::<f64>() * cz * (0.5 * st.section.rho() * u * u))
}

/// Zhu's buffeting force in $`\bar q\bar p\bar h`$, exact in the turbulence:
/// $`\bar f_b = \bar f_{ad} - \tfrac12\rho\bar U^2\boldsymbol B\,C_{Zhu}(\bar\beta,\bar\theta)`$.
pub fn buffeting_force_lwbar<D: Real>(
    st: &Setting,
    axes: &ZhuAxes,
    a: &Vector3<D>,
) -> Result<Vector6<D>> {
    Ok(aero_force_lwbar(st, axes, a)? - mean_force_lwbar(st, axes)?.map(c::<D>))
}

/// $`\partial\bar f_b/\partial a_{Gw}`$ at $`a = 0`$ by forward-mode AD of [`buffeting_force_lwbar`]:
/// the exact $`\bar A^b`$ (χ = 1) for any $`T_{LrGw}`$, rolled elements included.
pub fn a_b_lwbar_jacobian(st: &Setting, axes: &ZhuAxes) -> Result<Matrix6x3<f64>> {
    let (_, j) = jacobian::<3, 6, _>(
        |a: SVector<DualSVec64<3>, 3>| buffeting_force_lwbar(st, axes, &a),
        &SVector::<f64, 3>::zeros(),
    )?;
    Ok(j)
}

// ----- eq. 8 ---------------------------------------------------------------------------

/// How the garbled subscripts of eq. (8) are read (`derivations/zhu.md`, "Reading the
/// extracted text"). Only [`Eq8Reading::Recommended`] is exact; the others exist to show
/// that they fail.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Eq8Reading {
    /// (2,2) `C_{D_q̄}` read as $`C_{C\bar q}`$; `C_{M_q̄}` (five entries) read as $`C_{M\bar\phi}`$.
    #[default]
    Recommended,
    /// (2,2) read as $`C_{D\bar p}`$ (the letter D kept), the rest recommended.
    Entry22AsDrag,
    /// `C_{M_q̄}` read as "the moment about $`\bar q`$", $`C_{M\bar\alpha}`$, the rest recommended.
    MqAsPitch,
}

/// Eq. (8) evaluated from Zhu's coefficients and their derivatives at $`(\bar\beta,\bar\theta)`$,
/// all admittances χ = 1, with $`\theta_0 = \bar\theta`$ (his condition):
/// ```math
/// \bar A^b = \frac{\rho\bar U}{2}\begin{bmatrix}
/// 2BC_{C\bar q} & B(-C_{D\bar p} + C_{L\bar h}\tan\theta_0 + C'^{\beta}_{C\bar q}/\cos\theta_0) & BC'^{\theta}_{C\bar q}\\
/// 2BC_{D\bar p} & B(C_{C\bar q} + C'^{\beta}_{D\bar p}/\cos\theta_0) & B(-C_{L\bar h} + C'^{\theta}_{D\bar p})\\
/// 2BC_{L\bar h} & B(-C_{C\bar q}\tan\theta_0 + C'^{\beta}_{L\bar h}/\cos\theta_0) & B(C_{D\bar p} + C'^{\theta}_{L\bar h})\\
/// 2B^2C_{M\bar\alpha} & B^2(-C_{M\bar\gamma} + C_{M\bar\phi}\tan\theta_0 + C'^{\beta}_{M\bar\alpha}/\cos\theta_0) & B^2C'^{\theta}_{M\bar\alpha}\\
/// 2B^2C_{M\bar\gamma} & B^2(C_{M\bar\alpha} + C'^{\beta}_{M\bar\gamma}/\cos\theta_0) & B^2(-C_{M\bar\phi} + C'^{\theta}_{M\bar\gamma})\\
/// 2B^2C_{M\bar\phi} & B^2(-C_{M\bar\alpha}\tan\theta_0 + C'^{\beta}_{M\bar\phi}/\cos\theta_0) & B^2(C_{M\bar\gamma} + C'^{\theta}_{M\bar\phi})
/// \end{bmatrix}
/// ```
/// (rows: forces along and moments about $`\bar q, \bar p, \bar h`$; columns: $`u, v, w`$ in Gw),
/// under the given reading of the garbled subscripts.
pub fn a_b_lwbar_from_jet(
    section: Section,
    u_mean: f64,
    theta0: f64,
    j: &Jet,
    reading: Eq8Reading,
) -> Matrix6x3<f64> {
    let (ct, tt) = (theta0.cos(), theta0.tan());
    let b = section.b();
    let k = 0.5 * section.rho() * u_mean;
    let (cc, cd, cl) = (j.c[0], j.c[1], j.c[2]);
    let (bc, bd, bl) = (j.d_beta[0], j.d_beta[1], j.d_beta[2]);
    let (tc, td, tl) = (j.d_theta[0], j.d_theta[1], j.d_theta[2]);
    let (ma, mg, mf) = (j.c[3], j.c[4], j.c[5]);
    let (ba, bg, bf) = (j.d_beta[3], j.d_beta[4], j.d_beta[5]);
    let (ta, tg, tf) = (j.d_theta[3], j.d_theta[4], j.d_theta[5]);
    let c22 = if reading == Eq8Reading::Entry22AsDrag {
        cd
    } else {
        cc
    };
    // `C_{M_q̄}` and its derivatives: the yawing moment, or (rejected) the pitching one.
    let (mq, bq, tq) = if reading == Eq8Reading::MqAsPitch {
        (ma, ba, ta)
    } else {
        (mf, bf, tf)
    };
    let rows = [
        [2.0 * b * cc, b * (-cd + cl * tt + bc / ct), b * tc],
        [2.0 * b * cd, b * (c22 + bd / ct), b * (-cl + td)],
        [2.0 * b * cl, b * (-cc * tt + bl / ct), b * (cd + tl)],
        [
            2.0 * b * b * ma,
            b * b * (-mg + mq * tt + ba / ct),
            b * b * ta,
        ],
        [2.0 * b * b * mg, b * b * (ma + bg / ct), b * b * (-mq + tg)],
        [
            2.0 * b * b * mq,
            b * b * (-ma * tt + bq / ct),
            b * b * (mg + tq),
        ],
    ];
    Matrix6x3::from_fn(|r, col| k * rows[r][col])
}

/// Eq. (8) (χ = 1, the recommended reading) for the element's own Gw, where its condition
/// holds by construction: $`\bar A^b`$ from [`zhu_jet`].
pub fn a_b_lwbar_eq8(st: &Setting) -> Result<Matrix6x3<f64>> {
    a_b_lwbar_eq8_reading(st, Eq8Reading::Recommended)
}

/// Eq. (8) under a given reading of its subscripts ([`Eq8Reading`]).
pub fn a_b_lwbar_eq8_reading(st: &Setting, reading: Eq8Reading) -> Result<Matrix6x3<f64>> {
    Ok(a_b_lwbar_from_jet(
        st.section,
        st.wind.u(),
        st.wind.theta(),
        &zhu_jet(st)?,
        reading,
    ))
}

/// Eq. (8) for a general element ([`ZhuAxes::rolled`]): refused with
/// [`Error::OutsideDomain`] where its stated condition fails (Gw's $`Y_v`$ not in the
/// element's $`qp`$-plane, $`t_{32} \ne 0`$), where Zhu gives no closed form ("the resulting
/// expression is rather complicated") and [`a_b_lwbar_jacobian`] is the exact matrix.
pub fn a_b_lwbar_eq8_at(st: &Setting, axes: &ZhuAxes) -> Result<Matrix6x3<f64>> {
    if !axes.satisfies_eq8_condition() {
        return Err(Error::OutsideDomain {
            formulation: "zhu",
            message: format!(
                "eq. 8 holds only where the local reference system qph is the global structural \
                 one (t_32 = 0: Y_v in the element's qp-plane); this element's t_32 = {:.3e} \
                 (Gw rolled by {:.3}° about X_u): use the Jacobian of the non-linear force \
                 (formulation::zhu::a_b_lwbar_jacobian)",
                axes.t_lr_gw[(2, 1)],
                axes.roll.to_degrees()
            ),
        });
    }
    a_b_lwbar_eq8(st)
}

/// Eq. (8) in Gw, what the interface reports as the printed $`A_{b,Gw}`$:
/// $`\boldsymbol P_6\,\bar A^b`$ (eq. 7's $`T_{LsL\bar w} = T_{LsGw}\boldsymbol P`$ read back to Gw).
pub fn a_b_gw_eq8(st: &Setting) -> Result<Matrix6x3<f64>> {
    Ok(p6() * a_b_lwbar_eq8(st)?)
}

// ----- the formulation ------------------------------------------------------------------

/// Zhu's formulation, with the $`P_5^*`$ of eq. 5-16 as printed ([`ZHU`]) or corrected as
/// thesis Table 1 says ([`ZHU_P5FIX`]); nothing else differs.
#[derive(Clone, Copy, Debug)]
pub struct Zhu {
    /// Which $`P_5^*`$ its printed flutter derivatives carry.
    pub p5: P5Variant,
}

/// Zhu as published (eq. 5-16 with the printed $`P_5^*`$), in [`crate::formulation::ALL`].
pub static ZHU: Zhu = Zhu {
    p5: P5Variant::Printed,
};

/// The variant with the $`P_5^*`$ typo of eq. 5-16 corrected, in [`crate::formulation::ALL`].
pub static ZHU_P5FIX: Zhu = Zhu {
    p5: P5Variant::Corrected,
};

const CITATION: &str = "Y. L. Xu and L. D. Zhu, Buffeting response of long suspension bridges to \
    skew winds (Tsing Ma Bridge), Sec. 2, eqs 1-13 (seed 001); motion-dependent model of \
    L. D. Zhu, PhD thesis (2002), Sec. 5.4.3, eqs 5-12b, 5-13, 5-16, reconstructed from \
    B. M. Costa (2023), Table 1";

const REFERENCE: &str = "turbulence: Zhu's own non-linear force (the transient wind's angles in \
    his qph, his coefficients at them, turned from the instantaneous to the mean local wind \
    system q-p-h, to Gw by P); motion: Zhu gives no non-linear motion model, so the exact \
    reference of his motion-dependent linear forms is the present theory's non-linear \
    relative-wind force (costa3d, eqs 61-72, 91-93), added for the displacement and velocity \
    dependence";

const DOMAIN: &str = "every mean wind: beta in ]-180, 180] deg (beyond |beta| = 90 deg the p-axis \
    is re-oriented, Zhu's convention, so |beta_bar| <= 90 deg), theta in ]-90, 90[ deg";

const EQUATIONS: Equations = Equations {
    force: "Sec. 2.2 with eqs 2-4 (turbulence); costa2023 eqs 61-72, 91-93 (motion, reference)",
    turbulence: "Sec. 2.2 with eqs 2-4",
    a_b: "eq 8 (chi = 1)",
    a_delta: "Zhu (2002) eqs 5-12b, 5-13, reconstructed from costa2023 Table 1",
    a_deltadot: "Zhu (2002) after eq 5-13 (A_se = A_b(chi = 1)), reconstructed",
    flutter: "Zhu (2002) eq 5-16, reconstructed; 0 for i = 2, 4, 6",
};

static INFO: Info = Info {
    id: "zhu",
    variant_of: None,
    title: "Zhu's skew-wind buffeting theory (Xu & Zhu), with his reconstructed motion model",
    source: "xuzhu",
    citation: CITATION,
    native_system: "Lw-bar (q-bar, p-bar, h-bar)",
    reference: REFERENCE,
    domain: DOMAIN,
    coefficients: CoefficientInput::Bivariate,
    self_excited: SelfExcited::Modelled,
    inputs: ActiveInputs::QuasiStatic,
    equations: EQUATIONS,
};

static INFO_P5FIX: Info = Info {
    id: "zhu-p5fix",
    variant_of: Some("zhu"),
    title: "Zhu's theory with the P5* typo of eq 5-16 corrected (sin(beta_bar) cos(theta_bar))",
    source: "xuzhu",
    citation: CITATION,
    native_system: "Lw-bar (q-bar, p-bar, h-bar)",
    reference: REFERENCE,
    domain: DOMAIN,
    coefficients: CoefficientInput::Bivariate,
    self_excited: SelfExcited::Modelled,
    inputs: ActiveInputs::QuasiStatic,
    equations: Equations {
        flutter: "Zhu (2002) eq 5-16, reconstructed, P5* corrected as costa2023 Table 1 says; \
                  0 for i = 2, 4, 6",
        ..EQUATIONS
    },
};

impl Formulation for Zhu {
    fn info(&self) -> &Info {
        match self.p5 {
            P5Variant::Printed => &INFO,
            P5Variant::Corrected => &INFO_P5FIX,
        }
    }
    /// His turbulence force ([`aero_force_gw`]) plus the motion dependence of the present
    /// theory's relative-wind force (module doc):
    /// $`f(a, \Delta, \dot\Delta) = f_{Zhu}(a) + f_{91}(a, \Delta, \dot\Delta) - f_{91}(a, 0, 0)`$.
    /// At Δ = Δ̇ = 0 it is his own force exactly.
    fn force_gw<D: Real>(&self, s: &Setting, m: &Motion<D>) -> Result<Vector6<D>> {
        let axes = zhu_axes(&s.wind);
        let own = aero_force_gw(s, &axes, &m.a)?;
        let moving = motion_force_gw_eq91(s, m, Rotation::Vector)?;
        let still = motion_force_gw_eq91(s, &Motion::turbulence(m.a), Rotation::Vector)?;
        Ok(own + (moving - still))
    }
    fn turbulence_force_gw<D: Real>(&self, s: &Setting, a: &Vector3<D>) -> Result<Vector6<D>> {
        aero_force_gw(s, &zhu_axes(&s.wind), a)
    }
    fn t_gw_native(&self, _s: &Setting) -> Matrix3<f64> {
        t_gw_lwbar()
    }
    fn a_b_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6x3<f64>>> {
        Ok(Form::Printed(a_b_gw_eq8(s)?))
    }
    fn a_delta_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6<f64>>> {
        Ok(Form::Printed(motion::a_delta_gw_reconstructed(s)?))
    }
    fn a_deltadot_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6<f64>>> {
        Ok(Form::Printed(motion::a_deltadot_gw_reconstructed(s)?))
    }
    fn flutter_printed(&self, s: &Setting) -> Result<Form<FlutterDerivatives>> {
        Ok(Form::Printed(flutter::derivatives_printed(s, self.p5)?))
    }
    fn checks(&self) -> Vec<&'static Check> {
        checks::CHECKS.iter().collect()
    }
}
