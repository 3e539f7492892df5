//! Stage 1: the `#[chain(...)]` attribute into a raw model that keeps every span.
//!
//! Nothing is checked here beyond the shape of the syntax: which items and
//! keys exist, each key at most once. Values stay syn expressions, so that
//! validation can point at the exact faulty token.

use proc_macro2::Span;
use syn::meta::ParseNestedMeta;
use syn::punctuated::Punctuated;
use syn::spanned::Spanned;
use syn::{Expr, LitStr};

use crate::attr;
use crate::ctxt::Ctxt;

/// The kind of a joint as written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// `revolute(...)`.
    Revolute,
    /// `prismatic(...)`.
    Prismatic,
    /// `helical(...)`.
    Helical,
}

impl JointKind {
    /// The keyword.
    pub fn keyword(self) -> &'static str {
        match self {
            JointKind::Revolute => attr::REVOLUTE,
            JointKind::Prismatic => attr::PRISMATIC,
            JointKind::Helical => attr::HELICAL,
        }
    }
}

/// A `key = value` as written.
#[derive(Clone)]
pub struct KeyValue<T> {
    /// The key's identifier (for error spans).
    pub key: syn::Ident,
    /// The value.
    pub value: T,
}

/// One joint as written.
#[derive(Clone)]
pub struct RawJoint {
    /// Its kind.
    pub kind: JointKind,
    /// The kind keyword's span.
    pub span: Span,
    /// `omega = [..]`.
    pub omega: Option<KeyValue<Expr>>,
    /// `q = [..]`.
    pub q: Option<KeyValue<Expr>>,
    /// `v = [..]`.
    pub v: Option<KeyValue<Expr>>,
    /// `pitch = h`.
    pub pitch: Option<KeyValue<Expr>>,
    /// `name = ".."`.
    pub name: Option<KeyValue<LitStr>>,
    /// `limits = [lo, hi]`.
    pub limits: Option<KeyValue<Expr>>,
    /// `velocity_limit = v`.
    pub velocity_limit: Option<KeyValue<Expr>>,
    /// `effort_limit = e`.
    pub effort_limit: Option<KeyValue<Expr>>,
    /// `parent = ".."`: the joint it is mounted on, in a tree.
    pub parent: Option<KeyValue<LitStr>>,
    /// `mass = m`: of the body the joint moves.
    pub mass: Option<KeyValue<Expr>>,
    /// `com = [x, y, z]`: its centre of mass.
    pub com: Option<KeyValue<Expr>>,
    /// `inertia = [[..], [..], [..]]`: its inertia about the centre of mass.
    pub inertia: Option<KeyValue<Expr>>,
    /// `armature = a`: the reflected rotor inertia.
    pub armature: Option<KeyValue<Expr>>,
    /// Whether a key was reported as unknown (so a missing key would be a follow-on error).
    pub has_unknown_keys: bool,
}

impl RawJoint {
    /// A joint of `kind` (its keyword at `span`) with no keys yet.
    fn empty(kind: JointKind, span: Span) -> Self {
        RawJoint {
            kind,
            span,
            omega: None,
            q: None,
            v: None,
            pitch: None,
            name: None,
            limits: None,
            velocity_limit: None,
            effort_limit: None,
            parent: None,
            mass: None,
            com: None,
            inertia: None,
            armature: None,
            has_unknown_keys: false,
        }
    }
}

/// `frame(...)` as written: a frame of a tree.
#[derive(Clone)]
pub struct RawFrame {
    /// The `frame` keyword's span.
    pub span: Span,
    /// `name = ".."`.
    pub name: Option<KeyValue<LitStr>>,
    /// `parent = ".."`: the joint it is fixed behind (absent: the base).
    pub parent: Option<KeyValue<LitStr>>,
    /// `g0(...)`: its pose at θ = 0 (absent: the identity).
    pub home_pose: Option<RawHomePose>,
}

/// `g0(...)` as written.
#[derive(Clone)]
pub struct RawHomePose {
    /// The `g0` keyword's span.
    pub span: Span,
    /// `rotation = [[..], [..], [..]]`.
    pub rotation: Option<KeyValue<Expr>>,
    /// `translation = [..]`.
    pub translation: Option<KeyValue<Expr>>,
}

/// The whole attribute as written.
#[derive(Clone, Default)]
pub struct RawChain {
    /// The span of the attribute's `chain`, for errors about the chain as a whole.
    pub span: Option<Span>,
    /// Whether an item was reported as unknown (so "no joints" would be a follow-on error).
    pub has_unknown_items: bool,
    /// The joints, base to tool.
    pub joints: Vec<RawJoint>,
    /// `g0(...)`, if present.
    pub home_pose: Option<RawHomePose>,
    /// The `frame(...)` items of a tree written in the attribute.
    pub tree_frames: Vec<RawFrame>,
    /// `scalar = ..`.
    pub scalar: Option<KeyValue<Expr>>,
    /// `snap = ..`.
    pub snap: Option<KeyValue<Expr>>,
    /// `normalize_axes`: nearly unit axes are normalized instead of refused.
    pub normalize_axes: Option<syn::Ident>,
    /// `urdf = ".."`: the chain is read from a URDF file.
    pub urdf: Option<KeyValue<Expr>>,
    /// `base = ".."`: the URDF link the chain starts at.
    pub base: Option<KeyValue<Expr>>,
    /// `tip = ".."`: the URDF link the chain ends at.
    pub tip: Option<KeyValue<Expr>>,
    /// `frames = [".."]`: the URDF links of a tree's frames.
    pub frames: Option<KeyValue<Expr>>,
    /// `file = ".."`: the chain is read from a TOML file.
    pub file: Option<KeyValue<Expr>>,
    /// `analytic_ik` or `analytic_ik(free = [..])`.
    pub analytic_ik: Option<RawAnalyticIk>,
    /// `dynamics`: generate `impl Dynamics`.
    pub dynamics: Option<syn::Ident>,
}

/// `analytic_ik` as written.
#[derive(Clone)]
pub struct RawAnalyticIk {
    /// The `analytic_ik` keyword (errors about the chain's class point here).
    pub key: syn::Ident,
    /// The names listed in `free = [..]`, in order.
    pub free: Vec<LitStr>,
    /// `angle_tolerance = ..`: how far from parallel (radians) two axes may be.
    pub angle_tolerance: Option<KeyValue<Expr>>,
    /// `distance_tolerance = ..`: how far apart two meeting axes may pass.
    pub distance_tolerance: Option<KeyValue<Expr>>,
}

impl RawChain {
    /// Whether the chain names a description file (`urdf` or `file`, or the
    /// `base`/`tip` links of one) rather than listing its joints.
    pub fn is_from_file(&self) -> bool {
        self.urdf.is_some()
            || self.file.is_some()
            || self.base.is_some()
            || self.tip.is_some()
            || self.frames.is_some()
    }
}

/// Reads the `#[chain]` attributes of the struct.
pub fn parse_chain(ctxt: &Ctxt, attrs: &[syn::Attribute]) -> RawChain {
    let mut chain = RawChain::default();
    for attribute in attrs.iter().filter(|a| a.path().is_ident(attr::CHAIN)) {
        if chain.span.is_some() {
            ctxt.error_spanned_by(
                attribute,
                "duplicate #[chain] attribute; describe the whole chain in one",
            );
            continue;
        }
        chain.span = Some(attribute.path().span());
        if let Err(error) = attribute.meta.require_list() {
            ctxt.error_spanned_by(
                attribute,
                "expected #[chain(...)] with the joints, base to tool, e.g. \
                 #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]))]",
            );
            drop(error);
            continue;
        }
        let result = attribute.parse_nested_meta(|meta| parse_item(ctxt, &mut chain, meta));
        if let Err(error) = result {
            ctxt.syn_error(error);
        }
    }
    chain
}

fn ident_of(meta: &ParseNestedMeta) -> syn::Result<syn::Ident> {
    meta.path
        .get_ident()
        .cloned()
        .ok_or_else(|| meta.error("expected a single identifier"))
}

/// Consumes the rest of an item we reported as wrong: `= expr` or `(...)`.
fn skip(meta: &ParseNestedMeta) -> syn::Result<()> {
    if meta.input.peek(syn::Token![=]) {
        meta.value()?.parse::<Expr>()?;
    } else if meta.input.peek(syn::token::Paren) {
        meta.input.parse::<proc_macro2::Group>()?;
    }
    Ok(())
}

fn unknown(ctxt: &Ctxt, ident: &syn::Ident, what: &str, expected: &[&str]) {
    let found = ident.to_string();
    let message = match attr::suggest(&found, expected) {
        Some(suggestion) => format!("unknown {what} `{found}`; did you mean `{suggestion}`?"),
        None => format!(
            "unknown {what} `{found}`; expected {}",
            attr::list(expected, " or ")
        ),
    };
    ctxt.error_spanned_by(ident, message);
}

fn set_once<T>(ctxt: &Ctxt, slot: &mut Option<KeyValue<T>>, key: syn::Ident, value: T) {
    if slot.is_some() {
        ctxt.error_spanned_by(&key, format!("duplicate key `{key}`"));
    } else {
        *slot = Some(KeyValue { key, value });
    }
}

fn parse_item(ctxt: &Ctxt, chain: &mut RawChain, meta: ParseNestedMeta) -> syn::Result<()> {
    let ident = ident_of(&meta)?;
    let name = ident.to_string();
    let kind = match name.as_str() {
        attr::REVOLUTE => Some(JointKind::Revolute),
        attr::PRISMATIC => Some(JointKind::Prismatic),
        attr::HELICAL => Some(JointKind::Helical),
        _ => None,
    };
    match name.as_str() {
        attr::FRAME => {
            if !meta.input.peek(syn::token::Paren) {
                ctxt.error_spanned_by(
                    &ident,
                    "expected `frame(name = \"..\", parent = \"..\", g0(..))`",
                );
                return skip(&meta);
            }
            let frame = parse_frame(ctxt, &ident, &meta)?;
            chain.tree_frames.push(frame);
        }
        _ if kind.is_some() || name == attr::G0 => {
            parse_joint_or_g0(ctxt, chain, kind, ident, &meta)?
        }
        attr::NORMALIZE_AXES | attr::DYNAMICS => parse_flag(ctxt, chain, ident, &meta)?,
        attr::ANALYTIC_IK => {
            let request = parse_analytic_ik(ctxt, ident, &meta)?;
            if chain.analytic_ik.is_some() {
                ctxt.error_spanned_by(&request.key, "duplicate `analytic_ik`");
            } else {
                chain.analytic_ik = Some(request);
            }
        }
        attr::SCALAR
        | attr::SNAP
        | attr::URDF
        | attr::BASE
        | attr::TIP
        | attr::FRAMES
        | attr::FILE => parse_key_value(ctxt, chain, ident, &meta)?,
        _ => {
            unknown(ctxt, &ident, "chain item", attr::CHAIN_ITEMS);
            chain.has_unknown_items = true;
            skip(&meta)?;
        }
    }
    Ok(())
}

/// A joint (`revolute(..)`, `prismatic(..)`, `helical(..)`; `kind`) or
/// `g0(..)` (no `kind`).
fn parse_joint_or_g0(
    ctxt: &Ctxt,
    chain: &mut RawChain,
    kind: Option<JointKind>,
    ident: syn::Ident,
    meta: &ParseNestedMeta,
) -> syn::Result<()> {
    let name = ident.to_string();
    if !meta.input.peek(syn::token::Paren) {
        ctxt.error_spanned_by(&ident, format!("expected `{name}(...)` with its keys"));
        return skip(meta);
    }
    match kind {
        Some(kind) => {
            let joint = parse_joint(ctxt, kind, &ident, meta)?;
            chain.joints.push(joint);
        }
        None => {
            let home_pose = parse_home_pose(ctxt, &ident, meta)?;
            if chain.home_pose.is_some() {
                ctxt.error_spanned_by(&ident, "duplicate `g0`");
            } else {
                chain.home_pose = Some(home_pose);
            }
        }
    }
    Ok(())
}

/// `normalize_axes` or `dynamics`: a flag, once.
fn parse_flag(
    ctxt: &Ctxt,
    chain: &mut RawChain,
    ident: syn::Ident,
    meta: &ParseNestedMeta,
) -> syn::Result<()> {
    let name = ident.to_string();
    if meta.input.peek(syn::Token![=]) || meta.input.peek(syn::token::Paren) {
        ctxt.error_spanned_by(
            &ident,
            format!("`{name}` is a flag: write `{name}` alone, without a value"),
        );
        // The stub `impl Dynamics` still follows, so that the
        // user's calls type-check.
        if name == attr::DYNAMICS {
            chain.dynamics = Some(ident);
        }
        return skip(meta);
    }
    let slot = match name.as_str() {
        attr::DYNAMICS => &mut chain.dynamics,
        _ => &mut chain.normalize_axes,
    };
    if slot.is_some() {
        ctxt.error_spanned_by(&ident, format!("duplicate `{name}`"));
    } else {
        *slot = Some(ident);
    }
    Ok(())
}

/// `key = value` of the chain (`scalar`, `snap`, the file keys), once.
fn parse_key_value(
    ctxt: &Ctxt,
    chain: &mut RawChain,
    ident: syn::Ident,
    meta: &ParseNestedMeta,
) -> syn::Result<()> {
    let name = ident.to_string();
    if !meta.input.peek(syn::Token![=]) {
        ctxt.error_spanned_by(&ident, format!("expected `{name} = ...`"));
        return skip(meta);
    }
    let value: Expr = meta.value()?.parse()?;
    let slot = match name.as_str() {
        attr::SCALAR => &mut chain.scalar,
        attr::SNAP => &mut chain.snap,
        attr::URDF => &mut chain.urdf,
        attr::BASE => &mut chain.base,
        attr::TIP => &mut chain.tip,
        attr::FRAMES => &mut chain.frames,
        _ => &mut chain.file,
    };
    set_once(ctxt, slot, ident, value);
    Ok(())
}

fn parse_joint(
    ctxt: &Ctxt,
    kind: JointKind,
    ident: &syn::Ident,
    meta: &ParseNestedMeta,
) -> syn::Result<RawJoint> {
    let mut joint = RawJoint::empty(kind, ident.span());
    let (required, optional) = attr::joint_keys(kind.keyword());
    let expected: Vec<&str> = required
        .iter()
        .chain(optional)
        .chain(attr::INERTIAL_KEYS)
        .copied()
        .collect();
    meta.parse_nested_meta(|key_meta| {
        let key = ident_of(&key_meta)?;
        let key_name = key.to_string();
        if key_name == attr::PARENT {
            let value: LitStr = key_meta.value()?.parse()?;
            set_once(ctxt, &mut joint.parent, key, value);
            return Ok(());
        }
        if !expected.contains(&key_name.as_str()) {
            report_unknown_joint_key(ctxt, kind, &key, &expected);
            joint.has_unknown_keys = true;
            return skip(&key_meta);
        }
        if !key_meta.input.peek(syn::Token![=]) {
            ctxt.error_spanned_by(&key, format!("expected `{key_name} = ...`"));
            return skip(&key_meta);
        }
        let stream = key_meta.value()?;
        match key_name.as_str() {
            attr::NAME => {
                let value: LitStr = stream.parse()?;
                set_once(ctxt, &mut joint.name, key, value);
            }
            _ => {
                let value: Expr = stream.parse()?;
                let slot = match key_name.as_str() {
                    attr::OMEGA => &mut joint.omega,
                    attr::Q => &mut joint.q,
                    attr::V => &mut joint.v,
                    attr::PITCH => &mut joint.pitch,
                    attr::VELOCITY_LIMIT => &mut joint.velocity_limit,
                    attr::EFFORT_LIMIT => &mut joint.effort_limit,
                    attr::MASS => &mut joint.mass,
                    attr::COM => &mut joint.com,
                    attr::INERTIA => &mut joint.inertia,
                    attr::ARMATURE => &mut joint.armature,
                    _ => &mut joint.limits,
                };
                set_once(ctxt, slot, key, value);
            }
        }
        Ok(())
    })?;
    Ok(joint)
}

/// The error for `key`, which a joint of `kind` does not have (its keys
/// are `expected`): another kind's key, a synonym of one of its own, or
/// unknown (listed with `parent`, which a tree's joints have).
fn report_unknown_joint_key(ctxt: &Ctxt, kind: JointKind, key: &syn::Ident, expected: &[&str]) {
    let key_name = key.to_string();
    let found = key_name.as_str();
    let is_other_kinds_key = [attr::OMEGA, attr::Q, attr::V, attr::PITCH].contains(&found);
    if is_other_kinds_key {
        ctxt.error_spanned_by(
            key,
            format!(
                "a {} joint has no key `{found}`; expected {}",
                kind.keyword(),
                attr::list(expected, " or ")
            ),
        );
    } else if let Some(meant) = attr::synonym(found).filter(|k| expected.contains(k)) {
        ctxt.error_spanned_by(
            key,
            format!(
                "unknown joint key `{found}`; the {} is `{meant}`",
                attr::describe(meant)
            ),
        );
    } else {
        // `parent` is read by `parse_joint` first (a tree's joints have it).
        let listed: Vec<&str> = expected.iter().copied().chain([attr::PARENT]).collect();
        unknown(ctxt, key, "joint key", &listed);
    }
}

fn parse_home_pose(
    ctxt: &Ctxt,
    ident: &syn::Ident,
    meta: &ParseNestedMeta,
) -> syn::Result<RawHomePose> {
    let mut home_pose = RawHomePose {
        span: ident.span(),
        rotation: None,
        translation: None,
    };
    meta.parse_nested_meta(|key_meta| {
        let key = ident_of(&key_meta)?;
        let slot = match key.to_string().as_str() {
            attr::ROTATION => &mut home_pose.rotation,
            attr::TRANSLATION => &mut home_pose.translation,
            _ => {
                unknown(ctxt, &key, "g0 key", attr::G0_KEYS);
                return skip(&key_meta);
            }
        };
        if !key_meta.input.peek(syn::Token![=]) {
            ctxt.error_spanned_by(&key, format!("expected `{key} = [...]`"));
            return skip(&key_meta);
        }
        let value: Expr = key_meta.value()?.parse()?;
        set_once(ctxt, slot, key, value);
        Ok(())
    })?;
    Ok(home_pose)
}

/// Reads `analytic_ik` or `analytic_ik(free = ["joint", ..], angle_tolerance
/// = .., distance_tolerance = ..)` (each key optional).
///
/// # Errors
/// A syntax error syn cannot recover from.
fn parse_analytic_ik(
    ctxt: &Ctxt,
    key: syn::Ident,
    meta: &ParseNestedMeta,
) -> syn::Result<RawAnalyticIk> {
    let mut request = RawAnalyticIk {
        key,
        free: Vec::new(),
        angle_tolerance: None,
        distance_tolerance: None,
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
        let tolerance = if inner.path.is_ident(attr::ANGLE_TOLERANCE) {
            Some(&mut request.angle_tolerance)
        } else if inner.path.is_ident(attr::DISTANCE_TOLERANCE) {
            Some(&mut request.distance_tolerance)
        } else {
            None
        };
        if let Some(slot) = tolerance {
            let key = ident_of(&inner)?;
            if !inner.input.peek(syn::Token![=]) {
                ctxt.error_spanned_by(&key, format!("expected `{key} = ..` with a number"));
                return Ok(());
            }
            let value: Expr = inner.value()?.parse()?;
            set_once(ctxt, slot, key, value);
            return Ok(());
        }
        if !inner.path.is_ident(attr::FREE) {
            ctxt.error_spanned_by(
                &inner.path,
                format!(
                    "unknown `analytic_ik` key; expected {}",
                    attr::list(attr::ANALYTIC_IK_KEYS, " or ")
                ),
            );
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

fn parse_frame(ctxt: &Ctxt, ident: &syn::Ident, meta: &ParseNestedMeta) -> syn::Result<RawFrame> {
    let mut frame = RawFrame {
        span: ident.span(),
        name: None,
        parent: None,
        home_pose: None,
    };
    meta.parse_nested_meta(|key_meta| {
        let key = ident_of(&key_meta)?;
        match key.to_string().as_str() {
            attr::G0 => {
                if !key_meta.input.peek(syn::token::Paren) {
                    ctxt.error_spanned_by(&key, "expected `g0(...)` with its keys");
                    return skip(&key_meta);
                }
                let home_pose = parse_home_pose(ctxt, &key, &key_meta)?;
                if frame.home_pose.is_some() {
                    ctxt.error_spanned_by(&key, "duplicate `g0`");
                } else {
                    frame.home_pose = Some(home_pose);
                }
            }
            attr::NAME | attr::PARENT => {
                if !key_meta.input.peek(syn::Token![=]) {
                    ctxt.error_spanned_by(&key, format!("expected `{key} = \"...\"`"));
                    return skip(&key_meta);
                }
                let value: LitStr = key_meta.value()?.parse()?;
                let slot = match key.to_string().as_str() {
                    attr::NAME => &mut frame.name,
                    _ => &mut frame.parent,
                };
                set_once(ctxt, slot, key, value);
            }
            _ => {
                unknown(ctxt, &key, "frame key", attr::FRAME_KEYS);
                skip(&key_meta)?;
            }
        }
        Ok(())
    })?;
    Ok(frame)
}
