//! Bivariate polynomial coefficient models (the eq. 214 form) and their JSON files.
//!
//! Eq. (214): each component is $`C_k(\beta,\theta) = \sum_{(i,j)} c^{(k)}_{ij}\,\beta^i\theta^j`$
//! with β, θ in radians. The model is **not** periodic: it is evaluated as given on
//! β ∈ ]−180°, 180°].
//!
//! # File schema
//! ```json
//! {"system": "Ls",
//!  "components": {"Cx": [[i, j, c], ...], "Cy": [...], "Cz": [...],
//!                 "Crx": [...], "Cry": [...], "Crz": [...]}}
//! ```
//! This is **version 1** (no `version` key, or `"version": 1`). Version 2 — fitted models
//! that carry the eq. (213) symmetry extension or the 1D curves of the 2D and cosine-rule
//! approaches — is documented in [`super::fitted`]; [`super::schema::version`] tells them
//! apart, [`super::schema`] holds the validation they share and
//! [`crate::coefficients::load`] reads both.
//!
//! `system` must be `"Ls"`. Unknown keys, a missing component, a repeated `(i, j)` in one
//! component, a non-integer or negative power, or a non-finite coefficient are errors
//! that name the problem.

use super::term::Term;
use super::{schema, CoefficientModel};
use crate::error::{Error, Result};
use crate::scalar::{c, Real};
use nalgebra::Vector6;
use serde_json::Value;

/// The example model shipped with skewwind (`data/coefficients/example.json`).
pub const EXAMPLE_JSON: &str = include_str!("../../data/coefficients/example.json");
/// The shipped `example-deck` file: a closed-box deck realistic under skewwind's
/// normalisation (B for forces, B² for moments; `data/coefficients/README.md`).
pub const EXAMPLE_DECK_JSON: &str = include_str!("../../data/coefficients/example-deck.json");

/// Six bivariate polynomials in (β, θ), one per component of $`C_{Ls}`$.
#[derive(Clone, Debug, PartialEq)]
pub struct Polynomial {
    name: String,
    terms: [Vec<Term>; 6],
}

impl Polynomial {
    /// A model from its terms; validates finiteness and uniqueness of (i, j)
    /// ([`schema::validate_terms`]).
    pub fn new(name: impl Into<String>, terms: [Vec<Term>; 6]) -> Result<Self> {
        let name = name.into();
        schema::validate_terms(&terms).map_err(|message| Error::Model {
            model: name.clone(),
            message,
        })?;
        Ok(Self { name, terms })
    }

    /// The terms of component `k` (0 = Cx … 5 = Crz).
    pub fn terms(&self, k: usize) -> &[Term] {
        &self.terms[k]
    }

    /// The shipped example model.
    pub fn example() -> Result<Self> {
        Self::from_json_str(EXAMPLE_JSON, "example")
    }

    /// The `example-deck` model ([`EXAMPLE_DECK_JSON`]).
    pub fn example_deck() -> Result<Self> {
        Self::from_json_str(EXAMPLE_DECK_JSON, "example-deck")
    }

    /// Read a coefficient file.
    pub fn from_file(path: &str) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            path: path.to_string(),
            source,
        })?;
        Self::from_json_str(&text, path)
    }

    /// Parse the JSON schema above; `origin` names the file in errors.
    pub fn from_json_str(text: &str, origin: &str) -> Result<Self> {
        let root = schema::parse_root(text, origin)?;
        match schema::version(&root, origin)? {
            1 => {}
            v => {
                return Err(schema::file_err(
                    origin,
                    format!(
                    "version {v} is not a plain polynomial file: load it with coefficients::load"
                ),
                ))
            }
        }
        schema::check_keys(&root, origin, 1, &KEYS_V1)?;
        schema::check_system(&root, origin)?;
        let terms = schema::parse_terms(schema::required(&root, origin, "components")?, origin)?;
        Self::new(origin, terms)
    }

    /// The model as a coefficient file (the schema above).
    pub fn to_json(&self) -> Value {
        serde_json::json!({"system": "Ls", "components": schema::terms_json(&self.terms)})
    }
}

/// The keys of a version-1 file.
const KEYS_V1: [&str; 3] = ["version", "system", "components"];

/// Eq. (214): $`P(\beta, \theta) = \sum_{(i,j)} c_{ij}\,\beta^i\theta^j`$ on any scalar — the
/// one evaluation of the polynomial form, used by every model and fit that has it (a
/// univariate curve is the case i = 0).
pub fn eq214<D: Real>(terms: &[Term], beta: D, theta: D) -> D {
    let mut out = c::<D>(0.0);
    for t in terms {
        out += beta.powi(t.i as i32) * theta.powi(t.j as i32) * t.c;
    }
    out
}

impl CoefficientModel for Polynomial {
    fn name(&self) -> String {
        self.name.clone()
    }
    /// Eq. (214): $`C_k = \sum c_{ij}\beta^i\theta^j`$.
    fn c_ls<D: Real>(&self, beta: D, theta: D) -> Result<Vector6<D>> {
        Ok(Vector6::from_fn(|k, _| eq214(&self.terms[k], beta, theta)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(components: &str) -> String {
        format!(r#"{{"system": "Ls", "components": {{{components}}}}}"#)
    }
    const REST: &str = r#""Cy": [], "Cz": [], "Crx": [], "Cry": [], "Crz": []"#;

    fn error_of(text: &str) -> String {
        Polynomial::from_json_str(text, "t.json")
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn parses_and_evaluates() {
        let p = Polynomial::from_json_str(
            &file(&format!(r#""Cx": [[1, 2, 0.5], [0, 0, 1]], {REST}"#)),
            "t",
        )
        .unwrap();
        let v = p.c_ls(2.0_f64, 3.0_f64).unwrap();
        assert_eq!(v[0], 0.5 * 2.0 * 9.0 + 1.0);
        assert_eq!(v[1], 0.0);
    }

    #[test]
    fn rejects_each_malformation_by_name() {
        assert!(error_of(&file(REST)).contains("missing component \"Cx\""));
        assert!(
            error_of(&file(&format!(r#""Cx": [[1, 1, 1], [1, 1, 2]], {REST}"#)))
                .contains("repeated")
        );
        assert!(error_of(&file(&format!(r#""Cx": [[1.5, 1, 1]], {REST}"#)))
            .contains("non-negative integer"));
        assert!(error_of(&file(&format!(r#""Cx": [[-1, 1, 1]], {REST}"#)))
            .contains("non-negative integer"));
        assert!(
            error_of(&file(&format!(r#""Cx": [[1, 1, "NaN"]], {REST}"#))).contains("finite number")
        );
        assert!(error_of(&file(&format!(r#""Cx": [[1, 1]], {REST}"#))).contains("three numbers"));
        assert!(error_of(&file(&format!(r#""Cx": [], "Cq": [], {REST}"#)))
            .contains("unknown component \"Cq\""));
        assert!(error_of(r#"{"system": "Gw", "components": {}}"#).contains("only \"Ls\""));
        assert!(
            error_of(r#"{"system": "Ls", "components": {}, "extra": 1}"#)
                .contains("unknown key \"extra\"")
        );
        assert!(error_of(r#"{"system": "Ls""#).contains("not valid JSON"));
        assert!(
            error_of(&file(&format!(r#""Cx": [[1, 1, 1e999]], {REST}"#)))
                .contains("not valid JSON")
        );
    }

    #[test]
    fn round_trips_through_json() {
        let p = Polynomial::example().unwrap();
        let q = Polynomial::from_json_str(&p.to_json().to_string(), "example").unwrap();
        assert_eq!(p, q);
    }
}
