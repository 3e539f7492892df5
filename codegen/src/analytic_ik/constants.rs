//! The class constants of a chain of numbers, computed here in f64 (the
//! same formulas as the runtime's `ThreeParallelConstants::new` and
//! `SphericalWristConstants::new`, which chains with fields or a held joint
//! run instead) and written as literals, so that the generated
//! `analytic_ik` holds only the chain's own numbers and the runtime kernel
//! folds them. Residues below 1e-15 of a derived constant are written as 0.

use proc_macro2::TokenStream;
use quote::quote;

use super::classify::{add, cross, dot, meeting_point, norm, scaled, sub, Line, Vector};

/// Rows of a 3 × 3 matrix.
pub type Matrix = [[f64; 3]; 3];

fn apply(m: &Matrix, v: Vector) -> Vector {
    [dot(m[0], v), dot(m[1], v), dot(m[2], v)]
}

fn transposed(m: &Matrix) -> Matrix {
    core::array::from_fn(|r| core::array::from_fn(|c| m[c][r]))
}

const IDENTITY: Matrix = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// A line in the tool frame of the home pose (R0, p0): direction R0ᵀ d,
/// point R0ᵀ (p − p0) (a prismatic joint's point is unused).
pub fn to_tool_frame(line: &Line, rotation: &Matrix, translation: Vector) -> Line {
    let to_tool = transposed(rotation);
    Line {
        direction: apply(&to_tool, line.direction),
        point: if line.revolute {
            apply(&to_tool, sub(line.point, translation))
        } else {
            line.point
        },
        ..*line
    }
}

/// The six lines read from the tool and their home pose (the runtime's
/// `reversed_chain`, in f64): joint k is line 7 − k in the tool frame with
/// its direction negated, and the home pose is g0⁻¹ = (R0ᵀ, −R0ᵀ p0).
pub fn tool_reversed(
    lines: &[Line; 6],
    rotation: &Matrix,
    translation: Vector,
) -> ([Line; 6], Matrix, Vector) {
    let to_tool = transposed(rotation);
    let reversed = core::array::from_fn(|k| {
        let line = to_tool_frame(&lines[5 - k], rotation, translation);
        Line {
            direction: scaled(line.direction, -1.0),
            ..line
        }
    });
    let origin = scaled(apply(&to_tool, translation), -1.0);
    (reversed, to_tool, origin)
}

/// A derived constant with its residue below 1e-15 written as 0 (and no −0).
pub fn snapped(value: f64) -> f64 {
    if value.abs() < 1e-15 {
        0.0
    } else {
        value + 0.0
    }
}

/// Writes f64 values as tokens of the chain's scalar: literals ([`snapped`]
/// by the caller), or, for a held joint, expressions of its value. The
/// constants' functions below call `constant` once per scalar, in the same
/// order for every chain of a class and shape.
pub struct Writer<'a> {
    pub constant: &'a dyn Fn(f64) -> TokenStream,
}

impl Writer<'_> {
    fn scalar(&self, value: f64) -> TokenStream {
        (self.constant)(value)
    }

    fn vector(&self, v: Vector) -> TokenStream {
        let [x, y, z] = v.map(|c| self.scalar(c));
        quote!(sg::Vector3::new(#x, #y, #z))
    }

    /// `Turned::of`: v turned by ±θ about `axis`, mapped by `map`, plus
    /// `offset`; then `Turned::across` the unit `across` if given.
    fn turned(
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
    let lifted = w.turned(l1.direction, direction, 1.0, &IDENTITY, [0.0; 3], None);
    let wrist = w.height(l5.direction, l6.direction, direction);
    let tool_back_direction = w.turned(l5.direction, direction, -1.0, &to_tool, [0.0; 3], None);
    let probe_tokens = w.vector(probe);
    let tool_back_probe = w.turned(l5.direction, probe, -1.0, &to_tool, [0.0; 3], None);
    let tool_last_point = w.vector(apply(&to_tool, sub(l6.point, translation)));
    let tool_back_elbow = w.turned(
        l5.direction,
        sub(l4.point, l5.point),
        -1.0,
        &to_tool,
        apply(&to_tool, sub(l5.point, l6.point)),
        None,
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
        None,
    );
    let direction_tokens = w.vector(direction);
    let sign3 = w.scalar(dot(direction, l3.direction).signum());
    let sign4 = w.scalar(dot(direction, l4.direction).signum());
    let symmetric =
        dot(l5.direction, direction).abs() < 1e-12 && dot(l5.direction, l6.direction).abs() < 1e-12;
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
            symmetric: #symmetric,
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
            None,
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
    let fifth_last = w.turned(
        l5.direction,
        l6.direction,
        1.0,
        &IDENTITY,
        [0.0; 3],
        Some(l4.direction),
    );
    let symmetric = dot(l5.direction, l4.direction).abs() < 1e-12
        && dot(l5.direction, l6.direction).abs() < 1e-12;
    let tool_back_fourth = w.turned(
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
