//! Why forward dynamics has no answer.

use core::fmt;

/// Why [`Dynamics::forward_dynamics`](crate::Dynamics::forward_dynamics)
/// returned no θ̈.
///
/// # Example
///
/// ```
/// use screwgen::DynamicsError;
///
/// let error = DynamicsError::SingularMassMatrix { index: 2 };
/// assert_eq!(
///     error.to_string(),
///     "the mass matrix is singular at joint 3: nothing with mass (or armature) moves with it"
/// );
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum DynamicsError {
    /// M(θ) is singular (not positive definite to working precision): the
    /// pivot of joint `index` (from 0) in its Cholesky factorization
    /// vanished, so no mass and no armature moves with that joint, or the
    /// chain's inertials give it no inertia about that axis.
    SingularMassMatrix {
        /// The joint's index, from 0.
        index: usize,
    },
}

impl fmt::Display for DynamicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            DynamicsError::SingularMassMatrix { index } => write!(
                f,
                "the mass matrix is singular at joint {}: nothing with mass (or armature) moves with it",
                index + 1
            ),
        }
    }
}

impl core::error::Error for DynamicsError {}
