//! Chains and trees read from a URDF at run time: the derive's reader
//! (`screwgen-urdf`), its model checked and snapped by the derive's rules
//! and turned into [`Joint`]s, [`TreeJoint`]s and [`TreeFrame`]s. One
//! reader and one set of rules, so a URDF loaded at run time gives the
//! numbers `#[chain(urdf = ..)]` compiles in.

use std::path::Path;

use nalgebra::{Matrix3, Vector3};
use screwgen_urdf::{Diagnostic, Pose, Rules, UrdfError, UrdfJoint};

use crate::chain::joint::Joint;
use crate::chain::serial::dyn_chain::DynChain;
use crate::chain::tree::dyn_tree::DynTree;
use crate::chain::tree::poe_tree::{Mimic, TreeFrame, TreeJoint};
use crate::geometry::inertia::Inertial;
use crate::geometry::se3::Se3;

impl DynChain<f64> {
    /// The serial chain of the URDF `text` from link `base` to link `tip`:
    /// the joints on the way (fixed joints folded into the frames after
    /// them), named as in the file, with their position, velocity and
    /// effort limits and the body each moves, and g0 the tip link's pose at
    /// θ = 0 in the base frame.
    ///
    /// Each joint's [`Inertial`] is every link whose pose it is the
    /// nearest chain joint above merged (parallel-axis theorem, base frame
    /// at θ = 0): its child link, links behind fixed joints, and links
    /// behind joints off the chain, held at zero (a gripper's fingers). The
    /// base and what hangs off it do not count; a link without
    /// `<inertial>` is massless. Bad inertials (negative mass, an inertia
    /// that is not positive semi-definite or breaks the triangle
    /// inequality, inertia without mass) are errors at their `<inertial>`.
    ///
    /// It is the reader of `#[chain(urdf = "..", base = "..", tip = "..")]`
    /// with the same checks and snapping, so the two give the same numbers.
    ///
    /// # Errors
    ///
    /// Every problem found (malformed XML, a missing link or joint element,
    /// an unsupported joint type, a link not on a path from `base`, a
    /// non-unit axis, ...), each with its line and column; see
    /// [`DynChain::from_urdf_file`] for errors that also name the file.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::DynChain;
    ///
    /// let urdf = r#"<robot name="pendulum">
    ///   <link name="base"/> <link name="arm"/> <link name="tip"/>
    ///   <joint name="hinge" type="revolute">
    ///     <parent link="base"/> <child link="arm"/> <axis xyz="0 0 1"/>
    ///     <limit lower="-1.5" upper="1.5" velocity="2" effort="30"/>
    ///   </joint>
    ///   <joint name="end" type="fixed">
    ///     <parent link="arm"/> <child link="tip"/> <origin xyz="0.5 0 0"/>
    ///   </joint>
    /// </robot>"#;
    /// let arm = DynChain::<f64>::from_urdf(urdf, "base", "tip")?;
    /// assert_eq!(arm.joint_names(), ["hinge"]);
    /// assert_eq!(arm.joint_velocity_limits(), [Some(2.0)]);
    /// let tip = arm.forward_kinematics(&[0.3]).translation;
    /// assert!((tip.y - 0.5 * f64::sin(0.3)).abs() < 1e-15);
    ///
    /// let error = DynChain::<f64>::from_urdf(urdf, "base", "tool").unwrap_err();
    /// assert!(error.to_string().contains("`tool`"), "{error}");
    /// # Ok::<(), screwgen::UrdfError>(())
    /// ```
    pub fn from_urdf(text: &str, base: &str, tip: &str) -> Result<Self, UrdfError> {
        let (names, joints, home_pose) = chain_from_urdf(text, base, tip)?;
        let chain = DynChain::new(joints, home_pose).map_err(unexpected)?;
        Ok(chain.with_joint_names(names))
    }

    /// [`DynChain::from_urdf`] of the file at `path`; every error names the
    /// file (`path:line:column: what is wrong`).
    ///
    /// # Errors
    ///
    /// Those of [`DynChain::from_urdf`], and a file that cannot be read.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::DynChain;
    ///
    /// let missing = DynChain::<f64>::from_urdf_file("no/such.urdf", "base", "tip");
    /// assert!(missing.unwrap_err().to_string().starts_with("no/such.urdf: "));
    /// ```
    pub fn from_urdf_file(
        path: impl AsRef<Path>,
        base: &str,
        tip: &str,
    ) -> Result<Self, UrdfError> {
        let (text, file) = read(path.as_ref())?;
        Self::from_urdf(&text, base, tip).map_err(|error| error.with_file(file))
    }
}

impl DynTree<f64> {
    /// The tree of the URDF `text` from link `base` to the links `frames`
    /// (every frame at once, sharing their common joints), named as in the
    /// file; θ holds the joints without a `<mimic>`, parents first, and a
    /// mimic joint follows its master (θ_mimic = multiplier θ_master +
    /// offset).
    ///
    /// It is the reader of `#[chain(urdf = "..", base = "..", frames =
    /// [..])]` with the same checks and snapping, so the two give the same
    /// numbers.
    ///
    /// # Errors
    ///
    /// Every problem found, each with its line and column (or the entry of
    /// `frames` it is about); see [`DynTree::from_urdf_file`].
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::DynTree;
    ///
    /// let urdf = r#"<robot name="gripper">
    ///   <link name="palm"/> <link name="left"/> <link name="right"/>
    ///   <joint name="left_slide" type="prismatic">
    ///     <parent link="palm"/> <child link="left"/> <axis xyz="0 1 0"/>
    ///     <limit lower="0" upper="0.04" velocity="0.1" effort="20"/>
    ///   </joint>
    ///   <joint name="right_slide" type="prismatic">
    ///     <parent link="palm"/> <child link="right"/> <axis xyz="0 1 0"/>
    ///     <limit lower="-0.04" upper="0" velocity="0.1" effort="20"/>
    ///     <mimic joint="left_slide" multiplier="-1"/>
    ///   </joint>
    /// </robot>"#;
    /// let gripper = DynTree::<f64>::from_urdf(urdf, "palm", &["left", "right"])?;
    /// assert_eq!(gripper.joint_names(), ["left_slide"]);
    /// let poses = gripper.frame_poses(&[0.03]);
    /// assert_eq!(poses[0].translation.y, 0.03);
    /// assert_eq!(poses[1].translation.y, -0.03);
    /// # Ok::<(), screwgen::UrdfError>(())
    /// ```
    pub fn from_urdf(text: &str, base: &str, frames: &[&str]) -> Result<Self, UrdfError> {
        let (names, joints, frame_names, frames) = tree_from_urdf(text, base, frames)?;
        // θ's names: the joints that follow no master, in order.
        let independent = names
            .into_iter()
            .zip(&joints)
            .filter(|(_, joint)| joint.mimic.is_none())
            .map(|(name, _)| name)
            .collect();
        let tree = DynTree::new(joints, frames).map_err(unexpected)?;
        Ok(tree
            .with_joint_names(independent)
            .with_frame_names(frame_names))
    }

    /// [`DynTree::from_urdf`] of the file at `path`; every error names the
    /// file (`path:line:column: what is wrong`).
    ///
    /// # Errors
    ///
    /// Those of [`DynTree::from_urdf`], and a file that cannot be read.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::DynTree;
    ///
    /// let missing = DynTree::<f64>::from_urdf_file("no/such.urdf", "base", &["tip"]);
    /// assert!(missing.unwrap_err().to_string().starts_with("no/such.urdf: "));
    /// ```
    pub fn from_urdf_file(
        path: impl AsRef<Path>,
        base: &str,
        frames: &[&str],
    ) -> Result<Self, UrdfError> {
        let (text, file) = read(path.as_ref())?;
        Self::from_urdf(&text, base, frames).map_err(|error| error.with_file(file))
    }
}

/// The text of the file at `path` and its name for messages: a regular
/// file of at most [`screwgen_urdf::MAX_FILE_BYTES`] (16 MiB), UTF-8.
fn read(path: &Path) -> Result<(String, String), UrdfError> {
    let file = path.display().to_string();
    match screwgen_urdf::read_file(path) {
        Ok(text) => Ok((text, file)),
        Err(error) => Err(UrdfError::new(vec![Diagnostic::in_file(
            None,
            format!("cannot read the file: {error}"),
        )])
        .with_file(file)),
    }
}

/// A chain or tree the reader accepted that the evaluator's own checks
/// refuse: the reader's rules include the evaluator's, so this is a bug,
/// reported as an error rather than a panic.
fn unexpected(error: impl core::fmt::Display) -> UrdfError {
    UrdfError::new(vec![Diagnostic::in_file(
        None,
        format!("the checked URDF was refused by the evaluator (a screwgen bug): {error}"),
    )])
}

/// A serial chain read from a URDF: the joints' names (θ's order), the
/// joints base to tip, and g0 (the tip link's pose at θ = 0 in the base
/// frame).
pub(crate) type ChainParts = (Vec<String>, Vec<Joint<f64>>, Se3<f64>);

/// A tree read from a URDF: the joints' names and the joints (parents
/// first; θ holds those without a mimic, in this order), then the frames'
/// names (the links asked for) and the frames, in the order asked.
pub(crate) type TreeParts = (
    Vec<String>,
    Vec<TreeJoint<f64>>,
    Vec<String>,
    Vec<TreeFrame<f64>>,
);

/// The serial chain of the URDF `text` from link `base` to link `tip`,
/// checked and snapped as the derive does (default snapping threshold, axes
/// not normalized).
///
/// # Errors
///
/// Every problem found, each with its line and column; the caller names the
/// file with [`UrdfError::with_file`].
pub(crate) fn chain_from_urdf(text: &str, base: &str, tip: &str) -> Result<ChainParts, UrdfError> {
    let chain = screwgen_urdf::read_chain(text, base, tip)?.checked(Rules::default())?;
    let names = chain
        .joints
        .iter()
        .map(|joint| joint.name.clone())
        .collect();
    let joints = chain.joints.iter().map(joint).collect();
    Ok((names, joints, se3(&chain.home_pose)))
}

/// The tree of the URDF `text` from link `base` to the links `frames`,
/// checked and snapped as the derive does.
///
/// # Errors
///
/// Every problem found, each with its line and column (or the entry of
/// `frames` it is about).
pub(crate) fn tree_from_urdf(
    text: &str,
    base: &str,
    frames: &[&str],
) -> Result<TreeParts, UrdfError> {
    let tree = screwgen_urdf::read_tree(text, base, frames)?.checked(Rules::default())?;
    let names = tree.joints.iter().map(|j| j.joint.name.clone()).collect();
    let joints = tree
        .joints
        .iter()
        .map(|tree_joint| {
            let mounted = TreeJoint::new(joint(&tree_joint.joint), tree_joint.parent);
            match &tree_joint.mimic {
                Some(mimic) => {
                    mounted.mimicking(Mimic::new(mimic.master, mimic.multiplier, mimic.offset))
                }
                None => mounted,
            }
        })
        .collect();
    let frame_names = tree.frames.iter().map(|frame| frame.name.clone()).collect();
    let frames = tree
        .frames
        .iter()
        .map(|frame| TreeFrame::new(frame.parent, se3(&frame.home_pose)))
        .collect();
    Ok((names, joints, frame_names, frames))
}

/// A joint of the reader's model (checked) as a run-time joint.
fn joint(joint: &UrdfJoint) -> Joint<f64> {
    let axis = Vector3::from(joint.axis);
    let mut built = if joint.kind.is_revolute() {
        Joint::revolute(axis, Vector3::from(joint.point))
    } else {
        Joint::prismatic(axis)
    };
    if let Some([lower, upper]) = joint.limits {
        built = built.with_limits(lower, upper);
    }
    if let Some(velocity) = joint.velocity {
        built = built.with_velocity_limit(velocity);
    }
    if let Some(effort) = joint.effort {
        built = built.with_effort_limit(effort);
    }
    // The body it moves (merged by the reader, checked by its rules).
    let body = &joint.inertial;
    let rows = &body.inertia;
    built.with_inertial(Inertial::new(
        body.mass,
        Vector3::from(body.center_of_mass),
        Matrix3::from_fn(|i, j| rows[i][j]),
    ))
}

/// A pose of the reader's model (checked: a proper rotation) as an [`Se3`].
fn se3(pose: &Pose) -> Se3<f64> {
    let r = &pose.rotation;
    let rotation = Matrix3::new(
        r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
    );
    Se3::from_parts(rotation, Vector3::from(pose.translation))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::serial::chain_trait::Chain;
    use crate::chain::serial::poe::PoeChain;
    use crate::chain::tree::poe_tree::PoeTree;
    use crate::chain::tree::tree_trait::Tree;

    /// An arm whose second joint's frame is turned by a rounded π/2, and a
    /// gripper of two mimicking fingers on it.
    const ARM: &str = r#"<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/> <link name="l1"/> <link name="l2"/> <link name="tool"/>
  <link name="left"/> <link name="right"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="3.15" effort="150"/>
  </joint>
  <joint name="j2" type="continuous">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0.4 0 0" rpy="1.57079632679 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="l2"/><child link="tool"/><origin xyz="0.1 0 0"/>
  </joint>
  <joint name="finger_left" type="prismatic">
    <parent link="tool"/><child link="left"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.1" effort="20"/>
  </joint>
  <joint name="finger_right" type="prismatic">
    <parent link="tool"/><child link="right"/><axis xyz="0 -1 0"/>
    <mimic joint="finger_left" multiplier="1" offset="0"/>
  </joint>
</robot>"#;

    #[test]
    fn loaded_chains_and_trees_carry_the_bodies_their_joints_move() {
        let with_mass = ARM
            .replace(
                "<link name=\"l2\"/>",
                "<link name=\"l2\"><inertial><origin xyz=\"0.2 0 0\"/><mass value=\"2\"/>\
                 <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.02\"/>\
                 </inertial></link>",
            )
            .replace(
                "<link name=\"left\"/>",
                "<link name=\"left\"><inertial><mass value=\"0.5\"/>\
                 <inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/>\
                 </inertial></link>",
            );
        let chain = DynChain::from_urdf(&with_mass, "base", "tool").unwrap();
        // l2 and the finger (off the chain, held at zero) ride on j2.
        let body = &chain.joints()[1].inertial;
        assert_eq!(body.mass, 2.5);
        assert_eq!(chain.joints()[0].inertial.mass, 0.0);
        // The finger at the tool (0.5, 0, 0.3) and l2's centre at (0.6, 0, 0.3).
        let expected =
            (Vector3::new(0.6, 0.0, 0.3) * 2.0 + Vector3::new(0.5, 0.0, 0.3) * 0.5) / 2.5;
        assert!((body.center_of_mass - expected).norm() < 1e-12);
        let tree = DynTree::from_urdf(&with_mass, "base", &["tool", "left"]).unwrap();
        let masses: Vec<f64> = tree
            .joints()
            .iter()
            .map(|j| j.joint.inertial.mass)
            .collect();
        assert_eq!(masses, [0.0, 2.0, 0.5]);
        let bad = with_mass.replace("<mass value=\"2\"/>", "<mass value=\"-2\"/>");
        let error = DynChain::from_urdf(&bad, "base", "tool").unwrap_err();
        assert!(
            error.message().contains("mass must be ≥ 0 kg, found -2"),
            "{error}"
        );
        assert!(error.line().is_some());
    }

    #[test]
    fn a_chain_is_its_joints_snapped_with_their_limits() {
        let (names, joints, home_pose) = chain_from_urdf(ARM, "base", "tool").unwrap();
        assert_eq!(names, ["j1", "j2"]);
        assert_eq!(
            joints[0],
            Joint::revolute(Vector3::z(), Vector3::new(0.0, 0.0, 0.3))
                .with_limits(-2.0, 2.0)
                .with_velocity_limit(3.15)
                .with_effort_limit(150.0)
        );
        // R_x(1.57079632679) z = −y exactly once snapped; continuous: no limits.
        assert_eq!(
            joints[1],
            Joint::revolute(-Vector3::y(), Vector3::new(0.4, 0.0, 0.3))
        );
        assert_eq!(home_pose.translation, Vector3::new(0.5, 0.0, 0.3));
        assert_eq!(home_pose.rotation[(1, 2)], -1.0);
        // The parts make a chain; at θ = (π/2, 0) the tool is at (0, 0.5, 0.3).
        let chain = PoeChain::<f64, 2>::new(joints.try_into().unwrap(), home_pose).unwrap();
        let g = chain.forward_kinematics(&[core::f64::consts::FRAC_PI_2, 0.0]);
        assert!((g.translation - Vector3::new(0.0, 0.5, 0.3)).amax() < 1e-15);
    }

    #[test]
    fn a_tree_carries_its_mimic_joints() {
        let (names, joints, frame_names, frames) =
            tree_from_urdf(ARM, "base", &["left", "right"]).unwrap();
        assert_eq!(names, ["j1", "j2", "finger_left", "finger_right"]);
        assert_eq!(frame_names, ["left", "right"]);
        assert_eq!(joints[3].mimic, Some(Mimic::new(2, 1.0, 0.0)));
        assert_eq!((joints[2].parent, joints[3].parent), (Some(1), Some(1)));
        assert_eq!(joints[2].joint.velocity_limit, Some(0.1));
        assert_eq!((frames[0].parent, frames[1].parent), (Some(2), Some(3)));
        let tree =
            PoeTree::<f64, 3, 2, 4>::new(joints.try_into().unwrap(), frames.try_into().unwrap())
                .unwrap();
        // Opening the left finger by 0.03 opens the right one as much.
        let [left, right] = tree.frame_poses(&[0.0, 0.0, 0.03]);
        let [open_left, open_right] = tree.frame_poses(&[0.0, 0.0, 0.0]);
        let spread = (left.translation - right.translation).norm();
        let closed = (open_left.translation - open_right.translation).norm();
        assert!((spread - closed - 0.06).abs() < 1e-15, "{spread} {closed}");
    }

    #[test]
    fn errors_say_where_and_what() {
        let error = chain_from_urdf(ARM, "base", "tol").unwrap_err();
        assert_eq!(error.line(), None);
        assert_eq!(
            error.to_string(),
            "no link `tol` in the URDF (did you mean `tool`?); its links are `base`, `l1`, `l2`, \
             `tool`, `left`, `right`"
        );
        let bad_axis = ARM.replace("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 2 0\"/>");
        let error = tree_from_urdf(&bad_axis, "base", &["left"]).unwrap_err();
        assert_eq!((error.line(), error.column()), (Some(18), Some(46)));
        assert_eq!(
            error.message(),
            "joint 3 (`finger_left`): v must be a unit vector, found norm 2.000"
        );
        let mimic = chain_from_urdf(ARM, "base", "right").unwrap_err();
        assert_eq!(
            mimic.with_file("arm.urdf").to_string(),
            "arm.urdf:23:5: joint `finger_right` mimics `finger_left`: mimic joints are not \
             supported; a product-of-exponentials chain has one independent variable per joint"
        );
        let negative = ARM.replace("velocity=\"3.15\"", "velocity=\"-3.15\"");
        let error = chain_from_urdf(&negative, "base", "tool").unwrap_err();
        assert_eq!((error.line(), error.column()), (Some(8), Some(43)));
        assert!(error
            .message()
            .contains("`velocity` must be a positive number"));
        // The error is a std error, printable with `?` from main.
        let boxed: Box<dyn std::error::Error> = Box::new(error);
        assert!(boxed
            .to_string()
            .starts_with("8:43: joint `j1`: limit: `velocity`"));
    }
}
