//! The generated dynamics of trees (`#[chain(urdf = .., frames = [..],
//! dynamics)]`) against Pinocchio 4.1 and the run-time `DynTree`: a
//! dual-arm Baxter with its head, and a humanoid's upper body (the G1's two
//! arms) on its fixed torso, with the inertials of `tests/data/dynamics/`
//! and Pinocchio's answers in `tests/data/pinocchio_dynamics.json`.
//!
//! Pinocchio orders the joints its own way: they are matched by name. Its
//! samples carry an armature per joint, which a URDF cannot hold, so the
//! generated trees have none: their M is crba less the armatures, τ rnea
//! less armature · θ̈; gravity and bias do not involve it; forward dynamics
//! is checked as (M + A) θ̈ = τ − bias, i.e. the generated forward dynamics
//! of τ − A · aba is aba.

use screwgen::nalgebra::{SMatrix, SVector, Vector3};
use screwgen::{DynTree, DynamicsError, Kinematics};
use serde_json::Value;

const TOLERANCE: f64 = 1e-9;

/// Baxter's two arms and its head (15 joints, the grippers rigid).
#[derive(Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/baxter.urdf",
    base = "base",
    frames = ["right_gripper", "left_gripper", "head"],
    dynamics
)]
struct Baxter;

/// The G1's arms from its torso: the legs and waist held still (14 joints).
#[derive(Kinematics)]
#[chain(
    urdf = "tests/data/dynamics/g1_29dof.urdf",
    base = "torso_link",
    frames = ["left_rubber_hand", "right_rubber_hand"],
    dynamics
)]
struct G1Arms;

type Theta<const N: usize> = [f64; N];
type Inverse<'a, const N: usize> =
    dyn Fn(&Theta<N>, &Theta<N>, &Theta<N>, &Vector3<f64>) -> SVector<f64, N> + 'a;
type Mass<'a, const N: usize> = dyn Fn(&Theta<N>) -> SMatrix<f64, N, N> + 'a;
type Gravity<'a, const N: usize> = dyn Fn(&Theta<N>, &Vector3<f64>) -> SVector<f64, N> + 'a;
type Bias<'a, const N: usize> = dyn Fn(&Theta<N>, &Theta<N>, &Vector3<f64>) -> SVector<f64, N> + 'a;
type Forward<'a, const N: usize> = dyn Fn(&Theta<N>, &Theta<N>, &Theta<N>, &Vector3<f64>) -> Result<SVector<f64, N>, DynamicsError>
    + 'a;

/// The five functions of an evaluator, fixed sizes.
struct Functions<'a, const N: usize> {
    inverse: &'a Inverse<'a, N>,
    mass: &'a Mass<'a, N>,
    gravity: &'a Gravity<'a, N>,
    bias: &'a Bias<'a, N>,
    forward: &'a Forward<'a, N>,
}

macro_rules! generated {
    ($model:expr) => {
        Functions {
            inverse: &|a, b, c, g| $model.inverse_dynamics(a, b, c, g),
            mass: &|a| $model.mass_matrix(a),
            gravity: &|a, g| $model.gravity_torques(a, g),
            bias: &|a, b, g| $model.bias_torques(a, b, g),
            forward: &|a, b, c, g| $model.forward_dynamics(a, b, c, g),
        }
    };
}

macro_rules! run_time {
    ($model:expr) => {
        Functions {
            inverse: &|a, b, c, g| fixed($model.inverse_dynamics(a, b, c, g).as_slice()),
            mass: &|a| SMatrix::from_column_slice($model.mass_matrix(a).as_slice()),
            gravity: &|a, g| fixed($model.gravity_torques(a, g).as_slice()),
            bias: &|a, b, g| fixed($model.bias_torques(a, b, g).as_slice()),
            forward: &|a, b, c, g| {
                $model
                    .forward_dynamics(a, b, c, g)
                    .map(|x| fixed(x.as_slice()))
            },
        }
    };
}

fn fixed<const N: usize>(values: &[f64]) -> SVector<f64, N> {
    SVector::from_column_slice(values)
}

fn numbers(value: &Value) -> Vec<f64> {
    value
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn close(found: f64, expected: f64, scale: f64, tolerance: f64, what: &str) {
    assert!(
        (found - expected).abs() <= tolerance * scale.max(1.0),
        "{what}: generated {found}, expected {expected}"
    );
}

fn scale_of(values: &[f64]) -> f64 {
    values.iter().fold(1.0f64, |s, x| s.max(x.abs()))
}

/// Every sample of the Pinocchio case of `urdf` from `base` to `tips`, and
/// the run-time `DynTree` of the same file at the same inputs.
fn check<const N: usize>(
    tree: &Functions<N>,
    names: [&str; N],
    urdf: &str,
    base: &str,
    tips: &[&str],
) {
    let path = format!("{}/tests/data/dynamics/{urdf}", env!("CARGO_MANIFEST_DIR"));
    let loaded = DynTree::<f64>::from_urdf_file(&path, base, tips).unwrap();
    assert_eq!(loaded.joint_names(), names);
    let run_time: Functions<N> = run_time!(loaded);
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/pinocchio_dynamics.json"
    ))
    .unwrap();
    let data: Value = serde_json::from_str(&text).unwrap();
    let case = data["cases"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| {
            let listed: Vec<&str> = (c["tips"].as_array().unwrap().iter())
                .map(|t| t.as_str().unwrap())
                .collect();
            c["urdf"].as_str().unwrap().ends_with(urdf) && c["base"] == base && listed == tips
        })
        .unwrap_or_else(|| panic!("no Pinocchio case {urdf} {base} {tips:?}"));
    // Our joint a is Pinocchio's joint order[a].
    let pinocchio_names: Vec<&str> = (case["joints"].as_array().unwrap().iter())
        .map(|n| n.as_str().unwrap())
        .collect();
    let order: [usize; N] = names.map(|name| {
        pinocchio_names
            .iter()
            .position(|n| *n == name)
            .unwrap_or_else(|| panic!("{urdf}: Pinocchio has no joint {name}"))
    });
    let ours = |values: &[f64]| -> [f64; N] { order.map(|k| values[k]) };
    let armature = ours(&numbers(&case["armature"]));
    let samples = case["samples"].as_array().unwrap();
    assert!(!samples.is_empty());
    for sample in samples {
        let th = ours(&numbers(&sample["theta"]));
        let thd = ours(&numbers(&sample["theta_dot"]));
        let thdd = ours(&numbers(&sample["theta_ddot"]));
        let tau = ours(&numbers(&sample["tau"]));
        let g = Vector3::from_column_slice(&numbers(&sample["gravity"]));
        // Against Pinocchio.
        let m = (tree.mass)(&th);
        let rows: Vec<Vec<f64>> = (sample["mass_matrix"].as_array().unwrap().iter())
            .map(numbers)
            .collect();
        let scale = scale_of(&rows.concat());
        for a in 0..N {
            for b in 0..N {
                let expected = rows[order[a]][order[b]] - if a == b { armature[a] } else { 0.0 };
                let what = format!("{urdf} M[{}][{}]", names[a], names[b]);
                close(m[(a, b)], expected, scale, TOLERANCE, &what);
            }
        }
        let rnea = ours(&numbers(&sample["rnea"]));
        let found = (tree.inverse)(&th, &thd, &thdd, &g);
        for a in 0..N {
            let expected = rnea[a] - armature[a] * thdd[a];
            let what = format!("{urdf} τ[{}]", names[a]);
            close(found[a], expected, scale_of(&rnea), TOLERANCE, &what);
        }
        for (key, found) in [
            ("gravity_torques", (tree.gravity)(&th, &g)),
            ("bias_torques", (tree.bias)(&th, &thd, &g)),
        ] {
            let expected = ours(&numbers(&sample[key]));
            for a in 0..N {
                let what = format!("{urdf} {key}[{}]", names[a]);
                close(found[a], expected[a], scale_of(&expected), TOLERANCE, &what);
            }
        }
        let aba = ours(&numbers(&sample["aba"]));
        let rotors: [f64; N] = core::array::from_fn(|a| tau[a] - armature[a] * aba[a]);
        let found = (tree.forward)(&th, &thd, &rotors, &g).unwrap();
        for a in 0..N {
            let what = format!("{urdf} θ̈[{}]", names[a]);
            close(found[a], aba[a], scale_of(&aba), 1e-7, &what);
        }
        // Against the run-time tree, to 1e-12.
        let same = |found: &[f64], expected: &[f64], what: &str| {
            let scale = scale_of(expected);
            for (a, (x, y)) in found.iter().zip(expected).enumerate() {
                close(
                    *x,
                    *y,
                    scale,
                    1e-12,
                    &format!("{urdf} {what}[{a}] (DynTree)"),
                );
            }
        };
        same(m.as_slice(), (run_time.mass)(&th).as_slice(), "M");
        let inverse = (tree.inverse)(&th, &thd, &thdd, &g);
        same(
            inverse.as_slice(),
            (run_time.inverse)(&th, &thd, &thdd, &g).as_slice(),
            "τ",
        );
        same(
            (tree.gravity)(&th, &g).as_slice(),
            (run_time.gravity)(&th, &g).as_slice(),
            "g",
        );
        same(
            (tree.bias)(&th, &thd, &g).as_slice(),
            (run_time.bias)(&th, &thd, &g).as_slice(),
            "bias",
        );
        let forward = (tree.forward)(&th, &thd, &tau, &g).unwrap();
        let expected = (run_time.forward)(&th, &thd, &tau, &g).unwrap();
        let scale = expected.amax().max(1.0);
        assert!(
            (forward - expected).amax() <= 1e-9 * scale,
            "{urdf} θ̈: generated {forward}, DynTree {expected}"
        );
        // Identities: M symmetric positive definite, τ = M θ̈ + bias.
        assert_eq!(m, m.transpose());
        assert!(m.cholesky().is_some());
        let residual = m * SVector::from(thdd) + (tree.bias)(&th, &thd, &g);
        same(residual.as_slice(), inverse.as_slice(), "M θ̈ + bias");
    }
}

#[test]
fn a_dual_arm_baxter_agrees_with_pinocchio() {
    check(
        &generated!(Baxter),
        Baxter::JOINT_NAMES,
        "baxter.urdf",
        "base",
        &["right_gripper", "left_gripper", "head"],
    );
}

#[test]
fn a_humanoid_upper_body_on_its_torso_agrees_with_pinocchio() {
    check(
        &generated!(G1Arms),
        G1Arms::JOINT_NAMES,
        "g1_29dof.urdf",
        "torso_link",
        &["left_rubber_hand", "right_rubber_hand"],
    );
}
