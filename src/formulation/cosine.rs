//! The cosine rule (thesis eq. 212) as a formulation: Costa's 3D force fed with
//! cosine-rule coefficients built from the model's β = 0 curves.
//!
//! **Mapping** (eq. 212, Sec. 5.5.3). From any coefficient model, keep its curves at
//! β = 0 for the drag, lift and torsion components and scale them by $`\cos^2\beta`$, on
//! the first quadrant β* ∈ [0°, 90°], extended to every β by the mirrors of eq. 213
//! ([`crate::coefficients::symmetry`]), as the thesis extends all its fits:
//! ```math
//! C^{Cos}_k(\beta, \theta) = T_{sym,k}(\beta)\,C_k(0, \theta)\,\cos^2\beta \quad (k = y, z, rx), \qquad
//! C^{Cos}_k = 0 \quad (k = x, ry, rz).
//! ```
//! The mirror matters for a wind from behind the girder (|β| > 90°): there $`T_{sym}`$ flips
//! $`C_y`$ and $`C_{rx}`$, so the drag still points downwind. Eq. 212 read literally on
//! ]−180°, 180°] would push the girder upwind.
//! The force is then the 3D approach's (eqs 61–72, 91–93, the kernel's
//! [`super::kinematics::quasi_steady`]) with $`C^{Cos}`$ in place of $`C_{Ls}`$, and its printed
//! linear forms are the 3D approach's closed forms (eqs 90, 101–103, 109–117, the kernel's
//! [`super::kinematics::linear`] and [`super::kinematics::flutter`]) evaluated with $`C^{Cos}`$
//! and its derivatives.
//!
//! A model that is already cosine-mapped (a coefficient file of schema `"model": "cosine"`,
//! e.g. `bjornafjord-cosine`) is refused: the mapping would be applied twice.
//!
//! The relations of the cosine rule to the 2D approach and to the 3D approach are the
//! subject of `derivations/cosine-rule.md` (issue 12).

use super::kinematics::{
    a_b_gw_from_jet, a_delta_gw_from_jet, a_deltadot_gw_from_jet, aero_force_gw_eq73, c_gw_jet,
    closed_form_from_jet, motion_force_gw_eq91, Rotation,
};
use super::{
    ActiveInputs, CoefficientInput, Equations, FlutterDerivatives, Form, Formulation, Info, Motion,
    SelfExcited, Setting,
};
use crate::check::{rel_err, Check, Erratum, ErratumKind, Measure, Measured, Run, Sample};
use crate::coefficients::{c_ls, symmetry, Approach, CoefficientModel, DynModel};
use crate::error::{Error, Result};
use crate::scalar::{c, Real};
use nalgebra::{Matrix6, Matrix6x3, Vector3, Vector6};

/// Eq. (212): a model's cosine-rule image (see the module doc).
#[derive(Clone, Copy, Debug)]
pub struct CosineMapped<'a> {
    base: &'a dyn DynModel,
}

impl<'a> CosineMapped<'a> {
    /// The cosine-rule image of `base`.
    pub fn new(base: &'a dyn DynModel) -> Self {
        Self { base }
    }
}

impl CoefficientModel for CosineMapped<'_> {
    fn name(&self) -> String {
        format!("cosine rule of {}", self.base.model_name())
    }
    /// Eq. (212): $`C^{Cos}_k(\beta,\theta) = C_k(0,\theta)\cos^2\beta`$ for k = y, z, rx, 0 otherwise.
    fn c_ls<D: Real>(&self, beta: D, theta: D) -> Result<Vector6<D>> {
        let (bs, t) = symmetry::reduce(beta)?;
        let at_zero = c_ls(self.base, c::<D>(0.0), theta)?;
        let cb = bs.cos();
        let q = cb * cb;
        let z = c::<D>(0.0);
        Ok(Vector6::new(
            z,
            at_zero[1] * q * t[1],
            at_zero[2] * q * t[2],
            at_zero[3] * q * t[3],
            z,
            z,
        ))
    }
    fn approach(&self) -> Approach {
        Approach::Cosine
    }
}

/// The cosine-rule formulation.
#[derive(Clone, Copy, Debug, Default)]
pub struct Cosine;

/// The instance in [`crate::formulation::ALL`].
pub static COSINE: Cosine = Cosine;

static INFO: Info = Info {
    id: "cosine",
    variant_of: None,
    title: "the cosine rule: the 3D force with cos²β-scaled β = 0 coefficients",
    source: "costa2023",
    citation: "B. M. Costa, Skew wind buffeting of long-span bridges (PhD thesis, NTNU, 2023), \
               Sec. 5.5.3, eq 212, with the 3D force of Sec. 3.5",
    native_system: "Gw",
    reference: "the 3D non-linear force (eqs 61-72, 91-93) with the eq 212 coefficients \
                C_k(0, theta) cos^2 beta",
    domain: "every mean wind: beta in ]-180, 180] deg, theta in ]-90, 90[ deg",
    coefficients: CoefficientInput::Curves2D,
    self_excited: SelfExcited::Modelled,
    inputs: ActiveInputs::QuasiStatic,
    equations: Equations {
        force: "eqs 61-72, 91-93 with eq 212",
        turbulence: "eqs 73-78 with eq 212",
        a_b: "eq 90 with eq 212",
        a_delta: "eq 101 with eq 212",
        a_deltadot: "eqs 102-103 with eq 212",
        flutter: "eqs 109-117 with eq 212; 0 for i = 2, 4, 6",
    },
};

/// `s` with its model replaced by the cosine-rule image `m`.
fn mapped<'a>(s: &Setting, m: &'a CosineMapped<'a>) -> Setting<'a> {
    Setting {
        wind: s.wind,
        section: s.section,
        model: m,
    }
}

impl Formulation for Cosine {
    fn info(&self) -> &Info {
        &INFO
    }
    fn check_model(&self, model: &dyn DynModel) -> Result<()> {
        if model.model_approach() == Approach::Cosine {
            return Err(Error::Model {
                model: model.model_name(),
                message: "is already cosine-mapped (eq. 212): the cosine formulation would apply \
                          the mapping twice; give it the model the mapping was made from, or use \
                          --formulation costa3d with this one"
                    .into(),
            });
        }
        Ok(())
    }
    /// Eq. (212) reads the model's β = 0 curves only: at (0, θ).
    fn model_points(&self, s: &Setting) -> Result<Vec<(f64, f64)>> {
        Ok(vec![(0.0, s.wind.theta())])
    }
    fn force_gw<D: Real>(&self, s: &Setting, m: &Motion<D>) -> Result<Vector6<D>> {
        let cm = CosineMapped::new(s.model);
        motion_force_gw_eq91(&mapped(s, &cm), m, Rotation::Vector)
    }
    fn turbulence_force_gw<D: Real>(&self, s: &Setting, a: &Vector3<D>) -> Result<Vector6<D>> {
        let cm = CosineMapped::new(s.model);
        aero_force_gw_eq73(&mapped(s, &cm), a)
    }
    fn a_b_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6x3<f64>>> {
        let cm = CosineMapped::new(s.model);
        let ms = mapped(s, &cm);
        Ok(Form::Printed(a_b_gw_from_jet(&ms, &c_gw_jet(&ms)?)))
    }
    fn a_delta_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6<f64>>> {
        let cm = CosineMapped::new(s.model);
        let ms = mapped(s, &cm);
        Ok(Form::Printed(a_delta_gw_from_jet(&ms, &c_gw_jet(&ms)?)))
    }
    fn a_deltadot_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6<f64>>> {
        let cm = CosineMapped::new(s.model);
        let ms = mapped(s, &cm);
        Ok(Form::Printed(a_deltadot_gw_from_jet(&ms, &c_gw_jet(&ms)?)))
    }
    fn flutter_printed(&self, s: &Setting) -> Result<Form<FlutterDerivatives>> {
        let cm = CosineMapped::new(s.model);
        let ms = mapped(s, &cm);
        let j = c_gw_jet(&ms)?;
        Ok(Form::Printed(closed_form_from_jet(
            ms.wind.beta(),
            ms.wind.theta(),
            &j,
        )))
    }
    fn checks(&self) -> Vec<&'static Check> {
        CHECKS.iter().collect()
    }
}

/// Eq. (212) as printed, in `f64`, on β* of eq. 213 with its mirror signs:
/// $`T_{sym}\,[0,\ C_y(0,\theta),\ C_z(0,\theta),\ C_{rx}(0,\theta),\ 0,\ 0]\cos^2\beta^*`$.
pub fn eq212_printed(model: &dyn DynModel, beta: f64, theta: f64) -> Result<Vector6<f64>> {
    let c0 = model.value(0.0, theta)?;
    let (bs, t) = symmetry::reduce(beta)?;
    let q = bs.cos().powi(2);
    Ok(Vector6::new(
        0.0,
        c0[1] * q * t[1],
        c0[2] * q * t[2],
        c0[3] * q * t[3],
        0.0,
        0.0,
    ))
}

/// Eq. (212) read literally on ]−180°, 180°]: $`C_k(0,\theta)\cos^2\beta`$, no mirror.
pub fn eq212_literal(model: &dyn DynModel, beta: f64, theta: f64) -> Result<Vector6<f64>> {
    let c0 = model.value(0.0, theta)?;
    let q = beta.cos().powi(2);
    Ok(Vector6::new(0.0, c0[1] * q, c0[2] * q, c0[3] * q, 0.0, 0.0))
}

fn check_mapping(s: &Sample) -> Result<Option<Measured>> {
    let cm = CosineMapped::new(s.model.as_ref());
    let (b, t) = (s.wind.beta(), s.wind.theta());
    let p = eq212_literal(s.model.as_ref(), b, t)?;
    let c = eq212_printed(s.model.as_ref(), b, t)?;
    let e = DynModel::value(&cm, b, t)?;
    // The along-wind coefficient C_Xu (the drag) of the mapped field is the same at β as at
    // the first-quadrant angle β* = atan2(|sin β|, |cos β|), which the mirrors of eq 213
    // leave X_u unchanged: the drag points downwind from either side (independent of the
    // mirror code).
    let xu = |v: &Vector6<f64>, beta: f64| {
        (crate::frames::t_gw_ls(beta, t) * Vector3::new(v[0], v[1], v[2]))[0]
    };
    let bs = b.sin().abs().atan2(b.cos().abs());
    let want = xu(&DynModel::value(&cm, bs, t)?, bs);
    let list = |v: &Vector6<f64>| -> Vec<f64> {
        v.iter().copied().chain(std::iter::once(xu(v, b))).collect()
    };
    let mut ev = list(&e);
    let last = ev.len() - 1;
    ev[last] = want;
    Ok(Some(Measured {
        printed: rel_err(&list(&p), &ev),
        corrected: Some(rel_err(&list(&c), &ev)),
    }))
}

fn check_a_b(s: &Sample) -> Result<Option<Measured>> {
    let st = s.setting();
    let j = super::cache::a_b_gw(&COSINE, s)?;
    let p = Formulation::a_b_gw_printed(&COSINE, &st)?
        .printed()
        .ok_or_else(|| Error::Invalid("cosine prints A_b,Gw".into()))?;
    Ok(Some(Measured::printed(rel_err(p.as_slice(), j.as_slice()))))
}

const TOL: f64 = 1e-10;

static ERR_212: Erratum = Erratum {
    id: "costa2023-eq212-mirror",
    kind: ErratumKind::Clarification,
    extraction: crate::check::Extraction::NotAMark(crate::check::A_READING),
    source: "costa2023",
    equation: "212",
    entry: "C_i(β = 0°, θ) cos²β for a wind from behind the girder (cos β < 0)",
    printed: "C_i^Cosine rule(β, θ) = C_i(β = 0°, θ) cos²β, on the whole of ]−180°, 180°]",
    derived: "T_sym C_i(0, θ) cos²β* with the eq 213 mirror (β* in [0°, 90°]): C_y and C_rx change sign for cos β < 0, i.e. C_y0 c|c|, C_z0 c², C_rx0 c|c| with c = cos β",
    evidence: "the thesis fits every model on β* ∈ [0°, 90°] and extends it by eq 213 (Sec. 5.5.1); read literally for cos β < 0, eq 212 keeps C_y > 0 and pushes the girder upwind at β = 180° (the along-wind force C_Xu changes sign), and the cosine field fails the y-mirror of the symmetry property test by a relative 2.0",
};

/// The cosine-rule checks.
pub static CHECKS: &[Check] = &[
    Check {
        id: "cosine.mapping_eq212_213",
        source: "costa2023",
        audits: &["212"],
        uses: &["213"],
        compares: "the cosine-mapped model the formulation feeds the 3D force (CosineMapped, generic) vs eq 212 with the eq 213 mirror (corrected) and vs eq 212 read literally on ]−180°, 180°] (printed), in f64 from the base model's β = 0 values; either fails where its drag C_Xu points against the β = 0 drag",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: Some(&ERR_212),
        code: &["formulation::cosine::eq212_printed", "formulation::cosine::eq212_literal", "formulation::cosine::CosineMapped::c_ls"],
        run: Run::MeanWind(check_mapping),
    },
    Check {
        id: "cosine.A_b_Gw",
        source: "costa2023",
        audits: &[],
        uses: &["90", "212"],
        compares: "AD Jacobian of the cosine formulation's non-linear force at a = 0 vs eq 90 evaluated with the eq 212 coefficients",
        measure: Measure::Relative,
        tolerance: TOL,
        erratum: None,
        code: &["formulation::kinematics::linear::a_b_gw_from_jet", "formulation::cosine::CosineMapped::c_ls"],
        run: Run::MeanWind(check_a_b),
    },
];
