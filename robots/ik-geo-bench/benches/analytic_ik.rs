//! Closed-form inverse kinematics: the generated `analytic_ik` against the
//! `ik-geo` crate (0.1.2, IK-Geo's Rust implementation) on the same arm and
//! targets, and against the numerical `solve_ik`.
//!
//! `cargo bench --manifest-path robots/ik-geo-bench/Cargo.toml` (ik-geo's
//! nlopt dependency needs `cmake`, so this bench is a workspace of its own)
//!
//! 256 targets per arm, each the pose of a configuration drawn within the
//! joint limits; each iteration solves the next. ik-geo gets the same
//! geometry as its h (axes) and p (link vectors) from our product of
//! exponentials, and the target with g0's rotation taken off; before timing,
//! every solution it calls exact is checked to reach the target by our
//! forward kinematics. Arms: the UR5 (ik-geo's three-parallel-two-intersecting
//! solver) and the iiwa with joint 3 held at 0 (a spherical wrist after two
//! intersecting axes: ik-geo's spherical-two-intersecting solver on the
//! reduced chain; ours solves the 7-joint chain with the held value, and the
//! reduced chain written as a 6-joint arm of numbers, `IiwaSix`).
//! And the Panda with joint 7 held at 0: ours reads it from the tool (a
//! spherical wrist after two intersecting axes, axes 1, 2, 3 meeting at the
//! shoulder), ik-geo solves joints 1 to 6 by its 1D search
//! (`two_intersecting`: axes 5 and 6 meet, θ4 searched; it finds nothing
//! here, as axes 1, 2, 3 meet and the position alone fixes θ4) and by its
//! closed form on the chain read from the tool (`spherical_two_intersecting`
//! on joints 6 to 1, every exact solution checked). ik-geo's 1D search
//! may miss solutions: the counts of exact solutions are printed. And the
//! 2D search on three general 6R arms (`RandomSixR`, `SkewedUr5`,
//! `LargeRandomSixR`) against
//! ik-geo's `gen_six_dof`.
//! It also prints how often `solve_ik` (from θ = 0) lands on one of the
//! closed-form solutions.
//!
//! Instruction counts (deterministic, for a loaded machine): with
//! `SCREWGEN_IK_COUNT=1` the bench runs each solver once over the 256 UR5
//! targets, then the 256 iiwa targets, each in its own non-inlined function,
//! and exits, so that
//! `valgrind --tool=callgrind --toggle-collect='*count_*' <bench binary>`
//! and `callgrind_annotate` give each function's instructions (÷ 256 a solve);
//! this mode also counts the Stanford arm (l0 = 1, l1 = 0.5: fields, so its
//! class constants are computed at run time) and an industrial-type arm of
//! numbers (`Industrial`), on 256 targets each.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use ik_geo::inverse_kinematics::auxiliary::Matrix3x7;
use ik_geo::nalgebra as ng;
use ik_geo::robot::IKSolver;
use screwgen::{solve_ik, AnalyticIk, Chain, IkOptions, Joint, Se3};
use screwgen_robots::{
    LargeRandomSixR, LbrIiwa14R820, OffsetPanda, Panda, ParallelElbow, RandomSixR, SkewedUr5,
    StanfordArm, Ur5,
};

use screwgen_testkit::Rng;

const TARGETS: usize = 256;

/// The iiwa with joint 3 at 0 as a 6-joint arm of numbers (joints a1, a2,
/// a4 to a7): a spherical wrist after intersecting axes 1 and 2, whose class
/// constants the derive writes as literals; ik-geo's arm for the held case
/// is this one.
#[derive(screwgen::Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(omega = [0, 1, 0], q = [0, 0, 0.36]),
    revolute(omega = [0, -1, 0], q = [0, 0, 0.78]),
    revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(omega = [0, 1, 0], q = [0, 0, 1.18]),
    revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    g0(rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation = [0, 0, 1.306]),
    analytic_ik,
)]
struct IiwaSix;

/// A spherical-wrist arm after parallel axes 2 and 3 (the industrial type),
/// of numbers only; counted, not timed (ik-geo is not run on it).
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

/// Where two axes meet, if they do (within 1e-9).
fn meeting(a: &Joint<f64>, b: &Joint<f64>) -> Option<screwgen::nalgebra::Vector3<f64>> {
    let (u, v, w) = (a.axis, b.axis, a.point - b.point);
    let (c, d, e) = (u.dot(&v), u.dot(&w), v.dot(&w));
    let denominator = 1.0 - c * c;
    if denominator < 1e-12 {
        return None;
    }
    let (s, t) = ((c * e - d) / denominator, (e - c * d) / denominator);
    let (on_a, on_b) = (a.point + u * s, b.point + v * t);
    ((on_a - on_b).norm() < 1e-9).then(|| (on_a + on_b) / 2.0)
}

/// ik-geo's arm for six of our joints and home pose: h the axes, p the
/// vectors from a point on one axis to one on the next (base first, tool
/// last). Where an axis meets the next (else the previous), its point is the
/// meeting point: ik-geo's decompositions read intersecting axes from a
/// zero p (a spherical wrist's three points are its centre).
fn ik_geo_robot(
    joints: &[Joint<f64>],
    home_pose: &Se3<f64>,
    build: fn(ng::Matrix3x6<f64>, Matrix3x7<f64>) -> ik_geo::robot::Robot,
) -> ik_geo::robot::Robot {
    ik_geo_robot_meeting_from(joints, home_pose, build, 0)
}

/// [`ik_geo_robot`] with meeting points only from joint `first` (0-based)
/// on: the Panda's two_intersecting needs only axes 5 and 6's, and its
/// subproblem 5 degenerates on the zero link vectors of axes 1, 2, 3
/// meeting (it called none of its solutions exact), so joints 1 to 4 keep
/// points off the meeting point (joint 2's moved 0.1 m along its axis).
fn ik_geo_robot_meeting_from(
    joints: &[Joint<f64>],
    home_pose: &Se3<f64>,
    build: fn(ng::Matrix3x6<f64>, Matrix3x7<f64>) -> ik_geo::robot::Robot,
    first: usize,
) -> ik_geo::robot::Robot {
    let h = ng::Matrix3x6::from_fn(|r, c| joints[c].axis[r]);
    let mut points: Vec<[f64; 3]> = vec![[0.0; 3]];
    for (i, joint) in joints.iter().enumerate() {
        let own = if first > 0 && i == 1 {
            joint.point + joint.axis * 0.1
        } else {
            joint.point
        };
        let point = [joints.get(i + 1), i.checked_sub(1).map(|p| &joints[p])]
            .into_iter()
            .flatten()
            .filter(|_| i >= first)
            .find_map(|other| meeting(joint, other))
            .unwrap_or(own);
        points.push([point.x, point.y, point.z]);
    }
    let t = home_pose.translation;
    points.push([t.x, t.y, t.z]);
    let p = Matrix3x7::from_fn(|r, c| points[c + 1][r] - points[c][r]);
    build(h, p)
}

/// The target for ik-geo: rotation R_d R0ᵀ (its tool frame is frame 6 at
/// the zero configuration), translation as is.
fn ik_geo_target(target: &Se3<f64>, home_pose: &Se3<f64>) -> (ng::Matrix3<f64>, ng::Vector3<f64>) {
    let rotation = target.rotation * home_pose.rotation.transpose();
    (
        ng::Matrix3::from_fn(|r, c| rotation[(r, c)]),
        ng::Vector3::new(
            target.translation.x,
            target.translation.y,
            target.translation.z,
        ),
    )
}

fn pose_error(a: &Se3<f64>, b: &Se3<f64>) -> f64 {
    (a.to_homogeneous() - b.to_homogeneous()).amax()
}

fn bench(c: &mut Criterion) {
    let mut rng = Rng::new(0x1515);

    // UR5.
    let ur5 = Ur5.to_poe_chain().expect("the UR5 is a valid chain");
    let ur5_ik_geo = ik_geo_robot(
        ur5.joints(),
        ur5.home_pose(),
        ik_geo::robot::three_parallel_two_intersecting,
    );
    let configurations: Vec<[f64; 6]> = (0..TARGETS)
        .map(|_| rng.within(&Ur5.joint_limits()))
        .collect();
    let targets: Vec<Se3<f64>> = configurations
        .iter()
        .map(|theta| Ur5.forward_kinematics(theta))
        .collect();
    let ik_geo_targets: Vec<_> = targets
        .iter()
        .map(|t| ik_geo_target(t, ur5.home_pose()))
        .collect();
    let (mut ours, mut theirs, mut numerical_matches, mut numerical_converged) = (0, 0, 0, 0);
    for (target, (rotation, translation)) in targets.iter().zip(&ik_geo_targets) {
        let solutions = Ur5.analytic_ik(target, &[]);
        ours += solutions.exact_count();
        for (q, least_squares) in ur5_ik_geo.ik(*rotation, *translation) {
            if !least_squares {
                theirs += 1;
                let theta: [f64; 6] = core::array::from_fn(|i| q[i]);
                let error = pose_error(&Ur5.forward_kinematics(&theta), target);
                assert!(
                    error < 1e-8,
                    "ik-geo's solution misses our target by {error:e}"
                );
            }
        }
        if let Ok(numerical) = solve_ik(&Ur5, target, &[0.0; 6], &IkOptions::default()) {
            numerical_converged += 1;
            let turn = core::f64::consts::TAU;
            if solutions.iter().any(|s| {
                (0..6).all(|i| {
                    let d = s[i] - numerical.theta[i];
                    (d - turn * (d / turn).round()).abs() < 1e-4
                })
            }) {
                numerical_matches += 1;
            }
        }
    }
    println!(
        "UR5, {TARGETS} targets: {ours} exact solutions from analytic_ik, {theirs} from ik-geo; \
         solve_ik converged {numerical_converged} times, {numerical_matches} on a closed-form solution (1e-4 rad)"
    );

    if std::env::var_os("SCREWGEN_IK_COUNT").is_some() {
        count_screwgen_ur5(&targets);
        count_ik_geo_ur5(&ur5_ik_geo, &ik_geo_targets);
        count_solve_ik_ur5(&targets);
    }

    let counting = std::env::var_os("SCREWGEN_IK_COUNT").is_some();
    let mut next = 0;
    if !counting {
        let mut group = c.benchmark_group("analytic_ik/ur5");
        group.bench_function("screwgen analytic_ik (all solutions)", |b| {
            b.iter(|| {
                next = (next + 1) % TARGETS;
                black_box(Ur5.analytic_ik(black_box(&targets[next]), &[]))
            })
        });
        group.bench_function("ik-geo 0.1.2 (all solutions)", |b| {
            b.iter(|| {
                next = (next + 1) % TARGETS;
                let (rotation, translation) = ik_geo_targets[next];
                black_box(ur5_ik_geo.ik(black_box(rotation), black_box(translation)))
            })
        });
        group.bench_function("screwgen solve_ik (one solution, from 0)", |b| {
            b.iter(|| {
                next = (next + 1) % TARGETS;
                black_box(solve_ik(
                    &Ur5,
                    black_box(&targets[next]),
                    &[0.0; 6],
                    &IkOptions::default(),
                ))
            })
        });
        group.finish();
    }

    // iiwa with joint 3 held at 0.
    let iiwa = LbrIiwa14R820
        .to_poe_chain()
        .expect("the iiwa is a valid chain");
    let reduced: Vec<Joint<f64>> = iiwa
        .joints()
        .iter()
        .enumerate()
        .filter(|(i, _)| *i != 2)
        .map(|(_, j)| *j)
        .collect();
    let iiwa_ik_geo = ik_geo_robot(
        &reduced,
        iiwa.home_pose(),
        ik_geo::robot::spherical_two_intersecting,
    );
    let targets: Vec<Se3<f64>> = (0..TARGETS)
        .map(|_| {
            let mut theta = rng.within(&LbrIiwa14R820.joint_limits());
            theta[2] = 0.0;
            LbrIiwa14R820.forward_kinematics(&theta)
        })
        .collect();
    let ik_geo_targets: Vec<_> = targets
        .iter()
        .map(|t| ik_geo_target(t, iiwa.home_pose()))
        .collect();
    let (mut ours, mut theirs) = (0, 0);
    for (target, (rotation, translation)) in targets.iter().zip(&ik_geo_targets) {
        ours += LbrIiwa14R820.analytic_ik(target, &[0.0]).exact_count();
        for (q, least_squares) in iiwa_ik_geo.ik(*rotation, *translation) {
            if !least_squares {
                theirs += 1;
                let theta = [q[0], q[1], 0.0, q[2], q[3], q[4], q[5]];
                let error = pose_error(&LbrIiwa14R820.forward_kinematics(&theta), target);
                assert!(
                    error < 1e-8,
                    "ik-geo's solution misses our target by {error:e}"
                );
            }
        }
    }
    let six: usize = targets
        .iter()
        .map(|t| IiwaSix.analytic_ik(t, &[]).exact_count())
        .sum();
    assert_eq!(six, ours, "the 6-joint iiwa solves the same targets");
    println!("iiwa (a3 = 0), {TARGETS} targets: {ours} exact solutions from analytic_ik, {theirs} from ik-geo");

    if std::env::var_os("SCREWGEN_IK_COUNT").is_some() {
        count_screwgen_iiwa_held(&targets);
        count_screwgen_iiwa_six(&targets);
        count_ik_geo_iiwa(&iiwa_ik_geo, &ik_geo_targets);
        let mut draw = |chain: &dyn Fn(&[f64; 6]) -> Se3<f64>, limits: [(f64, f64); 6]| {
            (0..TARGETS)
                .map(|_| {
                    chain(&core::array::from_fn(|i| {
                        rng.uniform(limits[i].0, limits[i].1)
                    }))
                })
                .collect::<Vec<_>>()
        };
        let stanford = StanfordArm { l0: 1.0, l1: 0.5 };
        let mut limits = [(-3.1, 3.1); 6];
        limits[2] = (-0.4, 0.8);
        let stanford_targets = draw(&|t| stanford.forward_kinematics(t), limits);
        let industrial_targets = draw(&|t| Industrial.forward_kinematics(t), [(-3.1, 3.1); 6]);
        count_screwgen_stanford(&stanford, &stanford_targets);
        count_screwgen_industrial(&industrial_targets);
    }

    let panda = panda_case(&mut rng);
    if counting {
        count_screwgen_panda(&panda.targets);
        count_ik_geo_panda(&panda.robot, &panda.ik_geo_targets);
        count_ik_geo_panda_reversed(&panda.reversed, &panda.reversed_targets);
        std::process::exit(0);
    }

    parts(c, &mut rng);

    let mut group = c.benchmark_group("analytic_ik/iiwa a3 held");
    group.bench_function("screwgen analytic_ik (all solutions)", |b| {
        b.iter(|| {
            next = (next + 1) % TARGETS;
            black_box(LbrIiwa14R820.analytic_ik(black_box(&targets[next]), &[0.0]))
        })
    });
    group.bench_function("ik-geo 0.1.2 (all solutions)", |b| {
        b.iter(|| {
            next = (next + 1) % TARGETS;
            let (rotation, translation) = ik_geo_targets[next];
            black_box(iiwa_ik_geo.ik(black_box(rotation), black_box(translation)))
        })
    });
    group.bench_function(
        "screwgen analytic_ik, as a 6-joint arm (all solutions)",
        |b| {
            b.iter(|| {
                next = (next + 1) % TARGETS;
                black_box(IiwaSix.analytic_ik(black_box(&targets[next]), &[]))
            })
        },
    );
    group.finish();

    let mut group = c.benchmark_group("analytic_ik/panda a7 held");
    group.bench_function("screwgen analytic_ik (all solutions)", |b| {
        b.iter(|| {
            next = (next + 1) % TARGETS;
            black_box(Panda.analytic_ik(black_box(&panda.targets[next]), &[0.0]))
        })
    });
    group.bench_function("ik-geo 0.1.2 two_intersecting (1D search)", |b| {
        b.iter(|| {
            next = (next + 1) % TARGETS;
            let (rotation, translation) = panda.ik_geo_targets[next];
            black_box(panda.robot.ik(black_box(rotation), black_box(translation)))
        })
    });
    group.bench_function(
        "ik-geo 0.1.2 spherical_two_intersecting, read from the tool (all solutions)",
        |b| {
            b.iter(|| {
                next = (next + 1) % TARGETS;
                let (rotation, translation) = panda.reversed_targets[next];
                black_box(
                    panda
                        .reversed
                        .ik(black_box(rotation), black_box(translation)),
                )
            })
        },
    );
    group.finish();

    search_benches(c, &mut rng);
}

/// ik-geo's form of targets: rotation and translation.
type IkGeoTargets = Vec<(ng::Matrix3<f64>, ng::Vector3<f64>)>;

/// A solver's answers as (θ with θ7 = 0 for a 6-joint arm, exact).
type Answers<'a> = &'a dyn Fn(&Se3<f64>) -> Vec<([f64; 7], bool)>;

/// One search chain's targets, ours and ik-geo's, and the exact counts of
/// both (ik-geo's checked against our forward kinematics), printed.
fn search_targets(
    name: &str,
    thetas: &[[f64; 7]],
    fk: &dyn Fn(&[f64; 7]) -> Se3<f64>,
    solve: Answers,
    home_pose: &Se3<f64>,
    robots: &[(&str, &ik_geo::robot::Robot)],
) -> (Vec<Se3<f64>>, IkGeoTargets) {
    let targets: Vec<Se3<f64>> = thetas.iter().map(fk).collect();
    let ik_geo_targets: Vec<_> = targets
        .iter()
        .map(|t| ik_geo_target(t, home_pose))
        .collect();
    let ours: usize = targets
        .iter()
        .map(|t| solve(t).iter().filter(|(_, exact)| *exact).count())
        .sum();
    let mut line = format!("{name}, {TARGETS} targets: {ours} exact solutions from analytic_ik");
    for (label, robot) in robots {
        let (mut called_exact, mut reaching) = (0, 0);
        for (target, (rotation, translation)) in targets.iter().zip(&ik_geo_targets) {
            for (q, least_squares) in robot.ik(*rotation, *translation) {
                let theta = [q[0], q[1], q[2], q[3], q[4], q[5], 0.0];
                called_exact += usize::from(!least_squares);
                reaching += usize::from(pose_error(&fk(&theta), target) < 1e-6);
            }
        }
        line += &format!("; ik-geo {label}: {called_exact} called exact, {reaching} within 1e-6");
    }
    println!("{line}");
    (targets, ik_geo_targets)
}

/// The 1D-search classes against ik-geo's on the same chains, one run.
fn search_benches(c: &mut Criterion, rng: &mut Rng) {
    let limits = Panda.joint_limits();
    let thetas: Vec<[f64; 7]> = (0..TARGETS)
        .map(|_| {
            let mut theta = rng.within(&limits);
            theta[6] = 0.0;
            theta
        })
        .collect();
    let chain = OffsetPanda.to_poe_chain().expect("a valid chain");
    let home = *chain.home_pose();
    let panda_geo = ik_geo_robot_meeting_from(
        &chain.joints()[..6],
        &home,
        ik_geo::robot::two_intersecting,
        4,
    );
    let (targets, geo_targets) = search_targets(
        "offset Panda (a7 = 0)",
        &thetas,
        &|t| OffsetPanda.forward_kinematics(t),
        &|t| {
            let s = OffsetPanda.analytic_ik(t, &[0.0]);
            s.entries().iter().map(|e| (e.theta, e.exact)).collect()
        },
        &home,
        &[("two_intersecting", &panda_geo)],
    );
    let mut next = 0;
    let mut group = c.benchmark_group("analytic_ik/offset panda a7 held (1D search)");
    group.bench_function("screwgen analytic_ik (1D search, all solutions)", |b| {
        b.iter(|| {
            next = (next + 1) % TARGETS;
            black_box(OffsetPanda.analytic_ik(black_box(&targets[next]), &[0.0]))
        })
    });
    group.bench_function("ik-geo 0.1.2 two_intersecting (1D search)", |b| {
        b.iter(|| {
            next = (next + 1) % TARGETS;
            let (rotation, translation) = geo_targets[next];
            black_box(panda_geo.ik(black_box(rotation), black_box(translation)))
        })
    });
    group.finish();
    parallel_elbow_bench(c, rng);
    general_benches(c, rng);
}

/// [`search_benches`] on the parallel-elbow chain: ik-geo's `two_parallel`
/// and `two_intersecting`.
fn parallel_elbow_bench(c: &mut Criterion, rng: &mut Rng) {
    let thetas: Vec<[f64; 7]> = (0..TARGETS)
        .map(|_| {
            let mut theta = [0.0; 7];
            for value in &mut theta[..6] {
                *value = rng.uniform(-3.1, 3.1);
            }
            theta
        })
        .collect();
    let chain = ParallelElbow.to_poe_chain().expect("a valid chain");
    let home = *chain.home_pose();
    let parallel = ik_geo_robot(chain.joints(), &home, ik_geo::robot::two_parallel);
    let intersecting = ik_geo_robot(chain.joints(), &home, ik_geo::robot::two_intersecting);
    let six = |t: &[f64; 7]| -> [f64; 6] { core::array::from_fn(|i| t[i]) };
    let (targets, geo_targets) = search_targets(
        "parallel elbow",
        &thetas,
        &|t| ParallelElbow.forward_kinematics(&six(t)),
        &|t| {
            let s = ParallelElbow.analytic_ik(t, &[]);
            let seven = |e: &[f64; 6]| core::array::from_fn(|i| if i < 6 { e[i] } else { 0.0 });
            s.entries()
                .iter()
                .map(|e| (seven(&e.theta), e.exact))
                .collect()
        },
        &home,
        &[
            ("two_parallel", &parallel),
            ("two_intersecting", &intersecting),
        ],
    );
    let mut next = 0;
    let mut group = c.benchmark_group("analytic_ik/parallel elbow (1D search)");
    group.bench_function("screwgen analytic_ik (1D search, all solutions)", |b| {
        b.iter(|| {
            next = (next + 1) % TARGETS;
            black_box(ParallelElbow.analytic_ik(black_box(&targets[next]), &[]))
        })
    });
    for (label, robot) in [
        ("two_parallel", &parallel),
        ("two_intersecting", &intersecting),
    ] {
        group.bench_function(format!("ik-geo 0.1.2 {label} (1D search)"), |b| {
            b.iter(|| {
                next = (next + 1) % TARGETS;
                let (rotation, translation) = geo_targets[next];
                black_box(robot.ik(black_box(rotation), black_box(translation)))
            })
        });
    }
    group.finish();
}

/// The 2D-search class against ik-geo's `gen_six_dof` on the same general
/// 6R chains (a random arm, a skewed UR5), one run: 64 targets each (ik-geo
/// takes milliseconds a solve), 10 samples.
fn general_benches(c: &mut Criterion, rng: &mut Rng) {
    let random = RandomSixR.to_poe_chain().expect("a valid chain");
    general_bench(c, rng, "random 6R", &RandomSixR, &random);
    let skewed = SkewedUr5.to_poe_chain().expect("a valid chain");
    general_bench(c, rng, "skewed UR5", &SkewedUr5, &skewed);
    let large = LargeRandomSixR.to_poe_chain().expect("a valid chain");
    general_bench(c, rng, "large random 6R", &LargeRandomSixR, &large);
}

/// [`general_benches`] on one arm.
fn general_bench<C: AnalyticIk<6, Scalar = f64>>(
    c: &mut Criterion,
    rng: &mut Rng,
    name: &str,
    arm: &C,
    chain: &screwgen::PoeChain<f64, 6>,
) {
    const GENERAL_TARGETS: usize = 64;
    let thetas: Vec<[f64; 7]> = (0..GENERAL_TARGETS)
        .map(|_| {
            let mut theta = [0.0; 7];
            for value in &mut theta[..6] {
                *value = rng.uniform(-3.1, 3.1);
            }
            theta
        })
        .collect();
    let home = *chain.home_pose();
    let robot = ik_geo_robot(chain.joints(), &home, ik_geo::robot::gen_six_dof);
    let six = |t: &[f64; 7]| -> [f64; 6] { core::array::from_fn(|i| t[i]) };
    let seven = |e: &[f64; 6]| core::array::from_fn(|i| if i < 6 { e[i] } else { 0.0 });
    let targets: Vec<Se3<f64>> = thetas
        .iter()
        .map(|t| arm.forward_kinematics(&six(t)))
        .collect();
    let geo_targets: Vec<_> = targets.iter().map(|t| ik_geo_target(t, &home)).collect();
    let ours: usize = targets
        .iter()
        .map(|t| arm.analytic_ik(t, &[]).exact_count())
        .sum();
    let (mut called_exact, mut reaching) = (0, 0);
    for (target, (rotation, translation)) in targets.iter().zip(&geo_targets) {
        for (q, least_squares) in robot.ik(*rotation, *translation) {
            let theta: [f64; 7] = seven(&[q[0], q[1], q[2], q[3], q[4], q[5]]);
            called_exact += usize::from(!least_squares);
            reaching +=
                usize::from(pose_error(&arm.forward_kinematics(&six(&theta)), target) < 1e-6);
        }
    }
    println!(
        "{name}, {GENERAL_TARGETS} targets: {ours} exact solutions from analytic_ik; ik-geo \
         gen_six_dof: {called_exact} called exact, {reaching} within 1e-6"
    );
    let mut next = 0;
    let mut group = c.benchmark_group(format!("analytic_ik/{name} (2D search)"));
    group.sample_size(10);
    group.bench_function("screwgen analytic_ik (2D search, all solutions)", |b| {
        b.iter(|| {
            next = (next + 1) % GENERAL_TARGETS;
            black_box(arm.analytic_ik(black_box(&targets[next]), &[]))
        })
    });
    group.bench_function("ik-geo 0.1.2 gen_six_dof (2D search)", |b| {
        b.iter(|| {
            next = (next + 1) % GENERAL_TARGETS;
            let (rotation, translation) = geo_targets[next];
            black_box(robot.ik(black_box(rotation), black_box(translation)))
        })
    });
    group.finish();
}

/// The Panda with joint 7 held at 0: the targets, ik-geo's arm (joints 1 to
/// 6, the flange at θ7 = 0 as its tool) and its targets.
struct PandaCase {
    targets: Vec<Se3<f64>>,
    robot: ik_geo::robot::Robot,
    ik_geo_targets: Vec<(ng::Matrix3<f64>, ng::Vector3<f64>)>,
    /// ik-geo's closed form on the chain read from the tool (joints 6 to
    /// 1: axes 6 and 5 meet, axes 3, 2, 1 meet at the shoulder, its
    /// `spherical_two_intersecting`), and its targets (g_d⁻¹).
    reversed: ik_geo::robot::Robot,
    reversed_targets: Vec<(ng::Matrix3<f64>, ng::Vector3<f64>)>,
}

/// The chain read from the tool: joint k is joint 7 − k (1-based) with its
/// axis and point in the home tool frame, the axis negated, and the home
/// pose g0⁻¹, so that its forward kinematics at (θ6, …, θ1) is g(θ)⁻¹.
fn reversed_chain(joints: &[Joint<f64>], home_pose: &Se3<f64>) -> (Vec<Joint<f64>>, Se3<f64>) {
    let to_tool = home_pose.rotation.transpose();
    let reversed = joints
        .iter()
        .rev()
        .map(|joint| Joint {
            axis: -(to_tool * joint.axis),
            point: to_tool * (joint.point - home_pose.translation),
            ..*joint
        })
        .collect();
    (reversed, home_pose.inverse())
}

/// The Panda's targets and ik-geo's arm; every solution ik-geo calls exact
/// is checked against our forward kinematics, and the exact counts printed.
fn panda_case(rng: &mut Rng) -> PandaCase {
    let chain = Panda.to_poe_chain().expect("the Panda is a valid chain");
    let robot = ik_geo_robot_meeting_from(
        &chain.joints()[..6],
        chain.home_pose(),
        ik_geo::robot::two_intersecting,
        4,
    );
    let targets: Vec<Se3<f64>> = (0..TARGETS)
        .map(|_| {
            let mut theta = rng.within(&Panda.joint_limits());
            theta[6] = 0.0;
            Panda.forward_kinematics(&theta)
        })
        .collect();
    let ik_geo_targets: Vec<_> = targets
        .iter()
        .map(|t| ik_geo_target(t, chain.home_pose()))
        .collect();
    let (joints, home) = reversed_chain(&chain.joints()[..6], chain.home_pose());
    let reversed = ik_geo_robot(&joints, &home, ik_geo::robot::spherical_two_intersecting);
    let reversed_targets: Vec<_> = targets
        .iter()
        .map(|t| ik_geo_target(&t.inverse(), &home))
        .collect();
    let mut reversed_exact = 0;
    for (target, (rotation, translation)) in targets.iter().zip(&reversed_targets) {
        for (q, least_squares) in reversed.ik(*rotation, *translation) {
            if !least_squares {
                reversed_exact += 1;
                let theta = [q[5], q[4], q[3], q[2], q[1], q[0], 0.0];
                let error = pose_error(&Panda.forward_kinematics(&theta), target);
                assert!(
                    error < 1e-8,
                    "ik-geo's solution misses our target by {error:e}"
                );
            }
        }
    }
    let (mut ours, mut theirs, mut theirs_exact, mut theirs_reaching) = (0, 0, 0, 0);
    for (target, (rotation, translation)) in targets.iter().zip(&ik_geo_targets) {
        let solutions = Panda.analytic_ik(target, &[0.0]);
        ours += solutions.exact_count();
        for entry in solutions.entries().iter().filter(|e| e.exact) {
            let error = pose_error(&Panda.forward_kinematics(&entry.theta), target);
            assert!(error < 1e-10, "our solution misses by {error:e}");
        }
        for (q, least_squares) in robot.ik(*rotation, *translation) {
            theirs_exact += usize::from(!least_squares);
            theirs += 1;
            let theta = [q[0], q[1], q[2], q[3], q[4], q[5], 0.0];
            let error = pose_error(&Panda.forward_kinematics(&theta), target);
            if error < 1e-6 {
                theirs_reaching += 1;
            }
        }
    }
    println!(
        "Panda (a7 = 0), {TARGETS} targets: {ours} exact solutions from analytic_ik; ik-geo's 1D \
         search returned {theirs} ({theirs_exact} called exact), {theirs_reaching} of them within \
         1e-6 of the target; ik-geo's spherical_two_intersecting on the chain read from the \
         tool: {reversed_exact} exact"
    );
    PandaCase {
        targets,
        robot,
        ik_geo_targets,
        reversed,
        reversed_targets,
    }
}

#[inline(never)]
fn count_screwgen_panda(targets: &[Se3<f64>]) {
    for target in targets {
        black_box(Panda.analytic_ik(black_box(target), &[0.0]));
    }
}

#[inline(never)]
fn count_ik_geo_panda(
    robot: &ik_geo::robot::Robot,
    targets: &[(ng::Matrix3<f64>, ng::Vector3<f64>)],
) {
    // Every other target (the 1D search is slow under callgrind); in the
    // other order than the UR5's, so that the linker folds nothing.
    for (rotation, translation) in targets.iter().rev().step_by(2) {
        black_box(robot.ik(black_box(*rotation), black_box(*translation)));
    }
}

#[inline(never)]
fn count_ik_geo_panda_reversed(
    robot: &ik_geo::robot::Robot,
    targets: &[(ng::Matrix3<f64>, ng::Vector3<f64>)],
) {
    // Every target, from the second, then the first: an order of its own,
    // so that the linker folds nothing.
    for (rotation, translation) in targets[1..].iter().chain(&targets[..1]) {
        black_box(robot.ik(black_box(*rotation), black_box(*translation)));
    }
}

/// The parts of a solve whose cost may differ between CPUs, on 256
/// argument sets: 24 atan2 (screwgen's table kernel and std's; a UR5 solve
/// of 8 solutions takes 20), 24 square roots (it takes 19), and the
/// solution set's 16 zeroed entries returned by value (its initialisation
/// and copy).
fn parts(c: &mut Criterion, rng: &mut Rng) {
    use screwgen::{Branch, IkSolutionEntry, Real};
    let arguments: Vec<[(f64, f64); 24]> = (0..TARGETS)
        .map(|_| core::array::from_fn(|_| (rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0))))
        .collect();
    let mut next = 0;
    let mut group = c.benchmark_group("analytic_ik/parts of a UR5 solve");
    group.bench_function("24 atan2, screwgen's table", |b| {
        b.iter(|| {
            next = (next + 1) % TARGETS;
            let pairs = black_box(&arguments[next]);
            pairs.iter().fold(0.0, |sum, (y, x)| sum + y.atan2_of(*x))
        })
    });
    group.bench_function("24 atan2, std", |b| {
        b.iter(|| {
            next = (next + 1) % TARGETS;
            let pairs = black_box(&arguments[next]);
            pairs.iter().fold(0.0, |sum, (y, x)| sum + y.atan2(*x))
        })
    });
    group.bench_function("24 sqrt", |b| {
        b.iter(|| {
            next = (next + 1) % TARGETS;
            let pairs = black_box(&arguments[next]);
            pairs
                .iter()
                .fold(0.0, |sum, (y, x)| sum + (y * y + x * x).sqrt())
        })
    });
    group.bench_function("16 zeroed entries returned (the solution set)", |b| {
        b.iter(|| {
            let blank = IkSolutionEntry {
                theta: [0.0f64; 6],
                exact: false,
                branch: Branch::default(),
            };
            black_box([black_box(blank); 16])
        })
    });
    group.finish();
}

#[inline(never)]
fn count_screwgen_iiwa_held(targets: &[Se3<f64>]) {
    for target in targets {
        black_box(LbrIiwa14R820.analytic_ik(black_box(target), &[0.0]));
    }
}

#[inline(never)]
fn count_screwgen_stanford(arm: &StanfordArm, targets: &[Se3<f64>]) {
    for target in targets {
        black_box(arm.analytic_ik(black_box(target), &[]));
    }
}

#[inline(never)]
fn count_screwgen_industrial(targets: &[Se3<f64>]) {
    for target in targets {
        black_box(Industrial.analytic_ik(black_box(target), &[]));
    }
}

#[inline(never)]
fn count_screwgen_iiwa_six(targets: &[Se3<f64>]) {
    for target in targets {
        black_box(IiwaSix.analytic_ik(black_box(target), &[]));
    }
}

#[inline(never)]
fn count_ik_geo_iiwa(
    robot: &ik_geo::robot::Robot,
    targets: &[(ng::Matrix3<f64>, ng::Vector3<f64>)],
) {
    // In reverse, so that the linker does not fold this into `count_ik_geo_ur5`.
    for (rotation, translation) in targets.iter().rev() {
        black_box(robot.ik(black_box(*rotation), black_box(*translation)));
    }
}

#[inline(never)]
fn count_screwgen_ur5(targets: &[Se3<f64>]) {
    for target in targets {
        black_box(Ur5.analytic_ik(black_box(target), &[]));
    }
}

#[inline(never)]
fn count_ik_geo_ur5(
    robot: &ik_geo::robot::Robot,
    targets: &[(ng::Matrix3<f64>, ng::Vector3<f64>)],
) {
    for (rotation, translation) in targets {
        black_box(robot.ik(black_box(*rotation), black_box(*translation)));
    }
}

#[inline(never)]
fn count_solve_ik_ur5(targets: &[Se3<f64>]) {
    for target in targets {
        black_box(solve_ik(&Ur5, black_box(target), &[0.0; 6], &IkOptions::default()).ok());
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
