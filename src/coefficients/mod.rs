//! Aerodynamic coefficient models $`C_{Ls}(\beta, \theta)`$ (eqs 73, 77, 84–87).
//!
//! A model gives the six coefficients of an element in its local structural system,
//! $`C_{Ls} = [C_x, C_y, C_z, C_{rx}, C_{ry}, C_{rz}]^T`$, normalised by $`B`$ (forces) and
//! $`B^2`$ (moments), as functions of the local yaw β and inclination θ in radians.
//!
//! Two traits:
//! * [`CoefficientModel`] — what a model implements, **generic over the scalar**, so its
//!   derivatives $`C'_\beta = \partial C/\partial\beta`$ and $`C'_\theta`$ come from
//!   automatic differentiation, never from hand-written derivatives.
//! * [`DynModel`] — the object-safe view every formulation takes (`&dyn DynModel`),
//!   implemented for every [`CoefficientModel`]. [`c_ls`] lifts it back onto any dual
//!   scalar by the chain rule, which is exact to first order — all the linear theory needs.

pub mod polynomial;
pub mod trig;

use crate::error::Result;
use crate::frames::{block6, dt_ls_gw_dbeta, dt_ls_gw_dtheta, t_gw_ls, t_ls_lw};
use crate::scalar::{c, jacobian, Real};
use nalgebra::{Matrix3, SVector, Vector6};
use num_dual::DualSVec64;

pub use polynomial::Polynomial;
pub use trig::TrigModel;

/// The component names in order: forces $`x, y, z`$ then moments $`rx, ry, rz`$.
pub const COMPONENTS: [&str; 6] = ["Cx", "Cy", "Cz", "Crx", "Cry", "Crz"];

/// A coefficient model, generic over the scalar (implement this one).
pub trait CoefficientModel: Send + Sync + std::fmt::Debug {
    /// A short name for reports.
    fn name(&self) -> String;
    /// Eq. (73): $`C_{Ls}(\beta, \theta)`$, angles in radians.
    fn c_ls<D: Real>(&self, beta: D, theta: D) -> Result<Vector6<D>>;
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

/// The object-safe view of a coefficient model.
pub trait DynModel: Send + Sync + std::fmt::Debug {
    /// A short name for reports.
    fn model_name(&self) -> String;
    /// $`C_{Ls}(\beta, \theta)`$ in `f64`.
    fn value(&self, beta: f64, theta: f64) -> Result<Vector6<f64>>;
    /// $`C_{Ls}`$, $`C'_{Ls,\beta}`$, $`C'_{Ls,\theta}`$ by forward-mode AD of the generic model.
    fn jet(&self, beta: f64, theta: f64) -> Result<Jet>;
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
}

/// Eq. (73): $`C_{Ls}(\tilde\beta, \tilde\theta)`$ on any scalar, by the first-order chain rule
/// $`C(\tilde\beta,\tilde\theta) = C_0 + C'_\beta\,(\tilde\beta-\tilde\beta_0) + C'_\theta\,(\tilde\theta-\tilde\theta_0)`$
/// around the real point $`(\tilde\beta_0,\tilde\theta_0)`$; on `f64` it is the plain value.
pub fn c_ls<D: Real>(model: &dyn DynModel, beta: D, theta: D) -> Result<Vector6<D>> {
    let (b0, t0) = (beta.re(), theta.re());
    let j = model.jet(b0, t0)?;
    let (db, dt) = (beta - c::<D>(b0), theta - c::<D>(t0));
    Ok(Vector6::from_fn(|k, _| {
        c::<D>(j.c[k]) + db * c::<D>(j.d_beta[k]) + dt * c::<D>(j.d_theta[k])
    }))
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

/// Resolve a model name or path: a JSON file path (see [`polynomial`] for the schema,
/// versions 1 and 2) or the name of a built-in model: `example`, or the wind-tunnel fits
/// `bjornafjord-constrained`, `bjornafjord-free`, `bjornafjord-2d`, `bjornafjord-cosine`
/// ([`crate::windtunnel::model`]).
pub fn load(spec: &str) -> Result<std::sync::Arc<dyn DynModel>> {
    if spec == "example" {
        return Ok(std::sync::Arc::new(Polynomial::example()?));
    }
    if let Some(m) = crate::windtunnel::model::builtin(spec) {
        return Ok(std::sync::Arc::new(m?));
    }
    let text = std::fs::read_to_string(spec).map_err(|source| crate::error::Error::Io {
        path: spec.to_string(),
        source,
    })?;
    from_json_str(&text, spec)
}

/// A coefficient file's model from its text, version 1 or 2; `origin` names it.
pub fn from_json_str(text: &str, origin: &str) -> Result<std::sync::Arc<dyn DynModel>> {
    let version = match serde_json::from_str::<serde_json::Value>(text) {
        Ok(root) => polynomial::file_version(&root, origin)?,
        Err(_) => 1, // let the parser report the JSON error
    };
    Ok(match version {
        2 => std::sync::Arc::new(crate::windtunnel::model::FittedModel::from_json_str(
            text, origin,
        )?),
        _ => std::sync::Arc::new(Polynomial::from_json_str(text, origin)?),
    })
}
