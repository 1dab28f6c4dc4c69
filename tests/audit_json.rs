//! The audit's JSON report: it validates against the documented schema
//! (`docs/schema/audit.schema.json`), counts clarifications and refuted claims apart from
//! errata, and gives the errors as numbers beside their display strings.

use skewwind::audit::{self, report, SampleSet};

fn schema() -> serde_json::Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/schema/audit.schema.json"
    ))
    .expect("schema file");
    serde_json::from_str(&text).expect("schema is JSON")
}

fn report_json() -> serde_json::Value {
    let set = SampleSet::new(7, 10).unwrap();
    let results = audit::run_all(&set);
    report::json(&results, 7)
}

#[test]
fn the_report_validates_against_the_schema() {
    let v = report_json();
    let validator = jsonschema::validator_for(&schema()).expect("a valid schema");
    let errors: Vec<String> = validator.iter_errors(&v).map(|e| e.to_string()).collect();
    assert!(errors.is_empty(), "{errors:#?}");
}

#[test]
fn a_report_that_breaks_the_schema_is_caught() {
    let validator = jsonschema::validator_for(&schema()).expect("a valid schema");
    let mut v = report_json();
    v["checks"][0]["status"] = serde_json::json!("bogus");
    assert!(!validator.is_valid(&v));
    let mut v = report_json();
    v["checks"][0]["max_error"] = serde_json::json!("< 1e-14");
    assert!(!validator.is_valid(&v));
    let mut v = report_json();
    v["summary"]["clarifications"] = serde_json::json!(1);
    assert!(!validator.is_valid(&v));
}

#[test]
fn clarifications_are_counted_apart_from_errata() {
    let set = SampleSet::new(7, 10).unwrap();
    let results = audit::run_all(&set);
    let v = report::json(&results, 7);
    let text = report::summary(&results);
    let n = |k: &str| v["summary"][k].as_u64().unwrap();
    assert!(n("clarification") >= 1, "{text}");
    assert!(
        text.contains(&format!("{} erratum", n("erratum"))),
        "{text}"
    );
    assert!(
        text.contains(&format!("{} clarification", n("clarification"))),
        "{text}"
    );
    let total: u64 = [
        "exact",
        "erratum",
        "clarification",
        "refuted_claim",
        "failed",
    ]
    .iter()
    .map(|k| n(k))
    .sum();
    assert_eq!(total as usize, results.len());
    // each check's status agrees with the text table's label
    for (c, r) in v["checks"].as_array().unwrap().iter().zip(&results) {
        assert_eq!(c["status"].as_str().unwrap().replace('-', " "), r.label());
        let e = c["max_error"].as_f64().unwrap();
        assert_eq!(e, r.max_printed);
    }
    assert_eq!(v["draws"].as_u64().unwrap() as usize, set.draws.len());
    assert_eq!(
        v["mean_wind_points"].as_u64().unwrap() as usize,
        set.samples.len()
    );
}

/// Every register entry states whether a mark lost in the PDF extraction could explain it
/// ([`audit::Extraction`]), and the kind agrees: `extraction-suspect` exactly when a lost
/// mark could and the text cannot rule it out; an erratum only when it is not a mark or
/// the extraction keeps the same kind of mark nearby.
#[test]
fn every_register_entry_states_its_extraction_case() {
    let mut errata = 0;
    for c in audit::registry::all() {
        let Some(e) = c.erratum else { continue };
        assert!(!e.extraction.why().is_empty(), "{}", e.id);
        match (e.kind, e.extraction) {
            (audit::ErratumKind::ExtractionSuspect, audit::Extraction::Suspect(_)) => {}
            (audit::ErratumKind::ExtractionSuspect, x) | (_, x @ audit::Extraction::Suspect(_)) => {
                panic!("{}: kind {:?} with extraction case {x:?}", e.id, e.kind)
            }
            (audit::ErratumKind::Erratum, _) => errata += 1,
            (_, audit::Extraction::NotAMark(_)) => {}
            (k, x) => panic!("{}: a {k:?} is not a mark, found {x:?}", e.id),
        }
    }
    assert!(errata >= 15, "{errata}");
}

fn suspect_run() -> skewwind::Result<audit::Measured> {
    Ok(audit::Measured {
        printed: 0.3,
        corrected: Some(0.0),
    })
}

static SUSPECT: audit::Erratum = audit::Erratum {
    id: "test-suspect",
    kind: audit::ErratumKind::ExtractionSuspect,
    source: "costa2023",
    equation: "188",
    entry: "a test entry",
    printed: "x",
    derived: "x²",
    evidence: "a test",
    extraction: audit::Extraction::Suspect("a lost exponent; nothing nearby rules it out"),
};

static SUSPECT_CHECK: audit::Check = audit::Check {
    id: "test.suspect",
    source: "costa2023",
    audits: &["188"],
    uses: &[],
    compares: "a test",
    measure: audit::Measure::Relative,
    tolerance: 1e-10,
    erratum: Some(&SUSPECT),
    code: &[],
    run: audit::Run::Once(suspect_run),
};

/// A reproduced extraction suspect is reported as such, does not fail the audit, gives
/// its equation the register status "extraction suspect", and its register entry says
/// to check the typeset PDF.
#[test]
fn an_extraction_suspect_does_not_fail_the_audit() {
    let results = audit::run_checks(&[&SUSPECT_CHECK], &[], &[]);
    assert_eq!(results[0].status, audit::Status::Erratum);
    assert_eq!(report::status_key(&results[0]), "extraction-suspect");
    assert!(report::all_passed(&results));
    assert_eq!(
        report::summary(&results),
        "0 exact, 0 erratum, 1 extraction suspect, 0 failed"
    );
    let v = report::json(&results, 1);
    assert_eq!(v["summary"]["extraction_suspect"], 1);
    assert_eq!(v["summary"]["erratum"], 0);
    let validator = jsonschema::validator_for(&schema()).expect("a valid schema");
    assert!(validator.is_valid(&v));
    let inv = audit::register::inventory().unwrap();
    let eq = inv
        .iter()
        .find(|e| e.source == "costa2023" && e.id == "188")
        .unwrap();
    assert_eq!(
        audit::register::status_of(eq, &results).0,
        audit::register::EqStatus::ExtractionSuspect
    );
    let page = audit::register::errata_markdown(&results).unwrap();
    assert!(page.contains("## Extraction suspects"), "{page}");
    assert!(page.contains("**Action**: check against the typeset PDF"));
}
