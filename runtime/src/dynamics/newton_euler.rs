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

/// Each body's twist V_j and acceleration A_j (the base accelerating at
/// −g) into `work`, after [`place`]: the outward pass, with θ̇ = 0 or
/// θ̈ = 0 where `theta_dot` or `theta_ddot` is `None`.
pub(crate) fn motion<T: Real, B: Bodies<T> + ?Sized>(
    bodies: &B,
    work: &mut [Work<T>],
    theta: &[T],
    theta_dot: Option<&[T]>,
    theta_ddot: Option<&[T]>,
    gravity: &Vector3<T>,
) {
    place(bodies, theta, work);
    let base = base_acceleration(gravity);
    for j in 0..bodies.count() {
        let (velocity, acceleration) = match bodies.parent(j) {
            Some(p) => (work[p].velocity, work[p].acceleration),
            None => (nalgebra::zero(), base),
        };
        let axis = work[j].axis;
        let (speed, accel) = (rate(bodies, theta_dot, j), rate(bodies, theta_ddot, j));
        let velocity = velocity + axis * speed;
        work[j].acceleration = acceleration + se3_bracket(&velocity, &axis) * speed + axis * accel;
        work[j].velocity = velocity;
    }
}

/// Body j's rate (θ̇_j or θ̈_j, a mimic's through its multiplier), 0 for
/// `None`.
fn rate<T: Real, B: Bodies<T> + ?Sized>(bodies: &B, values: Option<&[T]>, j: usize) -> T {
    let (coordinate, multiplier, _) = bodies.coupling(j);
    values.map_or(T::zero(), |values| multiplier * values[coordinate])
}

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
    motion(bodies, work, theta, theta_dot, theta_ddot, gravity);
    for work in work.iter_mut().take(bodies.count()) {
        let momentum = work.inertia * work.velocity;
        work.force =
            work.inertia * work.acceleration - se3_ad(&work.velocity).transpose() * momentum;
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
            work.axis.dot(&work.force) + bodies.joint(j).armature * rate(bodies, theta_ddot, j);
        tau[coordinate] += multiplier * joint_torque;
    }
}
