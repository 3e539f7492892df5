// A TOML velocity limit is checked as the attribute's is, at its line.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(file = "fixtures/non_positive_velocity_limit.toml")]
pub struct Arm;

fn main() {}
