//! The generated `impl Tree<N, F>` and inherent items of a kinematic tree.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use super::{
    bounds_method, constant_tokens, matrix_tokens, poe_joint_tokens, scalar_type, terms_tokens,
    vector_tokens, Target,
};
use crate::emit::{render_body, render_body_sin_cos_many, FunctionBody, Numbers, Signature};
use crate::model::{HomePose, ScalarType, Term, Tree};
use crate::symbolic::{Graph, TreeKinematics};

/// The four generated function bodies of a tree.
struct TreeFunctions {
    poses: FunctionBody,
    spatial: FunctionBody,
    /// The poses, then J^s: `frame_poses_and_spatial_jacobians`.
    poses_and_spatial: FunctionBody,
    body: FunctionBody,
    all: FunctionBody,
    /// `frame_poses_lanes` and `frame_spatial_jacobians_lanes` (`LaneTree`).
    poses_lanes: FunctionBody,
    spatial_lanes: FunctionBody,
}

impl TreeFunctions {
    fn of(tree: &Tree) -> Self {
        let mut graph = Graph::new();
        graph.fold_pythagorean();
        let kinematics = TreeKinematics::build(&mut graph, tree);
        let signature = Signature::of_tree(tree, &kinematics.mimic_angles);
        let poses = kinematics.pose_outputs();
        let spatial = kinematics.spatial_outputs();
        let body = kinematics.body_outputs();
        let poses_and_spatial = [poses.as_slice(), &spatial].concat();
        let all = [poses.as_slice(), &spatial, &body].concat();
        // An `f64` tree's bodies take every sine and cosine at once (in SIMD
        // lanes where the CPU has AVX2: `sg::one_configuration`).
        let render = |outputs: &[crate::symbolic::NodeId]| match tree.scalar {
            ScalarType::F64 => render_body_sin_cos_many(&graph, signature, outputs),
            ScalarType::F32 => render_body(&graph, signature, outputs, Numbers::Scalar),
        };
        let lanes = |outputs: &[crate::symbolic::NodeId]| {
            render_body(&graph, signature, outputs, Numbers::Lanes)
        };
        Self {
            poses: render(&poses),
            spatial: render(&spatial),
            poses_and_spatial: render(&poses_and_spatial),
            body: render(&body),
            all: render(&all),
            poses_lanes: lanes(&poses),
            spatial_lanes: lanes(&spatial),
        }
    }
}

/// `impl Tree<N, F>` and the inherent items (`JOINT_NAMES`, `FRAME_NAMES`,
/// `DOF`, `to_poe_tree`) for `target`, to be placed inside a
/// `const _: () = { .. };` block (screwgen's items through the alias `sg`).
pub fn tree_impl(target: &Target, tree: &Tree) -> TokenStream {
    let functions = TreeFunctions::of(tree);
    let ident = target.ident;
    let (impl_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let (n, f) = (tree.dof(), tree.frame_count());
    let dof = Literal::usize_unsuffixed(n);
    let frames = Literal::usize_unsuffixed(f);
    let scalar = scalar_type(tree.scalar);

    let pose = |outputs: &[TokenStream]| {
        let (rotation, translation) = outputs.split_at(9);
        quote! {
            sg::Se3::from_parts(
                sg::Matrix3::new(#(#rotation),*),
                sg::Vector3::new(#(#translation),*),
            )
        }
    };
    let poses =
        |outputs: &[TokenStream]| -> Vec<TokenStream> { outputs.chunks(12).map(pose).collect() };
    let jacobians = |outputs: &[TokenStream]| -> Vec<TokenStream> {
        outputs.chunks(6 * n).map(|c| matrix_tokens(6, c)).collect()
    };
    // An `f64` tree's Jacobians: every matrix zero first, then only the
    // columns that are not the constant 0 assigned (a frame's Jacobian is
    // zero in the columns of the joints off its path). Written entry by entry
    // the zero columns became 48-byte copies from the stack, which in the
    // AVX2 body read back overlapping 32-byte stores (store-forwarding
    // stalls: the Panda's eight links ran 2x slower than the scalar path).
    let is_zero = |output: &TokenStream| output.to_string() == "0.0";
    let jacobian_columns = |outputs: &[TokenStream], place: &dyn Fn(usize) -> TokenStream| {
        let mut assignments = Vec::new();
        for (k, matrix) in outputs.chunks(6 * n).enumerate() {
            let place = place(k);
            for (c, column) in matrix.chunks(6).enumerate() {
                if column.iter().all(is_zero) {
                    continue;
                }
                let c = Literal::usize_unsuffixed(c);
                assignments.push(quote!(#place.data.0[#c] = [#(#column),*];));
            }
        }
        assignments
    };
    let zero_jacobian = quote!(sg::SMatrix::<f64, 6, #dof>::zeros());
    let jacobian_array = |outputs: &[TokenStream]| -> TokenStream {
        let assignments = jacobian_columns(outputs, &|k| {
            let k = Literal::usize_unsuffixed(k);
            quote!(matrices[#k])
        });
        quote! {{
            let mut matrices = [#zero_jacobian; #frames];
            #(#assignments)*
            matrices
        }}
    };
    let poses_body = &functions.poses.statements;
    let poses_value = poses(&functions.poses.outputs);
    let spatial_body = &functions.spatial.statements;
    let spatial_value = jacobians(&functions.spatial.outputs);
    let both_body = &functions.poses_and_spatial.statements;
    let (both_poses, both_spatial) = functions.poses_and_spatial.outputs.split_at(12 * f);
    let (both_poses, both_spatial) = (poses(both_poses), jacobians(both_spatial));
    let body_body = &functions.body.statements;
    let body_value = jacobians(&functions.body.outputs);
    let all_body = &functions.all.statements;
    let (all_poses, all_jacobians) = functions.all.outputs.split_at(12 * f);
    let (all_spatial, all_body_jacobians) = all_jacobians.split_at(6 * n * f);
    let all_values = poses(all_poses)
        .into_iter()
        .zip(jacobians(all_spatial))
        .zip(jacobians(all_body_jacobians))
        .map(|((pose, spatial), body)| {
            quote! {
                sg::PoseAndJacobians {
                    pose: #pose,
                    spatial_jacobian: #spatial,
                    body_jacobian: #body,
                }
            }
        });
    // The `f64` bodies' outputs.
    let f64_spatial_value = jacobian_array(&functions.spatial.outputs);
    let f64_both_spatial = jacobian_array(functions.poses_and_spatial.outputs.split_at(12 * f).1);
    let f64_body_value = jacobian_array(&functions.body.outputs);
    let f64_all_value = {
        let poses = poses(all_poses).into_iter().enumerate().map(|(k, pose)| {
            let k = Literal::usize_unsuffixed(k);
            quote!(all[#k].pose = #pose;)
        });
        let spatial = jacobian_columns(all_spatial, &|k| {
            let k = Literal::usize_unsuffixed(k);
            quote!(all[#k].spatial_jacobian)
        });
        let body = jacobian_columns(all_body_jacobians, &|k| {
            let k = Literal::usize_unsuffixed(k);
            quote!(all[#k].body_jacobian)
        });
        quote! {{
            let mut all = [sg::PoseAndJacobians {
                pose: sg::Se3::identity(),
                spatial_jacobian: #zero_jacobian,
                body_jacobian: #zero_jacobian,
            }; #frames];
            #(#poses)*
            #(#spatial)*
            #(#body)*
            all
        }}
    };
    let limits = tree
        .independent_joints()
        .map(|(_, joint)| match &joint.joint.limits {
            Some([lower, upper]) => {
                let lower = terms_tokens(tree.scalar, &tree.parameters, lower);
                let upper = terms_tokens(tree.scalar, &tree.parameters, upper);
                quote!(::core::option::Option::Some([#lower, #upper]))
            }
            None => quote!(::core::option::Option::None),
        });
    let term = |term: &Term| terms_tokens(tree.scalar, &tree.parameters, term);
    let velocity_limits = bounds_method(
        "joint_velocity_limits",
        tree.scalar,
        velocity_bounds(tree)
            .into_iter()
            .map(|bounds| smallest(bounds, &term)),
    );
    let effort_limits = bounds_method(
        "joint_effort_limits",
        tree.scalar,
        tree.independent_joints()
            .map(|(_, joint)| joint.joint.effort_limit.as_ref().map(term)),
    );
    let poses_doc = format!(
        " g_k(θ) of every frame, generated: {}.",
        functions.poses.cost
    );
    let spatial_doc = format!(
        " J^s_k(θ) of every frame, generated: {}.",
        functions.spatial.cost
    );
    let both_doc = format!(
        " g_k(θ) and J^s_k(θ) of every frame together, generated: {}.",
        functions.poses_and_spatial.cost
    );
    let body_doc = format!(
        " J^b_k(θ) of every frame, generated: {}.",
        functions.body.cost
    );
    let all_doc = format!(
        " g_k, J^s_k and J^b_k of every frame together, generated: {}.",
        functions.all.cost
    );
    let impl_doc = format!(
        " Generated by screwgen from a product-of-exponentials tree of {} joints ({n} \
         independent) and {f} frames. Operation counts: frame_poses {}; \
         frame_spatial_jacobians {}; frame_poses_and_spatial_jacobians {}; \
         frame_body_jacobians {}; frame_kinematics {}.",
        tree.joints.len(),
        functions.poses.cost,
        functions.spatial.cost,
        functions.poses_and_spatial.cost,
        functions.body.cost,
        functions.all.cost
    );
    let impl_doc = match tree.scalar {
        ScalarType::F64 => format!(
            "{impl_doc} With screwgen's `simd` and `std` features, on an x86 CPU with AVX2 \
             and FMA, every method computes the sines and cosines of all the joints in \
             SIMD lanes, four at a time (within a few ulp of the scalar kernel's; the \
             arithmetic is the same), and the scalar path elsewhere."
        ),
        ScalarType::F32 => impl_doc,
    };
    let inherent = inherent_items(target, tree);
    let poses_lanes_body = &functions.poses_lanes.statements;
    let poses_lanes_value = functions.poses_lanes.outputs.chunks(12).map(|outputs| {
        let (rotation, translation) = outputs.split_at(9);
        quote! {
            sg::LanePose {
                rotation: sg::Matrix3::new(#(#rotation),*),
                translation: sg::Vector3::new(#(#translation),*),
            }
        }
    });
    let spatial_lanes_body = &functions.spatial_lanes.statements;
    let spatial_lanes_value = jacobians(&functions.spatial_lanes.outputs);
    // Kept only when screwgen has `simd`; `inline(always)` so that each
    // batch kernel compiles them for its own instructions (AVX2, AVX-512).
    let lanes = quote! {
        sg::simd_lanes! {
            #[allow(clippy::approx_constant, clippy::excessive_precision)]
            #[automatically_derived]
            impl #impl_generics sg::LaneTree<#dof, #frames> for #ident #type_generics #where_clause {
                #[inline(always)]
                fn frame_poses_lanes<T: sg::SimdReal>(&self, theta: &[T; #dof]) -> [sg::LanePose<T>; #frames] {
                    #poses_lanes_body
                    [#(#poses_lanes_value),*]
                }

                #[inline(always)]
                fn frame_spatial_jacobians_lanes<T: sg::SimdReal>(&self, theta: &[T; #dof]) -> [sg::SMatrix<T, 6, #dof>; #frames] {
                    #spatial_lanes_body
                    [#(#spatial_lanes_value),*]
                }
            }
        }
    };
    let limits_method = quote! {
        #[inline]
        fn joint_limits(&self) -> [::core::option::Option<[#scalar; 2]>; #dof] {
            [#(#limits),*]
        }

        #velocity_limits

        #effort_limits
    };
    let poses_type = quote!([sg::Se3<#scalar>; #frames]);
    let jacobians_type = quote!([sg::SMatrix<#scalar, 6, #dof>; #frames]);
    let both_type = quote!((#poses_type, #jacobians_type));
    let all_type = quote!([sg::PoseAndJacobians<#scalar, #dof>; #frames]);
    let tree_impl = match tree.scalar {
        // The bodies once, generic over the sines and cosines
        // (`sg::one_configuration::TreeBodies`); the `Tree` methods dispatch
        // to the lane path or the scalar one.
        ScalarType::F64 => quote! {
            #[doc(hidden)]
            #[allow(clippy::approx_constant, clippy::excessive_precision)]
            #[automatically_derived]
            impl #impl_generics sg::one_configuration::TreeBodies<#dof, #frames> for #ident #type_generics #where_clause {
                #[inline(always)]
                fn poses_body<Trig: sg::SinCosMany>(&self, theta: &[f64; #dof]) -> #poses_type {
                    #poses_body
                    [#(#poses_value),*]
                }

                #[inline(always)]
                fn spatial_body<Trig: sg::SinCosMany>(&self, theta: &[f64; #dof]) -> #jacobians_type {
                    #spatial_body
                    #f64_spatial_value
                }

                #[inline(always)]
                fn poses_and_spatial_body<Trig: sg::SinCosMany>(&self, theta: &[f64; #dof]) -> #both_type {
                    #both_body
                    ([#(#both_poses),*], #f64_both_spatial)
                }

                #[inline(always)]
                fn body_jacobians_body<Trig: sg::SinCosMany>(&self, theta: &[f64; #dof]) -> #jacobians_type {
                    #body_body
                    #f64_body_value
                }

                #[inline(always)]
                fn kinematics_body<Trig: sg::SinCosMany>(&self, theta: &[f64; #dof]) -> #all_type {
                    #all_body
                    #f64_all_value
                }
            }

            #[doc = #impl_doc]
            #[allow(clippy::approx_constant, clippy::excessive_precision)]
            #[automatically_derived]
            impl #impl_generics sg::Tree<#dof, #frames> for #ident #type_generics #where_clause {
                type Scalar = f64;

                #[doc = #poses_doc]
                #[inline]
                fn frame_poses(&self, theta: &[f64; #dof]) -> #poses_type {
                    sg::one_configuration::frame_poses(self, theta)
                }

                #[doc = #spatial_doc]
                #[inline]
                fn frame_spatial_jacobians(&self, theta: &[f64; #dof]) -> #jacobians_type {
                    sg::one_configuration::frame_spatial_jacobians(self, theta)
                }

                #[doc = #both_doc]
                #[inline]
                fn frame_poses_and_spatial_jacobians(&self, theta: &[f64; #dof]) -> #both_type {
                    sg::one_configuration::frame_poses_and_spatial_jacobians(self, theta)
                }

                #[doc = #body_doc]
                #[inline]
                fn frame_body_jacobians(&self, theta: &[f64; #dof]) -> #jacobians_type {
                    sg::one_configuration::frame_body_jacobians(self, theta)
                }

                #[doc = #all_doc]
                #[inline]
                fn frame_kinematics(&self, theta: &[f64; #dof]) -> #all_type {
                    sg::one_configuration::frame_kinematics(self, theta)
                }

                #limits_method
            }
        },
        ScalarType::F32 => quote! {
            #[doc = #impl_doc]
            #[allow(clippy::approx_constant, clippy::excessive_precision)]
            #[automatically_derived]
            impl #impl_generics sg::Tree<#dof, #frames> for #ident #type_generics #where_clause {
                type Scalar = #scalar;

                #[doc = #poses_doc]
                #[inline]
                fn frame_poses(&self, theta: &[#scalar; #dof]) -> #poses_type {
                    #poses_body
                    [#(#poses_value),*]
                }

                #[doc = #spatial_doc]
                #[inline]
                fn frame_spatial_jacobians(&self, theta: &[#scalar; #dof]) -> #jacobians_type {
                    #spatial_body
                    [#(#spatial_value),*]
                }

                #[doc = #both_doc]
                #[inline]
                fn frame_poses_and_spatial_jacobians(&self, theta: &[#scalar; #dof]) -> #both_type {
                    #both_body
                    ([#(#both_poses),*], [#(#both_spatial),*])
                }

                #[doc = #body_doc]
                #[inline]
                fn frame_body_jacobians(&self, theta: &[#scalar; #dof]) -> #jacobians_type {
                    #body_body
                    [#(#body_value),*]
                }

                #[doc = #all_doc]
                #[inline]
                fn frame_kinematics(&self, theta: &[#scalar; #dof]) -> #all_type {
                    #all_body
                    [#(#all_values),*]
                }

                #limits_method
            }
        },
    };
    quote! {
        use ::screwgen::__private as sg;

        #inherent

        #tree_impl

        #lanes
    }
}

/// The bounds on each entry of θ̇, as `PoeTree::joint_velocity_limits`
/// folds them: an independent joint's own velocity limit, and each of its
/// mimics' over |multiplier| (θ̇_mimic = multiplier · θ̇_master; a mimic
/// that never moves bounds nothing).
fn velocity_bounds(tree: &Tree) -> Vec<Vec<Term>> {
    let mut bounds = vec![Vec::new(); tree.dof()];
    for (joint, coordinate) in tree.joints.iter().zip(tree.coordinates()) {
        let Some(limit) = &joint.joint.velocity_limit else {
            continue;
        };
        let bound = match &joint.mimic {
            None => limit.clone(),
            Some(coupling) if coupling.multiplier == 0.0 => continue,
            Some(coupling) if coupling.multiplier.abs() == 1.0 => limit.clone(),
            Some(coupling) => Term::Div(
                Box::new(limit.clone()),
                Box::new(Term::Const(coupling.multiplier.abs())),
            ),
        };
        bounds[coordinate].push(bound);
    }
    bounds
}

/// The smallest of `bounds`, `None` if there is none: the constant ones
/// folded into one number, the others (struct fields) compared at run time
/// with `min`, field first (`self.v_max.min(0.5)`).
fn smallest(bounds: Vec<Term>, term: &dyn Fn(&Term) -> TokenStream) -> Option<TokenStream> {
    let (constants, fields): (Vec<Term>, Vec<Term>) =
        bounds.into_iter().partition(|b| b.constant().is_some());
    let constant = (constants.iter())
        .filter_map(Term::constant)
        .reduce(f64::min)
        .map(Term::Const);
    let mut operands = fields.into_iter().chain(constant).peekable();
    let first = operands.next()?;
    let tokens = term(&first);
    let first = match first {
        Term::Parameter(_) | Term::Const(_) => tokens,
        _ if operands.peek().is_none() => tokens,
        _ => quote!((#tokens)),
    };
    Some(operands.fold(first, |smallest, bound| {
        let bound = term(&bound);
        quote!(#smallest.min(#bound))
    }))
}

/// `JOINT_NAMES`, `FRAME_NAMES`, `DOF` and `to_poe_tree`.
fn inherent_items(target: &Target, tree: &Tree) -> TokenStream {
    let ident = target.ident;
    let (impl_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let (n, f, j) = (tree.dof(), tree.frame_count(), tree.joints.len());
    let dof = Literal::usize_unsuffixed(n);
    let frames = Literal::usize_unsuffixed(f);
    let joints = Literal::usize_unsuffixed(j);
    let scalar = scalar_type(tree.scalar);
    let names = tree
        .independent_joints()
        .map(|(index, joint)| match &joint.joint.name {
            Some(name) => name.clone(),
            None => format!("joint_{}", index + 1),
        });
    let frame_names = tree.frames.iter().map(|frame| frame.name.as_str());
    let index = |parent: Option<usize>| match parent {
        Some(p) => {
            let p = Literal::usize_unsuffixed(p);
            quote!(::core::option::Option::Some(#p))
        }
        None => quote!(::core::option::Option::None),
    };
    let tree_joints = tree.joints.iter().map(|joint| {
        let motion = poe_joint_tokens(tree.scalar, &tree.parameters, &joint.joint);
        let parent = index(joint.parent);
        let base = quote!(sg::TreeJoint::new(#motion, #parent));
        match &joint.mimic {
            Some(coupling) => {
                let master = Literal::usize_unsuffixed(coupling.master);
                let multiplier = constant_tokens(tree.scalar, coupling.multiplier);
                let offset = constant_tokens(tree.scalar, coupling.offset);
                quote!(#base.mimicking(sg::Mimic::new(#master, #multiplier, #offset)))
            }
            None => base,
        }
    });
    let home_pose = |home: &HomePose| {
        let rotation = home
            .rotation
            .iter()
            .flatten()
            .map(|&x| constant_tokens(tree.scalar, x));
        let translation = vector_tokens(tree.scalar, &tree.parameters, &home.translation);
        quote!(sg::Se3::from_parts(sg::Matrix3::new(#(#rotation),*), #translation))
    };
    let tree_frames = tree.frames.iter().map(|frame| {
        let parent = index(frame.parent);
        let pose = home_pose(&frame.home_pose);
        quote!(sg::TreeFrame::new(#parent, #pose))
    });
    quote! {
        // The numbers are the user's, as written: not ours to round.
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        impl #impl_generics #ident #type_generics #where_clause {
            /// The independent joints' names, in the order of θ: depth-first
            /// from the base, children in the order the description writes them
            /// (mimic joints have no entry).
            pub const JOINT_NAMES: [&'static str; #dof] = [#(#names),*];

            /// The frames' names, in the order of the frames.
            pub const FRAME_NAMES: [&'static str; #frames] = [#(#frame_names),*];

            /// The number of independent joints, N.
            pub const DOF: usize = #dof;

            /// The same tree as the run-time evaluator ([`screwgen::PoeTree`]):
            /// every joint (mimic joints too, with their couplings), parents
            /// first, and every frame.
            ///
            /// # Errors
            /// When a parameter makes the tree invalid (a non-finite length, say).
            pub fn to_poe_tree(&self) -> ::core::result::Result<sg::PoeTree<#scalar, #dof, #frames, #joints>, sg::TreeError> {
                sg::PoeTree::new([#(#tree_joints),*], [#(#tree_frames),*])
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::{chain_from_text, tree_from_text, Format};
    use crate::validate::Settings;

    const G1: &str = include_str!("../../../robots/urdf/g1_29dof.urdf");
    const FRAMES: [&str; 5] = [
        "left_rubber_hand",
        "right_rubber_hand",
        "left_ankle_roll_link",
        "right_ankle_roll_link",
        "head_link",
    ];

    #[test]
    fn the_smallest_bound_folds_constants_and_compares_fields_at_run_time() {
        let parameters = [crate::model::Parameter {
            name: "v_max".to_string(),
        }];
        let term = |term: &Term| terms_tokens(crate::model::ScalarType::F64, &parameters, term);
        let render = |bounds: Vec<Term>| smallest(bounds, &term).map(|t| t.to_string());
        assert_eq!(render(vec![]), None);
        let half = Term::Div(Box::new(Term::Const(2.4)), Box::new(Term::Const(2.0)));
        assert_eq!(
            render(vec![Term::Const(1.5), half.clone()]).as_deref(),
            Some("1.2")
        );
        assert_eq!(
            render(vec![Term::Const(1.5), Term::Parameter(0), half]).as_deref(),
            Some("self . v_max . min (1.2)")
        );
        let scaled = Term::Div(Box::new(Term::Parameter(0)), Box::new(Term::Const(4.0)));
        assert_eq!(
            render(vec![scaled.clone()]).as_deref(),
            Some("self . v_max / 4.0")
        );
        assert_eq!(
            render(vec![scaled, Term::Const(0.5)]).as_deref(),
            Some("(self . v_max / 4.0) . min (0.5)")
        );
    }

    #[test]
    fn the_frames_share_the_trunk() {
        let tree = tree_from_text(G1, "pelvis", &FRAMES, Settings::default()).unwrap();
        let functions = TreeFunctions::of(&tree);
        // Each frame alone, as a serial chain: what five derives would cost.
        let mut serial = crate::symbolic::OpCount::default();
        for frame in FRAMES {
            let format = Format::Urdf {
                base: "pelvis".to_string(),
                tip: frame.to_string(),
            };
            let chain = chain_from_text(G1, &format, Settings::default()).unwrap();
            let one = crate::expand::Functions::of(&chain);
            serial.multiplications += one.all.cost.multiplications;
            serial.additions += one.all.cost.additions;
            serial.sin_cos += one.all.cost.sin_cos;
        }
        println!("G1 tree: poses {}", functions.poses.cost);
        println!("G1 tree: J^s {}", functions.spatial.cost);
        println!("G1 tree: all {}", functions.all.cost);
        println!("G1 five serial chains: all {serial}");
        // One sin_cos per joint: the waist's three are not computed twice.
        assert_eq!(functions.all.cost.sin_cos, 29);
        assert_eq!(serial.sin_cos, 29 + 2 * 3);
        assert!(functions.all.cost.flops() < serial.flops());
    }
}
