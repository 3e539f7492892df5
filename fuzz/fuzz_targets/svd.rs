//! `JacobianSvd` on arbitrary finite and non-finite matrices of three
//! shapes. Finite input decomposes (or says a σ is out of range), to sorted non-negative finite σ,
//! orthogonal U, orthonormal V columns, and J = U Σ Vᵀ to rounding (relative
//! to the largest entry); non-finite input is an error naming an entry.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| screwgen_fuzz::svd::run(data));
