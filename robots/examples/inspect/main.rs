//! Pose, J^s and J^b of a catalog arm at a configuration, the check
//! J^s = Ad_{g_e} J^b, and the speed of the generated code against the
//! run-time evaluator, timed on the benchmark's inputs (1024 configurations
//! uniform within the joint limits, the same seed as `benches/kinematics.rs`):
//! the time of one fixed θ depends on how its angles fall in sin/cos's
//! ranges and on a branch predictor trained by repeating it, so it is not
//! what the benchmark reports.
//!
//! ```text
//! cargo run --release -p screwgen-robots --example inspect -- ur5 0.1 -0.5 0.9 0.2 1.1 -0.3
//! ```
//! The first argument names the arm (planar, stanford, ur5, ur10, panda, iiwa,
//! cobra); the joint values (radians, metres for prismatic joints) default to
//! a fixed configuration.
//!
//! Or any URDF, loaded at run time into a [`DynTree`]: each frame's pose, J^s
//! and J^b, the check J^s = Ad_{g_e} J^b and J^s against central finite
//! differences of the poses, and the evaluator's speed:
//!
//! ```text
//! cargo run --release -p screwgen-robots --example inspect -- \
//!     robots/urdf/g1_29dof.urdf --base pelvis --frames left_rubber_hand,head_link -- 0.1 0.2
//! ```
//! `--base` defaults to the URDF's root link and `--frames` (comma-separated
//! links) to its leaf links; the joint values after `--` are θ in
//! [`DynTree::joint_names`] order, missing ones 0.
//!
//! `--svg OUT.svg`, in either form, also draws the robot at θ (four views,
//! each joint's axis, the frames and their manipulability ellipses; see
//! `inspect/drawing.rs`) and changes nothing that is printed:
//!
//! ```text
//! cargo run --release -p screwgen-robots --example inspect -- ur5 --svg ur5.svg 0.1 -0.5 0.9 0.2 1.1 -0.3
//! ```

use std::hint::black_box;
use std::process::ExitCode;
use std::time::Instant;

use screwgen::nalgebra::{DMatrix, Vector3};
use screwgen::{se3_vee, Chain, DynTree, JointKind, PoeChain, TreeFrame, TreeJoint};
use screwgen_robots::{CobraS600, LbrIiwa14R820, Panda, PlanarRR, StanfordArm, Ur10, Ur5};

// The drawing of `--svg`, in the example's own folder.
mod drawing;
mod svg;
use screwgen_testkit::Rng;

/// The benchmark's batch: its size and seed (`benches/kinematics.rs`).
const BATCH: usize = 1024;
const BENCH_SEED: u64 = 0x2545_f491_4f6c_dd1d;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map(String::as_str).unwrap_or("ur5");
    if name.ends_with(".urdf") {
        return report(inspect_urdf(name, &args[1..]));
    }
    let (svg, values) = match catalog_arguments(&args[1.min(args.len())..]) {
        Ok(parsed) => parsed,
        Err(message) => {
            eprintln!("{message}");
            return ExitCode::FAILURE;
        }
    };
    let named = |title: &'static str, names: &'static [&'static str]| Catalog {
        title,
        names,
        values: &values,
        svg: svg.as_deref(),
    };
    let result = match name {
        "planar" => {
            let arm = PlanarRR { l1: 0.7, l2: 0.45 };
            inspect(
                named(
                    "planar RR example (l1 = 0.7, l2 = 0.45)",
                    &PlanarRR::JOINT_NAMES,
                ),
                &arm,
                arm.to_poe_chain(),
            )
        }
        "stanford" => {
            let arm = StanfordArm { l0: 0.5, l1: 0.3 };
            inspect(
                named(
                    "Stanford arm example, RRPRRR (l0 = 0.5, l1 = 0.3)",
                    &StanfordArm::JOINT_NAMES,
                ),
                &arm,
                arm.to_poe_chain(),
            )
        }
        "ur5" => inspect(
            named("Universal Robots UR5", &Ur5::JOINT_NAMES),
            &Ur5,
            Ur5.to_poe_chain(),
        ),
        "ur10" => inspect(
            named("Universal Robots UR10", &Ur10::JOINT_NAMES),
            &Ur10,
            Ur10.to_poe_chain(),
        ),
        "panda" => inspect(
            named("Franka Emika Panda", &Panda::JOINT_NAMES),
            &Panda,
            Panda.to_poe_chain(),
        ),
        "iiwa" => inspect(
            named("KUKA LBR iiwa 14 R820", &LbrIiwa14R820::JOINT_NAMES),
            &LbrIiwa14R820,
            LbrIiwa14R820.to_poe_chain(),
        ),
        "cobra" => inspect(
            named("Omron Adept Cobra s600", &CobraS600::JOINT_NAMES),
            &CobraS600,
            CobraS600.to_poe_chain(),
        ),
        other => Err(format!(
            "unknown arm `{other}`; expected planar, stanford, ur5, ur10, panda, iiwa, cobra \
             or the path of a `.urdf` file"
        )),
    };
    report(result)
}

fn report(result: Result<(), String>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("{message}");
            ExitCode::FAILURE
        }
    }
}

/// A catalog arm's command line and names.
struct Catalog<'a> {
    title: &'static str,
    names: &'static [&'static str],
    values: &'a [f64],
    svg: Option<&'a str>,
}

/// What follows a catalog arm's name: `--svg PATH` anywhere, the joint
/// values.
fn catalog_arguments(args: &[String]) -> Result<(Option<String>, Vec<f64>), String> {
    let mut svg = None;
    let mut values = Vec::new();
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        if arg == "--svg" {
            svg = Some(
                args.next()
                    .cloned()
                    .ok_or("`--svg` needs the path of the SVG to write")?,
            );
        } else {
            values.push(arg);
        }
    }
    Ok((svg, joint_values(values.into_iter())?))
}

fn inspect<const N: usize>(
    catalog: Catalog,
    arm: &impl Chain<N, Scalar = f64>,
    evaluator: Result<PoeChain<f64, N>, screwgen::ChainError>,
) -> Result<(), String> {
    let Catalog {
        title,
        names,
        values,
        svg,
    } = catalog;
    let evaluator = evaluator.map_err(|e| e.to_string())?;
    let theta: [f64; N] = if values.is_empty() {
        core::array::from_fn(|i| 0.3 - 0.17 * i as f64)
    } else {
        values
            .try_into()
            .map_err(|_| format!("{title} has {N} joints, found {} values", values.len()))?
    };
    println!("{title}, θ = {theta:?}\n");
    let all = arm.kinematics(&theta);
    println!("g_e(θ) ={:.6}", all.pose.to_homogeneous());
    println!("J^s(θ), rows [v; ω] ={:.6}", all.spatial_jacobian);
    println!("J^b(θ), rows [v; ω] ={:.6}", all.body_jacobian);

    let mapped = all.pose.adjoint() * all.body_jacobian;
    let residual = (mapped - all.spatial_jacobian).amax();
    println!("check: max |J^s − Ad_g J^b| = {residual:.2e}");
    let reference = evaluator.kinematics(&theta);
    let difference = (reference.spatial_jacobian - all.spatial_jacobian)
        .amax()
        .max((reference.body_jacobian - all.body_jacobian).amax())
        .max((reference.pose.to_homogeneous() - all.pose.to_homogeneous()).amax());
    println!("check: max |generated − run-time evaluator| = {difference:.2e}\n");
    if let Some(path) = svg {
        let robot = catalog_robot(title, names, &evaluator)?;
        write_svg(path, &drawing::draw(&robot, &theta))?;
    }

    let mut rng = Rng::new(BENCH_SEED);
    let limits = arm.joint_limits();
    let batch: Vec<[f64; N]> = (0..BATCH).map(|_| rng.within(&limits)).collect();
    let generated = median_ns(&batch, |theta| black_box(arm.kinematics(black_box(theta))));
    let looped = median_ns(&batch, |theta| {
        black_box(evaluator.kinematics(black_box(theta)))
    });
    let floor = median_ns(&batch, |theta| {
        for &angle in black_box(theta) {
            black_box(angle.sin_cos());
        }
    });
    println!(
        "g_e + J^s + J^b per configuration, median of 15 runs over the benchmark's {BATCH} \
         configurations within the joint limits (not the θ above; a quick look, \
         `cargo bench` measures properly):"
    );
    println!(
        "  generated code      {generated:7.1} ns   ({:.2}× the floor)",
        generated / floor
    );
    println!(
        "  run-time evaluator  {looped:7.1} ns   ({:.2}× the floor)",
        looped / floor
    );
    println!("  {N} × sin_cos floor  {floor:7.1} ns");
    println!(
        "  generated is {:.1}× faster than the evaluator",
        looped / generated
    );
    if residual > 1e-9 || difference > 1e-9 {
        return Err("a check failed".into());
    }
    Ok(())
}

/// Median time per call over 15 runs through `batch` (after one warm-up run),
/// each run calling `f` on every configuration of the batch 20 times.
fn median_ns<B, T>(batch: &[B], mut f: impl FnMut(&B) -> T) -> f64 {
    const PASSES: usize = 20;
    let mut run = || {
        let start = Instant::now();
        for _ in 0..PASSES {
            for theta in batch {
                black_box(f(theta));
            }
        }
        start.elapsed().as_nanos() as f64 / (PASSES * batch.len()) as f64
    };
    run();
    let mut runs: Vec<f64> = (0..15).map(|_| run()).collect();
    runs.sort_by(f64::total_cmp);
    runs[runs.len() / 2]
}

/// What follows the URDF's path on the command line.
struct UrdfArguments {
    base: Option<String>,
    frames: Vec<String>,
    svg: Option<String>,
    values: Vec<f64>,
}

const URDF_USAGE: &str =
    "usage: inspect ROBOT.urdf [--base LINK] [--frames LINK,LINK,..] [--svg OUT.svg] [-- θ..]";

fn urdf_arguments(args: &[String]) -> Result<UrdfArguments, String> {
    let mut parsed = UrdfArguments {
        base: None,
        frames: Vec::new(),
        svg: None,
        values: Vec::new(),
    };
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        let mut value = |flag: &str| {
            args.next()
                .cloned()
                .ok_or(format!("`{flag}` needs a value; {URDF_USAGE}"))
        };
        match arg.as_str() {
            "--base" => parsed.base = Some(value("--base")?),
            "--svg" => parsed.svg = Some(value("--svg")?),
            "--frames" => {
                let frames = value("--frames")?;
                parsed.frames.extend(
                    frames
                        .split(',')
                        .filter(|f| !f.is_empty())
                        .map(String::from),
                );
            }
            "--" => {
                parsed.values = joint_values(args.by_ref())?;
            }
            other => return Err(format!("unexpected argument `{other}`; {URDF_USAGE}")),
        }
    }
    Ok(parsed)
}

/// The joint values on the command line: finite numbers (a NaN or ±∞ θ
/// would print NaN poses and checks that pass as `NaN`).
fn joint_values<'a>(args: impl Iterator<Item = &'a String>) -> Result<Vec<f64>, String> {
    args.map(|v| match v.parse::<f64>() {
        Ok(value) if value.is_finite() => Ok(value),
        Ok(_) => Err(format!("joint values must be finite numbers, found `{v}`")),
        Err(_) => Err(format!("joint values must be numbers, found `{v}`")),
    })
    .collect()
}

fn inspect_urdf(path: &str, args: &[String]) -> Result<(), String> {
    let arguments = urdf_arguments(args)?;
    let text = screwgen_urdf::read_file(path.as_ref())
        .map_err(|e| format!("cannot read `{path}`: {e}"))?;
    let in_file = |e: screwgen::UrdfError| e.with_file(path).to_string();
    let base = match arguments.base {
        Some(base) => base,
        None => match screwgen_urdf::root_links(&text)
            .map_err(in_file)?
            .as_slice()
        {
            [root] => root.clone(),
            roots => {
                return Err(format!(
                    "{path}: choose the base with `--base`: the URDF has {} root links {roots:?}",
                    roots.len()
                ))
            }
        },
    };
    let frames = if arguments.frames.is_empty() {
        screwgen_urdf::leaf_links(&text).map_err(in_file)?
    } else {
        arguments.frames
    };
    let frame_refs: Vec<&str> = frames.iter().map(String::as_str).collect();
    let tree = DynTree::<f64>::from_urdf(&text, &base, &frame_refs).map_err(in_file)?;
    let dof = tree.dof();
    if arguments.values.len() > dof {
        return Err(format!(
            "{path} from `{base}` to {frames:?} has {dof} joints, found {} values",
            arguments.values.len()
        ));
    }
    let mut theta = arguments.values;
    theta.resize(dof, 0.0);

    println!("{path}: {dof} joints from `{base}`, θ =");
    for (name, value) in tree.joint_names().iter().zip(&theta) {
        println!("  {name:<32} {value:9.5}");
    }
    let poses = tree.frame_poses(&theta);
    let spatial = tree.frame_spatial_jacobians(&theta);
    let body = tree.frame_body_jacobians(&theta);
    let differenced = finite_difference_jacobians(&tree, &theta);
    let mut worst: f64 = 0.0;
    for (index, name) in tree.frame_names().iter().enumerate() {
        let (pose, spatial, body) = (&poses[index], &spatial[index], &body[index]);
        println!("\nframe `{name}`: g(θ) ={:.6}", pose.to_homogeneous());
        let moving: Vec<usize> = (0..dof)
            .filter(|&joint| spatial.column(joint).amax() > 0.0)
            .collect();
        if moving.is_empty() {
            println!("J^s = J^b = 0: no joint moves it");
        } else {
            println!("J^s and J^b columns of the joints that move it, [v; ω]:");
        }
        for joint in moving {
            let name = &tree.joint_names()[joint];
            println!("  {name:<32} J^s {:9.5}", Row(spatial.column(joint).iter()));
            println!("  {:<32} J^b {:9.5}", "", Row(body.column(joint).iter()));
        }
        let adjoint = (pose.adjoint() * body - spatial).amax();
        let finite = (&differenced[index] - spatial).amax();
        println!("check: max |J^s − Ad_g J^b| = {adjoint:.2e}");
        println!("check: max |J^s − central differences of g(θ)| = {finite:.2e}");
        worst = worst.max(adjoint).max(finite / 1e3);
    }
    if let Some(svg) = &arguments.svg {
        let robot = urdf_robot(path, &text, &base, &frame_refs, tree.clone())?;
        write_svg(svg, &drawing::draw(&robot, &theta))?;
    }

    let mut rng = Rng::new(BENCH_SEED);
    let limits = tree.joint_limits();
    let batch: Vec<Vec<f64>> = (0..BATCH).map(|_| rng.within_slice(&limits)).collect();
    let poses_ns = median_ns(&batch, |theta| {
        black_box(tree.frame_poses(black_box(theta)))
    });
    let jacobians_ns = median_ns(&batch, |theta| {
        black_box(tree.frame_spatial_jacobians(black_box(theta)))
    });
    let floor = median_ns(&batch, |theta| {
        for &angle in black_box(theta) {
            black_box(angle.sin_cos());
        }
    });
    println!(
        "\nthe run-time evaluator, per configuration, median of 15 runs over {BATCH} \
         configurations within the joint limits (a quick look; `cargo bench --bench \
         dyn_chain` measures properly):"
    );
    println!(
        "  {} frame poses        {poses_ns:8.1} ns   ({:.2}× the floor)",
        frames.len(),
        poses_ns / floor
    );
    println!(
        "  {} frames' J^s        {jacobians_ns:8.1} ns   ({:.2}× the floor)",
        frames.len(),
        jacobians_ns / floor
    );
    println!("  {dof} × sin_cos floor   {floor:8.1} ns");
    if worst > 1e-9 {
        return Err("a check failed".into());
    }
    Ok(())
}

/// The drawing's model of a catalog arm: its chain as a tree of one
/// branch, the tool flange its one frame, each joint drawn at the point of
/// its axis nearest the joint after it (the last: nearest the tool at
/// θ = 0). The product of exponentials knows a revolute axis only as a
/// line; a prismatic joint is drawn where the joint after it is.
fn catalog_robot<const N: usize>(
    title: &str,
    names: &[&str],
    chain: &PoeChain<f64, N>,
) -> Result<drawing::Robot, String> {
    let mut points = vec![Vector3::zeros(); N];
    let mut next = chain.home_pose().translation;
    for (point, joint) in points.iter_mut().zip(chain.joints()).rev() {
        *point = match joint.kind {
            JointKind::Prismatic => next,
            _ => joint.point + joint.axis * joint.axis.dot(&(next - joint.point)),
        };
        next = *point;
    }
    let joints = (chain.joints().iter().enumerate())
        .map(|(index, joint)| TreeJoint::new(*joint, index.checked_sub(1)))
        .collect();
    let frames = vec![TreeFrame::new(N.checked_sub(1), *chain.home_pose())];
    let tree = DynTree::new(joints, frames)
        .map_err(|e| e.to_string())?
        .with_joint_names(names.iter().map(|name| name.to_string()).collect())
        .with_frame_names(vec!["tool".to_string()]);
    Ok(drawing::Robot {
        title: format!("{title} (screwgen_robots catalog)"),
        base: "base".to_string(),
        tree,
        joint_names: names.iter().map(|name| name.to_string()).collect(),
        joint_points: points,
    })
}

/// The drawing's model of a URDF's tree: the tree, every joint's name and
/// its origin at θ = 0 (what the file says, also for a prismatic joint,
/// whose twist does not keep it).
fn urdf_robot(
    path: &str,
    text: &str,
    base: &str,
    frames: &[&str],
    tree: DynTree<f64>,
) -> Result<drawing::Robot, String> {
    let read = screwgen_urdf::read_tree(text, base, frames)
        .and_then(|read| read.checked(screwgen_urdf::Rules::default()))
        .map_err(|e| e.with_file(path).to_string())?;
    let title = std::path::Path::new(path)
        .file_name()
        .map_or(path.to_string(), |name| name.to_string_lossy().into_owned());
    Ok(drawing::Robot {
        title,
        base: base.to_string(),
        tree,
        joint_names: read.joints.iter().map(|j| j.joint.name.clone()).collect(),
        joint_points: read
            .joints
            .iter()
            .map(|j| Vector3::from(j.joint.point))
            .collect(),
    })
}

fn write_svg(path: &str, svg: &str) -> Result<(), String> {
    std::fs::write(path, svg).map_err(|e| format!("cannot write `{path}`: {e}"))
}

/// Each frame's J^s from central differences of its pose: column i is
/// ((g(θ + h e_i) − g(θ − h e_i)) / 2h · g(θ)⁻¹)^∨, an oracle independent of
/// the evaluator's Jacobian code (truncation error O(h²) ≈ 1e-10).
fn finite_difference_jacobians(tree: &DynTree<f64>, theta: &[f64]) -> Vec<DMatrix<f64>> {
    const H: f64 = 1e-5;
    let inverses: Vec<_> = tree
        .frame_poses(theta)
        .iter()
        .map(|pose| pose.inverse().to_homogeneous())
        .collect();
    let mut jacobians = vec![DMatrix::zeros(6, theta.len()); inverses.len()];
    let mut shifted = theta.to_vec();
    for joint in 0..theta.len() {
        shifted[joint] = theta[joint] + H;
        let ahead = tree.frame_poses(&shifted);
        shifted[joint] = theta[joint] - H;
        let behind = tree.frame_poses(&shifted);
        shifted[joint] = theta[joint];
        for (frame, jacobian) in jacobians.iter_mut().enumerate() {
            let derivative =
                (ahead[frame].to_homogeneous() - behind[frame].to_homogeneous()) / (2.0 * H);
            let twist = se3_vee(&(derivative * inverses[frame]));
            jacobian.column_mut(joint).copy_from(&twist);
        }
    }
    jacobians
}

/// Six numbers on one line.
struct Row<I>(I);

impl<'a, I: Iterator<Item = &'a f64> + Clone> std::fmt::Display for Row<I> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (index, value) in self.0.clone().enumerate() {
            if index > 0 {
                f.write_str(" ")?;
            }
            std::fmt::Display::fmt(value, f)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::{catalog_arguments, joint_values, urdf_arguments};

    fn strings(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn svg_takes_a_path_in_both_forms() {
        assert_eq!(
            catalog_arguments(&strings(&["--svg", "out.svg", "0.1", "-0.5"])),
            Ok((Some("out.svg".to_string()), vec![0.1, -0.5]))
        );
        assert_eq!(
            catalog_arguments(&strings(&["0.1", "--svg", "-0.5.svg"])),
            Ok((Some("-0.5.svg".to_string()), vec![0.1]))
        );
        assert_eq!(catalog_arguments(&strings(&["0.1"])), Ok((None, vec![0.1])));
        assert!(catalog_arguments(&strings(&["0.1", "--svg"])).is_err());
        let parsed = urdf_arguments(&strings(&[
            "--base", "pelvis", "--svg", "g1.svg", "--frames", "a,b", "--", "0.5",
        ]))
        .unwrap();
        assert_eq!(parsed.svg.as_deref(), Some("g1.svg"));
        assert_eq!(
            (parsed.frames, parsed.values),
            (strings(&["a", "b"]), vec![0.5])
        );
        assert!(urdf_arguments(&strings(&["--svg"])).is_err());
    }

    #[test]
    fn joint_values_are_finite_numbers() {
        let args = |list: &[&str]| list.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        assert_eq!(
            joint_values(args(&["0.5", "-1e-3"]).iter()),
            Ok(vec![0.5, -1e-3])
        );
        for bad in ["NaN", "nan", "inf", "-inf", "1e400"] {
            assert_eq!(
                joint_values(args(&["0", bad]).iter()),
                Err(format!(
                    "joint values must be finite numbers, found `{bad}`"
                ))
            );
        }
        assert_eq!(
            joint_values(args(&["zero"]).iter()),
            Err("joint values must be numbers, found `zero`".to_string())
        );
    }
}
