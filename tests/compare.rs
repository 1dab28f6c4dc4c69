//! The Zhu-comparison tables (issue 11, items 5–6): the golden snapshots, every number in
//! them checked independently (against each formulation's own `matrices` record and against
//! the closed-form predictions of the derivation pages for every difference), the statements
//! of `derivations/zhu-comparison.md`, the marked cells, and the `compare` command.

use skewwind::coefficients::{load, DynModel, Jet};
use skewwind::compare::{
    self, ColumnSummary, Comparison, Entry, Format, Options, Quantity, Rel, Value,
};
use skewwind::formulation::consultancy::{self, Projected, Reading, CONSULTANCY};
use skewwind::formulation::costa3d::{self, COSTA3D};
use skewwind::formulation::kinematics;
use skewwind::formulation::scanlan::NAMES;
use skewwind::formulation::zhu::{flutter as zf, ZHU};
use skewwind::formulation::{self, DynFormulation, Section, SelfExcited, Setting};
use skewwind::frames::MeanWind;
use skewwind::record;
use std::collections::BTreeMap;
use std::process::Command;

fn snap(name: &str, text: String) {
    insta::with_settings!({snapshot_path => concat!(env!("CARGO_MANIFEST_DIR"), "/golden"), prepend_module_to_snapshot => false}, {
        insta::assert_snapshot!(name, text)
    });
}

fn setting(m: &dyn DynModel, beta: f64, theta: f64) -> Setting<'_> {
    Setting {
        wind: MeanWind::from_degrees(beta, theta, compare::DEFAULT_U).unwrap(),
        section: Section::default(),
        model: m,
    }
}

/// B for the force rows of A_b, B² for the moment rows, 1 for the derivatives.
fn unit(q: Quantity) -> f64 {
    let b = Section::default().b();
    match q {
        Quantity::Flutter(_) => 1.0,
        Quantity::Buffeting(r, _) if r < 3 => b,
        Quantity::Buffeting(..) => b * b,
    }
}

fn one_model(model: &str) -> Comparison {
    compare::compare(&Options {
        models: vec![model.into()],
        ..Options::default()
    })
    .unwrap()
}

// ----- golden ----------------------------------------------------------------------------

#[test]
fn zhu_comparison_example() {
    let text = skewwind::golden::zhu_comparison("example").unwrap();
    assert_eq!(
        text.lines().filter(|l| !l.starts_with('#')).count(),
        1 + 36 * 13 * 5
    );
    snap("zhu_comparison_example", text);
}

#[test]
fn zhu_comparison_bjornafjord_constrained() {
    let text = skewwind::golden::zhu_comparison("bjornafjord-constrained").unwrap();
    snap("zhu_comparison_bjornafjord_constrained", text);
}

/// A parsed row of the text format: quantity, β, θ and the cells by column name.
struct Row {
    q: Quantity,
    beta: f64,
    theta: f64,
    cells: BTreeMap<String, String>,
}

fn parse(text: &str) -> Vec<Row> {
    let mut head: Vec<String> = Vec::new();
    let mut rows = Vec::new();
    for l in text.lines() {
        if l.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = l.split(',').collect();
        if cells[0] == "quantity" {
            head = cells.iter().map(|s| s.to_string()).collect();
            continue;
        }
        assert_eq!(cells.len(), head.len(), "{l}");
        rows.push(Row {
            q: Quantity::parse(cells[0]).unwrap_or_else(|| panic!("quantity {}", cells[0])),
            beta: cells[1].parse().unwrap(),
            theta: cells[2].parse().unwrap(),
            cells: head
                .iter()
                .cloned()
                .zip(cells.iter().map(|s| s.to_string()))
                .collect(),
        });
    }
    rows
}

fn num(row: &Row, key: &str) -> f64 {
    let s = &row.cells[key];
    s.parse()
        .unwrap_or_else(|_| panic!("{} β {} θ {} {key}: {s}", row.q.name(), row.beta, row.theta))
}

/// The quantity's value in a `matrices` record: (closed form, Jacobian).
fn from_record(rec: &record::Matrices, q: Quantity) -> (Option<f64>, Option<f64>) {
    match q {
        Quantity::Flutter(i) => match &rec.flutter_derivatives {
            Some(fd) => (fd[NAMES[i]].closed_form, Some(fd[NAMES[i]].jacobian)),
            None => (None, None),
        },
        Quantity::Buffeting(r, c) => (
            rec.A_b_Gw_closed_form.as_ref().map(|m| m[r][c]),
            Some(rec.A_b_Gw_jacobian[r][c]),
        ),
    }
}

/// The dropped part of the consultancy's 2D assumption: Costa's Gw jet minus that of the
/// projected model (derivations/consultancy.md, Sec. 6).
fn dropped(st: &Setting) -> Jet {
    let p = Projected::new(st.model);
    let sp = Setting { model: &p, ..*st };
    let full = kinematics::c_gw_jet(st).unwrap();
    let proj = kinematics::c_gw_jet(&sp).unwrap();
    Jet {
        c: full.c - proj.c,
        d_beta: full.d_beta - proj.d_beta,
        d_theta: full.d_theta - proj.d_theta,
    }
}

/// The predicted difference to costa3d's Jacobian of each compared column, from the closed
/// forms of the derivation pages (never from the compared numbers):
/// * costa3d closed form: 0 (eqs 90, 109-117 exact);
/// * zhu closed form: 0 for A_b (claim a); for the derivatives the three claim-(b) forms
///   (P3, H3, A3) and the P5* typo effect (claim c), 0 for the other 14;
/// * zhu Jacobian: 0 (claim a; his motion model's exact reference is the present theory's);
/// * consultancy Jacobian: minus eq 90 on the part the 2D assumption drops;
/// * consultancy closed form: that plus the printed-minus-exact of its own page (Sec. 6).
fn predicted(key: &str, q: Quantity, st: &Setting) -> Option<f64> {
    let (b, t) = (st.wind.beta(), st.wind.theta());
    match (key, q) {
        ("costa3d.closed_form" | "zhu.jacobian", _) => Some(0.0),
        ("zhu.closed_form", Quantity::Buffeting(..)) => Some(0.0),
        ("zhu.closed_form", Quantity::Flutter(i)) => {
            let gw = kinematics::c_gw_jet(st).unwrap();
            let d = zf::p3_h3_a3_difference(b, t, &gw);
            Some(match i {
                2 => d[0],
                8 => d[1],
                14 => d[2],
                4 => zf::p5_typo_effect(b, t, &gw),
                _ => 0.0,
            })
        }
        ("consultancy.jacobian", Quantity::Buffeting(r, c)) => {
            Some(-kinematics::a_b_gw_from_jet(st, &dropped(st))[(r, c)])
        }
        ("consultancy.closed_form", Quantity::Buffeting(r, c)) => Some(
            consultancy::a_b_difference_predicted(st, Reading::Inclination).unwrap()[(r, c)]
                - kinematics::a_b_gw_from_jet(st, &dropped(st))[(r, c)],
        ),
        _ => None,
    }
}

/// Every number of both golden tables, checked without the comparison code: each value is the
/// formulation's own `matrices` record (and costa3d's equals eqs 90 and 109-117), each
/// difference is recomputed from the printed values and equals the closed-form prediction,
/// each relative difference is recomputed, and the consultancy's derivatives are marked absent.
#[test]
fn every_golden_number_is_checked_independently() {
    for model in compare::DEFAULT_MODELS {
        let m = load(model).unwrap();
        let rows = parse(&skewwind::golden::zhu_comparison(model).unwrap());
        assert_eq!(rows.len(), 36 * 13 * 5);
        let mut records: BTreeMap<(i64, i64), Vec<(String, record::Matrices)>> = BTreeMap::new();
        let mut checked = 0usize;
        for row in &rows {
            let st = setting(m.as_ref(), row.beta, row.theta);
            let recs = records
                .entry((row.beta as i64, row.theta as i64))
                .or_insert_with(|| {
                    compare::DEFAULT_FORMULATIONS
                        .iter()
                        .map(|id| {
                            let f = formulation::by_id(id).unwrap();
                            (
                                id.to_string(),
                                record::matrices(f, &st, row.beta, row.theta).unwrap(),
                            )
                        })
                        .collect()
                });
            // the group's scale in coefficient units, from costa3d's record
            let scale = Quantity::all()
                .into_iter()
                .filter(|p| p.group() == row.q.group())
                .map(|p| from_record(&recs[0].1, p).1.unwrap().abs() / unit(p))
                .fold(0.0_f64, f64::max)
                * unit(row.q);
            // the text has 8 significant digits
            let tol = |x: f64| 1e-7 * x.abs() + 1e-9 * scale;
            let reference = num(row, "costa3d.jacobian");
            // costa3d's Jacobian: its record, and eq 90 / eqs 109-117
            let want = from_record(&recs[0].1, row.q).1.unwrap();
            assert!((reference - want).abs() <= tol(want), "{}", row.q.name());
            let printed = match row.q {
                Quantity::Flutter(i) => {
                    costa3d::flutter::derivatives_closed_form(&st).unwrap().0[i]
                }
                Quantity::Buffeting(r, c) => costa3d::a_b_gw_printed(&st).unwrap()[(r, c)],
            };
            assert!((reference - printed).abs() <= tol(printed));
            for (id, rec) in recs.iter() {
                let (cf, jac) = from_record(rec, row.q);
                for (kind, expected) in [("closed_form", cf), ("jacobian", jac)] {
                    let key = format!("{id}.{kind}");
                    if key == "costa3d.jacobian" {
                        continue;
                    }
                    let cell = &row.cells[&key];
                    let Some(expected) = expected else {
                        // absent: the consultancy's derivatives (both) are "—"
                        assert_eq!(cell, compare::ABSENT, "{key} {}", row.q.name());
                        assert_eq!(row.cells[&format!("{key}.diff")], compare::ABSENT);
                        assert_eq!(row.cells[&format!("{key}.rel")], compare::ABSENT);
                        assert!(
                            id.starts_with("consultancy")
                                && row.q.group() == compare::Group::Flutter
                        );
                        continue;
                    };
                    let v = num(row, &key);
                    assert!(
                        (v - expected).abs() <= tol(expected),
                        "{model} {key} {} β {} θ {}: {v} vs {expected}",
                        row.q.name(),
                        row.beta,
                        row.theta
                    );
                    let d = num(row, &format!("{key}.diff"));
                    assert!(
                        (d - (v - reference)).abs() <= tol(v) + tol(reference),
                        "{key} diff recomputed"
                    );
                    let pred = predicted(&key, row.q, &st).unwrap();
                    assert!(
                        (d - pred).abs() <= 1e-8 * scale + 1e-7 * pred.abs(),
                        "{model} {key} {} β {} θ {}: Δ {d} vs predicted {pred}",
                        row.q.name(),
                        row.beta,
                        row.theta
                    );
                    let rel = &row.cells[&format!("{key}.rel")];
                    if reference != 0.0 {
                        let r: f64 = rel.parse().unwrap();
                        assert!(
                            (r - d / reference.abs()).abs() <= 2e-7 * r.abs(),
                            "{key} rel"
                        );
                    } else if d == 0.0 {
                        assert_eq!(rel, "0");
                    } else {
                        assert_eq!(rel, compare::ZERO_REFERENCE);
                    }
                    checked += 1;
                }
            }
        }
        // 5 compared columns, of which the consultancy's two lack the 18 derivatives
        assert_eq!(checked, 13 * 5 * (18 * 3 + 18 * 5));
    }
}

// ----- what the derivation pages state -------------------------------------------------

fn entry<'a>(
    c: &'a Comparison,
    t: usize,
    q: Quantity,
    beta: f64,
    theta: f64,
    key: &str,
) -> &'a Entry {
    let k = c.columns.iter().position(|col| col.key() == key).unwrap();
    let p = c.tables[t]
        .points
        .iter()
        .find(|p| p.beta_deg == beta && p.theta_deg == theta)
        .unwrap();
    &p.entries[q.index()][k]
}

/// derivations/zhu-comparison.md: claim (a) (the buffeting matrices agree) and claim (d)
/// with its construction (Zhu's Jacobians are the present theory's) hold at every point, and
/// at β = 0° and 180° Zhu's printed derivatives equal Costa's for every θ (the claim-(b) forms
/// and the P5* typo vanish there).
#[test]
fn zhu_agrees_where_the_comparison_page_says() {
    let c = compare::compare(&Options::default()).unwrap();
    for (t, table) in c.tables.iter().enumerate() {
        for p in &table.points {
            for q in Quantity::all() {
                let jac = entry(&c, t, q, p.beta_deg, p.theta_deg, "zhu.jacobian");
                assert_eq!(jac.diff, Some(0.0), "{} {}", table.model, q.name());
                let cf = entry(&c, t, q, p.beta_deg, p.theta_deg, "zhu.closed_form");
                let costa = entry(&c, t, q, p.beta_deg, p.theta_deg, "costa3d.closed_form");
                assert_eq!(costa.diff, Some(0.0));
                if q.group() == compare::Group::Buffeting || p.beta_deg % 180.0 == 0.0 {
                    assert_eq!(
                        cf.diff,
                        Some(0.0),
                        "{} {} β {}",
                        table.model,
                        q.name(),
                        p.beta_deg
                    );
                    assert_eq!(cf.rel, Rel::Number(0.0));
                }
            }
        }
    }
}

/// Claim (b) as issue 11 words it ("agree at θ = 0") is refuted: at θ = 0 and
/// sin β ≠ 0, Zhu's k²H3* differs by C_Yv sin β; and the sizes printed on the page
/// (§7.3's table and its maxima, §7.5's P5* sizes) are the table's.
#[test]
fn the_sizes_printed_on_the_comparison_page() {
    let c = one_model("example");
    let q = |n: &str| Quantity::parse(n).unwrap();
    let d =
        |name: &str, b: f64, t: f64| entry(&c, 0, q(name), b, t, "zhu.closed_form").diff.unwrap();
    let r = |name: &str, b: f64, t: f64| {
        entry(&c, 0, q(name), b, t, "costa3d.jacobian")
            .value
            .number()
            .unwrap()
    };
    #[rustfmt::skip]
    let table = [
        // β, θ, P3, ΔP3, H3, ΔH3, A3, ΔA3 (derivations/zhu-comparison.md §7.3)
        (0.0, 0.0, 0.0500, 0.0, -2.0000, 0.0, -1.0000, 0.0),
        (30.0, 0.0, 0.0279, 0.0243, -1.6169, -0.2294, -0.8470, 0.0111),
        (60.0, 0.0, -0.0250, 0.0668, -0.6113, -0.5708, -0.4561, 0.0212),
        (90.0, 0.0, -0.0753, 0.0753, 0.5001, -0.5001, 0.0000, 0.0000),
        (120.0, 0.0, -0.0873, 0.0421, 1.1153, -0.1027, 0.3245, -0.0334),
        (30.0, 5.0, -0.3406, 0.0793, -1.5826, -0.2287, -0.8350, 0.0112),
        (60.0, 5.0, -0.3041, 0.2157, -0.5888, -0.5710, -0.4485, 0.0207),
        (90.0, 5.0, -0.2336, 0.2336, 0.5058, -0.5058, 0.0016, -0.0016),
    ];
    for (b, t, p3, dp3, h3, dh3, a3, da3) in table {
        for (n, v, dv) in [("k2P3", p3, dp3), ("k2H3", h3, dh3), ("k2A3", a3, da3)] {
            assert!((r(n, b, t) - v).abs() < 6e-5, "{n} β {b} θ {t}");
            assert!((d(n, b, t) - dv).abs() < 6e-5, "Δ{n} β {b} θ {t}");
        }
    }
    // the refuted "agree at θ = 0": H3 differs at every β with sin β ≠ 0
    let m = load("example").unwrap();
    for b in (1..12).map(|k| 15.0 * k as f64) {
        let st = setting(m.as_ref(), b, 0.0);
        let gw = kinematics::c_gw_jet(&st).unwrap();
        let want = gw.c[1] * b.to_radians().sin();
        assert!((d("k2H3", b, 0.0) - want).abs() < 1e-9, "β {b}");
        assert!(want.abs() > 0.03, "β {b}: {want}");
    }
    // §7.3: the largest differences over the grid, and where
    let max = |n: &str| {
        let k = c
            .columns
            .iter()
            .position(|col| col.key() == "zhu.closed_form")
            .unwrap();
        match compare::summarise(&c.tables[0], q(n), k) {
            ColumnSummary::Differs { max_abs, .. } => max_abs,
            other => panic!("{n}: {other:?}"),
        }
    };
    for (n, size, half_digit, b, t) in [
        ("k2P3", 0.41, 0.005, 75.0, 10.0),
        ("k2H3", 0.65, 0.005, 75.0, -10.0),
        ("k2A3", 0.052, 0.0005, 135.0, -10.0),
        ("kP5", 0.374, 0.0005, 90.0, -10.0), // §7.5: the typo's largest effect
    ] {
        let (v, mb, mt) = max(n);
        assert!((v - size).abs() <= half_digit, "{n}: {v}");
        assert_eq!((mb, mt), (b, t), "{n}");
    }
    // §7.5: the P5* typo sizes, printed minus corrected (θ = 0, 90° is 100 %)
    for (b, t, dv, v) in [
        (30.0, 0.0, -0.0048, 0.1445),
        (60.0, 0.0, -0.048, 0.128),
        (90.0, 0.0, -0.101, 0.101),
        (120.0, 0.0, -0.023, 0.062),
        (90.0, -10.0, -0.374, 0.562),
        (120.0, -10.0, -0.155, 0.387),
    ] {
        assert!(
            (d("kP5", b, t) - dv).abs() < 5e-4 + 0.01 * dv.abs(),
            "ΔP5 β {b} θ {t}"
        );
        assert!(
            (r("kP5", b, t) - v).abs() < 5e-4 + 0.01 * v,
            "P5 β {b} θ {t}"
        );
    }
    let rel90 = entry(&c, 0, q("kP5"), 90.0, 0.0, "zhu.closed_form").rel;
    assert!(
        matches!(rel90, Rel::Number(x) if (x + 1.0).abs() < 1e-6),
        "{rel90:?}"
    );
}

/// derivations/consultancy.md: at θ = 0 its printed model equals its own Jacobian (the
/// error table's "exact" row), so its two columns differ from Costa by the same amount there;
/// the 2D assumption drops C_Yv, C_rXu, C_rZw, so at θ ≠ 0 or β ≠ 0 the consultancy differs
/// from Costa.
#[test]
fn the_consultancy_against_costa() {
    let c = compare::compare(&Options::default()).unwrap();
    for (t, table) in c.tables.iter().enumerate() {
        let mut differs = 0;
        for p in &table.points {
            for q in Quantity::all() {
                let cf = entry(&c, t, q, p.beta_deg, p.theta_deg, "consultancy.closed_form");
                let jac = entry(&c, t, q, p.beta_deg, p.theta_deg, "consultancy.jacobian");
                if q.group() == compare::Group::Flutter {
                    assert!(matches!(cf.value, Value::Absent(_)) && cf.diff.is_none());
                    assert!(matches!(jac.value, Value::Absent(_)) && jac.rel == Rel::Missing);
                    continue;
                }
                if p.theta_deg == 0.0 {
                    let (a, b) = (cf.diff.unwrap(), jac.diff.unwrap());
                    assert!(
                        (a - b).abs() <= 1e-9 * a.abs().max(1.0),
                        "{} {}",
                        table.model,
                        q.name()
                    );
                }
                if jac.diff != Some(0.0) {
                    differs += 1;
                }
            }
        }
        assert!(differs > 100, "{}: {differs}", table.model);
    }
    // the page's example: f_Yv from v at β = θ = 0, 581.25 against Costa's 17.4375
    let q = Quantity::parse("A_b[f_Yv/v]").unwrap();
    let e = entry(&c, 0, q, 0.0, 0.0, "consultancy.jacobian");
    let r = entry(&c, 0, q, 0.0, 0.0, "costa3d.jacobian");
    assert!((e.value.number().unwrap() - 581.25).abs() < 1e-9);
    assert!((r.value.number().unwrap() - 17.4375).abs() < 1e-9);
}

// ----- marks, notes, formats ------------------------------------------------------------

#[test]
fn absent_forms_carry_the_interfaces_reason() {
    let c = one_model("example");
    let SelfExcited::Neglected(why) = CONSULTANCY.info().self_excited else {
        panic!("the consultancy neglects the self-excited forces");
    };
    let e = entry(
        &c,
        0,
        Quantity::Flutter(0),
        30.0,
        5.0,
        "consultancy.closed_form",
    );
    let key = e.value.note().unwrap();
    assert_eq!(c.notes[key], why);
    let text = compare::render(&c, Format::Text);
    assert!(text.contains(&format!("# note {key}: {why}")));
    let v: serde_json::Value = serde_json::from_str(&compare::render(&c, Format::Json)).unwrap();
    let row = &v["models"][0]["rows"][0];
    assert_eq!(row["quantity"], "kP1");
    let cell = &row["cells"]["consultancy.jacobian"];
    assert!(cell["value"].is_null() && cell["diff"].is_null() && cell["rel"].is_null());
    assert_eq!(v["notes"][cell["note"].as_str().unwrap()], why);
    // a present cell has numbers, the reference cell only a value
    let z = &row["cells"]["zhu.closed_form"];
    assert!(z["value"].is_f64() && z["diff"].is_f64() && z["rel"].is_f64());
    assert!(row["cells"]["costa3d.jacobian"].get("diff").is_none());
}

/// A reading of the consultancy undefined at β = 90°: every cell there is marked outside
/// with the formulation's message; nothing is NaN; the rest of the table is unaffected.
#[test]
fn outside_the_domain_is_a_marked_cell() {
    let o = Options {
        formulations: vec!["costa3d".into(), "consultancy-normal-plane".into()],
        models: vec!["example".into()],
        thetas_deg: vec![0.0, 5.0],
        ..Options::default()
    };
    let c = compare::compare(&o).unwrap();
    for p in &c.tables[0].points {
        for q in Quantity::all() {
            for e in &p.entries[q.index()][2..] {
                if p.beta_deg == 90.0 {
                    let Value::Outside(k) = &e.value else {
                        panic!("{e:?}")
                    };
                    assert!(c.notes[k].contains("undefined"), "{}", c.notes[k]);
                    assert!(e.diff.is_none());
                } else {
                    assert!(!matches!(e.value, Value::Outside(_)));
                }
            }
        }
    }
    let text = compare::render(&c, Format::Text);
    let row = text
        .lines()
        .find(|l| l.starts_with("A_b[f_Xu/u],90,0,"))
        .unwrap();
    assert!(
        row.ends_with("outside,outside,outside,outside,outside,outside"),
        "{row}"
    );
    assert!(!text.to_lowercase().contains("nan"));
    let json = compare::render(&c, Format::Json);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let rows = v["models"][0]["rows"].as_array().unwrap();
    let r90 = rows
        .iter()
        .find(|r| r["beta_deg"] == 90.0 && r["quantity"] == "A_b[f_Xu/u]")
        .unwrap();
    let cell = &r90["cells"]["consultancy-normal-plane.jacobian"];
    assert!(cell["value"].is_null());
    assert!(v["notes"][cell["note"].as_str().unwrap()]
        .as_str()
        .unwrap()
        .contains("undefined"));
    let md = compare::render(&c, Format::Md);
    assert!(md.contains("| 90° | 0° |") && md.contains("| outside |"));
    assert!(md.contains("points outside"));
}

/// Every formulation of the list can be compared (with costa3d as the reference, and as
/// the reference itself), at a coarse grid, with no error and no non-finite number.
#[test]
fn every_formulation_of_the_list_compares() {
    for id in formulation::ids() {
        for list in [
            vec!["costa3d".to_string(), id.to_string()],
            vec![id.to_string()],
        ] {
            if list.len() == 2 && id == "costa3d" {
                continue;
            }
            let o = Options {
                formulations: list.clone(),
                models: vec!["example".into()],
                thetas_deg: vec![-5.0, 5.0],
                beta_step_deg: 45.0,
                ..Options::default()
            };
            let c = compare::compare(&o).unwrap_or_else(|e| panic!("{list:?}: {e}"));
            assert_eq!(c.columns.len(), 2 * list.len());
            assert_eq!(c.columns[0].key(), format!("{}.jacobian", list[0]));
            for p in &c.tables[0].points {
                for e in p.entries.iter().flatten() {
                    if let Some(x) = e.value.number() {
                        assert!(x.is_finite());
                    }
                    assert!(e.diff.is_none_or(f64::is_finite));
                }
            }
        }
    }
}

#[test]
fn the_summary_is_the_rows_maxima() {
    let c = one_model("bjornafjord-constrained");
    let t = &c.tables[0];
    for q in Quantity::all() {
        for k in 1..c.columns.len() {
            let diffs: Vec<(f64, f64, f64)> = t
                .points
                .iter()
                .filter_map(|p| {
                    p.entries[q.index()][k]
                        .diff
                        .map(|d| (d.abs(), p.beta_deg, p.theta_deg))
                })
                .collect();
            let s = compare::summarise(t, q, k);
            match s {
                ColumnSummary::Absent(_) => assert!(diffs.is_empty()),
                ColumnSummary::Agrees { .. } => assert!(diffs.iter().all(|d| d.0 == 0.0)),
                ColumnSummary::Differs { max_abs, .. } => {
                    let m = diffs.iter().fold(0.0_f64, |a, d| a.max(d.0));
                    assert!(max_abs.0 >= m * (1.0 - compare::TIE));
                    // the first point of the grid within the tie tolerance of the maximum
                    let first = diffs.iter().find(|d| d.0 >= m * (1.0 - compare::TIE));
                    assert_eq!(first, Some(&max_abs));
                }
            }
        }
    }
}

#[test]
fn bad_options_are_clear_errors() {
    let bad = |o: Options| compare::compare(&o).unwrap_err().to_string();
    let e = bad(Options {
        formulations: vec!["costa3d".into(), "nope".into()],
        ..Options::default()
    });
    assert!(
        e.contains("nope") && e.contains("consultancy-normal-plane-sweep"),
        "{e}"
    );
    let e = bad(Options {
        formulations: vec!["zhu".into(), "zhu".into()],
        ..Options::default()
    });
    assert!(e.contains("twice"), "{e}");
    let e = bad(Options {
        thetas_deg: vec![0.0, 90.0],
        ..Options::default()
    });
    assert!(e.contains("90"), "{e}");
    let e = bad(Options {
        thetas_deg: vec![f64::NAN],
        ..Options::default()
    });
    assert!(e.contains("finite"), "{e}");
    let e = bad(Options {
        beta_step_deg: 0.0,
        ..Options::default()
    });
    assert!(e.contains("beta-step"), "{e}");
    let e = bad(Options {
        u: 0.0,
        ..Options::default()
    });
    assert!(e.contains("U = 0"), "{e}");
    let e = bad(Options {
        models: vec!["no-such-model".into()],
        ..Options::default()
    });
    assert!(e.contains("no-such-model"), "{e}");
    let e = bad(Options {
        formulations: vec!["cosine".into()],
        models: vec!["bjornafjord-cosine".into()],
        ..Options::default()
    });
    assert!(e.contains("cosine-mapped"), "{e}");
    assert!(bad(Options {
        formulations: vec![],
        ..Options::default()
    })
    .contains("at least one"));
}

// ----- the command line -----------------------------------------------------------------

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

#[test]
fn the_cli_prints_the_golden_text_and_the_book_page() {
    let (code, out, err) = run(&["compare", "--coefficients", "example"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out, skewwind::golden::zhu_comparison("example").unwrap());
    let (code, out, err) = run(&["compare", "--format", "md"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out, compare::page().unwrap());
    let committed = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/derivations/generated/zhu-comparison-tables.md"
    ))
    .unwrap();
    assert_eq!(out, committed, "run `cargo run -- book-pages`");
}

#[test]
fn the_cli_options() {
    let (code, out, err) = run(&[
        "compare",
        "--coefficients",
        "example",
        "--formulations",
        "zhu,consultancy",
        "--theta",
        "-10,0",
        "--beta-step",
        "90",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["reference"], "zhu.jacobian");
    assert_eq!(v["theta_deg"], serde_json::json!([-10.0, 0.0]));
    assert_eq!(v["beta_deg"], serde_json::json!([0.0, 90.0, 180.0]));
    assert_eq!(v["models"][0]["rows"].as_array().unwrap().len(), 36 * 3 * 2);
    let (code, out, err) = run(&[
        "compare",
        "--coefficients",
        "example,bjornafjord-constrained",
        "--formulation",
        "costa3d",
        "--formulation",
        "zhu-p5fix",
        "--theta",
        "5",
        "--format",
        "csv",
    ]);
    assert_eq!(code, 0, "{err}");
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "model,quantity,beta_deg,theta_deg,costa3d.jacobian,costa3d.closed_form,\
         costa3d.closed_form.diff,costa3d.closed_form.rel,zhu-p5fix.closed_form,\
         zhu-p5fix.closed_form.diff,zhu-p5fix.closed_form.rel,zhu-p5fix.jacobian,\
         zhu-p5fix.jacobian.diff,zhu-p5fix.jacobian.rel"
    );
    assert_eq!(lines.count(), 2 * 36 * 13);
    // the P5* correction: zhu-p5fix's printed P5 is Costa's
    assert!(out
        .lines()
        .filter(|l| l.starts_with("example,kP5,"))
        .all(|l| l.split(',').nth(9) == Some("0")));
}

#[test]
fn the_cli_refuses_bad_options() {
    let (code, _, err) = run(&["compare", "--formulations", "costa3d,nope"]);
    assert_eq!(code, 2);
    for id in formulation::ids() {
        assert!(err.contains(id), "{err}");
    }
    for (args, what) in [
        (vec!["compare", "--theta", "90"], "90"),
        (vec!["compare", "--theta", "x"], "invalid"),
        (vec!["compare", "--beta-step", "-15"], "beta-step"),
        (vec!["compare", "--u", "0"], "U = 0"),
        (vec!["compare", "--rho", "-1"], "rho"),
        (vec!["compare", "--format", "xml"], "xml"),
        (
            vec!["compare", "--coefficients", "/no/such/file.json"],
            "/no/such/file.json",
        ),
        (vec!["compare", "--formulations", "zhu,zhu"], "twice"),
    ] {
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {out}");
        assert!(err.contains(what), "{args:?}: {err}");
    }
}

/// The reference may be any formulation; its own closed form is compared against its
/// Jacobian (costa3d: 0 everywhere; zhu: the claims (b) and (c) differences).
#[test]
fn the_reference_is_the_first_formulation() {
    let o = Options {
        formulations: vec!["zhu".into(), "costa3d".into()],
        models: vec!["example".into()],
        thetas_deg: vec![5.0],
        ..Options::default()
    };
    let c = compare::compare(&o).unwrap();
    let m = load("example").unwrap();
    let st = setting(m.as_ref(), 60.0, 5.0);
    let zhu_printed = ZHU.flutter_printed(&st).unwrap().printed().unwrap();
    let costa = skewwind::flutter::derivatives_jacobian(&COSTA3D, &st).unwrap();
    let e = entry(&c, 0, Quantity::Flutter(8), 60.0, 5.0, "zhu.closed_form");
    assert!((e.diff.unwrap() - (zhu_printed.0[8] - costa.0[8])).abs() < 1e-12);
    let e = entry(&c, 0, Quantity::Flutter(8), 60.0, 5.0, "costa3d.jacobian");
    assert_eq!(e.diff, Some(0.0));
}
