//! The `screwgen-expand` command on a catalog robot, a URDF and a TOML file.
#![cfg(feature = "builder")]

use std::process::Command;

fn expand(args: &[&str]) -> (bool, String, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_screwgen-expand"))
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
        .args(args)
        .output()
        .expect("run screwgen-expand");
    (
        output.status.success(),
        String::from_utf8(output.stdout).unwrap(),
        String::from_utf8(output.stderr).unwrap(),
    )
}

#[test]
fn prints_the_expansion_of_a_catalog_robot() {
    let (ok, code, errors) = expand(&["robots/src/ur5.rs"]);
    assert!(ok, "{errors}");
    assert!(code.starts_with("// #[derive(Kinematics)] on `Ur5` (robots/src/ur5.rs)\n"));
    assert!(code.contains("\"shoulder_pan\""));
    assert!(code.contains("        fn forward_kinematics("), "formatted");
    syn::parse_file(&code).expect("valid Rust");
}

#[test]
fn prints_the_code_of_a_urdf_and_of_a_toml_file() {
    let (ok, code, errors) = expand(&[
        "robots/urdf/cobra_s600.urdf",
        "--base",
        "base_link",
        "--tip",
        "tool0",
    ]);
    assert!(ok, "{errors}");
    assert!(code.contains("pub struct CobraS600;"));
    assert!(code.contains("\"joint_3\""));
    syn::parse_file(&code).expect("valid Rust");

    let (ok, code, errors) = expand(&["robots/toml/ur5.toml", "--scalar", "f32", "--name", "Arm"]);
    assert!(ok, "{errors}");
    assert!(code.contains("pub struct Arm;"));
    assert!(code.contains("type Scalar = f32;"));
}

#[test]
fn says_what_is_wrong() {
    let (ok, _, errors) = expand(&[
        "robots/urdf/ur5.urdf",
        "--base",
        "base_link",
        "--tip",
        "tool1",
    ]);
    assert!(!ok);
    assert!(
        errors.starts_with(
            "error: robots/urdf/ur5.urdf: no link `tool1` in the URDF (did you mean `tool0`?)"
        ),
        "{errors}"
    );
    let (ok, _, errors) = expand(&["robots/urdf/ur5.urdf"]);
    assert!(!ok);
    assert!(errors
        .contains("a URDF needs `--base <LINK>` and `--tip <LINK>`; its links are `base_link`"));
    let (ok, _, errors) = expand(&["robots/src/ur5.rs", "--scalar", "f32"]);
    assert!(!ok);
    assert!(errors.contains("`--scalar` is for URDF and TOML files"));
}

/// A chain of `n` revolute joints about z, y, x in turn, as TOML.
fn long_chain(n: usize) -> std::path::PathBuf {
    let axes = ["[0, 0, 1]", "[0, 1, 0]", "[1, 0, 0]"];
    let joints: String = (0..n)
        .map(|i| {
            format!(
                "[[joints]]\ntype = \"revolute\"\nomega = {}\nq = [0, 0, {}]\n\n",
                axes[i % 3],
                0.1 * i as f64
            )
        })
        .collect();
    // Cargo's directory for the integration tests' scratch files (each run
    // overwrites the last one's), not the system's temporary directory.
    let file = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("long-{n}.toml"));
    std::fs::write(&file, joints).unwrap();
    file
}

/// The Hessians are unrolled up to `MAX_HESSIAN_JOINTS` joints (their code
/// grows with N²); longer chains keep the trait's default, and every other
/// function is still generated.
#[test]
fn hessians_are_generated_up_to_sixteen_joints() {
    use screwgen_codegen::__private::symbolic::MAX_HESSIAN_JOINTS;
    assert_eq!(MAX_HESSIAN_JOINTS, 16);
    for (n, generated) in [(16, true), (17, false)] {
        let code = screwgen_codegen::Builder::from_toml(long_chain(n))
            .struct_name("Long")
            .generate()
            .unwrap();
        assert_eq!(
            code.contains("fn spatial_jacobian_hessian("),
            generated,
            "{n} joints"
        );
        assert_eq!(
            code.contains("fn body_jacobian_hessian("),
            generated,
            "{n} joints"
        );
        assert!(
            code.contains("fn spatial_jacobian_derivative("),
            "{n} joints"
        );
        assert!(code.contains("fn kinematics("), "{n} joints");
    }
}
