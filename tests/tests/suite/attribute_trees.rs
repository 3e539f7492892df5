//! Trees written in the attribute (`parent = ".."` on joints, `frame(..)`
//! items) against the run-time `PoeTree` built from the same numbers by hand,
//! and finite differences of the generated poses.

use screwgen::nalgebra::{Matrix3, Vector3};
use screwgen::{Joint, Kinematics, PoeTree, Se3, Tree, TreeFrame, TreeJoint};

/// A waist with two arms of two joints each, a head on the waist and a
/// frame on the base; the arm lengths are fields.
#[derive(Kinematics)]
#[chain(
    revolute(name = "waist", omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(name = "left_shoulder", parent = "waist", omega = [0, 1, 0], q = [0, 0.2, 1]),
    revolute(name = "left_elbow", parent = "left_shoulder", omega = [0, 1, 0], q = [upper, 0.2, 1]),
    revolute(name = "right_shoulder", parent = "waist", omega = [0, 1, 0], q = [0, -0.2, 1]),
    prismatic(name = "right_slide", parent = "right_shoulder", v = [1, 0, 0]),
    frame(name = "left_hand", parent = "left_elbow", g0(translation = [upper + lower, 0.2, 1])),
    frame(name = "right_hand", parent = "right_slide", g0(translation = [upper, -0.2, 1])),
    frame(name = "head", parent = "waist", g0(rotation = [[0, -1, 0], [1, 0, 0], [0, 0, 1]], translation = [0, 0, 1.3])),
    frame(name = "floor")
)]
struct TwoArms {
    upper: f64,
    lower: f64,
}

fn by_hand(upper: f64, lower: f64) -> PoeTree<f64, 5, 4> {
    let at = |p: Vector3<f64>| Se3::from_parts(Matrix3::identity(), p);
    PoeTree::new(
        [
            TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None),
            TreeJoint::new(
                Joint::revolute(Vector3::y(), Vector3::new(0.0, 0.2, 1.0)),
                Some(0),
            ),
            TreeJoint::new(
                Joint::revolute(Vector3::y(), Vector3::new(upper, 0.2, 1.0)),
                Some(1),
            ),
            TreeJoint::new(
                Joint::revolute(Vector3::y(), Vector3::new(0.0, -0.2, 1.0)),
                Some(0),
            ),
            TreeJoint::new(Joint::prismatic(Vector3::x()), Some(3)),
        ],
        [
            TreeFrame::new(Some(2), at(Vector3::new(upper + lower, 0.2, 1.0))),
            TreeFrame::new(Some(4), at(Vector3::new(upper, -0.2, 1.0))),
            TreeFrame::new(
                Some(0),
                Se3::from_parts(
                    Matrix3::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0),
                    Vector3::new(0.0, 0.0, 1.3),
                ),
            ),
            TreeFrame::new(None, Se3::identity()),
        ],
    )
    .unwrap()
}

#[test]
fn an_attribute_tree_is_its_poe_tree() {
    let robot = TwoArms {
        upper: 0.35,
        lower: 0.3,
    };
    assert_eq!(
        TwoArms::FRAME_NAMES,
        ["left_hand", "right_hand", "head", "floor"]
    );
    assert_eq!(TwoArms::JOINT_NAMES[4], "right_slide");
    let reference = by_hand(0.35, 0.3);
    for theta in [
        [0.0; 5],
        [0.3, -0.5, 1.1, 0.2, 0.05],
        [-2.0, 1.0, -0.4, 0.7, -0.1],
    ] {
        let found = robot.frame_kinematics(&theta);
        let expected = reference.frame_kinematics(&theta);
        for k in 0..4 {
            let pose = (found[k].pose.to_homogeneous() - expected[k].pose.to_homogeneous()).amax();
            assert!(pose < 1e-14, "frame {k}: {pose}");
            assert!((found[k].spatial_jacobian - expected[k].spatial_jacobian).amax() < 1e-14);
            assert!((found[k].body_jacobian - expected[k].body_jacobian).amax() < 1e-14);
            for i in 0..5 {
                let zero = expected[k].spatial_jacobian.column(i).amax() == 0.0;
                assert_eq!(found[k].spatial_jacobian.column(i).amax() == 0.0, zero);
            }
        }
        // The left hand by central differences of the generated pose.
        let h = 1e-6;
        for i in 0..5 {
            let (mut plus, mut minus) = (theta, theta);
            plus[i] += h;
            minus[i] -= h;
            let velocity = (robot.frame_poses(&plus)[0].translation
                - robot.frame_poses(&minus)[0].translation)
                / (2.0 * h);
            let column = found[0].spatial_jacobian.column(i);
            let (v, w) = (
                Vector3::new(column[0], column[1], column[2]),
                Vector3::new(column[3], column[4], column[5]),
            );
            // The velocity of the hand's origin p is v + ω × p.
            let expected = v + w.cross(&found[0].pose.translation);
            assert!((velocity - expected).norm() < 1e-8, "column {i}");
        }
    }
    let own = robot.to_poe_tree().unwrap();
    let theta = [0.1, 0.2, 0.3, 0.4, 0.5];
    let a = own.frame_poses(&theta)[1].to_homogeneous();
    let b = reference.frame_poses(&theta)[1].to_homogeneous();
    assert!((a - b).amax() < 1e-15);
}
