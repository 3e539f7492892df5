//! A tree in the run-time tree schema, `toml/waist_two_arms.toml`: the
//! derive reads it at compile time (`#[chain(file = "..")]`), `PoeTree`
//! deserializes it at run time, and both agree with finite differences.

use screwgen::{Kinematics, PoeTree, Tree};

#[derive(Kinematics)]
#[chain(file = "toml/waist_two_arms.toml")]
struct TwoArms;

#[test]
fn the_derive_and_the_run_time_reader_read_one_schema() {
    let text = include_str!("../../toml/waist_two_arms.toml");
    let tree: PoeTree<f64, 4, 3, 5> = toml::from_str(text).expect("the run-time schema");
    assert_eq!(
        TwoArms::JOINT_NAMES,
        ["waist", "left_shoulder", "left_elbow", "gripper"]
    );
    assert_eq!(TwoArms::FRAME_NAMES, ["left_hand", "right_hand", "chest"]);
    assert_eq!(Tree::joint_limits(&TwoArms)[3], Some([0.0, 0.04]));
    for theta in [[0.0; 4], [0.4, -0.3, 1.2, 0.02], [-1.1, 0.8, -0.5, 0.01]] {
        let found = TwoArms.frame_kinematics(&theta);
        let expected = tree.frame_kinematics(&theta);
        for k in 0..3 {
            let pose = (found[k].pose.to_homogeneous() - expected[k].pose.to_homogeneous()).amax();
            assert!(pose < 1e-14, "frame {k}: {pose}");
            assert!((found[k].spatial_jacobian - expected[k].spatial_jacobian).amax() < 1e-14);
            assert!((found[k].body_jacobian - expected[k].body_jacobian).amax() < 1e-14);
        }
        // The right hand follows θ_right = −θ_left_shoulder + 0.1: by central
        // differences of its generated position.
        let h = 1e-6;
        let (mut plus, mut minus) = (theta, theta);
        plus[1] += h;
        minus[1] -= h;
        let velocity = (TwoArms.frame_poses(&plus)[1].translation
            - TwoArms.frame_poses(&minus)[1].translation)
            / (2.0 * h);
        let column = found[1].spatial_jacobian.column(1);
        let v = screwgen::nalgebra::Vector3::new(column[0], column[1], column[2]);
        let w = screwgen::nalgebra::Vector3::new(column[3], column[4], column[5]);
        assert!((velocity - (v + w.cross(&found[1].pose.translation))).norm() < 1e-8);
    }
}
