use screwgen::nalgebra::Vector3;
use screwgen::{Dynamics, Kinematics};

#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0], mass = 2, com = [0.2, 0, 0],
             inertia = [[0.1, 0.01, 0], [0.02, 0.1, 0], [0, 0, 0.1]]),
    revolute(omega = [0, 0, 1], q = [0.4, 0, 0], mass = 1, com = [0.6, 0, 0]),
    dynamics,
)]
struct Arm;

fn main() {
    // The stub impl keeps the user's calls type-checking.
    let _ = Arm.gravity_torques(&[0.0; 2], &Vector3::new(0.0, 0.0, -9.81));
}
