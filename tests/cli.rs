//! The `skewwind` binary as a user runs it.

use std::process::Command;

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_skewwind"))
        .args(args)
        .output()
        .expect("binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

const EXAMPLE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/data/coefficients/example.json"
);

#[test]
fn audit_prints_a_passing_table() {
    let (code, out, _) = run(&["audit", "--points", "20"]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("costa3d.A_b_Gw"));
    assert!(out.contains(" 0 failed"));
}

#[test]
fn audit_json_is_parseable_and_deterministic() {
    let (c1, a, _) = run(&["audit", "--points", "10", "--format", "json", "--seed", "7"]);
    let (_, b, _) = run(&["audit", "--points", "10", "--format", "json", "--seed", "7"]);
    assert_eq!(c1, 0);
    assert_eq!(a, b);
    let v: serde_json::Value = serde_json::from_str(&a).unwrap();
    assert_eq!(v["summary"]["failed"], 0);
    assert!(v["checks"].as_array().unwrap().len() >= 13);
}

#[test]
fn audit_timings_go_to_stderr_and_leave_the_report_unchanged() {
    let (c1, plain, e1) = run(&["audit", "--points", "30", "--format", "json", "--seed", "3"]);
    let (c2, timed, e2) = run(&[
        "audit",
        "--points",
        "30",
        "--format",
        "json",
        "--seed",
        "3",
        "--timings",
    ]);
    assert_eq!((c1, c2), (0, 0), "{e2}");
    assert_eq!(plain, timed, "--timings changed the report");
    assert!(!e1.contains("timings:"));
    let lines: Vec<&str> = e2.lines().collect();
    assert!(lines[0].starts_with("timings: sample set "), "{e2}");
    // one line per check in the by-check table, and the shares add up to 100 %
    let v: serde_json::Value = serde_json::from_str(&timed).unwrap();
    let n = v["checks"].as_array().unwrap().len();
    let at = lines
        .iter()
        .position(|l| l.starts_with("timings: by check"))
        .expect("by-check table");
    let rows = &lines[at + 1..];
    assert_eq!(rows.len(), n);
    let total: f64 = rows
        .iter()
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            f[3].parse::<f64>().unwrap()
        })
        .sum();
    assert!(
        (total - 100.0).abs() < 0.05 * n as f64,
        "shares sum to {total}"
    );
    let cpu: Vec<f64> = rows
        .iter()
        .map(|l| l.split_whitespace().nth(1).unwrap().parse().unwrap())
        .collect();
    assert!(
        cpu.windows(2).all(|w| w[0] >= w[1]),
        "not sorted largest first"
    );
    assert!(cpu[0] > 0.0);
}

#[test]
fn matrices_prints_the_documented_object() {
    let (code, out, err) = run(&[
        "matrices",
        "--beta",
        "-41",
        "--theta",
        "3",
        "--u",
        "30",
        "--coefficients",
        EXAMPLE,
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["beta_deg"].as_f64().unwrap(), -41.0);
    for key in ["C_Ls", "C_Ls_dbeta", "C_Ls_dtheta"] {
        assert_eq!(v[key].as_array().unwrap().len(), 6, "{key}");
    }
    let j = v["A_b_Gw_jacobian"].as_array().unwrap();
    let p = v["A_b_Gw_closed_form"].as_array().unwrap();
    assert_eq!(j.len(), 6);
    for (rj, rp) in j.iter().zip(p) {
        let (rj, rp) = (rj.as_array().unwrap(), rp.as_array().unwrap());
        assert_eq!(rj.len(), 3);
        for (x, y) in rj.iter().zip(rp) {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!((x - y).abs() <= 1e-9 * x.abs().max(1.0));
        }
    }
}

#[test]
fn beta_is_wrapped_with_minus_180_to_180() {
    let (code, out, _) = run(&[
        "matrices",
        "--beta",
        "-180",
        "--theta",
        "0",
        "--u",
        "10",
        "--coefficients",
        "example",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["beta_deg"].as_f64().unwrap(), 180.0);
    let (_, out, _) = run(&[
        "matrices",
        "--beta",
        "350",
        "--theta",
        "0",
        "--u",
        "10",
        "--coefficients",
        "example",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!((v["beta_deg"].as_f64().unwrap() + 10.0).abs() < 1e-12);
}

#[test]
fn bad_input_gives_a_clear_error_and_nonzero_exit() {
    let cases: &[(&[&str], &str)] = &[
        (
            &[
                "matrices",
                "--beta",
                "0",
                "--theta",
                "90",
                "--u",
                "10",
                "--coefficients",
                "example",
            ],
            "inclination",
        ),
        (
            &[
                "matrices",
                "--beta",
                "0",
                "--theta",
                "0",
                "--u",
                "0",
                "--coefficients",
                "example",
            ],
            "must be positive",
        ),
        (
            &[
                "matrices",
                "--beta",
                "NaN",
                "--theta",
                "0",
                "--u",
                "10",
                "--coefficients",
                "example",
            ],
            "not a finite",
        ),
        (
            &[
                "matrices",
                "--beta",
                "0",
                "--theta",
                "0",
                "--u",
                "10",
                "--coefficients",
                "/nonexistent.json",
            ],
            "nonexistent",
        ),
        (
            &[
                "matrices",
                "--beta",
                "0",
                "--theta",
                "0",
                "--u",
                "10",
                "--coefficients",
                "example",
                "--rho",
                "-1",
            ],
            "rho",
        ),
        (&["audit", "--bogus"], "unexpected argument"),
    ];
    for (args, needle) in cases {
        let (code, out, err) = run(args);
        assert_ne!(code, 0, "{args:?}: {out}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

#[test]
fn malformed_coefficient_file_names_the_problem() {
    let dir = std::env::temp_dir().join(format!("skewwind-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("bad.json");
    std::fs::write(&f, r#"{"system": "Ls", "components": {"Cx": [[0, 0, 1]]}}"#).unwrap();
    let (code, _, err) = run(&[
        "matrices",
        "--beta",
        "0",
        "--theta",
        "0",
        "--u",
        "10",
        "--coefficients",
        f.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("missing component \"Cy\""), "{err}");
}

#[test]
fn table_command_prints_the_golden_text() {
    let (code, out, _) = run(&["table", "a-b-gw"]);
    assert_eq!(code, 0);
    let m = skewwind::coefficients::Polynomial::example().unwrap();
    let expected = skewwind::golden::a_b_gw_table(
        skewwind::formulation::default_formulation(),
        &m,
        skewwind::formulation::Section::default(),
    )
    .unwrap();
    assert_eq!(out, expected);
}

#[test]
fn matrices_and_flutter_take_a_formulation() {
    let (code, out, err) = run(&[
        "matrices",
        "--beta",
        "30",
        "--theta",
        "2",
        "--u",
        "30",
        "--coefficients",
        "bjornafjord-constrained",
        "--formulation",
        "cosine",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["formulation"], "cosine");
    assert_eq!(v["A_b_Gw_jacobian"].as_array().unwrap().len(), 6);
    assert!(v["flutter_derivatives"]["P1"]["closed_form"].is_number());
    // the default is costa3d, and the two differ (the cosine rule drops Cx, Cry, Crz)
    let (_, out3d, _) = run(&[
        "matrices",
        "--beta",
        "30",
        "--theta",
        "2",
        "--u",
        "30",
        "--coefficients",
        "bjornafjord-constrained",
    ]);
    let v3: serde_json::Value = serde_json::from_str(&out3d).unwrap();
    assert_eq!(v3["formulation"], "costa3d");
    assert_ne!(v3["A_b_Gw_jacobian"], v["A_b_Gw_jacobian"]);
    let (code, out, err) = run(&[
        "flutter",
        "--coefficients",
        "bjornafjord-constrained",
        "--theta",
        "0",
        "--formulation",
        "cosine",
        "--beta-step",
        "45",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("formulation cosine"), "{out}");
    assert_eq!(out.lines().filter(|l| !l.starts_with('#')).count(), 1 + 5);
}

#[test]
fn an_unknown_formulation_is_an_error_that_lists_the_valid_ones() {
    let (code, _, err) = run(&[
        "matrices",
        "--beta",
        "0",
        "--theta",
        "0",
        "--u",
        "30",
        "--coefficients",
        "example",
        "--formulation",
        "costa4d",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("unknown formulation \"costa4d\""), "{err}");
    assert!(err.contains("costa3d") && err.contains("cosine"), "{err}");
    let (code, _, err) = run(&[
        "flutter",
        "--coefficients",
        "bjornafjord-cosine",
        "--theta",
        "0",
        "--formulation",
        "cosine",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("already cosine-mapped"), "{err}");
    let (code, out, _) = run(&["formulations"]);
    assert_eq!(code, 0);
    for id in skewwind::formulation::ids() {
        assert!(out.contains(id), "{out}");
    }
}

#[test]
fn nonlinearity_map_text_csv_json_and_svg() {
    let base = [
        "nonlinearity",
        "--formulation",
        "costa3d,cosine",
        "--coefficients",
        "example",
        "--beta-step",
        "90",
        "--theta-step",
        "10",
    ];
    let (code, out, err) = run(&base);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("# costa3d with") && out.contains("# cosine with"),
        "{out}"
    );
    assert!(out.contains("\nf_Xu ") && out.contains("\nD "), "{out}");
    let mut csv = base.to_vec();
    csv.extend(["--format", "csv"]);
    let (code, out, _) = run(&csv);
    assert_eq!(code, 0);
    // Header once; 2 formulations × 4 β × 3 θ cells × 9 components.
    assert_eq!(out.lines().count(), 1 + 2 * 4 * 3 * 9, "{out}");
    assert_eq!(
        out.lines()
            .filter(|l| l.starts_with("formulation,"))
            .count(),
        1
    );
    let mut json = base.to_vec();
    json.extend(["--format", "json"]);
    let (code, out, _) = run(&json);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v.as_array().unwrap().len(), 2);
    let dir = std::env::temp_dir().join(format!("skewwind-nl-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    let mut svg = base.to_vec();
    svg.extend(["--format", "svg", "--out", d]);
    let (code, out, err) = run(&svg);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().count(), 4, "{out}");
    for l in out.lines() {
        let p = l.trim_start_matches("wrote ");
        let text = std::fs::read_to_string(p).unwrap();
        assert!(text.starts_with("<svg") && text.contains("<rect"), "{p}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn nonlinearity_girder_and_bad_input() {
    let (code, out, err) = run(&[
        "nonlinearity",
        "--formulation",
        "costa3d",
        "--what",
        "girder",
        "--directions",
        "280",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("direction 280:"), "{out}");
    for bad in [
        vec!["nonlinearity", "--iu", "-0.1"],
        vec!["nonlinearity", "--iv", "nan"],
        vec!["nonlinearity", "--formulation", "nope"],
        vec!["nonlinearity", "--format", "svg"],
        vec!["nonlinearity", "--what", "threshold", "--format", "csv"],
        vec!["nonlinearity", "--beta-step", "0"],
        vec!["nonlinearity", "--u", "0"],
        vec!["nonlinearity", "--what", "girder", "--directions", "400"],
        vec!["nonlinearity", "--coefficients", "no-such-model"],
    ] {
        let (code, _, err) = run(&bad);
        assert_eq!(code, 2, "{bad:?}: {err}");
        assert!(err.starts_with("error:"), "{bad:?}: {err}");
    }
}

#[test]
fn the_approaches_on_the_command_line() {
    let m = |f: &str, beta: &str| {
        run(&[
            "matrices",
            "--beta",
            beta,
            "--theta",
            "2",
            "--u",
            "30",
            "--coefficients",
            "bjornafjord-constrained",
            "--formulation",
            f,
        ])
    };
    // Every formulation named in issue 12 is accepted by matrices.
    for f in [
        "costa3d",
        "zhu",
        "consultancy",
        "normal",
        "costa2d",
        "costa2d1d",
        "cosine",
    ] {
        let beta = if f == "normal" { "180" } else { "30" };
        let (code, out, err) = m(f, beta);
        assert_eq!(code, 0, "{f}: {err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["formulation"], f);
    }
    // normal off its domain: a clear error naming the point, exit 2.
    let (code, _, err) = m("normal", "30");
    assert_eq!(code, 2);
    assert!(
        err.contains("beta = 30 deg") && err.contains("β = 0° or 180°"),
        "{err}"
    );
    // costa2d in the band: flagged, printed forms null with the reason.
    let (code, out, err) = m("costa2d", "85");
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["flags"]["in_band"]
        .as_str()
        .unwrap()
        .contains("band rule"));
    assert!(v["A_b_Gw_closed_form"].is_null());
    assert!(v["notes"]["A_b_Gw_closed_form"]
        .as_str()
        .unwrap()
        .contains("band"));
    // flutter with normal: the rows at 0 and 180 deg only, and why.
    let (code, out, err) = run(&[
        "flutter",
        "--coefficients",
        "bjornafjord-constrained",
        "--theta",
        "0",
        "--formulation",
        "normal",
    ]);
    assert_eq!(code, 0, "{err}");
    let rows: Vec<&str> = out
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .collect();
    assert_eq!(rows.len(), 2, "{out}");
    assert!(
        rows[0].starts_with("0,") && rows[1].starts_with("180,"),
        "{out}"
    );
    let why: Vec<&str> = out.lines().filter(|l| l.contains("left out")).collect();
    assert_eq!(why.len(), 1, "{out}");
    assert!(
        why[0].contains("(35 of the grid)") && why[0].contains("β = 0° or 180°"),
        "{out}"
    );
    // the 2D formulations' flutter tables mark the band.
    let (code, out, _) = run(&[
        "flutter",
        "--coefficients",
        "example",
        "--theta",
        "0",
        "--formulation",
        "costa2d",
    ]);
    assert_eq!(code, 0);
    assert!(
        out.contains("# beta = 80, 85, 90, 95, 100 deg flagged in_band"),
        "{out}"
    );
    // costa2d1d refuses a 2D file; the 2D formulations and cosine refuse a cosine file.
    let (code, _, err) = run(&[
        "matrices",
        "--beta",
        "30",
        "--theta",
        "2",
        "--u",
        "30",
        "--coefficients",
        "bjornafjord-2d",
        "--formulation",
        "costa2d1d",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("no axial coefficient"), "{err}");
    for f in ["costa2d", "costa2d1d", "cosine", "normal"] {
        let (code, _, err) = run(&[
            "matrices",
            "--beta",
            "0",
            "--theta",
            "2",
            "--u",
            "30",
            "--coefficients",
            "bjornafjord-cosine",
            "--formulation",
            f,
        ]);
        assert_eq!(code, 2, "{f}");
        assert!(err.contains("cosine-mapped"), "{f}: {err}");
    }
}

#[test]
fn approaches_takes_formulations_and_a_reference() {
    let (code, out, err) = run(&[
        "approaches",
        "--coefficients",
        "bjornafjord-constrained",
        "--beta",
        "30",
        "--theta",
        "2",
        "--formulation",
        "costa2d",
        "--formulation",
        "normal",
        "--formulation",
        "zhu",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.starts_with("# formulations against costa3d at beta = 30 deg"),
        "{out}"
    );
    let costa2d: Vec<&str> = out
        .lines()
        .find(|l| l.starts_with("costa2d,"))
        .unwrap()
        .split(',')
        .collect();
    assert_eq!(costa2d.len(), 7);
    assert!(costa2d[1].parse::<f64>().unwrap() > 0.0);
    assert!(out
        .lines()
        .any(|l| l.starts_with("normal,") && l.contains("outside its domain")));
    assert!(out.lines().any(|l| l.starts_with("zhu,")));
    // the reference against itself is 0.
    let (code, out, _) = run(&[
        "approaches",
        "--coefficients",
        "example",
        "--beta",
        "10",
        "--theta",
        "0",
        "--formulation",
        "cosine",
        "--reference",
        "cosine",
    ]);
    assert_eq!(code, 0);
    assert!(
        out.contains("cosine,0.000e0,0.000e0,0.000e0,0.000e0,0.000e0,"),
        "{out}"
    );
    // the grid statistics (the side-by-side page's table).
    let (code, out, err) = run(&[
        "approaches",
        "--coefficients",
        "example",
        "--formulation",
        "costa2d",
        "--formulation",
        "cosine",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("| model | formulation |"), "{out}");
    assert_eq!(
        out.lines().filter(|l| l.starts_with("| example |")).count(),
        2
    );
    // --beta without --theta is a usage error.
    let (code, _, _) = run(&["approaches", "--coefficients", "example", "--beta", "10"]);
    assert_eq!(code, 2);
}

/// Item 6 of issue 12: `compare` (the entry-by-entry tables) takes the approaches too: normal
/// is `outside` off β = 0°, 180°, and the 2D closed forms are absent (`—`) in the band.
#[test]
fn compare_takes_the_approaches() {
    let (code, out, err) = run(&[
        "compare",
        "--coefficients",
        "example",
        "--formulation",
        "costa3d,normal,costa2d,costa2d1d,cosine",
        "--theta",
        "0",
        "--beta-step",
        "90",
        "--format",
        "csv",
    ]);
    assert_eq!(code, 0, "{err}");
    let header: Vec<&str> = out.lines().next().unwrap().split(',').collect();
    for id in ["normal", "costa2d", "costa2d1d", "cosine"] {
        assert!(header.contains(&format!("{id}.jacobian").as_str()), "{id}");
    }
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let row = |q: &str, beta: &str| -> Vec<String> {
        out.lines()
            .find(|l| l.starts_with(&format!("example,{q},{beta},0,")))
            .unwrap()
            .split(',')
            .map(String::from)
            .collect()
    };
    let r90 = row("kP1", "90");
    assert_eq!(r90[col("normal.jacobian")], "outside");
    assert_eq!(r90[col("costa2d.closed_form")], "—");
    assert_eq!(r90[col("costa2d.jacobian")], "-5.0000000e-1");
    // At β = 0 every approach has costa3d's derivatives (relation (c)).
    let r0 = row("kP1", "0");
    for id in ["normal", "costa2d", "costa2d1d", "cosine"] {
        assert_eq!(r0[col(&format!("{id}.jacobian"))], "-2.0000000e0", "{id}");
        assert_eq!(r0[col(&format!("{id}.jacobian.diff"))], "0", "{id}");
    }
}

/// Help texts tell the truth: every command that takes `--coefficients` lists every
/// built-in model, `matrices --format` offers only formats that work, and the β-step
/// options state where their grid stops.
#[test]
fn help_texts_list_what_works() {
    for cmd in [
        "matrices",
        "flutter",
        "table",
        "compare",
        "approaches",
        "nonlinearity",
        "response",
    ] {
        let (code, out, _) = run(&[cmd, "--help"]);
        assert_eq!(code, 0, "{cmd}");
        assert!(out.contains("--coefficients"), "{cmd}");
        for name in skewwind::coefficients::builtin::NAMES {
            assert!(out.contains(name), "{cmd} --help does not list {name}");
        }
    }
    let (_, out, _) = run(&["matrices", "--help"]);
    let formats: Vec<&str> = out
        .lines()
        .skip_while(|l| !l.contains("--format"))
        .take_while(|l| !l.trim_start().starts_with("--strict"))
        .filter_map(|l| l.trim().strip_prefix("- "))
        .map(|l| l.split(':').next().unwrap().trim())
        .collect();
    assert_eq!(formats, ["json", "csv"], "{out}");
    for f in formats {
        let (code, _, err) = run(&[
            "matrices",
            "--beta",
            "10",
            "--theta",
            "1",
            "--u",
            "20",
            "--coefficients",
            "example",
            "--format",
            f,
        ]);
        assert_eq!(code, 0, "{f}: {err}");
    }
    for cmd in ["flutter", "compare"] {
        let (_, out, _) = run(&[cmd, "--help"]);
        assert!(out.contains("the last step ≤ 180°"), "{cmd}: {out}");
    }
    let (_, out, _) = run(&["matrices", "--help"]);
    for c in ["thesis", "scanlan", "scanlan-wind", "k²", "Ls", "B²"] {
        assert!(out.contains(c), "{c}");
    }
}
