//! `analytic_ik` of general 6R chains (the 2D search, IK-Geo's
//! `gen_six_dof` class), checked against the chains' generated forward
//! kinematics and the run-time evaluator (`PoeChain`), neither of which
//! the search calls.

use screwgen::{AnalyticIk, Chain};
use screwgen_robots::{LargeRandomSixR, RandomSixR, SkewedUr5};

use screwgen_testkit::Rng;

use super::analytic_ik_search::{contains_within, exact_entries_reach, sigma_min};

/// The bound on the least singular value of the body Jacobian (rad and m)
/// below which a configuration counts as singular: there two solutions
/// merge, and the search may return one for both (the class's docs).
const SINGULAR: f64 = 1e-3;

/// Exact and least-squares solutions found, and the sources missed at
/// singular configurations (σ_min of the body Jacobian below [`SINGULAR`]).
#[derive(Debug, Default)]
struct Tally {
    exact: usize,
    least_squares: usize,
    singular_missed: usize,
}

/// `runs` configurations in (−3.1, 3.1): every exact solution reaches the
/// target to 1e-10 through the generated forward kinematics and the
/// run-time evaluator, and the source is among the solutions unless the
/// configuration is singular (σ_min below [`SINGULAR`], tallied).
fn check<C: AnalyticIk<6, Scalar = f64>>(
    arm: &C,
    evaluator: &screwgen::PoeChain<f64, 6>,
    seed: u64,
    runs: usize,
) -> Tally {
    let mut rng = Rng::new(seed);
    let mut tally = Tally::default();
    for _ in 0..runs {
        let theta: [f64; 6] = core::array::from_fn(|_| rng.uniform(-3.1, 3.1));
        let target = arm.forward_kinematics(&theta);
        let solutions = arm.analytic_ik(&target, &[]);
        let (exact, least_squares) =
            exact_entries_reach(arm, evaluator, &theta, &target, &solutions);
        tally.exact += exact;
        tally.least_squares += least_squares;
        if !contains_within(&solutions, &theta, 1e-7) {
            let sigma = sigma_min(evaluator, &theta, None);
            assert!(
                sigma < SINGULAR,
                "source {theta:?} missed at σ_min {sigma:e}: {:?}",
                solutions.entries()
            );
            tally.singular_missed += 1;
        }
    }
    tally
}

#[test]
fn a_random_6r_arm_is_searched_in_2d_and_reaches_the_target() {
    let tally = check(&RandomSixR, &RandomSixR.to_poe_chain().unwrap(), 2501, 300);
    println!("random 6R: {tally:?}");
    assert!(tally.exact >= 600, "{tally:?}");
}

#[test]
fn a_skewed_ur5_is_searched_in_2d_and_reaches_the_target() {
    let tally = check(&SkewedUr5, &SkewedUr5.to_poe_chain().unwrap(), 2502, 300);
    println!("skewed UR5: {tally:?}");
    assert!(tally.exact >= 600, "{tally:?}");
}

#[test]
fn a_large_random_6r_arm_is_searched_in_2d_and_reaches_the_target() {
    let arm = LargeRandomSixR;
    let tally = check(&arm, &arm.to_poe_chain().unwrap(), 2503, 300);
    println!("large random 6R: {tally:?}");
    assert!(tally.exact >= 600, "{tally:?}");
}

/// The class is in the impl's docs, and so is the search's tolerance: the
/// generated `analytic_ik` is the 2D search (it finds what the run-time
/// search finds).
#[test]
fn the_generated_code_calls_the_2d_search() {
    let arm = SkewedUr5;
    let chain = arm.to_poe_chain().unwrap();
    let theta = [0.3, -0.4, 0.7, 0.2, -0.5, 0.4];
    let target = arm.forward_kinematics(&theta);
    let generated = arm.analytic_ik(&target, &[]);
    let joints: [screwgen::Joint<f64>; 6] = *chain.joints();
    let runtime = screwgen::__private::general_search(&joints, chain.home_pose(), &target);
    assert_eq!(generated.len(), runtime.len());
    assert!(contains_within(&generated, &theta, 1e-7));
}
