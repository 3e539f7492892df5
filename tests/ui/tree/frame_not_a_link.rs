// A `frames` entry that is not a link of the URDF: the closest link is suggested.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(urdf = "fixtures/tree.urdf", base = "base", frames = ["left", "rihgt"])]
pub struct Misspelled;

fn main() {}
