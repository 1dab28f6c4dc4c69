//! 12-DOF beam element matrices (thesis eqs 181–194), derived from first
//! principles; see `derivations/bridge-elements.md` for every place where the
//! printed matrices differ from the derivation.
//!
//! DOF order at each end: $`(u_x, u_y, u_z, \theta_x, \theta_y, \theta_z)`$ in the
//! element's local axes; node 1 then node 2. Rotations are right-handed about
//! the local axes, so $`\theta_z = v'`$ and $`\theta_y = -w'`$.

use nalgebra::{Matrix3, SMatrix};

use super::error::BridgeError;
use super::geometry::Frame;

/// A 12 × 12 element matrix.
pub type Matrix12 = SMatrix<f64, 12, 12>;

/// Section, material and mass properties of a prismatic beam.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamSection {
    /// Young's modulus $`E`$ (Pa).
    pub e: f64,
    /// Shear modulus $`G`$ (Pa).
    pub g: f64,
    /// Area $`A`$ (m²).
    pub area: f64,
    /// Second moment of area about local $`y`$, $`I_y`$ (m⁴) (vertical bending).
    pub iy: f64,
    /// Second moment of area about local $`z`$, $`I_z`$ (m⁴) (horizontal bending).
    pub iz: f64,
    /// Torsional constant $`J`$ (m⁴).
    pub j: f64,
    /// Translational mass per length $`m_x = m_y = m_z`$ (kg/m).
    pub mass_per_length: f64,
    /// Torsional mass moment of inertia per length $`m_\theta`$ (kg m²/m), about
    /// the reference (shear-centre) axis, i.e. including $`m(e_y^2 + e_z^2)`$.
    pub torsional_mass_per_length: f64,
    /// Shear-centre coordinate $`e_y`$ relative to the centroid (m) (0 in the model).
    pub ey: f64,
    /// Shear-centre coordinate $`e_z`$ relative to the centroid (m) (0 in the model).
    pub ez: f64,
}

impl BeamSection {
    /// Check that all properties are physically admissible.
    pub fn validate(&self) -> Result<(), BridgeError> {
        let positive = [
            ("E", self.e),
            ("G", self.g),
            ("A", self.area),
            ("Iy", self.iy),
            ("Iz", self.iz),
            ("J", self.j),
            ("mass_per_length", self.mass_per_length),
            ("torsional_mass_per_length", self.torsional_mass_per_length),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(BridgeError::property(name, format!("must be > 0, got {v}")));
            }
        }
        for (name, v) in [("ey", self.ey), ("ez", self.ez)] {
            if !v.is_finite() {
                return Err(BridgeError::property(name, "must be finite"));
            }
        }
        Ok(())
    }

    /// $`e_0^2 = i_y^2 + i_z^2 + e_y^2 + e_z^2`$ with $`i_y^2 = I_y/A`$, $`i_z^2 = I_z/A`$
    /// (the printed "$`i_y^2 + i_z^2 + e_y + e_z`$" below eq. 188 lost two exponents).
    pub fn e0_squared(&self) -> f64 {
        (self.iy + self.iz) / self.area + self.ey * self.ey + self.ez * self.ez
    }
}

fn check_length(l: f64) -> Result<(), BridgeError> {
    if l.is_finite() && l > 0.0 {
        Ok(())
    } else {
        Err(BridgeError::property(
            "element length",
            format!("must be > 0, got {l}"),
        ))
    }
}

/// Fill the lower triangle from the upper one.
fn symmetrise_upper(m: &mut Matrix12) {
    for i in 0..12 {
        for j in 0..i {
            m[(i, j)] = m[(j, i)];
        }
    }
}

/// Eqs. (181)–(184): local elastic stiffness of the 12-DOF Euler–Bernoulli beam,
/// $`K_{Ls} = \begin{bmatrix} K_{11} & K_{12} \\ K_{12}^\top & K_{22}\end{bmatrix}`$ with, e.g.,
/// ```math
/// K_{11} = \mathrm{diag\,blocks}\big(\tfrac{EA}{L}, \tfrac{12EI_z}{L^3}, \tfrac{12EI_y}{L^3}, \tfrac{GJ}{L}, \tfrac{4EI_y}{L}, \tfrac{4EI_z}{L}\big)
/// ```
/// plus the couplings
/// $`K_{u_y\theta_z} = 6EI_z/L^2`$, $`K_{u_z\theta_y} = -6EI_y/L^2`$.
/// Note $`K_{21} = K_{12}^\top`$, not $`K_{12}`$ as printed in eq. (183).
pub fn local_stiffness(sec: &BeamSection, l: f64) -> Result<Matrix12, BridgeError> {
    sec.validate()?;
    check_length(l)?;
    let (e, g) = (sec.e, sec.g);
    let ea = e * sec.area / l;
    let gj = g * sec.j / l;
    let (eiy, eiz) = (e * sec.iy, e * sec.iz);
    let (l2, l3) = (l * l, l * l * l);
    let mut k = Matrix12::zeros();
    k[(0, 0)] = ea;
    k[(0, 6)] = -ea;
    k[(6, 6)] = ea;
    // bending in the local x-y plane (u_y, theta_z)
    k[(1, 1)] = 12.0 * eiz / l3;
    k[(1, 5)] = 6.0 * eiz / l2;
    k[(1, 7)] = -12.0 * eiz / l3;
    k[(1, 11)] = 6.0 * eiz / l2;
    k[(5, 5)] = 4.0 * eiz / l;
    k[(5, 7)] = -6.0 * eiz / l2;
    k[(5, 11)] = 2.0 * eiz / l;
    k[(7, 7)] = 12.0 * eiz / l3;
    k[(7, 11)] = -6.0 * eiz / l2;
    k[(11, 11)] = 4.0 * eiz / l;
    // bending in the local x-z plane (u_z, theta_y), theta_y = -w'
    k[(2, 2)] = 12.0 * eiy / l3;
    k[(2, 4)] = -6.0 * eiy / l2;
    k[(2, 8)] = -12.0 * eiy / l3;
    k[(2, 10)] = -6.0 * eiy / l2;
    k[(4, 4)] = 4.0 * eiy / l;
    k[(4, 8)] = 6.0 * eiy / l2;
    k[(4, 10)] = 2.0 * eiy / l;
    k[(8, 8)] = 12.0 * eiy / l3;
    k[(8, 10)] = 6.0 * eiy / l2;
    k[(10, 10)] = 4.0 * eiy / l;
    // torsion
    k[(3, 3)] = gj;
    k[(3, 9)] = -gj;
    k[(9, 9)] = gj;
    symmetrise_upper(&mut k);
    Ok(k)
}

/// Eqs. (185)–(188): local geometric stiffness for a constant axial force
/// (bending moments $`\bar M_y = \bar M_z = 0`$, as in all the thesis' analyses).
///
/// **Sign convention:** `axial_force` $`N`$ is **tension-positive** and the
/// effective stiffness is $`K_{eff} = K + K_G(N)`$, so tension stiffens. The
/// thesis writes $`K_{eff} = K - K_{Geom}`$ with the same matrix; that agrees
/// with its statement "tension increases the stiffness" only if its
/// $`\bar N`$ is compression-positive, so $`K_{Geom}(\bar N) = K_G(N = -\bar N)`$
/// and $`K - K_{Geom}(\bar N) = K + K_G(N)`$.
///
/// With $`a = N/L`$: $`K_{u_y u_y} = \tfrac{6}{5}a`$ (printed $`36\bar N/30L`$),
/// $`K_{u_y\theta_z} = \tfrac{a L}{10}`$, $`K_{\theta\theta,ii} = \tfrac{2aL^2}{15}`$,
/// $`K_{\theta\theta,12} = -\tfrac{aL^2}{30}`$ (both planes; the printed $`+\bar N L/30`$
/// in the $`\theta_y`$ entry of eq. 187 has the wrong sign), torsion
/// $`K_{\theta_x\theta_x} = a\,e_0^2`$ (printed $`\bar N e_0^2`$, missing $`1/L`$).
pub fn local_geometric_stiffness(
    sec: &BeamSection,
    l: f64,
    axial_force: f64,
) -> Result<Matrix12, BridgeError> {
    sec.validate()?;
    check_length(l)?;
    if !axial_force.is_finite() {
        return Err(BridgeError::property("axial force", "must be finite"));
    }
    let a = axial_force / l;
    let e02 = sec.e0_squared();
    let mut k = Matrix12::zeros();
    // x-y plane (u_y, theta_z)
    k[(1, 1)] = 1.2 * a;
    k[(1, 5)] = a * l / 10.0;
    k[(1, 7)] = -1.2 * a;
    k[(1, 11)] = a * l / 10.0;
    k[(5, 5)] = 2.0 * a * l * l / 15.0;
    k[(5, 7)] = -a * l / 10.0;
    k[(5, 11)] = -a * l * l / 30.0;
    k[(7, 7)] = 1.2 * a;
    k[(7, 11)] = -a * l / 10.0;
    k[(11, 11)] = 2.0 * a * l * l / 15.0;
    // x-z plane (u_z, theta_y)
    k[(2, 2)] = 1.2 * a;
    k[(2, 4)] = -a * l / 10.0;
    k[(2, 8)] = -1.2 * a;
    k[(2, 10)] = -a * l / 10.0;
    k[(4, 4)] = 2.0 * a * l * l / 15.0;
    k[(4, 8)] = a * l / 10.0;
    k[(4, 10)] = -a * l * l / 30.0;
    k[(8, 8)] = 1.2 * a;
    k[(8, 10)] = a * l / 10.0;
    k[(10, 10)] = 2.0 * a * l * l / 15.0;
    // torsion (Wagner term of a centrally loaded bar)
    k[(3, 3)] = a * e02;
    k[(3, 9)] = -a * e02;
    k[(9, 9)] = a * e02;
    symmetrise_upper(&mut k);
    Ok(k)
}

/// Eqs. (189)–(192): consistent mass matrix (Hermite cubics for bending,
/// linear shape functions for axial and torsional motion), with the
/// shear-centre eccentricity couplings. With $`c = mL/420`$:
/// $`M_{u_xu_x} = 140c`$, $`M_{u_yu_y} = 156c`$, $`M_{u_y\theta_z} = 22Lc`$,
/// $`M_{\theta_z\theta_z} = 4L^2c`$, $`M_{12}`$: $`70c, 54c, -13Lc, -3L^2c`$;
/// torsion $`\tfrac{m_\theta L}{420}(140, 70)`$; eccentric terms
/// $`M_{u_y\theta_x} = -147\,m e_z L/420`$, $`M_{u_z\theta_x} = 147\,m e_y L/420`$, ….
/// Note $`M_{21} = M_{12}^\top`$ (not $`M_{12}`$ as printed in eq. 191) and the
/// $`(\theta_{x1}, \theta_{z2})`$ entry is $`+14\,m e_z L^2/420`$ (printed with a minus).
pub fn local_consistent_mass(sec: &BeamSection, l: f64) -> Result<Matrix12, BridgeError> {
    sec.validate()?;
    check_length(l)?;
    let m = sec.mass_per_length;
    let c = m * l / 420.0;
    let ct = sec.torsional_mass_per_length * l / 420.0;
    let (ey, ez) = (sec.ey, sec.ez);
    let mut k = Matrix12::zeros();
    k[(0, 0)] = 140.0 * c;
    k[(0, 6)] = 70.0 * c;
    k[(6, 6)] = 140.0 * c;
    // x-y plane
    k[(1, 1)] = 156.0 * c;
    k[(1, 5)] = 22.0 * l * c;
    k[(1, 7)] = 54.0 * c;
    k[(1, 11)] = -13.0 * l * c;
    k[(5, 5)] = 4.0 * l * l * c;
    k[(5, 7)] = 13.0 * l * c;
    k[(5, 11)] = -3.0 * l * l * c;
    k[(7, 7)] = 156.0 * c;
    k[(7, 11)] = -22.0 * l * c;
    k[(11, 11)] = 4.0 * l * l * c;
    // x-z plane
    k[(2, 2)] = 156.0 * c;
    k[(2, 4)] = -22.0 * l * c;
    k[(2, 8)] = 54.0 * c;
    k[(2, 10)] = 13.0 * l * c;
    k[(4, 4)] = 4.0 * l * l * c;
    k[(4, 8)] = -13.0 * l * c;
    k[(4, 10)] = -3.0 * l * l * c;
    k[(8, 8)] = 156.0 * c;
    k[(8, 10)] = 22.0 * l * c;
    k[(10, 10)] = 4.0 * l * l * c;
    // torsion
    k[(3, 3)] = 140.0 * ct;
    k[(3, 9)] = 70.0 * ct;
    k[(9, 9)] = 140.0 * ct;
    // eccentricity couplings: centroid at (e_y, e_z) from the reference axis,
    // v_c = v - e_z theta_x, w_c = w + e_y theta_x
    let cy = ey * c; // times m e_y L / 420
    let cz = ez * c;
    k[(1, 3)] = -147.0 * cz;
    k[(1, 9)] = -63.0 * cz;
    k[(2, 3)] = 147.0 * cy;
    k[(2, 9)] = 63.0 * cy;
    k[(3, 4)] = -21.0 * l * cy;
    k[(3, 5)] = -21.0 * l * cz;
    k[(3, 7)] = -63.0 * cz;
    k[(3, 8)] = 63.0 * cy;
    k[(3, 10)] = 14.0 * l * cy;
    k[(3, 11)] = 14.0 * l * cz;
    k[(4, 9)] = -14.0 * l * cy;
    k[(5, 9)] = -14.0 * l * cz;
    k[(7, 9)] = -147.0 * cz;
    k[(8, 9)] = 147.0 * cy;
    k[(9, 10)] = 21.0 * l * cy;
    k[(9, 11)] = 21.0 * l * cz;
    symmetrise_upper(&mut k);
    Ok(k)
}

/// Eqs. (193)–(194): the $`12\times12`$ transformation $`T = \mathrm{diag}(R, R, R, R)`$
/// with $`u_{Ls} = T\,u_{Gs}`$ ($`R`$'s rows are the local axes in global
/// coordinates).
pub fn transformation(frame: &Frame) -> Matrix12 {
    let mut t = Matrix12::zeros();
    for b in 0..4 {
        t.fixed_view_mut::<3, 3>(3 * b, 3 * b).copy_from(frame);
    }
    t
}

/// Eqs. (193)–(194): $`K_{Gs} = T^\top K_{Ls}\,T`$ (the printed "$`T\,K_{Ls}`$" omits
/// the congruence). The same for mass.
pub fn to_global(frame: &Frame, local: &Matrix12) -> Matrix12 {
    let t = transformation(frame);
    t.transpose() * local * t
}

/// A nodal $`6\times6`$ matrix given in a local frame, expressed in global axes:
/// $`P_{Gs} = T_6^\top P_{Ls} T_6`$, $`T_6 = \mathrm{diag}(R, R)`$.
pub fn nodal_to_global(frame: &Frame, local: &SMatrix<f64, 6, 6>) -> SMatrix<f64, 6, 6> {
    let mut t = SMatrix::<f64, 6, 6>::zeros();
    t.fixed_view_mut::<3, 3>(0, 0).copy_from(frame);
    t.fixed_view_mut::<3, 3>(3, 3).copy_from(frame);
    t.transpose() * local * t
}

/// The identity frame (local = global), handy in tests.
pub fn identity_frame() -> Frame {
    Matrix3::identity()
}

// ---------------------------------------------------------------------------
// The matrices AS PRINTED in the thesis, for the audit (`bridge::checks`).
// Indices in the comments are the thesis' 1-based (row, column) within a 6 × 6 block.
// ---------------------------------------------------------------------------

/// A 6 × 6 block of an element matrix.
pub type Matrix6 = SMatrix<f64, 6, 6>;

/// The three printed blocks $`(X_{11}, X_{12}, X_{22})`$ of a partitioned element matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrintedBlocks {
    /// $`X_{11}`$ (node 1 – node 1).
    pub b11: Matrix6,
    /// $`X_{12}`$ (node 1 – node 2), which the thesis also prints as $`X_{21}`$.
    pub b12: Matrix6,
    /// $`X_{22}`$ (node 2 – node 2).
    pub b22: Matrix6,
}

impl PrintedBlocks {
    /// The $`12\times12`$ matrix $`\begin{bmatrix} X_{11} & X_{12} \\ X_{21} & X_{22}\end{bmatrix}`$
    /// with $`X_{21} = X_{12}`$ **as printed** (`transpose_21 = false`) or with the derived
    /// $`X_{21} = X_{12}^\top`$ (`transpose_21 = true`).
    pub fn assemble(&self, transpose_21: bool) -> Matrix12 {
        let mut m = Matrix12::zeros();
        m.fixed_view_mut::<6, 6>(0, 0).copy_from(&self.b11);
        m.fixed_view_mut::<6, 6>(0, 6).copy_from(&self.b12);
        let b21 = if transpose_21 {
            self.b12.transpose()
        } else {
            self.b12
        };
        m.fixed_view_mut::<6, 6>(6, 0).copy_from(&b21);
        m.fixed_view_mut::<6, 6>(6, 6).copy_from(&self.b22);
        m
    }
}

/// Set the thesis' 1-based entry `(r, c)` of a block.
fn put(b: &mut Matrix6, r: usize, c: usize, v: f64) {
    b[(r - 1, c - 1)] = v;
}

/// Fill the lower triangle of a printed "sym." block from its upper triangle.
fn sym6(b: &mut Matrix6) {
    for i in 0..6 {
        for j in 0..i {
            b[(i, j)] = b[(j, i)];
        }
    }
}

/// Eqs. (182)–(184) as printed: the blocks $`K_{Ls,11}`$, $`K_{Ls,12}`$ (printed
/// $`= K_{Ls,21}`$) and $`K_{Ls,22}`$ of the elastic stiffness, e.g.
/// ```math
/// K_{Ls,12} = \begin{bmatrix}
/// -\tfrac{EA}{L} & 0 & 0 & 0 & 0 & 0 \\
/// 0 & -\tfrac{12EI_z}{L^3} & 0 & 0 & 0 & \tfrac{6EI_z}{L^2} \\
/// 0 & 0 & -\tfrac{12EI_y}{L^3} & 0 & -\tfrac{6EI_y}{L^2} & 0 \\
/// 0 & 0 & 0 & -\tfrac{GJ}{L} & 0 & 0 \\
/// 0 & 0 & \tfrac{6EI_y}{L^2} & 0 & \tfrac{2EI_y}{L} & 0 \\
/// 0 & -\tfrac{6EI_z}{L^2} & 0 & 0 & 0 & \tfrac{2EI_z}{L}
/// \end{bmatrix}
/// ```
/// No validation: the audit feeds it admissible random sections.
pub fn stiffness_printed_blocks(sec: &BeamSection, l: f64) -> PrintedBlocks {
    let (ea, gj) = (sec.e * sec.area / l, sec.g * sec.j / l);
    let (eiy, eiz) = (sec.e * sec.iy, sec.e * sec.iz);
    let (l2, l3) = (l * l, l * l * l);
    let mut b11 = Matrix6::zeros();
    put(&mut b11, 1, 1, ea);
    put(&mut b11, 2, 2, 12.0 * eiz / l3);
    put(&mut b11, 2, 6, 6.0 * eiz / l2);
    put(&mut b11, 3, 3, 12.0 * eiy / l3);
    put(&mut b11, 3, 5, -6.0 * eiy / l2);
    put(&mut b11, 4, 4, gj);
    put(&mut b11, 5, 5, 4.0 * eiy / l);
    put(&mut b11, 6, 6, 4.0 * eiz / l);
    sym6(&mut b11);
    let mut b12 = Matrix6::zeros();
    put(&mut b12, 1, 1, -ea);
    put(&mut b12, 2, 2, -12.0 * eiz / l3);
    put(&mut b12, 2, 6, 6.0 * eiz / l2);
    put(&mut b12, 3, 3, -12.0 * eiy / l3);
    put(&mut b12, 3, 5, -6.0 * eiy / l2);
    put(&mut b12, 4, 4, -gj);
    put(&mut b12, 5, 3, 6.0 * eiy / l2);
    put(&mut b12, 5, 5, 2.0 * eiy / l);
    put(&mut b12, 6, 2, -6.0 * eiz / l2);
    put(&mut b12, 6, 6, 2.0 * eiz / l);
    let mut b22 = Matrix6::zeros();
    put(&mut b22, 1, 1, ea);
    put(&mut b22, 2, 2, 12.0 * eiz / l3);
    put(&mut b22, 2, 6, -6.0 * eiz / l2);
    put(&mut b22, 3, 3, 12.0 * eiy / l3);
    put(&mut b22, 3, 5, 6.0 * eiy / l2);
    put(&mut b22, 4, 4, gj);
    put(&mut b22, 5, 5, 4.0 * eiy / l);
    put(&mut b22, 6, 6, 4.0 * eiz / l);
    sym6(&mut b22);
    PrintedBlocks { b11, b12, b22 }
}

/// Eq. (181) with eqs. (182)–(184) as printed, including the printed block relation
/// $`K_{Ls,21} = K_{Ls,12}`$ of eq. (183).
pub fn stiffness_printed(sec: &BeamSection, l: f64) -> Matrix12 {
    stiffness_printed_blocks(sec, l).assemble(false)
}

/// The expression printed below eq. (188): $`e_0^2 = i_y^2 + i_z^2 + e_y + e_z`$
/// (two exponents missing; compare [`BeamSection::e0_squared`]).
pub fn e0_squared_printed(sec: &BeamSection) -> f64 {
    (sec.iy + sec.iz) / sec.area + sec.ey + sec.ez
}

/// Eqs. (186)–(188) as printed: the blocks of $`K_{Geom,Ls}`$ for the time-averaged axial
/// force $`\bar N`$ (`nbar`, the thesis' sign) and bending moments $`\bar M_y`$, $`\bar M_z`$,
/// with $`e_0^2`$ supplied (`e0sq`), e.g.
/// ```math
/// K_{Geom,Ls,12} = \begin{bmatrix}
/// 0 & 0 & 0 & 0 & 0 & 0 \\
/// 0 & -\tfrac{36\bar N}{30L} & 0 & \bar M_y & 0 & \tfrac{\bar N}{10} \\
/// 0 & 0 & -\tfrac{36\bar N}{30L} & \bar M_z & -\tfrac{\bar N}{10} & 0 \\
/// 0 & \bar M_y & \bar M_z & -\bar N e_0^2 & 0 & 0 \\
/// 0 & 0 & \tfrac{\bar N}{10} & 0 & \tfrac{\bar N L}{30} & 0 \\
/// 0 & -\tfrac{\bar N}{10} & 0 & 0 & 0 & -\tfrac{\bar N L}{30}
/// \end{bmatrix}
/// ```
pub fn geometric_stiffness_printed_blocks(
    l: f64,
    nbar: f64,
    my: f64,
    mz: f64,
    e0sq: f64,
) -> PrintedBlocks {
    let n = nbar;
    let d = 36.0 * n / (30.0 * l);
    let mut b11 = Matrix6::zeros();
    put(&mut b11, 2, 2, d);
    put(&mut b11, 2, 4, -my);
    put(&mut b11, 2, 6, n / 10.0);
    put(&mut b11, 3, 3, d);
    put(&mut b11, 3, 4, -mz);
    put(&mut b11, 3, 5, -n / 10.0);
    put(&mut b11, 4, 4, n * e0sq);
    put(&mut b11, 5, 5, 2.0 * n * l / 15.0);
    put(&mut b11, 6, 6, 2.0 * n * l / 15.0);
    sym6(&mut b11);
    let mut b12 = Matrix6::zeros();
    put(&mut b12, 2, 2, -d);
    put(&mut b12, 2, 4, my);
    put(&mut b12, 2, 6, n / 10.0);
    put(&mut b12, 3, 3, -d);
    put(&mut b12, 3, 4, mz);
    put(&mut b12, 3, 5, -n / 10.0);
    put(&mut b12, 4, 2, my);
    put(&mut b12, 4, 3, mz);
    put(&mut b12, 4, 4, -n * e0sq);
    put(&mut b12, 5, 3, n / 10.0);
    put(&mut b12, 5, 5, n * l / 30.0);
    put(&mut b12, 6, 2, -n / 10.0);
    put(&mut b12, 6, 6, -n * l / 30.0);
    let mut b22 = Matrix6::zeros();
    put(&mut b22, 2, 2, d);
    put(&mut b22, 2, 4, -my);
    put(&mut b22, 2, 6, -n / 10.0);
    put(&mut b22, 3, 3, d);
    put(&mut b22, 3, 4, -mz);
    put(&mut b22, 3, 5, n / 10.0);
    put(&mut b22, 4, 4, n * e0sq);
    put(&mut b22, 5, 5, 2.0 * n * l / 15.0);
    put(&mut b22, 6, 6, 2.0 * n * l / 15.0);
    sym6(&mut b22);
    PrintedBlocks { b11, b12, b22 }
}

/// Eq. (185) with eqs. (186)–(188) as printed, including $`K_{Geom,21} = K_{Geom,12}`$
/// (eq. 187) and the printed $`e_0^2`$ below eq. (188).
pub fn geometric_stiffness_printed(
    sec: &BeamSection,
    l: f64,
    nbar: f64,
    my: f64,
    mz: f64,
) -> Matrix12 {
    geometric_stiffness_printed_blocks(l, nbar, my, mz, e0_squared_printed(sec)).assemble(false)
}

/// Eqs. (190)–(192) as printed: the blocks of $`M_{Ls}`$ with
/// $`m_x = m_y = m_z = m`$ and $`m_\theta`$ = `torsional_mass_per_length`, e.g.
/// ```math
/// M_{Ls,12} = \frac{L}{420}\begin{bmatrix}
/// 70m & 0 & 0 & 0 & 0 & 0 \\
/// 0 & 54m & 0 & -63me_z & 0 & -13mL \\
/// 0 & 0 & 54m & 63me_y & 13mL & 0 \\
/// 0 & -63me_z & 63me_y & 70m_\theta & 14mLe_y & -14mLe_z \\
/// 0 & 0 & -13mL & -14mLe_y & -3mL^2 & 0 \\
/// 0 & 13mL & 0 & -14mLe_z & 0 & -3mL^2
/// \end{bmatrix}
/// ```
pub fn mass_printed_blocks(sec: &BeamSection, l: f64) -> PrintedBlocks {
    let m = sec.mass_per_length;
    let mt = sec.torsional_mass_per_length;
    let (ey, ez) = (sec.ey, sec.ez);
    let c = l / 420.0;
    let mut b11 = Matrix6::zeros();
    put(&mut b11, 1, 1, 140.0 * m);
    put(&mut b11, 2, 2, 156.0 * m);
    put(&mut b11, 2, 4, -147.0 * m * ez);
    put(&mut b11, 2, 6, 22.0 * m * l);
    put(&mut b11, 3, 3, 156.0 * m);
    put(&mut b11, 3, 4, 147.0 * m * ey);
    put(&mut b11, 3, 5, -22.0 * m * l);
    put(&mut b11, 4, 4, 140.0 * mt);
    put(&mut b11, 4, 5, -21.0 * m * l * ey);
    put(&mut b11, 4, 6, -21.0 * m * l * ez);
    put(&mut b11, 5, 5, 4.0 * m * l * l);
    put(&mut b11, 6, 6, 4.0 * m * l * l);
    sym6(&mut b11);
    let mut b12 = Matrix6::zeros();
    put(&mut b12, 1, 1, 70.0 * m);
    put(&mut b12, 2, 2, 54.0 * m);
    put(&mut b12, 2, 4, -63.0 * m * ez);
    put(&mut b12, 2, 6, -13.0 * m * l);
    put(&mut b12, 3, 3, 54.0 * m);
    put(&mut b12, 3, 4, 63.0 * m * ey);
    put(&mut b12, 3, 5, 13.0 * m * l);
    put(&mut b12, 4, 2, -63.0 * m * ez);
    put(&mut b12, 4, 3, 63.0 * m * ey);
    put(&mut b12, 4, 4, 70.0 * mt);
    put(&mut b12, 4, 5, 14.0 * m * l * ey);
    put(&mut b12, 4, 6, -14.0 * m * l * ez);
    put(&mut b12, 5, 3, -13.0 * m * l);
    put(&mut b12, 5, 4, -14.0 * m * l * ey);
    put(&mut b12, 5, 5, -3.0 * m * l * l);
    put(&mut b12, 6, 2, 13.0 * m * l);
    put(&mut b12, 6, 4, -14.0 * m * l * ez);
    put(&mut b12, 6, 6, -3.0 * m * l * l);
    let mut b22 = Matrix6::zeros();
    put(&mut b22, 1, 1, 140.0 * m);
    put(&mut b22, 2, 2, 156.0 * m);
    put(&mut b22, 2, 4, -147.0 * m * ez);
    put(&mut b22, 2, 6, -22.0 * m * l);
    put(&mut b22, 3, 3, 156.0 * m);
    put(&mut b22, 3, 4, 147.0 * m * ey);
    put(&mut b22, 3, 5, 22.0 * m * l);
    put(&mut b22, 4, 4, 140.0 * mt);
    put(&mut b22, 4, 5, 21.0 * m * l * ey);
    put(&mut b22, 4, 6, 21.0 * m * l * ez);
    put(&mut b22, 5, 5, 4.0 * m * l * l);
    put(&mut b22, 6, 6, 4.0 * m * l * l);
    sym6(&mut b22);
    PrintedBlocks {
        b11: b11 * c,
        b12: b12 * c,
        b22: b22 * c,
    }
}

/// Eq. (189) with eqs. (190)–(192) as printed, including $`M_{Ls,21} = M_{Ls,12}`$ (eq. 191).
pub fn mass_printed(sec: &BeamSection, l: f64) -> Matrix12 {
    mass_printed_blocks(sec, l).assemble(false)
}

/// Eqs. (193)–(194) as printed: $`X_{Gs} = T_{GsLs}\,X_{Ls}`$, a one-sided product, with
/// $`T_{GsLs} = T^\top`$ the map from local to global DOFs
/// ($`u_{Gs} = T^\top u_{Ls}`$, see [`transformation`]).
pub fn to_global_printed(frame: &Frame, local: &Matrix12) -> Matrix12 {
    transformation(frame).transpose() * local
}
