//! The regressor against the recursive Newton–Euler it linearizes: Y π is
//! inverse dynamics without the armature term, each column is the change
//! of τ when its parameter changes by one, and a payload's columns are the
//! change of τ when the payload is merged into the last body.

use nalgebra::{Matrix3, Matrix6, SMatrix, SVector, Vector3};

use crate::chain::joint::Joint;
use crate::dynamics::bodies::Work;
use crate::dynamics::newton_euler::inverse_dynamics;
use crate::dynamics::regressor::{armature_regressor, body_regressor, Regressor};
use crate::dynamics::traits::Dynamics;
use crate::geometry::bracket::se3_ad;
use crate::geometry::inertia::Inertial;
use crate::geometry::so3::so3_hat;
use crate::test_util::{random_body, random_chain, random_vector, with_bodies, Kind, Rng};

/// τ by Newton–Euler over joints as given (unchecked: a parameter moved
/// by one need not be a physical body), without armature.
fn rnea<const N: usize>(
    joints: &[Joint<f64>; N],
    q: &[f64; N],
    qd: &[f64; N],
    qdd: &[f64; N],
    g: &Vector3<f64>,
) -> SVector<f64, N> {
    let joints = joints.map(|joint| joint.with_armature(0.0));
    let mut work = [Work::new(); N];
    let mut tau = SVector::<f64, N>::zeros();
    inverse_dynamics(
        &joints[..],
        &mut work,
        q,
        Some(qd),
        Some(qdd),
        g,
        tau.as_mut_slice(),
    );
    tau
}

fn scale<const N: usize>(tau: &SVector<f64, N>) -> f64 {
    tau.amax().max(1.0)
}

#[test]
fn the_body_regressor_is_the_newton_euler_wrench() {
    let mut rng = Rng::new(23);
    for _ in 0..50 {
        // Any ten numbers: the map is linear, physical or not.
        let pi: [f64; 10] = random_vector(&mut rng, 2.0);
        let h = Vector3::new(pi[1], pi[2], pi[3]);
        let about_origin = Matrix3::new(
            pi[4], pi[5], pi[7], pi[5], pi[6], pi[8], pi[7], pi[8], pi[9],
        );
        let mut g = Matrix6::zeros();
        g.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * pi[0]));
        g.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-so3_hat(&h)));
        g.fixed_view_mut::<3, 3>(3, 0).copy_from(&so3_hat(&h));
        g.fixed_view_mut::<3, 3>(3, 3).copy_from(&about_origin);
        let (v, a) = (rng.twist(2.0), rng.twist(2.0));
        let wrench = g * a - se3_ad(&v).transpose() * g * v;
        let k = body_regressor(&v, &a);
        assert!((k * SVector::from(pi) - wrench).norm() < 1e-12 * wrench.norm().max(1.0));
    }
}

#[test]
fn parameters_round_trip_and_give_the_spatial_inertia() {
    let mut rng = Rng::new(5);
    for _ in 0..20 {
        let body = random_body(&mut rng);
        let pi = body.to_parameters();
        let back = Inertial::from_parameters(&pi);
        assert!((back.mass - body.mass).abs() < 1e-14);
        assert!((back.center_of_mass - body.center_of_mass).norm() < 1e-14);
        assert!((back.inertia - body.inertia).norm() < 1e-12);
        // The spatial inertia's lower-right block is I_O.
        let g = body.spatial_inertia();
        assert!((g[(3, 3)] - pi[4]).abs() < 1e-13 && (g[(4, 3)] - pi[5]).abs() < 1e-13);
        assert!((g[(4, 4)] - pi[6]).abs() < 1e-13 && (g[(5, 3)] - pi[7]).abs() < 1e-13);
        assert!((g[(5, 4)] - pi[8]).abs() < 1e-13 && (g[(5, 5)] - pi[9]).abs() < 1e-13);
    }
    assert_eq!(Inertial::<f64>::massless().to_parameters(), [0.0; 10]);
    assert_eq!(
        Inertial::from_parameters(&[0.0_f64; 10]),
        Inertial::massless()
    );
}

fn check_chain<const N: usize, const P: usize>(rng: &mut Rng, pattern: &[Kind]) {
    let chain = random_chain::<N>(rng, pattern);
    let chain = with_bodies(rng, chain);
    let pi: SVector<f64, P> = chain.inertial_parameters();
    for _ in 0..4 {
        let (q, qd, qdd) = (
            random_vector::<N>(rng, 3.0),
            random_vector::<N>(rng, 2.0),
            random_vector::<N>(rng, 2.0),
        );
        let g = rng.vector3(10.0);
        let y: SMatrix<f64, N, P> = chain.joint_torque_regressor(&q, &qd, &qdd, &g);
        let armature = SVector::from(chain.joints().map(|joint| joint.armature));
        let tau = chain.inverse_dynamics(&q, &qd, &qdd, &g);
        let without = tau - armature_regressor(&qdd) * armature;
        assert!(
            (y * pi - without).amax() < 1e-12 * scale(&tau),
            "Y π against τ − a θ̈: {:e}",
            (y * pi - without).amax()
        );
        // Each column: τ(π + e_k) − τ(π), exact up to rounding (τ is linear).
        let base = rnea(chain.joints(), &q, &qd, &qdd, &g);
        for k in 0..P {
            let (body, entry) = (k / 10, k % 10);
            let mut joints = *chain.joints();
            let mut parameters = joints[body].inertial.to_parameters();
            parameters[entry] += 1.0;
            joints[body].inertial = Inertial::from_parameters(&parameters);
            let column = rnea(&joints, &q, &qd, &qdd, &g) - base;
            let difference = (y.column(k) - column).amax();
            assert!(
                difference < 1e-11 * scale(&base),
                "column {k}: {difference:e}"
            );
        }
        // A payload in the tool frame: merged into the last body.
        let payload = random_body(rng);
        let y_p = chain.payload_regressor(&q, &qd, &qdd, &g);
        let mut joints = *chain.joints();
        let carried = payload.transformed(chain.home_pose()).to_parameters();
        let mut last = joints[N - 1].inertial.to_parameters();
        last.iter_mut().zip(carried).for_each(|(p, c)| *p += c);
        joints[N - 1].inertial = Inertial::from_parameters(&last);
        let change = rnea(&joints, &q, &qd, &qdd, &g) - base;
        let predicted = y_p * SVector::from(payload.to_parameters());
        assert!((predicted - change).amax() < 1e-11 * scale(&base));
    }
}

#[test]
fn y_pi_is_inverse_dynamics_on_random_chains() {
    let mut rng = Rng::new(2023);
    for _ in 0..5 {
        check_chain::<1, 10>(&mut rng, &[Kind::Any]);
        check_chain::<2, 20>(&mut rng, &[Kind::Revolute, Kind::Prismatic]);
        check_chain::<3, 30>(&mut rng, &[Kind::Helical, Kind::Any]);
        check_chain::<6, 60>(&mut rng, &[Kind::Revolute]);
        check_chain::<7, 70>(&mut rng, &[Kind::Any]);
    }
}

#[test]
fn dyn_chain_computes_what_poe_chain_does() {
    let mut rng = Rng::new(77);
    let chain = random_chain::<5>(&mut rng, &[Kind::Any]);
    let chain = with_bodies(&mut rng, chain);
    let dynamic = crate::chain::serial::dyn_chain::DynChain::from(chain);
    let (q, qd, qdd) = (
        random_vector::<5>(&mut rng, 3.0),
        random_vector::<5>(&mut rng, 2.0),
        random_vector::<5>(&mut rng, 2.0),
    );
    let g = rng.vector3(10.0);
    let y: SMatrix<f64, 5, 50> = chain.joint_torque_regressor(&q, &qd, &qdd, &g);
    let pi: SVector<f64, 50> = chain.inertial_parameters();
    assert_eq!(
        dynamic.joint_torque_regressor(&q, &qd, &qdd, &g).as_slice(),
        y.as_slice()
    );
    assert_eq!(dynamic.inertial_parameters().as_slice(), pi.as_slice());
    assert_eq!(
        dynamic.payload_regressor(&q, &qd, &qdd, &g).as_slice(),
        chain.payload_regressor(&q, &qd, &qdd, &g).as_slice()
    );
}
