//! Quasi-static flutter derivatives in Scanlan's form (thesis eqs 104–117) and the
//! aerodynamic stiffness and damping of an element (eqs 173–174).
//!
//! **Scanlan form** (eqs 104–108). In the element's Ls system,
//! $`A_{Scanlan,\Delta,Ls} = T_{LsGw}\,A_{\Delta,Gw}\,T_{GwLs}`$ and
//! $`A_{Scanlan,\dot\Delta,Ls} = T_{LsGw}\,A_{\dot\Delta,Gw}\,T_{GwLs}`$ (text after eq. 108, with
//! the 6-DOF block transforms of eq. 43), laid out as
//! ```math
//! A_{Scanlan,\Delta,Ls} = \tfrac12\rho U^2k^2\begin{bmatrix}
//! 0&0&0&0&0&0\\ 0&P_4^*&P_6^*&BP_3^*&0&0\\ 0&H_6^*&H_4^*&BH_3^*&0&0\\
//! 0&BA_6^*&BA_4^*&B^2A_3^*&0&0\\ 0&0&0&0&0&0\\ 0&0&0&0&0&0\end{bmatrix},\quad
//! A_{Scanlan,\dot\Delta,Ls} = \tfrac12\rho Uk\begin{bmatrix}
//! 0&0&0&0&0&0\\ 0&BP_1^*&BP_5^*&B^2P_2^*&0&0\\ 0&BH_5^*&BH_1^*&B^2H_2^*&0&0\\
//! 0&B^2A_5^*&B^2A_1^*&B^3A_2^*&0&0\\ 0&0&0&0&0&0\\ 0&0&0&0&0&0\end{bmatrix}
//! ```
//! (eqs 107–108; rows and columns $`x, y, z, r_x, r_y, r_z`$ of Ls), with $`k = B\omega/U`$.
//!
//! **k-free scaling.** A quasi-static derivative is $`1/k`$ or $`1/k^2`$ times a function of
//! (β, θ) and the coefficients (eqs 109–117), so skewwind reports
//! $`k\,X_i^*`$ for $`i \in \{1, 2, 5\}`$ and $`k^2 X_i^*`$ for $`i \in \{3, 4, 6\}`$, $`X \in \{P, H, A\}`$ —
//! equivalently, their values at $`k = 1`$ ([`K_SCALING`]).
//!
//! **Conventions.** [`Convention::Thesis`] is the thesis' own: the Ls components
//! $`y`$ (along the mean wind at β = 0), $`z`$ (up), $`r_x`$ (right-hand about the element axis).
//! [`Convention::Scanlan`] maps them to the classic bridge-aeroelastic signs: drag $`D = f_y`$,
//! lift $`L = f_z`$ (up), moment $`M = -m_{rx}`$, lateral $`p = \Delta_y`$, vertical $`h = \Delta_z`$,
//! rotation $`\alpha = -\Delta_{rx}`$ (windward edge up at β = 0). So a derivative changes sign
//! once for a moment row and once for a rotation column: $`P_2^*, P_3^*, H_2^*, H_3^*`$ and
//! $`A_1^*, A_4^*, A_5^*, A_6^*`$ flip, the rest do not ([`Convention::sign`]).

pub mod checks;

use crate::coefficients::{DynModel, Jet};
use crate::error::{Error, Result};
use crate::formulation::costa3d::c_gw_jet;
use crate::formulation::costa3d::motion::{
    a_delta_gw_jacobian, a_delta_gw_printed, a_deltadot_gw_jacobian, a_deltadot_gw_printed,
};
use crate::formulation::{Section, Setting};
use crate::frames::{block6, MeanWind};
use crate::golden::sig10;
use nalgebra::{Matrix3, Matrix6};

/// The 18 derivatives in report order.
pub const NAMES: [&str; 18] = [
    "P1", "P2", "P3", "P4", "P5", "P6", "H1", "H2", "H3", "H4", "H5", "H6", "A1", "A2", "A3", "A4",
    "A5", "A6",
];

/// What the reported numbers are.
pub const K_SCALING: &str = "k*X for X in {P,H,A}1,2,5 and k^2*X for X in {P,H,A}3,4,6 \
(the quasi-static derivatives at k = 1; k = B*omega/U cancels in the forces)";

/// The power of $`k`$ a derivative is scaled by: 1 for $`i \in \{1,2,5\}`$, 2 for $`i \in \{3,4,6\}`$.
pub fn k_power(index: usize) -> i32 {
    match index % 6 {
        0 | 1 | 4 => 1,
        _ => 2,
    }
}

/// A name with its k-scaling, e.g. `kP1`, `k2P3`.
pub fn scaled_name(index: usize) -> String {
    if k_power(index) == 1 {
        format!("k{}", NAMES[index])
    } else {
        format!("k2{}", NAMES[index])
    }
}

/// Where a derivative sits in eqs (107)–(108): in the Δ̇ matrix (eq 108) or the Δ one
/// (eq 107), its Ls row and column, and the power of B multiplying it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Slot {
    /// In $`A_{Scanlan,\dot\Delta,Ls}`$ (eq 108) when true, $`A_{Scanlan,\Delta,Ls}`$ (eq 107) when false.
    pub rate: bool,
    /// Ls row (1 = y, 2 = z, 3 = rx).
    pub row: usize,
    /// Ls column.
    pub col: usize,
    /// Power of B.
    pub b_power: i32,
}

const Y: usize = 1;
const Z: usize = 2;
const RX: usize = 3;

/// Eqs (107)–(108): the slot of each derivative, in [`NAMES`] order.
pub const LAYOUT: [Slot; 18] = {
    const fn s(rate: bool, row: usize, col: usize, b_power: i32) -> Slot {
        Slot {
            rate,
            row,
            col,
            b_power,
        }
    }
    [
        s(true, Y, Y, 1),    // P1
        s(true, Y, RX, 2),   // P2
        s(false, Y, RX, 1),  // P3
        s(false, Y, Y, 0),   // P4
        s(true, Y, Z, 1),    // P5
        s(false, Y, Z, 0),   // P6
        s(true, Z, Z, 1),    // H1
        s(true, Z, RX, 2),   // H2
        s(false, Z, RX, 1),  // H3
        s(false, Z, Z, 0),   // H4
        s(true, Z, Y, 1),    // H5
        s(false, Z, Y, 0),   // H6
        s(true, RX, Z, 2),   // A1
        s(true, RX, RX, 3),  // A2
        s(false, RX, RX, 2), // A3
        s(false, RX, Z, 1),  // A4
        s(true, RX, Y, 2),   // A5
        s(false, RX, Y, 1),  // A6
    ]
};

/// The 18 quasi-static flutter derivatives in the k-free scaling, [`NAMES`] order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlutterDerivatives(pub [f64; 18]);

impl FlutterDerivatives {
    /// A derivative by name (`"P1"` … `"A6"`).
    pub fn get(&self, name: &str) -> Option<f64> {
        NAMES.iter().position(|n| *n == name).map(|i| self.0[i])
    }
    /// In another sign convention (from the thesis').
    pub fn in_convention(&self, conv: Convention) -> Self {
        Self(std::array::from_fn(|i| conv.sign(i) * self.0[i]))
    }
    /// Euclidean norm of the 18 numbers.
    pub fn norm(&self) -> f64 {
        self.0.iter().map(|x| x * x).sum::<f64>().sqrt()
    }
}

/// Sign convention of the reported derivatives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Convention {
    /// The thesis' Ls components (eqs 107–117).
    #[default]
    Thesis,
    /// Classic Scanlan: $`D = f_y`$, $`L = f_z`$, $`M = -m_{rx}`$, $`p = \Delta_y`$, $`h = \Delta_z`$, $`\alpha = -\Delta_{rx}`$.
    Scanlan,
}

impl Convention {
    /// The factor from the thesis' value to this convention's, for derivative `index`:
    /// $`(-1)^{[\text{row} = r_x] + [\text{column} = r_x]}`$ for Scanlan.
    pub fn sign(&self, index: usize) -> f64 {
        match self {
            Convention::Thesis => 1.0,
            Convention::Scanlan => {
                let sl = LAYOUT[index];
                let flips = (sl.row == RX) as i32 + (sl.col == RX) as i32;
                if flips % 2 == 0 {
                    1.0
                } else {
                    -1.0
                }
            }
        }
    }
    /// Lower-case name.
    pub fn label(&self) -> &'static str {
        match self {
            Convention::Thesis => "thesis",
            Convention::Scanlan => "scanlan",
        }
    }
}

/// Text after eq. (108): $`A_{Ls} = T_{LsGw}\,A_{Gw}\,T_{GwLs}`$ with 6-DOF blocks (eq. 43).
pub fn to_ls(a_gw: &Matrix6<f64>, wind: &MeanWind) -> Matrix6<f64> {
    let t = block6(&wind.t_ls_gw());
    t * a_gw * t.transpose()
}

/// Eqs (107)–(108) read backwards: the k-free derivatives from
/// $`A_{Scanlan,\Delta,Ls}`$ and $`A_{Scanlan,\dot\Delta,Ls}`$,
/// $`k^2X^* = A_{\Delta}[r,c] / (\tfrac12\rho U^2 B^n)`$ and $`kX^* = A_{\dot\Delta}[r,c] / (\tfrac12\rho U B^n)`$.
pub fn extract(
    a_delta_ls: &Matrix6<f64>,
    a_deltadot_ls: &Matrix6<f64>,
    section: Section,
    u: f64,
) -> FlutterDerivatives {
    let half_rho = 0.5 * section.rho();
    FlutterDerivatives(std::array::from_fn(|i| {
        let sl = LAYOUT[i];
        let bn = section.b().powi(sl.b_power);
        if sl.rate {
            a_deltadot_ls[(sl.row, sl.col)] / (half_rho * u * bn)
        } else {
            a_delta_ls[(sl.row, sl.col)] / (half_rho * u * u * bn)
        }
    }))
}

/// Eqs (107)–(108): $`A_{Scanlan,\Delta,Ls}`$ and $`A_{Scanlan,\dot\Delta,Ls}`$ built from the
/// derivatives $`X^* = (\text{k-free value})/k^{n}`$ at reduced frequency `k`. The result does
/// not depend on `k` (the quasi-static $`k`$ cancels).
pub fn scanlan_matrices(
    d: &FlutterDerivatives,
    k: f64,
    section: Section,
    u: f64,
) -> Result<(Matrix6<f64>, Matrix6<f64>)> {
    if !(k.is_finite() && k > 0.0) {
        return Err(Error::Invalid(format!(
            "reduced frequency k = {k} must be positive"
        )));
    }
    let (mut ad, mut add) = (Matrix6::zeros(), Matrix6::zeros());
    let half_rho = 0.5 * section.rho();
    for (i, sl) in LAYOUT.iter().enumerate() {
        let x_star = d.0[i] / k.powi(k_power(i));
        let bn = section.b().powi(sl.b_power);
        if sl.rate {
            add[(sl.row, sl.col)] = half_rho * u * k * bn * x_star;
        } else {
            ad[(sl.row, sl.col)] = half_rho * u * u * k * k * bn * x_star;
        }
    }
    Ok((ad, add))
}

/// The derivatives from the AD Jacobians of the non-linear motion-dependent force
/// ([`a_delta_gw_jacobian`], [`a_deltadot_gw_jacobian`]), thesis convention.
pub fn derivatives_jacobian(s: &Setting) -> Result<FlutterDerivatives> {
    let ad = to_ls(&a_delta_gw_jacobian(s)?, &s.wind);
    let add = to_ls(&a_deltadot_gw_jacobian(s)?, &s.wind);
    Ok(extract(&ad, &add, s.section, s.wind.u()))
}

/// The derivatives extracted from the printed $`A_{\Delta,Gw}`$, $`A_{\dot\Delta,Gw}`$ (eqs 101–103).
pub fn derivatives_from_printed_matrices(s: &Setting) -> Result<FlutterDerivatives> {
    let ad = to_ls(&a_delta_gw_printed(s)?, &s.wind);
    let add = to_ls(&a_deltadot_gw_printed(s)?, &s.wind);
    Ok(extract(&ad, &add, s.section, s.wind.u()))
}

/// Eqs (109)–(117) as printed (k-free, thesis convention), with $`P_i^*`$, $`H_i^*`$, $`A_i^*`$ for
/// $`i = 2, 4, 6`$ set to 0 as the thesis states; $`C_{Gw}`$ and its derivatives from eqs 85–87.
pub fn derivatives_closed_form(s: &Setting) -> Result<FlutterDerivatives> {
    Ok(closed_form_from_jet(
        s.wind.beta(),
        s.wind.theta(),
        &c_gw_jet(s)?,
    ))
}

/// Eqs (109)–(117) from given Gw coefficients $`C`$ and derivatives $`C'^\beta`$, $`C'^\theta`$:
///
/// ```math
/// kP_1^* = C_{Xu}(-\cos^2\beta\cos^2\theta - 1) + C_{Yv}(2\cos^2\theta-1)\sin\beta\cos\beta/\cos\theta + C_{Zw}(1-\sin^2\theta\cos^2\beta)\tan\theta + C'^\beta_{Xu}\sin\beta\cos\beta - C'^\beta_{Yv}\sin^2\beta/\cos\theta - C'^\beta_{Zw}\sin\beta\cos\beta\tan\theta + C'^\theta_{Xu}\sin\theta\cos^2\beta\cos\theta - C'^\theta_{Yv}\sin\beta\sin\theta\cos\beta - C'^\theta_{Zw}\sin^2\theta\cos^2\beta
/// ```
/// (109),
///
/// ```math
/// k^2P_3^* = C_{Yv}\sin\beta\cos\beta\tan\theta - C_{Zw}\sin^2\beta/\cos\theta - C'^\beta_{Xu}\sin\beta\sin\theta\cos\beta + C'^\beta_{Yv}\sin^2\beta\tan\theta + C'^\beta_{Zw}\sin\beta\sin\theta\cos\beta\tan\theta - C'^\theta_{Xu}\cos^2\beta\cos\theta + C'^\theta_{Yv}\sin\beta\cos\beta + C'^\theta_{Zw}\sin\theta\cos^2\beta
/// ```
/// (110),
///
/// ```math
/// kP_5^* = -C_{Xu}\sin\theta\cos\beta\cos\theta + 2C_{Yv}\sin\beta\sin\theta + C_{Zw}(\sin^2\theta+1)\cos\beta - C'^\theta_{Xu}\cos\beta\cos^2\theta + C'^\theta_{Yv}\sin\beta\cos\theta + C'^\theta_{Zw}\sin\theta\cos\beta\cos\theta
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
/// kH_5^* = -C_{Xu}\sin\theta\cos\beta\cos\theta + C_{Zw}(\sin^2\theta-2)\cos\beta + C'^\beta_{Xu}\sin\beta\tan\theta + C'^\beta_{Zw}\sin\beta + C'^\theta_{Xu}\sin^2\theta\cos\beta + C'^\theta_{Zw}\sin\theta\cos\beta\cos\theta
/// ```
/// (114),
///
/// ```math
/// kA_1^* = C_{rXu}\sin\beta\sin\theta\cos\theta + 2C_{rYv}\sin\theta\cos\beta + C_{rZw}(\cos^2\theta-2)\sin\beta + C'^\theta_{rXu}\sin\beta\cos^2\theta + C'^\theta_{rYv}\cos\beta\cos\theta - C'^\theta_{rZw}\sin\beta\sin\theta\cos\theta
/// ```
/// (115),
///
/// ```math
/// k^2A_3^* = -C_{rYv}\sin^2\beta\tan\theta - C_{rZw}\sin\beta\cos\beta/\cos\theta + C'^\beta_{rXu}\sin^2\beta\sin\theta + C'^\beta_{rYv}\sin\beta\cos\beta\tan\theta - C'^\beta_{rZw}\sin^2\beta\sin\theta\tan\theta + C'^\theta_{rXu}\sin\beta\cos\beta\cos\theta + C'^\theta_{rYv}\cos^2\beta - C'^\theta_{rZw}\sin\beta\sin\theta\cos\beta
/// ```
/// (116),
///
/// ```math
/// kA_5^* = C_{rXu}\sin\beta\cos\beta\cos^2\theta + C_{rYv}(\sin^2\beta/\cos\theta + 2\cos^2\beta\cos\theta) + C_{rZw}\sin\beta\sin^2\theta\cos\beta\tan\theta - C'^\beta_{rXu}\sin^2\beta - C'^\beta_{rYv}\sin\beta\cos\beta/\cos\theta + C'^\beta_{rZw}\sin^2\beta\tan\theta - C'^\theta_{rXu}\sin\beta\sin\theta\cos\beta\cos\theta - C'^\theta_{rYv}\sin\theta\cos^2\beta + C'^\theta_{rZw}\sin\beta\sin^2\theta\cos\beta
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

/// The classic quasi-steady normal-wind derivatives (thesis eq. 39, Ch. 2, with the drag
/// reference height H = B) in the **Scanlan** convention:
/// $`kP_1^* = -2C_D`$, $`kP_5^* = C_L - C_D'`$, $`k^2P_3^* = C_D'`$,
/// $`kH_1^* = -(C_L' + C_D)`$, $`kH_5^* = -2C_L`$, $`k^2H_3^* = C_L'`$,
/// $`kA_1^* = -C_M'`$, $`kA_5^* = -2C_M`$, $`k^2A_3^* = C_M'`$, all others 0,
/// with $`C_D = C_{Xu}`$, $`C_L = C_{Zw}`$, $`C_M = C_{rYv}`$ and $`' = \partial/\partial\theta`$ of the Gw
/// coefficients at β = 0 (there $`Y_v = -x`$, so $`M = m_{rYv} = -m_{rx}`$ and $`\alpha = \theta`$).
pub fn classic_normal_wind(j_gw: &Jet) -> FlutterDerivatives {
    let (cd, cl, cm) = (j_gw.c[0], j_gw.c[2], j_gw.c[4]);
    let (dd, dl, dm) = (j_gw.d_theta[0], j_gw.d_theta[2], j_gw.d_theta[4]);
    FlutterDerivatives([
        -2.0 * cd,
        0.0,
        dd,
        0.0,
        cl - dd,
        0.0,
        -(dl + cd),
        0.0,
        dl,
        0.0,
        -2.0 * cl,
        0.0,
        -dm,
        0.0,
        dm,
        0.0,
        -2.0 * cm,
        0.0,
    ])
}

/// $`T_{GsGw} = T_{GsLs}\,T_{LsGw}`$: the element's mean-wind axes in the global structural
/// system, from the element's local frame $`T_{GsLs}`$ (columns: x, y, z of Ls in Gs).
pub fn t_gs_gw(t_gs_ls: &Matrix3<f64>, wind: &MeanWind) -> Matrix3<f64> {
    t_gs_ls * wind.t_ls_gw()
}

fn check_frame(t_gs_ls: &Matrix3<f64>) -> Result<()> {
    let e = (t_gs_ls * t_gs_ls.transpose() - Matrix3::identity()).norm();
    if !(e < 1e-9 && (t_gs_ls.determinant() - 1.0).abs() < 1e-9) {
        return Err(Error::Invalid(format!(
            "T_GsLs is not a rotation matrix (|T Tᵀ − I| = {e:.1e}, det = {:.6})",
            t_gs_ls.determinant()
        )));
    }
    Ok(())
}

fn element_matrix(
    a_gw: &Matrix6<f64>,
    t_gs_ls: &Matrix3<f64>,
    wind: &MeanWind,
    length: f64,
) -> Result<Matrix6<f64>> {
    check_frame(t_gs_ls)?;
    crate::error::finite("L", length)?;
    if length <= 0.0 {
        return Err(Error::NonPositive {
            name: "L",
            value: length,
        });
    }
    let t = block6(&t_gs_gw(t_gs_ls, wind));
    Ok(-(t * a_gw * t.transpose()) * length)
}

/// Eq. (173): $`K_{Ae} = -L\,T_{GsGw}\,A_{\Delta,Gw}\,T_{GwGs}`$, the aerodynamic stiffness of an
/// element of length $`L`$ in Gs, for a given $`A_{\Delta,Gw}`$ and the element's frame $`T_{GsLs}`$.
pub fn k_ae(
    a_delta_gw: &Matrix6<f64>,
    t_gs_ls: &Matrix3<f64>,
    wind: &MeanWind,
    length: f64,
) -> Result<Matrix6<f64>> {
    element_matrix(a_delta_gw, t_gs_ls, wind, length)
}

/// Eq. (174): $`C_{Ae} = -L\,T_{GsGw}\,A_{\dot\Delta,Gw}\,T_{GwGs}`$, the aerodynamic damping.
pub fn c_ae(
    a_deltadot_gw: &Matrix6<f64>,
    t_gs_ls: &Matrix3<f64>,
    wind: &MeanWind,
    length: f64,
) -> Result<Matrix6<f64>> {
    element_matrix(a_deltadot_gw, t_gs_ls, wind, length)
}

/// Output format of [`table`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TableFormat {
    /// CSV with `#` comment lines (what the golden snapshots pin).
    Text,
    /// Plain CSV.
    Csv,
    /// JSON.
    Json,
}

/// β grid of the flutter tables: 0° … 180° in steps of `step_deg`.
pub fn beta_grid_deg(step_deg: f64) -> Result<Vec<f64>> {
    if !(step_deg.is_finite() && step_deg > 0.0) || 180.0 / step_deg > 1.0e5 {
        return Err(Error::Invalid(format!(
            "--beta-step {step_deg} must be a positive number of degrees (at least 0.0018)"
        )));
    }
    let n = (180.0 / step_deg + 1e-9).floor() as usize;
    Ok((0..=n).map(|i| i as f64 * step_deg).collect())
}

/// Mean speed the tables are evaluated at (m/s) (the k-free derivatives do not depend on it).
pub const TABLE_U: f64 = crate::golden::GOLDEN_U;

/// One row of a flutter table: β, AD derivatives and closed forms, in a convention.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// β (deg).
    pub beta_deg: f64,
    /// From the AD Jacobians.
    pub jacobian: FlutterDerivatives,
    /// Eqs 109–117 (0 for i = 2, 4, 6).
    pub closed_form: FlutterDerivatives,
}

/// The rows of a flutter table at θ for β on [`beta_grid_deg`].
pub fn rows(
    model: &dyn DynModel,
    section: Section,
    theta_deg: f64,
    beta_step_deg: f64,
    conv: Convention,
) -> Result<Vec<Row>> {
    beta_grid_deg(beta_step_deg)?
        .into_iter()
        .map(|beta_deg| {
            let st = Setting {
                wind: MeanWind::from_degrees(beta_deg, theta_deg, TABLE_U)?,
                section,
                model,
            };
            Ok(Row {
                beta_deg,
                jacobian: derivatives_jacobian(&st)?.in_convention(conv),
                closed_form: derivatives_closed_form(&st)?.in_convention(conv),
            })
        })
        .collect()
}

/// A β in degrees without float noise (e.g. `35` or `12.5`).
fn fmt_deg(x: f64) -> String {
    let r = (x * 1e9).round() / 1e9;
    format!("{r}")
}

/// The flutter-derivative table: for each β, the 18 k-free derivatives from the AD
/// Jacobians and, beside each, its difference to the closed form (eqs 109–117; 0 for
/// i = 2, 4, 6). Numbers to 10 significant digits; entries below 1e-12 of the table's
/// largest derivative are set to 0 for platform stability.
pub fn table(
    model: &dyn DynModel,
    section: Section,
    theta_deg: f64,
    beta_step_deg: f64,
    conv: Convention,
    format: TableFormat,
) -> Result<String> {
    let rows = rows(model, section, theta_deg, beta_step_deg, conv)?;
    let scale = rows
        .iter()
        .flat_map(|r| r.jacobian.0.iter())
        .fold(0.0_f64, |a, v| a.max(v.abs()));
    let clean = |x: f64| if x.abs() < 1e-12 * scale { 0.0 } else { x };
    match format {
        TableFormat::Json => {
            let rs: Vec<serde_json::Value> = rows
                .iter()
                .map(|r| {
                    let mut o = serde_json::Map::new();
                    o.insert("beta_deg".into(), serde_json::json!(r.beta_deg));
                    for (i, n) in NAMES.iter().enumerate() {
                        o.insert(
                            (*n).into(),
                            serde_json::json!({"jacobian": r.jacobian.0[i], "closed_form": r.closed_form.0[i]}),
                        );
                    }
                    serde_json::Value::Object(o)
                })
                .collect();
            let v = serde_json::json!({
                "model": model.model_name(),
                "theta_deg": theta_deg,
                "convention": conv.label(),
                "k_scaling": K_SCALING,
                "rows": rs,
            });
            Ok(format!("{v:#}\n"))
        }
        TableFormat::Text | TableFormat::Csv => {
            let mut out = String::new();
            if format == TableFormat::Text {
                out.push_str(&format!(
                    "# quasi-static flutter derivatives, {conv} convention, model {}, theta = {} deg\n\
                     # X = from the AD Jacobians of the non-linear motion-dependent force (eqs 61-72, 91-93) via eqs 104-108;\n\
                     # X_diff = X - closed form (eqs 109-117; 0 for i = 2, 4, 6)\n\
                     # k-scaling: {K_SCALING}\n",
                    model.model_name(),
                    fmt_deg(theta_deg),
                    conv = conv.label(),
                ));
            }
            let mut head = vec!["beta_deg".to_string()];
            for i in 0..18 {
                let n = scaled_name(i);
                head.push(n.clone());
                head.push(format!("{n}_diff"));
            }
            out.push_str(&head.join(","));
            out.push('\n');
            for r in &rows {
                let mut cells = vec![fmt_deg(r.beta_deg)];
                for i in 0..18 {
                    cells.push(sig10(clean(r.jacobian.0[i])));
                    cells.push(sig10(clean(r.jacobian.0[i] - r.closed_form.0[i])));
                }
                out.push_str(&cells.join(","));
                out.push('\n');
            }
            Ok(out)
        }
    }
}

/// θ values of the golden flutter tables (deg).
pub const GOLDEN_THETA_DEG: [f64; 3] = [-5.0, 0.0, 5.0];
/// β step of the golden flutter tables (deg).
pub const GOLDEN_BETA_STEP_DEG: f64 = 5.0;

/// The golden flutter table at θ (what `skewwind flutter --coefficients example --theta θ`
/// prints with its defaults).
pub fn golden_table(model: &dyn DynModel, theta_deg: f64, conv: Convention) -> Result<String> {
    table(
        model,
        Section::default(),
        theta_deg,
        GOLDEN_BETA_STEP_DEG,
        conv,
        TableFormat::Text,
    )
}
