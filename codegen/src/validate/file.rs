//! Stage 2 for a chain read from a URDF or TOML file: the
//! [`Description`] into a checked [`Chain`], with the rules and the snapping
//! of the attribute syntax and one more rule, every number finite. Every
//! problem is collected, each with where in the file it is written.

use screwgen_urdf::rules::{
    finite_problem, inertia_problem, joint_label, limits_problem, mass_problem, rotation_problem,
    snap_constant, snap_rotation, snap_unit_vector,
};

use super::{bound_problem, unit_axis};
use crate::attr;
use crate::description::{
    Description, Diagnostic, JointDescription, Location, MotionDescription, TreeDescription,
};
use crate::model::{
    Chain, Coupling, Frame, HomePose, Joint, Motion, ScalarType, Term, TermVector, Tree, TreeJoint,
};

/// The scalar type and snapping threshold of a chain read from a file: the
/// file holds the geometry, the place that uses it chooses these.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// The scalar type of the generated code.
    pub scalar: ScalarType,
    /// Constants this close to 0 (or to ±1, see [`snap_unit_vector`]) are snapped.
    pub snap: f64,
    /// Axes whose norm is within [`NORMALIZE_TOLERANCE`](screwgen_urdf::rules::NORMALIZE_TOLERANCE) of 1 are
    /// normalized instead of refused (`normalize_axes`); off by default.
    pub normalize_axes: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            scalar: ScalarType::F64,
            snap: attr::DEFAULT_SNAP,
            normalize_axes: false,
        }
    }
}

/// Checks and snaps a chain read from a file: the rules of the attribute
/// syntax, and every number finite. All problems are reported, each with
/// where it is written.
///
/// # Errors
/// The problems found.
pub fn validate_description(
    description: &Description,
    settings: Settings,
) -> Result<Chain, Vec<Diagnostic>> {
    let mut validator = FileValidator {
        snap: settings.snap,
        normalize_axes: settings.normalize_axes,
        diagnostics: Vec::new(),
    };
    validator.check_has_joints(description);
    let joints: Vec<Joint> = (description.joints.iter().enumerate())
        .filter_map(|(index, joint)| validator.joint(index, joint))
        .collect();
    let home_pose = validator.home_pose(description);
    match home_pose {
        Some(home_pose) if validator.diagnostics.is_empty() => Ok(Chain {
            scalar: settings.scalar,
            joints,
            home_pose,
            parameters: Vec::new(),
            snap: settings.snap,
        }),
        _ => Err(validator.diagnostics),
    }
}

/// Checks and snaps a tree read from a file: each joint and each frame's g0
/// as for a chain, each mimic's multiplier and offset finite. All problems
/// are reported, each with where it is written.
///
/// # Errors
/// The problems found.
pub fn validate_tree_description(
    description: &TreeDescription,
    settings: Settings,
) -> Result<Tree, Vec<Diagnostic>> {
    let mut validator = FileValidator {
        snap: settings.snap,
        normalize_axes: settings.normalize_axes,
        diagnostics: Vec::new(),
    };
    let mut joints = Vec::with_capacity(description.joints.len());
    for (index, tree_joint) in description.joints.iter().enumerate() {
        let joint = validator.joint(index, &tree_joint.joint);
        let mimic = tree_joint.mimic.as_ref().and_then(|mimic| {
            let label = joint_label(index, tree_joint.joint.name.as_deref());
            let numbers = [mimic.multiplier, mimic.offset];
            validator
                .check_finite(&label, "mimic", &numbers, mimic.location)
                .then(|| Coupling {
                    master: mimic.master,
                    multiplier: mimic.multiplier,
                    offset: snap_constant(mimic.offset, settings.snap),
                })
        });
        if let Some(joint) = joint {
            joints.push(TreeJoint {
                joint,
                parent: tree_joint.parent,
                mimic,
            });
        }
    }
    let frames: Vec<Option<Frame>> = description
        .frames
        .iter()
        .map(|frame| {
            let home_pose = validator.pose(
                &format!("frame `{}`: g0", frame.name),
                &frame.rotation,
                &frame.translation,
                frame.location,
            )?;
            Some(Frame {
                name: frame.name.clone(),
                parent: frame.parent,
                home_pose,
            })
        })
        .collect();
    if !validator.diagnostics.is_empty() {
        return Err(validator.diagnostics);
    }
    Ok(Tree {
        scalar: settings.scalar,
        joints,
        frames: frames.into_iter().flatten().collect(),
        parameters: Vec::new(),
        snap: settings.snap,
    }
    .snapped_in_joint_frames())
}

/// The velocity and effort limits of `joint`, each with its key and where
/// it is written (a URDF writes both in `<limit>`, with the position limits).
fn bounds(joint: &JointDescription) -> [(&'static str, Option<f64>, Option<Location>); 2] {
    let at = |own: Option<Location>| own.or(joint.limits_location).or(joint.location);
    [
        (
            attr::VELOCITY_LIMIT,
            joint.velocity_limit,
            at(joint.velocity_limit_location),
        ),
        (
            attr::EFFORT_LIMIT,
            joint.effort_limit,
            at(joint.effort_limit_location),
        ),
    ]
}

/// The problems found so far, and the snapping threshold.
struct FileValidator {
    snap: f64,
    normalize_axes: bool,
    diagnostics: Vec<Diagnostic>,
}

impl FileValidator {
    fn problem(&mut self, location: Option<Location>, message: String) {
        self.diagnostics
            .push(Diagnostic::in_file(location, message));
    }

    /// A chain needs at least one joint: with none there is no Jacobian to generate.
    fn check_has_joints(&mut self, description: &Description) {
        if description.joints.is_empty() {
            self.problem(
                None,
                "the chain has no joints; list them base to tool under `joints`".to_string(),
            );
        }
    }

    /// Every number must be finite: a NaN or ∞ from a file would reach the
    /// generated code as a literal that does not compile, or worse, one that does.
    fn check_finite(
        &mut self,
        label: &str,
        key: &str,
        values: &[f64],
        location: Option<Location>,
    ) -> bool {
        match finite_problem(label, key, values) {
            Some(message) => {
                self.problem(location, message);
                false
            }
            None => true,
        }
    }

    /// Joint `index`, checked and snapped; `None` (and the problems recorded)
    /// when it breaks a rule.
    fn joint(&mut self, index: usize, joint: &JointDescription) -> Option<Joint> {
        let label = joint_label(index, joint.name.as_deref());
        if !self.check_joint_is_finite(&label, joint) {
            return None;
        }
        let (axis_key, axis) = match &joint.motion {
            MotionDescription::Revolute { omega, .. }
            | MotionDescription::Helical { omega, .. } => (attr::OMEGA, omega),
            MotionDescription::Prismatic { v } => (attr::V, v),
        };
        let axis = match unit_axis(&label, axis_key, axis, self.normalize_axes) {
            Ok(axis) => axis,
            Err(message) => {
                self.problem(joint.axis_location.or(joint.location), message);
                return None;
            }
        };
        if let Some([lower, upper]) = joint.limits {
            if let Some(message) = limits_problem(&label, lower, upper) {
                self.problem(joint.limits_location.or(joint.location), message);
                return None;
            }
        }
        let mut bounded = true;
        for (key, bound, at) in bounds(joint) {
            if let Some(message) = bound.and_then(|value| bound_problem(&label, key, value)) {
                self.problem(at, message);
                bounded = false;
            }
        }
        if !bounded {
            return None;
        }
        let axis = snap_unit_vector(axis, self.snap);
        let motion = match &joint.motion {
            MotionDescription::Revolute { q, .. } => Motion::Revolute {
                axis,
                point: self.point(q),
            },
            MotionDescription::Prismatic { .. } => Motion::Prismatic { direction: axis },
            MotionDescription::Helical { q, pitch, .. } => Motion::Helical {
                axis,
                point: self.point(q),
                pitch: self.constant(*pitch),
            },
        };
        Some(Joint {
            name: joint.name.clone(),
            motion,
            limits: joint.limits.map(|limits| limits.map(|x| self.constant(x))),
            velocity_limit: joint.velocity_limit.map(Term::Const),
            effort_limit: joint.effort_limit.map(Term::Const),
            body: self.body(index, joint)?,
        })
    }

    /// The body `joint` moves, each `<inertial>` of it checked where it is
    /// written by the reader's rules (a finite centre of mass, then
    /// [`mass_problem`], then [`inertia_problem`]), one message each.
    fn body(&mut self, index: usize, joint: &JointDescription) -> Option<crate::model::Body> {
        let Some(body) = &joint.body else {
            return Some(crate::model::Body::massless());
        };
        let mut ok = true;
        for part in &body.parts {
            let problem = finite_problem(&part.label, "center of mass", &part.center_of_mass)
                .or_else(|| mass_problem(&part.label, part.mass))
                .or_else(|| inertia_problem(&part.label, part.mass, &part.inertia));
            if let Some(message) = problem {
                self.problem(part.location.or(joint.location), message);
                ok = false;
            }
        }
        let label = joint_label(index, joint.name.as_deref());
        let armature = crate::validate::dynamics::armature_problem(&label, body.armature);
        if let Some(message) = armature {
            self.problem(joint.location, message);
            ok = false;
        }
        ok.then(|| crate::model::Body {
            mass: Term::Const(body.mass),
            center_of_mass: body.center_of_mass.map(Term::Const),
            inertia: body.inertia.map(|row| row.map(Term::Const)),
            armature: Term::Const(body.armature),
        })
    }

    /// Every number of the joint finite, each key reported where it is written.
    fn check_joint_is_finite(&mut self, label: &str, joint: &JointDescription) -> bool {
        let (axis_key, axis, point, pitch) = match &joint.motion {
            MotionDescription::Revolute { omega, q } => (attr::OMEGA, omega, Some(q), None),
            MotionDescription::Prismatic { v } => (attr::V, v, None, None),
            MotionDescription::Helical { omega, q, pitch } => {
                (attr::OMEGA, omega, Some(q), Some(*pitch))
            }
        };
        let axis_at = joint.axis_location.or(joint.location);
        let mut ok = self.check_finite(label, axis_key, axis, axis_at);
        if let Some(q) = point {
            ok &= self.check_finite(label, attr::Q, q, joint.location);
        }
        if let Some(h) = pitch {
            ok &= self.check_finite(label, attr::PITCH, &[h], joint.location);
        }
        if let Some(limits) = joint.limits {
            let limits_at = joint.limits_location.or(joint.location);
            ok &= self.check_finite(label, attr::LIMITS, &limits, limits_at);
        }
        for (key, bound, at) in bounds(joint) {
            if let Some(value) = bound {
                ok &= self.check_finite(label, key, &[value], at);
            }
        }
        ok
    }

    /// g0, checked (finite, a proper rotation) and snapped.
    fn home_pose(&mut self, description: &Description) -> Option<HomePose> {
        self.pose(
            "g0",
            &description.rotation,
            &description.translation,
            description.home_pose_location,
        )
    }

    /// A pose (`what`: how messages name it), checked (finite, a proper
    /// rotation) and snapped.
    fn pose(
        &mut self,
        what: &str,
        rotation: &[[f64; 3]; 3],
        translation: &[f64; 3],
        at: Option<Location>,
    ) -> Option<HomePose> {
        let mut ok = true;
        if let Some(message) = finite_problem(what, "rotation", rotation.as_flattened()) {
            self.problem(at, message);
            ok = false;
        } else if let Some(message) = rotation_problem(rotation) {
            let message = match what {
                "g0" => message,
                _ => format!("{what}: {message}"),
            };
            self.problem(at, message);
            ok = false;
        }
        ok &= self.check_finite(what, "translation", translation, at);
        ok.then(|| HomePose {
            rotation: snap_rotation(*rotation, self.snap),
            translation: self.point(translation),
        })
    }

    /// A number of the file as a term, 0 when within `snap` of 0.
    fn constant(&self, value: f64) -> Term {
        Term::Const(snap_constant(value, self.snap))
    }

    fn point(&self, point: &[f64; 3]) -> TermVector {
        point.map(|x| self.constant(x))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A revolute joint about z with the given velocity and effort limits,
    /// its `<limit>` at line 7 (as a URDF writes them, with no location of
    /// their own).
    fn urdf_joint(velocity: Option<f64>, effort: Option<f64>) -> Description {
        let at = |line| Some(Location { line, column: 3 });
        Description {
            joints: vec![JointDescription {
                name: Some("elbow".to_string()),
                motion: MotionDescription::Revolute {
                    omega: [0.0, 0.0, 1.0],
                    q: [0.0; 3],
                },
                limits: Some([-1.0, 1.0]),
                velocity_limit: velocity,
                effort_limit: effort,
                location: at(4),
                axis_location: at(6),
                limits_location: at(7),
                velocity_limit_location: None,
                effort_limit_location: None,
                body: None,
            }],
            rotation: crate::model::IDENTITY,
            translation: [0.0; 3],
            home_pose_location: None,
        }
    }

    #[test]
    fn velocity_and_effort_limits_reach_the_model_unsnapped() {
        let chain = validate_description(&urdf_joint(Some(3.15), Some(1e-10)), Settings::default())
            .unwrap();
        assert_eq!(chain.joints[0].velocity_limit, Some(Term::Const(3.15)));
        // Below the snapping threshold, and still a bound.
        assert_eq!(chain.joints[0].effort_limit, Some(Term::Const(1e-10)));
        let chain = validate_description(&urdf_joint(None, None), Settings::default()).unwrap();
        assert_eq!(chain.joints[0].velocity_limit, None);
        assert_eq!(chain.joints[0].effort_limit, None);
    }

    #[test]
    fn a_bound_without_a_location_of_its_own_is_reported_at_the_limits() {
        let errors = validate_description(&urdf_joint(Some(-2.0), Some(0.0)), Settings::default())
            .unwrap_err();
        let rendered: Vec<String> = errors.iter().map(|d| d.render("arm.urdf")).collect();
        assert_eq!(
            rendered,
            [
                "arm.urdf:7:3: joint 1 (`elbow`): velocity_limit must be positive, found -2",
                "arm.urdf:7:3: joint 1 (`elbow`): effort_limit must be positive, found 0",
            ]
        );
    }
}
