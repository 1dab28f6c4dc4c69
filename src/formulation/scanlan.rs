//! Scanlan's form of the motion-dependent forces (thesis eqs 104–108): the layout of the
//! 18 flutter derivatives in the element's Ls, their k-free scaling and sign conventions.
//!
//! This is how every formulation reports its motion-dependent linear forces as flutter
//! derivatives, so it sits with the formulation interface; the tables, and K_Ae / C_Ae,
//! are in [`crate::flutter`].
//!
//! **Scanlan form** (eqs 104–108). In the element's Ls system,
//! $`A_{Scanlan,\Delta,Ls} = T_{LsGw}\,A_{\Delta,Gw}\,T_{GwLs}`$ and
//! $`A_{Scanlan,\dot\Delta,Ls} = T_{LsGw}\,A_{\dot\Delta,Gw}\,T_{GwLs}`$ (text after eq. 108, with
//! the 6-DOF block transforms of eq. 43), laid out as
//! ```math
//! \begin{gathered}
//! A_{Scanlan,\Delta,Ls} = \tfrac12\rho U^2k^2\begin{bmatrix}
//! 0&0&0&0&0&0\\ 0&P_4^*&P_6^*&BP_3^*&0&0\\ 0&H_6^*&H_4^*&BH_3^*&0&0\\
//! 0&BA_6^*&BA_4^*&B^2A_3^*&0&0\\ 0&0&0&0&0&0\\ 0&0&0&0&0&0\end{bmatrix},\\
//! A_{Scanlan,\dot\Delta,Ls} = \tfrac12\rho Uk\begin{bmatrix}
//! 0&0&0&0&0&0\\ 0&BP_1^*&BP_5^*&B^2P_2^*&0&0\\ 0&BH_5^*&BH_1^*&B^2H_2^*&0&0\\
//! 0&B^2A_5^*&B^2A_1^*&B^3A_2^*&0&0\\ 0&0&0&0&0&0\\ 0&0&0&0&0&0\end{bmatrix}
//! \end{gathered}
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
//!
//! [`Convention::ScanlanWind`] is the Scanlan map in axes that follow the side the wind comes
//! from. The Ls axes are the girder's: for $`\cos\beta < 0`$ the mean wind blows towards
//! $`-y`$, so the Scanlan drag, lateral motion and rotation are measured against it. The
//! wind-relative axes are Ls turned by 180° about $`z`$ (the wind-relative frame
//! $`x' = -x`$, $`y' = -y`$, $`z' = z`$), so beyond $`|\beta| = 90°`$ each $`y`$ and each $`r_x`$ index
//! changes sign once more: $`D' = -D`$, $`L' = L`$, $`M' = -M`$, $`p' = -p`$, $`h' = h`$,
//! $`\alpha' = -\alpha`$. A derivative whose row and column are one of $`\{y, r_x\}`$ and one
//! $`z`$ flips: $`P_5^*, P_6^*, H_2^*, H_3^*, H_5^*, H_6^*, A_1^*, A_4^*`$. At
//! $`|\beta| \le 90°`$ it equals [`Convention::Scanlan`] (at exactly 90° the girder axes are kept).
//!
//! | convention | $`D`$ | $`L`$ | $`M`$ | $`p`$ | $`h`$ | $`\alpha`$ |
//! |---|---|---|---|---|---|---|
//! | `thesis` | $`f_y`$ | $`f_z`$ | $`m_{rx}`$ | $`\Delta_y`$ | $`\Delta_z`$ | $`\Delta_{rx}`$ |
//! | `scanlan` | $`f_y`$ | $`f_z`$ | $`-m_{rx}`$ | $`\Delta_y`$ | $`\Delta_z`$ | $`-\Delta_{rx}`$ |
//! | `scanlan-wind`, $`\cos\beta \ge 0`$ | $`f_y`$ | $`f_z`$ | $`-m_{rx}`$ | $`\Delta_y`$ | $`\Delta_z`$ | $`-\Delta_{rx}`$ |
//! | `scanlan-wind`, $`\cos\beta < 0`$ | $`-f_y`$ | $`f_z`$ | $`m_{rx}`$ | $`-\Delta_y`$ | $`\Delta_z`$ | $`\Delta_{rx}`$ |

use super::Linearisation;
use crate::error::{Error, Result};
use crate::frames::{block6, MeanWind};
use crate::setting::{Section, Setting};
use nalgebra::Matrix6;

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
    /// In another sign convention (from the thesis'), at mean-wind yaw `beta` (rad; only
    /// [`Convention::ScanlanWind`] depends on it).
    pub fn in_convention(&self, conv: Convention, beta: f64) -> Self {
        Self(std::array::from_fn(|i| conv.sign_at(i, beta) * self.0[i]))
    }
    /// Euclidean norm of the 18 numbers.
    pub fn norm(&self) -> f64 {
        self.0.iter().map(|x| x * x).sum::<f64>().sqrt()
    }
}

/// Sign convention of the reported derivatives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Convention {
    /// The thesis' Ls components (eqs 107–117).
    #[default]
    Thesis,
    /// Classic Scanlan in the girder's axes: $`D = f_y`$, $`L = f_z`$, $`M = -m_{rx}`$, $`p = \Delta_y`$, $`h = \Delta_z`$, $`\alpha = -\Delta_{rx}`$.
    Scanlan,
    /// Classic Scanlan in wind-relative axes: as `scanlan` for $`\cos\beta \ge 0`$; beyond
    /// $`|\beta| = 90°`$ the axes turn 180° about $`z`$ so drag is along the wind.
    ScanlanWind,
}

impl std::str::FromStr for Convention {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        Convention::ALL
            .iter()
            .copied()
            .find(|c| c.label() == s)
            .ok_or_else(|| {
                Error::Invalid(format!(
                    "unknown convention {s:?}: expected one of {}",
                    Convention::ALL.map(|c| c.label()).join(", ")
                ))
            })
    }
}

impl std::fmt::Display for Convention {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.label())
    }
}

impl Convention {
    /// Every convention, in `--help` order.
    pub const ALL: [Convention; 3] = [
        Convention::Thesis,
        Convention::Scanlan,
        Convention::ScanlanWind,
    ];

    /// The factor from the thesis' value to this convention's, for derivative `index` at
    /// mean-wind yaw `beta` (rad): [`Convention::sign`], times
    /// $`(-1)^{[\text{row} \ne z] + [\text{column} \ne z]}`$ for `scanlan-wind` where
    /// $`\cos\beta < 0`$.
    pub fn sign_at(&self, index: usize, beta: f64) -> f64 {
        let base = self.sign(index);
        if *self == Convention::ScanlanWind && beta.cos() < -1e-12 {
            let sl = LAYOUT[index];
            let flips = (sl.row != Z) as i32 + (sl.col != Z) as i32;
            if flips % 2 == 0 {
                base
            } else {
                -base
            }
        } else {
            base
        }
    }

    /// The factor from the thesis' value to this convention's, for derivative `index`, in
    /// the girder's axes (for `scanlan-wind`: where $`\cos\beta \ge 0`$; see
    /// [`Convention::sign_at`]): $`(-1)^{[\text{row} = r_x] + [\text{column} = r_x]}`$ for Scanlan.
    pub fn sign(&self, index: usize) -> f64 {
        match self {
            Convention::Thesis => 1.0,
            Convention::Scanlan | Convention::ScanlanWind => {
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
            Convention::ScanlanWind => "scanlan-wind",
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

/// The derivatives of a linearisation (eqs 104–108): its $`A_{\Delta,Gw}`$ and
/// $`A_{\dot\Delta,Gw}`$ in Ls ([`to_ls`]), laid out by eqs 107–108 ([`extract`]). Thesis
/// convention, k-free.
pub fn from_linearisation(lin: &Linearisation, s: &Setting) -> FlutterDerivatives {
    let ad = to_ls(&lin.a_delta, &s.wind);
    let add = to_ls(&lin.a_deltadot, &s.wind);
    extract(&ad, &add, s.section, s.wind.u())
}

/// The largest motion-dependent coupling that the 18-derivative layout of eqs 107–108
/// leaves out, against the largest it keeps, at one mean wind.
///
/// Under a skew wind the Ls matrices $`A_{\Delta,Ls}`$ and $`A_{\dot\Delta,Ls}`$ are full:
/// the loads $`f_x, m_{ry}, m_{rz}`$ respond to motion, and $`f_y, f_z, m_{rx}`$ respond to
/// $`\Delta_x, \Delta_{ry}, \Delta_{rz}`$ and their rates; the table keeps only the rows and
/// columns $`y, z, r_x`$. Each entry is made k-free as eqs 107–108 make the kept ones:
/// ```math
/// \hat A_\Delta[r,c] = \frac{A_\Delta[r,c]}{\tfrac12\rho U^2B^{m_r+m_c}},\qquad
/// \hat A_{\dot\Delta}[r,c] = \frac{A_{\dot\Delta}[r,c]}{\tfrac12\rho U B^{1+m_r+m_c}},
/// ```
/// $`m_r = 1`$ for a moment row, $`m_c = 1`$ for a rotation column (so $`\hat A_\Delta[y,y] = k^2P_4^*`$,
/// $`\hat A_{\dot\Delta}[r_x,r_x] = kA_2^*`$, …).
#[derive(Clone, Debug, PartialEq)]
pub struct DroppedCoupling {
    /// The largest left-out entry, e.g. `k2(z,ry)` (displacement) or `k(x,y)` (rate),
    /// Ls row then column.
    pub name: String,
    /// Its k-free value.
    pub value: f64,
    /// The largest kept k-free value (the largest |derivative|).
    pub kept: f64,
}

impl DroppedCoupling {
    /// |dropped| / |largest kept| (∞ when nothing is kept).
    pub fn ratio(&self) -> f64 {
        self.value.abs() / self.kept.abs()
    }
}

/// [`DroppedCoupling`] of a linearisation at `s`.
pub fn dropped_coupling(lin: &Linearisation, s: &Setting) -> DroppedCoupling {
    const AXES: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];
    let kept_axis = |i: usize| matches!(i, Y | Z | RX);
    let ad = to_ls(&lin.a_delta, &s.wind);
    let add = to_ls(&lin.a_deltadot, &s.wind);
    let (b, u, half_rho) = (s.section.b(), s.wind.u(), 0.5 * s.section.rho());
    let mut best = DroppedCoupling {
        name: String::new(),
        value: 0.0,
        kept: 0.0,
    };
    for (rate, m) in [(false, &ad), (true, &add)] {
        for r in 0..6 {
            for c in 0..6 {
                let n = (r >= 3) as i32 + (c >= 3) as i32;
                let v = if rate {
                    m[(r, c)] / (half_rho * u * b.powi(1 + n))
                } else {
                    m[(r, c)] / (half_rho * u * u * b.powi(n))
                };
                if kept_axis(r) && kept_axis(c) {
                    best.kept = best.kept.max(v.abs());
                } else if v.abs() > best.value.abs() {
                    best.value = v;
                    best.name =
                        format!("{}({},{})", if rate { "k" } else { "k2" }, AXES[r], AXES[c]);
                }
            }
        }
    }
    best
}
