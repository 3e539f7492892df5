//! The inertial-parameter regressor on the catalog's arms.
//!
//! Against Pinocchio 4.1's rnea on the catalog's chains: Y(θ, θ̇, θ̈, g) π (π of the chain's own inertials, base
//! frame at θ = 0) plus the armature term diag(θ̈) a equals Pinocchio's τ, on
//! the data `robots/scripts/pinocchio_dynamics.py` recorded (random physical
//! inertials on every link, random gravity directions, random armatures).
//! Pinocchio parameterizes each body in its joint's frame; τ = Y π holds
//! either way, and that is what is compared.
//!
//! Base parameters: the UR5's and the Panda's counts (measured here, and
//! documented on `BaseParameters`), and Y_B π_B = Y π on fresh samples.

use std::path::PathBuf;

use screwgen::nalgebra::{DMatrix, DVector, Vector3};
use screwgen::DynChain;
use serde_json::Value;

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

fn strings(value: &Value) -> Vec<&str> {
    value
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_str().unwrap())
        .collect()
}

#[test]
fn y_pi_plus_the_armature_is_pinocchios_rnea() {
    let text = std::fs::read_to_string(data("tests/data/pinocchio_dynamics.json")).unwrap();
    let reference: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(reference["pinocchio"], "4.1.0");
    let mut chains = 0;
    for case in reference["cases"].as_array().unwrap() {
        let tips = strings(&case["tips"]);
        let [tip] = tips[..] else { continue };
        chains += 1;
        let file = data(case["urdf"].as_str().unwrap());
        let base = case["base"].as_str().unwrap();
        let chain = DynChain::<f64>::from_urdf_file(&file, base, tip).unwrap();
        let theirs = strings(&case["joints"]);
        // order[k]: our index of Pinocchio's k-th joint.
        let order: Vec<usize> = theirs
            .iter()
            .map(|name| chain.joint_names().iter().position(|n| n == name).unwrap())
            .collect();
        let ours_from = |values: &[f64]| {
            let mut permuted = vec![0.0; values.len()];
            for (k, &i) in order.iter().enumerate() {
                permuted[i] = values[k];
            }
            permuted
        };
        let armature = DVector::from_vec(ours_from(&numbers(&case["armature"])));
        let pi = chain.inertial_parameters();
        assert_eq!(pi.len(), 10 * chain.dof());
        for sample in case["samples"].as_array().unwrap() {
            let q = ours_from(&numbers(&sample["theta"]));
            let qd = ours_from(&numbers(&sample["theta_dot"]));
            let qdd = ours_from(&numbers(&sample["theta_ddot"]));
            let g = Vector3::from_column_slice(&numbers(&sample["gravity"]));
            let rnea = DVector::from_vec(ours_from(&numbers(&sample["rnea"])));
            let y = chain.joint_torque_regressor(&q, &qd, &qdd, &g);
            let tau = y * &pi + armature.component_mul(&DVector::from_column_slice(&qdd));
            let scale = rnea.amax().max(1.0);
            let difference = (tau - &rnea).amax();
            assert!(
                difference <= 1e-9 * scale,
                "{} from {base} to {tip}: Y π + a θ̈ against Pinocchio's rnea {rnea}: {difference:e}",
                case["urdf"]
            );
        }
    }
    // UR5, UR10, Panda, iiwa14, Cobra s600 and the G1's right arm twice.
    assert_eq!(chains, 7);
}

fn catalog(file: &str, base: &str, tip: &str) -> DynChain<f64> {
    DynChain::<f64>::from_urdf_file(data(&format!("urdf/{file}")), base, tip).unwrap()
}

/// b for the chain, and Y_B β π = Y π off the samples it was found on.
fn base_count(chain: &DynChain<f64>, inertials: &DynChain<f64>) -> usize {
    let g = Vector3::new(0.0, 0.0, -9.81);
    let base = chain.base_parameters(&g, 100, 23, 1e-9);
    // The same seed finds the same set; another seed as many (the set is
    // not unique: which of the columns that appear together is kept
    // depends on the samples).
    assert_eq!(chain.base_parameters(&g, 100, 23, 1e-9), base);
    assert_eq!(
        chain.base_parameters(&g, 100, 7, 1e-9).count(),
        base.count()
    );
    // A wide gap between the kept and the dropped: the tolerance barely matters.
    for tolerance in [1e-6, 1e-12] {
        assert_eq!(
            chain.base_parameters(&g, 100, 23, tolerance).count(),
            base.count()
        );
    }
    let pi = inertials.inertial_parameters();
    let pi_b = base.parameters(&pi);
    for s in 0..20 {
        let q: Vec<f64> = (0..chain.dof())
            .map(|i| ((i * 7 + s * 3) as f64).sin() * 3.0)
            .collect();
        let qd: Vec<f64> = (0..chain.dof())
            .map(|i| ((i * 5 + s) as f64).cos())
            .collect();
        let qdd: Vec<f64> = (0..chain.dof())
            .map(|i| ((i * 11 + s * 13) as f64).sin())
            .collect();
        let y: DMatrix<f64> = inertials.joint_torque_regressor(&q, &qd, &qdd, &g);
        let full = &y * &pi;
        let reduced = base.regressor(&y) * &pi_b;
        assert!((full - reduced).amax() < 1e-9 * y.amax().max(1.0));
    }
    base.count()
}

#[test]
fn base_parameters_of_the_ur5_and_the_panda() {
    // The catalog files have no inertials (the count needs only the
    // joints); the random inertials of tests/data/dynamics check the map.
    let ur5 = catalog("ur5.urdf", "base_link", "tool0");
    let ur5_bodies =
        DynChain::<f64>::from_urdf_file(data("tests/data/dynamics/ur5.urdf"), "base_link", "tool0")
            .unwrap();
    let panda = catalog("panda.urdf", "panda_link0", "panda_link8");
    let panda_bodies = DynChain::<f64>::from_urdf_file(
        data("tests/data/dynamics/panda.urdf"),
        "panda_link0",
        "panda_link8",
    )
    .unwrap();
    let (ur5_count, panda_count) = (
        base_count(&ur5, &ur5_bodies),
        base_count(&panda, &panda_bodies),
    );
    println!("base parameters: UR5 {ur5_count} of 60, Panda {panda_count} of 70");
    assert_eq!(ur5_count, 36);
    assert_eq!(panda_count, 43);
}
