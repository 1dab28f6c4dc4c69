//! Modal analysis of the full calibrated model: one dense 100-mode
//! eigen-solution shared by all tests here (plus one with springs).

use std::sync::OnceLock;

use approx::assert_relative_eq;
use skewwind::bridge::cli::{format_modes, modes_table, Format, ModeRow};
use skewwind::bridge::reference::Comparison;
use skewwind::bridge::*;

struct Solved {
    model: BridgeModel,
    modes: Modes,
    cmp: Comparison,
    rows: Vec<ModeRow>,
}

fn solved() -> &'static Solved {
    static S: OnceLock<Solved> = OnceLock::new();
    S.get_or_init(|| {
        let model = BridgeModel::thesis().unwrap();
        let (modes, cmp, rows) = modes_table(&model, 100).unwrap();
        Solved {
            model,
            modes,
            cmp,
            rows,
        }
    })
}

#[test]
fn modes_are_mass_normalised_eigenpairs() {
    let s = solved();
    let (k, m) = (&s.model.k, &s.model.m);
    let n = s.model.n_dofs();
    for mode in [0, 9, 10, 31, 99] {
        let phi: Vec<f64> = (0..n).map(|i| s.modes.shapes[(i, mode)]).collect();
        let mut kphi = vec![0.0; n];
        let mut mphi = vec![0.0; n];
        for j in 0..n {
            for i in 0..n {
                kphi[i] += k[(i, j)] * phi[j];
                mphi[i] += m[(i, j)] * phi[j];
            }
        }
        let pmp: f64 = phi.iter().zip(&mphi).map(|(a, b)| a * b).sum();
        let pkp: f64 = phi.iter().zip(&kphi).map(|(a, b)| a * b).sum();
        assert_relative_eq!(pmp, 1.0, max_relative = 1e-9);
        assert_relative_eq!(pkp, s.modes.omega2[mode], max_relative = 1e-8);
        // residual on the free DOFs
        let w2 = s.modes.omega2[mode];
        let res: f64 = s
            .model
            .free_dofs
            .iter()
            .map(|&d| (kphi[d] - w2 * mphi[d]).powi(2))
            .sum::<f64>()
            .sqrt();
        let scale: f64 = mphi.iter().map(|x| (w2 * x).powi(2)).sum::<f64>().sqrt();
        assert!(
            res <= 1e-6 * scale,
            "mode {mode}: residual {res:e} vs {scale:e}"
        );
    }
    // M-orthogonality of two distinct modes
    let mut x = 0.0;
    for i in 0..n {
        for j in 0..n {
            x += s.modes.shapes[(i, 0)] * m[(i, j)] * s.modes.shapes[(j, 5)];
        }
    }
    assert!(x.abs() < 1e-9, "{x}");
    assert!(s.modes.omega2.windows(2).all(|w| w[0] <= w[1]));
}

#[test]
fn eliminated_supports_agree_with_the_thesis_springs() {
    let s = solved();
    let props = BridgeProperties::thesis().unwrap();
    let springs = BridgeModel::build(
        &GeometryParams::default(),
        props.clone(),
        PontoonHydro::calibrated().unwrap(),
        ModelOptions {
            girder_axial_force: 0.0,
            supports: Supports::Springs(props.supports.spring_stiffness),
        },
    )
    .unwrap();
    assert_eq!(springs.free_dofs.len(), 1500);
    assert_eq!(s.model.free_dofs.len(), 1488);
    let ms = springs.modes(30).unwrap();
    for k in 0..30 {
        // the 1e15 springs are ~260x stiffer than 4EIz/L of an end element:
        // their compliance shifts the frequencies by ~2e-5 at most
        assert_relative_eq!(
            ms.frequency_hz(k),
            s.modes.frequency_hz(k),
            max_relative = 1e-4
        );
    }
}

#[test]
fn done_criteria_first_20_modes() {
    let s = solved();
    for p in &s.cmp.pairs[..20] {
        assert!(
            p.rel_error.abs() < 0.05,
            "mode {}: {:+.3}",
            p.reference,
            p.rel_error
        );
        match p.cluster {
            None => assert!(p.mac >= 0.9, "mode {}: MAC {}", p.reference, p.mac),
            Some(_) => assert!(p.subspace_projection.unwrap() >= 0.9),
        }
    }
    let c = &s.cmp.clusters[0];
    assert_eq!(c.reference, (10, 24));
    assert!(c.subspace_mac_min >= 0.9, "{}", c.subspace_mac_min);
    // the first mode is the horizontal one at ~100 s
    assert_eq!(s.rows[0].dominant_dof, "y");
    assert!((s.rows[0].period_s - 100.7).abs() < 5.0);
}

#[test]
fn golden_periods_and_mac_diagonal() {
    let s = solved();
    let mut text = String::from("mode  T_model[s]  T_ref[s]  err[%]  dof  MAC(pair)\n");
    for p in &s.cmp.pairs[..20] {
        let t = 1.0 / p.f_model;
        let tr = 1.0 / p.f_reference;
        // clustered modes: the reference mode's MAC with the model cluster
        // subspace (individual MACs inside a degenerate cluster are basis-dependent)
        let (mac, tag) = match p.subspace_projection {
            Some(v) => (v, "sub"),
            None => (p.mac, "   "),
        };
        text.push_str(&format!(
            "{:>4} {:>11.3} {:>9.3} {:>7.2} {:>4} {:>6.3} {}\n",
            p.reference,
            t,
            tr,
            100.0 * p.rel_error,
            s.rows[p.model - 1].dominant_dof,
            mac,
            tag
        ));
    }
    for c in &s.cmp.clusters {
        text.push_str(&format!(
            "cluster {}-{}: subspace MAC min {:.3}\n",
            c.reference.0, c.reference.1, c.subspace_mac_min
        ));
    }
    insta::with_settings!({snapshot_path => concat!(env!("CARGO_MANIFEST_DIR"), "/golden"), prepend_module_to_snapshot => false}, {
        insta::assert_snapshot!("bridge_periods", text)
    });
}

#[test]
fn cli_formats_are_consistent() {
    let s = solved();
    let csv = format_modes(&s.rows[..5], &s.cmp, Format::Csv).unwrap();
    assert_eq!(csv.lines().count(), 6);
    assert!(csv.lines().nth(1).unwrap().starts_with("1,0.0"));
    let json = format_modes(&s.rows[..5], &s.cmp, Format::Json).unwrap();
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["modes"].as_array().unwrap().len(), 5);
    assert_relative_eq!(
        v["modes"][0]["frequency_hz"].as_f64().unwrap(),
        s.modes.frequency_hz(0)
    );
    let text = format_modes(&s.rows[..5], &s.cmp, Format::Text).unwrap();
    assert!(text.contains("cluster: reference modes 10-24"));
}

#[test]
fn a_short_table_never_cuts_the_cluster() {
    let s = solved();
    let (_, cmp, rows) = modes_table(&s.model, 12).unwrap();
    assert_eq!(rows.len(), 12);
    assert_eq!(cmp.clusters.len(), 1);
    assert_eq!(rows[9].reference_mode, Some(10));
    assert!(rows[9].subspace_mac.unwrap() > 0.99);
}
