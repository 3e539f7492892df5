//! One step strategy per [`IkMethod`](super::IkMethod): the error it drives
//! to zero, that error's Jacobian, the step Δθ, and whether to take it.

use nalgebra::{SMatrix, SVector};

use crate::analysis::svd::JacobianSvd;
use crate::chain::chain_trait::Chain;
use crate::chain::point_jacobian::hybrid_jacobian_from_spatial;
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

/// An iteration of inverse kinematics. A fresh copy runs each attempt.
pub(super) trait Method<T: Real, const N: usize>: Copy {
    /// The error e the method drives to zero (6 entries, rows [v; ω]).
    fn residual(&self, target: &Se3<T>, pose: &Se3<T>) -> Twist<T>;

    /// The Jacobian of e with respect to θ, up to sign (∂e/∂θ = −J).
    fn jacobian<C>(&self, chain: &C, theta: &[T; N], pose: &Se3<T>) -> SMatrix<T, 6, N>
    where
        C: Chain<N, Scalar = T> + ?Sized;

    /// The step Δθ from the Jacobian (the held joints' columns zeroed), the
    /// error and its cost ½‖e‖²; `None` when the system cannot be solved.
    fn step(&self, jacobian: &SMatrix<T, 6, N>, error: &Twist<T>, cost: T)
        -> Option<SVector<T, N>>;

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

impl<T: Real, const N: usize> Method<T, N> for LevenbergMarquardt<T> {
    fn residual(&self, target: &Se3<T>, pose: &Se3<T>) -> Twist<T> {
        let position = target.translation - pose.translation;
        let rotation = so3_log(&(target.rotation * pose.rotation.transpose()));
        Twist::new(
            position.x, position.y, position.z, rotation.x, rotation.y, rotation.z,
        )
    }

    fn jacobian<C>(&self, chain: &C, theta: &[T; N], pose: &Se3<T>) -> SMatrix<T, 6, N>
    where
        C: Chain<N, Scalar = T> + ?Sized,
    {
        hybrid_jacobian_from_spatial(&chain.spatial_jacobian(theta), &pose.translation)
    }

    fn step(
        &self,
        jacobian: &SMatrix<T, 6, N>,
        error: &Twist<T>,
        cost: T,
    ) -> Option<SVector<T, N>> {
        let lambda = self.multiplier * (cost + constant(DAMPING_FLOOR));
        let mut normal = jacobian.tr_mul(jacobian);
        for i in 0..N {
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

impl<T: Real, const N: usize> Method<T, N> for NewtonRaphsonBody {
    fn residual(&self, target: &Se3<T>, pose: &Se3<T>) -> Twist<T> {
        (pose.inverse() * target).log()
    }

    fn jacobian<C>(&self, chain: &C, theta: &[T; N], _: &Se3<T>) -> SMatrix<T, 6, N>
    where
        C: Chain<N, Scalar = T> + ?Sized,
    {
        chain.body_jacobian(theta)
    }

    fn step(&self, jacobian: &SMatrix<T, 6, N>, error: &Twist<T>, _: T) -> Option<SVector<T, N>> {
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

impl<T: Real, const N: usize> Method<T, N> for NewtonRaphsonSpace {
    fn residual(&self, target: &Se3<T>, pose: &Se3<T>) -> Twist<T> {
        pose.adjoint_apply(&(pose.inverse() * target).log())
    }

    fn jacobian<C>(&self, chain: &C, theta: &[T; N], _: &Se3<T>) -> SMatrix<T, 6, N>
    where
        C: Chain<N, Scalar = T> + ?Sized,
    {
        chain.spatial_jacobian(theta)
    }

    fn step(&self, jacobian: &SMatrix<T, 6, N>, error: &Twist<T>, _: T) -> Option<SVector<T, N>> {
        newton_step(jacobian, error)
    }

    fn judge(&mut self, _: T, _: T) -> Verdict {
        // Pure Newton: every step is taken (as Modern Robotics does).
        Verdict::Take
    }
}

/// J⁺ e, the pseudo-inverse truncated at the numerical rank tolerance.
fn newton_step<T: Real, const N: usize>(
    jacobian: &SMatrix<T, 6, N>,
    error: &Twist<T>,
) -> Option<SVector<T, N>> {
    JacobianSvd::new(jacobian)
        .ok()
        .map(|svd| svd.solve_truncated(error, svd.default_tolerance()))
}
