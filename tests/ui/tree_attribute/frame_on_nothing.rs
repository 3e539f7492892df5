// A frame whose parent is no joint, and a joint that no frame is behind.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(
    revolute(name = "waist", omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(name = "arm", parent = "waist", omega = [0, 1, 0], q = [0, 0.2, 0.5]),
    frame(name = "hand", parent = "wrist")
)]
pub struct Dangling;

#[derive(Kinematics)]
#[chain(
    revolute(name = "waist", omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(name = "arm", parent = "waist", omega = [0, 1, 0], q = [0, 0.2, 0.5]),
    frame(name = "chest", parent = "waist")
)]
pub struct Unused;

fn main() {}
