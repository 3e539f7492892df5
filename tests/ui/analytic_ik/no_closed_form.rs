//! A Panda-like 7-joint arm with its first joint held: no spherical wrist
//! and no three parallel axes, read from the base or from the tool (with
//! joint 7 held it has one: axes 1, 2, 3 meet). The error names the
//! relations found, and the stub impl keeps the call site free of
//! follow-on errors.
use screwgen::{AnalyticIk, Chain, Kinematics};

#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0], name = "joint1"),
    revolute(omega = [0, 1, 0], q = [0, 0, 0.333], name = "joint2"),
    revolute(omega = [0, 0, 1], q = [0, 0, 0], name = "joint3"),
    revolute(omega = [0, -1, 0], q = [0.0825, 0, 0.649], name = "joint4"),
    revolute(omega = [0, 0, 1], q = [0, 0, 0], name = "joint5"),
    revolute(omega = [0, -1, 0], q = [0, 0, 1.033], name = "joint6"),
    revolute(omega = [0, 0, -1], q = [0.088, 0, 0], name = "joint7"),
    analytic_ik(free = ["joint1"]),
)]
struct Panda;

fn main() {
    let target = Panda.forward_kinematics(&[0.0; 7]);
    let _ = Panda.analytic_ik(&target, &[0.0]).len();
}
