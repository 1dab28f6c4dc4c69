//! No response past instability (issue 22 item 2; `derivations/response.md` § 17).
//!
//! The frequency-domain integral of $`|\tilde H|^2`$ hardly notices the sign of a small modal
//! damping: a system past its flutter speed still gives a finite, plausible-looking σ. So
//! every direction (and every storm) checks the system it is about to integrate,
//! ```math
//! \begin{aligned}
//! &\tilde M\ddot q + \bigl(\tilde C_s + \tilde C_{Ae}(U)\bigr)\dot q \\
//! &\quad + \bigl(\tilde K_s + \tilde K_{Ae}(U)\bigr)q = 0,
//! \end{aligned}
//! ```
//! by the roots of its state-space eigenproblem ([`crate::modal::eigen`]), before the
//! integration:
//!
//! * **unstable**: a root with $`\operatorname{Re}\lambda \ge 0`$ (total damping ratio
//!   ζ ≤ 0; divergence is the real root through zero) — the direction is refused, unless the
//!   run allows it, and then every output flags it;
//! * **near**: the least damped root has ζ < [`MIN_TOTAL_DAMPING`] (0.5 %), or the system
//!   becomes unstable on the quasi-steady ray $`\tilde K_s + (U'/U)^2\tilde K_{Ae}(U)`$,
//!   $`\tilde C_s + (U'/U)\tilde C_{Ae}(U)`$ at some $`U' \le U/`$[`NEAR_SPEED_RATIO`] (i.e.
//!   $`U > 0.85\,U_{cr}`$), sampled at [`RAY_SAMPLES`] speeds — flagged;
//! * **stable** otherwise.
//!
//! For a refused direction, or one flagged because the ray crosses before $`U/0.85`$, the
//! critical speed is the stability module's: the mode tracking and bisection of
//! [`crate::modal::track::critical`] on the same ray, searched up to $`U/0.85`$. A direction
//! flagged for its low damping alone is stable at the sampled speeds up to $`U/0.85`$ and
//! gets no search (it costs ~40 eigensolutions; the sampled check costs
//! 1 + [`RAY_SAMPLES`]). The ray is the quasi-steady
//! scaling $`\tilde K_{Ae} \propto U^2`$, $`\tilde C_{Ae} \propto U`$, which every
//! formulation of the response has (`stability::qs` checks it).

use super::hydro::ModalHydro;
use crate::error::{Error, Result};
use crate::modal::eigen::{damping_ratio, state_eigen, state_eigenvalues, Root};
use crate::modal::track::{critical, Kind, SearchOptions, Stability};
use crate::modal::{ModalMatrices, QsProblem};
use faer::c64;
use faer::linalg::solvers::Solve;
use faer::Mat;

/// A direction is flagged when its mean speed exceeds this fraction of the critical speed.
pub const NEAR_SPEED_RATIO: f64 = 0.85;

/// A direction is flagged when its least damped root has a total damping ratio below this.
pub const MIN_TOTAL_DAMPING: f64 = 0.005;

/// Speeds sampled on the ray $`(U, U/0.85]`$ by the cheap check (equally spaced, the last at
/// $`U/0.85`$).
pub const RAY_SAMPLES: usize = 3;

/// The guard's verdict.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum GuardStatus {
    /// Stable with margin.
    Stable,
    /// Stable at U, but within the margin (U > 0.85 U_cr, or a root with ζ < 0.5 %).
    Near,
    /// Past flutter or divergence at U.
    Unstable,
}

impl GuardStatus {
    /// `stable` / `near` / `unstable`.
    pub fn label(self) -> &'static str {
        match self {
            GuardStatus::Stable => "stable",
            GuardStatus::Near => "near",
            GuardStatus::Unstable => "unstable",
        }
    }
}

/// The critical speed found by the stability module's search on the run's ray.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct CriticalSpeed {
    /// $`U_{cr}`$ (m/s at the girder).
    pub u: f64,
    /// Flutter or divergence.
    pub kind: Kind,
    /// The crossing root's dominant mode (1-based).
    pub mode: usize,
    /// Its frequency (Hz; 0 for divergence).
    pub frequency_hz: f64,
}

/// What the guard found for one direction or storm.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct StabilityMargin {
    /// The verdict.
    pub status: GuardStatus,
    /// The run's mean wind speed at the girder (m/s).
    pub u: f64,
    /// The least damped root at U: its total damping ratio (≤ 0 when unstable).
    pub min_zeta: f64,
    /// Its frequency $`|\operatorname{Im}\lambda|/2\pi`$ (Hz).
    pub min_zeta_frequency_hz: f64,
    /// Its dominant mode (1-based).
    pub min_zeta_mode: usize,
    /// The lowest sampled speed of the ray in (U, U/0.85] where a root is unstable.
    pub unstable_on_ray_at: Option<f64>,
    /// The critical speed (searched only when the system is unstable at U or on the sampled
    /// ray; `None` when the search found none up to its limit, or was not run).
    pub critical: Option<CriticalSpeed>,
    /// The search limit when the search ran (m/s).
    pub searched_to: Option<f64>,
}

impl StabilityMargin {
    /// One line for summaries and errors.
    pub fn describe(&self) -> String {
        let mut s = format!(
            "{}: least damped root mode {} at {:.4} Hz, total damping ratio {:.3} % at U = {:.2} m/s",
            self.status.label(),
            self.min_zeta_mode,
            self.min_zeta_frequency_hz,
            100.0 * self.min_zeta,
            self.u
        );
        match (&self.critical, self.searched_to) {
            (Some(c), _) => s.push_str(&format!(
                "; critical speed {:.2} m/s ({} of mode {}, {:.4} Hz; U/U_cr = {:.2})",
                c.u,
                c.kind.label(),
                c.mode,
                c.frequency_hz,
                self.u / c.u
            )),
            (None, Some(lim)) => s.push_str(&format!(
                "; no critical speed up to {lim:.2} m/s on the ray"
            )),
            (None, None) => {}
        }
        if let Some(u) = self.unstable_on_ray_at {
            s.push_str(&format!("; unstable on the ray at {u:.2} m/s"));
        }
        s
    }
}

/// The least damped root of `roots`: (ζ, root).
fn least_damped(roots: &[Root]) -> Option<(f64, &Root)> {
    roots
        .iter()
        .map(|r| (r.zeta(), r))
        .min_by(|a, b| a.0.total_cmp(&b.0))
}

/// The quasi-steady ray through the run: structural `base`, and the aeroelastic part
/// `run − base` at speed `u` scaled as $`U^2`$ (stiffness) and $`U`$ (damping).
pub fn ray(run: &ModalMatrices, base: &ModalMatrices, u: f64) -> Result<QsProblem> {
    let n = run.n();
    QsProblem::new(
        base.m.clone(),
        base.c.clone(),
        base.k.clone(),
        Mat::from_fn(n, n, |i, j| (run.c[(i, j)] - base.c[(i, j)]) / u),
        Mat::from_fn(n, n, |i, j| (run.k[(i, j)] - base.k[(i, j)]) / (u * u)),
    )
}

/// The guard for the system `run` = structural `base` + the aeroelastic part at speed `u`
/// (`run.k − base.k ∝ U²`, `run.c − base.c ∝ U` along the ray).
pub fn check(run: &ModalMatrices, base: &ModalMatrices, u: f64) -> Result<StabilityMargin> {
    if !(u.is_finite() && u > 0.0) {
        return Err(Error::NonPositive {
            name: "stability guard: mean wind speed",
            value: u,
        });
    }
    let n = run.n();
    if base.n() != n {
        return Err(Error::Invalid(format!(
            "stability guard: the structural system has {} modes, the run {n}",
            base.n()
        )));
    }
    let roots = state_eigen(run)?;
    let (min_zeta, worst) = least_damped(&roots)
        .ok_or_else(|| Error::Invalid("stability guard: a system without modes".into()))?;
    let qs = ray(run, base, u)?;
    let mut margin = StabilityMargin {
        status: GuardStatus::Stable,
        u,
        min_zeta,
        min_zeta_frequency_hz: worst.frequency_hz(),
        min_zeta_mode: worst.dominant().0 + 1,
        unstable_on_ray_at: None,
        critical: None,
        searched_to: None,
    };
    if min_zeta <= 0.0 {
        margin.status = GuardStatus::Unstable;
    } else {
        let top = u / NEAR_SPEED_RATIO;
        for s in 1..=RAY_SAMPLES {
            let us = u + (top - u) * s as f64 / RAY_SAMPLES as f64;
            let ev = state_eigenvalues(&qs.at(us))?;
            if ev.iter().any(|&l| damping_ratio(l) <= 0.0) {
                margin.unstable_on_ray_at = Some(us);
                break;
            }
        }
        if margin.unstable_on_ray_at.is_some() || min_zeta < MIN_TOTAL_DAMPING {
            margin.status = GuardStatus::Near;
        }
    }
    if margin.status == GuardStatus::Unstable || margin.unstable_on_ray_at.is_some() {
        let limit = u / NEAR_SPEED_RATIO;
        let opt = SearchOptions {
            u_max: limit,
            du: 1.0,
            u_tol: 1e-3,
        };
        margin.searched_to = Some(limit);
        if let Stability::Unstable(c) = critical(&qs, &opt)? {
            margin.critical = Some(CriticalSpeed {
                u: c.u,
                kind: c.kind,
                mode: c.root.dominant().0 + 1,
                frequency_hz: c.frequency_hz(),
            });
        }
    }
    Ok(margin)
}

/// The refusal of an unstable direction or storm `what` (e.g. `direction 280°`).
pub fn refusal(what: &str, m: &StabilityMargin) -> Error {
    Error::Unstable {
        what: what.to_string(),
        detail: m.describe(),
    }
}

/// Roots with a total damping ratio below this in the start system are refined by the p-k
/// iteration of [`check_frequency_dependent`].
pub const ZETA_REFINE: f64 = 0.05;

/// The iteration of one root of $`T(\lambda) = \lambda^2\tilde M(\omega) + \lambda\tilde C(\omega) + \tilde K`$
/// with the frequency-dependent matrices frozen at $`\omega = |\operatorname{Im}\lambda|`$ at each
/// step (p-k): Newton's method on the nonlinear eigenproblem by inverse iteration (Ruhe),
/// $`u = T(\lambda)^{-1}T'(\lambda)x`$, $`\lambda \leftarrow \lambda - x^Hx/x^Hu`$,
/// $`x \leftarrow u/\|u\|`$, from a root of the start system.
fn refine_root(
    run: &ModalMatrices,
    hydro: &ModalHydro,
    lambda0: c64,
    x0: &[c64],
) -> Result<Option<c64>> {
    let n = run.n();
    let (w_lo, w_hi) = hydro.db.range();
    let mut lambda = lambda0;
    let mut x: Vec<c64> = x0.to_vec();
    let mut dm = Mat::<f64>::zeros(n, n);
    let mut dc = Mat::<f64>::zeros(n, n);
    for _ in 0..PK_MAX_ITER {
        if damping_ratio(lambda) > PK_OVERDAMPED {
            // heavily damped (towards a real pair): stable by a wide margin, and its
            // frequency may leave the table; as the stability module's p-k drops such branches
            return Ok(Some(lambda));
        }
        let w = lambda.im.abs();
        if !(w >= w_lo && w <= w_hi) {
            // the root's frequency leaves the database: not extrapolated (the caller judges
            // the root on the start system)
            return Ok(None);
        }
        dm.fill(0.0);
        dc.fill(0.0);
        hydro.add_at(w, &mut dm, &mut dc)?;
        let l2 = lambda * lambda;
        let t = Mat::<c64>::from_fn(n, n, |i, j| {
            let m = run.m[(i, j)] + dm[(i, j)];
            let c = run.c[(i, j)] + dc[(i, j)];
            l2 * m + lambda * c + c64::new(run.k[(i, j)], 0.0)
        });
        let tp = Mat::<c64>::from_fn(n, n, |i, j| {
            let m = run.m[(i, j)] + dm[(i, j)];
            let c = run.c[(i, j)] + dc[(i, j)];
            lambda * m * 2.0 + c64::new(c, 0.0)
        });
        let rhs = Mat::<c64>::from_fn(n, 1, |i, _| (0..n).map(|j| tp[(i, j)] * x[j]).sum());
        let u = t.partial_piv_lu().solve(&rhs);
        let xu: c64 = (0..n).map(|i| x[i].conj() * u[(i, 0)]).sum();
        let xx: f64 = x.iter().map(|v| v.norm_sqr()).sum();
        if !(xu.re.is_finite() && xu.im.is_finite()) || xu.norm() == 0.0 {
            break; // T(λ) singular: λ is a root to working precision
        }
        let step = c64::new(xx, 0.0) / xu;
        lambda -= step;
        let nu: f64 = (0..n).map(|i| u[(i, 0)].norm_sqr()).sum::<f64>().sqrt();
        x = (0..n).map(|i| u[(i, 0)] / nu).collect();
        if step.norm() < PK_TOL * lambda.norm() {
            break;
        }
    }
    if !(lambda.re.is_finite() && lambda.im.is_finite()) {
        return Err(Error::Invalid(
            "stability guard: the p-k iteration of a root did not converge to a finite root".into(),
        ));
    }
    Ok(Some(lambda))
}

/// A root whose damping ratio exceeds this during the p-k refinement is accepted as stable
/// without further iteration (its frequency tends to 0 as it becomes over-damped).
pub const PK_OVERDAMPED: f64 = 0.3;

/// Iterations of one root's p-k refinement at most.
pub const PK_MAX_ITER: usize = 30;

/// The p-k refinement stops when the step is below this fraction of |λ|.
pub const PK_TOL: f64 = 1e-10;

/// Bisection steps of the frequency-dependent critical speed.
pub const FD_BISECTIONS: usize = 16;

/// The screening estimate of one root of the frequency-dependent system: the scalar
/// (one-sided Rayleigh) p-k problem $`x^HT(\lambda)x = 0`$ with the start system's eigenvector
/// `x` held fixed,
/// ```math
/// \lambda^2\bigl(m_0 + \textstyle\sum_{i\le j}\Delta A_{ij}(\omega)g_{ij}\bigr)
///   + \lambda\bigl(c_0 + \textstyle\sum_{i\le j}B_{ij}(\omega)g_{ij}\bigr) + k_0 = 0,
/// \qquad \omega = |\operatorname{Im}\lambda|,
/// ```
/// with $`m_0 = x^H\tilde Mx`$, $`c_0 = x^H\tilde Cx`$, $`k_0 = x^H\tilde Kx`$ and the forms
/// $`g_{ij} = x^HG_{ij}x`$ ([`ModalHydro::forms`]). Exact at the start system (where
/// $`T(\lambda_0)x = 0`$), first-order in the increments otherwise; O(n²) per root, against
/// O(n³) per step of the full refinement. `None` where the scalar iteration leaves the table
/// or does not settle (the root is then refined in full).
pub fn screen_root(
    run: &ModalMatrices,
    hydro: &ModalHydro,
    lambda0: c64,
    x: &[c64],
) -> Option<c64> {
    let n = run.n();
    let quad = |a: &Mat<f64>| -> c64 {
        (0..n)
            .map(|i| {
                let ax: c64 = (0..n).map(|j| x[j] * a[(i, j)]).sum();
                x[i].conj() * ax
            })
            .sum()
    };
    let (m0, c0, k0) = (quad(&run.m), quad(&run.c), quad(&run.k));
    let g = hydro.forms(x);
    let mut lambda = lambda0;
    for _ in 0..PK_MAX_ITER {
        if damping_ratio(lambda) > PK_OVERDAMPED {
            return Some(lambda);
        }
        let (a, b) = hydro.db.at(lambda.im.abs()).ok()?;
        let m = m0 + ModalHydro::contract(&(a - hydro.a_basis), &g);
        let c = c0 + ModalHydro::contract(&b, &g);
        let disc = (c * c - m * k0 * 4.0).sqrt();
        let r1 = (-c + disc) / (m * 2.0);
        let r2 = (-c - disc) / (m * 2.0);
        let next = if (r1 - lambda).norm() <= (r2 - lambda).norm() {
            r1
        } else {
            r2
        };
        if !(next.re.is_finite() && next.im.is_finite()) {
            return None;
        }
        let step = (next - lambda).norm();
        lambda = next;
        if step < PK_TOL * lambda.norm() {
            return Some(lambda);
        }
    }
    None
}

/// Roots whose screening estimate ([`screen_root`]) is below
/// $`2\zeta_{est,min} + `$ this (absolute damping ratio) are refined in full by p-k, as is
/// every root estimated below [`SCREEN_FLOOR`]. The relative part covers strong damping
/// increments, where the first-order estimate errs most (a synthetic frequency-independent
/// B with ζ ≈ 10 %: `tests/response_hydro.rs`).
pub const SCREEN_MARGIN: f64 = 0.01;

/// Every root whose screening estimate is below this damping ratio is refined in full, so
/// the guard's thresholds (ζ ≤ 0, ζ < [`MIN_TOTAL_DAMPING`]) are decided on refined roots.
pub const SCREEN_FLOOR: f64 = 0.02;

/// The least damped root of the frequency-dependent system `run` (the matrices of the modal
/// basis, without the increments): (ζ, λ, dominant mode 1-based).
///
/// Every root of the start system with ζ < [`ZETA_REFINE`] is a candidate. With
/// `screened`, each candidate is first estimated by [`screen_root`], and only those below
/// twice the least estimate plus [`SCREEN_MARGIN`], or below [`SCREEN_FLOOR`], are refined
/// in full by p-k; otherwise every candidate is refined in full (the reference the screening is tested
/// against: `tests/response_guard.rs`).
pub fn fd_least_damped(
    run: &ModalMatrices,
    hydro: &ModalHydro,
    screened: bool,
) -> Result<(f64, c64, usize)> {
    fd_least_damped_counted(run, hydro, screened).map(|(r, _)| r)
}

/// The least damped root: (ζ, λ, dominant mode 1-based).
pub type LeastRoot = (f64, c64, usize);

/// [`fd_least_damped`] with what it did ([`Counts`]).
pub fn fd_least_damped_counted(
    run: &ModalMatrices,
    hydro: &ModalHydro,
    screened: bool,
) -> Result<(LeastRoot, Counts)> {
    fd_least(run, hydro, screened).map(|(r, _, c)| (r, c))
}

/// What [`fd_least_damped_counted`] did: the p-k candidates (start roots with
/// ζ < [`ZETA_REFINE`]), how many the screening left to the full refinement, and how many
/// of those left the database's frequency range during the refinement. Such a root is
/// judged on the start system (the fixed-period added mass, no radiation damping: B ≥ 0
/// would damp it further), never on extrapolated matrices.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Counts {
    /// Candidates.
    pub candidates: usize,
    /// Refined in full.
    pub refined: usize,
    /// Refinements that left the table (judged on the start system).
    pub outside_table: usize,
}

/// [`fd_least_damped_counted`] with the start system's eigenvector of the least damped root
/// (its modal participation; the refinement's own vector differs from it to first order in
/// the increments).
fn fd_least(
    run: &ModalMatrices,
    hydro: &ModalHydro,
    screened: bool,
) -> Result<(LeastRoot, Vec<c64>, Counts)> {
    let roots = state_eigen(run)?;
    // (ζ, λ, index of the start root)
    let mut best: Option<(f64, c64, usize)> = None;
    let mut keep = |z: f64, lam: c64, i: usize| {
        if best.is_none_or(|b| z < b.0) {
            best = Some((z, lam, i));
        }
    };
    // (start root, screening estimate or None = refine)
    let mut cands: Vec<(usize, Option<c64>)> = Vec::new();
    for (i, r) in roots.iter().enumerate() {
        if r.lambda.im < 0.0 {
            continue; // one member of each conjugate pair
        }
        if r.lambda.im > 0.0 && r.zeta() < ZETA_REFINE {
            let est = if screened {
                screen_root(run, hydro, r.lambda, &r.phi)
            } else {
                None
            };
            cands.push((i, est));
        } else {
            keep(r.zeta(), r.lambda, i);
        }
    }
    let least_est = cands
        .iter()
        .filter_map(|(_, e)| e.map(damping_ratio))
        .fold(f64::INFINITY, f64::min);
    let n_cands = cands.len();
    let mut n_refined = 0;
    let mut n_outside = 0;
    for (i, est) in cands {
        let refine = match est {
            None => true,
            Some(e) => {
                let z = damping_ratio(e);
                z < SCREEN_FLOOR || z < 2.0 * least_est + SCREEN_MARGIN
            }
        };
        if refine {
            n_refined += 1;
            match refine_root(run, hydro, roots[i].lambda, &roots[i].phi)? {
                Some(lam) => keep(damping_ratio(lam), lam, i),
                None => {
                    n_outside += 1;
                    keep(roots[i].zeta(), roots[i].lambda, i);
                }
            }
        } else if let Some(e) = est {
            keep(damping_ratio(e), e, i);
        }
    }
    best.map(|(z, lam, i)| {
        let r = &roots[i];
        (
            (z, lam, r.dominant().0 + 1),
            r.phi.clone(),
            Counts {
                candidates: n_cands,
                refined: n_refined,
                outside_table: n_outside,
            },
        )
    })
    .ok_or_else(|| Error::Invalid("stability guard: a system without modes".into()))
}

/// The first instability of a quasi-steady ray with frequency-dependent pontoon
/// hydrodynamics (`stability --hydro frequency-dependent`), and what limited the search.
#[derive(Clone, Debug)]
pub struct FdSearch {
    /// Unstable at the critical speed, or stable up to the speed the search reached.
    pub stability: Stability,
    /// (U, least damping ratio in %) at every scanned speed.
    pub curve: Vec<(f64, f64)>,
    /// The most p-k refinements at one scanned speed that left the database's frequency
    /// range and were judged on the start system ([`Counts::outside_table`]).
    pub beyond_table: usize,
}

/// The critical speed on the ray `qs` with the frequency-dependent hydrodynamics `hydro`:
/// the least damping ratio of [`fd_least_damped`] (screened p-k) at U = du, 2du, … up to
/// `u_max`, and at the first U where it is ≤ 0 a bisection to `u_tol` (at most 40 steps).
/// Flutter or divergence by the crossing root's frequency. The critical root's modal
/// participation is its start-system eigenvector's; `branch` and `root0` are the start
/// system's root at U = 0 of the same dominant mode. A root whose refinement leaves the
/// database's frequencies is judged on the start system ([`Counts`]), and
/// [`FdSearch::beyond_table`] says how many.
pub fn fd_critical(qs: &QsProblem, hydro: &ModalHydro, opt: &SearchOptions) -> Result<FdSearch> {
    opt.validate()?;
    let mut curve = Vec::new();
    let mut prev = 0.0;
    let mut k = 1usize;
    let mut hit: Option<(f64, f64)> = None;
    let mut beyond_table = 0;
    loop {
        let u = (k as f64 * opt.du).min(opt.u_max);
        let ((z, _, _), _, counts) = fd_least(&qs.at(u), hydro, true)?;
        beyond_table = beyond_table.max(counts.outside_table);
        curve.push((u, 100.0 * z));
        if z <= 0.0 {
            hit = Some((prev, u));
            break;
        }
        prev = u;
        if u >= opt.u_max {
            break;
        }
        k += 1;
    }
    let Some((mut lo, mut hi)) = hit else {
        return Ok(FdSearch {
            stability: Stability::Stable { u_max: prev },
            curve,
            beyond_table,
        });
    };
    for _ in 0..40 {
        if hi - lo <= opt.u_tol {
            break;
        }
        let mid = 0.5 * (lo + hi);
        if fd_least(&qs.at(mid), hydro, true)?.0 .0 <= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let ((_, lambda, mode), phi, _) = fd_least(&qs.at(hi), hydro, true)?;
    let roots0 = state_eigen(&qs.at(0.0))?;
    let (branch, root0) = roots0
        .iter()
        .enumerate()
        .filter(|(_, r)| r.lambda.im >= 0.0)
        .min_by_key(|(_, r)| {
            // the same dominant mode first, then the nearest frequency
            (
                usize::from(r.dominant().0 + 1 != mode),
                (1e9 * (r.lambda.im - lambda.im).abs()) as u64,
            )
        })
        .map(|(b, r)| (b, r.clone()))
        .ok_or_else(|| Error::Invalid("stability: a system without modes".into()))?;
    Ok(FdSearch {
        stability: Stability::Unstable(crate::modal::track::Critical {
            u: hi,
            kind: if lambda.im.abs() > 1e-9 {
                Kind::Flutter
            } else {
                Kind::Divergence
            },
            root: Root { lambda, phi },
            branch,
            root0,
        }),
        curve,
        beyond_table,
    })
}

/// [`check`] for a system with frequency-dependent pontoon hydrodynamics `hydro` (eq. 179):
/// the roots of the start system (the modal basis' fixed-period added mass, no radiation
/// damping) are refined by p-k ([`ZETA_REFINE`]), each at its own frequency, so the verdict is
/// on $`\lambda^2\tilde M(\omega) + \lambda\tilde C(\omega) + \tilde K`$ at
/// $`\omega = |\operatorname{Im}\lambda|`$. The ray is sampled at $`U/0.85`$ only, and the critical
/// speed, where needed, is a bisection of the refined least damping ratio on the ray
/// ([`FD_BISECTIONS`] steps; the tracking of [`crate::modal::track`] assumes matrices that do
/// not depend on the frequency).
pub fn check_frequency_dependent(
    run: &ModalMatrices,
    base: &ModalMatrices,
    u: f64,
    hydro: &ModalHydro,
) -> Result<StabilityMargin> {
    if !(u.is_finite() && u > 0.0) {
        return Err(Error::NonPositive {
            name: "stability guard: mean wind speed",
            value: u,
        });
    }
    let n = run.n();
    if base.n() != n || hydro.n() != n {
        return Err(Error::Invalid(format!(
            "stability guard: {} structural modes, {} in the run, {} in the hydrodynamics",
            base.n(),
            n,
            hydro.n()
        )));
    }
    let qs = ray(run, base, u)?;
    let (min_zeta, lam, mode) = fd_least_damped(run, hydro, true)?;
    let mut margin = StabilityMargin {
        status: GuardStatus::Stable,
        u,
        min_zeta,
        min_zeta_frequency_hz: lam.im.abs() / std::f64::consts::TAU,
        min_zeta_mode: mode,
        unstable_on_ray_at: None,
        critical: None,
        searched_to: None,
    };
    let top = u / NEAR_SPEED_RATIO;
    if min_zeta <= 0.0 {
        margin.status = GuardStatus::Unstable;
    } else {
        if fd_least_damped(&qs.at(top), hydro, true)?.0 <= 0.0 {
            margin.unstable_on_ray_at = Some(top);
        }
        if margin.unstable_on_ray_at.is_some() || min_zeta < MIN_TOTAL_DAMPING {
            margin.status = GuardStatus::Near;
        }
    }
    if margin.status == GuardStatus::Unstable || margin.unstable_on_ray_at.is_some() {
        let mut hi = if margin.status == GuardStatus::Unstable {
            u
        } else {
            top
        };
        let mut lo = 0.5 * hi;
        let mut tries = 0;
        while fd_least_damped(&qs.at(lo), hydro, true)?.0 <= 0.0 {
            hi = lo;
            lo *= 0.5;
            tries += 1;
            if tries > 6 {
                break;
            }
        }
        for _ in 0..FD_BISECTIONS {
            let mid = 0.5 * (lo + hi);
            if fd_least_damped(&qs.at(mid), hydro, true)?.0 <= 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let (_, l, m) = fd_least_damped(&qs.at(hi), hydro, true)?;
        margin.searched_to = Some(top);
        margin.critical = Some(CriticalSpeed {
            u: hi,
            kind: if l.im.abs() > 1e-9 {
                Kind::Flutter
            } else {
                Kind::Divergence
            },
            mode: m,
            frequency_hz: l.im.abs() / std::f64::consts::TAU,
        });
    }
    Ok(margin)
}
