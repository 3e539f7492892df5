//! Assembles the generated trait impl from the validated chain.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

mod dynamics;
mod regressor;
mod tree;

pub use dynamics::{dynamics_impl, tree_dynamics_impl};
pub use regressor::regressor_impl;
pub use tree::tree_impl;

use crate::emit::{function_body, unsigned_literal, FunctionBody, Numbers};
use crate::model::{Chain, Joint, Motion, Parameter, ScalarType, Term, TermVector};
use crate::symbolic::{
    column_nodes, BodyJacobianRoute, Derivatives, Graph, Kinematics, NodeId, PoseRoute,
};

/// The type the impl is for.
pub struct Target<'a> {
    /// The type's name.
    pub ident: &'a syn::Ident,
    /// Its generics, passed through.
    pub generics: &'a syn::Generics,
}

/// The eight generated function bodies of a chain, before they become
/// tokens: five of `Chain<N>` and three of `LaneChain<N>`. (`Chain<N>` gets
/// two more functions without a body of their own: `point_jacobian`, the top
/// rows of `hybrid_jacobian`, and `joint_limits`, which is data.)
pub struct Functions {
    /// `forward_kinematics`.
    pub forward: FunctionBody,
    /// `spatial_jacobian`.
    pub spatial: FunctionBody,
    /// `body_jacobian`.
    pub body: FunctionBody,
    /// `kinematics`: all three, sharing every intermediate.
    pub all: FunctionBody,
    /// `hybrid_jacobian`.
    pub hybrid: FunctionBody,
    /// `forward_kinematics_lanes`.
    pub forward_lanes: FunctionBody,
    /// `spatial_jacobian_lanes`.
    pub spatial_lanes: FunctionBody,
    /// `body_jacobian_lanes`.
    pub body_lanes: FunctionBody,
    /// The derivatives: `spatial_jacobian_derivative` and the rest.
    pub derivatives: DerivativeFunctions,
}

/// The generated bodies of the Jacobians' derivatives and Hessians (θ̇ a
/// run-time input).
pub struct DerivativeFunctions {
    /// `spatial_jacobian_derivative`.
    pub spatial: FunctionBody,
    /// `spatial_jacobian_and_derivative`: J^s, then d/dt J^s.
    pub spatial_and_derivative: FunctionBody,
    /// `body_jacobian_derivative`, on the cheapest J^b route.
    pub body: FunctionBody,
    /// `hybrid_jacobian_derivative`.
    pub hybrid: FunctionBody,
    /// `spatial_acceleration_bias`.
    pub spatial_bias: FunctionBody,
    /// `body_acceleration_bias`, on the cheapest J^b route.
    pub body_bias: FunctionBody,
    /// `spatial_jacobian_hessian` (∂J^s/∂θ_k for k = 1..N, one after the
    /// other) and `body_jacobian_hessian` (on the cheapest J^b route), for
    /// chains of at most [`crate::symbolic::MAX_HESSIAN_JOINTS`] joints.
    pub hessians: Option<(FunctionBody, FunctionBody)>,
}

impl DerivativeFunctions {
    fn of(graph: &mut Graph, chain: &Chain, kinematics: &Kinematics) -> Self {
        let derivatives = Derivatives::build(graph, kinematics);
        let graph = &*graph;
        let hessian_nodes = |entries: &[Vec<crate::symbolic::lie::Twist>]| -> Vec<NodeId> {
            entries
                .iter()
                .flat_map(|entry| column_nodes(entry))
                .collect()
        };
        let spatial = column_nodes(&derivatives.spatial);
        let mut spatial_and_derivative = kinematics.spatial_outputs();
        spatial_and_derivative.extend(&spatial);
        let body_candidates = derivatives
            .body
            .iter()
            .map(|(columns, _)| column_nodes(columns));
        let (body, _) = Kinematics::cheapest(graph, body_candidates.collect());
        let bias_candidates = derivatives
            .body
            .iter()
            .map(|(_, bias)| bias.entries().to_vec());
        let (body_bias, _) = Kinematics::cheapest(graph, bias_candidates.collect());
        let render = |outputs: &[NodeId]| function_body(graph, chain, outputs, Numbers::Scalar);
        let hessians = derivatives.hessians.as_ref().map(|hessians| {
            let candidates = hessians.body.iter().map(|entries| hessian_nodes(entries));
            let (body, _) = Kinematics::cheapest(graph, candidates.collect());
            (render(&hessian_nodes(&hessians.spatial)), render(&body))
        });
        Self {
            spatial: render(&spatial),
            spatial_and_derivative: render(&spatial_and_derivative),
            body: render(&body),
            hybrid: render(&column_nodes(&derivatives.hybrid)),
            spatial_bias: render(&derivatives.spatial_bias.entries()),
            body_bias: render(&body_bias),
            hessians,
        }
    }
}

impl Functions {
    /// Works out the kinematics of `chain` and renders each function.
    pub fn of(chain: &Chain) -> Self {
        let mut graph = Graph::new();
        let kinematics = Kinematics::build(&mut graph, chain);
        let prefix = kinematics.pose_outputs(PoseRoute::Prefix);
        let suffix = kinematics.pose_outputs(PoseRoute::Suffix);
        let spatial = kinematics.spatial_outputs();
        let by_adjoint = kinematics.body_outputs(BodyJacobianRoute::InverseAdjointOfSpatial);
        let by_suffix = kinematics.body_outputs(BodyJacobianRoute::SuffixProducts);
        let in_tool = kinematics.body_outputs(BodyJacobianRoute::ToolFrameSuffix);
        let concat = |parts: &[&[NodeId]]| -> Vec<NodeId> { parts.concat() };

        let (pose, _) = Kinematics::cheapest(&graph, vec![prefix.clone(), suffix.clone()]);
        let (body, _) = Kinematics::cheapest(
            &graph,
            vec![by_suffix.clone(), by_adjoint.clone(), in_tool.clone()],
        );
        let (all, _) = Kinematics::cheapest(
            &graph,
            vec![
                concat(&[&prefix, &spatial, &by_adjoint]),
                concat(&[&prefix, &spatial, &by_suffix]),
                concat(&[&suffix, &spatial, &by_suffix]),
                concat(&[&prefix, &spatial, &in_tool]),
                concat(&[&suffix, &spatial, &in_tool]),
            ],
        );
        let hybrid = kinematics.hybrid_outputs();
        let derivatives = DerivativeFunctions::of(&mut graph, chain, &kinematics);
        Self {
            derivatives,
            hybrid: function_body(&graph, chain, &hybrid, Numbers::Scalar),
            forward: function_body(&graph, chain, &pose, Numbers::Scalar),
            spatial: function_body(&graph, chain, &spatial, Numbers::Scalar),
            body: function_body(&graph, chain, &body, Numbers::Scalar),
            all: function_body(&graph, chain, &all, Numbers::Scalar),
            forward_lanes: function_body(&graph, chain, &pose, Numbers::Lanes),
            spatial_lanes: function_body(&graph, chain, &spatial, Numbers::Lanes),
            body_lanes: function_body(&graph, chain, &body, Numbers::Lanes),
        }
    }
}

/// The `impl Chain<N>`, the `impl LaneChain<N>` (compiled only when screwgen
/// has its `simd` feature) and the inherent items for `target`, to be placed
/// inside a `const _: () = { .. };` block: they name screwgen's items through
/// `sg`, an alias of `::screwgen::__private` local to the block.
pub fn chain_impl(target: &Target, chain: &Chain) -> TokenStream {
    let functions = Functions::of(chain);
    let ident = target.ident;
    let (impl_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let dof = dof_literal(chain);
    let scalar = scalar_type(chain.scalar);
    let impl_doc = [
        format!(
            " Generated by screwgen from a {}-joint product-of-exponentials chain.",
            chain.dof()
        ),
        String::new(),
        " Operation counts:".to_string(),
        format!(" - forward_kinematics: {}", functions.forward.cost),
        format!(" - spatial_jacobian: {}", functions.spatial.cost),
        format!(" - body_jacobian: {}", functions.body.cost),
        format!(" - kinematics: {}", functions.all.cost),
    ];
    let inherent = inherent_items(target, chain);
    let lanes = lanes_impl(target, chain, &functions);
    let kinematics = kinematics_methods(chain, &functions);
    let derivative_items = derivative_items(chain, &functions.derivatives);
    quote! {
        use ::screwgen::__private as sg;

        #inherent

        #lanes

        #(#[doc = #impl_doc])*
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        #[automatically_derived]
        impl #impl_generics sg::Chain<#dof> for #ident #type_generics #where_clause {
            type Scalar = #scalar;

            #kinematics

            #derivative_items
        }
    }
}

/// `Se3::from_parts` of the 12 outputs of a pose (the rotation row by row,
/// then the translation).
fn pose_tokens(outputs: &[TokenStream]) -> TokenStream {
    let (rotation, translation) = outputs.split_at(9);
    quote! {
        sg::Se3::from_parts(
            sg::Matrix3::new(#(#rotation),*),
            sg::Vector3::new(#(#translation),*),
        )
    }
}

/// `forward_kinematics`, `spatial_jacobian`, `body_jacobian`,
/// `hybrid_jacobian`, `point_jacobian`, the limits and `kinematics` of
/// `Chain<N>`, in that order.
fn kinematics_methods(chain: &Chain, functions: &Functions) -> TokenStream {
    let dof = dof_literal(chain);
    let scalar = scalar_type(chain.scalar);
    let jacobian = |outputs: &[TokenStream]| matrix_tokens(6, outputs);
    let forward_body = &functions.forward.statements;
    let forward_value = pose_tokens(&functions.forward.outputs);
    let spatial_body = &functions.spatial.statements;
    let spatial_value = jacobian(&functions.spatial.outputs);
    let body_body = &functions.body.statements;
    let body_value = jacobian(&functions.body.outputs);
    let forward_doc = format!(" g_e(θ), generated: {}.", functions.forward.cost);
    let spatial_doc = format!(" J^s(θ), generated: {}.", functions.spatial.cost);
    let body_doc = format!(" J^b(θ), generated: {}.", functions.body.cost);
    let hybrid = hybrid_methods(chain, functions);
    let limits = limits_methods(chain);
    let kinematics = kinematics_method(chain, functions);
    quote! {
        #[doc = #forward_doc]
        #[inline]
        fn forward_kinematics(&self, theta: &[#scalar; #dof]) -> sg::Se3<#scalar> {
            #forward_body
            #forward_value
        }

        #[doc = #spatial_doc]
        #[inline]
        fn spatial_jacobian(&self, theta: &[#scalar; #dof]) -> sg::SMatrix<#scalar, 6, #dof> {
            #spatial_body
            #spatial_value
        }

        #[doc = #body_doc]
        #[inline]
        fn body_jacobian(&self, theta: &[#scalar; #dof]) -> sg::SMatrix<#scalar, 6, #dof> {
            #body_body
            #body_value
        }

        #hybrid

        #limits

        #kinematics
    }
}

/// `hybrid_jacobian` of a tool point, and `point_jacobian`, its linear rows.
fn hybrid_methods(chain: &Chain, functions: &Functions) -> TokenStream {
    let dof = dof_literal(chain);
    let scalar = scalar_type(chain.scalar);
    let hybrid_body = &functions.hybrid.statements;
    let hybrid_value = matrix_tokens(6, &functions.hybrid.outputs);
    let hybrid_doc = format!(
        " The hybrid Jacobian of the tool point, generated: {}.",
        functions.hybrid.cost
    );
    let point_doc = format!(
        " The coordinate Jacobian ∂p/∂θ of the tool point: the linear rows of \
         `hybrid_jacobian` ({}; its angular rows cost nothing more).",
        functions.hybrid.cost
    );
    quote! {
        #[doc = #hybrid_doc]
        #[inline]
        fn hybrid_jacobian(
            &self,
            theta: &[#scalar; #dof],
            point: &sg::Vector3<#scalar>,
        ) -> sg::SMatrix<#scalar, 6, #dof> {
            #hybrid_body
            #hybrid_value
        }

        #[doc = #point_doc]
        #[inline]
        fn point_jacobian(
            &self,
            theta: &[#scalar; #dof],
            point: &sg::Vector3<#scalar>,
        ) -> sg::SMatrix<#scalar, 3, #dof> {
            self.hybrid_jacobian(theta, point).fixed_rows::<3>(0).into_owned()
        }
    }
}

/// `joint_limits`, and `joint_velocity_limits` / `joint_effort_limits`
/// where the chain has such a limit.
fn limits_methods(chain: &Chain) -> TokenStream {
    let term = |term: &Term| term_tokens(chain, term);
    limit_methods_of(
        chain.scalar,
        chain.joints.iter().map(|joint| {
            joint
                .limits
                .as_ref()
                .map(|[lower, upper]| [term(lower), term(upper)])
        }),
        chain
            .joints
            .iter()
            .map(|joint| joint.velocity_limit.as_ref().map(term)),
        chain
            .joints
            .iter()
            .map(|joint| joint.effort_limit.as_ref().map(term)),
    )
}

/// `joint_limits` from each coordinate's `[lower, upper]` (`None` where
/// unbounded), and `joint_velocity_limits` / `joint_effort_limits` where a
/// coordinate has such a bound ([`bounds_method`]): the limit methods of a
/// chain and of a tree.
pub(crate) fn limit_methods_of(
    scalar: ScalarType,
    limits: impl IntoIterator<Item = Option<[TokenStream; 2]>>,
    velocity: impl IntoIterator<Item = Option<TokenStream>>,
    effort: impl IntoIterator<Item = Option<TokenStream>>,
) -> TokenStream {
    let limits: Vec<TokenStream> = limits
        .into_iter()
        .map(|limits| match limits {
            Some([lower, upper]) => quote!(::core::option::Option::Some([#lower, #upper])),
            None => quote!(::core::option::Option::None),
        })
        .collect();
    let dof = Literal::usize_unsuffixed(limits.len());
    let scalar_tokens = scalar_type(scalar);
    let velocity_limits = bounds_method("joint_velocity_limits", scalar, velocity);
    let effort_limits = bounds_method("joint_effort_limits", scalar, effort);
    quote! {
        #[inline]
        fn joint_limits(&self) -> [::core::option::Option<[#scalar_tokens; 2]>; #dof] {
            [#(#limits),*]
        }

        #velocity_limits

        #effort_limits
    }
}

/// `kinematics`: g_e, J^s and J^b from one body.
fn kinematics_method(chain: &Chain, functions: &Functions) -> TokenStream {
    let dof = dof_literal(chain);
    let scalar = scalar_type(chain.scalar);
    let all_body = &functions.all.statements;
    let (all_pose, all_jacobians) = functions.all.outputs.split_at(12);
    let (all_spatial, all_body_jacobian) = all_jacobians.split_at(6 * chain.dof());
    let all_pose = pose_tokens(all_pose);
    let all_spatial = matrix_tokens(6, all_spatial);
    let all_body_jacobian = matrix_tokens(6, all_body_jacobian);
    let all_doc = format!(
        " g_e, J^s and J^b together, generated: {}.",
        functions.all.cost
    );
    quote! {
        #[doc = #all_doc]
        #[inline]
        fn kinematics(&self, theta: &[#scalar; #dof]) -> sg::PoseAndJacobians<#scalar, #dof> {
            #all_body
            sg::PoseAndJacobians {
                pose: #all_pose,
                spatial_jacobian: #all_spatial,
                body_jacobian: #all_body_jacobian,
            }
        }
    }
}

/// `fn joint_velocity_limits` or `fn joint_effort_limits` (`method`) of
/// `Chain<N>` or `Tree<N, F>`, returning `bounds` (an expression for each
/// entry of θ, `None` where unbounded); nothing when every entry is
/// unbounded, the trait's default.
fn bounds_method(
    method: &str,
    scalar: ScalarType,
    bounds: impl IntoIterator<Item = Option<TokenStream>>,
) -> TokenStream {
    let bounds: Vec<Option<TokenStream>> = bounds.into_iter().collect();
    let dof = Literal::usize_unsuffixed(bounds.len());
    if bounds.iter().all(Option::is_none) {
        return TokenStream::new();
    }
    let method = proc_macro2::Ident::new(method, proc_macro2::Span::call_site());
    let scalar = scalar_type(scalar);
    let entries = bounds.iter().map(|bound| match bound {
        Some(bound) => quote!(::core::option::Option::Some(#bound)),
        None => quote!(::core::option::Option::None),
    });
    quote! {
        #[inline]
        fn #method(&self) -> [::core::option::Option<#scalar>; #dof] {
            [#(#entries),*]
        }
    }
}

/// The generated derivative methods of `Chain<N>`: the six of θ and θ̇
/// ([`rate_method`] each) and, for short chains, the two Hessians.
fn derivative_items(chain: &Chain, functions: &DerivativeFunctions) -> TokenStream {
    let dof = dof_literal(chain);
    let scalar = scalar_type(chain.scalar);
    let n = chain.dof();
    let jacobian = |outputs: &[TokenStream]| matrix_tokens(6, outputs);
    let twist = |outputs: &[TokenStream]| quote!(sg::Twist::new(#(#outputs),*));
    let jacobian_type = quote!(sg::SMatrix<#scalar, 6, #dof>);
    let twist_type = quote!(sg::Twist<#scalar>);
    // `point`: whether a `point: &Vector3` follows θ̇.
    let method = |name, what, point, body: &FunctionBody, returns: &TokenStream, value| {
        rate_method(chain, (name, doc(what, body)), point, returns, body, value)
    };
    let both = &functions.spatial_and_derivative;
    let (both_spatial, both_derivative) = both.outputs.split_at(6 * n);
    let (both_spatial, both_derivative) = (jacobian(both_spatial), jacobian(both_derivative));
    let items = [
        method(
            "spatial_jacobian_derivative",
            "d/dt J^s at θ̇",
            false,
            &functions.spatial,
            &jacobian_type,
            jacobian(&functions.spatial.outputs),
        ),
        method(
            "spatial_jacobian_and_derivative",
            "J^s and d/dt J^s together",
            false,
            both,
            &quote!((#jacobian_type, #jacobian_type)),
            quote!((#both_spatial, #both_derivative)),
        ),
        method(
            "body_jacobian_derivative",
            "d/dt J^b at θ̇",
            false,
            &functions.body,
            &jacobian_type,
            jacobian(&functions.body.outputs),
        ),
        method(
            "hybrid_jacobian_derivative",
            "d/dt of the hybrid Jacobian of the tool point at θ̇",
            true,
            &functions.hybrid,
            &jacobian_type,
            jacobian(&functions.hybrid.outputs),
        ),
        method(
            "spatial_acceleration_bias",
            "J̇^s θ̇",
            false,
            &functions.spatial_bias,
            &twist_type,
            twist(&functions.spatial_bias.outputs),
        ),
        method(
            "body_acceleration_bias",
            "J̇^b θ̇",
            false,
            &functions.body_bias,
            &twist_type,
            twist(&functions.body_bias.outputs),
        ),
    ];
    // Longer chains keep the trait's default Hessians (see `MAX_HESSIAN_JOINTS`).
    let hessian_items =
        (functions.hessians.as_ref()).map(|(spatial, body)| hessian_methods(chain, spatial, body));
    quote! {
        #(#items)*

        #hessian_items
    }
}

/// A generated method's doc line: what it computes and its cost.
fn doc(what: &str, body: &FunctionBody) -> String {
    format!(" {what}, generated: {}.", body.cost)
}

/// `fn name(&self, theta, theta_dot[, point]) -> returns` (`point: &Vector3`
/// where `point`) with the doc line `doc`, its statements `body` and its
/// `value`; `let _ = theta_dot;` first where no output reads a rate (a
/// one-joint chain's J̇^s).
fn rate_method(
    chain: &Chain,
    (name, doc): (&str, String),
    point: bool,
    returns: &TokenStream,
    body: &FunctionBody,
    value: TokenStream,
) -> TokenStream {
    let dof = dof_literal(chain);
    let scalar = scalar_type(chain.scalar);
    let name = proc_macro2::Ident::new(name, proc_macro2::Span::call_site());
    let point = match point {
        true => quote!(point: &sg::Vector3<#scalar>,),
        false => quote!(),
    };
    let rates = match body.reads_rates {
        true => quote!(),
        false => quote!(let _ = theta_dot;),
    };
    let statements = &body.statements;
    quote! {
        #[doc = #doc]
        #[inline]
        fn #name(
            &self,
            theta: &[#scalar; #dof],
            theta_dot: &[#scalar; #dof],
            #point
        ) -> #returns {
            #rates
            #statements
            #value
        }
    }
}

/// `spatial_jacobian_hessian` and `body_jacobian_hessian`: ∂J/∂θ_k for
/// every k, N Jacobians one after the other in `outputs`.
fn hessian_methods(chain: &Chain, spatial: &FunctionBody, body: &FunctionBody) -> TokenStream {
    let dof = dof_literal(chain);
    let scalar = scalar_type(chain.scalar);
    let n = chain.dof();
    let hessian = |outputs: &[TokenStream]| {
        let entries = outputs.chunks(6 * n).map(|c| matrix_tokens(6, c));
        quote!([#(#entries),*])
    };
    let spatial_doc = doc("∂J^s/∂θ_k for every k", spatial);
    let (spatial_body, spatial_value) = (&spatial.statements, hessian(&spatial.outputs));
    let body_doc = doc("∂J^b/∂θ_k for every k", body);
    let (body_body, body_value) = (&body.statements, hessian(&body.outputs));
    quote! {
        #[doc = #spatial_doc]
        #[inline]
        fn spatial_jacobian_hessian(&self, theta: &[#scalar; #dof]) -> [sg::SMatrix<#scalar, 6, #dof>; #dof] {
            #spatial_body
            #spatial_value
        }

        #[doc = #body_doc]
        #[inline]
        fn body_jacobian_hessian(&self, theta: &[#scalar; #dof]) -> [sg::SMatrix<#scalar, 6, #dof>; #dof] {
            #body_body
            #body_value
        }
    }
}

/// `impl LaneChain<N>`: the same functions generic over a lane type `T`,
/// inside `sg::simd_lanes! { .. }`, which keeps them only when screwgen has
/// its `simd` feature (the user's crate cannot see screwgen's features).
///
/// The functions are `#[inline(always)]`: screwgen's batch API calls them
/// from `#[target_feature(enable = "avx2,fma")]` (and AVX-512) kernels, and
/// only code inlined into such a kernel is compiled for its instructions; an
/// out-of-line copy would run with the baseline (SSE2) instructions.
fn lanes_impl(target: &Target, chain: &Chain, functions: &Functions) -> TokenStream {
    let ident = target.ident;
    let (impl_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let dof = dof_literal(chain);
    let private = quote!(sg);
    let jacobian = |outputs: &[TokenStream]| matrix_tokens(6, outputs);
    let forward_body = &functions.forward_lanes.statements;
    let (rotation, translation) = functions.forward_lanes.outputs.split_at(9);
    let spatial_body = &functions.spatial_lanes.statements;
    let spatial_value = jacobian(&functions.spatial_lanes.outputs);
    let body_body = &functions.body_lanes.statements;
    let body_value = jacobian(&functions.body_lanes.outputs);
    let lanes = quote! {
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        #[automatically_derived]
        impl #impl_generics #private::LaneChain<#dof> for #ident #type_generics #where_clause {
            #[inline(always)]
            fn forward_kinematics_lanes<T: #private::SimdReal>(&self, theta: &[T; #dof]) -> #private::LanePose<T> {
                #forward_body
                #private::LanePose {
                    rotation: #private::Matrix3::new(#(#rotation),*),
                    translation: #private::Vector3::new(#(#translation),*),
                }
            }

            #[inline(always)]
            fn spatial_jacobian_lanes<T: #private::SimdReal>(&self, theta: &[T; #dof]) -> #private::SMatrix<T, 6, #dof> {
                #spatial_body
                #spatial_value
            }

            #[inline(always)]
            fn body_jacobian_lanes<T: #private::SimdReal>(&self, theta: &[T; #dof]) -> #private::SMatrix<T, 6, #dof> {
                #body_body
                #body_value
            }
        }
    };
    quote!(#private::simd_lanes! { #lanes })
}

/// `JOINT_NAMES`, `DOF` and `to_poe_chain`.
fn inherent_items(target: &Target, chain: &Chain) -> TokenStream {
    let ident = target.ident;
    let (impl_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let dof = dof_literal(chain);
    let scalar = scalar_type(chain.scalar);
    let private = quote!(sg);
    let names = chain
        .joints
        .iter()
        .enumerate()
        .map(|(index, joint)| match &joint.name {
            Some(name) => name.clone(),
            None => format!("joint_{}", index + 1),
        });
    let joints = chain
        .joints
        .iter()
        .map(|joint| poe_joint_tokens(chain.scalar, &chain.parameters, joint));
    let rotation = chain
        .home_pose
        .rotation
        .iter()
        .flatten()
        .map(|&x| constant_tokens(chain.scalar, x));
    let translation = vector_tokens(
        chain.scalar,
        &chain.parameters,
        &chain.home_pose.translation,
    );
    quote! {
        // The numbers are the user's, as written: not ours to round.
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        impl #impl_generics #ident #type_generics #where_clause {
            /// The joints' names, base to tool (`joint_i` where the chain gives none).
            pub const JOINT_NAMES: [&'static str; #dof] = [#(#names),*];

            /// The number of joints, N.
            pub const DOF: usize = #dof;

            /// The same chain as the run-time product-of-exponentials evaluator
            /// ([`screwgen::PoeChain`]), with this struct's parameter values.
            ///
            /// # Errors
            /// When a parameter makes the chain invalid (a non-finite length, say).
            pub fn to_poe_chain(&self) -> ::core::result::Result<#private::PoeChain<#scalar, #dof>, #private::ChainError> {
                #private::PoeChain::new(
                    [#(#joints),*],
                    #private::Se3::from_parts(#private::Matrix3::new(#(#rotation),*), #translation),
                )
            }
        }
    }
}

/// `sg::Joint::revolute(..)` (or `prismatic`, `helical`) with its limits
/// (position, velocity, effort), for the run-time evaluators.
fn poe_joint_tokens(scalar: ScalarType, parameters: &[Parameter], joint: &Joint) -> TokenStream {
    let private = quote!(sg);
    let vector = |v: &[f64; 3]| {
        let [x, y, z] = v.map(|x| constant_tokens(scalar, x));
        quote!(#private::Vector3::new(#x, #y, #z))
    };
    let term_vector = |v: &TermVector| vector_tokens(scalar, parameters, v);
    let term = |t: &Term| terms_tokens(scalar, parameters, t);
    let base = match &joint.motion {
        Motion::Revolute { axis, point } => {
            let (axis, point) = (vector(axis), term_vector(point));
            quote!(#private::Joint::revolute(#axis, #point))
        }
        Motion::Prismatic { direction } => {
            let direction = vector(direction);
            quote!(#private::Joint::prismatic(#direction))
        }
        Motion::Helical { axis, point, pitch } => {
            let (axis, point, pitch) = (vector(axis), term_vector(point), term(pitch));
            quote!(#private::Joint::helical(#axis, #point, #pitch))
        }
    };
    let limits = joint.limits.as_ref().map(|[lower, upper]| {
        let (lower, upper) = (term(lower), term(upper));
        quote!(.with_limits(#lower, #upper))
    });
    let velocity_limit = joint.velocity_limit.as_ref().map(|limit| {
        let limit = term(limit);
        quote!(.with_velocity_limit(#limit))
    });
    let effort_limit = joint.effort_limit.as_ref().map(|limit| {
        let limit = term(limit);
        quote!(.with_effort_limit(#limit))
    });
    let body = &joint.body;
    let inertial = (!body.is_massless()).then(|| {
        let mass = term(&body.mass);
        let center = term_vector(&body.center_of_mass);
        let entries = body.inertia.iter().flatten().map(term);
        let armature = term(&body.armature);
        quote! {
            .with_inertial(#private::Inertial::new(
                #mass,
                #center,
                #private::Matrix3::new(#(#entries),*),
            ))
            .with_armature(#armature)
        }
    });
    quote!(#base #limits #velocity_limit #effort_limit #inertial)
}

/// `sg::Vector3::new(..)` of three terms.
fn vector_tokens(scalar: ScalarType, parameters: &[Parameter], v: &TermVector) -> TokenStream {
    let [x, y, z] = [0, 1, 2].map(|i| terms_tokens(scalar, parameters, &v[i]));
    quote!(sg::Vector3::new(#x, #y, #z))
}

/// An `SMatrix` (of the shape and element type its place expects) built
/// column by column from `outputs` (column-major, as nalgebra stores it).
fn matrix_tokens(rows: usize, outputs: &[TokenStream]) -> TokenStream {
    let columns = outputs.chunks(rows).map(|column| quote!([#(#column),*]));
    quote!(sg::SMatrix::from_array_storage(sg::ArrayStorage([#(#columns),*])))
}

/// N as an unsuffixed literal.
fn dof_literal(chain: &Chain) -> Literal {
    Literal::usize_unsuffixed(chain.dof())
}

/// A constant of the chain's scalar type.
fn constant_tokens(scalar: ScalarType, value: f64) -> TokenStream {
    let literal = unsigned_literal(scalar, value.abs());
    if value < 0.0 {
        quote!(-#literal)
    } else {
        quote!(#literal)
    }
}

/// A term as an expression over `self`'s fields, each operation's operands
/// parenthesized as written.
pub(crate) fn term_tokens(chain: &Chain, term: &Term) -> TokenStream {
    terms_tokens(chain.scalar, &chain.parameters, term)
}

/// [`term_tokens`] for a model with the scalar `scalar` and the fields `parameters`.
fn terms_tokens(scalar: ScalarType, parameters: &[Parameter], term: &Term) -> TokenStream {
    let operand = |t: &Term| {
        let tokens = terms_tokens(scalar, parameters, t);
        match t {
            Term::Const(value) if *value >= 0.0 => tokens,
            Term::Parameter(_) => tokens,
            _ => quote!((#tokens)),
        }
    };
    match term {
        Term::Const(value) => constant_tokens(scalar, *value),
        Term::Parameter(index) => {
            let field =
                proc_macro2::Ident::new(&parameters[*index].name, proc_macro2::Span::call_site());
            quote!(self.#field)
        }
        Term::Neg(a) => {
            let a = operand(a);
            quote!(-#a)
        }
        Term::Add(a, b) => {
            let (a, b) = (operand(a), operand(b));
            quote!(#a + #b)
        }
        Term::Sub(a, b) => {
            let (a, b) = (operand(a), operand(b));
            quote!(#a - #b)
        }
        Term::Mul(a, b) => {
            let (a, b) = (operand(a), operand(b));
            quote!(#a * #b)
        }
        Term::Div(a, b) => {
            let (a, b) = (operand(a), operand(b));
            quote!(#a / #b)
        }
    }
}

/// `f32` or `f64` as a type.
pub fn scalar_type(scalar: ScalarType) -> TokenStream {
    match scalar {
        ScalarType::F32 => quote!(f32),
        ScalarType::F64 => quote!(f64),
    }
}

/// The generics of a stub impl and its N: the known joint count, else a
/// const parameter `__SCREWGEN_DOF` added to the struct's generics.
pub(crate) fn stub_generics(target: &Target, dof: Option<usize>) -> (syn::Generics, TokenStream) {
    let mut generics = target.generics.clone();
    let dof = match dof {
        Some(count) => {
            let count = Literal::usize_unsuffixed(count);
            quote!(#count)
        }
        None => {
            generics
                .params
                .push(syn::parse_quote!(const __SCREWGEN_DOF: usize));
            quote!(__SCREWGEN_DOF)
        }
    };
    (generics, dof)
}
