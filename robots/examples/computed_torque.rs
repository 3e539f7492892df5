//! Computed-torque control of the UR5 against gravity compensation with PD,
//! in a simulation whose arm is not quite the model.
//!
//! `cargo run --release -p screwgen-robots --example computed_torque`
//!
//! The controller's model is the UR5 generated with `dynamics` from
//! `tests/data/dynamics/ur5.urdf` (the catalog's joints with the inertials
//! the dynamics tests check against Pinocchio). The simulated arm is built
//! from the model's `to_poe_chain()` with every body 5 % heavier (mass,
//! first moment and inertia), and in a second case also carrying a 1 kg
//! payload 6 cm out from the tool flange that the model does not know.
//!
//! The desired motion is smooth in every joint, θ_d,i(t) = θ₀,i + a_i sin(ω_i t)
//! (amplitudes up to 0.6 rad, periods from 1.6 s to 3.9 s), and the arm
//! starts on it (θ = θ_d(0), θ̇ = θ̇_d(0)). With e = θ_d − θ and ė = θ̇_d − θ̇,
//! the two controllers command
//!
//! - computed torque: τ = M(θ) (θ̈_d + K_d ė + K_p e) + C(θ, θ̇) θ̇ + g(θ);
//! - gravity compensation and PD: τ = g(θ) + M̄ (K_p e + K_d ė), M̄ the
//!   diagonal of M at the start, so that each joint alone has the stiffness
//!   and damping it has under computed torque,
//!
//! with K_p = 400 s⁻², K_d = 40 s⁻¹ (critically damped at 20 rad/s). τ is
//! computed at 1 kHz and held for the period; the simulated arm's forward
//! dynamics θ̈ = M⁻¹ (τ − C θ̇ − g) is integrated by RK4 with that step, for
//! 4 s. Printed per run: the largest and the root-mean-square joint error
//! (the largest |e_i| over the joints, rad) and tool position error (m).
//! With the exact model only the zero-order hold's lag is left (it scales
//! with the period: 10× smaller at 10 kHz).

use screwgen::nalgebra::{Matrix3, SVector, Vector3};
use screwgen::{Chain, Dynamics, Inertial, Kinematics, PoeChain};

/// The controller's model: the UR5 with its inertials, generated.
#[derive(Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/ur5.urdf",
    base = "base_link",
    tip = "tool0",
    dynamics
)]
struct Ur5;

/// The control period and the integration step (s).
const DT: f64 = 1e-3;
/// The gains (s⁻², s⁻¹): critically damped at 20 rad/s.
const KP: f64 = 400.0;
const KD: f64 = 40.0;
const GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// θ₀, a and ω of the desired motion (rad, rad, rad/s).
const CENTRE: [f64; 6] = [0.3, -1.2, 1.5, -1.8, -1.5, 0.4];
const AMPLITUDE: [f64; 6] = [0.6, 0.4, 0.5, 0.6, 0.5, 0.6];
const FREQUENCY: [f64; 6] = [1.6, 2.2, 2.6, 3.1, 3.5, 3.9];

type State = (SVector<f64, 6>, SVector<f64, 6>);

/// θ_d, θ̇_d and θ̈_d at time t.
fn desired(t: f64) -> (SVector<f64, 6>, SVector<f64, 6>, SVector<f64, 6>) {
    let (mut theta, mut rate, mut acceleration) =
        (SVector::zeros(), SVector::zeros(), SVector::zeros());
    for i in 0..6 {
        let (a, w) = (AMPLITUDE[i], FREQUENCY[i]);
        let (s, c) = (w * t).sin_cos();
        theta[i] = CENTRE[i] + a * s;
        rate[i] = a * w * c;
        acceleration[i] = -a * w * w * s;
    }
    (theta, rate, acceleration)
}

/// The controllers compared.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Controller {
    /// τ = M (θ̈_d + K_d ė + K_p e) + bias.
    ComputedTorque,
    /// τ = g + M̄ (K_p e + K_d ė).
    GravityAndPd,
}

/// How the simulated arm differs from the model.
#[derive(Clone, Copy, Debug)]
struct Plant {
    /// Every body's mass, first moment and inertia times this (1.05: 5 %
    /// heavier than the model says).
    scale: f64,
    /// A payload at the flange (its inertial in the tool frame), or none.
    payload: Option<Inertial<f64>>,
}

/// The model itself.
const EXACT: Plant = Plant {
    scale: 1.0,
    payload: None,
};

/// 5 % heavier than the model.
const HEAVIER: Plant = Plant {
    scale: 1.05,
    payload: None,
};

/// 5 % heavier, and carrying 1 kg 6 cm out along the tool's z (the inertia
/// of a 10 cm cube about its centre).
fn heavier_with_payload() -> Plant {
    let mass = 1.0;
    let cube = mass * 0.1 * 0.1 / 6.0;
    Plant {
        payload: Some(Inertial::new(
            mass,
            Vector3::new(0.0, 0.0, 0.06),
            Matrix3::identity() * cube,
        )),
        ..HEAVIER
    }
}

/// The simulated arm: the model's chain (`to_poe_chain()`, the same
/// bodies) with every body's inertial parameters scaled and the payload
/// merged into the last body.
fn simulated_arm(plant: Plant) -> PoeChain<f64, 6> {
    let model = Ur5.to_poe_chain().expect("the derive's chain is valid");
    let mut joints = *model.joints();
    for joint in &mut joints {
        let parameters = joint.inertial.to_parameters().map(|p| p * plant.scale);
        joint.inertial = Inertial::from_parameters(&parameters);
    }
    if let Some(payload) = plant.payload {
        let last = &mut joints[5].inertial;
        let mut parameters = last.to_parameters();
        let carried = payload.transformed(model.home_pose()).to_parameters();
        for (p, c) in parameters.iter_mut().zip(carried) {
            *p += c;
        }
        *last = Inertial::from_parameters(&parameters);
    }
    PoeChain::new(joints, *model.home_pose()).expect("heavier bodies keep the chain valid")
}

/// What one run measured.
#[derive(Clone, Copy, Debug, Default)]
struct Tracking {
    /// The largest |e_i| over the joints and the run (rad).
    largest_joint: f64,
    /// The root-mean-square over the run of the largest |e_i| (rad).
    rms_joint: f64,
    /// The largest and the root-mean-square tool position error (m).
    largest_tool: f64,
    rms_tool: f64,
}

/// Tracks the desired motion for `duration` seconds with `controller` on
/// the simulated arm `plant`.
fn track(controller: Controller, plant: Plant, duration: f64) -> Tracking {
    let arm = simulated_arm(plant);
    let gravity = Vector3::from(GRAVITY);
    let (theta0, rate0, _) = desired(0.0);
    let mut state: State = (theta0, rate0);
    let nominal = Ur5.mass_matrix(&theta0.into()).diagonal();
    let mut found = Tracking::default();
    let (mut joint_squares, mut tool_squares) = (0.0, 0.0);
    let steps = (duration / DT).round() as usize;
    for step in 0..steps {
        let t = step as f64 * DT;
        let (theta_d, rate_d, acceleration_d) = desired(t);
        let (theta, rate) = state;
        let (error, rate_error) = (theta_d - theta, rate_d - rate);

        let joint = error.amax();
        let tool = (Ur5.forward_kinematics(&theta_d.into()).translation
            - Ur5.forward_kinematics(&theta.into()).translation)
            .norm();
        found.largest_joint = found.largest_joint.max(joint);
        found.largest_tool = found.largest_tool.max(tool);
        joint_squares += joint * joint;
        tool_squares += tool * tool;

        let (q, qd) = (theta.into(), rate.into());
        let tau = match controller {
            Controller::ComputedTorque => {
                let command = acceleration_d + rate_error * KD + error * KP;
                Ur5.mass_matrix(&q) * command + Ur5.bias_torques(&q, &qd, &gravity)
            }
            Controller::GravityAndPd => {
                Ur5.gravity_torques(&q, &gravity)
                    + nominal.component_mul(&(error * KP + rate_error * KD))
            }
        };
        state = rk4(&arm, state, &tau.into(), &gravity);
    }
    found.rms_joint = (joint_squares / steps as f64).sqrt();
    found.rms_tool = (tool_squares / steps as f64).sqrt();
    found
}

/// One RK4 step of (θ, θ̇)' = (θ̇, θ̈(θ, θ̇, τ)) with τ held.
fn rk4(
    arm: &PoeChain<f64, 6>,
    (theta, rate): State,
    tau: &[f64; 6],
    gravity: &Vector3<f64>,
) -> State {
    let derivative = |theta: SVector<f64, 6>, rate: SVector<f64, 6>| -> State {
        let acceleration = arm
            .forward_dynamics(&theta.into(), &rate.into(), tau, gravity)
            .expect("the UR5's mass matrix is positive definite");
        (rate, acceleration)
    };
    let (k1t, k1r) = derivative(theta, rate);
    let (k2t, k2r) = derivative(theta + k1t * (DT / 2.0), rate + k1r * (DT / 2.0));
    let (k3t, k3r) = derivative(theta + k2t * (DT / 2.0), rate + k2r * (DT / 2.0));
    let (k4t, k4r) = derivative(theta + k3t * DT, rate + k3r * DT);
    (
        theta + (k1t + k2t * 2.0 + k3t * 2.0 + k4t) * (DT / 6.0),
        rate + (k1r + k2r * 2.0 + k3r * 2.0 + k4r) * (DT / 6.0),
    )
}

fn main() {
    let duration = 4.0;
    println!(
        "UR5 tracking a smooth joint trajectory for {duration} s (control at 1 kHz, RK4), \
         K_p = {KP} s⁻², K_d = {KD} s⁻¹"
    );
    println!(
        "{:<26} {:<26} {:>11} {:>11} {:>11} {:>11}",
        "controller", "simulated arm", "max |e| rad", "rms |e| rad", "max tool m", "rms tool m"
    );
    let computed = ("computed torque", Controller::ComputedTorque);
    let pd = ("gravity compensation + PD", Controller::GravityAndPd);
    let payload = heavier_with_payload();
    for ((name, controller), (arm, plant)) in [
        (computed, ("the model", EXACT)),
        (computed, ("5 % heavier", HEAVIER)),
        (pd, ("5 % heavier", HEAVIER)),
        (computed, ("5 % heavier, 1 kg payload", payload)),
        (pd, ("5 % heavier, 1 kg payload", payload)),
    ] {
        let found = track(controller, plant, duration);
        println!(
            "{name:<26} {arm:<26} {:>11.2e} {:>11.2e} {:>11.2e} {:>11.2e}",
            found.largest_joint, found.rms_joint, found.largest_tool, found.rms_tool
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The smoke test `cargo test` runs: the full model tracks, and tracks
    /// far better than gravity compensation with PD; the exact model leaves
    /// only the integration's error.
    #[test]
    fn the_model_tracks_better_than_gravity_compensation() {
        let duration = 2.0;
        let exact = track(Controller::ComputedTorque, EXACT, duration);
        let model = track(Controller::ComputedTorque, HEAVIER, duration);
        let pd = track(Controller::GravityAndPd, HEAVIER, duration);
        // With the exact model, only the zero-order hold's lag is left
        // (θ̈_d changes by up to 60 rad/s³ within a period).
        assert!(exact.largest_joint < 1e-3, "{exact:?}");
        assert!(model.largest_joint < 1e-2, "{model:?}");
        assert!(model.rms_joint * 5.0 < pd.rms_joint, "{model:?} {pd:?}");
        assert!(
            model.largest_tool * 5.0 < pd.largest_tool,
            "{model:?} {pd:?}"
        );
        // The mismatch is felt: a 5 % heavier arm is not the model.
        assert!(
            model.largest_joint > 5.0 * exact.largest_joint,
            "{model:?} {exact:?}"
        );
    }

    #[test]
    fn the_desired_motion_is_consistent() {
        // θ̇_d and θ̈_d are the derivatives of θ_d (central differences).
        let (t, h) = (0.7, 1e-5);
        let (_, rate, acceleration) = desired(t);
        let (before, rate_before, _) = desired(t - h);
        let (after, rate_after, _) = desired(t + h);
        assert!(((after - before) / (2.0 * h) - rate).amax() < 1e-8);
        assert!(((rate_after - rate_before) / (2.0 * h) - acceleration).amax() < 1e-7);
    }
}
