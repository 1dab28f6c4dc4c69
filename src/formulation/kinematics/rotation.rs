//! The element rotation: from the rotation $`\Delta_{r,Gw}`$ of a displaced element to the
//! transform $`T_{LsLs\approx}`$ between its system at rest and its rotated one (thesis
//! eqs 67–68, and the relation below eq. 97).
//!
//! The thesis chains three elemental rotations (eq. 67),
//! $`T_{Ls\approx Ls} \approx (R_X(\Delta_{rx})R_Y(\Delta_{ry})R_Z(\Delta_{rz}))^T`$, and linearises
//! it to $`I - [\Delta_{r,Ls}]_\times`$ (eq. 68). skewwind's exact forces use the **rotation
//! vector** $`\Delta_{r,Ls} = T_{LsGw}\Delta_{r,Gw}`$: $`T_{LsLs\approx} = \exp([\Delta_{r,Ls}]_\times)`$
//! (Rodrigues), which is independent of any axis order; [`Rotation::Eq67`] selects the
//! thesis' X-Y-Z chain instead. Both equal $`I + [\Delta_{r,Ls}]_\times`$ to first order (audit
//! checks `costa3d_motion.T_LsLs_eq67` and `…_eq68`), which is all the linear theory needs.

use crate::frames::{r_x, r_y, r_z};
use crate::scalar::{c, Real};
use crate::setting::{Motion, Setting};
use nalgebra::{Matrix3, Vector3};

/// How the element rotation $`\Delta_{r}`$ is turned into $`T_{LsLs\approx}`$.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Rotation {
    /// Rotation vector: $`T_{LsLs\approx} = \exp([\Delta_{r,Ls}]_\times)`$ (the default).
    #[default]
    Vector,
    /// The thesis' chain, eq. (67): $`T_{LsLs\approx} = R_X(\Delta_{rx})R_Y(\Delta_{ry})R_Z(\Delta_{rz})`$.
    Eq67,
}

/// $`[r]_\times`$, the cross-product matrix: $`[r]_\times x = r \times x`$.
pub fn skew<D: Real>(r: &Vector3<D>) -> Matrix3<D> {
    let z = c::<D>(0.0);
    Matrix3::new(z, -r[2], r[1], r[2], z, -r[0], -r[1], r[0], z)
}

/// Rodrigues' formula
/// ```math
/// \exp([r]_\times) = I + \frac{\sin\varphi}{\varphi}[r]_\times + \frac{1-\cos\varphi}{\varphi^2}[r]_\times^2
/// ```
/// , $`\varphi = \lVert r\rVert`$, with the Taylor
/// series in $`\varphi^2`$ near 0 so that dual numbers stay exact (no $`\sqrt{\cdot}`$ at 0).
pub fn rotation_vector_matrix<D: Real>(r: &Vector3<D>) -> Matrix3<D> {
    let k = skew(r);
    let phi2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    let (a, b) = if phi2.re() < 1e-8 {
        let p4 = phi2 * phi2;
        (
            c::<D>(1.0) - phi2 / 6.0 + p4 / 120.0,
            c::<D>(0.5) - phi2 / 24.0 + p4 / 720.0,
        )
    } else {
        let phi = phi2.sqrt();
        (phi.sin() / phi, (c::<D>(1.0) - phi.cos()) / phi2)
    };
    Matrix3::identity().map(c::<D>) + k * a + k * k * b
}

/// Eq. (67): $`T_{Ls\approx Ls} = \left(R_X(\Delta_{rx})\,R_Y(\Delta_{ry})\,R_Z(\Delta_{rz})\right)^T`$
/// for $`\Delta_{r,Ls} = [\Delta_{rx}, \Delta_{ry}, \Delta_{rz}]^T`$.
pub fn t_lsd_ls_eq67<D: Real>(r_ls: &Vector3<D>) -> Matrix3<D> {
    (r_x(r_ls[0]) * r_y(r_ls[1]) * r_z(r_ls[2])).transpose()
}

/// Eq. (68), as printed:
/// ```math
/// T_{Ls\approx Ls} \approx \begin{bmatrix}
/// 1 & \Delta_{rz} & -\Delta_{ry}\\ -\Delta_{rz} & 1 & \Delta_{rx}\\ \Delta_{ry} & -\Delta_{rx} & 1
/// \end{bmatrix} = I - [\Delta_{r,Ls}]_\times .
/// ```
pub fn t_lsd_ls_eq68<D: Real>(r_ls: &Vector3<D>) -> Matrix3<D> {
    let o = c::<D>(1.0);
    let (rx, ry, rz) = (r_ls[0], r_ls[1], r_ls[2]);
    Matrix3::new(o, rz, -ry, -rz, o, rx, ry, -rx, o)
}

/// $`T_{Ls\approx Ls}`$ for the element rotation $`\Delta_{r,Ls}`$ by the chosen parametrisation.
pub fn t_lsd_ls<D: Real>(r_ls: &Vector3<D>, rot: Rotation) -> Matrix3<D> {
    match rot {
        Rotation::Vector => rotation_vector_matrix(r_ls).transpose(),
        Rotation::Eq67 => t_lsd_ls_eq67(r_ls),
    }
}

/// $`\Delta_{r,Ls} = T_{LsGw}\,\Delta_{r,Gw}`$ (the relation below eq. 97, inverted).
pub fn rotation_ls<D: Real>(s: &Setting, m: &Motion<D>) -> Vector3<D> {
    s.wind.t_ls_gw().map(c::<D>) * m.rotation_gw()
}
