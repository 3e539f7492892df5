//! The generated `impl Tree<N, F>` and inherent items of a kinematic tree.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use super::{
    constant_tokens, limit_methods_of, matrix_tokens, poe_joint_tokens, pose_tokens, scalar_type,
    terms_tokens, vector_tokens, Target,
};
use crate::emit::{
    render_body, storing_body_sin_cos_many, storing_lane_body, FunctionBody, Numbers, Places,
    Signature,
};
use crate::model::{HomePose, ScalarType, Term, Tree};
use crate::symbolic::{Graph, NodeId, TreeKinematics};

/// The four generated function bodies of a tree.
struct TreeFunctions {
    poses: FunctionBody,
    spatial: FunctionBody,
    /// The poses, then J^s: `frame_poses_and_spatial_jacobians`.
    poses_and_spatial: FunctionBody,
    body: FunctionBody,
    all: FunctionBody,
    /// The stores of what `poses_and_spatial` and `all` leave as they
    /// start (an `f64` tree's; none for an `f32` tree's), through raw
    /// pointers: `start_statements`.
    poses_and_spatial_start: Start,
    all_start: Start,
    /// `frame_poses_lanes` and `frame_spatial_jacobians_lanes` (`LaneTree`).
    poses_lanes: FunctionBody,
    spatial_lanes: FunctionBody,
    /// `frame_poses_lanes_each`: each pose handed to the writer `poses` as
    /// soon as it is computed.
    poses_each_lanes: FunctionBody,
    /// `frame_spatial_jacobian_columns_lanes`: each distinct column of J^s
    /// over every frame handed to the writer `columns` as soon as it is
    /// computed, and the zero ones.
    spatial_columns_lanes: (FunctionBody, Vec<LaneColumn>),
    /// `frame_poses_and_spatial_jacobian_columns_lanes`: the two above in
    /// one body, both handed to the one writer `out`.
    poses_and_columns_lanes: FunctionBody,
}

impl TreeFunctions {
    fn of(tree: &Tree) -> Self {
        let mut graph = Graph::new();
        graph.fold_pythagorean();
        let kinematics = TreeKinematics::build(&mut graph, tree);
        let signature = Signature::of_tree(tree, &kinematics.mimic_angles);
        let poses = kinematics.pose_outputs();
        let spatial = kinematics.spatial_outputs();
        // J^b's columns split between Ad⁻¹_{g_k} J^s_k and the route from
        // the frame back where that costs least, alone and beside the poses
        // and J^s.
        let body = kinematics.cheapest_body(&mut graph, &[]);
        let poses_and_spatial = [poses.as_slice(), &spatial].concat();
        let all_body = kinematics.cheapest_body(&mut graph, &poses_and_spatial);
        // An `f64` tree's bodies take every sine and cosine at once (in SIMD
        // lanes where the CPU has AVX2: `sg::one_configuration`) and store
        // each output into the value they return as soon as it is computed.
        let render = |runs: &[(&[NodeId], Run)]| match tree.scalar {
            ScalarType::F64 => laid_out(tree, runs, |outputs, _, places| {
                storing_body_sin_cos_many(&graph, signature, outputs, places)
            }),
            ScalarType::F32 => {
                let outputs: Vec<NodeId> =
                    runs.iter().flat_map(|&(o, _)| o.iter().copied()).collect();
                render_body(&graph, signature, &outputs, Numbers::Scalar)
            }
        };
        let start = |runs: &[(&[NodeId], Run)]| match tree.scalar {
            ScalarType::F64 => laid_out(tree, runs, |outputs, layout, places| {
                start_statements(&graph, outputs, layout, places)
            }),
            ScalarType::F32 => Start::default(),
        };
        let lanes = |outputs: &[NodeId]| render_body(&graph, signature, outputs, Numbers::Lanes);
        let (pose, jacobian) = (Run::Poses, Run::Jacobians);
        Self {
            poses_and_spatial_start: start(&[
                (&poses, pose("poses")),
                (&spatial, jacobian("jacobians")),
            ]),
            all_start: start(&[
                (&poses, pose("all[k].pose")),
                (&spatial, jacobian("all[k].spatial_jacobian")),
                (&all_body, jacobian("all[k].body_jacobian")),
            ]),
            poses: render(&[(&poses, pose("poses"))]),
            spatial: render(&[(&spatial, jacobian("jacobians"))]),
            poses_and_spatial: render(&[
                (&poses, pose("poses")),
                (&spatial, jacobian("jacobians")),
            ]),
            body: render(&[(&body, jacobian("jacobians"))]),
            all: render(&[
                (&poses, pose("all[k].pose")),
                (&spatial, jacobian("all[k].spatial_jacobian")),
                (&all_body, jacobian("all[k].body_jacobian")),
            ]),
            poses_lanes: lanes(&poses),
            spatial_lanes: lanes(&spatial),
            poses_each_lanes: poses_each_lanes(&graph, signature, &poses),
            spatial_columns_lanes: spatial_columns_lanes(&graph, signature, &spatial, tree.dof()),
            poses_and_columns_lanes: poses_and_columns_lanes(
                &graph,
                signature,
                &poses,
                &spatial,
                tree.dof(),
            ),
        }
    }
}

/// A run of an `f64` body's outputs: every frame's pose (12 outputs each,
/// the rotation by rows, then the translation) or every frame's Jacobian
/// (6 N each, by columns), frame k's stored under the path given: an array
/// (`poses` for `poses[k]`) or, with `[k]`, a field of an array's element
/// (`all[k].pose`).
#[derive(Clone, Copy)]
enum Run {
    Poses(&'static str),
    Jacobians(&'static str),
}

/// `emit` given the outputs of `runs` one after the other, where each goes
/// (`Layout`) and the storing body's `Places` for it.
fn laid_out<R>(
    tree: &Tree,
    runs: &[(&[NodeId], Run)],
    emit: impl FnOnce(&[NodeId], &Layout, Places) -> R,
) -> R {
    let outputs: Vec<NodeId> = (runs.iter())
        .flat_map(|&(outputs, _)| outputs.iter().copied())
        .collect();
    let runs: Vec<Run> = runs.iter().map(|&(_, run)| run).collect();
    let layout = Layout {
        dof: tree.dof(),
        frames: tree.frame_count(),
        runs: &runs,
    };
    let places = Places {
        group: &|k| layout.group(k),
        store: &|group, values| layout.store(group, values),
        initial: &|k| layout.initial(k),
    };
    emit(&outputs, &layout, places)
}

/// Where each output of an `f64` body goes: the outputs are `runs` one
/// after the other, stored a pose or a Jacobian's column at a time, and
/// each place starts as what the body's caller gives (poses the identity,
/// Jacobians zeros).
struct Layout<'a> {
    dof: usize,
    frames: usize,
    runs: &'a [Run],
}

impl Layout<'_> {
    /// The run of output `index`, its frame and its entry in the frame's
    /// pose or Jacobian.
    fn locate(&self, index: usize) -> (Run, usize, usize) {
        let mut start = 0;
        for &run in self.runs {
            let size = match run {
                Run::Poses(_) => 12,
                Run::Jacobians(_) => 6 * self.dof,
            };
            if index < start + size * self.frames {
                let offset = index - start;
                return (run, offset / size, offset % size);
            }
            start += size * self.frames;
        }
        unreachable!("output {index} is past the layout's runs")
    }

    /// The group of output `index`, by its first output: its frame's pose,
    /// or its column of a Jacobian.
    fn group(&self, index: usize) -> usize {
        match self.locate(index) {
            (Run::Poses(_), _, entry) => index - entry,
            (Run::Jacobians(_), _, entry) => index - entry % 6,
        }
    }

    /// The statement that stores the group starting at output `first`:
    /// `poses[2] = sg::Se3::from_parts(..);`,
    /// `all[2].body_jacobian.data.0[5] = [..];`.
    fn store(&self, first: usize, values: &[TokenStream]) -> TokenStream {
        let (run, frame, entry) = self.locate(first);
        let (Run::Poses(path) | Run::Jacobians(path)) = run;
        let frame = match path.contains("[k]") {
            true => path.replace("[k]", &format!("[{frame}]")),
            false => format!("{path}[{frame}]"),
        };
        let frame: TokenStream = frame.parse().expect("a place is Rust");
        match run {
            Run::Poses(_) => {
                let pose = pose_tokens(values);
                quote!(#frame = #pose;)
            }
            Run::Jacobians(_) => {
                let column = Literal::usize_unsuffixed(entry / 6);
                quote!(#frame.data.0[#column] = [#(#values),*];)
            }
        }
    }

    /// 1 on a pose's rotation diagonal, 0 elsewhere.
    fn initial(&self, index: usize) -> f64 {
        match self.locate(index) {
            (Run::Poses(_), _, 0 | 4 | 8) => 1.0,
            _ => 0.0,
        }
    }
}

/// The stores of the groups (poses, Jacobian columns) that a storing body
/// with `layout` leaves because they are their start (identity poses, zero
/// columns: `Places::initial`), written through raw pointers (`(*poses)[3]`,
/// `(*all)[1].body_jacobian`) so that they may start a value that holds
/// nothing yet: with the body they write every entry once. A frame's zero
/// columns are one loop over their indices.
fn start_statements(graph: &Graph, outputs: &[NodeId], layout: &Layout, places: Places) -> Start {
    let mut written: Vec<&'static str> = Vec::new();
    let mut place = |run: Run, frame: usize| -> TokenStream {
        let (Run::Poses(path) | Run::Jacobians(path)) = run;
        let (array, place) = match path.split_once("[k]") {
            Some((array, field)) => (array, format!("(*{array})[{frame}]{field}")),
            None => (path, format!("(*{path})[{frame}]")),
        };
        if !written.contains(&array) {
            written.push(array);
        }
        place.parse().expect("a place is Rust")
    };
    // Each pose, and each frame's zero columns, in the order of the outputs.
    let mut statements = TokenStream::new();
    // Each frame's zero columns: (its run's path and frame, its place, the columns).
    let mut columns: Vec<((&str, usize), TokenStream, Vec<usize>)> = Vec::new();
    for (first, _, left) in places.groups(graph, outputs) {
        if !left {
            continue;
        }
        match layout.locate(first) {
            (run @ Run::Poses(_), frame, _) => {
                let pose = place(run, frame);
                statements.extend(quote!(#pose = sg::Se3::identity();));
            }
            (run @ Run::Jacobians(path), frame, entry) => match columns.last_mut() {
                Some((key, _, indices)) if *key == (path, frame) => indices.push(entry / 6),
                _ => columns.push(((path, frame), place(run, frame), vec![entry / 6])),
            },
        }
    }
    for (_, jacobian, indices) in columns {
        let indices: Vec<Literal> = indices.into_iter().map(Literal::usize_unsuffixed).collect();
        statements.extend(match indices.as_slice() {
            [index] => quote!(#jacobian.data.0[#index] = [0.0; 6];),
            _ => quote! {
                for i in [#(#indices),*] {
                    #jacobian.data.0[i] = [0.0; 6];
                }
            },
        });
    }
    Start {
        stores: statements,
        written,
    }
}

/// What a `*_start` function stores, and the arrays (`poses`, `all`) it
/// stores into.
#[derive(Default)]
struct Start {
    stores: TokenStream,
    written: Vec<&'static str>,
}

/// The body of a `*_start` function: its stores in an `unsafe` block, and
/// the pointers they do not write to named as unused.
fn unsafe_stores(start: &Start, pointers: &[&str]) -> TokenStream {
    let unused: Vec<proc_macro2::Ident> = (pointers.iter())
        .filter(|pointer| !start.written.contains(pointer))
        .map(|pointer| proc_macro2::Ident::new(pointer, proc_macro2::Span::call_site()))
        .collect();
    let stores = &start.stores;
    let unused = match unused.as_slice() {
        [] => TokenStream::new(),
        [pointer] => quote!(let _ = #pointer;),
        _ => quote!(let _ = (#(#unused),*);),
    };
    let stores = match stores.is_empty() {
        true => TokenStream::new(),
        false => quote! {
            // SAFETY: valid for writes (the caller's promise); each store is
            // to a place of plain numbers, so nothing is read or dropped.
            unsafe { #stores }
        },
    };
    quote!(#unused #stores)
}

/// `impl Tree<N, F>` and the inherent items (`JOINT_NAMES`, `FRAME_NAMES`,
/// `DOF`, `to_poe_tree`) for `target`, to be placed inside a
/// `const _: () = { .. };` block (screwgen's items through the alias `sg`).
pub fn tree_impl(target: &Target, tree: &Tree) -> TokenStream {
    let functions = TreeFunctions::of(tree);
    let ident = target.ident;
    let (impl_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let dof = Literal::usize_unsuffixed(tree.dof());
    let frames = Literal::usize_unsuffixed(tree.frame_count());
    let scalar = scalar_type(tree.scalar);
    let impl_doc = impl_doc(tree, &functions);
    let limits = limit_methods(tree);
    let inherent = inherent_items(target, tree);
    let lanes = lanes_impl(target, tree, &functions);
    // An `f64` tree: the bodies once, generic over the sines and cosines
    // (`sg::one_configuration::TreeBodies`), and `Tree` methods that run
    // them with the detected ones (AVX2 lanes or the scalar kernel).
    let (bodies, kinematics) = match tree.scalar {
        ScalarType::F64 => (
            tree_bodies(target, tree, &functions),
            dispatching_methods(tree, &functions),
        ),
        ScalarType::F32 => (TokenStream::new(), kinematics_methods(tree, &functions)),
    };
    quote! {
        use ::screwgen::__private as sg;

        #inherent

        #bodies

        #(#[doc = #impl_doc])*
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        #[automatically_derived]
        impl #impl_generics sg::Tree<#dof, #frames> for #ident #type_generics #where_clause {
            type Scalar = #scalar;

            #kinematics

            #limits
        }

        #lanes
    }
}

/// The poses of the frames, 12 outputs each.
fn pose_values(outputs: &[TokenStream]) -> Vec<TokenStream> {
    outputs.chunks(12).map(pose_tokens).collect()
}

/// The 6 × `dof` Jacobians of the frames, 6 `dof` outputs each.
fn jacobian_values(outputs: &[TokenStream], dof: usize) -> Vec<TokenStream> {
    outputs
        .chunks(6 * dof)
        .map(|c| matrix_tokens(6, c))
        .collect()
}

/// `sg::PoseAndJacobians` of each of the `frames` frames from the outputs
/// of `frame_kinematics`: every pose, then every J^s, then every J^b.
fn frame_kinematics_values(outputs: &[TokenStream], dof: usize, frames: usize) -> Vec<TokenStream> {
    let (poses, jacobians) = outputs.split_at(12 * frames);
    let (spatial, body) = jacobians.split_at(6 * dof * frames);
    pose_values(poses)
        .into_iter()
        .zip(jacobian_values(spatial, dof))
        .zip(jacobian_values(body, dof))
        .map(|((pose, spatial), body)| {
            quote! {
                sg::PoseAndJacobians {
                    pose: #pose,
                    spatial_jacobian: #spatial,
                    body_jacobian: #body,
                }
            }
        })
        .collect()
}

/// The impl's doc lines: the tree's size, each function's operations (a
/// list item each) and, for `f64`, the SIMD paths.
fn impl_doc(tree: &Tree, functions: &TreeFunctions) -> Vec<String> {
    let mut doc = vec![
        format!(
            " Generated by screwgen from a product-of-exponentials tree of {} joints",
            tree.joints.len()
        ),
        format!(
            " ({} independent) and {} frames.",
            tree.dof(),
            tree.frame_count()
        ),
        String::new(),
        " Operation counts:".to_string(),
        format!(" - frame_poses: {}", functions.poses.cost),
        format!(" - frame_spatial_jacobians: {}", functions.spatial.cost),
        format!(
            " - frame_poses_and_spatial_jacobians: {}",
            functions.poses_and_spatial.cost
        ),
        format!(" - frame_body_jacobians: {}", functions.body.cost),
        format!(" - frame_kinematics: {}", functions.all.cost),
    ];
    if tree.scalar == ScalarType::F64 {
        doc.extend(
            [
                "",
                " With screwgen's `simd` and `std` features, on an x86 CPU with AVX2 and FMA,",
                " every method computes the sines and cosines of all the joints in SIMD lanes,",
                " four at a time (within a few ulp of the scalar kernel's; the arithmetic is the",
                " same), with AVX-512 too the whole method compiled for it (32 registers, eight",
                " at a time), and takes the scalar path elsewhere.",
            ]
            .map(String::from),
        );
    }
    doc
}

/// The five kinematics methods of `Tree`: `frame_poses`,
/// `frame_spatial_jacobians`, `frame_poses_and_spatial_jacobians`,
/// `frame_body_jacobians`, `frame_kinematics`.
fn kinematics_methods(tree: &Tree, functions: &TreeFunctions) -> TokenStream {
    let (n, f) = (tree.dof(), tree.frame_count());
    let dof = Literal::usize_unsuffixed(n);
    let frames = Literal::usize_unsuffixed(f);
    let scalar = scalar_type(tree.scalar);
    let jacobians = |outputs: &[TokenStream]| jacobian_values(outputs, n);
    let poses_body = &functions.poses.statements;
    let poses_value = pose_values(&functions.poses.outputs);
    let spatial_body = &functions.spatial.statements;
    let spatial_value = jacobians(&functions.spatial.outputs);
    let both_body = &functions.poses_and_spatial.statements;
    let (both_poses, both_spatial) = functions.poses_and_spatial.outputs.split_at(12 * f);
    let (both_poses, both_spatial) = (pose_values(both_poses), jacobians(both_spatial));
    let body_body = &functions.body.statements;
    let body_value = jacobians(&functions.body.outputs);
    let all_body = &functions.all.statements;
    let all_values = frame_kinematics_values(&functions.all.outputs, n, f);
    let [poses_doc, spatial_doc, both_doc, body_doc, all_doc] = method_docs(functions);
    quote! {
        #[doc = #poses_doc]
        #[inline]
        fn frame_poses(&self, theta: &[#scalar; #dof]) -> [sg::Se3<#scalar>; #frames] {
            #poses_body
            [#(#poses_value),*]
        }

        #[doc = #spatial_doc]
        #[inline]
        fn frame_spatial_jacobians(&self, theta: &[#scalar; #dof]) -> [sg::SMatrix<#scalar, 6, #dof>; #frames] {
            #spatial_body
            [#(#spatial_value),*]
        }

        #[doc = #both_doc]
        #[inline]
        fn frame_poses_and_spatial_jacobians(
            &self,
            theta: &[#scalar; #dof],
        ) -> ([sg::Se3<#scalar>; #frames], [sg::SMatrix<#scalar, 6, #dof>; #frames]) {
            #both_body
            ([#(#both_poses),*], [#(#both_spatial),*])
        }

        #[doc = #body_doc]
        #[inline]
        fn frame_body_jacobians(&self, theta: &[#scalar; #dof]) -> [sg::SMatrix<#scalar, 6, #dof>; #frames] {
            #body_body
            [#(#body_value),*]
        }

        #[doc = #all_doc]
        #[inline]
        fn frame_kinematics(&self, theta: &[#scalar; #dof]) -> [sg::PoseAndJacobians<#scalar, #dof>; #frames] {
            #all_body
            [#(#all_values),*]
        }
    }
}

/// The hidden `impl TreeBodies` of an `f64` tree: the five bodies, generic
/// over `Trig: sg::SinCosMany`, `inline(always)` so that each `Tree` method
/// compiles its own. Each body stores its outputs into the value it
/// returns (poses that start as identities, Jacobians as zeros) as they are
/// computed, skipping those equal to the start. Poses and J^s, and all
/// three, are only `_into` bodies: the by-value methods run them on a fresh
/// value (`sg::one_configuration`), so each is compiled once per path.
fn tree_bodies(target: &Target, tree: &Tree, functions: &TreeFunctions) -> TokenStream {
    let ident = target.ident;
    let (impl_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let (dof, frames) = (
        Literal::usize_unsuffixed(tree.dof()),
        Literal::usize_unsuffixed(tree.frame_count()),
    );
    let jacobians_type = quote!([sg::SMatrix<f64, 6, #dof>; #frames]);
    let poses = quote!(let mut poses = [sg::Se3::identity(); #frames];);
    let jacobians = quote!(let mut jacobians = [sg::SMatrix::<f64, 6, #dof>::zeros(); #frames];);
    let poses_body = &functions.poses.statements;
    let spatial_body = &functions.spatial.statements;
    let both_body = &functions.poses_and_spatial.statements;
    let body_body = &functions.body.statements;
    let all_body = &functions.all.statements;
    let both_start = unsafe_stores(&functions.poses_and_spatial_start, &["poses", "jacobians"]);
    let all_start = unsafe_stores(&functions.all_start, &["all"]);
    quote! {
        #[doc(hidden)]
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        #[automatically_derived]
        impl #impl_generics sg::one_configuration::TreeBodies<#dof, #frames> for #ident #type_generics #where_clause {
            #[inline(always)]
            fn poses_body<Trig: sg::SinCosMany>(&self, theta: &[f64; #dof]) -> [sg::Se3<f64>; #frames] {
                #poses
                #poses_body
                poses
            }

            #[inline(always)]
            fn spatial_body<Trig: sg::SinCosMany>(&self, theta: &[f64; #dof]) -> #jacobians_type {
                #jacobians
                #spatial_body
                jacobians
            }

            #[inline(always)]
            unsafe fn poses_and_spatial_start(
                poses: *mut [sg::Se3<f64>; #frames],
                jacobians: *mut #jacobians_type,
            ) {
                #both_start
            }

            #[inline(always)]
            fn poses_and_spatial_into_body<Trig: sg::SinCosMany>(
                &self,
                theta: &[f64; #dof],
                poses: &mut [sg::Se3<f64>; #frames],
                jacobians: &mut #jacobians_type,
            ) {
                #both_body
            }

            #[inline(always)]
            fn body_jacobians_body<Trig: sg::SinCosMany>(&self, theta: &[f64; #dof]) -> #jacobians_type {
                #jacobians
                #body_body
                jacobians
            }

            #[inline(always)]
            unsafe fn kinematics_start(all: *mut [sg::PoseAndJacobians<f64, #dof>; #frames]) {
                #all_start
            }

            #[inline(always)]
            fn kinematics_into_body<Trig: sg::SinCosMany>(
                &self,
                theta: &[f64; #dof],
                all: &mut [sg::PoseAndJacobians<f64, #dof>; #frames],
            ) {
                #all_body
            }
        }
    }
}

/// The five kinematics methods of an `f64` tree's `Tree`: each runs its
/// body through `sg::one_configuration` (the sines and cosines in AVX2
/// lanes where detected, the scalar kernel otherwise).
fn dispatching_methods(tree: &Tree, functions: &TreeFunctions) -> TokenStream {
    let dof = Literal::usize_unsuffixed(tree.dof());
    let frames = Literal::usize_unsuffixed(tree.frame_count());
    let jacobians_type = quote!([sg::SMatrix<f64, 6, #dof>; #frames]);
    let [poses_doc, spatial_doc, both_doc, body_doc, all_doc] = method_docs(functions);
    quote! {
        #[doc = #poses_doc]
        #[inline]
        fn frame_poses(&self, theta: &[f64; #dof]) -> [sg::Se3<f64>; #frames] {
            sg::one_configuration::frame_poses(self, theta)
        }

        #[doc = #spatial_doc]
        #[inline]
        fn frame_spatial_jacobians(&self, theta: &[f64; #dof]) -> #jacobians_type {
            sg::one_configuration::frame_spatial_jacobians(self, theta)
        }

        #[doc = #both_doc]
        #[inline]
        fn frame_poses_and_spatial_jacobians(
            &self,
            theta: &[f64; #dof],
        ) -> ([sg::Se3<f64>; #frames], #jacobians_type) {
            sg::one_configuration::frame_poses_and_spatial_jacobians(self, theta)
        }

        #[doc = #body_doc]
        #[inline]
        fn frame_body_jacobians(&self, theta: &[f64; #dof]) -> #jacobians_type {
            sg::one_configuration::frame_body_jacobians(self, theta)
        }

        #[doc = #all_doc]
        #[inline]
        fn frame_kinematics(&self, theta: &[f64; #dof]) -> [sg::PoseAndJacobians<f64, #dof>; #frames] {
            sg::one_configuration::frame_kinematics(self, theta)
        }

        #[doc = " `frame_poses_and_spatial_jacobians` into `out`, writing only what depends on θ."]
        #[inline]
        fn frame_poses_and_spatial_jacobians_into(
            &self,
            theta: &[f64; #dof],
            out: &mut sg::PosesAndSpatialBuffer<Self, #dof, #frames>,
        ) {
            sg::one_configuration::frame_poses_and_spatial_jacobians_into(self, theta, out)
        }

        #[doc = " `frame_kinematics` into `out`, writing only what depends on θ."]
        #[inline]
        fn frame_kinematics_into(
            &self,
            theta: &[f64; #dof],
            out: &mut sg::KinematicsBuffer<Self, #dof, #frames>,
        ) {
            sg::one_configuration::frame_kinematics_into(self, theta, out)
        }
    }
}

/// The docs of the five kinematics methods: what each gives and its cost.
fn method_docs(functions: &TreeFunctions) -> [String; 5] {
    [
        ("g_k(θ) of every frame", &functions.poses),
        ("J^s_k(θ) of every frame", &functions.spatial),
        (
            "g_k(θ) and J^s_k(θ) of every frame together",
            &functions.poses_and_spatial,
        ),
        ("J^b_k(θ) of every frame", &functions.body),
        (
            "g_k, J^s_k and J^b_k of every frame together",
            &functions.all,
        ),
    ]
    .map(|(what, body)| format!(" {what}, generated: {}.", body.cost))
}

/// `joint_limits`, `joint_velocity_limits` and `joint_effort_limits` of
/// the independent joints (a mimic's velocity limit folded into its
/// master's: [`velocity_bounds`]).
fn limit_methods(tree: &Tree) -> TokenStream {
    let term = |term: &Term| terms_tokens(tree.scalar, &tree.parameters, term);
    limit_methods_of(
        tree.scalar,
        tree.independent_joints().map(|(_, joint)| {
            joint
                .joint
                .limits
                .as_ref()
                .map(|[lower, upper]| [term(lower), term(upper)])
        }),
        velocity_bounds(tree)
            .into_iter()
            .map(|bounds| smallest(bounds, &term)),
        tree.independent_joints()
            .map(|(_, joint)| joint.joint.effort_limit.as_ref().map(term)),
    )
}

/// One column of J^s shared by some of a tree's frames: the same nodes in
/// column `coordinate` of every frame in `frames`, or zero in all of them.
struct LaneColumn {
    frames: Vec<usize>,
    coordinate: usize,
    /// Which of the distinct columns it is (outputs `6 * index ..` of the
    /// columns' body), `None` for a zero column.
    index: Option<usize>,
}

/// The distinct columns of the J^s `spatial` (frame after frame, each
/// column by column, six nodes a column), coordinate by coordinate, each
/// with every frame that has it; and the nodes of the non-zero ones.
fn lane_columns(graph: &Graph, spatial: &[NodeId], dof: usize) -> (Vec<LaneColumn>, Vec<NodeId>) {
    let mut columns: Vec<LaneColumn> = Vec::new();
    let mut outputs: Vec<NodeId> = Vec::new();
    for coordinate in 0..dof {
        // The columns of this coordinate, by their nodes.
        let mut seen: Vec<(&[NodeId], usize)> = Vec::new();
        for (frame, jacobian) in spatial.chunks(6 * dof).enumerate() {
            let nodes = &jacobian[6 * coordinate..6 * coordinate + 6];
            if let Some(&(_, at)) = seen.iter().find(|(other, _)| *other == nodes) {
                columns[at].frames.push(frame);
                continue;
            }
            let zero = nodes.iter().all(|&id| graph.as_constant(id) == Some(0.0));
            let index = (!zero).then(|| {
                outputs.extend_from_slice(nodes);
                outputs.len() / 6 - 1
            });
            seen.push((nodes, columns.len()));
            columns.push(LaneColumn {
                frames: vec![frame],
                coordinate,
                index,
            });
        }
    }
    (columns, outputs)
}

/// The lane body of `frame_poses_lanes_each`: each frame's pose (`poses`,
/// 12 outputs a frame) handed to `sg::FramePoses::pose(&mut poses, k, ..)`
/// as soon as its last entry is computed.
fn poses_each_lanes(graph: &Graph, signature: Signature, poses: &[NodeId]) -> FunctionBody {
    let store = |frame: usize, values: &[TokenStream]| {
        let frame = Literal::usize_unsuffixed(frame);
        let (rotation, translation) = values.split_at(9);
        quote! {
            sg::FramePoses::pose(&mut poses, #frame, &sg::LanePose {
                rotation: sg::Matrix3::new(#(#rotation),*),
                translation: sg::Vector3::new(#(#translation),*),
            });
        }
    };
    let places = Places {
        group: &|k| k / 12,
        store: &store,
        // Every pose is handed over.
        initial: &|_| f64::NAN,
    };
    storing_lane_body(graph, signature, poses, places)
}

/// The lane body of `frame_spatial_jacobian_columns_lanes`: each distinct
/// column of the J^s `spatial` ([`lane_columns`]) handed to
/// `sg::JacobianColumns::column(&mut columns, frames, coordinate, ..)` as
/// soon as it is computed, then the zero columns.
fn spatial_columns_lanes(
    graph: &Graph,
    signature: Signature,
    spatial: &[NodeId],
    dof: usize,
) -> (FunctionBody, Vec<LaneColumn>) {
    let (columns, outputs) = lane_columns(graph, spatial, dof);
    let call = |column: &LaneColumn, values: Option<&[TokenStream]>| {
        let frames = column.frames.iter().map(|&k| Literal::usize_unsuffixed(k));
        let coordinate = Literal::usize_unsuffixed(column.coordinate);
        let values = match values {
            Some(values) => quote!(::core::option::Option::Some(&[#(#values),*])),
            None => quote!(::core::option::Option::None),
        };
        quote!(sg::JacobianColumns::column(&mut columns, &[#(#frames),*], #coordinate, #values);)
    };
    let store = |index: usize, values: &[TokenStream]| {
        let column = (columns.iter())
            .find(|column| column.index == Some(index))
            .expect("every distinct column has an index");
        call(column, Some(values))
    };
    let places = Places {
        group: &|k| k / 6,
        store: &store,
        // Every distinct column is handed over.
        initial: &|_| f64::NAN,
    };
    let mut body = storing_lane_body(graph, signature, &outputs, places);
    for column in columns.iter().filter(|column| column.index.is_none()) {
        body.statements.extend(call(column, None));
    }
    (body, columns)
}

/// The lane body of `frame_poses_and_spatial_jacobian_columns_lanes`:
/// [`poses_each_lanes`] and [`spatial_columns_lanes`] in one body over one
/// graph (the products both need computed once), every pose and every
/// distinct column handed to the writer `out` as soon as it is computed,
/// then the zero columns.
fn poses_and_columns_lanes(
    graph: &Graph,
    signature: Signature,
    poses: &[NodeId],
    spatial: &[NodeId],
    dof: usize,
) -> FunctionBody {
    let (columns, column_outputs) = lane_columns(graph, spatial, dof);
    let frames = poses.len() / 12;
    let call = |column: &LaneColumn, values: Option<&[TokenStream]>| {
        let frames = column.frames.iter().map(|&k| Literal::usize_unsuffixed(k));
        let coordinate = Literal::usize_unsuffixed(column.coordinate);
        let values = match values {
            Some(values) => quote!(::core::option::Option::Some(&[#(#values),*])),
            None => quote!(::core::option::Option::None),
        };
        quote!(sg::JacobianColumns::column(&mut *out, &[#(#frames),*], #coordinate, #values);)
    };
    // Groups 0..frames are the poses, frames.. the distinct columns.
    let store = |group: usize, values: &[TokenStream]| {
        if group < frames {
            let frame = Literal::usize_unsuffixed(group);
            let (rotation, translation) = values.split_at(9);
            return quote! {
                sg::FramePoses::pose(&mut *out, #frame, &sg::LanePose {
                    rotation: sg::Matrix3::new(#(#rotation),*),
                    translation: sg::Vector3::new(#(#translation),*),
                });
            };
        }
        let column = (columns.iter())
            .find(|column| column.index == Some(group - frames))
            .expect("every distinct column has an index");
        call(column, Some(values))
    };
    let group = |k: usize| match k.checked_sub(poses.len()) {
        None => k / 12,
        Some(k) => frames + k / 6,
    };
    let places = Places {
        group: &group,
        store: &store,
        // Every pose and every distinct column is handed over.
        initial: &|_| f64::NAN,
    };
    let outputs = [poses, column_outputs.as_slice()].concat();
    let mut body = storing_lane_body(graph, signature, &outputs, places);
    for column in columns.iter().filter(|column| column.index.is_none()) {
        body.statements.extend(call(column, None));
    }
    body
}

/// `impl LaneTree` (`frame_poses_lanes`, `frame_spatial_jacobians_lanes`,
/// `frame_poses_lanes_each`, `frame_spatial_jacobian_columns_lanes`,
/// `frame_poses_and_spatial_jacobian_columns_lanes`),
/// kept only when screwgen has `simd`; `inline(always)` so that each batch
/// kernel compiles them for its own instructions (AVX2, AVX-512).
fn lanes_impl(target: &Target, tree: &Tree, functions: &TreeFunctions) -> TokenStream {
    let ident = target.ident;
    let (impl_generics, type_generics, where_clause) = target.generics.split_for_impl();
    let dof = Literal::usize_unsuffixed(tree.dof());
    let frames = Literal::usize_unsuffixed(tree.frame_count());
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
    let spatial_lanes_value = jacobian_values(&functions.spatial_lanes.outputs, tree.dof());
    let poses_each_body = &functions.poses_each_lanes.statements;
    let columns_lanes_body = &functions.spatial_columns_lanes.0.statements;
    let both_lanes_body = &functions.poses_and_columns_lanes.statements;
    quote! {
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

                #[inline(always)]
                fn frame_spatial_jacobian_columns_lanes<T: sg::SimdReal>(
                    &self,
                    theta: &[T; #dof],
                    mut columns: impl sg::JacobianColumns<T>,
                ) {
                    #columns_lanes_body
                }

                #[inline(always)]
                fn frame_poses_lanes_each<T: sg::SimdReal>(
                    &self,
                    theta: &[T; #dof],
                    mut poses: impl sg::FramePoses<T>,
                ) {
                    #poses_each_body
                }

                #[inline(always)]
                fn frame_poses_and_spatial_jacobian_columns_lanes<T: sg::SimdReal>(
                    &self,
                    theta: &[T; #dof],
                    out: &mut (impl sg::FramePoses<T> + sg::JacobianColumns<T>),
                ) {
                    #both_lanes_body
                }
            }
        }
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

    /// J^b by the suffix route, and split between the routes as
    /// `cheapest_body` splits it, equal Ad⁻¹_{g_k} J^s_k in the graph's own
    /// numbers (a mimic gripper: multipliers ±1 and others; the G1: deep
    /// branches), and cost less.
    #[test]
    fn the_suffix_route_agrees_with_the_adjoint() {
        const GRIPPER: &str = include_str!("../../../robots/urdf/robotiq_2f_85.urdf");
        let gripper_frames = [
            "robotiq_2f_85_right_pad",
            "robotiq_2f_85_left_pad",
            "robotiq_2f_85_right_spring_link",
            "robotiq_2f_85_left_spring_link",
        ];
        let trees = [
            tree_from_text(G1, "pelvis", &FRAMES, Settings::default()).unwrap(),
            tree_from_text(GRIPPER, "base_link", &gripper_frames, Settings::default()).unwrap(),
        ];
        for tree in &trees {
            let mut graph = Graph::new();
            graph.fold_pythagorean();
            let kinematics = TreeKinematics::build(&mut graph, tree);
            let frames = tree.frames.len();
            let adjoint = kinematics.body_outputs(&mut graph, &vec![0; frames]);
            let suffix = kinematics.body_outputs(&mut graph, &vec![usize::MAX; frames]);
            let mixed = kinematics.cheapest_body(&mut graph, &kinematics.spatial_outputs());
            let alone = kinematics.cheapest_body(&mut graph, &[]);
            let cost = |outputs: &[crate::symbolic::NodeId]| {
                graph.cost(&graph.live(outputs.iter().copied())).flops()
            };
            assert!(cost(&alone) < cost(&adjoint));
            let mut state = 0x2545_f491_4f6c_dd1du64;
            for _ in 0..20 {
                // The angle slots past θ (mimic joints with their own
                // sin_cos) are drawn too: each output reads its slots alike.
                let theta: Vec<f64> = (0..tree.dof() + kinematics.mimic_angles.len())
                    .map(|_| {
                        state = state
                            .wrapping_mul(6364136223846793005)
                            .wrapping_add(1442695040888963407);
                        ((state >> 11) as f64 / (1u64 << 53) as f64) * 6.0 - 3.0
                    })
                    .collect();
                let values = graph.evaluate_all(&[], &theta);
                for other in [&suffix, &mixed, &alone] {
                    for (a, b) in adjoint.iter().zip(other.iter()) {
                        let (a, b) = (values[a.index()], values[b.index()]);
                        assert!((a - b).abs() < 1e-12, "{a} against {b}");
                    }
                }
            }
        }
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
