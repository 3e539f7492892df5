// A tree has no single g0; and `parent` without frames is no tree.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(
    revolute(name = "waist", omega = [0, 0, 1], q = [0, 0, 0]),
    frame(name = "chest", parent = "waist"),
    g0(translation = [0, 0, 1])
)]
pub struct TwoHomes;

#[derive(Kinematics)]
#[chain(
    revolute(name = "waist", omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(name = "arm", parent = "waist", omega = [0, 1, 0], q = [0, 0, 0.5])
)]
pub struct NoFrames;

fn main() {}
