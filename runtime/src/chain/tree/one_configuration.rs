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
//! spilled to the stack and read back. Compiling the whole body of the
//! poses, J^s or J^b alone for AVX2 (16 registers) was measured and lost:
//! the G1 0.9x against 0.75x of the floor, the Panda's eight links 1.9x
//! against 1.4x. The two bodies that write into a value (poses and J^s,
//! and all three: `into_dispatchers!`) run whole for AVX2 on such a CPU,
//! by value and into a kept buffer alike. Whole in AVX-512
//! against the AVX2-lanes body, each of the five bodies of the G1, Baxter
//! and the Panda's links was as fast or faster (Zen 5, `tree_instructions
//! times`, least times over interleaved rounds; the G1's poses and J^s
//! 0.61-0.71x of the floor against 0.62-0.79x in four runs), so there is no
//! choice per body.

use core::mem::MaybeUninit;

use nalgebra::SMatrix;

use crate::chain::serial::chain_trait::PoseAndJacobians;
use crate::chain::tree::buffer::TreeBuffer;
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
/// cosines: poses and J^s, and all three, are written once each, as `_into`
/// bodies that the by-value methods run on a fresh value. Implemented by
/// the derive (`#[inline(always)]`, so that each dispatcher compiles them
/// for its own instructions); not an API.
pub trait TreeBodies<const N: usize, const F: usize> {
    /// `Tree::frame_poses`.
    fn poses_body<Trig: SinCosMany>(&self, theta: &[f64; N]) -> [Se3<f64>; F];
    /// `Tree::frame_spatial_jacobians`.
    fn spatial_body<Trig: SinCosMany>(&self, theta: &[f64; N]) -> [SMatrix<f64, 6, N>; F];
    /// `Tree::frame_body_jacobians`.
    fn body_jacobians_body<Trig: SinCosMany>(&self, theta: &[f64; N]) -> [SMatrix<f64, 6, N>; F];
    /// Writes what `poses_and_spatial_into_body` leaves (the identity poses
    /// and zero columns that do not depend on θ), so that with it every
    /// entry is written once: the start of a fresh value, or of a buffer
    /// changed by hand.
    ///
    /// # Safety
    /// `poses` and `jacobians` are valid for writes (they need hold nothing
    /// yet).
    unsafe fn poses_and_spatial_start(
        poses: *mut [Se3<f64>; F],
        jacobians: *mut [SMatrix<f64, 6, N>; F],
    );
    /// `Tree::frame_poses_and_spatial_jacobians_into` and (after
    /// `poses_and_spatial_start`, on a fresh value)
    /// `Tree::frame_poses_and_spatial_jacobians`: writes only the entries
    /// that depend on θ (the rest stay as `poses` and `jacobians` hold
    /// them: an earlier call's, or the start's).
    fn poses_and_spatial_into_body<Trig: SinCosMany>(
        &self,
        theta: &[f64; N],
        poses: &mut [Se3<f64>; F],
        jacobians: &mut [SMatrix<f64, 6, N>; F],
    );
    /// Writes what `kinematics_into_body` leaves, as
    /// `poses_and_spatial_start`.
    ///
    /// # Safety
    /// `all` is valid for writes (it need hold nothing yet).
    unsafe fn kinematics_start(all: *mut [PoseAndJacobians<f64, N>; F]);
    /// `Tree::frame_kinematics_into` and (after `kinematics_start`, on a
    /// fresh value) `Tree::frame_kinematics`: writes only the entries that
    /// depend on θ, as `poses_and_spatial_into_body`.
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
    /// for poses and J^s, and all three (by value and into), the whole
    /// body compiled for AVX2 and FMA.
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

/// One function per body that returns its value (poses, J^s, J^b), and
/// its `_on` form: on a CPU with AVX-512 (F and VL) the whole body compiled
/// for it, its sines and cosines in lanes; elsewhere the body with
/// `DetectedTrig` (AVX2 lanes for the sines and cosines alone, or the
/// scalar kernel).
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
    /// `Tree::frame_body_jacobians` of a generated `f64` tree.
    frame_body_jacobians, frame_body_jacobians_on, body_jacobians_whole, body_jacobians_body
        -> [SMatrix<f64, 6, N>; F];
}

/// A value written by `write`, which is given where to write it (valid for
/// writes, holding nothing yet).
///
/// A by-value method calls it in each branch of its path's selection
/// (`*_run`, the path's body handed to a callback), so that the value is
/// written where the caller keeps it. One `MaybeUninit` filled by either of
/// three calls and then moved out was a copy of the whole value (`memcpy`,
/// the Panda's links' 3.4 KB: about 100 ns); so was, on the scalar and AVX2
/// paths, `fresh` called in the branches of a copy of the selection written
/// out in the method (callgrind, `tree_instructions all`: the G1's
/// `frame_kinematics` 19.3 k instructions a call, 14.4 k of them a `memcpy`
/// of its 14 KB value; through the callback 4.9 k, no copy).
///
/// # Safety
/// `write` leaves a value there.
#[inline(always)]
unsafe fn fresh<V>(write: impl FnOnce(*mut V)) -> V {
    let mut value = MaybeUninit::<V>::uninit();
    write(value.as_mut_ptr());
    // SAFETY: `write` left a value (the caller's promise).
    unsafe { value.assume_init() }
}

/// A body compiled for one path, writing into `out` (valid for writes; it
/// first writes the start where `fresh`, else `out` holds a value).
type Body<B, V, const N: usize> = unsafe fn(&B, &[f64; N], *mut V, bool);

/// The two bodies that write into a value (`_into`), each run by two
/// methods: into the caller's buffer, whose entries that do not depend on
/// θ the body need not write (they hold an earlier call's), but which is
/// first put back at its start where it was changed by hand
/// (`TreeBuffer::value_mut`); and by value, into a fresh value that holds
/// nothing yet. The start is the generated `*_start` function, which writes
/// only what the body leaves (its identity poses and zero columns), so
/// that a fresh value's entries are each written once, as the body that
/// returned its own value wrote them (zeroing the whole value first cost
/// the Panda's links about 30 ns of a 90 ns call).
/// Both methods call the same three functions, each the body compiled once:
/// on a CPU with AVX-512 (F and VL) the whole body compiled for it, its
/// sines and cosines in lanes; on a CPU with AVX2 and FMA but not AVX-512
/// the whole body compiled for AVX2 and FMA (`Path::Lanes`), not only its
/// sines and cosines: the same operations (Rust contracts nothing into
/// FMA), in VEX three-operand instructions; elsewhere the scalar path.
/// Measured on Zen 5 through `Path::Lanes` (`tree_instructions times g1
/// into`, two runs, × floor): the G1's `frame_kinematics_into` 0.79× whole
/// in AVX2 against 1.56–1.61× with the sines and cosines alone in lanes
/// (J^b then adds 0.26 of a floor to the poses and J^s instead of
/// 1.00–1.05), its poses and J^s into 0.54× against 0.56×; the Panda's
/// links and Baxter as fast or faster too. One body for both methods halves
/// the code these two bodies compile to (a by-value body of its own per
/// path was as large again).
macro_rules! into_dispatchers {
    ($($(#[$doc:meta])* $name:ident, $on:ident, $(#[$into_doc:meta])* $into:ident, $into_on:ident,
        $scalar:ident, $whole:ident, $whole_avx2:ident, $run:ident, $run_on:ident, $ready:ident, $body:ident
        -> $output:ty, |$value:ident| ($($place:expr),*), $start:ident($($start_place:expr),*);)*) => {$(
        /// `*out` for the body: first its start where `fresh`.
        ///
        /// # Safety
        /// `out` is valid for writes, and holds a value unless `fresh`.
        #[inline(always)]
        unsafe fn $ready<'a, B: TreeBodies<N, F>, const N: usize, const F: usize>(
            out: *mut $output,
            fresh: bool,
        ) -> &'a mut $output {
            if fresh {
                let $value = out;
                // SAFETY: valid for writes (the caller's promise).
                unsafe { B::$start($($start_place),*) };
            }
            // SAFETY: valid and aligned (the caller's promise). A fresh value
            // holds only the start's entries yet: the reference is given to
            // the body alone, which writes every other entry (the start and
            // the body are generated as complements: `start_statements` in
            // the generator) before it reads any of them; its entries are
            // plain `f64`s, so nothing is dropped.
            unsafe { &mut *out }
        }

        /// # Safety
        /// `out` is valid for writes, and holds a value unless `fresh`.
        unsafe fn $scalar<B: TreeBodies<N, F>, const N: usize, const F: usize>(
            tree: &B,
            theta: &[f64; N],
            out: *mut $output,
            fresh: bool,
        ) {
            // SAFETY: as the caller promises.
            let $value = unsafe { $ready::<B, N, F>(out, fresh) };
            tree.$body::<ScalarTrig>(theta, $($place),*)
        }

        /// # Safety
        /// The CPU has AVX2 and FMA; `out` is valid for writes, and holds a
        /// value unless `fresh`.
        #[cfg(all(
            feature = "simd",
            feature = "std",
            any(target_arch = "x86", target_arch = "x86_64")
        ))]
        #[target_feature(enable = "avx2,fma")]
        unsafe fn $whole_avx2<B: TreeBodies<N, F>, const N: usize, const F: usize>(
            tree: &B,
            theta: &[f64; N],
            out: *mut $output,
            fresh: bool,
        ) {
            // SAFETY: as the caller promises.
            let $value = unsafe { $ready::<B, N, F>(out, fresh) };
            tree.$body::<LaneTrig>(theta, $($place),*)
        }

        /// # Safety
        /// The CPU has AVX-512 F and VL, AVX2 and FMA; `out` is valid for
        /// writes, and holds a value unless `fresh`.
        #[cfg(all(
            feature = "simd",
            feature = "std",
            any(target_arch = "x86", target_arch = "x86_64")
        ))]
        #[target_feature(enable = "avx512f,avx512vl,avx2,fma")]
        unsafe fn $whole<B: TreeBodies<N, F>, const N: usize, const F: usize>(
            tree: &B,
            theta: &[f64; N],
            out: *mut $output,
            fresh: bool,
        ) {
            // SAFETY: as the caller promises.
            let $value = unsafe { $ready::<B, N, F>(out, fresh) };
            tree.$body::<WideTrig>(theta, $($place),*)
        }

        /// `each` given the body on the methods' path for this CPU, a
        /// constant in each branch (inlined: each branch calls its body
        /// directly, and a by-value method fills a fresh value of its own
        /// per branch, with no copy: `fresh`).
        ///
        /// # Safety
        /// `each` gives the body an `out` valid for writes, which holds a
        /// value unless `fresh`.
        #[inline(always)]
        unsafe fn $run<B: TreeBodies<N, F>, const N: usize, const F: usize, R>(
            each: impl FnOnce(Body<B, $output, N>) -> R,
        ) -> R {
            #[cfg(all(
                feature = "simd",
                feature = "std",
                any(target_arch = "x86", target_arch = "x86_64")
            ))]
            {
                if whole_body_in_avx512() {
                    // The CPU has them (asked by `whole_body_in_avx512`).
                    return each($whole::<B, N, F>);
                }
                if lanes_in_one_configuration() {
                    // The CPU has AVX2 and FMA (asked by
                    // `lanes_in_one_configuration`).
                    return each($whole_avx2::<B, N, F>);
                }
            }
            each($scalar::<B, N, F>)
        }

        /// The same on `path`, on the scalar path where this CPU or build
        /// does not run `path` (`Path::available`).
        ///
        /// # Safety
        /// As the methods' path's.
        #[inline(always)]
        unsafe fn $run_on<B: TreeBodies<N, F>, const N: usize, const F: usize, R>(
            path: Path,
            each: impl FnOnce(Body<B, $output, N>) -> R,
        ) -> R {
            #[cfg(all(
                feature = "simd",
                feature = "std",
                any(target_arch = "x86", target_arch = "x86_64")
            ))]
            match path {
                // The CPU has them (asked by `whole_body_in_avx512`).
                Path::WholeInAvx512 if whole_body_in_avx512() => {
                    return each($whole::<B, N, F>);
                }
                // The CPU has AVX2 and FMA (asked by
                // `lanes_in_one_configuration`).
                Path::Lanes if lanes_in_one_configuration() => {
                    return each($whole_avx2::<B, N, F>);
                }
                _ => {}
            }
            #[cfg(not(all(
                feature = "simd",
                feature = "std",
                any(target_arch = "x86", target_arch = "x86_64")
            )))]
            let _ = path;
            each($scalar::<B, N, F>)
        }

        $(#[$doc])*
        #[inline(always)]
        pub fn $name<B: TreeBodies<N, F>, const N: usize, const F: usize>(
            tree: &B,
            theta: &[f64; N],
        ) -> $output {
            // SAFETY: the body is one this CPU runs; `fresh` gives it a
            // place valid for writes, which it starts (`true`).
            unsafe { $run(|body| fresh(|out| body(tree, theta, out, true))) }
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
            // SAFETY: as in the method's.
            unsafe { $run_on(path, |body| fresh(|out| body(tree, theta, out, true))) }
        }

        $(#[$into_doc])*
        #[inline(always)]
        pub fn $into<B: TreeBodies<N, F>, const N: usize, const F: usize>(
            tree: &B,
            theta: &[f64; N],
            out: &mut TreeBuffer<B, $output>,
        ) {
            let (value, fresh) = out.for_writing();
            // SAFETY: the body is one this CPU runs; `value` is the
            // buffer's, which holds a value.
            unsafe { $run(|body| body(tree, theta, value, fresh)) }
        }

        /// The same body on `path` (tests and benchmarks), on the scalar
        /// path where this CPU or build does not run `path`
        /// (`Path::available`).
        #[inline(always)]
        pub fn $into_on<B: TreeBodies<N, F>, const N: usize, const F: usize>(
            path: Path,
            tree: &B,
            theta: &[f64; N],
            out: &mut TreeBuffer<B, $output>,
        ) {
            let (value, fresh) = out.for_writing();
            // SAFETY: as in the method's.
            unsafe { $run_on(path, |body| body(tree, theta, value, fresh)) }
        }
    )*};
}

into_dispatchers! {
    /// `Tree::frame_poses_and_spatial_jacobians` of a generated `f64` tree.
    frame_poses_and_spatial_jacobians, frame_poses_and_spatial_jacobians_on,
    /// `Tree::frame_poses_and_spatial_jacobians_into` of a generated `f64`
    /// tree.
    frame_poses_and_spatial_jacobians_into, frame_poses_and_spatial_jacobians_into_on,
        poses_and_spatial_scalar, poses_and_spatial_whole, poses_and_spatial_avx2,
        poses_and_spatial_run, poses_and_spatial_run_on, poses_and_spatial_ready,
        poses_and_spatial_into_body
        -> ([Se3<f64>; F], [SMatrix<f64, 6, N>; F]),
        |value| (&mut value.0, &mut value.1),
        poses_and_spatial_start(&raw mut (*value).0, &raw mut (*value).1);
    /// `Tree::frame_kinematics` of a generated `f64` tree.
    frame_kinematics, frame_kinematics_on,
    /// `Tree::frame_kinematics_into` of a generated `f64` tree.
    frame_kinematics_into, frame_kinematics_into_on, kinematics_scalar, kinematics_whole,
        kinematics_avx2, kinematics_run, kinematics_run_on, kinematics_ready, kinematics_into_body
        -> [PoseAndJacobians<f64, N>; F], |value| (value), kinematics_start(value);
}
