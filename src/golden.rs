//! The reviewed tables pinned as insta snapshots in `golden/`.
//!
//! Each table is produced here, once, and used both by the golden tests and by the
//! `skewwind table` command that regenerates them. Numbers are rounded to 10 significant
//! digits and entries below 1e-12 of the matrix's largest are set to 0, so the text is
//! stable across platforms.

use crate::coefficients::DynModel;
use crate::error::Result;
use crate::formulation::{costa3d, Section, Setting};
use crate::frames::MeanWind;

/// β grid of the A_b,Gw table (deg): every 15° over ]−180°, 180°].
pub fn beta_grid_deg() -> Vec<f64> {
    (-11..=12).map(|k| 15.0 * k as f64).collect()
}
/// θ grid of the A_b,Gw table (deg).
pub const THETA_GRID_DEG: [f64; 5] = [-10.0, -5.0, 0.0, 5.0, 10.0];
/// Mean wind speed of the golden tables (m/s).
pub const GOLDEN_U: f64 = 30.0;

/// A number to 10 significant digits, `0` for exact zero.
pub fn sig10(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else {
        format!("{x:.9e}")
    }
}

/// Zero the entries below `1e-12 · max|m|` and format each to 10 significant digits.
pub fn clean_row_major(m: &[f64], rows: usize, cols: usize) -> Vec<Vec<String>> {
    let big = m.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    (0..rows)
        .map(|r| {
            (0..cols)
                .map(|c| {
                    let v = m[c * rows + r]; // nalgebra is column-major
                    sig10(if v.abs() < 1e-12 * big { 0.0 } else { v })
                })
                .collect()
        })
        .collect()
}

/// The A_b,Gw grid table (AD Jacobian of eqs 73–78, equal to eq 90 by the audit).
pub fn a_b_gw_table(model: &dyn DynModel, section: Section) -> Result<String> {
    let mut out = format!(
        "# A_b,Gw [N/m per m/s; N·m/m per m/s] = ∂f~_b,Gw/∂(u,v,w) at a = 0, by AD of eqs 73-78 (= eq 90, chi = 1)\n\
         # model {}, U = {GOLDEN_U} m/s, rho = {}, B = {}; rows f_Xu f_Yv f_Zw m_rXu m_rYv m_rZw; columns u v w\n",
        model.model_name(),
        section.rho(),
        section.b()
    );
    for beta in beta_grid_deg() {
        for theta in THETA_GRID_DEG {
            let st = Setting {
                wind: MeanWind::from_degrees(beta, theta, GOLDEN_U)?,
                section,
                model,
            };
            let a = costa3d::a_b_gw_jacobian(&st)?;
            out.push_str(&format!("beta={beta} theta={theta}\n"));
            for row in clean_row_major(a.as_slice(), 6, 3) {
                out.push_str("  ");
                out.push_str(&row.join(" "));
                out.push('\n');
            }
        }
    }
    Ok(out)
}
