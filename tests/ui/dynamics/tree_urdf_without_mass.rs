use screwgen::nalgebra::Vector3;
use screwgen::Kinematics;

// tree.urdf has no <inertial>: every link is massless.
#[derive(Kinematics)]
#[chain(urdf = "fixtures/tree.urdf", base = "base", frames = ["pad", "right"], dynamics)]
struct Torso;

fn main() {
    // The stub methods keep the user's calls type-checking.
    let _ = Torso.gravity_torques(&[0.0; 2], &Vector3::new(0.0, 0.0, -9.81));
}
