//! What the reader gives: plain numbers in the base frame at θ = 0, each
//! joint with where in the file it is written.

use crate::error::Position;

/// The identity rotation, by rows.
pub(crate) const IDENTITY: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// A rigid transform at θ = 0 in the base frame: a rotation by rows and a
/// translation (metres).
///
/// # Example
///
/// ```
/// use screwgen_urdf::Pose;
///
/// assert_eq!(Pose::IDENTITY.translation, [0.0; 3]);
/// assert_eq!(Pose::IDENTITY.rotation[1], [0.0, 1.0, 0.0]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// R, by rows.
    pub rotation: [[f64; 3]; 3],
    /// p.
    pub translation: [f64; 3],
}

impl Pose {
    /// No rotation, no translation.
    pub const IDENTITY: Pose = Pose {
        rotation: IDENTITY,
        translation: [0.0; 3],
    };
}

/// A URDF joint type that moves: the `type` attribute of a joint on a
/// chain or tree (`fixed` joints are folded into the poses after them).
///
/// # Example
///
/// ```
/// use screwgen_urdf::JointKind;
///
/// assert!(JointKind::Continuous.is_revolute());
/// assert!(!JointKind::Prismatic.is_revolute());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// `revolute`: rotation about the axis, with limits.
    Revolute,
    /// `continuous`: rotation about the axis without position limits.
    Continuous,
    /// `prismatic`: translation along the axis.
    Prismatic,
}

impl JointKind {
    /// Whether the joint rotates (`revolute` or `continuous`).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_urdf::JointKind;
    ///
    /// assert!(JointKind::Revolute.is_revolute());
    /// ```
    pub fn is_revolute(self) -> bool {
        matches!(self, JointKind::Revolute | JointKind::Continuous)
    }
}

/// A moving joint of a URDF, as a product-of-exponentials joint at θ = 0
/// in the base frame.
///
/// `axis` is the joint's `<axis xyz>` (default x) turned into the base
/// frame: ω of a revolute or continuous joint, the direction v of a
/// prismatic one; it is what the file says, so not yet checked to be a unit
/// vector (see [`rules::unit_axis`](crate::rules::unit_axis)). `point` is
/// the joint frame's origin in the base frame, a point q on a revolute
/// joint's axis (the twist is ξ = [−ω × q; ω]; for a prismatic joint it is
/// unused, ξ = [v; 0]). URDF has no helical joint: the pitch is always 0.
///
/// # Example
///
/// ```
/// use screwgen_urdf::{read_chain, JointKind};
///
/// let urdf = r#"<robot name="r"><link name="a"/><link name="b"/>
///   <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
///     <origin xyz="0 0 0.5"/><axis xyz="0 1 0"/>
///     <limit lower="-1" upper="1" velocity="2" effort="30"/></joint></robot>"#;
/// let joint = &read_chain(urdf, "a", "b").unwrap().joints[0];
/// assert_eq!((joint.name.as_str(), joint.kind), ("j", JointKind::Revolute));
/// assert_eq!((joint.axis, joint.point), ([0.0, 1.0, 0.0], [0.0, 0.0, 0.5]));
/// assert_eq!(joint.limits, Some([-1.0, 1.0]));
/// assert_eq!((joint.velocity, joint.effort), (Some(2.0), Some(30.0)));
/// assert_eq!(joint.position.as_ref().unwrap().line, 2);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfJoint {
    /// Its `name`.
    pub name: String,
    /// Its `type`.
    pub kind: JointKind,
    /// ω (revolute, continuous) or v (prismatic) in the base frame.
    pub axis: [f64; 3],
    /// q: the origin of the joint's frame in the base frame.
    pub point: [f64; 3],
    /// `[lower, upper]` of a revolute or prismatic joint's `<limit>` (each
    /// 0 when not written, as URDF says); `None` without a `<limit>` and
    /// for a continuous joint.
    pub limits: Option<[f64; 2]>,
    /// `<limit velocity>`: the largest |θ̇| (rad/s, or m/s), a positive
    /// number; `None` when absent or 0 (exporters write 0 for unknown).
    pub velocity: Option<f64>,
    /// `<limit effort>`: the largest |τ| (N·m, or N), a positive number;
    /// `None` when absent or 0.
    pub effort: Option<f64>,
    /// Where the `<joint>` is written.
    pub position: Option<Position>,
    /// Where its `<axis>` is written (none: the default axis x).
    pub axis_position: Option<Position>,
    /// Where its `<limit>` is written.
    pub limits_position: Option<Position>,
    /// The body the joint moves, merged: its child link and every link
    /// rigidly attached behind it (through fixed joints, and through moving
    /// joints that are not on the chain or tree, held at θ = 0), by the
    /// parallel-axis theorem, in the base frame at θ = 0. Massless (all
    /// zeros) when none of them has an `<inertial>`.
    pub inertial: UrdfInertial,
    /// The `<inertial>`s merged into [`inertial`](Self::inertial), each as
    /// written but in the base frame at θ = 0, in the order the links are
    /// reached (the joint's child link first): what the rules check, each at
    /// the place it is written.
    pub link_inertials: Vec<UrdfInertial>,
}

/// The mass properties of a rigid body in the base frame at θ = 0: the
/// `<inertial>` of a link (its `<origin>`, `<mass value>` and `<inertia
/// ixx ixy ixz iyy iyz izz>` turned into the base frame), or the merged
/// body a joint moves ([`UrdfJoint::inertial`]).
///
/// - `mass` m (kg);
/// - `center_of_mass` c (m), in the base frame;
/// - `inertia` I_c (kg·m²) about the centre of mass, base-frame axes, by
///   rows: R I Rᵀ of the file's inertia, R the rotation of the
///   `<inertial>`'s frame in the base frame.
///
/// A link without `<inertial>` is massless: it contributes nothing.
/// [`UrdfChain::checked`] applies the rules
/// ([`rules::mass_problem`](crate::rules::mass_problem),
/// [`rules::inertia_problem`](crate::rules::inertia_problem)) to every
/// `<inertial>` that counts.
///
/// # Example
///
/// ```
/// use screwgen_urdf::read_chain;
///
/// let urdf = r#"<robot name="r"><link name="a"/>
///   <link name="b"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
///     <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.25"/></inertial></link>
///   <joint name="j" type="continuous"><parent link="a"/><child link="b"/>
///     <origin xyz="0 0 1"/></joint></robot>"#;
/// let body = &read_chain(urdf, "a", "b").unwrap().joints[0].inertial;
/// assert_eq!(body.mass, 2.0);
/// assert_eq!(body.center_of_mass, [0.5, 0.0, 1.0]);
/// assert_eq!(body.inertia[2][2], 0.25);
/// assert_eq!(body.link, "b");
/// assert_eq!(body.position.as_ref().unwrap().line, 2);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfInertial {
    /// The link whose `<inertial>` it is; for a merged body, the joint's
    /// child link.
    pub link: String,
    /// m, in kg.
    pub mass: f64,
    /// c, in the base frame at θ = 0.
    pub center_of_mass: [f64; 3],
    /// I_c about c, base-frame axes, by rows.
    pub inertia: [[f64; 3]; 3],
    /// Where the `<inertial>` is written; for a merged body, the first one
    /// merged (`None`: no link of the body has one).
    pub position: Option<Position>,
}

impl UrdfInertial {
    /// No mass (all zeros) for link `link`, at no place of the file.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_urdf::UrdfInertial;
    ///
    /// let nothing = UrdfInertial::massless("tool");
    /// assert_eq!((nothing.mass, nothing.inertia), (0.0, [[0.0; 3]; 3]));
    /// ```
    pub fn massless(link: &str) -> Self {
        UrdfInertial {
            link: link.to_string(),
            mass: 0.0,
            center_of_mass: [0.0; 3],
            inertia: [[0.0; 3]; 3],
            position: None,
        }
    }

    /// The rigid union of `self` and `other` (both in the same frame): the
    /// masses added, the centre of mass their weighted mean, and the
    /// inertia about it by the parallel-axis theorem,
    /// I = Σ_k [I_k + m_k (‖d_k‖² 1 − d_k d_kᵀ)], d_k = c_k − c.
    /// A massless sum keeps the centre of mass of `self`. The name and
    /// position are those of `self` (or of `other` if `self` has none).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen_urdf::UrdfInertial;
    ///
    /// let point = |x: f64| UrdfInertial {
    ///     mass: 1.0,
    ///     center_of_mass: [x, 0.0, 0.0],
    ///     ..UrdfInertial::massless("p")
    /// };
    /// // Two unit masses at x = ±1: 2 kg at 0, I_yy = I_zz = 2.
    /// let both = point(-1.0).merged(&point(1.0));
    /// assert_eq!((both.mass, both.center_of_mass), (2.0, [0.0; 3]));
    /// assert_eq!(both.inertia, [[0.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]]);
    /// ```
    pub fn merged(&self, other: &UrdfInertial) -> UrdfInertial {
        let mass = self.mass + other.mass;
        let center_of_mass = if mass > 0.0 {
            [0, 1, 2].map(|i| {
                (self.mass * self.center_of_mass[i] + other.mass * other.center_of_mass[i]) / mass
            })
        } else {
            self.center_of_mass
        };
        let mut inertia = [[0.0; 3]; 3];
        for body in [self, other] {
            let d = [0, 1, 2].map(|i| body.center_of_mass[i] - center_of_mass[i]);
            let squared: f64 = d.iter().map(|x| x * x).sum();
            for (i, row) in inertia.iter_mut().enumerate() {
                for (j, entry) in row.iter_mut().enumerate() {
                    let identity = if i == j { squared } else { 0.0 };
                    *entry += body.inertia[i][j] + body.mass * (identity - d[i] * d[j]);
                }
            }
        }
        UrdfInertial {
            link: self.link.clone(),
            mass,
            center_of_mass,
            inertia,
            position: self.position.clone().or_else(|| other.position.clone()),
        }
    }
}

/// The serial chain of a URDF from a base link to a tip link: its moving
/// joints base to tip and the tip link's pose at θ = 0 in the base frame.
///
/// # Example
///
/// ```
/// use screwgen_urdf::read_chain;
///
/// let urdf = r#"<robot name="r"><link name="a"/><link name="b"/><link name="tool"/>
///   <joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint>
///   <joint name="flange" type="fixed"><parent link="b"/><child link="tool"/>
///     <origin xyz="0.1 0 0"/></joint></robot>"#;
/// let chain = read_chain(urdf, "a", "tool").unwrap();
/// assert_eq!(chain.joints.len(), 1);
/// assert_eq!(chain.home_pose.translation, [0.1, 0.0, 0.0]);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfChain {
    /// The moving joints, base to tip (θ's order).
    pub joints: Vec<UrdfJoint>,
    /// g0: the tip link's pose at θ = 0 in the base frame.
    pub home_pose: Pose,
}

/// How a mimic joint follows another: θ = multiplier · θ_master + offset.
///
/// # Example
///
/// ```
/// use screwgen_urdf::read_tree;
///
/// let urdf = r#"<robot name="r"><link name="p"/><link name="l"/><link name="r"/>
///   <joint name="a" type="prismatic"><parent link="p"/><child link="l"/></joint>
///   <joint name="b" type="prismatic"><parent link="p"/><child link="r"/>
///     <mimic joint="a" multiplier="-1" offset="0.01"/></joint></robot>"#;
/// let tree = read_tree(urdf, "p", &["l", "r"]).unwrap();
/// let mimic = tree.joints[1].mimic.as_ref().unwrap();
/// assert_eq!((mimic.master, mimic.multiplier, mimic.offset), (0, -1.0, 0.01));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfMimic {
    /// The index in [`UrdfTree::joints`] of the root master: a joint that
    /// mimics none (a mimic of a mimic is resolved, its couplings composed).
    pub master: usize,
    /// The factor on the master's θ (`multiplier`, default 1).
    pub multiplier: f64,
    /// The offset added (`offset`, default 0).
    pub offset: f64,
    /// Where the `<mimic>` is written.
    pub position: Option<Position>,
}

/// A joint of a [`UrdfTree`]: the joint, the moving joint it is mounted
/// behind, and what drives it if it is a mimic joint.
///
/// # Example
///
/// ```
/// use screwgen_urdf::read_tree;
///
/// let urdf = r#"<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
///   <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
///   <joint name="j2" type="continuous"><parent link="b"/><child link="c"/></joint></robot>"#;
/// let tree = read_tree(urdf, "a", &["c"]).unwrap();
/// assert_eq!((tree.joints[0].parent, tree.joints[1].parent), (None, Some(0)));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfTreeJoint {
    /// The joint.
    pub joint: UrdfJoint,
    /// The index in [`UrdfTree::joints`] of the nearest moving joint above
    /// it (smaller than its own), `None` on the base.
    pub parent: Option<usize>,
    /// What drives it, for a mimic joint (it then has no entry in θ).
    pub mimic: Option<UrdfMimic>,
}

/// A frame of a [`UrdfTree`]: a link asked for, the moving joint it is
/// fixed behind and its pose at θ = 0 in the base frame.
///
/// # Example
///
/// ```
/// use screwgen_urdf::read_tree;
///
/// let urdf = r#"<robot name="r"><link name="a"/><link name="b"/>
///   <joint name="j" type="continuous"><parent link="a"/><child link="b"/>
///     <origin xyz="0 0 1"/></joint></robot>"#;
/// let tree = read_tree(urdf, "a", &["b", "a"]).unwrap();
/// assert_eq!((tree.frames[0].name.as_str(), tree.frames[0].parent), ("b", Some(0)));
/// assert_eq!(tree.frames[0].home_pose.translation, [0.0, 0.0, 1.0]);
/// assert_eq!(tree.frames[1].parent, None);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfFrame {
    /// The link's name.
    pub name: String,
    /// The index in [`UrdfTree::joints`] of the nearest moving joint above
    /// the link, `None` if none moves it.
    pub parent: Option<usize>,
    /// g0: the link's pose at θ = 0 in the base frame.
    pub home_pose: Pose,
}

/// The kinematic tree of a URDF from a base link to several links: the
/// moving joints on the paths to them, parents first, and one frame per
/// link asked for, in the order asked.
///
/// The joints are depth-first from the base, the children of a link in the
/// order the file writes their joints; θ holds those without a mimic, in
/// that order.
///
/// # Example
///
/// ```
/// use screwgen_urdf::read_tree;
///
/// let urdf = r#"<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
///   <joint name="left" type="continuous"><parent link="a"/><child link="b"/></joint>
///   <joint name="right" type="continuous"><parent link="a"/><child link="c"/></joint></robot>"#;
/// let tree = read_tree(urdf, "a", &["c", "b"]).unwrap();
/// // File order, not the order of `frames`.
/// assert_eq!(tree.joints[0].joint.name, "left");
/// assert_eq!(tree.frames[0].parent, Some(1));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfTree {
    /// The joints, parents first.
    pub joints: Vec<UrdfTreeJoint>,
    /// The frames, in the order asked for.
    pub frames: Vec<UrdfFrame>,
}
