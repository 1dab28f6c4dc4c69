//! The native module `skewwind._skewwind`: a thin layer over the skewwind library.
//!
//! Every value comes from the library's own functions — [`skewwind::record::grid`] for
//! `matrices` (so the Python records are bit-identical to the CLI's), `windtunnel::model::fit`,
//! `audit::run_all` + `audit::report::json`, `bridge::cli::modes_of` +
//! `bridge::cli::report_json` (what `skewwind bridge modes --format json` prints). The
//! records are stacked into columns straight from the record struct
//! ([`skewwind::record::Matrices`]), one column per key of the CLI's JSON; the pytest suite
//! checks the key set and every value against the CLI. The pure-Python package `skewwind` (in `python/skewwind/`)
//! holds the exception hierarchy and turns the stacked columns into numpy arrays; a library
//! error is raised as the class of `skewwind._errors` that [`error_kind`] names.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList, PyTuple};
use serde_json::Value;
use skewwind::error::BridgeError;
use skewwind::formulation::scanlan::Convention;
use skewwind::record::{Matrices, Point, Rows};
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
        Error::UnknownModel { .. } => "UnknownModelError",
        Error::DataFile { .. } => "DataFileError",
        Error::Fit { .. } => "FitError",
        Error::Bridge(b) => match b {
            BridgeError::Geometry(_)
            | BridgeError::Property { .. }
            | BridgeError::Argument(_)
            | BridgeError::TooManyModes { .. }
            | BridgeError::Json { .. }
            | BridgeError::Csv { .. }
            | BridgeError::HydroDatabase { .. } => "BridgeInputError",
            BridgeError::Io { .. } => "IoError",
            _ => "BridgeError",
        },
        Error::Io { .. } => "IoError",
        Error::Unstable { .. } => "UnstableError",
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

/// A column of stacked records (see [`stack_records`]).
enum Column<'a> {
    /// Numbers (a failed point, a `None` or a NaN is NaN), `shape` per point.
    Num { shape: Vec<usize>, data: Vec<f64> },
    /// Booleans (a failed point or a `None` is false).
    Bool(Vec<bool>),
    /// A struct or map with the same keys at every point: column by column.
    Map(BTreeMap<String, Column<'a>>),
    /// The same value at every point.
    Const(Value),
    /// A value per point (`None` at a failed point).
    PerPoint(Vec<Option<Value>>),
    /// A string map per point (`notes`, `flags`; `None` at a failed point).
    Dicts(Vec<Option<&'a BTreeMap<&'static str, String>>>),
    /// `None` (JSON `null`) at every point.
    Null,
}

/// The numbers of one record key over the points: `write` pushes a record's numbers
/// (row-major) and returns their shape, or `None` where the record's value is `null`
/// (the point then gets NaNs). A key that is `null` at every point is [`Column::Null`].
fn numbers<'a>(
    recs: &[Option<&'a Matrices>],
    key: &str,
    write: impl Fn(&'a Matrices, &mut Vec<f64>) -> Option<Vec<usize>>,
) -> Result<Column<'a>, String> {
    let mut scratch = Vec::new();
    let Some(shape) = recs.iter().flatten().find_map(|r| {
        scratch.clear();
        write(r, &mut scratch)
    }) else {
        return Ok(Column::Null);
    };
    let n: usize = shape.iter().product();
    let mut data = Vec::with_capacity(n * recs.len());
    for r in recs {
        let start = data.len();
        match r.and_then(|r| write(r, &mut data)) {
            Some(s) if s == shape => {}
            Some(s) => {
                return Err(format!(
                    "{key}: shape {s:?} at one point, {shape:?} at another"
                ))
            }
            None => {
                data.truncate(start);
                data.extend(std::iter::repeat_n(f64::NAN, n));
            }
        }
    }
    Ok(Column::Num { shape, data })
}

fn push_vec(v: &[f64], out: &mut Vec<f64>) -> Option<Vec<usize>> {
    out.extend_from_slice(v);
    Some(vec![v.len()])
}

fn push_rows(m: &[Vec<f64>], out: &mut Vec<f64>) -> Option<Vec<usize>> {
    let cols = m.first().map_or(0, Vec::len);
    for row in m {
        if row.len() != cols {
            return Some(vec![m.len(), row.len()]);
        }
        out.extend_from_slice(row);
    }
    Some(vec![m.len(), cols])
}

/// A value that is the same at every point ([`Column::Const`]), else one per point.
fn same<'a, T: serde::Serialize + PartialEq>(
    recs: &[Option<&'a Matrices>],
    get: impl Fn(&'a Matrices) -> T,
) -> Column<'a> {
    let to_value = |v: &T| serde_json::to_value(v).unwrap_or(Value::Null);
    match recs.iter().flatten().next().map(|r| get(r)) {
        None => Column::Null,
        Some(first) if recs.iter().flatten().all(|r| get(r) == first) => {
            Column::Const(to_value(&first))
        }
        Some(_) => Column::PerPoint(recs.iter().map(|r| r.map(|r| to_value(&get(r)))).collect()),
    }
}

/// Stack the records (`None`: a failed point) key by key, straight from the record struct
/// [`Matrices`] (no JSON tree per record): one column per JSON key of the CLI's record,
/// named as the CLI names it. `python/tests/test_matrices.py` checks the key set and
/// every value against the CLI's JSON, bit for bit; a field the library adds to
/// [`Matrices`] without a column here fails that test.
fn stack_records<'a>(
    recs: &[Option<&'a Matrices>],
    conv: Convention,
) -> Result<Column<'a>, String> {
    let mut cols: BTreeMap<String, Column<'a>> = BTreeMap::new();
    let mut put = |k: &str, c: Column<'a>| {
        cols.insert(k.to_string(), c);
    };
    let scalar = |f: fn(&Matrices) -> f64| {
        move |r: &'a Matrices, out: &mut Vec<f64>| {
            out.push(f(r));
            Some(Vec::new())
        }
    };
    put("formulation", same(recs, |r| r.formulation.as_str()));
    put(
        "beta_deg",
        numbers(recs, "beta_deg", scalar(|r| r.beta_deg))?,
    );
    put(
        "theta_deg",
        numbers(recs, "theta_deg", scalar(|r| r.theta_deg))?,
    );
    put("U", numbers(recs, "U", scalar(|r| r.U))?);
    put("rho", numbers(recs, "rho", scalar(|r| r.rho))?);
    put("B", numbers(recs, "B", scalar(|r| r.B))?);
    put("H", numbers(recs, "H", scalar(|r| r.H))?);
    put("components", same(recs, |r| r.components.as_slice()));
    let domain: Vec<Option<bool>> = recs
        .iter()
        .map(|r| r.and_then(|r| r.in_data_domain))
        .collect();
    put(
        "in_data_domain",
        if domain.iter().all(Option::is_none) {
            Column::Null
        } else {
            Column::Bool(domain.iter().map(|d| d.unwrap_or(false)).collect())
        },
    );
    put("C_Ls", numbers(recs, "C_Ls", |r, o| push_vec(&r.C_Ls, o))?);
    put(
        "C_Ls_dbeta",
        numbers(recs, "C_Ls_dbeta", |r, o| push_vec(&r.C_Ls_dbeta, o))?,
    );
    put(
        "C_Ls_dtheta",
        numbers(recs, "C_Ls_dtheta", |r, o| push_vec(&r.C_Ls_dtheta, o))?,
    );
    put(
        "A_b_Gw_jacobian",
        numbers(recs, "A_b_Gw_jacobian", |r, o| {
            push_rows(&r.A_b_Gw_jacobian, o)
        })?,
    );
    type Opt = fn(&Matrices) -> Option<&Rows>;
    let optional: [(&str, Opt); 5] = [
        ("A_b_Gw_closed_form", |r| r.A_b_Gw_closed_form.as_ref()),
        ("A_delta_Gw_jacobian", |r| r.A_delta_Gw_jacobian.as_ref()),
        ("A_delta_Gw_closed_form", |r| {
            r.A_delta_Gw_closed_form.as_ref()
        }),
        ("A_deltadot_Gw_jacobian", |r| {
            r.A_deltadot_Gw_jacobian.as_ref()
        }),
        ("A_deltadot_Gw_closed_form", |r| {
            r.A_deltadot_Gw_closed_form.as_ref()
        }),
    ];
    for (key, get) in optional {
        put(key, numbers(recs, key, |r, o| push_rows(get(r)?, o))?);
    }
    let fd = match recs
        .iter()
        .flatten()
        .find_map(|r| r.flutter_derivatives.as_ref())
    {
        None => Column::Null,
        Some(first) => {
            let mut m = BTreeMap::new();
            for name in first.keys() {
                let pair = |r: &'a Matrices| r.flutter_derivatives.as_ref()?.get(name).copied();
                let mut d = BTreeMap::new();
                d.insert(
                    "jacobian".to_string(),
                    numbers(recs, name, |r, o| {
                        o.push(pair(r)?.jacobian);
                        Some(Vec::new())
                    })?,
                );
                d.insert(
                    "closed_form".to_string(),
                    numbers(recs, name, |r, o| {
                        o.push(pair(r)?.closed_form?);
                        Some(Vec::new())
                    })?,
                );
                m.insert(name.to_string(), Column::Map(d));
            }
            Column::Map(m)
        }
    };
    put("flutter_derivatives", fd);
    put("k_scaling", same(recs, |r| r.k_scaling));
    put("flutter_convention", same(recs, |r| r.flutter_convention));
    put(
        "notes",
        Column::Dicts(recs.iter().map(|r| r.map(|r| &r.notes)).collect()),
    );
    put(
        "flags",
        Column::Dicts(recs.iter().map(|r| r.map(|r| &r.flags)).collect()),
    );
    // `K_labels` / `K_units` (flattened into the record): the record takes them from
    // `record::labels_and_units` of its convention, one per call, so they are taken from
    // it once here (comparing 10^4 copies cost a sixth of the call)
    let (labels, units) = skewwind::record::labels_and_units(conv);
    for (k, v) in &labels {
        put(
            k,
            Column::Const(serde_json::to_value(v).map_err(|e| e.to_string())?),
        );
    }
    for (k, v) in &units {
        put(
            k,
            Column::Const(serde_json::to_value(v).map_err(|e| e.to_string())?),
        );
    }
    Ok(Column::Map(cols))
}

/// A column as Python: `("num", bytes, shape)`, `("bool", bytes)`, `("map", dict)`,
/// `("const", value)`, `("per_point", list)` or `None`.
fn column_to_py(py: Python<'_>, c: &Column<'_>) -> PyResult<Py<PyAny>> {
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
        Column::Dicts(ds) => {
            let l = PyList::empty(py);
            for d in ds {
                match d {
                    Some(d) => {
                        let pd = PyDict::new(py);
                        for (k, v) in d.iter() {
                            pd.set_item(*k, v)?;
                        }
                        l.append(pd)?
                    }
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
/// of every failing point, `columns` the stacked records (see [`stack_records`],
/// [`column_to_py`]), or `None` when every point failed.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
#[pyo3(signature = (formulation, model, beta_deg, theta_deg, u, rho, b, h, convention, shape))]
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
    shape: Vec<usize>,
) -> PyResult<(Py<PyAny>, Py<PyAny>)> {
    let f = skewwind::formulation::by_id(formulation).map_err(to_py)?;
    let m = model_of(model)?;
    let conv: Convention = convention.parse().map_err(to_py)?;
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
    let results = py.detach(|| skewwind::record::grid(f, m.as_ref(), &points));
    let (errors, column) = py.detach(|| {
        let mut errors = Vec::new();
        for (i, r) in results.iter().enumerate() {
            if let Err(e) = r {
                let at = skewwind::record::at_point(index_label(i, &shape), &points[i], e);
                errors.push((i, error_kind(e), e.to_string(), at));
            }
        }
        let recs: Vec<Option<&Matrices>> = results.iter().map(|r| r.as_ref().ok()).collect();
        let column = if recs.iter().all(Option::is_none) {
            Ok(None)
        } else {
            stack_records(&recs, conv).map(Some)
        };
        (errors, column)
    });
    let column = column.map_err(|e| {
        pyo3::exceptions::PyRuntimeError::new_err(format!(
            "skewwind bug: the records do not stack: {e}"
        ))
    })?;
    let cols = match &column {
        Some(c) => column_to_py(py, c)?,
        None => py.None(),
    };
    drop(column);
    // free the records on the pool, not one by one on this thread
    py.detach(|| {
        use rayon::prelude::*;
        results.into_par_iter().for_each(drop);
    });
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

/// The bridge's modes: `(report, frequencies_hz, shapes_bytes, (n_dofs, n))`. The report is
/// `skewwind bridge modes --format json`'s, built by the same library functions
/// (`bridge::cli::modes_of`, `bridge::cli::report_json`; `shapes` as `--shapes`); the
/// shapes are the modes mass-normalised over the model's full DOFs.
#[pyfunction]
#[pyo3(signature = (n=100, model=None, added_mass=None, springs=false, axial_force=0.0, shapes=false))]
fn bridge_modes(
    py: Python<'_>,
    n: usize,
    model: Option<String>,
    added_mass: Option<String>,
    springs: bool,
    axial_force: f64,
    shapes: bool,
) -> PyResult<ModesOut> {
    use skewwind::bridge::cli::{modes_of, report_json, ModelArgs};
    let args = ModelArgs {
        model,
        added_mass,
        springs,
        axial_force,
    };
    let (report, freqs, shape, dims) = py
        .detach(|| -> Result<_, BridgeError> {
            let (model, report) = modes_of(&args, n)?;
            let json = report_json(&report, &model, shapes)?;
            let freqs: Vec<f64> = report.rows.iter().map(|r| r.frequency_hz).collect();
            let modes = &report.modes;
            let nd = modes.shapes.nrows();
            let mut data = Vec::with_capacity(nd * n);
            for r in 0..nd {
                for k in 0..n {
                    data.push(modes.shapes[(r, k)]);
                }
            }
            Ok((json, freqs, data, (nd, n)))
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
