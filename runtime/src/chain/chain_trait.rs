//! The interface every kinematic chain implements.

use nalgebra::{SMatrix, Vector3};

use crate::chain::point_jacobian::{hybrid_jacobian_from_spatial, point_jacobian_from_spatial};
use crate::geometry::se3::Se3;
use crate::scalar::real::Real;

/// The pose of the tool and both manipulator Jacobians at one configuration,
/// as returned by [`Chain::kinematics`].
///
/// Both Jacobians are 6 x N with rows [v; ω] (linear first) and column i
/// belonging to joint i: ξ^s = J^s θ̇ is the spatial velocity (ġ_e g_e⁻¹)^∨
/// in the base frame, ξ^b = J^b θ̇ the body velocity (g_e⁻¹ ġ_e)^∨ in the
/// tool frame, and J^s = Ad_{g_e} J^b.
///
/// # Example
///
/// ```
/// use screwgen::{Chain, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::Vector3;
///
/// let chain = PoeChain::new([Joint::prismatic(Vector3::x())], Se3::identity())?;
/// let all = chain.kinematics(&[0.25]);
/// assert_eq!(all.pose.translation, Vector3::new(0.25, 0.0, 0.0));
/// assert_eq!(all.spatial_jacobian, all.pose.adjoint() * all.body_jacobian);
/// # Ok::<(), screwgen::ChainError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseAndJacobians<T: Real, const N: usize> {
    /// g_e(θ).
    pub pose: Se3<T>,
    /// J^s(θ), 6 x N, rows [v; ω].
    pub spatial_jacobian: SMatrix<T, 6, N>,
    /// J^b(θ), 6 x N, rows [v; ω].
    pub body_jacobian: SMatrix<T, 6, N>,
}

/// A serial chain of `N` one-degree-of-freedom joints in product-of-exponentials form.
///
/// With ξ_i the twist [v; ω] of joint i at θ = 0 in the base frame and g0
/// the tool pose at θ = 0, g_e(θ) = exp(ξ_1 θ_1) ... exp(ξ_N θ_N) g0. The
/// Jacobians are 6 x N, rows [v; ω]. `#[derive(Kinematics)]` implements it
/// with unrolled code; [`PoeChain`](crate::PoeChain) with loops.
///
/// # Example
///
/// ```
/// use screwgen::{Chain, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::Vector3;
///
/// // Generic code works with any chain, generated or run-time.
/// fn reach<C: Chain<2, Scalar = f64>>(chain: &C) -> f64 {
///     chain.forward_kinematics(&[0.0, 0.0]).translation.norm()
/// }
/// let slides = PoeChain::new([Joint::prismatic(Vector3::x()); 2], Se3::identity())?;
/// assert_eq!(reach(&slides), 0.0);
/// # Ok::<(), screwgen::ChainError>(())
/// ```
pub trait Chain<const N: usize> {
    /// The scalar the chain computes in (`f64` or `f32`).
    type Scalar: Real;

    /// g_e(θ) = exp(ξ_1 θ_1) ... exp(ξ_N θ_N) g0, the tool pose in the base
    /// frame.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let arm = PoeChain::new(
    ///     [Joint::revolute(Vector3::z(), Vector3::zeros())],
    ///     Se3::from_parts(Matrix3::identity(), Vector3::x()),
    /// )?;
    /// let tip = arm.forward_kinematics(&[core::f64::consts::FRAC_PI_2]).translation;
    /// assert!((tip - Vector3::y()).norm() < 1e-15);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn forward_kinematics(&self, theta: &[Self::Scalar; N]) -> Se3<Self::Scalar>;

    /// J^s(θ), 6 x N, rows [v; ω]: column i is
    /// Ad_{exp(ξ_1 θ_1) ... exp(ξ_{i-1} θ_{i-1})} ξ_i, the twist of joint i
    /// at the current configuration, in the base frame.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3, Twist};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = PoeChain::new(
    ///     [Joint::revolute(Vector3::z(), Vector3::zeros()), Joint::prismatic(Vector3::x())],
    ///     Se3::identity(),
    /// )?;
    /// // After a quarter turn of the first joint, the slide points along y.
    /// let js = arm.spatial_jacobian(&[core::f64::consts::FRAC_PI_2, 0.0]);
    /// let column: Twist<f64> = js.column(1).into_owned();
    /// assert!((column - Twist::new(0.0, 1.0, 0.0, 0.0, 0.0, 0.0)).norm() < 1e-15);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn spatial_jacobian(&self, theta: &[Self::Scalar; N]) -> SMatrix<Self::Scalar, 6, N>;

    /// J^b(θ), 6 x N, rows [v; ω]: column i is
    /// Ad^{-1}_{exp(ξ_i θ_i) ... exp(ξ_N θ_N) g0} ξ_i, the twist of joint i in
    /// the tool frame.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3, Twist};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// // A link of length 1 about z: in the tool frame the tip always moves along its y.
    /// let arm = PoeChain::new(
    ///     [Joint::revolute(Vector3::z(), Vector3::zeros())],
    ///     Se3::from_parts(Matrix3::identity(), Vector3::x()),
    /// )?;
    /// let jb = arm.body_jacobian(&[0.7]);
    /// let column: Twist<f64> = jb.column(0).into_owned();
    /// assert!((column - Twist::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0)).norm() < 1e-15);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn body_jacobian(&self, theta: &[Self::Scalar; N]) -> SMatrix<Self::Scalar, 6, N>;

    /// g_e, J^s and J^b together; implementations share the work.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = PoeChain::new([Joint::revolute(Vector3::z(), Vector3::x())], Se3::identity())?;
    /// let all = arm.kinematics(&[0.3]);
    /// assert_eq!(all.pose, arm.forward_kinematics(&[0.3]));
    /// assert_eq!(all.spatial_jacobian, arm.spatial_jacobian(&[0.3]));
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn kinematics(&self, theta: &[Self::Scalar; N]) -> PoseAndJacobians<Self::Scalar, N> {
        PoseAndJacobians {
            pose: self.forward_kinematics(theta),
            spatial_jacobian: self.spatial_jacobian(theta),
            body_jacobian: self.body_jacobian(theta),
        }
    }

    /// The limits `[lower, upper]` of each joint's θ (radians or metres), `None`
    /// where a joint is unbounded. The default is unbounded everywhere; the
    /// derive returns the `limits = [lo, hi]` of its joints.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = PoeChain::new(
    ///     [Joint::revolute(Vector3::z(), Vector3::zeros()).with_limits(-1.0, 2.0)],
    ///     Se3::identity(),
    /// )?;
    /// assert_eq!(arm.joint_limits(), [Some([-1.0, 2.0])]);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn joint_limits(&self) -> [Option<[Self::Scalar; 2]>; N] {
        [None; N]
    }

    /// The coordinate Jacobian ∂p/∂θ (3 x N) of the point fixed on the tool
    /// at `point` (tool-frame coordinates p^b; zero for the tool origin):
    /// ṗ^s = J_p θ̇ is its velocity in the base frame. Column i is
    /// v_i + ω_i × p^s for the column [v_i; ω_i] of J^s, with
    /// p^s = g_e p^b. It is the top three rows of
    /// [`Chain::hybrid_jacobian`].
    ///
    /// The default derives it from [`Chain::forward_kinematics`] and
    /// [`Chain::spatial_jacobian`]; an implementation may compute it
    /// directly.
    ///
    /// # Example
    ///
    /// The planar RR example: the top two rows are its coordinate Jacobian
    /// [[−l1 s1 − l2 s12, −l2 s12], [l1 c1 + l2 c12, l2 c12]].
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let (l1, l2) = (1.0, 0.5);
    /// let arm = PoeChain::new(
    ///     [
    ///         Joint::revolute(Vector3::z(), Vector3::zeros()),
    ///         Joint::revolute(Vector3::z(), Vector3::new(l1, 0.0, 0.0)),
    ///     ],
    ///     Se3::from_parts(Matrix3::identity(), Vector3::new(l1 + l2, 0.0, 0.0)),
    /// )?;
    /// let (t1, t2): (f64, f64) = (0.3, 0.4);
    /// let jp = arm.point_jacobian(&[t1, t2], &Vector3::zeros());
    /// let (s1, c1, s12, c12) = (t1.sin(), t1.cos(), (t1 + t2).sin(), (t1 + t2).cos());
    /// assert!((jp[(0, 0)] - (-l1 * s1 - l2 * s12)).abs() < 1e-15);
    /// assert!((jp[(0, 1)] - (-l2 * s12)).abs() < 1e-15);
    /// assert!((jp[(1, 0)] - (l1 * c1 + l2 * c12)).abs() < 1e-15);
    /// assert!((jp[(1, 1)] - l2 * c12).abs() < 1e-15);
    /// assert_eq!(jp.row(2).amax(), 0.0);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn point_jacobian(
        &self,
        theta: &[Self::Scalar; N],
        point: &Vector3<Self::Scalar>,
    ) -> SMatrix<Self::Scalar, 3, N> {
        let pose = self.forward_kinematics(theta);
        let point = pose.rotation * point + pose.translation;
        point_jacobian_from_spatial(&self.spatial_jacobian(theta), &point)
    }

    /// The hybrid Jacobian (6 x N, rows [v; ω]) of the point fixed on the
    /// tool at `point` (tool-frame coordinates p^b; zero for the tool
    /// origin): [ṗ^s; ω^s] = J_h θ̇, the point's velocity and the tool's
    /// angular velocity, both in base axes. It is J^s with its reference
    /// point moved from the base origin to p^s = g_e p^b,
    /// J_h = [[I, −p̂^s], [0, I]] J^s, and equally
    /// [[R, 0], [0, R]] [[I, −p̂^b], [0, I]] J^b.
    ///
    /// The default derives it from [`Chain::forward_kinematics`] and
    /// [`Chain::spatial_jacobian`]; an implementation may compute it
    /// directly.
    ///
    /// # The Jacobians of other libraries
    ///
    /// Every peer's Jacobian is one of three, up to the order of its rows
    /// (here ξ = [v; ω], p_e the tool origin in the base frame, R its
    /// rotation):
    ///
    /// | library, call | what it returns | rows | in screwgen |
    /// |---|---|---|---|
    /// | Pinocchio `getFrameJacobian(.., WORLD)` | J^s: twist in the base frame, reference point the base origin | [v; ω] | [`Chain::spatial_jacobian`] |
    /// | Pinocchio `.., LOCAL` | J^b: twist in the tool frame | [v; ω] | [`Chain::body_jacobian`] |
    /// | Pinocchio `.., LOCAL_WORLD_ALIGNED` | ṗ_e and ω in base axes | [v; ω] | `hybrid_jacobian(θ, &Vector3::zeros())` |
    /// | KDL `ChainJntToJacSolver::JntToJac` | ṗ_e and ω in base axes (reference point the tool origin) | [v; ω] | `hybrid_jacobian(θ, &Vector3::zeros())` |
    /// | `k` crate `k::jacobian` | ṗ_e and ω in base axes | [v; ω] | `hybrid_jacobian(θ, &Vector3::zeros())` |
    /// | Modern Robotics `JacobianSpace` | J^s | [ω; v] | `spatial_jacobian`, row blocks swapped |
    /// | Modern Robotics `JacobianBody` | J^b | [ω; v] | `body_jacobian`, row blocks swapped |
    /// | Robotics Toolbox `jacob0` | ṗ_e and ω in base axes | [v; ω] | `hybrid_jacobian(θ, &Vector3::zeros())` |
    /// | Robotics Toolbox `jacobe` | Rᵀ ṗ_e and Rᵀ ω, i.e. J^b | [v; ω] | [`Chain::body_jacobian`] |
    /// | a textbook's ∂p/∂θ (the planar RR example) | ṗ of one point | v | [`Chain::point_jacobian`] |
    ///
    /// The three are related by J^s = Ad_{g_e} J^b and
    /// J_h = [[I, −p̂_e], [0, I]] J^s = [[R, 0], [0, R]] J^b: the angular rows
    /// of J^s and J_h agree; their linear rows differ by p_e × ω
    /// (J^s_v = J_h,v + p̂_e J_ω).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// // One joint about z through the origin, the tool 1 m along x.
    /// let arm = PoeChain::new(
    ///     [Joint::revolute(Vector3::z(), Vector3::zeros())],
    ///     Se3::from_parts(Matrix3::identity(), Vector3::x()),
    /// )?;
    /// let hybrid = arm.hybrid_jacobian(&[0.0], &Vector3::zeros());
    /// // The tool origin moves along +y at 1 m/rad, turning about z.
    /// assert_eq!(hybrid.column(0).as_slice(), &[0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    /// // J^s describes the same motion about the base origin: no linear part.
    /// assert_eq!(arm.spatial_jacobian(&[0.0]).column(0).as_slice(), &[0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn hybrid_jacobian(
        &self,
        theta: &[Self::Scalar; N],
        point: &Vector3<Self::Scalar>,
    ) -> SMatrix<Self::Scalar, 6, N> {
        let pose = self.forward_kinematics(theta);
        let point = pose.rotation * point + pose.translation;
        hybrid_jacobian_from_spatial(&self.spatial_jacobian(theta), &point)
    }
}
