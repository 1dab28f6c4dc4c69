use approx::assert_relative_eq;
use rand::seq::SliceRandom;
use rand::SeedableRng;
use skewwind::bridge::assembly::{assemble, model_entries, Matrix6, NodalEntry};
use skewwind::bridge::damping::{structural_damping, Rayleigh, RayleighMass};
use skewwind::bridge::*;

fn model(hydro: PontoonHydro, supports: Supports) -> BridgeModel {
    BridgeModel::build(
        &GeometryParams::default(),
        BridgeProperties::thesis().unwrap(),
        hydro,
        ModelOptions {
            girder_axial_force: 0.0,
            supports,
        },
    )
    .unwrap()
}

fn max_abs_diff(a: &faer::Mat<f64>, b: &faer::Mat<f64>) -> f64 {
    let mut d: f64 = 0.0;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            d = d.max((a[(i, j)] - b[(i, j)]).abs());
        }
    }
    d
}

#[test]
fn assembly_is_invariant_to_element_order_and_symmetric() {
    let g = GeometryParams::default().generate().unwrap();
    let p = BridgeProperties::thesis().unwrap();
    let (mut el, mut nd) = model_entries(&g, &p, &ModelOptions::default()).unwrap();
    let (k1, m1) = assemble(g.n_nodes(), &el, &nd).unwrap();
    let mut rng = rand::rngs::SmallRng::seed_from_u64(6);
    el.shuffle(&mut rng);
    nd.shuffle(&mut rng);
    let (k2, m2) = assemble(g.n_nodes(), &el, &nd).unwrap();
    let kmax = (0..k1.nrows())
        .map(|i| k1[(i, i)].abs())
        .fold(0.0, f64::max);
    assert!(max_abs_diff(&k1, &k2) <= 1e-12 * kmax);
    let mmax = (0..m1.nrows())
        .map(|i| m1[(i, i)].abs())
        .fold(0.0, f64::max);
    assert!(max_abs_diff(&m1, &m2) <= 1e-12 * mmax);
    let kt = k1.transpose().to_owned();
    let mt = m1.transpose().to_owned();
    assert!(max_abs_diff(&k1, &kt) <= 1e-12 * kmax);
    assert!(max_abs_diff(&m1, &mt) <= 1e-12 * mmax);
    // bad node index is an error, not a panic
    let bad = [NodalEntry {
        node: 10_000,
        k: Matrix6::zeros(),
        m: Matrix6::zeros(),
    }];
    assert!(assemble(g.n_nodes(), &[], &bad).is_err());
}

#[test]
fn total_mass_and_rigid_body_checks() {
    let m = model(PontoonHydro::none(), Supports::Eliminated);
    let n = m.n_dofs();
    let g = &m.geometry;
    let girder_len: f64 = g
        .girder_nodes
        .windows(2)
        .map(|w| (w[1] - w[0]).norm())
        .sum();
    let expected = 17850.0 * girder_len + 49.0 * (7200.0 * 14.5 + 985.0e3);
    for dir in 0..3 {
        let u: Vec<f64> = (0..n)
            .map(|d| if d % 6 == dir { 1.0 } else { 0.0 })
            .collect();
        let mut e = 0.0;
        for i in 0..n {
            for j in 0..n {
                e += u[i] * m.m[(i, j)] * u[j];
            }
        }
        assert_relative_eq!(e, expected, max_relative = 1e-12);
    }
    assert_relative_eq!(expected, 1.426_305e8, max_relative = 1e-6);
    // rigid vertical translation is resisted only by the 49 heave springs
    let mut ku = 0.0;
    for i in (2..n).step_by(6) {
        for j in (2..n).step_by(6) {
            ku += m.k[(i, j)];
        }
    }
    assert_relative_eq!(ku, 49.0 * 7459.0e3, max_relative = 1e-9);
    // a horizontal rigid translation meets no stiffness at all (free-floating)
    let mut kx = 0.0;
    for i in (0..n).step_by(6) {
        for j in (0..n).step_by(6) {
            kx += m.k[(i, j)];
        }
    }
    assert!(kx.abs() <= 1e-3, "rigid X translation: {kx}");
}

#[test]
fn added_mass_enters_in_pontoon_axes() {
    let base = model(PontoonHydro::none(), Supports::Eliminated);
    let mut with = base.clone();
    with.set_added_mass([1.0e6, 0.0, 0.0, 0.0, 0.0, 0.0])
        .unwrap();
    // pontoon 24 (mid-span) surge = girder y = global -X... check the block
    let p = 24;
    let node = base.geometry.pontoon_node_index(p);
    let yg = base.geometry.pontoon_frames[p].row(0);
    for i in 0..3 {
        for j in 0..3 {
            let d = with.m[(6 * node + i, 6 * node + j)] - base.m[(6 * node + i, 6 * node + j)];
            assert_relative_eq!(d, 1.0e6 * yg[i] * yg[j], epsilon = 1e-6);
        }
    }
    // at mid-span the girder runs along +X, so surge is along +Y
    assert_relative_eq!(yg[1], 1.0, epsilon = 1e-4);
    assert!(with
        .set_added_mass([-1.0, 0.0, 0.0, 0.0, 0.0, 0.0])
        .is_err());
}

#[test]
fn rayleigh_eqs_195_196() {
    let r = Rayleigh::thesis();
    let w1 = std::f64::consts::TAU / 120.0;
    let w2 = std::f64::consts::TAU;
    assert_relative_eq!(r.damping_ratio(w1), 0.005, max_relative = 1e-12);
    assert_relative_eq!(r.damping_ratio(w2 / 2.0), 0.005, max_relative = 1e-12);
    assert_relative_eq!(
        r.a0,
        2.0 * 0.005 * w1 * (w2 / 2.0) / (w1 + w2 / 2.0),
        max_relative = 1e-12
    );
    assert_relative_eq!(r.a0, 5.1503e-4, max_relative = 1e-4);
    assert_relative_eq!(r.a1, 3.1309e-3, max_relative = 1e-4);
    let same = Rayleigh::from_periods(120.0, 0.005, 2.0, 0.005).unwrap();
    assert_relative_eq!(same.a0, r.a0);
    assert!(Rayleigh::from_periods(2.0, 0.005, 2.0, 0.005).is_err());
    assert!(Rayleigh::from_periods(-2.0, 0.005, 2.0, 0.005).is_err());
    // with vs without added mass in a0 M
    let m = model(PontoonHydro::calibrated().unwrap(), Supports::Eliminated);
    let c1 = structural_damping(&m, &r, RayleighMass::WithAddedMass);
    let c2 = structural_damping(&m, &r, RayleighMass::Structural);
    let node = m.geometry.pontoon_node_index(0);
    let d = 6 * node + 2; // heave-ish (vertical) global DOF
    assert_relative_eq!(
        c1[(d, d)] - c2[(d, d)],
        r.a0 * m.hydro.added_mass[2],
        max_relative = 1e-9
    );
    // hydrodynamic damping: zero by default
    let ch = m.hydrodynamic_damping();
    assert_eq!(
        max_abs_diff(&ch, &faer::Mat::zeros(m.n_dofs(), m.n_dofs())),
        0.0
    );
}
