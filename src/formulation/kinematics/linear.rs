//! The closed-form first-order terms of the quasi-steady force ([`super::quasi_steady`]) at
//! rest, from the Gw coefficient jet at the mean wind (thesis eqs 85–87, 90, 101–103):
//! ```math
//! \tilde{\tilde f}_{b,Gw} \approx A_{b,Gw}\,a_{Gw} + A_{\Delta,Gw}\Delta_{Gw} + A_{\dot\Delta,Gw}\dot\Delta_{Gw}
//! \qquad\text{(eq. 98)}.
//! ```
//! costa3d prints them at its own coefficients (its `*_printed` forms, audited against the
//! AD Jacobians of the exact force: `costa3d.A_b_Gw`, `costa3d_motion.A_delta_Gw`, …); the
//! cosine rule evaluates them at its mapped coefficients, and Zhu's checks compare his
//! printed forms with them.

use crate::coefficients::{gw_derivatives_eq85_87, Jet};
use crate::error::Result;
use crate::setting::Setting;
use nalgebra::{Matrix6, Matrix6x3};

/// $`C_{Gw}`$, $`C'_{Gw,\beta}`$, $`C'_{Gw,\theta}`$ at the mean angles, by eqs (85)–(87).
pub fn c_gw_jet(s: &Setting) -> Result<Jet> {
    let (b, t) = (s.wind.beta(), s.wind.theta());
    Ok(gw_derivatives_eq85_87(b, t, &s.model.jet(b, t)?))
}

/// Eq. (90), with all admittances χ = 1, from given Gw coefficients and derivatives:
/// ```math
/// A_{b,Gw} = \tfrac12\rho U\begin{bmatrix}
/// 2BC_{Xu} & B(C'^\beta_{Xu}/\cos\theta - C_{Yv}) & B(C'^\theta_{Xu} - C_{Zw})\\
/// 2BC_{Yv} & B(C_{Xu} + C'^\beta_{Yv}/\cos\theta - C_{Zw}\tan\theta) & BC'^\theta_{Yv}\\
/// 2BC_{Zw} & B(C_{Yv}\tan\theta + C'^\beta_{Zw}/\cos\theta) & B(C_{Xu} + C'^\theta_{Zw})\\
/// 2B^2C_{rXu} & B^2(C'^\beta_{rXu}/\cos\theta - C_{rYv}) & B^2(C'^\theta_{rXu} - C_{rZw})\\
/// 2B^2C_{rYv} & B^2(C_{rXu} + C'^\beta_{rYv}/\cos\theta - C_{rZw}\tan\theta) & B^2C'^\theta_{rYv}\\
/// 2B^2C_{rZw} & B^2(C_{rYv}\tan\theta + C'^\beta_{rZw}/\cos\theta) & B^2(C_{rXu} + C'^\theta_{rZw})
/// \end{bmatrix}.
/// ```
pub fn a_b_gw_from_jet(s: &Setting, j: &Jet) -> Matrix6x3<f64> {
    let th = s.wind.theta();
    let (ct, tt) = (th.cos(), th.tan());
    let b = s.section.b();
    let k = 0.5 * s.section.rho() * s.wind.u();
    let mut m = Matrix6x3::zeros();
    for (off, bb) in [(0usize, b), (3usize, b * b)] {
        let (cx, cy, cz) = (j.c[off], j.c[off + 1], j.c[off + 2]);
        let (bx, by, bz) = (j.d_beta[off], j.d_beta[off + 1], j.d_beta[off + 2]);
        let (tx, ty, tz) = (j.d_theta[off], j.d_theta[off + 1], j.d_theta[off + 2]);
        let rows = [
            [2.0 * cx, bx / ct - cy, tx - cz],
            [2.0 * cy, cx + by / ct - cz * tt, ty],
            [2.0 * cz, cy * tt + bz / ct, cx + tz],
        ];
        for (r, row) in rows.iter().enumerate() {
            for (col, v) in row.iter().enumerate() {
                m[(off + r, col)] = k * bb * v;
            }
        }
    }
    m
}

/// Eq. (101), from given Gw coefficients and derivatives: $`A_{\Delta,Gw} = [\,0\ 0\ 0\ A_{\Delta rXu}\ A_{\Delta rYv}\ A_{\Delta rZw}\,]`$,
/// ```math
/// \begin{bmatrix}A_{\Delta rXu} & A_{\Delta rYv} & A_{\Delta rZw}\end{bmatrix}
/// = \tfrac12\rho U^2\begin{bmatrix}
/// 0 & BC'^\theta_{Xu} & -BC'^\beta_{Xu}/\cos\theta\\
/// -BC_{Zw} & BC'^\theta_{Yv} & -B(C'^\beta_{Yv} - C_{Zw}\sin\theta)/\cos\theta\\
/// BC_{Yv} & BC'^\theta_{Zw} & -B(C'^\beta_{Zw} + C_{Yv}\sin\theta)/\cos\theta\\
/// 0 & B^2C'^\theta_{rXu} & -B^2C'^\beta_{rXu}/\cos\theta\\
/// -B^2C_{rZw} & B^2C'^\theta_{rYv} & -B^2(C'^\beta_{rYv} - C_{rZw}\sin\theta)/\cos\theta\\
/// B^2C_{rYv} & B^2C'^\theta_{rZw} & -B^2(C'^\beta_{rZw} + C_{rYv}\sin\theta)/\cos\theta
/// \end{bmatrix}
/// ```
pub fn a_delta_gw_from_jet(s: &Setting, j: &Jet) -> Matrix6<f64> {
    let (st, ct) = s.wind.theta().sin_cos();
    let b = s.section.b();
    let q = 0.5 * s.section.rho() * s.wind.u() * s.wind.u();
    let mut m = Matrix6::zeros();
    for (off, bb) in [(0usize, b), (3usize, b * b)] {
        let (cy, cz) = (j.c[off + 1], j.c[off + 2]);
        let (bx, by, bz) = (j.d_beta[off], j.d_beta[off + 1], j.d_beta[off + 2]);
        let (tx, ty, tz) = (j.d_theta[off], j.d_theta[off + 1], j.d_theta[off + 2]);
        let rows = [
            [0.0, tx, -bx / ct],
            [-cz, ty, -(by - cz * st) / ct],
            [cy, tz, -(bz + cy * st) / ct],
        ];
        for (r, row) in rows.iter().enumerate() {
            for (col, v) in row.iter().enumerate() {
                m[(off + r, 3 + col)] = q * bb * v;
            }
        }
    }
    m
}

/// Eqs (102)–(103), from given Gw coefficients and derivatives:
/// $`A_{\dot\Delta,Gw} = [\,A_{\dot\Delta Xu}\ A_{\dot\Delta Yv}\ A_{\dot\Delta Zw}\ 0\ 0\ 0\,]`$ with
/// $`[A_{\dot\Delta Xu}\ A_{\dot\Delta Yv}\ A_{\dot\Delta Zw}] = -A_{b,Gw}(\chi_{i,j} = 1)`$ of eq. (90).
pub fn a_deltadot_gw_from_jet(s: &Setting, j: &Jet) -> Matrix6<f64> {
    let ab = a_b_gw_from_jet(s, j);
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<6, 3>(0, 0).copy_from(&(-ab));
    m
}
