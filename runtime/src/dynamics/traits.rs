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
/// **Which mass counts**: every link whose pose depends on one of the
/// chain's joints. Links attached through fixed joints are merged into the
/// body they ride on (parallel-axis theorem); movable joints that are not
/// part of the chain are held at zero, so a gripper's fingers count as
/// rigid mass at their zero position, and an arm cut out of a humanoid
/// carries its hand but not the other arm (what Pinocchio's
/// `buildReducedModel` does). The base and what is fixed to it do not
/// move and do not count. A link without `<inertial>` is massless; a chain
/// whose last joint moves no mass (and has no armature) has a singular
/// M, which [`forward_dynamics`](Self::forward_dynamics) reports.
///
/// The algorithms (run-time evaluators): recursive Newton–Euler with every
/// quantity in the base frame (spatial twists and wrenches, gravity as the
/// base accelerating at −g) for τ, g and the bias; the composite-rigid-body
/// algorithm for M; a Cholesky factorization of M for θ̈.
///
/// # Example
///
/// ```
/// use screwgen::{Dynamics, Inertial, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// // A 1 kg point mass on a vertical slide: holding it takes m g upwards.
/// let carriage = Inertial::new(1.0_f64, Vector3::zeros(), Matrix3::zeros());
/// let lift = PoeChain::new([Joint::prismatic(Vector3::z()).with_inertial(carriage)], Se3::identity())?;
/// let g = lift.gravity_torques(&[0.0], &Vector3::new(0.0, 0.0, -9.81));
/// assert!((g[0] - 9.81).abs() < 1e-15);
/// # Ok::<(), screwgen::ChainError>(())
/// ```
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
