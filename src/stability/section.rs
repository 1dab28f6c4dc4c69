//! The classic quasi-steady heave–torsion section (the 2-DOF validation of issue 15) and
//! the Routh–Hurwitz conditions of a quartic.
//!
//! Heave h (up) and torsion α (nose up) of a section of width B per unit length, in a
//! normal wind U. Quasi-steady with the thesis' eq. 103 (no rotation-rate terms), the
//! effective angle of attack is $`\alpha - \dot h/U`$, and
//! ```math
//! L = \tfrac12\rho U^2B\bigl[C_L'(\alpha - \dot h/U) - C_D\dot h/U\bigr], \qquad
//! M = \tfrac12\rho U^2B^2\,C_M'(\alpha - \dot h/U),
//! ```
//! with $`C_M`$ normalised by $`\tfrac12\rho U^2B^2`$ about the elastic axis and $`C_M'`$ per
//! radian. Moved to the left of $`m\ddot h + c_h\dot h + k_hh = L`$,
//! $`I\ddot\alpha + c_\alpha\dot\alpha + k_\alpha\alpha = M`$:
//! ```math
//! \hat K = \begin{bmatrix}0 & -\tfrac12\rho BC_L'\\ 0 & -\tfrac12\rho B^2C_M'\end{bmatrix}, \qquad
//! \hat C = \begin{bmatrix}\tfrac12\rho B(C_L' + C_D) & 0\\ \tfrac12\rho B^2C_M' & 0\end{bmatrix}.
//! ```
//! $`\det\tilde K(U) = k_h\bigl(k_\alpha - \tfrac12\rho U^2B^2C_M'\bigr)`$ vanishes at the closed-form
//! divergence speed $`U_{div} = \sqrt{2k_\alpha/(\rho B^2C_M')}`$ ([`Section2::divergence_closed_form`]).
//!
//! The characteristic polynomial $`\det(\lambda^2M + \lambda C + K) = a_4\lambda^4 + a_3\lambda^3 + a_2\lambda^2 + a_1\lambda + a_0`$
//! of any 2 × 2 problem ([`quartic`]) is stable (all roots in Re λ < 0) iff every
//! $`a_i > 0`$ and the Hurwitz determinants $`H_2 = a_3a_2 - a_4a_1`$ and
//! $`H_3 = a_3a_2a_1 - a_4a_1^2 - a_3^2a_0`$ are positive ([`hurwitz`]): $`H_3 = 0`$ is the flutter
//! boundary (a pair of roots on the imaginary axis, $`\omega^2 = a_1/a_3`$), $`a_0 = 0`$ the
//! divergence boundary.

use super::qs::QsProblem;
use crate::error::{Error, Result};
use faer::{c64, Mat};

/// A heave–torsion section (per unit length).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Section2 {
    /// Mass m (kg/m).
    pub mass: f64,
    /// Polar mass moment I (kg·m²/m).
    pub inertia: f64,
    /// Heave frequency (Hz).
    pub f_h: f64,
    /// Torsion frequency (Hz).
    pub f_alpha: f64,
    /// Heave damping ratio.
    pub zeta_h: f64,
    /// Torsion damping ratio.
    pub zeta_alpha: f64,
    /// Air density ρ (kg/m³).
    pub rho: f64,
    /// Width B (m).
    pub b: f64,
    /// $`C_L'`$ (1/rad).
    pub cl_slope: f64,
    /// $`C_M'`$ (1/rad, normalised by ½ρU²B²).
    pub cm_slope: f64,
    /// $`C_D`$.
    pub cd: f64,
}

impl Section2 {
    /// Heave and torsion stiffness $`k = m\omega^2`$.
    pub fn stiffness(&self) -> (f64, f64) {
        let t = std::f64::consts::TAU;
        (
            self.mass * (t * self.f_h).powi(2),
            self.inertia * (t * self.f_alpha).powi(2),
        )
    }

    /// The quasi-steady problem (module doc).
    pub fn qs_problem(&self) -> Result<QsProblem> {
        let t = std::f64::consts::TAU;
        let (kh, ka) = self.stiffness();
        let q = 0.5 * self.rho * self.b;
        let m = Mat::from_fn(2, 2, |i, j| match (i, j) {
            (0, 0) => self.mass,
            (1, 1) => self.inertia,
            _ => 0.0,
        });
        let c0 = Mat::from_fn(2, 2, |i, j| match (i, j) {
            (0, 0) => 2.0 * self.zeta_h * self.mass * t * self.f_h,
            (1, 1) => 2.0 * self.zeta_alpha * self.inertia * t * self.f_alpha,
            _ => 0.0,
        });
        let k0 = Mat::from_fn(2, 2, |i, j| match (i, j) {
            (0, 0) => kh,
            (1, 1) => ka,
            _ => 0.0,
        });
        let k_hat = Mat::from_fn(2, 2, |i, j| match (i, j) {
            (0, 1) => -q * self.cl_slope,
            (1, 1) => -q * self.b * self.cm_slope,
            _ => 0.0,
        });
        let c_hat = Mat::from_fn(2, 2, |i, j| match (i, j) {
            (0, 0) => q * (self.cl_slope + self.cd),
            (1, 0) => q * self.b * self.cm_slope,
            _ => 0.0,
        });
        QsProblem::new(m, c0, k0, c_hat, k_hat)
    }

    /// $`U_{div} = \sqrt{2k_\alpha/(\rho B^2C_M')}`$ (m/s); `None` when $`C_M' \le 0`$.
    pub fn divergence_closed_form(&self) -> Option<f64> {
        let (_, ka) = self.stiffness();
        (self.cm_slope > 0.0)
            .then(|| (2.0 * ka / (self.rho * self.b * self.b * self.cm_slope)).sqrt())
    }
}

/// $`[a_4, a_3, a_2, a_1, a_0]`$ of $`\det(\lambda^2M + \lambda C(u) + K(u))`$ for a 2 × 2 problem,
/// expanded by hand.
pub fn quartic(qs: &QsProblem, u: f64) -> Result<[f64; 5]> {
    if qs.n() != 2 {
        return Err(Error::Invalid(format!(
            "the quartic needs a 2-mode problem, not {}",
            qs.n()
        )));
    }
    let mm = qs.at(u);
    let (m, c, k) = (&mm.m, &mm.c, &mm.k);
    // entries of λ²M + λC + K as polynomials [λ², λ, 1]
    let e = |i: usize, j: usize| [m[(i, j)], c[(i, j)], k[(i, j)]];
    let mul = |a: [f64; 3], b: [f64; 3]| {
        [
            a[0] * b[0],
            a[0] * b[1] + a[1] * b[0],
            a[0] * b[2] + a[1] * b[1] + a[2] * b[0],
            a[1] * b[2] + a[2] * b[1],
            a[2] * b[2],
        ]
    };
    let p = mul(e(0, 0), e(1, 1));
    let q = mul(e(0, 1), e(1, 0));
    Ok(std::array::from_fn(|i| p[i] - q[i]))
}

/// Routh–Hurwitz of a quartic $`[a_4, a_3, a_2, a_1, a_0]`$ with $`a_4 > 0`$:
/// $`(a_0, H_3)`$ and whether all conditions hold.
pub fn hurwitz(a: &[f64; 5]) -> (f64, f64, bool) {
    let [a4, a3, a2, a1, a0] = *a;
    let h2 = a3 * a2 - a4 * a1;
    let h3 = a3 * a2 * a1 - a4 * a1 * a1 - a3 * a3 * a0;
    let stable = a4 > 0.0 && a3 > 0.0 && a2 > 0.0 && a1 > 0.0 && a0 > 0.0 && h2 > 0.0 && h3 > 0.0;
    (a0, h3, stable)
}

/// The four roots of a quartic by the Durand–Kerner (Weierstrass) iteration.
pub fn quartic_roots(a: &[f64; 5]) -> Result<[c64; 4]> {
    if a[0] == 0.0 {
        return Err(Error::Invalid(
            "the quartic's leading coefficient is 0".into(),
        ));
    }
    let p: Vec<f64> = a.iter().map(|x| x / a[0]).collect();
    let eval = |z: c64| ((((z + p[1]) * z + p[2]) * z + p[3]) * z) + p[4];
    let r = 1.0 + p[1..].iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let seed = c64::new(0.4, 0.9);
    let mut z: [c64; 4] = std::array::from_fn(|k| seed.powu(k as u32) * r);
    for _ in 0..2000 {
        let mut moved = 0.0f64;
        for i in 0..4 {
            let mut den = c64::new(1.0, 0.0);
            for j in 0..4 {
                if j != i {
                    den *= z[i] - z[j];
                }
            }
            if den.norm() == 0.0 {
                den = c64::new(1e-300, 0.0);
            }
            let dz = eval(z[i]) / den;
            z[i] -= dz;
            moved = moved.max(dz.norm() / z[i].norm().max(1e-300));
        }
        if moved < 1e-15 {
            return Ok(z);
        }
    }
    Err(Error::Invalid(
        "the Durand–Kerner iteration did not converge".into(),
    ))
}

/// The lowest U in (0, `u_max`] at which the quartic of `qs` stops being Hurwitz-stable,
/// by a scan of `steps` steps and bisection, with which condition failed: `true` when
/// $`a_0 \le 0`$ (divergence) at the bracket's upper end, `false` otherwise (flutter).
pub fn hurwitz_critical(qs: &QsProblem, u_max: f64, steps: usize) -> Result<Option<(f64, bool)>> {
    let stable = |u: f64| -> Result<bool> { Ok(hurwitz(&quartic(qs, u)?).2) };
    let mut ua = 0.0;
    for s in 1..=steps.max(1) {
        let ub = u_max * s as f64 / steps.max(1) as f64;
        if !stable(ub)? {
            let (mut lo, mut hi) = (ua, ub);
            while hi - lo > 1e-10 * hi {
                let mid = 0.5 * (lo + hi);
                if stable(mid)? {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let a0 = quartic(qs, hi)?[4];
            return Ok(Some((hi, a0 <= 0.0)));
        }
        ua = ub;
    }
    Ok(None)
}
