//! The mass matrix by the composite-rigid-body algorithm, in the base
//! frame.
//!
//! With G_j(θ) body j's spatial inertia, the composite inertia of the
//! subtree behind joint j is G^c_j = G_j + Σ_{children c} G^c_c (summed
//! children first). Then for joint j and every joint i on the path from j
//! to the base (j included), with F = G^c_j S_j,
//!
//! ```text
//! M_ij = M_ji = S_iᵀ G^c_j S_j
//! ```
//!
//! (no transform is needed along the path: every quantity is in the base
//! frame), and M_jj gains the armature a_j. Joints on different branches
//! couple through nothing: M_ij = 0. In θ's coordinates, a mimic joint j
//! (θ_j = m θ_k + b) adds m times its row and column to its master's, so
//! M = Pᵀ M_joints P with P the coupling.

use crate::dynamics::bodies::{place, Bodies, Work};
use crate::scalar::real::Real;

/// M(θ) into `mass` (n × n, column-major, n = θ's length; zeroed here).
pub(crate) fn mass_matrix<T: Real, B: Bodies<T> + ?Sized>(
    bodies: &B,
    work: &mut [Work<T>],
    theta: &[T],
    mass: &mut [T],
) {
    let n = theta.len();
    place(bodies, theta, work);
    for j in (0..bodies.count()).rev() {
        if let Some(p) = bodies.parent(j) {
            let composite = work[j].inertia;
            work[p].inertia += composite;
        }
    }
    mass.iter_mut().for_each(|m| *m = T::zero());
    for j in 0..bodies.count() {
        let (column, scale_j, _) = bodies.coupling(j);
        let force = work[j].inertia * work[j].axis;
        let mut current = Some(j);
        while let Some(i) = current {
            let (row, scale_i, _) = bodies.coupling(i);
            let entry = work[i].axis.dot(&force) * scale_i * scale_j;
            mass[row + n * column] += entry;
            if i != j {
                mass[column + n * row] += entry;
            }
            current = bodies.parent(i);
        }
        mass[column + n * column] += bodies.joint(j).armature * scale_j * scale_j;
    }
}
