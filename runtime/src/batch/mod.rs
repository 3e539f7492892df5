//! The batch layer: many configurations per call, in SIMD lanes at the
//! best instruction level the CPU has, in one of two layouts and on one
//! thread or over rayon's pool.
//!
//! [`Batch`] is the one way to run them: a builder holding the level
//! ([`Batch::level`], [`SimdLevel::detect`] unless set) and the threads
//! ([`Batch::parallel`], feature `rayon`), with one method per operation
//! (g_e, J^s, J^b of a chain; every frame's pose and J^s of a tree) over
//! either layout: a slice of configurations (array of structures, `thetas:
//! &[[f64; N]]`) or blocks of [`BLOCK_LANES`] configurations with one lane
//! per configuration (structure of arrays, [`ThetaBlock`], the methods'
//! `_blocks` forms). The free functions (`forward_kinematics_batch`,
//! `spatial_jacobian_blocks_par`, ...) are shorthands for it.
//!
//! `configurations` holds the per-configuration kernels and the level
//! dispatch, `blocks` the structure-of-arrays kernels, `parallel` the
//! rayon tasks. Imports from `scalar`, `geometry` and `chain`.

#[cfg(feature = "simd")]
pub(crate) mod blocks;
#[cfg(feature = "simd")]
pub(crate) mod configurations;
#[cfg(feature = "rayon")]
pub(crate) mod parallel;

#[cfg(feature = "simd")]
pub use builder::*;

#[cfg(feature = "simd")]
mod builder {
    use nalgebra::SMatrix;

    use super::blocks::{
        dispatch_blocks, ChainBodyJacobianBlocks, ChainJacobianBlocks, ChainPoseBlocks,
        TreeJacobianBlocks, TreePoseAndJacobianBlocks, TreePoseBlocks,
    };
    pub use super::blocks::{JacobianBlock, PoseBlock, ThetaBlock, BLOCK_LANES};
    use super::configurations::{
        dispatch, ChainBodyJacobians, ChainJacobians, ChainPoses, TreeJacobians, TreePoses,
        TreePosesAndJacobians,
    };
    #[cfg(feature = "rayon")]
    use super::parallel::{dispatch_blocks_parallel, dispatch_parallel};
    pub use crate::chain::error::BatchLengthError;
    use crate::chain::lanes::lane_chain::LaneChain;
    use crate::chain::lanes::lane_tree::LaneTree;
    use crate::geometry::se3::Se3;
    pub use crate::scalar::simd_level::SimdLevel;

    /// How a batch runs: in lanes of which [`SimdLevel`], on the calling
    /// thread ([`Serial`]) or over rayon's pool ([`Parallel`], from
    /// [`Batch::parallel`]). Every result is the same at every level and
    /// on any number of threads, to the last bit of the lane code.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::batch::{Batch, PoseBlock, SimdLevel, ThetaBlock};
    /// use screwgen::nalgebra::SMatrix;
    /// use screwgen::{Chain, Kinematics, Se3};
    ///
    /// #[derive(Kinematics)]
    /// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), revolute(omega = [0, 0, 1], q = [1, 0, 0]))]
    /// struct Planar;
    ///
    /// let thetas: Vec<[f64; 2]> = (0..20).map(|i| [0.1 * i as f64, 0.3]).collect();
    /// let batch = Batch::new().level(SimdLevel::PORTABLE);
    ///
    /// // A slice of configurations in, one output per configuration out.
    /// let mut poses = vec![Se3::identity(); 20];
    /// let mut body = vec![SMatrix::<f64, 6, 2>::zeros(); 20];
    /// batch.forward_kinematics(&Planar, &thetas, &mut poses)?;
    /// batch.body_jacobian(&Planar, &thetas, &mut body)?;
    /// assert!((poses[7].translation - Planar.forward_kinematics(&thetas[7]).translation).norm() < 1e-15);
    /// assert!((body[7] - Planar.body_jacobian(&thetas[7])).amax() < 1e-15);
    ///
    /// // Blocks of eight configurations, lanes in and lanes out.
    /// let blocks: Vec<ThetaBlock<2>> = thetas.chunks(8).map(ThetaBlock::from_configurations).collect();
    /// let mut pose_blocks = vec![PoseBlock::default(); blocks.len()];
    /// batch.forward_kinematics_blocks(&Planar, &blocks, &mut pose_blocks)?;
    /// assert!((pose_blocks[2].pose(3).translation - poses[19].translation).norm() < 1e-15);
    ///
    /// // A length mismatch is an error, nothing is written.
    /// assert!(batch.forward_kinematics(&Planar, &thetas, &mut poses[..3]).is_err());
    /// # Ok::<(), screwgen::BatchLengthError>(())
    /// ```
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct Batch<Threads = Serial> {
        level: SimdLevel,
        threads: Threads,
    }

    /// A batch on the calling thread.
    #[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
    pub struct Serial;

    /// A batch over rayon's pool, blocks of 512 configurations a task
    /// (feature `rayon`): for batches of many thousands.
    #[cfg(feature = "rayon")]
    #[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
    pub struct Parallel;

    impl Default for Batch<Serial> {
        fn default() -> Self {
            Self::new()
        }
    }

    impl Batch<Serial> {
        /// On the calling thread, at [`SimdLevel::detect`].
        ///
        /// ```
        /// use screwgen::batch::{Batch, SimdLevel};
        ///
        /// assert_eq!(Batch::new().simd_level(), SimdLevel::detect());
        /// ```
        pub fn new() -> Self {
            Self {
                level: SimdLevel::detect(),
                threads: Serial,
            }
        }

        /// The same batch over rayon's pool.
        ///
        /// ```
        /// use screwgen::batch::Batch;
        /// use screwgen::{Chain, Kinematics, Se3};
        ///
        /// #[derive(Kinematics)]
        /// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), g0(translation = [1, 0, 0]))]
        /// struct Link;
        ///
        /// let thetas: Vec<[f64; 1]> = (0..3000).map(|i| [1e-3 * i as f64]).collect();
        /// let mut poses = vec![Se3::identity(); 3000];
        /// Batch::new().parallel().forward_kinematics(&Link, &thetas, &mut poses)?;
        /// let expected = Link.forward_kinematics(&thetas[2345]);
        /// assert!((poses[2345].translation - expected.translation).norm() < 1e-15);
        /// # Ok::<(), screwgen::BatchLengthError>(())
        /// ```
        #[cfg(feature = "rayon")]
        pub fn parallel(self) -> Batch<Parallel> {
            Batch {
                level: self.level,
                threads: Parallel,
            }
        }
    }

    impl Batch<Serial> {
        /// On the calling thread at `level` (what the free functions run).
        pub(crate) fn at_level(level: SimdLevel) -> Self {
            Self {
                level,
                threads: Serial,
            }
        }
    }

    impl<Threads> Batch<Threads> {
        /// The same batch in lanes of `level` (a level this CPU runs:
        /// [`SimdLevel::PORTABLE`], or one [`SimdLevel::avx2`] and
        /// [`SimdLevel::avx512`] returned).
        ///
        /// ```
        /// use screwgen::batch::{Batch, SimdLevel};
        ///
        /// let batch = Batch::new().level(SimdLevel::PORTABLE);
        /// assert_eq!(batch.simd_level(), SimdLevel::PORTABLE);
        /// ```
        pub fn level(self, level: SimdLevel) -> Self {
            Self { level, ..self }
        }

        /// The level the batch runs at.
        ///
        /// ```
        /// use screwgen::batch::{Batch, SimdLevel};
        ///
        /// assert_eq!(Batch::default().simd_level(), SimdLevel::detect());
        /// ```
        pub fn simd_level(&self) -> SimdLevel {
            self.level
        }
    }

    /// On the calling thread.
    impl Batch<Serial> {
        /// G_e (the tool pose) of every configuration: `poses[i]` from `thetas[i]`.
        ///
        /// # Errors
        /// When `thetas` and `poses` differ in length.
        pub fn forward_kinematics<C: LaneChain<N> + ?Sized, const N: usize>(
            &self,
            chain: &C,
            thetas: &[[f64; N]],
            poses: &mut [Se3<f64>],
        ) -> Result<(), BatchLengthError> {
            dispatch(self.level, &ChainPoses(chain), thetas, poses)
        }

        /// G_e (the tool pose) in blocks of [`BLOCK_LANES`] configurations, lanes in
        /// and lanes out: `poses[b]` lane k from `thetas[b]` lane k.
        ///
        /// # Errors
        /// When `thetas` and `poses` differ in length (counted in blocks).
        pub fn forward_kinematics_blocks<C: LaneChain<N> + ?Sized, const N: usize>(
            &self,
            chain: &C,
            thetas: &[ThetaBlock<N>],
            poses: &mut [PoseBlock],
        ) -> Result<(), BatchLengthError> {
            dispatch_blocks(self.level, &ChainPoseBlocks(chain), thetas, poses)
        }

        /// J^s (6 × N, rows [v; ω]) of every configuration: `jacobians[i]` from `thetas[i]`.
        ///
        /// # Errors
        /// When `thetas` and `jacobians` differ in length.
        pub fn spatial_jacobian<C: LaneChain<N> + ?Sized, const N: usize>(
            &self,
            chain: &C,
            thetas: &[[f64; N]],
            jacobians: &mut [SMatrix<f64, 6, N>],
        ) -> Result<(), BatchLengthError> {
            dispatch(self.level, &ChainJacobians(chain), thetas, jacobians)
        }

        /// J^s (6 × N, rows [v; ω]) in blocks of [`BLOCK_LANES`] configurations, lanes in
        /// and lanes out: `jacobians[b]` lane k from `thetas[b]` lane k.
        ///
        /// # Errors
        /// When `thetas` and `jacobians` differ in length (counted in blocks).
        pub fn spatial_jacobian_blocks<C: LaneChain<N> + ?Sized, const N: usize>(
            &self,
            chain: &C,
            thetas: &[ThetaBlock<N>],
            jacobians: &mut [JacobianBlock<N>],
        ) -> Result<(), BatchLengthError> {
            dispatch_blocks(self.level, &ChainJacobianBlocks(chain), thetas, jacobians)
        }

        /// J^b (6 × N, rows [v; ω]) of every configuration: `jacobians[i]` from `thetas[i]`.
        ///
        /// # Errors
        /// When `thetas` and `jacobians` differ in length.
        pub fn body_jacobian<C: LaneChain<N> + ?Sized, const N: usize>(
            &self,
            chain: &C,
            thetas: &[[f64; N]],
            jacobians: &mut [SMatrix<f64, 6, N>],
        ) -> Result<(), BatchLengthError> {
            dispatch(self.level, &ChainBodyJacobians(chain), thetas, jacobians)
        }

        /// J^b (6 × N, rows [v; ω]) in blocks of [`BLOCK_LANES`] configurations, lanes in
        /// and lanes out: `jacobians[b]` lane k from `thetas[b]` lane k.
        ///
        /// # Errors
        /// When `thetas` and `jacobians` differ in length (counted in blocks).
        pub fn body_jacobian_blocks<C: LaneChain<N> + ?Sized, const N: usize>(
            &self,
            chain: &C,
            thetas: &[ThetaBlock<N>],
            jacobians: &mut [JacobianBlock<N>],
        ) -> Result<(), BatchLengthError> {
            dispatch_blocks(
                self.level,
                &ChainBodyJacobianBlocks(chain),
                thetas,
                jacobians,
            )
        }

        /// Every frame's pose of every configuration: `poses[i]` from `thetas[i]`.
        ///
        /// # Errors
        /// When `thetas` and `poses` differ in length.
        pub fn frame_poses<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize>(
            &self,
            tree: &R,
            thetas: &[[f64; N]],
            poses: &mut [[Se3<f64>; F]],
        ) -> Result<(), BatchLengthError> {
            dispatch(self.level, &TreePoses(tree), thetas, poses)
        }

        /// Every frame's pose in blocks of [`BLOCK_LANES`] configurations, lanes in
        /// and lanes out: `poses[b]` lane k from `thetas[b]` lane k.
        ///
        /// # Errors
        /// When `thetas` and `poses` differ in length (counted in blocks).
        pub fn frame_poses_blocks<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize>(
            &self,
            tree: &R,
            thetas: &[ThetaBlock<N>],
            poses: &mut [[PoseBlock; F]],
        ) -> Result<(), BatchLengthError> {
            dispatch_blocks(self.level, &TreePoseBlocks(tree), thetas, poses)
        }

        /// Every frame's J^s (6 × N each) of every configuration: `jacobians[i]` from `thetas[i]`.
        ///
        /// # Errors
        /// When `thetas` and `jacobians` differ in length.
        pub fn frame_spatial_jacobians<
            R: LaneTree<N, F> + ?Sized,
            const N: usize,
            const F: usize,
        >(
            &self,
            tree: &R,
            thetas: &[[f64; N]],
            jacobians: &mut [[SMatrix<f64, 6, N>; F]],
        ) -> Result<(), BatchLengthError> {
            dispatch(self.level, &TreeJacobians(tree), thetas, jacobians)
        }

        /// Every frame's J^s (6 × N each) in blocks of [`BLOCK_LANES`] configurations, lanes in
        /// and lanes out: `jacobians[b]` lane k from `thetas[b]` lane k.
        ///
        /// # Errors
        /// When `thetas` and `jacobians` differ in length (counted in blocks).
        pub fn frame_spatial_jacobians_blocks<
            R: LaneTree<N, F> + ?Sized,
            const N: usize,
            const F: usize,
        >(
            &self,
            tree: &R,
            thetas: &[ThetaBlock<N>],
            jacobians: &mut [[JacobianBlock<N>; F]],
        ) -> Result<(), BatchLengthError> {
            dispatch_blocks(self.level, &TreeJacobianBlocks(tree), thetas, jacobians)
        }

        /// Every frame's pose and J^s (6 × N each) of every configuration from one body,
        /// as `Tree::frame_poses_and_spatial_jacobians` gives them: `outputs[i]` from
        /// `thetas[i]`. Cheaper than [`frame_poses`](Self::frame_poses) and
        /// [`frame_spatial_jacobians`](Self::frame_spatial_jacobians) apart: the products both
        /// need are computed once.
        ///
        /// # Errors
        /// When `thetas` and `outputs` differ in length.
        #[allow(clippy::type_complexity)]
        pub fn frame_poses_and_spatial_jacobians<
            R: LaneTree<N, F> + ?Sized,
            const N: usize,
            const F: usize,
        >(
            &self,
            tree: &R,
            thetas: &[[f64; N]],
            outputs: &mut [([Se3<f64>; F], [SMatrix<f64, 6, N>; F])],
        ) -> Result<(), BatchLengthError> {
            dispatch(self.level, &TreePosesAndJacobians(tree), thetas, outputs)
        }

        /// Every frame's pose and J^s in blocks of [`BLOCK_LANES`] configurations from one
        /// body, lanes in and lanes out: `outputs[b]` lane k from `thetas[b]` lane k.
        ///
        /// # Errors
        /// When `thetas` and `outputs` differ in length (counted in blocks).
        #[allow(clippy::type_complexity)]
        pub fn frame_poses_and_spatial_jacobians_blocks<
            R: LaneTree<N, F> + ?Sized,
            const N: usize,
            const F: usize,
        >(
            &self,
            tree: &R,
            thetas: &[ThetaBlock<N>],
            outputs: &mut [([PoseBlock; F], [JacobianBlock<N>; F])],
        ) -> Result<(), BatchLengthError> {
            dispatch_blocks(
                self.level,
                &TreePoseAndJacobianBlocks(tree),
                thetas,
                outputs,
            )
        }
    }

    /// Over rayon's pool: the chain or tree is shared by the threads
    /// (`Sync`).
    #[cfg(feature = "rayon")]
    impl Batch<Parallel> {
        /// G_e (the tool pose) of every configuration: `poses[i]` from `thetas[i]`.
        ///
        /// # Errors
        /// When `thetas` and `poses` differ in length.
        pub fn forward_kinematics<C: LaneChain<N> + Sync + ?Sized, const N: usize>(
            &self,
            chain: &C,
            thetas: &[[f64; N]],
            poses: &mut [Se3<f64>],
        ) -> Result<(), BatchLengthError> {
            dispatch_parallel(self.level, &ChainPoses(chain), thetas, poses)
        }

        /// G_e (the tool pose) in blocks of [`BLOCK_LANES`] configurations, lanes in
        /// and lanes out: `poses[b]` lane k from `thetas[b]` lane k.
        ///
        /// # Errors
        /// When `thetas` and `poses` differ in length (counted in blocks).
        pub fn forward_kinematics_blocks<C: LaneChain<N> + Sync + ?Sized, const N: usize>(
            &self,
            chain: &C,
            thetas: &[ThetaBlock<N>],
            poses: &mut [PoseBlock],
        ) -> Result<(), BatchLengthError> {
            dispatch_blocks_parallel(self.level, &ChainPoseBlocks(chain), thetas, poses)
        }

        /// J^s (6 × N, rows [v; ω]) of every configuration: `jacobians[i]` from `thetas[i]`.
        ///
        /// # Errors
        /// When `thetas` and `jacobians` differ in length.
        pub fn spatial_jacobian<C: LaneChain<N> + Sync + ?Sized, const N: usize>(
            &self,
            chain: &C,
            thetas: &[[f64; N]],
            jacobians: &mut [SMatrix<f64, 6, N>],
        ) -> Result<(), BatchLengthError> {
            dispatch_parallel(self.level, &ChainJacobians(chain), thetas, jacobians)
        }

        /// J^s (6 × N, rows [v; ω]) in blocks of [`BLOCK_LANES`] configurations, lanes in
        /// and lanes out: `jacobians[b]` lane k from `thetas[b]` lane k.
        ///
        /// # Errors
        /// When `thetas` and `jacobians` differ in length (counted in blocks).
        pub fn spatial_jacobian_blocks<C: LaneChain<N> + Sync + ?Sized, const N: usize>(
            &self,
            chain: &C,
            thetas: &[ThetaBlock<N>],
            jacobians: &mut [JacobianBlock<N>],
        ) -> Result<(), BatchLengthError> {
            dispatch_blocks_parallel(self.level, &ChainJacobianBlocks(chain), thetas, jacobians)
        }

        /// J^b (6 × N, rows [v; ω]) of every configuration: `jacobians[i]` from `thetas[i]`.
        ///
        /// # Errors
        /// When `thetas` and `jacobians` differ in length.
        pub fn body_jacobian<C: LaneChain<N> + Sync + ?Sized, const N: usize>(
            &self,
            chain: &C,
            thetas: &[[f64; N]],
            jacobians: &mut [SMatrix<f64, 6, N>],
        ) -> Result<(), BatchLengthError> {
            dispatch_parallel(self.level, &ChainBodyJacobians(chain), thetas, jacobians)
        }

        /// J^b (6 × N, rows [v; ω]) in blocks of [`BLOCK_LANES`] configurations, lanes in
        /// and lanes out: `jacobians[b]` lane k from `thetas[b]` lane k.
        ///
        /// # Errors
        /// When `thetas` and `jacobians` differ in length (counted in blocks).
        pub fn body_jacobian_blocks<C: LaneChain<N> + Sync + ?Sized, const N: usize>(
            &self,
            chain: &C,
            thetas: &[ThetaBlock<N>],
            jacobians: &mut [JacobianBlock<N>],
        ) -> Result<(), BatchLengthError> {
            dispatch_blocks_parallel(
                self.level,
                &ChainBodyJacobianBlocks(chain),
                thetas,
                jacobians,
            )
        }

        /// Every frame's pose of every configuration: `poses[i]` from `thetas[i]`.
        ///
        /// # Errors
        /// When `thetas` and `poses` differ in length.
        pub fn frame_poses<R: LaneTree<N, F> + Sync + ?Sized, const N: usize, const F: usize>(
            &self,
            tree: &R,
            thetas: &[[f64; N]],
            poses: &mut [[Se3<f64>; F]],
        ) -> Result<(), BatchLengthError> {
            dispatch_parallel(self.level, &TreePoses(tree), thetas, poses)
        }

        /// Every frame's pose in blocks of [`BLOCK_LANES`] configurations, lanes in
        /// and lanes out: `poses[b]` lane k from `thetas[b]` lane k.
        ///
        /// # Errors
        /// When `thetas` and `poses` differ in length (counted in blocks).
        pub fn frame_poses_blocks<
            R: LaneTree<N, F> + Sync + ?Sized,
            const N: usize,
            const F: usize,
        >(
            &self,
            tree: &R,
            thetas: &[ThetaBlock<N>],
            poses: &mut [[PoseBlock; F]],
        ) -> Result<(), BatchLengthError> {
            dispatch_blocks_parallel(self.level, &TreePoseBlocks(tree), thetas, poses)
        }

        /// Every frame's J^s (6 × N each) of every configuration: `jacobians[i]` from `thetas[i]`.
        ///
        /// # Errors
        /// When `thetas` and `jacobians` differ in length.
        pub fn frame_spatial_jacobians<
            R: LaneTree<N, F> + Sync + ?Sized,
            const N: usize,
            const F: usize,
        >(
            &self,
            tree: &R,
            thetas: &[[f64; N]],
            jacobians: &mut [[SMatrix<f64, 6, N>; F]],
        ) -> Result<(), BatchLengthError> {
            dispatch_parallel(self.level, &TreeJacobians(tree), thetas, jacobians)
        }

        /// Every frame's J^s (6 × N each) in blocks of [`BLOCK_LANES`] configurations, lanes in
        /// and lanes out: `jacobians[b]` lane k from `thetas[b]` lane k.
        ///
        /// # Errors
        /// When `thetas` and `jacobians` differ in length (counted in blocks).
        pub fn frame_spatial_jacobians_blocks<
            R: LaneTree<N, F> + Sync + ?Sized,
            const N: usize,
            const F: usize,
        >(
            &self,
            tree: &R,
            thetas: &[ThetaBlock<N>],
            jacobians: &mut [[JacobianBlock<N>; F]],
        ) -> Result<(), BatchLengthError> {
            dispatch_blocks_parallel(self.level, &TreeJacobianBlocks(tree), thetas, jacobians)
        }

        /// Every frame's pose and J^s (6 × N each) of every configuration from one body,
        /// as `Tree::frame_poses_and_spatial_jacobians` gives them: `outputs[i]` from
        /// `thetas[i]`. Cheaper than [`frame_poses`](Self::frame_poses) and
        /// [`frame_spatial_jacobians`](Self::frame_spatial_jacobians) apart: the products both
        /// need are computed once.
        ///
        /// # Errors
        /// When `thetas` and `outputs` differ in length.
        #[allow(clippy::type_complexity)]
        pub fn frame_poses_and_spatial_jacobians<
            R: LaneTree<N, F> + Sync + ?Sized,
            const N: usize,
            const F: usize,
        >(
            &self,
            tree: &R,
            thetas: &[[f64; N]],
            outputs: &mut [([Se3<f64>; F], [SMatrix<f64, 6, N>; F])],
        ) -> Result<(), BatchLengthError> {
            dispatch_parallel(self.level, &TreePosesAndJacobians(tree), thetas, outputs)
        }

        /// Every frame's pose and J^s in blocks of [`BLOCK_LANES`] configurations from one
        /// body, lanes in and lanes out: `outputs[b]` lane k from `thetas[b]` lane k.
        ///
        /// # Errors
        /// When `thetas` and `outputs` differ in length (counted in blocks).
        #[allow(clippy::type_complexity)]
        pub fn frame_poses_and_spatial_jacobians_blocks<
            R: LaneTree<N, F> + Sync + ?Sized,
            const N: usize,
            const F: usize,
        >(
            &self,
            tree: &R,
            thetas: &[ThetaBlock<N>],
            outputs: &mut [([PoseBlock; F], [JacobianBlock<N>; F])],
        ) -> Result<(), BatchLengthError> {
            dispatch_blocks_parallel(
                self.level,
                &TreePoseAndJacobianBlocks(tree),
                thetas,
                outputs,
            )
        }
    }
}
