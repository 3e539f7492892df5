//! One configuration of an `f64` tree, its sines and cosines in SIMD lanes.
//!
//! The derive writes each of a tree's five bodies once, generic over how the
//! sines and cosines of the joints are computed (`SinCosMany`), as an
//! `impl TreeBodies` of the user's type; its `impl Tree` methods call the
//! functions here, which run the bodies with `DetectedTrig`: with `simd`
//! and `std` on an x86 CPU with AVX2 and FMA (detected once, then cached)
//! every sine and cosine in one call of a function compiled for AVX2 and
//! FMA, four per lane evaluation, the body's arithmetic as compiled (the same
//! operations, the scalar path's roundings); everywhere else the scalar
//! kernel per joint, as before. Where the CPU also has AVX-512 (F and VL)
//! the whole body runs in one function compiled for it instead: the same
//! operations and roundings (no contraction into FMA), in 32 vector
//! registers instead of 16, so that far fewer values of a large body are
//! spilled to the stack and read back. Compiling the whole body for AVX2
//! (16 registers) was measured and lost: the G1 0.9x against 0.75x of the
//! floor, the Panda's eight links 1.9x against 1.4x.

use nalgebra::SMatrix;

use crate::chain::serial::chain_trait::PoseAndJacobians;
use crate::geometry::se3::Se3;
#[cfg(all(
    feature = "simd",
    feature = "std",
    any(target_arch = "x86", target_arch = "x86_64")
))]
use crate::scalar::sin_cos_many::{whole_body_in_avx512, LaneTrig};
use crate::scalar::sin_cos_many::{DetectedTrig, SinCosMany};

/// The five bodies of a generated `f64` tree, generic over its sines and
/// cosines. Implemented by the derive (`#[inline(always)]`, so that each
/// dispatcher compiles them for its own instructions); not an API.
pub trait TreeBodies<const N: usize, const F: usize> {
    /// `Tree::frame_poses`.
    fn poses_body<Trig: SinCosMany>(&self, theta: &[f64; N]) -> [Se3<f64>; F];
    /// `Tree::frame_spatial_jacobians`.
    fn spatial_body<Trig: SinCosMany>(&self, theta: &[f64; N]) -> [SMatrix<f64, 6, N>; F];
    /// `Tree::frame_poses_and_spatial_jacobians`.
    #[allow(clippy::type_complexity)]
    fn poses_and_spatial_body<Trig: SinCosMany>(
        &self,
        theta: &[f64; N],
    ) -> ([Se3<f64>; F], [SMatrix<f64, 6, N>; F]);
    /// `Tree::frame_body_jacobians`.
    fn body_jacobians_body<Trig: SinCosMany>(&self, theta: &[f64; N]) -> [SMatrix<f64, 6, N>; F];
    /// `Tree::frame_kinematics`.
    fn kinematics_body<Trig: SinCosMany>(&self, theta: &[f64; N]) -> [PoseAndJacobians<f64, N>; F];
}

/// One function per body: on a CPU with AVX-512 (F and VL) the whole body
/// compiled for it, its sines and cosines in lanes; elsewhere the body with
/// `DetectedTrig` (AVX2 lanes for the sines and cosines alone, or the
/// scalar kernel).
macro_rules! dispatchers {
    ($($(#[$doc:meta])* $name:ident, $body:ident -> $output:ty;)*) => {$(
        $(#[$doc])*
        #[inline(always)]
        pub fn $name<B: TreeBodies<N, F>, const N: usize, const F: usize>(
            tree: &B,
            theta: &[f64; N],
        ) -> $output {
            #[cfg(all(
                feature = "simd",
                feature = "std",
                any(target_arch = "x86", target_arch = "x86_64")
            ))]
            {
                /// # Safety
                /// The CPU has AVX-512 F and VL, AVX2 and FMA.
                #[target_feature(enable = "avx512f,avx512vl,avx2,fma")]
                unsafe fn whole<B: TreeBodies<N, F>, const N: usize, const F: usize>(
                    tree: &B,
                    theta: &[f64; N],
                ) -> $output {
                    tree.$body::<LaneTrig>(theta)
                }
                if whole_body_in_avx512() {
                    // SAFETY: the CPU has them (asked by `whole_body_in_avx512`).
                    return unsafe { whole(tree, theta) };
                }
            }
            tree.$body::<DetectedTrig>(theta)
        }
    )*};
}

dispatchers! {
    /// `Tree::frame_poses` of a generated `f64` tree.
    frame_poses, poses_body -> [Se3<f64>; F];
    /// `Tree::frame_spatial_jacobians` of a generated `f64` tree.
    frame_spatial_jacobians, spatial_body -> [SMatrix<f64, 6, N>; F];
    /// `Tree::frame_poses_and_spatial_jacobians` of a generated `f64` tree.
    frame_poses_and_spatial_jacobians, poses_and_spatial_body
        -> ([Se3<f64>; F], [SMatrix<f64, 6, N>; F]);
    /// `Tree::frame_body_jacobians` of a generated `f64` tree.
    frame_body_jacobians, body_jacobians_body -> [SMatrix<f64, 6, N>; F];
    /// `Tree::frame_kinematics` of a generated `f64` tree.
    frame_kinematics, kinematics_body -> [PoseAndJacobians<f64, N>; F];
}
