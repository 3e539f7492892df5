//! A file that cannot be read gives no joint count: the stub's `DOF` is 0,
//! `JOINT_NAMES` a slice and `to_poe_chain` generic over N, so the uses
//! below still type-check and only the real error shows.
use screwgen::{Chain, Kinematics};

#[derive(Kinematics)]
#[chain(urdf = "/nonexistent/screwgen/no_such_arm.urdf", base = "base", tip = "tool")]
struct Arm;

fn main() {
    for name in Arm::JOINT_NAMES {
        let _ = name.len();
    }
    let _ = Arm::JOINT_NAMES.len() + Arm::DOF;
    let poe = Arm.to_poe_chain().unwrap();
    let _ = poe.forward_kinematics(&[0.0; 6]);
    let _ = Arm.forward_kinematics(&[0.0; 6]);
}
