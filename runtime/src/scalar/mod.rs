//! The bottom layer: the scalar types a chain computes in, and sin/cos.
//!
//! Imports nothing from the other layers.

pub(crate) mod atan;
#[cfg(feature = "simd")]
pub(crate) mod lane_trig;
pub(crate) mod real;
#[cfg(feature = "simd")]
pub(crate) mod simd_level;
pub(crate) mod simd_real;
pub(crate) mod sin_cos_many;
pub(crate) mod trig;
