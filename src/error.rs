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
    /// A coefficient model that is neither a built-in name nor an existing file.
    #[error("unknown coefficient model \"{spec}\": not a built-in model (valid: {valid}) and no file of that name")]
    UnknownModel { spec: String, valid: String },
    /// A formulation id that is not in the list.
    #[error("unknown formulation \"{id}\" (valid: {valid})")]
    UnknownFormulation { id: String, valid: String },
    /// A setting outside a formulation's validity domain.
    #[error("{formulation}: {message}")]
    OutsideDomain {
        formulation: &'static str,
        message: String,
    },
    /// A point outside a model's data domain where extrapolation was forbidden
    /// (`--strict`).
    #[error("coefficient model {model}: (beta, theta) = ({beta_deg}°, {theta_deg}°) is outside its data domain ({domain}); --strict forbids extrapolated coefficients")]
    Extrapolated {
        model: String,
        beta_deg: f64,
        theta_deg: f64,
        domain: String,
    },
    /// A yaw in Zhu's own axes beyond his stated range |β̄| ≤ 90°: his convention orients the
    /// p-axis so that the mean wind has a non-negative p component, which re-labels such a
    /// wind (β̄ → β̄ ∓ 180°, q and p reversed); taken as given, his formulas would return
    /// derivatives of the wrong sign.
    #[error("Zhu's yaw β̄ = {beta_bar_deg}° is outside his range [-90°, 90°]: his convention orients the p-axis so that the mean wind has a non-negative p component (β̄ → β̄ ∓ 180°, q and p reversed); build his axes from Costa's (β, θ) with formulation::zhu::zhu_axes, which does so")]
    ZhuYawOutOfRange { beta_bar_deg: f64 },
    /// An invalid option or parameter.
    #[error("{0}")]
    Invalid(String),
    /// A response refused because the aeroelastic system it would integrate is past flutter
    /// or divergence (the stability guard, [`crate::response::guard`]).
    #[error("{what} refused: the aeroelastic modal system is {detail}. The frequency-domain response of an unstable system is not a response; run with --allow-unstable to compute it anyway (flagged in every output), or lower the speed or raise the damping")]
    Unstable {
        /// The refused case (`direction 280°`, `storm 17`).
        what: String,
        /// The guard's finding ([`crate::response::guard::StabilityMargin::describe`]).
        detail: String,
    },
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
    Bridge(#[from] BridgeError),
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
    /// A hydrodynamic database (the project's JSON or a WAMIT `.1` file) is malformed, does
    /// not cover a frequency, or does not match the structure it is applied to.
    #[error("hydrodynamic database `{path}`: {reason}")]
    HydroDatabase {
        /// File path (or the shipped database's name).
        path: String,
        /// What was wrong (with the line or field where there is one).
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
    /// A bridge model file (`data/bridge/bjornafjord.json` or `--model FILE`) is malformed:
    /// the file and the offending field (a dotted path such as `geometry.span`).
    #[error("bridge model `{file}`: field `{field}`: {reason}")]
    ModelFile {
        /// Model file path (or `<embedded> data/bridge/bjornafjord.json`).
        file: String,
        /// Dotted path of the field.
        field: String,
        /// What was wrong.
        reason: String,
    },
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
