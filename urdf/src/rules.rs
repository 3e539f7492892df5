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
