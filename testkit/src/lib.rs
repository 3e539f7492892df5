//! The workspace's test kit: what the unit tests, integration tests,
//! benchmarks and examples of every crate share, instead of a copy each.
//!
//! - [`Rng`]: seeded random numbers (xoshiro256++), so every run checks the
//!   same inputs: uniform numbers, unit vectors, configurations within
//!   ranges or joint limits;
//! - [`assert_close`] and [`assert_relative`]: the tolerance asserts, over
//!   slices, arrays, vectors and (with `nalgebra`) matrices;
//! - `se3` (with the `nalgebra` feature): rigid-body oracles written from the
//!   definitions, independent of screwgen's own mathematics.
//!
//! The kit depends on no screwgen crate, so the runtime's own unit tests
//! use it too (a helper that needs screwgen's types lives beside its
//! tests). It is not published.
//!
//! ```
//! use screwgen_testkit::{assert_close, Rng};
//!
//! let mut rng = Rng::new(7);
//! let theta: [f64; 3] = rng.array(-1.0, 1.0);
//! assert!(theta.iter().all(|x| (-1.0..1.0).contains(x)));
//! assert_eq!(Rng::new(7).array::<3>(-1.0, 1.0), theta);
//! assert_close(&theta, &theta.map(|x| x + 1e-13), 1e-12, "theta");
//! ```
#![forbid(unsafe_code)]

mod rng;

pub use rng::Rng;

#[cfg(feature = "nalgebra")]
pub mod se3;

#[cfg(feature = "nalgebra")]
impl Rng {
    /// A vector uniform in the cube [−scale, scale)³.
    pub fn vector3(&mut self, scale: f64) -> nalgebra::Vector3<f64> {
        self.array::<3>(-scale, scale).into()
    }

    /// A rotation from a random unit quaternion (nalgebra's conversion).
    pub fn rotation(&mut self) -> nalgebra::Matrix3<f64> {
        loop {
            let [w, i, j, k] = self.array(-1.0, 1.0);
            let q = nalgebra::Quaternion::new(w, i, j, k);
            if q.norm() > 0.1 {
                return nalgebra::UnitQuaternion::from_quaternion(q)
                    .to_rotation_matrix()
                    .into_inner();
            }
        }
    }
}

/// Numbers an assert compares entry by entry: slices, arrays, `Vec`s and
/// (with `nalgebra`) matrices, in their storage order.
pub trait Floats {
    /// The entries.
    fn floats(&self) -> &[f64];
}

impl Floats for [f64] {
    fn floats(&self) -> &[f64] {
        self
    }
}

impl<const N: usize> Floats for [f64; N] {
    fn floats(&self) -> &[f64] {
        self
    }
}

impl Floats for Vec<f64> {
    fn floats(&self) -> &[f64] {
        self
    }
}

impl Floats for f64 {
    fn floats(&self) -> &[f64] {
        core::slice::from_ref(self)
    }
}

#[cfg(feature = "nalgebra")]
impl<R, C, S> Floats for nalgebra::Matrix<f64, R, C, S>
where
    R: nalgebra::Dim,
    C: nalgebra::Dim,
    S: nalgebra::RawStorage<f64, R, C> + nalgebra::IsContiguous,
{
    fn floats(&self) -> &[f64] {
        self.as_slice()
    }
}

/// The largest |a_i − b_i| (infinite if the lengths differ, NaN if an
/// entry is NaN).
///
/// ```
/// assert_eq!(screwgen_testkit::max_abs_diff(&[1.0, 2.0], &[1.5, 2.0]), 0.5);
/// ```
pub fn max_abs_diff<A: Floats + ?Sized, B: Floats + ?Sized>(a: &A, b: &B) -> f64 {
    let (a, b) = (a.floats(), b.floats());
    if a.len() != b.len() {
        return f64::INFINITY;
    }
    a.iter().zip(b).fold(0.0, |worst: f64, (x, y)| {
        let error = (x - y).abs();
        if error.is_nan() || worst.is_nan() {
            f64::NAN
        } else {
            worst.max(error)
        }
    })
}

/// Asserts every |actual_i − expected_i| ≤ `tolerance` (and equal
/// lengths), naming `what` and printing both.
///
/// ```should_panic
/// screwgen_testkit::assert_close(&[1.0], &[1.1], 1e-3, "x");
/// ```
#[track_caller]
pub fn assert_close<A, B>(actual: &A, expected: &B, tolerance: f64, what: &str)
where
    A: Floats + core::fmt::Debug + ?Sized,
    B: Floats + core::fmt::Debug + ?Sized,
{
    let error = max_abs_diff(actual, expected);
    assert!(
        error <= tolerance,
        "{what}: max |difference| {error:e} > {tolerance:e}\nactual: {actual:?}\nexpected: {expected:?}"
    );
}

/// [`assert_close`] with the tolerance relative to the expected values'
/// size: every |actual_i − expected_i| ≤ `tolerance` · max(1, max_i
/// |expected_i|).
///
/// ```
/// screwgen_testkit::assert_relative(&[1e6 + 1e-7], &[1e6], 1e-12, "x");
/// ```
#[track_caller]
pub fn assert_relative<A, B>(actual: &A, expected: &B, tolerance: f64, what: &str)
where
    A: Floats + core::fmt::Debug + ?Sized,
    B: Floats + core::fmt::Debug + ?Sized,
{
    let scale = expected.floats().iter().fold(1.0f64, |s, x| s.max(x.abs()));
    assert_close(actual, expected, tolerance * scale, what);
}

/// |a − b| in units in the last place of `b`.
///
/// ```
/// assert_eq!(screwgen_testkit::ulps(1.0 + f64::EPSILON, 1.0), 1.0);
/// ```
pub fn ulps(a: f64, b: f64) -> f64 {
    if a == b {
        return 0.0;
    }
    let ulp = f64::from_bits(b.abs().to_bits() + 1) - b.abs();
    ((a - b) / ulp).abs()
}

/// a − b for two angles, modulo 2π: within [−π, π], so a revolute joint's
/// solution and its source compare equal a turn apart.
///
/// ```
/// let d = screwgen_testkit::angle_difference(3.1, -3.1);
/// assert!((d - (6.2 - core::f64::consts::TAU)).abs() < 1e-12);
/// ```
pub fn angle_difference(a: f64, b: f64) -> f64 {
    let turn = core::f64::consts::TAU;
    (a - b) - turn * ((a - b) / turn).round()
}
