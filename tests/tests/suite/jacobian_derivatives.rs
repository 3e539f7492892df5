//! The generated J̇^s, J̇^b, hybrid J̇, twist-acceleration biases and kinematic
//! Hessians against central finite differences of the generated Jacobians and
//! against the trait's default methods on the run-time evaluator
//! (`to_poe_chain()` / the hand-built reference), on every catalog arm and on
//! the seeded random chains of `build.rs` (revolute, prismatic and helical
//! joints, parameters drawn by proptest).

use proptest::prelude::*;
use screwgen::nalgebra::{SMatrix, SVector, Vector3};
use screwgen::{Chain, Kinematics, PoeChain};
use screwgen_robots::{CobraS600, LbrIiwa14R820, Panda, PlanarRR, StanfordArm, Ur10, Ur5};

use crate::random::*;

/// The central-difference step along θ̇: truncation h² |J'''| / 6 and
/// rounding ε |J| / h are both about 1e-10 for arms of a metre or so.
const STEP: f64 = 1e-6;

/// f(θ + h d) − f(θ − h d) over 2h.
fn along<const N: usize>(
    f: impl Fn(&[f64; N]) -> SMatrix<f64, 6, N>,
    theta: &[f64; N],
    direction: &[f64; N],
) -> SMatrix<f64, 6, N> {
    let plus = core::array::from_fn(|i| theta[i] + STEP * direction[i]);
    let minus = core::array::from_fn(|i| theta[i] - STEP * direction[i]);
    (f(&plus) - f(&minus)) / (2.0 * STEP)
}

fn assert_close<const R: usize, const N: usize>(
    name: &str,
    what: &str,
    found: &SMatrix<f64, R, N>,
    expected: &SMatrix<f64, R, N>,
    tolerance: f64,
) {
    let error = (found - expected).amax();
    assert!(
        error <= tolerance * (1.0 + expected.amax()),
        "{name}: {what} differs by {error}\nfound {found}\nexpected {expected}"
    );
}

/// Every generated derivative of `chain` against finite differences of its
/// generated Jacobians (1e-7) and against the defaults on `reference`
/// (1e-12).
fn check<const N: usize>(
    name: &str,
    chain: &impl Chain<N, Scalar = f64>,
    reference: &PoeChain<f64, N>,
    theta: &[f64; N],
    rates: &[f64; N],
) {
    let point = Vector3::new(0.1, -0.2, 0.3);
    let same = 1e-12;
    let fd = 1e-7;

    let js_dot = chain.spatial_jacobian_derivative(theta, rates);
    let expected = along(|t| chain.spatial_jacobian(t), theta, rates);
    assert_close(name, "d/dt J^s vs differences", &js_dot, &expected, fd);
    let default = reference.spatial_jacobian_derivative(theta, rates);
    assert_close(name, "d/dt J^s vs the default", &js_dot, &default, same);

    let (js, both) = chain.spatial_jacobian_and_derivative(theta, rates);
    assert_close(
        name,
        "J^s of the pair",
        &js,
        &reference.spatial_jacobian(theta),
        same,
    );
    assert_close(name, "d/dt J^s of the pair", &both, &default, same);

    let jb_dot = chain.body_jacobian_derivative(theta, rates);
    let expected = along(|t| chain.body_jacobian(t), theta, rates);
    assert_close(name, "d/dt J^b vs differences", &jb_dot, &expected, fd);
    let default = reference.body_jacobian_derivative(theta, rates);
    assert_close(name, "d/dt J^b vs the default", &jb_dot, &default, same);

    let jh_dot = chain.hybrid_jacobian_derivative(theta, rates, &point);
    let expected = along(|t| chain.hybrid_jacobian(t, &point), theta, rates);
    assert_close(name, "d/dt J_h vs differences", &jh_dot, &expected, fd);
    let default = reference.hybrid_jacobian_derivative(theta, rates, &point);
    assert_close(name, "d/dt J_h vs the default", &jh_dot, &default, same);

    let rates_vector = SVector::from(*rates);
    let bias = chain.spatial_acceleration_bias(theta, rates);
    let expected = (js_dot * rates_vector).into_owned();
    assert_close(name, "J̇^s θ̇", &bias, &expected, same);
    let bias = chain.body_acceleration_bias(theta, rates);
    let expected = (jb_dot * rates_vector).into_owned();
    assert_close(name, "J̇^b θ̇", &bias, &expected, same);

    let spatial = chain.spatial_jacobian_hessian(theta);
    let body = chain.body_jacobian_hessian(theta);
    let spatial_default = reference.spatial_jacobian_hessian(theta);
    let body_default = reference.body_jacobian_hessian(theta);
    let (mut js_sum, mut jb_sum) = (SMatrix::zeros(), SMatrix::zeros());
    for k in 0..N {
        let e: [f64; N] = core::array::from_fn(|i| if i == k { 1.0 } else { 0.0 });
        let expected = along(|t| chain.spatial_jacobian(t), theta, &e);
        assert_close(
            name,
            &format!("∂J^s/∂θ_{k} vs differences"),
            &spatial[k],
            &expected,
            fd,
        );
        assert_close(
            name,
            &format!("∂J^s/∂θ_{k} vs the default"),
            &spatial[k],
            &spatial_default[k],
            same,
        );
        let expected = along(|t| chain.body_jacobian(t), theta, &e);
        assert_close(
            name,
            &format!("∂J^b/∂θ_{k} vs differences"),
            &body[k],
            &expected,
            fd,
        );
        assert_close(
            name,
            &format!("∂J^b/∂θ_{k} vs the default"),
            &body[k],
            &body_default[k],
            same,
        );
        js_sum += spatial[k] * rates[k];
        jb_sum += body[k] * rates[k];
    }
    assert_close(name, "Σ_k ∂J^s/∂θ_k θ̇_k", &js_sum, &js_dot, same);
    assert_close(name, "Σ_k ∂J^b/∂θ_k θ̇_k", &jb_sum, &jb_dot, same);
}

fn configuration<const N: usize>(seed: u64) -> ([f64; N], [f64; N]) {
    // A small fixed sequence is enough here: proptest covers the random chains.
    let mut state = seed;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) * 4.0 - 2.0
    };
    (
        core::array::from_fn(|_| next()),
        core::array::from_fn(|_| next()),
    )
}

fn check_arm<const N: usize>(
    name: &str,
    chain: &impl Chain<N, Scalar = f64>,
    reference: &PoeChain<f64, N>,
) {
    for seed in 0..16 {
        let (theta, rates) = configuration::<N>(seed);
        check(name, chain, reference, &theta, &rates);
    }
}

#[test]
fn catalog_derivatives_match_differences_and_the_defaults() {
    check_arm("UR5", &Ur5, &Ur5.to_poe_chain().unwrap());
    check_arm("UR10", &Ur10, &Ur10.to_poe_chain().unwrap());
    check_arm("Panda", &Panda, &Panda.to_poe_chain().unwrap());
    check_arm(
        "LBR iiwa",
        &LbrIiwa14R820,
        &LbrIiwa14R820.to_poe_chain().unwrap(),
    );
    check_arm("Cobra s600", &CobraS600, &CobraS600.to_poe_chain().unwrap());
    let stanford = StanfordArm { l0: 0.4, l1: 0.6 };
    check_arm("Stanford arm", &stanford, &stanford.to_poe_chain().unwrap());
    let planar = PlanarRR { l1: 1.0, l2: 0.5 };
    check_arm("planar RR", &planar, &planar.to_poe_chain().unwrap());
}

/// The planar RR example in closed form: J^s column 2 is
/// [l1 s1, −l1 c1, 0, 0, 0, 1], so d/dt J^s has column 2
/// θ̇1 [l1 c1, l1 s1, 0, 0, 0, 0] and ∂J^s/∂θ_1 the same without θ̇1.
#[test]
fn planar_rr_generated_derivative_in_closed_form() {
    let (l1, l2) = (1.0, 0.5);
    let arm = PlanarRR { l1, l2 };
    let (t1, t2, r1, r2): (f64, f64, f64, f64) = (0.3, -0.7, 1.3, -0.4);
    let (s1, c1) = t1.sin_cos();
    let column = SVector::<f64, 6>::from([l1 * c1, l1 * s1, 0.0, 0.0, 0.0, 0.0]);
    let expected = SMatrix::<f64, 6, 2>::from_columns(&[SVector::zeros(), column * r1]);
    let found = arm.spatial_jacobian_derivative(&[t1, t2], &[r1, r2]);
    assert!((found - expected).amax() < 1e-15, "{found}");
    let hessian = arm.spatial_jacobian_hessian(&[t1, t2]);
    let expected = SMatrix::<f64, 6, 2>::from_columns(&[SVector::zeros(), column]);
    assert!((hessian[0] - expected).amax() < 1e-15);
    assert_eq!(hessian[1].amax(), 0.0);
}

macro_rules! check_random {
    ($chain:ident, $dof:literal) => {{
        proptest!(ProptestConfig::with_cases(16), |(
            theta in proptest::collection::vec(-3.2f64..3.2, $dof),
            rates in proptest::collection::vec(-2.0f64..2.0, $dof),
            a in 0.05f64..1.0,
            b in 0.05f64..1.0,
        )| {
            let chain = $chain { a, b };
            let theta: [f64; $dof] = theta.try_into().unwrap();
            let rates: [f64; $dof] = rates.try_into().unwrap();
            check(stringify!($chain), &chain, &$chain::reference(&chain), &theta, &rates);
        });
    }};
}

#[test]
fn random_chain_derivatives_match_differences_and_the_defaults() {
    for_each_random_chain!(check_random);
}

/// Sixteen joints: Hessians generated (`MAX_HESSIAN_JOINTS`).
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0.0]),
    revolute(omega = [0, 1, 0], q = [0, 0, 0.1]),
    revolute(omega = [1, 0, 0], q = [0, 0, 0.2]),
    revolute(omega = [0, 0, 1], q = [0, 0, 0.3]),
    revolute(omega = [0, 1, 0], q = [0, 0, 0.4]),
    revolute(omega = [1, 0, 0], q = [0, 0, 0.5]),
    revolute(omega = [0, 0, 1], q = [0, 0, 0.6]),
    revolute(omega = [0, 1, 0], q = [0, 0, 0.7]),
    revolute(omega = [1, 0, 0], q = [0, 0, 0.8]),
    revolute(omega = [0, 0, 1], q = [0, 0, 0.9]),
    revolute(omega = [0, 1, 0], q = [0, 0, 1.0]),
    revolute(omega = [1, 0, 0], q = [0, 0, 1.1]),
    revolute(omega = [0, 0, 1], q = [0, 0, 1.2]),
    revolute(omega = [0, 1, 0], q = [0, 0, 1.3]),
    revolute(omega = [1, 0, 0], q = [0, 0, 1.4]),
    revolute(omega = [0, 0, 1], q = [0, 0, 1.5]),
    g0(translation = [0, 0, 1.6])
)]
struct Sixteen;

/// Seventeen joints: the trait's default Hessians over the generated Jacobians.
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0.0]),
    revolute(omega = [0, 1, 0], q = [0, 0, 0.1]),
    revolute(omega = [1, 0, 0], q = [0, 0, 0.2]),
    revolute(omega = [0, 0, 1], q = [0, 0, 0.3]),
    revolute(omega = [0, 1, 0], q = [0, 0, 0.4]),
    revolute(omega = [1, 0, 0], q = [0, 0, 0.5]),
    revolute(omega = [0, 0, 1], q = [0, 0, 0.6]),
    revolute(omega = [0, 1, 0], q = [0, 0, 0.7]),
    revolute(omega = [1, 0, 0], q = [0, 0, 0.8]),
    revolute(omega = [0, 0, 1], q = [0, 0, 0.9]),
    revolute(omega = [0, 1, 0], q = [0, 0, 1.0]),
    revolute(omega = [1, 0, 0], q = [0, 0, 1.1]),
    revolute(omega = [0, 0, 1], q = [0, 0, 1.2]),
    revolute(omega = [0, 1, 0], q = [0, 0, 1.3]),
    revolute(omega = [1, 0, 0], q = [0, 0, 1.4]),
    revolute(omega = [0, 0, 1], q = [0, 0, 1.5]),
    revolute(omega = [0, 1, 0], q = [0, 0, 1.6]),
    g0(translation = [0, 0, 1.7])
)]
struct Seventeen;

#[test]
fn long_chains_on_either_side_of_the_generated_hessians() {
    for seed in 0..4 {
        let (theta, rates) = configuration::<16>(seed);
        check(
            "16 joints",
            &Sixteen,
            &Sixteen.to_poe_chain().unwrap(),
            &theta,
            &rates,
        );
        let (theta, rates) = configuration::<17>(seed);
        check(
            "17 joints",
            &Seventeen,
            &Seventeen.to_poe_chain().unwrap(),
            &theta,
            &rates,
        );
    }
}
