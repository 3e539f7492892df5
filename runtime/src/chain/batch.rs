//! Batches of configurations evaluated in SIMD lanes, at the widest width the
//! CPU runs.
//!
//! One generic kernel per function packs L configurations into lanes, runs
//! the chain's [`LaneChain`] code and unpacks the lanes. It is compiled three
//! times: with `wide`'s `f64x4` (the portable level: the instructions
//! screwgen was compiled for), and on x86 inside `#[target_feature]`
//! functions with simba's plain-array `AutoF64x4` (AVX2 + FMA) and
//! `AutoF64x8` (AVX-512F). `wide` chooses its instructions with
//! `cfg(target_feature)` when it is compiled, so its types would stay SSE2
//! inside an AVX2 function; the plain arrays are vectorised by the compiler
//! for the function they are inlined into. [`SimdLevel::detect`] picks the
//! kernel when the program runs.

use nalgebra::SMatrix;
use simba::simd::{SimdValue, WideF64x4};

use crate::chain::error::BatchLengthError;
use crate::chain::lane_chain::{LaneChain, LanePose};
use crate::chain::lane_tree::LaneTree;
use crate::geometry::se3::Se3;
#[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
use crate::scalar::simd_level::Level;
use crate::scalar::simd_level::SimdLevel;
use crate::scalar::simd_real::SimdReal;

/// A lane type the batch kernels pack `f64` configurations into.
pub(crate) trait BatchLanes: SimdReal + SimdValue<Element = f64> {
    /// The value whose lane k is `lane(k)`.
    fn gather(lane: impl Fn(usize) -> f64) -> Self;
}

impl BatchLanes for WideF64x4 {
    #[inline(always)]
    fn gather(lane: impl Fn(usize) -> f64) -> Self {
        WideF64x4(wide::f64x4::from(core::array::from_fn(lane)))
    }
}

#[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
impl BatchLanes for simba::simd::AutoF64x4 {
    #[inline(always)]
    fn gather(lane: impl Fn(usize) -> f64) -> Self {
        simba::simd::AutoSimd(core::array::from_fn(lane))
    }
}

#[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
impl BatchLanes for simba::simd::AutoF64x8 {
    #[inline(always)]
    fn gather(lane: impl Fn(usize) -> f64) -> Self {
        simba::simd::AutoSimd(core::array::from_fn(lane))
    }
}

/// Up to `T::LANES` configurations as lanes: joint i of configuration k in
/// lane k of entry i. A short last chunk repeats its last configuration.
#[inline(always)]
pub(crate) fn pack<T: BatchLanes, const N: usize>(chunk: &[[f64; N]]) -> [T; N] {
    core::array::from_fn(|joint| T::gather(|k| chunk[k.min(chunk.len() - 1)][joint]))
}

/// Entry e of lane k into entry e of output k, one entry (all lanes) at a time.
#[inline(always)]
pub(crate) fn unpack<'a, T: BatchLanes>(lanes: &[T], outputs: impl Iterator<Item = &'a mut [f64]>) {
    for (k, output) in outputs.enumerate() {
        for (slot, lane) in output.iter_mut().zip(lanes) {
            // SAFETY: `outputs` come from chunks of at most `T::LANES` items.
            *slot = unsafe { lane.extract_unchecked(k) };
        }
    }
}

/// Err unless there is one output per configuration.
pub(crate) fn check(configurations: usize, outputs: usize) -> Result<(), BatchLengthError> {
    if configurations == outputs {
        Ok(())
    } else {
        Err(BatchLengthError {
            configurations,
            outputs,
        })
    }
}

/// One batch function: evaluates a chunk of at most `T::LANES`
/// configurations in lanes of `T` and writes one output per configuration.
pub(crate) trait Job<const N: usize> {
    /// What one configuration gives (a pose, a Jacobian, every frame's ...).
    type Output;
    /// `chunk` in lanes of `T` into `outputs` (as long as `chunk`).
    fn run<T: BatchLanes>(&self, chunk: &[[f64; N]], outputs: &mut [Self::Output]);
}

/// g_e of a chain.
pub(crate) struct ChainPoses<'a, C: ?Sized>(pub(crate) &'a C);

impl<C: LaneChain<N> + ?Sized, const N: usize> Job<N> for ChainPoses<'_, C> {
    type Output = Se3<f64>;
    #[inline(always)]
    fn run<T: BatchLanes>(&self, chunk: &[[f64; N]], outputs: &mut [Se3<f64>]) {
        let lanes = self.0.forward_kinematics_lanes(&pack::<T, N>(chunk));
        unpack_pose(&lanes, outputs, |pose| pose);
    }
}

/// J^s of a chain.
pub(crate) struct ChainJacobians<'a, C: ?Sized>(pub(crate) &'a C);

impl<C: LaneChain<N> + ?Sized, const N: usize> Job<N> for ChainJacobians<'_, C> {
    type Output = SMatrix<f64, 6, N>;
    #[inline(always)]
    fn run<T: BatchLanes>(&self, chunk: &[[f64; N]], outputs: &mut [SMatrix<f64, 6, N>]) {
        let lanes = self.0.spatial_jacobian_lanes(&pack::<T, N>(chunk));
        unpack(
            lanes.as_slice(),
            outputs.iter_mut().map(|j| j.as_mut_slice()),
        );
    }
}

/// Every frame's pose of a tree.
pub(crate) struct TreePoses<'a, R: ?Sized, const F: usize>(pub(crate) &'a R);

impl<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize> Job<N> for TreePoses<'_, R, F> {
    type Output = [Se3<f64>; F];
    #[inline(always)]
    fn run<T: BatchLanes>(&self, chunk: &[[f64; N]], outputs: &mut [[Se3<f64>; F]]) {
        let lanes = self.0.frame_poses_lanes(&pack::<T, N>(chunk));
        for (frame, lane_pose) in lanes.iter().enumerate() {
            unpack_pose(lane_pose, outputs, |poses| &mut poses[frame]);
        }
    }
}

/// Every frame's J^s of a tree.
pub(crate) struct TreeJacobians<'a, R: ?Sized, const F: usize>(pub(crate) &'a R);

impl<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize> Job<N>
    for TreeJacobians<'_, R, F>
{
    type Output = [SMatrix<f64, 6, N>; F];
    #[inline(always)]
    fn run<T: BatchLanes>(&self, chunk: &[[f64; N]], outputs: &mut [[SMatrix<f64, 6, N>; F]]) {
        let lanes = self.0.frame_spatial_jacobians_lanes(&pack::<T, N>(chunk));
        for (frame, jacobian) in lanes.iter().enumerate() {
            unpack(
                jacobian.as_slice(),
                outputs.iter_mut().map(|all| all[frame].as_mut_slice()),
            );
        }
    }
}

/// A pose in lanes into `pose(output)` of one output per lane.
#[inline(always)]
fn unpack_pose<T: BatchLanes, O>(
    lanes: &LanePose<T>,
    outputs: &mut [O],
    pose: impl Fn(&mut O) -> &mut Se3<f64>,
) {
    unpack(
        lanes.rotation.as_slice(),
        outputs.iter_mut().map(|o| pose(o).rotation.as_mut_slice()),
    );
    unpack(
        lanes.translation.as_slice(),
        outputs
            .iter_mut()
            .map(|o| pose(o).translation.as_mut_slice()),
    );
}

/// `job` over every chunk of `T::LANES` configurations.
#[inline(always)]
fn run_in<T: BatchLanes, J: Job<N> + ?Sized, const N: usize>(
    job: &J,
    thetas: &[[f64; N]],
    outputs: &mut [J::Output],
) {
    for (chunk, out) in thetas.chunks(T::LANES).zip(outputs.chunks_mut(T::LANES)) {
        job.run::<T>(chunk, out);
    }
}

/// The kernels compiled for AVX2 + FMA and for AVX-512F.
#[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
mod x86 {
    use simba::simd::{AutoF64x4, AutoF64x8};

    use super::{run_in, Job};

    /// `job` in 4 lanes, compiled with AVX2 and FMA.
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn avx2<J: Job<N> + ?Sized, const N: usize>(
        job: &J,
        thetas: &[[f64; N]],
        outputs: &mut [J::Output],
    ) {
        run_in::<AutoF64x4, J, N>(job, thetas, outputs)
    }

    /// `job` in 8 lanes, compiled with AVX-512F.
    #[target_feature(enable = "avx512f,avx2,fma")]
    pub(super) fn avx512<J: Job<N> + ?Sized, const N: usize>(
        job: &J,
        thetas: &[[f64; N]],
        outputs: &mut [J::Output],
    ) {
        run_in::<AutoF64x8, J, N>(job, thetas, outputs)
    }
}

/// `job` over every configuration with the kernel of `level`, after checking
/// that there is one output per configuration.
pub(crate) fn dispatch<J: Job<N> + ?Sized, const N: usize>(
    level: SimdLevel,
    job: &J,
    thetas: &[[f64; N]],
    outputs: &mut [J::Output],
) -> Result<(), BatchLengthError> {
    check(thetas.len(), outputs.len())?;
    match level.0 {
        #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
        // SAFETY: a `SimdLevel` other than the portable one exists only when
        // the CPU has its features (`SimdLevel::avx2`, `SimdLevel::avx512`).
        Level::Avx2 => unsafe { x86::avx2(job, thetas, outputs) },
        #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
        // SAFETY: as above.
        Level::Avx512 => unsafe { x86::avx512(job, thetas, outputs) },
        _ => run_in::<WideF64x4, J, N>(job, thetas, outputs),
    }
    Ok(())
}

/// g_e of every configuration, in lanes of the widest instruction set this
/// CPU runs ([`SimdLevel::detect`]: 8 configurations at a time with
/// AVX-512F, 4 with AVX2 or the portable `wide` lanes).
///
/// # Errors
/// When `thetas` and `poses` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{forward_kinematics_batch, Chain, Kinematics, Se3};
///
/// #[derive(Kinematics)]
/// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), g0(translation = [1, 0, 0]))]
/// struct Link;
///
/// let thetas: Vec<[f64; 1]> = (0..10).map(|i| [0.1 * i as f64]).collect();
/// let mut poses = vec![Se3::identity(); 10];
/// forward_kinematics_batch(&Link, &thetas, &mut poses)?;
/// let expected = Link.forward_kinematics(&thetas[7]);
/// assert!((poses[7].translation - expected.translation).norm() < 1e-15);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn forward_kinematics_batch<C: LaneChain<N>, const N: usize>(
    chain: &C,
    thetas: &[[f64; N]],
    poses: &mut [Se3<f64>],
) -> Result<(), BatchLengthError> {
    forward_kinematics_batch_with(SimdLevel::detect(), chain, thetas, poses)
}

/// [`forward_kinematics_batch`] in lanes of a given level.
///
/// # Errors
/// When `thetas` and `poses` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{forward_kinematics_batch_with, Chain, Kinematics, Se3, SimdLevel};
///
/// #[derive(Kinematics)]
/// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), g0(translation = [1, 0, 0]))]
/// struct Link;
///
/// let thetas: Vec<[f64; 1]> = (0..10).map(|i| [0.1 * i as f64]).collect();
/// let mut poses = vec![Se3::identity(); 10];
/// forward_kinematics_batch_with(SimdLevel::PORTABLE, &Link, &thetas, &mut poses)?;
/// let expected = Link.forward_kinematics(&thetas[7]);
/// assert!((poses[7].translation - expected.translation).norm() < 1e-15);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn forward_kinematics_batch_with<C: LaneChain<N> + ?Sized, const N: usize>(
    level: SimdLevel,
    chain: &C,
    thetas: &[[f64; N]],
    poses: &mut [Se3<f64>],
) -> Result<(), BatchLengthError> {
    dispatch(level, &ChainPoses(chain), thetas, poses)
}

/// J^s of every configuration, in lanes of the widest instruction set this
/// CPU runs ([`SimdLevel::detect`]: 8 configurations at a time with
/// AVX-512F, 4 with AVX2 or the portable `wide` lanes).
///
/// # Errors
/// When `thetas` and `jacobians` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{spatial_jacobian_batch, Chain, Kinematics};
/// use screwgen::nalgebra::SMatrix;
///
/// #[derive(Kinematics)]
/// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), revolute(omega = [0, 0, 1], q = [1, 0, 0]))]
/// struct Planar;
///
/// let thetas = [[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]];
/// let mut jacobians = [SMatrix::<f64, 6, 2>::zeros(); 3];
/// spatial_jacobian_batch(&Planar, &thetas, &mut jacobians)?;
/// assert!((jacobians[2] - Planar.spatial_jacobian(&thetas[2])).amax() < 1e-15);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn spatial_jacobian_batch<C: LaneChain<N>, const N: usize>(
    chain: &C,
    thetas: &[[f64; N]],
    jacobians: &mut [SMatrix<f64, 6, N>],
) -> Result<(), BatchLengthError> {
    spatial_jacobian_batch_with(SimdLevel::detect(), chain, thetas, jacobians)
}

/// [`spatial_jacobian_batch`] in lanes of a given level.
///
/// # Errors
/// When `thetas` and `jacobians` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{spatial_jacobian_batch_with, Chain, Kinematics, SimdLevel};
/// use screwgen::nalgebra::SMatrix;
///
/// #[derive(Kinematics)]
/// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), revolute(omega = [0, 0, 1], q = [1, 0, 0]))]
/// struct Planar;
///
/// let level = SimdLevel::avx2().unwrap_or(SimdLevel::PORTABLE);
/// let thetas = [[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]];
/// let mut jacobians = [SMatrix::<f64, 6, 2>::zeros(); 3];
/// spatial_jacobian_batch_with(level, &Planar, &thetas, &mut jacobians)?;
/// assert!((jacobians[2] - Planar.spatial_jacobian(&thetas[2])).amax() < 1e-15);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn spatial_jacobian_batch_with<C: LaneChain<N> + ?Sized, const N: usize>(
    level: SimdLevel,
    chain: &C,
    thetas: &[[f64; N]],
    jacobians: &mut [SMatrix<f64, 6, N>],
) -> Result<(), BatchLengthError> {
    dispatch(level, &ChainJacobians(chain), thetas, jacobians)
}

/// Every frame's pose g_k for every configuration, `poses[c][k]` =
/// g_k(`thetas[c]`), in lanes of the widest instruction set this CPU runs
/// ([`SimdLevel::detect`]): the planning use, every link of many
/// configurations (for collision checks) at once.
///
/// # Errors
/// When `thetas` and `poses` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{frame_poses_batch, Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// let at = |x: f64| Se3::from_parts(Matrix3::identity(), Vector3::new(x, 0.0, 0.0));
/// // A planar RR arm with a frame on each link.
/// let arm = PoeTree::<f64, 2, 2>::new(
///     [
///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None),
///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::x()), Some(0)),
///     ],
///     [TreeFrame::new(Some(0), at(1.0)), TreeFrame::new(Some(1), at(2.0))],
/// )?;
/// let thetas: Vec<[f64; 2]> = (0..10).map(|i| [0.1 * i as f64, -0.2]).collect();
/// let mut poses = vec![[Se3::identity(); 2]; 10];
/// frame_poses_batch(&arm, &thetas, &mut poses)?;
/// let expected = arm.frame_poses(&thetas[7]);
/// assert!((poses[7][1].translation - expected[1].translation).norm() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_poses_batch<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize>(
    tree: &R,
    thetas: &[[f64; N]],
    poses: &mut [[Se3<f64>; F]],
) -> Result<(), BatchLengthError> {
    frame_poses_batch_with(SimdLevel::detect(), tree, thetas, poses)
}

/// [`frame_poses_batch`] in lanes of a given level.
///
/// # Errors
/// When `thetas` and `poses` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{frame_poses_batch_with, Joint, PoeTree, Se3, SimdLevel, Tree, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::Vector3;
///
/// let slide = PoeTree::<f64, 1, 1>::new(
///     [TreeJoint::new(Joint::prismatic(Vector3::x()), None)],
///     [TreeFrame::new(Some(0), Se3::identity())],
/// )?;
/// let mut poses = [[Se3::identity(); 1]; 3];
/// frame_poses_batch_with(SimdLevel::PORTABLE, &slide, &[[0.1], [0.2], [0.3]], &mut poses)?;
/// assert!((poses[2][0].translation.x - 0.3).abs() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_poses_batch_with<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize>(
    level: SimdLevel,
    tree: &R,
    thetas: &[[f64; N]],
    poses: &mut [[Se3<f64>; F]],
) -> Result<(), BatchLengthError> {
    dispatch(level, &TreePoses(tree), thetas, poses)
}

/// Every frame's J^s_k for every configuration, `jacobians[c][k]` =
/// J^s_k(`thetas[c]`) (6 x N, rows [v; ω]), in lanes of the widest
/// instruction set this CPU runs ([`SimdLevel::detect`]).
///
/// # Errors
/// When `thetas` and `jacobians` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{frame_spatial_jacobians_batch, Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::{SMatrix, Vector3};
///
/// let tree = PoeTree::<f64, 2, 2>::new(
///     [
///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None),
///         TreeJoint::new(Joint::prismatic(Vector3::x()), Some(0)),
///     ],
///     [TreeFrame::new(Some(0), Se3::identity()), TreeFrame::new(Some(1), Se3::identity())],
/// )?;
/// let thetas = [[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]];
/// let mut jacobians = [[SMatrix::<f64, 6, 2>::zeros(); 2]; 3];
/// frame_spatial_jacobians_batch(&tree, &thetas, &mut jacobians)?;
/// let expected = tree.frame_spatial_jacobians(&thetas[2]);
/// assert!((jacobians[2][1] - expected[1]).amax() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_spatial_jacobians_batch<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize>(
    tree: &R,
    thetas: &[[f64; N]],
    jacobians: &mut [[SMatrix<f64, 6, N>; F]],
) -> Result<(), BatchLengthError> {
    frame_spatial_jacobians_batch_with(SimdLevel::detect(), tree, thetas, jacobians)
}

/// [`frame_spatial_jacobians_batch`] in lanes of a given level.
///
/// # Errors
/// When `thetas` and `jacobians` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{frame_spatial_jacobians_batch_with, Joint, PoeTree, Se3, SimdLevel, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::{SMatrix, Vector3};
///
/// let slide = PoeTree::<f64, 1, 1>::new(
///     [TreeJoint::new(Joint::prismatic(Vector3::x()), None)],
///     [TreeFrame::new(Some(0), Se3::identity())],
/// )?;
/// let mut jacobians = [[SMatrix::<f64, 6, 1>::zeros(); 1]; 2];
/// frame_spatial_jacobians_batch_with(SimdLevel::PORTABLE, &slide, &[[0.1], [0.2]], &mut jacobians)?;
/// assert_eq!(jacobians[1][0].as_slice(), &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_spatial_jacobians_batch_with<
    R: LaneTree<N, F> + ?Sized,
    const N: usize,
    const F: usize,
>(
    level: SimdLevel,
    tree: &R,
    thetas: &[[f64; N]],
    jacobians: &mut [[SMatrix<f64, 6, N>; F]],
) -> Result<(), BatchLengthError> {
    dispatch(level, &TreeJacobians(tree), thetas, jacobians)
}
