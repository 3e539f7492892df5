//! The classification of a chain read from a URDF: the error is at the
//! `analytic_ik` key of the attribute.
use screwgen::Kinematics;

#[derive(Kinematics)]
#[chain(urdf = "fixtures/arm.urdf", base = "base", tip = "tool", analytic_ik)]
struct Arm;

fn main() {}
