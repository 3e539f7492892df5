//! The run-time dynamics (`DynChain`, `DynTree`) against Pinocchio 4.1 on the
//! catalog's arms and trees: inverse dynamics (rnea), the mass matrix
//! (crba), gravity (computeGeneralizedGravity), bias (nonLinearEffects) and
//! forward dynamics (aba), at random θ, θ̇, θ̈, τ and gravity directions,
//! with a random armature per joint.
//!
//! The catalog's URDFs have no inertials: `robots/scripts/pinocchio_dynamics.py`
//! gives every link a random physical one (some stay massless), writes the
//! files to `tests/data/dynamics/` and Pinocchio's answers, on its reduced
//! model (joints off the chain locked at zero), to
//! `tests/data/pinocchio_dynamics.json`. No Python at `cargo test` time.

use std::path::PathBuf;

use screwgen::nalgebra::{DMatrix, DVector, Vector3};
use screwgen::{DynChain, DynTree, DynamicsError};
use serde_json::Value;

const TOLERANCE: f64 = 1e-9;

fn data(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn numbers(value: &Value) -> Vec<f64> {
    value
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// The five methods, whichever evaluator.
trait Model {
    fn names(&self) -> Vec<String>;
    fn inverse(&self, q: &[f64], qd: &[f64], qdd: &[f64], g: &Vector3<f64>) -> DVector<f64>;
    fn mass(&self, q: &[f64]) -> DMatrix<f64>;
    fn gravity(&self, q: &[f64], g: &Vector3<f64>) -> DVector<f64>;
    fn bias(&self, q: &[f64], qd: &[f64], g: &Vector3<f64>) -> DVector<f64>;
    fn forward(
        &self,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
        g: &Vector3<f64>,
    ) -> Result<DVector<f64>, DynamicsError>;
}

impl Model for DynChain<f64> {
    fn names(&self) -> Vec<String> {
        self.joint_names().to_vec()
    }
    fn inverse(&self, q: &[f64], qd: &[f64], qdd: &[f64], g: &Vector3<f64>) -> DVector<f64> {
        self.inverse_dynamics(q, qd, qdd, g)
    }
    fn mass(&self, q: &[f64]) -> DMatrix<f64> {
        self.mass_matrix(q)
    }
    fn gravity(&self, q: &[f64], g: &Vector3<f64>) -> DVector<f64> {
        self.gravity_torques(q, g)
    }
    fn bias(&self, q: &[f64], qd: &[f64], g: &Vector3<f64>) -> DVector<f64> {
        self.bias_torques(q, qd, g)
    }
    fn forward(
        &self,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
        g: &Vector3<f64>,
    ) -> Result<DVector<f64>, DynamicsError> {
        self.forward_dynamics(q, qd, tau, g)
    }
}

impl Model for DynTree<f64> {
    fn names(&self) -> Vec<String> {
        self.joint_names().to_vec()
    }
    fn inverse(&self, q: &[f64], qd: &[f64], qdd: &[f64], g: &Vector3<f64>) -> DVector<f64> {
        self.inverse_dynamics(q, qd, qdd, g)
    }
    fn mass(&self, q: &[f64]) -> DMatrix<f64> {
        self.mass_matrix(q)
    }
    fn gravity(&self, q: &[f64], g: &Vector3<f64>) -> DVector<f64> {
        self.gravity_torques(q, g)
    }
    fn bias(&self, q: &[f64], qd: &[f64], g: &Vector3<f64>) -> DVector<f64> {
        self.bias_torques(q, qd, g)
    }
    fn forward(
        &self,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
        g: &Vector3<f64>,
    ) -> Result<DVector<f64>, DynamicsError> {
        self.forward_dynamics(q, qd, tau, g)
    }
}

/// The chain or tree of `case`, with Pinocchio's armatures (by joint name).
fn load(case: &Value) -> Box<dyn Model> {
    let file = data(case["urdf"].as_str().unwrap());
    let base = case["base"].as_str().unwrap();
    let tips: Vec<&str> = case["tips"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t.as_str().unwrap())
        .collect();
    let names: Vec<&str> = case["joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect();
    let armature = numbers(&case["armature"]);
    let armature_of = |name: &str| armature[names.iter().position(|n| *n == name).unwrap()];
    if let [tip] = tips[..] {
        let chain = DynChain::<f64>::from_urdf_file(&file, base, tip).unwrap();
        let joints = (chain.joints().iter().zip(chain.joint_names()))
            .map(|(joint, name)| joint.with_armature(armature_of(name)))
            .collect();
        let names = chain.joint_names().to_vec();
        Box::new(
            DynChain::new(joints, *chain.home_pose())
                .unwrap()
                .with_joint_names(names),
        )
    } else {
        let tree = DynTree::<f64>::from_urdf_file(&file, base, &tips).unwrap();
        assert!(tree.joints().iter().all(|j| j.mimic.is_none()));
        let joints = (tree.joints().iter().zip(tree.joint_names()))
            .map(|(tree_joint, name)| {
                let mut tree_joint = *tree_joint;
                tree_joint.joint.armature = armature_of(name);
                tree_joint
            })
            .collect();
        let names = tree.joint_names().to_vec();
        Box::new(
            DynTree::new(joints, tree.frames().to_vec())
                .unwrap()
                .with_joint_names(names),
        )
    }
}

fn close(what: &str, ours: f64, theirs: f64, scale: f64) {
    assert!(
        (ours - theirs).abs() <= TOLERANCE * scale,
        "{what}: ours {ours}, Pinocchio {theirs} (difference {:e})",
        (ours - theirs).abs()
    );
}

fn check_vector(what: &str, ours: &DVector<f64>, theirs: &[f64], order: &[usize]) {
    let scale = theirs.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
    for (k, &i) in order.iter().enumerate() {
        close(&format!("{what}[{k}]"), ours[i], theirs[k], scale);
    }
}

#[test]
fn the_run_time_dynamics_is_pinocchios() {
    let text = std::fs::read_to_string(data("tests/data/pinocchio_dynamics.json")).unwrap();
    let reference: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(reference["pinocchio"], "4.1.0");
    let cases = reference["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 9);
    for case in cases {
        let model = load(case);
        let label = format!("{} from {} to {}", case["urdf"], case["base"], case["tips"]);
        let theirs: Vec<&str> = case["joints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| n.as_str().unwrap())
            .collect();
        let ours = model.names();
        assert_eq!(ours.len(), theirs.len(), "{label}");
        // order[k]: our index of Pinocchio's k-th joint.
        let order: Vec<usize> = theirs
            .iter()
            .map(|name| ours.iter().position(|n| n == name).unwrap())
            .collect();
        let ours_from = |values: &[f64]| {
            let mut permuted = vec![0.0; values.len()];
            for (k, &i) in order.iter().enumerate() {
                permuted[i] = values[k];
            }
            permuted
        };
        for sample in case["samples"].as_array().unwrap() {
            let q = ours_from(&numbers(&sample["theta"]));
            let qd = ours_from(&numbers(&sample["theta_dot"]));
            let qdd = ours_from(&numbers(&sample["theta_ddot"]));
            let tau = ours_from(&numbers(&sample["tau"]));
            let g = Vector3::from_column_slice(&numbers(&sample["gravity"]));
            check_vector(
                &format!("{label}: rnea"),
                &model.inverse(&q, &qd, &qdd, &g),
                &numbers(&sample["rnea"]),
                &order,
            );
            check_vector(
                &format!("{label}: gravity"),
                &model.gravity(&q, &g),
                &numbers(&sample["gravity_torques"]),
                &order,
            );
            check_vector(
                &format!("{label}: bias"),
                &model.bias(&q, &qd, &g),
                &numbers(&sample["bias_torques"]),
                &order,
            );
            let forward = model.forward(&q, &qd, &tau, &g).unwrap();
            check_vector(
                &format!("{label}: aba"),
                &forward,
                &numbers(&sample["aba"]),
                &order,
            );
            let mass = model.mass(&q);
            let rows: Vec<Vec<f64>> = sample["mass_matrix"]
                .as_array()
                .unwrap()
                .iter()
                .map(numbers)
                .collect();
            let scale = rows.iter().flatten().fold(1.0_f64, |m, x| m.max(x.abs()));
            for (a, &i) in order.iter().enumerate() {
                for (b, &j) in order.iter().enumerate() {
                    close(
                        &format!("{label}: M[{a}][{b}]"),
                        mass[(i, j)],
                        rows[a][b],
                        scale,
                    );
                }
            }
        }
    }
}
