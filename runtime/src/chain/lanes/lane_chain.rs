//! Chains evaluated in SIMD lanes: many configurations per call.
//!
//! A lane type (simba's `WideF64x4` holds four `f64`, `WideF32x8` eight `f32`)
//! computes the same straight-line code for several configurations at once.
//! `#[derive(Kinematics)]` implements [`LaneChain`] for every robot with code
//! generic over any [`SimdReal`]; with the `simd` feature, the lane types of
//! simba implement [`SimdReal`], and [`forward_kinematics_batch`] and
//! [`spatial_jacobian_batch`] pack slices of configurations into lanes of the
//! widest instruction set the CPU runs for you.

use nalgebra::{Matrix3, SMatrix, Scalar, Vector3};

use crate::scalar::simd_real::SimdReal;

/// A pose computed in lanes: rotation R and translation p of each lane's g_e.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LanePose<T: Scalar> {
    /// R, 3 x 3.
    pub rotation: Matrix3<T>,
    /// p.
    pub translation: Vector3<T>,
}

/// A chain that evaluates in SIMD lanes, one configuration per lane.
///
/// Implemented by `#[derive(Kinematics)]` with the same straight-line code as
/// its [`Chain`](crate::Chain) impl, generic over the lane type.
///
/// # Example
///
/// The derive emits this impl when screwgen has its `simd` feature (the
/// example runs only then).
///
#[cfg_attr(feature = "simd", doc = "```")]
#[cfg_attr(not(feature = "simd"), doc = "```ignore")]
/// use screwgen::{Chain, Kinematics, LaneChain};
///
/// #[derive(Kinematics)]
/// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), g0(translation = [1, 0, 0]))]
/// struct Link;
///
/// // f64 is a lane type of width one.
/// let pose = Link.forward_kinematics_lanes(&[0.5f64]);
/// assert_eq!(pose.translation, Link.forward_kinematics(&[0.5]).translation);
/// ```
pub trait LaneChain<const N: usize> {
    /// g_e(θ) in every lane.
    fn forward_kinematics_lanes<T: SimdReal>(&self, theta: &[T; N]) -> LanePose<T>;
    /// J^s(θ) in every lane, 6 x N, rows [v; ω].
    fn spatial_jacobian_lanes<T: SimdReal>(&self, theta: &[T; N]) -> SMatrix<T, 6, N>;
    /// J^b(θ) in every lane, 6 x N, rows [v; ω].
    fn body_jacobian_lanes<T: SimdReal>(&self, theta: &[T; N]) -> SMatrix<T, 6, N>;
}
