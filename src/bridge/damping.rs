//! Damping (thesis eqs 195–196): Rayleigh structural damping plus the
//! optional hydrodynamic (potential) damping of the pontoons.
//!
//! **Which $`M`$?** The thesis' global mass $`M^G`$ holds the pontoon mass *and*
//! added mass (Table 5: "mass and added mass could be included together
//! here"), and eq. (195) uses that same $`M^G`$. [`structural_damping`]
//! therefore uses the model's $`M`$ including the added mass by default;
//! [`RayleighMass::Structural`] excludes it. The coefficients themselves do
//! not depend on this choice; only the matrix does.

use faer::Mat;

use super::assembly::BridgeModel;
use super::error::BridgeError;

/// Rayleigh coefficients $`(a_0, a_1)`$.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rayleigh {
    /// Mass-proportional coefficient $`a_0`$ [1/s].
    pub a0: f64,
    /// Stiffness-proportional coefficient $`a_1`$ (s).
    pub a1: f64,
}

/// Which mass matrix enters $`a_0 M`$.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RayleighMass {
    /// $`M`$ with the pontoon added mass (the thesis' $`M^G`$; default).
    WithAddedMass,
    /// $`M`$ without the added mass.
    Structural,
}

impl Rayleigh {
    /// Eq. (196) at two periods: solve $`\xi_k = \tfrac{a_0}{2\omega_k} + \tfrac{a_1\omega_k}{2}`$
    /// for $`k = 1, 2`$: $`a_0 = \dfrac{2\omega_1\omega_2(\xi_1\omega_2 - \xi_2\omega_1)}{\omega_2^2-\omega_1^2}`$,
    /// $`a_1 = \dfrac{2(\xi_2\omega_2 - \xi_1\omega_1)}{\omega_2^2-\omega_1^2}`$.
    pub fn from_periods(t1: f64, xi1: f64, t2: f64, xi2: f64) -> Result<Self, BridgeError> {
        for (n, v) in [("T1", t1), ("T2", t2)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(BridgeError::property(
                    n,
                    format!("period must be > 0, got {v}"),
                ));
            }
        }
        for (n, v) in [("xi1", xi1), ("xi2", xi2)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(BridgeError::property(
                    n,
                    format!("damping ratio must be >= 0, got {v}"),
                ));
            }
        }
        let w1 = std::f64::consts::TAU / t1;
        let w2 = std::f64::consts::TAU / t2;
        let d = w2 * w2 - w1 * w1;
        if d.abs() < 1e-12 * w2 * w2 {
            return Err(BridgeError::property(
                "T1, T2",
                "the two periods must differ",
            ));
        }
        Ok(Self {
            a0: 2.0 * w1 * w2 * (xi1 * w2 - xi2 * w1) / d,
            a1: 2.0 * (xi2 * w2 - xi1 * w1) / d,
        })
    }

    /// The thesis' choice: $`\xi = 0.5\,\%`$ at $`T = 120`$ s and $`T = 2`$ s.
    pub fn thesis() -> Self {
        // constant, valid inputs: cannot fail
        let (t1, t2, xi) = (120.0, 2.0, 0.005);
        let w1 = std::f64::consts::TAU / t1;
        let w2 = std::f64::consts::TAU / t2;
        let d = w2 * w2 - w1 * w1;
        Self {
            a0: 2.0 * w1 * w2 * (xi * w2 - xi * w1) / d,
            a1: 2.0 * (xi * w2 - xi * w1) / d,
        }
    }

    /// Eq. (196): $`\xi(\omega) = \dfrac{a_0}{2\omega} + \dfrac{a_1\omega}{2}`$.
    pub fn damping_ratio(&self, omega: f64) -> f64 {
        self.a0 / (2.0 * omega) + self.a1 * omega / 2.0
    }
}

/// Eq. (195), structural part: $`C_{Struct} = a_0 M + a_1 K`$ (full DOFs).
pub fn structural_damping(model: &BridgeModel, r: &Rayleigh, which: RayleighMass) -> Mat<f64> {
    let n = model.n_dofs();
    let mut m = model.m.clone();
    if which == RayleighMass::Structural {
        let mut no_added = model.clone();
        // setting zero added mass is always valid
        if no_added.set_added_mass([0.0; 6]).is_ok() {
            m = no_added.m;
        }
    }
    Mat::from_fn(n, n, |i, j| r.a0 * m[(i, j)] + r.a1 * model.k[(i, j)])
}

/// Eq. (195): $`C^G = C_{Hydro}^G + a_0 M^G + a_1 K^G`$.
pub fn total_damping(model: &BridgeModel, r: &Rayleigh, which: RayleighMass) -> Mat<f64> {
    let cs = structural_damping(model, r, which);
    let ch = model.hydrodynamic_damping();
    let n = model.n_dofs();
    Mat::from_fn(n, n, |i, j| cs[(i, j)] + ch[(i, j)])
}
