//! Every key of the `#[chain(...)]` attribute, in one place.

/// The attribute itself: `#[chain(...)]`.
pub const CHAIN: &str = "chain";

/// `revolute(omega = [..], q = [..])`.
pub const REVOLUTE: &str = "revolute";
/// `prismatic(v = [..])`.
pub const PRISMATIC: &str = "prismatic";
/// `helical(omega = [..], q = [..], pitch = h)`.
pub const HELICAL: &str = "helical";
/// `g0(rotation = [[..], [..], [..]], translation = [..])`.
pub const G0: &str = "g0";
/// `frame(name = "hand", parent = "wrist", g0(..))`: a frame of a tree
/// written in the attribute.
pub const FRAME: &str = "frame";
/// `parent = "joint"`: the joint a tree's joint or frame is mounted on.
pub const PARENT: &str = "parent";
/// The keys of a frame.
pub const FRAME_KEYS: &[&str] = &[NAME, PARENT, G0];
/// `scalar = f32`.
pub const SCALAR: &str = "scalar";
/// `snap = 1e-9`.
pub const SNAP: &str = "snap";
/// `urdf = "arm.urdf"`: the chain from a URDF file (with `base` and `tip`).
pub const URDF: &str = "urdf";
/// `base = "base_link"`: the URDF link the chain starts at.
pub const BASE: &str = "base";
/// `tip = "tool0"`: the URDF link the chain ends at (its frame is the tool frame).
pub const TIP: &str = "tip";
/// `frames = ["left_hand", "head"]`: the URDF links of a tree's frames (with
/// `base`, in place of `tip`).
pub const FRAMES: &str = "frames";
/// `file = "arm.toml"`: the chain from a TOML file in the run-time evaluator's schema.
pub const FILE: &str = "file";
/// `normalize_axes`: axes whose norm is within [`NORMALIZE_TOLERANCE`](screwgen_urdf::rules::NORMALIZE_TOLERANCE) of 1
/// are divided by their norm instead of refused (URDFs written with four
/// significant digits, `0.7071 0.7071 0`).
pub const NORMALIZE_AXES: &str = "normalize_axes";
/// `analytic_ik` or `analytic_ik(free = ["joint", ..])`: generate the
/// closed-form inverse kinematics (`impl AnalyticIk`).
pub const ANALYTIC_IK: &str = "analytic_ik";
/// `dynamics`: generate the rigid-body dynamics (`impl Dynamics` on a
/// chain, the same five as inherent methods on a tree) from the joints'
/// inertials.
pub const DYNAMICS: &str = "dynamics";
/// `free = ["joint", ..]` inside `analytic_ik(..)`: the joints held at given values.
pub const FREE: &str = "free";
/// `angle_tolerance = 1e-4` inside `analytic_ik(..)`: two axes count as
/// parallel when the angle between them is at most this (radians; default
/// 1e-8), for calibrated descriptions whose axes are a hair off.
pub const ANGLE_TOLERANCE: &str = "angle_tolerance";
/// `distance_tolerance = 1e-5` inside `analytic_ik(..)`: two axes count as
/// meeting when their common perpendicular is at most this long (the
/// chain's unit of length; default 1e-8).
pub const DISTANCE_TOLERANCE: &str = "distance_tolerance";
/// The keys inside `analytic_ik(..)`.
pub const ANALYTIC_IK_KEYS: &[&str] = &[FREE, ANGLE_TOLERANCE, DISTANCE_TOLERANCE];

/// The unit axis ω of a revolute or helical joint.
pub const OMEGA: &str = "omega";
/// A point q on the axis.
pub const Q: &str = "q";
/// The unit direction v of a prismatic joint.
pub const V: &str = "v";
/// The pitch h of a helical joint.
pub const PITCH: &str = "pitch";
/// A joint's name.
pub const NAME: &str = "name";
/// A joint's limits `[lower, upper]`.
pub const LIMITS: &str = "limits";
/// A joint's largest |θ̇| (rad/s, or m/s): `velocity_limit = v`.
pub const VELOCITY_LIMIT: &str = "velocity_limit";
/// A joint's largest |τ| (N·m, or N): `effort_limit = e`.
pub const EFFORT_LIMIT: &str = "effort_limit";
/// The mass m (kg) of the body a joint moves: `mass = m`.
pub const MASS: &str = "mass";
/// Its centre of mass c (m), base frame at θ = 0: `com = [x, y, z]`.
pub const COM: &str = "com";
/// Its inertia about the centre of mass (kg·m²), base-frame axes at θ = 0, by
/// rows: `inertia = [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]]`.
pub const INERTIA: &str = "inertia";
/// The reflected rotor inertia added to M's diagonal: `armature = a`.
pub const ARMATURE: &str = "armature";
/// The rotation of g0, by rows.
pub const ROTATION: &str = "rotation";
/// The translation of g0.
pub const TRANSLATION: &str = "translation";

/// The items the chain list may hold.
pub const CHAIN_ITEMS: &[&str] = &[
    REVOLUTE,
    PRISMATIC,
    HELICAL,
    G0,
    FRAME,
    SCALAR,
    SNAP,
    NORMALIZE_AXES,
    URDF,
    BASE,
    TIP,
    FRAMES,
    FILE,
    ANALYTIC_IK,
    DYNAMICS,
];
/// The keys of g0.
pub const G0_KEYS: &[&str] = &[ROTATION, TRANSLATION];
/// The scalar types.
pub const SCALARS: &[&str] = &["f64", "f32"];

/// The optional keys of every joint kind.
const OPTIONAL_JOINT_KEYS: &[&str] = &[NAME, LIMITS, VELOCITY_LIMIT, EFFORT_LIMIT];

/// The inertial keys a joint of the attribute may carry (the TOML schema
/// does not have them yet).
pub const INERTIAL_KEYS: &[&str] = &[MASS, COM, INERTIA, ARMATURE];

/// The keys of each joint kind: required first, then optional.
pub fn joint_keys(kind: &str) -> (&'static [&'static str], &'static [&'static str]) {
    match kind {
        REVOLUTE => (&[OMEGA, Q], OPTIONAL_JOINT_KEYS),
        PRISMATIC => (&[V], OPTIONAL_JOINT_KEYS),
        HELICAL => (&[OMEGA, Q, PITCH], OPTIONAL_JOINT_KEYS),
        _ => (&[], &[]),
    }
}

/// The key a user likely meant by a common other name for it.
pub fn synonym(found: &str) -> Option<&'static str> {
    match found {
        "point" | "position" | "origin" => Some(Q),
        "axis" | "w" => Some(OMEGA),
        "direction" | "dir" => Some(V),
        "h" | "lead" => Some(PITCH),
        "limit" | "range" | "bounds" => Some(LIMITS),
        "velocity" | "max_velocity" | "speed_limit" => Some(VELOCITY_LIMIT),
        "effort" | "max_effort" | "torque_limit" | "force_limit" => Some(EFFORT_LIMIT),
        "m" | "weight" => Some(MASS),
        "center_of_mass" | "centre_of_mass" | "cog" => Some(COM),
        "inertia_tensor" | "i" => Some(INERTIA),
        "rotor_inertia" | "reflected_inertia" => Some(ARMATURE),
        _ => None,
    }
}

/// What a joint key means, in words.
pub fn describe(key: &str) -> &'static str {
    match key {
        OMEGA => "unit axis",
        Q => "point on the axis",
        V => "unit direction of travel",
        PITCH => "pitch (metres per radian)",
        NAME => "joint's name",
        LIMITS => "joint's limits",
        VELOCITY_LIMIT => "joint's velocity limit",
        EFFORT_LIMIT => "joint's effort limit",
        MASS => "mass of the body the joint moves",
        COM => "centre of mass of the body the joint moves",
        INERTIA => "inertia about the centre of mass",
        ARMATURE => "armature (reflected rotor inertia)",
        _ => "key",
    }
}

// The tolerances and the message helpers are the URDF reader's, shared
// with the run-time loader so that both front ends apply the same rules.
pub use screwgen_urdf::rules::{list, suggest, DEFAULT_SNAP};
