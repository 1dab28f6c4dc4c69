//! Least-squares fits of eq. (214) polynomials, free and with the Table 20 constraints.
//!
//! $`P(\beta,\theta) = \sum_{i\le n_\beta}\sum_{j\le n_\theta} c_{ij}\beta^i\theta^j`$, β and θ
//! in radians (the stored $`c_{ij}`$). Internally the fit works in the scaled variables
//! $`b = \beta/S`$, $`t = \theta/S`$ with $`S = \pi/2`$, so that the constraints sit at
//! $`b \in \{0, 1\}`$, $`t \in \{-1, 0, 1\}`$ with integer entries; $`a_{ij} = c_{ij}S^{i+j}`$
//! (a pure scaling: the least-squares optimum is the same, only the conditioning changes).
//!
//! **Free fit**: $`\min_a\lVert Xa - y\rVert`$ by Householder QR with column pivoting
//! (faer `ColPivQr`) of the column-equilibrated design: backward stable, it never forms
//! $`X^TX`$ (the thesis' Hessian $`2A^TA`$ squares the condition number), and its pivoted
//! diagonal reveals a rank-deficient design, which is reported instead of solved.
//!
//! **Constrained fit** (null-space method): the constraints are linear, $`Aa = r`$. The
//! SVD of $`A`$ (faer) gives its numerical rank $`\rho`$ — singular values above
//! [`RANK_TOL`]·σ_max — the minimum-norm particular solution $`a_p`$ and an orthonormal
//! basis $`N`$ of $`\ker A`$; the redundant rows (Table 20's *3) cost nothing. If
//! $`\lVert Aa_p - r\rVert`$ exceeds [`CONSISTENCY_TOL`] the constraints are inconsistent
//! and the rows that cannot be met are named. Otherwise $`a = a_p + Nz`$ with
//! $`\min_z\lVert XNz - (y - Xa_p)\rVert`$ solved as the free fit. The constraints then hold
//! to rounding whatever the data.

use crate::coefficients::polynomial::Term;
use crate::error::{Error, Result};
use faer::linalg::solvers::SolveLstsq;
use faer::Mat;
use std::f64::consts::FRAC_PI_2;

/// The scale of both variables: $`b = \beta/S`$, $`t = \theta/S`$.
pub const SCALE: f64 = FRAC_PI_2;
/// Relative tolerance on the singular values of the constraint matrix for its rank.
/// Its entries are small integers, so the gap is ~14 decades wide; any value in
/// 1e-13 … 1e-3 gives the same rank.
pub const RANK_TOL: f64 = 1e-10;
/// Largest constraint residual $`|(Aa_p - r)_k|`$, relative to $`1 + \lVert r\rVert_\infty`$,
/// accepted as consistent.
pub const CONSISTENCY_TOL: f64 = 1e-9;
/// Relative tolerance on the pivoted diagonal of R (design equilibrated to unit columns)
/// below which the data are said not to determine the fit.
pub const DESIGN_TOL: f64 = 1e-11;

/// "Max" degrees in β and θ (eq. 214 sense: every $`\beta^i\theta^j`$, i ≤ n_β, j ≤ n_θ).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Degree {
    /// Highest power of β.
    pub beta: u32,
    /// Highest power of θ.
    pub theta: u32,
}

impl Degree {
    /// The same degree in both variables.
    pub fn max(n: u32) -> Self {
        Self { beta: n, theta: n }
    }
    /// Number of coefficients.
    pub fn len(&self) -> usize {
        (self.beta as usize + 1) * (self.theta as usize + 1)
    }
    /// Never empty (the constant term).
    pub fn is_empty(&self) -> bool {
        false
    }
    /// Index of $`c_{ij}`$ in the coefficient vector (β-major, as eq. 216 for n = 2).
    pub fn index(&self, i: u32, j: u32) -> usize {
        i as usize * (self.theta as usize + 1) + j as usize
    }
    /// (i, j) of every coefficient, in index order.
    pub fn powers(&self) -> Vec<(u32, u32)> {
        (0..=self.beta)
            .flat_map(|i| (0..=self.theta).map(move |j| (i, j)))
            .collect()
    }
}

/// The ten equality constraints of Table 20 (domain β ∈ [0°, 90°], θ ∈ [−90°, 90°]).
/// ∂ is ∂/∂β (rows 8–10; the variable was lost in the extraction, see the derivation).
pub const TABLE20: [(u8, &str); 10] = [
    (1, "P(0°, θ) = 0"),
    (2, "P(90°, θ) = 0"),
    (3, "P(90°, 0°) = 0"),
    (4, "P(β, −90°) = 0"),
    (5, "P(β, 90°) = 0"),
    (6, "P(β, −90°) = −1.9"),
    (7, "P(β, 90°) = 1.9"),
    (8, "∂P/∂β(0°, θ) = 0"),
    (9, "∂P/∂β(90°, θ) = 0"),
    (10, "∂P/∂β(90°, 0°) = 0"),
];

/// Our reading of Table 20: the constraints adopted for Cx, Cy, Cz, Crx, Cry, Crz (from
/// the footnotes' symmetry arguments; redundant *3 rows included, they cost nothing).
pub const TABLE20_MAP: [&[u8]; 6] = [
    &[1, 4, 5, 9, 10],
    &[2, 3, 4, 5, 8, 10],
    &[3, 6, 7, 8, 9, 10],
    &[2, 3, 4, 5, 8, 10],
    &[1, 4, 5, 9, 10],
    &[1, 2, 3, 4, 5],
];

/// The text of constraint `no`.
pub fn constraint_text(no: u8) -> &'static str {
    TABLE20
        .iter()
        .find(|(n, _)| *n == no)
        .map(|(_, t)| *t)
        .unwrap_or("?")
}

/// The rows $`(A_k, r_k)`$ of constraint `no` in the scaled coefficients $`a_{ij}`$.
///
/// "For all θ" (or all β) constraints are polynomial identities: every power of the free
/// variable must vanish, one row per power.
pub fn constraint_rows(no: u8, deg: Degree, component: &str) -> Result<Vec<(Vec<f64>, f64)>> {
    let p = deg.len();
    let (nb, nt) = (deg.beta, deg.theta);
    let row = |f: &dyn Fn(u32, u32) -> f64| -> Vec<f64> {
        let mut r = vec![0.0; p];
        for (i, j) in deg.powers() {
            r[deg.index(i, j)] = f(i, j);
        }
        r
    };
    let sgn = |t: f64, j: u32| t.powi(j as i32);
    let mut out = Vec::new();
    match no {
        // P(b0, t) = 0 ∀t: Σ_i a_ij b0^i = 0 for each j.
        1 | 2 => {
            let b0 = if no == 1 { 0.0 } else { 1.0 };
            for jj in 0..=nt {
                out.push((row(&|i, j| if j == jj { sgn(b0, i) } else { 0.0 }), 0.0));
            }
        }
        // P(1, 0) = 0.
        3 => out.push((row(&|_, j| if j == 0 { 1.0 } else { 0.0 }), 0.0)),
        // P(b, t0) = v ∀b: Σ_j a_ij t0^j = v δ_i0 for each i.
        4..=7 => {
            let (t0, v) = match no {
                4 => (-1.0, 0.0),
                5 => (1.0, 0.0),
                6 => (-1.0, -1.9),
                _ => (1.0, 1.9),
            };
            for ii in 0..=nb {
                out.push((
                    row(&|i, j| if i == ii { sgn(t0, j) } else { 0.0 }),
                    if ii == 0 { v } else { 0.0 },
                ));
            }
        }
        // ∂P/∂b(b0, t) = 0 ∀t: Σ_i i a_ij b0^(i−1) = 0 for each j.
        8 | 9 => {
            let b0: f64 = if no == 8 { 0.0 } else { 1.0 };
            for jj in 0..=nt {
                out.push((
                    row(&|i, j| {
                        if j == jj && i >= 1 {
                            i as f64 * sgn(b0, i - 1)
                        } else {
                            0.0
                        }
                    }),
                    0.0,
                ));
            }
        }
        // ∂P/∂b(1, 0) = 0.
        10 => out.push((row(&|i, j| if j == 0 { i as f64 } else { 0.0 }), 0.0)),
        _ => {
            return Err(Error::Fit {
                component: component.into(),
                message: format!("unknown constraint {no} (Table 20 has 1 to 10)"),
            })
        }
    }
    Ok(out)
}

/// A fitted polynomial and how it was obtained.
#[derive(Clone, Debug, PartialEq)]
pub struct PolyFit {
    /// Component name.
    pub component: String,
    /// Degrees.
    pub degree: Degree,
    /// Table 20 constraints imposed.
    pub constraints: Vec<u8>,
    /// $`c_{ij}`$ (β, θ in radians), every (i, j) of the degree.
    pub terms: Vec<Term>,
    /// Coefficient of determination on the fitted data, $`1 - SS_{res}/SS_{tot}`$.
    pub r2: f64,
    /// Residual sum of squares.
    pub rss: f64,
    /// Number of data points.
    pub points: usize,
    /// Number of constraint rows and their rank.
    pub constraint_rows: usize,
    /// Rank of the constraint rows.
    pub constraint_rank: usize,
    /// $`\min_k |R_{kk}| / |R_{00}|`$ of the pivoted QR of the equilibrated reduced design
    /// (1 when nothing is left to fit): how far the fit is from rank deficiency.
    pub design_ratio: f64,
}

impl PolyFit {
    /// Evaluate in f64 (radians).
    pub fn eval(&self, beta: f64, theta: f64) -> f64 {
        self.terms
            .iter()
            .map(|t| t.c * beta.powi(t.i as i32) * theta.powi(t.j as i32))
            .sum()
    }
}

/// $`R^2 = 1 - \sum (y-\hat y)^2 / \sum (y-\bar y)^2`$.
pub fn r_squared(y: &[f64], fitted: &[f64]) -> f64 {
    let mean = y.iter().sum::<f64>() / y.len() as f64;
    let ss_tot: f64 = y.iter().map(|v| (v - mean).powi(2)).sum();
    let ss_res: f64 = y.iter().zip(fitted).map(|(a, b)| (a - b).powi(2)).sum();
    1.0 - ss_res / ss_tot
}

/// Fit eq. (214) of degree `deg` to the points `(β_k, θ_k)` (rad) → `y_k` under the
/// Table 20 constraints `constraints` (empty: a free fit).
pub fn fit_polynomial(
    component: &str,
    points: &[(f64, f64)],
    y: &[f64],
    deg: Degree,
    constraints: &[u8],
) -> Result<PolyFit> {
    let err = |message: String| Error::Fit {
        component: component.to_string(),
        message,
    };
    if points.len() != y.len() {
        return Err(err(format!(
            "{} points but {} values",
            points.len(),
            y.len()
        )));
    }
    if let Some((k, v)) = y.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(err(format!("value {k} = {v} is not finite")));
    }
    if deg.beta > 12 || deg.theta > 12 {
        return Err(err(format!(
            "degree ({}, {}) is unreasonably high (max 12)",
            deg.beta, deg.theta
        )));
    }
    let p = deg.len();
    let m = points.len();
    let powers = deg.powers();

    // Constraint rows, remembering which Table 20 row each came from.
    let mut a_rows: Vec<(Vec<f64>, f64, u8)> = Vec::new();
    for &no in constraints {
        for (r, v) in constraint_rows(no, deg, component)? {
            a_rows.push((r, v, no));
        }
    }

    // Particular solution and null-space basis.
    let (a_p, null, rank) = if a_rows.is_empty() {
        (vec![0.0; p], Mat::<f64>::identity(p, p), 0)
    } else {
        let mc = a_rows.len();
        let a = Mat::<f64>::from_fn(mc, p, |i, j| a_rows[i].0[j]);
        let svd = a
            .svd()
            .map_err(|e| err(format!("SVD of the constraints failed: {e:?}")))?;
        let s = svd.S().column_vector();
        let (u, v) = (svd.U(), svd.V());
        let smax = if s.nrows() > 0 { s[0] } else { 0.0 };
        let rank = (0..s.nrows()).filter(|&k| s[k] > RANK_TOL * smax).count();
        let mut a_p = vec![0.0; p];
        for k in 0..rank {
            let ub: f64 = (0..mc).map(|i| u[(i, k)] * a_rows[i].1).sum();
            for (j, x) in a_p.iter_mut().enumerate() {
                *x += v[(j, k)] * ub / s[k];
            }
        }
        let bmax = a_rows.iter().fold(0.0_f64, |acc, r| acc.max(r.1.abs()));
        let tol = CONSISTENCY_TOL * (1.0 + bmax);
        let mut bad: Vec<u8> = Vec::new();
        let mut worst = 0.0_f64;
        for (row, rhs, no) in &a_rows {
            let res: f64 = row.iter().zip(&a_p).map(|(x, y)| x * y).sum::<f64>() - rhs;
            if res.abs() > tol {
                worst = worst.max(res.abs());
                if !bad.contains(no) {
                    bad.push(*no);
                }
            }
        }
        if !bad.is_empty() {
            bad.sort_unstable();
            let names: Vec<String> = bad
                .iter()
                .map(|n| format!("{n} ({})", constraint_text(*n)))
                .collect();
            return Err(err(format!(
                "inconsistent constraints: {} cannot hold together at degree ({}, {}) \
                 (least-squares constraint residual {worst:.3e})",
                names.join(", "),
                deg.beta,
                deg.theta
            )));
        }
        let null = Mat::<f64>::from_fn(p, p - rank, |i, j| v[(i, rank + j)]);
        (a_p, null, rank)
    };
    let q = p - rank;

    // Design matrix in the scaled variables.
    let x = Mat::<f64>::from_fn(m, p, |k, l| {
        let (i, j) = powers[l];
        let (b, t) = (points[k].0 / SCALE, points[k].1 / SCALE);
        b.powi(i as i32) * t.powi(j as i32)
    });
    let mut a = a_p.clone();
    let mut design_ratio = 1.0;
    if q > 0 {
        if m < q {
            return Err(err(format!(
                "under-determined: {m} data points for {q} unknowns left after the \
                 constraints ({p} coefficients, constraint rank {rank})"
            )));
        }
        let xn = &x * &null;
        let mut scale = vec![0.0; q];
        for (l, s) in scale.iter_mut().enumerate() {
            *s = (0..m).map(|k| xn[(k, l)].powi(2)).sum::<f64>().sqrt();
        }
        let smax = scale.iter().fold(0.0_f64, |acc, s| acc.max(*s));
        if scale.iter().any(|s| *s <= DESIGN_TOL * smax) {
            return Err(err(format!(
                "under-determined: the {m} data points do not see every one of the {q} \
                 unknowns left after the constraints"
            )));
        }
        let xs = Mat::<f64>::from_fn(m, q, |k, l| xn[(k, l)] / scale[l]);
        let qr = xs.col_piv_qr();
        let r = qr.R();
        let r00 = r[(0, 0)].abs();
        let deficient = (0..q)
            .filter(|&k| r[(k, k)].abs() <= DESIGN_TOL * r00)
            .count();
        design_ratio = (0..q).map(|k| r[(k, k)].abs() / r00).fold(1.0, f64::min);
        if deficient > 0 {
            return Err(err(format!(
                "under-determined: the {m} data points determine only {} of the {q} \
                 unknowns left after the constraints (pivoted QR)",
                q - deficient
            )));
        }
        let rhs = Mat::<f64>::from_fn(m, 1, |k, _| {
            y[k] - (0..p).map(|l| x[(k, l)] * a_p[l]).sum::<f64>()
        });
        let z = qr.solve_lstsq(&rhs);
        for (l, al) in a.iter_mut().enumerate() {
            *al += (0..q)
                .map(|c| null[(l, c)] * z[(c, 0)] / scale[c])
                .sum::<f64>();
        }
    }
    let terms: Vec<Term> = powers
        .iter()
        .zip(&a)
        .map(|(&(i, j), &al)| Term {
            i,
            j,
            c: al / SCALE.powi((i + j) as i32),
        })
        .collect();
    let mut fit = PolyFit {
        component: component.to_string(),
        degree: deg,
        constraints: constraints.to_vec(),
        terms,
        r2: 0.0,
        rss: 0.0,
        points: m,
        constraint_rows: a_rows.len(),
        constraint_rank: rank,
        design_ratio,
    };
    let fitted: Vec<f64> = points.iter().map(|&(b, t)| fit.eval(b, t)).collect();
    fit.rss = y.iter().zip(&fitted).map(|(a, b)| (a - b).powi(2)).sum();
    fit.r2 = r_squared(y, &fitted);
    Ok(fit)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid() -> Vec<(f64, f64)> {
        let mut v = Vec::new();
        for i in 0..6 {
            for j in 0..5 {
                v.push((0.17 * i as f64, 0.026 * (j as f64 - 2.0)));
            }
        }
        v
    }

    #[test]
    fn free_fit_recovers_a_polynomial_exactly() {
        let pts = grid();
        let f = |b: f64, t: f64| 0.3 - 0.2 * b + 1.5 * t * b - 4.0 * t * t + 0.7 * b * b * t;
        let y: Vec<f64> = pts.iter().map(|&(b, t)| f(b, t)).collect();
        let fit = fit_polynomial("T", &pts, &y, Degree::max(2), &[]).unwrap();
        assert!((fit.r2 - 1.0).abs() < 1e-12);
        for &(b, t) in &[(1.2, 0.5), (-0.4, 0.9)] {
            assert!((fit.eval(b, t) - f(b, t)).abs() < 1e-9);
        }
    }

    #[test]
    fn inconsistent_constraints_are_named() {
        let pts = grid();
        let y = vec![0.1; pts.len()];
        let e = fit_polynomial("Cz", &pts, &y, Degree::max(3), &[5, 7])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("inconsistent") && e.contains("5 (") && e.contains("7 ("),
            "{e}"
        );
    }

    #[test]
    fn too_few_points_is_an_error() {
        let pts: Vec<_> = grid().into_iter().take(8).collect();
        let y = vec![0.1; pts.len()];
        let e = fit_polynomial("Cy", &pts, &y, Degree::max(4), &[2, 8])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("under-determined") && e.contains("8 data points"),
            "{e}"
        );
        let e = fit_polynomial("Cy", &pts, &y, Degree::max(2), &[11]).unwrap_err();
        assert!(e.to_string().contains("unknown constraint 11"));
    }
}
