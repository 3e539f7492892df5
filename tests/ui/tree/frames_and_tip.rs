// `frames` is for a tree and `tip` for one serial chain: not both; and
// `frames` names links of a URDF.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(urdf = "fixtures/tree.urdf", base = "base", tip = "left", frames = ["right"])]
pub struct Both;

#[derive(Kinematics)]
#[chain(frames = ["right"], revolute(omega = [0, 0, 1], q = [0, 0, 0]))]
pub struct NoUrdf;

#[derive(Kinematics)]
#[chain(urdf = "fixtures/tree.urdf", base = "base", frames = "left")]
pub struct NotAnArray;

fn main() {}
