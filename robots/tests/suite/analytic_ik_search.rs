//! `analytic_ik` of chains with no closed form: the search classes, checked
//! against the chains' generated forward kinematics and the run-time
//! evaluator (`PoeChain`), neither of which the search calls.

use screwgen::nalgebra::DMatrix;
use screwgen::{AnalyticIk, Chain, IkSolutions, Se3};
use screwgen_robots::{OffsetPanda, Panda, ParallelElbow};

use screwgen_testkit::{angle_difference, Rng};

fn pose_error(a: &Se3<f64>, b: &Se3<f64>) -> f64 {
    (a.to_homogeneous() - b.to_homogeneous()).amax()
}

/// Whether `theta` is among the solutions to `tolerance` (revolute joints).
pub(super) fn contains_within<const N: usize>(
    solutions: &IkSolutions<f64, N>,
    theta: &[f64; N],
    tolerance: f64,
) -> bool {
    contains_joints(solutions, theta, &[true; N], tolerance)
}

/// [`contains_within`] with the joints `revolute` does not mark compared
/// as lengths (a − b, not modulo 2π).
pub(super) fn contains_joints<const N: usize>(
    solutions: &IkSolutions<f64, N>,
    theta: &[f64; N],
    revolute: &[bool; N],
    tolerance: f64,
) -> bool {
    solutions
        .iter()
        .any(|s| (0..N).all(|i| joint_difference(s[i], theta[i], revolute[i]).abs() < tolerance))
}

/// a − b for a revolute joint (modulo 2π) or a prismatic one.
pub(super) fn joint_difference(a: f64, b: f64, revolute: bool) -> f64 {
    if revolute {
        angle_difference(a, b)
    } else {
        a - b
    }
}

/// Below this smallest singular value of the solved joints' body Jacobian
/// at the source, a configuration is classified singular: there two roots
/// of the search merge or lie closer than the sampling resolves (the
/// documented limit), and a miss of the source is tallied apart.
const SINGULAR: f64 = 1e-2;

/// The smallest singular value of the body Jacobian's columns of the
/// solved joints (all but `held`) at `theta`.
pub(super) fn sigma_min<C: Chain<N, Scalar = f64>, const N: usize>(
    arm: &C,
    theta: &[f64; N],
    held: Option<usize>,
) -> f64 {
    let jacobian = arm.body_jacobian(theta);
    let solved: Vec<usize> = (0..N).filter(|&i| Some(i) != held).collect();
    let columns = DMatrix::from_fn(6, solved.len(), |r, c| jacobian[(r, solved[c])]);
    columns.singular_values().min()
}

/// Every exact entry of `solutions` of `target` (the pose of `source`)
/// reaches it to 1e-10 through the generated forward kinematics (`arm`) and the run-time
/// evaluator; how many entries are exact and how many least squares.
fn exact_entries_reach<C: Chain<N, Scalar = f64>, const N: usize>(
    arm: &C,
    evaluator: &screwgen::PoeChain<f64, N>,
    source: &[f64; N],
    target: &Se3<f64>,
    solutions: &IkSolutions<f64, N>,
) -> (usize, usize) {
    let mut exact = 0;
    for entry in solutions.entries().iter().filter(|entry| entry.exact) {
        exact += 1;
        let error = pose_error(&arm.forward_kinematics(&entry.theta), target);
        assert!(error < 1e-10, "{source:?} -> {:?}: {error:e}", entry.theta);
        let error = pose_error(&evaluator.forward_kinematics(&entry.theta), target);
        assert!(error < 1e-10, "{source:?} -> {:?}: {error:e}", entry.theta);
    }
    (exact, solutions.entries().len() - exact)
}

/// The solutions of the pose of `source` (joint `held`, if any, held at
/// its value there), every exact one checked by [`exact_entries_reach`],
/// and how many are exact and how many least squares.
pub(super) fn solve_source<C: AnalyticIk<N, Scalar = f64>, const N: usize>(
    arm: &C,
    evaluator: &screwgen::PoeChain<f64, N>,
    held: Option<usize>,
    source: &[f64; N],
) -> (IkSolutions<f64, N>, (usize, usize)) {
    let target = arm.forward_kinematics(source);
    let free: Vec<f64> = held.iter().map(|&i| source[i]).collect();
    let solutions = arm.analytic_ik(&target, &free);
    let counts = exact_entries_reach(arm, evaluator, source, &target, &solutions);
    (solutions, counts)
}

/// Which of `sources` are not among their own solutions (to 1e-7),
/// [`solve_source`] checking each set.
pub(super) fn missed_sources<C: AnalyticIk<N, Scalar = f64>, const N: usize>(
    arm: &C,
    evaluator: &screwgen::PoeChain<f64, N>,
    held: Option<usize>,
    sources: &[[f64; N]],
) -> Vec<usize> {
    (0..sources.len())
        .filter(|&k| {
            let (solutions, _) = solve_source(arm, evaluator, held, &sources[k]);
            !contains_within(&solutions, &sources[k], 1e-7)
        })
        .collect()
}

/// The tallies of [`check`]: exact solutions, least-squares ones, the
/// times the source was flagged least squares, the sources missed (apart:
/// those classified singular, σ_min < [`SINGULAR`]), the sources missed
/// whose set is not marked `near_singularity`, and the sets marked though
/// the source is not classified singular.
#[derive(Debug, Default)]
struct Tally {
    exact: usize,
    least_squares: usize,
    source_least_squares: usize,
    source_missed: usize,
    singular_source_missed: usize,
    missed_unmarked: usize,
    marked_clear: usize,
}

/// 1000 configurations from `draw`: every exact solution reaches the
/// target to 1e-10 through the generated forward kinematics and the
/// run-time evaluator, every solution holds the held value (joint `held`,
/// if any); tallied: whether the source is among the solutions (to 1e-7),
/// and flagged exact, the source missed apart where the configuration is
/// classified singular, and the set's `near_singularity` mark.
fn check<C: AnalyticIk<N, Scalar = f64>, const N: usize>(
    arm: &C,
    evaluator: &screwgen::PoeChain<f64, N>,
    held: Option<usize>,
    draw: &mut dyn FnMut() -> [f64; N],
) -> Tally {
    let mut tally = Tally::default();
    for _ in 0..1000 {
        let theta = draw();
        let (solutions, (exact, least_squares)) = solve_source(arm, evaluator, held, &theta);
        if let Some(i) = held {
            for entry in solutions.entries() {
                assert_eq!(entry.theta[i], theta[i]);
            }
        }
        tally.exact += exact;
        tally.least_squares += least_squares;
        let marked = solutions.near_singularity();
        if marked && sigma_min(arm, &theta, held) >= SINGULAR {
            tally.marked_clear += 1;
        }
        if !contains_within(&solutions, &theta, 1e-7) {
            let sigma = sigma_min(arm, &theta, held);
            if !marked {
                println!("source missed unmarked at σ_min {sigma:.3e}: {theta:?}");
                tally.missed_unmarked += 1;
            }
            if sigma < SINGULAR {
                tally.singular_source_missed += 1;
            } else {
                println!("source missed at σ_min {sigma:.3e}: {theta:?}");
                tally.source_missed += 1;
            }
            continue;
        }
        let source_exact = solutions.entries().iter().any(|e| {
            e.exact && (0..N).all(|i| angle_difference(e.theta[i], theta[i]).abs() < 1e-7)
        });
        if !source_exact {
            tally.source_least_squares += 1;
        }
    }
    tally
}

/// Axes 1 and 2 meeting, axes 4 and 5 parallel, axes 5 and 6 missing by
/// 0.1 m: no class from the base; read from the tool (the chain reversed),
/// the 1D search after a parallel elbow.
#[derive(screwgen::Kinematics)]
#[chain(
    revolute(omega = [0, 0, 1], q = [0, 0, 0]),
    revolute(omega = [0, 1, 0], q = [0, 0, 0.3]),
    revolute(omega = [1, 0, 0], q = [0, 0.05, 0.5]),
    revolute(omega = [0, 1, 0], q = [0.5, 0, 0.6]),
    revolute(omega = [0, 1, 0], q = [0.8, 0, 0.6]),
    revolute(omega = [0, 0, 1], q = [0.9, 0.1, 0]),
    g0(translation = [0.9, 0.1, 0.7]),
    analytic_ik,
)]
struct FromTheTool;

fn turn(rng: &mut Rng) -> [f64; 6] {
    core::array::from_fn(|_| rng.uniform(-3.1, 3.1))
}

#[test]
fn the_offset_panda_is_searched_and_reaches_the_target() {
    let mut rng = Rng::new(606);
    let limits = Panda.joint_limits();
    let tally = check(
        &OffsetPanda,
        &OffsetPanda.to_poe_chain().unwrap(),
        Some(6),
        &mut || rng.within(&limits),
    );
    println!("offset Panda: {tally:?}");
    assert!(tally.exact >= 4000, "{tally:?}");
    // Every source whose configuration is not classified singular is
    // found; seed 606 has one singular one missed (σ_min 1.6e-6: the double
    // root kept as least squares 6 mrad away; #188, σ_min 4.8e-4, is found
    // since stop 34).
    assert_eq!(tally.source_missed, 0, "{tally:?}");
    assert!(tally.singular_source_missed <= 1, "{tally:?}");
    // A source missed is one the set says is near a singularity; of the
    // 771 clear of one (σ_min ≥ 0.01), none is marked.
    assert_eq!(tally.missed_unmarked, 0, "{tally:?}");
    assert!(tally.marked_clear <= 2, "{tally:?}");
}

/// Five sources of the offset Panda (seed 606 #188, seed 2 #939, seed 3
/// #32, #493, #994) the search used to miss, all near-singular (σ_min
/// 2.3e-5 to 4.7e-3): two roots of one position within the first sample
/// interval inside a window of reach, no sign change between them and the
/// sample on the window's edge of the other exactness (the test of a dip
/// needs neighbours of one exactness); now the least |e| between the edge's
/// sample and the next is searched for by golden sections.
#[test]
fn the_offset_pandas_roots_just_inside_a_window_are_found() {
    let hard: [[f64; 7]; 5] = [
        [
            0.029219875490247293,
            -0.028711810959954454,
            1.5211381685821173,
            -0.5839972409759175,
            1.972973363124186,
            2.476084006541766,
            2.8797154561253238,
        ],
        [
            1.8354685950189755,
            0.12728710638986174,
            -0.20062869381357906,
            -1.0009156503408887,
            -1.713765930638471,
            0.7107304193927998,
            1.6168502602693562,
        ],
        [
            0.35605004057144507,
            0.4125134144592022,
            -0.14377042367704673,
            -1.6186473726244825,
            -1.6558012879551525,
            1.01338883257846,
            -1.5123766933200835,
        ],
        [
            1.006029421605274,
            -0.10943693580925773,
            -0.14015529569453777,
            -0.24556534971122224,
            2.1014725722913252,
            3.372690664482857,
            -1.7497629843089675,
        ],
        [
            -0.16579348517240655,
            0.8993226088532458,
            2.573928223524938,
            -2.280443355402774,
            1.6678008098351422,
            1.6664342244707449,
            1.4011963385118622,
        ],
    ];
    let evaluator = OffsetPanda.to_poe_chain().unwrap();
    let missed = missed_sources(&OffsetPanda, &evaluator, Some(6), &hard);
    assert!(missed.is_empty(), "missed {missed:?}");
}

/// Five more sources of the offset Panda the search used to miss (seed 1
/// #157, #471, #870, seed 3 #689, #833; σ_min 4.7e-5 to 7.1e-3): two roots
/// of one position within a sample of the dense samples beside a window's
/// edge, or within the first sample interval inside a window with |e| at
/// the edge's sample too far from zero for the old test of a dip (the
/// searches of those dips are new); and one still missed (seed 1 #611,
/// σ_min 1.8e-6: three roots all but merged, the flattest with slope 0.0027)
/// that the set marks `near_singularity`.
#[test]
fn the_offset_pandas_near_merging_roots_are_found_or_marked() {
    let found: [[f64; 7]; 5] = [
        [
            2.8023370713366655,
            0.18269665962732407,
            -1.9394660118258913,
            -2.032996864964809,
            1.494113328522206,
            2.845376457745732,
            2.5227897065200424,
        ],
        [
            -2.8610492672848507,
            0.5594056836019989,
            -0.05948910133835916,
            -0.8269059900090077,
            -1.6098129370342007,
            1.014829679325396,
            -2.046077926970187,
        ],
        [
            -1.816350966701327,
            -0.7362143466775266,
            0.18373703855121626,
            -1.5141214444219533,
            -1.565119400910519,
            1.87214417334186,
            0.550152056667506,
        ],
        [
            2.8385740931645604,
            -0.09471250447906154,
            0.1179929802799764,
            -0.8760085689917125,
            1.9801217186810747,
            1.3278292772901674,
            -0.1885237512132969,
        ],
        [
            2.207089073855848,
            -1.6920056031778399,
            2.78270142017525,
            -1.9243779501030778,
            1.5842918905464907,
            3.1726750568299225,
            1.2125391530130556,
        ],
    ];
    let evaluator = OffsetPanda.to_poe_chain().unwrap();
    let missed = missed_sources(&OffsetPanda, &evaluator, Some(6), &found);
    assert!(missed.is_empty(), "missed {missed:?}");
    let merged = [
        -0.2681551083131324,
        -1.3270056503462042,
        1.4897237785561859,
        -0.2883454296406036,
        -2.2053160254758986,
        0.4804192618265952,
        1.6110628809932668,
    ];
    let (solutions, _) = solve_source(&OffsetPanda, &evaluator, Some(6), &merged);
    assert!(solutions.near_singularity(), "{solutions:?}");
    assert!(sigma_min(&OffsetPanda, &merged, Some(6)) < 1e-5);
}

/// 4000 configurations of the offset Panda within the limits (seeds 606,
/// 1, 2, 3; CI runs seed 606's thousand above): every source not
/// classified singular found, and every source missed marked
/// `near_singularity` (`cargo test -p screwgen-robots --test suite
/// four_thousand -- --ignored --nocapture`).
#[test]
#[ignore = "4000 configurations, ~30 s in the tests' profile"]
fn four_thousand_offset_panda_configurations_are_found_or_marked() {
    let limits = Panda.joint_limits();
    let evaluator = OffsetPanda.to_poe_chain().unwrap();
    for seed in [606, 1, 2, 3] {
        let mut rng = Rng::new(seed);
        let tally = check(&OffsetPanda, &evaluator, Some(6), &mut || {
            rng.within(&limits)
        });
        println!("offset Panda, seed {seed}: {tally:?}");
        assert_eq!(tally.source_missed, 0, "{tally:?}");
        assert_eq!(tally.missed_unmarked, 0, "{tally:?}");
    }
}

#[test]
fn a_parallel_elbow_without_a_closed_form_is_searched() {
    let mut rng = Rng::new(607);
    let tally = check(
        &ParallelElbow,
        &ParallelElbow.to_poe_chain().unwrap(),
        None,
        &mut || turn(&mut rng),
    );
    println!("parallel elbow: {tally:?}");
    assert!(tally.exact >= 4000, "{tally:?}");
    assert_eq!(tally.source_missed, 0, "{tally:?}");
    assert!(tally.singular_source_missed <= 10, "{tally:?}");
    assert_eq!(tally.missed_unmarked, 0, "{tally:?}");
}

#[test]
fn a_search_read_from_the_tool_reaches_the_target() {
    let mut rng = Rng::new(608);
    let tally = check(
        &FromTheTool,
        &FromTheTool.to_poe_chain().unwrap(),
        None,
        &mut || turn(&mut rng),
    );
    println!("from the tool: {tally:?}");
    assert!(tally.exact >= 4000, "{tally:?}");
    assert_eq!(tally.source_missed, 0, "{tally:?}");
    assert!(tally.singular_source_missed <= 10, "{tally:?}");
    assert_eq!(tally.missed_unmarked, 0, "{tally:?}");
}
