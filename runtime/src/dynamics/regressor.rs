//! The inertial-parameter regressor: inverse dynamics is linear in each
//! body's ten inertial parameters, τ = Y(θ, θ̇, θ̈, g) π.
//!
//! With every quantity in the base frame (as in `newton_euler`), body j's
//! wrench is F_j = G_j(θ) A_j − ad_{V_j}ᵀ G_j(θ) V_j, and its spatial
//! inertia at θ is the one at θ = 0 moved by its prefix P_j:
//! G_j(θ) = Ad_{P_j⁻¹}ᵀ G_j Ad_{P_j⁻¹}. Writing v = Ad_{P_j⁻¹} V_j and
//! a = Ad_{P_j⁻¹} A_j (the twists seen from the body's frame at θ = 0),
//!
//! ```text
//! F_j = Ad_{P_j⁻¹}ᵀ (G_j a − ad_vᵀ G_j v) = Ad_{P_j⁻¹}ᵀ K(v, a) π_j
//! ```
//!
//! with K the 6 × 10 body regressor ([`body_regressor`]). A joint i at or
//! before j carries F_j, so Y's block (i, j) is (Ad_{P_j⁻¹} S_i)ᵀ K(v, a)
//! and every other block is zero. The armature is not in Y: it adds
//! a_i θ̈_i to τ_i on its own (an N-column term, diag(θ̈)).

use nalgebra::allocator::Allocator;
use nalgebra::{Const, DefaultAllocator, Dim, OMatrix, SMatrix, SVector, Vector3};

use crate::chain::joint::Joint;
use crate::chain::serial::chain_trait::Chain;
use crate::chain::serial::poe::PoeChain;
use crate::dynamics::bodies::{Bodies, Work};
use crate::dynamics::newton_euler::motion;
use crate::geometry::se3::Se3;
use crate::geometry::so3::so3_hat;
use crate::geometry::twist::{angular, linear, Twist};
use crate::scalar::real::Real;

/// Inverse dynamics as a linear map of the inertial parameters:
///
/// τ = Y(θ, θ̇, θ̈, g) π + diag(θ̈) a
///
/// Y is N × P with P = 10 N: ten columns per body, in θ order, and
/// π_i = [m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz], the
/// mass, the first moment and the inertia tensor about the base frame's
/// origin, all in the base frame at θ = 0 (I_O = I_c + m (|c|² 1 − c cᵀ),
/// I_c the inertia about the centre of mass): the frame of the joints'
/// ω and q. [`Inertial::to_parameters`](crate::Inertial::to_parameters)
/// and [`Inertial::from_parameters`](crate::Inertial::from_parameters)
/// convert. Pinocchio's `computeJointTorqueRegressor` parameterizes each
/// body in its joint's local frame instead; Y π = τ holds either way.
///
/// a are the joints' armatures, not in Y: Y keeps exactly 10 N columns
/// and the armature is its own N-column term diag(θ̈)
/// ([`armature_regressor`]). `gravity` is the acceleration of gravity in
/// the base frame, e.g. `[0, 0, −9.81]`.
///
/// A payload at the tool adds ten columns of its own
/// ([`PoeChain::payload_regressor`], in the tool frame); equivalently it
/// adds its base-frame parameters to the last body's π.
///
/// # Example
///
/// ```
/// use screwgen::{Dynamics, Inertial, Joint, PoeChain, Regressor, Se3};
/// use screwgen::nalgebra::{Matrix3, SVector, Vector3};
///
/// let bob = Inertial::new(2.0_f64, Vector3::new(0.5, 0.0, 0.0), Matrix3::identity() * 0.01);
/// let hinge = Joint::revolute(Vector3::z(), Vector3::zeros()).with_inertial(bob);
/// let pendulum = PoeChain::new([hinge], Se3::identity())?;
/// let gravity = Vector3::new(0.0, -9.81, 0.0);
/// let y: screwgen::nalgebra::SMatrix<f64, 1, 10> =
///     pendulum.joint_torque_regressor(&[0.3], &[1.0], &[2.0], &gravity);
/// let pi: SVector<f64, 10> = pendulum.inertial_parameters();
/// let tau = pendulum.inverse_dynamics(&[0.3], &[1.0], &[2.0], &gravity);
/// assert!(((y * pi)[0] - tau[0]).abs() < 1e-12);
/// # Ok::<(), screwgen::ChainError>(())
/// ```
///
/// Implemented by the run-time [`PoeChain`] (and, with `DMatrix` /
/// `DVector`, by [`DynChain`](crate::DynChain)'s methods of the same names).
pub trait Regressor<const N: usize, const P: usize>: Chain<N> {
    /// Y(θ, θ̇, θ̈, g), N × P (P = 10 N): τ = Y π plus the armature term.
    fn joint_torque_regressor(
        &self,
        theta: &[Self::Scalar; N],
        theta_dot: &[Self::Scalar; N],
        theta_ddot: &[Self::Scalar; N],
        gravity: &Vector3<Self::Scalar>,
    ) -> SMatrix<Self::Scalar, N, P>;

    /// π of the chain's own inertials, in the order of the columns.
    fn inertial_parameters(&self) -> SVector<Self::Scalar, P>;
}

/// K(v, a), the 6 × 10 regressor of one body: G a − ad_vᵀ G v = K(v, a) π
/// for the spatial inertia G = [m 1, −ĥ; ĥ, I_O] of π = [m, h, I_O] and
/// twists v = [u; w], a = [a_u; a_w]:
///
/// ```text
/// f = m (a_u + w × u) + (â_w + ŵ ŵ) h
/// n = −(a_u + w × u)^ h + (L(a_w) + ŵ L(w)) ι
/// ```
///
/// with ι = [I_xx, I_xy, I_yy, I_xz, I_yz, I_zz] and L(x) ι = I_O x.
pub(crate) fn body_regressor<T: Real>(v: &Twist<T>, a: &Twist<T>) -> SMatrix<T, 6, 10> {
    let (u, w) = (linear(v), angular(v));
    let (a_u, a_w) = (linear(a), angular(a));
    let w_hat = so3_hat(&w);
    let linear_acceleration = a_u + w.cross(&u);
    let first = so3_hat(&a_w) + w_hat * w_hat;
    let moment = -so3_hat(&linear_acceleration);
    let rotational = inertia_map(&a_w) + w_hat * inertia_map(&w);
    let mut k = SMatrix::<T, 6, 10>::zeros();
    k.fixed_view_mut::<3, 1>(0, 0)
        .copy_from(&linear_acceleration);
    k.fixed_view_mut::<3, 3>(0, 1).copy_from(&first);
    k.fixed_view_mut::<3, 3>(3, 1).copy_from(&moment);
    k.fixed_view_mut::<3, 6>(3, 4).copy_from(&rotational);
    k
}

/// L(x), 3 × 6: I x = L(x) ι for the symmetric I of
/// ι = [I_xx, I_xy, I_yy, I_xz, I_yz, I_zz].
fn inertia_map<T: Real>(x: &Vector3<T>) -> SMatrix<T, 3, 6> {
    let o = T::zero();
    #[rustfmt::skip]
    let map = SMatrix::<T, 3, 6>::from_row_slice(&[
        x.x, x.y, o, x.z, o, o,
        o, x.x, x.y, o, x.z, o,
        o, o, o, x.x, x.y, x.z,
    ]);
    map
}

/// The ten columns of a body riding on joint j whose parameters are
/// written in the frame `frame` (P_j for the body's own, P_j M for one at
/// the tool), added into `y` (column-major, `rows` × …, its first column
/// `column`): row coordinate(i) gains multiplier_i (Ad_{frame⁻¹} S_i)ᵀ K
/// for joint j and each joint before it.
fn add_body_columns<T: Real, B: Bodies<T> + ?Sized>(
    bodies: &B,
    work: &[Work<T>],
    j: usize,
    frame: &Se3<T>,
    y: &mut [T],
    rows: usize,
    column: usize,
) {
    let v = frame.inverse_adjoint_apply(&work[j].velocity);
    let a = frame.inverse_adjoint_apply(&work[j].acceleration);
    let k = body_regressor(&v, &a);
    let mut carrier = Some(j);
    while let Some(i) = carrier {
        let (coordinate, multiplier, _) = bodies.coupling(i);
        let axis = frame.inverse_adjoint_apply(&work[i].axis) * multiplier;
        let row = k.tr_mul(&axis);
        for (c, value) in row.iter().enumerate() {
            y[(column + c) * rows + coordinate] += *value;
        }
        carrier = bodies.parent(i);
    }
}

/// Y (`rows` × 10 · count, column-major, zeroed here) into `y`, after
/// [`motion`].
pub(crate) fn joint_torque_regressor<T: Real, B: Bodies<T> + ?Sized>(
    bodies: &B,
    work: &[Work<T>],
    y: &mut [T],
    rows: usize,
) {
    y.iter_mut().for_each(|value| *value = T::zero());
    for j in 0..bodies.count() {
        add_body_columns(bodies, work, j, &work[j].prefix, y, rows, 10 * j);
    }
}

/// The ten columns (`rows` × 10, column-major, zeroed here) of a rigid
/// body fixed to the last joint's body whose parameters are written in
/// the frame `tool` at θ = 0 (the home pose M), after [`motion`].
pub(crate) fn payload_regressor<T: Real, B: Bodies<T> + ?Sized>(
    bodies: &B,
    work: &[Work<T>],
    tool: &Se3<T>,
    y: &mut [T],
    rows: usize,
) {
    y.iter_mut().for_each(|value| *value = T::zero());
    if let Some(last) = bodies.count().checked_sub(1) {
        let frame = work[last].prefix * *tool;
        add_body_columns(bodies, work, last, &frame, y, rows, 0);
    }
}

/// A regressor of the chain `joints` at (θ, θ̇, θ̈) = `state` and
/// `gravity`, in a fresh matrix of `shape`: each body's motion into `work`
/// ([`motion`]), then `fill` writes the columns (column-major).
fn regressor_at<T: Real, R: Dim, C: Dim>(
    joints: &[Joint<T>],
    work: &mut [Work<T>],
    shape: (R, C),
    state: [&[T]; 3],
    gravity: &Vector3<T>,
    fill: impl FnOnce(&[Work<T>], &mut [T]),
) -> OMatrix<T, R, C>
where
    DefaultAllocator: Allocator<R, C>,
{
    let [theta, theta_dot, theta_ddot] = state;
    motion(
        joints,
        work,
        theta,
        Some(theta_dot),
        Some(theta_ddot),
        gravity,
    );
    let mut y = OMatrix::<T, R, C>::zeros_generic(shape.0, shape.1);
    fill(work, y.as_mut_slice());
    y
}

/// The armature's columns: τ gains diag(θ̈) a for the joints' armatures
/// a (N × N, diagonal). Y π + diag(θ̈) a is the whole of
/// [`inverse_dynamics`](crate::Dynamics::inverse_dynamics).
///
/// # Example
///
/// ```
/// use screwgen::armature_regressor;
///
/// let d = armature_regressor(&[1.0_f64, -2.0]);
/// assert_eq!((d[(0, 0)], d[(1, 1)], d[(0, 1)]), (1.0, -2.0, 0.0));
/// ```
pub fn armature_regressor<T: Real, const N: usize>(theta_ddot: &[T; N]) -> SMatrix<T, N, N> {
    SMatrix::from_diagonal(&SVector::from(*theta_ddot))
}

/// The check that P = 10 N, at compile time (where the impl is used).
struct TenPerBody<const N: usize, const P: usize>;

impl<const N: usize, const P: usize> TenPerBody<N, P> {
    const HOLDS: () = assert!(P == 10 * N, "Regressor<N, P> needs P = 10 N");
}

/// Y from the base-frame recursive Newton–Euler (no heap: the work array
/// and Y are on the stack). `P` must be `10 * N`: Rust cannot write
/// `10 * N` in a const-generic position, so it is asserted at compile
/// time (a `Regressor<2, 10>` use does not compile).
///
/// # Example
///
/// ```
/// use screwgen::{Joint, PoeChain, Regressor, Se3};
/// use screwgen::nalgebra::{SMatrix, Vector3};
///
/// // A slide along z: τ = m (θ̈ + 9.81), the mass's column only.
/// let lift = PoeChain::new([Joint::prismatic(Vector3::z())], Se3::identity())?;
/// let y: SMatrix<f64, 1, 10> =
///     lift.joint_torque_regressor(&[0.1], &[0.0], &[1.0], &Vector3::new(0.0, 0.0, -9.81));
/// assert!((y[(0, 0)] - 10.81).abs() < 1e-14);
/// assert!(y.columns(1, 9).iter().all(|v| v.abs() < 1e-15));
/// # Ok::<(), screwgen::ChainError>(())
/// ```
///
/// ```compile_fail
/// use screwgen::{Joint, PoeChain, Regressor, Se3};
/// use screwgen::nalgebra::{SVector, Vector3};
///
/// let lift = PoeChain::new([Joint::<f64>::prismatic(Vector3::z())], Se3::identity()).unwrap();
/// let pi: SVector<f64, 9> = lift.inertial_parameters();
/// ```
impl<T: Real, const N: usize, const P: usize> Regressor<N, P> for PoeChain<T, N> {
    fn joint_torque_regressor(
        &self,
        theta: &[T; N],
        theta_dot: &[T; N],
        theta_ddot: &[T; N],
        gravity: &Vector3<T>,
    ) -> SMatrix<T, N, P> {
        let () = TenPerBody::<N, P>::HOLDS;
        let (joints, work) = (&self.joints()[..], &mut [Work::new(); N]);
        let state = [&theta[..], &theta_dot[..], &theta_ddot[..]];
        regressor_at(joints, work, (Const, Const), state, gravity, |work, y| {
            joint_torque_regressor(joints, work, y, N)
        })
    }

    fn inertial_parameters(&self) -> SVector<T, P> {
        let () = TenPerBody::<N, P>::HOLDS;
        let mut pi = SVector::<T, P>::zeros();
        for (j, joint) in self.joints().iter().enumerate() {
            pi.fixed_rows_mut::<10>(10 * j)
                .copy_from_slice(&joint.inertial.to_parameters());
        }
        pi
    }
}

impl<T: Real, const N: usize> PoeChain<T, N> {
    /// The ten columns of a payload, a rigid body fixed to the tool: its
    /// parameters π = [m, m c, I_O] written in the TOOL frame (c its centre
    /// of mass in tool coordinates, I_O its inertia about the tool origin,
    /// tool axes), so that the payload adds Y_p π to τ (N × 10). Fit π from
    /// τ − (the arm's own τ) to identify a payload without touching the
    /// arm's parameters. (The same body in base-frame parameters at θ = 0
    /// is `payload.transformed(home_pose)`, added to the last body's π.)
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Dynamics, Inertial, Joint, PoeChain, Se3};
    /// use screwgen::nalgebra::{Matrix3, SVector, Vector3};
    ///
    /// let tool = Se3::from_parts(Matrix3::identity(), Vector3::new(1.0, 0.0, 0.0));
    /// let arm = PoeChain::new([Joint::revolute(Vector3::z(), Vector3::zeros())], tool)?;
    /// // 0.5 kg, 0.1 m beyond the tool along its x.
    /// let payload = Inertial::new(0.5_f64, Vector3::new(0.1, 0.0, 0.0), Matrix3::zeros());
    /// let g = Vector3::new(0.0, -9.81, 0.0);
    /// let y = arm.payload_regressor(&[0.2], &[0.3], &[0.4], &g);
    /// let tau = y * SVector::from(payload.to_parameters());
    /// let carrying = PoeChain::new([arm.joints()[0].with_inertial(payload.transformed(&tool))], tool)?;
    /// let expected = carrying.inverse_dynamics(&[0.2], &[0.3], &[0.4], &g);
    /// assert!((tau[0] - expected[0]).abs() < 1e-12);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn payload_regressor(
        &self,
        theta: &[T; N],
        theta_dot: &[T; N],
        theta_ddot: &[T; N],
        gravity: &Vector3<T>,
    ) -> SMatrix<T, N, 10> {
        let (joints, work) = (&self.joints()[..], &mut [Work::new(); N]);
        let state = [&theta[..], &theta_dot[..], &theta_ddot[..]];
        regressor_at(joints, work, (Const, Const), state, gravity, |work, y| {
            payload_regressor(joints, work, self.home_pose(), y, N)
        })
    }
}

#[cfg(feature = "std")]
mod dynamic {
    use nalgebra::{DMatrix, DVector, Dyn, Vector3};

    use super::{joint_torque_regressor, payload_regressor, regressor_at};
    use crate::chain::error::ThetaLengthError;
    use crate::chain::serial::dyn_chain::DynChain;
    use crate::dynamics::bodies::Work;
    use crate::scalar::real::Real;

    /// The inertial-parameter regressor of a chain known at run time, as
    /// [`Regressor`](crate::Regressor) computes it for a
    /// [`PoeChain`](crate::PoeChain): `&[T]` in (each `dof()` long),
    /// `DMatrix` / `DVector` out. Each panics on a slice of the wrong
    /// length; the `try_` form returns the [`ThetaLengthError`].
    impl<T: Real> DynChain<T> {
        /// Y(θ, θ̇, θ̈, g), n × 10 n: τ = Y π + diag(θ̈) a (π per body in θ
        /// order, base frame at θ = 0; see [`Regressor`](crate::Regressor)).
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
        /// let body = Inertial::new(3.0_f64, Vector3::new(0.2, 0.1, 0.0), Matrix3::identity() * 0.02);
        /// let arm = DynChain::new(vec![
        ///     Joint::revolute(Vector3::z(), Vector3::zeros()).with_inertial(body),
        ///     Joint::revolute(Vector3::y(), Vector3::new(0.3, 0.0, 0.0)).with_inertial(body),
        /// ], Se3::identity())?;
        /// let (q, qd, qdd, g) = ([0.1, 0.2], [0.3, -0.4], [0.5, 0.6], Vector3::new(0.0, 0.0, -9.81));
        /// let y = arm.joint_torque_regressor(&q, &qd, &qdd, &g);
        /// assert_eq!(y.shape(), (2, 20));
        /// let tau = arm.inverse_dynamics(&q, &qd, &qdd, &g);
        /// assert!((y * arm.inertial_parameters() - tau).norm() < 1e-12);
        /// # Ok::<(), screwgen::ChainError>(())
        /// ```
        #[track_caller]
        pub fn joint_torque_regressor(
            &self,
            theta: &[T],
            theta_dot: &[T],
            theta_ddot: &[T],
            gravity: &Vector3<T>,
        ) -> DMatrix<T> {
            self.regressor_of(
                [theta, theta_dot, theta_ddot],
                gravity,
                10 * self.dof(),
                |work, y| joint_torque_regressor(self.joints(), work, y, self.dof()),
            )
        }

        /// [`DynChain::joint_torque_regressor`], or the error of the first
        /// slice that is not `dof()` long.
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
        ///     arm.try_joint_torque_regressor(&[0.0], &[0.0], &[], &g),
        ///     Err(ThetaLengthError { expected: 1, found: 0 })
        /// );
        /// # Ok::<(), screwgen::ChainError>(())
        /// ```
        pub fn try_joint_torque_regressor(
            &self,
            theta: &[T],
            theta_dot: &[T],
            theta_ddot: &[T],
            gravity: &Vector3<T>,
        ) -> Result<DMatrix<T>, ThetaLengthError> {
            ThetaLengthError::check_each(&[theta, theta_dot, theta_ddot], self.dof())?;
            Ok(self.joint_torque_regressor(theta, theta_dot, theta_ddot, gravity))
        }

        /// π of the chain's own inertials (10 n), in the order of Y's
        /// columns: [m, m c, I_O] per body
        /// ([`Inertial::to_parameters`](crate::Inertial::to_parameters)).
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynChain, Inertial, Joint, Se3};
        /// use screwgen::nalgebra::{Matrix3, Vector3};
        ///
        /// let body = Inertial::new(3.0_f64, Vector3::zeros(), Matrix3::zeros());
        /// let arm = DynChain::new(vec![Joint::prismatic(Vector3::x()).with_inertial(body)], Se3::identity())?;
        /// assert_eq!(arm.inertial_parameters()[0], 3.0);
        /// # Ok::<(), screwgen::ChainError>(())
        /// ```
        pub fn inertial_parameters(&self) -> DVector<T> {
            let mut pi = DVector::zeros(10 * self.dof());
            for (j, joint) in self.joints().iter().enumerate() {
                pi.rows_mut(10 * j, 10)
                    .copy_from_slice(&joint.inertial.to_parameters());
            }
            pi
        }

        /// The ten columns (n × 10) of a payload fixed to the tool, its
        /// parameters [m, m c, I_O] in the TOOL frame (see
        /// [`PoeChain::payload_regressor`](crate::PoeChain::payload_regressor)).
        ///
        /// # Panics
        ///
        /// If a slice is not [`DynChain::dof`] long.
        ///
        /// # Example
        ///
        /// ```
        /// use screwgen::{DynChain, Joint, Se3};
        /// use screwgen::nalgebra::Vector3;
        ///
        /// // A payload of mass m on a vertical slide weighs m g: column 0.
        /// let lift = DynChain::new(vec![Joint::<f64>::prismatic(Vector3::z())], Se3::identity())?;
        /// let y = lift.payload_regressor(&[0.0], &[0.0], &[0.0], &Vector3::new(0.0, 0.0, -9.81));
        /// assert!((y[(0, 0)] - 9.81).abs() < 1e-15);
        /// # Ok::<(), screwgen::ChainError>(())
        /// ```
        #[track_caller]
        pub fn payload_regressor(
            &self,
            theta: &[T],
            theta_dot: &[T],
            theta_ddot: &[T],
            gravity: &Vector3<T>,
        ) -> DMatrix<T> {
            self.regressor_of([theta, theta_dot, theta_ddot], gravity, 10, |work, y| {
                payload_regressor(self.joints(), work, self.home_pose(), y, self.dof())
            })
        }

        /// A regressor of `columns` columns (dof() rows) at `state`, after
        /// checking that each slice is `dof()` long: `fill` writes it from
        /// the bodies' motion.
        #[track_caller]
        fn regressor_of(
            &self,
            state: [&[T]; 3],
            gravity: &Vector3<T>,
            columns: usize,
            fill: impl FnOnce(&[Work<T>], &mut [T]),
        ) -> DMatrix<T> {
            ThetaLengthError::assert_each(&state, self.dof());
            let shape = (Dyn(self.dof()), Dyn(columns));
            regressor_at(self.joints(), &mut self.work(), shape, state, gravity, fill)
        }
    }
}
