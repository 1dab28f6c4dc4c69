//! The instantaneous wind seen by an element at rest (thesis Sec. 3.3, eqs 51–60, 75–76,
//! 80–83).
//!
//! With the turbulence $`a_{Gw} = [u, v, w]^T`$ the instantaneous wind is
//! $`\tilde U_{Gw} = [U+u, v, w]^T`$ (eq. 51), in the element's system
//! $`\tilde U_{Ls} = T_{LsGw}\tilde U_{Gw}`$ (eq. 53), with exact $`\tilde\beta`$, $`\tilde\theta`$,
//! $`\tilde U`$ from it (eqs 57, 59, 60) and the instantaneous wind axes
//! $`T_{GwLw\sim} = T_{GwLs}\,T_{LsLw\sim}(\tilde\beta,\tilde\theta)`$ (eqs 75–76). Their first-order
//! forms as the thesis prints them (eqs 80–83) sit next to the exact ones:
//! ```math
//! \tilde\beta \approx \beta + \frac{v}{U\cos\theta},\qquad
//! \tilde\theta \approx \theta + \frac{w}{U},\qquad
//! \tilde U^2 \approx U^2 + 2Uu .
//! ```
//! The audit checks that the printed forms are the exact ones' linearisations
//! (`costa3d.beta_t`, `costa3d.theta_t`, `costa3d.T_GwLw`, `costa3d.U2`).

use crate::error::Result;
use crate::frames::{angles_from_wind, apply, t_gw_lw, WindAngles};
use crate::scalar::{c, Real};
use crate::setting::Setting;
use nalgebra::{Matrix3, Vector3};

/// Eqs (51), (53): $`\tilde U_{Ls} = T_{LsGw}\,[U+u, v, w]^T`$.
pub fn wind_ls<D: Real>(s: &Setting, a: &Vector3<D>) -> Vector3<D> {
    let u_gw = Vector3::new(a[0] + c::<D>(s.wind.u()), a[1], a[2]);
    apply(&s.wind.t_ls_gw(), &u_gw)
}

/// Eqs (55), (57), (59), (60): exact $`\tilde\beta`$, $`\tilde\theta`$ and $`\tilde U`$
/// (β~ by the atan2 form, with exact derivatives at ±90° and 180°).
pub fn instantaneous_angles<D: Real>(s: &Setting, a: &Vector3<D>) -> Result<WindAngles<D>> {
    angles_from_wind(&wind_ls(s, a))
}

/// Eq. (80), as printed: $`\tilde\beta \approx \beta + \dfrac{v}{U\cos\theta}`$.
pub fn beta_linear<D: Real>(s: &Setting, a: &Vector3<D>) -> D {
    c::<D>(s.wind.beta()) + a[1] / (s.wind.u() * s.wind.theta().cos())
}

/// Eq. (81), as printed: $`\tilde\theta \approx \theta + \dfrac{w}{U}`$.
pub fn theta_linear<D: Real>(s: &Setting, a: &Vector3<D>) -> D {
    c::<D>(s.wind.theta()) + a[2] / s.wind.u()
}

/// Eqs (75)–(76), exact: $`T_{GwLw\sim} = T_{GwLs}\,T_{LsLw\sim}(\tilde\beta,\tilde\theta)`$.
pub fn t_gw_lw_exact<D: Real>(s: &Setting, a: &Vector3<D>) -> Result<Matrix3<D>> {
    let ang = instantaneous_angles(s, a)?;
    Ok(t_gw_lw(&s.wind.t_gw_ls().map(c::<D>), ang.beta, ang.theta))
}

/// Eq. (82), as printed:
/// ```math
/// T_{GwLw\sim} \approx \begin{bmatrix}
/// 1 & -\frac{v}{U} & -\frac{w}{U}\\
/// \frac{v}{U} & 1 & -\frac{v\tan\theta}{U}\\
/// \frac{w}{U} & \frac{v\tan\theta}{U} & 1 \end{bmatrix}.
/// ```
pub fn t_gw_lw_linear<D: Real>(s: &Setting, a: &Vector3<D>) -> Matrix3<D> {
    let uu = s.wind.u();
    let tt = s.wind.theta().tan();
    let (v, w) = (a[1] / uu, a[2] / uu);
    let o = c::<D>(1.0);
    Matrix3::new(o, -v, -w, v, o, -v * tt, w, v * tt, o)
}

/// Eq. (60), exact: $`\tilde U^2 = (U+u)^2 + v^2 + w^2`$.
pub fn u2_exact<D: Real>(s: &Setting, a: &Vector3<D>) -> D {
    let x = a[0] + c::<D>(s.wind.u());
    x * x + a[1] * a[1] + a[2] * a[2]
}

/// Eq. (83), as printed: $`\tilde U^2 \approx U^2 + 2Uu`$.
pub fn u2_linear<D: Real>(s: &Setting, a: &Vector3<D>) -> D {
    let uu = s.wind.u();
    c::<D>(uu * uu) + a[0] * (2.0 * uu)
}
