//! The audit: every printed closed form against the exact derivative of its non-linear
//! definition, over the whole (β, θ) domain.
//!
//! A [`Check`] names the equations it audits and how; its `run` function evaluates one
//! [`Sample`] (a mean wind, a section, a coefficient model) and returns a [`Measured`]
//! error of the printed form and, for a documented [`Erratum`], of the corrected form.
//! The same checks serve the property tests (`tests/`), the `skewwind audit` command, the
//! generated book pages and the golden tables — nothing is written twice.
//!
//! **Status** of a check over a set of samples, with tolerance τ:
//! * *exact* — the printed form's error is ≤ τ at every sample;
//! * *erratum* — the check declares an erratum, the printed form's error exceeds τ
//!   somewhere and the corrected form's error is ≤ τ everywhere;
//! * *failed* — anything else (including a declared erratum that no sample reproduces, so
//!   an erratum can never go stale silently).
//!
//! **Error measure** for matrices: $`\lVert P - J\rVert_F / \lVert J\rVert_F`$ with $`J`$ the AD
//! Jacobian (absolute when $`J = 0`$). τ = 1e-10: both sides are evaluated in double
//! precision from the same coefficient jet, so they differ by rounding only, amplified by
//! at most $`1/\cos^2\theta \approx 33`$ at θ = 80°; a genuine error in a printed entry is of
//! the size of the entry itself, many orders above τ (see `derivations/audit.md`).

pub mod frames;
pub mod register;
pub mod registry;
pub mod report;
pub mod sample;

pub use sample::{Sample, SampleSet};

use crate::error::Result;

/// What kind of discrepancy an [`Erratum`] documents.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErratumKind {
    /// The printed form is wrong (a typo, a lost term, a wrong sign).
    Erratum,
    /// The printed form is right under one reading of an ambiguous definition and wrong
    /// under the literal one; the register keeps the equation `exact` and lists the reading.
    Clarification,
    /// A claim the source makes in words (an equivalence, an approximation being exact)
    /// that the audit refutes.
    RefutedClaim,
}

impl ErratumKind {
    /// Display name.
    pub fn label(&self) -> &'static str {
        match self {
            ErratumKind::Erratum => "erratum",
            ErratumKind::Clarification => "clarification",
            ErratumKind::RefutedClaim => "refuted claim",
        }
    }
}

/// A documented discrepancy between a printed equation and its correct form.
#[derive(Debug)]
pub struct Erratum {
    /// Stable id, e.g. `costa2023-eq101-a`.
    pub id: &'static str,
    /// Erratum, clarification or refuted claim.
    pub kind: ErratumKind,
    /// Source key (`costa2023`, `xuzhu`, `consultancy`).
    pub source: &'static str,
    /// Equation number as printed.
    pub equation: &'static str,
    /// Which entry.
    pub entry: &'static str,
    /// What the source prints.
    pub printed: &'static str,
    /// What the derivation gives.
    pub derived: &'static str,
    /// Why we believe it (and how a misreading of the extracted text was ruled out).
    pub evidence: &'static str,
}

/// How a check measures its error.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measure {
    /// Frobenius-norm relative error against the exact (AD) reference.
    Relative,
    /// |measured convergence slope − expected slope|.
    SlopeDeviation,
}

impl Measure {
    /// A short name for reports.
    pub fn label(&self) -> &'static str {
        match self {
            Measure::Relative => "relative",
            Measure::SlopeDeviation => "slope deviation",
        }
    }
}

/// The outcome of one check at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured {
    /// Error of the printed form.
    pub printed: f64,
    /// Error of the corrected form (errata only).
    pub corrected: Option<f64>,
}

impl Measured {
    /// A measurement of a printed form with no correction.
    pub fn printed(e: f64) -> Self {
        Self {
            printed: e,
            corrected: None,
        }
    }
}

/// One audit check.
#[derive(Debug)]
pub struct Check {
    /// Stable id, e.g. `costa3d.A_b_Gw`.
    pub id: &'static str,
    /// Source key of the printed form.
    pub source: &'static str,
    /// The equations audited, as printed (e.g. `["90"]`).
    pub equations: &'static [&'static str],
    /// What is compared with what.
    pub compares: &'static str,
    /// Error measure.
    pub measure: Measure,
    /// Tolerance τ on the measure.
    pub tolerance: f64,
    /// The documented erratum, if the printed form is known to be wrong.
    pub erratum: Option<&'static Erratum>,
    /// Rust path of the function(s) that code the printed form (for the book).
    pub code: &'static [&'static str],
    /// Evaluate at one sample; `Ok(None)` when the sample is outside this check's domain.
    pub run: fn(&Sample) -> Result<Option<Measured>>,
}

/// A check's verdict over a sample set.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// The printed form is exact.
    Exact,
    /// The printed form is wrong as documented, and the correction is exact.
    Erratum,
    /// Anything else.
    Failed,
}

impl Status {
    /// Lower-case name.
    pub fn label(&self) -> &'static str {
        match self {
            Status::Exact => "exact",
            Status::Erratum => "erratum",
            Status::Failed => "failed",
        }
    }
}

/// A check's result over a sample set.
#[derive(Clone, Debug)]
pub struct CheckResult {
    /// The check.
    pub check: &'static Check,
    /// Samples evaluated.
    pub points: usize,
    /// Samples outside the check's domain.
    pub skipped: usize,
    /// Largest error of the printed form.
    pub max_printed: f64,
    /// Largest error of the corrected form (errata only).
    pub max_corrected: Option<f64>,
    /// Where the printed form's error was largest.
    pub worst: Option<String>,
    /// Evaluation errors (each one fails the check).
    pub errors: Vec<String>,
    /// The verdict.
    pub status: Status,
}

impl CheckResult {
    /// The status as reported: `exact`, `failed`, or for a reproduced erratum its kind
    /// (`erratum`, `clarification`, `refuted claim`).
    pub fn label(&self) -> &'static str {
        match (self.status, self.check.erratum) {
            (Status::Erratum, Some(e)) => e.kind.label(),
            (st, _) => st.label(),
        }
    }
}

/// Run one check over samples.
pub fn run_check(check: &'static Check, samples: &[Sample]) -> CheckResult {
    let mut max_printed = 0.0_f64;
    let mut max_corrected: Option<f64> = None;
    let mut worst = None;
    let mut errors = Vec::new();
    let (mut points, mut skipped) = (0, 0);
    for s in samples {
        match (check.run)(s) {
            Ok(Some(m)) => {
                points += 1;
                let p = if m.printed.is_nan() {
                    f64::INFINITY
                } else {
                    m.printed
                };
                if p > max_printed || worst.is_none() {
                    max_printed = max_printed.max(p);
                    worst = Some(s.label());
                }
                if let Some(c) = m.corrected {
                    let c = if c.is_nan() { f64::INFINITY } else { c };
                    max_corrected = Some(max_corrected.map_or(c, |x: f64| x.max(c)));
                }
            }
            Ok(None) => skipped += 1,
            Err(e) => errors.push(format!("{}: {e}", s.label())),
        }
    }
    let tol = check.tolerance;
    let status = if !errors.is_empty() || points == 0 {
        Status::Failed
    } else {
        match check.erratum {
            None if max_printed <= tol => Status::Exact,
            None => Status::Failed,
            Some(_) => match max_corrected {
                Some(c) if c <= tol && max_printed > tol => Status::Erratum,
                _ => Status::Failed,
            },
        }
    };
    CheckResult {
        check,
        points,
        skipped,
        max_printed,
        max_corrected,
        worst,
        errors,
        status,
    }
}

/// Run every registered check over `samples`.
pub fn run_all(samples: &[Sample]) -> Vec<CheckResult> {
    registry::all()
        .iter()
        .map(|c| run_check(c, samples))
        .collect()
}

/// $`\lVert P - J\rVert_F / \lVert J\rVert_F`$ (absolute when $`J = 0`$), over flat slices.
pub fn rel_err(printed: &[f64], reference: &[f64]) -> f64 {
    let num: f64 = printed
        .iter()
        .zip(reference)
        .map(|(p, r)| (p - r).powi(2))
        .sum::<f64>()
        .sqrt();
    let den: f64 = reference.iter().map(|r| r * r).sum::<f64>().sqrt();
    if printed.len() != reference.len() {
        return f64::INFINITY;
    }
    if den > 0.0 {
        num / den
    } else {
        num
    }
}

/// Least-squares slope of $`\log y`$ against $`\log x`$.
pub fn log_log_slope(x: &[f64], y: &[f64]) -> f64 {
    let lx: Vec<f64> = x.iter().map(|v| v.ln()).collect();
    let ly: Vec<f64> = y.iter().map(|v| v.ln()).collect();
    let n = lx.len() as f64;
    let (mx, my) = (lx.iter().sum::<f64>() / n, ly.iter().sum::<f64>() / n);
    let sxy: f64 = lx.iter().zip(&ly).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = lx.iter().map(|a| (a - mx).powi(2)).sum();
    sxy / sxx
}

/// An error for reports: two significant digits, `< 1e-14` below 1e-14, so output does
/// not churn across platforms.
pub fn fmt_err(e: f64) -> String {
    if e.is_nan() {
        "NaN".into()
    } else if e.is_infinite() {
        "inf".into()
    } else if e < 1e-14 {
        "< 1e-14".into()
    } else {
        format!("{e:.1e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn error_formatting_is_stable() {
        assert_eq!(fmt_err(3.0e-16), "< 1e-14");
        assert_eq!(fmt_err(1.234e-3), "1.2e-3");
        assert_eq!(fmt_err(0.0), "< 1e-14");
    }

    #[test]
    fn slope_of_a_power_law() {
        let x = [0.1, 0.01, 0.001];
        let y: Vec<f64> = x.iter().map(|v: &f64| 3.0 * v * v).collect();
        assert!((log_log_slope(&x, &y) - 2.0).abs() < 1e-12);
    }

    #[test]
    fn relative_error() {
        assert_eq!(rel_err(&[1.0, 0.0], &[1.0, 0.0]), 0.0);
        assert!((rel_err(&[1.1, 0.0], &[1.0, 0.0]) - 0.1).abs() < 1e-12);
        assert_eq!(rel_err(&[0.5], &[0.0]), 0.5);
    }
}
