//! `skewwind stability` bad input (issue 15: a clear error, before any bridge is built)
//! and the refinement of the direction grid.

use skewwind::stability::cli::{pairs, refinement, run, StabilityArgs};

fn args(formulation: &str, variant: &str, directions: &str) -> StabilityArgs {
    StabilityArgs {
        formulation: formulation.into(),
        self_excited: variant.into(),
        coefficients: "bjornafjord-constrained".into(),
        derivatives: None,
        directions: directions.into(),
        no_refine: false,
        u_max: 150.0,
        du: 1.0,
        modes: 4,
        hydro_damping: 0.0,
        hydro: "constant".into(),
        threads: Some(1),
        out: std::env::temp_dir().join("skewwind-stability-cli-test"),
    }
}

fn err(a: StabilityArgs) -> String {
    run(a).unwrap_err().to_string()
}

#[test]
fn bad_input_is_a_clear_error() {
    let e = err(args("costa3d", "none", "0:360:10"));
    assert!(
        e.contains("--self-excited none") && e.contains("nothing to analyse"),
        "{e}"
    );
    let e = err(args("costa3d", "7dof", "0:360:10"));
    assert!(e.contains("unknown self-excited variant \"7dof\""), "{e}");
    let e = err(args("costa3d", "6dof", "0:360:-10"));
    assert!(e.contains("the step S must be positive"), "{e}");
    let e = err(args("costa3d", "6dof", "10:5:1"));
    assert!(e.contains("[A, B)"), "{e}");
    let e = err(args("nosuch", "6dof", "0:360:10"));
    assert!(e.contains("unknown formulation \"nosuch\""), "{e}");
    let mut a = args("costa3d", "6dof", "280");
    a.u_max = -1.0;
    assert!(err(a).contains("--u-max -1"));
    let mut a = args("costa3d", "6dof", "280");
    a.du = 0.0;
    assert!(err(a).contains("--du 0"));
    let mut a = args("costa3d", "6dof", "280");
    a.threads = Some(0);
    assert!(err(a).contains("--threads must be at least 1"));
    // derivatives files: missing, malformed (file and row named)
    let mut a = args("costa3d", "6dof", "280");
    a.derivatives = Some("/nonexistent/derivatives.csv".into());
    let e = err(a);
    assert!(e.contains("/nonexistent/derivatives.csv"), "{e}");
    let dir = std::env::temp_dir().join("skewwind-stability-cli-derivatives");
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("bad.csv");
    let names = skewwind::formulation::scanlan::NAMES.join(",");
    let zeros = vec!["0"; 18].join(",");
    std::fs::write(
        &f,
        format!(
            "u_red,{names}\n1,{zeros}\n2,{zeros}\n3,{}\n",
            vec!["nan"; 18].join(",")
        ),
    )
    .unwrap();
    let mut a = args("costa3d", "6dof", "280");
    a.derivatives = Some(f.display().to_string());
    let e = err(a);
    assert!(e.contains("bad.csv:4: P1 = nan is not finite"), "{e}");
}

#[test]
fn grid_pairs_and_unsupported_pairs() {
    let p = pairs("costa3d,zhu", "6dof").unwrap();
    let labels: Vec<String> = p.iter().map(|p| p.label()).collect();
    assert_eq!(labels, ["costa3d/6dof", "zhu/6dof"]);
    // a pair the grid does not support names the supported ones
    for f in skewwind::formulation::ALL {
        let id = f.info().id;
        if let Err(e) = pairs(id, "3dof-costa") {
            let e = e.to_string();
            assert!(
                e.contains(&format!("does not support {id} with 3dof-costa")),
                "{e}"
            );
            assert!(e.contains(&format!("supported for {id}")), "{e}");
            return;
        }
    }
    panic!("every formulation pairs with 3dof-costa: the unsupported-pair error is untested");
}

#[test]
fn refinement_adds_the_half_steps_beside_the_minimum() {
    let rows = [
        (0.0, Some(80.0)),
        (10.0, Some(40.0)),
        (20.0, None),
        (350.0, Some(60.0)),
    ];
    assert_eq!(refinement(&rows, 10.0), vec![5.0, 15.0]);
    let rows = [(0.0, Some(30.0)), (10.0, Some(40.0))];
    assert_eq!(refinement(&rows, 10.0), vec![355.0, 5.0]);
    let stable = [(0.0, None), (10.0, None)];
    assert!(refinement(&stable, 10.0).is_empty());
}

#[test]
fn supported_keeps_only_variants_defined_under_skew() {
    use skewwind::stability::cli::skew_pairs;
    let model = skewwind::coefficients::load("bjornafjord-constrained").unwrap();
    let all = pairs("costa3d", "supported").unwrap();
    let labels = |p: &[skewwind::stability::cli::Pair]| -> Vec<String> {
        p.iter().map(|p| p.label()).collect()
    };
    assert!(
        labels(&all).contains(&"costa3d/3dof-normal".to_string()),
        "{:?}",
        labels(&all)
    );
    let kept = labels(&skew_pairs(all, model.as_ref()).unwrap());
    assert!(!kept.iter().any(|l| l.ends_with("3dof-normal")), "{kept:?}");
    for want in ["costa3d/6dof", "costa3d/3dof-costa", "costa3d/3dof-zhu"] {
        assert!(kept.contains(&want.to_string()), "{kept:?}");
    }
    // named, it is a clear error
    let e = skew_pairs(pairs("costa3d", "3dof-normal").unwrap(), model.as_ref())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("costa3d/3dof-normal") && e.contains("not defined under a skew wind"),
        "{e}"
    );
}

#[test]
fn frequency_dependent_hydrodynamics_are_searched_by_p_k() {
    // 4 modes (horizontal, 0.01–0.07 Hz): the p-k scan runs to U_max inside the database's
    // table and says which search it made
    let mut a = args("costa3d", "6dof", "280");
    a.hydro = "frequency-dependent".into();
    a.du = 10.0;
    a.u_max = 60.0;
    a.no_refine = true;
    a.out = std::env::temp_dir().join("skewwind-stability-cli-test-fd");
    let s = run(a).unwrap();
    assert!(
        s.contains("frequency-dependent pontoon hydrodynamics, p-k"),
        "{s}"
    );
    let csv = std::fs::read_to_string(
        std::env::temp_dir().join("skewwind-stability-cli-test-fd/critical.csv"),
    )
    .unwrap();
    assert_eq!(csv.lines().count(), 2, "{csv}");
    // with a database, --hydro-damping is a modal damping added on top of its radiation
    // damping (a sensitivity), as in `response`, no longer an error
    let mut a = args("costa3d", "6dof", "280");
    a.hydro = "fixed-periods".into();
    a.hydro_damping = 1.0;
    a.out = std::env::temp_dir().join("skewwind-stability-cli-test-fp-damping");
    let s = run(a).unwrap();
    assert!(s.contains("Critical mean wind speed"), "{s}");
}
