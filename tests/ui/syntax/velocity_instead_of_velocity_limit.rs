use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0], velocity = 3.15))]
struct Arm;

fn main() {}
