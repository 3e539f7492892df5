//! A serial chain whose joint count is known only at run time (feature
//! `std`): the loops of [`PoeChain`] over a `Vec` of joints.

use std::format;
use std::string::String;
use std::vec::Vec;

use nalgebra::{DMatrix, Dyn, Matrix6xX};

use crate::chain::error::{ChainError, DofError, ThetaLengthError};
use crate::chain::joint::Joint;
use crate::chain::serial::poe::{
    body_columns, check_chain, product_of_exponentials, spatial_columns, PoeChain,
};
use crate::geometry::se3::Se3;
use crate::scalar::real::Real;

/// A serial chain of n joints in product-of-exponentials form with n known
/// only at run time: a robot loaded from a file the program has never seen.
///
/// The math is [`PoeChain`]'s, run by the same code on a `Vec`: with ξ_i the
/// twist of joint i at θ = 0 (base frame, ordering [v; ω]) and g0 the tool
/// pose at θ = 0,
///
/// - g_e(θ) = exp(ξ_1 θ_1) ... exp(ξ_n θ_n) g0;
/// - J^s(θ), 6 x n: column i is Ad_{exp(ξ_1 θ_1) ... exp(ξ_{i−1} θ_{i−1})} ξ_i;
/// - J^b(θ), 6 x n: column i is Ad⁻¹_{exp(ξ_i θ_i) ... exp(ξ_n θ_n) g0} ξ_i;
/// - J^s = Ad_{g_e} J^b.
///
/// θ is a slice of n = [`DynChain::dof`] values. A θ of another length is a
/// programmer error: the methods panic with a message giving both lengths
/// (as slice indexing does), and each has a `try_` form that returns a
/// [`ThetaLengthError`] instead. Evaluating allocates only its result (one
/// `DMatrix` for a Jacobian, nothing for a pose).
///
/// Each joint has a name, in θ order: those given to
/// [`DynChain::with_joint_names`], or by default `joint_1` … `joint_n`
/// (numbered from 1, as error messages number joints).
///
/// # Serialized form
///
/// With the `serde` feature, the schema of [`PoeChain`] with any number of
/// joints: a JSON written for a `PoeChain<T, N>` reads as a `DynChain<T>`
/// of n = N joints and the other way round. A joint's `name` is kept (the
/// default names where a joint has none) and written.
///
/// # Example
///
/// The planar RR example, links L1 = 1 and L2 = 0.5 along x:
///
/// ```
/// use screwgen::{DynChain, Joint, Se3};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// let arm = DynChain::new(
///     vec![
///         Joint::revolute(Vector3::z(), Vector3::zeros()),
///         Joint::revolute(Vector3::z(), Vector3::new(1.0, 0.0, 0.0)),
///     ],
///     Se3::from_parts(Matrix3::identity(), Vector3::new(1.5, 0.0, 0.0)),
/// )?;
/// assert_eq!(arm.dof(), 2);
/// let (t1, t2) = (0.3, 0.4);
/// let tip = arm.forward_kinematics(&[t1, t2]).translation;
/// assert!((tip.x - (f64::cos(t1) + 0.5 * f64::cos(t1 + t2))).abs() < 1e-15);
/// let js = arm.spatial_jacobian(&[t1, t2]);
/// assert_eq!(js.shape(), (6, 2));
/// assert!((js[(0, 1)] - f64::sin(t1)).abs() < 1e-15); // L1 s1
/// # Ok::<(), screwgen::ChainError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct DynChain<T: Real> {
    joints: Vec<Joint<T>>,
    home_pose: Se3<T>,
    joint_names: Vec<String>,
}

/// `joint_1` … `joint_count`.
pub(crate) fn default_names(prefix: &str, count: usize) -> Vec<String> {
    (1..=count).map(|i| format!("{prefix}_{i}")).collect()
}

/// Panics unless `names` has one name per `what`.
#[track_caller]
pub(crate) fn assert_names(names: &[String], expected: usize, what: &str) {
    assert!(
        names.len() == expected,
        "{} {what} names given, expected {expected}",
        names.len()
    );
}

impl<T: Real> DynChain<T> {
    /// The chain of `joints` (base to tool) with tool pose `home_pose` (g0)
    /// at θ = 0, after the checks of [`PoeChain::new`], with the default
    /// joint names.
    ///
    /// # Errors
    ///
    /// The [`ChainError`] of the first problem found, joints first, in order.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{ChainError, DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let slide = Joint::prismatic(Vector3::new(0.0, 0.0, 1.0)).with_limits(0.0, 0.5);
    /// assert!(DynChain::new(vec![slide], Se3::identity()).is_ok());
    ///
    /// let reversed = slide.with_limits(0.5, 0.0);
    /// assert_eq!(
    ///     DynChain::new(vec![slide, reversed], Se3::identity()).unwrap_err(),
    ///     ChainError::InvalidLimits { index: 1, lower: 0.5, upper: 0.0 }
    /// );
    /// ```
    pub fn new(joints: Vec<Joint<T>>, home_pose: Se3<T>) -> Result<Self, ChainError> {
        let home_pose = check_chain(&joints, &home_pose)?;
        let joint_names = default_names("joint", joints.len());
        Ok(Self {
            joints,
            home_pose,
            joint_names,
        })
    }

    /// The same chain with these joint names, in θ order.
    ///
    /// # Panics
    ///
    /// If there is not one name per joint.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let chain = DynChain::new(vec![Joint::prismatic(Vector3::<f64>::x()); 2], Se3::identity())?
    ///     .with_joint_names(vec!["lift".into(), "reach".into()]);
    /// assert_eq!(chain.joint_names(), ["lift", "reach"]);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    #[track_caller]
    pub fn with_joint_names(mut self, joint_names: Vec<String>) -> Self {
        assert_names(&joint_names, self.joints.len(), "joint");
        self.joint_names = joint_names;
        self
    }

    /// n, the number of joints: the length of θ and the number of
    /// Jacobian columns.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let chain = DynChain::new(vec![Joint::prismatic(Vector3::<f64>::x()); 30], Se3::identity())?;
    /// assert_eq!(chain.dof(), 30);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The joints' names, in θ order.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let chain = DynChain::new(vec![Joint::prismatic(Vector3::<f64>::x()); 2], Se3::identity())?;
    /// assert_eq!(chain.joint_names(), ["joint_1", "joint_2"]);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn joint_names(&self) -> &[String] {
        &self.joint_names
    }

    /// The joints, base to tool.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let joint = Joint::revolute(Vector3::<f64>::z(), Vector3::zeros());
    /// let chain = DynChain::new(vec![joint; 3], Se3::identity())?;
    /// assert_eq!(chain.joints(), &[joint; 3]);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn joints(&self) -> &[Joint<T>] {
        &self.joints
    }

    /// g0, the tool pose at θ = 0 in the base frame.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let chain = DynChain::new(vec![Joint::prismatic(Vector3::x())], Se3::identity())?;
    /// assert_eq!(chain.home_pose(), &chain.forward_kinematics(&[0.0]));
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn home_pose(&self) -> &Se3<T> {
        &self.home_pose
    }

    /// The limits `[lower, upper]` of each joint's θ, `None` where a joint
    /// is unbounded, in θ order.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = DynChain::new(
    ///     vec![Joint::revolute(Vector3::z(), Vector3::zeros()).with_limits(-1.0, 2.0)],
    ///     Se3::identity(),
    /// )?;
    /// assert_eq!(arm.joint_limits(), [Some([-1.0, 2.0])]);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn joint_limits(&self) -> Vec<Option<[T; 2]>> {
        self.joints.iter().map(|joint| joint.limits).collect()
    }

    /// The largest |θ̇| of each joint (rad/s, or m/s for a prismatic
    /// joint), `None` where a joint is unbounded, in θ order.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = DynChain::new(
    ///     vec![
    ///         Joint::revolute(Vector3::z(), Vector3::zeros()).with_velocity_limit(3.15),
    ///         Joint::prismatic(Vector3::x()),
    ///     ],
    ///     Se3::identity(),
    /// )?;
    /// assert_eq!(arm.joint_velocity_limits(), [Some(3.15), None]);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn joint_velocity_limits(&self) -> Vec<Option<T>> {
        self.joints
            .iter()
            .map(|joint| joint.velocity_limit)
            .collect()
    }

    /// The largest |τ| of each joint (N·m, or N for a prismatic joint),
    /// `None` where a joint is unbounded, in θ order.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = DynChain::new(
    ///     vec![Joint::revolute(Vector3::z(), Vector3::zeros()).with_effort_limit(150.0)],
    ///     Se3::identity(),
    /// )?;
    /// assert_eq!(arm.joint_effort_limits(), [Some(150.0)]);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn joint_effort_limits(&self) -> Vec<Option<T>> {
        self.joints.iter().map(|joint| joint.effort_limit).collect()
    }

    /// Whether every θ_i is within the limits of joint i (see
    /// [`Joint::within_limits`]).
    ///
    /// # Panics
    ///
    /// If `theta.len()` is not [`DynChain::dof`].
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let joint = Joint::revolute(Vector3::z(), Vector3::zeros()).with_limits(-1.0, 1.0);
    /// let chain = DynChain::new(vec![joint; 2], Se3::identity())?;
    /// assert!(chain.within_limits(&[0.0, 1.0]));
    /// assert!(!chain.within_limits(&[0.0, 1.5]));
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    #[track_caller]
    pub fn within_limits(&self, theta: &[T]) -> bool {
        ThetaLengthError::assert(theta, self.dof());
        self.joints
            .iter()
            .zip(theta)
            .all(|(joint, &angle)| joint.within_limits(angle))
    }

    /// g_e(θ) = exp(ξ_1 θ_1) ... exp(ξ_n θ_n) g0, the tool pose in the base
    /// frame.
    ///
    /// # Panics
    ///
    /// If `theta.len()` is not [`DynChain::dof`], with a message giving
    /// both lengths; [`DynChain::try_forward_kinematics`] returns the error
    /// instead.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let arm = DynChain::new(
    ///     vec![Joint::revolute(Vector3::z(), Vector3::zeros())],
    ///     Se3::from_parts(Matrix3::identity(), Vector3::x()),
    /// )?;
    /// let tip = arm.forward_kinematics(&[core::f64::consts::FRAC_PI_2]).translation;
    /// assert!((tip - Vector3::y()).norm() < 1e-15);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    #[track_caller]
    pub fn forward_kinematics(&self, theta: &[T]) -> Se3<T> {
        ThetaLengthError::assert(theta, self.dof());
        product_of_exponentials(&self.joints, theta) * self.home_pose
    }

    /// [`DynChain::forward_kinematics`], or the error if `theta.len()` is
    /// not [`DynChain::dof`].
    ///
    /// # Errors
    ///
    /// [`ThetaLengthError`] with both lengths.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3, ThetaLengthError};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = DynChain::new(vec![Joint::prismatic(Vector3::x())], Se3::identity())?;
    /// assert_eq!(arm.try_forward_kinematics(&[0.5]).unwrap().translation.x, 0.5);
    /// assert_eq!(
    ///     arm.try_forward_kinematics(&[0.5, 0.1]),
    ///     Err(ThetaLengthError { expected: 1, found: 2 })
    /// );
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn try_forward_kinematics(&self, theta: &[T]) -> Result<Se3<T>, ThetaLengthError> {
        ThetaLengthError::check(theta, self.dof())?;
        Ok(self.forward_kinematics(theta))
    }

    /// J^s(θ), 6 x n, rows [v; ω]: column i is
    /// Ad_{exp(ξ_1 θ_1) ... exp(ξ_{i-1} θ_{i-1})} ξ_i, the twist of joint i
    /// at the current configuration, in the base frame.
    ///
    /// # Panics
    ///
    /// If `theta.len()` is not [`DynChain::dof`], with a message giving
    /// both lengths; [`DynChain::try_spatial_jacobian`] returns the error
    /// instead.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = DynChain::new(
    ///     vec![Joint::revolute(Vector3::z(), Vector3::zeros()), Joint::prismatic(Vector3::x())],
    ///     Se3::identity(),
    /// )?;
    /// // After a quarter turn of the first joint, the slide points along y.
    /// let js = arm.spatial_jacobian(&[core::f64::consts::FRAC_PI_2, 0.0]);
    /// assert!((js[(1, 1)] - 1.0).abs() < 1e-15 && js[(0, 1)].abs() < 1e-15);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    #[track_caller]
    pub fn spatial_jacobian(&self, theta: &[T]) -> DMatrix<T> {
        ThetaLengthError::assert(theta, self.dof());
        self.spatial_jacobian_6xn(theta)
            .reshape_generic(Dyn(6), Dyn(self.dof()))
    }

    /// J^s(θ) with its six rows fixed in the type (what the analysis
    /// solves with); `theta` has `dof()` values.
    pub(crate) fn spatial_jacobian_6xn(&self, theta: &[T]) -> Matrix6xX<T> {
        let mut jacobian = Matrix6xX::zeros(self.dof());
        spatial_columns(&self.joints, theta, |index, column| {
            jacobian.set_column(index, &column);
        });
        jacobian
    }

    /// [`DynChain::spatial_jacobian`], or the error if `theta.len()` is not
    /// [`DynChain::dof`].
    ///
    /// # Errors
    ///
    /// [`ThetaLengthError`] with both lengths.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = DynChain::new(vec![Joint::prismatic(Vector3::<f64>::x())], Se3::identity())?;
    /// assert_eq!(arm.try_spatial_jacobian(&[0.0]).unwrap().shape(), (6, 1));
    /// assert_eq!(arm.try_spatial_jacobian(&[]).unwrap_err().found, 0);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn try_spatial_jacobian(&self, theta: &[T]) -> Result<DMatrix<T>, ThetaLengthError> {
        ThetaLengthError::check(theta, self.dof())?;
        Ok(self.spatial_jacobian(theta))
    }

    /// J^b(θ), 6 x n, rows [v; ω]: column i is
    /// Ad⁻¹_{exp(ξ_i θ_i) ... exp(ξ_n θ_n) g0} ξ_i, the twist of joint i in
    /// the tool frame.
    ///
    /// # Panics
    ///
    /// If `theta.len()` is not [`DynChain::dof`], with a message giving
    /// both lengths; [`DynChain::try_body_jacobian`] returns the error
    /// instead.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// // A link of length 1 about z: in the tool frame the tip always moves along its y.
    /// let arm = DynChain::new(
    ///     vec![Joint::revolute(Vector3::z(), Vector3::zeros())],
    ///     Se3::from_parts(Matrix3::identity(), Vector3::x()),
    /// )?;
    /// let jb = arm.body_jacobian(&[0.7]);
    /// let expected = [0.0, 1.0, 0.0, 0.0, 0.0, 1.0f64];
    /// assert!(jb.iter().zip(expected).all(|(found, expected)| (found - expected).abs() < 1e-15));
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    #[track_caller]
    pub fn body_jacobian(&self, theta: &[T]) -> DMatrix<T> {
        ThetaLengthError::assert(theta, self.dof());
        self.body_jacobian_6xn(theta)
            .reshape_generic(Dyn(6), Dyn(self.dof()))
    }

    /// J^b(θ) with its six rows fixed in the type; `theta` has `dof()`
    /// values.
    pub(crate) fn body_jacobian_6xn(&self, theta: &[T]) -> Matrix6xX<T> {
        let mut jacobian = Matrix6xX::zeros(self.dof());
        body_columns(&self.joints, theta, &self.home_pose, |index, column| {
            jacobian.set_column(index, &column);
        });
        jacobian
    }

    /// [`DynChain::body_jacobian`], or the error if `theta.len()` is not
    /// [`DynChain::dof`].
    ///
    /// # Errors
    ///
    /// [`ThetaLengthError`] with both lengths.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3, ThetaLengthError};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let arm = DynChain::new(vec![Joint::prismatic(Vector3::<f64>::x()); 2], Se3::identity())?;
    /// assert_eq!(
    ///     arm.try_body_jacobian(&[0.0]).unwrap_err(),
    ///     ThetaLengthError { expected: 2, found: 1 }
    /// );
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn try_body_jacobian(&self, theta: &[T]) -> Result<DMatrix<T>, ThetaLengthError> {
        ThetaLengthError::check(theta, self.dof())?;
        Ok(self.body_jacobian(theta))
    }
}

/// The same chain with n = N joints and the default joint names.
///
/// # Example
///
/// ```
/// use screwgen::{Chain, DynChain, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::Vector3;
///
/// let fixed = PoeChain::new([Joint::revolute(Vector3::z(), Vector3::x()); 2], Se3::identity())?;
/// let dynamic = DynChain::from(fixed);
/// assert_eq!(dynamic.forward_kinematics(&[0.1, 0.2]), fixed.forward_kinematics(&[0.1, 0.2]));
/// # Ok::<(), screwgen::ChainError>(())
/// ```
impl<T: Real, const N: usize> From<PoeChain<T, N>> for DynChain<T> {
    fn from(chain: PoeChain<T, N>) -> Self {
        Self {
            joints: chain.joints().to_vec(),
            home_pose: *chain.home_pose(),
            joint_names: default_names("joint", N),
        }
    }
}

/// The chain as a [`PoeChain`] of `N` joints (no heap, and in lanes: the
/// batch API takes it), the joints and g0 as they are.
///
/// # Errors
/// [`DofError`] when the chain does not have `N` joints.
///
/// # Example
///
/// A chain read at run time, batched:
///
/// ```
/// use screwgen::{Chain, DynChain, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::Vector3;
///
/// let dynamic = DynChain::new(vec![Joint::revolute(Vector3::z(), Vector3::x()); 2], Se3::identity())?;
/// let fixed = PoeChain::<f64, 2>::try_from(&dynamic)?;
/// assert_eq!(fixed.forward_kinematics(&[0.1, 0.2]), dynamic.forward_kinematics(&[0.1, 0.2]));
/// # #[cfg(feature = "simd")]
/// # {
/// let thetas = vec![[0.1, 0.2]; 9];
/// let mut poses = vec![Se3::identity(); 9];
/// screwgen::batch::Batch::new().forward_kinematics(&fixed, &thetas, &mut poses).unwrap();
/// assert!((poses[8].translation - dynamic.forward_kinematics(&[0.1, 0.2]).translation).norm() < 1e-12);
/// # }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
impl<T: Real, const N: usize> TryFrom<&DynChain<T>> for PoeChain<T, N> {
    type Error = DofError;

    fn try_from(chain: &DynChain<T>) -> Result<Self, DofError> {
        let joints: [Joint<T>; N] = chain.joints.as_slice().try_into().map_err(|_| DofError {
            expected: N,
            found: chain.joints.len(),
        })?;
        Ok(PoeChain::from_checked(joints, chain.home_pose))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::serial::chain_trait::Chain;
    use crate::geometry::twist::{se3_hat, se3_vee};
    use crate::test_util::{expm4, random_chain, random_joint, Kind, Rng};
    use nalgebra::Matrix4;

    fn random_dyn_chain(rng: &mut Rng, joints: usize) -> DynChain<f64> {
        let joints = (0..joints).map(|_| random_joint(rng, Kind::Any)).collect();
        DynChain::new(joints, rng.pose()).unwrap()
    }

    /// g_e as a product of 4 x 4 matrix exponentials (Taylor series).
    fn pose_by_matrices(chain: &DynChain<f64>, theta: &[f64]) -> Matrix4<f64> {
        let mut pose = Matrix4::<f64>::identity();
        for (joint, &angle) in chain.joints().iter().zip(theta) {
            pose *= expm4(&(se3_hat(&joint.twist()) * angle));
        }
        pose * chain.home_pose().to_homogeneous()
    }

    #[test]
    fn a_30_joint_chain_matches_matrix_exponentials_and_finite_differences() {
        let mut rng = Rng::new(90);
        for _ in 0..3 {
            let chain = random_dyn_chain(&mut rng, 30);
            // Small angles keep the 30-fold product's rounding well below the tolerances.
            let theta: Vec<f64> = (0..30).map(|_| rng.uniform(-1.0, 1.0)).collect();
            let g = pose_by_matrices(&chain, &theta);
            let pose = chain.forward_kinematics(&theta);
            assert!((pose.to_homogeneous() - g).amax() < 1e-10);
            let spatial = chain.spatial_jacobian(&theta);
            let body = chain.body_jacobian(&theta);
            assert_eq!(spatial.shape(), (6, 30));
            assert!((&spatial - pose.adjoint() * &body).amax() < 1e-10);
            let g_inverse = g.try_inverse().unwrap();
            for i in 0..30 {
                let h = 1e-6;
                let (mut plus, mut minus) = (theta.clone(), theta.clone());
                plus[i] += h;
                minus[i] -= h;
                let dg = (pose_by_matrices(&chain, &plus) - pose_by_matrices(&chain, &minus))
                    / (2.0 * h);
                let expected = se3_vee(&(dg * g_inverse));
                assert!((spatial.column(i) - expected).norm() < 1e-6, "J^s {i}");
                let expected = se3_vee(&(g_inverse * dg));
                assert!((body.column(i) - expected).norm() < 1e-6, "J^b {i}");
            }
        }
    }

    #[test]
    fn agrees_with_the_fixed_size_chain() {
        let mut rng = Rng::new(91);
        for _ in 0..20 {
            let fixed = random_chain::<7>(&mut rng, &[Kind::Any]);
            let dynamic = DynChain::from(fixed);
            let theta: [f64; 7] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
            // The same code on the same numbers: the same bits.
            assert_eq!(
                dynamic.forward_kinematics(&theta),
                fixed.forward_kinematics(&theta)
            );
            assert_eq!(
                dynamic.spatial_jacobian(&theta).as_slice(),
                fixed.spatial_jacobian(&theta).as_slice()
            );
            assert_eq!(
                dynamic.body_jacobian(&theta).as_slice(),
                fixed.body_jacobian(&theta).as_slice()
            );
            assert_eq!(dynamic.joint_limits(), fixed.joint_limits());
        }
    }

    #[test]
    fn limits_and_names_are_carried() {
        let mut rng = Rng::new(92);
        let joints = vec![
            random_joint(&mut rng, Kind::Revolute)
                .with_limits(-1.0, 1.0)
                .with_velocity_limit(2.0),
            random_joint(&mut rng, Kind::Prismatic).with_effort_limit(30.0),
        ];
        let chain = DynChain::new(joints, Se3::identity()).unwrap();
        assert_eq!(chain.joint_names(), ["joint_1", "joint_2"]);
        assert_eq!(chain.joint_limits(), [Some([-1.0, 1.0]), None]);
        assert_eq!(chain.joint_velocity_limits(), [Some(2.0), None]);
        assert_eq!(chain.joint_effort_limits(), [None, Some(30.0)]);
        assert!(chain.within_limits(&[0.5, 7.0]));
        assert!(!chain.within_limits(&[1.5, 7.0]));
        let named = chain.with_joint_names(vec!["a".into(), "b".into()]);
        assert_eq!(named.joint_names(), ["a", "b"]);
    }

    #[test]
    fn new_runs_the_checks_of_poe_chain() {
        let bad = Joint::revolute(
            nalgebra::Vector3::new(0.0, 0.0, 0.5),
            nalgebra::Vector3::zeros(),
        );
        let good = Joint::prismatic(nalgebra::Vector3::x());
        assert_eq!(
            DynChain::new(vec![good, bad], Se3::identity()).unwrap_err(),
            PoeChain::new([good, bad], Se3::identity()).unwrap_err()
        );
        assert!(matches!(
            DynChain::new(vec![good, bad], Se3::identity()),
            Err(ChainError::NotUnit { index: 1, .. })
        ));
    }

    #[test]
    fn try_forms_return_both_lengths() {
        let mut rng = Rng::new(93);
        let chain = random_dyn_chain(&mut rng, 4);
        let short = [0.0; 3];
        let expected = ThetaLengthError {
            expected: 4,
            found: 3,
        };
        assert_eq!(chain.try_forward_kinematics(&short), Err(expected));
        assert_eq!(chain.try_spatial_jacobian(&short), Err(expected));
        assert_eq!(chain.try_body_jacobian(&[0.0; 5]).unwrap_err().found, 5);
        let theta = [0.1, 0.2, 0.3, 0.4];
        assert_eq!(
            chain.try_forward_kinematics(&theta),
            Ok(chain.forward_kinematics(&theta))
        );
        assert_eq!(
            chain.try_spatial_jacobian(&theta),
            Ok(chain.spatial_jacobian(&theta))
        );
        assert_eq!(
            chain.try_body_jacobian(&theta),
            Ok(chain.body_jacobian(&theta))
        );
        let source: &dyn core::error::Error = &expected;
        assert!(source.source().is_none());
    }

    #[test]
    #[should_panic(expected = "theta has 3 values, expected 4 (one per degree of freedom)")]
    fn forward_kinematics_panics_on_a_short_theta() {
        let mut rng = Rng::new(94);
        random_dyn_chain(&mut rng, 4).forward_kinematics(&[0.0; 3]);
    }

    #[test]
    #[should_panic(expected = "theta has 5 values, expected 4 (one per degree of freedom)")]
    fn spatial_jacobian_panics_on_a_long_theta() {
        let mut rng = Rng::new(95);
        random_dyn_chain(&mut rng, 4).spatial_jacobian(&[0.0; 5]);
    }

    #[test]
    #[should_panic(expected = "theta has 0 values, expected 4 (one per degree of freedom)")]
    fn body_jacobian_panics_on_an_empty_theta() {
        let mut rng = Rng::new(96);
        random_dyn_chain(&mut rng, 4).body_jacobian(&[]);
    }

    #[test]
    #[should_panic(expected = "1 joint names given, expected 4")]
    fn names_must_match_the_joints() {
        let mut rng = Rng::new(97);
        let _ = random_dyn_chain(&mut rng, 4).with_joint_names(vec!["one".into()]);
    }

    #[test]
    fn an_empty_chain_is_its_home_pose() {
        let mut rng = Rng::new(98);
        let home = rng.pose();
        let chain = DynChain::new(vec![], home).unwrap();
        assert_eq!(chain.forward_kinematics(&[]), home);
        assert_eq!(chain.spatial_jacobian(&[]).shape(), (6, 0));
        assert_eq!(chain.body_jacobian(&[]).shape(), (6, 0));
    }
}
