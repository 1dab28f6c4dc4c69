//! Audit checks of the relations between the approaches (`derivations/cosine-rule.md`):
//! the claim of Sec. 5.5.3 that the cosine rule is identical to the 2D approach at θ = 0
//! (relation b), normal, costa3d, costa2d and cosine at β = 0 (relation c), and the mean
//! loads of the three approaches as Sec. 5.5.1 recalls them (eqs 207–209). Relation (a),
//! the 3D approach fed with eq 211 against costa2d, is `costa2d.f_eq132_134` and
//! `costa2d.f_eq143_144`.
//!
//! It also holds the 3D approach's reduction to the classic normal-wind flutter derivatives
//! (eq. 39) at β = θ = 0 (`flutter.classic_normal_wind`).
//!
//! These checks name formulations: a relation is between named theories, so this module
//! sits above them (no theory names it; the rule is in [`crate::formulation`]). In the
//! audit they are listed with one formulation's own checks ([`listed_with`]): the
//! relations with the cosine formulation's, the flutter reduction with costa3d's.

use super::cosine::COSINE;
use super::costa2d::{band, COSTA2D};
use super::costa3d::COSTA3D;
use super::kinematics::c_gw_jet;
use super::normal::{c_lnw, classic_normal_wind, NORMAL};
use super::scanlan::{from_linearisation, Convention, FlutterDerivatives};
use super::{DynFormulation, Setting};
use crate::check::{max_err, rel_err, Check, Erratum, ErratumKind, Measure, Measured, Run, Sample};
use crate::error::Result;
use crate::frames::MeanWind;
use nalgebra::{Matrix6, Vector6};

const TOL: f64 = 1e-10;

/// The 18 flutter derivatives of `f` at `s` from its AD linearisation.
fn derivatives(f: &dyn DynFormulation, s: &Setting) -> Result<FlutterDerivatives> {
    Ok(from_linearisation(&f.linearise(s)?, s))
}

/// The sample's β and U at θ = 0 (and its model and section).
fn at_theta0(s: &Sample) -> Result<Setting<'_>> {
    Ok(Setting {
        wind: MeanWind::new(s.wind.beta(), 0.0, s.wind.u())?,
        ..s.setting()
    })
}

/// The sample's θ and U at β = 0.
fn at_beta0(s: &Sample) -> Result<Setting<'_>> {
    Ok(Setting {
        wind: MeanWind::new(0.0, s.wind.theta(), s.wind.u())?,
        ..s.setting()
    })
}

fn check_theta0(s: &Sample) -> Result<Option<Measured>> {
    let st = at_theta0(s)?;
    if band::in_band(&st.wind) {
        return Ok(None);
    }
    let l2 = COSTA2D.linearise(&st)?;
    let lc = COSINE.linearise(&st)?;
    let r = 1.0 / st.wind.beta().cos().abs();
    let mut scaled = lc.a_b;
    scaled.set_column(2, &(lc.a_b.column(2) * r));
    let reference: Vec<f64> = l2.f0.iter().chain(l2.a_b.iter()).copied().collect();
    let literal: Vec<f64> = lc.f0.iter().chain(lc.a_b.iter()).copied().collect();
    let corrected: Vec<f64> = lc.f0.iter().chain(scaled.iter()).copied().collect();
    Ok(Some(Measured {
        printed: rel_err(&literal, &reference),
        corrected: Some(rel_err(&corrected, &reference)),
    }))
}

fn check_beta0(s: &Sample) -> Result<Option<Measured>> {
    let st = at_beta0(s)?;
    // |θ| > 75.5°: inside the band of the 2D formulations even at β = 0 (|U_y| < δU).
    if band::in_band(&st.wind) {
        return Ok(None);
    }
    let (ln, l2) = (NORMAL.linearise(&st)?, COSTA2D.linearise(&st)?);
    // The four rotations of the 2D force about D and L that Ch. 2 does not model.
    let c = c_lnw(&st, 0.0, st.wind.theta())?;
    let (b, h) = (st.section.b(), st.section.h());
    let q = 0.5 * st.section.rho() * st.wind.u().powi(2);
    let mut extra = Matrix6::<f64>::zeros();
    extra[(1, 3)] = -q * b * c[2];
    extra[(5, 3)] = q * b * b * c[4];
    extra[(1, 5)] = q * h * c[0];
    extra[(3, 5)] = -q * b * b * c[4];
    let mut p: Vec<f64> = ln.a_b.iter().copied().collect();
    p.extend((ln.a_delta + extra).iter());
    p.extend(ln.a_deltadot.iter());
    let mut e: Vec<f64> = l2.a_b.iter().copied().collect();
    e.extend(l2.a_delta.iter());
    e.extend(l2.a_deltadot.iter());
    let mut errors = vec![rel_err(&p, &e)];
    let d2 = from_linearisation(&l2, &st);
    for f in [&NORMAL as &dyn DynFormulation, &COSTA3D, &COSINE] {
        errors.push(rel_err(&derivatives(f, &st)?.0, &d2.0));
    }
    // NaN-keeping: `f64::max` would drop a NaN error and let the check pass
    Ok(Some(Measured::printed(max_err(errors))))
}

/// The approaches whose mean loads Sec. 5.5.1 recalls.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeanLoadApproach {
    /// Eq. (207), the 2D approach.
    TwoD,
    /// Eq. (208), the cosine rule.
    CosineRule,
    /// Eq. (209), the 3D approach.
    ThreeD,
}

/// Eqs. (207)–(209) as printed: the mean wind load in Ls,
///
/// ```math
/// f^{2D}_{mean,i} = \tfrac12\rho\boldsymbol B U_{yz}^2 C_i(0, \theta_{yz}),\qquad
/// f^{Cos}_{mean,i} = \tfrac12\rho\boldsymbol B U^2\cos^2\beta\, C_i(0, \theta)
/// ```
///
/// for i = y, z, rx (0 for x, ry, rz), and $`f^{3D}_{mean,i} = \tfrac12\rho\boldsymbol B U^2
/// C_i(\beta, \theta)`$ for all six, with θ_yz by eq. (205) and U_yz by eq. (210), for the
/// β ∈ ]−90°, 90°[ of Sec. 5.5 (the other half by eq. 213);
/// $`\boldsymbol B = \mathrm{diag}(B, B, B, B^2, B^2, B^2)`$.
pub fn mean_load_ls_printed(approach: MeanLoadApproach, s: &Setting) -> Result<Vector6<f64>> {
    let (beta, theta, u) = (s.wind.beta(), s.wind.theta(), s.wind.u());
    let half = 0.5 * s.section.rho();
    let bm = s.section.b_matrix::<f64>();
    let normal_plane =
        |q: f64, c: Vector6<f64>| bm * Vector6::new(0.0, c[1], c[2], c[3], 0.0, 0.0) * q;
    Ok(match approach {
        MeanLoadApproach::ThreeD => bm * s.model.value(beta, theta)? * (half * u * u),
        MeanLoadApproach::CosineRule => normal_plane(
            half * u * u * beta.cos().powi(2),
            s.model.value(0.0, theta)?,
        ),
        MeanLoadApproach::TwoD => {
            let q = half * u * u * crate::frames::normal_plane::u_yz_sq_ratio(beta, theta);
            normal_plane(
                q,
                s.model
                    .value(0.0, crate::frames::normal_plane::theta_yz(beta, theta))?,
            )
        }
    })
}

/// Each approach's mean force at rest (its non-linear force, in Ls) against eqs 207–209;
/// the 2D approach outside its ±90° band, the 2D approach and the cosine rule for cos β > 0.
fn check_mean_loads(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let t = crate::frames::block6(&st.wind.t_ls_gw());
    let rest = super::Motion::<f64>::rest();
    let mut pairs = vec![(
        mean_load_ls_printed(MeanLoadApproach::ThreeD, &st)?,
        t * COSTA3D.force(&st, &rest)?,
    )];
    if st.wind.beta().cos() > 0.0 {
        pairs.push((
            mean_load_ls_printed(MeanLoadApproach::CosineRule, &st)?,
            t * COSINE.force(&st, &rest)?,
        ));
        if !band::in_band(&st.wind) {
            pairs.push((
                mean_load_ls_printed(MeanLoadApproach::TwoD, &st)?,
                t * COSTA2D.force(&st, &rest)?,
            ));
        }
    }
    // NaN-keeping: `f64::max` would drop a NaN error and let the check pass
    let worst = max_err(
        pairs
            .iter()
            .map(|(p, e)| rel_err(p.as_slice(), e.as_slice())),
    );
    Ok(Some(Measured::printed(worst)))
}

static ERR_553: Erratum = Erratum {
    id: "costa2023-sec553-theta0",
    kind: ErratumKind::Clarification,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_READING),
    source: "costa2023",
    equation: "212",
    entry: "Sec. 5.5.3: \"The Cosine rule is identical to the 2D approach when θ = 0\"",
    printed: "identical at θ = 0, read for the buffeting matrices as well as the coefficients",
    derived: "identical in the values and the β-derivatives of the coefficients at θ = 0 (so the mean forces and the u, v columns of A_b are equal), but ∂θ_yz/∂θ = 1/|cos β| there, so the θ-derivatives of the 2D coefficients, and with them the w column of A_b,Gw, are 1/|cos β| times the cosine rule's",
    evidence: "at θ = 0 costa2d's A_b,Gw equals cosine's with its w column divided by |cos β| (exact); read as 'the same A_b' the claim fails wherever cos β ≠ ±1 (the w column differs by 15 % at β = 30° and by 192 % at 70°). The thesis qualifies it in the same paragraph (non-zero θ must be tested for the derivatives) and in Sec. 5.6.3, so it is a reading, not a refuted claim",
};

/// The relation checks.
pub static CHECKS: &[Check] = &[
    Check {
        id: "cosine.theta0_vs_2d",
        source: "costa2023",
        audits: &["212"],
        uses: &["90", "205", "210", "211", "213"],
        compares: "at θ = 0 (the sample projected there; outside the ±90° band): the mean force and the AD A_b,Gw of costa2d vs cosine's (printed: the same, Sec. 5.5.3 read for the matrices) and vs cosine's with the w column divided by |cos β| (corrected)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&ERR_553),
        code: &[
            "formulation::costa2d::force_gw_delta",
            "formulation::cosine::CosineMapped::c_ls",
            "formulation::kinematics::quasi_steady::motion_force_gw_eq91",
        ],
        run: Run::MeanWind(check_theta0),
    },
    Check {
        id: "relations.beta0",
        source: "costa2023",
        audits: &[],
        uses: &["22", "39", "90", "101", "140", "154"],
        compares: "at β = 0 (the sample projected there; outside the band of the 2D formulations, i.e. |θ| < 75.5°): normal's A_b, A_Δ̇ and A_Δ plus the four rotations of the 2D force about D and L (½ρU²: −BC_L, B²C_M at Δ_rD; HC_D, −B²C_M at Δ_rL) vs costa2d's; the 18 flutter derivatives of normal, costa3d and cosine vs costa2d's",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &[
            "formulation::normal::force_gw_eq30",
            "formulation::normal::c_lnw",
            "formulation::costa2d::force_gw_delta",
            "formulation::kinematics::quasi_steady::motion_force_gw",
            "formulation::cosine::CosineMapped::c_ls",
        ],
        run: Run::MeanWind(check_beta0),
    },
    Check {
        id: "relations.mean_loads_eq207_209",
        source: "costa2023",
        audits: &["207", "208", "209"],
        uses: &["205", "210", "213"],
        compares: "eqs 207–209 as printed (½ρBU_yz²C_i(0, θ_yz), ½ρBU²cos²β C_i(0, θ) for i = y, z, rx and 0 for x, ry, rz; ½ρBU²C_i(β, θ)) vs the mean force at rest of costa2d, cosine and costa3d, in Ls; the 2D and cosine forms for cos β > 0 (Sec. 5.5's quadrant, the rest by eq 213), the 2D one outside the ±90° band",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::relations::mean_load_ls_printed"],
        run: Run::MeanWind(check_mean_loads),
    },
];

/// Eq. (39) of Ch. 2 at β = θ = 0: the Scanlan-convention derivatives from the AD
/// Jacobians against the classic normal-wind quasi-steady forms.
fn check_classic(s: &Sample) -> Result<Option<Measured>> {
    let st = Setting {
        wind: MeanWind::new(0.0, 0.0, s.wind.u())?,
        section: s.section,
        model: s.model.as_ref(),
    };
    let e =
        from_linearisation(&COSTA3D.linearise(&st)?, &st).in_convention(Convention::Scanlan, 0.0);
    let p = classic_normal_wind(&c_gw_jet(&st)?);
    Ok(Some(Measured::printed(rel_err(&p.0, &e.0))))
}

/// The relation checks listed with costa3d's checks (after its flutter checks): the 3D
/// approach's flutter derivatives against the normal-wind theory's at β = θ = 0.
pub static COSTA3D_CHECKS: &[Check] = &[
    Check {
        id: "flutter.classic_normal_wind",
        source: "costa2023",
        audits: &[],
        uses: &["39", "104", "107", "108"],
        compares: "at β = θ = 0, the 18 AD derivatives of costa3d in the Scanlan convention vs the classic quasi-steady forms of eq 39 (Ch. 2): the 3D approach reduces to the normal-wind theory",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::normal::classic_normal_wind"],
        run: Run::MeanWind(check_classic),
    },
];

/// The relation checks listed with formulation `id`'s own checks in the audit (the
/// formulation root, [`super::DynFormulation::checks`], appends them): [`CHECKS`] with the
/// cosine rule's, [`COSTA3D_CHECKS`] with costa3d's.
pub fn listed_with(id: &str) -> &'static [Check] {
    match id {
        "costa3d" => COSTA3D_CHECKS,
        "cosine" => CHECKS,
        _ => &[],
    }
}
