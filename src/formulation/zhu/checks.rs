//! Audit checks of Zhu's formulation: the printed equations of seed 001 (source `xuzhu`:
//! eqs 2, 3, 4, 8, 12, 13), and the claims of thesis Table 1 about Zhu's theory (source
//! `costa2023`, auditing no equation: a claim is not a printed equation), among them the
//! errata of his motion-dependent model, which is **reconstructed** (Zhu 2002, eqs 5-12b,
//! 5-13, 5-16; not in the equation inventory).
//!
//! Every comparison is against an exact reference: the AD Jacobian of Zhu's non-linear
//! turbulence force, or for the motion-dependent forms the present theory's relative-wind
//! force (his formulation's own Jacobians, through the per-sample cache). The comparators
//! are public so that the mutation tests (`tests/zhu.rs`) can feed them wrong forms and
//! show that each check fails.

use super::flutter::{
    derivatives_from_reconstructed, derivatives_printed, p3_h3_a3_difference, p5_typo_effect,
    se_matrices_eq12_13, to_ls_convention, zhu_block_to_ls, P5Variant,
};
use super::motion::{
    a_delta_gw_difference, a_delta_gw_reconstructed, a_deltadot_gw_reconstructed,
    beta_tt_reconstructed, theta_tt_reconstructed,
};
use super::*;
use crate::check::{
    max_err, rel_err, Check, Draw, Erratum, ErratumKind, Measure, Measured, Run, Sample,
};
use crate::formulation::kinematics::{
    a_b_gw_from_jet, a_delta_gw_from_jet, aero_force_gw_eq73, aero_force_gw_eq74, beta_tt_linear,
    c_gw_jet, closed_form_from_jet, relative_angles,
};
use crate::formulation::scanlan::{from_linearisation, scanlan_matrices};
use crate::formulation::{cache, second_order, DynFormulation, Linearisation};
use crate::frames::MeanWind;
use nalgebra::{Matrix6, SVector};
use rand::Rng;
use std::sync::Arc;

const TOL: f64 = 1e-10;
/// Eq. 2's values near |β̄| = 90°: arcsin has condition $`1/\sqrt{1-x^2}`$ at $`x \to \pm1`$, so
/// double-precision rounding reaches $`\sqrt{\epsilon} \approx 10^{-8}`$ there (as in
/// `frames.beta_arccos_sgn`).
const TOL_EQ2: f64 = 1e-7;
/// A non-linear identity at finite turbulence (no linearisation, no division by cos θ):
/// rounding only.
const TOL_IDENTITY: f64 = 1e-12;

// ----- cached per-sample quantities -------------------------------------------------

fn jet(s: &Sample) -> Result<Arc<Jet>> {
    s.cached(("zhu", "jet"), || zhu_jet(&s.setting()))
}

fn lin(s: &Sample) -> Result<Arc<Linearisation>> {
    cache::linearisation(&ZHU, s)
}

/// The sample's 18 derivatives by AD of Zhu's force (the present theory's, for the motion).
fn ad_derivatives(s: &Sample) -> Result<Arc<FlutterDerivatives>> {
    s.cached(("zhu", "flutter_jacobian"), || {
        Ok(from_linearisation(lin(s)?.as_ref(), &s.setting()))
    })
}

fn printed_derivatives(s: &Sample, p5: P5Variant) -> Result<Arc<FlutterDerivatives>> {
    let key = match p5 {
        P5Variant::Printed => "eq5_16_printed",
        P5Variant::Corrected => "eq5_16_corrected",
    };
    s.cached(("zhu", key), || derivatives_printed(&s.setting(), p5))
}

// ----- comparators (public for the mutation tests) ----------------------------------

/// The norm of `x` relative to `scale` (absolute when `scale` = 0).
fn relative(x: f64, scale: f64) -> f64 {
    if scale > 0.0 {
        x / scale
    } else {
        x
    }
}

/// A candidate $`A_{b,Gw}`$ against the AD Jacobian of Zhu's turbulence force.
pub fn a_b_gw_error(s: &Sample, candidate: &Matrix6x3<f64>) -> Result<f64> {
    let j = cache::a_b_gw(&ZHU, s)?;
    Ok(rel_err(candidate.as_slice(), j.as_slice()))
}

/// A candidate $`A_{\Delta,Gw}`$ against the exact one (AD).
pub fn a_delta_gw_error(s: &Sample, candidate: &Matrix6<f64>) -> Result<f64> {
    Ok(rel_err(candidate.as_slice(), lin(s)?.a_delta.as_slice()))
}

/// A candidate $`A_{\dot\Delta,Gw}`$ against the exact one (AD).
pub fn a_deltadot_gw_error(s: &Sample, candidate: &Matrix6<f64>) -> Result<f64> {
    Ok(rel_err(candidate.as_slice(), lin(s)?.a_deltadot.as_slice()))
}

/// Derivatives `which` of a candidate (Ls, thesis convention, k-free) against the AD ones,
/// relative to the norm of all 18 AD derivatives (one derivative alone can pass through 0).
pub fn derivatives_error(
    s: &Sample,
    candidate: &FlutterDerivatives,
    which: &[usize],
) -> Result<f64> {
    let e = ad_derivatives(s)?;
    let d: f64 = which
        .iter()
        .map(|&i| (candidate.0[i] - e.0[i]).powi(2))
        .sum::<f64>()
        .sqrt();
    Ok(relative(d, e.norm()))
}

/// (candidate − AD) against an expected difference, on the derivatives `which`, relative
/// to the norm of the 18 AD derivatives.
pub fn difference_error(
    s: &Sample,
    candidate: &FlutterDerivatives,
    expected: &FlutterDerivatives,
    which: &[usize],
) -> Result<f64> {
    let e = ad_derivatives(s)?;
    let d: f64 = which
        .iter()
        .map(|&i| (candidate.0[i] - e.0[i] - expected.0[i]).powi(2))
        .sum::<f64>()
        .sqrt();
    Ok(relative(d, e.norm()))
}

/// The indices of `P3`, `H3`, `A3`.
pub const P3_H3_A3: [usize; 3] = [2, 8, 14];
/// The indices of the nine stiffness derivatives ($`i = 3, 4, 6`$).
pub const STIFFNESS: [usize; 9] = [2, 3, 5, 8, 9, 11, 14, 15, 17];
/// The indices of the nine damping derivatives ($`i = 1, 2, 5`$).
pub const DAMPING: [usize; 9] = [0, 1, 4, 6, 7, 10, 12, 13, 16];
/// The index of `P5`.
pub const P5: usize = 4;

/// The expected Zhu-minus-Costa difference of the stiffness derivatives (claim b):
/// $`P_3^*, H_3^*, A_3^*`$ by [`p3_h3_a3_difference`], zero for the other six.
pub fn expected_stiffness_difference(beta: f64, theta: f64, gw: &Jet) -> FlutterDerivatives {
    let [p3, h3, a3] = p3_h3_a3_difference(beta, theta, gw);
    let mut d = [0.0; 18];
    d[2] = p3;
    d[8] = h3;
    d[14] = a3;
    FlutterDerivatives(d)
}

// ----- eq. 2 -------------------------------------------------------------------------

/// Eq. 2 in a fixed $`qph`$ = Ls (no re-orientation of $`p`$) against the true yaw β from that
/// $`p`$, and eq. 2 under Zhu's convention against $`\bar\beta`$ of [`beta_bar_exact`]:
/// `(printed, corrected)` errors, values of (β̄, θ̄).
pub fn eq2_errors(s: &Sample) -> Result<(f64, f64)> {
    let (b, t) = (s.wind.beta(), s.wind.theta());
    let (bf, tf) = eq2_arcsin(&s.wind.t_ls_gw());
    let fixed = rel_err(&[bf, tf], &[b, t]);
    let axes = zhu_axes(&s.wind);
    let (bo, to) = mean_angles_eq2(&axes.t_lr_gw)?;
    let oriented = rel_err(&[bo, to], &[beta_bar_exact(b).0, t]);
    Ok((fixed, oriented))
}

fn check_eq2(s: &Sample) -> Result<Option<Measured>> {
    let (p, c) = eq2_errors(s)?;
    Ok(Some(Measured {
        printed: p,
        corrected: Some(c),
    }))
}

// ----- eqs 3 and 4, general elements ----------------------------------------------

/// A general element for the sample: Zhu's axes rolled by ψ ∈ [−60°, 60°] from the sample's
/// own generator (so $`T_{LrGw}`$ is a general rotation with $`t_{21} \ge 0`$).
pub fn rolled_axes(s: &Sample) -> Result<ZhuAxes> {
    let psi = s.rng().random_range(-60.0f64..=60.0).to_radians();
    ZhuAxes::rolled(&s.wind, psi)
}

fn value_and_jacobian(
    f: impl Fn(&SVector<DualSVec64<3>, 3>) -> Result<DualSVec64<3>>,
) -> Result<Vec<f64>> {
    let (v, j) = jacobian::<3, 1, _>(
        |a| Ok::<_, Error>(SVector::<_, 1>::new(f(&a)?)),
        &SVector::<f64, 3>::zeros(),
    )?;
    Ok(vec![v[0], j[(0, 0)], j[(0, 1)], j[(0, 2)]])
}

fn check_eq3(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let axes = rolled_axes(s)?;
    // the exact mean yaw, not eq 2's: this check is about the increment (eq 2's arcsin is
    // ill-conditioned at |β̄| = 90°, zhu.mean_angles_eq2)
    let bb = axes.beta_bar;
    let e = value_and_jacobian(|a| Ok(instantaneous_angles(&st, &axes, a)?.beta))?;
    let p = value_and_jacobian(|a| {
        Ok(c::<DualSVec64<3>>(bb) + delta_beta_eq3(&axes.t_lr_gw, st.wind.u(), a))
    })?;
    Ok(Some(Measured::printed(rel_err(&p, &e))))
}

fn check_eq4(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let axes = rolled_axes(s)?;
    let tb = axes.theta_bar;
    let e = value_and_jacobian(|a| Ok(instantaneous_angles(&st, &axes, a)?.theta))?;
    let p = value_and_jacobian(|a| {
        Ok(c::<DualSVec64<3>>(tb) + delta_theta_eq4(&axes.t_lr_gw, st.wind.u(), a))
    })?;
    Ok(Some(Measured::printed(rel_err(&p, &e))))
}

/// Where the check `zhu.beta_t_arcsin` skips: $`|\cos\bar\beta|`$ below this. The arcsin's derivative
/// divides by $`\sqrt{1 - x^2} = |\cos\bar\beta|`$ with $`1 - x^2`$ computed to an absolute
/// $`10^{-16}`$, so its relative rounding error is about $`10^{-16}/\cos^2\bar\beta`$: $`10^{-12}`$,
/// two decades below τ, at $`|\cos\bar\beta| = 10^{-2}`$ (0.57° about ±90°), where the form is
/// not differentiable at all in the limit.
pub const ARCSIN_SKIP: f64 = 1e-2;

fn check_beta_arcsin(s: &Sample) -> Result<Option<Measured>> {
    if s.wind.beta().cos().abs() < ARCSIN_SKIP {
        return Ok(None);
    }
    let st = s.setting();
    let axes = rolled_axes(s)?;
    let e = value_and_jacobian(|a| Ok(instantaneous_angles(&st, &axes, a)?.beta))?;
    let p = value_and_jacobian(|a| instantaneous_beta_arcsin(&st, &axes, a))?;
    Ok(Some(Measured::printed(rel_err(&p, &e))))
}

// ----- turbulence: the non-linear identity and eq. 8 --------------------------------

fn check_identity(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let a = s.direction * (0.1 * s.wind.u());
    let zhu = aero_force_gw(&st, &zhu_axes(&s.wind), &a)?;
    let costa = aero_force_gw_eq74(&st, &a)?;
    Ok(Some(Measured::printed(rel_err(
        zhu.as_slice(),
        costa.as_slice(),
    ))))
}

/// Eq. 8 under a reading of its subscripts, in Gw, against the AD Jacobian.
pub fn a_b_eq8_error(s: &Sample, reading: Eq8Reading) -> Result<f64> {
    let st = s.setting();
    let p = p6()
        * a_b_lwbar_from_jet(
            st.section,
            st.wind.u(),
            st.wind.theta(),
            jet(s)?.as_ref(),
            reading,
        );
    a_b_gw_error(s, &p)
}

fn check_eq8(s: &Sample) -> Result<Option<Measured>> {
    Ok(Some(Measured::printed(a_b_eq8_error(
        s,
        Eq8Reading::Recommended,
    )?)))
}

fn check_eq8_22(s: &Sample) -> Result<Option<Measured>> {
    Ok(Some(Measured {
        printed: a_b_eq8_error(s, Eq8Reading::Entry22AsDrag)?,
        corrected: Some(a_b_eq8_error(s, Eq8Reading::Recommended)?),
    }))
}

fn check_eq8_mq(s: &Sample) -> Result<Option<Measured>> {
    Ok(Some(Measured {
        printed: a_b_eq8_error(s, Eq8Reading::MqAsPitch)?,
        corrected: Some(a_b_eq8_error(s, Eq8Reading::Recommended)?),
    }))
}

/// $`A_{b,Gw}`$ of the kernel's exact force at rest (eq. 73), by forward-mode AD: the
/// Jacobian costa3d's turbulence force has.
fn exact_a_b_gw(st: &Setting) -> Result<nalgebra::Matrix6x3<f64>> {
    let (_, j) = crate::scalar::jacobian::<3, 6, _>(
        |a: SVector<num_dual::DualSVec64<3>, 3>| aero_force_gw_eq73(st, &a),
        &SVector::<f64, 3>::zeros(),
    )?;
    Ok(j)
}

fn check_claim_a(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let zhu = a_b_gw_eq8(&st)?;
    let printed90 = a_b_gw_from_jet(&st, &c_gw_jet(&st)?);
    let ad = exact_a_b_gw(&st)?;
    Ok(Some(Measured::printed(max_err([
        rel_err(zhu.as_slice(), printed90.as_slice()),
        rel_err(zhu.as_slice(), ad.as_slice()),
    ]))))
}

/// The second-order check ([`crate::formulation::second_order`]) of Zhu's printed linear
/// forces along turbulence and element velocity together (10 % of U each, the sample's
/// direction): eq. 8 (in Gw) and his reconstructed damping. (His stiffness is not in the
/// direction: it is known to be wrong, [`CHECKS`] `zhu.A_delta_Gw`.)
fn check_second_order(s: &Sample) -> Result<Option<Measured>> {
    if s.near_seam(2.0 * second_order::ANGLE_STEP) {
        return Ok(None);
    }
    let st = s.setting();
    let (d, u) = (s.direction, s.wind.u());
    let m = Motion {
        a: d * (0.1 * u),
        delta: Vector6::zeros(),
        delta_dot: Vector6::new(d[1], d[2], d[0], d[0], d[1], d[2]) * (0.1 * u),
    };
    let jp_m = a_b_gw_eq8(&st)? * m.a + a_deltadot_gw_reconstructed(&st)? * m.delta_dot;
    let (e, _) = second_order::remainder_error(&ZHU, &st, &m, &jp_m)?;
    Ok(Some(Measured::printed(e)))
}

// ----- eqs 12-13 ----------------------------------------------------------------------

/// Eqs 12–13 with random derivatives in Zhu's axes, mapped to Ls, against the Scanlan
/// layout of eqs 107–108 with the same derivatives mapped by ε: the layout identity.
pub fn se_layout_error(d: &Draw) -> Result<f64> {
    let mut rng = d.rng();
    let fd = FlutterDerivatives(std::array::from_fn(|_| rng.random_range(-5.0..5.0)));
    let s = if rng.random::<bool>() { 1.0 } else { -1.0 };
    let k = rng.random_range(0.05..3.0);
    let u = rng.random_range(1.0..80.0);
    let section = Section::new(
        rng.random_range(1.0..1.4),
        rng.random_range(5.0..50.0),
        rng.random_range(1.0..6.0),
    )?;
    let (a_s, a_d) = se_matrices_eq12_13(&fd, k, section, u)?;
    let (ad, add) = scanlan_matrices(&to_ls_convention(&fd, s), k, section, u)?;
    let blk = |m: &Matrix6<f64>| -> Matrix3<f64> { m.fixed_view::<3, 3>(1, 1).into_owned() };
    let mut p: Vec<f64> = zhu_block_to_ls(&a_s, s).iter().copied().collect();
    p.extend(zhu_block_to_ls(&a_d, s).iter());
    let mut e: Vec<f64> = blk(&ad).iter().copied().collect();
    e.extend(blk(&add).iter());
    Ok(rel_err(&p, &e))
}

fn check_se_layout(d: &Draw) -> Result<Option<Measured>> {
    Ok(Some(Measured::printed(se_layout_error(d)?)))
}

// ----- the reconstructed motion model -------------------------------------------------

/// Value and Jacobians w.r.t. the turbulence and the displacements at rest of an angle of
/// the motion (not w.r.t. the velocities: Zhu's angles carry none, his damping comes from
/// $`\bar A_{se}`$), flattened.
fn angle_at_rest(f: impl Fn(&Motion<DualSVec64<9>>) -> Result<DualSVec64<9>>) -> Result<Vec<f64>> {
    let (v, j) = jacobian::<9, 1, _>(
        |x: SVector<DualSVec64<9>, 9>| {
            let m = Motion {
                a: x.fixed_rows::<3>(0).into_owned(),
                delta: x.fixed_rows::<6>(3).into_owned(),
                delta_dot: Vector6::from_element(c::<DualSVec64<9>>(0.0)),
            };
            Ok::<_, Error>(SVector::<_, 1>::new(f(&m)?))
        },
        &SVector::<f64, 9>::zeros(),
    )?;
    let mut out = vec![v[0]];
    out.extend(j.iter());
    Ok(out)
}

fn check_theta_tt(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let e = angle_at_rest(|m| Ok(relative_angles(&st, m, Rotation::Vector)?.theta))?;
    let p = angle_at_rest(|m| Ok(theta_tt_reconstructed(&st, m)))?;
    Ok(Some(Measured::printed(rel_err(&p, &e))))
}

fn check_beta_tt(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let e = angle_at_rest(|m| Ok(relative_angles(&st, m, Rotation::Vector)?.beta))?;
    let p = angle_at_rest(|m| Ok(beta_tt_reconstructed(&st, m)))?;
    let corrected = angle_at_rest(|m| Ok(beta_tt_linear(&st, m)))?;
    Ok(Some(Measured {
        printed: rel_err(&p, &e),
        corrected: Some(rel_err(&corrected, &e)),
    }))
}

fn check_a_delta(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    Ok(Some(Measured {
        printed: a_delta_gw_error(s, &a_delta_gw_reconstructed(&st)?)?,
        corrected: Some(a_delta_gw_error(
            s,
            &a_delta_gw_from_jet(&st, &c_gw_jet(&st)?),
        )?),
    }))
}

/// (Zhu's reconstructed $`A_\Delta`$ − AD) against the closed-form difference of
/// `derivations/zhu-comparison.md` §7.2, relative to the norm of the AD matrix.
pub fn a_delta_difference_error(s: &Sample, expected: &Matrix6<f64>) -> Result<f64> {
    let st = s.setting();
    let l = lin(s)?;
    let diff = a_delta_gw_reconstructed(&st)? - l.a_delta - expected;
    Ok(relative(diff.norm(), l.a_delta.norm()))
}

fn check_a_delta_difference(s: &Sample) -> Result<Option<Measured>> {
    let expected = a_delta_gw_difference(&s.setting())?;
    Ok(Some(Measured::printed(a_delta_difference_error(
        s, &expected,
    )?)))
}

fn check_a_deltadot(s: &Sample) -> Result<Option<Measured>> {
    Ok(Some(Measured::printed(a_deltadot_gw_error(
        s,
        &a_deltadot_gw_reconstructed(&s.setting())?,
    )?)))
}

// ----- eq. 5-16 ------------------------------------------------------------------------

fn check_p3_h3_a3(s: &Sample) -> Result<Option<Measured>> {
    let zhu = printed_derivatives(s, P5Variant::Printed)?;
    let st = s.setting();
    let costa = closed_form_from_jet(st.wind.beta(), st.wind.theta(), &c_gw_jet(&st)?);
    Ok(Some(Measured {
        printed: derivatives_error(s, &zhu, &P3_H3_A3)?,
        corrected: Some(derivatives_error(s, &costa, &P3_H3_A3)?),
    }))
}

/// Claim (b) as issue 11 words it, "P3*, H3*, A3* agree at θ = 0", at the sample's β, U and
/// model with θ set to 0: `(claimed, corrected)`, the first the Zhu-minus-exact difference
/// (the claim says 0), the second that difference against §7.3's closed form at θ = 0.
pub fn claim_b_theta0_errors(s: &Sample) -> Result<(f64, f64)> {
    let st = Setting {
        wind: MeanWind::new(s.wind.beta(), 0.0, s.wind.u())?,
        ..s.setting()
    };
    let e = from_linearisation(&ZHU.linearise(&st)?, &st);
    let zhu = derivatives_printed(&st, P5Variant::Printed)?;
    let gw = c_gw_jet(&st)?;
    let expected = expected_stiffness_difference(st.wind.beta(), 0.0, &gw);
    let mut claimed = 0.0;
    let mut corrected = 0.0;
    for i in P3_H3_A3 {
        claimed += (zhu.0[i] - e.0[i]).powi(2);
        corrected += (zhu.0[i] - e.0[i] - expected.0[i]).powi(2);
    }
    Ok((
        relative(claimed.sqrt(), e.norm()),
        relative(corrected.sqrt(), e.norm()),
    ))
}

fn check_claim_b_theta0(s: &Sample) -> Result<Option<Measured>> {
    let (p, c) = claim_b_theta0_errors(s)?;
    Ok(Some(Measured {
        printed: p,
        corrected: Some(c),
    }))
}

fn check_claim_b_difference(s: &Sample) -> Result<Option<Measured>> {
    let zhu = printed_derivatives(s, P5Variant::Printed)?;
    let gw = c_gw_jet(&s.setting())?;
    let expected = expected_stiffness_difference(s.wind.beta(), s.wind.theta(), &gw);
    Ok(Some(Measured::printed(difference_error(
        s, &zhu, &expected, &STIFFNESS,
    )?)))
}

fn check_damping(s: &Sample) -> Result<Option<Measured>> {
    let zhu = printed_derivatives(s, P5Variant::Corrected)?;
    Ok(Some(Measured::printed(derivatives_error(
        s, &zhu, &DAMPING,
    )?)))
}

fn check_p5(s: &Sample) -> Result<Option<Measured>> {
    Ok(Some(Measured {
        printed: derivatives_error(s, &*printed_derivatives(s, P5Variant::Printed)?, &[P5])?,
        corrected: Some(derivatives_error(
            s,
            &*printed_derivatives(s, P5Variant::Corrected)?,
            &[P5],
        )?),
    }))
}

/// Claim (c) sized: (printed − corrected) $`P_5^*`$ against [`p5_typo_effect`], relative to the
/// norm of the 18 AD derivatives.
pub fn p5_typo_error(s: &Sample, expected: f64) -> Result<f64> {
    let p = printed_derivatives(s, P5Variant::Printed)?;
    let c = printed_derivatives(s, P5Variant::Corrected)?;
    let e = ad_derivatives(s)?;
    Ok(relative((p.0[P5] - c.0[P5] - expected).abs(), e.norm()))
}

fn check_claim_c(s: &Sample) -> Result<Option<Measured>> {
    let gw = c_gw_jet(&s.setting())?;
    let expected = p5_typo_effect(s.wind.beta(), s.wind.theta(), &gw);
    Ok(Some(Measured::printed(p5_typo_error(s, expected)?)))
}

/// Eq. 5-16 (corrected) in Zhu's axes at β̄, mapped by ε, against the derivatives of his
/// reconstructed matrices at Costa's β, all 18, relative to their norm.
pub fn axis_flip_error(s: &Sample, mapped: &FlutterDerivatives) -> Result<f64> {
    let r = derivatives_from_reconstructed(&s.setting())?;
    Ok(rel_err(&mapped.0, &r.0))
}

fn check_axis_flip(s: &Sample) -> Result<Option<Measured>> {
    let m = printed_derivatives(s, P5Variant::Corrected)?;
    Ok(Some(Measured::printed(axis_flip_error(s, &m)?)))
}

// ----- the register entries -----------------------------------------------------------

static XUZHU_EQ2: Erratum = Erratum {
    id: "xuzhu-eq2-convention",
    kind: ErratumKind::Clarification,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_READING),
    source: "xuzhu",
    equation: "2",
    entry: "β̄ = sin⁻¹(−t11/√(t11² + t21²))",
    printed: "the arcsin, for any T_LrGw",
    derived: "exact only with the p-axis oriented so that the mean wind has a non-negative p component (t21 ≥ 0), which is Zhu's convention as thesis Table 1 states it (\"the direction of the p-axis is dependent on the mean wind such that β̄ ≤ 90°\"); in a fixed qph (qph = Ls for every wind) it returns sgnβ·180° − β for |β| > 90° (β = 120° gives 60°, β = 180° gives 0), the yaw of the wind mirrored in the q-h plane, and its derivative has the wrong sign",
    evidence: "the check evaluates eq 2 in the fixed qph = Ls (printed) and in Zhu's re-oriented qph (corrected) over ]−180°, 180°]: the first fails for every |β| > 90°, the second is exact; the instantaneous arcsin yaw equals the atan2 one where t21 > 0 (zhu.beta_t_arcsin) and minus its derivative otherwise (tests/zhu.rs)",
};

static XUZHU_EQ8_22: Erratum = Erratum {
    id: "xuzhu-eq8-entry22",
    kind: ErratumKind::Clarification,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_READING),
    source: "xuzhu",
    equation: "8",
    entry: "(2,2), the v column of the drag row",
    printed: "B(C_{D_q̄} + C'β_{D_p̄}/cos θ0): no coefficient C_{D_q̄} exists; the nearest literal reading keeps the letter D, C_{D_p̄}",
    derived: "B(C_{C_q̄} + C'β_{D_p̄}/cos θ0)",
    evidence: "the list after eq 8 has no D_q̄ coefficient; the moment row with the same role, (5,2), prints C_{M_ᾱ}, the q̄ moment, so (2,2) is the q̄ force C_{C_q̄}; with it eq 8 equals the AD Jacobian of Zhu's non-linear force at every sample (zhu.A_b_eq8), while C_{D_p̄} fails at every sample (this check)",
};

static XUZHU_EQ8_MQ: Erratum = Erratum {
    id: "xuzhu-eq8-mq",
    kind: ErratumKind::Clarification,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_READING),
    source: "xuzhu",
    equation: "8",
    entry: "(4,2), (5,3), (6,1)–(6,3): C_{M_q̄}",
    printed: "C_{M_q̄}, read as the moment about q̄, C_{M_ᾱ}",
    derived: "C_{M_φ̄}, the yawing moment",
    evidence: "the list after eq 8 has M_φ̄ and no M_q̄; rows 4–6 repeat rows 1–3 with C → M_ᾱ, D → M_γ̄, L → M_φ̄, which forces φ̄; read as M_ᾱ the yawing row (6,1) would copy the pitching row's 2B²C_{M_ᾱ}; with φ̄ eq 8 is exact (zhu.A_b_eq8), with ᾱ it fails at every sample (this check)",
};

static ZHU2002_BETA_TT: Erratum = Erratum {
    id: "zhu2002-eq5-12b-beta",
    kind: ErratumKind::Erratum,
    extraction: crate::check::Extraction::NotAMark("the printed form is a reconstruction from thesis Table 1 whose row says in words that Δr_z ≠ Δr_Zw/cos θ for θ ≠ 0; the garbled glyph 'Δrr?' is read from that condition (see the evidence), so the discrepancy does not rest on a mark"),
    source: "zhu2002",
    equation: "5-12b (Zhu 2002; reconstructed from thesis Table 1)",
    entry: "β~~, the bridge-rotation term",
    printed: "β~~ ≈ β + v/(U cos θ) − Δr_z",
    derived: "β~~ ≈ β + v/(U cos θ) − Δr_Zw/cos θ (costa2023 eq 94); the difference is tanθ(sinβ Δr_x − cosβ Δr_y), zero at θ = 0, as Table 1 says (\"Δr_z ≠ Δr_Zw/cos θ, for θ ≠ 0\")",
    evidence: "the AD derivative of the exact relative yaw (eqs 61-69) w.r.t. the rotations equals eq 94 and not the reconstructed form wherever θ ≠ 0; the extracted 'Δrr?' of Table 1 is read Δr_z because the row's own 'for θ ≠ 0' needs equality at θ = 0 (derivations/zhu-comparison.md, Restorations)",
};

static ZHU2002_STIFFNESS: Erratum = Erratum {
    id: "zhu2002-eq5-13-stiffness",
    kind: ErratumKind::Erratum,
    extraction: crate::check::Extraction::NotAMark("a whole motion-dependent transformation is absent, reconstructed from Table 1's words"),
    source: "zhu2002",
    equation: "5-13 (Zhu 2002; reconstructed from thesis Table 1)",
    entry: "A_Δ,Gw, the rotation columns",
    printed: "½ρU² B [0 0 0 −sinθ C'β_Gw  C'θ_Gw  −cosθ C'β_Gw]: the force changes through the angles of eq 5-12b only, with no motion-dependent transformation",
    derived: "eq 101 (costa2023); the difference is ½ρU² B d [0 0 0 1 0 −tanθ], d = −sinθ C'β_Gw + [0, C_Zw, −C_Yv, 0, C_rZw, −C_rYv]: the yaw error of eq 5-12b plus the missing T (present at every θ); exact for rotations about the element's z only",
    evidence: "thesis Table 1 (the yaw inaccuracy and the missing T_Lw~Lw~~ 'in the second term of the right side of eq. 5-13'); the AD Jacobian of the exact relative-wind force equals eq 101 and not the reconstruction; the difference is exactly the rank-one form above (zhu.A_delta_difference); the P3*, H3*, A3* of the secondary transcription of eq 5-16 equal those of the reconstruction (zhu.axis_flip)",
};

static ZHU2002_P3H3A3: Erratum = Erratum {
    id: "zhu2002-eq5-16-p3-h3-a3",
    kind: ErratumKind::Erratum,
    extraction: crate::check::Extraction::NotAMark("the printed form is the thesis author's public script, a text source and not a PDF extraction, and whole terms differ"),
    source: "zhu2002",
    equation: "5-16 (Zhu 2002; reconstructed: the transcription in the thesis author's public script)",
    entry: "P3*, H3*, A3*",
    printed: "k²P3* = −[sinβ̄cosβ̄ C'θ_Cq̄ + cos²β̄ cosθ̄ C'θ_Dp̄ − cos²β̄ sinθ̄ C'θ_Lh̄], k²H3* = −[cosβ̄ sinθ̄ C'θ_Dp̄ + cosβ̄ cosθ̄ C'θ_Lh̄], k²A3* = −[cos²β̄ C'θ_Mᾱ − sinβ̄cosβ̄cosθ̄ C'θ_Mγ̄ + sinβ̄cosβ̄sinθ̄ C'θ_Mφ̄] (the C'θ terms of eqs 110, 113, 116 only)",
    derived: "costa2023 eqs 110, 113, 116; Zhu minus Costa is the closed form of derivations/zhu-comparison.md §7.3, at θ = 0 C_Zw sin²β, C_Yv sinβ, C_rZw sinβcosβ (zhu.claim_b_difference), of the order of the derivatives themselves",
    evidence: "thesis Table 1 ('the quasi-static expressions of P3*, H3* and A3* in eq. 5-16 are inaccurate'); the derivatives of the exact relative-wind force (AD) equal eqs 110, 113, 116 and not the transcription; the other 15 agree (zhu.damping_eq5_16, zhu.claim_b_difference)",
};

static ZHU2002_P5: Erratum = Erratum {
    id: "zhu2002-eq5-16c-p5",
    kind: ErratumKind::Erratum,
    extraction: crate::check::Extraction::NotAMark("the printed form is the thesis author's public script (a text source, not an extraction); Table 1 states the typo in words, and the extraction has distinct glyphs for β̄ and θ̄ (see the evidence)"),
    source: "zhu2002",
    equation: "5-16c (Zhu 2002; reconstructed: the transcription in the thesis author's public script)",
    entry: "P5*, the C'θ_Cq̄ term",
    printed: "sinβ̄ cosβ̄ C'θ_Cq̄",
    derived: "sinβ̄ cosθ̄ C'θ_Cq̄ (thesis Table 1); printed minus corrected is kΔP5* = C'θ_Yv sinβ(|cosβ| − cosθ) in Ls (zhu.claim_c), up to the whole term at β = ±90°",
    evidence: "thesis Table 1 states the typo; with the correction eq 5-16c equals eq 111 and the AD derivative of the exact force at every sample; independently of Costa, P5* (row y, column z) must change sign under Zhu's own p flip (ε = s), and every term of 5-16c is odd in (sinβ̄, cosβ̄) except the printed sinβ̄cosβ̄; the extraction has distinct glyphs for cos β̄ and cos θ̄ in the two forms",
};

static CLAIM_B_THETA0: Erratum = Erratum {
    id: "table1-claim-b-theta0",
    kind: ErratumKind::RefutedClaim,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_CLAIM),
    source: "costa2023",
    equation: "Table 1 (Sec. 3.8), row 'motion-dependent forces', as paraphrased by issue 11 claim (b)",
    entry: "P3*, H3*, A3* of Zhu's eq 5-16 (reconstructed) 'agree at θ = 0'",
    printed: "Zhu's P3*, H3*, A3* differ from the present theory when θ ≠ 0 and agree at θ = 0",
    derived: "at θ = 0 they differ by k²ΔP3* = C_Zw sin²β, k²ΔH3* = C_Yv sinβ, k²ΔA3* = C_rZw sinβcosβ (the missing motion-dependent T acts at every θ); they agree at β = 0° and 180° for every θ; only the yaw-error part of the difference vanishes at θ = 0",
    evidence: "the AD derivatives of the exact relative-wind force at (β, θ = 0) differ from the reconstruction by the closed form above at every sample with sin β ≠ 0 (this check, corrected side exact). Table 1 itself limits only the β~~ inaccuracy to θ ≠ 0 and never claims agreement at θ = 0: the refuted statement is the paraphrase, not the thesis",
};

/// The Zhu checks.
pub static CHECKS: &[Check] = &[
    Check {
        id: "zhu.mean_angles_eq2",
        source: "xuzhu",
        audits: &["2"],
        uses: &[],
        compares: "eq 2 (arcsin) of T_LrGw vs the true mean yaw and inclination in qph, over β in ]−180°, 180°]: in a fixed qph = Ls (printed) and with Zhu's p-axis orientation t21 ≥ 0 (corrected)",
        measure: Measure::Relative,
        tolerance: TOL_EQ2,
        erratum: Some(&XUZHU_EQ2),
        code: &["formulation::zhu::mean_angles_eq2", "formulation::zhu::eq2_arcsin", "formulation::zhu::beta_bar_exact"],
        run: Run::MeanWind(check_eq2),
    },
    Check {
        id: "zhu.delta_beta_eq3",
        source: "xuzhu",
        audits: &["3"],
        uses: &["2"],
        compares: "β(t) = atan2(−V_q, V_p) of the transient wind in qph: value and AD Jacobian at a = 0 vs β̄ + eq 3, for a general T_LrGw (Gw rolled by up to ±60° about X_u)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::zhu::delta_beta_eq3", "formulation::zhu::instantaneous_angles"],
        run: Run::MeanWind(check_eq3),
    },
    Check {
        id: "zhu.delta_theta_eq4",
        source: "xuzhu",
        audits: &["4"],
        uses: &["2"],
        compares: "θ(t) = asin(V_h/|V|) in qph: value and AD Jacobian at a = 0 vs θ̄ + eq 4, for a general T_LrGw (rolled by up to ±60°)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::zhu::delta_theta_eq4", "formulation::zhu::instantaneous_angles"],
        run: Run::MeanWind(check_eq4),
    },
    Check {
        id: "zhu.beta_t_arcsin",
        source: "xuzhu",
        audits: &[],
        uses: &["2"],
        compares: "eq 2's arcsin form applied to the transient wind vs its atan2 form: value and AD Jacobian at a = 0 (general T_LrGw; skips |cos β| < 1e-2, 0.57° about ±90°, where the arcsin's derivative loses 1e-16/cos²β of relative precision and in the limit does not exist)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::zhu::instantaneous_beta_arcsin"],
        run: Run::MeanWind(check_beta_arcsin),
    },
    Check {
        id: "zhu.A_b_eq8",
        source: "xuzhu",
        audits: &["8"],
        uses: &["2", "3", "4"],
        compares: "P6 · eq 8 (χ = 1, (2,2) read C_Cq̄, M_q̄ read M_φ̄, Zhu's coefficients from the Ls model) vs the AD Jacobian of Zhu's non-linear turbulence force at a = 0, in Gw",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::zhu::a_b_lwbar_from_jet", "formulation::zhu::aero_force_lwbar"],
        run: Run::MeanWind(check_eq8),
    },
    Check {
        id: "zhu.A_b_eq8.entry22",
        source: "xuzhu",
        audits: &["8"],
        uses: &[],
        compares: "eq 8 with the garbled (2,2) C_{D_q̄} read as C_{D_p̄} (printed) and as C_{C_q̄} (corrected) vs the AD Jacobian of Zhu's force",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&XUZHU_EQ8_22),
        code: &["formulation::zhu::a_b_lwbar_from_jet"],
        run: Run::MeanWind(check_eq8_22),
    },
    Check {
        id: "zhu.A_b_eq8.Mq",
        source: "xuzhu",
        audits: &["8"],
        uses: &[],
        compares: "eq 8 with the garbled C_{M_q̄} read as C_{M_ᾱ} (printed) and as C_{M_φ̄} (corrected) vs the AD Jacobian of Zhu's force",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&XUZHU_EQ8_MQ),
        code: &["formulation::zhu::a_b_lwbar_from_jet"],
        run: Run::MeanWind(check_eq8_mq),
    },
    Check {
        id: "zhu.se_layout_eq12_13",
        source: "xuzhu",
        audits: &["12", "13"],
        uses: &["9", "10", "11"],
        compares: "A_S, A_D of eqs 12–13 in (α, p, h) from random derivatives in Zhu's axes, mapped to Ls (y, z, rx) by the axis map, vs the eq 107–108 layout with the derivatives times ε (random s, K, U, ρ, B)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::zhu::flutter::se_matrices_eq12_13", "formulation::zhu::flutter::zhu_block_to_ls"],
        run: Run::Draws(check_se_layout),
    },
    Check {
        id: "zhu.second_order",
        source: "xuzhu",
        audits: &[],
        uses: &["8"],
        compares: "remainder (f(εm) − f(0) − ε(P6·eq 8 a + A_Δ̇,Zhu Δ̇) − ε³/6 D³f)/ε² vs ½ mᵀHm of Zhu's non-linear force, m = 10 % turbulence and element velocity, ε for a 1e-3 rad flow-angle step",
        measure: Measure::Relative,
        tolerance: second_order::TOLERANCE,
        erratum: None,
        code: &["formulation::second_order::remainder_error", "formulation::zhu::a_b_gw_eq8"],
        run: Run::MeanWind(check_second_order),
    },
    Check {
        id: "zhu.f_ad_identity",
        source: "costa2023",
        audits: &[],
        uses: &["74"],
        compares: "Table 1, instantaneous wind systems: Zhu's non-linear force (his angles in qph, q~p~h~ → q̄p̄h̄, P6 to Gw) vs eq 74 at the finite turbulence 0.1 U·d",
        measure: Measure::Relative,
        tolerance: TOL_IDENTITY,
        erratum: None,
        code: &["formulation::zhu::aero_force_gw", "formulation::kinematics::quasi_steady::aero_force_gw_eq74"],
        run: Run::MeanWind(check_identity),
    },
    Check {
        id: "zhu.claim_a",
        source: "costa2023",
        audits: &[],
        uses: &["90"],
        compares: "Table 1 claim (a), the turbulence matrices agree: P6 · eq 8 (Zhu, χ = 1) vs eq 90 as printed and vs the AD Jacobian of the present theory's force, in Gw (largest of the two)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::zhu::a_b_gw_eq8", "formulation::kinematics::linear::a_b_gw_from_jet"],
        run: Run::MeanWind(check_claim_a),
    },
    Check {
        id: "zhu.theta_tt",
        source: "costa2023",
        audits: &[],
        uses: &["95"],
        compares: "Zhu's θ~~ (eq 5-12b, reconstructed) vs the exact relative inclination: value and AD derivatives w.r.t. a and Δ at rest",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::zhu::motion::theta_tt_reconstructed"],
        run: Run::MeanWind(check_theta_tt),
    },
    Check {
        id: "zhu.beta_tt",
        source: "costa2023",
        audits: &[],
        uses: &["94"],
        compares: "Zhu's β~~ (eq 5-12b, reconstructed; printed) and eq 94 (corrected) vs the exact relative yaw: value and AD derivatives w.r.t. a and Δ at rest",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&ZHU2002_BETA_TT),
        code: &["formulation::zhu::motion::beta_tt_reconstructed", "formulation::kinematics::relative::beta_tt_linear"],
        run: Run::MeanWind(check_beta_tt),
    },
    Check {
        id: "zhu.A_delta_Gw",
        source: "costa2023",
        audits: &[],
        uses: &["101"],
        compares: "Zhu's A_Δ,Gw (eqs 5-12b, 5-13, reconstructed; printed) and eq 101 (corrected) vs the AD Jacobian of the exact relative-wind force w.r.t. Δ",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&ZHU2002_STIFFNESS),
        code: &["formulation::zhu::motion::a_delta_gw_reconstructed", "formulation::kinematics::linear::a_delta_gw_from_jet"],
        run: Run::MeanWind(check_a_delta),
    },
    Check {
        id: "zhu.A_delta_difference",
        source: "costa2023",
        audits: &[],
        uses: &["96", "101"],
        compares: "Table 1's diagnosis complete: (Zhu's A_Δ,Gw − AD) vs ½ρU² B d [0 0 0 1 0 −tanθ] (yaw error + missing T), relative to the AD matrix",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::zhu::motion::a_delta_gw_difference"],
        run: Run::MeanWind(check_a_delta_difference),
    },
    Check {
        id: "zhu.claim_d",
        source: "costa2023",
        audits: &[],
        uses: &["102", "103"],
        compares: "Table 1 claim (d), damping unaffected: Zhu's A_Δ̇,Gw = [−P6·eq 8 | 0] (A_se = A_b(χ = 1), reconstructed) vs the AD Jacobian of the exact relative-wind force w.r.t. Δ̇",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::zhu::motion::a_deltadot_gw_reconstructed"],
        run: Run::MeanWind(check_a_deltadot),
    },
    Check {
        id: "zhu.damping_eq5_16",
        source: "costa2023",
        audits: &[],
        uses: &["109", "111", "112", "114", "115", "117"],
        compares: "claim (d) in derivatives: the nine damping derivatives (i = 1, 2, 5) of eq 5-16 (reconstructed, P5* corrected, Zhu's axes, mapped by ε) vs the AD derivatives, relative to all 18",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::zhu::flutter::eq5_16", "formulation::zhu::flutter::to_ls_convention"],
        run: Run::MeanWind(check_damping),
    },
    Check {
        id: "zhu.P3_H3_A3",
        source: "costa2023",
        audits: &[],
        uses: &["110", "113", "116"],
        compares: "P3*, H3*, A3* of eq 5-16 (reconstructed; printed) and of eqs 110, 113, 116 (corrected) vs the AD derivatives, relative to all 18",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&ZHU2002_P3H3A3),
        code: &["formulation::zhu::flutter::eq5_16"],
        run: Run::MeanWind(check_p3_h3_a3),
    },
    Check {
        id: "zhu.claim_b_theta0",
        source: "costa2023",
        audits: &[],
        uses: &["110", "113", "116"],
        compares: "claim (b) as worded in issue 11, at (β, θ = 0): Zhu − AD for P3*, H3*, A3* vs 0 (the claim) and vs C_Zw sin²β, C_Yv sinβ, C_rZw sinβcosβ (corrected), relative to all 18",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&CLAIM_B_THETA0),
        code: &["formulation::zhu::flutter::p3_h3_a3_difference"],
        run: Run::MeanWind(check_claim_b_theta0),
    },
    Check {
        id: "zhu.claim_b_difference",
        source: "costa2023",
        audits: &[],
        uses: &["110", "113", "116"],
        compares: "claim (b) sized: Zhu − AD for the nine stiffness derivatives (i = 3, 4, 6) vs the closed-form differences of P3*, H3*, A3* (zhu-comparison §7.3) and 0 for the other six, relative to all 18",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::zhu::flutter::p3_h3_a3_difference"],
        run: Run::MeanWind(check_claim_b_difference),
    },
    Check {
        id: "zhu.P5_eq5_16",
        source: "costa2023",
        audits: &[],
        uses: &["111"],
        compares: "P5* of eq 5-16c (reconstructed) with sinβ̄cosβ̄ C'θ_Cq̄ (printed) and sinβ̄cosθ̄ C'θ_Cq̄ (corrected), in Zhu's axes mapped by ε, vs the AD derivative, relative to all 18",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&ZHU2002_P5),
        code: &["formulation::zhu::flutter::eq5_16"],
        run: Run::MeanWind(check_p5),
    },
    Check {
        id: "zhu.claim_c",
        source: "costa2023",
        audits: &[],
        uses: &["111"],
        compares: "Table 1 claim (c) sized: printed − corrected P5* of eq 5-16c (evaluated in Zhu's axes, mapped by ε = s) vs C'θ_Yv sinβ(|cosβ| − cosθ), relative to all 18",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::zhu::flutter::p5_typo_effect"],
        run: Run::MeanWind(check_claim_c),
    },
    Check {
        id: "zhu.axis_flip",
        source: "costa2023",
        audits: &[],
        uses: &["104", "107", "108"],
        compares: "Table 1 row 1: eq 5-16 (corrected) in Zhu's axes at β̄, times ε, vs the derivatives of his reconstructed A_Δ, A_Δ̇ at Costa's β (eqs 104–108), all 18: the transcription against Table 1's description, both p orientations",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::zhu::flutter::to_ls_convention", "formulation::zhu::flutter::derivatives_from_reconstructed"],
        run: Run::MeanWind(check_axis_flip),
    },
];
