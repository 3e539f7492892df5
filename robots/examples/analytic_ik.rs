//! Every closed-form solution of a UR5 target, and picking one branch: the
//! elbow up, within the joint limits, nearest the current configuration.
//!
//! `cargo run -p screwgen-robots --example analytic_ik`

use screwgen::{AnalyticIk, Chain};
use screwgen_robots::{LbrIiwa14R820, Ur5};

fn main() {
    let current = [0.4, -1.2, 1.5, -0.9, 1.1, 0.3];
    let mut target = Ur5.forward_kinematics(&current);
    target.translation.z += 0.05; // 5 cm up

    let solutions = Ur5.analytic_ik(&target, &[]);
    println!(
        "UR5: {} solutions, {} exact",
        solutions.len(),
        solutions.exact_count()
    );
    for entry in solutions.entries() {
        let b = entry.branch;
        println!(
            "  shoulder {:+} elbow {:+} wrist {:+}  exact {}  θ = {:.3?}",
            b.shoulder, b.elbow, b.wrist, entry.exact, entry.theta
        );
    }

    // Keep the branch the arm is in (same shoulder, elbow and wrist roots as
    // the solution of the current pose), then move there without a needless
    // turn of any joint.
    let here = Ur5.analytic_ik(&Ur5.forward_kinematics(&current), &[]);
    let branch = here
        .entries()
        .iter()
        .find(|e| {
            e.theta
                .iter()
                .zip(&current)
                .all(|(a, b)| (a - b).abs() < 1e-9)
        })
        .expect("the current configuration is a solution of its own pose")
        .branch;
    let same_branch = solutions
        .entries()
        .iter()
        .find(|e| e.exact && e.branch == branch)
        .expect("a 5 cm move keeps the branch reachable");
    println!("same branch: {:.4?}", same_branch.theta);

    // Or: every solution within the joint limits, and the nearest of them.
    let allowed = solutions.within_limits(&Ur5.joint_limits());
    let nearest = allowed.nearest(&current).expect("a reachable target");
    println!("nearest within limits: {nearest:.4?}");
    assert!(nearest
        .iter()
        .zip(&same_branch.theta)
        .all(|(a, b)| (a - b).abs() < 1e-9));

    // A 7-joint arm: the iiwa with joint 3 held at 0.5 rad.
    let theta = [0.3, 0.8, 0.5, -1.2, 0.4, 0.9, -0.2];
    let target = LbrIiwa14R820.forward_kinematics(&theta);
    let solutions = LbrIiwa14R820.analytic_ik(&target, &[0.5]);
    let within = solutions.within_limits(&LbrIiwa14R820.joint_limits());
    println!(
        "iiwa (a3 = 0.5): {} exact solutions, {} within the limits",
        solutions.exact_count(),
        within.len()
    );
}
