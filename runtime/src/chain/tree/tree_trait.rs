//! The interface of a kinematic tree: every frame of a whole robot at once,
//! and one frame of it seen as a [`Chain`].

use nalgebra::SMatrix;

use crate::chain::serial::chain_trait::{Chain, PoseAndJacobians};
use crate::chain::tree::buffer::{KinematicsBuffer, PosesAndSpatialBuffer};
use crate::geometry::se3::Se3;
use crate::scalar::real::Real;

/// A kinematic tree with `N` independent joints and `F` frames, in
/// product-of-exponentials form: a whole robot (two arms on a torso, a
/// humanoid's hands, feet and head, every link of an arm) evaluated at once.
///
/// Each joint has a parent joint (or the base) and each frame k sits behind
/// one joint. With ξ_j the twist [v; ω] of joint j at θ = 0 in the base
/// frame, g0_k the pose of frame k at θ = 0 and path(k) the joints from the
/// base to frame k:
///
/// - g_k(θ) = Π_{j ∈ path(k)} exp(ξ_j θ_j) g0_k, base to frame;
/// - J^s_k(θ), 6 x N: the column of joint i is
///   Ad_{Π_{j ∈ path(k), before i}} ξ_i for i on path(k) and exactly zero
///   for a joint that does not move frame k;
/// - J^b_k(θ) = Ad⁻¹_{g_k} J^s_k, 6 x N, rows [v; ω] like J^s_k.
///
/// A mimic joint moves by θ_mimic = multiplier · θ_master + offset: it has no
/// entry in θ and its column is added, times its multiplier, to its
/// master's column (∂g/∂θ_master gains multiplier · ∂g/∂θ_mimic).
///
/// `#[derive(Kinematics)]` with `frames = [..]` implements it with unrolled
/// code sharing the common trunk; [`PoeTree`](crate::PoeTree) with loops.
/// [`Tree::frame`] views one frame as a [`Chain<N>`], so `solve_ik`,
/// statics, `JacobianSvd` and inverse velocity work on it unchanged.
///
/// # Big robots: the sines and cosines in SIMD lanes
///
/// A generated `f64` tree computes the sine and cosine of every joint first.
/// With screwgen's `simd` and `std` features on an x86 CPU with AVX2 and FMA
/// (asked once, then cached, as the batch API does) its methods compute them
/// four at a time in SIMD lanes (a 29-joint humanoid: 8 lane evaluations
/// instead of 29 scalar ones) and run the rest of the unrolled code, the same
/// operations in the same order; with AVX-512 too, the whole method
/// compiled for it, eight angles at a time. The lane kernel is
/// within 2 ulp of `f64::sin_cos`, as the scalar one is, so the results
/// agree with the scalar path to about 1e-15 (tested to 1e-12 on the
/// catalog's trees). Everywhere else (other CPUs, no `simd`, no_std and
/// `f32` builds) the methods take the scalar path, one `sin_cos` per joint,
/// as before. Nothing to call: the `Tree` methods choose.
///
/// # Several frames at once: stacked Jacobians
///
/// To move two hands together, stack their Jacobians: with e_k the error
/// twist of hand k (for example Ad_{g_k} log(g_k⁻¹ g_k,target)) and J^s_k
/// its spatial Jacobian, solve the 12 x N system [J^s_1; J^s_2] Δθ = [e_1; e_2]
/// by damped least squares, Δθ = Jᵀ (J Jᵀ + λ² I)⁻¹ e, and repeat. Both
/// hands share the trunk's joints, so the solution trades them off; weight a
/// row block to favour one hand. [`Tree::frame_kinematics`] gives every
/// frame's pose and Jacobians in one pass for each step.
///
/// # Example
///
/// Two hands on one waist: a revolute waist about z and one slide per arm.
/// A few damped least-squares steps on the stacked position rows reach a
/// target for each hand.
///
/// ```
/// use screwgen::{Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::{Matrix3, SMatrix, SVector, Vector3};
///
/// let tree = PoeTree::<f64, 3, 2>::new(
///     [
///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None),
///         TreeJoint::new(Joint::prismatic(Vector3::y()), Some(0)),
///         TreeJoint::new(Joint::prismatic(-Vector3::y()), Some(0)),
///     ],
///     [
///         TreeFrame::new(Some(1), Se3::from_parts(Matrix3::identity(), Vector3::new(0.3, 0.5, 0.0))),
///         TreeFrame::new(Some(2), Se3::from_parts(Matrix3::identity(), Vector3::new(0.3, -0.5, 0.0))),
///     ],
/// )?;
/// let targets = [Vector3::new(0.1, 0.8, 0.0), Vector3::new(0.3, -0.5, 0.0)];
/// let mut theta = [0.0; 3];
/// for _ in 0..50 {
///     let all = tree.frame_kinematics(&theta);
///     // Stack the linear rows of each hand's hybrid Jacobian (point velocity).
///     let mut jacobian = SMatrix::<f64, 6, 3>::zeros();
///     let mut error = SVector::<f64, 6>::zeros();
///     for (k, (frame, target)) in all.iter().zip(&targets).enumerate() {
///         let p = frame.pose.translation;
///         for i in 0..3 {
///             let column = frame.spatial_jacobian.column(i);
///             let v = Vector3::new(column[0], column[1], column[2]);
///             let w = Vector3::new(column[3], column[4], column[5]);
///             let point_velocity = v + w.cross(&p);
///             jacobian.fixed_view_mut::<3, 1>(3 * k, i).copy_from(&point_velocity);
///         }
///         error.fixed_rows_mut::<3>(3 * k).copy_from(&(target - p));
///     }
///     let damped = jacobian * jacobian.transpose() + SMatrix::<f64, 6, 6>::identity() * 1e-6;
///     let step = jacobian.transpose() * damped.lu().solve(&error).unwrap();
///     for i in 0..3 {
///         theta[i] += step[i];
///     }
/// }
/// let poses = tree.frame_poses(&theta);
/// // The two targets are not both reachable exactly (the waist is shared):
/// // least squares balances the two hands.
/// let (left, right) = ((poses[0].translation - targets[0]).norm(), (poses[1].translation - targets[1]).norm());
/// assert!(left + right < 0.3, "{left} {right}");
/// # Ok::<(), screwgen::TreeError>(())
/// ```
pub trait Tree<const N: usize, const F: usize> {
    /// The scalar the tree computes in (`f64` or `f32`).
    type Scalar: Real;

    /// g_k(θ) for every frame k, in the order of the frames, each in the
    /// base frame.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = TreeJoint::new(Joint::prismatic(Vector3::x()), None);
    /// let tree = PoeTree::<f64, 1, 2>::new(
    ///     [slide],
    ///     [TreeFrame::new(None, Se3::identity()), TreeFrame::new(Some(0), Se3::identity())],
    /// )?;
    /// let [base, moved] = tree.frame_poses(&[0.5]);
    /// assert_eq!(base.translation, Vector3::zeros());
    /// assert_eq!(moved.translation, Vector3::new(0.5, 0.0, 0.0));
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    fn frame_poses(&self, theta: &[Self::Scalar; N]) -> [Se3<Self::Scalar>; F];

    /// J^s_k(θ) for every frame k, each 6 x N with rows [v; ω]; the column
    /// of a joint that does not move frame k is exactly zero.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// // Two slides on the base, one frame on each.
    /// let tree = PoeTree::<f64, 2, 2>::new(
    ///     [
    ///         TreeJoint::new(Joint::prismatic(Vector3::x()), None),
    ///         TreeJoint::new(Joint::prismatic(Vector3::y()), None),
    ///     ],
    ///     [TreeFrame::new(Some(0), Se3::identity()), TreeFrame::new(Some(1), Se3::identity())],
    /// )?;
    /// let [first, second] = tree.frame_spatial_jacobians(&[0.1, 0.2]);
    /// assert_eq!(first.column(0).as_slice(), &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    /// assert_eq!(first.column(1).amax(), 0.0);
    /// assert_eq!(second.column(0).amax(), 0.0);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    fn frame_spatial_jacobians(
        &self,
        theta: &[Self::Scalar; N],
    ) -> [SMatrix<Self::Scalar, 6, N>; F];

    /// J^b_k(θ) for every frame k, each 6 x N with rows [v; ω], in frame
    /// k's own axes; the column of a joint that does not move frame k is
    /// exactly zero.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint, Twist};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// // A link of length 1 about z: in its own frame the tip moves along y.
    /// let tree = PoeTree::<f64, 1, 1>::new(
    ///     [TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None)],
    ///     [TreeFrame::new(Some(0), Se3::from_parts(Matrix3::identity(), Vector3::x()))],
    /// )?;
    /// let [body] = tree.frame_body_jacobians(&[0.7]);
    /// let column: Twist<f64> = body.column(0).into_owned();
    /// assert!((column - Twist::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0)).norm() < 1e-15);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    fn frame_body_jacobians(&self, theta: &[Self::Scalar; N]) -> [SMatrix<Self::Scalar, 6, N>; F];

    /// Every frame's pose and both Jacobians together; implementations share
    /// every intermediate (the default calls the three methods).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let tree = PoeTree::<f64, 1, 1>::new(
    ///     [TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::x()), None)],
    ///     [TreeFrame::new(Some(0), Se3::identity())],
    /// )?;
    /// let [all] = tree.frame_kinematics(&[0.3]);
    /// assert_eq!(all.pose, tree.frame_poses(&[0.3])[0]);
    /// assert_eq!(all.spatial_jacobian, tree.frame_spatial_jacobians(&[0.3])[0]);
    /// assert!((all.spatial_jacobian - all.pose.adjoint() * all.body_jacobian).amax() < 1e-15);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    fn frame_kinematics(
        &self,
        theta: &[Self::Scalar; N],
    ) -> [PoseAndJacobians<Self::Scalar, N>; F] {
        let poses = self.frame_poses(theta);
        let spatial = self.frame_spatial_jacobians(theta);
        let body = self.frame_body_jacobians(theta);
        core::array::from_fn(|k| PoseAndJacobians {
            pose: poses[k],
            spatial_jacobian: spatial[k],
            body_jacobian: body[k],
        })
    }

    /// g_k(θ) and J^s_k(θ) of every frame in one pass: what a controller or a
    /// planner's collision and reach checks use, without the J^b of
    /// [`Tree::frame_kinematics`]. The default calls [`Tree::frame_poses`]
    /// and [`Tree::frame_spatial_jacobians`]; the derive computes both
    /// together, sharing every prefix product.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let tree = PoeTree::<f64, 1, 2>::new(
    ///     [TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None)],
    ///     [
    ///         TreeFrame::new(Some(0), Se3::identity()),
    ///         TreeFrame::new(None, Se3::identity()),
    ///     ],
    /// )?;
    /// let (poses, spatial) = tree.frame_poses_and_spatial_jacobians(&[0.4]);
    /// assert_eq!(poses, tree.frame_poses(&[0.4]));
    /// assert_eq!(spatial, tree.frame_spatial_jacobians(&[0.4]));
    /// // The second frame sits on the base: no joint moves it.
    /// assert_eq!(spatial[1].amax(), 0.0);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    // The pair reads plainer than an alias named for it.
    #[allow(clippy::type_complexity)]
    fn frame_poses_and_spatial_jacobians(
        &self,
        theta: &[Self::Scalar; N],
    ) -> ([Se3<Self::Scalar>; F], [SMatrix<Self::Scalar, 6, N>; F]) {
        (self.frame_poses(theta), self.frame_spatial_jacobians(theta))
    }

    /// [`Tree::frame_kinematics`] written into `out`, a buffer kept from
    /// call to call: a control loop allocates and copies nothing. A
    /// generated `f64` tree writes only the entries that depend on θ, and
    /// leaves its structurally zero Jacobian columns and constant entries
    /// as the buffer holds them (zero and constant since the buffer's first
    /// call; [`TreeBuffer`](crate::TreeBuffer) says why that cannot go wrong); the default
    /// writes the whole value of [`Tree::frame_kinematics`].
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, KinematicsBuffer, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let tree = PoeTree::<f64, 1, 2>::new(
    ///     [TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::x()), None)],
    ///     [TreeFrame::new(Some(0), Se3::identity()), TreeFrame::new(None, Se3::identity())],
    /// )?;
    /// let mut out = KinematicsBuffer::<_, 1, 2>::new();
    /// tree.frame_kinematics_into(&[0.3], &mut out);
    /// assert_eq!(*out, tree.frame_kinematics(&[0.3]));
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    fn frame_kinematics_into(
        &self,
        theta: &[Self::Scalar; N],
        out: &mut KinematicsBuffer<Self, N, F>,
    ) where
        Self: Sized,
    {
        *out.value_mut() = self.frame_kinematics(theta);
    }

    /// [`Tree::frame_poses_and_spatial_jacobians`] written into `out`, a
    /// buffer kept from call to call, as [`Tree::frame_kinematics_into`]
    /// does: a generated `f64` tree writes only the entries that depend on
    /// θ; the default the whole value.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeTree, PosesAndSpatialBuffer, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let tree = PoeTree::<f64, 1, 2>::new(
    ///     [TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::x()), None)],
    ///     [TreeFrame::new(Some(0), Se3::identity()), TreeFrame::new(None, Se3::identity())],
    /// )?;
    /// let mut out = PosesAndSpatialBuffer::<_, 1, 2>::new();
    /// tree.frame_poses_and_spatial_jacobians_into(&[0.3], &mut out);
    /// assert_eq!(*out, tree.frame_poses_and_spatial_jacobians(&[0.3]));
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    fn frame_poses_and_spatial_jacobians_into(
        &self,
        theta: &[Self::Scalar; N],
        out: &mut PosesAndSpatialBuffer<Self, N, F>,
    ) where
        Self: Sized,
    {
        *out.value_mut() = self.frame_poses_and_spatial_jacobians(theta);
    }

    /// g_k(θ) of frame `frame` alone. The default takes it from
    /// [`Tree::frame_poses`]; implementations compute only its path.
    ///
    /// # Panics
    ///
    /// If `frame` ≥ F.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let tree = PoeTree::<f64, 1, 1>::new(
    ///     [TreeJoint::new(Joint::prismatic(Vector3::z()), None)],
    ///     [TreeFrame::new(Some(0), Se3::identity())],
    /// )?;
    /// assert_eq!(tree.frame_pose(0, &[0.25]).translation, Vector3::new(0.0, 0.0, 0.25));
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    fn frame_pose(&self, frame: usize, theta: &[Self::Scalar; N]) -> Se3<Self::Scalar> {
        self.frame_poses(theta)[frame]
    }

    /// J^s_k(θ) of frame `frame` alone (6 x N, rows [v; ω]). The default
    /// takes it from [`Tree::frame_spatial_jacobians`].
    ///
    /// # Panics
    ///
    /// If `frame` ≥ F.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let tree = PoeTree::<f64, 1, 1>::new(
    ///     [TreeJoint::new(Joint::prismatic(Vector3::z()), None)],
    ///     [TreeFrame::new(Some(0), Se3::identity())],
    /// )?;
    /// assert_eq!(tree.frame_spatial_jacobian(0, &[0.25]).column(0).as_slice(), &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    fn frame_spatial_jacobian(
        &self,
        frame: usize,
        theta: &[Self::Scalar; N],
    ) -> SMatrix<Self::Scalar, 6, N> {
        self.frame_spatial_jacobians(theta)[frame]
    }

    /// J^b_k(θ) of frame `frame` alone (6 x N, rows [v; ω]). The default
    /// takes it from [`Tree::frame_body_jacobians`].
    ///
    /// # Panics
    ///
    /// If `frame` ≥ F.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let tree = PoeTree::<f64, 1, 1>::new(
    ///     [TreeJoint::new(Joint::prismatic(Vector3::z()), None)],
    ///     [TreeFrame::new(Some(0), Se3::identity())],
    /// )?;
    /// assert_eq!(tree.frame_body_jacobian(0, &[0.25]).column(0).as_slice(), &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    fn frame_body_jacobian(
        &self,
        frame: usize,
        theta: &[Self::Scalar; N],
    ) -> SMatrix<Self::Scalar, 6, N> {
        self.frame_body_jacobians(theta)[frame]
    }

    /// The pose and both Jacobians of frame `frame` alone. The default takes
    /// them from [`Tree::frame_kinematics`].
    ///
    /// # Panics
    ///
    /// If `frame` ≥ F.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let tree = PoeTree::<f64, 1, 1>::new(
    ///     [TreeJoint::new(Joint::prismatic(Vector3::z()), None)],
    ///     [TreeFrame::new(Some(0), Se3::identity())],
    /// )?;
    /// let all = tree.frame_pose_and_jacobians(0, &[0.25]);
    /// assert_eq!(all.pose, tree.frame_pose(0, &[0.25]));
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    fn frame_pose_and_jacobians(
        &self,
        frame: usize,
        theta: &[Self::Scalar; N],
    ) -> PoseAndJacobians<Self::Scalar, N> {
        self.frame_kinematics(theta)[frame]
    }

    /// The old name of [`Tree::frame_pose`].
    #[deprecated(note = "renamed `frame_pose`: one frame's, beside `frame_poses`")]
    fn pose_of(&self, frame: usize, theta: &[Self::Scalar; N]) -> Se3<Self::Scalar> {
        self.frame_pose(frame, theta)
    }

    /// The old name of [`Tree::frame_spatial_jacobian`].
    #[deprecated(note = "renamed `frame_spatial_jacobian`")]
    fn spatial_jacobian_of(
        &self,
        frame: usize,
        theta: &[Self::Scalar; N],
    ) -> SMatrix<Self::Scalar, 6, N> {
        self.frame_spatial_jacobian(frame, theta)
    }

    /// The old name of [`Tree::frame_body_jacobian`].
    #[deprecated(note = "renamed `frame_body_jacobian`")]
    fn body_jacobian_of(
        &self,
        frame: usize,
        theta: &[Self::Scalar; N],
    ) -> SMatrix<Self::Scalar, 6, N> {
        self.frame_body_jacobian(frame, theta)
    }

    /// The old name of [`Tree::frame_pose_and_jacobians`].
    #[deprecated(note = "renamed `frame_pose_and_jacobians`")]
    fn kinematics_of(
        &self,
        frame: usize,
        theta: &[Self::Scalar; N],
    ) -> PoseAndJacobians<Self::Scalar, N> {
        self.frame_pose_and_jacobians(frame, theta)
    }

    /// The limits `[lower, upper]` of each independent joint's θ, `None`
    /// where a joint is unbounded (the default: unbounded everywhere).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = Joint::prismatic(Vector3::z()).with_limits(0.0, 0.5);
    /// let tree = PoeTree::<f64, 1, 1>::new(
    ///     [TreeJoint::new(slide, None)],
    ///     [TreeFrame::new(Some(0), Se3::identity())],
    /// )?;
    /// assert_eq!(Tree::joint_limits(&tree), [Some([0.0, 0.5])]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    fn joint_limits(&self) -> [Option<[Self::Scalar; 2]>; N] {
        [None; N]
    }

    /// The largest |θ̇| of each independent joint (rad/s, or m/s), `None`
    /// where unbounded (the default: unbounded everywhere). A mimic joint's
    /// own limit bounds its master's rate too, divided by |multiplier|:
    /// [`PoeTree`](crate::PoeTree) reports the smaller of the two.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, Mimic, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let finger = Joint::prismatic(Vector3::y()).with_velocity_limit(0.2);
    /// let tree = PoeTree::<f64, 1, 2, 2>::new(
    ///     [
    ///         TreeJoint::new(finger, None),
    ///         // The second finger follows at twice the rate, at most 0.3 m/s.
    ///         TreeJoint::new(Joint::prismatic(-Vector3::y()).with_velocity_limit(0.3), None)
    ///             .mimicking(Mimic::new(0, 2.0, 0.0)),
    ///     ],
    ///     [TreeFrame::new(Some(0), Se3::identity()), TreeFrame::new(Some(1), Se3::identity())],
    /// )?;
    /// assert_eq!(Tree::joint_velocity_limits(&tree), [Some(0.15)]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    fn joint_velocity_limits(&self) -> [Option<Self::Scalar>; N] {
        [None; N]
    }

    /// The largest |τ| of each independent joint (N·m, or N), `None` where
    /// unbounded (the default: unbounded everywhere). A mimic joint's
    /// effort limit is its own actuator's and is not folded into its
    /// master's.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let lift = Joint::prismatic(Vector3::z()).with_effort_limit(2000.0);
    /// let tree = PoeTree::<f64, 1, 1>::new(
    ///     [TreeJoint::new(lift, None)],
    ///     [TreeFrame::new(Some(0), Se3::identity())],
    /// )?;
    /// assert_eq!(Tree::joint_effort_limits(&tree), [Some(2000.0)]);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    fn joint_effort_limits(&self) -> [Option<Self::Scalar>; N] {
        [None; N]
    }

    /// Frame `frame` of the tree as a serial [`Chain<N>`] over the whole θ:
    /// its forward kinematics is g_k, its Jacobians J^s_k and J^b_k (zero
    /// columns for joints off its path), its limits the tree's. Nothing is
    /// copied: the view borrows the tree.
    ///
    /// # Panics
    ///
    /// If `frame` ≥ F.
    ///
    /// # Example
    ///
    /// IK on one hand of a tree, with the chain solver.
    ///
    /// ```
    /// use screwgen::{solve_ik, Chain, IkOptions, Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let tree = PoeTree::<f64, 2, 2>::new(
    ///     [
    ///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None),
    ///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::x()), Some(0)),
    ///     ],
    ///     [
    ///         TreeFrame::new(Some(0), Se3::from_parts(Matrix3::identity(), Vector3::x())),
    ///         TreeFrame::new(Some(1), Se3::from_parts(Matrix3::identity(), Vector3::new(2.0, 0.0, 0.0))),
    ///     ],
    /// )?;
    /// let hand = tree.frame(1);
    /// let target = hand.forward_kinematics(&[0.4, -0.3]);
    /// let solution = solve_ik(&hand, &target, &[0.1, 0.1], &IkOptions::default()).unwrap();
    /// assert!(solution.status.is_converged());
    /// assert!((hand.forward_kinematics(&solution.theta).translation - target.translation).norm() < 1e-6);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    fn frame(&self, frame: usize) -> FrameChain<'_, Self, N, F>
    where
        Self: Sized,
    {
        assert!(frame < F, "frame {frame} of a tree with {F} frames");
        FrameChain { tree: self, frame }
    }
}

/// One frame of a [`Tree`] seen as a serial [`Chain<N>`] over the tree's
/// whole θ, made by [`Tree::frame`]: g_e is the frame's pose g_k, J^s and
/// J^b are 6 x N with zero columns for the joints that do not move it.
///
/// # Example
///
/// ```
/// use screwgen::{Chain, Joint, JacobianSvd, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::Vector3;
///
/// let tree = PoeTree::<f64, 2, 2>::new(
///     [
///         TreeJoint::new(Joint::prismatic(Vector3::x()), None),
///         TreeJoint::new(Joint::prismatic(Vector3::y()), None),
///     ],
///     [TreeFrame::new(Some(0), Se3::identity()), TreeFrame::new(Some(1), Se3::identity())],
/// )?;
/// let first = tree.frame(0);
/// assert_eq!(first.index(), 0);
/// // Joint 2 does not move frame 1: its column is zero, the rank is 1.
/// let svd = JacobianSvd::new(&first.spatial_jacobian(&[0.0, 0.0])).unwrap();
/// assert_eq!(svd.rank(1e-12), 1);
/// # Ok::<(), screwgen::TreeError>(())
/// ```
#[derive(Debug)]
pub struct FrameChain<'a, R, const N: usize, const F: usize> {
    tree: &'a R,
    frame: usize,
}

impl<R, const N: usize, const F: usize> Clone for FrameChain<'_, R, N, F> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<R, const N: usize, const F: usize> Copy for FrameChain<'_, R, N, F> {}

impl<'a, R, const N: usize, const F: usize> FrameChain<'a, R, N, F> {
    /// The index of the frame in the tree's frames.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let tree = PoeTree::<f64, 1, 1>::new(
    ///     [TreeJoint::new(Joint::prismatic(Vector3::z()), None)],
    ///     [TreeFrame::new(Some(0), Se3::identity())],
    /// )?;
    /// assert_eq!(tree.frame(0).index(), 0);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn index(&self) -> usize {
        self.frame
    }

    /// The tree the frame belongs to.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let tree = PoeTree::<f64, 1, 1>::new(
    ///     [TreeJoint::new(Joint::prismatic(Vector3::z()), None)],
    ///     [TreeFrame::new(Some(0), Se3::identity())],
    /// )?;
    /// assert!(core::ptr::eq(tree.frame(0).tree(), &tree));
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    pub fn tree(&self) -> &'a R {
        self.tree
    }
}

impl<R: Tree<N, F>, const N: usize, const F: usize> Chain<N> for FrameChain<'_, R, N, F> {
    type Scalar = R::Scalar;

    fn forward_kinematics(&self, theta: &[R::Scalar; N]) -> Se3<R::Scalar> {
        self.tree.frame_pose(self.frame, theta)
    }

    fn spatial_jacobian(&self, theta: &[R::Scalar; N]) -> SMatrix<R::Scalar, 6, N> {
        self.tree.frame_spatial_jacobian(self.frame, theta)
    }

    fn body_jacobian(&self, theta: &[R::Scalar; N]) -> SMatrix<R::Scalar, 6, N> {
        self.tree.frame_body_jacobian(self.frame, theta)
    }

    fn kinematics(&self, theta: &[R::Scalar; N]) -> PoseAndJacobians<R::Scalar, N> {
        self.tree.frame_pose_and_jacobians(self.frame, theta)
    }

    fn joint_limits(&self) -> [Option<[R::Scalar; 2]>; N] {
        self.tree.joint_limits()
    }

    fn joint_velocity_limits(&self) -> [Option<R::Scalar>; N] {
        self.tree.joint_velocity_limits()
    }

    fn joint_effort_limits(&self) -> [Option<R::Scalar>; N] {
        self.tree.joint_effort_limits()
    }
}
