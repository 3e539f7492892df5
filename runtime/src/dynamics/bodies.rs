//! The chain or tree as the dynamics sees it: bodies, each moved by one
//! joint, each joint's parent and how it follows θ; and the per-joint
//! quantities the recursions keep.
//!
//! A serial chain is the tree whose joint j has parent j − 1. Every
//! quantity is in the base frame ("spatial" coordinates): twists [v; ω],
//! wrenches [f; m] about the base origin.

use nalgebra::{Matrix6, Vector3};

use crate::chain::joint::Joint;
use crate::chain::tree::poe_tree::{Coupling, TreeJoint};
use crate::geometry::se3::Se3;
use crate::geometry::twist::{Twist, Wrench};
use crate::scalar::real::Real;

/// The joints of a chain or tree, for the recursions: joint j's parent is
/// an earlier joint (or the base), and its angle is
/// multiplier · θ[coordinate] + offset.
pub(crate) trait Bodies<T: Real> {
    /// The number of physical joints (one body each).
    fn count(&self) -> usize;
    /// Joint j (its twist, body and armature).
    fn joint(&self, j: usize) -> &Joint<T>;
    /// The joint j is mounted behind, `None` on the base.
    fn parent(&self, j: usize) -> Option<usize>;
    /// (coordinate in θ, multiplier, offset) of joint j.
    fn coupling(&self, j: usize) -> (usize, T, T);
}

/// A serial chain: joint j behind joint j − 1, θ_j its own coordinate.
impl<T: Real> Bodies<T> for [Joint<T>] {
    fn count(&self) -> usize {
        self.len()
    }
    fn joint(&self, j: usize) -> &Joint<T> {
        &self[j]
    }
    fn parent(&self, j: usize) -> Option<usize> {
        j.checked_sub(1)
    }
    fn coupling(&self, j: usize) -> (usize, T, T) {
        (j, T::one(), T::zero())
    }
}

/// A tree: its joints and their couplings (mimic joints follow a master).
pub(crate) struct TreeBodies<'a, T: Real> {
    pub(crate) joints: &'a [TreeJoint<T>],
    pub(crate) couplings: &'a [Coupling<T>],
}

impl<'a, T: Real> TreeBodies<'a, T> {
    /// The bodies of a tree's `joints`, moved as `couplings` say.
    pub(crate) fn new(joints: &'a [TreeJoint<T>], couplings: &'a [Coupling<T>]) -> Self {
        Self { joints, couplings }
    }
}

impl<T: Real> Bodies<T> for TreeBodies<'_, T> {
    fn count(&self) -> usize {
        self.joints.len()
    }
    fn joint(&self, j: usize) -> &Joint<T> {
        &self.joints[j].joint
    }
    fn parent(&self, j: usize) -> Option<usize> {
        self.joints[j].parent
    }
    fn coupling(&self, j: usize) -> (usize, T, T) {
        let coupling = &self.couplings[j];
        if coupling.mimic {
            (coupling.coordinate, coupling.multiplier, coupling.offset)
        } else {
            (coupling.coordinate, T::one(), T::zero())
        }
    }
}

/// What the recursions keep per joint j, all in the base frame.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Work<T: Real> {
    /// P_j = P_parent(j) exp(ξ_j θ_j), the motion of body j from θ = 0.
    pub(crate) prefix: Se3<T>,
    /// S_j = Ad_{P_parent(j)} ξ_j, the joint's twist at θ.
    pub(crate) axis: Twist<T>,
    /// V_j = V_parent(j) + S_j θ̇_j, body j's spatial twist.
    pub(crate) velocity: Twist<T>,
    /// A_j = A_parent(j) + [V_j, S_j] θ̇_j + S_j θ̈_j, its derivative (with
    /// the base accelerating at −g).
    pub(crate) acceleration: Twist<T>,
    /// The wrench joint j transmits to body j (its subtree's, summed).
    pub(crate) force: Wrench<T>,
    /// G_j(θ), body j's spatial inertia (or its subtree's, composite).
    pub(crate) inertia: Matrix6<T>,
}

impl<T: Real> Work<T> {
    /// Nothing computed yet.
    pub(crate) fn new() -> Self {
        Self {
            prefix: Se3::identity(),
            axis: Twist::zeros(),
            velocity: Twist::zeros(),
            acceleration: Twist::zeros(),
            force: Wrench::zeros(),
            inertia: Matrix6::zeros(),
        }
    }
}

/// The base's spatial acceleration that stands in for gravity `g`: the
/// base accelerating upwards at −g, [−g; 0].
pub(crate) fn base_acceleration<T: Real>(gravity: &Vector3<T>) -> Twist<T> {
    let mut twist = Twist::zeros();
    twist.fixed_rows_mut::<3>(0).copy_from(&-gravity);
    twist
}

/// Each joint's prefix P_j, axis S_j and body's spatial inertia G_j(θ)
/// (the base-frame inertial at θ = 0 moved by P_j) into `work`.
pub(crate) fn place<T: Real, B: Bodies<T> + ?Sized>(bodies: &B, theta: &[T], work: &mut [Work<T>]) {
    for j in 0..bodies.count() {
        let joint = bodies.joint(j);
        let (coordinate, multiplier, offset) = bodies.coupling(j);
        let angle = multiplier * theta[coordinate] + offset;
        let parent = bodies
            .parent(j)
            .map_or_else(Se3::identity, |p| work[p].prefix);
        work[j].axis = parent.adjoint_apply(&joint.twist());
        work[j].prefix = parent * joint.exp(angle);
        work[j].inertia = joint
            .inertial
            .transformed(&work[j].prefix)
            .spatial_inertia();
    }
}
