//! The frequency-domain buffeting response of a girder (thesis Section 3.7, eqs 170–180;
//! the wind of eqs 200–201; Section 5.6), per formulation and self-excited variant.
//!
//! The chain (`derivations/response.md`): for one mean wind direction,
//! 1. each element's mean wind (β_e, θ_e) and frames ([`element::element_wind`]);
//! 2. its loads $`P_{b,e} = L\,T_{GsGw}A_{b,Gw}`$ (eq. 180) and its aerodynamic stiffness and
//!    damping (eqs 173–174) through the formulation interface ([`element::element_matrices`]),
//!    lumped half to each end node;
//! 3. the modal reduction $`\tilde K = \Omega^2 + \Phi^TK_{Ae}\Phi`$,
//!    $`\tilde C = \tilde C_s + \tilde C_h + \Phi^TC_{Ae}\Phi`$ (eqs 171–172, 179);
//! 4. the modal load spectrum projected through the turbulence components and the modes,
//!    $`S_{\tilde F\tilde F} = \sum_cS_c\,G_c\,e^{-fD_c/U}G_c^T`$ (eq. 178, never a nodal spectral
//!    matrix) and the modal response integrated over the grid ([`solve::integrate`], eqs 175–177);
//! 5. σ of the six girder DOFs in the girder's local nodal axes (eq. 176 on the modes).
//!
//! [`ResponseProblem`] is geometry-free (a girder and a modal basis), so the independent
//! checks build small synthetic ones; [`ResponseProblem::from_bridge`] builds the
//! Bjørnafjord one.

pub mod checks;
pub mod cli;
pub mod compare;
pub mod element;
pub mod grid;
pub mod guard;
pub mod hydro;
pub mod plot;
pub mod sensitivity;
pub mod solve;
pub mod variant;

pub use element::{element_matrices, element_wind, Aero, ElementMatrices, ElementWind};
pub use grid::{FrequencyGrid, Weights};
pub use solve::{integrate, ModalMatrices, WindLoad};
pub use variant::{supported_variants, Variant};

use crate::bridge::damping::Rayleigh;
use crate::bridge::element::nodal_to_global;
use crate::bridge::{BridgeModel, Modes};
use crate::error::{Error, Result};
use crate::wind::{self, WindParams};
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};
use nalgebra::{Matrix3, Matrix6, Matrix6x3, Vector3};

/// The six local DOF names, in order.
pub const DOFS: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];

/// A girder element: its two node indices, frame $`R_e = T_{LsGs}`$ and length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GirderElement {
    /// Node indices (into [`Girder::nodes`]).
    pub nodes: [usize; 2],
    /// $`R_e`$: rows are the element's x, y, z axes in Gs.
    pub frame: Matrix3<f64>,
    /// Length (m).
    pub length: f64,
}

/// The loaded girder: node positions and frames, and its elements.
#[derive(Clone, Debug)]
pub struct Girder {
    /// Node positions in Gs (m).
    pub nodes: Vec<Vector3<f64>>,
    /// Nodal frames (rows: local x, y, z in Gs) for reporting σ in local axes.
    pub node_frames: Vec<Matrix3<f64>>,
    /// The elements.
    pub elements: Vec<GirderElement>,
}

impl Girder {
    /// A straight girder along Gs X at height `z` (m): `ne` elements of length `le` (m),
    /// every frame the identity (local x = X, y = Y, z = Z). The girder of the straight-span
    /// checks and tests of the response and stability modules.
    pub fn straight_x(ne: usize, le: f64, z: f64) -> Girder {
        Girder {
            nodes: (0..=ne)
                .map(|i| Vector3::new(i as f64 * le, 0.0, z))
                .collect(),
            node_frames: vec![Matrix3::identity(); ne + 1],
            elements: (0..ne)
                .map(|i| GirderElement {
                    nodes: [i, i + 1],
                    frame: Matrix3::identity(),
                    length: le,
                })
                .collect(),
        }
    }
}

/// The direction-independent modal model: the modes' girder rows and the structural modal
/// matrices.
#[derive(Clone, Debug)]
pub struct ModalBase {
    /// Circular frequencies ω_k (rad/s) of the modes (for reports and the grid check).
    pub omega: Vec<f64>,
    /// $`\Phi_g`$: the girder rows of the modes in Gs, 6 per node (6N × n).
    pub phi: Mat<f64>,
    /// $`\Phi^{loc}`$: the same in the nodal frames (6N × n).
    pub phi_local: Mat<f64>,
    /// Structural modal matrices (without aerodynamics).
    pub structural: ModalMatrices,
}

/// A girder, its modes and their structural modal matrices.
#[derive(Clone, Debug)]
pub struct ResponseProblem {
    /// The girder.
    pub girder: Girder,
    /// The modes.
    pub base: ModalBase,
    /// Frequency-dependent pontoon hydrodynamics added at every frequency ([`hydro`]);
    /// `None`: the structural matrices are all.
    pub hydro: Option<std::sync::Arc<hydro::ModalHydro>>,
}

/// The pontoon potential-damping option (issue 13 item 5): a modal damping ratio ζ_h
/// weighted by each mode's pontoon share of its modal mass,
/// $`\tilde C_{h,kk} = 2\zeta_h\varepsilon_k\omega_k`$ with $`\varepsilon_k = \varphi_k^TM_{pont}\varphi_k \in [0, 1]`$
/// ($`M_{pont}`$: the pontoon nodes' mass and added mass). A pontoon-dominated mode gets
/// about ζ_h, a girder-dominated one almost nothing, without a threshold.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HydroDamping {
    /// ζ_h (a ratio, 0.01 = 1 %).
    pub zeta: f64,
}

impl ResponseProblem {
    /// The Bjørnafjord problem: the girder of `model`, its first `modes.len()` modes,
    /// Rayleigh damping `rayleigh` (eq. 195 with the total mass, so
    /// $`\tilde C_{s,kk} = a_0 + a_1\omega_k^2`$) and the pontoon potential damping `hydro`.
    pub fn from_bridge(
        model: &BridgeModel,
        modes: &Modes,
        rayleigh: &Rayleigh,
        hydro: HydroDamping,
    ) -> Result<Self> {
        if !(hydro.zeta.is_finite() && hydro.zeta >= 0.0) {
            return Err(Error::Invalid(format!(
                "pontoon damping ratio {} must be >= 0",
                hydro.zeta
            )));
        }
        let g = &model.geometry;
        let ng = g.n_girder_nodes();
        let n = modes.len();
        let le = g.params.elem_length;
        let elements = (0..ng - 1)
            .map(|e| GirderElement {
                nodes: [e, e + 1],
                frame: g.girder_element_frames[e],
                length: le,
            })
            .collect();
        let girder = Girder {
            nodes: g.girder_nodes.clone(),
            node_frames: g.girder_node_frames.clone(),
            elements,
        };
        let phi = Mat::from_fn(6 * ng, n, |r, k| modes.shapes[(r, k)]);
        let phi_local = local_rows(&girder.node_frames, &phi);
        // pontoon share of each mode's (unit) modal mass
        let pm = model.properties.pontoon.mass;
        let am = model.hydro.added_mass;
        let mloc = Matrix6::from_diagonal(&nalgebra::Vector6::from_fn(|i, _| pm[i] + am[i]));
        let mut eps = vec![0.0; n];
        for p in 0..g.n_pontoons() {
            let node = g.pontoon_node_index(p);
            let mg = nodal_to_global(&g.pontoon_frames[p], &mloc);
            for (k, e) in eps.iter_mut().enumerate() {
                let v = nalgebra::Vector6::from_fn(|i, _| modes.shapes[(6 * node + i, k)]);
                *e += (v.transpose() * mg * v)[(0, 0)];
            }
        }
        let omega: Vec<f64> = (0..n).map(|k| modes.omega(k)).collect();
        let structural = ModalMatrices {
            m: Mat::from_fn(n, n, |i, j| if i == j { 1.0 } else { 0.0 }),
            c: Mat::from_fn(n, n, |i, j| {
                if i == j {
                    rayleigh.a0
                        + rayleigh.a1 * omega[i] * omega[i]
                        + 2.0 * hydro.zeta * eps[i] * omega[i]
                } else {
                    0.0
                }
            }),
            k: Mat::from_fn(n, n, |i, j| if i == j { omega[i] * omega[i] } else { 0.0 }),
        };
        Ok(Self {
            girder,
            base: ModalBase {
                omega,
                phi,
                phi_local,
                structural,
            },
            hydro: None,
        })
    }

    /// The Bjørnafjord problem with the pontoon hydrodynamics `hm` (`--hydro`): for
    /// [`hydro::HydroModel::Constant`] [`Self::from_bridge`]; otherwise `modes` must be those of
    /// the model with the database's fixed-period added mass ([`BridgeBase::with_hydro`]),
    /// and the fixed-period damping goes into the structural damping (full, with its modal
    /// coupling) or, frequency-dependent, into the per-bin increments.
    pub fn from_bridge_with(
        model: &BridgeModel,
        modes: &Modes,
        rayleigh: &Rayleigh,
        hm: &hydro::HydroModel,
    ) -> Result<Self> {
        Self::from_bridge_with_damping(model, modes, rayleigh, hm, None)
    }

    /// [`Self::from_bridge_with`] with the modal pontoon damping ζ_h of [`HydroDamping`] set
    /// to `extra` where given: for [`hydro::HydroModel::Constant`] it replaces the model's own
    /// ζ_h; with a database it is added on top of the database's radiation damping (the
    /// damping levels of the thesis' Fig. 42 sets, run as a sensitivity over the BEM model:
    /// `derivations/response.md` § 18).
    pub fn from_bridge_with_damping(
        model: &BridgeModel,
        modes: &Modes,
        rayleigh: &Rayleigh,
        hm: &hydro::HydroModel,
        extra: Option<HydroDamping>,
    ) -> Result<Self> {
        let db = match hm {
            hydro::HydroModel::Constant(h) => {
                return Self::from_bridge(model, modes, rayleigh, extra.unwrap_or(*h))
            }
            hydro::HydroModel::FixedPeriods(d) | hydro::HydroModel::FrequencyDependent(d) => d,
        };
        let mut p = Self::from_bridge(
            model,
            modes,
            rayleigh,
            extra.unwrap_or(HydroDamping { zeta: 0.0 }),
        )?;
        let (a_fixed, b_fixed) = db.fixed_periods().map_err(Error::from)?;
        let g = &model.geometry;
        db.check_nodes(&pontoon_keys(model)).map_err(Error::from)?;
        let n = modes.len();
        let rows: Vec<Mat<f64>> = (0..g.n_pontoons())
            .map(|q| {
                let node = g.pontoon_node_index(q);
                Mat::from_fn(6, n, |d, k| modes.shapes[(6 * node + d, k)])
            })
            .collect();
        let mh = hydro::ModalHydro::new(db.clone(), &rows, &g.pontoon_frames, a_fixed)?;
        match hm {
            hydro::HydroModel::FixedPeriods(_) => {
                mh.project_into(&b_fixed, &mut p.base.structural.c);
            }
            _ => p.hydro = Some(std::sync::Arc::new(mh)),
        }
        Ok(p)
    }

    /// The same problem with only the first `n` modes.
    pub fn truncated(&self, n: usize) -> Result<Self> {
        let have = self.base.omega.len();
        if n == 0 || n > have {
            return Err(Error::Invalid(format!(
                "{n} modes requested; the modal basis has {have}"
            )));
        }
        let sub = |a: &Mat<f64>| Mat::from_fn(n, n, |i, j| a[(i, j)]);
        let cols = |a: &Mat<f64>| Mat::from_fn(a.nrows(), n, |i, j| a[(i, j)]);
        Ok(Self {
            girder: self.girder.clone(),
            base: ModalBase {
                omega: self.base.omega[..n].to_vec(),
                phi: cols(&self.base.phi),
                phi_local: cols(&self.base.phi_local),
                structural: ModalMatrices {
                    m: sub(&self.base.structural.m),
                    c: sub(&self.base.structural.c),
                    k: sub(&self.base.structural.k),
                },
            },
            hydro: self
                .hydro
                .as_ref()
                .map(|h| std::sync::Arc::new(h.truncated(n))),
        })
    }
}

/// The Bjørnafjord model and its modes, computed once per run and shared by every
/// direction, storm and case.
#[derive(Clone, Debug)]
pub struct BridgeBase {
    /// The structural model (thesis Ch. 4, calibrated added mass).
    pub model: BridgeModel,
    /// Its first modes.
    pub modes: Modes,
    /// Rayleigh damping (eq. 196: 0.5 % at 120 s and 2 s).
    pub rayleigh: Rayleigh,
}

impl BridgeBase {
    /// The thesis' model with its first `n_modes` modes; more modes than the model has free
    /// DOFs is an error.
    pub fn thesis(n_modes: usize) -> Result<Self> {
        if n_modes == 0 {
            return Err(Error::Invalid("--modes must be at least 1".into()));
        }
        let model = BridgeModel::thesis()?;
        let modes = model.modes(n_modes)?;
        Ok(Self {
            model,
            modes,
            rayleigh: Rayleigh::thesis(),
        })
    }
    /// The response problem with the pontoon potential damping `hydro`.
    pub fn problem(&self, hydro: HydroDamping) -> Result<ResponseProblem> {
        ResponseProblem::from_bridge(&self.model, &self.modes, &self.rayleigh, hydro)
    }

    /// The thesis' model with its first `n_modes` modes under the hydrodynamics `hm`: the
    /// calibrated constant added mass ([`Self::thesis`]) or, with a database, its full 6 × 6
    /// added mass at the author's fixed periods in every pontoon
    /// ([`crate::bridge::BridgeModel::replace_pontoon_added_mass`]).
    pub fn with_hydro(n_modes: usize, hm: &hydro::HydroModel) -> Result<Self> {
        let Some(db) = hm.database() else {
            return Self::thesis(n_modes);
        };
        if n_modes == 0 {
            return Err(Error::Invalid("--modes must be at least 1".into()));
        }
        let mut model = BridgeModel::thesis()?;
        db.check_nodes(&pontoon_keys(&model)).map_err(Error::from)?;
        let (a_fixed, _) = db.fixed_periods().map_err(Error::from)?;
        model
            .replace_pontoon_added_mass(&a_fixed, &format!("{} at the fixed periods", db.source))?;
        let modes = model.modes(n_modes)?;
        Ok(Self {
            model,
            modes,
            rayleigh: Rayleigh::thesis(),
        })
    }

    /// The response problem under `hm` (the base must have been built with the same `hm`).
    pub fn problem_with(&self, hm: &hydro::HydroModel) -> Result<ResponseProblem> {
        ResponseProblem::from_bridge_with(&self.model, &self.modes, &self.rayleigh, hm)
    }

    /// [`Self::problem_with`] with the modal pontoon damping `extra`
    /// ([`ResponseProblem::from_bridge_with_damping`]).
    pub fn problem_with_damping(
        &self,
        hm: &hydro::HydroModel,
        extra: HydroDamping,
    ) -> Result<ResponseProblem> {
        ResponseProblem::from_bridge_with_damping(
            &self.model,
            &self.modes,
            &self.rayleigh,
            hm,
            Some(extra),
        )
    }
}

/// The pontoon nodes of `model` with their axes: (node id, frame), the keys a hydrodynamic
/// database keyed by node is checked against
/// ([`crate::bridge::hydro_db::HydroDatabase::check_nodes`]).
pub fn pontoon_keys(model: &BridgeModel) -> Vec<(usize, Matrix3<f64>)> {
    let g = &model.geometry;
    (0..g.n_pontoons())
        .map(|q| (g.pontoon_node_index(q), g.pontoon_frames[q]))
        .collect()
}

/// $`\operatorname{blk}(R_n)\Phi_n`$ for every node: the mode rows in the nodal frames.
pub fn local_rows(frames: &[Matrix3<f64>], phi: &Mat<f64>) -> Mat<f64> {
    let n = phi.ncols();
    let mut out = Mat::<f64>::zeros(phi.nrows(), n);
    for (node, r) in frames.iter().enumerate() {
        for k in 0..n {
            for off in [0usize, 3] {
                let v = Vector3::new(
                    phi[(6 * node + off, k)],
                    phi[(6 * node + off + 1, k)],
                    phi[(6 * node + off + 2, k)],
                );
                let w = r * v;
                for i in 0..3 {
                    out[(6 * node + off + i, k)] = w[i];
                }
            }
        }
    }
    out
}

/// Modal coupling.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Coupling {
    /// Full modal matrices (the thesis' CQC).
    Cqc,
    /// Diagonal modal matrices only.
    Srss,
}

/// Everything of a run but the direction.
#[derive(Clone, Debug)]
pub struct RunConfig {
    /// The wind.
    pub wind: WindParams,
    /// θ_G, the inclination of the mean wind (rad; 0 = horizontal).
    pub inclination: f64,
    /// The frequency grid.
    pub grid: FrequencyGrid,
    /// Refuse a grid that does not resolve the first mode (§ 9).
    pub check_grid: bool,
    /// Modal coupling.
    pub coupling: Coupling,
    /// Girder nodes whose local auto-spectra are wanted.
    pub spectra_nodes: Vec<usize>,
    /// Compute a direction whose aeroelastic system is past flutter or divergence
    /// (`--allow-unstable`; its [`DirectionResult::stability`] says so) instead of refusing
    /// it ([`guard`]).
    pub allow_unstable: bool,
}

/// The response to one mean wind direction.
#[derive(Clone, Debug)]
pub struct DirectionResult {
    /// The cardinal direction (deg).
    pub direction: f64,
    /// β_G (deg).
    pub beta_g: f64,
    /// Per element: (β_e, θ_e, γ_e) in degrees.
    pub element_angles: Vec<[f64; 3]>,
    /// Per element: the mean aerodynamic force per unit length in Gs.
    pub mean_force_gs: Vec<[f64; 6]>,
    /// The elements the formulation flags, by flag id (e.g. `in_band`: the elements inside
    /// the ±90° band of the 2D formulations, where their band rule replaces the thesis'
    /// linearisation; [`crate::formulation::Flag`]).
    pub element_flags: std::collections::BTreeMap<&'static str, Vec<usize>>,
    /// σ per girder node, local nodal axes: x, y, z (m), rx, ry, rz (rad).
    pub sigma: Vec<[f64; 6]>,
    /// Modal damping ratios $`\tilde C_{kk}/(2\sqrt{\tilde K_{kk}\tilde M_{kk}})`$, aerodynamics included.
    pub zeta: Vec<f64>,
    /// $`\Sigma_\eta`$ (n × n).
    pub sigma_eta: Mat<f64>,
    /// The modal matrices of the run (aerodynamics included).
    pub modal: ModalMatrices,
    /// Local auto-spectra at the requested nodes: (node, 6 DOFs × bins).
    pub spectra: Vec<(usize, [Vec<f64>; 6])>,
    /// How many elements read the coefficient model outside its data domain (issue 16);
    /// `None` when the model carries no domain.
    pub elements_outside_data_domain: Option<usize>,
    /// The stability guard's finding for the integrated system ([`guard`]): `unstable`
    /// only when the run allowed it.
    pub stability: guard::StabilityMargin,
}

impl DirectionResult {
    /// Max σ along the girder per DOF, with the node where it occurs.
    pub fn max_sigma(&self) -> [(f64, usize); 6] {
        std::array::from_fn(|d| {
            let mut best = (0.0, 0);
            for (n, s) in self.sigma.iter().enumerate() {
                if s[d] > best.0 {
                    best = (s[d], n);
                }
            }
            best
        })
    }
}

/// The per-direction aerodynamic assembly: nodal loads, modal loads and aeroelastic
/// modal matrices.
#[derive(Clone, Debug)]
pub struct Assembled {
    /// Per element matrices.
    pub elements: Vec<ElementMatrices>,
    /// Lumped nodal loads $`P_n`$ (Gs rows, Gw columns).
    pub nodal_loads: Vec<Matrix6x3<f64>>,
    /// $`\Phi_g^TK_{Ae}^G\Phi_g`$.
    pub k_ae: Mat<f64>,
    /// $`\Phi_g^TC_{Ae}^G\Phi_g`$.
    pub c_ae: Mat<f64>,
    /// The wind load (projections and decay distances).
    pub load: WindLoad,
}

/// Steps 1–4 for one direction given by its global wind axes `t_gs_gw`.
pub fn assemble(
    problem: &ResponseProblem,
    aero: &Aero,
    wind: &WindParams,
    t_gs_gw: &Matrix3<f64>,
) -> Result<Assembled> {
    aero.variant.check_pair(aero.formulation)?;
    wind.validate()?;
    let gd = &problem.girder;
    let ng = gd.nodes.len();
    let n = problem.base.phi.ncols();
    if problem.base.phi.nrows() != 6 * ng {
        return Err(Error::Invalid(format!(
            "the modal basis has {} rows for {ng} girder nodes (6 per node)",
            problem.base.phi.nrows()
        )));
    }
    let mut elements = Vec::with_capacity(gd.elements.len());
    let mut nodal_loads = vec![Matrix6x3::<f64>::zeros(); ng];
    let mut nodal_k = vec![Matrix6::<f64>::zeros(); ng];
    let mut nodal_c = vec![Matrix6::<f64>::zeros(); ng];
    for (i, e) in gd.elements.iter().enumerate() {
        let m = element_matrices(&e.frame, e.length, t_gs_gw, wind.u, aero).map_err(|err| {
            Error::Invalid(format!(
                "girder element {i} (nodes {}–{}): {err}",
                e.nodes[0], e.nodes[1]
            ))
        })?;
        for &node in &e.nodes {
            if node >= ng {
                return Err(Error::Invalid(format!(
                    "girder element {i} names node {node} of {ng}"
                )));
            }
            nodal_loads[node] += m.p * 0.5;
            nodal_k[node] += m.k_ae * 0.5;
            nodal_c[node] += m.c_ae * 0.5;
        }
        elements.push(m);
    }
    let phi = &problem.base.phi;
    let loaded = loaded_nodes(phi);
    let nl = loaded.len();
    let g: [Mat<f64>; 3] = std::array::from_fn(|c| {
        Mat::from_fn(n, nl, |k, j| {
            let node = loaded[j];
            (0..6)
                .map(|d| phi[(6 * node + d, k)] * nodal_loads[node][(d, c)])
                .sum()
        })
    });
    let xi: Vec<Vector3<f64>> = loaded
        .iter()
        .map(|&node| t_gs_gw.transpose() * gd.nodes[node])
        .collect();
    let dd = wind.decay_distances(&xi);
    let d: [Mat<f64>; 3] = std::array::from_fn(|c| Mat::from_fn(nl, nl, |i, j| dd[c][i * nl + j]));
    Ok(Assembled {
        k_ae: project_nodal(phi, &loaded, &nodal_k),
        c_ae: project_nodal(phi, &loaded, &nodal_c),
        elements,
        nodal_loads,
        load: WindLoad { g, d, wind: *wind },
    })
}

/// The girder nodes that some mode moves (rows of Φ not all zero).
pub fn loaded_nodes(phi: &Mat<f64>) -> Vec<usize> {
    let n = phi.ncols();
    (0..phi.nrows() / 6)
        .filter(|&node| (0..6).any(|d| (0..n).any(|k| phi[(6 * node + d, k)] != 0.0)))
        .collect()
}

/// $`\Phi^T\,\mathrm{blk}(B_i)\,\Phi`$ of per-node 6 × 6 blocks over the `loaded` nodes (eqs 173–174
/// projected on the modes).
pub fn project_nodal(phi: &Mat<f64>, loaded: &[usize], blocks: &[Matrix6<f64>]) -> Mat<f64> {
    let n = phi.ncols();
    let mut out = Mat::<f64>::zeros(n, n);
    let mut pn = Mat::<f64>::zeros(6, n);
    let mut kp = Mat::<f64>::zeros(6, n);
    for &node in loaded {
        if blocks[node].iter().all(|x| *x == 0.0) {
            continue;
        }
        for k in 0..n {
            for dof in 0..6 {
                pn[(dof, k)] = phi[(6 * node + dof, k)];
            }
        }
        let b = Mat::from_fn(6, 6, |i, j| blocks[node][(i, j)]);
        matmul(
            kp.as_mut(),
            Accum::Replace,
            b.as_ref(),
            pn.as_ref(),
            1.0,
            Par::Seq,
        );
        matmul(
            out.as_mut(),
            Accum::Add,
            pn.transpose(),
            kp.as_ref(),
            1.0,
            Par::Seq,
        );
    }
    out
}

/// The modal matrices of a run: structural plus aeroelastic, full or diagonal.
pub fn modal_matrices(
    problem: &ResponseProblem,
    asm: &Assembled,
    coupling: Coupling,
) -> ModalMatrices {
    let s = &problem.base.structural;
    let n = s.n();
    let m = ModalMatrices {
        m: s.m.clone(),
        c: Mat::from_fn(n, n, |i, j| s.c[(i, j)] + asm.c_ae[(i, j)]),
        k: Mat::from_fn(n, n, |i, j| s.k[(i, j)] + asm.k_ae[(i, j)]),
    };
    match coupling {
        Coupling::Cqc => m,
        Coupling::Srss => m.diagonal_only(),
    }
}

/// The damping ratio of each mode from its diagonal entries.
pub fn damping_ratios(m: &ModalMatrices) -> Vec<f64> {
    (0..m.n())
        .map(|k| m.c[(k, k)] / (2.0 * (m.k[(k, k)] * m.m[(k, k)]).max(0.0).sqrt()))
        .collect()
}

/// The elements of an assembly the formulation flags, by flag id.
pub fn element_flags(
    elements: &[ElementMatrices],
) -> std::collections::BTreeMap<&'static str, Vec<usize>> {
    let mut out: std::collections::BTreeMap<&'static str, Vec<usize>> =
        std::collections::BTreeMap::new();
    for (i, e) in elements.iter().enumerate() {
        for id in &e.flags {
            out.entry(*id).or_default().push(i);
        }
    }
    out
}

/// The response to the mean wind from the cardinal direction `direction` (deg).
pub fn run_direction(
    problem: &ResponseProblem,
    aero: &Aero,
    cfg: &RunConfig,
    direction: f64,
) -> Result<DirectionResult> {
    let beta_g = wind::cardinal_to_beta_g(direction)?;
    crate::error::finite("inclination", cfg.inclination)?;
    if cfg.inclination.abs() >= std::f64::consts::FRAC_PI_2 {
        return Err(Error::ThetaOutOfRange {
            theta_deg: cfg.inclination.to_degrees(),
        });
    }
    let t = wind::t_gs_gw(beta_g.to_radians(), cfg.inclination);
    let asm = assemble(problem, aero, &cfg.wind, &t)?;
    let modal = modal_matrices(problem, &asm, cfg.coupling);
    let structural = match cfg.coupling {
        Coupling::Cqc => problem.base.structural.clone(),
        Coupling::Srss => problem.base.structural.diagonal_only(),
    };
    let stability = match &problem.hydro {
        None => guard::check(&modal, &structural, cfg.wind.u)?,
        Some(h) => {
            h.check_covers(&cfg.grid.f)?;
            guard::check_frequency_dependent(&modal, &structural, cfg.wind.u, h)?
        }
    };
    if stability.status == guard::GuardStatus::Unstable && !cfg.allow_unstable {
        return Err(guard::refusal(
            &format!("direction {direction}°"),
            &stability,
        ));
    }
    let zeta = damping_ratios(&modal);
    if cfg.check_grid {
        let f1 = (modal.k[(0, 0)] / modal.m[(0, 0)]).max(0.0).sqrt() / std::f64::consts::TAU;
        cfg.grid.check_resolves(f1, zeta[0])?;
    }
    let ng = problem.girder.nodes.len();
    for &node in &cfg.spectra_nodes {
        if node >= ng {
            return Err(Error::Invalid(format!(
                "spectra node {node} is not a girder node (0..{})",
                ng - 1
            )));
        }
    }
    let n = modal.n();
    let rows = if cfg.spectra_nodes.is_empty() {
        None
    } else {
        let pl = &problem.base.phi_local;
        Some(Mat::from_fn(6 * cfg.spectra_nodes.len(), n, |r, k| {
            pl[(6 * cfg.spectra_nodes[r / 6] + r % 6, k)]
        }))
    };
    let load = |f: f64, out: &mut Mat<f64>| asm.load.fill(f, out);
    let res = solve::integrate_with(
        &modal,
        problem.hydro.as_deref(),
        &cfg.grid,
        &load,
        rows.as_ref().map(|r| r.as_ref()),
    )?;
    let s = solve::sigma_rows(problem.base.phi_local.as_ref(), res.sigma_eta.as_ref());
    let sigma = (0..ng)
        .map(|node| std::array::from_fn(|d| s[6 * node + d]))
        .collect();
    let spectra = match res.spectra {
        None => Vec::new(),
        Some(sp) => cfg
            .spectra_nodes
            .iter()
            .enumerate()
            .map(|(i, &node)| {
                (
                    node,
                    std::array::from_fn(|d| (0..sp.ncols()).map(|k| sp[(6 * i + d, k)]).collect()),
                )
            })
            .collect(),
    };
    let outside = asm
        .elements
        .iter()
        .map(|e| e.in_data_domain)
        .try_fold(0usize, |n, inside| inside.map(|i| n + usize::from(!i)));
    Ok(DirectionResult {
        elements_outside_data_domain: outside,
        direction,
        beta_g,
        element_angles: asm
            .elements
            .iter()
            .map(|e| {
                [
                    e.wind.wind.beta().to_degrees(),
                    e.wind.wind.theta().to_degrees(),
                    e.wind.gamma.to_degrees(),
                ]
            })
            .collect(),
        mean_force_gs: asm
            .elements
            .iter()
            .map(|e| std::array::from_fn(|i| e.mean_force_gs[i]))
            .collect(),
        element_flags: element_flags(&asm.elements),
        sigma,
        zeta,
        sigma_eta: res.sigma_eta,
        modal,
        spectra,
        stability,
    })
}
