//! What is emitted next to the errors of a bad chain: impls of `Chain<M>`
//! and `LaneChain<M>` for every `M` and the inherent items (`DOF`, `JOINT_NAMES`,
//! `to_poe_chain`), so that the user's own uses of the struct still
//! type-check and the only errors shown are the real ones. For a bad tree
//! (`frames = [..]`), `Tree<N, F>` and its inherent items (`DOF`,
//! `JOINT_NAMES`, `FRAME_NAMES`, `to_poe_tree`) in the same way.

use std::path::Path;

use proc_macro2::{Literal, TokenStream};
use quote::quote;
use syn::DeriveInput;

use crate::ctxt::Ctxt;
use crate::expand::{scalar_type, Target};
use crate::model::ScalarType;
use crate::source::Format;
use crate::validate::FileSource;
use crate::{description, parse, source, urdf, validate};

/// What the stub can know of a chain that failed: its scalar, and its
/// number of joints if the joints could be counted (the attribute's joint
/// list, or the file's joints once it parsed).
struct Shape {
    scalar: ScalarType,
    dof: Option<usize>,
}

/// The errors and the stub items.
pub fn with_errors(
    input: &DeriveInput,
    manifest_dir: &Path,
    target: Option<&Target>,
    errors: Vec<syn::Error>,
) -> TokenStream {
    let errors = errors.into_iter().map(|error| error.to_compile_error());
    let stub = target.map(|target| {
        if let Some(shape) = tree_shape(input, manifest_dir) {
            return tree_stub(target, &shape);
        }
        let shape = shape(input, manifest_dir);
        let chain = stub_impl(target, &shape);
        let inherent = stub_inherent_items(target, &shape);
        let raw = parse::parse_chain(&Ctxt::new(), &input.attrs);
        let analytic_ik = crate::analytic_ik::stub(&raw, target, shape.scalar, shape.dof);
        let dynamics = raw
            .dynamics
            .is_some()
            .then(|| crate::expand::dynamics_stub(target, scalar_type(shape.scalar), shape.dof));
        quote!(#chain #inherent #analytic_ik #dynamics)
    });
    quote! {
        #(#errors)*
        #stub
    }
}

/// The shape, found again on a scratch context (its errors were reported).
fn shape(input: &DeriveInput, manifest_dir: &Path) -> Shape {
    let ctxt = Ctxt::new();
    let raw = parse::parse_chain(&ctxt, &input.attrs);
    let scalar = validate::settings(&ctxt, &raw).scalar;
    let dof = if raw.is_from_file() {
        file_dof(&ctxt, &raw, manifest_dir)
    } else {
        (!raw.has_unknown_items).then_some(raw.joints.len())
    };
    Shape { scalar, dof }
}

/// The joints of the file's chain, if the file reads and parses.
fn file_dof(ctxt: &Ctxt, raw: &parse::RawChain, manifest_dir: &Path) -> Option<usize> {
    let (path, format) = match validate::check_file_source(ctxt, raw)? {
        FileSource::Urdf {
            path,
            base: Some(base),
            tip: Some(tip),
            frames: None,
        } => (
            path,
            Format::Urdf {
                base: base.value(),
                tip: tip.value(),
            },
        ),
        FileSource::Urdf { .. } => return None,
        FileSource::Toml { path } => (path, Format::Toml),
    };
    let file = source::read(Path::new(&path.value()), manifest_dir).ok()?;
    let description = match format {
        Format::Urdf { base, tip } => urdf::from_urdf(&file.text, &base, &tip).ok()?,
        Format::Toml => description::from_toml(&file.text).ok()?,
    };
    Some(description.joints.len())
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

/// `Chain<N>` and `LaneChain<N>` for the known N, else for every N (so
/// that calls type-check whatever array they pass).
fn stub_impl(target: &Target, shape: &Shape) -> TokenStream {
    let ident = target.ident;
    let (generics, dof) = stub_generics(target, shape.dof);
    let (impl_generics, _, _) = generics.split_for_impl();
    let (_, type_generics, where_clause) = target.generics.split_for_impl();
    let private = quote!(::screwgen::__private);
    let scalar = scalar_type(shape.scalar);
    quote! {
        #[automatically_derived]
        impl #impl_generics #private::Chain<#dof> for #ident #type_generics #where_clause {
            type Scalar = #scalar;
            fn forward_kinematics(&self, _: &[#scalar; #dof]) -> #private::Se3<#scalar> {
                ::core::unreachable!()
            }
            fn spatial_jacobian(&self, _: &[#scalar; #dof]) -> #private::SMatrix<#scalar, 6, #dof> {
                ::core::unreachable!()
            }
            fn body_jacobian(&self, _: &[#scalar; #dof]) -> #private::SMatrix<#scalar, 6, #dof> {
                ::core::unreachable!()
            }
        }

        #private::simd_lanes! {
            #[automatically_derived]
            impl #impl_generics #private::LaneChain<#dof> for #ident #type_generics #where_clause {
                fn forward_kinematics_lanes<T: #private::SimdReal>(&self, _: &[T; #dof]) -> #private::LanePose<T> {
                    ::core::unreachable!()
                }
                fn spatial_jacobian_lanes<T: #private::SimdReal>(&self, _: &[T; #dof]) -> #private::SMatrix<T, 6, #dof> {
                    ::core::unreachable!()
                }
                fn body_jacobian_lanes<T: #private::SimdReal>(&self, _: &[T; #dof]) -> #private::SMatrix<T, 6, #dof> {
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
fn stub_inherent_items(target: &Target, shape: &Shape) -> TokenStream {
    let ident = target.ident;
    let (impl_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let private = quote!(::screwgen::__private);
    let scalar = scalar_type(shape.scalar);
    let result = |dof: &TokenStream| quote!(::core::result::Result<#private::PoeChain<#scalar, #dof>, #private::ChainError>);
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

/// What the stub can know of a tree that failed: its scalar, its frames'
/// names if `frames` is an array of strings, and its joint counts (N and
/// all joints) if the file's tree could be read.
struct TreeShape {
    scalar: ScalarType,
    frames: Option<Vec<String>>,
    joints: Option<(usize, usize)>,
}

/// The shape of a tree, if the attribute describes one (`frames = [..]`).
fn tree_shape(input: &DeriveInput, manifest_dir: &Path) -> Option<TreeShape> {
    let ctxt = Ctxt::new();
    let raw = parse::parse_chain(&ctxt, &input.attrs);
    if !raw.tree_frames.is_empty() && !raw.is_from_file() {
        // A tree in the attribute: its joints and frames can be counted.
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
        return Some(TreeShape {
            scalar: validate::settings(&ctxt, &raw).scalar,
            frames: Some(names),
            joints,
        });
    }
    if source::names_a_toml_tree(&raw, manifest_dir) {
        let text = (|| {
            let FileSource::Toml { path } = validate::check_file_source(&ctxt, &raw)? else {
                return None;
            };
            Some(
                source::read(Path::new(&path.value()), manifest_dir)
                    .ok()?
                    .text,
            )
        })();
        let frames = text.as_deref().and_then(description::toml_frame_names);
        let tree = text.and_then(|text| description::tree_from_toml(&text).ok());
        let joints = tree.map(|tree| {
            let independent = tree.joints.iter().filter(|j| j.mimic.is_none()).count();
            (independent, tree.joints.len())
        });
        return Some(TreeShape {
            scalar: validate::settings(&ctxt, &raw).scalar,
            frames,
            joints,
        });
    }
    let frames_value = &raw.frames.as_ref()?.value;
    let scalar = validate::settings(&ctxt, &raw).scalar;
    let frames = match frames_value {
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
    };
    let joints = (|| {
        let FileSource::Urdf {
            path,
            base: Some(base),
            frames: Some(frames),
            ..
        } = validate::check_file_source(&ctxt, &raw)?
        else {
            return None;
        };
        let file = source::read(Path::new(&path.value()), manifest_dir).ok()?;
        let names: Vec<String> = frames.iter().map(|f| f.value()).collect();
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        let tree = urdf::from_urdf_tree(&file.text, &base.value(), &names).ok()?;
        let independent = tree.joints.iter().filter(|j| j.mimic.is_none()).count();
        Some((independent, tree.joints.len()))
    })();
    Some(TreeShape {
        scalar,
        frames,
        joints,
    })
}

/// `Tree<N, F>` and the inherent items of a tree, with the counts known,
/// else generic over them (so that calls type-check whatever they pass).
fn tree_stub(target: &Target, shape: &TreeShape) -> TokenStream {
    let ident = target.ident;
    let private = quote!(::screwgen::__private);
    let scalar = scalar_type(shape.scalar);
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
    let (inherent_generics, _, _) = target.generics.split_for_impl();
    let tree_impl = quote! {
        #[automatically_derived]
        impl #impl_generics #private::Tree<#dof, #frames> for #ident #type_generics #where_clause {
            type Scalar = #scalar;
            fn frame_poses(&self, _: &[#scalar; #dof]) -> [#private::Se3<#scalar>; #frames] {
                ::core::unreachable!()
            }
            fn frame_spatial_jacobians(&self, _: &[#scalar; #dof]) -> [#private::SMatrix<#scalar, 6, #dof>; #frames] {
                ::core::unreachable!()
            }
            fn frame_body_jacobians(&self, _: &[#scalar; #dof]) -> [#private::SMatrix<#scalar, 6, #dof>; #frames] {
                ::core::unreachable!()
            }
        }

        #private::simd_lanes! {
            #[automatically_derived]
            impl #impl_generics #private::LaneTree<#dof, #frames> for #ident #type_generics #where_clause {
                fn frame_poses_lanes<T: #private::SimdReal>(&self, _: &[T; #dof]) -> [#private::LanePose<T>; #frames] {
                    ::core::unreachable!()
                }
                fn frame_spatial_jacobians_lanes<T: #private::SimdReal>(&self, _: &[T; #dof]) -> [#private::SMatrix<T, 6, #dof>; #frames] {
                    ::core::unreachable!()
                }
            }
        }
    };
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
        #tree_impl

        #[automatically_derived]
        #[allow(dead_code)]
        impl #inherent_generics #ident #type_generics #where_clause {
            #joint_names
            #frame_names
            #dof_const
            pub fn to_poe_tree #method_generics(&self) -> ::core::result::Result<#private::PoeTree<#scalar, #dof, #frames, #joints>, #private::TreeError> {
                ::core::unreachable!()
            }
        }
    }
}
