//! The dynamics of the run-time trees (fixed base): the five methods of
//! [`Dynamics`](crate::Dynamics) on [`PoeTree`] (fixed sizes, no heap) and
//! on [`DynTree`] (`&[T]` in, `DVector` / `DMatrix` out).
//!
//! Every joint moves its own body, mimic joints included. M and τ are in
//! θ's coordinates: a mimic joint j (θ_j = m θ_k + b) moves with
//! θ̇_j = m θ̇_k, and its torque counts m times on its master's, so
//! M = Pᵀ M_joints P and τ = Pᵀ τ_joints with P the coupling.

use nalgebra::{Const, SMatrix, SVector, Vector3};

use crate::chain::tree::poe_tree::PoeTree;
use crate::dynamics::bodies::{TreeBodies, Work};
use crate::dynamics::error::DynamicsError;
use crate::dynamics::outputs::{forward, mass, torques};
use crate::scalar::real::Real;

/// The dynamics of a tree with a fixed base: the signatures of
/// [`Dynamics`](crate::Dynamics), θ of the `N` independent joints.
///
/// # Example
///
/// Two pendulums on one base, the second a mimic of the first
/// (θ₂ = −θ₁): gravity on the second counts against the first.
///
/// ```
/// use screwgen::{Inertial, Joint, Mimic, PoeTree, Se3, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// let bob = |x: f64| Inertial::new(1.0, Vector3::new(x, 0.0, 0.0), Matrix3::zeros());
/// let hinge = Joint::revolute(Vector3::z(), Vector3::zeros());
/// let tree = PoeTree::<f64, 1, 1, 2>::new(
///     [
///         TreeJoint::new(hinge.with_inertial(bob(1.0)), None),
///         TreeJoint::new(hinge.with_inertial(bob(2.0)), None).mimicking(Mimic::new(0, -1.0, 0.0)),
///     ],
///     [TreeFrame::new(Some(0), Se3::identity())],
/// )?;
/// let gravity = Vector3::new(0.0, -9.81, 0.0);
/// // At θ = 0: 1 kg at 1 m pulls one way, 1 kg at 2 m (mirrored) the other.
/// let g = tree.gravity_torques(&[0.0], &gravity);
/// assert!((g[0] - 9.81 * (1.0 - 2.0)).abs() < 1e-12);
/// // M = 1 + (−1)² 4.
/// assert!((tree.mass_matrix(&[0.3])[(0, 0)] - 5.0).abs() < 1e-12);
/// # Ok::<(), screwgen::TreeError>(())
/// ```
impl<T: Real, const N: usize, const F: usize, const J: usize> PoeTree<T, N, F, J> {
    fn bodies(&self) -> TreeBodies<'_, T> {
        TreeBodies::new(self.joints(), self.couplings())
    }

    /// τ = M(θ) θ̈ + C(θ, θ̇) θ̇ + g(θ) by recursive Newton–Euler, over
    /// every joint of the tree.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Inertial, Joint, PoeTree, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// // A 2 kg carriage on a vertical slide.
    /// let cart = Inertial::new(2.0_f64, Vector3::zeros(), Matrix3::zeros());
    /// let lift = TreeJoint::new(Joint::prismatic(Vector3::z()).with_inertial(cart), None);
    /// let tree = PoeTree::<f64, 1, 1, 1>::new([lift], [TreeFrame::new(Some(0), Se3::identity())])?;
    /// let g = Vector3::new(0.0, 0.0, -9.81);
    /// let tau = tree.inverse_dynamics(&[0.3], &[0.0], &[1.0], &g);
    /// assert!((tau[0] - 2.0 * (1.0 + 9.81)).abs() < 1e-12);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn inverse_dynamics(
        &self,
        theta: &[T; N],
        theta_dot: &[T; N],
        theta_ddot: &[T; N],
        gravity: &Vector3<T>,
    ) -> SVector<T, N> {
        let (bodies, work) = (&self.bodies(), &mut [Work::new(); J]);
        let (rates, accelerations) = (Some(&theta_dot[..]), Some(&theta_ddot[..]));
        torques(bodies, work, Const, theta, rates, accelerations, gravity)
    }

    /// M(θ), N × N, symmetric, by the composite-rigid-body algorithm
    /// (joints on different branches do not couple), armatures on the
    /// diagonal.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Inertial, Joint, PoeTree, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// // A 2 kg carriage on a vertical slide.
    /// let cart = Inertial::new(2.0_f64, Vector3::zeros(), Matrix3::zeros());
    /// let lift = TreeJoint::new(Joint::prismatic(Vector3::z()).with_inertial(cart), None);
    /// let tree = PoeTree::<f64, 1, 1, 1>::new([lift], [TreeFrame::new(Some(0), Se3::identity())])?;
    /// let g = Vector3::new(0.0, 0.0, -9.81);
    /// let m = tree.mass_matrix(&[0.3]);
    /// assert_eq!(m[(0, 0)], 2.0);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn mass_matrix(&self, theta: &[T; N]) -> SMatrix<T, N, N> {
        mass(&self.bodies(), &mut [Work::new(); J], Const, theta)
    }

    /// g(θ): the torques that hold the tree still against `gravity`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Inertial, Joint, PoeTree, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// // A 2 kg carriage on a vertical slide.
    /// let cart = Inertial::new(2.0_f64, Vector3::zeros(), Matrix3::zeros());
    /// let lift = TreeJoint::new(Joint::prismatic(Vector3::z()).with_inertial(cart), None);
    /// let tree = PoeTree::<f64, 1, 1, 1>::new([lift], [TreeFrame::new(Some(0), Se3::identity())])?;
    /// let g = Vector3::new(0.0, 0.0, -9.81);
    /// let hold = tree.gravity_torques(&[0.3], &g);
    /// assert!((hold[0] - 2.0 * 9.81).abs() < 1e-12);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn gravity_torques(&self, theta: &[T; N], gravity: &Vector3<T>) -> SVector<T, N> {
        let (bodies, work) = (&self.bodies(), &mut [Work::new(); J]);
        torques(bodies, work, Const, theta, None, None, gravity)
    }

    /// C(θ, θ̇) θ̇ + g(θ).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Inertial, Joint, PoeTree, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// // A 2 kg carriage on a vertical slide.
    /// let cart = Inertial::new(2.0_f64, Vector3::zeros(), Matrix3::zeros());
    /// let lift = TreeJoint::new(Joint::prismatic(Vector3::z()).with_inertial(cart), None);
    /// let tree = PoeTree::<f64, 1, 1, 1>::new([lift], [TreeFrame::new(Some(0), Se3::identity())])?;
    /// let g = Vector3::new(0.0, 0.0, -9.81);
    /// let bias = tree.bias_torques(&[0.3], &[1.0], &g);
    /// assert!((bias[0] - 2.0 * 9.81).abs() < 1e-12);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn bias_torques(
        &self,
        theta: &[T; N],
        theta_dot: &[T; N],
        gravity: &Vector3<T>,
    ) -> SVector<T, N> {
        let (bodies, work) = (&self.bodies(), &mut [Work::new(); J]);
        torques(
            bodies,
            work,
            Const,
            theta,
            Some(&theta_dot[..]),
            None,
            gravity,
        )
    }

    /// θ̈ = M⁻¹ (τ − C θ̇ − g), M factored by Cholesky.
    ///
    /// # Errors
    ///
    /// [`DynamicsError::SingularMassMatrix`] where M(θ) is singular.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Inertial, Joint, PoeTree, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// // A 2 kg carriage on a vertical slide.
    /// let cart = Inertial::new(2.0_f64, Vector3::zeros(), Matrix3::zeros());
    /// let lift = TreeJoint::new(Joint::prismatic(Vector3::z()).with_inertial(cart), None);
    /// let tree = PoeTree::<f64, 1, 1, 1>::new([lift], [TreeFrame::new(Some(0), Se3::identity())])?;
    /// let g = Vector3::new(0.0, 0.0, -9.81);
    /// let fall = tree.forward_dynamics(&[0.3], &[0.0], &[0.0], &g)?;
    /// assert!((fall[0] + 9.81).abs() < 1e-12);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn forward_dynamics(
        &self,
        theta: &[T; N],
        theta_dot: &[T; N],
        tau: &[T; N],
        gravity: &Vector3<T>,
    ) -> Result<SVector<T, N>, DynamicsError> {
        let mass = self.mass_matrix(theta);
        forward(mass, self.bias_torques(theta, theta_dot, gravity), tau)
    }
}

#[cfg(feature = "std")]
mod dynamic {
    use std::vec;

    use nalgebra::{DMatrix, DVector, Dyn, Vector3};

    use crate::chain::error::ThetaLengthError;
    use crate::chain::tree::dyn_tree::DynTree;
    use crate::dynamics::bodies::{TreeBodies, Work};
    use crate::dynamics::error::DynamicsError;
    use crate::dynamics::outputs::{forward, mass, torques};
    use crate::scalar::real::Real;

    /// The dynamics of a tree known at run time (fixed base), as
    /// [`PoeTree`](crate::PoeTree) computes it: `&[T]` of
    /// [`DynTree::dof`] values in (θ of the independent joints),
    /// `DVector` / `DMatrix` out. Each panics on a slice of the wrong
    /// length; the `try_` forms return the [`ThetaLengthError`].
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynTree, Inertial, Joint, Se3, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// // Two slides on one base, each carrying 2 kg: they do not couple.
    /// let cart = Inertial::new(2.0_f64, Vector3::zeros(), Matrix3::zeros());
    /// let x = Joint::prismatic(Vector3::x()).with_inertial(cart);
    /// let z = Joint::prismatic(Vector3::z()).with_inertial(cart);
    /// let tree = DynTree::new(
    ///     vec![TreeJoint::new(x, None), TreeJoint::new(z, None)],
    ///     vec![TreeFrame::new(Some(0), Se3::identity()), TreeFrame::new(Some(1), Se3::identity())],
    /// )?;
    /// let m = tree.mass_matrix(&[0.1, 0.2]);
    /// assert_eq!((m[(0, 0)], m[(0, 1)], m[(1, 1)]), (2.0, 0.0, 2.0));
    /// let gravity = Vector3::new(0.0, 0.0, -9.81);
    /// let tau = tree.inverse_dynamics(&[0.1, 0.2], &[0.0; 2], &[1.0, 1.0], &gravity);
    /// assert!((tau[0] - 2.0).abs() < 1e-12 && (tau[1] - 2.0 * 10.81).abs() < 1e-12);
    /// assert!(tree.try_mass_matrix(&[0.0]).is_err());
    /// let theta_ddot = tree.forward_dynamics(&[0.1, 0.2], &[0.0; 2], &[2.0, 0.0], &gravity);
    /// assert!((theta_ddot.unwrap()[1] + 9.81).abs() < 1e-12);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    impl<T: Real> DynTree<T> {
        fn bodies(&self) -> TreeBodies<'_, T> {
            TreeBodies::new(self.joints(), self.couplings())
        }

        fn work(&self) -> std::vec::Vec<Work<T>> {
            vec![Work::new(); self.joints().len()]
        }

        /// τ = M(θ) θ̈ + C(θ, θ̇) θ̇ + g(θ) by recursive Newton–Euler.
        ///
        /// # Panics
        ///
        /// If a slice is not [`DynTree::dof`] long.
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynTree, Inertial, Joint, Se3, TreeFrame, TreeJoint};
        /// use screwgen::nalgebra::{Matrix3, Vector3};
        ///
        /// // A 2 kg carriage on a vertical slide.
        /// let cart = Inertial::new(2.0_f64, Vector3::zeros(), Matrix3::zeros());
        /// let lift = TreeJoint::new(Joint::prismatic(Vector3::z()).with_inertial(cart), None);
        /// let tree = DynTree::new(vec![lift], vec![TreeFrame::new(Some(0), Se3::identity())])?;
        /// let g = Vector3::new(0.0, 0.0, -9.81);
        /// let tau = tree.inverse_dynamics(&[0.3], &[0.0], &[1.0], &g);
        /// assert!((tau[0] - 2.0 * (1.0 + 9.81)).abs() < 1e-12);
        /// # Ok::<(), Box<dyn std::error::Error>>(())
        /// ```
        #[track_caller]
        pub fn inverse_dynamics(
            &self,
            theta: &[T],
            theta_dot: &[T],
            theta_ddot: &[T],
            gravity: &Vector3<T>,
        ) -> DVector<T> {
            ThetaLengthError::assert_each(&[theta, theta_dot, theta_ddot], self.dof());
            let (rates, accelerations) = (Some(theta_dot), Some(theta_ddot));
            let (bodies, work, dof) = (&self.bodies(), &mut self.work(), Dyn(self.dof()));
            torques(bodies, work, dof, theta, rates, accelerations, gravity)
        }

        /// [`DynTree::inverse_dynamics`], or the error of the first slice
        /// that is not `dof()` long.
        ///
        /// # Errors
        ///
        /// [`ThetaLengthError`] with both lengths.
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynTree, Inertial, Joint, Se3, TreeFrame, TreeJoint};
        /// use screwgen::nalgebra::{Matrix3, Vector3};
        ///
        /// // A 2 kg carriage on a vertical slide.
        /// let cart = Inertial::new(2.0_f64, Vector3::zeros(), Matrix3::zeros());
        /// let lift = TreeJoint::new(Joint::prismatic(Vector3::z()).with_inertial(cart), None);
        /// let tree = DynTree::new(vec![lift], vec![TreeFrame::new(Some(0), Se3::identity())])?;
        /// let g = Vector3::new(0.0, 0.0, -9.81);
        /// let short = tree.try_inverse_dynamics(&[0.3], &[], &[1.0], &g);
        /// assert!(short.is_err());
        /// # Ok::<(), Box<dyn std::error::Error>>(())
        /// ```
        pub fn try_inverse_dynamics(
            &self,
            theta: &[T],
            theta_dot: &[T],
            theta_ddot: &[T],
            gravity: &Vector3<T>,
        ) -> Result<DVector<T>, ThetaLengthError> {
            ThetaLengthError::check_each(&[theta, theta_dot, theta_ddot], self.dof())?;
            Ok(self.inverse_dynamics(theta, theta_dot, theta_ddot, gravity))
        }

        /// M(θ), dof × dof, symmetric, armatures on the diagonal.
        ///
        /// # Panics
        ///
        /// If `theta` is not [`DynTree::dof`] long.
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynTree, Inertial, Joint, Se3, TreeFrame, TreeJoint};
        /// use screwgen::nalgebra::{Matrix3, Vector3};
        ///
        /// // A 2 kg carriage on a vertical slide.
        /// let cart = Inertial::new(2.0_f64, Vector3::zeros(), Matrix3::zeros());
        /// let lift = TreeJoint::new(Joint::prismatic(Vector3::z()).with_inertial(cart), None);
        /// let tree = DynTree::new(vec![lift], vec![TreeFrame::new(Some(0), Se3::identity())])?;
        /// let g = Vector3::new(0.0, 0.0, -9.81);
        /// let m = tree.mass_matrix(&[0.3]);
        /// assert_eq!(m[(0, 0)], 2.0);
        /// # Ok::<(), Box<dyn std::error::Error>>(())
        /// ```
        #[track_caller]
        pub fn mass_matrix(&self, theta: &[T]) -> DMatrix<T> {
            ThetaLengthError::assert(theta, self.dof());
            mass(&self.bodies(), &mut self.work(), Dyn(self.dof()), theta)
        }

        /// [`DynTree::mass_matrix`], or the error if `theta` is not
        /// `dof()` long.
        ///
        /// # Errors
        ///
        /// [`ThetaLengthError`] with both lengths.
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynTree, Inertial, Joint, Se3, TreeFrame, TreeJoint};
        /// use screwgen::nalgebra::{Matrix3, Vector3};
        ///
        /// // A 2 kg carriage on a vertical slide.
        /// let cart = Inertial::new(2.0_f64, Vector3::zeros(), Matrix3::zeros());
        /// let lift = TreeJoint::new(Joint::prismatic(Vector3::z()).with_inertial(cart), None);
        /// let tree = DynTree::new(vec![lift], vec![TreeFrame::new(Some(0), Se3::identity())])?;
        /// let g = Vector3::new(0.0, 0.0, -9.81);
        /// let m = tree.try_mass_matrix(&[0.3])?;
        /// assert_eq!(m[(0, 0)], 2.0);
        /// # Ok::<(), Box<dyn std::error::Error>>(())
        /// ```
        pub fn try_mass_matrix(&self, theta: &[T]) -> Result<DMatrix<T>, ThetaLengthError> {
            ThetaLengthError::check(theta, self.dof())?;
            Ok(self.mass_matrix(theta))
        }

        /// g(θ): the torques that hold the tree still against `gravity`.
        ///
        /// # Panics
        ///
        /// If `theta` is not [`DynTree::dof`] long.
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynTree, Inertial, Joint, Se3, TreeFrame, TreeJoint};
        /// use screwgen::nalgebra::{Matrix3, Vector3};
        ///
        /// // A 2 kg carriage on a vertical slide.
        /// let cart = Inertial::new(2.0_f64, Vector3::zeros(), Matrix3::zeros());
        /// let lift = TreeJoint::new(Joint::prismatic(Vector3::z()).with_inertial(cart), None);
        /// let tree = DynTree::new(vec![lift], vec![TreeFrame::new(Some(0), Se3::identity())])?;
        /// let g = Vector3::new(0.0, 0.0, -9.81);
        /// let hold = tree.gravity_torques(&[0.3], &g);
        /// assert!((hold[0] - 2.0 * 9.81).abs() < 1e-12);
        /// # Ok::<(), Box<dyn std::error::Error>>(())
        /// ```
        #[track_caller]
        pub fn gravity_torques(&self, theta: &[T], gravity: &Vector3<T>) -> DVector<T> {
            ThetaLengthError::assert(theta, self.dof());
            let (bodies, work, dof) = (&self.bodies(), &mut self.work(), Dyn(self.dof()));
            torques(bodies, work, dof, theta, None, None, gravity)
        }

        /// [`DynTree::gravity_torques`], or the error if `theta` is not
        /// `dof()` long.
        ///
        /// # Errors
        ///
        /// [`ThetaLengthError`] with both lengths.
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynTree, Inertial, Joint, Se3, TreeFrame, TreeJoint};
        /// use screwgen::nalgebra::{Matrix3, Vector3};
        ///
        /// // A 2 kg carriage on a vertical slide.
        /// let cart = Inertial::new(2.0_f64, Vector3::zeros(), Matrix3::zeros());
        /// let lift = TreeJoint::new(Joint::prismatic(Vector3::z()).with_inertial(cart), None);
        /// let tree = DynTree::new(vec![lift], vec![TreeFrame::new(Some(0), Se3::identity())])?;
        /// let g = Vector3::new(0.0, 0.0, -9.81);
        /// let long = tree.try_gravity_torques(&[0.0, 0.0], &g);
        /// assert!(long.is_err());
        /// # Ok::<(), Box<dyn std::error::Error>>(())
        /// ```
        pub fn try_gravity_torques(
            &self,
            theta: &[T],
            gravity: &Vector3<T>,
        ) -> Result<DVector<T>, ThetaLengthError> {
            ThetaLengthError::check(theta, self.dof())?;
            Ok(self.gravity_torques(theta, gravity))
        }

        /// C(θ, θ̇) θ̇ + g(θ).
        ///
        /// # Panics
        ///
        /// If a slice is not [`DynTree::dof`] long.
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynTree, Inertial, Joint, Se3, TreeFrame, TreeJoint};
        /// use screwgen::nalgebra::{Matrix3, Vector3};
        ///
        /// // A 2 kg carriage on a vertical slide.
        /// let cart = Inertial::new(2.0_f64, Vector3::zeros(), Matrix3::zeros());
        /// let lift = TreeJoint::new(Joint::prismatic(Vector3::z()).with_inertial(cart), None);
        /// let tree = DynTree::new(vec![lift], vec![TreeFrame::new(Some(0), Se3::identity())])?;
        /// let g = Vector3::new(0.0, 0.0, -9.81);
        /// let bias = tree.bias_torques(&[0.3], &[1.0], &g);
        /// assert!((bias[0] - 2.0 * 9.81).abs() < 1e-12);
        /// # Ok::<(), Box<dyn std::error::Error>>(())
        /// ```
        #[track_caller]
        pub fn bias_torques(
            &self,
            theta: &[T],
            theta_dot: &[T],
            gravity: &Vector3<T>,
        ) -> DVector<T> {
            ThetaLengthError::assert_each(&[theta, theta_dot], self.dof());
            let (bodies, work, dof) = (&self.bodies(), &mut self.work(), Dyn(self.dof()));
            torques(bodies, work, dof, theta, Some(theta_dot), None, gravity)
        }

        /// [`DynTree::bias_torques`], or the error of the first slice that
        /// is not `dof()` long.
        ///
        /// # Errors
        ///
        /// [`ThetaLengthError`] with both lengths.
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynTree, Inertial, Joint, Se3, TreeFrame, TreeJoint};
        /// use screwgen::nalgebra::{Matrix3, Vector3};
        ///
        /// // A 2 kg carriage on a vertical slide.
        /// let cart = Inertial::new(2.0_f64, Vector3::zeros(), Matrix3::zeros());
        /// let lift = TreeJoint::new(Joint::prismatic(Vector3::z()).with_inertial(cart), None);
        /// let tree = DynTree::new(vec![lift], vec![TreeFrame::new(Some(0), Se3::identity())])?;
        /// let g = Vector3::new(0.0, 0.0, -9.81);
        /// let bias = tree.try_bias_torques(&[0.3], &[0.0], &g)?;
        /// assert!((bias[0] - 2.0 * 9.81).abs() < 1e-12);
        /// # Ok::<(), Box<dyn std::error::Error>>(())
        /// ```
        pub fn try_bias_torques(
            &self,
            theta: &[T],
            theta_dot: &[T],
            gravity: &Vector3<T>,
        ) -> Result<DVector<T>, ThetaLengthError> {
            ThetaLengthError::check_each(&[theta, theta_dot], self.dof())?;
            Ok(self.bias_torques(theta, theta_dot, gravity))
        }

        /// θ̈ = M⁻¹ (τ − C θ̇ − g), M factored by Cholesky.
        ///
        /// # Errors
        ///
        /// [`DynamicsError::SingularMassMatrix`] where M(θ) is singular.
        ///
        /// # Panics
        ///
        /// If a slice is not [`DynTree::dof`] long.
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynTree, Inertial, Joint, Se3, TreeFrame, TreeJoint};
        /// use screwgen::nalgebra::{Matrix3, Vector3};
        ///
        /// // A 2 kg carriage on a vertical slide.
        /// let cart = Inertial::new(2.0_f64, Vector3::zeros(), Matrix3::zeros());
        /// let lift = TreeJoint::new(Joint::prismatic(Vector3::z()).with_inertial(cart), None);
        /// let tree = DynTree::new(vec![lift], vec![TreeFrame::new(Some(0), Se3::identity())])?;
        /// let g = Vector3::new(0.0, 0.0, -9.81);
        /// let fall = tree.forward_dynamics(&[0.3], &[0.0], &[0.0], &g)?;
        /// assert!((fall[0] + 9.81).abs() < 1e-12);
        /// # Ok::<(), Box<dyn std::error::Error>>(())
        /// ```
        #[track_caller]
        pub fn forward_dynamics(
            &self,
            theta: &[T],
            theta_dot: &[T],
            tau: &[T],
            gravity: &Vector3<T>,
        ) -> Result<DVector<T>, DynamicsError> {
            ThetaLengthError::assert(tau, self.dof());
            let mass = self.mass_matrix(theta);
            forward(mass, self.bias_torques(theta, theta_dot, gravity), tau)
        }
    }
}
