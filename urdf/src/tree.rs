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
    child, parse, read_robot, unsupported, JointNode, Reader, Robot, Transform, SUPPORTED,
};
use crate::error::{Diagnostic, Subject, UrdfError};
use crate::model::{UrdfFrame, UrdfMimic, UrdfTree, UrdfTreeJoint};
use crate::rules::{list, suggest};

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
                list(frames, ", ")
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
    let asked = std::iter::once((Subject::Base, base)).chain(
        frames
            .iter()
            .enumerate()
            .map(|(i, &f)| (Subject::Frame(i), f)),
    );
    for (index, (subject, link)) in asked.enumerate() {
        if !robot.link_names.contains(&link) {
            reader
                .diagnostics
                .push(Diagnostic::about(subject, robot.no_link(link)));
        } else if index > 0 && frames[..index - 1].contains(&link) {
            reader.diagnostics.push(Diagnostic::about(
                subject,
                format!("link `{link}` is listed twice in `frames`"),
            ));
        }
    }
}

/// Which joints are on the path from `base` to a frame; a frame not below
/// `base` is an error.
fn needed_joints(reader: &mut Reader, robot: &Robot, base: &str, frames: &[&str]) -> Vec<bool> {
    let mut needed = vec![false; robot.joints.len()];
    for (i, &frame) in frames.iter().enumerate() {
        let mut link = frame;
        let mut path = Vec::new();
        while link != base {
            match robot.parent_joint.get(link) {
                Some(&index) => {
                    path.push(index);
                    link = robot.joints[index].parent;
                }
                None => {
                    let message = robot.not_below(frame, base);
                    reader
                        .diagnostics
                        .push(Diagnostic::about(Subject::Frame(i), message));
                    path.clear();
                    break;
                }
            }
        }
        for index in path {
            needed[index] = true;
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
        let position = self.reader.at(first.range());
        let (mut multiplier, mut offset) = (1.0, 0.0);
        let mut chain = vec![index];
        let mut at = index;
        let root = loop {
            let mimic = child(joints[at].node, "mimic").expect("a mimic joint");
            let what = format!("joint `{}`: mimic", joints[at].name);
            let Some(name) = self.reader.required(mimic, "joint", &what) else {
                return;
            };
            let (Some(a), Some(b)) = (
                self.reader.number_or(mimic, "multiplier", 1.0, &what),
                self.reader.number_or(mimic, "offset", 0.0, &what),
            ) else {
                return;
            };
            // θ = m θ_at + o and θ_at = a θ_next + b: θ = m a θ_next + (m b + o).
            offset += multiplier * b;
            multiplier *= a;
            let Some(next) = joints.iter().position(|j| j.name == name) else {
                let names: Vec<&str> = joints.iter().map(|j| j.name).collect();
                let suggestion = suggest(name, &names)
                    .map(|meant| format!(" (did you mean `{meant}`?)"))
                    .unwrap_or_default();
                let message = format!(
                    "joint `{}` mimics `{name}`, which is not a joint of the URDF{suggestion}",
                    joints[at].name
                );
                self.reader.error(mimic.range(), message);
                return;
            };
            if let Some(start_of_loop) = chain.iter().position(|&j| j == next) {
                // One error per loop: at the first of its joints on the
                // tree when this joint is on it, else at this joint.
                let members = &chain[start_of_loop..];
                let first_on_tree = members
                    .iter()
                    .copied()
                    .filter(|&j| self.output_index[j].is_some())
                    .min();
                if start_of_loop == 0 && first_on_tree != Some(index) {
                    return;
                }
                chain.push(next);
                let names: Vec<String> = chain
                    .iter()
                    .map(|&j| format!("`{}`", joints[j].name))
                    .collect();
                let message = format!(
                    "the mimic joints {} form a loop; a mimic follows a joint that is not one",
                    names.join(" → ")
                );
                self.reader.error(first.range(), message);
                return;
            }
            if joints[next].kind == "fixed" {
                let message = format!(
                    "joint `{}` mimics `{name}`, a fixed joint; a mimic follows a moving joint",
                    joints[at].name
                );
                self.reader.error(mimic.range(), message);
                return;
            }
            chain.push(next);
            match child(joints[next].node, "mimic") {
                Some(_) => at = next,
                None => break next,
            }
        };
        let Some(master) = self.output_index[root] else {
            let via = match chain.len() {
                2 => String::new(),
                _ => format!(" (through {})", {
                    let names: Vec<String> = chain[1..chain.len() - 1]
                        .iter()
                        .map(|&j| format!("`{}`", joints[j].name))
                        .collect();
                    names.join(", ")
                }),
            };
            let message = format!(
                "joint `{}` mimics `{}`{via}, which is not on the tree: it moves none of \
                 the listed frames; list a link behind it in `frames`",
                joints[index].name, joints[root].name
            );
            self.reader.error(first.range(), message);
            return;
        };
        self.joints[output].mimic = Some(UrdfMimic {
            master,
            multiplier,
            offset,
            position: Some(position),
        });
    }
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
