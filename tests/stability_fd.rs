//! Issue 15, frequency-dependent derivatives: Theodorsen's function, the flat plate's
//! derivatives against the quasi-steady section, the p-k iteration against the k-method
//! and Selberg's formula, the derivatives file (`derivations/stability.md` § 6).

use skewwind::formulation::scanlan::FlutterDerivatives;
use skewwind::stability::derivatives::{DerivativeSource, FlatPlate, QuasiSteady, Table};
use skewwind::stability::pk::{k_method_2dof, pk_critical, selberg, FdProblem, FdSection};
use skewwind::stability::section::Section2;
use skewwind::stability::theodorsen::{flat_plate, theodorsen};
use skewwind::stability::{critical, Kind, SearchOptions, Stability};
use std::f64::consts::PI;

fn section(zeta: f64) -> Section2 {
    Section2 {
        mass: 2e4,
        inertia: 1.8e6,
        f_h: 0.15,
        f_alpha: 0.4,
        zeta_h: zeta,
        zeta_alpha: zeta,
        rho: 1.25,
        b: 31.0,
        // the quasi-steady flat plate about mid-chord
        cl_slope: 2.0 * PI,
        cm_slope: 0.5 * PI,
        cd: 0.0,
    }
}

#[test]
fn theodorsen_function_matches_its_tabulated_values() {
    // Bisplinghoff, Ashley & Halfman, Table 5-1 (F, G at k = bω/U)
    for (k, f, g) in [
        (0.1, 0.8319, -0.1723),
        (0.2, 0.7276, -0.1886),
        (0.5, 0.5979, -0.1507),
        (1.0, 0.5394, -0.1003),
    ] {
        let (ff, gg) = theodorsen(k);
        assert!((ff - f).abs() < 6e-4, "F({k}) = {ff}, table {f}");
        assert!((gg - g).abs() < 6e-4, "G({k}) = {gg}, table {g}");
    }
    // C(∞) = 1/2; at k = 10, F = 0.5006, G = -0.0124
    let (f, g) = theodorsen(10.0);
    assert!(
        (f - 0.5006).abs() < 2e-4 && (g + 0.0124).abs() < 2e-4,
        "C(10) = {f} {g}"
    );
}

#[test]
fn flat_plate_derivatives_tend_to_the_quasi_steady_section() {
    // As K → 0 the circulatory derivatives (H1, H3, A1, A3) are the quasi-steady flat plate
    // of Section2 (written by hand, independently); the section's matrices are the
    // p-k problem's at small K.
    let kk = 1e-4;
    let x = flat_plate(kk);
    assert!((kk * x[6] + 2.0 * PI).abs() < 1e-3, "K H1* = {}", kk * x[6]);
    assert!((kk * kk * x[8] - 2.0 * PI).abs() < 1e-3);
    assert!((kk * x[12] + 0.5 * PI).abs() < 1e-3);
    assert!((kk * kk * x[14] - 0.5 * PI).abs() < 1e-3);
    let s = section(0.005);
    let qs = s.qs_problem().unwrap();
    let fd = FdSection::new(s, &FlatPlate).unwrap();
    let (u, omega) = (40.0, kk * 40.0 / 31.0);
    let (ka, ca) = fd.aero(u, omega).unwrap();
    let scale_k = u * u * qs.k_hat[(0, 1)].abs();
    let scale_c = u * qs.c_hat[(0, 0)].abs();
    // stiffness: α columns (H3, A3); damping: ḣ column (H1, A1)
    for (i, j) in [(0, 1), (1, 1)] {
        let d = (ka[(i, j)] - u * u * qs.k_hat[(i, j)]).abs() / scale_k;
        assert!(
            d < 1e-3,
            "K_ae[{i}{j}] {} vs {}",
            ka[(i, j)],
            u * u * qs.k_hat[(i, j)]
        );
    }
    for (i, j) in [(0, 0), (1, 0)] {
        let d = (ca[(i, j)] - u * qs.c_hat[(i, j)]).abs() / scale_c;
        assert!(
            d < 1e-3,
            "C_ae[{i}{j}] {} vs {}",
            ca[(i, j)],
            u * qs.c_hat[(i, j)]
        );
    }
}

#[test]
fn pk_with_quasi_steady_derivatives_reproduces_the_quasi_steady_solver() {
    // The same k-free derivatives through the p-k route: K cancels, so the critical speed
    // equals the state-space solver's.
    let s = section(0.005);
    let qs = s.qs_problem().unwrap();
    let opt = SearchOptions::default();
    let Stability::Unstable(c_qs) = critical(&qs, &opt).unwrap() else {
        panic!("the QS section must flutter")
    };
    // the section's k-free derivatives in the thesis convention (h = Δz, α = −Δrx)
    let mut d = [0.0; 18];
    d[6] = -(s.cl_slope + s.cd); // kH1
    d[8] = -s.cl_slope; // k²H3 (thesis: α = −Δrx flips the column)
    d[12] = s.cm_slope; // kA1 (thesis: M = −m_rx flips the row)
    d[14] = s.cm_slope; // k²A3 (both flip)
    let src = QuasiSteady(FlutterDerivatives(d));
    let fd = FdSection::new(s, &src).unwrap();
    let r = pk_critical(&fd, &opt).unwrap();
    let Stability::Unstable(c) = r.stability else {
        panic!("p-k must find the flutter")
    };
    assert_eq!(c.kind, Kind::Flutter);
    assert!((c.u - c_qs.u).abs() < 1e-5, "p-k {} vs QS {}", c.u, c_qs.u);
    assert!((c.root.lambda.im - c_qs.root.lambda.im).abs() < 1e-6);
}

#[test]
fn flat_plate_pk_equals_the_k_method_and_is_near_selberg() {
    // zero structural damping: at the flutter point p-k and the k-method solve the same
    // equation by different means
    for (f_h, f_a) in [(0.15, 0.4), (0.1, 0.3), (0.2, 0.5)] {
        let s = Section2 {
            f_h,
            f_alpha: f_a,
            ..section(0.0)
        };
        let fd = FdSection::new(s, &FlatPlate).unwrap();
        let opt = SearchOptions {
            u_max: 300.0,
            du: 2.0,
            u_tol: 1e-7,
        };
        let r = pk_critical(&fd, &opt).unwrap();
        let Stability::Unstable(c) = r.stability else {
            panic!("the flat plate must flutter below 300 m/s")
        };
        assert_eq!(c.kind, Kind::Flutter);
        let (uk, wk) = k_method_2dof(&fd, 0.05, 20.0, 400)
            .unwrap()
            .expect("k-method root");
        assert!(
            (c.u - uk).abs() < 1e-5 * uk,
            "p-k {} vs k-method {uk} (f_h {f_h}, f_α {f_a})",
            c.u
        );
        assert!((c.root.lambda.im - wk).abs() < 1e-5 * wk);
        let us = selberg(&s).unwrap();
        eprintln!(
            "f_h {f_h} f_a {f_a}: p-k {:.6} m/s at {:.6} rad/s, k-method {uk:.6}, Selberg {us:.4}",
            c.u, c.root.lambda.im
        );
        assert!(
            (c.u / us - 1.0).abs() < 0.03,
            "p-k {} vs Selberg {us} (f_h {f_h}, f_α {f_a})",
            c.u
        );
        if (f_h, f_a) == (0.15, 0.4) {
            // the thesis' warning: quasi-steady flutter lies far below the unsteady one
            let qs = section(0.005).qs_problem().unwrap();
            let Stability::Unstable(q) = critical(&qs, &SearchOptions::default()).unwrap() else {
                panic!("the QS section must flutter")
            };
            eprintln!("QS flat plate section: {:.4} m/s", q.u);
            assert!(c.u > 1.5 * q.u, "flat plate {} vs QS {}", c.u, q.u);
        }
    }
}

fn flat_plate_csv(beta: Option<&[f64]>, convention: &str) -> String {
    let mut s = format!("# convention: {convention}\n");
    let names: Vec<String> = skewwind::formulation::scanlan::NAMES
        .iter()
        .map(|n| n.to_string())
        .collect();
    s.push_str(if beta.is_some() {
        "beta_deg,u_red,"
    } else {
        "u_red,"
    });
    s.push_str(&names.join(","));
    s.push('\n');
    let bs: Vec<Option<f64>> = match beta {
        Some(b) => b.iter().map(|x| Some(*x)).collect(),
        None => vec![None],
    };
    for b in bs {
        for i in 0..=400 {
            let ured = 0.5 + 0.25 * i as f64;
            let x = flat_plate(2.0 * PI / ured);
            if let Some(b) = b {
                s.push_str(&format!("{b},"));
            }
            s.push_str(&format!("{ured}"));
            for v in x {
                s.push_str(&format!(",{v:.12e}"));
            }
            s.push('\n');
        }
    }
    s
}

#[test]
fn a_tabulated_flat_plate_gives_the_analytic_critical_speed() {
    let s = section(0.0);
    let opt = SearchOptions {
        u_max: 300.0,
        du: 2.0,
        u_tol: 1e-6,
    };
    let exact = match pk_critical(&FdSection::new(s, &FlatPlate).unwrap(), &opt)
        .unwrap()
        .stability
    {
        Stability::Unstable(c) => c.u,
        _ => panic!(),
    };
    for beta in [None, Some(&[-10.0, 0.0, 10.0][..])] {
        let t = Table::parse(&flat_plate_csv(beta, "scanlan-wind"), "flat.csv").unwrap();
        let fd = FdSection::new(s, &t).unwrap();
        let r = pk_critical(&fd, &opt).unwrap();
        assert!(r.u_start > 0.0);
        let Stability::Unstable(c) = r.stability else {
            panic!()
        };
        // linear interpolation at Δu_red = 0.25
        assert!(
            (c.u / exact - 1.0).abs() < 2e-3,
            "table {} vs analytic {exact}",
            c.u
        );
    }
    // the same table in the thesis convention (signs of H2, H3, A1, A4 and of nothing else
    // flip for a flat plate) gives the same answer
    let thesis = {
        let mut x = String::new();
        for line in flat_plate_csv(None, "thesis").lines() {
            if line.starts_with('#') || line.starts_with("u_red") {
                x.push_str(line);
                x.push('\n');
                continue;
            }
            let mut v: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
            for name in ["P2", "P3", "H2", "H3", "A1", "A4", "A5", "A6"] {
                let i = 1 + skewwind::formulation::scanlan::NAMES
                    .iter()
                    .position(|n| *n == name)
                    .unwrap();
                v[i] = -v[i];
            }
            x.push_str(
                &v.iter()
                    .map(|c| format!("{c:.12e}"))
                    .collect::<Vec<_>>()
                    .join(","),
            );
            x.push('\n');
        }
        x
    };
    let t = Table::parse(&thesis, "flat-thesis.csv").unwrap();
    let c = match pk_critical(&FdSection::new(s, &t).unwrap(), &opt)
        .unwrap()
        .stability
    {
        Stability::Unstable(c) => c.u,
        _ => panic!(),
    };
    assert!((c / exact - 1.0).abs() < 2e-3);
}

#[test]
fn derivative_files_with_errors_name_the_file_and_row() {
    let good = flat_plate_csv(None, "scanlan-wind");
    // set one cell (line index, field index) of `good`
    let with = |line: usize, field: usize, v: &str| -> String {
        let mut l: Vec<String> = good.lines().map(str::to_string).collect();
        let mut cells: Vec<String> = l[line].split(',').map(str::to_string).collect();
        cells[field] = v.into();
        l[line] = cells.join(",");
        l.join("\n")
    };
    let cases: Vec<(String, &str)> = vec![
        (good.replacen("u_red,", "speed,", 1), "unknown column"),
        (
            good.replacen("u_red,P1,", "u_red,", 1),
            "flat.csv:2: missing column P1",
        ),
        (good.replacen(",A6\n", ",A6,A6\n", 1), "appears twice"),
        (good.replacen(",A6\n", ",A6,P1\n", 1), "appears twice"),
        (
            "# convention: sideways\nu_red\n".to_string(),
            "unknown convention",
        ),
        (with(2, 17, ""), "flat.csv:3: A5 = \"\" is not a number"),
        (with(2, 3, "inf"), "flat.csv:3: P3 = inf is not finite"),
        (with(4, 7, "NaN"), "flat.csv:5: H1 = NaN is not finite"),
        (with(2, 4, "x"), "flat.csv:3: P4 = \"x\" is not a number"),
        (with(2, 0, "-1"), "flat.csv:3: u_red = -1 must be positive"),
        (with(3, 0, "0.5"), "repeats a reduced velocity"),
        (
            format!("{}\n0.5,1", good.trim_end()),
            "fields, the header has 19",
        ),
        ("u_red,P1\n".to_string(), "missing column P2"),
    ];
    for (text, want) in cases {
        let e = Table::parse(&text, "flat.csv").unwrap_err().to_string();
        assert!(e.contains(want), "{e:?} should contain {want:?}");
        assert!(e.contains("flat.csv"), "{e:?}");
    }
    // reduced velocities not covering the search: an error naming the file
    let short: String = good
        .lines()
        .filter(|l| {
            !l.starts_with(|c: char| c.is_ascii_digit())
                || l.split(',').next().unwrap().parse::<f64>().unwrap() < 5.0
        })
        .map(|l| format!("{l}\n"))
        .collect();
    let t = Table::parse(&short, "short.csv").unwrap();
    let fd = FdSection::new(section(0.0), &t).unwrap();
    let e = pk_critical(
        &fd,
        &SearchOptions {
            u_max: 300.0,
            du: 2.0,
            u_tol: 1e-6,
        },
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("short.csv") && e.contains("outside the table"),
        "{e}"
    );
    // β out of the table's range
    let t = Table::parse(&flat_plate_csv(Some(&[5.0, 10.0]), "scanlan"), "yaw.csv").unwrap();
    let e = t.at(0.0, 1.0).unwrap_err().to_string();
    assert!(e.contains("yaw.csv") && e.contains("β range"), "{e}");
}

#[test]
fn pk_damping_curves_cross_zero_at_the_critical_speed() {
    use skewwind::stability::pk::pk_damping_curves;
    let s = section(0.005);
    let fd = FdSection::new(s, &FlatPlate).unwrap();
    let opt = SearchOptions {
        u_max: 300.0,
        du: 2.0,
        u_tol: 1e-7,
    };
    let Stability::Unstable(c) = pk_critical(&fd, &opt).unwrap().stability else {
        panic!("the flat plate must flutter")
    };
    let us: Vec<f64> = (1..=60).map(|i| 1.2 * c.u * i as f64 / 60.0).collect();
    let curves = pk_damping_curves(&fd, &us, 2.0).unwrap();
    let f0 = c.root0.frequency_hz();
    let (_, pts) = curves
        .iter()
        .find(|(f, _)| (f - f0).abs() < 1e-12)
        .expect("the critical branch has a curve");
    let cross = pts
        .windows(2)
        .find(|w| w[0].1 > 0.0 && w[1].1 <= 0.0)
        .map(|w| w[0].0 + (w[1].0 - w[0].0) * w[0].1 / (w[0].1 - w[1].1))
        .expect("the critical branch's damping crosses zero");
    assert!(
        (cross / c.u - 1.0).abs() < 5e-3,
        "curve zero {cross} vs p-k {}",
        c.u
    );
    // the damping is positive well below the critical speed on every branch
    for (_, p) in &curves {
        assert!(p.iter().filter(|x| x.0 < 0.8 * c.u).all(|x| x.1 > 0.0));
    }
}
