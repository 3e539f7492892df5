// A TOML body is checked as an URDF <inertial> is, each mistake at its key.
use screwgen::nalgebra::Vector3;
use screwgen::{Dynamics, Kinematics};

#[derive(Kinematics)]
#[chain(file = "fixtures/bad_inertials.toml", dynamics)]
pub struct Arm;

fn main() {
    // The stub impl keeps the user's calls type-checking.
    let _ = Arm.gravity_torques(&[0.0; 2], &Vector3::new(0.0, 0.0, -9.81));
}
