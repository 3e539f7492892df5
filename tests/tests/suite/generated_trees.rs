//! Generated trees (`#[chain(urdf = .., base = .., frames = [..])]`) against
//! independent oracles: a `PoeTree` written by hand from the URDF's numbers,
//! finite differences of the generated poses (with the mimic couplings
//! applied by the derivative itself), J^s_k = Ad_{g_k} J^b_k per frame,
//! exact zero columns, and the Robotiq 2F-85's mirror symmetry.

use nalgebra::{Matrix3, Matrix4, SMatrix, Vector3};
use screwgen::{Chain, Joint, Kinematics, Mimic, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
use screwgen_testkit::assert_close;
use screwgen_testkit::se3::{adjoint, vee};

/// `tests/ui/fixtures/tree.urdf`: a waist, two arms (the right one mimics
/// the left with multiplier −1), a follower mimicking a prismatic side slide
/// with multiplier 2 and offset 0.1 (its own `sin_cos`), and a pad behind a
/// fixed joint with a leftover `<mimic>` (ignored, as ROS does).
#[derive(Kinematics)]
#[chain(
    urdf = "ui/fixtures/tree.urdf",
    base = "base",
    frames = ["pad", "right", "follower", "side", "base"]
)]
struct Fixture;

/// The same tree written by hand from the URDF's origins and axes, in the
/// generated order (depth-first: waist, left_arm, right_arm, follower_joint,
/// then side_joint).
fn fixture_by_hand() -> PoeTree<f64, 3, 5, 5> {
    let at = |x: f64, y: f64, z: f64| Se3::from_parts(Matrix3::identity(), Vector3::new(x, y, z));
    PoeTree::new(
        [
            TreeJoint::new(
                Joint::revolute(Vector3::z(), Vector3::new(0.0, 0.0, 0.5)),
                None,
            ),
            TreeJoint::new(
                Joint::revolute(Vector3::y(), Vector3::new(0.0, 0.2, 0.5)),
                Some(0),
            ),
            TreeJoint::new(
                Joint::revolute(Vector3::y(), Vector3::new(0.0, -0.2, 0.5)),
                Some(0),
            )
            .mimicking(Mimic::new(1, -1.0, 0.0)),
            TreeJoint::new(
                Joint::revolute(Vector3::z(), Vector3::new(0.0, 0.0, 0.5)),
                Some(0),
            )
            .mimicking(Mimic::new(4, 2.0, 0.1)),
            TreeJoint::new(Joint::prismatic(Vector3::x()), None),
        ],
        [
            TreeFrame::new(Some(1), at(0.0, 0.2, 0.2)),
            TreeFrame::new(Some(2), at(0.0, -0.2, 0.5)),
            TreeFrame::new(Some(3), at(0.0, 0.0, 0.5)),
            TreeFrame::new(Some(4), at(0.0, 0.0, 0.0)),
            TreeFrame::new(None, at(0.0, 0.0, 0.0)),
        ],
    )
    .unwrap()
}

/// The Robotiq 2F-85 (`robots/urdf/robotiq_2f_85.urdf`): one actuated joint
/// and five mimic joints, both pads and both spring links.
#[derive(Kinematics)]
#[chain(
    urdf = "../robots/urdf/robotiq_2f_85.urdf",
    base = "base_link",
    frames = [
        "robotiq_2f_85_right_pad",
        "robotiq_2f_85_left_pad",
        "robotiq_2f_85_right_spring_link",
        "robotiq_2f_85_left_spring_link"
    ]
)]
struct Robotiq;

/// J^s of every frame by central differences of the generated poses:
/// column i is vee((g(θ + h e_i) − g(θ − h e_i)) / 2h · g(θ)⁻¹).
fn finite_difference<T, const N: usize, const F: usize>(
    tree: &T,
    theta: &[f64; N],
) -> [SMatrix<f64, 6, N>; F]
where
    T: Tree<N, F, Scalar = f64>,
{
    let h = 1e-6;
    let at = |theta: &[f64; N]| tree.frame_poses(theta).map(|g| g.to_homogeneous());
    let here = at(theta);
    core::array::from_fn(|k| {
        let inverse = here[k].try_inverse().unwrap();
        let mut jacobian = SMatrix::<f64, 6, N>::zeros();
        for i in 0..N {
            let (mut plus, mut minus) = (*theta, *theta);
            plus[i] += h;
            minus[i] -= h;
            let derivative: Matrix4<f64> = (at(&plus)[k] - at(&minus)[k]) / (2.0 * h);
            jacobian.set_column(i, &vee(&(derivative * inverse)));
        }
        jacobian
    })
}

/// The checks every generated tree passes at `theta`: J^s against finite
/// differences, J^s = Ad_g J^b, the four functions agreeing, and each
/// zero column of `reference` exactly zero in the generated J^s and J^b.
fn check<T, const N: usize, const F: usize>(
    tree: &T,
    reference: &impl Tree<N, F, Scalar = f64>,
    theta: &[f64; N],
) where
    T: Tree<N, F, Scalar = f64>,
{
    let all = tree.frame_kinematics(theta);
    let expected = reference.frame_kinematics(theta);
    let differences = finite_difference(tree, theta);
    let (poses, spatial, body) = (
        tree.frame_poses(theta),
        tree.frame_spatial_jacobians(theta),
        tree.frame_body_jacobians(theta),
    );
    let (both_poses, both_spatial) = tree.frame_poses_and_spatial_jacobians(theta);
    for k in 0..F {
        let what = |s: &str| format!("frame {k}: {s}");
        let g = all[k].pose.to_homogeneous();
        assert_close(&g, &expected[k].pose.to_homogeneous(), 1e-12, &what("pose"));
        assert_close(&poses[k].to_homogeneous(), &g, 1e-15, &what("frame_poses"));
        assert_close(
            &both_poses[k].to_homogeneous(),
            &g,
            1e-15,
            &what("frame_poses_and_spatial_jacobians: pose"),
        );
        assert_close(
            &both_spatial[k],
            &expected[k].spatial_jacobian,
            1e-12,
            &what("frame_poses_and_spatial_jacobians: J^s"),
        );
        assert_close(
            &all[k].spatial_jacobian,
            &expected[k].spatial_jacobian,
            1e-12,
            &what("J^s"),
        );
        assert_close(
            &spatial[k],
            &all[k].spatial_jacobian,
            1e-15,
            &what("frame_spatial_jacobians"),
        );
        assert_close(
            &all[k].body_jacobian,
            &expected[k].body_jacobian,
            1e-12,
            &what("J^b"),
        );
        assert_close(
            &body[k],
            &all[k].body_jacobian,
            1e-15,
            &what("frame_body_jacobians"),
        );
        assert_close(
            &all[k].spatial_jacobian,
            &differences[k],
            1e-7,
            &what("J^s by differences"),
        );
        let moved = adjoint(&g) * all[k].body_jacobian;
        assert_close(
            &all[k].spatial_jacobian,
            &moved,
            1e-12,
            &what("J^s = Ad_g J^b"),
        );
        for i in 0..N {
            if expected[k].spatial_jacobian.column(i).amax() == 0.0 {
                assert_eq!(
                    all[k].spatial_jacobian.column(i).amax(),
                    0.0,
                    "{}",
                    what("zero J^s")
                );
                assert_eq!(
                    all[k].body_jacobian.column(i).amax(),
                    0.0,
                    "{}",
                    what("zero J^b")
                );
            }
        }
    }
}

#[test]
fn the_fixture_is_its_tree_by_hand() {
    assert_eq!(Fixture::JOINT_NAMES, ["waist", "left_arm", "side_joint"]);
    assert_eq!(
        Fixture::FRAME_NAMES,
        ["pad", "right", "follower", "side", "base"]
    );
    let reference = fixture_by_hand();
    for theta in [[0.0, 0.0, 0.0], [0.3, -0.7, 0.25], [-1.9, 1.2, -0.4]] {
        check(&Fixture, &reference, &theta);
    }
    // The base frame never moves; the side slide moves only its frame and the
    // follower (through the mimic).
    let [.., side, base] = Fixture.frame_spatial_jacobians(&[0.3, -0.7, 0.25]);
    assert_eq!(base.amax(), 0.0);
    assert_eq!(side.column(0).amax(), 0.0);
    let [_, _, follower, ..] = Fixture.frame_spatial_jacobians(&[0.3, -0.7, 0.25]);
    // θ_follower = 2 θ_side + 0.1 about z through (0, 0, 0.5) on the waist
    // (the slide itself is not on the follower's path): the column of θ_side
    // is twice the follower's twist [0; z].
    let column = follower.column(2);
    assert_eq!(column.as_slice(), &[0.0, 0.0, 0.0, 0.0, 0.0, 2.0]);
}

#[test]
fn to_poe_tree_is_the_tree_by_hand() {
    let generated = Fixture.to_poe_tree().unwrap();
    let theta = [0.4, 0.1, -0.3];
    let (a, b) = (
        generated.frame_poses(&theta),
        fixture_by_hand().frame_poses(&theta),
    );
    for k in 0..5 {
        assert_close(
            &a[k].to_homogeneous(),
            &b[k].to_homogeneous(),
            1e-14,
            "to_poe_tree",
        );
    }
}

#[test]
fn robotiq_mimic_joints_follow_the_driver() {
    assert_eq!(Robotiq::JOINT_NAMES, ["robotiq_2f_85_right_driver_joint"]);
    let reference = Robotiq.to_poe_tree().unwrap();
    for opening in [0.0, 0.2, 0.5, 0.834] {
        check(&Robotiq, &reference, &[opening]);
        let [right, left, right_spring, left_spring] = Robotiq.frame_poses(&[opening]);
        // The left finger is the right one turned by π about z.
        for (r, l) in [(right, left), (right_spring, left_spring)] {
            let mirrored = Vector3::new(-r.translation.x, -r.translation.y, r.translation.z);
            assert!((l.translation - mirrored).norm() < 1e-12, "{opening}");
        }
        // The follower turns back what the driver turns: the pads stay
        // parallel to the base (a parallel gripper).
        assert!(
            (right.rotation - Matrix3::identity()).amax() < 1e-12,
            "{opening}"
        );
    }
    // Closing moves the pads towards each other.
    let open = Robotiq.frame_poses(&[0.0]);
    let closed = Robotiq.frame_poses(&[0.8]);
    assert!(closed[0].translation.y < open[0].translation.y);
    // One frame is a chain over the one actuated joint.
    let pad = Robotiq.frame(0);
    let jacobian = pad.spatial_jacobian(&[0.3]);
    assert_close(
        &jacobian,
        &finite_difference(&Robotiq, &[0.3])[0],
        1e-7,
        "pad",
    );
}
