use screwgen::nalgebra::Vector3;
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(
    revolute(name = "waist", omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(name = "arm", parent = "waist", omega = [0, 1, 0], q = [0, 0.2, 1]),
    frame(name = "hand", parent = "arm"),
    dynamics,
)]
struct Torso;

fn main() {
    // The stub methods keep the user's calls type-checking.
    let _ = Torso.gravity_torques(&[0.0; 2], &Vector3::new(0.0, 0.0, -9.81));
}
