//! Pontoon hydrodynamics: constant (frequency-independent) added mass and
//! optional potential damping, per pontoon DOF in pontoon local axes
//! ($`x_p`$ = surge across the bridge, $`y_p`$ = sway along it, $`z`$ heave,
//! $`r_x`$ roll = bridge pitch, $`r_y`$ pitch = bridge roll, $`r_z`$ yaw).
//!
//! The thesis' frequency-dependent matrices (Fig. 15) are not public; the
//! added mass here is identified from the author's reference frequencies
//! (`skewwind bridge calibrate`, see `derivations/bridge-calibration.md`) and
//! stored in `data/bridge/added_mass_calibrated.json`. The potential damping
//! is **zero by default**: nothing public constrains it, and the modal
//! analysis (undamped) does not use it.

use nalgebra::SMatrix;
use serde::{Deserialize, Serialize};

use super::error::BridgeError;

/// The calibrated added-mass file, embedded at compile time.
pub const CALIBRATED_JSON: &str = include_str!("../../data/bridge/added_mass_calibrated.json");

/// Names of the six pontoon DOFs.
pub const PONTOON_DOFS: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];

/// Constant pontoon hydrodynamic properties (diagonal, pontoon local axes).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PontoonHydro {
    /// Added mass: kg for x, y, z; kg m² for rx, ry, rz.
    pub added_mass: [f64; 6],
    /// Potential damping: N s/m and N m s/rad (zero by default).
    #[serde(default)]
    pub potential_damping: [f64; 6],
    /// Provenance of the values (free form).
    #[serde(default)]
    pub provenance: serde_json::Value,
}

impl PontoonHydro {
    /// No hydrodynamics at all.
    pub fn none() -> Self {
        Self {
            added_mass: [0.0; 6],
            potential_damping: [0.0; 6],
            provenance: serde_json::Value::Null,
        }
    }

    /// The calibrated values shipped in `data/bridge/added_mass_calibrated.json`.
    pub fn calibrated() -> Result<Self, BridgeError> {
        Self::from_json_str(CALIBRATED_JSON, "data/bridge/added_mass_calibrated.json")
    }

    /// Load from a file.
    pub fn from_path(path: &str) -> Result<Self, BridgeError> {
        let text = std::fs::read_to_string(path).map_err(|e| BridgeError::io(path, e))?;
        Self::from_json_str(&text, path)
    }

    /// Parse and validate.
    pub fn from_json_str(text: &str, path: &str) -> Result<Self, BridgeError> {
        let h: Self = serde_json::from_str(text).map_err(|source| BridgeError::Json {
            path: path.to_string(),
            source,
        })?;
        h.validate()?;
        Ok(h)
    }

    /// Added mass and damping must be finite and non-negative.
    pub fn validate(&self) -> Result<(), BridgeError> {
        for (i, (a, c)) in self
            .added_mass
            .iter()
            .zip(self.potential_damping.iter())
            .enumerate()
        {
            if !(a.is_finite() && *a >= 0.0) {
                return Err(BridgeError::property(
                    format!("added_mass.{}", PONTOON_DOFS[i]),
                    format!("must be finite and >= 0, got {a}"),
                ));
            }
            if !(c.is_finite() && *c >= 0.0) {
                return Err(BridgeError::property(
                    format!("potential_damping.{}", PONTOON_DOFS[i]),
                    format!("must be finite and >= 0, got {c}"),
                ));
            }
        }
        Ok(())
    }

    /// The $`6\times6`$ diagonal added-mass matrix in pontoon local axes.
    pub fn added_mass_matrix(&self) -> SMatrix<f64, 6, 6> {
        SMatrix::<f64, 6, 6>::from_diagonal(&self.added_mass.into())
    }

    /// The $`6\times6`$ diagonal potential-damping matrix in pontoon local axes.
    pub fn damping_matrix(&self) -> SMatrix<f64, 6, 6> {
        SMatrix::<f64, 6, 6>::from_diagonal(&self.potential_damping.into())
    }
}
