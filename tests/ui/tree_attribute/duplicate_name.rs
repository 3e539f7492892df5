// Two joints, or two frames, with one name: a name must say which one it means.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(
    revolute(name = "waist", omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(name = "arm", parent = "waist", omega = [0, 1, 0], q = [0, 0.2, 0.5]),
    revolute(name = "arm", parent = "waist", omega = [0, 1, 0], q = [0, -0.2, 0.5]),
    frame(name = "hand", parent = "arm"),
    frame(name = "hand", parent = "waist")
)]
pub struct Twice;

fn main() {}
