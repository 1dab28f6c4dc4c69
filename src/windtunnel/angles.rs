//! The rig's angles: eqs (202)–(205) and (210) (Costa 2023, Sec. 5.4 and 5.5.1).
//!
//! The section model is first yawed to β_{rx=0} (θ = 0), then rotated by rx about its own
//! x axis. With β = atan2(−U_x, U_y) and θ = arcsin(U_z/U) in the girder's Ls system
//! (eqs 56–58) this gives eqs (202)–(204); θ_yz and U_yz are the inclination and the speed
//! of the wind's projection onto the girder's yz plane (eqs 205 and 210).

use crate::scalar::{atan2, c, Real};

/// Eqs (202)–(203): (β, θ) (rad) from the rig's β_{rx=0} and rx (rad), valid for
/// β_{rx=0}, rx ∈ ]−90°, 90°[:
/// $`\beta = \arctan\frac{\tan\beta_{rx=0}}{\cos rx}`$, $`\theta = -\arcsin(\cos\beta_{rx=0}\sin rx)`$.
pub fn beta_theta_from_rig(beta_rx0: f64, rx: f64) -> (f64, f64) {
    let beta = (beta_rx0.tan() / rx.cos()).atan();
    let theta = -(beta_rx0.cos() * rx.sin()).asin();
    (beta, theta)
}

/// Eq. (204): $`\theta_{yz} = -rx`$ for the rig.
pub fn theta_yz_rig(rx: f64) -> f64 {
    -rx
}

/// Eq. (205) as printed: $`\theta_{yz} = \arcsin\frac{\sin\theta}{\sqrt{1-\sin^2\beta\cos^2\theta}}`$.
/// Undefined (`None`) at β = ±90°, θ = 0, where the projection onto the yz plane vanishes.
pub fn theta_yz_printed(beta: f64, theta: f64) -> Option<f64> {
    let (sb, ct) = (beta.sin(), theta.cos());
    let q = 1.0 - sb * sb * ct * ct;
    if q <= 0.0 {
        return None;
    }
    Some((theta.sin() / q.sqrt()).clamp(-1.0, 1.0).asin())
}

/// Eq. (205) in the equivalent, better-conditioned form used by the 2D model,
/// $`\theta_{yz} = \operatorname{atan2}(\sin\theta, \cos\theta\,|\cos\beta|)`$ (the same angle:
/// $`\sin\theta_{yz} = U_z/\sqrt{U_y^2+U_z^2}`$ with $`U_y = U\cos\theta\cos\beta`$,
/// $`U_z = U\sin\theta`$, and θ_yz ∈ [−90°, 90°] as eq. 205's arcsin). Generic over the
/// scalar; the caller keeps away from β = ±90°, θ = 0.
pub fn theta_yz<D: Real>(beta: D, theta: D) -> D {
    let cb = beta.cos();
    let cb = if cb.re() < 0.0 { -cb } else { cb };
    atan2(theta.sin(), theta.cos() * cb)
}

/// Eq. (210) squared: $`U_{yz}^2/U^2 = 1-\sin^2\beta\cos^2\theta`$, computed as
/// $`\cos^2\theta\cos^2\beta + \sin^2\theta`$ (the same number, without the cancellation
/// near β = ±90°, θ = 0).
pub fn u_yz_sq_ratio<D: Real>(beta: D, theta: D) -> D {
    let (cb, ct, st) = (beta.cos(), theta.cos(), theta.sin());
    ct * ct * cb * cb + st * st
}

/// Eq. (210) as printed: $`U_{yz}/U = \sqrt{1-\sin^2\beta\cos^2\theta}`$.
pub fn u_yz_ratio_printed(beta: f64, theta: f64) -> f64 {
    let (sb, ct) = (beta.sin(), theta.cos());
    (1.0 - sb * sb * ct * ct).max(0.0).sqrt()
}

/// Eq. (210): $`U_{yz}/U`$, generic.
pub fn u_yz_ratio<D: Real>(beta: D, theta: D) -> D {
    u_yz_sq_ratio(beta, theta).sqrt()
}

/// Degrees to radians on any scalar.
pub fn rad<D: Real>(deg: f64) -> D {
    c::<D>(deg.to_radians())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq205_equals_eq204_on_the_rig_and_the_atan_form() {
        for b0 in [0.0_f64, 9.9, 19.9, 29.9, 39.9, 49.9, 80.0] {
            for rx in [-3.0_f64, -1.5, 0.0, 1.5, 3.0, 40.0] {
                let (b, t) = beta_theta_from_rig(b0.to_radians(), rx.to_radians());
                let p = theta_yz_printed(b, t).unwrap();
                assert!((p - theta_yz_rig(rx.to_radians())).abs() < 1e-14);
                assert!((theta_yz::<f64>(b, t) - p).abs() < 1e-14);
                let q = u_yz_ratio_printed(b, t);
                assert!((u_yz_ratio::<f64>(b, t) - q).abs() < 1e-14);
            }
        }
        assert!(theta_yz_printed(std::f64::consts::FRAC_PI_2, 0.0).is_none());
    }
}
