//! The closed-form quasi-static flutter derivatives of the quasi-steady force (thesis
//! eqs 109–117), from the Gw coefficient jet at the mean wind ([`super::linear::c_gw_jet`]).
//!
//! They are the derivatives that eqs 104–108 extract from the closed forms of
//! [`super::linear`] ($`A_{\Delta,Gw}`$, $`A_{\dot\Delta,Gw}`$), written out entry by entry, with
//! $`P_i^*`$, $`H_i^*`$, $`A_i^*`$ for $`i = 2, 4, 6`$ set to 0 as the thesis states. costa3d prints
//! them at its own coefficients ([`crate::formulation::costa3d::flutter::derivatives_closed_form`],
//! audited against AD by `flutter.P1_eq109` … `flutter.A5_eq117`); the cosine rule at its mapped ones.

use crate::coefficients::Jet;
use crate::formulation::scanlan::FlutterDerivatives;

/// Eqs (109)–(117) from given Gw coefficients $`C`$ and derivatives $`C'^\beta`$, $`C'^\theta`$:
///
/// ```math
/// \begin{aligned}
/// kP_1^* ={}& C_{Xu}(-\cos^2\beta\cos^2\theta - 1) + C_{Yv}(2\cos^2\theta-1)\sin\beta\cos\beta/\cos\theta \\
/// &+ C_{Zw}(1-\sin^2\theta\cos^2\beta)\tan\theta + C'^\beta_{Xu}\sin\beta\cos\beta - C'^\beta_{Yv}\sin^2\beta/\cos\theta \\
/// &- C'^\beta_{Zw}\sin\beta\cos\beta\tan\theta + C'^\theta_{Xu}\sin\theta\cos^2\beta\cos\theta \\
/// &- C'^\theta_{Yv}\sin\beta\sin\theta\cos\beta - C'^\theta_{Zw}\sin^2\theta\cos^2\beta
/// \end{aligned}
/// ```
/// (109),
///
/// ```math
/// \begin{aligned}
/// k^2P_3^* ={}& C_{Yv}\sin\beta\cos\beta\tan\theta - C_{Zw}\sin^2\beta/\cos\theta - C'^\beta_{Xu}\sin\beta\sin\theta\cos\beta \\
/// &+ C'^\beta_{Yv}\sin^2\beta\tan\theta + C'^\beta_{Zw}\sin\beta\sin\theta\cos\beta\tan\theta \\
/// &- C'^\theta_{Xu}\cos^2\beta\cos\theta + C'^\theta_{Yv}\sin\beta\cos\beta + C'^\theta_{Zw}\sin\theta\cos^2\beta
/// \end{aligned}
/// ```
/// (110),
///
/// ```math
/// \begin{aligned}
/// kP_5^* ={}& -C_{Xu}\sin\theta\cos\beta\cos\theta + 2C_{Yv}\sin\beta\sin\theta + C_{Zw}(\sin^2\theta+1)\cos\beta \\
/// &- C'^\theta_{Xu}\cos\beta\cos^2\theta + C'^\theta_{Yv}\sin\beta\cos\theta + C'^\theta_{Zw}\sin\theta\cos\beta\cos\theta
/// \end{aligned}
/// ```
/// (111),
///
/// $`kH_1^* = C_{Xu}(\cos^2\theta-2) - C_{Zw}\sin\theta\cos\theta - C'^\theta_{Xu}\sin\theta\cos\theta - C'^\theta_{Zw}\cos^2\theta`$ (112),
///
/// ```math
/// k^2H_3^* = -C_{Yv}\sin\beta - C'^\beta_{Xu}\sin\beta\sin\theta\tan\theta - C'^\beta_{Zw}\sin\beta\sin\theta - C'^\theta_{Xu}\sin\theta\cos\beta - C'^\theta_{Zw}\cos\beta\cos\theta
/// ```
/// (113),
///
/// ```math
/// \begin{aligned}
/// kH_5^* ={}& -C_{Xu}\sin\theta\cos\beta\cos\theta + C_{Zw}(\sin^2\theta-2)\cos\beta + C'^\beta_{Xu}\sin\beta\tan\theta \\
/// &+ C'^\beta_{Zw}\sin\beta + C'^\theta_{Xu}\sin^2\theta\cos\beta + C'^\theta_{Zw}\sin\theta\cos\beta\cos\theta
/// \end{aligned}
/// ```
/// (114),
///
/// ```math
/// \begin{aligned}
/// kA_1^* ={}& C_{rXu}\sin\beta\sin\theta\cos\theta + 2C_{rYv}\sin\theta\cos\beta + C_{rZw}(\cos^2\theta-2)\sin\beta \\
/// &+ C'^\theta_{rXu}\sin\beta\cos^2\theta + C'^\theta_{rYv}\cos\beta\cos\theta \\
/// &- C'^\theta_{rZw}\sin\beta\sin\theta\cos\theta
/// \end{aligned}
/// ```
/// (115),
///
/// ```math
/// \begin{aligned}
/// k^2A_3^* ={}& -C_{rYv}\sin^2\beta\tan\theta - C_{rZw}\sin\beta\cos\beta/\cos\theta + C'^\beta_{rXu}\sin^2\beta\sin\theta \\
/// &+ C'^\beta_{rYv}\sin\beta\cos\beta\tan\theta - C'^\beta_{rZw}\sin^2\beta\sin\theta\tan\theta \\
/// &+ C'^\theta_{rXu}\sin\beta\cos\beta\cos\theta + C'^\theta_{rYv}\cos^2\beta - C'^\theta_{rZw}\sin\beta\sin\theta\cos\beta
/// \end{aligned}
/// ```
/// (116),
///
/// ```math
/// \begin{aligned}
/// kA_5^* ={}& C_{rXu}\sin\beta\cos\beta\cos^2\theta + C_{rYv}(\sin^2\beta/\cos\theta + 2\cos^2\beta\cos\theta) \\
/// &+ C_{rZw}\sin\beta\sin^2\theta\cos\beta\tan\theta - C'^\beta_{rXu}\sin^2\beta \\
/// &- C'^\beta_{rYv}\sin\beta\cos\beta/\cos\theta + C'^\beta_{rZw}\sin^2\beta\tan\theta \\
/// &- C'^\theta_{rXu}\sin\beta\sin\theta\cos\beta\cos\theta - C'^\theta_{rYv}\sin\theta\cos^2\beta \\
/// &+ C'^\theta_{rZw}\sin\beta\sin^2\theta\cos\beta
/// \end{aligned}
/// ```
/// (117).
pub fn closed_form_from_jet(beta: f64, theta: f64, j: &Jet) -> FlutterDerivatives {
    let (sb, cb) = beta.sin_cos();
    let (st, ct) = theta.sin_cos();
    let tt = st / ct;
    let (cxu, cyv, czw, crxu, cryv, crzw) = (j.c[0], j.c[1], j.c[2], j.c[3], j.c[4], j.c[5]);
    let (bxu, byv, bzw, brxu, bryv, brzw) = (
        j.d_beta[0],
        j.d_beta[1],
        j.d_beta[2],
        j.d_beta[3],
        j.d_beta[4],
        j.d_beta[5],
    );
    let (txu, tyv, tzw, trxu, tryv, trzw) = (
        j.d_theta[0],
        j.d_theta[1],
        j.d_theta[2],
        j.d_theta[3],
        j.d_theta[4],
        j.d_theta[5],
    );
    let (sb2, cb2, st2, ct2) = (sb * sb, cb * cb, st * st, ct * ct);
    let p1 = cxu * (-cb2 * ct2 - 1.0)
        + cyv * (2.0 * ct2 - 1.0) * sb * cb / ct
        + czw * (1.0 - st2 * cb2) * tt
        + bxu * sb * cb
        - byv * sb2 / ct
        - bzw * sb * cb * tt
        + txu * st * cb2 * ct
        - tyv * sb * st * cb
        - tzw * st2 * cb2;
    let p3 = cyv * sb * cb * tt - czw * sb2 / ct - bxu * sb * st * cb
        + byv * sb2 * tt
        + bzw * sb * st * cb * tt
        - txu * cb2 * ct
        + tyv * sb * cb
        + tzw * st * cb2;
    let p5 = -cxu * st * cb * ct + 2.0 * cyv * sb * st + czw * (st2 + 1.0) * cb - txu * cb * ct2
        + tyv * sb * ct
        + tzw * st * cb * ct;
    let h1 = cxu * (ct2 - 2.0) - czw * st * ct - txu * st * ct - tzw * ct2;
    let h3 = -cyv * sb - bxu * sb * st * tt - bzw * sb * st - txu * st * cb - tzw * cb * ct;
    let h5 = -cxu * st * cb * ct
        + czw * (st2 - 2.0) * cb
        + bxu * sb * tt
        + bzw * sb
        + txu * st2 * cb
        + tzw * st * cb * ct;
    let a1 = crxu * sb * st * ct
        + 2.0 * cryv * st * cb
        + crzw * (ct2 - 2.0) * sb
        + trxu * sb * ct2
        + tryv * cb * ct
        - trzw * sb * st * ct;
    let a3 = -cryv * sb2 * tt - crzw * sb * cb / ct + brxu * sb2 * st + bryv * sb * cb * tt
        - brzw * sb2 * st * tt
        + trxu * sb * cb * ct
        + tryv * cb2
        - trzw * sb * st * cb;
    let a5 = crxu * sb * cb * ct2 + cryv * (sb2 / ct + 2.0 * cb2 * ct) + crzw * sb * st2 * cb * tt
        - brxu * sb2
        - bryv * sb * cb / ct
        + brzw * sb2 * tt
        - trxu * sb * st * cb * ct
        - tryv * st * cb2
        + trzw * sb * st2 * cb;
    FlutterDerivatives([
        p1, 0.0, p3, 0.0, p5, 0.0, h1, 0.0, h3, 0.0, h5, 0.0, a1, 0.0, a3, 0.0, a5, 0.0,
    ])
}
