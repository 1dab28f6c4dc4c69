//! The author's reference modal model (`data/bridge/reference/`, copied from
//! `../shared/data/author-model/`) and the comparison of a model against it:
//! MAC on girder translations in girder local axes, pairing of isolated modes
//! by MAC and of clusters by subspace MAC.

use nalgebra::DMatrix;
use serde::Serialize;

use super::assembly::BridgeModel;
use super::error::BridgeError;
use super::modal::Modes;

/// Reference frequencies, embedded.
pub const REFERENCE_FREQUENCIES_CSV: &str =
    include_str!("../../data/bridge/reference/mode_frequencies.csv");
/// Reference girder mode shapes, embedded.
pub const REFERENCE_SHAPES_CSV: &str =
    include_str!("../../data/bridge/reference/girder_mode_shapes.csv");

/// Reference clusters (1-based, inclusive): modes 10–24 lie within
/// 0.1663–0.1715 Hz, and 10–11 are a degenerate pair.
pub const DEFAULT_CLUSTERS: &[(usize, usize)] = &[(10, 24)];

/// The reference modal model.
#[derive(Debug, Clone)]
pub struct Reference {
    /// Frequencies (Hz), mode 1 first.
    pub frequencies: Vec<f64>,
    /// Girder translations (x, y, z stacked per node, local axes), one per mode.
    pub translations: Vec<Vec<f64>>,
    /// Number of girder nodes in the shapes.
    pub n_nodes: usize,
}

fn csv_err(path: &str, reason: impl Into<String>) -> BridgeError {
    BridgeError::Csv {
        path: path.to_string(),
        reason: reason.into(),
    }
}

impl Reference {
    /// The embedded reference data.
    pub fn embedded() -> Result<Self, BridgeError> {
        Self::parse(REFERENCE_FREQUENCIES_CSV, REFERENCE_SHAPES_CSV)
    }

    /// Load from a directory holding `mode_frequencies.csv` and `girder_mode_shapes.csv`.
    pub fn from_dir(dir: &str) -> Result<Self, BridgeError> {
        let fp = format!("{dir}/mode_frequencies.csv");
        let sp = format!("{dir}/girder_mode_shapes.csv");
        let f = std::fs::read_to_string(&fp).map_err(|e| BridgeError::io(&fp, e))?;
        let s = std::fs::read_to_string(&sp).map_err(|e| BridgeError::io(&sp, e))?;
        Self::parse(&f, &s)
    }

    /// Parse the two CSV texts.
    pub fn parse(freq_csv: &str, shapes_csv: &str) -> Result<Self, BridgeError> {
        Self::parse_named(
            freq_csv,
            "mode_frequencies.csv",
            shapes_csv,
            "girder_mode_shapes.csv",
        )
    }

    /// Parse the two CSV texts; errors name `fpath` (frequencies) or `spath` (shapes).
    pub fn parse_named(
        freq_csv: &str,
        fpath: &str,
        shapes_csv: &str,
        spath: &str,
    ) -> Result<Self, BridgeError> {
        let mut rdr = csv::Reader::from_reader(freq_csv.as_bytes());
        let mut frequencies = Vec::new();
        for (i, rec) in rdr.records().enumerate() {
            let rec = rec.map_err(|e| csv_err(fpath, e.to_string()))?;
            let mode: usize = rec
                .get(0)
                .and_then(|s| s.trim().parse().ok())
                .ok_or_else(|| csv_err(fpath, format!("row {i}: bad mode number")))?;
            if mode != i + 1 {
                return Err(csv_err(fpath, format!("row {i}: mode {mode} out of order")));
            }
            let f: f64 = rec
                .get(1)
                .and_then(|s| s.trim().parse().ok())
                .ok_or_else(|| csv_err(fpath, format!("row {i}: bad frequency")))?;
            frequencies.push(f);
        }
        let mut rdr = csv::Reader::from_reader(shapes_csv.as_bytes());
        let n_nodes = rdr
            .headers()
            .map_err(|e| csv_err(spath, e.to_string()))?
            .len()
            .checked_sub(2)
            .ok_or_else(|| csv_err(spath, "too few columns"))?;
        let mut translations = vec![vec![0.0; 3 * n_nodes]; frequencies.len()];
        let mut seen = vec![[false; 3]; frequencies.len()];
        for (i, rec) in rdr.records().enumerate() {
            let rec = rec.map_err(|e| csv_err(spath, e.to_string()))?;
            let mode: usize = rec
                .get(0)
                .and_then(|s| s.trim().parse().ok())
                .ok_or_else(|| csv_err(spath, format!("row {i}: bad mode")))?;
            if mode == 0 || mode > frequencies.len() {
                return Err(csv_err(
                    spath,
                    format!("row {i}: mode {mode} has no frequency"),
                ));
            }
            let comp = match rec.get(1).map(str::trim) {
                Some("x") => Some(0),
                Some("y") => Some(1),
                Some("z") => Some(2),
                Some("rx" | "ry" | "rz") => None,
                other => return Err(csv_err(spath, format!("row {i}: bad dof {other:?}"))),
            };
            if let Some(c) = comp {
                if rec.len() != n_nodes + 2 {
                    return Err(csv_err(spath, format!("row {i}: wrong number of columns")));
                }
                for n in 0..n_nodes {
                    let v: f64 = rec
                        .get(n + 2)
                        .and_then(|s| s.trim().parse().ok())
                        .ok_or_else(|| csv_err(spath, format!("row {i}, node {n}: bad value")))?;
                    translations[mode - 1][3 * n + c] = v;
                }
                seen[mode - 1][c] = true;
            }
        }
        if let Some(m) = seen.iter().position(|s| !s.iter().all(|&b| b)) {
            return Err(csv_err(
                spath,
                format!("mode {} lacks a translation row", m + 1),
            ));
        }
        Ok(Self {
            frequencies,
            translations,
            n_nodes,
        })
    }
}

/// Modal assurance criterion $`\mathrm{MAC}(a,b) = \dfrac{(a^\top b)^2}{(a^\top a)(b^\top b)}`$.
pub fn mac(a: &[f64], b: &[f64]) -> f64 {
    let ab: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let aa: f64 = a.iter().map(|x| x * x).sum();
    let bb: f64 = b.iter().map(|x| x * x).sum();
    if aa <= 0.0 || bb <= 0.0 {
        0.0
    } else {
        ab * ab / (aa * bb)
    }
}

/// Orthonormal basis (columns) of the span of `vecs`.
fn orthonormal_basis(vecs: &[&[f64]]) -> DMatrix<f64> {
    let n = vecs.first().map_or(0, |v| v.len());
    let a = DMatrix::from_fn(n, vecs.len(), |i, j| vecs[j][i]);
    a.qr().q()
}

/// Subspace MAC of two equal-dimension sets: the squared cosines of the
/// principal angles $`\sigma_i^2`$ of $`Q_a^\top Q_b`$, descending.
pub fn principal_cos2(a: &[&[f64]], b: &[&[f64]]) -> Vec<f64> {
    let qa = orthonormal_basis(a);
    let qb = orthonormal_basis(b);
    let s = (qa.transpose() * qb).singular_values();
    let mut v: Vec<f64> = s.iter().map(|x| (x * x).min(1.0)).collect();
    v.sort_by(|x, y| y.total_cmp(x));
    v
}

/// Squared norm of the projection of unit `r` on the span of `basis`
/// (the MAC of one mode against a subspace).
pub fn projection_mac(r: &[f64], basis: &[&[f64]]) -> f64 {
    let q = orthonormal_basis(basis);
    let rv = nalgebra::DVector::from_column_slice(r);
    let rr = rv.norm_squared();
    if rr <= 0.0 {
        return 0.0;
    }
    (q.transpose() * rv).norm_squared() / rr
}

/// One reference mode's pairing.
#[derive(Debug, Clone, Serialize)]
pub struct PairedMode {
    /// Reference mode (1-based).
    pub reference: usize,
    /// Paired model mode (1-based).
    pub model: usize,
    /// Reference frequency (Hz).
    pub f_reference: f64,
    /// Paired model frequency (Hz).
    pub f_model: f64,
    /// Relative frequency error $`f_{model}/f_{ref} - 1`$.
    pub rel_error: f64,
    /// MAC of the pair (for clustered modes: of the individually paired modes).
    pub mac: f64,
    /// Cluster index, if clustered.
    pub cluster: Option<usize>,
    /// For clustered modes: the MAC of the reference mode with the model cluster subspace.
    pub subspace_projection: Option<f64>,
}

/// A cluster's subspace comparison.
#[derive(Debug, Clone, Serialize)]
pub struct ClusterPairing {
    /// Reference modes (1-based, inclusive).
    pub reference: (usize, usize),
    /// Model modes paired to the cluster (1-based, ascending).
    pub model: Vec<usize>,
    /// Squared cosines of the principal angles, descending.
    pub principal_cos2: Vec<f64>,
    /// Subspace MAC = the smallest squared cosine (strict measure).
    pub subspace_mac_min: f64,
    /// Mean squared cosine $`\|Q_r^\top Q_m\|_F^2 / s`$.
    pub subspace_mac_mean: f64,
}

/// Comparison of a model with the reference.
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    /// One entry per compared reference mode, in reference order.
    pub pairs: Vec<PairedMode>,
    /// Clusters.
    pub clusters: Vec<ClusterPairing>,
}

/// Pair the first `n_ref` reference modes with the model's modes
/// ([`compare_modes`] with modes $`1..n_{ref}`$).
pub fn compare(
    model: &BridgeModel,
    modes: &Modes,
    reference: &Reference,
    n_ref: usize,
    clusters: &[(usize, usize)],
) -> Result<Comparison, BridgeError> {
    if n_ref > reference.frequencies.len() {
        return Err(BridgeError::Reference(format!(
            "only {} reference modes, {n_ref} requested",
            reference.frequencies.len()
        )));
    }
    let refs: Vec<usize> = (1..=n_ref).collect();
    compare_modes(model, modes, reference, &refs, clusters)
}

/// Pair the reference modes `refs` (1-based, ascending, distinct) with the model's modes;
/// no other reference mode takes part (so a calibration on a subset never sees the
/// others, not even in the pairing).
///
/// Clusters are paired first: a cluster's members are the reference modes of `refs` in
/// its range (a cluster reaching beyond the last of `refs`, or with one member, is
/// treated as isolated modes); the model modes
/// (not yet taken, among all computed) with the largest projection on the members'
/// subspace are taken; inside a cluster, frequencies are paired in ascending order and
/// each member's individual MAC is reported. Isolated reference modes are then paired
/// greedily by descending MAC with the remaining model modes.
pub fn compare_modes(
    model: &BridgeModel,
    modes: &Modes,
    reference: &Reference,
    refs: &[usize],
    clusters: &[(usize, usize)],
) -> Result<Comparison, BridgeError> {
    if reference.n_nodes != model.geometry.n_girder_nodes() {
        return Err(BridgeError::Reference(format!(
            "reference has {} girder nodes, model {}",
            reference.n_nodes,
            model.geometry.n_girder_nodes()
        )));
    }
    if refs.windows(2).any(|w| w[0] >= w[1]) || refs.first() == Some(&0) {
        return Err(BridgeError::Reference(
            "reference modes must be 1-based, ascending and distinct".into(),
        ));
    }
    if let Some(&last) = refs.last() {
        if last > reference.frequencies.len() {
            return Err(BridgeError::Reference(format!(
                "only {} reference modes, mode {last} requested",
                reference.frequencies.len()
            )));
        }
    }
    let n_ref = refs.len();
    let last_ref = refs.last().copied().unwrap_or(0);
    if n_ref > modes.len() {
        return Err(BridgeError::Reference(format!(
            "only {} model modes for {n_ref} reference modes",
            modes.len()
        )));
    }
    let nm = modes.len();
    let model_vecs: Vec<Vec<f64>> = (0..nm)
        .map(|k| model.girder_translations(modes, k))
        .collect();
    let mut taken = vec![false; nm];
    let mut pairs: Vec<Option<PairedMode>> = vec![None; n_ref];
    let mut cluster_out = Vec::new();
    for (ci, &(a, b)) in clusters.iter().enumerate() {
        // positions in `refs` of the cluster's members
        let members: Vec<usize> = (0..n_ref)
            .filter(|&i| refs[i] >= a && refs[i] <= b)
            .collect();
        if a == 0 || b < a || b > last_ref || members.len() < 2 {
            continue;
        }
        let member_vecs: Vec<&[f64]> = members
            .iter()
            .map(|&i| reference.translations[refs[i] - 1].as_slice())
            .collect();
        let qr = orthonormal_basis(&member_vecs);
        let mut scored: Vec<(usize, f64)> = (0..nm)
            .filter(|k| !taken[*k])
            .map(|k| {
                let v = nalgebra::DVector::from_column_slice(&model_vecs[k]);
                let vv = v.norm_squared().max(f64::MIN_POSITIVE);
                (k, (qr.transpose() * v).norm_squared() / vv)
            })
            .collect();
        scored.sort_by(|x, y| y.1.total_cmp(&x.1).then(x.0.cmp(&y.0)));
        let s = members.len();
        if scored.len() < s {
            return Err(BridgeError::Reference(
                "not enough model modes for a cluster".into(),
            ));
        }
        let mut chosen: Vec<usize> = scored[..s].iter().map(|x| x.0).collect();
        chosen.sort_unstable();
        for &k in &chosen {
            taken[k] = true;
        }
        let mvecs: Vec<&[f64]> = chosen.iter().map(|&k| model_vecs[k].as_slice()).collect();
        let cos2 = principal_cos2(&member_vecs, &mvecs);
        let mean = cos2.iter().sum::<f64>() / s as f64;
        let min = cos2.last().copied().unwrap_or(0.0);
        for (i, &pos) in members.iter().enumerate() {
            let (r, k) = (refs[pos] - 1, chosen[i]);
            pairs[pos] = Some(PairedMode {
                reference: r + 1,
                model: k + 1,
                f_reference: reference.frequencies[r],
                f_model: modes.frequency_hz(k),
                rel_error: modes.frequency_hz(k) / reference.frequencies[r] - 1.0,
                mac: mac(&reference.translations[r], &model_vecs[k]),
                cluster: Some(ci),
                subspace_projection: Some(projection_mac(&reference.translations[r], &mvecs)),
            });
        }
        cluster_out.push(ClusterPairing {
            reference: (refs[members[0]], refs[members[s - 1]]),
            model: chosen.iter().map(|k| k + 1).collect(),
            principal_cos2: cos2,
            subspace_mac_min: min,
            subspace_mac_mean: mean,
        });
    }
    let isolated: Vec<usize> = (0..n_ref).filter(|i| pairs[*i].is_none()).collect();
    let mut cand: Vec<(f64, usize, usize)> = Vec::new();
    for &i in &isolated {
        for k in 0..nm {
            if !taken[k] {
                cand.push((
                    mac(&reference.translations[refs[i] - 1], &model_vecs[k]),
                    i,
                    k,
                ));
            }
        }
    }
    cand.sort_by(|x, y| y.0.total_cmp(&x.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
    for (m, i, k) in cand {
        if pairs[i].is_some() || taken[k] {
            continue;
        }
        taken[k] = true;
        let r = refs[i] - 1;
        pairs[i] = Some(PairedMode {
            reference: r + 1,
            model: k + 1,
            f_reference: reference.frequencies[r],
            f_model: modes.frequency_hz(k),
            rel_error: modes.frequency_hz(k) / reference.frequencies[r] - 1.0,
            mac: m,
            cluster: None,
            subspace_projection: None,
        });
    }
    let pairs = pairs
        .into_iter()
        .enumerate()
        .map(|(i, p)| {
            p.ok_or_else(|| BridgeError::Reference(format!("reference mode {} unpaired", refs[i])))
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Comparison {
        pairs,
        clusters: cluster_out,
    })
}
