//! The `impl AnalyticIk<N>` of a classified chain: its joints and home
//! pose, the class constants (literals for a chain of numbers, literals and
//! functions of the held value for one with a held joint, computed at run
//! time otherwise) and one call of the class's kernel.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use crate::expand::{scalar_type, term_tokens, Target};
use crate::model::{Chain, Motion};

use core::cell::{Cell, RefCell};

use super::classify::{
    classify, holding, holding_pose, joint_label, lines_of, near_relations, singular_conditions,
    Class, Classified, Line, Tolerance,
};
use super::{chain_joint, constants};

fn vector_tokens(value: [TokenStream; 3]) -> TokenStream {
    let [x, y, z] = value;
    quote!(sg::Vector3::new(#x, #y, #z))
}

/// The `impl AnalyticIk<N>`: its docs and the body of `analytic_ik`.
pub(super) fn emit(
    target: &Target,
    chain: &Chain,
    found: &Classified,
    held: Option<usize>,
    tolerance: &Tolerance,
) -> TokenStream {
    let scalar = scalar_type(chain.scalar);
    let dof = Literal::usize_unsuffixed(chain.dof());
    let ident = target.ident;
    let (impl_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let held_constants = match held {
        Some(index)
            if !found.reversed && !found.class.is_search() && chain.parameters.is_empty() =>
        {
            held_constants(chain, found.class, index, tolerance)
        }
        _ => None,
    };
    let mut doc = doc_lines(chain, found, held, held_constants.is_some(), tolerance);
    let body = if found.class.is_search() {
        search_body(chain, found, held)
    } else if found.reversed {
        reversed_body(chain, found, held)
    } else {
        solve_body(chain, found.class, &found.lines, held, held_constants)
    };
    let near = near_relations(found);
    let (body, near_method) = if near.is_empty() {
        (body, TokenStream::new())
    } else {
        doc.extend(near_doc_lines(chain, found, held, &near));
        refined_items(found, held, &near, &body)
    };
    quote! {
        #(#[doc = #doc])*
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        #[automatically_derived]
        impl #impl_generics sg::AnalyticIk<#dof> for #ident #type_generics #where_clause {
            #[inline]
            fn analytic_ik(&self, target: &sg::Se3<#scalar>, free: &[#scalar]) -> sg::IkSolutions<#scalar, #dof> {
                #body
            }
            #near_method
        }
    }
}

/// For a chain accepted only within the tolerance (`near` not empty): the
/// body of `analytic_ik` (the closed form `body` of the idealised chain,
/// then Newton steps on this one) and the `near_relations` method.
fn refined_items(
    found: &Classified,
    held: Option<usize>,
    near: &[super::classify::Needed],
    body: &TokenStream,
) -> (TokenStream, TokenStream) {
    let relations = near.iter().map(|needed| {
        let joints = needed.axes.iter().map(|&k| chain_joint(found, held, k));
        let deviation = Literal::f64_suffixed(needed.deviation);
        let kind = if needed.parallel {
            quote!(sg::NearKind::Parallel)
        } else if needed.axes.len() == 2 {
            quote!(sg::NearKind::Meeting)
        } else {
            quote!(sg::NearKind::Through)
        };
        quote!(sg::NearRelation { joints: &[#(#joints),*], kind: #kind, deviation: #deviation })
    });
    let held_index = match held {
        Some(index) => {
            let index = Literal::usize_unsuffixed(index);
            quote!(::core::option::Option::Some(#index))
        }
        None => quote!(::core::option::Option::None),
    };
    (
        quote! {
            // The closed form of the idealised chain, then Newton steps on this one.
            let idealised = { #body };
            sg::refined(self, target, &idealised, #held_index)
        },
        quote! {
            fn near_relations(&self) -> &'static [sg::NearRelation] {
                &[#(#relations),*]
            }
        },
    )
}

/// The docs' lines on the relations accepted only within the attribute's
/// tolerance, and on the refinement they ask for.
fn near_doc_lines(
    chain: &Chain,
    found: &Classified,
    held: Option<usize>,
    near: &[super::classify::Needed],
) -> Vec<String> {
    let label = |k: usize| joint_label(chain, chain_joint(found, held, k) - 1);
    let mut doc = vec![
        String::new(),
        " Accepted only within the attribute's tolerance (the chain as written is near          the class, not in it):"
            .to_string(),
    ];
    for needed in near {
        doc.push(format!("   - {}", needed.describe(&label)));
    }
    doc.push(String::new());
    doc.push(
        " So the class constants are those of the lines as written, the closed form is          exact for the idealised chain only, and each of its solutions is refined by          Newton steps on this chain's own forward kinematics (`refined`): a solution is          exact when they bring it within 1e-10 of the target (1e-4 in `f32`)."
            .to_string(),
    );
    doc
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
        Class::SearchIntersecting | Class::SearchParallel | Class::SearchGeneral => {
            unreachable!("a search has no class constants")
        }
    }
}

/// The class constants of a chain of numbers, computed here and written as
/// a struct literal.
fn literal_constants(chain: &Chain, class: Class, lines: &[Line; 6]) -> TokenStream {
    let home_translation = chain.home_pose.translation.clone().map(|t| t.evaluate(&[]));
    literal_constants_at(
        chain,
        class,
        lines,
        &chain.home_pose.rotation,
        home_translation,
    )
}

/// The class constants of six lines and a home pose of numbers, as a struct literal.
fn literal_constants_at(
    chain: &Chain,
    class: Class,
    lines: &[Line; 6],
    rotation: &constants::Matrix,
    translation: [f64; 3],
) -> TokenStream {
    let constant = |value: f64| constant_tokens(chain, constants::snapped(value));
    let writer = constants::Writer {
        constant: &constant,
    };
    class_constants(&writer, class, lines, rotation, translation)
}

/// The class constants of six lines and a home pose, each scalar written by
/// `writer`.
fn class_constants(
    writer: &constants::Writer,
    class: Class,
    lines: &[Line; 6],
    rotation: &constants::Matrix,
    translation: [f64; 3],
) -> TokenStream {
    match class {
        Class::ThreeParallel => constants::three_parallel(writer, lines, rotation, translation),
        Class::SphericalWristIntersecting | Class::SphericalWristParallel => {
            constants::spherical_wrist(
                writer,
                lines,
                rotation,
                translation,
                class == Class::SphericalWristIntersecting,
            )
        }
        Class::SearchIntersecting | Class::SearchParallel | Class::SearchGeneral => {
            unreachable!("a search has no class constants")
        }
    }
}

/// The held values a chain's constants are sampled at: the first three fit
/// a + b cos v + c sin v (revolute: at 0, π/2 and π) or a + b v (prismatic:
/// at 0 and 1), the rest check the fit.
fn held_samples(revolute: bool) -> &'static [f64] {
    use core::f64::consts::{FRAC_PI_2, PI};
    if revolute {
        &[0.0, FRAC_PI_2, PI, 0.8, -1.3, 2.1, -2.7]
    } else {
        &[0.0, 1.0, 0.8, -1.3, 2.1, -0.35]
    }
}

/// One class constant as a function of the held value: (a, b, c) of
/// a + b cos v + c sin v for a revolute held joint, (a, b, 0) of a + b v for
/// a prismatic one, from its values at [`held_samples`]; `None` if the other
/// samples are off the fit (then it depends on the value otherwise).
fn fit(samples: &[f64], revolute: bool) -> Option<[f64; 3]> {
    let scale = samples.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    let (a, b, c) = if revolute {
        let a = (samples[0] + samples[2]) / 2.0;
        (a, (samples[0] - samples[2]) / 2.0, samples[1] - a)
    } else {
        (samples[0], samples[1] - samples[0], 0.0)
    };
    let at = |v: f64| {
        if revolute {
            a + b * v.cos() + c * v.sin()
        } else {
            a + b * v
        }
    };
    let fits = held_samples(revolute)
        .iter()
        .zip(samples)
        .all(|(&v, &sample)| (at(v) - sample).abs() <= 1e-11 * scale);
    // A coefficient at the residue of the samples' rounding is a zero.
    let small = |x: f64| if x.abs() <= 1e-14 * scale { 0.0 } else { x };
    fits.then(|| [constants::snapped(a), small(b), small(c)])
}

/// The class constants' scalars (the leaves the writer is called on, in its
/// order) at each of [`held_samples`] with joint `index` held there: one
/// vector of samples per leaf. `None` when the class or the constants'
/// shape changes with the held value.
fn held_leaf_samples(
    chain: &Chain,
    class: Class,
    index: usize,
    tolerance: &Tolerance,
) -> Option<Vec<Vec<f64>>> {
    let all = lines_of(chain, &[])?;
    let translation = chain.home_pose.translation.clone().map(|t| t.evaluate(&[]));
    let mut shape: Option<String> = None;
    let mut samples: Vec<Vec<f64>> = Vec::new();
    for &value in held_samples(all[index].revolute) {
        let lines = holding(&all, index, value);
        if classify(&lines, tolerance) != Some(class) {
            return None;
        }
        let (rotation, translation) =
            holding_pose(&all[index], value, &chain.home_pose.rotation, translation);
        let recorded = RefCell::new(Vec::new());
        let record = |x: f64| {
            recorded.borrow_mut().push(x);
            quote!(_)
        };
        let writer = constants::Writer { constant: &record };
        let tokens = class_constants(&writer, class, &lines, &rotation, translation).to_string();
        if *shape.get_or_insert_with(|| tokens.clone()) != tokens {
            return None;
        }
        let recorded = recorded.into_inner();
        if samples.is_empty() {
            samples = vec![Vec::new(); recorded.len()];
        }
        for (leaf, x) in samples.iter_mut().zip(recorded) {
            leaf.push(x);
        }
    }
    Some(samples)
}

/// `a + b * cosine + c * sine` of the fitted coefficients, without the zero
/// terms and unit factors: a whole argument or field value, never an
/// operand, so without parentheses.
fn fitted_tokens(
    chain: &Chain,
    [a, b, c]: [f64; 3],
    cosine: &TokenStream,
    sine: &TokenStream,
) -> TokenStream {
    let mut expression = (a != 0.0).then(|| constant_tokens(chain, a));
    for (coefficient, variable) in [(b, cosine), (c, sine)] {
        if coefficient == 0.0 {
            continue;
        }
        let magnitude = coefficient.abs();
        let product = if magnitude == 1.0 {
            variable.clone()
        } else {
            let literal = constant_tokens(chain, magnitude);
            quote!(#literal * #variable)
        };
        expression = Some(match (expression, coefficient < 0.0) {
            (None, false) => product,
            (None, true) => quote!(-#product),
            (Some(e), false) => quote!(#e + #product),
            (Some(e), true) => quote!(#e - #product),
        });
    }
    expression.unwrap_or_else(|| constant_tokens(chain, 0.0))
}

/// The class constants of a chain of numbers with joint `index` held at the
/// run-time value `free[0]`, computed here: each scalar is a literal where
/// it does not depend on the held value, else `a + b * held_cos + c *
/// held_sin` (revolute) or `a + b * held_value` (prismatic) with literal
/// coefficients (the axes and points after the held joint turn with it, the
/// tool-frame vectors and the subproblems' radii and centres do not), and
/// the bindings of `held_sin`, `held_cos` or `held_value`. `None` when a
/// constant depends on the value otherwise (or the constants' shape does):
/// the chain then computes them at run time.
fn held_constants(
    chain: &Chain,
    class: Class,
    index: usize,
    tolerance: &Tolerance,
) -> Option<(TokenStream, TokenStream)> {
    let all = lines_of(chain, &[])?;
    let revolute = all[index].revolute;
    let translation = chain.home_pose.translation.clone().map(|t| t.evaluate(&[]));
    let fits: Vec<[f64; 3]> = held_leaf_samples(chain, class, index, tolerance)?
        .iter()
        .map(|leaf| fit(leaf, revolute))
        .collect::<Option<_>>()?;
    // The constants at the held value, leaf by leaf in the writer's order.
    let next = Cell::new(0);
    let (cosine, sine) = if revolute {
        (quote!(held_cos), quote!(held_sin))
    } else {
        (quote!(held_value), quote!(held_value))
    };
    let leaf = |_: f64| {
        let coefficients = fits[next.get()];
        next.set(next.get() + 1);
        fitted_tokens(chain, coefficients, &cosine, &sine)
    };
    let writer = constants::Writer { constant: &leaf };
    let (rotation, translation) =
        holding_pose(&all[index], 0.0, &chain.home_pose.rotation, translation);
    let lines = holding(&all, index, 0.0);
    let constants = class_constants(&writer, class, &lines, &rotation, translation);
    let bindings = if revolute {
        quote! {
            #[allow(unused_variables)]
            let (held_sin, held_cos) = sg::Real::sin_cos_of(free[0]);
        }
    } else {
        quote! {
            #[allow(unused_variables)]
            let held_value = free[0];
        }
    };
    Some((bindings, constants))
}

/// Whether the reversed class's constants are literals: a chain of numbers
/// with no joint held, or one held at an end (its motion then goes to the
/// target's side, and the six lines do not move with it).
fn reversed_literal(chain: &Chain, held: Option<usize>) -> bool {
    chain.parameters.is_empty() && held.is_none_or(|index| index == 0 || index + 1 == chain.dof())
}

/// `sg::Joint::revolute(..)` or `sg::Joint::prismatic(..)` of a line of numbers.
fn joint_tokens(chain: &Chain, line: &Line) -> TokenStream {
    let constant = |value: f64| constant_tokens(chain, value);
    let direction = vector_tokens(line.direction.map(constant));
    if line.revolute {
        let point = vector_tokens(line.point.map(constant));
        quote!(sg::Joint::revolute(#direction, #point))
    } else {
        quote!(sg::Joint::prismatic(#direction))
    }
}

/// The body of `analytic_ik` for a class read from the tool: the kernel
/// solves the reversed chain (joint k is joint 7 − k of the six, in the
/// tool frame, negated) for g_d⁻¹, and `reversed_solutions` puts each
/// solution back in order with the held value.
///
/// A chain of numbers with no joint held or one held at an end gets the
/// reversed chain's constants as literals: joint 7 held moves the target to
/// exp(ζ_7 θ_7) g_d⁻¹ (ζ_7 its twist in the tool frame), joint 1 held to
/// g_d⁻¹ exp(ξ_1 θ_1). Otherwise the reversed chain is formed at run time
/// (`holding_joint`, then `reversed_chain`).
fn reversed_body(chain: &Chain, found: &Classified, held: Option<usize>) -> TokenStream {
    let free_check = match held {
        None => quote!(::core::assert!(free.is_empty(), "this chain has no free joint");),
        Some(_) => quote!(::core::assert!(free.len() == 1, "one value for the free joint");),
    };
    let held_tokens = match held {
        None => quote!(let held = ::core::option::Option::None;),
        Some(index) => {
            let revolute = matches!(chain.joints[index].motion, Motion::Revolute { .. });
            let index = Literal::usize_unsuffixed(index);
            quote!(let held = ::core::option::Option::Some(sg::HeldJoint::new(#index, free[0], #revolute));)
        }
    };
    if !reversed_literal(chain, held) {
        let screws = screws(chain);
        let reduce = held.map(|index| {
            let index = Literal::usize_unsuffixed(index);
            quote!(let (joints, home_pose) = sg::holding_joint(&joints, &home_pose, #index, free[0]);)
        });
        let constants = runtime_constants(found.class, quote!(joints), quote!(home_pose));
        return quote! {
            #free_check
            #screws
            #reduce
            let (joints, home_pose) = sg::reversed_chain(&joints, &home_pose);
            #held_tokens
            sg::reversed_solutions(&#constants.solve(&target.inverse()), &held)
        };
    }
    let home_translation = chain.home_pose.translation.clone().map(|t| t.evaluate(&[]));
    let (lines, rotation, translation) = constants::tool_reversed(
        &found.forward_lines(),
        &chain.home_pose.rotation,
        home_translation,
    );
    let constants = literal_constants_at(chain, found.class, &lines, &rotation, translation);
    let moved_target = match held {
        None => quote!(target.inverse()),
        Some(index) => {
            let all = lines_of(chain, &[]).expect("classified: no helical joint");
            if index == 0 {
                let joint = joint_tokens(chain, &all[0]);
                quote!(target.inverse().compose(&#joint.exp(value.value)))
            } else {
                let tool = constants::to_tool_frame(
                    &all[index],
                    &chain.home_pose.rotation,
                    home_translation,
                );
                let joint = joint_tokens(chain, &tool);
                quote!(#joint.exp(value.value).compose(&target.inverse()))
            }
        }
    };
    let held_tokens = match held {
        None => held_tokens,
        Some(index) => {
            let revolute = matches!(chain.joints[index].motion, Motion::Revolute { .. });
            let index = Literal::usize_unsuffixed(index);
            quote! {
                let value = sg::HeldJoint::new(#index, free[0], #revolute);
                let held = ::core::option::Option::Some(value);
            }
        }
    };
    quote! {
        #free_check
        let constants = #constants;
        #held_tokens
        let target = #moved_target;
        sg::reversed_solutions(&constants.solve(&target), &held)
    }
}

/// The body of `analytic_ik`: the constants (literals, or computed from the
/// joints, or from the six joints left by the held one, or `held` ones:
/// literals and functions of the held value) and the kernel call.
fn solve_body(
    chain: &Chain,
    class: Class,
    lines: &[Line; 6],
    held: Option<usize>,
    held_constants: Option<(TokenStream, TokenStream)>,
) -> TokenStream {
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
            let revolute = matches!(chain.joints[index].motion, Motion::Revolute { .. });
            let index = Literal::usize_unsuffixed(index);
            let held = quote!(::core::option::Option::Some(sg::HeldJoint::new(#index, free[0], #revolute)));
            if let Some((bindings, constants)) = held_constants {
                return quote! {
                    ::core::assert!(free.len() == 1, "one value for the free joint");
                    #bindings
                    let constants = #constants;
                    constants.solve_holding(target, #held)
                };
            }
            let screws = screws(chain);
            let constants = runtime_constants(class, quote!(reduced), quote!(reduced_home));
            quote! {
                ::core::assert!(free.len() == 1, "one value for the free joint");
                #screws
                // The six other joints, those after the held one moved by its motion.
                let (reduced, reduced_home) = sg::holding_joint(&joints, &home_pose, #index, free[0]);
                #constants.solve_holding(target, #held)
            }
        }
    }
}

/// The body of `analytic_ik` for a 1D-search class: the joints (and those
/// left by a held one, read from the tool if the class says so) and one
/// call of the runtime's search.
fn search_body(chain: &Chain, found: &Classified, held: Option<usize>) -> TokenStream {
    let screws = screws(chain);
    let shoulder = if found.class == Class::SearchIntersecting {
        quote!(sg::Shoulder::Intersecting)
    } else {
        quote!(sg::Shoulder::ParallelElbow)
    };
    let (free_check, reduce, held_tokens) = match held {
        None => (
            quote!(::core::assert!(free.is_empty(), "this chain has no free joint");),
            quote!(),
            quote!(let held = ::core::option::Option::None;),
        ),
        Some(index) => {
            let revolute = matches!(chain.joints[index].motion, Motion::Revolute { .. });
            let index = Literal::usize_unsuffixed(index);
            (
                quote!(::core::assert!(free.len() == 1, "one value for the free joint");),
                quote!(let (joints, home_pose) = sg::holding_joint(&joints, &home_pose, #index, free[0]);),
                quote!(let held = ::core::option::Option::Some(sg::HeldJoint::new(#index, free[0], #revolute));),
            )
        }
    };
    let solve = if found.class == Class::SearchGeneral {
        quote! {
            sg::held_solutions(&sg::general_search(&joints, &home_pose, target), &held)
        }
    } else if found.reversed {
        quote! {
            let (joints, home_pose) = sg::reversed_chain(&joints, &home_pose);
            sg::reversed_solutions(&sg::two_intersecting_search(&joints, &home_pose, &target.inverse(), #shoulder), &held)
        }
    } else {
        quote! {
            sg::held_solutions(&sg::two_intersecting_search(&joints, &home_pose, target, #shoulder), &held)
        }
    };
    quote! {
        #free_check
        #screws
        #reduce
        #held_tokens
        #solve
    }
}

/// The impl's docs, a line each: the class, how it was classified, where
/// the constants come from, and the singular conditions.
fn doc_lines(
    chain: &Chain,
    found: &Classified,
    held: Option<usize>,
    held_at_compile_time: bool,
    tolerance: &Tolerance,
) -> Vec<String> {
    let mut doc = vec![
        if found.class == Class::SearchGeneral {
            " Inverse kinematics by a 2D search, generated by screwgen.".to_string()
        } else if found.class.is_search() {
            " Inverse kinematics by a 1D search, generated by screwgen.".to_string()
        } else {
            " Closed-form inverse kinematics generated by screwgen.".to_string()
        },
        String::new(),
        format!(
            " - Class{}: {}; up to {} solutions.",
            held.map_or_else(String::new, |i| format!(
                " with joint {} held",
                joint_label(chain, i)
            )),
            found.describe(),
            if found.class.is_search() { 16 } else { 8 },
        ),
        tolerance_line(tolerance),
        constants_line(chain, found, held, held_at_compile_time).to_string(),
        " - Singular where:".to_string(),
    ];
    doc.extend(singular_lines(chain, found));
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

/// The docs' line on the classification tolerances.
fn tolerance_line(tolerance: &Tolerance) -> String {
    if tolerance.angle == tolerance.distance {
        format!(
            " - Classified at compile time (parallel and intersecting within {:e}).",
            tolerance.angle
        )
    } else {
        format!(
            " - Classified at compile time (parallel within {:e} rad, intersecting within {:e}).",
            tolerance.angle, tolerance.distance
        )
    }
}

/// The docs' line on where the class constants come from (compile time as
/// literals, compile time as functions of the held value, or run time),
/// or on the search.
fn constants_line(
    chain: &Chain,
    found: &Classified,
    held: Option<usize>,
    held_at_compile_time: bool,
) -> &'static str {
    let literal = if found.class.is_search() {
        false
    } else if found.reversed {
        reversed_literal(chain, held)
    } else {
        held.is_none() && chain.parameters.is_empty()
    };
    if found.class == Class::SearchGeneral {
        " - No closed form: solved by a 2D search (the joints built at run time): the \
         orientation error of joints 1 to 5 sampled on a 32 × 32 grid of (θ1, θ2), joints 3 \
         to 5 in closed form at each; Newton steps on four equations in (θ1, θ2, θ3, θ5) \
         from each minimum, each cell's interpolated root and each fold of the branches; \
         a solution is exact when its equations hold to 1e-12, every subproblem is exact \
         and the pose reached is the target to 1e-9. It can miss a solution where the \
         equations are near-singular: two solutions merging at a singularity."
    } else if found.class.is_search() {
        " - No closed form: solved by a 1D search (the joints built at run time): the \
         alignment error of the searched angle sampled at 256 points, its roots refined to \
         1e-14 rad; a solution is exact when every subproblem is, the error is below 1e-10 \
         and the pose reached is the target to 1e-9. It can miss two roots closer than a \
         sample interval (near-double roots, next to a singularity)."
    } else if literal && held.is_some() {
        " - The class constants computed at compile time, written below as literals (the \
         held joint's motion moves the target), and solved by the class's straight-line kernel."
    } else if literal {
        " - The class constants computed at compile time, written below as literals, \
         and solved by the class's straight-line kernel."
    } else if held_at_compile_time {
        " - The class constants computed at compile time as functions of the held \
         value (literals, and a + b cos θ + c sin θ of the held angle, or a + b θ of \
         a held slide, where they move with it), then solved by the class's \
         straight-line kernel."
    } else {
        " - The class constants computed at run time (from the struct's fields or the \
         held joint's value), then solved by the class's straight-line kernel."
    }
}

/// The docs' singular conditions, a sub-item each; with fields, words only
/// (the values would be those of the sample values the chain was
/// classified at).
fn singular_lines(chain: &Chain, found: &Classified) -> Vec<String> {
    singular_conditions(found)
        .into_iter()
        .map(|condition| {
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
            format!("   - {condition}")
        })
        .collect()
}
