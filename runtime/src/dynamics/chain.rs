//! The dynamics of the run-time chains: [`Dynamics`] for [`PoeChain`] (no
//! heap: the work arrays are on the stack) and the same five methods on
//! [`DynChain`], `&[T]` in and `DVector` / `DMatrix` out.

use nalgebra::{Const, SMatrix, SVector, Vector3};

use crate::chain::serial::poe::PoeChain;
use crate::dynamics::bodies::Work;
use crate::dynamics::error::DynamicsError;
use crate::dynamics::outputs::{forward, mass, torques};
use crate::dynamics::traits::Dynamics;
use crate::scalar::real::Real;

/// Recursive Newton–Euler and the composite-rigid-body algorithm over the
/// chain's joints (each joint's [`Inertial`](crate::Inertial) the body it
/// moves, in the base frame at θ = 0), the loops the generated code is
/// checked against.
///
/// # Example
///
/// A pendulum: a 2 kg point mass 0.5 m along x from a hinge about z, with
/// gravity along −y. M = m l², g(θ) = m g l cos θ.
///
/// ```
/// use screwgen::{Dynamics, Inertial, Joint, PoeChain, Se3};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// let bob = Inertial::new(2.0_f64, Vector3::new(0.5, 0.0, 0.0), Matrix3::zeros());
/// let hinge = Joint::revolute(Vector3::z(), Vector3::zeros()).with_inertial(bob);
/// let pendulum = PoeChain::new([hinge], Se3::identity())?;
/// let gravity = Vector3::new(0.0, -9.81, 0.0);
/// let theta: f64 = 0.3;
/// let m = pendulum.mass_matrix(&[theta]);
/// assert!((m[(0, 0)] - 2.0 * 0.25).abs() < 1e-15);
/// let g = pendulum.gravity_torques(&[theta], &gravity);
/// assert!((g[0] - 2.0 * 9.81 * 0.5 * theta.cos()).abs() < 1e-13);
/// let tau = pendulum.inverse_dynamics(&[theta], &[1.0], &[2.0], &gravity);
/// assert!((tau[0] - (0.5 * 2.0 + g[0])).abs() < 1e-13);
/// let theta_ddot = pendulum.forward_dynamics(&[theta], &[1.0], &[tau[0]], &gravity)?;
/// assert!((theta_ddot[0] - 2.0).abs() < 1e-12);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
impl<T: Real, const N: usize> Dynamics<N> for PoeChain<T, N> {
    fn inverse_dynamics(
        &self,
        theta: &[T; N],
        theta_dot: &[T; N],
        theta_ddot: &[T; N],
        gravity: &Vector3<T>,
    ) -> SVector<T, N> {
        let (joints, work) = (&self.joints()[..], &mut [Work::new(); N]);
        let (rates, accelerations) = (Some(&theta_dot[..]), Some(&theta_ddot[..]));
        torques(joints, work, Const, theta, rates, accelerations, gravity)
    }

    fn mass_matrix(&self, theta: &[T; N]) -> SMatrix<T, N, N> {
        mass(&self.joints()[..], &mut [Work::new(); N], Const, theta)
    }

    fn gravity_torques(&self, theta: &[T; N], gravity: &Vector3<T>) -> SVector<T, N> {
        let (joints, work) = (&self.joints()[..], &mut [Work::new(); N]);
        torques(joints, work, Const, theta, None, None, gravity)
    }

    fn bias_torques(
        &self,
        theta: &[T; N],
        theta_dot: &[T; N],
        gravity: &Vector3<T>,
    ) -> SVector<T, N> {
        let (joints, work) = (&self.joints()[..], &mut [Work::new(); N]);
        torques(
            joints,
            work,
            Const,
            theta,
            Some(&theta_dot[..]),
            None,
            gravity,
        )
    }

    /// θ̈ = M⁻¹ (τ − C θ̇ − g), M factored by Cholesky.
    fn forward_dynamics(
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
    use crate::chain::serial::dyn_chain::DynChain;
    use crate::dynamics::bodies::Work;
    use crate::dynamics::error::DynamicsError;
    use crate::dynamics::outputs::{forward, mass, torques};
    use crate::scalar::real::Real;

    /// The dynamics of a chain known at run time: the five methods of
    /// [`Dynamics`](crate::Dynamics), `&[T]` in (each `dof()` long),
    /// `DVector` / `DMatrix` out, computed as [`PoeChain`](crate::PoeChain)
    /// computes them. Each panics on a slice of the wrong length (the
    /// message gives both lengths); the `try_` forms return the
    /// [`ThetaLengthError`] instead.
    impl<T: Real> DynChain<T> {
        /// τ = M(θ) θ̈ + C(θ, θ̇) θ̇ + g(θ) by recursive Newton–Euler
        /// (n values; `gravity` in the base frame, e.g. `[0, 0, −9.81]`).
        ///
        /// # Panics
        ///
        /// If a slice is not [`DynChain::dof`] long.
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynChain, Inertial, Joint, Se3};
        /// use screwgen::nalgebra::{Matrix3, Vector3};
        ///
        /// // A 3 kg carriage on a vertical slide: τ = m (θ̈ + 9.81).
        /// let carriage = Inertial::new(3.0_f64, Vector3::zeros(), Matrix3::zeros());
        /// let slide = Joint::prismatic(Vector3::z()).with_inertial(carriage);
        /// let lift = DynChain::new(vec![slide], Se3::identity())?;
        /// let tau = lift.inverse_dynamics(&[0.2], &[0.5], &[1.0], &Vector3::new(0.0, 0.0, -9.81));
        /// assert!((tau[0] - 3.0 * (1.0 + 9.81)).abs() < 1e-12);
        /// # Ok::<(), screwgen::ChainError>(())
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
            let (dof, work) = (Dyn(self.dof()), &mut self.work());
            torques(
                self.joints(),
                work,
                dof,
                theta,
                rates,
                accelerations,
                gravity,
            )
        }

        /// [`DynChain::inverse_dynamics`], or the error of the first slice
        /// that is not `dof()` long.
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
        /// let g = Vector3::zeros();
        /// assert_eq!(
        ///     arm.try_inverse_dynamics(&[0.0], &[0.0, 1.0], &[0.0], &g),
        ///     Err(ThetaLengthError { expected: 1, found: 2 })
        /// );
        /// # Ok::<(), screwgen::ChainError>(())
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

        /// M(θ), n × n, symmetric, by the composite-rigid-body algorithm,
        /// with each joint's armature on the diagonal.
        ///
        /// # Panics
        ///
        /// If `theta` is not [`DynChain::dof`] long.
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynChain, Inertial, Joint, Se3};
        /// use screwgen::nalgebra::{Matrix3, Vector3};
        ///
        /// let bob = Inertial::new(2.0_f64, Vector3::new(0.5, 0.0, 0.0), Matrix3::zeros());
        /// let hinge = Joint::revolute(Vector3::z(), Vector3::zeros())
        ///     .with_inertial(bob)
        ///     .with_armature(0.1);
        /// let pendulum = DynChain::new(vec![hinge], Se3::identity())?;
        /// // m l² + armature.
        /// assert!((pendulum.mass_matrix(&[1.0])[(0, 0)] - 0.6).abs() < 1e-15);
        /// # Ok::<(), screwgen::ChainError>(())
        /// ```
        #[track_caller]
        pub fn mass_matrix(&self, theta: &[T]) -> DMatrix<T> {
            ThetaLengthError::assert(theta, self.dof());
            mass(self.joints(), &mut self.work(), Dyn(self.dof()), theta)
        }

        /// [`DynChain::mass_matrix`], or the error if `theta` is not
        /// `dof()` long.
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
        /// assert!(arm.try_mass_matrix(&[]).is_err());
        /// # Ok::<(), screwgen::ChainError>(())
        /// ```
        pub fn try_mass_matrix(&self, theta: &[T]) -> Result<DMatrix<T>, ThetaLengthError> {
            ThetaLengthError::check(theta, self.dof())?;
            Ok(self.mass_matrix(theta))
        }

        /// g(θ): the torques that hold the chain still against `gravity`
        /// (base frame).
        ///
        /// # Panics
        ///
        /// If `theta` is not [`DynChain::dof`] long.
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynChain, Inertial, Joint, Se3};
        /// use screwgen::nalgebra::{Matrix3, Vector3};
        ///
        /// let bob = Inertial::new(2.0_f64, Vector3::new(0.5, 0.0, 0.0), Matrix3::zeros());
        /// let hinge = Joint::revolute(Vector3::z(), Vector3::zeros()).with_inertial(bob);
        /// let pendulum = DynChain::new(vec![hinge], Se3::identity())?;
        /// let g = pendulum.gravity_torques(&[0.0], &Vector3::new(0.0, -9.81, 0.0));
        /// assert!((g[0] - 2.0 * 9.81 * 0.5).abs() < 1e-13);
        /// # Ok::<(), screwgen::ChainError>(())
        /// ```
        #[track_caller]
        pub fn gravity_torques(&self, theta: &[T], gravity: &Vector3<T>) -> DVector<T> {
            ThetaLengthError::assert(theta, self.dof());
            let (dof, work) = (Dyn(self.dof()), &mut self.work());
            torques(self.joints(), work, dof, theta, None, None, gravity)
        }

        /// [`DynChain::gravity_torques`], or the error if `theta` is not
        /// `dof()` long.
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
        /// let arm = DynChain::new(vec![Joint::prismatic(Vector3::x())], Se3::identity())?;
        /// assert!(arm.try_gravity_torques(&[0.0, 0.0], &Vector3::zeros()).is_err());
        /// # Ok::<(), screwgen::ChainError>(())
        /// ```
        pub fn try_gravity_torques(
            &self,
            theta: &[T],
            gravity: &Vector3<T>,
        ) -> Result<DVector<T>, ThetaLengthError> {
            ThetaLengthError::check(theta, self.dof())?;
            Ok(self.gravity_torques(theta, gravity))
        }

        /// C(θ, θ̇) θ̇ + g(θ): inverse dynamics at θ̈ = 0.
        ///
        /// # Panics
        ///
        /// If a slice is not [`DynChain::dof`] long.
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynChain, Inertial, Joint, Se3};
        /// use screwgen::nalgebra::{Matrix3, Vector3};
        ///
        /// // A spinning pendulum in zero gravity needs no torque.
        /// let bob = Inertial::new(2.0_f64, Vector3::new(0.5, 0.0, 0.0), Matrix3::zeros());
        /// let hinge = Joint::revolute(Vector3::z(), Vector3::zeros()).with_inertial(bob);
        /// let pendulum = DynChain::new(vec![hinge], Se3::identity())?;
        /// let bias = pendulum.bias_torques(&[0.4], &[3.0], &Vector3::zeros());
        /// assert!(bias[0].abs() < 1e-14);
        /// # Ok::<(), screwgen::ChainError>(())
        /// ```
        #[track_caller]
        pub fn bias_torques(
            &self,
            theta: &[T],
            theta_dot: &[T],
            gravity: &Vector3<T>,
        ) -> DVector<T> {
            ThetaLengthError::assert_each(&[theta, theta_dot], self.dof());
            let (dof, work) = (Dyn(self.dof()), &mut self.work());
            torques(
                self.joints(),
                work,
                dof,
                theta,
                Some(theta_dot),
                None,
                gravity,
            )
        }

        /// [`DynChain::bias_torques`], or the error of the first slice
        /// that is not `dof()` long.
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
        /// let arm = DynChain::new(vec![Joint::prismatic(Vector3::x())], Se3::identity())?;
        /// assert!(arm.try_bias_torques(&[0.0], &[], &Vector3::zeros()).is_err());
        /// # Ok::<(), screwgen::ChainError>(())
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
        /// [`DynamicsError::SingularMassMatrix`] where M(θ) is singular (a
        /// joint that moves no mass and has no armature), never NaN.
        ///
        /// # Panics
        ///
        /// If a slice is not [`DynChain::dof`] long.
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynChain, DynamicsError, Joint, Se3};
        /// use screwgen::nalgebra::Vector3;
        ///
        /// // Nothing moves with the slide: no acceleration answers a force.
        /// let massless = DynChain::new(vec![Joint::prismatic(Vector3::x())], Se3::identity())?;
        /// let answer = massless.forward_dynamics(&[0.0], &[0.0], &[1.0], &Vector3::zeros());
        /// assert_eq!(answer, Err(DynamicsError::SingularMassMatrix { index: 0 }));
        ///
        /// let rotor = massless.joints()[0].with_armature(0.5);
        /// let driven = DynChain::new(vec![rotor], Se3::identity())?;
        /// let theta_ddot = driven.forward_dynamics(&[0.0], &[0.0], &[1.0], &Vector3::zeros());
        /// let theta_ddot: f64 = theta_ddot.unwrap()[0];
        /// assert!((theta_ddot - 2.0).abs() < 1e-15);
        /// # Ok::<(), screwgen::ChainError>(())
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

        /// The recursions' work array, one entry per joint.
        pub(crate) fn work(&self) -> std::vec::Vec<Work<T>> {
            vec![Work::new(); self.dof()]
        }
    }
}
