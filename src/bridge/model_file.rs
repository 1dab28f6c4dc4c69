//! The bridge model file: one JSON document (schema `skewwind-bridge-model`, version 1)
//! holding the geometry of Table 4, the sections and steel of Table 2, the pontoons of
//! Table 3, the supports (Section 4.2.1), the Rayleigh specification (eqs 195–196), the
//! pontoon hydrodynamics and, optionally, a reference modal model to compare against.
//!
//! The Bjørnafjord model of the thesis, `data/bridge/bjornafjord.json`, is compiled in
//! ([`BJORNAFJORD_JSON`]) together with the files it references, so a bare clone runs;
//! `skewwind bridge … --model FILE` loads another. The layout, every field with its unit
//! and source, is documented in `data/bridge/README.md` and the book page
//! `derivations/bridge-model-file.md`.
//!
//! Malformed files are rejected with [`BridgeError::ModelFile`], naming the file and the
//! dotted path of the field (`geometry.span`, `pontoon.mass[3]`, …); unknown keys are
//! rejected too (a misspelt key would otherwise be silently ignored), except free-text
//! keys ending in `_note`.

use std::path::{Path, PathBuf};

use serde_json::{Map, Value};

use super::assembly::{BridgeModel, ModelOptions};
use super::error::BridgeError;
use super::geometry::GeometryParams;
use super::hydro::{PontoonHydro, CALIBRATED_JSON};
use super::properties::{
    BridgeProperties, ColumnProps, GirderProps, PontoonProps, RayleighProps, Steel, SupportProps,
};
use super::reference::{Reference, REFERENCE_FREQUENCIES_CSV, REFERENCE_SHAPES_CSV};

/// The shipped Bjørnafjord model file, embedded at compile time.
pub const BJORNAFJORD_JSON: &str = include_str!("../../data/bridge/bjornafjord.json");

/// The name under which the embedded model reports errors.
pub const BJORNAFJORD_LABEL: &str = "<embedded> data/bridge/bjornafjord.json";

/// The thesis' properties, embedded at compile time: the shipped model file (the former
/// `properties.json` with the geometry, hydrodynamics and reference added; its property
/// objects still deserialise as [`BridgeProperties`]).
pub const PROPERTIES_JSON: &str = BJORNAFJORD_JSON;

impl BridgeProperties {
    /// The thesis' properties (Tables 2–3 and the notes), from the shipped model file.
    pub fn thesis() -> Result<Self, BridgeError> {
        Ok(BridgeModelFile::bjornafjord()?.properties)
    }
}

impl BridgeModel {
    /// The thesis model, from the shipped model file `data/bridge/bjornafjord.json`
    /// (Table 4 geometry, Tables 2–3, calibrated added mass), eliminated supports, zero
    /// axial force.
    pub fn thesis() -> Result<Self, BridgeError> {
        BridgeModelFile::bjornafjord()?.build(ModelOptions::default())
    }
}

/// The `schema` value every model file carries.
pub const SCHEMA: &str = "skewwind-bridge-model";

/// The schema version this build reads.
pub const VERSION: u64 = 1;

/// The files (relative to `data/bridge/`) the embedded model may reference, embedded too.
const EMBEDDED_FILES: &[(&str, &str)] = &[
    ("added_mass_calibrated.json", CALIBRATED_JSON),
    ("reference/mode_frequencies.csv", REFERENCE_FREQUENCIES_CSV),
    ("reference/girder_mode_shapes.csv", REFERENCE_SHAPES_CSV),
];

/// A reference modal model and how to pair it (the optional comparison).
#[derive(Debug, Clone)]
pub struct ModelReference {
    /// Provenance (free text).
    pub source: String,
    /// The reference frequencies and girder translations.
    pub data: Reference,
    /// Clusters of near-equal reference frequencies, paired by subspace MAC (1-based,
    /// inclusive).
    pub clusters: Vec<(usize, usize)>,
}

/// A parsed and validated bridge model file.
#[derive(Debug, Clone)]
pub struct BridgeModelFile {
    /// Where it was read from (a path, or [`BJORNAFJORD_LABEL`]).
    pub file: String,
    /// The model's name.
    pub name: String,
    /// Provenance (free text).
    pub source: String,
    /// Table 4's parameters.
    pub geometry: GeometryParams,
    /// Tables 2–3, supports and Rayleigh specification.
    pub properties: BridgeProperties,
    /// Pontoon added mass and potential damping.
    pub hydro: PontoonHydro,
    /// The reference modal model, if the file gives one.
    pub reference: Option<ModelReference>,
}

/// Where relative file references resolve.
enum Base {
    /// In the embedded files ([`EMBEDDED_FILES`]).
    Embedded,
    /// In this directory.
    Dir(PathBuf),
}

/// One JSON object of the file with its dotted path, for precise errors.
struct Obj<'a> {
    file: &'a str,
    path: String,
    map: &'a Map<String, Value>,
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

fn type_name(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

impl<'a> Obj<'a> {
    fn err(&self, key: &str, reason: impl Into<String>) -> BridgeError {
        BridgeError::ModelFile {
            file: self.file.to_string(),
            field: join(&self.path, key),
            reason: reason.into(),
        }
    }

    fn get(&self, key: &str) -> Result<&'a Value, BridgeError> {
        self.map.get(key).ok_or_else(|| self.err(key, "missing"))
    }

    fn num(&self, key: &str) -> Result<f64, BridgeError> {
        let v = self.get(key)?;
        v.as_f64()
            .ok_or_else(|| self.err(key, format!("expected a number, found {}", type_name(v))))
    }

    fn opt_num(&self, key: &str) -> Result<Option<f64>, BridgeError> {
        match self.map.get(key) {
            None => Ok(None),
            Some(_) => self.num(key).map(Some),
        }
    }

    fn string(&self, key: &str) -> Result<String, BridgeError> {
        let v = self.get(key)?;
        v.as_str()
            .map(str::to_string)
            .ok_or_else(|| self.err(key, format!("expected a string, found {}", type_name(v))))
    }

    fn opt_string(&self, key: &str) -> Result<String, BridgeError> {
        match self.map.get(key) {
            None => Ok(String::new()),
            Some(_) => self.string(key),
        }
    }

    fn arr6(&self, key: &str) -> Result<[f64; 6], BridgeError> {
        let v = self.get(key)?;
        let a = v.as_array().ok_or_else(|| {
            self.err(
                key,
                format!("expected an array of 6 numbers, found {}", type_name(v)),
            )
        })?;
        if a.len() != 6 {
            return Err(self.err(
                key,
                format!(
                    "expected 6 numbers (x, y, z, rx, ry, rz), found {}",
                    a.len()
                ),
            ));
        }
        let mut out = [0.0; 6];
        for (i, x) in a.iter().enumerate() {
            out[i] = x.as_f64().ok_or_else(|| {
                self.err(
                    &format!("{key}[{i}]"),
                    format!("expected a number, found {}", type_name(x)),
                )
            })?;
        }
        Ok(out)
    }

    fn obj(&self, key: &str) -> Result<Obj<'a>, BridgeError> {
        let v = self.get(key)?;
        let map = v
            .as_object()
            .ok_or_else(|| self.err(key, format!("expected an object, found {}", type_name(v))))?;
        Ok(Obj {
            file: self.file,
            path: join(&self.path, key),
            map,
        })
    }

    /// Reject keys outside `allowed` (free-text `*_note` keys are always allowed).
    fn known(&self, allowed: &[&str]) -> Result<(), BridgeError> {
        for k in self.map.keys() {
            if !allowed.contains(&k.as_str()) && !k.ends_with("_note") {
                return Err(self.err(
                    k,
                    format!("unknown field (expected one of: {})", allowed.join(", ")),
                ));
            }
        }
        Ok(())
    }
}

impl Base {
    /// The text of a referenced file and the name its errors use.
    fn read(
        &self,
        field_err: impl Fn(String) -> BridgeError,
        rel: &str,
    ) -> Result<(String, String), BridgeError> {
        match self {
            Base::Embedded => EMBEDDED_FILES
                .iter()
                .find(|(name, _)| *name == rel)
                .map(|(name, text)| (text.to_string(), format!("<embedded> data/bridge/{name}")))
                .ok_or_else(|| field_err(format!("`{rel}` is not one of the embedded files"))),
            Base::Dir(dir) => {
                let p = dir.join(rel);
                let shown = p.display().to_string();
                let text = std::fs::read_to_string(&p)
                    .map_err(|e| field_err(format!("cannot read `{shown}`: {e}")))?;
                Ok((text, shown))
            }
        }
    }
}

impl BridgeModelFile {
    /// The shipped Bjørnafjord model (thesis Ch. 4, calibrated added mass, the author's
    /// reference modes), from the embedded files.
    pub fn bjornafjord() -> Result<Self, BridgeError> {
        Self::parse(BJORNAFJORD_JSON, BJORNAFJORD_LABEL, &Base::Embedded)
    }

    /// Read a model file; its relative file references resolve beside it.
    pub fn from_path(path: &str) -> Result<Self, BridgeError> {
        let text = std::fs::read_to_string(path).map_err(|e| BridgeError::io(path, e))?;
        let dir = Path::new(path)
            .parent()
            .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
        Self::parse(&text, path, &Base::Dir(dir))
    }

    /// Parse a model text whose relative file references resolve in `dir`; `file` names
    /// it in errors.
    pub fn from_str_in(text: &str, file: &str, dir: &Path) -> Result<Self, BridgeError> {
        Self::parse(text, file, &Base::Dir(dir.to_path_buf()))
    }

    fn parse(text: &str, file: &str, base: &Base) -> Result<Self, BridgeError> {
        let root: Value = serde_json::from_str(text).map_err(|source| BridgeError::Json {
            path: file.to_string(),
            source,
        })?;
        let map = root.as_object().ok_or_else(|| BridgeError::ModelFile {
            file: file.to_string(),
            field: "(root)".into(),
            reason: format!("expected an object, found {}", type_name(&root)),
        })?;
        let top = Obj {
            file,
            path: String::new(),
            map,
        };
        let schema = top.string("schema")?;
        if schema != SCHEMA {
            return Err(top.err(
                "schema",
                format!("expected \"{SCHEMA}\", found \"{schema}\""),
            ));
        }
        let version = top.get("version")?;
        if version.as_u64() != Some(VERSION) {
            return Err(top.err(
                "version",
                format!("this build reads version {VERSION}, found {version}"),
            ));
        }
        top.known(&[
            "schema",
            "version",
            "name",
            "source",
            "units",
            "geometry",
            "steel",
            "girder",
            "column",
            "pontoon",
            "supports",
            "rayleigh",
            "hydro",
            "reference",
        ])?;
        let name = top.string("name")?;
        let source = top.opt_string("source")?;
        let geometry = parse_geometry(&top.obj("geometry")?)?;
        let properties = parse_properties(&top, &source)?;
        let hydro = parse_hydro(&top.obj("hydro")?, base)?;
        let reference = match top.map.get("reference") {
            None | Some(Value::Null) => None,
            Some(_) => Some(parse_reference(&top.obj("reference")?, base, &geometry)?),
        };
        Ok(Self {
            file: file.to_string(),
            name,
            source,
            geometry,
            properties,
            hydro,
            reference,
        })
    }

    /// Generate the geometry and assemble $`K`$ and $`M`$ with the file's hydrodynamics
    /// ([`BridgeModel::build`]).
    pub fn build(&self, options: ModelOptions) -> Result<BridgeModel, BridgeError> {
        self.build_with(self.hydro.clone(), options)
    }

    /// As [`Self::build`] with other pontoon hydrodynamics (`--added-mass`, calibration).
    pub fn build_with(
        &self,
        hydro: PontoonHydro,
        options: ModelOptions,
    ) -> Result<BridgeModel, BridgeError> {
        BridgeModel::build(&self.geometry, self.properties.clone(), hydro, options)
    }
}

fn parse_geometry(g: &Obj<'_>) -> Result<GeometryParams, BridgeError> {
    g.known(&[
        "table",
        "arc_length",
        "arc_radius",
        "span",
        "elem_length",
        "bridge_height",
    ])?;
    let p = GeometryParams {
        arc_length: g.num("arc_length")?,
        arc_radius: g.num("arc_radius")?,
        span: g.num("span")?,
        elem_length: g.num("elem_length")?,
        bridge_height: g.num("bridge_height")?,
    };
    p.validate().map_err(|e| BridgeError::ModelFile {
        file: g.file.to_string(),
        field: g.path.clone(),
        reason: e.to_string(),
    })?;
    Ok(p)
}

fn parse_properties(top: &Obj<'_>, source: &str) -> Result<BridgeProperties, BridgeError> {
    let s = top.obj("steel")?;
    s.known(&["table", "youngs_modulus", "shear_modulus"])?;
    let steel = Steel {
        table: s.opt_string("table")?,
        youngs_modulus: s.num("youngs_modulus")?,
        shear_modulus: s.num("shear_modulus")?,
    };
    let g = top.obj("girder")?;
    g.known(&[
        "table",
        "width",
        "height",
        "area",
        "iy",
        "iz",
        "j",
        "mass_per_length",
        "shear_centre_ey",
        "shear_centre_ez",
    ])?;
    let girder = GirderProps {
        table: g.opt_string("table")?,
        width: g.num("width")?,
        height: g.opt_num("height")?,
        area: g.num("area")?,
        iy: g.num("iy")?,
        iz: g.num("iz")?,
        j: g.num("j")?,
        mass_per_length: g.num("mass_per_length")?,
        shear_centre_ey: g.opt_num("shear_centre_ey")?.unwrap_or(0.0),
        shear_centre_ez: g.opt_num("shear_centre_ez")?.unwrap_or(0.0),
    };
    if !(girder.width.is_finite() && girder.width > 0.0) {
        return Err(g.err("width", format!("must be > 0, got {}", girder.width)));
    }
    let c = top.obj("column")?;
    c.known(&[
        "table",
        "diameter",
        "area",
        "iy",
        "iz",
        "j",
        "mass_per_length",
    ])?;
    let column = ColumnProps {
        table: c.opt_string("table")?,
        diameter: c.opt_num("diameter")?,
        area: c.num("area")?,
        iy: c.num("iy")?,
        iz: c.num("iz")?,
        j: c.num("j")?,
        mass_per_length: c.num("mass_per_length")?,
    };
    let p = top.obj("pontoon")?;
    p.known(&["table", "mass", "hydrostatic_stiffness"])?;
    let pontoon = PontoonProps {
        table: p.opt_string("table")?,
        mass: p.arr6("mass")?,
        hydrostatic_stiffness: p.arr6("hydrostatic_stiffness")?,
    };
    let su = top.obj("supports")?;
    su.known(&["section", "spring_stiffness"])?;
    let supports = SupportProps {
        section: su.opt_string("section")?,
        spring_stiffness: su.num("spring_stiffness")?,
    };
    let r = top.obj("rayleigh")?;
    r.known(&["section", "damping_ratio", "period_1", "period_2"])?;
    let rayleigh = RayleighProps {
        section: r.opt_string("section")?,
        damping_ratio: r.num("damping_ratio")?,
        period_1: r.num("period_1")?,
        period_2: r.num("period_2")?,
    };
    for (key, v) in [
        ("damping_ratio", rayleigh.damping_ratio),
        ("period_1", rayleigh.period_1),
        ("period_2", rayleigh.period_2),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(r.err(key, format!("must be > 0, got {v}")));
        }
    }
    if rayleigh.period_1 == rayleigh.period_2 {
        return Err(r.err("period_2", "must differ from period_1 (eq. 196)"));
    }
    let props = BridgeProperties {
        source: source.to_string(),
        steel,
        girder,
        column,
        pontoon,
        supports,
        rayleigh,
    };
    props.validate().map_err(|e| {
        let field = match &e {
            BridgeError::Property { name, .. } => name.clone(),
            _ => "(properties)".into(),
        };
        let reason = match &e {
            BridgeError::Property { reason, .. } => reason.clone(),
            other => other.to_string(),
        };
        BridgeError::ModelFile {
            file: top.file.to_string(),
            field,
            reason,
        }
    })?;
    Ok(props)
}

fn parse_hydro(h: &Obj<'_>, base: &Base) -> Result<PontoonHydro, BridgeError> {
    let hydro = if h.map.contains_key("file") {
        h.known(&["file"])?;
        let rel = h.string("file")?;
        let (text, shown) = base.read(|r| h.err("file", r), &rel)?;
        PontoonHydro::from_json_str(&text, &shown).map_err(|e| h.err("file", e.to_string()))?
    } else {
        h.known(&["added_mass", "potential_damping", "provenance"])?;
        PontoonHydro {
            added_mass: h.arr6("added_mass")?,
            potential_damping: match h.map.get("potential_damping") {
                None => [0.0; 6],
                Some(_) => h.arr6("potential_damping")?,
            },
            provenance: h.map.get("provenance").cloned().unwrap_or(Value::Null),
        }
    };
    hydro
        .validate()
        .map_err(|e| h.err("added_mass", e.to_string()))?;
    Ok(hydro)
}

fn parse_reference(
    r: &Obj<'_>,
    base: &Base,
    geometry: &GeometryParams,
) -> Result<ModelReference, BridgeError> {
    r.known(&["source", "frequencies_csv", "shapes_csv", "clusters"])?;
    let frel = r.string("frequencies_csv")?;
    let srel = r.string("shapes_csv")?;
    let (ftext, fshown) = base.read(|e| r.err("frequencies_csv", e), &frel)?;
    let (stext, sshown) = base.read(|e| r.err("shapes_csv", e), &srel)?;
    let data = Reference::parse_named(&ftext, &fshown, &stext, &sshown)
        .map_err(|e| r.err("frequencies_csv/shapes_csv", e.to_string()))?;
    if data.frequencies.is_empty() {
        return Err(r.err("frequencies_csv", "no reference modes"));
    }
    // the model's girder node count (geometry already validated)
    let n_nodes = (geometry.arc_length / geometry.elem_length).round() as usize + 1;
    if data.n_nodes != n_nodes {
        return Err(r.err(
            "shapes_csv",
            format!(
                "the shapes have {} girder nodes, the geometry {n_nodes}",
                data.n_nodes
            ),
        ));
    }
    let mut clusters = Vec::new();
    if let Some(v) = r.map.get("clusters") {
        let a = v.as_array().ok_or_else(|| {
            r.err(
                "clusters",
                format!(
                    "expected an array of [first, last] pairs, found {}",
                    type_name(v)
                ),
            )
        })?;
        for (i, c) in a.iter().enumerate() {
            let pair = c
                .as_array()
                .filter(|p| p.len() == 2)
                .and_then(|p| Some((p[0].as_u64()? as usize, p[1].as_u64()? as usize)));
            match pair {
                Some((a, b)) if a >= 1 && b > a && b <= data.frequencies.len() => {
                    clusters.push((a, b))
                }
                _ => {
                    return Err(r.err(
                        &format!("clusters[{i}]"),
                        format!(
                            "expected [first, last] with 1 <= first < last <= {} (1-based reference modes)",
                            data.frequencies.len()
                        ),
                    ))
                }
            }
        }
    }
    Ok(ModelReference {
        source: r.opt_string("source")?,
        data,
        clusters,
    })
}
