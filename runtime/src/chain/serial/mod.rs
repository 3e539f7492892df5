//! Serial chains: the `Chain` trait, the run-time evaluators `PoeChain`
//! (a const number of joints) and `DynChain` (a number known at run time),
//! the Jacobians' derivatives and the point Jacobian.

pub(crate) mod chain_trait;
pub(crate) mod derivatives;
#[cfg(feature = "std")]
pub(crate) mod dyn_chain;
pub(crate) mod poe;
pub(crate) mod point_jacobian;
