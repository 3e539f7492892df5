//! The inertial keys of a joint (`mass`, `com`, `inertia`, `armature`) and
//! the `dynamics` flag, checked.
//!
//! The rules are the URDF reader's for an `<inertial>`
//! ([`screwgen_urdf::rules::mass_problem`] and
//! [`inertia_problem`]): a mass is
//! finite and non-negative, an inertia symmetric positive semi-definite with
//! principal moments obeying the triangle inequality, and a massless body
//! has no inertia. They are checked where every number is a constant (a
//! field is the user's at run time). The values are not snapped: a small
//! mass is a real one.

use syn::Expr;

use screwgen_urdf::rules::{inertia_problem, mass_problem};

use super::{as_array, fold, Validator};
use crate::attr;
use crate::ctxt::Ctxt;
use crate::model::{Body, Chain, Joint, Term, TermVector, Tree};
use crate::parse::{KeyValue, RawChain, RawJoint};

impl Validator<'_, '_> {
    /// The body joint `label` moves, from its `mass`, `com`, `inertia` and
    /// `armature` keys; `None` (errors recorded) when one breaks a rule.
    pub(super) fn body(&mut self, label: &str, joint: &RawJoint) -> Option<Body> {
        let mut body = Body::massless();
        let mut ok = true;
        if let Some(kv) = &joint.mass {
            match self.magnitude(label, kv, mass_problem) {
                Some(mass) => body.mass = mass,
                None => ok = false,
            }
        }
        if let Some(kv) = &joint.armature {
            match self.magnitude(label, kv, armature_problem) {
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

    /// A mass or an armature: finite, and by `rule` where constant.
    fn magnitude(
        &mut self,
        label: &str,
        kv: &KeyValue<Expr>,
        rule: fn(&str, f64) -> Option<String>,
    ) -> Option<Term> {
        let term = fold(self.raw_term(&kv.value)?);
        if !self.check_in_range(&kv.value, &term) {
            return None;
        }
        if let Some(value) = term.constant() {
            if let Some(problem) = rule(label, value) {
                self.ctxt.error_spanned_by(&kv.value, problem);
                return None;
            }
        }
        Some(term)
    }

    /// `[x, y, z]` of terms, folded, not snapped.
    fn unsnapped_vector(&mut self, label: &str, kv: &KeyValue<Expr>) -> Option<TermVector> {
        let array = self.three_components(label, kv)?;
        self.unsnapped_terms(&array.elems)
    }

    /// Three entries as terms, each folded and checked in range, not
    /// snapped; `None` if any is wrong (each reported).
    fn unsnapped_terms(
        &mut self,
        entries: &syn::punctuated::Punctuated<Expr, syn::Token![,]>,
    ) -> Option<TermVector> {
        let terms: Vec<Option<Term>> = entries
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
            matrix.push(self.unsnapped_terms(&row.elems)?);
        }
        let [r0, r1, r2]: [TermVector; 3] = matrix.try_into().ok()?;
        let inertia = [r0, r1, r2];
        let constants: Option<Vec<f64>> = inertia.iter().flatten().map(Term::constant).collect();
        if let Some(values) = constants {
            let matrix = [0, 1, 2].map(|i| [0, 1, 2].map(|j| values[3 * i + j]));
            // A mass that is a field is checked at run time; any positive
            // stand-in keeps the rules on the matrix alone.
            if let Some(problem) = inertia_problem(label, mass.unwrap_or(1.0), &matrix) {
                self.ctxt.error_spanned_by(rows, problem);
                return None;
            }
        }
        Some(inertia)
    }
}

/// An armature (reflected rotor inertia) is a finite non-negative number,
/// like a mass: a negative one makes M indefinite.
pub use screwgen_urdf::rules::armature_problem;

/// `dynamics` on a chain where nothing has mass or armature would generate
/// zero torques and a forward dynamics that always fails: it is refused, at
/// the `dynamics` key.
pub fn check_has_mass(ctxt: &Ctxt, raw: &RawChain, chain: &Chain) {
    no_mass_error(ctxt, raw, chain.joints.iter());
}

/// The same for a tree: some joint's body (mimic joints included) must
/// have mass or armature.
pub fn check_tree_has_mass(ctxt: &Ctxt, raw: &RawChain, tree: &Tree) {
    no_mass_error(ctxt, raw, tree.joints.iter().map(|joint| &joint.joint));
}

fn no_mass_error<'a>(ctxt: &Ctxt, raw: &RawChain, mut joints: impl Iterator<Item = &'a Joint>) {
    let Some(key) = &raw.dynamics else {
        return;
    };
    if !joints.all(|joint| joint.body.is_massless()) {
        return;
    }
    let message = match raw.urdf {
        // A link without `<inertial>` is massless.
        Some(_) => format!(
            "`{}` needs inertials, but no link the joints move has an `<inertial>` \
             (a link without one is massless); give the links `<inertial>`s, or remove `{}`",
            attr::DYNAMICS,
            attr::DYNAMICS,
        ),
        None => format!(
            "`{}` needs inertials, but no joint's body has mass or armature; \
             give joints `{}`, `{}`, `{}` (and `{}`), or remove `{}`",
            attr::DYNAMICS,
            attr::MASS,
            attr::COM,
            attr::INERTIA,
            attr::ARMATURE,
            attr::DYNAMICS,
        ),
    };
    ctxt.error_spanned_by(key, message);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_armature_is_non_negative() {
        assert!(armature_problem("joint 1", -0.1).is_some());
        assert!(armature_problem("joint 1", f64::INFINITY).is_some());
        assert_eq!(armature_problem("joint 1", 0.0), None);
    }
}
