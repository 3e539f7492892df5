//! `impl Dynamics<N>` of a chain with `dynamics`: the five functions of
//! [`crate::symbolic::Dynamics`] as straight-line code.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use super::{dof_literal, scalar_type, Target};
use crate::emit::{function_body, FunctionBody, Numbers};
use crate::model::Chain;
use crate::symbolic::{input_slot, Dynamics, Graph, InputSlot, Kinematics, Node, NodeId};

/// The generated dynamics bodies.
pub struct DynamicsFunctions {
    /// `inverse_dynamics`: τ.
    pub inverse: FunctionBody,
    /// `mass_matrix`: M by columns (symmetric).
    pub mass_matrix: FunctionBody,
    /// `gravity_torques`.
    pub gravity: FunctionBody,
    /// `bias_torques`.
    pub bias: FunctionBody,
    /// `forward_dynamics`: M's diagonal, the N pivots, then θ̈.
    pub forward: FunctionBody,
    /// 4 N ε: the pivot tolerance over the largest diagonal entry.
    tolerance_factor: f64,
    /// The inputs each function does not read, by parameter name.
    unused: [Vec<&'static str>; 5],
}

impl DynamicsFunctions {
    /// Works out the dynamics of `chain` and renders each function (each on
    /// its cheaper route).
    pub fn of(chain: &Chain) -> Self {
        let mut graph = Graph::new();
        let dynamics = Dynamics::build(&mut graph, chain);
        let (inverse, _) = Kinematics::cheapest(
            &graph,
            vec![dynamics.inverse.clone(), dynamics.inverse_split.clone()],
        );
        let (bias, _) = Kinematics::cheapest(
            &graph,
            vec![dynamics.bias.clone(), dynamics.bias_split.clone()],
        );
        let mut forward = dynamics.forward.diagonal.clone();
        forward.extend(&dynamics.forward.pivots);
        forward.extend(&dynamics.forward.acceleration);
        let dof = chain.dof();
        let render = |outputs: &[NodeId]| function_body(&graph, chain, outputs, Numbers::Scalar);
        let unused = |outputs: &[NodeId], inputs: &[&'static str]| {
            unused_inputs(&graph, dof, outputs, inputs)
        };
        Self {
            unused: [
                unused(&inverse, &["theta_dot", "theta_ddot", "gravity"]),
                Vec::new(),
                unused(&dynamics.gravity, &["gravity"]),
                unused(&bias, &["theta_dot", "gravity"]),
                unused(&forward, &["theta_dot", "tau", "gravity"]),
            ],
            inverse: render(&inverse),
            mass_matrix: render(&dynamics.mass_matrix),
            gravity: render(&dynamics.gravity),
            bias: render(&bias),
            forward: render(&forward),
            tolerance_factor: dynamics.forward.tolerance_factor,
        }
    }
}

/// Of the named run-time inputs, those no live node of `outputs` reads.
pub(super) fn unused_inputs(
    graph: &Graph,
    dof: usize,
    outputs: &[NodeId],
    inputs: &[&'static str],
) -> Vec<&'static str> {
    let live = graph.live(outputs.iter().copied());
    let mut read = Vec::new();
    for index in (0..graph.len()).filter(|&index| live[index]) {
        if let Node::Input(i) = graph.node(graph.id_at(index)) {
            read.push(match input_slot(i, dof) {
                InputSlot::Point(_) => "point",
                InputSlot::Rate(_) => "theta_dot",
                InputSlot::Acceleration(_) => "theta_ddot",
                InputSlot::Gravity(_) => "gravity",
                InputSlot::Torque(_) => "tau",
            });
        }
    }
    inputs
        .iter()
        .copied()
        .filter(|name| !read.contains(name))
        .collect()
}

/// `let _ = name;` for each input a body does not read (a chain without
/// mass in some direction, or with no velocity-dependent terms).
pub(super) fn ignore(names: &[&'static str]) -> TokenStream {
    let names = names
        .iter()
        .map(|name| proc_macro2::Ident::new(name, proc_macro2::Span::call_site()));
    quote!(#(let _ = #names;)*)
}

/// The `impl Dynamics<N>` for `target`, inside the block that defines `sg`.
pub fn dynamics_impl(target: &Target, chain: &Chain) -> TokenStream {
    let functions = DynamicsFunctions::of(chain);
    let ident = target.ident;
    let (impl_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let dof = dof_literal(chain);
    let n = chain.dof();
    let scalar = scalar_type(chain.scalar);
    let vector = |outputs: &[TokenStream]| super::matrix_tokens(n, outputs);
    let [unused_inverse, _, unused_gravity, unused_bias, unused_forward] =
        functions.unused.each_ref().map(|names| ignore(names));

    let inverse_body = &functions.inverse.statements;
    let inverse_value = vector(&functions.inverse.outputs);
    let inverse_doc = format!(
        " τ = M(θ) θ̈ + C(θ, θ̇) θ̇ + g(θ) by Newton–Euler in the bodies' own frames, \
         generated: {}.",
        functions.inverse.cost
    );
    let mass_body = &functions.mass_matrix.statements;
    let mass_value = super::matrix_tokens(n, &functions.mass_matrix.outputs);
    let mass_doc = format!(
        " M(θ) by composite rigid bodies (symmetric, armature on the diagonal), generated: {}.",
        functions.mass_matrix.cost
    );
    let gravity_body = &functions.gravity.statements;
    let gravity_value = vector(&functions.gravity.outputs);
    let gravity_doc = format!(
        " g(θ) from the composite masses and first moments, generated: {}.",
        functions.gravity.cost
    );
    let bias_body = &functions.bias.statements;
    let bias_value = vector(&functions.bias.outputs);
    let bias_doc = format!(
        " C(θ, θ̇) θ̇ + g(θ): Newton–Euler with θ̈ = 0, generated: {}.",
        functions.bias.cost
    );
    let forward_body = &functions.forward.statements;
    let (diagonal, rest) = functions.forward.outputs.split_at(n);
    let (pivots, acceleration) = rest.split_at(n);
    let factor = crate::emit::unsigned_literal(chain.scalar, functions.tolerance_factor);
    let first = &diagonal[0];
    let others = &diagonal[1..];
    // Typed: M's diagonal can be all constants (a chain of slides), and
    // `{float}.max(..)` does not compile.
    let largest = quote! {
        let largest: #scalar = #first;
        #(let largest = largest.max(#others);)*
    };
    let checks = pivots.iter().enumerate().map(|(index, pivot)| {
        let index = Literal::usize_unsuffixed(index);
        quote! {
            if !(#pivot > tolerance) {
                return ::core::result::Result::Err(sg::DynamicsError::SingularMassMatrix { index: #index });
            }
        }
    });
    let forward_value = vector(acceleration);
    let forward_doc = format!(
        " θ̈ = M⁻¹ (τ − C θ̇ − g) by M = L D Lᵀ, a pivot at or below 4 N ε max M_ii an error, \
         generated: {}.",
        functions.forward.cost
    );
    let impl_doc = format!(
        " Generated by `#[derive(Kinematics)]` with `dynamics`: the {n} bodies in \
         their own frames at θ = 0, so no inertia turns at run time."
    );
    quote! {
        #[doc = #impl_doc]
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        #[automatically_derived]
        impl #impl_generics sg::Dynamics<#dof> for #ident #type_generics #where_clause {
            #[doc = #inverse_doc]
            #[inline]
            fn inverse_dynamics(
                &self,
                theta: &[#scalar; #dof],
                theta_dot: &[#scalar; #dof],
                theta_ddot: &[#scalar; #dof],
                gravity: &sg::Vector3<#scalar>,
            ) -> sg::SMatrix<#scalar, #dof, 1> {
                #unused_inverse
                #inverse_body
                #inverse_value
            }

            #[doc = #mass_doc]
            #[inline]
            fn mass_matrix(&self, theta: &[#scalar; #dof]) -> sg::SMatrix<#scalar, #dof, #dof> {
                #mass_body
                #mass_value
            }

            #[doc = #gravity_doc]
            #[inline]
            fn gravity_torques(
                &self,
                theta: &[#scalar; #dof],
                gravity: &sg::Vector3<#scalar>,
            ) -> sg::SMatrix<#scalar, #dof, 1> {
                #unused_gravity
                #gravity_body
                #gravity_value
            }

            #[doc = #bias_doc]
            #[inline]
            fn bias_torques(
                &self,
                theta: &[#scalar; #dof],
                theta_dot: &[#scalar; #dof],
                gravity: &sg::Vector3<#scalar>,
            ) -> sg::SMatrix<#scalar, #dof, 1> {
                #unused_bias
                #bias_body
                #bias_value
            }

            #[doc = #forward_doc]
            #[inline]
            #[allow(clippy::neg_cmp_op_on_partial_ord)]
            fn forward_dynamics(
                &self,
                theta: &[#scalar; #dof],
                theta_dot: &[#scalar; #dof],
                tau: &[#scalar; #dof],
                gravity: &sg::Vector3<#scalar>,
            ) -> ::core::result::Result<sg::SMatrix<#scalar, #dof, 1>, sg::DynamicsError> {
                #unused_forward
                #forward_body
                // A pivot at or below 4 N ε max_i M_ii is rounding of a zero.
                #largest
                let tolerance = #factor * largest;
                #(#checks)*
                ::core::result::Result::Ok(#forward_value)
            }
        }
    }
}
