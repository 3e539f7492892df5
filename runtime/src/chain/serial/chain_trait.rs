//! The interface every kinematic chain implements.

use nalgebra::{SMatrix, SVector, Vector3};

use crate::chain::serial::derivatives::{
    body_jacobian_derivative_from_body, body_jacobian_hessian_from_body,
    hybrid_jacobian_derivative_from_spatial, hybrid_jacobian_hessian_from_hybrid,
    point_acceleration_from_hybrid, spatial_jacobian_derivative_from_spatial,
    spatial_jacobian_hessian_from_spatial, PointAcceleration,
};
use crate::chain::serial::point_jacobian::{
    hybrid_jacobian_from_spatial, point_jacobian_from_spatial,
};
use crate::geometry::se3::Se3;
use crate::geometry::twist::Twist;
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

/// The identity pose and zero Jacobians: the value to fill a batch's
/// outputs with before `Batch::kinematics` (feature `simd`) writes them.
///
/// ```
/// use screwgen::{PoseAndJacobians, Se3};
///
/// let all = PoseAndJacobians::<f64, 3>::default();
/// assert_eq!(all.pose, Se3::identity());
/// assert_eq!(all.spatial_jacobian.amax() + all.body_jacobian.amax(), 0.0);
/// ```
impl<T: Real, const N: usize> Default for PoseAndJacobians<T, N> {
    fn default() -> Self {
        Self {
            pose: Se3::identity(),
            spatial_jacobian: SMatrix::zeros(),
            body_jacobian: SMatrix::zeros(),
        }
    }
}

impl<T: Real, const N: usize> PoseAndJacobians<T, N> {
    /// The three from g_e and J^s, with J^b = Ad⁻¹_{g_e} J^s column by
    /// column (the run-time evaluators' route).
    pub(crate) fn from_spatial(pose: Se3<T>, spatial_jacobian: SMatrix<T, 6, N>) -> Self {
        let mut body_jacobian = SMatrix::<T, 6, N>::zeros();
        for index in 0..N {
            let column = spatial_jacobian.column(index).into_owned();
            body_jacobian.set_column(index, &pose.inverse_adjoint_apply(&column));
        }
        Self {
            pose,
            spatial_jacobian,
            body_jacobian,
        }
    }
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

    /// The largest |θ̇| of each joint (rad/s, or m/s for a prismatic joint),
    /// `None` where a joint is unbounded. The default is unbounded
    /// everywhere; the derive returns a URDF's `<limit velocity>` and the
    /// attribute's `velocity_limit`.
    /// [`scale_to_velocity_limits`](crate::scale_to_velocity_limits) keeps a
    /// joint-rate command within them.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = PoeChain::new(
    ///     [
    ///         Joint::revolute(Vector3::z(), Vector3::zeros()).with_velocity_limit(3.15),
    ///         Joint::prismatic(Vector3::x()),
    ///     ],
    ///     Se3::identity(),
    /// )?;
    /// assert_eq!(arm.joint_velocity_limits(), [Some(3.15), None]);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn joint_velocity_limits(&self) -> [Option<Self::Scalar>; N] {
        [None; N]
    }

    /// The largest |τ| of each joint (N·m, or N for a prismatic joint),
    /// `None` where a joint is unbounded. The default is unbounded
    /// everywhere; the derive returns a URDF's `<limit effort>` and the
    /// attribute's `effort_limit`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = PoeChain::new(
    ///     [Joint::revolute(Vector3::z(), Vector3::zeros()).with_effort_limit(150.0)],
    ///     Se3::identity(),
    /// )?;
    /// assert_eq!(arm.joint_effort_limits(), [Some(150.0)]);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn joint_effort_limits(&self) -> [Option<Self::Scalar>; N] {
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

    /// d/dt J^s(θ(t)) at joint rates θ̇, 6 x N, rows [v; ω]: Pinocchio's
    /// `WORLD` Jacobian time variation, KDL's `ChainJntToJacDotSolver` in its
    /// spatial representation. Column i moves by the Lie brackets of the
    /// columns before it: d/dt J^s_i = Σ_{k<i} [J^s_k, J^s_i] θ̇_k
    /// ([`se3_bracket`](crate::se3_bracket)), so column 1 is zero.
    ///
    /// The default computes it from [`Chain::spatial_jacobian`]; the derive
    /// generates it unrolled.
    ///
    /// # Example
    ///
    /// The planar RR example: J^s column 2 is [l1 s1, −l1 c1, 0, 0, 0, 1],
    /// so its derivative is θ̇1 [l1 c1, l1 s1, 0, 0, 0, 0].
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
    /// let (t1, rate1): (f64, f64) = (0.3, 2.0);
    /// let js_dot = arm.spatial_jacobian_derivative(&[t1, -0.4], &[rate1, 0.7]);
    /// assert_eq!(js_dot.column(0).amax(), 0.0);
    /// assert!((js_dot[(0, 1)] - rate1 * l1 * t1.cos()).abs() < 1e-15);
    /// assert!((js_dot[(1, 1)] - rate1 * l1 * t1.sin()).abs() < 1e-15);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn spatial_jacobian_derivative(
        &self,
        theta: &[Self::Scalar; N],
        theta_dot: &[Self::Scalar; N],
    ) -> SMatrix<Self::Scalar, 6, N> {
        spatial_jacobian_derivative_from_spatial(&self.spatial_jacobian(theta), theta_dot)
    }

    /// J^s(θ) and d/dt J^s at θ̇ together (see
    /// [`Chain::spatial_jacobian_derivative`]); implementations share the
    /// work.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = PoeChain::new(
    ///     [Joint::revolute(Vector3::z(), Vector3::zeros()), Joint::prismatic(Vector3::x())],
    ///     Se3::identity(),
    /// )?;
    /// let (js, js_dot) = arm.spatial_jacobian_and_derivative(&[0.3, 0.1], &[1.0, 2.0]);
    /// assert_eq!(js, arm.spatial_jacobian(&[0.3, 0.1]));
    /// assert_eq!(js_dot, arm.spatial_jacobian_derivative(&[0.3, 0.1], &[1.0, 2.0]));
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn spatial_jacobian_and_derivative(
        &self,
        theta: &[Self::Scalar; N],
        theta_dot: &[Self::Scalar; N],
    ) -> (SMatrix<Self::Scalar, 6, N>, SMatrix<Self::Scalar, 6, N>) {
        let spatial = self.spatial_jacobian(theta);
        let derivative = spatial_jacobian_derivative_from_spatial(&spatial, theta_dot);
        (spatial, derivative)
    }

    /// d/dt J^b(θ(t)) at joint rates θ̇, 6 x N, rows [v; ω]: Pinocchio's
    /// `LOCAL` Jacobian time variation. Column i moves by the Lie brackets
    /// with the columns after it: d/dt J^b_i = Σ_{k>i} [J^b_i, J^b_k] θ̇_k,
    /// so column N is zero. With V^b = J^b θ̇, d/dt J^s =
    /// Ad_{g_e} (ad_{V^b} J^b + d/dt J^b).
    ///
    /// The default computes it from [`Chain::body_jacobian`]; the derive
    /// generates it unrolled.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{se3_ad, Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::{SVector, Vector3};
    ///
    /// let arm = PoeChain::new(
    ///     [
    ///         Joint::revolute(Vector3::z(), Vector3::zeros()),
    ///         Joint::revolute(Vector3::y(), Vector3::new(0.0, 0.0, 1.0)),
    ///         Joint::helical(Vector3::x(), Vector3::new(0.0, 0.5, 1.0), 0.1),
    ///     ],
    ///     Se3::exp(&screwgen::Twist::new(0.3, 0.0, 1.2, 0.1, 0.2, 0.0)),
    /// )?;
    /// let (theta, theta_dot) = ([0.4, -0.3, 1.1], [0.5, 1.5, -2.0]);
    /// let pose = arm.forward_kinematics(&theta);
    /// let jb = arm.body_jacobian(&theta);
    /// let body_velocity = jb * SVector::from(theta_dot);
    /// let from_body = pose.adjoint()
    ///     * (se3_ad(&body_velocity) * jb + arm.body_jacobian_derivative(&theta, &theta_dot));
    /// let js_dot = arm.spatial_jacobian_derivative(&theta, &theta_dot);
    /// assert!((from_body - js_dot).amax() < 1e-13);
    /// assert_eq!(arm.body_jacobian_derivative(&theta, &theta_dot).column(2).amax(), 0.0);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn body_jacobian_derivative(
        &self,
        theta: &[Self::Scalar; N],
        theta_dot: &[Self::Scalar; N],
    ) -> SMatrix<Self::Scalar, 6, N> {
        body_jacobian_derivative_from_body(&self.body_jacobian(theta), theta_dot)
    }

    /// d/dt of the hybrid Jacobian ([`Chain::hybrid_jacobian`]) of the point
    /// fixed on the tool at `point` (tool-frame coordinates p^b), 6 x N,
    /// rows [v; ω]: Pinocchio's `LOCAL_WORLD_ALIGNED` Jacobian time
    /// variation. With J^s_i = [v_i; ω_i] and p^s = g_e p^b, column i is
    /// [v̇_i + ω̇_i × p^s + ω_i × ṗ^s; ω̇_i].
    ///
    /// The default computes it from [`Chain::forward_kinematics`] and
    /// [`Chain::spatial_jacobian`]; the derive generates it unrolled.
    ///
    /// # Example
    ///
    /// One joint about z, the tool 1 m along x: J_h column 1 is
    /// [−s, c, 0, 0, 0, 1], so its derivative is θ̇ [−c, −s, 0, 0, 0, 0].
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let arm = PoeChain::new(
    ///     [Joint::revolute(Vector3::z(), Vector3::zeros())],
    ///     Se3::from_parts(Matrix3::identity(), Vector3::x()),
    /// )?;
    /// let (t, rate): (f64, f64) = (0.3, 2.0);
    /// let derivative = arm.hybrid_jacobian_derivative(&[t], &[rate], &Vector3::zeros());
    /// let expected = [-rate * t.cos(), -rate * t.sin(), 0.0, 0.0, 0.0, 0.0];
    /// for (row, value) in expected.iter().enumerate() {
    ///     assert!((derivative[(row, 0)] - value).abs() < 1e-15);
    /// }
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn hybrid_jacobian_derivative(
        &self,
        theta: &[Self::Scalar; N],
        theta_dot: &[Self::Scalar; N],
        point: &Vector3<Self::Scalar>,
    ) -> SMatrix<Self::Scalar, 6, N> {
        let pose = self.forward_kinematics(theta);
        let point = pose.rotation * point + pose.translation;
        let spatial = self.spatial_jacobian(theta);
        let derivative = spatial_jacobian_derivative_from_spatial(&spatial, theta_dot);
        hybrid_jacobian_derivative_from_spatial(&spatial, &derivative, &point, theta_dot)
    }

    /// The bias of the spatial twist's acceleration, J̇^s θ̇: the spatial
    /// acceleration is V̇^s = J^s θ̈ + J̇^s θ̇ (the rate of change of
    /// V^s = (ġ_e g_e⁻¹)^∨, in the base frame, rows [v; ω]).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::{SVector, Vector3};
    ///
    /// let arm = PoeChain::new(
    ///     [Joint::revolute(Vector3::z(), Vector3::zeros()), Joint::prismatic(Vector3::x())],
    ///     Se3::identity(),
    /// )?;
    /// let (theta, rates) = ([0.3, 0.2], [1.0, 2.0]);
    /// let bias = arm.spatial_acceleration_bias(&theta, &rates);
    /// let expected = arm.spatial_jacobian_derivative(&theta, &rates) * SVector::from(rates);
    /// assert_eq!(bias, expected);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn spatial_acceleration_bias(
        &self,
        theta: &[Self::Scalar; N],
        theta_dot: &[Self::Scalar; N],
    ) -> Twist<Self::Scalar> {
        self.spatial_jacobian_derivative(theta, theta_dot) * SVector::from(*theta_dot)
    }

    /// The bias of the body twist's acceleration, J̇^b θ̇: the body
    /// acceleration is V̇^b = J^b θ̈ + J̇^b θ̇ (the rate of change of
    /// V^b = (g_e⁻¹ ġ_e)^∨, in the tool frame, rows [v; ω]).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::{SVector, Vector3};
    ///
    /// let arm = PoeChain::new(
    ///     [Joint::revolute(Vector3::z(), Vector3::zeros()), Joint::prismatic(Vector3::x())],
    ///     Se3::identity(),
    /// )?;
    /// let (theta, rates) = ([0.3, 0.2], [1.0, 2.0]);
    /// let bias = arm.body_acceleration_bias(&theta, &rates);
    /// let expected = arm.body_jacobian_derivative(&theta, &rates) * SVector::from(rates);
    /// assert_eq!(bias, expected);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn body_acceleration_bias(
        &self,
        theta: &[Self::Scalar; N],
        theta_dot: &[Self::Scalar; N],
    ) -> Twist<Self::Scalar> {
        self.body_jacobian_derivative(theta, theta_dot) * SVector::from(*theta_dot)
    }

    /// The acceleration a = J_p θ̈ + J̇_p θ̇ of the point fixed on the tool at
    /// `point` (tool-frame coordinates p^b), in base-frame coordinates, with
    /// its parts: J_p θ̈, centripetal and Coriolis ([`PointAcceleration`]).
    ///
    /// The default computes it from [`Chain::hybrid_jacobian`] and
    /// [`Chain::hybrid_jacobian_derivative`].
    ///
    /// # Example
    ///
    /// A joint about z turning at rate w carries a slide along its x moving
    /// out at rate u: the slider's Coriolis acceleration is 2 w u, across it.
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = PoeChain::new(
    ///     [Joint::revolute(Vector3::z(), Vector3::zeros()), Joint::prismatic(Vector3::x())],
    ///     Se3::identity(),
    /// )?;
    /// let (w, u) = (3.0, 0.5);
    /// let a = arm.point_acceleration(&[0.0, 2.0], &[w, u], &[0.0, 0.0], &Vector3::zeros());
    /// assert!((a.coriolis - Vector3::new(0.0, 2.0 * w * u, 0.0)).norm() < 1e-14);
    /// assert!((a.centripetal - Vector3::new(-w * w * 2.0, 0.0, 0.0)).norm() < 1e-14);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn point_acceleration(
        &self,
        theta: &[Self::Scalar; N],
        theta_dot: &[Self::Scalar; N],
        theta_ddot: &[Self::Scalar; N],
        point: &Vector3<Self::Scalar>,
    ) -> PointAcceleration<Self::Scalar> {
        let hybrid = self.hybrid_jacobian(theta, point);
        let derivative = self.hybrid_jacobian_derivative(theta, theta_dot, point);
        point_acceleration_from_hybrid(&hybrid, &derivative, theta_dot, theta_ddot)
    }

    /// The kinematic Hessian of J^s: entry k is ∂J^s/∂θ_k (6 x N, rows
    /// [v; ω]), whose column i is [J^s_k, J^s_i] for k < i and zero for
    /// k ≥ i. d/dt J^s = Σ_k (∂J^s/∂θ_k) θ̇_k.
    ///
    /// The Robotics Toolbox's `hessian0` (an n x 6 x n array `H` with
    /// `H[k, :, i]` = ∂J_i/∂q_k, rows [v; ω]) is the Hessian of its
    /// `jacob0`, which is the hybrid Jacobian at the tool origin, not J^s:
    /// it is [`Chain::hybrid_jacobian_hessian`] with a zero point, entry k
    /// being `H[k]`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{se3_bracket, Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = PoeChain::new(
    ///     [Joint::revolute(Vector3::z(), Vector3::zeros()), Joint::revolute(Vector3::x(), Vector3::z())],
    ///     Se3::identity(),
    /// )?;
    /// let theta = [0.3, 0.2];
    /// let hessian = arm.spatial_jacobian_hessian(&theta);
    /// let js = arm.spatial_jacobian(&theta);
    /// let expected = se3_bracket(&js.column(0).into_owned(), &js.column(1).into_owned());
    /// assert_eq!(hessian[0].column(1), expected);
    /// assert_eq!(hessian[1].amax(), 0.0);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn spatial_jacobian_hessian(
        &self,
        theta: &[Self::Scalar; N],
    ) -> [SMatrix<Self::Scalar, 6, N>; N] {
        spatial_jacobian_hessian_from_spatial(&self.spatial_jacobian(theta))
    }

    /// The kinematic Hessian of J^b: entry k is ∂J^b/∂θ_k (6 x N, rows
    /// [v; ω]), whose column i is [J^b_i, J^b_k] for i < k and zero for
    /// i ≥ k. d/dt J^b = Σ_k (∂J^b/∂θ_k) θ̇_k. The Robotics Toolbox's
    /// `jacobe` is J^b (rows [v; ω]), so entry k is the Hessian its
    /// `hessiane` describes, `H[k]`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{se3_bracket, Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = PoeChain::new(
    ///     [Joint::revolute(Vector3::z(), Vector3::zeros()), Joint::revolute(Vector3::x(), Vector3::z())],
    ///     Se3::identity(),
    /// )?;
    /// let theta = [0.3, 0.2];
    /// let hessian = arm.body_jacobian_hessian(&theta);
    /// let jb = arm.body_jacobian(&theta);
    /// let expected = se3_bracket(&jb.column(0).into_owned(), &jb.column(1).into_owned());
    /// assert_eq!(hessian[1].column(0), expected);
    /// assert_eq!(hessian[0].amax(), 0.0);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn body_jacobian_hessian(&self, theta: &[Self::Scalar; N]) -> [SMatrix<Self::Scalar, 6, N>; N] {
        body_jacobian_hessian_from_body(&self.body_jacobian(theta))
    }

    /// The kinematic Hessian of the hybrid Jacobian of the point fixed on
    /// the tool at `point` (tool-frame coordinates p^b): entry k is
    /// ∂J_h/∂θ_k (6 x N, rows [v; ω]). With J_h = [J_p; J_ω], column i of
    /// entry k is [ω_k × J_p,i; ω_k × ω_i] for k ≤ i and [ω_i × J_p,k; 0]
    /// for k > i; its linear rows are ∂²p/∂θ_i∂θ_k, symmetric in i and k.
    ///
    /// With a zero point this is the Robotics Toolbox's `hessian0`: entry k
    /// is `H[k]` (`H[k, :, i]` = ∂J_i/∂q_k), both with rows [v; ω].
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// // One joint about z, the tool 1 m along x: J_p = [−s, c, 0]ᵀ.
    /// let arm = PoeChain::new(
    ///     [Joint::revolute(Vector3::z(), Vector3::zeros())],
    ///     Se3::from_parts(Matrix3::identity(), Vector3::x()),
    /// )?;
    /// let t: f64 = 0.3;
    /// let hessian = arm.hybrid_jacobian_hessian(&[t], &Vector3::zeros());
    /// assert!((hessian[0][(0, 0)] + t.cos()).abs() < 1e-15);
    /// assert!((hessian[0][(1, 0)] + t.sin()).abs() < 1e-15);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    fn hybrid_jacobian_hessian(
        &self,
        theta: &[Self::Scalar; N],
        point: &Vector3<Self::Scalar>,
    ) -> [SMatrix<Self::Scalar, 6, N>; N] {
        hybrid_jacobian_hessian_from_hybrid(&self.hybrid_jacobian(theta, point))
    }
}
