//! The relative wind seen by a moving, rotated element (thesis Sec. 3.4, eqs 61–70, 92–97).
//!
//! The element is displaced by
//! $`\Delta_{Gw} = [\Delta_{Xu}, \Delta_{Yv}, \Delta_{Zw}, \Delta_{rXu}, \Delta_{rYv}, \Delta_{rZw}]^T`$
//! (eq. 99) and moves with $`\dot\Delta_{Gw}`$ (eq. 100). The relative turbulence is
//! $`\tilde{\tilde u} = u - \dot\Delta_{Xu}`$, … (eqs 61–63), the relative wind
//! $`\tilde{\tilde U}_{Gw} = [U + \tilde{\tilde u}, \tilde{\tilde v}, \tilde{\tilde w}]^T`$ (eq. 65), seen
//! from the rotated element ([`super::rotation`])
//! $`\tilde{\tilde U}_{Ls\approx} = T_{Ls\approx Ls}\,T_{LsGw}\,\tilde{\tilde U}_{Gw}`$ (eq. 66), with exact
//! $`\tilde{\tilde\beta}`$, $`\tilde{\tilde\theta}`$, $`\tilde{\tilde U}`$ (eqs 64, 69, 70; β by the atan2 form)
//! and the rotated wind axes
//! $`T_{GwLw\approx} = T_{GwLs}\,T_{LsLs\approx}\,T_{Ls\approx Lw\approx}`$ (eqs 92–93). Their
//! first-order forms as the thesis prints them (eqs 94–97) sit next to the exact ones:
//! ```math
//! \tilde{\tilde\beta} \approx \beta + \frac{\tilde{\tilde v}}{U\cos\theta} - \frac{\Delta_{rZw}}{\cos\theta},\qquad
//! \tilde{\tilde\theta} \approx \theta + \frac{\tilde{\tilde w}}{U} + \Delta_{rYv},\qquad
//! \tilde{\tilde U}^2 \approx U^2 + 2U\tilde{\tilde u} .
//! ```

use super::rotation::{rotation_ls, t_lsd_ls, Rotation};
use crate::error::Result;
use crate::frames::{angles_from_wind, t_ls_lw, WindAngles};
use crate::scalar::{c, Real};
use crate::setting::{Motion, Setting};
use nalgebra::{Matrix3, Vector3};

/// Eqs (61)–(63), (65): $`\tilde{\tilde U}_{Gw} = [U + u - \dot\Delta_{Xu},\ v - \dot\Delta_{Yv},\ w - \dot\Delta_{Zw}]^T`$.
pub fn relative_wind_gw<D: Real>(s: &Setting, m: &Motion<D>) -> Vector3<D> {
    Vector3::new(
        c::<D>(s.wind.u()) + m.a[0] - m.delta_dot[0],
        m.a[1] - m.delta_dot[1],
        m.a[2] - m.delta_dot[2],
    )
}

/// Eq. (66): $`\tilde{\tilde U}_{Ls\approx} = T_{Ls\approx Ls}\,T_{LsGw}\,\tilde{\tilde U}_{Gw}`$.
pub fn relative_wind_lsd<D: Real>(s: &Setting, m: &Motion<D>, rot: Rotation) -> Vector3<D> {
    t_lsd_ls(&rotation_ls(s, m), rot) * (s.wind.t_ls_gw().map(c::<D>) * relative_wind_gw(s, m))
}

/// Eqs (64), (69), (70): exact $`\tilde{\tilde\beta}`$, $`\tilde{\tilde\theta}`$, $`\tilde{\tilde U}`$ of the
/// relative wind in the rotated element (β~~ by the atan2 form).
pub fn relative_angles<D: Real>(
    s: &Setting,
    m: &Motion<D>,
    rot: Rotation,
) -> Result<WindAngles<D>> {
    angles_from_wind(&relative_wind_lsd(s, m, rot))
}

/// Eq. (94), as printed:
/// $`\tilde{\tilde\beta} \approx \beta + \dfrac{\tilde{\tilde v}}{U\cos\theta} - \dfrac{\Delta_{rZw}}{\cos\theta}`$.
pub fn beta_tt_linear<D: Real>(s: &Setting, m: &Motion<D>) -> D {
    let ct = s.wind.theta().cos();
    let v = m.a[1] - m.delta_dot[1];
    c::<D>(s.wind.beta()) + v / (s.wind.u() * ct) - m.delta[5] / ct
}

/// Eq. (95), as printed: $`\tilde{\tilde\theta} \approx \theta + \dfrac{\tilde{\tilde w}}{U} + \Delta_{rYv}`$.
pub fn theta_tt_linear<D: Real>(s: &Setting, m: &Motion<D>) -> D {
    let w = m.a[2] - m.delta_dot[2];
    c::<D>(s.wind.theta()) + w / s.wind.u() + m.delta[4]
}

/// Eqs (92)–(93), exact: $`T_{GwLw\approx} = T_{GwLs}\,T_{LsLs\approx}\,T_{Ls\approx Lw\approx}`$ with
/// $`T_{Ls\approx Lw\approx} = (R_Y(\tilde{\tilde\theta})R_Z(-\tilde{\tilde\beta}-\pi/2))^T`$.
pub fn t_gw_lwd_exact<D: Real>(s: &Setting, m: &Motion<D>, rot: Rotation) -> Result<Matrix3<D>> {
    let ang = relative_angles(s, m, rot)?;
    let t_ls_lsd = t_lsd_ls(&rotation_ls(s, m), rot).transpose();
    Ok(s.wind.t_gw_ls().map(c::<D>) * t_ls_lsd * t_ls_lw(ang.beta, ang.theta))
}

/// Eq. (96), as printed (with $`\tilde{\tilde v}/U \to \bar v`$, $`\tilde{\tilde w}/U \to \bar w`$):
/// ```math
/// T_{GwLw\approx} \approx \begin{bmatrix}
/// 1 & -\bar v & -\bar w\\
/// \bar v & 1 & -\Delta_{rXu} + (\Delta_{rZw} - \bar v)\tan\theta\\
/// \bar w & \Delta_{rXu} + (\bar v - \Delta_{rZw})\tan\theta & 1 \end{bmatrix}.
/// ```
pub fn t_gw_lwd_linear<D: Real>(s: &Setting, m: &Motion<D>) -> Matrix3<D> {
    let uu = s.wind.u();
    let tt = s.wind.theta().tan();
    let v = (m.a[1] - m.delta_dot[1]) / uu;
    let w = (m.a[2] - m.delta_dot[2]) / uu;
    let (rx, rz) = (m.delta[3], m.delta[5]);
    let o = c::<D>(1.0);
    Matrix3::new(
        o,
        -v,
        -w,
        v,
        o,
        -rx + (rz - v) * tt,
        w,
        rx + (v - rz) * tt,
        o,
    )
}

/// Eq. (64), exact: $`\tilde{\tilde U}^2 = (U + \tilde{\tilde u})^2 + \tilde{\tilde v}^2 + \tilde{\tilde w}^2`$.
pub fn u2_tt_exact<D: Real>(s: &Setting, m: &Motion<D>) -> D {
    let w = relative_wind_gw(s, m);
    w[0] * w[0] + w[1] * w[1] + w[2] * w[2]
}

/// Eq. (97), as printed: $`\tilde{\tilde U}^2 \approx U^2 + 2U\tilde{\tilde u}`$.
pub fn u2_tt_linear<D: Real>(s: &Setting, m: &Motion<D>) -> D {
    let uu = s.wind.u();
    c::<D>(uu * uu) + (m.a[0] - m.delta_dot[0]) * (2.0 * uu)
}
