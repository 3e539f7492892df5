use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    analytic_ik(held = ["a1"]),
)]
struct Arm;

fn main() {}
