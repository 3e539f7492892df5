//! The contract for a NaN or infinite joint value (issue 14, item 5), in
//! both evaluators (the generated code and the run-time `PoeChain` built by
//! `to_poe_chain()`), checked entry by entry against an oracle that does not
//! read the code: whether an entry depends on θ_j at all, found by
//! evaluating it at three finite values of θ_j.
//!
//! 1. Every entry that depends on θ_j is not finite when θ_j is not: NaN
//!    shows wherever it could change the answer (in particular in the pose).
//! 2. `spatial_jacobian` column i reads only θ_1 … θ_{i−1} and
//!    `body_jacobian` column i only θ_{i+1} … θ_N: those columns are the
//!    finite values whatever the other joints hold.
//! 3. Other entries that do not depend on θ_j may or may not read it (the
//!    generated code drops θ_j wherever its expression is constant in it);
//!    whatever they return when finite is the right value.

use nalgebra::SMatrix;
use screwgen::{Chain, PoeChain};
use screwgen_robots::{Panda, StanfordArm, Ur5};

/// Every output of a chain at θ, as one list of numbers.
fn outputs<C: Chain<N, Scalar = f64>, const N: usize>(chain: &C, theta: &[f64; N]) -> Vec<f64> {
    let all = chain.kinematics(theta);
    let mut values = Vec::new();
    values.extend(chain.forward_kinematics(theta).to_homogeneous().iter());
    values.extend(chain.spatial_jacobian(theta).iter());
    values.extend(chain.body_jacobian(theta).iter());
    values.extend(all.pose.to_homogeneous().iter());
    values.extend(all.spatial_jacobian.iter());
    values.extend(all.body_jacobian.iter());
    values
}

fn check_contract<C: Chain<N, Scalar = f64>, const N: usize>(name: &str, chain: &C) {
    let base: [f64; N] = core::array::from_fn(|i| 0.3 + 0.2 * i as f64);
    for j in 0..N {
        let at = |value: f64| {
            let mut theta = base;
            theta[j] = value;
            theta
        };
        let samples = [0.4, 1.7, -2.6].map(|value| outputs(chain, &at(value)));
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let theta = at(bad);
            let values = outputs(chain, &theta);
            for (k, &value) in values.iter().enumerate() {
                let depends = samples
                    .iter()
                    .any(|sample| (sample[k] - samples[0][k]).abs() > 1e-9);
                if depends {
                    assert!(!value.is_finite(), "{name}: θ{} = {bad}, output {k}", j + 1);
                } else if value.is_finite() {
                    assert!(
                        (value - samples[0][k]).abs() <= 1e-12,
                        "{name}: θ{} = {bad}, output {k}",
                        j + 1
                    );
                }
            }
            // Rule 2: the columns that never read θ_j.
            let spatial = chain.spatial_jacobian(&theta);
            let body = chain.body_jacobian(&theta);
            let finite_spatial = chain.spatial_jacobian(&base);
            let finite_body = chain.body_jacobian(&base);
            for i in 0..N {
                if i <= j {
                    assert_columns_equal(name, &spatial, &finite_spatial, i);
                }
                if i >= j {
                    assert_columns_equal(name, &body, &finite_body, i);
                }
            }
        }
    }
}

fn assert_columns_equal<const N: usize>(
    name: &str,
    ours: &SMatrix<f64, 6, N>,
    finite: &SMatrix<f64, 6, N>,
    column: usize,
) {
    let difference = (ours.column(column) - finite.column(column)).amax();
    assert!(difference <= 1e-12, "{name}: column {column}: {difference}");
}

fn both<C: Chain<N, Scalar = f64>, const N: usize>(
    name: &str,
    generated: &C,
    poe: &PoeChain<f64, N>,
) {
    check_contract(&format!("{name} (generated)"), generated);
    check_contract(&format!("{name} (PoeChain)"), poe);
}

#[test]
fn a_non_finite_angle_shows_wherever_it_matters_in_both_evaluators() {
    both("UR5", &Ur5, &Ur5.to_poe_chain().unwrap());
    both("Panda", &Panda, &Panda.to_poe_chain().unwrap());
    let stanford = StanfordArm { l0: 1.0, l1: 0.5 };
    both("Stanford", &stanford, &stanford.to_poe_chain().unwrap());
}

/// The case the probe found: the generated J^b ignores θ_1 (column 1 is
/// Ad⁻¹ of the suffix from joint 2), and so now does the run-time one.
#[test]
fn a_nan_first_angle_leaves_body_jacobians_finite_in_both_evaluators() {
    let poe = Ur5.to_poe_chain().unwrap();
    let theta = [f64::NAN, 0.2, 0.3, 0.4, 0.5, 0.6];
    let finite = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6];
    let generated = Ur5.body_jacobian(&theta);
    let runtime = poe.body_jacobian(&theta);
    assert!((generated - Ur5.body_jacobian(&finite)).amax() <= 1e-12);
    assert!((runtime - generated).amax() <= 1e-12);
    assert!(Ur5.forward_kinematics(&theta).translation.x.is_nan());
    assert!(poe.forward_kinematics(&theta).translation.x.is_nan());
}
