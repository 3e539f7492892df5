//! A calibrated UR10 (axes 2, 3, 4 about 1e-5 rad off parallel, axes 5 and
//! 6 about 1e-6 m off meeting): no class within the default 1e-8, and the
//! error names the near relations and the keys that accept them.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(
    urdf = "fixtures/ur10_calibrated.urdf",
    base = "base_link",
    tip = "tool0",
    analytic_ik
)]
struct Ur10Calibrated;

fn main() {}
