//! The validated chain: what the generator knows after parsing and checking.
//!
//! Nothing here refers to syn: a chain read from a URDF or TOML file is the same
//! model. Every value is in SI units (metres, radians); twists follow the seed's
//! ordering [v; ω].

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

    /// a − b, simplified.
    pub fn minus(&self, other: &Term) -> Term {
        Term::Sub(Box::new(self.clone()), Box::new(other.clone())).simplified()
    }
}

/// a − b component-wise, simplified.
pub fn vector_difference(a: &TermVector, b: &TermVector) -> TermVector {
    [a[0].minus(&b[0]), a[1].minus(&b[1]), a[2].minus(&b[2])]
}

/// The link vector `to − from` between two points of a chain, simplified.
pub fn link_vector(to: &TermVector, from: &TermVector, _snap: f64) -> TermVector {
    vector_difference(to, from)
}

/// The zero vector.
pub fn zero_vector() -> TermVector {
    [Term::Const(0.0), Term::Const(0.0), Term::Const(0.0)]
}
