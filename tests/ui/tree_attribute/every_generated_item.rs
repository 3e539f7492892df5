//! One mistake in an attribute tree, one error: the tree's items are still
//! there, with the counts of the attribute.
use screwgen::{Kinematics, Tree};

#[derive(Kinematics)]
#[chain(
    revolute(name = "waist", omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(name = "arm", parent = "wiast", omega = [0, 1, 0], q = [0, 0, 0.5]),
    frame(name = "hand", parent = "arm"),
    frame(name = "chest", parent = "waist")
)]
struct Robot;

fn main() {
    let theta = [0.0; Robot::DOF];
    let names: [&str; 2] = Robot::JOINT_NAMES;
    let frames: [&str; 2] = Robot::FRAME_NAMES;
    let _ = (names, frames);
    let [_hand, _chest] = Robot.frame_poses(&theta);
    let _ = Robot.frame_kinematics(&theta);
    let _ = Robot.to_poe_tree();
}
