//! Shared pieces of the integration tests.

use proptest::prelude::*;
use skewwind::audit::Sample;
use std::f64::consts::PI;

/// A random point of the audit domain: β ∈ ]−180°, 180°], θ ∈ [−80°, 80°], U ∈ [1, 80] m/s,
/// and a random smooth coefficient model.
pub fn sample_strategy() -> impl Strategy<Value = Sample> {
    (
        -PI + 1e-9..=PI,
        (-80.0f64..=80.0).prop_map(f64::to_radians),
        1.0f64..=80.0,
        any::<u64>(),
    )
        .prop_map(|(b, t, u, seed)| Sample::trig(b, t, u, seed).expect("in domain"))
}
