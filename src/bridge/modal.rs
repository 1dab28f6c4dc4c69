//! Modal analysis (thesis Section 4.2.4): the undamped generalised symmetric
//! eigenproblem $`K\varphi = \omega^2 M \varphi`$ solved densely with faer.
//!
//! Reduction: $`M = LL^\top`$ (Cholesky), $`C = L^{-1} K L^{-\top}`$ (symmetric),
//! $`C y = \lambda y`$ (symmetric eigensolver), $`\varphi = L^{-\top} y`$. Since
//! $`y^\top y = 1`$, $`\varphi^\top M \varphi = 1`$: the modes are mass-normalised.

use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{Mat, MatRef, Par, Side};
use nalgebra::Vector3;

use super::assembly::BridgeModel;
use super::error::BridgeError;

/// The first modes of a model.
#[derive(Debug, Clone)]
pub struct Modes {
    /// Eigenvalues $`\omega_k^2`$ (rad²/s²), ascending.
    pub omega2: Vec<f64>,
    /// Mass-normalised shapes, one column per mode, over the model's full DOFs
    /// (zero at eliminated support DOFs), global axes.
    pub shapes: Mat<f64>,
}

impl Modes {
    /// Number of modes.
    pub fn len(&self) -> usize {
        self.omega2.len()
    }

    /// No modes.
    pub fn is_empty(&self) -> bool {
        self.omega2.is_empty()
    }

    /// Circular frequency $`\omega_k`$ (rad/s).
    pub fn omega(&self, k: usize) -> f64 {
        self.omega2[k].max(0.0).sqrt()
    }

    /// Frequency $`f_k = \omega_k / 2\pi`$ (Hz).
    pub fn frequency_hz(&self, k: usize) -> f64 {
        self.omega(k) / std::f64::consts::TAU
    }

    /// Period $`T_k = 1/f_k`$ (s).
    pub fn period(&self, k: usize) -> f64 {
        1.0 / self.frequency_hz(k)
    }
}

/// Section 4.2.4: the `n` lowest eigenpairs of $`K\varphi = \omega^2 M\varphi`$ for
/// symmetric $`K \succeq 0`$, $`M \succ 0`$, with $`\varphi^\top M \varphi = 1`$.
pub fn generalized_eigen(
    k: MatRef<'_, f64>,
    m: MatRef<'_, f64>,
    n: usize,
) -> Result<(Vec<f64>, Mat<f64>), BridgeError> {
    let dim = k.nrows();
    if k.ncols() != dim || m.nrows() != dim || m.ncols() != dim {
        return Err(BridgeError::Eigen(
            "K and M must be square and equal in size".into(),
        ));
    }
    if n > dim {
        return Err(BridgeError::TooManyModes {
            requested: n,
            available: dim,
        });
    }
    let llt = m
        .llt(Side::Lower)
        .map_err(|_| BridgeError::MassNotPositiveDefinite)?;
    let l = llt.L();
    let mut x = k.to_owned();
    solve_lower_triangular_in_place(l, x.as_mut(), Par::Seq); // L^{-1} K
    let mut c = x.transpose().to_owned(); // K L^{-T}
    solve_lower_triangular_in_place(l, c.as_mut(), Par::Seq); // L^{-1} K L^{-T}
    for i in 0..dim {
        for j in 0..i {
            let s = 0.5 * (c[(i, j)] + c[(j, i)]);
            c[(i, j)] = s;
            c[(j, i)] = s;
        }
    }
    let evd = c
        .self_adjoint_eigen(Side::Lower)
        .map_err(|e| BridgeError::Eigen(format!("{e:?}")))?;
    let s = evd.S();
    let u = evd.U();
    let mut vals = Vec::with_capacity(n);
    for i in 0..n {
        let v = s[i];
        if !v.is_finite() || v < -1e-9 * s[dim - 1].abs().max(1.0) {
            return Err(BridgeError::NegativeEigenvalue { index: i, value: v });
        }
        vals.push(v);
    }
    let mut phi = u.subcols(0, n).to_owned();
    solve_upper_triangular_in_place(l.transpose(), phi.as_mut(), Par::Seq); // L^{-T} y
    Ok((vals, phi))
}

impl BridgeModel {
    /// The first `n` mass-normalised modes (global axes, full DOF vector).
    pub fn modes(&self, n: usize) -> Result<Modes, BridgeError> {
        let (k, m) = self.reduced();
        let (omega2, phi_r) = generalized_eigen(k.as_ref(), m.as_ref(), n)?;
        let mut shapes = Mat::<f64>::zeros(self.n_dofs(), n);
        for (r, &d) in self.free_dofs.iter().enumerate() {
            for c in 0..n {
                shapes[(d, c)] = phi_r[(r, c)];
            }
        }
        Ok(Modes { omega2, shapes })
    }

    /// Mode `k`'s girder displacements in the girder's local nodal axes:
    /// `out[node] = [x, y, z, rx, ry, rz]`.
    pub fn girder_local_shape(&self, modes: &Modes, k: usize) -> Vec<[f64; 6]> {
        self.geometry
            .girder_node_frames
            .iter()
            .enumerate()
            .map(|(node, r)| {
                let g = |o: usize| {
                    Vector3::new(
                        modes.shapes[(6 * node + o, k)],
                        modes.shapes[(6 * node + o + 1, k)],
                        modes.shapes[(6 * node + o + 2, k)],
                    )
                };
                let t = r * g(0);
                let w = r * g(3);
                [t.x, t.y, t.z, w.x, w.y, w.z]
            })
            .collect()
    }

    /// Mode `k`'s girder translations in local axes, stacked
    /// $`(x_0, y_0, z_0, x_1, \dots)`$ — the vector compared by MAC.
    pub fn girder_translations(&self, modes: &Modes, k: usize) -> Vec<f64> {
        self.girder_local_shape(modes, k)
            .iter()
            .flat_map(|d| [d[0], d[1], d[2]])
            .collect()
    }

    /// The dominant girder DOF of mode `k` among `x`, `y`, `z` and `rx`
    /// (torsion measured as the edge displacement $`r_x B/2`$, $`B`$ the model's
    /// `girder.width`), by the sum of
    /// squares over the girder nodes.
    pub fn dominant_dof(&self, modes: &Modes, k: usize) -> &'static str {
        let half_width = 0.5 * self.properties.girder.width;
        let shape = self.girder_local_shape(modes, k);
        let mut acc = [0.0f64; 4];
        for d in &shape {
            acc[0] += d[0] * d[0];
            acc[1] += d[1] * d[1];
            acc[2] += d[2] * d[2];
            acc[3] += (d[3] * half_width).powi(2);
        }
        let names = ["x", "y", "z", "rx"];
        let mut best = 0;
        for i in 1..4 {
            if acc[i] > acc[best] {
                best = i;
            }
        }
        names[best]
    }

    /// $`\varphi_k^\top (\partial M/\partial a_j) \varphi_k`$ for the six pontoon
    /// added-mass parameters: $`\sum_p (T_p \varphi_{k,p})_j^2`$ (pontoon local axes).
    pub fn added_mass_energy(&self, modes: &Modes, k: usize) -> [f64; 6] {
        let mut out = [0.0; 6];
        for p in 0..self.geometry.n_pontoons() {
            let node = self.geometry.pontoon_node_index(p);
            let r = &self.geometry.pontoon_frames[p];
            let t = r * Vector3::new(
                modes.shapes[(6 * node, k)],
                modes.shapes[(6 * node + 1, k)],
                modes.shapes[(6 * node + 2, k)],
            );
            let w = r * Vector3::new(
                modes.shapes[(6 * node + 3, k)],
                modes.shapes[(6 * node + 4, k)],
                modes.shapes[(6 * node + 5, k)],
            );
            let loc = [t.x, t.y, t.z, w.x, w.y, w.z];
            for j in 0..6 {
                out[j] += loc[j] * loc[j];
            }
        }
        out
    }
}
