//! The kinematic tree of a URDF from one link to several.
//!
//! The tree holds the joints on the paths from `base` to the listed links;
//! a joint that moves none of them is not looked at. Each link's pose at
//! θ = 0 in the base frame is the product of the `<origin>`s from `base`
//! (as for a serial chain, [`read_chain`](crate::read_chain)), so a fixed joint only moves
//! what is behind it: its origin is folded into the axes of the joints after
//! it and into g0 of the frames after it. A moving joint's parent is the
//! nearest moving joint above it, a frame's the nearest moving joint above
//! its link (`None`: the frame does not move).
//!
//! **The order of the joints** (and so of θ and `JOINT_NAMES`): depth-first
//! from `base`, the children of a link in the order the file writes their
//! joints. Parents come before their children, and a branch's joints are
//! consecutive.
//!
//! **Mimic joints**: `<mimic joint="m" multiplier="a" offset="b"/>` on a
//! moving joint makes θ = a · θ_m + b (`multiplier` defaults to 1, `offset`
//! to 0); the joint then has no entry in θ. A mimic of a mimic is resolved
//! to the root master, the couplings composed (θ = a a' θ_m' + a b' + b);
//! masters that mimic each other in a loop are an error, and so is a root
//! master that is not on the tree (it would be a variable that moves none
//! of the frames). A `<mimic>` on a `fixed` joint is ignored: the joint is
//! fixed (TALOS's grippers have such leftovers, which ROS ignores too).

use std::collections::HashMap;

use crate::document::{
    child, clipped, parse, read_robot, shortened, unsupported, JointNode, Reader, Robot, Transform,
    LISTED, SUPPORTED,
};
use crate::error::{Diagnostic, Subject, UrdfError};
use crate::model::{UrdfFrame, UrdfMimic, UrdfTree, UrdfTreeJoint};

/// The tree of the URDF `text` from link `base` to the links `frames`.
///
/// The numbers are as the file gives them, converted to the base frame;
/// [`UrdfTree::checked`] applies the rules and the snapping.
///
/// # Errors
/// Every problem found: XML syntax, missing attributes, malformed numbers, a
/// `base` or a `frames` entry that is not a link (with the closest link
/// suggested), a link listed twice, a frame not below `base`, a negative
/// `velocity` or `effort`, joints a
/// product of exponentials cannot hold (`floating`, `planar`), a mimic
/// whose master is not a joint, is fixed, is not on the tree, or mimics
/// back in a loop, and a tree without a moving joint.
///
/// # Example
///
/// ```
/// use screwgen_urdf::read_tree;
///
/// let urdf = r#"<robot name="gripper">
///   <link name="palm"/> <link name="left"/> <link name="right"/>
///   <joint name="left_slide" type="prismatic">
///     <parent link="palm"/> <child link="left"/> <axis xyz="0 1 0"/>
///     <limit lower="0" upper="0.04" effort="1" velocity="1"/>
///   </joint>
///   <joint name="right_slide" type="prismatic">
///     <parent link="palm"/> <child link="right"/> <axis xyz="0 -1 0"/>
///     <mimic joint="left_slide"/>
///   </joint>
/// </robot>"#;
/// let tree = read_tree(urdf, "palm", &["left", "right"]).unwrap();
/// assert_eq!(tree.joints.len(), 2);
/// assert_eq!(tree.joints[1].mimic.as_ref().unwrap().master, 0);
/// assert_eq!(tree.frames[1].parent, Some(1));
///
/// let error = read_tree(urdf, "palm", &["lfet"]).unwrap_err();
/// assert_eq!(
///     error.message(),
///     "no link `lfet` in the URDF (did you mean `left`?); its links are `palm`, `left`, `right`"
/// );
/// ```
pub fn read_tree(text: &str, base: &str, frames: &[&str]) -> Result<UrdfTree, UrdfError> {
    let document = parse(text)?;
    let mut reader = Reader::new(&document);
    let Some(robot) = read_robot(&mut reader) else {
        return Err(reader.failure());
    };
    check_links(&mut reader, &robot, base, frames);
    if !reader.diagnostics.is_empty() {
        return Err(reader.failure());
    }
    let needed = needed_joints(&mut reader, &robot, base, frames);
    if !reader.diagnostics.is_empty() {
        return Err(reader.failure());
    }
    let order = depth_first(&robot, base, &needed);
    let mut builder = Builder {
        reader,
        robot: &robot,
        link_pose: HashMap::from([(base, Transform::IDENTITY)]),
        moving_parent: HashMap::from([(base, None)]),
        output_index: vec![None; robot.joints.len()],
        resolution: vec![Resolution::Unknown; robot.joints.len()],
        joints: Vec::new(),
        moving: Vec::new(),
    };
    for &index in &order {
        builder.joint(index);
    }
    for &index in &order {
        builder.mimic(index);
    }
    let Builder {
        mut reader,
        link_pose,
        moving_parent,
        mut joints,
        moving,
        ..
    } = builder;
    if !reader.diagnostics.is_empty() {
        return Err(reader.failure());
    }
    let bodies = crate::inertial::bodies(&mut reader, &robot, &moving);
    if !reader.diagnostics.is_empty() {
        return Err(reader.failure());
    }
    for (tree_joint, (inertial, parts)) in joints.iter_mut().zip(bodies) {
        tree_joint.joint.inertial = inertial;
        tree_joint.joint.link_inertials = parts;
    }
    if joints.is_empty() {
        return Err(UrdfError::new(vec![Diagnostic::about(
            Subject::Frame(0),
            format!(
                "no moving joint between link `{base}` and the links {}",
                shortened(frames)
            ),
        )]));
    }
    let frames = frames
        .iter()
        .map(|&name| {
            let pose = link_pose.get(name).copied().unwrap_or(Transform::IDENTITY);
            UrdfFrame {
                name: name.to_string(),
                parent: moving_parent.get(name).copied().flatten(),
                home_pose: pose.pose(),
            }
        })
        .collect();
    Ok(UrdfTree { joints, frames })
}

/// `base` and every frame must be a link, and a frame is listed once.
fn check_links(reader: &mut Reader, robot: &Robot, base: &str, frames: &[&str]) {
    if frames.is_empty() {
        reader.diagnostics.push(Diagnostic::about(
            Subject::Frame(0),
            "`frames` is empty: list the links whose poses the tree computes",
        ));
        return;
    }
    let asked = std::iter::once((Subject::Base, base)).chain(
        frames
            .iter()
            .enumerate()
            .map(|(i, &f)| (Subject::Frame(i), f)),
    );
    let mut listed = std::collections::HashSet::new();
    for (index, (subject, link)) in asked.enumerate() {
        if !robot.link_set.contains(link) {
            let message = robot.no_link(reader, link);
            reader.diagnostics.push(Diagnostic::about(subject, message));
        } else if index > 0 && !listed.insert(link) {
            reader.diagnostics.push(Diagnostic::about(
                subject,
                format!("link `{link}` is listed twice in `frames`"),
            ));
        }
    }
}

/// Which joints are on the path from `base` to a frame; a frame not below
/// `base` is an error. Each walk up stops at a joint an earlier walk found
/// (on a path to `base`, or not): linear in the joints and frames.
fn needed_joints(reader: &mut Reader, robot: &Robot, base: &str, frames: &[&str]) -> Vec<bool> {
    let mut needed = vec![false; robot.joints.len()];
    let mut not_below = vec![false; robot.joints.len()];
    // Only the first few messages name the path (each walks to the root).
    let mut described = 0;
    for (i, &frame) in frames.iter().enumerate() {
        let mut link = frame;
        let mut path = Vec::new();
        let below = loop {
            if link == base {
                break true;
            }
            match robot.parent_joint.get(link) {
                Some(&index) if needed[index] => break true,
                Some(&index) if not_below[index] => break false,
                Some(&index) => {
                    path.push(index);
                    link = robot.joints[index].parent;
                }
                None => break false,
            }
        };
        if below {
            for index in path {
                needed[index] = true;
            }
        } else {
            for index in path {
                not_below[index] = true;
            }
            described += 1;
            let message = robot.not_below(frame, base, described <= LISTED);
            reader
                .diagnostics
                .push(Diagnostic::about(Subject::Frame(i), message));
        }
    }
    needed
}

/// The needed joints depth-first from `base`, children in file order.
fn depth_first(robot: &Robot, base: &str, needed: &[bool]) -> Vec<usize> {
    let mut children: HashMap<&str, Vec<usize>> = HashMap::new();
    for (index, joint) in robot.joints.iter().enumerate() {
        if needed[index] {
            children.entry(joint.parent).or_default().push(index);
        }
    }
    let mut order = Vec::new();
    let mut stack: Vec<usize> = children
        .get(base)
        .into_iter()
        .flatten()
        .rev()
        .copied()
        .collect();
    while let Some(index) = stack.pop() {
        order.push(index);
        let below = children
            .get(robot.joints[index].child)
            .into_iter()
            .flatten();
        stack.extend(below.rev());
    }
    order
}

/// The tree being built, joint by joint in depth-first order.
struct Builder<'r, 'a, 'input> {
    reader: Reader<'a, 'input>,
    robot: &'r Robot<'a, 'input>,
    /// Each link's pose at θ = 0 in the base frame.
    link_pose: HashMap<&'a str, Transform>,
    /// The index (in `joints`) of the nearest moving joint above each link.
    moving_parent: HashMap<&'a str, Option<usize>>,
    /// The index in `joints` of each URDF joint that moves.
    output_index: Vec<Option<usize>>,
    /// How far the mimic of each URDF joint is resolved.
    resolution: Vec<Resolution>,
    joints: Vec<UrdfTreeJoint>,
    /// The URDF index of each joint of `joints` and its child link's pose.
    moving: Vec<(usize, Transform)>,
}

impl<'a, 'input> Builder<'_, 'a, 'input> {
    /// URDF joint `index`, whose parent link was placed already.
    fn joint(&mut self, index: usize) {
        let joint: &JointNode = &self.robot.joints[index];
        let what = format!("joint `{}`", joint.name);
        let above = self.link_pose[joint.parent];
        let moving_parent = self.moving_parent[joint.parent];
        // Whatever goes wrong, the links below are placed (for their own errors).
        self.link_pose.insert(joint.child, above);
        self.moving_parent.insert(joint.child, moving_parent);
        if !SUPPORTED.contains(&joint.kind) {
            let message = unsupported(joint, "product-of-exponentials tree");
            self.reader.error(joint.node.range(), message);
            return;
        }
        let Some(origin) = self.reader.origin(joint.node, &what) else {
            return;
        };
        let frame = above.then(&origin);
        self.link_pose.insert(joint.child, frame);
        if joint.kind == "fixed" {
            return;
        }
        if let Some(moving) = self.reader.moving_joint(joint, &frame) {
            self.output_index[index] = Some(self.joints.len());
            self.moving.push((index, frame));
            self.moving_parent
                .insert(joint.child, Some(self.joints.len()));
            self.joints.push(UrdfTreeJoint {
                joint: moving,
                parent: moving_parent,
                mimic: None,
            });
        }
    }

    /// The `<mimic>` of URDF joint `index`, resolved to its root master.
    fn mimic(&mut self, index: usize) {
        let Some(output) = self.output_index[index] else {
            return;
        };
        let joints = &self.robot.joints;
        let Some(first) = child(joints[index].node, "mimic") else {
            return;
        };
        self.resolve(index);
        let Resolution::Follows {
            root,
            multiplier,
            offset,
            ..
        } = self.resolution[index]
        else {
            return;
        };
        let Some(master) = self.output_index[root] else {
            // The joints between, the first few of a long chain.
            let mut between = Vec::new();
            let mut at = index;
            while let Resolution::Follows { next, .. } = self.resolution[at] {
                if next == root {
                    break;
                }
                if between.len() == LISTED {
                    between.push("…".to_string());
                    break;
                }
                between.push(format!("`{}`", joints[next].name));
                at = next;
            }
            let via = match between.is_empty() {
                true => String::new(),
                false => format!(" (through {})", between.join(", ")),
            };
            let message = format!(
                "joint `{}` mimics `{}`{via}, which is not on the tree: it moves none of \
                 the listed frames; list a link behind it in `frames`",
                joints[index].name, joints[root].name
            );
            self.reader.error(first.range(), message);
            return;
        };
        let position = self.reader.at(first.range());
        self.joints[output].mimic = Some(UrdfMimic {
            master,
            multiplier,
            offset,
            position: Some(position),
        });
    }

    /// Resolves the mimic of URDF joint `index` (and of every joint its
    /// chain of masters passes) to the root master, each joint once: linear
    /// in the joints over all calls. A problem is reported once, at the
    /// joint where it is written; the joints whose chain passes it are then
    /// [`Resolution::Failed`] without a message of their own.
    fn resolve(&mut self, index: usize) {
        let joints = &self.robot.joints;
        // The joints walked, each with its coupling θ = a θ_next + b.
        let mut walk: Vec<(usize, f64, f64, usize)> = Vec::new();
        let mut at = index;
        let failed = loop {
            match self.resolution[at] {
                Resolution::Unknown => {}
                Resolution::OnWalk => {
                    self.report_loop(index, &walk, at);
                    break true;
                }
                Resolution::Failed => break true,
                Resolution::Root | Resolution::Follows { .. } => break false,
            }
            let master = self.master(at);
            if let Master::Root = master {
                self.resolution[at] = Resolution::Root;
                break false;
            }
            self.resolution[at] = Resolution::OnWalk;
            let Master::Follows(a, b, next) = master else {
                break true;
            };
            walk.push((at, a, b, next));
            at = next;
        };
        if failed {
            self.resolution[at] = match self.resolution[at] {
                Resolution::OnWalk => Resolution::Failed,
                other => other,
            };
            for &(joint, ..) in &walk {
                self.resolution[joint] = Resolution::Failed;
            }
            return;
        }
        // Composed from the root master down: θ_joint = a θ_next + b and
        // θ_next = m θ_root + o give θ_joint = a m θ_root + (a o + b).
        let mut failed = false;
        for &(joint, a, b, next) in walk.iter().rev() {
            let (root, m, o) = match self.resolution[next] {
                Resolution::Root => (next, 1.0, 0.0),
                Resolution::Follows {
                    root,
                    multiplier,
                    offset,
                    ..
                } => (root, multiplier, offset),
                _ => (next, f64::NAN, f64::NAN),
            };
            let (multiplier, offset) = (a * m, a * o + b);
            if failed {
                self.resolution[joint] = Resolution::Failed;
            } else if !(multiplier.is_finite() && offset.is_finite()) {
                let mimic = child(joints[joint].node, "mimic").map(|m| m.range());
                let message = format!(
                    "joint `{}`: mimic: composed with the mimics of its masters, the coupling \
                     to `{}` overflows: θ = {multiplier:e} · θ_master + {offset:e}; a \
                     coupling's multiplier and offset must stay finite",
                    joints[joint].name, joints[root].name
                );
                self.reader
                    .error(mimic.unwrap_or(joints[joint].node.range()), message);
                self.resolution[joint] = Resolution::Failed;
                failed = true;
            } else {
                self.resolution[joint] = Resolution::Follows {
                    next,
                    root,
                    multiplier,
                    offset,
                };
            }
        }
    }

    /// What the walk finds at URDF joint `at`: no `<mimic>` (a root
    /// master), a mimic of joint `next` with θ_at = a θ_next + b, or a
    /// problem with its `<mimic>` (reported here): a missing or malformed
    /// attribute, a master that is not a joint or is fixed.
    fn master(&mut self, at: usize) -> Master {
        let joints = &self.robot.joints;
        let Some(mimic) = child(joints[at].node, "mimic") else {
            return Master::Root;
        };
        let what = format!("joint `{}`: mimic", joints[at].name);
        let Some(name) = self.reader.required(mimic, "joint", &what) else {
            return Master::Failed;
        };
        let (Some(a), Some(b)) = (
            self.reader.number_or(mimic, "multiplier", 1.0, &what),
            self.reader.number_or(mimic, "offset", 0.0, &what),
        ) else {
            return Master::Failed;
        };
        let Some(&next) = self.robot.joint_index.get(name) else {
            let names: Vec<&str> = joints.iter().map(|j| j.name).collect();
            let suggestion = self
                .reader
                .suggest(name, &names)
                .map(|meant| format!(" (did you mean `{meant}`?)"))
                .unwrap_or_default();
            let message = format!(
                "joint `{}` mimics `{}`, which is not a joint of the URDF{suggestion}",
                clipped(joints[at].name),
                clipped(name)
            );
            self.reader.error(mimic.range(), message);
            return Master::Failed;
        };
        if joints[next].kind == "fixed" {
            let message = format!(
                "joint `{}` mimics `{name}`, a fixed joint; a mimic follows a moving joint",
                joints[at].name
            );
            self.reader.error(mimic.range(), message);
            return Master::Failed;
        }
        Master::Follows(a, b, next)
    }

    /// Reports the loop the walk from `index` (the joints `walk`) closed at
    /// joint `at`: once per loop, at the first of its joints on the tree,
    /// or at `index` (which leads into it) when none is.
    fn report_loop(&mut self, index: usize, walk: &[(usize, f64, f64, usize)], at: usize) {
        let joints = &self.robot.joints;
        let start = walk.iter().position(|&(j, ..)| j == at).unwrap_or(0);
        let members: Vec<usize> = walk[start..].iter().map(|&(j, ..)| j).collect();
        let first_on_tree = (members.iter().copied())
            .filter(|&j| self.output_index[j].is_some())
            .min();
        let chain: Vec<usize> = match first_on_tree {
            Some(first) => {
                let from = members.iter().position(|&j| j == first).unwrap_or(0);
                let mut chain = [&members[from..], &members[..from]].concat();
                chain.push(first);
                chain
            }
            None => {
                let mut chain: Vec<usize> = walk.iter().map(|&(j, ..)| j).collect();
                chain.push(at);
                chain
            }
        };
        let reported = first_on_tree.unwrap_or(index);
        let names: Vec<String> = chain
            .iter()
            .map(|&j| format!("`{}`", joints[j].name))
            .collect();
        let message = format!(
            "the mimic joints {} form a loop; a mimic follows a joint that is not one",
            names.join(" → ")
        );
        if let Some(mimic) = child(joints[reported].node, "mimic") {
            self.reader.error(mimic.range(), message);
        }
    }
}

/// What the walk of `Builder::resolve` finds at a joint.
enum Master {
    /// No `<mimic>`: a root master.
    Root,
    /// θ = a θ_next + b: (a, b, next).
    Follows(f64, f64, usize),
    /// A problem with its `<mimic>`, reported.
    Failed,
}

/// How far the mimic of a URDF joint is resolved.
#[derive(Clone, Copy)]
enum Resolution {
    /// Not looked at yet.
    Unknown,
    /// On the walk being resolved.
    OnWalk,
    /// Not a mimic: a root master.
    Root,
    /// θ = multiplier θ_root + offset; `next` is the joint it names.
    Follows {
        next: usize,
        root: usize,
        multiplier: f64,
        offset: f64,
    },
    /// A problem was reported on its chain of masters.
    Failed,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Rules;

    const GRIPPER: &str = r#"<robot name="gripper">
  <link name="palm"/> <link name="left"/> <link name="right"/> <link name="tip"/>
  <joint name="left_slide" type="prismatic">
    <parent link="palm"/> <child link="left"/> <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.05"/>
  </joint>
  <joint name="right_slide" type="prismatic">
    <parent link="palm"/> <child link="right"/> <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.05"/>
    <mimic joint="left_slide" multiplier="1" offset="1e-12"/>
  </joint>
  <joint name="pad" type="fixed">
    <parent link="right"/> <child link="tip"/> <origin xyz="0 -0.01 0.1"/>
  </joint>
</robot>"#;

    #[test]
    fn mimic_joints_keep_their_own_limits_and_position() {
        let tree = read_tree(GRIPPER, "palm", &["tip", "left"]).unwrap();
        let right = &tree.joints[1];
        assert_eq!(
            (right.joint.velocity, right.joint.effort),
            (Some(0.05), Some(20.0))
        );
        let mimic = right.mimic.as_ref().unwrap();
        assert_eq!((mimic.master, mimic.offset), (0, 1e-12));
        let at = mimic.position.as_ref().unwrap();
        assert!(GRIPPER[at.range.clone()].starts_with("<mimic joint=\"left_slide\""));
        assert_eq!((at.line, at.column), (10, 5));
        // The pad behind the fixed joint moves with the right slide.
        assert_eq!(tree.frames[0].parent, Some(1));
        assert_eq!(tree.frames[0].home_pose.translation, [0.0, -0.01, 0.1]);
        // Checked: the offset of 1e-12 snaps to 0, the rest is kept.
        let checked = tree.checked(Rules::default()).unwrap();
        assert_eq!(checked.joints[1].mimic.as_ref().unwrap().offset, 0.0);
        assert_eq!(checked.joints[1].joint, tree.joints[1].joint);
    }

    #[test]
    fn checking_reports_every_problem_where_it_is_written() {
        let bad = GRIPPER
            .replace("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 1 1\"/>")
            .replace(
                "<limit lower=\"0\" upper=\"0.04\" effort=\"20\" velocity=\"0.05\"/>\n    <mimic",
                "<limit lower=\"0.04\" upper=\"0\"/>\n    <mimic",
            );
        let error = read_tree(&bad, "palm", &["tip", "left"])
            .unwrap()
            .checked(Rules::default())
            .unwrap_err()
            .with_file("gripper.urdf");
        assert_eq!(
            error.to_string(),
            "gripper.urdf:4:48: joint 1 (`left_slide`): v must be a unit vector, found norm 1.414\n\
             gripper.urdf:9:5: joint 2 (`right_slide`): limits must be `[lower, upper]` with \
             lower ≤ upper, found [0.04, 0]"
        );
    }
}
