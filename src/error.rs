//! The aerodynamic layer's error type.

use thiserror::Error;

/// Everything that can go wrong in frames, coefficient models, formulations and the audit.
#[derive(Debug, Error)]
pub enum Error {
    /// A number that must be finite is NaN or infinite.
    #[error("{name} = {value} is not a finite number")]
    NonFinite { name: &'static str, value: f64 },
    /// θ outside the open interval ]−90°, 90°[ (the yaw angle is undefined at ±90°).
    #[error("inclination θ = {theta_deg}° is outside ]-90°, 90°[: at θ = ±90° cos θ = 0, the yaw angle β is undefined and eq. (80) divides by zero")]
    ThetaOutOfRange { theta_deg: f64 },
    /// β outside the half-open interval ]−180°, 180°].
    #[error(
        "yaw β = {beta_deg}° is outside ]-180°, 180°] (wrap it first, e.g. with frames::wrap_beta)"
    )]
    BetaOutOfRange { beta_deg: f64 },
    /// A mean wind speed that is zero or negative.
    #[error("mean wind speed U = {0} m/s must be positive")]
    NonPositiveSpeed(f64),
    /// A non-positive section or air property.
    #[error("{name} = {value} must be positive")]
    NonPositive { name: &'static str, value: f64 },
    /// A wind vector with no component in the element's xy-plane.
    #[error("the wind vector is perpendicular to the element's xy-plane (θ = ±90°): its yaw angle is undefined")]
    VerticalWind,
    /// A zero wind vector.
    #[error("the wind vector is zero: no angles can be defined")]
    ZeroWind,
    /// A malformed coefficient file.
    #[error("coefficient file {path}: {message}")]
    CoefficientFile { path: String, message: String },
    /// A coefficient model asked for something it cannot give.
    #[error("coefficient model {model}: {message}")]
    Model { model: String, message: String },
    /// An invalid option or parameter.
    #[error("{0}")]
    Invalid(String),
    /// A malformed wind-tunnel data file (CSV): names the file and, where known, the
    /// 1-based line number in the file and the column.
    #[error("{path}{}{}: {message}", line.map(|l| format!(", line {l}")).unwrap_or_default(), column.as_ref().map(|c| format!(", column \"{c}\"")).unwrap_or_default())]
    DataFile {
        path: String,
        line: Option<usize>,
        column: Option<String>,
        message: String,
    },
    /// A coefficient fit that cannot be made: inconsistent or unknown constraints, too
    /// few data points for the unknowns left after the constraints, a singular design.
    #[error("fit of {component}: {message}")]
    Fit { component: String, message: String },
    /// An error of the bridge model.
    #[error(transparent)]
    Bridge(#[from] crate::bridge::BridgeError),
    /// I/O with a path for context.
    #[error("{path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
}

/// Result alias for the aerodynamic layer.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Check that `value` is finite.
pub fn finite(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::NonFinite { name, value })
    }
}
