//! The chain's closed-form class, from the relations of its joints' lines
//! (parallel, intersecting or neither, within a [`Tolerance`]: [`TOLERANCE`]
//! unless the attribute loosens it), the relations accepted only within the
//! loosened one, and the class's singular conditions.

use crate::model::{Chain, Motion};

use super::TOLERANCE;

/// How far from parallel (an angle, radians) and from meeting (a distance,
/// the chain's unit of length) two axes may be and still count as parallel
/// or meeting.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// Radians.
    pub angle: f64,
    /// Metres, or the chain's unit.
    pub distance: f64,
}

impl Tolerance {
    /// [`TOLERANCE`] for both: exact geometry up to rounding.
    pub const DEFAULT: Tolerance = Tolerance {
        angle: TOLERANCE,
        distance: TOLERANCE,
    };
}

pub(super) type Vector = [f64; 3];

pub(super) fn sub(a: Vector, b: Vector) -> Vector {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(super) fn add(a: Vector, b: Vector) -> Vector {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub(super) fn scaled(a: Vector, s: f64) -> Vector {
    [a[0] * s, a[1] * s, a[2] * s]
}

pub(super) fn dot(a: Vector, b: Vector) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(super) fn cross(a: Vector, b: Vector) -> Vector {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(super) fn norm(a: Vector) -> f64 {
    dot(a, a).sqrt()
}

/// p turned by θ about the unit `axis` (Rodrigues). Quarter and half turns
/// are exact (sin π/2 = 1, cos π/2 = 0, sin π = 0), so that the held
/// constants fitted at 0, π/2 and π take exact samples.
pub(super) fn rotate(axis: Vector, angle: f64, p: Vector) -> Vector {
    use std::f64::consts::{FRAC_PI_2, PI};
    let (sin, cos) = if angle == FRAC_PI_2 {
        (1.0, 0.0)
    } else if angle == PI {
        (0.0, -1.0)
    } else {
        angle.sin_cos()
    };
    add(
        add(scaled(p, cos), scaled(cross(axis, p), sin)),
        scaled(axis, dot(axis, p) * (1.0 - cos)),
    )
}

/// A joint's line in numbers: direction, a point on it, and its kind.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    /// Revolute (a rotation axis) rather than prismatic (a direction only).
    pub revolute: bool,
    /// ω or v.
    pub direction: Vector,
    /// q (the origin for a prismatic joint).
    pub point: Vector,
}

/// How two joint axes lie.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relation {
    /// Parallel directions.
    Parallel,
    /// Two revolute axes that meet.
    Intersecting,
    /// Neither.
    Neither,
}

impl Relation {
    pub(super) fn word(self) -> &'static str {
        match self {
            Relation::Parallel => "parallel",
            Relation::Intersecting => "intersecting",
            Relation::Neither => "neither",
        }
    }
}

/// The relation of two axes within `tolerance`: parallel when the angle
/// between their lines is at most `tolerance.angle`, meeting when they are
/// not parallel and their common perpendicular is at most
/// `tolerance.distance` long.
pub fn relation(a: &Line, b: &Line, tolerance: &Tolerance) -> Relation {
    if angle_between(a, b) <= tolerance.angle {
        return Relation::Parallel;
    }
    if a.revolute && b.revolute && gap(a, b) <= tolerance.distance {
        Relation::Intersecting
    } else {
        Relation::Neither
    }
}

/// The angle between two lines (not directions: 0 for opposite ones),
/// within [0, π/2].
pub(super) fn angle_between(a: &Line, b: &Line) -> f64 {
    norm(cross(a.direction, b.direction)).atan2(dot(a.direction, b.direction).abs())
}

/// The length of the common perpendicular of two lines that are not
/// parallel.
pub(super) fn gap(a: &Line, b: &Line) -> f64 {
    let normal = cross(a.direction, b.direction);
    dot(sub(a.point, b.point), normal).abs() / norm(normal)
}

/// The distance of `point` from the line.
pub(super) fn distance_to_line(line: &Line, point: Vector) -> f64 {
    norm(cross(line.direction, sub(point, line.point)))
}

/// Where two intersecting axes meet.
pub(super) fn meeting_point(a: &Line, b: &Line) -> Vector {
    let (u, v, w) = (a.direction, b.direction, sub(a.point, b.point));
    let (c, d, e) = (dot(u, v), dot(u, w), dot(v, w));
    let denominator = 1.0 - c * c;
    let s = (c * e - d) / denominator;
    let t = (e - c * d) / denominator;
    scaled(
        add(add(a.point, scaled(u, s)), add(b.point, scaled(v, t))),
        0.5,
    )
}

/// The closed-form classes `analytic_ik` solves (6 joints).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Class {
    /// Axes 2, 3, 4 parallel, axes 5 and 6 intersecting, all revolute.
    ThreeParallel,
    /// Axes 4, 5, 6 meeting in one point after intersecting axes 1 and 2.
    SphericalWristIntersecting,
    /// Axes 4, 5, 6 meeting in one point after parallel axes 2 and 3.
    SphericalWristParallel,
    /// No closed form: axes 5 and 6 meet, axes 1 and 2 meet, joint 4 moves
    /// their meeting point; θ4 searched (IK-Geo's `two_intersecting`).
    SearchIntersecting,
    /// No closed form: axes 5 and 6 meet, axes 2 and 3 are parallel, joint
    /// 4 moves their meeting point; θ4 searched.
    SearchParallel,
    /// No closed form and none of the pairs a 1D search needs: six revolute
    /// joints, θ1 and θ2 searched (IK-Geo's `gen_six_dof`).
    SearchGeneral,
}

impl Class {
    pub(super) fn describe(self, lines: &[Line; 6]) -> String {
        match self {
            Class::ThreeParallel => {
                "three parallel axes (2, 3, 4) and two intersecting ones (5, 6), the UR family"
                    .to_string()
            }
            Class::SphericalWristIntersecting => {
                format!(
                "a spherical wrist (axes 4, 5, 6 meet) after intersecting axes 1 and 2, {} joint 3",
                if lines[2].revolute { "revolute" } else { "prismatic" }
            )
            }
            Class::SphericalWristParallel => {
                "a spherical wrist (axes 4, 5, 6 meet) after parallel axes 2 and 3".to_string()
            }
            Class::SearchIntersecting | Class::SearchParallel => format!(
                "no closed form; a 1D search over θ4 (IK-Geo's `two_intersecting`): axes 5 and 6 \
                 meet, joints 1 to 3 place their meeting point in closed form ({})",
                if self == Class::SearchIntersecting {
                    "axes 1 and 2 meet"
                } else {
                    "axes 2 and 3 parallel"
                }
            ),
            Class::SearchGeneral => GENERAL_WORDS.to_string(),
        }
    }

    /// Whether the class solves by a 1D search rather than in closed form.
    pub(super) fn is_search(self) -> bool {
        matches!(
            self,
            Class::SearchIntersecting | Class::SearchParallel | Class::SearchGeneral
        )
    }
}

/// A chain's class as found: the class, whether it reads the chain from the
/// tool (the chain reversed: joint k of the class is joint 7 − k of the six,
/// its axis negated, as `reversed_lines` gives them), and the six lines in
/// the class's reading (at the first held value and field sample).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Classified {
    /// The class.
    pub class: Class,
    /// Read from the tool.
    pub reversed: bool,
    /// The lines in the class's reading.
    pub lines: [Line; 6],
}

impl Classified {
    /// The class with the base-to-tool `lines` put in its reading.
    fn read(class: Class, reversed: bool, lines: [Line; 6]) -> Self {
        let lines = if reversed {
            reversed_lines(&lines)
        } else {
            lines
        };
        Classified {
            class,
            reversed,
            lines,
        }
    }

    /// The joint of the six that the class's joint `k` (1-based) is, 1-based.
    pub(super) fn label(&self, k: usize) -> usize {
        if self.reversed {
            7 - k
        } else {
            k
        }
    }

    /// The six lines in the chain's own order.
    pub(super) fn forward_lines(&self) -> [Line; 6] {
        if self.reversed {
            reversed_lines(&self.lines)
        } else {
            self.lines
        }
    }

    /// The class in words, in the chain's joint numbers.
    pub(super) fn describe(&self) -> String {
        if !self.reversed {
            return self.class.describe(&self.lines);
        }
        let tool = "read from the tool (the chain reversed)";
        match self.class {
            Class::ThreeParallel => format!(
                "three parallel axes (3, 4, 5) and two intersecting ones (1, 2): {tool}, the UR family"
            ),
            Class::SphericalWristIntersecting => format!(
                "a spherical shoulder (axes 1, 2, 3 meet) and intersecting axes 5 and 6, {} joint 4: \
                 {tool}, a spherical wrist after intersecting axes",
                if self.lines[2].revolute { "revolute" } else { "prismatic" }
            ),
            Class::SphericalWristParallel => format!(
                "a spherical shoulder (axes 1, 2, 3 meet) and parallel axes 4 and 5: {tool}, \
                 a spherical wrist after parallel axes"
            ),
            Class::SearchIntersecting | Class::SearchParallel => format!(
                "no closed form; a 1D search over θ3 (IK-Geo's `two_intersecting`), {tool}: axes 1 \
                 and 2 meet, joints 4 to 6 place their meeting point in closed form ({})",
                if self.class == Class::SearchIntersecting {
                    "axes 5 and 6 meet"
                } else {
                    "axes 4 and 5 parallel"
                }
            ),
            Class::SearchGeneral => GENERAL_WORDS.to_string(),
        }
    }
}

/// A relation a class needs, as it holds on a chain's lines.
#[derive(Clone, Debug, PartialEq)]
pub struct Needed {
    /// The axes, 1-based in the class's reading: two (parallel or meeting)
    /// or three (the third through the point where the first two meet).
    pub axes: Vec<usize>,
    /// Parallel (measured by an angle) rather than meeting (by a distance).
    pub parallel: bool,
    /// How far from exact: the angle between the lines (radians), or the
    /// common perpendicular's length, or the third axis's distance from the
    /// first two's meeting point.
    pub deviation: f64,
}

impl Needed {
    /// `axes 2 and 3 parallel within 1.2e-5 rad`, the axes named by `label`.
    pub(super) fn describe(&self, label: &dyn Fn(usize) -> String) -> String {
        let names: Vec<String> = self.axes.iter().map(|&k| label(k)).collect();
        if self.parallel {
            format!(
                "axes {} and {} parallel within {:.1e} rad",
                names[0], names[1], self.deviation
            )
        } else if names.len() == 2 {
            format!(
                "axes {} and {} meeting within {:.1e}",
                names[0], names[1], self.deviation
            )
        } else {
            format!(
                "axis {} through the point where axes {} and {} meet within {:.1e}",
                names[2], names[0], names[1], self.deviation
            )
        }
    }
}

/// The relations `class` needs of the six `lines` (in its reading), each
/// with its deviation: what the classification accepted.
pub fn needed_relations(class: Class, lines: &[Line; 6]) -> Vec<Needed> {
    let parallel = |i: usize, j: usize| Needed {
        axes: vec![i, j],
        parallel: true,
        deviation: angle_between(&lines[i - 1], &lines[j - 1]),
    };
    let meeting = |i: usize, j: usize| Needed {
        axes: vec![i, j],
        parallel: false,
        deviation: gap(&lines[i - 1], &lines[j - 1]),
    };
    match class {
        Class::ThreeParallel => vec![parallel(2, 3), parallel(3, 4), meeting(5, 6)],
        Class::SearchIntersecting => vec![meeting(1, 2), meeting(5, 6)],
        Class::SearchParallel => vec![parallel(2, 3), meeting(5, 6)],
        Class::SearchGeneral => Vec::new(),
        Class::SphericalWristIntersecting | Class::SphericalWristParallel => {
            let shoulder = if class == Class::SphericalWristIntersecting {
                meeting(1, 2)
            } else {
                parallel(2, 3)
            };
            let through = Needed {
                axes: vec![4, 5, 6],
                parallel: false,
                deviation: distance_to_line(&lines[5], meeting_point(&lines[3], &lines[4])),
            };
            vec![shoulder, meeting(4, 5), meeting(5, 6), through]
        }
    }
}

/// The relations of `found` that hold within its tolerance but not within
/// [`Tolerance::DEFAULT`]: those only the attribute's tolerance accepted.
pub fn near_relations(found: &Classified) -> Vec<Needed> {
    needed_relations(found.class, &found.lines)
        .into_iter()
        .filter(|needed| needed.deviation > TOLERANCE)
        .collect()
}

/// The chain read from the tool: the lines in reverse order, directions
/// negated (the twists of the inverse, −ξ_{7−k}; the relations are those of
/// the lines, so classifying in the base frame is classifying in the tool's).
pub(super) fn reversed_lines(lines: &[Line; 6]) -> [Line; 6] {
    core::array::from_fn(|k| {
        let line = lines[5 - k];
        Line {
            direction: scaled(line.direction, -1.0),
            ..line
        }
    })
}

/// The class of six joints read from the base or, failing that, from the
/// tool (reversed), if they have one; a closed form before a search.
pub fn classify_either(lines: &[Line; 6], tolerance: &Tolerance) -> Option<(Class, bool)> {
    let reversed = reversed_lines(lines);
    classify(lines, tolerance)
        .map(|class| (class, false))
        .or_else(|| classify(&reversed, tolerance).map(|class| (class, true)))
        .or_else(|| classify_search(lines, tolerance).map(|class| (class, false)))
        .or_else(|| classify_search(&reversed, tolerance).map(|class| (class, true)))
}

/// The 1D-search class of six joints without a closed form: axes 5 and 6
/// meet at a point joint 4 (revolute) moves, and joints 1 to 3 place a
/// point in closed form (axes 1 and 2 meeting with joint 3 moving the point
/// off their meeting point, or axes 2 and 3 parallel).
pub fn classify_search(lines: &[Line; 6], tolerance: &Tolerance) -> Option<Class> {
    use Relation::{Intersecting, Parallel};
    let rel = |i: usize, j: usize| relation(&lines[i], &lines[j], tolerance);
    let revolute = |range: core::ops::Range<usize>| range.into_iter().all(|i| lines[i].revolute);
    if !revolute(3..6) || rel(4, 5) != Intersecting || !revolute(0..2) {
        return None;
    }
    let wrist_point = meeting_point(&lines[4], &lines[5]);
    if distance_to_line(&lines[3], wrist_point) <= tolerance.distance {
        return None;
    }
    if rel(0, 1) == Intersecting {
        let centre = meeting_point(&lines[0], &lines[1]);
        let third_moves =
            !lines[2].revolute || distance_to_line(&lines[2], centre) > tolerance.distance;
        return third_moves.then_some(Class::SearchIntersecting);
    }
    (lines[2].revolute && rel(1, 2) == Parallel && rel(0, 1) != Parallel)
        .then_some(Class::SearchParallel)
}

/// The class of six joints, if they have one.
pub fn classify(lines: &[Line; 6], tolerance: &Tolerance) -> Option<Class> {
    use Relation::{Intersecting, Parallel};
    let rel = |i: usize, j: usize| relation(&lines[i], &lines[j], tolerance);
    let revolute = |range: core::ops::Range<usize>| range.into_iter().all(|i| lines[i].revolute);
    if revolute(0..6)
        && rel(1, 2) == Parallel
        && rel(2, 3) == Parallel
        && rel(4, 5) == Intersecting
        && rel(0, 1) != Parallel
        && rel(1, 4) != Parallel
    {
        return Some(Class::ThreeParallel);
    }
    let wrist = revolute(3..6)
        && rel(3, 4) == Intersecting
        && rel(4, 5) == Intersecting
        && distance_to_line(&lines[5], meeting_point(&lines[3], &lines[4])) <= tolerance.distance;
    if !wrist || !revolute(0..2) {
        return None;
    }
    if rel(0, 1) == Intersecting {
        let centre = meeting_point(&lines[0], &lines[1]);
        let third_moves_the_wrist =
            !lines[2].revolute || distance_to_line(&lines[2], centre) > tolerance.distance;
        return third_moves_the_wrist.then_some(Class::SphericalWristIntersecting);
    }
    (lines[2].revolute && rel(1, 2) == Parallel && rel(0, 1) != Parallel)
        .then_some(Class::SphericalWristParallel)
}

/// The joints' lines with the struct's fields at `parameters`; `None` for a
/// helical joint (no closed form here).
pub(super) fn lines_of(chain: &Chain, parameters: &[f64]) -> Option<Vec<Line>> {
    chain
        .joints
        .iter()
        .map(|joint| match &joint.motion {
            Motion::Revolute { axis, point } => Some(Line {
                revolute: true,
                direction: *axis,
                point: point.clone().map(|t| t.evaluate(parameters)),
            }),
            Motion::Prismatic { direction } => Some(Line {
                revolute: false,
                direction: *direction,
                point: [0.0; 3],
            }),
            Motion::Helical { .. } => None,
        })
        .collect()
}

/// The six lines left with joint `held` at `value`: those after it moved by
/// its motion.
pub(super) fn holding(lines: &[Line], held: usize, value: f64) -> [Line; 6] {
    let axis = lines[held];
    let moved = |line: &Line| {
        if axis.revolute {
            Line {
                direction: rotate(axis.direction, value, line.direction),
                point: add(
                    axis.point,
                    rotate(axis.direction, value, sub(line.point, axis.point)),
                ),
                ..*line
            }
        } else {
            Line {
                point: add(line.point, scaled(axis.direction, value)),
                ..*line
            }
        }
    };
    let rest: Vec<Line> = (0..lines.len())
        .filter(|&i| i != held)
        .map(|i| if i > held { moved(&lines[i]) } else { lines[i] })
        .collect();
    core::array::from_fn(|i| rest[i])
}

/// The home pose (rows of its rotation, and its translation) moved by the
/// held joint's `axis` at `value`, as [`holding`] moves the lines after it.
pub(super) fn holding_pose(
    axis: &Line,
    value: f64,
    rotation: &[[f64; 3]; 3],
    translation: Vector,
) -> ([[f64; 3]; 3], Vector) {
    if !axis.revolute {
        return (*rotation, add(translation, scaled(axis.direction, value)));
    }
    let columns: [Vector; 3] = core::array::from_fn(|c| {
        rotate(
            axis.direction,
            value,
            [rotation[0][c], rotation[1][c], rotation[2][c]],
        )
    });
    (
        core::array::from_fn(|r| core::array::from_fn(|c| columns[c][r])),
        add(
            axis.point,
            rotate(axis.direction, value, sub(translation, axis.point)),
        ),
    )
}

/// The relations the classes look at, as `1-2 intersecting, ...`.
pub(super) fn relations_found(lines: &[Line; 6], tolerance: &Tolerance) -> String {
    [(0, 1), (1, 2), (2, 3), (3, 4), (4, 5), (3, 5), (1, 3)]
        .iter()
        .map(|&(i, j)| {
            format!(
                "{}-{} {}",
                i + 1,
                j + 1,
                relation(&lines[i], &lines[j], tolerance).word()
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The general class in words.
const GENERAL_WORDS: &str = "no closed form and no pair of axes for a 1D search; a 2D search \
     over θ1 and θ2 (IK-Geo's `gen_six_dof`): joints 3 to 5 place a point of axis 6 in closed \
     form (a quartic), θ6 by subproblem 1";

/// The 2D-search class of six revolute joints (any that no other class
/// takes), with its lines.
pub fn general_class(chain: &Chain, held: Option<usize>) -> Option<Classified> {
    let all = lines_of(chain, &parameter_samples(chain)[0])?;
    let lines: [Line; 6] = match held {
        Some(index) => holding(&all, index, 0.0),
        None => core::array::from_fn(|i| all[i]),
    };
    lines
        .iter()
        .all(|line| line.revolute)
        .then(|| Classified::read(Class::SearchGeneral, false, lines))
}

const CLASSES_NEEDED: &str = "axes 2, 3, 4 parallel and 5, 6 intersecting (three parallel, the UR \
     family), or axes 4, 5, 6 meeting in one point after axes 1, 2 intersecting or 2, 3 parallel \
     (spherical wrist), read from the base or from the tool (axes 1, 2, 3 meeting after axes 5, 6 \
     intersecting or 4, 5 parallel); or, for a 1D search, axes 5, 6 intersecting after axes 1, 2 \
     intersecting or 2, 3 parallel (or the same from the tool); six revolute joints get a 2D \
     search unless they are near one of those";

/// Field values to classify a chain with parameters at: two unrelated sets.
pub(super) fn parameter_samples(chain: &Chain) -> [Vec<f64>; 2] {
    let count = chain.parameters.len();
    [
        (0..count).map(|i| 0.41 + 0.137 * i as f64).collect(),
        (0..count).map(|i| 0.93 + 0.071 * i as f64).collect(),
    ]
}

/// The chain's class with the `held` joints held and relations within
/// `tolerance`, or the message saying why there is none (without the key).
pub fn classify_chain(
    chain: &Chain,
    held: Option<usize>,
    tolerance: &Tolerance,
) -> Result<Classified, String> {
    let mut found: Option<Classified> = None;
    let held_values: &[f64] = match held {
        Some(_) => &[0.0, 0.8, 2.1, -1.3],
        None => &[0.0],
    };
    let held_note = held.map_or_else(String::new, |index| {
        format!(" with joint {} held", joint_label(chain, index))
    });
    for parameters in parameter_samples(chain) {
        let Some(all) = lines_of(chain, &parameters) else {
            return Err("`analytic_ik` has no closed form for a chain with a helical joint".into());
        };
        for &value in held_values {
            let lines: [Line; 6] = match held {
                Some(index) => holding(&all, index, value),
                None => core::array::from_fn(|i| all[i]),
            };
            let class = classify_either(&lines, tolerance);
            match (class, &found) {
                (None, _) => {
                    return Err(format!(
                        "`analytic_ik` found no closed form for these axes{held_note}: {}; it needs {CLASSES_NEEDED}",
                        relations_found(&lines, tolerance)
                    ));
                }
                (Some((class, reversed)), Some(first))
                    if class != first.class || reversed != first.reversed =>
                {
                    let now = Classified::read(class, reversed, lines);
                    return Err(format!(
                        "`analytic_ik`: the axis relations{held_note} change with the held joint \
                         or the struct's fields ({} at first, {} later); it needs one class throughout",
                        first.describe(),
                        now.describe()
                    ));
                }
                (Some((class, reversed)), None) => {
                    found = Some(Classified::read(class, reversed, lines));
                }
                (Some(_), Some(_)) => {}
            }
        }
    }
    Ok(found.expect("at least one sample"))
}

pub(super) fn joint_label(chain: &Chain, index: usize) -> String {
    match &chain.joints[index].name {
        Some(name) => format!("{} (`{name}`)", index + 1),
        None => format!("{}", index + 1),
    }
}

/// The singular conditions of the class, in words and, where the class
/// fixes them, in joint angles (at the first parameter sample).
/// Joints are named in the chain's numbers (a class read from the tool
/// computes them on its reversed lines and names them back).
pub fn singular_conditions(found: &Classified) -> Vec<String> {
    let label = |k: usize| found.label(k);
    match found.class {
        Class::ThreeParallel => three_parallel_conditions(&found.lines, &label, found.reversed),
        Class::SphericalWristIntersecting | Class::SphericalWristParallel => {
            spherical_wrist_conditions(found.class, &found.lines, &label, found.reversed)
        }
        Class::SearchIntersecting | Class::SearchParallel => vec![format!(
            "where two roots of the alignment error in θ{} merge (a double root) or a \
             subproblem has a double root; such solutions are flagged least squares",
            label(4)
        )],
        Class::SearchGeneral => vec![
            "where two solutions merge (the residual's Jacobian in θ1, θ2 singular) or the \
             position of joints 3 to 5 has a double root; such solutions are flagged least \
             squares"
                .to_string(),
        ],
    }
}

/// The stage words of a reading: the base's stages are the tool's read backwards.
fn stages(reversed: bool) -> (&'static str, &'static str) {
    if reversed {
        ("shoulder", "wrist")
    } else {
        ("wrist", "shoulder")
    }
}

/// Angles for a message: `0.000000 or 3.141593`.
fn angle_list(roots: Vec<f64>) -> String {
    roots
        .iter()
        .map(|r| format!("{:.6}", r + 0.0)) // no "-0.000000"
        .collect::<Vec<_>>()
        .join(" or ")
}

/// θ with d · rotate(k, θ, p) = ±1: a unit vector turned onto ±d.
fn aligned_roots(k: Vector, p: Vector, d: Vector) -> Vec<f64> {
    let perpendicular = sub(p, scaled(k, dot(k, p)));
    let (a, b, c) = (
        dot(d, perpendicular),
        dot(d, cross(k, perpendicular)),
        dot(d, sub(p, perpendicular)),
    );
    let amplitude = a.hypot(b);
    let centre = b.atan2(a);
    let mut roots = Vec::new();
    for target in [1.0, -1.0] {
        let cosine = (target - c) / amplitude;
        if amplitude > TOLERANCE && cosine.abs() <= 1.0 + 1e-12 {
            let half = cosine.clamp(-1.0, 1.0).acos();
            for root in [centre + half, centre - half] {
                let wrapped = std::f64::consts::PI
                    - (std::f64::consts::PI - root).rem_euclid(std::f64::consts::TAU);
                if !roots.iter().any(|r: &f64| (r - wrapped).abs() < 1e-9) {
                    roots.push(wrapped);
                }
            }
        }
    }
    roots.sort_by(f64::total_cmp);
    roots
}

/// θ3 where the point p of the link after joint 3 and the point c are
/// farthest and nearest (a double root of the distance subproblem).
fn stretched_roots(lines: &[Line; 6], p: Vector, c: Vector) -> Vec<f64> {
    let k = lines[2].direction;
    let q = lines[2].point;
    let (p, c) = (sub(p, q), sub(c, q));
    let (p, c) = (sub(p, scaled(k, dot(k, p))), sub(c, scaled(k, dot(k, c))));
    let centre = dot(k, cross(p, c)).atan2(dot(p, c));
    let opposite = if centre > 0.0 {
        centre - std::f64::consts::PI
    } else {
        centre + std::f64::consts::PI
    };
    let mut roots = vec![centre, opposite];
    roots.sort_by(f64::total_cmp);
    roots
}

/// The wrist, elbow and shoulder singularities of three parallel axes.
fn three_parallel_conditions(
    lines: &[Line; 6],
    label: &dyn Fn(usize) -> usize,
    reversed: bool,
) -> Vec<String> {
    let (wrist_stage, shoulder_stage) = stages(reversed);
    let wrist = aligned_roots(lines[4].direction, lines[5].direction, lines[1].direction);
    let elbow = stretched_roots(lines, lines[3].point, lines[1].point);
    let centre = meeting_point(&lines[4], &lines[5]);
    let (low, high) = (label(2).min(label(4)), label(2).max(label(4)));
    vec![
        format!(
            "{wrist_stage}: axis {} parallel to axes {low}-{high}, θ{} = {}",
            label(6),
            label(5),
            angle_list(wrist)
        ),
        format!(
            "elbow: axes {low}, {}, {high} in one plane (arm stretched or folded), θ{} = {}",
            label(3),
            label(3),
            angle_list(elbow)
        ),
        format!(
            "{shoulder_stage}: the point where axes {} and {} meet at distance {:.6} m from axis {}, \
             its least (the offset along the parallel axes)",
            label(5).min(label(6)),
            label(5).max(label(6)),
            dot(lines[1].direction, sub(centre, lines[0].point)).abs(),
            label(1)
        ),
    ]
}

/// The wrist, elbow and shoulder singularities of a spherical wrist.
fn spherical_wrist_conditions(
    class: Class,
    lines: &[Line; 6],
    label: &dyn Fn(usize) -> usize,
    reversed: bool,
) -> Vec<String> {
    let (wrist_stage, shoulder_stage) = stages(reversed);
    let intersecting = class == Class::SphericalWristIntersecting;
    let wrist = aligned_roots(lines[4].direction, lines[5].direction, lines[3].direction);
    let centre = meeting_point(&lines[3], &lines[4]);
    let (centre_words, point_words) = centre_and_point_words(intersecting, label, reversed);
    let elbow = spherical_elbow_condition(intersecting, lines, label, &centre_words, &point_words);
    let shoulder = if intersecting {
        format!("{shoulder_stage}: {centre_words} on axis {}", label(1))
    } else {
        format!(
            "{shoulder_stage}: {centre_words} at distance {:.6} m from axis {}",
            dot(lines[1].direction, sub(centre, lines[0].point)).abs(),
            label(1)
        )
    };
    vec![
        format!(
            "{wrist_stage}: axes {} and {} aligned, θ{} = {}",
            label(4).min(label(6)),
            label(4).max(label(6)),
            label(5),
            angle_list(wrist)
        ),
        elbow,
        shoulder,
    ]
}

/// The words for the wrist centre and for the shoulder point (where axes 1
/// and 2 meet, or axis 2 of a parallel shoulder) in a spherical-wrist
/// class's reading.
fn centre_and_point_words(
    intersecting: bool,
    label: &dyn Fn(usize) -> usize,
    reversed: bool,
) -> (String, String) {
    if reversed {
        (
            "the shoulder centre".to_string(),
            if intersecting {
                format!(
                    "the point where axes {} and {} meet",
                    label(2).min(label(1)),
                    label(2).max(label(1))
                )
            } else {
                format!("axis {}", label(2))
            },
        )
    } else {
        (
            "the wrist centre".to_string(),
            if intersecting {
                "the shoulder point".to_string()
            } else {
                "axis 2".to_string()
            },
        )
    }
}

/// The elbow singularity of a spherical-wrist class: a revolute joint 3
/// stretched or folded, or a slide taking the centre onto the shoulder
/// point (or never).
fn spherical_elbow_condition(
    intersecting: bool,
    lines: &[Line; 6],
    label: &dyn Fn(usize) -> usize,
    centre_words: &str,
    point_words: &str,
) -> String {
    let centre = meeting_point(&lines[3], &lines[4]);
    let shoulder_point = if intersecting {
        meeting_point(&lines[0], &lines[1])
    } else {
        lines[1].point
    };
    if lines[2].revolute {
        return format!(
            "elbow: {centre_words}, axis {} and {point_words} in one plane (arm stretched or folded), θ{} = {}",
            label(3),
            label(3),
            angle_list(stretched_roots(lines, centre, shoulder_point))
        );
    }
    let slide = lines[2].direction;
    let line = Line {
        revolute: false,
        direction: slide,
        point: centre,
    };
    if distance_to_line(&line, shoulder_point) <= TOLERANCE {
        format!(
            "elbow: {centre_words} at {point_words}, θ{} = {:.6} m",
            label(3),
            dot(slide, sub(shoulder_point, centre))
        )
    } else {
        format!("elbow: none (the slide never takes {centre_words} to {point_words})")
    }
}
