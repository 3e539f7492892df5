//! Stage 3: the kinematics worked out symbolically, with no syn or quote.
//!
//! [`graph`] is the expression graph, [`lie`] the SE(3) algebra over it and
//! [`kinematics`] the product of exponentials and both Jacobians written once
//! over that algebra; [`derivatives`] their time derivatives and Hessians.

pub mod derivatives;
pub mod dynamics;
pub mod graph;
pub mod kinematics;
pub mod lie;
pub mod regressor;
pub mod tree;

pub use derivatives::{column_nodes, Derivatives, MAX_HESSIAN_JOINTS};
pub use dynamics::{input_slot, Dynamics, InputSlot};
pub use graph::{Graph, Node, NodeId, OpCount};
pub use kinematics::{BodyJacobianRoute, Kinematics, PoseRoute};
pub use regressor::Regressor;
pub use tree::{MimicAngle, TreeKinematics};
