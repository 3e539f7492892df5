//! A chain read from a file: the numbers of its product-of-exponentials
//! description before validation, and where in the file each came from.
//!
//! Two readers produce it: [`crate::urdf::from_urdf`] (the serial chain of a
//! URDF between two links, converted numerically) and [`from_toml`] (the
//! run-time evaluator's schema written as TOML). Then
//! [`crate::validate::validate_description`] applies the checks and the
//! snapping of the attribute syntax, so that a chain is the same
//! [`crate::model::Chain`] whichever way it was written.
//!
//! # The TOML schema
//!
//! The schema is the one `screwgen::PoeChain` reads and writes with serde
//! (documented there, also as JSON), with the keys of the `#[chain(...)]`
//! attribute:
//!
//! ```toml
//! [[joints]]
//! type = "revolute"          # "revolute", "prismatic" or "helical"
//! name = "shoulder"          # optional: the joint's name (JOINT_NAMES)
//! omega = [0, 0, 1]          # unit axis ω (revolute, helical)
//! q = [0, 0, 0]              # a point on the axis (revolute, helical)
//! limits = [-3.14, 3.14]     # optional: [lower, upper]
//! velocity_limit = 3.15      # optional: largest |θ̇|, rad/s (m/s if prismatic)
//! effort_limit = 150         # optional: largest |τ|, N·m (N if prismatic)
//! mass = 3.7                 # optional: the body it moves, kg (0)
//! com = [0, 0.1, 0.05]       # optional: its centre of mass (zero)
//! inertia = [[0.01, 0, 0], [0, 0.01, 0], [0, 0, 0.006]]  # optional: about the COM, by rows (zero)
//! armature = 0.02            # optional: reflected rotor inertia on M's diagonal (0)
//!
//! [[joints]]
//! type = "prismatic"
//! v = [0, 0, 1]              # unit direction (prismatic)
//!
//! [[joints]]
//! type = "helical"
//! omega = [0, 0, 1]
//! q = [0.5, 0, 0]
//! pitch = 0.01               # metres per radian (helical)
//!
//! [g0]                       # optional: the tool pose at θ = 0 (identity)
//! rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]   # by rows; optional (identity)
//! translation = [0.5, 0, 0.2]                     # optional (zero)
//! ```
//!
//! The body keys (`mass`, `com`, `inertia`, `armature`) are those of the
//! run-time serde schema, in the base frame at θ = 0; `#[chain(file = ..,
//! dynamics)]` generates the dynamics from them. A bad one (a negative or
//! non-finite mass, an inertia that is not symmetric positive semi-definite,
//! breaks the triangle inequality or sits on a massless body, a negative
//! armature) is an error at its key, by the rules of an URDF `<inertial>`.
//!
//! Every other key is an error, and so is a key that does not belong to the
//! joint's type. Numbers are constants (a file has no struct fields); the
//! scalar type and the snapping threshold are chosen where the file is used
//! (`#[chain(file = "arm.toml", scalar = f32)]`, `Builder::scalar`).

use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

use screwgen_urdf::rules::{armature_problem, finite_problem, inertia_problem, mass_problem};

use crate::attr;
use crate::model::IDENTITY;

/// A position in a text file, both numbers from 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Location {
    /// The line.
    pub line: usize,
    /// The column, in characters.
    pub column: usize,
}

impl Location {
    /// The line and column of byte `offset` of `text`.
    pub fn of(text: &str, offset: usize) -> Self {
        let before = &text[..offset.min(text.len())];
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        Location {
            line: before.matches('\n').count() + 1,
            column: before[line_start..].chars().count() + 1,
        }
    }
}

/// What a [`Diagnostic`] is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Subject {
    /// The file's content.
    File,
    /// The `base` link asked for.
    Base,
    /// The `tip` link asked for.
    Tip,
    /// Entry `i` (from 0) of the `frames` asked for.
    Frame(usize),
}

/// One problem with a description file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// What it is about.
    pub subject: Subject,
    /// Where in the file, if it is about one place.
    pub location: Option<Location>,
    /// What is wrong (lowercase, no trailing period).
    pub message: String,
}

impl Diagnostic {
    /// A problem at `location` of the file.
    pub fn in_file(location: Option<Location>, message: impl Into<String>) -> Self {
        Diagnostic {
            subject: Subject::File,
            location,
            message: message.into(),
        }
    }

    /// The message as a compiler would print it for `file`:
    /// `file:line:column: message`.
    pub fn render(&self, file: &str) -> String {
        match self.location {
            Some(at) => format!("{file}:{}:{}: {}", at.line, at.column, self.message),
            None => format!("{file}: {}", self.message),
        }
    }
}

/// How a joint moves, with its screw data at θ = 0 in the base frame.
#[derive(Clone, Debug, PartialEq)]
pub enum MotionDescription {
    /// Rotation about `omega` through `q`.
    Revolute {
        /// ω.
        omega: [f64; 3],
        /// q.
        q: [f64; 3],
    },
    /// Translation along `v`.
    Prismatic {
        /// v.
        v: [f64; 3],
    },
    /// Screw motion about `omega` through `q` with `pitch`.
    Helical {
        /// ω.
        omega: [f64; 3],
        /// q.
        q: [f64; 3],
        /// h, metres per radian.
        pitch: f64,
    },
}

/// One joint as read.
#[derive(Clone, Debug, PartialEq)]
pub struct JointDescription {
    /// Its name.
    pub name: Option<String>,
    /// Its motion.
    pub motion: MotionDescription,
    /// `[lower, upper]`, if given.
    pub limits: Option<[f64; 2]>,
    /// The largest |θ̇| (rad/s, or m/s), if given: TOML `velocity_limit`,
    /// URDF `<limit velocity="..">`.
    pub velocity_limit: Option<f64>,
    /// The largest |τ| (N·m, or N), if given: TOML `effort_limit`, URDF
    /// `<limit effort="..">`.
    pub effort_limit: Option<f64>,
    /// Where the joint is written.
    pub location: Option<Location>,
    /// Where its axis or direction is written.
    pub axis_location: Option<Location>,
    /// Where its limits are written.
    pub limits_location: Option<Location>,
    /// Where its velocity limit is written (`None`: where its limits are).
    pub velocity_limit_location: Option<Location>,
    /// Where its effort limit is written (`None`: where its limits are).
    pub effort_limit_location: Option<Location>,
    /// The rigid body the joint moves, if the file gives inertials (a URDF's
    /// `<inertial>`s); `None`: massless.
    pub body: Option<BodyDescription>,
}

/// The body a joint moves, as read from a file: every link fixed behind it
/// merged (parallel-axis theorem), base frame at θ = 0, and each
/// `<inertial>` merged into it as written, to check where it is written.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyDescription {
    /// m (kg).
    pub mass: f64,
    /// c, the centre of mass.
    pub center_of_mass: [f64; 3],
    /// I_c about c, by rows.
    pub inertia: [[f64; 3]; 3],
    /// The armature (0 where the file has none).
    pub armature: f64,
    /// The inertials merged, each with its label and location.
    pub parts: Vec<InertialDescription>,
}

/// One `<inertial>` as written (in the base frame at θ = 0).
#[derive(Clone, Debug, PartialEq)]
pub struct InertialDescription {
    /// How messages name it: "link `forearm`: inertial".
    pub label: String,
    /// m (kg).
    pub mass: f64,
    /// c.
    pub center_of_mass: [f64; 3],
    /// I_c, by rows.
    pub inertia: [[f64; 3]; 3],
    /// Where it is written.
    pub location: Option<Location>,
}

/// A chain as read from a file, base to tool.
#[derive(Clone, Debug, PartialEq)]
pub struct Description {
    /// The joints, base to tool.
    pub joints: Vec<JointDescription>,
    /// g0's rotation, by rows.
    pub rotation: [[f64; 3]; 3],
    /// g0's translation.
    pub translation: [f64; 3],
    /// Where g0 is written.
    pub home_pose_location: Option<Location>,
}

/// How a mimic joint of a [`TreeDescription`] follows an independent joint:
/// θ = multiplier · θ_master + offset.
#[derive(Clone, Debug, PartialEq)]
pub struct MimicDescription {
    /// The index in [`TreeDescription::joints`] of the root master (a joint
    /// without a mimic of its own).
    pub master: usize,
    /// The factor on the master's θ.
    pub multiplier: f64,
    /// The offset added.
    pub offset: f64,
    /// Where the `<mimic>` is written.
    pub location: Option<Location>,
}

/// One joint of a tree as read.
#[derive(Clone, Debug, PartialEq)]
pub struct TreeJointDescription {
    /// The joint.
    pub joint: JointDescription,
    /// The index in [`TreeDescription::joints`] of its parent (smaller),
    /// `None` on the base.
    pub parent: Option<usize>,
    /// What drives it, for a mimic joint.
    pub mimic: Option<MimicDescription>,
}

/// One frame of a tree as read.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameDescription {
    /// Its name.
    pub name: String,
    /// The index in [`TreeDescription::joints`] of the joint it moves
    /// with, `None` on the base.
    pub parent: Option<usize>,
    /// g0's rotation, by rows, in the base frame.
    pub rotation: [[f64; 3]; 3],
    /// g0's translation.
    pub translation: [f64; 3],
    /// Where the frame is written.
    pub location: Option<Location>,
}

/// A kinematic tree as read from a file: joints parents first, frames in
/// the order asked for.
#[derive(Clone, Debug, PartialEq)]
pub struct TreeDescription {
    /// The joints, parents first.
    pub joints: Vec<TreeJointDescription>,
    /// The frames.
    pub frames: Vec<FrameDescription>,
}

impl TreeDescription {
    /// The numbers of its independent joints (N) and of all its joints.
    pub fn joint_counts(&self) -> (usize, usize) {
        let independent = self.joints.iter().filter(|j| j.mimic.is_none()).count();
        (independent, self.joints.len())
    }
}

// ------------------------------------------------------------------ TOML

/// The top level of the schema.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ChainTable {
    joints: Vec<Spanned<JointTable>>,
    #[serde(default)]
    g0: Option<Spanned<PoseTable>>,
}

/// The two joint tables, with the chain schema's keys written once:
/// `JointTable` (a chain's joint: a flat table whose `type` says which keys
/// belong, checked after reading, as the run-time evaluator does) and
/// `TreeJointTable`, the same keys plus `parent` and `mimic` (a table of
/// its own, not `JointTable` with two more optional keys, and not a
/// `#[serde(flatten)]` of it, which serde does not combine with
/// `deny_unknown_fields`: a chain's joint must reject them with serde's
/// list of the keys it has), with `TreeJointTable::split` back into the
/// chain joint and the two.
macro_rules! joint_tables {
    ($($key:ident: $type:ty,)*) => {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct JointTable {
            #[serde(rename = "type")]
            kind: Spanned<String>,
            $(
                #[serde(default)]
                $key: $type,
            )*
        }

        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct TreeJointTable {
            #[serde(rename = "type")]
            kind: Spanned<String>,
            $(
                #[serde(default)]
                $key: $type,
            )*
            #[serde(default)]
            parent: Option<Spanned<usize>>,
            #[serde(default)]
            mimic: Option<Spanned<MimicTable>>,
        }

        impl TreeJointTable {
            /// The chain joint, its parent and its mimic.
            fn split(self) -> (JointTable, Option<Spanned<usize>>, Option<Spanned<MimicTable>>) {
                let joint = JointTable {
                    kind: self.kind,
                    $($key: self.$key,)*
                };
                (joint, self.parent, self.mimic)
            }
        }
    };
}

// Vectors are read at any length and counted afterwards, so that a wrong
// length names its key and the count (serde's fixed-size arrays would say
// "invalid length 2, expected an array of length 3").
joint_tables! {
    name: Option<String>,
    omega: Option<Spanned<Vec<f64>>>,
    q: Option<Spanned<Vec<f64>>>,
    v: Option<Spanned<Vec<f64>>>,
    pitch: Option<Spanned<f64>>,
    limits: Option<Spanned<Vec<f64>>>,
    velocity_limit: Option<Spanned<f64>>,
    effort_limit: Option<Spanned<f64>>,
    mass: Option<Spanned<f64>>,
    com: Option<Spanned<Vec<f64>>>,
    inertia: Option<Spanned<Vec<Spanned<Vec<f64>>>>>,
    armature: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PoseTable {
    #[serde(default)]
    rotation: Option<Spanned<Vec<Spanned<Vec<f64>>>>>,
    #[serde(default)]
    translation: Option<Spanned<Vec<f64>>>,
}

/// The `K` numbers of a vector written under `key`, or an error at the
/// vector naming the key and both counts.
fn components<const K: usize>(
    text: &str,
    label: &str,
    key: &str,
    value: &Spanned<Vec<f64>>,
    diagnostics: &mut Vec<Diagnostic>,
) -> Option<[f64; K]> {
    let numbers = value.get_ref();
    match <[f64; K]>::try_from(numbers.as_slice()) {
        Ok(array) => Some(array),
        Err(_) => {
            diagnostics.push(Diagnostic::in_file(
                Some(Location::of(text, value.span().start)),
                format!(
                    "{label}`{key}` needs {K} components, found {}",
                    numbers.len()
                ),
            ));
            None
        }
    }
}

/// The joint types of the schema.
const JOINT_TYPES: &[&str] = &[attr::REVOLUTE, attr::PRISMATIC, attr::HELICAL];

/// Reads a chain written in the schema above as TOML.
///
/// # Errors
/// The problems found, each with its line and column: TOML syntax, unknown,
/// missing, repeated or misplaced keys, wrong shapes.
///
/// # Example
///
/// ```
/// use screwgen_codegen::__private::description::{from_toml, MotionDescription};
///
/// let chain = from_toml(
///     r#"
///     [[joints]]
///     type = "revolute"
///     omega = [0, 0, 1]
///     q = [0, 0, 0]
///
///     [g0]
///     translation = [1, 0, 0]
///     "#,
/// )
/// .unwrap();
/// assert_eq!(chain.joints.len(), 1);
/// assert_eq!(chain.translation, [1.0, 0.0, 0.0]);
///
/// let error = from_toml("[[joints]]\ntype = \"revolute\"\nomega = [0, 1]\nq = [0, 0, 0]\n")
///     .unwrap_err();
/// assert_eq!(error[0].location.unwrap().line, 3);
/// assert_eq!(error[0].message, "joint 1: `omega` needs 3 components, found 2");
/// ```
pub fn from_toml(text: &str) -> Result<Description, Vec<Diagnostic>> {
    TomlFile::parse(text).chain()
}

/// The chain of the parsed TOML `text`.
fn chain_from_table(text: &str, table: ChainTable) -> Result<Description, Vec<Diagnostic>> {
    let at = |span: Range<usize>| Some(Location::of(text, span.start));
    let mut diagnostics = Vec::new();
    let mut joints = Vec::new();
    for (index, joint) in table.joints.into_iter().enumerate() {
        let location = at(joint.span());
        if let Some(joint) = toml_joint(text, index, location, joint.into_inner(), &mut diagnostics)
        {
            joints.push(joint);
        }
    }
    let (rotation, translation, home_pose_location) = match table.g0 {
        Some(pose) => {
            let location = at(pose.span());
            let pose = pose.into_inner();
            let rotation = pose.rotation.map_or(IDENTITY, |rows| {
                rotation_rows(text, &rows, &mut diagnostics).unwrap_or(IDENTITY)
            });
            let translation = pose.translation.map_or([0.0; 3], |translation| {
                components(text, "g0: ", "translation", &translation, &mut diagnostics)
                    .unwrap_or([0.0; 3])
            });
            (rotation, translation, location)
        }
        None => (IDENTITY, [0.0; 3], None),
    };
    if !diagnostics.is_empty() {
        return Err(diagnostics);
    }
    Ok(Description {
        joints,
        rotation,
        translation,
        home_pose_location,
    })
}

/// g0's rotation by rows: three rows of three numbers.
fn rotation_rows(
    text: &str,
    rows: &Spanned<Vec<Spanned<Vec<f64>>>>,
    diagnostics: &mut Vec<Diagnostic>,
) -> Option<[[f64; 3]; 3]> {
    matrix_rows(text, "g0: ", "rotation", rows, diagnostics)
}

/// A 3 × 3 matrix written under `key` by rows, or an error at the matrix
/// (or at the row) naming the key and the count.
fn matrix_rows(
    text: &str,
    label: &str,
    key: &str,
    rows: &Spanned<Vec<Spanned<Vec<f64>>>>,
    diagnostics: &mut Vec<Diagnostic>,
) -> Option<[[f64; 3]; 3]> {
    let Ok(rows) = <&[Spanned<Vec<f64>>; 3]>::try_from(rows.get_ref().as_slice()) else {
        diagnostics.push(Diagnostic::in_file(
            Some(Location::of(text, rows.span().start)),
            format!(
                "{label}`{key}` needs 3 rows, found {}",
                rows.get_ref().len()
            ),
        ));
        return None;
    };
    let mut matrix = IDENTITY;
    let mut complete = true;
    for (index, row) in rows.iter().enumerate() {
        let label = format!("{label}row {} of ", index + 1);
        match components(text, &label, key, row, diagnostics) {
            Some(row) => matrix[index] = row,
            None => complete = false,
        }
    }
    complete.then_some(matrix)
}

/// The body of a joint from its `mass`, `com`, `inertia` (about the centre
/// of mass, by rows) and `armature` keys, each defaulting to 0, checked by
/// the URDF reader's rules ([`mass_problem`], [`inertia_problem`], a finite
/// centre of mass, a finite non-negative armature) with each problem at its
/// key. `Some(None)` when the joint has none of the keys (massless);
/// `None` when one is wrong (the problems recorded).
fn toml_body(
    text: &str,
    label: &str,
    joint: &JointTable,
    diagnostics: &mut Vec<Diagnostic>,
) -> Option<Option<BodyDescription>> {
    let at = |span: Range<usize>| Some(Location::of(text, span.start));
    if joint.mass.is_none()
        && joint.com.is_none()
        && joint.inertia.is_none()
        && joint.armature.is_none()
    {
        return Some(None);
    }
    let mut ok = true;
    let problem = |diagnostics: &mut Vec<Diagnostic>,
                   span: Range<usize>,
                   message: Option<String>,
                   ok: &mut bool| {
        if let Some(message) = message {
            diagnostics.push(Diagnostic::in_file(at(span), message));
            *ok = false;
        }
    };
    let mass = joint.mass.as_ref().map_or(0.0, |m| *m.get_ref());
    if let Some(written) = &joint.mass {
        let message = mass_problem(label, mass);
        problem(diagnostics, written.span(), message, &mut ok);
    }
    let armature = joint.armature.as_ref().map_or(0.0, |a| *a.get_ref());
    if let Some(written) = &joint.armature {
        let message = armature_problem(label, armature);
        problem(diagnostics, written.span(), message, &mut ok);
    }
    let prefix = format!("{label}: ");
    let mut center_of_mass = [0.0; 3];
    if let Some(written) = &joint.com {
        match components::<3>(text, &prefix, attr::COM, written, diagnostics) {
            Some(com) => {
                let message = finite_problem(label, attr::COM, &com);
                problem(diagnostics, written.span(), message, &mut ok);
                center_of_mass = com;
            }
            None => ok = false,
        }
    }
    let mut inertia = [[0.0; 3]; 3];
    if let Some(written) = &joint.inertia {
        match matrix_rows(text, &prefix, attr::INERTIA, written, diagnostics) {
            // Its rules need a valid mass.
            Some(matrix) if ok || joint.mass.is_none() => {
                let message = inertia_problem(label, mass, &matrix);
                problem(diagnostics, written.span(), message, &mut ok);
                inertia = matrix;
            }
            Some(_) => {}
            None => ok = false,
        }
    }
    let location = (joint.inertia.as_ref().map(Spanned::span))
        .or(joint.mass.as_ref().map(Spanned::span))
        .and_then(at);
    ok.then(|| {
        Some(BodyDescription {
            mass,
            center_of_mass,
            inertia,
            armature,
            parts: vec![InertialDescription {
                label: label.to_string(),
                mass,
                center_of_mass,
                inertia,
                location,
            }],
        })
    })
}

/// Whether the `kind` joint `joint` has the motion keys of its kind (its
/// `required` ones, and none of another kind's); each problem into
/// `diagnostics`, a missing key at the joint's `location`.
fn check_joint_keys(
    text: &str,
    label: &str,
    kind: &str,
    joint: &JointTable,
    location: Option<Location>,
    diagnostics: &mut Vec<Diagnostic>,
) -> bool {
    let at = |span: Range<usize>| Some(Location::of(text, span.start));
    let (required, optional) = attr::joint_keys(kind);
    let mut expected = vec!["type"];
    expected.extend(required.iter().chain(optional));
    // A key of another joint type is unknown to this one.
    let present = [
        (attr::OMEGA, joint.omega.as_ref().map(Spanned::span)),
        (attr::Q, joint.q.as_ref().map(Spanned::span)),
        (attr::V, joint.v.as_ref().map(Spanned::span)),
        (attr::PITCH, joint.pitch.as_ref().map(Spanned::span)),
    ];
    let mut complete = true;
    for (key, span) in &present {
        match span {
            Some(span) if !required.contains(key) => {
                diagnostics.push(Diagnostic::in_file(
                    at(span.clone()),
                    format!(
                        "{label}: a {kind} joint has no key `{key}`; expected {}",
                        attr::list(&expected, " or ")
                    ),
                ));
                complete = false;
            }
            None if required.contains(key) => {
                diagnostics.push(Diagnostic::in_file(
                    location,
                    format!("{label}: a {kind} joint needs `{key}`"),
                ));
                complete = false;
            }
            _ => {}
        }
    }
    complete
}

fn toml_joint(
    text: &str,
    index: usize,
    location: Option<Location>,
    joint: JointTable,
    diagnostics: &mut Vec<Diagnostic>,
) -> Option<JointDescription> {
    let at = |span: Range<usize>| Some(Location::of(text, span.start));
    let label = match &joint.name {
        Some(name) => format!("joint {} (`{name}`)", index + 1),
        None => format!("joint {}", index + 1),
    };
    let kind = joint.kind.get_ref().as_str();
    if !JOINT_TYPES.contains(&kind) {
        let message = match attr::suggest(kind, JOINT_TYPES) {
            Some(meant) => format!("{label}: unknown joint type `{kind}`; did you mean `{meant}`?"),
            None => format!(
                "{label}: unknown joint type `{kind}`; expected {}",
                attr::list(JOINT_TYPES, " or ")
            ),
        };
        diagnostics.push(Diagnostic::in_file(at(joint.kind.span()), message));
        return None;
    }
    let complete = check_joint_keys(text, &label, kind, &joint, location, diagnostics);
    let body = toml_body(text, &label, &joint, diagnostics);
    let label = format!("{label}: ");
    let mut vector = |key: &str, value: &Option<Spanned<Vec<f64>>>| {
        value.as_ref().map_or(Some([0.0; 3]), |value| {
            components::<3>(text, &label, key, value, diagnostics)
        })
    };
    let (omega, q, v) = (
        vector(attr::OMEGA, &joint.omega),
        vector(attr::Q, &joint.q),
        vector(attr::V, &joint.v),
    );
    let limits = match &joint.limits {
        Some(limits) => components::<2>(text, &label, "limits", limits, diagnostics).map(Some),
        None => Some(None),
    };
    let (Some(omega), Some(q), Some(v), Some(limits), Some(body), true) =
        (omega, q, v, limits, body, complete)
    else {
        return None;
    };
    let axis_location = joint
        .omega
        .as_ref()
        .or(joint.v.as_ref())
        .and_then(|v| at(v.span()));
    let motion = match kind {
        attr::REVOLUTE => MotionDescription::Revolute { omega, q },
        attr::PRISMATIC => MotionDescription::Prismatic { v },
        _ => MotionDescription::Helical {
            omega,
            q,
            pitch: joint.pitch.map_or(0.0, Spanned::into_inner),
        },
    };
    Some(JointDescription {
        name: joint.name,
        motion,
        limits_location: joint.limits.as_ref().and_then(|l| at(l.span())),
        limits,
        velocity_limit_location: joint.velocity_limit.as_ref().and_then(|l| at(l.span())),
        velocity_limit: joint.velocity_limit.map(Spanned::into_inner),
        effort_limit_location: joint.effort_limit.as_ref().and_then(|l| at(l.span())),
        effort_limit: joint.effort_limit.map(Spanned::into_inner),
        location,
        axis_location,
        body,
    })
}

// ------------------------------------------------------------- TOML trees

/// A TOML description parsed once (the document with its spans), then read
/// as a chain or, when it has `frames`, as a tree.
///
/// ```
/// use screwgen_codegen::__private::description::TomlFile;
///
/// let file = TomlFile::parse("[[joints]]\ntype = \"prismatic\"\nv = [1, 0, 0]\n");
/// assert!(!file.is_tree());
/// assert_eq!(file.chain().unwrap().joints.len(), 1);
/// ```
pub struct TomlFile<'a> {
    text: &'a str,
    document: Result<Spanned<toml::de::DeTable<'a>>, toml::de::Error>,
}

impl<'a> TomlFile<'a> {
    /// Parses `text` as TOML (its errors are reported when it is read).
    pub fn parse(text: &'a str) -> Self {
        Self {
            text,
            document: toml::de::DeTable::parse(text),
        }
    }

    /// The value of the top-level key `key`.
    fn get(&self, key: &str) -> Option<&toml::de::DeValue<'a>> {
        let table = self.document.as_ref().ok()?.get_ref();
        table
            .iter()
            .find(|(k, _)| k.get_ref() == key)
            .map(|(_, value)| value.get_ref())
    }

    /// Whether the file describes a tree (it has `frames`) rather than a
    /// chain. Text that is not TOML is read as a chain, whose reader
    /// reports it.
    pub fn is_tree(&self) -> bool {
        self.get("frames").is_some()
    }

    /// The frames' names of a tree, as far as the text says them (for the
    /// stub items of a tree that failed): `frame_i` where a frame has no
    /// name.
    pub fn frame_names(&self) -> Option<Vec<String>> {
        let toml::de::DeValue::Array(frames) = self.get("frames")? else {
            return None;
        };
        let name = |frame: &toml::de::DeValue| {
            let toml::de::DeValue::Table(frame) = frame else {
                return None;
            };
            frame
                .iter()
                .find(|(k, _)| k.get_ref() == "name")
                .and_then(|(_, value)| match value.get_ref() {
                    toml::de::DeValue::String(name) => Some(name.to_string()),
                    _ => None,
                })
        };
        Some(
            frames
                .iter()
                .enumerate()
                .map(|(i, frame)| {
                    name(frame.get_ref()).unwrap_or_else(|| format!("frame_{}", i + 1))
                })
                .collect(),
        )
    }

    /// The chain the file describes ([`from_toml`]).
    ///
    /// # Errors
    /// As [`from_toml`].
    pub fn chain(self) -> Result<Description, Vec<Diagnostic>> {
        let text = self.text;
        chain_from_table(text, self.table()?)
    }

    /// The tree the file describes ([`tree_from_toml`]).
    ///
    /// # Errors
    /// As [`tree_from_toml`].
    pub fn tree(self) -> Result<TreeDescription, Vec<Diagnostic>> {
        let text = self.text;
        tree_from_table(text, self.table()?)
    }

    /// The document read into the schema's tables, or the TOML error.
    fn table<T: serde::de::DeserializeOwned>(self) -> Result<T, Vec<Diagnostic>> {
        let text = self.text;
        let diagnostic = |error: toml::de::Error| {
            vec![Diagnostic::in_file(
                error.span().map(|span| Location::of(text, span.start)),
                error.message().trim_end_matches('\n').to_string(),
            )]
        };
        let document = self.document.map_err(diagnostic)?;
        T::deserialize(toml::de::Deserializer::from(document)).map_err(diagnostic)
    }
}

/// The top level of the tree schema.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TreeTable {
    joints: Vec<Spanned<TreeJointTable>>,
    frames: Vec<Spanned<FrameTable>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MimicTable {
    joint: usize,
    #[serde(default)]
    multiplier: Option<f64>,
    #[serde(default)]
    offset: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FrameTable {
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    parent: Option<Spanned<usize>>,
    #[serde(default)]
    g0: Option<PoseTable>,
}

/// Reads a tree written in the run-time tree schema (`screwgen::PoeTree`'s
/// serde form) as TOML: the chain schema's joints with `parent` (the index,
/// from 0, of an earlier joint; absent: the base) and `mimic = { joint,
/// multiplier, offset }`, and `[[frames]]` with `name`, `parent` and `g0`.
///
/// # Errors
/// The problems found, each with its line and column: those of a chain,
/// a parent that is not an earlier joint, a mimic whose master is not a
/// joint or loops back, a frame's parent that is not a joint.
///
/// # Example
///
/// ```
/// use screwgen_codegen::__private::description::tree_from_toml;
///
/// let tree = tree_from_toml(
///     r#"
///     [[joints]]
///     type = "revolute"
///     omega = [0, 0, 1]
///     q = [0, 0, 0]
///
///     [[joints]]
///     type = "prismatic"
///     parent = 0
///     v = [1, 0, 0]
///     mimic = { joint = 0, multiplier = 0.1 }
///
///     [[frames]]
///     name = "tip"
///     parent = 1
///     "#,
/// )
/// .unwrap();
/// assert_eq!(tree.joints[1].mimic.as_ref().unwrap().multiplier, 0.1);
/// assert_eq!(tree.frames[0].parent, Some(1));
/// ```
pub fn tree_from_toml(text: &str) -> Result<TreeDescription, Vec<Diagnostic>> {
    TomlFile::parse(text).tree()
}

/// The tree of the parsed TOML `text`.
fn tree_from_table(text: &str, table: TreeTable) -> Result<TreeDescription, Vec<Diagnostic>> {
    let at = |span: Range<usize>| Some(Location::of(text, span.start));
    let mut diagnostics = Vec::new();
    let count = table.joints.len();
    let joints_text = match count {
        1 => "1 joint".to_string(),
        n => format!("{n} joints"),
    };
    let mut joints = Vec::new();
    let mut couplings = Vec::new();
    for (index, spanned) in table.joints.into_iter().enumerate() {
        let location = at(spanned.span());
        let (joint, parent, mimic) = spanned.into_inner().split();
        let label = match &joint.name {
            Some(name) => format!("joint {} (`{name}`)", index + 1),
            None => format!("joint {}", index + 1),
        };
        let parent = match parent {
            Some(parent) if *parent.get_ref() >= index => {
                diagnostics.push(Diagnostic::in_file(
                    at(parent.span()),
                    format!(
                        "{label}: parent {} is not an earlier joint; list joints parents first \
                         (indices from 0)",
                        parent.get_ref()
                    ),
                ));
                None
            }
            Some(parent) => Some(parent.into_inner()),
            None => None,
        };
        couplings.push(mimic.map(|mimic| {
            let location = at(mimic.span());
            let mimic = mimic.into_inner();
            (
                mimic.joint,
                mimic.multiplier.unwrap_or(1.0),
                mimic.offset.unwrap_or(0.0),
                location,
            )
        }));
        if let Some(joint) = toml_joint(text, index, location, joint, &mut diagnostics) {
            joints.push(TreeJointDescription {
                joint,
                parent,
                mimic: None,
            });
        }
    }
    let mimics = resolve_mimics(&couplings, &joints_text, &mut diagnostics);
    let frames = toml_frames(text, table.frames, &joints_text, count, &mut diagnostics);
    if frames.is_empty() {
        diagnostics.push(Diagnostic::in_file(
            None,
            "the tree has no frames; list them under `[[frames]]`".to_string(),
        ));
    }
    if !diagnostics.is_empty() {
        return Err(diagnostics);
    }
    for (joint, mimic) in joints.iter_mut().zip(mimics) {
        joint.mimic = mimic;
    }
    Ok(TreeDescription { joints, frames })
}

/// The frames of a TOML tree of `count` joints (`joints_text` says how
/// many, for messages): each with its name (`frame_k` where it has none),
/// its parent joint and its pose; the problems into `diagnostics`.
fn toml_frames(
    text: &str,
    table: Vec<Spanned<FrameTable>>,
    joints_text: &str,
    count: usize,
    diagnostics: &mut Vec<Diagnostic>,
) -> Vec<FrameDescription> {
    let at = |span: Range<usize>| Some(Location::of(text, span.start));
    let mut frames = Vec::new();
    for (index, spanned) in table.into_iter().enumerate() {
        let location = at(spanned.span());
        let frame = spanned.into_inner();
        let name = frame.name.unwrap_or_else(|| format!("frame_{}", index + 1));
        let parent = match frame.parent {
            Some(parent) if *parent.get_ref() >= count => {
                diagnostics.push(Diagnostic::in_file(
                    at(parent.span()),
                    format!(
                        "frame `{name}`: parent {} is not a joint (indices from 0, {joints_text})",
                        parent.get_ref()
                    ),
                ));
                None
            }
            parent => parent.map(Spanned::into_inner),
        };
        let pose = frame.g0.unwrap_or(PoseTable {
            rotation: None,
            translation: None,
        });
        let label = format!("frame `{name}`: ");
        let rotation = pose.rotation.map_or(IDENTITY, |rows| {
            rotation_rows(text, &rows, diagnostics).unwrap_or(IDENTITY)
        });
        let translation = pose.translation.map_or([0.0; 3], |translation| {
            components(text, &label, "translation", &translation, diagnostics).unwrap_or([0.0; 3])
        });
        frames.push(FrameDescription {
            name,
            parent,
            rotation,
            translation,
            location,
        });
    }
    frames
}

/// A joint's coupling as written: θ = a θ_master + b, and where.
type Written = Option<(usize, f64, f64, Option<Location>)>;

/// How far the resolution of a joint's mimic has got.
#[derive(Clone, Copy)]
enum Resolution {
    Unknown,
    /// On the walk being resolved: met again, it closes a loop.
    OnWalk,
    Failed,
    /// θ_joint = multiplier · θ_root + offset (a joint that mimics nothing
    /// is its own root: 1, 0).
    Resolved {
        root: usize,
        multiplier: f64,
        offset: f64,
    },
}

/// The `couplings` of a tree's joints as written, each resolved to its root
/// master with the couplings composed (θ = a θ_m and θ_m = m θ_r + o give
/// θ = a m θ_r + (a o + b), as the URDF reader composes them). Each joint is
/// resolved once, from its master's resolution: linear in the joints, for
/// a chain of thousands of mimics too. A master that is not a joint is
/// reported once, at the joint that names it; a loop once, at its first
/// joint; the joints whose masters lead to either get no mimic and no
/// message of their own.
fn resolve_mimics(
    couplings: &[Written],
    joints_text: &str,
    diagnostics: &mut Vec<Diagnostic>,
) -> Vec<Option<MimicDescription>> {
    let count = couplings.len();
    let mut resolution = vec![Resolution::Unknown; count];
    // The joints walked, each with its coupling θ = a θ_next + b.
    let mut walk: Vec<(usize, f64, f64, usize)> = Vec::new();
    for index in 0..count {
        walk.clear();
        let mut at = index;
        let failed = loop {
            match resolution[at] {
                Resolution::Unknown => {}
                Resolution::OnWalk => {
                    report_loop(couplings, &walk, at, diagnostics);
                    break true;
                }
                Resolution::Failed => break true,
                Resolution::Resolved { .. } => break false,
            }
            let Some((master, a, b, location)) = couplings[at] else {
                resolution[at] = Resolution::Resolved {
                    root: at,
                    multiplier: 1.0,
                    offset: 0.0,
                };
                break false;
            };
            if master >= count {
                diagnostics.push(Diagnostic::in_file(
                    location,
                    format!(
                        "joint {}: mimic joint {master} is not a joint (indices from 0, {joints_text})",
                        at + 1
                    ),
                ));
                resolution[at] = Resolution::Failed;
                break true;
            }
            resolution[at] = Resolution::OnWalk;
            walk.push((at, a, b, master));
            at = master;
        };
        // Composed from the root master down.
        for &(joint, a, b, next) in walk.iter().rev() {
            resolution[joint] = match (failed, resolution[next]) {
                (
                    false,
                    Resolution::Resolved {
                        root,
                        multiplier,
                        offset,
                    },
                ) => Resolution::Resolved {
                    root,
                    multiplier: a * multiplier,
                    offset: a * offset + b,
                },
                _ => Resolution::Failed,
            };
        }
    }
    resolved(couplings, &resolution)
}

/// The loop the walk `walk` closed at joint `at` (the joints walked from
/// `at` on), reported once: at its first joint.
fn report_loop(
    couplings: &[Written],
    walk: &[(usize, f64, f64, usize)],
    at: usize,
    diagnostics: &mut Vec<Diagnostic>,
) {
    let start = walk.iter().position(|&(joint, ..)| joint == at);
    let looped = &walk[start.unwrap_or(0)..];
    if let Some(first) = looped.iter().map(|&(joint, ..)| joint).min() {
        diagnostics.push(Diagnostic::in_file(
            couplings[first].and_then(|(.., location)| location),
            format!(
                "joint {}: its mimic masters loop back to it; a mimic follows a joint that is not one",
                first + 1
            ),
        ));
    }
}

/// The mimic of each joint that has a coupling and was resolved.
fn resolved(couplings: &[Written], resolution: &[Resolution]) -> Vec<Option<MimicDescription>> {
    couplings
        .iter()
        .zip(resolution)
        .map(|(coupling, resolution)| match (coupling, *resolution) {
            (
                Some((.., location)),
                Resolution::Resolved {
                    root,
                    multiplier,
                    offset,
                },
            ) => Some(MimicDescription {
                master: root,
                multiplier,
                offset,
                location: *location,
            }),
            _ => None,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const BODIES: &str = r#"
[[joints]]
type = "revolute"
name = "shoulder"
omega = [0, 0, 1]
q = [0, 0, 0]
mass = 3.5
com = [0.1, 0, 0.2]
inertia = [[0.02, 0.001, 0], [0.001, 0.03, 0], [0, 0, 0.02]]
armature = 0.05

[[joints]]
type = "prismatic"
v = [1, 0, 0]
armature = 0.2

[[joints]]
type = "revolute"
omega = [0, 1, 0]
q = [0.5, 0, 0]
"#;

    #[test]
    fn a_joint_carries_the_body_it_moves() {
        let chain = from_toml(BODIES).unwrap();
        let body = chain.joints[0].body.as_ref().unwrap();
        assert_eq!(body.mass, 3.5);
        assert_eq!(body.center_of_mass, [0.1, 0.0, 0.2]);
        assert_eq!(body.inertia[0], [0.02, 0.001, 0.0]);
        assert_eq!(body.inertia[2], [0.0, 0.0, 0.02]);
        assert_eq!(body.armature, 0.05);
        assert_eq!(body.parts[0].location.unwrap().line, 9);
        // Only an armature: a massless body with a rotor.
        let rotor = chain.joints[1].body.as_ref().unwrap();
        assert_eq!((rotor.mass, rotor.armature), (0.0, 0.2));
        assert_eq!(rotor.inertia, [[0.0; 3]; 3]);
        assert_eq!(chain.joints[2].body, None);
        // A tree's joints read the same keys.
        let tree = tree_from_toml(&format!(
            "{BODIES}\n[[frames]]\nname = \"tool\"\nparent = 2\n"
        ))
        .unwrap();
        assert_eq!(tree.joints[0].joint.body, chain.joints[0].body);
    }

    #[test]
    fn a_bad_body_value_is_reported_at_its_key() {
        let bad = |from: &str, to: &str| {
            assert!(BODIES.contains(from));
            from_toml(&BODIES.replace(from, to))
                .unwrap_err()
                .iter()
                .map(|d| d.render("arm.toml"))
                .collect::<Vec<_>>()
        };
        assert_eq!(
            bad("mass = 3.5", "mass = -1"),
            ["arm.toml:7:8: joint 1 (`shoulder`): mass must be ≥ 0 kg, found -1"]
        );
        assert_eq!(
            bad("mass = 3.5", "mass = nan"),
            ["arm.toml:7:8: joint 1 (`shoulder`): mass must be finite, found NaN"]
        );
        let asymmetric = bad("[0.001, 0.03, 0]", "[0.002, 0.03, 0]");
        assert_eq!(asymmetric.len(), 1);
        assert!(
            asymmetric[0].starts_with("arm.toml:9:11: joint 1 (`shoulder`): inertia"),
            "{asymmetric:?}"
        );
        assert!(asymmetric[0].contains("symmetric"), "{asymmetric:?}");
        let triangle = bad("[0, 0, 0.02]]", "[0, 0, 0.07]]");
        assert!(triangle[0].contains("triangle"), "{triangle:?}");
        assert_eq!(
            bad("armature = 0.2", "armature = -0.2"),
            ["arm.toml:15:12: joint 2: armature must be finite and ≥ 0, found -0.2"]
        );
        assert_eq!(
            bad("com = [0.1, 0, 0.2]", "com = [0.1, 0]"),
            ["arm.toml:8:7: joint 1 (`shoulder`): `com` needs 3 components, found 2"]
        );
        assert_eq!(
            bad("[0, 0, 0.02]]", "[0, 0.02]]"),
            ["arm.toml:9:48: joint 1 (`shoulder`): row 3 of `inertia` needs 3 components, found 2"]
        );
        // An inertia on a massless body: one mistake, one message.
        let massless = bad("mass = 3.5\n", "");
        assert_eq!(massless.len(), 1);
        assert!(
            massless[0].contains("massless") || massless[0].contains("mass 0"),
            "{massless:?}"
        );
        // Two mistakes, two messages.
        let two = from_toml(
            &BODIES
                .replace("mass = 3.5", "mass = -3.5")
                .replace("armature = 0.2", "armature = -1"),
        )
        .unwrap_err();
        assert_eq!(two.len(), 2);
    }

    #[test]
    fn locations_count_lines_and_characters_from_one() {
        let text = "ab\nçd\n";
        assert_eq!(Location::of(text, 0), Location { line: 1, column: 1 });
        assert_eq!(Location::of(text, 3), Location { line: 2, column: 1 });
        // 'ç' is two bytes, one character.
        assert_eq!(Location::of(text, 5), Location { line: 2, column: 2 });
    }

    #[test]
    fn reads_every_joint_type() {
        let chain = from_toml(
            r#"
            [[joints]]
            type = "revolute"
            name = "a"
            omega = [0, 0, 1]
            q = [1, 2, 3]
            limits = [-1, 1.5]

            [[joints]]
            type = "prismatic"
            v = [0, 1, 0]

            [[joints]]
            type = "helical"
            omega = [1, 0, 0]
            q = [0, 0, 0]
            pitch = 0.25

            [g0]
            rotation = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
            "#,
        )
        .unwrap();
        assert_eq!(chain.joints.len(), 3);
        assert_eq!(chain.joints[0].name.as_deref(), Some("a"));
        assert_eq!(chain.joints[0].limits, Some([-1.0, 1.5]));
        assert_eq!(chain.joints[0].location.unwrap().line, 2);
        assert_eq!(
            chain.joints[1].motion,
            MotionDescription::Prismatic { v: [0.0, 1.0, 0.0] }
        );
        assert_eq!(
            chain.joints[2].motion,
            MotionDescription::Helical {
                omega: [1.0, 0.0, 0.0],
                q: [0.0; 3],
                pitch: 0.25
            }
        );
        assert_eq!(chain.rotation[1], [0.0, 0.0, -1.0]);
        assert_eq!(chain.translation, [0.0; 3]);
    }

    fn errors(text: &str) -> Vec<String> {
        from_toml(text)
            .unwrap_err()
            .iter()
            .map(|d| d.render("arm.toml"))
            .collect()
    }

    #[test]
    fn names_the_line_and_what_is_wrong() {
        assert_eq!(
            errors("[[joints]]\ntype = \"revolute\"\nomega = [0, 0, 1]\nq = [0, 0, 0]\nlimit = [0, 1]\n"),
            ["arm.toml:5:1: unknown field `limit`, expected one of `type`, `name`, `omega`, `q`, `v`, `pitch`, `limits`, `velocity_limit`, `effort_limit`, `mass`, `com`, `inertia`, `armature`"]
        );
        assert_eq!(
            errors("[[joints]]\ntype = \"revolute\"\nomega = [0, 1]\nq = [0, 0, 0]\n"),
            ["arm.toml:3:9: joint 1: `omega` needs 3 components, found 2"]
        );
        // Every wrong length of one file, each at its vector.
        assert_eq!(
            errors(
                "[[joints]]\ntype = \"revolute\"\nomega = [0, 0, 1, 0]\nq = [0]\nlimits = [1]\n\n\
                 [g0]\nrotation = [[1, 0, 0], [0, 1], [0, 0, 1]]\ntranslation = []\n"
            ),
            [
                "arm.toml:3:9: joint 1: `omega` needs 3 components, found 4",
                "arm.toml:4:5: joint 1: `q` needs 3 components, found 1",
                "arm.toml:5:10: joint 1: `limits` needs 2 components, found 1",
                "arm.toml:8:24: g0: row 2 of `rotation` needs 3 components, found 2",
                "arm.toml:9:15: g0: `translation` needs 3 components, found 0",
            ]
        );
        assert_eq!(
            errors(
                "[[joints]]\ntype = \"prismatic\"\nv = [0, 0, 1]\n[g0]\nrotation = [[1, 0, 0]]\n"
            ),
            ["arm.toml:5:12: g0: `rotation` needs 3 rows, found 1"]
        );
        assert_eq!(
            errors("[[joints]]\ntype = \"revolute\"\nomega = [0, 0, 1]\n"),
            ["arm.toml:1:1: joint 1: a revolute joint needs `q`"]
        );
        assert_eq!(
            errors("[[joints]]\ntype = \"prismatic\"\nv = [0, 0, 1]\nq = [0, 0, 0]\n"),
            ["arm.toml:4:5: joint 1: a prismatic joint has no key `q`; expected `type`, `v`, `name`, `limits`, `velocity_limit` or `effort_limit`"]
        );
        assert_eq!(
            errors("[[joints]]\ntype = \"revolut\"\n"),
            ["arm.toml:2:8: joint 1: unknown joint type `revolut`; did you mean `revolute`?"]
        );
        assert_eq!(
            errors("[[joints]\n"),
            ["arm.toml:1:10: unclosed array table, expected `]`"]
        );
    }

    fn tree_errors(text: &str) -> Vec<String> {
        tree_from_toml(text)
            .unwrap_err()
            .iter()
            .map(|d| d.render("tree.toml"))
            .collect()
    }

    #[test]
    fn reads_trees_and_names_their_mistakes() {
        let joint = |extra: &str| {
            format!("[[joints]]\ntype = \"revolute\"\nomega = [0, 0, 1]\nq = [0, 0, 0]\n{extra}\n")
        };
        let frame = "[[frames]]\nparent = 1\n";
        let text = format!(
            "{}{}{}{frame}",
            joint(""),
            joint("parent = 0\nmimic = { joint = 2, multiplier = 2 }"),
            joint("parent = 0\nmimic = { joint = 0, multiplier = -1, offset = 0.5 }")
        );
        let tree = tree_from_toml(&text).unwrap();
        // θ_1 = 2 θ_2 = 2 (−θ_0 + 0.5): resolved to the root master 0.
        let mimic = tree.joints[1].mimic.as_ref().unwrap();
        assert_eq!(
            (mimic.master, mimic.multiplier, mimic.offset),
            (0, -2.0, 1.0)
        );
        assert_eq!(tree.frames[0].name, "frame_1");
        let looped = format!(
            "{}{}{frame}",
            joint("mimic = { joint = 1 }"),
            joint("parent = 0\nmimic = { joint = 0 }")
        );
        assert_eq!(
            tree_errors(&looped),
            ["tree.toml:5:9: joint 1: its mimic masters loop back to it; a mimic follows a joint that is not one"]
        );
        let later = format!("{}{frame}", joint("parent = 3"));
        assert_eq!(
            tree_errors(&later),
            [
                "tree.toml:5:10: joint 1: parent 3 is not an earlier joint; list joints parents first (indices from 0)",
                "tree.toml:7:10: frame `frame_1`: parent 1 is not a joint (indices from 0, 1 joint)"
            ]
        );
    }
}
