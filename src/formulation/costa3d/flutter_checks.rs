//! Audit checks of Costa's closed-form flutter derivatives (eqs 104–117). The 3D approach's
//! reduction to the classic normal-wind forms (eq. 39) at β = θ = 0, a relation between two
//! theories, is with the relation checks (`flutter.classic_normal_wind`,
//! [`crate::formulation::relations`]); eq. 39 itself is audited against the normal-wind
//! formulation, `normal.flutter_eq39`.
//!
//! A derivative's error is $`|X_{printed} - X_{AD}| / \lVert X_{AD}\rVert`$, relative to the norm of
//! all 18 AD derivatives at the sample (a single derivative can pass through zero).

use super::flutter::derivatives_closed_form;
use super::COSTA3D;
use crate::check::{Check, Measure, Measured, Run, Sample};
use crate::error::Result;
use crate::formulation::cache;
use crate::formulation::scanlan::{from_linearisation, FlutterDerivatives};
use std::sync::Arc;

/// The sample's 18 derivatives by AD of the non-linear force, computed once.
fn ad_derivatives(s: &Sample) -> Result<Arc<FlutterDerivatives>> {
    s.cached(("costa3d", "flutter_jacobian"), || {
        Ok(from_linearisation(
            cache::linearisation(&COSTA3D, s)?.as_ref(),
            &s.setting(),
        ))
    })
}

/// The sample's closed forms (eqs 109–117), computed once.
fn closed_derivatives(s: &Sample) -> Result<Arc<FlutterDerivatives>> {
    s.cached(("costa3d", "flutter_closed"), || {
        derivatives_closed_form(&s.setting())
    })
}

const TOL: f64 = 1e-10;

fn derivative_error(s: &Sample, index: usize) -> Result<Option<Measured>> {
    let e = ad_derivatives(s)?;
    let p = closed_derivatives(s)?;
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
    let e = ad_derivatives(s)?;
    let scale = e.norm();
    let zeros: f64 = (0..18)
        .filter(|i| matches!(i % 6, 1 | 3 | 5))
        .map(|i| e.0[i] * e.0[i])
        .sum::<f64>()
        .sqrt();
    Ok(Some(Measured::printed(zeros / scale)))
}

macro_rules! derivative_check {
    ($id:literal, $eq:literal, $name:literal, $run:ident) => {
        Check {
            id: $id,
            source: "costa2023",
            audits: &[$eq],
            uses: &["91", "104", "107", "108"],
            compares: concat!(
                $name,
                " (k-free) from the AD Jacobians via T_LsGw A T_GwLs and the eq 107–108 layout vs printed eq ",
                $eq
            ),
            measure: Measure::Relative,
            tolerance: TOL,
            erratum: None,
            code: &["formulation::kinematics::flutter::closed_form_from_jet", "flutter::derivatives::derivatives_jacobian"],
            run: Run::MeanWind($run),
        }
    };
}

/// The flutter-derivative checks of Costa's closed forms.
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
        audits: &[],
        uses: &["91", "107", "108"],
        compares: "P*, H*, A* for i = 2, 4, 6 from the AD Jacobians vs the thesis' 0 (text after eq 117), relative to all 18",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["flutter::derivatives::derivatives_jacobian"],
        run: Run::MeanWind(check_zero),
    },
];
