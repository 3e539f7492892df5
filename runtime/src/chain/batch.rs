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
use crate::chain::lane_chain::LaneChain;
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
        WideF64x4(wide::f64x4::new(core::array::from_fn(lane)))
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

/// The g_e kernel in lanes of `T`.
#[inline(always)]
fn forward_kinematics_in<T: BatchLanes, C: LaneChain<N> + ?Sized, const N: usize>(
    chain: &C,
    thetas: &[[f64; N]],
    poses: &mut [Se3<f64>],
) {
    for (chunk, out) in thetas.chunks(T::LANES).zip(poses.chunks_mut(T::LANES)) {
        let lanes = chain.forward_kinematics_lanes(&pack::<T, N>(chunk));
        unpack(
            lanes.rotation.as_slice(),
            out.iter_mut().map(|p| p.rotation.as_mut_slice()),
        );
        unpack(
            lanes.translation.as_slice(),
            out.iter_mut().map(|p| p.translation.as_mut_slice()),
        );
    }
}

/// The J^s kernel in lanes of `T`.
#[inline(always)]
fn spatial_jacobian_in<T: BatchLanes, C: LaneChain<N> + ?Sized, const N: usize>(
    chain: &C,
    thetas: &[[f64; N]],
    jacobians: &mut [SMatrix<f64, 6, N>],
) {
    for (chunk, out) in thetas.chunks(T::LANES).zip(jacobians.chunks_mut(T::LANES)) {
        let lanes = chain.spatial_jacobian_lanes(&pack::<T, N>(chunk));
        unpack(lanes.as_slice(), out.iter_mut().map(|j| j.as_mut_slice()));
    }
}

/// The kernels compiled for AVX2 + FMA and for AVX-512F.
#[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
mod x86 {
    use nalgebra::SMatrix;
    use simba::simd::{AutoF64x4, AutoF64x8};

    use super::{forward_kinematics_in, spatial_jacobian_in};
    use crate::chain::lane_chain::LaneChain;
    use crate::geometry::se3::Se3;

    /// Declares one kernel compiled with `features` in lanes of `lanes`.
    macro_rules! kernel {
        ($name:ident, $features:literal, $generic:ident, $lanes:ty, $output:ty) => {
            #[target_feature(enable = $features)]
            pub(super) fn $name<C: LaneChain<N> + ?Sized, const N: usize>(
                chain: &C,
                thetas: &[[f64; N]],
                outputs: &mut [$output],
            ) {
                $generic::<$lanes, C, N>(chain, thetas, outputs)
            }
        };
    }

    kernel!(
        forward_kinematics_avx2,
        "avx2,fma",
        forward_kinematics_in,
        AutoF64x4,
        Se3<f64>
    );
    kernel!(
        forward_kinematics_avx512,
        "avx512f,avx2,fma",
        forward_kinematics_in,
        AutoF64x8,
        Se3<f64>
    );
    kernel!(spatial_jacobian_avx2, "avx2,fma", spatial_jacobian_in, AutoF64x4, SMatrix<f64, 6, N>);
    kernel!(spatial_jacobian_avx512, "avx512f,avx2,fma", spatial_jacobian_in, AutoF64x8, SMatrix<f64, 6, N>);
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
    check(thetas.len(), poses.len())?;
    match level.0 {
        #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
        // SAFETY: a `SimdLevel` other than the portable one exists only when
        // the CPU has its features (`SimdLevel::avx2`, `SimdLevel::avx512`).
        Level::Avx2 => unsafe { x86::forward_kinematics_avx2(chain, thetas, poses) },
        #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
        // SAFETY: as above.
        Level::Avx512 => unsafe { x86::forward_kinematics_avx512(chain, thetas, poses) },
        _ => forward_kinematics_in::<WideF64x4, C, N>(chain, thetas, poses),
    }
    Ok(())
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
    check(thetas.len(), jacobians.len())?;
    match level.0 {
        #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
        // SAFETY: a `SimdLevel` other than the portable one exists only when
        // the CPU has its features (`SimdLevel::avx2`, `SimdLevel::avx512`).
        Level::Avx2 => unsafe { x86::spatial_jacobian_avx2(chain, thetas, jacobians) },
        #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
        // SAFETY: as above.
        Level::Avx512 => unsafe { x86::spatial_jacobian_avx512(chain, thetas, jacobians) },
        _ => spatial_jacobian_in::<WideF64x4, C, N>(chain, thetas, jacobians),
    }
    Ok(())
}
