//! Costa's 3D skew-wind buffeting: forces that depend on the bridge's own motion
//! (thesis Sections 3.4 and 3.5.2, eqs 61–72 and 91–103).
//!
//! **Non-linear definition** (eqs 61–72, 91–93). The element is displaced by
//! $`\Delta_{Gw} = [\Delta_{Xu}, \Delta_{Yv}, \Delta_{Zw}, \Delta_{rXu}, \Delta_{rYv}, \Delta_{rZw}]^T`$
//! (eq. 99) and moves with $`\dot\Delta_{Gw}`$ (eq. 100). The relative turbulence is
//! $`\tilde{\tilde u} = u - \dot\Delta_{Xu}`$, … (eqs 61–63), the relative wind
//! $`\tilde{\tilde U}_{Gw} = [U + \tilde{\tilde u}, \tilde{\tilde v}, \tilde{\tilde w}]^T`$ (eq. 65), seen
//! from the rotated element
//! $`\tilde{\tilde U}_{Ls\approx} = T_{Ls\approx Ls}\,T_{LsGw}\,\tilde{\tilde U}_{Gw}`$ (eq. 66), with exact
//! $`\tilde{\tilde\beta}`$, $`\tilde{\tilde\theta}`$, $`\tilde{\tilde U}`$ (eqs 64, 69, 70; β by the atan2 form).
//! The force per unit length is
//! ```math
//! \tilde{\tilde f}_{ad,Gw} = T_{GwLw\approx}\,\tfrac12\rho\tilde{\tilde U}^2\boldsymbol B\,
//! \tilde{\tilde C}_{Lw\approx},\qquad
//! T_{GwLw\approx} = T_{GwLs}\,T_{LsLs\approx}\,T_{Ls\approx Lw\approx}
//! \qquad\text{(eqs 91–93)}
//! ```
//! and $`\tilde{\tilde f}_{b,Gw} = \tilde{\tilde f}_{ad,Gw} - f_{mean,Gw}`$ (eq. 98, left side).
//!
//! The relative wind, the element rotation and this force are the shared kernel's
//! ([`crate::formulation::kinematics::relative`], [`crate::formulation::kinematics::rotation`],
//! [`crate::formulation::kinematics::quasi_steady`]); this module holds Costa's printed linear
//! forms of it and the AD Jacobians they are audited against.
//!
//! **Printed linear forms** (eqs 94–103):
//! ```math
//! \tilde{\tilde f}_{b,Gw} \approx \tilde f_{b,Gw} + A_{\Delta,Gw}\Delta_{Gw} + A_{\dot\Delta,Gw}\dot\Delta_{Gw}
//! ```
//! (eq. 98).

use super::{a_b_gw_printed, Setting};
use crate::error::Result;
use crate::formulation::kinematics::{
    a_delta_gw_from_jet, c_gw_jet, mean_force_gw, motion_force_gw_eq91, Rotation,
};
use crate::scalar::{c, jacobian, Real};
pub use crate::setting::Motion;
use nalgebra::{Matrix6, SVector, Vector6};
use num_dual::DualSVec64;

/// Eq. (98), left side, exact: $`\tilde{\tilde f}_{b,Gw} = \tilde{\tilde f}_{ad,Gw} - f_{mean,Gw}`$
/// (eqs 91–93 and 78), with the rotation-vector parametrisation.
pub fn motion_buffeting_force_gw<D: Real>(s: &Setting, m: &Motion<D>) -> Result<Vector6<D>> {
    motion_buffeting_force_gw_with(s, m, Rotation::Vector)
}

/// [`motion_buffeting_force_gw`] with a chosen rotation parametrisation.
pub fn motion_buffeting_force_gw_with<D: Real>(
    s: &Setting,
    m: &Motion<D>,
    rot: Rotation,
) -> Result<Vector6<D>> {
    let mean = mean_force_gw(s)?;
    Ok(motion_force_gw_eq91(s, m, rot)? - mean.map(c::<D>))
}

/// $`A_{\Delta,Gw} = \partial\tilde{\tilde f}_{b,Gw}/\partial\Delta_{Gw}`$ at rest, by forward-mode AD
/// (6 seeded columns).
pub fn a_delta_gw_jacobian(s: &Setting) -> Result<Matrix6<f64>> {
    a_delta_gw_jacobian_with(s, Rotation::Vector)
}

/// [`a_delta_gw_jacobian`] with a chosen rotation parametrisation.
pub fn a_delta_gw_jacobian_with(s: &Setting, rot: Rotation) -> Result<Matrix6<f64>> {
    let (_, j) = jacobian::<6, 6, _>(
        |d: SVector<DualSVec64<6>, 6>| {
            motion_buffeting_force_gw_with(s, &Motion::displaced(d), rot)
        },
        &SVector::<f64, 6>::zeros(),
    )?;
    Ok(j)
}

/// $`A_{\dot\Delta,Gw} = \partial\tilde{\tilde f}_{b,Gw}/\partial\dot\Delta_{Gw}`$ at rest, by forward-mode AD.
pub fn a_deltadot_gw_jacobian(s: &Setting) -> Result<Matrix6<f64>> {
    let (_, j) = jacobian::<6, 6, _>(
        |d: SVector<DualSVec64<6>, 6>| motion_buffeting_force_gw(s, &Motion::moving(d)),
        &SVector::<f64, 6>::zeros(),
    )?;
    Ok(j)
}

/// Eq. (101), as printed: $`A_{\Delta,Gw} = [\,0\ 0\ 0\ A_{\Delta rXu}\ A_{\Delta rYv}\ A_{\Delta rZw}\,]`$,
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
/// the closed form [`a_delta_gw_from_jet`] at $`C_{Gw}`$ and its derivatives from eqs (85)–(87).
pub fn a_delta_gw_printed(s: &Setting) -> Result<Matrix6<f64>> {
    Ok(a_delta_gw_from_jet(s, &c_gw_jet(s)?))
}

/// Eqs (102)–(103), as printed:
/// $`A_{\dot\Delta,Gw} = [\,A_{\dot\Delta Xu}\ A_{\dot\Delta Yv}\ A_{\dot\Delta Zw}\ 0\ 0\ 0\,]`$ with
/// $`[A_{\dot\Delta Xu}\ A_{\dot\Delta Yv}\ A_{\dot\Delta Zw}] = -A_{b,Gw}(\chi_{i,j} = 1)`$ of eq. (90).
pub fn a_deltadot_gw_printed(s: &Setting) -> Result<Matrix6<f64>> {
    let ab = a_b_gw_printed(s)?;
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<6, 3>(0, 0).copy_from(&(-ab));
    Ok(m)
}

/// Eq. (98), the printed linear force:
/// $`\tilde{\tilde f}_{b,Gw} \approx A_{b,Gw}\,a_{Gw} + A_{\Delta,Gw}\Delta_{Gw} + A_{\dot\Delta,Gw}\dot\Delta_{Gw}`$
/// (eqs 90, 101–103).
pub fn motion_buffeting_force_linear(s: &Setting, m: &Motion<f64>) -> Result<Vector6<f64>> {
    Ok(a_b_gw_printed(s)? * m.a
        + a_delta_gw_printed(s)? * m.delta
        + a_deltadot_gw_printed(s)? * m.delta_dot)
}
