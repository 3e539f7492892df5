//! Inverse kinematics: `screwgen::solve_ik` against the `k` crate's
//! `JacobianIkSolver`, per solve, on the same problems.
//!
//! `cargo bench -p screwgen-robots --bench ik`
//!
//! For UR5 and Panda, 256 problems: a target that is the pose of a
//! configuration drawn uniformly within the joint limits, and a start that
//! is either another such configuration (`random start`) or the target's
//! configuration moved by up to ±0.1 rad per joint (`near start`, as when
//! tracking a moving target). Each benchmark iteration solves the next
//! problem, so Criterion's time is the mean time per solve over them. All
//! solvers stop at 1e-6 m and 1e-6 rad. `k` reads the arm from
//! `robots/urdf/<arm>.urdf`, whose forward kinematics is checked against
//! ours first; it runs at most 1000 iterations with its default step
//! multiplier 0.5. The success rates and percentiles are in the
//! `ik_success` example.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use screwgen::{solve_ik, Chain, IkMethod, IkOptions, Se3};
use screwgen_robots::{Panda, Ur5};

use screwgen_testkit::Rng;

const PROBLEMS: usize = 256;

struct Problem<const N: usize> {
    target: Se3<f64>,
    k_target: k::Isometry3<f64>,
    random_start: [f64; N],
    near_start: [f64; N],
}

fn k_chain(file: &str, tip_link: &str) -> k::SerialChain<f64> {
    let path = format!("{}/urdf/{file}", env!("CARGO_MANIFEST_DIR"));
    let chain = k::Chain::<f64>::from_urdf_file(&path).expect("the catalog's URDF file reads");
    k::SerialChain::from_end(chain.find_link(tip_link).expect("the tip link"))
}

fn k_isometry(pose: &Se3<f64>) -> k::Isometry3<f64> {
    let h = pose.to_homogeneous();
    let rotation =
        k::nalgebra::Rotation3::from_matrix_unchecked(k::nalgebra::Matrix3::from_fn(|r, c| {
            h[(r, c)]
        }));
    k::Isometry3::from_parts(
        k::Translation3::new(h[(0, 3)], h[(1, 3)], h[(2, 3)]),
        k::UnitQuaternion::from_rotation_matrix(&rotation),
    )
}

fn problems<const N: usize>(
    arm: &impl Chain<N, Scalar = f64>,
    k_arm: &k::SerialChain<f64>,
) -> Vec<Problem<N>> {
    let limits = arm.joint_limits();
    let mut rng = Rng::new(0xbe0c_0000 + N as u64);
    (0..PROBLEMS)
        .map(|_| {
            let truth = rng.within(&limits);
            let target = arm.forward_kinematics(&truth);
            // k's forward kinematics agrees with ours.
            k_arm
                .set_joint_positions(&truth)
                .expect("within the limits");
            let k_pose = k_arm.end_transform().to_homogeneous();
            let ours = target.to_homogeneous();
            assert!(
                (0..16).all(|i| (k_pose[i] - ours[i]).abs() < 1e-9),
                "k's FK differs"
            );
            let near_start = core::array::from_fn(|i| {
                let [low, high] = limits[i].expect("the catalog's arms have limits");
                (truth[i] + 0.2 * (rng.unit() - 0.5)).clamp(low, high)
            });
            Problem {
                target,
                k_target: k_isometry(&target),
                random_start: rng.within(&limits),
                near_start,
            }
        })
        .collect()
}

fn bench_arm<const N: usize>(
    c: &mut Criterion,
    name: &str,
    arm: &impl Chain<N, Scalar = f64>,
    k_arm: &k::SerialChain<f64>,
) {
    let problems = problems(arm, k_arm);
    let mut group = c.benchmark_group(format!("ik/{name}"));
    let lm = IkOptions::default();
    let newton = IkOptions {
        method: IkMethod::NewtonRaphsonBody,
        ..IkOptions::default()
    };
    type Start<const N: usize> = fn(&Problem<N>) -> &[f64; N];
    let starts: [(&str, Start<N>); 2] = [
        ("random start", |p| &p.random_start),
        ("near start", |p| &p.near_start),
    ];
    for (label, start) in starts {
        for (solver, options) in [("screwgen LM", &lm), ("screwgen Newton (body)", &newton)] {
            if solver.contains("Newton") && label == "random start" {
                continue; // pure Newton is for nearby starts
            }
            let mut next = 0;
            group.bench_function(format!("{solver}/{label}"), |b| {
                b.iter(|| {
                    let problem = &problems[next % PROBLEMS];
                    next += 1;
                    black_box(
                        solve_ik(arm, &problem.target, start(problem), options)
                            .expect("valid input"),
                    )
                })
            });
        }
        let solver = k::JacobianIkSolver::new(1e-6, 1e-6, 0.5, 1000);
        let mut next = 0;
        group.bench_function(format!("k JacobianIkSolver/{label}"), |b| {
            b.iter(|| {
                let problem = &problems[next % PROBLEMS];
                next += 1;
                k_arm
                    .set_joint_positions(start(problem))
                    .expect("within the limits");
                black_box(
                    k::InverseKinematicsSolver::solve(&solver, k_arm, &problem.k_target).is_ok(),
                )
            })
        });
    }
    group.finish();
}

fn benches(c: &mut Criterion) {
    bench_arm(c, "UR5", &Ur5, &k_chain("ur5.urdf", "tool0"));
    bench_arm(c, "Panda", &Panda, &k_chain("panda.urdf", "panda_link8"));
}

criterion_group! {
    name = ik;
    config = Criterion::default().sample_size(20).measurement_time(std::time::Duration::from_secs(4));
    targets = benches
}
criterion_main!(ik);
