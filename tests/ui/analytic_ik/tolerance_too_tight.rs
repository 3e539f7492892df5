//! The angle within the tolerance, the distance not: the error names only
//! the relation still out and the key for it.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(
    urdf = "fixtures/ur10_calibrated.urdf",
    base = "base_link",
    tip = "tool0",
    analytic_ik(angle_tolerance = 1e-4)
)]
struct Ur10Calibrated;

fn main() {}
