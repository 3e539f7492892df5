//! The reference tree evaluator: a kinematic tree given at run time,
//! evaluated with loops.

use nalgebra::allocator::Allocator;
use nalgebra::storage::StorageMut;
use nalgebra::{Const, DefaultAllocator, Dim, Matrix, OMatrix, SMatrix, U6};

use crate::chain::error::TreeError;
use crate::chain::joint::Joint;
use crate::chain::serial::chain_trait::PoseAndJacobians;
use crate::chain::tree::tree_trait::Tree;
use crate::geometry::se3::Se3;
use crate::geometry::twist::Twist;
use crate::scalar::real::{to_f64, Real};

/// θ_mimic = multiplier · θ_master + offset: a joint driven by another.
///
/// `master` is the index of the driving joint in the tree's `joints` (from
/// 0); it may itself be a mimic joint, in which case the couplings compose
/// down to the first joint that is not (the root master).
///
/// # Example
///
/// ```
/// use screwgen::Mimic;
///
/// let finger = Mimic::new(0, -1.0, 0.0);
/// assert_eq!((finger.master, finger.multiplier, finger.offset), (0, -1.0, 0.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mimic<T> {
    /// The index in `joints` of the joint it follows.
    pub master: usize,
    /// The factor on the master's θ.
    pub multiplier: T,
    /// The offset added (radians or metres).
    pub offset: T,
}

impl<T> Mimic<T> {
    /// θ = `multiplier` · θ_`master` + `offset`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Mimic;
    ///
    /// assert_eq!(Mimic::new(2, 0.5, 0.1).master, 2);
    /// ```
    pub fn new(master: usize, multiplier: T, offset: T) -> Self {
        Self {
            master,
            multiplier,
            offset,
        }
    }
}

/// A joint of a [`PoeTree`]: a [`Joint`] (its twist at θ = 0 in the base
/// frame, as in a chain), the index of its parent joint in the tree's
/// `joints` (`None` on the base), and, for a mimic joint, what it follows.
///
/// # Example
///
/// ```
/// use screwgen::{Joint, Mimic, TreeJoint};
/// use screwgen::nalgebra::Vector3;
///
/// // Two fingers on joint 4, the second following the first.
/// let left = TreeJoint::new(Joint::prismatic(Vector3::<f64>::y()), Some(3));
/// let right = TreeJoint::new(Joint::prismatic(-Vector3::y()), Some(3)).mimicking(Mimic::new(4, 1.0, 0.0));
/// assert_eq!(left.parent, Some(3));
/// assert_eq!(right.mimic.map(|mimic| mimic.master), Some(4));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TreeJoint<T: Real> {
    /// The joint's motion.
    pub joint: Joint<T>,
    /// The index of the joint it is mounted on, `None` for the base.
    pub parent: Option<usize>,
    /// What it follows, if it is a mimic joint (it then has no entry in θ).
    pub mimic: Option<Mimic<T>>,
}

impl<T: Real> TreeJoint<T> {
    /// `joint` mounted on joint `parent` (`None`: on the base), independent.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let waist = TreeJoint::new(Joint::revolute(Vector3::<f64>::z(), Vector3::zeros()), None);
    /// assert!(waist.parent.is_none() && waist.mimic.is_none());
    /// ```
    pub fn new(joint: Joint<T>, parent: Option<usize>) -> Self {
        Self {
            joint,
            parent,
            mimic: None,
        }
    }

    /// The same joint, driven by `mimic` instead of an entry of θ.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, Mimic, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let joint = TreeJoint::new(Joint::prismatic(Vector3::x()), Some(0)).mimicking(Mimic::new(0, 2.0, 0.0));
    /// assert_eq!(joint.mimic, Some(Mimic::new(0, 2.0, 0.0)));
    /// ```
    pub fn mimicking(mut self, mimic: Mimic<T>) -> Self {
        self.mimic = Some(mimic);
        self
    }
}

/// A frame of a [`PoeTree`]: the joint it is fixed behind (`None`: the
/// base) and its pose g0 at θ = 0 in the base frame.
///
/// # Example
///
/// ```
/// use screwgen::{Se3, TreeFrame};
///
/// let hand = TreeFrame::new(Some(6), Se3::<f64>::identity());
/// assert_eq!(hand.parent, Some(6));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TreeFrame<T: Real> {
    /// The index of the joint the frame moves with, `None` for the base.
    pub parent: Option<usize>,
    /// g0, the frame's pose at θ = 0 in the base frame.
    pub home_pose: Se3<T>,
}

impl<T: Real> TreeFrame<T> {
    /// The frame behind joint `parent` with pose `home_pose` at θ = 0.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Se3, TreeFrame};
    ///
    /// let base = TreeFrame::new(None, Se3::<f32>::identity());
    /// assert!(base.parent.is_none());
    /// ```
    pub fn new(parent: Option<usize>, home_pose: Se3<T>) -> Self {
        Self { parent, home_pose }
    }
}

/// A kinematic tree of `J` physical joints (`N` independent ones and
/// `J − N` mimic joints) and `F` frames, given at run time and evaluated with
/// loops: the reference the generated trees are checked against.
///
/// Joints are listed parents first (a joint's parent has a smaller index),
/// each with its twist ξ_j at θ = 0 in the base frame; θ holds the
/// independent joints in the order they are listed. With path(k) the joints
/// from the base to frame k, g_k(θ) = Π_{j ∈ path(k)} exp(ξ_j θ_j) g0_k,
/// and the Jacobians are those of [`Tree`]. The evaluator computes every
/// joint's prefix product once (its parent's times its own exponential) and
/// each frame's pose and columns from the prefixes on its path. No heap: the
/// tree is `J` joints and `F` frames; evaluating uses arrays of `J` poses on
/// the stack.
///
/// # Serialized form
///
/// With the `serde` feature, a tree reads and writes as the chain map of
/// [`PoeChain`](crate::PoeChain) with `frames` in place of `g0`, and two
/// more keys on a joint:
///
/// ```json
/// {
///   "joints": [
///     { "type": "revolute", "name": "waist", "omega": [0, 0, 1], "q": [0, 0, 0] },
///     { "type": "prismatic", "name": "left", "parent": 0, "v": [0, 1, 0], "limits": [0, 0.04] },
///     { "type": "prismatic", "name": "right", "parent": 0, "v": [0, -1, 0],
///       "mimic": { "joint": 1, "multiplier": 1, "offset": 0 } }
///   ],
///   "frames": [
///     { "name": "left_finger", "parent": 1, "g0": { "translation": [0, 0.1, 0] } },
///     { "name": "right_finger", "parent": 2, "g0": { "translation": [0, -0.1, 0] } }
///   ]
/// }
/// ```
///
/// - `joints`: exactly `J` joints, parents first, with the keys of a chain's
///   joints plus `parent` (the index, from 0, of the joint it is mounted on;
///   absent on the base) and `mimic` (`joint`, the index of the master;
///   `multiplier`, optional, 1; `offset`, optional, 0).
/// - `frames`: exactly `F` frames, each with an optional `parent` (absent:
///   the base), an optional `g0` (identity) and an optional `name` (accepted
///   and not kept).
///
/// Indices, not names, link joints and frames: without a heap the names
/// cannot be kept to look them up. Deserializing runs the checks of
/// [`PoeTree::new`].
///
/// # Example
///
/// A waist and two arms of one slide each, the right one mirroring the left:
///
/// ```
/// use screwgen::{Joint, Mimic, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// let at = |y: f64| Se3::from_parts(Matrix3::identity(), Vector3::new(0.0, y, 0.0));
/// let tree = PoeTree::<f64, 2, 2, 3>::new(
///     [
///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None),
///         TreeJoint::new(Joint::prismatic(Vector3::y()), Some(0)),
///         TreeJoint::new(Joint::prismatic(-Vector3::y()), Some(0)).mimicking(Mimic::new(1, 1.0, 0.0)),
///     ],
///     [TreeFrame::new(Some(1), at(0.1)), TreeFrame::new(Some(2), at(-0.1))],
/// )?;
/// let [left, right] = tree.frame_poses(&[0.0, 0.02]);
/// assert!((left.translation.y - 0.12).abs() < 1e-15);
/// assert!((right.translation.y + 0.12).abs() < 1e-15);
/// // The mimic's column is added to its master's: θ_2 moves both fingers.
/// let [_, right_jacobian] = tree.frame_spatial_jacobians(&[0.0, 0.02]);
/// assert_eq!(right_jacobian.column(1).as_slice(), &[0.0, -1.0, 0.0, 0.0, 0.0, 0.0]);
/// # Ok::<(), screwgen::TreeError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoeTree<T: Real, const N: usize, const F: usize, const J: usize = N> {
    joints: [TreeJoint<T>; J],
    frames: [TreeFrame<T>; F],
    /// For each joint, θ_j = multiplier · θ[coordinate] + offset with the
    /// root master's index in θ (multiplier 1, offset 0 for an independent
    /// joint).
    couplings: [Coupling<T>; J],
}

/// How a physical joint's angle follows θ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Coupling<T> {
    pub(crate) coordinate: usize,
    pub(crate) multiplier: T,
    pub(crate) offset: T,
    pub(crate) mimic: bool,
}

impl<T: Real, const N: usize, const F: usize, const J: usize> PoeTree<T, N, F, J> {
    /// The tree of `joints` (parents first) and `frames`, after checking
    /// them.
    ///
    /// The checks: every joint as by [`PoeChain::new`](crate::PoeChain::new)
    /// (finite values, unit axes, ordered limits); each joint's parent an
    /// earlier joint (so the joints form a tree, never a cycle); each mimic's
    /// master another joint, its multiplier and offset finite, and its
    /// masters not a loop; exactly `N` joints without a mimic; each frame's
    /// parent a joint and its g0 a proper rigid transformation.
    ///
    /// # Errors
    ///
    /// The [`TreeError`] of the first problem found: joints in order, then
    /// mimics, then the count, then frames.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, Mimic, PoeTree, Se3, TreeError, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = Joint::prismatic(Vector3::x());
    /// let frames = [TreeFrame::new(Some(1), Se3::identity())];
    /// // Two mimic joints following each other.
    /// let looped = [
    ///     TreeJoint::new(slide, None).mimicking(Mimic::new(1, 1.0, 0.0)),
    ///     TreeJoint::new(slide, Some(0)).mimicking(Mimic::new(0, 1.0, 0.0)),
    /// ];
    /// assert_eq!(
    ///     PoeTree::<f64, 0, 1, 2>::new(looped, frames).unwrap_err(),
    ///     TreeError::MimicLoop { index: 0 }
    /// );
    /// ```
    pub fn new(joints: [TreeJoint<T>; J], frames: [TreeFrame<T>; F]) -> Result<Self, TreeError> {
        let mut couplings = [Coupling::independent(0); J];
        let found = check_joints(&joints, &mut couplings)?;
        if found != N {
            return Err(TreeError::IndependentJoints { expected: N, found });
        }
        check_frames(&frames, J)?;
        Ok(Self {
            joints,
            frames,
            couplings,
        })
    }

    /// The joints, parents first.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeTree, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let joint = TreeJoint::new(Joint::prismatic(Vector3::<f64>::x()), None);
    /// let tree = PoeTree::<f64, 1, 0>::new([joint], [])?;
    /// assert_eq!(tree.joints(), &[joint]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn joints(&self) -> &[TreeJoint<T>; J] {
        &self.joints
    }

    /// The frames, in order.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{PoeTree, Se3, TreeFrame};
    ///
    /// let frame = TreeFrame::new(None, Se3::<f64>::identity());
    /// let tree = PoeTree::<f64, 0, 1, 0>::new([], [frame])?;
    /// assert_eq!(tree.frames(), &[frame]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn frames(&self) -> &[TreeFrame<T>; F] {
        &self.frames
    }

    /// The angle of every physical joint at θ: θ itself for the
    /// independent joints, multiplier · θ_master + offset (composed down to
    /// the root master) for the mimic ones.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, Mimic, PoeTree, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = Joint::prismatic(Vector3::x());
    /// let tree = PoeTree::<f64, 1, 0, 3>::new(
    ///     [
    ///         TreeJoint::new(slide, None),
    ///         TreeJoint::new(slide, Some(0)).mimicking(Mimic::new(0, 2.0, 0.5)),
    ///         TreeJoint::new(slide, Some(1)).mimicking(Mimic::new(1, -1.0, 0.0)),
    ///     ],
    ///     [],
    /// )?;
    /// assert_eq!(tree.joint_angles(&[1.0]), [1.0, 2.5, -2.5]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn joint_angles(&self, theta: &[T; N]) -> [T; J] {
        core::array::from_fn(|j| self.couplings[j].angle(theta))
    }

    /// Every joint's coupling to θ (for `DynTree::from` and the dynamics).
    pub(crate) fn couplings(&self) -> &[Coupling<T>; J] {
        &self.couplings
    }

    /// Joint j's index in θ, and for a mimic joint its (multiplier, offset):
    /// θ_j = multiplier · θ[coordinate] + offset.
    pub(crate) fn coupling(&self, j: usize) -> (usize, Option<(T, T)>) {
        self.couplings[j].parts()
    }

    /// Every joint's prefix product P_j = P_parent(j) exp(ξ_j θ_j) and its
    /// twist in the current configuration, Ad_{P_parent(j)} ξ_j.
    fn prefixes(&self, theta: &[T; N]) -> ([Se3<T>; J], [Twist<T>; J]) {
        let angles = self.joint_angles(theta);
        let mut prefixes = [Se3::identity(); J];
        let mut twists = [Twist::zeros(); J];
        fill_prefixes(
            &self.joints,
            |j| angles[j],
            &mut prefixes,
            Some(&mut twists),
        );
        (prefixes, twists)
    }

    /// The columns of joints on the path from `parent` to the base (see
    /// [`path_jacobian`]).
    fn path_columns(
        &self,
        parent: Option<usize>,
        twist_of: impl FnMut(usize) -> Twist<T>,
    ) -> SMatrix<T, 6, N> {
        path_jacobian(&self.joints, &self.couplings, parent, Const::<N>, twist_of)
    }

    /// The joints from the base to `parent`, as (length, indices base first).
    fn path(&self, parent: Option<usize>) -> (usize, [usize; J]) {
        let mut path = [0; J];
        let mut length = 0;
        let mut current = parent;
        while let Some(j) = current {
            path[length] = j;
            length += 1;
            current = self.joints[j].parent;
        }
        path[..length].reverse();
        (length, path)
    }

    /// The body Jacobian of the frame behind `parent` with pose `home`
    /// (see [`body_jacobian`]).
    fn body_columns(
        &self,
        angles: &[T; J],
        parent: Option<usize>,
        home: &Se3<T>,
    ) -> SMatrix<T, 6, N> {
        let angle = |j: usize| angles[j];
        body_jacobian(
            &self.joints,
            &self.couplings,
            angle,
            parent,
            home,
            Const::<N>,
        )
    }
}

impl<T: Real, const N: usize, const F: usize, const J: usize> Tree<N, F> for PoeTree<T, N, F, J> {
    type Scalar = T;

    /// P_parent(k) g0_k from the prefix products (without the twists).
    fn frame_poses(&self, theta: &[T; N]) -> [Se3<T>; F] {
        let angles = self.joint_angles(theta);
        let mut prefixes = [Se3::identity(); J];
        fill_prefixes(&self.joints, |j| angles[j], &mut prefixes, None);
        self.frames
            .map(|frame| parent_prefix(&prefixes, frame.parent) * frame.home_pose)
    }

    /// Ad_{P_parent(j)} ξ_j summed into the columns of each frame's path.
    fn frame_spatial_jacobians(&self, theta: &[T; N]) -> [SMatrix<T, 6, N>; F] {
        let (_, twists) = self.prefixes(theta);
        self.frames
            .map(|frame| self.path_columns(frame.parent, |j| twists[j]))
    }

    /// Ad⁻¹_{S_j} ξ_j from each frame's suffix products (not from J^s).
    fn frame_body_jacobians(&self, theta: &[T; N]) -> [SMatrix<T, 6, N>; F] {
        let angles = self.joint_angles(theta);
        self.frames
            .map(|frame| self.body_columns(&angles, frame.parent, &frame.home_pose))
    }

    /// The prefix products once, then J^b_k = Ad⁻¹_{g_k} J^s_k column by column.
    fn frame_kinematics(&self, theta: &[T; N]) -> [PoseAndJacobians<T, N>; F] {
        let (prefixes, twists) = self.prefixes(theta);
        self.frames.map(|frame| {
            let pose = parent_prefix(&prefixes, frame.parent) * frame.home_pose;
            let spatial_jacobian = self.path_columns(frame.parent, |j| twists[j]);
            let mut body_jacobian = SMatrix::<T, 6, N>::zeros();
            for i in 0..N {
                let column = spatial_jacobian.column(i).into_owned();
                body_jacobian.set_column(i, &pose.inverse_adjoint_apply(&column));
            }
            PoseAndJacobians {
                pose,
                spatial_jacobian,
                body_jacobian,
            }
        })
    }

    /// The product along the frame's path only.
    fn frame_pose(&self, frame: usize, theta: &[T; N]) -> Se3<T> {
        let frame = &self.frames[frame];
        let angles = self.joint_angles(theta);
        let (length, path) = self.path(frame.parent);
        let mut pose = Se3::identity();
        for &j in &path[..length] {
            pose = pose * self.joints[j].joint.exp(angles[j]);
        }
        pose * frame.home_pose
    }

    /// The prefix products along the frame's path only.
    fn frame_spatial_jacobian(&self, frame: usize, theta: &[T; N]) -> SMatrix<T, 6, N> {
        self.frame_pose_and_jacobians(frame, theta).spatial_jacobian
    }

    /// The suffix products along the frame's path only.
    fn frame_body_jacobian(&self, frame: usize, theta: &[T; N]) -> SMatrix<T, 6, N> {
        let frame = &self.frames[frame];
        self.body_columns(&self.joint_angles(theta), frame.parent, &frame.home_pose)
    }

    /// The prefix products along the frame's path, then J^b = Ad⁻¹_{g_k} J^s.
    fn frame_pose_and_jacobians(&self, frame: usize, theta: &[T; N]) -> PoseAndJacobians<T, N> {
        let frame = &self.frames[frame];
        let angles = self.joint_angles(theta);
        let (length, path) = self.path(frame.parent);
        let mut spatial_jacobian = SMatrix::<T, 6, N>::zeros();
        let mut prefix = Se3::identity();
        for &j in &path[..length] {
            let joint = &self.joints[j].joint;
            let (i, twist) = self.couplings[j].column(prefix.adjoint_apply(&joint.twist()));
            let mut column = spatial_jacobian.column_mut(i);
            column += twist;
            prefix = prefix * joint.exp(angles[j]);
        }
        let pose = prefix * frame.home_pose;
        PoseAndJacobians::from_spatial(pose, spatial_jacobian)
    }

    /// The limits of the independent joints, in the order of θ.
    fn joint_limits(&self) -> [Option<[T; 2]>; N] {
        let mut limits = [None; N];
        fill_joint_limits(&self.joints, &self.couplings, &mut limits);
        limits
    }

    /// Each independent joint's own limit, and each mimic's limit over
    /// |multiplier| (θ̇_mimic = multiplier · θ̇_master): the smallest.
    fn joint_velocity_limits(&self) -> [Option<T>; N] {
        let mut limits = [None; N];
        fill_velocity_limits(&self.joints, &self.couplings, &mut limits);
        limits
    }

    /// The independent joints' own effort limits, in the order of θ.
    fn joint_effort_limits(&self) -> [Option<T>; N] {
        let mut limits = [None; N];
        fill_effort_limits(&self.joints, &self.couplings, &mut limits);
        limits
    }
}

// The checks and the loops over joints, on slices: `PoeTree` and `DynTree`
// both run these (written once).

impl<T: Real> Coupling<T> {
    /// An independent joint at `coordinate` of θ.
    pub(crate) fn independent(coordinate: usize) -> Self {
        Self {
            coordinate,
            multiplier: T::one(),
            offset: T::zero(),
            mimic: false,
        }
    }

    /// The joint's angle at θ.
    #[inline]
    pub(crate) fn angle(&self, theta: &[T]) -> T {
        let angle = theta[self.coordinate];
        if self.mimic {
            self.multiplier * angle + self.offset
        } else {
            angle
        }
    }

    /// The joint's contribution `twist` to the Jacobian, as (the column of
    /// its coordinate, the twist times its multiplier).
    #[inline]
    pub(crate) fn column(&self, twist: Twist<T>) -> (usize, Twist<T>) {
        if self.mimic {
            (self.coordinate, twist * self.multiplier)
        } else {
            (self.coordinate, twist)
        }
    }

    /// Joint j's index in θ, and for a mimic joint its (multiplier, offset).
    pub(crate) fn parts(&self) -> (usize, Option<(T, T)>) {
        (
            self.coordinate,
            self.mimic.then_some((self.multiplier, self.offset)),
        )
    }
}

/// The checks of [`PoeTree::new`] on the joints (each joint as a chain's,
/// parents first, mimic masters other joints with finite couplings and no
/// loop), filling `couplings` (as long as `joints`); returns the number of
/// independent joints.
pub(crate) fn check_joints<T: Real>(
    joints: &[TreeJoint<T>],
    couplings: &mut [Coupling<T>],
) -> Result<usize, TreeError> {
    for (index, joint) in joints.iter().enumerate() {
        joint.joint.check(index)?;
        if let Some(parent) = joint.parent {
            if parent >= index {
                return Err(TreeError::ParentNotBefore { index, parent });
            }
        }
    }
    let count = joints.len();
    let mut found = 0;
    for (index, joint) in joints.iter().enumerate() {
        match joint.mimic {
            None => {
                // Read back below for the joints that mimic this one.
                couplings[index] = Coupling::independent(found);
                found += 1;
            }
            Some(mimic) => {
                if mimic.master >= count || mimic.master == index {
                    return Err(TreeError::MimicMaster {
                        index,
                        master: mimic.master,
                    });
                }
                for (key, value) in [("multiplier", mimic.multiplier), ("offset", mimic.offset)] {
                    if !value.is_finite() {
                        return Err(TreeError::MimicNotFinite {
                            index,
                            key,
                            value: to_f64(value),
                        });
                    }
                }
            }
        }
    }
    compose_mimics(joints, couplings)?;
    Ok(found)
}

/// Each mimic joint's coupling composed down its masters to an
/// independent joint's coordinate (θ_j = a θ_m + b and θ_m = m θ_r + o give
/// θ_j = a m θ_r + (a o + b)), into `couplings`, whose independent joints
/// [`check_joints`] has filled; a loop or a composed coupling that
/// overflows is an error.
fn compose_mimics<T: Real>(
    joints: &[TreeJoint<T>],
    couplings: &mut [Coupling<T>],
) -> Result<(), TreeError> {
    let count = joints.len();
    // Compose θ_j = a θ_m + b down the masters, each joint once (linear in
    // J, without a heap): `coordinate` marks a mimic joint not yet resolved
    // (UNRESOLVED) or on the walk being resolved (count + the joint the walk
    // came from, 2 count for the first); a walk that meets itself is a loop.
    const UNRESOLVED: usize = usize::MAX;
    for (coupling, joint) in couplings.iter_mut().zip(joints) {
        if joint.mimic.is_some() {
            coupling.coordinate = UNRESOLVED;
        }
    }
    for index in 0..count {
        if couplings[index].coordinate != UNRESOLVED {
            continue;
        }
        let mut previous = 2 * count;
        let mut current = index;
        while couplings[current].coordinate == UNRESOLVED {
            couplings[current].coordinate = count + previous;
            previous = current;
            // Unresolved joints are mimic joints.
            current = joints[current].mimic.map_or(current, |mimic| mimic.master);
        }
        if couplings[current].coordinate >= count {
            return Err(TreeError::MimicLoop { index });
        }
        // Back along the walk from the resolved `current`.
        let mut master = current;
        let mut at = previous;
        while at < count {
            let from = couplings[at].coordinate - count;
            let Some(mimic) = joints[at].mimic else {
                break;
            };
            let resolved = couplings[master];
            let (m, o) = match resolved.mimic {
                true => (resolved.multiplier, resolved.offset),
                false => (T::one(), T::zero()),
            };
            let (multiplier, offset) = (mimic.multiplier * m, mimic.multiplier * o + mimic.offset);
            if !(multiplier.is_finite() && offset.is_finite()) {
                return Err(TreeError::MimicOverflow {
                    index: at,
                    multiplier: to_f64(multiplier),
                    offset: to_f64(offset),
                });
            }
            couplings[at] = Coupling {
                coordinate: resolved.coordinate,
                multiplier,
                offset,
                mimic: true,
            };
            master = at;
            at = from;
        }
    }
    Ok(())
}

/// The checks of [`PoeTree::new`] on the frames: each parent one of the
/// `joint_count` joints, each g0 a proper rigid transformation.
pub(crate) fn check_frames<T: Real>(
    frames: &[TreeFrame<T>],
    joint_count: usize,
) -> Result<(), TreeError> {
    for (frame, tree_frame) in frames.iter().enumerate() {
        if let Some(parent) = tree_frame.parent {
            if parent >= joint_count {
                return Err(TreeError::FrameParent { frame, parent });
            }
        }
        let pose = &tree_frame.home_pose;
        Se3::try_from_parts(pose.rotation, pose.translation)
            .map_err(|error| TreeError::FrameHomePose { frame, error })?;
    }
    Ok(())
}

/// P_parent, the identity for the base.
#[inline]
pub(crate) fn parent_prefix<T: Real>(prefixes: &[Se3<T>], parent: Option<usize>) -> Se3<T> {
    parent.map_or_else(Se3::identity, |parent| prefixes[parent])
}

/// Every joint's prefix product P_j = P_parent(j) exp(ξ_j θ_j) into
/// `prefixes`, and, if asked, its twist in the current configuration,
/// Ad_{P_parent(j)} ξ_j, into `twists` (both as long as `joints`).
#[inline]
pub(crate) fn fill_prefixes<T: Real>(
    joints: &[TreeJoint<T>],
    angle: impl Fn(usize) -> T,
    prefixes: &mut [Se3<T>],
    mut twists: Option<&mut [Twist<T>]>,
) {
    for (j, tree_joint) in joints.iter().enumerate() {
        let parent = parent_prefix(prefixes, tree_joint.parent);
        if let Some(twists) = twists.as_deref_mut() {
            twists[j] = parent.adjoint_apply(&tree_joint.joint.twist());
        }
        prefixes[j] = parent * tree_joint.joint.exp(angle(j));
    }
}

/// The 6 x `columns` Jacobian of the joints on the path from `parent` to
/// the base: `twist_of(j)` times joint j's multiplier added to the column of
/// its coordinate in θ, for every joint j on the path. (Not inlined: the
/// loop compiles best on its own, 5 % fewer instructions for G1's J^b.)
#[inline(never)]
pub(crate) fn path_jacobian<T: Real, C: Dim>(
    joints: &[TreeJoint<T>],
    couplings: &[Coupling<T>],
    parent: Option<usize>,
    columns: C,
    twist_of: impl FnMut(usize) -> Twist<T>,
) -> OMatrix<T, U6, C>
where
    DefaultAllocator: Allocator<U6, C>,
{
    let mut jacobian = OMatrix::<T, U6, C>::zeros_generic(U6, columns);
    add_path_columns(joints, couplings, parent, &mut jacobian, twist_of);
    jacobian
}

/// The loop of [`path_jacobian`] into any 6-row matrix or view (a
/// [`DynTree`](crate::DynTree)'s `_into` forms write into the caller's):
/// for every joint j on the path from `parent` to the base,
/// `twist_of(j)` times its multiplier added to the column of its
/// coordinate.
#[inline(always)]
pub(crate) fn add_path_columns<T: Real, C: Dim, S: StorageMut<T, U6, C>>(
    joints: &[TreeJoint<T>],
    couplings: &[Coupling<T>],
    parent: Option<usize>,
    jacobian: &mut Matrix<T, U6, C, S>,
    mut twist_of: impl FnMut(usize) -> Twist<T>,
) {
    let mut current = parent;
    while let Some(j) = current {
        let coupling = &couplings[j];
        let twist = twist_of(j);
        let mut column = jacobian.column_mut(coupling.coordinate);
        if coupling.mimic {
            column += twist * coupling.multiplier;
        } else {
            column += twist;
        }
        current = joints[j].parent;
    }
}

/// The body Jacobian (6 x `columns`) of the frame behind `parent` with pose
/// `home`, from its suffix products S_j = exp(ξ_j θ_j) ⋯ g0 built from the
/// frame back to the base: column += multiplier · Ad⁻¹_{S_j} ξ_j.
#[inline]
pub(crate) fn body_jacobian<T: Real, C: Dim>(
    joints: &[TreeJoint<T>],
    couplings: &[Coupling<T>],
    angle: impl Fn(usize) -> T,
    parent: Option<usize>,
    home: &Se3<T>,
    columns: C,
) -> OMatrix<T, U6, C>
where
    DefaultAllocator: Allocator<U6, C>,
{
    let mut suffix = *home;
    path_jacobian(joints, couplings, parent, columns, |j| {
        let joint = &joints[j].joint;
        suffix = joint.exp(angle(j)) * suffix;
        suffix.inverse_adjoint_apply(&joint.twist())
    })
}

/// The position limits of the independent joints, into `limits` (θ order).
pub(crate) fn fill_joint_limits<T: Real>(
    joints: &[TreeJoint<T>],
    couplings: &[Coupling<T>],
    limits: &mut [Option<[T; 2]>],
) {
    for (tree_joint, coupling) in joints.iter().zip(couplings) {
        if !coupling.mimic {
            limits[coupling.coordinate] = tree_joint.joint.limits;
        }
    }
}

/// Each independent joint's velocity limit and each mimic's over
/// |multiplier|, the smallest, into `limits` (θ order, all `None` on entry).
pub(crate) fn fill_velocity_limits<T: Real>(
    joints: &[TreeJoint<T>],
    couplings: &[Coupling<T>],
    limits: &mut [Option<T>],
) {
    for (tree_joint, coupling) in joints.iter().zip(couplings) {
        let Some(limit) = tree_joint.joint.velocity_limit else {
            continue;
        };
        let bound = if coupling.mimic {
            if coupling.multiplier == T::zero() {
                continue; // a mimic that never moves bounds nothing
            }
            limit / coupling.multiplier.abs()
        } else {
            limit
        };
        let slot = &mut limits[coupling.coordinate];
        *slot = Some(slot.map_or(bound, |current| current.min(bound)));
    }
}

/// The independent joints' effort limits, into `limits` (θ order).
pub(crate) fn fill_effort_limits<T: Real>(
    joints: &[TreeJoint<T>],
    couplings: &[Coupling<T>],
    limits: &mut [Option<T>],
) {
    for (tree_joint, coupling) in joints.iter().zip(couplings) {
        if !coupling.mimic {
            limits[coupling.coordinate] = tree_joint.joint.effort_limit;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::error::ChainError;
    use crate::chain::serial::chain_trait::Chain;
    use crate::chain::serial::poe::PoeChain;
    use crate::geometry::error::PoseError;
    use crate::geometry::twist::{se3_hat, se3_vee};
    use crate::test_util::{expm4, random_joint, random_tree, Kind, Rng};
    use nalgebra::{Matrix3, Matrix4, Vector3};

    fn random_theta<const N: usize>(rng: &mut Rng) -> [f64; N] {
        core::array::from_fn(|_| rng.uniform(-3.0, 3.0))
    }

    /// The oracle: each joint's angle from its own walk down the masters,
    /// and the frame's pose as a product of 4 x 4 matrix exponentials along
    /// the path found from the parents.
    fn pose_by_matrices<const N: usize, const F: usize, const J: usize>(
        tree: &PoeTree<f64, N, F, J>,
        frame: usize,
        theta: &[f64; N],
    ) -> Matrix4<f64> {
        let joints = tree.joints();
        let angle = |mut j: usize| {
            let (mut scale, mut shift) = (1.0, 0.0);
            while let Some(mimic) = joints[j].mimic {
                shift += scale * mimic.offset;
                scale *= mimic.multiplier;
                j = mimic.master;
            }
            let coordinate = joints[..j]
                .iter()
                .filter(|joint| joint.mimic.is_none())
                .count();
            scale * theta[coordinate] + shift
        };
        let mut pose = tree.frames()[frame].home_pose.to_homogeneous();
        let mut current = tree.frames()[frame].parent;
        while let Some(j) = current {
            pose = expm4(&(se3_hat(&joints[j].joint.twist()) * angle(j))) * pose;
            current = joints[j].parent;
        }
        pose
    }

    /// The θ entries whose joint (or a mimic of it) lies on frame's path.
    fn moving_coordinates<const N: usize, const F: usize, const J: usize>(
        tree: &PoeTree<f64, N, F, J>,
        frame: usize,
    ) -> [bool; N] {
        let mut moving = [false; N];
        let mut current = tree.frames()[frame].parent;
        while let Some(mut j) = current {
            current = tree.joints()[j].parent;
            while let Some(mimic) = tree.joints()[j].mimic {
                j = mimic.master;
            }
            let joints = &tree.joints()[..j];
            moving[joints.iter().filter(|joint| joint.mimic.is_none()).count()] = true;
        }
        moving
    }

    fn check_random_trees<const N: usize, const F: usize, const J: usize>(seed: u64) {
        let mut rng = Rng::new(seed);
        for _ in 0..10 {
            let tree = random_tree::<N, F, J>(&mut rng);
            let theta = random_theta::<N>(&mut rng);
            let poses = tree.frame_poses(&theta);
            let spatial = tree.frame_spatial_jacobians(&theta);
            let body = tree.frame_body_jacobians(&theta);
            let all = tree.frame_kinematics(&theta);
            for k in 0..F {
                let g = pose_by_matrices(&tree, k, &theta);
                assert!((poses[k].to_homogeneous() - g).amax() < 1e-10, "pose {k}");
                assert!((spatial[k] - poses[k].adjoint() * body[k]).amax() < 1e-10);
                let g_inverse = g.try_inverse().unwrap();
                let moving = moving_coordinates(&tree, k);
                for i in 0..N {
                    // Central differences of the oracle, coupling applied.
                    let h = 1e-6;
                    let (mut plus, mut minus) = (theta, theta);
                    plus[i] += h;
                    minus[i] -= h;
                    let dg = (pose_by_matrices(&tree, k, &plus)
                        - pose_by_matrices(&tree, k, &minus))
                        / (2.0 * h);
                    let column = spatial[k].column(i).into_owned();
                    assert!(
                        (column - se3_vee(&(dg * g_inverse))).norm() < 1e-6,
                        "J^s {k} {i}"
                    );
                    let column = body[k].column(i).into_owned();
                    assert!(
                        (column - se3_vee(&(g_inverse * dg))).norm() < 1e-6,
                        "J^b {k} {i}"
                    );
                    if !moving[i] {
                        assert_eq!(spatial[k].column(i).amax(), 0.0);
                        assert_eq!(body[k].column(i).amax(), 0.0);
                        assert_eq!(all[k].body_jacobian.column(i).amax(), 0.0);
                    }
                }
                // The combined call and the one-frame calls agree.
                assert_eq!(all[k].pose, poses[k]);
                assert_eq!(all[k].spatial_jacobian, spatial[k]);
                assert!((all[k].body_jacobian - body[k]).amax() < 1e-10);
                assert!((tree.frame_pose(k, &theta).to_homogeneous() - g).amax() < 1e-10);
                assert!((tree.frame_spatial_jacobian(k, &theta) - spatial[k]).amax() < 1e-10);
                assert_eq!(tree.frame_body_jacobian(k, &theta), body[k]);
                let one = tree.frame_pose_and_jacobians(k, &theta);
                assert!((one.body_jacobian - body[k]).amax() < 1e-10);
            }
        }
    }

    #[test]
    fn random_trees_match_matrix_exponentials_and_finite_differences() {
        check_random_trees::<1, 1, 1>(70);
        check_random_trees::<4, 3, 4>(71);
        check_random_trees::<5, 4, 8>(72);
        check_random_trees::<7, 6, 10>(73);
    }

    #[test]
    fn a_serial_tree_is_its_chain() {
        let mut rng = Rng::new(74);
        for _ in 0..10 {
            let joints: [Joint<f64>; 6] =
                core::array::from_fn(|_| random_joint(&mut rng, Kind::Any));
            let home = rng.pose();
            let chain = PoeChain::new(joints, home).unwrap();
            let tree = PoeTree::<f64, 6, 2>::new(
                core::array::from_fn(|j| TreeJoint::new(joints[j], j.checked_sub(1))),
                [TreeFrame::new(Some(5), home), TreeFrame::new(Some(2), home)],
            )
            .unwrap();
            let theta = random_theta::<6>(&mut rng);
            let tip = tree.frame(0);
            let expected = chain.kinematics(&theta);
            let found = tip.kinematics(&theta);
            assert!((found.pose.to_homogeneous() - expected.pose.to_homogeneous()).amax() < 1e-12);
            assert!((found.spatial_jacobian - expected.spatial_jacobian).amax() < 1e-12);
            assert!((found.body_jacobian - expected.body_jacobian).amax() < 1e-12);
            assert!((tip.body_jacobian(&theta) - chain.body_jacobian(&theta)).amax() < 1e-12);
            // The middle frame is the chain of the first three joints.
            let short = PoeChain::new([joints[0], joints[1], joints[2]], home).unwrap();
            let middle = tree.frame(1).spatial_jacobian(&theta);
            let expected = short.spatial_jacobian(&[theta[0], theta[1], theta[2]]);
            assert!((middle.fixed_columns::<3>(0) - expected).amax() < 1e-12);
            assert_eq!(middle.fixed_columns::<3>(3).amax(), 0.0);
        }
    }

    #[test]
    fn a_mimic_joint_moves_with_its_master() {
        // A slide and, on it, a revolute joint following twice the slide's
        // θ plus 0.1: the frame's motion is that of the chain with θ_2 set.
        let slide = Joint::prismatic(Vector3::x());
        let turn = Joint::revolute(Vector3::z(), Vector3::new(0.5, 0.0, 0.0));
        let home = Se3::from_parts(Matrix3::identity(), Vector3::new(1.0, 0.0, 0.0));
        let tree = PoeTree::<f64, 1, 1, 2>::new(
            [
                TreeJoint::new(slide, None),
                TreeJoint::new(turn, Some(0)).mimicking(Mimic::new(0, 2.0, 0.1)),
            ],
            [TreeFrame::new(Some(1), home)],
        )
        .unwrap();
        let chain = PoeChain::new([slide, turn], home).unwrap();
        let theta = 0.3;
        let coupled = [theta, 2.0 * theta + 0.1];
        assert_eq!(tree.joint_angles(&[theta]), coupled);
        let [pose] = tree.frame_poses(&[theta]);
        assert!(
            (pose.to_homogeneous() - chain.forward_kinematics(&coupled).to_homogeneous()).amax()
                < 1e-15
        );
        // dg/dθ = ∂g/∂θ_1 + 2 ∂g/∂θ_2.
        let js = chain.spatial_jacobian(&coupled);
        let expected = js.column(0) + js.column(1) * 2.0;
        let [found] = tree.frame_spatial_jacobians(&[theta]);
        assert!((found.column(0) - expected).amax() < 1e-15);
        assert_eq!(Tree::joint_limits(&tree), [None]);
    }

    #[test]
    fn new_reports_each_problem() {
        let slide = Joint::prismatic(Vector3::x());
        let frame = [TreeFrame::new(Some(0), Se3::identity())];
        let bad = Joint::prismatic(Vector3::new(2.0, 0.0, 0.0));
        assert_eq!(
            PoeTree::<f64, 2, 1>::new(
                [TreeJoint::new(slide, None), TreeJoint::new(bad, Some(0))],
                frame
            ),
            Err(TreeError::Joint(ChainError::NotUnit {
                index: 1,
                key: "v",
                norm: 2.0,
                tolerance: 1e-9
            }))
        );
        assert_eq!(
            PoeTree::<f64, 1, 1>::new([TreeJoint::new(slide, Some(0))], frame),
            Err(TreeError::ParentNotBefore {
                index: 0,
                parent: 0
            })
        );
        let mimic = |master| TreeJoint::new(slide, Some(0)).mimicking(Mimic::new(master, 1.0, 0.0));
        assert_eq!(
            PoeTree::<f64, 1, 1, 2>::new([TreeJoint::new(slide, None), mimic(1)], frame),
            Err(TreeError::MimicMaster {
                index: 1,
                master: 1
            })
        );
        assert_eq!(
            PoeTree::<f64, 1, 1, 2>::new([TreeJoint::new(slide, None), mimic(7)], frame),
            Err(TreeError::MimicMaster {
                index: 1,
                master: 7
            })
        );
        // 2 → 3 → 2, with the independent joint 1 apart.
        assert_eq!(
            PoeTree::<f64, 1, 1, 3>::new([TreeJoint::new(slide, None), mimic(2), mimic(1)], frame),
            Err(TreeError::MimicLoop { index: 1 })
        );
        let nan = TreeJoint::new(slide, Some(0)).mimicking(Mimic::new(0, 1.0, f64::NAN));
        assert!(matches!(
            PoeTree::<f64, 1, 1, 2>::new([TreeJoint::new(slide, None), nan], frame),
            Err(TreeError::MimicNotFinite {
                index: 1,
                key: "offset",
                ..
            })
        ));
        assert_eq!(
            PoeTree::<f64, 2, 1, 2>::new([TreeJoint::new(slide, None), mimic(0)], frame),
            Err(TreeError::IndependentJoints {
                expected: 2,
                found: 1
            })
        );
        assert_eq!(
            PoeTree::<f64, 1, 1>::new(
                [TreeJoint::new(slide, None)],
                [TreeFrame::new(Some(1), Se3::identity())]
            ),
            Err(TreeError::FrameParent {
                frame: 0,
                parent: 1
            })
        );
        let reflected = Se3::from_parts(
            Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0)),
            Vector3::zeros(),
        );
        assert_eq!(
            PoeTree::<f64, 1, 1>::new(
                [TreeJoint::new(slide, None)],
                [TreeFrame::new(None, reflected)]
            ),
            Err(TreeError::FrameHomePose {
                frame: 0,
                error: PoseError::Reflection { determinant: -1.0 }
            })
        );
    }

    #[test]
    fn tree_errors_name_the_joint_or_frame() {
        use crate::test_util::displayed;
        let cases: [(TreeError, &str); 6] = [
            (
                TreeError::MimicMaster {
                    index: 1,
                    master: 1,
                },
                "joint 2: mimic master 1 (an index from 0) is not another joint of the tree",
            ),
            (
                TreeError::MimicLoop { index: 0 },
                "joint 1: its mimic masters loop back to it; a mimic follows a joint that is not one",
            ),
            (
                TreeError::MimicNotFinite {
                    index: 2,
                    key: "multiplier",
                    value: f64::INFINITY,
                },
                "joint 3: mimic multiplier must be finite, found inf",
            ),
            (
                TreeError::IndependentJoints {
                    expected: 3,
                    found: 2,
                },
                "expected 3 joints that are not mimic joints (the length of theta), found 2",
            ),
            (
                TreeError::FrameParent {
                    frame: 0,
                    parent: 4,
                },
                "frame 1: parent 4 (an index from 0) is not a joint of the tree",
            ),
            (
                TreeError::FrameHomePose {
                    frame: 1,
                    error: PoseError::Reflection { determinant: -1.0 },
                },
                "frame 2: g0: rotation has determinant -1, expected +1 (it is a reflection)",
            ),
        ];
        for (error, expected) in cases {
            assert_eq!(displayed(&error).as_str(), expected);
        }
    }

    #[test]
    fn f32_tree_agrees_with_f64() {
        let mut rng = Rng::new(75);
        let tree = random_tree::<4, 3, 5>(&mut rng);
        let joints = tree.joints().map(|joint| {
            let mut cast =
                TreeJoint::new(crate::test_util::joint_as_f32(&joint.joint), joint.parent);
            cast.mimic = joint
                .mimic
                .map(|m| Mimic::new(m.master, m.multiplier as f32, m.offset as f32));
            cast
        });
        let frames = tree.frames().map(|frame| {
            let home = Se3::from_parts(
                frame.home_pose.rotation.cast(),
                frame.home_pose.translation.cast(),
            );
            TreeFrame::new(frame.parent, home)
        });
        let tree32 = PoeTree::<f32, 4, 3, 5>::new(joints, frames).unwrap();
        let theta = random_theta::<4>(&mut rng);
        let all = tree.frame_kinematics(&theta);
        let all32 = tree32.frame_kinematics(&theta.map(|angle| angle as f32));
        for (one, one32) in all.iter().zip(&all32) {
            assert!(
                (one32.pose.to_homogeneous().cast::<f64>() - one.pose.to_homogeneous()).amax()
                    < 1e-3
            );
            assert!((one32.spatial_jacobian.cast::<f64>() - one.spatial_jacobian).amax() < 1e-3);
        }
    }
}
