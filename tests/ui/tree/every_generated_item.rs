//! One mistake in a tree, one error: every generated item of a tree is still
//! there for the user's code (no follow-on "no method" errors).
use screwgen::{Chain, Kinematics, Tree};

#[derive(Kinematics)]
#[chain(urdf = "fixtures/tree.urdf", base = "base", frames = ["left", "rihgt"])]
struct Robot;

fn main() {
    let theta = [0.0; Robot::DOF];
    let _ = Robot::JOINT_NAMES.len();
    let names: [&str; 2] = Robot::FRAME_NAMES;
    let _ = names;
    let _ = Robot.frame_poses(&theta);
    let _ = Robot.frame_spatial_jacobians(&theta);
    let _ = Robot.frame_body_jacobians(&theta);
    let _ = Robot.frame_kinematics(&theta);
    let _ = Robot.frame(1).forward_kinematics(&theta);
    let tree: screwgen::PoeTree<f64, 0, 2, 3> = Robot.to_poe_tree().unwrap();
    let _ = tree.frame_poses(&theta);
}
