//! Velocity kinematics, statics, singularities and inverse kinematics on the
//! catalog's arms, against references written independently of the code
//! under test: the closed forms of the planar RR and Stanford arm examples, a published
//! closed form of the UR Jacobian's determinant, nalgebra's LU determinants
//! and Cholesky solves, finite differences of the forward kinematics, and
//! the `k` crate's Jacobian read from the catalog's URDF files.

use screwgen::nalgebra::{Matrix2, Matrix6, SMatrix, SVector, Vector2, Vector3};
use screwgen::{
    damped_inverse_velocity, inverse_velocity, joint_torques, redundant_inverse_velocity, so3_log,
    solve_ik, spatial_twist_from_poses, wrench_from_joint_torques, Chain, Damping, IkMethod,
    IkOptions, JacobianError, JacobianSvd, Se3, Twist, Wrench,
};
use screwgen_robots::{LbrIiwa14R820, Panda, PlanarRR, StanfordArm, Ur5};

use screwgen_testkit::Rng;

const ARM: PlanarRR = PlanarRR { l1: 1.0, l2: 0.5 };

/// The planar RR example's coordinate Jacobian, in closed form.
fn coordinate_jacobian(t1: f64, t2: f64) -> Matrix2<f64> {
    let (l1, l2) = (ARM.l1, ARM.l2);
    let (s1, c1, s12, c12) = (t1.sin(), t1.cos(), (t1 + t2).sin(), (t1 + t2).cos());
    Matrix2::new(-l1 * s1 - l2 * s12, -l2 * s12, l1 * c1 + l2 * c12, l2 * c12)
}

#[test]
fn planar_point_jacobian_is_the_examples_coordinate_jacobian() {
    let mut rng = Rng::new(1);
    for _ in 0..100 {
        let (t1, t2) = (rng.uniform(-4.0, 4.0), rng.uniform(-4.0, 4.0));
        let point = ARM.point_jacobian(&[t1, t2], &Vector3::zeros());
        let top: Matrix2<f64> = point.fixed_rows::<2>(0).into_owned();
        assert!((top - coordinate_jacobian(t1, t2)).amax() < 1e-15);
        assert_eq!(point.row(2).amax(), 0.0);
        // The hybrid Jacobian's angular rows: both joints turn the tool about z.
        let hybrid = ARM.hybrid_jacobian(&[t1, t2], &Vector3::zeros());
        assert_eq!(
            hybrid.fixed_rows::<3>(3),
            SMatrix::<f64, 3, 2>::new(0.0, 0.0, 0.0, 0.0, 1.0, 1.0)
        );
    }
}

#[test]
fn planar_arm_is_singular_exactly_at_theta2_zero_and_pi() {
    // Scan θ2 over [-2π, 2π] (and the exact values 0, ±π, ±2π): the tip's
    // Jacobian has rank 2 everywhere but there, with manipulability
    // l1 l2 |sin θ2| (the closed form of |det| of the example's Jacobian).
    let pi = std::f64::consts::PI;
    let mut rng = Rng::new(2);
    let specials = [0.0, pi, -pi, 2.0 * pi, -2.0 * pi];
    let scan = (0..=4000).map(|k| -2.0 * pi + 4.0 * pi * f64::from(k) / 4000.0);
    for t2 in scan.chain(specials) {
        let t1 = rng.uniform(-pi, pi);
        let jacobian = ARM.point_jacobian(&[t1, t2], &Vector3::zeros());
        let svd = JacobianSvd::new(&jacobian).unwrap();
        let closed_form = ARM.l1 * ARM.l2 * t2.sin().abs();
        assert!(
            (svd.manipulability() - closed_form).abs() < 1e-15,
            "θ2 = {t2}"
        );
        let singular = specials.contains(&t2);
        let expected_rank = if singular { 1 } else { 2 };
        assert_eq!(
            svd.rank(svd.default_tolerance()),
            expected_rank,
            "θ2 = {t2}"
        );
        if singular {
            // Lost: the radial direction (c1, s1, 0) and z (the plane's normal).
            let radial = Vector3::new(t1.cos(), t1.sin(), 0.0);
            let lost: Vec<_> = svd.lost_directions(svd.default_tolerance()).collect();
            assert_eq!(lost.len(), 2);
            let in_plane = lost
                .iter()
                .map(|u| u.dot(&radial).abs())
                .fold(0.0, f64::max);
            assert!((in_plane - 1.0).abs() < 1e-12);
        }
    }
    // Just off the singularity it is regular, with the closed-form manipulability.
    for t2 in [1e-6, pi - 1e-6, -1e-6] {
        let svd = JacobianSvd::new(&ARM.point_jacobian(&[0.4, t2], &Vector3::zeros())).unwrap();
        assert_eq!(svd.rank(svd.default_tolerance()), 2);
        assert!((svd.manipulability() / (0.5 * t2.sin().abs()) - 1.0).abs() < 1e-9);
    }
}

#[test]
fn planar_tip_velocity_matches_the_examples_corrected_formula() {
    // Erratum 1: ṗ = J θ̇ with the coordinate Jacobian, from (J^s θ̇)^ p.
    let mut rng = Rng::new(3);
    for _ in 0..50 {
        let theta = [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)];
        let rate = SVector::<f64, 2>::new(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
        let all = ARM.kinematics(&theta);
        let velocity =
            screwgen::point_velocity(&(all.spatial_jacobian * rate), &all.pose.translation);
        let expected = coordinate_jacobian(theta[0], theta[1]) * rate;
        assert!((velocity.fixed_rows::<2>(0) - expected).norm() < 1e-15);
    }
}

#[test]
fn planar_statics_with_the_2x2_coordinate_jacobian() {
    // τ = Jᵀ f: τ1 is the moment of the tip force f about the shoulder, τ2
    // about the elbow. f = J^{-T} τ from the closed-form 2 x 2 inverse
    // (the errata's J^{-T}), det J = l1 l2 sin θ2.
    let (l1, l2) = (ARM.l1, ARM.l2);
    let mut rng = Rng::new(14);
    for _ in 0..100 {
        let (t1, t2) = (rng.uniform(-3.0, 3.0), rng.uniform(0.2, 2.9));
        let point = ARM.point_jacobian(&[t1, t2], &Vector3::zeros());
        let jacobian: Matrix2<f64> = point.fixed_rows::<2>(0).into_owned();
        let force = Vector2::new(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
        let tau = joint_torques(&jacobian, &force);
        let (c1, s1) = (t1.cos(), t1.sin());
        let (x, y) = (
            l1 * c1 + l2 * (t1 + t2).cos(),
            l1 * s1 + l2 * (t1 + t2).sin(),
        );
        let moment = |rx: f64, ry: f64| rx * force.y - ry * force.x;
        assert!((tau[0] - moment(x, y)).abs() < 1e-13);
        assert!((tau[1] - moment(x - l1 * c1, y - l1 * s1)).abs() < 1e-13);

        let torques = Vector2::new(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
        let closed = coordinate_jacobian(t1, t2);
        let (a, b, c, d) = (
            closed[(0, 0)],
            closed[(0, 1)],
            closed[(1, 0)],
            closed[(1, 1)],
        );
        // Jᵀ = [[a, c], [b, d]], so J^{-T} = [[d, -c], [-b, a]] / det.
        let det = l1 * l2 * t2.sin();
        let expected = Vector2::new(
            d * torques[0] - c * torques[1],
            a * torques[1] - b * torques[0],
        ) / det;
        let found = wrench_from_joint_torques(&jacobian, &torques).unwrap();
        assert!((found - expected).norm() < 1e-12 * (1.0 + expected.norm()));
    }
    // Stretched out, the structure alone holds a force along the arm.
    let straight = ARM.point_jacobian(&[0.4, 0.0], &Vector3::zeros());
    let straight: Matrix2<f64> = straight.fixed_rows::<2>(0).into_owned();
    let error = wrench_from_joint_torques(&straight, &Vector2::new(1.0, 0.0)).unwrap_err();
    assert!(matches!(error, JacobianError::Singular { .. }), "{error}");
}

const STANFORD: StanfordArm = StanfordArm { l0: 1.0, l1: 0.5 };

/// det J^s of the Stanford arm example, derived for its chain:
/// (l1 + θ3)² cos θ2 cos θ5.
fn stanford_determinant(theta: &[f64; 6]) -> f64 {
    (STANFORD.l1 + theta[2]).powi(2) * theta[1].cos() * theta[4].cos()
}

#[test]
fn stanford_determinant_is_the_closed_form() {
    let mut rng = Rng::new(15);
    for _ in 0..200 {
        let theta: [f64; 6] = core::array::from_fn(|i| {
            if i == 2 {
                rng.uniform(-1.0, 1.0)
            } else {
                rng.uniform(-3.2, 3.2)
            }
        });
        let determinant = STANFORD.spatial_jacobian(&theta).determinant();
        let expected = stanford_determinant(&theta);
        assert!(
            (determinant - expected).abs() < 1e-12,
            "{determinant} vs {expected}"
        );
        // |det Ad| = 1: J^b has the same determinant.
        assert!((STANFORD.body_jacobian(&theta).determinant() - expected).abs() < 1e-12);
    }
}

/// The unit twist [a; p × a]: against it, a twist's power is a · ṗ, the
/// velocity of the point p along a.
fn point_velocity_direction(a: &Vector3<f64>, p: &Vector3<f64>) -> Twist<f64> {
    let b = p.cross(a);
    Twist::new(a.x, a.y, a.z, b.x, b.y, b.z).normalize()
}

#[test]
fn stanford_singularities_lose_the_closed_form_directions() {
    use std::f64::consts::FRAC_PI_2;
    let base = [0.3, -0.6, 0.2, 0.7, -0.4, 0.9];
    let regular = JacobianSvd::new(&STANFORD.spatial_jacobian(&base)).unwrap();
    assert_eq!(regular.rank(regular.default_tolerance()), 6);

    // Wrist (θ5 = ±π/2): axes 4 and 6 line up through the wrist centre, so
    // J^s e4 = ±J^s e6 and one of the self-motions e4 ∓ e6 moves nothing.
    for t5 in [FRAC_PI_2, -FRAC_PI_2] {
        let mut theta = base;
        theta[4] = t5;
        let jacobian = STANFORD.spatial_jacobian(&theta);
        let svd = JacobianSvd::new(&jacobian).unwrap();
        assert_eq!(svd.rank(svd.default_tolerance()), 5, "θ5 = {t5}");
        let lost: Vec<Twist<f64>> = svd.lost_directions(svd.default_tolerance()).collect();
        assert_eq!(lost.len(), 1);
        assert!((jacobian.transpose() * lost[0]).amax() < 1e-12);
        let (c4, c6) = (jacobian.column(3), jacobian.column(5));
        let sign = if (c4 + c6).norm() < 1e-12 { 1.0 } else { -1.0 };
        assert!((c4 + sign * c6).norm() < 1e-12, "θ5 = {t5}");
        let mut self_motion = SVector::<f64, 6>::zeros();
        self_motion[3] = 1.0;
        self_motion[5] = sign;
        assert!((jacobian * self_motion).norm() < 1e-12);
    }

    // Shoulder (θ2 = ±π/2): the boom is along the waist axis, the wrist
    // centre p on it. p cannot move along the shoulder axis a: the lost
    // direction is [a; p × a].
    for t2 in [FRAC_PI_2, -FRAC_PI_2] {
        let mut theta = base;
        theta[1] = t2;
        let all = STANFORD.kinematics(&theta);
        let p = all.pose.translation;
        assert!(
            p.x.hypot(p.y) < 1e-12,
            "the wrist centre is on the waist axis"
        );
        let svd = JacobianSvd::new(&all.spatial_jacobian).unwrap();
        assert_eq!(svd.rank(svd.default_tolerance()), 5, "θ2 = {t2}");
        let lost: Vec<Twist<f64>> = svd.lost_directions(svd.default_tolerance()).collect();
        assert_eq!(lost.len(), 1);
        let a: Vector3<f64> = all.spatial_jacobian.fixed_view::<3, 1>(3, 1).into_owned();
        let expected = point_velocity_direction(&a, &p);
        assert!(
            (lost[0].dot(&expected).abs() - 1.0).abs() < 1e-12,
            "θ2 = {t2}"
        );
    }

    // Boom retracted to the shoulder (θ3 = −l1): every revolute axis passes
    // through the wrist centre p (the shoulder), so p can move only along
    // the boom v: rank 4 (the double root of (l1 + θ3)²), and the lost
    // directions are [a; p × a] for the a orthogonal to v.
    let mut theta = base;
    theta[2] = -STANFORD.l1;
    let all = STANFORD.kinematics(&theta);
    let p = all.pose.translation;
    assert!((p - Vector3::new(0.0, 0.0, STANFORD.l0)).norm() < 1e-12);
    let svd = JacobianSvd::new(&all.spatial_jacobian).unwrap();
    assert_eq!(svd.rank(svd.default_tolerance()), 4);
    let v: Vector3<f64> = all.spatial_jacobian.fixed_view::<3, 1>(0, 2).into_owned();
    let lost: Vec<Twist<f64>> = svd.lost_directions(svd.default_tolerance()).collect();
    assert_eq!(lost.len(), 2);
    for u in lost {
        let a: Vector3<f64> = u.fixed_rows::<3>(0).into_owned();
        assert!(a.dot(&v).abs() < 1e-12);
        assert!((u - point_velocity_direction(&a, &p)).norm() < 1e-12);
    }
}

/// Hawkins, "Analytic Inverse Kinematics for the Universal Robots UR-5/UR-10
/// Arms" (2013), and UR's own DH table: det J = s3 s5 a2 a3 (c2 a2 + c23 a3 + s234 d5)
/// up to sign.
fn ur5_determinant_closed_form(theta: &[f64; 6]) -> f64 {
    let (a2, a3, d5) = (-0.425, -0.39225, 0.09465);
    let (t2, t3, t4, t5) = (theta[1], theta[2], theta[3], theta[4]);
    t3.sin()
        * t5.sin()
        * a2
        * a3
        * (t2.cos() * a2 + (t2 + t3).cos() * a3 + (t2 + t3 + t4).sin() * d5)
}

#[test]
fn ur5_manipulability_is_the_closed_form_determinant() {
    let mut rng = Rng::new(4);
    let limits = Ur5.joint_limits();
    for _ in 0..200 {
        let theta = rng.within(&limits);
        let all = Ur5.kinematics(&theta);
        let spatial = JacobianSvd::new(&all.spatial_jacobian).unwrap();
        let body = JacobianSvd::new(&all.body_jacobian).unwrap();
        let determinant = all.spatial_jacobian.determinant();
        assert!((spatial.manipulability() - determinant.abs()).abs() < 1e-13);
        // |det Ad| = 1: J^s and J^b are equally singular.
        assert!((body.manipulability() - determinant.abs()).abs() < 1e-13);
        let closed_form = ur5_determinant_closed_form(&theta);
        assert!(
            (determinant.abs() - closed_form.abs()).abs() < 1e-13,
            "{determinant} vs {closed_form}"
        );
        assert!(spatial.condition_number() >= 1.0);
    }
}

#[test]
fn ur5_elbow_wrist_and_shoulder_singularities() {
    let base = [0.3, -1.0, 1.2, -0.8, 1.1, 0.4];
    let regular = JacobianSvd::new(&Ur5.spatial_jacobian(&base)).unwrap();
    assert_eq!(regular.rank(1e-9), 6);
    // Elbow (θ3 = 0 or π), wrist (θ5 = 0 or π).
    for (joint, value) in [
        (2, 0.0),
        (2, std::f64::consts::PI),
        (4, 0.0),
        (4, std::f64::consts::PI),
    ] {
        let mut theta = base;
        theta[joint] = value;
        let svd = JacobianSvd::new(&Ur5.spatial_jacobian(&theta)).unwrap();
        assert_eq!(svd.rank(1e-9), 5, "joint {} at {value}", joint + 1);
        let lost = svd.lost_directions(1e-9).next().unwrap();
        // The lost twist is orthogonal to every column of J.
        assert!((Ur5.spatial_jacobian(&theta).transpose() * lost).amax() < 1e-9);
    }
    // Shoulder: c2 a2 + c23 a3 + s234 d5 = 0, solved for θ4 (the wrist point
    // on the axis of joint 1).
    // With θ3 = 1.2: a2 c2 + a3 c23 = 0 for tan θ2 = (a2 + a3 c3) / (a3 s3), and
    // s234 = 0 for θ4 = -θ2 - θ3.
    let (a2, a3) = (-0.425f64, -0.39225f64);
    let t3 = 1.2f64;
    let t2 = ((a2 + a3 * t3.cos()) / (a3 * t3.sin())).atan();
    assert!((a2 * t2.cos() + a3 * (t2 + t3).cos()).abs() < 1e-15);
    let theta = [0.3, t2, t3, -t2 - t3, 1.1, 0.4];
    let svd = JacobianSvd::new(&Ur5.spatial_jacobian(&theta)).unwrap();
    assert_eq!(svd.rank(1e-9), 5);
}

#[test]
fn redundant_manipulability_is_the_square_root_of_det_j_jt() {
    let mut rng = Rng::new(5);
    for _ in 0..100 {
        let theta = rng.within(&Panda.joint_limits());
        let jacobian = Panda.body_jacobian(&theta);
        let svd = JacobianSvd::new(&jacobian).unwrap();
        let expected = (jacobian * jacobian.transpose()).determinant().sqrt();
        assert!((svd.manipulability() - expected).abs() < 1e-12);
        let theta = rng.within(&LbrIiwa14R820.joint_limits());
        let jacobian = LbrIiwa14R820.spatial_jacobian(&theta);
        let expected = (jacobian * jacobian.transpose()).determinant().sqrt();
        assert!((JacobianSvd::new(&jacobian).unwrap().manipulability() - expected).abs() < 1e-12);
    }
}

/// `k::jacobian` from the URDF file, a 6 x N matrix in our types.
fn k_jacobian<const N: usize>(urdf: &str, tip: &str, theta: &[f64; N]) -> SMatrix<f64, 6, N> {
    let path = format!("{}/urdf/{urdf}", env!("CARGO_MANIFEST_DIR"));
    let robot = k::Chain::<f64>::from_urdf_file(&path).expect("k reads the URDF");
    let serial = k::SerialChain::from_end(robot.find_link(tip).expect("the tip link"));
    serial
        .set_joint_positions(theta)
        .expect("within the limits");
    let jacobian = k::jacobian(&serial);
    SMatrix::from_fn(|r, c| jacobian[(r, c)])
}

#[test]
fn hybrid_jacobian_is_what_k_returns() {
    let mut rng = Rng::new(6);
    for _ in 0..20 {
        let theta = rng.within(&Ur5.joint_limits());
        let theirs = k_jacobian("ur5.urdf", "tool0", &theta);
        assert!((Ur5.hybrid_jacobian(&theta, &Vector3::zeros()) - theirs).amax() < 1e-12);
        // And J^s is not: its linear rows differ by p_e × ω.
        let spatial = Ur5.spatial_jacobian(&theta);
        let p = Ur5.forward_kinematics(&theta).translation;
        for i in 0..6 {
            let omega: Vector3<f64> = theirs.fixed_view::<3, 1>(3, i).into_owned();
            let expected: Vector3<f64> = theirs.fixed_view::<3, 1>(0, i) + p.cross(&omega);
            assert!((spatial.fixed_view::<3, 1>(0, i) - expected).amax() < 1e-12);
        }
        let theta = rng.within(&Panda.joint_limits());
        let theirs = k_jacobian("panda.urdf", "panda_link8", &theta);
        assert!((Panda.hybrid_jacobian(&theta, &Vector3::zeros()) - theirs).amax() < 1e-12);
    }
}

#[test]
fn ur5_exact_inverse_velocity_moves_the_tool_with_the_twist() {
    // θ̇ = J^s⁻¹ ξ, then the finite-difference twist of the motion is ξ.
    let mut rng = Rng::new(7);
    for _ in 0..50 {
        let theta = rng.within(&Ur5.joint_limits());
        let wanted = Twist::from_fn(|_, _| rng.uniform(-0.5, 0.5));
        let rate = inverse_velocity(&Ur5.spatial_jacobian(&theta), &wanted)
            .expect("random configurations within the limits are regular");
        let h = 1e-6;
        let at = |t: f64| Ur5.forward_kinematics(&core::array::from_fn(|i| theta[i] + rate[i] * t));
        let measured = spatial_twist_from_poses(&at(-h), &at(h), 2.0 * h);
        assert!((measured - wanted).norm() < 1e-6 * (1.0 + rate.norm()));
    }
    // At the elbow singularity it says why.
    let error = inverse_velocity(
        &Ur5.spatial_jacobian(&[0.3, -1.0, 0.0, -0.8, 1.1, 0.4]),
        &Twist::x(),
    )
    .unwrap_err();
    assert!(matches!(error, JacobianError::Singular { .. }), "{error}");
}

#[test]
fn damped_least_squares_through_the_ur5_wrist_singularity() {
    // Against the regularized normal equations (nalgebra's Cholesky).
    let damping = Damping::default();
    for k in 0..=100 {
        let t5 = -0.05 + 0.1 * f64::from(k) / 100.0;
        let theta = [0.3, -1.0, 1.2, -0.8, t5, 0.4];
        let jacobian = Ur5.body_jacobian(&theta);
        let wanted = Twist::new(0.05, -0.02, 0.03, 0.2, 0.1, -0.1);
        let solution = damped_inverse_velocity(&jacobian, &wanted, &damping).unwrap();
        let lambda = solution.damping;
        assert_eq!(lambda, damping.lambda(solution.smallest_singular_value));
        let normal = jacobian.transpose() * jacobian + Matrix6::identity() * lambda * lambda;
        let expected = normal
            .cholesky()
            .unwrap()
            .solve(&(jacobian.transpose() * wanted));
        assert!((solution.joint_velocity - expected).norm() < 1e-9 * (1.0 + expected.norm()));
        assert!(
            solution.joint_velocity.norm() <= wanted.norm() / (2.0 * damping.max_damping) + 1e-9
                || lambda == 0.0
        );
    }
}

#[test]
fn panda_null_space_motion_keeps_the_tool_still() {
    let mut rng = Rng::new(8);
    let damping = Damping::default();
    for _ in 0..50 {
        let theta = rng.within(&Panda.joint_limits());
        let jacobian = Panda.spatial_jacobian(&theta);
        let wanted = Twist::from_fn(|_, _| rng.uniform(-0.3, 0.3));
        // Pull towards the middle of the joint ranges.
        let limits = Panda.joint_limits();
        let middle = SVector::<f64, 7>::from_fn(|i, _| {
            let [low, high] = limits[i].unwrap();
            0.5 * (low + high) - theta[i]
        });
        let with = redundant_inverse_velocity(&jacobian, &wanted, &damping, &middle).unwrap();
        let without = damped_inverse_velocity(&jacobian, &wanted, &damping).unwrap();
        let self_motion = with.joint_velocity - without.joint_velocity;
        assert!((jacobian * self_motion).norm() < 1e-10 * (1.0 + middle.norm()));
        if with.damping == 0.0 {
            assert!((jacobian * with.joint_velocity - wanted).norm() < 1e-10);
        }
        // It moves towards the middle: a positive component along it.
        assert!(self_motion.dot(&middle) >= -1e-12);
    }
}

#[test]
fn statics_on_the_ur5() {
    let mut rng = Rng::new(9);
    for _ in 0..50 {
        let theta = rng.within(&Ur5.joint_limits());
        let all = Ur5.kinematics(&theta);
        // A weight of 20 N hanging from the flange, in base axes about the flange.
        let force = Vector3::new(0.0, 0.0, -20.0);
        let hybrid = Ur5.hybrid_jacobian(&theta, &Vector3::zeros());
        let at_flange = Wrench::new(force.x, force.y, force.z, 0.0, 0.0, 0.0);
        let tau = joint_torques(&hybrid, &at_flange);
        // The same load as a spatial wrench (moment about the base origin)
        // and as a body wrench (tool axes) gives the same torques.
        let p = all.pose.translation;
        let moment = p.cross(&force);
        let spatial = Wrench::new(force.x, force.y, force.z, moment.x, moment.y, moment.z);
        assert!((joint_torques(&all.spatial_jacobian, &spatial) - tau).norm() < 1e-12);
        let f_body = all.pose.rotation.transpose() * force;
        let body = Wrench::new(f_body.x, f_body.y, f_body.z, 0.0, 0.0, 0.0);
        assert!((joint_torques(&all.body_jacobian, &body) - tau).norm() < 1e-12);
        // Joint 1 turns about the vertical: a vertical force has no moment about it.
        assert!(tau[0].abs() < 1e-12);
        // And back: F = J^{-T} τ.
        let back = wrench_from_joint_torques(&all.spatial_jacobian, &tau)
            .expect("random configurations within the limits are regular");
        assert!((back - spatial).norm() < 1e-8 * (1.0 + back.norm()));
    }
}

fn pose_error(reached: &Se3<f64>, target: &Se3<f64>) -> (f64, f64) {
    let position = (reached.translation - target.translation).norm();
    (
        position,
        so3_log(&(reached.rotation.transpose() * target.rotation)).norm(),
    )
}

fn round_trips<const N: usize, C: Chain<N, Scalar = f64>>(arm: &C, seed: u64, count: usize) {
    let mut rng = Rng::new(seed);
    let limits = arm.joint_limits();
    for _ in 0..count {
        let truth = rng.within(&limits);
        let start = rng.within(&limits);
        let target = arm.forward_kinematics(&truth);
        let solution = solve_ik(arm, &target, &start, &IkOptions::default()).unwrap();
        assert!(solution.status.is_converged(), "{}", solution.status);
        let (position, orientation) = pose_error(&arm.forward_kinematics(&solution.theta), &target);
        assert!(position <= 1e-6 && orientation <= 1e-6);
        for (value, limit) in solution.theta.iter().zip(&limits) {
            let [low, high] = limit.unwrap();
            assert!(low <= *value && *value <= high);
        }
    }
}

#[test]
fn ik_round_trips_on_ur5_and_panda() {
    round_trips(&Ur5, 10, 100);
    round_trips(&Panda, 11, 100);
    round_trips(&LbrIiwa14R820, 12, 50);
}

#[test]
fn newton_raphson_converges_from_nearby_initial_guesses() {
    let mut rng = Rng::new(13);
    for method in [IkMethod::NewtonRaphsonBody, IkMethod::NewtonRaphsonSpace] {
        for _ in 0..50 {
            // Regular configurations (away from the elbow and wrist
            // singularities, where pure Newton has no safeguard) at least
            // 0.1 inside the limits, so that the initial guess is within them.
            let inside = Ur5
                .joint_limits()
                .map(|limit| limit.map(|[low, high]| [low + 0.1, high - 0.1]));
            let mut truth = rng.within(&inside);
            while truth[2].sin().abs() < 0.3 || truth[4].sin().abs() < 0.3 {
                truth = rng.within(&inside);
            }
            let start: [f64; 6] = core::array::from_fn(|i| truth[i] + rng.uniform(-0.1, 0.1));
            let target = Ur5.forward_kinematics(&truth);
            let options = IkOptions {
                method,
                max_restarts: 0,
                ..IkOptions::default()
            };
            let solution = solve_ik(&Ur5, &target, &start, &options).unwrap();
            assert!(
                solution.status.is_converged(),
                "{method:?}: {}",
                solution.status
            );
            // Quadratic convergence: a handful of iterations.
            assert!(
                solution.iterations <= 8,
                "{method:?}: {}",
                solution.iterations
            );
        }
    }
}
