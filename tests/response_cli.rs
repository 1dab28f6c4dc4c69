//! `skewwind response` as a user runs it: bad input gives a clear error (exit 2) before any
//! heavy work where it can, a small run writes its CSVs and SVGs, and a storms file gives
//! one row per storm.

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

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("skewwind-response-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn bad_input_is_a_clear_error() {
    let out = tmp("bad");
    let o = out.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (&["--directions", "360"], "360°)"),
        (&["--directions", "0:361:10"], "<= 360"),
        (&["--directions", "350:10:10"], "range"),
        (&["--directions", "0:360:0"], "step"),
        (&["--directions", "a:b"], "direction"),
        (&["--self-excited", "7dof"], "unknown self-excited variant"),
        (&["--formulation", "nosuch"], "nosuch"),
        (
            &["--formulation", "consultancy", "--self-excited", "6dof"],
            "does not model the self-excited forces",
        ),
        (&["--inclination", "90"], "90"),
        (&["--u", "30", "--z", "250"], "200"),
        (&["--z", "20"], "--z needs --u"),
        (&["--iu", "-0.1"], "intensit"),
        (&["--hydro-damping", "-1"], "--hydro-damping"),
        (&["--modes", "0"], "modes"),
        (&["--threads", "0"], "--threads must be at least 1"),
        (
            &["--coefficients", "/no/such/file.json"],
            "/no/such/file.json",
        ),
        (&["--hydro", "/no/such/hydro.json"], "/no/such/hydro.json"),
        (
            &["--hydro", "/no/such/h.json", "--hydro-damping", "1"],
            "/no/such/h.json",
        ),
    ];
    for (args, want) in cases {
        let mut a = vec!["response", "--out", o];
        a.extend_from_slice(args);
        let (code, so, se) = run(&a);
        assert_eq!(code, 2, "{args:?}: exit {code}\n{so}\n{se}");
        assert!(
            se.to_lowercase().contains(&want.to_lowercase()),
            "{args:?}: stderr does not name \"{want}\":\n{se}"
        );
        assert!(!se.contains("panicked"), "{args:?}: {se}");
    }
}

#[test]
fn a_bad_storms_file_names_the_file_the_line_and_the_column() {
    let out = tmp("storms-bad");
    std::fs::create_dir_all(&out).unwrap();
    let f = out.join("storms.csv");
    std::fs::write(
        &f,
        "id,u_mps,direction_deg,iu\na,30,280,0.12\nb,NaN,280,0.1\n",
    )
    .unwrap();
    let (code, _, se) = run(&[
        "response",
        "--storms",
        f.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{se}");
    assert!(
        se.contains("storms.csv") && se.contains('3') && se.contains("u_mps"),
        "{se}"
    );
    std::fs::write(&f, "id,u_mps,direction_deg,iu\na,30,365,0.12\n").unwrap();
    let (code, _, se) = run(&[
        "response",
        "--storms",
        f.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{se}");
    assert!(se.contains("direction_deg"), "{se}");
}

#[test]
fn too_many_modes_and_a_coarse_grid_are_errors() {
    let out = tmp("modes");
    let o = out.to_str().unwrap();
    let (code, _, se) = run(&[
        "response",
        "--modes",
        "100000",
        "--directions",
        "280",
        "--out",
        o,
    ]);
    assert_eq!(code, 2, "{se}");
    assert!(se.contains("100000"), "{se}");
    let (code, _, se) = run(&[
        "response",
        "--modes",
        "10",
        "--directions",
        "280",
        "--grid",
        "uniform",
        "--bins",
        "16",
        "--self-excited",
        "none",
        "--out",
        o,
    ]);
    assert_eq!(code, 2, "{se}");
    assert!(
        se.contains("cannot resolve the first mode") || se.contains("does not contain"),
        "{se}"
    );
}

#[test]
fn a_small_run_writes_its_tables_and_plots_and_storms_give_one_row_each() {
    let out = tmp("run");
    let o = out.to_str().unwrap();
    let (code, so, se) = run(&[
        "response",
        "--modes",
        "10",
        "--directions",
        "270:300:10",
        "--grid",
        "uniform",
        "--bins",
        "64",
        "--allow-coarse-grid",
        "--out",
        o,
    ]);
    assert_eq!(code, 0, "{so}\n{se}");
    for f in [
        "run.json",
        "max_sigma.csv",
        "max_sigma.svg",
        "max_sigma_polar.svg",
        "sigma_270.csv",
        "sigma_280.svg",
        "sigma_290.csv",
        "modal_280.csv",
    ] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    let max = std::fs::read_to_string(out.join("max_sigma.csv")).unwrap();
    assert_eq!(max.lines().count(), 4, "{max}");
    let sig = std::fs::read_to_string(out.join("sigma_280.csv")).unwrap();
    assert_eq!(sig.lines().count(), 202);
    // storms: one (U, direction, I_u) triple per row, in one run
    let sf = out.join("storms_in.csv");
    std::fs::write(
        &sf,
        "id,u_mps,direction_deg,iu\nweak,20,280,0.1\nstrong,40,280,0.15\nskew,33.4,340,0.137\n",
    )
    .unwrap();
    let (code, so, se) = run(&[
        "response",
        "--modes",
        "10",
        "--grid",
        "uniform",
        "--bins",
        "64",
        "--allow-coarse-grid",
        "--storms",
        sf.to_str().unwrap(),
        "--out",
        o,
    ]);
    assert_eq!(code, 0, "{so}\n{se}");
    let st = std::fs::read_to_string(out.join("storms.csv")).unwrap();
    let rows: Vec<&str> = st.lines().collect();
    assert_eq!(rows.len(), 4, "{st}");
    assert!(rows[1].starts_with("weak,") && rows[2].starts_with("strong,"));
    // a stronger storm from the same direction moves the girder more
    let y = |r: &str| -> f64 { r.split(',').nth(11).unwrap().parse().unwrap() };
    assert!(y(rows[2]) > 2.0 * y(rows[1]), "{st}");
}

#[test]
fn a_direction_past_flutter_is_refused_and_allowed_only_flagged() {
    // the constant-hydrodynamics model at 280° (ζ_h = 0) flutters at 30.9 m/s < 33.4 m/s
    let out = tmp("guard");
    let o = out.to_str().unwrap();
    let base = [
        "response",
        "--hydro",
        "constant",
        "--directions",
        "280,340",
        "--modes",
        "40",
        "--out",
        o,
    ];
    let (code, _, se) = run(&base);
    assert_eq!(code, 2, "{se}");
    assert!(se.contains("1 of 2 directions refused"), "{se}");
    assert!(
        se.contains("direction 280° refused") && se.contains("critical speed 30.9"),
        "{se}"
    );
    assert!(!out.join("max_sigma.csv").exists());
    let mut a = base.to_vec();
    a.push("--allow-unstable");
    let (code, so, se) = run(&a);
    assert_eq!(code, 0, "{se}");
    assert!(
        so.contains("[unstable]") && so.contains("stability guard flags"),
        "{so}"
    );
    let csv = std::fs::read_to_string(out.join("max_sigma.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let k = header.iter().position(|c| *c == "stability").unwrap();
    let row = |d: &str| -> Vec<String> {
        csv.lines()
            .find(|l| l.starts_with(d))
            .unwrap()
            .split(',')
            .map(String::from)
            .collect()
    };
    assert_eq!(row("280,")[k], "unstable");
    assert_eq!(row("340,")[k], "near");
    let sig = std::fs::read_to_string(out.join("sigma_280.csv")).unwrap();
    assert!(sig.lines().nth(1).unwrap().ends_with(",unstable"), "{sig}");
    // a storms file: the refused storm is a row of its own, the batch goes on
    std::fs::create_dir_all(&out).unwrap();
    let f = out.join("st.csv");
    std::fs::write(
        &f,
        "id,u_mps,direction_deg,iu\na,33.4,280,0.137\nb,25,280,0.137\n",
    )
    .unwrap();
    let so_dir = out.join("storms");
    let (code, so, se) = run(&[
        "response",
        "--hydro",
        "constant",
        "--storms",
        f.to_str().unwrap(),
        "--z",
        "14.5",
        "--modes",
        "40",
        "--out",
        so_dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{se}");
    assert!(so.contains("1 of 2 storms refused"), "{so}");
    let st = std::fs::read_to_string(so_dir.join("storms.csv")).unwrap();
    let a_row = st.lines().find(|l| l.starts_with("a,")).unwrap();
    let b_row = st.lines().find(|l| l.starts_with("b,")).unwrap();
    assert!(a_row.contains(",refused,"), "{a_row}");
    assert!(
        !b_row.contains("refused") && !b_row.contains(",,"),
        "{b_row}"
    );
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn the_default_frequency_dependent_hydrodynamics_stabilise_280_degrees() {
    // with the BEM database's radiation damping (the default) the same run is not refused,
    // and run.json names the model and the database
    let out = tmp("guard-fd");
    let o = out.to_str().unwrap();
    let (code, so, se) = run(&[
        "response",
        "--directions",
        "280",
        "--modes",
        "40",
        "--out",
        o,
    ]);
    assert_eq!(code, 0, "{so}\n{se}");
    let csv = std::fs::read_to_string(out.join("max_sigma.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let k = header.iter().position(|c| *c == "stability").unwrap();
    let row: Vec<&str> = csv.lines().nth(1).unwrap().split(',').collect();
    assert_ne!(row[k], "unstable", "{csv}");
    let rj: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert_eq!(rj["hydro"]["model"], "frequency-dependent");
    assert_eq!(
        rj["hydro"]["database"],
        "data/bridge/hydro/pontoon_bem.json"
    );
    let _ = std::fs::remove_dir_all(&out);
}
