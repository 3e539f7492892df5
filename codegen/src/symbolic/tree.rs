//! Every frame of a kinematic tree, sharing the trunk.
//!
//! The prefix route of [`super::kinematics`] on a tree: each joint j's
//! prefix rotation R̄_j = R̄_{p(j)} R_j (p(j) its parent) and the current
//! position o_j of its anchor a_j are computed once, from its parent's,
//! and every joint and frame behind it reuses them. With
//! b_j = o_j + R̄_{p(j)} d_j (where the joint's own motion leaves its anchor):
//! - o_c = b_j + R̄_j (a_c − a_j) for a child c of j (o_j = a_j on the base);
//! - frame k behind j: g_k = (R̄_j R0_k, b_j + R̄_j (p0_k − a_j));
//! - joint i's spatial column [o_i × ω'_i + h ω'_i; ω'_i], ω'_i = R̄_{p(i)} ω_i
//!   (or [R̄_{p(i)} v_i; 0]), is the same for every frame behind it: J^s_k
//!   gathers the columns of the joints on k's path, a mimic's column times
//!   its multiplier added to its master's; the others stay the constant 0;
//! - J^b_k = Ad⁻¹_{g_k} J^s_k column by column (a zero column stays 0), or
//!   from the frame back in joint frames ([`Suffix`]), each frame's columns
//!   split between the two where that costs least
//!   ([`TreeKinematics::cheapest_body`]).
//!
//! A mimic joint turns by θ = a θ_m + b: with a = ±1 its sine and cosine
//! follow from the master's by the angle-sum formulas (no `sin_cos` of its
//! own); any other multiplier gets an angle slot N + k of the graph, whose
//! value the generated code computes as a θ_m + b ([`MimicAngle`]).

use super::graph::{Graph, NodeId};
use super::kinematics::{
    anchor_on_axis, joint_column, lower_term, rotation_about, JointNodes, Lowering, TwistKind,
};
use super::lie::{Matrix, Pose, Twist, Vector};
use crate::model::{zero_vector, Frame, Motion, Tree};

/// The angle of a mimic joint that has its own `sin_cos`: slot N + k of the
/// graph's angles holds multiplier · θ_master + offset.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MimicAngle {
    /// The master's index in θ.
    pub master: usize,
    /// The factor on θ_master.
    pub multiplier: f64,
    /// The offset.
    pub offset: f64,
}

/// Every frame's pose and both Jacobians, as graph nodes.
#[derive(Clone, Debug)]
pub struct TreeKinematics {
    /// g_k of each frame.
    pub poses: Vec<Pose>,
    /// The N columns of J^s_k of each frame.
    pub spatial: Vec<Vec<Twist>>,
    /// Each frame's joints from the frame back to the base, with their
    /// columns of J^b_k by either route: as Ad⁻¹_{g_k} of their J^s
    /// columns, and from the frame back in joint frames ([`Suffix`]; near a
    /// frame its columns are constants and sparse products, where Ad⁻¹_{g_k}
    /// multiplies dense ones). [`TreeKinematics::body_outputs`] picks.
    paths: Vec<Vec<PathColumn>>,
    /// The angle slots beyond θ, in order.
    pub mimic_angles: Vec<MimicAngle>,
}

impl TreeKinematics {
    /// Works out every frame of `tree` in `graph`: the joints placed
    /// ([`Placed::of`]), each joint's spatial column once
    /// ([`Placed::columns`]), then each frame's pose and Jacobians
    /// ([`Placed::frame`]).
    pub fn build(graph: &mut Graph, tree: &Tree) -> Self {
        let lowering = Lowering::with(graph, tree.parameters.len(), tree.snap);
        let joints = TreeJoints::of(graph, &lowering, tree);
        let frames_at_zero = JointFrames::of(tree);
        let placed = Placed::of(graph, &lowering, tree, &joints, &frames_at_zero);
        let columns = placed.columns(graph, tree, &joints.nodes);
        let coordinates = tree.coordinates();
        let zero = graph.constant_vector([0.0; 3]);
        let zero_twist = Twist {
            linear: zero,
            angular: zero,
        };
        let mut poses = Vec::with_capacity(tree.frames.len());
        let mut spatial = Vec::with_capacity(tree.frames.len());
        let mut paths = Vec::with_capacity(tree.frames.len());
        for frame in &tree.frames {
            let site = FrameSite {
                lowering: &lowering,
                tree,
                coordinates: &coordinates,
                nodes: &joints.nodes,
                frames_at_zero: &frames_at_zero,
            };
            let (pose, frame_columns) = placed.frame(graph, site, frame, &columns, zero_twist);
            let path: Vec<PathColumn> = match frame.parent {
                None => Vec::new(),
                Some(j) => placed.suffix_columns(graph, site, frame, j),
            }
            .into_iter()
            .map(|(joint, suffix)| PathColumn {
                coordinate: coordinates[joint],
                suffix,
                adjoint: graph.inverse_adjoint(&pose, &columns[joint]),
            })
            .collect();
            poses.push(pose);
            spatial.push(frame_columns);
            paths.push(path);
        }
        Self {
            poses,
            spatial,
            paths,
            mimic_angles: joints.mimic_angles,
        }
    }

    /// The nodes of every frame's J^b (as [`TreeKinematics::body_outputs`])
    /// with each frame's columns split between the routes where that costs
    /// least beside `shared` (outputs computed anyway: the poses and J^s, or
    /// none): the `cut` joints nearest the frame from the suffix route, the
    /// rest as Ad⁻¹_{g_k} of their J^s columns. Near its frame a column is
    /// constants and sparse products by the suffix route; near the base the
    /// adjoint reuses the prefix products J^s already has. Each frame's cut
    /// is chosen with the others held (frames share little), twice over.
    pub fn cheapest_body(&self, graph: &mut Graph, shared: &[NodeId]) -> Vec<NodeId> {
        let mut cuts: Vec<usize> = self.paths.iter().map(Vec::len).collect();
        let cost = |graph: &mut Graph, cuts: &[usize]| {
            let mut outputs = shared.to_vec();
            outputs.extend(self.body_outputs(graph, cuts));
            graph.cost(&graph.live(outputs.iter().copied())).flops()
        };
        let mut best = cost(graph, &cuts);
        for _ in 0..2 {
            for frame in 0..cuts.len() {
                for cut in 0..=self.paths[frame].len() {
                    let mut trial = cuts.clone();
                    trial[frame] = cut;
                    let trial_cost = cost(graph, &trial);
                    if trial_cost < best {
                        best = trial_cost;
                        cuts = trial;
                    }
                }
            }
        }
        self.body_outputs(graph, &cuts)
    }

    /// The nodes of every frame's pose: R by rows, then p, frame after frame.
    pub fn pose_outputs(&self) -> Vec<NodeId> {
        self.poses
            .iter()
            .flat_map(|pose| {
                let mut out: Vec<NodeId> = pose.rotation.iter().flatten().copied().collect();
                out.extend(pose.translation);
                out
            })
            .collect()
    }

    /// The nodes of every frame's J^s, column by column, frame after frame.
    pub fn spatial_outputs(&self) -> Vec<NodeId> {
        self.spatial
            .iter()
            .flatten()
            .flat_map(Twist::entries)
            .collect()
    }

    /// The nodes of every frame's J^b, column by column, frame after
    /// frame: of each frame's path (frame to base) the first `cuts[k]`
    /// joints' columns by the suffix route, the others' as Ad⁻¹_{g_k} of
    /// their J^s columns (`cuts` all 0: J^b_k = Ad⁻¹_{g_k} J^s_k; a cut past
    /// the path's end: the suffix route alone).
    pub fn body_outputs(&self, graph: &mut Graph, cuts: &[usize]) -> Vec<NodeId> {
        let dof = self.spatial.first().map_or(0, Vec::len);
        let mut outputs = Vec::new();
        for (path, &cut) in self.paths.iter().zip(cuts) {
            let columns = sum_columns(graph, dof, path, cut);
            outputs.extend(columns.iter().flat_map(Twist::entries));
        }
        outputs
    }
}

/// One joint's column of a frame's J^b by both routes.
#[derive(Clone, Debug)]
struct PathColumn {
    /// The column it adds to (its master's for a mimic).
    coordinate: usize,
    /// From the frame back ([`Suffix`]).
    suffix: Twist,
    /// Ad⁻¹_{g_k} of its J^s column.
    adjoint: Twist,
}

/// The N columns of J^b_k from `path` (frame to base): the first `cut`
/// joints' by the suffix route, the others' by the adjoint.
fn sum_columns(graph: &mut Graph, dof: usize, path: &[PathColumn], cut: usize) -> Vec<Twist> {
    let zero = graph.constant_vector([0.0; 3]);
    let mut columns = vec![
        Twist {
            linear: zero,
            angular: zero,
        };
        dof
    ];
    for (depth, joint) in path.iter().enumerate() {
        let part = if depth < cut {
            joint.suffix
        } else {
            joint.adjoint
        };
        let sum = &mut columns[joint.coordinate];
        *sum = Twist {
            linear: graph.add_vectors(sum.linear, part.linear),
            angular: graph.add_vectors(sum.angular, part.angular),
        };
    }
    columns
}

/// Each joint of a tree placed at θ: M_j, its current axis ω'_j, its
/// anchor o_j and b_j (where its own motion leaves the anchor).
struct Placed {
    rotations: Vec<Matrix>,
    axes: Vec<Vector>,
    anchors: Vec<Vector>,
    moved: Vec<Vector>,
    /// What the suffix route reads of each joint.
    suffix: Suffix,
}

/// What [`Placed::frame`] reads besides the placed joints.
#[derive(Clone, Copy)]
struct FrameSite<'a> {
    lowering: &'a Lowering,
    tree: &'a Tree,
    /// Each joint's index in θ.
    coordinates: &'a [usize],
    nodes: &'a [JointNodes],
    frames_at_zero: &'a JointFrames,
}

impl Placed {
    /// Every joint of `tree` placed, parents first.
    fn of(
        graph: &mut Graph,
        lowering: &Lowering,
        tree: &Tree,
        joints: &TreeJoints,
        frames_at_zero: &JointFrames,
    ) -> Self {
        // M_j = M_{p(j)} L_j Rot_k(θ_j), the current axis ω'_j (column k of
        // M_{p(j)} L_j), the anchors o_j and b_j = o_j + R̄_{p(j)} d_j.
        let TreeJoints { nodes, angles, .. } = joints;
        let identity = graph.identity_pose().rotation;
        let mut rotations: Vec<Matrix> = Vec::with_capacity(nodes.len());
        let mut axes: Vec<Vector> = Vec::with_capacity(nodes.len());
        let mut anchors: Vec<Vector> = Vec::with_capacity(nodes.len());
        let mut moved: Vec<Vector> = Vec::with_capacity(nodes.len());
        let mut suffix = Suffix::default();
        for (index, joint) in nodes.iter().enumerate() {
            let parent = tree.joints[index].parent;
            let above = parent.map_or(identity, |p| rotations[p]);
            let local = graph.constant_matrix(frames_at_zero.local[index]);
            let turned = graph.mat_mat(&above, &local);
            let k = frames_at_zero.axis[index];
            let axis = [turned[0][k], turned[1][k], turned[2][k]];
            let anchor = match parent {
                None => {
                    suffix.links.push(graph.constant_vector([0.0; 3]));
                    lowering.point(graph, &joint.anchor)
                }
                Some(p) => {
                    let link = lowering.link(graph, &joint.anchor, &nodes[p].anchor);
                    let link = frames_at_zero.to_local(graph, p, link, tree.snap);
                    suffix.links.push(link);
                    let link = graph.mat_vec(&rotations[p], link);
                    graph.add_vectors(moved[p], link)
                }
            };
            let distance = displacement(
                graph,
                lowering,
                &tree.joints[index].joint.motion,
                &angles[index],
            );
            suffix.distances.push(distance);
            suffix.axis.push(k);
            let after = match distance {
                Some(distance) => {
                    let d = graph.scale(distance, axis);
                    graph.add_vectors(anchor, d)
                }
                None => anchor,
            };
            let (rotation, step) = match tree.joints[index].joint.motion {
                Motion::Prismatic { .. } => (turned, local),
                _ => {
                    let mut unit = [0.0; 3];
                    unit[k] = 1.0;
                    let about = rotation_about(graph, angles[index].sin, angles[index].cos, unit);
                    (
                        graph.mat_mat(&turned, &about),
                        graph.mat_mat(&local, &about),
                    )
                }
            };
            suffix.steps.push(step);
            rotations.push(rotation);
            axes.push(axis);
            anchors.push(anchor);
            moved.push(after);
        }
        Self {
            rotations,
            axes,
            anchors,
            moved,
            suffix,
        }
    }

    /// The column of J^b_k of every joint on the path from joint `j`
    /// (`frame`'s) to the base, in that order, each with its joint, by the
    /// suffix route.
    fn suffix_columns(
        &self,
        graph: &mut Graph,
        site: FrameSite,
        frame: &Frame,
        j: usize,
    ) -> Vec<(usize, Twist)> {
        let FrameSite {
            lowering,
            tree,
            nodes,
            frames_at_zero,
            ..
        } = site;
        let link = lowering.link(graph, &frame.home_pose.translation, &nodes[j].anchor);
        let link = frames_at_zero.to_local(graph, j, link, tree.snap);
        let local = frames_at_zero.rotation_to_local(j, &frame.home_pose.rotation, tree.snap);
        let local = graph.constant_matrix(local);
        self.suffix.columns(graph, tree, nodes, j, (local, link))
    }

    /// Each joint's spatial column, once, scaled for a mimic.
    fn columns(&self, graph: &mut Graph, tree: &Tree, nodes: &[JointNodes]) -> Vec<Twist> {
        nodes
            .iter()
            .enumerate()
            .map(|(index, joint)| {
                let column = joint_column(
                    graph,
                    joint,
                    |_, _| self.axes[index],
                    |graph, angular| graph.cross(self.anchors[index], angular),
                );
                match &tree.joints[index].mimic {
                    Some(coupling) => {
                        let factor = graph.constant(coupling.multiplier);
                        Twist {
                            linear: graph.scale(factor, column.linear),
                            angular: graph.scale(factor, column.angular),
                        }
                    }
                    None => column,
                }
            })
            .collect()
    }

    /// The pose of `frame` and its spatial Jacobian (the columns of the
    /// joints on its path, added per coordinate; the others `zero_twist`).
    fn frame(
        &self,
        graph: &mut Graph,
        site: FrameSite,
        frame: &Frame,
        columns: &[Twist],
        zero_twist: Twist,
    ) -> (Pose, Vec<Twist>) {
        let FrameSite {
            lowering,
            tree,
            coordinates,
            nodes,
            frames_at_zero,
        } = site;
        let pose = match frame.parent {
            None => Pose {
                rotation: graph.constant_matrix(frame.home_pose.rotation),
                translation: lowering.point(graph, &frame.home_pose.translation),
            },
            Some(j) => {
                let link = lowering.link(graph, &frame.home_pose.translation, &nodes[j].anchor);
                let link = frames_at_zero.to_local(graph, j, link, tree.snap);
                let link = graph.mat_vec(&self.rotations[j], link);
                let local =
                    frames_at_zero.rotation_to_local(j, &frame.home_pose.rotation, tree.snap);
                let local = graph.constant_matrix(local);
                Pose {
                    rotation: graph.mat_mat(&self.rotations[j], &local),
                    translation: graph.add_vectors(self.moved[j], link),
                }
            }
        };
        let mut frame_columns = vec![zero_twist; tree.dof()];
        for joint in tree.path_to(frame.parent) {
            let sum = &mut frame_columns[coordinates[joint]];
            *sum = Twist {
                linear: graph.add_vectors(sum.linear, columns[joint].linear),
                angular: graph.add_vectors(sum.angular, columns[joint].angular),
            };
        }
        (pose, frame_columns)
    }
}

/// What the suffix route reads of each joint j: S_j = L_j Rot_k(θ_j), so
/// that M_j = M_{p(j)} S_j; the constant link ℓ_j = C_{p(j)}ᵀ (a_j − a_{p(j)});
/// the distance its own motion moves its anchor along its axis; its axis k.
///
/// With T_m = M_mᵀ R_k (frame k's rotation seen from joint m's frame) and
/// w_m = M_mᵀ (p_k − o_m) (the frame's origin from joint m's anchor, in
/// joint m's frame), joint m's column of J^b_k = Ad⁻¹_{g_k} J^s_k is
/// [T_mᵀ (e_k × w_m) + h T_mᵀ e_k; T_mᵀ e_k] (or [T_mᵀ e_k; 0] for a slide):
/// the axis is e_k in its own frame, so ω^b is a row of T_m. At the frame's
/// joint j, T_j is the constant C_jᵀ R0_k and w_j = C_jᵀ (p0_k − a_j) + d_j e_k;
/// towards the base, T_{p(c)} = S_c T_c and w_{p(c)} = S_c w_c + ℓ_c + d_{p(c)} e_k.
#[derive(Default)]
struct Suffix {
    steps: Vec<Matrix>,
    links: Vec<Vector>,
    distances: Vec<Option<NodeId>>,
    axis: Vec<usize>,
}

impl Suffix {
    /// The column of every joint on the path from joint `j` (the frame's)
    /// to the base, in that order, each with its joint, given
    /// (C_jᵀ R0_k, C_jᵀ (p0_k − a_j)).
    fn columns(
        &self,
        graph: &mut Graph,
        tree: &Tree,
        nodes: &[JointNodes],
        j: usize,
        (rotation, link): (Matrix, Vector),
    ) -> Vec<(usize, Twist)> {
        let mut columns = Vec::new();
        let mut seen = rotation;
        let mut lever = self.displaced(graph, j, link);
        let mut current = j;
        loop {
            let k = self.axis[current];
            let angular = seen[k];
            let mut column = match nodes[current].kind {
                TwistKind::Prismatic(_) => Twist {
                    linear: angular,
                    angular: graph.constant_vector([0.0; 3]),
                },
                kind => {
                    let mut unit = [0.0; 3];
                    unit[k] = 1.0;
                    let unit = graph.constant_vector(unit);
                    let moment = graph.cross(unit, lever);
                    let mut linear = graph.mat_t_vec(&seen, moment);
                    if let TwistKind::Helical(pitch) = kind {
                        let screw = graph.scale(pitch, angular);
                        linear = graph.add_vectors(linear, screw);
                    }
                    Twist { linear, angular }
                }
            };
            if let Some(coupling) = &tree.joints[current].mimic {
                let factor = graph.constant(coupling.multiplier);
                column = Twist {
                    linear: graph.scale(factor, column.linear),
                    angular: graph.scale(factor, column.angular),
                };
            }
            columns.push((current, column));
            let Some(parent) = tree.joints[current].parent else {
                return columns;
            };
            let step = self.steps[current];
            seen = graph.mat_mat(&step, &seen);
            let turned = graph.mat_vec(&step, lever);
            let linked = graph.add_vectors(turned, self.links[current]);
            lever = self.displaced(graph, parent, linked);
            current = parent;
        }
    }

    /// `v` + d_j e_k: the joint's own displacement along its axis added.
    fn displaced(&self, graph: &mut Graph, j: usize, mut v: Vector) -> Vector {
        if let Some(distance) = self.distances[j] {
            let k = self.axis[j];
            v[k] = graph.add(v[k], distance);
        }
        v
    }
}

/// Every joint of a tree as nodes, each anchor chosen against its parent's.
pub(super) struct TreeJoints {
    /// Each joint's nodes, in the tree's order.
    pub(super) nodes: Vec<JointNodes>,
    /// Each joint's angle (a mimic's from its master's).
    angles: Vec<JointAngle>,
    /// The angle slots beyond θ, in order.
    pub(super) mimic_angles: Vec<MimicAngle>,
}

impl TreeJoints {
    /// The joints of `tree`, their terms lowered by `lowering`.
    pub(super) fn of(graph: &mut Graph, lowering: &Lowering, tree: &Tree) -> Self {
        let coordinates = tree.coordinates();
        let dof = tree.dof();
        let mut mimic_angles = Vec::new();
        let mut nodes: Vec<JointNodes> = Vec::with_capacity(tree.joints.len());
        let mut angles: Vec<JointAngle> = Vec::with_capacity(tree.joints.len());
        for (index, tree_joint) in tree.joints.iter().enumerate() {
            let angle = JointAngle::of(
                graph,
                tree,
                index,
                coordinates[index],
                dof,
                &mut mimic_angles,
            );
            let previous = tree_joint
                .parent
                .map_or_else(zero_vector, |parent| nodes[parent].anchor.clone());
            nodes.push(joint_nodes(
                graph,
                lowering,
                &tree_joint.joint.motion,
                &angle,
                &previous,
            ));
            angles.push(angle);
        }
        Self {
            nodes,
            angles,
            mimic_angles,
        }
    }
}

/// A joint's angle θ, sin θ and cos θ as nodes.
struct JointAngle {
    angle: NodeId,
    sin: NodeId,
    cos: NodeId,
}

impl JointAngle {
    /// Of joint `index`, at `coordinate` in θ (its master's for a mimic).
    fn of(
        graph: &mut Graph,
        tree: &Tree,
        index: usize,
        coordinate: usize,
        dof: usize,
        mimic_angles: &mut Vec<MimicAngle>,
    ) -> Self {
        let theta = graph.angle(coordinate);
        let Some(coupling) = &tree.joints[index].mimic else {
            return JointAngle {
                angle: theta,
                sin: graph.sin(coordinate),
                cos: graph.cos(coordinate),
            };
        };
        let (a, b) = (coupling.multiplier, coupling.offset);
        let factor = graph.constant(a);
        let scaled = graph.mul(factor, theta);
        let shift = graph.constant(b);
        let angle = graph.add(scaled, shift);
        let revolves = !matches!(tree.joints[index].joint.motion, Motion::Prismatic { .. });
        if !revolves {
            return JointAngle {
                angle,
                sin: theta,
                cos: theta,
            };
        }
        if a.abs() == 1.0 {
            // sin(±θ + b) = ±sin θ cos b + cos θ sin b, cos(±θ + b) = cos θ cos b ∓ sin θ sin b.
            let master_sin = graph.sin(coordinate);
            let sin = if a < 0.0 {
                graph.neg(master_sin)
            } else {
                master_sin
            };
            let cos = graph.cos(coordinate);
            if b == 0.0 {
                return JointAngle { angle, sin, cos };
            }
            let (sb, cb) = b.sin_cos();
            let (sb, cb) = (graph.constant(sb), graph.constant(cb));
            let (sin_cb, cos_sb) = (graph.mul(sin, cb), graph.mul(cos, sb));
            let (cos_cb, sin_sb) = (graph.mul(cos, cb), graph.mul(sin, sb));
            return JointAngle {
                angle,
                sin: graph.add(sin_cb, cos_sb),
                cos: graph.sub(cos_cb, sin_sb),
            };
        }
        let slot = dof + mimic_angles.len();
        mimic_angles.push(MimicAngle {
            master: coordinate,
            multiplier: a,
            offset: b,
        });
        JointAngle {
            angle,
            sin: graph.sin(slot),
            cos: graph.cos(slot),
        }
    }
}

/// One joint's nodes, its anchor chosen against its parent's `previous`.
fn joint_nodes(
    graph: &mut Graph,
    lowering: &Lowering,
    motion: &Motion,
    angle: &JointAngle,
    previous: &crate::model::TermVector,
) -> JointNodes {
    match motion {
        Motion::Prismatic { direction } => {
            let direction = graph.constant_vector(*direction);
            JointNodes {
                axis: graph.constant_vector([0.0; 3]),
                anchor: previous.clone(),
                rotation: graph.identity_pose().rotation,
                displacement: Some(graph.scale(angle.angle, direction)),
                kind: TwistKind::Prismatic(direction),
            }
        }
        Motion::Revolute { axis, point } => JointNodes {
            axis: graph.constant_vector(*axis),
            anchor: anchor_on_axis(axis, point, previous),
            rotation: rotation_about(graph, angle.sin, angle.cos, *axis),
            displacement: None,
            kind: TwistKind::Revolute,
        },
        Motion::Helical { axis, point, pitch } => {
            let pitch = lower_term(graph, &lowering.parameters, pitch);
            let advance = graph.mul(pitch, angle.angle);
            let omega = graph.constant_vector(*axis);
            JointNodes {
                axis: omega,
                anchor: anchor_on_axis(axis, point, previous),
                rotation: rotation_about(graph, angle.sin, angle.cos, *axis),
                displacement: Some(graph.scale(advance, omega)),
                kind: TwistKind::Helical(pitch),
            }
        }
    }
}

/// The distance a joint's own motion moves its anchor along its axis:
/// θ for a prismatic joint, h θ for a helical one.
fn displacement(
    graph: &mut Graph,
    lowering: &Lowering,
    motion: &Motion,
    angle: &JointAngle,
) -> Option<NodeId> {
    match motion {
        Motion::Prismatic { .. } => Some(angle.angle),
        Motion::Helical { pitch, .. } => {
            let pitch = lower_term(graph, &lowering.parameters, pitch);
            Some(graph.mul(pitch, angle.angle))
        }
        Motion::Revolute { .. } => None,
    }
}

type Rotation = [[f64; 3]; 3];

fn transpose(m: &Rotation) -> Rotation {
    core::array::from_fn(|i| core::array::from_fn(|j| m[j][i]))
}

fn product(a: &Rotation, b: &Rotation) -> Rotation {
    core::array::from_fn(|i| core::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

/// Each joint's frame at θ = 0, C_j, a rotation that takes the coordinate
/// axis e_k (k = `axis[j]`) to the joint's axis (or direction) in the base
/// frame, chosen so that C_j = C_{p(j)} L_j with L_j (`local[j]`) the
/// identity or a sign flip whenever the axis is a coordinate axis of the
/// parent's frame (most URDF joints), otherwise the shortest rotation that
/// tilts it there ([`screwgen_urdf::rules::joint_frames`], which the
/// validation used to snap the tree's numbers the same way). Then
/// exp(ω̂_j θ) = C_j Rot_k(θ) C_jᵀ, and composing
/// M_j = R̄_j C_j = M_{p(j)} L_j Rot_k(θ) costs a rotation about a
/// coordinate axis (12 multiplications) instead of a product of two
/// general rotations (27).
struct JointFrames {
    frames: Vec<Rotation>,
    local: Vec<Rotation>,
    axis: Vec<usize>,
}

impl JointFrames {
    fn of(tree: &Tree) -> Self {
        let axes: Vec<(Option<usize>, [f64; 3])> = tree
            .joints
            .iter()
            .map(|joint| {
                let direction = match &joint.joint.motion {
                    Motion::Revolute { axis, .. } | Motion::Helical { axis, .. } => *axis,
                    Motion::Prismatic { direction } => *direction,
                };
                (joint.parent, direction)
            })
            .collect();
        let frames = screwgen_urdf::rules::joint_frames(&axes, tree.snap);
        Self {
            frames: frames.iter().map(|f| f.frame).collect(),
            local: frames.iter().map(|f| f.local).collect(),
            axis: frames.iter().map(|f| f.axis).collect(),
        }
    }

    /// C_jᵀ v for a vector of the base frame at θ = 0, its constants snapped.
    fn to_local(&self, graph: &mut Graph, joint: usize, v: Vector, snap: f64) -> Vector {
        let seen = graph.constant_matrix(transpose(&self.frames[joint]));
        let local = graph.mat_vec(&seen, v);
        local.map(|x| match graph.as_constant(x) {
            Some(value) if value.abs() <= snap => graph.zero(),
            _ => x,
        })
    }

    /// C_jᵀ R for a rotation of the base frame at θ = 0, snapped.
    fn rotation_to_local(&self, joint: usize, rotation: &Rotation, snap: f64) -> Rotation {
        screwgen_urdf::rules::snap_rotation(
            product(&transpose(&self.frames[joint]), rotation),
            snap,
        )
    }
}
