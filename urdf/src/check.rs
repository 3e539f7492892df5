//! The rules of [`crate::rules`] applied to a whole chain or tree: what a
//! front end that takes the model as it is (a run-time loader) calls, in
//! the order and with the messages of the derive's validation.

use crate::error::{Diagnostic, Position, UrdfError};
use crate::model::{Pose, UrdfChain, UrdfInertial, UrdfJoint, UrdfTree};
use crate::rules::{
    finite_problem, inertia_problem, joint_label, limits_problem, mass_problem, rotation_problem,
    snap_constant, snap_in_joint_frames, snap_rotation, snap_unit_vector, unit_axis, TreeAxis,
    TreeFramePose, DEFAULT_SNAP,
};

/// How the numbers of a file are checked and snapped: the snapping
/// threshold, and whether axes of a norm near 1 are normalized (see
/// [`unit_axis`]).
///
/// # Example
///
/// ```
/// use screwgen_urdf::{rules::DEFAULT_SNAP, Rules};
///
/// let rules = Rules::default();
/// assert_eq!((rules.snap, rules.normalize_axes), (DEFAULT_SNAP, false));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rules {
    /// Numbers this close to 0 (or to ±1, see
    /// [`snap_unit_vector`]) are snapped.
    pub snap: f64,
    /// Axes whose norm is within
    /// [`NORMALIZE_TOLERANCE`](crate::rules::NORMALIZE_TOLERANCE) of 1 are
    /// divided by it instead of refused.
    pub normalize_axes: bool,
}

impl Default for Rules {
    fn default() -> Self {
        Rules {
            snap: DEFAULT_SNAP,
            normalize_axes: false,
        }
    }
}

/// The problems found so far.
struct Checker {
    rules: Rules,
    diagnostics: Vec<Diagnostic>,
}

impl Checker {
    fn new(rules: Rules) -> Self {
        Checker {
            rules,
            diagnostics: Vec::new(),
        }
    }

    fn problem(&mut self, position: Option<&Position>, message: String) {
        self.diagnostics
            .push(Diagnostic::in_file(position.cloned(), message));
    }

    /// `values` finite, else the problem recorded.
    fn finite(&mut self, label: &str, key: &str, values: &[f64], at: Option<&Position>) -> bool {
        match finite_problem(label, key, values) {
            Some(message) => {
                self.problem(at, message);
                false
            }
            None => true,
        }
    }

    /// Joint `index`, checked and snapped; `None` (and the problems
    /// recorded) when it breaks a rule.
    fn joint(&mut self, index: usize, joint: &UrdfJoint) -> Option<UrdfJoint> {
        let label = joint_label(index, Some(&joint.name));
        let key = if joint.kind.is_revolute() {
            "omega"
        } else {
            "v"
        };
        let axis_at = joint.axis_position.as_ref().or(joint.position.as_ref());
        let limits_at = joint.limits_position.as_ref().or(joint.position.as_ref());
        let mut finite = self.finite(&label, key, &joint.axis, axis_at);
        if joint.kind.is_revolute() {
            finite &= self.finite(&label, "q", &joint.point, joint.position.as_ref());
        }
        if let Some(limits) = joint.limits {
            finite &= self.finite(&label, "limits", &limits, limits_at);
        }
        for inertial in &joint.link_inertials {
            finite &= self.inertial(inertial);
        }
        if !finite {
            return None;
        }
        let axis = match unit_axis(&label, key, &joint.axis, self.rules.normalize_axes, None) {
            Ok(axis) => axis,
            Err(message) => {
                self.problem(axis_at, message);
                return None;
            }
        };
        if let Some([lower, upper]) = joint.limits {
            if let Some(message) = limits_problem(&label, lower, upper) {
                self.problem(limits_at, message);
                return None;
            }
        }
        let snap = self.rules.snap;
        Some(UrdfJoint {
            axis: snap_unit_vector(axis, snap),
            point: joint.point.map(|x| snap_constant(x, snap)),
            limits: joint
                .limits
                .map(|limits| limits.map(|x| snap_constant(x, snap))),
            ..joint.clone()
        })
    }

    /// A link's `<inertial>` (in the base frame), checked: a finite centre
    /// of mass, a finite mass ≥ 0 and a physical inertia; one problem at
    /// most, at the `<inertial>`.
    fn inertial(&mut self, inertial: &UrdfInertial) -> bool {
        let label = format!("link `{}`: inertial", inertial.link);
        let problem = finite_problem(&label, "center of mass", &inertial.center_of_mass)
            .or_else(|| mass_problem(&label, inertial.mass))
            .or_else(|| inertia_problem(&label, inertial.mass, &inertial.inertia));
        match problem {
            Some(message) => {
                self.problem(inertial.position.as_ref(), message);
                false
            }
            None => true,
        }
    }

    /// A pose (`what`: how messages name it), checked (finite, a proper
    /// rotation) and snapped.
    fn pose(&mut self, what: &str, pose: &Pose) -> Option<Pose> {
        let mut ok = true;
        if let Some(message) = finite_problem(what, "rotation", pose.rotation.as_flattened()) {
            self.problem(None, message);
            ok = false;
        } else if let Some(message) = rotation_problem(&pose.rotation) {
            let message = match what {
                "g0" => message,
                _ => format!("{what}: {message}"),
            };
            self.problem(None, message);
            ok = false;
        }
        ok &= self.finite(what, "translation", &pose.translation, None);
        ok.then(|| Pose {
            rotation: snap_rotation(pose.rotation, self.rules.snap),
            translation: pose.translation.map(|x| snap_constant(x, self.rules.snap)),
        })
    }

    fn finish<T>(self, value: T) -> Result<T, UrdfError> {
        if self.diagnostics.is_empty() {
            Ok(value)
        } else {
            Err(UrdfError::new(self.diagnostics))
        }
    }
}

impl UrdfChain {
    /// The chain checked and snapped with `rules`, as the derive does: every
    /// number finite, each axis a unit vector (or normalized), limits
    /// ordered, g0 a proper rotation, every `<inertial>` that counts
    /// physical ([`mass_problem`](crate::rules::mass_problem),
    /// [`inertia_problem`](crate::rules::inertia_problem)); then axes,
    /// points, limits and g0 snapped. Velocity and effort limits and the
    /// inertials are kept as read.
    ///
    /// # Errors
    ///
    /// Every problem found, each at the place it is written.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_urdf::{read_chain, Rules};
    ///
    /// let urdf = r#"<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
    ///   <joint name="j1" type="continuous"><parent link="a"/><child link="b"/>
    ///     <origin rpy="1.57079632679 0 0"/><axis xyz="0 0 1"/></joint>
    ///   <joint name="j2" type="prismatic"><parent link="b"/><child link="c"/>
    ///     <axis xyz="0.9 0 0"/></joint></robot>"#;
    /// let rules = Rules::default();
    /// let error = read_chain(urdf, "a", "c").unwrap().checked(rules).unwrap_err();
    /// assert_eq!(error.to_string(), "5:5: joint 2 (`j2`): v must be a unit vector, found norm 0.900");
    ///
    /// let chain = read_chain(urdf, "a", "b").unwrap();
    /// // R_x(π/2) z = −y, up to the residue of 1.57079632679, which snaps.
    /// assert!(chain.joints[0].axis[2] != 0.0);
    /// assert_eq!(chain.checked(rules).unwrap().joints[0].axis, [0.0, -1.0, 0.0]);
    /// ```
    pub fn checked(&self, rules: Rules) -> Result<UrdfChain, UrdfError> {
        let mut checker = Checker::new(rules);
        let joints: Vec<UrdfJoint> = (self.joints.iter().enumerate())
            .filter_map(|(index, joint)| checker.joint(index, joint))
            .collect();
        let home_pose = checker.pose("g0", &self.home_pose);
        match home_pose {
            Some(home_pose) => checker.finish(UrdfChain { joints, home_pose }),
            None => Err(UrdfError::new(checker.diagnostics)),
        }
    }
}

impl UrdfTree {
    /// The tree checked and snapped with `rules`, as the derive does: each
    /// joint as by [`UrdfChain::checked`], each mimic's multiplier and
    /// offset finite (the offset snapped), each frame's g0 a proper
    /// rotation, snapped; then every axis, point and g0 snapped once more
    /// in its joint's frame
    /// ([`snap_in_joint_frames`](crate::rules::snap_in_joint_frames)), as
    /// the derive's generated code has them.
    ///
    /// # Errors
    ///
    /// Every problem found, each at the place it is written.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_urdf::{read_tree, Rules};
    ///
    /// let urdf = r#"<robot name="r"><link name="a"/><link name="b"/>
    ///   <joint name="j" type="continuous"><parent link="a"/><child link="b"/>
    ///     <origin xyz="1e-12 0 1"/></joint></robot>"#;
    /// let tree = read_tree(urdf, "a", &["b"]).unwrap().checked(Rules::default()).unwrap();
    /// assert_eq!(tree.frames[0].home_pose.translation, [0.0, 0.0, 1.0]);
    /// ```
    pub fn checked(&self, rules: Rules) -> Result<UrdfTree, UrdfError> {
        let mut checker = Checker::new(rules);
        let mut tree = self.clone();
        for (index, tree_joint) in tree.joints.iter_mut().enumerate() {
            if let Some(joint) = checker.joint(index, &tree_joint.joint) {
                tree_joint.joint = joint;
            }
            if let Some(mimic) = &mut tree_joint.mimic {
                let label = joint_label(index, Some(&tree_joint.joint.name));
                let numbers = [mimic.multiplier, mimic.offset];
                if checker.finite(&label, "mimic", &numbers, mimic.position.as_ref()) {
                    mimic.offset = snap_constant(mimic.offset, rules.snap);
                }
            }
        }
        for frame in &mut tree.frames {
            let what = format!("frame `{}`: g0", frame.name);
            if let Some(pose) = checker.pose(&what, &frame.home_pose) {
                frame.home_pose = pose;
            }
        }
        if checker.diagnostics.is_empty() {
            snap_tree_in_joint_frames(&mut tree, rules.snap);
        }
        checker.finish(tree)
    }
}

/// The checked `tree`'s numbers snapped in its joint frames, as the derive's
/// generated code has them ([`snap_in_joint_frames`]).
fn snap_tree_in_joint_frames(tree: &mut UrdfTree, snap: f64) {
    let mut axes: Vec<TreeAxis> = tree
        .joints
        .iter()
        .map(|tree_joint| TreeAxis {
            parent: tree_joint.parent,
            axis: tree_joint.joint.axis,
            point: tree_joint
                .joint
                .kind
                .is_revolute()
                .then_some(tree_joint.joint.point),
        })
        .collect();
    let mut poses: Vec<TreeFramePose> = tree
        .frames
        .iter()
        .map(|frame| TreeFramePose {
            parent: frame.parent,
            rotation: frame.home_pose.rotation,
            translation: frame.home_pose.translation,
        })
        .collect();
    snap_in_joint_frames(&mut axes, &mut poses, snap);
    for (tree_joint, snapped) in tree.joints.iter_mut().zip(&axes) {
        tree_joint.joint.axis = snapped.axis;
        if let Some(point) = snapped.point {
            tree_joint.joint.point = point;
        }
    }
    for (frame, snapped) in tree.frames.iter_mut().zip(&poses) {
        frame.home_pose = Pose {
            rotation: snapped.rotation,
            translation: snapped.translation,
        };
    }
}
