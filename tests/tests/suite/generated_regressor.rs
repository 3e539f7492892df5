//! The generated `Regressor<N, 10 N>` (`#[chain(.., dynamics)]`) against the
//! run-time evaluator of the same chain (`to_poe_chain()`, its own
//! base-frame Newton–Euler regressor) entry by entry, and against the
//! generated inverse dynamics (Y π + diag(θ̈) a = τ), relative to 1e-12: on
//! two chosen chains and, through proptest, on seeded random chains
//! (revolute, prismatic and helical joints, random bodies, fields in the
//! anchors, pitches, masses and centres of mass; from `build.rs`).
#![deny(warnings)]

use proptest::prelude::*;
use screwgen::nalgebra::{SMatrix, SVector, Vector3};
use screwgen::{armature_regressor, Dynamics, Kinematics, PoeChain, Regressor};

include!(concat!(env!("OUT_DIR"), "/random_dynamic_chains.rs"));

/// The planar RR arm in the vertical x–z plane, its tip mass (the payload)
/// a field.
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 1, 0], q = [0, 0, 0], mass = 2, com = [0.35, 0, 0],
             inertia = [[0.001, 0, 0], [0, 0.08, 0], [0, 0, 0.08]], armature = 0.05),
    revolute(omega = [0, 1, 0], q = [l1, 0, 0], mass = payload, com = [l1 + 0.2, 0, 0]),
    g0(translation = [l1 + 0.45, 0, 0]),
    dynamics,
)]
pub struct PlanarRR {
    pub l1: f64,
    pub payload: f64,
}

/// A SCARA-like arm: a prismatic, a helical, inertias off the axes,
/// anchors off the origin, armatures on two joints.
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0.05, 0.02, 0], mass = 3.5, com = [0.2, 0.01, 0.1],
             inertia = [[0.02, 0.001, 0], [0.001, 0.03, 0.002], [0, 0.002, 0.025]], armature = 0.1),
    revolute(omega = [0, 0, 1], q = [0.4, 0, 0], mass = 2.0, com = [0.55, 0.0, 0.15],
             inertia = [[0.01, 0, 0], [0, 0.012, 0], [0, 0, 0.008]]),
    prismatic(v = [0, 0, -1], mass = 0.8, com = [0.7, 0, 0.1],
              inertia = [[0.004, 0, 0], [0, 0.004, 0], [0, 0, 0.001]]),
    helical(omega = [0, 0, 1], q = [0.7, 0, 0], pitch = 0.01, mass = payload, com = [0.7, 0.02, 0.05],
            armature = 0.02),
    g0(translation = [0.7, 0, 0]),
    dynamics,
)]
pub struct Scara {
    pub payload: f64,
}

struct State<const N: usize> {
    theta: [f64; N],
    rate: [f64; N],
    acceleration: [f64; N],
    gravity: Vector3<f64>,
}

/// Generated Y against the run-time one and Y π + diag(θ̈) a against the
/// generated τ, at `state`; π against the run-time π.
fn agree<A: Checked<N, P>, const N: usize, const P: usize>(generated: &A, state: &State<N>)
where
    PoeChain<f64, N>: Regressor<N, P, Scalar = f64>,
{
    let run_time = generated.to_poe_chain_for_tests();
    let State {
        theta,
        rate,
        acceleration,
        gravity,
    } = state;
    let y: SMatrix<f64, N, P> =
        generated.joint_torque_regressor(theta, rate, acceleration, gravity);
    let expected: SMatrix<f64, N, P> =
        run_time.joint_torque_regressor(theta, rate, acceleration, gravity);
    let scale = expected.amax().max(1.0);
    for (index, (found, wanted)) in y.iter().zip(expected.iter()).enumerate() {
        assert!(
            (found - wanted).abs() <= 1e-12 * scale,
            "Y[{}, {}]: generated {found}, run-time {wanted}",
            index % N,
            index / N
        );
    }
    let pi: SVector<f64, P> = generated.inertial_parameters();
    let expected_pi: SVector<f64, P> = run_time.inertial_parameters();
    assert!(
        (pi - expected_pi).amax() <= 1e-12 * expected_pi.amax().max(1.0),
        "π: generated {pi}, run-time {expected_pi}"
    );
    let armature = SVector::<f64, N>::from_fn(|i, _| run_time.joints()[i].armature);
    let tau = y * pi + armature_regressor(acceleration) * armature;
    let wanted = generated.inverse_dynamics(theta, rate, acceleration, gravity);
    assert!(
        (tau - wanted).amax() <= 1e-12 * wanted.amax().max(1.0),
        "Y π + diag(θ̈) a = {tau}, generated inverse_dynamics {wanted}"
    );
}

/// `to_poe_chain()` through a trait, so that `agree` is generic.
trait ToPoe<const N: usize> {
    fn to_poe_chain_for_tests(&self) -> PoeChain<f64, N>;
}

macro_rules! to_poe {
    ($type:ident, $n:literal) => {
        impl ToPoe<$n> for $type {
            fn to_poe_chain_for_tests(&self) -> PoeChain<f64, $n> {
                self.to_poe_chain().expect("a valid chain")
            }
        }
    };
}
to_poe!(PlanarRR, 2);
to_poe!(Scara, 4);
for_each_random_dynamic_chain!(to_poe);

/// Extends `agree`'s bound: every chain here has `to_poe_chain_for_tests`.
trait Checked<const N: usize, const P: usize>:
    Regressor<N, P, Scalar = f64> + Dynamics<N, Scalar = f64> + ToPoe<N>
{
}
impl<T, const N: usize, const P: usize> Checked<N, P> for T where
    T: Regressor<N, P, Scalar = f64> + Dynamics<N, Scalar = f64> + ToPoe<N>
{
}

fn seeded_states<const N: usize>(seed: u64, count: usize) -> Vec<State<N>> {
    let mut state = seed;
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) * 6.0 - 3.0
    };
    (0..count)
        .map(|_| State {
            theta: core::array::from_fn(|_| next()),
            rate: core::array::from_fn(|_| next()),
            acceleration: core::array::from_fn(|_| next()),
            gravity: Vector3::new(next(), next(), next()) * 4.0,
        })
        .collect()
}

fn check<A: Checked<N, P>, const N: usize, const P: usize>(arm: &A, seed: u64)
where
    PoeChain<f64, N>: Regressor<N, P, Scalar = f64>,
{
    for state in seeded_states(seed, 30) {
        agree(arm, &state);
    }
}

#[test]
fn generated_regressor_equals_the_run_time_one_on_chosen_chains() {
    check(
        &PlanarRR {
            l1: 0.7,
            payload: 1.3,
        },
        1,
    );
    check(&Scara { payload: 0.4 }, 2);
}

#[test]
fn the_payload_field_is_read_at_run_time() {
    let light = PlanarRR {
        l1: 0.7,
        payload: 0.5,
    };
    let heavy = PlanarRR {
        l1: 0.7,
        payload: 2.5,
    };
    let (pi_light, pi_heavy) = (light.inertial_parameters(), heavy.inertial_parameters());
    // Body 2: m, m c_x and I_yy = I_zz = m c_x² about the base origin.
    let c = 0.7 + 0.2;
    for (pi, m) in [(pi_light, 0.5), (pi_heavy, 2.5)] {
        assert_eq!(pi[10], m);
        assert!((pi[11] - m * c).abs() < 1e-15);
        assert!((pi[16] - m * c * c).abs() < 1e-15 && (pi[19] - m * c * c).abs() < 1e-15);
    }
    // Body 1 does not change; Y does not depend on the payload (only on l1).
    assert_eq!(pi_light.fixed_rows::<10>(0), pi_heavy.fixed_rows::<10>(0));
    let (q, qd, qdd, g) = (
        [0.3, -0.8],
        [0.5, 1.1],
        [-0.4, 0.9],
        Vector3::new(0.0, 0.0, -9.81),
    );
    let y = light.joint_torque_regressor(&q, &qd, &qdd, &g);
    assert_eq!(y, heavy.joint_torque_regressor(&q, &qd, &qdd, &g));
    // The payload's share of τ is Y's body-2 columns times its π.
    let difference =
        heavy.inverse_dynamics(&q, &qd, &qdd, &g) - light.inverse_dynamics(&q, &qd, &qdd, &g);
    let share =
        y.fixed_columns::<10>(10) * (pi_heavy.fixed_rows::<10>(10) - pi_light.fixed_rows::<10>(10));
    assert!((difference - share).amax() < 1e-12);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn generated_regressor_equals_the_run_time_one_on_random_chains(
        a in -0.5..0.5f64,
        b in -0.5..0.5f64,
        m in 0.2..3.0f64,
        seed in any::<u64>(),
    ) {
        macro_rules! one {
            ($type:ident, $n:literal) => {
                check(&$type { a, b, m }, seed);
            };
        }
        for_each_random_dynamic_chain!(one);
    }
}
