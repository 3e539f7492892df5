//! Kinematic trees: the `Tree` trait and its frame views (`FrameChain`),
//! the run-time evaluators `PoeTree` (const sizes) and `DynTree` (sizes
//! known at run time), and `TreeBuffer`, the outputs of the `_into` methods.

pub(crate) mod buffer;
#[cfg(feature = "std")]
pub(crate) mod dyn_tree;
pub(crate) mod one_configuration;
pub(crate) mod poe_tree;
pub(crate) mod tree_trait;
