//! Value and first derivatives at rest of a map of the motion, for the audit checks that
//! compare a printed linear form (a function of the turbulence $`a`$, displacements
//! $`\Delta`$ and velocities $`\dot\Delta`$) with the exact non-linear quantity it linearises.
//!
//! One scalar type, [`D6`] (a dual number with 6 derivative slots), serves three passes:
//! seeded on $`a`$ (3 slots), on $`\Delta`$ (6) and on $`\dot\Delta`$ (6), so a check writes its
//! map once. Both sides of a comparison are flattened the same way, so
//! [`crate::check::rel_err`] of the two lists compares value and all 15 derivative columns.

use super::Motion;
use crate::error::Result;
use nalgebra::{Const, SVector, Vector3, Vector6, U1};
use num_dual::DualSVec64;

/// The dual number of the three passes.
pub type D6 = DualSVec64<6>;

fn seeded(pass: usize) -> Motion<D6> {
    let (lo, n) = match pass {
        0 => (0, 3),
        1 => (3, 6),
        _ => (9, 6),
    };
    Motion::from_inputs(|i| {
        if (lo..lo + n).contains(&i) {
            D6::from_re(0.0).derivative(i - lo)
        } else {
            D6::from_re(0.0)
        }
    })
}

/// The value of `f` at rest and its derivatives with respect to the 15 stacked inputs
/// $`[a;\ \Delta;\ \dot\Delta]`$, flattened row by row as `[value, ∂/∂a (3), ∂/∂Δ (6), ∂/∂Δ̇ (6)]`.
pub fn value_and_jacobians<const M: usize>(
    f: impl Fn(&Motion<D6>) -> Result<SVector<D6, M>>,
) -> Result<Vec<f64>> {
    let passes = [f(&seeded(0))?, f(&seeded(1))?, f(&seeded(2))?];
    let mut out = Vec::with_capacity(16 * M);
    for r in 0..M {
        out.push(passes[0][r].re);
        for (pass, n) in passes.iter().zip([3usize, 6, 6]) {
            let e = pass[r].eps.unwrap_generic(Const::<6>, U1);
            out.extend((0..n).map(|k| e[k]));
        }
    }
    Ok(out)
}

/// [`value_and_jacobians`] of a scalar map.
pub fn scalar(f: impl Fn(&Motion<D6>) -> Result<D6>) -> Result<Vec<f64>> {
    value_and_jacobians::<1>(|m| Ok(SVector::<D6, 1>::new(f(m)?)))
}

/// [`value_and_jacobians`] of a 3×3 matrix map, flattened row-major.
pub fn matrix3(f: impl Fn(&Motion<D6>) -> Result<nalgebra::Matrix3<D6>>) -> Result<Vec<f64>> {
    value_and_jacobians::<9>(|m| {
        let t = f(m)?;
        Ok(SVector::<D6, 9>::from_fn(|k, _| t[(k / 3, k % 3)]))
    })
}

/// The value and the three Jacobians at rest of a force map (6-vector), by
/// [`value_and_jacobians`]: $`(f_0, \partial f/\partial a, \partial f/\partial\Delta, \partial f/\partial\dot\Delta)`$.
pub fn linearise(
    f: impl Fn(&Motion<D6>) -> Result<nalgebra::Vector6<D6>>,
) -> Result<super::Linearisation> {
    let v = value_and_jacobians::<6>(f)?;
    let mut lin = super::Linearisation {
        f0: nalgebra::Vector6::zeros(),
        a_b: nalgebra::Matrix6x3::zeros(),
        a_delta: nalgebra::Matrix6::zeros(),
        a_deltadot: nalgebra::Matrix6::zeros(),
    };
    for r in 0..6 {
        let row = &v[16 * r..16 * (r + 1)];
        lin.f0[r] = row[0];
        for k in 0..3 {
            lin.a_b[(r, k)] = row[1 + k];
        }
        for k in 0..6 {
            lin.a_delta[(r, k)] = row[4 + k];
            lin.a_deltadot[(r, k)] = row[10 + k];
        }
    }
    Ok(lin)
}

/// A finite motion for the finite-amplitude checks: 10 % relative turbulence and
/// velocity, 0.05 rad of rotation and 1 m of translation, along the sample's direction,
/// times `eps`.
pub fn finite_motion(s: &crate::check::Sample, eps: f64) -> Motion<f64> {
    let d = s.direction;
    let u = s.wind.u();
    let e = Vector3::new(d[1], d[2], d[0]);
    Motion {
        a: d * (0.1 * u * eps),
        delta: Vector6::new(d[2], d[0], d[1], 0.05 * e[0], 0.05 * e[1], 0.05 * e[2]) * eps,
        delta_dot: Vector6::new(e[0], e[1], e[2], d[0], d[1], d[2]) * (0.1 * u * eps),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_flattening_puts_each_input_in_its_column() {
        let v = value_and_jacobians::<2>(|m| {
            Ok(SVector::<D6, 2>::new(
                m.a[1] * 2.0 + m.delta[4] * 3.0,
                m.delta_dot[5] - D6::from_re(-1.0),
            ))
        })
        .unwrap();
        assert_eq!(v.len(), 32);
        assert_eq!(v[0], 0.0);
        assert_eq!(v[2], 2.0); // ∂/∂v
        assert_eq!(v[1 + 3 + 4], 3.0); // ∂/∂Δ_rYv
        assert_eq!(v[16], 1.0); // value of the second row
        assert_eq!(v[16 + 1 + 3 + 6 + 5], 1.0); // ∂/∂Δ̇_rZw
    }
}
