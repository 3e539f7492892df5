//! The inertial-parameter regressor of a chain over the graph:
//! τ = Y(θ, θ̇, θ̈, g) π (armature aside), Y N × 10 N.
//!
//! **A body.** In its own frame (the frames of [`super::dynamics`]: frame
//! j at joint j's anchor a_j, the base frame moved there at θ = 0) body j's
//! wrench about a point r of the body is linear in its parameters about r,
//! [m, h, ι] (h = m (c − r), ι the six entries [I_xx, I_xy, I_yy, I_xz,
//! I_yz, I_zz] of the inertia about r):
//!
//! ```text
//! f = m a_r + ẇ × h + w × (w × h)
//! n = h × a_r + I ẇ + w × (I w)          (f; n) = K_j [m, h, ι], K_j 6 × 10
//! ```
//!
//! with w_j, ẇ_j from the outward Newton–Euler pass of the dynamics
//! (gravity as the base's acceleration) and a_r the acceleration of r.
//!
//! **Base parameters.** π_j = [m, m c, ι_O] is in the base frame at θ = 0,
//! the inertia about the base origin. Frame j at θ = 0 is the base frame
//! moved to a_j, so about body j's point r_j = −a_j (in frame j; the point
//! that was at the base origin at θ = 0) its parameters are π_j itself: the
//! constant local-from-base map is folded by taking that point as the
//! reference, K_j(w, ẇ, a_r) with a_r = a + ẇ × r_j + w × (w × r_j), the
//! acceleration of the point. (Folding the 10 × 10 map into K_j instead,
//! K_j T_j, costs more: 1264 flops against 1081 for the UR5's Y.)
//!
//! **Joints.** Joint i carries body j ≥ i: its share is s_{ij} · (f; n),
//! s_{ij} = (σ, ρ) joint i's unit twist seen from frame j with its linear
//! part at r_j. Frame j moved to r_j, frame j′, is the base frame itself at
//! θ = 0; there joint j's twist is the constant (u_j + a_j × ω_j, ω_j), and
//! frame j′ hangs on frame (j−1)′ at (R_j, t_j), t_j = (I − R_j) a_j + d_j
//! (zero for a revolute axis through the base origin, whatever its anchor),
//! so the twists move outwards already at the bodies' points:
//!
//! ```text
//! ρ ← R_jᵀ ρ,   σ ← R_jᵀ (σ + ρ × t_j)
//! Y[i, 10 j + k] = (σ, ρ) · K_j[:, k]   (j ≥ i; zero for j < i)
//! ```
//!
//! One 6-vector per pair moves outwards (N (N − 1) / 2 moves), instead of
//! ten wrench columns per pair inwards.
//!
//! **Order.** The graph is built body by body: body j's motion, the twists
//! moved into frame j, K_j, then body j's ten columns (rows i ≤ j), so that
//! the emitted code (which writes each entry of Y as soon as it is
//! computed, `emit::storing_body`) keeps only body j's K_j and the
//! N twists live, not every body's K until the end (the Panda's Y, built
//! joint by joint, held ~490 values: 5.4× the sin/cos floor against 3.9×).

use super::dynamics::{input_index, links, outward, point_inertia, BodyMotion, InputSlot, Motion};
use super::graph::{Graph, NodeId};
use super::kinematics::{joint_nodes, lower_term, Lowering};
use super::lie::{Matrix, Vector};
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
        // Each joint's anchor a_j and displacement d_j.
        let points: Vec<(Vector, Option<Vector>)> = joint_nodes(graph, chain, &lowering.parameters)
            .iter()
            .map(|joint| (lowering.point(graph, &joint.anchor), joint.displacement))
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
        // Body by body, outwards: the joints' unit twists (σ, ρ) so far move
        // into frame j′, joint j's starts there, and body j's ten columns are
        // finished at once (so each K_j and each moved twist lives briefly).
        let zero = graph.zero();
        let mut torques = vec![zero; n * 10 * n];
        let mut twists: Vec<(Vector, Vector)> = Vec::with_capacity(n);
        outward(graph, &links, &motion, |graph, link, body| {
            let j = twists.len();
            let (anchor, displacement) = points[j];
            if j > 0 {
                move_twists(graph, &mut twists, &link.rotation, anchor, displacement);
            }
            let moment = graph.cross(anchor, link.axis);
            let sigma = match link.slide {
                Some(slide) => graph.add_vectors(slide, moment),
                None => moment,
            };
            twists.push((sigma, link.axis));
            // K_j about body j's point r_j = −a_j (frame j′'s origin).
            let origin = anchor.map(|x| graph.neg(x));
            let block = body_columns(graph, body, origin);
            for (i, &(sigma, rho)) in twists.iter().enumerate() {
                for (k, column) in block.iter().enumerate() {
                    let push = graph.dot(sigma, column.force);
                    let turn = graph.dot(rho, column.moment);
                    torques[(10 * j + k) * n + i] = graph.add(push, turn);
                }
            }
        });
        let parameters = base_parameters(graph, chain, &lowering);
        Self {
            torques,
            parameters,
        }
    }
}

/// The twists (σ, ρ) of the joints before j, at frame (j−1)′, moved into
/// frame j′, which hangs at (R_j, t_j), t_j = (I − R_j) a_j + d_j:
/// ρ ← R_jᵀ ρ, σ ← R_jᵀ (σ + ρ × t_j).
fn move_twists(
    graph: &mut Graph,
    twists: &mut [(Vector, Vector)],
    rotation: &Matrix,
    anchor: Vector,
    displacement: Option<Vector>,
) {
    let turned = graph.mat_vec(rotation, anchor);
    let mut shift = graph.sub_vectors(anchor, turned);
    if let Some(d) = displacement {
        shift = graph.add_vectors(shift, d);
    }
    for (sigma, rho) in twists {
        let lever = graph.cross(*rho, shift);
        let moved = graph.add_vectors(*sigma, lever);
        *sigma = graph.mat_t_vec(rotation, moved);
        *rho = graph.mat_t_vec(rotation, *rho);
    }
}

/// π: each body's [m, m c, ι_O] in the base frame at θ = 0 (ι_O the
/// inertia about the base origin: about the center of mass plus the
/// point-mass term).
fn base_parameters(graph: &mut Graph, chain: &Chain, lowering: &Lowering) -> Vec<NodeId> {
    chain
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
        .collect()
}

/// K_j: the wrench about the body's point r = `origin` (frame j) of each
/// of its parameters about r, [m, h_x, h_y, h_z, ι], at unit value (the
/// module's docs).
fn body_columns(graph: &mut Graph, body: &BodyMotion, origin: Vector) -> [Wrench; 10] {
    let (w, dw) = (body.angular, body.angular_acceleration);
    // The acceleration of the body's point at r = `origin` (frame j).
    let tangential = graph.cross(dw, origin);
    let w_r = graph.cross(w, origin);
    let centripetal = graph.cross(w, w_r);
    let a = graph.add_vectors(body.linear_acceleration, tangential);
    let a = graph.add_vectors(a, centripetal);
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

#[cfg(test)]
// `#[path]`: the tests in a file beside this one, as a child module (they
// read its private items).
#[path = "regressor_tests.rs"]
mod tests;
