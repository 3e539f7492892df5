//! The inertial-parameter regressor of a chain over the graph:
//! τ = Y(θ, θ̇, θ̈, g) π (armature aside), Y N × 10 N.
//!
//! **Local parameters.** In its own frame (the frames of
//! [`super::dynamics`]: frame j at joint j's anchor a_j, the base frame
//! moved there at θ = 0) body j's wrench about the frame's origin is linear
//! in its local parameters λ_j = [m, h, ι] (h = m (c − a_j), ι the six
//! entries [I_xx, I_xy, I_yy, I_xz, I_yz, I_zz] of the inertia about a_j):
//!
//! ```text
//! f = m a + ẇ × h + w × (w × h)
//! n = h × a + I ẇ + w × (I w)          (f; n) = K_j λ_j, K_j 6 × 10
//! ```
//!
//! with w_j, ẇ_j, a_j the outward Newton–Euler pass of the dynamics
//! (gravity as the base's acceleration).
//!
//! **Base parameters.** π_j = [m, m c, ι_O] is in the base frame at θ = 0,
//! the inertia about the base origin; λ_j = T_j π_j with the constant
//! (or field-dependent) 10 × 10 map of a = a_j:
//!
//! ```text
//! h_local = h − m a
//! I_a = I_O + (m |a|² − 2 a · h) 1 − m a aᵀ + a hᵀ + h aᵀ
//! ```
//!
//! so body j's wrench is (K_j T_j) π_j, the product folded in the graph
//! (zeros and ones of T_j vanish; T_j = 1 where a_j = 0).
//!
//! **Joints.** Joint i carries body j ≥ i: its share is s_{ij} · (f; n),
//! s_{ij} = (σ, ρ) joint i's unit twist seen from frame j (its point of
//! application frame j's origin). It starts as (u_i, ω_i) in frame i and
//! moves outwards like the bodies' velocities:
//!
//! ```text
//! ρ ← R_jᵀ ρ,   σ ← R_jᵀ (σ + ρ × p_j)
//! Y[i, 10 j + k] = s_{ij} · (K_j T_j)[:, k]   (j ≥ i; zero for j < i)
//! ```
//!
//! One 6-vector per pair moves outwards (N (N − 1) / 2 moves), instead of
//! ten wrench columns per pair inwards.

use super::dynamics::{input_index, links, outward, point_inertia, BodyMotion, InputSlot, Motion};
use super::graph::{Graph, NodeId};
use super::kinematics::{joint_nodes, lower_term, Lowering};
use super::lie::Vector;
use crate::model::Chain;

/// The index pairs (row, column) of ι = [I_xx, I_xy, I_yy, I_xz, I_yz, I_zz].
pub const INERTIA_ENTRIES: [(usize, usize); 6] = [(0, 0), (0, 1), (1, 1), (0, 2), (1, 2), (2, 2)];

/// The regressor of a chain, as graph nodes.
#[derive(Clone, Debug)]
pub struct Regressor {
    /// Y by columns (N × 10 N, column-major): the ten columns of body 1,
    /// then body 2, …
    pub torques: Vec<NodeId>,
    /// π, 10 N: each body's [m, m c, ι_O] in the base frame at θ = 0.
    pub parameters: Vec<NodeId>,
}

/// A wrench (f; n) about a frame's origin.
#[derive(Clone, Copy)]
struct Wrench {
    force: Vector,
    moment: Vector,
}

impl Regressor {
    /// Works out the regressor of `chain` in `graph`.
    pub fn build(graph: &mut Graph, chain: &Chain) -> Self {
        let n = chain.dof();
        let links = links(graph, chain);
        let lowering = Lowering::new(graph, chain);
        let anchors: Vec<Vector> = joint_nodes(graph, chain, &lowering.parameters)
            .iter()
            .map(|joint| lowering.point(graph, &joint.anchor))
            .collect();
        let input = |graph: &mut Graph, slot| graph.input(input_index(slot, n));
        let rates: Vec<NodeId> = (0..n).map(|j| input(graph, InputSlot::Rate(j))).collect();
        let accelerations: Vec<NodeId> = (0..n)
            .map(|j| input(graph, InputSlot::Acceleration(j)))
            .collect();
        let gravity = [0, 1, 2].map(|k| input(graph, InputSlot::Gravity(k)));
        let motion = Motion {
            rates: &rates,
            accelerations: &accelerations,
            base_acceleration: gravity.map(|g| graph.neg(g)),
        };
        // K_j T_j of each body, in its frame.
        let mut blocks: Vec<[Wrench; 10]> = Vec::with_capacity(n);
        outward(graph, &links, &motion, |graph, _, body| {
            let local = body_columns(graph, body);
            let anchor = anchors[blocks.len()];
            blocks.push(base_columns(graph, &local, anchor));
        });
        let zero = graph.zero();
        let mut torques = vec![zero; n * 10 * n];
        for (i, link) in links.iter().enumerate() {
            // Joint i's unit twist, in frame i, then outwards.
            let mut sigma = link
                .slide
                .unwrap_or_else(|| graph.constant_vector([0.0; 3]));
            let mut rho = link.axis;
            for j in i..n {
                if j > i {
                    let next = &links[j];
                    let lever = graph.cross(rho, next.offset);
                    let moved = graph.add_vectors(sigma, lever);
                    sigma = graph.mat_t_vec(&next.rotation, moved);
                    rho = graph.mat_t_vec(&next.rotation, rho);
                }
                for (k, column) in blocks[j].iter().enumerate() {
                    let push = graph.dot(sigma, column.force);
                    let turn = graph.dot(rho, column.moment);
                    torques[(10 * j + k) * n + i] = graph.add(push, turn);
                }
            }
        }
        let parameters = chain
            .joints
            .iter()
            .flat_map(|joint| {
                let body = &joint.body;
                let mass = lower_term(graph, &lowering.parameters, &body.mass);
                let center = lowering.point(graph, &body.center_of_mass);
                let moment = graph.scale(mass, center);
                let shift = point_inertia(graph, mass, center);
                let mut pi = vec![mass];
                pi.extend(moment);
                pi.extend(INERTIA_ENTRIES.map(|(r, c)| {
                    let about_com = lower_term(graph, &lowering.parameters, &body.inertia[r][c]);
                    graph.add(about_com, shift[r][c])
                }));
                pi
            })
            .collect();
        Self {
            torques,
            parameters,
        }
    }
}

/// K_j: the wrench of each local parameter [m, h_x, h_y, h_z, ι] at unit
/// value (the module's docs).
fn body_columns(graph: &mut Graph, body: &BodyMotion) -> [Wrench; 10] {
    let (w, dw, a) = (
        body.angular,
        body.angular_acceleration,
        body.linear_acceleration,
    );
    let zero = graph.constant_vector([0.0; 3]);
    let unit = |graph: &mut Graph, k: usize| {
        let mut e = [0.0; 3];
        e[k] = 1.0;
        graph.constant_vector(e)
    };
    let mut columns = [Wrench {
        force: zero,
        moment: zero,
    }; 10];
    columns[0] = Wrench {
        force: a,
        moment: zero,
    };
    for k in 0..3 {
        let h = unit(graph, k);
        let dw_h = graph.cross(dw, h);
        let w_h = graph.cross(w, h);
        let w_w_h = graph.cross(w, w_h);
        columns[1 + k] = Wrench {
            force: graph.add_vectors(dw_h, w_w_h),
            moment: graph.cross(h, a),
        };
    }
    for (e, &(r, c)) in INERTIA_ENTRIES.iter().enumerate() {
        // I x for the unit symmetric I of entry (r, c).
        let apply = |graph: &mut Graph, x: Vector| {
            let mut out = [graph.zero(); 3];
            out[r] = x[c];
            out[c] = x[r];
            out
        };
        let i_dw = apply(graph, dw);
        let i_w = apply(graph, w);
        let gyroscopic = graph.cross(w, i_w);
        columns[4 + e] = Wrench {
            force: zero,
            moment: graph.add_vectors(i_dw, gyroscopic),
        };
    }
    columns
}

/// K_j T_j: the local columns recombined for the base-frame parameters of
/// a body whose frame sits at `a` at θ = 0 (the module's docs).
fn base_columns(graph: &mut Graph, local: &[Wrench; 10], a: Vector) -> [Wrench; 10] {
    // T as the sum over its nonzero entries: local[row] gains into base[column].
    let mut base = *local;
    let gain =
        |graph: &mut Graph, base: &mut [Wrench; 10], column: usize, row: usize, t: NodeId| {
            let force = graph.scale(t, local[row].force);
            let moment = graph.scale(t, local[row].moment);
            base[column] = Wrench {
                force: graph.add_vectors(base[column].force, force),
                moment: graph.add_vectors(base[column].moment, moment),
            };
        };
    let squares = a.map(|x| graph.mul(x, x));
    for (k, &a_k) in a.iter().enumerate() {
        // h_local = h − m a.
        let minus = graph.neg(a_k);
        gain(graph, &mut base, 0, 1 + k, minus);
    }
    for (e, &(r, c)) in INERTIA_ENTRIES.iter().enumerate() {
        let row = 4 + e;
        if r == c {
            // (m |a|² − 2 a · h) − m a_r² + 2 a_r h_r.
            let (p, q) = ((r + 1) % 3, (r + 2) % 3);
            let others = graph.add(squares[p], squares[q]);
            gain(graph, &mut base, 0, row, others);
            let two = graph.constant(2.0);
            for k in [p, q] {
                let twice = graph.mul(two, a[k]);
                let minus = graph.neg(twice);
                gain(graph, &mut base, 1 + k, row, minus);
            }
        } else {
            // −m a_r a_c + a_r h_c + a_c h_r.
            let product = graph.mul(a[r], a[c]);
            let minus = graph.neg(product);
            gain(graph, &mut base, 0, row, minus);
            gain(graph, &mut base, 1 + c, row, a[r]);
            gain(graph, &mut base, 1 + r, row, a[c]);
        }
    }
    base
}

#[cfg(test)]
#[path = "regressor_tests.rs"]
mod tests;
