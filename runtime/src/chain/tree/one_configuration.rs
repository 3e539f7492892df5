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
//! every body runs whole in one function compiled for it instead, their
//! sines and cosines eight at a time (`WideTrig`): the same
//! operations and roundings (no contraction into FMA), in 32 vector
//! registers instead of 16, so that far fewer values of a large body are
//! spilled to the stack and read back. Compiling the whole body for AVX2
//! (16 registers) was measured and lost: the G1 0.9x against 0.75x of the
//! floor, the Panda's eight links 1.9x against 1.4x. Whole in AVX-512
//! against the AVX2-lanes body, each of the five bodies of the G1, Baxter
//! and the Panda's links was as fast or faster (Zen 5, `tree_instructions
//! times`, least times over interleaved rounds; the G1's poses and J^s
//! 0.61-0.71x of the floor against 0.62-0.79x in four runs), so there is no
//! choice per body.

use nalgebra::SMatrix;

use crate::chain::serial::chain_trait::PoseAndJacobians;
use crate::chain::tree::buffer::{KinematicsBuffer, PosesAndSpatialBuffer};
use crate::chain::tree::tree_trait::Tree;
use crate::geometry::se3::Se3;
use crate::scalar::sin_cos_many::{
    lanes_in_one_configuration, whole_body_in_avx512, DetectedTrig, ScalarTrig, SinCosMany,
};
#[cfg(all(
    feature = "simd",
    feature = "std",
    any(target_arch = "x86", target_arch = "x86_64")
))]
use crate::scalar::sin_cos_many::{LaneTrig, WideTrig};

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
    /// `Tree::frame_poses_and_spatial_jacobians_into`: writes only the
    /// entries that depend on θ (the rest stay as `poses` and `jacobians`
    /// hold them: identities and zeros, or an earlier call's).
    fn poses_and_spatial_into_body<Trig: SinCosMany>(
        &self,
        theta: &[f64; N],
        poses: &mut [Se3<f64>; F],
        jacobians: &mut [SMatrix<f64, 6, N>; F],
    );
    /// `Tree::frame_kinematics_into`: writes only the entries that depend
    /// on θ, as `poses_and_spatial_into_body`.
    fn kinematics_into_body<Trig: SinCosMany>(
        &self,
        theta: &[f64; N],
        all: &mut [PoseAndJacobians<f64, N>; F],
    );
}

/// A way of running one of a tree's bodies, for tests and benchmarks of
/// each (the `*_on` functions); the `Tree` methods choose one themselves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Path {
    /// `ScalarTrig`, the body compiled as the caller is: the path of no_std
    /// builds and of CPUs without AVX2 and FMA.
    Scalar,
    /// The methods' path on a CPU with AVX2 and FMA but not AVX-512
    /// (available where `lanes_in_one_configuration`): `DetectedTrig`, the
    /// sines and cosines in AVX2 lanes, the body compiled as the caller is;
    /// for the `_into` bodies the whole body compiled for AVX2 and FMA.
    Lanes,
    /// The whole body in a function compiled for AVX-512, its sines and
    /// cosines in lanes (available where `whole_body_in_avx512`).
    WholeInAvx512,
}

impl Path {
    /// Every path.
    pub const ALL: [Path; 3] = [Path::Scalar, Path::Lanes, Path::WholeInAvx512];

    /// Whether this CPU (and build) runs the path.
    pub fn available(self) -> bool {
        match self {
            Path::Scalar => true,
            Path::Lanes => lanes_in_one_configuration(),
            Path::WholeInAvx512 => whole_body_in_avx512(),
        }
    }
}

/// One function per body, and its `_on` form: on a CPU with AVX-512 (F and
/// VL) the whole body compiled for it, its sines and cosines in lanes;
/// elsewhere the body with `DetectedTrig` (AVX2 lanes for the sines and
/// cosines alone, or the scalar kernel).
macro_rules! dispatchers {
    ($($(#[$doc:meta])* $name:ident, $on:ident, $whole:ident, $body:ident -> $output:ty;)*) => {$(
        /// # Safety
        /// The CPU has AVX-512 F and VL, AVX2 and FMA.
        #[cfg(all(
            feature = "simd",
            feature = "std",
            any(target_arch = "x86", target_arch = "x86_64")
        ))]
        #[target_feature(enable = "avx512f,avx512vl,avx2,fma")]
        unsafe fn $whole<B: TreeBodies<N, F>, const N: usize, const F: usize>(
            tree: &B,
            theta: &[f64; N],
        ) -> $output {
            tree.$body::<WideTrig>(theta)
        }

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
            if whole_body_in_avx512() {
                // SAFETY: the CPU has them (asked by `whole_body_in_avx512`).
                return unsafe { $whole(tree, theta) };
            }
            tree.$body::<DetectedTrig>(theta)
        }

        /// The same body on `path` (tests and benchmarks), on the scalar
        /// path where this CPU or build does not run `path`
        /// (`Path::available`).
        #[inline(always)]
        pub fn $on<B: TreeBodies<N, F>, const N: usize, const F: usize>(
            path: Path,
            tree: &B,
            theta: &[f64; N],
        ) -> $output {
            match path {
                #[cfg(all(
                    feature = "simd",
                    feature = "std",
                    any(target_arch = "x86", target_arch = "x86_64")
                ))]
                // SAFETY: the CPU has them (asked by `whole_body_in_avx512`).
                Path::WholeInAvx512 if whole_body_in_avx512() => unsafe { $whole(tree, theta) },
                Path::Lanes if lanes_in_one_configuration() => tree.$body::<DetectedTrig>(theta),
                _ => tree.$body::<ScalarTrig>(theta),
            }
        }
    )*};
}

dispatchers! {
    /// `Tree::frame_poses` of a generated `f64` tree.
    frame_poses, frame_poses_on, poses_whole, poses_body -> [Se3<f64>; F];
    /// `Tree::frame_spatial_jacobians` of a generated `f64` tree.
    frame_spatial_jacobians, frame_spatial_jacobians_on, spatial_whole, spatial_body
        -> [SMatrix<f64, 6, N>; F];
    /// `Tree::frame_poses_and_spatial_jacobians` of a generated `f64` tree.
    frame_poses_and_spatial_jacobians, frame_poses_and_spatial_jacobians_on,
        poses_and_spatial_whole, poses_and_spatial_body
        -> ([Se3<f64>; F], [SMatrix<f64, 6, N>; F]);
    /// `Tree::frame_body_jacobians` of a generated `f64` tree.
    frame_body_jacobians, frame_body_jacobians_on, body_jacobians_whole, body_jacobians_body
        -> [SMatrix<f64, 6, N>; F];
    /// `Tree::frame_kinematics` of a generated `f64` tree.
    frame_kinematics, frame_kinematics_on, kinematics_whole, kinematics_body
        -> [PoseAndJacobians<f64, N>; F];
}

/// The `_into` dispatchers: as the others, into the caller's buffer, which
/// is first put back at its start where it was changed by hand
/// (`TreeBuffer::value_mut`), so that the body need not write the entries
/// that do not depend on θ; and on a CPU with AVX2 and FMA but not AVX-512
/// the whole body compiled for AVX2 and FMA (`Path::Lanes`), not only its
/// sines and cosines: the same operations (Rust contracts nothing into
/// FMA), in VEX three-operand instructions. Measured on Zen 5 through
/// `Path::Lanes` (`tree_instructions times g1 into`, two runs, × floor): the
/// G1's `frame_kinematics_into` 0.79× whole in AVX2 against 1.56–1.61× with
/// the sines and cosines alone in lanes (J^b then adds 0.26 of a floor to
/// the poses and J^s instead of 1.00–1.05), its poses and J^s into 0.54×
/// against 0.56×; the Panda's links and Baxter as fast or faster too.
macro_rules! into_dispatchers {
    ($($(#[$doc:meta])* $name:ident, $on:ident, $whole:ident, $whole_avx2:ident, $body:ident,
        $buffer:ident, |$value:ident| ($($place:expr),*);)*) => {$(
        /// # Safety
        /// The CPU has AVX2 and FMA.
        #[cfg(all(
            feature = "simd",
            feature = "std",
            any(target_arch = "x86", target_arch = "x86_64")
        ))]
        #[target_feature(enable = "avx2,fma")]
        unsafe fn $whole_avx2<B, const N: usize, const F: usize>(
            tree: &B,
            theta: &[f64; N],
            out: &mut $buffer<B, N, F>,
        ) where
            B: TreeBodies<N, F> + Tree<N, F, Scalar = f64>,
        {
            let $value = out.for_writing($buffer::<B, N, F>::start);
            tree.$body::<LaneTrig>(theta, $($place),*)
        }

        /// # Safety
        /// The CPU has AVX-512 F and VL, AVX2 and FMA.
        #[cfg(all(
            feature = "simd",
            feature = "std",
            any(target_arch = "x86", target_arch = "x86_64")
        ))]
        #[target_feature(enable = "avx512f,avx512vl,avx2,fma")]
        unsafe fn $whole<B, const N: usize, const F: usize>(
            tree: &B,
            theta: &[f64; N],
            out: &mut $buffer<B, N, F>,
        ) where
            B: TreeBodies<N, F> + Tree<N, F, Scalar = f64>,
        {
            let $value = out.for_writing($buffer::<B, N, F>::start);
            tree.$body::<WideTrig>(theta, $($place),*)
        }

        $(#[$doc])*
        #[inline(always)]
        pub fn $name<B, const N: usize, const F: usize>(
            tree: &B,
            theta: &[f64; N],
            out: &mut $buffer<B, N, F>,
        ) where
            B: TreeBodies<N, F> + Tree<N, F, Scalar = f64>,
        {
            #[cfg(all(
                feature = "simd",
                feature = "std",
                any(target_arch = "x86", target_arch = "x86_64")
            ))]
            {
                if whole_body_in_avx512() {
                    // SAFETY: the CPU has them (asked by `whole_body_in_avx512`).
                    return unsafe { $whole(tree, theta, out) };
                }
                if lanes_in_one_configuration() {
                    // SAFETY: the CPU has AVX2 and FMA (asked by
                    // `lanes_in_one_configuration`).
                    return unsafe { $whole_avx2(tree, theta, out) };
                }
            }
            let $value = out.for_writing($buffer::<B, N, F>::start);
            tree.$body::<ScalarTrig>(theta, $($place),*)
        }

        /// The same body on `path` (tests and benchmarks), on the scalar
        /// path where this CPU or build does not run `path`
        /// (`Path::available`).
        #[inline(always)]
        pub fn $on<B, const N: usize, const F: usize>(
            path: Path,
            tree: &B,
            theta: &[f64; N],
            out: &mut $buffer<B, N, F>,
        ) where
            B: TreeBodies<N, F> + Tree<N, F, Scalar = f64>,
        {
            #[cfg(all(
                feature = "simd",
                feature = "std",
                any(target_arch = "x86", target_arch = "x86_64")
            ))]
            match path {
                // SAFETY: the CPU has them (asked by `whole_body_in_avx512`).
                Path::WholeInAvx512 if whole_body_in_avx512() => {
                    return unsafe { $whole(tree, theta, out) };
                }
                // SAFETY: the CPU has AVX2 and FMA (asked by
                // `lanes_in_one_configuration`).
                Path::Lanes if lanes_in_one_configuration() => {
                    return unsafe { $whole_avx2(tree, theta, out) };
                }
                _ => {}
            }
            #[cfg(not(all(
                feature = "simd",
                feature = "std",
                any(target_arch = "x86", target_arch = "x86_64")
            )))]
            let _ = path;
            let $value = out.for_writing($buffer::<B, N, F>::start);
            tree.$body::<ScalarTrig>(theta, $($place),*)
        }
    )*};
}

into_dispatchers! {
    /// `Tree::frame_poses_and_spatial_jacobians_into` of a generated `f64`
    /// tree.
    frame_poses_and_spatial_jacobians_into, frame_poses_and_spatial_jacobians_into_on,
        poses_and_spatial_into_whole, poses_and_spatial_into_avx2, poses_and_spatial_into_body,
        PosesAndSpatialBuffer,
        |value| (&mut value.0, &mut value.1);
    /// `Tree::frame_kinematics_into` of a generated `f64` tree.
    frame_kinematics_into, frame_kinematics_into_on, kinematics_into_whole, kinematics_into_avx2,
        kinematics_into_body, KinematicsBuffer, |value| (value);
}
