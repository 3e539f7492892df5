//! The serial chain of a URDF between two links, as a [`Description`].
//!
//! The conversion is numeric and done once: walking from `base` to `tip`,
//! each joint's frame in the base frame at θ = 0 is the product of the
//! `<origin>`s so far (`xyz`, then `rpy` as R = R_z(yaw) R_y(pitch)
//! R_x(roll)). A moving joint contributes its axis in the base frame (ω, or v
//! for a prismatic joint) and its frame's origin as the point q; a fixed
//! joint only moves the frames after it; the tip link's frame is g0.
//! `continuous` joints are revolute joints without limits; the `lower` and
//! `upper` of a `revolute` or `prismatic` joint's `<limit>` become its
//! limits. Joints off the chain (a gripper's fingers, say) are not looked at.
//!
//! The result is validated and snapped like the attribute syntax
//! ([`crate::validate::validate_description`]): a URDF that writes π/2 as
//! 1.57079632679 gives axes with 4.9e−12 where a 0 belongs, which snap.

use std::collections::HashMap;

use roxmltree::{Document, Node};

use crate::description::{
    Description, Diagnostic, JointDescription, Location, MotionDescription, Subject,
};

mod tree;

pub use tree::from_urdf_tree;

type Rotation = [[f64; 3]; 3];

/// A rigid transform (R, p).
#[derive(Clone, Copy)]
struct Transform {
    rotation: Rotation,
    translation: [f64; 3],
}

impl Transform {
    const IDENTITY: Transform = Transform {
        rotation: crate::description::IDENTITY,
        translation: [0.0; 3],
    };

    fn rotate(&self, v: [f64; 3]) -> [f64; 3] {
        let r = &self.rotation;
        [0, 1, 2].map(|i| r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2])
    }

    fn then(&self, next: &Transform) -> Transform {
        let mut rotation = [[0.0; 3]; 3];
        for (i, row) in rotation.iter_mut().enumerate() {
            for (j, entry) in row.iter_mut().enumerate() {
                *entry = (0..3)
                    .map(|k| self.rotation[i][k] * next.rotation[k][j])
                    .sum();
            }
        }
        let moved = self.rotate(next.translation);
        Transform {
            rotation,
            translation: [0, 1, 2].map(|i| self.translation[i] + moved[i]),
        }
    }

    /// Trans(xyz) Rot(rpy), with Rot(rpy) = R_z(yaw) R_y(pitch) R_x(roll).
    fn from_xyz_rpy(xyz: [f64; 3], [roll, pitch, yaw]: [f64; 3]) -> Transform {
        let (sr, cr) = roll.sin_cos();
        let (sp, cp) = pitch.sin_cos();
        let (sy, cy) = yaw.sin_cos();
        Transform {
            rotation: [
                [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                [-sp, cp * sr, cp * cr],
            ],
            translation: xyz,
        }
    }
}

/// A URDF joint as read, before we know whether it is on the chain.
struct UrdfJoint<'a, 'input> {
    node: Node<'a, 'input>,
    name: &'a str,
    kind: &'a str,
    parent: &'a str,
    child: &'a str,
}

/// The URDF joint types a serial product-of-exponentials chain can hold.
const SUPPORTED: &[&str] = &["revolute", "continuous", "prismatic", "fixed"];

struct Reader<'a, 'input> {
    document: &'a Document<'input>,
    diagnostics: Vec<Diagnostic>,
}

impl<'a, 'input> Reader<'a, 'input> {
    fn at(&self, offset: usize) -> Option<Location> {
        let position = self.document.text_pos_at(offset);
        Some(Location {
            line: position.row as usize,
            column: position.col as usize,
        })
    }

    fn error(&mut self, offset: usize, message: String) {
        let location = self.at(offset);
        self.diagnostics
            .push(Diagnostic::in_file(location, message));
    }

    /// An attribute that must be there.
    fn required(&mut self, node: Node<'a, 'input>, key: &str, what: &str) -> Option<&'a str> {
        let value = node.attribute(key);
        if value.is_none() {
            self.error(
                node.range().start,
                format!("{what} needs the attribute `{key}`"),
            );
        }
        value
    }

    /// The link named by a joint's `<parent>` or `<child>`.
    fn link_of(&mut self, joint: Node<'a, 'input>, tag: &str, what: &str) -> Option<&'a str> {
        let Some(element) = child(joint, tag) else {
            self.error(joint.range().start, format!("{what} needs a `<{tag}>`"));
            return None;
        };
        self.required(element, "link", &format!("{what}: `<{tag}>`"))
    }

    /// `n` numbers separated by whitespace, in attribute `key` of `node`.
    fn numbers<const N: usize>(
        &mut self,
        node: Node<'a, 'input>,
        key: &str,
        what: &str,
    ) -> Option<[f64; N]> {
        let attribute = node.attribute_node(key)?;
        let text = attribute.value();
        let parsed: Vec<Option<f64>> = text
            .split_whitespace()
            .map(|word| word.parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect();
        let count = if N == 1 {
            String::from("a number")
        } else {
            format!("{N} numbers")
        };
        match <[Option<f64>; N]>::try_from(parsed) {
            Ok(values) if values.iter().all(Option::is_some) => Some(values.map(Option::unwrap)),
            _ => {
                self.error(
                    attribute.range_value().start,
                    format!("{what}: `{key}` must be {count}, found \"{text}\""),
                );
                None
            }
        }
    }

    /// A joint's `<origin>` as a transform (identity when absent).
    fn origin(&mut self, joint: Node<'a, 'input>, what: &str) -> Option<Transform> {
        let Some(origin) = child(joint, "origin") else {
            return Some(Transform::IDENTITY);
        };
        let what = format!("{what}: origin");
        let xyz = origin
            .has_attribute("xyz")
            .then(|| self.numbers(origin, "xyz", &what));
        let rpy = origin
            .has_attribute("rpy")
            .then(|| self.numbers(origin, "rpy", &what));
        Some(Transform::from_xyz_rpy(
            xyz.unwrap_or(Some([0.0; 3]))?,
            rpy.unwrap_or(Some([0.0; 3]))?,
        ))
    }

    /// The moving joint `joint` whose frame at θ = 0 in the base frame is
    /// `frame`: its axis (or direction) in the base frame, its frame's origin
    /// as the point q, its limits.
    fn moving_joint(
        &mut self,
        joint: &UrdfJoint<'a, 'input>,
        frame: &Transform,
    ) -> Option<JointDescription> {
        let what = format!("joint `{}`", joint.name);
        let start = joint.node.range().start;
        let axis_node = child(joint.node, "axis");
        let axis = match axis_node {
            Some(node) if node.has_attribute("xyz") => {
                self.numbers::<3>(node, "xyz", &format!("{what}: axis"))?
            }
            _ => [1.0, 0.0, 0.0],
        };
        // Whether the axis is a unit vector is checked with every other
        // rule by `validate_description` (rotating it keeps its norm), where
        // `normalize_axes` applies.
        let limit = child(joint.node, "limit").filter(|_| joint.kind != "continuous");
        let limits = match limit {
            Some(limit) => {
                let lower = limit
                    .has_attribute("lower")
                    .then(|| self.numbers::<1>(limit, "lower", &format!("{what}: limit")));
                let upper = limit
                    .has_attribute("upper")
                    .then(|| self.numbers::<1>(limit, "upper", &format!("{what}: limit")));
                // URDF: lower and upper default to 0.
                let (Some(lower), Some(upper)) =
                    (lower.unwrap_or(Some([0.0])), upper.unwrap_or(Some([0.0])))
                else {
                    return None;
                };
                Some([lower[0], upper[0]])
            }
            None => None,
        };
        let direction = frame.rotate(axis);
        let motion = match joint.kind {
            "prismatic" => MotionDescription::Prismatic { v: direction },
            _ => MotionDescription::Revolute {
                omega: direction,
                q: frame.translation,
            },
        };
        Some(JointDescription {
            name: Some(joint.name.to_string()),
            motion,
            limits,
            location: self.at(start),
            axis_location: axis_node.and_then(|n| self.at(n.range().start)),
            limits_location: limit.and_then(|n| self.at(n.range().start)),
            velocity_limit: None,
            effort_limit: None,
            velocity_limit_location: None,
            effort_limit_location: None,
        })
    }
}

fn child<'a, 'input>(node: Node<'a, 'input>, tag: &str) -> Option<Node<'a, 'input>> {
    node.children()
        .find(|c| c.is_element() && c.has_tag_name(tag))
}

/// The links of a URDF, in the order written.
///
/// # Errors
/// When the text is not well-formed XML or has no `<robot>` root.
pub fn links(text: &str) -> Result<Vec<String>, Vec<Diagnostic>> {
    let document = parse(text)?;
    Ok(document
        .root_element()
        .children()
        .filter(|c| c.is_element() && c.has_tag_name("link"))
        .filter_map(|link| link.attribute("name").map(str::to_string))
        .collect())
}

/// `; its links are `a`, `b`` for a message that needs a link of the URDF
/// `text`, or nothing when it has none (or is not a URDF).
pub fn links_hint(text: &str) -> String {
    links(text)
        .ok()
        .filter(|links| !links.is_empty())
        .map(|links| format!("; its links are {}", crate::attr::list(&links, ", ")))
        .unwrap_or_default()
}

fn parse(text: &str) -> Result<Document<'_>, Vec<Diagnostic>> {
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..roxmltree::ParsingOptions::default()
    };
    let document = Document::parse_with_options(text, options).map_err(|error| {
        let position = error.pos();
        let message = error.to_string();
        let message = message
            .strip_suffix(&format!(" at {position}"))
            .unwrap_or(&message);
        vec![Diagnostic::in_file(
            Some(Location {
                line: position.row as usize,
                column: position.col as usize,
            }),
            format!("not well-formed XML: {message}"),
        )]
    })?;
    let root = document.root_element();
    if !root.has_tag_name("robot") {
        let location = Some(Location::of(text, root.range().start));
        return Err(vec![Diagnostic::in_file(
            location,
            format!(
                "a URDF's root element is `<robot>`, found `<{}>`",
                root.tag_name().name()
            ),
        )]);
    }
    Ok(document)
}

/// A URDF's links and joints, read and checked as a tree.
struct Robot<'a, 'input> {
    /// The links, in the order written.
    link_names: Vec<&'a str>,
    /// The joints, in the order written.
    joints: Vec<UrdfJoint<'a, 'input>>,
    /// The joint above each link (the root has none).
    parent_joint: HashMap<&'a str, usize>,
}

/// The links and joints of the document, or `None` with the problems in
/// `reader`: a missing attribute; a link or joint name written twice (a name
/// must say which one it means); a link that is the child of two joints; a
/// cycle of joints (every link on it has a parent, so no walk up ends).
fn read_robot<'a, 'input>(reader: &mut Reader<'a, 'input>) -> Option<Robot<'a, 'input>> {
    let robot = reader.document.root_element();
    let mut link_names: Vec<&str> = Vec::new();
    for link in robot
        .children()
        .filter(|c| c.is_element() && c.has_tag_name("link"))
    {
        if let Some(name) = reader.required(link, "name", "a `<link>`") {
            if link_names.contains(&name) {
                reader.error(
                    link.range().start,
                    format!("link `{name}` is defined twice; link names must be unique"),
                );
            }
            link_names.push(name);
        }
    }
    let mut joints: Vec<UrdfJoint> = Vec::new();
    for node in robot
        .children()
        .filter(|c| c.is_element() && c.has_tag_name("joint"))
    {
        let name = reader.required(node, "name", "a `<joint>`");
        let what = format!("joint `{}`", name.unwrap_or("?"));
        let kind = reader.required(node, "type", &what);
        let parent = reader.link_of(node, "parent", &what);
        let child = reader.link_of(node, "child", &what);
        if let (Some(name), Some(kind), Some(parent), Some(child)) = (name, kind, parent, child) {
            if joints.iter().any(|joint| joint.name == name) {
                reader.error(
                    node.range().start,
                    format!("joint `{name}` is defined twice; joint names must be unique"),
                );
            }
            joints.push(UrdfJoint {
                node,
                name,
                kind,
                parent,
                child,
            });
        }
    }
    if !reader.diagnostics.is_empty() {
        return None;
    }
    // The joint above each link; a link with two is not a tree.
    let mut parent_joint: HashMap<&str, usize> = HashMap::new();
    for (index, joint) in joints.iter().enumerate() {
        if let Some(&other) = parent_joint.get(joint.child) {
            let message = format!(
                "link `{}` is the child of both joint `{}` and joint `{}`; a URDF is a tree",
                joint.child, joints[other].name, joint.name
            );
            reader.error(joint.node.range().start, message);
            return None;
        }
        parent_joint.insert(joint.child, index);
    }
    // Walking up from any link must end at a root within as many steps as
    // there are joints.
    for (index, joint) in joints.iter().enumerate() {
        let mut cycle = vec![index];
        let mut link = joint.parent;
        while let Some(&above) = parent_joint.get(link) {
            if above == index {
                let names: Vec<String> = cycle
                    .iter()
                    .rev()
                    .map(|&j| format!("`{}`", joints[j].name))
                    .collect();
                let message = format!(
                    "the joints {} form a cycle; a URDF is a tree with one root link",
                    names.join(" → ")
                );
                reader.error(joint.node.range().start, message);
                return None;
            }
            if cycle.len() > joints.len() {
                break;
            }
            cycle.push(above);
            link = joints[above].parent;
        }
    }
    Some(Robot {
        link_names,
        joints,
        parent_joint,
    })
}

/// The serial chain of the URDF `text` from link `base` to link `tip`.
///
/// # Errors
/// Every problem found: XML syntax, missing attributes, malformed numbers, a
/// `base` or `tip` that is not a link (listing the links that are), a `tip`
/// not below `base`, and joints on the chain that a serial chain of
/// one-variable joints cannot hold (`floating`, `planar`, `<mimic>`).
///
/// # Example
///
/// ```
/// use screwgen_codegen::urdf::from_urdf;
///
/// let urdf = r#"<robot name="rr">
///   <link name="base"/> <link name="upper"/> <link name="tool"/>
///   <joint name="shoulder" type="continuous">
///     <parent link="base"/> <child link="upper"/> <axis xyz="0 0 1"/>
///   </joint>
///   <joint name="flange" type="fixed">
///     <parent link="upper"/> <child link="tool"/> <origin xyz="0.5 0 0"/>
///   </joint>
/// </robot>"#;
/// let chain = from_urdf(urdf, "base", "tool").unwrap();
/// assert_eq!(chain.joints.len(), 1);
/// assert_eq!(chain.translation, [0.5, 0.0, 0.0]);
///
/// let error = from_urdf(urdf, "base", "hand").unwrap_err();
/// assert_eq!(
///     error[0].message,
///     "no link `hand` in the URDF; its links are `base`, `upper`, `tool`"
/// );
/// ```
pub fn from_urdf(text: &str, base: &str, tip: &str) -> Result<Description, Vec<Diagnostic>> {
    let document = parse(text)?;
    let mut reader = Reader {
        document: &document,
        diagnostics: Vec::new(),
    };
    let Some(robot) = read_robot(&mut reader) else {
        return Err(reader.diagnostics);
    };
    let Robot {
        link_names,
        joints,
        parent_joint,
    } = robot;
    let mut missing = false;
    for (subject, link) in [(Subject::Base, base), (Subject::Tip, tip)] {
        if !link_names.contains(&link) {
            let suggestion = crate::attr::suggest(link, &link_names)
                .map(|meant| format!(" (did you mean `{meant}`?)"))
                .unwrap_or_default();
            reader.diagnostics.push(Diagnostic {
                subject,
                location: None,
                message: format!(
                    "no link `{link}` in the URDF{suggestion}; its links are {}",
                    crate::attr::list(&link_names, ", ")
                ),
            });
            missing = true;
        }
    }
    if missing {
        return Err(reader.diagnostics);
    }

    let mut path = Vec::new();
    let mut link = tip;
    while link != base {
        let Some(&index) = parent_joint.get(link) else {
            let mut above: Vec<&str> = vec![tip];
            let mut l = tip;
            while let Some(&i) = parent_joint.get(l) {
                l = joints[i].parent;
                above.push(l);
            }
            above.reverse();
            reader.diagnostics.push(Diagnostic {
                subject: Subject::Tip,
                location: None,
                message: format!(
                    "link `{tip}` is not below link `{base}`; the links from the root to it are {}",
                    above
                        .iter()
                        .map(|l| format!("`{l}`"))
                        .collect::<Vec<_>>()
                        .join(" → ")
                ),
            });
            return Err(reader.diagnostics);
        };
        if path.contains(&index) {
            let message = format!("the joints above link `{link}` form a cycle");
            reader.error(joints[index].node.range().start, message);
            return Err(reader.diagnostics);
        }
        path.push(index);
        link = joints[index].parent;
    }
    path.reverse();

    let mut frame = Transform::IDENTITY;
    let mut description = Vec::new();
    for &index in &path {
        let joint = &joints[index];
        let what = format!("joint `{}`", joint.name);
        let start = joint.node.range().start;
        if !SUPPORTED.contains(&joint.kind) {
            let message = match joint.kind {
                "floating" | "planar" => format!(
                    "{what} is {}: it has more than one degree of freedom; a serial \
                     product-of-exponentials chain has revolute, continuous, prismatic \
                     and fixed joints",
                    joint.kind
                ),
                other => format!(
                    "{what} has the unknown type `{other}`; expected `revolute`, `continuous`, \
                     `prismatic`, `fixed`, `floating` or `planar`"
                ),
            };
            reader.error(start, message);
            continue;
        }
        // A fixed joint with a leftover `<mimic>` (TALOS) is fixed.
        let mimic = child(joint.node, "mimic").filter(|_| joint.kind != "fixed");
        if let Some(mimic) = mimic {
            let of = mimic.attribute("joint").unwrap_or("another joint");
            let message = format!(
                "{what} mimics `{of}`: mimic joints are not supported; a product-of-exponentials \
                 chain has one independent variable per joint"
            );
            reader.error(mimic.range().start, message);
            continue;
        }
        let Some(origin) = reader.origin(joint.node, &what) else {
            continue;
        };
        frame = frame.then(&origin);
        if joint.kind == "fixed" {
            continue;
        }
        if let Some(joint) = reader.moving_joint(joint, &frame) {
            description.push(joint);
        }
    }
    if !reader.diagnostics.is_empty() {
        return Err(reader.diagnostics);
    }
    if description.is_empty() {
        return Err(vec![Diagnostic {
            subject: Subject::Tip,
            location: None,
            message: format!("no moving joint between link `{base}` and link `{tip}`"),
        }]);
    }
    Ok(Description {
        joints: description,
        rotation: frame.rotation,
        translation: frame.translation,
        home_pose_location: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const ARM: &str = r#"<?xml version="1.0"?>
<robot name="arm">
  <link name="world"/>
  <link name="base"/>
  <link name="l1"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="tool"/>
  <link name="finger"/>
  <joint name="mount" type="fixed">
    <parent link="world"/><child link="base"/>
    <origin xyz="0 0 0.5" rpy="0 0 1.57079632679"/>
  </joint>
  <joint name="j1" type="continuous">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.3" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <joint name="j3" type="prismatic">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="1 0 0"/>
    <limit upper="0.2" effort="10" velocity="1"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="l3"/><child link="tool"/>
    <origin xyz="0.1 0 0" rpy="3.14159265359 0 0"/>
  </joint>
  <joint name="finger" type="prismatic">
    <parent link="l3"/><child link="finger"/>
    <mimic joint="j3"/>
  </joint>
</robot>"#;

    #[test]
    fn folds_fixed_joints_and_reads_axes_points_and_limits() {
        let chain = from_urdf(ARM, "base", "tool").unwrap();
        assert_eq!(chain.joints.len(), 3);
        let names: Vec<_> = chain
            .joints
            .iter()
            .map(|j| j.name.clone().unwrap())
            .collect();
        assert_eq!(names, ["j1", "j2", "j3"]);
        assert_eq!(chain.joints[0].limits, None, "continuous: no limits");
        assert_eq!(chain.joints[1].limits, Some([-2.0, 2.5]));
        assert_eq!(
            chain.joints[2].limits,
            Some([0.0, 0.2]),
            "lower defaults to 0"
        );
        let MotionDescription::Revolute { omega, q } = chain.joints[1].motion else {
            panic!("j2 is revolute");
        };
        // R_x(π/2) z = -y, up to the residue of 1.57079632679.
        assert!((omega[1] + 1.0).abs() < 1e-15 && omega[2].abs() < 1e-11 && omega[2] != 0.0);
        assert_eq!(q, [0.0, 0.0, 0.3]);
        let MotionDescription::Prismatic { v } = chain.joints[2].motion else {
            panic!("j3 is prismatic");
        };
        assert_eq!(v, [1.0, 0.0, 0.0]);
        assert!((chain.translation[0] - 0.5).abs() < 1e-15);
        // R_x(π/2) R_x(π) = R_x(3π/2).
        assert!((chain.rotation[1][2] - 1.0).abs() < 1e-15 && chain.rotation[1][1].abs() < 1e-11);
        assert_eq!(chain.joints[1].location.unwrap().line, 18);
    }

    #[test]
    fn the_base_may_be_any_link_above_the_tip() {
        let chain = from_urdf(ARM, "world", "tool").unwrap();
        let MotionDescription::Revolute { q, .. } = chain.joints[0].motion else {
            panic!("j1 is revolute");
        };
        assert_eq!(q, [0.0, 0.0, 0.5]);
        let MotionDescription::Prismatic { v } = chain.joints[2].motion else {
            panic!("j3 is prismatic");
        };
        // Turned by the mount's yaw of π/2: x becomes y.
        assert!((v[1] - 1.0).abs() < 1e-15 && v[0].abs() < 1e-11);
    }

    fn messages(text: &str, base: &str, tip: &str) -> Vec<String> {
        from_urdf(text, base, tip)
            .unwrap_err()
            .iter()
            .map(|d| d.render("arm.urdf"))
            .collect()
    }

    #[test]
    fn explains_what_is_wrong_and_where() {
        assert_eq!(
            messages(ARM, "base", "finger"),
            [
                "arm.urdf:36:5: joint `finger` mimics `j3`: mimic joints are not supported; \
              a product-of-exponentials chain has one independent variable per joint"
            ]
        );
        assert_eq!(
            messages(ARM, "l2", "base"),
            [
                "arm.urdf: link `base` is not below link `l2`; the links from the root to it \
              are `world` → `base`"
            ]
        );
        assert_eq!(
            messages(ARM, "tool", "tool"),
            ["arm.urdf: no moving joint between link `tool` and link `tool`"]
        );
        let floating = ARM.replace("\"j2\" type=\"revolute\"", "\"j2\" type=\"floating\"");
        assert!(messages(&floating, "base", "tool")[0]
            .starts_with("arm.urdf:18:3: joint `j2` is floating: it has more than one degree"));
        let bad_axis = ARM.replace("<axis xyz=\"1 0 0\"/>", "<axis xyz=\"1 0\"/>");
        assert_eq!(
            messages(&bad_axis, "base", "tool"),
            ["arm.urdf:27:16: joint `j3`: axis: `xyz` must be 3 numbers, found \"1 0\""]
        );
        assert_eq!(
            messages("<robot><link name=\"a\"></robot>", "a", "a"),
            ["arm.urdf:1:23: not well-formed XML: expected 'link' tag, not 'robot'"]
        );
        assert_eq!(
            messages("<sdf/>", "a", "a"),
            ["arm.urdf:1:1: a URDF's root element is `<robot>`, found `<sdf>`"]
        );
    }

    #[test]
    fn lists_the_links_when_one_is_not_there() {
        let errors = from_urdf(ARM, "bsae", "tool9").unwrap_err();
        assert_eq!(errors[0].subject, Subject::Base);
        assert_eq!(
            errors[0].message,
            "no link `bsae` in the URDF (did you mean `base`?); its links are `world`, `base`, \
             `l1`, `l2`, `l3`, `tool`, `finger`"
        );
        assert_eq!(errors[1].subject, Subject::Tip);
    }
    /// The chain between `base` and `tip`, validated as the derive does.
    fn validated(text: &str, normalize_axes: bool) -> Result<crate::model::Chain, Vec<String>> {
        let settings = crate::validate::Settings {
            normalize_axes,
            ..Default::default()
        };
        let format = crate::source::Format::Urdf {
            base: "base".into(),
            tip: "tool".into(),
        };
        crate::source::chain_from_text(text, &format, settings)
            .map_err(|errors| errors.iter().map(|d| d.render("arm.urdf")).collect())
    }

    #[test]
    fn axes_of_four_digits_are_refused_unless_normalized() {
        let four_digits = ARM.replace("<axis xyz=\"1 0 0\"/>", "<axis xyz=\"0.7071 0.7071 0\"/>");
        assert_eq!(
            validated(&four_digits, false).unwrap_err(),
            [
                "arm.urdf:27:5: joint 3 (`j3`): v must be a unit vector, found norm 0.999990410 \
              (axes are not normalized by default: write more digits, or add `normalize_axes` to \
              accept norms within 1e-3 of 1)"
            ]
        );
        let chain = validated(&four_digits, true).unwrap();
        let crate::model::Motion::Prismatic { direction: axis } = &chain.joints[2].motion else {
            panic!("j3 is prismatic");
        };
        // Divided by its norm: the direction of the axis written out in full.
        let full = ARM.replace(
            "<axis xyz=\"1 0 0\"/>",
            "<axis xyz=\"0.7071067811865476 0.7071067811865476 0\"/>",
        );
        let exact = validated(&full, false).unwrap();
        let crate::model::Motion::Prismatic {
            direction: expected,
        } = &exact.joints[2].motion
        else {
            panic!("j3 is prismatic");
        };
        for (got, want) in axis.iter().zip(expected) {
            assert!((got - want).abs() < 1e-15, "{axis:?} against {expected:?}");
        }
        // A wrong axis stays wrong with the flag.
        let wrong = ARM.replace("<axis xyz=\"1 0 0\"/>", "<axis xyz=\"0.9 0 0\"/>");
        assert_eq!(
            validated(&wrong, true).unwrap_err(),
            [
                "arm.urdf:27:5: joint 3 (`j3`): v must be a unit vector, found norm 0.900 \
              (`normalize_axes` accepts norms within 1e-3 of 1)"
            ]
        );
        assert_eq!(
            validated(&wrong, false).unwrap_err(),
            ["arm.urdf:27:5: joint 3 (`j3`): v must be a unit vector, found norm 0.900"]
        );
    }

    #[test]
    fn duplicate_names_and_cycles_are_errors() {
        let joint = |name: &str, parent: &str, child: &str| {
            format!(
                r#"<joint name="{name}" type="continuous"><parent link="{parent}"/><child link="{child}"/><axis xyz="0 0 1"/></joint>"#
            )
        };
        let robot = |body: String| format!(r#"<robot name="r">{body}</robot>"#);
        let links = r#"<link name="l1"/><link name="l2"/><link name="l3"/>"#;
        // l1 → l2 → l3 → l1: no root, even with the base on the cycle.
        let cyclic = robot(format!(
            "{links}{}{}{}",
            joint("a", "l1", "l2"),
            joint("b", "l2", "l3"),
            joint("c", "l3", "l1")
        ));
        assert_eq!(
            messages(&cyclic, "l2", "l1"),
            ["arm.urdf:1:68: the joints `b` → `c` → `a` form a cycle; a URDF is a tree with one root link"]
        );
        let twice = robot(format!(
            r#"{links}<link name="l2"/>{}{}"#,
            joint("a", "l1", "l2"),
            joint("a", "l2", "l3")
        ));
        assert_eq!(
            messages(&twice, "l1", "l3"),
            [
                "arm.urdf:1:68: link `l2` is defined twice; link names must be unique",
                "arm.urdf:1:183: joint `a` is defined twice; joint names must be unique"
            ]
        );
    }

    #[test]
    fn a_fixed_joint_with_a_leftover_mimic_is_fixed() {
        let urdf = r#"<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
            <joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint>
            <joint name="f" type="fixed"><parent link="b"/><child link="c"/>
              <origin xyz="0 0 1"/><mimic joint="j" multiplier="1"/></joint></robot>"#;
        let chain = from_urdf(urdf, "a", "c").unwrap();
        assert_eq!(chain.joints.len(), 1);
        assert_eq!(chain.translation, [0.0, 0.0, 1.0]);
    }
}
