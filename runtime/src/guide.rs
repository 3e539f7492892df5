//! The guide (`docs/guide/` in the repository), one module per chapter, so
//! that every example in it is compiled and run as a doctest. Hidden: the
//! chapters are read on GitHub, where their links between each other work.
//!
//! `runtime/guide/*.md` are symbolic links to `docs/guide/*.md`: `cargo
//! package` copies their targets into the tarball, which has no `docs/`.

#[doc = include_str!("../guide/chains.md")]
pub mod chains {}
#[doc = include_str!("../guide/files.md")]
pub mod files {}
#[doc = include_str!("../guide/trees.md")]
pub mod trees {}
#[doc = include_str!("../guide/analysis.md")]
pub mod analysis {}
#[doc = include_str!("../guide/derivatives.md")]
pub mod derivatives {}
#[doc = include_str!("../guide/analytic-ik.md")]
pub mod analytic_ik {}
#[doc = include_str!("../guide/runtime.md")]
pub mod runtime {}
#[doc = include_str!("../guide/batches.md")]
pub mod batches {}
#[doc = include_str!("../guide/firmware.md")]
pub mod firmware {}
/// Its URDF examples need the `urdf` feature.
#[cfg(all(doctest, feature = "urdf"))]
#[doc = include_str!("../guide/dynamics.md")]
pub mod dynamics {}
