//! The run-time tree evaluator `PoeTree` on random trees drawn by proptest
//! (branching, frames on the base and in the middle of branches, mimic
//! joints following mimic joints), against an independent oracle: for each
//! frame, the serial `PoeChain` of the joints on its path with the coupled
//! angles set by hand, its J^s columns summed by the chain rule.

use proptest::prelude::*;
use screwgen::nalgebra::{Matrix3, SMatrix, UnitQuaternion, Vector3};
use screwgen::{Chain, Joint, Mimic, PoeChain, PoeTree, Se3, Tree, TreeFrame, TreeJoint};

const N: usize = 5;
const J: usize = 7;
const F: usize = 4;
/// The longest path a frame can have.
const DEPTH: usize = J;

/// One drawn joint: its parent pick, kind, axis, point, and, for the two
/// mimic joints, master pick, multiplier and offset.
type JointDraw = (f64, u8, [f64; 3], [f64; 3], f64, f64, f64);

fn unit(v: [f64; 3]) -> Vector3<f64> {
    let v = Vector3::from(v) + Vector3::new(0.3, -0.2, 0.1);
    v / v.norm()
}

fn build(joints: &[JointDraw; J], frames: &[(f64, [f64; 7]); F]) -> PoeTree<f64, N, F, J> {
    // Joints 2 and 5 (from 0) are the mimic joints.
    let tree_joints = core::array::from_fn(|j| {
        let (parent, kind, axis, point, master, multiplier, offset) = joints[j];
        let parent = ((parent * (j + 1) as f64) as usize).checked_sub(1);
        let joint = match kind % 3 {
            0 => Joint::revolute(unit(axis), Vector3::from(point)),
            1 => Joint::prismatic(unit(axis)),
            _ => Joint::helical(unit(axis), Vector3::from(point), 0.1 * offset),
        };
        let tree_joint = TreeJoint::new(joint, parent);
        if j == 2 || j == 5 {
            let master = (master * j as f64) as usize;
            tree_joint.mimicking(Mimic::new(master, multiplier, offset))
        } else {
            tree_joint
        }
    });
    let tree_frames = frames.map(|(parent, pose)| {
        let parent = ((parent * (J + 1) as f64) as usize).checked_sub(1);
        let rotation =
            UnitQuaternion::from_quaternion([pose[0] + 1.5, pose[1], pose[2], pose[3]].into());
        let home = Se3::from_parts(
            rotation.to_rotation_matrix().into_inner(),
            Vector3::new(pose[4], pose[5], pose[6]),
        );
        TreeFrame::new(parent, home)
    });
    PoeTree::new(tree_joints, tree_frames).unwrap()
}

/// θ entry and affine coupling of each physical joint, walked by hand.
fn coupling(tree: &PoeTree<f64, N, F, J>, mut j: usize) -> (usize, f64, f64) {
    let (mut scale, mut shift) = (1.0, 0.0);
    while let Some(mimic) = tree.joints()[j].mimic {
        shift += scale * mimic.offset;
        scale *= mimic.multiplier;
        j = mimic.master;
    }
    let coordinate = tree.joints()[..j]
        .iter()
        .filter(|joint| joint.mimic.is_none())
        .count();
    (coordinate, scale, shift)
}

/// Frame k's path as a serial chain (padded at the base with joints at
/// θ = 0 of zero motion: prismatic slides set to 0), its angles, and which
/// θ entry and factor each chain column feeds.
#[allow(clippy::type_complexity)]
fn path_chain(
    tree: &PoeTree<f64, N, F, J>,
    k: usize,
    theta: &[f64; N],
) -> (
    PoeChain<f64, DEPTH>,
    [f64; DEPTH],
    [Option<(usize, f64)>; DEPTH],
) {
    let mut path = Vec::new();
    let mut current = tree.frames()[k].parent;
    while let Some(j) = current {
        path.push(j);
        current = tree.joints()[j].parent;
    }
    path.reverse();
    let pad = DEPTH - path.len();
    let mut joints = [Joint::prismatic(Vector3::x()); DEPTH];
    let mut angles = [0.0; DEPTH];
    let mut feeds = [None; DEPTH];
    for (slot, &j) in path.iter().enumerate() {
        let (coordinate, scale, shift) = coupling(tree, j);
        joints[pad + slot] = tree.joints()[j].joint;
        angles[pad + slot] = scale * theta[coordinate] + shift;
        feeds[pad + slot] = Some((coordinate, scale));
    }
    let chain = PoeChain::new(joints, tree.frames()[k].home_pose).unwrap();
    (chain, angles, feeds)
}

fn joint_draw() -> impl Strategy<Value = JointDraw> {
    let v = || prop::array::uniform3(-1.0..1.0f64);
    (
        0.0..1.0f64,
        0u8..3,
        v(),
        v(),
        0.0..1.0f64,
        -2.0..2.0f64,
        -0.5..0.5f64,
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn every_frame_is_the_chain_of_its_path(
        joints in prop::array::uniform7(joint_draw()),
        frames in prop::array::uniform4((0.0..1.0f64, prop::array::uniform7(-1.0..1.0f64))),
        theta in prop::array::uniform5(-3.0..3.0f64),
    ) {
        let tree = build(&joints, &frames);
        let all = tree.frame_kinematics(&theta);
        for (k, frame) in all.iter().enumerate() {
            let (chain, angles, feeds) = path_chain(&tree, k, &theta);
            let expected = chain.kinematics(&angles);
            let pose_error = (frame.pose.to_homogeneous() - expected.pose.to_homogeneous()).amax();
            prop_assert!(pose_error < 1e-12, "frame {k}: pose off by {pose_error}");
            // Chain rule: ∂g/∂θ_i = Σ over path joints fed by θ_i of factor · column.
            let mut spatial = SMatrix::<f64, 6, N>::zeros();
            let mut body = SMatrix::<f64, 6, N>::zeros();
            let mut moving = [false; N];
            for (slot, feed) in feeds.iter().enumerate() {
                if let Some((coordinate, scale)) = *feed {
                    moving[coordinate] = true;
                    let mut column = spatial.column_mut(coordinate);
                    column += expected.spatial_jacobian.column(slot) * scale;
                    let mut column = body.column_mut(coordinate);
                    column += expected.body_jacobian.column(slot) * scale;
                }
            }
            prop_assert!((frame.spatial_jacobian - spatial).amax() < 1e-11, "frame {k}: J^s");
            prop_assert!((frame.body_jacobian - body).amax() < 1e-11, "frame {k}: J^b");
            let alone = tree.frame_body_jacobians(&theta)[k];
            prop_assert!((alone - body).amax() < 1e-11, "frame {k}: J^b alone");
            for (i, moves) in moving.iter().enumerate() {
                if !moves {
                    prop_assert_eq!(frame.spatial_jacobian.column(i).amax(), 0.0);
                    prop_assert_eq!(alone.column(i).amax(), 0.0);
                }
            }
            // The frame view is the same chain.
            let view = tree.frame(k);
            prop_assert_eq!(view.forward_kinematics(&theta), tree.frame_pose(k, &theta));
            prop_assert!((view.spatial_jacobian(&theta) - spatial).amax() < 1e-11);
        }
    }
}

#[test]
fn the_view_works_with_the_analysis() {
    // Planar two-link arm as a tree with an elbow frame and a hand frame:
    // the hand's view has the planar RR example's Jacobian rank.
    let link = |x: f64| Se3::from_parts(Matrix3::identity(), Vector3::new(x, 0.0, 0.0));
    let tree = PoeTree::<f64, 2, 2>::new(
        [
            TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None),
            TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::x()), Some(0)),
        ],
        [
            TreeFrame::new(Some(0), link(1.0)),
            TreeFrame::new(Some(1), link(1.5)),
        ],
    )
    .unwrap();
    let hand = tree.frame(1);
    let svd = screwgen::JacobianSvd::new(&hand.spatial_jacobian(&[0.3, 0.0])).unwrap();
    // Stretched out: still rank 2 in J^s (the planar rows), σ > 0.
    assert_eq!(svd.rank(1e-9), 2);
    let elbow = tree.frame(0);
    let svd = screwgen::JacobianSvd::new(&elbow.spatial_jacobian(&[0.3, 0.4])).unwrap();
    assert_eq!(svd.rank(1e-9), 1, "joint 2 does not move the elbow");
}
