//! Zhu's quasi-static flutter derivatives and the self-excited forces of eqs 9–13.
//!
//! **Eq. 5-16** (Zhu 2002, **reconstructed**: the nine non-zero closed forms as transcribed
//! in the thesis author's public script, which agree with thesis Table 1 wherever the two
//! overlap; restated as maths in `derivations/zhu-comparison.md` §7.6). They are written in
//! his axes and angles ($`\bar\beta, \bar\theta`$, his coefficients $`C_{Zhu}`$), k-free, in the
//! thesis sign convention read in $`qph`$ (α and $`M_\alpha`$ right-handed about $`q`$). Table 1
//! names one typo: the $`C'^\theta_{C\bar q}`$ term of $`P_5^*`$ prints $`\sin\bar\beta\cos\bar\beta`$
//! where $`\sin\bar\beta\cos\bar\theta`$ is right ([`P5Variant`]).
//!
//! **To Costa's Ls.** With $`q = s\,x`$, $`p = s\,y`$, $`h = z`$, a derivative in Zhu's axes is
//! Costa's thesis-convention value times $`\varepsilon = s^{[\text{row}\in\{y,r_x\}] + [\text{col}\in\{y,r_x\}]}`$
//! ([`epsilon`]): $`s`$ for $`P_5^*, P_6^*, H_2^*, H_3^*, H_5^*, H_6^*, A_1^*, A_4^*`$, $`+1`$ for the
//! other ten.

use super::motion::{a_delta_gw_reconstructed, a_deltadot_gw_reconstructed};
use super::{zhu_axes, zhu_jet};
use crate::coefficients::Jet;
use crate::error::{Error, Result};
use crate::formulation::scanlan::{extract, k_power, to_ls, FlutterDerivatives, LAYOUT};
use crate::setting::{Section, Setting};
use nalgebra::Matrix3;
use std::f64::consts::FRAC_PI_2;

/// The $`C'^\theta_{C\bar q}`$ term of $`P_5^*`$ in eq. 5-16c.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum P5Variant {
    /// As printed: $`\sin\bar\beta\cos\bar\beta\,C'^\theta_{C\bar q}`$.
    #[default]
    Printed,
    /// As thesis Table 1 corrects it: $`\sin\bar\beta\cos\bar\theta\,C'^\theta_{C\bar q}`$.
    Corrected,
}

/// Eq. (5-16), reconstructed, in Zhu's axes (k-free: $`kX^*`$ for $`i = 1, 2, 5`$, $`k^2X^*`$ for
/// $`i = 3, 4, 6`$), from his coefficients $`C = C_{C\bar q}`$, $`D = C_{D\bar p}`$, $`L = C_{L\bar h}`$,
/// $`M_\alpha, M_\gamma, M_\phi`$ and their derivatives at $`(\bar\beta, \bar\theta)`$ (written β, θ):
///
/// ```math
/// \begin{aligned}
/// kP_1^* = -\Big[& (2\cos^2\theta-1)\frac{\sin\beta\cos\beta}{\cos\theta}C + (1+\cos^2\beta\cos^2\theta)D \\
/// &- (\sin^2\beta+\cos^2\beta\cos^2\theta)\tan\theta\,L - \frac{\sin^2\beta}{\cos\theta}C'^{\beta} \\
/// &- \sin\beta\cos\beta\sin\theta\,C'^{\theta} - \sin\beta\cos\beta\,D'^{\beta} \\
/// &- \cos^2\beta\sin\theta\cos\theta\,D'^{\theta} + \sin\beta\cos\beta\tan\theta\,L'^{\beta} \\
/// &+ \cos^2\beta\sin^2\theta\,L'^{\theta}\Big]
/// \end{aligned}
/// ```
/// ```math
/// k^2P_3^* = -\big[\sin\beta\cos\beta\,C'^{\theta} + \cos^2\beta\cos\theta\,D'^{\theta} - \cos^2\beta\sin\theta\,L'^{\theta}\big]
/// ```
/// ```math
/// \begin{aligned}
/// kP_5^* = -\big[& 2\sin\beta\sin\theta\,C + \cos\beta\sin\theta\cos\theta\,D - (2-\cos^2\theta)\cos\beta\,L + \sin\beta\,X\,C'^{\theta} \\
/// &+ \cos\beta\cos^2\theta\,D'^{\theta} - \cos\beta\sin\theta\cos\theta\,L'^{\theta}\big], \\
/// &X = \cos\beta\ (\text{printed}),\ \cos\theta\ (\text{corrected})
/// \end{aligned}
/// ```
/// ```math
/// kH_1^* = -\big[(2-\cos^2\theta)D + \cos^2\theta\,L'^{\theta} + \sin\theta\cos\theta\,(L + D'^{\theta})\big],\qquad
/// k^2H_3^* = -\big[\cos\beta\sin\theta\,D'^{\theta} + \cos\beta\cos\theta\,L'^{\theta}\big]
/// ```
/// ```math
/// \begin{aligned}
/// kH_5^* = -\big[& \cos\beta\sin\theta\cos\theta\,D + \cos\beta(1+\cos^2\theta)L - \sin\beta\tan\theta\,D'^{\beta} \\
/// &- \cos\beta\sin^2\theta\,D'^{\theta} - \sin\beta\,L'^{\beta} - \cos\beta\sin\theta\cos\theta\,L'^{\theta}\big]
/// \end{aligned}
/// ```
/// ```math
/// \begin{aligned}
/// kA_1^* = -\big[& 2\cos\beta\sin\theta\,M_\alpha - \sin\beta\sin\theta\cos\theta\,M_\gamma + (2-\cos^2\theta)\sin\beta\,M_\phi \\
/// &+ \cos\beta\cos\theta\,M_\alpha'^{\theta} - \sin\beta\cos^2\theta\,M_\gamma'^{\theta} \\
/// &+ \sin\beta\sin\theta\cos\theta\,M_\phi'^{\theta}\big]
/// \end{aligned}
/// ```
/// ```math
/// k^2A_3^* = -\big[\cos^2\beta\,M_\alpha'^{\theta} - \sin\beta\cos\beta\cos\theta\,M_\gamma'^{\theta} + \sin\beta\cos\beta\sin\theta\,M_\phi'^{\theta}\big]
/// ```
/// ```math
/// \begin{aligned}
/// kA_5^* = -\Big[& \frac{\sin^2\beta+2\cos^2\beta\cos^2\theta}{\cos\theta}M_\alpha - \sin\beta\cos\beta\cos^2\theta\,M_\gamma \\
/// &- \sin\beta\cos\beta\sin^2\theta\tan\theta\,M_\phi - \frac{\sin\beta\cos\beta}{\cos\theta}M_\alpha'^{\beta} \\
/// &- \cos^2\beta\sin\theta\,M_\alpha'^{\theta} + \sin^2\beta\,M_\gamma'^{\beta} \\
/// &+ \sin\beta\cos\beta\sin\theta\cos\theta\,M_\gamma'^{\theta} - \sin^2\beta\tan\theta\,M_\phi'^{\beta} \\
/// &- \sin\beta\cos\beta\sin^2\theta\,M_\phi'^{\theta}\Big]
/// \end{aligned}
/// ```
///
/// and 0 for $`i = 2, 4, 6`$. A yaw beyond his range $`|\bar\beta| \le 90°`$ is refused
/// ([`Error::ZhuYawOutOfRange`]): his convention re-orients $`p`$ first ([`super::zhu_axes`]);
/// θ̄ = ±90° is refused too ([`Error::ThetaOutOfRange`]).
pub fn eq5_16(beta_bar: f64, theta_bar: f64, j: &Jet, p5: P5Variant) -> Result<FlutterDerivatives> {
    crate::error::finite("beta_bar", beta_bar)?;
    crate::error::finite("theta_bar", theta_bar)?;
    if theta_bar.abs() >= FRAC_PI_2 || theta_bar.cos() < 1e-9 {
        return Err(Error::ThetaOutOfRange {
            theta_deg: theta_bar.to_degrees(),
        });
    }
    if beta_bar.abs() > FRAC_PI_2 + 1e-12 {
        return Err(Error::ZhuYawOutOfRange {
            beta_bar_deg: beta_bar.to_degrees(),
        });
    }
    let (sb, cb) = beta_bar.sin_cos();
    let (st, ct) = theta_bar.sin_cos();
    let tt = st / ct;
    let (sb2, cb2, st2, ct2) = (sb * sb, cb * cb, st * st, ct * ct);
    let (cc, cd, cl, ma, mg, mf) = (j.c[0], j.c[1], j.c[2], j.c[3], j.c[4], j.c[5]);
    let (bc, bd, bl, ba, bg, bf) = (
        j.d_beta[0],
        j.d_beta[1],
        j.d_beta[2],
        j.d_beta[3],
        j.d_beta[4],
        j.d_beta[5],
    );
    let (tc, td, tl, ta, tg, tf) = (
        j.d_theta[0],
        j.d_theta[1],
        j.d_theta[2],
        j.d_theta[3],
        j.d_theta[4],
        j.d_theta[5],
    );
    let p1 = -((2.0 * ct2 - 1.0) * sb * cb / ct * cc + (1.0 + cb2 * ct2) * cd
        - (sb2 + cb2 * ct2) * tt * cl
        - sb2 / ct * bc
        - sb * cb * st * tc
        - sb * cb * bd
        - cb2 * st * ct * td
        + sb * cb * tt * bl
        + cb2 * st2 * tl);
    let p3 = -(sb * cb * tc + cb2 * ct * td - cb2 * st * tl);
    let x = match p5 {
        P5Variant::Printed => cb,
        P5Variant::Corrected => ct,
    };
    let p5v = -(2.0 * sb * st * cc + cb * st * ct * cd - (2.0 - ct2) * cb * cl
        + sb * x * tc
        + cb * ct2 * td
        - cb * st * ct * tl);
    let h1 = -((2.0 - ct2) * cd + ct2 * tl + st * ct * (cl + td));
    let h3 = -(cb * st * td + cb * ct * tl);
    let h5 = -(cb * st * ct * cd + cb * (1.0 + ct2) * cl
        - sb * tt * bd
        - cb * st2 * td
        - sb * bl
        - cb * st * ct * tl);
    let a1 = -(2.0 * cb * st * ma - sb * st * ct * mg + (2.0 - ct2) * sb * mf + cb * ct * ta
        - sb * ct2 * tg
        + sb * st * ct * tf);
    let a3 = -(cb2 * ta - sb * cb * ct * tg + sb * cb * st * tf);
    let a5 = -((sb2 + 2.0 * cb2 * ct2) / ct * ma
        - sb * cb * ct2 * mg
        - sb * cb * st2 * tt * mf
        - sb * cb / ct * ba
        - cb2 * st * ta
        + sb2 * bg
        + sb * cb * st * ct * tg
        - sb2 * tt * bf
        - sb * cb * st2 * tf);
    Ok(FlutterDerivatives([
        p1, 0.0, p3, 0.0, p5v, 0.0, h1, 0.0, h3, 0.0, h5, 0.0, a1, 0.0, a3, 0.0, a5, 0.0,
    ]))
}

const Y: usize = 1;
const RX: usize = 3;

/// The factor between a derivative in Zhu's axes and in Costa's Ls (both thesis
/// convention): $`\varepsilon = s^{[\text{row}\in\{y,r_x\}] + [\text{col}\in\{y,r_x\}]}`$ from the
/// slots of eqs 107–108 ([`LAYOUT`]), since $`\delta_\alpha = s\Delta_{rx}`$, $`\delta_p = s\Delta_y`$,
/// $`M_\alpha = s\,m_{rx}`$, $`D_p = s\,f_y`$.
pub fn epsilon(index: usize, s: f64) -> f64 {
    let sl = LAYOUT[index];
    let n = [sl.row, sl.col]
        .iter()
        .filter(|&&k| k == Y || k == RX)
        .count();
    if n % 2 == 1 {
        s
    } else {
        1.0
    }
}

/// Zhu's axes ↔ Costa's Ls: each derivative times [`epsilon`] (its own inverse).
pub fn to_ls_convention(d: &FlutterDerivatives, s: f64) -> FlutterDerivatives {
    FlutterDerivatives(std::array::from_fn(|i| epsilon(i, s) * d.0[i]))
}

/// Eq. (5-16) for the element, in Costa's Ls (thesis convention, k-free): [`eq5_16`] at his
/// $`(\bar\beta, \bar\theta)`$ with his coefficients ([`zhu_jet`]), mapped by [`epsilon`]. What the
/// interface reports as Zhu's printed flutter derivatives.
pub fn derivatives_printed(st: &Setting, p5: P5Variant) -> Result<FlutterDerivatives> {
    let axes = zhu_axes(&st.wind);
    let d = eq5_16(axes.beta_bar, axes.theta_bar, &zhu_jet(st)?, p5)?;
    Ok(to_ls_convention(&d, axes.s))
}

/// The derivatives of Zhu's reconstructed matrices ([`a_delta_gw_reconstructed`],
/// [`a_deltadot_gw_reconstructed`]) by eqs 104–108: the second route to his model,
/// independent of the transcription of eq. 5-16. Its $`P_5^*`$ is the corrected one: the typo
/// lives only in the printed closed form.
pub fn derivatives_from_reconstructed(st: &Setting) -> Result<FlutterDerivatives> {
    let ad = to_ls(&a_delta_gw_reconstructed(st)?, &st.wind);
    let add = to_ls(&a_deltadot_gw_reconstructed(st)?, &st.wind);
    Ok(extract(&ad, &add, st.section, st.wind.u()))
}

/// Thesis Table 1, claim (b) sized (`derivations/zhu-comparison.md` §7.3): Zhu minus Costa
/// for $`k^2P_3^*, k^2H_3^*, k^2A_3^*`$ (Ls, thesis convention) from the Gw coefficients,
/// ```math
/// k^2\Delta P_3^* = \frac{\sin\beta}{\cos\theta}\Big[C_{Zw}\sin\beta - C_{Yv}\sin\theta\cos\beta + \sin\theta\left(C'^{\beta}_{Xu}\cos\theta\cos\beta - C'^{\beta}_{Yv}\sin\beta - C'^{\beta}_{Zw}\sin\theta\cos\beta\right)\Big],
/// ```
/// ```math
/// k^2\Delta H_3^* = \sin\beta\left[C_{Yv} + C'^{\beta}_{Xu}\sin\theta\tan\theta + C'^{\beta}_{Zw}\sin\theta\right],
/// ```
/// ```math
/// k^2\Delta A_3^* = \frac{\sin\beta}{\cos\theta}\Big[C_{rZw}\cos\beta + \sin\theta\left(C_{rYv}\sin\beta - C'^{\beta}_{rXu}\sin\beta\cos\theta - C'^{\beta}_{rYv}\cos\beta + C'^{\beta}_{rZw}\sin\beta\sin\theta\right)\Big];
/// ```
/// at θ = 0: $`C_{Zw}\sin^2\beta`$, $`C_{Yv}\sin\beta`$, $`C_{rZw}\sin\beta\cos\beta`$; zero at β = 0°, 180°.
pub fn p3_h3_a3_difference(beta: f64, theta: f64, gw: &Jet) -> [f64; 3] {
    let (sb, cb) = beta.sin_cos();
    let (st, ct) = theta.sin_cos();
    let tt = st / ct;
    let (c, b) = (&gw.c, &gw.d_beta);
    [
        sb / ct * (c[2] * sb - c[1] * st * cb + st * (b[0] * ct * cb - b[1] * sb - b[2] * st * cb)),
        sb * (c[1] + b[0] * st * tt + b[2] * st),
        sb / ct * (c[5] * cb + st * (c[4] * sb - b[3] * sb * ct - b[4] * cb + b[5] * sb * st)),
    ]
}

/// Thesis Table 1, claim (c) sized: the effect of the $`P_5^*`$ typo in Costa's Ls (printed
/// minus corrected), $`k\,\Delta P_5^* = C'^\theta_{Yv}\sin\beta\,(\lvert\cos\beta\rvert - \cos\theta)`$ —
/// evaluated in Zhu's axes, where his formulas live, and mapped by ε = s.
pub fn p5_typo_effect(beta: f64, theta: f64, gw: &Jet) -> f64 {
    gw.d_theta[1] * beta.sin() * (beta.cos().abs() - theta.cos())
}

/// Eqs (12)–(13), as printed: the self-excited force matrices in $`qph`$, rows and columns
/// $`(\alpha, p, h)`$, from derivatives in Zhu's axes (k-free values, $`X^* = \text{value}/K^n`$):
/// ```math
/// A_S = \tfrac12\rho\bar U^2K^2\begin{bmatrix} B^2A_3^* & BA_6^* & BA_4^*\\ BP_3^* & P_4^* & P_6^*\\ BH_3^* & H_6^* & H_4^*\end{bmatrix},\qquad
/// A_D = \tfrac12\rho\bar UBK\begin{bmatrix} B^2A_2^* & BA_5^* & BA_1^*\\ BP_2^* & P_1^* & P_5^*\\ BH_2^* & H_5^* & H_1^*\end{bmatrix}
/// ```
/// with $`f^{se}_r = (M_\alpha, D_p, L_h)^T = A_S\,\delta_{Lr} + A_D\,\dot\delta_{Lr}`$ (eqs 9–11;
/// eq. 9's second δ read as $`\dot\delta`$) and $`K = B\omega/\bar U`$.
pub fn se_matrices_eq12_13(
    d: &FlutterDerivatives,
    k: f64,
    section: Section,
    u_mean: f64,
) -> Result<(Matrix3<f64>, Matrix3<f64>)> {
    if !(k.is_finite() && k > 0.0) {
        return Err(Error::Invalid(format!(
            "reduced frequency K = {k} must be positive"
        )));
    }
    let x = |name: &str| {
        let i = crate::formulation::scanlan::NAMES
            .iter()
            .position(|n| *n == name)
            .unwrap_or(0);
        d.0[i] / k.powi(k_power(i))
    };
    let b = section.b();
    let ks = 0.5 * section.rho() * u_mean * u_mean * k * k;
    let kd = 0.5 * section.rho() * u_mean * b * k;
    let a_s = Matrix3::new(
        b * b * x("A3"),
        b * x("A6"),
        b * x("A4"),
        b * x("P3"),
        x("P4"),
        x("P6"),
        b * x("H3"),
        x("H6"),
        x("H4"),
    ) * ks;
    let a_d = Matrix3::new(
        b * b * x("A2"),
        b * x("A5"),
        b * x("A1"),
        b * x("P2"),
        x("P1"),
        x("P5"),
        b * x("H2"),
        x("H5"),
        x("H1"),
    ) * kd;
    Ok((a_s, a_d))
}

/// A $`(\alpha, p, h)`$ matrix of Zhu's (eqs 9–13) in Costa's Ls, rows and columns
/// $`(y, z, r_x)`$: $`A^{Ls}[\pi(i), \pi(j)] = \sigma_i\sigma_j A^{Zhu}[i, j]`$ with
/// $`\pi(\alpha, p, h) = (r_x, y, z)`$ and $`\sigma = (s, s, 1)`$.
pub fn zhu_block_to_ls(m: &Matrix3<f64>, s: f64) -> Matrix3<f64> {
    let pi = [2usize, 0, 1];
    let sigma = [s, s, 1.0];
    let mut out = Matrix3::zeros();
    for i in 0..3 {
        for j in 0..3 {
            out[(pi[i], pi[j])] = sigma[i] * sigma[j] * m[(i, j)];
        }
    }
    out
}
