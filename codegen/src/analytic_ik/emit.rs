//! The `impl AnalyticIk<N>` of a classified chain: its joints and home
//! pose, the class constants (literals for a chain of numbers, computed at
//! run time otherwise) and one call of the class's kernel.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use crate::expand::{scalar_type, term_tokens, Target};
use crate::model::{Chain, Motion};

use super::classify::{joint_label, singular_conditions, Class, Line};
use super::{constants, TOLERANCE};

fn vector_tokens(value: [TokenStream; 3]) -> TokenStream {
    let [x, y, z] = value;
    quote!(sg::Vector3::new(#x, #y, #z))
}

/// The `impl AnalyticIk<N>`: its docs and the body of `analytic_ik`.
pub(super) fn emit(
    target: &Target,
    chain: &Chain,
    class: Class,
    lines: &[Line; 6],
    held: Option<usize>,
) -> TokenStream {
    let scalar = scalar_type(chain.scalar);
    let dof = Literal::usize_unsuffixed(chain.dof());
    let ident = target.ident;
    let (impl_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let doc = doc_lines(chain, class, lines, held);
    let body = solve_body(chain, class, lines, held);
    quote! {
        #(#[doc = #doc])*
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        #[automatically_derived]
        impl #impl_generics sg::AnalyticIk<#dof> for #ident #type_generics #where_clause {
            #[inline]
            fn analytic_ik(&self, target: &sg::Se3<#scalar>, free: &[#scalar]) -> sg::IkSolutions<#scalar, #dof> {
                #body
            }
        }
    }
}

/// The chain's numbers (or fields) as tokens of its scalar.
fn constant_tokens(chain: &Chain, value: f64) -> TokenStream {
    term_tokens(chain, &crate::model::Term::Const(value))
}

/// `let joints = [..]; let home_pose = ..;`: the chain as the runtime's
/// `Joint`s and g0.
fn screws(chain: &Chain) -> TokenStream {
    let constant = |value: f64| constant_tokens(chain, value);
    let joints = chain.joints.iter().map(|joint| match &joint.motion {
        Motion::Revolute { axis, point } => {
            let axis = vector_tokens(axis.map(constant));
            let point = vector_tokens(point.clone().map(|t| term_tokens(chain, &t)));
            quote!(sg::Joint::revolute(#axis, #point))
        }
        Motion::Prismatic { direction } => {
            let direction = vector_tokens(direction.map(constant));
            quote!(sg::Joint::prismatic(#direction))
        }
        Motion::Helical { .. } => unreachable!("classification rejects helical joints"),
    });
    let rotation = chain
        .home_pose
        .rotation
        .iter()
        .flatten()
        .map(|v| constant(*v));
    let translation = vector_tokens(
        chain
            .home_pose
            .translation
            .clone()
            .map(|t| term_tokens(chain, &t)),
    );
    quote! {
        let joints = [#(#joints),*];
        let home_pose = sg::Se3::from_parts(sg::Matrix3::new(#(#rotation),*), #translation);
    }
}

/// The class constants computed at run time from `joints` and `home` (a
/// chain with fields, or with a held joint).
fn runtime_constants(class: Class, joints: TokenStream, home: TokenStream) -> TokenStream {
    match class {
        Class::ThreeParallel => quote!(sg::ThreeParallelConstants::new(&#joints, &#home)),
        Class::SphericalWristIntersecting => quote!(sg::SphericalWristConstants::new(
            &#joints,
            &#home,
            sg::Shoulder::Intersecting
        )),
        Class::SphericalWristParallel => quote!(sg::SphericalWristConstants::new(
            &#joints,
            &#home,
            sg::Shoulder::ParallelElbow
        )),
    }
}

/// The class constants of a chain of numbers, computed here and written as
/// a struct literal.
fn literal_constants(chain: &Chain, class: Class, lines: &[Line; 6]) -> TokenStream {
    let constant = |value: f64| constant_tokens(chain, value);
    let writer = constants::Writer {
        constant: &constant,
    };
    let home_translation = chain.home_pose.translation.clone().map(|t| t.evaluate(&[]));
    match class {
        Class::ThreeParallel => {
            constants::three_parallel(&writer, lines, &chain.home_pose.rotation, home_translation)
        }
        Class::SphericalWristIntersecting | Class::SphericalWristParallel => {
            constants::spherical_wrist(
                &writer,
                lines,
                &chain.home_pose.rotation,
                home_translation,
                class == Class::SphericalWristIntersecting,
            )
        }
    }
}

/// The body of `analytic_ik`: the constants (literals, or computed from the
/// joints, or from the six joints left by the held one) and the kernel call.
fn solve_body(chain: &Chain, class: Class, lines: &[Line; 6], held: Option<usize>) -> TokenStream {
    match held {
        // A chain of numbers: the class constants as literals.
        None if chain.parameters.is_empty() => {
            let constants = literal_constants(chain, class, lines);
            quote! {
                ::core::assert!(free.is_empty(), "this chain has no free joint");
                let constants = #constants;
                constants.solve(target)
            }
        }
        None => {
            let screws = screws(chain);
            let constants = runtime_constants(class, quote!(joints), quote!(home_pose));
            quote! {
                ::core::assert!(free.is_empty(), "this chain has no free joint");
                #screws
                #constants.solve(target)
            }
        }
        Some(index) => {
            let screws = screws(chain);
            let revolute = matches!(chain.joints[index].motion, Motion::Revolute { .. });
            let index = Literal::usize_unsuffixed(index);
            let constants = runtime_constants(class, quote!(reduced), quote!(reduced_home));
            quote! {
                ::core::assert!(free.len() == 1, "one value for the free joint");
                #screws
                // The six other joints, those after the held one moved by its motion.
                let (reduced, reduced_home) = sg::holding_joint(&joints, &home_pose, #index, free[0]);
                #constants.solve_holding(target, ::core::option::Option::Some(sg::HeldJoint::new(#index, free[0], #revolute)))
            }
        }
    }
}

/// The impl's docs, a line each: the class, how it was classified, where
/// the constants come from, and the singular conditions.
fn doc_lines(chain: &Chain, class: Class, lines: &[Line; 6], held: Option<usize>) -> Vec<String> {
    let mut doc = vec![
        " Closed-form inverse kinematics generated by screwgen.".to_string(),
        String::new(),
        format!(
            " - Class{}: {}; up to 8 solutions.",
            held.map_or_else(String::new, |i| format!(
                " with joint {} held",
                joint_label(chain, i)
            )),
            class.describe(lines),
        ),
        format!(" - Classified at compile time (parallel and intersecting within {TOLERANCE:e})."),
        if held.is_none() && chain.parameters.is_empty() {
            " - The class constants computed at compile time, written below as literals, \
             and solved by the class's straight-line kernel."
        } else {
            " - The class constants computed at run time (from the struct's fields or the \
             held joint's value), then solved by the class's straight-line kernel."
        }
        .to_string(),
        " - Singular where:".to_string(),
    ];
    for condition in singular_conditions(class, lines) {
        // The values hold for the constants; with fields they would be those
        // of the sample values the chain was classified at: words only.
        let condition = match condition.split_once(", θ") {
            Some((words, _)) if !chain.parameters.is_empty() => words.to_string(),
            _ => condition,
        };
        let condition = match condition.split_once(" at distance ") {
            Some((words, _)) if !chain.parameters.is_empty() => {
                format!("{words} at its offset from axis 1")
            }
            _ => condition,
        };
        doc.push(format!("   - {condition}"));
    }
    if held.is_some() {
        doc.push(String::new());
        doc.push(
            " Joints are numbered in the 6-joint chain left by the held one; the values are \
             those at the held joint = 0."
                .to_string(),
        );
    }
    doc
}
