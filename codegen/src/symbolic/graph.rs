//! A hash-consed expression graph that simplifies as it is built.
//!
//! Every node is created through the constructors of [`Graph`], which fold
//! constants, drop additions of 0 and multiplications by 0 and ±1, pull signs
//! out of products, keep a difference and its negation as one node and order
//! operands canonically, so that equal subexpressions are one node
//! (common-subexpression elimination for free).
//! Node ids grow in creation order, which is a topological order.

use std::collections::HashMap;

/// The id of a node in a [`Graph`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(u32);

impl NodeId {
    /// The node's position in creation order.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// One node of the graph.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant, by its bit pattern (never −0.0, never NaN).
    Const(u64),
    /// Parameter `i` of the chain (a field of the struct).
    Parameter(usize),
    /// θ_j, the joint variable.
    Angle(usize),
    /// Component `i` of a run-time input vector of the function (a tool point).
    Input(usize),
    /// sin θ_j.
    Sin(usize),
    /// cos θ_j.
    Cos(usize),
    /// −a.
    Neg(NodeId),
    /// a + b.
    Add(NodeId, NodeId),
    /// a · b.
    Mul(NodeId, NodeId),
    /// a / b.
    Div(NodeId, NodeId),
}

/// The graph.
#[derive(Clone, Debug, Default)]
pub struct Graph {
    nodes: Vec<Node>,
    lookup: HashMap<Node, NodeId>,
    /// Whether sin² θ + cos² θ folds to 1 ([`Graph::fold_pythagorean`]).
    pythagorean: bool,
}

impl Graph {
    /// An empty graph.
    pub fn new() -> Self {
        Self::default()
    }

    /// From now on, sin² θ_j + cos² θ_j is the constant 1. The trees' J^b
    /// (Ad⁻¹_{g_k} J^s_k) meets it where a frame's rotation meets a joint's
    /// axis; serial chains take other routes and leave it off, so that their
    /// generated code stays as it was.
    pub fn fold_pythagorean(&mut self) {
        self.pythagorean = true;
    }

    /// The node behind `id`.
    pub fn node(&self, id: NodeId) -> Node {
        self.nodes[id.index()]
    }

    /// The id of the node created `index`-th.
    pub fn id_at(&self, index: usize) -> NodeId {
        assert!(index < self.nodes.len(), "node {index} does not exist");
        NodeId(index as u32)
    }

    /// The number of nodes ever created.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether no node was created yet.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    fn intern(&mut self, node: Node) -> NodeId {
        if let Some(&id) = self.lookup.get(&node) {
            return id;
        }
        let id = NodeId(u32::try_from(self.nodes.len()).expect("expression graph too large"));
        self.nodes.push(node);
        self.lookup.insert(node, id);
        id
    }

    /// The constant `value`.
    pub fn constant(&mut self, value: f64) -> NodeId {
        debug_assert!(value.is_finite(), "non-finite constant {value}");
        // −0.0 and 0.0 are the same node.
        let value = if value == 0.0 { 0.0 } else { value };
        self.intern(Node::Const(value.to_bits()))
    }

    /// 0.
    pub fn zero(&mut self) -> NodeId {
        self.constant(0.0)
    }

    /// 1.
    pub fn one(&mut self) -> NodeId {
        self.constant(1.0)
    }

    /// Parameter `index`.
    pub fn parameter(&mut self, index: usize) -> NodeId {
        self.intern(Node::Parameter(index))
    }

    /// Component `index` of the function's input vector.
    pub fn input(&mut self, index: usize) -> NodeId {
        self.intern(Node::Input(index))
    }

    /// θ_joint.
    pub fn angle(&mut self, joint: usize) -> NodeId {
        self.intern(Node::Angle(joint))
    }

    /// sin θ_joint.
    pub fn sin(&mut self, joint: usize) -> NodeId {
        self.intern(Node::Sin(joint))
    }

    /// cos θ_joint.
    pub fn cos(&mut self, joint: usize) -> NodeId {
        self.intern(Node::Cos(joint))
    }

    /// The value of `id` if it is a constant.
    pub fn as_constant(&self, id: NodeId) -> Option<f64> {
        match self.node(id) {
            Node::Const(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    /// Whether `id` is the constant `value`.
    pub fn is_constant(&self, id: NodeId, value: f64) -> bool {
        self.as_constant(id) == Some(value)
    }

    /// `x` if `id` is −x.
    fn negated(&self, id: NodeId) -> Option<NodeId> {
        match self.node(id) {
            Node::Neg(inner) => Some(inner),
            _ => None,
        }
    }

    /// −a.
    pub fn neg(&mut self, a: NodeId) -> NodeId {
        if let Some(value) = self.as_constant(a) {
            return self.constant(-value);
        }
        if let Some(inner) = self.negated(a) {
            return inner;
        }
        self.intern(Node::Neg(a))
    }

    /// a + b.
    pub fn add(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.as_constant(a), self.as_constant(b)) {
            (Some(x), Some(y)) => return self.constant(x + y),
            (Some(0.0), _) => return b,
            (_, Some(0.0)) => return a,
            _ => {}
        }
        if self.negated(a) == Some(b) || self.negated(b) == Some(a) {
            return self.zero();
        }
        if self.pythagorean && self.is_sin_cos_square_pair(a, b) {
            return self.one();
        }
        // Constants gather: (x + c1) + c2 = x + (c1 + c2), folded at compile time
        // (a reassociation: the sum may differ from the written one in the last bit).
        for (constant, other) in [(a, b), (b, a)] {
            if let (Some(c), Node::Add(x, y)) = (self.as_constant(constant), self.node(other)) {
                for (inner, rest) in [(x, y), (y, x)] {
                    if let Some(d) = self.as_constant(inner) {
                        let folded = self.constant(c + d);
                        return self.add(rest, folded);
                    }
                }
            }
        }
        if let (Some(x), Some(y)) = (self.negated(a), self.negated(b)) {
            let sum = self.add(x, y);
            return self.neg(sum);
        }
        // A difference x − y is one node with its negation y − x: it is kept
        // as x − y when x was created first, and as −(y − x) otherwise.
        for (minuend, subtrahend) in [(a, b), (b, a)] {
            if let Some(y) = self.negated(subtrahend) {
                if y < minuend {
                    let minus_minuend = self.neg(minuend);
                    let difference = self.add(y, minus_minuend);
                    return self.neg(difference);
                }
            }
        }
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        self.intern(Node::Add(a, b))
    }

    /// Whether {a, b} is {sin θ_j · sin θ_j, cos θ_j · cos θ_j}.
    fn is_sin_cos_square_pair(&self, a: NodeId, b: NodeId) -> bool {
        let square = |id: NodeId| match self.node(id) {
            Node::Mul(x, y) if x == y => Some(self.node(x)),
            _ => None,
        };
        matches!(
            (square(a), square(b)),
            (Some(Node::Sin(i)), Some(Node::Cos(j))) | (Some(Node::Cos(i)), Some(Node::Sin(j))) if i == j
        )
    }

    /// a − b.
    pub fn sub(&mut self, a: NodeId, b: NodeId) -> NodeId {
        let minus_b = self.neg(b);
        self.add(a, minus_b)
    }

    /// a · b.
    pub fn mul(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.as_constant(a), self.as_constant(b)) {
            (Some(x), Some(y)) => return self.constant(x * y),
            (Some(0.0), _) | (_, Some(0.0)) => return self.zero(),
            (Some(1.0), _) => return b,
            (_, Some(1.0)) => return a,
            (Some(-1.0), _) => return self.neg(b),
            (_, Some(-1.0)) => return self.neg(a),
            _ => {}
        }
        // Signs move out of products: (−x) y = −(x y), and c < 0 becomes −|c|.
        if let Some(x) = self.negated(a) {
            let product = self.mul(x, b);
            return self.neg(product);
        }
        if let Some(y) = self.negated(b) {
            let product = self.mul(a, y);
            return self.neg(product);
        }
        for (constant, other) in [(a, b), (b, a)] {
            if let Some(c) = self.as_constant(constant) {
                if c < 0.0 {
                    let magnitude = self.constant(-c);
                    let product = self.mul(magnitude, other);
                    return self.neg(product);
                }
                // c1 (c2 x) = (c1 c2) x.
                if let Node::Mul(x, y) = self.node(other) {
                    for (inner_constant, rest) in [(x, y), (y, x)] {
                        if let Some(d) = self.as_constant(inner_constant) {
                            let folded = self.constant(c * d);
                            return self.mul(folded, rest);
                        }
                    }
                }
            }
        }
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        self.intern(Node::Mul(a, b))
    }

    /// a / b. Division by a constant becomes multiplication by its reciprocal.
    pub fn div(&mut self, a: NodeId, b: NodeId) -> NodeId {
        if let Some(y) = self.as_constant(b) {
            debug_assert!(y != 0.0, "division by the constant zero");
            let reciprocal = self.constant(1.0 / y);
            return self.mul(a, reciprocal);
        }
        if self.is_constant(a, 0.0) {
            return a;
        }
        if let Some(x) = self.negated(a) {
            let quotient = self.div(x, b);
            return self.neg(quotient);
        }
        if let Some(y) = self.negated(b) {
            let quotient = self.div(a, y);
            return self.neg(quotient);
        }
        self.intern(Node::Div(a, b))
    }

    /// The value of every node, for the given parameters and joint variables.
    pub fn evaluate_all(&self, parameters: &[f64], theta: &[f64]) -> Vec<f64> {
        self.evaluate_all_with_inputs(parameters, theta, &[])
    }

    /// The value of every node, with the function's input vector too (missing
    /// inputs read as 0).
    pub fn evaluate_all_with_inputs(
        &self,
        parameters: &[f64],
        theta: &[f64],
        inputs: &[f64],
    ) -> Vec<f64> {
        let mut values: Vec<f64> = Vec::with_capacity(self.nodes.len());
        for node in &self.nodes {
            let value = match *node {
                Node::Const(bits) => f64::from_bits(bits),
                Node::Parameter(i) => parameters[i],
                Node::Input(i) => inputs.get(i).copied().unwrap_or(0.0),
                Node::Angle(j) => theta[j],
                Node::Sin(j) => theta[j].sin(),
                Node::Cos(j) => theta[j].cos(),
                Node::Neg(a) => -values[a.index()],
                Node::Add(a, b) => values[a.index()] + values[b.index()],
                Node::Mul(a, b) => values[a.index()] * values[b.index()],
                Node::Div(a, b) => values[a.index()] / values[b.index()],
            };
            values.push(value);
        }
        values
    }

    /// The nodes `outputs` depend on, as a mask over all node ids.
    pub fn live(&self, outputs: impl IntoIterator<Item = NodeId>) -> Vec<bool> {
        let mut live = vec![false; self.nodes.len()];
        let mut stack: Vec<NodeId> = outputs.into_iter().collect();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut live[id.index()], true) {
                continue;
            }
            match self.node(id) {
                Node::Neg(a) => stack.push(a),
                Node::Add(a, b) | Node::Mul(a, b) | Node::Div(a, b) => {
                    stack.push(a);
                    stack.push(b);
                }
                _ => {}
            }
        }
        live
    }

    /// The arithmetic the live nodes cost.
    pub fn cost(&self, live: &[bool]) -> OpCount {
        let mut count = OpCount::default();
        let mut trig = vec![false; self.nodes.len()];
        for (index, node) in self.nodes.iter().enumerate() {
            if !live[index] {
                continue;
            }
            match *node {
                Node::Add(..) => count.additions += 1,
                Node::Mul(..) => count.multiplications += 1,
                Node::Div(..) => count.divisions += 1,
                Node::Sin(j) | Node::Cos(j) => {
                    if j >= trig.len() {
                        trig.resize(j + 1, false);
                    }
                    trig[j] = true;
                }
                _ => {}
            }
        }
        count.sin_cos = trig.iter().filter(|&&used| used).count();
        count
    }
}

/// Arithmetic operations of a generated function (negations are free: they
/// fold into subtractions or sign flips).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCount {
    /// Additions and subtractions.
    pub additions: usize,
    /// Multiplications.
    pub multiplications: usize,
    /// Divisions.
    pub divisions: usize,
    /// `sin_cos` calls (one per joint whose angle is used).
    pub sin_cos: usize,
}

impl OpCount {
    /// Floating-point operations, excluding `sin_cos`.
    pub fn flops(&self) -> usize {
        self.additions + self.multiplications + self.divisions
    }
}

impl std::fmt::Display for OpCount {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let count = |n: usize, what: &str| match n {
            1 => format!("1 {what}"),
            _ => format!("{n} {what}s"),
        };
        write!(
            f,
            "{} sin_cos, {}, {}",
            self.sin_cos,
            count(self.multiplications, "multiplication"),
            count(self.additions, "addition")
        )?;
        if self.divisions > 0 {
            write!(f, ", {}", count(self.divisions, "division"))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folds_constants_and_identities() {
        let mut g = Graph::new();
        let two = g.constant(2.0);
        let three = g.constant(3.0);
        let six = g.mul(two, three);
        assert_eq!(g.as_constant(six), Some(6.0));
        let x = g.sin(0);
        let zero = g.zero();
        let one = g.one();
        assert_eq!(g.add(x, zero), x);
        assert_eq!(g.mul(x, one), x);
        assert_eq!(g.mul(zero, x), zero);
        let minus_one = g.constant(-1.0);
        let minus_x = g.mul(minus_one, x);
        assert_eq!(g.node(minus_x), Node::Neg(x));
        assert_eq!(g.add(x, minus_x), zero);
        assert_eq!(g.neg(minus_x), x);
    }

    #[test]
    fn equal_subexpressions_are_one_node() {
        let mut g = Graph::new();
        let (s, c) = (g.sin(1), g.cos(2));
        let a = g.mul(s, c);
        let b = g.mul(c, s);
        assert_eq!(a, b);
        let minus_s = g.neg(s);
        let d = g.mul(minus_s, c);
        assert_eq!(g.node(d), Node::Neg(a));
        let minus_two = g.constant(-2.0);
        let e = g.mul(minus_two, s);
        let two = g.constant(2.0);
        let f = g.mul(two, s);
        assert_eq!(g.node(e), Node::Neg(f));
    }

    #[test]
    fn a_difference_and_its_negation_are_one_node() {
        let mut g = Graph::new();
        let (a, b) = (g.sin(0), g.cos(1));
        let a_minus_b = g.sub(a, b);
        let b_minus_a = g.sub(b, a);
        assert_eq!(g.neg(a_minus_b), b_minus_a);
        assert_eq!(g.node(b_minus_a), Node::Neg(a_minus_b));
        let values = g.evaluate_all(&[], &[0.3, 0.4]);
        assert_eq!(values[b_minus_a.index()], 0.4f64.cos() - 0.3f64.sin());
    }

    #[test]
    fn folds_sin_squared_plus_cos_squared_when_asked() {
        let mut g = Graph::new();
        let (s, c) = (g.sin(2), g.cos(2));
        let (ss, cc) = (g.mul(s, s), g.mul(c, c));
        let mut plain = g.clone();
        let sum = plain.add(ss, cc);
        assert!(plain.as_constant(sum).is_none());
        g.fold_pythagorean();
        assert_eq!(g.add(cc, ss), g.one());
        let other = g.cos(1);
        let mixed = g.mul(other, other);
        let sum = g.add(ss, mixed);
        assert!(g.as_constant(sum).is_none());
    }

    #[test]
    fn evaluates_numerically() {
        let mut g = Graph::new();
        let (s, c, l) = (g.sin(0), g.cos(0), g.parameter(0));
        let ls = g.mul(l, s);
        let lc = g.mul(l, c);
        let difference = g.sub(ls, lc);
        let half = g.constant(2.0);
        let out = g.div(difference, half);
        let values = g.evaluate_all(&[0.7], &[0.3]);
        let expected = (0.7 * 0.3f64.sin() - 0.7 * 0.3f64.cos()) / 2.0;
        assert!((values[out.index()] - expected).abs() < 1e-15);
    }

    #[test]
    fn counts_only_live_operations() {
        let mut g = Graph::new();
        let (s, c) = (g.sin(0), g.cos(1));
        let used = g.mul(s, c);
        let _unused = g.add(s, c);
        let live = g.live([used]);
        let cost = g.cost(&live);
        assert_eq!(cost.multiplications, 1);
        assert_eq!(cost.additions, 0);
        assert_eq!(cost.sin_cos, 2);
        assert_eq!(cost.to_string(), "2 sin_cos, 1 multiplication, 0 additions");
    }
}
