//! Global assembly (thesis Table 5): girder elements, columns, pontoon nodal
//! matrices and the end supports.
//!
//! DOF numbering as in Table 5: the $`6 \times 201`$ girder DOFs first (South to
//! North), then the $`6 \times 49`$ pontoon DOFs; 6 DOFs per node in global axes.
//! Column element node 1 is the pontoon node, node 2 the girder node above.

use faer::Mat;
use nalgebra::SMatrix;

use super::element::{
    local_consistent_mass, local_geometric_stiffness, local_stiffness, nodal_to_global, to_global,
    Matrix12,
};
use super::error::BridgeError;
use super::geometry::{Geometry, GeometryParams};
use super::hydro::PontoonHydro;
use super::properties::BridgeProperties;

/// A $`6\times6`$ nodal matrix.
pub type Matrix6 = SMatrix<f64, 6, 6>;

/// How the "fixed" ends are modelled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Supports {
    /// The 12 end DOFs are removed from the eigenproblem (default; better
    /// conditioned). Shown equivalent to the springs in `tests/bridge_modal.rs`.
    Eliminated,
    /// The thesis' stiff springs ($`10^{15}`$ N/m, N m/rad) on all 12 end DOFs.
    Springs(f64),
}

/// Model options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelOptions {
    /// Constant girder axial force $`N`$ (N), **tension positive**, entering
    /// $`K_{eff} = K + K_G(N)`$ (0 as in all the thesis' analyses).
    pub girder_axial_force: f64,
    /// End supports.
    pub supports: Supports,
}

impl Default for ModelOptions {
    fn default() -> Self {
        Self {
            girder_axial_force: 0.0,
            supports: Supports::Eliminated,
        }
    }
}

/// One element's global matrices and its two global node indices.
#[derive(Debug, Clone)]
pub struct ElementEntry {
    /// Global node indices (node 1, node 2).
    pub nodes: [usize; 2],
    /// Stiffness in global axes.
    pub k: Matrix12,
    /// Mass in global axes.
    pub m: Matrix12,
}

/// A nodal contribution (pontoon or support), in global axes.
#[derive(Debug, Clone)]
pub struct NodalEntry {
    /// Global node index.
    pub node: usize,
    /// Stiffness.
    pub k: Matrix6,
    /// Mass.
    pub m: Matrix6,
}

/// Table 5: scatter element $`12\times12`$ blocks ($`11, 12, 21, 22`$) and nodal
/// $`6\times6`$ blocks into the global $`6N_n\times6N_n`$ stiffness and mass.
pub fn assemble(
    n_nodes: usize,
    elements: &[ElementEntry],
    nodal: &[NodalEntry],
) -> Result<(Mat<f64>, Mat<f64>), BridgeError> {
    let n = 6 * n_nodes;
    let mut k = Mat::<f64>::zeros(n, n);
    let mut m = Mat::<f64>::zeros(n, n);
    for (idx, e) in elements.iter().enumerate() {
        if e.nodes[0] >= n_nodes || e.nodes[1] >= n_nodes || e.nodes[0] == e.nodes[1] {
            return Err(BridgeError::Geometry(format!(
                "element {idx} has invalid nodes {:?} (model has {n_nodes})",
                e.nodes
            )));
        }
        for (a, na) in e.nodes.iter().enumerate() {
            for (b, nb) in e.nodes.iter().enumerate() {
                for i in 0..6 {
                    for j in 0..6 {
                        k[(6 * na + i, 6 * nb + j)] += e.k[(6 * a + i, 6 * b + j)];
                        m[(6 * na + i, 6 * nb + j)] += e.m[(6 * a + i, 6 * b + j)];
                    }
                }
            }
        }
    }
    for p in nodal {
        if p.node >= n_nodes {
            return Err(BridgeError::Geometry(format!(
                "nodal matrix at node {} outside the model ({n_nodes} nodes)",
                p.node
            )));
        }
        for i in 0..6 {
            for j in 0..6 {
                k[(6 * p.node + i, 6 * p.node + j)] += p.k[(i, j)];
                m[(6 * p.node + i, 6 * p.node + j)] += p.m[(i, j)];
            }
        }
    }
    Ok((k, m))
}

/// The assembled floating-bridge model.
#[derive(Debug, Clone)]
pub struct BridgeModel {
    /// Geometry and frames.
    pub geometry: Geometry,
    /// Structural properties.
    pub properties: BridgeProperties,
    /// Pontoon hydrodynamics used in `m`.
    pub hydro: PontoonHydro,
    /// Options.
    pub options: ModelOptions,
    /// Global stiffness (with springs if `Supports::Springs`).
    pub k: Mat<f64>,
    /// Global mass including the pontoon added mass.
    pub m: Mat<f64>,
    /// DOFs kept in the eigenproblem (all, or all but the 12 end DOFs).
    pub free_dofs: Vec<usize>,
}

/// The element and nodal entries of the model (before the added mass).
pub fn model_entries(
    geometry: &Geometry,
    props: &BridgeProperties,
    options: &ModelOptions,
) -> Result<(Vec<ElementEntry>, Vec<NodalEntry>), BridgeError> {
    let gsec = props.girder_section()?;
    let csec = props.column_section()?;
    let mut elements = Vec::with_capacity(geometry.n_girder_nodes() + geometry.n_pontoons());
    for (e, frame) in geometry.girder_element_frames.iter().enumerate() {
        let l = (geometry.girder_nodes[e + 1] - geometry.girder_nodes[e]).norm();
        let kl = local_stiffness(&gsec, l)?
            + local_geometric_stiffness(&gsec, l, options.girder_axial_force)?;
        let ml = local_consistent_mass(&gsec, l)?;
        elements.push(ElementEntry {
            nodes: [e, e + 1],
            k: to_global(frame, &kl),
            m: to_global(frame, &ml),
        });
    }
    let lc = geometry.params.bridge_height;
    let kc = local_stiffness(&csec, lc)?;
    let mc = local_consistent_mass(&csec, lc)?;
    let mut nodal = Vec::with_capacity(geometry.n_pontoons() + 2);
    let pk = Matrix6::from_diagonal(&props.pontoon.hydrostatic_stiffness.into());
    let pm = Matrix6::from_diagonal(&props.pontoon.mass.into());
    for p in 0..geometry.n_pontoons() {
        let frame = &geometry.column_frames[p];
        let pnode = geometry.pontoon_node_index(p);
        elements.push(ElementEntry {
            nodes: [pnode, geometry.pontoon_girder_node[p]],
            k: to_global(frame, &kc),
            m: to_global(frame, &mc),
        });
        let pf = &geometry.pontoon_frames[p];
        nodal.push(NodalEntry {
            node: pnode,
            k: nodal_to_global(pf, &pk),
            m: nodal_to_global(pf, &pm),
        });
    }
    if let Supports::Springs(ks) = options.supports {
        if !(ks.is_finite() && ks > 0.0) {
            return Err(BridgeError::property(
                "support spring",
                format!("must be > 0, got {ks}"),
            ));
        }
        let b = Matrix6::identity() * ks;
        for node in [0, geometry.n_girder_nodes() - 1] {
            nodal.push(NodalEntry {
                node,
                k: b,
                m: Matrix6::zeros(),
            });
        }
    }
    Ok((elements, nodal))
}

/// $`\partial M / \partial a_j`$: the global mass matrix of a unit added mass in
/// pontoon DOF $`j`$ at every pontoon, as a list of (global node, $`6\times6`$ block).
pub fn added_mass_unit_blocks(geometry: &Geometry, dof: usize) -> Vec<(usize, Matrix6)> {
    let mut e = Matrix6::zeros();
    e[(dof, dof)] = 1.0;
    (0..geometry.n_pontoons())
        .map(|p| {
            (
                geometry.pontoon_node_index(p),
                nodal_to_global(&geometry.pontoon_frames[p], &e),
            )
        })
        .collect()
}

impl BridgeModel {
    /// Generate the geometry and assemble $`K`$ and $`M`$.
    pub fn build(
        params: &GeometryParams,
        properties: BridgeProperties,
        hydro: PontoonHydro,
        options: ModelOptions,
    ) -> Result<Self, BridgeError> {
        properties.validate()?;
        hydro.validate()?;
        let geometry = params.generate()?;
        let (elements, mut nodal) = model_entries(&geometry, &properties, &options)?;
        let am = hydro.added_mass_matrix();
        for p in 0..geometry.n_pontoons() {
            nodal.push(NodalEntry {
                node: geometry.pontoon_node_index(p),
                k: Matrix6::zeros(),
                m: nodal_to_global(&geometry.pontoon_frames[p], &am),
            });
        }
        let (k, m) = assemble(geometry.n_nodes(), &elements, &nodal)?;
        let ndof = 6 * geometry.n_nodes();
        let free_dofs: Vec<usize> = match options.supports {
            Supports::Springs(_) => (0..ndof).collect(),
            Supports::Eliminated => {
                let last = geometry.n_girder_nodes() - 1;
                (0..ndof).filter(|d| d / 6 != 0 && d / 6 != last).collect()
            }
        };
        Ok(Self {
            geometry,
            properties,
            hydro,
            options,
            k,
            m,
            free_dofs,
        })
    }

    /// Number of DOFs of the full model ($`6 N_n`$).
    pub fn n_dofs(&self) -> usize {
        self.k.nrows()
    }

    /// Replace the pontoon added mass (in place, cheap: 49 nodal blocks).
    pub fn set_added_mass(&mut self, added_mass: [f64; 6]) -> Result<(), BridgeError> {
        let new = PontoonHydro {
            added_mass,
            ..self.hydro.clone()
        };
        new.validate()?;
        let delta = Matrix6::from_diagonal(&nalgebra::Vector6::from_iterator(
            added_mass
                .iter()
                .zip(self.hydro.added_mass.iter())
                .map(|(a, b)| a - b),
        ));
        self.add_pontoon_mass(&delta);
        self.hydro = new;
        Ok(())
    }

    /// Replace the pontoon added mass by a full (symmetric) $`6\times6`$ matrix in pontoon
    /// axes, e.g. a BEM database at the author's fixed periods
    /// ([`super::hydro_db::HydroDatabase::fixed_periods`]): the old diagonal is taken out of
    /// $`M`$ and `added` put in at every pontoon. The model's [`PontoonHydro`] then records the
    /// new diagonal and, in its provenance, the whole matrix and `source`.
    pub fn replace_pontoon_added_mass(
        &mut self,
        added: &Matrix6,
        source: &str,
    ) -> Result<(), BridgeError> {
        if added.iter().any(|x| !x.is_finite())
            || (added - added.transpose()).amax() > 1e-9 * added.amax()
        {
            return Err(BridgeError::property(
                "pontoon added mass",
                format!("{source}: the 6×6 added mass must be finite and symmetric"),
            ));
        }
        let diag: [f64; 6] = std::array::from_fn(|i| added[(i, i)]);
        let new = PontoonHydro {
            added_mass: diag,
            potential_damping: self.hydro.potential_damping,
            provenance: serde_json::json!({
                "source": source,
                "added_mass_full": (0..6).map(|i| (0..6).map(|j| added[(i, j)]).collect::<Vec<f64>>()).collect::<Vec<_>>(),
            }),
        };
        new.validate()?;
        let delta = added - self.hydro.added_mass_matrix();
        self.add_pontoon_mass(&delta);
        self.hydro = new;
        Ok(())
    }

    /// Add `delta` (pontoon axes) to the mass of every pontoon node.
    fn add_pontoon_mass(&mut self, delta: &Matrix6) {
        for p in 0..self.geometry.n_pontoons() {
            let node = self.geometry.pontoon_node_index(p);
            let blk = nodal_to_global(&self.geometry.pontoon_frames[p], delta);
            for i in 0..6 {
                for j in 0..6 {
                    self.m[(6 * node + i, 6 * node + j)] += blk[(i, j)];
                }
            }
        }
    }

    /// $`K`$ and $`M`$ restricted to the free DOFs.
    pub fn reduced(&self) -> (Mat<f64>, Mat<f64>) {
        let n = self.free_dofs.len();
        let f = &self.free_dofs;
        let k = Mat::from_fn(n, n, |i, j| self.k[(f[i], f[j])]);
        let m = Mat::from_fn(n, n, |i, j| self.m[(f[i], f[j])]);
        (k, m)
    }

    /// Global hydrodynamic (potential) damping $`C_{Hydro}`$ assembled from the
    /// pontoon matrices as in Table 5 (all other blocks zero). Zero by default.
    pub fn hydrodynamic_damping(&self) -> Mat<f64> {
        let n = self.n_dofs();
        let mut c = Mat::<f64>::zeros(n, n);
        let cl = self.hydro.damping_matrix();
        for p in 0..self.geometry.n_pontoons() {
            let node = self.geometry.pontoon_node_index(p);
            let blk = nodal_to_global(&self.geometry.pontoon_frames[p], &cl);
            for i in 0..6 {
                for j in 0..6 {
                    c[(6 * node + i, 6 * node + j)] += blk[(i, j)];
                }
            }
        }
        c
    }
}
