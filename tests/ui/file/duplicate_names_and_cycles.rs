// URDF structure errors name the file, the line and the offending names:
// a link or joint name written twice, and links that form a cycle with no root.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(urdf = "fixtures/duplicate_names.urdf", base = "base", tip = "tool")]
pub struct Duplicates;

#[derive(Kinematics)]
#[chain(urdf = "fixtures/rootless_cycle.urdf", base = "l2", tip = "l1")]
pub struct Cycle;

fn main() {}
