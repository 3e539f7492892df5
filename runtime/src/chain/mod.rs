//! The chain layer, in three rooms: `serial` (the `Chain` trait, the
//! run-time evaluators `PoeChain` and `DynChain`, the derivatives and the
//! point Jacobian), `tree` (the `Tree` trait and its frame views, the
//! evaluators `PoeTree` and `DynTree`) and `lanes` (chains and trees
//! evaluated in SIMD lanes), with the joints and the errors they share.
//! Batches (`crate::batch`) and reading and writing chains (`crate::io`:
//! serde, URDF) are layers of their own above.
//!
//! Imports from `scalar` and `geometry`, never from a layer above.

pub(crate) mod error;
pub(crate) mod joint;
pub(crate) mod lanes;
pub(crate) mod serial;
pub(crate) mod tree;
