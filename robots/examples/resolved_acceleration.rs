//! A resolved-acceleration controller for UR5 whose tool tracks a circle,
//! with and without the J̇θ̇ term, to show what the term is for.
//!
//! `cargo run --release -p screwgen-robots --example resolved_acceleration`
//!
//! The task is the tool's pose: position on a horizontal circle of radius
//! 0.1 m, once every 2 s, orientation held. With J_h the hybrid Jacobian of
//! the tool origin (rows [ṗ; ω]), e = [p_d − p; log(R_d Rᵀ)] and
//! ė = [ṗ_d; 0] − J_h θ̇, the controller commands
//!
//! θ̈ = J_h⁻¹ (ẍ_d + K_d ė + K_p e − J̇_h θ̇)
//!
//! and the arm (a perfect double integrator of θ̈) is integrated at 1 kHz for
//! 4 s. Without J̇_h θ̇ the controller ignores the centripetal and Coriolis
//! acceleration of the tool, and the gains must fight it: the error is that
//! bias over K_p. Prints the position error over the last 3 s of each run.

use screwgen::nalgebra::{SVector, Vector3, Vector6};
use screwgen::{so3_log, Chain};
use screwgen_robots::Ur5;

const DT: f64 = 1e-3;
const DURATION: f64 = 4.0;
const RADIUS: f64 = 0.1;
const OMEGA: f64 = core::f64::consts::PI; // rad/s: one turn in 2 s
const KP: f64 = 100.0;
const KD: f64 = 20.0; // critically damped: K_d = 2 √K_p

/// The largest and the root-mean-square position error (m) after the first second.
fn track(with_bias: bool) -> (f64, f64) {
    let arm = Ur5;
    let mut theta = [0.3, -1.2, 1.6, -1.9, -1.57, 0.4];
    let mut rates = [0.0; 6];
    let start = arm.forward_kinematics(&theta);
    let centre = start.translation - Vector3::new(RADIUS, 0.0, 0.0);
    let (mut largest, mut squares, mut samples) = (0.0_f64, 0.0, 0usize);
    let steps = (DURATION / DT) as usize;
    for step in 0..steps {
        let t = step as f64 * DT;
        let (s, c) = (OMEGA * t).sin_cos();
        let position = centre + RADIUS * Vector3::new(c, s, 0.0);
        let velocity = RADIUS * OMEGA * Vector3::new(-s, c, 0.0);
        let acceleration = -RADIUS * OMEGA * OMEGA * Vector3::new(c, s, 0.0);

        let pose = arm.forward_kinematics(&theta);
        let jacobian = arm.hybrid_jacobian(&theta, &Vector3::zeros());
        let twist = jacobian * SVector::from(rates);
        let mut error = Vector6::zeros();
        error
            .fixed_rows_mut::<3>(0)
            .copy_from(&(position - pose.translation));
        let turn = so3_log(&(start.rotation * pose.rotation.transpose()));
        error.fixed_rows_mut::<3>(3).copy_from(&turn);
        let mut desired_twist = Vector6::zeros();
        desired_twist.fixed_rows_mut::<3>(0).copy_from(&velocity);
        let mut command = Vector6::zeros();
        command.fixed_rows_mut::<3>(0).copy_from(&acceleration);
        command += KD * (desired_twist - twist) + KP * error;
        if with_bias {
            let derivative = arm.hybrid_jacobian_derivative(&theta, &rates, &Vector3::zeros());
            command -= derivative * SVector::from(rates);
        }
        let theta_ddot = jacobian
            .lu()
            .solve(&command)
            .expect("the circle stays away from singularities");

        if t >= 1.0 {
            let miss = error.fixed_rows::<3>(0).norm();
            largest = largest.max(miss);
            squares += miss * miss;
            samples += 1;
        }
        for i in 0..6 {
            rates[i] += theta_ddot[i] * DT;
            theta[i] += rates[i] * DT;
        }
    }
    (largest, (squares / samples as f64).sqrt())
}

fn main() {
    println!("UR5, tool on a circle of radius {RADIUS} m at {OMEGA:.3} rad/s, K_p = {KP}, K_d = {KD}, dt = {DT} s");
    println!("position error over t in [1, {DURATION}] s:");
    println!("| controller | max error (mm) | rms error (mm) |");
    println!("|---|---|---|");
    for (name, with_bias) in [("with J̇θ̇", true), ("without J̇θ̇", false)] {
        let (largest, rms) = track(with_bias);
        println!("| {name} | {:.3} | {:.3} |", largest * 1e3, rms * 1e3);
    }
}
