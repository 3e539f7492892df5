//! The batch API at every lane width this CPU runs (the portable `wide`
//! lanes forced, AVX2 + FMA, AVX-512F), and the lane code in f32 lanes,
//! against the run-time loop evaluator `PoeChain` (an independent oracle: no
//! generated code) on configurations within the joint limits, for batch
//! lengths that leave every possible remainder.

use crate::lanes::levels;
use screwgen::nalgebra::SMatrix;
use screwgen::{
    forward_kinematics_batch, forward_kinematics_batch_with, spatial_jacobian_batch,
    spatial_jacobian_batch_with, Chain, LaneChain, PoeChain, Se3, SimdLevel,
};
use screwgen_robots::{CobraS600, LbrIiwa14R820, Panda, StanfordArm, Ur10, Ur5};
use screwgen_testkit::Rng;

/// Lengths with every remainder modulo 4 and 8, and an empty batch.
const LENGTHS: [usize; 9] = [0, 1, 3, 4, 5, 7, 8, 9, 203];

fn configurations<const N: usize>(evaluator: &PoeChain<f64, N>, count: usize) -> Vec<[f64; N]> {
    let mut rng = Rng::new(0x9e37_79b9_7f4a_7c15 ^ count as u64);
    let limits = evaluator.joint_limits();
    (0..count).map(|_| rng.within(&limits)).collect()
}

/// The batch of `level` agrees with `evaluator` to 1e-12 in every entry of
/// g_e and J^s of every configuration.
fn assert_batch_agrees<const N: usize>(
    name: &str,
    level: SimdLevel,
    chain: &impl LaneChain<N>,
    evaluator: &PoeChain<f64, N>,
) {
    for count in LENGTHS {
        let thetas = configurations(evaluator, count);
        let mut poses = vec![Se3::identity(); count];
        let mut jacobians = vec![SMatrix::<f64, 6, N>::zeros(); count];
        forward_kinematics_batch_with(level, chain, &thetas, &mut poses).unwrap();
        spatial_jacobian_batch_with(level, chain, &thetas, &mut jacobians).unwrap();
        for (k, theta) in thetas.iter().enumerate() {
            let expected = evaluator.kinematics(theta);
            let pose_error = (poses[k].to_homogeneous() - expected.pose.to_homogeneous()).amax();
            let jacobian_error = (jacobians[k] - expected.spatial_jacobian).amax();
            assert!(
                pose_error < 1e-12 && jacobian_error < 1e-12,
                "{name} at {} ({count} configurations, #{k}): g_e off by {pose_error:e}, J^s by {jacobian_error:e}",
                level.name()
            );
        }
    }
}

fn assert_every_level_agrees<const N: usize>(
    name: &str,
    chain: &impl LaneChain<N>,
    evaluator: Result<PoeChain<f64, N>, screwgen::ChainError>,
) {
    let evaluator = evaluator.expect("a catalog chain is valid");
    for level in levels() {
        assert_batch_agrees(name, level, chain, &evaluator);
    }
}

#[test]
fn every_level_agrees_with_the_evaluator() {
    assert_every_level_agrees("UR5", &Ur5, Ur5.to_poe_chain());
    assert_every_level_agrees("UR10", &Ur10, Ur10.to_poe_chain());
    assert_every_level_agrees("Panda", &Panda, Panda.to_poe_chain());
    let iiwa = LbrIiwa14R820;
    assert_every_level_agrees("iiwa14", &iiwa, iiwa.to_poe_chain());
    let stanford = StanfordArm { l0: 0.7, l1: 0.4 };
    assert_every_level_agrees("Stanford arm", &stanford, stanford.to_poe_chain());
    assert_every_level_agrees("Cobra s600", &CobraS600, CobraS600.to_poe_chain());
}

#[test]
fn the_dispatching_entry_points_agree_with_the_evaluator() {
    let evaluator = Ur5.to_poe_chain().unwrap();
    let thetas = configurations(&evaluator, 37);
    let mut poses = vec![Se3::identity(); 37];
    let mut jacobians = vec![SMatrix::<f64, 6, 6>::zeros(); 37];
    forward_kinematics_batch(&Ur5, &thetas, &mut poses).unwrap();
    spatial_jacobian_batch(&Ur5, &thetas, &mut jacobians).unwrap();
    for (k, theta) in thetas.iter().enumerate() {
        let expected = evaluator.kinematics(theta);
        assert!((poses[k].to_homogeneous() - expected.pose.to_homogeneous()).amax() < 1e-12);
        assert!((jacobians[k] - expected.spatial_jacobian).amax() < 1e-12);
    }
}

/// The levels named are those `std` reports for this CPU: a CPU with AVX2
/// and FMA gets its 4-lane kernel, with AVX-512F the 8-lane one.
#[cfg(target_arch = "x86_64")]
#[test]
fn detect_follows_the_cpu() {
    let avx2 = is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma");
    let avx512 = avx2 && is_x86_feature_detected!("avx512f");
    assert_eq!(SimdLevel::avx2().is_some(), avx2);
    assert_eq!(SimdLevel::avx512().is_some(), avx512);
    let expected = if avx512 { 8 } else { 4 };
    assert_eq!(SimdLevel::detect().lanes(), expected);
}

#[test]
fn mismatched_lengths_are_an_error() {
    for level in levels() {
        let thetas = [[0.0; 6]; 5];
        let mut poses = [Se3::identity(); 4];
        let error = forward_kinematics_batch_with(level, &Ur5, &thetas, &mut poses).unwrap_err();
        assert_eq!((error.configurations, error.outputs), (5, 4));
        let mut jacobians = [SMatrix::<f64, 6, 6>::zeros(); 6];
        let error = spatial_jacobian_batch_with(level, &Ur5, &thetas, &mut jacobians).unwrap_err();
        assert_eq!((error.configurations, error.outputs), (5, 6));
    }
}

/// The lane code in f32 lanes (`wide`'s and simba's plain-array ones, 4 to 16
/// lanes) against the f64 evaluator, to f32 accuracy.
#[test]
fn f32_lanes_agree_with_the_evaluator() {
    use simba::simd::{AutoF32x16, AutoF32x8, SimdValue, WideF32x8};

    fn check<T: screwgen::SimdReal + SimdValue<Element = f32>>(
        make: impl Fn([f32; 16]) -> T,
        evaluator: &PoeChain<f64, 6>,
    ) {
        let thetas = configurations(evaluator, 16);
        let lanes: [T; 6] =
            core::array::from_fn(|joint| make(core::array::from_fn(|k| thetas[k][joint] as f32)));
        let pose = Ur5.forward_kinematics_lanes(&lanes);
        let jacobian = Ur5.spatial_jacobian_lanes(&lanes);
        for (k, theta) in thetas.iter().enumerate().take(T::LANES) {
            let expected = evaluator.kinematics(theta);
            for (found, want) in pose
                .translation
                .iter()
                .zip(expected.pose.translation.iter())
            {
                assert!((f64::from(found.extract(k)) - *want).abs() < 1e-5);
            }
            for (found, want) in pose.rotation.iter().zip(expected.pose.rotation.iter()) {
                assert!((f64::from(found.extract(k)) - *want).abs() < 1e-5);
            }
            for (found, want) in jacobian.iter().zip(expected.spatial_jacobian.iter()) {
                assert!((f64::from(found.extract(k)) - *want).abs() < 1e-5);
            }
        }
    }

    let evaluator = Ur5.to_poe_chain().unwrap();
    let first_eight = |x: [f32; 16]| -> [f32; 8] { core::array::from_fn(|k| x[k]) };
    check(|x| WideF32x8(wide::f32x8::from(first_eight(x))), &evaluator);
    check(|x| AutoF32x8::from(first_eight(x)), &evaluator);
    check(AutoF32x16::from, &evaluator);
}

/// Panda's seven link frames and flange (a run-time tree) in lanes at every
/// level against the tree's scalar evaluator, and its flange against the
/// generated chain.
#[test]
fn tree_batches_agree_at_every_level() {
    let chain = Panda.to_poe_chain().unwrap();
    let tree: screwgen::PoeTree<f64, 7, 8> = crate::lanes::link_frames(&chain);
    for level in levels() {
        for count in LENGTHS {
            let thetas = configurations(&chain, count);
            let mut poses = vec![[Se3::identity(); 8]; count];
            let mut jacobians = vec![[SMatrix::<f64, 6, 7>::zeros(); 8]; count];
            screwgen::frame_poses_batch_with(level, &tree, &thetas, &mut poses).unwrap();
            screwgen::frame_spatial_jacobians_batch_with(level, &tree, &thetas, &mut jacobians)
                .unwrap();
            let both = poses_and_jacobians_batch(level, &tree, &thetas);
            for (c, theta) in thetas.iter().enumerate() {
                assert_same_frames(
                    "Panda PoeTree",
                    level,
                    c,
                    &both[c],
                    (&poses[c], &jacobians[c]),
                );
                let expected = screwgen::Tree::frame_kinematics(&tree, theta);
                for (k, frame) in expected.iter().enumerate() {
                    let pose_error =
                        (poses[c][k].to_homogeneous() - frame.pose.to_homogeneous()).amax();
                    let jacobian_error = (jacobians[c][k] - frame.spatial_jacobian).amax();
                    assert!(
                        pose_error < 1e-12 && jacobian_error < 1e-12,
                        "{} frame {k}: g off by {pose_error:e}, J^s by {jacobian_error:e}",
                        level.name()
                    );
                }
                let flange = Panda.forward_kinematics(theta);
                assert!((poses[c][7].to_homogeneous() - flange.to_homogeneous()).amax() < 1e-12);
                assert!((jacobians[c][7] - Panda.spatial_jacobian(theta)).amax() < 1e-12);
            }
        }
    }
}

/// Every frame of a generated tree in lanes, at every level, against the
/// same tree's generated scalar code (to 1e-12: the same expressions, other
/// instructions and the lane sin/cos) and against the run-time `PoeTree` the
/// derive also builds (`to_poe_tree`: the loop evaluator, to 1e-12: its
/// products run in another order, and its numbers are snapped in the joint
/// frames as the generated code's are); `theta` drawn in ±π.
fn generated_tree_agrees<R, const N: usize, const F: usize, const J: usize>(
    name: &str,
    tree: &R,
    reference: &screwgen::PoeTree<f64, N, F, J>,
) where
    R: screwgen::LaneTree<N, F> + screwgen::Tree<N, F, Scalar = f64> + Sync,
{
    let mut rng = Rng::new(0x9e37_79b9);
    let pi = std::f64::consts::PI;
    for level in levels() {
        for count in LENGTHS {
            let thetas: Vec<[f64; N]> = (0..count)
                .map(|_| core::array::from_fn(|_| rng.uniform(-pi, pi)))
                .collect();
            let mut poses = vec![[Se3::identity(); F]; count];
            let mut jacobians = vec![[SMatrix::<f64, 6, N>::zeros(); F]; count];
            screwgen::frame_poses_batch_with(level, tree, &thetas, &mut poses).unwrap();
            screwgen::frame_spatial_jacobians_batch_with(level, tree, &thetas, &mut jacobians)
                .unwrap();
            let both = poses_and_jacobians_batch(level, tree, &thetas);
            for (c, theta) in thetas.iter().enumerate() {
                let scalar = screwgen::Tree::frame_poses_and_spatial_jacobians(tree, theta);
                assert_same_frames(name, level, c, &both[c], (&poses[c], &jacobians[c]));
                let independent = screwgen::Tree::frame_kinematics(reference, theta);
                for k in 0..F {
                    let pose = poses[c][k].to_homogeneous();
                    let errors = [
                        (pose - scalar.0[k].to_homogeneous()).amax(),
                        (jacobians[c][k] - scalar.1[k]).amax(),
                    ];
                    assert!(
                        errors.iter().all(|&e| e < 1e-12),
                        "{name} at {}, frame {k}: off the scalar code by {errors:?}",
                        level.name()
                    );
                    let errors = [
                        (pose - independent[k].pose.to_homogeneous()).amax(),
                        (jacobians[c][k] - independent[k].spatial_jacobian).amax(),
                    ];
                    assert!(
                        errors.iter().all(|&e| e < 1e-12),
                        "{name} at {}, frame {k}: off the PoeTree by {errors:?}",
                        level.name()
                    );
                }
            }
        }
    }
}

/// `Batch::frame_poses_and_spatial_jacobians` (both from one body) at
/// `level`, after checking that it refuses outputs of another length and
/// that over threads it gives the same bits.
#[allow(clippy::type_complexity)]
fn poses_and_jacobians_batch<R, const N: usize, const F: usize>(
    level: screwgen::SimdLevel,
    tree: &R,
    thetas: &[[f64; N]],
) -> Vec<([Se3<f64>; F], [SMatrix<f64, 6, N>; F])>
where
    R: screwgen::LaneTree<N, F> + Sync,
{
    let batch = screwgen::batch::Batch::new().level(level);
    // NaN: every entry must be written.
    let nan = (
        [Se3::identity(); F],
        [SMatrix::<f64, 6, N>::from_element(f64::NAN); F],
    );
    let mut both = vec![nan; thetas.len()];
    let mut parallel = both.clone();
    let mut longer = vec![nan; thetas.len() + 1];
    let error = batch.frame_poses_and_spatial_jacobians(tree, thetas, &mut longer);
    assert_eq!(
        error.map_err(|e| (e.configurations, e.outputs)),
        Err((thetas.len(), thetas.len() + 1))
    );
    batch
        .frame_poses_and_spatial_jacobians(tree, thetas, &mut both)
        .unwrap();
    batch
        .parallel()
        .frame_poses_and_spatial_jacobians(tree, thetas, &mut parallel)
        .unwrap();
    assert!(both.iter().zip(&parallel).all(|(a, b)| a.1 == b.1
        && a.0
            .iter()
            .zip(&b.0)
            .all(|(p, q)| p.to_homogeneous() == q.to_homogeneous())));
    both
}

/// One configuration's poses and J^s from the batch of both at once against
/// those of the separate batches (checked against the scalar code), to
/// 1e-12.
fn assert_same_frames<const N: usize, const F: usize>(
    name: &str,
    level: screwgen::SimdLevel,
    c: usize,
    both: &([Se3<f64>; F], [SMatrix<f64, 6, N>; F]),
    apart: (&[Se3<f64>; F], &[SMatrix<f64, 6, N>; F]),
) {
    for k in 0..F {
        let errors = [
            (both.0[k].to_homogeneous() - apart.0[k].to_homogeneous()).amax(),
            (both.1[k] - apart.1[k]).amax(),
        ];
        assert!(
            errors.iter().all(|&e| e < 1e-12),
            "{name} poses and J^s at {}, #{c} frame {k}: off the separate batches by {errors:?}",
            level.name()
        );
    }
}

/// The derive's `LaneTree` for whole robots: the Panda's eight link frames,
/// the G1's five frames, Baxter's two grippers and head, and the Robotiq
/// gripper's mimic joints (multipliers ±1 in lanes).
#[test]
fn generated_trees_in_lanes_agree_at_every_level() {
    use screwgen_robots::{Baxter, PandaLinks, Robotiq2f85, G1};
    generated_tree_agrees(
        "PandaLinks",
        &PandaLinks,
        &PandaLinks.to_poe_tree().unwrap(),
    );
    generated_tree_agrees("G1", &G1, &G1.to_poe_tree().unwrap());
    generated_tree_agrees("Baxter", &Baxter, &Baxter.to_poe_tree().unwrap());
    generated_tree_agrees(
        "Robotiq2f85",
        &Robotiq2f85,
        &Robotiq2f85.to_poe_tree().unwrap(),
    );
}

/// The configurations as blocks of eight, the last padded with copies of the
/// last configuration.
fn theta_blocks<const N: usize>(thetas: &[[f64; N]]) -> Vec<screwgen::ThetaBlock<N>> {
    thetas
        .chunks(screwgen::BLOCK_LANES)
        .map(screwgen::ThetaBlock::from_configurations)
        .collect()
}

/// Configuration c of a batch padded to whole blocks: the padding lanes
/// repeat the last configuration.
fn padded<const N: usize>(thetas: &[[f64; N]], c: usize) -> [f64; N] {
    thetas[c.min(thetas.len() - 1)]
}

/// The block batches of `level` (structure-of-arrays: no transposes) agree
/// with `evaluator` (the run-time loop evaluator) and with the chain's own
/// scalar code to 1e-12 in every entry of g_e and J^s, in every lane of
/// every block, the padding lanes too.
fn assert_blocks_agree<const N: usize>(
    name: &str,
    level: SimdLevel,
    chain: &(impl LaneChain<N> + Chain<N, Scalar = f64>),
    evaluator: &PoeChain<f64, N>,
) {
    use screwgen::{JacobianBlock, PoseBlock, BLOCK_LANES};
    for count in LENGTHS {
        let thetas = configurations(evaluator, count);
        let blocks = theta_blocks(&thetas);
        let mut poses = vec![PoseBlock::default(); blocks.len()];
        let mut jacobians = vec![JacobianBlock::<N>::ZERO; blocks.len()];
        screwgen::forward_kinematics_blocks_with(level, chain, &blocks, &mut poses).unwrap();
        screwgen::spatial_jacobian_blocks_with(level, chain, &blocks, &mut jacobians).unwrap();
        for c in 0..blocks.len() * BLOCK_LANES {
            let (block, lane) = (c / BLOCK_LANES, c % BLOCK_LANES);
            let theta = padded(&thetas, c);
            assert_eq!(blocks[block].configuration(lane), theta);
            let expected = evaluator.kinematics(&theta);
            let pose = poses[block].pose(lane).to_homogeneous();
            let jacobian = jacobians[block].jacobian(lane);
            let errors = [
                (pose - expected.pose.to_homogeneous()).amax(),
                (jacobian - expected.spatial_jacobian).amax(),
                (pose - chain.forward_kinematics(&theta).to_homogeneous()).amax(),
                (jacobian - chain.spatial_jacobian(&theta)).amax(),
            ];
            assert!(
                errors.iter().all(|&e| e < 1e-12),
                "{name} blocks at {} ({count} configurations, #{c}): off by {errors:?}",
                level.name()
            );
        }
    }
}

#[test]
fn every_level_agrees_in_blocks() {
    fn check<const N: usize>(
        name: &str,
        chain: &(impl LaneChain<N> + Chain<N, Scalar = f64>),
        evaluator: Result<PoeChain<f64, N>, screwgen::ChainError>,
    ) {
        let evaluator = evaluator.expect("a catalog chain is valid");
        for level in levels() {
            assert_blocks_agree(name, level, chain, &evaluator);
        }
    }
    check("UR5", &Ur5, Ur5.to_poe_chain());
    check("Panda", &Panda, Panda.to_poe_chain());
    let iiwa = LbrIiwa14R820;
    check("iiwa14", &iiwa, iiwa.to_poe_chain());
    let stanford = StanfordArm { l0: 0.7, l1: 0.4 };
    check("Stanford arm", &stanford, stanford.to_poe_chain());
    check("Cobra s600", &CobraS600, CobraS600.to_poe_chain());
}

/// `Batch::frame_poses_and_spatial_jacobians_blocks` at `level`, after
/// checking that it refuses outputs of another length and that over
/// threads it gives the same bits.
#[allow(clippy::type_complexity)]
fn poses_and_jacobian_blocks<R, const N: usize, const F: usize>(
    level: screwgen::SimdLevel,
    tree: &R,
    blocks: &[screwgen::ThetaBlock<N>],
) -> Vec<([screwgen::PoseBlock; F], [screwgen::JacobianBlock<N>; F])>
where
    R: screwgen::LaneTree<N, F> + Sync,
{
    use screwgen::{JacobianBlock, PoseBlock};
    let batch = screwgen::batch::Batch::new().level(level);
    let empty = ([PoseBlock::default(); F], [JacobianBlock::<N>::ZERO; F]);
    let mut both = vec![empty; blocks.len()];
    let mut parallel = both.clone();
    let mut shorter = vec![empty; blocks.len().saturating_sub(1)];
    if !blocks.is_empty() {
        let error = batch.frame_poses_and_spatial_jacobians_blocks(tree, blocks, &mut shorter);
        assert_eq!(
            error.map_err(|e| (e.configurations, e.outputs)),
            Err((blocks.len(), blocks.len() - 1))
        );
    }
    batch
        .frame_poses_and_spatial_jacobians_blocks(tree, blocks, &mut both)
        .unwrap();
    batch
        .parallel()
        .frame_poses_and_spatial_jacobians_blocks(tree, blocks, &mut parallel)
        .unwrap();
    assert!(
        both == parallel,
        "{} poses and J^s blocks over threads",
        level.name()
    );
    both
}

/// Every frame of a tree in blocks, at every level, against the tree's
/// scalar code to 1e-12 (and, for the generated `PandaLinks`, its run-time
/// `PoeTree` to 1e-12, as in `generated_tree_agrees`), the padding lanes
/// too.
fn tree_blocks_agree<R, const N: usize, const F: usize, const J: usize>(
    name: &str,
    tree: &R,
    reference: &screwgen::PoeTree<f64, N, F, J>,
) where
    R: screwgen::LaneTree<N, F> + screwgen::Tree<N, F, Scalar = f64> + Sync,
{
    use screwgen::{JacobianBlock, PoseBlock, BLOCK_LANES};
    let mut rng = Rng::new(0x51_7cc1);
    let pi = std::f64::consts::PI;
    for level in levels() {
        for count in LENGTHS {
            let thetas: Vec<[f64; N]> = (0..count)
                .map(|_| core::array::from_fn(|_| rng.uniform(-pi, pi)))
                .collect();
            let blocks = theta_blocks(&thetas);
            let mut poses = vec![[PoseBlock::default(); F]; blocks.len()];
            let mut jacobians = vec![[JacobianBlock::<N>::ZERO; F]; blocks.len()];
            screwgen::frame_poses_blocks_with(level, tree, &blocks, &mut poses).unwrap();
            screwgen::frame_spatial_jacobians_blocks_with(level, tree, &blocks, &mut jacobians)
                .unwrap();
            let both = poses_and_jacobian_blocks(level, tree, &blocks);
            for c in 0..blocks.len() * BLOCK_LANES {
                let (block, lane) = (c / BLOCK_LANES, c % BLOCK_LANES);
                for k in 0..F {
                    let apart = poses[block][k].pose(lane).to_homogeneous();
                    let errors = [
                        (both[block].0[k].pose(lane).to_homogeneous() - apart).amax(),
                        (both[block].1[k].jacobian(lane) - jacobians[block][k].jacobian(lane))
                            .amax(),
                    ];
                    assert!(
                        errors.iter().all(|&e| e < 1e-12),
                        "{name} poses and J^s blocks at {}, #{c} frame {k}: off by {errors:?}",
                        level.name()
                    );
                }
                let theta = padded(&thetas, c);
                let scalar = screwgen::Tree::frame_poses_and_spatial_jacobians(tree, &theta);
                let independent = screwgen::Tree::frame_kinematics(reference, &theta);
                for k in 0..F {
                    let pose = poses[block][k].pose(lane).to_homogeneous();
                    let jacobian = jacobians[block][k].jacobian(lane);
                    let errors = [
                        (pose - scalar.0[k].to_homogeneous()).amax(),
                        (jacobian - scalar.1[k]).amax(),
                    ];
                    assert!(
                        errors.iter().all(|&e| e < 1e-12),
                        "{name} blocks at {}, #{c} frame {k}: off the scalar code by {errors:?}",
                        level.name()
                    );
                    let errors = [
                        (pose - independent[k].pose.to_homogeneous()).amax(),
                        (jacobian - independent[k].spatial_jacobian).amax(),
                    ];
                    assert!(
                        errors.iter().all(|&e| e < 1e-12),
                        "{name} blocks at {}, #{c} frame {k}: off the PoeTree by {errors:?}",
                        level.name()
                    );
                }
            }
        }
    }
}

#[test]
fn tree_blocks_agree_at_every_level() {
    use screwgen_robots::{PandaLinks, Robotiq2f85};
    tree_blocks_agree(
        "PandaLinks",
        &PandaLinks,
        &PandaLinks.to_poe_tree().unwrap(),
    );
    tree_blocks_agree(
        "Robotiq2f85",
        &Robotiq2f85,
        &Robotiq2f85.to_poe_tree().unwrap(),
    );
    // The run-time tree's own lane code against its scalar evaluator (and
    // itself as the reference).
    let tree: screwgen::PoeTree<f64, 7, 8> =
        crate::lanes::link_frames(&Panda.to_poe_chain().unwrap());
    tree_blocks_agree("Panda PoeTree", &tree, &tree);
}

#[test]
fn mismatched_block_lengths_are_an_error() {
    use screwgen::{JacobianBlock, PoseBlock, ThetaBlock};
    for level in levels() {
        let thetas = [ThetaBlock::<6>::ZERO; 3];
        let mut poses = [PoseBlock::default(); 2];
        let error =
            screwgen::forward_kinematics_blocks_with(level, &Ur5, &thetas, &mut poses).unwrap_err();
        assert_eq!((error.configurations, error.outputs), (3, 2));
        let mut jacobians = [JacobianBlock::<6>::ZERO; 4];
        let error = screwgen::spatial_jacobian_blocks_with(level, &Ur5, &thetas, &mut jacobians)
            .unwrap_err();
        assert_eq!((error.configurations, error.outputs), (3, 4));
    }
}

/// The block batches over threads give the serial blocks' bits.
#[test]
fn parallel_blocks_match_the_serial_blocks() {
    use screwgen::{JacobianBlock, PoseBlock};
    let evaluator = Ur5.to_poe_chain().unwrap();
    let thetas = configurations(&evaluator, 5000);
    let blocks = theta_blocks(&thetas);
    let mut serial = vec![PoseBlock::default(); blocks.len()];
    let mut parallel = serial.clone();
    screwgen::forward_kinematics_blocks(&Ur5, &blocks, &mut serial).unwrap();
    screwgen::forward_kinematics_blocks_par(&Ur5, &blocks, &mut parallel).unwrap();
    assert_eq!(serial, parallel);
    let mut serial = vec![JacobianBlock::<6>::ZERO; blocks.len()];
    let mut parallel = serial.clone();
    screwgen::spatial_jacobian_blocks(&Ur5, &blocks, &mut serial).unwrap();
    screwgen::spatial_jacobian_blocks_par(&Ur5, &blocks, &mut parallel).unwrap();
    assert_eq!(serial, parallel);
    let tree = screwgen_robots::PandaLinks;
    let thetas: Vec<[f64; 7]> = configurations(&Panda.to_poe_chain().unwrap(), 3001);
    let blocks = theta_blocks(&thetas);
    let mut serial = vec![[PoseBlock::default(); 8]; blocks.len()];
    let mut parallel = serial.clone();
    screwgen::frame_poses_blocks(&tree, &blocks, &mut serial).unwrap();
    screwgen::frame_poses_blocks_par(&tree, &blocks, &mut parallel).unwrap();
    assert_eq!(serial, parallel);
    let mut serial = vec![[JacobianBlock::<7>::ZERO; 8]; blocks.len()];
    let mut parallel = serial.clone();
    screwgen::frame_spatial_jacobians_blocks(&tree, &blocks, &mut serial).unwrap();
    screwgen::frame_spatial_jacobians_blocks_par(&tree, &blocks, &mut parallel).unwrap();
    assert_eq!(serial, parallel);
}

/// `screwgen::batch::Batch`'s J^b, the one operation with no free function,
/// at every level, in both layouts and over threads, against the evaluator
/// (to 1e-12) and the serial blocks (bit for bit).
#[test]
fn the_batch_builder_gives_body_jacobians_at_every_level() {
    use screwgen::batch::{Batch, JacobianBlock};
    let evaluator = Ur5.to_poe_chain().unwrap();
    for level in levels() {
        for count in LENGTHS.into_iter().chain([1100]) {
            let thetas = configurations(&evaluator, count);
            let mut body = vec![SMatrix::<f64, 6, 6>::zeros(); count];
            let mut parallel = body.clone();
            let batch = Batch::new().level(level);
            batch.body_jacobian(&Ur5, &thetas, &mut body).unwrap();
            batch
                .parallel()
                .body_jacobian(&Ur5, &thetas, &mut parallel)
                .unwrap();
            assert_eq!(body, parallel, "{} ({count})", level.name());
            for (k, theta) in thetas.iter().enumerate() {
                let error = (body[k] - evaluator.body_jacobian(theta)).amax();
                assert!(error < 1e-12, "{} #{k}: J^b off by {error:e}", level.name());
            }
            let blocks = theta_blocks(&thetas);
            let mut body_blocks = vec![JacobianBlock::<6>::ZERO; blocks.len()];
            let mut parallel_blocks = body_blocks.clone();
            batch
                .body_jacobian_blocks(&Ur5, &blocks, &mut body_blocks)
                .unwrap();
            batch
                .parallel()
                .body_jacobian_blocks(&Ur5, &blocks, &mut parallel_blocks)
                .unwrap();
            assert_eq!(body_blocks, parallel_blocks, "{}", level.name());
            for (k, theta) in thetas.iter().enumerate() {
                let error =
                    (body_blocks[k / 8].jacobian(k % 8) - evaluator.body_jacobian(theta)).amax();
                assert!(
                    error < 1e-12,
                    "{} block #{k}: J^b off by {error:e}",
                    level.name()
                );
            }
            assert!(batch
                .body_jacobian(&Ur5, &thetas, &mut vec![SMatrix::zeros(); count + 1])
                .is_err());
        }
    }
}

/// `Batch::kinematics` (g_e, J^s and J^b in one call) at every level, in
/// both layouts and over threads: each configuration against the run-time
/// evaluator's scalar `kinematics` (to 1e-12), J^s against Ad_{g_e} J^b of
/// the batch's own outputs, and bit for bit the batch's one-operation
/// methods and the serial run.
#[test]
fn the_kinematics_batch_agrees_with_one_configuration_at_a_time() {
    use screwgen::batch::{Batch, JacobianBlock, PoseAndJacobiansBlock, PoseBlock};
    use screwgen::PoseAndJacobians;
    /// Each against the evaluator's one-configuration `kinematics`, and J^s
    /// against Ad_{g_e} J^b, to 1e-12.
    fn assert_near<const N: usize>(
        got: &PoseAndJacobians<f64, N>,
        expected: &PoseAndJacobians<f64, N>,
        at: &str,
    ) {
        let errors = [
            (got.pose.to_homogeneous() - expected.pose.to_homogeneous()).amax(),
            (got.spatial_jacobian - expected.spatial_jacobian).amax(),
            (got.body_jacobian - expected.body_jacobian).amax(),
            (got.spatial_jacobian - got.pose.adjoint() * got.body_jacobian).amax(),
        ];
        assert!(
            errors.iter().all(|&e| e < 1e-12),
            "{at}: g_e, J^s, J^b, J^s − Ad J^b off by {errors:?}"
        );
    }
    fn check<const N: usize>(
        name: &str,
        chain: &(impl LaneChain<N> + Sync),
        evaluator: PoeChain<f64, N>,
    ) {
        for level in levels() {
            let batch = Batch::new().level(level);
            for count in LENGTHS.into_iter().chain([1100]) {
                let at =
                    |k: usize| format!("{name} at {} ({count} configurations, #{k})", level.name());
                let thetas = configurations(&evaluator, count);
                // One configuration a time.
                let mut all = vec![PoseAndJacobians::default(); count];
                batch.kinematics(chain, &thetas, &mut all).unwrap();
                let mut parallel = vec![PoseAndJacobians::default(); count];
                batch
                    .parallel()
                    .kinematics(chain, &thetas, &mut parallel)
                    .unwrap();
                assert_eq!(all, parallel, "{}", at(0));
                let mut poses = vec![Se3::identity(); count];
                let mut spatial = vec![SMatrix::<f64, 6, N>::zeros(); count];
                let mut body = spatial.clone();
                batch
                    .forward_kinematics(chain, &thetas, &mut poses)
                    .unwrap();
                batch
                    .spatial_jacobian(chain, &thetas, &mut spatial)
                    .unwrap();
                batch.body_jacobian(chain, &thetas, &mut body).unwrap();
                for (k, got) in all.iter().enumerate() {
                    let one_at_a_time = (poses[k], spatial[k], body[k]);
                    assert_eq!(
                        (got.pose, got.spatial_jacobian, got.body_jacobian),
                        one_at_a_time,
                        "{}",
                        at(k)
                    );
                    assert_near(got, &evaluator.kinematics(&thetas[k]), &at(k));
                }
                // Blocks of eight.
                let blocks = theta_blocks(&thetas);
                let mut all_blocks = vec![PoseAndJacobiansBlock::<N>::default(); blocks.len()];
                batch
                    .kinematics_blocks(chain, &blocks, &mut all_blocks)
                    .unwrap();
                let mut parallel_blocks = all_blocks.clone();
                batch
                    .parallel()
                    .kinematics_blocks(chain, &blocks, &mut parallel_blocks)
                    .unwrap();
                assert_eq!(all_blocks, parallel_blocks, "{} in blocks", at(0));
                let mut pose_blocks = vec![PoseBlock::default(); blocks.len()];
                let mut spatial_blocks = vec![JacobianBlock::<N>::ZERO; blocks.len()];
                let mut body_blocks = spatial_blocks.clone();
                batch
                    .forward_kinematics_blocks(chain, &blocks, &mut pose_blocks)
                    .unwrap();
                batch
                    .spatial_jacobian_blocks(chain, &blocks, &mut spatial_blocks)
                    .unwrap();
                batch
                    .body_jacobian_blocks(chain, &blocks, &mut body_blocks)
                    .unwrap();
                for (b, got) in all_blocks.iter().enumerate() {
                    let one_at_a_time = (pose_blocks[b], spatial_blocks[b], body_blocks[b]);
                    assert_eq!(
                        (got.pose, got.spatial_jacobian, got.body_jacobian),
                        one_at_a_time,
                        "{} block {b}",
                        at(0)
                    );
                }
                for (k, theta) in thetas.iter().enumerate() {
                    let got = all_blocks[k / 8].pose_and_jacobians(k % 8);
                    assert_near(
                        &got,
                        &evaluator.kinematics(theta),
                        &format!("{} in blocks", at(k)),
                    );
                }
            }
            assert!(batch
                .kinematics(chain, &[[0.0; N]; 3], &mut [PoseAndJacobians::default(); 2])
                .is_err());
            assert!(batch
                .kinematics_blocks(chain, &[], &mut [PoseAndJacobiansBlock::default()])
                .is_err());
        }
    }
    check("UR5", &Ur5, Ur5.to_poe_chain().unwrap());
    check("Panda", &Panda, Panda.to_poe_chain().unwrap());
    check("Cobra", &CobraS600, CobraS600.to_poe_chain().unwrap());
}

/// A chain read from a URDF at run time (`DynChain::from_urdf_file`, turned
/// into a `PoeChain` of its joint count) batched at every level: g_e, J^s
/// and J^b of every configuration against the `DynChain`'s own scalar loops
/// to 1e-12, for every remainder of the batch length, in both layouts.
#[test]
fn a_chain_read_at_run_time_batches_at_every_level() {
    fn check<const N: usize>(file: &str, base: &str, tip: &str) {
        let path = format!("{}/urdf/{file}", env!("CARGO_MANIFEST_DIR"));
        let dynamic = screwgen::DynChain::from_urdf_file(&path, base, tip).expect("a catalog URDF");
        let chain = PoeChain::<f64, N>::try_from(&dynamic).expect("N joints");
        assert!(PoeChain::<f64, 3>::try_from(&dynamic).is_err());
        for level in levels() {
            let batch = screwgen::batch::Batch::new().level(level);
            for count in LENGTHS {
                let thetas = configurations(&chain, count);
                let mut poses = vec![Se3::identity(); count];
                let mut spatial = vec![SMatrix::<f64, 6, N>::zeros(); count];
                let mut body = vec![SMatrix::<f64, 6, N>::zeros(); count];
                batch
                    .forward_kinematics(&chain, &thetas, &mut poses)
                    .unwrap();
                batch
                    .spatial_jacobian(&chain, &thetas, &mut spatial)
                    .unwrap();
                batch.body_jacobian(&chain, &thetas, &mut body).unwrap();
                let blocks: Vec<screwgen::ThetaBlock<N>> = thetas
                    .chunks(8)
                    .map(screwgen::ThetaBlock::from_configurations)
                    .collect();
                let mut pose_blocks = vec![screwgen::PoseBlock::default(); blocks.len()];
                let mut body_blocks = vec![screwgen::JacobianBlock::<N>::ZERO; blocks.len()];
                batch
                    .forward_kinematics_blocks(&chain, &blocks, &mut pose_blocks)
                    .unwrap();
                batch
                    .body_jacobian_blocks(&chain, &blocks, &mut body_blocks)
                    .unwrap();
                for (k, theta) in thetas.iter().enumerate() {
                    let pose = dynamic.forward_kinematics(theta);
                    let js = dynamic.spatial_jacobian(theta);
                    let jb = dynamic.body_jacobian(theta);
                    let errors = [
                        (poses[k].to_homogeneous() - pose.to_homogeneous()).amax(),
                        (SMatrix::<f64, 6, N>::from_column_slice(js.as_slice()) - spatial[k])
                            .amax(),
                        (SMatrix::<f64, 6, N>::from_column_slice(jb.as_slice()) - body[k]).amax(),
                        (pose_blocks[k / 8].pose(k % 8).to_homogeneous() - pose.to_homogeneous())
                            .amax(),
                        (SMatrix::<f64, 6, N>::from_column_slice(jb.as_slice())
                            - body_blocks[k / 8].jacobian(k % 8))
                        .amax(),
                    ];
                    assert!(
                        errors.iter().all(|&e| e < 1e-12),
                        "{file} at {} ({count} configurations, #{k}): {errors:?}",
                        level.name()
                    );
                }
            }
        }
    }
    check::<7>("panda.urdf", "panda_link0", "panda_link8");
    check::<6>("ur5.urdf", "base_link", "tool0");
    check::<7>("iiwa14.urdf", "iiwa_link_0", "iiwa_link_ee");
}
