//! The run-time dynamics (`DynChain`) on random chains drawn by proptest:
//! revolute, prismatic and helical joints with random axes, random valid
//! bodies (a box of random size and mass at a random offset and
//! orientation) and armatures, at random θ, θ̇, θ̈ and gravity. Checked
//! against identities computed independently of the recursions: M
//! symmetric positive definite, τ = M θ̈ + bias, forward ∘ inverse =
//! identity, g(θ) = ∂V/∂θ from the bodies' poses (products of the joints'
//! exponentials), and C θ̇ = Ṁ θ̇ − ½ ∂(θ̇ᵀ M θ̇)/∂θ (Lagrange, from M alone).

use proptest::prelude::*;
use screwgen::nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use screwgen::{so3_exp, DynChain, Inertial, Joint, Se3};

/// One joint: kind (0 revolute, 1 prismatic, 2 helical), axis, point,
/// pitch, body (mass, offset, box sides, orientation) and armature.
type JointSpec = (
    u8,
    [f64; 3],
    [f64; 3],
    f64,
    (f64, [f64; 3], [f64; 3], [f64; 3]),
    f64,
);

fn joint_spec() -> impl Strategy<Value = JointSpec> {
    let vector = |r: f64| prop::array::uniform3(-r..r);
    (
        0u8..3,
        vector(1.0).prop_filter("an axis", |v| v.iter().map(|x| x * x).sum::<f64>() > 0.05),
        vector(1.0),
        -0.3..0.3,
        (
            0.1..5.0,
            vector(0.5),
            prop::array::uniform3(0.02..0.4),
            vector(3.0),
        ),
        0.0..0.1,
    )
}

fn joint(
    (kind, axis, point, pitch, (mass, offset, sides, turn), armature): &JointSpec,
) -> Joint<f64> {
    let axis = Vector3::from(*axis).normalize();
    let point = Vector3::from(*point);
    let joint = match kind {
        0 => Joint::revolute(axis, point),
        1 => Joint::prismatic(axis),
        _ => Joint::helical(axis, point, *pitch),
    };
    let [a, b, c] = *sides;
    let principal =
        Matrix3::from_diagonal(&Vector3::new(b * b + c * c, a * a + c * c, a * a + b * b))
            * (mass / 12.0);
    let rotation = so3_exp(&Vector3::from(*turn));
    let body = Inertial::new(
        *mass,
        point + Vector3::from(*offset),
        rotation * principal * rotation.transpose(),
    );
    joint.with_inertial(body).with_armature(*armature)
}

/// V(θ) = −Σ m_j g · c_j(θ), the bodies placed by the joints' exponentials.
fn potential(chain: &DynChain<f64>, theta: &[f64], gravity: &Vector3<f64>) -> f64 {
    let mut prefix = Se3::identity();
    let mut energy = 0.0;
    for (joint, &angle) in chain.joints().iter().zip(theta) {
        prefix = prefix * joint.exp(angle);
        let c = prefix.rotation * joint.inertial.center_of_mass + prefix.translation;
        energy -= joint.inertial.mass * gravity.dot(&c);
    }
    energy
}

fn shifted(theta: &[f64], direction: &[f64], h: f64) -> Vec<f64> {
    theta
        .iter()
        .zip(direction)
        .map(|(t, d)| t + h * d)
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn identities_hold_on_random_chains(
        specs in prop::collection::vec(joint_spec(), 1..7),
        values in prop::collection::vec(-2.0..2.0f64, 18),
        gravity in prop::array::uniform3(-10.0..10.0f64),
    ) {
        let joints: Vec<Joint<f64>> = specs.iter().map(joint).collect();
        let n = joints.len();
        let chain = DynChain::new(joints, Se3::identity()).unwrap();
        let (theta, rest) = values.split_at(n);
        let (theta_dot, rest) = rest.split_at(n);
        let theta_ddot = &rest[..n];
        let g = Vector3::from(gravity);

        let mass = chain.mass_matrix(theta);
        prop_assert_eq!(&mass, &mass.transpose());
        let eigenvalues = mass.clone().symmetric_eigen().eigenvalues;
        prop_assert!(eigenvalues.min() > 0.0, "{}", eigenvalues);
        let scale = mass.amax().max(1.0);

        let tau = chain.inverse_dynamics(theta, theta_dot, theta_ddot, &g);
        let bias = chain.bias_torques(theta, theta_dot, &g);
        let qdd = DVector::from_column_slice(theta_ddot);
        prop_assert!((&tau - (&mass * &qdd + &bias)).amax() < 1e-10 * scale * (1.0 + tau.amax()));

        let back = chain.forward_dynamics(theta, theta_dot, tau.as_slice(), &g).unwrap();
        let condition = eigenvalues.max() / eigenvalues.min();
        prop_assert!((&back - &qdd).amax() < 1e-13 * condition * (1.0 + qdd.amax()) + 1e-10,
            "{} vs {} (condition {condition:e})", back, qdd);

        let h = 1e-5;
        let gravity_torques = chain.gravity_torques(theta, &g);
        let qd = DVector::from_column_slice(theta_dot);
        let quadratic = |m: DMatrix<f64>| qd.dot(&(m * &qd));
        let m_dot = (chain.mass_matrix(&shifted(theta, theta_dot, h))
            - chain.mass_matrix(&shifted(theta, theta_dot, -h))) / (2.0 * h);
        let mut coriolis = &m_dot * &qd;
        for i in 0..n {
            let e: Vec<f64> = (0..n).map(|k| if k == i { 1.0 } else { 0.0 }).collect();
            let dv = (potential(&chain, &shifted(theta, &e, h), &g)
                - potential(&chain, &shifted(theta, &e, -h), &g)) / (2.0 * h);
            prop_assert!((gravity_torques[i] - dv).abs() < 1e-6 * (1.0 + dv.abs()),
                "g_{} {} vs dV {}", i, gravity_torques[i], dv);
            let gradient = (quadratic(chain.mass_matrix(&shifted(theta, &e, h)))
                - quadratic(chain.mass_matrix(&shifted(theta, &e, -h)))) / (2.0 * h);
            coriolis[i] -= 0.5 * gradient;
        }
        let measured = &bias - &gravity_torques;
        prop_assert!((&measured - &coriolis).amax() < 1e-5 * scale * (1.0 + qd.amax().powi(2)),
            "{} vs {}", measured, coriolis);
    }
}
