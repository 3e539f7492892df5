//! What is emitted next to the errors of a bad chain: impls of `Chain<M>`
//! and `LaneChain<M>` for every `M` and the inherent items (`DOF`, `JOINT_NAMES`,
//! `to_poe_chain`), so that the user's own uses of the struct still
//! type-check and the only errors shown are the real ones. For a bad tree
//! (`frames = [..]`), `Tree<N, F>` and its inherent items (`DOF`,
//! `JOINT_NAMES`, `FRAME_NAMES`, `to_poe_tree`) in the same way.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use crate::expand::{scalar_type, stub_generics, Target};
use crate::model::ScalarType;
use crate::parse;

/// What the stub items of a derive that failed can know of its chain or
/// tree, learned on the way to the errors (nothing is read again).
pub(crate) enum Shape {
    /// A serial chain.
    Chain(ChainShape),
    /// A tree (`frames = [..]`, `frame(..)` items or a TOML tree).
    Tree(TreeShape),
}

/// What the stub can know of a chain that failed: its scalar, and its
/// number of joints if the joints could be counted (the attribute's joint
/// list, or the file's joints once it parsed).
pub(crate) struct ChainShape {
    pub scalar: ScalarType,
    pub dof: Option<usize>,
    /// Whether the attribute asks for `analytic_ik`.
    pub analytic_ik: bool,
    /// Whether the attribute asks for `dynamics`.
    pub dynamics: bool,
}

impl ChainShape {
    /// The shape of a chain written in the attribute.
    pub fn of_attribute(raw: &parse::RawChain, scalar: ScalarType) -> Self {
        Self {
            scalar,
            dof: (!raw.has_unknown_items).then_some(raw.joints.len()),
            analytic_ik: raw.analytic_ik.is_some(),
            dynamics: raw.dynamics.is_some(),
        }
    }
}

/// The errors and the stub items (none for an enum or a union).
pub(crate) fn with_errors(
    target: &Target,
    errors: Vec<syn::Error>,
    shape: Option<&Shape>,
) -> TokenStream {
    let errors = errors.into_iter().map(|error| error.to_compile_error());
    let stub = shape.map(|shape| match shape {
        Shape::Tree(shape) => {
            let tree = tree_stub(target, shape);
            let dynamics = shape.dynamics.then(|| tree_dynamics_stub(target, shape));
            quote!(#tree #dynamics)
        }
        Shape::Chain(shape) => {
            let chain = stub_impl(target, shape);
            let inherent = stub_inherent_items(target, shape);
            let analytic_ik = analytic_ik_stub(target, shape);
            let dynamics = shape
                .dynamics
                .then(|| [dynamics_stub(target, shape), regressor_stub(target, shape)]);
            let dynamics = dynamics.into_iter().flatten();
            quote!(#chain #inherent #analytic_ik #(#dynamics)*)
        }
    });
    let stub = stub.map(|stub| {
        quote! {
            const _: () = {
                use ::screwgen::__private as sg;
                #stub
            };
        }
    });
    quote! {
        #(#errors)*
        #stub
    }
}

/// `Chain<N>` and `LaneChain<N>` for the known N, else for every N (so
/// that calls type-check whatever array they pass).
fn stub_impl(target: &Target, shape: &ChainShape) -> TokenStream {
    let ident = target.ident;
    let (generics, dof) = stub_generics(target, shape.dof);
    let (impl_generics, _, _) = generics.split_for_impl();
    let (_, type_generics, where_clause) = target.generics.split_for_impl();
    let scalar = scalar_type(shape.scalar);
    quote! {
        #[automatically_derived]
        impl #impl_generics sg::Chain<#dof> for #ident #type_generics #where_clause {
            type Scalar = #scalar;
            fn forward_kinematics(&self, _: &[#scalar; #dof]) -> sg::Se3<#scalar> {
                ::core::unreachable!()
            }
            fn spatial_jacobian(&self, _: &[#scalar; #dof]) -> sg::SMatrix<#scalar, 6, #dof> {
                ::core::unreachable!()
            }
            fn body_jacobian(&self, _: &[#scalar; #dof]) -> sg::SMatrix<#scalar, 6, #dof> {
                ::core::unreachable!()
            }
        }

        sg::simd_lanes! {
            #[automatically_derived]
            impl #impl_generics sg::LaneChain<#dof> for #ident #type_generics #where_clause {
                fn forward_kinematics_lanes<T: sg::SimdReal>(&self, _: &[T; #dof]) -> sg::LanePose<T> {
                    ::core::unreachable!()
                }
                fn spatial_jacobian_lanes<T: sg::SimdReal>(&self, _: &[T; #dof]) -> sg::SMatrix<T, 6, #dof> {
                    ::core::unreachable!()
                }
                fn body_jacobian_lanes<T: sg::SimdReal>(&self, _: &[T; #dof]) -> sg::SMatrix<T, 6, #dof> {
                    ::core::unreachable!()
                }
            }
        }
    }
}

/// `DOF`, `JOINT_NAMES` and `to_poe_chain` with the types of the real ones.
/// With the joint count known, exactly those types. Without it, `DOF` is 0,
/// `JOINT_NAMES` a slice (it indexes, iterates and has a `len` like the
/// array) and `to_poe_chain` generic over N (inferred from its use).
fn stub_inherent_items(target: &Target, shape: &ChainShape) -> TokenStream {
    let ident = target.ident;
    let (impl_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let scalar = scalar_type(shape.scalar);
    let result = |dof: &TokenStream| quote!(::core::result::Result<sg::PoeChain<#scalar, #dof>, sg::ChainError>);
    let (names, dof, to_poe_chain) = match shape.dof {
        Some(count) => {
            let dof = Literal::usize_unsuffixed(count);
            let result = result(&quote!(#dof));
            let names = core::iter::repeat_n("", count);
            (
                quote!(pub const JOINT_NAMES: [&'static str; #dof] = [#(#names),*];),
                quote!(pub const DOF: usize = #dof;),
                quote!(pub fn to_poe_chain(&self) -> #result { ::core::unreachable!() }),
            )
        }
        None => {
            let result = result(&quote!(__SCREWGEN_DOF));
            (
                quote!(
                    pub const JOINT_NAMES: &'static [&'static str] = &[];
                ),
                quote!(
                    pub const DOF: usize = 0;
                ),
                quote!(
                    pub fn to_poe_chain<const __SCREWGEN_DOF: usize>(&self) -> #result {
                        ::core::unreachable!()
                    }
                ),
            )
        }
    };
    quote! {
        #[automatically_derived]
        #[allow(dead_code)]
        impl #impl_generics #ident #type_generics #where_clause {
            #names
            #dof
            #to_poe_chain
        }
    }
}

/// The stub `impl AnalyticIk` of a chain that failed, when it asked for one
/// (so that its uses type-check and only the real errors show).
fn analytic_ik_stub(target: &Target, shape: &ChainShape) -> TokenStream {
    if !shape.analytic_ik {
        return TokenStream::new();
    }
    let ident = target.ident;
    let (generics, dof) = stub_generics(target, shape.dof);
    let (impl_generics, _, _) = generics.split_for_impl();
    let (_, type_generics, where_clause) = target.generics.split_for_impl();
    let scalar = scalar_type(shape.scalar);
    quote! {
        #[automatically_derived]
        impl #impl_generics sg::AnalyticIk<#dof> for #ident #type_generics #where_clause {
            fn analytic_ik(
                &self,
                _: &sg::Se3<#scalar>,
                _: &[#scalar],
            ) -> sg::IkSolutions<#scalar, #dof> {
                ::core::unreachable!()
            }
        }
    }
}

/// What the stub can know of a tree that failed: its scalar, its frames'
/// names if `frames` is an array of strings, and its joint counts (N and
/// all joints) if they could be counted.
pub(crate) struct TreeShape {
    pub scalar: ScalarType,
    pub frames: Option<Vec<String>>,
    pub joints: Option<(usize, usize)>,
    /// Whether the attribute asks for `dynamics`.
    pub dynamics: bool,
}

impl TreeShape {
    /// The shape of a tree written in the attribute (`frame(..)` items):
    /// its joints and frames can be counted.
    pub fn of_attribute(raw: &parse::RawChain, scalar: ScalarType) -> Self {
        let names = raw
            .tree_frames
            .iter()
            .map(|frame| {
                frame
                    .name
                    .as_ref()
                    .map_or_else(String::new, |kv| kv.value.value())
            })
            .collect();
        let joints = (!raw.has_unknown_items).then_some((raw.joints.len(), raw.joints.len()));
        Self {
            scalar,
            frames: Some(names),
            joints,
            dynamics: raw.dynamics.is_some(),
        }
    }

    /// The frames' names of `frames = [..]`, if it is an array of strings.
    pub fn attribute_frames(raw: &parse::RawChain) -> Option<Vec<String>> {
        match &raw.frames.as_ref()?.value {
            syn::Expr::Array(array) => array
                .elems
                .iter()
                .map(|element| match element {
                    syn::Expr::Lit(syn::ExprLit {
                        lit: syn::Lit::Str(lit),
                        ..
                    }) => Some(lit.value()),
                    _ => None,
                })
                .collect::<Option<Vec<String>>>(),
            _ => None,
        }
    }
}

/// `Tree<N, F>` and the inherent items of a tree, with the counts known,
/// else generic over them (so that calls type-check whatever they pass).
fn tree_stub(target: &Target, shape: &TreeShape) -> TokenStream {
    let counts = TreeCounts::of(shape);
    let traits = tree_trait_stubs(target, shape, &counts);
    let inherent = tree_inherent_stub(target, shape, &counts);
    quote!(#traits #inherent)
}

/// N, F and the number of joints as tokens: the literals when known, else
/// the names of const generic parameters.
struct TreeCounts {
    dof: TokenStream,
    frames: TokenStream,
    joints: TokenStream,
}

impl TreeCounts {
    fn of(shape: &TreeShape) -> Self {
        let (dof, joints) = match shape.joints {
            Some((dof, joints)) => {
                let (dof, joints) = (
                    Literal::usize_unsuffixed(dof),
                    Literal::usize_unsuffixed(joints),
                );
                (quote!(#dof), quote!(#joints))
            }
            None => (quote!(__SCREWGEN_DOF), quote!(__SCREWGEN_JOINTS)),
        };
        let frames = match &shape.frames {
            Some(names) => {
                let count = Literal::usize_unsuffixed(names.len());
                quote!(#count)
            }
            None => quote!(__SCREWGEN_FRAMES),
        };
        Self {
            dof,
            frames,
            joints,
        }
    }
}

/// `Tree<N, F>` and `LaneTree<N, F>`, generic over the counts not known.
fn tree_trait_stubs(target: &Target, shape: &TreeShape, counts: &TreeCounts) -> TokenStream {
    let ident = target.ident;
    let scalar = scalar_type(shape.scalar);
    let TreeCounts { dof, frames, .. } = counts;
    let mut trait_generics = target.generics.clone();
    if shape.joints.is_none() {
        trait_generics
            .params
            .push(syn::parse_quote!(const __SCREWGEN_DOF: usize));
    }
    if shape.frames.is_none() {
        trait_generics
            .params
            .push(syn::parse_quote!(const __SCREWGEN_FRAMES: usize));
    }
    let (impl_generics, _, _) = trait_generics.split_for_impl();
    let (_, type_generics, where_clause) = target.generics.split_for_impl();
    quote! {
        #[automatically_derived]
        impl #impl_generics sg::Tree<#dof, #frames> for #ident #type_generics #where_clause {
            type Scalar = #scalar;
            fn frame_poses(&self, _: &[#scalar; #dof]) -> [sg::Se3<#scalar>; #frames] {
                ::core::unreachable!()
            }
            fn frame_spatial_jacobians(&self, _: &[#scalar; #dof]) -> [sg::SMatrix<#scalar, 6, #dof>; #frames] {
                ::core::unreachable!()
            }
            fn frame_body_jacobians(&self, _: &[#scalar; #dof]) -> [sg::SMatrix<#scalar, 6, #dof>; #frames] {
                ::core::unreachable!()
            }
        }

        sg::simd_lanes! {
            #[automatically_derived]
            impl #impl_generics sg::LaneTree<#dof, #frames> for #ident #type_generics #where_clause {
                fn frame_poses_lanes<T: sg::SimdReal>(&self, _: &[T; #dof]) -> [sg::LanePose<T>; #frames] {
                    ::core::unreachable!()
                }
                fn frame_spatial_jacobians_lanes<T: sg::SimdReal>(&self, _: &[T; #dof]) -> [sg::SMatrix<T, 6, #dof>; #frames] {
                    ::core::unreachable!()
                }
            }
        }
    }
}

/// `JOINT_NAMES`, `FRAME_NAMES`, `DOF` and `to_poe_tree` (generic over
/// whatever is not known).
fn tree_inherent_stub(target: &Target, shape: &TreeShape, counts: &TreeCounts) -> TokenStream {
    let ident = target.ident;
    let scalar = scalar_type(shape.scalar);
    let TreeCounts {
        dof,
        frames,
        joints,
    } = counts;
    let (inherent_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let frame_names = match &shape.frames {
        Some(names) => quote!(pub const FRAME_NAMES: [&'static str; #frames] = [#(#names),*];),
        None => quote!(
            pub const FRAME_NAMES: &'static [&'static str] = &[];
        ),
    };
    let (joint_names, dof_const) = match shape.joints {
        Some((count, _)) => {
            let names = core::iter::repeat_n("", count);
            (
                quote!(pub const JOINT_NAMES: [&'static str; #dof] = [#(#names),*];),
                quote!(pub const DOF: usize = #dof;),
            )
        }
        None => (
            quote!(
                pub const JOINT_NAMES: &'static [&'static str] = &[];
            ),
            quote!(
                pub const DOF: usize = 0;
            ),
        ),
    };
    // to_poe_tree is generic over whatever is not known.
    let mut method_params: Vec<TokenStream> = Vec::new();
    if shape.joints.is_none() {
        method_params.push(quote!(const __SCREWGEN_DOF: usize));
        method_params.push(quote!(const __SCREWGEN_JOINTS: usize));
    }
    if shape.frames.is_none() {
        method_params.push(quote!(const __SCREWGEN_FRAMES: usize));
    }
    let method_generics = if method_params.is_empty() {
        quote!()
    } else {
        quote!(<#(#method_params),*>)
    };
    quote! {
        #[automatically_derived]
        #[allow(dead_code)]
        impl #inherent_generics #ident #type_generics #where_clause {
            #joint_names
            #frame_names
            #dof_const
            pub fn to_poe_tree #method_generics(&self) -> ::core::result::Result<sg::PoeTree<#scalar, #dof, #frames, #joints>, sg::TreeError> {
                ::core::unreachable!()
            }
        }
    }
}

/// `impl Dynamics<M>` for every `M` (or the known N) next to the errors of
/// a bad chain with `dynamics`, so that the user's calls type-check.
fn dynamics_stub(target: &Target, shape: &ChainShape) -> TokenStream {
    let ident = target.ident;
    let scalar = scalar_type(shape.scalar);
    let (generics, dof) = stub_generics(target, shape.dof);
    let (impl_generics, _, _) = generics.split_for_impl();
    let (_, type_generics, where_clause) = target.generics.split_for_impl();
    quote! {
        #[automatically_derived]
        impl #impl_generics sg::Dynamics<#dof> for #ident #type_generics #where_clause {
            fn inverse_dynamics(
                &self,
                _: &[#scalar; #dof],
                _: &[#scalar; #dof],
                _: &[#scalar; #dof],
                _: &sg::Vector3<#scalar>,
            ) -> sg::SMatrix<#scalar, #dof, 1> {
                ::core::unreachable!()
            }
            fn mass_matrix(&self, _: &[#scalar; #dof]) -> sg::SMatrix<#scalar, #dof, #dof> {
                ::core::unreachable!()
            }
            fn gravity_torques(
                &self,
                _: &[#scalar; #dof],
                _: &sg::Vector3<#scalar>,
            ) -> sg::SMatrix<#scalar, #dof, 1> {
                ::core::unreachable!()
            }
            fn bias_torques(
                &self,
                _: &[#scalar; #dof],
                _: &[#scalar; #dof],
                _: &sg::Vector3<#scalar>,
            ) -> sg::SMatrix<#scalar, #dof, 1> {
                ::core::unreachable!()
            }
            fn forward_dynamics(
                &self,
                _: &[#scalar; #dof],
                _: &[#scalar; #dof],
                _: &[#scalar; #dof],
                _: &sg::Vector3<#scalar>,
            ) -> ::core::result::Result<sg::SMatrix<#scalar, #dof, 1>, sg::DynamicsError> {
                ::core::unreachable!()
            }
        }
    }
}

/// The five inherent dynamics methods next to the errors of a bad tree with
/// `dynamics` (for the known N, else generic over it), so that the user's
/// calls type-check.
fn tree_dynamics_stub(target: &Target, shape: &TreeShape) -> TokenStream {
    let ident = target.ident;
    let scalar = scalar_type(shape.scalar);
    let (impl_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let private = quote!(::screwgen::__private);
    let (dof, generics) = match shape.joints {
        Some((dof, _)) => {
            let dof = Literal::usize_unsuffixed(dof);
            (quote!(#dof), quote!())
        }
        None => (
            quote!(__SCREWGEN_DOF),
            quote!(<const __SCREWGEN_DOF: usize>),
        ),
    };
    let vector = quote!(#private::SMatrix<#scalar, #dof, 1>);
    let theta = quote!(&[#scalar; #dof]);
    let gravity = quote!(&#private::Vector3<#scalar>);
    quote! {
        #[automatically_derived]
        #[allow(dead_code)]
        impl #impl_generics #ident #type_generics #where_clause {
            pub fn inverse_dynamics #generics(&self, _: #theta, _: #theta, _: #theta, _: #gravity) -> #vector {
                ::core::unreachable!()
            }
            pub fn mass_matrix #generics(&self, _: #theta) -> #private::SMatrix<#scalar, #dof, #dof> {
                ::core::unreachable!()
            }
            pub fn gravity_torques #generics(&self, _: #theta, _: #gravity) -> #vector {
                ::core::unreachable!()
            }
            pub fn bias_torques #generics(&self, _: #theta, _: #theta, _: #gravity) -> #vector {
                ::core::unreachable!()
            }
            pub fn forward_dynamics #generics(
                &self,
                _: #theta,
                _: #theta,
                _: #theta,
                _: #gravity,
            ) -> ::core::result::Result<#vector, #private::DynamicsError> {
                ::core::unreachable!()
            }
        }
    }
}

/// `impl Regressor<N, 10 N>` (or `Regressor<M, P>` for every M and P where
/// N is unknown) next to the errors of a bad chain with `dynamics`.
fn regressor_stub(target: &Target, shape: &ChainShape) -> TokenStream {
    let ident = target.ident;
    let scalar = scalar_type(shape.scalar);
    let (mut generics, dof) = stub_generics(target, shape.dof);
    let columns = match shape.dof {
        Some(count) => {
            let columns = proc_macro2::Literal::usize_unsuffixed(10 * count);
            quote!(#columns)
        }
        None => {
            generics
                .params
                .push(syn::parse_quote!(const __SCREWGEN_PARAMETERS: usize));
            quote!(__SCREWGEN_PARAMETERS)
        }
    };
    let (impl_generics, _, _) = generics.split_for_impl();
    let (_, type_generics, where_clause) = target.generics.split_for_impl();
    let private = quote!(::screwgen::__private);
    quote! {
        #[automatically_derived]
        impl #impl_generics #private::Regressor<#dof, #columns> for #ident #type_generics #where_clause {
            fn joint_torque_regressor(
                &self,
                _: &[#scalar; #dof],
                _: &[#scalar; #dof],
                _: &[#scalar; #dof],
                _: &#private::Vector3<#scalar>,
            ) -> #private::SMatrix<#scalar, #dof, #columns> {
                ::core::unreachable!()
            }
            fn inertial_parameters(&self) -> #private::SMatrix<#scalar, #columns, 1> {
                ::core::unreachable!()
            }
        }
    }
}
