//! The singular value decomposition of a Jacobian, and what it says about
//! singularities: rank, manipulability, condition number and the directions
//! the tool cannot move in.

use core::cmp::Ordering;

use nalgebra::allocator::Allocator;
#[cfg(feature = "std")]
use nalgebra::Dyn;
use nalgebra::{Const, DefaultAllocator, Dim, Matrix, OMatrix, OVector, RawStorage, U1};

use crate::analysis::error::JacobianError;
use crate::scalar::real::{constant, epsilon, is_double_precision, to_f64, Real};

/// The most sweeps the Jacobi iteration may take. It converges
/// quadratically, in 6 to 10 sweeps for a 6 x N Jacobian; the cap only
/// bounds the time spent on input it cannot handle.
const MAX_SWEEPS: usize = 64;

/// The singular value decomposition J = U Σ Vᵀ of an M x N Jacobian
/// (6 x N for J^s, J^b or the hybrid Jacobian, 3 x N for a point Jacobian),
/// and what it says about singularities.
///
/// - `singular_values()`: σ_1 ≥ σ_2 ≥ … ≥ σ_M ≥ 0, M of them; when M > N
///   the last M − N are zero.
/// - `left_singular_vectors()`: U, M x M orthogonal, column i is u_i, a
///   direction of the task space (for a 6-row Jacobian a twist [v; ω]).
///   J θ̇ has no component along u_i where σ_i = 0: those are the
///   directions the tool cannot move in ([`JacobianSvd::lost_directions`]).
/// - `right_singular_vectors()`: N x M, column i is v_i, a joint-space
///   direction with J v_i = σ_i u_i, for the i < min(M, N) (the other
///   columns are zero).
///
/// The rows of a 6 x N Jacobian mix units (m/rad for v, 1 for ω), so σ,
/// the rank tolerance and the condition number depend on the unit of
/// length; they are invariant under a change of base or tool frame only
/// for the angular rows.
///
/// Computed by one-sided Jacobi rotations (Hestenes) on Jᵀ, which gives
/// small singular values to high relative accuracy, works for any M and N,
/// needs no heap, and stops after at most 64 sweeps. It holds at every
/// scale: J is scaled exactly (by a power of two) so its largest entry is
/// about 1, and rows so much smaller that their squares would underflow
/// are rescaled before squaring (as LAPACK does), so rows of J up to
/// ~1e306 apart in norm (rows graded from 1e150 to 1e-150) keep that
/// accuracy; rows smaller still count as zero.
///
/// # Example
///
/// The planar RR example: its coordinate Jacobian (the top two rows of the
/// point Jacobian of the tip) loses rank at θ2 = 0.
///
/// ```
/// use screwgen::JacobianSvd;
/// use screwgen::nalgebra::Matrix2;
///
/// let (l1, l2) = (1.0, 0.5);
/// let jacobian = |t1: f64, t2: f64| {
///     let (s1, c1, s12, c12) = (t1.sin(), t1.cos(), (t1 + t2).sin(), (t1 + t2).cos());
///     Matrix2::new(-l1 * s1 - l2 * s12, -l2 * s12, l1 * c1 + l2 * c12, l2 * c12)
/// };
/// let bent = JacobianSvd::new(&jacobian(0.3, 1.0))?;
/// assert_eq!(bent.rank(bent.default_tolerance()), 2);
/// assert!((bent.manipulability() - l1 * l2 * 1.0f64.sin()).abs() < 1e-15);
///
/// let stretched = JacobianSvd::new(&jacobian(0.3, 0.0))?;
/// assert_eq!(stretched.rank(stretched.default_tolerance()), 1);
/// // The tip cannot move along the arm.
/// let lost = stretched.lost_directions(1e-12).next().unwrap();
/// assert!((lost.x.abs() - 0.3f64.cos()).abs() < 1e-12);
/// # Ok::<(), screwgen::JacobianError>(())
/// ```
pub type JacobianSvd<T, const M: usize, const N: usize> = JacobianSvdOf<T, Const<M>, Const<N>>;

/// The [`JacobianSvd`] of a Jacobian whose sizes are known only at run
/// time: a `DMatrix` such as [`DynChain::spatial_jacobian`](crate::DynChain::spatial_jacobian)
/// returns (feature `std`). The same code and the same methods, on
/// `DMatrix` and `DVector`.
///
/// # Example
///
/// ```
/// use screwgen::DynJacobianSvd;
/// use screwgen::nalgebra::{DMatrix, DVector};
///
/// // Two joints that both move the tool along x (rows x, y, z).
/// let jacobian = DMatrix::from_row_slice(3, 2, &[1.0, 2.0, 0.0, 0.0, 0.0, 0.0]);
/// let svd = DynJacobianSvd::new(&jacobian)?;
/// assert_eq!(svd.rank(1e-12), 1);
/// assert_eq!(svd.lost_directions(1e-12).count(), 2);
/// let x = svd.solve_truncated(&DVector::from_row_slice(&[5.0, 1.0, 0.0]), 1e-12);
/// assert!((x - DVector::from_row_slice(&[1.0, 2.0])).norm() < 1e-15);
/// # Ok::<(), screwgen::JacobianError>(())
/// ```
#[cfg(feature = "std")]
pub type DynJacobianSvd<T> = JacobianSvdOf<T, Dyn, Dyn>;

/// The singular value decomposition of an M x N Jacobian with M and N of
/// any nalgebra dimension: [`JacobianSvd`] (`Const` sizes, no heap) and
/// [`DynJacobianSvd`] (sizes known at run time, feature `std`) are this
/// type, documented on [`JacobianSvd`].
///
/// # Example
///
/// Sizes of either kind in one generic function:
///
/// ```
/// use screwgen::{JacobianSvd, JacobianSvdOf, DynJacobianSvd};
/// use screwgen::nalgebra::{allocator::Allocator, DMatrix, DefaultAllocator, Dim, Matrix2};
///
/// fn rank<R: Dim, C: Dim>(svd: &JacobianSvdOf<f64, R, C>) -> usize
/// where
///     DefaultAllocator: Allocator<R> + Allocator<C> + Allocator<R, R> + Allocator<C, R> + Allocator<R, C>,
/// {
///     svd.rank(svd.default_tolerance())
/// }
/// let fixed = JacobianSvd::new(&Matrix2::new(1.0, 2.0, 2.0, 4.0))?;
/// let dynamic = DynJacobianSvd::new(&DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]))?;
/// assert_eq!((rank(&fixed), rank(&dynamic)), (1, 1));
/// # Ok::<(), screwgen::JacobianError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct JacobianSvdOf<T: Real, R: Dim, C: Dim>
where
    DefaultAllocator: Allocator<R> + Allocator<R, R> + Allocator<C, R>,
{
    singular_values: OVector<T, R>,
    left: OMatrix<T, R, R>,
    right: OMatrix<T, C, R>,
}

impl<T: Real, const M: usize, const N: usize> Copy for JacobianSvd<T, M, N> {}

impl<T: Real, R: Dim, C: Dim> JacobianSvdOf<T, R, C>
where
    DefaultAllocator:
        Allocator<R> + Allocator<C> + Allocator<R, R> + Allocator<C, R> + Allocator<R, C>,
{
    /// The decomposition of `jacobian`.
    ///
    /// Errors: [`JacobianError::NotFinite`] for a NaN or infinite entry,
    /// [`JacobianError::NotRepresentable`] if a singular value is beyond the
    /// range of the scalar (entries near it, as two of 1.5e308 in a row),
    /// [`JacobianError::NoConvergence`] if the iteration did not converge
    /// (not seen on finite input).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::Matrix2x3;
    ///
    /// let jacobian = Matrix2x3::new(3.0, 0.0, 0.0, 0.0, 0.0, 4.0);
    /// let svd = JacobianSvd::new(&jacobian)?;
    /// assert_eq!(svd.singular_values().as_slice(), &[4.0, 3.0]);
    /// // J = U Σ Vᵀ
    /// let sigma = screwgen::nalgebra::Matrix2::from_diagonal(svd.singular_values());
    /// let product = svd.left_singular_vectors() * sigma * svd.right_singular_vectors().transpose();
    /// assert!((product - jacobian).amax() < 1e-15);
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn new(jacobian: &OMatrix<T, R, C>) -> Result<Self, JacobianError> {
        let (r, c) = jacobian.shape_generic();
        let (m, n) = (r.value(), c.value());
        let zero = T::zero();
        let scale = largest_entry(jacobian)?;
        // a_j, the columns of Jᵀ (the rows of J), scaled exactly (by a
        // power of two) so the largest entry is in [1, 2): no overflow in
        // the dot products. Columns far smaller than the largest are
        // rescaled where their squares would underflow (`pair`), as LAPACK
        // does, so their singular values keep their relative accuracy.
        let scale = power_of_two_below(scale);
        // Below this norm (~4e-307 of the largest entry in f64) a column
        // is within reach of the subnormal range, where no relative
        // accuracy is left to keep: it is not rotated, and counts as zero.
        let negligible = smallest_normal::<T>() * constant(16.0);
        let mut columns: OMatrix<T, C, R> = jacobian.transpose();
        let mut left = OMatrix::<T, R, R>::identity_generic(r, r);
        if scale > zero {
            columns /= scale;
            orthogonalize(&mut columns, &mut left, negligible)?;
        }
        // Jᵀ U = B with orthogonal columns b_j = σ_j v_j: J = U Σ Vᵀ.
        // From here on on slices, with no index that can be out of bounds:
        // `solve_ik` runs this inside the firmware's no-panic link proof.
        let mut norms = OVector::<T, R>::zeros_generic(r, U1);
        for (j, norm) in norms.iter_mut().enumerate() {
            *norm = scaled_norm(column_slice(columns.as_slice(), n, j));
        }
        // Sort descending (selection sort: M ≤ 6 in practice).
        for i in 0..m {
            let largest = index_of_largest(norms.as_slice(), i);
            if largest != i {
                swap_columns(norms.as_mut_slice(), 1, i, largest);
                swap_columns(columns.as_mut_slice(), n, i, largest);
                swap_columns(left.as_mut_slice(), m, i, largest);
            }
        }
        let mut singular_values = OVector::<T, R>::zeros_generic(r, U1);
        let mut right = OMatrix::<T, C, R>::zeros_generic(c, r);
        for (i, (sigma, &norm)) in singular_values
            .iter_mut()
            .zip(norms.iter())
            .enumerate()
            .take(m.min(n))
        {
            if norm > negligible {
                *sigma = norm * scale;
                let source = column_slice(columns.as_slice(), n, i);
                let target = column_slice_mut(right.as_mut_slice(), n, i);
                for (to, &from) in target.iter_mut().zip(source) {
                    *to = from / norm;
                }
            }
        }
        // Finite entries near the top of the range can have a σ beyond it
        // (two entries of 1.5e308 in a row).
        check_representable("singular value", &singular_values)?;
        Ok(Self {
            singular_values,
            left,
            right,
        })
    }

    /// σ_1 ≥ … ≥ σ_M ≥ 0 (the last M − N are zero when M > N).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::Matrix3x2;
    ///
    /// // 3 rows, 2 joints: at most two non-zero singular values.
    /// let svd = JacobianSvd::new(&Matrix3x2::new(1.0, 0.0, 0.0, 2.0, 0.0, 0.0))?;
    /// assert_eq!(svd.singular_values().as_slice(), &[2.0, 1.0, 0.0]);
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn singular_values(&self) -> &OVector<T, R> {
        &self.singular_values
    }

    /// U, M x M orthogonal: column i is the task-space direction u_i of σ_i.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::{Matrix3, Matrix3x2};
    ///
    /// let svd = JacobianSvd::new(&Matrix3x2::new(1.0, 0.0, 0.0, 2.0, 0.0, 0.0))?;
    /// let u = svd.left_singular_vectors();
    /// assert!((u.transpose() * u - Matrix3::identity()).amax() < 1e-15);
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn left_singular_vectors(&self) -> &OMatrix<T, R, R> {
        &self.left
    }

    /// V, N x M: column i is the joint-space direction v_i with
    /// J v_i = σ_i u_i, for i < min(M, N); the other columns are zero.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::Matrix2x3;
    ///
    /// let jacobian = Matrix2x3::new(1.0, 1.0, 0.0, 0.0, 0.0, 1.0);
    /// let svd = JacobianSvd::new(&jacobian)?;
    /// for i in 0..2 {
    ///     let image = jacobian * svd.right_singular_vectors().column(i);
    ///     let expected = svd.left_singular_vectors().column(i) * svd.singular_values()[i];
    ///     assert!((image - expected).norm() < 1e-15);
    /// }
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn right_singular_vectors(&self) -> &OMatrix<T, C, R> {
        &self.right
    }

    /// σ_1, the largest singular value (zero for an empty or zero Jacobian).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::Matrix2;
    ///
    /// let svd = JacobianSvd::new(&Matrix2::new(0.0, -3.0, 1.0, 0.0))?;
    /// assert_eq!(svd.largest_singular_value(), 3.0);
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn largest_singular_value(&self) -> T {
        if self.rows() == 0 {
            T::zero()
        } else {
            self.singular_values[0]
        }
    }

    /// σ_min(M, N), the smallest of the singular values that can be
    /// non-zero: zero exactly when J has lost rank.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::Matrix2;
    ///
    /// let svd = JacobianSvd::new(&Matrix2::new(0.0, -3.0, 1.0, 0.0))?;
    /// assert_eq!(svd.smallest_singular_value(), 1.0);
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn smallest_singular_value(&self) -> T {
        let count = self.rank_bound();
        if count == 0 {
            T::zero()
        } else {
            self.singular_values[count - 1]
        }
    }

    /// The rank tolerance numerical libraries use by default (NumPy's
    /// `matrix_rank`, Eigen): max(M, N) · ε · σ_1, with ε the machine epsilon
    /// of `T`. Singular values at or below it are zero to working precision.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::Matrix2;
    ///
    /// let svd = JacobianSvd::new(&Matrix2::new(2.0, 0.0, 0.0, 1e-17))?;
    /// assert_eq!(svd.default_tolerance(), 2.0 * f64::EPSILON * 2.0);
    /// assert_eq!(svd.rank(svd.default_tolerance()), 1);
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn default_tolerance(&self) -> T {
        epsilon::<T>()
            * constant::<T>(self.rows().max(self.columns()) as f64)
            * self.largest_singular_value()
    }

    /// The rank at `tolerance`: how many singular values exceed it (an
    /// absolute value, in the Jacobian's units; see
    /// [`JacobianSvd::default_tolerance`]).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::Matrix2;
    ///
    /// let svd = JacobianSvd::new(&Matrix2::new(1.0, 0.0, 0.0, 1e-3))?;
    /// assert_eq!(svd.rank(1e-6), 2);
    /// assert_eq!(svd.rank(1e-2), 1);
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn rank(&self, tolerance: T) -> usize {
        (0..self.rank_bound())
            .filter(|&i| self.singular_values[i] > tolerance)
            .count()
    }

    /// Yoshikawa's manipulability measure w = σ_1 σ_2 ⋯ σ_min(M, N): equal
    /// to √det(J Jᵀ) when M ≤ N (for a square J, |det J|) and to
    /// √det(Jᵀ J) when M > N, so that a Jacobian with more rows than joints
    /// (such as the 6 x 2 J^s of a planar arm) still has a useful measure.
    /// Zero exactly at a singularity.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::Matrix2;
    ///
    /// let jacobian = Matrix2::<f64>::new(1.0, 2.0, 3.0, 4.0);
    /// let svd = JacobianSvd::new(&jacobian)?;
    /// assert!((svd.manipulability() - jacobian.determinant().abs()).abs() < 1e-14);
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn manipulability(&self) -> T {
        let count = self.rank_bound();
        if self.smallest_singular_value() == T::zero() {
            // Not ∞ · 0 = NaN when the others overflow.
            return T::zero();
        }
        // The largest times the smallest, the next pair, …: the partial
        // products stay in range whenever the answer does for ≤ 4 values
        // (and mostly beyond).
        let mut product = T::one();
        for i in 0..count.div_ceil(2) {
            let pair = if i == count - 1 - i {
                self.singular_values[i]
            } else {
                self.singular_values[i] * self.singular_values[count - 1 - i]
            };
            product *= pair;
        }
        product
    }

    /// The condition number σ_1 / σ_min(M, N) (≥ 1), infinite at a
    /// singularity. It is the factor by which a relative error in the twist
    /// can grow in the joint velocities solved from it.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::Matrix2;
    ///
    /// let svd = JacobianSvd::new(&Matrix2::new(4.0, 0.0, 0.0, 0.5))?;
    /// assert_eq!(svd.condition_number(), 8.0);
    /// let singular = JacobianSvd::new(&Matrix2::new(1.0, 1.0, 1.0, 1.0))?;
    /// assert!(singular.condition_number() > 1e15);
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn condition_number(&self) -> T {
        let smallest = self.smallest_singular_value();
        if smallest > T::zero() {
            self.largest_singular_value() / smallest
        } else {
            constant(f64::INFINITY)
        }
    }

    /// The directions the tool cannot move in: the left singular vectors
    /// u_i whose σ_i is at most `tolerance`, smallest σ last (for a 6-row
    /// Jacobian, twists [v; ω] that no joint velocity produces to first
    /// order). When M > N these include the M − N directions no set of N
    /// joints can span.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::{Matrix3x2, Vector3};
    ///
    /// // Two joints that both move the tool along x: it cannot move along y or z.
    /// let svd = JacobianSvd::new(&Matrix3x2::<f64>::new(1.0, 2.0, 0.0, 0.0, 0.0, 0.0))?;
    /// let mut lost = svd.lost_directions(1e-12);
    /// let (first, second) = (lost.next().unwrap(), lost.next().unwrap());
    /// assert!(lost.next().is_none());
    /// assert!(first.x.abs() < 1e-15 && second.x.abs() < 1e-15);
    /// assert!((first.cross(&second).norm() - 1.0).abs() < 1e-15);
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn lost_directions(&self, tolerance: T) -> LostDirectionsOf<'_, T, R, C> {
        LostDirectionsOf {
            svd: self,
            next: self.rank(tolerance),
        }
    }

    /// The least-squares, least-norm solution x = J⁺ b = Σ v_i (u_iᵀ b) / σ_i
    /// of J x = b: for a square J it is J⁻¹ b; with more joints than rows
    /// the smallest x that solves J x = b; with more rows than joints the x
    /// that minimizes ‖J x − b‖.
    ///
    /// Errors with [`JacobianError::Singular`] when σ_min(M, N) is at most
    /// `tolerance` (then J⁺ b is not continuous in J: use
    /// [`JacobianSvd::solve_damped`]), and [`JacobianError::NotFiniteInput`]
    /// for a NaN or infinite entry of `b` (named `"twist"`).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::{Matrix2, Vector2};
    ///
    /// let jacobian = Matrix2::new(2.0, 1.0, 0.0, 1.0);
    /// let svd = JacobianSvd::new(&jacobian)?;
    /// let x = svd.solve(&Vector2::new(3.0, 1.0), svd.default_tolerance())?;
    /// assert!((x - Vector2::new(1.0, 1.0)).norm() < 1e-15);
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn solve(&self, b: &OVector<T, R>, tolerance: T) -> Result<OVector<T, C>, JacobianError> {
        check_finite_input("twist", b)?;
        self.check_regular(tolerance)?;
        let (scale, b) = scaled(b);
        let mut x = self.joint_zeros();
        for i in 0..self.rank_bound() {
            let coefficient = self.left.column(i).dot(&b) / self.singular_values[i];
            x += self.right.column(i) * coefficient;
        }
        check_representable("solution", &(x * scale))
    }

    /// The truncated pseudo-inverse solution x = Σ v_i (u_iᵀ b) / σ_i over
    /// the σ_i above `tolerance`, and zero along the others: NumPy's
    /// `pinv(J) @ b` with `rcond · σ_1` as `tolerance`. Unlike
    /// [`JacobianSvd::solve`] it does not refuse a singular J; it ignores
    /// the lost directions (and is discontinuous where a σ_i crosses the
    /// tolerance). Non-finite entries of `b` give non-finite entries of x.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::{Matrix2, Vector2};
    ///
    /// let svd = JacobianSvd::new(&Matrix2::new(2.0, 0.0, 0.0, 1e-20))?;
    /// let x = svd.solve_truncated(&Vector2::new(1.0, 1.0), svd.default_tolerance());
    /// assert_eq!(x, Vector2::new(0.5, 0.0));
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn solve_truncated(&self, b: &OVector<T, R>, tolerance: T) -> OVector<T, C> {
        // On slices, with no index that can be out of bounds: `solve_ik`'s
        // Newton steps run this inside the firmware's no-panic link proof.
        let (scale, b) = scaled(b);
        let mut x = self.joint_zeros();
        let (m, n) = (self.rows(), self.columns());
        for (i, &sigma) in self
            .singular_values
            .iter()
            .enumerate()
            .take(self.rank_bound())
        {
            if sigma > tolerance {
                let u = column_slice(self.left.as_slice(), m, i);
                let coefficient = dot(u, b.as_slice()) / sigma;
                let v = column_slice(self.right.as_slice(), n, i);
                for (entry, &component) in x.iter_mut().zip(v) {
                    *entry += component * coefficient;
                }
            }
        }
        x * scale
    }

    /// The damped least-squares solution
    /// x = Σ σ_i / (σ_i² + λ²) v_i (u_iᵀ b), which minimizes
    /// ‖J x − b‖² + λ² ‖x‖² (Nakamura and Hanafusa 1986, Wampler 1986). It
    /// is defined and bounded (‖x‖ ≤ ‖b‖ / 2λ) at singularities; λ = 0
    /// gives J⁺ b over the non-zero σ_i.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::{Matrix2, Vector2};
    ///
    /// // Singular: the second joint does nothing. Damping keeps x finite.
    /// let svd = JacobianSvd::new(&Matrix2::new(1.0, 0.0, 0.0, 0.0))?;
    /// let x = svd.solve_damped(&Vector2::new(1.0, 1.0), 0.1);
    /// assert!((x - Vector2::new(1.0 / 1.01, 0.0)).norm() < 1e-15);
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn solve_damped(&self, b: &OVector<T, R>, damping: T) -> OVector<T, C> {
        let (scale, b) = scaled(b);
        let lambda = damping.abs();
        let zero = T::zero();
        let mut x = self.joint_zeros();
        for i in 0..self.rank_bound() {
            let sigma = self.singular_values[i];
            // σ / (σ² + λ²) without squaring either (σ may be 1e200).
            let gain = if sigma >= lambda && sigma > zero {
                T::one() / (sigma + lambda * (lambda / sigma))
            } else if lambda > zero {
                let ratio = sigma / lambda;
                ratio / (lambda + lambda * ratio * ratio)
            } else {
                continue;
            };
            x += self.right.column(i) * (self.left.column(i).dot(&b) * gain);
        }
        x * scale
    }

    /// The least-squares, least-norm solution y = (Jᵀ)⁺ c = Σ u_i (v_iᵀ c) / σ_i
    /// of Jᵀ y = c: for statics, the wrench y that balances joint torques c
    /// ([`wrench_from_joint_torques`](crate::wrench_from_joint_torques)).
    ///
    /// Errors as [`JacobianSvd::solve`] (a non-finite `c` is named
    /// `"torques"`).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::{Matrix2, Vector2};
    ///
    /// let jacobian = Matrix2::new(2.0, 1.0, 0.0, 1.0);
    /// let svd = JacobianSvd::new(&jacobian)?;
    /// let y = svd.solve_transposed(&Vector2::new(2.0, 2.0), 1e-12)?;
    /// assert!((jacobian.transpose() * y - Vector2::new(2.0, 2.0)).norm() < 1e-15);
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn solve_transposed(
        &self,
        c: &OVector<T, C>,
        tolerance: T,
    ) -> Result<OVector<T, R>, JacobianError> {
        check_finite_input("torques", c)?;
        self.check_regular(tolerance)?;
        let (scale, c) = scaled(c);
        let mut y = OVector::<T, R>::zeros_generic(self.left.shape_generic().0, U1);
        for i in 0..self.rank_bound() {
            let coefficient = self.right.column(i).dot(&c) / self.singular_values[i];
            y += self.left.column(i) * coefficient;
        }
        check_representable("wrench", &(y * scale))
    }

    /// The part of the joint-space vector z that J does not see:
    /// (I − J⁺ J) z = z − Σ v_i (v_iᵀ z) over the σ_i above `tolerance`.
    /// J (I − J⁺ J) z = 0 (to `tolerance`): adding it to a joint velocity
    /// leaves the tool's twist unchanged (self-motion of a redundant arm).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::JacobianSvd;
    /// use screwgen::nalgebra::{Matrix1x2, Vector2};
    ///
    /// // One task row, two joints: the null space is the direction (1, -1).
    /// let jacobian = Matrix1x2::new(1.0, 1.0);
    /// let svd = JacobianSvd::new(&jacobian)?;
    /// let z = svd.project_to_null_space(&Vector2::new(1.0, 0.0), 1e-12);
    /// assert!((z - Vector2::new(0.5, -0.5)).norm() < 1e-15);
    /// assert!((jacobian * z).norm() < 1e-15);
    /// # Ok::<(), screwgen::JacobianError>(())
    /// ```
    pub fn project_to_null_space(&self, z: &OVector<T, C>, tolerance: T) -> OVector<T, C> {
        let (scale, z) = scaled(z);
        let mut projected = z.clone();
        for i in 0..self.rank_bound() {
            if self.singular_values[i] > tolerance {
                let v = self.right.column(i);
                projected -= v * v.dot(&z);
            }
        }
        projected * scale
    }

    fn check_regular(&self, tolerance: T) -> Result<(), JacobianError> {
        let smallest = self.smallest_singular_value();
        // A NaN tolerance is refused too.
        if self.rank_bound() > 0
            && !matches!(smallest.partial_cmp(&tolerance), Some(Ordering::Greater))
        {
            return Err(JacobianError::Singular {
                smallest_singular_value: to_f64(smallest),
                tolerance: to_f64(tolerance),
            });
        }
        Ok(())
    }

    /// M, the Jacobian's rows.
    fn rows(&self) -> usize {
        self.left.nrows()
    }

    /// N, the Jacobian's columns.
    fn columns(&self) -> usize {
        self.right.nrows()
    }

    /// min(M, N), the most singular values that can be non-zero.
    fn rank_bound(&self) -> usize {
        self.rows().min(self.columns())
    }

    /// A zero joint-space vector (N entries).
    fn joint_zeros(&self) -> OVector<T, C> {
        OVector::<T, C>::zeros_generic(self.right.shape_generic().0, U1)
    }
}

/// The largest |entry| of `jacobian`, or the first entry (column by
/// column) that is not finite.
fn largest_entry<T: Real, R: Dim, C: Dim>(jacobian: &OMatrix<T, R, C>) -> Result<T, JacobianError>
where
    DefaultAllocator: Allocator<R, C>,
{
    let (m, n) = jacobian.shape();
    let mut scale = T::zero();
    for column in 0..n {
        for row in 0..m {
            let value = jacobian[(row, column)];
            if !value.is_finite() {
                return Err(JacobianError::NotFinite {
                    row,
                    column,
                    value: to_f64(value),
                });
            }
            scale = scale.max(value.abs());
        }
    }
    Ok(scale)
}

/// One-sided Jacobi sweeps over the columns of `columns` (Jᵀ, scaled),
/// each rotation applied to `left` too, until a sweep rotates none, at
/// most [`MAX_SWEEPS`]. Inlined always, as [`rotation_zeta`]: their code
/// was `new`'s and `rotate`'s own, and the firmware's no-panic proof (which
/// runs `solve_ik`) and the instruction counts are of that code.
#[inline(always)]
fn orthogonalize<T: Real, R: Dim, C: Dim>(
    columns: &mut OMatrix<T, C, R>,
    left: &mut OMatrix<T, R, R>,
    negligible: T,
) -> Result<(), JacobianError>
where
    DefaultAllocator: Allocator<C, R> + Allocator<R, R>,
{
    let (n, m) = columns.shape();
    let eps = epsilon::<T>();
    let orthogonal = eps * constant::<T>(m.max(n) as f64);
    for _ in 0..MAX_SWEEPS {
        let mut rotated = false;
        for p in 0..m {
            for q in p + 1..m {
                rotated |= rotate(columns, left, p, q, orthogonal, negligible);
            }
        }
        if !rotated {
            return Ok(());
        }
    }
    Err(JacobianError::NoConvergence { sweeps: MAX_SWEEPS })
}

/// One Jacobi rotation of columns `p` and `q` of `columns` (and of `left`)
/// that makes them orthogonal; `false` if they already were.
fn rotate<T: Real, R: Dim, C: Dim>(
    columns: &mut OMatrix<T, C, R>,
    left: &mut OMatrix<T, R, R>,
    p: usize,
    q: usize,
    orthogonal: T,
    negligible: T,
) -> bool
where
    DefaultAllocator: Allocator<C, R> + Allocator<R, R>,
{
    let one = T::one();
    let (n, m) = (columns.nrows(), left.nrows());
    let Some(zeta) = rotation_zeta(columns, p, q, orthogonal, negligible) else {
        return false;
    };
    // tan of the rotation angle: the smaller root of t² + 2ζt − 1 = 0.
    let magnitude = zeta.abs();
    let sign = if zeta < T::zero() { -one } else { one };
    // For |ζ| beyond 1/ε, t = 1 / (2|ζ|) (not 1 / (|ζ| + |ζ|), which
    // overflows to a zero t near the top of the range).
    let t = if magnitude > one / epsilon::<T>() {
        sign * (constant::<T>(0.5) / magnitude)
    } else {
        sign / (magnitude + (one + zeta * zeta).sqrt())
    };
    if t == T::zero() {
        // A rotation by an angle below the smallest subnormal: the columns
        // are orthogonal to the precision of T.
        return false;
    }
    let c = one / (one + t * t).sqrt();
    let s = c * t;
    for r in 0..n {
        let (a, b) = (columns[(r, p)], columns[(r, q)]);
        columns[(r, p)] = c * a - s * b;
        columns[(r, q)] = s * a + c * b;
    }
    for r in 0..m {
        let (a, b) = (left[(r, p)], left[(r, q)]);
        left[(r, p)] = c * a - s * b;
        left[(r, q)] = s * a + c * b;
    }
    true
}

/// ζ = (‖b‖² − ‖a‖²) / (2 a·b) of columns a = `p` and b = `q` of
/// `columns`, or `None` where they need no rotation: orthogonal to
/// `orthogonal`, one of them `negligible`, or norms too far apart for T.
#[inline(always)]
fn rotation_zeta<T: Real, R: Dim, C: Dim>(
    columns: &OMatrix<T, C, R>,
    p: usize,
    q: usize,
    orthogonal: T,
    negligible: T,
) -> Option<T>
where
    DefaultAllocator: Allocator<C, R>,
{
    let one = T::one();
    let n = columns.nrows();
    let (mut alpha, mut beta, mut gamma) = (T::zero(), T::zero(), T::zero());
    for r in 0..n {
        let (a, b) = (columns[(r, p)], columns[(r, q)]);
        alpha += a * a;
        beta += b * b;
        gamma += a * b;
    }
    // ζ = (‖b‖² − ‖a‖²) / (2 a·b) = (ρ − 1/ρ) / (2 cos), ρ = ‖b‖ / ‖a‖.
    // Squares of this size are normal numbers with room to spare.
    let normal_squares = smallest_normal::<T>() / epsilon::<T>();
    let zeta = if alpha >= normal_squares && beta >= normal_squares {
        let (norm_p, norm_q) = (alpha.sqrt(), beta.sqrt());
        if gamma.abs() <= orthogonal * norm_p * norm_q {
            return None;
        }
        (beta - alpha) / (gamma + gamma)
    } else {
        // A column so small that its squares underflow (entries below
        // ~1e-154 in f64): the same quantities from the columns scaled by
        // their largest entries.
        let (column_p, column_q) = (
            column_slice(columns.as_slice(), n, p),
            column_slice(columns.as_slice(), n, q),
        );
        let (scale_p, scale_q) = (column_amax(column_p), column_amax(column_q));
        let (norm_p, norm_q) = (
            scaled_norm(column_p) / scale_p,
            scaled_norm(column_q) / scale_q,
        );
        if norm_p * scale_p <= negligible || norm_q * scale_q <= negligible {
            return None;
        }
        let mut dot = T::zero();
        for r in 0..n {
            dot += (columns[(r, p)] / scale_p) * (columns[(r, q)] / scale_q);
        }
        let cosine = dot / (norm_p * norm_q);
        if cosine.abs() <= orthogonal {
            return None;
        }
        let ratio = (norm_q * scale_q) / (norm_p * scale_p);
        (ratio - one / ratio) / (cosine + cosine)
    };
    if !zeta.is_finite() {
        // The columns differ in norm by more than the range of T: the
        // rotation that orthogonalizes them is the identity in T.
        return None;
    }
    Some(zeta)
}

/// `vector` = scale · scaled, scale a power of two (exact) and the scaled
/// vector's largest entry in [1, 2), so sums of its products with unit
/// vectors cannot overflow; scale 1 for a zero or non-finite vector.
pub(crate) fn scaled<T: Real, D: Dim>(vector: &OVector<T, D>) -> (T, OVector<T, D>)
where
    DefaultAllocator: Allocator<D>,
{
    let largest = column_amax(vector.as_slice());
    if largest == T::zero() || !largest.is_finite() {
        return (T::one(), vector.clone());
    }
    let scale = power_of_two_below(largest);
    (scale, vector / scale)
}

/// `vector` if every entry is finite; else the first that is not, as
/// [`JacobianError::NotRepresentable`].
pub(crate) fn check_representable<T: Real, D: Dim>(
    name: &'static str,
    vector: &OVector<T, D>,
) -> Result<OVector<T, D>, JacobianError>
where
    DefaultAllocator: Allocator<D>,
{
    match vector.iter().position(|value| !value.is_finite()) {
        Some(index) => Err(JacobianError::NotRepresentable { name, index }),
        None => Ok(vector.clone()),
    }
}

/// The largest |entry| of `values` (0 for none).
fn column_amax<T: Real>(values: &[T]) -> T {
    values
        .iter()
        .fold(T::zero(), |largest, value| largest.max(value.abs()))
}

/// ‖values‖ without overflow or underflow in the squares: scaled by the
/// largest |entry| first.
fn scaled_norm<T: Real>(values: &[T]) -> T {
    let largest = column_amax(values);
    if largest == T::zero() {
        return largest;
    }
    let sum = values.iter().fold(T::zero(), |sum, &value| {
        sum + (value / largest) * (value / largest)
    });
    sum.sqrt() * largest
}

/// Σ a_i b_i, summed in order from zero (nalgebra's `dot` for vectors of
/// fewer than 8 entries, other than 4, sums in the same order), over the
/// shorter of the two.
fn dot<T: Real>(a: &[T], b: &[T]) -> T {
    a.iter().zip(b).fold(T::zero(), |sum, (&x, &y)| sum + x * y)
}

/// Column `j` of the column-major `data` of a matrix with `rows` rows;
/// empty where there is none. Never panics (nor do the helpers below):
/// `solve_ik`, inside the firmware's no-panic link proof, runs the SVD.
fn column_slice<T>(data: &[T], rows: usize, j: usize) -> &[T] {
    let start = j.saturating_mul(rows);
    data.get(start..start.saturating_add(rows))
        .unwrap_or_default()
}

/// [`column_slice`], mutable.
fn column_slice_mut<T>(data: &mut [T], rows: usize, j: usize) -> &mut [T] {
    let start = j.saturating_mul(rows);
    data.get_mut(start..start.saturating_add(rows))
        .unwrap_or_default()
}

/// Swaps columns `a` and `b` of the column-major `data` of a matrix with
/// `rows` rows (a vector: `rows` 1); entries that do not exist are left.
fn swap_columns<T>(data: &mut [T], rows: usize, a: usize, b: usize) {
    for r in 0..rows {
        let x = a.saturating_mul(rows).saturating_add(r);
        let y = b.saturating_mul(rows).saturating_add(r);
        if x < data.len() && y < data.len() {
            data.swap(x, y);
        }
    }
}

/// The index of the largest of `values[from..]` (the first of equals;
/// `from` itself if that is empty or NaN wins nothing).
fn index_of_largest<T: Real>(values: &[T], from: usize) -> usize {
    let mut largest = from;
    let mut best = values.get(from).copied();
    for (j, &value) in values.iter().enumerate().skip(from.saturating_add(1)) {
        if best.is_some_and(|best| value > best) {
            largest = j;
            best = Some(value);
        }
    }
    largest
}

/// The largest power of two ≤ `value` (> 0, finite), so that dividing by
/// it is exact; `value` itself if it is 0.
fn power_of_two_below<T: Real>(value: T) -> T {
    let value = to_f64(value);
    if value <= 0.0 {
        return constant(value);
    }
    let bits = value.to_bits();
    let power = if bits >> 52 == 0 {
        // Subnormal: the highest set bit of the significand.
        f64::from_bits(1 << (63 - bits.leading_zeros()))
    } else {
        f64::from_bits(bits & 0x7ff0_0000_0000_0000)
    };
    constant(power)
}

/// The smallest positive normal number of `T`.
fn smallest_normal<T: Real>() -> T {
    if is_double_precision::<T>() {
        constant(f64::MIN_POSITIVE)
    } else {
        constant(f64::from(f32::MIN_POSITIVE))
    }
}

/// The first entry of `vector` that is NaN or infinite, as an error.
pub(crate) fn check_finite_input<T: Real, D: Dim, S: RawStorage<T, D>>(
    name: &'static str,
    vector: &Matrix<T, D, U1, S>,
) -> Result<(), JacobianError> {
    match vector.iter().position(|value| !value.is_finite()) {
        Some(index) => Err(JacobianError::NotFiniteInput {
            name,
            index,
            value: to_f64(vector[index]),
        }),
        None => Ok(()),
    }
}

/// The directions the tool cannot move in, from
/// [`JacobianSvd::lost_directions`]: left singular vectors, smallest
/// singular value last.
///
/// # Example
///
/// ```
/// use screwgen::JacobianSvd;
/// use screwgen::nalgebra::Matrix2;
///
/// let svd = JacobianSvd::new(&Matrix2::new(1.0, 0.0, 0.0, 0.0))?;
/// assert_eq!(svd.lost_directions(1e-12).count(), 1);
/// # Ok::<(), screwgen::JacobianError>(())
/// ```
pub type LostDirections<'a, T, const M: usize, const N: usize> =
    LostDirectionsOf<'a, T, Const<M>, Const<N>>;

/// The directions the tool cannot move in, from
/// [`DynJacobianSvd::lost_directions`](JacobianSvdOf::lost_directions):
/// `DVector`s, smallest singular value last (feature `std`).
///
/// # Example
///
/// ```
/// use screwgen::{DynJacobianSvd, DynLostDirections};
/// use screwgen::nalgebra::DMatrix;
///
/// let svd = DynJacobianSvd::new(&DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 0.0]))?;
/// let lost: DynLostDirections<'_, f64> = svd.lost_directions(1e-12);
/// assert_eq!(lost.count(), 1);
/// # Ok::<(), screwgen::JacobianError>(())
/// ```
#[cfg(feature = "std")]
pub type DynLostDirections<'a, T> = LostDirectionsOf<'a, T, Dyn, Dyn>;

/// [`LostDirections`] for a [`JacobianSvdOf`] of any dimensions (a
/// [`DynJacobianSvd`]'s yields `DVector`s).
///
/// # Example
///
/// ```
/// use screwgen::DynJacobianSvd;
/// use screwgen::nalgebra::DMatrix;
///
/// let svd = DynJacobianSvd::new(&DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 0.0]))?;
/// let lost: Vec<_> = svd.lost_directions(1e-12).collect();
/// assert_eq!(lost.len(), 1);
/// assert_eq!(lost[0].abs().as_slice(), &[0.0, 1.0]);
/// # Ok::<(), screwgen::JacobianError>(())
/// ```
#[derive(Clone, Debug)]
pub struct LostDirectionsOf<'a, T: Real, R: Dim, C: Dim>
where
    DefaultAllocator: Allocator<R> + Allocator<R, R> + Allocator<C, R>,
{
    svd: &'a JacobianSvdOf<T, R, C>,
    next: usize,
}

impl<T: Real, R: Dim, C: Dim> Iterator for LostDirectionsOf<'_, T, R, C>
where
    DefaultAllocator: Allocator<R> + Allocator<R, R> + Allocator<C, R>,
{
    type Item = OVector<T, R>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.next < self.svd.left.nrows() {
            self.next += 1;
            Some(self.svd.left.column(self.next - 1).into_owned())
        } else {
            None
        }
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let rows = self.svd.left.nrows();
        let left = rows - self.next.min(rows);
        (left, Some(left))
    }
}

impl<T: Real, R: Dim, C: Dim> ExactSizeIterator for LostDirectionsOf<'_, T, R, C> where
    DefaultAllocator: Allocator<R> + Allocator<R, R> + Allocator<C, R>
{
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::Rng;
    use nalgebra::{Matrix2, Matrix6, SMatrix, SVector};

    fn random<const M: usize, const N: usize>(rng: &mut Rng) -> SMatrix<f64, M, N> {
        SMatrix::from_fn(|_, _| rng.uniform(-1.0, 1.0))
    }

    /// J = U Σ Vᵀ, U orthogonal, V's first min(M, N) columns orthonormal,
    /// σ sorted: the defining properties, checked on random matrices.
    fn check_decomposition<const M: usize, const N: usize>(jacobian: &SMatrix<f64, M, N>) {
        let svd = JacobianSvd::new(jacobian).unwrap();
        let sigma = SMatrix::<f64, M, M>::from_diagonal(svd.singular_values());
        let product =
            svd.left_singular_vectors() * sigma * svd.right_singular_vectors().transpose();
        assert!(
            (product - jacobian).amax() < 1e-13,
            "{product} vs {jacobian}"
        );
        let u = svd.left_singular_vectors();
        assert!((u.transpose() * u - SMatrix::<f64, M, M>::identity()).amax() < 1e-13);
        let k = M.min(N);
        let v = svd.right_singular_vectors();
        for i in 0..k {
            for j in 0..k {
                let expected = if i == j { 1.0 } else { 0.0 };
                assert!((v.column(i).dot(&v.column(j)) - expected).abs() < 1e-12);
            }
        }
        for i in 1..M {
            assert!(svd.singular_values()[i] <= svd.singular_values()[i - 1]);
        }
    }

    #[test]
    fn decomposes_random_matrices_of_every_shape() {
        let mut rng = Rng::new(7);
        for _ in 0..50 {
            check_decomposition(&random::<6, 6>(&mut rng));
            check_decomposition(&random::<6, 7>(&mut rng));
            check_decomposition(&random::<6, 2>(&mut rng));
            check_decomposition(&random::<3, 7>(&mut rng));
            check_decomposition(&random::<2, 2>(&mut rng));
        }
    }

    #[test]
    fn agrees_with_nalgebra_golub_kahan() {
        // nalgebra's bidiagonalization + QR SVD is an independent algorithm.
        let mut rng = Rng::new(11);
        for _ in 0..50 {
            let jacobian = random::<6, 6>(&mut rng);
            let ours = JacobianSvd::new(&jacobian).unwrap();
            let theirs = jacobian.svd(false, false);
            let mut expected = theirs.singular_values;
            expected
                .as_mut_slice()
                .sort_by(|a, b| b.partial_cmp(a).unwrap());
            assert!((ours.singular_values() - expected).amax() < 1e-13);
            let wide = random::<6, 7>(&mut rng);
            let mut expected = wide.svd(false, false).singular_values;
            expected
                .as_mut_slice()
                .sort_by(|a, b| b.partial_cmp(a).unwrap());
            assert!((JacobianSvd::new(&wide).unwrap().singular_values() - expected).amax() < 1e-13);
        }
    }

    #[test]
    fn rank_deficient_matrices_have_zero_singular_values() {
        let mut rng = Rng::new(3);
        for _ in 0..20 {
            // A 6 x 6 matrix of rank 4: product of 6 x 4 and 4 x 6.
            let a = random::<6, 4>(&mut rng);
            let b = random::<4, 6>(&mut rng);
            let svd = JacobianSvd::new(&(a * b)).unwrap();
            assert_eq!(svd.rank(svd.default_tolerance() * 10.0), 4);
            let lost: Vec<_> = svd.lost_directions(1e-12).collect();
            assert_eq!(lost.len(), 2);
            // The lost directions are orthogonal to the range of J.
            for u in &lost {
                assert!((u.transpose() * a * b).amax() < 1e-12);
            }
        }
    }

    #[test]
    fn small_singular_values_keep_relative_accuracy() {
        // diag(1, 1e-12) rotated: Jacobi gets 1e-12 to many digits.
        let rotation = Matrix2::<f64>::new(0.6, -0.8, 0.8, 0.6);
        let jacobian = rotation * Matrix2::new(1.0, 0.0, 0.0, 1e-12) * rotation.transpose();
        let svd = JacobianSvd::new(&jacobian).unwrap();
        assert!((svd.smallest_singular_value() / 1e-12 - 1.0).abs() < 1e-3);
    }

    #[test]
    fn zero_and_extreme_matrices() {
        let svd = JacobianSvd::new(&Matrix6::<f64>::zeros()).unwrap();
        assert_eq!(svd.rank(0.0), 0);
        assert_eq!(svd.lost_directions(0.0).count(), 6);
        assert_eq!(svd.condition_number(), f64::INFINITY);
        let huge = Matrix2::new(1e300, 0.0, 0.0, 1e299);
        let svd = JacobianSvd::new(&huge).unwrap();
        assert_eq!(svd.singular_values().as_slice(), &[1e300, 1e299]);
        let tiny = Matrix2::new(1e-300, 1e-300, 0.0, 1e-300);
        check_decomposition(&tiny);
    }

    /// ‖row i of (U Σ Vᵀ − J)‖ relative to ‖row i of J‖, the largest over i:
    /// the one-sided Jacobi guarantee for a matrix with graded rows.
    fn row_wise_error<const M: usize, const N: usize>(
        jacobian: &SMatrix<f64, M, N>,
        svd: &JacobianSvd<f64, M, N>,
    ) -> f64 {
        // Products in a scaled copy: Σ itself may be near the overflow.
        let mut worst: f64 = 0.0;
        for i in 0..M {
            let row_scale = jacobian.row(i).amax();
            let mut row = jacobian.row(i) / -row_scale;
            for k in 0..M.min(N) {
                let weight = svd.left_singular_vectors()[(i, k)] * svd.singular_values()[k];
                row += svd.right_singular_vectors().column(k).transpose() * (weight / row_scale);
            }
            worst = worst.max(row.norm());
        }
        worst
    }

    /// Issue 14, item 4: the entries were scaled to at most 1 and then
    /// squared, so columns below ~1e-154 of the largest lost digits
    /// (diag(1e160, 1, …) gave σ = 0.99999443) and a rank-one 1e300 matrix
    /// had NaN manipulability.
    #[test]
    fn extreme_scales_keep_relative_accuracy() {
        let mut diagonal = Matrix6::<f64>::identity();
        diagonal[(0, 0)] = 1e160;
        let svd = JacobianSvd::new(&diagonal).unwrap();
        assert_eq!(svd.largest_singular_value(), 1e160);
        for i in 1..6 {
            assert!((svd.singular_values()[i] - 1.0).abs() <= 4.0 * f64::EPSILON);
        }
        for scale in [1e-300, 1e-200, 1e300, 1e-310] {
            let svd = JacobianSvd::new(&(Matrix6::<f64>::identity() * scale)).unwrap();
            for i in 0..6 {
                assert!(
                    (svd.singular_values()[i] / scale - 1.0).abs() <= 4.0 * f64::EPSILON,
                    "{scale:e}: {}",
                    svd.singular_values()[i]
                );
            }
        }
        // Random matrices scaled by 1e±300 against nalgebra's SVD of the
        // unscaled matrix (an independent algorithm, accurate at scale 1).
        let mut rng = Rng::new(13);
        for _ in 0..20 {
            let a = random::<6, 6>(&mut rng);
            let mut expected = a.svd(false, false).singular_values;
            expected
                .as_mut_slice()
                .sort_by(|a, b| b.partial_cmp(a).unwrap());
            for scale in [1e300, 1e-300] {
                let svd = JacobianSvd::new(&(a * scale)).unwrap();
                for i in 0..6 {
                    let relative = svd.singular_values()[i] / scale / expected[i] - 1.0;
                    assert!(relative.abs() < 1e-12, "{scale:e}: {relative:e}");
                }
            }
        }
        // A rank-one matrix of 1e300: one σ, the rest exactly 0.
        let u = SVector::<f64, 6>::from_fn(|i, _| 1.0 + i as f64 * 0.1);
        let v = SVector::<f64, 6>::from_fn(|i, _| 1.0 - i as f64 * 0.1);
        let rank_one = u * v.transpose() * 1e300;
        let svd = JacobianSvd::new(&rank_one).unwrap();
        // Its other σ are rounding noise, ~1e284: their product overflows,
        // but it is not ∞ · 0.
        assert!(!svd.manipulability().is_nan());
        let sigma = u.norm() * v.norm();
        assert!((svd.largest_singular_value() / 1e300 / sigma - 1.0).abs() < 1e-14);
        assert_eq!(svd.rank(svd.default_tolerance()), 1);
        // Partial products stay in range when the answer does ...
        let spread = Matrix6::from_diagonal(&SVector::<f64, 6>::from([
            1e160, 1e-140, 1e160, 1e-140, 1e160, 1e-140,
        ]));
        let relative = JacobianSvd::new(&spread).unwrap().manipulability() / 1e60 - 1.0;
        assert!(relative.abs() < 1e-14, "{relative:e}");
        // A σ beyond the range is an error, not ∞ (found by the fuzzer).
        let error = JacobianSvd::new(&Matrix2::new(1.5e308, 1.5e308, 0.0, 1.0)).unwrap_err();
        assert_eq!(
            error,
            JacobianError::NotRepresentable {
                name: "singular value",
                index: 0
            }
        );
        // Rows in the subnormal range relative to the largest count as zero
        // (found by the `svd` fuzz target: their V columns were not unit).
        let svd = JacobianSvd::new(&Matrix2::new(1.0, 0.0, 1e-320, 3e-321)).unwrap();
        assert_eq!(svd.singular_values().as_slice(), &[1.0, 0.0]);
        assert_eq!(svd.right_singular_vectors().column(1).amax(), 0.0);
        // ... and a zero singular value gives 0, not ∞ · 0 = NaN.
        let singular = Matrix6::from_diagonal(&SVector::from([1e300, 1e300, 1e300, 1.0, 0.0, 1.0]));
        assert_eq!(JacobianSvd::new(&singular).unwrap().manipulability(), 0.0);
    }

    /// Rows graded from 1e150 to 1e-150 (D A with A well conditioned): the
    /// singular values, 300 orders of magnitude apart, multiply to
    /// |det D| |det A| (nalgebra's LU determinant of A, an independent
    /// oracle), and each row of J is reconstructed to its own scale.
    #[test]
    fn graded_rows_keep_relative_accuracy() {
        let mut rng = Rng::new(17);
        let grades = [1e150, 1e90, 1e30, 1e-30, 1e-90, 1e-150];
        for _ in 0..20 {
            let a = random::<6, 6>(&mut rng) + Matrix6::identity() * 3.0;
            let jacobian = Matrix6::from_fn(|i, j| a[(i, j)] * grades[i]);
            let svd = JacobianSvd::new(&jacobian).unwrap();
            let u = svd.left_singular_vectors();
            let v = svd.right_singular_vectors();
            assert!((u.transpose() * u - Matrix6::identity()).amax() < 1e-14);
            assert!((v.transpose() * v - Matrix6::identity()).amax() < 1e-14);
            // Π d_i = 1: the determinant is det A's.
            let relative = svd.manipulability() / a.determinant().abs() - 1.0;
            assert!(relative.abs() < 1e-12, "{relative:e}");
            assert!(row_wise_error(&jacobian, &svd) < 1e-13);
            let smallest = svd.smallest_singular_value();
            assert!(smallest > 1e-151 && smallest < 1e-148, "{smallest:e}");
        }
    }

    /// Found by the `solve` fuzz target: a row of 1e-306 against one of 1:
    /// the rotation's ζ was near the top of the range, |ζ| + |ζ| overflowed,
    /// t came out 0 and the same no-op rotation repeated for 64 sweeps
    /// (`NoConvergence` on finite input).
    #[test]
    fn rotations_near_the_ends_of_the_range_converge() {
        let mut jacobian = Matrix6::<f64>::zeros();
        jacobian[(0, 0)] = 0.5;
        for column in 2..6 {
            jacobian[(0, column)] = 0.000_476_792_279_411_764_7;
        }
        jacobian[(1, 0)] = 1.738_175_343_586_802e-307;
        jacobian[(2, 1)] = 4.753_270_571_76e-312;
        jacobian[(3, 3)] = 3.469_887_517_386_4e-310;
        jacobian[(4, 0)] = 3.395_193_265_54e-313;
        jacobian[(4, 5)] = 1.802_266_366_917_034e-306;
        jacobian[(5, 2)] = 4.778_309_726_736_481e-299;
        let svd = JacobianSvd::new(&jacobian).unwrap();
        let u = svd.left_singular_vectors();
        assert!((u.transpose() * u - Matrix6::identity()).amax() < 1e-14);
        // Row by row: the tiny rows are reconstructed to their own scale
        // where they are normal numbers.
        let product = u
            * Matrix6::from_diagonal(svd.singular_values())
            * svd.right_singular_vectors().transpose();
        assert!((product - jacobian).amax() < 1e-16);
        // Row 6 against row 1 (cos ≈ 9.5e-4): σ_2 = 4.778e-299 · sin, to
        // relative accuracy.
        let row = jacobian.row(0);
        let cosine = row[2] / row.norm();
        let expected = 4.778_309_726_736_481e-299 * (1.0 - cosine * cosine).sqrt();
        assert!((svd.singular_values()[1] / expected - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_slice_helpers_do_not_panic_out_of_range() {
        // A 2 x 3 matrix, column-major.
        let mut data = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        assert_eq!(column_slice(&data, 2, 1), &[3.0, 4.0]);
        assert!(column_slice(&data, 2, 3).is_empty());
        assert!(column_slice(&data, usize::MAX, 2).is_empty());
        assert!(column_slice(&data, 0, 0).is_empty());
        assert!(column_slice_mut(&mut data, 2, 5).is_empty());
        swap_columns(&mut data, 2, 0, 2);
        assert_eq!(data, [5.0, 6.0, 3.0, 4.0, 1.0, 2.0]);
        // A column that does not exist: nothing moves.
        swap_columns(&mut data, 2, 0, 7);
        swap_columns(&mut data, usize::MAX, 0, 1);
        assert_eq!(data, [5.0, 6.0, 3.0, 4.0, 1.0, 2.0]);
        assert_eq!(index_of_largest(&data, 0), 1);
        assert_eq!(index_of_largest(&data, 2), 3);
        assert_eq!(index_of_largest(&data, 9), 9);
        // The first of equals, and NaN never wins.
        assert_eq!(index_of_largest(&[1.0, 3.0, 3.0], 0), 1);
        assert_eq!(index_of_largest(&[1.0, f64::NAN, 2.0], 0), 2);
        assert_eq!(dot(&[1.0, 2.0, 3.0], &[4.0, 5.0]), 14.0);
    }

    #[test]
    fn solve_truncated_is_the_pseudo_inverse() {
        // Against V Σ⁺ Uᵀ b built by nalgebra's products.
        let mut rng = Rng::new(11);
        for _ in 0..20 {
            let jacobian = random::<6, 7>(&mut rng);
            let svd = JacobianSvd::new(&jacobian).unwrap();
            let b = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
            let inverse =
                SMatrix::<f64, 6, 6>::from_diagonal(&svd.singular_values().map(|s| 1.0 / s));
            let expected = svd.right_singular_vectors()
                * inverse
                * svd.left_singular_vectors().transpose()
                * b;
            let x = svd.solve_truncated(&b, svd.default_tolerance());
            assert!((x - expected).amax() < 1e-12, "{x} {expected}");
        }
    }

    #[test]
    fn non_finite_entries_are_errors_not_loops() {
        let mut jacobian = Matrix6::<f64>::identity();
        jacobian[(2, 4)] = f64::NAN;
        let error = JacobianSvd::new(&jacobian).unwrap_err();
        assert!(matches!(
            error,
            JacobianError::NotFinite {
                row: 2,
                column: 4,
                ..
            }
        ));
        assert_eq!(
            error.to_string(),
            "jacobian entry (2, 4) must be finite, found NaN"
        );
        let svd = JacobianSvd::new(&Matrix6::<f64>::identity()).unwrap();
        let mut b = SVector::<f64, 6>::zeros();
        b[3] = f64::INFINITY;
        assert_eq!(
            svd.solve(&b, 0.0).unwrap_err().to_string(),
            "twist entry 3 must be finite, found inf"
        );
        // A NaN tolerance is refused, not taken as "regular".
        assert!(svd.solve(&SVector::zeros(), f64::NAN).is_err());
    }

    #[test]
    fn works_in_f32() {
        let jacobian = nalgebra::Matrix2::<f32>::new(3.0, 0.0, 0.0, 4.0);
        let svd = JacobianSvd::new(&jacobian).unwrap();
        assert_eq!(svd.singular_values().as_slice(), &[4.0f32, 3.0]);
    }
}
