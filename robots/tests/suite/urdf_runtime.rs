//! URDFs loaded at run time (`DynChain::from_urdf_file`,
//! `DynTree::from_urdf_file`) against the same files derived at compile time:
//! the same names and limits, and the same poses, J^s and J^b at random
//! configurations within the limits to 1e-12 (one reader, two front ends).

use screwgen::nalgebra::{DMatrix, SMatrix};
use screwgen::{Chain, DynChain, DynTree, Kinematics, Tree};
use screwgen_robots::{Baxter, PandaLinks, Robotiq2f85, G1};

use screwgen_testkit::Rng;

const CONFIGURATIONS: usize = 100;

#[derive(Kinematics)]
#[chain(urdf = "urdf/ur5.urdf", base = "base_link", tip = "tool0")]
struct Ur5FromUrdf;

#[derive(Kinematics)]
#[chain(urdf = "urdf/panda.urdf", base = "panda_link0", tip = "panda_link8")]
struct PandaFromUrdf;

#[derive(Kinematics)]
#[chain(urdf = "urdf/iiwa14.urdf", base = "iiwa_link_0", tip = "iiwa_link_ee")]
struct IiwaFromUrdf;

#[derive(Kinematics)]
#[chain(
    urdf = "urdf/g1_29dof.urdf",
    base = "pelvis",
    tip = "right_rubber_hand"
)]
struct G1RightArm;

fn path(file: &str) -> String {
    format!("{}/urdf/{file}", env!("CARGO_MANIFEST_DIR"))
}

fn difference<const N: usize>(loaded: &DMatrix<f64>, derived: &SMatrix<f64, 6, N>) -> f64 {
    assert_eq!(loaded.shape(), (6, N));
    (loaded - derived).amax()
}

fn chain_agrees<const N: usize>(
    derived: &impl Chain<N, Scalar = f64>,
    joint_names: &[&str; N],
    (file, base, tip): (&str, &str, &str),
) {
    let loaded = DynChain::<f64>::from_urdf_file(path(file), base, tip).unwrap();
    assert_eq!(loaded.dof(), N, "{file}");
    assert_eq!(loaded.joint_names(), joint_names, "{file}");
    assert_eq!(loaded.joint_limits(), derived.joint_limits(), "{file}");
    assert_eq!(
        loaded.joint_velocity_limits(),
        derived.joint_velocity_limits(),
        "{file}"
    );
    assert_eq!(
        loaded.joint_effort_limits(),
        derived.joint_effort_limits(),
        "{file}"
    );
    let mut rng = Rng::new(N as u64);
    for _ in 0..CONFIGURATIONS {
        let theta = rng.within(&derived.joint_limits());
        let want = derived.kinematics(&theta);
        let pose = (loaded.forward_kinematics(&theta).to_homogeneous()
            - want.pose.to_homogeneous())
        .amax();
        let spatial = difference(&loaded.spatial_jacobian(&theta), &want.spatial_jacobian);
        let body = difference(&loaded.body_jacobian(&theta), &want.body_jacobian);
        assert!(
            pose.max(spatial).max(body) < 1e-12,
            "{file} at {theta:?}: g_e {pose:e}, J^s {spatial:e}, J^b {body:e}"
        );
    }
}

fn tree_agrees<const N: usize, const F: usize>(
    derived: &impl Tree<N, F, Scalar = f64>,
    (joint_names, frame_names): (&[&str; N], &[&str; F]),
    (file, base): (&str, &str),
    tolerance: f64,
) {
    let loaded = DynTree::<f64>::from_urdf_file(path(file), base, frame_names).unwrap();
    assert_eq!(loaded.dof(), N, "{file}");
    assert_eq!(loaded.joint_names(), joint_names, "{file}");
    assert_eq!(loaded.frame_names(), frame_names, "{file}");
    assert_eq!(loaded.joint_limits(), derived.joint_limits(), "{file}");
    assert_eq!(
        loaded.joint_velocity_limits(),
        derived.joint_velocity_limits(),
        "{file}"
    );
    let mut rng = Rng::new(N as u64 + F as u64);
    for _ in 0..CONFIGURATIONS {
        let theta = rng.within(&derived.joint_limits());
        let want = derived.frame_kinematics(&theta);
        let poses = loaded.frame_poses(&theta);
        let spatial = loaded.frame_spatial_jacobians(&theta);
        let body = loaded.frame_body_jacobians(&theta);
        for (k, frame) in want.iter().enumerate() {
            let pose = (poses[k].to_homogeneous() - frame.pose.to_homogeneous()).amax();
            let s = difference(&spatial[k], &frame.spatial_jacobian);
            let b = difference(&body[k], &frame.body_jacobian);
            assert!(
                pose.max(s).max(b) < tolerance,
                "{file} frame {}: pose {pose:e}, J^s {s:e}, J^b {b:e}",
                frame_names[k]
            );
        }
    }
}

#[test]
fn urdf_chains_load_at_run_time_as_they_are_derived() {
    chain_agrees(
        &Ur5FromUrdf,
        &Ur5FromUrdf::JOINT_NAMES,
        ("ur5.urdf", "base_link", "tool0"),
    );
    chain_agrees(
        &PandaFromUrdf,
        &PandaFromUrdf::JOINT_NAMES,
        ("panda.urdf", "panda_link0", "panda_link8"),
    );
    chain_agrees(
        &IiwaFromUrdf,
        &IiwaFromUrdf::JOINT_NAMES,
        ("iiwa14.urdf", "iiwa_link_0", "iiwa_link_ee"),
    );
    chain_agrees(
        &G1RightArm,
        &G1RightArm::JOINT_NAMES,
        ("g1_29dof.urdf", "pelvis", "right_rubber_hand"),
    );
}

#[test]
fn urdf_trees_load_at_run_time_as_they_are_derived() {
    tree_agrees(
        &G1,
        (&G1::JOINT_NAMES, &G1::FRAME_NAMES),
        ("g1_29dof.urdf", "pelvis"),
        1e-12,
    );
    tree_agrees(
        &PandaLinks,
        (&PandaLinks::JOINT_NAMES, &PandaLinks::FRAME_NAMES),
        ("panda.urdf", "panda_link0"),
        1e-12,
    );
    // Five of its six joints mimic the first.
    tree_agrees(
        &Robotiq2f85,
        (&Robotiq2f85::JOINT_NAMES, &Robotiq2f85::FRAME_NAMES),
        ("robotiq_2f_85.urdf", "base_link"),
        1e-12,
    );
    // Its file writes π/2 as 1.57079632679 on tilted joints: the residues
    // snap only in the joints' own frames, which both front ends do
    // (`screwgen_urdf::rules::snap_in_joint_frames`); 1e-11 apart before.
    tree_agrees(
        &Baxter,
        (&Baxter::JOINT_NAMES, &Baxter::FRAME_NAMES),
        ("baxter.urdf", "base"),
        1e-12,
    );
}

#[test]
fn errors_name_the_file_line_and_column() {
    let file = std::env::temp_dir().join(format!("screwgen-{}-bad.urdf", std::process::id()));
    std::fs::write(
        &file,
        "<robot name=\"r\">\n  <link name=\"base\"/>\n  <link name=\"tip\"/>\n  \
         <joint name=\"j\" type=\"planar\">\n    <parent link=\"base\"/><child link=\"tip\"/>\n  \
         </joint>\n</robot>\n",
    )
    .unwrap();
    let error = DynChain::<f64>::from_urdf_file(&file, "base", "tip").unwrap_err();
    std::fs::remove_file(&file).unwrap();
    let message = error.to_string();
    let expected = format!("{}:4:3: ", file.display());
    assert!(message.starts_with(&expected), "{message}");
    assert!(message.contains("planar"), "{message}");
    assert_eq!((error.line(), error.column()), (Some(4), Some(3)));

    let error = DynTree::<f64>::from_urdf_file(path("ur5.urdf"), "base_link", &["tool9"])
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("`tool9`") && error.contains("`tool0`"),
        "{error}"
    );
}

#[test]
#[should_panic(expected = "theta has 5 values, expected 6")]
fn a_theta_of_the_wrong_length_panics_with_both_lengths() {
    let ur5 = DynChain::<f64>::from_urdf_file(path("ur5.urdf"), "base_link", "tool0").unwrap();
    ur5.forward_kinematics(&[0.0; 5]);
}
