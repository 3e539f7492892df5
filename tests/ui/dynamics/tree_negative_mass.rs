use screwgen::nalgebra::Vector3;
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(
    revolute(name = "waist", omega = [0, 0, 1], q = [0, 0, 0], mass = 3, com = [0, 0, 0.5]),
    revolute(name = "arm", parent = "waist", omega = [0, 1, 0], q = [0, 0.2, 1], mass = -2, com = [0.2, 0.2, 1]),
    frame(name = "hand", parent = "arm"),
    dynamics,
)]
struct Torso;

fn main() {
    // The stub methods keep the user's calls type-checking.
    let g = Vector3::new(0.0, 0.0, -9.81);
    let _ = Torso.inverse_dynamics(&[0.0; 2], &[0.0; 2], &[0.0; 2], &g);
    let _ = Torso.mass_matrix(&[0.0; 2]);
    let _ = Torso.bias_torques(&[0.0; 2], &[0.0; 2], &g);
    let _ = Torso.forward_dynamics(&[0.0; 2], &[0.0; 2], &[0.0; 2], &g);
}
