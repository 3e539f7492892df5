// A parent that names no joint: the closest joint is suggested.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(
    revolute(name = "shoulder", omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(name = "elbow", parent = "sholder", omega = [0, 1, 0], q = [0, 0, 0.5]),
    frame(name = "hand", parent = "elbow", g0(translation = [0.3, 0, 0.5]))
)]
pub struct Arm;

fn main() {}
