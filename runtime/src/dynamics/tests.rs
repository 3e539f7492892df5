//! The run-time dynamics against identities that hold for any chain or
//! tree, each computed independently of the recursions: the kinetic energy
//! from finite differences of the bodies' poses, the potential energy's
//! gradient, Lagrange's equations from M alone.

use nalgebra::{DMatrix, DVector, Matrix3, SMatrix, SVector, Vector3};

use crate::chain::error::ChainError;
use crate::chain::joint::Joint;
use crate::chain::serial::poe::PoeChain;
use crate::chain::tree::poe_tree::{PoeTree, TreeJoint};
use crate::dynamics::error::DynamicsError;
use crate::dynamics::traits::Dynamics;
use crate::geometry::inertia::Inertial;
use crate::geometry::se3::Se3;
use crate::test_util::{
    random_body, random_chain, random_tree, random_vector, with_bodies, Kind, Rng,
};

fn tree_with_bodies<const N: usize, const F: usize, const J: usize>(
    rng: &mut Rng,
    tree: PoeTree<f64, N, F, J>,
) -> PoeTree<f64, N, F, J> {
    let joints = tree.joints().map(|tree_joint| TreeJoint {
        joint: tree_joint
            .joint
            .with_inertial(random_body(rng))
            .with_armature(rng.uniform(0.0, 0.1)),
        ..tree_joint
    });
    PoeTree::new(joints, *tree.frames()).unwrap()
}

/// The five methods of a chain or tree, and its bodies' poses, for the
/// identities below.
trait Model<const N: usize> {
    fn tau(&self, q: &[f64; N], qd: &[f64; N], qdd: &[f64; N], g: &Vector3<f64>)
        -> SVector<f64, N>;
    fn mass(&self, q: &[f64; N]) -> SMatrix<f64, N, N>;
    fn gravity(&self, q: &[f64; N], g: &Vector3<f64>) -> SVector<f64, N>;
    fn bias(&self, q: &[f64; N], qd: &[f64; N], g: &Vector3<f64>) -> SVector<f64, N>;
    fn forward(
        &self,
        q: &[f64; N],
        qd: &[f64; N],
        tau: &[f64; N],
        g: &Vector3<f64>,
    ) -> Result<SVector<f64, N>, DynamicsError>;
    /// Each body's inertial and its motion P_j(θ), from the kinematics
    /// (products of the joints' exponentials).
    fn bodies(&self, q: &[f64; N]) -> std::vec::Vec<(Inertial<f64>, Se3<f64>)>;
    /// Σ_j armature_j θ̇_j² over the physical joints.
    fn armature_energy(&self, qd: &[f64; N]) -> f64;
}

/// [`Model`]'s five dynamics methods, forwarded to the type's own (the
/// `Dynamics` trait's for a chain, the inherent ones for a tree).
macro_rules! forward_to_dynamics {
    () => {
        fn tau(
            &self,
            q: &[f64; N],
            qd: &[f64; N],
            qdd: &[f64; N],
            g: &Vector3<f64>,
        ) -> SVector<f64, N> {
            self.inverse_dynamics(q, qd, qdd, g)
        }
        fn mass(&self, q: &[f64; N]) -> SMatrix<f64, N, N> {
            self.mass_matrix(q)
        }
        fn gravity(&self, q: &[f64; N], g: &Vector3<f64>) -> SVector<f64, N> {
            self.gravity_torques(q, g)
        }
        fn bias(&self, q: &[f64; N], qd: &[f64; N], g: &Vector3<f64>) -> SVector<f64, N> {
            self.bias_torques(q, qd, g)
        }
        fn forward(
            &self,
            q: &[f64; N],
            qd: &[f64; N],
            tau: &[f64; N],
            g: &Vector3<f64>,
        ) -> Result<SVector<f64, N>, DynamicsError> {
            self.forward_dynamics(q, qd, tau, g)
        }
    };
}

impl<const N: usize> Model<N> for PoeChain<f64, N> {
    forward_to_dynamics!();
    fn bodies(&self, q: &[f64; N]) -> std::vec::Vec<(Inertial<f64>, Se3<f64>)> {
        let mut prefix = Se3::identity();
        (self.joints().iter().zip(q))
            .map(|(joint, &angle)| {
                prefix = prefix * joint.exp(angle);
                (joint.inertial, prefix)
            })
            .collect()
    }
    fn armature_energy(&self, qd: &[f64; N]) -> f64 {
        (self.joints().iter().zip(qd))
            .map(|(joint, rate)| joint.armature * rate * rate)
            .sum()
    }
}

impl<const N: usize, const F: usize, const J: usize> Model<N> for PoeTree<f64, N, F, J> {
    forward_to_dynamics!();
    fn bodies(&self, q: &[f64; N]) -> std::vec::Vec<(Inertial<f64>, Se3<f64>)> {
        let angles = self.joint_angles(q);
        let mut prefixes: std::vec::Vec<Se3<f64>> = std::vec::Vec::new();
        for (j, tree_joint) in self.joints().iter().enumerate() {
            let parent = tree_joint
                .parent
                .map_or_else(Se3::identity, |p| prefixes[p]);
            prefixes.push(parent * tree_joint.joint.exp(angles[j]));
        }
        (self.joints().iter().zip(prefixes))
            .map(|(tree_joint, prefix)| (tree_joint.joint.inertial, prefix))
            .collect()
    }
    fn armature_energy(&self, qd: &[f64; N]) -> f64 {
        // θ̇_j of a physical joint: the rate of its angle along θ̇.
        let (zero, step) = (self.joint_angles(&[0.0; N]), self.joint_angles(qd));
        (self.joints().iter().enumerate())
            .map(|(j, tree_joint)| {
                let rate = step[j] - zero[j];
                tree_joint.joint.armature * rate * rate
            })
            .sum()
    }
}

fn shifted<const N: usize>(q: &[f64; N], direction: &[f64; N], h: f64) -> [f64; N] {
    core::array::from_fn(|i| q[i] + h * direction[i])
}

fn unit<const N: usize>(i: usize) -> [f64; N] {
    core::array::from_fn(|k| if k == i { 1.0 } else { 0.0 })
}

/// V(θ) = −Σ m_j g · c_j(θ).
fn potential<const N: usize>(model: &impl Model<N>, q: &[f64; N], g: &Vector3<f64>) -> f64 {
    (model.bodies(q).iter())
        .map(|(body, pose)| {
            -body.mass * g.dot(&(pose.rotation * body.center_of_mass + pose.translation))
        })
        .sum()
}

/// ½ θ̇ᵀ M θ̇ from the bodies' motion: ½ Σ m |ċ|² + ω · I ω (ċ and ω by
/// central differences of the poses along θ̇) plus the armatures'.
fn kinetic_energy<const N: usize>(model: &impl Model<N>, q: &[f64; N], qd: &[f64; N]) -> f64 {
    let h = 1e-6;
    let (after, before) = (
        model.bodies(&shifted(q, qd, h)),
        model.bodies(&shifted(q, qd, -h)),
    );
    let now = model.bodies(q);
    let mut energy = 0.5 * model.armature_energy(qd);
    for ((body, pose), ((_, a), (_, b))) in now.iter().zip(after.iter().zip(&before)) {
        let com = |g: &Se3<f64>| g.rotation * body.center_of_mass + g.translation;
        let velocity = (com(a) - com(b)) / (2.0 * h);
        let rate = (a.rotation - b.rotation) / (2.0 * h) * pose.rotation.transpose();
        let omega = Vector3::new(rate[(2, 1)], rate[(0, 2)], rate[(1, 0)]);
        let inertia = pose.rotation * body.inertia * pose.rotation.transpose();
        energy += 0.5 * (body.mass * velocity.norm_squared() + omega.dot(&(inertia * omega)));
    }
    energy
}

fn check_identities<const N: usize>(model: &impl Model<N>, rng: &mut Rng, what: &str) {
    for _ in 0..4 {
        let q: [f64; N] = random_vector(rng, 2.0);
        let qd: [f64; N] = random_vector(rng, 1.5);
        let qdd: [f64; N] = random_vector(rng, 3.0);
        let g = Vector3::new(
            rng.uniform(-10.0, 10.0),
            rng.uniform(-10.0, 10.0),
            rng.uniform(-10.0, 10.0),
        );
        let mass = model.mass(&q);
        let scale = mass.amax().max(1.0);
        // Symmetric, positive definite.
        assert_eq!(mass, mass.transpose(), "{what}");
        let dynamic = DMatrix::from_column_slice(N, N, mass.as_slice());
        let eigenvalues = dynamic.symmetric_eigen().eigenvalues;
        assert!(eigenvalues.min() > 0.0, "{what}: {eigenvalues}");
        // τ = M θ̈ + C θ̇ + g, and forward ∘ inverse = identity.
        let tau = model.tau(&q, &qd, &qdd, &g);
        let bias = model.bias(&q, &qd, &g);
        let qdd_vector = SVector::from(qdd);
        assert!(
            (tau - (mass * qdd_vector + bias)).amax() < 1e-11 * scale,
            "{what}"
        );
        let back = model.forward(&q, &qd, &tau.into(), &g).unwrap();
        assert!(
            (back - qdd_vector).amax() < 1e-8,
            "{what}: {back} vs {qdd_vector}"
        );
        // The kinetic energy of the moving bodies is ½ θ̇ᵀ M θ̇.
        let qd_vector = SVector::from(qd);
        let energy = 0.5 * qd_vector.dot(&(mass * qd_vector));
        let independent = kinetic_energy(model, &q, &qd);
        assert!(
            (energy - independent).abs() < 1e-7 * energy.max(1.0),
            "{what}: {energy} {independent}"
        );
        // g(θ) = ∂V/∂θ.
        let gravity = model.gravity(&q, &g);
        let h = 1e-5;
        for i in 0..N {
            let e = unit::<N>(i);
            let dv = (potential(model, &shifted(&q, &e, h), &g)
                - potential(model, &shifted(&q, &e, -h), &g))
                / (2.0 * h);
            assert!(
                (gravity[i] - dv).abs() < 1e-6 * (1.0 + dv.abs()),
                "{what}: g_{i} {} {dv}",
                gravity[i]
            );
        }
        // Lagrange: C θ̇ = Ṁ θ̇ − ½ ∂(θ̇ᵀ M θ̇)/∂θ, from M alone.
        let coriolis = bias - gravity;
        let m_dot =
            (model.mass(&shifted(&q, &qd, h)) - model.mass(&shifted(&q, &qd, -h))) / (2.0 * h);
        let mut expected = m_dot * qd_vector;
        for i in 0..N {
            let e = unit::<N>(i);
            let quadratic = |m: SMatrix<f64, N, N>| qd_vector.dot(&(m * qd_vector));
            let gradient = (quadratic(model.mass(&shifted(&q, &e, h)))
                - quadratic(model.mass(&shifted(&q, &e, -h))))
                / (2.0 * h);
            expected[i] -= 0.5 * gradient;
        }
        assert!(
            (coriolis - expected).amax() < 1e-6 * scale * 10.0,
            "{what}: {coriolis} {expected}"
        );
        // Ṁ − 2C is skew: θ̇ᵀ Ṁ θ̇ = 2 θ̇ᵀ C θ̇.
        let power = qd_vector.dot(&(m_dot * qd_vector)) - 2.0 * qd_vector.dot(&coriolis);
        assert!(power.abs() < 1e-6 * scale * 10.0, "{what}: {power}");
    }
}

#[test]
fn identities_hold_on_random_chains() {
    let mut rng = Rng::new(2201);
    for round in 0..6 {
        let chain: PoeChain<f64, 6> = random_chain(&mut rng, &[Kind::Any]);
        let chain = with_bodies(&mut rng, chain);
        check_identities(&chain, &mut rng, &std::format!("chain {round}"));
    }
    for kind in [Kind::Revolute, Kind::Prismatic, Kind::Helical] {
        let chain: PoeChain<f64, 3> = random_chain(&mut rng, &[kind]);
        let chain = with_bodies(&mut rng, chain);
        check_identities(&chain, &mut rng, "one kind");
    }
}

#[test]
fn identities_hold_on_random_trees_with_mimic_joints() {
    let mut rng = Rng::new(2202);
    for round in 0..6 {
        let tree: PoeTree<f64, 5, 2, 7> = random_tree(&mut rng);
        let tree = tree_with_bodies(&mut rng, tree);
        check_identities(&tree, &mut rng, &std::format!("tree {round}"));
    }
}

#[test]
fn a_tree_that_is_a_chain_has_the_chains_dynamics() {
    let mut rng = Rng::new(2203);
    let chain: PoeChain<f64, 4> = {
        let bare = random_chain(&mut rng, &[Kind::Any]);
        with_bodies(&mut rng, bare)
    };
    let joints = core::array::from_fn(|j| TreeJoint::new(chain.joints()[j], j.checked_sub(1)));
    let frames = [crate::chain::tree::poe_tree::TreeFrame::new(
        Some(3),
        *chain.home_pose(),
    )];
    let tree = PoeTree::<f64, 4, 1, 4>::new(joints, frames).unwrap();
    let (q, qd, qdd) = (
        random_vector(&mut rng, 2.0),
        random_vector(&mut rng, 1.0),
        random_vector(&mut rng, 1.0),
    );
    let g = Vector3::new(0.0, 0.0, -9.81);
    assert_eq!(
        tree.inverse_dynamics(&q, &qd, &qdd, &g),
        chain.inverse_dynamics(&q, &qd, &qdd, &g)
    );
    assert_eq!(tree.mass_matrix(&q), chain.mass_matrix(&q));
}

#[test]
fn dyn_chain_and_dyn_tree_compute_what_the_fixed_size_ones_do() {
    let mut rng = Rng::new(2204);
    let chain: PoeChain<f64, 5> = {
        let bare = random_chain(&mut rng, &[Kind::Any]);
        with_bodies(&mut rng, bare)
    };
    let dynamic = crate::chain::serial::dyn_chain::DynChain::from(chain);
    let tree: PoeTree<f64, 4, 2, 6> = {
        let bare = random_tree(&mut rng);
        tree_with_bodies(&mut rng, bare)
    };
    let dynamic_tree = crate::chain::tree::dyn_tree::DynTree::from(tree);
    let g = Vector3::new(1.0, -2.0, -9.0);
    let (q, qd, qdd): ([f64; 5], [f64; 5], [f64; 5]) = (
        random_vector(&mut rng, 2.0),
        random_vector(&mut rng, 1.0),
        random_vector(&mut rng, 1.0),
    );
    let as_dyn = |v: SVector<f64, 5>| DVector::from_column_slice(v.as_slice());
    assert_eq!(
        dynamic.inverse_dynamics(&q, &qd, &qdd, &g),
        as_dyn(chain.inverse_dynamics(&q, &qd, &qdd, &g))
    );
    assert_eq!(
        dynamic.gravity_torques(&q, &g),
        as_dyn(chain.gravity_torques(&q, &g))
    );
    assert_eq!(
        dynamic.bias_torques(&q, &qd, &g),
        as_dyn(chain.bias_torques(&q, &qd, &g))
    );
    let m = chain.mass_matrix(&q);
    assert_eq!(
        dynamic.mass_matrix(&q),
        DMatrix::from_column_slice(5, 5, m.as_slice())
    );
    assert_eq!(
        dynamic.forward_dynamics(&q, &qd, &qdd, &g).unwrap(),
        as_dyn(chain.forward_dynamics(&q, &qd, &qdd, &g).unwrap())
    );
    let (q, qd, qdd) = (&q[..4], &qd[..4], &qdd[..4]);
    let fixed = |s: &[f64]| -> [f64; 4] { s.try_into().unwrap() };
    let expected = tree.inverse_dynamics(&fixed(q), &fixed(qd), &fixed(qdd), &g);
    assert_eq!(
        dynamic_tree.inverse_dynamics(q, qd, qdd, &g).as_slice(),
        expected.as_slice()
    );
    assert_eq!(
        dynamic_tree.mass_matrix(q).as_slice(),
        tree.mass_matrix(&fixed(q)).as_slice()
    );
    let expected = tree
        .forward_dynamics(&fixed(q), &fixed(qd), &fixed(qdd), &g)
        .unwrap();
    assert_eq!(
        dynamic_tree
            .forward_dynamics(q, qd, qdd, &g)
            .unwrap()
            .as_slice(),
        expected.as_slice()
    );
    assert!(dynamic.try_inverse_dynamics(q, qd, qdd, &g).is_err());
}

#[test]
fn a_joint_that_moves_no_mass_makes_m_singular() {
    let mut rng = Rng::new(2205);
    let chain: PoeChain<f64, 3> = {
        let bare = random_chain(&mut rng, &[Kind::Revolute]);
        with_bodies(&mut rng, bare)
    };
    let mut joints = *chain.joints();
    joints[2].inertial = Inertial::massless();
    joints[2].armature = 0.0;
    let wristless = PoeChain::new(joints, Se3::identity()).unwrap();
    let q = [0.3, -0.2, 0.5];
    let g = Vector3::new(0.0, 0.0, -9.81);
    assert_eq!(
        wristless.forward_dynamics(&q, &[0.0; 3], &[1.0; 3], &g),
        Err(DynamicsError::SingularMassMatrix { index: 2 })
    );
    // Its armature alone makes it invertible again.
    joints[2].armature = 0.01;
    let geared = PoeChain::new(joints, Se3::identity()).unwrap();
    assert!(geared
        .forward_dynamics(&q, &[0.0; 3], &[1.0; 3], &g)
        .is_ok());
    // A chain without any mass: singular at the first joint, not NaN.
    let bare: PoeChain<f64, 3> = random_chain(&mut rng, &[Kind::Any]);
    assert_eq!(
        bare.forward_dynamics(&q, &[0.0; 3], &[1.0; 3], &g),
        Err(DynamicsError::SingularMassMatrix { index: 0 })
    );
}

#[test]
fn f32_follows_f64() {
    let mut rng = Rng::new(2206);
    let chain: PoeChain<f64, 6> = {
        let bare = random_chain(&mut rng, &[Kind::Revolute]);
        with_bodies(&mut rng, bare)
    };
    let joints = chain.joints().map(|j| {
        let mut single = crate::test_util::joint_as_f32(&j);
        single.inertial = Inertial::new(
            j.inertial.mass as f32,
            j.inertial.center_of_mass.cast(),
            j.inertial.inertia.cast(),
        );
        single.armature = j.armature as f32;
        single
    });
    let single = PoeChain::new(joints, Se3::identity()).unwrap();
    let q: [f64; 6] = random_vector(&mut rng, 2.0);
    let qd: [f64; 6] = random_vector(&mut rng, 1.0);
    let g = Vector3::new(0.0, 0.0, -9.81);
    let tau = chain.inverse_dynamics(&q, &qd, &qd, &g);
    let tau32 = single.inverse_dynamics(
        &q.map(|x| x as f32),
        &qd.map(|x| x as f32),
        &qd.map(|x| x as f32),
        &g.cast(),
    );
    assert!((tau32.cast::<f64>() - tau).amax() < 1e-3 * tau.amax());
}

#[test]
fn bad_bodies_are_chain_errors() {
    let joint = Joint::revolute(Vector3::z(), Vector3::zeros());
    let body = |mass: f64, inertia: Matrix3<f64>| {
        joint.with_inertial(Inertial::new(mass, Vector3::x(), inertia))
    };
    let check = |joint: Joint<f64>| PoeChain::new([joint], Se3::identity()).unwrap_err();
    assert_eq!(
        check(body(-1.0, Matrix3::zeros())),
        ChainError::NegativeMass {
            index: 0,
            mass: -1.0
        }
    );
    let error = check(body(
        1.0,
        Matrix3::from_diagonal(&Vector3::new(0.1, 0.1, 0.3)),
    ));
    assert!(matches!(
        error,
        ChainError::InvalidInertia {
            reason: "breaks the triangle inequality",
            ..
        }
    ));
    assert_eq!(
        error.to_string(),
        "joint 1: inertia breaks the triangle inequality, found principal moments [0.1, 0.1, 0.3]"
    );
    let error = check(body(
        1.0,
        Matrix3::from_diagonal(&Vector3::new(-0.1, 0.1, 0.1)),
    ));
    assert!(matches!(
        error,
        ChainError::InvalidInertia {
            reason: "is not positive semi-definite",
            ..
        }
    ));
    let mut skew = Matrix3::identity();
    skew[(0, 1)] = 0.5;
    let error = check(body(1.0, skew));
    assert!(matches!(
        error,
        ChainError::InvalidInertia {
            reason: "is not symmetric",
            ..
        }
    ));
    let error = check(body(0.0, Matrix3::identity()));
    assert!(matches!(
        error,
        ChainError::InvalidInertia {
            reason: "is not zero on a massless body",
            ..
        }
    ));
    let error = check(body(f64::NAN, Matrix3::zeros()));
    assert!(matches!(error, ChainError::NotFinite { key: "mass", .. }));
    assert_eq!(
        check(joint.with_armature(-0.5)),
        ChainError::NegativeArmature {
            index: 0,
            armature: -0.5
        }
    );
    // A thin rod (I₁ + I₂ = I₃ up to rounding) is a rigid body.
    let rod = Matrix3::from_diagonal(&Vector3::new(0.25, 0.25, 0.5 + 1e-9));
    assert!(PoeChain::new([body(1.0, rod)], Se3::identity()).is_ok());
}
