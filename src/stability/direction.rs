//! The stability of the bridge for one mean wind direction: the quasi-steady problem of
//! the direction ([`super::qs::QsProblem::from_response`]) and its first instability
//! ([`super::track::critical`]).

use super::qs::QsProblem;
use super::track::{critical, SearchOptions, Stability};
use crate::error::Result;
use crate::response::{Aero, ResponseProblem};
use crate::wind::{self, TABLE12};

/// The result for one direction.
#[derive(Clone, Debug)]
pub struct DirectionStability {
    /// The cardinal direction the wind comes from (deg).
    pub direction: f64,
    /// β_G (deg).
    pub beta_g: f64,
    /// The first instability, or stable up to U_max.
    pub stability: Stability,
    /// The quasi-steady problem of the direction (for the damping trace).
    pub qs: QsProblem,
}

/// The quasi-steady problem of the horizontal mean wind from the cardinal direction
/// `direction` (deg).
pub fn direction_problem(
    problem: &ResponseProblem,
    aero: &Aero,
    direction: f64,
) -> Result<(f64, QsProblem)> {
    let beta_g = wind::cardinal_to_beta_g(direction)?;
    let t = wind::t_gs_gw(beta_g.to_radians(), 0.0);
    Ok((
        beta_g,
        QsProblem::from_response(problem, aero, &TABLE12, &t)?,
    ))
}

/// The first instability for the horizontal mean wind from `direction` (deg).
pub fn analyse_direction(
    problem: &ResponseProblem,
    aero: &Aero,
    direction: f64,
    opt: &SearchOptions,
) -> Result<DirectionStability> {
    let (beta_g, qs) = direction_problem(problem, aero, direction)?;
    let stability = critical(&qs, opt)?;
    Ok(DirectionStability {
        direction,
        beta_g,
        stability,
        qs,
    })
}
