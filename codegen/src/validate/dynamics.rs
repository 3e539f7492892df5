//! The inertial keys of a joint (`mass`, `com`, `inertia`, `armature`) and
//! the `dynamics` flag, checked.
//!
//! The rules are those of a URDF `<inertial>`: a mass is finite and
//! non-negative, an inertia symmetric positive semi-definite with principal
//! moments obeying the triangle inequality, and a massless body has no
//! inertia. They are checked where every number is a constant (a field is
//! the user's at run time). The values are not snapped: a small mass is a
//! real one.

use syn::Expr;

use super::{as_array, fold, Validator};
use crate::attr;
use crate::ctxt::Ctxt;
use crate::model::{Body, Chain, Term, TermVector};
use crate::parse::{KeyValue, RawChain, RawJoint};

/// Relative tolerance of the inertia rules (symmetry, semi-definiteness and
/// the triangle inequality), against the largest entry: URDF inertias are
/// written with a few digits and rotated into the base frame.
pub const INERTIA_TOLERANCE: f64 = 1e-9;

impl Validator<'_, '_> {
    /// The body joint `label` moves, from its `mass`, `com`, `inertia` and
    /// `armature` keys; `None` (errors recorded) when one breaks a rule.
    pub(super) fn body(&mut self, label: &str, joint: &RawJoint) -> Option<Body> {
        let mut body = Body::massless();
        let mut ok = true;
        if let Some(kv) = &joint.mass {
            match self.magnitude(label, kv) {
                Some(mass) => body.mass = mass,
                None => ok = false,
            }
        }
        if let Some(kv) = &joint.armature {
            match self.magnitude(label, kv) {
                Some(armature) => body.armature = armature,
                None => ok = false,
            }
        }
        if let Some(kv) = &joint.com {
            match self.unsnapped_vector(label, kv) {
                Some(com) => body.center_of_mass = com,
                None => ok = false,
            }
        }
        if let Some(kv) = &joint.inertia {
            match self.inertia(label, kv, body.mass.constant().filter(|_| ok)) {
                Some(inertia) => body.inertia = inertia,
                None => ok = false,
            }
        }
        ok.then_some(body)
    }

    /// A mass or an armature: finite, and non-negative where constant.
    fn magnitude(&mut self, label: &str, kv: &KeyValue<Expr>) -> Option<Term> {
        let term = fold(self.raw_term(&kv.value)?);
        if !self.check_in_range(&kv.value, &term) {
            return None;
        }
        if let Some(value) = term.constant() {
            if let Some(problem) = magnitude_problem(label, &kv.key.to_string(), value) {
                self.ctxt.error_spanned_by(&kv.value, problem);
                return None;
            }
        }
        Some(term)
    }

    /// `[x, y, z]` of terms, folded, not snapped.
    fn unsnapped_vector(&mut self, label: &str, kv: &KeyValue<Expr>) -> Option<TermVector> {
        let array = self.three_components(label, kv)?;
        let terms: Vec<Option<Term>> = array
            .elems
            .iter()
            .map(|e| {
                let term = fold(self.raw_term(e)?);
                self.check_in_range(e, &term).then_some(term)
            })
            .collect();
        let [a, b, c]: [Option<Term>; 3] = terms.try_into().ok()?;
        Some([a?, b?, c?])
    }

    /// `inertia = [[..], [..], [..]]` by rows; the rules of
    /// [`inertia_problem`] where every entry (and the mass) is constant.
    fn inertia(
        &mut self,
        label: &str,
        kv: &KeyValue<Expr>,
        mass: Option<f64>,
    ) -> Option<[TermVector; 3]> {
        let shape_error = format!(
            "{label}: inertia must be a 3 x 3 matrix by rows, \
             `[[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]]`"
        );
        let Some(rows) = as_array(&kv.value).filter(|rows| rows.elems.len() == 3) else {
            self.ctxt.error_spanned_by(&kv.value, shape_error);
            return None;
        };
        let mut matrix = Vec::with_capacity(3);
        for row in &rows.elems {
            let Some(row) = as_array(row).filter(|row| row.elems.len() == 3) else {
                self.ctxt.error_spanned_by(row, &shape_error);
                return None;
            };
            let entries: Vec<Option<Term>> = row
                .elems
                .iter()
                .map(|e| {
                    let term = fold(self.raw_term(e)?);
                    self.check_in_range(e, &term).then_some(term)
                })
                .collect();
            let [a, b, c]: [Option<Term>; 3] = entries.try_into().ok()?;
            matrix.push([a?, b?, c?]);
        }
        let [r0, r1, r2]: [TermVector; 3] = matrix.try_into().ok()?;
        let inertia = [r0, r1, r2];
        let constants: Option<Vec<f64>> = inertia.iter().flatten().map(Term::constant).collect();
        if let Some(values) = constants {
            let matrix = [0, 1, 2].map(|i| [0, 1, 2].map(|j| values[3 * i + j]));
            if let Some(problem) = inertia_problem(label, &matrix) {
                self.ctxt.error_spanned_by(rows, problem);
                return None;
            }
            let is_zero = values.iter().all(|&v| v == 0.0);
            if let (Some(mass), false) = (mass, is_zero) {
                if let Some(problem) = massless_inertia_problem(label, mass) {
                    self.ctxt.error_spanned_by(rows, problem);
                    return None;
                }
            }
        }
        Some(inertia)
    }
}

/// A mass or an armature is a non-negative number (m ≥ 0: a negative mass
/// makes M indefinite, and forward dynamics meaningless).
pub fn magnitude_problem(label: &str, key: &str, value: f64) -> Option<String> {
    (!value.is_finite() || value < 0.0)
        .then(|| format!("{label}: {key} must be non-negative and finite, found {value}"))
}

/// An inertia on a body of zero mass is a mistake (the URDF reader's rule):
/// the body would resist turning with nothing to move.
pub fn massless_inertia_problem(label: &str, mass: f64) -> Option<String> {
    (mass == 0.0).then(|| {
        format!("{label}: inertia on a massless body; give its `mass`, or remove `inertia`")
    })
}

/// An inertia about the centre of mass is symmetric, positive
/// semi-definite, and its principal moments obey the triangle inequality
/// (I_1 + I_2 ≥ I_3 and its permutations), each within
/// [`INERTIA_TOLERANCE`] of the largest entry: any other matrix is no rigid
/// body's, and gives a mass matrix that is not positive definite.
pub fn inertia_problem(label: &str, inertia: &[[f64; 3]; 3]) -> Option<String> {
    let scale = inertia.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let tolerance = INERTIA_TOLERANCE * scale;
    if let Some(value) = inertia.iter().flatten().find(|v| !v.is_finite()) {
        return Some(format!("{label}: inertia must be finite, found {value}"));
    }
    const NAMES: [&str; 3] = ["x", "y", "z"];
    for (i, j) in [(0, 1), (0, 2), (1, 2)] {
        if (inertia[i][j] - inertia[j][i]).abs() > tolerance {
            return Some(format!(
                "{label}: inertia must be symmetric, found i{a}{b} = {} and i{b}{a} = {}",
                inertia[i][j],
                inertia[j][i],
                a = NAMES[i],
                b = NAMES[j],
            ));
        }
    }
    let moments = principal_moments(inertia);
    if moments[0] < -tolerance {
        return Some(format!(
            "{label}: inertia must be positive semi-definite, found the principal moment {:.6e}",
            moments[0]
        ));
    }
    if moments[0] + moments[1] < moments[2] - tolerance {
        return Some(format!(
            "{label}: inertia breaks the triangle inequality: its principal moments \
             {:.6e} + {:.6e} < {:.6e}",
            moments[0], moments[1], moments[2]
        ));
    }
    None
}

/// The eigenvalues of the symmetric part of `m`, ascending (cyclic Jacobi
/// rotations: accurate to rounding, also for repeated moments).
pub fn principal_moments(m: &[[f64; 3]; 3]) -> [f64; 3] {
    let mut a = [0, 1, 2].map(|i| [0, 1, 2].map(|j| 0.5 * (m[i][j] + m[j][i])));
    for _ in 0..50 {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        if off == 0.0 {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            // The rotation in the (p, q) plane that zeroes a_pq.
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            for k in 0..3 {
                let (akp, akq) = (a[k][p], a[k][q]);
                a[k][p] = c * akp - s * akq;
                a[k][q] = s * akp + c * akq;
            }
            for k in 0..3 {
                let (apk, aqk) = (a[p][k], a[q][k]);
                a[p][k] = c * apk - s * aqk;
                a[q][k] = s * apk + c * aqk;
            }
        }
    }
    let mut moments = [a[0][0], a[1][1], a[2][2]];
    moments.sort_by(f64::total_cmp);
    moments
}

/// `dynamics` on a chain where nothing has mass or armature would generate
/// zero torques and a forward dynamics that always fails: it is refused, at
/// the `dynamics` key.
pub fn check_has_mass(ctxt: &Ctxt, raw: &RawChain, chain: &Chain) {
    let Some(key) = &raw.dynamics else {
        return;
    };
    if chain.joints.iter().all(|joint| joint.body.is_massless()) {
        ctxt.error_spanned_by(
            key,
            format!(
                "`{}` needs inertials, but no joint's body has mass or armature; \
                 give joints `{}`, `{}`, `{}` (and `{}`), or remove `{}`",
                attr::DYNAMICS,
                attr::MASS,
                attr::COM,
                attr::INERTIA,
                attr::ARMATURE,
                attr::DYNAMICS,
            ),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn principal_moments_of_a_rotated_box() {
        // diag(1, 2, 2.5) turned 30° about z.
        let (s, c) = (0.5f64, 3f64.sqrt() / 2.0);
        let (a, b) = (1.0, 2.0);
        let m = [
            [c * c * a + s * s * b, c * s * (a - b), 0.0],
            [c * s * (a - b), s * s * a + c * c * b, 0.0],
            [0.0, 0.0, 2.5],
        ];
        let moments = principal_moments(&m);
        for (found, expected) in moments.iter().zip([1.0, 2.0, 2.5]) {
            assert!((found - expected).abs() < 1e-12, "{moments:?}");
        }
        assert_eq!(inertia_problem("joint 1", &m), None);
    }

    #[test]
    fn the_rules_of_an_inertia() {
        let label = "joint 1";
        let diagonal = |x: f64, y: f64, z: f64| [[x, 0.0, 0.0], [0.0, y, 0.0], [0.0, 0.0, z]];
        assert!(inertia_problem(label, &diagonal(-1.0, 1.0, 1.0))
            .unwrap()
            .contains("positive semi-definite"));
        assert!(inertia_problem(label, &diagonal(1.0, 1.0, 3.0))
            .unwrap()
            .contains("triangle inequality"));
        // A rod: 0 + I = I holds with equality.
        assert_eq!(inertia_problem(label, &diagonal(0.0, 1.0, 1.0)), None);
        let mut asymmetric = diagonal(1.0, 1.0, 1.0);
        asymmetric[0][1] = 0.1;
        assert!(inertia_problem(label, &asymmetric)
            .unwrap()
            .contains("symmetric"));
        assert!(magnitude_problem(label, "mass", -1.0).is_some());
        assert!(magnitude_problem(label, "mass", f64::NAN).is_some());
        assert_eq!(magnitude_problem(label, "mass", 0.0), None);
    }
}
