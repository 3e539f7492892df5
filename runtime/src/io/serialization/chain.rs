//! serde support (feature `serde`): poses, joints and run-time chains as
//! maps keyed like the `#[chain(...)]` attribute. No heap: every visitor
//! reads into fixed-size arrays.
//!
//! The schema is documented on [`PoeChain`](crate::PoeChain).

use core::fmt;
use core::marker::PhantomData;

use nalgebra::{Matrix3, Vector3};
use serde::de::{self, DeserializeSeed, Deserializer, IgnoredAny, MapAccess, SeqAccess, Visitor};
use serde::ser::{SerializeMap, SerializeSeq, Serializer};
use serde::{Deserialize, Serialize};

use crate::chain::joint::{Joint, JointKind};
use crate::chain::serial::poe::PoeChain;
use crate::geometry::inertia::Inertial;
use crate::geometry::se3::Se3;
use crate::scalar::real::Real;

// ---------------------------------------------------------------- arrays

/// The next map value as exactly `K` elements, with an error that names the
/// key and the counts (`omega: expected 3 components, found 4`) instead of
/// the deserializer's position of the first one too many.
/// (`filler` only initializes the array.)
fn fixed<'de, A, E, const K: usize>(
    map: &mut A,
    name: &'static str,
    what: &'static str,
    filler: E,
) -> Result<[E; K], A::Error>
where
    A: MapAccess<'de>,
    E: Deserialize<'de> + Copy,
{
    map.next_value_seed(Fixed { name, what, filler })
}

/// [`fixed`] for the 3 components of a vector.
fn components<'de, A, T>(map: &mut A, name: &'static str) -> Result<[T; 3], A::Error>
where
    A: MapAccess<'de>,
    T: Real + Deserialize<'de>,
{
    fixed(map, name, "components", T::zero())
}

/// `K` elements of type `E` under the key `name`.
struct Fixed<E, const K: usize> {
    name: &'static str,
    what: &'static str,
    filler: E,
}

impl<'de, E: Deserialize<'de> + Copy, const K: usize> DeserializeSeed<'de> for Fixed<E, K> {
    type Value = [E; K];

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<[E; K], D::Error> {
        deserializer.deserialize_seq(self)
    }
}

impl<'de, E: Deserialize<'de> + Copy, const K: usize> Visitor<'de> for Fixed<E, K> {
    type Value = [E; K];

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: an array of {K} {}", self.name, self.what)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<[E; K], A::Error> {
        let mut values = [self.filler; K];
        let mut found = 0;
        while found < K {
            match seq.next_element()? {
                Some(value) => values[found] = value,
                None => break,
            }
            found += 1;
        }
        if found == K {
            while seq.next_element::<IgnoredAny>()?.is_some() {
                found += 1;
            }
        }
        if found != K {
            return Err(de::Error::custom(format_args!(
                "{}: expected {K} {}, found {found}",
                self.name, self.what
            )));
        }
        Ok(values)
    }
}

// ---------------------------------------------------------------- keys

/// The keys of a pose map.
const POSE_FIELDS: &[&str] = &["rotation", "translation"];
/// The keys of a chain map.
const CHAIN_FIELDS: &[&str] = &["joints", "g0"];
/// Every key a joint map may have.
pub(crate) const JOINT_FIELDS: &[&str] = &[
    "type",
    "name",
    "omega",
    "q",
    "v",
    "pitch",
    "limits",
    "velocity_limit",
    "effort_limit",
    "mass",
    "com",
    "inertia",
    "armature",
];
/// The keys of each joint type.
const REVOLUTE_FIELDS: &[&str] = &[
    "type",
    "name",
    "omega",
    "q",
    "limits",
    "velocity_limit",
    "effort_limit",
    "mass",
    "com",
    "inertia",
    "armature",
];
const PRISMATIC_FIELDS: &[&str] = &[
    "type",
    "name",
    "v",
    "limits",
    "velocity_limit",
    "effort_limit",
    "mass",
    "com",
    "inertia",
    "armature",
];
const HELICAL_FIELDS: &[&str] = &[
    "type",
    "name",
    "omega",
    "q",
    "pitch",
    "limits",
    "velocity_limit",
    "effort_limit",
    "mass",
    "com",
    "inertia",
    "armature",
];
/// The values of `type`.
const JOINT_TYPES: &[&str] = &["revolute", "prismatic", "helical"];

/// Reads a map key as one of `fields`, by index; anything else is an
/// unknown-field error listing them.
pub(crate) struct Key {
    pub(crate) fields: &'static [&'static str],
}

impl<'de> DeserializeSeed<'de> for Key {
    type Value = usize;

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<usize, D::Error> {
        deserializer.deserialize_identifier(self)
    }
}

impl<'de> Visitor<'de> for Key {
    type Value = usize;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a field name")
    }

    fn visit_str<E: de::Error>(self, value: &str) -> Result<usize, E> {
        self.fields
            .iter()
            .position(|field| *field == value)
            .ok_or_else(|| E::unknown_field(value, self.fields))
    }

    fn visit_bytes<E: de::Error>(self, value: &[u8]) -> Result<usize, E> {
        match core::str::from_utf8(value) {
            Ok(value) => self.visit_str(value),
            Err(_) => Err(E::invalid_value(de::Unexpected::Bytes(value), &self)),
        }
    }
}

/// Stores `value` in `slot`, or fails if the key was already seen.
pub(crate) fn set_once<T, E: de::Error>(
    slot: &mut Option<T>,
    value: T,
    key: &'static str,
) -> Result<(), E> {
    if slot.is_some() {
        return Err(E::duplicate_field(key));
    }
    *slot = Some(value);
    Ok(())
}

fn to_array<T: Real>(vector: &Vector3<T>) -> [T; 3] {
    [vector.x, vector.y, vector.z]
}

// ---------------------------------------------------------------- Se3

/// `{ "rotation": [[r11, r12, r13], [r21, r22, r23], [r31, r32, r33]],
/// "translation": [x, y, z] }`, the rotation by rows.
impl<T: Real + Serialize> Serialize for Se3<T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let r = &self.rotation;
        let rows = [
            [r[(0, 0)], r[(0, 1)], r[(0, 2)]],
            [r[(1, 0)], r[(1, 1)], r[(1, 2)]],
            [r[(2, 0)], r[(2, 1)], r[(2, 2)]],
        ];
        let mut map = serializer.serialize_map(Some(2))?;
        map.serialize_entry("rotation", &rows)?;
        map.serialize_entry("translation", &to_array(&self.translation))?;
        map.end()
    }
}

/// The map written by `Serialize`; both keys are optional (identity rotation,
/// zero translation) and the rotation is checked as by
/// [`Se3::try_from_parts`].
impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Se3<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let pose = deserializer.deserialize_map(PoseVisitor(PhantomData))?;
        Se3::try_from_parts(pose.rotation, pose.translation).map_err(de::Error::custom)
    }
}

/// A pose read without checks (the chain checks g0 itself, naming it).
pub(crate) struct UncheckedPose<T: Real>(pub(crate) Se3<T>);

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for UncheckedPose<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer
            .deserialize_map(PoseVisitor(PhantomData))
            .map(UncheckedPose)
    }
}

struct PoseVisitor<T>(PhantomData<T>);

impl<'de, T: Real + Deserialize<'de>> Visitor<'de> for PoseVisitor<T> {
    type Value = Se3<T>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a pose map with `rotation` (3 rows of 3) and `translation` ([x, y, z])")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Se3<T>, A::Error> {
        let mut rotation: Option<[[T; 3]; 3]> = None;
        let mut translation: Option<[T; 3]> = None;
        while let Some(key) = map.next_key_seed(Key {
            fields: POSE_FIELDS,
        })? {
            match key {
                0 => set_once(
                    &mut rotation,
                    fixed(&mut map, "rotation", "rows", [T::zero(); 3])?,
                    "rotation",
                )?,
                _ => set_once(
                    &mut translation,
                    components(&mut map, "translation")?,
                    "translation",
                )?,
            }
        }
        let rotation = match rotation {
            Some(rows) => Matrix3::from_fn(|i, j| rows[i][j]),
            None => Matrix3::identity(),
        };
        let translation = translation.map_or_else(Vector3::zeros, Vector3::from);
        Ok(Se3::from_parts(rotation, translation))
    }
}

// ---------------------------------------------------------------- Joint

/// An internally tagged map: `{ "type": "revolute", "omega": [..], "q": [..] }`,
/// `{ "type": "prismatic", "v": [..] }` or
/// `{ "type": "helical", "omega": [..], "q": [..], "pitch": h }`, with
/// `"limits": [lower, upper]`, `"velocity_limit": v` and `"effort_limit": e`
/// when the joint has them, and its body when it has one: `"mass": m`,
/// `"com": [x, y, z]` and `"inertia": [[..], [..], [..]]` (by rows, about
/// the centre of mass; all in the base frame at θ = 0), `"armature": a`.
impl<T: Real + Serialize> Serialize for Joint<T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(joint_entries(self)))?;
        serialize_joint_entries(self, &mut map)?;
        map.end()
    }
}

/// The number of entries `serialize_joint_entries` writes.
pub(crate) fn joint_entries<T: Real>(joint: &Joint<T>) -> usize {
    let entries = match joint.kind {
        JointKind::Revolute => 3,
        JointKind::Prismatic => 2,
        JointKind::Helical { .. } => 4,
    };
    entries
        + usize::from(joint.limits.is_some())
        + usize::from(joint.velocity_limit.is_some())
        + usize::from(joint.effort_limit.is_some())
        + 3 * usize::from(has_body(joint))
        + usize::from(joint.armature != T::zero())
}

/// Whether the joint's body has mass or inertia (else `mass`, `com` and
/// `inertia` are not written: massless is the default).
fn has_body<T: Real>(joint: &Joint<T>) -> bool {
    joint.inertial != crate::geometry::inertia::Inertial::massless()
}

/// A joint's entries, into a map that may hold more (a tree joint's).
pub(crate) fn serialize_joint_entries<T: Real + Serialize, M: SerializeMap>(
    joint: &Joint<T>,
    map: &mut M,
) -> Result<(), M::Error> {
    let name = match joint.kind {
        JointKind::Revolute => "revolute",
        JointKind::Prismatic => "prismatic",
        JointKind::Helical { .. } => "helical",
    };
    map.serialize_entry("type", name)?;
    match joint.kind {
        JointKind::Prismatic => map.serialize_entry("v", &to_array(&joint.axis))?,
        JointKind::Revolute | JointKind::Helical { .. } => {
            map.serialize_entry("omega", &to_array(&joint.axis))?;
            map.serialize_entry("q", &to_array(&joint.point))?;
        }
    }
    if let JointKind::Helical { pitch } = joint.kind {
        map.serialize_entry("pitch", &pitch)?;
    }
    if let Some(limits) = &joint.limits {
        map.serialize_entry("limits", limits)?;
    }
    if let Some(limit) = &joint.velocity_limit {
        map.serialize_entry("velocity_limit", limit)?;
    }
    if let Some(limit) = &joint.effort_limit {
        map.serialize_entry("effort_limit", limit)?;
    }
    if has_body(joint) {
        let body = &joint.inertial;
        let rows: [[T; 3]; 3] =
            core::array::from_fn(|i| core::array::from_fn(|j| body.inertia[(i, j)]));
        map.serialize_entry("mass", &body.mass)?;
        map.serialize_entry("com", &to_array(&body.center_of_mass))?;
        map.serialize_entry("inertia", &rows)?;
    }
    if joint.armature != T::zero() {
        map.serialize_entry("armature", &joint.armature)?;
    }
    Ok(())
}

/// The map written by `Serialize`, plus an optional `"name"` string that is
/// accepted and dropped. Unknown keys, keys of another joint type, missing
/// keys and repeated keys are errors. Values are not checked here:
/// [`PoeChain`] checks its joints.
impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Joint<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_map(JointVisitor(PhantomData))
    }
}

/// The value of `type`.
#[derive(Clone, Copy)]
enum JointType {
    Revolute,
    Prismatic,
    Helical,
}

impl<'de> Deserialize<'de> for JointType {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct TypeVisitor;

        impl Visitor<'_> for TypeVisitor {
            type Value = JointType;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a joint type: \"revolute\", \"prismatic\" or \"helical\"")
            }

            fn visit_str<E: de::Error>(self, value: &str) -> Result<JointType, E> {
                match value {
                    "revolute" => Ok(JointType::Revolute),
                    "prismatic" => Ok(JointType::Prismatic),
                    "helical" => Ok(JointType::Helical),
                    _ => Err(E::unknown_variant(value, JOINT_TYPES)),
                }
            }
        }

        deserializer.deserialize_str(TypeVisitor)
    }
}

/// A joint's or frame's `name`: any string, kept with `std` (for the
/// run-time chains and trees), dropped without (no heap to keep it in).
pub(crate) struct Name(#[cfg(feature = "std")] pub(crate) std::string::String);

impl<'de> Deserialize<'de> for Name {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct NameVisitor;

        impl Visitor<'_> for NameVisitor {
            type Value = Name;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a joint name (a string)")
            }

            fn visit_str<E: de::Error>(self, _value: &str) -> Result<Name, E> {
                Ok(Name(
                    #[cfg(feature = "std")]
                    std::string::String::from(_value),
                ))
            }
        }

        deserializer.deserialize_str(NameVisitor)
    }
}

struct JointVisitor<T>(PhantomData<T>);

impl<'de, T: Real + Deserialize<'de>> Visitor<'de> for JointVisitor<T> {
    type Value = Joint<T>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a joint map with a `type` (\"revolute\", \"prismatic\" or \"helical\")")
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Joint<T>, A::Error> {
        read_joint(map, JOINT_FIELDS, |key, _| {
            Err(de::Error::unknown_field(key, JOINT_FIELDS))
        })
        .map(|(joint, _)| joint)
    }
}

/// Reads a joint map whose keys are `fields`: a chain joint's, and any
/// others (a tree joint's `parent`, `mimic`) handed to `extra` with the map
/// positioned at their value. Returns the joint and its name, if it has one.
// Long: a binding and a match arm per key of the joint schema, then the checks on them all.
pub(crate) fn read_joint<'de, T, A, X>(
    mut map: A,
    fields: &'static [&'static str],
    mut extra: X,
) -> Result<(Joint<T>, Option<Name>), A::Error>
where
    T: Real + Deserialize<'de>,
    A: MapAccess<'de>,
    X: FnMut(&'static str, &mut A) -> Result<(), A::Error>,
{
    let mut kind: Option<JointType> = None;
    let mut name: Option<Name> = None;
    let mut omega: Option<[T; 3]> = None;
    let mut q: Option<[T; 3]> = None;
    let mut v: Option<[T; 3]> = None;
    let mut pitch: Option<T> = None;
    let mut limits: Option<[T; 2]> = None;
    let mut velocity_limit: Option<T> = None;
    let mut effort_limit: Option<T> = None;
    let mut mass: Option<T> = None;
    let mut com: Option<[T; 3]> = None;
    let mut inertia: Option<[[T; 3]; 3]> = None;
    let mut armature: Option<T> = None;
    while let Some(key) = map.next_key_seed(Key { fields })? {
        match fields[key] {
            "type" => set_once(&mut kind, map.next_value()?, "type")?,
            "name" => set_once(&mut name, map.next_value()?, "name")?,
            "omega" => set_once(&mut omega, components(&mut map, "omega")?, "omega")?,
            "q" => set_once(&mut q, components(&mut map, "q")?, "q")?,
            "v" => set_once(&mut v, components(&mut map, "v")?, "v")?,
            "pitch" => set_once(&mut pitch, map.next_value()?, "pitch")?,
            "limits" => set_once(
                &mut limits,
                fixed(&mut map, "limits", "values", T::zero())?,
                "limits",
            )?,
            "velocity_limit" => set_once(&mut velocity_limit, map.next_value()?, "velocity_limit")?,
            "effort_limit" => set_once(&mut effort_limit, map.next_value()?, "effort_limit")?,
            "mass" => set_once(&mut mass, map.next_value()?, "mass")?,
            "com" => set_once(&mut com, components(&mut map, "com")?, "com")?,
            "inertia" => set_once(
                &mut inertia,
                fixed(&mut map, "inertia", "rows", [T::zero(); 3])?,
                "inertia",
            )?,
            "armature" => set_once(&mut armature, map.next_value()?, "armature")?,
            other => extra(other, &mut map)?,
        }
    }
    let kind = kind.ok_or_else(|| de::Error::missing_field("type"))?;
    let fields = match kind {
        JointType::Revolute => REVOLUTE_FIELDS,
        JointType::Prismatic => PRISMATIC_FIELDS,
        JointType::Helical => HELICAL_FIELDS,
    };
    // A key of another joint type is unknown to this one.
    let present = [
        ("omega", omega.is_some()),
        ("q", q.is_some()),
        ("v", v.is_some()),
        ("pitch", pitch.is_some()),
    ];
    if let Some((key, _)) = present
        .iter()
        .find(|(key, present)| *present && !fields.contains(key))
    {
        return Err(de::Error::unknown_field(key, fields));
    }
    let required = |value: Option<[T; 3]>, key: &'static str| {
        value
            .map(Vector3::from)
            .ok_or_else(|| de::Error::missing_field(key))
    };
    let mut joint = match kind {
        JointType::Revolute => Joint::revolute(required(omega, "omega")?, required(q, "q")?),
        JointType::Prismatic => Joint::prismatic(required(v, "v")?),
        JointType::Helical => Joint::helical(
            required(omega, "omega")?,
            required(q, "q")?,
            pitch.ok_or_else(|| de::Error::missing_field("pitch"))?,
        ),
    };
    joint.limits = limits;
    joint.velocity_limit = velocity_limit;
    joint.effort_limit = effort_limit;
    // Each body key defaults to zero: a mass alone is a point mass at the
    // base origin's image, a `com` or `inertia` without `mass` a massless
    // body (which the chain's checks refuse if it has inertia).
    joint.inertial = Inertial::new(
        mass.unwrap_or_else(T::zero),
        com.map_or_else(Vector3::zeros, Vector3::from),
        inertia.map_or_else(Matrix3::zeros, |rows| Matrix3::from_fn(|i, j| rows[i][j])),
    );
    joint.armature = armature.unwrap_or_else(T::zero);
    Ok((joint, name))
}

// ---------------------------------------------------------------- PoeChain

/// `{ "joints": [...], "g0": { "rotation": [...], "translation": [...] } }`.
impl<T: Real + Serialize, const N: usize> Serialize for PoeChain<T, N> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        struct Joints<'a, T: Real, const N: usize>(&'a [Joint<T>; N]);

        impl<T: Real + Serialize, const N: usize> Serialize for Joints<'_, T, N> {
            fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                let mut seq = serializer.serialize_seq(Some(N))?;
                for joint in self.0 {
                    seq.serialize_element(joint)?;
                }
                seq.end()
            }
        }

        let mut map = serializer.serialize_map(Some(2))?;
        map.serialize_entry("joints", &Joints(self.joints()))?;
        map.serialize_entry("g0", self.home_pose())?;
        map.end()
    }
}

/// The schema documented on [`PoeChain`]: `joints` (exactly `N`) required,
/// `g0` optional (identity); then the checks of [`PoeChain::new`], whose
/// [`ChainError`](crate::ChainError) message becomes the error.
impl<'de, T: Real + Deserialize<'de>, const N: usize> Deserialize<'de> for PoeChain<T, N> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_map(ChainVisitor(PhantomData))
    }
}

struct ChainVisitor<T, const N: usize>(PhantomData<T>);

impl<'de, T: Real + Deserialize<'de>, const N: usize> Visitor<'de> for ChainVisitor<T, N> {
    type Value = PoeChain<T, N>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "a chain map with `joints` ({N} joints) and an optional `g0`"
        )
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<PoeChain<T, N>, A::Error> {
        let (joints, home_pose) = read_chain::<A, JointArray<T, N>, T>(map)?;
        PoeChain::new(joints.0, home_pose).map_err(de::Error::custom)
    }
}

/// Reads a chain map's `joints` (required, as `J`) and `g0` (optional,
/// identity; unchecked, the chain checks it).
pub(crate) fn read_chain<'de, A, J, T>(mut map: A) -> Result<(J, Se3<T>), A::Error>
where
    A: MapAccess<'de>,
    J: Deserialize<'de>,
    T: Real + Deserialize<'de>,
{
    let mut joints: Option<J> = None;
    let mut home_pose: Option<UncheckedPose<T>> = None;
    while let Some(key) = map.next_key_seed(Key {
        fields: CHAIN_FIELDS,
    })? {
        match key {
            0 => set_once(&mut joints, map.next_value()?, "joints")?,
            _ => set_once(&mut home_pose, map.next_value()?, "g0")?,
        }
    }
    let joints = joints.ok_or_else(|| de::Error::missing_field("joints"))?;
    Ok((joints, home_pose.map_or_else(Se3::identity, |pose| pose.0)))
}

/// Exactly `N` joints, read into an array on the stack.
struct JointArray<T: Real, const N: usize>([Joint<T>; N]);

impl<'de, T: Real + Deserialize<'de>, const N: usize> Deserialize<'de> for JointArray<T, N> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_seq(JointArrayVisitor(PhantomData))
    }
}

struct JointArrayVisitor<T, const N: usize>(PhantomData<T>);

impl<'de, T: Real + Deserialize<'de>, const N: usize> Visitor<'de> for JointArrayVisitor<T, N> {
    type Value = JointArray<T, N>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "an array of {N} joints")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<JointArray<T, N>, A::Error> {
        let mut joints = [Joint::prismatic(Vector3::zeros()); N];
        for (index, slot) in joints.iter_mut().enumerate() {
            *slot = seq
                .next_element()?
                .ok_or_else(|| de::Error::invalid_length(index, &self))?;
        }
        let mut found = N;
        while seq.next_element::<IgnoredAny>()?.is_some() {
            found += 1;
        }
        if found != N {
            return Err(de::Error::invalid_length(found, &self));
        }
        Ok(JointArray(joints))
    }
}

#[cfg(test)]
mod tests {
    extern crate std;

    use super::*;
    use crate::chain::error::ChainError;
    use crate::chain::serial::chain_trait::Chain;
    use crate::test_util::Rng;
    use std::format;
    use std::string::{String, ToString};

    fn error_of<T: for<'de> Deserialize<'de> + fmt::Debug>(json: &str) -> String {
        serde_json::from_str::<T>(json).unwrap_err().to_string()
    }

    #[test]
    fn pose_round_trip_and_layout() {
        let mut rng = Rng::new(60);
        let g = rng.pose();
        let json = serde_json::to_value(g).unwrap();
        let rows = json["rotation"].as_array().unwrap();
        assert_eq!(rows.len(), 3);
        // By rows.
        assert_eq!(rows[0][1].as_f64(), Some(g.rotation[(0, 1)]));
        assert_eq!(rows[2][0].as_f64(), Some(g.rotation[(2, 0)]));
        assert_eq!(json["translation"][2].as_f64(), Some(g.translation.z));
        let text = serde_json::to_string(&g).unwrap();
        // serde_json parses floats to within an ulp (exactly with its
        // `float_roundtrip` feature).
        approx::assert_relative_eq!(
            serde_json::from_str::<Se3<f64>>(&text).unwrap(),
            g,
            epsilon = 1e-15
        );
        let simple = Se3::from_parts(Matrix3::identity(), Vector3::new(0.5, -1.25, 3.0));
        let text = serde_json::to_string(&simple).unwrap();
        assert_eq!(
            text,
            r#"{"rotation":[[1.0,0.0,0.0],[0.0,1.0,0.0],[0.0,0.0,1.0]],"translation":[0.5,-1.25,3.0]}"#
        );
        assert_eq!(serde_json::from_str::<Se3<f64>>(&text).unwrap(), simple);
    }

    #[test]
    fn pose_keys_are_optional() {
        let g: Se3<f64> = serde_json::from_str("{}").unwrap();
        assert_eq!(g, Se3::identity());
        let g: Se3<f32> = serde_json::from_str(r#"{ "translation": [1, 2, 3] }"#).unwrap();
        assert_eq!(g.translation, Vector3::new(1.0, 2.0, 3.0));
        let g: Se3<f64> =
            serde_json::from_str(r#"{ "rotation": [[0, -1, 0], [1, 0, 0], [0, 0, 1]] }"#).unwrap();
        assert_eq!(g.rotation * Vector3::x(), Vector3::y());
    }

    #[test]
    fn pose_errors() {
        let message = error_of::<Se3<f64>>(r#"{ "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, -1]] }"#);
        assert!(
            message.starts_with("rotation has determinant -1"),
            "{message}"
        );
        let message = error_of::<Se3<f64>>(r#"{ "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 2]] }"#);
        assert!(
            message.starts_with("rotation is not orthonormal"),
            "{message}"
        );
        let message = error_of::<Se3<f64>>(r#"{ "translation": [1, 2, 3], "scale": 2 }"#);
        assert!(
            message.starts_with("unknown field `scale`, expected `rotation` or `translation`"),
            "{message}"
        );
        let message = error_of::<Se3<f64>>(r#"{ "translation": [1, 2] }"#);
        assert!(
            message.starts_with("translation: expected 3 components, found 2"),
            "{message}"
        );
        let message =
            error_of::<Se3<f64>>(r#"{ "translation": [1, 2, 3], "translation": [1, 2, 3] }"#);
        assert!(
            message.starts_with("duplicate field `translation`"),
            "{message}"
        );
    }

    #[test]
    fn velocity_and_effort_limits_round_trip() {
        let joint = Joint::revolute(Vector3::z(), Vector3::zeros())
            .with_limits(-3.0, 3.0)
            .with_velocity_limit(3.15)
            .with_effort_limit(150.0);
        let text = serde_json::to_string(&joint).unwrap();
        assert_eq!(
            text,
            r#"{"type":"revolute","omega":[0.0,0.0,1.0],"q":[0.0,0.0,0.0],"limits":[-3.0,3.0],"velocity_limit":3.15,"effort_limit":150.0}"#
        );
        assert_eq!(serde_json::from_str::<Joint<f64>>(&text).unwrap(), joint);
        // Either alone, on a prismatic joint.
        let slide: Joint<f64> = serde_json::from_str(
            r#"{ "type": "prismatic", "v": [1, 0, 0], "effort_limit": 2000 }"#,
        )
        .unwrap();
        assert_eq!(
            (slide.velocity_limit, slide.effort_limit),
            (None, Some(2000.0))
        );
        // A chain checks them: positive, or left out.
        let message = error_of::<PoeChain<f64, 1>>(
            r#"{ "joints": [{ "type": "prismatic", "v": [1, 0, 0], "velocity_limit": 0 }] }"#,
        );
        assert!(
            message.starts_with(
                "joint 1: velocity_limit must be positive (leave it out for unbounded), found 0"
            ),
            "{message}"
        );
        let message = error_of::<Joint<f64>>(
            r#"{ "type": "prismatic", "v": [1, 0, 0], "velocity_limit": 1, "velocity_limit": 2 }"#,
        );
        assert!(
            message.starts_with("duplicate field `velocity_limit`"),
            "{message}"
        );
    }

    #[test]
    fn joint_round_trips() {
        let joints = [
            Joint::revolute(Vector3::z(), Vector3::new(0.5, 0.0, 0.25)),
            Joint::prismatic(Vector3::y()).with_limits(0.0, 0.3),
            Joint::helical(Vector3::x(), Vector3::new(0.0, 1.0, 0.0), 0.01).with_limits(-6.0, 6.0),
        ];
        for joint in joints {
            let text = serde_json::to_string(&joint).unwrap();
            assert_eq!(
                serde_json::from_str::<Joint<f64>>(&text).unwrap(),
                joint,
                "{text}"
            );
        }
        assert_eq!(
            serde_json::to_string(&joints[0]).unwrap(),
            r#"{"type":"revolute","omega":[0.0,0.0,1.0],"q":[0.5,0.0,0.25]}"#
        );
        assert_eq!(
            serde_json::to_string(&joints[1]).unwrap(),
            r#"{"type":"prismatic","v":[0.0,1.0,0.0],"limits":[0.0,0.3]}"#
        );
        assert_eq!(
            serde_json::to_string(&joints[2]).unwrap(),
            r#"{"type":"helical","omega":[1.0,0.0,0.0],"q":[0.0,1.0,0.0],"pitch":0.01,"limits":[-6.0,6.0]}"#
        );
    }

    #[test]
    fn bodies_and_armatures_round_trip_under_their_keys() {
        let body = Inertial::new(
            2.5,
            Vector3::new(0.1, 0.0, 0.3),
            Matrix3::new(0.02, 0.001, 0.0, 0.001, 0.03, 0.0, 0.0, 0.0, 0.04),
        );
        let joint = Joint::revolute(Vector3::z(), Vector3::zeros())
            .with_inertial(body)
            .with_armature(0.2);
        let text = serde_json::to_string(&joint).unwrap();
        assert_eq!(
            text,
            r#"{"type":"revolute","omega":[0.0,0.0,1.0],"q":[0.0,0.0,0.0],"mass":2.5,"com":[0.1,0.0,0.3],"inertia":[[0.02,0.001,0.0],[0.001,0.03,0.0],[0.0,0.0,0.04]],"armature":0.2}"#
        );
        assert_eq!(serde_json::from_str::<Joint<f64>>(&text).unwrap(), joint);
        // Each key alone; the rest zero.
        let point: Joint<f64> =
            serde_json::from_str(r#"{"type":"prismatic","v":[1,0,0],"mass":3}"#).unwrap();
        assert_eq!(point.inertial.mass, 3.0);
        assert_eq!(point.inertial.inertia, Matrix3::zeros());
        assert_eq!(point.armature, 0.0);
        let chain = PoeChain::new([joint], Se3::identity()).unwrap();
        let text = serde_json::to_string(&chain).unwrap();
        assert_eq!(
            serde_json::from_str::<PoeChain<f64, 1>>(&text).unwrap(),
            chain
        );
        // A chain's checks apply to its bodies.
        let broken = text.replace("0.04]]", "0.4]]");
        let error = serde_json::from_str::<PoeChain<f64, 1>>(&broken)
            .unwrap_err()
            .to_string();
        assert!(
            error.contains("inertia breaks the triangle inequality"),
            "{error}"
        );
        let short = r#"{"type":"prismatic","v":[1,0,0],"inertia":[[1,0,0],[0,1,0]]}"#;
        let error = serde_json::from_str::<Joint<f64>>(short)
            .unwrap_err()
            .to_string();
        assert!(error.contains("inertia"), "{error}");
    }

    #[test]
    fn joint_keys_in_any_order_with_a_name() {
        let joint: Joint<f64> = serde_json::from_str(
            r#"{ "q": [1, 0, 0], "name": "elbow", "omega": [0, 0, 1], "limits": [-1, 1], "type": "revolute" }"#,
        )
        .unwrap();
        assert_eq!(
            joint,
            Joint::revolute(Vector3::z(), Vector3::x()).with_limits(-1.0, 1.0)
        );
        // An escaped name cannot be borrowed; it is still accepted.
        let joint: Joint<f32> = serde_json::from_reader(
            &br#"{ "type": "prismatic", "name": "slide \"z\"", "v": [0, 0, 1] }"#[..],
        )
        .unwrap();
        assert_eq!(joint, Joint::prismatic(Vector3::z()));
    }

    #[test]
    fn joint_errors() {
        let cases = [
            (
                r#"{ "omega": [0, 0, 1], "q": [0, 0, 0] }"#,
                "missing field `type`",
            ),
            (
                r#"{ "type": "spherical" }"#,
                "unknown variant `spherical`, expected one of `revolute`, `prismatic`, `helical`",
            ),
            (
                r#"{ "type": "revolute", "omega": [0, 0, 1] }"#,
                "missing field `q`",
            ),
            (
                r#"{ "type": "helical", "omega": [0, 0, 1], "q": [0, 0, 0] }"#,
                "missing field `pitch`",
            ),
            (r#"{ "type": "prismatic" }"#, "missing field `v`"),
            (
                r#"{ "type": "revolute", "omega": [0, 0, 1], "q": [0, 0, 0], "v": [1, 0, 0] }"#,
                "unknown field `v`, expected one of `type`, `name`, `omega`, `q`, `limits`",
            ),
            (
                r#"{ "type": "revolute", "omega": [0, 0, 1], "q": [0, 0, 0], "pitch": 1 }"#,
                "unknown field `pitch`",
            ),
            (
                r#"{ "type": "prismatic", "v": [1, 0, 0], "q": [0, 0, 0] }"#,
                "unknown field `q`",
            ),
            (
                r#"{ "type": "prismatic", "v": [1, 0, 0], "pitch": 0 }"#,
                "unknown field `pitch`",
            ),
            (
                r#"{ "type": "helical", "omega": [0, 0, 1], "q": [0, 0, 0], "pitch": 1, "v": [0, 0, 1] }"#,
                "unknown field `v`",
            ),
            (
                r#"{ "type": "prismatic", "v": [1, 0, 0], "axis": [1, 0, 0] }"#,
                "unknown field `axis`",
            ),
            (
                r#"{ "type": "prismatic", "v": [1, 0, 0], "name": 3 }"#,
                "invalid type: integer `3`, expected a joint name",
            ),
            (
                r#"{ "type": "prismatic", "v": [1, 0, 0], "limits": [0] }"#,
                "limits: expected 2 values, found 1",
            ),
            (
                r#"{ "type": "prismatic", "type": "revolute" }"#,
                "duplicate field `type`",
            ),
            (
                r#"[ "prismatic", [1, 0, 0] ]"#,
                "invalid type: sequence, expected a joint map",
            ),
        ];
        for (json, expected) in cases {
            let message = error_of::<Joint<f64>>(json);
            assert!(message.starts_with(expected), "{json}: {message}");
        }
    }

    const ARM: &str = r#"{
        "joints": [
            { "type": "revolute", "name": "shoulder", "omega": [0, 0, 1], "q": [0, 0, 0], "limits": [-3, 3] },
            { "type": "prismatic", "v": [0, 1, 0] },
            { "type": "helical", "omega": [0, 0, 1], "q": [0.5, 0, 0], "pitch": 0.01 }
        ],
        "g0": { "rotation": [[0, -1, 0], [1, 0, 0], [0, 0, 1]], "translation": [0.5, 0, 0.2] }
    }"#;

    #[test]
    fn chain_reads_the_documented_example() {
        let chain: PoeChain<f64, 3> = serde_json::from_str(ARM).unwrap();
        let expected = PoeChain::new(
            [
                Joint::revolute(Vector3::z(), Vector3::zeros()).with_limits(-3.0, 3.0),
                Joint::prismatic(Vector3::y()),
                Joint::helical(Vector3::z(), Vector3::new(0.5, 0.0, 0.0), 0.01),
            ],
            Se3::from_parts(
                Matrix3::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0),
                Vector3::new(0.5, 0.0, 0.2),
            ),
        )
        .unwrap();
        assert_eq!(chain, expected);
        let text = serde_json::to_string(&chain).unwrap();
        assert_eq!(
            serde_json::from_str::<PoeChain<f64, 3>>(&text).unwrap(),
            chain
        );
        // f32 reads the same text.
        let chain32: PoeChain<f32, 3> = serde_json::from_str(ARM).unwrap();
        let pose = chain32.forward_kinematics(&[0.1, 0.2, 0.3]);
        let pose64 = chain.forward_kinematics(&[0.1, 0.2, 0.3]);
        assert!((pose.translation.cast::<f64>() - pose64.translation).norm() < 1e-6);
    }

    #[test]
    fn chain_g0_is_optional() {
        let json = r#"{ "joints": [{ "type": "prismatic", "v": [1, 0, 0] }] }"#;
        let chain: PoeChain<f64, 1> = serde_json::from_str(json).unwrap();
        assert_eq!(chain.home_pose(), &Se3::identity());
        let json = r#"{ "g0": { "translation": [0, 0, 1] }, "joints": [{ "type": "prismatic", "v": [1, 0, 0] }] }"#;
        let chain: PoeChain<f64, 1> = serde_json::from_str(json).unwrap();
        assert_eq!(chain.home_pose().translation, Vector3::z());
        assert_eq!(chain.home_pose().rotation, Matrix3::identity());
    }

    #[test]
    fn chain_errors() {
        let one = r#"{ "type": "prismatic", "v": [1, 0, 0] }"#;
        let cases = [
            (
                format!(r#"{{ "joints": [{one}] }}"#),
                "invalid length 1, expected an array of 2 joints",
            ),
            (
                format!(r#"{{ "joints": [{one}, {one}, {one}] }}"#),
                "invalid length 3, expected an array of 2 joints",
            ),
            (r#"{ "g0": {} }"#.into(), "missing field `joints`"),
            (
                format!(r#"{{ "joints": [{one}, {one}], "tool": {{}} }}"#),
                "unknown field `tool`, expected `joints` or `g0`",
            ),
            (
                format!(
                    r#"{{ "joints": [{one}, {{ "type": "revolute", "omega": [0, 0, 2], "q": [0, 0, 0] }}] }}"#
                ),
                "joint 2: omega must be a unit vector, found norm 2",
            ),
            (
                format!(
                    r#"{{ "joints": [{{ "type": "prismatic", "v": [1, 0, 0], "limits": [1, 0] }}, {one}] }}"#
                ),
                "joint 1: limits must satisfy lower <= upper, found [1, 0]",
            ),
            (
                format!(
                    r#"{{ "joints": [{one}, {one}], "g0": {{ "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, -1]] }} }}"#
                ),
                "g0: rotation has determinant -1",
            ),
            (
                format!(
                    r#"{{ "joints": [{one}, {one}], "g0": {{ "rotation": [[1, 1, 0], [0, 1, 0], [0, 0, 1]] }} }}"#
                ),
                "g0: rotation is not orthonormal",
            ),
        ];
        for (json, expected) in cases {
            let message = error_of::<PoeChain<f64, 2>>(&json);
            assert!(message.starts_with(expected), "{json}: {message}");
        }
        // The check is PoeChain::new's, error for error.
        let json = r#"{ "joints": [{ "type": "prismatic", "v": [0, 3, 4] }] }"#;
        let expected = PoeChain::new(
            [Joint::prismatic(Vector3::new(0.0, 3.0, 4.0))],
            Se3::identity(),
        )
        .unwrap_err();
        assert_eq!(
            expected,
            ChainError::NotUnit {
                index: 0,
                key: "v",
                norm: 5.0,
                tolerance: 1e-9
            }
        );
        assert!(error_of::<PoeChain<f64, 1>>(json).starts_with(&expected.to_string()));
    }

    /// Issue 14, item 8: a four-component ω said "trailing characters at
    /// line 1 column 50". Every fixed-size array names its key and counts.
    #[test]
    fn arrays_of_the_wrong_length_say_which_and_how_long() {
        for (json, expected) in [
            (
                r#"{ "type": "revolute", "omega": [0, 0, 1, 0], "q": [0, 0, 0] }"#,
                "omega: expected 3 components, found 4",
            ),
            (
                r#"{ "type": "revolute", "omega": [0, 0, 1], "q": [0] }"#,
                "q: expected 3 components, found 1",
            ),
            (
                r#"{ "type": "prismatic", "v": [] }"#,
                "v: expected 3 components, found 0",
            ),
            (
                r#"{ "type": "prismatic", "v": [1, 0, 0], "limits": [0, 1, 2] }"#,
                "limits: expected 2 values, found 3",
            ),
        ] {
            let message = error_of::<Joint<f64>>(json);
            assert!(message.starts_with(expected), "{json}: {message}");
        }
        let message =
            error_of::<Se3<f64>>(r#"{ "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 0]] }"#);
        assert!(
            message.starts_with("rotation: expected 3 rows, found 4"),
            "{message}"
        );
    }
}
