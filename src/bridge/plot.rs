//! SVG mode-shape plots (placeholder until implemented).
use super::assembly::BridgeModel;
use super::error::BridgeError;

/// Plot the given modes (1-based) into `out`; returns the written files.
pub fn plot_modes(
    _model: &BridgeModel,
    _modes: &[usize],
    _scale: f64,
    _out: &str,
) -> Result<Vec<String>, BridgeError> {
    Err(BridgeError::Plot("not implemented yet".into()))
}
