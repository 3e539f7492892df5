//! `analytic_ik`: the chain's closed-form class, found at compile time from
//! its axes and points, and the `impl AnalyticIk<N>`: the class's constants
//! (axes, points, the home pose folded into tool-frame vectors, the fixed
//! radii, centre angles and height coefficients of the subproblems),
//! computed here in f64 and written as literals for a chain of numbers, or
//! computed at run time for a chain with fields or a held joint, and one
//! call of the class's straight-line kernel on them
//! (`runtime/src/analysis/analytic_ik/kernels.rs`).
//!
//! Why literal constants and a kernel rather than fully expanded code: the
//! closed form branches over its roots and tests each for exactness; written
//! once in the runtime it is tested once (against the generic class solvers
//! and forward kinematics) for every chain, the generated code shows the
//! chain's own numbers, and the `#[inline]` kernel folds them.
//!
//! Two axes are parallel when their directions agree within [`TOLERANCE`]
//! (the norm of the cross product of the unit directions), intersecting when
//! not parallel and their common perpendicular is shorter than [`TOLERANCE`]
//! metres, and neither otherwise. A chain whose points depend on struct
//! fields is classified at two sets of field values and must come out the
//! same at both.

use proc_macro2::{Literal, TokenStream};
use quote::quote;
use syn::meta::ParseNestedMeta;
use syn::punctuated::Punctuated;
use syn::LitStr;

use crate::attr;
use crate::ctxt::Ctxt;
use crate::expand::{scalar_type, term_tokens, Target};
use crate::model::{Chain, Motion, ScalarType};
use crate::parse::RawAnalyticIk;

/// How far from parallel (radians) or from meeting (metres) two axes may be
/// and still count as parallel or intersecting.
pub const TOLERANCE: f64 = 1e-8;

/// Reads `analytic_ik` or `analytic_ik(free = ["joint", ..])`.
///
/// # Errors
/// A syntax error syn cannot recover from.
pub fn parse_request(
    ctxt: &Ctxt,
    key: syn::Ident,
    meta: &ParseNestedMeta,
) -> syn::Result<RawAnalyticIk> {
    let mut request = RawAnalyticIk {
        key,
        free: Vec::new(),
    };
    if meta.input.peek(syn::Token![=]) {
        ctxt.error_spanned_by(
            &request.key,
            "expected `analytic_ik` or `analytic_ik(free = [\"joint\", ..])`",
        );
        meta.value()?.parse::<syn::Expr>()?;
        return Ok(request);
    }
    if !meta.input.peek(syn::token::Paren) {
        return Ok(request);
    }
    meta.parse_nested_meta(|inner| {
        if !inner.path.is_ident(attr::FREE) {
            ctxt.error_spanned_by(&inner.path, "unknown `analytic_ik` key; expected `free`");
            if inner.input.peek(syn::Token![=]) {
                inner.value()?.parse::<syn::Expr>()?;
            }
            return Ok(());
        }
        let value = inner.value()?;
        let content;
        syn::bracketed!(content in value);
        let names = Punctuated::<LitStr, syn::Token![,]>::parse_terminated(&content)?;
        request.free.extend(names);
        Ok(())
    })?;
    Ok(request)
}

type Vector = [f64; 3];

fn sub(a: Vector, b: Vector) -> Vector {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn add(a: Vector, b: Vector) -> Vector {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn scaled(a: Vector, s: f64) -> Vector {
    [a[0] * s, a[1] * s, a[2] * s]
}

fn dot(a: Vector, b: Vector) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: Vector, b: Vector) -> Vector {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: Vector) -> f64 {
    dot(a, a).sqrt()
}

/// p turned by θ about the unit `axis` (Rodrigues).
fn rotate(axis: Vector, angle: f64, p: Vector) -> Vector {
    let (sin, cos) = angle.sin_cos();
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
    fn word(self) -> &'static str {
        match self {
            Relation::Parallel => "parallel",
            Relation::Intersecting => "intersecting",
            Relation::Neither => "neither",
        }
    }
}

/// The relation of two axes, with [`TOLERANCE`].
pub fn relation(a: &Line, b: &Line) -> Relation {
    let normal = cross(a.direction, b.direction);
    let sine = norm(normal);
    if sine <= TOLERANCE {
        return Relation::Parallel;
    }
    if a.revolute && b.revolute && dot(sub(a.point, b.point), normal).abs() / sine <= TOLERANCE {
        Relation::Intersecting
    } else {
        Relation::Neither
    }
}

/// The distance of `point` from the line.
fn distance_to_line(line: &Line, point: Vector) -> f64 {
    norm(cross(line.direction, sub(point, line.point)))
}

/// Where two intersecting axes meet.
fn meeting_point(a: &Line, b: &Line) -> Vector {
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
}

impl Class {
    fn describe(self, lines: &[Line; 6]) -> String {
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
        }
    }
}

/// The class of six joints, if they have one.
pub fn classify(lines: &[Line; 6]) -> Option<Class> {
    use Relation::{Intersecting, Parallel};
    let rel = |i: usize, j: usize| relation(&lines[i], &lines[j]);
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
        && distance_to_line(&lines[5], meeting_point(&lines[3], &lines[4])) <= TOLERANCE;
    if !wrist || !revolute(0..2) {
        return None;
    }
    if rel(0, 1) == Intersecting {
        let centre = meeting_point(&lines[0], &lines[1]);
        let third_moves_the_wrist =
            !lines[2].revolute || distance_to_line(&lines[2], centre) > TOLERANCE;
        return third_moves_the_wrist.then_some(Class::SphericalWristIntersecting);
    }
    (lines[2].revolute && rel(1, 2) == Parallel && rel(0, 1) != Parallel)
        .then_some(Class::SphericalWristParallel)
}

/// The joints' lines with the struct's fields at `parameters`; `None` for a
/// helical joint (no closed form here).
fn lines_of(chain: &Chain, parameters: &[f64]) -> Option<Vec<Line>> {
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
fn holding(lines: &[Line], held: usize, value: f64) -> [Line; 6] {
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

/// The relations the classes look at, as `1-2 intersecting, ...`.
fn relations_found(lines: &[Line; 6]) -> String {
    [(0, 1), (1, 2), (2, 3), (3, 4), (4, 5), (3, 5), (1, 3)]
        .iter()
        .map(|&(i, j)| {
            format!(
                "{}-{} {}",
                i + 1,
                j + 1,
                relation(&lines[i], &lines[j]).word()
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

const CLASSES_NEEDED: &str = "axes 2, 3, 4 parallel and 5, 6 intersecting (three parallel, the UR \
     family), or axes 4, 5, 6 meeting in one point after axes 1, 2 intersecting or 2, 3 parallel \
     (spherical wrist)";

/// Field values to classify a chain with parameters at: two unrelated sets.
fn parameter_samples(chain: &Chain) -> [Vec<f64>; 2] {
    let count = chain.parameters.len();
    [
        (0..count).map(|i| 0.41 + 0.137 * i as f64).collect(),
        (0..count).map(|i| 0.93 + 0.071 * i as f64).collect(),
    ]
}

/// The chain's class with the `held` joints held, or the message saying why
/// there is none (without the key).
pub fn classify_chain(chain: &Chain, held: Option<usize>) -> Result<(Class, [Line; 6]), String> {
    let mut found: Option<(Class, [Line; 6])> = None;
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
            let class = classify(&lines);
            match (class, &found) {
                (None, _) => {
                    return Err(format!(
                        "`analytic_ik` found no closed form for these axes{held_note}: {}; it needs {CLASSES_NEEDED}",
                        relations_found(&lines)
                    ));
                }
                (Some(class), Some((first, _))) if class != *first => {
                    return Err(format!(
                        "`analytic_ik`: the axis relations{held_note} change with the held joint \
                         or the struct's fields ({} at first, {} later); it needs one class throughout",
                        first.describe(&lines),
                        class.describe(&lines)
                    ));
                }
                (Some(class), None) => found = Some((class, lines)),
                (Some(_), Some(_)) => {}
            }
        }
    }
    Ok(found.expect("at least one sample"))
}

fn joint_label(chain: &Chain, index: usize) -> String {
    match &chain.joints[index].name {
        Some(name) => format!("{} (`{name}`)", index + 1),
        None => format!("{}", index + 1),
    }
}

/// The singular conditions of the class, in words and, where the class
/// fixes them, in joint angles (at the first parameter sample).
pub fn singular_conditions(class: Class, lines: &[Line; 6]) -> Vec<String> {
    let angles = |roots: Vec<f64>| {
        roots
            .iter()
            .map(|r| format!("{:.6}", r + 0.0)) // no "-0.000000"
            .collect::<Vec<_>>()
            .join(" or ")
    };
    // θ with d · rotate(k, θ, p) = ±1: a unit vector turned onto ±d.
    let aligned = |k: Vector, p: Vector, d: Vector| {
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
    };
    // θ3 where the point p of the link after joint 3 and the point c are
    // farthest and nearest (a double root of the distance subproblem).
    let stretched = |p: Vector, c: Vector| {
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
    };
    match class {
        Class::ThreeParallel => {
            let wrist = aligned(lines[4].direction, lines[5].direction, lines[1].direction);
            let elbow = stretched(lines[3].point, lines[1].point);
            let centre = meeting_point(&lines[4], &lines[5]);
            vec![
                format!("wrist: axis 6 parallel to axes 2-4, θ5 = {}", angles(wrist)),
                format!(
                    "elbow: axes 2, 3, 4 in one plane (arm stretched or folded), θ3 = {}",
                    angles(elbow)
                ),
                format!(
                    "shoulder: the point where axes 5 and 6 meet at distance {:.6} m from axis 1, \
                     its least (the offset along the parallel axes)",
                    dot(lines[1].direction, sub(centre, lines[0].point)).abs()
                ),
            ]
        }
        Class::SphericalWristIntersecting | Class::SphericalWristParallel => {
            let wrist = aligned(lines[4].direction, lines[5].direction, lines[3].direction);
            let centre = meeting_point(&lines[3], &lines[4]);
            let shoulder_point = if class == Class::SphericalWristIntersecting {
                meeting_point(&lines[0], &lines[1])
            } else {
                lines[1].point
            };
            let elbow = if lines[2].revolute {
                format!(
                    "elbow: the wrist centre, axis 3 and {} in one plane (arm stretched or folded), θ3 = {}",
                    if class == Class::SphericalWristIntersecting {
                        "the shoulder point"
                    } else {
                        "axis 2"
                    },
                    angles(stretched(centre, shoulder_point))
                )
            } else {
                let slide = lines[2].direction;
                let line = Line {
                    revolute: false,
                    direction: slide,
                    point: centre,
                };
                if distance_to_line(&line, shoulder_point) <= TOLERANCE {
                    format!(
                        "elbow: the wrist centre at the shoulder point, θ3 = {:.6} m",
                        dot(slide, sub(shoulder_point, centre))
                    )
                } else {
                    "elbow: none (the slide never takes the wrist centre to the shoulder point)"
                        .to_string()
                }
            };
            let shoulder = if class == Class::SphericalWristIntersecting {
                "shoulder: the wrist centre on axis 1".to_string()
            } else {
                format!(
                    "shoulder: the wrist centre at distance {:.6} m from axis 1",
                    dot(lines[1].direction, sub(centre, lines[0].point)).abs()
                )
            };
            vec![
                format!("wrist: axes 4 and 6 aligned, θ5 = {}", angles(wrist)),
                elbow,
                shoulder,
            ]
        }
    }
}

/// The `impl AnalyticIk<N>` of a validated chain, or the error at the
/// `analytic_ik` key (or at a `free` name).
///
/// # Errors
/// The chain has no supported class, or `free` names the wrong joints.
pub fn expand(
    target: &Target,
    chain: &Chain,
    request: &RawAnalyticIk,
) -> Result<TokenStream, syn::Error> {
    let mut held = Vec::new();
    for name in &request.free {
        let found = chain
            .joints
            .iter()
            .position(|j| j.name.as_deref() == Some(name.value().as_str()));
        match found {
            Some(index) => held.push(index),
            None => {
                let names: Vec<&str> = chain
                    .joints
                    .iter()
                    .filter_map(|j| j.name.as_deref())
                    .collect();
                let listed = if names.is_empty() {
                    "the joints have no names".to_string()
                } else {
                    format!("the joints are {}", attr::list(&names, ", "))
                };
                return Err(syn::Error::new(
                    name.span(),
                    format!("no joint named `{}`; {listed}", name.value()),
                ));
            }
        }
    }
    let dof = chain.dof();
    if dof != 6 + held.len() || held.len() > 1 {
        let message = match (dof, held.len()) {
            (7, 0) => "`analytic_ik` solves 6 joints and this chain has 7: name the joint to hold with `free = [\"..\"]`".to_string(),
            (6, _) => "`analytic_ik` of a 6-joint chain holds no joint: remove `free`".to_string(),
            _ => format!(
                "`analytic_ik` solves 6-joint chains and 7-joint ones with one `free` joint; this chain has {dof} joints and {} free",
                held.len()
            ),
        };
        return Err(syn::Error::new(request.key.span(), message));
    }
    let (class, lines) = classify_chain(chain, held.first().copied())
        .map_err(|message| syn::Error::new(request.key.span(), message))?;
    Ok(emit(target, chain, class, &lines, held.first().copied()))
}

fn vector_tokens(value: [TokenStream; 3]) -> TokenStream {
    let [x, y, z] = value;
    quote!(sg::Vector3::new(#x, #y, #z))
}

fn emit(
    target: &Target,
    chain: &Chain,
    class: Class,
    lines: &[Line; 6],
    held: Option<usize>,
) -> TokenStream {
    let scalar = scalar_type(chain.scalar);
    let dof = Literal::usize_unsuffixed(chain.dof());
    let ident = target.ident;
    let (impl_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let constant = |value: f64| term_tokens(chain, &crate::model::Term::Const(value));
    let joints = chain.joints.iter().map(|joint| match &joint.motion {
        Motion::Revolute { axis, point } => {
            let axis = vector_tokens(axis.map(constant));
            let point = vector_tokens(point.clone().map(|t| term_tokens(chain, &t)));
            quote!(sg::Joint::revolute(#axis, #point))
        }
        Motion::Prismatic { direction } => {
            let direction = vector_tokens(direction.map(constant));
            quote!(sg::Joint::prismatic(#direction))
        }
        Motion::Helical { .. } => unreachable!("classification rejects helical joints"),
    });
    let rotation = chain
        .home_pose
        .rotation
        .iter()
        .flatten()
        .map(|v| constant(*v));
    let translation = vector_tokens(
        chain
            .home_pose
            .translation
            .clone()
            .map(|t| term_tokens(chain, &t)),
    );
    // The class constants computed at run time (a chain with fields, or
    // with a held joint).
    let constants = |joints: TokenStream, home: TokenStream| match class {
        Class::ThreeParallel => quote!(sg::ThreeParallelConstants::new(&#joints, &#home)),
        Class::SphericalWristIntersecting => quote!(sg::SphericalWristConstants::new(
            &#joints,
            &#home,
            sg::Shoulder::Intersecting
        )),
        Class::SphericalWristParallel => quote!(sg::SphericalWristConstants::new(
            &#joints,
            &#home,
            sg::Shoulder::ParallelElbow
        )),
    };
    let screws = quote! {
        let joints = [#(#joints),*];
        let home_pose = sg::Se3::from_parts(sg::Matrix3::new(#(#rotation),*), #translation);
    };
    let body = match held {
        // A chain of numbers: the class constants as literals.
        None if chain.parameters.is_empty() => {
            let writer = literal::Writer {
                constant: &constant,
            };
            let home_translation = chain.home_pose.translation.clone().map(|t| t.evaluate(&[]));
            let constants = match class {
                Class::ThreeParallel => literal::three_parallel(
                    &writer,
                    lines,
                    &chain.home_pose.rotation,
                    home_translation,
                ),
                Class::SphericalWristIntersecting | Class::SphericalWristParallel => {
                    literal::spherical_wrist(
                        &writer,
                        lines,
                        &chain.home_pose.rotation,
                        home_translation,
                        class == Class::SphericalWristIntersecting,
                    )
                }
            };
            quote! {
                ::core::assert!(free.is_empty(), "this chain has no free joint");
                let constants = #constants;
                constants.solve(target)
            }
        }
        None => {
            let constants = constants(quote!(joints), quote!(home_pose));
            quote! {
                ::core::assert!(free.is_empty(), "this chain has no free joint");
                #screws
                #constants.solve(target)
            }
        }
        Some(index) => {
            let revolute = matches!(chain.joints[index].motion, Motion::Revolute { .. });
            let index = Literal::usize_unsuffixed(index);
            let constants = constants(quote!(reduced), quote!(reduced_home));
            quote! {
                ::core::assert!(free.len() == 1, "one value for the free joint");
                #screws
                // The six other joints, those after the held one moved by its motion.
                let (reduced, reduced_home) = sg::holding_joint(&joints, &home_pose, #index, free[0]);
                #constants.solve_holding(target, ::core::option::Option::Some(sg::HeldJoint::new(#index, free[0], #revolute)))
            }
        }
    };
    let mut doc =
        format!(
        " Closed-form inverse kinematics generated by screwgen. Class{}: {}; up to 8 solutions. \
         Classified at compile time (parallel and intersecting within {TOLERANCE:e}); {}.",
        held.map_or_else(String::new, |i| format!(" with joint {} held", joint_label(chain, i))),
        class.describe(lines),
        if held.is_none() && chain.parameters.is_empty() {
            "the class constants computed at compile time, written below as literals, \
             and solved by the class's straight-line kernel"
        } else {
            "the class constants computed at run time (from the struct's fields or the held \
             joint's value), then solved by the class's straight-line kernel"
        }
    );
    doc.push_str(" Singular where:");
    for condition in singular_conditions(class, lines) {
        // The values hold for the constants; with fields they would be those
        // of the sample values the chain was classified at: words only.
        let condition = match condition.split_once(", θ") {
            Some((words, _)) if !chain.parameters.is_empty() => words.to_string(),
            _ => condition,
        };
        let condition = match condition.split_once(" at distance ") {
            Some((words, _)) if !chain.parameters.is_empty() => {
                format!("{words} at its offset from axis 1")
            }
            _ => condition,
        };
        doc.push_str(&format!(" {condition};"));
    }
    if held.is_some() {
        doc.push_str(
            " (joints numbered in the 6-joint chain left by the held one, values at the held joint = 0)",
        );
    }
    quote! {
        #[doc = #doc]
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        #[automatically_derived]
        impl #impl_generics sg::AnalyticIk<#dof> for #ident #type_generics #where_clause {
            #[inline]
            fn analytic_ik(&self, target: &sg::Se3<#scalar>, free: &[#scalar]) -> sg::IkSolutions<#scalar, #dof> {
                #body
            }
        }
    }
}

/// The stub `impl AnalyticIk` of a chain that failed, when it asked for one
/// (so that its uses type-check and only the real errors show).
pub(crate) fn stub(
    raw: &crate::parse::RawChain,
    target: &Target,
    scalar: ScalarType,
    dof: Option<usize>,
) -> TokenStream {
    if raw.analytic_ik.is_none() {
        return TokenStream::new();
    }
    let ident = target.ident;
    let (generics, dof) = crate::fallback::stub_generics(target, dof);
    let (impl_generics, _, _) = generics.split_for_impl();
    let (_, type_generics, where_clause) = target.generics.split_for_impl();
    let scalar = scalar_type(scalar);
    quote! {
        #[automatically_derived]
        impl #impl_generics ::screwgen::__private::AnalyticIk<#dof> for #ident #type_generics #where_clause {
            fn analytic_ik(
                &self,
                _: &::screwgen::__private::Se3<#scalar>,
                _: &[#scalar],
            ) -> ::screwgen::__private::IkSolutions<#scalar, #dof> {
                ::core::unreachable!()
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn revolute(direction: Vector, point: Vector) -> Line {
        Line {
            revolute: true,
            direction,
            point,
        }
    }

    fn urdf_chain(file: &str, base: &str, tip: &str) -> Chain {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../robots/urdf")
            .join(file);
        let text = std::fs::read_to_string(path).expect("the catalog's URDF");
        let format = crate::source::Format::Urdf {
            base: base.into(),
            tip: tip.into(),
        };
        crate::source::chain_from_text(&text, &format, crate::validate::Settings::default())
            .unwrap_or_else(|_| panic!("{file} reads"))
    }

    #[test]
    fn the_catalogs_urdfs_classify() {
        let ur5 = urdf_chain("ur5.urdf", "base_link", "tool0");
        assert_eq!(classify_chain(&ur5, None).unwrap().0, Class::ThreeParallel);
        let iiwa = urdf_chain("iiwa14.urdf", "iiwa_link_0", "iiwa_link_ee");
        assert_eq!(
            classify_chain(&iiwa, Some(2)).unwrap().0,
            Class::SphericalWristIntersecting
        );
        // Holding joint 1 leaves 2-3 meeting and the spherical wrist 5-6-7.
        assert_eq!(
            classify_chain(&iiwa, Some(0)).unwrap().0,
            Class::SphericalWristIntersecting
        );
    }

    /// The Panda has no spherical wrist (axis 7 is 88 mm off axes 5 and 6) and
    /// no three parallel axes: no joint held leaves a closed-form class.
    #[test]
    fn no_panda_joint_held_gives_a_closed_form() {
        let panda = urdf_chain("panda.urdf", "panda_link0", "panda_link8");
        assert_eq!(panda.dof(), 7);
        for held in 0..7 {
            let message = classify_chain(&panda, Some(held)).unwrap_err();
            assert!(
                message.contains("found no closed form"),
                "{held}: {message}"
            );
        }
    }

    /// Classification and emission of a 6-joint arm take well under the
    /// 10 ms budget (printed; asserted against a loose 100 ms for a loaded
    /// machine and an unoptimized test build).
    #[test]
    fn classification_and_emission_are_fast() {
        let ur5 = urdf_chain("ur5.urdf", "base_link", "tool0");
        let ident: syn::Ident = syn::parse_quote!(Ur5);
        let generics = syn::Generics::default();
        let target = Target {
            ident: &ident,
            generics: &generics,
        };
        let request = RawAnalyticIk {
            key: syn::parse_quote!(analytic_ik),
            free: Vec::new(),
        };
        let runs = 100;
        let start = std::time::Instant::now();
        for _ in 0..runs {
            let tokens = expand(&target, &ur5, &request).unwrap();
            assert!(!tokens.is_empty());
        }
        let each = start.elapsed() / runs;
        println!("classification and emission of the UR5: {each:?} a run");
        assert!(each < std::time::Duration::from_millis(100), "{each:?}");
    }

    #[test]
    fn the_ur5_singular_conditions_are_its_known_ones() {
        let ur5 = urdf_chain("ur5.urdf", "base_link", "tool0");
        let (class, lines) = classify_chain(&ur5, None).unwrap();
        let conditions = singular_conditions(class, &lines);
        assert!(
            conditions[0].contains("θ5 = 0.000000 or 3.141593"),
            "{}",
            conditions[0]
        );
        assert!(
            conditions[1].contains("θ3 = 0.000000 or 3.141593"),
            "{}",
            conditions[1]
        );
        // The shoulder offset d4 = 0.10915 m (wrist 1 to the base axis).
        assert!(conditions[2].contains("0.109150 m"), "{}", conditions[2]);
    }

    #[test]
    fn relations_of_axes() {
        let z = revolute([0.0, 0.0, 1.0], [0.0; 3]);
        assert_eq!(
            relation(&z, &revolute([0.0, 0.0, -1.0], [1.0, 0.0, 0.0])),
            Relation::Parallel
        );
        assert_eq!(
            relation(&z, &revolute([0.0, 1.0, 0.0], [0.0, 0.0, 0.5])),
            Relation::Intersecting
        );
        assert_eq!(
            relation(&z, &revolute([0.0, 1.0, 0.0], [0.1, 0.0, 0.5])),
            Relation::Neither
        );
    }
}

/// The class constants of a chain of numbers, computed here in f64 (the
/// same formulas as the runtime's `ThreeParallelConstants::new` and
/// `SphericalWristConstants::new`, which chains with fields or a held joint
/// run instead) and written as literals, so that the generated
/// `analytic_ik` holds only the chain's own numbers and the runtime kernel
/// folds them. Residues below 1e-15 of a derived constant are written as 0.
mod literal {
    use proc_macro2::TokenStream;
    use quote::quote;

    use super::{add, cross, dot, meeting_point, norm, scaled, sub, Line, Vector};

    /// Rows of a 3 × 3 matrix.
    pub type Matrix = [[f64; 3]; 3];

    fn apply(m: &Matrix, v: Vector) -> Vector {
        [dot(m[0], v), dot(m[1], v), dot(m[2], v)]
    }

    fn transposed(m: &Matrix) -> Matrix {
        core::array::from_fn(|r| core::array::from_fn(|c| m[c][r]))
    }

    const IDENTITY: Matrix = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

    /// Writes f64 values as tokens of the chain's scalar.
    pub struct Writer<'a> {
        pub constant: &'a dyn Fn(f64) -> TokenStream,
    }

    impl Writer<'_> {
        fn scalar(&self, value: f64) -> TokenStream {
            let value = if value.abs() < 1e-15 { 0.0 } else { value };
            (self.constant)(value + 0.0)
        }

        fn vector(&self, v: Vector) -> TokenStream {
            let [x, y, z] = v.map(|c| self.scalar(c));
            quote!(sg::Vector3::new(#x, #y, #z))
        }

        /// `Turned::of`: v turned by ±θ about `axis`, mapped by `map`, plus `offset`.
        fn turned(
            &self,
            axis: Vector,
            v: Vector,
            sign: f64,
            map: &Matrix,
            offset: Vector,
        ) -> TokenStream {
            self.turned_across(axis, v, sign, map, offset, None)
        }

        /// `Turned::of`, then `Turned::across` the unit `across` if given.
        fn turned_across(
            &self,
            axis: Vector,
            v: Vector,
            sign: f64,
            map: &Matrix,
            offset: Vector,
            across: Option<Vector>,
        ) -> TokenStream {
            let project = |u: Vector| match across {
                Some(a) => sub(u, scaled(a, dot(a, u))),
                None => u,
            };
            let along = scaled(axis, dot(axis, v));
            let fixed = self.vector(project(add(apply(map, along), offset)));
            let cosine = self.vector(project(apply(map, sub(v, along))));
            let sine = self.vector(project(scaled(apply(map, cross(axis, v)), sign)));
            quote!(sg::Turned { fixed: #fixed, cosine: #cosine, sine: #sine })
        }

        fn height(&self, axis: Vector, p: Vector, direction: Vector) -> TokenStream {
            let perpendicular = sub(p, scaled(axis, dot(axis, p)));
            let (cos, sin) = (
                dot(direction, perpendicular),
                dot(direction, cross(axis, perpendicular)),
            );
            let [cosine, sine, fixed, length, amplitude, centre] = [
                cos,
                sin,
                dot(direction, sub(p, perpendicular)),
                norm(p),
                cos.hypot(sin),
                sin.atan2(cos),
            ]
            .map(|v| self.scalar(v));
            quote!(sg::HeightConstants { cosine: #cosine, sine: #sine, fixed: #fixed, length: #length, amplitude: #amplitude, centre: #centre })
        }

        fn distance(&self, axis: Vector, p: Vector, q: Vector) -> TokenStream {
            let p_perp = sub(p, scaled(axis, dot(axis, p)));
            let q_perp = sub(q, scaled(axis, dot(axis, q)));
            let along = dot(axis, sub(p, q));
            let (p_radius, q_radius) = (norm(p_perp), norm(q_perp));
            let (y, x) = (dot(axis, cross(p_perp, q_perp)), dot(p_perp, q_perp));
            let length = (x * x + y * y).sqrt();
            let (sin, cos) = if length > 0.0 {
                (y / length, x / length)
            } else {
                (0.0, 1.0)
            };
            let [length, radii, squares, centre, centre_sin, centre_cos] = [
                norm(p).max(norm(q)),
                p_radius * q_radius,
                p_radius * p_radius + q_radius * q_radius + along * along,
                y.atan2(x),
                sin,
                cos,
            ]
            .map(|v| self.scalar(v));
            quote!(sg::DistanceConstants { length: #length, radii: #radii, squares: #squares, centre: #centre, centre_sin: #centre_sin, centre_cos: #centre_cos })
        }

        fn shoulder(&self, first: &Line, direction: Vector, point: Vector) -> TokenStream {
            let tilt = dot(direction, first.direction);
            let axis = self.vector(first.direction);
            let q = self.vector(first.point);
            let cosine = self.vector(sub(direction, scaled(first.direction, tilt)));
            let sine = self.vector(cross(direction, first.direction));
            let height = self.scalar(dot(direction, sub(point, first.point)));
            let tilt = self.scalar(tilt);
            quote!(sg::ShoulderConstants { axis: #axis, point: #q, cosine: #cosine, sine: #sine, tilt: #tilt, height: #height })
        }
    }

    /// The runtime's probe ⊥ a unit axis.
    fn perpendicular_to(axis: Vector) -> Vector {
        let [x, y, z] = axis.map(f64::abs);
        let other = if x <= y && x <= z {
            [1.0, 0.0, 0.0]
        } else if y <= z {
            [0.0, 1.0, 0.0]
        } else {
            [0.0, 0.0, 1.0]
        };
        let v = cross(axis, other);
        scaled(v, 1.0 / norm(v))
    }

    /// `sg::ThreeParallelConstants { .. }` of the lines and home pose.
    pub fn three_parallel(
        w: &Writer,
        lines: &[Line; 6],
        rotation: &Matrix,
        translation: Vector,
    ) -> TokenStream {
        let [l1, l2, l3, l4, l5, l6] = lines;
        let direction = l2.direction;
        let to_tool = transposed(rotation);
        let wrist_point = meeting_point(l5, l6);
        let probe = perpendicular_to(direction);
        let shoulder = w.shoulder(l1, direction, wrist_point);
        let tool_wrist_point = w.vector(apply(&to_tool, sub(wrist_point, translation)));
        let tool_last_axis = w.vector(apply(&to_tool, l6.direction));
        let lifted = w.turned(l1.direction, direction, 1.0, &IDENTITY, [0.0; 3]);
        let wrist = w.height(l5.direction, l6.direction, direction);
        let tool_back_direction = w.turned(l5.direction, direction, -1.0, &to_tool, [0.0; 3]);
        let probe_tokens = w.vector(probe);
        let tool_back_probe = w.turned(l5.direction, probe, -1.0, &to_tool, [0.0; 3]);
        let tool_last_point = w.vector(apply(&to_tool, sub(l6.point, translation)));
        let tool_back_elbow = w.turned(
            l5.direction,
            sub(l4.point, l5.point),
            -1.0,
            &to_tool,
            apply(&to_tool, sub(l5.point, l6.point)),
        );
        let first_to_second = w.vector(sub(l1.point, l2.point));
        let elbow = w.distance(
            l3.direction,
            sub(l4.point, l3.point),
            sub(l2.point, l3.point),
        );
        let moved = w.turned(
            l3.direction,
            sub(l4.point, l3.point),
            1.0,
            &IDENTITY,
            sub(l3.point, l2.point),
        );
        let direction_tokens = w.vector(direction);
        let sign3 = w.scalar(dot(direction, l3.direction).signum());
        let sign4 = w.scalar(dot(direction, l4.direction).signum());
        quote! {
            sg::ThreeParallelConstants {
                shoulder: #shoulder,
                tool_wrist_point: #tool_wrist_point,
                tool_last_axis: #tool_last_axis,
                lifted: #lifted,
                wrist: #wrist,
                tool_back_direction: #tool_back_direction,
                probe: #probe_tokens,
                tool_back_probe: #tool_back_probe,
                tool_last_point: #tool_last_point,
                tool_back_elbow: #tool_back_elbow,
                first_to_second: #first_to_second,
                elbow: #elbow,
                moved: #moved,
                direction: #direction_tokens,
                sign3: #sign3,
                sign4: #sign4,
            }
        }
    }

    /// `sg::SphericalWristConstants { .. }` of the lines and home pose.
    pub fn spherical_wrist(
        w: &Writer,
        lines: &[Line; 6],
        rotation: &Matrix,
        translation: Vector,
        intersecting: bool,
    ) -> TokenStream {
        let [l1, l2, l3, l4, l5, l6] = lines;
        let to_tool = transposed(rotation);
        let wrist_point = meeting_point(l4, l5);
        let (shoulder_point, shoulder) = if intersecting {
            (meeting_point(l1, l2), quote!(::core::option::Option::None))
        } else {
            let shoulder = w.shoulder(l1, l2.direction, wrist_point);
            (l2.point, quote!(::core::option::Option::Some(#shoulder)))
        };
        let elbow = if l3.revolute {
            let distance = w.distance(
                l3.direction,
                sub(wrist_point, l3.point),
                sub(shoulder_point, l3.point),
            );
            let moved = w.turned(
                l3.direction,
                sub(wrist_point, l3.point),
                1.0,
                &IDENTITY,
                sub(l3.point, shoulder_point),
            );
            quote!(sg::ElbowConstants::Revolute { distance: #distance, moved: #moved })
        } else {
            let offset = sub(wrist_point, shoulder_point);
            let direction = w.vector(l3.direction);
            let half_b = w.scalar(dot(l3.direction, offset));
            let offset_squared = w.scalar(dot(offset, offset));
            let offset = w.vector(offset);
            quote!(sg::ElbowConstants::Prismatic { direction: #direction, offset: #offset, half_b: #half_b, offset_squared: #offset_squared })
        };
        let axes = lines.iter().map(|l| w.vector(l.direction));
        let revolute3 = l3.revolute;
        let tool_wrist_point = w.vector(apply(&to_tool, sub(wrist_point, translation)));
        let shoulder_point = w.vector(shoulder_point);
        let tool_last_axis = w.vector(apply(&to_tool, l6.direction));
        let wrist = w.height(l5.direction, l6.direction, l4.direction);
        let fifth_last = w.turned_across(
            l5.direction,
            l6.direction,
            1.0,
            &IDENTITY,
            [0.0; 3],
            Some(l4.direction),
        );
        let symmetric = dot(l5.direction, l4.direction).abs() < 1e-12
            && dot(l5.direction, l6.direction).abs() < 1e-12;
        let tool_back_fourth = w.turned_across(
            l5.direction,
            l4.direction,
            -1.0,
            &to_tool,
            [0.0; 3],
            Some(apply(&to_tool, l6.direction)),
        );
        quote! {
            sg::SphericalWristConstants {
                axes: [#(#axes),*],
                revolute3: #revolute3,
                tool_wrist_point: #tool_wrist_point,
                shoulder_point: #shoulder_point,
                shoulder: #shoulder,
                elbow: #elbow,
                tool_last_axis: #tool_last_axis,
                wrist: #wrist,
                fifth_last: #fifth_last,
                symmetric: #symmetric,
                tool_back_fourth: #tool_back_fourth,
            }
        }
    }
}
