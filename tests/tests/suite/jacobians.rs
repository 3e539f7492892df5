//! Both manipulator Jacobians of every catalog robot, checked against
//! oracles that do not use screwgen's math:
//!
//! - J^s column i = (∂g_e/∂θ_i g_e^{-1})^∨ and J^b column i =
//!   (g_e^{-1} ∂g_e/∂θ_i)^∨, with ∂g_e/∂θ_i by central finite differences of
//!   the generated forward kinematics and hat/vee/Ad written locally
//!   (`common`);
//! - J^s = Ad_{g_e} J^b, with Ad_g = [[R, p^ R], [0, R]];
//! - the generated code equals the run-time evaluator built from the same
//!   description (`to_poe_chain()`): pose, J^s, J^b and `kinematics()`.

use std::f64::consts::PI;

use crate::dh::{cobra_s600_table, iiwa14_table, panda_table, ur10_table, ur5_table};
use nalgebra::{Matrix4, SMatrix};
use screwgen::Chain;
use screwgen_robots::{CobraS600, LbrIiwa14R820, Panda, PlanarRR, StanfordArm, Ur10, Ur5};
use screwgen_testkit::se3::{adjoint, rigid_inverse, vee};
use screwgen_testkit::{assert_close, Rng};

const CONFIGURATIONS: usize = 100;
/// Central-difference step: truncation ~ h², round-off ~ ε / h.
const STEP: f64 = 1e-5;
const FINITE_DIFFERENCE_TOLERANCE: f64 = 1e-8;
const TOLERANCE: f64 = 1e-12;

fn pose_matrix<const N: usize>(
    chain: &impl Chain<N, Scalar = f64>,
    theta: &[f64; N],
) -> Matrix4<f64> {
    chain.forward_kinematics(theta).to_homogeneous()
}

/// (J^s, J^b) from central differences of the forward kinematics.
fn finite_difference_jacobians<const N: usize>(
    chain: &impl Chain<N, Scalar = f64>,
    theta: &[f64; N],
) -> (SMatrix<f64, 6, N>, SMatrix<f64, 6, N>) {
    let g = pose_matrix(chain, theta);
    let g_inv = rigid_inverse(&g);
    let mut spatial = SMatrix::<f64, 6, N>::zeros();
    let mut body = SMatrix::<f64, 6, N>::zeros();
    for i in 0..N {
        let mut plus = *theta;
        let mut minus = *theta;
        plus[i] += STEP;
        minus[i] -= STEP;
        let derivative = (pose_matrix(chain, &plus) - pose_matrix(chain, &minus)) / (2.0 * STEP);
        spatial.set_column(i, &vee(&(derivative * g_inv)));
        body.set_column(i, &vee(&(g_inv * derivative)));
    }
    (spatial, body)
}

/// Every check of this file for one robot at seeded random configurations
/// in `ranges` (plus θ = 0).
fn check_robot<const N: usize>(
    name: &str,
    generated: &impl Chain<N, Scalar = f64>,
    evaluator: &impl Chain<N, Scalar = f64>,
    ranges: &[(f64, f64); N],
    seed: u64,
) {
    let mut rng = Rng::new(seed);
    let mut configurations = vec![[0.0; N]];
    configurations.extend((0..CONFIGURATIONS).map(|_| rng.config(ranges)));
    for theta in &configurations {
        let at = format!("{name} at θ = {theta:?}");
        let pose = generated.forward_kinematics(theta);
        let js = generated.spatial_jacobian(theta);
        let jb = generated.body_jacobian(theta);

        let (js_fd, jb_fd) = finite_difference_jacobians(generated, theta);
        assert_close(
            &js,
            &js_fd,
            FINITE_DIFFERENCE_TOLERANCE,
            &format!("{at}: J^s vs (∂g g^-1)^∨"),
        );
        assert_close(
            &jb,
            &jb_fd,
            FINITE_DIFFERENCE_TOLERANCE,
            &format!("{at}: J^b vs (g^-1 ∂g)^∨"),
        );

        let g = pose.to_homogeneous();
        assert_close(
            &js,
            &(adjoint(&g) * jb),
            TOLERANCE,
            &format!("{at}: J^s vs Ad(g_e) J^b"),
        );

        assert_close(
            &g,
            &evaluator.forward_kinematics(theta).to_homogeneous(),
            TOLERANCE,
            &format!("{at}: g_e, generated vs evaluator"),
        );
        assert_close(
            &js,
            &evaluator.spatial_jacobian(theta),
            TOLERANCE,
            &format!("{at}: J^s, generated vs evaluator"),
        );
        assert_close(
            &jb,
            &evaluator.body_jacobian(theta),
            TOLERANCE,
            &format!("{at}: J^b, generated vs evaluator"),
        );

        let generated_all = generated.kinematics(theta);
        let evaluator_all = evaluator.kinematics(theta);
        assert_close(
            &generated_all.pose.to_homogeneous(),
            &evaluator_all.pose.to_homogeneous(),
            TOLERANCE,
            &format!("{at}: kinematics().pose"),
        );
        assert_close(
            &generated_all.spatial_jacobian,
            &evaluator_all.spatial_jacobian,
            TOLERANCE,
            &format!("{at}: kinematics().spatial_jacobian"),
        );
        assert_close(
            &generated_all.body_jacobian,
            &evaluator_all.body_jacobian,
            TOLERANCE,
            &format!("{at}: kinematics().body_jacobian"),
        );
        assert_close(
            &generated_all.pose.to_homogeneous(),
            &g,
            TOLERANCE,
            &format!("{at}: kinematics().pose vs forward_kinematics"),
        );
        assert_close(
            &generated_all.spatial_jacobian,
            &js,
            TOLERANCE,
            &format!("{at}: kinematics().spatial_jacobian vs spatial_jacobian"),
        );
        assert_close(
            &generated_all.body_jacobian,
            &jb,
            TOLERANCE,
            &format!("{at}: kinematics().body_jacobian vs body_jacobian"),
        );
    }
}

/// `check_robot` for a catalog value against its own run-time evaluator.
macro_rules! check {
    ($robot:expr, $ranges:expr, $seed:expr) => {{
        let robot = $robot;
        let evaluator = robot
            .to_poe_chain()
            .expect("a catalog robot is a valid run-time chain");
        check_robot(stringify!($robot), &robot, &evaluator, &$ranges, $seed);
    }};
}

#[test]
fn planar_rr() {
    for (l1, l2) in [(1.0, 1.0), (0.7, 0.3), (2.5, 0.05)] {
        check!(PlanarRR { l1, l2 }, [(-PI, PI); 2], 0x0101);
    }
}

#[test]
fn stanford_arm() {
    let ranges = [
        (-PI, PI),
        (-PI, PI),
        (-0.5, 0.5),
        (-PI, PI),
        (-PI, PI),
        (-PI, PI),
    ];
    for (l0, l1) in [(1.0, 1.0), (0.8, 0.45), (0.3, 1.7)] {
        check!(StanfordArm { l0, l1 }, ranges, 0x0202);
    }
}

#[test]
fn ur5() {
    check!(Ur5, ur5_table().ranges(), 0x0303);
}

#[test]
fn ur10() {
    check!(Ur10, ur10_table().ranges(), 0x0404);
}

#[test]
fn panda() {
    check!(Panda, panda_table().ranges(), 0x0505);
}

#[test]
fn lbr_iiwa_14_r820() {
    check!(LbrIiwa14R820, iiwa14_table().ranges(), 0x0606);
}

#[test]
fn cobra_s600() {
    check!(CobraS600, cobra_s600_table().ranges(), 0x0707);
}
