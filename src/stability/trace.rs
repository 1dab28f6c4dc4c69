//! The independent damping trace: roots of the characteristic determinant, found without
//! the eigensolver or the mode tracker of [`super::track`].
//!
//! ```math
//! D(\lambda, U) = \det\bigl(\lambda^2\tilde M + \lambda\tilde C(U) + \tilde K(U)\bigr) = 0 .
//! ```
//! * [`det`] — $`D`$ by Gaussian elimination with partial pivoting in complex arithmetic
//!   (written here, not faer's);
//! * [`follow_root`] — one root followed over increasing U: at each speed the secant
//!   iteration $`\lambda_{j+1} = \lambda_j - D_j(\lambda_j - \lambda_{j-1})/(D_j - D_{j-1})`$
//!   from a linear extrapolation of the previous two roots (scale-free: D's magnitude
//!   does not matter), giving $`\zeta(U) = -\operatorname{Re}\lambda/|\lambda|`$;
//! * [`divergence_speed`] — the lowest U at which $`\det\tilde K(U)`$ changes sign
//!   (λ = 0 is then a root), by a scan and bisection.

use super::qs::QsProblem;
use crate::error::{Error, Result};
use faer::c64;

/// $`\det(\lambda^2\tilde M + \lambda\tilde C(u) + \tilde K(u))`$.
pub fn det(qs: &QsProblem, u: f64, lambda: c64) -> c64 {
    det_of(&qs.at(u), lambda)
}

/// $`\det(\lambda^2\tilde M + \lambda\tilde C + \tilde K)`$ of given modal matrices.
pub fn det_of(mm: &crate::response::ModalMatrices, lambda: c64) -> c64 {
    let n = mm.n();
    let mut a: Vec<c64> = (0..n * n)
        .map(|r| {
            let (i, j) = (r / n, r % n);
            lambda * lambda * mm.m[(i, j)] + lambda * mm.c[(i, j)] + c64::new(mm.k[(i, j)], 0.0)
        })
        .collect();
    det_in_place(&mut a, n)
}

fn det_in_place(a: &mut [c64], n: usize) -> c64 {
    let mut d = c64::new(1.0, 0.0);
    for col in 0..n {
        let mut p = col;
        for r in col + 1..n {
            if a[r * n + col].norm() > a[p * n + col].norm() {
                p = r;
            }
        }
        if a[p * n + col].norm() == 0.0 {
            return c64::new(0.0, 0.0);
        }
        if p != col {
            for j in 0..n {
                a.swap(p * n + j, col * n + j);
            }
            d = -d;
        }
        let piv = a[col * n + col];
        d *= piv;
        for r in col + 1..n {
            let f = a[r * n + col] / piv;
            if f.norm() == 0.0 {
                continue;
            }
            for j in col..n {
                let v = a[col * n + j];
                a[r * n + j] -= f * v;
            }
        }
    }
    d
}

/// The real determinant $`\det\tilde K(u)`$.
pub fn det_k(qs: &QsProblem, u: f64) -> f64 {
    det(qs, u, c64::new(0.0, 0.0)).re
}

/// A root of $`D(\cdot, u)`$ by the secant iteration from `guess`.
pub fn root_near(qs: &QsProblem, u: f64, guess: c64) -> Result<c64> {
    let mm = qs.at(u);
    let scale = guess.norm().max(1e-8);
    let mut x0 = guess;
    let mut x1 = guess + c64::new(1e-4 * scale, 1e-4 * scale);
    let mut f0 = det_of(&mm, x0);
    let mut f1 = det_of(&mm, x1);
    for _ in 0..200 {
        let df = f1 - f0;
        if df.norm() == 0.0 {
            break;
        }
        let x2 = x1 - f1 * (x1 - x0) / df;
        if !(x2.re.is_finite() && x2.im.is_finite()) {
            break;
        }
        x0 = x1;
        f0 = f1;
        x1 = x2;
        f1 = det_of(&mm, x1);
        if (x1 - x0).norm() <= 1e-11 * x1.norm().max(1e-12) || f1.norm() == 0.0 {
            return Ok(x1);
        }
    }
    Err(Error::Invalid(format!(
        "damping trace: the secant iteration did not converge at U = {u} m/s from λ = {:.6e} {:+.6e}i",
        guess.re, guess.im
    )))
}

/// One root followed over the increasing speeds `us`, from the root nearest `lambda0` at
/// `us[0]`. Returns the root at each speed.
pub fn follow_root(qs: &QsProblem, lambda0: c64, us: &[f64]) -> Result<Vec<c64>> {
    let mut out: Vec<c64> = Vec::with_capacity(us.len());
    for (k, &u) in us.iter().enumerate() {
        let guess = match k {
            0 => lambda0,
            1 => out[0],
            _ => {
                let (a, b) = (out[k - 2], out[k - 1]);
                let (ua, ub) = (us[k - 2], us[k - 1]);
                b + (b - a) * ((u - ub) / (ub - ua))
            }
        };
        out.push(root_near(qs, u, guess)?);
    }
    Ok(out)
}

/// The U (linear interpolation) at which the damping ratio $`-\operatorname{Re}\lambda/|\lambda|`$ of a
/// followed root first becomes ≤ 0, or `None`.
pub fn zero_crossing(us: &[f64], roots: &[c64]) -> Option<f64> {
    let z: Vec<f64> = roots.iter().map(|&l| super::damping_ratio(l)).collect();
    for k in 1..z.len().min(us.len()) {
        if z[k - 1] > 0.0 && z[k] <= 0.0 {
            let t = z[k - 1] / (z[k - 1] - z[k]);
            return Some(us[k - 1] + t * (us[k] - us[k - 1]));
        }
    }
    None
}

/// The lowest U in (0, `u_max`] at which $`\det\tilde K(U)`$ changes sign, scanned in
/// `steps` steps and bisected; `None` when it does not below `u_max`.
pub fn divergence_speed(qs: &QsProblem, u_max: f64, steps: usize) -> Option<f64> {
    let d0 = det_k(qs, 0.0);
    let mut ua = 0.0;
    for s in 1..=steps.max(1) {
        let ub = u_max * s as f64 / steps.max(1) as f64;
        if det_k(qs, ub).signum() != d0.signum() || det_k(qs, ub) == 0.0 {
            let (mut lo, mut hi) = (ua, ub);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if det_k(qs, mid).signum() == d0.signum() && det_k(qs, mid) != 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
                if hi - lo <= 1e-12 * hi {
                    break;
                }
            }
            return Some(hi);
        }
        ua = ub;
    }
    None
}
