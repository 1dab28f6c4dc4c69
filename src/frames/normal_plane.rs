//! The projection of the wind onto an element's normal (yz) plane: the inclination
//! θ_yz and the speed U_yz of the 2D approach (Costa 2023, eqs 118–123, 205, 210), and
//! the side the wind comes from, $`S = \operatorname{sgn}\cos\beta`$.
//!
//! With the wind $`U_{Ls} = U[-\cos\theta\sin\beta,\ \cos\theta\cos\beta,\ \sin\theta]^T`$
//! (eqs 56–59 read backwards), the part in the yz plane is $`(U_y, U_z)`$, so
//! $`U_{yz} = U\sqrt{1 - \sin^2\beta\cos^2\theta}`$ and $`\sin\theta_{yz} = U_z/U_{yz}`$.
//! Used by the wind-tunnel fits (eqs 204–205, 211) and by the 2D formulations; it sits
//! here, below both.
//!
//! **The normal-wind system Lnw** (eqs 124–130). For a wind $`U_{Ls}`$ with a non-zero yz
//! part, $`D = (U_y\,y + U_z\,z)/U_{yz}`$, $`A = -S\,x`$ and $`L = D\times A`$, with
//! $`S = \operatorname{sgn}U_y`$ (eq. 127: the sign of $`\cos\beta`$, since $`\cos\theta > 0`$). Its
//! transformation matrix is eq. (128), $`T_{LsLnw} = (R_Y(\theta_{yz})R_Z(-S\pi/2))^T`$, multiplied
//! out in [`t_ls_lnw`]; the instantaneous and relative systems (eqs 125–126, 129–130) are the
//! same functions of the instantaneous and relative winds. At β = 0° and 180° Lnw is the
//! global wind system Gw of the element (the normal-wind theory's Lnw, Ch. 2).

use crate::error::{Error, Result};
use crate::frames::{r_y, r_z, t_ls_gw};
use crate::scalar::{atan2, c, Real};
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::FRAC_PI_2;

/// $`S = \operatorname{sgn}(\cos\beta)`$: +1 when the wind comes from the side the element's
/// $`+y`$ axis points away from (|β| < 90°), −1 from the other side, 0 exactly along the
/// element (|β| = 90°).
pub fn side(beta: f64) -> f64 {
    let cb = beta.cos();
    if cb > 0.0 {
        1.0
    } else if cb < 0.0 {
        -1.0
    } else {
        0.0
    }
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

/// $`|x|`$ on any scalar: $`x\,\operatorname{sgn}(x)`$ with the sign of the real part (+1 at 0,
/// where $`x|x|`$ and $`x^2`$, the only uses here, have derivative 0 anyway).
pub fn abs<D: Real>(x: D) -> D {
    if x.re() < 0.0 {
        -x
    } else {
        x
    }
}

/// The normal-plane projection of a wind vector (eqs 118–123, 127).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection<D> {
    /// $`U_{yz} = \sqrt{U_y^2 + U_z^2}`$ (eqs 118, 120, 122).
    pub u_yz: D,
    /// $`\theta_{yz} = \operatorname{atan2}(U_z, |U_y|)`$, the angle of attack in the normal plane:
    /// eqs 119, 121, 123's $`\arcsin(U_z/U_{yz})`$ in the form that is well conditioned near
    /// $`|\theta_{yz}| = 90°`$.
    pub theta_yz: D,
    /// $`S = \operatorname{sgn}U_y`$ (eq. 127; +1 or −1; a wind with $`U_y = 0`$ exactly has
    /// no side and is an error of [`project`]).
    pub side: f64,
}

/// Eqs (118)–(123), (127): the projection of a wind $`U_{Ls}`$ (mean, instantaneous or
/// relative, in the element's own, possibly rotated, system) onto its yz plane. An error
/// when the yz part vanishes or $`U_y = 0`$ (the wind along the element, or a vertical
/// projected wind: no side S).
pub fn project<D: Real>(u_ls: &Vector3<D>) -> Result<Projection<D>> {
    let (uy, uz) = (u_ls[1], u_ls[2]);
    if !(uy.re().is_finite() && uz.re().is_finite()) {
        return Err(Error::NonFinite {
            name: "wind vector",
            value: uy.re() + uz.re(),
        });
    }
    if uy.re() == 0.0 {
        return Err(Error::Invalid(
            "the normal-plane projection has U_y = 0 (a wind along the element or a vertical \
             projected wind): the side S = sgn(cos β) of eq. 127 is undefined"
                .into(),
        ));
    }
    let side = if uy.re() > 0.0 { 1.0 } else { -1.0 };
    Ok(Projection {
        u_yz: (uy * uy + uz * uz).sqrt(),
        theta_yz: atan2(uz, abs(uy)),
        side,
    })
}

/// Eq. (119) as printed, on a wind vector: $`\theta_{yz} = \arcsin(U_z/U_{yz})`$.
pub fn theta_yz_arcsin<D: Real>(u_ls: &Vector3<D>) -> D {
    let (uy, uz) = (u_ls[1], u_ls[2]);
    (uz / (uy * uy + uz * uz).sqrt()).asin()
}

/// Eq. (128): $`T_{LsLnw} = \left(R_Y(\theta_{yz})\,R_Z(-S\pi/2)\right)^T = R_Z(S\pi/2)\,R_Y(-\theta_{yz})`$
/// (eqs 129–130 with the instantaneous and relative angles and sides), as the product of
/// the elemental rotations.
pub fn t_ls_lnw_product<D: Real>(theta_yz: D, side: f64) -> Matrix3<D> {
    (r_y(theta_yz) * r_z(c::<D>(-side * FRAC_PI_2))).transpose()
}

/// Eq. (128) multiplied out: the columns are the Lnw axes in Ls,
/// ```math
/// \begin{gathered}
/// T_{LsLnw} = \begin{bmatrix}0 & -S & 0\\ S\cos\theta_{yz} & 0 & -S\sin\theta_{yz}\\
/// \sin\theta_{yz} & 0 & \cos\theta_{yz}\end{bmatrix},\\
/// D = (0, S\cos\theta_{yz}, \sin\theta_{yz}),\ A = (-S, 0, 0),\ L = (0, -S\sin\theta_{yz}, \cos\theta_{yz}).
/// \end{gathered}
/// ```
pub fn t_ls_lnw<D: Real>(theta_yz: D, side: f64) -> Matrix3<D> {
    let (st, ct) = (theta_yz.sin(), theta_yz.cos());
    let z = c::<D>(0.0);
    Matrix3::new(z, c::<D>(-side), z, ct * side, z, -st * side, st, z, ct)
}

/// The mean normal-plane angle, speed ratio and side of a mean wind (β, θ):
/// $`(\theta_{yz}, U_{yz}/U, S)`$ by eqs (205), (210) in their well-conditioned forms
/// ([`theta_yz`], [`u_yz_ratio`]) and eq. (127). An error at cos β = 0, where S is undefined.
pub fn mean_projection(beta: f64, theta: f64) -> Result<(f64, f64, f64)> {
    let s = side(beta);
    if s == 0.0 {
        return Err(Error::Invalid(format!(
            "β = {:.6}°: the mean wind is normal to the element's y axis (cos β = 0) and has no \
             side S = sgn(cos β) (eq. 127)",
            beta.to_degrees()
        )));
    }
    Ok((theta_yz(beta, theta), u_yz_ratio(beta, theta), s))
}

/// $`T_{LnwGw} = T_{LsLnw}^T\,T_{LsGw}`$ (eq. 131) as the product, for a mean wind with cos β ≠ 0.
pub fn t_lnw_gw_product(beta: f64, theta: f64) -> Result<Matrix3<f64>> {
    let (ty, _, s) = mean_projection(beta, theta)?;
    Ok(t_ls_lnw(ty, s).transpose() * t_ls_gw(beta, theta))
}

/// Eq. (131) in closed form, with $`q = 1 - \sin^2\beta\cos^2\theta = U_{yz}^2/U^2`$:
/// ```math
/// T_{LnwGw} = \begin{bmatrix}
/// \sqrt q & -\cos\theta\cos\beta\sin\beta/\sqrt q & \sin\theta\cos\theta\sin^2\beta/\sqrt q\\
/// S\cos\theta\sin\beta & |\cos\beta| & -S\sin\theta\sin\beta\\
/// 0 & S\sin\theta\sin\beta/\sqrt q & |\cos\beta|/\sqrt q\end{bmatrix}
/// ```
/// (so $`a_D`$ is the gust along the projected wind, and $`a_L`$ has no u: L ⊥ U).
pub fn t_lnw_gw(beta: f64, theta: f64) -> Result<Matrix3<f64>> {
    let (_, r, s) = mean_projection(beta, theta)?;
    let (sb, cb) = beta.sin_cos();
    let (st, ct) = theta.sin_cos();
    Ok(Matrix3::new(
        r,
        -ct * cb * sb / r,
        st * ct * sb * sb / r,
        s * ct * sb,
        cb.abs(),
        -s * st * sb,
        0.0,
        s * st * sb / r,
        cb.abs() / r,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn side_of_the_wind() {
        assert_eq!(side(0.3), 1.0);
        assert_eq!(side(2.0), -1.0);
        assert_eq!(side(-2.0), -1.0);
        assert!(theta_yz_printed(std::f64::consts::FRAC_PI_2, 0.0).is_none());
        assert!((u_yz_ratio::<f64>(0.0, 0.3) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn lnw_is_gw_at_0_and_180_and_the_closed_form_is_the_product() {
        for (b, t) in [
            (0.0, 0.3),
            (std::f64::consts::PI, -0.2),
            (0.7, 0.4),
            (2.2, -0.5),
        ] {
            let cf = t_lnw_gw(b, t).unwrap();
            let pr = t_lnw_gw_product(b, t).unwrap();
            assert!((cf - pr).norm() < 1e-14, "{b} {t}");
            let (ty, _, s) = mean_projection(b, t).unwrap();
            assert!((t_ls_lnw(ty, s) - t_ls_lnw_product(ty, s)).norm() < 1e-15);
            if b == 0.0 || b == std::f64::consts::PI {
                assert!((cf - Matrix3::identity()).norm() < 1e-14);
            }
        }
        // cos(FRAC_PI_2) = 6.1e-17 > 0 in floating point: a side (S = +1) and a finite matrix.
        assert!(t_lnw_gw(FRAC_PI_2, 0.1)
            .unwrap()
            .iter()
            .all(|x| x.is_finite()));
    }
}
