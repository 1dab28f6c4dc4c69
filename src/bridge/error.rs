//! Errors of the floating-bridge structural model.

use thiserror::Error;

/// Everything that can go wrong while building, solving, calibrating or
/// reporting the floating-bridge model.
#[derive(Debug, Error)]
pub enum BridgeError {
    /// A geometric parameter is non-positive, non-finite or inconsistent.
    #[error("invalid geometry: {0}")]
    Geometry(String),
    /// A section, material or nodal property is physically invalid.
    #[error("invalid property `{name}`: {reason}")]
    Property {
        /// Name of the offending property.
        name: String,
        /// Why it is rejected.
        reason: String,
    },
    /// The mass matrix is not positive definite (Cholesky failed).
    #[error("mass matrix is not positive definite (Cholesky factorisation failed)")]
    MassNotPositiveDefinite,
    /// The symmetric eigensolver did not converge.
    #[error("symmetric eigensolver failed: {0}")]
    Eigen(String),
    /// More modes were requested than the model has degrees of freedom.
    #[error("requested {requested} modes but the model has only {available} free DOFs")]
    TooManyModes {
        /// Requested number of modes.
        requested: usize,
        /// Number of free degrees of freedom.
        available: usize,
    },
    /// A negative (or non-finite) eigenvalue where the model must be stable.
    #[error("eigenvalue {index} is {value:e}: the stiffness matrix is not positive semi-definite")]
    NegativeEigenvalue {
        /// Mode index (0-based).
        index: usize,
        /// Eigenvalue ω² (rad²/s²).
        value: f64,
    },
    /// Reading a data file failed.
    #[error("cannot read `{path}`: {source}")]
    Io {
        /// File path.
        path: String,
        /// Underlying I/O error.
        #[source]
        source: std::io::Error,
    },
    /// A JSON data file is malformed.
    #[error("malformed JSON in `{path}`: {source}")]
    Json {
        /// File path.
        path: String,
        /// Underlying parse error.
        #[source]
        source: serde_json::Error,
    },
    /// A CSV data file is malformed.
    #[error("malformed CSV data in `{path}`: {reason}")]
    Csv {
        /// File path.
        path: String,
        /// What was wrong.
        reason: String,
    },
    /// The reference data do not match the model (sizes, mode counts).
    #[error("reference data mismatch: {0}")]
    Reference(String),
    /// The calibration did not produce a usable result.
    #[error("calibration failed: {0}")]
    Calibration(String),
    /// Plotting failed.
    #[error("plotting failed: {0}")]
    Plot(String),
    /// Invalid command-line input.
    #[error("invalid argument: {0}")]
    Argument(String),
}

impl BridgeError {
    /// Helper: an I/O error with its path.
    pub fn io(path: impl Into<String>, source: std::io::Error) -> Self {
        Self::Io {
            path: path.into(),
            source,
        }
    }

    /// Helper: a property error.
    pub fn property(name: impl Into<String>, reason: impl Into<String>) -> Self {
        Self::Property {
            name: name.into(),
            reason: reason.into(),
        }
    }
}
