// A mimic whose master moves none of the listed frames: its variable would
// move nothing the tree computes.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(urdf = "fixtures/tree.urdf", base = "base", frames = ["follower"])]
pub struct Follower;

fn main() {}
