//! The SE(3) layer: so(3) and se(3), poses, twists and wrenches, the adjoint,
//! and rigid bodies' inertials.
//!
//! Imports only from `scalar`.

pub(crate) mod adjoint;
pub(crate) mod bracket;
pub(crate) mod error;
pub(crate) mod inertia;
pub(crate) mod se3;
pub(crate) mod so3;
pub(crate) mod twist;
