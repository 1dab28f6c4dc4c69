//! Generic scalars: one code path for `f64` and for forward-mode dual numbers.
//!
//! Every equation in skewwind is written once, generic over [`Real`], so the same
//! function gives a value on `f64` and a value plus exact first derivatives on
//! [`num_dual::DualSVec64`]. This module also holds the few numerical helpers that
//! num-dual's own functions get wrong at the points this theory needs
//! ([`atan2`]) and a small Jacobian driver ([`jacobian`]).

use nalgebra::{Const, SMatrix, SVector, U1};
use num_dual::{DualNum, DualSVec64};

/// A scalar the theory can be evaluated on: `f64` or a num-dual number over `f64`.
pub trait Real: DualNum<Primitive = f64> + Copy + nalgebra::Scalar {}
impl<T: DualNum<Primitive = f64> + Copy + nalgebra::Scalar> Real for T {}

/// A constant lifted into the scalar type.
#[inline]
pub fn c<D: Real>(x: f64) -> D {
    D::from(x)
}

/// Two-argument arctangent with exact derivatives everywhere except the origin.
///
/// num-dual's `atan2` differentiates through `atan(y/x)`, which is NaN when `x` is
/// exactly zero (in skewwind: β = ±90°). Here the point is first rotated by its own
/// angle $`a_0 = \operatorname{atan2}(y_0, x_0)`$, so that
/// ```math
/// \operatorname{atan2}(y, x) = a_0 + \arctan\frac{y'}{x'},\qquad
/// \begin{bmatrix} x' \\ y' \end{bmatrix} =
/// \begin{bmatrix} \cos a_0 & \sin a_0 \\ -\sin a_0 & \cos a_0 \end{bmatrix}
/// \begin{bmatrix} x \\ y \end{bmatrix},
/// ```
/// where $`x' = r > 0`$ at the real point: smooth, and exact to every derivative order.
#[inline]
pub fn atan2<D: Real>(y: D, x: D) -> D {
    let a0 = y.re().atan2(x.re());
    let (s, co) = a0.sin_cos();
    let xr = x * co + y * s;
    let yr = y * co - x * s;
    // atan(yr/xr) has real part 0 (up to rounding): keep a0 as the value.
    let corr = (yr / xr).atan();
    corr - c::<D>(corr.re()) + c::<D>(a0)
}

/// Value and Jacobian of `f: R^N → R^M` by forward-mode dual numbers.
///
/// Only the `N` seeded columns are carried, so keep `N` to the variables that can have
/// a non-zero derivative (num-dual slows sharply from `N ≥ 12`).
pub fn jacobian<const N: usize, const M: usize, E>(
    f: impl FnOnce(SVector<DualSVec64<N>, N>) -> Result<SVector<DualSVec64<N>, M>, E>,
    x: &SVector<f64, N>,
) -> Result<(SVector<f64, M>, SMatrix<f64, M, N>), E> {
    let seeded =
        SVector::<DualSVec64<N>, N>::from_fn(|i, _| DualSVec64::from_re(x[i]).derivative(i));
    let y = f(seeded)?;
    let value = y.map(|v| v.re);
    let mut jac = SMatrix::<f64, M, N>::zeros();
    for (r, yr) in y.iter().enumerate() {
        let eps = yr.eps.unwrap_generic(Const::<N>, U1);
        for k in 0..N {
            jac[(r, k)] = eps[k];
        }
    }
    Ok((value, jac))
}

/// The real parts of a vector of scalars.
pub fn re_vec<D: Real, const M: usize>(v: &SVector<D, M>) -> SVector<f64, M> {
    v.map(|x| x.re())
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn safe_atan2_has_finite_derivative_on_the_axes() {
        for &(y, x) in &[
            (1.0, 0.0),
            (-1.0, 0.0),
            (0.0, -1.0),
            (0.0, 1.0),
            (0.3, -0.7),
        ] {
            let (v, j) = jacobian::<2, 1, ()>(
                |p| Ok(SVector::<_, 1>::new(atan2(p[0], p[1]))),
                &SVector::<f64, 2>::new(y, x),
            )
            .unwrap();
            let r2: f64 = x * x + y * y;
            assert_relative_eq!(v[0], f64::atan2(y, x), epsilon = 1e-15);
            assert_relative_eq!(j[(0, 0)], x / r2, epsilon = 1e-15);
            assert_relative_eq!(j[(0, 1)], -y / r2, epsilon = 1e-15);
        }
    }

    #[test]
    fn num_dual_atan2_is_nan_on_the_axis_which_is_why_we_have_our_own() {
        let y = DualSVec64::<1>::from_re(1.0).derivative(0);
        let x = DualSVec64::<1>::from_re(0.0);
        let a = y.atan2(x);
        let d = a.eps.unwrap_generic(Const::<1>, U1)[0];
        assert!(
            !d.is_finite() || d != 0.0,
            "num-dual atan2 derivative at x = 0: {d}"
        );
    }
}
