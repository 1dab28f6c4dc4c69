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

use crate::coefficients::polynomial::eq214;
use crate::coefficients::term::Term;
use crate::coefficients::DynModel;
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
    /// One row of the design matrix in the scaled variables: $`b^i t^j`$ with
    /// $`b = \beta/S`$, $`t = \theta/S`$ (β, θ in rad), for every (i, j) in index order (the
    /// general form of eq. 215).
    pub fn design_row(&self, beta: f64, theta: f64) -> Vec<f64> {
        let (b, t) = (beta / SCALE, theta / SCALE);
        self.powers()
            .iter()
            .map(|&(i, j)| b.powi(i as i32) * t.powi(j as i32))
            .collect()
    }
    /// (i, j) of every coefficient, in index order.
    pub fn powers(&self) -> Vec<(u32, u32)> {
        (0..=self.beta)
            .flat_map(|i| (0..=self.theta).map(move |j| (i, j)))
            .collect()
    }
}

/// What a Table 20 constraint fixes: the polynomial's value or its slope in β.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// $`P`$.
    Value,
    /// $`\partial P/\partial\beta`$ (rows 8–10; the variable was lost in the extraction,
    /// see the derivation), in the scaled variable: $`\partial P/\partial b`$.
    DBeta,
}

/// Where a Table 20 constraint holds, in the scaled variables $`b = \beta/S`$,
/// $`t = \theta/S`$ ($`S = \pi/2`$).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Locus {
    /// The line $`b = b_0`$ for every θ ("P(β₀, θ) = …").
    Beta(f64),
    /// The line $`t = t_0`$ for every β ("P(β, θ₀) = …").
    Theta(f64),
    /// The point $`(b_0, t_0)`$.
    Point(f64, f64),
}

/// One equality constraint of Table 20: `quantity` at `locus` equals `value`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Constraint {
    /// Its number in Table 20.
    pub no: u8,
    /// As printed (with ∂ read as ∂/∂β).
    pub text: &'static str,
    /// Value or slope.
    pub quantity: Quantity,
    /// Where.
    pub locus: Locus,
    /// The right-hand side.
    pub value: f64,
}

const fn con(
    no: u8,
    text: &'static str,
    quantity: Quantity,
    locus: Locus,
    value: f64,
) -> Constraint {
    Constraint {
        no,
        text,
        quantity,
        locus,
        value,
    }
}

/// The ten equality constraints of Table 20 (domain β ∈ [0°, 90°], θ ∈ [−90°, 90°]), the
/// one table the fit ([`fit_polynomial`]), the audit check and the tests use.
pub const TABLE20: [Constraint; 10] = {
    use Locus::*;
    use Quantity::*;
    [
        con(1, "P(0°, θ) = 0", Value, Beta(0.0), 0.0),
        con(2, "P(90°, θ) = 0", Value, Beta(1.0), 0.0),
        con(3, "P(90°, 0°) = 0", Value, Point(1.0, 0.0), 0.0),
        con(4, "P(β, −90°) = 0", Value, Theta(-1.0), 0.0),
        con(5, "P(β, 90°) = 0", Value, Theta(1.0), 0.0),
        con(6, "P(β, −90°) = −1.9", Value, Theta(-1.0), -1.9),
        con(7, "P(β, 90°) = 1.9", Value, Theta(1.0), 1.9),
        con(8, "∂P/∂β(0°, θ) = 0", DBeta, Beta(0.0), 0.0),
        con(9, "∂P/∂β(90°, θ) = 0", DBeta, Beta(1.0), 0.0),
        con(10, "∂P/∂β(90°, 0°) = 0", DBeta, Point(1.0, 0.0), 0.0),
    ]
};

/// Constraint `no` of Table 20 (1 … 10).
const fn row(no: usize) -> Constraint {
    TABLE20[no - 1]
}

/// Our reading of Table 20: the constraints adopted for Cx, Cy, Cz, Crx, Cry, Crz (from
/// the footnotes' symmetry arguments; redundant *3 rows included, they cost nothing).
pub const TABLE20_MAP: [&[Constraint]; 6] = [
    &[row(1), row(4), row(5), row(9), row(10)],
    &[row(2), row(3), row(4), row(5), row(8), row(10)],
    &[row(3), row(6), row(7), row(8), row(9), row(10)],
    &[row(2), row(3), row(4), row(5), row(8), row(10)],
    &[row(1), row(4), row(5), row(9), row(10)],
    &[row(1), row(2), row(3), row(4), row(5)],
];

/// Table 20 constraint `no`, if there is one.
pub fn table20(no: u8) -> Option<&'static Constraint> {
    TABLE20.iter().find(|c| c.no == no)
}

impl std::fmt::Display for Constraint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} ({})", self.no, self.text)
    }
}

impl Constraint {
    /// The rows $`(A_k, r_k)`$ of the constraint in the scaled coefficients $`a_{ij}`$.
    ///
    /// On a line the constraint is a polynomial identity in the free variable: every
    /// power of it must match, one row per power. With
    /// $`q_j = \sum_i a_{ij} b_0^i`$ (value) or $`\sum_{i\ge 1} i\,a_{ij} b_0^{i-1}`$ (slope)
    /// on $`b = b_0`$: $`q_j = v\,\delta_{j0}`$; on $`t = t_0`$, with
    /// $`q_i = \sum_j a_{ij} t_0^j`$: $`q_i = v\,\delta_{i0}`$ (value) or
    /// $`i\,q_i = v\,\delta_{i1}`$ for $`i \ge 1`$ (slope); at a point, one row.
    pub fn rows(&self, deg: Degree) -> Vec<(Vec<f64>, f64)> {
        let p = deg.len();
        let row = |f: &dyn Fn(u32, u32) -> f64| -> Vec<f64> {
            let mut r = vec![0.0; p];
            for (i, j) in deg.powers() {
                r[deg.index(i, j)] = f(i, j);
            }
            r
        };
        let pw = |x: f64, n: u32| x.powi(n as i32);
        // ∂/∂b of b^i at b0 (value: b0^i).
        let in_b = |b0: f64, i: u32| match self.quantity {
            Quantity::Value => pw(b0, i),
            Quantity::DBeta if i >= 1 => i as f64 * pw(b0, i - 1),
            Quantity::DBeta => 0.0,
        };
        let v = self.value;
        match self.locus {
            Locus::Beta(b0) => (0..=deg.theta)
                .map(|jj| {
                    (
                        row(&|i, j| if j == jj { in_b(b0, i) } else { 0.0 }),
                        if jj == 0 { v } else { 0.0 },
                    )
                })
                .collect(),
            Locus::Theta(t0) => {
                let (first, rhs_at) = match self.quantity {
                    Quantity::Value => (0, 0),
                    Quantity::DBeta => (1, 1),
                };
                (first..=deg.beta)
                    .map(|ii| {
                        let factor = match self.quantity {
                            Quantity::Value => 1.0,
                            Quantity::DBeta => ii as f64,
                        };
                        (
                            row(&|i, j| if i == ii { factor * pw(t0, j) } else { 0.0 }),
                            if ii == rhs_at { v } else { 0.0 },
                        )
                    })
                    .collect()
            }
            Locus::Point(b0, t0) => vec![(row(&|i, j| in_b(b0, i) * pw(t0, j)), v)],
        }
    }

    /// The (β, θ) (rad) where the constraint is evaluated, `free` (rad) being the
    /// coordinate along its line (ignored at a point).
    pub fn at(&self, free: f64) -> (f64, f64) {
        match self.locus {
            Locus::Beta(b0) => (b0 * SCALE, free),
            Locus::Theta(t0) => (free, t0 * SCALE),
            Locus::Point(b0, t0) => (b0 * SCALE, t0 * SCALE),
        }
    }

    /// The range (rad) of the free coordinate on the fitting domain (β ∈ [0°, 90°],
    /// θ ∈ [−90°, 90°]); `None` at a point.
    pub fn free_range(&self) -> Option<(f64, f64)> {
        match self.locus {
            Locus::Beta(_) => Some((-SCALE, SCALE)),
            Locus::Theta(_) => Some((0.0, SCALE)),
            Locus::Point(..) => None,
        }
    }

    /// Its residual for component `k` of `model` at [`Constraint::at`]`(free)`: the value
    /// minus the right-hand side, or $`\partial P/\partial b = S\,\partial P/\partial\beta`$
    /// (by AD, [`DynModel::jet`]) minus it.
    pub fn residual(&self, model: &dyn DynModel, k: usize, free: f64) -> Result<f64> {
        let (b, t) = self.at(free);
        let j = model.jet(b, t)?;
        Ok(match self.quantity {
            Quantity::Value => j.c[k],
            Quantity::DBeta => j.d_beta[k] * SCALE,
        } - self.value)
    }

    /// The largest |residual| of component `k` of `model` over `n + 1` equally spaced
    /// points of its line (one evaluation at a point).
    pub fn worst_residual(&self, model: &dyn DynModel, k: usize, n: usize) -> Result<f64> {
        let frees: Vec<f64> = match self.free_range() {
            Some((lo, hi)) => (0..=n)
                .map(|m| lo + (hi - lo) * m as f64 / n.max(1) as f64)
                .collect(),
            None => vec![0.0],
        };
        let mut worst = 0.0_f64;
        for x in frees {
            worst = worst.max(self.residual(model, k, x)?.abs());
        }
        Ok(worst)
    }
}

/// A rational number for the exact elimination of the constraint rows.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Q {
    n: i128,
    d: i128,
}

fn gcd(mut a: i128, mut b: i128) -> i128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a.abs()
}

impl Q {
    const ZERO: Q = Q { n: 0, d: 1 };
    fn new(n: i128, d: i128) -> Option<Q> {
        if d == 0 {
            return None;
        }
        let g = gcd(n, d).max(1);
        let s = if d < 0 { -1 } else { 1 };
        Some(Q {
            n: s * n / g,
            d: s * d / g,
        })
    }
    fn mul(self, o: Q) -> Option<Q> {
        Q::new(self.n.checked_mul(o.n)?, self.d.checked_mul(o.d)?)
    }
    fn sub(self, o: Q) -> Option<Q> {
        Q::new(
            self.n
                .checked_mul(o.d)?
                .checked_sub(o.n.checked_mul(self.d)?)?,
            self.d.checked_mul(o.d)?,
        )
    }
    fn inv(self) -> Option<Q> {
        Q::new(self.d, self.n)
    }
    fn to_f64(self) -> f64 {
        self.n as f64 / self.d as f64
    }
}

/// The coefficients that constraint rows `(A_k, r_k)` fix whatever the data — those whose
/// unit vector lies in the row space of `A` — with their values. By structure: `A`
/// (small integers for Table 20: b₀ ∈ {0, 1}, t₀ ∈ {−1, 0, 1}, slopes i·b₀^(i−1)) is
/// reduced to row echelon form in exact rational arithmetic; a pivot column whose
/// reduced row has no entry in a free column is fixed, at that row's right-hand side
/// (carried in f64 alongside, so a combination of zero right-hand sides is exactly 0).
/// Rows with non-integer entries fix nothing (empty). An error only if the exact
/// arithmetic overflows.
pub fn pinned_coefficients(
    rows: &[(Vec<f64>, f64)],
    p: usize,
) -> std::result::Result<Vec<(usize, f64)>, String> {
    let overflow = || "the exact elimination of the constraint rows overflowed".to_string();
    let mut m: Vec<(Vec<Q>, f64)> = Vec::new();
    for (r, v) in rows {
        let mut q = Vec::with_capacity(p);
        for &x in r {
            if x.fract() != 0.0 || x.abs() > 2f64.powi(52) {
                return Ok(Vec::new());
            }
            q.push(Q { n: x as i128, d: 1 });
        }
        m.push((q, *v));
    }
    let mut pivots: Vec<usize> = Vec::new();
    let mut rank = 0;
    for col in 0..p {
        let Some(r) = (rank..m.len()).find(|&r| m[r].0[col] != Q::ZERO) else {
            continue;
        };
        m.swap(rank, r);
        let inv = m[rank].0[col].inv().ok_or_else(overflow)?;
        let scale = inv.to_f64();
        for x in m[rank].0.iter_mut() {
            *x = x.mul(inv).ok_or_else(overflow)?;
        }
        m[rank].1 *= scale;
        let (prow, prhs) = m[rank].clone();
        for (i, row) in m.iter_mut().enumerate() {
            let f = row.0[col];
            if i == rank || f == Q::ZERO {
                continue;
            }
            for (x, y) in row.0.iter_mut().zip(&prow) {
                *x = x
                    .sub(f.mul(*y).ok_or_else(overflow)?)
                    .ok_or_else(overflow)?;
            }
            row.1 -= f.to_f64() * prhs;
        }
        pivots.push(col);
        rank += 1;
    }
    let free: Vec<usize> = (0..p).filter(|c| !pivots.contains(c)).collect();
    Ok(pivots
        .iter()
        .enumerate()
        .filter(|(r, _)| free.iter().all(|&c| m[*r].0[c] == Q::ZERO))
        .map(|(r, &c)| (c, m[r].1))
        .collect())
}

/// A fitted polynomial and how it was obtained.
#[derive(Clone, Debug, PartialEq)]
pub struct PolyFit {
    /// Component name.
    pub component: String,
    /// Degrees.
    pub degree: Degree,
    /// Table 20 constraints imposed.
    pub constraints: Vec<Constraint>,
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
        eq214(&self.terms, beta, theta)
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
    constraints: &[Constraint],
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
    let mut a_rows: Vec<(Vec<f64>, f64, Constraint)> = Vec::new();
    for c in constraints {
        for (r, v) in c.rows(deg) {
            a_rows.push((r, v, *c));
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
        let mut bad: Vec<Constraint> = Vec::new();
        let mut worst = 0.0_f64;
        for (row, rhs, con) in &a_rows {
            let res: f64 = row.iter().zip(&a_p).map(|(x, y)| x * y).sum::<f64>() - rhs;
            if res.abs() > tol {
                worst = worst.max(res.abs());
                if !bad.contains(con) {
                    bad.push(*con);
                }
            }
        }
        if !bad.is_empty() {
            bad.sort_by_key(|c| c.no);
            let names: Vec<String> = bad.iter().map(|c| c.to_string()).collect();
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
    let rows: Vec<Vec<f64>> = points.iter().map(|&(b, t)| deg.design_row(b, t)).collect();
    let x = Mat::<f64>::from_fn(m, p, |k, l| rows[k][l]);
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
    // The coefficients the constraints fix whatever the data, at their exact values (a
    // forced zero is written as 0, not as the solve's rounding, e.g. −7e-15).
    let rows: Vec<(Vec<f64>, f64)> = a_rows.iter().map(|(r, v, _)| (r.clone(), *v)).collect();
    for (l, v) in pinned_coefficients(&rows, p).map_err(err)? {
        a[l] = v + 0.0; // (+ 0.0: no −0)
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
        let e = fit_polynomial("Cz", &pts, &y, Degree::max(3), &[TABLE20[4], TABLE20[6]])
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
        let e = fit_polynomial("Cy", &pts, &y, Degree::max(4), &[TABLE20[1], TABLE20[7]])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("under-determined") && e.contains("8 data points"),
            "{e}"
        );
        assert!(table20(11).is_none() && table20(0).is_none());
        assert_eq!(table20(7).map(|c| c.value), Some(1.9));
    }

    #[test]
    fn constraint_rows_are_the_polynomial_identities() {
        // Every Table 20 row, at degree (3, 4), on a random polynomial: the rows applied to
        // its scaled coefficients equal the constraint's quantity at the locus, power by
        // power of the free variable (sampled at 6 points, enough for degree 4).
        let deg = Degree { beta: 3, theta: 4 };
        let a: Vec<f64> = (0..deg.len())
            .map(|n| ((n * 37 % 11) as f64 - 5.0) / 7.0)
            .collect();
        let p = |b: f64, t: f64, d: bool| -> f64 {
            deg.powers()
                .iter()
                .zip(&a)
                .map(|(&(i, j), c)| {
                    let bi = if d {
                        if i == 0 {
                            0.0
                        } else {
                            i as f64 * b.powi(i as i32 - 1)
                        }
                    } else {
                        b.powi(i as i32)
                    };
                    c * bi * t.powi(j as i32)
                })
                .sum()
        };
        for c in TABLE20 {
            let rows = c.rows(deg);
            let q: Vec<f64> = rows
                .iter()
                .map(|(r, _)| r.iter().zip(&a).map(|(x, y)| x * y).sum())
                .collect();
            let d = c.quantity == Quantity::DBeta;
            for x in [-0.9, -0.5, -0.1, 0.2, 0.6, 1.0] {
                let (direct, series) = match c.locus {
                    Locus::Beta(b0) => (
                        p(b0, x, d),
                        q.iter()
                            .enumerate()
                            .map(|(j, v)| v * x.powi(j as i32))
                            .sum::<f64>(),
                    ),
                    Locus::Theta(t0) => {
                        let first = if d { 1 } else { 0 };
                        let s: f64 = q
                            .iter()
                            .enumerate()
                            .map(|(n, v)| {
                                let i = n + first;
                                if d {
                                    v * x.powi(i as i32 - 1)
                                } else {
                                    v * x.powi(i as i32)
                                }
                            })
                            .sum();
                        (p(x, t0, d), s)
                    }
                    Locus::Point(b0, t0) => (p(b0, t0, d), q[0]),
                };
                assert!(
                    (direct - series).abs() < 1e-12,
                    "constraint {}: {direct} vs {series}",
                    c.no
                );
            }
            // The right-hand side sits on the constant power.
            assert_eq!(
                rows.iter().filter(|(_, r)| *r != 0.0).count(),
                usize::from(c.value != 0.0)
            );
        }
    }
}
