//! Chains and trees evaluated in SIMD lanes: several configurations per
//! call (`LaneChain`, `LaneTree`, `LanePose`).

pub(crate) mod lane_chain;
pub(crate) mod lane_tree;
