//! Audit reports: plain text, JSON and Markdown (for the derivation book).

use super::{fmt_err, CheckResult, ErratumKind, Status};
use serde_json::json;
use std::time::Duration;

/// Whether every check passed (exact or documented erratum).
pub fn all_passed(results: &[CheckResult]) -> bool {
    results.iter().all(|r| r.status != Status::Failed)
}

fn audits(r: &CheckResult) -> String {
    if r.check.audits.is_empty() {
        "—".into()
    } else {
        r.check.audits.join(",")
    }
}

fn corrected(r: &CheckResult) -> String {
    r.max_corrected.map(fmt_err).unwrap_or_else(|| "—".into())
}

/// `N exact, N erratum, [N clarification, N refuted claim, N extraction suspect,] N failed`: the count of each
/// reported status (the kinds of reproduced errata apart).
pub fn summary(results: &[CheckResult]) -> String {
    let count = |label: &str| results.iter().filter(|r| r.label() == label).count();
    let mut parts = vec![
        format!("{} exact", count("exact")),
        format!("{} erratum", count("erratum")),
    ];
    for kind in ["clarification", "refuted claim", "extraction suspect"] {
        let n = count(kind);
        if n > 0 {
            parts.push(format!("{n} {kind}"));
        }
    }
    parts.push(format!("{} failed", count("failed")));
    parts.join(", ")
}

/// A fixed-width text table.
/// The profile of a timed run ([`crate::check::run_checks_timed`]): the wall times of the
/// sample set's construction and of the checks, then every check's thread time (wall time
/// inside its evaluations, summed over threads: on a loaded machine it includes the time a
/// thread waited for a core, so read the shares, not the seconds), largest first,
/// with its share and per-input cost, and the shares grouped by the check id's prefix (the
/// module: `flutter`, `zhu`, …). Lines for stderr, so the report on stdout is unchanged.
pub fn timings(results: &[CheckResult], setup: Duration, wall: Duration) -> Vec<String> {
    let total: f64 = results.iter().map(|r| r.cpu.as_secs_f64()).sum();
    let share = |t: f64| if total > 0.0 { 100.0 * t / total } else { 0.0 };
    let mut out = vec![format!(
        "timings: sample set {:.2} s wall; checks {:.2} s wall, {:.2} s thread time over {} threads",
        setup.as_secs_f64(),
        wall.as_secs_f64(),
        total,
        rayon::current_num_threads()
    )];
    let mut groups: std::collections::BTreeMap<&str, f64> = std::collections::BTreeMap::new();
    for r in results {
        let g = r.check.id.split('.').next().unwrap_or(r.check.id);
        *groups.entry(g).or_default() += r.cpu.as_secs_f64();
    }
    let mut groups: Vec<(&str, f64)> = groups.into_iter().collect();
    groups.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(b.0)));
    out.push("timings: by module (thread s, share)".to_string());
    for (g, t) in &groups {
        out.push(format!("  {g:<16} {t:>8.3} s  {:>5.1} %", share(*t)));
    }
    let mut rows: Vec<&CheckResult> = results.iter().collect();
    rows.sort_by(|a, b| b.cpu.cmp(&a.cpu).then(a.check.id.cmp(b.check.id)));
    out.push("timings: by check (thread s, share, µs per input)".to_string());
    for r in rows {
        let t = r.cpu.as_secs_f64();
        let per = if r.points + r.skipped > 0 {
            1e6 * t / (r.points + r.skipped) as f64
        } else {
            0.0
        };
        out.push(format!(
            "  {:<40} {t:>8.3} s  {:>5.1} %  {per:>9.2} µs",
            r.check.id,
            share(t)
        ));
    }
    out
}

pub fn text(results: &[CheckResult], seed: u64) -> String {
    let mut out = String::new();
    out.push_str(&format!(
        "skewwind audit — {} checks, seed {seed}\n\n",
        results.len()
    ));
    let w = results
        .iter()
        .map(|r| r.check.id.len())
        .max()
        .unwrap_or(8)
        .max(8);
    out.push_str(&format!(
        "{:<w$}  {:<16}  {:>9}  {:>9}  {:>7}  {:>7}  {:<9}  {:<8}  compares\n",
        "check", "audits", "max err", "corrected", "points", "skipped", "inputs", "status"
    ));
    for r in results {
        out.push_str(&format!(
            "{:<w$}  {:<16}  {:>9}  {:>9}  {:>7}  {:>7}  {:<9}  {:<8}  {}\n",
            r.check.id,
            audits(r),
            fmt_err(r.max_printed),
            corrected(r),
            r.points,
            r.skipped,
            r.check.run.label(),
            r.label(),
            r.check.compares
        ));
        for e in r.errors.iter().take(3) {
            out.push_str(&format!("{:<w$}  error: {e}\n", ""));
        }
        if r.status == Status::Failed {
            if let Some(wst) = &r.worst {
                out.push_str(&format!("{:<w$}  worst at {wst}\n", ""));
            }
        }
    }
    out.push_str(&format!("\n{}\n", summary(results)));
    out
}

/// A number for JSON: finite values as they are, non-finite ones as `null` (JSON has no
/// infinity; the display string beside it says `inf` or `NaN`).
fn json_number(x: f64) -> serde_json::Value {
    if x.is_finite() {
        json!(x)
    } else {
        serde_json::Value::Null
    }
}

/// The status of a result as JSON reports it: `exact`, `failed`, or the kind of the
/// reproduced discrepancy (`erratum`, `clarification`, `refuted-claim`,
/// `extraction-suspect`).
pub fn status_key(r: &CheckResult) -> &'static str {
    match (r.status, r.check.erratum) {
        (Status::Erratum, Some(e)) => match e.kind {
            ErratumKind::Erratum => "erratum",
            ErratumKind::Clarification => "clarification",
            ErratumKind::RefutedClaim => "refuted-claim",
            ErratumKind::ExtractionSuspect => "extraction-suspect",
        },
        (Status::Exact, _) => "exact",
        _ => "failed",
    }
}

/// The statuses of [`status_key`], in report order.
pub const STATUS_KEYS: [&str; 6] = [
    "exact",
    "erratum",
    "clarification",
    "refuted-claim",
    "extraction-suspect",
    "failed",
];

/// JSON: `{"seed", "mean_wind_points", "draws", "checks": [...], "summary"}`, the schema of
/// `docs/schema/audit.schema.json`. `max_error` is a number (`null` if infinite or NaN):
/// values below 1e-14 are rounding and differ across platforms, so compare
/// `max_error_display` (two significant digits, `< 1e-14` below) for reproducible output.
pub fn json(results: &[CheckResult], seed: u64) -> serde_json::Value {
    let checks: Vec<_> = results
        .iter()
        .map(|r| {
            json!({
                "id": r.check.id,
                "source": r.check.source,
                "audits": r.check.audits,
                "uses": r.check.uses,
                "inputs": r.check.run.label(),
                "compares": r.check.compares,
                "measure": r.check.measure.label(),
                "tolerance": r.check.tolerance,
                "max_error": json_number(r.max_printed),
                "max_error_display": fmt_err(r.max_printed),
                "max_error_corrected": r.max_corrected.map(json_number),
                "max_error_corrected_display": r.max_corrected.map(fmt_err),
                "points": r.points,
                "skipped": r.skipped,
                "status": status_key(r),
                "erratum": r.check.erratum.map(|e| e.id),
                "errors": r.errors,
            })
        })
        .collect();
    let mut summary = serde_json::Map::new();
    for key in STATUS_KEYS {
        let n = results.iter().filter(|r| status_key(r) == key).count();
        summary.insert(key.replace('-', "_"), json!(n));
    }
    let inputs = |kind: &str| {
        results
            .iter()
            .filter(|r| r.check.run.label() == kind)
            .map(|r| r.points + r.skipped)
            .max()
            .unwrap_or(0)
    };
    json!({
        "seed": seed,
        "mean_wind_points": inputs("mean-wind"),
        "draws": inputs("draws"),
        "checks": checks,
        "summary": summary,
    })
}

/// The formulations page of the book: every formulation of [`crate::formulation::ALL`]
/// with what it is and what it provides, and its checks' results.
/// Free text as one Markdown table cell: `|` would end the cell and `<…>` would open an HTML
/// tag (the consultancy's ids `S<section>-<k>`), so both are escaped.
fn md_cell(text: &str) -> String {
    text.replace('|', "\\|")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

pub fn formulations_markdown(results: &[CheckResult]) -> String {
    use crate::formulation::{CoefficientInput, SelfExcited, ALL};
    let mut out = String::from(
        "<!-- generated by `skewwind book-pages`; do not edit by hand -->\n\n# Formulations\n\n\
         Every formulation of the list `formulation::ALL`, as `skewwind formulations` prints it. Each \
         takes the element's mean wind (β, θ, U) in its Ls system and Ls coefficients, and gives \
         forces in Gw, so they compare entry by entry. *Printed* lists the linear forms its source \
         prints (the others are reported as `null` with the reason); *checks* counts its audit \
         checks by status.\n\n\
         | id | title | source | native system | coefficients | self-excited forces | printed | checks |\n\
         |---|---|---|---|---|---|---|---|\n",
    );
    for f in ALL {
        let i = f.info();
        let e = i.equations;
        let printed: Vec<String> = [
            ("A_b", e.a_b),
            ("A_Δ", e.a_delta),
            ("A_Δ̇", e.a_deltadot),
            ("flutter derivatives", e.flutter),
        ]
        .iter()
        .filter(|(_, eq)| !eq.is_empty())
        .map(|(what, eq)| format!("{what} ({eq})"))
        .collect();
        let ids: Vec<&str> = f.checks().iter().map(|c| c.id).collect();
        let mine: Vec<&CheckResult> = results
            .iter()
            .filter(|r| ids.contains(&r.check.id))
            .collect();
        let mut counts = Vec::new();
        for key in STATUS_KEYS {
            let n = mine.iter().filter(|r| status_key(r) == key).count();
            if n > 0 {
                counts.push(format!("{n} {key}"));
            }
        }
        out.push_str(&format!(
            "| `{}`{} | {} | {} | {} | {} | {} | {} | {} |\n",
            i.id,
            i.variant_of
                .map(|v| format!(" (variant of `{v}`)"))
                .unwrap_or_default(),
            md_cell(i.title),
            md_cell(i.citation),
            md_cell(i.native_system),
            match i.coefficients {
                CoefficientInput::Bivariate => "bivariate Ls model",
                CoefficientInput::Curves2D => "β = 0 curves of any model",
            },
            match i.self_excited {
                SelfExcited::Modelled => "modelled".to_string(),
                SelfExcited::Neglected(why) => md_cell(&format!("neglected: {why}")),
            },
            if printed.is_empty() {
                "none".to_string()
            } else {
                printed.join("; ")
            },
            if counts.is_empty() {
                "—".to_string()
            } else {
                counts.join(", ")
            },
        ));
    }
    out.push_str("\n## Domains and exact references\n\n");
    for f in ALL {
        let i = f.info();
        out.push_str(&format!(
            "- **`{}`** — domain: {}. Exact reference of its linear forms: {}.\n",
            i.id, i.domain, i.reference
        ));
    }
    out
}

/// The rustdoc page of a code path relative to the crate's doc root: `a::b::f` →
/// `a/b/fn.f.html`; a method `a::Type::m` → `a/struct.Type.html#method.m` (the book build
/// checks every such link, so an enum method would fail loudly, not silently).
pub fn rustdoc_path(p: &str) -> String {
    let segs: Vec<&str> = p.split("::").collect();
    let (last, init) = segs.split_last().map_or((p, &[][..]), |(l, i)| (*l, i));
    match init.split_last() {
        Some((ty, module)) if ty.starts_with(|c: char| c.is_ascii_uppercase()) => {
            let dir: String = module.iter().map(|m| format!("{m}/")).collect();
            format!("{dir}struct.{ty}.html#method.{last}")
        }
        _ => {
            let dir: String = init.iter().map(|m| format!("{m}/")).collect();
            let constant = last
                .chars()
                .all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == '_');
            let kind = if constant { "constant" } else { "fn" };
            format!("{dir}{kind}.{last}.html")
        }
    }
}

/// The book anchor of a check id (mdBook anchors allow letters, digits, `_` and `-`).
pub fn anchor(id: &str) -> String {
    id.replace('.', "-")
}

/// Markdown: the audit results page of the derivation book, with one anchored section per
/// check so that pages can include their check's current result.
pub fn markdown(results: &[CheckResult], seed: u64) -> String {
    let mut out = String::from(
        "<!-- generated by `skewwind audit --format md`; do not edit by hand -->\n\n# Audit results\n\n",
    );
    out.push_str(&format!(
        "Every check evaluated at the audit's fixed sample set (seed {seed}): special points \
         β ∈ {{0°, ±90°, 180°, 45°, −135°}} × θ ∈ {{0°, ±80°, 7°}} with random smooth models and the \
         example model, then random (β, θ, U, model) points over β ∈ ]−180°, 180°], θ ∈ [−80°, 80°], \
         U ∈ [1, 80] m/s. Errors below 1e-14 print as `< 1e-14`. How errors are measured and why the \
         tolerances are what they are: [the audit method](../audit-method.md).\n\n"
    ));
    out.push_str(&format!(
        "**{} checks: {}.**\n\n",
        results.len(),
        summary(results)
    ));
    let header = "| check | audits | uses | compares | measure | tolerance | max error | corrected | points | skipped | inputs | status |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    // `link`: whether the id links to its section (not inside included blocks, whose
    // relative links would break on the including page).
    let row = |r: &CheckResult, link: bool| {
        let id = if link {
            format!("[`{}`](#{})", r.check.id, anchor(r.check.id))
        } else {
            format!("`{}`", r.check.id)
        };
        format!(
            "| {id} | {} | {} | {} | {} | {:.0e} | {} | {} | {} | {} | {} | **{}** |\n",
            r.check.audits.join(", "),
            r.check.uses.join(", "),
            r.check.compares.replace('|', "\\|"),
            r.check.measure.label(),
            r.check.tolerance,
            fmt_err(r.max_printed),
            corrected(r),
            r.points,
            r.skipped,
            r.check.run.label(),
            r.label()
        )
    };
    out.push_str(header);
    for r in results {
        out.push_str(&row(r, true));
    }
    out.push_str("\n## Per check\n");
    for r in results {
        let a = anchor(r.check.id);
        out.push_str(&format!(
            "\n### {} {{#{a}}}\n\n<!-- ANCHOR: {a} -->\n",
            r.check.id
        ));
        out.push_str(header);
        out.push_str(&row(r, false));
        out.push_str(&format!("<!-- ANCHOR_END: {a} -->\n"));
        let code: Vec<String> = r
            .check
            .code
            .iter()
            .map(|p| format!("[`{p}`](../api/skewwind/{})", rustdoc_path(p)))
            .collect();
        out.push_str(&format!("\nCode: {}.\n", code.join(", ")));
        if let Some(e) = r.check.erratum {
            out.push_str(&format!("Erratum: [`{}`](errata.md#{}).\n", e.id, e.id));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::rustdoc_path;

    #[test]
    fn rustdoc_paths_of_functions_and_methods() {
        assert_eq!(rustdoc_path("frames::t_ls_gw"), "frames/fn.t_ls_gw.html");
        assert_eq!(
            rustdoc_path("bridge::damping::Rayleigh::from_periods"),
            "bridge/damping/struct.Rayleigh.html#method.from_periods"
        );
        assert_eq!(rustdoc_path("top"), "fn.top.html");
        assert_eq!(
            rustdoc_path("windtunnel::fit::TABLE20"),
            "windtunnel/fit/constant.TABLE20.html"
        );
    }
}
