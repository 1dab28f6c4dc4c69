//! Aerodynamic coefficient models $`C_{Ls}(\beta, \theta)`$ (eqs 73, 77, 84–87).
//!
//! A model gives the six coefficients of an element in its local structural system,
//! $`C_{Ls} = [C_x, C_y, C_z, C_{rx}, C_{ry}, C_{rz}]^T`$, normalised by $`B`$ (forces) and
//! $`B^2`$ (moments), as functions of the local yaw β and inclination θ in radians.
//!
//! Two traits:
//! * [`CoefficientModel`] — what a model implements, **generic over the scalar**, so its
//!   derivatives $`C'_\beta = \partial C/\partial\beta`$, $`\partial^2 C/\partial\beta\partial\theta`$, …
//!   come from automatic differentiation, never from hand-written derivatives.
//! * [`DynModel`] — the object-safe view every formulation takes (`&dyn DynModel`),
//!   implemented for every [`CoefficientModel`]: the value and the derivative tensors up to
//!   third order ([`Jet`], [`Jet2`], [`Jet3`]), each by forward-mode AD of the generic model.
//!
//! [`c_ls`] lifts a `&dyn DynModel` back onto any scalar by the Taylor polynomial of the
//! order that scalar carries (`DualNum::NDERIV`): with
//! $`\delta = (\tilde\beta - \beta_0,\ \tilde\theta - \theta_0)`$, whose real part is zero,
//! ```math
//! C(\beta_0 + \delta_\beta, \theta_0 + \delta_\theta) = \sum_{i + j \le N}
//! \frac{1}{i!\,j!}\,\frac{\partial^{i+j} C}{\partial\beta^i\,\partial\theta^j}\,\delta_\beta^i\,\delta_\theta^j ,
//! ```
//! which is exact in the truncated algebra of an order-$`N`$ dual number (there every
//! product of $`N + 1`$ infinitesimal parts vanishes). So a Hessian through any force keeps
//! every second-derivative term of the coefficients, a third-order dual every
//! third-derivative term; a scalar of order above 3 is an error, never a silent truncation.
//!
//! The models: [`Polynomial`] (eq. 214, files of schema version 1), [`TrigModel`] (random
//! smooth models for the property tests), [`fitted::FittedModel`] (the wind-tunnel fits with
//! the eq. 213 [`symmetry`] extension, schema version 2) and the [`builtin`] table by name.

pub mod builtin;
pub mod domain;
pub mod fitted;
pub mod polynomial;
pub mod schema;
pub mod symmetry;
pub mod term;
pub mod trig;

use crate::error::{Error, Result};
use crate::frames::{block6, dt_ls_gw_dbeta, dt_ls_gw_dtheta, t_gw_ls, t_ls_lw};
use crate::scalar::{c, jacobian, Real};
use nalgebra::{Const, Matrix3, SVector, Vector6, U1};
use num_dual::{Dual2SVec64, DualSVec64, HyperHyperDual64};

pub use domain::{Coverage, Domain};
pub use fitted::Approach;
pub use polynomial::Polynomial;
pub use trig::TrigModel;

/// The component names in order: forces $`x, y, z`$ then moments $`rx, ry, rz`$.
pub const COMPONENTS: [&str; 6] = ["Cx", "Cy", "Cz", "Crx", "Cry", "Crz"];

/// Highest derivative order [`c_ls`] can lift a model to.
pub const MAX_LIFT_ORDER: usize = 3;

/// A coefficient model, generic over the scalar (implement this one).
pub trait CoefficientModel: Send + Sync + std::fmt::Debug {
    /// A short name for reports.
    fn name(&self) -> String;
    /// Eq. (73): $`C_{Ls}(\beta, \theta)`$, angles in radians.
    fn c_ls<D: Real>(&self, beta: D, theta: D) -> Result<Vector6<D>>;
    /// Which skew-wind approach the model's coefficients already follow: bivariate (3D),
    /// or already mapped by the 2D approach (eq. 211) or the cosine rule (eq. 212).
    /// Formulations that apply a mapping themselves refuse a model that already is.
    fn approach(&self) -> Approach {
        Approach::Bivariate
    }
    /// The region of (β, θ) where the model rests on data ([`domain`]): fitted models
    /// carry one (coefficient files of schema version 3); `None` — the default, and every
    /// polynomial file — means the model carries no domain, and nothing is flagged.
    fn domain(&self) -> Option<&Domain> {
        None
    }
    /// Whether (β, θ) (rad) is inside the model's data domain; `None` without a domain.
    fn in_domain(&self, beta: f64, theta: f64) -> Option<bool> {
        self.domain().map(|d| d.contains(beta, theta, false))
    }
}

/// Value and first derivatives of a model at one (β, θ).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jet {
    /// $`C`$.
    pub c: Vector6<f64>,
    /// $`C'_\beta = \partial C / \partial \beta`$ (1/rad).
    pub d_beta: Vector6<f64>,
    /// $`C'_\theta = \partial C / \partial \theta`$ (1/rad).
    pub d_theta: Vector6<f64>,
}

/// Value, first and second derivatives of a model at one (β, θ).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jet2 {
    /// Value and first derivatives.
    pub jet: Jet,
    /// $`\partial^2 C/\partial\beta^2`$.
    pub d_bb: Vector6<f64>,
    /// $`\partial^2 C/\partial\beta\,\partial\theta`$.
    pub d_bt: Vector6<f64>,
    /// $`\partial^2 C/\partial\theta^2`$.
    pub d_tt: Vector6<f64>,
}

/// Value and derivatives up to third order of a model at one (β, θ).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jet3 {
    /// Value, first and second derivatives.
    pub jet2: Jet2,
    /// $`\partial^3 C/\partial\beta^3`$.
    pub d_bbb: Vector6<f64>,
    /// $`\partial^3 C/\partial\beta^2\,\partial\theta`$.
    pub d_bbt: Vector6<f64>,
    /// $`\partial^3 C/\partial\beta\,\partial\theta^2`$.
    pub d_btt: Vector6<f64>,
    /// $`\partial^3 C/\partial\theta^3`$.
    pub d_ttt: Vector6<f64>,
}

/// The object-safe view of a coefficient model.
pub trait DynModel: Send + Sync + std::fmt::Debug {
    /// A short name for reports.
    fn model_name(&self) -> String;
    /// $`C_{Ls}(\beta, \theta)`$ in `f64`.
    fn value(&self, beta: f64, theta: f64) -> Result<Vector6<f64>>;
    /// $`C_{Ls}`$, $`C'_{Ls,\beta}`$, $`C'_{Ls,\theta}`$ by forward-mode AD of the generic model.
    fn jet(&self, beta: f64, theta: f64) -> Result<Jet>;
    /// Value, gradient and Hessian in (β, θ) by second-order AD of the generic model.
    fn jet2(&self, beta: f64, theta: f64) -> Result<Jet2>;
    /// Derivatives up to third order, by third-order AD of the generic model.
    fn jet3(&self, beta: f64, theta: f64) -> Result<Jet3>;
    /// See [`CoefficientModel::approach`].
    fn model_approach(&self) -> Approach;
    /// See [`CoefficientModel::domain`] (`None`: no data domain, e.g. a polynomial file).
    fn model_domain(&self) -> Option<&Domain>;
    /// See [`CoefficientModel::in_domain`]: `Some(false)` where the coefficients are
    /// extrapolated, `None` when the model carries no domain.
    fn in_domain(&self, beta: f64, theta: f64) -> Option<bool>;
}

fn hhd(x: f64) -> HyperHyperDual64 {
    HyperHyperDual64::from_re(x)
}

impl<T: CoefficientModel> DynModel for T {
    fn model_name(&self) -> String {
        self.name()
    }
    fn value(&self, beta: f64, theta: f64) -> Result<Vector6<f64>> {
        self.c_ls(beta, theta)
    }
    fn jet(&self, beta: f64, theta: f64) -> Result<Jet> {
        let (v, j) = jacobian::<2, 6, _>(
            |x: SVector<DualSVec64<2>, 2>| self.c_ls(x[0], x[1]),
            &SVector::<f64, 2>::new(beta, theta),
        )?;
        Ok(Jet {
            c: v,
            d_beta: j.column(0).into(),
            d_theta: j.column(1).into(),
        })
    }
    fn jet2(&self, beta: f64, theta: f64) -> Result<Jet2> {
        let b = Dual2SVec64::<2>::from_re(beta).derivative(0);
        let t = Dual2SVec64::<2>::from_re(theta).derivative(1);
        let y = self.c_ls(b, t)?;
        let (mut c0, mut gb, mut gt) = (Vector6::zeros(), Vector6::zeros(), Vector6::zeros());
        let (mut hbb, mut hbt, mut htt) = (Vector6::zeros(), Vector6::zeros(), Vector6::zeros());
        for k in 0..6 {
            let g = y[k].v1.unwrap_generic(U1, Const::<2>);
            let h = y[k].v2.unwrap_generic(Const::<2>, Const::<2>);
            c0[k] = y[k].re;
            gb[k] = g[0];
            gt[k] = g[1];
            hbb[k] = h[(0, 0)];
            hbt[k] = h[(0, 1)];
            htt[k] = h[(1, 1)];
        }
        Ok(Jet2 {
            jet: Jet {
                c: c0,
                d_beta: gb,
                d_theta: gt,
            },
            d_bb: hbb,
            d_bt: hbt,
            d_tt: htt,
        })
    }
    fn jet3(&self, beta: f64, theta: f64) -> Result<Jet3> {
        // Four evaluations with the three infinitesimals along (β,β,β), (β,β,θ), (β,θ,θ)
        // and (θ,θ,θ): each gives one third partial; the lower ones come along.
        let bbb = self.c_ls(
            hhd(beta).derivative1().derivative2().derivative3(),
            hhd(theta),
        )?;
        let bbt = self.c_ls(
            hhd(beta).derivative1().derivative2(),
            hhd(theta).derivative3(),
        )?;
        let btt = self.c_ls(
            hhd(beta).derivative1(),
            hhd(theta).derivative2().derivative3(),
        )?;
        let ttt = self.c_ls(
            hhd(beta),
            hhd(theta).derivative1().derivative2().derivative3(),
        )?;
        let v = |f: &dyn Fn(usize) -> f64| Vector6::from_fn(|k, _| f(k));
        Ok(Jet3 {
            jet2: Jet2 {
                jet: Jet {
                    c: v(&|k| bbb[k].re),
                    d_beta: v(&|k| bbb[k].eps1),
                    d_theta: v(&|k| ttt[k].eps1),
                },
                d_bb: v(&|k| bbb[k].eps1eps2),
                d_bt: v(&|k| bbt[k].eps1eps3),
                d_tt: v(&|k| ttt[k].eps1eps2),
            },
            d_bbb: v(&|k| bbb[k].eps1eps2eps3),
            d_bbt: v(&|k| bbt[k].eps1eps2eps3),
            d_btt: v(&|k| btt[k].eps1eps2eps3),
            d_ttt: v(&|k| ttt[k].eps1eps2eps3),
        })
    }
    fn model_approach(&self) -> Approach {
        self.approach()
    }
    fn model_domain(&self) -> Option<&Domain> {
        self.domain()
    }
    fn in_domain(&self, beta: f64, theta: f64) -> Option<bool> {
        CoefficientModel::in_domain(self, beta, theta)
    }
}

/// Eq. (73): $`C_{Ls}(\tilde\beta, \tilde\theta)`$ on any scalar, by the Taylor polynomial of
/// the order the scalar carries around its real point $`(\beta_0, \theta_0)`$ (module doc):
/// on `f64` the plain value; on a first-order dual
/// $`C_0 + C'_\beta\,\delta_\beta + C'_\theta\,\delta_\theta`$; on second- and third-order duals
/// the second- and third-order terms as well. Exact in the scalar's algebra; a scalar of
/// order above [`MAX_LIFT_ORDER`] is an error.
pub fn c_ls<D: Real>(model: &dyn DynModel, beta: D, theta: D) -> Result<Vector6<D>> {
    let (b0, t0) = (beta.re(), theta.re());
    match D::NDERIV {
        0 => Ok(model.value(b0, t0)?.map(c::<D>)),
        1 => {
            let j = model.jet(b0, t0)?;
            let (db, dt) = (beta - c::<D>(b0), theta - c::<D>(t0));
            Ok(Vector6::from_fn(|k, _| {
                c::<D>(j.c[k]) + db * c::<D>(j.d_beta[k]) + dt * c::<D>(j.d_theta[k])
            }))
        }
        2 => {
            let j = model.jet2(b0, t0)?;
            let (db, dt) = (beta - c::<D>(b0), theta - c::<D>(t0));
            let (bb, bt, tt) = (db * db * 0.5, db * dt, dt * dt * 0.5);
            Ok(Vector6::from_fn(|k, _| {
                c::<D>(j.jet.c[k])
                    + db * j.jet.d_beta[k]
                    + dt * j.jet.d_theta[k]
                    + bb * j.d_bb[k]
                    + bt * j.d_bt[k]
                    + tt * j.d_tt[k]
            }))
        }
        3 => {
            let j = model.jet3(b0, t0)?;
            let j2 = &j.jet2;
            let (db, dt) = (beta - c::<D>(b0), theta - c::<D>(t0));
            let (bb, bt, tt) = (db * db * 0.5, db * dt, dt * dt * 0.5);
            let (bbb, bbt, btt, ttt) = (
                db * db * db * (1.0 / 6.0),
                db * db * dt * 0.5,
                db * dt * dt * 0.5,
                dt * dt * dt * (1.0 / 6.0),
            );
            Ok(Vector6::from_fn(|k, _| {
                c::<D>(j2.jet.c[k])
                    + db * j2.jet.d_beta[k]
                    + dt * j2.jet.d_theta[k]
                    + bb * j2.d_bb[k]
                    + bt * j2.d_bt[k]
                    + tt * j2.d_tt[k]
                    + bbb * j.d_bbb[k]
                    + bbt * j.d_bbt[k]
                    + btt * j.d_btt[k]
                    + ttt * j.d_ttt[k]
            }))
        }
        n => Err(Error::Model {
            model: model.model_name(),
            message: format!(
                "the coefficient lift is exact up to derivative order {MAX_LIFT_ORDER}; \
                 this scalar carries order {n} and would be silently truncated"
            ),
        }),
    }
}

/// Eq. (77) inverted: $`C_{Lw\sim} = T_{Lw\sim Ls}\, C_{Ls}`$, the coefficients in the
/// instantaneous wind system at $`(\tilde\beta, \tilde\theta)`$.
pub fn c_lw<D: Real>(model: &dyn DynModel, beta_t: D, theta_t: D) -> Result<Vector6<D>> {
    let t_lw_ls = block6(&t_ls_lw(beta_t, theta_t).transpose());
    Ok(t_lw_ls * c_ls(model, beta_t, theta_t)?)
}

/// Eq. (85) inverted: $`C_{Gw}(\beta,\theta) = T_{GwLs}(\beta,\theta)\, C_{Ls}(\beta,\theta)`$,
/// the mean-wind-axis coefficients as a function of the mean angles.
pub fn c_gw<D: Real>(model: &dyn DynModel, beta: D, theta: D) -> Result<Vector6<D>> {
    Ok(block6(&t_gw_ls(beta, theta)) * c_ls(model, beta, theta)?)
}

fn apply_blocks(t: &Matrix3<f64>, v: &Vector6<f64>) -> Vector6<f64> {
    let f = t * v.fixed_rows::<3>(0);
    let m = t * v.fixed_rows::<3>(3);
    Vector6::new(f[0], f[1], f[2], m[0], m[1], m[2])
}

/// Eqs (86)–(87) as printed:
/// $`C'_{Ls,\beta} = \frac{\partial T_{LsGw}}{\partial\beta} C_{Gw} + T_{LsGw}\,C'_{Gw,\beta}`$ and
/// likewise for θ — the Ls derivatives from Gw ones, with $`\partial T/\partial\beta`$ by hand.
pub fn ls_derivatives_eq86_87(beta: f64, theta: f64, gw: &Jet) -> Jet {
    let t = crate::frames::t_ls_gw(beta, theta);
    Jet {
        c: apply_blocks(&t, &gw.c),
        d_beta: apply_blocks(&dt_ls_gw_dbeta(beta, theta), &gw.c) + apply_blocks(&t, &gw.d_beta),
        d_theta: apply_blocks(&dt_ls_gw_dtheta(beta, theta), &gw.c) + apply_blocks(&t, &gw.d_theta),
    }
}

/// Eqs (85)–(87) solved for the Gw system (what eq. 90 needs):
/// $`C_{Gw} = T_{GwLs} C_{Ls}`$,
/// $`C'_{Gw,\beta} = T_{GwLs}\left(C'_{Ls,\beta} - \frac{\partial T_{LsGw}}{\partial\beta} C_{Gw}\right)`$,
/// and likewise for θ. Uses the model's AD jet and the hand-derived $`\partial T/\partial\beta`$.
pub fn gw_derivatives_eq85_87(beta: f64, theta: f64, ls: &Jet) -> Jet {
    let tg = t_gw_ls(beta, theta);
    let cg = apply_blocks(&tg, &ls.c);
    Jet {
        c: cg,
        d_beta: apply_blocks(
            &tg,
            &(ls.d_beta - apply_blocks(&dt_ls_gw_dbeta(beta, theta), &cg)),
        ),
        d_theta: apply_blocks(
            &tg,
            &(ls.d_theta - apply_blocks(&dt_ls_gw_dtheta(beta, theta), &cg)),
        ),
    }
}

/// Resolve a model name or path: the name of a built-in model ([`builtin::NAMES`]) or a
/// JSON coefficient file (see [`polynomial`] for schema version 1, [`fitted`] for version 2).
pub fn load(spec: &str) -> Result<std::sync::Arc<dyn DynModel>> {
    if let Some(m) = builtin::by_name(spec) {
        return m;
    }
    let text = std::fs::read_to_string(spec).map_err(|source| {
        if source.kind() == std::io::ErrorKind::NotFound {
            Error::UnknownModel {
                spec: spec.to_string(),
                valid: builtin::NAMES.join(", "),
            }
        } else {
            Error::Io {
                path: spec.to_string(),
                source,
            }
        }
    })?;
    from_json_str(&text, spec)
}

/// A coefficient file's model from its text, version 1, 2 or 3; `origin` names it.
pub fn from_json_str(text: &str, origin: &str) -> Result<std::sync::Arc<dyn DynModel>> {
    let version = match schema::parse_root(text, origin) {
        Ok(root) => schema::version(&root, origin)?,
        Err(_) => 1, // let the parser report the JSON error
    };
    Ok(match version {
        2 | 3 => std::sync::Arc::new(fitted::FittedModel::from_json_str(text, origin)?),
        _ => std::sync::Arc::new(Polynomial::from_json_str(text, origin)?),
    })
}
