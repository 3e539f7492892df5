use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0], weight = 2, com = [0.2, 0, 0]),
    dynamics,
)]
struct Arm;

fn main() {}
