//! The interface every chain with inertials implements.

use nalgebra::{SMatrix, SVector, Vector3};

use crate::chain::serial::chain_trait::Chain;
use crate::dynamics::error::DynamicsError;

/// The rigid-body dynamics of a chain whose joints carry inertials:
///
/// τ = M(θ) θ̈ + C(θ, θ̇) θ̇ + g(θ).
///
/// Each joint moves one rigid body (its [`Inertial`](crate::Inertial): every
/// link fixed behind it merged, all in the base frame at θ = 0). `gravity`
/// is the acceleration of gravity in the base frame, e.g. `[0, 0, −9.81]`
/// m/s². τ is N·m for revolute and helical joints and N for prismatic ones.
/// An armature a_i adds a_i θ̈_i to τ_i (and a_i to M's diagonal).
///
/// External forces combine with the statics: a wrench F^s applied at the
/// tool (base-frame coordinates, [f; m]) is balanced by the joint torques
/// J^sᵀ F^s ([`joint_torques`](crate::joint_torques)), which add to τ.
///
/// Implemented by `#[derive(Kinematics)]` with the `dynamics` key (as
/// straight-line code) and by the run-time evaluators.
pub trait Dynamics<const N: usize>: Chain<N> {
    /// τ = M(θ) θ̈ + C(θ, θ̇) θ̇ + g(θ) (recursive Newton–Euler).
    fn inverse_dynamics(
        &self,
        theta: &[Self::Scalar; N],
        theta_dot: &[Self::Scalar; N],
        theta_ddot: &[Self::Scalar; N],
        gravity: &Vector3<Self::Scalar>,
    ) -> SVector<Self::Scalar, N>;

    /// M(θ), full and symmetric.
    fn mass_matrix(&self, theta: &[Self::Scalar; N]) -> SMatrix<Self::Scalar, N, N>;

    /// g(θ): the torques that hold the arm still.
    fn gravity_torques(
        &self,
        theta: &[Self::Scalar; N],
        gravity: &Vector3<Self::Scalar>,
    ) -> SVector<Self::Scalar, N>;

    /// C(θ, θ̇) θ̇ + g(θ).
    fn bias_torques(
        &self,
        theta: &[Self::Scalar; N],
        theta_dot: &[Self::Scalar; N],
        gravity: &Vector3<Self::Scalar>,
    ) -> SVector<Self::Scalar, N>;

    /// θ̈ = M⁻¹ (τ − C θ̇ − g); Err where M is singular (massless links),
    /// never NaN.
    ///
    /// # Errors
    ///
    /// [`DynamicsError::SingularMassMatrix`] where M(θ) is not positive
    /// definite.
    fn forward_dynamics(
        &self,
        theta: &[Self::Scalar; N],
        theta_dot: &[Self::Scalar; N],
        tau: &[Self::Scalar; N],
        gravity: &Vector3<Self::Scalar>,
    ) -> Result<SVector<Self::Scalar, N>, DynamicsError>;
}
