//! Theodorsen's circulation function and the flutter derivatives of a flat plate
//! (the frequency-dependent validation of issue 15; `derivations/stability.md` § 6).
//!
//! **Theodorsen's function.** With the reduced frequency $`k = b\omega/U`$ on the half chord
//! $`b = B/2`$ (so $`k = K/2`$ for $`K = B\omega/U`$) and the Hankel functions
//! $`H^{(2)}_n = J_n - iY_n`$,
//! ```math
//! C(k) = F(k) + iG(k) = \frac{H^{(2)}_1(k)}{H^{(2)}_1(k) + iH^{(2)}_0(k)} ,
//! ```
//! $`C(0) = 1`$, $`C(\infty) = \tfrac12`$. The Bessel functions are evaluated from their integral
//! representations (no tables, no rational fits): for integer $`n`$,
//! ```math
//! J_n(x) = \frac1{2\pi}\int_0^{2\pi}\cos(n\tau - x\sin\tau)\,d\tau ,
//! ```
//! a periodic integrand, so the trapezoidal rule converges geometrically; and
//! ```math
//! Y_n(x) = \frac1\pi\int_0^\pi\sin(x\sin\tau - n\tau)\,d\tau
//!        - \frac1\pi\int_0^\infty\bigl(e^{nt} + (-1)^ne^{-nt}\bigr)e^{-x\sinh t}\,dt ,
//! ```
//! by composite Simpson rules ([`bessel_j`], [`bessel_y`]).
//!
//! **Flat-plate derivatives.** Pitch about mid-chord, heave $`h`$ **up**, lift $`L`$ up,
//! rotation $`\alpha`$ and moment $`M`$ nose (windward edge) up — the project's `scanlan`
//! convention ([`crate::formulation::scanlan::Convention::Scanlan`]) at $`\beta = 0`$. The
//! circulatory lift acts at the quarter chord with the angle of attack of the
//! three-quarter-chord point, $`\alpha - \dot h/U + \tfrac B4\dot\alpha/U`$, times $`C(k)`$; the
//! non-circulatory (apparent-mass) terms about mid-chord are
//! $`L_{nc} = \pi\rho b^2(U\dot\alpha - \ddot h)`$,
//! $`M_{nc} = -\pi\rho b^2\bigl(\tfrac{Ub}{2}\dot\alpha + \tfrac{b^2}{8}\ddot\alpha\bigr)`$. Written in
//! Scanlan's form
//! $`L = \tfrac12\rho U^2B\bigl[KH_1^*\tfrac{\dot h}{U} + KH_2^*\tfrac{B\dot\alpha}{U} + K^2H_3^*\alpha + K^2H_4^*\tfrac hB\bigr]`$
//! (and $`M`$ with $`B^2`$ and $`A_i^*`$) for harmonic motion, $`K = B\omega/U`$:
//! ```math
//! \begin{aligned}
//! H_1^* &= -\frac{2\pi F}{K}, & H_2^* &= \frac{\pi}{2K}\Bigl(1 + F + \frac{4G}{K}\Bigr), &
//! H_3^* &= \frac{\pi}{K^2}\Bigl(2F - \frac{GK}{2}\Bigr), & H_4^* &= \frac\pi2\Bigl(1 + \frac{4G}{K}\Bigr),\\
//! A_1^* &= -\frac{\pi F}{2K}, & A_2^* &= -\frac{\pi}{8K}\Bigl(1 - F - \frac{4G}{K}\Bigr), &
//! A_3^* &= \frac{\pi}{4K^2}\Bigl(2F - \frac{GK}{2} + \frac{K^2}{16}\Bigr), & A_4^* &= \frac{\pi G}{2K},
//! \end{aligned}
//! ```
//! and the lateral derivatives ($`P_i^*`$, $`H_5^*, H_6^*, A_5^*, A_6^*`$) are zero. Textbooks that
//! take $`h`$ and $`L`$ positive **down** print $`H_2^*, H_3^*, A_1^*, A_4^*`$ with the opposite sign.
//! As $`K\to0`$ ($`F\to1, G\to0`$), $`KH_1^*\to-2\pi`$, $`K^2H_3^*\to2\pi`$, $`KA_1^*\to-\pi/2`$,
//! $`K^2A_3^*\to\pi/2`$: the quasi-steady flat plate ($`C_L' = 2\pi`$, $`C_M' = \pi/2`$ about
//! mid-chord, $`C_D = 0`$) of [`super::section::Section2`]; `tests/stability_fd.rs` checks it.

use std::f64::consts::PI;

/// $`J_n(x)`$ for integer $`n \ge 0`$ (module doc; 128-point trapezoid over a period, accurate to
/// ~1e-14 for $`0 \le x \le 40`$).
pub fn bessel_j(n: u32, x: f64) -> f64 {
    let m = 128;
    let h = 2.0 * PI / m as f64;
    let nf = n as f64;
    (0..m)
        .map(|i| {
            let t = i as f64 * h;
            (nf * t - x * t.sin()).cos()
        })
        .sum::<f64>()
        / m as f64
}

fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, m: usize) -> f64 {
    let m = m + m % 2;
    let h = (b - a) / m as f64;
    let mut s = f(a) + f(b);
    for i in 1..m {
        let w = if i % 2 == 1 { 4.0 } else { 2.0 };
        s += w * f(a + i as f64 * h);
    }
    s * h / 3.0
}

/// $`Y_n(x)`$ for integer $`n \ge 0`$ and $`x > 0`$ (module doc).
pub fn bessel_y(n: u32, x: f64) -> f64 {
    let nf = n as f64;
    let first = simpson(|t| (x * t.sin() - nf * t).sin(), 0.0, PI, 4000) / PI;
    // e^{-x sinh t} < e^{-50} beyond sinh t = 50/x
    let t_end = (50.0 / x).asinh() + 1.0;
    let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
    let second = simpson(
        |t| ((nf * t).exp() + sign * (-nf * t).exp()) * (-x * t.sinh()).exp(),
        0.0,
        t_end,
        8000,
    ) / PI;
    first - second
}

/// Theodorsen's $`C(k) = F + iG`$ at $`k = b\omega/U`$ (half chord), as $`(F, G)`$; $`(1, 0)`$ at
/// $`k = 0`$.
pub fn theodorsen(k: f64) -> (f64, f64) {
    if k <= 0.0 {
        return (1.0, 0.0);
    }
    let (j0, j1, y0, y1) = (
        bessel_j(0, k),
        bessel_j(1, k),
        bessel_y(0, k),
        bessel_y(1, k),
    );
    // C = H1 / (H1 + i H0), H_n = J_n - i Y_n; H1 + i H0 = (J1 + Y0) + i (J0 - Y1)
    let (nr, ni) = (j1, -y1);
    let (dr, di) = (j1 + y0, j0 - y1);
    let d = dr * dr + di * di;
    ((nr * dr + ni * di) / d, (ni * dr - nr * di) / d)
}

/// The flat plate's 18 flutter derivatives $`X_i^*`$ (unscaled, [`crate::formulation::scanlan::NAMES`]
/// order) at $`K = B\omega/U`$ in the project's `scanlan` convention (module doc). `K` must be
/// positive.
pub fn flat_plate(kk: f64) -> [f64; 18] {
    let (f, g) = theodorsen(0.5 * kk);
    let mut x = [0.0; 18];
    let k2 = kk * kk;
    x[6] = -2.0 * PI * f / kk; // H1
    x[7] = PI / (2.0 * kk) * (1.0 + f + 4.0 * g / kk); // H2
    x[8] = PI / k2 * (2.0 * f - 0.5 * g * kk); // H3
    x[9] = 0.5 * PI * (1.0 + 4.0 * g / kk); // H4
    x[12] = -PI * f / (2.0 * kk); // A1
    x[13] = -PI / (8.0 * kk) * (1.0 - f - 4.0 * g / kk); // A2
    x[14] = PI / (4.0 * k2) * (2.0 * f - 0.5 * g * kk + k2 / 16.0); // A3
    x[15] = PI * g / (2.0 * kk); // A4
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bessel_values() {
        // Abramowitz & Stegun Table 9.1
        assert!((bessel_j(0, 1.0) - 0.765_197_686_557_966_6).abs() < 1e-13);
        assert!((bessel_j(1, 1.0) - 0.440_050_585_744_933_5).abs() < 1e-13);
        assert!((bessel_y(0, 1.0) - 0.088_256_964_215_676_96).abs() < 1e-9);
        assert!((bessel_y(1, 1.0) + 0.781_212_821_300_288_7).abs() < 1e-9);
        assert!((bessel_y(0, 0.1) + 1.534_238_651_350_367).abs() < 1e-8);
    }
}
