//! Instruction counts of the run-time evaluators, for callgrind (times on a
//! loaded machine mean little; instructions are deterministic):
//!
//! ```sh
//! cargo build --release -p screwgen-robots --features instructions --example evaluator_instructions
//! for what in none chain-fk chain-js chain-jb chain-all tree-poses tree-spatial tree-body tree-all \
//!     dyn-chain-fk dyn-chain-js dyn-chain-jb dyn-tree-poses dyn-tree-spatial dyn-tree-body \
//!     dyn-tree-poses-into dyn-tree-spatial-into dyn-tree-body-into dyn-tree-all-into \
//!     svd damped torques; do
//!   valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     target/release/examples/evaluator_instructions $what 2>&1 | grep "Collected"
//! done
//! ```
//!
//! Each run evaluates `what` on the same 1000 configurations (the Panda's
//! [`PoeChain`] for `chain-*`, the G1's [`PoeTree`] for `tree-*`, the same
//! robots as [`DynChain`] and [`DynTree`] for `dyn-*`, `*-into` into buffers
//! made once); (its count − the
//! count of `none`) / 1000 is the cost of one call. `svd`, `damped` and
//! `torques` are the analysis on the Panda's J^s at θ = 0 (computed once):
//! the decomposition, damped inverse velocity and Jᵀ F.

use std::hint::black_box;

use screwgen::nalgebra::Vector6;
use screwgen::{
    damped_inverse_velocity, joint_torques, Chain, Damping, DynChain, DynTree, JacobianSvd,
    PoeChain, PoeTree, Tree,
};
use screwgen_robots::{Panda, G1};

mod instructions;

fn main() {
    let what = instructions::argument(1, "none");
    let g1_inputs = instructions::inputs::<29>(0);
    let panda_inputs = instructions::inputs::<7>(0);
    let chain: PoeChain<f64, 7> = Panda.to_poe_chain().expect("a valid chain");
    let tree: PoeTree<f64, 29, 5> = G1.to_poe_tree().expect("a valid tree");
    let dyn_chain = DynChain::from(chain);
    let jacobian = chain.spatial_jacobian(&[0.0; 7]);
    let twist = Vector6::new(0.1, -0.2, 0.3, 0.01, 0.02, -0.03);
    let dyn_tree = DynTree::from(tree);
    let mut scratch = dyn_tree.scratch();
    let mut poses = vec![screwgen::Se3::identity(); 5];
    let mut spatial = vec![screwgen::nalgebra::DMatrix::zeros(6, 29); 5];
    let mut body = spatial.clone();
    for (theta, panda) in g1_inputs.iter().zip(&panda_inputs) {
        let theta = black_box(theta);
        let panda = black_box(panda);
        match what.as_str() {
            "none" => {}
            "chain-fk" => drop(black_box(chain.forward_kinematics(panda))),
            "chain-js" => drop(black_box(chain.spatial_jacobian(panda))),
            "chain-jb" => drop(black_box(chain.body_jacobian(panda))),
            "chain-all" => drop(black_box(chain.kinematics(panda))),
            "tree-poses" => drop(black_box(tree.frame_poses(theta))),
            "tree-spatial" => drop(black_box(tree.frame_spatial_jacobians(theta))),
            "tree-body" => drop(black_box(tree.frame_body_jacobians(theta))),
            "tree-all" => drop(black_box(tree.frame_kinematics(theta))),
            "dyn-chain-fk" => drop(black_box(dyn_chain.forward_kinematics(panda))),
            "dyn-chain-js" => drop(black_box(dyn_chain.spatial_jacobian(panda))),
            "dyn-chain-jb" => drop(black_box(dyn_chain.body_jacobian(panda))),
            "dyn-tree-poses" => drop(black_box(dyn_tree.frame_poses(theta))),
            "dyn-tree-spatial" => drop(black_box(dyn_tree.frame_spatial_jacobians(theta))),
            "dyn-tree-body" => drop(black_box(dyn_tree.frame_body_jacobians(theta))),
            "dyn-tree-poses-into" => {
                dyn_tree.frame_poses_into(theta, &mut scratch, &mut poses);
                black_box(&poses);
            }
            "dyn-tree-spatial-into" => {
                dyn_tree.frame_spatial_jacobians_into(theta, &mut scratch, &mut spatial);
                black_box(&spatial);
            }
            "dyn-tree-body-into" => {
                dyn_tree.frame_body_jacobians_into(theta, &mut body);
                black_box(&body);
            }
            "dyn-tree-all-into" => {
                dyn_tree.frame_kinematics_into(
                    theta,
                    &mut scratch,
                    &mut poses,
                    &mut spatial,
                    &mut body,
                );
                black_box((&poses, &spatial, &body));
            }
            "svd" => drop(black_box(JacobianSvd::new(black_box(&jacobian)))),
            "damped" => drop(black_box(damped_inverse_velocity(
                black_box(&jacobian),
                &twist,
                &Damping::default(),
            ))),
            "torques" => drop(black_box(joint_torques(black_box(&jacobian), &twist))),
            other => panic!("unknown `{other}`"),
        }
    }
}
