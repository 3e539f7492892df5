//! `#[chain(.., frames = [..], dynamics)]`: a tree's generated dynamics
//! (inherent `inverse_dynamics`, `mass_matrix`, `gravity_torques`,
//! `bias_torques`, `forward_dynamics`) against the run-time `PoeTree` of
//! the same tree (`to_poe_tree()`, and a `DynTree` of its joints),
//! to 1e-12 at random θ, θ̇, θ̈, τ and gravity; and against its identities
//! (M symmetric positive definite, τ = M θ̈ + bias, forward ∘ inverse = id).
//! Mimic joints with multipliers −1, ½ (prismatic) and 2 (with an offset),
//! helical and prismatic joints, fields and armatures.
#![deny(warnings)]

use screwgen::nalgebra::{DVector, SMatrix, SVector, Vector3};
use screwgen::{DynTree, DynamicsError, Kinematics, PoeTree};
use screwgen_testkit::Rng;

/// A waist with two arms and a head in the attribute syntax: a helical
/// joint on a tilted axis, a prismatic one, a payload mass and an arm length
/// as fields, armatures on two joints.
#[derive(Kinematics)]
#[chain(
    revolute(name = "waist", omega = [0, 0, 1], q = [0, 0, 0], mass = 5, com = [0.01, 0, 0.3],
             inertia = [[0.2, 0, 0.01], [0, 0.2, 0], [0.01, 0, 0.05]], armature = 0.05),
    revolute(name = "left_shoulder", parent = "waist", omega = [0, 1, 0], q = [0, 0.2, 1],
             mass = 1.2, com = [upper / 2, 0.2, 1], inertia = [[0.01, 0, 0], [0, 0.012, 0.001], [0, 0.001, 0.01]]),
    helical(name = "left_screw", parent = "left_shoulder", omega = [0.6, 0, 0.8], q = [upper, 0.2, 1],
            pitch = 0.02, mass = payload, com = [upper + 0.1, 0.25, 1], armature = 0.01),
    revolute(name = "right_shoulder", parent = "waist", omega = [0, 1, 0], q = [0, -0.2, 1],
             mass = 1.1, com = [0.15, -0.2, 1.0], inertia = [[0.01, 0, 0], [0, 0.011, 0], [0, 0, 0.009]]),
    prismatic(name = "right_slide", parent = "right_shoulder", v = [1, 0, 0], mass = 0.7,
              com = [upper, -0.2, 1], inertia = [[0.001, 0, 0], [0, 0.002, 0], [0, 0, 0.002]]),
    revolute(name = "neck", parent = "waist", omega = [1, 0, 0], q = [0, 0, 1.3], mass = 2,
             com = [0.02, 0, 1.4], inertia = [[0.01, 0, 0], [0, 0.01, 0], [0, 0, 0.008]]),
    frame(name = "left_hand", parent = "left_screw", g0(translation = [upper + 0.2, 0.2, 1])),
    frame(name = "right_hand", parent = "right_slide", g0(translation = [upper, -0.2, 1])),
    frame(name = "head", parent = "neck", g0(translation = [0, 0, 1.5])),
    dynamics,
)]
struct TwoArms {
    upper: f64,
    payload: f64,
}

/// A URDF tree with mimic joints (see the fixture's comment).
#[derive(Kinematics)]
#[chain(
    urdf = "fixtures/dynamics_tree.urdf",
    base = "base",
    frames = ["left_tool", "left_slider", "right_lower", "finger"],
    dynamics
)]
struct Mimics;

/// The same file with the massless tip listed: `right_wrist` moves no mass.
#[derive(Kinematics)]
#[chain(
    urdf = "fixtures/dynamics_tree.urdf",
    base = "base",
    frames = ["right_tip", "left_lower"],
    dynamics
)]
struct MasslessTip;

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

macro_rules! functions {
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

/// `DynTree`'s five as fixed-size results.
macro_rules! dyn_functions {
    ($model:expr, $n:literal) => {
        Functions::<$n> {
            inverse: &|a, b, c, g| fixed($model.inverse_dynamics(a, b, c, g)),
            mass: &|a| {
                $model
                    .mass_matrix(a)
                    .fixed_view::<$n, $n>(0, 0)
                    .into_owned()
            },
            gravity: &|a, g| fixed($model.gravity_torques(a, g)),
            bias: &|a, b, g| fixed($model.bias_torques(a, b, g)),
            forward: &|a, b, c, g| $model.forward_dynamics(a, b, c, g).map(fixed),
        }
    };
}

fn fixed<const N: usize>(v: DVector<f64>) -> SVector<f64, N> {
    SVector::from_column_slice(v.as_slice())
}

/// The kit's generator with the draws this test makes.
struct Random(Rng);

impl Random {
    fn new(seed: u64) -> Self {
        Self(Rng::new(seed))
    }
    fn array<const N: usize>(&mut self, scale: f64) -> [f64; N] {
        self.0.array(-scale, scale)
    }
    fn gravity(&mut self) -> Vector3<f64> {
        Vector3::from(self.0.array::<3>(-1.0, 1.0)).normalize() * 9.81
    }
}

/// Equal to 1e-12 of the larger of 1 and the reference's largest entry.
#[track_caller]
fn assert_close<const R: usize, const C: usize>(
    found: &SMatrix<f64, R, C>,
    expected: &SMatrix<f64, R, C>,
    what: &str,
) {
    screwgen_testkit::assert_relative(found, expected, 1e-12, what);
}

/// `generated` equals `reference` at random inputs, and its identities hold.
fn check<const N: usize>(generated: &Functions<N>, reference: &Functions<N>, seed: u64) {
    let mut random = Random::new(seed);
    for _ in 0..40 {
        let theta = random.array::<N>(3.0);
        let (rate, acceleration) = (random.array::<N>(2.0), random.array::<N>(4.0));
        let torque = random.array::<N>(10.0);
        let g = random.gravity();
        let tau = (generated.inverse)(&theta, &rate, &acceleration, &g);
        assert_close(
            &tau,
            &(reference.inverse)(&theta, &rate, &acceleration, &g),
            "τ",
        );
        let m = (generated.mass)(&theta);
        assert_close(&m, &(reference.mass)(&theta), "M");
        let gravity = (generated.gravity)(&theta, &g);
        assert_close(&gravity, &(reference.gravity)(&theta, &g), "g");
        let bias = (generated.bias)(&theta, &rate, &g);
        assert_close(&bias, &(reference.bias)(&theta, &rate, &g), "bias");
        let forward = (generated.forward)(&theta, &rate, &torque, &g).unwrap();
        let expected = (reference.forward)(&theta, &rate, &torque, &g).unwrap();
        assert!(
            (forward - expected).amax() <= 1e-9 * expected.amax().max(1.0),
            "θ̈: generated {forward}, run-time {expected}"
        );
        // The identities.
        assert_eq!(m, m.transpose());
        assert!(m.cholesky().is_some(), "M positive definite: {m}");
        let accelerations = SVector::from(acceleration);
        assert_close(&(m * accelerations + bias), &tau, "M θ̈ + bias");
        assert_close(
            &(generated.bias)(&theta, &[0.0; N], &g),
            &gravity,
            "bias at rest",
        );
        let back = (generated.forward)(&theta, &rate, &tau.into(), &g).unwrap();
        assert!(
            (back - accelerations).amax() <= 1e-9 * accelerations.amax(),
            "forward ∘ inverse: {back} for {accelerations}"
        );
    }
}

#[test]
fn an_attribute_tree_is_its_poe_tree() {
    let robot = TwoArms {
        upper: 0.35,
        payload: 0.6,
    };
    let reference: PoeTree<f64, 6, 3, 6> = robot.to_poe_tree().unwrap();
    check(&functions!(robot), &functions!(reference), 1);
}

#[test]
fn mimic_joints_count_on_their_masters() {
    assert_eq!(
        Mimics::JOINT_NAMES,
        ["waist", "left_shoulder", "left_elbow", "right_elbow"]
    );
    let reference = Mimics.to_poe_tree().unwrap();
    check(&functions!(Mimics), &functions!(reference), 2);
    let loaded = DynTree::new(reference.joints().to_vec(), reference.frames().to_vec()).unwrap();
    check(&functions!(Mimics), &dyn_functions!(loaded, 4), 3);
}

#[test]
fn a_joint_that_moves_no_mass_is_a_singular_pivot() {
    assert_eq!(MasslessTip::JOINT_NAMES[4], "right_wrist");
    let theta = [0.3, -0.2, 0.5, 0.1, 0.7];
    let g = Vector3::new(0.0, 0.0, -9.81);
    let found = MasslessTip.forward_dynamics(&theta, &[0.0; 5], &[1.0; 5], &g);
    assert_eq!(found, Err(DynamicsError::SingularMassMatrix { index: 4 }));
    let reference = MasslessTip.to_poe_tree().unwrap();
    assert_eq!(
        reference.forward_dynamics(&theta, &[0.0; 5], &[1.0; 5], &g),
        found
    );
}
