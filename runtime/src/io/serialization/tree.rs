//! serde support for trees (feature `serde`): the chain schema with `parent`
//! and `mimic` on joints and `frames` in place of `g0`. No heap.
//!
//! The schema is documented on [`PoeTree`](crate::PoeTree).

use core::fmt;
use core::marker::PhantomData;

use nalgebra::Vector3;
use serde::de::{self, Deserializer, IgnoredAny, MapAccess, SeqAccess, Visitor};
use serde::ser::{SerializeMap, SerializeSeq, Serializer};
use serde::{Deserialize, Serialize};

use crate::chain::joint::Joint;
use crate::chain::tree::poe_tree::{Mimic, PoeTree, TreeFrame, TreeJoint};
use crate::geometry::se3::Se3;
use crate::io::serialization::chain::{
    joint_entries, read_joint, serialize_joint_entries, set_once, Key, Name, UncheckedPose,
    JOINT_FIELDS,
};
use crate::scalar::real::Real;

/// The keys of a tree map.
const TREE_FIELDS: &[&str] = &["joints", "frames"];
/// Every key a tree joint map may have: a chain joint's, `parent`, `mimic`.
const TREE_JOINT_FIELDS: &[&str] = &{
    let mut keys = ["parent"; JOINT_FIELDS.len() + 2];
    let mut i = 0;
    while i < JOINT_FIELDS.len() {
        keys[i] = JOINT_FIELDS[i];
        i += 1;
    }
    keys[JOINT_FIELDS.len() + 1] = "mimic";
    keys
};
/// The keys of a mimic map.
const MIMIC_FIELDS: &[&str] = &["joint", "multiplier", "offset"];
/// The keys of a frame map.
const FRAME_FIELDS: &[&str] = &["name", "parent", "g0"];

// ---------------------------------------------------------------- Mimic

/// `{ "joint": master, "multiplier": m, "offset": b }`.
impl<T: Real + Serialize> Serialize for Mimic<T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(3))?;
        map.serialize_entry("joint", &self.master)?;
        map.serialize_entry("multiplier", &self.multiplier)?;
        map.serialize_entry("offset", &self.offset)?;
        map.end()
    }
}

/// `joint` required; `multiplier` (1) and `offset` (0) optional.
impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Mimic<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct MimicVisitor<T>(PhantomData<T>);

        impl<'de, T: Real + Deserialize<'de>> Visitor<'de> for MimicVisitor<T> {
            type Value = Mimic<T>;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a mimic map with `joint` and optional `multiplier` and `offset`")
            }

            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Mimic<T>, A::Error> {
                let mut master: Option<usize> = None;
                let mut multiplier: Option<T> = None;
                let mut offset: Option<T> = None;
                while let Some(key) = map.next_key_seed(Key {
                    fields: MIMIC_FIELDS,
                })? {
                    match key {
                        0 => set_once(&mut master, map.next_value()?, "joint")?,
                        1 => set_once(&mut multiplier, map.next_value()?, "multiplier")?,
                        _ => set_once(&mut offset, map.next_value()?, "offset")?,
                    }
                }
                Ok(Mimic::new(
                    master.ok_or_else(|| de::Error::missing_field("joint"))?,
                    multiplier.unwrap_or_else(T::one),
                    offset.unwrap_or_else(T::zero),
                ))
            }
        }

        deserializer.deserialize_map(MimicVisitor(PhantomData))
    }
}

// ---------------------------------------------------------------- TreeJoint

/// A chain joint's map with `parent` and `mimic` when the joint has them.
impl<T: Real + Serialize> Serialize for TreeJoint<T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serialize_tree_joint(self, None, serializer)
    }
}

/// A tree joint's map, with `name` first if it has one.
pub(crate) fn serialize_tree_joint<T: Real + Serialize, S: Serializer>(
    joint: &TreeJoint<T>,
    name: Option<&str>,
    serializer: S,
) -> Result<S::Ok, S::Error> {
    let entries = joint_entries(&joint.joint)
        + usize::from(name.is_some())
        + usize::from(joint.parent.is_some())
        + usize::from(joint.mimic.is_some());
    let mut map = serializer.serialize_map(Some(entries))?;
    if let Some(name) = name {
        map.serialize_entry("name", name)?;
    }
    serialize_joint_entries(&joint.joint, &mut map)?;
    if let Some(parent) = &joint.parent {
        map.serialize_entry("parent", parent)?;
    }
    if let Some(mimic) = &joint.mimic {
        map.serialize_entry("mimic", mimic)?;
    }
    map.end()
}

/// A chain joint's map plus optional `parent` (an index) and `mimic`.
impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for TreeJoint<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct TreeJointVisitor<T>(PhantomData<T>);

        impl<'de, T: Real + Deserialize<'de>> Visitor<'de> for TreeJointVisitor<T> {
            type Value = TreeJoint<T>;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(
                    "a joint map with a `type` (\"revolute\", \"prismatic\" or \"helical\")",
                )
            }

            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<TreeJoint<T>, A::Error> {
                read_tree_joint(map).map(|(joint, _)| joint)
            }
        }

        deserializer.deserialize_map(TreeJointVisitor(PhantomData))
    }
}

/// Reads a tree joint's map; returns the joint and its name, if it has one.
pub(crate) fn read_tree_joint<'de, T: Real + Deserialize<'de>, A: MapAccess<'de>>(
    map: A,
) -> Result<(TreeJoint<T>, Option<Name>), A::Error> {
    let mut parent: Option<usize> = None;
    let mut mimic: Option<Mimic<T>> = None;
    let (joint, name) = read_joint(map, TREE_JOINT_FIELDS, |key, map: &mut A| {
        if key == "parent" {
            set_once(&mut parent, map.next_value()?, "parent")
        } else {
            set_once(&mut mimic, map.next_value()?, "mimic")
        }
    })?;
    let joint = TreeJoint {
        joint,
        parent,
        mimic,
    };
    Ok((joint, name))
}

// ---------------------------------------------------------------- TreeFrame

/// `{ "parent": j, "g0": { .. } }`, `parent` left out for a frame on the base.
impl<T: Real + Serialize> Serialize for TreeFrame<T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serialize_frame(self, None, serializer)
    }
}

/// A frame's map, with `name` first if it has one.
pub(crate) fn serialize_frame<T: Real + Serialize, S: Serializer>(
    frame: &TreeFrame<T>,
    name: Option<&str>,
    serializer: S,
) -> Result<S::Ok, S::Error> {
    let entries = 1 + usize::from(name.is_some()) + usize::from(frame.parent.is_some());
    let mut map = serializer.serialize_map(Some(entries))?;
    if let Some(name) = name {
        map.serialize_entry("name", name)?;
    }
    if let Some(parent) = &frame.parent {
        map.serialize_entry("parent", parent)?;
    }
    map.serialize_entry("g0", &frame.home_pose)?;
    map.end()
}

/// Reads a frame's map; returns the frame and its name, if it has one.
pub(crate) fn read_frame<'de, T: Real + Deserialize<'de>, A: MapAccess<'de>>(
    mut map: A,
) -> Result<(TreeFrame<T>, Option<Name>), A::Error> {
    let mut name: Option<Name> = None;
    let mut parent: Option<usize> = None;
    let mut home_pose: Option<UncheckedPose<T>> = None;
    while let Some(key) = map.next_key_seed(Key {
        fields: FRAME_FIELDS,
    })? {
        match key {
            0 => set_once(&mut name, map.next_value()?, "name")?,
            1 => set_once(&mut parent, map.next_value()?, "parent")?,
            _ => set_once(&mut home_pose, map.next_value()?, "g0")?,
        }
    }
    let home_pose = home_pose.map_or_else(Se3::identity, |pose| pose.0);
    Ok((TreeFrame::new(parent, home_pose), name))
}

/// Optional `name` (not kept), `parent` (the base) and `g0` (identity); g0
/// is checked by the tree, which names the frame.
impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for TreeFrame<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct FrameVisitor<T>(PhantomData<T>);

        impl<'de, T: Real + Deserialize<'de>> Visitor<'de> for FrameVisitor<T> {
            type Value = TreeFrame<T>;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a frame map with optional `name`, `parent` and `g0`")
            }

            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<TreeFrame<T>, A::Error> {
                read_frame(map).map(|(frame, _)| frame)
            }
        }

        deserializer.deserialize_map(FrameVisitor(PhantomData))
    }
}

// ---------------------------------------------------------------- PoeTree

/// Writes `items` as a sequence.
pub(crate) struct Items<'a, X>(pub(crate) &'a [X]);

impl<X: Serialize> Serialize for Items<'_, X> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut seq = serializer.serialize_seq(Some(self.0.len()))?;
        for item in self.0 {
            seq.serialize_element(item)?;
        }
        seq.end()
    }
}

/// `{ "joints": [...], "frames": [...] }`.
impl<T: Real + Serialize, const N: usize, const F: usize, const J: usize> Serialize
    for PoeTree<T, N, F, J>
{
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(2))?;
        map.serialize_entry("joints", &Items(self.joints()))?;
        map.serialize_entry("frames", &Items(self.frames()))?;
        map.end()
    }
}

/// The schema documented on [`PoeTree`]: `joints` (exactly `J`) and
/// `frames` (exactly `F`) required; then the checks of [`PoeTree::new`],
/// whose [`TreeError`](crate::TreeError) message becomes the error.
impl<'de, T: Real + Deserialize<'de>, const N: usize, const F: usize, const J: usize>
    Deserialize<'de> for PoeTree<T, N, F, J>
{
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_map(TreeVisitor(PhantomData))
    }
}

struct TreeVisitor<T, const N: usize, const F: usize, const J: usize>(PhantomData<T>);

impl<'de, T: Real + Deserialize<'de>, const N: usize, const F: usize, const J: usize> Visitor<'de>
    for TreeVisitor<T, N, F, J>
{
    type Value = PoeTree<T, N, F, J>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "a tree map with `joints` ({J} joints) and `frames` ({F} frames)"
        )
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<PoeTree<T, N, F, J>, A::Error> {
        let (joints, frames) =
            read_tree::<A, Exactly<TreeJoint<T>, J>, Exactly<TreeFrame<T>, F>>(map)?;
        PoeTree::new(joints.0, frames.0).map_err(de::Error::custom)
    }
}

/// Reads a tree map's `joints` (as `J`) and `frames` (as `F`), both
/// required.
pub(crate) fn read_tree<'de, A, J, F>(mut map: A) -> Result<(J, F), A::Error>
where
    A: MapAccess<'de>,
    J: Deserialize<'de>,
    F: Deserialize<'de>,
{
    let mut joints: Option<J> = None;
    let mut frames: Option<F> = None;
    while let Some(key) = map.next_key_seed(Key {
        fields: TREE_FIELDS,
    })? {
        match key {
            0 => set_once(&mut joints, map.next_value()?, "joints")?,
            _ => set_once(&mut frames, map.next_value()?, "frames")?,
        }
    }
    let joints = joints.ok_or_else(|| de::Error::missing_field("joints"))?;
    let frames = frames.ok_or_else(|| de::Error::missing_field("frames"))?;
    Ok((joints, frames))
}

/// A placeholder to fill arrays before reading into them.
trait Blank {
    fn blank() -> Self;
    /// What the array holds, for messages.
    const WHAT: &'static str;
}

impl<T: Real> Blank for TreeJoint<T> {
    fn blank() -> Self {
        TreeJoint::new(Joint::prismatic(Vector3::zeros()), None)
    }
    const WHAT: &'static str = "joints";
}

impl<T: Real> Blank for TreeFrame<T> {
    fn blank() -> Self {
        TreeFrame::new(None, Se3::identity())
    }
    const WHAT: &'static str = "frames";
}

/// Exactly `L` items, read into an array on the stack.
struct Exactly<X, const L: usize>([X; L]);

impl<'de, X: Deserialize<'de> + Blank, const L: usize> Deserialize<'de> for Exactly<X, L> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct ExactlyVisitor<X, const L: usize>(PhantomData<X>);

        impl<'de, X: Deserialize<'de> + Blank, const L: usize> Visitor<'de> for ExactlyVisitor<X, L> {
            type Value = Exactly<X, L>;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, "an array of {L} {}", X::WHAT)
            }

            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Exactly<X, L>, A::Error> {
                let mut items: [X; L] = core::array::from_fn(|_| X::blank());
                for (index, slot) in items.iter_mut().enumerate() {
                    *slot = seq
                        .next_element()?
                        .ok_or_else(|| de::Error::invalid_length(index, &self))?;
                }
                let mut found = L;
                while seq.next_element::<IgnoredAny>()?.is_some() {
                    found += 1;
                }
                if found != L {
                    return Err(de::Error::invalid_length(found, &self));
                }
                Ok(Exactly(items))
            }
        }

        deserializer.deserialize_seq(ExactlyVisitor(PhantomData))
    }
}

#[cfg(test)]
mod tests {
    extern crate std;

    use super::*;
    use crate::chain::error::TreeError;
    use crate::chain::tree::tree_trait::Tree;
    use nalgebra::Matrix3;
    use std::string::{String, ToString};

    const GRIPPER: &str = r#"{
        "joints": [
            { "type": "revolute", "name": "waist", "omega": [0, 0, 1], "q": [0, 0, 0] },
            { "type": "prismatic", "name": "left", "parent": 0, "v": [0, 1, 0], "limits": [0, 0.04] },
            { "type": "prismatic", "name": "right", "parent": 0, "v": [0, -1, 0],
              "mimic": { "joint": 1, "multiplier": 1, "offset": 0 } }
        ],
        "frames": [
            { "name": "left_finger", "parent": 1, "g0": { "translation": [0, 0.1, 0] } },
            { "name": "right_finger", "parent": 2, "g0": { "translation": [0, -0.1, 0] } }
        ]
    }"#;

    fn gripper() -> PoeTree<f64, 2, 2, 3> {
        let at = |y: f64| Se3::from_parts(Matrix3::identity(), Vector3::new(0.0, y, 0.0));
        PoeTree::new(
            [
                TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None),
                TreeJoint::new(
                    Joint::prismatic(Vector3::y()).with_limits(0.0, 0.04),
                    Some(0),
                ),
                TreeJoint::new(Joint::prismatic(-Vector3::y()), Some(0))
                    .mimicking(Mimic::new(1, 1.0, 0.0)),
            ],
            [
                TreeFrame::new(Some(1), at(0.1)),
                TreeFrame::new(Some(2), at(-0.1)),
            ],
        )
        .unwrap()
    }

    fn error_of<X: for<'de> Deserialize<'de> + fmt::Debug>(json: &str) -> String {
        serde_json::from_str::<X>(json).unwrap_err().to_string()
    }

    #[test]
    fn tree_reads_the_documented_example_and_round_trips() {
        let tree: PoeTree<f64, 2, 2, 3> = serde_json::from_str(GRIPPER).unwrap();
        assert_eq!(tree, gripper());
        let text = serde_json::to_string(&tree).unwrap();
        assert_eq!(
            serde_json::from_str::<PoeTree<f64, 2, 2, 3>>(&text).unwrap(),
            tree
        );
        let joint = serde_json::to_string(&tree.joints()[2]).unwrap();
        assert_eq!(
            joint,
            r#"{"type":"prismatic","v":[0.0,-1.0,0.0],"parent":0,"mimic":{"joint":1,"multiplier":1.0,"offset":0.0}}"#
        );
        assert_eq!(
            Tree::joint_limits(&tree),
            [None, Some([0.0, 0.04])],
            "the mimic's limits are not θ's"
        );
    }

    #[test]
    fn mimic_and_frame_defaults() {
        let mimic: Mimic<f64> = serde_json::from_str(r#"{ "joint": 3 }"#).unwrap();
        assert_eq!(mimic, Mimic::new(3, 1.0, 0.0));
        let frame: TreeFrame<f32> = serde_json::from_str("{}").unwrap();
        assert_eq!(frame, TreeFrame::new(None, Se3::identity()));
    }

    #[test]
    fn tree_errors() {
        let slide = r#"{ "type": "prismatic", "v": [1, 0, 0] }"#;
        let cases = [
            (
                std::format!(r#"{{ "joints": [{slide}], "frames": [] }}"#),
                "invalid length 1, expected an array of 2 joints",
            ),
            (
                std::format!(r#"{{ "joints": [{slide}, {slide}] }}"#),
                "missing field `frames`",
            ),
            (
                std::format!(r#"{{ "joints": [{slide}, {slide}], "frames": [{{}}], "g0": {{}} }}"#),
                "unknown field `g0`, expected `joints` or `frames`",
            ),
            (
                std::format!(
                    r#"{{ "joints": [{slide}, {{ "type": "prismatic", "v": [1, 0, 0], "parent": 1 }}], "frames": [{{}}] }}"#
                ),
                "joint 2: parent 1 (an index from 0) must be an earlier joint",
            ),
            (
                std::format!(
                    r#"{{ "joints": [{slide}, {{ "type": "prismatic", "v": [1, 0, 0], "mimic": {{ "joint": 0 }} }}], "frames": [{{}}] }}"#
                ),
                "expected 2 joints that are not mimic joints (the length of theta), found 1",
            ),
            (
                std::format!(
                    r#"{{ "joints": [{slide}, {{ "type": "prismatic", "v": [1, 0, 0], "mimic": {{ "master": 0 }} }}], "frames": [{{}}] }}"#
                ),
                "unknown field `master`, expected one of `joint`, `multiplier`, `offset`",
            ),
            (
                std::format!(
                    r#"{{ "joints": [{slide}, {slide}], "frames": [{{ "parent": 5 }}] }}"#
                ),
                "frame 1: parent 5 (an index from 0) is not a joint of the tree",
            ),
            (
                std::format!(
                    r#"{{ "joints": [{slide}, {slide}], "frames": [{{ "g0": {{ "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, -1]] }} }}] }}"#
                ),
                "frame 1: g0: rotation has determinant -1",
            ),
            (
                std::format!(
                    r#"{{ "joints": [{slide}, {{ "type": "prismatic", "v": [1, 0, 0], "axis": 1 }}], "frames": [{{}}] }}"#
                ),
                "unknown field `axis`",
            ),
        ];
        for (json, expected) in cases {
            let message = error_of::<PoeTree<f64, 2, 1>>(&json);
            assert!(message.starts_with(expected), "{json}: {message}");
        }
        // The check is PoeTree::new's, error for error.
        let expected = TreeError::IndependentJoints {
            expected: 2,
            found: 1,
        };
        assert!(
            error_of::<PoeTree<f64, 2, 1>>(&std::format!(
                r#"{{ "joints": [{slide}, {{ "type": "prismatic", "v": [1, 0, 0], "mimic": {{ "joint": 0 }} }}], "frames": [{{}}] }}"#
            ))
            .starts_with(&expected.to_string())
        );
    }
}
