//! The kinematic tree of a URDF from one link to several, as a
//! [`TreeDescription`]: `#[chain(urdf = "..", base = "..", frames = [..])]`.
//!
//! The reading is [`screwgen_urdf::read_tree`]'s, which the run-time loader
//! uses too: the joints on the paths from `base` to the listed links,
//! depth-first from `base` in file order (θ's order and `JOINT_NAMES`),
//! fixed joints folded into the poses after them, mimic joints resolved to
//! their root master; its documentation has the rules. This module turns
//! its model into a [`TreeDescription`].

use super::{diagnostics, joint_description, location};
use crate::description::{
    Diagnostic, FrameDescription, MimicDescription, TreeDescription, TreeJointDescription,
};

/// The tree of the URDF `text` from link `base` to the links `frames`.
///
/// # Errors
/// Every problem found: XML syntax, missing attributes, malformed numbers, a
/// `base` or a `frames` entry that is not a link (with the closest link
/// suggested), a link listed twice, a frame not below `base`, joints a
/// product of exponentials cannot hold (`floating`, `planar`), a mimic
/// whose master is not a joint, is fixed, is not on the tree, or mimics
/// back in a loop, and a tree without a moving joint.
///
/// # Example
///
/// ```
/// use screwgen_codegen::__private::urdf::from_urdf_tree;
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
/// let tree = from_urdf_tree(urdf, "palm", &["left", "right"]).unwrap();
/// assert_eq!(tree.joints.len(), 2);
/// assert_eq!(tree.joints[1].mimic.as_ref().unwrap().master, 0);
/// assert_eq!(tree.frames[1].parent, Some(1));
///
/// let error = from_urdf_tree(urdf, "palm", &["lfet"]).unwrap_err();
/// assert_eq!(
///     error[0].message,
///     "no link `lfet` in the URDF (did you mean `left`?); its links are `palm`, `left`, `right`"
/// );
/// ```
pub fn from_urdf_tree(
    text: &str,
    base: &str,
    frames: &[&str],
) -> Result<TreeDescription, Vec<Diagnostic>> {
    let tree = screwgen_urdf::read_tree(text, base, frames).map_err(diagnostics)?;
    let joints = tree
        .joints
        .iter()
        .map(|tree_joint| TreeJointDescription {
            joint: joint_description(&tree_joint.joint),
            parent: tree_joint.parent,
            mimic: tree_joint.mimic.as_ref().map(|mimic| MimicDescription {
                master: mimic.master,
                multiplier: mimic.multiplier,
                offset: mimic.offset,
                location: mimic.position.as_ref().map(location),
            }),
        })
        .collect();
    let frames = tree
        .frames
        .into_iter()
        .map(|frame| FrameDescription {
            name: frame.name,
            parent: frame.parent,
            rotation: frame.home_pose.rotation,
            translation: frame.home_pose.translation,
            location: None,
        })
        .collect();
    Ok(TreeDescription { joints, frames })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::Subject;

    const TREE: &str = include_str!("../../../tests/ui/fixtures/tree.urdf");

    fn messages(base: &str, frames: &[&str]) -> Vec<String> {
        from_urdf_tree(TREE, base, frames)
            .unwrap_err()
            .iter()
            .map(|d| d.render("tree.urdf"))
            .collect()
    }

    #[test]
    fn orders_joints_depth_first_and_folds_fixed_joints() {
        let tree = from_urdf_tree(TREE, "base", &["pad", "right", "torso", "base"]).unwrap();
        let names: Vec<_> = tree
            .joints
            .iter()
            .map(|j| j.joint.name.clone().unwrap())
            .collect();
        assert_eq!(names, ["waist", "left_arm", "right_arm"]);
        assert_eq!(
            tree.joints.iter().map(|j| j.parent).collect::<Vec<_>>(),
            [None, Some(0), Some(0)]
        );
        let mimic = tree.joints[2].mimic.as_ref().unwrap();
        assert_eq!(
            (mimic.master, mimic.multiplier, mimic.offset),
            (1, -1.0, 0.0)
        );
        // The pad: behind the fixed joint (its leftover <mimic> ignored), on left_arm.
        assert_eq!(tree.frames[0].parent, Some(1));
        assert_eq!(tree.frames[0].translation, [0.0, 0.2, 0.2]);
        assert_eq!(tree.frames[2].parent, Some(0));
        assert_eq!(tree.frames[3].parent, None);
        assert_eq!(tree.frames[3].translation, [0.0; 3]);
    }

    #[test]
    fn a_mimic_of_a_mimic_composes_to_the_root_master() {
        let chained = TREE.replace(
            r#"<mimic joint="side_joint" multiplier="2" offset="0.1"/>"#,
            r#"<mimic joint="right_arm" multiplier="2" offset="0.1"/>"#,
        );
        let tree = from_urdf_tree(&chained, "base", &["follower", "left"]).unwrap();
        let follower = tree
            .joints
            .iter()
            .find(|j| j.joint.name.as_deref() == Some("follower_joint"))
            .unwrap();
        // θ_f = 2 θ_right + 0.1 = 2 (−θ_left) + 0.1.
        let mimic = follower.mimic.as_ref().unwrap();
        assert_eq!((mimic.multiplier, mimic.offset), (-2.0, 0.1));
        assert_eq!(
            tree.joints[mimic.master].joint.name.as_deref(),
            Some("left_arm")
        );
    }

    #[test]
    fn explains_what_is_wrong_and_where() {
        assert_eq!(
            messages("base", &["loop_b"]),
            [
                "tree.urdf:41:5: the mimic joints `loop_a_joint` → `loop_b_joint` → \
              `loop_a_joint` form a loop; a mimic follows a joint that is not one"
            ]
        );
        assert_eq!(
            messages("base", &["follower"]),
            [
                "tree.urdf:58:5: joint `follower_joint` mimics `side_joint`, which is not on \
              the tree: it moves none of the listed frames; list a link behind it in `frames`"
            ]
        );
        let errors = from_urdf_tree(TREE, "base", &["left", "rihgt", "left"]).unwrap_err();
        assert_eq!(errors[0].subject, Subject::Frame(1));
        assert!(errors[0]
            .message
            .starts_with("no link `rihgt` in the URDF (did you mean `right`?); its links are"));
        assert_eq!(errors[1].subject, Subject::Frame(2));
        assert_eq!(errors[1].message, "link `left` is listed twice in `frames`");
        let errors = from_urdf_tree(TREE, "torso", &["left", "side"]).unwrap_err();
        assert_eq!(errors[0].subject, Subject::Frame(1));
        assert_eq!(
            errors[0].message,
            "link `side` is not below link `torso`; the links from the root to it are \
             `base` → `side`"
        );
        let unknown = TREE.replace(r#"joint="left_arm" multiplier="-1""#, r#"joint="left_ram""#);
        assert_eq!(
            from_urdf_tree(&unknown, "base", &["right"]).unwrap_err()[0].message,
            "joint `right_arm` mimics `left_ram`, which is not a joint of the URDF (did you \
             mean `left_arm`?)"
        );
        assert_eq!(
            messages("base", &["base"]),
            ["tree.urdf: no moving joint between link `base` and the links `base`"]
        );
    }
}
