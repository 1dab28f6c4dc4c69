//! The stability of the bridge for one mean wind direction: the quasi-steady problem of
//! the direction ([`super::qs::QsProblem::from_response`]) and its first instability
//! ([`super::track::critical`]).

use super::derivatives::{ls_matrices, DerivativeSource};
use super::pk::FdProblem;
use super::qs::QsProblem;
use super::track::{critical, SearchOptions, Stability};
use crate::error::Result;
use crate::frames::block6;
use crate::response::element::element_wind;
use crate::response::{loaded_nodes, project_nodal, Aero, ModalMatrices, ResponseProblem};
use crate::setting::Section;
use crate::wind::{self, TABLE12};
use faer::Mat;

/// The result for one direction.
#[derive(Clone, Debug)]
pub struct DirectionStability {
    /// The cardinal direction the wind comes from (deg).
    pub direction: f64,
    /// β_G (deg).
    pub beta_g: f64,
    /// The first instability, or stable up to U_max.
    pub stability: Stability,
    /// The quasi-steady problem of the direction (for the damping trace).
    pub qs: QsProblem,
    /// With frequency-dependent pontoon hydrodynamics: the p-k search (its least damping
    /// curve and why it stopped, if it did), which replaces the trace of `qs`.
    pub hydro_pk: Option<crate::response::guard::FdSearch>,
}

/// The quasi-steady problem of the horizontal mean wind from the cardinal direction
/// `direction` (deg).
pub fn direction_problem(
    problem: &ResponseProblem,
    aero: &Aero,
    direction: f64,
) -> Result<(f64, QsProblem)> {
    let beta_g = wind::cardinal_to_beta_g(direction)?;
    let t = wind::t_gs_gw(beta_g.to_radians(), 0.0);
    Ok((
        beta_g,
        QsProblem::from_response(problem, aero, &TABLE12, &t)?,
    ))
}

/// The first instability for the horizontal mean wind from `direction` (deg): the mode
/// tracking of [`critical`], or with frequency-dependent pontoon hydrodynamics in the problem
/// the p-k scan of [`crate::response::guard::fd_critical`].
pub fn analyse_direction(
    problem: &ResponseProblem,
    aero: &Aero,
    direction: f64,
    opt: &SearchOptions,
) -> Result<DirectionStability> {
    let (beta_g, qs) = direction_problem(problem, aero, direction)?;
    let (stability, hydro_pk) = match problem.hydro.as_deref() {
        None => (critical(&qs, opt)?, None),
        Some(h) => {
            let s = crate::response::guard::fd_critical(&qs, h, opt)?;
            (s.stability.clone(), Some(s))
        }
    };
    Ok(DirectionStability {
        direction,
        beta_g,
        stability,
        qs,
        hydro_pk,
    })
}

/// One girder element of the frequency-dependent bridge problem: its frame, length, nodes
/// and mean-wind yaw.
#[derive(Clone, Debug)]
struct FdElement {
    /// $`T_{GsLs}`$ as a 6 × 6 block.
    t: nalgebra::Matrix6<f64>,
    length: f64,
    nodes: [usize; 2],
    beta: f64,
}

/// The bridge with frequency-dependent derivatives for one mean wind direction (issue 15
/// item 1): each element's derivatives at its own yaw β_e and at $`K = B\omega/U`$, laid out in
/// its Ls by eqs 107–108 ([`super::derivatives::ls_matrices`]), turned to Gs,
/// $`K_{Ae,e} = -L_e\,T\,A_{\Delta,Ls}T^T`$, $`C_{Ae,e} = -L_e\,T\,A_{\dot\Delta,Ls}T^T`$ (as the
/// quasi-steady `3dof-*` variants), lumped to the nodes and projected on the modes.
pub struct FdBridge<'a> {
    problem: &'a ResponseProblem,
    source: &'a dyn DerivativeSource,
    section: Section,
    elements: Vec<FdElement>,
    loaded: Vec<usize>,
    /// The cardinal direction (deg) and β_G (deg).
    pub direction: f64,
    /// β_G (deg).
    pub beta_g: f64,
}

impl<'a> FdBridge<'a> {
    /// The problem for the horizontal mean wind from `direction` (deg).
    pub fn new(
        problem: &'a ResponseProblem,
        source: &'a dyn DerivativeSource,
        section: Section,
        direction: f64,
    ) -> Result<Self> {
        let beta_g = wind::cardinal_to_beta_g(direction)?;
        let t_gs_gw = wind::t_gs_gw(beta_g.to_radians(), 0.0);
        let elements = problem
            .girder
            .elements
            .iter()
            .map(|e| {
                let ew = element_wind(&e.frame, &t_gs_gw, 1.0)?;
                Ok(FdElement {
                    t: block6(&e.frame.transpose()),
                    length: e.length,
                    nodes: e.nodes,
                    beta: ew.wind.beta(),
                })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Self {
            problem,
            source,
            section,
            elements,
            loaded: loaded_nodes(&problem.base.phi),
            direction,
            beta_g,
        })
    }

    /// The range of the elements' yaw β_e (deg).
    pub fn beta_range(&self) -> (f64, f64) {
        self.elements
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), e| {
                (a.min(e.beta.to_degrees()), b.max(e.beta.to_degrees()))
            })
    }

    fn assemble(
        &self,
        x_of: impl Fn(f64) -> Result<[f64; 18]>,
        kk: f64,
        u: f64,
    ) -> Result<(Mat<f64>, Mat<f64>)> {
        let ng = self.problem.girder.nodes.len();
        let mut nk = vec![nalgebra::Matrix6::<f64>::zeros(); ng];
        let mut nc = vec![nalgebra::Matrix6::<f64>::zeros(); ng];
        // a yaw-independent source differs only by the wind side (the sign of cos β)
        let shared = if self.source.yaw_dependent() {
            None
        } else {
            Some((x_of(0.0)?, x_of(std::f64::consts::PI)?))
        };
        for e in &self.elements {
            let x = match shared {
                Some((front, back)) => {
                    if e.beta.cos() < -1e-12 {
                        back
                    } else {
                        front
                    }
                }
                None => x_of(e.beta)?,
            };
            let (ad, add) = ls_matrices(&x, kk, self.section, u)?;
            let ke = -(e.t * ad * e.t.transpose()) * e.length;
            let ce = -(e.t * add * e.t.transpose()) * e.length;
            for &node in &e.nodes {
                nk[node] += ke * 0.5;
                nc[node] += ce * 0.5;
            }
        }
        let phi = &self.problem.base.phi;
        Ok((
            project_nodal(phi, &self.loaded, &nk),
            project_nodal(phi, &self.loaded, &nc),
        ))
    }
}

impl FdProblem for FdBridge<'_> {
    fn structural(&self) -> &ModalMatrices {
        &self.problem.base.structural
    }
    fn width(&self) -> f64 {
        self.section.b()
    }
    fn source(&self) -> &dyn DerivativeSource {
        self.source
    }
    fn aero(&self, u: f64, omega: f64) -> Result<(Mat<f64>, Mat<f64>)> {
        let kk = self.section.b() * omega / u;
        self.assemble(|beta| self.source.at(beta, kk), kk, u)
    }
    fn aero_steady(&self, u: f64) -> Result<Mat<f64>> {
        Ok(self.assemble(|beta| self.source.steady(beta), 1.0, u)?.0)
    }
}

/// The first instability for the horizontal mean wind from `direction` (deg) with
/// frequency-dependent derivatives, by the p-k iteration ([`super::pk::pk_critical`]).
pub fn analyse_direction_fd(
    problem: &ResponseProblem,
    source: &dyn DerivativeSource,
    section: Section,
    direction: f64,
    opt: &SearchOptions,
) -> Result<(f64, super::pk::PkStability)> {
    let fd = FdBridge::new(problem, source, section, direction)?;
    Ok((fd.beta_g, super::pk::pk_critical(&fd, opt)?))
}
