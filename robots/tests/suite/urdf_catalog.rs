//! One reader, two front ends: every URDF of the catalog derived with
//! `#[chain(urdf = ..)]` and loaded at run time by `DynChain::from_urdf` and
//! `DynTree::from_urdf` gives the same numbers (axes, points, limits, g0,
//! parents, mimics: exactly) and so the same poses and Jacobians (the
//! generated code against a `PoeChain`/`PoeTree` of the loaded parts, at
//! random configurations, to 1e-12).

use core::f64::consts::PI;

use screwgen::nalgebra::SMatrix;
use screwgen::{Chain, DynChain, DynTree, Joint, Kinematics, PoeChain, PoeTree, Se3, Tree};

use screwgen_robots::{Baxter, PandaLinks, Robotiq2f85, G1};

use screwgen_testkit::Rng;

const CONFIGURATIONS: usize = 100;
const TOLERANCE: f64 = 1e-12;

#[derive(Kinematics)]
#[chain(urdf = "../robots/urdf/ur5.urdf", base = "base_link", tip = "tool0")]
struct Ur5;

#[derive(Kinematics)]
#[chain(urdf = "../runtime/urdf/ur5.urdf", base = "base_link", tip = "tool0")]
struct RuntimeUr5;

#[derive(Kinematics)]
#[chain(urdf = "../robots/urdf/ur10.urdf", base = "base_link", tip = "tool0")]
struct Ur10;

#[derive(Kinematics)]
#[chain(
    urdf = "../robots/urdf/panda.urdf",
    base = "panda_link0",
    tip = "panda_link8"
)]
struct Panda;

#[derive(Kinematics)]
#[chain(
    urdf = "../robots/urdf/iiwa14.urdf",
    base = "iiwa_link_0",
    tip = "iiwa_link_ee"
)]
struct Iiwa14;

#[derive(Kinematics)]
#[chain(
    urdf = "../robots/urdf/cobra_s600.urdf",
    base = "base_link",
    tip = "tool0"
)]
struct CobraS600;

#[derive(Kinematics)]
#[chain(
    urdf = "../robots/urdf/g1_29dof.urdf",
    base = "pelvis",
    tip = "left_rubber_hand"
)]
struct G1LeftArm;

#[derive(Kinematics)]
#[chain(
    urdf = "../robots/urdf/baxter.urdf",
    base = "base",
    tip = "left_gripper"
)]
struct BaxterLeftArm;

// The catalog's trees are screwgen-robots' own (`trees.rs`); the runtime
// crate's copy of the G1's URDF read with other frames.

#[derive(Kinematics)]
#[chain(
    urdf = "../runtime/urdf/g1_29dof.urdf",
    base = "pelvis",
    frames = ["left_rubber_hand", "right_ankle_roll_link", "head_link"]
)]
struct RuntimeG1;

fn read(path: &str) -> String {
    let path = format!("{}/{path}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|error| panic!("{path}: {error}"))
}

fn max_difference<const R: usize, const C: usize>(
    a: &SMatrix<f64, R, C>,
    b: &SMatrix<f64, R, C>,
) -> f64 {
    (a - b).amax()
}

fn pose_difference(a: &Se3<f64>, b: &Se3<f64>) -> f64 {
    max_difference(&a.to_homogeneous(), &b.to_homogeneous())
}

/// The numbers both front ends must agree on exactly.
fn geometry(joint: &Joint<f64>) -> impl PartialEq + core::fmt::Debug + use<> {
    (
        joint.kind,
        joint.axis,
        joint.point,
        joint.limits,
        joint.velocity_limit,
        joint.effort_limit,
    )
}

/// Random θ in [−π, π] (kinematics needs no limits).
fn configuration<const N: usize>(random: &mut Rng) -> [f64; N] {
    core::array::from_fn(|_| random.uniform(-PI, PI))
}

/// The chain of `path` from `base` to `tip`, derived (`derived`, with its
/// `JOINT_NAMES` and its own `PoeChain`) and loaded.
fn compare_chain<const N: usize>(
    derived: &impl Chain<N, Scalar = f64>,
    derived_poe: &PoeChain<f64, N>,
    joint_names: &[&str; N],
    (path, base, tip): (&str, &str, &str),
) {
    let chain = DynChain::from_urdf(&read(path), base, tip).unwrap();
    let (names, joints, home_pose) = (
        chain.joint_names(),
        chain.joints().to_vec(),
        *chain.home_pose(),
    );
    assert_eq!(names, joint_names, "{path}");
    for (index, (loaded, derived)) in joints.iter().zip(derived_poe.joints()).enumerate() {
        assert_eq!(geometry(loaded), geometry(derived), "{path}: joint {index}");
    }
    assert_eq!(&home_pose, derived_poe.home_pose(), "{path}: g0");
    let loaded = PoeChain::<f64, N>::new(joints.try_into().unwrap(), home_pose).unwrap();
    assert_eq!(loaded.joint_limits(), derived.joint_limits(), "{path}");
    assert_eq!(
        loaded.joint_velocity_limits(),
        derived.joint_velocity_limits(),
        "{path}"
    );
    assert_eq!(
        loaded.joint_effort_limits(),
        derived.joint_effort_limits(),
        "{path}"
    );
    let mut random = Rng::new(N as u64 + path.len() as u64);
    for _ in 0..CONFIGURATIONS {
        let theta = configuration::<N>(&mut random);
        let (got, want) = (loaded.kinematics(&theta), derived.kinematics(&theta));
        let pose = pose_difference(&got.pose, &want.pose);
        let spatial = max_difference(&got.spatial_jacobian, &want.spatial_jacobian);
        let body = max_difference(&got.body_jacobian, &want.body_jacobian);
        assert!(
            pose.max(spatial).max(body) < TOLERANCE,
            "{path} at {theta:?}: pose {pose:e}, J^s {spatial:e}, J^b {body:e}"
        );
    }
}

/// The tree of `path` from `base` to `frame_names`, derived and loaded;
/// the generated code and the loaded tree agree to `tolerance`.
fn compare_tree<const N: usize, const F: usize, const J: usize>(
    derived: &impl Tree<N, F, Scalar = f64>,
    derived_poe: &PoeTree<f64, N, F, J>,
    (joint_names, frame_names): (&[&str; N], &[&str; F]),
    (path, base): (&str, &str),
    tolerance: f64,
) {
    let tree = DynTree::from_urdf(&read(path), base, frame_names).unwrap();
    let (joints, frames) = (tree.joints().to_vec(), tree.frames().to_vec());
    assert_eq!(tree.frame_names(), frame_names, "{path}");
    assert_eq!(tree.joint_names(), joint_names, "{path}: θ's joints");
    assert_eq!(joints.len(), J, "{path}: joints");
    for (index, (loaded, derived)) in joints.iter().zip(derived_poe.joints()).enumerate() {
        assert_eq!(
            geometry(&loaded.joint),
            geometry(&derived.joint),
            "{path}: {index}"
        );
        assert_eq!(
            loaded.parent, derived.parent,
            "{path}: joint {index}'s parent"
        );
        assert_eq!(loaded.mimic, derived.mimic, "{path}: joint {index}'s mimic");
    }
    for (loaded, derived) in frames.iter().zip(derived_poe.frames()) {
        assert_eq!(loaded, derived, "{path}: frame");
    }
    let loaded =
        PoeTree::<f64, N, F, J>::new(joints.try_into().unwrap(), frames.try_into().unwrap())
            .unwrap();
    assert_eq!(loaded.joint_limits(), derived.joint_limits(), "{path}");
    assert_eq!(
        loaded.joint_velocity_limits(),
        derived.joint_velocity_limits(),
        "{path}"
    );
    assert_eq!(
        loaded.joint_effort_limits(),
        derived.joint_effort_limits(),
        "{path}"
    );
    let mut random = Rng::new(J as u64 + path.len() as u64);
    for _ in 0..CONFIGURATIONS {
        let theta = configuration::<N>(&mut random);
        let poses = loaded
            .frame_poses(&theta)
            .into_iter()
            .zip(derived.frame_poses(&theta));
        for (frame, (got, want)) in poses.enumerate() {
            let difference = pose_difference(&got, &want);
            assert!(
                difference < tolerance,
                "{path} frame {frame}: {difference:e}"
            );
        }
        let spatial = loaded.frame_spatial_jacobians(&theta);
        let body = loaded.frame_body_jacobians(&theta);
        let expected_spatial = derived.frame_spatial_jacobians(&theta);
        let expected_body = derived.frame_body_jacobians(&theta);
        for frame in 0..F {
            let s = max_difference(&spatial[frame], &expected_spatial[frame]);
            let b = max_difference(&body[frame], &expected_body[frame]);
            assert!(
                s.max(b) < tolerance,
                "{path} frame {frame}: J^s {s:e}, J^b {b:e}"
            );
        }
    }
}

#[test]
fn every_catalog_chain_loads_as_it_is_derived() {
    macro_rules! chain {
        ($robot:ident, $path:literal, $base:literal, $tip:literal) => {
            compare_chain(
                &$robot,
                &$robot.to_poe_chain().unwrap(),
                &$robot::JOINT_NAMES,
                ($path, $base, $tip),
            )
        };
    }
    chain!(Ur5, "../robots/urdf/ur5.urdf", "base_link", "tool0");
    chain!(RuntimeUr5, "../runtime/urdf/ur5.urdf", "base_link", "tool0");
    chain!(Ur10, "../robots/urdf/ur10.urdf", "base_link", "tool0");
    chain!(
        Panda,
        "../robots/urdf/panda.urdf",
        "panda_link0",
        "panda_link8"
    );
    chain!(
        Iiwa14,
        "../robots/urdf/iiwa14.urdf",
        "iiwa_link_0",
        "iiwa_link_ee"
    );
    chain!(
        CobraS600,
        "../robots/urdf/cobra_s600.urdf",
        "base_link",
        "tool0"
    );
    chain!(
        G1LeftArm,
        "../robots/urdf/g1_29dof.urdf",
        "pelvis",
        "left_rubber_hand"
    );
    chain!(
        BaxterLeftArm,
        "../robots/urdf/baxter.urdf",
        "base",
        "left_gripper"
    );
}

#[test]
fn every_catalog_tree_loads_as_it_is_derived() {
    macro_rules! tree {
        ($robot:ident, $path:literal, $base:literal, $tolerance:expr_2021) => {
            compare_tree(
                &$robot,
                &$robot.to_poe_tree().unwrap(),
                (&$robot::JOINT_NAMES, &$robot::FRAME_NAMES),
                ($path, $base),
                $tolerance,
            )
        };
    }
    tree!(G1, "../robots/urdf/g1_29dof.urdf", "pelvis", TOLERANCE);
    tree!(
        RuntimeG1,
        "../runtime/urdf/g1_29dof.urdf",
        "pelvis",
        TOLERANCE
    );
    tree!(
        PandaLinks,
        "../robots/urdf/panda.urdf",
        "panda_link0",
        TOLERANCE
    );
    tree!(
        Robotiq2f85,
        "../robots/urdf/robotiq_2f_85.urdf",
        "base_link",
        TOLERANCE
    );
    // Baxter's URDF writes π/2 as 1.57079632679 on tilted joints: the
    // residues are alone (and snap) only in the joints' own frames. The
    // generated code composes each joint in its frame; the loader and the
    // derive's own PoeTree snap there too
    // (`screwgen_urdf::rules::snap_in_joint_frames`), so all three agree to
    // rounding (1e-11 apart before they did).
    tree!(Baxter, "../robots/urdf/baxter.urdf", "base", TOLERANCE);
}

#[test]
fn the_catalog_carries_velocity_and_effort_limits() {
    // The UR5's URDF: 150 N·m and 3.15 rad/s on the shoulder and elbow, 28
    // N·m and 3.2 rad/s on the wrist.
    let ur5 = DynChain::from_urdf(&read("../robots/urdf/ur5.urdf"), "base_link", "tool0").unwrap();
    let joints = ur5.joints();
    let velocities: Vec<Option<f64>> = joints.iter().map(|j| j.velocity_limit).collect();
    let efforts: Vec<Option<f64>> = joints.iter().map(|j| j.effort_limit).collect();
    assert_eq!(velocities[0], Some(3.15));
    assert_eq!(velocities[5], Some(3.2));
    assert_eq!(efforts[0], Some(150.0));
    assert_eq!(efforts[5], Some(28.0));
    // The Cobra S600's exporter wrote 0 for unknown: unbounded.
    let cobra = DynChain::from_urdf(
        &read("../robots/urdf/cobra_s600.urdf"),
        "base_link",
        "tool0",
    )
    .unwrap();
    let joints = cobra.joints();
    assert!(joints
        .iter()
        .all(|j| j.velocity_limit.is_none() && j.effort_limit.is_none()));
}
