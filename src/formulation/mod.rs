//! Buffeting formulations: one module per theory, one interface, one list.
//!
//! A formulation is a theory of the aerodynamic force per unit length on a girder element
//! under a skew wind. It is evaluated at a [`Setting`] — the element's mean wind (β, θ, U)
//! in its local structural system Ls, its [`Section`] (ρ, B, H) and a coefficient model
//! $`C_{Ls}(\beta, \theta)`$ — and a [`Motion`]: the turbulence $`a_{Gw} = [u, v, w]^T`$ and the
//! element's displacements and velocities $`\Delta_{Gw}`$, $`\dot\Delta_{Gw}`$, all in the global
//! wind system Gw.
//!
//! Every formulation provides, through [`Formulation`]:
//! * its **non-linear force** $`f_{ad,Gw}(a, \Delta, \dot\Delta)`$, generic over the scalar, so
//!   first-, second- and third-order dual numbers differentiate it exactly (its Jacobians,
//!   Hessians and third derivatives, [`DynFormulation`]);
//! * the **printed linear forms** its source has — $`A_{b,Gw}`$ (6×3), $`A_{\Delta,Gw}`$,
//!   $`A_{\dot\Delta,Gw}`$ (6×6) and the 18 flutter derivatives — each a [`Form`]: printed, or
//!   absent with the reason;
//! * what it is: an id, its source and citation, its native output system and the
//!   transform to Gw, the coefficient input it takes, its validity domain (outside it, a
//!   typed error), whether it models the self-excited forces, and its audit checks
//!   ([`Info`]).
//!
//! **Outputs are always in Gw, from Ls coefficients**, whatever the native system of the
//! theory, so that two formulations compare entry by entry.
//!
//! **Who may name whom.** The modules of this folder sit in three tiers:
//! * the **shared kernel and tools**: [`kinematics`] (the wind an element sees, its
//!   rotation, the transforms and the exact quasi-steady force, with its closed-form
//!   linearisation), [`scanlan`] (the flutter-derivative layout), [`at_rest`],
//!   [`second_order`] and [`cache`] (what the audit checks share). They name no theory.
//! * the **theories**: [`costa3d`], [`normal`], [`costa2d`], [`cosine`], [`zhu`],
//!   [`consultancy`]. A theory names the kernel, the tools, this module's interface and the
//!   lower layers ([`crate::frames`], [`crate::coefficients`], …), **never another
//!   theory**. What two theories share (costa3d's force, which the cosine rule and Zhu's
//!   motion model reuse; the closed forms the cosine rule evaluates at its own
//!   coefficients; the kinematics every check compares against) is in the kernel.
//! * the **relations**: [`relations`], the checks that compare named theories. It may name
//!   any theory, and no theory names it: this module (which lists every theory in
//!   [`ALL`]) lists its checks with one formulation's own ([`relations::listed_with`],
//!   through [`DynFormulation::checks`]).
//!
//! `tests/layers.rs` enforces it with the crate's other layer rules: no cycle between the
//! modules of a folder.
//!
//! **Adding a theory** is one module implementing [`Formulation`] plus one line in [`ALL`]
//! (`derivations/AUTHORING.md` has the checklist). Every consumer — `matrices`, `flutter`,
//! the golden tables, the audit, the book pages — goes through [`DynFormulation`] and
//! [`by_id`]; none names a formulation.

pub mod at_rest;
pub mod cache;
pub mod consultancy;
pub mod cosine;
pub mod costa2d;
pub mod costa3d;
pub mod kinematics;
pub mod normal;
pub mod relations;
pub mod scanlan;
pub mod second_order;
pub mod zhu;

use crate::check::{Check, Restriction};
use crate::coefficients::DynModel;
use crate::error::{Error, Result};
use crate::scalar::{c, jacobian, Real};
use nalgebra::{Const, Matrix3, Matrix6, Matrix6x3, SMatrix, SVector, Vector3, Vector6, U1};
use num_dual::{Dual2SVec64, Dual3_64, DualSVec64, HyperHyperDual64};
pub use scanlan::FlutterDerivatives;

pub use crate::setting::{
    Motion, Section, Setting, DEFAULT_B, DEFAULT_H, DEFAULT_RHO, MOTION_INPUTS,
};

/// Every formulation, in report order. Adding a theory adds one line here.
pub static ALL: &[&dyn DynFormulation] = &[
    &costa3d::COSTA3D,
    &normal::NORMAL,
    &costa2d::COSTA2D,
    &costa2d::COSTA2D1D,
    &cosine::COSINE,
    &zhu::ZHU,
    &zhu::ZHU_P5FIX,
    &consultancy::CONSULTANCY,
    &consultancy::CONSULTANCY_NORMAL_PLANE,
    &consultancy::CONSULTANCY_INCLINATION_SWEEP,
    &consultancy::CONSULTANCY_NORMAL_PLANE_SWEEP,
];

/// The formulation used when none is named.
pub const DEFAULT_ID: &str = "costa3d";

/// The ids of [`ALL`], in order.
pub fn ids() -> Vec<&'static str> {
    ALL.iter().map(|f| f.info().id).collect()
}

/// A formulation by id; an unknown id is an error that lists the valid ones.
pub fn by_id(id: &str) -> Result<&'static dyn DynFormulation> {
    ALL.iter()
        .copied()
        .find(|f| f.info().id == id)
        .ok_or_else(|| Error::UnknownFormulation {
            id: id.to_string(),
            valid: ids().join(", "),
        })
}

/// The default formulation ([`DEFAULT_ID`]).
pub fn default_formulation() -> &'static dyn DynFormulation {
    by_id(DEFAULT_ID).unwrap_or(ALL[0])
}

/// A linear form as the source prints it, or its absence with the reason.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Form<T> {
    /// The printed form's value.
    Printed(T),
    /// The source prints no such form; why.
    Absent(&'static str),
}

impl<T> Form<T> {
    /// The value, if printed.
    pub fn printed(self) -> Option<T> {
        match self {
            Form::Printed(t) => Some(t),
            Form::Absent(_) => None,
        }
    }
    /// The reason of an absent form.
    pub fn reason(&self) -> Option<&'static str> {
        match self {
            Form::Printed(_) => None,
            Form::Absent(r) => Some(r),
        }
    }
    /// Map a printed value.
    pub fn map<U>(self, f: impl FnOnce(T) -> U) -> Form<U> {
        match self {
            Form::Printed(t) => Form::Printed(f(t)),
            Form::Absent(r) => Form::Absent(r),
        }
    }
}

/// A note a formulation attaches to one evaluation point: something a reader of its
/// output must know there, e.g. that a rule of the formulation's own replaces the
/// source's linearisation at this mean wind. The `matrices` record carries them
/// ([`crate::record`]), and the flutter tables mark the rows that have one.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Flag {
    /// A stable key, e.g. `in_band`.
    pub id: &'static str,
    /// What it means at this point.
    pub message: String,
    /// Whether, at this point, the formulation computes a rule of its own in place of its
    /// source's theory (costa2d's band rule near β = ±90°). Consumers that measure the
    /// theory itself, not the tool's output, leave such points out (the nonlinearity maps
    /// mask them as outside the domain).
    pub replaces_theory: bool,
}

/// The reason given when a source prints no form of a kind.
pub const NOT_PRINTED: &str = "the source prints no such closed form";

/// The coefficient input a formulation takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CoefficientInput {
    /// A bivariate Ls model $`C_{Ls}(\beta, \theta)`$, used as it is.
    Bivariate,
    /// 1D curves in the normal plane, read from any model at β = 0 (a 2D coefficient file
    /// gives them directly; a bivariate model gives its β = 0 curves).
    Curves2D,
}

impl CoefficientInput {
    /// Where the formulation's coefficients come from, in words (for `skewwind formulations`
    /// and the help texts).
    pub fn describe(&self) -> &'static str {
        match self {
            CoefficientInput::Bivariate => "a bivariate Ls model C_Ls(beta, theta), used as it is",
            CoefficientInput::Curves2D => {
                "the beta = 0 curves C_y(0, a), C_z(0, a), C_rx(0, a): a \"2d\" coefficient file \
                 gives them directly, a bivariate Ls model its beta = 0 curves; a \"cosine\" file \
                 is refused"
            }
        }
    }
}

/// Whether a formulation models the self-excited (motion-dependent) forces.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SelfExcited {
    /// It does: its motion Jacobians are its aerodynamic stiffness and damping.
    Modelled,
    /// It does not; why. Its motion-dependent matrices and flutter derivatives are not
    /// reported.
    Neglected(&'static str),
}

/// Which of the 15 motion inputs $`[a;\ \Delta;\ \dot\Delta]`$ can change the force.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ActiveInputs {
    /// The quasi-static pattern: the turbulence, the rotations $`\Delta_r`$ and the
    /// translational velocities — 9 inputs. Translations do nothing in a homogeneous
    /// wind, rotation rates nothing in quasi-static theory (eq. 103). A property test
    /// confirms that the other 6 columns are exactly zero.
    QuasiStatic,
    /// All 15.
    All,
}

/// The 9 inputs of [`ActiveInputs::QuasiStatic`], as indices of $`[a;\ \Delta;\ \dot\Delta]`$.
pub const QUASI_STATIC_INPUTS: [usize; 9] = [0, 1, 2, 6, 7, 8, 9, 10, 11];

impl ActiveInputs {
    /// Whether stacked input `i` is active.
    pub fn contains(&self, i: usize) -> bool {
        match self {
            ActiveInputs::QuasiStatic => QUASI_STATIC_INPUTS.contains(&i),
            ActiveInputs::All => i < MOTION_INPUTS,
        }
    }
}

/// Where a formulation's forms are in its source (empty when the source prints none).
#[derive(Clone, Copy, Debug)]
pub struct Equations {
    /// The non-linear force (e.g. `eqs 61-72, 91-93`).
    pub force: &'static str,
    /// The non-linear force under turbulence alone (e.g. `eqs 73-78`).
    pub turbulence: &'static str,
    /// The printed $`A_{b,Gw}`$.
    pub a_b: &'static str,
    /// The printed $`A_{\Delta,Gw}`$.
    pub a_delta: &'static str,
    /// The printed $`A_{\dot\Delta,Gw}`$.
    pub a_deltadot: &'static str,
    /// The printed flutter derivatives.
    pub flutter: &'static str,
}

/// What a formulation is.
#[derive(Clone, Copy, Debug)]
pub struct Info {
    /// Stable id (`costa3d`, …; a variant's id carries its suffix, e.g. `zhu-p5fix`).
    pub id: &'static str,
    /// The id of the formulation this one is a variant of, if any.
    pub variant_of: Option<&'static str>,
    /// A one-line title.
    pub title: &'static str,
    /// The source key of the errata register (`costa2023`, `xuzhu`, `consultancy`).
    pub source: &'static str,
    /// Where in the source: author, title, year, section and equations.
    pub citation: &'static str,
    /// The system the source states its forces in (e.g. `Gw`, `Lnw`, `W`); outputs are
    /// transformed to Gw by [`Formulation::t_gw_native`].
    pub native_system: &'static str,
    /// The non-linear model that is the exact reference of its linear forms (for a theory
    /// that prints only a linear model, the model it linearises, as we code it).
    pub reference: &'static str,
    /// The validity domain in words (outside it, evaluation is a typed error).
    pub domain: &'static str,
    /// The coefficient input.
    pub coefficients: CoefficientInput,
    /// Whether the self-excited forces are modelled.
    pub self_excited: SelfExcited,
    /// Which motion inputs can act.
    pub inputs: ActiveInputs,
    /// Where its forms are printed.
    pub equations: Equations,
}

/// A formulation, generic over the scalar (implement this one).
pub trait Formulation: Send + Sync + 'static {
    /// What it is.
    fn info(&self) -> &Info;
    /// Refuse a mean wind outside the validity domain ([`Error::OutsideDomain`]).
    fn check_domain(&self, _s: &Setting) -> Result<()> {
        Ok(())
    }
    /// Refuse a coefficient model this formulation cannot take.
    fn check_model(&self, _model: &dyn DynModel) -> Result<()> {
        Ok(())
    }
    /// The (β, θ) (rad) at which the force reads the coefficient model at the mean wind of
    /// `s`: where the model's data domain matters ([`DynFormulation::in_data_domain`]).
    /// Default: the mean wind's own (β, θ). A formulation that reads the model elsewhere
    /// (the cosine rule: at (0, θ)) says so here.
    fn model_points(&self, s: &Setting) -> Result<Vec<(f64, f64)>> {
        Ok(vec![(s.wind.beta(), s.wind.theta())])
    }
    /// The non-linear aerodynamic force per unit length $`f_{ad,Gw}`$ (forces N/m, moments
    /// N·m/m) under the turbulence and motion `m`, in Gw, on any scalar.
    fn force_gw<D: Real>(&self, s: &Setting, m: &Motion<D>) -> Result<Vector6<D>>;
    /// The force under turbulence alone; by default [`Formulation::force_gw`] at
    /// $`\Delta = \dot\Delta = 0`$ (a formulation may give a faster, equal path; a property
    /// test holds them equal).
    fn turbulence_force_gw<D: Real>(&self, s: &Setting, a: &Vector3<D>) -> Result<Vector6<D>> {
        self.force_gw(s, &Motion::turbulence(*a))
    }
    /// $`T_{Gw,native}`$: components in the native system to Gw (3×3, applied to forces and
    /// moments alike). Identity for a theory stated in Gw.
    fn t_gw_native(&self, _s: &Setting) -> Matrix3<f64> {
        Matrix3::identity()
    }
    /// The printed $`A_{b,Gw}`$ (χ = 1), in Gw.
    fn a_b_gw_printed(&self, _s: &Setting) -> Result<Form<Matrix6x3<f64>>> {
        Ok(Form::Absent(NOT_PRINTED))
    }
    /// The printed $`A_{\Delta,Gw}`$, in Gw.
    fn a_delta_gw_printed(&self, _s: &Setting) -> Result<Form<Matrix6<f64>>> {
        Ok(Form::Absent(NOT_PRINTED))
    }
    /// The printed $`A_{\dot\Delta,Gw}`$, in Gw.
    fn a_deltadot_gw_printed(&self, _s: &Setting) -> Result<Form<Matrix6<f64>>> {
        Ok(Form::Absent(NOT_PRINTED))
    }
    /// The printed quasi-static flutter derivatives (k-free, thesis convention).
    fn flutter_printed(&self, _s: &Setting) -> Result<Form<FlutterDerivatives>> {
        Ok(Form::Absent(NOT_PRINTED))
    }
    /// Its audit checks.
    fn checks(&self) -> Vec<&'static Check> {
        Vec::new()
    }
    /// The documented domain restrictions of its checks (listed by the errata register).
    fn restrictions(&self) -> Vec<&'static Restriction> {
        Vec::new()
    }
    /// The notes it attaches to an evaluation point (see [`Flag`]); none by default.
    fn flags(&self, _s: &Setting) -> Result<Vec<Flag>> {
        Ok(Vec::new())
    }
    /// Its own generated book pages `(file name, text)`, written into
    /// `derivations/generated/` by `skewwind book-pages` (variants that share a page leave
    /// it to one of them).
    fn book_pages(&self) -> Result<Vec<(&'static str, String)>> {
        Ok(Vec::new())
    }
}

/// The linearisation of a formulation's force at rest, from one AD pass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linearisation {
    /// The mean force $`f_{ad,Gw}`$ at rest.
    pub f0: Vector6<f64>,
    /// $`A_{b,Gw} = \partial f/\partial a`$.
    pub a_b: Matrix6x3<f64>,
    /// $`A_{\Delta,Gw} = \partial f/\partial\Delta`$.
    pub a_delta: Matrix6<f64>,
    /// $`A_{\dot\Delta,Gw} = \partial f/\partial\dot\Delta`$.
    pub a_deltadot: Matrix6<f64>,
}

impl Linearisation {
    /// The 6×15 Jacobian $`[A_b\ A_\Delta\ A_{\dot\Delta}]`$.
    pub fn stacked(&self) -> SMatrix<f64, 6, MOTION_INPUTS> {
        let mut j = SMatrix::<f64, 6, MOTION_INPUTS>::zeros();
        j.fixed_view_mut::<6, 3>(0, 0).copy_from(&self.a_b);
        j.fixed_view_mut::<6, 6>(0, 3).copy_from(&self.a_delta);
        j.fixed_view_mut::<6, 6>(0, 9).copy_from(&self.a_deltadot);
        j
    }
}

/// Value, Jacobian and Hessians of a formulation's force at rest w.r.t. the 15 stacked
/// motion inputs (rows and columns of inactive inputs are zero).
#[derive(Clone, Debug, PartialEq)]
pub struct Quadratic {
    /// $`f_{ad,Gw}`$ at rest.
    pub f0: Vector6<f64>,
    /// $`\partial f/\partial [a; \Delta; \dot\Delta]`$ (6×15).
    pub jacobian: SMatrix<f64, 6, MOTION_INPUTS>,
    /// $`\partial^2 f_k/\partial x\,\partial x^T`$ for each force component k.
    pub hessians: [SMatrix<f64, MOTION_INPUTS, MOTION_INPUTS>; 6],
}

/// Value, Jacobian and Hessians of a formulation's force at rest w.r.t. the turbulence
/// alone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuadraticTurbulence {
    /// $`f_{ad,Gw}`$ at rest.
    pub f0: Vector6<f64>,
    /// $`A_{b,Gw} = \partial f/\partial a`$.
    pub jacobian: Matrix6x3<f64>,
    /// $`\partial^2 f_k/\partial a\,\partial a^T`$ for each force component k.
    pub hessians: [Matrix3<f64>; 6],
}

/// The object-safe view of a formulation: what every consumer takes. Every method first
/// validates the setting ([`Formulation::check_model`], [`Formulation::check_domain`]).
pub trait DynFormulation: Send + Sync {
    /// What it is.
    fn info(&self) -> &Info;
    /// The model and domain checks.
    fn validate(&self, s: &Setting) -> Result<()>;
    /// The non-linear force in `f64`.
    fn force(&self, s: &Setting, m: &Motion<f64>) -> Result<Vector6<f64>>;
    /// $`T_{Gw,native}`$.
    fn t_gw_native(&self, s: &Setting) -> Result<Matrix3<f64>>;
    /// $`A_{b,Gw}`$ by AD of the turbulence force (3 seeded inputs).
    fn a_b_gw_jacobian(&self, s: &Setting) -> Result<Matrix6x3<f64>>;
    /// The linearisation at rest (value and the three Jacobians) by one AD pass seeded on
    /// the active inputs only.
    fn linearise(&self, s: &Setting) -> Result<Linearisation>;
    /// Value, Jacobian and Hessians at rest by second-order AD, seeded on the active inputs.
    fn quadratic(&self, s: &Setting) -> Result<Quadratic>;
    /// Value, Jacobian and Hessians at rest w.r.t. the turbulence alone.
    fn quadratic_turbulence(&self, s: &Setting) -> Result<QuadraticTurbulence>;
    /// Along the line $`m_0 + t\,d`$: the force and its first three derivatives in t at
    /// t = 0, by a third-order dual number.
    fn along(&self, s: &Setting, m0: &Motion<f64>, d: &Motion<f64>) -> Result<[Vector6<f64>; 4]>;
    /// The mixed third directional derivative $`D^3 f(m_0)[d_1, d_2, d_3]`$.
    fn mixed3(&self, s: &Setting, m0: &Motion<f64>, d: [&Motion<f64>; 3]) -> Result<Vector6<f64>>;
    /// The printed $`A_{b,Gw}`$.
    fn a_b_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6x3<f64>>>;
    /// The printed $`A_{\Delta,Gw}`$.
    fn a_delta_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6<f64>>>;
    /// The printed $`A_{\dot\Delta,Gw}`$.
    fn a_deltadot_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6<f64>>>;
    /// The printed flutter derivatives.
    fn flutter_printed(&self, s: &Setting) -> Result<Form<FlutterDerivatives>>;
    /// Its audit checks.
    fn checks(&self) -> Vec<&'static Check>;
    /// The domain restrictions of its checks.
    fn restrictions(&self) -> Vec<&'static Restriction>;
    /// The notes it attaches to the point (after validating it).
    fn flags(&self, s: &Setting) -> Result<Vec<Flag>>;
    /// [`Formulation::model_points`], after validating the setting.
    fn model_points(&self, s: &Setting) -> Result<Vec<(f64, f64)>>;
    /// Whether the formulation reads the coefficient model inside the model's data domain
    /// at the mean wind of `s` ([`crate::coefficients::DynModel::in_domain`] at every one of
    /// [`DynFormulation::model_points`]): `Some(false)` where the coefficients it uses are
    /// extrapolated, `None` when the model carries no domain. What `matrices`, `flutter`
    /// and every command evaluating a bridge report (issue 16).
    fn in_data_domain(&self, s: &Setting) -> Result<Option<bool>> {
        let points = self.model_points(s)?;
        Ok(points
            .iter()
            .map(|&(b, t)| s.model.in_domain(b, t))
            .try_fold(true, |all, inside| inside.map(|i| all && i)))
    }
    /// Its own generated book pages.
    fn book_pages(&self) -> Result<Vec<(&'static str, String)>>;
}

fn motion_seeded<const N: usize>(cols: &[usize; N]) -> Motion<DualSVec64<N>> {
    Motion::from_inputs(|i| match cols.iter().position(|&c| c == i) {
        Some(k) => DualSVec64::<N>::from_re(0.0).derivative(k),
        None => DualSVec64::<N>::from_re(0.0),
    })
}

fn motion_seeded2<const N: usize>(cols: &[usize; N]) -> Motion<Dual2SVec64<N>> {
    Motion::from_inputs(|i| match cols.iter().position(|&c| c == i) {
        Some(k) => Dual2SVec64::<N>::from_re(0.0).derivative(k),
        None => Dual2SVec64::<N>::from_re(0.0),
    })
}

/// The value and Jacobian of `f` at rest seeded on `cols` (of the 15 stacked inputs).
fn jacobian_on<F: Formulation, const N: usize>(
    f: &F,
    s: &Setting,
    cols: &[usize; N],
) -> Result<(Vector6<f64>, SMatrix<f64, 6, MOTION_INPUTS>)> {
    let y = f.force_gw(s, &motion_seeded(cols))?;
    let mut j = SMatrix::<f64, 6, MOTION_INPUTS>::zeros();
    for r in 0..6 {
        let e = y[r].eps.unwrap_generic(Const::<N>, U1);
        for (k, &col) in cols.iter().enumerate() {
            j[(r, col)] = e[k];
        }
    }
    Ok((y.map(|v| v.re), j))
}

fn quadratic_on<F: Formulation, const N: usize>(
    f: &F,
    s: &Setting,
    cols: &[usize; N],
) -> Result<Quadratic> {
    let y = f.force_gw(s, &motion_seeded2(cols))?;
    let mut jac = SMatrix::<f64, 6, MOTION_INPUTS>::zeros();
    let mut hessians = [SMatrix::<f64, MOTION_INPUTS, MOTION_INPUTS>::zeros(); 6];
    for r in 0..6 {
        let g = y[r].v1.unwrap_generic(U1, Const::<N>);
        let h = y[r].v2.unwrap_generic(Const::<N>, Const::<N>);
        for (a, &ca) in cols.iter().enumerate() {
            jac[(r, ca)] = g[a];
            for (b, &cb) in cols.iter().enumerate() {
                hessians[r][(ca, cb)] = h[(a, b)];
            }
        }
    }
    Ok(Quadratic {
        f0: y.map(|v| v.re),
        jacobian: jac,
        hessians,
    })
}

const ALL_INPUTS: [usize; MOTION_INPUTS] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14];

impl<F: Formulation> DynFormulation for F {
    fn info(&self) -> &Info {
        Formulation::info(self)
    }
    fn validate(&self, s: &Setting) -> Result<()> {
        self.check_model(s.model)?;
        self.check_domain(s)
    }
    fn force(&self, s: &Setting, m: &Motion<f64>) -> Result<Vector6<f64>> {
        self.validate(s)?;
        self.force_gw(s, m)
    }
    fn t_gw_native(&self, s: &Setting) -> Result<Matrix3<f64>> {
        self.validate(s)?;
        Ok(Formulation::t_gw_native(self, s))
    }
    fn a_b_gw_jacobian(&self, s: &Setting) -> Result<Matrix6x3<f64>> {
        self.validate(s)?;
        let (_, j) = jacobian::<3, 6, _>(
            |a: SVector<DualSVec64<3>, 3>| self.turbulence_force_gw(s, &a),
            &SVector::<f64, 3>::zeros(),
        )?;
        Ok(j)
    }
    fn linearise(&self, s: &Setting) -> Result<Linearisation> {
        self.validate(s)?;
        let (f0, j) = match Formulation::info(self).inputs {
            ActiveInputs::QuasiStatic => jacobian_on(self, s, &QUASI_STATIC_INPUTS)?,
            ActiveInputs::All => {
                // Three passes of at most 6 seeded inputs (num-dual slows from 12).
                let (f0, mut j) = jacobian_on(self, s, &[0, 1, 2])?;
                let (_, jd) = jacobian_on(self, s, &[3, 4, 5, 6, 7, 8])?;
                let (_, jdd) = jacobian_on(self, s, &[9, 10, 11, 12, 13, 14])?;
                for r in 0..6 {
                    for k in 3..MOTION_INPUTS {
                        j[(r, k)] = if k < 9 { jd[(r, k)] } else { jdd[(r, k)] };
                    }
                }
                (f0, j)
            }
        };
        Ok(Linearisation {
            f0,
            a_b: j.fixed_view::<6, 3>(0, 0).into(),
            a_delta: j.fixed_view::<6, 6>(0, 3).into(),
            a_deltadot: j.fixed_view::<6, 6>(0, 9).into(),
        })
    }
    fn quadratic(&self, s: &Setting) -> Result<Quadratic> {
        self.validate(s)?;
        match Formulation::info(self).inputs {
            ActiveInputs::QuasiStatic => quadratic_on(self, s, &QUASI_STATIC_INPUTS),
            ActiveInputs::All => quadratic_on(self, s, &ALL_INPUTS),
        }
    }
    fn quadratic_turbulence(&self, s: &Setting) -> Result<QuadraticTurbulence> {
        self.validate(s)?;
        let a = Vector3::from_fn(|i, _| Dual2SVec64::<3>::from_re(0.0).derivative(i));
        let y = self.turbulence_force_gw(s, &a)?;
        let mut j = Matrix6x3::zeros();
        let mut h = [Matrix3::zeros(); 6];
        for r in 0..6 {
            let g = y[r].v1.unwrap_generic(U1, Const::<3>);
            for k in 0..3 {
                j[(r, k)] = g[k];
            }
            h[r] = y[r].v2.unwrap_generic(Const::<3>, Const::<3>);
        }
        Ok(QuadraticTurbulence {
            f0: y.map(|v| v.re),
            jacobian: j,
            hessians: h,
        })
    }
    fn along(&self, s: &Setting, m0: &Motion<f64>, d: &Motion<f64>) -> Result<[Vector6<f64>; 4]> {
        self.validate(s)?;
        let t = Dual3_64::from_re(0.0).derivative();
        let y = self.force_gw(s, &m0.along(d, t))?;
        Ok([
            y.map(|v| v.re),
            y.map(|v| v.v1),
            y.map(|v| v.v2),
            y.map(|v| v.v3),
        ])
    }
    fn mixed3(&self, s: &Setting, m0: &Motion<f64>, d: [&Motion<f64>; 3]) -> Result<Vector6<f64>> {
        self.validate(s)?;
        let m = Motion::from_inputs(|i| {
            HyperHyperDual64::new(
                m0.input(i),
                d[0].input(i),
                d[1].input(i),
                d[2].input(i),
                0.0,
                0.0,
                0.0,
                0.0,
            )
        });
        let y = self.force_gw(s, &m)?;
        Ok(y.map(|v| v.eps1eps2eps3))
    }
    fn a_b_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6x3<f64>>> {
        self.validate(s)?;
        Formulation::a_b_gw_printed(self, s)
    }
    fn a_delta_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6<f64>>> {
        self.validate(s)?;
        Formulation::a_delta_gw_printed(self, s)
    }
    fn a_deltadot_gw_printed(&self, s: &Setting) -> Result<Form<Matrix6<f64>>> {
        self.validate(s)?;
        Formulation::a_deltadot_gw_printed(self, s)
    }
    fn flutter_printed(&self, s: &Setting) -> Result<Form<FlutterDerivatives>> {
        self.validate(s)?;
        Formulation::flutter_printed(self, s)
    }
    fn checks(&self) -> Vec<&'static Check> {
        let mut out = Formulation::checks(self);
        out.extend(relations::listed_with(Formulation::info(self).id));
        out
    }
    fn restrictions(&self) -> Vec<&'static Restriction> {
        Formulation::restrictions(self)
    }
    fn flags(&self, s: &Setting) -> Result<Vec<Flag>> {
        self.validate(s)?;
        Formulation::flags(self, s)
    }
    fn model_points(&self, s: &Setting) -> Result<Vec<(f64, f64)>> {
        self.validate(s)?;
        Formulation::model_points(self, s)
    }
    fn book_pages(&self) -> Result<Vec<(&'static str, String)>> {
        Formulation::book_pages(self)
    }
}

/// The zero motion on any scalar (a helper for implementations).
pub fn rest<D: Real>() -> Motion<D> {
    Motion::from_inputs(|_| c::<D>(0.0))
}
