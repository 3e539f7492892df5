//! The dynamics layer: what moving a chain costs. The [`Dynamics`] trait
//! (inverse dynamics by recursive Newton–Euler, the mass matrix, gravity
//! and bias torques, forward dynamics), its error, and the run-time
//! algorithms behind the evaluators' implementations (one concept per
//! file: `bodies` the chain or tree as bodies, `newton_euler`,
//! `mass_matrix`, `cholesky`; `outputs` the five computations into fresh
//! vectors and matrices of either size; `chain` and `tree` the
//! implementations).
//!
//! Imports from `scalar`, `geometry` and `chain`, never from `analysis`.

pub(crate) mod bodies;
pub(crate) mod chain;
pub(crate) mod cholesky;
pub(crate) mod error;
#[cfg(feature = "std")]
pub(crate) mod identification;
pub(crate) mod mass_matrix;
pub(crate) mod newton_euler;
pub(crate) mod outputs;
pub(crate) mod regressor;
pub(crate) mod traits;
pub(crate) mod tree;

#[cfg(all(test, feature = "std"))]
mod regressor_tests;
#[cfg(all(test, feature = "std"))]
mod tests;
