//! `JacobianSvd` on arbitrary finite and non-finite matrices of three
//! shapes. Finite input decomposes (or says a σ is out of range), to sorted non-negative finite σ,
//! orthogonal U, orthonormal V columns, and J = U Σ Vᵀ to rounding (relative
//! to the largest entry); non-finite input is an error naming an entry.

use screwgen::nalgebra::SMatrix;
use screwgen::{JacobianError, JacobianSvd};

fn check<const M: usize, const N: usize>(entries: &[f64]) {
    let jacobian = SMatrix::<f64, M, N>::from_fn(|i, j| entries[(i * N + j) % entries.len()]);
    let result = JacobianSvd::new(&jacobian);
    if jacobian.iter().any(|value| !value.is_finite()) {
        assert!(
            matches!(result, Err(JacobianError::NotFinite { .. })),
            "{result:?}"
        );
        return;
    }
    if let Err(JacobianError::NotRepresentable { .. }) = result {
        // A σ beyond the range: it must be, by the largest row norm.
        let largest_row = (0..M)
            .map(|i| (jacobian.row(i) / jacobian.amax()).norm())
            .fold(0.0, f64::max);
        assert!(largest_row * jacobian.amax() > 1e307, "{jacobian}");
        return;
    }
    let svd = result.expect("finite input decomposes");
    let sigma = svd.singular_values();
    for i in 0..M {
        assert!(sigma[i].is_finite() && sigma[i] >= 0.0, "{sigma}");
        if i > 0 {
            assert!(sigma[i] <= sigma[i - 1], "not sorted: {sigma}");
        }
    }
    assert!(!svd.manipulability().is_nan());
    let u = svd.left_singular_vectors();
    let orthogonality = (u.transpose() * u - SMatrix::<f64, M, M>::identity()).amax();
    assert!(
        orthogonality < 1e-12,
        "U is not orthogonal: {orthogonality:e}"
    );
    let scale = jacobian.amax();
    if scale == 0.0 {
        return;
    }
    // J / s = U (Σ / s) Vᵀ, in range whatever the scale.
    let scaled = SMatrix::<f64, M, M>::from_diagonal(&(sigma / scale));
    let product = u * scaled * svd.right_singular_vectors().transpose();
    let error = (product - jacobian / scale).amax();
    // σ in the subnormal range (a matrix of subnormals) carry only their
    // absolute precision, 2⁻¹⁰⁷⁴.
    let allowed = 1e-12 + 16.0 * f64::from_bits(1) / scale;
    assert!(error < allowed, "J = U Σ Vᵀ to {error:e}");
    let v = svd.right_singular_vectors();
    for i in 0..M.min(N) {
        if sigma[i] > 0.0 {
            assert!((v.column(i).norm() - 1.0).abs() < 1e-12);
        }
    }
}

/// The target's body: libFuzzer's input bytes.
pub fn run(data: &[u8]) {
    let entries: Vec<f64> = data
        .chunks_exact(8)
        .map(|bytes| f64::from_le_bytes(bytes.try_into().unwrap()))
        .collect();
    if entries.is_empty() {
        return;
    }
    check::<6, 6>(&entries);
    check::<6, 7>(&entries);
    check::<3, 2>(&entries);
}
