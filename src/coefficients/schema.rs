//! Coefficient-file validation shared by every schema version: one home for what the
//! versions have in common, so a malformation gives the same error whatever the version.
//!
//! * [`parse_root`] — the text is JSON and its top level an object;
//! * [`version`] — the schema version: 1 without a `version` key, else 1 ‥ [`LATEST`];
//! * [`check_keys`] — every key is one the version allows (so an older file never
//!   silently drops a newer key, and a newer file is refused by an older parser);
//! * [`check_system`] — `"system": "Ls"`;
//! * [`parse_terms`] — a `"components"` block of `[i, j, c]` triples (versions 1–3);
//! * [`parse_curves`] — a `"curves"` block of `[j, c]` pairs (versions 2–3);
//! * [`validate_terms`] — finite coefficients, no repeated power: what every model's
//!   constructor checks, whether it was read from a file or built in code.
//!
//! The versions themselves: 1 is [`super::Polynomial`]'s, 2 and 3 are
//! [`super::fitted::FittedModel`]'s (3 adds the model's `name` and its data `domain`,
//! [`super::domain`]).

use super::term::Term;
use super::COMPONENTS;
use crate::error::{Error, Result};
use serde_json::{Map, Value};
use std::collections::BTreeSet;

/// The newest schema version.
pub const LATEST: u32 = 3;

/// Largest power accepted in a file.
pub const MAX_POWER: u64 = 64;

/// A coefficient-file error naming the file.
pub fn file_err(origin: &str, message: impl Into<String>) -> Error {
    Error::CoefficientFile {
        path: origin.to_string(),
        message: message.into(),
    }
}

/// Parse the text; the top level must be an object.
pub fn parse_root(text: &str, origin: &str) -> Result<Map<String, Value>> {
    let root: Value =
        serde_json::from_str(text).map_err(|e| file_err(origin, format!("not valid JSON: {e}")))?;
    match root {
        Value::Object(m) => Ok(m),
        _ => Err(file_err(origin, "the top level must be a JSON object")),
    }
}

/// The schema version of a parsed file: 1 without a `version` key, else its value,
/// which must be an integer in 1 ‥ [`LATEST`].
pub fn version(root: &Map<String, Value>, origin: &str) -> Result<u32> {
    match root.get("version") {
        None => Ok(1),
        Some(v) => match v.as_u64() {
            Some(n) if (1..=u64::from(LATEST)).contains(&n) => Ok(n as u32),
            _ => Err(file_err(
                origin,
                format!("\"version\" {v} is not supported (1 to {LATEST})"),
            )),
        },
    }
}

/// Every key of `root` must be in `allowed` (the keys of `version`).
pub fn check_keys(
    root: &Map<String, Value>,
    origin: &str,
    version: u32,
    allowed: &[&str],
) -> Result<()> {
    match root.keys().find(|k| !allowed.contains(&k.as_str())) {
        Some(key) => Err(file_err(
            origin,
            format!(
                "unknown key \"{key}\" (version {version} has {})",
                allowed.join(", ")
            ),
        )),
        None => Ok(()),
    }
}

/// `"system"` must be present and the string `"Ls"`.
pub fn check_system(root: &Map<String, Value>, origin: &str) -> Result<()> {
    match root.get("system") {
        Some(Value::String(s)) if s == "Ls" => Ok(()),
        Some(Value::String(s)) => Err(file_err(
            origin,
            format!("system \"{s}\" is not supported: only \"Ls\" (local structural) is"),
        )),
        Some(_) => Err(file_err(origin, "\"system\" must be the string \"Ls\"")),
        None => Err(file_err(origin, "missing key \"system\"")),
    }
}

/// The value of `key`, which must be present.
pub fn required<'a>(root: &'a Map<String, Value>, origin: &str, key: &str) -> Result<&'a Value> {
    root.get(key)
        .ok_or_else(|| file_err(origin, format!("missing key \"{key}\"")))
}

/// A power `v` at `at`, an integer in 0 ‥ [`MAX_POWER`].
fn power(v: &Value, origin: &str, at: &str, which: &str) -> Result<u32> {
    match v.as_u64() {
        Some(p) if p <= MAX_POWER => Ok(p as u32),
        Some(p) => Err(file_err(
            origin,
            format!("{at}: power {which} = {p} is unreasonably large (max {MAX_POWER})"),
        )),
        None => Err(file_err(
            origin,
            format!("{at}: power {which} = {v} must be a non-negative integer"),
        )),
    }
}

/// A coefficient `v` at `at`, a finite number.
fn coefficient(v: &Value, origin: &str, at: &str) -> Result<f64> {
    v.as_f64().filter(|c| c.is_finite()).ok_or_else(|| {
        file_err(
            origin,
            format!("{at}: coefficient {v} must be a finite number"),
        )
    })
}

/// The entries of `block`, an object whose keys must all be in `names` and must include
/// each of them: `(index in COMPONENTS, array)` for every name.
fn named_arrays<'a>(
    block: &'a Value,
    origin: &str,
    what: &str,
    names: &[usize],
    shape: &str,
) -> Result<Vec<(usize, &'a Vec<Value>)>> {
    let obj = block
        .as_object()
        .ok_or_else(|| file_err(origin, format!("\"{what}\" must be an object")))?;
    let allowed: Vec<&str> = names.iter().map(|&k| COMPONENTS[k]).collect();
    if let Some(key) = obj.keys().find(|k| !allowed.contains(&k.as_str())) {
        let kind = if what == "curves" {
            "curve"
        } else {
            "component"
        };
        return Err(file_err(
            origin,
            format!("unknown {kind} \"{key}\" (expected {})", allowed.join(", ")),
        ));
    }
    names
        .iter()
        .map(|&k| {
            let name = COMPONENTS[k];
            let kind = if what == "curves" {
                "curve"
            } else {
                "component"
            };
            let list = obj
                .get(name)
                .ok_or_else(|| file_err(origin, format!("missing {kind} \"{name}\"")))?
                .as_array()
                .ok_or_else(|| file_err(origin, format!("{name} must be an array of {shape}")))?;
            Ok((k, list))
        })
        .collect()
}

/// A `"components"` block, `{"Cx": [[i, j, c], ...], ...}` with all six components.
pub fn parse_terms(comps: &Value, origin: &str) -> Result<[Vec<Term>; 6]> {
    let mut terms: [Vec<Term>; 6] = Default::default();
    let all: Vec<usize> = (0..6).collect();
    for (k, list) in named_arrays(comps, origin, "components", &all, "[i, j, c] triples")? {
        let name = COMPONENTS[k];
        for (n, entry) in list.iter().enumerate() {
            let at = format!("{name}[{n}]");
            let triple = entry.as_array().filter(|a| a.len() == 3).ok_or_else(|| {
                file_err(
                    origin,
                    format!("{at} must be an array [i, j, c] of three numbers"),
                )
            })?;
            terms[k].push(Term {
                i: power(&triple[0], origin, &at, "i")?,
                j: power(&triple[1], origin, &at, "j")?,
                c: coefficient(&triple[2], origin, &at)?,
            });
        }
    }
    validate_terms(&terms).map_err(|m| file_err(origin, m))?;
    Ok(terms)
}

/// A `"curves"` block, `{"Cy": [[j, c], ...], ...}` with exactly the components `names`
/// (as terms with i = 0; the others empty).
pub fn parse_curves(curves: &Value, origin: &str, names: &[usize]) -> Result<[Vec<Term>; 6]> {
    let mut terms: [Vec<Term>; 6] = Default::default();
    for (k, list) in named_arrays(curves, origin, "curves", names, "[j, c] pairs")? {
        let name = COMPONENTS[k];
        for (n, entry) in list.iter().enumerate() {
            let at = format!("curves.{name}[{n}]");
            let pair = entry.as_array().filter(|a| a.len() == 2).ok_or_else(|| {
                file_err(
                    origin,
                    format!("{at} must be an array [j, c] of two numbers"),
                )
            })?;
            terms[k].push(Term {
                i: 0,
                j: power(&pair[0], origin, &at, "j")?,
                c: coefficient(&pair[1], origin, &at)?,
            });
        }
    }
    validate_terms(&terms).map_err(|m| file_err(origin, m))?;
    Ok(terms)
}

/// A `"components"` block ([`parse_terms`]'s inverse).
pub fn terms_json(terms: &[Vec<Term>; 6]) -> Value {
    let block: Map<String, Value> = COMPONENTS
        .iter()
        .zip(terms)
        .map(|(name, ts)| {
            let list = ts
                .iter()
                .map(|t| serde_json::json!([t.i, t.j, t.c]))
                .collect();
            (name.to_string(), Value::Array(list))
        })
        .collect();
    Value::Object(block)
}

/// A `"curves"` block of the components `names` ([`parse_curves`]'s inverse).
pub fn curves_json(terms: &[Vec<Term>; 6], names: &[usize]) -> Value {
    let block: Map<String, Value> = names
        .iter()
        .map(|&k| {
            let list = terms[k]
                .iter()
                .map(|t| serde_json::json!([t.j, t.c]))
                .collect();
            (COMPONENTS[k].to_string(), Value::Array(list))
        })
        .collect();
    Value::Object(block)
}

/// Every coefficient finite and no (i, j) twice in a component; the message names the
/// component and the term.
pub fn validate_terms(terms: &[Vec<Term>; 6]) -> std::result::Result<(), String> {
    for (k, ts) in terms.iter().enumerate() {
        let mut seen = BTreeSet::new();
        for t in ts {
            if !t.c.is_finite() {
                return Err(format!(
                    "{}: coefficient of β^{}θ^{} is not finite",
                    COMPONENTS[k], t.i, t.j
                ));
            }
            if !seen.insert((t.i, t.j)) {
                return Err(format!(
                    "{}: term (i, j) = ({}, {}) is repeated",
                    COMPONENTS[k], t.i, t.j
                ));
            }
        }
    }
    Ok(())
}
