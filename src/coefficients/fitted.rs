//! The fitted coefficient models and their files (coefficient-file schema versions 2 and 3).
//!
//! A [`FittedModel`] is one of the thesis' three skew-wind approaches, each optionally
//! extended from β ∈ [0°, 90°] to ]−180°, 180°] by eq. (213) ([`super::symmetry`]):
//!
//! * **bivariate** (3D approach, eq. 209): six eq. (214) polynomials $`P_k(\beta^*,\theta)`$,
//!   free or constrained by Table 20;
//! * **2d** (eq. 211): $`C_k = P_k(\theta_{yz})\,U_{yz}^2/U^2`$ for k = y, z, rx, 0 otherwise,
//!   with $`P_k`$ a univariate fit at β = 0 — singular at β = ±90°, θ ≠ 0 (an error);
//! * **cosine** (eq. 212): $`C_k = P_k(\theta)\cos^2\beta`$ for k = y, z, rx, 0 otherwise.
//!
//! # File schema, version 2
//! ```json
//! {"version": 2, "system": "Ls", "model": "bivariate" | "2d" | "cosine",
//!  "symmetry": "eq213" | "none",
//!  "components": {"Cx": [[i, j, c], ...], ..., "Crz": [...]},   // bivariate only
//!  "curves": {"Cy": [[j, c], ...], "Cz": [...], "Crx": [...]},   // 2d and cosine only
//!  "fit": {...}}                                                 // optional provenance
//! ```
//! `components` are $`c_{ij}`$ of $`\beta^{*i}\theta^j`$, `curves` are $`c_j`$ of $`\theta^j`$
//! (2d: of $`\theta_{yz}^j`$), angles in radians. `fit` (data, method, constraints,
//! degrees, R²) is carried along but never read. Unknown keys, a missing or extra
//! block, and every malformation of the version-1 schema are errors. Files without
//! `version` (or with `"version": 1`) are version 1 ([`crate::coefficients::Polynomial`]).
//!
//! # File schema, version 3
//! Version 2 plus two required keys: `"name"` (the model's name, a non-empty string) and
//! `"domain"` (its data domain, [`super::domain::Domain::to_json`]:
//! `{"variables": [...], "hull": [[...], ...], "margin": [...], "rule": "..."}`). A model
//! read from a version-2 file has no domain; `skewwind fit` writes version 3.

use super::domain::{Chart, Domain};
use super::polynomial::eq214;
use super::term::Term;
use super::{schema, symmetry, CoefficientModel, COMPONENTS};
use crate::error::{Error, Result};
use crate::frames::normal_plane;
use crate::scalar::{c, Real};
use nalgebra::Vector6;
use serde_json::{json, Value};
use std::f64::consts::FRAC_PI_2;

/// The components the 2D and cosine-rule approaches carry (eqs 207–208, 211–212).
pub const TWO_D_COMPONENTS: [usize; 3] = [1, 2, 3];

/// Which skew-wind approach a model is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Approach {
    /// Six bivariate polynomials (3D approach).
    Bivariate,
    /// Eq. (211): univariate at β = 0, mapped by the 2D approach.
    #[value(name = "2d")]
    TwoD,
    /// Eq. (212): univariate at β = 0, mapped by the cosine rule.
    Cosine,
}

impl Approach {
    /// The schema's name.
    pub fn key(&self) -> &'static str {
        match self {
            Approach::Bivariate => "bivariate",
            Approach::TwoD => "2d",
            Approach::Cosine => "cosine",
        }
    }
}

/// Whether eq. (213) extends the model beyond β ∈ [0°, 90°].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Symmetry {
    /// Evaluate the polynomials as they are at any β.
    None,
    /// Eq. (213) with the xz symmetry plane.
    Eq213,
}

/// A fitted model (see the module doc).
#[derive(Clone, Debug, PartialEq)]
pub struct FittedModel {
    name: String,
    approach: Approach,
    symmetry: Symmetry,
    /// Bivariate: $`c_{ij}`$ per component. 2D / cosine: the curves as terms with i = 0 for
    /// y, z, rx (the other components empty).
    terms: [Vec<Term>; 6],
    fit: Option<Value>,
    domain: Option<Domain>,
}

/// The keys of a version-2 file.
const KEYS_V2: [&str; 7] = [
    "version",
    "system",
    "model",
    "symmetry",
    "components",
    "curves",
    "fit",
];
/// The keys of a version-3 file.
const KEYS_V3: [&str; 9] = [
    "version",
    "name",
    "system",
    "model",
    "symmetry",
    "components",
    "curves",
    "domain",
    "fit",
];

/// |β* − 90°| below which the 2D model is at its singular line.
const AT_90: f64 = 1e-12;

impl FittedModel {
    /// A model from its parts.
    pub fn new(
        name: impl Into<String>,
        approach: Approach,
        symmetry: Symmetry,
        terms: [Vec<Term>; 6],
        fit: Option<Value>,
    ) -> Result<Self> {
        let name = name.into();
        let merr = |message: String| Error::Model {
            model: name.clone(),
            message,
        };
        for (k, ts) in terms.iter().enumerate() {
            if approach != Approach::Bivariate {
                if !TWO_D_COMPONENTS.contains(&k) && !ts.is_empty() {
                    return Err(merr(format!(
                        "{} has no curve in the {} approach",
                        COMPONENTS[k],
                        approach.key()
                    )));
                }
                if ts.iter().any(|t| t.i != 0) {
                    return Err(merr(format!(
                        "{}: a {} curve is univariate in θ",
                        COMPONENTS[k],
                        approach.key()
                    )));
                }
            }
        }
        schema::validate_terms(&terms).map_err(merr)?;
        Ok(Self {
            name,
            approach,
            symmetry,
            terms,
            fit,
            domain: None,
        })
    }

    /// With a data domain ([`super::domain`]). Its chart must be the approach's:
    /// (β_rx=0, θ_yz) for a bivariate model, θ_yz for the 2D approach, θ for the cosine rule.
    pub fn with_domain(mut self, domain: Domain) -> Result<Self> {
        if domain.chart() != Chart::of(self.approach) {
            return Err(Error::Model {
                model: self.name,
                message: format!(
                    "a {} model's data domain is in ({}), not ({})",
                    self.approach.key(),
                    Chart::of(self.approach).variables().join(", "),
                    domain.chart().variables().join(", ")
                ),
            });
        }
        self.domain = Some(domain);
        Ok(self)
    }

    /// The approach.
    pub fn approach(&self) -> Approach {
        self.approach
    }
    /// The symmetry extension.
    pub fn symmetry(&self) -> Symmetry {
        self.symmetry
    }
    /// The terms of component `k` (curves: i = 0).
    pub fn terms(&self, k: usize) -> &[Term] {
        &self.terms[k]
    }
    /// The provenance block, if any.
    pub fn fit_info(&self) -> Option<&Value> {
        self.fit.as_ref()
    }
    /// Rename (e.g. to the built-in name).
    pub fn with_name(mut self, name: impl Into<String>) -> Self {
        self.name = name.into();
        self
    }

    /// The model before eq. (213): β is β* here.
    fn base<D: Real>(&self, beta: D, theta: D) -> Result<Vector6<D>> {
        let mut out = Vector6::from_element(c::<D>(0.0));
        match self.approach {
            Approach::Bivariate => {
                for (k, ts) in self.terms.iter().enumerate() {
                    out[k] = eq214(ts, beta, theta);
                }
            }
            Approach::TwoD => {
                let cb = beta.cos().re().abs();
                let at_90 = (beta.re().abs() - FRAC_PI_2).abs() <= AT_90 || cb == 0.0;
                if at_90 {
                    if theta.re().abs() > AT_90 {
                        return Err(Error::Model {
                            model: self.name.clone(),
                            message: format!(
                                "the 2D approach (eq. 211) is singular at β = ±90° with θ ≠ 0 \
                                 (here θ = {:.6}°): the yz projection of the wind is vertical, \
                                 θ_yz jumps to ±90°, ∂θ_yz/∂β does not exist and the symmetry \
                                 extension makes Cy and Crx discontinuous (thesis Sec. 5.5.2); \
                                 evaluate at β ≠ ±90° or use another model",
                                theta.re().to_degrees()
                            ),
                        });
                    }
                    // β = ±90°, θ = 0: U_yz = 0; |C| ≤ max|P|·U_yz²/U² = O(r²), so the
                    // value and both derivatives are 0.
                    return Ok(out);
                }
                let ty = normal_plane::theta_yz(beta, theta);
                let q = normal_plane::u_yz_sq_ratio(beta, theta);
                for k in TWO_D_COMPONENTS {
                    out[k] = eq214(&self.terms[k], c::<D>(1.0), ty) * q;
                }
            }
            Approach::Cosine => {
                let cb = beta.cos();
                for k in TWO_D_COMPONENTS {
                    out[k] = eq214(&self.terms[k], c::<D>(1.0), theta) * cb * cb;
                }
            }
        }
        Ok(out)
    }

    /// Parse a coefficient file of schema version 2 or 3; `origin` names it in errors and
    /// is the model name of a version-2 file (version 3 names its model itself).
    pub fn from_json_str(text: &str, origin: &str) -> Result<Self> {
        let err = |message: String| schema::file_err(origin, message);
        let obj = schema::parse_root(text, origin)?;
        let version = schema::version(&obj, origin)?;
        match version {
            2 => schema::check_keys(&obj, origin, version, &KEYS_V2)?,
            3 => schema::check_keys(&obj, origin, version, &KEYS_V3)?,
            _ => {
                return Err(err(format!(
                    "\"version\" must be 2 or 3 here (found {})",
                    obj.get("version")
                        .map_or("nothing".into(), |v| v.to_string())
                )))
            }
        }
        schema::check_system(&obj, origin)?;
        let approach = match obj.get("model").and_then(Value::as_str) {
            Some("bivariate") => Approach::Bivariate,
            Some("2d") => Approach::TwoD,
            Some("cosine") => Approach::Cosine,
            _ => {
                return Err(err(
                    "\"model\" must be \"bivariate\", \"2d\" or \"cosine\"".into()
                ))
            }
        };
        let symmetry = match obj.get("symmetry").and_then(Value::as_str) {
            Some("eq213") => Symmetry::Eq213,
            Some("none") => Symmetry::None,
            _ => return Err(err("\"symmetry\" must be \"eq213\" or \"none\"".into())),
        };
        let fit = match obj.get("fit") {
            None => None,
            Some(v @ Value::Object(_)) => Some(v.clone()),
            Some(_) => return Err(err("\"fit\" must be an object".into())),
        };
        let terms = match approach {
            Approach::Bivariate => {
                if obj.contains_key("curves") {
                    return Err(err(
                        "\"curves\" belongs to the 2d and cosine models, not bivariate".into(),
                    ));
                }
                schema::parse_terms(schema::required(&obj, origin, "components")?, origin)?
            }
            Approach::TwoD | Approach::Cosine => {
                if obj.contains_key("components") {
                    return Err(err(format!(
                        "\"components\" belongs to bivariate models; a {} model has \"curves\"",
                        approach.key()
                    )));
                }
                schema::parse_curves(
                    schema::required(&obj, origin, "curves")?,
                    origin,
                    &TWO_D_COMPONENTS,
                )?
            }
        };
        if version == 2 {
            return Self::new(origin, approach, symmetry, terms, fit);
        }
        let name = match schema::required(&obj, origin, "name")? {
            Value::String(s) if !s.trim().is_empty() => s.clone(),
            _ => return Err(err("\"name\" must be a non-empty string".into())),
        };
        let domain = Domain::from_json(schema::required(&obj, origin, "domain")?, origin)?;
        Self::new(name, approach, symmetry, terms, fit)?
            .with_domain(domain)
            .map_err(|e| err(e.to_string()))
    }

    /// The model as a coefficient file: version 3 when it has a data domain, else 2.
    pub fn to_json(&self) -> Value {
        let mut root = serde_json::Map::new();
        root.insert(
            "version".into(),
            json!(if self.domain.is_some() { 3 } else { 2 }),
        );
        if self.domain.is_some() {
            root.insert("name".into(), json!(self.name));
        }
        root.insert("system".into(), json!("Ls"));
        root.insert("model".into(), json!(self.approach.key()));
        root.insert(
            "symmetry".into(),
            json!(match self.symmetry {
                Symmetry::Eq213 => "eq213",
                Symmetry::None => "none",
            }),
        );
        match self.approach {
            Approach::Bivariate => {
                root.insert("components".into(), schema::terms_json(&self.terms));
            }
            _ => {
                root.insert(
                    "curves".into(),
                    schema::curves_json(&self.terms, &TWO_D_COMPONENTS),
                );
            }
        }
        if let Some(d) = &self.domain {
            root.insert("domain".into(), d.to_json());
        }
        if let Some(f) = &self.fit {
            root.insert("fit".into(), f.clone());
        }
        Value::Object(root)
    }

    /// The file text: pretty JSON with each term (an array of numbers) on one line.
    pub fn to_file_text(&self) -> String {
        let mut out = String::new();
        pretty(&self.to_json(), 0, &mut out);
        out.push('\n');
        out
    }
}

/// Pretty-print JSON, keeping arrays of scalars on one line.
fn pretty(v: &Value, indent: usize, out: &mut String) {
    let pad = |n: usize| "  ".repeat(n);
    match v {
        Value::Object(m) if !m.is_empty() => {
            out.push_str("{\n");
            for (n, (k, x)) in m.iter().enumerate() {
                out.push_str(&pad(indent + 1));
                out.push_str(&Value::String(k.clone()).to_string());
                out.push_str(": ");
                pretty(x, indent + 1, out);
                out.push_str(if n + 1 < m.len() { ",\n" } else { "\n" });
            }
            out.push_str(&pad(indent));
            out.push('}');
        }
        Value::Array(a) if a.iter().any(|x| x.is_array() || x.is_object()) => {
            out.push_str("[\n");
            for (n, x) in a.iter().enumerate() {
                out.push_str(&pad(indent + 1));
                pretty(x, indent + 1, out);
                out.push_str(if n + 1 < a.len() { ",\n" } else { "\n" });
            }
            out.push_str(&pad(indent));
            out.push(']');
        }
        _ => out.push_str(&v.to_string()),
    }
}

impl CoefficientModel for FittedModel {
    fn name(&self) -> String {
        self.name.clone()
    }
    fn approach(&self) -> Approach {
        self.approach
    }
    fn domain(&self) -> Option<&Domain> {
        self.domain.as_ref()
    }
    /// Inside the data domain or one of its eq. (213) images when the model has that
    /// extension.
    fn in_domain(&self, beta: f64, theta: f64) -> Option<bool> {
        self.domain
            .as_ref()
            .map(|d| d.contains(beta, theta, self.symmetry == Symmetry::Eq213))
    }
    /// Eq. (213) around the approach's base model (module doc).
    fn c_ls<D: Real>(&self, beta: D, theta: D) -> Result<Vector6<D>> {
        let (bs, t) = match self.symmetry {
            Symmetry::Eq213 => symmetry::reduce(beta)?,
            Symmetry::None => (beta, [1.0; 6]),
        };
        let base = self.base(bs, theta)?;
        Ok(Vector6::from_fn(|k, _| base[k] * t[k]))
    }
}
