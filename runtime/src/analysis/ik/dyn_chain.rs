//! [`solve_ik`](super::solve_ik) for a [`DynChain`], whose joint count is
//! known only at run time: the same solver on `DVector`s.

use std::vec::Vec;

use nalgebra::DVector;

use super::{check_initial_guess_length, solve, IkOptions, IkSolutionOf};
use crate::analysis::error::IkError;
use crate::chain::serial::dyn_chain::DynChain;
use crate::geometry::se3::Se3;
use crate::scalar::real::Real;

/// The result of [`DynChain::solve_ik`]: [`IkSolutionOf`] with the joint
/// values in a `Vec` of [`DynChain::dof`] values.
///
/// # Example
///
/// ```
/// use screwgen::{DynChain, DynIkSolution, IkOptions, Joint, Se3};
/// use screwgen::nalgebra::Vector3;
///
/// let slides = DynChain::new(vec![Joint::prismatic(Vector3::x()); 2], Se3::identity())?;
/// let target = slides.forward_kinematics(&[0.25, 0.5]);
/// let solution: DynIkSolution<f64> = slides.solve_ik(&target, &[0.0, 0.0], &IkOptions::default())?;
/// assert_eq!(solution.theta.len(), 2);
/// assert!((solution.theta[0] + solution.theta[1] - 0.75).abs() <= 1e-6);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub type DynIkSolution<T> = IkSolutionOf<T, Vec<T>>;

impl<T: Real> DynChain<T> {
    /// Joint values θ with g_e(θ) = `target`, from `initial_guess`:
    /// [`solve_ik`](crate::solve_ik) for a chain whose joint count is known
    /// only at run time, the same solver with the same options, restarts,
    /// joint limits ([`DynChain::joint_limits`]) and statuses. From the same
    /// guess, with the same options, a `DynChain` and the
    /// [`PoeChain`](crate::PoeChain) it was made from give the same answer.
    ///
    /// Each iteration allocates its Jacobian and a few vectors of
    /// [`DynChain::dof`] values.
    ///
    /// # Errors
    ///
    /// [`IkError::InitialGuessLength`] if `initial_guess` has not
    /// [`DynChain::dof`] values; then those of [`solve_ik`](crate::solve_ik)
    /// (invalid input only). Whether it converged is in
    /// [`IkSolutionOf::status`].
    ///
    /// # Example
    ///
    /// A 30-joint snake, solved for the pose of a known configuration from
    /// the straight one:
    ///
    /// ```
    /// use screwgen::{DynChain, IkError, IkOptions, Joint, Se3};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let joints = (0..30)
    ///     .map(|i| {
    ///         let axis = if i % 2 == 0 { Vector3::z() } else { Vector3::y() };
    ///         Joint::revolute(axis, Vector3::new(0.1 * i as f64, 0.0, 0.0))
    ///     })
    ///     .collect();
    /// let snake = DynChain::new(joints, Se3::from_parts(Matrix3::identity(), Vector3::x() * 3.0))?;
    /// let known: Vec<f64> = (0..30).map(|i| 0.05 * (i as f64).sin()).collect();
    /// let target = snake.forward_kinematics(&known);
    /// let solution = snake.solve_ik(&target, &[0.0; 30], &IkOptions::default())?;
    /// assert!(solution.status.is_converged(), "{}", solution.status);
    /// let reached = snake.forward_kinematics(&solution.theta);
    /// assert!((reached.translation - target.translation).norm() <= 1e-6);
    ///
    /// assert_eq!(
    ///     snake.solve_ik(&target, &[0.0; 6], &IkOptions::default()),
    ///     Err(IkError::InitialGuessLength { expected: 30, found: 6 })
    /// );
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn solve_ik(
        &self,
        target: &Se3<T>,
        initial_guess: &[T],
        options: &IkOptions<T>,
    ) -> Result<DynIkSolution<T>, IkError> {
        check_initial_guess_length(initial_guess, self.dof())?;
        let initial_guess = DVector::from_column_slice(initial_guess);
        let solution = solve(self, target, &initial_guess, &self.joint_limits(), options)?;
        Ok(solution.map_theta(|theta| theta.data.into()))
    }
}
