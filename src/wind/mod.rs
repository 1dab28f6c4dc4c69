//! The wind field of the Bjørnafjord case study (thesis Section 4.3, eqs 197–201, Table 12;
//! eq 218 for the directions).
//!
//! * [`WindParams`] — Table 12: the mean speed at the girder, the turbulence intensities,
//!   the N400 spectral parameters $`A_i`$, $`L_{i,Xu}`$ and the decay coefficients $`K_{i,j}`$,
//!   each settable;
//! * [`WindParams::spectrum`] — the single-point spectrum of eq 200;
//! * [`WindParams::decay_distances`] and [`coherence`] — the co-spectrum of eqs 201a–b;
//! * [`girder_speed`] — the mean-wind profile of eqs 197–199, to carry a speed given at
//!   another height to the girder;
//! * [`cardinal_to_beta_g`], [`t_gs_gw`] — the cardinal direction convention of the thesis
//!   (the direction the wind comes **from**, clockwise from North) and the global wind axes;
//! * [`parse_directions`] — direction lists and half-open ranges `A:B:S`.
//!
//! The wind is homogeneous along the girder and the same for every direction (seed
//! 4284–4287). Derivation: `derivations/response.md` §§ 1–2.

use crate::error::{finite, Error, Result};
use crate::frames::{t_gw_gs, wrap_beta_deg};
use nalgebra::{Matrix3, Vector3};

/// The three turbulence components, in order.
pub const COMPONENTS: [&str; 3] = ["u", "v", "w"];

/// Table 12 and eqs 200–201: the homogeneous wind of the case study.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindParams {
    /// Mean wind speed at the girder, U (m/s).
    pub u: f64,
    /// Height of the girder, Z (m) (14.5 m; informative: the wind is homogeneous).
    pub z: f64,
    /// Turbulence intensities $`I_u, I_v, I_w`$ ($`\sigma_i = I_iU`$).
    pub intensity: [f64; 3],
    /// Spectral shape parameters $`A_u, A_v, A_w`$ of eq 200.
    pub a: [f64; 3],
    /// Integral length scales $`L_{i,Xu}`$ (m) of eq 200.
    pub length: [f64; 3],
    /// Decay coefficients $`K_{i,j}`$ of eq 201a: row i = u, v, w; column j = Xu, Yv, Zw.
    pub decay: [[f64; 3]; 3],
}

/// Table 12 (seed 4370–4379).
pub const TABLE12: WindParams = WindParams {
    u: 33.4,
    z: 14.5,
    intensity: [0.137, 0.115, 0.082],
    a: [6.8, 9.4, 9.4],
    length: [111.8, 27.9, 9.3],
    decay: [[3.0, 10.0, 10.0], [6.0, 6.5, 6.5], [3.0, 6.5, 3.0]],
};

impl Default for WindParams {
    fn default() -> Self {
        TABLE12
    }
}

impl WindParams {
    /// Refuse a non-finite or non-positive parameter (a zero intensity is allowed: that
    /// component is then absent).
    pub fn validate(&self) -> Result<()> {
        finite("U", self.u)?;
        if self.u <= 0.0 {
            return Err(Error::NonPositiveSpeed(self.u));
        }
        for (name, v) in [
            ("I_u", self.intensity[0]),
            ("I_v", self.intensity[1]),
            ("I_w", self.intensity[2]),
        ] {
            finite(name, v)?;
            if v < 0.0 {
                return Err(Error::Invalid(format!(
                    "turbulence intensity {name} = {v} must be >= 0"
                )));
            }
        }
        for (name, v) in [
            ("A_u", self.a[0]),
            ("A_v", self.a[1]),
            ("A_w", self.a[2]),
            ("L_u", self.length[0]),
            ("L_v", self.length[1]),
            ("L_w", self.length[2]),
        ] {
            finite(name, v)?;
            if v <= 0.0 {
                return Err(Error::NonPositive { name, value: v });
            }
        }
        for row in &self.decay {
            for &k in row {
                finite("K_ij", k)?;
                if k < 0.0 {
                    return Err(Error::Invalid(format!(
                        "decay coefficient K = {k} must be >= 0"
                    )));
                }
            }
        }
        Ok(())
    }

    /// $`\sigma_c = I_c\,U`$ (m/s).
    pub fn sigma(&self, c: usize) -> f64 {
        self.intensity[c] * self.u
    }

    /// Eq. (200): the single-sided auto-spectrum of component c per hertz,
    /// ```math
    /// S_c(f) = \frac{\sigma_c^2\,A_cL_c/U}{\left(1 + 1.5A_c\,fL_c/U\right)^{5/3}},
    /// \qquad \int_0^\infty S_c\,df = \sigma_c^2 ,
    /// ```
    /// i.e. $`fS_c/\sigma_c^2 = A_c\hat f_c/(1 + 1.5A_c\hat f_c)^{5/3}`$ with $`\hat f_c = fL_c/U`$.
    pub fn spectrum(&self, c: usize, f: f64) -> f64 {
        let s2 = self.sigma(c).powi(2);
        let al = self.a[c] * self.length[c] / self.u;
        s2 * al / (1.0 + 1.5 * al * f).powf(5.0 / 3.0)
    }

    /// Eq. (201a), the frequency-free part of the exponent: for each component c the
    /// matrix $`D_c(n,m) = \sqrt{\sum_j (K_{c,j}\Delta_j(n,m))^2}`$ over the points `xi`
    /// (coordinates in Gw), so that the coherence is $`\exp(-fD_c/U)`$. Row-major
    /// $`N\times N`$.
    pub fn decay_distances(&self, xi: &[Vector3<f64>]) -> [Vec<f64>; 3] {
        let n = xi.len();
        std::array::from_fn(|c| {
            let k = self.decay[c];
            let mut d = vec![0.0; n * n];
            for i in 0..n {
                for j in 0..i {
                    let dx = xi[i] - xi[j];
                    let v = ((k[0] * dx.x).powi(2) + (k[1] * dx.y).powi(2) + (k[2] * dx.z).powi(2))
                        .sqrt();
                    d[i * n + j] = v;
                    d[j * n + i] = v;
                }
            }
            d
        })
    }
}

/// Eqs. (201a)–(201b): the normalised co-spectrum of components `c1`, `c2` at frequency f
/// (Hz) between two points separated by `delta` (Gw components):
/// $`\exp\left(-\frac fU\sqrt{\sum_j(K_{c,j}\Delta_j)^2}\right)`$ for c1 = c2 = c, and 0 otherwise.
pub fn coherence(w: &WindParams, c1: usize, c2: usize, f: f64, delta: &Vector3<f64>) -> f64 {
    if c1 != c2 {
        return 0.0;
    }
    let k = w.decay[c1];
    let d = ((k[0] * delta.x).powi(2) + (k[1] * delta.y).powi(2) + (k[2] * delta.z).powi(2)).sqrt();
    (-f * d / w.u).exp()
}

/// Roughness length $`z_0`$ (m) of eq 198 (terrain category I).
pub const Z0: f64 = 0.01;
/// Minimum height $`z_{min}`$ (m) of eq 198.
pub const Z_MIN: f64 = 1.0;
/// Upper limit of the logarithmic profile of eq 198 (m).
pub const Z_MAX: f64 = 200.0;

/// Eqs. (197)–(199): $`U(z) = k_r\ln(\max(z, z_{min})/z_0)\,c_0U_bc_{prob}`$ with the printed
/// constants ($`c_0 = 1`$, $`U_b = 26`$ m/s, $`k_r = 0.17`$, $`z_0 = 0.01`$ m, $`z_{min} = 1`$ m,
/// K = 0.2, n = 0.5) and the return period `rp` (years).
pub fn profile_speed(z: f64, rp: f64) -> Result<f64> {
    finite("z", z)?;
    finite("RP", rp)?;
    if z <= 0.0 || z > Z_MAX {
        return Err(Error::Invalid(format!(
            "height z = {z} m must be in ]0, {Z_MAX}] m (eq. 198)"
        )));
    }
    if rp <= 1.0 {
        return Err(Error::Invalid(format!(
            "return period {rp} years must exceed 1"
        )));
    }
    let p = 1.0 - (-1.0 / rp).exp();
    let (k, n) = (0.2, 0.5);
    let c_prob = ((1.0 - k * (-(1.0 - p).ln()).ln()) / (1.0 - k * (-(0.98f64).ln()).ln())).powf(n);
    let cr = 0.17 * (z.max(Z_MIN) / Z0).ln();
    Ok(cr * 26.0 * c_prob)
}

/// Eqs. (197)–(199) as a ratio: the mean speed at the girder height `z_girder` for a speed
/// `u` given at height `z`,
/// $`U(z_g) = U_z\,\ln(z_g/z_0)/\ln(\max(z, z_{min})/z_0)`$ (the factors $`k_r`$, $`c_0`$, $`U_b`$,
/// $`c_{prob}`$ cancel). Heights above 200 m are refused (outside eq. 198).
pub fn girder_speed(u: f64, z: f64, z_girder: f64) -> Result<f64> {
    finite("U", u)?;
    if u <= 0.0 {
        return Err(Error::NonPositiveSpeed(u));
    }
    let a = profile_speed(z_girder, 100.0)?;
    let b = profile_speed(z, 100.0)?;
    Ok(u * a / b)
}

/// Eq. (218) inverted: the global yaw $`\beta_G = \operatorname{wrap}(100° - \beta_{Cardinal})`$ (deg, in
/// ]−180°, 180°]) of a wind **from** the cardinal direction `deg` (clockwise from North).
/// A direction outside [0°, 360°) is an error.
pub fn cardinal_to_beta_g(deg: f64) -> Result<f64> {
    finite("direction", deg)?;
    if !(0.0..360.0).contains(&deg) {
        return Err(Error::Invalid(format!(
            "direction {deg}° is outside [0°, 360°) (cardinal: the direction the wind comes from, clockwise from North)"
        )));
    }
    Ok(wrap_beta_deg(100.0 - deg))
}

/// Eq. (218): the cardinal direction (deg, [0°, 360°)) of a global yaw β_G (deg).
pub fn beta_g_to_cardinal(beta_g_deg: f64) -> f64 {
    (100.0 - beta_g_deg).rem_euclid(360.0)
}

/// $`T_{GsGw} = R_Z(\beta_G + \pi/2)\,R_Y(-\theta_G)`$ (eq. 49 transposed): columns are
/// $`X_u`$, $`Y_v`$, $`Z_w`$ in Gs. Angles in radians.
pub fn t_gs_gw(beta_g: f64, theta_g: f64) -> Matrix3<f64> {
    t_gw_gs(beta_g, theta_g).transpose()
}

/// Parse directions (deg): one value `280`, a list `280,340`, or the half-open range
/// `A:B:S` = $`\{A + kS : A + kS < B\}`$ (`0:360:10` gives 36 directions;
/// [`parse_values`]). Every direction must lie in [0°, 360°); S > 0, A < B ≤ 360.
pub fn parse_directions(spec: &str) -> Result<Vec<f64>> {
    let bad = |why: &str| Error::Invalid(format!("directions \"{spec}\": {why}"));
    if let Some((_, b)) = range_bounds(spec) {
        if b > 360.0 {
            return Err(bad("the end B must be <= 360 (directions lie in [0, 360))"));
        }
    }
    let out = parse_values(spec, "directions")?;
    for &d in &out {
        if !(0.0..360.0).contains(&d) {
            return Err(bad(&format!("{d}° is outside [0°, 360°)")));
        }
    }
    Ok(out)
}

fn range_bounds(spec: &str) -> Option<(f64, f64)> {
    let parts: Vec<&str> = spec.trim().split(':').collect();
    if parts.len() != 3 {
        return None;
    }
    Some((parts[0].trim().parse().ok()?, parts[1].trim().parse().ok()?))
}

/// Parse a list of values, the rule of every range option (`--directions`, `matrices
/// --beta/--theta`): one value `280`, a list `280,340`, or the half-open range `A:B:S` =
/// $`\{A + kS : A + kS < B\}`$ (S > 0, A < B; at most 10⁶ values). `what` names the option
/// in an error.
pub fn parse_values(spec: &str, what: &str) -> Result<Vec<f64>> {
    let bad = |why: &str| Error::Invalid(format!("{what} \"{spec}\": {why}"));
    let num = |s: &str| -> Result<f64> {
        let v: f64 = s
            .trim()
            .parse()
            .map_err(|_| bad(&format!("\"{s}\" is not a number")))?;
        if !v.is_finite() {
            return Err(bad(&format!("{v} is not a finite number")));
        }
        Ok(v)
    };
    let spec_t = spec.trim();
    if spec_t.is_empty() {
        return Err(bad("empty"));
    }
    if !spec_t.contains(':') {
        return spec_t.split(',').map(num).collect();
    }
    let parts: Vec<&str> = spec_t.split(':').collect();
    if parts.len() != 3 {
        return Err(bad("a range is A:B:S (start, end excluded, step)"));
    }
    let (a, b, s) = (num(parts[0])?, num(parts[1])?, num(parts[2])?);
    if s <= 0.0 {
        return Err(bad("the step S must be positive"));
    }
    if a >= b {
        return Err(bad(
            "the start A must be below the end B (the range is [A, B))",
        ));
    }
    let mut v = Vec::new();
    let mut k = 0u64;
    loop {
        let d = a + k as f64 * s;
        if d >= b - 1e-9 * s {
            break;
        }
        v.push(d);
        k += 1;
        if k > 1_000_000 {
            return Err(bad("more than 10^6 values"));
        }
    }
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spectrum_integrates_to_the_variance() {
        // substitution x = ln f, trapezoid over 1e-8 .. 1e6 Hz, against the closed-form
        // integral over the same band, sigma^2 [(1 + 1.5 A L f/U)^(-2/3)] from hi to lo;
        // the tails beyond it (upper ~ (1.5 A L f_hi/U)^(-2/3), 4e-5 sigma^2 for w) are
        // checked in closed form apart
        let w = TABLE12;
        for c in 0..3 {
            let (flo, fhi, n) = (1e-8f64, 1e6f64, 400_000);
            let (lo, hi) = (flo.ln(), fhi.ln());
            let h = (hi - lo) / n as f64;
            let mut s = 0.0;
            for i in 0..=n {
                let f = (lo + i as f64 * h).exp();
                let wgt = if i == 0 || i == n { 0.5 } else { 1.0 };
                s += wgt * w.spectrum(c, f) * f * h;
            }
            let s2 = w.sigma(c).powi(2);
            let al = w.a[c] * w.length[c] / w.u;
            let cdf = |f: f64| 1.0 - (1.0 + 1.5 * al * f).powf(-2.0 / 3.0);
            let band = s2 * (cdf(fhi) - cdf(flo));
            let rel_band = s / band - 1.0;
            assert!(rel_band.abs() < 1e-8, "component {c}: band {rel_band}");
            // band + tails = sigma^2 (the closed form's own claim, eq 200)
            let tails = s2 * (cdf(flo) + (1.0 - cdf(fhi)));
            let rel = (s + tails) / s2 - 1.0;
            assert!(rel.abs() < 1e-8, "component {c}: {rel}");
        }
    }
}
