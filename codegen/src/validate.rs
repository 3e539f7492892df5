//! Stage 2: the raw model into a checked [`Chain`].
//!
//! One `check_*` function per rule. Every error is collected in the context;
//! after this stage nothing can fail for a reason the user caused. This module
//! checks the attribute syntax; [`file`](mod@file) checks a chain read from a URDF or
//! TOML file, with the same rule functions (the `*_problem` functions and the
//! snapping below).

use syn::{BinOp, Expr, ExprArray, Lit, UnOp};

use crate::attr;
use crate::ctxt::Ctxt;
use crate::model::{Chain, HomePose, Joint, Motion, Parameter, ScalarType, Term, TermVector};
use crate::parse::{JointKind, KeyValue, RawChain, RawHomePose, RawJoint};

pub mod dynamics;
pub mod file;
pub mod tree;

pub use file::{validate_description, validate_tree_description, Settings};
pub use screwgen_urdf::rules::{snap_rotation, snap_unit_vector};

use screwgen_urdf::rules::{joint_label, limits_problem, rotation_problem};
pub use tree::validate_tree;

/// A field of the robot struct.
pub struct Field<'a> {
    /// Its name.
    pub ident: &'a syn::Ident,
    /// Its type.
    pub ty: &'a syn::Type,
}

/// Checks `raw` against the struct's `fields`; `None` if anything is wrong
/// (the reasons are in `ctxt`).
pub fn validate(
    ctxt: &Ctxt,
    raw: &RawChain,
    fields: &[Field],
    call_site: proc_macro2::Span,
) -> Option<Chain> {
    let mut validator = Validator::new(ctxt, fields);
    validator.settings(raw);
    if raw.span.is_some() && !raw.has_unknown_items {
        check_has_joints(ctxt, raw, call_site);
    }
    check_no_parent_in_a_chain(ctxt, raw);
    let joints: Vec<Option<Joint>> = raw
        .joints
        .iter()
        .enumerate()
        .map(|(index, joint)| validator.joint(index, joint))
        .collect();
    let home_pose = match &raw.home_pose {
        Some(home_pose) => validator.home_pose(home_pose),
        None => Some(HomePose {
            rotation: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            translation: [Term::Const(0.0), Term::Const(0.0), Term::Const(0.0)],
        }),
    };
    if ctxt.has_errors() {
        return None;
    }
    Some(Chain {
        scalar: validator.scalar,
        joints: joints.into_iter().collect::<Option<Vec<_>>>()?,
        home_pose: home_pose?,
        parameters: validator.parameters,
        snap: validator.snap,
    })
}

/// A chain needs at least one joint: with none there is no Jacobian to generate.
fn check_has_joints(ctxt: &Ctxt, raw: &RawChain, call_site: proc_macro2::Span) {
    if raw.joints.is_empty() {
        ctxt.error_at(
            raw.span.unwrap_or(call_site),
            "the chain has no joints; list them base to tool, \
             e.g. `revolute(omega = [0, 0, 1], q = [0, 0, 0])`",
        );
    }
}

/// `parent = ".."` mounts a joint in a tree: without `frame(..)` items
/// there is no tree, and a chain's joints follow each other.
fn check_no_parent_in_a_chain(ctxt: &Ctxt, raw: &RawChain) {
    for joint in &raw.joints {
        if let Some(parent) = &joint.parent {
            ctxt.error_spanned_by(
                &parent.key,
                "`parent` mounts a joint in a tree; list the tree's frames with \
                 `frame(name = \"..\", parent = \"..\", g0(..))`, or remove `parent`",
            );
        }
    }
}

struct Validator<'c, 'f> {
    ctxt: &'c Ctxt,
    fields: &'f [Field<'f>],
    scalar: ScalarType,
    snap: f64,
    /// `normalize_axes`: see [`unit_axis`].
    normalize_axes: bool,
    parameters: Vec<Parameter>,
    checked_fields: Vec<String>,
}

impl<'c, 'f> Validator<'c, 'f> {
    /// A validator with the default scalar and snapping threshold.
    fn new(ctxt: &'c Ctxt, fields: &'f [Field<'f>]) -> Self {
        Validator {
            ctxt,
            fields,
            scalar: ScalarType::F64,
            snap: attr::DEFAULT_SNAP,
            normalize_axes: false,
            parameters: Vec::new(),
            checked_fields: Vec::new(),
        }
    }

    /// `scalar = ..`, `snap = ..` and `normalize_axes` of `raw`, checked.
    fn settings(&mut self, raw: &RawChain) {
        self.normalize_axes = raw.normalize_axes.is_some();
        if let Some(scalar) = &raw.scalar {
            self.scalar = self.check_scalar(scalar).unwrap_or(ScalarType::F64);
        }
        if let Some(snap) = &raw.snap {
            self.snap = self.check_snap(snap).unwrap_or(attr::DEFAULT_SNAP);
        }
    }
}

impl Validator<'_, '_> {
    /// The scalar must be one the runtime implements `Real` for.
    fn check_scalar(&self, scalar: &KeyValue<Expr>) -> Option<ScalarType> {
        let found = match &scalar.value {
            Expr::Path(path) => path.path.get_ident().map(|ident| ident.to_string()),
            _ => None,
        };
        match found.as_deref() {
            Some("f64") => Some(ScalarType::F64),
            Some("f32") => Some(ScalarType::F32),
            _ => {
                self.ctxt.error_spanned_by(
                    &scalar.value,
                    format!(
                        "unknown scalar type; expected {}",
                        attr::list(attr::SCALARS, " or ")
                    ),
                );
                None
            }
        }
    }

    /// The snapping threshold must be a small non-negative number: a large one
    /// would round real geometry.
    fn check_snap(&mut self, snap: &KeyValue<Expr>) -> Option<f64> {
        let value = self.constant(&snap.value, "snap")?;
        if let Err(problem) = check_snap_value(value) {
            self.ctxt.error_spanned_by(&snap.value, problem);
            return None;
        }
        Some(value)
    }

    fn joint(&mut self, index: usize, joint: &RawJoint) -> Option<Joint> {
        let name = joint.name.as_ref().map(|name| name.value.value());
        let label = joint_label(index, name.as_deref());
        let (required, _) = attr::joint_keys(joint.kind.keyword());
        let present = |key: &str| match key {
            attr::OMEGA => joint.omega.is_some(),
            attr::Q => joint.q.is_some(),
            attr::V => joint.v.is_some(),
            _ => joint.pitch.is_some(),
        };
        let mut complete = !joint.has_unknown_keys;
        // After an unknown key, a missing one is most likely the same mistake.
        for key in required
            .iter()
            .filter(|key| !present(key) && !joint.has_unknown_keys)
        {
            self.ctxt.error_at(
                joint.span,
                format!("{label}: a {} joint needs `{key}`", joint.kind.keyword()),
            );
            complete = false;
        }
        let axis = joint
            .omega
            .as_ref()
            .and_then(|kv| self.unit_vector(&label, kv));
        let point = joint.q.as_ref().and_then(|kv| self.vector(&label, kv));
        let direction = joint.v.as_ref().and_then(|kv| self.unit_vector(&label, kv));
        let pitch = joint.pitch.as_ref().and_then(|kv| self.term(&kv.value));
        let limits = joint.limits.as_ref().and_then(|kv| self.limits(&label, kv));
        if joint.limits.is_some() && limits.is_none() {
            complete = false;
        }
        let [velocity_limit, effort_limit] =
            [&joint.velocity_limit, &joint.effort_limit].map(|kv| {
                let kv = kv.as_ref()?;
                let bound = self.bound(&label, kv);
                complete &= bound.is_some();
                bound
            });
        let body = self.body(&label, joint);
        complete &= body.is_some();
        let motion = match joint.kind {
            JointKind::Revolute => Motion::Revolute {
                axis: axis?,
                point: point?,
            },
            JointKind::Prismatic => Motion::Prismatic {
                direction: direction?,
            },
            JointKind::Helical => Motion::Helical {
                axis: axis?,
                point: point?,
                pitch: pitch?,
            },
        };
        complete.then(|| Joint {
            name: joint.name.as_ref().map(|kv| kv.value.value()),
            motion,
            limits,
            velocity_limit,
            effort_limit,
            body: body.unwrap_or_default(),
        })
    }

    /// `velocity_limit` and `effort_limit` bound a magnitude: a constant one
    /// must be positive. It is not snapped (a small bound is a real one).
    fn bound(&mut self, label: &str, kv: &KeyValue<Expr>) -> Option<Term> {
        let term = fold(self.raw_term(&kv.value)?);
        if !self.check_in_range(&kv.value, &term) {
            return None;
        }
        if let Some(problem) = term
            .constant()
            .and_then(|value| bound_problem(label, &kv.key.to_string(), value))
        {
            self.ctxt.error_spanned_by(&kv.value, problem);
            return None;
        }
        Some(term)
    }

    /// Limits are `[lower, upper]`; constant ones must be ordered.
    fn limits(&mut self, label: &str, kv: &KeyValue<Expr>) -> Option<[Term; 2]> {
        let Some(array) = as_array(&kv.value) else {
            self.ctxt.error_spanned_by(
                &kv.value,
                format!("{label}: limits must be `[lower, upper]`"),
            );
            return None;
        };
        if array.elems.len() != 2 {
            self.ctxt.error_spanned_by(
                array,
                format!(
                    "{label}: limits must be `[lower, upper]`, found {} values",
                    array.elems.len()
                ),
            );
            return None;
        }
        let lower = self.term(&array.elems[0]);
        let upper = self.term(&array.elems[1]);
        let (lower, upper) = (lower?, upper?);
        if let (Some(lo), Some(hi)) = (lower.constant(), upper.constant()) {
            if let Some(problem) = limits_problem(label, lo, hi) {
                self.ctxt.error_spanned_by(array, problem);
                return None;
            }
        }
        Some([lower, upper])
    }

    fn home_pose(&mut self, raw: &RawHomePose) -> Option<HomePose> {
        let rotation = match &raw.rotation {
            Some(kv) => self.rotation(kv),
            None => Some([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
        };
        let translation = match &raw.translation {
            Some(kv) => self.vector("g0", kv),
            None => Some([Term::Const(0.0), Term::Const(0.0), Term::Const(0.0)]),
        };
        Some(HomePose {
            rotation: rotation?,
            translation: translation?,
        })
    }

    /// A rotation must be orthonormal with determinant +1: anything else is not
    /// a rigid motion, and its "inverse" would not be its transpose.
    fn rotation(&mut self, kv: &KeyValue<Expr>) -> Option<[[f64; 3]; 3]> {
        let shape_error = "g0: rotation must be a 3 x 3 matrix by rows, \
                           `[[r11, r12, r13], [r21, r22, r23], [r31, r32, r33]]`";
        let Some(rows) = as_array(&kv.value).filter(|rows| rows.elems.len() == 3) else {
            self.ctxt.error_spanned_by(&kv.value, shape_error);
            return None;
        };
        let mut matrix = [[0.0; 3]; 3];
        let mut ok = true;
        for (i, row) in rows.elems.iter().enumerate() {
            let Some(row) = as_array(row).filter(|row| row.elems.len() == 3) else {
                self.ctxt.error_spanned_by(row, shape_error);
                ok = false;
                continue;
            };
            for (j, entry) in row.elems.iter().enumerate() {
                match self.constant(entry, "g0: rotation") {
                    Some(value) => matrix[i][j] = value,
                    None => ok = false,
                }
            }
        }
        if !ok {
            return None;
        }
        if let Some(problem) = rotation_problem(&matrix) {
            self.ctxt.error_spanned_by(rows, problem);
            return None;
        }
        Some(snap_rotation(matrix, self.snap))
    }

    /// Axes and directions must be unit vectors: the exponential formulas assume
    /// it, and a scaled axis would silently scale the joint's speed.
    fn unit_vector(&mut self, label: &str, kv: &KeyValue<Expr>) -> Option<[f64; 3]> {
        let key = kv.key.to_string();
        let array = self.three_components(label, kv)?;
        let mut vector = [0.0; 3];
        let mut ok = true;
        for (i, component) in array.elems.iter().enumerate() {
            match self.constant(component, &format!("{label}: {key}")) {
                Some(value) => vector[i] = value,
                None => ok = false,
            }
        }
        if !ok {
            return None;
        }
        match unit_axis(label, &key, &vector, self.normalize_axes) {
            Ok(unit) => Some(snap_unit_vector(unit, self.snap)),
            Err(problem) => {
                self.ctxt.error_spanned_by(array, problem);
                None
            }
        }
    }

    fn vector(&mut self, label: &str, kv: &KeyValue<Expr>) -> Option<TermVector> {
        let array = self.three_components(label, kv)?;
        let terms: Vec<Option<Term>> = array.elems.iter().map(|e| self.term(e)).collect();
        let [a, b, c]: [Option<Term>; 3] = terms.try_into().ok()?;
        Some([a?, b?, c?])
    }

    /// Points and vectors live in 3-space.
    fn three_components<'e>(&self, label: &str, kv: &'e KeyValue<Expr>) -> Option<&'e ExprArray> {
        let key = kv.key.to_string();
        let Some(array) = as_array(&kv.value) else {
            self.ctxt.error_spanned_by(
                &kv.value,
                format!("{label}: {key} must be a vector `[x, y, z]`"),
            );
            return None;
        };
        if array.elems.len() != 3 {
            self.ctxt.error_spanned_by(
                array,
                format!(
                    "{label}: {key} must have 3 components, found {}",
                    array.elems.len()
                ),
            );
            return None;
        }
        Some(array)
    }

    /// A value that must not depend on the struct's fields.
    fn constant(&mut self, expr: &Expr, what: &str) -> Option<f64> {
        let term = self.raw_term(expr)?;
        if let Some(field) = first_field(expr) {
            self.ctxt.error_spanned_by(
                field,
                format!("{what} must be constant, found the field `{field}`"),
            );
            return None;
        }
        let value = term.constant()?;
        self.check_in_range(expr, &Term::Const(value))
            .then_some(value)
    }

    /// An arithmetic expression of numbers and fields, folded and snapped.
    fn term(&mut self, expr: &Expr) -> Option<Term> {
        let term = fold(self.raw_term(expr)?);
        if !self.check_in_range(expr, &term) {
            return None;
        }
        // Constants within `snap` of 0 become 0 (positions, pitches).
        Some(term.snapped(self.snap))
    }

    /// Constant arithmetic of finite numbers can still overflow
    /// (`1e308 * 10`): the folded constants must be finite, and within the
    /// range of the chain's scalar, or the generated code would hold ∞.
    fn check_in_range(&self, expr: &Expr, term: &Term) -> bool {
        let largest = match self.scalar {
            ScalarType::F64 => f64::MAX,
            ScalarType::F32 => f64::from(f32::MAX),
        };
        let Some(value) =
            first_constant(term, &|value: f64| value.is_nan() || value.abs() > largest)
        else {
            return true;
        };
        let written = quote::ToTokens::to_token_stream(expr).to_string();
        let scalar = self.scalar.name();
        let message = if value.is_nan() {
            format!("`{written}` is not a number (it overflows {scalar}, giving ∞ − ∞ or ∞ / ∞)")
        } else if value.is_finite() {
            format!("`{written}` is not finite in {scalar} (it overflows {scalar})")
        } else {
            format!("`{written}` is not finite (it overflows {scalar})")
        };
        self.ctxt.error_spanned_by(expr, message);
        false
    }

    fn raw_term(&mut self, expr: &Expr) -> Option<Term> {
        match expr {
            Expr::Lit(lit) => self.check_number(&lit.lit).map(Term::Const),
            Expr::Path(path) if path.qself.is_none() && path.path.get_ident().is_some() => {
                let ident = path.path.get_ident()?;
                self.field(ident).map(Term::Parameter)
            }
            Expr::Paren(inner) => self.raw_term(&inner.expr),
            Expr::Group(inner) => self.raw_term(&inner.expr),
            Expr::Unary(unary) if matches!(unary.op, UnOp::Neg(_)) => {
                Some(Term::Neg(Box::new(self.raw_term(&unary.expr)?)))
            }
            Expr::Binary(binary) => {
                let left = self.raw_term(&binary.left);
                let right = self.raw_term(&binary.right);
                let (a, b) = (Box::new(left?), Box::new(right?));
                match binary.op {
                    BinOp::Add(_) => Some(Term::Add(a, b)),
                    BinOp::Sub(_) => Some(Term::Sub(a, b)),
                    BinOp::Mul(_) => Some(Term::Mul(a, b)),
                    BinOp::Div(_) => self
                        .check_division(&binary.right, &b)
                        .then_some(Term::Div(a, b)),
                    _ => {
                        self.ctxt
                            .error_spanned_by(binary.op, UNSUPPORTED_EXPRESSION);
                        None
                    }
                }
            }
            _ => {
                self.ctxt.error_spanned_by(expr, UNSUPPORTED_EXPRESSION);
                None
            }
        }
    }

    /// Dividing by a constant zero has no value.
    fn check_division(&self, divisor: &Expr, term: &Term) -> bool {
        if term.constant() == Some(0.0) {
            self.ctxt.error_spanned_by(divisor, "division by zero");
            return false;
        }
        true
    }

    /// Numbers are integer or float literals, unsuffixed or typed as a float.
    fn check_number(&self, lit: &Lit) -> Option<f64> {
        let (digits, suffix) = match lit {
            Lit::Int(int) => (int.base10_digits().to_string(), int.suffix().to_string()),
            Lit::Float(float) => (
                float.base10_digits().to_string(),
                float.suffix().to_string(),
            ),
            _ => {
                self.ctxt.error_spanned_by(lit, UNSUPPORTED_EXPRESSION);
                return None;
            }
        };
        if !(suffix.is_empty() || suffix == "f64" || suffix == "f32") {
            self.ctxt.error_spanned_by(
                lit,
                format!("expected a plain number, found the suffix `{suffix}`"),
            );
            return None;
        }
        match digits.parse::<f64>() {
            Ok(value) if value.is_finite() => Some(value),
            _ => {
                self.ctxt.error_spanned_by(lit, "number out of range");
                None
            }
        }
    }

    /// Parameters are fields of the struct, of the chain's scalar type.
    fn field(&mut self, ident: &syn::Ident) -> Option<usize> {
        let name = ident.to_string();
        if let Some(index) = self.parameters.iter().position(|p| p.name == name) {
            return Some(index);
        }
        let Some(field) = self.fields.iter().find(|f| *f.ident == name) else {
            let names: Vec<String> = self.fields.iter().map(|f| f.ident.to_string()).collect();
            let names: Vec<&str> = names.iter().map(String::as_str).collect();
            let message = match attr::suggest(&name, &names) {
                Some(suggestion) => {
                    format!("unknown field `{name}`; did you mean `{suggestion}`?")
                }
                None if names.is_empty() => {
                    format!("unknown field `{name}`; the struct has no named fields")
                }
                None => format!(
                    "unknown field `{name}`; the struct has {}",
                    attr::list(&names, " or ")
                ),
            };
            self.ctxt.error_spanned_by(ident, message);
            return None;
        };
        if !self.checked_fields.contains(&name) {
            self.checked_fields.push(name.clone());
            self.check_field_type(field)?;
        }
        self.parameters.push(Parameter { name });
        Some(self.parameters.len() - 1)
    }

    /// The generated code reads fields as the chain's scalar.
    fn check_field_type(&self, field: &Field) -> Option<()> {
        let expected = self.scalar.name();
        let is_scalar = match field.ty {
            syn::Type::Path(path) if path.qself.is_none() => path
                .path
                .segments
                .last()
                .is_some_and(|s| s.ident == expected && s.arguments.is_empty()),
            _ => false,
        };
        if is_scalar {
            return Some(());
        }
        let found = quote::ToTokens::to_token_stream(field.ty).to_string();
        self.ctxt.error_spanned_by(
            field.ty,
            format!(
                "field `{}` has type `{found}`, expected `{expected}` (the chain's scalar type)",
                field.ident
            ),
        );
        None
    }
}

/// The snapping threshold must be a small non-negative number: a large one
/// would round real geometry.
///
/// # Errors
/// The message when it is not.
pub fn check_snap_value(value: f64) -> Result<f64, String> {
    if (0.0..=1e-3).contains(&value) {
        Ok(value)
    } else {
        Err(format!("snap must be between 0 and 1e-3, found {value:e}"))
    }
}

/// Axes and directions must be unit vectors: the reader's rule
/// ([`screwgen_urdf::rules::unit_axis`]), its hint naming the attribute's
/// `normalize_axes`.
fn unit_axis(
    label: &str,
    key: &str,
    vector: &[f64; 3],
    normalize: bool,
) -> Result<[f64; 3], String> {
    screwgen_urdf::rules::unit_axis(label, key, vector, normalize, Some(attr::NORMALIZE_AXES))
}

/// A velocity or effort limit bounds a magnitude: zero or less bounds
/// nothing a joint could do (an unbounded joint leaves the key out).
fn bound_problem(label: &str, key: &str, value: f64) -> Option<String> {
    (value.is_nan() || value <= 0.0)
        .then(|| format!("{label}: {key} must be positive, found {value}"))
}

const UNSUPPORTED_EXPRESSION: &str =
    "expected a number, a field of the struct, or + - * / and parentheses of those";

fn as_array(expr: &Expr) -> Option<&ExprArray> {
    match expr {
        Expr::Array(array) => Some(array),
        Expr::Group(group) => as_array(&group.expr),
        Expr::Paren(paren) => as_array(&paren.expr),
        _ => None,
    }
}

fn first_field(expr: &Expr) -> Option<&syn::Ident> {
    match expr {
        Expr::Path(path) => path.path.get_ident(),
        Expr::Paren(inner) => first_field(&inner.expr),
        Expr::Group(inner) => first_field(&inner.expr),
        Expr::Unary(unary) => first_field(&unary.expr),
        Expr::Binary(binary) => first_field(&binary.left).or_else(|| first_field(&binary.right)),
        _ => None,
    }
}

/// The first constant of `term` for which `predicate` holds.
fn first_constant(term: &Term, predicate: &dyn Fn(f64) -> bool) -> Option<f64> {
    match term {
        Term::Const(value) => predicate(*value).then_some(*value),
        Term::Parameter(_) => None,
        Term::Neg(a) => first_constant(a, predicate),
        Term::Add(a, b) | Term::Sub(a, b) | Term::Mul(a, b) | Term::Div(a, b) => {
            first_constant(a, predicate).or_else(|| first_constant(b, predicate))
        }
    }
}

/// Folds every constant subterm to one number.
fn fold(term: Term) -> Term {
    if let Some(value) = term.constant() {
        return Term::Const(value);
    }
    let map = |t: Box<Term>| Box::new(fold(*t));
    match term {
        Term::Neg(a) => Term::Neg(map(a)),
        Term::Add(a, b) => Term::Add(map(a), map(b)),
        Term::Sub(a, b) => Term::Sub(map(a), map(b)),
        Term::Mul(a, b) => Term::Mul(map(a), map(b)),
        Term::Div(a, b) => Term::Div(map(a), map(b)),
        leaf => leaf,
    }
}

/// `scalar = ..` and `snap = ..` of the attribute, checked as for a chain
/// written in the attribute.
pub fn settings(ctxt: &Ctxt, raw: &RawChain) -> Settings {
    let mut validator = Validator::new(ctxt, &[]);
    validator.settings(raw);
    Settings {
        scalar: validator.scalar,
        snap: validator.snap,
        normalize_axes: validator.normalize_axes,
    }
}

/// `frames = ["link", ..]` is a non-empty array of string literals, each
/// link once.
fn check_frames<'a>(ctxt: &Ctxt, kv: &'a KeyValue<Expr>) -> Option<Vec<&'a syn::LitStr>> {
    let example = "e.g. `frames = [\"left_hand\", \"right_hand\"]`";
    let Some(array) = as_array(&kv.value) else {
        ctxt.error_spanned_by(
            &kv.value,
            format!("`frames` must be an array of link names, {example}"),
        );
        return None;
    };
    if array.elems.is_empty() {
        ctxt.error_spanned_by(
            &kv.value,
            format!("`frames` lists no link; name at least one, {example}"),
        );
        return None;
    }
    let mut links: Vec<&syn::LitStr> = Vec::new();
    let mut ok = true;
    for element in &array.elems {
        match element {
            Expr::Lit(syn::ExprLit {
                lit: Lit::Str(lit), ..
            }) => {
                if links.iter().any(|seen| seen.value() == lit.value()) {
                    ctxt.error_spanned_by(
                        lit,
                        format!("link `{}` is listed twice in `frames`", lit.value()),
                    );
                    ok = false;
                }
                links.push(lit);
            }
            other => {
                ctxt.error_spanned_by(
                    other,
                    format!("`frames` lists link names as string literals, {example}"),
                );
                ok = false;
            }
        }
    }
    ok.then_some(links)
}

/// The description file an attribute names, with the links of a URDF.
pub enum FileSource<'a> {
    /// `urdf = "..", base = "..", tip = ".."`.
    Urdf {
        /// The path as written.
        path: &'a syn::LitStr,
        /// `base`, if given.
        base: Option<&'a syn::LitStr>,
        /// `tip`, if given.
        tip: Option<&'a syn::LitStr>,
        /// The links of `frames = [..]`, if given (a tree; then `tip` is not).
        frames: Option<Vec<&'a syn::LitStr>>,
    },
    /// `file = ".."`.
    Toml {
        /// The path as written.
        path: &'a syn::LitStr,
    },
}

/// A file describes the whole chain: joints or `g0` next to it would be a
/// second description, and `base`/`tip` only mean something in a URDF.
/// `None` when the attribute names no file or is wrong (the reasons are in
/// `ctxt`).
pub fn check_file_source<'a>(ctxt: &Ctxt, raw: &'a RawChain) -> Option<FileSource<'a>> {
    let (urdf, file, base, tip) = (
        file_key_string(ctxt, &raw.urdf),
        file_key_string(ctxt, &raw.file),
        file_key_string(ctxt, &raw.base),
        file_key_string(ctxt, &raw.tip),
    );
    let frames = raw.frames.as_ref().map(|kv| check_frames(ctxt, kv));
    let mut ok = urdf_keys_fit(ctxt, raw);
    let named = raw.urdf.as_ref().or(raw.file.as_ref())?;
    if let (Some(_), Some(file)) = (&raw.urdf, &raw.file) {
        ctxt.error_spanned_by(
            &file.value,
            "`urdf` and `file` both describe the chain; keep one",
        );
        ok = false;
    }
    if !raw.joints.is_empty() || raw.home_pose.is_some() || !raw.tree_frames.is_empty() {
        ctxt.error_spanned_by(
            &named.value,
            format!(
                "`{}` describes the whole chain; remove the joints and `g0` from the attribute, \
                 or remove `{}`",
                named.key, named.key
            ),
        );
        ok = false;
    }
    if !ok {
        return None;
    }
    match (urdf?, file?) {
        (Some(path), _) => Some(FileSource::Urdf {
            path,
            base: base?,
            tip: tip?,
            frames: match frames {
                Some(frames) => Some(frames?),
                None => None,
            },
        }),
        (None, Some(path)) => Some(FileSource::Toml { path }),
        (None, None) => None,
    }
}

/// The string literal of the file key `kv`: `Some(None)` without the key,
/// `None` (with the error) when it is no string literal.
fn file_key_string<'a>(
    ctxt: &Ctxt,
    kv: &'a Option<KeyValue<Expr>>,
) -> Option<Option<&'a syn::LitStr>> {
    let Some(kv) = kv else {
        return Some(None);
    };
    match &kv.value {
        Expr::Lit(syn::ExprLit {
            lit: Lit::Str(lit), ..
        }) => Some(Some(lit)),
        other => {
            ctxt.error_spanned_by(
                other,
                format!(
                    "`{}` must be a string literal, e.g. `{} = {}`",
                    kv.key,
                    kv.key,
                    match kv.key.to_string().as_str() {
                        attr::URDF => "\"urdf/arm.urdf\"",
                        attr::FILE => "\"arm.toml\"",
                        attr::BASE => "\"base_link\"",
                        _ => "\"tool0\"",
                    }
                ),
            );
            None
        }
    }
}

/// `tip` and `frames` not both, and `base`, `tip`, `frames` only with a
/// URDF (false, with the errors, otherwise).
fn urdf_keys_fit(ctxt: &Ctxt, raw: &RawChain) -> bool {
    let mut ok = true;
    if let (Some(_), Some(frames)) = (&raw.tip, &raw.frames) {
        ctxt.error_spanned_by(
            &frames.key,
            "`frames` and `tip` both name where the chain ends; keep `tip` for one serial \
             chain, or `frames` for a tree of frames",
        );
        ok = false;
    }
    if raw.urdf.is_none() {
        for kv in [&raw.base, &raw.tip, &raw.frames].into_iter().flatten() {
            ctxt.error_spanned_by(
                &kv.key,
                format!(
                    "`{}` names {} of a URDF; it needs `urdf = \"...\"`",
                    kv.key,
                    if kv.key == attr::FRAMES {
                        "links"
                    } else {
                        "a link"
                    }
                ),
            );
            ok = false;
        }
    }
    ok
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snaps_axis_aligned_vectors_only() {
        assert_eq!(
            snap_unit_vector([1e-11, -0.99999999999, 0.0], 1e-9),
            [0.0, -1.0, 0.0]
        );
        // xArm7: real geometry, kept as written.
        let xarm = [0.0, 0.999999999993, -3.67e-6];
        assert_eq!(snap_unit_vector(xarm, 1e-9), xarm);
        assert_eq!(snap_unit_vector([1e-11, 1.0, 0.0], 0.0), [1e-11, 1.0, 0.0]);
    }

    #[test]
    fn snaps_rotations_from_rounded_angles() {
        // R_x(1.57079632679): cos leaves a 4.9e-12 residue.
        #[allow(clippy::approx_constant)]
        let (s, c) = 1.57079632679f64.sin_cos();
        let r = [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]];
        assert_eq!(
            snap_rotation(r, 1e-9),
            [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]
        );
        assert_eq!(snap_rotation(r, 0.0), r);
    }
}
