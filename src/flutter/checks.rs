//! Audit checks of the aerodynamic stiffness and damping of an element (eqs 170–174),
//! with the default formulation's printed $`A_{\Delta,Gw}`$ and $`A_{\dot\Delta,Gw}`$.

use super::{c_ae, k_ae, t_gs_gw};
use crate::check::{rel_err, Check, Measure, Measured, Run, Sample};
use crate::error::{Error, Result};
use crate::formulation::kinematics::rotation::rotation_vector_matrix;
use crate::formulation::{default_formulation, Form};
use crate::frames::block6;
use nalgebra::{Matrix3, Matrix6, Vector3};

const TOL: f64 = 1e-10;

/// The element's frame in Gs for a sample: a rotation by a vector built from its direction.
pub fn sample_frame(s: &Sample) -> Matrix3<f64> {
    let d = s.direction;
    rotation_vector_matrix(&(Vector3::new(d[2], -d[0], d[1]) * 1.3))
}

/// Element length of the K_Ae / C_Ae checks (m).
pub const ELEMENT_L: f64 = 12.5;

/// $`-L\,\partial F_{Gs}/\partial\Delta_{Gs}`$ (or $`\dot\Delta_{Gs}`$) of the default formulation,
/// with $`F_{Gs} = T_{GsGw} f_{Gw}`$ and $`\Delta_{Gw} = T_{GwGs}\Delta_{Gs}`$: the chain rule through
/// its AD Jacobian at rest (computed once per sample, [`crate::formulation::cache`]).
pub fn element_matrix_by_ad(
    s: &Sample,
    t_gs_ls: &Matrix3<f64>,
    rate: bool,
) -> Result<Matrix6<f64>> {
    let lin = crate::formulation::cache::linearisation(default_formulation(), s)?;
    let t = block6(&t_gs_gw(t_gs_ls, &s.wind));
    let a = if rate { lin.a_deltadot } else { lin.a_delta };
    Ok(-(t * a * t.transpose()) * ELEMENT_L)
}

fn printed(form: Form<Matrix6<f64>>, what: &str) -> Result<Matrix6<f64>> {
    form.printed().ok_or_else(|| {
        Error::Invalid(format!(
            "the default formulation {} prints no {what}",
            default_formulation().info().id
        ))
    })
}

fn check_k_ae(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let f = sample_frame(s);
    let a = printed(default_formulation().a_delta_gw_printed(&st)?, "A_Δ,Gw")?;
    let p = k_ae(&a, &f, &s.wind, ELEMENT_L)?;
    let e = element_matrix_by_ad(s, &f, false)?;
    Ok(Some(Measured::printed(rel_err(p.as_slice(), e.as_slice()))))
}

fn check_c_ae(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let f = sample_frame(s);
    let a = printed(default_formulation().a_deltadot_gw_printed(&st)?, "A_Δ̇,Gw")?;
    let p = c_ae(&a, &f, &s.wind, ELEMENT_L)?;
    let e = element_matrix_by_ad(s, &f, true)?;
    Ok(Some(Measured::printed(rel_err(p.as_slice(), e.as_slice()))))
}

/// The K_Ae / C_Ae checks.
pub static CHECKS: &[Check] = &[
    Check {
        id: "flutter.K_Ae_eq173",
        source: "costa2023",
        audits: &["173"],
        uses: &["170", "171", "101"],
        compares: "K_Ae = −L T_GsGw A_Δ,Gw(eq 101) T_GwGs vs −L ∂F_Gs/∂Δ_Gs by AD of the non-linear force, rotated element frame",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["flutter::aeroelastic::k_ae"],
        run: Run::MeanWind(check_k_ae),
    },
    Check {
        id: "flutter.C_Ae_eq174",
        source: "costa2023",
        audits: &["174"],
        uses: &["170", "172", "102", "103"],
        compares: "C_Ae = −L T_GsGw A_Δ̇,Gw(eqs 102–103) T_GwGs vs −L ∂F_Gs/∂Δ̇_Gs by AD of the non-linear force",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["flutter::aeroelastic::c_ae"],
        run: Run::MeanWind(check_c_ae),
    },
];
