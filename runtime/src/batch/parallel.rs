//! The batch API over threads: blocks of configurations spread over rayon's
//! pool, each block evaluated in SIMD lanes by the serial batch kernels.

use nalgebra::SMatrix;
use rayon::prelude::*;

use crate::batch::blocks::{
    dispatch_blocks, BlockJob, JacobianBlock, PoseBlock, ThetaBlock, BLOCK_LANES,
};
use crate::batch::configurations::{dispatch, Job};
use crate::chain::error::BatchLengthError;
use crate::chain::lanes::lane_chain::LaneChain;
use crate::chain::lanes::lane_tree::LaneTree;
use crate::geometry::se3::Se3;
use crate::scalar::simd_level::SimdLevel;

/// Configurations per task: a multiple of every lane width, large enough that
/// a task (tens of microseconds) outweighs rayon's scheduling.
const BLOCK: usize = 512;

/// `job` over blocks of `BLOCK` configurations on rayon's pool, in lanes of
/// `level`.
pub(crate) fn dispatch_parallel<J, const N: usize>(
    level: SimdLevel,
    job: &J,
    thetas: &[[f64; N]],
    outputs: &mut [J::Output],
) -> Result<(), BatchLengthError>
where
    J: Job<N> + Sync,
    J::Output: Send,
{
    crate::batch::configurations::check(thetas.len(), outputs.len())?;
    thetas
        .par_chunks(BLOCK)
        .zip(outputs.par_chunks_mut(BLOCK))
        .try_for_each(|(thetas, outputs)| dispatch(level, job, thetas, outputs))
}

/// [`forward_kinematics_batch`](crate::forward_kinematics_batch) over rayon's
/// threads, blocks of 512 configurations a task: for batches of many
/// thousands.
///
/// # Errors
/// When `thetas` and `poses` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{forward_kinematics_batch_par, Chain, Kinematics, Se3};
///
/// #[derive(Kinematics)]
/// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), g0(translation = [1, 0, 0]))]
/// struct Link;
///
/// let thetas: Vec<[f64; 1]> = (0..5000).map(|i| [1e-3 * i as f64]).collect();
/// let mut poses = vec![Se3::identity(); 5000];
/// forward_kinematics_batch_par(&Link, &thetas, &mut poses)?;
/// let expected = Link.forward_kinematics(&thetas[4321]);
/// assert!((poses[4321].translation - expected.translation).norm() < 1e-15);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn forward_kinematics_batch_par<C: LaneChain<N> + Sync + ?Sized, const N: usize>(
    chain: &C,
    thetas: &[[f64; N]],
    poses: &mut [Se3<f64>],
) -> Result<(), BatchLengthError> {
    crate::batch::Batch::new()
        .parallel()
        .forward_kinematics(chain, thetas, poses)
}

/// [`spatial_jacobian_batch`](crate::spatial_jacobian_batch) over rayon's
/// threads, blocks of 512 configurations a task.
///
/// # Errors
/// When `thetas` and `jacobians` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{spatial_jacobian_batch_par, Chain, Kinematics};
/// use screwgen::nalgebra::SMatrix;
///
/// #[derive(Kinematics)]
/// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), revolute(omega = [0, 0, 1], q = [1, 0, 0]))]
/// struct Planar;
///
/// let thetas: Vec<[f64; 2]> = (0..3000).map(|i| [1e-3 * i as f64, 0.2]).collect();
/// let mut jacobians = vec![SMatrix::<f64, 6, 2>::zeros(); 3000];
/// spatial_jacobian_batch_par(&Planar, &thetas, &mut jacobians)?;
/// assert!((jacobians[2999] - Planar.spatial_jacobian(&thetas[2999])).amax() < 1e-15);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn spatial_jacobian_batch_par<C: LaneChain<N> + Sync + ?Sized, const N: usize>(
    chain: &C,
    thetas: &[[f64; N]],
    jacobians: &mut [SMatrix<f64, 6, N>],
) -> Result<(), BatchLengthError> {
    crate::batch::Batch::new()
        .parallel()
        .spatial_jacobian(chain, thetas, jacobians)
}

/// [`frame_poses_batch`](crate::frame_poses_batch) over rayon's threads,
/// blocks of 512 configurations a task.
///
/// # Errors
/// When `thetas` and `poses` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{frame_poses_batch_par, Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::Vector3;
///
/// let slide = PoeTree::<f64, 1, 1>::new(
///     [TreeJoint::new(Joint::prismatic(Vector3::x()), None)],
///     [TreeFrame::new(Some(0), Se3::identity())],
/// )?;
/// let thetas: Vec<[f64; 1]> = (0..2000).map(|i| [1e-3 * i as f64]).collect();
/// let mut poses = vec![[Se3::identity(); 1]; 2000];
/// frame_poses_batch_par(&slide, &thetas, &mut poses)?;
/// assert!((poses[1500][0].translation.x - 1.5).abs() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_poses_batch_par<R, const N: usize, const F: usize>(
    tree: &R,
    thetas: &[[f64; N]],
    poses: &mut [[Se3<f64>; F]],
) -> Result<(), BatchLengthError>
where
    R: LaneTree<N, F> + Sync + ?Sized,
{
    crate::batch::Batch::new()
        .parallel()
        .frame_poses(tree, thetas, poses)
}

/// [`frame_spatial_jacobians_batch`](crate::frame_spatial_jacobians_batch)
/// over rayon's threads, blocks of 512 configurations a task.
///
/// # Errors
/// When `thetas` and `jacobians` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{frame_spatial_jacobians_batch_par, Joint, PoeTree, Se3, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::{SMatrix, Vector3};
///
/// let slide = PoeTree::<f64, 1, 1>::new(
///     [TreeJoint::new(Joint::prismatic(Vector3::x()), None)],
///     [TreeFrame::new(Some(0), Se3::identity())],
/// )?;
/// let thetas: Vec<[f64; 1]> = (0..2000).map(|i| [1e-3 * i as f64]).collect();
/// let mut jacobians = vec![[SMatrix::<f64, 6, 1>::zeros(); 1]; 2000];
/// frame_spatial_jacobians_batch_par(&slide, &thetas, &mut jacobians)?;
/// assert_eq!(jacobians[1999][0].as_slice(), &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_spatial_jacobians_batch_par<R, const N: usize, const F: usize>(
    tree: &R,
    thetas: &[[f64; N]],
    jacobians: &mut [[SMatrix<f64, 6, N>; F]],
) -> Result<(), BatchLengthError>
where
    R: LaneTree<N, F> + Sync + ?Sized,
{
    crate::batch::Batch::new()
        .parallel()
        .frame_spatial_jacobians(tree, thetas, jacobians)
}

/// `job` over tasks of `BLOCK / BLOCK_LANES` blocks on rayon's pool, in
/// lanes of `level`.
pub(crate) fn dispatch_blocks_parallel<J, const N: usize>(
    level: SimdLevel,
    job: &J,
    thetas: &[ThetaBlock<N>],
    outputs: &mut [J::Output],
) -> Result<(), BatchLengthError>
where
    J: BlockJob<N> + Sync,
    J::Output: Send,
{
    crate::batch::configurations::check(thetas.len(), outputs.len())?;
    thetas
        .par_chunks(BLOCK / BLOCK_LANES)
        .zip(outputs.par_chunks_mut(BLOCK / BLOCK_LANES))
        .try_for_each(|(thetas, outputs)| dispatch_blocks(level, job, thetas, outputs))
}

/// [`forward_kinematics_blocks`](crate::forward_kinematics_blocks) over
/// rayon's threads, 64 blocks (512 configurations) a task.
///
/// # Errors
/// When `thetas` and `poses` differ in length (counted in blocks).
///
/// # Example
///
/// ```
/// use screwgen::{forward_kinematics_blocks_par, Chain, Kinematics, PoseBlock, ThetaBlock};
///
/// #[derive(Kinematics)]
/// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), g0(translation = [1, 0, 0]))]
/// struct Link;
///
/// let configurations: Vec<[f64; 1]> = (0..5000).map(|i| [1e-3 * i as f64]).collect();
/// let thetas: Vec<ThetaBlock<1>> =
///     configurations.chunks(8).map(ThetaBlock::from_configurations).collect();
/// let mut poses = vec![PoseBlock::default(); thetas.len()];
/// forward_kinematics_blocks_par(&Link, &thetas, &mut poses)?;
/// let expected = Link.forward_kinematics(&configurations[4321]);
/// assert!((poses[4321 / 8].pose(4321 % 8).translation - expected.translation).norm() < 1e-15);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn forward_kinematics_blocks_par<C: LaneChain<N> + Sync + ?Sized, const N: usize>(
    chain: &C,
    thetas: &[ThetaBlock<N>],
    poses: &mut [PoseBlock],
) -> Result<(), BatchLengthError> {
    crate::batch::Batch::new()
        .parallel()
        .forward_kinematics_blocks(chain, thetas, poses)
}

/// [`spatial_jacobian_blocks`](crate::spatial_jacobian_blocks) over rayon's
/// threads, 64 blocks (512 configurations) a task.
///
/// # Errors
/// When `thetas` and `jacobians` differ in length (counted in blocks).
///
/// # Example
///
/// ```
/// use screwgen::{spatial_jacobian_blocks_par, JacobianBlock, Kinematics, ThetaBlock};
///
/// #[derive(Kinematics)]
/// #[chain(prismatic(v = [0, 1, 0]))]
/// struct Slide;
///
/// let thetas = vec![ThetaBlock::ZERO; 100];
/// let mut jacobians = vec![JacobianBlock::ZERO; 100];
/// spatial_jacobian_blocks_par(&Slide, &thetas, &mut jacobians)?;
/// assert_eq!(jacobians[99].columns[0][1], [1.0; 8]);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn spatial_jacobian_blocks_par<C: LaneChain<N> + Sync + ?Sized, const N: usize>(
    chain: &C,
    thetas: &[ThetaBlock<N>],
    jacobians: &mut [JacobianBlock<N>],
) -> Result<(), BatchLengthError> {
    crate::batch::Batch::new()
        .parallel()
        .spatial_jacobian_blocks(chain, thetas, jacobians)
}

/// [`frame_poses_blocks`](crate::frame_poses_blocks) over rayon's threads,
/// 64 blocks (512 configurations) a task.
///
/// # Errors
/// When `thetas` and `poses` differ in length (counted in blocks).
///
/// # Example
///
/// ```
/// use screwgen::{frame_poses_blocks_par, Joint, PoeTree, PoseBlock, Se3, ThetaBlock, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::Vector3;
///
/// let slide = PoeTree::<f64, 1, 1>::new(
///     [TreeJoint::new(Joint::prismatic(Vector3::x()), None)],
///     [TreeFrame::new(Some(0), Se3::identity())],
/// )?;
/// let thetas = vec![ThetaBlock { joints: [[1.5; 8]] }; 300];
/// let mut poses = vec![[PoseBlock::default()]; 300];
/// frame_poses_blocks_par(&slide, &thetas, &mut poses)?;
/// assert!((poses[299][0].translation[0][7] - 1.5).abs() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_poses_blocks_par<R, const N: usize, const F: usize>(
    tree: &R,
    thetas: &[ThetaBlock<N>],
    poses: &mut [[PoseBlock; F]],
) -> Result<(), BatchLengthError>
where
    R: LaneTree<N, F> + Sync + ?Sized,
{
    crate::batch::Batch::new()
        .parallel()
        .frame_poses_blocks(tree, thetas, poses)
}

/// [`frame_spatial_jacobians_blocks`](crate::frame_spatial_jacobians_blocks)
/// over rayon's threads, 64 blocks (512 configurations) a task.
///
/// # Errors
/// When `thetas` and `jacobians` differ in length (counted in blocks).
///
/// # Example
///
/// ```
/// use screwgen::{frame_spatial_jacobians_blocks_par, JacobianBlock, Joint, PoeTree, Se3, ThetaBlock, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::Vector3;
///
/// let slide = PoeTree::<f64, 1, 1>::new(
///     [TreeJoint::new(Joint::prismatic(Vector3::x()), None)],
///     [TreeFrame::new(Some(0), Se3::identity())],
/// )?;
/// let mut jacobians = vec![[JacobianBlock::ZERO]; 3];
/// let error = frame_spatial_jacobians_blocks_par(&slide, &[ThetaBlock::ZERO; 2], &mut jacobians)
///     .unwrap_err();
/// assert_eq!((error.configurations, error.outputs), (2, 3));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_spatial_jacobians_blocks_par<R, const N: usize, const F: usize>(
    tree: &R,
    thetas: &[ThetaBlock<N>],
    jacobians: &mut [[JacobianBlock<N>; F]],
) -> Result<(), BatchLengthError>
where
    R: LaneTree<N, F> + Sync + ?Sized,
{
    crate::batch::Batch::new()
        .parallel()
        .frame_spatial_jacobians_blocks(tree, thetas, jacobians)
}
