//! The exact quasi-steady force of the instantaneous and the relative wind (thesis
//! eqs 73–78 and 91–93): the non-linear force every quasi-steady theory of the crate
//! linearises, approximates or is fed to.
//!
//! At rest, with the instantaneous wind of [`super::wind`],
//! ```math
//! \tilde f_{ad,Gw} = T_{GwLs}\,\tfrac12\rho\tilde U^2\boldsymbol B\, C_{Ls}(\tilde\beta,\tilde\theta)
//! = T_{GwLw\sim}\,\tfrac12\rho\tilde U^2\boldsymbol B\, C_{Lw\sim}(\tilde\beta,\tilde\theta)
//! \qquad\text{(eqs 73, 74)};
//! ```
//! moving, with the relative wind of [`super::relative`] seen from the rotated element,
//! ```math
//! \tilde{\tilde f}_{ad,Gw} = T_{GwLw\approx}\,\tfrac12\rho\tilde{\tilde U}^2\boldsymbol B\,
//! \tilde{\tilde C}_{Lw\approx},\qquad
//! T_{GwLw\approx} = T_{GwLs}\,T_{LsLs\approx}\,T_{Ls\approx Lw\approx}
//! \qquad\text{(eqs 91–93)}.
//! ```
//! costa3d's force is [`motion_force_gw`]; the cosine rule feeds it other coefficients, and
//! Zhu's force adds it for the element's motion ([`crate::formulation::zhu`]).

use super::relative::{relative_angles, relative_wind_gw, t_gw_lwd_exact};
use super::rotation::{rotation_ls, rotation_vector_matrix, t_lsd_ls, Rotation};
use super::wind::instantaneous_angles;
use crate::coefficients::{c_ls, c_lw};
use crate::error::Result;
use crate::frames::{angles_from_wind, apply, apply6, block6, t_gw_lw};
use crate::scalar::{c, Real};
use crate::setting::{Motion, Setting};
use nalgebra::{Vector3, Vector6};

/// Eq. (73): $`\tilde f_{ad,Gw} = T_{GwLs}\,\tfrac12\rho\tilde U^2\boldsymbol B\, C_{Ls}(\tilde\beta,\tilde\theta)`$.
pub fn aero_force_gw_eq73<D: Real>(s: &Setting, a: &Vector3<D>) -> Result<Vector6<D>> {
    let ang = instantaneous_angles(s, a)?;
    let q = ang.speed * ang.speed * (0.5 * s.section.rho());
    let f_ls = s.section.scale_b(&c_ls(s.model, ang.beta, ang.theta)?) * q;
    Ok(apply6(&s.wind.t_gw_ls(), &f_ls))
}

/// Eq. (74): $`\tilde f_{ad,Gw} = T_{GwLw\sim}\,\tfrac12\rho\tilde U^2\boldsymbol B\, C_{Lw\sim}(\tilde\beta,\tilde\theta)`$,
/// with $`T_{GwLw\sim}`$ by eqs (75)–(76).
pub fn aero_force_gw_eq74<D: Real>(s: &Setting, a: &Vector3<D>) -> Result<Vector6<D>> {
    let ang = instantaneous_angles(s, a)?;
    let q = ang.speed * ang.speed * (0.5 * s.section.rho());
    let t = t_gw_lw(&s.wind.t_gw_ls().map(c::<D>), ang.beta, ang.theta);
    let f_lw = s.section.b_matrix::<D>() * c_lw(s.model, ang.beta, ang.theta)? * q;
    Ok(block6(&t) * f_lw)
}

/// Eq. (78), mean part: $`f_{mean,Gw} = \tfrac12\rho U^2\boldsymbol B\, C_{Gw}(\beta,\theta)`$.
pub fn mean_force_gw(s: &Setting) -> Result<Vector6<f64>> {
    let uu = s.wind.u();
    let cg = crate::coefficients::c_gw(s.model, s.wind.beta(), s.wind.theta())?;
    Ok(s.section.b_matrix::<f64>() * cg * (0.5 * s.section.rho() * uu * uu))
}

/// Eqs (91)–(93):
/// ```math
/// \tilde{\tilde f}_{ad,Gw} = T_{GwLw\approx}\,\tfrac12\rho\tilde{\tilde U}^2\boldsymbol B\, \tilde{\tilde C}_{Lw\approx}(\tilde{\tilde\beta},\tilde{\tilde\theta})
/// ```
/// , with
/// $`\tilde{\tilde C}_{Lw\approx} = T_{Lw\approx Ls\approx}\,C_{Ls}(\tilde{\tilde\beta},\tilde{\tilde\theta})`$ (eq. 77's form).
pub fn motion_force_gw_eq91<D: Real>(
    s: &Setting,
    m: &Motion<D>,
    rot: Rotation,
) -> Result<Vector6<D>> {
    let ang = relative_angles(s, m, rot)?;
    let q = ang.speed * ang.speed * (0.5 * s.section.rho());
    let t = t_gw_lwd_exact(s, m, rot)?;
    let f_lw = s.section.b_matrix::<D>() * c_lw(s.model, ang.beta, ang.theta)? * q;
    Ok(block6(&t) * f_lw)
}

/// The same force through the rotated element's own system:
/// ```math
/// \tilde{\tilde f}_{ad,Gw} = T_{GwLs}\,T_{LsLs\approx}\,\tfrac12\rho\tilde{\tilde U}^2\boldsymbol B\, C_{Ls}(\tilde{\tilde\beta},\tilde{\tilde\theta})
/// ```
/// (eqs 91–92 with $`T_{Ls\approx Lw\approx}\,T_{Lw\approx Ls\approx} = I`$).
pub fn motion_force_gw_lsd<D: Real>(
    s: &Setting,
    m: &Motion<D>,
    rot: Rotation,
) -> Result<Vector6<D>> {
    let ang = relative_angles(s, m, rot)?;
    let q = ang.speed * ang.speed * (0.5 * s.section.rho());
    let t_ls_lsd = t_lsd_ls(&rotation_ls(s, m), rot).transpose();
    let t = s.wind.t_gw_ls().map(c::<D>) * t_ls_lsd;
    let f_lsd = s.section.b_matrix::<D>() * c_ls(s.model, ang.beta, ang.theta)? * q;
    Ok(block6(&t) * f_lsd)
}

/// The force of eqs (91)–(93) in the rotated element's own system, as
/// [`motion_force_gw_lsd`] with the rotation vector, computed with the fewest dual-number
/// operations (constant transformations applied entry-wise, $`\tilde{\tilde U}^2`$ from the
/// relative wind in Gw, where rotations leave it unchanged): the force every consumer of
/// the formulation interface differentiates.
/// ```math
/// \tilde{\tilde f}_{ad,Gw} = T_{GwLs}\,R\,\tfrac12\rho\lVert\tilde{\tilde U}_{Gw}\rVert^2\boldsymbol B\,
/// C_{Ls}(\tilde{\tilde\beta},\tilde{\tilde\theta}),\qquad R = \exp([\Delta_{r,Ls}]_\times) = T_{LsLs\approx}.
/// ```
pub fn motion_force_gw<D: Real>(s: &Setting, m: &Motion<D>) -> Result<Vector6<D>> {
    let t_ls_gw = s.wind.t_ls_gw();
    let r = rotation_vector_matrix(&apply(&t_ls_gw, &m.rotation_gw()));
    let u_gw = relative_wind_gw(s, m);
    let u_lsd = r.transpose() * apply(&t_ls_gw, &u_gw);
    let ang = angles_from_wind(&u_lsd)?;
    let q = u_gw.dot(&u_gw) * (0.5 * s.section.rho());
    let f = s.section.scale_b(&c_ls(s.model, ang.beta, ang.theta)?) * q;
    let f_ls = r * Vector3::new(f[0], f[1], f[2]);
    let m_ls = r * Vector3::new(f[3], f[4], f[5]);
    let t_gw_ls = s.wind.t_gw_ls();
    let (fg, mg) = (apply(&t_gw_ls, &f_ls), apply(&t_gw_ls, &m_ls));
    Ok(Vector6::new(fg[0], fg[1], fg[2], mg[0], mg[1], mg[2]))
}
