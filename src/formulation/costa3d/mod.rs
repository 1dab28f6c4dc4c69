//! Costa's 3D skew-wind buffeting: forces due to turbulence
//! (thesis Section 3.5.1, eqs 73–90).
//!
//! **Non-linear definition** (eqs 51–60, 73–78). With the turbulence
//! $`a_{Gw} = [u, v, w]^T`$ the instantaneous wind is $`\tilde U_{Gw} = [U+u, v, w]^T`$ (eq. 51),
//! in the element's system $`\tilde U_{Ls} = T_{LsGw}\tilde U_{Gw}`$ (eq. 53), with exact
//! $`\tilde\beta`$, $`\tilde\theta`$, $`\tilde U`$ from it (eqs 57, 59, 60). The force per unit length is
//! ```math
//! \tilde f_{ad,Gw} = T_{GwLs}\,\tfrac12\rho\tilde U^2\boldsymbol B\, C_{Ls}(\tilde\beta,\tilde\theta)
//! = T_{GwLw\sim}\,\tfrac12\rho\tilde U^2\boldsymbol B\, C_{Lw\sim}(\tilde\beta,\tilde\theta)
//! \qquad\text{(eqs 73, 74)}
//! ```
//! and the buffeting part is $`\tilde f_{b,Gw} = \tilde f_{ad,Gw} - \tfrac12\rho U^2\boldsymbol B C_{Gw}`$ (eq. 78).
//!
//! The wind and the force are the shared kernel's ([`super::kinematics`]: [`super::kinematics::wind`],
//! [`super::kinematics::quasi_steady`]); this module holds what is Costa's own: the formulation,
//! its printed linear forms and their audit.
//!
//! **Printed linear forms** (eqs 80–84, 90): $`\tilde f_{b,Gw} \approx A_{b,Gw}\, a_{Gw}`$ with
//! $`A_{b,Gw}`$ of eq. (90) at all admittances χ = 1.
//!
//! The audit ([`checks`]) compares the AD Jacobians of the non-linear forms at $`a = 0`$
//! with every printed form.

pub mod checks;
pub mod flutter;
pub mod flutter_checks;
pub mod motion;
pub mod motion_checks;

use super::kinematics::{
    a_b_gw_from_jet, aero_force_gw_eq73, beta_linear, c_gw_jet, instantaneous_angles,
    mean_force_gw, theta_linear,
};
use super::{
    ActiveInputs, CoefficientInput, Equations, FlutterDerivatives, Form, Formulation, Info, Motion,
    SelfExcited, Setting,
};
use crate::check::Check;
use crate::coefficients::c_lw;
use crate::error::Result;
use crate::scalar::{c, jacobian, Real};
use nalgebra::{Matrix6x3, SVector, Vector3, Vector6};
use num_dual::DualSVec64;

/// Eq. (77) at the instantaneous angles, exact: $`C_{Lw\sim}(\tilde\beta, \tilde\theta)`$.
pub fn c_lw_exact<D: Real>(s: &Setting, a: &Vector3<D>) -> Result<Vector6<D>> {
    let ang = instantaneous_angles(s, a)?;
    c_lw(s.model, ang.beta, ang.theta)
}

/// Eq. (84), as printed, with eqs (80)–(81) for the angle increments:
/// $`\tilde C_{Lw\sim} \approx C_{Gw} + C'_{Gw,\beta}\,\Delta\tilde\beta + C'_{Gw,\theta}\,\Delta\tilde\theta`$.
pub fn c_lw_linear<D: Real>(s: &Setting, a: &Vector3<D>) -> Result<Vector6<D>> {
    let j = c_gw_jet(s)?;
    let db = beta_linear(s, a) - c::<D>(s.wind.beta());
    let dt = theta_linear(s, a) - c::<D>(s.wind.theta());
    Ok(Vector6::from_fn(|k, _| {
        c::<D>(j.c[k]) + db * j.d_beta[k] + dt * j.d_theta[k]
    }))
}

/// Eq. (78): $`\tilde f_{b,Gw} = \tilde f_{ad,Gw} - f_{mean,Gw}`$, exact (non-linear) in $`a_{Gw}`$.
pub fn buffeting_force_gw<D: Real>(s: &Setting, a: &Vector3<D>) -> Result<Vector6<D>> {
    let mean = mean_force_gw(s)?;
    Ok(aero_force_gw_eq73(s, a)? - mean.map(c::<D>))
}

/// $`\partial\tilde f_{b,Gw}/\partial a_{Gw}`$ at $`a = 0`$ by forward-mode AD of [`buffeting_force_gw`].
pub fn a_b_gw_jacobian(s: &Setting) -> Result<Matrix6x3<f64>> {
    let (_, j) = jacobian::<3, 6, _>(
        |a: SVector<DualSVec64<3>, 3>| buffeting_force_gw(s, &a),
        &SVector::<f64, 3>::zeros(),
    )?;
    Ok(j)
}

/// Eq. (90), as printed, with all admittances χ = 1: the closed form
/// [`a_b_gw_from_jet`] (where its matrix is written out) at $`C_{Gw}`$ and its derivatives
/// from eqs (85)–(87) ([`c_gw_jet`]).
pub fn a_b_gw_printed(s: &Setting) -> Result<Matrix6x3<f64>> {
    let j = c_gw_jet(s)?;
    Ok(a_b_gw_from_jet(s, &j))
}

/// Costa's 3D skew-wind formulation (thesis Sec. 3.5).
#[derive(Clone, Copy, Debug, Default)]
pub struct Costa3d;

/// The instance in [`crate::formulation::ALL`].
pub static COSTA3D: Costa3d = Costa3d;

static INFO: Info = Info {
    id: "costa3d",
    variant_of: None,
    title: "Costa's 3D skew-wind buffeting theory",
    source: "costa2023",
    citation: "B. M. Costa, Skew wind buffeting of long-span bridges (PhD thesis, NTNU, 2023), \
               Sec. 3.5, eqs 73-103; flutter derivatives eqs 104-117",
    native_system: "Gw",
    reference:
        "the non-linear force of eqs 61-72, 91-93: 1/2 rho U~~^2 B C_Ls(beta~~, theta~~) of the \
                relative wind seen from the displaced element, rotated to Gw (element rotation by \
                its rotation vector)",
    domain: "every mean wind: beta in ]-180, 180] deg, theta in ]-90, 90[ deg",
    coefficients: CoefficientInput::Bivariate,
    self_excited: SelfExcited::Modelled,
    inputs: ActiveInputs::QuasiStatic,
    equations: Equations {
        force: "eqs 61-72, 91-93",
        turbulence: "eqs 73-78",
        a_b: "eq 90",
        a_delta: "eq 101",
        a_deltadot: "eqs 102-103",
        flutter: "eqs 109-117; 0 for i = 2, 4, 6",
    },
};

impl Formulation for Costa3d {
    fn info(&self) -> &Info {
        &INFO
    }
    /// Eqs (91)–(93), in the element's rotated system: [`super::kinematics::motion_force_gw`] (equal to
    /// the eq. 91 form, audit check `costa3d_motion.f_ad_eq91_forms`).
    fn force_gw<D: Real>(&self, s: &Setting, m: &Motion<D>) -> Result<Vector6<D>> {
        super::kinematics::motion_force_gw(s, m)
    }
    /// Eq. (73): [`aero_force_gw_eq73`] (the same force at Δ = Δ̇ = 0, by fewer operations).
    fn turbulence_force_gw<D: Real>(&self, s: &Setting, a: &Vector3<D>) -> Result<Vector6<D>> {
        aero_force_gw_eq73(s, a)
    }
    fn a_b_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6x3<f64>>> {
        Ok(Form::Printed(a_b_gw_printed(s)?))
    }
    fn a_delta_gw_printed(&self, s: &Setting) -> Result<Form<nalgebra::Matrix6<f64>>> {
        Ok(Form::Printed(motion::a_delta_gw_printed(s)?))
    }
    fn a_deltadot_gw_printed(&self, s: &Setting) -> Result<Form<nalgebra::Matrix6<f64>>> {
        Ok(Form::Printed(motion::a_deltadot_gw_printed(s)?))
    }
    fn flutter_printed(&self, s: &Setting) -> Result<Form<FlutterDerivatives>> {
        Ok(Form::Printed(flutter::derivatives_closed_form(s)?))
    }
    fn checks(&self) -> Vec<&'static Check> {
        checks::CHECKS
            .iter()
            .chain(motion_checks::CHECKS)
            .chain(flutter_checks::CHECKS)
            .collect()
    }
}
