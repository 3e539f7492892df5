//! Shared by the batch test, the batch bench and the `batch_instructions`
//! example (which include this file with `#[path]`): the levels to test and
//! Panda's link frames as a tree.
#![allow(dead_code)] // each includer uses its own part

/// Every `SimdLevel` this CPU runs, the portable one first.
pub fn levels() -> Vec<screwgen::SimdLevel> {
    use screwgen::SimdLevel;
    [
        Some(SimdLevel::PORTABLE),
        SimdLevel::avx2(),
        SimdLevel::avx512(),
    ]
    .into_iter()
    .flatten()
    .collect()
}

/// A serial chain as a run-time tree with a frame on every link: frame k
/// (k < N) moves with joint k, at the joint's point q_k with the base's axes
/// at θ = 0, and frame N is the chain's tool frame g0. For a Panda, its
/// seven link frames and the flange: the poses a motion planner checks for
/// collisions.
pub fn link_frames<const N: usize, const F: usize>(
    chain: &screwgen::PoeChain<f64, N>,
) -> screwgen::PoeTree<f64, N, F> {
    use screwgen::nalgebra::Matrix3;
    use screwgen::{Se3, TreeFrame, TreeJoint};
    assert_eq!(F, N + 1, "one frame per link and the tool");
    let joints = core::array::from_fn(|j| TreeJoint::new(chain.joints()[j], j.checked_sub(1)));
    let frames = core::array::from_fn(|k| {
        if k < N {
            let home = Se3::from_parts(Matrix3::identity(), chain.joints()[k].point);
            TreeFrame::new(Some(k), home)
        } else {
            TreeFrame::new(N.checked_sub(1), *chain.home_pose())
        }
    });
    screwgen::PoeTree::new(joints, frames).expect("a valid chain gives a valid tree")
}
