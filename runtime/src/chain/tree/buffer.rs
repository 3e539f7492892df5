//! Outputs of a tree kept from call to call: `Tree::frame_kinematics_into`
//! and `Tree::frame_poses_and_spatial_jacobians_into` write only the
//! entries that can change.

use core::fmt;
use core::marker::PhantomData;

use nalgebra::SMatrix;

use crate::chain::serial::chain_trait::PoseAndJacobians;
use crate::chain::tree::tree_trait::Tree;
use crate::geometry::se3::Se3;
use crate::scalar::real::Real;

/// The output of one of a tree's `_into` methods, kept by the caller for the
/// next call: a control loop that asks for the same tree's kinematics every
/// step writes into one `TreeBuffer` and allocates and fills nothing else.
///
/// Most of a tree's Jacobian columns are exactly zero whatever θ is (a joint
/// that does not move the frame), and some poses and columns are constant.
/// The generated `f64` trees' `_into` methods write only the rest and leave
/// these as the buffer holds them, which is right because of what the buffer
/// knows:
///
/// - it belongs to one tree type `R` (a buffer of another tree does not
///   type-check), whose `_into` writes the same entries on every call;
/// - it starts as identity poses and zero Jacobians (`new`, `Default`);
/// - the only way to change an entry from outside is
///   [`TreeBuffer::value_mut`], which marks the buffer changed, so that the
///   next `_into` call first puts every entry back to its start and then
///   writes (as the first call does).
///
/// So whatever the caller did to it, the buffer after an `_into` call holds
/// exactly the method's result. [`core::ops::Deref`] reads it.
///
/// # Example
///
/// ```
/// use screwgen::{Joint, KinematicsBuffer, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::Vector3;
///
/// let tree = PoeTree::<f64, 1, 1>::new(
///     [TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::x()), None)],
///     [TreeFrame::new(Some(0), Se3::identity())],
/// )?;
/// let mut out = KinematicsBuffer::<PoeTree<f64, 1, 1>, 1, 1>::new();
/// for step in 0..3 {
///     let theta = [0.1 * step as f64];
///     tree.frame_kinematics_into(&theta, &mut out);
///     assert_eq!(*out, tree.frame_kinematics(&theta));
/// }
/// // Changing it by hand is allowed: the next call rewrites every entry.
/// out.value_mut()[0].body_jacobian.fill(f64::NAN);
/// tree.frame_kinematics_into(&[0.3], &mut out);
/// assert_eq!(*out, tree.frame_kinematics(&[0.3]));
/// # Ok::<(), screwgen::TreeError>(())
/// ```
pub struct TreeBuffer<R, V> {
    value: V,
    /// Every entry is at its start value or was written by `R`'s `_into`
    /// of this output (false after `value_mut`).
    intact: bool,
    tree: PhantomData<fn(&R)>,
}

/// The buffer of [`Tree::frame_kinematics_into`]: every frame's pose, J^s
/// and J^b.
///
/// ```
/// use screwgen::{KinematicsBuffer, PoeTree, Se3};
///
/// let out = KinematicsBuffer::<PoeTree<f64, 2, 3>, 2, 3>::new();
/// assert!(out.iter().all(|frame| frame.pose == Se3::identity()));
/// ```
pub type KinematicsBuffer<R, const N: usize, const F: usize> =
    TreeBuffer<R, [PoseAndJacobians<<R as Tree<N, F>>::Scalar, N>; F]>;

/// The buffer of [`Tree::frame_poses_and_spatial_jacobians_into`]: every
/// frame's pose, and every frame's J^s.
///
/// ```
/// use screwgen::{PoeTree, PosesAndSpatialBuffer};
///
/// let out = PosesAndSpatialBuffer::<PoeTree<f64, 2, 3>, 2, 3>::new();
/// assert!(out.1.iter().all(|jacobian| jacobian.amax() == 0.0));
/// ```
pub type PosesAndSpatialBuffer<R, const N: usize, const F: usize> = TreeBuffer<
    R,
    (
        [Se3<<R as Tree<N, F>>::Scalar>; F],
        [SMatrix<<R as Tree<N, F>>::Scalar, 6, N>; F],
    ),
>;

impl<R, V> TreeBuffer<R, V> {
    /// The value, to change by hand: the buffer then counts as changed, and
    /// the next `_into` call rewrites every entry (not only those that
    /// depend on θ).
    ///
    /// ```
    /// use screwgen::{PoeTree, PosesAndSpatialBuffer};
    ///
    /// let mut out = PosesAndSpatialBuffer::<PoeTree<f64, 1, 1>, 1, 1>::new();
    /// out.value_mut().1[0][(5, 0)] = 1.0;
    /// assert_eq!(out.1[0][(5, 0)], 1.0);
    /// ```
    pub fn value_mut(&mut self) -> &mut V {
        self.intact = false;
        &mut self.value
    }

    /// The value, taken out of the buffer.
    ///
    /// ```
    /// use screwgen::{KinematicsBuffer, PoeTree, Se3};
    ///
    /// let [frame] = KinematicsBuffer::<PoeTree<f64, 1, 1>, 1, 1>::new().into_value();
    /// assert_eq!(frame.pose, Se3::identity());
    /// ```
    pub fn into_value(self) -> V {
        self.value
    }

    /// The value for an `_into` body that writes only what depends on θ,
    /// and whether it must first be put back at its start (it was changed
    /// by hand); the buffer counts as intact from now on, as it will be
    /// once the body has run.
    pub(crate) fn for_writing(&mut self) -> (*mut V, bool) {
        let changed = !self.intact;
        self.intact = true;
        (&mut self.value, changed)
    }
}

impl<R, T: Real, const N: usize, const F: usize> TreeBuffer<R, [PoseAndJacobians<T, N>; F]> {
    /// Identity poses and zero Jacobians.
    ///
    /// ```
    /// use screwgen::{KinematicsBuffer, PoeTree};
    ///
    /// let out = KinematicsBuffer::<PoeTree<f64, 2, 1>, 2, 1>::new();
    /// assert_eq!(out[0].spatial_jacobian.amax(), 0.0);
    /// ```
    pub fn new() -> Self {
        Self::starting(Self::start())
    }

    /// Every frame's identity pose and zero Jacobians.
    pub(crate) fn start() -> [PoseAndJacobians<T, N>; F] {
        [PoseAndJacobians::default(); F]
    }
}

impl<R, T: Real, const N: usize, const F: usize>
    TreeBuffer<R, ([Se3<T>; F], [SMatrix<T, 6, N>; F])>
{
    /// Identity poses and zero Jacobians.
    ///
    /// ```
    /// use screwgen::{PoeTree, PosesAndSpatialBuffer, Se3};
    ///
    /// let out = PosesAndSpatialBuffer::<PoeTree<f64, 2, 1>, 2, 1>::new();
    /// assert_eq!(out.0[0], Se3::identity());
    /// ```
    pub fn new() -> Self {
        Self::starting(Self::start())
    }

    /// Every frame's identity pose and zero Jacobian.
    pub(crate) fn start() -> ([Se3<T>; F], [SMatrix<T, 6, N>; F]) {
        ([Se3::identity(); F], [SMatrix::zeros(); F])
    }
}

impl<R, V> TreeBuffer<R, V> {
    fn starting(value: V) -> Self {
        Self {
            value,
            intact: true,
            tree: PhantomData,
        }
    }
}

impl<R, T: Real, const N: usize, const F: usize> Default
    for TreeBuffer<R, [PoseAndJacobians<T, N>; F]>
{
    /// Identity poses and zero Jacobians (`new`).
    fn default() -> Self {
        Self::new()
    }
}

impl<R, T: Real, const N: usize, const F: usize> Default
    for TreeBuffer<R, ([Se3<T>; F], [SMatrix<T, 6, N>; F])>
{
    /// Identity poses and zero Jacobians (`new`).
    fn default() -> Self {
        Self::new()
    }
}

impl<R, V> core::ops::Deref for TreeBuffer<R, V> {
    type Target = V;

    fn deref(&self) -> &V {
        &self.value
    }
}

impl<R, V: Clone> Clone for TreeBuffer<R, V> {
    fn clone(&self) -> Self {
        Self {
            value: self.value.clone(),
            intact: self.intact,
            tree: PhantomData,
        }
    }
}

impl<R, V: fmt::Debug> fmt::Debug for TreeBuffer<R, V> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("TreeBuffer")
            .field("value", &self.value)
            .field("intact", &self.intact)
            .finish()
    }
}
