//! Sample points of the audit domain.
//!
//! Domain (issue 2): β ∈ ]−180°, 180°], θ ∈ [−80°, 80°], U ∈ [1, 80] m/s, and random
//! smooth coefficient models ([`TrigModel`]). A [`SampleSet`] is drawn from a seed, so the
//! audit's tables are reproducible; it always starts with the special points where the
//! atan2/arccos traps live (β ∈ {0°, ±90°, 180°}) and the domain's corners.

use crate::coefficients::{DynModel, Polynomial, TrigModel};
use crate::error::Result;
use crate::formulation::{Section, Setting};
use crate::frames::{wrap_beta, MeanWind};
use nalgebra::Vector3;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use std::f64::consts::PI;
use std::sync::Arc;

/// Largest |θ| sampled (deg).
pub const THETA_MAX_DEG: f64 = 80.0;
/// Mean wind speed range (m/s).
pub const U_RANGE: (f64, f64) = (1.0, 80.0);
/// Default audit seed.
pub const DEFAULT_SEED: u64 = 20_231_109;
/// Default number of random points (after the special ones).
pub const DEFAULT_POINTS: usize = 200;

/// One point of the audit domain.
#[derive(Clone, Debug)]
pub struct Sample {
    /// Mean wind at the element.
    pub wind: MeanWind,
    /// Section and air.
    pub section: Section,
    /// Coefficient model.
    pub model: Arc<dyn DynModel>,
    /// A unit direction for finite-turbulence checks.
    pub direction: Vector3<f64>,
    /// Whether the model is periodic in β (finite perturbations may cross ±180°).
    pub periodic: bool,
    /// A seed of this sample's own, for checks that draw further random inputs
    /// (e.g. element properties for the structural checks); deterministic.
    pub seed: u64,
}

impl Sample {
    /// A sample with a [`TrigModel`] from `model_seed`.
    pub fn trig(beta: f64, theta: f64, u: f64, model_seed: u64) -> Result<Self> {
        let mut rng = SmallRng::seed_from_u64(model_seed ^ 0x9e37_79b9_7f4a_7c15);
        let d = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        let direction = if d.norm() > 1e-3 {
            d.normalize()
        } else {
            Vector3::new(1.0, 1.0, 1.0).normalize()
        };
        Ok(Self {
            wind: MeanWind::new(wrap_beta(beta), theta, u)?,
            section: Section::default(),
            model: Arc::new(TrigModel::random(model_seed)),
            direction,
            periodic: true,
            seed: model_seed,
        })
    }

    /// A sample with a given (possibly non-periodic) model.
    pub fn with_model(wind: MeanWind, model: Arc<dyn DynModel>, periodic: bool) -> Self {
        Self {
            wind,
            section: Section::default(),
            model,
            direction: Vector3::new(0.6, 0.64, 0.48),
            periodic,
            seed: (wind.beta().to_bits()
                ^ wind.theta().to_bits().rotate_left(17)
                ^ wind.u().to_bits().rotate_left(41)),
        }
    }

    /// The evaluation point for formulations.
    pub fn setting(&self) -> Setting<'_> {
        Setting {
            wind: self.wind,
            section: self.section,
            model: self.model.as_ref(),
        }
    }

    /// A readable description.
    pub fn label(&self) -> String {
        format!(
            "β={:.3}°, θ={:.3}°, U={:.3} m/s, model {}",
            self.wind.beta().to_degrees(),
            self.wind.theta().to_degrees(),
            self.wind.u(),
            self.model.model_name()
        )
    }

    /// A deterministic random generator for this sample (independent of its model's draws).
    pub fn rng(&self) -> SmallRng {
        SmallRng::seed_from_u64(self.seed ^ 0x5851_f42d_4c95_7f2d)
    }

    /// Whether a finite change of β by up to `margin` (rad) may cross the ±180° seam of a
    /// non-periodic model (finite-perturbation checks skip such samples).
    pub fn near_seam(&self, margin: f64) -> bool {
        !self.periodic && PI - self.wind.beta().abs() < margin
    }
}

/// A reproducible set of samples.
#[derive(Clone, Debug)]
pub struct SampleSet {
    /// The seed it was drawn from.
    pub seed: u64,
    /// The samples.
    pub samples: Vec<Sample>,
}

impl SampleSet {
    /// The special points, then `points` random ones drawn from `seed`.
    pub fn new(seed: u64, points: usize) -> Result<Self> {
        let mut samples = Vec::new();
        let example: Arc<dyn DynModel> = Arc::new(Polynomial::example()?);
        let mut k = 0u64;
        for beta_deg in [0.0, 90.0, -90.0, 180.0, 45.0, -135.0] {
            for theta_deg in [0.0, THETA_MAX_DEG, -THETA_MAX_DEG, 7.0] {
                let (b, t) = (f64::to_radians(beta_deg), f64::to_radians(theta_deg));
                samples.push(Sample::trig(b, t, 40.0, seed.wrapping_add(k))?);
                samples.push(Sample::with_model(
                    MeanWind::new(wrap_beta(b), t, 30.0)?,
                    example.clone(),
                    false,
                ));
                k += 1;
            }
        }
        // The Table 20 fit of the Bjørnafjord data (issue 5), extended by eq. (213): periodic
        // and C¹, but only piecewise C² (joins at β = 0, ±90°, 180°), so it is sampled away
        // from those joins, beyond the finite checks' perturbation margin.
        let fitted = crate::coefficients::load("bjornafjord-constrained")?;
        for beta_deg in [30.0, 120.0, -60.0, -150.0] {
            for theta_deg in [0.0, 5.0] {
                samples.push(Sample::with_model(
                    MeanWind::new(f64::to_radians(beta_deg), f64::to_radians(theta_deg), 30.0)?,
                    fitted.clone(),
                    true,
                ));
            }
        }
        for u in [U_RANGE.0, U_RANGE.1] {
            samples.push(Sample::trig(0.3, 0.2, u, seed.wrapping_add(k))?);
            k += 1;
        }
        let mut rng = SmallRng::seed_from_u64(seed);
        for _ in 0..points {
            let beta = rng.random_range(-PI..PI);
            let theta = rng
                .random_range(-THETA_MAX_DEG..=THETA_MAX_DEG)
                .to_radians();
            let u = rng.random_range(U_RANGE.0..=U_RANGE.1);
            let model_seed: u64 = rng.random();
            samples.push(Sample::trig(beta, theta, u, model_seed)?);
        }
        Ok(Self { seed, samples })
    }
}
