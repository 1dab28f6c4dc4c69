//! Audit checks of the consultancy model (seed 002, ids `S<section>-<k>`).
//!
//! Each check differentiates a non-linear definition exactly (forward-mode AD at zero
//! turbulence) and compares value and Jacobian with the printed form. The reference of the
//! printed linear model is the exact Jacobian of the report's *own* non-linear model
//! (S2.3.1-1 with the decisions of `derivations/consultancy.md` Sec. 8), not Costa's 3D
//! model. The default reading's checks audit the printed equations; the other readings'
//! checks audit nothing (the register speaks for the adopted reading) but pin their
//! differences from it.

use super::frames::{
    force_gw_literal, node_angles, t_g_n, t_g_w, t_ls_n, third_rotation_angle, wind_axes,
    wind_rotation_angles,
};
use super::*;
use crate::check::{
    max_err, pinned_err, rel_err, Check, Draw, Erratum, ErratumKind, Measure, Measured, Run, Sample,
};
use crate::formulation::{cache, kinematics, second_order};
use crate::frames::{r_x, r_y, r_z, t_ls_lw};
use num_dual::DualNum;
use rand::Rng;
use std::f64::consts::PI;

/// The first-order dual of the turbulence checks.
type D3 = DualSVec64<3>;

const TOL: f64 = 1e-10;

/// |cos β̄| below which the checks of the normal-plane and sweep readings skip a sample:
/// their inverse maps divide by |cos β̄| (the sweep readings through a square root of a
/// difference of order cos²β̄), so rounding grows as 1/|cos β̄| and faster; at 0.1 it stays
/// well inside τ. The default reading has no such skip.
pub const VARIANT_MIN_COS_BETA: f64 = 0.1;

/// Value and Jacobian at a = 0 of a map of the turbulence, flattened as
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

fn flat9<D: Real>(m: &Matrix3<D>) -> SVector<D, 9> {
    SVector::<D, 9>::from_fn(|k, _| m[(k / 3, k % 3)])
}

fn one<D: Real>(x: D) -> SVector<D, 1> {
    SVector::<D, 1>::new(x)
}

/// A random element orientation $`T_{G,Ls} = R_Z(a)R_Y(b)R_X(c)`$, the girder at most 69° from
/// the horizontal (never vertical).
pub fn random_orientation(rng: &mut impl Rng) -> Matrix3<f64> {
    let a = rng.random_range(-PI..PI);
    let b = rng.random_range(-1.2..1.2);
    let g = rng.random_range(-PI..PI);
    r_z(a) * r_y(b) * r_x(g)
}

// ---------------------------------------------------------------- frames

fn check_t_gn(d: &Draw) -> Result<Option<Measured>> {
    let mut rng = d.rng();
    let phi = [
        rng.random_range(-PI..PI),
        rng.random_range(0.05..3.09),
        rng.random_range(-PI..PI),
    ];
    let printed = t_g_n(phi);
    let intrinsic = (r_z(phi[0]) * r_y(phi[1]) * r_z(phi[2])).transpose();
    let e1 = rel_err(printed.as_slice(), intrinsic.as_slice());
    let e2 = (printed * printed.transpose() - Matrix3::identity()).norm()
        + (printed.determinant() - 1.0).abs();
    // The node angles of a random element rebuild its node axes (z, -y, x of Ls).
    let t = random_orientation(&mut rng);
    let rebuilt = t_g_n(node_angles(&t)?);
    let expected = (t * t_ls_n()).transpose();
    let e3 = rel_err(rebuilt.as_slice(), expected.as_slice());
    Ok(Some(Measured::printed(max_err([e1, e2, e3]))))
}

/// $`\vec U_G(a) = T_{G,Gw}[U+u, v, w]^T`$ for an element with Ls axes `t` in G.
fn wind_g<D: Real>(s: &Setting, t: &Matrix3<f64>, a: &Vector3<D>) -> Vector3<D> {
    (t * s.wind.t_ls_gw()).map(c::<D>) * Vector3::new(a[0] + c::<D>(s.wind.u()), a[1], a[2])
}

fn check_t_gw(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let mut rng = s.rng();
    let t = random_orientation(&mut rng);
    let psi3: f64 = rng.random_range(-PI..PI);
    let printed = value_and_jacobian::<3>(|a| {
        let u = wind_g(&st, &t, a);
        let (p1, p2) = wind_rotation_angles(&u)?;
        Ok(t_g_w([p1, p2, c(psi3)]) * u)
    })?;
    let exact = value_and_jacobian::<3>(|a| {
        let u = wind_g(&st, &t, a);
        let z = c(0.0);
        Ok(Vector3::new(u.dot(&u).sqrt(), z, z))
    })?;
    Ok(Some(Measured::printed(rel_err(&printed, &exact))))
}

/// $`\mathbf T_{G\rightarrow W}`$ of the relative wind of turbulence `a` by the printed matrices,
/// the text's ψ₁, ψ₂ and the third-rotation rule with the deck normal of `t`.
fn t_g_to_w_rule<D: Real>(s: &Setting, t: &Matrix3<f64>, a: &Vector3<D>) -> Result<Matrix3<D>> {
    let u = wind_g(s, t, a);
    let (p1, p2) = wind_rotation_angles(&u)?;
    let n: Vector3<D> = t.column(2).into_owned().map(c::<D>);
    let p3 = third_rotation_angle(p1, p2, &n)?;
    Ok(t_g_w([p1, p2, p3]))
}

fn check_third_rotation(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let t = random_orientation(&mut s.rng());
    let a_f = s.direction * (0.2 * s.wind.u());
    // T_GW by the rule vs Costa's T_G,Ls T_LsLw(β~, θ~) (value and Jacobian at a = 0), and
    // the same at 20 % turbulence, and vs the vector form of the rule.
    let rule = value_and_jacobian::<9>(|a| Ok(flat9(&t_g_to_w_rule(&st, &t, a)?.transpose())))?;
    let costa = value_and_jacobian::<9>(|a| {
        let ang = kinematics::instantaneous_angles(&st, a)?;
        Ok(flat9(&(t.map(c::<D3>) * t_ls_lw(ang.beta, ang.theta))))
    })?;
    let rule_f = t_g_to_w_rule(&st, &t, &a_f)?.transpose();
    let ang = kinematics::instantaneous_angles(&st, &a_f)?;
    let costa_f = t * t_ls_lw(ang.beta, ang.theta);
    let vector_f = t * wind_axes(
        &kinematics::wind_ls(&st, &a_f),
        &Vector3::new(0.0, 0.0, 1.0),
    )?;
    let e = max_err([
        rel_err(&rule, &costa),
        rel_err(rule_f.as_slice(), costa_f.as_slice()),
        rel_err(vector_f.as_slice(), costa_f.as_slice()),
    ]);
    Ok(Some(Measured::printed(e)))
}

fn check_literal(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let t = random_orientation(&mut s.rng());
    let r = Reading::Inclination;
    let lit = value_and_jacobian::<6>(|a| force_gw_literal(&st, r, &t, a))?;
    let ls = value_and_jacobian::<6>(|a| force_gw_turbulence(&st, r, a))?;
    let a_f = s.direction * (0.2 * s.wind.u());
    let lit_f = force_gw_literal(&st, r, &t, &a_f)?;
    let ls_f = force_gw_turbulence(&st, r, &a_f)?;
    Ok(Some(Measured::printed(max_err([
        rel_err(&lit, &ls),
        rel_err(lit_f.as_slice(), ls_f.as_slice()),
    ]))))
}

// ---------------------------------------------------------------- S2.3.2-1 … -12

fn check_u_w(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let t = random_orientation(&mut s.rng());
    let static_w = t_g_to_w_rule(&st, &t, &Vector3::<f64>::zeros())?;
    let printed = value_and_jacobian::<3>(|a| Ok(static_w.map(c) * wind_g(&st, &t, a)))?;
    let exact =
        value_and_jacobian::<3>(|a| Ok(Vector3::new(a[0] + c::<D3>(st.wind.u()), a[1], a[2])))?;
    Ok(Some(Measured::printed(rel_err(&printed, &exact))))
}

fn check_u2(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let exact = value_and_jacobian::<1>(|a| Ok(one(kinematics::u2_exact(&st, a))))?;
    let printed = value_and_jacobian::<1>(|a| Ok(one(u2_printed(&st, a))))?;
    Ok(Some(Measured::printed(rel_err(&printed, &exact))))
}

/// The reading's α (first) or β (second) of the wind of turbulence `a`.
fn reading_angle<D: Real>(s: &Setting, r: Reading, a: &Vector3<D>, alpha: bool) -> Result<D> {
    let (al, be) = r.angles(&kinematics::wind_ls(s, a), side(s.wind.beta()))?;
    Ok(if alpha { al } else { be })
}

/// The predicted printed − exact difference of S2.3.2-6's α′ under reading `r`, flattened
/// as by `value_and_jacobian` (`[value, ∂u, ∂v, ∂w]`): the value is the mean angle on both
/// sides; the exact increment is $`dα_R = J_{R,00}\,w/U + J_{R,01}\,v/(U\cos\theta)`$ (Costa's
/// $`d\theta = w/U`$, $`d\beta = v/(U\cos\theta)`$, eqs 80–81, through the closed-form
/// [`Reading::jacobian_closed`]), the printed one $`w/U`$.
pub fn alpha_prime_difference(s: &Setting, r: Reading) -> [f64; 4] {
    let (u, t) = (s.wind.u(), s.wind.theta());
    let j = r.jacobian_closed(s.wind.beta(), t);
    [0.0, 0.0, -j[(0, 1)] / (u * t.cos()), (1.0 - j[(0, 0)]) / u]
}

/// The predicted printed − exact difference of S2.3.2-7's β′ (the yaw in the deck plane,
/// reading inclination), flattened as [`alpha_prime_difference`]: only $`\partial_v`$,
/// $`1/U - 1/(U\cos\theta)`$.
pub fn beta_prime_difference(s: &Setting) -> [f64; 4] {
    let u = s.wind.u();
    [0.0, 0.0, 1.0 / u - 1.0 / (u * s.wind.theta().cos()), 0.0]
}

/// The predicted printed − exact difference of S2.3.2-12 (either printed form), flattened as
/// `value_and_jacobian` of the row-major 3 × 3 matrix: both forms are
/// $`I + [(0, -w/U, v/U)]_\times`$ to first order, the exact one (eq 82) has the roll
/// $`v\tan\theta/U`$ about $`X_W`$, so only $`\partial_v`$ of (2,3) (+tan θ/U) and of (3,2)
/// (−tan θ/U) differ.
pub fn t_wp_w_difference(s: &Setting) -> [f64; 36] {
    let k = s.wind.theta().tan() / s.wind.u();
    let mut d = [0.0; 36];
    d[4 * 5 + 2] = k; // (2,3), ∂v
    d[4 * 7 + 2] = -k; // (3,2), ∂v
    d
}

/// The predicted printed − exact difference of S2.3.2-8/-9 in W′, flattened as
/// `value_and_jacobian`: only $`\partial_v`$, $`q\,\partial_\beta C_k\,(1 - \sec\theta)/U`$ with
/// $`q = \tfrac12\rho U^2`$ and the jet of [`c_fm_jet`].
pub fn f_wp_difference(s: &Setting, j: &CfJet) -> [f64; 24] {
    let u = s.wind.u();
    let q = 0.5 * s.section.rho() * u * u;
    let f = (1.0 - 1.0 / s.wind.theta().cos()) / u;
    let mut d = [0.0; 24];
    for k in 0..6 {
        d[4 * k + 2] = q * j.d_beta[k] * f;
    }
    d
}

/// S2.3.2-6, one printed form (`atan`: the left, $`\operatorname{atan}\frac{w}{U+u}`$; else the
/// right, $`w/U`$): printed under the literal side-view reading α_yz; corrected the max of
/// the same form under the adopted inclination reading and of the printed form minus its
/// predicted difference under α_yz ([`alpha_prime_difference`]).
fn alpha_prime_at(s: &Sample, atan: bool) -> Result<Option<Measured>> {
    let st = s.setting();
    if !Reading::NormalPlane.defined_at(s.wind.beta()) {
        return Ok(None);
    }
    let form = |r: Reading| -> Result<(Vec<f64>, Vec<f64>)> {
        let (a0, _) = mean_angles(&st, r)?;
        let exact = value_and_jacobian::<1>(|a| Ok(one(reading_angle(&st, r, a, true)?)))?;
        let printed = value_and_jacobian::<1>(|a| {
            let (l, lin) = alpha_prime_printed(&st, a);
            Ok(one(if atan { l } else { lin } + c::<D3>(a0)))
        })?;
        Ok((printed, exact))
    };
    let (p_yz, e_yz) = form(Reading::NormalPlane)?;
    let (p_incl, e_incl) = form(Reading::Inclination)?;
    let d = alpha_prime_difference(&st, Reading::NormalPlane);
    Ok(Some(Measured {
        printed: rel_err(&p_yz, &e_yz),
        corrected: Some(max_err([
            rel_err(&p_incl, &e_incl),
            pinned_err(&p_yz, &d, &e_yz),
        ])),
    }))
}

fn check_alpha_prime(s: &Sample) -> Result<Option<Measured>> {
    alpha_prime_at(s, false)
}

fn check_alpha_prime_atan(s: &Sample) -> Result<Option<Measured>> {
    alpha_prime_at(s, true)
}

/// S2.3.2-7, one printed form (as [`alpha_prime_at`]); corrected the max of eq 80
/// (β̄ + v/(U cos θ)) and of the printed form minus [`beta_prime_difference`].
fn beta_prime_at(s: &Sample, atan: bool) -> Result<Option<Measured>> {
    let st = s.setting();
    let r = Reading::Inclination;
    let b0 = s.wind.beta();
    let exact = value_and_jacobian::<1>(|a| Ok(one(reading_angle(&st, r, a, false)?)))?;
    let printed = value_and_jacobian::<1>(|a| {
        let (l, lin) = beta_prime_printed(&st, a);
        Ok(one(if atan { l } else { lin } + c::<D3>(b0)))
    })?;
    let corrected = value_and_jacobian::<1>(|a| Ok(one(kinematics::beta_linear(&st, a))))?;
    Ok(Some(Measured {
        printed: rel_err(&printed, &exact),
        corrected: Some(max_err([
            rel_err(&corrected, &exact),
            pinned_err(&printed, &beta_prime_difference(&st), &exact),
        ])),
    }))
}

fn check_beta_prime(s: &Sample) -> Result<Option<Measured>> {
    beta_prime_at(s, false)
}

fn check_beta_prime_atan(s: &Sample) -> Result<Option<Measured>> {
    beta_prime_at(s, true)
}

fn check_f_wp(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let r = Reading::Inclination;
    let j = c_fm_jet(&st, r)?;
    let ct = s.wind.theta().cos();
    let exact = value_and_jacobian::<6>(|a| f_wp_exact(&st, r, a))?;
    let printed = value_and_jacobian::<6>(|a| f_wp_printed(&st, r, a))?;
    let corrected = value_and_jacobian::<6>(|a| Ok(f_wp_from_jet(&st, &j, a, ct)))?;
    Ok(Some(Measured {
        printed: rel_err(&printed, &exact),
        corrected: Some(max_err([
            rel_err(&corrected, &exact),
            pinned_err(&printed, &f_wp_difference(&st, &j), &exact),
        ])),
    }))
}

/// S2.3.2-12, one printed form (`left`: the matrix of the atan forms of α′, β′; else the
/// right, linear one); corrected the max of eq 82 and of the printed form minus
/// [`t_wp_w_difference`].
fn t_wp_w_at(s: &Sample, left: bool) -> Result<Option<Measured>> {
    let st = s.setting();
    let exact = value_and_jacobian::<9>(|a| Ok(flat9(&t_wp_w_exact(&st, a)?)))?;
    let printed = if left {
        value_and_jacobian::<9>(|a| {
            let (al, be) = (alpha_prime_printed(&st, a).0, beta_prime_printed(&st, a).0);
            Ok(flat9(&t_wp_w_printed(al, be)))
        })?
    } else {
        value_and_jacobian::<9>(|a| Ok(flat9(&t_wp_w_printed_linear(&st, a))))?
    };
    let corrected = value_and_jacobian::<9>(|a| Ok(flat9(&kinematics::t_gw_lw_linear(&st, a))))?;
    Ok(Some(Measured {
        printed: rel_err(&printed, &exact),
        corrected: Some(max_err([
            rel_err(&corrected, &exact),
            pinned_err(&printed, &t_wp_w_difference(&st), &exact),
        ])),
    }))
}

fn check_t_wp_w(s: &Sample) -> Result<Option<Measured>> {
    t_wp_w_at(s, false)
}

fn check_t_wp_w_left(s: &Sample) -> Result<Option<Measured>> {
    t_wp_w_at(s, true)
}

// ---------------------------------------------------------------- S2.3.2-15 … -20

/// Row `r` of `p` against row `r` of the exact `j`, relative to the Frobenius norm of `j`'s
/// force rows (r < 3) or moment rows (r ≥ 3): a row that vanishes or nearly vanishes in the
/// reference (F_Y, M_X, M_Z) is measured on the scale of its block, so rounding is not
/// amplified, while a wrong entry still shows at its own size.
fn row_err(p: &Matrix6x3<f64>, j: &Matrix6x3<f64>, r: usize) -> f64 {
    let off = if r < 3 { 0 } else { 3 };
    let blk = j.fixed_view::<3, 3>(off, 0).norm();
    let d = (p.row(r) - j.row(r)).norm();
    if blk > 0.0 {
        d / blk
    } else {
        d
    }
}

fn rows_at(s: &Sample, r: usize, erratum: bool) -> Result<Option<Measured>> {
    let st = s.setting();
    let j = cache::a_b_gw(&CONSULTANCY, s)?;
    let p = a_b_gw_closed_form(&st, Reading::Inclination)?;
    let printed = row_err(&p, &j, r);
    let corrected = if erratum {
        let d = block6(&t_gw_w(&st.wind)) * a_b_w_derived(&st)?;
        let shifted = p - a_b_difference_predicted(&st, Reading::Inclination)?;
        Some(max_err([row_err(&d, &j, r), row_err(&shifted, &j, r)]))
    } else {
        None
    };
    Ok(Some(Measured { printed, corrected }))
}

fn check_row_fx(s: &Sample) -> Result<Option<Measured>> {
    rows_at(s, 0, true)
}
fn check_row_fy(s: &Sample) -> Result<Option<Measured>> {
    rows_at(s, 1, true)
}
fn check_row_fz(s: &Sample) -> Result<Option<Measured>> {
    rows_at(s, 2, true)
}
fn check_row_mx(s: &Sample) -> Result<Option<Measured>> {
    rows_at(s, 3, false)
}
fn check_row_my(s: &Sample) -> Result<Option<Measured>> {
    rows_at(s, 4, true)
}
fn check_row_mz(s: &Sample) -> Result<Option<Measured>> {
    rows_at(s, 5, true)
}

fn check_derived(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let j = cache::a_b_gw(&CONSULTANCY, s)?;
    let d = block6(&t_gw_w(&st.wind)) * a_b_w_derived(&st)?;
    Ok(Some(Measured::printed(rel_err(d.as_slice(), j.as_slice()))))
}

/// Whether a reading's checks skip the sample (see [`VARIANT_MIN_COS_BETA`]).
fn variant_skips(r: Reading, s: &Sample) -> bool {
    r != Reading::Inclination && s.wind.beta().cos().abs() < VARIANT_MIN_COS_BETA
}

/// printed − AD Jacobian of reading `R` vs the predicted difference, relative to the
/// Jacobian's norm.
fn check_reading<const R: usize>(s: &Sample) -> Result<Option<Measured>> {
    let r = Reading::ALL[R];
    if variant_skips(r, s) {
        return Ok(None);
    }
    let st = s.setting();
    let f = of(r);
    let j = cache::a_b_gw(f, s)?;
    let p = a_b_gw_closed_form(&st, r)?;
    let d = a_b_difference_predicted(&st, r)?;
    let lhs = p - *j;
    Ok(Some(Measured::printed(
        (lhs - d).norm() / j.norm().max(f64::MIN_POSITIVE),
    )))
}

/// The non-linear model of reading `R` is that of the default: the same Jacobian at a = 0
/// and the same force at 20 % turbulence.
fn check_invariance<const R: usize>(s: &Sample) -> Result<Option<Measured>> {
    let r = Reading::ALL[R];
    if variant_skips(r, s) {
        return Ok(None);
    }
    let st = s.setting();
    let j = cache::a_b_gw(of(r), s)?;
    let j0 = cache::a_b_gw(&CONSULTANCY, s)?;
    let a = s.direction * (0.2 * s.wind.u());
    let jac_err = rel_err(j.as_slice(), j0.as_slice());
    // 20 % turbulence may turn the wind close to (or across) the plane normal to the girder,
    // where this reading is ill-conditioned (or undefined): the same |cos β| criterion as
    // for the mean wind then leaves the Jacobians only.
    let u = kinematics::wind_ls(&st, &a);
    if (u[1] * side(s.wind.beta())) < VARIANT_MIN_COS_BETA * u.xy().norm() {
        return Ok(Some(Measured::printed(jac_err)));
    }
    let f = force_gw_turbulence(&st, r, &a)?;
    let f0 = force_gw_turbulence(&st, Reading::Inclination, &a)?;
    Ok(Some(Measured::printed(max_err([
        jac_err,
        rel_err(f.as_slice(), f0.as_slice()),
    ]))))
}

/// The second-order check ([`second_order::remainder_error`]) of the default reading, with
/// a linear form that is exact, so that a pass proves the force is smooth and its first-order
/// term is that form: along the sample's 10 %-turbulence direction with the *derived* exact
/// form (Sec. 6, independent of AD), and along its projection on the (u, w) plane with the
/// *printed* form, whose u and w columns are exact at every mean wind (its v column is not
/// where θ ≠ 0, the refuted claims; a printed J_p along v would fail by design).
fn check_second_order(s: &Sample) -> Result<Option<Measured>> {
    if s.near_seam(2.0 * second_order::ANGLE_STEP) {
        return Ok(None);
    }
    let st = s.setting();
    let a = s.direction * (0.1 * s.wind.u());
    let derived = block6(&t_gw_w(&st.wind)) * a_b_w_derived(&st)?;
    let (e1, _) =
        second_order::remainder_error(&CONSULTANCY, &st, &Motion::turbulence(a), &(derived * a))?;
    let auw = Vector3::new(a[0], 0.0, a[2]);
    let e2 = if auw.norm() > 1e-3 * a.norm() {
        let p = a_b_gw_closed_form(&st, Reading::Inclination)?;
        second_order::remainder_error(&CONSULTANCY, &st, &Motion::turbulence(auw), &(p * auw))?.0
    } else {
        0.0
    };
    Ok(Some(Measured::printed(max_err([e1, e2]))))
}

// ---------------------------------------------------------------- errata

macro_rules! ruled_out {
    () => {
        " How a misreading was ruled out: seed 002 is Markdown with LaTeX, not a glyph-doubled \
         extraction, and the formula is read verbatim from its LaTeX source. The six printed rows \
         S2.3.2-15 … -20 are exactly what S2.3.2-8/9, the right form of S2.3.2-12 and S2.3.2-13/14 \
         give with products of small terms dropped (checked symbolically), so neither the \
         transcription nor the report's algebra is at fault: the discrepancy is in the \
         approximation, which the report says holds whenever u, v, w << U (line 119) 'neglecting \
         all higher order terms' (line 125); hence a refuted claim, not an erratum. The reference is \
         the exact Jacobian of the report's own non-linear model S2.3.1-1, with the node x-axis = \
         the deck normal (inferred from the third-rotation rule; the other axes make the model \
         degenerate, they do not rescue the printed form). Exact at θ = 0."
    };
}

/// S2.3.2-6 under the literal side-view reading.
pub static ALPHA_READING: Erratum = Erratum {
    id: "consultancy-S2.3.2-6-reading",
    kind: ErratumKind::Clarification,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_READING),
    source: "consultancy",
    equation: "S2.3.2-6",
    entry: "α′ ≈ w/U as the increment of the angle of attack",
    printed: "α′ = atan(w/(U+u)) ≈ w/U",
    derived: "exact to first order when α is the inclination of the relative wind to the deck plane (reading inclination: Costa's θ); wrong under the literal side-view reading α = α_yz (the angle in the plane normal to the girder), whose increment is w/(U|cos β|) at θ = 0",
    evidence: "Fig. 2-2 is lost; its caption (a side view 'with bridge axis normal to the figure') suggests α_yz. But α′ = atan(w/(U+u)) is the elevation of the relative wind above W's XY-plane, and T_W′→W (S2.3.2-12) rotates by α′ in W's XZ-plane, the plane of the 2D CFD (S2.3.2-13/14) and of Sec. 3.2's oblique cut ('for each skew angle, a new cross section'): an angle of attack in that plane is the inclination α_incl. Under α_yz, S2.3.2-6 would be wrong even for a horizontal wind on a level deck (by 1/|cos β|). The check measures the printed α′ under α_yz (printed) and under α_incl (corrected); β = ±90°, where α_yz is undefined, is skipped.",
};

/// S2.3.2-7: β′ ≈ v/U.
pub static BETA_SEC: Erratum = Erratum {
    id: "consultancy-S2.3.2-7-sec",
    kind: ErratumKind::RefutedClaim,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_CLAIM),
    source: "consultancy",
    equation: "S2.3.2-7",
    entry: "β′ as the increment of the skew angle",
    printed: "β′ = atan(v/(U+u)) ≈ v/U",
    derived: "v/(U cos θ) (Costa eq 80)",
    evidence: concat!(
        "β′ = v/U is right as the rotation of the wind about Z_W, but the coefficient's skew angle is the yaw in the deck plane, tilted by θ against W's XY-plane, whose increment is v/(U cos θ) (the AD ratio is sec θ). Line 123: `\\beta' = \\text{atan} \\frac{v}{U+u} \\approx \\frac{v}{U}`.",
        ruled_out!()
    ),
};

/// S2.3.2-8/-9: the v term.
pub static F_WP_SEC: Erratum = Erratum {
    id: "consultancy-S2.3.2-8-sec",
    kind: ErratumKind::RefutedClaim,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_CLAIM),
    source: "consultancy",
    equation: "S2.3.2-8, S2.3.2-9",
    entry: "the v term of F_W′ and M_W′",
    printed: "∂_β C(ᾱ, β̄) v/U",
    derived: "∂_β C(ᾱ, β̄) v/(U cos θ)",
    evidence: concat!("A consequence of S2.3.2-7 (β′ ≈ v/U).", ruled_out!()),
};

/// S2.3.2-12: the missing roll.
pub static T_WP_W_ROLL: Erratum = Erratum {
    id: "consultancy-S2.3.2-12-roll",
    kind: ErratumKind::RefutedClaim,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_CLAIM),
    source: "consultancy",
    equation: "S2.3.2-12",
    entry: "(2,3) and (3,2)",
    printed: "0 and 0 (the left form: −Sβ′Sα′ and 0)",
    derived: "−v tan θ/U and +v tan θ/U (Costa eq 82)",
    evidence: concat!(
        "Both printed forms are R_Z(β′)R_Y(−α′) (multiplied out, the left form is exactly that product): no rotation about X_W, so Y_W′ stays in W's XY-plane. The dynamic system defined by the third-rotation rule keeps Y_W′ in the deck plane, tilted by θ: to first order the exact transform is I + [δ]× with δ = (v tan θ/U, −w/U, v/U), eq (82). Line 137: `1 & -v/U & -w/U \\\\ v/U & 1 & 0 \\\\ w/U & 0 & 1`. The left form with α′ = atan(w/(U+u)) also differs at second order (the exact elevation is atan(w/√((U+u)²+v²))), which a first-order check does not see.",
        ruled_out!()
    ),
};

/// S2.3.2-15: F_X, v.
pub static ROW_FX: Erratum = Erratum {
    id: "consultancy-S2.3.2-15-v",
    kind: ErratumKind::RefutedClaim,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_CLAIM),
    source: "consultancy",
    equation: "S2.3.2-15",
    entry: "F_X, v entry (× ½ρU)",
    printed: "∂_β C_FX",
    derived: "∂_β C_FX / cos θ",
    evidence: concat!(
        "From S2.3.2-7 (β′ ≈ v/U); u and w entries exact.",
        ruled_out!()
    ),
};

/// S2.3.2-16: F_Y, v.
pub static ROW_FY: Erratum = Erratum {
    id: "consultancy-S2.3.2-16-v",
    kind: ErratumKind::RefutedClaim,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_CLAIM),
    source: "consultancy",
    equation: "S2.3.2-16",
    entry: "F_Y, v entry (× ½ρU)",
    printed: "C_FX",
    derived: "C_FX − C_FZ tan θ",
    evidence: concat!(
        "From the roll missing in S2.3.2-12: the lift C_FZ along Z_W′ gets a Y_W component −v tan θ/U. Line 149: `F_Y = 1/2 \\rho U^2 \\left(C_{FX}(\\bar{\\alpha}, \\bar{\\beta}) \\frac{v}{U} \\right)`.",
        ruled_out!()
    ),
};

/// S2.3.2-17: F_Z, v.
pub static ROW_FZ: Erratum = Erratum {
    id: "consultancy-S2.3.2-17-v",
    kind: ErratumKind::RefutedClaim,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_CLAIM),
    source: "consultancy",
    equation: "S2.3.2-17",
    entry: "F_Z, v entry (× ½ρU)",
    printed: "∂_β C_FZ",
    derived: "∂_β C_FZ / cos θ",
    evidence: concat!(
        "From S2.3.2-7 (β′ ≈ v/U); u and w entries exact.",
        ruled_out!()
    ),
};

/// S2.3.2-19: M_Y, v.
pub static ROW_MY: Erratum = Erratum {
    id: "consultancy-S2.3.2-19-v",
    kind: ErratumKind::RefutedClaim,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_CLAIM),
    source: "consultancy",
    equation: "S2.3.2-19",
    entry: "M_Y, v entry (× ½ρU)",
    printed: "∂_β C_MY",
    derived: "∂_β C_MY / cos θ",
    evidence: concat!(
        "From S2.3.2-7 (β′ ≈ v/U); u and w entries exact.",
        ruled_out!()
    ),
};

/// S2.3.2-20: M_Z, v.
pub static ROW_MZ: Erratum = Erratum {
    id: "consultancy-S2.3.2-20-v",
    kind: ErratumKind::RefutedClaim,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_CLAIM),
    source: "consultancy",
    equation: "S2.3.2-20",
    entry: "M_Z, v entry (× ½ρU)",
    printed: "0 (M_Z = 0)",
    derived: "C_MY tan θ",
    evidence: concat!(
        "From the roll missing in S2.3.2-12: the moment C_MY about Y_W′ gets a Z_W component v tan θ/U. Line 157: `M_Z = 0`.",
        ruled_out!()
    ),
};

// ---------------------------------------------------------------- the lists

const ROWS_USES: &[&str] = &[
    "S2.3.1-1",
    "S2.3.2-3",
    "S2.3.2-4",
    "S2.3.2-5",
    "S2.3.2-10",
    "S2.3.2-11",
    "S2.3.2-13",
    "S2.3.2-14",
    "S3.2-1",
    "S3.2-2",
    "S3.2-3",
];
const ROW_CODE: &[&str] = &[
    "formulation::consultancy::a_b_w_printed",
    "formulation::consultancy::a_b_w_from_jet",
    "formulation::consultancy::a_b_gw_jacobian",
    "formulation::consultancy::a_b_w_derived",
    "formulation::consultancy::a_b_difference_predicted",
];
const ROW_COMPARES: &str = "row of the printed A_b (S2.3.2-15 … -20, reading inclination, in Gw) vs the same row of the AD Jacobian of the non-linear model S2.3.1-1 at a = 0, relative to the exact force (moment) block; corrected: the max of the derived exact row (Sec. 6) and of the printed row minus its predicted difference (a_b_difference_predicted), so the discrepancy itself is pinned";

macro_rules! row_check {
    ($id:literal, $eq:literal, $erratum:expr, $run:ident) => {
        Check {
            id: $id,
            source: "consultancy",
            audits: &[$eq],
            uses: ROWS_USES,
            compares: ROW_COMPARES,
            measure: Measure::Relative,
            tolerance: TOL,
            erratum: $erratum,
            code: ROW_CODE,
            run: Run::MeanWind($run),
        }
    };
}

/// The default reading's checks.
pub static CHECKS: &[Check] = &[
    Check {
        id: "consultancy.T_GN_S2.2.1",
        source: "consultancy",
        audits: &["S2.2.1-1", "S2.2.1-2", "S2.2.1-3", "S2.2.1-4"],
        uses: &[],
        compares: "product of the printed N matrices at random (φ1, φ2, φ3) vs (R_Z(φ1) R_Y(φ2) R_Z(φ3))ᵀ, the intrinsic Z-Y-Z rotation, and its orthogonality and determinant; the node angles of a random element rebuild its node axes (z, −y, x of Ls)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::consultancy::frames::t_g_n", "formulation::consultancy::frames::node_angles"],
        run: Run::Draws(check_t_gn),
    },
    Check {
        id: "consultancy.T_GW_S2.2.2",
        source: "consultancy",
        audits: &["S2.2.2-1", "S2.2.2-2", "S2.2.2-3", "S2.2.2-4"],
        uses: &[],
        compares: "printed T_G→W with the text's ψ1 = atan2(V, U), ψ2 = atan2(W, √(U²+V²)) and a random ψ3, applied to the relative wind U_G of a random element: value and AD Jacobian vs (|U_G|, 0, 0) (X_W along the wind; with S2.2.1-3's sign of the second rotation it would not be: the opposite signs are required, not an erratum)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::consultancy::frames::t_g_w", "formulation::consultancy::frames::wind_rotation_angles"],
        run: Run::MeanWind(check_t_gw),
    },
    Check {
        id: "consultancy.third_rotation",
        source: "consultancy",
        audits: &[],
        uses: &["S2.2.2-1", "S2.2.2-2", "S2.2.2-3", "S2.2.2-4"],
        compares: "T_GW by the printed matrices and the third-rotation rule ψ3 = atan2(−e1·n, e2·n) (node x-axis = deck normal n, Z_W·n > 0) vs Costa's T_G,Ls T_LsLw(β~, θ~): value and AD Jacobian at a = 0 (static W = Gw), and at 20 % turbulence, and the vector form of the rule",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::consultancy::frames::third_rotation_angle", "formulation::consultancy::frames::wind_axes"],
        run: Run::MeanWind(check_third_rotation),
    },
    Check {
        id: "consultancy.literal_G",
        source: "consultancy",
        audits: &[],
        uses: &["S2.2.1-1", "S2.2.2-1", "S2.2.2-5", "S2.3.1-1", "S2.3.2-13", "S2.3.2-14", "S3.2-1", "S3.2-2", "S3.2-3"],
        compares: "the non-linear force built literally in G for a random element (printed rotations, ψ rules, α and β from U_N, S2.3.1-1, S2.2.2-5 to N, back to Gw) vs the formulation's force in Ls/Gw: value and AD Jacobian at a = 0, and value at 20 % turbulence",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::consultancy::frames::force_gw_literal", "formulation::consultancy::force_gw_turbulence"],
        run: Run::MeanWind(check_literal),
    },
    Check {
        id: "consultancy.U_W_S2.3.2-1",
        source: "consultancy",
        audits: &["S2.3.2-1"],
        uses: &["S2.2.2-1"],
        compares: "static T_G→W (mean relative wind, third-rotation rule) applied to the relative wind of a random element: value and AD Jacobian vs (U+u, v, w)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::consultancy::frames::t_g_w", "formulation::consultancy::t_gw_w"],
        run: Run::MeanWind(check_u_w),
    },
    Check {
        id: "consultancy.U2_S2.3.2-2",
        source: "consultancy",
        audits: &["S2.3.2-2"],
        uses: &["S2.3.2-1"],
        compares: "|U_W|² = (U+u)² + v² + w²: value and AD Jacobian at a = 0 vs printed U²(1 + 2u/U)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::consultancy::u2_printed"],
        run: Run::MeanWind(check_u2),
    },
    Check {
        id: "consultancy.alpha_prime_S2.3.2-6",
        source: "consultancy",
        audits: &["S2.3.2-6"],
        uses: &["S2.3.1-1"],
        compares: "α(a) of the relative wind, value and AD Jacobian at a = 0, vs the right printed form ᾱ + w/U: printed measured under the literal side-view reading α_yz; corrected the max of the same under the inclination α_incl (the adopted reading) and of printed − predicted difference under α_yz (∂w (1 − J_R,00)/U, ∂v −J_R,01/(U cos θ)); β = ±90° skipped (α_yz undefined)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&ALPHA_READING),
        code: &["formulation::consultancy::alpha_prime_printed", "formulation::consultancy::checks::alpha_prime_difference"],
        run: Run::MeanWind(check_alpha_prime),
    },
    Check {
        id: "consultancy.alpha_prime_S2.3.2-6.atan",
        source: "consultancy",
        audits: &["S2.3.2-6"],
        uses: &["S2.3.1-1"],
        compares: "as consultancy.alpha_prime_S2.3.2-6, for the left printed form ᾱ + atan(w/(U+u))",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&ALPHA_READING),
        code: &["formulation::consultancy::alpha_prime_printed", "formulation::consultancy::checks::alpha_prime_difference"],
        run: Run::MeanWind(check_alpha_prime_atan),
    },
    Check {
        id: "consultancy.beta_prime_S2.3.2-7",
        source: "consultancy",
        audits: &["S2.3.2-7"],
        uses: &["S2.3.1-1"],
        compares: "β(a) of the relative wind (yaw in the deck plane), value and AD Jacobian at a = 0, vs the right printed form β̄ + v/U; corrected the max of β̄ + v/(U cos θ) (eq 80) and of printed − predicted difference (∂v 1/U − 1/(U cos θ))",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&BETA_SEC),
        code: &["formulation::consultancy::beta_prime_printed", "formulation::consultancy::checks::beta_prime_difference"],
        run: Run::MeanWind(check_beta_prime),
    },
    Check {
        id: "consultancy.beta_prime_S2.3.2-7.atan",
        source: "consultancy",
        audits: &["S2.3.2-7"],
        uses: &["S2.3.1-1"],
        compares: "as consultancy.beta_prime_S2.3.2-7, for the left printed form β̄ + atan(v/(U+u))",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&BETA_SEC),
        code: &["formulation::consultancy::beta_prime_printed", "formulation::consultancy::checks::beta_prime_difference"],
        run: Run::MeanWind(check_beta_prime_atan),
    },
    Check {
        id: "consultancy.F_Wp_S2.3.2-8",
        source: "consultancy",
        audits: &["S2.3.2-8", "S2.3.2-9"],
        uses: &["S2.3.1-1", "S2.3.2-3", "S2.3.2-4", "S2.3.2-5", "S2.3.2-6", "S2.3.2-7", "S2.3.2-13", "S2.3.2-14"],
        compares: "W′ components ½ρ|U~|² C(α(a), β(a)) (not rotated): value and AD Jacobian at a = 0 vs the printed expansion; corrected the max of the v term ∂βC v/(U cos θ) and of printed − predicted difference (∂v q ∂βC (1 − sec θ)/U)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&F_WP_SEC),
        code: &["formulation::consultancy::f_wp_printed", "formulation::consultancy::f_wp_exact", "formulation::consultancy::checks::f_wp_difference"],
        run: Run::MeanWind(check_f_wp),
    },
    Check {
        id: "consultancy.T_WpW_S2.3.2-12",
        source: "consultancy",
        audits: &["S2.3.2-12"],
        uses: &["S2.3.2-6", "S2.3.2-7"],
        compares: "exact T_W′→W (W′ by the third-rotation rule): value and AD Jacobian at a = 0 vs the right printed form [1, −v/U, −w/U; v/U, 1, 0; w/U, 0, 1]; corrected the max of eq 82 (roll ∓v tan θ/U) and of printed − predicted difference (∂v of (2,3) +tan θ/U, of (3,2) −tan θ/U)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&T_WP_W_ROLL),
        code: &["formulation::consultancy::t_wp_w_printed_linear", "formulation::consultancy::t_wp_w_exact", "formulation::consultancy::checks::t_wp_w_difference"],
        run: Run::MeanWind(check_t_wp_w),
    },
    Check {
        id: "consultancy.T_WpW_S2.3.2-12.left",
        source: "consultancy",
        audits: &["S2.3.2-12"],
        uses: &["S2.3.2-6", "S2.3.2-7"],
        compares: "as consultancy.T_WpW_S2.3.2-12, for the left printed form (Cβ′Cα′, −Sβ′, …) with the atan forms of α′, β′ (first order: the same predicted difference)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&T_WP_W_ROLL),
        code: &["formulation::consultancy::t_wp_w_printed", "formulation::consultancy::t_wp_w_exact", "formulation::consultancy::checks::t_wp_w_difference"],
        run: Run::MeanWind(check_t_wp_w_left),
    },
    row_check!("consultancy.F_X_S2.3.2-15", "S2.3.2-15", Some(&ROW_FX), check_row_fx),
    row_check!("consultancy.F_Y_S2.3.2-16", "S2.3.2-16", Some(&ROW_FY), check_row_fy),
    row_check!("consultancy.F_Z_S2.3.2-17", "S2.3.2-17", Some(&ROW_FZ), check_row_fz),
    row_check!("consultancy.M_X_S2.3.2-18", "S2.3.2-18", None, check_row_mx),
    row_check!("consultancy.M_Y_S2.3.2-19", "S2.3.2-19", Some(&ROW_MY), check_row_my),
    row_check!("consultancy.M_Z_S2.3.2-20", "S2.3.2-20", Some(&ROW_MZ), check_row_mz),
    Check {
        id: "consultancy.A_b_derived",
        source: "consultancy",
        audits: &[],
        uses: &["S2.3.1-1"],
        compares: "the derived exact A_b (Sec. 6: ∂βc/cos θ, the roll terms ∓c tan θ) vs the AD Jacobian of the non-linear model",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::consultancy::a_b_w_derived", "formulation::consultancy::a_b_gw_jacobian"],
        run: Run::MeanWind(check_derived),
    },
    Check {
        id: "consultancy.A_b_reading",
        source: "consultancy",
        audits: &[],
        uses: &["S2.3.2-15", "S2.3.2-16", "S2.3.2-17", "S2.3.2-18", "S2.3.2-19", "S2.3.2-20"],
        compares: "printed − AD Jacobian (reading inclination) vs the predicted difference q[∂θc, ∂βc](J_R⁻¹ − diag(1, sec θ)) (J_R = I) plus the roll entries +q c_Z tan θ (F_Y, v), −q c_M tan θ (M_Z, v), relative to the Jacobian",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::consultancy::a_b_difference_predicted"],
        run: Run::MeanWind(check_reading::<0>),
    },
    Check {
        id: "consultancy.second_order",
        source: "consultancy",
        audits: &[],
        uses: &["S2.3.1-1", "S2.3.2-15", "S2.3.2-17", "S2.3.2-19"],
        compares: "remainder (f~(εa) − f~(0) − ε J_p a − ε³/6 D³f)/ε² vs ½ aᵀHa (AD, third-order dual along a): a = 10 % turbulence with J_p the derived exact form (Sec. 6), and a's (u, w) part with J_p the printed form (exact in its u, w columns); ε for a 1e-3 rad flow-angle step",
        measure: Measure::Relative,
        tolerance: second_order::TOLERANCE,
        erratum: None,
        code: &["formulation::second_order::remainder_error", "formulation::consultancy::a_b_w_derived"],
        run: Run::MeanWind(check_second_order),
    },
];

macro_rules! variant_checks {
    ($name:ident, $r:literal, $id_reading:literal, $id_invariance:literal) => {
        /// A non-default reading's checks: audit nothing, pin its difference.
        pub static $name: &[Check] = &[
            Check {
                id: $id_reading,
                source: "consultancy",
                audits: &[],
                uses: &["S2.3.2-15", "S2.3.2-16", "S2.3.2-17", "S2.3.2-18", "S2.3.2-19", "S2.3.2-20"],
                compares: "printed − AD Jacobian under this reading vs the predicted difference q[∂θc, ∂βc](J_R⁻¹ − diag(1, sec θ)) (J_R in closed form) plus the roll entries, relative to the Jacobian; |cos β| < 0.1 skipped (J_R⁻¹ amplifies rounding as 1/|cos β|)",
                measure: Measure::Relative,
                tolerance: TOL,
                erratum: None,
                code: &["formulation::consultancy::a_b_difference_predicted", "formulation::consultancy::a_b_w_printed"],
                run: Run::MeanWind(check_reading::<$r>),
            },
            Check {
                id: $id_invariance,
                source: "consultancy",
                audits: &[],
                uses: &["S2.3.1-1"],
                compares: "the non-linear model under this reading (α, β and the inverse map to Costa's angles) vs under the default: AD Jacobian at a = 0 and force at 20 % turbulence (the latter only where the turbulent wind also has |cos β~| ≥ 0.1); |cos β| < 0.1 skipped",
                measure: Measure::Relative,
                tolerance: TOL,
                erratum: None,
                code: &["formulation::consultancy::force_gw_turbulence"],
                run: Run::MeanWind(check_invariance::<$r>),
            },
        ];
    };
}

variant_checks!(
    CHECKS_NORMAL_PLANE,
    1,
    "consultancy-normal-plane.A_b_reading",
    "consultancy-normal-plane.invariance"
);
variant_checks!(
    CHECKS_INCLINATION_SWEEP,
    2,
    "consultancy-inclination-sweep.A_b_reading",
    "consultancy-inclination-sweep.invariance"
);
variant_checks!(
    CHECKS_NORMAL_PLANE_SWEEP,
    3,
    "consultancy-normal-plane-sweep.A_b_reading",
    "consultancy-normal-plane-sweep.invariance"
);

/// The checks of a reading's formulation.
pub fn for_reading(reading: Reading) -> &'static [Check] {
    match reading {
        Reading::Inclination => CHECKS,
        Reading::NormalPlane => CHECKS_NORMAL_PLANE,
        Reading::InclinationSweep => CHECKS_INCLINATION_SWEEP,
        Reading::NormalPlaneSweep => CHECKS_NORMAL_PLANE_SWEEP,
    }
}
