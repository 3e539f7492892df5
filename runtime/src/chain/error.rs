//! The chain layer's errors: what can be wrong with a chain given at run time.

use core::fmt;

use crate::geometry::error::PoseError;

/// Why [`PoeChain::new`](crate::PoeChain::new) (or deserializing a
/// [`PoeChain`](crate::PoeChain)) rejected a chain.
///
/// `index` is the joint's index in the `joints` array and in θ, from 0;
/// messages number joints from 1 (ξ_1 ... ξ_N, and the derive's messages and
/// default names `joint_1` ...), so index 1 reads "joint 2". Keys are
/// those of the chain description: `omega` (axis of a revolute or helical
/// joint), `q` (point on that axis), `v` (direction of a prismatic joint),
/// `pitch`, `limits`, and `g0` for the home pose. Values are given as `f64`
/// whatever the scalar type; the tolerance is `1e-9` for `f64` and `1e-5` for
/// `f32`.
///
/// # Example
///
/// ```
/// use screwgen::{ChainError, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::Vector3;
///
/// let joints = [
///     Joint::revolute(Vector3::z(), Vector3::zeros()),
///     Joint::revolute(Vector3::new(0.0, 0.0, 2.0), Vector3::x()),
/// ];
/// let error = PoeChain::new(joints, Se3::identity()).unwrap_err();
/// assert!(matches!(error, ChainError::NotUnit { index: 1, key: "omega", .. }));
/// assert_eq!(
///     error.to_string(),
///     "joint 2: omega must be a unit vector, found norm 2 (tolerance 0.000000001)"
/// );
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum ChainError {
    /// A joint's axis (`omega`) or direction (`v`) is not a unit vector.
    NotUnit {
        /// The joint's index, from 0.
        index: usize,
        /// `"omega"` or `"v"`.
        key: &'static str,
        /// The norm found.
        norm: f64,
        /// The tolerance on |norm − 1| it exceeds.
        tolerance: f64,
    },
    /// A joint value is NaN or infinite.
    NotFinite {
        /// The joint's index, from 0.
        index: usize,
        /// `"omega"`, `"q"`, `"v"`, `"pitch"` or `"limits"`.
        key: &'static str,
        /// The first non-finite value found.
        value: f64,
    },
    /// A joint's limits are not ordered lower ≤ upper.
    InvalidLimits {
        /// The joint's index, from 0.
        index: usize,
        /// The lower limit found.
        lower: f64,
        /// The upper limit found.
        upper: f64,
    },
    /// A joint's velocity or effort limit is zero or negative (a bound on
    /// a magnitude; leave it out for unbounded).
    NonPositiveLimit {
        /// The joint's index, from 0.
        index: usize,
        /// `"velocity_limit"` or `"effort_limit"`.
        key: &'static str,
        /// The value found.
        value: f64,
    },
    /// The home pose g0 is not a proper rigid transformation.
    HomePose(PoseError),
    /// A joint's body has a negative mass (non-finite values are
    /// [`ChainError::NotFinite`] with key `"mass"`, `"com"` or
    /// `"inertia"`).
    NegativeMass {
        /// The joint's index, from 0.
        index: usize,
        /// The mass found.
        mass: f64,
    },
    /// A joint's body has an inertia no rigid body has: `reason` is
    /// `"is not symmetric"`, `"is not positive semi-definite"`,
    /// `"breaks the triangle inequality"` (principal moments
    /// I₁ + I₂ < I₃) or `"is not zero on a massless body"`; the same rules
    /// as the URDF reader's (`screwgen_urdf::rules::inertia_problem`),
    /// within a tolerance of 1e-6 (1e-5 for `f32`) of the trace.
    InvalidInertia {
        /// The joint's index, from 0.
        index: usize,
        /// What is wrong.
        reason: &'static str,
        /// The principal moments found, smallest first.
        principal_moments: [f64; 3],
    },
    /// A joint's armature (reflected rotor inertia) is negative.
    NegativeArmature {
        /// The joint's index, from 0.
        index: usize,
        /// The armature found.
        armature: f64,
    },
}

impl fmt::Display for ChainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ChainError::NotUnit {
                index,
                key,
                norm,
                tolerance,
            } => write!(
                f,
                "joint {}: {key} must be a unit vector, found norm {norm} (tolerance {tolerance})",
                index + 1
            ),
            ChainError::NotFinite { index, key, value } => {
                write!(
                    f,
                    "joint {}: {key} must be finite, found {value}",
                    index + 1
                )
            }
            ChainError::InvalidLimits {
                index,
                lower,
                upper,
            } => write!(
                f,
                "joint {}: limits must satisfy lower <= upper, found [{lower}, {upper}]",
                index + 1
            ),
            ChainError::NonPositiveLimit { index, key, value } => write!(
                f,
                "joint {}: {key} must be positive (leave it out for unbounded), found {value}",
                index + 1
            ),
            ChainError::HomePose(error) => write!(f, "g0: {error}"),
            ChainError::NegativeMass { index, mass } => {
                write!(f, "joint {}: mass must be >= 0, found {mass}", index + 1)
            }
            ChainError::InvalidInertia {
                index,
                reason,
                principal_moments: [a, b, c],
            } => write!(
                f,
                "joint {}: inertia {reason}, found principal moments [{a}, {b}, {c}]",
                index + 1
            ),
            ChainError::NegativeArmature { index, armature } => write!(
                f,
                "joint {}: armature must be >= 0, found {armature}",
                index + 1
            ),
        }
    }
}

impl core::error::Error for ChainError {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match self {
            ChainError::HomePose(error) => Some(error),
            _ => None,
        }
    }
}

impl From<PoseError> for ChainError {
    fn from(error: PoseError) -> Self {
        ChainError::HomePose(error)
    }
}

/// Why [`PoeTree::new`](crate::PoeTree::new) (or deserializing a
/// [`PoeTree`](crate::PoeTree)) rejected a tree.
///
/// `index` is a joint's index in the tree's `joints` array (every physical
/// joint, mimic ones included) and `frame` a frame's index in `frames`, both
/// from 0; messages number the joint or frame itself from 1, as
/// [`ChainError`] does, and print the parent or master index as given.
///
/// # Example
///
/// ```
/// use screwgen::{Joint, PoeTree, Se3, TreeError, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::Vector3;
///
/// let slide = Joint::prismatic(Vector3::x());
/// // Joint 1's parent is joint 2, which comes after it.
/// let joints = [TreeJoint::new(slide, Some(1)), TreeJoint::new(slide, None)];
/// let frames = [TreeFrame::new(Some(0), Se3::identity())];
/// let error = PoeTree::<f64, 2, 1>::new(joints, frames).unwrap_err();
/// assert_eq!(error, TreeError::ParentNotBefore { index: 0, parent: 1 });
/// assert_eq!(
///     error.to_string(),
///     "joint 1: parent 1 (an index from 0) must be an earlier joint"
/// );
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum TreeError {
    /// A joint's own values are wrong (its `index` is in `joints`).
    Joint(ChainError),
    /// A joint's parent is not an earlier joint: parents come before their
    /// children, which also rules out cycles.
    ParentNotBefore {
        /// The joint's index, from 0.
        index: usize,
        /// The parent given.
        parent: usize,
    },
    /// A mimic joint's master is itself or not a joint of the tree.
    MimicMaster {
        /// The mimic joint's index, from 0.
        index: usize,
        /// The master given.
        master: usize,
    },
    /// Following a mimic joint's masters never reaches a joint that is not
    /// a mimic: they run in a loop.
    MimicLoop {
        /// The index, from 0, of the first such joint.
        index: usize,
    },
    /// A mimic joint's multiplier or offset is NaN or infinite.
    MimicNotFinite {
        /// The mimic joint's index, from 0.
        index: usize,
        /// `"multiplier"` or `"offset"`.
        key: &'static str,
        /// The value found.
        value: f64,
    },
    /// A mimic joint's coupling to its root master, its couplings and its
    /// masters' composed (θ = multiplier θ_root + offset), is not finite
    /// though each is: multipliers of 1e200 on a mimic of a mimic.
    MimicOverflow {
        /// The index, from 0, of the first joint whose composed coupling
        /// overflows.
        index: usize,
        /// The composed multiplier.
        multiplier: f64,
        /// The composed offset.
        offset: f64,
    },
    /// The number of joints that are not mimic joints is not the tree's N.
    IndependentJoints {
        /// N, the length of θ.
        expected: usize,
        /// The joints without a mimic.
        found: usize,
    },
    /// A frame's parent is not a joint of the tree.
    FrameParent {
        /// The frame's index, from 0.
        frame: usize,
        /// The parent given.
        parent: usize,
    },
    /// A frame's home pose g0 is not a proper rigid transformation.
    FrameHomePose {
        /// The frame's index, from 0.
        frame: usize,
        /// What is wrong with it.
        error: PoseError,
    },
}

impl fmt::Display for TreeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            TreeError::Joint(error) => error.fmt(f),
            TreeError::ParentNotBefore { index, parent } => write!(
                f,
                "joint {}: parent {parent} (an index from 0) must be an earlier joint",
                index + 1
            ),
            TreeError::MimicMaster { index, master } => write!(
                f,
                "joint {}: mimic master {master} (an index from 0) is not another joint of \
                 the tree",
                index + 1
            ),
            TreeError::MimicLoop { index } => write!(
                f,
                "joint {}: its mimic masters loop back to it; a mimic follows a joint that is \
                 not one",
                index + 1
            ),
            TreeError::MimicNotFinite { index, key, value } => write!(
                f,
                "joint {}: mimic {key} must be finite, found {value}",
                index + 1
            ),
            TreeError::MimicOverflow {
                index,
                multiplier,
                offset,
            } => write!(
                f,
                "joint {}: its mimic coupling composed with its masters' overflows \
                 (θ = {multiplier:e} · θ_master + {offset:e}); the composed multiplier and \
                 offset must be finite",
                index + 1
            ),
            TreeError::IndependentJoints { expected, found } => write!(
                f,
                "expected {expected} joints that are not mimic joints (the length of theta), found {found}"
            ),
            TreeError::FrameParent { frame, parent } => write!(
                f,
                "frame {}: parent {parent} (an index from 0) is not a joint of the tree",
                frame + 1
            ),
            TreeError::FrameHomePose { frame, error } => {
                write!(f, "frame {}: g0: {error}", frame + 1)
            }
        }
    }
}

impl core::error::Error for TreeError {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match self {
            TreeError::Joint(error) => Some(error),
            TreeError::FrameHomePose { error, .. } => Some(error),
            _ => None,
        }
    }
}

impl From<ChainError> for TreeError {
    fn from(error: ChainError) -> Self {
        TreeError::Joint(error)
    }
}

#[cfg(feature = "simd")]
/// The lengths of the input and output slices of a batch differ.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BatchLengthError {
    /// Configurations given.
    pub configurations: usize,
    /// Output slots given.
    pub outputs: usize,
}

#[cfg(feature = "simd")]
impl fmt::Display for BatchLengthError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "batch of {} configurations but {} output slots",
            self.configurations, self.outputs
        )
    }
}

#[cfg(feature = "simd")]
impl core::error::Error for BatchLengthError {}

/// A θ whose length is not the number of joints (the degrees of freedom) of
/// a [`DynChain`](crate::DynChain) or [`DynTree`](crate::DynTree): what the
/// `try_` methods return where the others panic.
///
/// # Example
///
/// ```
/// use screwgen::{DynChain, Joint, Se3, ThetaLengthError};
/// use screwgen::nalgebra::Vector3;
///
/// let chain = DynChain::new(vec![Joint::prismatic(Vector3::<f64>::x()); 3], Se3::identity())?;
/// let error = chain.try_forward_kinematics(&[0.0, 0.1]).unwrap_err();
/// assert_eq!(error, ThetaLengthError { expected: 3, found: 2 });
/// assert_eq!(error.to_string(), "theta has 2 values, expected 3 (one per degree of freedom)");
/// # Ok::<(), screwgen::ChainError>(())
/// ```
#[cfg(feature = "std")]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ThetaLengthError {
    /// The degrees of freedom, `dof()`.
    pub expected: usize,
    /// The length of the θ given.
    pub found: usize,
}

#[cfg(feature = "std")]
impl ThetaLengthError {
    /// `Ok` if `theta` has `expected` values.
    #[inline]
    pub(crate) fn check<T>(theta: &[T], expected: usize) -> Result<(), Self> {
        if theta.len() == expected {
            Ok(())
        } else {
            Err(Self {
                expected,
                found: theta.len(),
            })
        }
    }

    /// Panics with this error's message unless `theta` has `expected` values.
    #[inline]
    #[track_caller]
    pub(crate) fn assert<T>(theta: &[T], expected: usize) {
        if let Err(error) = Self::check(theta, expected) {
            panic!("{error}");
        }
    }

    /// `Ok` if each of `slices` (θ, θ̇, ...) has `expected` values, else the
    /// first wrong one's error.
    #[inline]
    pub(crate) fn check_each<T>(slices: &[&[T]], expected: usize) -> Result<(), Self> {
        slices
            .iter()
            .try_for_each(|values| Self::check(values, expected))
    }

    /// [`ThetaLengthError::assert`] on each of `slices`, in order.
    #[inline]
    #[track_caller]
    pub(crate) fn assert_each<T>(slices: &[&[T]], expected: usize) {
        for values in slices {
            Self::assert(values, expected);
        }
    }
}

#[cfg(feature = "std")]
impl fmt::Display for ThetaLengthError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "theta has {} values, expected {} (one per degree of freedom)",
            self.found, self.expected
        )
    }
}

#[cfg(feature = "std")]
impl core::error::Error for ThetaLengthError {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::displayed;

    #[test]
    fn chain_errors_name_the_joint_and_key() {
        let cases: [(ChainError, &str); 4] = [
            (
                ChainError::NotUnit {
                    index: 1,
                    key: "omega",
                    norm: 2.0,
                    tolerance: 1e-5,
                },
                "joint 2: omega must be a unit vector, found norm 2 (tolerance 0.00001)",
            ),
            (
                ChainError::NotFinite {
                    index: 0,
                    key: "pitch",
                    value: f64::NEG_INFINITY,
                },
                "joint 1: pitch must be finite, found -inf",
            ),
            (
                ChainError::InvalidLimits {
                    index: 3,
                    lower: 1.0,
                    upper: -1.5,
                },
                "joint 4: limits must satisfy lower <= upper, found [1, -1.5]",
            ),
            (
                ChainError::HomePose(PoseError::Reflection { determinant: -1.0 }),
                "g0: rotation has determinant -1, expected +1 (it is a reflection)",
            ),
        ];
        for (error, expected) in cases {
            assert_eq!(displayed(&error).as_str(), expected);
        }
    }

    #[test]
    fn home_pose_error_is_the_source() {
        use core::error::Error;
        let inner = PoseError::BottomRow { found: [0.0; 4] };
        let error = ChainError::from(inner);
        let source = error.source().unwrap();
        assert_eq!(source.downcast_ref::<PoseError>(), Some(&inner));
        assert!(ChainError::InvalidLimits {
            index: 0,
            lower: 1.0,
            upper: 0.0
        }
        .source()
        .is_none());
    }
}

/// A [`DynChain`](crate::DynChain) converted to a
/// [`PoeChain`](crate::PoeChain)`<T, N>` whose `N` is not its number of
/// joints.
///
/// # Example
///
/// ```
/// use screwgen::{DofError, DynChain, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::Vector3;
///
/// let chain = DynChain::new(vec![Joint::prismatic(Vector3::<f64>::x()); 3], Se3::identity())?;
/// let error = PoeChain::<f64, 2>::try_from(&chain).unwrap_err();
/// assert_eq!(error, DofError { expected: 2, found: 3 });
/// assert_eq!(error.to_string(), "the chain has 3 joints, expected 2");
/// # Ok::<(), screwgen::ChainError>(())
/// ```
#[cfg(feature = "std")]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DofError {
    /// The `N` asked for.
    pub expected: usize,
    /// The chain's joints.
    pub found: usize,
}

#[cfg(feature = "std")]
impl fmt::Display for DofError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the chain has {} joints, expected {}",
            self.found, self.expected
        )
    }
}

#[cfg(feature = "std")]
impl core::error::Error for DofError {}
