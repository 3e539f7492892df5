//! Chains evaluated in SIMD lanes: many configurations per call.
//!
//! A lane type (simba's `WideF64x4` holds four `f64`, `WideF32x8` eight `f32`)
//! computes the same straight-line code for several configurations at once.
//! `#[derive(Kinematics)]` implements [`LaneChain`] for every robot with code
//! generic over any [`SimdReal`]; with the `simd` feature, the lane types of
//! simba implement [`SimdReal`], and [`forward_kinematics_batch`] and
//! [`spatial_jacobian_batch`] pack slices of configurations into lanes of the
//! widest instruction set the CPU runs for you.

use nalgebra::{Matrix3, SMatrix, Scalar, Vector3};

use crate::chain::joint::{Joint, JointKind};
use crate::chain::serial::poe::PoeChain;
use crate::geometry::se3::Se3;
use crate::scalar::real::{to_f64, Real};
use crate::scalar::simd_real::SimdReal;

/// A pose computed in lanes: rotation R and translation p of each lane's g_e.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LanePose<T: Scalar> {
    /// R, 3 x 3.
    pub rotation: Matrix3<T>,
    /// p.
    pub translation: Vector3<T>,
}

/// A chain that evaluates in SIMD lanes, one configuration per lane.
///
/// Implemented by `#[derive(Kinematics)]` with the same straight-line code as
/// its [`Chain`](crate::Chain) impl, generic over the lane type.
///
/// # Example
///
/// The derive emits this impl when screwgen has its `simd` feature (the
/// example runs only then).
///
#[cfg_attr(feature = "simd", doc = "```")]
#[cfg_attr(not(feature = "simd"), doc = "```ignore")]
/// use screwgen::{Chain, Kinematics, LaneChain};
///
/// #[derive(Kinematics)]
/// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), g0(translation = [1, 0, 0]))]
/// struct Link;
///
/// // f64 is a lane type of width one.
/// let pose = Link.forward_kinematics_lanes(&[0.5f64]);
/// assert_eq!(pose.translation, Link.forward_kinematics(&[0.5]).translation);
/// ```
pub trait LaneChain<const N: usize> {
    /// g_e(θ) in every lane.
    fn forward_kinematics_lanes<T: SimdReal>(&self, theta: &[T; N]) -> LanePose<T>;
    /// J^s(θ) in every lane, 6 x N, rows [v; ω].
    fn spatial_jacobian_lanes<T: SimdReal>(&self, theta: &[T; N]) -> SMatrix<T, 6, N>;
    /// J^b(θ) in every lane, 6 x N, rows [v; ω].
    fn body_jacobian_lanes<T: SimdReal>(&self, theta: &[T; N]) -> SMatrix<T, 6, N>;
}

/// [`PoeChain`] in lanes: the loops of its [`Chain`](crate::Chain) impl
/// over lane types, so that a chain known only at run time (read from a
/// URDF as a [`DynChain`](crate::DynChain), then
/// [`PoeChain::try_from`](crate::PoeChain)) runs in the batch API too.
///
/// g_e = exp(ξ_1 θ_1) ⋯ exp(ξ_N θ_N) g0 by prefix products, J^s column i =
/// Ad_{P_{i−1}} ξ_i from the same prefixes, J^b column i = Ad⁻¹_{S_{i+1}} ξ_i
/// from the suffix products S_i = exp(ξ_i θ_i) ⋯ exp(ξ_N θ_N) g0, as the
/// scalar evaluator computes them.
///
/// # Example
///
/// ```
/// use screwgen::{Chain, Joint, LaneChain, PoeChain, Se3};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// let arm = PoeChain::new(
///     [
///         Joint::revolute(Vector3::z(), Vector3::zeros()),
///         Joint::prismatic(Vector3::x()),
///     ],
///     Se3::from_parts(Matrix3::identity(), Vector3::new(1.0, 0.0, 0.0)),
/// )?;
/// // f64 is a lane type of width one.
/// let theta = [0.4, 0.2];
/// let pose = arm.forward_kinematics_lanes(&theta);
/// assert!((pose.translation - arm.forward_kinematics(&theta).translation).norm() < 1e-15);
/// assert!((arm.body_jacobian_lanes(&theta) - arm.body_jacobian(&theta)).amax() < 1e-15);
/// # Ok::<(), screwgen::ChainError>(())
/// ```
impl<S: Real, const N: usize> LaneChain<N> for PoeChain<S, N> {
    #[inline(always)]
    fn forward_kinematics_lanes<T: SimdReal>(&self, theta: &[T; N]) -> LanePose<T> {
        let mut pose: Option<LanePose<T>> = None;
        for (joint, &angle) in self.joints().iter().zip(theta) {
            let motion = joint_exp(joint, angle);
            pose = Some(match pose {
                Some(prefix) => compose(&prefix, &motion),
                None => motion,
            });
        }
        let home = splat_pose(self.home_pose());
        match pose {
            Some(prefix) => compose(&prefix, &home),
            None => home,
        }
    }

    #[inline(always)]
    fn spatial_jacobian_lanes<T: SimdReal>(&self, theta: &[T; N]) -> SMatrix<T, 6, N> {
        let mut jacobian = SMatrix::<T, 6, N>::from_element(T::zero());
        let mut prefix: Option<LanePose<T>> = None;
        for (index, (joint, &angle)) in self.joints().iter().zip(theta).enumerate() {
            let (linear, angular) = lane_twist(joint);
            let column = match &prefix {
                Some(prefix) => {
                    let angular = rotate(&prefix.rotation, &angular);
                    let moved = rotate(&prefix.rotation, &linear);
                    let linear = add(&moved, &cross(&prefix.translation, &angular));
                    [linear, angular]
                }
                None => [linear, angular],
            };
            set_column(&mut jacobian, index, &column);
            let motion = joint_exp(joint, angle);
            prefix = Some(match prefix {
                Some(prefix) => compose(&prefix, &motion),
                None => motion,
            });
        }
        jacobian
    }

    #[inline(always)]
    fn body_jacobian_lanes<T: SimdReal>(&self, theta: &[T; N]) -> SMatrix<T, 6, N> {
        let mut jacobian = SMatrix::<T, 6, N>::from_element(T::zero());
        let mut suffix = splat_pose(self.home_pose());
        for index in (0..N).rev() {
            let joint = &self.joints()[index];
            let (linear, angular) = lane_twist(joint);
            // Ad⁻¹_S ξ = [Rᵀ (v − p × ω); Rᵀ ω].
            let shifted = sub(&linear, &cross(&suffix.translation, &angular));
            let column = [
                rotate_back(&suffix.rotation, &shifted),
                rotate_back(&suffix.rotation, &angular),
            ];
            set_column(&mut jacobian, index, &column);
            if index > 0 {
                suffix = compose(&joint_exp(joint, theta[index]), &suffix);
            }
        }
        jacobian
    }
}

/// A joint's twist [v; ω] in lanes.
#[inline(always)]
fn lane_twist<S: Real, T: SimdReal>(joint: &Joint<S>) -> (Vector3<T>, Vector3<T>) {
    let twist = joint.twist();
    (
        Vector3::new(splat(twist[0]), splat(twist[1]), splat(twist[2])),
        Vector3::new(splat(twist[3]), splat(twist[4]), splat(twist[5])),
    )
}

/// R v, entry by entry.
#[inline(always)]
fn rotate<T: SimdReal>(r: &Matrix3<T>, v: &Vector3<T>) -> Vector3<T> {
    let row = |i: usize| {
        let first = r[(i, 0)] * v[0];
        let second = r[(i, 1)].lane_mul_add(v[1], first);
        r[(i, 2)].lane_mul_add(v[2], second)
    };
    Vector3::new(row(0), row(1), row(2))
}

/// Rᵀ v, entry by entry.
#[inline(always)]
fn rotate_back<T: SimdReal>(r: &Matrix3<T>, v: &Vector3<T>) -> Vector3<T> {
    let column = |j: usize| {
        let first = r[(0, j)] * v[0];
        let second = r[(1, j)].lane_mul_add(v[1], first);
        r[(2, j)].lane_mul_add(v[2], second)
    };
    Vector3::new(column(0), column(1), column(2))
}

/// a × b.
#[inline(always)]
fn cross<T: SimdReal>(a: &Vector3<T>, b: &Vector3<T>) -> Vector3<T> {
    Vector3::new(
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    )
}

/// a + b.
#[inline(always)]
fn add<T: SimdReal>(a: &Vector3<T>, b: &Vector3<T>) -> Vector3<T> {
    Vector3::new(a[0] + b[0], a[1] + b[1], a[2] + b[2])
}

/// a − b.
#[inline(always)]
fn sub<T: SimdReal>(a: &Vector3<T>, b: &Vector3<T>) -> Vector3<T> {
    Vector3::new(a[0] - b[0], a[1] - b[1], a[2] - b[2])
}

/// Column `index` of a 6 x N Jacobian set to [v; ω].
#[inline(always)]
fn set_column<T: SimdReal, const N: usize>(
    jacobian: &mut SMatrix<T, 6, N>,
    index: usize,
    [linear, angular]: &[Vector3<T>; 2],
) {
    for row in 0..3 {
        jacobian[(row, index)] = linear[row];
        jacobian[(row + 3, index)] = angular[row];
    }
}

/// A joint's motion exp(ξ θ) in lanes, as [`Joint::exp`]:
/// R = I + sin θ ω^ + (1 − cos θ) ω^², p = q − R q (+ h θ ω);
/// (I, θ v) for a prismatic joint.
#[inline(always)]
pub(crate) fn joint_exp<S: Real, T: SimdReal>(joint: &Joint<S>, angle: T) -> LanePose<T> {
    let axis: Vector3<T> = joint.axis.map(splat);
    let pitch = match joint.kind {
        JointKind::Prismatic => {
            return LanePose {
                rotation: Matrix3::identity(),
                translation: axis * angle,
            };
        }
        JointKind::Revolute => None,
        JointKind::Helical { pitch } => Some(pitch),
    };
    let (sin, cos) = angle.simd_sin_cos_of();
    let versine = T::one() - cos;
    let hat = crate::geometry::so3::so3_hat(&joint.axis);
    let hat_squared = hat * hat;
    let entry = |r: usize, c: usize| {
        let identity: T = if r == c { T::one() } else { T::zero() };
        identity + splat::<S, T>(hat[(r, c)]) * sin + splat::<S, T>(hat_squared[(r, c)]) * versine
    };
    let rotation = Matrix3::new(
        entry(0, 0),
        entry(0, 1),
        entry(0, 2),
        entry(1, 0),
        entry(1, 1),
        entry(1, 2),
        entry(2, 0),
        entry(2, 1),
        entry(2, 2),
    );
    let point: Vector3<T> = joint.point.map(splat);
    let mut translation = point - rotation * point;
    if let Some(pitch) = pitch {
        translation += axis * (angle * splat(pitch));
    }
    LanePose {
        rotation,
        translation,
    }
}

/// `value` in lanes (every lane the same).
#[inline(always)]
pub(crate) fn splat<S: Real, T: SimdReal>(value: S) -> T {
    nalgebra::convert(to_f64(value))
}

/// a · b of two poses in lanes: (R_a R_b, R_a p_b + p_a), written out entry
/// by entry with [`SimdReal::lane_mul_add`] (nalgebra's `from_fn` may stay
/// out of line, compiled without the batch kernel's `#[target_feature]`s).
#[inline(always)]
pub(crate) fn compose<T: SimdReal>(a: &LanePose<T>, b: &LanePose<T>) -> LanePose<T> {
    let (ra, rb, pb) = (&a.rotation, &b.rotation, &b.translation);
    // The sums in the order of the scalar code, as `lane_mul_add`s (fused in
    // the batch kernels' lane types).
    let r = |i: usize, j: usize| {
        let first = ra[(i, 0)] * rb[(0, j)];
        let second = ra[(i, 1)].lane_mul_add(rb[(1, j)], first);
        ra[(i, 2)].lane_mul_add(rb[(2, j)], second)
    };
    let p = |i: usize| {
        let first = ra[(i, 0)] * pb[0];
        let second = ra[(i, 1)].lane_mul_add(pb[1], first);
        ra[(i, 2)].lane_mul_add(pb[2], second) + a.translation[i]
    };
    LanePose {
        rotation: Matrix3::new(
            r(0, 0),
            r(0, 1),
            r(0, 2),
            r(1, 0),
            r(1, 1),
            r(1, 2),
            r(2, 0),
            r(2, 1),
            r(2, 2),
        ),
        translation: Vector3::new(p(0), p(1), p(2)),
    }
}

/// A pose given in `S` as lanes.
#[inline(always)]
pub(crate) fn splat_pose<S: Real, T: SimdReal>(pose: &Se3<S>) -> LanePose<T> {
    LanePose {
        rotation: pose.rotation.map(splat),
        translation: pose.translation.map(splat),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::serial::chain_trait::Chain;
    use crate::test_util::{random_chain, Kind, Lcg};

    /// In one `f64` lane, `PoeChain`'s lane loops agree with its scalar
    /// ones on random chains of every joint kind.
    #[test]
    fn one_lane_agrees_with_the_scalar_chain() {
        let mut rng = Lcg::new(41);
        for _ in 0..100 {
            let chain: PoeChain<f64, 6> = random_chain(&mut rng, &[Kind::Any]);
            let theta: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
            let expected = chain.kinematics(&theta);
            let pose = chain.forward_kinematics_lanes(&theta);
            assert!((pose.rotation - expected.pose.rotation).amax() < 1e-12);
            assert!((pose.translation - expected.pose.translation).amax() < 1e-12);
            let spatial = chain.spatial_jacobian_lanes(&theta);
            assert!((spatial - expected.spatial_jacobian).amax() < 1e-12);
            let body = chain.body_jacobian_lanes(&theta);
            assert!((body - chain.body_jacobian(&theta)).amax() < 1e-12);
        }
        let empty = PoeChain::<f64, 0>::new([], Se3::identity()).unwrap();
        assert_eq!(
            empty.forward_kinematics_lanes::<f64>(&[]).rotation,
            Matrix3::identity()
        );
    }

    /// In `wide`'s four lanes, each lane is its own configuration.
    #[cfg(feature = "simd")]
    #[test]
    fn wide_lanes_agree_with_the_scalar_chain() {
        use simba::simd::{SimdValue, WideF64x4};
        let mut rng = Lcg::new(43);
        for _ in 0..50 {
            let chain: PoeChain<f64, 5> = random_chain(&mut rng, &[Kind::Any]);
            let thetas: [[f64; 5]; 4] =
                core::array::from_fn(|_| core::array::from_fn(|_| rng.uniform(-3.0, 3.0)));
            let lanes: [WideF64x4; 5] = core::array::from_fn(|joint| {
                WideF64x4(wide::f64x4::from(core::array::from_fn(|k| {
                    thetas[k][joint]
                })))
            });
            let pose = chain.forward_kinematics_lanes(&lanes);
            let spatial = chain.spatial_jacobian_lanes(&lanes);
            let body = chain.body_jacobian_lanes(&lanes);
            for (lane, theta) in thetas.iter().enumerate() {
                let expected = chain.kinematics(theta);
                let expected_body = chain.body_jacobian(theta);
                let pairs = pose
                    .rotation
                    .iter()
                    .zip(expected.pose.rotation.iter())
                    .chain(
                        pose.translation
                            .iter()
                            .zip(expected.pose.translation.iter()),
                    )
                    .chain(spatial.iter().zip(expected.spatial_jacobian.iter()))
                    .chain(body.iter().zip(expected_body.iter()));
                for (found, want) in pairs {
                    assert!((found.extract(lane) - want).abs() < 1e-12);
                }
            }
        }
    }
}
