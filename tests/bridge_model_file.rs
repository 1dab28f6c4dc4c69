//! The bridge model file (issue 17 section 3): the shipped Bjørnafjord model reproduces
//! the compiled-in model exactly, a second model file runs `bridge modes`, malformed files
//! name the file and the field, the reference comparison is optional and flags misses,
//! the mode-shape exports parse, `plot-modes` draws a legend and the torsion, and
//! `bridge calibrate` never overwrites data silently.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use skewwind::bridge::cli::{modes_report, ModesReport, FLAG_MAC, FLAG_REL_ERROR};
use skewwind::bridge::model_file::PROPERTIES_JSON;
use skewwind::bridge::*;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn short_model_path() -> String {
    root()
        .join("data/bridge/examples/short-arc.json")
        .display()
        .to_string()
}

fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("bridge_model_file_{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn skewwind(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_skewwind"))
        .args(args)
        .current_dir(root())
        .output()
        .unwrap()
}

/// The shipped model's 100-mode report (one dense eigen-solution for the file).
fn shipped() -> &'static (BridgeModel, ModesReport) {
    static S: OnceLock<(BridgeModel, ModesReport)> = OnceLock::new();
    S.get_or_init(|| {
        let file = BridgeModelFile::bjornafjord().unwrap();
        let model = file.build(ModelOptions::default()).unwrap();
        let report = modes_report(&model, 100, file.reference.as_ref()).unwrap();
        (model, report)
    })
}

#[test]
fn the_shipped_file_is_the_former_compiled_in_model() {
    let f = BridgeModelFile::bjornafjord().unwrap();
    assert_eq!(f.geometry, GeometryParams::default());
    assert_eq!(f.geometry.arc_length, 5000.0);
    assert_eq!(f.geometry.bridge_height, 14.5);
    assert_eq!(f.hydro, PontoonHydro::calibrated().unwrap());
    // the property objects still deserialise with serde (the former properties.json)
    let serde_props = BridgeProperties::from_json_str(PROPERTIES_JSON, "embedded").unwrap();
    assert_eq!(
        serde_json::to_value(&f.properties.girder).unwrap(),
        serde_json::to_value(&serde_props.girder).unwrap()
    );
    assert_eq!(f.properties.pontoon.mass[4], 252.0e6);
    assert_eq!(f.properties.girder.width, 31.0);
    let r = f.reference.as_ref().unwrap();
    assert_eq!(r.data.frequencies.len(), 100);
    assert_eq!(r.data.n_nodes, 201);
    assert_eq!(r.clusters, vec![(10, 24)]);
    // the same file read from disk, its references resolved beside it
    let disk = BridgeModelFile::from_path(
        &root()
            .join("data/bridge/bjornafjord.json")
            .display()
            .to_string(),
    )
    .unwrap();
    assert_eq!(disk.geometry, f.geometry);
    assert_eq!(disk.hydro, f.hydro);
    assert_eq!(disk.reference.unwrap().data.frequencies, r.data.frequencies);
    // K and M are those of the explicit build from the parts
    let a = f.build(ModelOptions::default()).unwrap();
    let b = BridgeModel::build(
        &GeometryParams::default(),
        serde_props,
        PontoonHydro::calibrated().unwrap(),
        ModelOptions::default(),
    )
    .unwrap();
    assert_eq!(a.k, b.k);
    assert_eq!(a.m, b.m);
}

#[test]
fn the_default_model_gives_todays_frequencies() {
    let text =
        std::fs::read_to_string(root().join("tests/data/bridge_frequencies_before_model_file.txt"))
            .unwrap();
    let before: Vec<f64> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.trim().parse().unwrap())
        .collect();
    assert_eq!(before.len(), 100);
    let (_, r) = shipped();
    for (k, f0) in before.iter().enumerate() {
        let f = r.rows[k].frequency_hz;
        assert!(
            ((f - f0) / f0).abs() <= 1e-12,
            "mode {}: {f} vs {f0} before",
            k + 1
        );
    }
}

#[test]
fn the_comparison_flags_misses_and_mode_68() {
    let (_, r) = shipped();
    assert!(r.comparison.is_some());
    let m68 = &r.rows[67];
    assert_eq!(m68.reference_mode, Some(42));
    assert!((m68.rel_error.unwrap() - 0.5253).abs() < 1e-3);
    assert_eq!(m68.flags, vec!["f".to_string(), "mac".to_string()]);
    let mut unpaired = 0;
    for row in &r.rows {
        // a model mode no reference mode of 1..=100 paired with carries no flag
        let (Some(e), Some(mac)) = (row.rel_error, row.subspace_mac.or(row.mac)) else {
            assert!(row.flags.is_empty());
            unpaired += 1;
            continue;
        };
        assert_eq!(
            row.flags.contains(&"f".to_string()),
            e.abs() > FLAG_REL_ERROR
        );
        assert_eq!(row.flags.contains(&"mac".to_string()), mac < FLAG_MAC);
    }
    assert!(unpaired < 20, "{unpaired}");
    // the first 20 modes meet the done criteria: none is flagged
    assert!(r.rows[..20].iter().all(|row| row.flags.is_empty()));
    let flagged = r.rows.iter().filter(|row| !row.flags.is_empty()).count();
    assert_eq!(flagged, 26);
    let (model, _) = shipped();
    let text = cli::format_report(r, model, cli::Format::Text, false).unwrap();
    assert!(text.starts_with(
        "mode   f [Hz]     T [s]  dom  ref  f_ref [Hz]  err [%]    MAC  subMAC  flag\n"
    ));
    assert!(text.contains("flagged: 26 of 100 modes: "));
    assert!(text.contains("68 (f,mac)"));
    assert!(text.contains("legend: flag: f = |err| > 5 %, mac = MAC < 0.8"));
    let csv = cli::format_report(r, model, cli::Format::Csv, false).unwrap();
    let line68 = csv.lines().nth(68).unwrap();
    assert!(
        line68.starts_with("68,") && line68.ends_with(",f;mac"),
        "{line68}"
    );
}

#[test]
fn a_second_model_file_runs_bridge_modes_without_a_reference() {
    let path = short_model_path();
    let out = skewwind(&[
        "bridge", "modes", "--model", &path, "--n", "12", "--format", "json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["reference"], false);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 12);
    assert!(modes[0].get("reference_mode").is_none());
    assert!(v.get("clusters").is_none());
    // the same model built from its parts in code
    let props = BridgeProperties::thesis().unwrap();
    let model = BridgeModel::build(
        &GeometryParams {
            arc_length: 1000.0,
            ..GeometryParams::default()
        },
        props,
        PontoonHydro::calibrated().unwrap(),
        ModelOptions::default(),
    )
    .unwrap();
    assert_eq!(model.geometry.n_girder_nodes(), 41);
    assert_eq!(model.geometry.n_pontoons(), 9);
    let m = model.modes(12).unwrap();
    for (k, mode) in modes.iter().enumerate() {
        let f = mode["frequency_hz"].as_f64().unwrap();
        assert!(
            (f / m.frequency_hz(k) - 1.0).abs() < 1e-12,
            "mode {k}: {f} vs {}",
            m.frequency_hz(k)
        );
    }
    // a shorter girder is stiffer horizontally: its first mode is far above the 5 km one
    assert!(m.frequency_hz(0) > 5.0 * 0.01005);
    let text = skewwind(&["bridge", "modes", "--model", &path, "--n", "3"]);
    assert!(text.status.success());
    let text = String::from_utf8(text.stdout).unwrap();
    assert!(text.starts_with("mode   f [Hz]     T [s]  dom\n"), "{text}");
    assert!(!text.contains("MAC  "));
    assert!(text.contains("no reference in the model file"));
    let csv = skewwind(&[
        "bridge", "modes", "--model", &path, "--n", "3", "--format", "csv",
    ]);
    let csv = String::from_utf8(csv.stdout).unwrap();
    assert_eq!(
        csv.lines().next(),
        Some("mode,frequency_hz,period_s,dominant_dof")
    );
    assert_eq!(csv.lines().count(), 4);
}

#[test]
fn the_shape_exports_parse_and_carry_the_shapes() {
    let path = short_model_path();
    let file = BridgeModelFile::from_path(&path).unwrap();
    let model = file.build(ModelOptions::default()).unwrap();
    let modes = model.modes(4).unwrap();
    let out = skewwind(&[
        "bridge", "modes", "--model", &path, "--n", "4", "--format", "json", "--shapes",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let sh = &v["shapes"];
    assert_eq!(
        sh["dofs"],
        serde_json::json!(["x", "y", "z", "rx", "ry", "rz"])
    );
    assert_eq!(sh["units"]["rx"], "rad kg^-1/2");
    assert_eq!(sh["node_arc_m"].as_array().unwrap().len(), 41);
    assert_eq!(sh["node_arc_m"][40].as_f64(), Some(1000.0));
    let m = sh["modes"].as_array().unwrap();
    assert_eq!(m.len(), 4);
    for (k, mode) in m.iter().enumerate() {
        let local = model.girder_local_shape(&modes, k);
        for (i, dof) in ["x", "y", "z", "rx", "ry", "rz"].iter().enumerate() {
            let a = mode[*dof].as_array().unwrap();
            assert_eq!(a.len(), 41);
            for (node, x) in a.iter().enumerate() {
                let want = local[node][i];
                let got = x.as_f64().unwrap();
                assert!(
                    (got - want).abs() <= 1e-12 * want.abs().max(1e-30),
                    "{got} {want}"
                );
            }
        }
    }
    let csv = skewwind(&[
        "bridge", "modes", "--model", &path, "--n", "4", "--format", "csv", "--shapes",
    ]);
    assert!(csv.status.success());
    let csv = String::from_utf8(csv.stdout).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("mode,frequency_hz,period_s,node,arc_m,x,y,z,rx,ry,rz")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 4 * 41);
    let r = &rows[41 + 20]; // mode 2, node 20 (mid-span)
    assert_eq!(r[0], 2.0);
    assert_eq!(r[3], 20.0);
    assert_eq!(r[4], 500.0);
    let local = model.girder_local_shape(&modes, 1);
    for i in 0..6 {
        let want = local[20][i];
        assert!((r[5 + i] - want).abs() <= 1e-12 * want.abs().max(1e-30));
    }
    // --shapes with the text table is refused
    let bad = skewwind(&["bridge", "modes", "--model", &path, "--n", "2", "--shapes"]);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--shapes needs --format json"));
}

/// The shipped model's JSON with one edit, parsed with references resolved in data/bridge.
fn edited(edit: impl FnOnce(&mut serde_json::Value)) -> String {
    let mut v: serde_json::Value =
        serde_json::from_str(skewwind::bridge::model_file::BJORNAFJORD_JSON).unwrap();
    edit(&mut v);
    let text = serde_json::to_string(&v).unwrap();
    match BridgeModelFile::from_str_in(&text, "bad-model.json", &root().join("data/bridge")) {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn malformed_model_files_name_the_file_and_the_field() {
    let cases: Vec<(String, &str, &str)> = vec![
        (
            edited(|v| {
                v["geometry"].as_object_mut().unwrap().remove("span");
            }),
            "`geometry.span`",
            "missing",
        ),
        (
            edited(|v| v["girder"]["area"] = "large".into()),
            "`girder.area`",
            "expected a number, found a string",
        ),
        (
            edited(|v| v["version"] = 2.into()),
            "`version`",
            "reads version 1, found 2",
        ),
        (
            edited(|v| v["schema"] = "other".into()),
            "`schema`",
            "expected \"skewwind-bridge-model\"",
        ),
        (
            edited(|v| v["girdr"] = serde_json::json!({})),
            "`girdr`",
            "unknown field",
        ),
        (
            edited(|v| v["pontoon"]["mass"] = serde_json::json!([1.0, 2.0])),
            "`pontoon.mass`",
            "expected 6 numbers",
        ),
        (
            edited(|v| v["pontoon"]["mass"][2] = (-1.0).into()),
            "`pontoon.mass[2]`",
            "must be > 0",
        ),
        (
            edited(|v| v["geometry"]["span"] = 110.0.into()),
            "`geometry`",
            "span 110 is not a whole multiple of the element length 25",
        ),
        (
            edited(|v| v["hydro"]["file"] = "no-such-file.json".into()),
            "`hydro.file`",
            "cannot read",
        ),
        (
            edited(|v| v["geometry"]["arc_length"] = 1000.0.into()),
            "`reference.shapes_csv`",
            "the shapes have 201 girder nodes, the geometry 41",
        ),
        (
            edited(|v| v["reference"]["clusters"] = serde_json::json!([[24, 10]])),
            "`reference.clusters[0]`",
            "1 <= first < last",
        ),
        (
            edited(|v| v["rayleigh"]["period_2"] = 120.0.into()),
            "`rayleigh.period_2`",
            "must differ",
        ),
    ];
    for (msg, field, reason) in &cases {
        assert!(msg.contains("bad-model.json"), "{msg}");
        assert!(msg.contains(field), "{msg} lacks {field}");
        assert!(msg.contains(reason), "{msg} lacks {reason}");
    }
    // not JSON at all: the parser's line and column with the file
    let e = BridgeModelFile::from_str_in("{ \"schema\": ", "broken.json", root())
        .unwrap_err()
        .to_string();
    assert!(e.contains("broken.json") && e.contains("line 1"), "{e}");
    // through the CLI: a clear error, exit 1, no panic
    let dir = tmp("malformed");
    let p = dir.join("m.json");
    std::fs::write(&p, "[1, 2]").unwrap();
    let out = skewwind(&["bridge", "modes", "--model", &p.display().to_string()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("m.json") && err.contains("expected an object"),
        "{err}"
    );
    assert!(!err.contains("panicked"));
}

#[test]
fn plot_modes_draws_a_legend_and_the_torsion() {
    let dir = tmp("plot");
    let d = dir.display().to_string();
    let out = skewwind(&[
        "bridge",
        "plot-modes",
        "--model",
        &short_model_path(),
        "--out",
        &d,
        "--modes",
        "1,3",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(dir.join("mode_003.svg")).unwrap();
    for label in [
        "undeformed girder",
        "pontoons, displaced",
        "torsion rx of the girder",
        "girder torsion rx (local axes)",
        "rx [rad/m]",
    ] {
        assert!(svg.contains(label), "no {label}");
    }
}

#[test]
fn calibrate_never_overwrites_silently() {
    let shipped = root().join("data/bridge/added_mass_calibrated.json");
    let before = std::fs::read(&shipped).unwrap();
    // no --out: refused by the argument parser, nothing written
    let out = skewwind(&["bridge", "calibrate", "--max-iter", "1"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--out"));
    // an existing --out without --overwrite: refused before any work
    let out = skewwind(&[
        "bridge",
        "calibrate",
        "--out",
        "data/bridge/added_mass_calibrated.json",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--overwrite"));
    assert_eq!(std::fs::read(&shipped).unwrap(), before);
    // a model without a reference has nothing to calibrate against
    let dir = tmp("calibrate");
    let target = dir.join("fit.json");
    let t = target.display().to_string();
    let out = skewwind(&[
        "bridge",
        "calibrate",
        "--model",
        &short_model_path(),
        "--out",
        &t,
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("has no `reference`"));
    assert!(!target.exists());
    // with --out: a short model whose reference is its own modes, written there
    let file = BridgeModelFile::from_path(&short_model_path()).unwrap();
    let model = file.build(ModelOptions::default()).unwrap();
    let n = 30;
    let modes = model.modes(n).unwrap();
    let mut freq = String::from("mode,frequency_hz\n");
    let ng = model.geometry.n_girder_nodes();
    let mut shapes = String::from("mode,dof");
    for node in 0..ng {
        shapes.push_str(&format!(",s={}", 25 * node));
    }
    shapes.push('\n');
    for k in 0..n {
        freq.push_str(&format!("{},{:e}\n", k + 1, modes.frequency_hz(k)));
        let t = model.girder_translations(&modes, k);
        for (c, dof) in ["x", "y", "z"].iter().enumerate() {
            shapes.push_str(&format!("{},{dof}", k + 1));
            for node in 0..ng {
                shapes.push_str(&format!(",{:e}", t[3 * node + c]));
            }
            shapes.push('\n');
        }
    }
    std::fs::write(dir.join("f.csv"), freq).unwrap();
    std::fs::write(dir.join("s.csv"), shapes).unwrap();
    std::fs::write(
        dir.join("added_mass.json"),
        skewwind::bridge::hydro::CALIBRATED_JSON,
    )
    .unwrap();
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(short_model_path()).unwrap()).unwrap();
    v["hydro"]["file"] = "added_mass.json".into();
    v["reference"] = serde_json::json!({
        "source": "the model's own modes",
        "frequencies_csv": "f.csv",
        "shapes_csv": "s.csv"
    });
    let mp = dir.join("model.json");
    std::fs::write(&mp, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    let out = skewwind(&[
        "bridge",
        "calibrate",
        "--model",
        &mp.display().to_string(),
        "--n-fit",
        "20",
        "--max-iter",
        "3",
        "--out",
        &t,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains(&format!("wrote {t}")));
    let fit = PontoonHydro::from_path(&t).unwrap();
    assert!(fit.added_mass.iter().all(|a| a.is_finite() && *a > 0.0));
    assert_eq!(std::fs::read(&shipped).unwrap(), before);
    // and a second run onto the same --out is refused without --overwrite
    let again = skewwind(&[
        "bridge",
        "calibrate",
        "--model",
        &mp.display().to_string(),
        "--out",
        &t,
    ]);
    assert_eq!(again.status.code(), Some(2));
}
