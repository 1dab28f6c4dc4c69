//! Audit checks of the quasi-static flutter derivatives (eqs 104–117) and of the
//! aerodynamic stiffness and damping (eqs 173–174).
//!
//! A derivative's error is $`|X_{printed} - X_{AD}| / \lVert X_{AD}\rVert`$, relative to the norm of
//! all 18 AD derivatives at the sample (a single derivative can pass through zero).

use super::*;
use crate::audit::{rel_err, Check, Measure, Measured, Sample};
use crate::formulation::costa3d::motion::motion_buffeting_force_gw;
use crate::formulation::costa3d::motion::{rotation_vector_matrix, Motion};
use crate::scalar::{c, jacobian};
use nalgebra::{SVector, Vector3};
use num_dual::DualSVec64;

const TOL: f64 = 1e-10;

fn derivative_error(s: &Sample, index: usize) -> Result<Option<Measured>> {
    let st = s.setting();
    let e = derivatives_jacobian(&st)?;
    let p = derivatives_closed_form(&st)?;
    let scale = e.norm();
    let err = (p.0[index] - e.0[index]).abs();
    Ok(Some(Measured::printed(if scale > 0.0 {
        err / scale
    } else {
        err
    })))
}

fn check_p1(s: &Sample) -> Result<Option<Measured>> {
    derivative_error(s, 0)
}
fn check_p3(s: &Sample) -> Result<Option<Measured>> {
    derivative_error(s, 2)
}
fn check_p5(s: &Sample) -> Result<Option<Measured>> {
    derivative_error(s, 4)
}
fn check_h1(s: &Sample) -> Result<Option<Measured>> {
    derivative_error(s, 6)
}
fn check_h3(s: &Sample) -> Result<Option<Measured>> {
    derivative_error(s, 8)
}
fn check_h5(s: &Sample) -> Result<Option<Measured>> {
    derivative_error(s, 10)
}
fn check_a1(s: &Sample) -> Result<Option<Measured>> {
    derivative_error(s, 12)
}
fn check_a3(s: &Sample) -> Result<Option<Measured>> {
    derivative_error(s, 14)
}
fn check_a5(s: &Sample) -> Result<Option<Measured>> {
    derivative_error(s, 16)
}

/// The text after eq. 117: $`P_i^* = H_i^* = A_i^* = 0`$ for $`i = 2, 4, 6`$.
fn check_zero(s: &Sample) -> Result<Option<Measured>> {
    let e = derivatives_jacobian(&s.setting())?;
    let scale = e.norm();
    let zeros: f64 = (0..18)
        .filter(|i| matches!(i % 6, 1 | 3 | 5))
        .map(|i| e.0[i] * e.0[i])
        .sum::<f64>()
        .sqrt();
    Ok(Some(Measured::printed(zeros / scale)))
}

/// Eq. (39) of Ch. 2 at β = θ = 0: the Scanlan-convention derivatives from the AD
/// Jacobians against the classic normal-wind quasi-steady forms.
fn check_classic(s: &Sample) -> Result<Option<Measured>> {
    let st = Setting {
        wind: MeanWind::new(0.0, 0.0, s.wind.u())?,
        section: s.section,
        model: s.model.as_ref(),
    };
    let e = derivatives_jacobian(&st)?.in_convention(Convention::Scanlan);
    let p = classic_normal_wind(&c_gw_jet(&st)?);
    Ok(Some(Measured::printed(rel_err(&p.0, &e.0))))
}

/// The element's frame in Gs for a sample: a rotation by a vector built from its direction.
pub fn sample_frame(s: &Sample) -> Matrix3<f64> {
    let d = s.direction;
    rotation_vector_matrix(&(Vector3::new(d[2], -d[0], d[1]) * 1.3))
}

/// Element length of the K_Ae / C_Ae checks (m).
pub const ELEMENT_L: f64 = 12.5;

/// $`-L\,\partial F_{Gs}/\partial(\Delta_{Gs}`$ or $`\dot\Delta_{Gs})`$ by AD of the non-linear force, with
/// $`\Delta_{Gw} = T_{GwGs}\Delta_{Gs}`$ and $`F_{Gs} = T_{GsGw} f_{Gw}`$.
pub fn element_matrix_by_ad(
    s: &Sample,
    t_gs_ls: &Matrix3<f64>,
    rate: bool,
) -> Result<Matrix6<f64>> {
    let st = s.setting();
    let t = block6(&t_gs_gw(t_gs_ls, &s.wind));
    let td = t.map(c::<DualSVec64<6>>);
    let (_, j) = jacobian::<6, 6, _>(
        |x: SVector<DualSVec64<6>, 6>| {
            let d_gw = td.transpose() * x;
            let m = if rate {
                Motion::moving(d_gw)
            } else {
                Motion::displaced(d_gw)
            };
            Ok::<_, Error>(td * motion_buffeting_force_gw(&st, &m)?)
        },
        &SVector::<f64, 6>::zeros(),
    )?;
    Ok(-j * ELEMENT_L)
}

fn check_k_ae(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let f = sample_frame(s);
    let p = k_ae(&a_delta_gw_printed(&st)?, &f, &s.wind, ELEMENT_L)?;
    let e = element_matrix_by_ad(s, &f, false)?;
    Ok(Some(Measured::printed(rel_err(p.as_slice(), e.as_slice()))))
}

fn check_c_ae(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let f = sample_frame(s);
    let p = c_ae(&a_deltadot_gw_printed(&st)?, &f, &s.wind, ELEMENT_L)?;
    let e = element_matrix_by_ad(s, &f, true)?;
    Ok(Some(Measured::printed(rel_err(p.as_slice(), e.as_slice()))))
}

macro_rules! derivative_check {
    ($id:literal, $eq:literal, $name:literal, $run:ident) => {
        Check {
            id: $id,
            source: "costa2023",
            equations: &["104", "107", "108", $eq],
            compares: concat!(
                $name,
                " (k-free) from the AD Jacobians via T_LsGw A T_GwLs and the eq 107–108 layout vs printed eq ",
                $eq
            ),
            measure: Measure::Relative,
            tolerance: TOL,
            erratum: None,
            code: &["flutter::closed_form_from_jet", "flutter::derivatives_jacobian"],
            run: $run,
        }
    };
}

/// The flutter-derivative and K_Ae / C_Ae checks.
pub static CHECKS: &[Check] = &[
    derivative_check!("flutter.P1_eq109", "109", "k·P1*", check_p1),
    derivative_check!("flutter.P3_eq110", "110", "k²·P3*", check_p3),
    derivative_check!("flutter.P5_eq111", "111", "k·P5*", check_p5),
    derivative_check!("flutter.H1_eq112", "112", "k·H1*", check_h1),
    derivative_check!("flutter.H3_eq113", "113", "k²·H3*", check_h3),
    derivative_check!("flutter.H5_eq114", "114", "k·H5*", check_h5),
    derivative_check!("flutter.A1_eq115", "115", "k·A1*", check_a1),
    derivative_check!("flutter.A3_eq116", "116", "k²·A3*", check_a3),
    derivative_check!("flutter.A5_eq117", "117", "k·A5*", check_a5),
    Check {
        id: "flutter.zero_i246",
        source: "costa2023",
        equations: &["107", "108", "117"],
        compares: "P*, H*, A* for i = 2, 4, 6 from the AD Jacobians vs the thesis' 0 (text after eq 117), relative to all 18",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["flutter::derivatives_jacobian"],
        run: check_zero,
    },
    Check {
        id: "flutter.classic_normal_wind",
        source: "costa2023",
        equations: &["39", "104", "107", "108"],
        compares: "at β = θ = 0, the 18 AD derivatives in the Scanlan convention vs the classic quasi-steady forms of eq 39 (Ch. 2)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["flutter::classic_normal_wind"],
        run: check_classic,
    },
    Check {
        id: "flutter.K_Ae_eq173",
        source: "costa2023",
        equations: &["170", "171", "173"],
        compares: "K_Ae = −L T_GsGw A_Δ,Gw(eq 101) T_GwGs vs −L ∂F_Gs/∂Δ_Gs by AD of the non-linear force, rotated element frame",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["flutter::k_ae"],
        run: check_k_ae,
    },
    Check {
        id: "flutter.C_Ae_eq174",
        source: "costa2023",
        equations: &["170", "172", "174"],
        compares: "C_Ae = −L T_GsGw A_Δ̇,Gw(eqs 102–103) T_GwGs vs −L ∂F_Gs/∂Δ̇_Gs by AD of the non-linear force",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["flutter::c_ae"],
        run: check_c_ae,
    },
];
