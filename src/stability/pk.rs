//! The frequency-dependent stability problem and its multimode p-k iteration (issue 15
//! item 1, second half; `derivations/stability.md` § 6).
//!
//! With frequency-dependent derivatives the aerodynamic matrices depend on the reduced
//! frequency $`K = B\omega/U`$ of the motion:
//! ```math
//! \tilde M\ddot q + \bigl(\tilde C_s + \tilde C_{Ae}(U, \omega)\bigr)\dot q
//!   + \bigl(\tilde K_s + \tilde K_{Ae}(U, \omega)\bigr)q = 0 .
//! ```
//! **p-k iteration.** For each branch (one per oscillatory structural mode) and speed $`U`$,
//! start from the branch's frequency at the previous speed, build the matrices at
//! $`(U, \omega)`$, solve the state-space eigenproblem ([`super::eigen::state_eigen`]), take the
//! root with $`\operatorname{Im}\lambda > 0`$ that continues the branch (MAC of
//! [`super::track::mac`]), set $`\omega \leftarrow \operatorname{Im}\lambda`$ and repeat until
//! $`|\Delta\omega| \le 10^{-10}\omega`$ ([`pk_root`]). The branch's damping is that of the
//! converged root. The first $`U`$ where a branch has $`\operatorname{Re}\lambda \ge 0`$ is
//! bracketed by the scan and narrowed by bisection ([`pk_critical`]): **flutter**.
//!
//! **Static divergence** needs no frequency: the lowest $`U`$ where
//! $`\det\bigl(\tilde K_s + \tilde K_{Ae}(U, \omega\to0)\bigr)`$ changes sign, with the source's
//! steady stiffness derivatives ([`super::derivatives::DerivativeSource::steady`]).
//!
//! **The k-method** ([`k_method_2dof`], the independent check): without structural damping, at
//! the flutter point $`\lambda = i\omega`$ and the equation reads
//! $`\det\bigl(\tilde K_s - \omega^2[\tilde M + Q(K)]\bigr) = 0`$ with
//! $`Q(K) = -(\tilde K_{Ae} + i\omega\tilde C_{Ae})/\omega^2`$, which depends on $`K`$ only
//! (both terms scale as $`U^2K^2 = B^2\omega^2`$). For a 2 × 2 problem it is a complex quadratic
//! in $`X = \omega^2`$; flutter is the $`K`$ at which a root $`X`$ becomes real, found by a scan
//! in $`K`$ and bisection on $`\operatorname{Im}X`$, then $`\omega = \sqrt X`$,
//! $`U = B\omega/K`$ — no eigensolver and no frequency iteration.

use super::derivatives::{ls_matrices, DerivativeSource};
use super::eigen::{state_eigen, Root};
use super::section::Section2;
use super::track::{mac, Critical, Kind, SearchOptions, Stability, MAC_MIN};
use crate::error::{Error, Result};
use crate::response::ModalMatrices;
use crate::setting::Section;
use faer::{c64, Mat};

/// A modal stability problem with frequency-dependent aerodynamics.
pub trait FdProblem: Sync {
    /// $`(\tilde M, \tilde C_s, \tilde K_s)`$.
    fn structural(&self) -> &ModalMatrices;
    /// The width B (m) of $`K = B\omega/U`$.
    fn width(&self) -> f64;
    /// The source of the derivatives.
    fn source(&self) -> &dyn DerivativeSource;
    /// $`(\tilde K_{Ae}, \tilde C_{Ae})`$ at mean speed `u` > 0 and circular frequency
    /// `omega` > 0 (thesis sign: added to $`\tilde K_s`$, $`\tilde C_s`$).
    fn aero(&self, u: f64, omega: f64) -> Result<(Mat<f64>, Mat<f64>)>;
    /// $`\tilde K_{Ae}`$ in the steady limit at `u` (static divergence).
    fn aero_steady(&self, u: f64) -> Result<Mat<f64>>;

    /// The full matrices at `(u, omega)`.
    fn at(&self, u: f64, omega: f64) -> Result<ModalMatrices> {
        let s = self.structural();
        let (ka, ca) = self.aero(u, omega)?;
        let n = s.n();
        Ok(ModalMatrices {
            m: s.m.clone(),
            c: Mat::from_fn(n, n, |i, j| s.c[(i, j)] + ca[(i, j)]),
            k: Mat::from_fn(n, n, |i, j| s.k[(i, j)] + ka[(i, j)]),
        })
    }
}

/// The heave–torsion section of [`Section2`] with frequency-dependent derivatives, in a normal
/// wind (β = 0): $`h = \Delta_z`$, $`\alpha = -\Delta_{rx}`$, $`L = f_z`$, $`M = -m_{rx}`$.
pub struct FdSection<'a> {
    /// The section (its slopes are not used: the aerodynamics are the source's).
    pub section: Section2,
    /// The derivatives.
    pub source: &'a dyn DerivativeSource,
    structural: ModalMatrices,
}

impl<'a> FdSection<'a> {
    /// The problem of `section` with `source`.
    pub fn new(section: Section2, source: &'a dyn DerivativeSource) -> Result<Self> {
        let qs = section.qs_problem()?;
        Ok(Self {
            section,
            source,
            structural: ModalMatrices {
                m: qs.m,
                c: qs.c0,
                k: qs.k0,
            },
        })
    }

    fn aero_section(&self) -> Result<Section> {
        Section::new(self.section.rho, self.section.b, self.section.b)
    }

    /// The 2 × 2 left-side matrix $`-S^TAS`$ of a 6 × 6 Ls matrix, $`S`$: $`h \mapsto \Delta_z`$,
    /// $`\alpha \mapsto -\Delta_{rx}`$.
    fn reduce(a: &nalgebra::Matrix6<f64>) -> Mat<f64> {
        let idx = [(2usize, 1.0f64), (3, -1.0)];
        Mat::from_fn(2, 2, |i, j| -idx[i].1 * a[(idx[i].0, idx[j].0)] * idx[j].1)
    }
}

impl FdProblem for FdSection<'_> {
    fn structural(&self) -> &ModalMatrices {
        &self.structural
    }
    fn width(&self) -> f64 {
        self.section.b
    }
    fn source(&self) -> &dyn DerivativeSource {
        self.source
    }
    fn aero(&self, u: f64, omega: f64) -> Result<(Mat<f64>, Mat<f64>)> {
        let kk = self.section.b * omega / u;
        let x = self.source.at(0.0, kk)?;
        let (ad, add) = ls_matrices(&x, kk, self.aero_section()?, u)?;
        Ok((Self::reduce(&ad), Self::reduce(&add)))
    }
    fn aero_steady(&self, u: f64) -> Result<Mat<f64>> {
        let x = self.source.steady(0.0)?;
        // K²X* given: lay out at K = 1
        let (ad, _) = ls_matrices(&x, 1.0, self.aero_section()?, u)?;
        Ok(Self::reduce(&ad))
    }
}

/// The p-k iteration limit.
pub const PK_MAX_ITER: usize = 200;

/// The converged p-k root of the branch that `prev` follows, at speed `u`, from the frequency
/// guess `omega` (module doc). The score of a candidate is
/// $`\mathrm{MAC} - 0.1\min(1, |\lambda - \lambda_{prev}|/|\lambda_{prev}|)`$ over the roots with
/// $`\operatorname{Im}\lambda > 0`$. Returns the root and its MAC with `prev`.
pub fn pk_root(p: &dyn FdProblem, u: f64, omega: f64, prev: &Root) -> Result<(Root, f64)> {
    let scale = prev.lambda.norm().max(f64::MIN_POSITIVE);
    let pick = |w: f64| -> Result<(Root, f64)> {
        let roots = state_eigen(&p.at(u, w)?)?;
        roots
            .into_iter()
            .filter(|r| r.lambda.im > 0.0)
            .map(|r| {
                let m = mac(prev, &r);
                let d = ((r.lambda - prev.lambda).norm() / scale).min(1.0);
                (m - 0.1 * d, m, r)
            })
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, m, r)| (r, m))
            .ok_or_else(|| {
                Error::Invalid(format!("p-k: no oscillating root at U = {u} m/s (ω = {w})"))
            })
    };
    // secant iteration on g(ω) = Im λ(ω) − ω, started by one fixed-point step
    let mut w0 = omega;
    let (r0, m0) = pick(w0)?;
    let mut g0 = r0.lambda.im - w0;
    if g0.abs() <= 1e-10 * w0 {
        return Ok((r0, m0));
    }
    let mut w1 = r0.lambda.im;
    for _ in 0..PK_MAX_ITER {
        let (r1, m1) = pick(w1)?;
        let g1 = r1.lambda.im - w1;
        if g1.abs() <= 1e-10 * w1 {
            return Ok((r1, m1));
        }
        let mut w2 = if g1 != g0 {
            w1 - g1 * (w1 - w0) / (g1 - g0)
        } else {
            r1.lambda.im
        };
        if !(w2.is_finite() && w2 > 0.0) {
            w2 = r1.lambda.im;
        }
        (w0, g0, w1) = (w1, g1, w2);
    }
    Err(Error::Invalid(format!(
        "p-k: the frequency iteration did not converge at U = {u} m/s (branch from {:.4} Hz)",
        prev.frequency_hz()
    )))
}

/// The outcome of [`pk_critical`]: the first instability, and where the scan started.
#[derive(Clone, Debug)]
pub struct PkStability {
    /// The first instability or stable up to U_max.
    pub stability: Stability,
    /// The lowest speed searched (m/s): below it the reduced frequency of the highest mode
    /// exceeds the source's range (0+ for an unbounded source).
    pub u_start: f64,
}

fn det_real(a: &Mat<f64>) -> f64 {
    let n = a.nrows();
    let mm = ModalMatrices {
        m: Mat::zeros(n, n),
        c: Mat::zeros(n, n),
        k: a.clone(),
    };
    super::trace::det_of(&mm, c64::new(0.0, 0.0)).re
}

fn steady_det(p: &dyn FdProblem, u: f64) -> Result<f64> {
    let s = p.structural();
    let ka = p.aero_steady(u)?;
    let n = s.n();
    Ok(det_real(&Mat::from_fn(n, n, |i, j| {
        s.k[(i, j)] + ka[(i, j)]
    })))
}

/// The damping ratio above which a branch whose p-k iteration has no solution is dropped
/// (it has turned over-damped, far from the stability limit) instead of stopping the search.
pub const DROP_ZETA: f64 = 0.3;

/// The state of one branch in the scan.
#[derive(Clone)]
struct Branch {
    root: Root,
    /// Still followed (false once its p-k iteration failed with ζ > [`DROP_ZETA`]).
    active: bool,
}

fn step_all(p: &dyn FdProblem, cur: &[Branch], u: f64) -> Result<(Vec<Branch>, f64)> {
    let mut out = Vec::with_capacity(cur.len());
    let mut worst = 1.0f64;
    for b in cur {
        if !b.active {
            out.push(b.clone());
            continue;
        }
        match pk_root(p, u, b.root.lambda.im, &b.root) {
            Ok((r, m)) => {
                worst = worst.min(m);
                out.push(Branch {
                    root: r,
                    active: true,
                });
            }
            Err(_) if b.root.zeta() > DROP_ZETA => out.push(Branch {
                root: b.root.clone(),
                active: false,
            }),
            Err(e) => return Err(e),
        }
    }
    Ok((out, worst))
}

/// A p-k damping curve: the branch's structural frequency (Hz) and its (U, ζ %) points.
pub type PkCurve = (f64, Vec<(f64, f64)>);

/// The p-k damping curves: for each oscillating structural branch (labelled by its
/// structural frequency in Hz), the damping ratio ζ (%) of its converged root at each of the
/// increasing speeds `us` (all > 0), followed from U = 0 with sub-steps of at most `du`. A
/// branch dropped as over-damped ([`DROP_ZETA`]) ends where it was dropped.
pub fn pk_damping_curves(p: &dyn FdProblem, us: &[f64], du: f64) -> Result<Vec<PkCurve>> {
    let roots0 = state_eigen(p.structural())?;
    let mut cur: Vec<Branch> = roots0
        .iter()
        .filter(|r| r.lambda.im > 0.0)
        .map(|r| Branch {
            root: r.clone(),
            active: true,
        })
        .collect();
    let mut out: Vec<PkCurve> = cur
        .iter()
        .map(|b| (b.root.frequency_hz(), Vec::new()))
        .collect();
    let mut u = 0.0f64;
    for &target in us {
        if target.partial_cmp(&u) != Some(std::cmp::Ordering::Greater) {
            return Err(Error::Invalid(
                "p-k damping curves: the speeds must be positive and increasing".into(),
            ));
        }
        while u < target {
            let next = (u + du).min(target);
            cur = step_all(p, &cur, next)?.0;
            u = next;
        }
        for (b, o) in cur.iter().zip(out.iter_mut()) {
            if b.active {
                o.1.push((u, 100.0 * b.root.zeta()));
            }
        }
    }
    Ok(out)
}

/// The first instability of `p` below `opt.u_max` by the p-k iteration (module doc).
/// Branches are the structural roots with $`\operatorname{Im}\lambda > 0`$; the structure must
/// not be unstable at U = 0 (zero structural damping is allowed).
pub fn pk_critical(p: &dyn FdProblem, opt: &SearchOptions) -> Result<PkStability> {
    opt.validate()?;
    let roots0 = state_eigen(p.structural())?;
    if let Some(r) = roots0
        .iter()
        .find(|r| r.lambda.re > 1e-12 * r.lambda.norm())
    {
        return Err(Error::Invalid(format!(
            "stability: the structure is unstable at U = 0 (λ = {:.6e} {:+.6e}i)",
            r.lambda.re, r.lambda.im
        )));
    }
    let idx: Vec<usize> = (0..roots0.len())
        .filter(|&i| roots0[i].lambda.im > 0.0)
        .collect();
    if idx.is_empty() {
        return Err(Error::Invalid(
            "p-k: the structure has no oscillating mode".into(),
        ));
    }
    let w_max = idx
        .iter()
        .map(|&i| roots0[i].lambda.im)
        .fold(0.0f64, f64::max);
    let b = p.width();
    let k_max = p.source().k_max();
    let u_start = if k_max.is_finite() {
        (b * w_max / k_max) * (1.0 + 1e-9)
    } else {
        (1e-3 * opt.du).min(0.5 * opt.u_max)
    };
    if u_start >= opt.u_max {
        return Err(Error::Invalid(format!(
            "{}: the highest mode ({:.4} Hz) needs U ≥ {u_start:.2} m/s to reach the table's \
             largest reduced frequency K = {k_max:.4}; that is above --u-max",
            p.source().name(),
            w_max / std::f64::consts::TAU
        )));
    }
    // divergence on its own scan (no frequency)
    let det0 = steady_det(p, u_start)?;
    let mut divergence: Option<f64> = None;
    {
        let mut ua = u_start;
        while ua < opt.u_max {
            let ub = (ua + opt.du).min(opt.u_max);
            if steady_det(p, ub)?.signum() != det0.signum() {
                let (mut lo, mut hi) = (ua, ub);
                while hi - lo > opt.u_tol {
                    let mid = 0.5 * (lo + hi);
                    if steady_det(p, mid)?.signum() == det0.signum() {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                divergence = Some(hi);
                break;
            }
            ua = ub;
        }
    }
    let u_limit = divergence.unwrap_or(opt.u_max);
    // flutter: p-k on each branch
    let init: Vec<Branch> = idx
        .iter()
        .map(|&i| Branch {
            root: roots0[i].clone(),
            active: true,
        })
        .collect();
    let (mut cur, _) = step_all(p, &init, u_start)?;
    let mut u = u_start;
    let mut h = opt.du;
    let mut flutter: Option<(f64, usize, Root)> = None;
    while u < u_limit {
        let next = (u + h).min(u_limit);
        let stepped = step_all(p, &cur, next);
        let (r, worst) = match stepped {
            Ok(x) => x,
            Err(_) if h > opt.du / 1024.0 => {
                h *= 0.5;
                continue;
            }
            Err(e) => return Err(e),
        };
        if worst < MAC_MIN && h > opt.du / 1024.0 {
            h *= 0.5;
            continue;
        }
        let crossing: Vec<usize> = (0..r.len())
            .filter(|&j| r[j].active && r[j].root.lambda.re >= 0.0)
            .collect();
        if crossing.is_empty() {
            cur = r;
            u = next;
            h = (2.0 * h).min(opt.du);
            continue;
        }
        for &j in &crossing {
            let (mut lo, mut hi) = (u, next);
            let mut lo_b = cur[j].clone();
            let mut hi_root = r[j].root.clone();
            while hi - lo > opt.u_tol {
                let mid = 0.5 * (lo + hi);
                let (rm, _) = pk_root(p, mid, lo_b.root.lambda.im, &lo_b.root)?;
                if rm.lambda.re >= 0.0 {
                    hi = mid;
                    hi_root = rm;
                } else {
                    lo = mid;
                    lo_b = Branch {
                        root: rm,
                        active: true,
                    };
                }
            }
            if flutter.as_ref().is_none_or(|f| hi < f.0) {
                flutter = Some((hi, j, hi_root));
            }
        }
        break;
    }
    let stability = match (flutter, divergence) {
        (Some((uf, j, root)), _) => Stability::Unstable(Critical {
            u: uf,
            kind: Kind::Flutter,
            root,
            branch: idx[j],
            root0: roots0[idx[j]].clone(),
        }),
        (None, Some(ud)) => {
            let n = p.structural().n();
            let root = Root {
                lambda: c64::new(0.0, 0.0),
                phi: divergence_shape(p, ud, n)?,
            };
            let branch = dominant_branch(&roots0, &root);
            Stability::Unstable(Critical {
                u: ud,
                kind: Kind::Divergence,
                root,
                branch,
                root0: roots0[branch].clone(),
            })
        }
        (None, None) => Stability::Stable { u_max: opt.u_max },
    };
    Ok(PkStability { stability, u_start })
}

/// The null vector of $`\tilde K_s + \tilde K_{Ae}`$ at the divergence speed (inverse iteration).
fn divergence_shape(p: &dyn FdProblem, u: f64, n: usize) -> Result<Vec<c64>> {
    use faer::linalg::solvers::Solve;
    let s = p.structural();
    let ka = p.aero_steady(u)?;
    let k = Mat::from_fn(n, n, |i, j| s.k[(i, j)] + ka[(i, j)]);
    let scale = (0..n).map(|i| k[(i, i)].abs()).fold(0.0f64, f64::max) * 1e-9;
    let shifted = Mat::from_fn(n, n, |i, j| k[(i, j)] + if i == j { scale } else { 0.0 });
    let lu = shifted.partial_piv_lu();
    let mut v = Mat::<f64>::from_fn(n, 1, |_, _| 1.0);
    for _ in 0..20 {
        v = lu.solve(&v);
        let nrm = (0..n).map(|i| v[(i, 0)] * v[(i, 0)]).sum::<f64>().sqrt();
        if !(nrm.is_finite() && nrm > 0.0) {
            break;
        }
        for i in 0..n {
            v[(i, 0)] /= nrm;
        }
    }
    Ok((0..n).map(|i| c64::new(v[(i, 0)], 0.0)).collect())
}

fn dominant_branch(roots0: &[Root], r: &Root) -> usize {
    let (k, _) = r.dominant();
    (0..roots0.len())
        .filter(|&i| roots0[i].lambda.im >= 0.0)
        .max_by(|&a, &b| roots0[a].phi[k].norm().total_cmp(&roots0[b].phi[k].norm()))
        .unwrap_or(0)
}

/// The k-method flutter point of a 2 × 2 problem without structural damping (module doc):
/// `(U, ω)` of the lowest speed at which a root of
/// $`\det(\tilde K_s - X[\tilde M + Q(K)]) = 0`$ becomes real, scanning $`K`$ down from `k_hi`
/// to `k_lo` in `steps` logarithmic steps; `None` when no root becomes real.
pub fn k_method_2dof(
    p: &dyn FdProblem,
    k_lo: f64,
    k_hi: f64,
    steps: usize,
) -> Result<Option<(f64, f64)>> {
    let s = p.structural();
    if s.n() != 2 {
        return Err(Error::Invalid("the k-method here needs 2 modes".into()));
    }
    let c_max = (0..2)
        .flat_map(|i| (0..2).map(move |j| (i, j)))
        .fold(0.0f64, |m, (i, j)| m.max(s.c[(i, j)].abs()));
    if c_max != 0.0 {
        return Err(Error::Invalid(
            "the k-method here needs zero structural damping".into(),
        ));
    }
    let b = p.width();
    // roots X of the quadratic at K
    let roots = |kk: f64| -> Result<[c64; 2]> {
        let (omega, u) = (1.0, b / kk);
        let (ka, ca) = p.aero(u, omega)?;
        let n = |i: usize, j: usize| {
            c64::new(s.m[(i, j)], 0.0)
                - (c64::new(ka[(i, j)], 0.0) + c64::new(0.0, omega * ca[(i, j)])) / (omega * omega)
        };
        let k = |i: usize, j: usize| c64::new(s.k[(i, j)], 0.0);
        let a = n(0, 0) * n(1, 1) - n(0, 1) * n(1, 0);
        let bq = -(k(0, 0) * n(1, 1) + k(1, 1) * n(0, 0)) + (k(0, 1) * n(1, 0) + k(1, 0) * n(0, 1));
        let c = k(0, 0) * k(1, 1) - k(0, 1) * k(1, 0);
        let disc = (bq * bq - a * c * 4.0).sqrt();
        let two_a = a * 2.0;
        let mut r = [(-bq + disc) / two_a, (-bq - disc) / two_a];
        r.sort_by(|x, y| x.re.total_cmp(&y.re));
        Ok(r)
    };
    let ks: Vec<f64> = (0..=steps)
        .map(|i| k_hi * (k_lo / k_hi).powf(i as f64 / steps as f64))
        .collect();
    // the one of the two roots closest to x (the bisection follows one root)
    let nearest = |r: &[c64; 2], x: c64| {
        if (r[0] - x).norm() < (r[1] - x).norm() {
            r[0]
        } else {
            r[1]
        }
    };
    let mut prev = roots(ks[0])?;
    let mut best: Option<(f64, f64)> = None;
    for w in ks.windows(2) {
        let mut now = roots(w[1])?;
        // follow by continuity
        if (now[0] - prev[0]).norm() + (now[1] - prev[1]).norm()
            > (now[1] - prev[0]).norm() + (now[0] - prev[1]).norm()
        {
            now.swap(0, 1);
        }
        for i in 0..2 {
            if prev[i].im.signum() != now[i].im.signum() && now[i].re > 0.0 {
                let (mut hi, mut lo) = (w[0], w[1]);
                let sign_hi = prev[i].im.signum();
                let mut x = now[i];
                for _ in 0..200 {
                    let mid = (hi * lo).sqrt();
                    let r = roots(mid)?;
                    let ri = nearest(&r, x);
                    if ri.im.signum() == sign_hi {
                        hi = mid;
                    } else {
                        lo = mid;
                        x = ri;
                    }
                    if (hi - lo).abs() <= 1e-14 * hi {
                        break;
                    }
                }
                let kk = (hi * lo).sqrt();
                let r = roots(kk)?;
                let ri = nearest(&r, x);
                let omega = ri.re.sqrt();
                let u = b * omega / kk;
                if best.is_none_or(|bst| u < bst.0) {
                    best = Some((u, omega));
                }
            }
        }
        if best.is_some() {
            break;
        }
        prev = now;
    }
    Ok(best)
}

/// Selberg's approximate flutter speed of a flat-plate section without damping,
/// $`U_S = 0.6\,B\omega_\alpha\sqrt{\bigl(1 - (\omega_h/\omega_\alpha)^2\bigr)\,m\,r/(\rho B^3)}`$
/// with $`r = \sqrt{I/m}`$ (a rough check; `None` when $`\omega_h \ge \omega_\alpha`$).
pub fn selberg(s: &Section2) -> Option<f64> {
    let wa = std::f64::consts::TAU * s.f_alpha;
    let ratio = s.f_h / s.f_alpha;
    (ratio < 1.0).then(|| {
        let r = (s.inertia / s.mass).sqrt();
        0.6 * s.b * wa * ((1.0 - ratio * ratio) * s.mass * r / (s.rho * s.b.powi(3))).sqrt()
    })
}
