//! Audit checks of Costa's 3D motion-dependent forces (eqs 61–72, 91–103).
//!
//! Each check differentiates a non-linear definition exactly (forward-mode AD at rest:
//! no turbulence, no displacement, no velocity) and compares value and Jacobians with the
//! printed linear form. The Jacobians are taken in three passes, with respect to the
//! turbulence $`a_{Gw}`$ (3 columns), $`\Delta_{Gw}`$ (6) and $`\dot\Delta_{Gw}`$ (6), so no dual
//! number carries more than 6 derivatives.

use super::a_b_gw_jacobian;
use super::motion::*;
use crate::check::{rel_err, Check, Measure, Measured, Run, Sample};
use crate::error::Result;
use crate::formulation::kinematics::{
    beta_tt_linear, motion_force_gw, motion_force_gw_eq91, motion_force_gw_lsd, relative_angles,
    t_gw_lwd_exact, t_gw_lwd_linear, t_lsd_ls, t_lsd_ls_eq67, t_lsd_ls_eq68, theta_tt_linear,
    u2_tt_exact, u2_tt_linear, Rotation,
};
use crate::formulation::{at_rest::finite_motion, second_order};
use crate::scalar::{c, jacobian, Real};
use nalgebra::{Matrix3, SVector, Vector3, Vector6};
use num_dual::DualSVec64;

const TOL: f64 = 1e-10;

fn zero3<D: Real>() -> Vector3<D> {
    Vector3::from_element(c::<D>(0.0))
}
fn zero6<D: Real>() -> Vector6<D> {
    Vector6::from_element(c::<D>(0.0))
}

/// Value and the three Jacobians (w.r.t. a, Δ, Δ̇) at rest of a map of the motion,
/// flattened as `[value…, ∂/∂a…, ∂/∂Δ…, ∂/∂Δ̇…]`.
macro_rules! at_rest {
    ($m:literal, |$mo:ident| $body:expr) => {{
        let (v, ja) = jacobian::<3, $m, _>(
            |x: SVector<DualSVec64<3>, 3>| {
                let $mo = Motion {
                    a: x,
                    delta: zero6(),
                    delta_dot: zero6(),
                };
                $body
            },
            &SVector::<f64, 3>::zeros(),
        )?;
        let (_, jd) = jacobian::<6, $m, _>(
            |x: SVector<DualSVec64<6>, 6>| {
                let $mo = Motion {
                    a: zero3(),
                    delta: x,
                    delta_dot: zero6(),
                };
                $body
            },
            &SVector::<f64, 6>::zeros(),
        )?;
        let (_, jdd) = jacobian::<6, $m, _>(
            |x: SVector<DualSVec64<6>, 6>| {
                let $mo = Motion {
                    a: zero3(),
                    delta: zero6(),
                    delta_dot: x,
                };
                $body
            },
            &SVector::<f64, 6>::zeros(),
        )?;
        let mut out: Vec<f64> = v.iter().copied().collect();
        out.extend(ja.iter());
        out.extend(jd.iter());
        out.extend(jdd.iter());
        out
    }};
}

fn flat9<D: Real>(m: &Matrix3<D>) -> SVector<D, 9> {
    SVector::<D, 9>::from_fn(|k, _| m[(k / 3, k % 3)])
}

fn check_beta(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let rot = Rotation::Vector;
    let e = at_rest!(1, |m| Ok::<_, crate::Error>(SVector::<_, 1>::new(
        relative_angles(&st, &m, rot)?.beta
    )));
    let p = at_rest!(1, |m| Ok::<_, crate::Error>(SVector::<_, 1>::new(
        beta_tt_linear(&st, &m)
    )));
    Ok(Some(Measured::printed(rel_err(&p, &e))))
}

fn check_theta(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let rot = Rotation::Vector;
    let e = at_rest!(1, |m| Ok::<_, crate::Error>(SVector::<_, 1>::new(
        relative_angles(&st, &m, rot)?.theta
    )));
    let p = at_rest!(1, |m| Ok::<_, crate::Error>(SVector::<_, 1>::new(
        theta_tt_linear(&st, &m)
    )));
    Ok(Some(Measured::printed(rel_err(&p, &e))))
}

fn check_t_gw_lw(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let rot = Rotation::Vector;
    let e = at_rest!(9, |m| Ok::<_, crate::Error>(flat9(&t_gw_lwd_exact(
        &st, &m, rot
    )?)));
    let p = at_rest!(9, |m| Ok::<_, crate::Error>(flat9(&t_gw_lwd_linear(
        &st, &m
    ))));
    Ok(Some(Measured::printed(rel_err(&p, &e))))
}

fn check_u2(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let e = at_rest!(1, |m| Ok::<_, crate::Error>(SVector::<_, 1>::new(
        u2_tt_exact(&st, &m)
    )));
    let p = at_rest!(1, |m| Ok::<_, crate::Error>(SVector::<_, 1>::new(
        u2_tt_linear(&st, &m)
    )));
    Ok(Some(Measured::printed(rel_err(&p, &e))))
}

/// Value and Jacobian at $`r = 0`$ of a rotation map, flattened.
fn rotation_jet(f: impl Fn(&Vector3<DualSVec64<3>>) -> Matrix3<DualSVec64<3>>) -> Result<Vec<f64>> {
    let (v, j) =
        jacobian::<3, 9, crate::Error>(|r| Ok(flat9(&f(&r))), &SVector::<f64, 3>::zeros())?;
    Ok(v.iter().chain(j.iter()).copied().collect())
}

fn check_eq67() -> Result<Measured> {
    let e = rotation_jet(|r| t_lsd_ls(r, Rotation::Vector))?;
    let p = rotation_jet(t_lsd_ls_eq67)?;
    Ok(Measured::printed(rel_err(&p, &e)))
}

fn check_eq68() -> Result<Measured> {
    let e = rotation_jet(|r| t_lsd_ls(r, Rotation::Vector))?;
    let p = rotation_jet(t_lsd_ls_eq68)?;
    Ok(Measured::printed(rel_err(&p, &e)))
}

fn check_eq91_forms(s: &Sample) -> Result<Option<Measured>> {
    if s.near_seam(0.3 / s.wind.theta().cos()) {
        return Ok(None);
    }
    let st = s.setting();
    let m = finite_motion(s, 1.0);
    let f91 = motion_force_gw_eq91(&st, &m, Rotation::Vector)?;
    let fls = motion_force_gw_lsd(&st, &m, Rotation::Vector)?;
    let fast = motion_force_gw(&st, &m)?;
    Ok(Some(Measured::printed(
        rel_err(f91.as_slice(), fls.as_slice()).max(rel_err(fast.as_slice(), fls.as_slice())),
    )))
}

fn check_a_delta(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let j = a_delta_gw_jacobian(&st)?;
    let p = a_delta_gw_printed(&st)?;
    Ok(Some(Measured::printed(rel_err(p.as_slice(), j.as_slice()))))
}

fn check_a_deltadot(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let j = a_deltadot_gw_jacobian(&st)?;
    let p = a_deltadot_gw_printed(&st)?;
    Ok(Some(Measured::printed(rel_err(p.as_slice(), j.as_slice()))))
}

/// Eq. (103)'s claim, AD against AD: the Δ̇ Jacobian of the motion force equals minus the
/// turbulence Jacobian of the turbulence force (eqs 73–78) in its translational columns
/// and is zero in its rotational ones.
fn check_eq103_claim(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let j = a_deltadot_gw_jacobian(&st)?;
    let ab = a_b_gw_jacobian(&st)?;
    let mut claim = nalgebra::Matrix6::<f64>::zeros();
    claim.fixed_view_mut::<6, 3>(0, 0).copy_from(&(-ab));
    Ok(Some(Measured::printed(rel_err(
        claim.as_slice(),
        j.as_slice(),
    ))))
}

/// The second-order check of eq. 98 ([`crate::formulation::second_order`]): along
/// [`finite_motion`] (turbulence, Δ and Δ̇ together), the remainder of the printed linear
/// force (eqs 90, 101–103) against ½ mᵀHm of the non-linear force.
fn check_second_order(s: &Sample) -> Result<Option<Measured>> {
    if s.near_seam(2.0 * second_order::ANGLE_STEP) {
        return Ok(None);
    }
    let st = s.setting();
    let m = finite_motion(s, 1.0);
    let jp_m = motion_buffeting_force_linear(&st, &m)?;
    let (e, _) = second_order::remainder_error(&super::COSTA3D, &st, &m, &jp_m)?;
    Ok(Some(Measured::printed(e)))
}

/// The Costa 3D motion-dependent-force checks.
pub static CHECKS: &[Check] = &[
    Check {
        id: "costa3d_motion.T_LsLs_eq67",
        source: "costa2023",
        audits: &["67"],
        uses: &[],
        compares: "T_Ls~~Ls by the X-Y-Z chain (eq 67) vs exp(−[Δr_Ls]×) (rotation vector): value and Jacobian at Δr = 0",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::kinematics::rotation::t_lsd_ls_eq67", "formulation::kinematics::rotation::rotation_vector_matrix"],
        run: Run::Once(check_eq67),
    },
    Check {
        id: "costa3d_motion.T_LsLs_eq68",
        source: "costa2023",
        audits: &["68"],
        uses: &[],
        compares: "printed linear T_Ls~~Ls (eq 68) vs exp(−[Δr_Ls]×): value and Jacobian at Δr = 0",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::kinematics::rotation::t_lsd_ls_eq68"],
        run: Run::Once(check_eq68),
    },
    Check {
        id: "costa3d_motion.beta_tt",
        source: "costa2023",
        audits: &["94"],
        uses: &["61", "62", "63", "66", "69"],
        compares: "β~~ (eqs 61–69, atan2 form): value and AD Jacobians w.r.t. a, Δ, Δ̇ at rest vs printed eq 94",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::kinematics::relative::beta_tt_linear", "formulation::kinematics::relative::relative_angles"],
        run: Run::MeanWind(check_beta),
    },
    Check {
        id: "costa3d_motion.theta_tt",
        source: "costa2023",
        audits: &["95"],
        uses: &["66", "70"],
        compares: "θ~~ (eqs 61–70): value and AD Jacobians w.r.t. a, Δ, Δ̇ at rest vs printed eq 95",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::kinematics::relative::theta_tt_linear", "formulation::kinematics::relative::relative_angles"],
        run: Run::MeanWind(check_theta),
    },
    Check {
        id: "costa3d_motion.T_GwLw_tt",
        source: "costa2023",
        audits: &["96"],
        uses: &["72", "92", "93"],
        compares: "T_GwLw~~ = T_GwLs T_LsLs~~ T_Ls~~Lw~~ (eqs 92–93): value and AD Jacobians at rest vs printed eq 96",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::kinematics::relative::t_gw_lwd_linear", "formulation::kinematics::relative::t_gw_lwd_exact"],
        run: Run::MeanWind(check_t_gw_lw),
    },
    Check {
        id: "costa3d_motion.U2_tt",
        source: "costa2023",
        audits: &["97"],
        uses: &["64"],
        compares: "U~~² (eq 64): value and AD Jacobians at rest vs printed U² + 2U u~~ (eq 97)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::kinematics::relative::u2_tt_linear", "formulation::kinematics::relative::u2_tt_exact"],
        run: Run::MeanWind(check_u2),
    },
    Check {
        id: "costa3d_motion.f_ad_eq91_forms",
        source: "costa2023",
        audits: &["91", "92", "93"],
        uses: &["66", "69", "70"],
        compares: "non-linear f~~_ad,Gw via T_GwLw~~ C_Lw~~ (eqs 91–93) vs via T_GwLs T_LsLs~~ C_Ls(β~~,θ~~) (both as written and as the interface computes it), finite motion",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::kinematics::quasi_steady::motion_force_gw_eq91", "formulation::kinematics::quasi_steady::motion_force_gw_lsd", "formulation::kinematics::quasi_steady::motion_force_gw"],
        run: Run::MeanWind(check_eq91_forms),
    },
    Check {
        id: "costa3d_motion.A_delta_Gw",
        source: "costa2023",
        audits: &["101"],
        uses: &["91", "98", "99"],
        compares: "AD Jacobian ∂f~~_b,Gw/∂Δ_Gw at rest (eqs 61–72, 91–93) vs printed A_Δ,Gw (eq 101)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa3d::motion::a_delta_gw_printed", "formulation::costa3d::motion::a_delta_gw_jacobian"],
        run: Run::MeanWind(check_a_delta),
    },
    Check {
        id: "costa3d_motion.A_deltadot_Gw",
        source: "costa2023",
        audits: &["102", "103"],
        uses: &["91", "98", "100"],
        compares: "AD Jacobian ∂f~~_b,Gw/∂Δ̇_Gw at rest vs printed A_Δ̇,Gw = [−A_b,Gw(eq 90, χ = 1) | 0] (eqs 102–103)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa3d::motion::a_deltadot_gw_printed", "formulation::costa3d::motion::a_deltadot_gw_jacobian"],
        run: Run::MeanWind(check_a_deltadot),
    },
    Check {
        id: "costa3d_motion.eq103_claim",
        source: "costa2023",
        audits: &["103"],
        uses: &["78", "91"],
        compares: "AD ∂f~~_b/∂Δ̇ (eqs 91–93) vs −AD ∂f~_b/∂a (eqs 73–78) in the translational columns, 0 in the rotational",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa3d::motion::a_deltadot_gw_jacobian", "formulation::costa3d::a_b_gw_jacobian"],
        run: Run::MeanWind(check_eq103_claim),
    },
    Check {
        id: "costa3d_motion.second_order",
        source: "costa2023",
        audits: &[],
        uses: &["91", "98", "101", "102", "103"],
        compares: "remainder (f~~(εm) − f~~(0) − ε·eq 98 linear force(m) − ε³/6 D³f)/ε² vs ½ mᵀHm (AD, third-order dual along m), m = turbulence, Δ, Δ̇ together, ε for a 1e-3 rad flow-angle step",
        measure: Measure::Relative,
        tolerance: second_order::TOLERANCE,
        erratum: None,
        code: &["formulation::second_order::remainder_error", "formulation::costa3d::motion::motion_buffeting_force_linear"],
        run: Run::MeanWind(check_second_order),
    },
];
