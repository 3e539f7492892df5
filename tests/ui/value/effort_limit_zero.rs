use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(prismatic(v = [0, 0, 1], name = "lift", effort_limit = 0.0))]
struct Lift;

fn main() {}
