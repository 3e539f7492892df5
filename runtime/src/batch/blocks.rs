//! The batch API in structure-of-arrays blocks: eight configurations per
//! block, every number stored as the lanes compute it, with no transpose in
//! or out of the lanes.
//!
//! The slices-of-`Se3` batch functions ([`forward_kinematics_batch`](crate::forward_kinematics_batch)
//! and the others) give one pose or matrix per configuration, so each chunk
//! of lanes is transposed out of the registers and stored number by number:
//! their kernels are bound by loads, stores and shuffles, not arithmetic.
//! Here θ comes in as [`ThetaBlock`]s (joint-major: `joints[j][k]` is θ_j of
//! the block's configuration k) and the results go out as [`PoseBlock`]s and
//! [`JacobianBlock`]s of the same shape, so that a kernel loads each joint's
//! lanes with one vector load and stores each output entry with one vector
//! store. The block width is [`BLOCK_LANES`] (8, AVX-512's `f64` width) at
//! every level, so the layout does not depend on the CPU: the AVX2 and
//! portable kernels compute a block as two chunks of four lanes. A batch
//! whose length is not a multiple of eight pads its last block (the padding
//! lanes are computed too, from whatever θ they hold, and can be ignored).
//!
//! This is the layout of VAMP's vectorised forward kinematics (Thomason,
//! Kingston, Kavraki 2024), where the sampler produces configurations in
//! lanes and the collision checker consumes the link poses in lanes.

use nalgebra::{Matrix3, SMatrix, Vector3};

use crate::batch::configurations::{check, run_at_level, BatchLanes, InLanes};
use crate::chain::error::BatchLengthError;
use crate::chain::lanes::lane_chain::{LaneChain, LanePose};
use crate::chain::lanes::lane_tree::{FramePoses, JacobianColumns, LaneTree};
use crate::chain::serial::chain_trait::PoseAndJacobians;
use crate::geometry::se3::Se3;
#[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
use crate::scalar::simd_level::SimdLevel;

/// Configurations per block of the block batch API: 8, the widest lane
/// width (AVX-512F's `f64` lanes), so that one layout serves every level.
pub const BLOCK_LANES: usize = 8;

/// θ of [`BLOCK_LANES`] configurations, joint-major: `joints[j][k]` is θ_j
/// of configuration k of the block.
///
/// # Example
///
/// ```
/// use screwgen::ThetaBlock;
///
/// let configurations = [[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]];
/// let block = ThetaBlock::from_configurations(&configurations);
/// assert_eq!(block.joints[1][2], 0.6);
/// assert_eq!(block.configuration(0), [0.1, 0.2]);
/// // Lanes past the configurations given repeat the last one.
/// assert_eq!(block.configuration(7), [0.5, 0.6]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct ThetaBlock<const N: usize> {
    /// θ_j of configuration k at `joints[j][k]`.
    pub joints: [[f64; BLOCK_LANES]; N],
}

impl<const N: usize> ThetaBlock<N> {
    /// Every joint at zero in every lane.
    pub const ZERO: Self = Self {
        joints: [[0.0; BLOCK_LANES]; N],
    };

    /// The first [`BLOCK_LANES`] of `configurations` as a block, lane k
    /// from `configurations[k]`; lanes past the end repeat the last
    /// configuration (all zero if there is none).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::ThetaBlock;
    ///
    /// let block = ThetaBlock::from_configurations(&[[1.0], [2.0]]);
    /// assert_eq!(block.joints[0], [1.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0]);
    /// assert_eq!(ThetaBlock::<3>::from_configurations(&[]), ThetaBlock::ZERO);
    /// ```
    pub fn from_configurations(configurations: &[[f64; N]]) -> Self {
        let mut block = Self::ZERO;
        if let Some(last) = configurations.last() {
            for k in 0..BLOCK_LANES {
                block.set_configuration(k, configurations.get(k).unwrap_or(last));
            }
        }
        block
    }

    /// θ of lane `k`.
    ///
    /// # Panics
    /// When `k >= BLOCK_LANES`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::ThetaBlock;
    ///
    /// let mut block = ThetaBlock::<2>::ZERO;
    /// block.set_configuration(3, &[0.5, -0.5]);
    /// assert_eq!(block.configuration(3), [0.5, -0.5]);
    /// ```
    pub fn configuration(&self, k: usize) -> [f64; N] {
        self.joints.map(|lanes| lanes[k])
    }

    /// Sets lane `k` to `theta`.
    ///
    /// # Panics
    /// When `k >= BLOCK_LANES`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::ThetaBlock;
    ///
    /// let mut block = ThetaBlock::<1>::ZERO;
    /// block.set_configuration(7, &[2.0]);
    /// assert_eq!(block.joints[0][7], 2.0);
    /// ```
    pub fn set_configuration(&mut self, k: usize, theta: &[f64; N]) {
        for (lanes, &value) in self.joints.iter_mut().zip(theta) {
            lanes[k] = value;
        }
    }
}

/// The poses g of [`BLOCK_LANES`] configurations: R's nine entries
/// (column-major, `rotation[i + 3 j]` is R_ij) and p's three, each as the
/// lanes of the block, `rotation[e][k]` for configuration k.
///
/// # Example
///
/// ```
/// use screwgen::PoseBlock;
///
/// let mut block = PoseBlock::default();
/// block.translation[2][5] = 0.25;
/// block.rotation[0][5] = 1.0;
/// let pose = block.pose(5);
/// assert_eq!((pose.translation.z, pose.rotation[(0, 0)]), (0.25, 1.0));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct PoseBlock {
    /// R_ij of configuration k at `rotation[i + 3 j][k]`.
    pub rotation: [[f64; BLOCK_LANES]; 9],
    /// p_i of configuration k at `translation[i][k]`.
    pub translation: [[f64; BLOCK_LANES]; 3],
}

impl PoseBlock {
    /// The pose of lane `k`.
    ///
    /// # Panics
    /// When `k >= BLOCK_LANES`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{PoseBlock, Se3};
    ///
    /// let mut block = PoseBlock::default();
    /// block.set_pose(2, &Se3::identity());
    /// assert_eq!(block.pose(2), Se3::identity());
    /// ```
    pub fn pose(&self, k: usize) -> Se3<f64> {
        let r = |e: usize| self.rotation[e][k];
        let p = |i: usize| self.translation[i][k];
        Se3::from_parts(
            Matrix3::new(r(0), r(3), r(6), r(1), r(4), r(7), r(2), r(5), r(8)),
            Vector3::new(p(0), p(1), p(2)),
        )
    }

    /// Sets lane `k` to `pose`.
    ///
    /// # Panics
    /// When `k >= BLOCK_LANES`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{PoseBlock, Se3};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let mut block = PoseBlock::default();
    /// block.set_pose(1, &Se3::from_parts(Matrix3::identity(), Vector3::new(1.0, 2.0, 3.0)));
    /// assert_eq!(block.translation[1][1], 2.0);
    /// ```
    pub fn set_pose(&mut self, k: usize, pose: &Se3<f64>) {
        for (lanes, &value) in self.rotation.iter_mut().zip(pose.rotation.iter()) {
            lanes[k] = value;
        }
        for (lanes, &value) in self.translation.iter_mut().zip(pose.translation.iter()) {
            lanes[k] = value;
        }
    }
}

/// The 6 x N Jacobians (rows [v; ω]) of [`BLOCK_LANES`] configurations:
/// `columns[j][i][k]` is row i of column j of configuration k.
///
/// # Example
///
/// ```
/// use screwgen::JacobianBlock;
///
/// let mut block = JacobianBlock::<2>::ZERO;
/// block.columns[1][5][3] = 1.0;
/// assert_eq!(block.jacobian(3)[(5, 1)], 1.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct JacobianBlock<const N: usize> {
    /// Entry (i, j) of configuration k at `columns[j][i][k]`.
    pub columns: [[[f64; BLOCK_LANES]; 6]; N],
}

impl<const N: usize> JacobianBlock<N> {
    /// Every entry zero in every lane.
    pub const ZERO: Self = Self {
        columns: [[[0.0; BLOCK_LANES]; 6]; N],
    };

    /// The Jacobian of lane `k`.
    ///
    /// # Panics
    /// When `k >= BLOCK_LANES`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianBlock;
    ///
    /// assert_eq!(JacobianBlock::<3>::ZERO.jacobian(7).amax(), 0.0);
    /// ```
    pub fn jacobian(&self, k: usize) -> SMatrix<f64, 6, N> {
        SMatrix::from_fn(|i, j| self.columns[j][i][k])
    }
}

impl<const N: usize> Default for JacobianBlock<N> {
    fn default() -> Self {
        Self::ZERO
    }
}

/// g_e, J^s and J^b (rows [v; ω]) of [`BLOCK_LANES`] configurations, each
/// in its block layout: what
/// [`Batch::kinematics_blocks`](crate::batch::Batch::kinematics_blocks)
/// writes.
///
/// # Example
///
/// ```
/// use screwgen::batch::PoseAndJacobiansBlock;
/// use screwgen::Se3;
///
/// let mut block = PoseAndJacobiansBlock::<2>::default();
/// block.pose.set_pose(4, &Se3::identity());
/// block.body_jacobian.columns[1][5][4] = 1.0;
/// let all = block.pose_and_jacobians(4);
/// assert_eq!(all.pose, Se3::identity());
/// assert_eq!(all.body_jacobian[(5, 1)], 1.0);
/// assert_eq!(all.spatial_jacobian.amax(), 0.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct PoseAndJacobiansBlock<const N: usize> {
    /// g_e of every configuration of the block.
    pub pose: PoseBlock,
    /// J^s of every configuration of the block.
    pub spatial_jacobian: JacobianBlock<N>,
    /// J^b of every configuration of the block.
    pub body_jacobian: JacobianBlock<N>,
}

impl<const N: usize> PoseAndJacobiansBlock<N> {
    /// The three of lane `k`.
    ///
    /// # Panics
    /// When `k >= BLOCK_LANES`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::batch::PoseAndJacobiansBlock;
    ///
    /// let all = PoseAndJacobiansBlock::<3>::default().pose_and_jacobians(7);
    /// assert_eq!(all.spatial_jacobian.amax(), 0.0);
    /// ```
    pub fn pose_and_jacobians(&self, k: usize) -> PoseAndJacobians<f64, N> {
        PoseAndJacobians {
            pose: self.pose.pose(k),
            spatial_jacobian: self.spatial_jacobian.jacobian(k),
            body_jacobian: self.body_jacobian.jacobian(k),
        }
    }
}

/// `lanes[offset..offset + T::LANES]` into one value.
#[inline(always)]
fn load<T: BatchLanes>(lanes: &[f64; BLOCK_LANES], offset: usize) -> T {
    T::load_lanes(&lanes[offset..offset + T::LANES])
}

/// `value` into `lanes[offset..offset + T::LANES]`.
#[inline(always)]
fn store<T: BatchLanes>(value: T, lanes: &mut [f64; BLOCK_LANES], offset: usize) {
    value.store_lanes(&mut lanes[offset..offset + T::LANES]);
}

/// A pose in lanes into lanes `offset..` of a block.
#[inline(always)]
fn store_pose<T: BatchLanes>(pose: &LanePose<T>, block: &mut PoseBlock, offset: usize) {
    for (lanes, &value) in block.rotation.iter_mut().zip(pose.rotation.as_slice()) {
        store(value, lanes, offset);
    }
    for (lanes, &value) in block
        .translation
        .iter_mut()
        .zip(pose.translation.as_slice())
    {
        store(value, lanes, offset);
    }
}

/// A Jacobian in lanes into lanes `offset..` of a block.
#[inline(always)]
fn store_jacobian<T: BatchLanes, const N: usize>(
    jacobian: &SMatrix<T, 6, N>,
    block: &mut JacobianBlock<N>,
    offset: usize,
) {
    for (j, column) in block.columns.iter_mut().enumerate() {
        for (i, lanes) in column.iter_mut().enumerate() {
            store(jacobian[(i, j)], lanes, offset);
        }
    }
}

/// One block batch function: lanes `offset..offset + T::LANES` of one block
/// of θ into the same lanes of one output block.
pub(crate) trait BlockJob<const N: usize> {
    /// What one block gives.
    type Output;
    /// The chunk of lanes of `theta` at `offset` computed in `T` and stored
    /// into `output`.
    ///
    /// # Safety
    /// As [`BatchLanes::transpose`]: the CPU runs `T`'s instructions.
    unsafe fn run<T: BatchLanes>(
        &self,
        theta: &ThetaBlock<N>,
        offset: usize,
        output: &mut Self::Output,
    );
}

/// θ of the lanes `offset..offset + T::LANES` of a block: one vector load
/// a joint.
#[inline(always)]
fn load_theta<T: BatchLanes, const N: usize>(theta: &ThetaBlock<N>, offset: usize) -> [T; N] {
    crate::chain::lanes::lane_tree::inlined_array(T::zero(), |j| load(&theta.joints[j], offset))
}

/// A block job of a chain: `$body` (`|chain, lanes, out, offset| ..`) gets
/// the chain, the chunk's θ in lanes, the output block and the chunk's
/// first lane.
macro_rules! chain_block_job {
    (
        $(#[$doc:meta])* $name:ident, $output:ty,
        |$chain:ident, $lanes:ident, $out:ident, $offset:ident| $body:expr
    ) => {
        $(#[$doc])*
        pub(crate) struct $name<'a, C: ?Sized>(pub(crate) &'a C);

        impl<C: LaneChain<N> + ?Sized, const N: usize> BlockJob<N> for $name<'_, C> {
            type Output = $output;
            #[inline(always)]
            unsafe fn run<T: BatchLanes>(
                &self,
                theta: &ThetaBlock<N>,
                $offset: usize,
                $out: &mut $output,
            ) {
                let $chain = self.0;
                let $lanes: [T; N] = load_theta(theta, $offset);
                $body
            }
        }
    };
}

chain_block_job!(
    /// g_e of a chain.
    ChainPoseBlocks, PoseBlock, |chain, lanes, out, offset| {
        store_pose(&chain.forward_kinematics_lanes(&lanes), out, offset)
    }
);

chain_block_job!(
    /// J^s of a chain.
    ChainJacobianBlocks, JacobianBlock<N>, |chain, lanes, out, offset| {
        store_jacobian(&chain.spatial_jacobian_lanes(&lanes), out, offset)
    }
);

chain_block_job!(
    /// J^b of a chain.
    ChainBodyJacobianBlocks, JacobianBlock<N>, |chain, lanes, out, offset| {
        store_jacobian(&chain.body_jacobian_lanes(&lanes), out, offset)
    }
);

chain_block_job!(
    /// g_e, J^s and J^b of a chain from one load of θ.
    ChainKinematicsBlocks, PoseAndJacobiansBlock<N>, |chain, lanes, out, offset| {
        store_pose(&chain.forward_kinematics_lanes(&lanes), &mut out.pose, offset);
        store_jacobian(&chain.spatial_jacobian_lanes(&lanes), &mut out.spatial_jacobian, offset);
        store_jacobian(&chain.body_jacobian_lanes(&lanes), &mut out.body_jacobian, offset);
    }
);

/// Every frame's pose of a tree.
pub(crate) struct TreePoseBlocks<'a, R: ?Sized, const F: usize>(pub(crate) &'a R);

impl<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize> BlockJob<N>
    for TreePoseBlocks<'_, R, F>
{
    type Output = [PoseBlock; F];
    #[inline(always)]
    unsafe fn run<T: BatchLanes>(
        &self,
        theta: &ThetaBlock<N>,
        offset: usize,
        out: &mut [PoseBlock; F],
    ) {
        let lanes: [T; N] = load_theta(theta, offset);
        self.0
            .frame_poses_lanes_each(&lanes, PoseBlocksOut(out, offset));
    }
}

/// Every frame's J^s of a tree.
pub(crate) struct TreeJacobianBlocks<'a, R: ?Sized, const F: usize>(pub(crate) &'a R);

impl<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize> BlockJob<N>
    for TreeJacobianBlocks<'_, R, F>
{
    type Output = [JacobianBlock<N>; F];
    #[inline(always)]
    unsafe fn run<T: BatchLanes>(
        &self,
        theta: &ThetaBlock<N>,
        offset: usize,
        out: &mut [JacobianBlock<N>; F],
    ) {
        let lanes: [T; N] = load_theta(theta, offset);
        self.0
            .frame_spatial_jacobian_columns_lanes(&lanes, ColumnBlocks(out, offset));
    }
}

/// Every frame's pose and J^s of a tree, from one body.
pub(crate) struct TreePoseAndJacobianBlocks<'a, R: ?Sized, const F: usize>(pub(crate) &'a R);

impl<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize> BlockJob<N>
    for TreePoseAndJacobianBlocks<'_, R, F>
{
    type Output = ([PoseBlock; F], [JacobianBlock<N>; F]);
    #[inline(always)]
    unsafe fn run<T: BatchLanes>(
        &self,
        theta: &ThetaBlock<N>,
        offset: usize,
        out: &mut Self::Output,
    ) {
        let lanes: [T; N] = crate::chain::lanes::lane_tree::inlined_array(T::zero(), |j| {
            load(&theta.joints[j], offset)
        });
        let (poses, jacobians) = out;
        let mut out = BothBlocks(
            PoseBlocksOut(poses, offset),
            ColumnBlocks(jacobians, offset),
        );
        self.0
            .frame_poses_and_spatial_jacobian_columns_lanes(&lanes, &mut out);
    }
}

/// [`PoseBlocksOut`] and [`ColumnBlocks`] as one writer.
struct BothBlocks<'a, const N: usize, const F: usize>(PoseBlocksOut<'a, F>, ColumnBlocks<'a, N, F>);

impl<T: BatchLanes, const N: usize, const F: usize> FramePoses<T> for BothBlocks<'_, N, F> {
    #[inline(always)]
    fn pose(&mut self, frame: usize, pose: &LanePose<T>) {
        self.0.pose(frame, pose);
    }
}

impl<T: BatchLanes, const N: usize, const F: usize> JacobianColumns<T> for BothBlocks<'_, N, F> {
    #[inline(always)]
    fn column(&mut self, frames: &[usize], coordinate: usize, values: Option<&[T; 6]>) {
        self.1.column(frames, coordinate, values);
    }
}

/// Every frame's pose in lanes into lanes `offset..` of its block, as it is
/// handed over.
struct PoseBlocksOut<'a, const F: usize>(&'a mut [PoseBlock; F], usize);

impl<T: BatchLanes, const F: usize> FramePoses<T> for PoseBlocksOut<'_, F> {
    #[inline(always)]
    fn pose(&mut self, frame: usize, pose: &LanePose<T>) {
        store_pose(pose, &mut self.0[frame], self.1);
    }
}

/// The columns of every frame's J^s in lanes into lanes `offset..` of the
/// frames' blocks: each distinct column stored into every frame it belongs
/// to.
struct ColumnBlocks<'a, const N: usize, const F: usize>(&'a mut [JacobianBlock<N>; F], usize);

impl<T: BatchLanes, const N: usize, const F: usize> JacobianColumns<T> for ColumnBlocks<'_, N, F> {
    #[inline(always)]
    fn column(&mut self, frames: &[usize], coordinate: usize, values: Option<&[T; 6]>) {
        for &frame in frames {
            let column = &mut self.0[frame].columns[coordinate];
            for (row, lanes) in column.iter_mut().enumerate() {
                store(
                    values.map_or(T::zero(), |values| values[row]),
                    lanes,
                    self.1,
                );
            }
        }
    }
}

/// `job` over every block, each as `BLOCK_LANES / T::LANES` chunks of lanes.
///
/// # Safety
/// As [`BatchLanes::transpose`]: the CPU runs `T`'s instructions.
#[inline(always)]
unsafe fn run_blocks_in<T: BatchLanes, J: BlockJob<N> + ?Sized, const N: usize>(
    job: &J,
    thetas: &[ThetaBlock<N>],
    outputs: &mut [J::Output],
) {
    for (theta, output) in thetas.iter().zip(outputs.iter_mut()) {
        let mut offset = 0;
        while offset < BLOCK_LANES {
            // SAFETY: the caller's CPU runs `T`'s instructions.
            unsafe { job.run::<T>(theta, offset, output) };
            offset += T::LANES;
        }
    }
}

/// One output block per block of θ: [`run_blocks_in`] as [`InLanes`].
struct Blocks<'a, J: BlockJob<N> + ?Sized, const N: usize> {
    job: &'a J,
    thetas: &'a [ThetaBlock<N>],
    outputs: &'a mut [J::Output],
}

impl<J: BlockJob<N> + ?Sized, const N: usize> InLanes for Blocks<'_, J, N> {
    #[inline(always)]
    unsafe fn run_in<T: BatchLanes>(self) {
        // SAFETY: the caller's CPU runs `T`'s instructions.
        unsafe { run_blocks_in::<T, J, N>(self.job, self.thetas, self.outputs) }
    }
}

/// `job` over every block with the kernel of `level`, after checking that
/// there is one output block per block of θ.
pub(crate) fn dispatch_blocks<J: BlockJob<N> + ?Sized, const N: usize>(
    level: SimdLevel,
    job: &J,
    thetas: &[ThetaBlock<N>],
    outputs: &mut [J::Output],
) -> Result<(), BatchLengthError> {
    check(thetas.len(), outputs.len())?;
    run_at_level(
        level,
        Blocks {
            job,
            thetas,
            outputs,
        },
    );
    Ok(())
}

/// g_e of every configuration in blocks of eight, lanes in and lanes out:
/// `poses[b]` lane k is g_e(`thetas[b]` lane k). The kernel is that of
/// [`SimdLevel::detect`], as for [`forward_kinematics_batch`](crate::forward_kinematics_batch),
/// without its transposes.
///
/// # Errors
/// When `thetas` and `poses` differ in length (counted in blocks).
///
/// # Example
///
/// ```
/// use screwgen::{forward_kinematics_blocks, Chain, Kinematics, PoseBlock, ThetaBlock};
///
/// #[derive(Kinematics)]
/// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), g0(translation = [1, 0, 0]))]
/// struct Link;
///
/// let configurations: Vec<[f64; 1]> = (0..10).map(|i| [0.1 * i as f64]).collect();
/// // Ten configurations: two blocks, the second padded.
/// let thetas: Vec<ThetaBlock<1>> =
///     configurations.chunks(8).map(ThetaBlock::from_configurations).collect();
/// let mut poses = vec![PoseBlock::default(); thetas.len()];
/// forward_kinematics_blocks(&Link, &thetas, &mut poses)?;
/// let expected = Link.forward_kinematics(&configurations[9]);
/// assert!((poses[1].pose(1).translation - expected.translation).norm() < 1e-15);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn forward_kinematics_blocks<C: LaneChain<N> + ?Sized, const N: usize>(
    chain: &C,
    thetas: &[ThetaBlock<N>],
    poses: &mut [PoseBlock],
) -> Result<(), BatchLengthError> {
    forward_kinematics_blocks_with(SimdLevel::detect(), chain, thetas, poses)
}

/// [`forward_kinematics_blocks`] in lanes of a given level.
///
/// # Errors
/// When `thetas` and `poses` differ in length (counted in blocks).
///
/// # Example
///
/// ```
/// use screwgen::{forward_kinematics_blocks_with, Kinematics, PoseBlock, SimdLevel, ThetaBlock};
///
/// #[derive(Kinematics)]
/// #[chain(prismatic(v = [1, 0, 0]))]
/// struct Slide;
///
/// let thetas = [ThetaBlock { joints: [[0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7]] }];
/// let mut poses = [PoseBlock::default()];
/// forward_kinematics_blocks_with(SimdLevel::PORTABLE, &Slide, &thetas, &mut poses)?;
/// assert_eq!(poses[0].translation[0], thetas[0].joints[0]);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn forward_kinematics_blocks_with<C: LaneChain<N> + ?Sized, const N: usize>(
    level: SimdLevel,
    chain: &C,
    thetas: &[ThetaBlock<N>],
    poses: &mut [PoseBlock],
) -> Result<(), BatchLengthError> {
    crate::batch::Batch::at_level(level).forward_kinematics_blocks(chain, thetas, poses)
}

/// J^s of every configuration in blocks of eight, lanes in and lanes out:
/// `jacobians[b]` lane k is J^s(`thetas[b]` lane k), 6 x N, rows [v; ω].
///
/// # Errors
/// When `thetas` and `jacobians` differ in length (counted in blocks).
///
/// # Example
///
/// ```
/// use screwgen::{spatial_jacobian_blocks, Chain, JacobianBlock, Kinematics, ThetaBlock};
///
/// #[derive(Kinematics)]
/// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), revolute(omega = [0, 0, 1], q = [1, 0, 0]))]
/// struct Planar;
///
/// let configurations = [[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]];
/// let thetas = [ThetaBlock::from_configurations(&configurations)];
/// let mut jacobians = [JacobianBlock::ZERO];
/// spatial_jacobian_blocks(&Planar, &thetas, &mut jacobians)?;
/// let expected = Planar.spatial_jacobian(&configurations[2]);
/// assert!((jacobians[0].jacobian(2) - expected).amax() < 1e-15);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn spatial_jacobian_blocks<C: LaneChain<N> + ?Sized, const N: usize>(
    chain: &C,
    thetas: &[ThetaBlock<N>],
    jacobians: &mut [JacobianBlock<N>],
) -> Result<(), BatchLengthError> {
    spatial_jacobian_blocks_with(SimdLevel::detect(), chain, thetas, jacobians)
}

/// [`spatial_jacobian_blocks`] in lanes of a given level.
///
/// # Errors
/// When `thetas` and `jacobians` differ in length (counted in blocks).
///
/// # Example
///
/// ```
/// use screwgen::{spatial_jacobian_blocks_with, JacobianBlock, Kinematics, SimdLevel, ThetaBlock};
///
/// #[derive(Kinematics)]
/// #[chain(prismatic(v = [1, 0, 0]))]
/// struct Slide;
///
/// let level = SimdLevel::avx2().unwrap_or(SimdLevel::PORTABLE);
/// let mut jacobians = [JacobianBlock::ZERO];
/// spatial_jacobian_blocks_with(level, &Slide, &[ThetaBlock::ZERO], &mut jacobians)?;
/// assert_eq!(jacobians[0].columns[0][0], [1.0; 8]);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn spatial_jacobian_blocks_with<C: LaneChain<N> + ?Sized, const N: usize>(
    level: SimdLevel,
    chain: &C,
    thetas: &[ThetaBlock<N>],
    jacobians: &mut [JacobianBlock<N>],
) -> Result<(), BatchLengthError> {
    crate::batch::Batch::at_level(level).spatial_jacobian_blocks(chain, thetas, jacobians)
}

/// Every frame's pose in blocks of eight configurations, lanes in and lanes
/// out: `poses[b][f]` lane k is g_f(`thetas[b]` lane k). The planning use
/// (every link of many configurations, for collision checks) without the
/// transposes of [`frame_poses_batch`](crate::frame_poses_batch).
///
/// # Errors
/// When `thetas` and `poses` differ in length (counted in blocks).
///
/// # Example
///
/// ```
/// use screwgen::{frame_poses_blocks, Joint, PoeTree, PoseBlock, Se3, ThetaBlock, Tree, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// let at = |x: f64| Se3::from_parts(Matrix3::identity(), Vector3::new(x, 0.0, 0.0));
/// let arm = PoeTree::<f64, 2, 2>::new(
///     [
///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None),
///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::x()), Some(0)),
///     ],
///     [TreeFrame::new(Some(0), at(1.0)), TreeFrame::new(Some(1), at(2.0))],
/// )?;
/// let configurations: Vec<[f64; 2]> = (0..8).map(|i| [0.1 * i as f64, -0.2]).collect();
/// let thetas = [ThetaBlock::from_configurations(&configurations)];
/// let mut poses = [[PoseBlock::default(); 2]];
/// frame_poses_blocks(&arm, &thetas, &mut poses)?;
/// let expected = arm.frame_poses(&configurations[7]);
/// assert!((poses[0][1].pose(7).translation - expected[1].translation).norm() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_poses_blocks<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize>(
    tree: &R,
    thetas: &[ThetaBlock<N>],
    poses: &mut [[PoseBlock; F]],
) -> Result<(), BatchLengthError> {
    frame_poses_blocks_with(SimdLevel::detect(), tree, thetas, poses)
}

/// [`frame_poses_blocks`] in lanes of a given level.
///
/// # Errors
/// When `thetas` and `poses` differ in length (counted in blocks).
///
/// # Example
///
/// ```
/// use screwgen::{frame_poses_blocks_with, Joint, PoeTree, PoseBlock, Se3, SimdLevel, ThetaBlock, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::Vector3;
///
/// let slide = PoeTree::<f64, 1, 1>::new(
///     [TreeJoint::new(Joint::prismatic(Vector3::x()), None)],
///     [TreeFrame::new(Some(0), Se3::identity())],
/// )?;
/// let thetas = [ThetaBlock::from_configurations(&[[0.3]])];
/// let mut poses = [[PoseBlock::default()]];
/// frame_poses_blocks_with(SimdLevel::PORTABLE, &slide, &thetas, &mut poses)?;
/// assert!((poses[0][0].translation[0][0] - 0.3).abs() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_poses_blocks_with<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize>(
    level: SimdLevel,
    tree: &R,
    thetas: &[ThetaBlock<N>],
    poses: &mut [[PoseBlock; F]],
) -> Result<(), BatchLengthError> {
    crate::batch::Batch::at_level(level).frame_poses_blocks(tree, thetas, poses)
}

/// Every frame's J^s in blocks of eight configurations, lanes in and lanes
/// out: `jacobians[b][f]` lane k is J^s_f(`thetas[b]` lane k), 6 x N, rows
/// [v; ω].
///
/// # Errors
/// When `thetas` and `jacobians` differ in length (counted in blocks).
///
/// # Example
///
/// ```
/// use screwgen::{frame_spatial_jacobians_blocks, JacobianBlock, Joint, PoeTree, Se3, ThetaBlock, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::Vector3;
///
/// let slide = PoeTree::<f64, 1, 1>::new(
///     [TreeJoint::new(Joint::prismatic(Vector3::x()), None)],
///     [TreeFrame::new(Some(0), Se3::identity())],
/// )?;
/// let mut jacobians = [[JacobianBlock::ZERO]];
/// frame_spatial_jacobians_blocks(&slide, &[ThetaBlock::ZERO], &mut jacobians)?;
/// assert_eq!(jacobians[0][0].jacobian(4).as_slice(), &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_spatial_jacobians_blocks<
    R: LaneTree<N, F> + ?Sized,
    const N: usize,
    const F: usize,
>(
    tree: &R,
    thetas: &[ThetaBlock<N>],
    jacobians: &mut [[JacobianBlock<N>; F]],
) -> Result<(), BatchLengthError> {
    frame_spatial_jacobians_blocks_with(SimdLevel::detect(), tree, thetas, jacobians)
}

/// [`frame_spatial_jacobians_blocks`] in lanes of a given level.
///
/// # Errors
/// When `thetas` and `jacobians` differ in length (counted in blocks).
///
/// # Example
///
/// ```
/// use screwgen::{frame_spatial_jacobians_blocks_with, JacobianBlock, Joint, PoeTree, Se3, SimdLevel, ThetaBlock, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::Vector3;
///
/// let slide = PoeTree::<f64, 1, 1>::new(
///     [TreeJoint::new(Joint::prismatic(Vector3::x()), None)],
///     [TreeFrame::new(Some(0), Se3::identity())],
/// )?;
/// let mut jacobians = [[JacobianBlock::ZERO]];
/// let error = frame_spatial_jacobians_blocks_with(SimdLevel::PORTABLE, &slide, &[], &mut jacobians)
///     .unwrap_err();
/// assert_eq!((error.configurations, error.outputs), (0, 1));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_spatial_jacobians_blocks_with<
    R: LaneTree<N, F> + ?Sized,
    const N: usize,
    const F: usize,
>(
    level: SimdLevel,
    tree: &R,
    thetas: &[ThetaBlock<N>],
    jacobians: &mut [[JacobianBlock<N>; F]],
) -> Result<(), BatchLengthError> {
    crate::batch::Batch::at_level(level).frame_spatial_jacobians_blocks(tree, thetas, jacobians)
}
