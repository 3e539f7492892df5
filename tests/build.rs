//! Writes `random_chains.rs` into OUT_DIR: seeded random chains mixing
//! revolute, prismatic and helical joints, each twice: as a
//! `#[derive(Kinematics)]` struct and as a hand-built run-time
//! `screwgen::PoeChain`, so that the test compares the generated code with the
//! loop evaluator on chains nobody chose.
//!
//! Also generates two catalog arms from their description files with
//! `screwgen_codegen::Builder`, the way a user's build.rs would.

use std::fmt::Write as _;

// The test kit's generator, its file included rather than the kit as a
// build-dependency: cargo gives the kit's host build the `nalgebra` feature
// (the generator's tests ask for it), and so built nalgebra, simba and wide
// for the host too (testkit/src/rng.rs).
#[allow(dead_code)] // the methods this script does not call
#[path = "../testkit/src/rng.rs"]
mod rng;

use rng::Rng;

/// A coordinate: 0, a constant, or an expression of the fields `a` and `b`.
/// Returns (attribute syntax, Rust expression over the struct value `s`).
fn coordinate(rng: &mut Rng) -> (String, String) {
    match rng.pick(5) {
        0 => ("0".into(), "0.0".into()),
        1 => ("a".into(), "s.a".into()),
        2 => ("b * 0.5 - a".into(), "s.b * 0.5 - s.a".into()),
        _ => {
            let x = rng.uniform(-0.8, 0.8);
            (format!("{x:?}"), format!("{x:?}"))
        }
    }
}

fn vector(v: [f64; 3]) -> String {
    format!("[{:?}, {:?}, {:?}]", v[0], v[1], v[2])
}

fn main() {
    let mut rng = Rng::new(0x9e37_79b9_7f4a_7c15);
    let mut out = String::new();
    let mut list = String::new();
    // Joints of each kind drawn: prismatic, helical, revolute.
    let mut kinds = [0usize; 3];
    for index in 0..24 {
        let dof = 1 + index % 7;
        let mut attribute = Vec::new();
        let mut joints = Vec::new();
        for _ in 0..dof {
            let q: Vec<(String, String)> = (0..3).map(|_| coordinate(&mut rng)).collect();
            let q_attr = format!("[{}, {}, {}]", q[0].0, q[1].0, q[2].0);
            let q_rust = format!("Vector3::new({}, {}, {})", q[0].1, q[1].1, q[2].1);
            let kind = rng.pick(3);
            kinds[kind] += 1;
            match kind {
                0 => {
                    let v = rng.unit_vector();
                    attribute.push(format!("prismatic(v = {})", vector(v)));
                    joints.push(format!(
                        "Joint::prismatic(Vector3::new({:?}, {:?}, {:?}))",
                        v[0], v[1], v[2]
                    ));
                }
                1 => {
                    let w = rng.unit_vector();
                    attribute.push(format!(
                        "helical(omega = {}, q = {q_attr}, pitch = b * 0.2)",
                        vector(w)
                    ));
                    joints.push(format!(
                        "Joint::helical(Vector3::new({:?}, {:?}, {:?}), {q_rust}, s.b * 0.2)",
                        w[0], w[1], w[2]
                    ));
                }
                _ => {
                    let w = rng.unit_vector();
                    attribute.push(format!("revolute(omega = {}, q = {q_attr})", vector(w)));
                    joints.push(format!(
                        "Joint::revolute(Vector3::new({:?}, {:?}, {:?}), {q_rust})",
                        w[0], w[1], w[2]
                    ));
                }
            }
        }
        let (s, c) = rng.uniform(-3.0, 3.0).sin_cos();
        let p: Vec<(String, String)> = (0..3).map(|_| coordinate(&mut rng)).collect();
        attribute.push(format!(
            "g0(rotation = [[{c:?}, 0, {s:?}], [0, 1, 0], [{:?}, 0, {c:?}]], translation = [{}, {}, {}])",
            -s, p[0].0, p[1].0, p[2].0
        ));
        let name = format!("RandomChain{index}");
        writeln!(
            out,
            "/// Random chain {index} ({dof} joints).\n#[derive(Kinematics)]\n#[chain(\n    {}\n)]\npub struct {name} {{ pub a: f64, pub b: f64 }}\n",
            attribute.join(",\n    ")
        )
        .unwrap();
        writeln!(
            out,
            "impl {name} {{\n    /// The same chain built by hand for the run-time evaluator.\n    #[allow(unused_variables)] // a chain of constants reads no field of `s`\n    pub fn reference(s: &Self) -> PoeChain<f64, {dof}> {{\n        let home = Se3::from_parts(Matrix3::new({c:?}, 0.0, {s:?}, 0.0, 1.0, 0.0, {:?}, 0.0, {c:?}), Vector3::new({}, {}, {}));\n        PoeChain::new([{}], home).expect(\"a valid chain\")\n    }}\n}}\n",
            -s,
            p[0].1,
            p[1].1,
            p[2].1,
            joints.join(", ")
        )
        .unwrap();
        writeln!(list, "        $check!({name}, {dof});").unwrap();
    }
    writeln!(
        out,
        "/// Calls `$check!(Type, dof)` for every random chain.\nmacro_rules! for_each_random_chain {{\n    ($check:ident) => {{\n{list}    }};\n}}"
    )
    .unwrap();
    assert!(
        kinds.iter().all(|&count| count >= 5),
        "the random chains must mix revolute, prismatic and helical joints, drew {kinds:?}"
    );
    let out_dir = std::path::PathBuf::from(std::env::var("OUT_DIR").unwrap());
    std::fs::write(out_dir.join("random_chains.rs"), out).unwrap();
    std::fs::write(
        out_dir.join("random_dynamic_chains.rs"),
        random_dynamic_chains(),
    )
    .unwrap();
    println!("cargo:rerun-if-changed=build.rs");

    // The generator as a library, as a user's build.rs calls it (the files'
    // `cargo:rerun-if-changed` lines are printed by `write_to`).
    // `tests/suite/build_rs_generation.rs` includes the results.
    screwgen_codegen::Builder::from_urdf("../robots/urdf/panda.urdf", "panda_link0", "panda_link8")
        .struct_name("PandaFromBuildRs")
        .write_to(out_dir.join("panda_from_build_rs.rs"))
        .unwrap_or_else(|error| panic!("{error}"));
    screwgen_codegen::Builder::from_toml("../robots/toml/ur5.toml")
        .struct_name("Ur5F32FromBuildRs")
        .scalar(screwgen_codegen::ScalarType::F32)
        .write_to(out_dir.join("ur5_f32_from_build_rs.rs"))
        .unwrap_or_else(|error| panic!("{error}"));
}

/// A body as attribute keys: a random mass (the field `m` on one joint in
/// three), centre of mass (coordinates possibly the fields `a`, `b`) and the
/// inertia of a box of random sides about it, turned by a random rotation.
fn body(rng: &mut Rng) -> String {
    let mass = rng.uniform(0.3, 4.0);
    let mass_attr = match rng.pick(3) {
        0 => "m".to_string(),
        _ => format!("{mass:?}"),
    };
    let com: Vec<String> = (0..3).map(|_| coordinate(rng).0).collect();
    let sides = [(); 3].map(|_| rng.uniform(0.02, 0.5));
    let s2 = sides.map(|x| x * x);
    let principal = [
        mass * (s2[1] + s2[2]) / 12.0,
        mass * (s2[0] + s2[2]) / 12.0,
        mass * (s2[0] + s2[1]) / 12.0,
    ];
    // R = exp(k̂ φ) for a random unit k: I = R diag(principal) Rᵀ.
    let k = rng.unit_vector();
    let (s, c) = rng.uniform(-3.0, 3.0).sin_cos();
    let hat = [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]];
    let r: Vec<Vec<f64>> = (0..3)
        .map(|i| {
            (0..3)
                .map(|j| {
                    let k2: f64 = (0..3).map(|l| hat[i][l] * hat[l][j]).sum();
                    f64::from(u8::from(i == j)) + s * hat[i][j] + (1.0 - c) * k2
                })
                .collect()
        })
        .collect();
    let entry =
        |i: usize, j: usize| -> f64 { (0..3).map(|l| r[i][l] * principal[l] * r[j][l]).sum() };
    let inertia: Vec<String> = (0..3)
        .map(|i| {
            let row: Vec<String> = (0..3)
                .map(|j| {
                    let (lo, hi) = (i.min(j), i.max(j));
                    format!("{:?}", entry(lo, hi))
                })
                .collect();
            format!("[{}]", row.join(", "))
        })
        .collect();
    let armature = match rng.pick(2) {
        0 => format!(", armature = {:?}", rng.uniform(0.0, 0.2)),
        _ => String::new(),
    };
    format!(
        "mass = {mass_attr}, com = [{}], inertia = [{}]{armature}",
        com.join(", "),
        inertia.join(", ")
    )
}

/// Seeded random chains with `dynamics`: revolute, prismatic and helical
/// joints with random bodies, fields in anchors, pitches, masses and
/// centres of mass. The tests compare them with their own `to_poe_chain()`.
fn random_dynamic_chains() -> String {
    let mut rng = Rng::new(0x5851_f42d_4c95_7f2d);
    let mut out = String::new();
    let mut list = String::new();
    let mut kinds = [0usize; 3];
    for (index, dof) in [1, 2, 3, 3, 4, 5, 6, 7].into_iter().enumerate() {
        let mut attribute = Vec::new();
        for _ in 0..dof {
            let q: Vec<String> = (0..3).map(|_| coordinate(&mut rng).0).collect();
            let q = q.join(", ");
            let kind = rng.pick(3);
            kinds[kind] += 1;
            let motion = match kind {
                0 => format!("prismatic(v = {}", vector(rng.unit_vector())),
                1 => format!(
                    "helical(omega = {}, q = [{q}], pitch = b * 0.2",
                    vector(rng.unit_vector())
                ),
                _ => format!("revolute(omega = {}, q = [{q}]", vector(rng.unit_vector())),
            };
            attribute.push(format!("{motion}, {})", body(&mut rng)));
        }
        let p: Vec<String> = (0..3).map(|_| coordinate(&mut rng).0).collect();
        attribute.push(format!("g0(translation = [{}])", p.join(", ")));
        attribute.push("dynamics".into());
        let name = format!("RandomDynamicChain{index}");
        writeln!(
            out,
            "/// Random chain {index} with dynamics ({dof} joints).\n#[derive(Kinematics)]\n#[chain(\n    {}\n)]\n#[allow(dead_code)] // a chain may read no field\npub struct {name} {{ pub a: f64, pub b: f64, pub m: f64 }}\n",
            attribute.join(",\n    ")
        )
        .unwrap();
        writeln!(list, "        $check!({name}, {dof});").unwrap();
    }
    writeln!(
        out,
        "/// Calls `$check!(Type, dof)` for every random chain with dynamics.\nmacro_rules! for_each_random_dynamic_chain {{\n    ($check:ident) => {{\n{list}    }};\n}}"
    )
    .unwrap();
    assert!(
        kinds.iter().all(|&count| count >= 4),
        "the random chains with dynamics must mix revolute, prismatic and helical joints, drew {kinds:?}"
    );
    out
}
