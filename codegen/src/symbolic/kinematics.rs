//! The product of exponentials and both manipulator Jacobians over the graph.
//!
//! Joint i (of N) moves as E_i x = R_i (x − a_i) + a_i + d_i: rotation R_i about
//! its anchor a_i (q_i for revolute and helical joints) and displacement d_i
//! (h θ_i ω_i for a helical joint, θ_i v_i for a prismatic one, whose R_i = I).
//! With the prefix rotations R̄_i = R_1 ⋯ R_i:
//! - the current anchors o_1 = a_1, o_{i+1} = o_i + R̄_{i−1} d_i + R̄_i (a_{i+1} − a_i)
//!   with a_{N+1} = p0, so g_e = (R̄_N R0, o_{N+1}): rotations applied to
//!   constant link vectors, as in a DH chain, instead of full pose products;
//! - J^s column i = Ad_{E_1 ⋯ E_{i−1}} ξ_i = [o_i × ω'_i + h ω'_i; ω'_i] with
//!   ω'_i = R̄_{i−1} ω_i (the axes in the current configuration), or
//!   [R̄_{i−1} v_i; 0] for a prismatic joint;
//! - J^b column i = Ad⁻¹_{E_{i+1} ⋯ E_N g0} ξ_i (E_i fixes ξ_i), by the suffix
//!   rotations Q_i = R_{i+1} ⋯ R_N R0 and lever arms u_i = t_i − a_i
//!   (u_N = p0 − a_N, u_{i−1} = R_i u_i + d_i + a_i − a_{i−1}):
//!   [Q_iᵀ (ω_i × u_i) + h ω^b_i; ω^b_i] with ω^b_i = Q_iᵀ ω_i; or by
//!   Ad⁻¹_{g_e} applied to J^s.
//!
//! g_e also follows from the suffix side, g_e = (R_1 Q_1, R_1 u_1 + d_1 + a_1).
//! Every route is built; [`Kinematics::cheapest`] picks per function.

use super::graph::{Graph, NodeId, OpCount};
use super::lie::{transpose, Matrix, Pose, Twist, Vector};
use crate::model::{link_vector, zero_vector, Chain, Motion, Term, TermVector};

/// How g_e is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PoseRoute {
    /// From the base outwards (prefix rotations).
    Prefix,
    /// From the tool inwards (suffix rotations).
    Suffix,
}

/// How J^b is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BodyJacobianRoute {
    /// Ad⁻¹_{g_e} applied to the columns of J^s.
    InverseAdjointOfSpatial,
    /// Suffix rotations and lever arms.
    SuffixProducts,
    /// Suffix rotations and the anchors in tool coordinates.
    ToolFrameSuffix,
}

/// Every kinematic quantity of a chain, by every route, as graph nodes.
#[derive(Clone, Debug)]
pub struct Kinematics {
    /// g_e by prefix rotations.
    pub pose_from_prefix: Pose,
    /// g_e by suffix rotations.
    pub pose_from_suffix: Pose,
    /// The columns of J^s.
    pub spatial: Vec<Twist>,
    /// The columns of J^b by Ad⁻¹_{g_e} J^s.
    pub body_from_spatial: Vec<Twist>,
    /// The columns of J^b by suffix products.
    pub body_from_suffix: Vec<Twist>,
    /// The columns of J^b by suffix products in tool coordinates.
    pub body_in_tool_frame: Vec<Twist>,
    /// The hybrid Jacobian of the tool point p^b (the function's input): the
    /// twist of the point's velocity in base axes, column i =
    /// [ω'_i × (p^s − o_i) + h ω'_i; ω'_i] with p^s = g_e p^b.
    pub hybrid: Vec<Twist>,
}

/// One joint's data as graph nodes.
pub(super) struct JointNodes {
    /// ω (zero for a prismatic joint).
    pub(super) axis: Vector,
    /// a, as terms (so that differences of anchors simplify symbolically).
    pub(super) anchor: TermVector,
    /// R.
    pub(super) rotation: Matrix,
    /// d, if the joint translates.
    pub(super) displacement: Option<Vector>,
    /// The joint's kind of twist.
    pub(super) kind: TwistKind,
}

#[derive(Clone, Copy)]
pub(super) enum TwistKind {
    Revolute,
    Helical(NodeId),
    Prismatic(Vector),
}

impl Kinematics {
    /// Works out the kinematics of `chain` in `graph`: every route, in the
    /// order prefix (g_e, J^s, J^b by the adjoint, the hybrid Jacobian),
    /// suffix, tool-frame suffix.
    pub fn build(graph: &mut Graph, chain: &Chain) -> Self {
        let lowering = Lowering::new(graph, chain);
        let joints = joint_nodes(graph, chain, &lowering.parameters);
        let home = Home {
            rotation: graph.constant_matrix(chain.home_pose.rotation),
            translation: &chain.home_pose.translation,
        };
        let prefix = prefix_route(graph, &lowering, &joints, &home);
        let spatial = spatial_columns(graph, &joints, &prefix);
        let body_from_spatial = spatial
            .iter()
            .map(|column| graph.inverse_adjoint(&prefix.pose, column))
            .collect();
        let hybrid = hybrid_columns(graph, &joints, &prefix);
        let (body_from_suffix, pose_from_suffix) = suffix_route(graph, &lowering, &joints, &home);
        let body_in_tool_frame = tool_frame_suffix_route(graph, &lowering, &joints, &home);
        Self {
            pose_from_prefix: prefix.pose,
            pose_from_suffix,
            spatial,
            body_from_spatial,
            body_from_suffix,
            body_in_tool_frame,
            hybrid,
        }
    }

    /// The nodes of g_e by `route`: R by rows, then p.
    pub fn pose_outputs(&self, route: PoseRoute) -> Vec<NodeId> {
        let pose = match route {
            PoseRoute::Prefix => &self.pose_from_prefix,
            PoseRoute::Suffix => &self.pose_from_suffix,
        };
        let mut out: Vec<NodeId> = pose.rotation.iter().flatten().copied().collect();
        out.extend(pose.translation);
        out
    }

    /// The nodes of J^s, column by column.
    pub fn spatial_outputs(&self) -> Vec<NodeId> {
        columns(&self.spatial)
    }

    /// The nodes of the hybrid Jacobian of the input tool point, column by column.
    pub fn hybrid_outputs(&self) -> Vec<NodeId> {
        columns(&self.hybrid)
    }

    /// The nodes of J^b by `route`, column by column.
    pub fn body_outputs(&self, route: BodyJacobianRoute) -> Vec<NodeId> {
        match route {
            BodyJacobianRoute::InverseAdjointOfSpatial => columns(&self.body_from_spatial),
            BodyJacobianRoute::SuffixProducts => columns(&self.body_from_suffix),
            BodyJacobianRoute::ToolFrameSuffix => columns(&self.body_in_tool_frame),
        }
    }

    /// The columns of J^b by `route`.
    pub fn body_columns(&self, route: BodyJacobianRoute) -> &[Twist] {
        match route {
            BodyJacobianRoute::InverseAdjointOfSpatial => &self.body_from_spatial,
            BodyJacobianRoute::SuffixProducts => &self.body_from_suffix,
            BodyJacobianRoute::ToolFrameSuffix => &self.body_in_tool_frame,
        }
    }

    /// Of several candidate output sets, the one whose live nodes cost least.
    pub fn cheapest(graph: &Graph, candidates: Vec<Vec<NodeId>>) -> (Vec<NodeId>, OpCount) {
        candidates
            .into_iter()
            .map(|outputs| {
                let cost = graph.cost(&graph.live(outputs.iter().copied()));
                (outputs, cost)
            })
            .min_by_key(|(_, cost)| cost.flops())
            .expect("at least one candidate")
    }
}

fn columns(twists: &[Twist]) -> Vec<NodeId> {
    twists.iter().flat_map(Twist::entries).collect()
}

/// Terms of the model as graph nodes.
pub(super) struct Lowering {
    /// The node of each parameter.
    pub(super) parameters: Vec<NodeId>,
    /// The chain's snapping threshold.
    snap: f64,
}

impl Lowering {
    pub(super) fn new(graph: &mut Graph, chain: &Chain) -> Self {
        Self::with(graph, chain.parameters.len(), chain.snap)
    }

    /// `count` parameters and the snapping threshold `snap`.
    pub(super) fn with(graph: &mut Graph, count: usize, snap: f64) -> Self {
        let parameters = (0..count).map(|i| graph.parameter(i)).collect();
        Self { parameters, snap }
    }

    /// A point of the chain.
    pub(super) fn point(&self, graph: &mut Graph, point: &TermVector) -> Vector {
        [0, 1, 2].map(|i| lower_term(graph, &self.parameters, &point[i]))
    }

    /// The link vector `to − from` between two points of the chain,
    /// simplified symbolically and snapped like every other constant: the
    /// difference of two constants keeps only the digits the constants had
    /// (see [`tidy_difference`](crate::model::tidy_difference)).
    pub(super) fn link(&self, graph: &mut Graph, to: &TermVector, from: &TermVector) -> Vector {
        let link = link_vector(to, from, self.snap);
        [0, 1, 2].map(|i| lower_term(graph, &self.parameters, &link[i]))
    }
}

/// g0, with its rotation as nodes.
struct Home<'a> {
    rotation: Matrix,
    translation: &'a TermVector,
}

/// The prefix route: rotations R̄_k and current anchors o_k.
struct Prefix {
    /// R̄_0 = I, R̄_1, …, R̄_N.
    rotations: Vec<Matrix>,
    /// o_1, …, o_{N+1} (o_{N+1} the tool origin), indexed from 0.
    anchors: Vec<Vector>,
    /// g_e = (R̄_N R0, o_{N+1}).
    pose: Pose,
}

/// The twist of `joint` after the rotation `rotate` moved its axis (or its
/// direction, for a prismatic joint): [rotated v; 0], or [m + h ω'; ω'] with
/// ω' the rotated axis and m = `moment(ω')`. Every Jacobian column of every
/// route is one of these.
pub(super) fn joint_column(
    graph: &mut Graph,
    joint: &JointNodes,
    rotate: impl Fn(&mut Graph, Vector) -> Vector,
    moment: impl FnOnce(&mut Graph, Vector) -> Vector,
) -> Twist {
    match joint.kind {
        TwistKind::Prismatic(direction) => Twist {
            linear: rotate(graph, direction),
            angular: graph.constant_vector([0.0; 3]),
        },
        TwistKind::Revolute | TwistKind::Helical(_) => {
            let angular = rotate(graph, joint.axis);
            let mut linear = moment(graph, angular);
            if let TwistKind::Helical(pitch) = joint.kind {
                let screw = graph.scale(pitch, angular);
                linear = graph.add_vectors(linear, screw);
            }
            Twist { linear, angular }
        }
    }
}

/// From the base outwards: R̄_k = R̄_{k−1} R_k and
/// o_{k+1} = o_k + R̄_{k−1} d_k + R̄_k (a_{k+1} − a_k), with a_{N+1} = p0.
fn prefix_route(
    graph: &mut Graph,
    lowering: &Lowering,
    joints: &[JointNodes],
    home: &Home,
) -> Prefix {
    let n = joints.len();
    let mut rotations = vec![graph.identity_pose().rotation];
    for joint in joints {
        let next = graph.mat_mat(rotations.last().expect("non-empty"), &joint.rotation);
        rotations.push(next);
    }
    let mut anchors = vec![lowering.point(graph, &joints[0].anchor)];
    for (k, joint) in joints.iter().enumerate() {
        let mut point = anchors[k];
        if let Some(d) = joint.displacement {
            let moved = graph.mat_vec(&rotations[k], d);
            point = graph.add_vectors(point, moved);
        }
        // The tool origin is the last "anchor".
        let next_anchor = joints
            .get(k + 1)
            .map_or(home.translation, |next| &next.anchor);
        let link = lowering.link(graph, next_anchor, &joint.anchor);
        let link = graph.mat_vec(&rotations[k + 1], link);
        anchors.push(graph.add_vectors(point, link));
    }
    let pose = Pose {
        rotation: graph.mat_mat(&rotations[n], &home.rotation),
        translation: anchors[n],
    };
    Prefix {
        rotations,
        anchors,
        pose,
    }
}

/// J^s column k = [o_k × ω'_k + h ω'_k; ω'_k], ω'_k = R̄_{k−1} ω_k.
fn spatial_columns(graph: &mut Graph, joints: &[JointNodes], prefix: &Prefix) -> Vec<Twist> {
    prefix_columns(graph, joints, prefix, |graph, k, angular| {
        graph.cross(prefix.anchors[k], angular)
    })
}

/// The hybrid Jacobian of the tool point p^b (the function's input):
/// column k = [ω'_k × (p^s − o_k) + h ω'_k; ω'_k] with p^s = g_e p^b.
fn hybrid_columns(graph: &mut Graph, joints: &[JointNodes], prefix: &Prefix) -> Vec<Twist> {
    let tool_point = [graph.input(0), graph.input(1), graph.input(2)];
    let rotated = graph.mat_vec(&prefix.pose.rotation, tool_point);
    let point = graph.add_vectors(rotated, prefix.pose.translation);
    prefix_columns(graph, joints, prefix, |graph, k, angular| {
        let lever = graph.sub_vectors(point, prefix.anchors[k]);
        graph.cross(angular, lever)
    })
}

/// The columns of a Jacobian in base axes: each joint's axis turned by the
/// prefix rotation R̄_{k−1}, with the moment `moment(k, ω'_k)`.
fn prefix_columns(
    graph: &mut Graph,
    joints: &[JointNodes],
    prefix: &Prefix,
    moment: impl Fn(&mut Graph, usize, Vector) -> Vector,
) -> Vec<Twist> {
    joints
        .iter()
        .enumerate()
        .map(|(k, joint)| {
            joint_column(
                graph,
                joint,
                |graph, v| graph.mat_vec(&prefix.rotations[k], v),
                |graph, angular| moment(graph, k, angular),
            )
        })
        .collect()
}

/// From the tool inwards, with Q_N = R0 and u_N = p0 − a_N: J^b column k =
/// [Q_kᵀ (ω_k × u_k) + h ω^b_k; ω^b_k], then Q_{k−1} = R_k Q_k and
/// u_{k−1} = R_k u_k + d_k + a_k − a_{k−1}; g_e = (Q_0, u_0) with a_0 = 0.
fn suffix_route(
    graph: &mut Graph,
    lowering: &Lowering,
    joints: &[JointNodes],
    home: &Home,
) -> (Vec<Twist>, Pose) {
    let n = joints.len();
    let mut rotation = home.rotation;
    let mut lever = lowering.link(graph, home.translation, &joints[n - 1].anchor);
    let mut body = vec![None; n];
    for (k, joint) in joints.iter().enumerate().rev() {
        body[k] = Some(joint_column(
            graph,
            joint,
            |graph, v| graph.mat_t_vec(&rotation, v),
            |graph, _| {
                let moment = graph.cross(joint.axis, lever);
                graph.mat_t_vec(&rotation, moment)
            },
        ));
        let previous_anchor = match k {
            0 => zero_vector(),
            _ => joints[k - 1].anchor.clone(),
        };
        rotation = graph.mat_mat(&joint.rotation, &rotation);
        let mut next = graph.mat_vec(&joint.rotation, lever);
        if let Some(d) = joint.displacement {
            next = graph.add_vectors(next, d);
        }
        let step = lowering.link(graph, &joint.anchor, &previous_anchor);
        lever = graph.add_vectors(next, step);
    }
    let pose = Pose {
        rotation,
        translation: lever,
    };
    (body.into_iter().flatten().collect(), pose)
}

/// The suffix side in tool coordinates: W_k = Q_kᵀ and the anchors seen from
/// the tool, b_k = W_k (a_k − t_k): b_{k−1} = b_k + W_{k−1} (a_{k−1} − a_k − d_k),
/// W_{k−1} = W_k R_kᵀ, and J^b column k = [b_k × ω^b_k + h ω^b_k; ω^b_k] with
/// ω^b_k = W_k ω_k, so each column costs a cross product and a sparse step.
fn tool_frame_suffix_route(
    graph: &mut Graph,
    lowering: &Lowering,
    joints: &[JointNodes],
    home: &Home,
) -> Vec<Twist> {
    let n = joints.len();
    let mut to_tool = transpose(&home.rotation);
    let anchor = lowering.link(graph, &joints[n - 1].anchor, home.translation);
    let mut anchor = graph.mat_vec(&to_tool, anchor);
    let mut body = vec![None; n];
    for (k, joint) in joints.iter().enumerate().rev() {
        body[k] = Some(joint_column(
            graph,
            joint,
            |graph, v| graph.mat_vec(&to_tool, v),
            |graph, angular| graph.cross(anchor, angular),
        ));
        if k > 0 {
            to_tool = graph.mat_mat(&to_tool, &transpose(&joint.rotation));
            let mut step = lowering.link(graph, &joints[k - 1].anchor, &joint.anchor);
            if let Some(d) = joint.displacement {
                step = graph.sub_vectors(step, d);
            }
            let moved = graph.mat_vec(&to_tool, step);
            anchor = graph.add_vectors(anchor, moved);
        }
    }
    body.into_iter().flatten().collect()
}

/// A term of the model as a graph node.
pub fn lower_term(graph: &mut Graph, parameters: &[NodeId], term: &Term) -> NodeId {
    let mut lower = |t: &Term| lower_term(graph, parameters, t);
    match term {
        Term::Const(value) => graph.constant(*value),
        Term::Parameter(index) => parameters[*index],
        Term::Neg(a) => {
            let a = lower(a);
            graph.neg(a)
        }
        Term::Add(a, b) => {
            let (a, b) = (lower(a), lower(b));
            graph.add(a, b)
        }
        Term::Sub(a, b) => {
            let (a, b) = (lower(a), lower(b));
            graph.sub(a, b)
        }
        Term::Mul(a, b) => {
            let (a, b) = (lower(a), lower(b));
            graph.mul(a, b)
        }
        Term::Div(a, b) => {
            let (a, b) = (lower(a), lower(b));
            graph.div(a, b)
        }
    }
}

pub(super) fn joint_nodes(
    graph: &mut Graph,
    chain: &Chain,
    parameters: &[NodeId],
) -> Vec<JointNodes> {
    let mut previous_anchor = zero_vector();
    let mut joints = Vec::with_capacity(chain.dof());
    for (index, joint) in chain.joints.iter().enumerate() {
        let nodes = match &joint.motion {
            Motion::Prismatic { direction } => {
                let direction = graph.constant_vector(*direction);
                let theta = graph.angle(index);
                JointNodes {
                    axis: graph.constant_vector([0.0; 3]),
                    // Any anchor works for a pure translation; the previous one keeps
                    // the link vectors short.
                    anchor: previous_anchor.clone(),
                    rotation: graph.identity_pose().rotation,
                    displacement: Some(graph.scale(theta, direction)),
                    kind: TwistKind::Prismatic(direction),
                }
            }
            Motion::Revolute { axis, point } => JointNodes {
                axis: graph.constant_vector(*axis),
                anchor: anchor_on_axis(axis, point, &previous_anchor),
                rotation: rodrigues(graph, index, *axis),
                displacement: None,
                kind: TwistKind::Revolute,
            },
            Motion::Helical { axis, point, pitch } => {
                let pitch = lower_term(graph, parameters, pitch);
                let theta = graph.angle(index);
                let advance = graph.mul(pitch, theta);
                let omega = graph.constant_vector(*axis);
                JointNodes {
                    axis: omega,
                    anchor: anchor_on_axis(axis, point, &previous_anchor),
                    rotation: rodrigues(graph, index, *axis),
                    displacement: Some(graph.scale(advance, omega)),
                    kind: TwistKind::Helical(pitch),
                }
            }
        };
        previous_anchor = nodes.anchor.clone();
        joints.push(nodes);
    }
    joints
}

/// The point of the joint's axis to anchor its motion at. Any point on the axis
/// gives the same motion; for an axis along a coordinate direction, the one
/// level with the previous anchor along that direction keeps the link vector
/// a_i − a_{i−1} perpendicular to the axis and short (UR5's and Panda's
/// consecutive joints then differ by one or two published lengths). Other axes
/// keep the point as given (moving it would round it).
pub(super) fn anchor_on_axis(
    axis: &[f64; 3],
    point: &TermVector,
    previous: &TermVector,
) -> TermVector {
    let along: Vec<usize> = (0..3).filter(|&i| axis[i] != 0.0).collect();
    match along[..] {
        [k] => {
            let mut anchor = point.clone();
            anchor[k] = previous[k].clone();
            anchor
        }
        _ => point.clone(),
    }
}

/// exp(ω̂ θ) for a constant unit ω (Rodrigues): R = I + sin θ ω̂ + (1 − cos θ) ω̂²,
/// entry by entry R_ii = ω_i² + (1 − ω_i²) cos θ and R_ij = ω̂_ij sin θ + ω_i ω_j (1 − cos θ),
/// so an axis-aligned ω leaves only ±sin, ±cos, 0 and 1.
fn rodrigues(graph: &mut Graph, joint: usize, axis: [f64; 3]) -> Matrix {
    let (sin, cos) = (graph.sin(joint), graph.cos(joint));
    rotation_about(graph, sin, cos, axis)
}

/// exp(ω̂ θ) for a constant unit ω from the nodes of sin θ and cos θ (a
/// mimic joint's angle is an affine function of its master's).
pub(super) fn rotation_about(
    graph: &mut Graph,
    sin: NodeId,
    cos: NodeId,
    axis: [f64; 3],
) -> Matrix {
    let one = graph.one();
    let one_minus_cos = graph.sub(one, cos);
    let hat = [
        [0.0, -axis[2], axis[1]],
        [axis[2], 0.0, -axis[0]],
        [-axis[1], axis[0], 0.0],
    ];
    let mut rotation = [[one; 3]; 3];
    for (i, row) in rotation.iter_mut().enumerate() {
        for (j, entry) in row.iter_mut().enumerate() {
            *entry = if i == j {
                let square = axis[i] * axis[i];
                let constant = graph.constant(square);
                let weight = graph.constant(1.0 - square);
                let scaled = graph.mul(weight, cos);
                graph.add(constant, scaled)
            } else {
                let sin_weight = graph.constant(hat[i][j]);
                let sin_part = graph.mul(sin_weight, sin);
                let cos_weight = graph.constant(axis[i] * axis[j]);
                let cos_part = graph.mul(cos_weight, one_minus_cos);
                graph.add(sin_part, cos_part)
            };
        }
    }
    rotation
}
