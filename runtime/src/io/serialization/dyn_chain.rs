//! serde support for the run-time chains and trees (features `serde` and
//! `std`): the schemas of `PoeChain` and `PoeTree`, read and written by the
//! same code, with any number of joints and frames, and names kept.

use std::format;
use std::string::String;
use std::vec::Vec;

use core::fmt;
use core::marker::PhantomData;

use serde::de::{self, Deserializer, MapAccess, Visitor};
use serde::ser::{SerializeMap, SerializeSeq, Serializer};
use serde::{Deserialize, Serialize};

use crate::chain::joint::Joint;
use crate::chain::serial::dyn_chain::DynChain;
use crate::chain::tree::dyn_tree::DynTree;
use crate::chain::tree::poe_tree::{TreeFrame, TreeJoint};
use crate::io::serialization::chain::{
    joint_entries, read_chain, read_joint, serialize_joint_entries, Name, JOINT_FIELDS,
};
use crate::io::serialization::tree::{
    read_frame, read_tree, read_tree_joint, serialize_frame, serialize_tree_joint,
};
use crate::scalar::real::Real;

// ---------------------------------------------------------------- names

/// An item of a chain or tree map that reads with its optional `name`.
trait ReadNamed<'de>: Sized {
    /// What the map is, for messages.
    const EXPECTING: &'static str;

    fn read<A: MapAccess<'de>>(map: A) -> Result<(Self, Option<Name>), A::Error>;
}

impl<'de, T: Real + Deserialize<'de>> ReadNamed<'de> for Joint<T> {
    const EXPECTING: &'static str =
        "a joint map with a `type` (\"revolute\", \"prismatic\" or \"helical\")";

    fn read<A: MapAccess<'de>>(map: A) -> Result<(Self, Option<Name>), A::Error> {
        read_joint(map, JOINT_FIELDS, |key, _| {
            Err(de::Error::unknown_field(key, JOINT_FIELDS))
        })
    }
}

impl<'de, T: Real + Deserialize<'de>> ReadNamed<'de> for TreeJoint<T> {
    const EXPECTING: &'static str =
        "a joint map with a `type` (\"revolute\", \"prismatic\" or \"helical\")";

    fn read<A: MapAccess<'de>>(map: A) -> Result<(Self, Option<Name>), A::Error> {
        read_tree_joint(map)
    }
}

impl<'de, T: Real + Deserialize<'de>> ReadNamed<'de> for TreeFrame<T> {
    const EXPECTING: &'static str = "a frame map with optional `name`, `parent` and `g0`";

    fn read<A: MapAccess<'de>>(map: A) -> Result<(Self, Option<Name>), A::Error> {
        read_frame(map)
    }
}

/// An item and its name, if it has one.
struct Named<X>(X, Option<String>);

impl<'de, X: ReadNamed<'de>> Deserialize<'de> for Named<X> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct NamedVisitor<X>(PhantomData<X>);

        impl<'de, X: ReadNamed<'de>> Visitor<'de> for NamedVisitor<X> {
            type Value = Named<X>;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(X::EXPECTING)
            }

            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Named<X>, A::Error> {
                let (item, name) = X::read(map)?;
                Ok(Named(item, name.map(|name| name.0)))
            }
        }

        deserializer.deserialize_map(NamedVisitor(PhantomData))
    }
}

/// `name`, or `prefix_{index + 1}` (the default names) if there is none.
fn name_or_default(name: Option<String>, prefix: &str, index: usize) -> String {
    name.unwrap_or_else(|| format!("{prefix}_{}", index + 1))
}

// ---------------------------------------------------------------- DynChain

/// A chain joint's map with its `name` first.
struct NamedJoint<'a, T: Real>(&'a Joint<T>, &'a str);

impl<T: Real + Serialize> Serialize for NamedJoint<'_, T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(1 + joint_entries(self.0)))?;
        map.serialize_entry("name", self.1)?;
        serialize_joint_entries(self.0, &mut map)?;
        map.end()
    }
}

/// The schema of [`PoeChain`](crate::PoeChain) (`{ "joints": [...], "g0":
/// {...} }`), each joint with its `name`.
impl<T: Real + Serialize> Serialize for DynChain<T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        struct Joints<'a, T: Real>(&'a DynChain<T>);

        impl<T: Real + Serialize> Serialize for Joints<'_, T> {
            fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                let chain = self.0;
                let mut seq = serializer.serialize_seq(Some(chain.dof()))?;
                for (joint, name) in chain.joints().iter().zip(chain.joint_names()) {
                    seq.serialize_element(&NamedJoint(joint, name))?;
                }
                seq.end()
            }
        }

        let mut map = serializer.serialize_map(Some(2))?;
        map.serialize_entry("joints", &Joints(self))?;
        map.serialize_entry("g0", self.home_pose())?;
        map.end()
    }
}

/// The schema of [`PoeChain`](crate::PoeChain) with any number of joints:
/// `joints` required, `g0` optional (identity), a joint's `name` kept (the
/// default name where it has none); then the checks of [`DynChain::new`],
/// whose [`ChainError`](crate::ChainError) message becomes the error.
impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for DynChain<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct ChainVisitor<T>(PhantomData<T>);

        impl<'de, T: Real + Deserialize<'de>> Visitor<'de> for ChainVisitor<T> {
            type Value = DynChain<T>;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a chain map with `joints` and an optional `g0`")
            }

            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<DynChain<T>, A::Error> {
                let (joints, home_pose) = read_chain::<A, Vec<Named<Joint<T>>>, T>(map)?;
                let (joints, names): (Vec<_>, Vec<_>) = joints
                    .into_iter()
                    .enumerate()
                    .map(|(i, Named(joint, name))| (joint, name_or_default(name, "joint", i)))
                    .unzip();
                DynChain::new(joints, home_pose)
                    .map(|chain| chain.with_joint_names(names))
                    .map_err(de::Error::custom)
            }
        }

        deserializer.deserialize_map(ChainVisitor(PhantomData))
    }
}

// ---------------------------------------------------------------- DynTree

/// A tree joint's map with its `name` first if it has one.
struct NamedTreeJoint<'a, T: Real>(&'a TreeJoint<T>, Option<&'a str>);

impl<T: Real + Serialize> Serialize for NamedTreeJoint<'_, T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serialize_tree_joint(self.0, self.1, serializer)
    }
}

/// A frame's map with its `name` first.
struct NamedFrame<'a, T: Real>(&'a TreeFrame<T>, &'a str);

impl<T: Real + Serialize> Serialize for NamedFrame<'_, T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serialize_frame(self.0, Some(self.1), serializer)
    }
}

/// The schema of [`PoeTree`](crate::PoeTree) (`{ "joints": [...],
/// "frames": [...] }`), each independent joint and each frame with its
/// `name`.
impl<T: Real + Serialize> Serialize for DynTree<T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        struct Joints<'a, T: Real>(&'a DynTree<T>);

        impl<T: Real + Serialize> Serialize for Joints<'_, T> {
            fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                let tree = self.0;
                let mut seq = serializer.serialize_seq(Some(tree.joints().len()))?;
                let mut names = tree.joint_names().iter();
                for joint in tree.joints() {
                    // The independent joints come in θ order, as their names.
                    let name = match joint.mimic {
                        None => names.next().map(String::as_str),
                        Some(_) => None,
                    };
                    seq.serialize_element(&NamedTreeJoint(joint, name))?;
                }
                seq.end()
            }
        }

        struct Frames<'a, T: Real>(&'a DynTree<T>);

        impl<T: Real + Serialize> Serialize for Frames<'_, T> {
            fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                let tree = self.0;
                let mut seq = serializer.serialize_seq(Some(tree.frames().len()))?;
                for (frame, name) in tree.frames().iter().zip(tree.frame_names()) {
                    seq.serialize_element(&NamedFrame(frame, name))?;
                }
                seq.end()
            }
        }

        let mut map = serializer.serialize_map(Some(2))?;
        map.serialize_entry("joints", &Joints(self))?;
        map.serialize_entry("frames", &Frames(self))?;
        map.end()
    }
}

/// The schema of [`PoeTree`](crate::PoeTree) with any number of joints and
/// frames: `joints` and `frames` required, the names of the independent
/// joints and of the frames kept (the default names where there are none;
/// a mimic joint's name is accepted and not kept); then the checks of
/// [`DynTree::new`], whose [`TreeError`](crate::TreeError) message becomes
/// the error.
impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for DynTree<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct TreeVisitor<T>(PhantomData<T>);

        impl<'de, T: Real + Deserialize<'de>> Visitor<'de> for TreeVisitor<T> {
            type Value = DynTree<T>;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a tree map with `joints` and `frames`")
            }

            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<DynTree<T>, A::Error> {
                let (joints, frames) =
                    read_tree::<A, Vec<Named<TreeJoint<T>>>, Vec<Named<TreeFrame<T>>>>(map)?;
                let mut joint_names = Vec::new();
                let joints = joints
                    .into_iter()
                    .map(|Named(joint, name)| {
                        if joint.mimic.is_none() {
                            let index = joint_names.len();
                            joint_names.push(name_or_default(name, "joint", index));
                        }
                        joint
                    })
                    .collect();
                let (frames, frame_names): (Vec<_>, Vec<_>) = frames
                    .into_iter()
                    .enumerate()
                    .map(|(k, Named(frame, name))| (frame, name_or_default(name, "frame", k)))
                    .unzip();
                DynTree::new(joints, frames)
                    .map(|tree| {
                        tree.with_joint_names(joint_names)
                            .with_frame_names(frame_names)
                    })
                    .map_err(de::Error::custom)
            }
        }

        deserializer.deserialize_map(TreeVisitor(PhantomData))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::serial::poe::PoeChain;
    use crate::chain::tree::poe_tree::PoeTree;
    use crate::geometry::se3::Se3;
    use crate::test_util::{random_chain, random_tree, Kind, Rng};
    use std::string::ToString;

    #[test]
    fn chains_cross_between_fixed_and_run_time_sizes() {
        let mut rng = Rng::new(110);
        for _ in 0..10 {
            // (serde_json parses floats to within an ulp: the oracle is the
            // same text read by the fixed-size schema.)
            let written = random_chain::<6>(&mut rng, &[Kind::Any]);
            // A PoeChain's JSON reads as a DynChain of 6 joints, default names.
            let json = serde_json::to_string(&written).unwrap();
            let fixed: PoeChain<f64, 6> = serde_json::from_str(&json).unwrap();
            let dynamic: DynChain<f64> = serde_json::from_str(&json).unwrap();
            assert_eq!(dynamic, DynChain::from(fixed));
            // A DynChain's JSON (names written) reads as the PoeChain.
            let named = dynamic.with_joint_names((0..6).map(|i| format!("j{i}")).collect());
            let json = serde_json::to_string(&named).unwrap();
            let fixed: PoeChain<f64, 6> = serde_json::from_str(&json).unwrap();
            let dynamic: DynChain<f64> = serde_json::from_str(&json).unwrap();
            assert_eq!(
                dynamic,
                DynChain::from(fixed).with_joint_names(named.joint_names().to_vec())
            );
            // The same document: written again, the same values and names.
            assert_eq!(
                serde_json::to_value(&named).unwrap(),
                serde_json::to_value(&dynamic).unwrap()
            );
            // Not as a PoeChain of another length.
            assert!(serde_json::from_str::<PoeChain<f64, 5>>(&json).is_err());
        }
    }

    #[test]
    fn chain_names_are_read_where_given() {
        let json = r#"{ "joints": [
            { "type": "revolute", "name": "shoulder", "omega": [0, 0, 1], "q": [0, 0, 0] },
            { "type": "prismatic", "v": [1, 0, 0], "velocity_limit": 0.5 }
          ] }"#;
        let chain: DynChain<f64> = serde_json::from_str(json).unwrap();
        assert_eq!(chain.joint_names(), ["shoulder", "joint_2"]);
        assert_eq!(chain.joint_velocity_limits(), [None, Some(0.5)]);
        assert_eq!(chain.home_pose(), &Se3::identity());
    }

    #[test]
    fn chain_errors_are_those_of_the_fixed_size_schema() {
        let not_unit = r#"{ "joints": [{ "type": "prismatic", "v": [2, 0, 0] }] }"#;
        let error = serde_json::from_str::<DynChain<f64>>(not_unit)
            .unwrap_err()
            .to_string();
        let fixed = serde_json::from_str::<PoeChain<f64, 1>>(not_unit)
            .unwrap_err()
            .to_string();
        assert_eq!(error, fixed);
        assert!(
            error.starts_with("joint 1: v must be a unit vector"),
            "{error}"
        );
        let unknown = r#"{ "joints": [], "tool": {} }"#;
        let error = serde_json::from_str::<DynChain<f64>>(unknown)
            .unwrap_err()
            .to_string();
        assert!(error.starts_with("unknown field `tool`"), "{error}");
        let missing = r#"{ "g0": {} }"#;
        let error = serde_json::from_str::<DynChain<f64>>(missing)
            .unwrap_err()
            .to_string();
        assert!(error.starts_with("missing field `joints`"), "{error}");
    }

    #[test]
    fn trees_cross_between_fixed_and_run_time_sizes() {
        let mut rng = Rng::new(111);
        for _ in 0..10 {
            let written = random_tree::<5, 4, 8>(&mut rng);
            let json = serde_json::to_string(&written).unwrap();
            let fixed: PoeTree<f64, 5, 4, 8> = serde_json::from_str(&json).unwrap();
            let dynamic: DynTree<f64> = serde_json::from_str(&json).unwrap();
            assert_eq!(dynamic, DynTree::from(fixed));
            let joint_names: Vec<String> = (0..5).map(|i| format!("j{i}")).collect();
            let frame_names: Vec<String> = (0..4).map(|k| format!("f{k}")).collect();
            let named = dynamic
                .with_joint_names(joint_names.clone())
                .with_frame_names(frame_names.clone());
            let json = serde_json::to_string(&named).unwrap();
            let fixed: PoeTree<f64, 5, 4, 8> = serde_json::from_str(&json).unwrap();
            let dynamic: DynTree<f64> = serde_json::from_str(&json).unwrap();
            assert_eq!(
                dynamic,
                DynTree::from(fixed)
                    .with_joint_names(joint_names)
                    .with_frame_names(frame_names)
            );
            assert_eq!(
                serde_json::to_value(&named).unwrap(),
                serde_json::to_value(&dynamic).unwrap()
            );
        }
    }

    #[test]
    fn tree_names_go_to_the_independent_joints_and_frames() {
        let json = r#"{
          "joints": [
            { "type": "revolute", "name": "waist", "omega": [0, 0, 1], "q": [0, 0, 0] },
            { "type": "prismatic", "name": "left", "parent": 0, "v": [0, 1, 0] },
            { "type": "prismatic", "name": "right", "parent": 0, "v": [0, -1, 0],
              "mimic": { "joint": 1 } }
          ],
          "frames": [
            { "name": "left_finger", "parent": 1 },
            { "parent": 2, "g0": { "translation": [0, -0.1, 0] } }
          ]
        }"#;
        let tree: DynTree<f64> = serde_json::from_str(json).unwrap();
        assert_eq!(tree.joint_names(), ["waist", "left"]);
        assert_eq!(tree.frame_names(), ["left_finger", "frame_2"]);
        let written = serde_json::to_value(&tree).unwrap();
        assert_eq!(written["joints"][1]["name"], "left");
        assert!(written["joints"][2].get("name").is_none());
        assert_eq!(written["frames"][1]["name"], "frame_2");
        let error = serde_json::from_str::<DynTree<f64>>(r#"{ "joints": [] }"#)
            .unwrap_err()
            .to_string();
        assert!(error.starts_with("missing field `frames`"), "{error}");
    }
}
