//! The attempts and restarts of [`solve_ik`](super::solve_ik), for any step
//! strategy: the projected step inside the joint limits, the active set of
//! held joints, the progress test, and why an attempt that stops is stuck.

use core::cmp::Ordering;

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OMatrix, OVector, Vector3, U1, U6};

use super::joint_space::JointSpace;
use super::step::{Method, Verdict};
use super::{IkOptions, IkSolutionOf, IkStatus};
use crate::analysis::svd::JacobianSvdOf;
use crate::geometry::se3::Se3;
use crate::geometry::so3::so3_log;
use crate::geometry::twist::Twist;
use crate::scalar::real::{constant, epsilon, to_f64, Real};

/// Stationary: the error is orthogonal to the range of the Jacobian to
/// this cosine, ‖Jᵀ e‖ ≤ it · ‖J‖ ‖e‖.
const STATIONARY: f64 = 1e-12;
/// A singular value at most this times the largest is weak: a stuck attempt
/// whose error lies mostly along weak directions is called singular.
const WEAK: f64 = 0.05;

/// One problem: the chain (of D joints), the target, the limits and the
/// options.
pub(super) struct Problem<'a, K: ?Sized, T: Real, D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    pub(super) chain: &'a K,
    pub(super) target: Se3<T>,
    pub(super) lower: OVector<T, D>,
    pub(super) upper: OVector<T, D>,
    pub(super) options: &'a IkOptions<T>,
}

/// Where one attempt ended.
struct Attempt<T: Real, D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    theta: OVector<T, D>,
    status: IkStatus,
    position_error: T,
    orientation_error: T,
}

impl<T: Real, D: Dim> Attempt<T, D>
where
    DefaultAllocator: Allocator<D>,
{
    fn cost(&self) -> T {
        self.position_error * self.position_error + self.orientation_error * self.orientation_error
    }
}

/// A configuration with its pose, the method's error there and the cost ½‖e‖².
struct Iterate<T: Real, D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    theta: OVector<T, D>,
    pose: Se3<T>,
    error: Twist<T>,
    cost: T,
}

/// The Jacobian at an iterate with the held joints' columns zeroed, and
/// which joints are held.
struct Linearization<T: Real, D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<U6, D>,
{
    jacobian: OMatrix<T, U6, D>,
    held: OVector<bool, D>,
}

impl<K, T: Real, D: Dim> Problem<'_, K, T, D>
where
    K: JointSpace<T, D> + ?Sized,
    DefaultAllocator: Allocator<D> + Allocator<U6, D> + Allocator<D, U6> + Allocator<D, D>,
{
    /// The first attempt from `initial_guess`, then random restarts until one
    /// converges or the restarts or iterations run out; the best attempt.
    pub(super) fn solve<M: Method<T, D>>(
        &self,
        method: M,
        initial_guess: &OVector<T, D>,
    ) -> IkSolutionOf<T, OVector<T, D>> {
        let mut rng = SplitMix64(self.options.random_seed);
        let mut iterations = 0;
        let mut restarts = 0;
        let mut best = self.attempt(method, self.project(initial_guess), &mut iterations);
        while !best.status.is_converged()
            && restarts < self.options.max_restarts
            && iterations < self.options.max_iterations
        {
            restarts += 1;
            let start = self.random_configuration(initial_guess, &mut rng);
            let attempt = self.attempt(method, start, &mut iterations);
            if attempt.status.is_converged() || attempt.cost() < best.cost() {
                best = attempt;
            }
        }
        IkSolutionOf {
            theta: best.theta,
            status: best.status,
            position_error: best.position_error,
            orientation_error: best.orientation_error,
            iterations,
            restarts,
        }
    }

    /// One attempt from `theta`, counting into `iterations`.
    fn attempt<M: Method<T, D>>(
        &self,
        mut method: M,
        theta: OVector<T, D>,
        iterations: &mut usize,
    ) -> Attempt<T, D> {
        let mut current = self.iterate(&method, theta);
        // Valid until θ moves.
        let mut cached: Option<Linearization<T, D>> = None;
        // Iterations since ½‖e‖² was last halved, and its value then.
        let mut taken = 0;
        let mut reference = current.cost;
        loop {
            if self.converged(&current.pose) {
                return self.finish(current.theta, IkStatus::Converged);
            }
            if *iterations >= self.options.max_iterations {
                return self.finish(current.theta, IkStatus::IterationLimit);
            }
            // One pass is one iteration, whether it steps or ends the
            // attempt: at most one Jacobian, one solve and one forward
            // kinematics. So every attempt that does any work counts, and
            // `max_iterations` bounds the Jacobians over all attempts (even
            // with `patience == 0`, where every attempt stops at its first
            // pass).
            *iterations += 1;
            let linear = &*cached.get_or_insert_with(|| self.linearize(&method, &current));
            if is_stationary(&linear.jacobian, &current.error) {
                return self.stuck(current.theta, linear, &current.error);
            }
            if taken >= self.options.patience {
                return self.stuck(current.theta, linear, &current.error);
            }
            taken += 1;
            let Some(step) = method.step(&linear.jacobian, &current.error, current.cost) else {
                return self.stuck(current.theta, linear, &current.error);
            };
            let Some(theta) = self.projected_move(&current.theta, &step) else {
                return self.stuck(current.theta, linear, &current.error);
            };
            let candidate = self.iterate(&method, theta);
            match method.judge(current.cost, candidate.cost) {
                Verdict::Take => {
                    current = candidate;
                    cached = None;
                }
                Verdict::Refuse => {}
                Verdict::Stuck => return self.stuck(current.theta, linear, &current.error),
            }
            if current.cost <= reference * constant(0.5) {
                reference = current.cost;
                taken = 0;
            }
        }
    }

    fn iterate<M: Method<T, D>>(&self, method: &M, theta: OVector<T, D>) -> Iterate<T, D> {
        let pose = self.chain.pose(&theta);
        let error = method.residual(&self.target, &pose);
        let cost = error.norm_squared() * constant(0.5);
        Iterate {
            theta,
            pose,
            error,
            cost,
        }
    }

    /// The method's Jacobian at `at`, with the joints held at their limits
    /// taken out.
    fn linearize<M: Method<T, D>>(&self, method: &M, at: &Iterate<T, D>) -> Linearization<T, D> {
        let mut jacobian = method.jacobian(self.chain, &at.theta, &at.pose);
        let held = self.held_joints(&at.theta, &jacobian.tr_mul(&at.error));
        for (index, &is_held) in held.iter().enumerate() {
            if is_held {
                jacobian.column_mut(index).fill(T::zero());
            }
        }
        Linearization { jacobian, held }
    }

    /// θ + Δθ projected onto the limits; `None` if no joint moves (beyond
    /// rounding) or a value is not finite.
    fn projected_move(&self, theta: &OVector<T, D>, step: &OVector<T, D>) -> Option<OVector<T, D>> {
        let one = T::one();
        let mut moved = false;
        let candidate = OVector::from_fn_generic(self.chain.dimension(), U1, |i, _| {
            let next = clamp(theta[i] + step[i], self.lower[i], self.upper[i]);
            if (next - theta[i]).abs()
                > constant::<T>(4.0) * epsilon::<T>() * (one + theta[i].abs())
            {
                moved = true;
            }
            next
        });
        (moved && candidate.iter().all(|value| value.is_finite())).then_some(candidate)
    }

    /// The joints at a limit that a descent step would push outward: the
    /// gradient direction Jᵀ e of the error's decrease points out of the
    /// box there. They are held fixed for this step (the active set).
    fn held_joints(&self, theta: &OVector<T, D>, descent: &OVector<T, D>) -> OVector<bool, D> {
        let zero = T::zero();
        OVector::from_fn_generic(self.chain.dimension(), U1, |i, _| {
            (theta[i] <= self.lower[i] && descent[i] < zero)
                || (theta[i] >= self.upper[i] && descent[i] > zero)
        })
    }

    fn converged(&self, pose: &Se3<T>) -> bool {
        let (position, orientation) = self.errors(pose);
        position <= self.options.position_tolerance
            && orientation <= self.options.orientation_tolerance
    }

    /// (‖p_d − p‖, angle of Rᵀ R_d).
    fn errors(&self, pose: &Se3<T>) -> (T, T) {
        let position = (self.target.translation - pose.translation).norm();
        let rotation: Vector3<T> = so3_log(&(pose.rotation.transpose() * self.target.rotation));
        (position, rotation.norm())
    }

    /// An attempt that can make no more progress: why.
    fn stuck(
        &self,
        theta: OVector<T, D>,
        linear: &Linearization<T, D>,
        error: &Twist<T>,
    ) -> Attempt<T, D> {
        let status = match linear.held.iter().position(|&is_held| is_held) {
            Some(joint) => IkStatus::JointLimit { joint },
            None => classify_stationary(&linear.jacobian, error),
        };
        self.finish(theta, status)
    }

    fn finish(&self, theta: OVector<T, D>, status: IkStatus) -> Attempt<T, D> {
        let (position_error, orientation_error) = self.errors(&self.chain.pose(&theta));
        Attempt {
            theta,
            status,
            position_error,
            orientation_error,
        }
    }

    fn project(&self, theta: &OVector<T, D>) -> OVector<T, D> {
        OVector::from_fn_generic(self.chain.dimension(), U1, |i, _| {
            clamp(theta[i], self.lower[i], self.upper[i])
        })
    }

    /// Uniform within the limits; within ±π of the initial guess for a
    /// joint without.
    fn random_configuration(
        &self,
        initial_guess: &OVector<T, D>,
        rng: &mut SplitMix64,
    ) -> OVector<T, D> {
        OVector::from_fn_generic(self.chain.dimension(), U1, |i, _| {
            let u = constant::<T>(rng.next_unit());
            let (low, high) = (self.lower[i], self.upper[i]);
            if low.is_finite() && high.is_finite() {
                clamp(low + (high - low) * u, low, high)
            } else {
                let pi = T::pi();
                clamp(initial_guess[i] + pi * (u + u - T::one()), low, high)
            }
        })
    }
}

/// Whether the error is out of reach of the free joints: ‖Jᵀ e‖ / (‖J‖ ‖e‖),
/// zero at a stationary point of ‖e‖, is at most [`STATIONARY`] (or NaN).
fn is_stationary<T: Real, D: Dim>(jacobian: &OMatrix<T, U6, D>, error: &Twist<T>) -> bool
where
    DefaultAllocator: Allocator<D> + Allocator<U6, D>,
{
    let reach = jacobian.tr_mul(error).norm() / (jacobian.norm() * error.norm());
    !matches!(
        reach.partial_cmp(&constant(STATIONARY)),
        Some(Ordering::Greater)
    )
}

/// Why an attempt with no joint held stopped: where the remaining error
/// lies, along the directions of the singular values that are weak (at most
/// WEAK · σ_1), the regular ones, or the ones no N joints span at all
/// (i ≥ N).
fn classify_stationary<T: Real, D: Dim>(jacobian: &OMatrix<T, U6, D>, error: &Twist<T>) -> IkStatus
where
    DefaultAllocator: Allocator<D> + Allocator<U6, D> + Allocator<D, U6>,
{
    let joints = jacobian.ncols();
    let Ok(svd) = JacobianSvdOf::<T, U6, D>::new(jacobian) else {
        return IkStatus::Singular {
            smallest_singular_value: f64::NAN,
        };
    };
    let weak = svd.largest_singular_value() * constant(WEAK);
    let (mut along_weak, mut along_regular, mut structural) = (T::zero(), T::zero(), T::zero());
    for i in 0..6 {
        let part = svd.left_singular_vectors().column(i).dot(error).powi(2);
        if i >= joints {
            structural += part;
        } else if svd.singular_values()[i] <= weak {
            along_weak += part;
        } else {
            along_regular += part;
        }
    }
    if along_weak > along_regular && along_weak > structural {
        IkStatus::Singular {
            smallest_singular_value: to_f64(svd.smallest_singular_value()),
        }
    } else {
        IkStatus::LocalMinimum
    }
}

/// `value` within [low, high] (for ordered limits; no panic on others).
fn clamp<T: Real>(value: T, low: T, high: T) -> T {
    if value < low {
        low
    } else if value > high {
        high
    } else {
        value
    }
}

/// Vigna's SplitMix64: a small, fast, seedable generator, enough for
/// restart points.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn next_unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}
