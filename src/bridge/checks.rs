//! Audit checks of the bridge element matrices (thesis eqs 181–194) and of the Rayleigh
//! damping (eqs 195–196).
//!
//! Each check evaluates the matrix **as printed** (`element::*_printed*`) and the
//! implementation (`element::local_*`, `element::to_global`) for a random element drawn
//! from the draw's own generator ([`Draw::rng`]), and
//! compares both with an **independent reference**: the matrix of the exact energy
//! quadratic form, integrated by Gauss quadrature from the shape functions
//! ([`stiffness_by_energy`], [`geometric_stiffness_by_energy`], [`mass_by_energy`]), so no
//! hard-coded coefficient is shared with the code under audit.
//!
//! Where one printed equation holds several discrepancies, each check restricts the
//! comparison to the DOFs (or the block) of one discrepancy and applies the derived form
//! of the others, so every erratum is reproduced, and its correction confirmed, on its
//! own; one *assembled* check per partition (eqs 181, 185, 189) applies every documented
//! correction and compares the **whole** matrix, so the list of discrepancies is complete.
//! A check *audits* only the equations whose printed content it compares; the
//! definitions it takes as given (the partitions, the other blocks, the where-clauses)
//! are listed as *uses* and earn no status from it. τ = 1e-10 (relative Frobenius error): both sides are sums of a few dozen
//! double-precision products of well-scaled numbers (Gauss quadrature of polynomials of
//! degree ≤ 6 is exact), so they differ by rounding, ~1e-15; every printed discrepancy is
//! of the size of a matrix entry, ≥ 1e-4 of the norm over the sampled ranges.

use nalgebra::{Matrix3, Rotation3, SMatrix, SVector};
use rand::rngs::SmallRng;
use rand::Rng;

use super::damping::Rayleigh;
use super::element::{self, BeamSection, Matrix12};
use crate::check::{rel_err, Check, Draw, Erratum, ErratumKind, Measure, Measured, Run};
use crate::error::{Error, Result};

const TOL: f64 = 1e-10;

type Row = SVector<f64, 12>;

/// 5-point Gauss–Legendre rule on $`[0, 1]`$ (exact for polynomials of degree ≤ 9).
fn gauss5() -> [(f64, f64); 5] {
    let a = (5.0 - 2.0 * (10.0f64 / 7.0).sqrt()).sqrt() / 3.0;
    let b = (5.0 + 2.0 * (10.0f64 / 7.0).sqrt()).sqrt() / 3.0;
    let wa = (322.0 + 13.0 * 70f64.sqrt()) / 900.0;
    let wb = (322.0 - 13.0 * 70f64.sqrt()) / 900.0;
    [
        (0.5, 0.5 * 128.0 / 225.0),
        (0.5 * (1.0 - a), 0.5 * wa),
        (0.5 * (1.0 + a), 0.5 * wa),
        (0.5 * (1.0 - b), 0.5 * wb),
        (0.5 * (1.0 + b), 0.5 * wb),
    ]
}

/// The fields of the element at $`\xi = x/L`$ as linear forms of the 12 local nodal DOFs:
/// linear $`u`$, $`\theta`$; Hermite cubic $`v`$ (with $`\theta_z = v'`$) and $`w`$ (with
/// $`\theta_y = -w'`$).
struct Fields {
    u: Row,
    v: Row,
    w: Row,
    th: Row,
    du: Row,
    dv: Row,
    dw: Row,
    dth: Row,
    ddv: Row,
    ddw: Row,
}

fn fields(l: f64, xi: f64) -> Fields {
    let x2 = xi * xi;
    let x3 = x2 * xi;
    let h = [
        1.0 - 3.0 * x2 + 2.0 * x3,
        l * (xi - 2.0 * x2 + x3),
        3.0 * x2 - 2.0 * x3,
        l * (x3 - x2),
    ];
    let h1 = [
        (-6.0 * xi + 6.0 * x2) / l,
        1.0 - 4.0 * xi + 3.0 * x2,
        (6.0 * xi - 6.0 * x2) / l,
        3.0 * x2 - 2.0 * xi,
    ];
    let h2 = [
        (-6.0 + 12.0 * xi) / (l * l),
        (-4.0 + 6.0 * xi) / l,
        (6.0 - 12.0 * xi) / (l * l),
        (6.0 * xi - 2.0) / l,
    ];
    let lin = |a: usize, f0: f64, f1: f64| {
        let mut r = Row::zeros();
        r[a] = f0;
        r[a + 6] = f1;
        r
    };
    // v: (u_y1, θ_z1, u_y2, θ_z2) = DOFs (1, 5, 7, 11); w: (u_z1, -θ_y1, u_z2, -θ_y2)
    let cubic = |h: &[f64; 4], dofs: [usize; 4], sign: f64| {
        let mut r = Row::zeros();
        r[dofs[0]] = h[0];
        r[dofs[1]] = sign * h[1];
        r[dofs[2]] = h[2];
        r[dofs[3]] = sign * h[3];
        r
    };
    let (vd, wd) = ([1, 5, 7, 11], [2, 4, 8, 10]);
    Fields {
        u: lin(0, 1.0 - xi, xi),
        v: cubic(&h, vd, 1.0),
        w: cubic(&h, wd, -1.0),
        th: lin(3, 1.0 - xi, xi),
        du: lin(0, -1.0 / l, 1.0 / l),
        dv: cubic(&h1, vd, 1.0),
        dw: cubic(&h1, wd, -1.0),
        dth: lin(3, -1.0 / l, 1.0 / l),
        ddv: cubic(&h2, vd, 1.0),
        ddw: cubic(&h2, wd, -1.0),
    }
}

/// $`\int_0^L \sum_k c_k\, (P^\top r_k)(P^\top r_k)^\top dx`$ by Gauss quadrature, where the
/// $`r_k(x)`$ are field rows and $`P`$ maps the matrix's DOFs to the local DOFs.
fn quadratic_form(l: f64, p: &Matrix12, terms: impl Fn(&Fields) -> Vec<(f64, Row)>) -> Matrix12 {
    let mut k = Matrix12::zeros();
    for (xi, wgt) in gauss5() {
        for (c, r) in terms(&fields(l, xi)) {
            let g = p.transpose() * r;
            k += (wgt * l * c) * g * g.transpose();
        }
    }
    k
}

/// Reference for eqs (181)–(184): the matrix of the exact strain energy
/// ```math
/// 2U = \int_0^L EA\,u'^2 + EI_z v''^2 + EI_y w''^2 + GJ\,\theta'^2\,dx
/// ```
/// in the DOFs $`d`$ with local DOFs $`P d`$ (`p` = identity for local, $`T`$ for global).
pub fn stiffness_by_energy(sec: &BeamSection, l: f64, p: &Matrix12) -> Matrix12 {
    quadratic_form(l, p, |f| {
        vec![
            (sec.e * sec.area, f.du),
            (sec.e * sec.iz, f.ddv),
            (sec.e * sec.iy, f.ddw),
            (sec.g * sec.j, f.dth),
        ]
    })
}

/// Reference for eqs (185)–(188): the matrix of the second-order work of a constant
/// tension $`N`$ acting at the centroid, with the DOFs at the shear centre and the centroid
/// at $`(e_y, e_z)`$ from it (so the centroid's slopes are $`v' - e_z\theta'`$, $`w' + e_y\theta'`$):
/// ```math
/// 2U_G = \int_0^L N\big[(v' - e_z\theta')^2 + (w' + e_y\theta')^2 + i_c^2\,\theta'^2\big]\,dx ,
/// ```
/// `i2` $`= i_c^2 = (I_y + I_z)/A`$ the polar radius of gyration about the centroid. Expanded,
/// $`v'^2 + w'^2 + e_0^2\theta'^2`$ (the Wagner term about the shear centre,
/// $`e_0^2 = i_c^2 + e_y^2 + e_z^2`$) plus the couplings $`-2e_zv'\theta' + 2e_yw'\theta'`$. In the
/// thesis' convention ($`e`$ = shear centre relative to the centroid, the negative of ours)
/// this is $`(v' + e_z\theta')^2 + (w' - e_y\theta')^2 + i_c^2\theta'^2`$, the form of
/// Timoshenko & Gere (*Theory of Elastic Stability*, 1961, §5.4) and Trahair
/// (*Flexural-Torsional Buckling of Structures*, 1993) for an axially loaded member of
/// asymmetric section.
pub fn geometric_stiffness_by_energy(
    l: f64,
    n: f64,
    i2: f64,
    ey: f64,
    ez: f64,
    p: &Matrix12,
) -> Matrix12 {
    quadratic_form(l, p, |f| {
        vec![
            (n, f.dv - f.dth * ez),
            (n, f.dw + f.dth * ey),
            (n * i2, f.dth),
        ]
    })
}

/// Reference for eqs (189)–(192): the matrix of the exact kinetic energy with the mass
/// centre at $`(e_y, e_z)`$ from the reference axis, translational masses
/// `m` $`= (m_x, m_y, m_z)`$ and the polar mass inertia `i_c` about the **mass centre**,
/// ```math
/// 2T = \int_0^L m_x\dot u^2 + m_y(\dot v - e_z\dot\theta)^2 + m_z(\dot w + e_y\dot\theta)^2 + I_c\,\dot\theta^2\,dx .
/// ```
pub fn mass_by_energy(m: [f64; 3], i_c: f64, ey: f64, ez: f64, l: f64, p: &Matrix12) -> Matrix12 {
    quadratic_form(l, p, |f| {
        vec![
            (m[0], f.u),
            (m[1], f.v - f.th * ez),
            (m[2], f.w + f.th * ey),
            (i_c, f.th),
        ]
    })
}

/// Reference for the $`e_0^2`$ below eq. (188): the polar radius of gyration about the shear
/// centre of a solid $`b \times h`$ rectangle (centroid at the origin, $`y`$ across $`b`$),
/// $`\frac1A\iint (y-e_y)^2 + (z-e_z)^2\,dA`$ by 2-point Gauss quadrature (exact).
pub fn polar_gyration_rectangle(b: f64, h: f64, ey: f64, ez: f64) -> f64 {
    let g = 0.5 / 3f64.sqrt();
    let mut s = 0.0;
    for gy in [-g, g] {
        for gz in [-g, g] {
            let (y, z) = (gy * b, gz * h);
            s += 0.25 * ((y - ey).powi(2) + (z - ez).powi(2));
        }
    }
    s
}

/// A random admissible element: section, length and (for the geometric checks) a
/// non-zero axial force, all drawn from the draw's generator.
#[derive(Debug, Clone, Copy)]
pub struct RandomElement {
    /// Section: non-zero eccentricities (the mass centre relative to the reference axis,
    /// see [`BeamSection`]), **unequal** $`m_x`$, $`m_y`$, $`m_z`$ ($`m_z/m_y \in [1.5, 4]`$ or its
    /// inverse), `torsional_mass_per_length` about the reference axis,
    /// $`I_c + m_y e_z^2 + m_z e_y^2`$.
    pub sec: BeamSection,
    /// Polar mass inertia per length about the mass centre, $`I_c`$.
    pub i_c: f64,
    /// Length (m).
    pub l: f64,
    /// Axial force (N), tension-positive, $`10^6 \le |N| \le 10^8`$.
    pub n: f64,
    /// Bending moments $`\bar M_y, \bar M_z`$ (N m).
    pub my: f64,
    /// See `my`.
    pub mz: f64,
    /// A random rotation (rows: local axes in global coordinates).
    pub frame: Matrix3<f64>,
}

fn signed(rng: &mut SmallRng, lo: f64, hi: f64) -> f64 {
    let v = rng.random_range(lo..hi);
    if rng.random::<bool>() {
        v
    } else {
        -v
    }
}

/// Draw a [`RandomElement`] for a draw.
pub fn random_element(s: &Draw) -> RandomElement {
    let mut rng = s.rng();
    let e = rng.random_range(1.0e9..3.0e11);
    let area = rng.random_range(0.1..5.0);
    let iy = rng.random_range(0.1..200.0);
    let iz = rng.random_range(0.1..200.0);
    let my = rng.random_range(100.0..5.0e4);
    let ratio = rng.random_range(1.5..4.0);
    let mz = if rng.random::<bool>() {
        my * ratio
    } else {
        my / ratio
    };
    let mx = my * rng.random_range(0.3..3.0);
    let ey = signed(&mut rng, 0.05, 1.0);
    let ez = signed(&mut rng, 0.05, 1.0);
    let i_c = my * (iy + iz) / area * rng.random_range(0.5..2.0);
    let mut sec = BeamSection {
        e,
        g: e * rng.random_range(0.3..0.5),
        area,
        iy,
        iz,
        j: rng.random_range(0.1..20.0),
        mass_per_length: [mx, my, mz],
        torsional_mass_per_length: i_c,
        ey,
        ez,
    };
    sec.torsional_mass_per_length = sec.torsional_mass_about_reference(i_c);
    let l = rng.random_range(1.0..100.0);
    let n = signed(&mut rng, 1.0e6, 1.0e8);
    let my_bar = signed(&mut rng, 1.0e6, 1.0e8);
    let mz_bar = signed(&mut rng, 1.0e6, 1.0e8);
    let (a, b, c) = (
        rng.random_range(-3.1..3.1),
        rng.random_range(-1.5..1.5),
        rng.random_range(-3.1..3.1),
    );
    let frame = *Rotation3::from_euler_angles(a, b, c).matrix();
    RandomElement {
        sec,
        i_c,
        l,
        n,
        my: my_bar,
        mz: mz_bar,
        frame,
    }
}

fn bridge_err(e: super::BridgeError) -> Error {
    Error::Invalid(e.to_string())
}

/// `m` restricted to the DOFs `dofs` (row and column).
fn sub(m: &Matrix12, dofs: &[usize]) -> Vec<f64> {
    let mut out = Vec::with_capacity(dofs.len() * dofs.len());
    for &i in dofs {
        for &j in dofs {
            out.push(m[(i, j)]);
        }
    }
    out
}

fn err(p: &Matrix12, r: &Matrix12) -> f64 {
    rel_err(p.as_slice(), r.as_slice())
}

fn block(m: &Matrix12, r: usize, c: usize) -> SMatrix<f64, 6, 6> {
    m.fixed_view::<6, 6>(r, c).into_owned()
}

fn err6(p: &SMatrix<f64, 6, 6>, r: &SMatrix<f64, 6, 6>) -> f64 {
    rel_err(p.as_slice(), r.as_slice())
}

/// Local DOFs of bending in the $`x`$–$`y`$ plane, $`(u_y, \theta_z)`$ at both ends.
const XY: [usize; 4] = [1, 5, 7, 11];
/// Local DOFs of bending in the $`x`$–$`z`$ plane, $`(u_z, \theta_y)`$ at both ends.
const XZ: [usize; 4] = [2, 4, 8, 10];
/// Torsion DOFs.
const TORSION: [usize; 2] = [3, 9];

// ----------------------------------------------------------------------- elastic stiffness

/// Eqs (182)–(184), block by block: the printed $`K_{11}`$, $`K_{12}`$, $`K_{22}`$ against the
/// energy reference's blocks (placed by eq. 181's partition, node 1 then node 2).
fn check_k_blocks(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let p = element::stiffness_printed_blocks(&r.sec, r.l);
    let k = stiffness_by_energy(&r.sec, r.l, &Matrix12::identity());
    let e = err6(&p.b11, &block(&k, 0, 0))
        .max(err6(&p.b12, &block(&k, 0, 6)))
        .max(err6(&p.b22, &block(&k, 6, 6)));
    Ok(Some(Measured::printed(e)))
}

/// Eq. (183)'s relation $`K_{21} = K_{12}`$, assembled by eq. (181) (corrected: the
/// implementation [`element::local_stiffness`], $`K_{21} = K_{12}^\top`$), whole matrix.
fn check_k_full(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let k = stiffness_by_energy(&r.sec, r.l, &Matrix12::identity());
    let p = element::stiffness_printed(&r.sec, r.l);
    let c = element::local_stiffness(&r.sec, r.l).map_err(bridge_err)?;
    Ok(Some(Measured {
        printed: err(&p, &k),
        corrected: Some(err(&c, &k)),
    }))
}

/// Eq. (181)'s partition with the printed blocks and the derived $`K_{21} = K_{12}^\top`$,
/// whole matrix: nothing else is wrong.
fn check_k_assembled(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let k = stiffness_by_energy(&r.sec, r.l, &Matrix12::identity());
    let p = element::stiffness_printed_blocks(&r.sec, r.l).assemble(true);
    Ok(Some(Measured::printed(err(&p, &k))))
}

// --------------------------------------------------------------------- geometric stiffness

/// The printed $`K_{Geom}`$ blocks for `nbar` with $`\bar M = 0`$ and the derived $`e_0^2`$.
fn kg_blocks(r: &RandomElement, nbar: f64) -> element::PrintedBlocks {
    element::geometric_stiffness_printed_blocks(r.l, nbar, 0.0, 0.0, r.sec.e0_squared())
}

/// The printed $`K_{Geom}(\bar N)`$ with every documented correction applied: $`K_{21} = K_{12}^\top`$,
/// entry (5,5) $`-\bar NL/30`$, torsion $`\pm\bar Ne_0^2/L`$ with the derived $`e_0^2`$, $`\bar M = 0`$;
/// plus the omitted eccentric couplings when `couplings`.
fn kg_corrected(r: &RandomElement, nbar: f64, couplings: bool) -> Matrix12 {
    let mut b = kg_blocks(r, nbar);
    b.b12[(4, 4)] = -b.b12[(4, 4)];
    for blk in [&mut b.b11, &mut b.b12, &mut b.b22] {
        blk[(3, 3)] /= r.l;
    }
    let k = b.assemble(true);
    if couplings {
        k + element::geometric_eccentric_couplings(r.l, nbar, r.sec.ey, r.sec.ez)
    } else {
        k
    }
}

fn kg_reference(r: &RandomElement, p: &Matrix12) -> Matrix12 {
    let s = &r.sec;
    geometric_stiffness_by_energy(r.l, r.n, s.centroidal_gyration_squared(), s.ey, s.ez, p)
}

/// Eq. (187)'s relation $`K_{G,21} = K_{G,12}`$, on the $`x`$–$`y`$ bending DOFs (where
/// eqs 186–188 have no other discrepancy).
fn check_kg_21(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let b = kg_blocks(&r, r.n);
    let k = sub(&kg_reference(&r, &Matrix12::identity()), &XY);
    Ok(Some(Measured {
        printed: rel_err(&sub(&b.assemble(false), &XY), &k),
        corrected: Some(rel_err(&sub(&b.assemble(true), &XY), &k)),
    }))
}

/// Eq. (187)'s entry (5,5) $`= +\bar N L/30`$, on the $`x`$–$`z`$ bending DOFs with
/// $`K_{G,21} = K_{G,12}^\top`$.
fn check_kg_55(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let mut b = kg_blocks(&r, r.n);
    let k = sub(&kg_reference(&r, &Matrix12::identity()), &XZ);
    let printed = rel_err(&sub(&b.assemble(true), &XZ), &k);
    b.b12[(4, 4)] = -b.b12[(4, 4)];
    Ok(Some(Measured {
        printed,
        corrected: Some(rel_err(&sub(&b.assemble(true), &XZ), &k)),
    }))
}

/// Eqs (186)–(188)'s torsion entries $`\pm\bar N e_0^2`$, on the torsion DOFs.
fn check_kg_torsion(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let b = kg_blocks(&r, r.n);
    let k = sub(&kg_reference(&r, &Matrix12::identity()), &TORSION);
    let mut c = b;
    for blk in [&mut c.b11, &mut c.b12, &mut c.b22] {
        blk[(3, 3)] /= r.l;
    }
    Ok(Some(Measured {
        printed: rel_err(&sub(&b.assemble(true), &TORSION), &k),
        corrected: Some(rel_err(&sub(&c.assemble(true), &TORSION), &k)),
    }))
}

/// The $`e_0^2`$ below eq. (188) for a random solid rectangle with a random shear centre.
fn check_e0(s: &Draw) -> Result<Option<Measured>> {
    let mut rng = s.rng();
    let (b, h) = (rng.random_range(0.2..5.0), rng.random_range(0.2..5.0));
    let ey = signed(&mut rng, 0.05, 1.0);
    let ez = signed(&mut rng, 0.05, 1.0);
    let sec = BeamSection {
        area: b * h,
        iy: b * h.powi(3) / 12.0,
        iz: h * b.powi(3) / 12.0,
        ey,
        ez,
        ..random_element(s).sec
    };
    let r = polar_gyration_rectangle(b, h, ey, ez);
    Ok(Some(Measured {
        printed: rel_err(&[element::e0_squared_printed(&sec)], &[r]),
        corrected: Some(rel_err(&[sec.e0_squared()], &[r])),
    }))
}

/// Dimensional homogeneity of eqs (186)–(188) with bending moments: with lengths in units
/// of λ m and forces in N ($`L \to L/\lambda`$, $`\bar M \to \bar M/\lambda`$,
/// $`e_0^2 \to e_0^2/\lambda^2`$, $`\bar N`$ unchanged) a stiffness must become
/// $`S^{-1} K S^{-1}/\lambda`$ with $`S = \mathrm{diag}(1/\lambda \text{ on translations}, 1 \text{ on rotations})`$.
/// The printed moment terms ($`\pm\bar M`$ between $`\theta_x`$ and $`u_y`$, $`u_z`$) fail; with
/// $`\bar M/L`$ in their place (and the other derived entries) the matrix is homogeneous.
fn check_kg_moments(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let lambda = 3.7;
    let e0 = r.sec.e0_squared();
    let build = |l: f64, my: f64, mz: f64, e0sq: f64, corrected: bool| {
        let (my, mz) = if corrected {
            (my / l, mz / l)
        } else {
            (my, mz)
        };
        let mut b = element::geometric_stiffness_printed_blocks(l, r.n, my, mz, e0sq);
        b.b12[(4, 4)] = -b.b12[(4, 4)];
        for blk in [&mut b.b11, &mut b.b12, &mut b.b22] {
            blk[(3, 3)] /= l;
        }
        b.assemble(true)
    };
    // lengths in units of λ m, forces in N: translations d' = S d, S = diag(1/λ on
    // translations, 1 on rotations), energy E' = E/λ, hence K' = S⁻¹ K S⁻¹ / λ
    let mut sinv = Matrix12::identity();
    for i in [0, 1, 2, 6, 7, 8] {
        sinv[(i, i)] = lambda;
    }
    let measure = |corrected: bool| {
        let base = build(r.l, r.my, r.mz, e0, corrected);
        let scaled = build(
            r.l / lambda,
            r.my / lambda,
            r.mz / lambda,
            e0 / (lambda * lambda),
            corrected,
        );
        let want = sinv * base * sinv / lambda;
        err(&scaled, &want)
    };
    Ok(Some(Measured {
        printed: measure(false),
        corrected: Some(measure(true)),
    }))
}

/// Eqs (186)–(188) with a random eccentricity $`e \ne 0`$, **whole matrix**: the printed blocks
/// with every other documented correction applied omit the couplings
/// $`\mp\bar N e_z/L`$, $`\pm\bar N e_y/L`$ of $`u_y`$, $`u_z`$ with $`\theta_x`$ (corrected: the
/// implementation [`element::local_geometric_stiffness`], which includes them).
fn check_kg_eccentric(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let k = kg_reference(&r, &Matrix12::identity());
    let c = element::local_geometric_stiffness(&r.sec, r.l, r.n).map_err(bridge_err)?;
    Ok(Some(Measured {
        printed: err(&kg_corrected(&r, r.n, false), &k),
        corrected: Some(err(&c, &k)),
    }))
}

/// Eq. (185)'s partition with the printed blocks, every documented correction and the
/// eccentric couplings, random $`e \ne 0`$, whole matrix: nothing else is wrong.
fn check_kg_assembled(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let k = kg_reference(&r, &Matrix12::identity());
    Ok(Some(Measured::printed(err(
        &kg_corrected(&r, r.n, true),
        &k,
    ))))
}

/// The sign of $`\bar N`$: the text before eq. (185) says tension increases the stiffness
/// and eqs (185), (193) write $`K_{eff} = K - K_{Geom}(\bar N)`$. Read with $`\bar N`$ = the
/// tension-positive axial force, that softens a tensioned element; with $`\bar N`$
/// compression-positive ($`\bar N = -N`$) it is the energy's $`K + K_G(N)`$. Whole matrices,
/// $`K_{Geom}`$ with every documented correction.
fn check_keff_sign(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let id = Matrix12::identity();
    let reference = stiffness_by_energy(&r.sec, r.l, &id) + kg_reference(&r, &id);
    let k = element::local_stiffness(&r.sec, r.l).map_err(bridge_err)?;
    let printed = k - kg_corrected(&r, r.n, true);
    let corrected = k - kg_corrected(&r, -r.n, true);
    Ok(Some(Measured {
        printed: err(&printed, &reference),
        corrected: Some(err(&corrected, &reference)),
    }))
}

// ------------------------------------------------------------------------------------ mass

fn mass_reference(r: &RandomElement) -> Matrix12 {
    mass_by_energy(
        r.sec.mass_per_length,
        r.i_c,
        r.sec.ey,
        r.sec.ez,
        r.l,
        &Matrix12::identity(),
    )
}

/// The printed mass blocks with the documented corrections ($`M_{21} = M_{12}^\top`$, entry
/// (4,6) $`+14m_yLe_z`$), assembled: the whole $`M_{Ls}`$ of eq. (189).
fn m_corrected(sec: &BeamSection, l: f64) -> Matrix12 {
    let mut b = element::mass_printed_blocks(sec, l);
    b.b12[(3, 5)] = -b.b12[(3, 5)];
    b.assemble(true)
}

/// Eqs (190), (192): the printed diagonal blocks with eccentricity and unequal
/// $`m_x, m_y, m_z`$ against the energy reference ($`m_\theta`$ about the reference axis,
/// $`e`$ the mass centre relative to it).
fn check_m_blocks(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let p = element::mass_printed_blocks(&r.sec, r.l);
    let m = mass_reference(&r);
    let e = err6(&p.b11, &block(&m, 0, 0)).max(err6(&p.b22, &block(&m, 6, 6)));
    Ok(Some(Measured::printed(e)))
}

/// Eq. (191)'s relation $`M_{21} = M_{12}`$, assembled by eq. (189), on the $`x`$–$`y`$ bending
/// DOFs.
fn check_m_21(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let b = element::mass_printed_blocks(&r.sec, r.l);
    let m = sub(&mass_reference(&r), &XY);
    Ok(Some(Measured {
        printed: rel_err(&sub(&b.assemble(false), &XY), &m),
        corrected: Some(rel_err(&sub(&b.assemble(true), &XY), &m)),
    }))
}

/// Eq. (191)'s block $`M_{12}`$ with eccentricity: entry (4,6) printed $`-14 m_y L e_z`$.
fn check_m_46(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let mut b = element::mass_printed_blocks(&r.sec, r.l);
    let m = block(&mass_reference(&r), 0, 6);
    let printed = err6(&b.b12, &m);
    b.b12[(3, 5)] = -b.b12[(3, 5)];
    Ok(Some(Measured {
        printed,
        corrected: Some(err6(&b.b12, &m)),
    }))
}

/// The sign of $`(e_y, e_z)`$ in eqs (190)–(192): the whole printed $`M_{Ls}`$ (with the
/// documented corrections) against the kinetic energy with the where-clause below eq. (188)
/// carried over — $`e`$ the shear centre relative to the centroid, so the mass centre sits at
/// $`-e`$ from the shear-centre DOFs — and (corrected) with $`e`$ read as the mass centre
/// relative to the reference axis.
fn check_m_eccentricity(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let p = m_corrected(&r.sec, r.l);
    let (m, sec, id) = (r.sec.mass_per_length, &r.sec, Matrix12::identity());
    let literal = mass_by_energy(m, r.i_c, -sec.ey, -sec.ez, r.l, &id);
    Ok(Some(Measured {
        printed: err(&p, &literal),
        corrected: Some(err(&p, &mass_reference(&r))),
    }))
}

/// Eqs (190)–(192)'s $`m_\theta`$ with eccentricity, whole printed matrix (documented
/// corrections applied): read as the polar mass inertia about the mass centre $`I_c`$ it
/// misses $`m_y e_z^2 + m_z e_y^2`$; about the reference axis it is exact.
fn check_m_theta(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let m = mass_reference(&r);
    let centroidal = BeamSection {
        torsional_mass_per_length: r.i_c,
        ..r.sec
    };
    Ok(Some(Measured {
        printed: err(&m_corrected(&centroidal, r.l), &m),
        corrected: Some(err(&m_corrected(&r.sec, r.l), &m)),
    }))
}

/// Eq. (189)'s partition with the printed blocks and the documented corrections, whole
/// matrix, random eccentricity and unequal masses: nothing else is wrong.
fn check_m_assembled(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    Ok(Some(Measured::printed(err(
        &m_corrected(&r.sec, r.l),
        &mass_reference(&r),
    ))))
}

// -------------------------------------------------------------------------- transformation

/// Eq. (193): $`K_{Gs} = T_{GsLs}(K_{Ls} - K_{Geom,Ls})`$ for a randomly oriented element
/// against the energy matrix in global DOFs ($`u_{Ls} = T u_{Gs}`$); corrected
/// $`T^\top K_{eff} T`$ ([`element::to_global`]).
fn check_transform_k(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let t = element::transformation(&r.frame);
    let reference = stiffness_by_energy(&r.sec, r.l, &t) + kg_reference(&r, &t);
    let local = element::local_stiffness(&r.sec, r.l).map_err(bridge_err)?
        + element::local_geometric_stiffness(&r.sec, r.l, r.n).map_err(bridge_err)?;
    Ok(Some(Measured {
        printed: err(&element::to_global_printed(&r.frame, &local), &reference),
        corrected: Some(err(&element::to_global(&r.frame, &local), &reference)),
    }))
}

/// Eq. (194): $`M_{Gs} = T_{GsLs} M_{Ls}`$, as [`check_transform_k`].
fn check_transform_m(s: &Draw) -> Result<Option<Measured>> {
    let r = random_element(s);
    let t = element::transformation(&r.frame);
    let reference = mass_by_energy(r.sec.mass_per_length, r.i_c, r.sec.ey, r.sec.ez, r.l, &t);
    let local = element::local_consistent_mass(&r.sec, r.l).map_err(bridge_err)?;
    Ok(Some(Measured {
        printed: err(&element::to_global_printed(&r.frame, &local), &reference),
        corrected: Some(err(&element::to_global(&r.frame, &local), &reference)),
    }))
}
// -------------------------------------------------------------------------------- Rayleigh

/// Eqs (195)–(196): for a random 3-DOF system (SPD $`M`$, $`K`$) and Rayleigh coefficients
/// from two random (period, ratio) pairs ([`Rayleigh::from_periods`]), the modal damping
/// ratio of $`C = a_0 M + a_1 K`$ (eq. 195, $`C_{Hydro} = 0`$) from its definition
/// $`\xi_k = \varphi_k^\top C\varphi_k / (2\omega_k\varphi_k^\top M\varphi_k)`$ against eq. (196)
/// ([`Rayleigh::damping_ratio`]), plus eq. (196) at the two target periods.
fn check_rayleigh(s: &Draw) -> Result<Option<Measured>> {
    let mut rng = s.rng();
    let t1 = rng.random_range(20.0..200.0);
    let t2 = t1 / rng.random_range(2.0..100.0);
    let (xi1, xi2) = (rng.random_range(0.0..0.05), rng.random_range(0.0..0.05));
    let ray = Rayleigh::from_periods(t1, xi1, t2, xi2).map_err(bridge_err)?;
    let mut rnd3 = || Matrix3::from_fn(|_, _| rng.random_range(-1.0..1.0));
    let (a, b) = (rnd3(), rnd3());
    let m = a.transpose() * a + Matrix3::identity();
    let k = (b.transpose() * b + Matrix3::identity()) * 4.0;
    let c = m * ray.a0 + k * ray.a1;
    let chol = m
        .cholesky()
        .ok_or_else(|| Error::Invalid("M not SPD".into()))?;
    let linv = chol
        .l()
        .try_inverse()
        .ok_or_else(|| Error::Invalid("singular".into()))?;
    let red = linv * k * linv.transpose();
    let eig = red.symmetric_eigen();
    let (mut printed, mut reference) = (Vec::new(), Vec::new());
    for i in 0..3 {
        let w = eig.eigenvalues[i].sqrt();
        let phi = linv.transpose() * eig.eigenvectors.column(i);
        let xi = (phi.transpose() * c * phi)[0] / (2.0 * w * (phi.transpose() * m * phi)[0]);
        printed.push(ray.damping_ratio(w));
        reference.push(xi);
    }
    let tau = std::f64::consts::TAU;
    printed.push(ray.damping_ratio(tau / t1));
    printed.push(ray.damping_ratio(tau / t2));
    reference.push(xi1);
    reference.push(xi2);
    Ok(Some(Measured::printed(rel_err(&printed, &reference))))
}

// ---------------------------------------------------------------------------------- errata

/// Where the extracted text keeps a transpose (evidence for eqs 183, 187, 191).
macro_rules! keeps_transpose {
    () => {
        "the extraction keeps the superscript ᵀ elsewhere in the thesis (eqs 41, 44, 46–48 and 176–178: seed lines 1584, 1618, 1632–1647, 2946–2953, as a trailing '𝑇𝑇')"
    };
}

/// Eq. (183): $`K_{Ls,21} = K_{Ls,12}`$.
pub static ERR_K21: Erratum = Erratum {
    kind: ErratumKind::Erratum,
    id: "costa2023-eq183-k21",
    source: "costa2023",
    equation: "183",
    entry: "block relation K_Ls,12 = K_Ls,21",
    printed: "K_Ls,21 = K_Ls,12",
    derived: "K_Ls,21 = K_Ls,12ᵀ",
    evidence: concat!(
        "with K21 = K12 the assembled eq. 181 differs from the exact strain-energy matrix (unsymmetric, does not annihilate rigid rotations); with K21 = K12ᵀ it is exact, and the printed K12 is exact as the upper-right block. Not an extraction artefact: ",
        keeps_transpose!(),
        ", and eq. 183's line (seed line 3522) reads 'K_Ls,12 = K_Ls,21 =' with none. (That the printed K12 is unsymmetric, (2,6) = +6EIz/L², (6,2) = −6EIz/L², shows only that the relation needs a transpose: a dropped ᵀ would look the same)"
    ),
    extraction: crate::check::Extraction::MarkKept("a dropped ᵀ on K_Ls,21 would read the same, but the extraction keeps ᵀ, even where it displaces it (eq. 178's ᵀ on a line of its own, seed line 2953), on matrices and vectors (eqs 41–48, 176–178; '[u, v, w]ᵀ' at seed lines 3108 and 3117, a page before), and no stray ᵀ appears anywhere in Ch. 4's lines 3117–3800"),
};

/// Eq. (187): $`K_{Geom,21} = K_{Geom,12}`$.
pub static ERR_KG21: Erratum = Erratum {
    kind: ErratumKind::Erratum,
    id: "costa2023-eq187-kg21",
    source: "costa2023",
    equation: "187",
    entry: "block relation K_Geom,12 = K_Geom,21",
    printed: "K_Geom,21 = K_Geom,12",
    derived: "K_Geom,21 = K_Geom,12ᵀ",
    evidence: concat!(
        "on the x–y bending DOFs (no other discrepancy there) the printed relation differs from the exact ½∫N v'² matrix, the transpose is exact (the printed K12 has (2,6) = +N̄/10, (6,2) = −N̄/10). Not an extraction artefact: ",
        keeps_transpose!(),
        ", and eq. 187's line (seed line 3620) reads 'K_Geom,Ls,12 = K_Geom,Ls,21 =' with none"
    ),
    extraction: crate::check::Extraction::MarkKept("as costa2023-eq183-k21: the extraction keeps ᵀ (eqs 176–178, seed lines 3108, 3117) and leaves no stray ᵀ near eq. 187"),
};

/// Eq. (187), entry (5,5).
pub static ERR_KG55: Erratum = Erratum {
    kind: ErratumKind::Erratum,
    id: "costa2023-eq187-k55",
    source: "costa2023",
    equation: "187",
    entry: "K_Geom,12 (5,5), θy1–θy2",
    printed: "+N̄L/30",
    derived: "−N̄L/30",
    evidence: "exact energy ½∫N w'² on the x–z bending DOFs; the x–y counterpart (6,6) is printed −N̄L/30 and a circular section must be invariant under rotation about x. The extracted sign is unambiguous ('𝑁𝑁�𝐿𝐿/30' vs '−𝑁𝑁�𝐿𝐿/30' on the same row pattern), and the thesis author's companion code has the same +L/30·N in its θy1–θy2 entry (geom_stiff_matrix_12b_local_func in mass_and_stiffness_matrix.py, github.com/costabm/floating_bridge_inhomogeneous_skew_winds; −L/30·N for θz1–θz2), where it is inactive (N = 0)",
    extraction: crate::check::Extraction::MarkKept("a lost minus could make +N̄L/30 from −N̄L/30, but the same extracted block keeps every other minus ('−36N̄/30L', '−N̄/10', '−N̄e0²', '−N̄L/30' on the next row), and the thesis author's companion code has the same + sign (see the evidence): the print is the source's"),
};

/// Eqs (186)–(188), torsion entries.
pub static ERR_KG_TORSION: Erratum = Erratum {
    kind: ErratumKind::Erratum,
    id: "costa2023-eq186-torsion",
    source: "costa2023",
    equation: "186",
    entry: "K_Geom,11/12/22 (4,4), θx–θx (also eqs 187, 188)",
    printed: "±N̄e0²",
    derived: "±N̄e0²/L",
    evidence: "units (torsional stiffness is N m/rad, N̄e0² is N m²) and the exact Wagner energy ½∫N e0² θ'² on the torsion DOFs. Unlikely to be an extraction loss: the same extracted blocks keep every other '/L' ('36𝑁𝑁�/30𝐿𝐿', '2𝑁𝑁�𝐿𝐿/15'); the printed form is wrong either way",
    extraction: crate::check::Extraction::MarkKept("a lost '/L' could explain N̄e0² for N̄e0²/L, but the same extracted blocks keep every other '/L' and both fraction forms ('36N̄/30L', '2N̄L/15', 'N̄ 10⁄' with a displaced solidus)"),
};

/// Below eq. (188): $`e_0^2`$.
pub static ERR_E0: Erratum = Erratum {
    kind: ErratumKind::Erratum,
    id: "costa2023-eq188-e0",
    source: "costa2023",
    equation: "188",
    entry: "definition of e0² below eq. 188",
    printed: "e0² = iy² + iz² + ey + ez",
    derived: "e0² = iy² + iz² + ey² + ez²",
    evidence: "polar radius of gyration about the shear centre of a random solid rectangle by quadrature; dimensions (m² vs m). Missing in print, not lost in extraction: the same extracted line (seed line 3675, '𝑒𝑒02 = 𝑖𝑖𝑦𝑦2 + 𝑖𝑖𝑧𝑧2 + 𝑒𝑒𝑦𝑦 + 𝑒𝑒𝑧𝑧') keeps the exponent 2 of e0, iy and iz and has none after ey, ez",
    extraction: crate::check::Extraction::MarkKept("lost exponents could explain ey, ez for ey², ez², but the same extracted line (seed line 3675) keeps the exponent 2 of e0, iy and iz"),
};

/// Eqs (186)–(188), bending-moment terms.
pub static ERR_KG_MOMENTS: Erratum = Erratum {
    kind: ErratumKind::Erratum,
    id: "costa2023-eq186-moments",
    source: "costa2023",
    equation: "186",
    entry: "K_Geom (2,4), (3,4), (4,2), (4,3): θx with uy, uz (also eqs 187, 188)",
    printed: "±M̄y, ±M̄z",
    derived: "dimensionally ±M̄y/L, ±M̄z/L (force per radian); the full moment terms are not derived (M̄ = 0 in the model)",
    evidence: "dimensional homogeneity only: under a change of length unit the printed matrix does not transform as a stiffness, the M̄/L form does. This confirms the printed units are wrong, not the complete moment terms",
    extraction: crate::check::Extraction::MarkKept("a lost '/L' could explain ±M̄y for ±M̄y/L, but the same matrices keep every other '/L' and the displaced-solidus form ('N̄ 10⁄'), and the M̄ entries read alike in all three of eqs 186–188"),
};

/// Eqs (186)–(188): the eccentric couplings the printed matrix omits.
pub static ERR_KG_ECCENTRIC: Erratum = Erratum {
    kind: ErratumKind::Erratum,
    id: "costa2023-eq186-eccentric",
    source: "costa2023",
    equation: "186",
    entry: "K_Geom (2,4), (3,4) and their partners in eqs 186–188 (uy, uz with θx) for e ≠ 0",
    printed: "no N̄ term there (only the M̄ terms): e enters only through e0² = iy² + iz² + ey² + ez²",
    derived: "+N̄ez/L on uy–θx and −N̄ey/L on uz–θx (thesis' e: shear centre relative to the centroid; signs at (uy1, θx1), (uz1, θx1), reversed across the nodes), from 2U_G = ∫N̄[(v' + ez θ')² + (w' − ey θ')² + (iy² + iz²)θ'²]",
    evidence: "whole-matrix comparison, random e ≠ 0, every other correction applied, against the exact work of the axial force acting at the centroid with shear-centre DOFs (the form of Timoshenko & Gere, Theory of Elastic Stability, §5.4, and Trahair, Flexural-Torsional Buckling of Structures, for asymmetric sections). The printed e0² is the θ'² coefficient of the same expansion, so the thesis keeps its e² terms and drops the cross terms. skewwind includes the couplings (local_geometric_stiffness); inactive in the model (e = 0)",
    extraction: crate::check::Extraction::NotAMark("whole terms (N̄ez/L, N̄ey/L) are absent, not a mark of a term"),
};

/// Sign convention of $`\bar N`$.
pub static ERR_SIGN: Erratum = Erratum {
    kind: ErratumKind::Clarification,
    id: "costa2023-eq185-sign",
    source: "costa2023",
    equation: "185",
    entry: "K_eff = K − K_Geom (text before eq. 185, and eq. 193) with 'tension increases the stiffness'",
    printed: "K_eff = K − K_Geom(N̄), N̄ 'the time-averaged axial force' (its sign is not stated)",
    derived: "N̄ compression-positive (N̄ = −N, N tension-positive): K − K_Geom(N̄) = K + K_G(N), the exact energy matrix, and tension stiffens as the text says",
    evidence: "whole matrices with random N of either sign and K_Geom with every documented correction: reading N̄ as tension, the printed combination softens a tensioned element, against the text; compression-positive N̄ reproduces the energy exactly. This is the convention of the thesis author's companion code ('positive N means compression!', geom_stiff_matrix_12b_local_func in mass_and_stiffness_matrix.py, github.com/costabm/floating_bridge_inhomogeneous_skew_winds) and of stability texts, which write K − P K_G with P the compressive load (e.g. Timoshenko & Gere). A convention left implicit, not an error: eq. 185's partition and the printed matrix hold under it",
    extraction: crate::check::Extraction::NotAMark(crate::check::A_READING),
};

/// Eq. (191): $`M_{21} = M_{12}`$.
pub static ERR_M21: Erratum = Erratum {
    kind: ErratumKind::Erratum,
    id: "costa2023-eq191-m21",
    source: "costa2023",
    equation: "191",
    entry: "block relation M_Ls,12 = M_Ls,21",
    printed: "M_Ls,21 = M_Ls,12",
    derived: "M_Ls,21 = M_Ls,12ᵀ",
    evidence: concat!(
        "exact kinetic energy on the x–y bending DOFs; the printed M12 ((2,6) = −13myL, (6,2) = +13myL) is exact as the upper-right block. Not an extraction artefact: ",
        keeps_transpose!(),
        ", and eq. 191's line (seed line 3723) reads 'M_Ls,12 = M_Ls,21 =' with none"
    ),
    extraction: crate::check::Extraction::MarkKept("as costa2023-eq183-k21: the extraction keeps ᵀ (eqs 176–178, seed lines 3108, 3117) and leaves no stray ᵀ near eq. 191"),
};

/// Eq. (191), entry (4,6).
pub static ERR_M46: Erratum = Erratum {
    kind: ErratumKind::Erratum,
    id: "costa2023-eq191-m46",
    source: "costa2023",
    equation: "191",
    entry: "M_Ls,12 (4,6), θx1–θz2",
    printed: "−14 my L ez (× L/420)",
    derived: "+14 my L ez (× L/420)",
    evidence: "−my ez ∫(1−ξ)N4 dx = +my ez L²/30; exact kinetic energy with random ez ≠ 0 and unequal masses; mirror symmetry with (4,5) = +14 mz L ey. Inactive in the model (ez = 0)",
    extraction: crate::check::Extraction::MarkKept("the printed '−14myLez' has a minus the derivation does not; an extraction loses marks rather than adding them, and the same extracted matrix keeps the signs of its mirror entry (4,5) '14mzLey' and of '−63myez', '−13mzL'"),
};

/// Eqs (190)–(192): which $`(e_y, e_z)`$ the eccentric mass terms need.
pub static ERR_ECCENTRICITY: Erratum = Erratum {
    kind: ErratumKind::Clarification,
    id: "costa2023-eq190-eccentricity",
    source: "costa2023",
    equation: "190",
    entry: "sign of ey, ez in the eccentric terms of eqs 190–192 (the 147, 63, 21, 14 families)",
    printed: "ey, ez 'the coordinates of the shear centre with respect to the centroid' — in the where-clause of eqs 185–188 (below eq. 188); the where-clause of eqs 189–192 defines only mx, my, mz and mθ",
    derived: "in eqs 190–192, (ey, ez) = the mass centre (centroid) relative to the reference (shear-centre) axis of the DOFs: the negative of that where-clause. skewwind's BeamSection uses this convention",
    evidence: "whole printed mass matrix (documented corrections applied) against the exact kinetic energy, random e ≠ 0: exact with the mass centre at +e from the DOF axis; with the where-clause carried over (mass centre at −e from shear-centre DOFs, the axis eqs 186–188 imply, their e0² being the polar radius of gyration about the shear centre) every eccentric term has the wrong sign. Not a handedness artefact if θx is right-handed like θy, θz (eq. 182's couplings fix θz = v', θy = −w'). The thesis author's companion code has no eccentric mass terms (e = 0), so it does not settle the sign. A clarification: e is never defined for eqs 190–192, and it is zero in the model",
    extraction: crate::check::Extraction::NotAMark(crate::check::A_READING),
};

/// Eqs (189)–(192), $`m_\theta`$.
pub static ERR_MTHETA: Erratum = Erratum {
    kind: ErratumKind::Clarification,
    id: "costa2023-eq190-mtheta",
    source: "costa2023",
    equation: "190",
    entry: "140 mθ, 70 mθ (also eqs 191, 192) with eccentricity",
    printed: "mθ 'the rotational mass per unit length (SI base units: kg m²)' — the thesis does not say about which axis",
    derived: "mθ about the reference (shear-centre) axis of the DOFs: mθ = I_c + my ez² + mz ey², I_c the polar mass inertia about the mass centre (I_c + m(ey² + ez²) for equal masses)",
    evidence: "whole printed mass matrix (documented corrections applied) against the exact kinetic energy with random e ≠ 0 and my ≠ mz: with mθ = I_c the θx entries miss my ez² + mz ey², with the parallel-axis form the matrix is exact. A clarification: the text leaves the axis open, and the readings coincide at e = 0, as in the model (where mθ = m(Iy + Iz)/A)",
    extraction: crate::check::Extraction::NotAMark(crate::check::A_READING),
};

/// Eq. (193): one-sided transformation.
pub static ERR_T193: Erratum = Erratum {
    kind: ErratumKind::Erratum,
    id: "costa2023-eq193-congruence",
    source: "costa2023",
    equation: "193",
    entry: "K_Gs = T_GsLs K_eff,Ls",
    printed: "K_Gs = T_GsLs (K_Ls − K_Geom,Ls)",
    derived: "K_Gs = Tᵀ K_eff,Ls T (congruence, u_Ls = T u_Gs)",
    evidence: "exact energy matrix in global DOFs of a randomly oriented element; the one-sided product is unsymmetric and changes the eigenvalues. The extracted text has a single T on one side in both 193 and 194 (seed lines 3800, 3802); the thesis author's companion code applies the congruence (T_LsGsᵀ A_local T_LsGs, transformations.py and mass_and_stiffness_matrix.py)",
    extraction: crate::check::Extraction::NotAMark("a whole factor (the right-hand T) is missing and the left one is not transposed; the extraction keeps both factors and the ᵀ of congruences elsewhere (eqs 41, 44)"),
};

/// Eq. (194): one-sided transformation.
pub static ERR_T194: Erratum = Erratum {
    kind: ErratumKind::Erratum,
    id: "costa2023-eq194-congruence",
    source: "costa2023",
    equation: "194",
    entry: "M_Gs = T_GsLs M_Ls",
    printed: "M_Gs = T_GsLs M_Ls",
    derived: "M_Gs = Tᵀ M_Ls T",
    evidence:
        "exact kinetic-energy matrix in global DOFs of a randomly oriented element, as eq. 193",
    extraction: crate::check::Extraction::NotAMark(
        "as costa2023-eq193-congruence: a whole factor is missing",
    ),
};

macro_rules! bridge_check {
    ($id:literal, audits [$($a:literal),*], uses [$($u:literal),*], $cmp:literal, $err:expr, [$($code:literal),*], $run:ident) => {
        Check {
            id: $id,
            source: "costa2023",
            audits: &[$($a),*],
            uses: &[$($u),*],
            compares: $cmp,
            measure: Measure::Relative,
            tolerance: TOL,
            erratum: $err,
            code: &[$($code),*],
            run: Run::Draws($run),
        }
    };
}

/// The bridge element and damping checks.
///
/// Each audits only the printed content it compares; the partitions (eqs 181, 185, 189),
/// the other blocks and the where-clauses it builds on are *uses*. Eqs 181, 185 and 189
/// (the partitions) are audited by the *assembled* checks, which compare whole matrices
/// with every documented correction applied.
pub static CHECKS: &[Check] = &[
    bridge_check!(
        "bridge.K_blocks_eq182_184",
        audits ["182", "183", "184"], uses ["181"],
        "printed K_Ls,11, K_Ls,12, K_Ls,22 vs the blocks of the exact strain-energy matrix (Gauss quadrature of the shape functions), random sections",
        None,
        ["bridge::element::stiffness_printed_blocks"],
        check_k_blocks
    ),
    bridge_check!(
        "bridge.K_elastic_eq181_183",
        audits ["183"], uses ["181", "182", "184"],
        "eq. 181 assembled with eq. 183's printed K21 = K12 (corrected: local_stiffness, K21 = K12ᵀ) vs the exact strain-energy matrix",
        Some(&ERR_K21),
        ["bridge::element::stiffness_printed", "bridge::element::local_stiffness"],
        check_k_full
    ),
    bridge_check!(
        "bridge.K_assembled_eq181",
        audits ["181"], uses ["182", "183", "184"],
        "eq. 181's partition of the printed blocks with the derived K21 = K12ᵀ vs the whole exact strain-energy matrix",
        None,
        ["bridge::element::PrintedBlocks::assemble"],
        check_k_assembled
    ),
    bridge_check!(
        "bridge.KG_k21_eq185_187",
        audits ["187"], uses ["185", "186", "188"],
        "eq. 187's printed K_G21 = K_G12 on the x–y bending DOFs (corrected: K_G12ᵀ) vs the exact ½∫N v'² matrix",
        Some(&ERR_KG21),
        ["bridge::element::geometric_stiffness_printed_blocks"],
        check_kg_21
    ),
    bridge_check!(
        "bridge.KG_k55_eq187",
        audits ["187"], uses ["185", "186", "188"],
        "printed K_G on the x–z bending DOFs, with K_G21 = K_G12ᵀ (corrected: (5,5) = −N̄L/30) vs the exact ½∫N w'² matrix",
        Some(&ERR_KG55),
        ["bridge::element::geometric_stiffness_printed_blocks"],
        check_kg_55
    ),
    bridge_check!(
        "bridge.KG_torsion_eq186_188",
        audits ["186", "187", "188"], uses ["185"],
        "printed K_G on the torsion DOFs, ±N̄e0² (corrected: ±N̄e0²/L) vs the exact Wagner energy ½∫N e0² θ'²",
        Some(&ERR_KG_TORSION),
        ["bridge::element::geometric_stiffness_printed_blocks"],
        check_kg_torsion
    ),
    bridge_check!(
        "bridge.e0_eq188",
        audits ["188"], uses [],
        "printed e0² = iy² + iz² + ey + ez (corrected: BeamSection::e0_squared) vs the polar radius of gyration about the shear centre of a random rectangle (quadrature)",
        Some(&ERR_E0),
        ["bridge::element::e0_squared_printed", "bridge::element::BeamSection::e0_squared"],
        check_e0
    ),
    bridge_check!(
        "bridge.KG_moments_eq186_188",
        audits ["186", "187", "188"], uses ["185"],
        "dimensional homogeneity of K_G with random M̄y, M̄z ≠ 0 under a change of length unit: printed ±M̄ (corrected: ±M̄/L), other entries derived",
        Some(&ERR_KG_MOMENTS),
        ["bridge::element::geometric_stiffness_printed_blocks"],
        check_kg_moments
    ),
    bridge_check!(
        "bridge.KG_eccentric_eq186_188",
        audits ["186", "187", "188"], uses ["185"],
        "whole printed K_G with random e ≠ 0 and every other correction applied (corrected: local_geometric_stiffness, with the couplings N̄e/L of uy, uz with θx) vs the exact ½∫N[(v' − ez θ')² + (w' + ey θ')² + i²θ'²] matrix",
        Some(&ERR_KG_ECCENTRIC),
        ["bridge::element::geometric_stiffness_printed_blocks", "bridge::element::local_geometric_stiffness"],
        check_kg_eccentric
    ),
    bridge_check!(
        "bridge.KG_assembled_eq185",
        audits ["185"], uses ["186", "187", "188"],
        "eq. 185's partition of the printed K_G blocks with every documented correction and the eccentric couplings vs the whole exact geometric-stiffness matrix, random e ≠ 0",
        None,
        ["bridge::element::geometric_stiffness_printed_blocks", "bridge::element::geometric_eccentric_couplings"],
        check_kg_assembled
    ),
    bridge_check!(
        "bridge.Keff_sign_eq185_193",
        audits ["185", "193"], uses ["181", "186", "187", "188"],
        "K − K_Geom(N̄ = N, tension-positive) (corrected: N̄ = −N, compression-positive) vs the exact K + K_G(N) energy matrix, whole matrices",
        Some(&ERR_SIGN),
        ["bridge::element::local_stiffness", "bridge::element::geometric_stiffness_printed_blocks"],
        check_keff_sign
    ),
    bridge_check!(
        "bridge.M_blocks_eq190_192",
        audits ["190", "192"], uses ["189"],
        "printed M_Ls,11, M_Ls,22 with random eccentricities and unequal mx, my, mz vs the blocks of the exact kinetic-energy matrix (mθ about the reference axis, e the mass centre relative to it)",
        None,
        ["bridge::element::mass_printed_blocks"],
        check_m_blocks
    ),
    bridge_check!(
        "bridge.M_m21_eq189_191",
        audits ["191"], uses ["189", "190", "192"],
        "eq. 189 with eq. 191's printed M21 = M12 on the x–y bending DOFs (corrected: M12ᵀ) vs the exact kinetic-energy matrix",
        Some(&ERR_M21),
        ["bridge::element::mass_printed_blocks"],
        check_m_21
    ),
    bridge_check!(
        "bridge.M_m46_eq191",
        audits ["191"], uses ["189"],
        "printed M_Ls,12 with random ey, ez ≠ 0 and unequal masses (corrected: (4,6) = +14 my L ez) vs the exact kinetic-energy block",
        Some(&ERR_M46),
        ["bridge::element::mass_printed_blocks"],
        check_m_46
    ),
    bridge_check!(
        "bridge.M_eccentricity_eq190_192",
        audits ["190", "191", "192"], uses ["188", "189"],
        "whole printed M_Ls (documented corrections applied) vs the exact kinetic energy with the mass centre at −e from the DOF axis (the where-clause below eq. 188 carried over; corrected: at +e)",
        Some(&ERR_ECCENTRICITY),
        ["bridge::element::mass_printed_blocks"],
        check_m_eccentricity
    ),
    bridge_check!(
        "bridge.M_mtheta_eq190_192",
        audits ["190", "191", "192"], uses ["189"],
        "whole printed M_Ls (documented corrections applied) with mθ = I_c about the mass centre (corrected: I_c + my ez² + mz ey², about the reference axis) vs the exact kinetic-energy matrix, random eccentricities, unequal masses",
        Some(&ERR_MTHETA),
        ["bridge::element::mass_printed_blocks"],
        check_m_theta
    ),
    bridge_check!(
        "bridge.M_assembled_eq189",
        audits ["189"], uses ["190", "191", "192"],
        "eq. 189's partition of the printed mass blocks with the documented corrections vs the whole exact kinetic-energy matrix, random eccentricities, unequal masses",
        None,
        ["bridge::element::mass_printed_blocks", "bridge::element::PrintedBlocks::assemble"],
        check_m_assembled
    ),
    bridge_check!(
        "bridge.transform_K_eq193",
        audits ["193"], uses ["181", "185"],
        "printed T_GsLs K_eff,Ls (corrected: to_global, Tᵀ K T) vs the exact energy matrix in global DOFs, random orientation",
        Some(&ERR_T193),
        ["bridge::element::to_global_printed", "bridge::element::to_global"],
        check_transform_k
    ),
    bridge_check!(
        "bridge.transform_M_eq194",
        audits ["194"], uses ["189"],
        "printed T_GsLs M_Ls (corrected: to_global, with local_consistent_mass) vs the exact kinetic-energy matrix in global DOFs, random orientation",
        Some(&ERR_T194),
        ["bridge::element::to_global_printed", "bridge::element::to_global"],
        check_transform_m
    ),
    bridge_check!(
        "bridge.rayleigh_eq195_196",
        audits ["196"], uses ["195"],
        "eq. 196 (Rayleigh::damping_ratio, coefficients from from_periods) vs the modal damping ratio of C = a0 M + a1 K of a random 3-DOF system, and vs the two target ratios",
        None,
        ["bridge::damping::Rayleigh::damping_ratio", "bridge::damping::Rayleigh::from_periods"],
        check_rayleigh
    ),
];
