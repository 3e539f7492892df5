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
//! `no_std` and never allocates; with `std`, [`DynChain`] and [`DynTree`]
//! evaluate robots whose joint counts are known only at run time (a `Vec`
//! of joints, `DMatrix` Jacobians), by the same code, and the analysis
//! ([`JacobianSvdOf`], inverse velocity, statics) takes their `DMatrix`
//! Jacobians as it takes fixed-size ones.
//!
//! Features: `std` (default), `libm` (sin/cos without `std`), `derive`
//! (default, `#[derive(Kinematics)]`), `serde` (poses, joints and chains; the
//! schema is documented on [`PoeChain`]), `simd` (simba's SIMD lane types for
//! [`LaneChain`] and [`LaneTree`], and the batch API `forward_kinematics_batch`,
//! `spatial_jacobian_batch`, `frame_poses_batch` and
//! `frame_spatial_jacobians_batch`, dispatched at run time to AVX2 or
//! AVX-512 where the CPU has them, and its structure-of-arrays form
//! `forward_kinematics_blocks` ... over `ThetaBlock`s, `PoseBlock`s and
//! `JacobianBlock`s), `rayon` (the batch API over threads),
//! `urdf` (with `std`: chains and trees read from a URDF at run time by the
//! derive's reader, the `screwgen-urdf` crate; errors are `UrdfError`).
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
// Nested `if let`s, as in the workspace's edition-2021 crates (this crate is
// 2024 for its merged doctests, where clippy would ask for let chains).
#![allow(clippy::collapsible_if)]

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!(
    "screwgen needs sin/cos: enable the `std` feature (on by default) or, without std, the `libm` feature"
);

// Lets the derive's `::screwgen::...` paths resolve inside this crate's own tests and doctests.
extern crate self as screwgen;

pub use nalgebra;

mod analysis;
#[cfg(feature = "simd")]
pub mod batch;
mod chain;
mod dynamics;
mod geometry;
mod io;
mod scalar;
#[cfg(test)]
mod test_util;

pub use analysis::analytic_ik::refine::{refined, NearKind, NearRelation, REFINE_STEPS};
pub use analysis::analytic_ik::solutions::{Branch, IkSolutionEntry, IkSolutions, MAX_SOLUTIONS};
pub use analysis::analytic_ik::AnalyticIk;
pub use analysis::error::{IkError, JacobianError, RepresentationSingularity};
#[cfg(feature = "std")]
pub use analysis::ik::DynIkSolution;
pub use analysis::ik::{solve_ik, IkMethod, IkOptions, IkSolution, IkSolutionOf, IkStatus};
pub use analysis::inverse_velocity::{
    damped_inverse_velocity, inverse_velocity, redundant_inverse_velocity,
    scale_to_velocity_limits, DampedVelocity, DampedVelocityOf, Damping, LimitedVelocity,
    LimitedVelocityOf,
};
#[cfg(feature = "std")]
pub use analysis::inverse_velocity::{DynDampedVelocity, DynLimitedVelocity};
pub use analysis::orientation::{
    analytic_jacobian, quaternion_jacobian, AnalyticJacobian, OrientationCoordinates,
    QuaternionJacobian,
};
pub use analysis::statics::{joint_torques, wrench_from_joint_torques};
#[cfg(feature = "std")]
pub use analysis::svd::{DynJacobianSvd, DynLostDirections};
pub use analysis::svd::{JacobianSvd, JacobianSvdOf, LostDirections, LostDirectionsOf};
pub use analysis::velocity::{body_twist_from_poses, point_velocity, spatial_twist_from_poses};
#[cfg(feature = "simd")]
pub use batch::blocks::{
    forward_kinematics_blocks, forward_kinematics_blocks_with, frame_poses_blocks,
    frame_poses_blocks_with, frame_spatial_jacobians_blocks, frame_spatial_jacobians_blocks_with,
    spatial_jacobian_blocks, spatial_jacobian_blocks_with, JacobianBlock, PoseBlock, ThetaBlock,
    BLOCK_LANES,
};
#[cfg(feature = "simd")]
pub use batch::configurations::{
    forward_kinematics_batch, forward_kinematics_batch_with, frame_poses_batch,
    frame_poses_batch_with, frame_spatial_jacobians_batch, frame_spatial_jacobians_batch_with,
    spatial_jacobian_batch, spatial_jacobian_batch_with,
};
#[cfg(feature = "rayon")]
pub use batch::parallel::{
    forward_kinematics_batch_par, forward_kinematics_blocks_par, frame_poses_batch_par,
    frame_poses_blocks_par, frame_spatial_jacobians_batch_par, frame_spatial_jacobians_blocks_par,
    spatial_jacobian_batch_par, spatial_jacobian_blocks_par,
};
#[cfg(feature = "simd")]
pub use chain::error::BatchLengthError;
pub use chain::error::{ChainError, TreeError};
#[cfg(feature = "std")]
pub use chain::error::{DofError, ThetaLengthError};
pub use chain::joint::{Joint, JointKind};
pub use chain::lanes::lane_chain::{LaneChain, LanePose};
pub use chain::lanes::lane_tree::{FramePoses, JacobianColumns, LaneTree};
pub use chain::serial::chain_trait::{Chain, PoseAndJacobians};
pub use chain::serial::derivatives::PointAcceleration;
#[cfg(feature = "std")]
pub use chain::serial::dyn_chain::DynChain;
pub use chain::serial::poe::PoeChain;
pub use chain::serial::point_jacobian::{
    hybrid_jacobian_from_spatial, point_jacobian_from_spatial,
};
pub use chain::tree::buffer::{KinematicsBuffer, PosesAndSpatialBuffer, TreeBuffer};
#[cfg(feature = "std")]
pub use chain::tree::dyn_tree::{DynTree, DynTreeScratch};
pub use chain::tree::poe_tree::{Mimic, PoeTree, TreeFrame, TreeJoint};
pub use chain::tree::tree_trait::{FrameChain, Tree};
pub use dynamics::error::DynamicsError;
#[cfg(feature = "std")]
pub use dynamics::identification::BaseParameters;
pub use dynamics::regressor::{armature_regressor, Regressor};
pub use dynamics::traits::Dynamics;
pub use geometry::bracket::{se3_ad, se3_bracket};
pub use geometry::error::PoseError;
pub use geometry::inertia::Inertial;
pub use geometry::se3::Se3;
pub use geometry::so3::{so3_exp, so3_hat, so3_log, so3_vee};
pub use geometry::twist::{se3_hat, se3_vee, Twist, Wrench};
pub use scalar::real::Real;
#[cfg(feature = "simd")]
pub use scalar::simd_level::SimdLevel;
pub use scalar::simd_real::SimdReal;
/// What is wrong with a URDF read at run time (the `urdf` feature): every
/// problem, each with its line and column, as the derive reports them.
#[cfg(feature = "urdf")]
pub use screwgen_urdf::UrdfError;

#[cfg(feature = "derive")]
pub use screwgen_macros::Kinematics;

/// The guide's chapters, each example a doctest (`docs/guide/`).
#[doc(hidden)]
pub mod guide;

/// Items the generated code names. Not public API: no stability promise.
#[doc(hidden)]
pub mod __private {
    pub use crate::__simd_lanes as simd_lanes;
    pub use crate::analysis::analytic_ik::classes::{
        holding_joint, spherical_wrist, three_parallel, with_held_joint, Shoulder,
    };
    pub use crate::analysis::analytic_ik::general::general_search;
    pub use crate::analysis::analytic_ik::kernels::{
        DistanceConstants, ElbowConstants, HeightConstants, ShoulderConstants,
        SphericalWristConstants, ThreeParallelConstants, Turned,
    };
    pub use crate::analysis::analytic_ik::refine::{refined, NearKind, NearRelation};
    pub use crate::analysis::analytic_ik::reversed::{reversed_chain, reversed_solutions};
    pub use crate::analysis::analytic_ik::search::{held_solutions, two_intersecting_search};
    pub use crate::analysis::analytic_ik::solutions::{HeldJoint, IkSolutions};
    pub use crate::analysis::analytic_ik::AnalyticIk;
    pub use crate::chain::error::{ChainError, TreeError};
    pub use crate::chain::joint::Joint;
    pub use crate::chain::lanes::lane_chain::{LaneChain, LanePose};
    pub use crate::chain::lanes::lane_tree::{FramePoses, JacobianColumns, LaneTree};
    pub use crate::chain::serial::chain_trait::{Chain, PoseAndJacobians};
    pub use crate::chain::serial::derivatives::PointAcceleration;
    pub use crate::chain::serial::poe::PoeChain;
    pub use crate::chain::tree::buffer::{KinematicsBuffer, PosesAndSpatialBuffer};
    pub use crate::chain::tree::poe_tree::{Mimic, PoeTree, TreeFrame, TreeJoint};
    pub use crate::chain::tree::tree_trait::{FrameChain, Tree};
    /// A generated `f64` tree's `Tree` methods: the dispatchers of
    /// `chain/tree/one_configuration.rs`.
    pub mod one_configuration {
        pub use crate::chain::tree::one_configuration::{
            frame_body_jacobians, frame_body_jacobians_on, frame_kinematics, frame_kinematics_into,
            frame_kinematics_into_on, frame_kinematics_on, frame_poses,
            frame_poses_and_spatial_jacobians, frame_poses_and_spatial_jacobians_into,
            frame_poses_and_spatial_jacobians_into_on, frame_poses_and_spatial_jacobians_on,
            frame_poses_on, frame_spatial_jacobians, frame_spatial_jacobians_on, Path, TreeBodies,
        };
    }
    pub use crate::dynamics::error::DynamicsError;
    pub use crate::dynamics::regressor::Regressor;
    pub use crate::dynamics::traits::Dynamics;
    pub use crate::geometry::inertia::Inertial;
    pub use crate::geometry::se3::Se3;
    pub use crate::geometry::twist::Twist;
    pub use crate::scalar::real::Real;
    pub use crate::scalar::simd_real::SimdReal;
    #[cfg(all(feature = "simd", any(target_arch = "x86", target_arch = "x86_64")))]
    pub use crate::scalar::sin_cos_many::LaneTrig;
    pub use crate::scalar::sin_cos_many::{
        lanes_in_one_configuration, whole_body_in_avx512, DetectedTrig, ScalarTrig, SinCosMany,
    };
    pub use nalgebra::convert;
    pub use nalgebra::{ArrayStorage, Matrix3, Matrix6, SMatrix, Vector3, Vector6};
}

/// The generated `impl LaneChain<N>`, kept: screwgen has its `simd` feature
/// (the user's crate cannot see screwgen's features, so the gate is here).
#[cfg(feature = "simd")]
#[doc(hidden)]
#[macro_export]
macro_rules! __simd_lanes {
    ($($items:tt)*) => { $($items)* };
}

/// The generated `impl LaneChain<N>`, dropped: screwgen is built without its
/// `simd` feature.
#[cfg(not(feature = "simd"))]
#[doc(hidden)]
#[macro_export]
macro_rules! __simd_lanes {
    ($($items:tt)*) => {};
}
