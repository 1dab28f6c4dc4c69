use approx::assert_relative_eq;
use nalgebra::{Matrix3, Rotation3, SMatrix, Vector3};
use proptest::prelude::*;
use skewwind::bridge::element::*;

fn girder() -> BeamSection {
    BeamSection {
        e: 210e9,
        g: 80.77e9,
        area: 1.43,
        iy: 2.67,
        iz: 114.8,
        j: 6.88,
        mass_per_length: [17850.0; 3],
        torsional_mass_per_length: 17850.0 * (2.67 + 114.8) / 1.43,
        ey: 0.0,
        ez: 0.0,
    }
}

/// The six rigid-body motions of a beam from (0,0,0) to (L,0,0), local DOFs.
fn rigid_modes(l: f64) -> Vec<SMatrix<f64, 12, 1>> {
    let mut out = Vec::new();
    for t in 0..3 {
        let mut v = SMatrix::<f64, 12, 1>::zeros();
        v[t] = 1.0;
        v[6 + t] = 1.0;
        out.push(v);
    }
    for r in 0..3 {
        let mut w = Vector3::zeros();
        w[r] = 1.0;
        let mut v = SMatrix::<f64, 12, 1>::zeros();
        let u2 = w.cross(&Vector3::new(l, 0.0, 0.0));
        for i in 0..3 {
            v[3 + i] = w[i];
            v[6 + i] = u2[i];
            v[9 + i] = w[i];
        }
        out.push(v);
    }
    out
}

fn sym_eigs(m: &Matrix12) -> Vec<f64> {
    let mut e: Vec<f64> = m.symmetric_eigen().eigenvalues.iter().copied().collect();
    e.sort_by(|a, b| a.total_cmp(b));
    e
}

#[test]
fn printed_entries_eqs_182_184() {
    let s = girder();
    let l = 25.0;
    let k = local_stiffness(&s, l).unwrap();
    assert_relative_eq!(k[(0, 0)], 210e9 * 1.43 / 25.0);
    assert_relative_eq!(k[(1, 5)], 6.0 * 210e9 * 114.8 / 625.0);
    assert_relative_eq!(k[(2, 4)], -6.0 * 210e9 * 2.67 / 625.0);
    // K12 of eq. 183: (5,3) = +6EIy/L^2, (6,2) = -6EIz/L^2; K21 = K12^T
    assert_relative_eq!(k[(4, 8)], 6.0 * 210e9 * 2.67 / 625.0);
    assert_relative_eq!(k[(5, 7)], -6.0 * 210e9 * 114.8 / 625.0);
    assert_relative_eq!(k[(7, 5)], k[(5, 7)]);
    assert_relative_eq!(k[(1, 11)], 6.0 * 210e9 * 114.8 / 625.0);
    assert_relative_eq!(k[(11, 1)], k[(1, 11)]);
    assert!(
        (k[(7, 5)] - k[(1, 11)]).abs() > 1.0,
        "K21 != K12 (eq. 183 misprint)"
    );
    let m = local_consistent_mass(&s, l).unwrap();
    assert_relative_eq!(m[(0, 0)], 17850.0 * 25.0 / 3.0, max_relative = 1e-14);
    assert_relative_eq!(
        m[(1, 1)],
        17850.0 * 25.0 * 13.0 / 35.0,
        max_relative = 1e-14
    );
    assert_relative_eq!(
        m[(1, 11)],
        -17850.0 * 25.0 * 13.0 * 25.0 / 420.0,
        max_relative = 1e-14
    );
    assert_relative_eq!(
        m[(4, 10)],
        -17850.0 * 25.0f64.powi(3) / 140.0,
        max_relative = 1e-14
    );
}

#[test]
fn element_matrices_are_isotropic_for_a_circular_section() {
    // Iy = Iz: rotating the element about its own axis must not change K, K_G or M.
    // This is what catches the printed +N L/30 in eq. (187).
    let s = BeamSection {
        iy: 5.53,
        iz: 5.53,
        ..girder()
    };
    let l = 14.5;
    let r = *Rotation3::from_axis_angle(&Vector3::x_axis(), 0.7).matrix();
    for m in [
        local_stiffness(&s, l).unwrap(),
        local_geometric_stiffness(&s, l, 3.0e7).unwrap(),
        local_consistent_mass(&s, l).unwrap(),
    ] {
        let rotated = to_global(&r, &m);
        assert_relative_eq!(rotated, m, max_relative = 1e-10, epsilon = 1e-6 * m.amax());
    }
}

#[test]
fn geometric_stiffness_sign_convention() {
    // Tension-positive N: a tensioned pinned-pinned beam is stiffer.
    let s = girder();
    let l = 25.0;
    let kg = local_geometric_stiffness(&s, l, 1.0e7).unwrap();
    // half-sine-like rotation field (theta_z1 = 1, theta_z2 = -1): positive work
    let mut v = SMatrix::<f64, 12, 1>::zeros();
    v[5] = 1.0;
    v[11] = -1.0;
    let e = (v.transpose() * kg * v)[0];
    assert_relative_eq!(
        e,
        1.0e7 / l * (2.0 * 2.0 * l * l / 15.0 + 2.0 * l * l / 30.0),
        max_relative = 1e-12
    );
    assert!(e > 0.0);
    // rigid translations do no work
    for r in &rigid_modes(l)[..3] {
        assert_relative_eq!((kg * r).norm(), 0.0, epsilon = 1e-6);
    }
    // torsional term: N e0^2 / L
    assert_relative_eq!(
        kg[(3, 3)],
        1.0e7 * (2.67 + 114.8) / 1.43 / l,
        max_relative = 1e-12
    );
}

#[test]
fn eccentric_mass_matches_kinetic_energy() {
    // m_theta is the polar mass inertia about the reference (shear-centre)
    // axis and the centroid sits at (e_y, e_z): v_c = v - e_z theta_x,
    // w_c = w + e_y theta_x. A pure rotation theta_x = 1 then has
    // 2T = m_theta L, and a rotation about the centroid (v = e_z, w = -e_y,
    // centroid at rest) has 2T = (m_theta - m e^2) L (parallel-axis theorem).
    let s = BeamSection {
        ey: 0.4,
        ez: -0.9,
        ..girder()
    };
    let l = 25.0;
    let m = local_consistent_mass(&s, l).unwrap();
    let mut v = SMatrix::<f64, 12, 1>::zeros();
    v[3] = 1.0;
    v[9] = 1.0;
    let twice_t = (v.transpose() * m * v)[0];
    assert_relative_eq!(
        twice_t,
        s.torsional_mass_per_length * l,
        max_relative = 1e-12
    );
    let mut c = v;
    for n in [0, 6] {
        c[n + 1] = s.ez;
        c[n + 2] = -s.ey;
    }
    let about_centroid = (c.transpose() * m * c)[0];
    let e2 = s.ey * s.ey + s.ez * s.ez;
    assert_relative_eq!(
        about_centroid,
        (s.torsional_mass_per_length - s.mass_per_length[0] * e2) * l,
        max_relative = 1e-12
    );
    // theta_x1 - theta_z2 coupling: +14 m e_z L^2 / 420 (printed with a minus in eq. 191)
    assert_relative_eq!(
        m[(3, 11)],
        14.0 * s.mass_per_length[1] * s.ez * l * l / 420.0,
        max_relative = 1e-12
    );
}

fn section_strategy() -> impl Strategy<Value = (BeamSection, f64)> {
    (
        0.1f64..5.0,
        0.1f64..200.0,
        0.1f64..200.0,
        0.1f64..20.0,
        100.0f64..50000.0,
        1.0f64..100.0,
        -1.0f64..1.0,
        -1.0f64..1.0,
        (0.3f64..3.0, 0.3f64..3.0),
    )
        .prop_map(|(a, iy, iz, j, m, l, ey, ez, (fy, fz))| {
            let masses = [m, m * fy, m * fz];
            let sec = BeamSection {
                e: 210e9,
                g: 80.77e9,
                area: a,
                iy,
                iz,
                j,
                mass_per_length: masses,
                torsional_mass_per_length: m * (iy + iz) / a,
                ey,
                ez,
            };
            (
                BeamSection {
                    torsional_mass_per_length: sec
                        .torsional_mass_about_reference(m * (iy + iz) / a),
                    ..sec
                },
                l,
            )
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn stiffness_psd_with_six_rigid_body_modes((s, l) in section_strategy(), ax in -3.0f64..3.0, az in -3.0f64..3.0) {
        let k = local_stiffness(&s, l).unwrap();
        prop_assert!((k - k.transpose()).amax() <= 1e-12 * k.amax());
        for r in rigid_modes(l) {
            prop_assert!((k * r).norm() <= 1e-9 * k.amax() * r.norm());
        }
        let e = sym_eigs(&k);
        let tol = 1e-10 * e[11];
        prop_assert!(e[..6].iter().all(|v| v.abs() <= tol), "six zero eigenvalues: {:?}", &e[..6]);
        prop_assert!(e[6] > tol, "exactly six: {:?}", e[6]);
        // invariant under a rotation to global axes
        let r: Matrix3<f64> = *Rotation3::from_euler_angles(ax, 0.3, az).matrix();
        let eg = sym_eigs(&to_global(&r, &k));
        for (a, b) in e.iter().zip(&eg) {
            prop_assert!((a - b).abs() <= 1e-9 * e[11]);
        }
    }

    #[test]
    fn mass_spd((s, l) in section_strategy()) {
        // m_theta about the reference axis includes the parallel-axis m e^2
        let m = local_consistent_mass(&s, l).unwrap();
        prop_assert!((m - m.transpose()).amax() <= 1e-12 * m.amax());
        let e = sym_eigs(&m);
        prop_assert!(e[0] > 0.0, "smallest eigenvalue {}", e[0]);
        // total translational mass m_t L in each direction t (m_x, m_y, m_z kept apart)
        for t in 0..3 {
            let r = &rigid_modes(l)[t];
            let want = s.mass_per_length[t] * l;
            prop_assert!(((r.transpose() * m * r)[0] - want).abs() <= 1e-9 * want);
        }
    }
}

#[test]
fn invalid_input_is_an_error() {
    let s = girder();
    assert!(local_stiffness(&s, 0.0).is_err());
    assert!(local_stiffness(&BeamSection { area: -1.0, ..s }, 1.0).is_err());
    assert!(local_geometric_stiffness(&s, 1.0, f64::NAN).is_err());
    assert!(local_consistent_mass(
        &BeamSection {
            mass_per_length: [1.0, 0.0, 1.0],
            ..s
        },
        1.0
    )
    .is_err());
}

#[test]
fn clamped_beam_assembled_matches_euler_bernoulli() {
    // 20 straight elements, clamped-clamped: f1 = 4.7300^2 / (2 pi L^2) sqrt(EI/m)
    use skewwind::bridge::assembly::{assemble, ElementEntry};
    use skewwind::bridge::modal::generalized_eigen;
    let s = girder();
    let (ne, le) = (20usize, 25.0);
    let k = local_stiffness(&s, le).unwrap();
    let m = local_consistent_mass(&s, le).unwrap();
    let elems: Vec<ElementEntry> = (0..ne)
        .map(|e| ElementEntry {
            nodes: [e, e + 1],
            k,
            m,
        })
        .collect();
    let (kg, mg) = assemble(ne + 1, &elems, &[]).unwrap();
    let free: Vec<usize> = (6..6 * ne).collect();
    let kr = faer::Mat::from_fn(free.len(), free.len(), |i, j| kg[(free[i], free[j])]);
    let mr = faer::Mat::from_fn(free.len(), free.len(), |i, j| mg[(free[i], free[j])]);
    let (w2, _) = generalized_eigen(kr.as_ref(), mr.as_ref(), 3).unwrap();
    let ltot = ne as f64 * le;
    let f_exact = |ei: f64| {
        4.730_040_745f64.powi(2) / (std::f64::consts::TAU * ltot * ltot)
            * (ei / s.mass_per_length[2]).sqrt()
    };
    let f1 = w2[0].sqrt() / std::f64::consts::TAU;
    // lowest: vertical bending (Iy); consistent mass converges from above
    assert_relative_eq!(f1, f_exact(s.e * s.iy), max_relative = 1e-5);
}

/// Independent check of every entry of eqs (189)–(192), eccentric terms
/// included: for fields the shape functions represent exactly (cubic v, w;
/// linear u, theta_x) the quadratic form must equal the kinetic energy
/// 2T = ∫ m (u² + (v - e_z θ)² + (w + e_y θ)²) + (m_θ - m e²) θ² dx,
/// integrated by 5-point Gauss quadrature (exact for degree 6).
#[test]
fn consistent_mass_equals_exact_kinetic_energy() {
    let s = BeamSection {
        ey: 0.7,
        ez: -0.45,
        ..girder()
    };
    let l = 25.0;
    let m = local_consistent_mass(&s, l).unwrap();
    let gauss = [
        (0.0, 128.0 / 225.0),
        (
            -(5.0 - 2.0 * (10.0f64 / 7.0).sqrt()).sqrt() / 3.0,
            (322.0 + 13.0 * 70f64.sqrt()) / 900.0,
        ),
        (
            (5.0 - 2.0 * (10.0f64 / 7.0).sqrt()).sqrt() / 3.0,
            (322.0 + 13.0 * 70f64.sqrt()) / 900.0,
        ),
        (
            -(5.0 + 2.0 * (10.0f64 / 7.0).sqrt()).sqrt() / 3.0,
            (322.0 - 13.0 * 70f64.sqrt()) / 900.0,
        ),
        (
            (5.0 + 2.0 * (10.0f64 / 7.0).sqrt()).sqrt() / 3.0,
            (322.0 - 13.0 * 70f64.sqrt()) / 900.0,
        ),
    ];
    // Hermite shape functions on xi in [0, 1]
    let herm = |xi: f64| {
        [
            1.0 - 3.0 * xi * xi + 2.0 * xi.powi(3),
            l * (xi - 2.0 * xi * xi + xi.powi(3)),
            3.0 * xi * xi - 2.0 * xi.powi(3),
            l * (xi.powi(3) - xi * xi),
        ]
    };
    let mut rng_state = 12345u64;
    let mut rnd = || {
        rng_state = rng_state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((rng_state >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    };
    for _ in 0..20 {
        let mut d = SMatrix::<f64, 12, 1>::zeros();
        for i in 0..12 {
            d[i] = rnd();
        }
        let mut two_t = 0.0;
        for (gp, wgt) in gauss {
            let xi = 0.5 * (gp + 1.0);
            let h = herm(xi);
            let u = d[0] * (1.0 - xi) + d[6] * xi;
            let th = d[3] * (1.0 - xi) + d[9] * xi;
            // v with theta_z = v'; w with theta_y = -w'
            let v = h[0] * d[1] + h[1] * d[5] + h[2] * d[7] + h[3] * d[11];
            let w = h[0] * d[2] - h[1] * d[4] + h[2] * d[8] - h[3] * d[10];
            let e2 = s.ey * s.ey + s.ez * s.ez;
            let vc = v - s.ez * th;
            let wc = w + s.ey * th;
            let f = s.mass_per_length[0] * (u * u + vc * vc + wc * wc)
                + (s.torsional_mass_per_length - s.mass_per_length[0] * e2) * th * th;
            two_t += 0.5 * l * wgt * f;
        }
        let q = (d.transpose() * m * d)[0];
        assert_relative_eq!(q, two_t, max_relative = 1e-10);
    }
}

/// Independent check of eqs (181)–(188): for the element's own shape
/// functions the quadratic forms must equal the exact energies
/// ∫ EA u'² + EI_z v''² + EI_y w''² + GJ θ'² dx and (tension N, centroid at
/// (e_y, e_z) from the shear-centre DOFs) ∫ N [(v' − e_z θ')² + (w' + e_y θ')² + i_c² θ'²] dx
/// (Gauss quadrature, exact here), for a doubly symmetric and an eccentric section.
#[test]
fn stiffness_and_geometric_stiffness_equal_exact_energies() {
    let eccentric = BeamSection {
        ey: 0.35,
        ez: -0.8,
        ..girder()
    };
    for s in [girder(), eccentric] {
        let l = 25.0;
        let n_ax = 2.5e7;
        let k = local_stiffness(&s, l).unwrap();
        let kg = local_geometric_stiffness(&s, l, n_ax).unwrap();
        let a = (3.0f64 / 5.0).sqrt();
        let gauss = [(-a, 5.0 / 9.0), (0.0, 8.0 / 9.0), (a, 5.0 / 9.0)];
        // first and second derivatives (w.r.t. x) of the Hermite functions
        let d1 = |xi: f64| {
            [
                (-6.0 * xi + 6.0 * xi * xi) / l,
                1.0 - 4.0 * xi + 3.0 * xi * xi,
                (6.0 * xi - 6.0 * xi * xi) / l,
                3.0 * xi * xi - 2.0 * xi,
            ]
        };
        let d2 = |xi: f64| {
            [
                (-6.0 + 12.0 * xi) / (l * l),
                (-4.0 + 6.0 * xi) / l,
                (6.0 - 12.0 * xi) / (l * l),
                (6.0 * xi - 2.0) / l,
            ]
        };
        let mut state = 987u64;
        let mut rnd = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let i2 = (s.iy + s.iz) / s.area;
        for _ in 0..20 {
            let mut d = SMatrix::<f64, 12, 1>::zeros();
            for i in 0..12 {
                d[i] = rnd();
            }
            let (mut u_el, mut u_g) = (0.0, 0.0);
            for (gp, wgt) in gauss {
                let xi = 0.5 * (gp + 1.0);
                let (h1, h2) = (d1(xi), d2(xi));
                let du = (d[6] - d[0]) / l;
                let dth = (d[9] - d[3]) / l;
                let dv = h1[0] * d[1] + h1[1] * d[5] + h1[2] * d[7] + h1[3] * d[11];
                let dw = h1[0] * d[2] - h1[1] * d[4] + h1[2] * d[8] - h1[3] * d[10];
                let ddv = h2[0] * d[1] + h2[1] * d[5] + h2[2] * d[7] + h2[3] * d[11];
                let ddw = h2[0] * d[2] - h2[1] * d[4] + h2[2] * d[8] - h2[3] * d[10];
                u_el += 0.5
                    * l
                    * wgt
                    * (s.e * s.area * du * du
                        + s.e * s.iz * ddv * ddv
                        + s.e * s.iy * ddw * ddw
                        + s.g * s.j * dth * dth);
                let (dvc, dwc) = (dv - s.ez * dth, dw + s.ey * dth);
                u_g += 0.5 * l * wgt * n_ax * (dvc * dvc + dwc * dwc + i2 * dth * dth);
            }
            assert_relative_eq!((d.transpose() * k * d)[0], u_el, max_relative = 1e-10);
            assert_relative_eq!((d.transpose() * kg * d)[0], u_g, max_relative = 1e-10);
        }
    }
}

#[test]
fn geometric_eccentric_couplings_have_the_derived_entries() {
    // the couplings eqs 186-188 omit: K(u_y1, θ_x1) = -N e_z / L, K(u_z1, θ_x1) = +N e_y / L,
    // reversed across the nodes; nothing on θ_y, θ_z
    let s = BeamSection {
        ey: 0.35,
        ez: -0.8,
        ..girder()
    };
    let (l, n) = (25.0, 2.5e7);
    let kg = local_geometric_stiffness(&s, l, n).unwrap();
    let k0 = local_geometric_stiffness(
        &BeamSection {
            ey: 0.0,
            ez: 0.0,
            torsional_mass_per_length: s.torsional_mass_per_length,
            ..s
        },
        l,
        n,
    )
    .unwrap();
    let (cy, cz) = (n * s.ey / l, n * s.ez / l);
    assert_relative_eq!(kg[(1, 3)], -cz, max_relative = 1e-14);
    assert_relative_eq!(kg[(1, 9)], cz, max_relative = 1e-14);
    assert_relative_eq!(kg[(7, 3)], cz, max_relative = 1e-14);
    assert_relative_eq!(kg[(7, 9)], -cz, max_relative = 1e-14);
    assert_relative_eq!(kg[(2, 3)], cy, max_relative = 1e-14);
    assert_relative_eq!(kg[(2, 9)], -cy, max_relative = 1e-14);
    assert_relative_eq!(kg[(8, 3)], -cy, max_relative = 1e-14);
    assert_relative_eq!(kg[(8, 9)], cy, max_relative = 1e-14);
    assert_relative_eq!(kg, kg.transpose());
    // apart from those eight pairs and the e² of the Wagner term, nothing changes
    let mut diff = kg - k0;
    for (i, j) in [
        (1, 3),
        (1, 9),
        (7, 3),
        (7, 9),
        (2, 3),
        (2, 9),
        (8, 3),
        (8, 9),
    ] {
        diff[(i, j)] = 0.0;
        diff[(j, i)] = 0.0;
    }
    let e2 = n / l * (s.ey * s.ey + s.ez * s.ez);
    assert_relative_eq!(diff[(3, 3)], e2, max_relative = 1e-12);
    assert_relative_eq!(diff[(3, 9)], -e2, max_relative = 1e-12);
    for (i, j) in [(3, 3), (3, 9), (9, 3), (9, 9)] {
        diff[(i, j)] = 0.0;
    }
    assert!(diff.amax() <= 1e-9 * kg.amax(), "{}", diff.amax());
    // rigid translations still do no work
    for r in &rigid_modes(l)[..3] {
        assert!((kg * r).norm() <= 1e-9 * kg.amax());
    }
}

#[test]
fn mass_labels_mx_my_mz_are_kept_apart() {
    // eqs 190-192 label each entry with m_x, m_y or m_z: with unequal masses each
    // bending plane carries its own mass, and the eccentric terms the mass of the
    // translation they couple (u_y: m_y, u_z: m_z)
    let (mx, my, mz) = (1000.0, 3000.0, 7000.0);
    let s = BeamSection {
        mass_per_length: [mx, my, mz],
        ey: 0.4,
        ez: -0.9,
        ..girder()
    };
    let l = 10.0;
    let c = l / 420.0;
    let m = local_consistent_mass(&s, l).unwrap();
    assert_relative_eq!(m[(0, 0)], 140.0 * mx * c, max_relative = 1e-14);
    assert_relative_eq!(m[(1, 1)], 156.0 * my * c, max_relative = 1e-14);
    assert_relative_eq!(m[(2, 2)], 156.0 * mz * c, max_relative = 1e-14);
    assert_relative_eq!(m[(4, 4)], 4.0 * mz * l * l * c, max_relative = 1e-14);
    assert_relative_eq!(m[(5, 5)], 4.0 * my * l * l * c, max_relative = 1e-14);
    assert_relative_eq!(m[(1, 3)], -147.0 * my * s.ez * c, max_relative = 1e-14);
    assert_relative_eq!(m[(2, 3)], 147.0 * mz * s.ey * c, max_relative = 1e-14);
    assert_relative_eq!(m[(3, 4)], -21.0 * mz * l * s.ey * c, max_relative = 1e-14);
    assert_relative_eq!(m[(3, 5)], -21.0 * my * l * s.ez * c, max_relative = 1e-14);
    // the printed blocks carry the same labels
    let p = mass_printed_blocks(&s, l);
    assert_relative_eq!(p.b11[(3, 4)], m[(3, 4)], max_relative = 1e-14);
    assert_relative_eq!(p.b11[(3, 5)], m[(3, 5)], max_relative = 1e-14);
    assert_relative_eq!(p.b12[(4, 2)], m[(4, 8)], max_relative = 1e-14);
    assert_relative_eq!(p.b12[(5, 1)], m[(5, 7)], max_relative = 1e-14);
    // m_theta about the reference axis: I_c + m_y e_z^2 + m_z e_y^2
    let i_c = 5.0e5;
    assert_relative_eq!(
        s.torsional_mass_about_reference(i_c),
        i_c + my * 0.81 + mz * 0.16,
        max_relative = 1e-14
    );
}

#[test]
fn properties_shear_centre_enters_as_the_centroid_offset() {
    // data/bridge/bjornafjord.json gives the shear centre relative to the centroid (the
    // thesis' where-clause below eq. 188); BeamSection takes the centroid relative to the
    // shear centre, and m_theta about the shear centre
    use skewwind::bridge::BridgeProperties;
    let mut p = BridgeProperties::thesis().unwrap();
    let base = p.girder_section().unwrap();
    assert_eq!((base.ey, base.ez), (0.0, 0.0));
    p.girder.shear_centre_ey = 0.3;
    p.girder.shear_centre_ez = -0.5;
    let s = p.girder_section().unwrap();
    assert_eq!((s.ey, s.ez), (-0.3, 0.5));
    let m = p.girder.mass_per_length;
    assert_relative_eq!(
        s.torsional_mass_per_length,
        base.torsional_mass_per_length + m * (0.25 + 0.09),
        max_relative = 1e-14
    );
}
