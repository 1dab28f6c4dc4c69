//! Node coordinates and local axes of the simplified floating bridge
//! (thesis Section 4.2.2, Table 4; Figs 13–14).
//!
//! Global structural axes $`(X, Y, Z)`$: $`Z`$ up, origin at the first (South)
//! girder node. Local girder axes (notes, Fig. 14): $`x`$ from node $`i`$ to node
//! $`i+1`$, $`y = Z \times x`$ (horizontal), $`z = x \times y`$ (up). Pontoon axes:
//! $`x_p = y_g`$ (surge across the bridge), $`y_p = -x_g`$, $`z_p = Z`$, with the
//! girder direction the mean of the two adjacent elements' horizontal
//! directions. Column axes: $`x_c = Z`$ (from the pontoon node up to the girder
//! node), $`y_c = y_g`$, $`z_c = x_c \times y_c = -x_g`$; the column section is
//! circular ($`I_y = I_z`$), so the choice of $`y_c`$ does not change its matrices.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use super::error::BridgeError;

/// Parameters of Table 4's procedure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GeometryParams {
    /// Arc length of the girder (m) (5000).
    pub arc_length: f64,
    /// Radius of the horizontal arc (m) (5000).
    pub arc_radius: f64,
    /// Pontoon spacing along the arc (m) (100).
    pub span: f64,
    /// Girder element length along the arc (m) (25).
    pub elem_length: f64,
    /// Height of the girder axis above the water plane = column height (m) (14.5).
    pub bridge_height: f64,
}

/// The Bjørnafjord values of Table 4, equal to the `geometry` of the shipped model file
/// `data/bridge/bjornafjord.json` (checked by `tests/bridge_model_file.rs`); a model read
/// from a file uses the file's values ([`super::model_file::BridgeModelFile`]).
impl Default for GeometryParams {
    fn default() -> Self {
        Self {
            arc_length: 5000.0,
            arc_radius: 5000.0,
            span: 100.0,
            elem_length: 25.0,
            bridge_height: 14.5,
        }
    }
}

/// A right-handed orthonormal frame: rows are the local unit axes $`x, y, z`$
/// expressed in global coordinates, so $`u_{local} = R\,u_{global}`$.
pub type Frame = Matrix3<f64>;

/// The generated geometry.
#[derive(Debug, Clone)]
pub struct Geometry {
    /// The parameters it was generated from.
    pub params: GeometryParams,
    /// Girder node coordinates (global), South to North.
    pub girder_nodes: Vec<Vector3<f64>>,
    /// Pontoon node coordinates (global, $`Z = 0`$).
    pub pontoon_nodes: Vec<Vector3<f64>>,
    /// For each pontoon, the index of the girder node above it.
    pub pontoon_girder_node: Vec<usize>,
    /// Local frame of each girder element.
    pub girder_element_frames: Vec<Frame>,
    /// Local girder frame at each girder node (mean of adjacent elements).
    pub girder_node_frames: Vec<Frame>,
    /// Local frame of each pontoon.
    pub pontoon_frames: Vec<Frame>,
    /// Local frame of each column.
    pub column_frames: Vec<Frame>,
}

/// Ratio `a / b` if it is a whole number (to 1e-9 relative), else `None`.
fn whole_ratio(a: f64, b: f64) -> Option<usize> {
    let r = a / b;
    let n = r.round();
    if n >= 1.0 && (r - n).abs() <= 1e-9 * r.max(1.0) {
        Some(n as usize)
    } else {
        None
    }
}

/// Frame from a horizontal tangent direction: $`x = t`$, $`y = Z\times x`$, $`z = x\times y`$.
fn girder_frame(tangent: Vector3<f64>) -> Frame {
    let ez = Vector3::z();
    let x = Vector3::new(tangent.x, tangent.y, 0.0).normalize();
    let y = ez.cross(&x).normalize();
    let z = x.cross(&y);
    Matrix3::from_rows(&[x.transpose(), y.transpose(), z.transpose()])
}

impl GeometryParams {
    /// Check the parameters (Table 4's "additional assertions"): all positive
    /// and finite, the span a whole multiple of the element length, the arc
    /// length a whole multiple of the span (so that it is also a multiple of
    /// the element length), at least one pontoon, and an arc shorter than a
    /// full circle.
    pub fn validate(&self) -> Result<(usize, usize), BridgeError> {
        let named = [
            ("arc_length", self.arc_length),
            ("arc_radius", self.arc_radius),
            ("span", self.span),
            ("elem_length", self.elem_length),
            ("bridge_height", self.bridge_height),
        ];
        for (name, v) in named {
            if !(v.is_finite() && v > 0.0) {
                return Err(BridgeError::Geometry(format!(
                    "{name} must be positive and finite, got {v}"
                )));
            }
        }
        let elem_per_span = whole_ratio(self.span, self.elem_length).ok_or_else(|| {
            BridgeError::Geometry(format!(
                "span {} is not a whole multiple of the element length {}",
                self.span, self.elem_length
            ))
        })?;
        let spans = whole_ratio(self.arc_length, self.span).ok_or_else(|| {
            BridgeError::Geometry(format!(
                "arc length {} is not a whole multiple of the span {}",
                self.arc_length, self.span
            ))
        })?;
        if spans < 2 {
            return Err(BridgeError::Geometry(format!(
                "arc length {} holds fewer than two spans of {}: no pontoon",
                self.arc_length, self.span
            )));
        }
        if self.arc_length / self.arc_radius >= std::f64::consts::TAU {
            return Err(BridgeError::Geometry(format!(
                "arc angle {} rad is a full circle or more",
                self.arc_length / self.arc_radius
            )));
        }
        Ok((elem_per_span, spans))
    }

    /// Table 4: generate the girder and pontoon nodes and all local frames.
    ///
    /// $`\theta_k = -\tfrac{L_{arc}}{2R} + k\,\tfrac{L_e}{R}`$,
    /// $`X_k = R\sin\theta_k - X_0`$, $`Y_k = -R\cos\theta_k - Y_0`$, $`Z_k = h`$;
    /// pontoons under every $`(s/L_e)`$-th girder node except the two ends, at $`Z = 0`$.
    pub fn generate(&self) -> Result<Geometry, BridgeError> {
        let (elem_per_span, spans) = self.validate()?;
        let n_elem = elem_per_span * spans;
        let n_nodes = n_elem + 1;
        let arc_angle = self.arc_length / self.arc_radius;
        let elem_angle = self.elem_length / self.arc_radius;
        let raw: Vec<(f64, f64)> = (0..n_nodes)
            .map(|k| {
                let th = -arc_angle / 2.0 + k as f64 * elem_angle;
                (self.arc_radius * th.sin(), -self.arc_radius * th.cos())
            })
            .collect();
        let (x0, y0) = raw[0];
        let girder_nodes: Vec<Vector3<f64>> = raw
            .iter()
            .map(|&(x, y)| Vector3::new(x - x0, y - y0, self.bridge_height))
            .collect();
        let girder_element_frames: Vec<Frame> = girder_nodes
            .windows(2)
            .map(|w| girder_frame(w[1] - w[0]))
            .collect();
        let girder_node_frames: Vec<Frame> = (0..n_nodes)
            .map(|k| {
                let t = if k == 0 {
                    girder_element_frames[0].row(0).transpose()
                } else if k == n_elem {
                    girder_element_frames[n_elem - 1].row(0).transpose()
                } else {
                    girder_element_frames[k - 1].row(0).transpose()
                        + girder_element_frames[k].row(0).transpose()
                };
                girder_frame(t)
            })
            .collect();
        let pontoon_girder_node: Vec<usize> = (1..spans).map(|p| p * elem_per_span).collect();
        let pontoon_nodes = pontoon_girder_node
            .iter()
            .map(|&k| {
                let g = girder_nodes[k];
                Vector3::new(g.x, g.y, 0.0)
            })
            .collect();
        let mut pontoon_frames = Vec::with_capacity(pontoon_girder_node.len());
        let mut column_frames = Vec::with_capacity(pontoon_girder_node.len());
        for &k in &pontoon_girder_node {
            let g = girder_node_frames[k];
            let xg = g.row(0).transpose();
            let yg = g.row(1).transpose();
            let zz = Vector3::z();
            pontoon_frames.push(Matrix3::from_rows(&[
                yg.transpose(),
                (-xg).transpose(),
                zz.transpose(),
            ]));
            let zc = zz.cross(&yg);
            column_frames.push(Matrix3::from_rows(&[
                zz.transpose(),
                yg.transpose(),
                zc.transpose(),
            ]));
        }
        Ok(Geometry {
            params: *self,
            girder_nodes,
            pontoon_nodes,
            pontoon_girder_node,
            girder_element_frames,
            girder_node_frames,
            pontoon_frames,
            column_frames,
        })
    }
}

impl Geometry {
    /// Number of girder nodes.
    pub fn n_girder_nodes(&self) -> usize {
        self.girder_nodes.len()
    }

    /// Number of pontoons (= columns = pontoon nodes).
    pub fn n_pontoons(&self) -> usize {
        self.pontoon_nodes.len()
    }

    /// Total number of nodes (girder first, then pontoons, as in Table 5).
    pub fn n_nodes(&self) -> usize {
        self.n_girder_nodes() + self.n_pontoons()
    }

    /// Global node index of pontoon `p`.
    pub fn pontoon_node_index(&self, p: usize) -> usize {
        self.n_girder_nodes() + p
    }

    /// Arc-length coordinate of each girder node (m).
    pub fn girder_arc_coordinates(&self) -> Vec<f64> {
        (0..self.n_girder_nodes())
            .map(|k| k as f64 * self.params.elem_length)
            .collect()
    }
}
