//! External anchor (issue 17, section 4): at β = θ = 0 skewwind's quasi-static flutter
//! derivatives, Scanlan convention (`skewwind flutter --convention scanlan`), equal the
//! classic quasi-steady derivatives of NTNU's wawi (`wawi.wind.quasisteady_ads`),
//! transcribed term by term into `data/anchors/wawi_quasisteady_ads.csv` (never imported).
//! See derivations/flutter-derivatives.md, "External anchor: wawi".

use nalgebra::Vector2;
use skewwind::coefficients::{c_gw, load, DynModel, TrigModel};
use skewwind::flutter::table::rows;
use skewwind::formulation::scanlan::{k_power, Convention, NAMES};
use skewwind::formulation::{self, Section};
use skewwind::scalar::jacobian;

/// One transcribed row: name, power of v = 1/K, and the weights of
/// (Cd·D/B, dCd·D/B, Cl, dCl, Cm, dCm).
struct WawiRow {
    name: String,
    v_power: i32,
    w: [f64; 6],
}

fn wawi_rows() -> Vec<WawiRow> {
    let text = include_str!("../data/anchors/wawi_quasisteady_ads.csv");
    let mut lines = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty());
    assert_eq!(
        lines.next().unwrap(),
        "derivative,v_power,Cd_DB,dCd_DB,Cl,dCl,Cm,dCm"
    );
    lines
        .map(|l| {
            let c: Vec<&str> = l.split(',').collect();
            assert_eq!(c.len(), 8, "{l}");
            WawiRow {
                name: c[0].to_string(),
                v_power: c[1].parse().unwrap(),
                w: std::array::from_fn(|k| c[2 + k].parse().unwrap()),
            }
        })
        .collect()
}

/// wawi's derivative at reduced velocity v, from wind-axis coefficients with the drag
/// normalised by the depth D (wawi's convention).
fn wawi_eval(r: &WawiRow, v: f64, d_over_b: f64, c: &WawiCoefficients) -> f64 {
    let terms = [c.cd * d_over_b, c.dcd * d_over_b, c.cl, c.dcl, c.cm, c.dcm];
    v.powi(r.v_power) * r.w.iter().zip(terms).map(|(w, t)| w * t).sum::<f64>()
}

/// (Cd, dCd) normalised by D; (Cl, dCl) by B; (Cm, dCm) by B².
struct WawiCoefficients {
    cd: f64,
    dcd: f64,
    cl: f64,
    dcl: f64,
    cm: f64,
    dcm: f64,
}

/// The wind-axis coefficients at β = θ = 0 and their slopes in α (= θ at β = 0, the
/// Scanlan rotation nose up into the wind), from the model's non-linear Gw map by AD:
/// drag along the wind C_Xu, lift up C_Zw, Scanlan's moment M = C_rYv (at β = 0,
/// Yv = −x, so M = −m_rx as in Scanlan's α = −Δ_rx). skewwind's drag is normalised by B;
/// wawi's by D: Cd(D) = Cd(B)·B/D.
fn wawi_coefficients(model: &dyn DynModel, d: f64, b: f64) -> WawiCoefficients {
    let (v, j) = jacobian::<2, 6, _>(|x| c_gw(model, x[0], x[1]), &Vector2::new(0.0, 0.0)).unwrap();
    WawiCoefficients {
        cd: v[0] * b / d,
        dcd: j[(0, 1)] * b / d,
        cl: v[2],
        dcl: j[(2, 1)],
        cm: v[4],
        dcm: j[(4, 1)],
    }
}

#[test]
fn the_transcription_is_the_classic_table() {
    let rows = wawi_rows();
    let names: Vec<&str> = rows.iter().map(|r| r.name.as_str()).collect();
    assert_eq!(names, NAMES.to_vec());
    // Nine non-zero derivatives (i = 1, 3, 5), nine zeros (i = 2, 4, 6), and wawi's v-power
    // of each non-zero one is skewwind's k-scaling.
    for (i, r) in rows.iter().enumerate() {
        let nonzero = r.w.iter().any(|w| *w != 0.0);
        assert_eq!(nonzero, matches!(i % 6, 0 | 2 | 4), "{}", r.name);
        if nonzero {
            assert_eq!(r.v_power, k_power(i), "{}", r.name);
        }
    }
}

#[test]
fn skewwind_scanlan_equals_wawi_quasisteady_ads_at_normal_wind() {
    let models: Vec<std::sync::Arc<dyn DynModel>> = vec![
        load("bjornafjord-constrained").unwrap(),
        load("example").unwrap(),
        std::sync::Arc::new(TrigModel::random(42)),
    ];
    let wawi = wawi_rows();
    let section = Section::default();
    let (b, d) = (section.b(), section.h());
    // The two formulations that model the normal wind with the full coefficients.
    for id in ["costa3d", "normal"] {
        let f = formulation::by_id(id).unwrap();
        for m in &models {
            let c = wawi_coefficients(m.as_ref(), d, b);
            // β = 0 and 180 deg; the first row is β = 0 (what `skewwind flutter --theta 0
            // --convention scanlan` prints first).
            let table = rows(f, m.as_ref(), section, 0.0, 180.0, Convention::Scanlan).unwrap();
            let row = &table.rows[0];
            assert_eq!(row.beta_deg, 0.0);
            let scale = row.jacobian.norm();
            assert!(scale > 0.1, "{id} {}: {scale}", m.model_name());
            for (i, w) in wawi.iter().enumerate() {
                // skewwind reports K·X (i = 1, 2, 5) and K²·X (i = 3, 4, 6): wawi at v = 1.
                let want = wawi_eval(w, 1.0, d / b, &c);
                let got = row.jacobian.0[i];
                assert!(
                    (got - want).abs() <= 1e-12 * scale,
                    "{id} {} {}: skewwind {got} vs wawi {want}",
                    m.model_name(),
                    NAMES[i]
                );
                // K cancels: at any v, wawi's X times K^n is the same number.
                let v = 0.37;
                let k = 1.0 / v;
                let scaled = wawi_eval(w, v, d / b, &c) * k.powi(k_power(i));
                assert!((scaled - want).abs() <= 1e-12 * scale.max(1.0));
            }
        }
    }
}

#[test]
fn the_thesis_convention_differs_from_wawi_exactly_by_the_sign_map() {
    // wawi's element matrices (wawi/wind.py, element_aero_mats) carry the derivatives with
    // a minus sign where exactly one of row and column is the torsion (P2, P3, H2, H3, A1,
    // A4, A5, A6): the thesis convention's signs. Check it on skewwind's numbers.
    let m = load("bjornafjord-constrained").unwrap();
    let f = formulation::by_id("costa3d").unwrap();
    let s = Section::default();
    let thesis = rows(f, m.as_ref(), s, 0.0, 180.0, Convention::Thesis).unwrap();
    let scanlan = rows(f, m.as_ref(), s, 0.0, 180.0, Convention::Scanlan).unwrap();
    let flipped = ["P2", "P3", "H2", "H3", "A1", "A4", "A5", "A6"];
    for (i, name) in NAMES.iter().enumerate() {
        let (t, sc) = (thesis.rows[0].jacobian.0[i], scanlan.rows[0].jacobian.0[i]);
        let sign = if flipped.contains(name) { -1.0 } else { 1.0 };
        assert_eq!(t, sign * sc, "{name}");
    }
    // and the flip is visible: k²P3, k²H3, kA1, kA5 are non-zero on this model.
    for name in ["P3", "H3", "A1", "A5"] {
        let i = NAMES.iter().position(|n| *n == name).unwrap();
        assert!(thesis.rows[0].jacobian.0[i].abs() > 1e-3, "{name}");
    }
}
