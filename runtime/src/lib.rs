#![doc = include_str!("../README.md")]
//!
//! # The API in brief
//!
//! A chain of N one-degree-of-freedom joints is given by the twist ξ_i of
//! each joint at θ = 0, in the base frame, and the tool pose g0 at θ = 0:
//!
//! - g_e(θ) = exp(ξ_1 θ_1) ... exp(ξ_N θ_N) g0;
//! - J^s(θ), 6 x N: column i is Ad_{exp(ξ_1 θ_1) ... exp(ξ_{i−1} θ_{i−1})} ξ_i;
//! - J^b(θ), 6 x N: column i is Ad⁻¹_{exp(ξ_i θ_i) ... exp(ξ_N θ_N) g0} ξ_i;
//! - J^s = Ad_{g_e} J^b.
//!
//! Twists are ordered [v; ω], linear part first (wrenches [f; m]): revolute
//! ξ = [−ω × q; ω], prismatic ξ = [v; 0], helical ξ = [−ω × q + h ω; ω].
//!
//! The crate has the SE(3) toolkit ([`Se3`], [`Twist`], [`Wrench`], the
//! so(3) and se(3) hat, vee, exp and log, the adjoint), the [`Chain`] trait
//! that `#[derive(Kinematics)]` implements with unrolled code, and
//! [`PoeChain`], a chain given at run time and evaluated with loops. It is
//! `no_std` and never allocates.
//!
//! Features: `std` (default), `libm` (sin/cos without `std`), `derive`
//! (default, `#[derive(Kinematics)]`), `serde` (poses, joints and chains; the
//! schema is documented on [`PoeChain`]).
//!
//! # Example
//!
//! ```
//! use screwgen::{Chain, Joint, PoeChain, Se3};
//! use screwgen::nalgebra::{Matrix3, Vector3};
//!
//! // A planar RR arm, links 1 and 0.5 along x.
//! let arm = PoeChain::new(
//!     [
//!         Joint::revolute(Vector3::z(), Vector3::zeros()),
//!         Joint::revolute(Vector3::z(), Vector3::new(1.0, 0.0, 0.0)),
//!     ],
//!     Se3::from_parts(Matrix3::identity(), Vector3::new(1.5, 0.0, 0.0)),
//! )?;
//! let all = arm.kinematics(&[0.3, -0.2]);
//! assert!((all.spatial_jacobian - all.pose.adjoint() * all.body_jacobian).amax() < 1e-15);
//! # Ok::<(), screwgen::ChainError>(())
//! ```
#![cfg_attr(not(feature = "std"), no_std)]
#![warn(missing_docs)]

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!(
    "screwgen needs sin/cos: enable the `std` feature (on by default) or, without std, the `libm` feature"
);

// Lets the derive's `::screwgen::...` paths resolve inside this crate's own tests and doctests.
extern crate self as screwgen;

pub use nalgebra;

mod adjoint;
mod chain;
mod error;
mod ik;
mod inverse_velocity;
mod joint;
mod lanes;
mod poe;
mod real;
mod se3;
#[cfg(feature = "serde")]
mod serialization;
mod so3;
mod statics;
mod svd;
#[cfg(test)]
mod test_util;
mod trig;
mod twist;
mod velocity;

pub use chain::{Chain, PoseAndJacobians};
pub use error::{ChainError, PoseError};
pub use ik::{solve_ik, IkError, IkMethod, IkOptions, IkSolution, IkStatus};
pub use inverse_velocity::{
    damped_inverse_velocity, inverse_velocity, redundant_inverse_velocity, DampedVelocity, Damping,
};
pub use joint::{Joint, JointKind};
#[cfg(feature = "simd")]
pub use lanes::{forward_kinematics_batch, spatial_jacobian_batch, BatchLengthError};
pub use lanes::{LaneChain, LanePose, SimdReal};
pub use poe::PoeChain;
pub use real::Real;
pub use se3::Se3;
pub use so3::{so3_exp, so3_hat, so3_log, so3_vee};
pub use statics::{joint_torques, wrench_from_joint_torques};
pub use svd::{JacobianError, JacobianSvd, LostDirections};
pub use twist::{se3_hat, se3_vee, Twist, Wrench};
pub use velocity::{
    body_twist_from_poses, hybrid_jacobian_from_spatial, point_jacobian_from_spatial,
    point_velocity, spatial_twist_from_poses,
};

#[cfg(feature = "derive")]
pub use screwgen_macros::Kinematics;

/// Items the generated code names. Not public API: no stability promise.
#[doc(hidden)]
pub mod __private {
    pub use crate::chain::{Chain, PoseAndJacobians};
    pub use crate::error::ChainError;
    pub use crate::joint::Joint;
    pub use crate::lanes::{LaneChain, LanePose, SimdReal};
    pub use crate::poe::PoeChain;
    pub use crate::real::Real;
    pub use crate::se3::Se3;
    pub use crate::twist::Twist;
    pub use nalgebra::convert;
    pub use nalgebra::{ArrayStorage, Matrix3, Matrix6, SMatrix, Vector3, Vector6};
}
