//! The reference evaluator: a product-of-exponentials chain given at run time.

use nalgebra::SMatrix;

use crate::chain::error::ChainError;
use crate::chain::joint::Joint;
use crate::chain::serial::chain_trait::{Chain, PoseAndJacobians};
use crate::geometry::se3::Se3;
use crate::geometry::twist::Twist;
use crate::scalar::real::Real;

/// A serial chain of `N` joints in product-of-exponentials form, given at run
/// time and evaluated with loops (the reference the generated code is
/// checked against).
///
/// With ξ_i the twist of joint i at θ = 0 (base frame, ordering [v; ω]) and
/// g0 the tool pose at θ = 0:
///
/// - g_e(θ) = exp(ξ_1 θ_1) ... exp(ξ_N θ_N) g0;
/// - J^s(θ), 6 x N: column i is Ad_{exp(ξ_1 θ_1) ... exp(ξ_{i−1} θ_{i−1})} ξ_i,
///   so ξ^s = (ġ_e g_e⁻¹)^∨ = J^s θ̇ (base frame);
/// - J^b(θ), 6 x N: column i is Ad⁻¹_{exp(ξ_i θ_i) ... exp(ξ_N θ_N) g0} ξ_i,
///   so ξ^b = (g_e⁻¹ ġ_e)^∨ = J^b θ̇ (tool frame);
/// - J^s = Ad_{g_e} J^b.
///
/// (In code, joints and columns are indexed from 0; error messages number
/// joints from 1, like ξ_1 ... ξ_N.) No heap: the chain is
/// `N` [`Joint`]s and one [`Se3`].
///
/// # Serialized form
///
/// With the `serde` feature, a chain reads and writes as a map whose keys
/// mirror the `#[chain(...)]` attribute (it is also the TOML file format):
///
/// ```json
/// {
///   "joints": [
///     { "type": "revolute", "name": "shoulder", "omega": [0, 0, 1], "q": [0, 0, 0],
///       "limits": [-3.14, 3.14] },
///     { "type": "prismatic", "v": [0, 1, 0] },
///     { "type": "helical", "omega": [0, 0, 1], "q": [0.5, 0, 0], "pitch": 0.01 }
///   ],
///   "g0": { "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "translation": [0.5, 0, 0.2] }
/// }
/// ```
///
/// - `joints`: exactly `N` joints, base to tool. Each has a `type`:
///   `"revolute"` with `omega` (unit axis ω) and `q` (a point on it);
///   `"prismatic"` with `v` (unit direction); `"helical"` with `omega`, `q`
///   and `pitch` (h, metres per radian). Optional on all: `limits`
///   (`[lower, upper]`) and `name` (a string, accepted and not kept);
///   the body the joint moves, for the dynamics: `mass` (kg), `com`
///   (`[x, y, z]`) and `inertia` (`[[..], [..], [..]]` by rows, about the
///   centre of mass), all in the base frame at θ = 0, each zero when absent
///   (massless), and `armature` (the reflected rotor inertia, 0).
/// - `g0`: the tool pose at θ = 0, optional (identity). `rotation` is the
///   3 x 3 matrix by rows (optional, identity); `translation` is `[x, y, z]`
///   (optional, zero).
///
/// Every other key is an error, and so is a wrong number of joints or a key
/// that does not belong to the joint's type. Deserializing runs the checks of
/// [`PoeChain::new`]. Serializing writes every key but `name`.
///
/// # Example
///
/// The planar RR example, links L1 = 1 and L2 = 0.5 along x:
///
/// ```
/// use screwgen::{Chain, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// let arm = PoeChain::new(
///     [
///         Joint::revolute(Vector3::z(), Vector3::zeros()),
///         Joint::revolute(Vector3::z(), Vector3::new(1.0, 0.0, 0.0)),
///     ],
///     Se3::from_parts(Matrix3::identity(), Vector3::new(1.5, 0.0, 0.0)),
/// )?;
/// let (t1, t2) = (0.3, 0.4);
/// let tip = arm.forward_kinematics(&[t1, t2]).translation;
/// let x = 1.0 * f64::cos(t1) + 0.5 * f64::cos(t1 + t2);
/// assert!((tip.x - x).abs() < 1e-15);
///
/// let js = arm.spatial_jacobian(&[t1, t2]);
/// assert!((js[(0, 1)] - f64::sin(t1)).abs() < 1e-15); // L1 s1
/// # #[cfg(feature = "serde")]
/// # {
/// let json = r#"{ "joints": [
///     { "type": "revolute", "omega": [0, 0, 1], "q": [0, 0, 0] },
///     { "type": "revolute", "omega": [0, 0, 1], "q": [1, 0, 0] }
///   ], "g0": { "translation": [1.5, 0, 0] } }"#;
/// let read: PoeChain<f64, 2> = serde_json::from_str(json).unwrap();
/// assert_eq!(read, arm);
/// # }
/// # Ok::<(), screwgen::ChainError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoeChain<T: Real, const N: usize> {
    joints: [Joint<T>; N],
    home_pose: Se3<T>,
}

impl<T: Real, const N: usize> PoeChain<T, N> {
    /// The chain of `joints` (base to tool) with tool pose `home_pose` (g0)
    /// at θ = 0, after checking them.
    ///
    /// The checks: every value finite; every joint's axis ω or direction v a
    /// unit vector, | ‖ω‖ − 1 | ≤ tolerance; limits ordered lower ≤ upper;
    /// g0's rotation orthonormal (|RᵀR − I| ≤ tolerance entrywise) with
    /// det +1. The tolerance is `1e-9` for `f64` and `1e-5` for `f32`. A
    /// prismatic joint's `point` is not used and not checked.
    ///
    /// # Errors
    ///
    /// The [`ChainError`] of the first problem found, joints first, in order.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{ChainError, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = Joint::prismatic(Vector3::new(0.0, 0.0, 1.0)).with_limits(0.0, 0.5);
    /// assert!(PoeChain::new([slide], Se3::identity()).is_ok());
    ///
    /// let reversed = slide.with_limits(0.5, 0.0);
    /// assert_eq!(
    ///     PoeChain::new([slide, reversed], Se3::identity()).unwrap_err(),
    ///     ChainError::InvalidLimits { index: 1, lower: 0.5, upper: 0.0 }
    /// );
    /// ```
    pub fn new(joints: [Joint<T>; N], home_pose: Se3<T>) -> Result<Self, ChainError> {
        let home_pose = check_chain(&joints, &home_pose)?;
        Ok(Self { joints, home_pose })
    }

    /// A chain of joints and g0 already checked by [`PoeChain::new`]'s
    /// checks (a [`DynChain`](crate::DynChain)'s).
    #[cfg(feature = "std")]
    pub(crate) fn from_checked(joints: [Joint<T>; N], home_pose: Se3<T>) -> Self {
        Self { joints, home_pose }
    }

    /// The joints, base to tool.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let joint = Joint::revolute(Vector3::<f64>::z(), Vector3::zeros());
    /// let chain = PoeChain::new([joint; 3], Se3::identity())?;
    /// assert_eq!(chain.joints(), &[joint; 3]);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn joints(&self) -> &[Joint<T>; N] {
        &self.joints
    }

    /// g0, the tool pose at θ = 0 in the base frame.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Chain, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let chain = PoeChain::new([Joint::prismatic(Vector3::x())], Se3::identity())?;
    /// assert_eq!(chain.home_pose(), &chain.forward_kinematics(&[0.0]));
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn home_pose(&self) -> &Se3<T> {
        &self.home_pose
    }

    /// Whether every θ_i is within the limits of joint i (see
    /// [`Joint::within_limits`]).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let joint = Joint::revolute(Vector3::z(), Vector3::zeros()).with_limits(-1.0, 1.0);
    /// let chain = PoeChain::new([joint; 2], Se3::identity())?;
    /// assert!(chain.within_limits(&[0.0, 1.0]));
    /// assert!(!chain.within_limits(&[0.0, 1.5]));
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn within_limits(&self, theta: &[T; N]) -> bool {
        self.joints
            .iter()
            .zip(theta)
            .all(|(joint, &angle)| joint.within_limits(angle))
    }
}

impl<T: Real, const N: usize> Chain<N> for PoeChain<T, N> {
    type Scalar = T;

    /// The limits given with [`Joint::with_limits`], `None` where none were.
    fn joint_limits(&self) -> [Option<[T; 2]>; N] {
        self.joints.map(|joint| joint.limits)
    }

    fn joint_velocity_limits(&self) -> [Option<T>; N] {
        self.joints.map(|joint| joint.velocity_limit)
    }

    fn joint_effort_limits(&self) -> [Option<T>; N] {
        self.joints.map(|joint| joint.effort_limit)
    }

    /// g_e(θ) = exp(ξ_1 θ_1) ... exp(ξ_N θ_N) g0, a left-to-right product.
    fn forward_kinematics(&self, theta: &[T; N]) -> Se3<T> {
        product_of_exponentials(&self.joints, theta) * self.home_pose
    }

    /// J^s(θ), 6 x N: column i is Ad_{P_{i−1}} ξ_i, with the prefix products
    /// P_{i−1} = exp(ξ_1 θ_1) ... exp(ξ_{i−1} θ_{i−1}) built as it goes.
    fn spatial_jacobian(&self, theta: &[T; N]) -> SMatrix<T, 6, N> {
        let mut jacobian = SMatrix::<T, 6, N>::zeros();
        spatial_columns(&self.joints, theta, |index, column| {
            jacobian.set_column(index, &column);
        });
        jacobian
    }

    /// J^b(θ), 6 x N: column i is Ad⁻¹_{S_i} ξ_i, with the suffix products
    /// S_i = exp(ξ_i θ_i) ... exp(ξ_N θ_N) g0 built from the tool back,
    /// computed as Ad⁻¹_{S_{i+1}} ξ_i (the same, as Ad_{exp(ξ_i θ_i)} ξ_i = ξ_i):
    /// column i reads only θ_{i+1} … θ_N, as in the generated code.
    fn body_jacobian(&self, theta: &[T; N]) -> SMatrix<T, 6, N> {
        let mut jacobian = SMatrix::<T, 6, N>::zeros();
        body_columns(&self.joints, theta, &self.home_pose, |index, column| {
            jacobian.set_column(index, &column);
        });
        jacobian
    }

    /// g_e, J^s and J^b in one pass: the prefix products give g_e and J^s,
    /// then J^b = Ad⁻¹_{g_e} J^s column by column.
    fn kinematics(&self, theta: &[T; N]) -> PoseAndJacobians<T, N> {
        let mut spatial_jacobian = SMatrix::<T, 6, N>::zeros();
        let prefix = spatial_columns(&self.joints, theta, |index, column| {
            spatial_jacobian.set_column(index, &column);
        });
        let pose = prefix * self.home_pose;
        PoseAndJacobians::from_spatial(pose, spatial_jacobian)
    }
}

// The checks and the loops over joints, on slices: `PoeChain` and `DynChain`
// both run these (one product of exponentials, written once). θ is as long
// as `joints`.

/// The checks of [`PoeChain::new`]; returns g0 as checked.
pub(crate) fn check_chain<T: Real>(
    joints: &[Joint<T>],
    home_pose: &Se3<T>,
) -> Result<Se3<T>, ChainError> {
    for (index, joint) in joints.iter().enumerate() {
        joint.check(index)?;
    }
    Ok(Se3::try_from_parts(
        home_pose.rotation,
        home_pose.translation,
    )?)
}

/// exp(ξ_1 θ_1) ⋯ exp(ξ_n θ_n), a left-to-right product (g_e without g0).
#[inline]
pub(crate) fn product_of_exponentials<T: Real>(joints: &[Joint<T>], theta: &[T]) -> Se3<T> {
    let mut pose = Se3::identity();
    for (joint, &angle) in joints.iter().zip(theta) {
        pose = pose * joint.exp(angle);
    }
    pose
}

/// Hands `column(i, Ad_{P_{i−1}} ξ_i)` each column of J^s, with the prefix
/// products P_{i−1} = exp(ξ_1 θ_1) ⋯ exp(ξ_{i−1} θ_{i−1}) built as it goes,
/// and returns the last prefix, P_n (g_e without g0).
#[inline]
pub(crate) fn spatial_columns<T: Real>(
    joints: &[Joint<T>],
    theta: &[T],
    mut column: impl FnMut(usize, Twist<T>),
) -> Se3<T> {
    let mut prefix = Se3::identity();
    for (index, (joint, &angle)) in joints.iter().zip(theta).enumerate() {
        column(index, prefix.adjoint_apply(&joint.twist()));
        prefix = prefix * joint.exp(angle);
    }
    prefix
}

/// Hands `column(i, Ad⁻¹_{S_{i+1}} ξ_i)` each column of J^b, last first,
/// with the suffix products S_i = exp(ξ_i θ_i) ⋯ exp(ξ_n θ_n) g0 built
/// from the tool back (Ad_{exp(ξ_i θ_i)} ξ_i = ξ_i, so S_{i+1} gives the
/// column of S_i).
#[inline]
pub(crate) fn body_columns<T: Real>(
    joints: &[Joint<T>],
    theta: &[T],
    home_pose: &Se3<T>,
    mut column: impl FnMut(usize, Twist<T>),
) {
    let mut suffix = *home_pose;
    for (index, (joint, &angle)) in joints.iter().zip(theta).enumerate().rev() {
        // Ad⁻¹ of exp(ξ_i θ_i) leaves ξ_i as it is: column i is
        // Ad⁻¹_{exp(ξ_{i+1}θ_{i+1})⋯g0} ξ_i, which does not read θ_i (nor,
        // like the generated code, θ_1 … θ_{i−1}).
        column(index, suffix.inverse_adjoint_apply(&joint.twist()));
        suffix = joint.exp(angle) * suffix;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::twist::se3_vee;
    use crate::geometry::twist::Twist;
    use crate::test_util::{random_chain, Kind, Rng};
    use nalgebra::{Matrix3, Matrix4, Vector3};

    fn random_theta<const N: usize>(rng: &mut Rng) -> [f64; N] {
        let mut theta = [0.0; N];
        for angle in theta.iter_mut() {
            *angle = rng.uniform(-3.0, 3.0);
        }
        theta
    }

    /// ∂g_e/∂θ_i by central differences of the 4 x 4 matrix.
    fn derivative<const N: usize>(
        chain: &PoeChain<f64, N>,
        theta: &[f64; N],
        i: usize,
    ) -> Matrix4<f64> {
        let h = 1e-6;
        let (mut plus, mut minus) = (*theta, *theta);
        plus[i] += h;
        minus[i] -= h;
        (chain.forward_kinematics(&plus).to_homogeneous()
            - chain.forward_kinematics(&minus).to_homogeneous())
            / (2.0 * h)
    }

    fn check_against_finite_differences<const N: usize>(seed: u64) {
        let mut rng = Rng::new(seed);
        for _ in 0..10 {
            let chain = random_chain::<N>(&mut rng, &[Kind::Any]);
            let theta = random_theta::<N>(&mut rng);
            let g = chain.forward_kinematics(&theta).to_homogeneous();
            let g_inverse = g.try_inverse().unwrap();
            let spatial = chain.spatial_jacobian(&theta);
            let body = chain.body_jacobian(&theta);
            for i in 0..N {
                let dg = derivative(&chain, &theta, i);
                // (∂g/∂θ_i g⁻¹)^∨ and (g⁻¹ ∂g/∂θ_i)^∨.
                let expected_spatial = se3_vee(&(dg * g_inverse));
                let expected_body = se3_vee(&(g_inverse * dg));
                let column = spatial.column(i).into_owned();
                assert!((column - expected_spatial).norm() < 1e-7, "J^s column {i}");
                let column = body.column(i).into_owned();
                assert!((column - expected_body).norm() < 1e-7, "J^b column {i}");
            }
        }
    }

    #[test]
    fn jacobians_match_finite_differences() {
        check_against_finite_differences::<1>(50);
        check_against_finite_differences::<3>(51);
        check_against_finite_differences::<6>(52);
        check_against_finite_differences::<7>(53);
    }

    #[test]
    fn spatial_is_adjoint_of_body() {
        let mut rng = Rng::new(54);
        for _ in 0..20 {
            let chain = random_chain::<6>(&mut rng, &[Kind::Any]);
            let theta = random_theta::<6>(&mut rng);
            let g = chain.forward_kinematics(&theta);
            let spatial = chain.spatial_jacobian(&theta);
            let body = chain.body_jacobian(&theta);
            assert!((spatial - g.adjoint() * body).amax() < 1e-12);
        }
    }

    #[test]
    fn kinematics_agrees_with_the_separate_methods() {
        let mut rng = Rng::new(55);
        for _ in 0..20 {
            let chain = random_chain::<5>(&mut rng, &[Kind::Any]);
            let theta = random_theta::<5>(&mut rng);
            let all = chain.kinematics(&theta);
            assert_eq!(all.pose, chain.forward_kinematics(&theta));
            assert_eq!(all.spatial_jacobian, chain.spatial_jacobian(&theta));
            assert!((all.body_jacobian - chain.body_jacobian(&theta)).amax() < 1e-12);
        }
    }

    #[test]
    fn forward_kinematics_is_the_product_of_matrix_exponentials() {
        use crate::geometry::twist::se3_hat;
        use crate::test_util::expm4;
        let mut rng = Rng::new(56);
        for _ in 0..10 {
            let chain = random_chain::<4>(&mut rng, &[Kind::Any]);
            let theta = random_theta::<4>(&mut rng);
            let mut expected = Matrix4::identity();
            for (joint, angle) in chain.joints().iter().zip(theta) {
                expected *= expm4(&(se3_hat(&joint.twist()) * angle));
            }
            expected *= chain.home_pose().to_homogeneous();
            assert!((chain.forward_kinematics(&theta).to_homogeneous() - expected).amax() < 1e-12);
        }
    }

    fn planar_rr(l1: f64, l2: f64) -> PoeChain<f64, 2> {
        PoeChain::new(
            [
                Joint::revolute(Vector3::z(), Vector3::zeros()),
                Joint::revolute(Vector3::z(), Vector3::new(l1, 0.0, 0.0)),
            ],
            Se3::from_parts(Matrix3::identity(), Vector3::new(l1 + l2, 0.0, 0.0)),
        )
        .unwrap()
    }

    #[test]
    fn planar_rr_example_in_closed_form() {
        let (l1, l2) = (0.7, 0.4);
        let arm = planar_rr(l1, l2);
        let mut rng = Rng::new(57);
        for _ in 0..20 {
            let (t1, t2) = (rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0));
            let (s1, c1) = t1.sin_cos_of();
            let (s12, c12) = (t1 + t2).sin_cos_of();
            let all = arm.kinematics(&[t1, t2]);
            // x = L1 c1 + L2 c12, y = L1 s1 + L2 s12, rotation by θ1 + θ2 about z.
            let p = all.pose.translation;
            assert!((p - Vector3::new(l1 * c1 + l2 * c12, l1 * s1 + l2 * s12, 0.0)).norm() < 1e-15);
            let r = Matrix3::new(c12, -s12, 0.0, s12, c12, 0.0, 0.0, 0.0, 1.0);
            assert!((all.pose.rotation - r).amax() < 1e-15);
            // The planar RR example revisited: J^s = [ξ_1 ξ_2'].
            let expected = SMatrix::<f64, 6, 2>::from_row_slice(&[
                0.0,
                l1 * s1, //
                0.0,
                -l1 * c1, //
                0.0,
                0.0, //
                0.0,
                0.0, //
                0.0,
                0.0, //
                1.0,
                1.0,
            ]);
            assert!((all.spatial_jacobian - expected).amax() < 1e-15);
            // Errata 1: ṗ = (J^s θ̇)^ [p; 1] is the coordinate Jacobian times θ̇.
            let rates = [rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)];
            let twist = all.spatial_jacobian * nalgebra::Vector2::new(rates[0], rates[1]);
            let velocity = crate::geometry::twist::se3_hat(&twist) * p.push(1.0);
            let expected_velocity = Vector3::new(
                -l1 * s1 * rates[0] - l2 * s12 * (rates[0] + rates[1]),
                l1 * c1 * rates[0] + l2 * c12 * (rates[0] + rates[1]),
                0.0,
            );
            assert!((velocity.xyz() - expected_velocity).norm() < 1e-14);
            assert_eq!(velocity[3], 0.0);
            // In the tool frame the tip moves perpendicular to the last link.
            let body = all.body_jacobian;
            let expected_body = SMatrix::<f64, 6, 2>::from_row_slice(&[
                l1 * (t2.sin_cos_of().0),
                0.0, //
                l1 * t2.sin_cos_of().1 + l2,
                l2, //
                0.0,
                0.0, //
                0.0,
                0.0, //
                0.0,
                0.0, //
                1.0,
                1.0,
            ]);
            assert!((body - expected_body).amax() < 1e-14);
        }
    }

    #[test]
    fn stanford_arm_example_current_axes() {
        // The Stanford arm example with the errata's twists at θ = 0.
        let (l0, l1) = (0.8, 0.5);
        let q_wrist = Vector3::new(0.0, l1, l0);
        let chain = PoeChain::new(
            [
                Joint::revolute(Vector3::z(), Vector3::new(0.0, 0.0, l0)),
                Joint::revolute(-Vector3::x(), Vector3::new(0.0, 0.0, l0)),
                Joint::prismatic(Vector3::y()),
                Joint::revolute(Vector3::z(), q_wrist),
                Joint::revolute(-Vector3::x(), q_wrist),
                Joint::revolute(Vector3::y(), q_wrist),
            ],
            Se3::from_parts(Matrix3::identity(), q_wrist),
        )
        .unwrap();
        let twists: [[f64; 6]; 6] = [
            [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
            [0.0, -l0, 0.0, -1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
            [l1, 0.0, 0.0, 0.0, 0.0, 1.0],
            [0.0, -l0, l1, -1.0, 0.0, 0.0],
            [-l0, 0.0, 0.0, 0.0, 1.0, 0.0],
        ];
        for (joint, expected) in chain.joints().iter().zip(twists) {
            assert_eq!(joint.twist(), Twist::from_row_slice(&expected));
        }
        let theta = [0.3, -0.7, 0.2, 1.1, -0.4, 0.9];
        let (s1, c1) = theta[0].sin_cos_of();
        let (s2, c2) = theta[1].sin_cos_of();
        let (s4, c4) = theta[3].sin_cos_of();
        let (s5, c5) = theta[4].sin_cos_of();
        let d = l1 + theta[2];
        let js = chain.spatial_jacobian(&theta);
        let column = |i: usize| js.column(i).into_owned();
        let omega = |i: usize| Vector3::new(js[(3, i)], js[(4, i)], js[(5, i)]);
        let v = |i: usize| Vector3::new(js[(0, i)], js[(1, i)], js[(2, i)]);
        // Errata 4: v_3' = [−s1 c2, c1 c2, −s2].
        assert!((column(2) - Twist::new(-s1 * c2, c1 * c2, -s2, 0.0, 0.0, 0.0)).norm() < 1e-14);
        let q_w = Vector3::new(-d * s1 * c2, d * c1 * c2, l0 - d * s2);
        let omega4 = Vector3::new(-s1 * s2, c1 * s2, c2);
        let omega5 = Vector3::new(-c1 * c4 + s1 * c2 * s4, -s1 * c4 - c1 * c2 * s4, s2 * s4);
        // Errata 4: the second entry of ω_6' is +c5 (c1 c2 c4 − s1 s4) − c1 s2 s5.
        let omega6 = Vector3::new(
            -c5 * (s1 * c2 * c4 + c1 * s4) + s1 * s2 * s5,
            c5 * (c1 * c2 * c4 - s1 * s4) - c1 * s2 * s5,
            -s2 * c4 * c5 - c2 * s5,
        );
        for (i, axis) in [(3, omega4), (4, omega5), (5, omega6)] {
            assert!((omega(i) - axis).norm() < 1e-14, "ω_{}'", i + 1);
            assert!((v(i) + axis.cross(&q_w)).norm() < 1e-14, "v_{}'", i + 1);
        }
        let omega2 = Vector3::new(-c1, -s1, 0.0);
        assert!((omega(1) - omega2).norm() < 1e-15);
        assert!((v(1) + omega2.cross(&Vector3::new(0.0, 0.0, l0))).norm() < 1e-15);
        // The wrist centre is the tool origin.
        assert!((chain.forward_kinematics(&theta).translation - q_w).norm() < 1e-14);
    }

    #[test]
    fn f32_chain_agrees_with_f64() {
        let mut rng = Rng::new(58);
        let chain = random_chain::<6>(&mut rng, &[Kind::Any]);
        let theta = random_theta::<6>(&mut rng);
        let joints32 = core::array::from_fn(|i| crate::test_util::joint_as_f32(&chain.joints()[i]));
        let home = chain.home_pose();
        let home32 = Se3::from_parts(home.rotation.cast(), home.translation.cast());
        let chain32 = PoeChain::new(joints32, home32).unwrap();
        let theta32 = theta.map(|angle| angle as f32);
        let all = chain.kinematics(&theta);
        let all32 = chain32.kinematics(&theta32);
        assert!(
            (all32.pose.to_homogeneous().cast::<f64>() - all.pose.to_homogeneous()).amax() < 1e-4
        );
        assert!((all32.spatial_jacobian.cast::<f64>() - all.spatial_jacobian).amax() < 1e-4);
        assert!((all32.body_jacobian.cast::<f64>() - all.body_jacobian).amax() < 1e-4);
    }

    #[test]
    fn empty_chain_is_its_home_pose() {
        let home = Se3::from_parts(Matrix3::identity(), Vector3::new(1.0, 2.0, 3.0));
        let chain = PoeChain::<f64, 0>::new([], home).unwrap();
        let all = chain.kinematics(&[]);
        assert_eq!(all.pose, home);
        assert_eq!(chain.spatial_jacobian(&[]).ncols(), 0);
    }

    #[test]
    fn new_reports_the_first_problem() {
        let good = Joint::revolute(Vector3::z(), Vector3::zeros());
        let bad = Joint::revolute(Vector3::new(0.0, 0.0, 0.5), Vector3::zeros());
        assert!(matches!(
            PoeChain::new([good, bad, bad], Se3::identity()),
            Err(ChainError::NotUnit { index: 1, key: "omega", norm, .. }) if norm == 0.5
        ));
        let reflected = Se3::from_parts(
            Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0)),
            Vector3::zeros(),
        );
        assert_eq!(
            PoeChain::new([good], reflected),
            Err(ChainError::HomePose(
                crate::geometry::error::PoseError::Reflection { determinant: -1.0 }
            ))
        );
        let far = Se3::from_parts(Matrix3::identity(), Vector3::new(f64::NAN, 0.0, 0.0));
        assert!(matches!(
            PoeChain::new([good], far),
            Err(ChainError::HomePose(
                crate::geometry::error::PoseError::NotFinite {
                    row: 0,
                    column: 3,
                    ..
                }
            ))
        ));
    }
}
