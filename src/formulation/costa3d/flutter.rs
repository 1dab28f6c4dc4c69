//! Costa's closed-form quasi-static flutter derivatives (thesis eqs 109–117), at his
//! coefficients; the closed form itself is the kernel's
//! ([`crate::formulation::kinematics::flutter`]). (The classic normal-wind derivatives of
//! Ch. 2, eq. 39, that they reduce to at β = θ = 0 are with the normal-wind formulation,
//! [`crate::formulation::normal::classic_normal_wind`], and the reduction is a relation check,
//! [`crate::formulation::relations`].)
//!
//! The derivatives of any formulation by AD of its non-linear force are
//! [`crate::flutter::derivatives_jacobian`]; these are the printed forms the audit compares
//! them with ([`super::flutter_checks`]).

use super::motion::{a_delta_gw_printed, a_deltadot_gw_printed};
use crate::error::Result;
use crate::formulation::kinematics::{c_gw_jet, closed_form_from_jet};
use crate::formulation::scanlan::{extract, to_ls, FlutterDerivatives};
use crate::setting::Setting;

/// The derivatives extracted from the printed $`A_{\Delta,Gw}`$, $`A_{\dot\Delta,Gw}`$ (eqs 101–103)
/// by eqs 104–108.
pub fn derivatives_from_printed_matrices(s: &Setting) -> Result<FlutterDerivatives> {
    let ad = to_ls(&a_delta_gw_printed(s)?, &s.wind);
    let add = to_ls(&a_deltadot_gw_printed(s)?, &s.wind);
    Ok(extract(&ad, &add, s.section, s.wind.u()))
}

/// Eqs (109)–(117) as printed (k-free, thesis convention): the closed form
/// [`closed_form_from_jet`] (where the 18 entries are written out), with $`P_i^*`$, $`H_i^*`$, $`A_i^*`$ for
/// $`i = 2, 4, 6`$ set to 0 as the thesis states; $`C_{Gw}`$ and its derivatives from eqs 85–87.
pub fn derivatives_closed_form(s: &Setting) -> Result<FlutterDerivatives> {
    Ok(closed_form_from_jet(
        s.wind.beta(),
        s.wind.theta(),
        &c_gw_jet(s)?,
    ))
}
