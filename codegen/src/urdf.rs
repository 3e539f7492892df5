//! The serial chain of a URDF between two links, as a [`Description`].
//!
//! The reading is [`screwgen_urdf`]'s, the one reader the run-time loader
//! (`screwgen`'s `urdf` feature) uses too, so the two cannot disagree: the
//! conversion to numbers in the base frame is documented there
//! ([`screwgen_urdf::read_chain`]). This module turns its model into a
//! [`Description`] and its errors into [`Diagnostic`]s.
//!
//! The result is validated and snapped like the attribute syntax
//! ([`crate::validate::validate_description`], with the rules of
//! [`screwgen_urdf::rules`]): a URDF that writes π/2 as 1.57079632679 gives
//! axes with 4.9e−12 where a 0 belongs, which snap.

use screwgen_urdf::{Position, UrdfError, UrdfInertial, UrdfJoint};

use crate::description::{
    BodyDescription, Description, Diagnostic, InertialDescription, JointDescription, Location,
    MotionDescription, Subject,
};

mod tree;

pub use tree::from_urdf_tree;

/// The links of a URDF, in the order written.
///
/// # Errors
/// When the text is not well-formed XML or has no `<robot>` root.
///
/// # Example
///
/// ```
/// use screwgen_codegen::__private::urdf::links;
///
/// let urdf = r#"<robot name="r"><link name="base"/><link name="tool"/></robot>"#;
/// assert_eq!(links(urdf).unwrap(), ["base", "tool"]);
/// ```
pub fn links(text: &str) -> Result<Vec<String>, Vec<Diagnostic>> {
    screwgen_urdf::links(text).map_err(diagnostics)
}

/// `; its links are `a`, `b`` for a message that needs a link of the URDF
/// `text`, or nothing when it has none (or is not a URDF).
///
/// # Example
///
/// ```
/// use screwgen_codegen::__private::urdf::links_hint;
///
/// let urdf = r#"<robot name="r"><link name="base"/></robot>"#;
/// assert_eq!(links_hint(urdf), "; its links are `base`");
/// ```
pub fn links_hint(text: &str) -> String {
    screwgen_urdf::links_hint(text)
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
/// use screwgen_codegen::__private::urdf::from_urdf;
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
    let chain = screwgen_urdf::read_chain(text, base, tip).map_err(diagnostics)?;
    Ok(Description {
        joints: chain.joints.iter().map(joint_description).collect(),
        rotation: chain.home_pose.rotation,
        translation: chain.home_pose.translation,
        home_pose_location: None,
    })
}

/// A joint of the reader's model as a [`JointDescription`].
fn joint_description(joint: &UrdfJoint) -> JointDescription {
    let motion = if joint.kind.is_revolute() {
        MotionDescription::Revolute {
            omega: joint.axis,
            q: joint.point,
        }
    } else {
        MotionDescription::Prismatic { v: joint.axis }
    };
    JointDescription {
        name: Some(joint.name.clone()),
        motion,
        limits: joint.limits,
        location: joint.position.as_ref().map(location),
        axis_location: joint.axis_position.as_ref().map(location),
        limits_location: joint.limits_position.as_ref().map(location),
        velocity_limit: joint.velocity,
        effort_limit: joint.effort,
        velocity_limit_location: joint.limits_position.as_ref().map(location),
        effort_limit_location: joint.limits_position.as_ref().map(location),
        body: body_description(joint),
    }
}

/// The body a URDF joint moves, with each `<inertial>` merged into it;
/// `None` when no link of it has an `<inertial>`.
fn body_description(joint: &UrdfJoint) -> Option<BodyDescription> {
    let part = |inertial: &UrdfInertial| InertialDescription {
        label: format!("link `{}`: inertial", inertial.link),
        mass: inertial.mass,
        center_of_mass: inertial.center_of_mass,
        inertia: inertial.inertia,
        location: inertial.position.as_ref().map(location),
    };
    let parts: Vec<InertialDescription> = joint.link_inertials.iter().map(part).collect();
    if parts.is_empty() {
        return None;
    }
    Some(BodyDescription {
        mass: joint.inertial.mass,
        center_of_mass: joint.inertial.center_of_mass,
        inertia: joint.inertial.inertia,
        armature: 0.0,
        parts,
    })
}

fn location(position: &Position) -> Location {
    Location {
        line: position.line,
        column: position.column,
    }
}

/// The reader's problems as [`Diagnostic`]s.
fn diagnostics(error: UrdfError) -> Vec<Diagnostic> {
    error
        .into_diagnostics()
        .into_iter()
        .map(|diagnostic| Diagnostic {
            subject: match diagnostic.subject {
                screwgen_urdf::Subject::File => Subject::File,
                screwgen_urdf::Subject::Base => Subject::Base,
                screwgen_urdf::Subject::Tip => Subject::Tip,
                screwgen_urdf::Subject::Frame(index) => Subject::Frame(index),
            },
            location: diagnostic.position.as_ref().map(location),
            message: diagnostic.message,
        })
        .collect()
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
