// Joints whose parents lead back to themselves: a tree's joints lead down from the base.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(
    revolute(name = "a", parent = "b", omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(name = "b", parent = "a", omega = [0, 1, 0], q = [0, 0, 0.5]),
    frame(name = "hand", parent = "b")
)]
pub struct Looped;

fn main() {}
