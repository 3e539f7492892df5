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
