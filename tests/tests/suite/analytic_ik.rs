//! proptest over random chains of each closed-form class: the chains are
//! derived once with their link lengths as struct fields (the derive
//! classifies them for any lengths), and each case draws the lengths and a
//! configuration. Oracle: the generated forward kinematics.

use proptest::prelude::*;
use screwgen::{AnalyticIk, IkSolutions, Kinematics, Se3};
use screwgen_robots::StanfordArm;

/// Three parallel axes (2, 3, 4) and two intersecting (5, 6): a UR with
/// random lengths.
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(omega = [0, 1, 0], q = [0, 0, d1]),
    revolute(omega = [0, 1, 0], q = [a2, 0, d1]),
    revolute(omega = [0, 1, 0], q = [a2 + a3, 0, d1]),
    revolute(omega = [0, 0, -1], q = [a2 + a3, d4, 0]),
    revolute(omega = [0, 1, 0], q = [a2 + a3, 0, d1 - d5]),
    g0(rotation = [[1, 0, 0], [0, 0, -1], [0, 1, 0]], translation = [a2 + a3, d4 + d6, d1 - d5]),
    analytic_ik,
)]
struct ThreeParallelArm {
    d1: f64,
    a2: f64,
    a3: f64,
    d4: f64,
    d5: f64,
    d6: f64,
}

/// A spherical wrist after parallel axes 2 and 3, with a shoulder offset
/// a1 and an elbow offset a3: an industrial arm with random lengths.
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(omega = [0, 1, 0], q = [a1, 0, d1]),
    revolute(omega = [0, 1, 0], q = [a1, 0, d1 + a2]),
    revolute(omega = [1, 0, 0], q = [0, 0, d1 + a2 + a3]),
    revolute(omega = [0, 1, 0], q = [a1 + d4, 0, d1 + a2 + a3]),
    revolute(omega = [1, 0, 0], q = [0, 0, d1 + a2 + a3]),
    g0(rotation = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]], translation = [a1 + d4 + d6, 0, d1 + a2 + a3]),
    analytic_ik,
)]
struct IndustrialArm {
    d1: f64,
    a1: f64,
    a2: f64,
    a3: f64,
    d4: f64,
    d6: f64,
}

/// A spherical wrist after intersecting axes 1 and 2, with a revolute
/// joint 3 off the shoulder point.
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, d1]),
    revolute(omega = [0, 1, 0], q = [0, 0, d1]),
    revolute(omega = [1, 0, 0], q = [0, 0, d1 + a2]),
    revolute(omega = [0, 1, 0], q = [0, d4, d1 + a2]),
    revolute(omega = [0, 0, 1], q = [0, d4, d1 + a2]),
    revolute(omega = [0, 1, 0], q = [0, d4, d1 + a2]),
    g0(translation = [0, d4 + d6, d1 + a2]),
    analytic_ik,
)]
struct IntersectingShoulderArm {
    d1: f64,
    a2: f64,
    d4: f64,
    d6: f64,
}

fn check<C: AnalyticIk<6, Scalar = f64>>(arm: &C, theta: &[f64; 6], revolute: [bool; 6]) {
    let target = arm.forward_kinematics(theta);
    let solutions: IkSolutions<f64, 6> = arm.analytic_ik(&target, &[]);
    for entry in solutions.entries().iter().filter(|e| e.exact) {
        let reached: Se3<f64> = arm.forward_kinematics(&entry.theta);
        let error = (reached.to_homogeneous() - target.to_homogeneous()).amax();
        assert!(error < 1e-9, "{theta:?} -> {:?}: {error:e}", entry.theta);
    }
    let found = solutions.iter().any(|s| {
        (0..6).all(|i| {
            let d = if revolute[i] {
                screwgen_testkit::angle_difference(s[i], theta[i])
            } else {
                s[i] - theta[i]
            };
            d.abs() < 1e-6
        })
    });
    assert!(found, "{theta:?} not among {solutions:?}");
}

fn length() -> impl Strategy<Value = f64> {
    0.05f64..1.0
}

fn configuration() -> impl Strategy<Value = [f64; 6]> {
    proptest::array::uniform6(-3.1f64..3.1)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn three_parallel_arms(
        lengths in proptest::array::uniform6(length()),
        theta in configuration(),
    ) {
        let [d1, a2, a3, d4, d5, d6] = lengths;
        let arm = ThreeParallelArm { d1, a2: -a2, a3: -a3, d4: -d4, d5, d6: -d6 };
        check(&arm, &theta, [true; 6]);
    }

    #[test]
    fn industrial_arms(
        lengths in proptest::array::uniform6(length()),
        theta in configuration(),
    ) {
        let [d1, a1, a2, a3, d4, d6] = lengths;
        check(&IndustrialArm { d1, a1, a2, a3, d4, d6 }, &theta, [true; 6]);
    }

    #[test]
    fn intersecting_shoulder_arms(
        lengths in proptest::array::uniform4(length()),
        theta in configuration(),
    ) {
        let [d1, a2, d4, d6] = lengths;
        check(&IntersectingShoulderArm { d1, a2, d4, d6 }, &theta, [true; 6]);
    }

    #[test]
    fn stanford_arms(
        l0 in length(),
        l1 in length(),
        mut theta in configuration(),
    ) {
        theta[2] *= 0.5; // a boom extension in metres
        check(&StanfordArm { l0, l1 }, &theta, [true, true, false, true, true, true]);
    }
}
