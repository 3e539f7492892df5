//! Independent oracles and random inputs for the unit tests.

use nalgebra::{Matrix3, Matrix4, Vector3};

use crate::chain::joint::Joint;
use crate::chain::serial::poe::PoeChain;
use crate::chain::tree::poe_tree::{Mimic, PoeTree, TreeFrame, TreeJoint};
use crate::geometry::inertia::Inertial;
use crate::geometry::se3::Se3;
use crate::geometry::twist::Twist;

/// The workspace's seeded generator (`screwgen_testkit::Rng`: uniform
/// numbers, `vector3`, `rotation`, ...) with the runtime's own types on
/// top: the kit depends on no screwgen crate.
pub(crate) struct Rng(screwgen_testkit::Rng);

/// The generator's former name (an LCG before the kit), still used by the
/// lanes' and the closed-form IK's tests.
pub(crate) type Lcg = Rng;

impl Rng {
    pub(crate) fn new(seed: u64) -> Self {
        Rng(screwgen_testkit::Rng::new(seed))
    }

    /// A twist with both parts uniform in [−scale, scale)³.
    pub(crate) fn twist(&mut self, scale: f64) -> Twist<f64> {
        let v = self.vector3(scale);
        let w = self.vector3(scale);
        Twist::new(v.x, v.y, v.z, w.x, w.y, w.z)
    }

    /// A pose with a rotation from a random unit quaternion (nalgebra's
    /// conversion, not screwgen's exp) and a translation in [−2, 2]³.
    pub(crate) fn pose(&mut self) -> Se3<f64> {
        let rotation = self.rotation();
        Se3::from_parts(rotation, self.vector3(2.0))
    }
}

impl core::ops::Deref for Rng {
    type Target = screwgen_testkit::Rng;
    fn deref(&self) -> &Self::Target {
        &self.0
    }
}

impl core::ops::DerefMut for Rng {
    fn deref_mut(&mut self) -> &mut Self::Target {
        &mut self.0
    }
}

/// A random unit vector.
pub(crate) fn random_unit(rng: &mut Rng) -> Vector3<f64> {
    loop {
        let v = rng.vector3(1.0);
        if v.norm() > 0.1 {
            return v.normalize();
        }
    }
}

/// The kind of each joint of a [`random_chain`].
#[derive(Clone, Copy)]
pub(crate) enum Kind {
    Revolute,
    Prismatic,
    Helical,
    /// One of the three, drawn at random.
    Any,
}

/// A random joint of `kind`: a random unit axis (or direction), a point on
/// it in [−1, 1]³, a pitch in [−0.3, 0.3].
pub(crate) fn random_joint(rng: &mut Rng, kind: Kind) -> Joint<f64> {
    match kind {
        Kind::Revolute => Joint::revolute(random_unit(rng), rng.vector3(1.0)),
        Kind::Prismatic => Joint::prismatic(random_unit(rng)),
        Kind::Helical => Joint::helical(random_unit(rng), rng.vector3(1.0), rng.uniform(-0.3, 0.3)),
        Kind::Any => {
            let kind = match (rng.unit() * 3.0) as u32 {
                0 => Kind::Revolute,
                1 => Kind::Prismatic,
                _ => Kind::Helical,
            };
            random_joint(rng, kind)
        }
    }
}

/// A random chain with a random home pose; joint i is of kind
/// `pattern[i % pattern.len()]`.
pub(crate) fn random_chain<const N: usize>(rng: &mut Rng, pattern: &[Kind]) -> PoeChain<f64, N> {
    let joints = core::array::from_fn(|i| random_joint(rng, pattern[i % pattern.len()]));
    PoeChain::new(joints, rng.pose()).unwrap()
}

/// A physical body: three point masses around a random centre, plus a
/// small solid sphere's inertia (never a triangle-inequality edge case by
/// accident, always a rigid body).
pub(crate) fn random_body(rng: &mut Rng) -> Inertial<f64> {
    let centre = rng.vector3(1.0);
    let points: [(f64, Vector3<f64>); 3] =
        core::array::from_fn(|_| (rng.uniform(0.1, 2.0), centre + rng.vector3(0.3)));
    let mass: f64 = points.iter().map(|(m, _)| m).sum();
    let com = points.iter().map(|(m, p)| p * *m).sum::<Vector3<f64>>() / mass;
    let mut inertia = Matrix3::identity() * (0.01 * mass);
    for (m, p) in &points {
        let d = p - com;
        inertia += (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * *m;
    }
    Inertial::new(mass, com, inertia)
}

/// `chain` with a [`random_body`] and a random armature in [0, 0.1) on
/// each joint.
pub(crate) fn with_bodies<const N: usize>(
    rng: &mut Rng,
    chain: PoeChain<f64, N>,
) -> PoeChain<f64, N> {
    let joints = chain.joints().map(|joint| {
        joint
            .with_inertial(random_body(rng))
            .with_armature(rng.uniform(0.0, 0.1))
    });
    PoeChain::new(joints, *chain.home_pose()).unwrap()
}

/// N values uniform in [−scale, scale).
pub(crate) fn random_vector<const N: usize>(rng: &mut Rng, scale: f64) -> [f64; N] {
    core::array::from_fn(|_| rng.uniform(-scale, scale))
}

/// Joint j of a random tree: a random joint on the base or a random
/// earlier joint, and if `mimic`, the mimic of a random earlier joint
/// (multiplier in [−2, 2), offset in [−0.5, 0.5)).
pub(crate) fn random_tree_joint(rng: &mut Rng, j: usize, mimic: bool) -> TreeJoint<f64> {
    let pick = rng.unit() * (j + 1) as f64;
    let parent = (pick as usize).checked_sub(1);
    let joint = TreeJoint::new(random_joint(rng, Kind::Any), parent);
    if mimic {
        let master = (rng.unit() * j as f64) as usize;
        joint.mimicking(Mimic::new(
            master,
            rng.uniform(-2.0, 2.0),
            rng.uniform(-0.5, 0.5),
        ))
    } else {
        joint
    }
}

/// A random tree: joint j hangs on the base or on a random earlier
/// joint (so it branches); `J − N` joints after the first are mimic
/// joints of a random earlier joint (itself perhaps a mimic); frames sit
/// on random joints or the base, at random poses.
pub(crate) fn random_tree<const N: usize, const F: usize, const J: usize>(
    rng: &mut Rng,
) -> PoeTree<f64, N, F, J> {
    let mut mimic = [false; J];
    let mut left = J - N;
    while left > 0 {
        let j = 1 + (rng.unit() * (J - 1) as f64) as usize;
        if !mimic[j] {
            mimic[j] = true;
            left -= 1;
        }
    }
    let joints = core::array::from_fn(|j| random_tree_joint(rng, j, mimic[j]));
    let frames = core::array::from_fn(|_| {
        let pick = (rng.unit() * (J + 1) as f64) as usize;
        TreeFrame::new(pick.checked_sub(1), rng.pose())
    });
    PoeTree::new(joints, frames).unwrap()
}

pub(crate) fn expm3(matrix: &Matrix3<f64>) -> Matrix3<f64> {
    screwgen_testkit::se3::expm(matrix)
}

pub(crate) fn expm4(matrix: &Matrix4<f64>) -> Matrix4<f64> {
    screwgen_testkit::se3::expm(matrix)
}

pub(crate) use screwgen_testkit::ulps;

/// A fixed-capacity string, to test `Display` without the heap.
pub(crate) struct Buffer {
    bytes: [u8; 256],
    len: usize,
}

impl Buffer {
    pub(crate) fn as_str(&self) -> &str {
        core::str::from_utf8(&self.bytes[..self.len]).unwrap()
    }
}

impl core::fmt::Write for Buffer {
    fn write_str(&mut self, s: &str) -> core::fmt::Result {
        let end = self.len + s.len();
        if end > self.bytes.len() {
            return Err(core::fmt::Error);
        }
        self.bytes[self.len..end].copy_from_slice(s.as_bytes());
        self.len = end;
        Ok(())
    }
}

/// `value` as its `Display` writes it.
pub(crate) fn displayed(value: &dyn core::fmt::Display) -> Buffer {
    use core::fmt::Write;
    let mut buffer = Buffer {
        bytes: [0; 256],
        len: 0,
    };
    write!(buffer, "{value}").unwrap();
    buffer
}

/// `joint` in `f32`, without limits (the f32-against-f64 tests).
pub(crate) fn joint_as_f32(joint: &Joint<f64>) -> Joint<f32> {
    use crate::chain::joint::JointKind;
    Joint {
        kind: match joint.kind {
            JointKind::Helical { pitch } => JointKind::Helical {
                pitch: pitch as f32,
            },
            JointKind::Revolute => JointKind::Revolute,
            JointKind::Prismatic => JointKind::Prismatic,
        },
        axis: joint.axis.cast(),
        point: joint.point.cast(),
        velocity_limit: None,
        effort_limit: None,
        limits: None,
        inertial: crate::geometry::inertia::Inertial::massless(),
        armature: 0.0,
    }
}
