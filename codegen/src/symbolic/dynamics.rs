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
//!
//! **Trees** ([`Dynamics::build_tree`]). The same recursions with p(i),
//! joint i's parent, in place of i − 1: frame i hangs on frame p(i)
//! (p_i = a_i − a_{p(i)} + d_i), the outward pass starts each joint from
//! its parent's (w, ẇ, a), and the inward passes add every child's wrench,
//! composite or column into its parent's; a column of M is carried to the
//! joint's ancestors only, so joints on different branches do not couple.
//! Every joint moves its own body, mimic joints too: a mimic joint j
//! (θ_j = m θ_k + b) moves with θ̇_j = m θ̇_k and θ̈_j = m θ̈_k, and its torque
//! counts m times on its master's (τ_k += m τ_j), so M = Pᵀ M_joints P and
//! τ = Pᵀ τ_joints with P the coupling, as the run-time `PoeTree` does.

use super::derivatives::FIRST_RATE;
use super::graph::{Graph, NodeId};
use super::kinematics::{joint_nodes, JointNodes, Lowering, TwistKind};
use super::lie::{Matrix, Vector};
use super::tree::{MimicAngle, TreeJoints};
use crate::model::{zero_vector, Body, Chain, ScalarType, Term, TermVector, Tree};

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

/// The run-time inputs of a Newton–Euler pass, per joint (a mimic's
/// scaled from its master's).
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

/// How the bodies hang together and follow θ: joint i's parent p(i), the
/// coordinate of θ it follows and the multiplier m_i (1 unless a mimic).
struct Topology {
    parents: Vec<Option<usize>>,
    coordinates: Vec<usize>,
    multipliers: Vec<f64>,
    /// N, the length of θ.
    dof: usize,
}

impl Topology {
    /// A serial chain of `n` joints: p(i) = i − 1, no mimics.
    fn chain(n: usize) -> Self {
        Self {
            parents: (0..n).map(|i| i.checked_sub(1)).collect(),
            coordinates: (0..n).collect(),
            multipliers: vec![1.0; n],
            dof: n,
        }
    }

    fn of_tree(tree: &Tree) -> Self {
        Self {
            parents: tree.joints.iter().map(|joint| joint.parent).collect(),
            coordinates: tree.coordinates(),
            multipliers: (tree.joints.iter())
                .map(|joint| joint.mimic.as_ref().map_or(1.0, |c| c.multiplier))
                .collect(),
            dof: tree.dof(),
        }
    }

    /// Joint i's share m_i x_{c(i)} of the values `x` of θ's coordinates.
    fn per_joint(&self, graph: &mut Graph, values: &[NodeId]) -> Vec<NodeId> {
        (self.coordinates.iter().zip(&self.multipliers))
            .map(|(&c, &m)| {
                let m = graph.constant(m);
                graph.mul(m, values[c])
            })
            .collect()
    }

    /// τ = Pᵀ τ_joints: τ_c = Σ_{i follows c} m_i τ_i.
    fn gather(&self, graph: &mut Graph, joint_torques: &[NodeId]) -> Vec<NodeId> {
        let mut torques = vec![graph.zero(); self.dof];
        for (i, &torque) in joint_torques.iter().enumerate() {
            let m = graph.constant(self.multipliers[i]);
            let share = graph.mul(m, torque);
            let c = self.coordinates[i];
            torques[c] = graph.add(torques[c], share);
        }
        torques
    }
}

impl Dynamics {
    /// Works out the dynamics of `chain` in `graph`.
    pub fn build(graph: &mut Graph, chain: &Chain) -> Self {
        let links = links(graph, chain);
        Self::of_links(graph, &links, &Topology::chain(chain.dof()), chain.scalar)
    }

    /// Works out the dynamics of `tree` (a fixed base) in `graph`, and the
    /// angle slots beyond θ its mimic joints need (see
    /// [`super::tree`]).
    pub fn build_tree(graph: &mut Graph, tree: &Tree) -> (Self, Vec<MimicAngle>) {
        let lowering = Lowering::with(graph, tree.parameters.len(), tree.snap);
        let joints = TreeJoints::of(graph, &lowering, tree);
        let links = (tree.joints.iter().zip(&joints.nodes))
            .map(|(tree_joint, nodes)| {
                let previous = tree_joint
                    .parent
                    .map_or_else(zero_vector, |p| joints.nodes[p].anchor.clone());
                link(graph, &lowering, nodes, &previous, &tree_joint.joint.body)
            })
            .collect::<Vec<_>>();
        let topology = Topology::of_tree(tree);
        let dynamics = Self::of_links(graph, &links, &topology, tree.scalar);
        (dynamics, joints.mimic_angles)
    }

    fn of_links(
        graph: &mut Graph,
        links: &[Link],
        topology: &Topology,
        scalar: ScalarType,
    ) -> Self {
        let n = topology.dof;
        let input = |graph: &mut Graph, slot| graph.input(input_index(slot, n));
        let rates: Vec<NodeId> = (0..n).map(|j| input(graph, InputSlot::Rate(j))).collect();
        let accelerations: Vec<NodeId> = (0..n)
            .map(|j| input(graph, InputSlot::Acceleration(j)))
            .collect();
        let gravity_vector = [0, 1, 2].map(|k| input(graph, InputSlot::Gravity(k)));
        let torques: Vec<NodeId> = (0..n).map(|j| input(graph, InputSlot::Torque(j))).collect();
        let rates = topology.per_joint(graph, &rates);
        let accelerations = topology.per_joint(graph, &accelerations);
        let zeros = vec![graph.zero(); links.len()];
        let minus_gravity = gravity_vector.map(|g| graph.neg(g));
        let zero_vector = graph.constant_vector([0.0; 3]);

        let gravity = gravity_torques(graph, links, &topology.parents, gravity_vector);
        let gravity = topology.gather(graph, &gravity);
        let with_gravity = |graph: &mut Graph, accelerations: &[NodeId]| {
            let motion = Motion {
                rates: &rates,
                accelerations,
                base_acceleration: minus_gravity,
            };
            let torques = newton_euler(graph, links, &topology.parents, &motion);
            topology.gather(graph, &torques)
        };
        let inverse = with_gravity(graph, &accelerations);
        let bias = with_gravity(graph, &zeros);
        let split = |graph: &mut Graph, accelerations: &[NodeId]| {
            let motion = Motion {
                rates: &rates,
                accelerations,
                base_acceleration: zero_vector,
            };
            let moving = newton_euler(graph, links, &topology.parents, &motion);
            let moving = topology.gather(graph, &moving);
            (0..n)
                .map(|i| graph.add(moving[i], gravity[i]))
                .collect::<Vec<_>>()
        };
        let inverse_split = split(graph, &accelerations);
        let bias_split = split(graph, &zeros);
        let mass_matrix = mass_matrix(graph, links, topology);
        let cost = |graph: &Graph, outputs: &[NodeId]| {
            let mut all = outputs.to_vec();
            all.extend(&mass_matrix);
            graph.cost(&graph.live(all)).flops()
        };
        let cheaper_bias = match cost(graph, &bias_split) < cost(graph, &bias) {
            true => bias_split.clone(),
            false => bias.clone(),
        };
        let forward = forward_dynamics(graph, scalar, &mass_matrix, &cheaper_bias, &torques);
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
        links.push(link(graph, &lowering, joint, &previous_anchor, &model.body));
        previous_anchor = joint.anchor.clone();
    }
    links
}

/// The body `body` of `joint` in its frame, which hangs on the frame at
/// `previous_anchor` (the parent joint's anchor, or the base origin).
fn link(
    graph: &mut Graph,
    lowering: &Lowering,
    joint: &JointNodes,
    previous_anchor: &TermVector,
    body: &Body,
) -> Link {
    let mut offset = lowering.link(graph, &joint.anchor, previous_anchor);
    if let Some(d) = joint.displacement {
        offset = graph.add_vectors(offset, d);
    }
    let slide = match joint.kind {
        TwistKind::Revolute => None,
        TwistKind::Prismatic(direction) => Some(direction),
        TwistKind::Helical(pitch) => Some(graph.scale(pitch, joint.axis)),
    };
    let mass = lower(graph, lowering, &body.mass);
    let lever = lowering.link(graph, &body.center_of_mass, &joint.anchor);
    let moment = graph.scale(mass, lever);
    let about_com = body
        .inertia
        .clone()
        .map(|row| row.map(|entry| lower(graph, lowering, &entry)));
    // I about the origin = I_c + m (|r|² 1 − r rᵀ), symmetric by construction.
    let shift = point_inertia(graph, mass, lever);
    let inertia = symmetric(|i, j| {
        let c = about_com[i][j];
        graph.add(c, shift[i][j])
    });
    Link {
        rotation: joint.rotation,
        offset,
        axis: joint.axis,
        slide,
        mass,
        moment,
        inertia,
        armature: lower(graph, lowering, &body.armature),
    }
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

/// Frame i's wrench (F, N) seen in its parent's frame:
/// (R_i F, R_i N + p_i × R_i F).
fn to_parent(graph: &mut Graph, link: &Link, force: Vector, moment: Vector) -> (Vector, Vector) {
    let f = graph.mat_vec(&link.rotation, force);
    let m = graph.mat_vec(&link.rotation, moment);
    let lever = graph.cross(link.offset, f);
    (f, graph.add_vectors(m, lever))
}

/// Adds `value` into `sum`, which starts empty.
fn accumulate(graph: &mut Graph, sum: &mut Option<(Vector, Vector)>, value: (Vector, Vector)) {
    *sum = Some(match *sum {
        None => value,
        Some((f, m)) => (graph.add_vectors(f, value.0), graph.add_vectors(m, value.1)),
    });
}

/// The outward pass of Newton–Euler (the module's docs) down a chain: each
/// body's motion in its frame, handed to `each` in order as soon as it is
/// known.
pub(super) fn outward(
    graph: &mut Graph,
    links: &[Link],
    motion: &Motion,
    each: impl FnMut(&mut Graph, &Link, &BodyMotion),
) {
    let parents = Topology::chain(links.len()).parents;
    outward_over(graph, links, &parents, motion, each);
}

/// The same over a tree: each body starts from its parent p(i)'s motion.
fn outward_over(
    graph: &mut Graph,
    links: &[Link],
    parents: &[Option<usize>],
    motion: &Motion,
    mut each: impl FnMut(&mut Graph, &Link, &BodyMotion),
) {
    let zero = graph.constant_vector([0.0; 3]);
    let mut states: Vec<(Vector, Vector, Vector)> = Vec::with_capacity(links.len());
    for (i, link) in links.iter().enumerate() {
        let (w, dw, a) = match parents[i] {
            Some(p) => states[p],
            None => (zero, zero, motion.base_acceleration),
        };
        let (rate, acceleration) = (motion.rates[i], motion.accelerations[i]);
        // The acceleration of origin i, in frame p(i), then in frame i.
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
        states.push((new_w, new_dw, linear));
        let body = BodyMotion {
            angular: new_w,
            angular_acceleration: new_dw,
            linear_acceleration: linear,
        };
        each(graph, link, &body);
    }
}

/// Each joint's τ by Newton–Euler (the module's docs), armature included,
/// before the mimics' torques move to their masters.
fn newton_euler(
    graph: &mut Graph,
    links: &[Link],
    parents: &[Option<usize>],
    motion: &Motion,
) -> Vec<NodeId> {
    let n = links.len();
    let mut wrenches = Vec::with_capacity(n);
    outward_over(graph, links, parents, motion, |graph, link, body| {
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
    let mut torques = vec![graph.zero(); n];
    // The children's wrenches, each in its parent's frame, summed.
    let mut carried: Vec<Option<(Vector, Vector)>> = vec![None; n];
    for i in (0..n).rev() {
        let link = &links[i];
        let (mut force, mut moment) = wrenches[i];
        if let Some((f, m)) = carried[i] {
            force = graph.add_vectors(force, f);
            moment = graph.add_vectors(moment, m);
        }
        let mut tau = project(graph, link, force, moment);
        let rotor = graph.mul(link.armature, motion.accelerations[i]);
        tau = graph.add(tau, rotor);
        torques[i] = tau;
        if let Some(p) = parents[i] {
            let seen = to_parent(graph, link, force, moment);
            accumulate(graph, &mut carried[p], seen);
        }
    }
    torques
}

/// Each joint's g(θ) from the composite masses and first moments (the
/// module's docs), before the mimics' torques move to their masters.
fn gravity_torques(
    graph: &mut Graph,
    links: &[Link],
    parents: &[Option<usize>],
    gravity: Vector,
) -> Vec<NodeId> {
    let n = links.len();
    let mut directions: Vec<Vector> = Vec::with_capacity(n);
    for (i, link) in links.iter().enumerate() {
        let above = parents[i].map_or(gravity, |p| directions[p]);
        let gamma = graph.mat_t_vec(&link.rotation, above);
        directions.push(gamma);
    }
    let mut torques = vec![graph.zero(); n];
    let zero = graph.zero();
    // Each joint's composite (mass, first moment), its children's added as
    // they are seen from its frame.
    let mut composites: Vec<(NodeId, Vector)> = vec![(zero, graph.constant_vector([0.0; 3])); n];
    for i in (0..n).rev() {
        let link = &links[i];
        let (mass, moment) = composites[i];
        let mass = graph.add(mass, link.mass);
        let moment = graph.add_vectors(link.moment, moment);
        let torque = graph.cross(moment, directions[i]);
        let force = graph.scale(mass, directions[i]);
        let held = project(graph, link, force, torque);
        torques[i] = graph.neg(held);
        if let Some(p) = parents[i] {
            let turned = graph.mat_vec(&link.rotation, moment);
            let carried = graph.scale(mass, link.offset);
            let seen = graph.add_vectors(turned, carried);
            let (sum_mass, sum_moment) = composites[p];
            composites[p] = (
                graph.add(sum_mass, mass),
                graph.add_vectors(sum_moment, seen),
            );
        }
    }
    torques
}

/// One composite rigid body about its frame's origin: mass, first moment
/// and inertia.
#[derive(Clone, Copy)]
struct Composite {
    mass: NodeId,
    moment: Vector,
    inertia: Matrix,
}

/// M by composite rigid bodies (the module's docs), by rows, in θ's
/// coordinates.
fn mass_matrix(graph: &mut Graph, links: &[Link], topology: &Topology) -> Vec<NodeId> {
    let (joints, n) = (links.len(), topology.dof);
    let parents = &topology.parents;
    let mut m = vec![graph.zero(); n * n];
    let zero = graph.zero();
    let empty = Composite {
        mass: zero,
        moment: graph.constant_vector([0.0; 3]),
        inertia: [[zero; 3]; 3],
    };
    // The children's composites, each seen from its parent's frame, summed.
    let mut composites = vec![empty; joints];
    for i in (0..joints).rev() {
        let link = &links[i];
        let children = composites[i];
        let mass = graph.add(children.mass, link.mass);
        let moment = graph.add_vectors(link.moment, children.moment);
        let inertia = symmetric(|r, c| graph.add(link.inertia[r][c], children.inertia[r][c]));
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
        let diagonal = graph.add(diagonal, link.armature);
        // M = Pᵀ M_joints P: entry (j, i) of the joints counts m_j m_i
        // times at (c(j), c(i)) and at (c(i), c(j)).
        let mut add_entry = |graph: &mut Graph, j: usize, entry: NodeId, twice: bool| {
            let scale = topology.multipliers[i] * topology.multipliers[j];
            let scale = graph.constant(scale);
            let entry = graph.mul(scale, entry);
            let (row, column) = (topology.coordinates[j], topology.coordinates[i]);
            m[row * n + column] = graph.add(m[row * n + column], entry);
            if twice {
                m[column * n + row] = graph.add(m[column * n + row], entry);
            }
        };
        add_entry(graph, i, diagonal, false);
        let mut below = i;
        while let Some(j) = parents[below] {
            (force, torque) = to_parent(graph, &links[below], force, torque);
            let entry = project(graph, &links[j], force, torque);
            add_entry(graph, j, entry, true);
            below = j;
        }
        let Some(p) = parents[i] else {
            continue;
        };
        let seen = seen_from_parent(
            graph,
            link,
            Composite {
                mass,
                moment,
                inertia,
            },
        );
        let sum = composites[p];
        composites[p] = Composite {
            mass: graph.add(sum.mass, seen.mass),
            moment: graph.add_vectors(sum.moment, seen.moment),
            inertia: symmetric(|r, c| graph.add(sum.inertia[r][c], seen.inertia[r][c])),
        };
    }
    m
}

/// The composite `body` of link i seen from its parent's frame: turned by
/// R_i, then shifted by p_i (the parallel-axis terms of the offset and of
/// the first moment).
fn seen_from_parent(graph: &mut Graph, link: &Link, body: Composite) -> Composite {
    let Composite {
        mass,
        moment,
        inertia,
    } = body;
    let turned_moment = graph.mat_vec(&link.rotation, moment);
    let turned = congruence(graph, &link.rotation, &inertia);
    let offset = link.offset;
    let shift = point_inertia(graph, mass, offset);
    let p_h = graph.dot(offset, turned_moment);
    let two_p_h = {
        let two = graph.constant(2.0);
        graph.mul(two, p_h)
    };
    let seen = symmetric(|r, c| {
        let mut entry = graph.add(turned[r][c], shift[r][c]);
        let cross_terms = {
            let a = graph.mul(offset[r], turned_moment[c]);
            let b = graph.mul(turned_moment[r], offset[c]);
            graph.add(a, b)
        };
        entry = graph.sub(entry, cross_terms);
        if r == c {
            entry = graph.add(entry, two_p_h);
        }
        entry
    });
    let carried = graph.scale(mass, offset);
    let seen_moment = graph.add_vectors(turned_moment, carried);
    Composite {
        mass,
        moment: seen_moment,
        inertia: seen,
    }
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
// `#[path]`: the tests in a file beside this one, as a child module (they
// read its private items).
#[path = "dynamics_tests.rs"]
mod tests;
