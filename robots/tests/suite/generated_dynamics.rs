//! The generated dynamics (`#[chain(urdf = .., dynamics)]`) against
//! Pinocchio 4.1 on the catalog's arms, with the inertials of
//! `tests/data/dynamics/` and Pinocchio's answers in
//! `tests/data/pinocchio_dynamics.json` (see `pinocchio_dynamics.rs`, which
//! checks the run-time evaluators on the same data).
//!
//! Pinocchio's samples carry an armature per joint, which a URDF cannot
//! hold, so the generated chains have none: its M is crba less the
//! armatures, its τ rnea less armature · θ̈; gravity and bias torques do not
//! involve it, and forward dynamics is checked as M θ̈ = τ − bias.
//!
//! The generated regressor (`Regressor<N, 10 N>`, which `dynamics` also
//! implements) on the same samples: Y π + armature · θ̈ is Pinocchio's rnea
//! (Pinocchio's own regressor parameterizes each body in its joint's frame,
//! so Y π = τ is what compares), and Y and π equal the run-time
//! `PoeChain`'s (`to_poe_chain()`) to 1e-12.

use screwgen::nalgebra::Vector3;
use screwgen::nalgebra::{SMatrix, SVector};
use screwgen::{Dynamics, Kinematics, PoeChain, Regressor};
use serde_json::Value;

const TOLERANCE: f64 = 1e-9;

#[derive(Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/ur5.urdf",
    base = "base_link",
    tip = "tool0",
    dynamics
)]
struct Ur5;

#[derive(Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/ur10.urdf",
    base = "base_link",
    tip = "tool0",
    dynamics
)]
struct Ur10;

#[derive(Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/panda.urdf",
    base = "panda_link0",
    tip = "panda_link8",
    dynamics
)]
struct Panda;

#[derive(Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/iiwa14.urdf",
    base = "iiwa_link_0",
    tip = "iiwa_link_ee",
    dynamics
)]
struct Iiwa;

#[derive(Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/cobra_s600.urdf",
    base = "base_link",
    tip = "tool0",
    dynamics
)]
struct Cobra;

/// The G1's right arm from its torso, the rest of the humanoid held still.
#[derive(Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/g1_29dof.urdf",
    base = "torso_link",
    tip = "right_rubber_hand",
    dynamics
)]
struct G1RightArm;

/// The same arm from the pelvis: the waist's three joints too.
#[derive(Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/g1_29dof.urdf",
    base = "pelvis",
    tip = "right_rubber_hand",
    dynamics
)]
struct G1RightArmFromPelvis;

fn numbers(value: &Value) -> Vec<f64> {
    value
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn array<const N: usize>(value: &Value) -> [f64; N] {
    numbers(value).try_into().unwrap()
}

fn close(found: f64, expected: f64, scale: f64, what: &str) {
    assert!(
        (found - expected).abs() <= TOLERANCE * scale.max(1.0),
        "{what}: generated {found}, Pinocchio {expected}"
    );
}

/// Pinocchio's case of `urdf` from `base` to `tip`.
fn case(urdf: &str, base: &str, tip: &str) -> Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/pinocchio_dynamics.json"
    ))
    .unwrap();
    let data: Value = serde_json::from_str(&text).unwrap();
    data["cases"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| {
            c["urdf"].as_str().unwrap().ends_with(urdf)
                && c["base"] == base
                && c["tips"].as_array().unwrap().len() == 1
                && c["tips"][0] == tip
        })
        .unwrap_or_else(|| panic!("no Pinocchio case {urdf} {base} {tip}"))
        .clone()
}

/// Every sample of the case of `urdf` from `base` to `tip`.
fn check<K: Dynamics<N, Scalar = f64>, const N: usize>(arm: &K, urdf: &str, base: &str, tip: &str) {
    let case = case(urdf, base, tip);
    let armature = numbers(&case["armature"]);
    for sample in case["samples"].as_array().unwrap() {
        let th: [f64; N] = array(&sample["theta"]);
        let thd: [f64; N] = array(&sample["theta_dot"]);
        let thdd: [f64; N] = array(&sample["theta_ddot"]);
        let tau: [f64; N] = array(&sample["tau"]);
        let g = Vector3::from_column_slice(&numbers(&sample["gravity"]));
        let m = arm.mass_matrix(&th);
        let rows: Vec<Vec<f64>> = sample["mass_matrix"]
            .as_array()
            .unwrap()
            .iter()
            .map(numbers)
            .collect();
        let scale = rows.iter().flatten().fold(1.0f64, |s, x| s.max(x.abs()));
        for a in 0..N {
            for b in 0..N {
                let expected = rows[a][b] - if a == b { armature[a] } else { 0.0 };
                close(m[(a, b)], expected, scale, &format!("{urdf} M[{a}][{b}]"));
            }
        }
        let rnea = numbers(&sample["rnea"]);
        let found = arm.inverse_dynamics(&th, &thd, &thdd, &g);
        let scale = rnea.iter().fold(1.0f64, |s, x| s.max(x.abs()));
        for i in 0..N {
            let expected = rnea[i] - armature[i] * thdd[i];
            close(found[i], expected, scale, &format!("{urdf} τ[{i}]"));
        }
        for (key, found) in [
            ("gravity_torques", arm.gravity_torques(&th, &g)),
            ("bias_torques", arm.bias_torques(&th, &thd, &g)),
        ] {
            let expected = numbers(&sample[key]);
            let scale = expected.iter().fold(1.0f64, |s, x| s.max(x.abs()));
            for i in 0..N {
                close(found[i], expected[i], scale, &format!("{urdf} {key}[{i}]"));
            }
        }
        let acceleration = arm.forward_dynamics(&th, &thd, &tau, &g).unwrap();
        let residual = m * acceleration + arm.bias_torques(&th, &thd, &g);
        for i in 0..N {
            close(
                residual[i],
                tau[i],
                tau[i].abs(),
                &format!("{urdf} (M θ̈ + bias)[{i}]"),
            );
        }
    }
}

/// The generated regressor on every sample of the case: Y π + a θ̈ against
/// rnea, Y and π against `run_time` (the same chain's `to_poe_chain()`).
fn check_regressor<K, const N: usize, const P: usize>(
    arm: &K,
    run_time: &PoeChain<f64, N>,
    urdf: &str,
    base: &str,
    tip: &str,
) where
    K: Regressor<N, P, Scalar = f64>,
    PoeChain<f64, N>: Regressor<N, P, Scalar = f64>,
{
    let case = case(urdf, base, tip);
    let armature = numbers(&case["armature"]);
    let pi: SVector<f64, P> = arm.inertial_parameters();
    let expected_pi: SVector<f64, P> = run_time.inertial_parameters();
    assert!(
        (pi - expected_pi).amax() <= 1e-12 * expected_pi.amax(),
        "{urdf}: generated π {pi}, run-time {expected_pi}"
    );
    for sample in case["samples"].as_array().unwrap() {
        let th: [f64; N] = array(&sample["theta"]);
        let thd: [f64; N] = array(&sample["theta_dot"]);
        let thdd: [f64; N] = array(&sample["theta_ddot"]);
        let g = Vector3::from_column_slice(&numbers(&sample["gravity"]));
        let y: SMatrix<f64, N, P> = arm.joint_torque_regressor(&th, &thd, &thdd, &g);
        let expected: SMatrix<f64, N, P> = run_time.joint_torque_regressor(&th, &thd, &thdd, &g);
        let scale = expected.amax().max(1.0);
        for (index, (found, wanted)) in y.iter().zip(expected.iter()).enumerate() {
            assert!(
                (found - wanted).abs() <= 1e-12 * scale,
                "{urdf} Y[{}, {}]: generated {found}, run-time {wanted}",
                index % N,
                index / N
            );
        }
        let tau = y * pi;
        let rnea = numbers(&sample["rnea"]);
        let scale = rnea.iter().fold(1.0f64, |s, x| s.max(x.abs()));
        for i in 0..N {
            close(
                tau[i] + armature[i] * thdd[i],
                rnea[i],
                scale,
                &format!("{urdf} (Y π + a θ̈)[{i}]"),
            );
        }
    }
}

#[test]
fn generated_regressors_agree_with_pinocchio_and_the_run_time_one() {
    let poe = |chain: Result<PoeChain<f64, 6>, _>| chain.expect("a valid chain");
    check_regressor(
        &Ur5,
        &poe(Ur5.to_poe_chain()),
        "ur5.urdf",
        "base_link",
        "tool0",
    );
    check_regressor(
        &Ur10,
        &poe(Ur10.to_poe_chain()),
        "ur10.urdf",
        "base_link",
        "tool0",
    );
    let panda = Panda.to_poe_chain().unwrap();
    check_regressor(&Panda, &panda, "panda.urdf", "panda_link0", "panda_link8");
    let iiwa = Iiwa.to_poe_chain().unwrap();
    check_regressor(&Iiwa, &iiwa, "iiwa14.urdf", "iiwa_link_0", "iiwa_link_ee");
    let cobra = Cobra.to_poe_chain().unwrap();
    check_regressor(&Cobra, &cobra, "cobra_s600.urdf", "base_link", "tool0");
    let arm = G1RightArm.to_poe_chain().unwrap();
    check_regressor(
        &G1RightArm,
        &arm,
        "g1_29dof.urdf",
        "torso_link",
        "right_rubber_hand",
    );
    let arm = G1RightArmFromPelvis.to_poe_chain().unwrap();
    check_regressor(
        &G1RightArmFromPelvis,
        &arm,
        "g1_29dof.urdf",
        "pelvis",
        "right_rubber_hand",
    );
}

#[test]
fn generated_dynamics_agree_with_pinocchio() {
    check(&Ur5, "ur5.urdf", "base_link", "tool0");
    check(&Ur10, "ur10.urdf", "base_link", "tool0");
    check(&Panda, "panda.urdf", "panda_link0", "panda_link8");
    check(&Iiwa, "iiwa14.urdf", "iiwa_link_0", "iiwa_link_ee");
    check(&Cobra, "cobra_s600.urdf", "base_link", "tool0");
    check(
        &G1RightArm,
        "g1_29dof.urdf",
        "torso_link",
        "right_rubber_hand",
    );
    check(
        &G1RightArmFromPelvis,
        "g1_29dof.urdf",
        "pelvis",
        "right_rubber_hand",
    );
}
