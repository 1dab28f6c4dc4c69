//! The eq 213 symmetry of the buffeting matrices and flutter derivatives of each
//! formulation (issue 12, item 5; `derivations/cosine-rule.md`, "Symmetry"), for models that
//! obey eq 213: the shipped constrained and 2D fits and random trigonometric models with
//! the eq 213 parities. `example.json` is not symmetric and is not used.
//!
//! In Gw components, with $`\Pi = \operatorname{diag}(1,-1,1,-1,1,-1)`$ and $`P = \operatorname{diag}(1,-1,1)`$:
//! $`A_b(\beta') = \Pi A_b(\beta)P`$, $`A_{\Delta,\dot\Delta}(\beta') = \Pi A(\beta)\Pi`$ for β′ = −β and 180° − β,
//! hence $`A(\beta - 180°) = A(\beta)`$; the flutter derivatives are all even under −β, and
//! under 180° − β P5, P6, H2, H3, H5, H6, A1, A4 are odd and the others even.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};
use proptest::prelude::*;
use skewwind::audit::rel_err;
use skewwind::coefficients::{c_ls, load, symmetry, CoefficientModel, DynModel, TrigModel};
use skewwind::flutter::derivatives_jacobian;
use skewwind::formulation::cosine::COSINE;
use skewwind::formulation::costa2d::{band, COSTA2D, COSTA2D1D};
use skewwind::formulation::costa3d::COSTA3D;
use skewwind::formulation::normal::NORMAL;
use skewwind::formulation::{DynFormulation, Linearisation, Section, Setting};
use skewwind::frames::MeanWind;
use skewwind::scalar::{c, Real};
use std::sync::Arc;

/// The flutter derivatives odd under β → 180° − β (indices of P1 … A6).
const ODD_Y: [usize; 8] = [4, 5, 7, 8, 10, 11, 12, 15];

fn pi6() -> Matrix6<f64> {
    Matrix6::from_diagonal(&Vector6::new(1.0, -1.0, 1.0, -1.0, 1.0, -1.0))
}

fn p3() -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0))
}

fn at<'a>(m: &'a dyn DynModel, beta: f64, theta: f64) -> Setting<'a> {
    Setting {
        wind: MeanWind::from_degrees(beta, theta, 30.0).unwrap(),
        section: Section::default(),
        model: m,
    }
}

/// The mirrored linearisation $`(\Pi A_b P, \Pi A_\Delta\Pi, \Pi A_{\dot\Delta}\Pi)`$, stacked.
fn mirrored(l: &Linearisation) -> Vec<f64> {
    let (p, q) = (pi6(), p3());
    [
        (p * l.a_b * q).as_slice(),
        (p * l.a_delta * p).as_slice(),
        (p * l.a_deltadot * p).as_slice(),
    ]
    .concat()
}

fn stacked(l: &Linearisation) -> Vec<f64> {
    [
        l.a_b.as_slice(),
        l.a_delta.as_slice(),
        l.a_deltadot.as_slice(),
    ]
    .concat()
}

/// The largest symmetry error of `f` at (β, θ): (matrices, flutter derivatives).
fn symmetry_errors(f: &dyn DynFormulation, m: &dyn DynModel, beta: f64, theta: f64) -> (f64, f64) {
    let l = f.linearise(&at(m, beta, theta)).unwrap();
    let d = derivatives_jacobian(f, &at(m, beta, theta)).unwrap();
    let mut em = 0.0_f64;
    let mut ed = 0.0_f64;
    for (b2, odd) in [(-beta, false), (180.0 - beta, true), (beta - 180.0, true)] {
        let s2 = at(m, b2, theta);
        let l2 = f.linearise(&s2).unwrap();
        let want = if b2 == beta - 180.0 {
            stacked(&l)
        } else {
            mirrored(&l)
        };
        em = em.max(rel_err(&stacked(&l2), &want));
        let mut dw = d.0;
        if odd {
            for i in ODD_Y {
                dw[i] = -dw[i];
            }
        }
        ed = ed.max(rel_err(&derivatives_jacobian(f, &s2).unwrap().0, &dw));
    }
    (em, ed)
}

fn formulations() -> [&'static dyn DynFormulation; 4] {
    [&COSTA3D, &COSTA2D, &COSTA2D1D, &COSINE]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn random_eq213_models_keep_the_symmetry(
        seed in 0u64..1000,
        beta in 0.5f64..89.5,
        theta in -20.0f64..20.0,
    ) {
        let m = TrigModel::symmetric(seed);
        for f in formulations() {
            let (em, ed) = symmetry_errors(f, &m, beta, theta);
            prop_assert!(em < 1e-12 && ed < 1e-12, "{} β {beta} θ {theta}: {em:e} {ed:e}", f.info().id);
        }
    }
}

/// The shipped eq 213 fits, inside the ±90° band of the 2D formulations too.
#[test]
fn the_shipped_fits_keep_the_symmetry_inside_the_band_too() {
    let cons = load("bjornafjord-constrained").unwrap();
    let two = load("bjornafjord-2d").unwrap();
    let mut in_band = 0;
    for beta in [3.0, 27.0, 55.0, 76.0, 80.0, 86.0, 89.0] {
        for theta in [-8.0, 0.0, 2.5, 6.0] {
            in_band += usize::from(band::in_band(&at(cons.as_ref(), beta, theta).wind));
            for f in formulations() {
                let (em, ed) = symmetry_errors(f, cons.as_ref(), beta, theta);
                assert!(
                    em < 1e-12 && ed < 1e-12,
                    "{} β {beta} θ {theta}: {em:e} {ed:e}",
                    f.info().id
                );
            }
            for f in [&COSTA3D as &dyn DynFormulation, &COSTA2D, &COSINE] {
                let (em, ed) = symmetry_errors(f, two.as_ref(), beta, theta);
                assert!(
                    em < 1e-12 && ed < 1e-12,
                    "2d fit {} β {beta} θ {theta}",
                    f.info().id
                );
            }
        }
    }
    assert!(in_band >= 8, "{in_band} band points");
}

/// normal exists at 0° and 180° only: for an eq 213 model its Gw matrices are equal there
/// (Π = +1 on all its non-zero rows and columns) and its flutter derivatives follow the
/// 180° − β parity.
#[test]
fn normal_at_180_mirrors_0() {
    let cons = load("bjornafjord-constrained").unwrap();
    let trig = TrigModel::symmetric(11);
    for m in [cons.as_ref(), &trig as &dyn DynModel] {
        for theta in [-6.0, 0.0, 4.0] {
            let (s0, s1) = (at(m, 0.0, theta), at(m, 180.0, theta));
            let (l0, l1) = (
                NORMAL.linearise(&s0).unwrap(),
                NORMAL.linearise(&s1).unwrap(),
            );
            assert!(rel_err(&stacked(&l1), &stacked(&l0)) < 1e-12, "θ {theta}");
            assert!(rel_err(&stacked(&l1), &mirrored(&l0)) < 1e-12, "θ {theta}");
            let mut d0 = derivatives_jacobian(&NORMAL, &s0).unwrap().0;
            for i in ODD_Y {
                d0[i] = -d0[i];
            }
            let d1 = derivatives_jacobian(&NORMAL, &s1).unwrap().0;
            assert!(rel_err(&d1, &d0) < 1e-12, "θ {theta}");
        }
    }
}

/// A mutation: the cosine rule read literally, $`C_k(0,\theta)\cos^2\beta`$ without the eq 213
/// mirror, fed to the 3D force, breaks the y-mirror (relative error about 2) and keeps the x-mirror.
#[derive(Debug)]
struct CosineNoMirror(Arc<dyn DynModel>);

impl CoefficientModel for CosineNoMirror {
    fn name(&self) -> String {
        "cosine rule without the mirror".into()
    }
    fn c_ls<D: Real>(&self, beta: D, theta: D) -> skewwind::Result<Vector6<D>> {
        let c0 = c_ls(self.0.as_ref(), c::<D>(0.0), theta)?;
        let q = beta.cos() * beta.cos();
        let z = c::<D>(0.0);
        Ok(Vector6::new(z, c0[1] * q, c0[2] * q, c0[3] * q, z, z))
    }
}

#[test]
fn the_cosine_rule_without_the_mirror_fails_the_y_mirror() {
    let m = CosineNoMirror(load("bjornafjord-constrained").unwrap());
    let (em, _) = {
        let l = COSTA3D.linearise(&at(&m, 30.0, 2.0)).unwrap();
        let l2 = COSTA3D.linearise(&at(&m, 150.0, 2.0)).unwrap();
        (rel_err(&stacked(&l2), &mirrored(&l)), ())
    };
    assert!(em > 1.0, "{em}");
    // The x-mirror (β → −β) still holds: cos²β is even.
    let l = COSTA3D.linearise(&at(&m, 30.0, 2.0)).unwrap();
    let l2 = COSTA3D.linearise(&at(&m, -30.0, 2.0)).unwrap();
    let ex = rel_err(&stacked(&l2), &mirrored(&l));
    assert!(ex < 1e-12, "{ex}");
    // and the mirror of eq 213 is what the cosine formulation applies:
    let base = load("bjornafjord-constrained").unwrap();
    let (em, ed) = symmetry_errors(&COSINE, base.as_ref(), 30.0, 2.0);
    assert!(em < 1e-12 && ed < 1e-12);
    let _ = symmetry::T_X;
}
