//! The time derivatives and the kinematic Hessians of the Jacobians over the
//! graph, with the joint rates θ̇_j as run-time inputs (like the hybrid
//! Jacobian's tool point), built on the columns [`Kinematics`] already holds
//! so that they share its prefix and suffix products.
//!
//! - d/dt J^s_i = [V_{<i}, J^s_i], V_{<i} = Σ_{k<i} J^s_k θ̇_k;
//! - d/dt J^b_i = [J^b_i, W_{>i}], W_{>i} = Σ_{k>i} J^b_k θ̇_k (on every J^b
//!   route; emit picks the cheapest);
//! - the hybrid Jacobian [J_p; ω] of the tool point:
//!   d/dt J_p,i = Ω_{≤i} × J_p,i + ω_i × P_{>i} and d/dt ω_i = Ω_{<i} × ω_i,
//!   Ω_{≤i} = Σ_{k≤i} ω_k θ̇_k, P_{>i} = Σ_{k>i} J_p,k θ̇_k;
//! - ∂J^s_i/∂θ_k = [J^s_k, J^s_i] for k < i and ∂J^b_i/∂θ_k = [J^b_i, J^b_k]
//!   for k > i, zero otherwise;
//! - the twist-acceleration biases J̇ θ̇ = Σ_i (d/dt J_i) θ̇_i.

use super::graph::{Graph, Node, NodeId};
use super::kinematics::{BodyJacobianRoute, Kinematics};
use super::lie::{Twist, Vector};

/// The input index of θ̇_0: inputs 0..3 are the tool point, θ̇_j is input
/// `FIRST_RATE + j`.
pub const FIRST_RATE: usize = 3;

impl Graph {
    /// θ̇_j, a run-time input.
    pub fn rate(&mut self, joint: usize) -> NodeId {
        self.input(FIRST_RATE + joint)
    }

    /// The Lie bracket [a, b] = [ω_a × v_b + v_a × ω_b; ω_a × ω_b].
    pub fn bracket(&mut self, a: &Twist, b: &Twist) -> Twist {
        let first = self.cross(a.angular, b.linear);
        let second = self.cross(a.linear, b.angular);
        Twist {
            linear: self.add_vectors(first, second),
            angular: self.cross(a.angular, b.angular),
        }
    }

    fn add_twists(&mut self, a: &Twist, b: &Twist) -> Twist {
        Twist {
            linear: self.add_vectors(a.linear, b.linear),
            angular: self.add_vectors(a.angular, b.angular),
        }
    }

    fn scale_twist(&mut self, s: NodeId, a: &Twist) -> Twist {
        Twist {
            linear: self.scale(s, a.linear),
            angular: self.scale(s, a.angular),
        }
    }

    fn zero_twist(&mut self) -> Twist {
        let zero = self.constant_vector([0.0; 3]);
        Twist {
            linear: zero,
            angular: zero,
        }
    }

    /// Whether any of the nodes `outputs` need reads a joint rate.
    pub fn reads_rates(&self, outputs: &[NodeId]) -> bool {
        let live = self.live(outputs.iter().copied());
        (0..self.len()).any(|index| {
            live[index] && matches!(self.node(self.id_at(index)), Node::Input(i) if i >= FIRST_RATE)
        })
    }
}

/// d/dt of Jacobian columns whose column i moves by brackets with the
/// columns before it (`before = true`: [V_{<i}, J_i]) or after it
/// ([J_i, W_{>i}]), and the bias Σ_i (d/dt J_i) θ̇_i.
fn bracket_derivative(graph: &mut Graph, columns: &[Twist], before: bool) -> (Vec<Twist>, Twist) {
    let n = columns.len();
    let mut derivative = vec![None; n];
    let mut sum = graph.zero_twist();
    let mut bias = graph.zero_twist();
    let order: Vec<usize> = match before {
        true => (0..n).collect(),
        false => (0..n).rev().collect(),
    };
    for i in order {
        let column = match before {
            true => graph.bracket(&sum, &columns[i]),
            false => graph.bracket(&columns[i], &sum),
        };
        let rate = graph.rate(i);
        let moved = graph.scale_twist(rate, &column);
        bias = graph.add_twists(&bias, &moved);
        derivative[i] = Some(column);
        let step = graph.scale_twist(rate, &columns[i]);
        sum = graph.add_twists(&sum, &step);
    }
    (derivative.into_iter().flatten().collect(), bias)
}

/// Every derivative of the Jacobians, as graph nodes.
#[derive(Clone, Debug)]
pub struct Derivatives {
    /// The columns of d/dt J^s.
    pub spatial: Vec<Twist>,
    /// J̇^s θ̇.
    pub spatial_bias: Twist,
    /// The columns of d/dt J^b, one set per J^b route (in the order of
    /// [`BODY_ROUTES`]), with J̇^b θ̇.
    pub body: Vec<(Vec<Twist>, Twist)>,
    /// The columns of d/dt of the hybrid Jacobian of the tool point.
    pub hybrid: Vec<Twist>,
    /// The Hessians, for chains of at most [`MAX_HESSIAN_JOINTS`] joints.
    pub hessians: Option<Hessians>,
}

/// ∂J^s/∂θ_k and ∂J^b/∂θ_k for every k.
#[derive(Clone, Debug)]
pub struct Hessians {
    /// ∂J^s/∂θ_k, k by k, column by column.
    pub spatial: Vec<Vec<Twist>>,
    /// ∂J^b/∂θ_k on every J^b route.
    pub body: Vec<Vec<Vec<Twist>>>,
}

/// The longest chain whose Hessians are generated as straight-line code.
///
/// The Hessians have 6 N² entries (N (N − 1) / 2 brackets each), so their
/// unrolled code grows with N² while every other function grows with N: at
/// 100 joints they were three quarters of the expansion (92 000 of 122 000
/// lines) and most of its build time. Beyond this length the trait's
/// default, a loop of the same brackets over the generated J^s (or J^b), is
/// as many operations and compiles in no time. Every real arm is far
/// shorter; 16 leaves room for long serial mechanisms.
pub const MAX_HESSIAN_JOINTS: usize = 16;

/// The J^b routes, in the order [`Derivatives::body`] holds them.
pub const BODY_ROUTES: [BodyJacobianRoute; 3] = [
    BodyJacobianRoute::SuffixProducts,
    BodyJacobianRoute::InverseAdjointOfSpatial,
    BodyJacobianRoute::ToolFrameSuffix,
];

impl Derivatives {
    /// Works out the derivatives from the columns of `kinematics`.
    pub fn build(graph: &mut Graph, kinematics: &Kinematics) -> Self {
        let (spatial, spatial_bias) = bracket_derivative(graph, &kinematics.spatial, true);
        let body_columns = BODY_ROUTES.map(|route| kinematics.body_columns(route).to_vec());
        let body = body_columns
            .iter()
            .map(|columns| bracket_derivative(graph, columns, false))
            .collect();
        let hybrid = hybrid_derivative(graph, &kinematics.hybrid);
        let hessians = (kinematics.spatial.len() <= MAX_HESSIAN_JOINTS).then(|| Hessians {
            spatial: hessian(graph, &kinematics.spatial, |graph, k, i, columns| {
                (k < i).then(|| graph.bracket(&columns[k], &columns[i]))
            }),
            body: body_columns
                .iter()
                .map(|columns| {
                    hessian(graph, columns, |graph, k, i, columns| {
                        (k > i).then(|| graph.bracket(&columns[i], &columns[k]))
                    })
                })
                .collect(),
        });
        Self {
            spatial,
            spatial_bias,
            body,
            hybrid,
            hessians,
        }
    }
}

/// Entry k, column i: `entry(k, i)`, or zero.
fn hessian(
    graph: &mut Graph,
    columns: &[Twist],
    entry: impl Fn(&mut Graph, usize, usize, &[Twist]) -> Option<Twist>,
) -> Vec<Vec<Twist>> {
    let n = columns.len();
    (0..n)
        .map(|k| {
            (0..n)
                .map(|i| entry(graph, k, i, columns).unwrap_or_else(|| graph.zero_twist()))
                .collect()
        })
        .collect()
}

/// d/dt [J_p,i; ω_i] = [Ω_{≤i} × J_p,i + ω_i × P_{>i}; Ω_{<i} × ω_i].
fn hybrid_derivative(graph: &mut Graph, hybrid: &[Twist]) -> Vec<Twist> {
    let n = hybrid.len();
    let zero = graph.constant_vector([0.0; 3]);
    let mut after: Vec<Vector> = vec![zero; n];
    for i in (0..n.saturating_sub(1)).rev() {
        let rate = graph.rate(i + 1);
        let step = graph.scale(rate, hybrid[i + 1].linear);
        after[i] = graph.add_vectors(after[i + 1], step);
    }
    let mut turning = zero;
    hybrid
        .iter()
        .enumerate()
        .map(|(i, column)| {
            let angular = graph.cross(turning, column.angular);
            let rate = graph.rate(i);
            let step = graph.scale(rate, column.angular);
            turning = graph.add_vectors(turning, step);
            let carried = graph.cross(turning, column.linear);
            let swept = graph.cross(column.angular, after[i]);
            Twist {
                linear: graph.add_vectors(carried, swept),
                angular,
            }
        })
        .collect()
}

/// The nodes of a set of columns, column by column.
pub fn column_nodes(twists: &[Twist]) -> Vec<NodeId> {
    twists.iter().flat_map(Twist::entries).collect()
}
