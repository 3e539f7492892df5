//! One step strategy per [`IkMethod`](super::IkMethod): the error it drives
//! to zero, that error's Jacobian, the step Δθ, and whether to take it.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OMatrix, OVector, U6};

use super::joint_space::JointSpace;
use crate::analysis::svd::JacobianSvdOf;
use crate::chain::serial::point_jacobian::hybrid_in_place;
use crate::geometry::se3::Se3;
use crate::geometry::so3::so3_log;
use crate::geometry::twist::Twist;
use crate::scalar::real::{constant, Real};

/// Above this LM multiplier no step lowers the error: the attempt is stuck.
const MAX_MULTIPLIER: f64 = 1e12;
/// The LM damping never falls below this times the cost scale (m², rad²),
/// which keeps the normal equations positive definite at a singularity.
const DAMPING_FLOOR: f64 = 1e-12;

/// What to do with a candidate iterate.
pub(super) enum Verdict {
    /// Move to it.
    Take,
    /// Stay, and try another step from here.
    Refuse,
    /// Stay: no step from here can lower the error.
    Stuck,
}

/// An iteration of inverse kinematics, for D joints. A fresh copy runs each
/// attempt.
pub(super) trait Method<T: Real, D: Dim>: Copy
where
    DefaultAllocator: Allocator<D> + Allocator<U6, D> + Allocator<D, U6> + Allocator<D, D>,
{
    /// The error e the method drives to zero (6 entries, rows [v; ω]).
    fn residual(&self, target: &Se3<T>, pose: &Se3<T>) -> Twist<T>;

    /// The Jacobian of e with respect to θ, up to sign (∂e/∂θ = −J).
    fn jacobian<K>(&self, chain: &K, theta: &OVector<T, D>, pose: &Se3<T>) -> OMatrix<T, U6, D>
    where
        K: JointSpace<T, D> + ?Sized;

    /// The step Δθ from the Jacobian (the held joints' columns zeroed), the
    /// error and its cost ½‖e‖²; `None` when the system cannot be solved.
    fn step(
        &self,
        jacobian: &OMatrix<T, U6, D>,
        error: &Twist<T>,
        cost: T,
    ) -> Option<OVector<T, D>>;

    /// Whether to move from an iterate of cost `cost` to a candidate of cost
    /// `candidate`.
    fn judge(&mut self, cost: T, candidate: T) -> Verdict;
}

/// Levenberg–Marquardt on [p_d − p; log(R_d Rᵀ)^∨] with the hybrid
/// Jacobian: (Jᵀ J + λ I) Δθ = Jᵀ e, λ = μ (½‖e‖² + 10⁻¹²); a step that
/// does not lower the error is refused and μ grows tenfold.
#[derive(Clone, Copy)]
pub(super) struct LevenbergMarquardt<T> {
    multiplier: T,
}

impl<T: Real> LevenbergMarquardt<T> {
    pub(super) fn new() -> Self {
        LevenbergMarquardt {
            multiplier: T::one(),
        }
    }
}

impl<T: Real, D: Dim> Method<T, D> for LevenbergMarquardt<T>
where
    DefaultAllocator: Allocator<D> + Allocator<U6, D> + Allocator<D, U6> + Allocator<D, D>,
{
    fn residual(&self, target: &Se3<T>, pose: &Se3<T>) -> Twist<T> {
        let position = target.translation - pose.translation;
        let rotation = so3_log(&(target.rotation * pose.rotation.transpose()));
        Twist::new(
            position.x, position.y, position.z, rotation.x, rotation.y, rotation.z,
        )
    }

    fn jacobian<K>(&self, chain: &K, theta: &OVector<T, D>, pose: &Se3<T>) -> OMatrix<T, U6, D>
    where
        K: JointSpace<T, D> + ?Sized,
    {
        let mut jacobian = chain.spatial(theta);
        hybrid_in_place(&mut jacobian, &pose.translation);
        jacobian
    }

    fn step(
        &self,
        jacobian: &OMatrix<T, U6, D>,
        error: &Twist<T>,
        cost: T,
    ) -> Option<OVector<T, D>> {
        let lambda = self.multiplier * (cost + constant(DAMPING_FLOOR));
        let mut normal = jacobian.tr_mul(jacobian);
        for i in 0..jacobian.ncols() {
            normal[(i, i)] += lambda;
        }
        normal
            .cholesky()
            .map(|factor| factor.solve(&jacobian.tr_mul(error)))
    }

    fn judge(&mut self, cost: T, candidate: T) -> Verdict {
        let ten = constant::<T>(10.0);
        if candidate < cost {
            self.multiplier = (self.multiplier / ten).max(constant(1e-3));
            Verdict::Take
        } else {
            self.multiplier *= ten;
            if self.multiplier > constant(MAX_MULTIPLIER) {
                Verdict::Stuck
            } else {
                Verdict::Refuse
            }
        }
    }
}

/// Modern Robotics' `IKinBody`: V_b = log(g_e⁻¹ g_d)^∨ and
/// θ ← θ + J^b⁺ V_b, every step taken.
#[derive(Clone, Copy)]
pub(super) struct NewtonRaphsonBody;

impl<T: Real, D: Dim> Method<T, D> for NewtonRaphsonBody
where
    DefaultAllocator: Allocator<D> + Allocator<U6, D> + Allocator<D, U6> + Allocator<D, D>,
{
    fn residual(&self, target: &Se3<T>, pose: &Se3<T>) -> Twist<T> {
        (pose.inverse() * target).log()
    }

    fn jacobian<K>(&self, chain: &K, theta: &OVector<T, D>, _: &Se3<T>) -> OMatrix<T, U6, D>
    where
        K: JointSpace<T, D> + ?Sized,
    {
        chain.body(theta)
    }

    fn step(&self, jacobian: &OMatrix<T, U6, D>, error: &Twist<T>, _: T) -> Option<OVector<T, D>> {
        newton_step(jacobian, error)
    }

    fn judge(&mut self, _: T, _: T) -> Verdict {
        Verdict::Take
    }
}

/// Modern Robotics' `IKinSpace`: V_s = Ad_{g_e} V_b and θ ← θ + J^s⁺ V_s,
/// every step taken.
#[derive(Clone, Copy)]
pub(super) struct NewtonRaphsonSpace;

impl<T: Real, D: Dim> Method<T, D> for NewtonRaphsonSpace
where
    DefaultAllocator: Allocator<D> + Allocator<U6, D> + Allocator<D, U6> + Allocator<D, D>,
{
    fn residual(&self, target: &Se3<T>, pose: &Se3<T>) -> Twist<T> {
        pose.adjoint_apply(&(pose.inverse() * target).log())
    }

    fn jacobian<K>(&self, chain: &K, theta: &OVector<T, D>, _: &Se3<T>) -> OMatrix<T, U6, D>
    where
        K: JointSpace<T, D> + ?Sized,
    {
        chain.spatial(theta)
    }

    fn step(&self, jacobian: &OMatrix<T, U6, D>, error: &Twist<T>, _: T) -> Option<OVector<T, D>> {
        newton_step(jacobian, error)
    }

    fn judge(&mut self, _: T, _: T) -> Verdict {
        // Pure Newton: every step is taken (as Modern Robotics does).
        Verdict::Take
    }
}

/// J⁺ e, the pseudo-inverse truncated at the numerical rank tolerance.
fn newton_step<T: Real, D: Dim>(
    jacobian: &OMatrix<T, U6, D>,
    error: &Twist<T>,
) -> Option<OVector<T, D>>
where
    DefaultAllocator: Allocator<D> + Allocator<U6, D> + Allocator<D, U6>,
{
    JacobianSvdOf::<T, U6, D>::new(jacobian)
        .ok()
        .map(|svd| svd.solve_truncated(error, svd.default_tolerance()))
}
