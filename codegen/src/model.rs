//! The validated chain: what the generator knows after parsing and checking.
//!
//! Nothing here refers to syn: a chain read from a URDF or TOML file is the same
//! model. Every value is in SI units (metres, radians); twists are [v; ω],
//! linear part first.

/// The scalar type the generated code computes in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ScalarType {
    /// `f32`, for embedded targets.
    F32,
    /// `f64`, the default.
    F64,
}

impl ScalarType {
    /// The Rust name of the type.
    pub fn name(self) -> &'static str {
        match self {
            ScalarType::F32 => "f32",
            ScalarType::F64 => "f64",
        }
    }
}

/// A scalar quantity of the chain: a constant, a field of the robot struct, or
/// arithmetic of those. Constant subexpressions are folded during validation.
#[derive(Clone, Debug, PartialEq)]
pub enum Term {
    /// A number.
    Const(f64),
    /// A field of the struct, by index into [`Chain::parameters`].
    Parameter(usize),
    /// −a.
    Neg(Box<Term>),
    /// a + b.
    Add(Box<Term>, Box<Term>),
    /// a − b.
    Sub(Box<Term>, Box<Term>),
    /// a · b.
    Mul(Box<Term>, Box<Term>),
    /// a / b.
    Div(Box<Term>, Box<Term>),
}

impl Term {
    /// The term's value when it depends on no parameter.
    pub fn constant(&self) -> Option<f64> {
        match self {
            Term::Const(value) => Some(*value),
            Term::Parameter(_) => None,
            Term::Neg(a) => Some(-a.constant()?),
            Term::Add(a, b) => Some(a.constant()? + b.constant()?),
            Term::Sub(a, b) => Some(a.constant()? - b.constant()?),
            Term::Mul(a, b) => Some(a.constant()? * b.constant()?),
            Term::Div(a, b) => Some(a.constant()? / b.constant()?),
        }
    }

    /// The term's value for the given parameter values.
    pub fn evaluate(&self, parameters: &[f64]) -> f64 {
        match self {
            Term::Const(value) => *value,
            Term::Parameter(index) => parameters[*index],
            Term::Neg(a) => -a.evaluate(parameters),
            Term::Add(a, b) => a.evaluate(parameters) + b.evaluate(parameters),
            Term::Sub(a, b) => a.evaluate(parameters) - b.evaluate(parameters),
            Term::Mul(a, b) => a.evaluate(parameters) * b.evaluate(parameters),
            Term::Div(a, b) => a.evaluate(parameters) / b.evaluate(parameters),
        }
    }
}

/// The identity rotation.
pub const IDENTITY: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// A point or vector whose components are terms.
pub type TermVector = [Term; 3];

/// How a joint moves, with its screw data at the zero configuration.
#[derive(Clone, Debug, PartialEq)]
pub enum Motion {
    /// Rotation about the unit `axis` through `point`: ξ = [−ω × q; ω].
    Revolute {
        /// ω, a unit vector.
        axis: [f64; 3],
        /// q, any point on the axis.
        point: TermVector,
    },
    /// Translation along the unit `direction`: ξ = [v; 0].
    Prismatic {
        /// v, a unit vector.
        direction: [f64; 3],
    },
    /// Screw motion about `axis` through `point` with `pitch` h (metres per
    /// radian): ξ = [−ω × q + h ω; ω].
    Helical {
        /// ω, a unit vector.
        axis: [f64; 3],
        /// q, any point on the axis.
        point: TermVector,
        /// h.
        pitch: Term,
    },
}

/// One joint of the chain.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// The joint's name, if it was given one.
    pub name: Option<String>,
    /// Its motion.
    pub motion: Motion,
    /// Lower and upper limit of θ (radians or metres), if given.
    pub limits: Option<[Term; 2]>,
    /// The largest |θ̇| (rad/s, or m/s), if given; positive.
    pub velocity_limit: Option<Term>,
    /// The largest |τ| (N·m, or N), if given; positive.
    pub effort_limit: Option<Term>,
    /// The rigid body the joint moves and its armature (massless unless given).
    pub body: Body,
}

/// The mass properties of the rigid body a joint moves (every link fixed
/// behind it merged), all in the base frame at θ = 0, and the joint's
/// armature.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// m (kg), m ≥ 0.
    pub mass: Term,
    /// c (m), the centre of mass.
    pub center_of_mass: TermVector,
    /// I_c (kg·m²), the inertia about the centre of mass, by rows; symmetric
    /// positive semi-definite.
    pub inertia: [TermVector; 3],
    /// a (kg·m², or kg): the reflected rotor inertia added to M's diagonal.
    pub armature: Term,
}

impl Body {
    /// No mass, no armature.
    pub fn massless() -> Self {
        Body {
            mass: Term::Const(0.0),
            center_of_mass: zero_vector(),
            inertia: [zero_vector(), zero_vector(), zero_vector()],
            armature: Term::Const(0.0),
        }
    }

    /// Whether the body is constant zero: no mass, inertia or armature.
    pub fn is_massless(&self) -> bool {
        let zero = |t: &Term| t.constant() == Some(0.0);
        zero(&self.mass) && zero(&self.armature) && self.inertia.iter().flatten().all(zero)
    }
}

impl Default for Body {
    fn default() -> Self {
        Self::massless()
    }
}

/// The tool pose at the zero configuration, g0 = (R0, p0).
#[derive(Clone, Debug, PartialEq)]
pub struct HomePose {
    /// R0 by rows; a rotation matrix.
    pub rotation: [[f64; 3]; 3],
    /// p0.
    pub translation: TermVector,
}

/// A parameter of the chain: a field of the robot struct.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Parameter {
    /// The field's name.
    pub name: String,
}

/// A validated serial chain, base to tool.
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    /// The scalar type of the generated code.
    pub scalar: ScalarType,
    /// The joints, base to tool; never empty.
    pub joints: Vec<Joint>,
    /// g0.
    pub home_pose: HomePose,
    /// The struct fields the chain refers to, in order of first use.
    pub parameters: Vec<Parameter>,
    /// The snapping threshold the chain was validated with: constants within
    /// it of 0 became 0. The generator applies it to the link vectors it
    /// derives too (differences of points), so that no residue of a
    /// subtraction reaches the generated code.
    pub snap: f64,
}

impl Chain {
    /// The number of joints, N.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }
}

/// How a mimic joint follows an independent one: θ = multiplier · θ_master + offset.
#[derive(Clone, Debug, PartialEq)]
pub struct Coupling {
    /// The index in `Tree::joints` of the independent joint it follows
    /// (a mimic of a mimic is resolved to the root master when read).
    pub master: usize,
    /// The factor on the master's θ.
    pub multiplier: f64,
    /// The offset added (radians or metres).
    pub offset: f64,
}

/// One joint of a tree: its motion at θ = 0 in the base frame, the joint it
/// is mounted on and, for a mimic joint, what drives it.
#[derive(Clone, Debug, PartialEq)]
pub struct TreeJoint {
    /// The joint.
    pub joint: Joint,
    /// The index in [`Tree::joints`] of its parent joint (always smaller),
    /// `None` on the base.
    pub parent: Option<usize>,
    /// The coupling of a mimic joint (which then has no entry in θ).
    pub mimic: Option<Coupling>,
}

/// A frame of a tree: the joint it moves with and its pose at θ = 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Its name (the URDF link, or the attribute's `name`).
    pub name: String,
    /// The index in [`Tree::joints`] of the joint it is fixed behind, `None`
    /// on the base.
    pub parent: Option<usize>,
    /// g0 of the frame, in the base frame.
    pub home_pose: HomePose,
}

/// A validated kinematic tree: joints parents first, each frame behind one
/// of them. A serial chain is the tree with one frame and no branch
/// ([`Tree::from_chain`]).
///
/// θ holds the independent joints (those without a [`Coupling`]) in the
/// order of [`Tree::joints`]; a URDF tree lists its joints depth-first from
/// the base, children in the order the file writes them.
#[derive(Clone, Debug, PartialEq)]
pub struct Tree {
    /// The scalar type of the generated code.
    pub scalar: ScalarType,
    /// The joints, parents first; never empty.
    pub joints: Vec<TreeJoint>,
    /// The frames, in the order asked for; never empty.
    pub frames: Vec<Frame>,
    /// The struct fields the tree refers to, in order of first use.
    pub parameters: Vec<Parameter>,
    /// The snapping threshold (see [`Chain::snap`]).
    pub snap: f64,
}

impl Tree {
    /// The serial `chain` as a tree: each joint on the one before, one frame
    /// named `frame` behind the last.
    pub fn from_chain(chain: &Chain, frame: &str) -> Tree {
        let joints = chain
            .joints
            .iter()
            .enumerate()
            .map(|(index, joint)| TreeJoint {
                joint: joint.clone(),
                parent: index.checked_sub(1),
                mimic: None,
            })
            .collect();
        Tree {
            scalar: chain.scalar,
            joints,
            frames: vec![Frame {
                name: frame.to_string(),
                parent: chain.dof().checked_sub(1),
                home_pose: chain.home_pose.clone(),
            }],
            parameters: chain.parameters.clone(),
            snap: chain.snap,
        }
    }

    /// The tree with its numbers snapped in its joint frames, as the
    /// generated code computes them
    /// ([`snap_in_joint_frames`](screwgen_urdf::rules::snap_in_joint_frames)),
    /// so that `to_poe_tree`, a run-time tree loaded from the same file and
    /// the generated code agree to rounding. A tree with a parameter in its
    /// points is kept as it is (its numbers are not known here).
    pub fn snapped_in_joint_frames(mut self) -> Tree {
        use screwgen_urdf::rules::{snap_in_joint_frames, TreeAxis, TreeFramePose};
        let constant = |v: &TermVector| -> Option<[f64; 3]> {
            Some([v[0].constant()?, v[1].constant()?, v[2].constant()?])
        };
        let mut axes = Vec::with_capacity(self.joints.len());
        for joint in &self.joints {
            let (axis, point) = match &joint.joint.motion {
                Motion::Revolute { axis, point } | Motion::Helical { axis, point, .. } => {
                    let Some(point) = constant(point) else {
                        return self;
                    };
                    (*axis, Some(point))
                }
                Motion::Prismatic { direction } => (*direction, None),
            };
            axes.push(TreeAxis {
                parent: joint.parent,
                axis,
                point,
            });
        }
        let mut poses = Vec::with_capacity(self.frames.len());
        for frame in &self.frames {
            let Some(translation) = constant(&frame.home_pose.translation) else {
                return self;
            };
            poses.push(TreeFramePose {
                parent: frame.parent,
                rotation: frame.home_pose.rotation,
                translation,
            });
        }
        snap_in_joint_frames(&mut axes, &mut poses, self.snap);
        for (joint, snapped) in self.joints.iter_mut().zip(&axes) {
            match &mut joint.joint.motion {
                Motion::Revolute { axis, point } | Motion::Helical { axis, point, .. } => {
                    *axis = snapped.axis;
                    *point = snapped.point.expect("a point was given").map(Term::Const);
                }
                Motion::Prismatic { direction } => *direction = snapped.axis,
            }
        }
        for (frame, snapped) in self.frames.iter_mut().zip(&poses) {
            frame.home_pose.rotation = snapped.rotation;
            frame.home_pose.translation = snapped.translation.map(Term::Const);
        }
        self
    }

    /// The number of independent joints, N (the length of θ).
    pub fn dof(&self) -> usize {
        self.joints.iter().filter(|j| j.mimic.is_none()).count()
    }

    /// The number of frames, F.
    pub fn frame_count(&self) -> usize {
        self.frames.len()
    }

    /// The index in θ of each joint: its own for an independent joint, its
    /// master's for a mimic joint.
    pub fn coordinates(&self) -> Vec<usize> {
        let mut own = Vec::with_capacity(self.joints.len());
        let mut next = 0;
        for joint in &self.joints {
            own.push(next);
            if joint.mimic.is_none() {
                next += 1;
            }
        }
        self.joints
            .iter()
            .enumerate()
            .map(|(index, joint)| match &joint.mimic {
                Some(coupling) => own[coupling.master],
                None => own[index],
            })
            .collect()
    }

    /// The joints from the base to joint `joint`, base first, `joint` last.
    pub fn path_to(&self, joint: Option<usize>) -> Vec<usize> {
        let mut path = Vec::new();
        let mut at = joint;
        while let Some(index) = at {
            path.push(index);
            at = self.joints[index].parent;
        }
        path.reverse();
        path
    }

    /// The independent joints, in the order of θ.
    pub fn independent_joints(&self) -> impl Iterator<Item = (usize, &TreeJoint)> {
        self.joints
            .iter()
            .enumerate()
            .filter(|(_, joint)| joint.mimic.is_none())
    }
}

/// A polynomial in the parameters: monomial (sorted parameter indices) to
/// coefficient. The normal form that makes `(l1 + l2) − l1` equal `l2`.
type Polynomial = std::collections::BTreeMap<Vec<usize>, f64>;

fn polynomial(term: &Term) -> Option<Polynomial> {
    let combine = |a: Polynomial, b: Polynomial, sign: f64| {
        let mut sum = a;
        for (monomial, coefficient) in b {
            *sum.entry(monomial).or_insert(0.0) += sign * coefficient;
        }
        sum
    };
    Some(match term {
        Term::Const(value) => Polynomial::from([(Vec::new(), *value)]),
        Term::Parameter(index) => Polynomial::from([(vec![*index], 1.0)]),
        Term::Neg(a) => polynomial(a)?.into_iter().map(|(m, c)| (m, -c)).collect(),
        Term::Add(a, b) => combine(polynomial(a)?, polynomial(b)?, 1.0),
        Term::Sub(a, b) => combine(polynomial(a)?, polynomial(b)?, -1.0),
        Term::Mul(a, b) => {
            let (a, b) = (polynomial(a)?, polynomial(b)?);
            let mut product = Polynomial::new();
            for (ma, ca) in &a {
                for (mb, cb) in &b {
                    let mut monomial: Vec<usize> = ma.iter().chain(mb).copied().collect();
                    monomial.sort_unstable();
                    *product.entry(monomial).or_insert(0.0) += ca * cb;
                }
            }
            product
        }
        Term::Div(a, b) => {
            let divisor = b.constant()?;
            polynomial(a)?
                .into_iter()
                .map(|(m, c)| (m, c / divisor))
                .collect()
        }
    })
}

impl Term {
    /// The same value in a normal form: a sum of monomials when the term is a
    /// polynomial in the parameters, the term itself otherwise.
    pub fn simplified(&self) -> Term {
        let Some(polynomial) = polynomial(self) else {
            return self.clone();
        };
        let mut sum: Option<Term> = None;
        for (monomial, coefficient) in polynomial.into_iter().filter(|(_, c)| *c != 0.0) {
            let mut product: Option<Term> = None;
            for &index in &monomial {
                let factor = Term::Parameter(index);
                product = Some(match product {
                    None => factor,
                    Some(p) => Term::Mul(Box::new(p), Box::new(factor)),
                });
            }
            let term = match product {
                None => Term::Const(coefficient),
                Some(p) if coefficient == 1.0 => p,
                Some(p) if coefficient == -1.0 => Term::Neg(Box::new(p)),
                Some(p) => Term::Mul(Box::new(Term::Const(coefficient)), Box::new(p)),
            };
            sum = Some(match sum {
                None => term,
                Some(s) => Term::Add(Box::new(s), Box::new(term)),
            });
        }
        sum.unwrap_or(Term::Const(0.0))
    }

    /// The same term with every constant within `snap` of 0 replaced by 0.
    pub fn snapped(self, snap: f64) -> Term {
        let map = |t: Box<Term>| Box::new(t.snapped(snap));
        match self {
            Term::Const(value) => Term::Const(screwgen_urdf::rules::snap_constant(value, snap)),
            Term::Parameter(_) => self,
            Term::Neg(a) => Term::Neg(map(a)),
            Term::Add(a, b) => Term::Add(map(a), map(b)),
            Term::Sub(a, b) => Term::Sub(map(a), map(b)),
            Term::Mul(a, b) => Term::Mul(map(a), map(b)),
            Term::Div(a, b) => Term::Div(map(a), map(b)),
        }
    }

    /// a − b, simplified.
    pub fn minus(&self, other: &Term) -> Term {
        Term::Sub(Box::new(self.clone()), Box::new(other.clone())).simplified()
    }
}

/// The link vector `to − from` between two points of a chain, simplified,
/// with its constants snapped like every other constant of the chain: within
/// `snap` of 0 they become 0, and the difference of two constants is written
/// with the digits they had ([`tidy_difference`]).
pub fn link_vector(to: &TermVector, from: &TermVector, snap: f64) -> TermVector {
    [0, 1, 2].map(|i| match (to[i].constant(), from[i].constant()) {
        (Some(a), Some(b)) => Term::Const(tidy_difference(a, b, snap)),
        _ => to[i].minus(&from[i]).snapped(snap),
    })
}

/// `a − b` without the residue of the subtraction. Within `snap` of 0 it is
/// 0 (URDF UR5's wrist offsets differ by 5.2e−18, not by 0); otherwise it is
/// the shortest decimal within the rounding error that `a` and `b` carry
/// (half an ulp each), so 0.81725 − 0.425 is 0.39225, not 0.39225000000000004.
pub fn tidy_difference(a: f64, b: f64, snap: f64) -> f64 {
    let difference = a - b;
    if difference.abs() <= snap {
        return 0.0;
    }
    let tolerance = f64::EPSILON * a.abs().max(b.abs());
    (1..17)
        .map(|digits| {
            format!("{difference:.*e}", digits - 1)
                .parse::<f64>()
                .expect("a formatted f64 parses")
        })
        .find(|candidate| (candidate - difference).abs() <= tolerance)
        .unwrap_or(difference)
}

/// The zero vector.
pub fn zero_vector() -> TermVector {
    [Term::Const(0.0), Term::Const(0.0), Term::Const(0.0)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn link_vectors_keep_the_digits_of_their_ends() {
        // The UR5's wrist_1 anchor (−0.425 − 0.39225, folded) less the elbow's.
        assert_eq!(-0.81725f64 - -0.425, -0.39225000000000004);
        assert_eq!(tidy_difference(-0.81725, -0.425, 1e-9), -0.39225);
        // A residue is snapped with the chain's threshold, and kept without one.
        let (a, b) = (-0.005490999999999991, -0.005490999999999996);
        assert_eq!(tidy_difference(a, b, 1e-9), 0.0);
        assert_ne!(tidy_difference(a, b, 0.0), 0.0);
        // Real geometry is not rounded.
        assert_eq!(tidy_difference(0.3, 0.1000001, 1e-9), 0.3 - 0.1000001);
        let to = [Term::Parameter(0), Term::Const(0.7), Term::Const(1e-12)];
        let from = [Term::Parameter(0), Term::Const(0.2), Term::Const(0.0)];
        assert_eq!(
            link_vector(&to, &from, 1e-9),
            [Term::Const(0.0), Term::Const(0.5), Term::Const(0.0)]
        );
    }
}
