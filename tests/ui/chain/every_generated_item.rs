//! One mistake, one error: every item the derive generates is still there
//! for the user's code (issue 14: `DOF`, `JOINT_NAMES` and `to_poe_chain`
//! each added an E0599), with the types of the real ones.
use screwgen::nalgebra::Vector3;
use screwgen::{Chain, Kinematics, LaneChain};

#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 2], q = [0, 0, 0]),
    revolute(omega = [0, 0, 1], q = [l1, 0, 0]),
    prismatic(v = [1, 0, 0]),
)]
struct Arm {
    l1: f64,
}

fn main() {
    let arm = Arm { l1: 1.0 };
    let theta = [0.0; Arm::DOF];
    let names: [&str; 3] = Arm::JOINT_NAMES;
    let _ = names;
    let poe: screwgen::PoeChain<f64, 3> = arm.to_poe_chain().unwrap();
    let _ = poe.forward_kinematics(&theta);
    let _ = arm.forward_kinematics(&theta);
    let _ = arm.spatial_jacobian(&theta);
    let _ = arm.body_jacobian(&theta);
    let _ = arm.kinematics(&theta);
    let _ = arm.joint_limits();
    let _ = arm.point_jacobian(&theta, &Vector3::zeros());
    let _ = arm.hybrid_jacobian(&theta, &Vector3::zeros());
    // f64 is a lane type of one lane.
    let lanes = theta;
    let _ = arm.forward_kinematics_lanes(&lanes);
    let _ = arm.spatial_jacobian_lanes(&lanes);
    let _ = arm.body_jacobian_lanes(&lanes);
}
