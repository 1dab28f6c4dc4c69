//! The thesis' sensitivity study of the frequency-domain model (Section 4.2.5, Tables 7–11)
//! in our model, written beside the printed values of `data/response/sensitivity_tables_6_11.csv`.
//!
//! Each table varies one discretisation parameter at load cases 1 (280°) and 2 (340°) and
//! reports max σ along the girder of y, z and r_x as a percentage of a reference run:
//! * Table 7: the number of modes (the 128-bin equal-area grid; reference: the most modes
//!   run, the thesis' 1000 when the run has them);
//! * Table 8: uniform grids of 16 … 4096 bins on 0.002–0.5 Hz (reference: 4096);
//! * Table 9: the highest frequency, 2048 uniform bins from 0.002 Hz (reference: Table 8's
//!   4096 row; 2048 bins is the reading of `data/response/README.md`);
//! * Table 10: the lowest frequency, 2048 uniform bins up to 0.5 Hz (same reference);
//! * Table 11: equal-area grids of 8 … 2048 bins built from the 4096-bin base run at LC1
//!   (same reference).
//!
//! Table 6 (the element length) needs a new bridge model and eigen-solution per row and is
//! not run here.

use super::grid::{self, FrequencyGrid, Weights};
use super::{run_direction, Aero, ResponseProblem, RunConfig};
use crate::error::{Error, Result};

/// The thesis' Tables 6–11 (`table,parameter,parameter_value,…,lc1_y,…,lc2_rx,seed_line`).
pub const TABLES: &str = include_str!("../../data/response/sensitivity_tables_6_11.csv");

/// The two load cases (cardinal directions, deg).
pub const LOAD_CASES: [f64; 2] = [280.0, 340.0];

/// One printed row with ours beside it.
#[derive(Clone, Debug)]
pub struct Row {
    /// The parameter value as printed.
    pub value: f64,
    /// The thesis' percentages: LC1 y, z, r_x, LC2 y, z, r_x.
    pub thesis: [f64; 6],
    /// Ours, the same order (NaN where not run).
    pub ours: [f64; 6],
    /// Why a row was not run, if it was not.
    pub note: Option<String>,
}

/// The printed rows of table `t`: (parameter value, six percentages).
pub fn printed(t: u32) -> Result<Vec<(f64, [f64; 6])>> {
    let path = "data/response/sensitivity_tables_6_11.csv";
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(TABLES.as_bytes());
    let mut out = Vec::new();
    for (i, rec) in rdr.records().enumerate() {
        let bad = |m: String| Error::DataFile {
            path: path.into(),
            line: Some(i + 2),
            column: None,
            message: m,
        };
        let rec = rec.map_err(|e| bad(e.to_string()))?;
        let num = |k: usize| -> Result<f64> {
            rec.get(k)
                .and_then(|s| s.parse::<f64>().ok())
                .ok_or_else(|| bad(format!("column {k} is not a number")))
        };
        if num(0)? as u32 != t {
            continue;
        }
        let v = num(2)?;
        let mut p = [0.0; 6];
        for (j, x) in p.iter_mut().enumerate() {
            *x = num(5 + j)?;
        }
        out.push((v, p));
    }
    if out.is_empty() {
        return Err(Error::Invalid(format!(
            "no printed rows for table {t} (tables 7–11 are run; 6 needs a model per element length)"
        )));
    }
    Ok(out)
}

/// max σ of y, z, r_x along the girder at both load cases.
fn max_yzrx(problem: &ResponseProblem, aero: &Aero, cfg: &RunConfig) -> Result<[f64; 6]> {
    let mut out = [0.0; 6];
    for (l, &d) in LOAD_CASES.iter().enumerate() {
        let r = run_direction(problem, aero, cfg, d)?;
        let m = r.max_sigma();
        out[3 * l] = m[1].0;
        out[3 * l + 1] = m[2].0;
        out[3 * l + 2] = m[3].0;
    }
    Ok(out)
}

fn percent(a: &[f64; 6], reference: &[f64; 6]) -> [f64; 6] {
    std::array::from_fn(|i| 100.0 * a[i] / reference[i])
}

/// Run table `t` (7–11) with the aerodynamics `aero`. `problem` carries the most modes
/// Table 7 may use; `cfg` the wind and the adopted grid (`cfg.grid`, for Table 7).
/// `progress` is called after each row.
pub fn run(
    t: u32,
    problem: &ResponseProblem,
    aero: &Aero,
    cfg: &RunConfig,
    weights: Weights,
    progress: &dyn Fn(usize, usize),
) -> Result<Vec<Row>> {
    let rows = printed(t)?;
    let uncheck = |grid: FrequencyGrid| RunConfig {
        grid,
        check_grid: false,
        spectra_nodes: Vec::new(),
        ..cfg.clone()
    };
    let reference_4096 = || -> Result<[f64; 6]> {
        max_yzrx(
            problem,
            aero,
            &uncheck(FrequencyGrid::uniform(0.002, 0.5, 4096, weights)?),
        )
    };
    let n = rows.len();
    let mut out = Vec::with_capacity(n);
    match t {
        7 => {
            let have = problem.base.omega.len();
            let counts: Vec<usize> = rows.iter().map(|r| r.0 as usize).collect();
            let nref = counts
                .iter()
                .copied()
                .filter(|&c| c <= have)
                .max()
                .unwrap_or(have);
            let cfg7 = uncheck(cfg.grid.clone());
            let reference = max_yzrx(&problem.truncated(nref)?, aero, &cfg7)?;
            for (i, (v, p)) in rows.into_iter().enumerate() {
                let m = v as usize;
                let ours = if m <= have {
                    percent(&max_yzrx(&problem.truncated(m)?, aero, &cfg7)?, &reference)
                } else {
                    [f64::NAN; 6]
                };
                out.push(Row {
                    value: v,
                    thesis: p,
                    ours,
                    note: None,
                });
                progress(i + 1, n);
            }
        }
        8 => {
            let reference = reference_4096()?;
            for (i, (v, p)) in rows.into_iter().enumerate() {
                let g = FrequencyGrid::uniform(0.002, 0.5, v as usize, weights)?;
                let ours = percent(&max_yzrx(problem, aero, &uncheck(g))?, &reference);
                out.push(Row {
                    value: v,
                    thesis: p,
                    ours,
                    note: None,
                });
                progress(i + 1, n);
            }
        }
        9 | 10 => {
            let reference = reference_4096()?;
            for (i, (v, p)) in rows.into_iter().enumerate() {
                let g = if t == 9 {
                    FrequencyGrid::uniform(0.002, v, 2048, weights)?
                } else {
                    FrequencyGrid::uniform(v, 0.5, 2048, weights)?
                };
                // a cut-off beyond the hydrodynamic database's frequencies is not run (never
                // extrapolated): the row says why
                let outside = problem
                    .hydro
                    .as_ref()
                    .and_then(|h| h.check_covers(&g.f).err());
                let (ours, note) = match outside {
                    Some(e) => ([f64::NAN; 6], Some(e.to_string())),
                    None => (
                        percent(&max_yzrx(problem, aero, &uncheck(g))?, &reference),
                        None,
                    ),
                };
                out.push(Row {
                    value: v,
                    thesis: p,
                    ours,
                    note,
                });
                progress(i + 1, n);
            }
        }
        11 => {
            let base_grid = FrequencyGrid::uniform(0.002, 0.5, 4096, weights)?;
            let reference = max_yzrx(problem, aero, &uncheck(base_grid.clone()))?;
            let env = envelopes(problem, aero, &uncheck(base_grid.clone()))?;
            for (i, (v, p)) in rows.into_iter().enumerate() {
                let g = grid::equal_area(&base_grid.f, &env, v as usize, 0, weights)?;
                let ours = percent(&max_yzrx(problem, aero, &uncheck(g))?, &reference);
                out.push(Row {
                    value: v,
                    thesis: p,
                    ours,
                    note: None,
                });
                progress(i + 1, n);
            }
        }
        _ => {
            return Err(Error::Invalid(format!(
                "sensitivity table {t}: tables 7, 8, 9, 10 and 11 can be run"
            )))
        }
    }
    Ok(out)
}

/// The six local DOF envelopes (maximum over the girder nodes of the auto-spectra) of the
/// base case (LC1) on `cfg.grid` (`derivations/response.md` § 9, steps 1–2).
pub fn envelopes(problem: &ResponseProblem, aero: &Aero, cfg: &RunConfig) -> Result<[Vec<f64>; 6]> {
    let ng = problem.girder.nodes.len();
    let c = RunConfig {
        spectra_nodes: (0..ng).collect(),
        ..cfg.clone()
    };
    let r = run_direction(problem, aero, &c, LOAD_CASES[0])?;
    let nb = c.grid.len();
    Ok(std::array::from_fn(|d| {
        (0..nb)
            .map(|k| r.spectra.iter().map(|(_, s)| s[d][k]).fold(0.0, f64::max))
            .collect()
    }))
}

/// Table `t` as CSV: the parameter, then the thesis' and our percentages.
pub fn to_csv(rows: &[Row]) -> String {
    let mut s = String::from(
        "parameter_value,thesis_lc1_y,thesis_lc1_z,thesis_lc1_rx,thesis_lc2_y,thesis_lc2_z,thesis_lc2_rx,\
         ours_lc1_y,ours_lc1_z,ours_lc1_rx,ours_lc2_y,ours_lc2_z,ours_lc2_rx\n",
    );
    for r in rows {
        s.push_str(&format!("{}", r.value));
        for v in r.thesis {
            s.push_str(&format!(",{v:.1}"));
        }
        for v in r.ours {
            s.push_str(&format!(",{v:.2}"));
        }
        s.push('\n');
    }
    s
}

/// Table `t` as markdown, thesis / ours per cell.
pub fn to_markdown(t: u32, rows: &[Row]) -> String {
    let mut s = format!(
        "Table {t}: max σ in % of the reference, thesis / ours.\n\n| value | LC1 y | LC1 z | LC1 r_x | LC2 y | LC2 z | LC2 r_x |\n|---:|---:|---:|---:|---:|---:|---:|\n"
    );
    for r in rows {
        s.push_str(&format!("| {} |", r.value));
        for i in 0..6 {
            if r.ours[i].is_finite() {
                s.push_str(&format!(" {:.1} / {:.1} |", r.thesis[i], r.ours[i]));
            } else {
                s.push_str(&format!(" {:.1} / – |", r.thesis[i]));
            }
        }
        s.push('\n');
    }
    for r in rows {
        if let Some(n) = &r.note {
            s.push_str(&format!("\nNot run, {}: {n}\n", r.value));
        }
    }
    s
}
