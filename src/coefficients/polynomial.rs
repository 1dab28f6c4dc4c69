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
//! approaches — is documented in [`crate::windtunnel::model`]; [`file_version`] tells them
//! apart and [`crate::coefficients::load`] reads both.
//!
//! `system` must be `"Ls"`. Unknown keys, a missing component, a repeated `(i, j)` in one
//! component, a non-integer or negative power, or a non-finite coefficient are errors
//! that name the problem.

use super::{CoefficientModel, COMPONENTS};
use crate::error::{Error, Result};
use crate::scalar::{c, Real};
use nalgebra::Vector6;
use serde_json::Value;
use std::collections::BTreeSet;

/// The example model shipped with skewwind (`data/coefficients/example.json`).
pub const EXAMPLE_JSON: &str = include_str!("../../data/coefficients/example.json");

/// One term $`c\,\beta^i\theta^j`$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Term {
    /// Power of β.
    pub i: u32,
    /// Power of θ.
    pub j: u32,
    /// Coefficient.
    pub c: f64,
}

/// Six bivariate polynomials in (β, θ), one per component of $`C_{Ls}`$.
#[derive(Clone, Debug, PartialEq)]
pub struct Polynomial {
    name: String,
    terms: [Vec<Term>; 6],
}

impl Polynomial {
    /// A model from its terms; validates finiteness and uniqueness of (i, j).
    pub fn new(name: impl Into<String>, terms: [Vec<Term>; 6]) -> Result<Self> {
        let name = name.into();
        for (k, ts) in terms.iter().enumerate() {
            let mut seen = BTreeSet::new();
            for t in ts {
                if !t.c.is_finite() {
                    return Err(Error::Model {
                        model: name,
                        message: format!(
                            "{}: coefficient of β^{}θ^{} is not finite",
                            COMPONENTS[k], t.i, t.j
                        ),
                    });
                }
                if !seen.insert((t.i, t.j)) {
                    return Err(Error::Model {
                        model: name,
                        message: format!(
                            "{}: term (i, j) = ({}, {}) is repeated",
                            COMPONENTS[k], t.i, t.j
                        ),
                    });
                }
            }
        }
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
        let err = |message: String| Error::CoefficientFile {
            path: origin.to_string(),
            message,
        };
        let root = parse_object(
            text,
            origin,
            &["system", "components", "version"],
            "expected \"system\" and \"components\"",
        )?;
        let obj = root
            .as_object()
            .ok_or_else(|| err("the top level must be a JSON object".into()))?;
        match file_version(&root, origin)? {
            1 => {}
            v => {
                return Err(err(format!(
                    "version {v} is not a plain polynomial file: load it with coefficients::load"
                )))
            }
        }
        match obj.get("system") {
            Some(Value::String(s)) if s == "Ls" => {}
            Some(Value::String(s)) => {
                return Err(err(format!(
                    "system \"{s}\" is not supported: only \"Ls\" (local structural) is"
                )))
            }
            Some(_) => return Err(err("\"system\" must be the string \"Ls\"".into())),
            None => return Err(err("missing key \"system\"".into())),
        }
        let comps = obj
            .get("components")
            .ok_or_else(|| err("missing key \"components\"".into()))?;
        let terms = parse_terms(comps, origin)?;
        Self::new(origin, terms)
    }

    /// The model as a coefficient file (the schema above).
    pub fn to_json(&self) -> Value {
        let mut comps = serde_json::Map::new();
        for (k, name) in COMPONENTS.iter().enumerate() {
            let list: Vec<Value> = self.terms[k]
                .iter()
                .map(|t| serde_json::json!([t.i, t.j, t.c]))
                .collect();
            comps.insert(name.to_string(), Value::Array(list));
        }
        serde_json::json!({"system": "Ls", "components": comps})
    }
}

/// Parse a coefficient file's text into a JSON object whose keys are all in `allowed`
/// (`expected` says what is allowed, for the error). Shared by every file version.
pub fn parse_object(text: &str, origin: &str, allowed: &[&str], expected: &str) -> Result<Value> {
    let err = |message: String| Error::CoefficientFile {
        path: origin.to_string(),
        message,
    };
    let root: Value =
        serde_json::from_str(text).map_err(|e| err(format!("not valid JSON: {e}")))?;
    let obj = root
        .as_object()
        .ok_or_else(|| err("the top level must be a JSON object".into()))?;
    if let Some(key) = obj.keys().find(|k| !allowed.contains(&k.as_str())) {
        return Err(err(format!("unknown key \"{key}\" ({expected})")));
    }
    Ok(root)
}

/// The schema version of a parsed coefficient file: 1 without a `version` key, else its
/// value, which must be 1 or 2.
pub fn file_version(root: &Value, origin: &str) -> Result<u32> {
    match root.get("version") {
        None => Ok(1),
        Some(v) => match v.as_u64() {
            Some(n @ (1 | 2)) => Ok(n as u32),
            _ => Err(Error::CoefficientFile {
                path: origin.to_string(),
                message: format!("\"version\" {v} is not supported (1 or 2)"),
            }),
        },
    }
}

/// Parse a `"components"` block (`{"Cx": [[i, j, c], ...], ...}`, all six required) —
/// shared by schema versions 1 and 2; `origin` names the file in errors.
pub fn parse_terms(comps: &Value, origin: &str) -> Result<[Vec<Term>; 6]> {
    let err = |message: String| Error::CoefficientFile {
        path: origin.to_string(),
        message,
    };
    let comps = comps
        .as_object()
        .ok_or_else(|| err("\"components\" must be an object".into()))?;
    for key in comps.keys() {
        if !COMPONENTS.contains(&key.as_str()) {
            return Err(err(format!(
                "unknown component \"{key}\" (expected {})",
                COMPONENTS.join(", ")
            )));
        }
    }
    let mut terms: [Vec<Term>; 6] = Default::default();
    for (k, name) in COMPONENTS.iter().enumerate() {
        let list = comps
            .get(*name)
            .ok_or_else(|| err(format!("missing component \"{name}\"")))?
            .as_array()
            .ok_or_else(|| err(format!("{name} must be an array of [i, j, c] triples")))?;
        let mut seen = BTreeSet::new();
        for (n, entry) in list.iter().enumerate() {
            let at = format!("{name}[{n}]");
            let triple = entry
                .as_array()
                .filter(|a| a.len() == 3)
                .ok_or_else(|| err(format!("{at} must be an array [i, j, c] of three numbers")))?;
            let power = |v: &Value, which: &str| -> Result<u32> {
                match v.as_u64() {
                    Some(p) if p <= 64 => Ok(p as u32),
                    Some(p) => Err(err(format!(
                        "{at}: power {which} = {p} is unreasonably large (max 64)"
                    ))),
                    None => Err(err(format!(
                        "{at}: power {which} = {v} must be a non-negative integer"
                    ))),
                }
            };
            let i = power(&triple[0], "i")?;
            let j = power(&triple[1], "j")?;
            let c = triple[2]
                .as_f64()
                .filter(|c| c.is_finite())
                .ok_or_else(|| {
                    err(format!(
                        "{at}: coefficient {} must be a finite number",
                        triple[2]
                    ))
                })?;
            if !seen.insert((i, j)) {
                return Err(err(format!("{name}: term (i, j) = ({i}, {j}) is repeated")));
            }
            terms[k].push(Term { i, j, c });
        }
    }
    Ok(terms)
}

impl CoefficientModel for Polynomial {
    fn name(&self) -> String {
        self.name.clone()
    }
    /// Eq. (214): $`C_k = \sum c_{ij}\beta^i\theta^j`$.
    fn c_ls<D: Real>(&self, beta: D, theta: D) -> Result<Vector6<D>> {
        let mut out = Vector6::from_element(c::<D>(0.0));
        for (k, ts) in self.terms.iter().enumerate() {
            for t in ts {
                out[k] += beta.powi(t.i as i32) * theta.powi(t.j as i32) * t.c;
            }
        }
        Ok(out)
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
