//! The `matrices` record (`src/record.rs`): one function per point, batch grids that equal
//! per-point runs, labels and units beside every array key, the sign conventions.

use skewwind::coefficients;
use skewwind::formulation::scanlan::{Convention, NAMES};
use skewwind::formulation::{self, by_id};
use skewwind::record::{self, Point};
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

fn points() -> Vec<Point> {
    let mut v = Vec::new();
    for b in [-150.0, -41.0, 0.0, 35.0, 90.0, 130.0, 180.0] {
        for t in [-4.0, 0.0, 3.0] {
            let mut p = Point::new(b, t, 27.0);
            p.convention = Convention::ScanlanWind;
            v.push(p);
        }
    }
    v
}

#[test]
fn a_grid_equals_per_point_records() {
    let model = coefficients::load("example").unwrap();
    for f in formulation::ALL {
        let pts = points();
        let grid = record::grid(*f, model.as_ref(), &pts);
        assert_eq!(grid.len(), pts.len());
        for (p, g) in pts.iter().zip(grid) {
            let one = record::point(*f, model.as_ref(), p);
            match (one, g) {
                (Ok(a), Ok(b)) => assert_eq!(a, b, "{} at {p:?}", f.info().id),
                (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string()),
                (a, b) => panic!("{}: {:?} vs {:?}", f.info().id, a.is_ok(), b.is_ok()),
            }
        }
    }
}

#[test]
fn the_cli_grid_equals_single_point_runs_and_csv_equals_json() {
    let base = [
        "matrices",
        "--u",
        "30",
        "--coefficients",
        "example",
        "--convention",
        "scanlan",
    ];
    let with = |extra: &[&str]| {
        let mut a: Vec<&str> = base.to_vec();
        a.extend_from_slice(extra);
        let (code, out, err) = run(&a);
        assert_eq!(code, 0, "{a:?}: {err}");
        out
    };
    let grid: serde_json::Value =
        serde_json::from_str(&with(&["--beta", "-40:41:40", "--theta", "1,-2"])).unwrap();
    let grid = grid.as_array().unwrap();
    assert_eq!(grid.len(), 6);
    let mut i = 0;
    for b in ["-40", "0", "40"] {
        for t in ["1", "-2"] {
            let one: serde_json::Value =
                serde_json::from_str(&with(&["--beta", b, "--theta", t])).unwrap();
            assert_eq!(grid[i], one, "point {i}");
            i += 1;
        }
    }
    // A grid file gives the same records, with its own U column.
    let dir = std::env::temp_dir().join(format!("skewwind-record-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("grid.csv");
    std::fs::write(
        &file,
        "theta_deg,beta_deg,U,comment\n1,-40,30,a\n-2,40,30,b\n",
    )
    .unwrap();
    let from_file: serde_json::Value =
        serde_json::from_str(&with(&["--grid", file.to_str().unwrap()])).unwrap();
    assert_eq!(from_file[0], grid[0]);
    assert_eq!(from_file[1], grid[5]);
    // CSV: the same numbers, bit for bit.
    let csv = with(&["--beta", "-40:41:40", "--theta", "1,-2", "--format", "csv"]);
    let mut rdr = csv::Reader::from_reader(csv.as_bytes());
    let header: Vec<String> = rdr.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(header, record::csv_header());
    let rows: Vec<csv::StringRecord> = rdr.records().map(|r| r.unwrap()).collect();
    assert_eq!(rows.len(), 6);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    for (r, j) in rows.iter().zip(grid) {
        let cell = |name: &str| r[col(name)].parse::<f64>().unwrap();
        assert_eq!(cell("C_Ls[Cy]"), j["C_Ls"][1].as_f64().unwrap());
        assert_eq!(
            cell("A_b_Gw_jacobian[rXu,w]").to_bits(),
            j["A_b_Gw_jacobian"][3][2].as_f64().unwrap().to_bits()
        );
        assert_eq!(
            cell("A_deltadot_Gw_jacobian[Zw,Deltadot_rXu]").to_bits(),
            j["A_deltadot_Gw_jacobian"][2][3]
                .as_f64()
                .unwrap()
                .to_bits()
        );
        assert_eq!(
            cell("H3_jacobian").to_bits(),
            j["flutter_derivatives"]["H3"]["jacobian"]
                .as_f64()
                .unwrap()
                .to_bits()
        );
    }
}

#[test]
fn grid_errors_name_the_point_file_and_row() {
    let (code, _, err) = run(&[
        "matrices",
        "--beta",
        "0",
        "--theta",
        "-30:91:30",
        "--u",
        "30",
        "--coefficients",
        "example",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("point 4 (beta = 0 deg, theta = 90 deg"),
        "{err}"
    );
    let base = Point::new(0.0, 0.0, 20.0);
    for (text, needle) in [
        (
            "beta_deg,theta_deg\n0,1\n5,x\n",
            "grid.csv, row 3: theta_deg = \"x\"",
        ),
        (
            "beta_deg,theta_deg\n0,NaN\n",
            "row 2: theta_deg = NaN is not finite",
        ),
        ("beta,theta_deg\n0,1\n", "must have beta_deg and theta_deg"),
        ("beta_deg,theta_deg\n", "no points"),
        ("beta_deg,theta_deg\n0\n", "grid.csv, row 2"),
    ] {
        let e = record::read_grid(text, "grid.csv", &base)
            .unwrap_err()
            .to_string();
        assert!(e.contains(needle), "{text:?}: {e}");
    }
    let p = record::read_grid("beta_deg,theta_deg,U\n10,2,33\n", "g", &base).unwrap();
    assert_eq!((p[0].beta_deg, p[0].theta_deg, p[0].u), (10.0, 2.0, 33.0));
    // A range that is malformed is an error, not an empty grid.
    let (code, _, err) = run(&[
        "matrices",
        "--beta",
        "10:0:5",
        "--theta",
        "0",
        "--u",
        "30",
        "--coefficients",
        "example",
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("--beta \"10:0:5\": the start A must be below"),
        "{err}"
    );
}

/// Every array key has `_labels` and `_units` siblings whose shapes match its data.
#[test]
fn labels_and_units_match_every_array_key() {
    let model = coefficients::load("example").unwrap();
    let rec = record::point(
        by_id("costa3d").unwrap(),
        model.as_ref(),
        &Point::new(30.0, 2.0, 25.0),
    )
    .unwrap();
    let v = serde_json::to_value(&rec).unwrap();
    let obj = v.as_object().unwrap();
    let mut arrays = 0;
    for (key, val) in obj {
        if key.ends_with("_labels") || key.ends_with("_units") {
            continue;
        }
        let is_array = val.is_array() && key != "components";
        let is_closed_null = val.is_null() && key.contains("_Gw_");
        if !(is_array || is_closed_null || key == "flutter_derivatives") {
            continue;
        }
        arrays += 1;
        let labels = &obj[&format!("{key}_labels")];
        let units = &obj[&format!("{key}_units")];
        if key == "flutter_derivatives" {
            for n in NAMES {
                assert!(labels[n].as_str().unwrap().contains("k"), "{n}");
                assert_eq!(units[n], "1");
            }
            continue;
        }
        let rows = labels["rows"].as_array().unwrap();
        let urows = units.as_array().unwrap();
        assert_eq!(urows.len(), rows.len(), "{key}");
        if let Some(data) = val.as_array() {
            assert_eq!(data.len(), rows.len(), "{key}");
            if let Some(cols) = labels.get("columns") {
                let width = cols.as_array().unwrap().len();
                for (d, u) in data.iter().zip(urows) {
                    assert_eq!(d.as_array().unwrap().len(), width, "{key}");
                    assert_eq!(u.as_array().unwrap().len(), width, "{key}");
                }
            }
        }
    }
    assert_eq!(arrays, 10);
    assert_eq!(obj["A_b_Gw_jacobian_labels"]["rows"][0], "Xu");
    assert_eq!(obj["A_b_Gw_jacobian_labels"]["rows"][5], "rZw");
    assert_eq!(obj["A_b_Gw_jacobian_labels"]["columns"][1], "v");
    assert_eq!(obj["A_b_Gw_jacobian_units"][0][0], "N s/m^2");
    assert_eq!(obj["A_b_Gw_jacobian_units"][3][0], "N s/m");
    assert_eq!(obj["A_delta_Gw_jacobian_units"][2][4], "N/m/rad");
    assert_eq!(obj["A_deltadot_Gw_jacobian_units"][5][5], "N s/rad");
    assert_eq!(obj["C_Ls_labels"]["rows_system"], "Ls");
    assert_eq!(obj["C_Ls_dbeta_units"][0], "1/rad");
}

/// The units are right: ½ρU²B·C′ for a force per rotation, ρUB·C for a force per gust.
#[test]
fn units_follow_from_the_scaling() {
    // Doubling B scales a force-per-velocity entry by 2 and a moment one by 4 (C fixed).
    let model = coefficients::load("example").unwrap();
    let f = by_id("costa3d").unwrap();
    let mut p = Point::new(20.0, 1.0, 25.0);
    let a = record::point(f, model.as_ref(), &p).unwrap();
    p.b *= 2.0;
    let b = record::point(f, model.as_ref(), &p).unwrap();
    let r = |m: &record::Matrices, i: usize, j: usize| m.A_b_Gw_jacobian[i][j];
    assert!((r(&b, 1, 1) / r(&a, 1, 1) - 2.0).abs() < 1e-12);
    assert!((r(&b, 3, 2) / r(&a, 3, 2) - 4.0).abs() < 1e-12);
    // Doubling U: per velocity ×2, per displacement ×4.
    let mut p = Point::new(20.0, 1.0, 25.0);
    p.u *= 2.0;
    let c = record::point(f, model.as_ref(), &p).unwrap();
    assert!((r(&c, 2, 2) / r(&a, 2, 2) - 2.0).abs() < 1e-12);
    let d = |m: &record::Matrices| m.A_delta_Gw_jacobian.as_ref().unwrap()[2][3];
    assert!((d(&c) / d(&a) - 4.0).abs() < 1e-12);
}

/// `scanlan-wind` equals `scanlan` for cos β ≥ 0; beyond |β| = 90° it makes the
/// derivatives of a symmetric model equal at β and 180° − β, where the girder-tied
/// `scanlan` map flips k²H3, kA1, kH5 and kP5.
#[test]
fn scanlan_wind_follows_the_side_the_wind_comes_from() {
    let model = coefficients::load("bjornafjord-constrained").unwrap();
    let f = by_id("costa3d").unwrap();
    let fd = |b: f64, t: f64, c: Convention| {
        let mut p = Point::new(b, t, 30.0);
        p.convention = c;
        let r = record::point(f, model.as_ref(), &p).unwrap();
        assert_eq!(r.flutter_convention, c.label());
        let m = r.flutter_derivatives.unwrap();
        NAMES.map(|n| m[n].jacobian)
    };
    for b in [-90.0, -60.0, 0.0, 25.0, 90.0] {
        assert_eq!(
            fd(b, 2.0, Convention::ScanlanWind),
            fd(b, 2.0, Convention::Scanlan)
        );
    }
    let mut flipped_in_scanlan = std::collections::BTreeSet::new();
    for b in [10.0, 40.0, 70.0] {
        for t in [-2.0, 2.0] {
            let (w1, w2) = (
                fd(b, t, Convention::ScanlanWind),
                fd(180.0 - b, t, Convention::ScanlanWind),
            );
            let (s1, s2) = (
                fd(b, t, Convention::Scanlan),
                fd(180.0 - b, t, Convention::Scanlan),
            );
            let scale = w1.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            for i in 0..18 {
                assert!(
                    (w1[i] - w2[i]).abs() <= 1e-9 * scale,
                    "{} at beta = {b}: {} vs {}",
                    NAMES[i],
                    w1[i],
                    w2[i]
                );
                if (s1[i] + s2[i]).abs() <= 1e-9 * scale && s1[i].abs() > 1e-6 * scale {
                    flipped_in_scanlan.insert(NAMES[i]);
                }
            }
        }
    }
    for n in ["H3", "A1", "H5", "P5"] {
        assert!(
            flipped_in_scanlan.contains(n),
            "{n}: {flipped_in_scanlan:?}"
        );
    }
    let e = "wind".parse::<Convention>().unwrap_err().to_string();
    assert!(e.contains("thesis, scanlan, scanlan-wind"), "{e}");
}

#[test]
fn an_unknown_model_is_an_unknown_model_error_not_io() {
    // neither a built-in name nor a file: UnknownModel (the Python package raises it as a
    // ValueError), naming the spec and the built-in names
    let Err(e) = coefficients::load("no-such-model") else {
        panic!("an unknown model must fail")
    };
    assert!(
        matches!(&e, skewwind::Error::UnknownModel { spec, valid }
            if spec == "no-such-model" && valid.contains("example-deck")),
        "{e:?}"
    );
    assert!(e.to_string().contains("\"no-such-model\""), "{e}");
    // an existing path that cannot be read as a file (a directory) stays an I/O error
    let Err(e) = coefficients::load("data") else {
        panic!("a directory must fail")
    };
    assert!(matches!(e, skewwind::Error::Io { .. }), "{e:?}");
}
