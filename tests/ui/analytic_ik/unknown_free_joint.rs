use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0], name = "a1"),
    revolute(omega = [0, 1, 0], q = [0, 0, 0.36], name = "a2"),
    revolute(omega = [0, 0, 1], q = [0, 0, 0], name = "a3"),
    revolute(omega = [0, -1, 0], q = [0, 0, 0.78], name = "a4"),
    revolute(omega = [0, 0, 1], q = [0, 0, 0], name = "a5"),
    revolute(omega = [0, 1, 0], q = [0, 0, 1.18], name = "a6"),
    revolute(omega = [0, 0, 1], q = [0, 0, 0], name = "a7"),
    analytic_ik(free = ["a8"]),
)]
struct Iiwa;

fn main() {}
