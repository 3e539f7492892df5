//! Chains read from files go through the same validation, snapping and
//! emission as chains written in the attribute: the same chain written three
//! ways (attribute, TOML, URDF with rounded π/2) generates the same code.

use std::path::{Path, PathBuf};

use quote::ToTokens;
use screwgen_codegen::__private::description::MotionDescription;
use screwgen_codegen::__private::source::{chain_from_text, Format};
use screwgen_codegen::__private::validate::Settings;

/// A fresh directory with `files` in it, as a crate's manifest directory:
/// `<target>/tmp/file-chains-{name}` (Cargo's directory for the integration
/// tests' scratch files), emptied first, so each run replaces the last one's
/// (kept until then: a failing test's files can be looked at) and nothing
/// piles up in the system's temporary directory.
fn crate_dir(name: &str, files: &[(&str, &str)]) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("file-chains-{name}"));
    match std::fs::remove_dir_all(&dir) {
        Err(error) if error.kind() != std::io::ErrorKind::NotFound => panic!("{error}"),
        _ => {}
    }
    std::fs::create_dir_all(&dir).unwrap();
    for (file, text) in files {
        std::fs::write(dir.join(file), text).unwrap();
    }
    dir
}

/// The statements of `const _: () = { .. };`, without the `include_bytes!`
/// that tracks the file, as text.
fn expansion_without_tracking(tokens: proc_macro2::TokenStream) -> (String, Vec<String>) {
    let file: syn::File = syn::parse2(tokens).expect("the expansion parses");
    let [syn::Item::Const(wrapper)] = &file.items[..] else {
        panic!("one `const _: () = {{ .. }};`");
    };
    let syn::Expr::Block(block) = &*wrapper.expr else {
        panic!("a block");
    };
    let mut tracked = Vec::new();
    let mut rest = String::new();
    for statement in &block.block.stmts {
        let text = statement.to_token_stream().to_string();
        if text.contains("include_bytes") {
            tracked.push(text);
        } else {
            rest.push_str(&text);
        }
    }
    (rest, tracked)
}

const TOML: &str = r#"
[[joints]]
type = "revolute"
name = "shoulder"
omega = [0, 0, 1]
q = [0, 0, 0]
limits = [-3, 3]
velocity_limit = 1
effort_limit = 1

[[joints]]
type = "revolute"
name = "elbow"
omega = [0, -1, 0]
q = [0, 0, 0.3]

[g0]
rotation = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
translation = [0.25, 0, 0.3]
"#;

/// The same arm; π/2 written as 1.57079632679 leaves 4.9e-12 residues that
/// snap away.
const URDF: &str = r#"<robot name="arm">
  <link name="base"/> <link name="upper"/> <link name="lower"/> <link name="tool"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/> <child link="upper"/>
    <axis xyz="0 0 1"/> <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper"/> <child link="lower"/>
    <origin xyz="0 0 0.3" rpy="1.57079632679 0 0"/> <axis xyz="0 0 1"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="lower"/> <child link="tool"/> <origin xyz="0.25 0 0"/>
  </joint>
</robot>"#;

#[test]
fn attribute_toml_and_urdf_generate_the_same_code() {
    let dir = crate_dir("same", &[("arm.toml", TOML), ("arm.urdf", URDF)]);
    let attribute: syn::DeriveInput = syn::parse_quote! {
        #[chain(
            revolute(
                omega = [0, 0, 1],
                q = [0, 0, 0],
                name = "shoulder",
                limits = [-3, 3],
                velocity_limit = 1,
                effort_limit = 1,
            ),
            revolute(omega = [0, -1, 0], q = [0, 0, 0.3], name = "elbow"),
            g0(rotation = [[1, 0, 0], [0, 0, -1], [0, 1, 0]], translation = [0.25, 0, 0.3]),
        )]
        struct Arm;
    };
    let toml: syn::DeriveInput = syn::parse_quote! {
        #[chain(file = "arm.toml")]
        struct Arm;
    };
    let urdf: syn::DeriveInput = syn::parse_quote! {
        #[chain(urdf = "arm.urdf", base = "base", tip = "tool")]
        struct Arm;
    };
    let derive = |input| screwgen_codegen::try_derive(input, &dir).expect("a valid chain");
    let (written, none) = expansion_without_tracking(derive(&attribute));
    assert!(none.is_empty(), "an attribute chain includes no file");
    for (what, input, file) in [("TOML", &toml, "arm.toml"), ("URDF", &urdf, "arm.urdf")] {
        let (generated, tracked) = expansion_without_tracking(derive(input));
        assert_eq!(generated, written, "{what}: the same code as the attribute");
        let path = dir.join(file);
        assert_eq!(
            tracked,
            [format!(
                "const _ : & [u8] = :: core :: include_bytes ! ({:?}) ;",
                path.to_str().unwrap()
            )],
            "{what}: the expansion includes the file, so editing it rebuilds"
        );
    }
}

#[test]
fn scalar_and_snap_apply_to_file_chains() {
    let dir = crate_dir("settings", &[("arm.urdf", URDF)]);
    let input: syn::DeriveInput = syn::parse_quote! {
        #[chain(urdf = "arm.urdf", base = "base", tip = "tool", scalar = f32, snap = 0)]
        struct Arm;
    };
    let tokens = screwgen_codegen::try_derive(&input, &dir)
        .unwrap()
        .to_string();
    assert!(tokens.contains("type Scalar = f32"));
    // Unsnapped, the residue of 1.57079632679 stays in g0.
    assert!(
        tokens.contains("4.8965888e-12"),
        "the rounded π/2 residue is kept with snap = 0"
    );
}

#[test]
fn a_missing_file_names_the_path_it_resolved_to() {
    let input: syn::DeriveInput = syn::parse_quote! {
        #[chain(file = "robots/arm.toml")]
        struct Arm;
    };
    let errors = screwgen_codegen::try_derive(&input, Path::new("/home/user/my-robot"))
        .unwrap_err()
        .errors;
    assert_eq!(errors.len(), 1);
    assert_eq!(
        errors[0].to_string(),
        "cannot read `/home/user/my-robot/robots/arm.toml`: no such file"
    );
}

#[test]
fn snapping_keeps_real_geometry() {
    // xArm7's joint 2 axis: two non-zero components, kept as written.
    let urdf = r#"<robot name="x">
      <link name="a"/> <link name="b"/>
      <joint name="j" type="revolute">
        <parent link="a"/> <child link="b"/>
        <axis xyz="0 0.999999999993 -3.67e-6"/> <limit lower="-2" upper="2" effort="1" velocity="1"/>
      </joint>
    </robot>"#;
    let format = Format::Urdf {
        base: "a".into(),
        tip: "b".into(),
    };
    let chain = chain_from_text(urdf, &format, Settings::default()).unwrap();
    let screwgen_codegen::__private::model::Motion::Revolute { axis, .. } = &chain.joints[0].motion
    else {
        panic!("revolute");
    };
    assert_eq!(*axis, [0.0, 0.999999999993, -3.67e-6]);
    let description = screwgen_codegen::__private::urdf::from_urdf(urdf, "a", "b").unwrap();
    assert!(matches!(
        description.joints[0].motion,
        MotionDescription::Revolute { .. }
    ));
}

#[test]
fn file_values_are_checked_like_attribute_values() {
    let messages = |toml: &str| -> Vec<String> {
        chain_from_text(toml, &Format::Toml, Settings::default())
            .unwrap_err()
            .iter()
            .map(|d| d.render("arm.toml"))
            .collect()
    };
    assert_eq!(
        messages("[[joints]]\ntype = \"prismatic\"\nv = [0, 0, 0]\n"),
        ["arm.toml:3:5: joint 1: v must be a unit vector, found the zero vector"]
    );
    assert_eq!(
        messages("[[joints]]\ntype = \"prismatic\"\nv = [0, 0, 1]\nlimits = [1, 0]\n"),
        ["arm.toml:4:10: joint 1: limits must be `[lower, upper]` with lower ≤ upper, found [1, 0]"]
    );
    assert_eq!(
        messages("[[joints]]\ntype = \"helical\"\nomega = [0, 0, 1]\nq = [0, 0, 0]\npitch = nan\n"),
        ["arm.toml:1:1: joint 1: pitch must be finite, found NaN"]
    );
    // Both bounds of a joint, each at its own line.
    assert_eq!(
        messages(
            "[[joints]]\ntype = \"prismatic\"\nv = [0, 0, 1]\nvelocity_limit = 0\neffort_limit = -5\n"
        ),
        [
            "arm.toml:4:18: joint 1: velocity_limit must be positive, found 0",
            "arm.toml:5:16: joint 1: effort_limit must be positive, found -5",
        ]
    );
    assert_eq!(
        messages("[[joints]]\ntype = \"prismatic\"\nv = [0, 0, 1]\nvelocity_limit = inf\n"),
        ["arm.toml:4:18: joint 1: velocity_limit must be finite, found inf"]
    );
    assert_eq!(
        messages("joints = []\n[g0]\nrotation = [[1, 0, 0], [0, 1, 0], [0, 0, -1]]\n"),
        [
            "arm.toml: the chain has no joints; list them base to tool under `joints`",
            "arm.toml:2:1: g0: rotation must have determinant +1, found -1.000 (a reflection)"
        ]
    );
}
