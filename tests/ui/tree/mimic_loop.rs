// Mimic joints that follow each other in a loop have no independent variable.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(urdf = "fixtures/tree.urdf", base = "base", frames = ["left", "loop_b"])]
pub struct Looped;

fn main() {}
