//! Stage 2 for a tree written in the attribute: joints with `parent = ".."`
//! and `frame(name = "..", parent = "..", g0(..))` items into a checked
//! [`Tree`], with the joint rules and snapping of a chain and the rules of
//! a tree below, every mistake reported.
//!
//! A joint or frame without `parent` is on the base. θ holds the joints in
//! the order listed; a parent must be listed before its children.

use proc_macro2::Span;

use super::{Field, Validator};
use crate::attr;
use crate::ctxt::Ctxt;
use crate::model::{Frame, HomePose, Term, Tree, TreeJoint};
use crate::parse::{KeyValue, RawChain};

/// Checks the tree of `raw` against the struct's `fields`; `None` if
/// anything is wrong (the reasons are in `ctxt`).
pub fn validate_tree(
    ctxt: &Ctxt,
    raw: &RawChain,
    fields: &[Field],
    call_site: Span,
) -> Option<Tree> {
    let mut validator = Validator::new(ctxt, fields);
    validator.settings(raw);
    if raw.span.is_some() && !raw.has_unknown_items {
        super::check_has_joints(ctxt, raw, call_site);
    }
    let joints: Vec<_> = (raw.joints.iter().enumerate())
        .map(|(index, joint)| validator.joint(index, joint))
        .collect();
    check_no_top_level_g0(ctxt, raw);
    let names: Vec<Option<String>> = raw
        .joints
        .iter()
        .map(|joint| joint.name.as_ref().map(|kv| kv.value.value()))
        .collect();
    check_unique(ctxt, raw.joints.iter().map(|j| j.name.as_ref()), "joint");
    check_unique(
        ctxt,
        raw.tree_frames.iter().map(|f| f.name.as_ref()),
        "frame",
    );
    let parents: Vec<Option<Option<usize>>> = raw
        .joints
        .iter()
        .enumerate()
        .map(|(index, joint)| {
            resolve_joint_parent(ctxt, &raw.joints, &names, index, joint.parent.as_ref())
        })
        .collect();
    let frames = validator.frames(raw, &names);
    if ctxt.has_errors() {
        return None;
    }
    let joints: Vec<TreeJoint> = joints
        .into_iter()
        .zip(parents)
        .map(|(joint, parent)| {
            Some(TreeJoint {
                joint: joint?,
                parent: parent?,
                mimic: None,
            })
        })
        .collect::<Option<_>>()?;
    let frames: Vec<Frame> = frames
        .into_iter()
        .map(|(name, parent, home_pose)| {
            Some(Frame {
                name: name?,
                parent: parent?,
                home_pose: home_pose?,
            })
        })
        .collect::<Option<_>>()?;
    let tree = Tree {
        scalar: validator.scalar,
        joints,
        frames,
        parameters: validator.parameters,
        snap: validator.snap,
    };
    check_every_joint_moves_a_frame(ctxt, raw, &tree);
    (!ctxt.has_errors()).then(|| tree.snapped_in_joint_frames())
}

/// A frame as checked: its name, its parent (`Some(None)` on the base) and
/// its home pose, each `None` where it is wrong.
type CheckedFrame = (Option<String>, Option<Option<usize>>, Option<HomePose>);

impl Validator<'_, '_> {
    /// Each `frame(..)` of `raw` checked: a name, a parent among the joints
    /// `names`, a home pose.
    fn frames(&mut self, raw: &RawChain, names: &[Option<String>]) -> Vec<CheckedFrame> {
        let mut frames = Vec::with_capacity(raw.tree_frames.len());
        for frame in &raw.tree_frames {
            let name = match &frame.name {
                Some(kv) => Some(kv.value.value()),
                None => {
                    self.ctxt.error_at(
                        frame.span,
                        "a frame needs `name = \"...\"`, its name in FRAME_NAMES",
                    );
                    None
                }
            };
            let parent = match &frame.parent {
                Some(kv) => {
                    let label = match &name {
                        Some(name) => format!("frame `{name}`: parent"),
                        None => "frame: parent".to_string(),
                    };
                    find_joint(self.ctxt, names, kv, &label)
                }
                None => Some(None),
            };
            let home_pose = match &frame.home_pose {
                Some(home_pose) => self.home_pose(home_pose),
                None => Some(HomePose {
                    rotation: crate::model::IDENTITY,
                    translation: [Term::Const(0.0), Term::Const(0.0), Term::Const(0.0)],
                }),
            };
            frames.push((name, parent, home_pose));
        }
        frames
    }
}

/// In a tree each frame has its own g0: a top-level one would be ambiguous.
fn check_no_top_level_g0(ctxt: &Ctxt, raw: &RawChain) {
    if let Some(home_pose) = &raw.home_pose {
        ctxt.error_at(
            home_pose.span,
            "a tree has no single g0; give each frame its own: `frame(name = \"..\", parent = \"..\", g0(..))`",
        );
    }
}

/// A name must say which joint or frame it means.
fn check_unique<'a>(
    ctxt: &Ctxt,
    names: impl Iterator<Item = Option<&'a KeyValue<syn::LitStr>>>,
    what: &str,
) {
    let mut seen: Vec<String> = Vec::new();
    for kv in names.flatten() {
        let name = kv.value.value();
        if seen.contains(&name) {
            ctxt.error_spanned_by(
                &kv.value,
                format!("duplicate {what} name `{name}`; a name says which {what} it means"),
            );
        }
        seen.push(name);
    }
}

/// The joint named by `kv`: `Some(Some(index))`, or `None` with an error
/// naming the closest joint.
fn find_joint(
    ctxt: &Ctxt,
    names: &[Option<String>],
    kv: &KeyValue<syn::LitStr>,
    label: &str,
) -> Option<Option<usize>> {
    let wanted = kv.value.value();
    if let Some(index) = names
        .iter()
        .position(|n| n.as_deref() == Some(wanted.as_str()))
    {
        return Some(Some(index));
    }
    let known: Vec<&str> = names.iter().flatten().map(String::as_str).collect();
    let message = match attr::suggest(&wanted, &known) {
        Some(meant) => format!("{label}: no joint `{wanted}`; did you mean `{meant}`?"),
        None if known.is_empty() => {
            format!("{label}: no joint `{wanted}`; no joint has a name (`name = \"..\"`)")
        }
        None => format!(
            "{label}: no joint `{wanted}`; the named joints are {}",
            attr::list(&known, ", ")
        ),
    };
    ctxt.error_spanned_by(&kv.value, message);
    None
}

/// Joint `index`'s parent: it must be a joint listed before it (parents
/// first, so θ's order is the listing's); one that is not is a cycle if its
/// own parents lead back here.
fn resolve_joint_parent(
    ctxt: &Ctxt,
    joints: &[crate::parse::RawJoint],
    names: &[Option<String>],
    index: usize,
    parent: Option<&KeyValue<syn::LitStr>>,
) -> Option<Option<usize>> {
    let Some(kv) = parent else {
        return Some(None);
    };
    let label = super::joint_label(index, names[index].as_deref());
    let found = find_joint(ctxt, names, kv, &format!("{label}: parent"))?;
    let Some(found) = found else {
        return Some(None);
    };
    if found < index {
        return Some(Some(found));
    }
    // Walk up from the parent: back to this joint is a cycle.
    let lookup = |j: usize| -> Option<usize> {
        let name = joints[j].parent.as_ref()?.value.value();
        names
            .iter()
            .position(|n| n.as_deref() == Some(name.as_str()))
    };
    let mut path = vec![index, found];
    let mut at = found;
    while let Some(next) = lookup(at) {
        if next == index {
            path.push(index);
            let names: Vec<String> = path
                .iter()
                .map(|&j| format!("`{}`", names[j].as_deref().unwrap_or("?")))
                .collect();
            ctxt.error_spanned_by(
                &kv.value,
                format!(
                    "the joints {} form a cycle; a tree's joints lead down from the base",
                    names.join(" → ")
                ),
            );
            return None;
        }
        if path.contains(&next) || path.len() > joints.len() {
            break;
        }
        path.push(next);
        at = next;
    }
    ctxt.error_spanned_by(
        &kv.value,
        format!(
            "{label}: its parent `{}` is listed after it; list a tree's joints parents first",
            kv.value.value()
        ),
    );
    None
}

/// Every joint moves a frame: one that moves none would be an entry of θ
/// that changes nothing the tree computes.
fn check_every_joint_moves_a_frame(ctxt: &Ctxt, raw: &RawChain, tree: &Tree) {
    let mut moves = vec![false; tree.joints.len()];
    for frame in &tree.frames {
        for joint in tree.path_to(frame.parent) {
            moves[joint] = true;
        }
    }
    for (index, joint) in raw.joints.iter().enumerate() {
        if !moves[index] {
            let label = super::joint_label(index, tree.joints[index].joint.name.as_deref());
            ctxt.error_at(
                joint.span,
                format!(
                    "{label} moves no frame; put a `frame(.., parent = \"..\")` behind it, or remove it"
                ),
            );
        }
    }
}
