//! The URDF reader of [screwgen](https://docs.rs/screwgen), shared by its
//! two front ends: the derive (`#[chain(urdf = "..", ..)]`, at compile time)
//! and the run-time loader (`screwgen`'s `urdf` feature). One reader, so the
//! two cannot disagree.
//!
//! A URDF goes in as text; out comes a plain numeric model in the base
//! frame at θ = 0, or every problem found, each with its line, column and
//! byte range:
//!
//! - [`read_chain`]: the serial chain from a base link to a tip link
//!   ([`UrdfChain`]: the moving joints base to tip and the tip's pose g0);
//! - [`read_tree`]: the tree from a base link to several links
//!   ([`UrdfTree`]: the joints on the paths to them, parents first, with
//!   mimic joints, and one frame per link).
//!
//! Each moving joint ([`UrdfJoint`]) has its name, type, axis ω (or
//! direction v) and a point q on it in the base frame, its position limits
//! and its `velocity` and `effort` limits, and the body it moves
//! ([`UrdfInertial`]: its child link and everything rigidly attached behind
//! it, merged, in the base frame at θ = 0; a link without `<inertial>` is
//! massless). Fixed joints are folded into the poses after them. [`rules`] holds the numeric rules and the snapping the
//! front ends apply (a unit axis, a proper rotation, ordered limits; numbers
//! within 1e−9 of 0 or ±1 snapped), and [`UrdfChain::checked`] and
//! [`UrdfTree::checked`] apply them all.
//!
//! The crate depends on `roxmltree` and `strsim` only.
//!
//! # Example
//!
//! ```
//! use screwgen_urdf::{read_chain, Rules};
//!
//! let urdf = r#"<robot name="arm">
//!   <link name="base"/> <link name="upper"/> <link name="tool"/>
//!   <joint name="shoulder" type="revolute">
//!     <parent link="base"/> <child link="upper"/> <axis xyz="0 0 1"/>
//!     <limit lower="-3" upper="3" velocity="2.5" effort="100"/>
//!   </joint>
//!   <joint name="flange" type="fixed">
//!     <parent link="upper"/> <child link="tool"/> <origin xyz="0.5 0 0"/>
//!   </joint>
//! </robot>"#;
//! let chain = read_chain(urdf, "base", "tool")?.checked(Rules::default())?;
//! let shoulder = &chain.joints[0];
//! assert_eq!((shoulder.axis, shoulder.point), ([0.0, 0.0, 1.0], [0.0; 3]));
//! assert_eq!(shoulder.velocity, Some(2.5));
//! assert_eq!(chain.home_pose.translation, [0.5, 0.0, 0.0]);
//!
//! let error = read_chain(urdf, "base", "tol").unwrap_err().with_file("arm.urdf");
//! assert_eq!(
//!     error.to_string(),
//!     "arm.urdf: no link `tol` in the URDF (did you mean `tool`?); its links are `base`, \
//!      `upper`, `tool`"
//! );
//! # Ok::<(), screwgen_urdf::UrdfError>(())
//! ```
#![warn(missing_docs)]

mod chain;
mod check;
mod document;
mod error;
mod file;
mod inertial;
mod model;
pub mod rules;
mod tree;

pub use chain::read_chain;
pub use check::Rules;
pub use document::{leaf_links, links, links_hint, root_links};
pub use error::{Diagnostic, Position, Subject, UrdfError};
pub use file::{read_file, FileError, MAX_FILE_BYTES};
pub use model::{
    JointKind, Pose, UrdfChain, UrdfFrame, UrdfInertial, UrdfJoint, UrdfMimic, UrdfTree,
    UrdfTreeJoint,
};
pub use tree::read_tree;

/// The README's example, run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
