//! Instruction counts of the whole-robot functions, for callgrind (times on
//! a loaded machine mean little; instructions are deterministic):
//!
//! ```sh
//! cargo build --release -p screwgen-robots --features instructions --example tree_instructions
//! for what in none floor poses spatial poses-and-spatial poses+spatial all evaluator panda-tool panda-links \
//!     scalar-poses-and-spatial panda-floor panda-poses-and-spatial panda-scalar-poses-and-spatial \
//!     baxter-floor baxter-poses-and-spatial baxter-scalar-poses-and-spatial; do
//!   valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     target/release/examples/tree_instructions $what 2>&1 | grep "Collected"
//! done
//! ```
//!
//! Each run evaluates `what` on the same 1000 configurations; (its count −
//! the count of `none`) / 1000 is the cost of one call. `scalar-*` is the
//! generated scalar path (one `sin_cos` per joint), which the `Tree` methods
//! take on a CPU without AVX2 and FMA; the `Tree` methods themselves take the
//! lane path where valgrind's CPU has them (it reports AVX2, not AVX-512, so
//! callgrind never counts the whole-body AVX-512 path the methods take on
//! a CPU with it).
//!
//! `tree_instructions times` instead prints least times: for the G1, the
//! Panda's eight links and Baxter, each of the five bodies (poses, J^s,
//! poses and J^s, J^b, poses with J^s and J^b) as its `Tree` method runs it
//! and on every path this CPU has (`one_configuration::Path`: the scalar
//! path, the AVX2 lanes a CPU without AVX-512 takes, the whole body in
//! AVX-512), beside the floor of N `f64::sin_cos`: ns per configuration,
//! the least of 25 rounds that each run every candidate once on 1024
//! configurations within the joint limits (interleaved, so that a slow
//! moment costs all alike). Optional arguments pick a robot (`g1`, `panda`,
//! `baxter`) and a body (`poses`, `spatial`, `ps`, `body`, `all`, or `into`:
//! `frame_poses_and_spatial_jacobians_into` and `frame_kinematics_into` into
//! a buffer kept over the calls, beside the values on each path, and what
//! J^b adds to the poses and J^s by value and into):
//!
//! ```sh
//! cargo run --release -p screwgen-robots --features instructions --example tree_instructions -- times
//! cargo run --release -p screwgen-robots --features instructions --example tree_instructions -- times panda ps
//! cargo run --release -p screwgen-robots --features instructions --example tree_instructions -- times g1 into
//! ```

use std::hint::black_box;

use screwgen::__private::one_configuration::TreeBodies;
use screwgen::{Chain, Kinematics, KinematicsBuffer, PoeTree, PosesAndSpatialBuffer, Tree};
use screwgen_robots::{Baxter, PandaLinks, G1};

/// The Panda's tool pose alone, from the same URDF as `PandaLinks`.
#[derive(Kinematics)]
#[chain(urdf = "urdf/panda.urdf", base = "panda_link0", tip = "panda_link8")]
struct PandaTool;

mod instructions;

/// The least ns per configuration of each of `runs` (one batch of
/// `inputs_len` configurations each), over 25 rounds that run every one of
/// them once in turn after a warm-up: interleaved, so that a slow moment of
/// the machine costs every candidate alike.
fn least_interleaved(inputs_len: usize, runs: &[&dyn Fn()]) -> Vec<f64> {
    for run in runs {
        let start = std::time::Instant::now();
        while start.elapsed().as_secs_f64() < 0.05 {
            run();
        }
    }
    let mut least = vec![f64::INFINITY; runs.len()];
    for _ in 0..25 {
        for (run, least) in runs.iter().zip(&mut least) {
            let start = std::time::Instant::now();
            run();
            *least = least.min(start.elapsed().as_secs_f64() * 1e9 / inputs_len as f64);
        }
    }
    least
}

/// The floor and each body of one robot on 1024 configurations within its
/// limits, each as its `Tree` method runs it and on every path this CPU
/// has (`Path`: the scalar path, the path the methods take without
/// AVX-512, the whole body in AVX-512), in ns and × floor.
fn times<T, const N: usize, const F: usize>(name: &str, tree: &T)
where
    T: Tree<N, F, Scalar = f64> + TreeBodies<N, F>,
{
    use screwgen::__private::one_configuration::{self as oc, Path};
    let mut rng = screwgen_testkit::Rng::new(0x2545_f491_4f6c_dd1d);
    let limits = Tree::joint_limits(tree);
    let inputs: Vec<[f64; N]> = (0..1024).map(|_| rng.within(&limits)).collect();
    let batch = |run: &dyn Fn(&[f64; N])| {
        for theta in &inputs {
            run(black_box(theta));
        }
    };
    let floor = || {
        batch(&|theta| {
            for &angle in theta {
                black_box(angle.sin_cos());
            }
        })
    };
    macro_rules! body {
        ($label:expr, $method:ident, $on:ident) => {{
            let method = || batch(&|theta| consume(&tree.$method(theta)));
            let on = |path: Path| move || batch(&|theta| consume(&oc::$on(path, tree, theta)));
            let (scalar, lanes, whole) = (on(Path::Scalar), on(Path::Lanes), on(Path::WholeInAvx512));
            let ns = least_interleaved(inputs.len(), &[&floor, &method, &scalar, &lanes, &whole]);
            let ratio = |i: usize, path: Path| match path.available() {
                true => format!("{:.1} ns ({:.2}x)", ns[i], ns[i] / ns[0]),
                false => "-".to_string(),
            };
            println!(
                "  {:<19} method {:>17}  scalar {:>17}  AVX2 lanes {:>17}  whole AVX-512 {:>17}  (floor {:.1} ns)",
                $label,
                ratio(1, Path::Scalar),
                ratio(2, Path::Scalar),
                ratio(3, Path::Lanes),
                ratio(4, Path::WholeInAvx512),
                ns[0],
            );
        }};
    }
    println!("{name} (floor: {N} sin_cos)");
    let which = std::env::args().nth(3);
    let wanted = |body: &str| which.as_deref().is_none_or(|which| which == body);
    if wanted("poses") {
        body!("poses", frame_poses, frame_poses_on);
    }
    if wanted("spatial") {
        body!("J^s", frame_spatial_jacobians, frame_spatial_jacobians_on);
    }
    if wanted("ps") {
        body!(
            "poses and J^s",
            frame_poses_and_spatial_jacobians,
            frame_poses_and_spatial_jacobians_on
        );
    }
    if wanted("body") {
        body!("J^b", frame_body_jacobians, frame_body_jacobians_on);
    }
    if wanted("all") {
        body!("poses, J^s, J^b", frame_kinematics, frame_kinematics_on);
    }
    if wanted("into") {
        // The `_into` forms into a buffer kept over the calls (what a
        // control loop does: only the entries that depend on θ written),
        // beside the values on the same path, and what J^b adds to the
        // poses and J^s, in floors, by value and into.
        use std::cell::RefCell;
        let kinematics = RefCell::new(KinematicsBuffer::<T, N, F>::new());
        let both = RefCell::new(PosesAndSpatialBuffer::<T, N, F>::new());
        for path in Path::ALL.into_iter().filter(|path| path.available()) {
            let ps = || {
                batch(&|theta| {
                    consume(&oc::frame_poses_and_spatial_jacobians_on(path, tree, theta))
                })
            };
            let all = || batch(&|theta| consume(&oc::frame_kinematics_on(path, tree, theta)));
            let ps_into = || {
                let mut out = both.borrow_mut();
                for theta in &inputs {
                    oc::frame_poses_and_spatial_jacobians_into_on(
                        path,
                        tree,
                        black_box(theta),
                        &mut out,
                    );
                    consume(&*out);
                }
            };
            let all_into = || {
                let mut out = kinematics.borrow_mut();
                for theta in &inputs {
                    oc::frame_kinematics_into_on(path, tree, black_box(theta), &mut out);
                    consume(&*out);
                }
            };
            let ns = least_interleaved(inputs.len(), &[&floor, &ps, &all, &ps_into, &all_into]);
            let x = |i: usize| format!("{:.1} ns ({:.2}x)", ns[i], ns[i] / ns[0]);
            println!(
                "  {:<19} ps {:>17}  all {:>17}  ps into {:>17}  all into {:>17}  J^b adds {:.2} / into {:.2} floor  (floor {:.1} ns)",
                format!("{path:?}"),
                x(1),
                x(2),
                x(3),
                x(4),
                (ns[2] - ns[1]) / ns[0],
                (ns[4] - ns[3]) / ns[0],
                ns[0],
            );
        }
    }
}

/// The scalar path of `frame_poses_and_spatial_jacobians` (one `sin_cos`
/// per joint), which the methods take on a CPU without AVX2 and FMA.
#[allow(clippy::type_complexity)]
fn scalar_poses_and_spatial<T: TreeBodies<N, F>, const N: usize, const F: usize>(
    tree: &T,
    theta: &[f64; N],
) -> (
    [screwgen::Se3<f64>; F],
    [screwgen::nalgebra::SMatrix<f64, 6, N>; F],
) {
    use screwgen::__private::one_configuration::{self as oc, Path};
    oc::frame_poses_and_spatial_jacobians_on(Path::Scalar, tree, theta)
}

/// Keeps a result alive in memory without moving it: `black_box(value)`
/// copies it into the call's argument, and glibc copies large values
/// (`frame_kinematics`' 14.4 KB) with `rep movsb`, which callgrind counts
/// once per byte: 14 400 "instructions" a call that were the harness's,
/// not the function's.
fn consume<T>(value: &T) {
    black_box(value);
}

fn main() {
    let what = instructions::argument(1, "none");
    if what == "times" {
        println!(
            "lanes in one configuration: {}",
            screwgen::__private::lanes_in_one_configuration()
        );
        // An optional second argument picks one robot (g1, panda, baxter).
        let only = std::env::args().nth(2);
        let wanted = |name: &str| only.as_deref().is_none_or(|only| only == name);
        if wanted("g1") {
            times("G1, 5 frames", &G1);
        }
        if wanted("panda") {
            times("Panda, 8 link frames", &PandaLinks);
        }
        if wanted("baxter") {
            times("Baxter, 3 frames", &Baxter);
        }
        return;
    }
    let g1_inputs = instructions::inputs::<29>(0);
    let panda_inputs = instructions::inputs::<7>(0);
    let baxter_inputs = instructions::inputs::<15>(0);
    let evaluator: PoeTree<f64, 29, 5> = G1.to_poe_tree().expect("a valid tree");
    for ((theta, panda), baxter) in g1_inputs.iter().zip(&panda_inputs).zip(&baxter_inputs) {
        let theta = black_box(theta);
        let panda = black_box(panda);
        let baxter = black_box(baxter);
        match what.as_str() {
            "none" => {}
            "floor" => instructions::floor(theta),
            "poses" => consume(&G1.frame_poses(theta)),
            "spatial" => consume(&G1.frame_spatial_jacobians(theta)),
            "poses+spatial" => {
                consume(&G1.frame_poses(theta));
                consume(&G1.frame_spatial_jacobians(theta));
            }
            "poses-and-spatial" => consume(&G1.frame_poses_and_spatial_jacobians(theta)),
            "all" => consume(&G1.frame_kinematics(theta)),
            "evaluator" => consume(&evaluator.frame_kinematics(theta)),
            "panda-tool" => consume(&PandaTool.forward_kinematics(panda)),
            "panda-links" => consume(&PandaLinks.frame_poses(panda)),
            "scalar-poses-and-spatial" => consume(&scalar_poses_and_spatial(&G1, theta)),
            "panda-floor" => instructions::floor(panda),
            "panda-poses-and-spatial" => {
                consume(&PandaLinks.frame_poses_and_spatial_jacobians(panda))
            }
            "panda-scalar-poses-and-spatial" => {
                consume(&scalar_poses_and_spatial(&PandaLinks, panda))
            }
            "baxter-floor" => instructions::floor(baxter),
            "baxter-poses-and-spatial" => {
                consume(&Baxter.frame_poses_and_spatial_jacobians(baxter))
            }
            "baxter-scalar-poses-and-spatial" => {
                consume(&scalar_poses_and_spatial(&Baxter, baxter))
            }
            other => panic!("unknown `{other}`"),
        }
    }
}
