//! The analysis layer's errors: why a Jacobian could not be used, and why
//! inverse kinematics could not start.

use core::fmt;

use crate::analysis::orientation::OrientationCoordinates;
use crate::geometry::error::PoseError;

/// Why a Jacobian could not be decomposed, inverted or used: returned by
/// [`JacobianSvd::new`](crate::JacobianSvd::new), the statics ([`wrench_from_joint_torques`]) and the
/// inverse velocity kinematics ([`inverse_velocity`],
/// [`damped_inverse_velocity`], [`redundant_inverse_velocity`]).
///
/// Values are given as `f64` whatever the scalar type.
///
/// [`wrench_from_joint_torques`]: crate::wrench_from_joint_torques
/// [`inverse_velocity`]: crate::inverse_velocity
/// [`damped_inverse_velocity`]: crate::damped_inverse_velocity
/// [`redundant_inverse_velocity`]: crate::redundant_inverse_velocity
///
/// # Example
///
/// ```
/// use screwgen::{inverse_velocity, JacobianError};
/// use screwgen::nalgebra::{Matrix2, Vector2};
///
/// // The planar arm's coordinate Jacobian at θ2 = 0 (stretched out): singular.
/// let jacobian = Matrix2::new(0.0, 0.0, 1.5, 0.5);
/// let error = inverse_velocity(&jacobian, &Vector2::new(1.0, 0.0)).unwrap_err();
/// assert!(matches!(error, JacobianError::Singular { .. }));
/// assert!(error.to_string().starts_with("the jacobian is singular"));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum JacobianError {
    /// An entry of the Jacobian is NaN or infinite (for example because θ
    /// was).
    NotFinite {
        /// Its row, from 0.
        row: usize,
        /// Its column (the joint), from 0.
        column: usize,
        /// The value found.
        value: f64,
    },
    /// An entry of another input (the twist, the torques, a null-space
    /// velocity) is NaN or infinite.
    NotFiniteInput {
        /// What it is: `"twist"`, `"torques"` or `"null-space velocity"`.
        name: &'static str,
        /// The entry, from 0.
        index: usize,
        /// The value found.
        value: f64,
    },
    /// The exact inverse J⁻¹ was asked of a Jacobian that is not square.
    NotSquare {
        /// Rows of the Jacobian.
        rows: usize,
        /// Columns (joints) of the Jacobian.
        columns: usize,
    },
    /// The Jacobian is singular: its smallest singular value (of the first
    /// min(rows, columns)) is at most the tolerance.
    Singular {
        /// The smallest singular value.
        smallest_singular_value: f64,
        /// The tolerance it does not exceed.
        tolerance: f64,
    },
    /// The Jacobi iteration did not converge (it always does on finite
    /// input; this bounds the time spent if it does not).
    NoConvergence {
        /// The sweeps taken.
        sweeps: usize,
    },
    /// A parameter (a tolerance or a damping setting) is negative or not
    /// finite.
    InvalidParameter {
        /// Its name.
        name: &'static str,
        /// The value found.
        value: f64,
    },
    /// A parameter that must be positive (a velocity limit) is 0, negative
    /// or NaN.
    NotPositive {
        /// Its name.
        name: &'static str,
        /// The value found.
        value: f64,
    },
    /// The result has an entry beyond the largest finite value of the
    /// scalar (finite input, as a twist of 1e308 through a Jacobian with
    /// entries above 1): the solves scale internally, so this is reported
    /// only when the exact answer itself is out of range.
    NotRepresentable {
        /// What was computed (`"joint velocity"`, `"wrench"`, …).
        name: &'static str,
        /// The first such entry.
        index: usize,
    },
    /// An input of sizes known only at run time (a `DVector`, a slice) has
    /// not one entry per joint (or per row).
    WrongLength {
        /// What was given (`"velocity limits"`, …).
        name: &'static str,
        /// The entries needed.
        expected: usize,
        /// The entries given.
        found: usize,
    },
}

impl fmt::Display for JacobianError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            JacobianError::NotFinite { row, column, value } => write!(
                f,
                "jacobian entry ({row}, {column}) must be finite, found {value}"
            ),
            JacobianError::NotFiniteInput { name, index, value } => {
                write!(f, "{name} entry {index} must be finite, found {value}")
            }
            JacobianError::NotSquare { rows, columns } => write!(
                f,
                "the exact inverse needs a square jacobian, found {rows} x {columns} \
                 (use least squares or damped least squares)"
            ),
            JacobianError::Singular {
                smallest_singular_value,
                tolerance,
            } => write!(
                f,
                "the jacobian is singular: its smallest singular value {smallest_singular_value:e} \
                 is at most the tolerance {tolerance:e}"
            ),
            JacobianError::NoConvergence { sweeps } => write!(
                f,
                "the singular value decomposition did not converge in {sweeps} sweeps"
            ),
            JacobianError::InvalidParameter { name, value } => {
                write!(f, "{name} must be finite and not negative, found {value}")
            }
            JacobianError::NotPositive { name, value } => {
                write!(f, "{name} must be positive, found {value}")
            }
            JacobianError::NotRepresentable { name, index } => write!(
                f,
                "{name} entry {index} is out of the range of the scalar type (it overflows)"
            ),
            JacobianError::WrongLength {
                name,
                expected,
                found,
            } => write!(f, "{name}: expected {expected} entries, found {found}"),
        }
    }
}

impl core::error::Error for JacobianError {}

/// Why [`solve_ik`](crate::solve_ik) (or `DynChain::solve_ik`) could not
/// start: its input is invalid.
/// (Not converging is not an error: see [`IkStatus`](crate::IkStatus).)
///
/// # Example
///
/// ```
/// use screwgen::{solve_ik, IkError, IkOptions, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::Vector3;
///
/// let slide = PoeChain::new([Joint::prismatic(Vector3::x())], Se3::identity())?;
/// let error = solve_ik(&slide, &Se3::identity(), &[f64::NAN], &IkOptions::default()).unwrap_err();
/// assert_eq!(error, IkError::NotFiniteInitialGuess { index: 0, value: f64::NAN });
/// assert_eq!(error.to_string(), "initial guess entry 0 (joint 1) must be finite, found NaN");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug)]
#[non_exhaustive]
pub enum IkError {
    /// The target is not a pose: a NaN or infinite entry, or a rotation that
    /// is not orthonormal with determinant +1.
    Target(PoseError),
    /// An entry of the initial guess θ_0 is NaN or infinite.
    NotFiniteInitialGuess {
        /// The joint, from 0.
        index: usize,
        /// The value found.
        value: f64,
    },
    /// The initial guess has not one value per joint (only a
    /// [`DynChain`](crate::DynChain)'s, whose joint count is known at run
    /// time, can).
    InitialGuessLength {
        /// The degrees of freedom, `dof()`.
        expected: usize,
        /// The values given.
        found: usize,
    },
    /// [`Chain::joint_limits`](crate::Chain::joint_limits) gave limits that are NaN or not ordered.
    InvalidLimits {
        /// The joint, from 0.
        index: usize,
        /// The lower limit found.
        lower: f64,
        /// The upper limit found.
        upper: f64,
    },
    /// An option is out of range: a tolerance negative or NaN.
    InvalidOption {
        /// The option's name.
        name: &'static str,
        /// The value found.
        value: f64,
    },
}

impl PartialEq for IkError {
    /// Equal when the variants and their values are (NaN equal to NaN, so
    /// that errors about NaN compare as expected).
    fn eq(&self, other: &Self) -> bool {
        let same = |a: f64, b: f64| a == b || (a.is_nan() && b.is_nan());
        match (*self, *other) {
            (IkError::Target(a), IkError::Target(b)) => a == b,
            (
                IkError::NotFiniteInitialGuess { index, value },
                IkError::NotFiniteInitialGuess { index: i, value: v },
            ) => index == i && same(value, v),
            (
                IkError::InvalidLimits {
                    index,
                    lower,
                    upper,
                },
                IkError::InvalidLimits {
                    index: i,
                    lower: l,
                    upper: u,
                },
            ) => index == i && same(lower, l) && same(upper, u),
            (
                IkError::InitialGuessLength { expected, found },
                IkError::InitialGuessLength {
                    expected: e,
                    found: f,
                },
            ) => expected == e && found == f,
            (
                IkError::InvalidOption { name, value },
                IkError::InvalidOption { name: n, value: v },
            ) => name == n && same(value, v),
            _ => false,
        }
    }
}

impl fmt::Display for IkError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            IkError::Target(error) => write!(f, "target is not a pose: {error}"),
            IkError::NotFiniteInitialGuess { index, value } => write!(
                f,
                "initial guess entry {index} (joint {}) must be finite, found {value}",
                index + 1
            ),
            IkError::InitialGuessLength { expected, found } => write!(
                f,
                "initial guess has {found} values, expected {expected} (one per degree of freedom)"
            ),
            IkError::InvalidLimits {
                index,
                lower,
                upper,
            } => write!(
                f,
                "joint {}: limits must be ordered lower <= upper and not NaN, found [{lower}, {upper}]",
                index + 1
            ),
            IkError::InvalidOption { name, value } => {
                write!(f, "option {name} must be a non-negative number, found {value}")
            }
        }
    }
}

impl core::error::Error for IkError {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match self {
            IkError::Target(error) => Some(error),
            _ => None,
        }
    }
}

/// An orientation representation is singular at the current pose: E(φ),
/// which maps the representation's rates to the angular velocity
/// (ω = E(φ) φ̇), has |det E(φ)| ≤ √ε, so J_a = blockdiag(I, E(φ)⁻¹) J_h
/// does not exist there (gimbal lock for Euler angles). Returned by
/// [`analytic_jacobian`](crate::analytic_jacobian).
///
/// # Example
///
/// ```
/// use screwgen::{analytic_jacobian, Chain, Joint, OrientationCoordinates, PoeChain, Se3};
/// use screwgen::nalgebra::Vector3;
///
/// // ZYZ Euler angles at the identity: the two z rotations are one.
/// let arm = PoeChain::new([Joint::revolute(Vector3::x(), Vector3::zeros())], Se3::identity())?;
/// let error = analytic_jacobian(&arm, &[0.0], OrientationCoordinates::EulerZyz).unwrap_err();
/// assert_eq!(error.coordinates, OrientationCoordinates::EulerZyz);
/// assert!(error.to_string().starts_with("euler angles zyz are singular"));
/// # Ok::<(), screwgen::ChainError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RepresentationSingularity {
    /// The representation.
    pub coordinates: OrientationCoordinates,
    /// det E(φ), as `f64` whatever the scalar type.
    pub determinant: f64,
}

impl fmt::Display for RepresentationSingularity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} are singular at this pose: det E = {:e}",
            self.coordinates, self.determinant
        )
    }
}

impl core::error::Error for RepresentationSingularity {}
