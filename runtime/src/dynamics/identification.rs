//! Identification: which combinations of the inertial parameters the
//! joint torques can reveal (the base parameters).
//!
//! Stack Y over many random (θ, θ̇, θ̈) at the chain's gravity into W.
//! Some columns of W are zero (a parameter that never moves τ) and some
//! are combinations of others (parameters that always appear together).
//! A QR factorization with column pivoting, W Π = Q [R₁ R₂], ranks the
//! columns: the first b (|R_kk| above the tolerance) are independent, and
//! the rest are W₂ = W₁ R₁⁻¹ R₂. So
//!
//! ```text
//! W π = W₁ (π₁ + R₁⁻¹ R₂ π₂) = W₁ β π,     β = [1  R₁⁻¹ R₂] Πᵀ
//! ```
//!
//! and π_B = β π (b values) are the base parameters: the ones a least
//! squares fit of τ = Y_B π_B can determine, Y_B = Y's b kept columns.

use std::vec::Vec;

use nalgebra::{DMatrix, DVector, Vector3};

use crate::chain::serial::dyn_chain::DynChain;
use crate::scalar::real::{constant, Real};

/// A minimal identifiable set of inertial parameters and the map from π:
/// τ = Y π + diag(θ̈) a = Y_B π_B + diag(θ̈) a, with Y_B the `columns` of
/// Y and π_B = `map` · π.
///
/// From [`DynChain::base_parameters`]. The UR5 (`robots/urdf/ur5.urdf`,
/// base_link to tool0, gravity along −z) has **36** base parameters of its
/// 60 (measured: `cargo test -p screwgen-robots --test suite regressor::`).
///
/// # Example
///
/// ```
/// use screwgen::{DynChain, Inertial, Joint, Se3};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// // One hinge about z, gravity along −z: only I_zz (about the axis)
/// // moves τ, and gravity does nothing. One base parameter.
/// let body = Inertial::new(1.0_f64, Vector3::new(0.3, 0.0, 0.0), Matrix3::identity() * 0.01);
/// let hinge = DynChain::new(
///     vec![Joint::revolute(Vector3::z(), Vector3::zeros()).with_inertial(body)],
///     Se3::identity(),
/// )?;
/// let base = hinge.base_parameters(&Vector3::new(0.0, 0.0, -9.81), 20, 1, 1e-9);
/// assert_eq!(base.columns, vec![9]);
/// let pi_b = base.parameters(&hinge.inertial_parameters());
/// assert!((pi_b[0] - (0.01 + 0.09)).abs() < 1e-12);
/// # Ok::<(), screwgen::ChainError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct BaseParameters<T: Real> {
    /// The b columns of Y kept (indices into π, ascending).
    pub columns: Vec<usize>,
    /// β, b × 10 n: π_B = β π; row k belongs to `columns[k]`, with a one
    /// there and the combinations of the dependent columns beside it.
    pub map: DMatrix<T>,
}

impl<T: Real> BaseParameters<T> {
    /// b, the number of base parameters.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// // A vertical slide: only the mass moves τ.
    /// let lift = DynChain::new(vec![Joint::<f64>::prismatic(Vector3::z())], Se3::identity())?;
    /// assert_eq!(lift.base_parameters(&Vector3::new(0.0, 0.0, -9.81), 20, 1, 1e-9).count(), 1);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn count(&self) -> usize {
        self.columns.len()
    }

    /// π_B = β π (b values).
    ///
    /// # Panics
    ///
    /// If π is not 10 n long.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let lift = DynChain::new(vec![Joint::<f64>::prismatic(Vector3::z())], Se3::identity())?;
    /// let base = lift.base_parameters(&Vector3::new(0.0, 0.0, -9.81), 20, 1, 1e-9);
    /// let pi = screwgen::nalgebra::DVector::from_fn(10, |i, _| i as f64 + 2.0);
    /// assert_eq!(base.parameters(&pi)[0], 2.0);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn parameters(&self, pi: &DVector<T>) -> DVector<T> {
        &self.map * pi
    }

    /// Y_B, Y's kept columns (n × b), from the full Y (n × 10 n).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let lift = DynChain::new(vec![Joint::<f64>::prismatic(Vector3::z())], Se3::identity())?;
    /// let g = Vector3::new(0.0, 0.0, -9.81);
    /// let base = lift.base_parameters(&g, 20, 1, 1e-9);
    /// let y = lift.joint_torque_regressor(&[0.0], &[0.0], &[1.0], &g);
    /// assert_eq!(base.regressor(&y).shape(), (1, 1));
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn regressor(&self, y: &DMatrix<T>) -> DMatrix<T> {
        y.select_columns(self.columns.iter())
    }
}

/// A deterministic generator of samples (SplitMix64), so that a seed
/// gives the same base parameters everywhere.
struct Sampler(u64);

impl Sampler {
    /// Uniform in [−scale, scale].
    fn next<T: Real>(&mut self, scale: f64) -> T {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        let unit = (z >> 11) as f64 / (1u64 << 53) as f64;
        constant((2.0 * unit - 1.0) * scale)
    }
}

/// Householder QR with column pivoting (Businger–Golub: the remaining
/// column of largest norm first) of `w` (m × p), stopping where that norm
/// falls to `tolerance` × the first pivot's. Returns the pivot order and
/// R (b × p, its columns in pivot order).
fn pivoted_qr<T: Real>(mut w: DMatrix<T>, tolerance: T) -> (Vec<usize>, DMatrix<T>) {
    let (m, p) = w.shape();
    let mut order: Vec<usize> = (0..p).collect();
    let mut rank = 0;
    let mut first = T::zero();
    for k in 0..m.min(p) {
        let norm = |w: &DMatrix<T>, j: usize| w.view((k, j), (m - k, 1)).norm();
        let Some((pivot, largest)) = (k..p)
            .map(|j| (j, norm(&w, j)))
            .max_by(|a, b| a.1.partial_cmp(&b.1).unwrap_or(core::cmp::Ordering::Equal))
        else {
            break;
        };
        if k == 0 {
            first = largest;
        }
        // NaN stops too.
        let independent = largest > tolerance * first && largest > T::zero();
        if !independent {
            break;
        }
        w.swap_columns(k, pivot);
        order.swap(k, pivot);
        // The reflector that sends column k's tail to −sign(x₀) |x| e₁.
        let mut v = w.view((k, k), (m - k, 1)).into_owned();
        let alpha = if v[0] >= T::zero() { -largest } else { largest };
        v[0] -= alpha;
        let v_norm = v.norm();
        if v_norm > T::zero() {
            v /= v_norm;
            let mut tail = w.view_mut((k, k), (m - k, p - k));
            let projection = v.transpose() * &tail;
            tail -= &v * projection * constant::<T>(2.0);
        }
        rank = k + 1;
    }
    let r = DMatrix::from_fn(rank, p, |i, j| if j < i { T::zero() } else { w[(i, j)] });
    (order, r)
}

/// Base parameters of a chain known at run time.
impl<T: Real> DynChain<T> {
    /// The base parameters ([`BaseParameters`]): Y stacked over `samples`
    /// random configurations (θ in [−π, π], θ̇ and θ̈ in [−1, 1] per joint,
    /// drawn from `seed` by a fixed generator, so the answer is
    /// reproducible), at the chain's `gravity` (base frame, fixed: which
    /// parameters gravity reveals depends on its direction), factored by
    /// QR with column pivoting; a column is independent while its
    /// remaining norm exceeds `tolerance` times the first pivot's (1e-9
    /// suits f64). At least 10 samples are taken (W is tall); 10 · 10 n is
    /// plenty. The inertials themselves do not matter, only the joints.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{DynChain, Joint, Se3};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// // Two parallel hinges in a horizontal plane (gravity along −z).
    /// let planar = DynChain::<f64>::new(vec![
    ///     Joint::revolute(Vector3::z(), Vector3::zeros()),
    ///     Joint::revolute(Vector3::z(), Vector3::new(0.4, 0.0, 0.0)),
    /// ], Se3::identity())?;
    /// let base = planar.base_parameters(&Vector3::new(0.0, 0.0, -9.81), 200, 7, 1e-9);
    /// // The first's I_zz with the second's m (they always appear together),
    /// // and the second's m c_x, m c_y and I_zz.
    /// assert_eq!(base.count(), 4);
    /// # Ok::<(), screwgen::ChainError>(())
    /// ```
    pub fn base_parameters(
        &self,
        gravity: &Vector3<T>,
        samples: usize,
        seed: u64,
        tolerance: T,
    ) -> BaseParameters<T> {
        let n = self.dof();
        let p = 10 * n;
        let samples = samples.max(10);
        let mut sampler = Sampler(seed);
        let mut w = DMatrix::zeros(samples * n, p);
        for s in 0..samples {
            let q: Vec<T> = (0..n)
                .map(|_| sampler.next(core::f64::consts::PI))
                .collect();
            let qd: Vec<T> = (0..n).map(|_| sampler.next(1.0)).collect();
            let qdd: Vec<T> = (0..n).map(|_| sampler.next(1.0)).collect();
            let y = self.joint_torque_regressor(&q, &qd, &qdd, gravity);
            w.view_mut((s * n, 0), (n, p)).copy_from(&y);
        }
        let (order, r) = pivoted_qr(w, tolerance);
        let b = r.nrows();
        // X = R₁⁻¹ R₂ (b × (p − b)).
        let r1 = r.view((0, 0), (b, b)).into_owned();
        let r2 = r.view((0, b), (b, p - b)).into_owned();
        let x = r1
            .solve_upper_triangular(&r2)
            .unwrap_or_else(|| DMatrix::zeros(b, p - b));
        let mut rows: Vec<(usize, DVector<T>)> = (0..b)
            .map(|k| {
                let mut row = DVector::zeros(p);
                row[order[k]] = T::one();
                for l in b..p {
                    row[order[l]] = x[(k, l - b)];
                }
                (order[k], row)
            })
            .collect();
        rows.sort_by_key(|(column, _)| *column);
        let mut map = DMatrix::zeros(b, p);
        for (k, (_, row)) in rows.iter().enumerate() {
            map.row_mut(k).copy_from(&row.transpose());
        }
        BaseParameters {
            columns: rows.iter().map(|(column, _)| *column).collect(),
            map,
        }
    }
}
