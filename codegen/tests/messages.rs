//! Messages of the derive (issue 27): the compile-time TOML readers word a
//! wrong vector length as the run-time schema does, naming the key and both
//! counts; the unknown-key list is complete; `analytic_ik` on a tree is an
//! error at the key.

use screwgen_codegen::__private::description::{from_toml, tree_from_toml};

fn messages<T>(
    result: Result<T, Vec<screwgen_codegen::__private::description::Diagnostic>>,
) -> Vec<String> {
    match result {
        Ok(_) => panic!("an error"),
        Err(diagnostics) => diagnostics.iter().map(|d| d.render("f.toml")).collect(),
    }
}

#[test]
fn short_vectors_name_their_key_and_counts() {
    let joint = "[[joints]]\ntype = \"revolute\"\nomega = [0, 1]\nq = [0, 0, 0]\n";
    assert_eq!(
        messages(from_toml(joint)),
        ["f.toml:3:9: joint 1: `omega` needs 3 components, found 2"]
    );
    let tree = format!("{joint}[[frames]]\nparent = 0\ng0 = {{ translation = [1, 2] }}\n");
    assert_eq!(
        messages(tree_from_toml(&tree)),
        [
            "f.toml:3:9: joint 1: `omega` needs 3 components, found 2",
            "f.toml:7:22: frame `frame_1`: `translation` needs 3 components, found 2"
        ]
    );
}

/// The attribute syntax's unknown-key message lists every key a joint can
/// have, `parent` (a tree's) included.
#[test]
fn unknown_joint_keys_list_parent_too() {
    let input: syn::DeriveInput = syn::parse_quote! {
        #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0], mimic = "j1"))]
        struct Arm;
    };
    let expanded = screwgen_codegen::derive_kinematics(&input).to_string();
    assert!(
        expanded.contains(
            "unknown joint key `mimic`; expected `omega`, `q`, `name`, `limits`, \
             `velocity_limit`, `effort_limit`, `mass`, `com`, `inertia`, `armature` or `parent`"
        ),
        "{expanded}"
    );
}

/// `analytic_ik` on a tree: an error at the key, not only at a call site.
#[test]
fn analytic_ik_on_a_tree_is_an_error_at_the_key() {
    let input: syn::DeriveInput = syn::parse_quote! {
        #[chain(
            revolute(omega = [0, 0, 1], q = [0, 0, 0], name = "j1"),
            frame(name = "tool", parent = "j1", g0(translation = [1, 0, 0])),
            analytic_ik,
        )]
        struct Tree;
    };
    let expanded = screwgen_codegen::derive_kinematics(&input).to_string();
    assert!(
        expanded.contains("`analytic_ik` is generated for serial chains only (base to `tip`)"),
        "{expanded}"
    );
    let errors = expanded.matches("compile_error").count();
    assert_eq!(errors, 1, "{expanded}");
}
