//! The generated code of a few chains, formatted and compared with the files
//! in `tests/expanded/`, so that every change to the generator shows in review
//! as a diff of the code users get. A stale snapshot fails; regenerate with
//! `SCREWGEN_BLESS=1 cargo test -p screwgen-codegen --test suite expansion_snapshots`.
#![cfg(feature = "builder")]

use std::path::PathBuf;

fn expand(input: syn::DeriveInput) -> String {
    let tokens = screwgen_codegen::derive_kinematics(&input);
    let file: syn::File = syn::parse2(tokens).expect("the expansion is valid Rust");
    screwgen_codegen::unparse(&file)
}

fn check(name: &str, input: syn::DeriveInput) {
    check_text(name, &expand(input));
}

fn check_text(name: &str, expanded: &str) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/expanded")
        .join(format!("{name}.rs"));
    // Only `1` blesses: an empty or other value (a shell that exported the
    // name with nothing in it) must not rewrite the snapshots unseen.
    if std::env::var_os("SCREWGEN_BLESS").is_some_and(|value| value == "1") {
        std::fs::write(&path, expanded).expect("write snapshot");
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == expanded,
        "the expansion of `{name}` changed; review it and regenerate with SCREWGEN_BLESS=1\n\
         --- tests/expanded/{name}.rs\n+++ the new expansion\n{}",
        line_diff(&committed, expanded)
    );
}

/// Lines within this many of a change are shown with it.
const CONTEXT: usize = 3;

/// The changed lines of `old` → `new` (`-` removed, `+` added), each run of
/// changes with `CONTEXT` lines around it under `@@ line n @@` (n in `old`):
/// a longest common subsequence of the lines between the common head and
/// tail.
fn line_diff(old: &str, new: &str) -> String {
    let (a, b): (Vec<&str>, Vec<&str>) = (old.lines().collect(), new.lines().collect());
    let head = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let tail = a[head..]
        .iter()
        .rev()
        .zip(b[head..].iter().rev())
        .take_while(|(x, y)| x == y)
        .count();
    let (a_mid, b_mid) = (&a[head..a.len() - tail], &b[head..b.len() - tail]);
    // common[i][j]: the longest common subsequence of a_mid[i..], b_mid[j..].
    let width = b_mid.len() + 1;
    let mut common = vec![0u32; (a_mid.len() + 1) * width];
    for i in (0..a_mid.len()).rev() {
        for j in (0..b_mid.len()).rev() {
            common[i * width + j] = if a_mid[i] == b_mid[j] {
                common[(i + 1) * width + j + 1] + 1
            } else {
                common[(i + 1) * width + j].max(common[i * width + j + 1])
            };
        }
    }
    // Each line as (its mark, its number in `old`, its text).
    let mut lines: Vec<(char, usize, &str)> = a[..head]
        .iter()
        .enumerate()
        .map(|(i, l)| (' ', i, *l))
        .collect();
    let (mut i, mut j) = (0, 0);
    while i < a_mid.len() || j < b_mid.len() {
        let at = head + i;
        if i < a_mid.len() && j < b_mid.len() && a_mid[i] == b_mid[j] {
            lines.push((' ', at, a_mid[i]));
            (i, j) = (i + 1, j + 1);
        } else if i < a_mid.len()
            && (j == b_mid.len() || common[(i + 1) * width + j] >= common[i * width + j + 1])
        {
            lines.push(('-', at, a_mid[i]));
            i += 1;
        } else {
            lines.push(('+', at, b_mid[j]));
            j += 1;
        }
    }
    let rest = a.len() - tail;
    lines.extend(
        a[rest..]
            .iter()
            .enumerate()
            .map(|(k, l)| (' ', rest + k, *l)),
    );
    let changed: Vec<usize> = (0..lines.len()).filter(|&k| lines[k].0 != ' ').collect();
    let shown = |k: usize| changed.iter().any(|&c| c.abs_diff(k) <= CONTEXT);
    let mut diff = String::new();
    let mut previous_shown = false;
    for (k, &(mark, at, text)) in lines.iter().enumerate() {
        let show = shown(k);
        if show && !previous_shown {
            diff.push_str(&format!("@@ line {} @@\n", at + 1));
        }
        if show {
            diff.push_str(&format!("{mark}{text}\n"));
        }
        previous_shown = show;
    }
    diff
}

/// The diff shows only the changed lines and their context.
#[test]
fn line_diff_shows_the_change_and_its_context() {
    let old = "a\nb\nc\nd\ne\nf\ng\nh\ni\nj\n";
    let new = "a\nb\nc\nd\ne\nF\ng\nh\ni\nj\nk\n";
    assert_eq!(
        line_diff(old, new),
        "@@ line 3 @@\n c\n d\n e\n-f\n+F\n g\n h\n i\n j\n+k\n"
    );
    assert_eq!(line_diff("x\n", "x\n"), "");
    assert_eq!(line_diff("", "x\n"), "@@ line 1 @@\n+x\n");
}

#[test]
fn planar_rr() {
    check(
        "planar_rr",
        syn::parse_quote! {
            #[chain(
                revolute(omega = [0, 0, 1], q = [0, 0, 0]),
                revolute(omega = [0, 0, 1], q = [l1, 0, 0]),
                g0(translation = [l1 + l2, 0, 0]),
            )]
            pub struct PlanarRR { pub l1: f64, pub l2: f64 }
        },
    );
}

#[test]
fn scara_f32_with_limits() {
    check(
        "scara_f32",
        syn::parse_quote! {
            #[chain(
                scalar = f32,
                revolute(omega = [0, 0, 1], q = [0, 0, 0], name = "j1", limits = [-2.5, 2.5]),
                revolute(omega = [0, 0, 1], q = [0.325, 0, 0], name = "j2", limits = [-2.6, 2.6]),
                prismatic(v = [0, 0, -1], name = "j3", limits = [0, 0.21]),
                revolute(omega = [0, 0, -1], q = [0.6, 0, 0], name = "j4"),
                g0(rotation = [[1, 0, 0], [0, -1, 0], [0, 0, -1]], translation = [0.6, 0, 0]),
            )]
            pub struct Scara;
        },
    );
}

#[test]
fn velocity_and_effort_limits() {
    // `joint_velocity_limits` and `joint_effort_limits` are generated only
    // for a chain that has them; `to_poe_chain` carries them.
    check(
        "velocity_effort_limits",
        syn::parse_quote! {
            #[chain(
                revolute(omega = [0, 0, 1], q = [0, 0, 0], limits = [-2.9, 2.9], velocity_limit = 2.175, effort_limit = 87),
                prismatic(v = [1, 0, 0], velocity_limit = v_max),
                g0(translation = [0.5, 0, 0]),
            )]
            pub struct Limited { pub v_max: f64 }
        },
    );
}

#[test]
fn helical_and_snapped_urdf_values() {
    check(
        "helical_snapped",
        syn::parse_quote! {
            #[chain(
                revolute(omega = [0, 0.00000000001, 1], q = [0, 0, 0.1]),
                helical(omega = [0, 1, 0], q = [0.2, 0, 0], pitch = h),
                revolute(omega = [0, 0.999999999993, -0.00000367], q = [0, 0, 0.3]),
                g0(rotation = [[1, 0, 0], [0, 0.0000000000049, -1], [0, 1, 0.0000000000049]]),
            )]
            pub struct Snapped { pub h: f64 }
        },
    );
}

#[test]
fn ur5_from_its_urdf_by_the_builder() {
    // What build.rs generation writes (and `screwgen-expand` prints) for the
    // catalog's UR5 URDF: the same impl as the derive, formatted.
    let generated =
        screwgen_codegen::Builder::from_urdf("../robots/urdf/ur5.urdf", "base_link", "tool0")
            .generate()
            .expect("the catalog URDF is valid");
    check_text("ur5_urdf_builder", &generated);
}

#[test]
fn a_tree_with_two_branches() {
    check(
        "two_arm_tree",
        syn::parse_quote! {
            #[chain(
                revolute(name = "waist", omega = [0, 0, 1], q = [0, 0, 0]),
                revolute(name = "left", parent = "waist", omega = [0, 1, 0], q = [0, 0.2, 1]),
                prismatic(name = "slide", parent = "waist", v = [1, 0, 0]),
                frame(name = "left_hand", parent = "left", g0(translation = [length, 0.2, 1])),
                frame(name = "tool", parent = "slide", g0(translation = [0, 0, 1])),
            )]
            pub struct TwoArms { pub length: f64 }
        },
    );
}

/// `analytic_ik` of a chain of numbers: the class constants (three parallel
/// axes, two intersecting) as literals and one call of the class kernel; of
/// a spherical-wrist arm with a field: the constants computed at run time.
#[test]
fn analytic_ik_constants() {
    check(
        "analytic_ik_three_parallel",
        syn::parse_quote! {
            #[chain(
                revolute(omega = [0, 0, 1], q = [0, 0, 0]),
                revolute(omega = [0, 1, 0], q = [0, 0, 0.1]),
                revolute(omega = [0, 1, 0], q = [0.4, 0, 0.1]),
                revolute(omega = [0, 1, 0], q = [0.8, 0, 0.1]),
                revolute(omega = [0, 0, -1], q = [0.8, 0.1, 0]),
                revolute(omega = [0, 1, 0], q = [0.8, 0, 0.02]),
                g0(rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation = [0.8, 0.2, 0.02]),
                analytic_ik,
            )]
            pub struct Arm;
        },
    );
    check(
        "analytic_ik_spherical_wrist_field",
        syn::parse_quote! {
            #[chain(
                revolute(omega = [0, 0, 1], q = [0, 0, d1]),
                revolute(omega = [0, 1, 0], q = [0, 0, d1]),
                revolute(omega = [1, 0, 0], q = [0, 0, 0.7]),
                revolute(omega = [0, 1, 0], q = [0, 0.45, 0.7]),
                revolute(omega = [0, 0, 1], q = [0, 0.45, 0.7]),
                revolute(omega = [0, 1, 0], q = [0, 0.45, 0.7]),
                g0(translation = [0, 0.55, 0.7]),
                analytic_ik,
            )]
            pub struct Arm { pub d1: f64 }
        },
    );
}

/// `analytic_ik` of a 7-joint chain of numbers with a held joint: the class
/// constants computed at compile time as functions of the held angle,
/// literals where they do not move with it and `a + b cos + c sin` of it
/// where they do (the axes and points after the held joint).
#[test]
fn analytic_ik_held_constants() {
    check(
        "analytic_ik_held",
        syn::parse_quote! {
            #[chain(
                revolute(omega = [0, 0, 1], q = [0, 0, 0]),
                revolute(omega = [0, 1, 0], q = [0, 0, 0.3]),
                revolute(omega = [0, 0, 1], q = [0, 0, 0], name = "turn"),
                revolute(omega = [0, 1, 0], q = [0, 0, 0.7]),
                revolute(omega = [0, 0, 1], q = [0, 0, 0]),
                revolute(omega = [0, 1, 0], q = [0, 0, 1.1]),
                revolute(omega = [0, 0, 1], q = [0, 0, 0]),
                g0(rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation = [0, 0, 1.2]),
                analytic_ik(free = ["turn"]),
            )]
            pub struct Arm;
        },
    );
}

#[test]
fn planar_rr_dynamics() {
    // `dynamics`: the five functions of `impl Dynamics<2>`, and
    // `to_poe_chain` with the inertials and the armature.
    check(
        "planar_rr_dynamics",
        syn::parse_quote! {
            #[chain(
                revolute(omega = [0, 1, 0], q = [0, 0, 0], mass = 2, com = [0.35, 0, 0],
                         inertia = [[0.001, 0, 0], [0, 0.08, 0], [0, 0, 0.08]], armature = 0.05),
                revolute(omega = [0, 1, 0], q = [l1, 0, 0], mass = payload, com = [l1 + 0.2, 0, 0]),
                g0(translation = [l1 + 0.45, 0, 0]),
                dynamics,
            )]
            pub struct PlanarRR { pub l1: f64, pub payload: f64 }
        },
    );
}
