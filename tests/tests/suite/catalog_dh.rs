//! The catalog against its published data.
//!
//! Real arms: the derive's forward kinematics equals an independently coded
//! Denavit–Hartenberg forward kinematics (plain `Matrix4` products of the
//! manufacturer's table, `dh::DhTable`) at seeded random configurations
//! within the joint limits.
//!
//! Seed arms: the derive's pose and spatial Jacobian equal the closed forms of
//! the lecture notes, as corrected by `ERRATA.md`.

use std::f64::consts::PI;

use crate::dh::{cobra_s600_table, iiwa14_table, panda_table, ur10_table, ur5_table, DhTable};
use nalgebra::{Matrix2, Matrix3, SMatrix, Vector2, Vector3, Vector6};
use proptest::prelude::*;
use proptest::test_runner::{Config as ProptestConfig, RngSeed};
use screwgen::{Chain, PoeChain};
use screwgen_robots::{CobraS600, LbrIiwa14R820, Panda, PlanarRR, StanfordArm, Ur10, Ur5};
use screwgen_testkit::se3::{rot_x, rot_y, rot_z, skew};
use screwgen_testkit::{assert_close, Rng};

const CONFIGURATIONS: usize = 200;
const TOLERANCE: f64 = 1e-12;

fn check_against_dh<const N: usize>(
    name: &str,
    chain: &impl Chain<N, Scalar = f64>,
    table: &DhTable<N>,
    seed: u64,
) {
    let mut rng = Rng::new(seed);
    let ranges = table.ranges();
    let mut configurations = vec![[0.0; N]];
    configurations.extend((0..CONFIGURATIONS).map(|_| rng.config(&ranges)));
    for theta in &configurations {
        let generated = chain.forward_kinematics(theta).to_homogeneous();
        let published = table.forward_kinematics(theta);
        assert_close(
            &generated,
            &published,
            TOLERANCE,
            &format!("{name}: g_e at θ = {theta:?}"),
        );
    }
}

#[test]
fn ur5_matches_universal_robots_dh_table() {
    check_against_dh("UR5", &Ur5, &ur5_table(), 0x5552_3500);
}

#[test]
fn ur10_matches_universal_robots_dh_table() {
    check_against_dh("UR10", &Ur10, &ur10_table(), 0x5552_3130);
}

#[test]
fn panda_matches_franka_modified_dh_table_with_flange() {
    check_against_dh("Panda", &Panda, &panda_table(), 0x5041_4e44);
}

#[test]
fn iiwa14_matches_kuka_link_lengths() {
    check_against_dh(
        "LBR iiwa 14 R820",
        &LbrIiwa14R820,
        &iiwa14_table(),
        0x6969_7761,
    );
}

#[test]
fn cobra_s600_matches_its_dh_table() {
    check_against_dh("Cobra s600", &CobraS600, &cobra_s600_table(), 0x434f_4252);
}

fn check_limits<const N: usize>(name: &str, chain: &PoeChain<f64, N>, table: &DhTable<N>) {
    for (i, (joint, &(lower, upper))) in chain.joints().iter().zip(&table.ranges()).enumerate() {
        let [l, u] = joint
            .limits
            .unwrap_or_else(|| panic!("{name}: joint {} has no limits", i + 1));
        assert!(
            (l - lower).abs() <= 1e-15 && (u - upper).abs() <= 1e-15,
            "{name}: joint {} limits [{l}, {u}], datasheet [{lower}, {upper}]",
            i + 1
        );
    }
}

#[test]
fn joint_limits_are_the_datasheets() {
    let valid = "a catalog robot is a valid run-time chain";
    check_limits("UR5", &Ur5.to_poe_chain().expect(valid), &ur5_table());
    check_limits("UR10", &Ur10.to_poe_chain().expect(valid), &ur10_table());
    check_limits("Panda", &Panda.to_poe_chain().expect(valid), &panda_table());
    check_limits(
        "LBR iiwa 14 R820",
        &LbrIiwa14R820.to_poe_chain().expect(valid),
        &iiwa14_table(),
    );
    check_limits(
        "Cobra s600",
        &CobraS600.to_poe_chain().expect(valid),
        &cobra_s600_table(),
    );
}

#[test]
fn joint_names_are_the_manufacturers() {
    assert_eq!(
        Ur5::JOINT_NAMES,
        [
            "shoulder_pan",
            "shoulder_lift",
            "elbow",
            "wrist_1",
            "wrist_2",
            "wrist_3"
        ]
    );
    assert_eq!(Ur10::JOINT_NAMES, Ur5::JOINT_NAMES);
    assert_eq!(
        Panda::JOINT_NAMES,
        ["joint1", "joint2", "joint3", "joint4", "joint5", "joint6", "joint7"]
    );
    assert_eq!(
        LbrIiwa14R820::JOINT_NAMES,
        ["a1", "a2", "a3", "a4", "a5", "a6", "a7"]
    );
    assert_eq!(
        CobraS600::JOINT_NAMES,
        ["joint_1", "joint_2", "joint_3", "joint_4"]
    );
    assert_eq!(PlanarRR::JOINT_NAMES, ["shoulder", "elbow"]);
}

fn proptest_config(seed: u64) -> ProptestConfig {
    ProptestConfig {
        cases: CONFIGURATIONS as u32,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// Column i of a 6 x N matrix as a twist.
fn column<const N: usize>(m: &SMatrix<f64, 6, N>, i: usize) -> Vector6<f64> {
    m.fixed_view::<6, 1>(0, i).into_owned()
}

fn twist(v: Vector3<f64>, w: Vector3<f64>) -> Vector6<f64> {
    Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
}

// ---------------------------------------------------------------------------
// Planar RR (lecture notes, example 1)

fn planar_checks(l1: f64, l2: f64, t1: f64, t2: f64, rates: (f64, f64)) {
    let arm = PlanarRR { l1, l2 };
    let theta = [t1, t2];
    let (s1, c1) = t1.sin_cos();
    let (s12, c12) = (t1 + t2).sin_cos();

    // Forward kinematics: x = l1 c1 + l2 c12, y = l1 s1 + l2 s12, tool turned by θ1 + θ2.
    let pose = arm.forward_kinematics(&theta);
    let tip = Vector3::new(l1 * c1 + l2 * c12, l1 * s1 + l2 * s12, 0.0);
    assert_close(&pose.translation, &tip, TOLERANCE, "planar tip position");
    assert_close(
        &pose.rotation,
        &rot_z(t1 + t2),
        TOLERANCE,
        "planar tool rotation",
    );

    // J^s = [[0, l1 s1], [0, -l1 c1], [0, 0], [0, 0], [0, 0], [1, 1]].
    #[rustfmt::skip]
    let expected_js = SMatrix::<f64, 6, 2>::from_row_slice(&[
        0.0, l1 * s1,
        0.0, -l1 * c1,
        0.0, 0.0,
        0.0, 0.0,
        0.0, 0.0,
        1.0, 1.0,
    ]);
    let js = arm.spatial_jacobian(&theta);
    assert_close(&js, &expected_js, TOLERANCE, "planar J^s");

    // The coordinate Jacobian of (x, y) equals the top two rows of the
    // hybrid (point) Jacobian [[R, 0], [0, R]] J^b.
    #[rustfmt::skip]
    let coordinate = Matrix2::new(
        -l1 * s1 - l2 * s12, -l2 * s12,
        l1 * c1 + l2 * c12, l2 * c12,
    );
    let jb = arm.body_jacobian(&theta);
    let hybrid_linear = pose.rotation * jb.fixed_view::<3, 2>(0, 0);
    let top = hybrid_linear.fixed_view::<2, 2>(0, 0).into_owned();
    assert_close(&top, &coordinate, TOLERANCE, "planar coordinate Jacobian");
    assert!(hybrid_linear.row(2).amax() <= TOLERANCE);

    // Erratum 1: the tip velocity (J^s θ̇)^ [p; 1] = v + ω × p equals the
    // coordinate Jacobian times θ̇.
    let rate = Vector2::new(rates.0, rates.1);
    let spatial_twist = js * rate;
    let v = spatial_twist.fixed_rows::<3>(0).into_owned();
    let w = spatial_twist.fixed_rows::<3>(3).into_owned();
    let tip_velocity = v + w.cross(&pose.translation);
    let expected = coordinate * rate;
    assert_close(
        &tip_velocity,
        &Vector3::new(expected.x, expected.y, 0.0),
        TOLERANCE,
        "planar tip velocity",
    );
}

#[test]
fn planar_rr_zero_configuration() {
    let arm = PlanarRR { l1: 0.7, l2: 0.3 };
    let pose = arm.forward_kinematics(&[0.0, 0.0]);
    assert_close(
        &pose.rotation,
        &Matrix3::identity(),
        TOLERANCE,
        "planar g0 rotation",
    );
    assert_close(
        &pose.translation,
        &Vector3::new(1.0, 0.0, 0.0),
        TOLERANCE,
        "planar g0 translation",
    );
}

proptest! {
    #![proptest_config(proptest_config(0x504c_414e))]

    #[test]
    fn planar_rr_closed_forms(
        l1 in 0.05..2.0f64,
        l2 in 0.05..2.0f64,
        t1 in -PI..PI,
        t2 in -PI..PI,
        r1 in -2.0..2.0f64,
        r2 in -2.0..2.0f64,
    ) {
        planar_checks(l1, l2, t1, t2, (r1, r2));
    }
}

// ---------------------------------------------------------------------------
// Stanford-type RRPRRR arm (lecture notes, example 2, with the errata)

#[test]
fn stanford_zero_configuration_twists_follow_erratum_3() {
    let (l0, l1) = (0.8, 0.45);
    let arm = StanfordArm { l0, l1 };
    let js = arm.spatial_jacobian(&[0.0; 6]);
    #[rustfmt::skip]
    let expected = SMatrix::<f64, 6, 6>::from_column_slice(&[
        0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        0.0, -l0, 0.0, -1.0, 0.0, 0.0,
        0.0, 1.0, 0.0, 0.0, 0.0, 0.0,
        l1, 0.0, 0.0, 0.0, 0.0, 1.0,
        0.0, -l0, l1, -1.0, 0.0, 0.0,
        -l0, 0.0, 0.0, 0.0, 1.0, 0.0,
    ]);
    assert_close(&js, &expected, TOLERANCE, "Stanford ξ_1..ξ_6 at θ = 0");
    let pose = arm.forward_kinematics(&[0.0; 6]);
    assert_close(
        &pose.rotation,
        &Matrix3::identity(),
        TOLERANCE,
        "Stanford g0 rotation",
    );
    assert_close(
        &pose.translation,
        &Vector3::new(0.0, l1, l0),
        TOLERANCE,
        "Stanford g0 translation",
    );
}

fn stanford_checks(l0: f64, l1: f64, theta: [f64; 6]) {
    let arm = StanfordArm { l0, l1 };
    let [t1, t2, t3, t4, t5, _t6] = theta;
    let (s1, c1) = t1.sin_cos();
    let (s2, c2) = t2.sin_cos();
    let (s4, c4) = t4.sin_cos();
    let (s5, c5) = t5.sin_cos();
    let reach = l1 + t3;

    // Current-configuration axes (lecture notes and erratum 4).
    let q1 = Vector3::new(0.0, 0.0, l0);
    let w1 = Vector3::new(0.0, 0.0, 1.0);
    let w2 = Vector3::new(-c1, -s1, 0.0);
    let v3 = Vector3::new(-s1 * c2, c1 * c2, -s2);
    let qw = Vector3::new(-reach * s1 * c2, reach * c1 * c2, l0 - reach * s2);
    let w4 = Vector3::new(-s1 * s2, c1 * s2, c2);
    let w5 = Vector3::new(-c1 * c4 + s1 * c2 * s4, -s1 * c4 - c1 * c2 * s4, s2 * s4);
    let w6 = Vector3::new(
        -c5 * (s1 * c2 * c4 + c1 * s4) + s1 * s2 * s5,
        c5 * (c1 * c2 * c4 - s1 * s4) - c1 * s2 * s5,
        -s2 * c4 * c5 - c2 * s5,
    );

    // J^s = [[0, -ω'_2 × q_1, v'_3, -ω'_4 × q'_w, -ω'_5 × q'_w, -ω'_6 × q'_w],
    //        [ω_1, ω'_2, 0, ω'_4, ω'_5, ω'_6]].
    let expected = [
        twist(Vector3::zeros(), w1),
        twist(-w2.cross(&q1), w2),
        twist(v3, Vector3::zeros()),
        twist(-w4.cross(&qw), w4),
        twist(-w5.cross(&qw), w5),
        twist(-w6.cross(&qw), w6),
    ];
    let js = arm.spatial_jacobian(&theta);
    for (i, expected_column) in expected.iter().enumerate() {
        assert_close(
            &column(&js, i),
            expected_column,
            TOLERANCE,
            &format!("Stanford J^s column {} at θ = {theta:?}", i + 1),
        );
    }

    // The tool frame sits at the wrist centre q'_w, turned by the joint rotations.
    let pose = arm.forward_kinematics(&theta);
    assert_close(&pose.translation, &qw, TOLERANCE, "Stanford wrist centre");
    let rotation = rot_z(t1) * rot_x(-t2) * rot_z(t4) * rot_x(-t5) * rot_y(theta[5]);
    assert_close(
        &pose.rotation,
        &rotation,
        TOLERANCE,
        "Stanford tool rotation",
    );

    // The wrist axes pass through the wrist centre: their spatial twists
    // have zero moment about it: v = -ω × q'_w = q'_w × ω.
    for i in 3..6 {
        let c = column(&js, i);
        let v = c.fixed_rows::<3>(0).into_owned();
        let w = c.fixed_rows::<3>(3).into_owned();
        assert!((v - skew(&qw) * w).amax() <= TOLERANCE);
    }
}

proptest! {
    #![proptest_config(proptest_config(0x5354_414e))]

    #[test]
    fn stanford_current_axes_are_the_jacobian_columns(
        l0 in 0.1..2.0f64,
        l1 in 0.1..2.0f64,
        t1 in -PI..PI,
        t2 in -PI..PI,
        t3 in -0.5..0.5f64,
        t4 in -PI..PI,
        t5 in -PI..PI,
        t6 in -PI..PI,
    ) {
        stanford_checks(l0, l1, [t1, t2, t3, t4, t5, t6]);
    }
}
