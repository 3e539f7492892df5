use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0], velocity_limit = -1))]
struct Arm;

fn main() {}
