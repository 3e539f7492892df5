//! The batch layer: many configurations per call, in SIMD lanes at the
//! best instruction level the CPU has, in one of two layouts and on one
//! thread or over rayon's pool.
//!
//! [`Batch`] is the one way to run them: a builder holding the level
//! ([`Batch::level`], [`SimdLevel::detect`] unless set) and the threads
//! ([`Batch::parallel`], feature `rayon`), with one method per operation
//! (g_e, J^s, J^b of a chain, and the three at once: [`Batch::kinematics`];
//! every frame's pose and J^s of a tree) over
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
        dispatch_blocks, ChainBodyJacobianBlocks, ChainJacobianBlocks, ChainKinematicsBlocks,
        ChainPoseBlocks, TreeJacobianBlocks, TreePoseAndJacobianBlocks, TreePoseBlocks,
    };
    pub use super::blocks::{
        JacobianBlock, PoseAndJacobiansBlock, PoseBlock, ThetaBlock, BLOCK_LANES,
    };
    use super::configurations::{
        dispatch, ChainBodyJacobians, ChainJacobians, ChainKinematics, ChainPoses, TreeJacobians,
        TreePoses, TreePosesAndJacobians,
    };
    #[cfg(feature = "rayon")]
    use super::parallel::{dispatch_blocks_parallel, dispatch_parallel};
    pub use crate::chain::error::BatchLengthError;
    use crate::chain::lanes::lane_chain::LaneChain;
    use crate::chain::lanes::lane_tree::LaneTree;
    use crate::chain::serial::chain_trait::PoseAndJacobians;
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

    /// One method of [`Batch`]: `$job` of the `chain` (a [`LaneChain`]) or
    /// the `tree` (a [`LaneTree`]) over `thetas` into `$outputs`, dispatched
    /// by `$run`; `$($bound)*` is what the chain or tree needs besides its
    /// lane code.
    macro_rules! batch_method {
        (
            $(#[$doc:meta])* [$($bound:tt)*] chain $name:ident($run:ident, $job:ident,
            [$theta:ty] -> $outputs:ident: [$output:ty])
        ) => {
            $(#[$doc])*
            pub fn $name<C: LaneChain<N> $($bound)* + ?Sized, const N: usize>(
                &self,
                chain: &C,
                thetas: &[$theta],
                $outputs: &mut [$output],
            ) -> Result<(), BatchLengthError> {
                $run(self.level, &$job(chain), thetas, $outputs)
            }
        };
        (
            $(#[$doc:meta])* [$($bound:tt)*] tree $name:ident($run:ident, $job:ident,
            [$theta:ty] -> $outputs:ident: [$output:ty])
        ) => {
            $(#[$doc])*
            pub fn $name<R: LaneTree<N, F> $($bound)* + ?Sized, const N: usize, const F: usize>(
                &self,
                tree: &R,
                thetas: &[$theta],
                $outputs: &mut [$output],
            ) -> Result<(), BatchLengthError> {
                $run(self.level, &$job(tree), thetas, $outputs)
            }
        };
    }

    /// The methods of `Batch<$threads>`, written once for both: `$run` and
    /// `$run_blocks` dispatch the configurations' and the blocks' layouts,
    /// `$($bound)*` is what the chain or tree needs besides its lane code
    /// (`+ Sync` to be shared by rayon's threads), `$batch` the builder the
    /// doctests run.
    macro_rules! batch_methods {
        (
            $(#[$attr:meta])*
            impl Batch<$threads:ident>, [$($bound:tt)*], $run:ident, $run_blocks:ident, $batch:literal
        ) => {
            $(#[$attr])*
            impl Batch<$threads> {
                batch_methods!(@methods [$($bound)*], $run, $run_blocks, $batch);
            }
        };
        (@methods [$($bound:tt)*], $run:ident, $run_blocks:ident, $batch:literal) => {
            batch_method!(
                /// G_e (the tool pose) of every configuration: `poses[i]` from `thetas[i]`.
                ///
                /// # Errors
                /// When `thetas` and `poses` differ in length.
                [$($bound)*] chain forward_kinematics(
                    $run, ChainPoses, [[f64; N]] -> poses: [Se3<f64>]
                )
            );

            batch_method!(
                /// G_e (the tool pose) in blocks of [`BLOCK_LANES`] configurations, lanes in
                /// and lanes out: `poses[b]` lane k from `thetas[b]` lane k.
                ///
                /// # Errors
                /// When `thetas` and `poses` differ in length (counted in blocks).
                [$($bound)*] chain forward_kinematics_blocks(
                    $run_blocks, ChainPoseBlocks, [ThetaBlock<N>] -> poses: [PoseBlock]
                )
            );

            batch_method!(
                /// J^s (6 × N, rows [v; ω]) of every configuration: `jacobians[i]` from `thetas[i]`.
                ///
                /// # Errors
                /// When `thetas` and `jacobians` differ in length.
                [$($bound)*] chain spatial_jacobian(
                    $run, ChainJacobians, [[f64; N]] -> jacobians: [SMatrix<f64, 6, N>]
                )
            );

            batch_method!(
                /// J^s (6 × N, rows [v; ω]) in blocks of [`BLOCK_LANES`] configurations, lanes in
                /// and lanes out: `jacobians[b]` lane k from `thetas[b]` lane k.
                ///
                /// # Errors
                /// When `thetas` and `jacobians` differ in length (counted in blocks).
                [$($bound)*] chain spatial_jacobian_blocks(
                    $run_blocks, ChainJacobianBlocks, [ThetaBlock<N>] -> jacobians: [JacobianBlock<N>]
                )
            );

            batch_method!(
                /// J^b (6 × N, rows [v; ω]) of every configuration: `jacobians[i]` from `thetas[i]`.
                ///
                /// # Errors
                /// When `thetas` and `jacobians` differ in length.
                [$($bound)*] chain body_jacobian(
                    $run, ChainBodyJacobians, [[f64; N]] -> jacobians: [SMatrix<f64, 6, N>]
                )
            );

            batch_method!(
                /// J^b (6 × N, rows [v; ω]) in blocks of [`BLOCK_LANES`] configurations, lanes in
                /// and lanes out: `jacobians[b]` lane k from `thetas[b]` lane k.
                ///
                /// # Errors
                /// When `thetas` and `jacobians` differ in length (counted in blocks).
                [$($bound)*] chain body_jacobian_blocks(
                    $run_blocks, ChainBodyJacobianBlocks, [ThetaBlock<N>] -> jacobians: [JacobianBlock<N>]
                )
            );

            batch_method!(
                /// g_e, J^s and J^b (rows [v; ω]) of every configuration in one
                /// pass, θ moved into lanes once: `outputs[i]` from `thetas[i]`,
                /// as [`Chain::kinematics`](crate::Chain::kinematics) gives them
                /// one configuration at a time.
                ///
                /// # Errors
                /// When `thetas` and `outputs` differ in length.
                ///
                /// # Example
                ///
                /// ```
                /// use screwgen::batch::Batch;
                /// use screwgen::{Chain, Kinematics, PoseAndJacobians};
                ///
                /// #[derive(Kinematics)]
                /// #[chain(
                ///     revolute(omega = [0, 0, 1], q = [0, 0, 0]),
                ///     revolute(omega = [0, 1, 0], q = [1, 0, 0]),
                ///     g0(translation = [2, 0, 0]),
                /// )]
                /// struct Arm;
                ///
                /// let thetas: Vec<[f64; 2]> = (0..20).map(|i| [0.1 * i as f64, -0.3]).collect();
                /// let mut all = vec![PoseAndJacobians::default(); 20];
                #[doc = concat!(" ", $batch, ".kinematics(&Arm, &thetas, &mut all)?;")]
                /// let one = Arm.kinematics(&thetas[13]);
                /// assert!((all[13].pose.translation - one.pose.translation).norm() < 1e-14);
                /// assert!((all[13].spatial_jacobian - one.spatial_jacobian).amax() < 1e-14);
                /// assert!((all[13].body_jacobian - one.body_jacobian).amax() < 1e-14);
                /// # Ok::<(), screwgen::BatchLengthError>(())
                /// ```
                [$($bound)*] chain kinematics(
                    $run, ChainKinematics, [[f64; N]] -> outputs: [PoseAndJacobians<f64, N>]
                )
            );

            batch_method!(
                /// g_e, J^s and J^b (rows [v; ω]) in blocks of [`BLOCK_LANES`]
                /// configurations, lanes in and lanes out, in one pass:
                /// `outputs[b]` lane k from `thetas[b]` lane k.
                ///
                /// # Errors
                /// When `thetas` and `outputs` differ in length (counted in blocks).
                ///
                /// # Example
                ///
                /// ```
                /// use screwgen::batch::{Batch, PoseAndJacobiansBlock, ThetaBlock};
                /// use screwgen::{Chain, Kinematics};
                ///
                /// #[derive(Kinematics)]
                /// #[chain(
                ///     revolute(omega = [0, 0, 1], q = [0, 0, 0]),
                ///     prismatic(v = [1, 0, 0]),
                ///     g0(translation = [1, 0, 0]),
                /// )]
                /// struct Arm;
                ///
                /// let thetas: Vec<[f64; 2]> = (0..12).map(|i| [0.2 * i as f64, 0.05]).collect();
                /// let blocks: Vec<ThetaBlock<2>> = thetas.chunks(8).map(ThetaBlock::from_configurations).collect();
                /// let mut all = vec![PoseAndJacobiansBlock::default(); blocks.len()];
                #[doc = concat!(" ", $batch, ".kinematics_blocks(&Arm, &blocks, &mut all)?;")]
                /// let (lanes, one) = (all[1].pose_and_jacobians(2), Arm.kinematics(&thetas[10]));
                /// assert!((lanes.pose.translation - one.pose.translation).norm() < 1e-14);
                /// assert!((lanes.spatial_jacobian - one.spatial_jacobian).amax() < 1e-14);
                /// assert!((lanes.body_jacobian - one.body_jacobian).amax() < 1e-14);
                /// # Ok::<(), screwgen::BatchLengthError>(())
                /// ```
                [$($bound)*] chain kinematics_blocks(
                    $run_blocks, ChainKinematicsBlocks, [ThetaBlock<N>] -> outputs: [PoseAndJacobiansBlock<N>]
                )
            );

            batch_method!(
                /// Every frame's pose of every configuration: `poses[i]` from `thetas[i]`.
                ///
                /// # Errors
                /// When `thetas` and `poses` differ in length.
                [$($bound)*] tree frame_poses($run, TreePoses, [[f64; N]] -> poses: [[Se3<f64>; F]])
            );

            batch_method!(
                /// Every frame's pose in blocks of [`BLOCK_LANES`] configurations, lanes in
                /// and lanes out: `poses[b]` lane k from `thetas[b]` lane k.
                ///
                /// # Errors
                /// When `thetas` and `poses` differ in length (counted in blocks).
                [$($bound)*] tree frame_poses_blocks(
                    $run_blocks, TreePoseBlocks, [ThetaBlock<N>] -> poses: [[PoseBlock; F]]
                )
            );

            batch_method!(
                /// Every frame's J^s (6 × N each) of every configuration: `jacobians[i]` from `thetas[i]`.
                ///
                /// # Errors
                /// When `thetas` and `jacobians` differ in length.
                [$($bound)*] tree frame_spatial_jacobians(
                    $run, TreeJacobians, [[f64; N]] -> jacobians: [[SMatrix<f64, 6, N>; F]]
                )
            );

            batch_method!(
                /// Every frame's J^s (6 × N each) in blocks of [`BLOCK_LANES`] configurations, lanes in
                /// and lanes out: `jacobians[b]` lane k from `thetas[b]` lane k.
                ///
                /// # Errors
                /// When `thetas` and `jacobians` differ in length (counted in blocks).
                [$($bound)*] tree frame_spatial_jacobians_blocks(
                    $run_blocks, TreeJacobianBlocks, [ThetaBlock<N>] -> jacobians: [[JacobianBlock<N>; F]]
                )
            );

            batch_method!(
                /// Every frame's pose and J^s (6 × N each) of every configuration from one
                /// body, as [`Tree::frame_poses_and_spatial_jacobians`](crate::Tree::frame_poses_and_spatial_jacobians)
                /// gives them one configuration at a time: `outputs[i]` from `thetas[i]`.
                /// Cheaper than [`frame_poses`](Self::frame_poses) and
                /// [`frame_spatial_jacobians`](Self::frame_spatial_jacobians) apart: the
                /// products both need are computed once.
                ///
                /// # Errors
                /// When `thetas` and `outputs` differ in length.
                ///
                /// # Example
                ///
                /// ```
                /// use screwgen::batch::Batch;
                /// use screwgen::nalgebra::{SMatrix, Vector3};
                /// use screwgen::{Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
                ///
                /// let tree = PoeTree::<f64, 2, 2>::new(
                ///     [
                ///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None),
                ///         TreeJoint::new(Joint::revolute(Vector3::y(), Vector3::x()), Some(0)),
                ///     ],
                ///     [TreeFrame::new(Some(0), Se3::identity()), TreeFrame::new(Some(1), Se3::identity())],
                /// )?;
                /// let thetas: Vec<[f64; 2]> = (0..9).map(|i| [0.1 * i as f64, -0.3]).collect();
                /// let mut all = vec![([Se3::identity(); 2], [SMatrix::zeros(); 2]); 9];
                #[doc = concat!(" ", $batch, ".frame_poses_and_spatial_jacobians(&tree, &thetas, &mut all)?;")]
                /// let (poses, jacobians) = tree.frame_poses_and_spatial_jacobians(&thetas[7]);
                /// assert!((all[7].0[1].translation - poses[1].translation).norm() < 1e-14);
                /// assert!((all[7].1[1] - jacobians[1]).amax() < 1e-14);
                /// # Ok::<(), Box<dyn std::error::Error>>(())
                /// ```
                #[allow(clippy::type_complexity)]
                [$($bound)*] tree frame_poses_and_spatial_jacobians(
                    $run, TreePosesAndJacobians,
                    [[f64; N]] -> outputs: [([Se3<f64>; F], [SMatrix<f64, 6, N>; F])]
                )
            );

            batch_method!(
                /// Every frame's pose and J^s in blocks of [`BLOCK_LANES`] configurations
                /// from one body, lanes in and lanes out: `outputs[b]` lane k from
                /// `thetas[b]` lane k.
                ///
                /// # Errors
                /// When `thetas` and `outputs` differ in length (counted in blocks).
                #[allow(clippy::type_complexity)]
                [$($bound)*] tree frame_poses_and_spatial_jacobians_blocks(
                    $run_blocks, TreePoseAndJacobianBlocks,
                    [ThetaBlock<N>] -> outputs: [([PoseBlock; F], [JacobianBlock<N>; F])]
                )
            );
        };
    }

    batch_methods!(
        /// On the calling thread.
        impl Batch<Serial>, [], dispatch, dispatch_blocks, "Batch::new()"
    );

    batch_methods!(
        /// Over rayon's pool: the chain or tree is shared by the threads
        /// (`Sync`).
        #[cfg(feature = "rayon")]
        impl Batch<Parallel>, [+ Sync], dispatch_parallel, dispatch_blocks_parallel,
        "Batch::new().parallel()"
    );
}
