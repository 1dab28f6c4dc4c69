//! Audit checks of Costa's 3D turbulence buffeting (eqs 73–90).
//!
//! Each check differentiates a non-linear definition exactly (forward-mode AD at zero
//! turbulence) and compares it with the printed linear form — value and Jacobian.

use super::*;
use crate::check::{rel_err, Check, Measure, Measured, Run, Sample};
use crate::coefficients::{c_gw, ls_derivatives_eq86_87, Jet};
use crate::error::Result;
use crate::formulation::kinematics::{
    aero_force_gw_eq74, t_gw_lw_exact, t_gw_lw_linear, u2_exact, u2_linear,
};
use crate::formulation::second_order;
use nalgebra::{Matrix3, SMatrix, SVector, Vector2};

const TOL: f64 = 1e-10;

/// Value and Jacobian at a = 0 of a map of the turbulence, flattened row-major as
/// `[value, ∂/∂u, ∂/∂v, ∂/∂w]` per output.
fn value_and_jacobian<const M: usize>(
    f: impl Fn(&SVector<DualSVec64<3>, 3>) -> Result<SVector<DualSVec64<3>, M>>,
) -> Result<Vec<f64>> {
    let (v, j) = jacobian::<3, M, _>(|a| f(&a), &SVector::<f64, 3>::zeros())?;
    let mut out = Vec::with_capacity(4 * M);
    for r in 0..M {
        out.push(v[r]);
        out.extend((0..3).map(|k| j[(r, k)]));
    }
    Ok(out)
}

fn compare<const M: usize>(
    exact: impl Fn(&SVector<DualSVec64<3>, 3>) -> Result<SVector<DualSVec64<3>, M>>,
    printed: impl Fn(&SVector<DualSVec64<3>, 3>) -> Result<SVector<DualSVec64<3>, M>>,
) -> Result<Option<Measured>> {
    let e = value_and_jacobian(exact)?;
    let p = value_and_jacobian(printed)?;
    Ok(Some(Measured::printed(rel_err(&p, &e))))
}

fn flat9<D: Real>(m: &Matrix3<D>) -> SVector<D, 9> {
    SVector::<D, 9>::from_fn(|k, _| m[(k / 3, k % 3)])
}

fn check_beta(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    compare::<1>(
        |a| Ok(SVector::<_, 1>::new(instantaneous_angles(&st, a)?.beta)),
        |a| Ok(SVector::<_, 1>::new(beta_linear(&st, a))),
    )
}

fn check_theta(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    compare::<1>(
        |a| Ok(SVector::<_, 1>::new(instantaneous_angles(&st, a)?.theta)),
        |a| Ok(SVector::<_, 1>::new(theta_linear(&st, a))),
    )
}

fn check_t_gw_lw(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    compare::<9>(
        |a| Ok(flat9(&t_gw_lw_exact(&st, a)?)),
        |a| Ok(flat9(&t_gw_lw_linear(&st, a))),
    )
}

fn check_u2(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    compare::<1>(
        |a| Ok(SVector::<_, 1>::new(u2_exact(&st, a))),
        |a| Ok(SVector::<_, 1>::new(u2_linear(&st, a))),
    )
}

fn check_c_lw(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    compare::<6>(|a| c_lw_exact(&st, a), |a| c_lw_linear(&st, a))
}

/// AD of $`C_{Gw}(\beta,\theta) = T_{GwLs}C_{Ls}`$ as a function of the mean angles.
fn gw_jet_by_ad(s: &Sample) -> Result<Jet> {
    let (b, t) = (s.wind.beta(), s.wind.theta());
    let (v, j) = jacobian::<2, 6, _>(|x| c_gw(s.model.as_ref(), x[0], x[1]), &Vector2::new(b, t))?;
    Ok(Jet {
        c: v,
        d_beta: j.column(0).into(),
        d_theta: j.column(1).into(),
    })
}

fn jet_flat(j: &Jet) -> Vec<f64> {
    j.c.iter()
        .chain(j.d_beta.iter())
        .chain(j.d_theta.iter())
        .copied()
        .collect()
}

fn check_eq86_87(s: &Sample) -> Result<Option<Measured>> {
    let (b, t) = (s.wind.beta(), s.wind.theta());
    let printed = ls_derivatives_eq86_87(b, t, &gw_jet_by_ad(s)?);
    let exact = s.model.jet(b, t)?;
    Ok(Some(Measured::printed(rel_err(
        &jet_flat(&printed),
        &jet_flat(&exact),
    ))))
}

fn check_eq85_87_inverse(s: &Sample) -> Result<Option<Measured>> {
    let printed = c_gw_jet(&s.setting())?;
    Ok(Some(Measured::printed(rel_err(
        &jet_flat(&printed),
        &jet_flat(&gw_jet_by_ad(s)?),
    ))))
}

fn check_eq73_74(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let a = s.direction * (0.2 * s.wind.u());
    let f73 = aero_force_gw_eq73(&st, &a)?;
    let f74 = aero_force_gw_eq74(&st, &a)?;
    Ok(Some(Measured::printed(rel_err(
        f74.as_slice(),
        f73.as_slice(),
    ))))
}

fn check_a_b_gw(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let j = a_b_gw_jacobian(&st)?;
    let p = a_b_gw_printed(&st)?;
    Ok(Some(Measured::printed(rel_err(p.as_slice(), j.as_slice()))))
}

/// The second-order check of eq. 90 ([`crate::formulation::second_order`]): along the
/// sample's 10 %-turbulence direction $`a = 0.1\,U\,d`$, the remainder of the printed
/// linear force $`A_{b,Gw}a`$ against ½ aᵀHa of the non-linear force.
fn check_second_order(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let a = s.direction * (0.1 * s.wind.u());
    let m = Motion::turbulence(a);
    // The flow angles move by ANGLE_STEP: keep non-periodic models off the ±180° seam.
    if s.near_seam(2.0 * second_order::ANGLE_STEP) {
        return Ok(None);
    }
    let jp_m = a_b_gw_printed(&st)? * a;
    let (e, _) = second_order::remainder_error(&COSTA3D, &st, &m, &jp_m)?;
    Ok(Some(Measured::printed(e)))
}

/// The Costa 3D turbulence checks.
pub static CHECKS: &[Check] = &[
    Check {
        id: "costa3d.beta_t",
        source: "costa2023",
        audits: &["80"],
        uses: &["51", "53", "55", "57", "79"],
        compares: "β~(u,v,w) from eq 57 (atan2 form): value and AD Jacobian at a = 0 vs printed linear form",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::kinematics::wind::beta_linear", "formulation::kinematics::wind::instantaneous_angles"],
        run: Run::MeanWind(check_beta),
    },
    Check {
        id: "costa3d.theta_t",
        source: "costa2023",
        audits: &["81"],
        uses: &["59"],
        compares: "θ~(u,v,w) from eq 59: value and AD Jacobian at a = 0 vs printed linear form",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::kinematics::wind::theta_linear", "formulation::kinematics::wind::instantaneous_angles"],
        run: Run::MeanWind(check_theta),
    },
    Check {
        id: "costa3d.T_GwLw",
        source: "costa2023",
        audits: &["82"],
        uses: &["75", "76"],
        compares: "T_GwLw~ = T_GwLs T_LsLw~(β~,θ~) (eqs 75–76): value and AD Jacobian vs printed linear matrix",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::kinematics::wind::t_gw_lw_linear", "formulation::kinematics::wind::t_gw_lw_exact"],
        run: Run::MeanWind(check_t_gw_lw),
    },
    Check {
        id: "costa3d.U2",
        source: "costa2023",
        audits: &["83"],
        uses: &["60"],
        compares: "U~² = (U+u)² + v² + w² (eq 60): value and Jacobian vs printed U² + 2Uu",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::kinematics::wind::u2_linear", "formulation::kinematics::wind::u2_exact"],
        run: Run::MeanWind(check_u2),
    },
    Check {
        id: "costa3d.C_Lw",
        source: "costa2023",
        audits: &["84"],
        uses: &["77"],
        compares: "C_Lw~(β~,θ~) = T_Lw~Ls C_Ls (eq 77): value and AD Jacobian vs printed C_Gw + C'β Δβ~ + C'θ Δθ~",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa3d::c_lw_linear", "formulation::costa3d::c_lw_exact"],
        run: Run::MeanWind(check_c_lw),
    },
    Check {
        id: "costa3d.C_derivatives",
        source: "costa2023",
        audits: &["86", "87"],
        uses: &["85"],
        compares: "C'_Ls,β and C'_Ls,θ by printed eqs 86–87 (hand ∂T/∂β, AD C'_Gw) vs AD of the Ls model",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["coefficients::ls_derivatives_eq86_87"],
        run: Run::MeanWind(check_eq86_87),
    },
    Check {
        id: "costa3d.C_Gw_derivatives",
        source: "costa2023",
        audits: &["86", "87"],
        uses: &["85"],
        compares: "C_Gw, C'_Gw,β, C'_Gw,θ by eqs 85–87 solved for Gw vs AD of T_GwLs(β,θ) C_Ls(β,θ)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["coefficients::gw_derivatives_eq85_87"],
        run: Run::MeanWind(check_eq85_87_inverse),
    },
    Check {
        id: "costa3d.f_ad_eq73_vs_eq74",
        source: "costa2023",
        audits: &["74", "75", "76"],
        uses: &["73", "77"],
        compares: "non-linear f~_ad,Gw via C_Ls (eq 73) vs via T_GwLw~ C_Lw~ (eqs 74–77) at 20 % turbulence",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::kinematics::quasi_steady::aero_force_gw_eq73", "formulation::kinematics::quasi_steady::aero_force_gw_eq74"],
        run: Run::MeanWind(check_eq73_74),
    },
    Check {
        id: "costa3d.A_b_Gw",
        source: "costa2023",
        audits: &["90"],
        uses: &["73", "78", "88", "89"],
        compares: "AD Jacobian of the non-linear f~_b,Gw (eqs 73–78) at a = 0 vs printed A_b,Gw (eq 90, χ = 1)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa3d::a_b_gw_printed", "formulation::costa3d::a_b_gw_jacobian"],
        run: Run::MeanWind(check_a_b_gw),
    },
    Check {
        id: "costa3d.second_order",
        source: "costa2023",
        audits: &[],
        uses: &["73", "78", "88", "90"],
        compares: "remainder (f~(εa) − f~(0) − ε A_b,Gw(eq 90) a − ε³/6 D³f)/ε² vs ½ aᵀHa (AD, third-order dual along a), a = 10 % turbulence, ε for a 1e-3 rad flow-angle step",
        measure: Measure::Relative,
        tolerance: second_order::TOLERANCE,
        erratum: None,
        code: &["formulation::second_order::remainder_error", "formulation::costa3d::a_b_gw_printed"],
        run: Run::MeanWind(check_second_order),
    },
];

#[allow(dead_code)]
fn _assert_types(_: SMatrix<f64, 6, 3>) {}
