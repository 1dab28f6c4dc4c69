//! Zhu's motion-dependent model, **reconstructed** (Zhu 2002, Sec. 5.4.3, eqs 5-12b and 5-13;
//! the thesis is not among the sources). What we know of it is what thesis Table 1 (Costa
//! 2023, Sec. 3.8, row "motion-dependent forces") says, and a transcription of his eq 5-16 in
//! the thesis author's public script; the two agree (`derivations/zhu-comparison.md`).
//!
//! * **Angles** (eq. 5-12b as Table 1 gives it): the bridge rotation enters as
//!   ```math
//!   \tilde{\tilde\beta} \approx \beta + \frac{v}{U\cos\theta} - \Delta_{rz},\qquad
//!   \tilde{\tilde\theta} \approx \theta + \frac{w}{U} + \Delta_{rYv},
//!   ```
//!   against the present theory's $`-\Delta_{rZw}/\cos\theta`$ (eq. 94).
//! * **Stiffness** (eq. 5-13): the force changes through the angles only; the
//!   motion-dependent rotation of the force axes ($`T_{L\tilde wL\tilde{\tilde w}}`$, analogous to
//!   eq. 96's $`T_{GwLw\approx}`$) is missing:
//!   $`\tilde{\tilde f}^{Zhu}_{\Delta} = \tfrac12\rho U^2\boldsymbol B\,(C'^\beta_{Gw}\,\Delta\tilde{\tilde\beta} + C'^\theta_{Gw}\,\Delta\tilde{\tilde\theta})`$.
//! * **Damping** (after eq. 5-13): $`\bar A_{se} = \bar A_b(\chi = 1)`$ "where the relevant
//!   transformation effects have been included": a velocity acts as a turbulence of
//!   opposite sign, so his $`A_{\dot\Delta}`$ is $`[-\boldsymbol P_6\bar A^b\ \ 0]`$ — not zero (his
//!   angles carry $`v, w`$, not $`v - \dot\Delta_{Yv}`$, because the velocity dependence is carried
//!   by $`\bar A_{se}`$).
//!
//! The exact reference is the present theory's non-linear relative-wind force
//! ([`crate::formulation::kinematics::quasi_steady`]).

use super::{a_b_lwbar_eq8, gw_jet_from_zhu, p6, zhu_jet};
use crate::coefficients::Jet;
use crate::error::Result;
use crate::formulation::kinematics::rotation_ls;
use crate::scalar::{c, Real};
use crate::setting::{Motion, Setting};
use nalgebra::{Matrix6, Vector6};

/// Eq. (5-12b), yaw, reconstructed (Table 1):
/// $`\tilde{\tilde\beta} \approx \beta + \dfrac{v}{U\cos\theta} - \Delta_{rz}`$, with
/// $`\Delta_{rz} = \sin\theta\,\Delta_{rXu} + \cos\theta\,\Delta_{rZw}`$ the rotation about the
/// element's $`z`$ ($`= h`$).
pub fn beta_tt_reconstructed<D: Real>(st: &Setting, m: &Motion<D>) -> D {
    let ct = st.wind.theta().cos();
    c::<D>(st.wind.beta()) + m.a[1] / (st.wind.u() * ct) - rotation_ls(st, m)[2]
}

/// Eq. (5-12b), inclination, reconstructed (Table 1):
/// $`\tilde{\tilde\theta} \approx \theta + \dfrac{w}{U} + \Delta_{rYv}`$.
pub fn theta_tt_reconstructed<D: Real>(st: &Setting, m: &Motion<D>) -> D {
    c::<D>(st.wind.theta()) + m.a[2] / st.wind.u() + m.delta[4]
}

/// The angle by which the relative-wind system rolls about $`X_u`$ when the element rotates
/// (the (2,3) and (3,2) entries of eq. 96):
/// ```math
/// \varphi = \Delta_{rXu} - \tan\theta\,\Delta_{rZw} = \frac{\cos\beta\,\Delta_{ry} - \sin\beta\,\Delta_{rx}}{\cos\theta}.
/// ```
pub fn roll_phi<D: Real>(st: &Setting, m: &Motion<D>) -> D {
    m.delta[3] - m.delta[5] * st.wind.theta().tan()
}

fn rotation_columns(st: &Setting, col: impl Fn(usize) -> [f64; 3]) -> Matrix6<f64> {
    let b = st.section.b();
    let q = 0.5 * st.section.rho() * st.wind.u() * st.wind.u();
    let mut m = Matrix6::zeros();
    for r in 0..6 {
        let bb = if r < 3 { b } else { b * b };
        for (k, v) in col(r).iter().enumerate() {
            m[(r, 3 + k)] = q * bb * v;
        }
    }
    m
}

/// Zhu's $`A_{\Delta,Gw}`$, reconstructed (eqs 5-12b, 5-13 as Table 1 describes them), from his
/// coefficients in Gw components $`C_{Gw} = \boldsymbol P_6 C_{Zhu}`$:
/// ```math
/// A^{Zhu}_{\Delta,Gw} = \tfrac12\rho U^2\,\boldsymbol B\left[\,\mathbf 0\ \ \mathbf 0\ \ \mathbf 0\ \
/// -\sin\theta\,C'^{\beta}_{Gw}\ \ C'^{\theta}_{Gw}\ \ -\cos\theta\,C'^{\beta}_{Gw}\,\right]
/// ```
/// (columns $`\Delta_{Xu}, \dots, \Delta_{rZw}`$).
pub fn a_delta_gw_reconstructed(st: &Setting) -> Result<Matrix6<f64>> {
    Ok(a_delta_gw_from_jet(st, &gw_jet_from_zhu(&zhu_jet(st)?)))
}

/// [`a_delta_gw_reconstructed`] from a given Gw jet.
pub fn a_delta_gw_from_jet(st: &Setting, j: &Jet) -> Matrix6<f64> {
    let (sn, cs) = st.wind.theta().sin_cos();
    rotation_columns(st, |r| [-sn * j.d_beta[r], j.d_theta[r], -cs * j.d_beta[r]])
}

/// The two parts of $`A^{Zhu}_{\Delta,Gw} - A^{(101)}_{\Delta,Gw}`$ (`derivations/zhu-comparison.md`
/// §7.2), each $`\tfrac12\rho U^2\boldsymbol B\,\boldsymbol d_i\,[0, 0, 0, 1, 0, -\tan\theta]`$:
/// the yaw error $`\boldsymbol d_1 = -\sin\theta\,C'^\beta_{Gw}`$ (Zhu's $`-\Delta_{rz}`$ for
/// $`-\Delta_{rZw}/\cos\theta`$; zero at θ = 0) and the missing motion-dependent transformation
/// $`\boldsymbol d_2 = [0, C_{Zw}, -C_{Yv}, 0, C_{rZw}, -C_{rYv}]^T`$ (at every θ). Gw jet in.
pub fn a_delta_gw_difference_parts(st: &Setting, j: &Jet) -> (Matrix6<f64>, Matrix6<f64>) {
    let (sn, tt) = (st.wind.theta().sin(), st.wind.theta().tan());
    let yaw = rotation_columns(st, |r| {
        let d = -sn * j.d_beta[r];
        [d, 0.0, -tt * d]
    });
    let d2 = Vector6::new(0.0, j.c[2], -j.c[1], 0.0, j.c[5], -j.c[4]);
    let missing_t = rotation_columns(st, |r| [d2[r], 0.0, -tt * d2[r]]);
    (yaw, missing_t)
}

/// $`A^{Zhu}_{\Delta,Gw} - A^{(101)}_{\Delta,Gw} = \tfrac12\rho U^2\boldsymbol B\,\boldsymbol d\,[0,0,0,1,0,-\tan\theta]`$,
/// $`\boldsymbol d = -\sin\theta\,C'^\beta_{Gw} + [0, C_{Zw}, -C_{Yv}, 0, C_{rZw}, -C_{rYv}]^T`$ (the sum of
/// [`a_delta_gw_difference_parts`]): applied to a motion, $`\tfrac12\rho U^2\boldsymbol B\boldsymbol d\,\varphi`$
/// with φ of [`roll_phi`]. Exact for rotations about the element's $`z`$.
pub fn a_delta_gw_difference(st: &Setting) -> Result<Matrix6<f64>> {
    let j = gw_jet_from_zhu(&zhu_jet(st)?);
    let (a, b) = a_delta_gw_difference_parts(st, &j);
    Ok(a + b)
}

/// Zhu's $`A_{\dot\Delta,Gw}`$, reconstructed ($`\bar A_{se} = \bar A_b(\chi = 1)`$ after eq. 5-13):
/// $`[-\boldsymbol P_6\bar A^b\ \ \mathbf 0]`$ with $`\bar A^b`$ of eq. 8 — a velocity of the element
/// acts as a turbulence of opposite sign.
pub fn a_deltadot_gw_reconstructed(st: &Setting) -> Result<Matrix6<f64>> {
    let ab = p6() * a_b_lwbar_eq8(st)?;
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<6, 3>(0, 0).copy_from(&(-ab));
    Ok(m)
}
