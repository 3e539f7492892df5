//! A tolerance must be a positive number at most 1e-3.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(
    urdf = "fixtures/ur10_calibrated.urdf",
    base = "base_link",
    tip = "tool0",
    analytic_ik(angle_tolerance = 0.1, distance_tolerance = 1e-5)
)]
struct Loose;

#[derive(Kinematics)]
#[chain(
    urdf = "fixtures/ur10_calibrated.urdf",
    base = "base_link",
    tip = "tool0",
    analytic_ik(distance_tolerance = "1e-5")
)]
struct Quoted;

fn main() {}
