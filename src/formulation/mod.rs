//! Buffeting formulations: one module per theory.
//!
//! Each formulation codes its forces twice — the full non-linear definition, generic over
//! the scalar, and the source's printed linearised closed forms — and registers the audit
//! checks that compare the two (see [`crate::audit`]). Adding a theory means adding a
//! module here and listing its `CHECKS` in [`crate::audit::registry`]; nothing else changes.
//!
//! Shared here: the cross-section and air properties ([`Section`]) and the evaluation
//! point ([`Setting`]): a mean wind at one element, a section and a coefficient model.

pub mod costa3d;

use crate::coefficients::DynModel;
use crate::error::{finite, Error, Result};
use crate::frames::MeanWind;
use crate::scalar::{c, Real};
use nalgebra::Matrix6;

/// Default air density ρ (kg/m³).
pub const DEFAULT_RHO: f64 = 1.25;
/// Default deck width B (m) (the Bjørnafjord girder, thesis Table 2).
pub const DEFAULT_B: f64 = 31.0;

/// Air density and the reference width of the cross-section.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section {
    rho: f64,
    b: f64,
}

impl Section {
    /// ρ (kg/m³) and B (m), both finite and positive.
    pub fn new(rho: f64, b: f64) -> Result<Self> {
        for (name, v) in [("rho", rho), ("B", b)] {
            finite(name, v)?;
            if v <= 0.0 {
                return Err(Error::NonPositive { name, value: v });
            }
        }
        Ok(Self { rho, b })
    }
    /// ρ (kg/m³).
    pub fn rho(&self) -> f64 {
        self.rho
    }
    /// B (m).
    pub fn b(&self) -> f64 {
        self.b
    }
    /// Eq. (73): $`\boldsymbol B = \operatorname{diag}(B, B, B, B^2, B^2, B^2)`$.
    pub fn b_matrix<D: Real>(&self) -> Matrix6<D> {
        let b = self.b;
        Matrix6::from_diagonal(&nalgebra::Vector6::new(b, b, b, b * b, b * b, b * b).map(c::<D>))
    }
}

impl Default for Section {
    fn default() -> Self {
        Self {
            rho: DEFAULT_RHO,
            b: DEFAULT_B,
        }
    }
}

/// One evaluation point: the mean wind at an element, its section, its coefficients.
#[derive(Clone, Copy, Debug)]
pub struct Setting<'a> {
    /// Mean wind (β, θ, U) in the element's Ls.
    pub wind: MeanWind,
    /// ρ and B.
    pub section: Section,
    /// $`C_{Ls}(\beta, \theta)`$.
    pub model: &'a dyn DynModel,
}
