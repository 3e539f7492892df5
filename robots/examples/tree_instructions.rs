//! Instruction counts of the whole-robot functions, for callgrind (times on
//! a loaded machine mean little; instructions are deterministic):
//!
//! ```sh
//! cargo build --release -p screwgen-robots --example tree_instructions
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
//! Panda's eight links and Baxter, `frame_poses_and_spatial_jacobians` and
//! `frame_kinematics` (poses, J^s and J^b; the `Tree` method, the body with
//! its sines and cosines in AVX2 lanes alone, and the scalar path) beside
//! the floor of N `f64::sin_cos`, ns per configuration, the least of 15 batches of 1024 configurations
//! within the joint limits, each method warmed up and its batches run back
//! to back:
//!
//! ```sh
//! cargo run --release -p screwgen-robots --example tree_instructions -- times
//! ```

use std::hint::black_box;

use screwgen::__private::one_configuration::TreeBodies;
use screwgen::__private::{DetectedTrig, ScalarTrig};
use screwgen::{Chain, Kinematics, PoeTree, Tree};
use screwgen_robots::{Baxter, PandaLinks, G1};

/// The Panda's tool pose alone, from the same URDF as `PandaLinks`.
#[derive(Kinematics)]
#[chain(urdf = "urdf/panda.urdf", base = "panda_link0", tip = "panda_link8")]
struct PandaTool;

mod instructions;

/// The least ns per configuration of `run` over 15 batches, after a warm-up.
fn least(inputs_len: usize, mut run: impl FnMut()) -> f64 {
    let start = std::time::Instant::now();
    while start.elapsed().as_secs_f64() < 0.2 {
        run();
    }
    (0..15)
        .map(|_| {
            let start = std::time::Instant::now();
            run();
            start.elapsed().as_secs_f64() * 1e9 / inputs_len as f64
        })
        .fold(f64::INFINITY, f64::min)
}

/// `frame_poses_and_spatial_jacobians` with the whole body compiled for
/// AVX2 and FMA.
///
/// # Safety
/// The CPU has AVX2 and FMA.
#[target_feature(enable = "avx2,fma")]
#[allow(clippy::type_complexity)]
unsafe fn whole_body_avx2<T: TreeBodies<N, F>, const N: usize, const F: usize>(
    tree: &T,
    theta: &[f64; N],
) -> (
    [screwgen::Se3<f64>; F],
    [screwgen::nalgebra::SMatrix<f64, 6, N>; F],
) {
    tree.poses_and_spatial_body::<screwgen::__private::LaneTrig>(theta)
}

/// The floor and, for `frame_poses_and_spatial_jacobians` and
/// `frame_kinematics`, the `Tree` method, the body with `DetectedTrig`
/// (the sines and cosines in AVX2 lanes, the rest compiled as the caller
/// is: the method's path on a CPU without AVX-512) and the scalar path, of
/// one robot on 1024 configurations within its limits.
fn times<T, const N: usize, const F: usize>(name: &str, tree: &T)
where
    T: Tree<N, F, Scalar = f64> + TreeBodies<N, F>,
{
    let mut rng = screwgen_testkit::Rng::new(0x2545_f491_4f6c_dd1d);
    let limits = Tree::joint_limits(tree);
    let inputs: Vec<[f64; N]> = (0..1024).map(|_| rng.within(&limits)).collect();
    let time = |run: &dyn Fn(&[f64; N])| {
        least(inputs.len(), || {
            for theta in &inputs {
                run(black_box(theta));
            }
        })
    };
    let floor = time(&|theta| {
        for &angle in theta {
            black_box(angle.sin_cos());
        }
    });
    let method = time(&|theta| consume(&tree.frame_poses_and_spatial_jacobians(theta)));
    let lanes = time(&|theta| consume(&tree.poses_and_spatial_body::<DetectedTrig>(theta)));
    let scalar = time(&|theta| consume(&tree.poses_and_spatial_body::<ScalarTrig>(theta)));
    // The alternative measured and not taken: the whole body compiled for
    // AVX2 and FMA (16 registers), its sines and cosines in lanes.
    let avx2 = match screwgen::SimdLevel::avx2() {
        // SAFETY: the CPU has AVX2 and FMA.
        Some(_) => time(&|theta| consume(&unsafe { whole_body_avx2(tree, theta) })),
        None => f64::NAN,
    };
    let all = time(&|theta| consume(&tree.frame_kinematics(theta)));
    let all_lanes = time(&|theta| consume(&tree.kinematics_body::<DetectedTrig>(theta)));
    let all_scalar = time(&|theta| consume(&tree.kinematics_body::<ScalarTrig>(theta)));
    let ratio = |ns: f64| format!("{ns:.1} ns ({:.2}x)", ns / floor);
    println!(
        "{name}: floor ({N} sin_cos) {floor:.1} ns; poses and J^s: method {}, AVX2 lanes {}, scalar path {}, whole body in AVX2 {}; poses, J^s and J^b: method {}, AVX2 lanes {}, scalar path {}",
        ratio(method),
        ratio(lanes),
        ratio(scalar),
        ratio(avx2),
        ratio(all),
        ratio(all_lanes),
        ratio(all_scalar),
    );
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
            "scalar-poses-and-spatial" => consume(&G1.poses_and_spatial_body::<ScalarTrig>(theta)),
            "panda-floor" => instructions::floor(panda),
            "panda-poses-and-spatial" => {
                consume(&PandaLinks.frame_poses_and_spatial_jacobians(panda))
            }
            "panda-scalar-poses-and-spatial" => {
                consume(&PandaLinks.poses_and_spatial_body::<ScalarTrig>(panda))
            }
            "baxter-floor" => instructions::floor(baxter),
            "baxter-poses-and-spatial" => {
                consume(&Baxter.frame_poses_and_spatial_jacobians(baxter))
            }
            "baxter-scalar-poses-and-spatial" => {
                consume(&Baxter.poses_and_spatial_body::<ScalarTrig>(baxter))
            }
            other => panic!("unknown `{other}`"),
        }
    }
}
