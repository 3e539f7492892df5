//! One configuration with its sines and cosines in SIMD lanes: the `Tree`
//! methods of the G1, the Panda's eight links and Baxter (the lane path
//! where this CPU has AVX2 and FMA, the whole body compiled for AVX-512
//! where it has that too) and their bodies with `DetectedTrig` (the AVX2
//! lanes alone) against their scalar path (one `sin_cos` per joint, what
//! no_std builds and other CPUs run) and against the run-time evaluator, on
//! random configurations within the limits and beyond them.

use screwgen::__private::one_configuration::{self as oc, Path, TreeBodies};
use screwgen::__private::{
    lanes_in_one_configuration, whole_body_in_avx512, DetectedTrig, ScalarTrig,
};
use screwgen::nalgebra::SMatrix;
use screwgen::{
    KinematicsBuffer, PoeTree, PoseAndJacobians, PosesAndSpatialBuffer, Se3, SimdLevel, Tree,
    TreeBuffer,
};
use screwgen_robots::{Baxter, PandaLinks, Robotiq2f85, G1};

use screwgen_testkit::Rng;

/// The largest entry-wise difference of two slices (infinite where one
/// entry is NaN and the other not, which `f64::max` would skip).
fn worst(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| match (x.is_nan(), y.is_nan()) {
            (false, false) => (x - y).abs(),
            (true, true) => 0.0,
            _ => f64::INFINITY,
        })
        .fold(0.0, f64::max)
}

/// Every method of `tree` against its scalar path and `evaluator`, and
/// the worst difference to the scalar path.
fn check<T, const N: usize, const F: usize, const J: usize>(
    tree: &T,
    evaluator: &PoeTree<f64, N, F, J>,
    seed: u64,
) -> f64
where
    T: Tree<N, F, Scalar = f64> + TreeBodies<N, F>,
{
    let limits = Tree::joint_limits(tree);
    let mut rng = Rng::new(seed);
    let mut largest: f64 = 0.0;
    // The `_into` buffers, kept over the rounds as a control loop keeps
    // them (the method's, and one per path), filled with garbage by hand
    // every third round.
    let mut method_buffers = (
        KinematicsBuffer::<T, N, F>::new(),
        PosesAndSpatialBuffer::<T, N, F>::new(),
    );
    let mut path_buffers = Path::ALL.map(|_| {
        (
            KinematicsBuffer::<T, N, F>::new(),
            PosesAndSpatialBuffer::<T, N, F>::new(),
        )
    });
    let mut oracle_buffer = KinematicsBuffer::<PoeTree<f64, N, F, J>, N, F>::new();
    for round in 0..200 {
        let theta: [f64; N] = match round % 2 {
            0 => rng.within(&limits),
            // Beyond the limits: every quadrant of the lane kernel.
            _ => core::array::from_fn(|_| rng.uniform(-12.0, 12.0)),
        };
        if round % 3 == 2 {
            garbage(&mut method_buffers, round);
            garbage(&mut oracle_buffer, round);
            for buffers in &mut path_buffers {
                garbage(buffers, round);
            }
        }
        let all = tree.frame_kinematics(&theta);
        let scalar = oc::frame_kinematics_on(Path::Scalar, tree, &theta);
        evaluator.frame_kinematics_into(&theta, &mut oracle_buffer);
        tree.frame_kinematics_into(&theta, &mut method_buffers.0);
        tree.frame_poses_and_spatial_jacobians_into(&theta, &mut method_buffers.1);
        let mut into = vec![("method".to_string(), &*method_buffers.0, &*method_buffers.1)];
        let oracle = evaluator.frame_kinematics(&theta);
        let (poses, spatial) = tree.frame_poses_and_spatial_jacobians(&theta);
        let (scalar_poses, scalar_spatial) =
            oc::frame_poses_and_spatial_jacobians_on(Path::Scalar, tree, &theta);
        let lone_poses = tree.frame_poses(&theta);
        let lone_spatial = tree.frame_spatial_jacobians(&theta);
        let lone_body = tree.frame_body_jacobians(&theta);
        for k in 0..F {
            let pose = all[k].pose.to_homogeneous();
            let differences = [
                worst(pose.as_slice(), scalar[k].pose.to_homogeneous().as_slice()),
                worst(
                    all[k].spatial_jacobian.as_slice(),
                    scalar[k].spatial_jacobian.as_slice(),
                ),
                worst(
                    all[k].body_jacobian.as_slice(),
                    scalar[k].body_jacobian.as_slice(),
                ),
                worst(
                    poses[k].to_homogeneous().as_slice(),
                    scalar_poses[k].to_homogeneous().as_slice(),
                ),
                worst(spatial[k].as_slice(), scalar_spatial[k].as_slice()),
                worst(
                    lone_poses[k].to_homogeneous().as_slice(),
                    scalar_poses[k].to_homogeneous().as_slice(),
                ),
                worst(lone_spatial[k].as_slice(), scalar_spatial[k].as_slice()),
                worst(lone_body[k].as_slice(), scalar[k].body_jacobian.as_slice()),
            ];
            for difference in differences {
                assert!(
                    difference <= 1e-12,
                    "frame {k}: {difference:e} at {theta:?}"
                );
                largest = largest.max(difference);
            }
            let against_oracle = [
                worst(pose.as_slice(), oracle[k].pose.to_homogeneous().as_slice()),
                worst(
                    all[k].spatial_jacobian.as_slice(),
                    oracle[k].spatial_jacobian.as_slice(),
                ),
                worst(
                    all[k].body_jacobian.as_slice(),
                    oracle[k].body_jacobian.as_slice(),
                ),
            ];
            for difference in against_oracle {
                assert!(
                    difference <= 1e-12,
                    "frame {k}: {difference:e} at {theta:?}"
                );
            }
            // A column the frame does not depend on is exactly zero on both paths.
            for i in 0..N {
                let zero = scalar[k].spatial_jacobian.column(i).amax() == 0.0;
                assert_eq!(all[k].spatial_jacobian.column(i).amax() == 0.0, zero);
            }
        }
        // Every path this CPU runs (`Path`: the scalar path, the AVX2
        // lanes, the whole body in AVX-512), each of the five bodies,
        // whatever the method chooses.
        for (path, buffers) in Path::ALL.into_iter().zip(&mut path_buffers) {
            oc::frame_kinematics_into_on(path, tree, &theta, &mut buffers.0);
            oc::frame_poses_and_spatial_jacobians_into_on(path, tree, &theta, &mut buffers.1);
            into.push((format!("{path:?}"), &*buffers.0, &*buffers.1));
        }
        // The `_into` methods and bodies, after any earlier round and any
        // garbage, against the scalar path and the run-time evaluator (and
        // its own `_into`, the trait's default).
        for (name, all, (poses, spatial)) in into {
            for k in 0..F {
                let scalar_pose = scalar[k].pose.to_homogeneous();
                let pose = all[k].pose.to_homogeneous();
                let differences = [
                    worst(pose.as_slice(), scalar_pose.as_slice()),
                    worst(poses[k].to_homogeneous().as_slice(), scalar_pose.as_slice()),
                    worst(
                        all[k].spatial_jacobian.as_slice(),
                        scalar[k].spatial_jacobian.as_slice(),
                    ),
                    worst(spatial[k].as_slice(), scalar[k].spatial_jacobian.as_slice()),
                    worst(
                        all[k].body_jacobian.as_slice(),
                        scalar[k].body_jacobian.as_slice(),
                    ),
                    worst(pose.as_slice(), oracle[k].pose.to_homogeneous().as_slice()),
                    worst(spatial[k].as_slice(), oracle[k].spatial_jacobian.as_slice()),
                    worst(
                        all[k].body_jacobian.as_slice(),
                        oracle[k].body_jacobian.as_slice(),
                    ),
                    worst(
                        all[k].body_jacobian.as_slice(),
                        oracle_buffer[k].body_jacobian.as_slice(),
                    ),
                    worst(
                        all[k].spatial_jacobian.as_slice(),
                        oracle_buffer[k].spatial_jacobian.as_slice(),
                    ),
                ];
                for difference in differences {
                    assert!(
                        difference <= 1e-12,
                        "{name} _into, round {round}, frame {k}: {difference:e} at {theta:?}"
                    );
                    largest = largest.max(difference);
                }
            }
        }
        for path in Path::ALL.into_iter().filter(|path| path.available()) {
            let poses = oc::frame_poses_on(path, tree, &theta);
            let spatial = oc::frame_spatial_jacobians_on(path, tree, &theta);
            let (both_poses, both_spatial) =
                oc::frame_poses_and_spatial_jacobians_on(path, tree, &theta);
            let body = oc::frame_body_jacobians_on(path, tree, &theta);
            let all = oc::frame_kinematics_on(path, tree, &theta);
            for k in 0..F {
                let scalar_pose = scalar[k].pose.to_homogeneous();
                let differences = [
                    worst(poses[k].to_homogeneous().as_slice(), scalar_pose.as_slice()),
                    worst(
                        both_poses[k].to_homogeneous().as_slice(),
                        scalar_pose.as_slice(),
                    ),
                    worst(
                        all[k].pose.to_homogeneous().as_slice(),
                        scalar_pose.as_slice(),
                    ),
                    worst(spatial[k].as_slice(), scalar[k].spatial_jacobian.as_slice()),
                    worst(
                        both_spatial[k].as_slice(),
                        scalar[k].spatial_jacobian.as_slice(),
                    ),
                    worst(
                        all[k].spatial_jacobian.as_slice(),
                        scalar[k].spatial_jacobian.as_slice(),
                    ),
                    worst(body[k].as_slice(), scalar[k].body_jacobian.as_slice()),
                    worst(
                        all[k].body_jacobian.as_slice(),
                        scalar[k].body_jacobian.as_slice(),
                    ),
                ];
                for difference in differences {
                    assert!(
                        difference <= 1e-12,
                        "{path:?}, frame {k}: {difference:e} at {theta:?}"
                    );
                    largest = largest.max(difference);
                }
            }
        }
    }
    largest
}

/// Garbage in every entry of an `_into` buffer, written by hand as a caller
/// may (`TreeBuffer::value_mut`): NaN, or a number that is no entry's.
fn garbage<B: GarbageIn>(buffer: &mut B, round: usize) {
    let value = match round % 2 {
        0 => f64::NAN,
        _ => 1234.5,
    };
    buffer.fill(value);
}

/// A buffer (or pair of buffers) `garbage` fills.
trait GarbageIn {
    fn fill(&mut self, value: f64);
}

impl<R, const N: usize, const F: usize> GarbageIn for TreeBuffer<R, [PoseAndJacobians<f64, N>; F]> {
    fn fill(&mut self, value: f64) {
        for frame in self.value_mut() {
            frame.pose.rotation.fill(value);
            frame.pose.translation.fill(value);
            frame.spatial_jacobian.fill(value);
            frame.body_jacobian.fill(value);
        }
    }
}

impl<R, const N: usize, const F: usize> GarbageIn
    for TreeBuffer<R, ([Se3<f64>; F], [SMatrix<f64, 6, N>; F])>
{
    fn fill(&mut self, value: f64) {
        let (poses, spatial) = self.value_mut();
        for pose in poses {
            pose.rotation.fill(value);
            pose.translation.fill(value);
        }
        for jacobian in spatial {
            jacobian.fill(value);
        }
    }
}

impl<A: GarbageIn, B: GarbageIn> GarbageIn for (A, B) {
    fn fill(&mut self, value: f64) {
        self.0.fill(value);
        self.1.fill(value);
    }
}

/// On a CPU with AVX2 and FMA the lane path is the one taken (else the test
/// compares the scalar path with itself, which proves nothing about lanes).
#[test]
fn the_lane_path_is_taken_where_the_cpu_has_avx2() {
    let avx2 = SimdLevel::avx2().is_some();
    assert_eq!(lanes_in_one_configuration(), avx2);
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    let vl = std::is_x86_feature_detected!("avx512vl");
    #[cfg(not(any(target_arch = "x86", target_arch = "x86_64")))]
    let vl = false;
    let avx512 = SimdLevel::avx512().is_some() && vl;
    assert_eq!(whole_body_in_avx512(), avx512);
    assert_eq!(Path::Lanes.available(), avx2);
    assert_eq!(Path::WholeInAvx512.available(), avx512);
    assert!(Path::Scalar.available());
    if !avx2 {
        return;
    }
    // The lane kernel's sines differ from the scalar kernel's in the last
    // bits: some entry of some configuration shows it.
    let mut rng = Rng::new(7);
    let differs = (0..50).any(|_| {
        let theta: [f64; 29] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        G1.frame_poses(&theta) != G1.poses_body::<ScalarTrig>(&theta)
            && G1.poses_body::<DetectedTrig>(&theta) != G1.poses_body::<ScalarTrig>(&theta)
    });
    assert!(
        differs,
        "the lane path gave the scalar path's bits every time"
    );
}

#[test]
fn g1_lanes_agree_with_the_scalar_path_and_the_evaluator() {
    let evaluator = G1.to_poe_tree().expect("a valid tree");
    let largest = check(&G1, &evaluator, 0x51d);
    println!("G1: largest difference to the scalar path {largest:e}");
}

#[test]
fn panda_links_lanes_agree_with_the_scalar_path_and_the_evaluator() {
    let evaluator = PandaLinks.to_poe_tree().expect("a valid tree");
    let largest = check(&PandaLinks, &evaluator, 0x9a4d);
    println!("Panda links: largest difference to the scalar path {largest:e}");
}

#[test]
fn baxter_lanes_agree_with_the_scalar_path_and_the_evaluator() {
    let evaluator = Baxter.to_poe_tree().expect("a valid tree");
    let largest = check(&Baxter, &evaluator, 0xba7);
    println!("Baxter: largest difference to the scalar path {largest:e}");
}

/// Mimic joints: their own angle slots (a multiplier other than ±1) go
/// through the lanes with the independent joints'.
#[test]
fn robotiq_mimics_lanes_agree_with_the_scalar_path_and_the_evaluator() {
    let evaluator = Robotiq2f85.to_poe_tree().expect("a valid tree");
    let largest = check(&Robotiq2f85, &evaluator, 0x2f85);
    println!("Robotiq 2F-85: largest difference to the scalar path {largest:e}");
}
