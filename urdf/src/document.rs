//! The URDF document: parsing, links and joints read and checked as a
//! tree, origins, axes and limits, with the position of every problem.

use std::collections::{HashMap, HashSet};
use std::ops::Range;

use roxmltree::{Document, Node};

use crate::error::{Diagnostic, Position, UrdfError};
use crate::model::{JointKind, UrdfJoint, IDENTITY};
use crate::rules::list;

type Rotation = [[f64; 3]; 3];

/// A rigid transform (R, p).
#[derive(Clone, Copy)]
pub(crate) struct Transform {
    pub(crate) rotation: Rotation,
    pub(crate) translation: [f64; 3],
}

impl Transform {
    pub(crate) const IDENTITY: Transform = Transform {
        rotation: IDENTITY,
        translation: [0.0; 3],
    };

    pub(crate) fn rotate(&self, v: [f64; 3]) -> [f64; 3] {
        let r = &self.rotation;
        [0, 1, 2].map(|i| r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2])
    }

    /// This transform followed by `next` (expressed in this one's frame).
    pub(crate) fn then(&self, next: &Transform) -> Transform {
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
    pub(crate) fn from_xyz_rpy(xyz: [f64; 3], [roll, pitch, yaw]: [f64; 3]) -> Transform {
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

    pub(crate) fn pose(&self) -> crate::model::Pose {
        crate::model::Pose {
            rotation: self.rotation,
            translation: self.translation,
        }
    }
}

/// A URDF joint as written, before we know whether it is on the chain.
pub(crate) struct JointNode<'a, 'input> {
    pub(crate) node: Node<'a, 'input>,
    pub(crate) name: &'a str,
    pub(crate) kind: &'a str,
    pub(crate) parent: &'a str,
    pub(crate) child: &'a str,
}

/// The URDF joint types a product of exponentials can hold.
pub(crate) const SUPPORTED: &[&str] = &["revolute", "continuous", "prismatic", "fixed"];

/// The message for a joint whose type is not in [`SUPPORTED`]; `what` is
/// how the message names the kinematics (`serial product-of-exponentials
/// chain`).
pub(crate) fn unsupported(joint: &JointNode, what: &str) -> String {
    match joint.kind {
        "floating" | "planar" => format!(
            "joint `{}` is {}: it has more than one degree of freedom; a {what} has revolute, \
             continuous, prismatic and fixed joints",
            joint.name, joint.kind
        ),
        other => format!(
            "joint `{}` has the unknown type `{other}`; expected `revolute`, `continuous`, \
             `prismatic`, `fixed`, `floating` or `planar`",
            joint.name
        ),
    }
}

/// Line and column of byte offsets in constant time per lookup: the line
/// and column at every [`Positions::STRIDE`]th byte, counted once, so
/// that finding a position scans at most one stride (roxmltree's
/// `text_pos_at` scans from the start: quadratic over a large file).
pub(crate) struct Positions<'input> {
    text: &'input str,
    /// (byte offset, line, column) at each stride, offsets ascending.
    marks: Vec<(usize, usize, usize)>,
}

impl<'input> Positions<'input> {
    const STRIDE: usize = 1024;

    pub(crate) fn new(text: &'input str) -> Self {
        let mut marks = vec![(0, 1, 1)];
        let (mut line, mut column) = (1, 1);
        let mut next = Self::STRIDE;
        for (offset, c) in text.char_indices() {
            if offset >= next {
                marks.push((offset, line, column));
                next = offset + Self::STRIDE;
            }
            if c == '\n' {
                (line, column) = (line + 1, 1);
            } else {
                column += 1;
            }
        }
        Positions { text, marks }
    }

    /// The line and column (from 1; the column in characters) of byte
    /// `offset`.
    pub(crate) fn line_column(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let mark = self.marks.partition_point(|&(at, _, _)| at <= offset) - 1;
        let (start, mut line, mut column) = self.marks[mark];
        for (at, c) in self.text[start..].char_indices() {
            if start + at >= offset {
                break;
            }
            if c == '\n' {
                (line, column) = (line + 1, 1);
            } else {
                column += 1;
            }
        }
        (line, column)
    }
}

/// The document being read and the problems found so far.
pub(crate) struct Reader<'a, 'input> {
    pub(crate) document: &'a Document<'input>,
    pub(crate) diagnostics: Vec<Diagnostic>,
    positions: Positions<'input>,
    /// How much edit-distance work suggestions may still do (see
    /// [`Reader::suggest`]).
    suggestion_budget: usize,
    /// The links as [`Robot::no_link`] lists them, once built.
    pub(crate) links_listed: Option<String>,
}

impl<'a, 'input> Reader<'a, 'input> {
    /// The work the suggestions of one reading may do, in edit-distance
    /// cells (a few tens of milliseconds): a file of 20,000 links with
    /// 2,000 mistyped names gets its first suggestions, not minutes of them.
    const SUGGESTION_BUDGET: usize = 10_000_000;

    pub(crate) fn new(document: &'a Document<'input>) -> Self {
        Reader {
            document,
            diagnostics: Vec::new(),
            positions: Positions::new(document.input_text()),
            suggestion_budget: Self::SUGGESTION_BUDGET,
            links_listed: None,
        }
    }

    /// The position of the bytes `range` of the document.
    pub(crate) fn at(&self, range: Range<usize>) -> Position {
        let (line, column) = self.positions.line_column(range.start);
        Position {
            line,
            column,
            range,
        }
    }

    /// The candidate closest to `found` ([`crate::rules::suggest`]), while
    /// the reading's budget of edit-distance work lasts.
    pub(crate) fn suggest<'c>(&mut self, found: &str, candidates: &[&'c str]) -> Option<&'c str> {
        crate::rules::suggest_within(found, candidates, &mut self.suggestion_budget)
    }

    pub(crate) fn error(&mut self, range: Range<usize>, message: String) {
        let position = self.at(range);
        self.diagnostics
            .push(Diagnostic::in_file(Some(position), message));
    }

    /// The problems found, as the error of a reading that stops here.
    pub(crate) fn failure(self) -> UrdfError {
        UrdfError::new(self.diagnostics)
    }

    /// An attribute that must be there.
    pub(crate) fn required(
        &mut self,
        node: Node<'a, 'input>,
        key: &str,
        what: &str,
    ) -> Option<&'a str> {
        let value = node.attribute(key);
        if value.is_none() {
            self.error(node.range(), format!("{what} needs the attribute `{key}`"));
        }
        value
    }

    /// The link named by a joint's `<parent>` or `<child>`.
    fn link_of(&mut self, joint: Node<'a, 'input>, tag: &str, what: &str) -> Option<&'a str> {
        let Some(element) = child(joint, tag) else {
            self.error(joint.range(), format!("{what} needs a `<{tag}>`"));
            return None;
        };
        self.required(element, "link", &format!("{what}: `<{tag}>`"))
    }

    /// `N` numbers separated by whitespace, in attribute `key` of `node`.
    pub(crate) fn numbers<const N: usize>(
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
                    attribute.range_value(),
                    format!("{what}: `{key}` must be {count}, found \"{text}\""),
                );
                None
            }
        }
    }

    /// The number in attribute `key` of `node`, `default` when absent;
    /// `None` (and the problem recorded) when it is not a number.
    pub(crate) fn number_or(
        &mut self,
        node: Node<'a, 'input>,
        key: &str,
        default: f64,
        what: &str,
    ) -> Option<f64> {
        if node.has_attribute(key) {
            self.numbers::<1>(node, key, what).map(|[x]| x)
        } else {
            Some(default)
        }
    }

    /// A joint's `<origin>` as a transform (identity when absent).
    pub(crate) fn origin(&mut self, joint: Node<'a, 'input>, what: &str) -> Option<Transform> {
        let Some(origin) = child(joint, "origin") else {
            return Some(Transform::IDENTITY);
        };
        let what = format!("{what}: origin");
        let xyz = self.number_triple_or_zero(origin, "xyz", &what);
        let rpy = self.number_triple_or_zero(origin, "rpy", &what);
        Some(Transform::from_xyz_rpy(xyz?, rpy?))
    }

    fn number_triple_or_zero(
        &mut self,
        node: Node<'a, 'input>,
        key: &str,
        what: &str,
    ) -> Option<[f64; 3]> {
        if node.has_attribute(key) {
            self.numbers(node, key, what)
        } else {
            Some([0.0; 3])
        }
    }

    /// `<limit velocity>` or `<limit effort>`: a positive number, or 0 or
    /// absent for none (URDF exporters write 0 when they do not know).
    /// `Err` when it is anything else.
    fn rate(&mut self, limit: Node<'a, 'input>, key: &str, what: &str) -> Result<Option<f64>, ()> {
        let Some(attribute) = limit.attribute_node(key) else {
            return Ok(None);
        };
        let [value] = self.numbers::<1>(limit, key, what).ok_or(())?;
        if value < 0.0 {
            self.error(
                attribute.range_value(),
                format!(
                    "{what}: `{key}` must be a positive number (or 0 for unknown), found \"{}\"",
                    attribute.value()
                ),
            );
            return Err(());
        }
        Ok((value > 0.0).then_some(value))
    }

    /// The moving joint `joint` whose frame at θ = 0 in the base frame is
    /// `frame`: its axis (or direction) in the base frame, its frame's origin
    /// as the point q, its limits.
    pub(crate) fn moving_joint(
        &mut self,
        joint: &JointNode<'a, 'input>,
        frame: &Transform,
    ) -> Option<UrdfJoint> {
        let what = format!("joint `{}`", joint.name);
        let kind = match joint.kind {
            "revolute" => JointKind::Revolute,
            "continuous" => JointKind::Continuous,
            _ => JointKind::Prismatic,
        };
        let axis_node = child(joint.node, "axis");
        let axis = match axis_node {
            Some(node) if node.has_attribute("xyz") => {
                self.numbers::<3>(node, "xyz", &format!("{what}: axis"))?
            }
            _ => [1.0, 0.0, 0.0],
        };
        // Whether the axis is a unit vector is checked with the other rules
        // (rules::unit_axis) by the front end: rotating it keeps its norm.
        let limit_node = child(joint.node, "limit");
        let limit_what = format!("{what}: limit");
        let position_limit = limit_node.filter(|_| kind != JointKind::Continuous);
        let limits = match position_limit {
            Some(limit) => {
                // URDF: lower and upper default to 0.
                let lower = self.number_or(limit, "lower", 0.0, &limit_what);
                let upper = self.number_or(limit, "upper", 0.0, &limit_what);
                Some(lower.zip(upper).map(|(lower, upper)| [lower, upper]))
            }
            None => None,
        };
        let (velocity, effort) = match limit_node {
            Some(limit) => (
                self.rate(limit, "velocity", &limit_what),
                self.rate(limit, "effort", &limit_what),
            ),
            None => (Ok(None), Ok(None)),
        };
        let limits = match limits {
            Some(parsed) => Some(parsed?),
            None => None,
        };
        let (velocity, effort) = (velocity.ok()?, effort.ok()?);
        Some(UrdfJoint {
            name: joint.name.to_string(),
            kind,
            axis: frame.rotate(axis),
            point: frame.translation,
            limits,
            velocity,
            effort,
            position: Some(self.at(joint.node.range())),
            axis_position: axis_node.map(|n| self.at(n.range())),
            limits_position: position_limit.map(|n| self.at(n.range())),
            // Filled in by `inertial::bodies` once the chain or tree is known.
            inertial: crate::model::UrdfInertial::massless(joint.child),
            link_inertials: Vec::new(),
        })
    }
}

/// The first child element of `node` named `tag`.
pub(crate) fn child<'a, 'input>(node: Node<'a, 'input>, tag: &str) -> Option<Node<'a, 'input>> {
    node.children()
        .find(|c| c.is_element() && c.has_tag_name(tag))
}

/// The byte offset of line `line`, column `column` (both from 1, the column
/// in characters) of `text`.
fn offset_of(text: &str, line: usize, column: usize) -> usize {
    let line_start: usize = text
        .split_inclusive('\n')
        .take(line.saturating_sub(1))
        .map(str::len)
        .sum();
    let rest = &text[line_start.min(text.len())..];
    line_start
        + rest
            .char_indices()
            .nth(column.saturating_sub(1))
            .map_or(rest.len(), |(i, _)| i)
}

/// The document of `text`, whose root must be `<robot>`.
pub(crate) fn parse(text: &str) -> Result<Document<'_>, UrdfError> {
    // A DTD is refused: a URDF has no use for one, and its entities can
    // expand a small file into gigabytes (an entity referenced 200 times by
    // one referenced 10 times...).
    let options = roxmltree::ParsingOptions {
        allow_dtd: false,
        ..roxmltree::ParsingOptions::default()
    };
    let document = Document::parse_with_options(text, options).map_err(|error| {
        if let roxmltree::Error::DtdDetected = error {
            let offset = text.find("<!DOCTYPE").unwrap_or(0);
            return UrdfError::new(vec![Diagnostic::in_file(
                Some(Position::of(
                    text,
                    offset..offset + "<!DOCTYPE".len().min(text.len() - offset),
                )),
                "a URDF must not have a DTD (`<!DOCTYPE ..>`): its entities can expand a small \
                 file into gigabytes; remove it and write the values out",
            )]);
        }
        let position = error.pos();
        let message = error.to_string();
        let message = message
            .strip_suffix(&format!(" at {position}"))
            .unwrap_or(&message);
        let (line, column) = (position.row as usize, position.col as usize);
        let offset = offset_of(text, line, column);
        UrdfError::new(vec![Diagnostic::in_file(
            Some(Position {
                line,
                column,
                range: offset..offset,
            }),
            format!("not well-formed XML: {message}"),
        )])
    })?;
    let root = document.root_element();
    if !root.has_tag_name("robot") {
        return Err(UrdfError::new(vec![Diagnostic::in_file(
            Some(Position::of(text, root.range())),
            format!(
                "a URDF's root element is `<robot>`, found `<{}>`",
                root.tag_name().name()
            ),
        )]));
    }
    Ok(document)
}

/// The links of the URDF `text`, in the order written.
///
/// # Errors
///
/// When the text is not well-formed XML or has no `<robot>` root.
///
/// # Example
///
/// ```
/// use screwgen_urdf::links;
///
/// let urdf = r#"<robot name="r"><link name="base"/><link name="tool"/></robot>"#;
/// assert_eq!(links(urdf).unwrap(), ["base", "tool"]);
/// ```
pub fn links(text: &str) -> Result<Vec<String>, UrdfError> {
    let document = parse(text)?;
    Ok(document
        .root_element()
        .children()
        .filter(|c| c.is_element() && c.has_tag_name("link"))
        .filter_map(|link| link.attribute("name").map(str::to_string))
        .collect())
}

/// The links of the URDF `text` that are no joint's child (a robot has
/// one: its base), in the order written.
///
/// # Errors
///
/// When the text is not well-formed XML or has no `<robot>` root.
///
/// # Example
///
/// ```
/// use screwgen_urdf::{leaf_links, root_links};
///
/// let urdf = r#"<robot name="r">
///   <link name="base"/><link name="arm"/><link name="tool"/><link name="camera"/>
///   <joint name="a" type="fixed"><parent link="base"/><child link="arm"/></joint>
///   <joint name="b" type="fixed"><parent link="arm"/><child link="tool"/></joint>
///   <joint name="c" type="fixed"><parent link="arm"/><child link="camera"/></joint>
/// </robot>"#;
/// assert_eq!(root_links(urdf).unwrap(), ["base"]);
/// assert_eq!(leaf_links(urdf).unwrap(), ["tool", "camera"]);
/// ```
pub fn root_links(text: &str) -> Result<Vec<String>, UrdfError> {
    links_not_named_by(text, "child")
}

/// The links of the URDF `text` that are no joint's parent (the tips of
/// its branches), in the order written. Example: [`root_links`].
///
/// # Errors
///
/// When the text is not well-formed XML or has no `<robot>` root.
pub fn leaf_links(text: &str) -> Result<Vec<String>, UrdfError> {
    links_not_named_by(text, "parent")
}

/// The links no joint names as its `<role link="..">` (`parent` or `child`).
fn links_not_named_by(text: &str, role: &str) -> Result<Vec<String>, UrdfError> {
    let document = parse(text)?;
    let elements = |tag: &'static str| {
        document
            .root_element()
            .children()
            .filter(move |c| c.is_element() && c.has_tag_name(tag))
    };
    let named: HashSet<&str> = elements("joint")
        .filter_map(|joint| child(joint, role)?.attribute("link"))
        .collect();
    Ok(elements("link")
        .filter_map(|link| link.attribute("name"))
        .filter(|name| !named.contains(name))
        .map(str::to_string)
        .collect())
}

/// `; its links are `a`, `b`` for a message that needs a link of the URDF
/// `text`, or nothing when it has none (or is not a URDF); the first 20
/// links and how many more of a larger URDF.
///
/// # Example
///
/// ```
/// use screwgen_urdf::links_hint;
///
/// let urdf = r#"<robot name="r"><link name="base"/><link name="tool"/></robot>"#;
/// assert_eq!(links_hint(urdf), "; its links are `base`, `tool`");
/// assert_eq!(links_hint("not xml"), "");
/// ```
pub fn links_hint(text: &str) -> String {
    links(text)
        .ok()
        .filter(|links| !links.is_empty())
        .map(|links| format!("; its links are {}", shortened(&links)))
        .unwrap_or_default()
}

/// A URDF's links and joints, read and checked as a tree.
pub(crate) struct Robot<'a, 'input> {
    /// The links, in the order written.
    pub(crate) link_names: Vec<&'a str>,
    /// The same, for lookups.
    pub(crate) link_set: HashSet<&'a str>,
    /// The joints, in the order written.
    pub(crate) joints: Vec<JointNode<'a, 'input>>,
    /// The index of each joint by name.
    pub(crate) joint_index: HashMap<&'a str, usize>,
    /// The joint above each link (the root has none).
    pub(crate) parent_joint: HashMap<&'a str, usize>,
}

/// How many names a message lists before "… and 19,980 more".
pub(crate) const LISTED: usize = 20;

/// The back-quoted `items`, at most [`LISTED`] of them, then how many more:
/// `` `a`, `b`, … `t` and 19,980 more ``.
pub(crate) fn shortened<S: AsRef<str>>(items: &[S]) -> String {
    if items.len() <= LISTED {
        return list(items, ", ");
    }
    let more = items.len() - LISTED;
    format!(
        "{} and {} more",
        list(&items[..LISTED], ", "),
        thousands(more)
    )
}

/// `n` with a comma every three digits: 19,980.
pub(crate) fn thousands(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, digit) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(digit);
    }
    out
}

impl<'a> Robot<'a, '_> {
    /// The message for a `link` asked for that is not a link of the URDF,
    /// with the closest one suggested, and the links (the first
    /// [`LISTED`] of them, the list built once per reading).
    pub(crate) fn no_link(&self, reader: &mut Reader, link: &str) -> String {
        let suggestion = reader
            .suggest(link, &self.link_names)
            .map(|meant| format!(" (did you mean `{meant}`?)"))
            .unwrap_or_default();
        let links = reader.links_listed.get_or_insert_with(|| {
            if self.link_names.is_empty() {
                "; the URDF has no `<link>`".to_string()
            } else {
                format!("; its links are {}", shortened(&self.link_names))
            }
        });
        format!("no link `{}` in the URDF{suggestion}{links}", clipped(link))
    }

    /// The message for a `link` that is not below `base`, naming the links
    /// from the root to it (the first and last few of a long path) if
    /// `with_path`.
    pub(crate) fn not_below(&self, link: &'a str, base: &str, with_path: bool) -> String {
        if !with_path {
            return format!("link `{link}` is not below link `{base}`");
        }
        let mut above = vec![link];
        let mut at = link;
        while let Some(&joint) = self.parent_joint.get(at) {
            at = self.joints[joint].parent;
            above.push(at);
        }
        above.reverse();
        let named = |links: &[&str]| {
            let names: Vec<String> = links.iter().map(|l| format!("`{l}`")).collect();
            names.join(" → ")
        };
        let path = if above.len() <= LISTED {
            named(&above)
        } else {
            let half = LISTED / 2;
            format!(
                "{} → … ({} more) → {}",
                named(&above[..half]),
                thousands(above.len() - 2 * half),
                named(&above[above.len() - half..])
            )
        };
        format!(
            "link `{link}` is not below link `{base}`; the links from the root to it are {path}"
        )
    }
}

/// `name` as a message quotes it: whole, or its first 60 characters and
/// how long it is.
pub(crate) fn clipped(name: &str) -> std::borrow::Cow<'_, str> {
    const SHOWN: usize = 60;
    match name.char_indices().nth(SHOWN) {
        None => name.into(),
        Some((end, _)) => format!(
            "{}… ({} characters)",
            &name[..end],
            thousands(name.chars().count())
        )
        .into(),
    }
}

/// The links and joints of the document, or `None` with the problems in
/// `reader`: a missing attribute; a link or joint name written twice (a name
/// must say which one it means); a link that is the child of two joints; a
/// cycle of joints (every link on it has a parent, so no walk up ends).
/// Linear in the number of links and joints.
pub(crate) fn read_robot<'a, 'input>(reader: &mut Reader<'a, 'input>) -> Option<Robot<'a, 'input>> {
    let robot = reader.document.root_element();
    let (link_names, link_set) = read_links(reader, robot);
    let (joints, joint_index) = read_joints(reader, robot);
    if !reader.diagnostics.is_empty() {
        return None;
    }
    let parent_joint = parent_joints(reader, &joints)?;
    check_no_cycle(reader, &joints, &parent_joint)?;
    Some(Robot {
        link_names,
        link_set,
        joints,
        joint_index,
        parent_joint,
    })
}

/// The names of the `<link>`s of `robot`, in the order written and as a
/// set; a name written twice is reported.
fn read_links<'a, 'input>(
    reader: &mut Reader<'a, 'input>,
    robot: Node<'a, 'input>,
) -> (Vec<&'a str>, HashSet<&'a str>) {
    let mut link_names: Vec<&str> = Vec::new();
    let mut link_set: HashSet<&str> = HashSet::new();
    for link in robot
        .children()
        .filter(|c| c.is_element() && c.has_tag_name("link"))
    {
        if let Some(name) = reader.required(link, "name", "a `<link>`") {
            if !link_set.insert(name) {
                reader.error(
                    link.range(),
                    format!("link `{name}` is defined twice; link names must be unique"),
                );
            }
            link_names.push(name);
        }
    }
    (link_names, link_set)
}

/// The `<joint>`s of `robot` with their name, type, parent and child, and
/// the index of each by name; a missing attribute or a name written twice
/// is reported.
fn read_joints<'a, 'input>(
    reader: &mut Reader<'a, 'input>,
    robot: Node<'a, 'input>,
) -> (Vec<JointNode<'a, 'input>>, HashMap<&'a str, usize>) {
    let mut joints: Vec<JointNode> = Vec::new();
    let mut joint_index: HashMap<&str, usize> = HashMap::new();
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
            if joint_index.contains_key(name) {
                reader.error(
                    node.range(),
                    format!("joint `{name}` is defined twice; joint names must be unique"),
                );
            } else {
                joint_index.insert(name, joints.len());
            }
            joints.push(JointNode {
                node,
                name,
                kind,
                parent,
                child,
            });
        }
    }
    (joints, joint_index)
}

/// The joint above each link, or `None` with the problem reported where a
/// link is the child of two joints (a URDF is a tree).
fn parent_joints<'a>(
    reader: &mut Reader<'a, '_>,
    joints: &[JointNode<'a, '_>],
) -> Option<HashMap<&'a str, usize>> {
    let mut parent_joint: HashMap<&str, usize> = HashMap::new();
    for (index, joint) in joints.iter().enumerate() {
        if let Some(&other) = parent_joint.get(joint.child) {
            let message = format!(
                "link `{}` is the child of both joint `{}` and joint `{}`; a URDF is a tree",
                joint.child, joints[other].name, joint.name
            );
            reader.error(joint.node.range(), message);
            return None;
        }
        parent_joint.insert(joint.child, index);
    }
    Some(parent_joint)
}

/// `None` with the cycle reported where the joints form one (the cycle
/// with the first joint in file order, from it).
fn check_no_cycle(
    reader: &mut Reader,
    joints: &[JointNode],
    parent_joint: &HashMap<&str, usize>,
) -> Option<()> {
    // Each joint has at most one joint above it, so the joints that never
    // reach a root are cycles (and the joints leading into them). One walk
    // up per joint, stopping at a joint already walked: linear. The cycle
    // reported is the one with the first joint in file order, from it.
    let above = |index: usize| parent_joint.get(joints[index].parent).copied();
    let mut state = vec![Walk::New; joints.len()];
    let mut first_on_cycle: Option<usize> = None;
    for start in 0..joints.len() {
        let mut path = Vec::new();
        let mut at = Some(start);
        while let Some(index) = at {
            match state[index] {
                Walk::Done => break,
                Walk::OnPath(walk) if walk == start => {
                    // A new cycle: `index` and the joints above it up to `index`.
                    let mut member = index;
                    loop {
                        first_on_cycle = Some(first_on_cycle.map_or(member, |f| f.min(member)));
                        match above(member) {
                            Some(next) if next != index => member = next,
                            _ => break,
                        }
                    }
                    break;
                }
                Walk::OnPath(_) => break,
                Walk::New => {
                    state[index] = Walk::OnPath(start);
                    path.push(index);
                    at = above(index);
                }
            }
        }
        for index in path {
            state[index] = Walk::Done;
        }
    }
    if let Some(first) = first_on_cycle {
        let mut cycle = vec![first];
        let mut member = above(first);
        while let Some(next) = member.filter(|&next| next != first) {
            cycle.push(next);
            member = above(next);
        }
        let names: Vec<String> = cycle
            .iter()
            .rev()
            .map(|&j| format!("`{}`", joints[j].name))
            .collect();
        let message = format!(
            "the joints {} form a cycle; a URDF is a tree with one root link",
            names.join(" → ")
        );
        reader.error(joints[first].node.range(), message);
        return None;
    }
    Some(())
}

/// Where the walk up from a joint stands.
#[derive(Clone, Copy, PartialEq)]
enum Walk {
    New,
    /// On the walk that started at this joint.
    OnPath(usize),
    /// Walked (reaches a root, or a cycle already found).
    Done,
}
