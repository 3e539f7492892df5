//! The numeric rules and the snapping every front end applies to the
//! numbers of a chain read from a file, so that the derive and a run-time
//! loader give the same numbers: one copy, plain `f64`.
//!
//! The rules: an axis is a unit vector ([`unit_axis`]); a rotation is
//! orthonormal with determinant +1 ([`rotation_problem`]); limits are
//! ordered ([`limits_problem`]); a body's mass is finite and ≥ 0
//! ([`mass_problem`]) and its inertia is physical ([`inertia_problem`]). The snapping, with [`DEFAULT_SNAP`]: a
//! constant within the threshold of 0 is 0 ([`snap_constant`]); an axis with
//! one component left and near ±1 is exactly that axis ([`snap_unit_vector`]);
//! the same for a rotation's entries ([`snap_rotation`]). A URDF that writes
//! π/2 as 1.57079632679 turns axes into vectors with 4.9e−12 where a 0
//! belongs; snapped, they are the axes meant, and generated code has the
//! structural zeros.

/// The default snapping threshold: numbers this close to 0 (or to ±1, see
/// [`snap_unit_vector`]) are snapped.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::{snap_constant, DEFAULT_SNAP};
///
/// assert_eq!(snap_constant(4.9e-12, DEFAULT_SNAP), 0.0);
/// ```
pub const DEFAULT_SNAP: f64 = 1e-9;

/// How far from 1 the norm of an axis may be.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::{unit_axis, UNIT_TOLERANCE};
///
/// let almost = [1.0 + UNIT_TOLERANCE / 2.0, 0.0, 0.0];
/// assert!(unit_axis("joint 1", "omega", &almost, false, None).is_ok());
/// ```
pub const UNIT_TOLERANCE: f64 = 1e-9;

/// How far from 1 the norm of an axis may be when axes are normalized:
/// enough for axes written with three significant digits (`0.707 0.707 0`
/// has norm 0.99985), far too little to hide a wrong axis.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::{unit_axis, NORMALIZE_TOLERANCE};
///
/// assert!(unit_axis("joint 1", "v", &[0.707, 0.707, 0.0], true, None).is_ok());
/// assert!(NORMALIZE_TOLERANCE < 1e-2);
/// ```
pub const NORMALIZE_TOLERANCE: f64 = 1e-3;

/// How far from orthonormal, with determinant +1, a rotation may be.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::{rotation_problem, ROTATION_TOLERANCE};
///
/// let nearly = [[1.0 + ROTATION_TOLERANCE / 4.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// assert_eq!(rotation_problem(&nearly), None);
/// ```
pub const ROTATION_TOLERANCE: f64 = 1e-9;

/// Axes and directions must be unit vectors: the exponential formulas assume
/// it, and a scaled axis would silently scale the joint's speed.
///
/// Strict by default: the norm within [`UNIT_TOLERANCE`] (1e-9) of 1, the
/// vector kept as written. With `normalize` a norm within
/// [`NORMALIZE_TOLERANCE`] (1e-3) of 1 is accepted and the vector divided by
/// it, for files written with a few significant digits; anything further
/// from 1 is still refused, as a wrong axis. `label` names the joint and
/// `key` the axis (`omega`, `v`) in the message; `option`, if given, is the
/// name of the setting that turns `normalize` on, for the message's hint.
///
/// # Errors
///
/// The message, which says how far the norm is (and, with `option`, what
/// the setting would do).
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::unit_axis;
///
/// assert_eq!(unit_axis("joint 1", "omega", &[0.0, 0.0, 1.0], false, None), Ok([0.0, 0.0, 1.0]));
/// assert_eq!(
///     unit_axis("joint 2", "v", &[0.9, 0.0, 0.0], false, None).unwrap_err(),
///     "joint 2: v must be a unit vector, found norm 0.900"
/// );
/// ```
pub fn unit_axis(
    label: &str,
    key: &str,
    vector: &[f64; 3],
    normalize: bool,
    option: Option<&str>,
) -> Result<[f64; 3], String> {
    let norm = vector.iter().map(|x| x * x).sum::<f64>().sqrt();
    let deviation = (norm - 1.0).abs();
    if deviation <= UNIT_TOLERANCE {
        return Ok(*vector);
    }
    if normalize && deviation <= NORMALIZE_TOLERANCE {
        return Ok(vector.map(|x| x / norm));
    }
    let found = if norm == 0.0 {
        "the zero vector".to_string()
    } else if deviation < 1e-3 {
        // Enough digits to see how far from 1 a nearly unit axis is.
        format!("norm {norm:.9}")
    } else {
        format!("norm {norm:.3}")
    };
    let hint = match (option, normalize, deviation <= NORMALIZE_TOLERANCE) {
        (None, _, _) | (Some(_), false, false) => String::new(),
        (Some(option), false, true) => format!(
            " (axes are not normalized by default: write more digits, or add `{option}` to \
             accept norms within {NORMALIZE_TOLERANCE:e} of 1)"
        ),
        (Some(option), true, _) => {
            format!(" (`{option}` accepts norms within {NORMALIZE_TOLERANCE:e} of 1)")
        }
    };
    Err(format!(
        "{label}: {key} must be a unit vector, found {found}{hint}"
    ))
}

/// Every number must be finite: a NaN or ∞ from a file would reach the
/// generated code as a literal that does not compile, or worse, one that
/// does. `None` when all of `values` are, else the message naming the joint
/// (`label`), the `key` and the first bad value.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::finite_problem;
///
/// assert_eq!(finite_problem("joint 1", "q", &[0.0, 1.0, 2.0]), None);
/// assert_eq!(
///     finite_problem("joint 1", "q", &[0.0, f64::INFINITY, 2.0]).unwrap(),
///     "joint 1: q must be finite, found inf"
/// );
/// ```
pub fn finite_problem(label: &str, key: &str, values: &[f64]) -> Option<String> {
    values
        .iter()
        .find(|x| !x.is_finite())
        .map(|bad| format!("{label}: {key} must be finite, found {bad}"))
}

/// A rotation must be orthonormal with determinant +1: anything else is not
/// a rigid motion, and its "inverse" would not be its transpose. `None`
/// when it is one, else what is wrong.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::rotation_problem;
///
/// let mirror = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
/// assert_eq!(
///     rotation_problem(&mirror).unwrap(),
///     "g0: rotation must have determinant +1, found -1.000 (a reflection)"
/// );
/// ```
pub fn rotation_problem(matrix: &[[f64; 3]; 3]) -> Option<String> {
    let deviation = orthonormality_deviation(matrix);
    if deviation > ROTATION_TOLERANCE {
        return Some(format!(
            "g0: rotation must be orthonormal, found max |RᵀR − I| = {deviation:.3e}"
        ));
    }
    let det = determinant(matrix);
    if det < 0.0 {
        return Some(format!(
            "g0: rotation must have determinant +1, found {det:.3} (a reflection)"
        ));
    }
    None
}

/// Limits are ordered: a joint cannot move in an empty range. `None` when
/// `lower ≤ upper`, else the message for the joint `label`.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::limits_problem;
///
/// assert_eq!(limits_problem("joint 1", -1.0, 1.0), None);
/// assert_eq!(
///     limits_problem("joint 1", 1.0, -1.0).unwrap(),
///     "joint 1: limits must be `[lower, upper]` with lower ≤ upper, found [1, -1]"
/// );
/// ```
pub fn limits_problem(label: &str, lower: f64, upper: f64) -> Option<String> {
    (lower > upper).then(|| {
        format!(
            "{label}: limits must be `[lower, upper]` with lower ≤ upper, found [{}, {}]",
            number(lower),
            number(upper)
        )
    })
}

/// `x` as a message shows it: as Rust prints it, except that very large
/// and very small magnitudes are in exponent form (`1e308`, not 309 digits).
pub(crate) fn number(x: f64) -> String {
    if x != 0.0 && x.is_finite() && !(1e-4..1e15).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// The relative tolerance of the inertia rules ([`inertia_problem`]):
/// asymmetry, a negative principal moment or a broken triangle inequality
/// smaller than this times the trace (the sum of the principal moments) is
/// rounding, not a mistake. Inertias exported from CAD with six
/// significant digits pass; a swapped or mistyped moment does not.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::{inertia_problem, INERTIA_TOLERANCE};
///
/// // A thin disc: I_xx + I_yy = I_zz exactly, written with a rounding error.
/// let disc = [[0.25, 0.0, 0.0], [0.0, 0.25, 0.0], [0.0, 0.0, 0.5 + 1e-7]];
/// assert_eq!(inertia_problem("link `disc`", 1.0, &disc), None);
/// assert!(INERTIA_TOLERANCE <= 1e-6);
/// ```
pub const INERTIA_TOLERANCE: f64 = 1e-6;

/// A joint's armature (the reflected inertia of its rotor, added to M's
/// diagonal) must be finite and not negative, like a mass: a negative one
/// can make M indefinite. `None` when it is, else the message for the
/// joint `label`. (A URDF has no armature; the derive's attribute and TOML
/// files do.)
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::armature_problem;
///
/// assert_eq!(armature_problem("joint 1", 0.02), None);
/// assert_eq!(
///     armature_problem("joint 1", -0.1).unwrap(),
///     "joint 1: armature must be finite and ≥ 0, found -0.1"
/// );
/// assert!(armature_problem("joint 1", f64::INFINITY).is_some());
/// ```
pub fn armature_problem(label: &str, armature: f64) -> Option<String> {
    (!armature.is_finite() || armature < 0.0)
        .then(|| format!("{label}: armature must be finite and ≥ 0, found {armature}"))
}

/// A body's mass must be finite and not negative (0 is a massless body).
/// `None` when it is, else the message for the body `label`.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::mass_problem;
///
/// assert_eq!(mass_problem("link `arm`: inertial", 2.5), None);
/// assert_eq!(mass_problem("link `arm`: inertial", 0.0), None);
/// assert_eq!(
///     mass_problem("link `arm`: inertial", -1.0).unwrap(),
///     "link `arm`: inertial: mass must be ≥ 0 kg, found -1"
/// );
/// assert_eq!(
///     mass_problem("link `arm`: inertial", f64::NAN).unwrap(),
///     "link `arm`: inertial: mass must be finite, found NaN"
/// );
/// ```
pub fn mass_problem(label: &str, mass: f64) -> Option<String> {
    if !mass.is_finite() {
        Some(format!("{label}: mass must be finite, found {mass}"))
    } else if mass < 0.0 {
        Some(format!("{label}: mass must be ≥ 0 kg, found {mass}"))
    } else {
        None
    }
}

/// A rotational inertia I (about the centre of mass, by rows, kg·m²) of a
/// body of `mass` must be what some rigid body has: finite, symmetric,
/// positive semi-definite, obeying the triangle inequality on its principal
/// moments I₁ ≤ I₂ ≤ I₃: I₁ + I₂ ≥ I₃ (mass is never farther from one axis
/// than from the two others together), and zero on a massless body. Each
/// within [`INERTIA_TOLERANCE`] of the trace. `None` when it is, else the
/// first thing wrong, for the body `label`. The rules do not depend on the
/// axes the inertia is written in (a rotation keeps the principal moments).
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::inertia_problem;
///
/// let rod = [[1.0 / 12.0, 0.0, 0.0], [0.0, 1.0 / 12.0, 0.0], [0.0, 0.0, 0.0]];
/// assert_eq!(inertia_problem("link `rod`: inertial", 1.0, &rod), None);
/// let broken = [[0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.3]];
/// assert_eq!(
///     inertia_problem("link `arm`: inertial", 1.0, &broken).unwrap(),
///     "link `arm`: inertial: inertia breaks the triangle inequality: its principal moments \
///      0.1 + 0.1 < 0.3 (no rigid body has them; is a moment mistyped?)"
/// );
/// let massless = [[0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]];
/// assert_eq!(
///     inertia_problem("link `arm`: inertial", 0.0, &massless).unwrap(),
///     "link `arm`: inertial: a massless body (mass 0) has no inertia, found one with \
///      principal moments [0.1, 0.1, 0.1]"
/// );
/// ```
pub fn inertia_problem(label: &str, mass: f64, inertia: &[[f64; 3]; 3]) -> Option<String> {
    if let Some(message) = finite_problem(label, "inertia", inertia.as_flattened()) {
        return Some(message);
    }
    let largest = inertia
        .as_flattened()
        .iter()
        .fold(0.0_f64, |m, x| m.max(x.abs()));
    for (i, j) in [(0, 1), (0, 2), (1, 2)] {
        let (a, b) = (inertia[i][j], inertia[j][i]);
        if (a - b).abs() > INERTIA_TOLERANCE * largest {
            let axes = ["x", "y", "z"];
            return Some(format!(
                "{label}: inertia must be symmetric, found I_{0}{1} = {a} but I_{1}{0} = {b}",
                axes[i], axes[j]
            ));
        }
    }
    let moments = principal_moments(inertia);
    let [i1, i2, i3] = moments;
    let shown = moments.map(|x| format!("{}", round_for_message(x)));
    if mass == 0.0 && largest > 0.0 {
        return Some(format!(
            "{label}: a massless body (mass 0) has no inertia, found one with principal moments \
             [{}]",
            shown.join(", ")
        ));
    }
    let scale = INERTIA_TOLERANCE * (i1.abs() + i2.abs() + i3.abs());
    if i1 < -scale {
        return Some(format!(
            "{label}: inertia must be positive semi-definite, found the principal moments [{}]",
            shown.join(", ")
        ));
    }
    if i1 + i2 < i3 - scale {
        return Some(format!(
            "{label}: inertia breaks the triangle inequality: its principal moments {} + {} < {} \
             (no rigid body has them; is a moment mistyped?)",
            shown[0], shown[1], shown[2]
        ));
    }
    None
}

/// The principal moments of a symmetric 3 × 3 inertia (its eigenvalues),
/// smallest first; only the upper triangle is read.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::principal_moments;
///
/// // Rotated by 45° about z: diag(1, 3, 2).
/// let i = [[2.0, 1.0, 0.0], [1.0, 2.0, 0.0], [0.0, 0.0, 2.0]];
/// let [a, b, c] = principal_moments(&i);
/// assert!((a - 1.0).abs() < 1e-12 && (b - 2.0).abs() < 1e-12 && (c - 3.0).abs() < 1e-12);
/// ```
pub fn principal_moments(inertia: &[[f64; 3]; 3]) -> [f64; 3] {
    // Cyclic Jacobi rotations on the symmetric matrix: a few sweeps reach
    // machine precision for 3 × 3.
    let mut a = [
        [inertia[0][0], inertia[0][1], inertia[0][2]],
        [inertia[0][1], inertia[1][1], inertia[1][2]],
        [inertia[0][2], inertia[1][2], inertia[2][2]],
    ];
    for _ in 0..32 {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        let diagonal = a[0][0].abs() + a[1][1].abs() + a[2][2].abs();
        if off <= f64::EPSILON * f64::EPSILON * diagonal || off == 0.0 {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            // The rotation in the (p, q) plane that zeroes a[p][q].
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            let mut rotated = a;
            for k in 0..3 {
                rotated[k][p] = c * a[k][p] - s * a[k][q];
                rotated[k][q] = s * a[k][p] + c * a[k][q];
            }
            let columns = rotated;
            for k in 0..3 {
                rotated[p][k] = c * columns[p][k] - s * columns[q][k];
                rotated[q][k] = s * columns[p][k] + c * columns[q][k];
            }
            a = rotated;
        }
    }
    let mut moments = [a[0][0], a[1][1], a[2][2]];
    moments.sort_by(f64::total_cmp);
    moments
}

/// `x` with at most 6 significant digits, for messages.
fn round_for_message(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let digits = 5 - x.abs().log10().floor() as i32;
    let scale = 10f64.powi(digits);
    (x * scale).round() / scale
}

/// 0 when `value` is within `snap` of 0, else `value`.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::snap_constant;
///
/// assert_eq!(snap_constant(-3e-12, 1e-9), 0.0);
/// assert_eq!(snap_constant(0.089159, 1e-9), 0.089159);
/// ```
pub fn snap_constant(value: f64, snap: f64) -> f64 {
    if value.abs() <= snap {
        0.0
    } else {
        value
    }
}

/// Components within `snap` of 0 become 0; then, if one component is left and
/// it is within `snap` of ±1, it becomes ±1. A vector with two non-zero
/// components is real geometry and keeps them as written.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::snap_unit_vector;
///
/// assert_eq!(snap_unit_vector([1e-11, -0.99999999999, 0.0], 1e-9), [0.0, -1.0, 0.0]);
/// // xArm7: real geometry, kept as written.
/// let xarm = [0.0, 0.999999999993, -3.67e-6];
/// assert_eq!(snap_unit_vector(xarm, 1e-9), xarm);
/// ```
pub fn snap_unit_vector(mut vector: [f64; 3], snap: f64) -> [f64; 3] {
    for x in &mut vector {
        *x = snap_constant(*x, snap);
    }
    let mut nonzero = (0..3).filter(|&i| vector[i] != 0.0);
    if let (Some(i), None) = (nonzero.next(), nonzero.next()) {
        if (vector[i].abs() - 1.0).abs() <= snap {
            vector[i] = vector[i].signum();
        }
    }
    vector
}

/// Entries within `snap` of 0 become 0; an entry within `snap` of ±1 becomes
/// ±1 when the rest of its row and column are zero.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::snap_rotation;
///
/// // R_x(1.57079632679): cos leaves a 4.9e-12 residue.
/// let (s, c) = 1.57079632679f64.sin_cos();
/// let r = [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]];
/// assert_eq!(snap_rotation(r, 1e-9), [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]);
/// assert_eq!(snap_rotation(r, 0.0), r);
/// ```
pub fn snap_rotation(mut matrix: [[f64; 3]; 3], snap: f64) -> [[f64; 3]; 3] {
    for row in &mut matrix {
        for x in row.iter_mut() {
            *x = snap_constant(*x, snap);
        }
    }
    let snapped = matrix;
    for i in 0..3 {
        for j in 0..3 {
            let alone = (0..3)
                .all(|k| (k == j || snapped[i][k] == 0.0) && (k == i || snapped[k][j] == 0.0));
            if alone && (snapped[i][j].abs() - 1.0).abs() <= snap {
                matrix[i][j] = snapped[i][j].signum();
            }
        }
    }
    matrix
}

fn orthonormality_deviation(m: &[[f64; 3]; 3]) -> f64 {
    let mut worst: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            let dot: f64 = (0..3).map(|k| m[k][i] * m[k][j]).sum();
            let expected = if i == j { 1.0 } else { 0.0 };
            worst = worst.max((dot - expected).abs());
        }
    }
    worst
}

fn determinant(m: &[[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// How messages name joint `index` (from 0): `joint 2` or ``joint 2 (`elbow`)``.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::joint_label;
///
/// assert_eq!(joint_label(1, Some("elbow")), "joint 2 (`elbow`)");
/// assert_eq!(joint_label(0, None), "joint 1");
/// ```
pub fn joint_label(index: usize, name: Option<&str>) -> String {
    match name {
        Some(name) => format!("joint {} (`{name}`)", index + 1),
        None => format!("joint {}", index + 1),
    }
}

/// The longest name (in bytes) a suggestion is looked for, or suggested:
/// the edit distance costs the product of the two lengths, and a name
/// longer than this is no typo of a name a person wrote.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::{suggest, SUGGEST_MAX_LEN};
///
/// let long = "x".repeat(SUGGEST_MAX_LEN + 1);
/// assert_eq!(suggest(&long, &[&long[1..]]), None);
/// ```
pub const SUGGEST_MAX_LEN: usize = 128;

/// The closest of `candidates` to `found`, if it is close enough to be a
/// typo (Damerau–Levenshtein distance at most a third of the length).
/// Names longer than [`SUGGEST_MAX_LEN`] get no suggestion and are none;
/// the time is at most proportional to the number of candidates.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::suggest;
///
/// assert_eq!(suggest("bsae", &["base", "tool"]), Some("base"));
/// assert_eq!(suggest("elbow", &["base", "tool"]), None);
/// ```
pub fn suggest<'a>(found: &str, candidates: &[&'a str]) -> Option<&'a str> {
    let mut unlimited = usize::MAX;
    suggest_within(found, candidates, &mut unlimited)
}

/// [`suggest`], doing at most `budget` edit-distance cells of work (taken
/// off `budget`); `None` when the work would exceed it.
pub(crate) fn suggest_within<'a>(
    found: &str,
    candidates: &[&'a str],
    budget: &mut usize,
) -> Option<&'a str> {
    if found.len() > SUGGEST_MAX_LEN || *budget == 0 {
        return None;
    }
    let found_chars = found.chars().count();
    let threshold = |candidate: &str| (candidate.len().max(found.len()) / 3).max(1);
    // The distance is at least the difference of the lengths in characters.
    let close: Vec<&'a str> = candidates
        .iter()
        .copied()
        .filter(|candidate| {
            candidate.len() <= SUGGEST_MAX_LEN
                && candidate.chars().count().abs_diff(found_chars) <= threshold(candidate)
        })
        .collect();
    let cost: usize = close
        .iter()
        .map(|candidate| (candidate.len() + 1) * (found.len() + 1))
        .sum();
    if cost > *budget {
        *budget = 0;
        return None;
    }
    *budget -= cost;
    close
        .into_iter()
        .map(|candidate| (strsim::damerau_levenshtein(found, candidate), candidate))
        .filter(|&(distance, candidate)| distance <= threshold(candidate))
        .min_by_key(|&(distance, _)| distance)
        .map(|(_, candidate)| candidate)
}

/// The back-quoted `items`, the last one after `last`: `` `a`, `b` or `c` ``
/// for alternatives (`last` = `" or "`), `` `a`, `b`, `c` `` for an
/// enumeration (`last` = `", "`).
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::list;
///
/// assert_eq!(list(&["a", "b", "c"], " or "), "`a`, `b` or `c`");
/// assert_eq!(list(&["a"], ", "), "`a`");
/// ```
pub fn list<S: AsRef<str>>(items: &[S], last: &str) -> String {
    let quoted: Vec<String> = items
        .iter()
        .map(|item| format!("`{}`", item.as_ref()))
        .collect();
    match quoted.split_last() {
        None => String::new(),
        Some((only, [])) => only.clone(),
        Some((final_item, init)) => format!("{}{last}{final_item}", init.join(", ")),
    }
}

/// The frame of a joint of a kinematic tree at θ = 0 ([`joint_frames`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointFrame {
    /// C_j, by rows: the rotation taking the coordinate axis e_k
    /// (k = [`axis`](Self::axis)) to the joint's axis (or direction) in the
    /// base frame.
    pub frame: [[f64; 3]; 3],
    /// L_j = C_{p(j)}ᵀ C_j (C of the base is the identity): the identity or
    /// a half turn when the axis is a coordinate axis of the parent's
    /// frame, else the shortest rotation from e_k to it.
    pub local: [[f64; 3]; 3],
    /// k: the coordinate axis of the joint's own frame it turns about (or
    /// slides along).
    pub axis: usize,
    /// u_j = L_j e_k: the axis in the parent joint's frame, snapped with
    /// [`snap_unit_vector`].
    pub direction: [f64; 3],
}

/// Each joint's frame at θ = 0 for a tree whose joint `j` has the parent
/// `joints[j].0` (an earlier index, `None` on the base) and the unit axis
/// (or direction) `joints[j].1` in the base frame.
///
/// The axis is seen in the parent's frame, u = snap(C_pᵀ ω) with `snap`
/// ([`snap_unit_vector`]), and C_j = C_p L_j with L_j taking e_k to u (k the
/// largest component of u): the identity or a half turn when u = ±e_k (most
/// URDF joints), otherwise the shortest rotation (from −e_k when u_k < 0).
/// Then exp(ω̂ θ) = C_j Rot_k(θ) C_jᵀ: the generated code composes rotations
/// about coordinate axes, and [`snap_in_joint_frames`] gives the numbers it
/// stands for.
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::joint_frames;
///
/// // A shoulder about z, an elbow about y seen from the shoulder.
/// let frames = joint_frames(&[(None, [0.0, 0.0, 1.0]), (Some(0), [0.0, -1.0, 0.0])], 1e-9);
/// assert_eq!((frames[0].axis, frames[1].axis), (2, 1));
/// assert_eq!(frames[1].direction, [0.0, -1.0, 0.0]);
/// assert_eq!(frames[1].local, [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]);
/// ```
pub fn joint_frames(joints: &[(Option<usize>, [f64; 3])], snap: f64) -> Vec<JointFrame> {
    const IDENTITY: Rotation = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let mut frames: Vec<JointFrame> = Vec::with_capacity(joints.len());
    for &(parent, direction) in joints {
        // A parent that is not an earlier joint (a model built by hand) is the base.
        let above = parent
            .and_then(|p| frames.get(p))
            .map_or(IDENTITY, |f| f.frame);
        let u = snap_unit_vector(transpose_times(&above, direction), snap);
        let k = (0..3)
            .max_by(|&a, &b| u[a].abs().total_cmp(&u[b].abs()))
            .expect("three components");
        // A half turn about the next axis: e_k → −e_k.
        let half_turn = {
            let mut flip = IDENTITY;
            flip[k][k] = -1.0;
            flip[(k + 1) % 3][(k + 1) % 3] = -1.0;
            flip
        };
        let local = if u[k].abs() == 1.0 && u.iter().filter(|x| **x != 0.0).count() == 1 {
            if u[k] < 0.0 {
                half_turn
            } else {
                IDENTITY
            }
        } else if u[k] < 0.0 {
            // Tilt from −e_k (well conditioned): F S e_k = F (F u) = u.
            let flipped = core::array::from_fn(|i| half_turn[i][i] * u[i]);
            product(&half_turn, &shortest_rotation(k, flipped))
        } else {
            shortest_rotation(k, u)
        };
        frames.push(JointFrame {
            frame: product(&above, &local),
            local,
            axis: k,
            direction: u,
        });
    }
    frames
}

/// A joint of a tree, for [`snap_in_joint_frames`]: its parent (an earlier
/// index, `None` on the base), its unit axis ω (or direction v) and, for a
/// revolute or helical joint, a point q on the axis, in the base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TreeAxis {
    /// The index of its parent joint, `None` on the base.
    pub parent: Option<usize>,
    /// ω or v, a unit vector.
    pub axis: [f64; 3],
    /// q (`None`: a prismatic joint).
    pub point: Option<[f64; 3]>,
}

/// A frame of a tree, for [`snap_in_joint_frames`]: the joint it is fixed
/// behind (`None` on the base) and its pose g0 at θ = 0 in the base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TreeFramePose {
    /// The index of its joint, `None` on the base.
    pub parent: Option<usize>,
    /// R0, by rows.
    pub rotation: [[f64; 3]; 3],
    /// p0.
    pub translation: [f64; 3],
}

/// The numbers of a tree snapped in its joint frames ([`joint_frames`]),
/// written back in the base frame: what the generated code computes, so
/// that a run-time evaluator given these numbers agrees with it to
/// rounding.
///
/// Snapped (with `snap`, as by [`snap_unit_vector`], [`snap_constant`] and
/// [`snap_rotation`]):
/// - each axis in its parent joint's frame: ω ← C_p u;
/// - each anchor a_j, the point of the axis nearest its parent's along a
///   coordinate axis (q itself otherwise), from its parent's:
///   o_j = o_p + C_p snap(C_pᵀ snap(a_j − a_p)), and q ← q + (o_j − a_j);
/// - each frame's g0 in its joint's frame: p0 ← o_j + C_j snap(C_jᵀ
///   snap(p0 − a_j)), R0 ← C_j snap(C_jᵀ R0).
///
/// A file that writes π/2 as 1.57079632679 leaves 4.9e−12 where a 0
/// belongs; in the base frame of a tilted branch (Baxter's arms) such a
/// residue is mixed into entries that do not snap, in the joint's frame it
/// is alone and does. Snapped twice, the numbers stay (to rounding).
///
/// # Example
///
/// ```
/// use screwgen_urdf::rules::{snap_in_joint_frames, TreeAxis, TreeFramePose};
///
/// // An arm mounted at 45° about z, its elbow about the arm's y axis as a
/// // file with 1.57079632679 for π/2 gives it: 4.9e-12 off.
/// let (s, c) = std::f64::consts::FRAC_PI_4.sin_cos();
/// let e = 4.9e-12;
/// let mut joints = [
///     TreeAxis { parent: None, axis: [c, s, 0.0], point: Some([0.0; 3]) },
///     TreeAxis { parent: Some(0), axis: [-s * (1.0 - e * e / 2.0), c, e], point: Some([0.0; 3]) },
/// ];
/// let mut frames: [TreeFramePose; 0] = [];
/// snap_in_joint_frames(&mut joints, &mut frames, 1e-9);
/// assert_eq!(joints[1].axis[2], 0.0);
/// assert!((joints[1].axis[0] + s).abs() < 1e-15 && (joints[1].axis[1] - c).abs() < 1e-15);
/// ```
pub fn snap_in_joint_frames(joints: &mut [TreeAxis], frames: &mut [TreeFramePose], snap: f64) {
    let axes: Vec<(Option<usize>, [f64; 3])> = joints.iter().map(|j| (j.parent, j.axis)).collect();
    let frame_of = joint_frames(&axes, snap);
    // a_j (the anchor chosen from the numbers given) and o_j (snapped).
    let mut anchors: Vec<[f64; 3]> = Vec::with_capacity(joints.len());
    let mut snapped: Vec<[f64; 3]> = Vec::with_capacity(joints.len());
    let snap_vector = |v: [f64; 3]| v.map(|x| snap_constant(x, snap));
    for (index, joint) in joints.iter_mut().enumerate() {
        // A parent that is not an earlier joint is the base, as in [`joint_frames`].
        let parent = joint.parent.filter(|&p| p < index);
        let (previous, moved) = match parent {
            Some(p) => (anchors[p], snapped[p]),
            None => ([0.0; 3], [0.0; 3]),
        };
        let anchor = match joint.point {
            None => previous,
            Some(point) => {
                let along: Vec<usize> = (0..3).filter(|&i| joint.axis[i] != 0.0).collect();
                let mut anchor = point;
                if let [k] = along[..] {
                    anchor[k] = previous[k];
                }
                anchor
            }
        };
        let origin = match parent {
            None => anchor,
            Some(p) => {
                let link = snap_vector(sub(anchor, previous));
                let local = snap_vector(transpose_times(&frame_of[p].frame, link));
                add(moved, times(&frame_of[p].frame, local))
            }
        };
        let above = parent.map_or([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], |p| {
            frame_of[p].frame
        });
        joint.axis = times(&above, frame_of[index].direction);
        if let Some(point) = &mut joint.point {
            *point = add(*point, sub(origin, anchor));
        }
        anchors.push(anchor);
        snapped.push(origin);
    }
    for frame in frames {
        let Some(j) = frame.parent.filter(|&j| j < frame_of.len()) else {
            continue;
        };
        let c = &frame_of[j].frame;
        let link = snap_vector(sub(frame.translation, anchors[j]));
        let local = snap_vector(transpose_times(c, link));
        frame.translation = add(snapped[j], times(c, local));
        let seen = product(&transpose(c), &frame.rotation);
        frame.rotation = product(c, &snap_rotation(seen, snap));
    }
}

type Rotation = [[f64; 3]; 3];

fn transpose(m: &Rotation) -> Rotation {
    core::array::from_fn(|i| core::array::from_fn(|j| m[j][i]))
}

fn product(a: &Rotation, b: &Rotation) -> Rotation {
    core::array::from_fn(|i| core::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

/// M v.
fn times(m: &Rotation, v: [f64; 3]) -> [f64; 3] {
    core::array::from_fn(|i| (0..3).map(|k| m[i][k] * v[k]).sum())
}

/// Mᵀ v.
fn transpose_times(m: &Rotation, v: [f64; 3]) -> [f64; 3] {
    core::array::from_fn(|i| (0..3).map(|k| m[k][i] * v[k]).sum())
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    core::array::from_fn(|i| a[i] + b[i])
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    core::array::from_fn(|i| a[i] - b[i])
}

/// The shortest rotation taking e_k to the unit vector u (u ≠ −e_k):
/// R = I + [v]× + [v]×² / (1 + c) with v = e_k × u, c = u_k.
fn shortest_rotation(k: usize, u: [f64; 3]) -> Rotation {
    let mut e = [0.0; 3];
    e[k] = 1.0;
    let v = [
        e[1] * u[2] - e[2] * u[1],
        e[2] * u[0] - e[0] * u[2],
        e[0] * u[1] - e[1] * u[0],
    ];
    let hat = [[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]];
    let square = product(&hat, &hat);
    let c = u[k];
    core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            let identity = if i == j { 1.0 } else { 0.0 };
            identity + hat[i][j] + square[i][j] / (1.0 + c)
        })
    })
}
