// A link listed twice in `frames`: one frame per link.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(urdf = "fixtures/tree.urdf", base = "base", frames = ["left", "right", "left"])]
pub struct Twice;

fn main() {}
