// An effort limit must be finite: leave it out for unbounded.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(file = "fixtures/infinite_effort_limit.toml")]
pub struct Gripper;

fn main() {}
