//! Inverse kinematics against published examples, round trips on random
//! arms, the joint limits and every way an attempt can end.

use super::*;
use crate::analysis::error::IkError;
use crate::chain::joint::Joint;
use crate::chain::serial::poe::PoeChain;
use crate::geometry::error::PoseError;
use crate::geometry::so3::so3_log;
use crate::test_util::{random_unit, Rng};
use nalgebra::{Matrix3, SMatrix, Vector3};

/// The chain of Modern Robotics' `IKinBody` / `IKinSpace` examples (Lynch
/// and Park, `modern_robotics/core.py`, docstrings). MR writes screws
/// (ω; v); converted by hand as in `tests/tests/suite/modern_robotics.rs`:
/// Slist (0,0,1; 4,0,0), (0,0,0; 0,1,0), (0,0,-1; -6,0,-0.1) is a revolute
/// joint about z through (0, 4, 0), a slide along y and a helical joint
/// about -z through (0, 6, 0) with pitch 0.1; M is g0. The example's Blist
/// (0,0,-1; 2,0,0), (0,0,0; 0,1,0), (0,0,1; 0,0,0.1) is the same chain in
/// body form (B_i = Ad_M⁻¹ S_i).
fn modern_robotics_chain() -> PoeChain<f64, 3> {
    PoeChain::new(
        [
            Joint::revolute(Vector3::z(), Vector3::new(0.0, 4.0, 0.0)),
            Joint::prismatic(Vector3::y()),
            Joint::helical(-Vector3::z(), Vector3::new(0.0, 6.0, 0.0), 0.1),
        ],
        Se3::from_parts(
            Matrix3::new(-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0),
            Vector3::new(0.0, 6.0, 2.0),
        ),
    )
    .unwrap()
}

/// T of the examples.
fn modern_robotics_target() -> Se3<f64> {
    Se3::from_parts(
        Matrix3::new(0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0),
        Vector3::new(-5.0, 4.0, 1.6858),
    )
}

/// eomg = 0.01, ev = 0.001, maxiterations = 20, no restarts.
fn modern_robotics_options(method: IkMethod) -> IkOptions<f64> {
    IkOptions {
        method,
        position_tolerance: 0.001,
        orientation_tolerance: 0.01,
        max_iterations: 20,
        patience: 20,
        max_restarts: 0,
        ..IkOptions::default()
    }
}

#[test]
fn ikinbody_published_example() {
    // Published: (np.array([1.57073819, 2.999667, 3.14153913]), True).
    let solution = solve_ik(
        &modern_robotics_chain(),
        &modern_robotics_target(),
        &[1.5, 2.5, 3.0],
        &modern_robotics_options(IkMethod::NewtonRaphsonBody),
    )
    .unwrap();
    assert!(solution.status.is_converged());
    let published = [1.57073819, 2.999667, 3.14153913];
    for (ours, theirs) in solution.theta.iter().zip(published) {
        assert!((ours - theirs).abs() < 1e-6, "{:?}", solution.theta);
    }
    assert_eq!(solution.restarts, 0);
}

#[test]
fn ikinspace_published_example() {
    // Published: (np.array([1.57073783, 2.99966384, 3.1415342]), True).
    let solution = solve_ik(
        &modern_robotics_chain(),
        &modern_robotics_target(),
        &[1.5, 2.5, 3.0],
        &modern_robotics_options(IkMethod::NewtonRaphsonSpace),
    )
    .unwrap();
    assert!(solution.status.is_converged());
    let published = [1.57073783, 2.99966384, 3.1415342];
    for (ours, theirs) in solution.theta.iter().zip(published) {
        assert!((ours - theirs).abs() < 1e-7, "{:?}", solution.theta);
    }
}

#[test]
fn modern_robotics_example_solved_tightly_by_every_method() {
    // The exact solution is (π/2, 3, π): FK there is T (to the 4 digits
    // of 1.6858 = 2 - 0.1 π).
    let chain = modern_robotics_chain();
    let exact =
        chain.forward_kinematics(&[core::f64::consts::FRAC_PI_2, 3.0, core::f64::consts::PI]);
    assert!((exact.translation - modern_robotics_target().translation).norm() < 1e-4);
    for method in [
        IkMethod::NewtonRaphsonBody,
        IkMethod::NewtonRaphsonSpace,
        IkMethod::LevenbergMarquardt,
    ] {
        let options = IkOptions {
            method,
            position_tolerance: 1e-10,
            orientation_tolerance: 1e-10,
            ..IkOptions::default()
        };
        let solution = solve_ik(&chain, &exact, &[1.5, 2.5, 3.0], &options).unwrap();
        assert!(
            solution.status.is_converged(),
            "{method:?}: {}",
            solution.status
        );
        assert!((solution.theta[0] - core::f64::consts::FRAC_PI_2).abs() < 1e-9);
        assert!((solution.theta[1] - 3.0).abs() < 1e-9);
        assert!((solution.theta[2] - core::f64::consts::PI).abs() < 1e-9);
    }
}

fn random_arm(rng: &mut Rng, limits: Option<f64>) -> PoeChain<f64, 6> {
    let joints = core::array::from_fn(|_| {
        let joint = Joint::revolute(random_unit(rng), rng.vector3(0.5));
        match limits {
            Some(limit) => joint.with_limits(-limit, limit),
            None => joint,
        }
    });
    PoeChain::new(joints, rng.pose()).unwrap()
}

#[test]
fn round_trips_on_random_arms() {
    let mut rng = Rng::new(51);
    for method in [
        IkMethod::LevenbergMarquardt,
        IkMethod::NewtonRaphsonBody,
        IkMethod::NewtonRaphsonSpace,
    ] {
        let mut solved = 0;
        for _ in 0..40 {
            let arm = random_arm(&mut rng, None);
            let truth: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
            let target = arm.forward_kinematics(&truth);
            let initial_guess: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
            let options = IkOptions {
                method,
                ..IkOptions::default()
            };
            let solution = solve_ik(&arm, &target, &initial_guess, &options).unwrap();
            let reached = arm.forward_kinematics(&solution.theta);
            let position = (reached.translation - target.translation).norm();
            let angle = so3_log(&(reached.rotation.transpose() * target.rotation)).norm();
            assert!((position - solution.position_error).abs() < 1e-12);
            assert!((angle - solution.orientation_error).abs() < 1e-12);
            if solution.status.is_converged() {
                assert!(position <= 1e-6 && angle <= 1e-6);
                solved += 1;
            }
        }
        assert!(solved >= 39, "{method:?}: {solved} of 40");
    }
}

#[test]
fn limits_are_kept_inside_the_solver() {
    // Random arms with limits ±1.2 rad, targets from configurations
    // within them, initial guesses elsewhere within them: every answer is within
    // the limits and exact (a solution clamped after the fact would not be).
    let mut rng = Rng::new(52);
    let mut solved = 0;
    for _ in 0..40 {
        let arm = random_arm(&mut rng, Some(1.2));
        let truth: [f64; 6] = core::array::from_fn(|_| rng.uniform(-1.2, 1.2));
        let target = arm.forward_kinematics(&truth);
        let initial_guess: [f64; 6] = core::array::from_fn(|_| rng.uniform(-1.2, 1.2));
        let solution = solve_ik(&arm, &target, &initial_guess, &IkOptions::default()).unwrap();
        assert!(arm.within_limits(&solution.theta), "{:?}", solution.theta);
        if solution.status.is_converged() {
            solved += 1;
        }
    }
    assert!(solved >= 39, "{solved} of 40");
}

#[test]
fn a_target_beyond_a_limit_is_reported_at_the_limit() {
    let arm = PoeChain::<f64, 1>::new(
        [Joint::revolute(Vector3::z(), Vector3::zeros()).with_limits(0.0, 1.0)],
        Se3::from_parts(Matrix3::identity(), Vector3::x()),
    )
    .unwrap();
    let unconstrained = PoeChain::new(
        [Joint::revolute(Vector3::z(), Vector3::zeros())],
        Se3::from_parts(Matrix3::identity(), Vector3::x()),
    )
    .unwrap();
    let target = unconstrained.forward_kinematics(&[1.5]);
    let options = IkOptions {
        max_restarts: 3,
        ..IkOptions::default()
    };
    let solution = solve_ik(&arm, &target, &[0.5], &options).unwrap();
    assert_eq!(solution.status, IkStatus::JointLimit { joint: 0 });
    assert_eq!(solution.theta, [1.0]);
    assert!((solution.orientation_error - 0.5).abs() < 1e-12);
}

/// The elbow arm with a spherical wrist of `solve_ik`'s example, reach 0.9 m.
fn elbow_arm() -> PoeChain<f64, 6> {
    PoeChain::new(
        [
            Joint::revolute(Vector3::z(), Vector3::zeros()),
            Joint::revolute(Vector3::y(), Vector3::new(0.0, 0.0, 0.3)),
            Joint::revolute(Vector3::y(), Vector3::new(0.4, 0.0, 0.3)),
            Joint::revolute(Vector3::x(), Vector3::new(0.8, 0.0, 0.3)),
            Joint::revolute(Vector3::y(), Vector3::new(0.8, 0.0, 0.3)),
            Joint::revolute(Vector3::x(), Vector3::new(0.8, 0.0, 0.3)),
        ],
        Se3::from_parts(Matrix3::identity(), Vector3::new(0.9, 0.0, 0.3)),
    )
    .unwrap()
}

#[test]
fn a_target_out_of_reach_is_singular() {
    // 2 m from the shoulder: the arm stretches towards it and stops there.
    let arm = elbow_arm();
    let target = Se3::from_parts(Matrix3::identity(), Vector3::new(2.0, 0.0, 0.3));
    // (Levenberg-Marquardt: pure Newton has no safeguard here and wanders off.)
    let options = IkOptions {
        max_restarts: 2,
        ..IkOptions::default()
    };
    let solution = solve_ik(&arm, &target, &[0.1, 0.2, -0.3, 0.1, 0.2, 0.1], &options).unwrap();
    assert!(
        matches!(solution.status, IkStatus::Singular { .. }),
        "{}, {:?}",
        solution.status,
        solution.theta
    );
    // Stretched out: 0.9 m of reach, 1.1 m short of the target.
    assert!(
        (solution.position_error - 1.1).abs() < 1e-3,
        "{}",
        solution.position_error
    );
}

#[test]
fn the_iteration_cap_is_reported() {
    let mut rng = Rng::new(53);
    let arm = random_arm(&mut rng, None);
    let target = arm.forward_kinematics(&[1.0, -1.0, 2.0, 0.5, -2.0, 1.5]);
    let options = IkOptions {
        max_iterations: 2,
        max_restarts: 0,
        ..IkOptions::default()
    };
    let solution = solve_ik(&arm, &target, &[0.0; 6], &options).unwrap();
    assert_eq!(solution.status, IkStatus::IterationLimit);
    assert_eq!(solution.iterations, 2);
    assert_eq!(solution.status.to_string(), "hit the iteration cap");
}

#[test]
fn restarts_are_reproducible() {
    let mut rng = Rng::new(54);
    let arm = random_arm(&mut rng, Some(3.0));
    let target = arm.forward_kinematics(&[1.0, -1.0, 2.0, 0.5, -2.0, 1.5]);
    let options = IkOptions {
        patience: 3,
        ..IkOptions::default()
    };
    let first = solve_ik(&arm, &target, &[0.0; 6], &options).unwrap();
    let second = solve_ik(&arm, &target, &[0.0; 6], &options).unwrap();
    assert!(first.restarts > 0);
    assert_eq!(first, second);
}

/// A chain whose limits are not ordered: `joint_limits` is user code.
struct Disordered;

impl Chain<1> for Disordered {
    type Scalar = f64;
    fn forward_kinematics(&self, _: &[f64; 1]) -> Se3<f64> {
        Se3::identity()
    }
    fn spatial_jacobian(&self, _: &[f64; 1]) -> SMatrix<f64, 6, 1> {
        SMatrix::zeros()
    }
    fn body_jacobian(&self, _: &[f64; 1]) -> SMatrix<f64, 6, 1> {
        SMatrix::zeros()
    }
    fn joint_limits(&self) -> [Option<[f64; 2]>; 1] {
        [Some([1.0, -1.0])]
    }
}

#[test]
fn invalid_input_is_an_error_that_says_why() {
    let chain = modern_robotics_chain();
    let options = IkOptions::default();
    let skewed = Se3::from_parts(
        Matrix3::new(1.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        Vector3::zeros(),
    );
    let error = solve_ik(&chain, &skewed, &[0.0; 3], &options).unwrap_err();
    assert!(matches!(
        error,
        IkError::Target(PoseError::NotOrthonormal { .. })
    ));
    assert!(error
        .to_string()
        .starts_with("target is not a pose: rotation is not orthonormal"));
    let error = solve_ik(
        &chain,
        &Se3::identity(),
        &[0.0, f64::INFINITY, 0.0],
        &options,
    )
    .unwrap_err();
    assert_eq!(
        error.to_string(),
        "initial guess entry 1 (joint 2) must be finite, found inf"
    );
    let bad = IkOptions {
        position_tolerance: -1.0,
        ..options
    };
    let error = solve_ik(&chain, &Se3::identity(), &[0.0; 3], &bad).unwrap_err();
    assert_eq!(
        error.to_string(),
        "option position_tolerance must be a non-negative number, found -1"
    );
    let error = solve_ik(&Disordered, &Se3::identity(), &[0.0], &options).unwrap_err();
    assert_eq!(
        error.to_string(),
        "joint 1: limits must be ordered lower <= upper and not NaN, found [1, -1]"
    );
}

#[test]
fn works_in_f32() {
    let arm = PoeChain::<f32, 2>::new(
        [
            Joint::revolute(Vector3::z(), Vector3::zeros()),
            Joint::prismatic(Vector3::x()),
        ],
        Se3::from_parts(Matrix3::identity(), Vector3::x()),
    )
    .unwrap();
    let target = arm.forward_kinematics(&[0.5, 0.25]);
    // Two joints cannot meet a general 6-D pose, but this one is reachable.
    let solution = solve_ik(&arm, &target, &[0.0, 0.0], &IkOptions::default()).unwrap();
    assert!(solution.status.is_converged(), "{}", solution.status);
    assert!((solution.theta[0] - 0.5).abs() < 1e-3 && (solution.theta[1] - 0.25).abs() < 1e-3);
}

/// A chain that counts the evaluations `solve_ik` asks of it.
struct Counting<'a> {
    chain: &'a PoeChain<f64, 6>,
    poses: core::cell::Cell<usize>,
    jacobians: core::cell::Cell<usize>,
}

impl Chain<6> for Counting<'_> {
    type Scalar = f64;
    fn forward_kinematics(&self, theta: &[f64; 6]) -> Se3<f64> {
        self.poses.set(self.poses.get() + 1);
        self.chain.forward_kinematics(theta)
    }
    fn spatial_jacobian(&self, theta: &[f64; 6]) -> SMatrix<f64, 6, 6> {
        self.jacobians.set(self.jacobians.get() + 1);
        self.chain.spatial_jacobian(theta)
    }
    fn body_jacobian(&self, theta: &[f64; 6]) -> SMatrix<f64, 6, 6> {
        self.jacobians.set(self.jacobians.get() + 1);
        self.chain.body_jacobian(theta)
    }
    fn joint_limits(&self) -> [Option<[f64; 2]>; 6] {
        self.chain.joint_limits()
    }
}

/// Issue 14, item 1: with `patience = 0` every attempt stopped before its
/// first step and counted nothing, so a huge `max_restarts` never ended.
/// Now `max_iterations` bounds the Jacobians (and 3 max_iterations + 2 the
/// poses) for every combination of options, counted by the chain itself.
#[test]
fn max_iterations_bounds_the_work_for_every_option() {
    let mut rng = Rng::new(57);
    let free = random_arm(&mut rng, None);
    let limited = random_arm(&mut rng, Some(0.5));
    // Out of reach for both: no attempt converges, the budget is all spent.
    let far = Se3::from_parts(Matrix3::identity(), Vector3::new(50.0, 0.0, 0.0));
    let near = free.forward_kinematics(&[0.3, -0.2, 0.4, 0.1, 0.2, -0.3]);
    for arm in [&free, &limited] {
        for target in [&far, &near] {
            for method in [
                IkMethod::LevenbergMarquardt,
                IkMethod::NewtonRaphsonBody,
                IkMethod::NewtonRaphsonSpace,
            ] {
                for max_iterations in [0, 1, 2, 7, 50] {
                    for patience in [0, 1, 3, usize::MAX] {
                        for max_restarts in [0, 1, 5, usize::MAX] {
                            let counting = Counting {
                                chain: arm,
                                poses: core::cell::Cell::new(0),
                                jacobians: core::cell::Cell::new(0),
                            };
                            let options = IkOptions {
                                method,
                                max_iterations,
                                patience,
                                max_restarts,
                                ..IkOptions::default()
                            };
                            let solution =
                                solve_ik(&counting, target, &[0.0; 6], &options).unwrap();
                            let case = (method, max_iterations, patience, max_restarts);
                            assert!(solution.iterations <= max_iterations, "{case:?}");
                            assert!(
                                counting.jacobians.get() <= max_iterations,
                                "{case:?}: {} Jacobians",
                                counting.jacobians.get()
                            );
                            assert!(
                                counting.poses.get() <= 3 * max_iterations + 2,
                                "{case:?}: {} poses",
                                counting.poses.get()
                            );
                            if core::ptr::eq(target, &far) {
                                assert!(!solution.status.is_converged(), "{case:?}");
                                // Either the budget or the restarts ran out.
                                assert!(
                                    solution.iterations == max_iterations
                                        || solution.restarts == max_restarts,
                                    "{case:?}: {solution:?}"
                                );
                            }
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn patience_zero_samples_restart_points_and_ends() {
    let mut rng = Rng::new(58);
    let arm = random_arm(&mut rng, None);
    let far = Se3::from_parts(Matrix3::identity(), Vector3::new(50.0, 0.0, 0.0));
    let options = IkOptions {
        patience: 0,
        max_iterations: 40,
        max_restarts: usize::MAX,
        ..IkOptions::default()
    };
    let solution = solve_ik(&arm, &far, &[0.0; 6], &options).unwrap();
    // One iteration per attempt: the first and 39 restarts.
    assert_eq!(solution.iterations, 40);
    assert_eq!(solution.restarts, 39);
    assert!(!solution.status.is_converged());
}

/// [`DynChain::solve_ik`](crate::DynChain::solve_ik): the same solver on
/// joint counts known at run time.
#[cfg(feature = "std")]
mod dyn_chain {
    use super::*;
    use crate::chain::serial::dyn_chain::DynChain;
    use crate::test_util::{displayed, random_chain, random_joint, Kind};
    use std::vec::Vec;

    const METHODS: [IkMethod; 3] = [
        IkMethod::LevenbergMarquardt,
        IkMethod::NewtonRaphsonBody,
        IkMethod::NewtonRaphsonSpace,
    ];

    /// The option sets that end attempts every way: converging, capped,
    /// without patience, without restarts.
    fn option_sets(method: IkMethod) -> [IkOptions<f64>; 4] {
        let default = IkOptions {
            method,
            ..IkOptions::default()
        };
        [
            default,
            IkOptions {
                max_iterations: 3,
                max_restarts: 0,
                ..default
            },
            IkOptions {
                patience: 0,
                max_iterations: 40,
                ..default
            },
            IkOptions {
                max_restarts: 0,
                ..default
            },
        ]
    }

    /// The `PoeChain` and the `DynChain` made from it give the same
    /// solution, bit for bit, for every method and option set; the status
    /// of each (so that the comparison covers more than one way to end).
    fn same_as_fixed<const N: usize>(
        fixed: &PoeChain<f64, N>,
        target: &Se3<f64>,
        initial_guess: &[f64; N],
    ) -> Vec<IkStatus> {
        let dynamic = DynChain::from(*fixed);
        let mut statuses = Vec::new();
        for method in METHODS {
            for options in option_sets(method) {
                let expected = solve_ik(fixed, target, initial_guess, &options).unwrap();
                let found = dynamic.solve_ik(target, initial_guess, &options).unwrap();
                assert_eq!(
                    found,
                    expected.map_theta(|theta| theta.to_vec()),
                    "{options:?}"
                );
                statuses.push(expected.status);
            }
        }
        statuses
    }

    #[test]
    fn a_dyn_chain_solves_as_its_poe_chain_does() {
        let mut rng = Rng::new(61);
        let mut statuses = Vec::new();
        for _ in 0..10 {
            // A random 6R arm with limits.
            let arm = random_arm(&mut rng, Some(1.5));
            let truth: [f64; 6] = core::array::from_fn(|_| rng.uniform(-1.5, 1.5));
            let guess: [f64; 6] = core::array::from_fn(|_| rng.uniform(-1.5, 1.5));
            statuses.extend(same_as_fixed(&arm, &arm.forward_kinematics(&truth), &guess));
            // Three joints of any kind cannot reach most poses.
            let short: PoeChain<f64, 3> = random_chain(&mut rng, &[Kind::Any]);
            let guess: [f64; 3] = core::array::from_fn(|_| rng.uniform(-1.0, 1.0));
            statuses.extend(same_as_fixed(&short, &rng.pose(), &guess));
            let long: PoeChain<f64, 7> = random_chain(&mut rng, &[Kind::Revolute]);
            let truth: [f64; 7] = core::array::from_fn(|_| rng.uniform(-2.0, 2.0));
            statuses.extend(same_as_fixed(
                &long,
                &long.forward_kinematics(&truth),
                &[0.0; 7],
            ));
        }
        // Out of reach (singular) and against a limit.
        let target = Se3::from_parts(Matrix3::identity(), Vector3::new(2.0, 0.0, 0.3));
        statuses.extend(same_as_fixed(&elbow_arm(), &target, &[0.1; 6]));
        let stop = PoeChain::<f64, 1>::new(
            [Joint::revolute(Vector3::z(), Vector3::zeros()).with_limits(0.0, 1.0)],
            Se3::from_parts(Matrix3::identity(), Vector3::x()),
        )
        .unwrap();
        let beyond = Se3::from_parts(
            Matrix3::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0),
            Vector3::y(),
        );
        statuses.extend(same_as_fixed(&stop, &beyond, &[0.5]));
        for expected in [
            IkStatus::Converged,
            IkStatus::IterationLimit,
            IkStatus::LocalMinimum,
            IkStatus::JointLimit { joint: 0 },
        ] {
            assert!(statuses.contains(&expected), "no {expected:?}");
        }
        assert!(statuses
            .iter()
            .any(|status| matches!(status, IkStatus::Singular { .. })));
    }

    #[test]
    fn a_30_joint_chain_reaches_reachable_targets() {
        let mut rng = Rng::new(62);
        for round in 0..4 {
            let joints: Vec<Joint<f64>> = (0..30)
                .map(|i| {
                    let joint = random_joint(&mut rng, Kind::Any);
                    if i % 3 == 0 {
                        joint.with_limits(-2.0, 2.0)
                    } else {
                        joint
                    }
                })
                .collect();
            let chain = DynChain::new(joints, rng.pose()).unwrap();
            let truth: Vec<f64> = (0..30).map(|_| rng.uniform(-2.0, 2.0)).collect();
            let target = chain.forward_kinematics(&truth);
            let guess: Vec<f64> = (0..30).map(|_| rng.uniform(-2.0, 2.0)).collect();
            let method = METHODS[round % 3];
            let options = IkOptions {
                method,
                ..IkOptions::default()
            };
            let solution = chain.solve_ik(&target, &guess, &options).unwrap();
            assert!(
                solution.status.is_converged(),
                "{method:?}: {}",
                solution.status
            );
            assert_eq!(solution.theta.len(), 30);
            assert!(chain.within_limits(&solution.theta));
            // The oracle: the chain's own forward kinematics of the answer.
            let reached = chain.forward_kinematics(&solution.theta);
            let position = (reached.translation - target.translation).norm();
            let angle = so3_log(&(reached.rotation.transpose() * target.rotation)).norm();
            assert!(
                position <= 1e-6 && angle <= 1e-6,
                "{method:?}: {position}, {angle}"
            );
        }
    }

    #[test]
    fn an_initial_guess_of_another_length_is_an_error() {
        let chain =
            DynChain::new(vec![Joint::prismatic(Vector3::x()); 3], Se3::identity()).unwrap();
        let target = chain.forward_kinematics(&[0.1, 0.2, 0.3]);
        for found in [0, 2, 4] {
            let guess = vec![0.0; found];
            assert_eq!(
                chain.solve_ik(&target, &guess, &IkOptions::default()),
                Err(IkError::InitialGuessLength { expected: 3, found })
            );
        }
        let error = chain
            .solve_ik(&target, &[0.0; 2], &IkOptions::default())
            .unwrap_err();
        assert_eq!(
            displayed(&error).as_str(),
            "initial guess has 2 values, expected 3 (one per degree of freedom)"
        );
        // The other checks are those of the fixed-size solver.
        assert_eq!(
            chain.solve_ik(&target, &[0.0, f64::NAN, 0.0], &IkOptions::default()),
            Err(IkError::NotFiniteInitialGuess {
                index: 1,
                value: f64::NAN
            })
        );
    }
}
