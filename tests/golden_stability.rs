//! The stability golden table (issue 15 item 4): critical U at 4 directions × 3 variants
//! on the Bjørnafjord model, each number also checked by the independent damping trace
//! (the determinant root followed from the structural root, `stability::trace`).

use faer::c64;
use rayon::prelude::*;
use skewwind::coefficients;
use skewwind::golden;
use skewwind::response::{Aero, BridgeBase, HydroDamping, Variant};
use skewwind::stability::direction::direction_problem;
use skewwind::stability::trace::{follow_root, zero_crossing};

/// Modes of the golden table (the CLI default).
const MODES: usize = skewwind::stability::cli::DEFAULT_MODES;

fn settings() -> insta::Settings {
    let mut s = insta::Settings::clone_current();
    s.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/golden"));
    s.set_prepend_module_to_snapshot(false);
    s
}

fn field<'a>(line: &'a str, key: &str) -> &'a str {
    line.split_whitespace()
        .find_map(|t| t.strip_prefix(&format!("{key}=")))
        .unwrap_or_else(|| panic!("no {key} in {line}"))
}

#[test]
fn golden_critical_speeds_and_their_damping_traces() {
    let base = BridgeBase::thesis(MODES).unwrap();
    let problem = base.problem(HydroDamping { zeta: 0.0 }).unwrap();
    let model = coefficients::load("bjornafjord-constrained").unwrap();
    let text = golden::stability_critical(&problem, model.as_ref()).unwrap();
    let rows: Vec<&str> = text.lines().filter(|l| l.starts_with("dir=")).collect();
    assert_eq!(
        rows.len(),
        golden::STABILITY_DIRECTIONS.len() * golden::STABILITY_VARIANTS.len()
    );
    let f = skewwind::formulation::default_formulation();
    let s = &problem.base.structural;
    rows.par_iter().for_each(|row| {
        let d: f64 = field(row, "dir").parse().unwrap();
        let uc: f64 = field(row, "u_crit").parse().unwrap();
        let mode: usize = field(row, "mode").parse().unwrap();
        assert!(uc > 10.0 && uc < 150.0, "{row}");
        let aero = Aero {
            formulation: f,
            model: model.as_ref(),
            section: Default::default(),
            variant: Variant::parse(field(row, "variant")).unwrap(),
        };
        let (_, qs) = direction_problem(&problem, &aero, d).unwrap();
        // the structural root of the dominant mode (diagonal modal matrices)
        let k = mode - 1;
        let w = s.k[(k, k)].sqrt();
        let z = s.c[(k, k)] / (2.0 * w);
        let l0 = c64::new(-z * w, w * (1.0 - z * z).sqrt());
        let n = 150;
        let us: Vec<f64> = (0..=n).map(|i| 1.03 * uc * i as f64 / n as f64).collect();
        let roots = follow_root(&qs, l0, &us).unwrap();
        let u0 = zero_crossing(&us, &roots).unwrap_or_else(|| panic!("no crossing: {row}"));
        assert!(
            (u0 - uc).abs() < 2e-3 * uc,
            "{row}: damping trace reaches zero at {u0}"
        );
    });
    settings().bind(|| insta::assert_snapshot!("stability_critical", text));
}

#[test]
fn critical_formulations_match_the_golden_speeds() {
    // The committed grids of derivations/stability.md §§ 5–6 (runs of `skewwind stability`):
    // their costa3d rows equal the golden table's 6dof speeds, and zhu's 6dof forces give
    // costa3d's speeds (his matrices are its Jacobians), so the figures and the tables of
    // the page are the checked numbers.
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/derivations/figures/stability");
    let golden = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/golden/stability_critical.snap"
    ))
    .unwrap();
    let read = |name: &str| {
        let csv = std::fs::read_to_string(format!("{dir}/{name}")).unwrap();
        let mut rows = std::collections::HashMap::new();
        for line in csv.lines().skip(1) {
            let c: Vec<&str> = line.split(',').collect();
            rows.insert(
                (c[0].to_string(), c[2].to_string()),
                c[5].parse::<f64>().ok(),
            );
        }
        rows
    };
    // § 6's run carries the same quasi-steady costa3d series
    for name in ["critical_formulations.csv", "critical_flat_plate.csv"] {
        let rows = read(name);
        let mut checked = 0;
        for g in golden.lines().filter(|l| l.contains("variant=6dof ")) {
            let d = field(g, "dir");
            let u: f64 = field(g, "u_crit").parse().unwrap();
            let grid = rows[&("costa3d".to_string(), d.to_string())].unwrap();
            assert!(
                (grid - u).abs() < 1e-4 * u,
                "{name} dir {d}: grid {grid} vs golden {u}"
            );
            checked += 1;
        }
        assert_eq!(checked, 4);
    }
    let rows = read("critical_formulations.csv");
    let mut same = 0;
    for ((f, d), u) in &rows {
        if f == "zhu" {
            let c = rows[&("costa3d".to_string(), d.clone())];
            assert_eq!(*u, c, "zhu vs costa3d at {d}");
            same += 1;
        }
    }
    assert_eq!(same, 38);
}
