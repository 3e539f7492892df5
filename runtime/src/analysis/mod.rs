//! The analysis layer: what can be computed on any chain: velocities,
//! statics, the singular value decomposition of a Jacobian, inverse velocity,
//! inverse kinematics and the coordinate Jacobians of orientation
//! representations.
//!
//! Imports from every layer below; nothing imports from it.

pub(crate) mod analytic_ik;
pub(crate) mod error;
pub(crate) mod ik;
pub(crate) mod inverse_velocity;
pub(crate) mod orientation;
pub(crate) mod statics;
pub(crate) mod svd;
pub(crate) mod velocity;
