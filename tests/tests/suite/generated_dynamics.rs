//! `#[chain(.., dynamics)]`: the generated `Dynamics<N>` against its
//! identities (τ = M θ̈ + bias, forward ∘ inverse = identity, g = bias at
//! θ̇ = 0, M symmetric positive definite, g(θ) = ∂V/∂θ) and against the
//! planar two-link arm's closed form.
#![deny(warnings)]

use screwgen::nalgebra::{SVector, Vector3};
use screwgen::{Chain, Dynamics, DynamicsError, Kinematics};

/// The planar RR example with point masses at the link ends, in the
/// vertical x–z plane (axes along y), the tip mass a field.
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 1, 0], q = [0, 0, 0], mass = 2, com = [l1, 0, 0]),
    revolute(omega = [0, 1, 0], q = [l1, 0, 0], mass = payload, com = [l1 + l2, 0, 0]),
    g0(translation = [l1 + l2, 0, 0]),
    dynamics,
)]
pub struct PlanarRR {
    pub l1: f64,
    pub l2: f64,
    pub payload: f64,
}

/// A SCARA-like arm with a prismatic, a helical and inertias off the axes,
/// armatures on two joints.
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0], mass = 3.5, com = [0.2, 0.01, 0.1],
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

fn norm<const N: usize>(v: &SVector<f64, N>) -> f64 {
    v.norm()
}

#[test]
fn the_planar_arm_has_its_closed_form() {
    let (l1, l2, m1, m2) = (0.7, 0.45, 2.0, 1.3);
    let arm = PlanarRR {
        l1,
        l2,
        payload: m2,
    };
    let (th, thd, thdd): ([f64; 2], [f64; 2], [f64; 2]) = ([0.3, -1.2], [0.8, -0.4], [1.5, 0.6]);
    let g = Vector3::new(0.0, 0.0, -9.81);
    // ω along +y turns x towards −z: the links' heights are −l sin θ.
    let c2 = th[1].cos();
    let m11 = m1 * l1 * l1 + m2 * (l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * c2);
    let m12 = m2 * (l2 * l2 + l1 * l2 * c2);
    let m22 = m2 * l2 * l2;
    let m = arm.mass_matrix(&th);
    assert!((m[(0, 0)] - m11).abs() < 1e-12);
    assert!((m[(0, 1)] - m12).abs() < 1e-12 && (m[(1, 0)] - m12).abs() < 1e-12);
    assert!((m[(1, 1)] - m22).abs() < 1e-12);
    let h = -m2 * l1 * l2 * th[1].sin();
    let c = [
        h * (2.0 * thd[0] * thd[1] + thd[1] * thd[1]),
        -h * thd[0] * thd[0],
    ];
    // V = Σ m g_z z: z_1 = −l1 sin θ1, z_2 = z_1 − l2 sin(θ1 + θ2).
    let gz = 9.81;
    let gravity = [
        -(m1 + m2) * gz * l1 * th[0].cos() - m2 * gz * l2 * (th[0] + th[1]).cos(),
        -m2 * gz * l2 * (th[0] + th[1]).cos(),
    ];
    let found = arm.gravity_torques(&th, &g);
    for i in 0..2 {
        assert!(
            (found[i] - gravity[i]).abs() < 1e-12,
            "{found} against {gravity:?}"
        );
    }
    let tau = arm.inverse_dynamics(&th, &thd, &thdd, &g);
    for i in 0..2 {
        let expected = m.row(i).dot(&SVector::from(thdd).transpose()) + c[i] + gravity[i];
        assert!(
            (tau[i] - expected).abs() < 1e-12,
            "{tau} against {expected}"
        );
    }
}

fn identities<K: Dynamics<N, Scalar = f64>, const N: usize>(arm: &K, seed: u64) {
    let mut state = seed;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) * 4.0 - 2.0
    };
    for _ in 0..20 {
        let th: [f64; N] = core::array::from_fn(|_| next());
        let thd: [f64; N] = core::array::from_fn(|_| next());
        let thdd: [f64; N] = core::array::from_fn(|_| next());
        let g = Vector3::new(next(), next(), next()) * 5.0;
        let m = arm.mass_matrix(&th);
        assert!((m - m.transpose()).norm() <= 1e-14 * m.norm());
        assert!(m.cholesky().is_some(), "M positive definite");
        let bias = arm.bias_torques(&th, &thd, &g);
        let tau = arm.inverse_dynamics(&th, &thd, &thdd, &g);
        let expected = m * SVector::from(thdd) + bias;
        assert!(norm(&(tau - expected)) <= 1e-12 * (1.0 + norm(&tau)));
        let zero = [0.0; N];
        let hold = arm.gravity_torques(&th, &g);
        assert!(norm(&(arm.bias_torques(&th, &zero, &g) - hold)) <= 1e-12 * (1.0 + norm(&hold)));
        assert!(
            norm(&(arm.inverse_dynamics(&th, &zero, &zero, &g) - hold))
                <= 1e-12 * (1.0 + norm(&hold))
        );
        let tau_array: [f64; N] = tau.into();
        let back = arm.forward_dynamics(&th, &thd, &tau_array, &g).unwrap();
        assert!(norm(&(back - SVector::from(thdd))) <= 1e-9 * (1.0 + norm(&back)));
    }
}

#[test]
fn generated_dynamics_obey_their_identities() {
    identities(
        &PlanarRR {
            l1: 0.7,
            l2: 0.45,
            payload: 1.3,
        },
        1,
    );
    identities(&Scara { payload: 0.4 }, 2);
}

#[test]
fn a_massless_payload_makes_the_tip_joint_singular() {
    // The planar arm's tip joint moves only its payload.
    let arm = PlanarRR {
        l1: 0.7,
        l2: 0.45,
        payload: 0.0,
    };
    let found = arm.forward_dynamics(&[0.3, 0.2], &[0.0; 2], &[1.0, 1.0], &Vector3::zeros());
    assert_eq!(found, Err(DynamicsError::SingularMassMatrix { index: 1 }));
    let nan = arm.forward_dynamics(&[f64::NAN, 0.2], &[0.0; 2], &[1.0, 1.0], &Vector3::zeros());
    assert!(nan.is_err());
    let _ = arm.forward_kinematics(&[0.0; 2]);
}

/// The generated functions against the run-time evaluator of the same
/// chain (`to_poe_chain()`, its own Newton–Euler in base-frame spatial
/// twists), entry by entry, relative to 1e-12.
fn agrees_with_run_time<A, B, const N: usize>(generated: &A, run_time: &B, seed: u64)
where
    A: Dynamics<N, Scalar = f64>,
    B: Dynamics<N, Scalar = f64>,
{
    let mut state = seed;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) * 6.0 - 3.0
    };
    let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-12 * scale.max(1.0);
    for _ in 0..50 {
        let th: [f64; N] = core::array::from_fn(|_| next());
        let thd: [f64; N] = core::array::from_fn(|_| next());
        let thdd: [f64; N] = core::array::from_fn(|_| next());
        let tau: [f64; N] = core::array::from_fn(|_| 5.0 * next());
        let g = Vector3::new(next(), next(), next()) * 4.0;
        let pairs = [
            (
                generated.inverse_dynamics(&th, &thd, &thdd, &g),
                run_time.inverse_dynamics(&th, &thd, &thdd, &g),
            ),
            (
                generated.gravity_torques(&th, &g),
                run_time.gravity_torques(&th, &g),
            ),
            (
                generated.bias_torques(&th, &thd, &g),
                run_time.bias_torques(&th, &thd, &g),
            ),
        ];
        for (a, b) in pairs {
            let scale = b.amax();
            for i in 0..N {
                assert!(
                    close(a[i], b[i], scale),
                    "generated {a} against run-time {b}"
                );
            }
        }
        let (a, b) = (generated.mass_matrix(&th), run_time.mass_matrix(&th));
        for (x, y) in a.iter().zip(b.iter()) {
            assert!(
                close(*x, *y, b.amax()),
                "generated M {a} against run-time {b}"
            );
        }
        let (a, b) = (
            generated.forward_dynamics(&th, &thd, &tau, &g).unwrap(),
            run_time.forward_dynamics(&th, &thd, &tau, &g).unwrap(),
        );
        // M⁻¹ amplifies rounding by M's condition number.
        for i in 0..N {
            assert!(
                (a[i] - b[i]).abs() <= 1e-9 * b.amax().max(1.0),
                "generated θ̈ {a} against {b}"
            );
        }
    }
}

#[test]
fn generated_dynamics_equal_the_run_time_evaluator() {
    let planar = PlanarRR {
        l1: 0.7,
        l2: 0.45,
        payload: 1.3,
    };
    agrees_with_run_time(&planar, &planar.to_poe_chain().unwrap(), 3);
    let scara = Scara { payload: 0.4 };
    agrees_with_run_time(&scara, &scara.to_poe_chain().unwrap(), 4);
}
