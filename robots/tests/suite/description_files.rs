//! The catalog's description files against the hand-written chains and
//! against an implementation nobody here wrote.
//!
//! `urdf/<arm>.urdf` is written from the same published data as
//! `src/<arm>.rs`. For each real arm:
//! - the chain `#[chain(urdf = ..)]` reads from the URDF equals the
//!   hand-written `#[chain(...)]` (pose, J^s and J^b at seeded random
//!   configurations within the joint limits, to 1e-12; the same limits; after
//!   snapping, exactly the same axes and g0 rotation, so the same structural
//!   zeros);
//! - both agree with the forward kinematics of the `k` crate on the same URDF
//!   file at those configurations.
//!
//! `toml/ur5.toml` is the UR5 in the chain schema: the derive from it equals
//! [`Ur5`], and the run-time evaluator reads the same file through serde.

use screwgen::{Chain, Kinematics, PoeChain};
use screwgen_robots::{CobraS600, LbrIiwa14R820, Panda, Ur10, Ur5};

use screwgen_testkit::Rng;

#[derive(Kinematics)]
#[chain(urdf = "urdf/ur5.urdf", base = "base_link", tip = "tool0")]
struct Ur5FromUrdf;

#[derive(Kinematics)]
#[chain(urdf = "urdf/ur10.urdf", base = "base_link", tip = "tool0")]
struct Ur10FromUrdf;

#[derive(Kinematics)]
#[chain(urdf = "urdf/panda.urdf", base = "panda_link0", tip = "panda_link8")]
struct PandaFromUrdf;

#[derive(Kinematics)]
#[chain(urdf = "urdf/iiwa14.urdf", base = "iiwa_link_0", tip = "iiwa_link_ee")]
struct Iiwa14FromUrdf;

#[derive(Kinematics)]
#[chain(urdf = "urdf/cobra_s600.urdf", base = "base_link", tip = "tool0")]
struct CobraS600FromUrdf;

#[derive(Kinematics)]
#[chain(urdf = "urdf/ur5.urdf", base = "base_link", tip = "tool0", scalar = f32)]
struct Ur5FromUrdfF32;

#[derive(Kinematics)]
#[chain(file = "toml/ur5.toml")]
struct Ur5FromToml;

const CONFIGURATIONS: usize = 200;
const TOLERANCE: f64 = 1e-12;

fn max_diff(a: impl IntoIterator<Item = f64>, b: impl IntoIterator<Item = f64>) -> f64 {
    a.into_iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// g_e as a 4 x 4 matrix, row by row.
fn pose<const N: usize>(chain: &impl Chain<N, Scalar = f64>, theta: &[f64; N]) -> Vec<f64> {
    let g = chain.forward_kinematics(theta).to_homogeneous();
    (0..4)
        .flat_map(|i| (0..4).map(move |j| (i, j)))
        .map(|(i, j)| g[(i, j)])
        .collect()
}

/// The pose of link `tip` by the `k` crate, from the URDF file itself.
fn k_pose(urdf: &str, tip: &str, theta: &[f64]) -> Vec<f64> {
    let robot = k::Chain::<f64>::from_urdf_file(urdf).expect("k reads the URDF");
    let end = robot.find_link(tip).expect("the tip link");
    let serial = k::SerialChain::from_end(end);
    assert_eq!(serial.dof(), theta.len(), "{urdf}: k's degrees of freedom");
    serial
        .set_joint_positions(theta)
        .expect("a configuration within the limits");
    serial.update_transforms();
    let g = end.world_transform().expect("updated").to_homogeneous();
    (0..4)
        .flat_map(|i| (0..4).map(move |j| (i, j)))
        .map(|(i, j)| g[(i, j)])
        .collect()
}

fn check<const N: usize, U, H>(
    name: &str,
    from_urdf: &U,
    hand: &H,
    urdf: &str,
    tip: &str,
    seed: u64,
) where
    U: Chain<N, Scalar = f64>,
    H: Chain<N, Scalar = f64>,
{
    let limits = hand.joint_limits();
    assert_eq!(from_urdf.joint_limits(), limits, "{name}: limits");
    let urdf = format!("{}/{urdf}", env!("CARGO_MANIFEST_DIR"));
    let mut rng = Rng::new(seed);
    for _ in 0..CONFIGURATIONS {
        let theta = rng.within(&limits);
        let ours = pose(from_urdf, &theta);
        let difference = max_diff(ours.iter().copied(), pose(hand, &theta));
        assert!(
            difference <= TOLERANCE,
            "{name}: g_e from the URDF vs hand-written at θ = {theta:?}: {difference:e}"
        );
        let jacobians = [
            (
                "J^s",
                from_urdf.spatial_jacobian(&theta),
                hand.spatial_jacobian(&theta),
            ),
            (
                "J^b",
                from_urdf.body_jacobian(&theta),
                hand.body_jacobian(&theta),
            ),
        ];
        for (what, a, b) in jacobians {
            let difference = max_diff(a.iter().copied(), b.iter().copied());
            assert!(
                difference <= TOLERANCE,
                "{name}: {what} from the URDF vs hand-written at θ = {theta:?}: {difference:e}"
            );
        }
        let difference = max_diff(ours, k_pose(&urdf, tip, &theta));
        assert!(
            difference <= TOLERANCE,
            "{name}: g_e from the URDF vs the k crate at θ = {theta:?}: {difference:e}"
        );
    }
}

/// After snapping, the URDF's axes and g0 rotation are the hand-written ones
/// exactly: the generated code has the same structural zeros.
fn check_structure<const N: usize>(
    name: &str,
    from_urdf: PoeChain<f64, N>,
    hand: PoeChain<f64, N>,
) {
    for (i, (a, b)) in from_urdf.joints().iter().zip(hand.joints()).enumerate() {
        assert_eq!(a.axis, b.axis, "{name}: joint {} axis", i + 1);
        assert_eq!(a.kind, b.kind, "{name}: joint {} kind", i + 1);
    }
    assert_eq!(
        from_urdf.home_pose().rotation,
        hand.home_pose().rotation,
        "{name}: g0 rotation"
    );
}

#[test]
fn ur5_urdf_matches_the_hand_written_chain_and_k() {
    check(
        "UR5",
        &Ur5FromUrdf,
        &Ur5,
        "urdf/ur5.urdf",
        "tool0",
        0x7572_6466_3500,
    );
    check_structure(
        "UR5",
        Ur5FromUrdf.to_poe_chain().unwrap(),
        Ur5.to_poe_chain().unwrap(),
    );
    assert_eq!(
        Ur5FromUrdf::JOINT_NAMES,
        [
            "shoulder_pan_joint",
            "shoulder_lift_joint",
            "elbow_joint",
            "wrist_1_joint",
            "wrist_2_joint",
            "wrist_3_joint"
        ]
    );
}

#[test]
fn ur10_urdf_matches_the_hand_written_chain_and_k() {
    check(
        "UR10",
        &Ur10FromUrdf,
        &Ur10,
        "urdf/ur10.urdf",
        "tool0",
        0x7572_6466_3130,
    );
    check_structure(
        "UR10",
        Ur10FromUrdf.to_poe_chain().unwrap(),
        Ur10.to_poe_chain().unwrap(),
    );
}

#[test]
fn panda_urdf_matches_the_hand_written_chain_and_k() {
    check(
        "Panda",
        &PandaFromUrdf,
        &Panda,
        "urdf/panda.urdf",
        "panda_link8",
        0x7572_6466_5041,
    );
    check_structure(
        "Panda",
        PandaFromUrdf.to_poe_chain().unwrap(),
        Panda.to_poe_chain().unwrap(),
    );
    assert_eq!(PandaFromUrdf::JOINT_NAMES[6], "panda_joint7");
}

#[test]
fn iiwa14_urdf_matches_the_hand_written_chain_and_k() {
    check(
        "LBR iiwa 14 R820",
        &Iiwa14FromUrdf,
        &LbrIiwa14R820,
        "urdf/iiwa14.urdf",
        "iiwa_link_ee",
        0x7572_6466_6969,
    );
    check_structure(
        "LBR iiwa 14 R820",
        Iiwa14FromUrdf.to_poe_chain().unwrap(),
        LbrIiwa14R820.to_poe_chain().unwrap(),
    );
}

#[test]
fn cobra_s600_urdf_matches_the_hand_written_chain_and_k() {
    check(
        "Cobra s600",
        &CobraS600FromUrdf,
        &CobraS600,
        "urdf/cobra_s600.urdf",
        "tool0",
        0x7572_6466_4342,
    );
    check_structure(
        "Cobra s600",
        CobraS600FromUrdf.to_poe_chain().unwrap(),
        CobraS600.to_poe_chain().unwrap(),
    );
    // The quill is the prismatic joint 3, along -z of the base.
    let quill = CobraS600FromUrdf.to_poe_chain().unwrap().joints()[2];
    assert_eq!(quill.kind, screwgen::JointKind::Prismatic);
    assert_eq!(quill.axis, screwgen::nalgebra::Vector3::new(0.0, 0.0, -1.0));
}

#[test]
fn a_urdf_chain_in_f32_follows_the_f64_one() {
    let mut rng = Rng::new(0x6633_3200);
    let limits = Ur5.joint_limits();
    for _ in 0..50 {
        let theta = rng.within(&limits);
        let single = Ur5FromUrdfF32.forward_kinematics(&theta.map(|x| x as f32));
        let double = Ur5FromUrdf.forward_kinematics(&theta);
        let single = single.to_homogeneous().map(f64::from);
        let difference = max_diff(
            single.iter().copied(),
            double.to_homogeneous().iter().copied(),
        );
        assert!(
            difference < 1e-5,
            "f32 vs f64 at θ = {theta:?}: {difference:e}"
        );
    }
}

#[test]
fn ur5_toml_matches_the_hand_written_chain() {
    assert_eq!(Ur5FromToml::JOINT_NAMES, Ur5::JOINT_NAMES);
    assert_eq!(Ur5FromToml.joint_limits(), Ur5.joint_limits());
    let mut rng = Rng::new(0x746f_6d6c);
    let limits = Ur5.joint_limits();
    for _ in 0..CONFIGURATIONS {
        let theta = rng.within(&limits);
        let all = Ur5FromToml.kinematics(&theta);
        let hand = Ur5.kinematics(&theta);
        let difference = max_diff(pose(&Ur5FromToml, &theta), pose(&Ur5, &theta))
            .max(max_diff(
                all.spatial_jacobian.iter().copied(),
                hand.spatial_jacobian.iter().copied(),
            ))
            .max(max_diff(
                all.body_jacobian.iter().copied(),
                hand.body_jacobian.iter().copied(),
            ));
        assert!(
            difference <= TOLERANCE,
            "UR5 from TOML at θ = {theta:?}: {difference:e}"
        );
    }
}

#[test]
fn the_run_time_evaluator_reads_the_same_toml_file() {
    let text = include_str!("../../toml/ur5.toml");
    let read: PoeChain<f64, 6> = toml::from_str(text).expect("the schema");
    let hand = Ur5.to_poe_chain().unwrap();
    let mut rng = Rng::new(0x7275_6e74);
    for _ in 0..CONFIGURATIONS {
        let theta = rng.within(&hand.joint_limits());
        let difference = max_diff(pose(&read, &theta), pose(&Ur5, &theta));
        assert!(difference <= TOLERANCE, "θ = {theta:?}: {difference:e}");
    }
    assert_eq!(read.joint_limits(), Ur5.joint_limits());
    // And in f32, as firmware would read it.
    let single: PoeChain<f32, 6> = toml::from_str(text).expect("the schema in f32");
    assert_eq!(single.joints()[1].axis.y, -1.0);
}
