//! Solving M x = b for a symmetric positive definite M by its Cholesky
//! factorization M = L Lᵀ, with a pivot test instead of NaN.

use crate::dynamics::error::DynamicsError;
use crate::scalar::real::{epsilon, Real};

/// x = M⁻¹ b in place of `rhs`, factoring `matrix` (n × n, column-major,
/// n = `rhs.len()`; overwritten with L in its lower triangle).
///
/// Pivot k is d_k = M_kk − Σ_{p<k} L_kp². It must exceed
/// 4 n ε max_i M_ii (ε the scalar's machine epsilon): a smaller one is
/// rounding of a zero, a joint that moves no mass.
///
/// # Errors
///
/// [`DynamicsError::SingularMassMatrix`] at the first pivot that does not
/// (NaN included).
pub(crate) fn cholesky_solve<T: Real>(
    matrix: &mut [T],
    rhs: &mut [T],
) -> Result<(), DynamicsError> {
    let n = rhs.len();
    let at = |i: usize, j: usize| i + n * j;
    let largest = (0..n).fold(T::zero(), |m, k| m.max(matrix[at(k, k)]));
    let threshold = epsilon::<T>() * largest * nalgebra::convert::<f64, T>(4.0 * n as f64);
    for k in 0..n {
        let mut pivot = matrix[at(k, k)];
        for p in 0..k {
            pivot -= matrix[at(k, p)] * matrix[at(k, p)];
        }
        // NaN compares as nothing: refused too.
        if pivot.partial_cmp(&threshold) != Some(core::cmp::Ordering::Greater) {
            return Err(DynamicsError::SingularMassMatrix { index: k });
        }
        let diagonal = pivot.sqrt();
        matrix[at(k, k)] = diagonal;
        for i in k + 1..n {
            let mut value = matrix[at(i, k)];
            for p in 0..k {
                value -= matrix[at(i, p)] * matrix[at(k, p)];
            }
            matrix[at(i, k)] = value / diagonal;
        }
    }
    // L y = b, then Lᵀ x = y.
    for i in 0..n {
        for p in 0..i {
            let term = matrix[at(i, p)] * rhs[p];
            rhs[i] -= term;
        }
        rhs[i] /= matrix[at(i, i)];
    }
    for i in (0..n).rev() {
        for p in i + 1..n {
            let term = matrix[at(p, i)] * rhs[p];
            rhs[i] -= term;
        }
        rhs[i] /= matrix[at(i, i)];
    }
    Ok(())
}
