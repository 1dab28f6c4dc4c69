//! The consultancy's skew-wind model (E39 Bjørnafjorden, the *Entail* wind code; seed
//! `002_d8b0d90f590482ab.txt`, Ch. 2 and Sec. 3.2). The report numbers no equation; the
//! ids `S<section>-<k>` are those of `data/equations/README.md`. The derivation is
//! `derivations/consultancy.md`.
//!
//! **Systems** ([`frames`]). G global, W wind-aligned (Z-Y-X: ψ₁, ψ₂ from the relative wind,
//! the roll ψ₃ puts the node's x-axis in W's XZ-plane), N node-oriented (Z-Y-Z). The node
//! x-axis is the deck normal and its z-axis the girder axis (an inference, the figures are
//! lost). Then the static W of the linear model is Costa's Gw, and the dynamic W′ of the
//! non-linear model is Costa's Lw~ (Lw≈ with structural motion).
//!
//! **Non-linear model** (S2.3.1-1 with S2.3.2-13/14 and S3.2). In W′,
//! ```math
//! \vec F_{W'} = \tfrac12\rho\lvert\tilde U\rvert^2\,[H C_D,\ 0,\ B C_L]^T(\alpha,\beta),\qquad
//! \vec M_{W'} = \tfrac12\rho\lvert\tilde U\rvert^2\,[0,\ B^2 C_M,\ 0]^T(\alpha,\beta),
//! ```
//! only drag, lift and pitching moment (2D CFD coefficients), drag normalised by the height
//! H and lift and moment by the width B (S3.2-1 … -3), of the *relative* wind; α, β by the
//! chosen [`Reading`]. From a B-normalised Ls model the curves are
//! $`C_D = (B/H)\,C_{Xu}`$, $`C_L = C_{Zw}`$, $`C_M = C_{rYv}`$ of Costa's wind-system coefficients
//! $`C_{Lw} = T_{LwLs}C_{Ls}`$ at Costa's angles of the direction ([`c_dlm`]), so H cancels in
//! every force. Rotated to Gw, the model is Costa's eq (74) with the projected coefficients
//! $`P\boldsymbol B C_{Lw}`$, $`P = \operatorname{diag}(1,0,1,0,1,0)`$ ([`Projected`]).
//!
//! **Printed linear model** (S2.3.2-1 … -20): with α′ ≈ w/U and β′ ≈ v/U (no 1/cos θ) and
//! the approximate $`\mathbf T_{W'\rightarrow W}`$ (no roll), [`a_b_w_printed`]. The audit
//! ([`checks`]) compares it with the exact Jacobian of the non-linear model, and
//! [`table`] tabulates the error over β and θ.
//!
//! **Self-excited forces**: neglected by the report (its Sec. 2.5), so the motion matrices
//! and flutter derivatives are not reported. The formulation's force still honours the
//! relative wind and the node rotation (S2.3.1-1: "functions of the wind and node
//! orientation"), so its declared inputs are the quasi-static ones.

pub mod checks;
pub mod frames;
pub mod readings;
pub mod table;

pub use readings::Reading;

use super::kinematics::{relative_wind_lsd, rotation_ls, t_lsd_ls, wind_ls, Rotation};
use super::{
    ActiveInputs, CoefficientInput, Equations, Form, Formulation, Info, Motion, SelfExcited,
    Setting,
};
use crate::check::Check;
use crate::coefficients::{c_lw, CoefficientModel, DynModel};
use crate::error::{Error, Result};
use crate::frames::{block6, normal_plane::side, t_ls_lw, MeanWind};
use crate::scalar::{c, jacobian, Real};
use crate::setting::Section;
use nalgebra::{Matrix3, Matrix6x3, SVector, Vector2, Vector3, Vector6};
use num_dual::DualSVec64;

/// S2.3.2-13/14: only $`F_X`$, $`F_Z`$ and $`M_Y`$ exist in W′; $`P\,v`$ with
/// $`P = \operatorname{diag}(1, 0, 1, 0, 1, 0)`$.
pub fn w_plane<D: Real>(v: &Vector6<D>) -> Vector6<D> {
    let z = c::<D>(0.0);
    Vector6::new(v[0], z, v[2], z, v[4], z)
}

/// S3.2-1 … -3 for an Ls model at Costa's angles (β, θ) of a wind direction: the
/// dimensionless drag, lift and moment curves
/// ```math
/// C_D = \frac{B}{H}\,C_{Xu},\qquad C_L = C_{Zw},\qquad C_M = C_{rYv},
/// ```
/// with $`[C_{Xu}, C_{Yv}, C_{Zw}, C_{rXu}, C_{rYv}, C_{rZw}] = T_{LwLs}(\beta,\theta)\,C_{Ls}(\beta,\theta)`$
/// (the B-normalised model in the wind system of that direction; $`C_{Yv}`$, $`C_{rXu}`$, $`C_{rZw}`$
/// are dropped, S2.3.2-13/14). Drag is normalised by the height `section.h()`, as the
/// report's Sec. 3.2 says.
pub fn c_dlm_costa<D: Real>(s: &Setting, beta_c: D, theta_c: D) -> Result<Vector3<D>> {
    let clw = c_lw(s.model, beta_c, theta_c)?;
    let b_over_h = s.section.b() / s.section.h();
    Ok(Vector3::new(clw[0] * b_over_h, clw[2], clw[4]))
}

/// [`c_dlm_costa`] at the reading's angles (α, β): the curves $`C_D, C_L, C_M(\alpha,\beta)`$
/// the report's CFD would give, from an Ls model ([`Reading::to_costa`] first).
pub fn c_dlm<D: Real>(s: &Setting, reading: Reading, alpha: D, beta: D) -> Result<Vector3<D>> {
    let (b, t) = reading.to_costa(alpha, beta, side(s.wind.beta()))?;
    c_dlm_costa(s, b, t)
}

/// S2.3.1-1's coefficient vectors from the dimensionless curves, with S3.2's reference
/// lengths: $`\vec C_F = [H C_D,\ 0,\ B C_L]^T`$, $`\vec C_M = [0,\ B^2 C_M,\ 0]^T`$ (dimensional:
/// S2.3.1-1 has no reference length), stacked as a 6-vector.
pub fn c_fm_from_dlm<D: Real>(section: &Section, dlm: &Vector3<D>) -> Vector6<D> {
    let (b, h) = (section.b(), section.h());
    let z = c::<D>(0.0);
    Vector6::new(dlm[0] * h, z, dlm[1] * b, z, dlm[2] * (b * b), z)
}

/// S2.3.1-1: $`[\vec C_F;\ \vec C_M](\alpha, \beta)`$ of an Ls model under a reading, in W′
/// components: [`c_fm_from_dlm`] of [`c_dlm`]. H cancels:
/// $`[B C_{Xu}, 0, B C_{Zw}, 0, B^2 C_{rYv}, 0] = P\boldsymbol B C_{Lw}`$.
pub fn c_fm<D: Real>(s: &Setting, reading: Reading, alpha: D, beta: D) -> Result<Vector6<D>> {
    Ok(c_fm_from_dlm(&s.section, &c_dlm(s, reading, alpha, beta)?))
}

/// The reading's angles (ᾱ, β̄) of the mean wind.
pub fn mean_angles(s: &Setting, reading: Reading) -> Result<(f64, f64)> {
    let u = s.wind.t_ls_gw() * Vector3::new(s.wind.u(), 0.0, 0.0);
    reading.angles(&u, side(s.wind.beta()))
}

/// $`\vec C_F, \vec C_M`$ and their partials $`\partial_\alpha`$, $`\partial_\beta`$ in the reading's
/// angles at the mean wind (the jet of S2.3.2-4/-5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CfJet {
    /// $`[\vec C_F;\ \vec C_M](\bar\alpha, \bar\beta)`$.
    pub c: Vector6<f64>,
    /// $`\partial_\alpha`$ (per rad).
    pub d_alpha: Vector6<f64>,
    /// $`\partial_\beta`$ (per rad).
    pub d_beta: Vector6<f64>,
}

/// [`CfJet`] by forward-mode AD of [`c_fm`] in the reading's (α, β). Under
/// [`Reading::Inclination`] the partials are Costa's $`\partial_\theta`$, $`\partial_\beta`$.
pub fn c_fm_jet(s: &Setting, reading: Reading) -> Result<CfJet> {
    let (a0, b0) = mean_angles(s, reading)?;
    let (v, j) = jacobian::<2, 6, _>(
        |x: SVector<DualSVec64<2>, 2>| c_fm(s, reading, x[0], x[1]),
        &Vector2::new(a0, b0),
    )?;
    Ok(CfJet {
        c: v,
        d_alpha: j.column(0).into(),
        d_beta: j.column(1).into(),
    })
}

/// The unit deck normal in the element's (possibly rotated) Ls.
fn deck_normal<D: Real>() -> Vector3<D> {
    Vector3::new(c::<D>(0.0), c::<D>(0.0), c::<D>(1.0))
}

/// S2.3.1-1 for a relative wind with components `u_el` in the element's current Ls, whose
/// axes in Gw are the columns of `t_gw_el`: W′ by the third-rotation rule
/// ([`frames::wind_axes`]), α, β by the reading, the force rotated to Gw.
fn force_from_wind<D: Real>(
    s: &Setting,
    reading: Reading,
    u_el: &Vector3<D>,
    t_gw_el: &Matrix3<D>,
) -> Result<Vector6<D>> {
    let (alpha, beta) = reading.angles(u_el, side(s.wind.beta()))?;
    let cfm = c_fm(s, reading, alpha, beta)?;
    let t_el_w = frames::wind_axes(u_el, &deck_normal())?;
    let q = u_el.dot(u_el) * (0.5 * s.section.rho());
    Ok(block6(&(t_gw_el * t_el_w)) * cfm * q)
}

/// S2.3.1-1 under turbulence: $`\tilde f_{Gw} = \operatorname{diag}(T_{GwW'}, T_{GwW'})\,
/// \tfrac12\rho\lvert\tilde U\rvert^2\,[\vec C_F; \vec C_M](\alpha, \beta)`$ of the wind
/// $`T_{LsGw}[U+u, v, w]^T`$ (S2.3.2-1), W′ by the third-rotation rule.
pub fn force_gw_turbulence<D: Real>(
    s: &Setting,
    reading: Reading,
    a: &Vector3<D>,
) -> Result<Vector6<D>> {
    force_from_wind(s, reading, &wind_ls(s, a), &s.wind.t_gw_ls().map(c::<D>))
}

/// S2.3.1-1 with structural motion: the *relative* wind
/// $`[U + u - \dot\Delta_{Xu},\ v - \dot\Delta_{Yv},\ w - \dot\Delta_{Zw}]^T`$ (Costa eqs 61–65) seen
/// from the rotated element (its rotation vector, Costa eq 66), α, β and W′ from the moved
/// deck ("functions of the wind and node orientation"). Its Jacobians are the quasi-steady
/// damping $`-A_b`$ and Costa's eq (101) with the projected coefficients
/// (`derivations/consultancy.md` Sec. 7); the report neglects them (its Sec. 2.5).
pub fn force_gw_motion<D: Real>(
    s: &Setting,
    reading: Reading,
    m: &Motion<D>,
) -> Result<Vector6<D>> {
    let rot = Rotation::Vector;
    let u_lsd = relative_wind_lsd(s, m, rot);
    let t_ls_lsd = t_lsd_ls(&rotation_ls(s, m), rot).transpose();
    let t_gw_lsd = s.wind.t_gw_ls().map(c::<D>) * t_ls_lsd;
    force_from_wind(s, reading, &u_lsd, &t_gw_lsd)
}

/// The mean force $`\tfrac12\rho U^2 [\vec C_F; \vec C_M](\bar\alpha, \bar\beta)`$ in Gw.
pub fn mean_force_gw(s: &Setting, reading: Reading) -> Result<Vector6<f64>> {
    force_gw_turbulence(s, reading, &Vector3::zeros())
}

/// The buffeting part of the non-linear force, $`\tilde f_{Gw}(a) - f_{Gw}(0)`$.
pub fn buffeting_force_gw<D: Real>(
    s: &Setting,
    reading: Reading,
    a: &Vector3<D>,
) -> Result<Vector6<D>> {
    Ok(force_gw_turbulence(s, reading, a)? - mean_force_gw(s, reading)?.map(c::<D>))
}

/// $`A_{b,Gw}`$: the exact Jacobian of the non-linear model at a = 0, by forward-mode AD.
pub fn a_b_gw_jacobian(s: &Setting, reading: Reading) -> Result<Matrix6x3<f64>> {
    let (_, j) = jacobian::<3, 6, _>(
        |a: SVector<DualSVec64<3>, 3>| buffeting_force_gw(s, reading, &a),
        &SVector::<f64, 3>::zeros(),
    )?;
    Ok(j)
}

/// The static wind system W (S2.3.2-1: the wind system of the mean relative wind) in Ls:
/// [`frames::wind_axes`] of the mean wind and the deck normal, computed without a failure
/// path (a [`MeanWind`] has U > 0 and cos θ > 0, so both normalisations are safe).
pub fn t_ls_w(wind: &MeanWind) -> Matrix3<f64> {
    let x = wind.t_ls_gw() * Vector3::new(1.0, 0.0, 0.0);
    let y = Vector3::new(0.0, 0.0, 1.0).cross(&x);
    let y = y / y.norm();
    let z = x.cross(&y);
    Matrix3::from_columns(&[x, y, z])
}

/// $`T_{GwW} = T_{GwLs}\,T_{LsW}`$: the identity up to rounding (static W is Costa's Gw;
/// asserted by the check `consultancy.third_rotation` and a test), computed, not assumed.
pub fn t_gw_w(wind: &MeanWind) -> Matrix3<f64> {
    wind.t_gw_ls() * t_ls_w(wind)
}

/// S2.3.2-2, as printed: $`\lvert\vec U\rvert^2 \approx U^2\left(1 + 2\frac uU\right)`$.
pub fn u2_printed<D: Real>(s: &Setting, a: &Vector3<D>) -> D {
    let uu = s.wind.u();
    (c::<D>(1.0) + a[0] * (2.0 / uu)) * (uu * uu)
}

/// S2.3.2-6, as printed: $`\alpha' = \operatorname{atan}\frac{w}{U+u} \approx \frac wU`$; returns
/// (the atan form, the linear form).
pub fn alpha_prime_printed<D: Real>(s: &Setting, a: &Vector3<D>) -> (D, D) {
    let uu = s.wind.u();
    ((a[2] / (a[0] + c::<D>(uu))).atan(), a[2] / uu)
}

/// S2.3.2-7, as printed: $`\beta' = \operatorname{atan}\frac{v}{U+u} \approx \frac vU`$; returns
/// (the atan form, the linear form).
pub fn beta_prime_printed<D: Real>(s: &Setting, a: &Vector3<D>) -> (D, D) {
    let uu = s.wind.u();
    ((a[1] / (a[0] + c::<D>(uu))).atan(), a[1] / uu)
}

/// S2.3.2-12, left form, as printed:
/// ```math
/// \mathbf T_{W'\rightarrow W} = \begin{bmatrix}
/// C\beta' C\alpha' & -S\beta' & -C\beta' S\alpha'\\
/// S\beta' C\alpha' & C\beta' & -S\beta' S\alpha'\\
/// S\alpha' & 0 & C\alpha' \end{bmatrix}
/// ```
/// (which is $`R_Z(\beta')R_Y(-\alpha')`$: no roll about $`X_W`$).
pub fn t_wp_w_printed<D: Real>(alpha_p: D, beta_p: D) -> Matrix3<D> {
    let (sa, ca) = (alpha_p.sin(), alpha_p.cos());
    let (sb, cb) = (beta_p.sin(), beta_p.cos());
    Matrix3::new(
        cb * ca,
        -sb,
        -cb * sa,
        sb * ca,
        cb,
        -sb * sa,
        sa,
        c::<D>(0.0),
        ca,
    )
}

/// S2.3.2-12, right form, as printed:
/// $`\mathbf T_{W'\rightarrow W} \approx \begin{bmatrix}1&-v/U&-w/U\\v/U&1&0\\w/U&0&1\end{bmatrix}`$.
pub fn t_wp_w_printed_linear<D: Real>(s: &Setting, a: &Vector3<D>) -> Matrix3<D> {
    let uu = s.wind.u();
    let (v, w) = (a[1] / uu, a[2] / uu);
    let (o, z) = (c::<D>(1.0), c::<D>(0.0));
    Matrix3::new(o, -v, -w, v, o, z, w, z, o)
}

/// The exact $`\mathbf T_{W'\rightarrow W}`$ (skewwind's $`T_{WW'}`$) of the turbulence `a`: W′ by the
/// third-rotation rule, $`T_{WW'} = T_{GwW}^T\,T_{GwLs}\,T_{LsW'}`$. To first order it is Costa's
/// eq (82), roll included.
pub fn t_wp_w_exact<D: Real>(s: &Setting, a: &Vector3<D>) -> Result<Matrix3<D>> {
    let t_ls_wp = frames::wind_axes(&wind_ls(s, a), &deck_normal())?;
    let t_w_ls = (s.wind.t_gw_ls().transpose() * t_gw_w(&s.wind)).transpose();
    Ok(t_w_ls.map(c::<D>) * t_ls_wp)
}

/// The W′ components of S2.3.1-1 under the turbulence `a` (not rotated):
/// $`\tfrac12\rho\lvert\tilde U\rvert^2\,[\vec C_F; \vec C_M](\alpha(a), \beta(a))`$.
pub fn f_wp_exact<D: Real>(s: &Setting, reading: Reading, a: &Vector3<D>) -> Result<Vector6<D>> {
    let u = wind_ls(s, a);
    let (alpha, beta) = reading.angles(&u, side(s.wind.beta()))?;
    Ok(c_fm(s, reading, alpha, beta)? * (u.dot(&u) * (0.5 * s.section.rho())))
}

/// S2.3.2-8/-9, as printed (with S2.3.2-13/14: entries 1, 3, 5 vanish):
/// ```math
/// [\vec F_{W'}; \vec M_{W'}] = \tfrac12\rho U^2\left(\vec C + 2\vec C\frac uU + \partial_\beta\vec C\frac vU + \partial_\alpha\vec C\frac wU\right)
/// ```
/// at $`(\bar\alpha, \bar\beta)`$, the partials in the reading's angles.
pub fn f_wp_printed<D: Real>(s: &Setting, reading: Reading, a: &Vector3<D>) -> Result<Vector6<D>> {
    let j = c_fm_jet(s, reading)?;
    Ok(f_wp_from_jet(s, &j, a, 1.0))
}

/// S2.3.2-8/-9 from a jet, with the v term divided by `v_scale` (1 as printed; cos θ for the
/// exact skew-angle increment $`v/(U\cos\theta)`$ of the corrected form).
pub fn f_wp_from_jet<D: Real>(s: &Setting, j: &CfJet, a: &Vector3<D>, v_scale: f64) -> Vector6<D> {
    let uu = s.wind.u();
    let q = 0.5 * s.section.rho() * uu * uu;
    let (u, v, w) = (a[0] / uu, a[1] / (uu * v_scale), a[2] / uu);
    Vector6::from_fn(|k, _| {
        (c::<D>(j.c[k]) + u * (2.0 * j.c[k]) + v * j.d_beta[k] + w * j.d_alpha[k]) * q
    })
}

/// S2.3.2-15 … S2.3.2-20 from a jet (all coefficients at $`(\bar\alpha,\bar\beta)`$; columns
/// u, v, w):
/// ```math
/// A_{b,W} = \tfrac12\rho U\begin{bmatrix}
/// 2C_{FX} & \partial_\beta C_{FX} & \partial_\alpha C_{FX} - C_{FZ}\\
/// 0 & C_{FX} & 0\\
/// 2C_{FZ} & \partial_\beta C_{FZ} & \partial_\alpha C_{FZ} + C_{FX}\\
/// 0 & -C_{MY} & 0\\
/// 2C_{MY} & \partial_\beta C_{MY} & \partial_\alpha C_{MY}\\
/// 0 & 0 & 0
/// \end{bmatrix}.
/// ```
pub fn a_b_w_from_jet(s: &Setting, j: &CfJet) -> Matrix6x3<f64> {
    let q = 0.5 * s.section.rho() * s.wind.u();
    let (cx, cz, cm) = (j.c[0], j.c[2], j.c[4]);
    #[rustfmt::skip]
    let m = Matrix6x3::new(
        2.0 * cx, j.d_beta[0], j.d_alpha[0] - cz,
        0.0, cx, 0.0,
        2.0 * cz, j.d_beta[2], j.d_alpha[2] + cx,
        0.0, -cm, 0.0,
        2.0 * cm, j.d_beta[4], j.d_alpha[4],
        0.0, 0.0, 0.0,
    );
    m * q
}

/// S2.3.2-15 … S2.3.2-20, as printed, in W, for a reading ([`a_b_w_from_jet`] of
/// [`c_fm_jet`]).
pub fn a_b_w_printed(s: &Setting, reading: Reading) -> Result<Matrix6x3<f64>> {
    Ok(a_b_w_from_jet(s, &c_fm_jet(s, reading)?))
}

/// The printed linear model in Gw: $`\operatorname{diag}(T_{GwW}, T_{GwW})\,A_{b,W}`$ (what
/// `matrices` reports as `A_b_Gw_closed_form`).
pub fn a_b_gw_closed_form(s: &Setting, reading: Reading) -> Result<Matrix6x3<f64>> {
    Ok(block6(&t_gw_w(&s.wind)) * a_b_w_printed(s, reading)?)
}

/// The exact first-order model, derived (`derivations/consultancy.md` Sec. 6), in W (= Gw),
/// with $`q = \tfrac12\rho U`$, $`c_X, c_Z, c_M`$ = $`C_{FX}, C_{FZ}, C_{MY}`$ at the mean and
/// $`\partial_\beta, \partial_\theta`$ their partials in Costa's angles:
/// ```math
/// A^{\rm exact}_{b,W} = q\begin{bmatrix}
/// 2c_X & \partial_\beta c_X/\cos\theta & \partial_\theta c_X - c_Z\\
/// 0 & c_X - c_Z\tan\theta & 0\\
/// 2c_Z & \partial_\beta c_Z/\cos\theta & \partial_\theta c_Z + c_X\\
/// 0 & -c_M & 0\\
/// 2c_M & \partial_\beta c_M/\cos\theta & \partial_\theta c_M\\
/// 0 & c_M\tan\theta & 0
/// \end{bmatrix}.
/// ```
pub fn a_b_w_derived(s: &Setting) -> Result<Matrix6x3<f64>> {
    let j = c_fm_jet(s, Reading::Inclination)?;
    let q = 0.5 * s.section.rho() * s.wind.u();
    let (ct, tt) = (s.wind.theta().cos(), s.wind.theta().tan());
    let (cx, cz, cm) = (j.c[0], j.c[2], j.c[4]);
    #[rustfmt::skip]
    let m = Matrix6x3::new(
        2.0 * cx, j.d_beta[0] / ct, j.d_alpha[0] - cz,
        0.0, cx - cz * tt, 0.0,
        2.0 * cz, j.d_beta[2] / ct, j.d_alpha[2] + cx,
        0.0, -cm, 0.0,
        2.0 * cm, j.d_beta[4] / ct, j.d_alpha[4],
        0.0, cm * tt, 0.0,
    );
    Ok(m * q)
}

/// The predicted printed − exact difference of a reading R (`derivations/consultancy.md`
/// Sec. 6), in Gw: for the $`F_X, F_Z, M_Y`$ rows, in the order (w, v),
/// ```math
/// (A^{\rm printed} - A^{\rm exact})_{(w,\,v)} = q\,[\partial_\theta c,\ \partial_\beta c]\left(J_R^{-1} - \operatorname{diag}(1, \sec\theta)\right),
/// ```
/// with $`J_R`$ in closed form ([`Reading::jacobian_closed`]), plus the reading-independent
/// roll entries $`+q c_Z\tan\theta`$ ($`F_Y`$, v) and $`-q c_M\tan\theta`$ ($`M_Z`$, v).
pub fn a_b_difference_predicted(s: &Setting, reading: Reading) -> Result<Matrix6x3<f64>> {
    let j = c_fm_jet(s, Reading::Inclination)?;
    let (b, t) = (s.wind.beta(), s.wind.theta());
    let jr_inv = reading
        .jacobian_closed(b, t)
        .try_inverse()
        .ok_or_else(|| Error::Invalid(format!("reading {reading}: J_R is singular here")))?;
    let q = 0.5 * s.section.rho() * s.wind.u();
    let mut d = Matrix6x3::zeros();
    for k in [0usize, 2, 4] {
        let g = nalgebra::RowVector2::new(j.d_alpha[k], j.d_beta[k]);
        let p = g * jr_inv;
        d[(k, 2)] = q * (p[0] - j.d_alpha[k]);
        d[(k, 1)] = q * (p[1] - j.d_beta[k] / t.cos());
    }
    d[(1, 1)] = q * j.c[2] * t.tan();
    d[(5, 1)] = -q * j.c[4] * t.tan();
    Ok(block6(&t_gw_w(&s.wind)) * d)
}

/// The Ls model the consultancy's non-linear model is equivalent to, for costa3d:
/// $`C^P_{Ls}(\beta,\theta) = T_{LsLw}\,P\,T_{LwLs}\,C_{Ls}(\beta,\theta)`$ (6-DOF blocks), whose
/// wind-system coefficients are $`[C_{Xu}, 0, C_{Zw}, 0, C_{rYv}, 0]`$. Costa's eqs (73)–(103) on
/// it are the consultancy's non-linear model and its exact Jacobians; the rest,
/// $`C_{Ls} - C^P_{Ls}`$, is what the 2D assumption drops ($`C_{Yv}, C_{rXu}, C_{rZw}`$).
#[derive(Clone, Copy, Debug)]
pub struct Projected<'a> {
    base: &'a dyn DynModel,
}

impl<'a> Projected<'a> {
    /// The projection of `base`.
    pub fn new(base: &'a dyn DynModel) -> Self {
        Self { base }
    }
}

impl CoefficientModel for Projected<'_> {
    fn name(&self) -> String {
        format!("W-plane projection of {}", self.base.model_name())
    }
    fn c_ls<D: Real>(&self, beta: D, theta: D) -> Result<Vector6<D>> {
        let p = w_plane(&c_lw(self.base, beta, theta)?);
        Ok(block6(&t_ls_lw(beta, theta)) * p)
    }
    fn approach(&self) -> crate::coefficients::Approach {
        self.base.model_approach()
    }
}

/// The consultancy model under one [`Reading`] of (α, β).
#[derive(Debug)]
pub struct Consultancy {
    reading: Reading,
    info: Info,
}

impl Consultancy {
    /// Its reading of (α, β).
    pub fn reading(&self) -> Reading {
        self.reading
    }
}

const SELF_EXCITED: &str = "the report neglects the self-excited forces (its Sec. 2.5) and \
prints no motion-dependent form, although its model uses the relative wind (whose Jacobians \
would be the quasi-steady damping A_deltadot = -A_b and Costa's eq 101 with the projected \
coefficients; derivations/consultancy.md Sec. 7)";

const REFERENCE: &str = "S2.3.1-1: 1/2 rho |U~|^2 [H C_D, 0, B C_L; 0, B^2 C_M, 0](alpha, beta) \
of the relative wind in the dynamic wind system W' (third rotation: the deck normal in W's \
XZ-plane), rotated to Gw; (C_D, C_L, C_M) from the Ls model by S3.2 (drag by H), only F_X, \
F_Z, M_Y (S2.3.2-13/14); = Costa's eq 74 with the projected coefficients P B C_Lw";

const CITATION: &str = "E39 Bjornafjorden, skew wind extension of the Entail in-house wind \
code (consultancy report, final issue 18.09.2019), Ch. 2 and Sec. 3.2; no equation numbers \
(ids S<section>-<k> of data/equations/README.md)";

const EQUATIONS: Equations = Equations {
    force: "S2.3.1-1 with S2.2.1-1 to -4, S2.2.2-1 to -5, S2.3.2-13/14, S3.2-1 to -3",
    turbulence: "S2.3.1-1 with S2.3.2-1",
    a_b: "S2.3.2-15 to S2.3.2-20",
    a_delta: "",
    a_deltadot: "",
    flutter: "",
};

const fn info(
    id: &'static str,
    variant_of: Option<&'static str>,
    title: &'static str,
    domain: &'static str,
) -> Info {
    Info {
        id,
        variant_of,
        title,
        source: "consultancy",
        citation: CITATION,
        native_system: "W (the static wind-aligned system; = Gw)",
        reference: REFERENCE,
        domain,
        coefficients: CoefficientInput::Bivariate,
        self_excited: SelfExcited::Neglected(SELF_EXCITED),
        inputs: ActiveInputs::QuasiStatic,
        equations: EQUATIONS,
    }
}

const DOMAIN_ALL: &str = "every mean wind: beta in ]-180, 180] deg, theta in ]-90, 90[ deg";
const DOMAIN_NOT_90: &str =
    "beta in ]-180, 180] deg except +-90 deg (the reading is undefined there), theta in ]-90, 90[ deg";

/// The default reading, [`Reading::Inclination`]: α the inclination of the relative wind to
/// the deck plane, β its yaw in the deck plane (Costa's θ, β).
pub static CONSULTANCY: Consultancy = Consultancy {
    reading: Reading::Inclination,
    info: info(
        "consultancy",
        None,
        "the consultancy's skew-wind model (2D coefficients in the wind XZ-plane), \
         alpha = inclination to the deck plane, beta = yaw in it",
        DOMAIN_ALL,
    ),
};

/// [`Reading::NormalPlane`]: α measured in the plane normal to the girder.
pub static CONSULTANCY_NORMAL_PLANE: Consultancy = Consultancy {
    reading: Reading::NormalPlane,
    info: info(
        "consultancy-normal-plane",
        Some("consultancy"),
        "the consultancy's model, alpha read in the plane normal to the girder",
        DOMAIN_NOT_90,
    ),
};

/// [`Reading::InclinationSweep`]: β as the sweep angle.
pub static CONSULTANCY_INCLINATION_SWEEP: Consultancy = Consultancy {
    reading: Reading::InclinationSweep,
    info: info(
        "consultancy-inclination-sweep",
        Some("consultancy"),
        "the consultancy's model, beta read as the sweep angle",
        DOMAIN_NOT_90,
    ),
};

/// [`Reading::NormalPlaneSweep`]: α in the normal plane, β the sweep angle.
pub static CONSULTANCY_NORMAL_PLANE_SWEEP: Consultancy = Consultancy {
    reading: Reading::NormalPlaneSweep,
    info: info(
        "consultancy-normal-plane-sweep",
        Some("consultancy"),
        "the consultancy's model, alpha in the normal plane and beta the sweep angle",
        DOMAIN_NOT_90,
    ),
};

/// The formulation of a reading.
pub fn of(reading: Reading) -> &'static Consultancy {
    match reading {
        Reading::Inclination => &CONSULTANCY,
        Reading::NormalPlane => &CONSULTANCY_NORMAL_PLANE,
        Reading::InclinationSweep => &CONSULTANCY_INCLINATION_SWEEP,
        Reading::NormalPlaneSweep => &CONSULTANCY_NORMAL_PLANE_SWEEP,
    }
}

impl Formulation for Consultancy {
    fn info(&self) -> &Info {
        &self.info
    }
    fn check_domain(&self, s: &Setting) -> Result<()> {
        if !self.reading.defined_at(s.wind.beta()) {
            return Err(Error::OutsideDomain {
                formulation: self.info.id,
                message: format!(
                    "the reading {} is undefined at beta = {:.6} deg (|cos beta| < {:e}): the \
                     wind's projection on the plane normal to the girder is vertical",
                    self.reading,
                    s.wind.beta().to_degrees(),
                    readings::SINGULAR_COS_BETA
                ),
            });
        }
        Ok(())
    }
    /// The model is read at the reading's mean angles mapped back to Costa's
    /// ([`Reading::to_costa`] of [`mean_angles`]: the mean wind's own (β, θ), up to rounding).
    fn model_points(&self, s: &Setting) -> Result<Vec<(f64, f64)>> {
        let (a, b) = mean_angles(s, self.reading)?;
        Ok(vec![self.reading.to_costa(a, b, side(s.wind.beta()))?])
    }
    /// [`force_gw_motion`].
    fn force_gw<D: Real>(&self, s: &Setting, m: &Motion<D>) -> Result<Vector6<D>> {
        force_gw_motion(s, self.reading, m)
    }
    /// [`force_gw_turbulence`] (the same force at Δ = Δ̇ = 0).
    fn turbulence_force_gw<D: Real>(&self, s: &Setting, a: &Vector3<D>) -> Result<Vector6<D>> {
        force_gw_turbulence(s, self.reading, a)
    }
    fn t_gw_native(&self, s: &Setting) -> Matrix3<f64> {
        t_gw_w(&s.wind)
    }
    fn a_b_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6x3<f64>>> {
        Ok(Form::Printed(a_b_gw_closed_form(s, self.reading)?))
    }
    fn checks(&self) -> Vec<&'static Check> {
        checks::for_reading(self.reading).iter().collect()
    }
    /// The error table of every reading ([`table::page`]), written once, by the base
    /// reading.
    fn book_pages(&self) -> Result<Vec<(&'static str, String)>> {
        Ok(match self.reading {
            Reading::Inclination => vec![("consultancy-errors.md", table::page()?)],
            _ => Vec::new(),
        })
    }
}
