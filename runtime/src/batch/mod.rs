//! The batch layer: many configurations per call, in SIMD lanes at the
//! best instruction level the CPU has. `configurations` takes a slice of
//! configurations (array of structures), `blocks` a block of joint values
//! per joint (structure of arrays), `parallel` either over rayon's threads.
//!
//! Imports from `scalar`, `geometry` and `chain`.

#[cfg(feature = "simd")]
pub(crate) mod blocks;
#[cfg(feature = "simd")]
pub(crate) mod configurations;
#[cfg(feature = "rayon")]
pub(crate) mod parallel;
