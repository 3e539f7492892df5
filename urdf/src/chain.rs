//! The serial chain of a URDF between two links.
//!
//! The conversion is numeric and done once: walking from `base` to `tip`,
//! each joint's frame in the base frame at θ = 0 is the product of the
//! `<origin>`s so far (`xyz`, then `rpy` as R = R_z(yaw) R_y(pitch)
//! R_x(roll)). A moving joint contributes its axis in the base frame (ω, or v
//! for a prismatic joint) and its frame's origin as the point q; a fixed
//! joint only moves the frames after it; the tip link's frame is g0.
//! `continuous` joints are revolute joints without limits; the `lower` and
//! `upper` of a `revolute` or `prismatic` joint's `<limit>` become its
//! limits, and every moving joint's `velocity` and `effort` its rate limits.
//! Joints off the chain (a gripper's fingers, say) do not move: the links
//! behind them are rigid mass at their zero position, merged into the body
//! of the chain's joint they ride on (see [`UrdfJoint::inertial`](crate::UrdfJoint::inertial)).

use crate::document::{child, parse, read_robot, unsupported, Reader, Robot, Transform, SUPPORTED};
use crate::error::{Diagnostic, Subject, UrdfError};
use crate::model::UrdfChain;

/// The serial chain of the URDF `text` from link `base` to link `tip`.
///
/// The numbers are as the file gives them, converted to the base frame;
/// [`UrdfChain::checked`] applies the rules and the snapping.
///
/// # Errors
///
/// Every problem found: XML syntax, missing attributes, malformed numbers, a
/// negative `velocity` or `effort`, a `base` or `tip` that is not a link
/// (listing the links that are), a `tip` not below `base`, joints on the
/// chain that a serial chain of one-variable joints cannot hold
/// (`floating`, `planar`, `<mimic>`), and a chain without a moving joint.
///
/// # Example
///
/// ```
/// use screwgen_urdf::read_chain;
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
/// let chain = read_chain(urdf, "base", "tool").unwrap();
/// assert_eq!(chain.joints.len(), 1);
/// assert_eq!(chain.home_pose.translation, [0.5, 0.0, 0.0]);
///
/// let error = read_chain(urdf, "base", "hand").unwrap_err();
/// assert_eq!(error.message(), "no link `hand` in the URDF; its links are `base`, `upper`, `tool`");
/// ```
pub fn read_chain(text: &str, base: &str, tip: &str) -> Result<UrdfChain, UrdfError> {
    let document = parse(text)?;
    let mut reader = Reader::new(&document);
    let Some(robot) = read_robot(&mut reader) else {
        return Err(reader.failure());
    };
    for (subject, link) in [(Subject::Base, base), (Subject::Tip, tip)] {
        if !robot.link_set.contains(link) {
            let message = robot.no_link(&mut reader, link);
            reader.diagnostics.push(Diagnostic::about(subject, message));
        }
    }
    if !reader.diagnostics.is_empty() {
        return Err(reader.failure());
    }
    let path = match path(&mut reader, &robot, base, tip) {
        Some(path) => path,
        None => return Err(reader.failure()),
    };

    let mut frame = Transform::IDENTITY;
    let mut joints = Vec::new();
    let mut moving = Vec::new();
    for &index in &path {
        let joint = &robot.joints[index];
        let what = format!("joint `{}`", joint.name);
        if !SUPPORTED.contains(&joint.kind) {
            let message = unsupported(joint, "serial product-of-exponentials chain");
            reader.error(joint.node.range(), message);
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
            reader.error(mimic.range(), message);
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
            joints.push(joint);
            moving.push((index, frame));
        }
    }
    if !reader.diagnostics.is_empty() {
        return Err(reader.failure());
    }
    let bodies = crate::inertial::bodies(&mut reader, &robot, &moving);
    if !reader.diagnostics.is_empty() {
        return Err(reader.failure());
    }
    for (joint, (inertial, parts)) in joints.iter_mut().zip(bodies) {
        joint.inertial = inertial;
        joint.link_inertials = parts;
    }
    if joints.is_empty() {
        return Err(UrdfError::new(vec![Diagnostic::about(
            Subject::Tip,
            format!("no moving joint between link `{base}` and link `{tip}`"),
        )]));
    }
    Ok(UrdfChain {
        joints,
        home_pose: frame.pose(),
    })
}

/// The joints from `base` down to `tip`, base first; `None` with the
/// problem in `reader` when `tip` is not below `base`.
fn path(reader: &mut Reader, robot: &Robot, base: &str, tip: &str) -> Option<Vec<usize>> {
    let mut path = Vec::new();
    let mut on_path = vec![false; robot.joints.len()];
    let mut link = tip;
    while link != base {
        let Some(&index) = robot.parent_joint.get(link) else {
            let message = robot.not_below(tip, base, true);
            reader
                .diagnostics
                .push(Diagnostic::about(Subject::Tip, message));
            return None;
        };
        if std::mem::replace(&mut on_path[index], true) {
            let message = format!("the joints above link `{link}` form a cycle");
            reader.error(robot.joints[index].node.range(), message);
            return None;
        }
        path.push(index);
        link = robot.joints[index].parent;
    }
    path.reverse();
    Some(path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::JointKind;

    const ARM: &str = r#"<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="l1"/>
  <link name="l2"/>
  <joint name="j1" type="continuous">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit effort="87" velocity="2.175"/>
  </joint>
  <joint name="j2" type="prismatic">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0.4 0 0"/>
    <limit lower="-0.1" upper="0.2" effort="0" velocity="0"/>
  </joint>
</robot>"#;

    #[test]
    fn reads_velocity_and_effort_limits() {
        let chain = read_chain(ARM, "base", "l2").unwrap();
        let [j1, j2] = &chain.joints[..] else {
            panic!("two joints");
        };
        assert_eq!(j1.kind, JointKind::Continuous);
        // A continuous joint has no position limits, but rate limits.
        assert_eq!(j1.limits, None);
        assert_eq!((j1.velocity, j1.effort), (Some(2.175), Some(87.0)));
        // 0 is what exporters write for "unknown".
        assert_eq!(j2.limits, Some([-0.1, 0.2]));
        assert_eq!((j2.velocity, j2.effort), (None, None));
        // The default axis is x.
        assert_eq!((j2.axis, j2.point), ([1.0, 0.0, 0.0], [0.4, 0.0, 0.0]));
    }

    #[test]
    fn negative_or_malformed_rates_are_errors_at_their_value() {
        let negative = ARM.replace("velocity=\"2.175\"", "velocity=\"-1\"");
        let error = read_chain(&negative, "base", "l2").unwrap_err();
        assert_eq!(
            error.to_string(),
            "9:34: joint `j1`: limit: `velocity` must be a positive number (or 0 for unknown), \
             found \"-1\""
        );
        let at = error.diagnostics()[0].position.clone().unwrap();
        assert_eq!(&negative[at.range], "-1");
        let word = ARM.replace("effort=\"87\"", "effort=\"lots\"");
        assert_eq!(
            read_chain(&word, "base", "l2").unwrap_err().to_string(),
            "9:20: joint `j1`: limit: `effort` must be a number, found \"lots\""
        );
    }

    #[test]
    fn positions_cover_the_element_or_value() {
        let chain = read_chain(ARM, "base", "l2").unwrap();
        let at = chain.joints[0].position.clone().unwrap();
        assert_eq!((at.line, at.column), (6, 3));
        assert!(ARM[at.range].starts_with("<joint name=\"j1\""));
        let axis = chain.joints[0].axis_position.clone().unwrap();
        assert_eq!(&ARM[axis.range], "<axis xyz=\"0 0 1\"/>");
        let text = "<robot>\n  <link></robot>";
        let error = read_chain(text, "a", "b").unwrap_err();
        let at = error.diagnostics()[0].position.clone().unwrap();
        assert_eq!(
            error.message(),
            "not well-formed XML: expected 'link' tag, not 'robot'"
        );
        assert_eq!((at.line, at.column, at.range.start), (2, 9, 16));
        assert!(text[at.range.start..].starts_with("</robot>"));
    }
}
