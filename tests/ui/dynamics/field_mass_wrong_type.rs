use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0], mass = payload, com = [0.2, 0, 0]),
    dynamics,
)]
struct Arm {
    payload: f32,
}

fn main() {}
