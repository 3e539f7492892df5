//! The generated closed-form inverse kinematics of the catalog's arms,
//! against the arms' own forward kinematics (the oracle: the solver never
//! calls it), the numerical `solve_ik`, and `JacobianSvd` at the singular
//! configurations the generated docs name.

use screwgen::{solve_ik, AnalyticIk, Chain, IkOptions, JacobianSvd, Se3};
use screwgen_robots::{LbrIiwa14R820, Panda, StanfordArm, Ur10, Ur5};

use screwgen_testkit::Rng;

use super::analytic_ik_search::{contains_joints, contains_within, joint_difference};

const STANFORD: StanfordArm = StanfordArm { l0: 1.0, l1: 0.5 };

fn pose_error(a: &Se3<f64>, b: &Se3<f64>) -> f64 {
    (a.to_homogeneous() - b.to_homogeneous()).amax()
}

/// 1000 configurations, half within the limits and half beyond (±2π, or
/// ±1.5 m for a slide): every exact solution reaches the target to 1e-10,
/// the source is among the solutions, and the counts are tallied.
fn check<C, const N: usize>(
    arm: &C,
    free: &[usize],
    revolute: [bool; N],
    mut draw: impl FnMut(&mut Rng, bool) -> [f64; N],
) -> [usize; 17]
where
    C: AnalyticIk<N, Scalar = f64>,
{
    let mut rng = Rng::new(1515);
    let mut counts = [0; 17];
    for sample in 0..1000 {
        let theta = draw(&mut rng, sample % 2 == 0);
        let target = arm.forward_kinematics(&theta);
        let held: Vec<f64> = free.iter().map(|&i| theta[i]).collect();
        let solutions = arm.analytic_ik(&target, &held);
        counts[solutions.exact_count()] += 1;
        for entry in solutions.entries() {
            let error = pose_error(&arm.forward_kinematics(&entry.theta), &target);
            if entry.exact {
                assert!(error < 1e-10, "{theta:?} -> {:?}: {error:e}", entry.theta);
            }
            for (value, &is_revolute) in entry.theta.iter().zip(&revolute) {
                if is_revolute {
                    assert!(*value > -core::f64::consts::PI && *value <= core::f64::consts::PI);
                }
            }
        }
        // Exact first, then least squares.
        let flags: Vec<bool> = solutions.entries().iter().map(|e| e.exact).collect();
        assert!(flags.windows(2).all(|w| w[0] || !w[1]), "{flags:?}");
        assert!(
            contains_joints(&solutions, &theta, &revolute, 1e-8),
            "{theta:?} not among {solutions:?}"
        );
    }
    counts
}

fn draw_revolute<const N: usize>(
    limits: [Option<[f64; 2]>; N],
) -> impl FnMut(&mut Rng, bool) -> [f64; N] {
    move |rng, within| {
        if within {
            rng.within(&limits)
        } else {
            core::array::from_fn(|_| rng.uniform(-core::f64::consts::TAU, core::f64::consts::TAU))
        }
    }
}

#[test]
fn ur5_solutions_reach_the_target_and_include_the_source() {
    let counts = check(&Ur5, &[], [true; 6], draw_revolute(Ur5.joint_limits()));
    // 8 where every branch reaches; in pairs otherwise (the other shoulder's
    // or wrist's elbow out of reach).
    assert!(counts[8] > 700, "{counts:?}");
    assert!(
        counts.iter().skip(1).step_by(2).all(|&c| c == 0),
        "{counts:?}"
    );
}

#[test]
fn ur10_solutions_reach_the_target_and_include_the_source() {
    let counts = check(&Ur10, &[], [true; 6], draw_revolute(Ur10.joint_limits()));
    assert!(counts[8] > 700, "{counts:?}");
}

#[test]
fn stanford_arm_has_eight_solutions_everywhere() {
    let revolute = [true, true, false, true, true, true];
    let counts = check(&STANFORD, &[], revolute, |rng, within| {
        let span = if within {
            core::f64::consts::PI
        } else {
            core::f64::consts::TAU
        };
        core::array::from_fn(|i| {
            if i == 2 {
                rng.uniform(-1.5, 1.5)
            } else {
                rng.uniform(-span, span)
            }
        })
    });
    // The boom takes both signs of l1 + θ3: every branch always reaches.
    assert_eq!(counts[8], 1000, "{counts:?}");
}

#[test]
fn iiwa_with_joint_3_held_reaches_the_target() {
    let counts = check(
        &LbrIiwa14R820,
        &[2],
        [true; 7],
        draw_revolute(LbrIiwa14R820.joint_limits()),
    );
    assert!(counts[8] > 500, "{counts:?}");
}

#[test]
fn a_target_out_of_reach_gets_least_squares_solutions_only() {
    let mut target = Ur5.forward_kinematics(&[0.1; 6]);
    target.translation.x += 3.0;
    let solutions = Ur5.analytic_ik(&target, &[]);
    assert!(!solutions.is_empty());
    assert_eq!(solutions.exact_count(), 0);
}

/// Near each singularity the generated docs name (within 1e-7 of it), the
/// solutions next to the source are flagged least squares, and `JacobianSvd`
/// confirms the singularity: a singular value below 1e-6.
#[test]
fn near_singularities_the_solver_says_so() {
    let base = [0.3, -0.9, 1.1, -0.4, 0.8, 0.6];
    // UR5: wrist θ5 = 0 (axis 6 parallel to axes 2-4), elbow θ3 = 0 (stretched).
    for (joint, value) in [(4, 0.0), (4, core::f64::consts::PI), (2, 0.0)] {
        let mut theta = base;
        theta[joint] = value + 1e-7;
        let svd = JacobianSvd::new(&Ur5.spatial_jacobian(&theta)).unwrap();
        assert!(svd.smallest_singular_value() < 1e-6, "joint {joint}");
        let solutions = Ur5.analytic_ik(&Ur5.forward_kinematics(&theta), &[]);
        let near: Vec<_> = solutions
            .entries()
            .iter()
            .filter(|e| (0..6).all(|i| joint_difference(e.theta[i], theta[i], true).abs() < 1e-3))
            .collect();
        assert!(!near.is_empty(), "joint {joint}: {solutions:?}");
        assert!(near.iter().all(|e| !e.exact), "joint {joint}: {near:?}");
        // Whatever is marked exact still reaches the target.
        for entry in solutions.entries().iter().filter(|e| e.exact) {
            let error = pose_error(
                &Ur5.forward_kinematics(&entry.theta),
                &Ur5.forward_kinematics(&theta),
            );
            assert!(error < 1e-10);
        }
    }
    // Stanford: θ5 = ±π/2 (wrist), θ3 = −l1 (wrist centre at the shoulder),
    // θ2 = ±π/2 (wrist centre on axis 1).
    let base = [0.3, -0.6, 0.2, 0.7, -0.4, 0.9];
    let revolute = [true, true, false, true, true, true];
    for (joint, value) in [
        (4, core::f64::consts::FRAC_PI_2),
        (4, -core::f64::consts::FRAC_PI_2),
        (2, -STANFORD.l1),
        (1, core::f64::consts::FRAC_PI_2),
    ] {
        let mut theta = base;
        theta[joint] = value + 1e-7;
        let svd = JacobianSvd::new(&STANFORD.spatial_jacobian(&theta)).unwrap();
        assert!(svd.smallest_singular_value() < 1e-6, "joint {joint}");
        let solutions = STANFORD.analytic_ik(&STANFORD.forward_kinematics(&theta), &[]);
        let near: Vec<_> = solutions
            .entries()
            .iter()
            .filter(|e| {
                (0..6).all(|i| joint_difference(e.theta[i], theta[i], revolute[i]).abs() < 1e-3)
            })
            .collect();
        assert!(!near.is_empty(), "joint {joint}: {solutions:?}");
        assert!(near.iter().all(|e| !e.exact), "joint {joint}: {near:?}");
    }
}

/// The UR5's shoulder singularity as the generated docs state it: the point
/// where axes 5 and 6 meet at distance d4 = 0.10915 m from axis 1, its
/// least (found by bisection on θ4). `JacobianSvd` confirms it; the solver flags the
/// solutions there.
#[test]
fn ur5_shoulder_singularity_is_where_the_docs_say() {
    let home = Ur5.forward_kinematics(&[0.0; 6]);
    let wrist_base = screwgen::nalgebra::Point3::new(-0.81725, -0.10915, -0.005491);
    let wrist_tool = home.inverse().transform_point(&wrist_base);
    // The wrist point's reach along the arm's plane (base axis to p56,
    // perpendicular to the parallel axes): zero where it is d4 from axis 1.
    let offset = |theta: &[f64; 6]| {
        let p = Ur5.forward_kinematics(theta).transform_point(&wrist_tool);
        let (sin, cos) = theta[0].sin_cos();
        cos * p.x + sin * p.y
    };
    let mut theta = [0.4, -1.57, 3.0, 0.0, 0.7, 0.3];
    // A sign change of the reach over θ4, then bisection.
    let steps = 200;
    let at = |t: f64| {
        let mut q = theta;
        q[3] = t;
        offset(&q)
    };
    let (mut low, mut high) = (0..steps)
        .map(|i| {
            let t = -3.1 + 6.2 * i as f64 / steps as f64;
            (t, t + 6.2 / steps as f64)
        })
        .find(|(a, b)| at(*a) * at(*b) < 0.0)
        .expect("the wrist point crosses the base axis's plane");
    for _ in 0..80 {
        let middle = 0.5 * (low + high);
        if at(low) * at(middle) <= 0.0 {
            high = middle;
        } else {
            low = middle;
        }
    }
    theta[3] = 0.5 * (low + high);
    assert!(offset(&theta).abs() < 1e-12);
    let svd = JacobianSvd::new(&Ur5.spatial_jacobian(&theta)).unwrap();
    assert!(
        svd.smallest_singular_value() < 1e-9,
        "{}",
        svd.smallest_singular_value()
    );
    let solutions = Ur5.analytic_ik(&Ur5.forward_kinematics(&theta), &[]);
    let near: Vec<_> = solutions
        .entries()
        .iter()
        .filter(|e| (0..6).all(|i| joint_difference(e.theta[i], theta[i], true).abs() < 1e-4))
        .collect();
    assert!(
        !near.is_empty() && near.iter().all(|e| !e.exact),
        "{solutions:?}"
    );
}

/// The numerical solver from the zero configuration lands on one of the
/// closed-form solutions (or fails): within its own accuracy (its pose
/// residual over the smallest singular value), every time.
#[test]
fn solve_ik_answers_are_closed_form_solutions() {
    let mut rng = Rng::new(77);
    let (mut matched, mut converged) = (0, 0);
    for _ in 0..200 {
        let theta = rng.within(&Ur5.joint_limits());
        let target = Ur5.forward_kinematics(&theta);
        let solutions = Ur5.analytic_ik(&target, &[]);
        if let Ok(numerical) = solve_ik(&Ur5, &target, &[0.0; 6], &IkOptions::default()) {
            converged += 1;
            let distance = solutions
                .iter()
                .map(|s| {
                    (0..6)
                        .map(|i| joint_difference(s[i], numerical.theta[i], true).abs())
                        .fold(0.0, f64::max)
                })
                .fold(f64::INFINITY, f64::min);
            // The numerical answer is only as exact as its tolerance: its
            // pose error over the smallest singular value bounds its angles'.
            let svd = JacobianSvd::new(&Ur5.spatial_jacobian(&numerical.theta)).unwrap();
            let residual = pose_error(&Ur5.forward_kinematics(&numerical.theta), &target);
            if distance <= 1e-8 + 10.0 * residual / svd.smallest_singular_value() {
                matched += 1;
            }
        }
    }
    assert!(converged > 150, "{converged}");
    assert_eq!(
        matched, converged,
        "every converged numerical answer is a closed-form one"
    );
}

#[test]
fn f32_solutions_reach_the_target_within_the_stated_bound() {
    // The UR5 in f32 through the same generated closed form.
    #[derive(screwgen::Kinematics)]
    #[chain(
        revolute(omega = [0, 0, 1], q = [0, 0, 0]),
        revolute(omega = [0, -1, 0], q = [0, 0, 0.089159]),
        revolute(omega = [0, -1, 0], q = [-0.425, 0, 0.089159]),
        revolute(omega = [0, -1, 0], q = [-0.81725, 0, 0.089159]),
        revolute(omega = [0, 0, -1], q = [-0.81725, -0.10915, 0]),
        revolute(omega = [0, -1, 0], q = [-0.81725, 0, -0.005491]),
        g0(rotation = [[1, 0, 0], [0, 0, -1], [0, 1, 0]], translation = [-0.81725, -0.1913, -0.005491]),
        scalar = f32,
        analytic_ik,
    )]
    struct Ur5f32;

    let mut rng = Rng::new(32);
    let mut worst = 0.0f32;
    let mut exact = 0;
    for _ in 0..1000 {
        let theta: [f32; 6] = core::array::from_fn(|_| rng.uniform(-3.1, 3.1) as f32);
        let target = Ur5f32.forward_kinematics(&theta);
        let solutions = Ur5f32.analytic_ik(&target, &[]);
        for entry in solutions.entries().iter().filter(|e| e.exact) {
            exact += 1;
            let reached = Ur5f32.forward_kinematics(&entry.theta);
            let error = (reached.to_homogeneous() - target.to_homogeneous()).amax();
            worst = worst.max(error);
        }
    }
    assert!(exact > 6000, "{exact}");
    // The stated bound: 1e-4 (pose entries, metres and rotation entries).
    assert!(worst < 1e-4, "{worst:e}");
}

/// A spherical-wrist arm after parallel axes 2 and 3, of numbers only (its
/// class constants are literals in the generated code).
#[derive(screwgen::Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(omega = [0, 1, 0], q = [0.15, 0, 0.45]),
    revolute(omega = [0, 1, 0], q = [0.15, 0, 1.05]),
    revolute(omega = [1, 0, 0], q = [0, 0, 1.25]),
    revolute(omega = [0, 1, 0], q = [0.95, 0, 1.25]),
    revolute(omega = [1, 0, 0], q = [0, 0, 1.25]),
    g0(rotation = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]], translation = [1.05, 0, 1.25]),
    analytic_ik,
)]
struct Industrial;

/// A spherical wrist after intersecting axes 1 and 2, of numbers only.
#[derive(screwgen::Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0.3]),
    revolute(omega = [0, 1, 0], q = [0, 0, 0.3]),
    revolute(omega = [1, 0, 0], q = [0, 0, 0.7]),
    revolute(omega = [0, 1, 0], q = [0, 0.45, 0.7]),
    revolute(omega = [0, 0, 1], q = [0, 0.45, 0.7]),
    revolute(omega = [0, 1, 0], q = [0, 0.45, 0.7]),
    g0(translation = [0, 0.55, 0.7]),
    analytic_ik,
)]
struct Intersecting;

/// Whether two solution sets are the same: the same count and exact count,
/// and entry by entry the same branch, flag and angles (to 1e-9, modulo 2π
/// for revolute joints).
fn same_sets<const N: usize>(
    generated: &screwgen::IkSolutions<f64, N>,
    generic: &screwgen::IkSolutions<f64, N>,
    revolute: &[bool; N],
    tolerance: f64,
) -> bool {
    generated.len() == generic.len()
        && generated.exact_count() == generic.exact_count()
        && generated
            .entries()
            .iter()
            .zip(generic.entries())
            .all(|(a, b)| {
                a.branch == b.branch
                    && a.exact == b.exact
                    && (0..N).all(|i| {
                        joint_difference(a.theta[i], b.theta[i], revolute[i]).abs() < tolerance
                    })
            })
}

/// 1000 random targets of `arm` (every tenth moved 5 m out of reach): the
/// generated solutions are the `generic` solver's. Returns how many exact
/// solutions were compared.
fn agrees_with<C: AnalyticIk<N, Scalar = f64>, const N: usize>(
    arm: &C,
    free: &[usize],
    revolute: [bool; N],
    generic: impl Fn(&Se3<f64>, &[f64]) -> screwgen::IkSolutions<f64, N>,
) -> usize {
    agrees_within(arm, free, revolute, 1e-9, generic)
}

/// [`agrees_with`], the angles compared to `tolerance`.
fn agrees_within<C: AnalyticIk<N, Scalar = f64>, const N: usize>(
    arm: &C,
    free: &[usize],
    revolute: [bool; N],
    tolerance: f64,
    generic: impl Fn(&Se3<f64>, &[f64]) -> screwgen::IkSolutions<f64, N>,
) -> usize {
    let mut rng = Rng::new(4242);
    let mut compared = 0;
    for i in 0..1000 {
        let theta: [f64; N] = core::array::from_fn(|j| {
            if revolute[j] {
                rng.uniform(-3.1, 3.1)
            } else {
                rng.uniform(-1.5, 1.5)
            }
        });
        let mut target = arm.forward_kinematics(&theta);
        if i % 10 == 9 {
            target.translation.x += 5.0;
        }
        let held: Vec<f64> = free.iter().map(|&j| theta[j]).collect();
        let (generated, expected) = (arm.analytic_ik(&target, &held), generic(&target, &held));
        assert!(
            same_sets(&generated, &expected, &revolute, tolerance),
            "{theta:?}\n{generated:?}\n{expected:?}"
        );
        compared += generated.exact_count();
    }
    compared
}

fn six_joints(chain: screwgen::PoeChain<f64, 6>) -> ([screwgen::Joint<f64>; 6], Se3<f64>) {
    (
        core::array::from_fn(|i| chain.joints()[i]),
        *chain.home_pose(),
    )
}

/// The generated closed form (straight-line kernels over the chain's
/// constants: literals for the UR5, UR10 and the two arms of numbers above,
/// computed at run time for the Stanford arm's fields and the iiwa's held
/// joint) against the generic runtime class solvers, an independent
/// implementation of the same decomposition: the same solution sets, in the
/// same order, with the same flags and branch labels.
#[test]
fn generated_solutions_are_the_generic_solvers_ones() {
    use screwgen::__private::{
        holding_joint, spherical_wrist, three_parallel, with_held_joint, Shoulder,
    };
    let (joints, home) = six_joints(Ur5.to_poe_chain().unwrap());
    let compared = agrees_with(&Ur5, &[], [true; 6], |t, _| {
        three_parallel(&joints, &home, t)
    });
    assert!(compared > 5000, "{compared}");
    let (joints, home) = six_joints(Ur10.to_poe_chain().unwrap());
    agrees_with(&Ur10, &[], [true; 6], |t, _| {
        three_parallel(&joints, &home, t)
    });
    let (joints, home) = six_joints(Industrial.to_poe_chain().unwrap());
    let compared = agrees_with(&Industrial, &[], [true; 6], |t, _| {
        spherical_wrist(&joints, &home, t, Shoulder::ParallelElbow)
    });
    assert!(compared > 3000, "{compared}");
    let (joints, home) = six_joints(Intersecting.to_poe_chain().unwrap());
    let compared = agrees_with(&Intersecting, &[], [true; 6], |t, _| {
        spherical_wrist(&joints, &home, t, Shoulder::Intersecting)
    });
    assert!(compared > 3000, "{compared}");
    let (joints, home) = six_joints(STANFORD.to_poe_chain().unwrap());
    let revolute = [true, true, false, true, true, true];
    let compared = agrees_with(&STANFORD, &[], revolute, |t, _| {
        spherical_wrist(&joints, &home, t, Shoulder::Intersecting)
    });
    assert!(compared > 5000, "{compared}");
    let chain = LbrIiwa14R820.to_poe_chain().unwrap();
    let joints: [screwgen::Joint<f64>; 7] = core::array::from_fn(|i| chain.joints()[i]);
    let home = *chain.home_pose();
    let compared = agrees_with(&LbrIiwa14R820, &[2], [true; 7], |t, free| {
        let (reduced, reduced_home) = holding_joint(&joints, &home, 2, free[0]);
        let solutions = spherical_wrist(&reduced, &reduced_home, t, Shoulder::Intersecting);
        with_held_joint(&solutions, &joints, 2, free[0])
    });
    assert!(compared > 3000, "{compared}");
}

/// An exact flag is a promise (issue 27): a mirrored rotation, a NaN or
/// infinite target and a NaN held value get no solution, and `nearest`
/// answers `None` (also for a NaN `current`).
#[test]
fn garbage_targets_get_no_solution() {
    use screwgen::nalgebra::{Matrix3, Vector3};
    let theta = [0.5, -0.4, 0.9, -0.3, 0.7, 0.2];
    let pose = Ur5.forward_kinematics(&theta);
    assert_eq!(Ur5.analytic_ik(&pose, &[]).exact_count(), 8);
    let mirrored = Se3::from_parts(
        pose.rotation * Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0)),
        pose.translation,
    );
    // What the solver used to call exact missed the target by 0.16 m.
    assert!(Ur5.analytic_ik(&mirrored, &[]).is_empty());
    assert!(solve_ik(&Ur5, &mirrored, &theta, &IkOptions::default()).is_err());
    // Slightly skewed beyond Se3's tolerance of 1e-9: refused the same way.
    let mut skewed = pose;
    skewed.rotation[(0, 1)] += 1e-6;
    assert!(Ur5.analytic_ik(&skewed, &[]).is_empty());
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut target = pose;
        target.translation.x = bad;
        assert!(Ur5.analytic_ik(&target, &[]).is_empty(), "{bad}");
        let mut target = pose;
        target.rotation[(2, 2)] = bad;
        let solutions = Ur5.analytic_ik(&target, &[]);
        assert_eq!((solutions.len(), solutions.nearest(&theta)), (0, None));
    }
    let solutions = Ur5.analytic_ik(&pose, &[]);
    assert!(solutions.nearest(&theta).is_some());
    assert_eq!(solutions.nearest(&[f64::NAN; 6]), None);
    assert_eq!(
        solutions.nearest(&[0.0, 0.0, f64::INFINITY, 0.0, 0.0, 0.0]),
        None
    );
    // The iiwa with joint 3 held at NaN.
    let iiwa = LbrIiwa14R820;
    let theta7 = [0.2, 0.5, -0.3, 1.1, 0.4, -0.6, 0.9];
    let pose = iiwa.forward_kinematics(&theta7);
    assert!(iiwa.analytic_ik(&pose, &[theta7[2]]).exact_count() > 0);
    let held_nan = iiwa.analytic_ik(&pose, &[f64::NAN]);
    assert_eq!((held_nan.len(), held_nan.nearest(&theta7)), (0, None));
    assert!(iiwa.analytic_ik(&pose, &[f64::INFINITY]).is_empty());
}

/// The Franka Emika Panda from the catalog's URDF, base to hand, with
/// joint 7 held: read from the tool, a spherical wrist (axes 1, 2, 3 meet
/// at the shoulder) after the intersecting axes 6 and 5, joint 4 the elbow.
/// Its class constants are literals (joint 7's motion moves the target).
#[derive(screwgen::Kinematics)]
#[chain(
    urdf = "urdf/panda.urdf",
    base = "panda_link0",
    tip = "panda_hand",
    analytic_ik(free = ["panda_joint7"])
)]
struct PandaHand;

/// 1000 configurations within the Panda's limits, q7 held at the source's
/// value: every exact solution reaches the target to 1e-10 by the generated
/// forward kinematics and by the run-time evaluator, the source is among
/// the solutions, every solution holds q7.
#[test]
fn panda_with_joint_7_held_reaches_the_target_and_includes_the_source() {
    let evaluator = PandaHand.to_poe_chain().unwrap();
    let mut rng = Rng::new(2021);
    let mut counts = [0usize; 17];
    for _ in 0..1000 {
        let theta = rng.within(&PandaHand.joint_limits());
        let target = PandaHand.forward_kinematics(&theta);
        let solutions = PandaHand.analytic_ik(&target, &[theta[6]]);
        counts[solutions.exact_count()] += 1;
        for entry in solutions.entries() {
            assert_eq!(entry.theta[6], theta[6]);
            if entry.exact {
                let error = pose_error(&PandaHand.forward_kinematics(&entry.theta), &target);
                assert!(error < 1e-10, "{theta:?} -> {:?}: {error:e}", entry.theta);
                let error = pose_error(&evaluator.forward_kinematics(&entry.theta), &target);
                assert!(error < 1e-10, "{theta:?} -> {:?}: {error:e}", entry.theta);
            }
        }
        assert!(
            contains_within(&solutions, &theta, 1e-8),
            "{theta:?} not among {solutions:?}"
        );
    }
    // The shoulder and wrist flips always, both elbows where the other
    // elbow reaches: 4 or 8.
    assert_eq!(counts[4] + counts[8], 1000, "{counts:?}");
    assert!(counts[8] > 300, "{counts:?}");
}

/// The same written as the catalog's hand-written `Panda` (tool at the
/// flange): the same closed form, and the generic runtime solver on the
/// reversed chain (`reversed_chain`, `spherical_wrist`) gives the same sets,
/// order, flags and branches, held values beyond the limits included. The
/// angles agree to 1e-8: near the folded elbow (θ4 = 2.67, beyond the
/// limits) the two solvers' differently written elbow distance amplifies
/// rounding to about 2e-9.
#[test]
fn panda_solutions_are_the_generic_solvers_ones() {
    use screwgen::__private::{
        holding_joint, reversed_chain, reversed_solutions, spherical_wrist, HeldJoint, Shoulder,
    };
    fn generic(
        chain: &screwgen::PoeChain<f64, 7>,
        t: &Se3<f64>,
        value: f64,
    ) -> screwgen::IkSolutions<f64, 7> {
        let joints: [screwgen::Joint<f64>; 7] = core::array::from_fn(|i| chain.joints()[i]);
        let (reduced, reduced_home) = holding_joint(&joints, chain.home_pose(), 6, value);
        let (reversed, reversed_home) = reversed_chain(&reduced, &reduced_home);
        let solved = spherical_wrist(
            &reversed,
            &reversed_home,
            &t.inverse(),
            Shoulder::Intersecting,
        );
        reversed_solutions(&solved, &Some(HeldJoint::new(6, value, true)))
    }
    let hand = PandaHand.to_poe_chain().unwrap();
    let compared = agrees_within(&PandaHand, &[6], [true; 7], 1e-8, |t, free| {
        generic(&hand, t, free[0])
    });
    assert!(compared > 3000, "{compared}");
    let flange = Panda.to_poe_chain().unwrap();
    let compared = agrees_within(&Panda, &[6], [true; 7], 1e-8, |t, free| {
        generic(&flange, t, free[0])
    });
    assert!(compared > 3000, "{compared}");
}

/// The Panda's singularities as the generated docs name them (the shoulder:
/// axes 1 and 3 aligned at θ2 = 0; the elbow: the shoulder centre, axis 4
/// and the wrist point in one plane, at the θ4 the docs give): within 1e-7
/// of each, the solutions next to the source are flagged least squares, and
/// `JacobianSvd` of joints 1 to 6 (q7 held) confirms it.
#[test]
fn panda_near_singularities_the_solver_says_so() {
    // The elbow: joint 4 (about −y through (0.0825, 0, 0.649) m) turns the
    // wrist point (0, 0, 1.033) m; the shoulder centre is (0, 0, 0.333) m.
    // The distance between them is largest and least where the wrist
    // point's lever is antiparallel and parallel to the shoulder's (angles
    // in the x-z plane, which a turn about −y by θ4 lowers by θ4).
    let lever = (-0.0825f64).atan2(1.033 - 0.649);
    let shoulder = (-0.0825f64).atan2(0.333 - 0.649);
    let folded = lever - shoulder;
    let stretched = folded - core::f64::consts::PI;
    let base = [0.3, -0.6, 0.2, -1.7, -0.4, 1.9, 0.5];
    for (joint, value) in [
        (1, 0.0),
        (1, core::f64::consts::PI),
        (3, stretched),
        (3, folded),
    ] {
        let mut theta = base;
        theta[joint] = value + 1e-7;
        let jacobian = PandaHand.spatial_jacobian(&theta);
        let six: screwgen::nalgebra::SMatrix<f64, 6, 6> = jacobian.fixed_columns::<6>(0).into();
        let svd = JacobianSvd::new(&six).unwrap();
        assert!(svd.smallest_singular_value() < 1e-6, "joint {joint}");
        let target = PandaHand.forward_kinematics(&theta);
        let solutions = PandaHand.analytic_ik(&target, &[theta[6]]);
        let near: Vec<_> = solutions
            .entries()
            .iter()
            .filter(|e| (0..7).all(|i| joint_difference(e.theta[i], theta[i], true).abs() < 1e-3))
            .collect();
        assert!(!near.is_empty(), "joint {joint}: {solutions:?}");
        assert!(near.iter().all(|e| !e.exact), "joint {joint}: {near:?}");
        for entry in solutions.entries().iter().filter(|e| e.exact) {
            let error = pose_error(&PandaHand.forward_kinematics(&entry.theta), &target);
            assert!(error < 1e-10);
        }
    }
    // Away from them (θ2 = 0.01): exact, and the source among the solutions.
    let mut theta = base;
    theta[1] = 0.01;
    let solutions = PandaHand.analytic_ik(&PandaHand.forward_kinematics(&theta), &[theta[6]]);
    assert_eq!(solutions.exact_count(), solutions.len());
    assert!(contains_within(&solutions, &theta, 1e-8));
}

/// The catalog's UR10 with a made-up calibration of the usual size
/// (`urdf/ur10_calibrated.urdf`: origins moved by about 1e-5 rad and 1e-6
/// m), so that axes 2, 3, 4 are a hair off parallel and axes 5 and 6 a hair
/// off meeting: in the UR family only within the tolerance.
#[derive(screwgen::Kinematics)]
#[chain(
    urdf = "urdf/ur10_calibrated.urdf",
    base = "base_link",
    tip = "tool0",
    analytic_ik(angle_tolerance = 1e-4, distance_tolerance = 1e-5)
)]
struct Ur10Calibrated;

/// The relations accepted within the tolerance are the near ones, at the
/// deviations the calibration put in.
#[test]
fn calibrated_ur10_records_the_relations_it_accepted() {
    use screwgen::NearKind;
    let near = Ur10Calibrated.near_relations();
    let kinds: Vec<(&[usize], NearKind)> = near.iter().map(|r| (r.joints, r.kind)).collect();
    assert_eq!(
        kinds,
        [
            (&[2, 3][..], NearKind::Parallel),
            (&[3, 4][..], NearKind::Parallel),
            (&[5, 6][..], NearKind::Meeting),
        ],
        "{near:?}"
    );
    for relation in near {
        let (low, high) = match relation.kind {
            NearKind::Parallel => (3e-6, 3e-5),
            _ => (1e-7, 5e-6),
        };
        assert!(
            relation.deviation > low && relation.deviation < high,
            "{relation}"
        );
    }
    // The exact UR10 accepts nothing.
    assert!(Ur10.near_relations().is_empty());
}

/// 1000 random configurations of the calibrated UR10 within its limits:
/// every exact solution within 1e-10 of the target by the chain's own
/// forward kinematics, exact ones first, and the source among the solutions
/// to 1e-8 except next to a singularity (the smallest singular value of
/// J^s at the source under 0.02), where the idealised chain can have fewer
/// roots than the chain (two shoulder or elbow roots a few milliradians
/// apart, where the idealised chain's pair has merged into one least-squares
/// root). The residuals are printed: the idealised closed form's (its
/// solution nearest the source: what a solver ignoring the calibration
/// would return) and the refined ones.
#[test]
fn calibrated_ur10_solutions_reach_the_target_and_include_the_source() {
    let (joints, home) = six_joints(Ur10Calibrated.to_poe_chain().unwrap());
    let idealised = screwgen::__private::ThreeParallelConstants::new(&joints, &home);
    let mut rng = Rng::new(1515);
    let (mut worst, mut before) = (0.0f64, 0.0f64);
    let (mut eight, mut found, mut marked, mut misses) = (0, 0, 0, Vec::new());
    for _ in 0..1000 {
        let theta = rng.within(&Ur10Calibrated.joint_limits());
        let target = Ur10Calibrated.forward_kinematics(&theta);
        let distance = |s: &[f64; 6]| {
            (0..6)
                .map(|i| joint_difference(s[i], theta[i], true).abs())
                .fold(0.0, f64::max)
        };
        let nearest = |solutions: &screwgen::IkSolutions<f64, 6>| {
            solutions
                .iter()
                .min_by(|a, b| distance(a).total_cmp(&distance(b)))
                .copied()
        };
        if let Some(closest) = nearest(&idealised.solve(&target)) {
            let reached = Ur10Calibrated.forward_kinematics(&closest);
            before = before.max(pose_error(&reached, &target));
        }
        let solutions = Ur10Calibrated.analytic_ik(&target, &[]);
        if solutions.exact_count() == 8 {
            eight += 1;
        }
        for entry in solutions.entries().iter().filter(|e| e.exact) {
            let reached = Ur10Calibrated.forward_kinematics(&entry.theta);
            let error = pose_error(&reached, &target);
            assert!(error < 1e-10, "{theta:?} -> {:?}: {error:e}", entry.theta);
            worst = worst.max(error);
        }
        let flags: Vec<bool> = solutions.entries().iter().map(|e| e.exact).collect();
        assert!(flags.windows(2).all(|w| w[0] || !w[1]), "{flags:?}");
        let off = nearest(&solutions).map_or(f64::INFINITY, |s| distance(&s));
        if off < 1e-8 {
            found += 1;
        } else {
            let jacobian = Ur10Calibrated.spatial_jacobian(&theta);
            let smallest = JacobianSvd::new(&jacobian)
                .unwrap()
                .smallest_singular_value();
            misses.push((smallest, off, solutions.near_singularity()));
        }
        if solutions.near_singularity() {
            marked += 1;
        }
    }
    println!(
        "calibrated UR10, 1000 targets: the source among the solutions for {found} \
         (the others {misses:?}: smallest singular value at the source, distance to \
         the nearest solution, marked); 8 exact solutions for {eight}; largest residual of an \
         exact solution {worst:e}, of the idealised closed form's {before:e}"
    );
    assert!(worst < 1e-10);
    assert!(eight > 700, "{eight}");
    assert!(found >= 990, "{found}");
    assert!(
        misses.iter().all(|&(smallest, _, _)| smallest < 0.02),
        "{misses:?}"
    );
    // Each miss is one the set says is near a singularity, and few others
    // are (two in 1000: σ_min 1.5e-4 and 4.1e-4).
    assert!(misses.iter().all(|&(_, _, near)| near), "{misses:?}");
    println!("marked near a singularity: {marked}");
    assert!(marked <= 5, "{marked}");
    // The steps matter: the closed form alone misses by the calibration's size.
    assert!(before > 1e-7, "{before:e}");
}
