//! Inverse velocity (exact, damped, redundant) and statics on arbitrary
//! finite and non-finite input: non-finite input is an error; finite input
//! is `Ok` with finite results, or an error that says why (singular, or a
//! result out of range), never `Ok` with ∞ or NaN.

use arbitrary::Arbitrary;
use screwgen::nalgebra::{SMatrix, SVector};
use screwgen::{
    damped_inverse_velocity, inverse_velocity, joint_torques, redundant_inverse_velocity,
    wrench_from_joint_torques, Damping, JacobianError,
};

#[derive(Arbitrary, Debug)]
pub struct Input {
    jacobian: [f64; 42],
    twist: [f64; 6],
    null_space: [f64; 7],
    threshold: f64,
    max_damping: f64,
}

fn finite<const D: usize>(vector: &SVector<f64, D>) -> bool {
    vector.iter().all(|value| value.is_finite())
}

/// An error finite input may give.
fn is_expected(error: &JacobianError) -> bool {
    matches!(
        error,
        JacobianError::Singular { .. }
            | JacobianError::NotRepresentable { .. }
            | JacobianError::NotSquare { .. }
            | JacobianError::InvalidParameter { .. }
    )
}

/// The target's body: the `Input` libFuzzer's bytes decode to.
pub fn run(input: Input) {
    let square = SMatrix::<f64, 6, 6>::from_fn(|i, j| input.jacobian[i * 6 + j]);
    let wide = SMatrix::<f64, 6, 7>::from_fn(|i, j| input.jacobian[i * 7 + j]);
    let twist = SVector::<f64, 6>::from(input.twist);
    let null_space = SVector::<f64, 7>::from(input.null_space);
    let damping = Damping {
        threshold: input.threshold,
        max_damping: input.max_damping,
    };
    let all_finite = finite(&twist)
        && finite(&null_space)
        && input.jacobian.iter().all(|value| value.is_finite());
    let check = |name: &str, result: Result<Vec<f64>, JacobianError>| match result {
        Ok(values) => assert!(
            values.iter().all(|value| value.is_finite()),
            "{name}: Ok({values:?}) from {input:?}"
        ),
        Err(error) => assert!(
            !all_finite || is_expected(&error),
            "{name}: {error} from finite input"
        ),
    };
    let as_vec = |v: SVector<f64, 6>| v.iter().copied().collect::<Vec<_>>();
    let as_vec7 = |v: SVector<f64, 7>| v.iter().copied().collect::<Vec<_>>();
    check(
        "inverse_velocity",
        inverse_velocity(&square, &twist).map(as_vec),
    );
    for (name, damping) in [("default", Damping::default()), ("fuzzed", damping)] {
        check(
            name,
            damped_inverse_velocity(&square, &twist, &damping).map(|d| as_vec(d.joint_velocity)),
        );
        check(
            name,
            redundant_inverse_velocity(&wide, &twist, &damping, &null_space)
                .map(|d| as_vec7(d.joint_velocity)),
        );
    }
    check(
        "wrench_from_joint_torques",
        wrench_from_joint_torques(&square, &twist).map(as_vec),
    );
    if all_finite {
        let torques = joint_torques(&wide, &twist);
        assert!(torques.iter().all(|value| !value.is_nan()), "{torques}");
    }
}
