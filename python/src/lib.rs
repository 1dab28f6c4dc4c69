//! The native module `skewwind._skewwind`: a thin layer over the skewwind library.
//!
//! Every value comes from the library's own functions — [`skewwind::record::grid`] for
//! `matrices` (so the Python records are bit-identical to the CLI's), `windtunnel::model::fit`,
//! `audit::run_all` + `audit::report::json`, `bridge::cli::modes_table`. Records are
//! converted generically through `serde_json::Value`, so keys the library adds later flow
//! through without a change here. The pure-Python package `skewwind` (in `python/skewwind/`)
//! holds the exception hierarchy and turns the stacked columns into numpy arrays; a library
//! error is raised as the class of `skewwind._errors` that [`error_kind`] names.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList, PyTuple};
use serde_json::Value;
use skewwind::error::BridgeError;
use skewwind::record::Point;
use skewwind::Error;
use std::collections::BTreeMap;
use std::sync::Arc;

/// The name of the `skewwind._errors` class a library error is raised as.
fn error_kind(e: &Error) -> &'static str {
    match e {
        Error::NonFinite { .. }
        | Error::ThetaOutOfRange { .. }
        | Error::BetaOutOfRange { .. }
        | Error::NonPositiveSpeed(_)
        | Error::NonPositive { .. }
        | Error::VerticalWind
        | Error::ZeroWind
        | Error::Invalid(_) => "InputError",
        Error::UnknownFormulation { .. } => "UnknownFormulationError",
        Error::OutsideDomain { .. } | Error::ZhuYawOutOfRange { .. } => "OutsideDomainError",
        Error::Extrapolated { .. } => "ExtrapolationError",
        Error::CoefficientFile { .. } | Error::Model { .. } => "ModelError",
        Error::DataFile { .. } => "DataFileError",
        Error::Fit { .. } => "FitError",
        Error::Bridge(b) => match b {
            BridgeError::Geometry(_)
            | BridgeError::Property { .. }
            | BridgeError::Argument(_)
            | BridgeError::TooManyModes { .. }
            | BridgeError::Json { .. }
            | BridgeError::Csv { .. } => "BridgeInputError",
            BridgeError::Io { .. } => "IoError",
            _ => "BridgeError",
        },
        Error::Io { .. } => "IoError",
    }
}

/// A Python exception of class `kind` of `skewwind._errors` with `message`.
fn py_error(kind: &str, message: String) -> PyErr {
    Python::attach(|py| {
        match py
            .import("skewwind._errors")
            .and_then(|m| m.getattr(kind))
            .and_then(|cls| cls.call1((message.clone(),)))
        {
            Ok(exc) => PyErr::from_value(exc),
            Err(e) => e,
        }
    })
}

fn to_py(e: Error) -> PyErr {
    py_error(error_kind(&e), e.to_string())
}

fn bridge_to_py(e: BridgeError) -> PyErr {
    to_py(Error::Bridge(e))
}

fn json_to_py(py: Python<'_>, v: &Value) -> PyResult<Py<PyAny>> {
    Ok(pythonize::pythonize(py, v)
        .map_err(|e| PyValueError::new_err(e.to_string()))?
        .unbind())
}

/// A coefficient model (what `skewwind.load_model` and `skewwind.fit` return).
#[pyclass(module = "skewwind._skewwind", name = "Model", frozen)]
struct PyModel {
    inner: Arc<dyn skewwind::coefficients::DynModel>,
    /// The coefficient-file text of a fitted model (`skewwind fit --out`).
    file_text: Option<String>,
}

#[pymethods]
impl PyModel {
    /// The model's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.model_name()
    }

    /// The coefficient-file text (version 3) of a fitted model, else `None`.
    #[getter]
    fn file_text(&self) -> Option<String> {
        self.file_text.clone()
    }

    fn __repr__(&self) -> String {
        format!("skewwind.Model({:?})", self.inner.model_name())
    }
}

/// `skewwind.load_model(name_or_path)`: a shipped model by name or a coefficient file.
#[pyfunction]
fn load_model(name_or_path: &str) -> PyResult<PyModel> {
    Ok(PyModel {
        inner: skewwind::coefficients::load(name_or_path).map_err(to_py)?,
        file_text: None,
    })
}

/// The formulations: one dict per formulation of `formulation::ALL`, from its `info()`.
#[pyfunction]
fn formulations(py: Python<'_>) -> PyResult<Py<PyAny>> {
    use skewwind::formulation::{self, ActiveInputs, SelfExcited};
    let list: Vec<Value> = formulation::ALL
        .iter()
        .map(|f| {
            let i = f.info();
            serde_json::json!({
                "id": i.id,
                "variant_of": i.variant_of,
                "title": i.title,
                "source": i.source,
                "citation": i.citation,
                "native_system": i.native_system,
                "reference": i.reference,
                "domain": i.domain,
                "coefficients": i.coefficients.describe(),
                "self_excited": match i.self_excited {
                    SelfExcited::Modelled => Value::Null,
                    SelfExcited::Neglected(why) => Value::from(why),
                },
                "models_self_excited": matches!(i.self_excited, SelfExcited::Modelled),
                "active_inputs": match i.inputs {
                    ActiveInputs::QuasiStatic => "quasi-static",
                    ActiveInputs::All => "all",
                },
                "equations": {
                    "force": i.equations.force,
                    "turbulence": i.equations.turbulence,
                    "A_b_Gw_closed_form": i.equations.a_b,
                    "A_delta_Gw_closed_form": i.equations.a_delta,
                    "A_deltadot_Gw_closed_form": i.equations.a_deltadot,
                    "flutter_derivatives": i.equations.flutter,
                },
            })
        })
        .collect();
    json_to_py(py, &Value::from(list))
}

/// The library defaults `(rho, B, H, formulation)` of the CLI.
#[pyfunction]
fn defaults() -> (f64, f64, f64, &'static str) {
    (
        skewwind::setting::DEFAULT_RHO,
        skewwind::setting::DEFAULT_B,
        skewwind::setting::DEFAULT_H,
        skewwind::formulation::DEFAULT_ID,
    )
}

/// A column of stacked records (see [`stack`]).
enum Column {
    /// Numbers (a JSON `null` inside, or a failed point, is NaN), `shape` per point.
    Num { shape: Vec<usize>, data: Vec<f64> },
    /// Booleans (a failed point or a `null` is false).
    Bool(Vec<bool>),
    /// An object with the same keys at every point: column by column.
    Map(BTreeMap<String, Column>),
    /// The same value at every point.
    Const(Value),
    /// A value per point (`None` at a failed point).
    PerPoint(Vec<Option<Value>>),
    /// `null` at every point.
    Null,
}

/// The shape of a JSON number tree (numbers, `null`s and nested arrays of equal length),
/// `None` if `v` is not one. A `null` has no shape of its own (`Some(None)`).
fn numeric_shape(v: &Value) -> Option<Option<Vec<usize>>> {
    match v {
        Value::Number(_) => Some(Some(Vec::new())),
        Value::Null => Some(None),
        Value::Array(items) => {
            let mut inner: Option<Vec<usize>> = None;
            for it in items {
                match numeric_shape(it)? {
                    None => {}
                    Some(s) => match &inner {
                        None => inner = Some(s),
                        Some(t) if *t == s => {}
                        Some(_) => return None,
                    },
                }
            }
            let inner = inner?;
            let mut shape = vec![items.len()];
            shape.extend(inner);
            Some(Some(shape))
        }
        _ => None,
    }
}

fn push_numbers(v: Option<&Value>, n: usize, out: &mut Vec<f64>) {
    match v {
        Some(Value::Number(x)) => out.push(x.as_f64().unwrap_or(f64::NAN)),
        Some(Value::Array(items)) => {
            let each = n / items.len().max(1);
            for it in items {
                push_numbers(Some(it), each, out);
            }
        }
        _ => out.extend(std::iter::repeat_n(f64::NAN, n)),
    }
}

/// Stack the values of one key over the points (`None`: a failed point).
fn stack(values: &[Option<&Value>], per_point: &[String], key: &str) -> Column {
    let present: Vec<&Value> = values.iter().flatten().copied().collect();
    if per_point.iter().any(|k| k == key) {
        return Column::PerPoint(values.iter().map(|v| v.cloned()).collect());
    }
    if present.iter().all(|v| v.is_null()) {
        return Column::Null;
    }
    let shapes: Option<Vec<Option<Vec<usize>>>> =
        present.iter().map(|v| numeric_shape(v)).collect();
    if let Some(shapes) = shapes {
        let known: Vec<&Vec<usize>> = shapes.iter().flatten().collect();
        if let Some(first) = known.first() {
            if known.iter().all(|s| s == first) {
                let shape = (*first).clone();
                let n: usize = shape.iter().product();
                let mut data = Vec::with_capacity(n * values.len());
                for v in values {
                    push_numbers(*v, n, &mut data);
                }
                return Column::Num { shape, data };
            }
        }
    }
    if present.iter().all(|v| v.is_boolean() || v.is_null()) {
        return Column::Bool(
            values
                .iter()
                .map(|v| v.and_then(Value::as_bool).unwrap_or(false))
                .collect(),
        );
    }
    if let Some(Value::Object(first)) = present.first() {
        let same_keys = present.iter().all(|v| match v {
            Value::Object(o) => o.len() == first.len() && o.keys().eq(first.keys()),
            _ => false,
        });
        if same_keys
            && first
                .values()
                .any(|v| numeric_shape(v).is_some() || v.is_object())
        {
            use rayon::prelude::*;
            // `per_point` names the record's own (top-level) keys
            let pp: &[String] = if key.is_empty() { per_point } else { &[] };
            let keys: Vec<&String> = first.keys().collect();
            let cols: BTreeMap<String, Column> = keys
                .par_iter()
                .map(|k| {
                    let sub: Vec<Option<&Value>> =
                        values.iter().map(|v| v.and_then(|o| o.get(*k))).collect();
                    ((*k).clone(), stack(&sub, pp, k))
                })
                .collect();
            return Column::Map(cols);
        }
    }
    if present.iter().all(|v| *v == present[0]) {
        return Column::Const(present[0].clone());
    }
    Column::PerPoint(values.iter().map(|v| v.cloned()).collect())
}

/// A column as Python: `("num", bytes, shape)`, `("bool", bytes)`, `("map", dict)`,
/// `("const", value)`, `("per_point", list)` or `None`.
fn column_to_py(py: Python<'_>, c: &Column) -> PyResult<Py<PyAny>> {
    Ok(match c {
        Column::Num { shape, data } => {
            let bytes: Vec<u8> = data.iter().flat_map(|x| x.to_ne_bytes()).collect();
            ("num", PyBytes::new(py, &bytes), PyTuple::new(py, shape)?)
                .into_pyobject(py)?
                .into_any()
                .unbind()
        }
        Column::Bool(b) => {
            let bytes: Vec<u8> = b.iter().map(|&x| u8::from(x)).collect();
            ("bool", PyBytes::new(py, &bytes))
                .into_pyobject(py)?
                .into_any()
                .unbind()
        }
        Column::Map(m) => {
            let d = PyDict::new(py);
            for (k, v) in m {
                d.set_item(k, column_to_py(py, v)?)?;
            }
            ("map", d).into_pyobject(py)?.into_any().unbind()
        }
        Column::Const(v) => ("const", json_to_py(py, v)?)
            .into_pyobject(py)?
            .into_any()
            .unbind(),
        Column::PerPoint(vs) => {
            let l = PyList::empty(py);
            for v in vs {
                match v {
                    Some(v) => l.append(json_to_py(py, v)?)?,
                    None => l.append(py.None())?,
                }
            }
            ("per_point", l).into_pyobject(py)?.into_any().unbind()
        }
        Column::Null => py.None(),
    })
}

fn model_of(model: &Bound<'_, PyAny>) -> PyResult<Arc<dyn skewwind::coefficients::DynModel>> {
    if let Ok(m) = model.cast::<PyModel>() {
        return Ok(m.get().inner.clone());
    }
    let name: String = model.extract().map_err(|_| {
        py_error(
            "InputError",
            "model: expected a model name, a coefficient-file path or a skewwind.Model".into(),
        )
    })?;
    skewwind::coefficients::load(&name).map_err(to_py)
}

/// Take the `_labels` / `_units` keys out of every record when they are the same at every
/// point, and return them as JSON keys (`None`, and the records untouched, otherwise).
fn shared_labels(
    results: &mut [skewwind::Result<skewwind::record::Matrices>],
) -> Option<Vec<(String, Value)>> {
    let first = results.iter().find_map(|r| r.as_ref().ok())?;
    let (labels, units) = (first.labels.clone(), first.units.clone());
    let same = results
        .iter()
        .flatten()
        .all(|r| r.labels == labels && r.units == units);
    if !same {
        return None;
    }
    for r in results.iter_mut().flatten() {
        r.labels.clear();
        r.units.clear();
    }
    let mut out = Vec::new();
    for (k, v) in &labels {
        out.push((k.clone(), serde_json::to_value(v).ok()?));
    }
    for (k, v) in &units {
        out.push((k.clone(), serde_json::to_value(v).ok()?));
    }
    Some(out)
}

/// Flat index `i` of an array of `shape` as numpy spells it: `i` for 1-D, `(i, j)` else.
fn index_label(i: usize, shape: &[usize]) -> String {
    if shape.len() <= 1 {
        return i.to_string();
    }
    let mut rest = i;
    let mut idx = vec![0; shape.len()];
    for (k, &n) in shape.iter().enumerate().rev() {
        idx[k] = rest % n.max(1);
        rest /= n.max(1);
    }
    let parts: Vec<String> = idx.iter().map(usize::to_string).collect();
    format!("({})", parts.join(", "))
}

/// The records of `formulation` on `model` at the points (flat, equal-length lists), by
/// `record::grid` with the GIL released. Returns `(errors, columns)`: `errors` lists
/// `(flat index, class name, message, message naming the point by its index in `shape`)`
/// of every failing point,
/// `columns` the stacked records (see [`column_to_py`]), or `None` when every point failed.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
#[pyo3(signature = (formulation, model, beta_deg, theta_deg, u, rho, b, h, convention, per_point, shape))]
fn matrices_batch(
    py: Python<'_>,
    formulation: &str,
    model: &Bound<'_, PyAny>,
    beta_deg: Vec<f64>,
    theta_deg: Vec<f64>,
    u: Vec<f64>,
    rho: Vec<f64>,
    b: Vec<f64>,
    h: Vec<f64>,
    convention: &str,
    per_point: Vec<String>,
    shape: Vec<usize>,
) -> PyResult<(Py<PyAny>, Py<PyAny>)> {
    let f = skewwind::formulation::by_id(formulation).map_err(to_py)?;
    let m = model_of(model)?;
    let conv: skewwind::formulation::scanlan::Convention = convention.parse().map_err(to_py)?;
    let n = beta_deg.len();
    if [theta_deg.len(), u.len(), rho.len(), b.len(), h.len()]
        .iter()
        .any(|&l| l != n)
    {
        return Err(py_error(
            "ShapeError",
            "matrices: the input arrays have different lengths".into(),
        ));
    }
    let points: Vec<Point> = (0..n)
        .map(|i| Point {
            beta_deg: beta_deg[i],
            theta_deg: theta_deg[i],
            u: u[i],
            rho: rho[i],
            b: b[i],
            h: h[i],
            convention: conv,
        })
        .collect();
    let (errors, column) = py.detach(|| {
        use rayon::prelude::*;
        let mut results = skewwind::record::grid(f, m.as_ref(), &points);
        // The `_labels` / `_units` siblings depend on the convention only (one per call):
        // when every record's equal the first's, convert them once, not per point (the
        // conversion of 10^4 copies cost more than the records' numbers).
        let shared = shared_labels(&mut results);
        let values: Vec<Option<Value>> = results
            .par_iter()
            .map(|r| {
                r.as_ref()
                    .ok()
                    .and_then(|rec| serde_json::to_value(rec).ok())
            })
            .collect();
        let mut errors = Vec::new();
        for (i, r) in results.into_iter().enumerate() {
            if let Err(e) = r {
                let msg = e.to_string();
                let at = skewwind::record::at_point(index_label(i, &shape), &points[i], &e);
                errors.push((i, error_kind(&e), msg, at));
            }
        }
        let refs: Vec<Option<&Value>> = values.iter().map(Option::as_ref).collect();
        let column = if refs.iter().all(Option::is_none) {
            None
        } else {
            let mut c = stack(&refs, &per_point, "");
            if let (Column::Map(cols), Some(shared)) = (&mut c, shared) {
                for (k, v) in shared {
                    cols.insert(k, Column::Const(v));
                }
            }
            Some(c)
        };
        (errors, column)
    });
    let cols = match &column {
        Some(c) => column_to_py(py, c)?,
        None => py.None(),
    };
    Ok((errors.into_pyobject(py)?.into_any().unbind(), cols))
}

/// What [`fit`] returns.
type FitOut = (PyModel, String, Vec<(&'static str, f64)>);

/// A fit: `(model, summary, r2)` — `skewwind fit`'s model and summary text, R² by component.
#[pyfunction]
#[pyo3(signature = (data=None, approach="bivariate", constraints=None, degree=None, name=None))]
fn fit(
    py: Python<'_>,
    data: Option<String>,
    approach: &str,
    constraints: Option<&str>,
    degree: Option<String>,
    name: Option<String>,
) -> PyResult<FitOut> {
    use clap::ValueEnum;
    use skewwind::coefficients::Approach;
    use skewwind::windtunnel::model::Constraints;
    let approach = Approach::from_str(approach, false).map_err(|_| {
        py_error(
            "InputError",
            format!("fit: approach {approach:?} is not one of bivariate, 2d, cosine"),
        )
    })?;
    let constraints = constraints
        .map(|c| {
            Constraints::from_str(c, false).map_err(|_| {
                py_error(
                    "InputError",
                    format!("fit: constraints {c:?} is not one of table20, none"),
                )
            })
        })
        .transpose()?;
    let report = py
        .detach(|| {
            skewwind::windtunnel::model::fit(
                data.as_deref(),
                approach,
                constraints,
                degree.as_deref(),
                name,
            )
        })
        .map_err(to_py)?;
    let summary = report.summary();
    let file_text = report.model.to_file_text();
    Ok((
        PyModel {
            inner: Arc::new(report.model),
            file_text: Some(file_text),
        },
        summary,
        skewwind::coefficients::COMPONENTS
            .into_iter()
            .zip(report.r2)
            .collect(),
    ))
}

/// The audit: `(report, all_passed)` — the report is `skewwind audit --format json`'s.
#[pyfunction]
#[pyo3(signature = (points=skewwind::audit::sample::DEFAULT_POINTS, seed=skewwind::audit::sample::DEFAULT_SEED))]
fn audit(py: Python<'_>, points: usize, seed: u64) -> PyResult<(Py<PyAny>, bool)> {
    let (json, passed) = py
        .detach(|| -> skewwind::Result<(Value, bool)> {
            let set = skewwind::audit::SampleSet::new(seed, points)?;
            let results = skewwind::audit::run_all(&set);
            Ok((
                skewwind::audit::report::json(&results, seed),
                skewwind::audit::report::all_passed(&results),
            ))
        })
        .map_err(to_py)?;
    Ok((json_to_py(py, &json)?, passed))
}

/// What [`bridge_modes`] returns.
type ModesOut = (Py<PyAny>, Vec<f64>, Py<PyAny>, (usize, usize));

/// The bridge's modes: `(report, frequencies_hz, shapes_bytes, (n_dofs, n))` — the report is
/// `skewwind bridge modes --format json`'s, the shapes mass-normalised over the full DOFs.
#[pyfunction]
#[pyo3(signature = (n=100, added_mass=None, springs=false, axial_force=0.0))]
fn bridge_modes(
    py: Python<'_>,
    n: usize,
    added_mass: Option<String>,
    springs: bool,
    axial_force: f64,
) -> PyResult<ModesOut> {
    use skewwind::bridge::cli::{build_model, modes_table, ModelArgs};
    let args = ModelArgs {
        model: None,
        added_mass,
        springs,
        axial_force,
    };
    let (report, freqs, shape, dims) = py
        .detach(|| -> Result<_, BridgeError> {
            let model = build_model(&args)?;
            let (modes, cmp, rows) = modes_table(&model, n)?;
            let report = serde_json::json!({ "modes": rows, "clusters": cmp.clusters });
            let freqs: Vec<f64> = (0..n).map(|k| modes.frequency_hz(k)).collect();
            let nd = modes.shapes.nrows();
            let mut data = Vec::with_capacity(nd * n);
            for r in 0..nd {
                for k in 0..n {
                    data.push(modes.shapes[(r, k)]);
                }
            }
            Ok((report, freqs, data, (nd, n)))
        })
        .map_err(bridge_to_py)?;
    let bytes: Vec<u8> = shape.iter().flat_map(|x| x.to_ne_bytes()).collect();
    Ok((
        json_to_py(py, &report)?,
        freqs,
        PyBytes::new(py, &bytes).into_any().unbind(),
        dims,
    ))
}

/// Benchmark-only: the best wall time (s) of `repeat` runs of `record::grid` alone on the
/// points (pure Rust on rayon's pool, no conversion), for `benchmarks/bench_matrices.py`'s
/// ratio; the same as `cargo bench --bench record` without criterion.
#[pyfunction]
fn _bench_grid(
    py: Python<'_>,
    formulation: &str,
    model: &Bound<'_, PyAny>,
    beta_deg: Vec<f64>,
    theta_deg: Vec<f64>,
    u: f64,
    repeat: usize,
) -> PyResult<f64> {
    let f = skewwind::formulation::by_id(formulation).map_err(to_py)?;
    let m = model_of(model)?;
    let points: Vec<Point> = beta_deg
        .iter()
        .zip(&theta_deg)
        .map(|(&b, &t)| Point::new(b, t, u))
        .collect();
    Ok(py.detach(|| {
        let mut best = f64::INFINITY;
        for _ in 0..repeat.max(1) {
            let t0 = std::time::Instant::now();
            let r = skewwind::record::grid(f, m.as_ref(), &points);
            let dt = t0.elapsed().as_secs_f64();
            assert!(
                r.iter().all(Result::is_ok),
                "benchmark points must be valid"
            );
            best = best.min(dt);
        }
        best
    }))
}

/// Test-only: panic inside the library's thread pool (proves a panic surfaces as
/// `PanicException`, not as a `skewwind.Error`, and does not crash the interpreter).
#[pyfunction]
fn _panic_for_tests(py: Python<'_>) {
    py.detach(|| {
        use rayon::prelude::*;
        (0..4).into_par_iter().for_each(|i| {
            if i == 2 {
                panic!("skewwind test hook: a deliberate panic");
            }
        })
    })
}

#[pymodule]
fn _skewwind(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyModel>()?;
    m.add_function(wrap_pyfunction!(load_model, m)?)?;
    m.add_function(wrap_pyfunction!(formulations, m)?)?;
    m.add_function(wrap_pyfunction!(defaults, m)?)?;
    m.add_function(wrap_pyfunction!(matrices_batch, m)?)?;
    m.add_function(wrap_pyfunction!(fit, m)?)?;
    m.add_function(wrap_pyfunction!(audit, m)?)?;
    m.add_function(wrap_pyfunction!(bridge_modes, m)?)?;
    m.add_function(wrap_pyfunction!(_panic_for_tests, m)?)?;
    m.add_function(wrap_pyfunction!(_bench_grid, m)?)?;
    m.add(
        "PanicException",
        m.py().get_type::<pyo3::panic::PanicException>(),
    )?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
