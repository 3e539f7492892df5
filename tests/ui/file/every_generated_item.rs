//! One mistake in a URDF, one error: every generated item is still there
//! for the user's code, with the joint count the file gives.
use screwgen::nalgebra::Vector3;
use screwgen::{Chain, Kinematics, LaneChain};

#[derive(Kinematics)]
#[chain(urdf = "fixtures/disordered_limits.urdf", base = "base", tip = "tool")]
struct Arm;

fn main() {
    let theta = [0.0; Arm::DOF];
    let names: [&str; 2] = Arm::JOINT_NAMES;
    let _ = names;
    let poe: screwgen::PoeChain<f64, 2> = Arm.to_poe_chain().unwrap();
    let _ = poe.forward_kinematics(&theta);
    let _ = Arm.forward_kinematics(&theta);
    let _ = Arm.spatial_jacobian(&theta);
    let _ = Arm.body_jacobian(&theta);
    let _ = Arm.kinematics(&theta);
    let _ = Arm.joint_limits();
    let _ = Arm.point_jacobian(&theta, &Vector3::zeros());
    let _ = Arm.hybrid_jacobian(&theta, &Vector3::zeros());
    let _ = Arm.forward_kinematics_lanes(&theta);
    let _ = Arm.spatial_jacobian_lanes(&theta);
    let _ = Arm.body_jacobian_lanes(&theta);
}
