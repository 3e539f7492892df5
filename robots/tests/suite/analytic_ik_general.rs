//! `analytic_ik` of general 6R chains (the 2D search, IK-Geo's
//! `gen_six_dof` class), checked against the chains' generated forward
//! kinematics and the run-time evaluator (`PoeChain`), neither of which
//! the search calls.

use screwgen::{AnalyticIk, Chain};
use screwgen_robots::{LargeRandomSixR, RandomSixR, SkewedUr5};

use screwgen_testkit::Rng;

use super::analytic_ik_search::{contains_within, missed_sources, sigma_min, solve_source};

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
/// configuration is singular (σ_min below [`SINGULAR`], tallied), where
/// the set is marked `near_singularity`.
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
        let (solutions, (exact, least_squares)) = solve_source(arm, evaluator, None, &theta);
        tally.exact += exact;
        tally.least_squares += least_squares;
        if !contains_within(&solutions, &theta, 1e-7) {
            let sigma = sigma_min(evaluator, &theta, None);
            assert!(
                sigma < SINGULAR,
                "source {theta:?} missed at σ_min {sigma:e}: {:?}",
                solutions.entries()
            );
            // Two solutions merging, one perhaps returned for both: the
            // set says it is near a singularity.
            assert!(
                solutions.near_singularity(),
                "source {theta:?} missed unmarked at σ_min {sigma:e}"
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

/// The six configurations of the skewed UR5 (of 2000, seed 2502) whose
/// source the search used to miss though none is singular (σ_min of the
/// body Jacobian 8.7e-3 to 8.4e-2): four where the θ5 part is so
/// ill-conditioned (axes 4 and 5 12 mm from meeting) that its inversion
/// spoilt the branches' θ5 (the θ3 part is inverted instead there), two
/// next to a fold of the branches (found by bisecting the grid edges).
#[test]
fn the_skewed_ur5s_hard_sources_are_found() {
    let arm = SkewedUr5;
    let evaluator = arm.to_poe_chain().unwrap();
    let hard: [[f64; 6]; 6] = [
        [
            -1.3222280379388553,
            -2.990872031352549,
            -0.3466766509955206,
            0.5000816015133425,
            -0.028642385007761728,
            -0.823049071550507,
        ],
        [
            -2.0171830907709962,
            1.8220092653111082,
            -0.21961889449842298,
            -0.4649985795499947,
            -3.062212144725982,
            -2.7751008217473094,
        ],
        [
            -2.9016688845834477,
            0.6610032066383349,
            -0.977251047479283,
            -2.1925813532492056,
            0.17116211474311038,
            2.4635624902583966,
        ],
        [
            2.8086501718271717,
            1.7751696204087302,
            1.2489477429612603,
            -2.756767511530033,
            0.07831208273295287,
            1.7057714354987836,
        ],
        [
            -1.628607021968271,
            -2.602754073941329,
            -0.46230560176911695,
            -2.9815914691221224,
            0.20526430131153495,
            -1.2403460272081928,
        ],
        [
            2.9809077437572156,
            0.8155941309977957,
            -0.35533598104471276,
            -2.523737415635628,
            3.0613635262139227,
            -1.4534828519951557,
        ],
    ];
    for theta in &hard {
        assert!(sigma_min(&evaluator, theta, None) > 5e-3);
    }
    let missed = missed_sources(&arm, &evaluator, None, &hard);
    assert!(missed.is_empty(), "missed {missed:?}");
}

/// 2000 configurations of each general arm (scratch, not in CI: about a
/// minute in the test profile): `cargo test -p screwgen-robots --test suite
/// two_thousand -- --ignored --nocapture`.
#[test]
#[ignore]
fn two_thousand_configurations_of_each_general_arm() {
    let random = check(&RandomSixR, &RandomSixR.to_poe_chain().unwrap(), 2501, 2000);
    let skewed = check(&SkewedUr5, &SkewedUr5.to_poe_chain().unwrap(), 2502, 2000);
    let large = check(
        &LargeRandomSixR,
        &LargeRandomSixR.to_poe_chain().unwrap(),
        2503,
        2000,
    );
    println!("2000 each: random 6R {random:?}, skewed UR5 {skewed:?}, large random 6R {large:?}");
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
