//! The point and hybrid Jacobians of a point on the tool, from J^s: the
//! reference point of J^s moved from the base origin to the point.

use nalgebra::storage::{Storage, StorageMut};
use nalgebra::{Dim, Matrix, SMatrix, Vector3, U1, U6};

use crate::scalar::real::Real;

/// The coordinate Jacobian ∂p/∂θ (3 x N) of a point moving with the tool,
/// from J^s and the point's current base-frame coordinates p^s: column i is
/// v_i + ω_i × p^s for the column ξ'_i = [v_i; ω_i] of J^s.
///
/// This is the planar RR example's Jacobian (for that arm its top two rows
/// are the 2 x 2 coordinate Jacobian); [`Chain::point_jacobian`] computes it
/// from θ.
///
/// [`Chain::point_jacobian`]: crate::Chain::point_jacobian
///
/// # Example
///
/// ```
/// use screwgen::point_jacobian_from_spatial;
/// use screwgen::nalgebra::{Matrix6x1, Vector3};
///
/// // A turn about z through the origin moves the point (1, 0, 0) along y.
/// let js = Matrix6x1::new(0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
/// let jp = point_jacobian_from_spatial(&js, &Vector3::x());
/// assert_eq!(jp.column(0), Vector3::y());
/// ```
pub fn point_jacobian_from_spatial<T: Real, const N: usize>(
    spatial_jacobian: &SMatrix<T, 6, N>,
    point: &Vector3<T>,
) -> SMatrix<T, 3, N> {
    let mut jacobian = SMatrix::<T, 3, N>::zeros();
    for i in 0..N {
        jacobian.set_column(i, &point_velocity(&spatial_jacobian.column(i), point));
    }
    jacobian
}

/// v + ω × p for a column [v; ω] of J^s: the velocity of the point p
/// moving with that joint's twist.
fn point_velocity<T: Real, S: Storage<T, U6>>(
    column: &Matrix<T, U6, U1, S>,
    point: &Vector3<T>,
) -> Vector3<T> {
    // Entry by entry (constant indices into 6 rows: no bounds check left;
    // `solve_ik` runs this inside the firmware's no-panic link proof).
    let v = Vector3::new(column[0], column[1], column[2]);
    let omega = Vector3::new(column[3], column[4], column[5]);
    v + omega.cross(point)
}

/// [`hybrid_jacobian_from_spatial`] in place, for a 6 x n J^s with n of any
/// nalgebra dimension (`Dyn` for a [`DynChain`](crate::DynChain)).
pub(crate) fn hybrid_in_place<T: Real, C: Dim, S: StorageMut<T, U6, C>>(
    jacobian: &mut Matrix<T, U6, C, S>,
    point: &Vector3<T>,
) {
    for i in 0..jacobian.ncols() {
        let linear = point_velocity(&jacobian.column(i), point);
        jacobian.fixed_view_mut::<3, 1>(0, i).copy_from(&linear);
    }
}

/// The hybrid Jacobian (6 x N, rows [v; ω]) of a point moving with the tool,
/// from J^s and the point's base-frame coordinates p^s: the linear rows are
/// the point's velocity ṗ^s (the coordinate Jacobian), the angular rows the
/// tool's angular velocity, both in base axes. It is J^s with its reference
/// point moved from the base origin to p^s:
/// [[I, −p̂^s], [0, I]] J^s.
///
/// This is Pinocchio's `LOCAL_WORLD_ALIGNED` frame Jacobian, KDL's
/// `ChainJntToJacSolver` and the `k` crate's `jacobian` (see
/// [`Chain::hybrid_jacobian`] for the table of peers).
///
/// [`Chain::hybrid_jacobian`]: crate::Chain::hybrid_jacobian
///
/// # Example
///
/// ```
/// use screwgen::hybrid_jacobian_from_spatial;
/// use screwgen::nalgebra::{Matrix6x1, Vector3};
///
/// let js = Matrix6x1::new(0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
/// let hybrid = hybrid_jacobian_from_spatial(&js, &Vector3::x());
/// assert_eq!(hybrid, Matrix6x1::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0));
/// ```
pub fn hybrid_jacobian_from_spatial<T: Real, const N: usize>(
    spatial_jacobian: &SMatrix<T, 6, N>,
    point: &Vector3<T>,
) -> SMatrix<T, 6, N> {
    let mut jacobian = *spatial_jacobian;
    hybrid_in_place(&mut jacobian, point);
    jacobian
}
