//! Inverse dynamics by the recursive Newton–Euler algorithm, in
//! product-of-exponentials form with every quantity in the base frame
//! (Lynch and Park, Modern Robotics, ch. 8.3, written with spatial twists).
//!
//! Outward, joint by joint (parents first), with P_j, S_j and G_j(θ) from
//! [`place`]:
//!
//! ```text
//! V_j = V_p + S_j θ̇_j                          (V_base = 0)
//! A_j = A_p + [V_j, S_j] θ̇_j + S_j θ̈_j         (A_base = [−g; 0])
//! F_j = G_j A_j − ad_{V_j}ᵀ G_j V_j             (the body's rate of momentum)
//! ```
//!
//! then inward (children first) F_p += F_j, and τ_j = S_jᵀ F_j + a_j θ̈_j
//! (a_j the armature). Gravity enters as the base accelerating at −g. A
//! mimic joint j (θ_j = m θ_k + b) moves with θ̇_j = m θ̇_k, θ̈_j = m θ̈_k,
//! and its torque counts m times on its master's: τ_k += m τ_j.

use crate::dynamics::bodies::{base_acceleration, place, Bodies, Work};
use crate::geometry::bracket::{se3_ad, se3_bracket};
use crate::scalar::real::Real;
use nalgebra::Vector3;

/// τ = M(θ) θ̈ + C(θ, θ̇) θ̇ + g(θ) into `tau` (zeroed here), with
/// θ̇ = 0 or θ̈ = 0 where `theta_dot` or `theta_ddot` is `None`; `work`
/// and the slices as long as the bodies and θ.
pub(crate) fn inverse_dynamics<T: Real, B: Bodies<T> + ?Sized>(
    bodies: &B,
    work: &mut [Work<T>],
    theta: &[T],
    theta_dot: Option<&[T]>,
    theta_ddot: Option<&[T]>,
    gravity: &Vector3<T>,
    tau: &mut [T],
) {
    place(bodies, theta, work);
    let base = base_acceleration(gravity);
    let rate = |values: Option<&[T]>, j: usize| {
        let (coordinate, multiplier, _) = bodies.coupling(j);
        values.map_or(T::zero(), |values| multiplier * values[coordinate])
    };
    for j in 0..bodies.count() {
        let (velocity, acceleration) = match bodies.parent(j) {
            Some(p) => (work[p].velocity, work[p].acceleration),
            None => (nalgebra::zero(), base),
        };
        let axis = work[j].axis;
        let (speed, accel) = (rate(theta_dot, j), rate(theta_ddot, j));
        let velocity = velocity + axis * speed;
        let acceleration = acceleration + se3_bracket(&velocity, &axis) * speed + axis * accel;
        let inertia = &work[j].inertia;
        let momentum = inertia * velocity;
        work[j].velocity = velocity;
        work[j].acceleration = acceleration;
        work[j].force = inertia * acceleration - se3_ad(&velocity).transpose() * momentum;
    }
    for j in (0..bodies.count()).rev() {
        if let Some(p) = bodies.parent(j) {
            let force = work[j].force;
            work[p].force += force;
        }
    }
    tau.iter_mut().for_each(|t| *t = T::zero());
    for (j, work) in work.iter().enumerate().take(bodies.count()) {
        let (coordinate, multiplier, _) = bodies.coupling(j);
        let joint_torque =
            work.axis.dot(&work.force) + bodies.joint(j).armature * rate(theta_ddot, j);
        tau[coordinate] += multiplier * joint_torque;
    }
}
