//! The kinematics kernel every theory shares: the wind an element sees, at rest and
//! moving, the element's rotation, the transforms between their systems, and the exact
//! quasi-steady force they give (thesis Secs 3.3–3.5).
//!
//! One concept per module:
//! * [`wind`]: the instantaneous wind of the turbulence, in the element at rest
//!   (eqs 51–60, 75–76), with the printed first-order forms (eqs 80–83);
//! * [`rotation`]: the element rotation $`T_{LsLs\approx}`$, by the rotation vector
//!   (Rodrigues) or the thesis' chain (eqs 67–68);
//! * [`relative`]: the relative wind of a moving, rotated element and its wind axes
//!   (eqs 61–70, 92–93), with the printed first-order forms (eqs 94–97);
//! * [`quasi_steady`]: the exact quasi-steady force of either wind (eqs 73–78, 91–93);
//! * [`linear`]: that force's closed-form first-order terms from the Gw coefficient jet
//!   (eqs 85–87, 90, 101–103), and [`flutter`]: the flutter derivatives they give
//!   (eqs 109–117).
//!
//! In short, with $`a_{Gw} = [u, v, w]^T`$, the element's rotation vector
//! $`\Delta_{r,Ls} = T_{LsGw}\Delta_{r,Gw}`$ and velocity $`\dot\Delta_{Gw}`$:
//! ```math
//! \tilde{\tilde U}_{Ls\approx} = \exp([\Delta_{r,Ls}]_\times)^T\,T_{LsGw}
//! \begin{bmatrix}U + u - \dot\Delta_{Xu}\\ v - \dot\Delta_{Yv}\\ w - \dot\Delta_{Zw}\end{bmatrix},
//! \qquad
//! \tilde{\tilde f}_{ad,Gw} = T_{GwLs}\exp([\Delta_{r,Ls}]_\times)\,\tfrac12\rho\tilde{\tilde U}^2
//! \boldsymbol B\,C_{Ls}(\tilde{\tilde\beta}, \tilde{\tilde\theta}).
//! ```
//!
//! The kernel names no theory: it depends on [`crate::frames`], [`crate::coefficients`],
//! [`crate::setting`] and the shared [`super::scanlan`] layout only, and every theory
//! (costa3d among them) builds on it (the rule is in [`crate::formulation`]).

pub mod flutter;
pub mod linear;
pub mod quasi_steady;
pub mod relative;
pub mod rotation;
pub mod wind;

pub use flutter::closed_form_from_jet;
pub use linear::{a_b_gw_from_jet, a_delta_gw_from_jet, a_deltadot_gw_from_jet, c_gw_jet};
pub use quasi_steady::{
    aero_force_gw_eq73, aero_force_gw_eq74, mean_force_gw, motion_force_gw, motion_force_gw_eq91,
    motion_force_gw_lsd,
};
pub use relative::{
    beta_tt_linear, relative_angles, relative_wind_gw, relative_wind_lsd, t_gw_lwd_exact,
    t_gw_lwd_linear, theta_tt_linear, u2_tt_exact, u2_tt_linear,
};
pub use rotation::{
    rotation_ls, rotation_vector_matrix, skew, t_lsd_ls, t_lsd_ls_eq67, t_lsd_ls_eq68, Rotation,
};
pub use wind::{
    beta_linear, instantaneous_angles, t_gw_lw_exact, t_gw_lw_linear, theta_linear, u2_exact,
    u2_linear, wind_ls,
};
