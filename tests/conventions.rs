//! Conventions where users meet them: the realistic `example-deck` model, the one
//! conversion from depth-normalised drag (wawi's and the textbooks' normalisation), and
//! the flutter header's note on the couplings the 18-derivative table drops.

use skewwind::coefficients::{self, Approach};
use skewwind::formulation::by_id;
use skewwind::formulation::scanlan::Convention;
use skewwind::record::{self, Point};
use skewwind::windtunnel::model::{fit_dataset, FitKind};
use skewwind::windtunnel::{self, Dataset};

/// `example-deck` is realistic under skewwind's normalisation (B for forces, B² for
/// moments): drag on the depth D = 3.5 m about 0.66, a lift slope below the thin
/// plate's 2π, a moment slope below π/2, and the classic quasi-steady signs; `example`
/// keeps its ten-times drag (the golden tables use it).
#[test]
fn example_deck_has_a_real_decks_magnitudes() {
    let deck = coefficients::load("example-deck").unwrap();
    let rec = record::point(
        by_id("costa3d").unwrap(),
        deck.as_ref(),
        &Point::new(0.0, 0.0, 30.0),
    )
    .unwrap();
    let (b, d) = (rec.B, rec.H);
    let cd_depth = rec.C_Ls[1] * b / d;
    assert!((0.5..1.2).contains(&cd_depth), "C_D on D = {cd_depth}");
    let cl_slope = rec.C_Ls_dtheta[2];
    assert!(
        (2.0..std::f64::consts::TAU).contains(&cl_slope),
        "{cl_slope}"
    );
    let cm_slope = -rec.C_Ls_dtheta[3];
    assert!(
        (0.3..std::f64::consts::FRAC_PI_2).contains(&cm_slope),
        "{cm_slope}"
    );
    // At β = 180° the drag has turned with the wind.
    let back = record::point(
        by_id("costa3d").unwrap(),
        deck.as_ref(),
        &Point::new(180.0, 0.0, 30.0),
    )
    .unwrap();
    assert!((back.C_Ls[1] + rec.C_Ls[1]).abs() < 0.01 * rec.C_Ls[1]);
    let example = coefficients::load("example").unwrap();
    let e = record::point(
        by_id("costa3d").unwrap(),
        example.as_ref(),
        &Point::new(0.0, 0.0, 30.0),
    )
    .unwrap();
    assert_eq!(e.C_Ls[1], 1.0);
}

/// The normal-wind point file (θ, wind-axis C_D on D, C_L, C_M, D, B) converts once, by
/// the wind-to-body rotation at β = 0 and the D/B renormalisation, written out here by
/// hand: C_y = cos θ (D/B) C_D − sin θ C_L, C_z = sin θ (D/B) C_D + cos θ C_L,
/// C_rx = −C_M. The file fits the same 2D model as the Ls point file it stands for, and
/// at θ = 0 the `normal` formulation's quasi-static derivatives are the textbook ones in
/// the depth normalisation: kP1* = −2 (D/B) C_D, kH5* = −2 C_L, kA5* = −2 C_M.
#[test]
fn depth_normalised_drag_converts_in_one_place() {
    let (d, b) = (3.5, 31.0);
    let rows = [
        (-4.0, 0.95, -0.40, -0.080),
        (-2.0, 0.82, -0.27, -0.045),
        (0.0, 0.76, -0.15, -0.014),
        (2.0, 0.80, 0.05, 0.020),
        (4.0, 0.92, 0.22, 0.052),
    ];
    let mut nw = String::from("# a normal-wind section test\ntheta_deg,C_D,C_L,C_M,D,B\n");
    let mut ls = String::from("beta_deg,theta_deg,Cx,Cy,Cz,Crx,Cry,Crz\n");
    for (t, cd, cl, cm) in rows {
        let th: f64 = f64::to_radians(t);
        let cdb = cd * d / b;
        let (cy, cz) = (
            th.cos() * cdb - th.sin() * cl,
            th.sin() * cdb + th.cos() * cl,
        );
        let got = windtunnel::from_depth_normalised(th, (cd, cl, cm), d, b).unwrap();
        let want = [0.0, cy, cz, -cm, 0.0, 0.0];
        for k in 0..6 {
            assert!((got[k] - want[k]).abs() < 1e-15, "theta {t}, {k}: {got:?}");
        }
        nw.push_str(&format!("{t},{cd},{cl},{cm},{d},{b}\n"));
        ls.push_str(&format!("0,{t},0,{cy},{cz},{},0,0\n", -cm));
    }
    let a = Dataset::from_points(&nw, "nw.csv").unwrap();
    let l = Dataset::from_points(&ls, "ls.csv").unwrap();
    let kind = FitKind::select(Approach::TwoD, None).unwrap();
    let degrees = kind.parse_degrees(None).unwrap();
    let ma = fit_dataset(&a, kind, degrees).unwrap().model;
    let ml = fit_dataset(&l, kind, degrees).unwrap().model;
    let f = by_id("normal").unwrap();
    let p = Point {
        b,
        h: d,
        convention: Convention::Scanlan,
        ..Point::new(0.0, 0.0, 30.0)
    };
    let ra = record::point(f, &ma, &p).unwrap();
    let rl = record::point(f, &ml, &p).unwrap();
    for k in 0..6 {
        assert!((ra.C_Ls[k] - rl.C_Ls[k]).abs() < 1e-12, "{k}");
        assert!((ra.C_Ls_dtheta[k] - rl.C_Ls_dtheta[k]).abs() < 1e-12, "{k}");
    }
    // At θ = 0 the wind and body axes coincide: C_D(D) = (B/D) C_y, C_L = C_z, C_M = −C_rx.
    let fd = ra.flutter_derivatives.unwrap();
    let (cd_depth, cl, cm) = (ra.C_Ls[1] * b / d, ra.C_Ls[2], -ra.C_Ls[3]);
    assert!((fd["P1"].jacobian + 2.0 * d / b * cd_depth).abs() < 1e-9);
    assert!((fd["H5"].jacobian + 2.0 * cl).abs() < 1e-9);
    assert!((fd["A5"].jacobian + 2.0 * cm).abs() < 1e-9);
    // Bad rows name the file, the line and the column.
    for (text, needle) in [
        ("theta_deg,C_D,C_L,C_M,D,B\n0,1,0,0,-3.5,31\n", "line 2"),
        (
            "theta_deg,C_D,C_L,C_M,D,B\n0,1,0,0,3.5,31\n1,1,0,0,3.5,30\n",
            "one file, one B",
        ),
        ("theta_deg,C_D,C_L,C_M,D\n0,1,0,0,3.5\n", "B"),
        ("theta_deg,C_D,C_L,C_M,D,B\n0,x,0,0,3.5,31\n", "C_D"),
    ] {
        let e = Dataset::from_points(text, "nw.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("nw.csv") && e.contains(needle), "{text:?}: {e}");
    }
    assert!(windtunnel::from_depth_normalised(0.0, (1.0, 0.0, 0.0), 0.0, 31.0).is_err());
}

/// The flutter header's dropped-coupling note is measured, not asserted: the library's
/// `dropped_coupling` equals the largest left-out entry of the record's full matrices,
/// turned to Ls here by hand and made k-free as eqs 107–108 make the kept ones; and on the
/// fits at β = 45° the lift per rotation about the girder's y axis is of the size of the
/// lift per torsion (the finding of the conventions issue).
#[test]
fn the_dropped_couplings_are_measured() {
    use skewwind::formulation::scanlan::dropped_coupling;
    use skewwind::formulation::Setting;
    use skewwind::frames::MeanWind;
    let model = coefficients::load("bjornafjord-constrained").unwrap();
    let f = by_id("costa3d").unwrap();
    let p = Point::new(45.0, 2.0, 30.0);
    let rec = record::point(f, model.as_ref(), &p).unwrap();
    let st = Setting {
        wind: MeanWind::from_degrees(45.0, 2.0, 30.0).unwrap(),
        section: skewwind::formulation::Section::default(),
        model: model.as_ref(),
    };
    let d = dropped_coupling(&f.linearise(&st).unwrap(), &st);
    // By hand: A_Ls = T A_Gw Tᵀ blockwise, T = T_LsGw(β, θ).
    let t = st.wind.t_ls_gw();
    let to_ls = |a: &Vec<Vec<f64>>| {
        let mut out = [[0.0; 6]; 6];
        for (r, row) in out.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                let (br, bc) = (r / 3 * 3, c / 3 * 3);
                for i in 0..3 {
                    for j in 0..3 {
                        *v += t[(r % 3, i)] * a[br + i][bc + j] * t[(c % 3, j)];
                    }
                }
            }
        }
        out
    };
    let ad = to_ls(rec.A_delta_Gw_jacobian.as_ref().unwrap());
    let add = to_ls(rec.A_deltadot_Gw_jacobian.as_ref().unwrap());
    let (b, q, qv) = (rec.B, 0.5 * rec.rho * rec.U * rec.U, 0.5 * rec.rho * rec.U);
    let kept = |i: usize| (1..=3).contains(&i);
    let (mut worst, mut kept_max) = (0.0f64, 0.0f64);
    for r in 0..6 {
        for c in 0..6 {
            let n = (r >= 3) as i32 + (c >= 3) as i32;
            for v in [ad[r][c] / (q * b.powi(n)), add[r][c] / (qv * b.powi(n + 1))] {
                if kept(r) && kept(c) {
                    kept_max = kept_max.max(v.abs());
                } else {
                    worst = worst.max(v.abs());
                }
            }
        }
    }
    assert!(
        (d.value.abs() - worst).abs() < 1e-9 * worst,
        "{d:?} vs {worst}"
    );
    assert!((d.kept - kept_max).abs() < 1e-9 * kept_max);
    // The kept maximum is the largest |derivative| of the record.
    let fd = rec.flutter_derivatives.unwrap();
    let largest = fd.values().fold(0.0f64, |m, x| m.max(x.jacobian.abs()));
    assert!((largest - kept_max).abs() < 1e-9 * kept_max);
    // Lift per rotation about y vs lift per torsion (k²H3*), both k-free.
    let lift_ry = ad[2][4] / (q * b);
    let h3 = fd["H3"].jacobian;
    assert!(
        (0.5..2.0).contains(&(lift_ry.abs() / h3.abs())),
        "{lift_ry} vs {h3}"
    );
    assert!(d.ratio() > 0.5, "{d:?}");
}
