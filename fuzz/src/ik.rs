//! `solve_ik` on arbitrary 3-joint chains, targets, initial guesses and
//! options (iterations bounded by 64, any patience and restarts). It
//! returns (libFuzzer's timeout catches a hang), and `Ok` means θ finite,
//! within the limits, the iteration and restart counts within the options,
//! and converged only within the tolerances.

use arbitrary::Arbitrary;
use screwgen::nalgebra::{Matrix3, Vector3};
use screwgen::{so3_exp, solve_ik, Chain, IkMethod, IkOptions, Joint, PoeChain, Se3};

#[derive(Arbitrary, Debug)]
struct FuzzJoint {
    kind: u8,
    axis: [f64; 3],
    point: [f64; 3],
    pitch: f64,
    limits: Option<(f64, f64)>,
}

#[derive(Arbitrary, Debug)]
pub struct Input {
    joints: [FuzzJoint; 3],
    home: [f64; 6],
    target: [f64; 6],
    guess: [f64; 3],
    method: u8,
    max_iterations: u8,
    patience: Option<u8>,
    max_restarts: Option<u16>,
    tolerances: (f64, f64),
    seed: u64,
}

/// Chain geometry within ±1000 (a finite value out of that range is
/// folded in; NaN and ±∞ become 0.5).
fn moderate(value: f64) -> f64 {
    if value.is_finite() {
        value % 1000.0
    } else {
        0.5
    }
}

fn unit(axis: [f64; 3]) -> Vector3<f64> {
    let axis = Vector3::from(axis.map(moderate));
    let norm = axis.norm();
    if norm > 1e-3 {
        axis / norm
    } else {
        Vector3::z()
    }
}

fn pose(values: [f64; 6]) -> Se3<f64> {
    let values = values.map(moderate);
    let rotation: Matrix3<f64> = so3_exp(&Vector3::new(values[0], values[1], values[2]));
    Se3::from_parts(rotation, Vector3::new(values[3], values[4], values[5]))
}

/// The target's body: the `Input` libFuzzer's bytes decode to.
pub fn run(input: Input) {
    let joints = input.joints.each_ref().map(|joint| {
        let axis = unit(joint.axis);
        let point = Vector3::from(joint.point.map(moderate));
        let base = match joint.kind % 3 {
            0 => Joint::revolute(axis, point),
            1 => Joint::prismatic(axis),
            _ => Joint::helical(axis, point, moderate(joint.pitch)),
        };
        match joint.limits {
            Some((low, high)) => base.with_limits(low, high),
            None => base,
        }
    });
    let Ok(chain) = PoeChain::new(joints, pose(input.home)) else {
        return;
    };
    let options = IkOptions {
        method: [
            IkMethod::LevenbergMarquardt,
            IkMethod::NewtonRaphsonBody,
            IkMethod::NewtonRaphsonSpace,
        ][usize::from(input.method % 3)],
        position_tolerance: input.tolerances.0,
        orientation_tolerance: input.tolerances.1,
        max_iterations: usize::from(input.max_iterations % 64),
        patience: input.patience.map_or(usize::MAX, usize::from),
        max_restarts: input.max_restarts.map_or(usize::MAX, usize::from),
        random_seed: input.seed,
    };
    let target = pose(input.target);
    let Ok(solution) = solve_ik(&chain, &target, &input.guess, &options) else {
        return;
    };
    assert!(solution.iterations <= options.max_iterations);
    assert!(solution.restarts <= options.max_restarts);
    for (index, (value, limit)) in solution.theta.iter().zip(chain.joint_limits()).enumerate() {
        assert!(value.is_finite(), "θ{index} = {value}");
        if let Some([low, high]) = limit {
            assert!(
                low <= *value && *value <= high,
                "θ{index} = {value} outside [{low}, {high}]"
            );
        }
    }
    if solution.status.is_converged() {
        assert!(solution.position_error <= options.position_tolerance);
        assert!(solution.orientation_error <= options.orientation_tolerance);
    }
}
