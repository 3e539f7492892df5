//! Finite numbers whose arithmetic overflows: said so, not reported later
//! as limits that are not ordered ("lower <= upper, found [inf, 1]").
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0], limits = [1e308 * 10, 1]),
    revolute(omega = [0, 0, 1], q = [l1 * (1e300 * 1e10), 0, 0]),
)]
struct Arm {
    l1: f64,
}

#[derive(Kinematics)]
#[chain(scalar = f32, prismatic(v = [1, 0, 0], limits = [0, 1e39]))]
struct Slide;

fn main() {}
