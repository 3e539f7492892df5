//! A kinematic tree whose joint and frame counts are known only at run time
//! (feature `std`): the loops of [`PoeTree`] over `Vec`s.

use std::string::String;
use std::vec;
use std::vec::Vec;

use nalgebra::{DMatrix, Dyn, U6};

use crate::chain::error::{ThetaLengthError, TreeError};
use crate::chain::serial::dyn_chain::{assert_names, default_names};
use crate::chain::tree::poe_tree::{
    add_path_columns, check_frames, check_joints, fill_effort_limits, fill_joint_limits,
    fill_prefixes, fill_velocity_limits, parent_prefix, Coupling, PoeTree, TreeFrame, TreeJoint,
};
use crate::geometry::se3::Se3;
use crate::geometry::twist::Twist;
use crate::scalar::real::Real;

/// A kinematic tree of J physical joints (n independent ones and J − n mimic
/// joints) and F frames, with n, J and F known only at run time: a whole
/// robot loaded from a file the program has never seen.
///
/// The conventions are those of [`Tree`](crate::Tree) and [`PoeTree`], and so is the
/// code (the same loops, on `Vec`s): joints listed parents first, each with
/// its twist ξ_j at θ = 0 in the base frame; θ holds the n independent
/// joints in the order they are listed (a mimic joint has no entry in θ, its
/// column is added, times its multiplier, to its master's); with path(k) the
/// joints from the base to frame k, g_k(θ) = Π_{j ∈ path(k)} exp(ξ_j θ_j) g0_k;
/// J^s_k and J^b_k are 6 x n, rows [v; ω], the column of a joint that does
/// not move frame k exactly zero.
///
/// θ is a slice of n = [`DynTree::dof`] values. A θ of another length is a
/// programmer error: the methods panic with a message giving both lengths,
/// and each has a `try_` form that returns a [`ThetaLengthError`] instead.
/// Evaluating allocates its result and a scratch array of J prefix
/// products (twists too, for J^s), never per joint; the `_into` forms
/// ([`DynTree::frame_poses_into`], [`DynTree::frame_spatial_jacobians_into`],
/// [`DynTree::frame_body_jacobians_into`], [`DynTree::frame_kinematics_into`])
/// write into the caller's buffers and a [`DynTreeScratch`] made once, and
/// allocate nothing: the forms for a control loop.
///
/// Names, as given to [`DynTree::with_joint_names`] and
/// [`DynTree::with_frame_names`] or by default `joint_1` … `joint_n` (the
/// independent joints, in θ order, like the generated `JOINT_NAMES`) and
/// `frame_1` … `frame_F`.
///
/// # Serialized form
///
/// With the `serde` feature, the schema of [`PoeTree`] with any number of
/// joints and frames: a JSON written for a `PoeTree<T, N, F, J>` reads as a
/// `DynTree<T>` and the other way round. Names are kept and written
/// (`name` on the independent joints and on the frames).
///
/// # Example
///
/// A waist and two arms of one slide each, the right one mirroring the left:
///
/// ```
/// use screwgen::{DynTree, Joint, Mimic, Se3, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// let at = |y: f64| Se3::from_parts(Matrix3::identity(), Vector3::new(0.0, y, 0.0));
/// let tree = DynTree::new(
///     vec![
///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None),
///         TreeJoint::new(Joint::prismatic(Vector3::y()), Some(0)),
///         TreeJoint::new(Joint::prismatic(-Vector3::y()), Some(0)).mimicking(Mimic::new(1, 1.0, 0.0)),
///     ],
///     vec![TreeFrame::new(Some(1), at(0.1)), TreeFrame::new(Some(2), at(-0.1))],
/// )?;
/// assert_eq!(tree.dof(), 2);
/// let poses = tree.frame_poses(&[0.0, 0.02]);
/// assert!((poses[0].translation.y - 0.12).abs() < 1e-15);
/// assert!((poses[1].translation.y + 0.12).abs() < 1e-15);
/// // The mimic's column is added to its master's: θ_2 moves both fingers.
/// let jacobians = tree.frame_spatial_jacobians(&[0.0, 0.02]);
/// assert_eq!(jacobians[1].column(1).as_slice(), &[0.0, -1.0, 0.0, 0.0, 0.0, 0.0]);
/// # Ok::<(), screwgen::TreeError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct DynTree<T: Real> {
    joints: Vec<TreeJoint<T>>,
    frames: Vec<TreeFrame<T>>,
    /// As [`PoeTree`]'s: each joint's coordinate in θ and coupling.
    couplings: Vec<Coupling<T>>,
    dof: usize,
    joint_names: Vec<String>,
    frame_names: Vec<String>,
}

impl<T: Real> DynTree<T> {
    /// The tree of `joints` (parents first) and `frames`, after the checks
    /// of [`PoeTree::new`] (all but the count of independent joints, which
    /// is whatever it is), with the default names.
    ///
    /// # Errors
    ///
    /// The [`TreeError`] of the first problem found: joints in order, then
    /// mimics, then frames.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Se3, TreeError, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = Joint::prismatic(Vector3::<f64>::x());
    /// let frames = vec![TreeFrame::new(Some(1), Se3::identity())];
    /// assert_eq!(
    ///     DynTree::new(vec![TreeJoint::new(slide, None)], frames).unwrap_err(),
    ///     TreeError::FrameParent { frame: 0, parent: 1 }
    /// );
    /// ```
    pub fn new(joints: Vec<TreeJoint<T>>, frames: Vec<TreeFrame<T>>) -> Result<Self, TreeError> {
        let mut couplings = vec![Coupling::independent(0); joints.len()];
        let dof = check_joints(&joints, &mut couplings)?;
        check_frames(&frames, joints.len())?;
        Ok(Self {
            joint_names: default_names("joint", dof),
            frame_names: default_names("frame", frames.len()),
            joints,
            frames,
            couplings,
            dof,
        })
    }

    /// The same tree with these names of its independent joints, in θ order.
    ///
    /// # Panics
    ///
    /// If there is not one name per independent joint ([`DynTree::dof`]).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = TreeJoint::new(Joint::prismatic(Vector3::<f64>::x()), None);
    /// let tree = DynTree::new(vec![slide], vec![])?.with_joint_names(vec!["lift".into()]);
    /// assert_eq!(tree.joint_names(), ["lift"]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    #[track_caller]
    pub fn with_joint_names(mut self, joint_names: Vec<String>) -> Self {
        assert_names(&joint_names, self.dof, "joint");
        self.joint_names = joint_names;
        self
    }

    /// The same tree with these frame names, in the order of the frames.
    ///
    /// # Panics
    ///
    /// If there is not one name per frame.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Se3, TreeFrame};
    ///
    /// let base = TreeFrame::new(None, Se3::<f64>::identity());
    /// let tree = DynTree::new(vec![], vec![base])?.with_frame_names(vec!["pelvis".into()]);
    /// assert_eq!(tree.frame_names(), ["pelvis"]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    #[track_caller]
    pub fn with_frame_names(mut self, frame_names: Vec<String>) -> Self {
        assert_names(&frame_names, self.frames.len(), "frame");
        self.frame_names = frame_names;
        self
    }

    /// n, the number of independent joints: the length of θ and the number
    /// of Jacobian columns.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Mimic, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = Joint::prismatic(Vector3::<f64>::x());
    /// let tree = DynTree::new(
    ///     vec![
    ///         TreeJoint::new(slide, None),
    ///         TreeJoint::new(slide, Some(0)).mimicking(Mimic::new(0, 1.0, 0.0)),
    ///     ],
    ///     vec![],
    /// )?;
    /// assert_eq!((tree.joints().len(), tree.dof()), (2, 1));
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// The names of the independent joints, in θ order.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = TreeJoint::new(Joint::prismatic(Vector3::<f64>::x()), None);
    /// assert_eq!(DynTree::new(vec![slide; 2], vec![])?.joint_names(), ["joint_1", "joint_2"]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn joint_names(&self) -> &[String] {
        &self.joint_names
    }

    /// The frames' names, in the order of the frames.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Se3, TreeFrame};
    ///
    /// let base = TreeFrame::new(None, Se3::<f64>::identity());
    /// assert_eq!(DynTree::new(vec![], vec![base])?.frame_names(), ["frame_1"]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn frame_names(&self) -> &[String] {
        &self.frame_names
    }

    /// How each joint follows θ (the dynamics reads it).
    pub(crate) fn couplings(&self) -> &[Coupling<T>] {
        &self.couplings
    }

    /// The joints, parents first (mimic joints included).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let joint = TreeJoint::new(Joint::prismatic(Vector3::<f64>::x()), None);
    /// assert_eq!(DynTree::new(vec![joint], vec![])?.joints(), &[joint]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn joints(&self) -> &[TreeJoint<T>] {
        &self.joints
    }

    /// The frames, in order.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Se3, TreeFrame};
    ///
    /// let frame = TreeFrame::new(None, Se3::<f64>::identity());
    /// assert_eq!(DynTree::new(vec![], vec![frame])?.frames(), &[frame]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn frames(&self) -> &[TreeFrame<T>] {
        &self.frames
    }

    /// The angle of every physical joint at θ (as [`PoeTree::joint_angles`]).
    ///
    /// # Panics
    ///
    /// If `theta.len()` is not [`DynTree::dof`].
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Mimic, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = Joint::prismatic(Vector3::x());
    /// let tree = DynTree::new(
    ///     vec![
    ///         TreeJoint::new(slide, None),
    ///         TreeJoint::new(slide, Some(0)).mimicking(Mimic::new(0, 2.0, 0.5)),
    ///     ],
    ///     vec![],
    /// )?;
    /// assert_eq!(tree.joint_angles(&[1.0]), [1.0, 2.5]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    #[track_caller]
    pub fn joint_angles(&self, theta: &[T]) -> Vec<T> {
        ThetaLengthError::assert(theta, self.dof);
        self.couplings
            .iter()
            .map(|coupling| coupling.angle(theta))
            .collect()
    }

    /// The limits of the independent joints, in θ order.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = Joint::prismatic(Vector3::x()).with_limits(0.0, 0.1);
    /// let tree = DynTree::new(vec![TreeJoint::new(slide, None)], vec![])?;
    /// assert_eq!(tree.joint_limits(), [Some([0.0, 0.1])]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn joint_limits(&self) -> Vec<Option<[T; 2]>> {
        let mut limits = vec![None; self.dof];
        fill_joint_limits(&self.joints, &self.couplings, &mut limits);
        limits
    }

    /// Each independent joint's velocity limit, lowered by its mimics'
    /// (a mimic's limit over |multiplier|), in θ order (as [`PoeTree`]'s
    /// [`Tree::joint_velocity_limits`](crate::Tree::joint_velocity_limits)).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Mimic, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = Joint::prismatic(Vector3::x()).with_velocity_limit(1.0);
    /// let tree = DynTree::new(
    ///     vec![
    ///         TreeJoint::new(slide, None),
    ///         TreeJoint::new(slide, Some(0)).mimicking(Mimic::new(0, 4.0, 0.0)),
    ///     ],
    ///     vec![],
    /// )?;
    /// assert_eq!(tree.joint_velocity_limits(), [Some(0.25)]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn joint_velocity_limits(&self) -> Vec<Option<T>> {
        let mut limits = vec![None; self.dof];
        fill_velocity_limits(&self.joints, &self.couplings, &mut limits);
        limits
    }

    /// The independent joints' effort limits, in θ order.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = Joint::prismatic(Vector3::x()).with_effort_limit(20.0);
    /// let tree = DynTree::new(vec![TreeJoint::new(slide, None)], vec![])?;
    /// assert_eq!(tree.joint_effort_limits(), [Some(20.0)]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn joint_effort_limits(&self) -> Vec<Option<T>> {
        let mut limits = vec![None; self.dof];
        fill_effort_limits(&self.joints, &self.couplings, &mut limits);
        limits
    }

    /// Whether every physical joint, mimic joints included, is within its
    /// limits at θ (see [`crate::Joint::within_limits`]).
    ///
    /// # Panics
    ///
    /// If `theta.len()` is not [`DynTree::dof`].
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Mimic, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = Joint::prismatic(Vector3::x()).with_limits(0.0, 1.0);
    /// let tree = DynTree::new(
    ///     vec![
    ///         TreeJoint::new(slide, None),
    ///         TreeJoint::new(slide, Some(0)).mimicking(Mimic::new(0, 2.0, 0.0)),
    ///     ],
    ///     vec![],
    /// )?;
    /// assert!(tree.within_limits(&[0.5]));
    /// assert!(!tree.within_limits(&[0.75])); // the mimic is at 1.5
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    #[track_caller]
    pub fn within_limits(&self, theta: &[T]) -> bool {
        ThetaLengthError::assert(theta, self.dof);
        self.joints
            .iter()
            .zip(&self.couplings)
            .all(|(joint, coupling)| joint.joint.within_limits(coupling.angle(theta)))
    }

    /// g_k(θ) for every frame k, in the order of the frames, each in the
    /// base frame.
    ///
    /// # Panics
    ///
    /// If `theta.len()` is not [`DynTree::dof`], with a message giving both
    /// lengths; [`DynTree::try_frame_poses`] returns the error instead.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = TreeJoint::new(Joint::prismatic(Vector3::x()), None);
    /// let tree = DynTree::new(
    ///     vec![slide],
    ///     vec![TreeFrame::new(None, Se3::identity()), TreeFrame::new(Some(0), Se3::identity())],
    /// )?;
    /// let poses = tree.frame_poses(&[0.5]);
    /// assert_eq!(poses[0].translation, Vector3::zeros());
    /// assert_eq!(poses[1].translation, Vector3::new(0.5, 0.0, 0.0));
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    #[track_caller]
    pub fn frame_poses(&self, theta: &[T]) -> Vec<Se3<T>> {
        let mut poses = vec![Se3::identity(); self.frames.len()];
        self.frame_poses_into(theta, &mut self.scratch(), &mut poses);
        poses
    }

    /// [`DynTree::frame_poses`], or the error if `theta.len()` is not
    /// [`DynTree::dof`].
    ///
    /// # Errors
    ///
    /// [`ThetaLengthError`] with both lengths.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, ThetaLengthError, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = TreeJoint::new(Joint::prismatic(Vector3::<f64>::x()), None);
    /// let tree = DynTree::new(vec![slide], vec![])?;
    /// assert_eq!(tree.try_frame_poses(&[]), Err(ThetaLengthError { expected: 1, found: 0 }));
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn try_frame_poses(&self, theta: &[T]) -> Result<Vec<Se3<T>>, ThetaLengthError> {
        ThetaLengthError::check(theta, self.dof)?;
        Ok(self.frame_poses(theta))
    }

    /// J^s_k(θ) for every frame k, each 6 x n with rows [v; ω]; the column
    /// of a joint that does not move frame k is exactly zero.
    ///
    /// # Panics
    ///
    /// If `theta.len()` is not [`DynTree::dof`], with a message giving both
    /// lengths; [`DynTree::try_frame_spatial_jacobians`] returns the error
    /// instead.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// // Two slides on the base, one frame on each.
    /// let tree = DynTree::new(
    ///     vec![
    ///         TreeJoint::new(Joint::prismatic(Vector3::x()), None),
    ///         TreeJoint::new(Joint::prismatic(Vector3::y()), None),
    ///     ],
    ///     vec![TreeFrame::new(Some(0), Se3::identity()), TreeFrame::new(Some(1), Se3::identity())],
    /// )?;
    /// let jacobians = tree.frame_spatial_jacobians(&[0.1, 0.2]);
    /// assert_eq!(jacobians[0].column(0).as_slice(), &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    /// assert_eq!(jacobians[0].column(1).amax(), 0.0);
    /// assert_eq!(jacobians[1].column(0).amax(), 0.0);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    #[track_caller]
    pub fn frame_spatial_jacobians(&self, theta: &[T]) -> Vec<DMatrix<T>> {
        let mut jacobians = self.jacobian_buffers();
        self.frame_spatial_jacobians_into(theta, &mut self.scratch(), &mut jacobians);
        jacobians
    }

    /// [`DynTree::frame_spatial_jacobians`], or the error if `theta.len()`
    /// is not [`DynTree::dof`].
    ///
    /// # Errors
    ///
    /// [`ThetaLengthError`] with both lengths.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = TreeJoint::new(Joint::prismatic(Vector3::<f64>::x()), None);
    /// let tree = DynTree::new(vec![slide], vec![TreeFrame::new(Some(0), Se3::identity())])?;
    /// assert_eq!(tree.try_frame_spatial_jacobians(&[0.0]).unwrap()[0].shape(), (6, 1));
    /// assert!(tree.try_frame_spatial_jacobians(&[0.0, 1.0]).is_err());
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn try_frame_spatial_jacobians(
        &self,
        theta: &[T],
    ) -> Result<Vec<DMatrix<T>>, ThetaLengthError> {
        ThetaLengthError::check(theta, self.dof)?;
        Ok(self.frame_spatial_jacobians(theta))
    }

    /// J^b_k(θ) for every frame k, each 6 x n with rows [v; ω], in frame
    /// k's own axes, from each frame's suffix products (not from J^s).
    ///
    /// # Panics
    ///
    /// If `theta.len()` is not [`DynTree::dof`], with a message giving both
    /// lengths; [`DynTree::try_frame_body_jacobians`] returns the error
    /// instead.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// // A link of length 1 about z: in its own frame the tip moves along y.
    /// let tree = DynTree::new(
    ///     vec![TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None)],
    ///     vec![TreeFrame::new(Some(0), Se3::from_parts(Matrix3::identity(), Vector3::x()))],
    /// )?;
    /// let body = &tree.frame_body_jacobians(&[0.7])[0];
    /// let expected = [0.0, 1.0, 0.0, 0.0, 0.0, 1.0f64];
    /// assert!(body.iter().zip(expected).all(|(found, expected)| (found - expected).abs() < 1e-15));
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    #[track_caller]
    pub fn frame_body_jacobians(&self, theta: &[T]) -> Vec<DMatrix<T>> {
        let mut jacobians = self.jacobian_buffers();
        self.frame_body_jacobians_into(theta, &mut jacobians);
        jacobians
    }

    /// One zero 6 × n matrix per frame, the allocating forms' outputs.
    fn jacobian_buffers(&self) -> Vec<DMatrix<T>> {
        vec![DMatrix::zeros(6, self.dof); self.frames.len()]
    }

    /// [`DynTree::frame_body_jacobians`], or the error if `theta.len()` is
    /// not [`DynTree::dof`].
    ///
    /// # Errors
    ///
    /// [`ThetaLengthError`] with both lengths.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Se3, ThetaLengthError, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = TreeJoint::new(Joint::prismatic(Vector3::<f64>::x()), None);
    /// let tree = DynTree::new(vec![slide; 2], vec![TreeFrame::new(Some(1), Se3::identity())])?;
    /// assert_eq!(
    ///     tree.try_frame_body_jacobians(&[0.0]).unwrap_err(),
    ///     ThetaLengthError { expected: 2, found: 1 }
    /// );
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn try_frame_body_jacobians(
        &self,
        theta: &[T],
    ) -> Result<Vec<DMatrix<T>>, ThetaLengthError> {
        ThetaLengthError::check(theta, self.dof)?;
        Ok(self.frame_body_jacobians(theta))
    }

    /// Scratch space for the `_into` methods of this tree, allocated once:
    /// one prefix product and one current twist per joint. A scratch of
    /// [`DynTreeScratch::default`] works too; it grows on its first use.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = TreeJoint::new(Joint::prismatic(Vector3::x()), None);
    /// let tree = DynTree::new(vec![slide], vec![TreeFrame::new(Some(0), Se3::identity())])?;
    /// let mut scratch = tree.scratch();
    /// let mut poses = [Se3::identity()];
    /// tree.frame_poses_into(&[0.5], &mut scratch, &mut poses);
    /// assert_eq!(poses[0].translation, Vector3::new(0.5, 0.0, 0.0));
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn scratch(&self) -> DynTreeScratch<T> {
        DynTreeScratch {
            prefixes: vec![Se3::identity(); self.joints.len()],
            twists: vec![Twist::zeros(); self.joints.len()],
        }
    }

    /// [`DynTree::frame_poses`] into `poses` (one per frame, in the order of
    /// the frames): g_k(θ), each in the base frame. Allocates nothing once
    /// `scratch` has grown to the tree ([`DynTree::scratch`]): the form for
    /// a control loop. The same numbers as `frame_poses`, bit for bit.
    ///
    /// # Panics
    ///
    /// If `theta.len()` is not [`DynTree::dof`] or `poses.len()` is not the
    /// number of frames, with a message giving both lengths.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let turn = TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None);
    /// let tip = Se3::from_parts(Matrix3::identity(), Vector3::x());
    /// let tree = DynTree::new(vec![turn], vec![TreeFrame::new(Some(0), tip)])?;
    /// let (mut scratch, mut poses) = (tree.scratch(), vec![Se3::identity(); 1]);
    /// for theta in [0.1, 0.2, 0.3] {
    ///     tree.frame_poses_into(&[theta], &mut scratch, &mut poses);
    ///     assert_eq!(poses, tree.frame_poses(&[theta]));
    /// }
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    #[track_caller]
    pub fn frame_poses_into(
        &self,
        theta: &[T],
        scratch: &mut DynTreeScratch<T>,
        poses: &mut [Se3<T>],
    ) {
        ThetaLengthError::assert(theta, self.dof);
        self.assert_outputs("poses", poses.len());
        let prefixes = self.fill_scratch(theta, scratch, false);
        for (pose, frame) in poses.iter_mut().zip(&self.frames) {
            *pose = parent_prefix(prefixes, frame.parent) * frame.home_pose;
        }
    }

    /// [`DynTree::frame_spatial_jacobians`] into `jacobians` (one 6 x n
    /// matrix per frame, rows [v; ω], overwritten): J^s_k(θ), the column of
    /// a joint that does not move frame k exactly zero. Allocates nothing
    /// once `scratch` has grown to the tree ([`DynTree::scratch`]); the same
    /// numbers as `frame_spatial_jacobians`, bit for bit.
    ///
    /// # Panics
    ///
    /// If `theta.len()` is not [`DynTree::dof`], `jacobians.len()` is not
    /// the number of frames or a matrix is not 6 x n, with a message giving
    /// both.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::{DMatrix, Vector3};
    ///
    /// let slide = TreeJoint::new(Joint::prismatic(Vector3::y()), None);
    /// let tree = DynTree::new(vec![slide], vec![TreeFrame::new(Some(0), Se3::identity())])?;
    /// let (mut scratch, mut jacobians) = (tree.scratch(), vec![DMatrix::zeros(6, 1)]);
    /// tree.frame_spatial_jacobians_into(&[0.3], &mut scratch, &mut jacobians);
    /// assert_eq!(jacobians[0].as_slice(), &[0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    #[track_caller]
    pub fn frame_spatial_jacobians_into(
        &self,
        theta: &[T],
        scratch: &mut DynTreeScratch<T>,
        jacobians: &mut [DMatrix<T>],
    ) {
        ThetaLengthError::assert(theta, self.dof);
        self.assert_jacobians("jacobians", jacobians);
        self.fill_scratch(theta, scratch, true);
        let twists = &scratch.twists;
        for (jacobian, frame) in jacobians.iter_mut().zip(&self.frames) {
            self.path_columns_into(frame.parent, jacobian, |j| twists[j]);
        }
    }

    /// [`DynTree::frame_body_jacobians`] into `jacobians` (one 6 x n matrix
    /// per frame, rows [v; ω], in frame k's own axes, overwritten): J^b_k(θ)
    /// from each frame's suffix products. Allocates nothing (it needs no
    /// scratch); the same numbers as `frame_body_jacobians`, bit for bit.
    ///
    /// # Panics
    ///
    /// If `theta.len()` is not [`DynTree::dof`], `jacobians.len()` is not
    /// the number of frames or a matrix is not 6 x n, with a message giving
    /// both.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::{DMatrix, Matrix3, Vector3};
    ///
    /// // A link of length 1 about z: in its own frame the tip moves along y.
    /// let tree = DynTree::new(
    ///     vec![TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None)],
    ///     vec![TreeFrame::new(Some(0), Se3::from_parts(Matrix3::identity(), Vector3::x()))],
    /// )?;
    /// let mut body = vec![DMatrix::zeros(6, 1)];
    /// tree.frame_body_jacobians_into(&[0.7], &mut body);
    /// assert_eq!(body, tree.frame_body_jacobians(&[0.7]));
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    #[track_caller]
    pub fn frame_body_jacobians_into(&self, theta: &[T], jacobians: &mut [DMatrix<T>]) {
        ThetaLengthError::assert(theta, self.dof);
        self.assert_jacobians("jacobians", jacobians);
        self.body_jacobians_into(theta, jacobians);
    }

    /// Every frame's pose g_k, J^s_k and J^b_k at once, into `poses`,
    /// `spatial` and `body` (one per frame; each Jacobian 6 x n, rows
    /// [v; ω], overwritten), sharing the prefix products of the poses and
    /// J^s: what [`Tree::frame_kinematics`](crate::Tree::frame_kinematics)
    /// gives for a generated or fixed-size tree, without allocating once
    /// `scratch` has grown to the tree. The same numbers as
    /// [`DynTree::frame_poses`], [`DynTree::frame_spatial_jacobians`] and
    /// [`DynTree::frame_body_jacobians`], bit for bit.
    ///
    /// # Panics
    ///
    /// If `theta.len()` is not [`DynTree::dof`], an output's length is not
    /// the number of frames or a matrix is not 6 x n, with a message giving
    /// both.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Joint, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::{DMatrix, Matrix3, Vector3};
    ///
    /// let turn = TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None);
    /// let tip = Se3::from_parts(Matrix3::identity(), Vector3::x());
    /// let tree = DynTree::new(vec![turn], vec![TreeFrame::new(Some(0), tip)])?;
    /// let mut scratch = tree.scratch();
    /// let mut poses = vec![Se3::identity()];
    /// let (mut spatial, mut body) = (vec![DMatrix::zeros(6, 1)], vec![DMatrix::zeros(6, 1)]);
    /// tree.frame_kinematics_into(&[0.4], &mut scratch, &mut poses, &mut spatial, &mut body);
    /// // J^s = Ad_g J^b.
    /// assert!((&spatial[0] - poses[0].adjoint() * &body[0]).amax() < 1e-15);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    #[track_caller]
    pub fn frame_kinematics_into(
        &self,
        theta: &[T],
        scratch: &mut DynTreeScratch<T>,
        poses: &mut [Se3<T>],
        spatial: &mut [DMatrix<T>],
        body: &mut [DMatrix<T>],
    ) {
        ThetaLengthError::assert(theta, self.dof);
        self.assert_outputs("poses", poses.len());
        self.assert_jacobians("spatial", spatial);
        self.assert_jacobians("body", body);
        let prefixes = self.fill_scratch(theta, scratch, true);
        for (pose, frame) in poses.iter_mut().zip(&self.frames) {
            *pose = parent_prefix(prefixes, frame.parent) * frame.home_pose;
        }
        let twists = &scratch.twists;
        for (jacobian, frame) in spatial.iter_mut().zip(&self.frames) {
            self.path_columns_into(frame.parent, jacobian, |j| twists[j]);
        }
        self.body_jacobians_into(theta, body);
    }

    /// The prefix products (and, with `twists`, the current twists) of
    /// every joint in `scratch`, grown to the tree if it is not.
    fn fill_scratch<'s>(
        &self,
        theta: &[T],
        scratch: &'s mut DynTreeScratch<T>,
        twists: bool,
    ) -> &'s [Se3<T>] {
        let count = self.joints.len();
        scratch.prefixes.resize(count, Se3::identity());
        scratch.twists.resize(count, Twist::zeros());
        let couplings = &self.couplings;
        fill_prefixes(
            &self.joints,
            |j| couplings[j].angle(theta),
            &mut scratch.prefixes,
            twists.then_some(scratch.twists.as_mut_slice()),
        );
        &scratch.prefixes
    }

    /// J^b of every frame into `jacobians`, as `frame_body_jacobians`
    /// computes it (the suffix products of `body_jacobian`).
    fn body_jacobians_into(&self, theta: &[T], jacobians: &mut [DMatrix<T>]) {
        let couplings = &self.couplings;
        for (jacobian, frame) in jacobians.iter_mut().zip(&self.frames) {
            let mut suffix = frame.home_pose;
            self.path_columns_into(frame.parent, jacobian, |j| {
                let joint = &self.joints[j].joint;
                suffix = joint.exp(couplings[j].angle(theta)) * suffix;
                suffix.inverse_adjoint_apply(&joint.twist())
            });
        }
    }

    #[track_caller]
    fn assert_outputs(&self, what: &str, found: usize) {
        let expected = self.frames.len();
        assert!(
            found == expected,
            "{what}: expected one per frame ({expected}), found {found}"
        );
    }

    #[track_caller]
    fn assert_jacobians(&self, what: &str, jacobians: &[DMatrix<T>]) {
        self.assert_outputs(what, jacobians.len());
        for (k, jacobian) in jacobians.iter().enumerate() {
            assert!(
                jacobian.shape() == (6, self.dof),
                "{what}: expected 6 x {} matrices, found {} x {} for frame {k}",
                self.dof,
                jacobian.nrows(),
                jacobian.ncols()
            );
        }
    }

    /// [`DynTree::path_columns`] into `jacobian` (6 x n), overwritten: the
    /// same additions in the same order as `path_jacobian` (its loop,
    /// `add_path_columns`).
    fn path_columns_into(
        &self,
        parent: Option<usize>,
        jacobian: &mut DMatrix<T>,
        twist_of: impl FnMut(usize) -> Twist<T>,
    ) {
        // Six rows known at compile time: fixed-size columns, as the
        // allocating form's `OMatrix<T, U6, Dyn>` has.
        // Zeroed as one slice (a `memset`; the strided view's `fill` was a
        // third of the G1's J^s, in instructions).
        jacobian.as_mut_slice().fill(T::zero());
        let columns = Dyn(jacobian.ncols());
        let mut jacobian = jacobian.generic_view_mut((0, 0), (U6, columns));
        add_path_columns(
            &self.joints,
            &self.couplings,
            parent,
            &mut jacobian,
            twist_of,
        );
    }
}

/// Scratch space for the `_into` methods of a [`DynTree`]
/// ([`DynTree::frame_poses_into`], [`DynTree::frame_spatial_jacobians_into`],
/// [`DynTree::frame_kinematics_into`]): one prefix product and one current
/// twist per joint. Made once by [`DynTree::scratch`] (or empty by
/// `Default`, grown on first use), reused for every θ: a control loop
/// then allocates nothing.
///
/// # Example
///
/// ```
/// use screwgen::{DynTree, DynTreeScratch, Joint, Se3, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::Vector3;
///
/// let slide = TreeJoint::new(Joint::prismatic(Vector3::x()), None);
/// let tree = DynTree::new(vec![slide], vec![TreeFrame::new(Some(0), Se3::identity())])?;
/// let mut scratch = DynTreeScratch::default();
/// let mut poses = [Se3::identity()];
/// tree.frame_poses_into(&[0.25], &mut scratch, &mut poses);
/// assert_eq!(poses[0].translation.x, 0.25);
/// # Ok::<(), screwgen::TreeError>(())
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DynTreeScratch<T: Real> {
    prefixes: Vec<Se3<T>>,
    twists: Vec<Twist<T>>,
}

/// The same tree with n = N independent joints and the default names.
///
/// # Example
///
/// ```
/// use screwgen::{DynTree, Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::Vector3;
///
/// let fixed = PoeTree::<f64, 1, 1>::new(
///     [TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::x()), None)],
///     [TreeFrame::new(Some(0), Se3::identity())],
/// )?;
/// let dynamic = DynTree::from(fixed);
/// assert_eq!(dynamic.frame_poses(&[0.3]), fixed.frame_poses(&[0.3]));
/// # Ok::<(), screwgen::TreeError>(())
/// ```
impl<T: Real, const N: usize, const F: usize, const J: usize> From<PoeTree<T, N, F, J>>
    for DynTree<T>
{
    fn from(tree: PoeTree<T, N, F, J>) -> Self {
        Self {
            joints: tree.joints().to_vec(),
            frames: tree.frames().to_vec(),
            couplings: tree.couplings().to_vec(),
            dof: N,
            joint_names: default_names("joint", N),
            frame_names: default_names("frame", F),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::joint::Joint;
    use crate::chain::tree::poe_tree::Mimic;
    use crate::chain::tree::tree_trait::Tree;
    use crate::geometry::twist::se3_vee;
    use crate::test_util::{random_tree, random_tree_joint, Rng};

    fn check_against_poe_tree<const N: usize, const F: usize, const J: usize>(seed: u64) {
        let mut rng = Rng::new(seed);
        for _ in 0..10 {
            let fixed = random_tree::<N, F, J>(&mut rng);
            let dynamic = DynTree::from(fixed);
            assert_eq!(
                DynTree::new(fixed.joints().to_vec(), fixed.frames().to_vec()),
                Ok(dynamic.clone())
            );
            let theta: [f64; N] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
            assert_eq!(dynamic.dof(), N);
            assert_eq!(dynamic.joint_angles(&theta), fixed.joint_angles(&theta));
            // The same code on the same numbers: the same bits.
            assert_eq!(dynamic.frame_poses(&theta), fixed.frame_poses(&theta));
            let spatial = dynamic.frame_spatial_jacobians(&theta);
            let body = dynamic.frame_body_jacobians(&theta);
            let (fixed_spatial, fixed_body) = (
                fixed.frame_spatial_jacobians(&theta),
                fixed.frame_body_jacobians(&theta),
            );
            assert_eq!((spatial.len(), body.len()), (F, F));
            for k in 0..F {
                assert_eq!(spatial[k].as_slice(), fixed_spatial[k].as_slice());
                assert_eq!(body[k].as_slice(), fixed_body[k].as_slice());
            }
            assert_eq!(dynamic.joint_limits(), fixed.joint_limits());
            assert_eq!(
                dynamic.joint_velocity_limits(),
                fixed.joint_velocity_limits()
            );
            assert_eq!(dynamic.joint_effort_limits(), fixed.joint_effort_limits());
        }
    }

    #[test]
    fn agrees_with_the_fixed_size_tree() {
        check_against_poe_tree::<1, 1, 1>(100);
        check_against_poe_tree::<4, 3, 4>(101);
        check_against_poe_tree::<5, 4, 8>(102);
        check_against_poe_tree::<7, 6, 10>(103);
    }

    /// A tree of `count` joints, each on a random earlier one, every third
    /// a mimic of a random earlier joint, a frame on every joint.
    fn random_dyn_tree(rng: &mut Rng, count: usize) -> DynTree<f64> {
        let joints = (0..count)
            .map(|j| random_tree_joint(rng, j, j % 3 == 2))
            .collect();
        let frames = (0..count)
            .map(|j| TreeFrame::new(Some(j), rng.pose()))
            .collect();
        DynTree::new(joints, frames).unwrap()
    }

    #[test]
    fn the_into_forms_give_the_same_bits() {
        let mut rng = Rng::new(105);
        // One scratch for trees of several sizes: it grows, and is reused.
        let mut scratch = DynTreeScratch::default();
        for count in [1, 7, 30, 12] {
            let tree = random_dyn_tree(&mut rng, count);
            let (n, f) = (tree.dof(), tree.frames().len());
            let theta: Vec<f64> = (0..n).map(|_| rng.uniform(-2.0, 2.0)).collect();
            let mut poses = vec![Se3::identity(); f];
            let mut spatial = vec![DMatrix::from_element(6, n, f64::NAN); f];
            let mut body = vec![DMatrix::from_element(6, n, f64::NAN); f];
            tree.frame_poses_into(&theta, &mut scratch, &mut poses);
            assert_eq!(poses, tree.frame_poses(&theta));
            tree.frame_spatial_jacobians_into(&theta, &mut scratch, &mut spatial);
            assert_eq!(spatial, tree.frame_spatial_jacobians(&theta));
            tree.frame_body_jacobians_into(&theta, &mut body);
            assert_eq!(body, tree.frame_body_jacobians(&theta));
            let mut all = (
                vec![Se3::identity(); f],
                vec![DMatrix::from_element(6, n, f64::NAN); f],
                vec![DMatrix::from_element(6, n, f64::NAN); f],
            );
            let mut fresh = tree.scratch();
            tree.frame_kinematics_into(&theta, &mut fresh, &mut all.0, &mut all.1, &mut all.2);
            assert_eq!(all, (poses, spatial, body));
        }
    }

    #[test]
    fn the_into_forms_check_their_buffers() {
        let mut rng = Rng::new(106);
        let tree = random_dyn_tree(&mut rng, 4);
        let theta = vec![0.1; tree.dof()];
        let mut scratch = tree.scratch();
        let message = |f: &mut dyn FnMut()| {
            let panic = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).unwrap_err();
            panic.downcast_ref::<String>().cloned().unwrap()
        };
        let mut poses = vec![Se3::identity(); 3];
        assert_eq!(
            message(&mut || tree.frame_poses_into(&theta, &mut scratch, &mut poses)),
            "poses: expected one per frame (4), found 3"
        );
        let mut wide = vec![DMatrix::zeros(6, 4); 4];
        assert_eq!(
            message(&mut || tree.frame_body_jacobians_into(&theta, &mut wide)),
            "jacobians: expected 6 x 3 matrices, found 6 x 4 for frame 0"
        );
        let mut poses = vec![Se3::identity(); 4];
        assert_eq!(
            message(&mut || tree.frame_poses_into(&[0.0], &mut scratch, &mut poses)),
            ThetaLengthError {
                expected: 3,
                found: 1
            }
            .to_string()
        );
    }

    #[test]
    fn a_30_joint_tree_matches_finite_differences() {
        let mut rng = Rng::new(104);
        let tree = random_dyn_tree(&mut rng, 30);
        assert_eq!(tree.dof(), 20);
        let theta: Vec<f64> = (0..20).map(|_| rng.uniform(-1.0, 1.0)).collect();
        let poses = tree.frame_poses(&theta);
        let spatial = tree.frame_spatial_jacobians(&theta);
        let body = tree.frame_body_jacobians(&theta);
        for k in 0..30 {
            assert!((&spatial[k] - poses[k].adjoint() * &body[k]).amax() < 1e-10);
            let g_inverse = poses[k].inverse().to_homogeneous();
            for i in 0..20 {
                let h = 1e-6;
                let (mut plus, mut minus) = (theta.clone(), theta.clone());
                plus[i] += h;
                minus[i] -= h;
                let dg = (tree.frame_poses(&plus)[k].to_homogeneous()
                    - tree.frame_poses(&minus)[k].to_homogeneous())
                    / (2.0 * h);
                assert!((spatial[k].column(i) - se3_vee(&(dg * g_inverse))).norm() < 1e-6);
                assert!((body[k].column(i) - se3_vee(&(g_inverse * dg))).norm() < 1e-6);
            }
        }
    }

    #[test]
    fn new_runs_the_checks_of_poe_tree() {
        let slide = Joint::prismatic(nalgebra::Vector3::x());
        let looped = vec![
            TreeJoint::new(slide, None).mimicking(Mimic::new(1, 1.0, 0.0)),
            TreeJoint::new(slide, Some(0)).mimicking(Mimic::new(0, 1.0, 0.0)),
        ];
        assert_eq!(
            DynTree::new(looped, vec![]).unwrap_err(),
            TreeError::MimicLoop { index: 0 }
        );
        let backwards = vec![TreeJoint::new(slide, Some(0))];
        assert_eq!(
            DynTree::new(backwards, vec![]).unwrap_err(),
            TreeError::ParentNotBefore {
                index: 0,
                parent: 0
            }
        );
    }

    #[test]
    fn try_forms_and_panics_give_both_lengths() {
        let mut rng = Rng::new(105);
        let tree = random_dyn_tree(&mut rng, 6);
        let expected = ThetaLengthError {
            expected: 4,
            found: 2,
        };
        assert_eq!(tree.try_frame_poses(&[0.0; 2]), Err(expected));
        assert_eq!(tree.try_frame_spatial_jacobians(&[0.0; 2]), Err(expected));
        assert_eq!(tree.try_frame_body_jacobians(&[0.0; 2]), Err(expected));
        let theta = [0.1; 4];
        assert_eq!(tree.try_frame_poses(&theta), Ok(tree.frame_poses(&theta)));
        let result = std::panic::catch_unwind(|| tree.frame_spatial_jacobians(&[0.0; 7]));
        let message = *result.unwrap_err().downcast::<String>().unwrap();
        assert_eq!(
            message,
            "theta has 7 values, expected 4 (one per degree of freedom)"
        );
    }

    #[test]
    fn names_default_and_can_be_given() {
        let mut rng = Rng::new(106);
        let tree = random_dyn_tree(&mut rng, 3);
        assert_eq!(tree.joint_names(), ["joint_1", "joint_2"]);
        assert_eq!(tree.frame_names(), ["frame_1", "frame_2", "frame_3"]);
        let tree = tree
            .with_joint_names(vec!["a".into(), "b".into()])
            .with_frame_names(vec!["x".into(), "y".into(), "z".into()]);
        assert_eq!(tree.joint_names(), ["a", "b"]);
        assert_eq!(tree.frame_names(), ["x", "y", "z"]);
    }
}
