//! `normalize_axes` (issue 14, item 7): a URDF whose elbow axis is written
//! with four digits, `0.7071 0.7071 0`, derived with the flag, against the
//! same arm built by hand at run time with the exact unit axis. The strict
//! default refusing that file is the ui test `ui/file/four_digit_axis.rs`.

use nalgebra::{Matrix3, Vector3};
use screwgen::{Chain, Joint, Kinematics, PoeChain, Se3};

#[derive(Kinematics)]
#[chain(
    urdf = "ui/fixtures/four_digit_axis.urdf",
    base = "base",
    tip = "tool",
    normalize_axes
)]
struct FourDigits;

/// The fixture by hand: the shoulder about z at height 0.1; the elbow at
/// height 0.4, its frame turned by Rx(π/2), so its axis (1, 1, 0)/√2 in that
/// frame is (1, 0, 1)/√2 in the base; the tool 0.25 along the elbow frame's x.
fn by_hand() -> PoeChain<f64, 2> {
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0);
    PoeChain::new(
        [
            Joint::revolute(Vector3::z(), Vector3::new(0.0, 0.0, 0.1)),
            Joint::revolute(Vector3::new(s, 0.0, s), Vector3::new(0.0, 0.0, 0.4)),
        ],
        Se3::from_parts(rx, Vector3::new(0.25, 0.0, 0.4)),
    )
    .unwrap()
}

#[test]
fn a_four_digit_axis_is_normalized_exactly() {
    let exact = by_hand();
    let derived = FourDigits;
    for step in 0..50 {
        let theta = [
            -2.9 + 0.117 * f64::from(step),
            1.3 - 0.071 * f64::from(step),
        ];
        let (a, b) = (derived.kinematics(&theta), exact.kinematics(&theta));
        assert!((a.pose.to_homogeneous() - b.pose.to_homogeneous()).amax() < 1e-14);
        assert!((a.spatial_jacobian - b.spatial_jacobian).amax() < 1e-14);
        assert!((a.body_jacobian - b.body_jacobian).amax() < 1e-14);
    }
    // The axis the generated chain carries is a unit vector to rounding.
    let axis = derived.to_poe_chain().unwrap().joints()[1]
        .twist()
        .fixed_rows::<3>(3)
        .into_owned();
    assert!((axis.norm() - 1.0).abs() < 1e-15);
}
