//! Stage 4: the live part of the graph as straight-line Rust.
//!
//! Each function gets its own live set: only the nodes its outputs depend on
//! are emitted. A node used more than once becomes a `let` binding; a node
//! used once is written inline where it is used, with the parentheses that keep
//! the evaluation order of the graph (floating-point addition is not
//! associative). There is one `sin_cos` per joint whose angle is used, and no
//! loop, branch, allocation or panicking path.

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

use crate::model::{Chain, Parameter, ScalarType, Tree};
use crate::symbolic::{input_slot, Graph, InputSlot, MimicAngle, Node, NodeId, OpCount};

/// Operator precedence of a rendered expression.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Precedence {
    Sum,
    Product,
    Unary,
    Atom,
}

/// What the generated code computes in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Numbers {
    /// The chain's scalar: constants are literals, fields are read directly.
    Scalar,
    /// A generic lane type `T: SimdReal`: constants and fields are converted
    /// to `T` once, at the top of the function.
    Lanes,
}

/// The body of one generated function: statements and rendered outputs.
pub struct FunctionBody {
    /// `let` statements, in dependency order.
    pub statements: TokenStream,
    /// Each output node rendered as an expression.
    pub outputs: Vec<TokenStream>,
    /// What the function costs.
    pub cost: OpCount,
    /// Whether it reads a joint rate θ̇_j.
    pub reads_rates: bool,
}

/// What the rendered code knows of the model: the scalar type, the length
/// of θ, the struct's fields and the angle slots beyond θ (mimic joints).
#[derive(Clone, Copy)]
pub struct Signature<'a> {
    /// The scalar type.
    pub scalar: ScalarType,
    /// N, the length of θ.
    pub dof: usize,
    /// The struct fields, by parameter index.
    pub parameters: &'a [Parameter],
    /// Angle slot N + k holds `mimic_angles[k]`.
    pub mimic_angles: &'a [MimicAngle],
}

impl<'a> Signature<'a> {
    /// Of a serial chain.
    pub fn of_chain(chain: &'a Chain) -> Self {
        Signature {
            scalar: chain.scalar,
            dof: chain.dof(),
            parameters: &chain.parameters,
            mimic_angles: &[],
        }
    }

    /// Of a tree whose mimic joints need the angle slots `mimic_angles`.
    pub fn of_tree(tree: &'a Tree, mimic_angles: &'a [MimicAngle]) -> Self {
        Signature {
            scalar: tree.scalar,
            dof: tree.dof(),
            parameters: &tree.parameters,
            mimic_angles,
        }
    }
}

/// Renders the nodes `outputs` need into one function body.
pub fn function_body(
    graph: &Graph,
    chain: &Chain,
    outputs: &[NodeId],
    numbers: Numbers,
) -> FunctionBody {
    render_body(graph, Signature::of_chain(chain), outputs, numbers)
}

/// Renders nodes that read no joint variable (the chain's constants and
/// fields) into the body of a function without `theta`.
pub fn constant_body(graph: &Graph, chain: &Chain, outputs: &[NodeId]) -> FunctionBody {
    let style = Style {
        reads_theta: false,
        ..Style::returning(Numbers::Scalar)
    };
    render(graph, Signature::of_chain(chain), outputs, style)
}

/// Where a storing body writes its outputs: in groups (a matrix column,
/// say), group g's outputs by one statement, `store(g, values)`, as soon as
/// the last of them is computed. Output k is in group `group(k)` and its
/// place holds `initial(k)` before the body runs: a group whose outputs
/// are all those constants is not stored.
#[derive(Clone, Copy)]
pub struct Places<'a> {
    /// The group of output k.
    pub group: &'a dyn Fn(usize) -> usize,
    /// The statement that stores group g, given its outputs' values in
    /// the order of the outputs.
    pub store: &'a dyn Fn(usize, &[TokenStream]) -> TokenStream,
    /// The value the place of output k starts with.
    pub initial: &'a dyn Fn(usize) -> f64,
}

impl Places<'_> {
    /// The groups of `outputs` in order, each with its outputs and whether
    /// the body leaves it (every output the constant its place starts
    /// with): the one rule by which a storing body skips a group, and by
    /// which a tree's `*_start` writes exactly the groups skipped.
    pub fn groups(&self, graph: &Graph, outputs: &[NodeId]) -> Vec<(usize, Vec<usize>, bool)> {
        let mut members = std::collections::BTreeMap::<usize, Vec<usize>>::new();
        for k in 0..outputs.len() {
            members.entry((self.group)(k)).or_default().push(k);
        }
        (members.into_iter())
            .map(|(group, members)| {
                let starts = |&k: &usize| graph.as_constant(outputs[k]) == Some((self.initial)(k));
                let left = members.iter().all(starts);
                (group, members, left)
            })
            .collect()
    }
}

/// Renders the nodes `outputs` need into one function body that writes
/// output k to the place `place(k)` (`y[3][1]`) as soon as its value is
/// computed, in the graph's order, instead of returning expressions: a
/// large output built in pieces (the regressor's blocks) then keeps only
/// the piece being built live, not every operand until the end. Outputs
/// that are the constant 0 are not written: the place starts zeroed. The
/// body's `outputs` are empty.
pub fn storing_body(
    graph: &Graph,
    chain: &Chain,
    outputs: &[NodeId],
    place: &dyn Fn(usize) -> TokenStream,
) -> FunctionBody {
    let places = Places {
        group: &|k| k,
        store: &|k, values| {
            let (place, value) = (place(k), &values[0]);
            quote!(#place = #value;)
        },
        initial: &|_| 0.0,
    };
    let style = Style {
        places: Some(places),
        ..Style::returning(Numbers::Scalar)
    };
    render(graph, Signature::of_chain(chain), outputs, style)
}

/// Renders the nodes `outputs` need into one function body, for the model
/// described by `signature`.
pub fn render_body(
    graph: &Graph,
    signature: Signature,
    outputs: &[NodeId],
    numbers: Numbers,
) -> FunctionBody {
    render(graph, signature, outputs, Style::returning(numbers))
}

/// [`storing_body`] for the scalar body of an `f64` tree, its outputs
/// stored in groups ([`Places`]), and generic over its sines and cosines:
/// every angle's at once, by `Trig::sin_cos_many(&[th1, ..])` (`Trig:
/// sg::SinCosMany`, the body's type parameter), instead of one `sin_cos`
/// per joint.
pub fn storing_body_sin_cos_many(
    graph: &Graph,
    signature: Signature,
    outputs: &[NodeId],
    places: Places,
) -> FunctionBody {
    let style = Style {
        places: Some(places),
        many: true,
        ..Style::returning(Numbers::Scalar)
    };
    render(graph, signature, outputs, style)
}

/// [`storing_body`] in lanes (`Numbers::Lanes`) for the model described by
/// `signature`, its outputs stored in groups ([`Places`]): the batch
/// writers of a tree's lanes get each pose or column as soon as it is
/// computed.
pub fn storing_lane_body(
    graph: &Graph,
    signature: Signature,
    outputs: &[NodeId],
    places: Places,
) -> FunctionBody {
    let style = Style {
        places: Some(places),
        ..Style::returning(Numbers::Lanes)
    };
    render(graph, signature, outputs, style)
}

/// How [`render`] writes a body.
#[derive(Clone, Copy)]
struct Style<'a> {
    numbers: Numbers,
    /// Whether the body binds `theta` (a constant body ignores it).
    reads_theta: bool,
    /// Where the outputs are stored as soon as they are computed, if they
    /// are not returned as expressions.
    places: Option<Places<'a>>,
    /// Whether the sines and cosines come from one `Trig::sin_cos_many`.
    many: bool,
}

impl Style<'_> {
    /// A body of `numbers` that binds `theta`, returns its outputs as
    /// expressions and calls `sin_cos` per joint.
    fn returning(numbers: Numbers) -> Self {
        Style {
            numbers,
            reads_theta: true,
            places: None,
            many: false,
        }
    }
}

/// The body of `outputs` as `style` asks.
fn render(graph: &Graph, signature: Signature, outputs: &[NodeId], style: Style) -> FunctionBody {
    let live = graph.live(outputs.iter().copied());
    let uses = count_uses(graph, &live, outputs);
    let names = number_names(graph, &live, &uses, style.numbers);
    let mut renderer = Renderer {
        graph,
        signature,
        uses: &uses,
        names: &names,
        flipped: vec![false; graph.len()],
        numbers: style.numbers,
        many: style.many,
    };
    renderer.flip_differences(&live, outputs);
    // Every name is declared by one `let` and assigned after it: a `let`
    // per name nests a scope per name, and LLVM's debug-info writer recurses
    // once per nested scope (a 200-joint chain overflowed rustc's stack in
    // the dev profile).
    let mut declared = Vec::new();
    let mut assignments = TokenStream::new();
    if style.numbers == Numbers::Lanes {
        assignments.extend(renderer.lane_constants(&live, &mut declared));
    }
    let (mut statements, angles) = renderer.angles(&live, &mut declared);
    if !style.reads_theta {
        assert!(angles.is_empty(), "a constant body reads no angle");
        statements = TokenStream::new();
    }
    assignments.extend(angles);
    assignments.extend(renderer.computations(&live, outputs, style.places, &mut declared));
    if !declared.is_empty() {
        statements.extend(quote!(let (#(#declared,)*);));
    }
    statements.extend(assignments);
    FunctionBody {
        statements,
        outputs: match style.places {
            Some(_) => Vec::new(),
            None => outputs.iter().map(|&id| renderer.operand(id).0).collect(),
        },
        cost: graph.cost(&live),
        reads_rates: graph.reads_rates(outputs),
    }
}

/// The live nodes, in creation (so dependency) order.
fn live_ids<'a>(graph: &'a Graph, live: &'a [bool]) -> impl Iterator<Item = NodeId> + 'a {
    (0..graph.len())
        .filter(|&index| live[index])
        .map(|index| graph.id_at(index))
}

/// How often each live node is read. A negation is free and written inline, so
/// its operand is read as often as the negation is.
fn count_uses(graph: &Graph, live: &[bool], outputs: &[NodeId]) -> Vec<usize> {
    let mut uses = vec![0; graph.len()];
    for id in outputs {
        uses[id.index()] += 1;
    }
    for index in (0..graph.len()).rev() {
        if !live[index] {
            continue;
        }
        match graph.node(graph.id_at(index)) {
            Node::Neg(a) => uses[a.index()] += uses[index],
            Node::Add(a, b) | Node::Mul(a, b) | Node::Div(a, b) => {
                uses[a.index()] += 1;
                uses[b.index()] += 1;
            }
            _ => {}
        }
    }
    uses
}

/// An arithmetic node read more than once gets a name.
fn is_bound(graph: &Graph, uses: &[usize], id: NodeId) -> bool {
    matches!(
        graph.node(id),
        Node::Add(..) | Node::Mul(..) | Node::Div(..)
    ) && uses[id.index()] > 1
}

/// The number in the name of each named node, in the order the names are
/// bound: temporaries `t0, t1, ..` and, in lane code, the constants other
/// than 0 and ±1 (which are named) `k0, k1, ..`.
fn number_names(graph: &Graph, live: &[bool], uses: &[usize], numbers: Numbers) -> Vec<u32> {
    let (mut temporaries, mut constants) = (0, 0);
    let mut names = vec![u32::MAX; graph.len()];
    for id in live_ids(graph, live) {
        let counter = match graph.node(id) {
            Node::Const(_) if special_constant(graph, id).is_some() => continue,
            Node::Const(_) if numbers == Numbers::Lanes => &mut constants,
            _ if is_bound(graph, uses, id) => &mut temporaries,
            _ => continue,
        };
        names[id.index()] = *counter;
        *counter += 1;
    }
    names
}

/// The name of the constant `id` in lane code if it is 0, 1 or −1 (one
/// node each: the graph interns its constants, −0 as 0).
fn special_constant(graph: &Graph, id: NodeId) -> Option<&'static str> {
    match graph.as_constant(id)? {
        0.0 => Some("zero"),
        1.0 => Some("one"),
        -1.0 => Some("minus_one"),
        _ => None,
    }
}

struct Renderer<'a> {
    graph: &'a Graph,
    signature: Signature<'a>,
    uses: &'a [usize],
    names: &'a [u32],
    /// The bound differences x − y whose name holds y − x instead: every
    /// read of them is a negation, which then costs nothing.
    flipped: Vec<bool>,
    numbers: Numbers,
    /// Whether the sines and cosines come from one `Trig::sin_cos_many`.
    many: bool,
}

impl Renderer<'_> {
    fn is_bound(&self, id: NodeId) -> bool {
        is_bound(self.graph, self.uses, id)
    }

    /// The assignment of every bound node (its name to `declared`), in
    /// creation order, and with `places` each group's store right after
    /// the computation of the last node it reads.
    fn computations(
        &self,
        live: &[bool],
        outputs: &[NodeId],
        places: Option<Places>,
        declared: &mut Vec<Ident>,
    ) -> TokenStream {
        // Each group's outputs, stored after the newest of their nodes.
        let mut groups: Vec<(usize, Vec<usize>)> = Vec::new();
        let mut stored_at: Vec<Vec<usize>> = vec![Vec::new(); self.graph.len()];
        if let Some(places) = places {
            for (group, members, left) in places.groups(self.graph, outputs) {
                if left {
                    continue;
                }
                let last = members.iter().map(|&k| outputs[k].index()).max();
                stored_at[last.expect("a group has outputs")].push(groups.len());
                groups.push((group, members));
            }
        }
        let mut assignments = TokenStream::new();
        for id in live_ids(self.graph, live) {
            if self.is_bound(id) {
                let name = self.temporary_name(id);
                let (value, _) = match self.flipped[id.index()] {
                    true => self.reversed_difference(id).expect("only differences flip"),
                    false => self.expression(id),
                };
                assignments.extend(quote!(#name = #value;));
                declared.push(name);
            }
            for &stored in &stored_at[id.index()] {
                let (group, members) = &groups[stored];
                let values: Vec<TokenStream> = members
                    .iter()
                    .map(|&k| self.operand(outputs[k]).0)
                    .collect();
                let places = places.expect("only places store");
                assignments.extend((places.store)(*group, &values));
            }
        }
        assignments
    }

    /// A bound difference t = x − y is flipped (its name holds y − x) when it
    /// is read only negated and that saves run-time negations: an output −t
    /// then costs none, while an output −(z − t), written t − z before, would
    /// cost one (in every other place both forms are free).
    fn flip_differences(&mut self, live: &[bool], outputs: &[NodeId]) {
        let mut read_directly = vec![false; self.graph.len()];
        for id in outputs {
            read_directly[id.index()] = true;
        }
        for id in live_ids(self.graph, live) {
            if let Node::Add(a, b) | Node::Mul(a, b) | Node::Div(a, b) = self.graph.node(id) {
                read_directly[a.index()] = true;
                read_directly[b.index()] = true;
            }
        }
        // Per node: outputs that would lose a negation or gain one if it flipped.
        let (mut saved, mut added) = (vec![0; self.graph.len()], vec![0; self.graph.len()]);
        for &output in outputs {
            let Node::Neg(inner) = self.graph.node(output) else {
                continue;
            };
            saved[inner.index()] += 1;
            if let (Node::Add(a, b), false) = (self.graph.node(inner), self.is_bound(inner)) {
                for operand in [a, b] {
                    if let Node::Neg(negated) = self.graph.node(operand) {
                        added[negated.index()] += 1;
                    }
                }
            }
        }
        // In creation order: whether x − y is a difference depends on
        // whether y, a negation, reads a flipped name.
        for id in live_ids(self.graph, live) {
            let index = id.index();
            self.flipped[index] = !read_directly[index]
                && saved[index] > added[index]
                && self.is_bound(id)
                && self.reversed_difference(id).is_some();
        }
    }

    /// y − x for the difference `id` = x − y (`None` if it is no difference).
    fn reversed_difference(&self, id: NodeId) -> Option<(TokenStream, Precedence)> {
        let Node::Add(a, b) = self.graph.node(id) else {
            return None;
        };
        [(a, b), (b, a)]
            .into_iter()
            .find_map(|(minuend, subtrahend)| {
                let y = parenthesize(self.negated(subtrahend)?, Precedence::Sum);
                let x = self.wrapped(minuend, Precedence::Product);
                Some((quote!(#y - #x), Precedence::Sum))
            })
    }

    fn temporary_name(&self, id: NodeId) -> Ident {
        format_ident!("t{}", self.names[id.index()])
    }

    /// `zero`, `one` and `minus_one` for those values, `k0, k1, ..` for the
    /// other constants of lane code.
    fn constant_name(&self, id: NodeId) -> Ident {
        match special_constant(self.graph, id) {
            Some(name) => Ident::new(name, Span::call_site()),
            None => format_ident!("k{}", self.names[id.index()]),
        }
    }

    /// `let [th1, _, ..] = *theta;` and one `sin_cos` per joint whose sine
    /// or cosine is used.
    /// The `let` that reads θ, and the assignments of the sines and cosines
    /// (and mimic angles), whose names go to `declared`.
    fn angles(&self, live: &[bool], declared: &mut Vec<Ident>) -> (TokenStream, TokenStream) {
        let dof = self.signature.dof;
        let slots = dof + self.signature.mimic_angles.len();
        let mut angle_used = vec![false; dof];
        let mut trig_used = vec![false; slots];
        for id in live_ids(self.graph, live) {
            match self.graph.node(id) {
                Node::Angle(j) => angle_used[j] = true,
                Node::Sin(j) | Node::Cos(j) => trig_used[j] = true,
                _ => {}
            }
        }
        // A mimic angle a θ_m + b reads θ_m.
        for (k, mimic) in self.signature.mimic_angles.iter().enumerate() {
            if trig_used[dof + k] {
                angle_used[mimic.master] = true;
            }
        }
        let used: Vec<bool> = (0..dof).map(|j| angle_used[j] || trig_used[j]).collect();
        let theta = if used.contains(&true) {
            let bindings = used.iter().enumerate().map(|(j, &used)| {
                let name = angle_name(j);
                if used {
                    quote!(#name)
                } else {
                    quote!(_)
                }
            });
            quote!(let [#(#bindings),*] = *theta;)
        } else {
            quote!(let _ = theta;)
        };
        let mut statements = TokenStream::new();
        let (mut angles, mut sines, mut cosines) = (Vec::new(), Vec::new(), Vec::new());
        for j in (0..slots).filter(|&j| trig_used[j]) {
            let (angle, sin, cos) = (self.angle_name(j), self.sin_name(j), self.cos_name(j));
            if let Some(mimic) = j.checked_sub(dof).map(|k| self.signature.mimic_angles[k]) {
                let master = angle_name(mimic.master);
                let number = |value: f64| match self.numbers {
                    Numbers::Scalar => self.literal(value),
                    Numbers::Lanes => {
                        let literal = f64_literal(value);
                        quote!(sg::convert::<f64, T>(#literal))
                    }
                };
                let factor = number(mimic.multiplier.abs());
                let mut value = match mimic.multiplier < 0.0 {
                    true => quote!(-(#factor * #master)),
                    false => quote!(#factor * #master),
                };
                if mimic.offset != 0.0 {
                    let offset = number(mimic.offset.abs());
                    value = match mimic.offset < 0.0 {
                        true => quote!(#value - #offset),
                        false => quote!(#value + #offset),
                    };
                }
                statements.extend(quote!(#angle = #value;));
                declared.push(angle.clone());
            }
            if self.many {
                angles.push(angle);
                sines.push(sin.clone());
                cosines.push(cos.clone());
                declared.extend([sin, cos]);
                continue;
            }
            statements.extend(match self.numbers {
                Numbers::Scalar => quote!((#sin, #cos) = sg::Real::sin_cos_of(#angle);),
                Numbers::Lanes => quote!((#sin, #cos) = #angle.simd_sin_cos_of();),
            });
            declared.extend([sin, cos]);
        }
        if !angles.is_empty() {
            statements.extend(quote! {
                ([#(#sines),*], [#(#cosines),*]) = Trig::sin_cos_many(&[#(#angles),*]);
            });
        }
        (theta, statements)
    }

    /// `k… = …;` for every live constant and `p_… = …;` for every live
    /// field (their names to `declared`), so that the lane code converts
    /// each number once.
    fn lane_constants(&self, live: &[bool], declared: &mut Vec<Ident>) -> TokenStream {
        let mut statements = TokenStream::new();
        for id in live_ids(self.graph, live) {
            match self.graph.node(id) {
                Node::Const(_) => {
                    let name = self.constant_name(id);
                    let value = self.graph.as_constant(id).unwrap_or_default();
                    let value = match value {
                        0.0 => quote!(T::zero()),
                        1.0 => quote!(T::one()),
                        -1.0 => quote!(-T::one()),
                        _ => {
                            let literal = f64_literal(value);
                            quote!(sg::convert::<f64, T>(#literal))
                        }
                    };
                    statements.extend(quote!(#name = #value;));
                    declared.push(name);
                }
                Node::Parameter(p) => {
                    let name = parameter_name(self.signature.parameters, p);
                    let field = Ident::new(&self.signature.parameters[p].name, Span::call_site());
                    let value = match self.signature.scalar {
                        ScalarType::F64 => quote!(self.#field),
                        ScalarType::F32 => quote!(f64::from(self.#field)),
                    };
                    statements.extend(quote!(#name = sg::convert::<f64, T>(#value);));
                    declared.push(name);
                }
                _ => {}
            }
        }
        statements
    }

    /// `id` as an operand: its name if bound, else its expression.
    fn operand(&self, id: NodeId) -> (TokenStream, Precedence) {
        if self.is_bound(id) {
            let name = self.temporary_name(id);
            return (quote!(#name), Precedence::Atom);
        }
        self.expression(id)
    }

    /// `−x` for a negation or a negative constant, as its magnitude `x`.
    fn negated(&self, id: NodeId) -> Option<(TokenStream, Precedence)> {
        match self.graph.node(id) {
            // A flipped name holds −inner itself.
            Node::Neg(inner) if self.flipped[inner.index()] => None,
            Node::Neg(inner) => Some(self.operand(inner)),
            Node::Const(_) if self.numbers == Numbers::Scalar => {
                let value = self.graph.as_constant(id)?;
                (value < 0.0).then(|| (self.literal(-value), Precedence::Atom))
            }
            _ => None,
        }
    }

    fn expression(&self, id: NodeId) -> (TokenStream, Precedence) {
        match self.graph.node(id) {
            Node::Const(_) if self.numbers == Numbers::Lanes => {
                let name = self.constant_name(id);
                (quote!(#name), Precedence::Atom)
            }
            Node::Parameter(index) if self.numbers == Numbers::Lanes => {
                let name = parameter_name(self.signature.parameters, index);
                (quote!(#name), Precedence::Atom)
            }
            Node::Const(_) => {
                let value = self.graph.as_constant(id).unwrap_or_default();
                if value < 0.0 {
                    let magnitude = self.literal(-value);
                    (quote!(-#magnitude), Precedence::Unary)
                } else {
                    (self.literal(value), Precedence::Atom)
                }
            }
            Node::Parameter(index) => {
                let field = Ident::new(&self.signature.parameters[index].name, Span::call_site());
                (quote!(self.#field), Precedence::Atom)
            }
            Node::Angle(j) => {
                let name = self.angle_name(j);
                (quote!(#name), Precedence::Atom)
            }
            Node::Input(i) => (input_tokens(i, self.signature.dof), Precedence::Atom),
            Node::Sin(j) => {
                let name = self.sin_name(j);
                (quote!(#name), Precedence::Atom)
            }
            Node::Cos(j) => {
                let name = self.cos_name(j);
                (quote!(#name), Precedence::Atom)
            }
            Node::Neg(inner) if self.flipped[inner.index()] => {
                let name = self.temporary_name(inner);
                (quote!(#name), Precedence::Atom)
            }
            Node::Neg(inner) => {
                // −(x − y) is written y − x (the same value, exactly).
                if !self.is_bound(inner) {
                    if let Some(reversed) = self.reversed_difference(inner) {
                        return reversed;
                    }
                }
                let x = self.wrapped(inner, Precedence::Unary);
                (quote!(-#x), Precedence::Unary)
            }
            Node::Add(a, b) => {
                if let Some(fused) = self.fused(a, b) {
                    return fused;
                }
                if let Some(y) = self.negated(b) {
                    let x = self.wrapped(a, Precedence::Sum);
                    let y = parenthesize(y, Precedence::Product);
                    (quote!(#x - #y), Precedence::Sum)
                } else if let Some(x) = self.negated(a) {
                    let y = self.wrapped(b, Precedence::Sum);
                    let x = parenthesize(x, Precedence::Product);
                    (quote!(#y - #x), Precedence::Sum)
                } else {
                    let x = self.wrapped(a, Precedence::Sum);
                    let y = self.wrapped(b, Precedence::Product);
                    (quote!(#x + #y), Precedence::Sum)
                }
            }
            Node::Mul(a, b) => {
                let x = self.wrapped(a, Precedence::Product);
                let y = self.wrapped(b, Precedence::Unary);
                (quote!(#x * #y), Precedence::Product)
            }
            Node::Div(a, b) => {
                let x = self.wrapped(a, Precedence::Product);
                let y = self.wrapped(b, Precedence::Unary);
                (quote!(#x / #y), Precedence::Product)
            }
        }
    }

    /// In lane code, a sum with a product read once as one of its terms:
    /// x · y + c as `x.lane_mul_add(y, c)` and c − x · y as
    /// `x.lane_neg_mul_add(y, c)`, one FMA instruction in the batch API's
    /// AVX2 and AVX-512 kernels (a rounding fewer than the scalar code's
    /// product and sum, well within 1e-12 of it).
    fn fused(&self, a: NodeId, b: NodeId) -> Option<(TokenStream, Precedence)> {
        if self.numbers != Numbers::Lanes {
            return None;
        }
        // The product x · y of `id` if it is one written in place, and
        // whether it is negated (−(x · y)).
        let product = |id: NodeId| -> Option<(NodeId, NodeId, bool)> {
            let (inner, negated) = match self.graph.node(id) {
                Node::Neg(inner) if !self.flipped[inner.index()] => (inner, true),
                _ => (id, false),
            };
            if self.is_bound(inner) {
                return None;
            }
            match self.graph.node(inner) {
                Node::Mul(x, y) => Some((x, y, negated)),
                _ => None,
            }
        };
        let ((x, y, negated), addend) = match (product(b), product(a)) {
            (Some(product), _) => (product, a),
            (None, Some(product)) => (product, b),
            (None, None) => return None,
        };
        let x = self.wrapped(x, Precedence::Atom);
        let (y, c) = (self.operand(y).0, self.operand(addend).0);
        let method = match negated {
            false => quote!(lane_mul_add),
            true => quote!(lane_neg_mul_add),
        };
        Some((quote!(#x.#method(#y, #c)), Precedence::Atom))
    }

    /// `id` as an operand, parenthesized unless it binds at least as tightly as `at_least`.
    fn wrapped(&self, id: NodeId, at_least: Precedence) -> TokenStream {
        parenthesize(self.operand(id), at_least)
    }

    fn literal(&self, value: f64) -> TokenStream {
        unsigned_literal(self.signature.scalar, value)
    }

    /// `th3` for θ_3, `thm1` for the first mimic angle slot.
    fn angle_name(&self, slot: usize) -> Ident {
        match slot.checked_sub(self.signature.dof) {
            Some(k) => format_ident!("thm{}", k + 1),
            None => angle_name(slot),
        }
    }

    /// `s3`, or `sm1` for a mimic angle slot.
    fn sin_name(&self, slot: usize) -> Ident {
        match slot.checked_sub(self.signature.dof) {
            Some(k) => format_ident!("sm{}", k + 1),
            None => sin_name(slot),
        }
    }

    /// `c3`, or `cm1` for a mimic angle slot.
    fn cos_name(&self, slot: usize) -> Ident {
        match slot.checked_sub(self.signature.dof) {
            Some(k) => format_ident!("cm{}", k + 1),
            None => cos_name(slot),
        }
    }
}

/// Input `index` as the generated functions name it: the tool point, then
/// (after `FIRST_RATE`) θ̇, θ̈, gravity and τ.
fn input_tokens(index: usize, dof: usize) -> TokenStream {
    let component = |k: usize| match k {
        0 => quote!(x),
        1 => quote!(y),
        _ => quote!(z),
    };
    let at = Literal::usize_unsuffixed;
    match input_slot(index, dof) {
        InputSlot::Point(k) => {
            let k = component(k);
            quote!(point.#k)
        }
        InputSlot::Rate(j) => {
            let j = at(j);
            quote!(theta_dot[#j])
        }
        InputSlot::Acceleration(j) => {
            let j = at(j);
            quote!(theta_ddot[#j])
        }
        InputSlot::Gravity(k) => {
            let k = component(k);
            quote!(gravity.#k)
        }
        InputSlot::Torque(j) => {
            let j = at(j);
            quote!(tau[#j])
        }
    }
}

/// The non-negative `magnitude` as an unsuffixed literal of `scalar`, in its
/// shortest round-trip form (`0.425`; the type is known where it is used).
pub(crate) fn unsigned_literal(scalar: ScalarType, magnitude: f64) -> TokenStream {
    let literal = match scalar {
        ScalarType::F64 => f64_literal(magnitude),
        ScalarType::F32 => float_literal(format!("{:?}", magnitude as f32)),
    };
    quote!(#literal)
}

/// `value` as an unsuffixed float literal: the shortest digits that read
/// back as the same `f64` (std's `{:?}`), in exponent form below 1e-4 and
/// from 1e16 up (`1.3999912340523224e-11`, not `0.0000000000139…`). A
/// constant folded at compile time shows what the `f64` is
/// (`-0.10915000000000001` is the nearest `f64` to the sum it came from).
pub(crate) fn f64_literal(value: f64) -> Literal {
    float_literal(format!("{value:?}"))
}

/// The finite `{:?}` text of a float as a literal token.
fn float_literal(text: String) -> Literal {
    assert!(
        !text.contains(['N', 'i']),
        "a generated constant is finite, not {text}"
    );
    text.parse()
        .expect("a finite float's `{:?}` is a float literal")
}

fn parenthesize(
    (tokens, precedence): (TokenStream, Precedence),
    at_least: Precedence,
) -> TokenStream {
    if precedence >= at_least {
        tokens
    } else {
        quote!((#tokens))
    }
}

fn parameter_name(parameters: &[Parameter], index: usize) -> Ident {
    format_ident!("p_{}", parameters[index].name)
}

fn angle_name(joint: usize) -> Ident {
    format_ident!("th{}", joint + 1)
}

fn sin_name(joint: usize) -> Ident {
    format_ident!("s{}", joint + 1)
}

fn cos_name(joint: usize) -> Ident {
    format_ident!("c{}", joint + 1)
}
