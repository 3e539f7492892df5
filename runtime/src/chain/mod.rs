//! The chain layer: the `Chain` trait, joints, the run-time evaluator
//! `PoeChain`, its serialization, chains evaluated in SIMD lanes, and
//! kinematic trees (the `Tree` trait, its frame views, the `PoeTree`
//! evaluator), and with the `urdf` feature chains and trees read from a
//! URDF.
//!
//! Imports from `scalar` and `geometry`, never from `analysis`.

#[cfg(feature = "simd")]
pub(crate) mod batch;
#[cfg(feature = "simd")]
pub(crate) mod batch_blocks;
#[cfg(feature = "rayon")]
pub(crate) mod batch_parallel;
pub(crate) mod chain_trait;
pub(crate) mod derivatives;
#[cfg(feature = "std")]
pub(crate) mod dyn_chain;
#[cfg(all(feature = "serde", feature = "std"))]
pub(crate) mod dyn_serialization;
#[cfg(feature = "std")]
pub(crate) mod dyn_tree;
pub(crate) mod error;
pub(crate) mod joint;
pub(crate) mod lane_chain;
pub(crate) mod lane_tree;
pub(crate) mod poe;
pub(crate) mod poe_tree;
pub(crate) mod point_jacobian;
#[cfg(feature = "serde")]
pub(crate) mod serialization;
#[cfg(feature = "serde")]
pub(crate) mod tree_serialization;
pub(crate) mod tree_trait;
#[cfg(feature = "urdf")]
pub(crate) mod urdf;
