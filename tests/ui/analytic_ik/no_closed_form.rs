//! Six joints, the third a slide, and no relation a class with a slide
//! needs (axes 1 and 2 miss, axes 4, 5, 6 do not meet): no closed form, and
//! the 2D search takes revolute joints only. The error names the relations
//! found, and the stub impl keeps the call site free of follow-on errors.
//! (Six revolute joints always get a class: the 2D search.)
use screwgen::{AnalyticIk, Chain, Kinematics};

#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0], name = "joint1"),
    revolute(omega = [0, 1, 0], q = [0.05, 0, 0.333], name = "joint2"),
    prismatic(v = [0, 0, 1], name = "slide"),
    revolute(omega = [0, -1, 0], q = [0.0825, 0, 0.649], name = "joint4"),
    revolute(omega = [0, 0, 1], q = [0, 0.03, 0], name = "joint5"),
    revolute(omega = [1, 0, 0], q = [0, 0, 1.033], name = "joint6"),
    analytic_ik,
)]
struct Slider;

fn main() {
    let target = Slider.forward_kinematics(&[0.0; 6]);
    let _ = Slider.analytic_ik(&target, &[]).len();
}
