//! The run-time inertial-parameter regressor on random chains drawn by
//! proptest (revolute, prismatic and helical joints, random physical
//! bodies, random armatures): Y π plus the armature term is inverse
//! dynamics, at random θ, θ̇, θ̈ and gravity.

use proptest::prelude::*;
use screwgen::nalgebra::{DVector, Matrix3, Vector3};
use screwgen::{DynChain, Inertial, Joint, Se3};

fn vector(scale: f64) -> impl Strategy<Value = Vector3<f64>> {
    prop::array::uniform3(-scale..scale).prop_map(Vector3::from)
}

/// A unit axis (a random direction, never near zero before normalizing).
fn axis() -> impl Strategy<Value = Vector3<f64>> {
    vector(1.0)
        .prop_filter("not too short", |v| v.norm() > 0.1)
        .prop_map(|v| v.normalize())
}

/// A rigid body: three point masses around a centre, plus a small sphere.
fn body() -> impl Strategy<Value = Inertial<f64>> {
    (
        vector(1.0),
        prop::array::uniform3((0.1..2.0f64, vector(0.3))),
    )
        .prop_map(|(centre, points)| {
            let mass: f64 = points.iter().map(|(m, _)| m).sum();
            let com = points
                .iter()
                .map(|(m, p)| (centre + p) * *m)
                .sum::<Vector3<f64>>()
                / mass;
            let mut inertia = Matrix3::identity() * (0.01 * mass);
            for (m, p) in &points {
                let d = centre + p - com;
                inertia += (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * *m;
            }
            Inertial::new(mass, com, inertia)
        })
}

fn joint() -> impl Strategy<Value = Joint<f64>> {
    (
        0..3u8,
        axis(),
        vector(1.0),
        -0.3..0.3f64,
        body(),
        0.0..0.1f64,
    )
        .prop_map(|(kind, axis, point, pitch, body, armature)| {
            let joint = match kind {
                0 => Joint::revolute(axis, point),
                1 => Joint::prismatic(axis),
                _ => Joint::helical(axis, point, pitch),
            };
            joint.with_inertial(body).with_armature(armature)
        })
}

fn chain() -> impl Strategy<Value = DynChain<f64>> {
    (prop::collection::vec(joint(), 1..=7), vector(1.0)).prop_map(|(joints, offset)| {
        let home = Se3::from_parts(Matrix3::identity(), offset);
        DynChain::new(joints, home).unwrap()
    })
}

/// A chain, a configuration (θ, θ̇, θ̈) of its length, and gravity.
type Case = (DynChain<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vector3<f64>);

fn case() -> impl Strategy<Value = Case> {
    chain().prop_flat_map(|chain| {
        let n = chain.dof();
        (
            Just(chain),
            prop::collection::vec(-3.0..3.0f64, n),
            prop::collection::vec(-2.0..2.0f64, n),
            prop::collection::vec(-2.0..2.0f64, n),
            vector(10.0),
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn y_pi_is_inverse_dynamics((chain, q, qd, qdd, g) in case()) {
        let y = chain.joint_torque_regressor(&q, &qd, &qdd, &g);
        prop_assert_eq!(y.shape(), (chain.dof(), 10 * chain.dof()));
        let armature = DVector::from_iterator(chain.dof(), chain.joints().iter().map(|j| j.armature));
        let tau = chain.inverse_dynamics(&q, &qd, &qdd, &g);
        let without = &tau - armature.component_mul(&DVector::from_column_slice(&qdd));
        let difference = (y * chain.inertial_parameters() - without).amax();
        prop_assert!(difference <= 1e-12 * tau.amax().max(1.0), "{:e}", difference);
    }
}
