//! The scalar or SIMD-lane type the generated lane code computes in.
//!
//! A lane type (simba's `WideF64x4` holds four `f64`, `WideF32x8` eight `f32`)
//! computes the same straight-line code for several configurations at once.
//! `f64` and `f32` are lane types of width one; with the `simd` feature,
//! simba's lane types implement [`SimdReal`] too (the kernel is in
//! `lane_trig.rs`).

use nalgebra::SimdRealField;

use crate::scalar::real::Real;

/// A scalar or SIMD-lane type the generated code can compute in.
///
/// nalgebra's [`SimdRealField`] plus `Copy`, with a `sin_cos` evaluated lane
/// by lane in registers.
pub trait SimdReal: SimdRealField + Copy {
    /// (sin x, cos x) in every lane.
    fn simd_sin_cos_of(self) -> (Self, Self);

    /// self · b + c in every lane: the generated lane code's products
    /// summed. Unfused (two roundings, the scalar code's result) unless the
    /// lane type is one the batch API's kernels compute in (`AutoF64x4`,
    /// `AutoF64x8` on x86 with `std`), which fuse it (one rounding, one FMA
    /// instruction in those kernels; outside code compiled with FMA it is
    /// a library call, correct but slow: prefer `WideF64x4` there).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::SimdReal;
    ///
    /// assert_eq!(SimdReal::lane_mul_add(2.0f64, 3.0, 1.0), 7.0);
    /// ```
    #[inline(always)]
    fn lane_mul_add(self, b: Self, c: Self) -> Self {
        self * b + c
    }

    /// c − self · b in every lane, fused or not as [`lane_mul_add`](Self::lane_mul_add).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::SimdReal;
    ///
    /// assert_eq!(SimdReal::lane_neg_mul_add(2.0f64, 3.0, 1.0), -5.0);
    /// ```
    #[inline(always)]
    fn lane_neg_mul_add(self, b: Self, c: Self) -> Self {
        c - self * b
    }
}

impl SimdReal for f64 {
    #[inline(always)]
    fn simd_sin_cos_of(self) -> (Self, Self) {
        self.sin_cos_of()
    }
}

impl SimdReal for f32 {
    #[inline(always)]
    fn simd_sin_cos_of(self) -> (Self, Self) {
        self.sin_cos_of()
    }
}
