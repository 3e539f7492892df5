//! The Unitree G1 (29 joints, `urdf/g1_29dof.urdf`) as a run-time tree:
//! its five frames of interest (both hands, both feet, the head) read as
//! five serial chains by the derive, merged into one `PoeTree` over the 29
//! joints, and checked against the `k` crate's per-link transforms read
//! from the URDF itself, and against each generated serial chain.

use screwgen::{Chain, Joint, Kinematics, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
use screwgen_robots::G1;

const URDF: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/g1_29dof.urdf");

#[derive(Kinematics)]
#[chain(urdf = "urdf/g1_29dof.urdf", base = "pelvis", tip = "left_rubber_hand")]
struct LeftHand;

#[derive(Kinematics)]
#[chain(
    urdf = "urdf/g1_29dof.urdf",
    base = "pelvis",
    tip = "right_rubber_hand"
)]
struct RightHand;

#[derive(Kinematics)]
#[chain(
    urdf = "urdf/g1_29dof.urdf",
    base = "pelvis",
    tip = "left_ankle_roll_link"
)]
struct LeftFoot;

#[derive(Kinematics)]
#[chain(
    urdf = "urdf/g1_29dof.urdf",
    base = "pelvis",
    tip = "right_ankle_roll_link"
)]
struct RightFoot;

#[derive(Kinematics)]
#[chain(urdf = "urdf/g1_29dof.urdf", base = "pelvis", tip = "head_link")]
struct Head;

const FRAMES: [&str; 5] = [
    "left_rubber_hand",
    "right_rubber_hand",
    "left_ankle_roll_link",
    "right_ankle_roll_link",
    "head_link",
];

/// A frame's joints by name, its PoE joints and its g0.
type FramePath = (Vec<&'static str>, Vec<Joint<f64>>, Se3<f64>);

/// Each frame's path.
fn paths() -> Vec<FramePath> {
    fn of<const N: usize>(
        names: [&'static str; N],
        chain: screwgen::PoeChain<f64, N>,
    ) -> FramePath {
        (names.to_vec(), chain.joints().to_vec(), *chain.home_pose())
    }
    vec![
        of(LeftHand::JOINT_NAMES, LeftHand.to_poe_chain().unwrap()),
        of(RightHand::JOINT_NAMES, RightHand.to_poe_chain().unwrap()),
        of(LeftFoot::JOINT_NAMES, LeftFoot.to_poe_chain().unwrap()),
        of(RightFoot::JOINT_NAMES, RightFoot.to_poe_chain().unwrap()),
        of(Head::JOINT_NAMES, Head.to_poe_chain().unwrap()),
    ]
}

/// The whole G1 as one tree, joints in first-seen order, and their names.
fn g1() -> (PoeTree<f64, 29, 5>, Vec<&'static str>) {
    let mut names: Vec<&'static str> = Vec::new();
    let mut joints: Vec<TreeJoint<f64>> = Vec::new();
    let mut frames = Vec::new();
    for (path, path_joints, home) in paths() {
        let mut parent = None;
        for (name, joint) in path.iter().zip(&path_joints) {
            let index = match names.iter().position(|n| n == name) {
                Some(index) => index,
                None => {
                    names.push(name);
                    joints.push(TreeJoint::new(*joint, parent));
                    names.len() - 1
                }
            };
            parent = Some(index);
        }
        frames.push(TreeFrame::new(parent, home));
    }
    let tree = PoeTree::new(joints.try_into().unwrap(), frames.try_into().unwrap()).unwrap();
    (tree, names)
}

/// A configuration within every joint's limits (all 29 have them).
fn theta(tree: &PoeTree<f64, 29, 5>, seed: u64) -> [f64; 29] {
    let limits = Tree::joint_limits(tree);
    core::array::from_fn(|i| {
        let [lower, upper] = limits[i].expect("every G1 joint has limits");
        let wave = ((seed as f64 + 1.0) * (i as f64 + 0.5)).sin();
        0.5 * (lower + upper) + 0.45 * (upper - lower) * wave
    })
}

#[test]
fn the_five_frames_match_k() {
    let (tree, names) = g1();
    assert_eq!(names.len(), 29);
    let robot = k::Chain::<f64>::from_urdf_file(URDF).expect("k reads the URDF");
    for seed in 0..5 {
        let theta = theta(&tree, seed);
        let poses = tree.frame_poses(&theta);
        for (frame, link) in FRAMES.iter().enumerate() {
            let end = robot.find_link(link).expect("the link");
            let serial = k::SerialChain::from_end(end);
            let positions: Vec<f64> = serial
                .iter_joints()
                .map(|joint| theta[names.iter().position(|n| *n == joint.name).unwrap()])
                .collect();
            serial.set_joint_positions(&positions).unwrap();
            serial.update_transforms();
            let expected = end.world_transform().unwrap().to_homogeneous();
            let found = poses[frame].to_homogeneous();
            // k has its own nalgebra: compare entry by entry.
            let error = (0..16)
                .map(|e| (found[(e / 4, e % 4)] - expected[(e / 4, e % 4)]).abs())
                .fold(0.0, f64::max);
            assert!(error < 1e-12, "{link}: off by {error}");
        }
    }
}

#[test]
fn each_frame_of_the_tree_is_its_generated_chain() {
    let (tree, names) = g1();
    let theta = theta(&tree, 7);
    let pick = |chain_names: &[&str]| -> Vec<f64> {
        chain_names
            .iter()
            .map(|name| theta[names.iter().position(|n| n == name).unwrap()])
            .collect()
    };
    let all = tree.frame_kinematics(&theta);
    fn compare<const N: usize>(
        chain: &impl Chain<N, Scalar = f64>,
        chain_names: [&str; N],
        theta: &[f64],
        frame: &screwgen::PoseAndJacobians<f64, 29>,
        names: &[&str],
    ) {
        let local: [f64; N] = theta.try_into().unwrap();
        let expected = chain.kinematics(&local);
        assert!((frame.pose.to_homogeneous() - expected.pose.to_homogeneous()).amax() < 1e-12);
        for (i, name) in chain_names.iter().enumerate() {
            let column = names.iter().position(|n| n == name).unwrap();
            let found = frame.spatial_jacobian.column(column);
            assert!(
                (found - expected.spatial_jacobian.column(i)).amax() < 1e-12,
                "{name}"
            );
            let found = frame.body_jacobian.column(column);
            assert!(
                (found - expected.body_jacobian.column(i)).amax() < 1e-12,
                "{name}"
            );
        }
        // The other columns are exactly zero.
        let moving = chain_names.len();
        let zero = (0..29)
            .filter(|&c| frame.spatial_jacobian.column(c).amax() == 0.0)
            .count();
        assert_eq!(zero, 29 - moving);
    }
    compare(
        &LeftHand,
        LeftHand::JOINT_NAMES,
        &pick(&LeftHand::JOINT_NAMES),
        &all[0],
        &names,
    );
    compare(
        &RightHand,
        RightHand::JOINT_NAMES,
        &pick(&RightHand::JOINT_NAMES),
        &all[1],
        &names,
    );
    compare(
        &LeftFoot,
        LeftFoot::JOINT_NAMES,
        &pick(&LeftFoot::JOINT_NAMES),
        &all[2],
        &names,
    );
    compare(
        &RightFoot,
        RightFoot::JOINT_NAMES,
        &pick(&RightFoot::JOINT_NAMES),
        &all[3],
        &names,
    );
    compare(
        &Head,
        Head::JOINT_NAMES,
        &pick(&Head::JOINT_NAMES),
        &all[4],
        &names,
    );
    // The head sits behind the waist's three joints only.
    assert_eq!(
        Head::JOINT_NAMES,
        ["waist_yaw_joint", "waist_roll_joint", "waist_pitch_joint"]
    );
}

#[test]
fn the_generated_tree_is_the_run_time_tree() {
    let (tree, names) = g1();
    assert_eq!(G1::FRAME_NAMES, FRAMES);
    assert_eq!(G1::DOF, 29);
    // θ is depth-first from the pelvis in file order: the legs, then the
    // waist and the arms behind it.
    assert_eq!(G1::JOINT_NAMES[0], "left_hip_pitch_joint");
    assert_eq!(G1::JOINT_NAMES[6], "right_hip_pitch_joint");
    assert_eq!(G1::JOINT_NAMES[12], "waist_yaw_joint");
    assert_eq!(G1::JOINT_NAMES[15], "left_shoulder_pitch_joint");
    // Generated θ index → the hand-built tree's index.
    let order: [usize; 29] =
        core::array::from_fn(|i| names.iter().position(|n| *n == G1::JOINT_NAMES[i]).unwrap());
    for seed in 0..5 {
        let theta = theta(&tree, seed);
        let local: [f64; 29] = core::array::from_fn(|i| theta[order[i]]);
        let expected = tree.frame_kinematics(&theta);
        let poses = G1.frame_poses(&local);
        let spatial = G1.frame_spatial_jacobians(&local);
        let body = G1.frame_body_jacobians(&local);
        let all = G1.frame_kinematics(&local);
        for k in 0..5 {
            let pose_error = |found: &Se3<f64>| {
                (found.to_homogeneous() - expected[k].pose.to_homogeneous()).amax()
            };
            assert!(pose_error(&poses[k]) < 1e-12, "frame {k}");
            assert!(pose_error(&all[k].pose) < 1e-12, "frame {k}");
            for (i, &j) in order.iter().enumerate() {
                let reference = expected[k].spatial_jacobian.column(j);
                for found in [&spatial[k], &all[k].spatial_jacobian] {
                    assert!((found.column(i) - reference).amax() < 1e-12, "J^s {k} {i}");
                    // Off the frame's path: exactly zero, as in the reference.
                    assert_eq!(found.column(i).amax() == 0.0, reference.amax() == 0.0);
                }
                let reference = expected[k].body_jacobian.column(j);
                for found in [&body[k], &all[k].body_jacobian] {
                    assert!((found.column(i) - reference).amax() < 1e-12, "J^b {k} {i}");
                    assert_eq!(found.column(i).amax() == 0.0, reference.amax() == 0.0);
                }
            }
        }
    }
    // to_poe_tree is the same tree, in the generated order.
    let own = G1.to_poe_tree().unwrap();
    let theta = theta(&tree, 3);
    let local: [f64; 29] = core::array::from_fn(|i| theta[order[i]]);
    let [hand, ..] = own.frame_poses(&local);
    assert!((hand.to_homogeneous() - tree.frame_poses(&theta)[0].to_homogeneous()).amax() < 1e-12);
}

#[test]
fn one_frame_of_the_generated_tree_is_a_chain() {
    let (tree, names) = g1();
    let order: [usize; 29] =
        core::array::from_fn(|i| names.iter().position(|n| *n == G1::JOINT_NAMES[i]).unwrap());
    let theta = theta(&tree, 11);
    let local: [f64; 29] = core::array::from_fn(|i| theta[order[i]]);
    let head = G1.frame(4);
    let expected = Head.forward_kinematics(&[theta[0], theta[1], theta[2]]);
    assert_eq!(&names[..3], &Head::JOINT_NAMES);
    let found = head.forward_kinematics(&local);
    assert!((found.to_homogeneous() - expected.to_homogeneous()).amax() < 1e-12);
}
