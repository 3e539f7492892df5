//! The rigid-body dynamics of a chain over the graph: inverse dynamics
//! (recursive Newton–Euler), the mass matrix (composite rigid bodies),
//! gravity and bias torques, and forward dynamics (an LDLᵀ of M).
//!
//! **Frames.** Frame i sits at joint i's anchor a_i (a point on its axis,
//! chosen as the kinematics chooses it) and turns with body i: at θ = 0 it is
//! the base frame moved to a_i. From frame i to frame i−1 a point moves as
//! x_{i−1} = R_i x_i + p_i with R_i = exp(ω̂_i θ_i) (I for a prismatic joint)
//! and p_i = a_i − a_{i−1} + d_i (a_0 = 0; d_i the helical or prismatic
//! displacement). In its own frame every body is what it was at θ = 0: its
//! mass m_i, first moment h_i = m_i (c_i − a_i), inertia about the frame's
//! origin I_i = I_c + m_i (|r|² 1 − r rᵀ) with r = c_i − a_i, joint axis ω_i
//! and slide u_i (v_i prismatic, h ω_i helical), all constants (or fields)
//! folded at compile time: no inertia is rotated at run time, and the zeros
//! of axis-aligned joints vanish from the graph.
//!
//! **Newton–Euler.** Forward, from the base (w_0 = ẇ_0 = 0, the base's
//! linear acceleration a_0 = −g), with w̃ = R_iᵀ w_{i−1}:
//!
//! ```text
//! w_i = w̃ + ω_i θ̇_i
//! ẇ_i = R_iᵀ ẇ_{i−1} + ω_i θ̈_i + w̃ × ω_i θ̇_i
//! a_i = R_iᵀ (a_{i−1} + ẇ_{i−1} × p_i + w_{i−1} × (w_{i−1} × p_i)) + 2 w̃ × u_i θ̇_i + u_i θ̈_i
//! ```
//!
//! Each body's wrench about its origin is f_i = m_i a_i + ẇ_i × h_i +
//! w_i × (w_i × h_i), n_i = I_i ẇ_i + w_i × (I_i w_i) + h_i × a_i; backward,
//!
//! ```text
//! F_i = f_i + R_{i+1} F_{i+1}
//! N_i = n_i + R_{i+1} N_{i+1} + p_{i+1} × R_{i+1} F_{i+1}
//! τ_i = ω_i · N_i + u_i · F_i + armature_i θ̈_i
//! ```
//!
//! **Gravity.** With θ̇ = θ̈ = 0 only the composite masses M_i and first
//! moments H_i (about origin i, in frame i) remain:
//!
//! ```text
//! H_i = h_i + R_{i+1} H_{i+1} + M_{i+1} p_{i+1},   γ_i = R_iᵀ γ_{i−1} (γ_0 = g)
//! τ_i = −ω_i · (H_i × γ_i) − M_i u_i · γ_i
//! ```
//!
//! **Mass matrix.** The composite inertias (M_i, H_i, J_i) about origin i
//! in frame i (J_i = I_i + R J_{i+1} Rᵀ shifted by p_{i+1}, parallel-axis
//! theorem); column i is the spatial force (F, N) = (M_i u_i + ω_i × H_i,
//! J_i ω_i + H_i × u_i) carried down the chain, M_ji = ω_j · N + u_j · F
//! in frame j; symmetric, armature on the diagonal.
//!
//! **Forward dynamics.** M = L D Lᵀ (L unit lower triangular, from joint 1),
//! then θ̈ = L⁻ᵀ D⁻¹ L⁻¹ (τ − bias): one division per pivot. A pivot d_j
//! at or below 4 N ε max_i M_ii (ε the scalar's machine epsilon, the
//! run-time Cholesky's rule) means M is singular there; the emitted code
//! checks the pivots in order.

use super::derivatives::FIRST_RATE;
use super::graph::{Graph, NodeId};
use super::kinematics::{joint_nodes, JointNodes, Lowering, TwistKind};
use super::lie::{Matrix, Vector};
use crate::model::{zero_vector, Chain, ScalarType, Term};

/// Which run-time input an `Input` node of a dynamics function is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputSlot {
    /// The kinematics' tool point, component k.
    Point(usize),
    /// θ̇_j.
    Rate(usize),
    /// θ̈_j.
    Acceleration(usize),
    /// The acceleration of gravity, component k (base frame).
    Gravity(usize),
    /// τ_j.
    Torque(usize),
}

/// The meaning of input `index` in a chain of `dof` joints: the tool point,
/// then θ̇, θ̈, gravity and τ.
pub fn input_slot(index: usize, dof: usize) -> InputSlot {
    let Some(after) = index.checked_sub(FIRST_RATE) else {
        return InputSlot::Point(index);
    };
    match after {
        j if j < dof => InputSlot::Rate(j),
        j if j < 2 * dof => InputSlot::Acceleration(j - dof),
        k if k < 2 * dof + 3 => InputSlot::Gravity(k - 2 * dof),
        j => InputSlot::Torque(j - 2 * dof - 3),
    }
}

/// The input index of `slot` in a chain of `dof` joints.
pub fn input_index(slot: InputSlot, dof: usize) -> usize {
    match slot {
        InputSlot::Point(k) => k,
        InputSlot::Rate(j) => FIRST_RATE + j,
        InputSlot::Acceleration(j) => FIRST_RATE + dof + j,
        InputSlot::Gravity(k) => FIRST_RATE + 2 * dof + k,
        InputSlot::Torque(j) => FIRST_RATE + 2 * dof + 3 + j,
    }
}

/// Every dynamics output of a chain, as graph nodes.
#[derive(Clone, Debug)]
pub struct Dynamics {
    /// τ by Newton–Euler with gravity as the base's acceleration.
    pub inverse: Vec<NodeId>,
    /// τ by Newton–Euler without gravity, plus the gravity torques of the
    /// composite first moments (the same value; [`Dynamics::build`] keeps
    /// both, the emitter the cheaper).
    pub inverse_split: Vec<NodeId>,
    /// M by rows, N × N, symmetric.
    pub mass_matrix: Vec<NodeId>,
    /// g(θ).
    pub gravity: Vec<NodeId>,
    /// C(θ, θ̇) θ̇ + g(θ), gravity as the base's acceleration.
    pub bias: Vec<NodeId>,
    /// The same, gravity from the composite first moments.
    pub bias_split: Vec<NodeId>,
    /// The pivots d_j of M = L D Lᵀ and θ̈ (with the cheaper bias).
    pub forward: Forward,
}

/// Forward dynamics as nodes: valid where every pivot exceeds the tolerance.
#[derive(Clone, Debug)]
pub struct Forward {
    /// d_1, …, d_N.
    pub pivots: Vec<NodeId>,
    /// M_11, …, M_NN: a pivot at or below [`Forward::tolerance_factor`]
    /// times the largest is singular.
    pub diagonal: Vec<NodeId>,
    /// 4 N ε.
    pub tolerance_factor: f64,
    /// θ̈ = M⁻¹ (τ − bias).
    pub acceleration: Vec<NodeId>,
}

/// One body in its frame, and how its frame hangs on the previous one.
pub(super) struct Link {
    /// R_i (frame i to frame i−1).
    pub(super) rotation: Matrix,
    /// p_i, the origin of frame i in frame i−1.
    pub(super) offset: Vector,
    /// ω_i (zero for a prismatic joint).
    pub(super) axis: Vector,
    /// u_i: the joint's translation per unit θ (v or h ω), if any.
    pub(super) slide: Option<Vector>,
    /// m_i.
    mass: NodeId,
    /// h_i = m_i (c_i − a_i).
    moment: Vector,
    /// I_i about the frame's origin, symmetric.
    inertia: Matrix,
    /// The joint's armature.
    armature: NodeId,
}

/// The run-time inputs of a Newton–Euler pass.
pub(super) struct Motion<'a> {
    pub(super) rates: &'a [NodeId],
    pub(super) accelerations: &'a [NodeId],
    /// a_0: −g, or zero.
    pub(super) base_acceleration: Vector,
}

/// A body's motion in its own frame: w_i, ẇ_i and a_i (its origin's
/// linear acceleration, gravity included as the base's).
pub(super) struct BodyMotion {
    pub(super) angular: Vector,
    pub(super) angular_acceleration: Vector,
    pub(super) linear_acceleration: Vector,
}

impl Dynamics {
    /// Works out the dynamics of `chain` in `graph`.
    pub fn build(graph: &mut Graph, chain: &Chain) -> Self {
        let n = chain.dof();
        let links = links(graph, chain);
        let input = |graph: &mut Graph, slot| graph.input(input_index(slot, n));
        let rates: Vec<NodeId> = (0..n).map(|j| input(graph, InputSlot::Rate(j))).collect();
        let accelerations: Vec<NodeId> = (0..n)
            .map(|j| input(graph, InputSlot::Acceleration(j)))
            .collect();
        let gravity_vector = [0, 1, 2].map(|k| input(graph, InputSlot::Gravity(k)));
        let torques: Vec<NodeId> = (0..n).map(|j| input(graph, InputSlot::Torque(j))).collect();
        let zeros = vec![graph.zero(); n];
        let minus_gravity = gravity_vector.map(|g| graph.neg(g));
        let zero_vector = graph.constant_vector([0.0; 3]);

        let gravity = gravity_torques(graph, &links, gravity_vector);
        let with_gravity = |graph: &mut Graph, accelerations: &[NodeId]| {
            let motion = Motion {
                rates: &rates,
                accelerations,
                base_acceleration: minus_gravity,
            };
            newton_euler(graph, &links, &motion)
        };
        let inverse = with_gravity(graph, &accelerations);
        let bias = with_gravity(graph, &zeros);
        let split = |graph: &mut Graph, accelerations: &[NodeId]| {
            let motion = Motion {
                rates: &rates,
                accelerations,
                base_acceleration: zero_vector,
            };
            let moving = newton_euler(graph, &links, &motion);
            (0..n)
                .map(|i| graph.add(moving[i], gravity[i]))
                .collect::<Vec<_>>()
        };
        let inverse_split = split(graph, &accelerations);
        let bias_split = split(graph, &zeros);
        let mass_matrix = mass_matrix(graph, &links);
        let cost = |graph: &Graph, outputs: &[NodeId]| {
            let mut all = outputs.to_vec();
            all.extend(&mass_matrix);
            graph.cost(&graph.live(all)).flops()
        };
        let cheaper_bias = match cost(graph, &bias_split) < cost(graph, &bias) {
            true => bias_split.clone(),
            false => bias.clone(),
        };
        let forward = forward_dynamics(graph, chain.scalar, &mass_matrix, &cheaper_bias, &torques);
        Self {
            inverse,
            inverse_split,
            mass_matrix,
            gravity,
            bias,
            bias_split,
            forward,
        }
    }
}

fn lower(graph: &mut Graph, lowering: &Lowering, term: &Term) -> NodeId {
    super::kinematics::lower_term(graph, &lowering.parameters, term)
}

/// Each body in its frame (see the module's docs).
pub(super) fn links(graph: &mut Graph, chain: &Chain) -> Vec<Link> {
    let lowering = Lowering::new(graph, chain);
    let joints: Vec<JointNodes> = joint_nodes(graph, chain, &lowering.parameters);
    let mut previous_anchor = zero_vector();
    let mut links = Vec::with_capacity(joints.len());
    for (joint, model) in joints.iter().zip(&chain.joints) {
        let mut offset = lowering.link(graph, &joint.anchor, &previous_anchor);
        if let Some(d) = joint.displacement {
            offset = graph.add_vectors(offset, d);
        }
        previous_anchor = joint.anchor.clone();
        let slide = match joint.kind {
            TwistKind::Revolute => None,
            TwistKind::Prismatic(direction) => Some(direction),
            TwistKind::Helical(pitch) => Some(graph.scale(pitch, joint.axis)),
        };
        let body = &model.body;
        let mass = lower(graph, &lowering, &body.mass);
        let lever = lowering.link(graph, &body.center_of_mass, &joint.anchor);
        let moment = graph.scale(mass, lever);
        let about_com = body
            .inertia
            .clone()
            .map(|row| row.map(|entry| lower(graph, &lowering, &entry)));
        // I about the origin = I_c + m (|r|² 1 − r rᵀ), symmetric by construction.
        let shift = point_inertia(graph, mass, lever);
        let inertia = symmetric(|i, j| {
            let c = about_com[i][j];
            graph.add(c, shift[i][j])
        });
        links.push(Link {
            rotation: joint.rotation,
            offset,
            axis: joint.axis,
            slide,
            mass,
            moment,
            inertia,
            armature: lower(graph, &lowering, &body.armature),
        });
    }
    links
}

/// A symmetric matrix from its upper triangle (`entry(i, j)`, i ≤ j).
#[allow(clippy::needless_range_loop)]
pub(super) fn symmetric(mut entry: impl FnMut(usize, usize) -> NodeId) -> Matrix {
    let mut m = [[None; 3]; 3];
    for i in 0..3 {
        for j in i..3 {
            let value = entry(i, j);
            m[i][j] = Some(value);
            m[j][i] = Some(value);
        }
    }
    m.map(|row| row.map(|entry| entry.expect("filled")))
}

/// m (|r|² 1 − r rᵀ): the inertia of a point mass m at r about the origin.
pub(super) fn point_inertia(graph: &mut Graph, mass: NodeId, r: Vector) -> Matrix {
    let squares = r.map(|x| graph.mul(x, x));
    symmetric(|i, j| {
        let entry = if i == j {
            let (a, b) = ((i + 1) % 3, (i + 2) % 3);
            graph.add(squares[a], squares[b])
        } else {
            let product = graph.mul(r[i], r[j]);
            graph.neg(product)
        };
        graph.mul(mass, entry)
    })
}

/// A symmetric S: S v.
fn sym_vec(graph: &mut Graph, s: &Matrix, v: Vector) -> Vector {
    graph.mat_vec(s, v)
}

/// R S Rᵀ for a symmetric S, its upper triangle computed once.
fn congruence(graph: &mut Graph, r: &Matrix, s: &Matrix) -> Matrix {
    let rs = graph.mat_mat(r, s);
    symmetric(|i, j| graph.dot(rs[i], r[j]))
}

/// ω · N + u · F: a joint's share of a wrench (F, N) about its frame's origin.
fn project(graph: &mut Graph, link: &Link, force: Vector, moment: Vector) -> NodeId {
    let mut value = graph.dot(link.axis, moment);
    if let Some(slide) = link.slide {
        let push = graph.dot(slide, force);
        value = graph.add(value, push);
    }
    value
}

/// The outward pass of Newton–Euler (the module's docs): each body's
/// motion in its frame, handed to `each` in order as soon as it is known.
pub(super) fn outward(
    graph: &mut Graph,
    links: &[Link],
    motion: &Motion,
    mut each: impl FnMut(&mut Graph, &Link, &BodyMotion),
) {
    let zero = graph.constant_vector([0.0; 3]);
    let (mut w, mut dw, mut a) = (zero, zero, motion.base_acceleration);
    for (i, link) in links.iter().enumerate() {
        let (rate, acceleration) = (motion.rates[i], motion.accelerations[i]);
        // The acceleration of origin i, in frame i−1, then in frame i.
        let p = link.offset;
        let tangential = graph.cross(dw, p);
        let w_p = graph.cross(w, p);
        let centripetal = graph.cross(w, w_p);
        let at_origin = graph.add_vectors(a, tangential);
        let at_origin = graph.add_vectors(at_origin, centripetal);
        let mut linear = graph.mat_t_vec(&link.rotation, at_origin);
        let carried = graph.mat_t_vec(&link.rotation, w);
        let turned = graph.mat_t_vec(&link.rotation, dw);
        let spin = graph.scale(rate, link.axis);
        let new_w = graph.add_vectors(carried, spin);
        let coriolis = graph.cross(carried, spin);
        let driven = graph.scale(acceleration, link.axis);
        let new_dw = graph.add_vectors(turned, driven);
        let new_dw = graph.add_vectors(new_dw, coriolis);
        if let Some(slide) = link.slide {
            let velocity = graph.scale(rate, slide);
            let coriolis = graph.cross(carried, velocity);
            let two = graph.constant(2.0);
            let coriolis = graph.scale(two, coriolis);
            let driven = graph.scale(acceleration, slide);
            linear = graph.add_vectors(linear, coriolis);
            linear = graph.add_vectors(linear, driven);
        }
        (w, dw, a) = (new_w, new_dw, linear);
        let body = BodyMotion {
            angular: w,
            angular_acceleration: dw,
            linear_acceleration: a,
        };
        each(graph, link, &body);
    }
}

/// τ by Newton–Euler (the module's docs), armature included.
fn newton_euler(graph: &mut Graph, links: &[Link], motion: &Motion) -> Vec<NodeId> {
    let n = links.len();
    let mut wrenches = Vec::with_capacity(n);
    outward(graph, links, motion, |graph, link, body| {
        let (w, dw, a) = (
            body.angular,
            body.angular_acceleration,
            body.linear_acceleration,
        );
        // The body's wrench about its origin.
        let ma = graph.scale(link.mass, a);
        let dw_h = graph.cross(dw, link.moment);
        let w_h = graph.cross(w, link.moment);
        let w_w_h = graph.cross(w, w_h);
        let force = graph.add_vectors(ma, dw_h);
        let force = graph.add_vectors(force, w_w_h);
        let i_dw = sym_vec(graph, &link.inertia, dw);
        let i_w = sym_vec(graph, &link.inertia, w);
        let gyroscopic = graph.cross(w, i_w);
        let h_a = graph.cross(link.moment, a);
        let moment = graph.add_vectors(i_dw, gyroscopic);
        let moment = graph.add_vectors(moment, h_a);
        wrenches.push((force, moment));
    });
    let zero = graph.constant_vector([0.0; 3]);
    let mut torques = vec![graph.zero(); n];
    let (mut force, mut moment) = (zero, zero);
    for i in (0..n).rev() {
        let link = &links[i];
        if let Some(next) = links.get(i + 1) {
            let f = graph.mat_vec(&next.rotation, force);
            let m = graph.mat_vec(&next.rotation, moment);
            let lever = graph.cross(next.offset, f);
            force = f;
            moment = graph.add_vectors(m, lever);
        }
        force = graph.add_vectors(wrenches[i].0, force);
        moment = graph.add_vectors(wrenches[i].1, moment);
        let mut tau = project(graph, link, force, moment);
        let rotor = graph.mul(link.armature, motion.accelerations[i]);
        tau = graph.add(tau, rotor);
        torques[i] = tau;
    }
    torques
}

/// g(θ) from the composite masses and first moments (the module's docs).
fn gravity_torques(graph: &mut Graph, links: &[Link], gravity: Vector) -> Vec<NodeId> {
    let n = links.len();
    let mut directions = Vec::with_capacity(n);
    let mut gamma = gravity;
    for link in links {
        gamma = graph.mat_t_vec(&link.rotation, gamma);
        directions.push(gamma);
    }
    let mut torques = vec![graph.zero(); n];
    let zero = graph.zero();
    let (mut mass, mut moment) = (zero, graph.constant_vector([0.0; 3]));
    for i in (0..n).rev() {
        let link = &links[i];
        if let Some(next) = links.get(i + 1) {
            let turned = graph.mat_vec(&next.rotation, moment);
            let carried = graph.scale(mass, next.offset);
            moment = graph.add_vectors(turned, carried);
        }
        mass = graph.add(mass, link.mass);
        moment = graph.add_vectors(link.moment, moment);
        let torque = graph.cross(moment, directions[i]);
        let force = graph.scale(mass, directions[i]);
        let held = project(graph, link, force, torque);
        torques[i] = graph.neg(held);
    }
    torques
}

/// M by composite rigid bodies (the module's docs), by rows.
fn mass_matrix(graph: &mut Graph, links: &[Link]) -> Vec<NodeId> {
    let n = links.len();
    let mut m = vec![graph.zero(); n * n];
    let zero = graph.zero();
    let (mut mass, mut moment) = (zero, graph.constant_vector([0.0; 3]));
    let mut inertia = [[zero; 3]; 3];
    for i in (0..n).rev() {
        let link = &links[i];
        if let Some(next) = links.get(i + 1) {
            // The composite of i + 1 seen from frame i: turned, then shifted by p.
            let turned_moment = graph.mat_vec(&next.rotation, moment);
            let turned = congruence(graph, &next.rotation, &inertia);
            let p = next.offset;
            let shift = point_inertia(graph, mass, p);
            let p_h = graph.dot(p, turned_moment);
            let two_p_h = {
                let two = graph.constant(2.0);
                graph.mul(two, p_h)
            };
            inertia = symmetric(|r, c| {
                let mut entry = graph.add(turned[r][c], shift[r][c]);
                let cross_terms = {
                    let a = graph.mul(p[r], turned_moment[c]);
                    let b = graph.mul(turned_moment[r], p[c]);
                    graph.add(a, b)
                };
                entry = graph.sub(entry, cross_terms);
                if r == c {
                    entry = graph.add(entry, two_p_h);
                }
                entry
            });
            let carried = graph.scale(mass, p);
            moment = graph.add_vectors(turned_moment, carried);
        }
        mass = graph.add(mass, link.mass);
        moment = graph.add_vectors(link.moment, moment);
        inertia = symmetric(|r, c| graph.add(link.inertia[r][c], inertia[r][c]));
        // Column i: the composite's spatial force for a unit rate of joint i.
        let mut force = graph.cross(link.axis, moment);
        let mut torque = sym_vec(graph, &inertia, link.axis);
        if let Some(slide) = link.slide {
            let pushed = graph.scale(mass, slide);
            force = graph.add_vectors(force, pushed);
            let lever = graph.cross(moment, slide);
            torque = graph.add_vectors(torque, lever);
        }
        let diagonal = project(graph, link, force, torque);
        m[i * n + i] = graph.add(diagonal, link.armature);
        for j in (0..i).rev() {
            let next = &links[j + 1];
            let f = graph.mat_vec(&next.rotation, force);
            let t = graph.mat_vec(&next.rotation, torque);
            let lever = graph.cross(next.offset, f);
            force = f;
            torque = graph.add_vectors(t, lever);
            let entry = project(graph, &links[j], force, torque);
            m[j * n + i] = entry;
            m[i * n + j] = entry;
        }
    }
    m
}

/// θ̈ = M⁻¹ (τ − bias) by M = L D Lᵀ (the module's docs).
fn forward_dynamics(
    graph: &mut Graph,
    scalar: ScalarType,
    mass_matrix: &[NodeId],
    bias: &[NodeId],
    torques: &[NodeId],
) -> Forward {
    let n = bias.len();
    let at = |i: usize, j: usize| mass_matrix[i * n + j];
    // w[i][k] = L_ik d_k, l[i][k] = L_ik (k < i).
    let mut w = vec![vec![graph.zero(); n]; n];
    let mut l = vec![vec![graph.zero(); n]; n];
    let mut pivots = Vec::with_capacity(n);
    let mut inverse_pivots = Vec::with_capacity(n);
    for j in 0..n {
        let mut pivot = at(j, j);
        for k in 0..j {
            let product = graph.mul(w[j][k], l[j][k]);
            pivot = graph.sub(pivot, product);
        }
        // A pivot that is a constant zero (nothing moves with joint j) is
        // caught by the emitted check; it divides nothing.
        let inverse = match graph.as_constant(pivot) {
            Some(value) if value <= 0.0 => graph.zero(),
            _ => {
                let one = graph.one();
                graph.div(one, pivot)
            }
        };
        pivots.push(pivot);
        inverse_pivots.push(inverse);
        for i in j + 1..n {
            let mut entry = at(i, j);
            for k in 0..j {
                let product = graph.mul(w[i][k], l[j][k]);
                entry = graph.sub(entry, product);
            }
            w[i][j] = entry;
            l[i][j] = graph.mul(entry, inverse);
        }
    }
    // L y = τ − bias, z = D⁻¹ y, Lᵀ x = z.
    let mut y = Vec::with_capacity(n);
    for i in 0..n {
        let mut value = graph.sub(torques[i], bias[i]);
        for k in 0..i {
            let product = graph.mul(l[i][k], y[k]);
            value = graph.sub(value, product);
        }
        y.push(value);
    }
    let mut x = vec![graph.zero(); n];
    for i in (0..n).rev() {
        let mut value = graph.mul(y[i], inverse_pivots[i]);
        for k in i + 1..n {
            let product = graph.mul(l[k][i], x[k]);
            value = graph.sub(value, product);
        }
        x[i] = value;
    }
    let epsilon = match scalar {
        ScalarType::F64 => f64::EPSILON,
        ScalarType::F32 => f64::from(f32::EPSILON),
    };
    Forward {
        pivots,
        diagonal: (0..n).map(|j| at(j, j)).collect(),
        tolerance_factor: 4.0 * n as f64 * epsilon,
        acceleration: x,
    }
}

#[cfg(test)]
#[path = "dynamics_tests.rs"]
mod tests;
