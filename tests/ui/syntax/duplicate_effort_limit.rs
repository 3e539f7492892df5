use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0], effort_limit = 87, effort_limit = 12))]
struct Arm;

fn main() {}
