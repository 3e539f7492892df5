//! The input/output layer: chains and trees written and read with serde
//! (`serialization`), and with the `urdf` feature read from a URDF
//! (`urdf`).
//!
//! Imports from the layers below, never from `analysis` or `batch`.

#[cfg(feature = "serde")]
pub(crate) mod serialization;
#[cfg(feature = "urdf")]
pub(crate) mod urdf;
