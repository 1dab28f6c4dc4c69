//! Audit checks of the 1D axial part (Sec. 3.6.4, eqs 157–169) and of `costa2d1d` as a whole.

use super::axial::*;
use super::*;
use crate::check::{rel_err, Check, Erratum, ErratumKind, Measure, Measured, Run, Sample};
use crate::formulation::at_rest::{self, finite_motion, linearise, D6};
use crate::formulation::kinematics;
use crate::formulation::{second_order, DynFormulation};
use crate::setting::Section;

const TOL: f64 = 1e-10;

/// The 3D coefficient field whose force is the 1D axial drag:
/// $`C^{1D}_x(\beta, \theta) = C_x\,(-\cos\theta\sin\beta)\,|\cos\theta\sin\beta|`$ (so that
/// $`\tfrac12\rho U^2BC^{1D}_x = \tfrac12\rho BC_xU_x|U_x|`$), the other components 0.
#[derive(Clone, Copy, Debug)]
pub struct AxialModel {
    /// $`C_x`$.
    pub cx: f64,
}

impl CoefficientModel for AxialModel {
    fn name(&self) -> String {
        format!("1D axial drag C_x = {}", self.cx)
    }
    fn c_ls<D: Real>(&self, beta: D, theta: D) -> Result<Vector6<D>> {
        let x = -(theta.cos() * beta.sin());
        let z = c::<D>(0.0);
        Ok(Vector6::new(x * abs(x) * self.cx, z, z, z, z, z))
    }
}

fn check_f_axial(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let cx = axial_cx(st.model)?;
    let am = AxialModel { cx };
    let s3 = Setting { model: &am, ..st };
    let m = finite_motion(s, 1.0);
    let a = Motion::turbulence(s.direction * (0.2 * s.wind.u()));
    let p: Vec<f64> = axial_force_gw(&st, cx, &m)
        .iter()
        .chain(axial_force_gw(&st, cx, &a).iter())
        .chain((block6(&st.wind.t_gw_ls()) * mean_axial_ls(&st, cx)).iter())
        .copied()
        .collect();
    let e: Vec<f64> = kinematics::motion_force_gw(&s3, &m)?
        .iter()
        .chain(kinematics::motion_force_gw(&s3, &a)?.iter())
        .chain(kinematics::mean_force_gw(&s3)?.iter())
        .copied()
        .collect();
    Ok(Some(Measured::printed(rel_err(&p, &e))))
}

/// The models of the axial sign check: the shipped constrained fit and the example.
const CX_MODELS: [&str; 2] = ["bjornafjord-constrained", "example"];

/// The axial forces at β = ±90°, θ = 0, U = 30 m/s of a model: (the model's own 3D x
/// force, eq. 157 with the signed $`C_x(90°, 0)`$ of Sec. 5.6.2, eq. 157 with
/// $`C_x = |C_x(-90°, 0)|`$), N/m.
pub fn axial_forces_at_90(model: &dyn DynModel) -> Result<[[f64; 3]; 2]> {
    let mut out = [[0.0; 3]; 2];
    let signed = model.value(FRAC_PI_2, 0.0)?[0];
    let cx = axial_cx(model)?;
    for (k, b) in [-FRAC_PI_2, FRAC_PI_2].into_iter().enumerate() {
        let st = Setting {
            wind: MeanWind::new(b, 0.0, 30.0)?,
            section: Section::default(),
            model,
        };
        let f3 = kinematics::mean_force_gw(&st)?;
        let f3x = (st.wind.t_ls_gw() * Vector3::new(f3[0], f3[1], f3[2]))[0];
        out[k] = [
            f3x,
            mean_axial_ls(&st, signed)[0],
            mean_axial_ls(&st, cx)[0],
        ];
    }
    Ok(out)
}

fn check_cx_sign() -> Result<Measured> {
    let (mut p, mut c, mut e) = (Vec::new(), Vec::new(), Vec::new());
    for name in CX_MODELS {
        let m = crate::coefficients::load(name)?;
        for [f3, signed, abs_cx] in axial_forces_at_90(m.as_ref())? {
            e.push(f3);
            p.push(signed);
            c.push(abs_cx);
        }
    }
    Ok(Measured {
        printed: rel_err(&p, &e),
        corrected: Some(rel_err(&c, &e)),
    })
}

fn check_uxux(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let mut p = at_rest::value_and_jacobians::<2>(|m| {
        Ok(SVector::<D6, 2>::new(
            uxux_eq161(&st, &m.a),
            uxux_eq162(&st, m),
        ))
    })?;
    let mut e = at_rest::value_and_jacobians::<2>(|m| {
        Ok(SVector::<D6, 2>::new(
            uxux_exact(&st, &Motion::turbulence(m.a)),
            uxux_exact(&st, m),
        ))
    })?;
    // Eq. (160) at a finite turbulence.
    let a = s.direction * (0.2 * s.wind.u());
    p.extend(a_ls_eq160(&st, &a).iter());
    e.extend((kinematics::wind_ls(&st, &a) - mean_u_ls(&st)).iter());
    Ok(Some(Measured::printed(rel_err(&p, &e))))
}

/// The axial part's linearisation by AD, in Ls rows with Ls inputs.
fn axial_lin_ls(st: &Setting, cx: f64) -> Result<crate::formulation::Linearisation> {
    let l = linearise(|m: &Motion<D6>| Ok(axial_force_ls(st, cx, m)))?;
    let g = st.wind.t_gw_ls();
    let g6 = block6(&g);
    Ok(crate::formulation::Linearisation {
        f0: l.f0,
        a_b: l.a_b * g,
        a_delta: l.a_delta * g6,
        a_deltadot: l.a_deltadot * g6,
    })
}

fn check_a_b_axial(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let cx = axial_cx(st.model)?;
    let crate::formulation::Linearisation { f0, a_b: ab, .. } = axial_lin_ls(&st, cx)?;
    let p: Vec<f64> = mean_axial_ls(&st, cx)
        .iter()
        .chain(a_b_axial_eq165(&st, cx).iter())
        .copied()
        .collect();
    let e: Vec<f64> = f0.iter().chain(ab.iter()).copied().collect();
    Ok(Some(Measured::printed(rel_err(&p, &e))))
}

fn check_a_delta_axial(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let cx = axial_cx(st.model)?;
    let ad = axial_lin_ls(&st, cx)?.a_delta;
    Ok(Some(Measured::printed(rel_err(
        a_delta_axial_eq167(&st, cx).as_slice(),
        ad.as_slice(),
    ))))
}

fn check_a_deltadot_axial(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let cx = axial_cx(st.model)?;
    let add = axial_lin_ls(&st, cx)?.a_deltadot;
    Ok(Some(Measured::printed(rel_err(
        a_deltadot_axial_eq169(&st, cx).as_slice(),
        add.as_slice(),
    ))))
}

/// |U_x|/U below which the axial second-order check skips (the ε-segment could cross
/// U_x = 0, where U_x|U_x| is not C²).
pub const MIN_UX: f64 = 0.01;

fn check_combined(s: &Sample) -> Result<Option<Measured>> {
    if band::in_band(&s.wind) {
        return Ok(None);
    }
    let st = s.setting();
    let l = COSTA2D1D.linearise(&st)?;
    let (Form::Printed(ab), Form::Printed(ad), Form::Printed(add)) = (
        Formulation::a_b_gw_printed(&COSTA2D1D, &st)?,
        Formulation::a_delta_gw_printed(&COSTA2D1D, &st)?,
        Formulation::a_deltadot_gw_printed(&COSTA2D1D, &st)?,
    ) else {
        return Err(Error::Invalid(
            "costa2d1d prints its forms outside the band".into(),
        ));
    };
    let p: Vec<f64> = ab
        .iter()
        .chain(ad.iter())
        .chain(add.iter())
        .copied()
        .collect();
    Ok(Some(Measured::printed(rel_err(&p, l.stacked().as_slice()))))
}

fn check_second_order(s: &Sample) -> Result<Option<Measured>> {
    let (b, t) = (s.wind.beta(), s.wind.theta());
    if band::in_band(&s.wind) || (b.sin() * t.cos()).abs() < MIN_UX {
        return Ok(None);
    }
    let st = s.setting();
    let m = finite_motion(s, 1.0);
    let (ab, ad, add) = axial::printed_gw(&st)?;
    let (ab2, ad2, add2) = printed_gw_2d(&st)?;
    let jp_m = (ab + ab2) * m.a + (ad + ad2) * m.delta + (add + add2) * m.delta_dot;
    let (e, _) = second_order::remainder_error(&COSTA2D1D, &st, &m, &jp_m)?;
    Ok(Some(Measured::printed(e)))
}

/// The restriction of the axial second-order check.
pub static NEAR_ZERO_UX: Restriction = Restriction {
    id: "costa2d1d-axial-near-zero",
    checks: &["costa2d1d.second_order"],
    domain: "mean winds with |U_x|/U = |sin β cos θ| < 0.01, and those inside the ±90° band",
    reason: "U_x|U_x| is C¹ but not C² at U_x = 0, so the remainder along the ε-segment is not \
             O(ε²) if the segment crosses it; inside the band the printed 2D forms are not the \
             formulation's (restriction costa2d-band)",
};

static ERR_157: Erratum = Erratum {
    id: "costa2023-eq157-cx",
    kind: ErratumKind::Clarification,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_READING),
    source: "costa2023",
    equation: "157",
    entry: "C_x of eqs 157–169: Sec. 3.6.4 (C_x(β = −π/2, θ = 0), non-negative) against Sec. 5.6.2 (\"the estimated value of C_x at β = 90° ∧ θ = 0°\")",
    printed: "C_x(90°, 0), signed, in ½ρU_x|U_x|BC_x (Sec. 5.6.2's reading)",
    derived: "C_x = |C_x(±90°, 0)| ≥ 0: the sign of the force comes from U_x|U_x|; C_x of the Ls convention is odd in β (eq 213's x-mirror), positive at −90° (wind along +x) and negative at +90°",
    evidence: "at β = ±90°, θ = 0 the signed C_x(90°, 0) gives the opposite of the model's own 3D axial force (the girder pushed upwind: at β = −90°, U = 30 m/s, −444 N/m for the constrained fit instead of +444 N/m), while |C_x| reproduces it at both β; Table 14 is negative for β > 0, the constrained fit has C_x(∓90°, 0) = ±0.025480",
};

/// The costa2d1d checks.
pub static CHECKS: &[Check] = &[
    Check {
        id: "costa2d1d.f_axial_eq157_159",
        source: "costa2023",
        audits: &["157", "158", "159"],
        uses: &["66", "91", "213"],
        compares: "the axial force ½ρBC_x U~~_x|U~~_x| along the rotated element axis (eq 159) at a finite motion, eq 158 at 20 % turbulence and the mean eq 157 (C_x = |C_x(−90°, 0)|) vs the 3D force (eqs 61–72, 91–93) of the field C_x(−cos θ sin β)|cos θ sin β|",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::axial::axial_force_ls", "formulation::costa2d::axial::mean_axial_ls"],
        run: Run::MeanWind(check_f_axial),
    },
    Check {
        id: "costa2d1d.cx_sign_eq157",
        source: "costa2023",
        audits: &["157"],
        uses: &["73", "213"],
        compares: "the mean axial force of eq 157 at β = ±90°, θ = 0 with C_x = |C_x(−90°, 0)| (corrected) and with Sec. 5.6.2's signed C_x(90°, 0) (printed) vs the model's own 3D axial force there, for the constrained fit and the example model",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&ERR_157),
        code: &["formulation::costa2d::axial::axial_cx", "formulation::costa2d::axial_checks::axial_forces_at_90"],
        run: Run::Once(check_cx_sign),
    },
    Check {
        id: "costa2d1d.UxUx_eq160_162",
        source: "costa2023",
        audits: &["160", "161", "162"],
        uses: &["53", "66"],
        compares: "U~_x|U~_x| ≈ U_x|U_x| + 2|U_x|a_x (eq 161) and eq 162 (with U_yΔ_rz − U_zΔ_ry) vs the exact U~~_x|U~~_x| of the relative wind in the rotated element: value and Jacobians; a_Ls = T_LsGw a (eq 160) vs U~_Ls − U_Ls at 20 % turbulence",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::axial::uxux_eq161", "formulation::costa2d::axial::uxux_eq162", "formulation::costa2d::axial::a_ls_eq160"],
        run: Run::MeanWind(check_uxux),
    },
    Check {
        id: "costa2d1d.A_b_axial_eq163_165",
        source: "costa2023",
        audits: &["163", "165"],
        uses: &["158", "160"],
        compares: "the mean axial force and the AD Jacobian of the axial force alone w.r.t. a_Ls vs eqs 163, 165 (prefactor ½ρB|U_x|, χ = 1)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::axial::a_b_axial_eq165"],
        run: Run::MeanWind(check_a_b_axial),
    },
    Check {
        id: "costa2d1d.A_delta_axial_eq164_167",
        source: "costa2023",
        audits: &["164", "166", "167"],
        uses: &["159"],
        compares: "the AD Jacobian of the axial force alone w.r.t. Δ_Ls vs eqs 166–167",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::axial::a_delta_axial_eq167"],
        run: Run::MeanWind(check_a_delta_axial),
    },
    Check {
        id: "costa2d1d.A_deltadot_axial_eq168_169",
        source: "costa2023",
        audits: &["168", "169"],
        uses: &["159"],
        compares: "the AD Jacobian of the axial force alone w.r.t. Δ̇_Ls vs eqs 168–169 (−A_b,axial,Ls, χ = 1)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::axial::a_deltadot_axial_eq169"],
        run: Run::MeanWind(check_a_deltadot_axial),
    },
    Check {
        id: "costa2d1d.A_Gw_2d_plus_axial",
        source: "costa2023",
        audits: &[],
        uses: &["141", "154", "156", "165", "167", "169"],
        compares: "the AD Jacobians of the costa2d1d force vs its printed forms: the 2D part (eqs 141, 154, 156) plus the axial part (eqs 165, 167, 169) in Gw (outside the band)",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::costa2d::printed_gw_2d", "formulation::costa2d::axial::printed_gw"],
        run: Run::MeanWind(check_combined),
    },
    Check {
        id: "costa2d1d.second_order",
        source: "costa2023",
        audits: &[],
        uses: &["141", "154", "156", "165", "167", "169"],
        compares: "remainder (f~~(εm) − f~~(0) − ε(printed 2D + axial)m − ε³/6 D³f)/ε² vs ½ mᵀHm along a finite (a, Δ, Δ̇) (outside the band and |sin β cos θ| ≥ 0.01)",
        measure: Measure::Relative,
        tolerance: second_order::TOLERANCE,
        erratum: None,
        code: &["formulation::second_order::remainder_error", "formulation::costa2d::axial::printed_gw"],
        run: Run::MeanWind(check_second_order),
    },
];
