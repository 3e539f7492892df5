//! serde for the run-time chains and trees: `PoeChain` and its joints
//! (`chain`), `PoeTree` (`tree`), `DynChain` and `DynTree` (`dyn_chain`).

pub(crate) mod chain;
#[cfg(feature = "std")]
pub(crate) mod dyn_chain;
pub(crate) mod tree;
