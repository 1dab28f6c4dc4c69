//! Flutter-derivative tables over β at one θ, for any formulation (what `skewwind flutter`
//! prints and the golden flutter tables pin).

use super::derivatives::derivatives_printed;
use crate::coefficients::{Coverage, DynModel};
use crate::error::{Error, Result};
use crate::formulation::scanlan::{
    dropped_coupling, from_linearisation, scaled_name, Convention, DroppedCoupling,
    FlutterDerivatives, K_SCALING, NAMES,
};
use crate::formulation::{DynFormulation, SelfExcited};
use crate::frames::MeanWind;
use crate::numfmt::sig10;
use crate::setting::{Section, Setting};

/// Output format of [`table`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum TableFormat {
    /// CSV with `#` comment lines (what the golden snapshots pin).
    Text,
    /// Plain CSV.
    Csv,
    /// JSON.
    Json,
}

/// β grid of the flutter tables: 0° … 180° in steps of `step_deg`.
pub fn beta_grid_deg(step_deg: f64) -> Result<Vec<f64>> {
    if !(step_deg.is_finite() && step_deg > 0.0) || 180.0 / step_deg > 1.0e5 {
        return Err(Error::Invalid(format!(
            "--beta-step {step_deg} must be a positive number of degrees (at least 0.0018)"
        )));
    }
    let n = (180.0 / step_deg + 1e-9).floor() as usize;
    Ok((0..=n).map(|i| i as f64 * step_deg).collect())
}

pub use crate::setting::TABLE_U;

/// One row of a flutter table: β, AD derivatives and closed forms, in a convention.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// β (deg).
    pub beta_deg: f64,
    /// From the AD Jacobians.
    pub jacobian: FlutterDerivatives,
    /// The source's closed forms, if it prints them at this β.
    pub closed_form: Option<FlutterDerivatives>,
    /// The formulation's notes on this point ([`crate::formulation::Flag`]: id, message).
    pub flags: Vec<(&'static str, String)>,
    /// Whether (β, θ) is inside the model's data domain; `None` without a domain.
    pub in_data_domain: Option<bool>,
    /// The largest coupling the 18 derivatives leave out here.
    pub dropped: DroppedCoupling,
}

/// A flutter table: its rows and what was left out, with the reasons.
#[derive(Clone, Debug, PartialEq)]
pub struct Rows {
    /// The rows inside the formulation's domain.
    pub rows: Vec<Row>,
    /// Why there are no closed forms where the source prints none (at every β, or at the
    /// rows whose `closed_form` is `None`).
    pub closed_form_note: Option<&'static str>,
    /// β (deg) of the grid points outside the formulation's domain, and why.
    pub outside: Vec<(f64, String)>,
}

/// The rows of `f`'s flutter table at θ for β on [`beta_grid_deg`]. Grid points outside
/// `f`'s validity domain are left out and listed; a formulation that neglects the
/// self-excited forces has no flutter derivatives (an error that says why).
pub fn rows(
    f: &dyn DynFormulation,
    model: &dyn DynModel,
    section: Section,
    theta_deg: f64,
    beta_step_deg: f64,
    conv: Convention,
) -> Result<Rows> {
    if let SelfExcited::Neglected(why) = f.info().self_excited {
        return Err(Error::Invalid(format!(
            "formulation {} has no flutter derivatives: {why}",
            f.info().id
        )));
    }
    let mut out = Rows {
        rows: Vec::new(),
        closed_form_note: None,
        outside: Vec::new(),
    };
    for beta_deg in beta_grid_deg(beta_step_deg)? {
        let st = Setting {
            wind: MeanWind::from_degrees(beta_deg, theta_deg, TABLE_U)?,
            section,
            model,
        };
        match f.validate(&st) {
            Err(Error::OutsideDomain { message, .. }) => {
                out.outside.push((beta_deg, message));
                continue;
            }
            other => other?,
        }
        let printed = derivatives_printed(f, &st)?;
        if let Some(why) = printed.reason() {
            out.closed_form_note = Some(why);
        }
        let lin = f.linearise(&st)?;
        out.rows.push(Row {
            beta_deg,
            dropped: dropped_coupling(&lin, &st),
            jacobian: from_linearisation(&lin, &st).in_convention(conv, st.wind.beta()),
            closed_form: printed
                .printed()
                .map(|d| d.in_convention(conv, st.wind.beta())),
            flags: f
                .flags(&st)?
                .into_iter()
                .map(|fl| (fl.id, fl.message))
                .collect(),
            in_data_domain: f.in_data_domain(&st)?,
        });
    }
    Ok(out)
}

/// β values grouped by equal text, in order of first appearance:
/// `[(["5", "10", ...], text), ...]`.
fn grouped<'a>(items: impl Iterator<Item = (f64, &'a str)>) -> Vec<(Vec<String>, &'a str)> {
    let mut out: Vec<(Vec<String>, &'a str)> = Vec::new();
    for (b, text) in items {
        match out.iter_mut().find(|(_, t)| *t == text) {
            Some((bs, _)) => bs.push(fmt_deg(b)),
            None => out.push((vec![fmt_deg(b)], text)),
        }
    }
    out
}

/// Where `f` reads `model` outside the model's data domain over the rows of a flutter table
/// at θ ([`DynFormulation::in_data_domain`]; grid points outside `f`'s own domain, left
/// out of the table, are not counted): what `skewwind flutter` warns about and `--strict`
/// refuses. Cheap: no derivatives are computed.
pub fn coverage(
    f: &dyn DynFormulation,
    model: &dyn DynModel,
    theta_deg: f64,
    beta_step_deg: f64,
) -> Result<Coverage> {
    let mut flags = Vec::new();
    for beta_deg in beta_grid_deg(beta_step_deg)? {
        let st = Setting {
            wind: MeanWind::from_degrees(beta_deg, theta_deg, TABLE_U)?,
            section: Section::default(),
            model,
        };
        match f.in_data_domain(&st) {
            Err(Error::OutsideDomain { .. }) => continue,
            other => flags.push(((beta_deg, theta_deg), other?)),
        }
    }
    Ok(Coverage::new(model, flags))
}

/// A β in degrees without float noise (e.g. `35` or `12.5`).
fn fmt_deg(x: f64) -> String {
    let r = (x * 1e9).round() / 1e9;
    format!("{r}")
}

/// The flutter-derivative table of `f`: for each β, the 18 k-free derivatives from the AD
/// Jacobians and, beside each, its difference to the source's closed form (empty where
/// it prints none). Numbers to 10 significant digits; entries below 1e-12 of the table's
/// largest derivative are set to 0 for platform stability. When the model carries a data
/// domain, a last column `in_data_domain` (`true`/`false`: extrapolated) flags each row
/// (JSON: a field of every row, `null` without a domain).
pub fn table(
    f: &dyn DynFormulation,
    model: &dyn DynModel,
    section: Section,
    theta_deg: f64,
    beta_step_deg: f64,
    conv: Convention,
    format: TableFormat,
) -> Result<String> {
    let table = rows(f, model, section, theta_deg, beta_step_deg, conv)?;
    let info = f.info();
    let rows = &table.rows;
    let scale = rows
        .iter()
        .flat_map(|r| r.jacobian.0.iter())
        .fold(0.0_f64, |a, v| a.max(v.abs()));
    let clean = |x: f64| if x.abs() < 1e-12 * scale { 0.0 } else { x };
    match format {
        TableFormat::Json => {
            let rs: Vec<serde_json::Value> = rows
                .iter()
                .map(|r| {
                    let mut o = serde_json::Map::new();
                    o.insert("beta_deg".into(), serde_json::json!(r.beta_deg));
                    o.insert("in_data_domain".into(), serde_json::json!(r.in_data_domain));
                    o.insert(
                        "dropped_coupling".into(),
                        serde_json::json!({"entry": r.dropped.name, "value": r.dropped.value, "ratio_to_largest_kept": r.dropped.ratio()}),
                    );
                    for (i, n) in NAMES.iter().enumerate() {
                        o.insert(
                            (*n).into(),
                            serde_json::json!({"jacobian": r.jacobian.0[i], "closed_form": r.closed_form.map(|c| c.0[i])}),
                        );
                    }
                    if !r.flags.is_empty() {
                        let flags: serde_json::Map<String, serde_json::Value> = r
                            .flags
                            .iter()
                            .map(|(id, m)| ((*id).to_string(), serde_json::json!(m)))
                            .collect();
                        o.insert("flags".into(), serde_json::Value::Object(flags));
                    }
                    serde_json::Value::Object(o)
                })
                .collect();
            let outside: Vec<serde_json::Value> = table
                .outside
                .iter()
                .map(|(b, why)| serde_json::json!({"beta_deg": b, "reason": why}))
                .collect();
            let v = serde_json::json!({
                "formulation": info.id,
                "closed_form_note": table.closed_form_note,
                "outside_domain": outside,
                "model": model.model_name(),
                "data_domain": model.model_domain().map(|d| d.describe()),
                "theta_deg": theta_deg,
                "convention": conv.label(),
                "k_scaling": K_SCALING,
                "rows": rs,
            });
            Ok(format!("{v:#}\n"))
        }
        TableFormat::Text | TableFormat::Csv => {
            let mut out = String::new();
            if format == TableFormat::Text {
                let with_cf = rows.iter().filter(|r| r.closed_form.is_some()).count();
                let printed = match table.closed_form_note {
                    Some(why) if with_cf == 0 => format!("X_diff empty: {why}"),
                    Some(why) => format!(
                        "X_diff = X - closed form ({}); empty where it is not printed: {why}",
                        info.equations.flutter
                    ),
                    None => format!("X_diff = X - closed form ({})", info.equations.flutter),
                };
                out.push_str(&format!(
                    "# quasi-static flutter derivatives, formulation {}, {conv} convention, model {}, theta = {} deg\n\
                     # X = from the AD Jacobians of the non-linear motion-dependent force ({}) via eqs 104-108;\n\
                     # {printed}\n\
                     # k-scaling: {K_SCALING}\n",
                    info.id,
                    model.model_name(),
                    fmt_deg(theta_deg),
                    info.equations.force,
                    conv = conv.label(),
                ));
                out.push_str(&dropped_line(rows));
                let outside = grouped(table.outside.iter().map(|(b, why)| (*b, why.as_str())));
                for (bs, why) in outside {
                    out.push_str(&format!(
                        "# beta = {} deg left out ({} of the grid): {why}\n",
                        bs.join(", "),
                        bs.len()
                    ));
                }
                let flag_texts: Vec<(f64, String)> = rows
                    .iter()
                    .flat_map(|r| {
                        r.flags
                            .iter()
                            .map(move |(id, m)| (r.beta_deg, format!("{id}: {m}")))
                    })
                    .collect();
                for (bs, t) in grouped(flag_texts.iter().map(|(b, t)| (*b, t.as_str()))) {
                    out.push_str(&format!("# beta = {} deg flagged {t}\n", bs.join(", ")));
                }
                if let Some(d) = model.model_domain() {
                    let n = rows
                        .iter()
                        .filter(|r| r.in_data_domain == Some(false))
                        .count();
                    out.push_str(&format!(
                        "# in_data_domain: false where (beta, theta) is outside the data domain of model {} ({}; {n} of {} rows): extrapolated coefficients\n",
                        model.model_name(),
                        d.describe(),
                        rows.len()
                    ));
                }
            }
            let flagged = model.model_domain().is_some();
            let mut head = vec!["beta_deg".to_string()];
            for i in 0..18 {
                let n = scaled_name(i);
                head.push(n.clone());
                head.push(format!("{n}_diff"));
            }
            if flagged {
                head.push("in_data_domain".into());
            }
            out.push_str(&head.join(","));
            out.push('\n');
            for r in rows {
                let mut cells = vec![fmt_deg(r.beta_deg)];
                for i in 0..18 {
                    cells.push(sig10(clean(r.jacobian.0[i])));
                    cells.push(match r.closed_form {
                        Some(cf) => sig10(clean(r.jacobian.0[i] - cf.0[i])),
                        None => String::new(),
                    });
                }
                if let (true, Some(inside)) = (flagged, r.in_data_domain) {
                    cells.push(inside.to_string());
                }
                out.push_str(&cells.join(","));
                out.push('\n');
            }
            Ok(out)
        }
    }
}

/// The header line on the couplings the 18 derivatives drop: the largest over the rows,
/// relative to the largest kept derivative at its β ([`DroppedCoupling`]); 3 significant
/// digits (platform-stable).
fn dropped_line(rows: &[Row]) -> String {
    let worst = rows
        .iter()
        .filter(|r| r.dropped.kept > 0.0)
        .max_by(|a, b| a.dropped.ratio().total_cmp(&b.dropped.ratio()));
    match worst {
        Some(r) if r.dropped.ratio() > 1e-9 => format!(
            "# dropped couplings: the 18 derivatives keep Ls rows and columns y, z, rx only; the largest \
             left-out k-free entry is {} = {} at beta = {} deg, {} x the largest kept one there \
             (`skewwind matrices` gives the full 6x6 matrices)\n",
            r.dropped.name,
            sig3(r.dropped.value),
            fmt_deg(r.beta_deg),
            sig3(r.dropped.ratio()),
        ),
        _ => "# dropped couplings: none (every motion-dependent term is in the 18 derivatives)\n"
            .to_string(),
    }
}

fn sig3(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let e = x.abs().log10().floor() as i32;
    let p = (2 - e).max(0) as usize;
    format!("{x:.p$}")
}

/// θ values of the golden flutter tables (deg).
pub const GOLDEN_THETA_DEG: [f64; 3] = [-5.0, 0.0, 5.0];
/// β step of the golden flutter tables (deg).
pub const GOLDEN_BETA_STEP_DEG: f64 = 5.0;

/// The golden flutter table at θ (what `skewwind flutter --coefficients example --theta θ`
/// prints with its defaults).
pub fn golden_table(
    f: &dyn DynFormulation,
    model: &dyn DynModel,
    theta_deg: f64,
    conv: Convention,
) -> Result<String> {
    table(
        f,
        model,
        Section::default(),
        theta_deg,
        GOLDEN_BETA_STEP_DEG,
        conv,
        TableFormat::Text,
    )
}
