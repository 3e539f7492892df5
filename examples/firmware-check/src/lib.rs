//! The host side of the firmware example (`examples/firmware`): the same
//! catalog arms in `f64` as the oracle, the bound on the `f32` error that the
//! README states, and the check of what the firmware printed under QEMU.
//!
//! The bound comes from [`measure`]: the largest |f32 − f64| of every entry of
//! g_e, J^s and J^b over 10⁴ random configurations within the joint limits,
//! with both evaluations at the same (f32-representable) θ, so only the f32
//! arithmetic and sin/cos are measured.

use screwgen::{Chain, Kinematics, PoseAndJacobians, Se3};

/// The catalog's seeded configuration sampler, shared with its tests,
/// benchmarks and examples.
#[path = "../../../robots/tests/support/mod.rs"]
mod support;
use support::Sampler;

/// The catalog's UR5 URDF in `f64`: the oracle.
#[derive(Kinematics)]
#[chain(urdf = "../../robots/urdf/ur5.urdf", base = "base_link", tip = "tool0")]
pub struct Ur5;

/// The catalog's Panda URDF in `f64`: the oracle.
#[derive(Kinematics)]
#[chain(
    urdf = "../../robots/urdf/panda.urdf",
    base = "panda_link0",
    tip = "panda_link8"
)]
pub struct Panda;

/// The firmware's own `f32` arms (`examples/firmware/src/arms.rs`, the same
/// file): `single::Ur5` and `single::Panda`.
#[path = "../../firmware/src/arms.rs"]
pub mod single;

/// Bound on |f32 − f64| of each entry of g_e (the rotation, and the
/// translation in metres) for UR5 and Panda: about three times the largest
/// deviation [`measure`] finds (2.4e−7, Panda; the README has the table).
pub const POSE_BOUND: f64 = 1.0e-6;

/// Bound on |f32 − f64| of each entry of J^s and J^b (linear rows in metres
/// per radian, angular rows dimensionless): about three times the largest
/// deviation [`measure`] finds (2.9e−7, Panda).
pub const JACOBIAN_BOUND: f64 = 1.0e-6;

/// `IkOptions::<f32>::default()`'s position and orientation tolerance.
pub const IK_TOLERANCE: f64 = 1.0e-4;

/// The largest |f32 − f64| of the entries of g_e and of J^s and J^b.
///
/// # Example
///
/// ```
/// use screwgen_firmware_check::{Deviation, POSE_BOUND};
///
/// let a = Deviation { pose: 1e-7, jacobian: 3e-7 };
/// let b = Deviation { pose: 2e-7, jacobian: 1e-7 };
/// assert_eq!(a.max(b), Deviation { pose: 2e-7, jacobian: 3e-7 });
/// assert!(a.is_within_bounds());
/// assert!(!Deviation { pose: 2.0 * POSE_BOUND, jacobian: 0.0 }.is_within_bounds());
/// assert!(!Deviation { pose: f64::NAN, jacobian: 0.0 }.is_within_bounds());
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Deviation {
    /// Over the 9 rotation and 3 translation entries of g_e.
    pub pose: f64,
    /// Over the 12 N entries of J^s and J^b.
    pub jacobian: f64,
}

impl Deviation {
    /// The entry-wise larger of the two.
    pub fn max(self, other: Deviation) -> Deviation {
        Deviation {
            pose: self.pose.max(other.pose),
            jacobian: self.jacobian.max(other.jacobian),
        }
    }

    /// Whether both are within [`POSE_BOUND`] and [`JACOBIAN_BOUND`]
    /// (false for NaN).
    pub fn is_within_bounds(&self) -> bool {
        self.pose <= POSE_BOUND && self.jacobian <= JACOBIAN_BOUND
    }
}

/// g_e as the firmware prints it: R by rows, then p.
fn pose_numbers<T: screwgen::Real + Into<f64>>(pose: &Se3<T>) -> [f64; 12] {
    core::array::from_fn(|k| {
        if k < 9 {
            pose.rotation[(k / 3, k % 3)].into()
        } else {
            pose.translation[k - 9].into()
        }
    })
}

fn largest_difference(values: &[f64], reference: impl IntoIterator<Item = f64>) -> f64 {
    let mut largest = 0.0f64;
    let mut count = 0;
    for (value, exact) in values.iter().zip(reference) {
        let difference = (value - exact).abs();
        // NaN must not pass: f64::max would drop it.
        largest = if difference.is_nan() {
            f64::NAN
        } else {
            largest.max(difference)
        };
        count += 1;
    }
    if count == values.len() {
        largest
    } else {
        f64::NAN
    }
}

/// The deviation of printed numbers (g_e as [`pose_numbers`], J^s and J^b
/// column by column) from the `f64` results.
fn deviation_of_numbers<const N: usize>(
    pose: &[f64],
    spatial_jacobian: &[f64],
    body_jacobian: &[f64],
    reference: &PoseAndJacobians<f64, N>,
) -> Deviation {
    let jacobian_entries = 6 * N;
    if pose.len() != 12
        || spatial_jacobian.len() != jacobian_entries
        || body_jacobian.len() != jacobian_entries
    {
        return Deviation {
            pose: f64::NAN,
            jacobian: f64::NAN,
        };
    }
    let spatial = largest_difference(spatial_jacobian, reference.spatial_jacobian.iter().copied());
    let body = largest_difference(body_jacobian, reference.body_jacobian.iter().copied());
    Deviation {
        pose: largest_difference(pose, pose_numbers(&reference.pose)),
        jacobian: if spatial.is_nan() || body.is_nan() {
            f64::NAN
        } else {
            spatial.max(body)
        },
    }
}

/// The deviation of an `f32` evaluation from the `f64` one.
fn deviation<const N: usize>(
    single: &PoseAndJacobians<f32, N>,
    reference: &PoseAndJacobians<f64, N>,
) -> Deviation {
    let widen = |values: &[f32]| values.iter().map(|&v| f64::from(v)).collect::<Vec<_>>();
    deviation_of_numbers(
        &pose_numbers(&single.pose),
        &widen(single.spatial_jacobian.as_slice()),
        &widen(single.body_jacobian.as_slice()),
        reference,
    )
}

/// The largest deviation of `single.kinematics` from `reference.kinematics`
/// over `samples` configurations drawn within `reference`'s limits (seeded),
/// each rounded to `f32` first so both see the same θ.
///
/// # Example
///
/// ```
/// use screwgen_firmware_check::{measure, single, Ur5};
///
/// let deviation = measure(&single::Ur5, &Ur5, 100, 1);
/// assert!(deviation.is_within_bounds());
/// assert!(deviation.pose > 0.0); // f32 is not f64
/// ```
pub fn measure<const N: usize>(
    single: &impl Chain<N, Scalar = f32>,
    reference: &impl Chain<N, Scalar = f64>,
    samples: usize,
    seed: u64,
) -> Deviation {
    let mut rng = Sampler::new(seed);
    let limits = reference.joint_limits();
    let mut largest = Deviation::default();
    for _ in 0..samples {
        let theta32 = rng.within(&limits).map(|angle| angle as f32);
        let theta64 = theta32.map(f64::from);
        largest = largest.max(deviation(
            &single.kinematics(&theta32),
            &reference.kinematics(&theta64),
        ));
    }
    largest
}

/// The angle of the rotation between the orientations of `a` and `b` and the
/// distance between their origins.
fn pose_distance(a: &Se3<f64>, b: &Se3<f64>) -> (f64, f64) {
    let relative = a.rotation.transpose() * b.rotation;
    let cos = ((relative.trace() - 1.0) / 2.0).clamp(-1.0, 1.0);
    (cos.acos(), (a.translation - b.translation).norm())
}

/// What [`check_output`] found (see there for an example).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Report {
    /// `kinematics` lines checked, per arm: (UR5, Panda).
    pub configurations: (usize, usize),
    /// The largest deviation over them.
    pub deviation: Deviation,
    /// The f64 pose error (angle, distance) of the IK solution from its target.
    pub ik_error: (f64, f64),
}

fn parse_numbers(text: &str) -> Result<Vec<f64>, String> {
    text.split_whitespace()
        .map(|token| {
            token
                .parse::<f32>()
                .map(f64::from)
                .map_err(|_| format!("not an f32: `{token}`"))
        })
        .collect()
}

fn check_kinematics<const N: usize>(
    arm: &impl Chain<N, Scalar = f64>,
    theta: &[f64],
    sections: &[&str],
) -> Result<Deviation, String> {
    let theta: [f64; N] = theta
        .try_into()
        .map_err(|_| format!("expected {N} joint values, found {}", theta.len()))?;
    let [pose, spatial, body] = sections else {
        return Err("expected `θ | g_e | J^s | J^b`".into());
    };
    Ok(deviation_of_numbers(
        &parse_numbers(pose)?,
        &parse_numbers(spatial)?,
        &parse_numbers(body)?,
        &arm.kinematics(&theta),
    ))
}

/// Checks the firmware's output: every `kinematics` line within the bounds
/// of the `f64` oracle at the same θ, at least one line per arm, the `ik`
/// line converged with its solution's f64 pose within the solver's
/// tolerance (plus the f32 error) of the target's, and the final `done`.
///
/// # Example
///
/// ```
/// use screwgen_firmware_check::check_output;
///
/// let error = check_output("screwgen firmware example\n").unwrap_err();
/// assert!(error.contains("both arms"));
/// ```
pub fn check_output(output: &str) -> Result<Report, String> {
    let mut report = Report::default();
    let mut ik_checked = false;
    let mut done = false;
    for (number, line) in output.lines().enumerate() {
        let context = |error: String| format!("line {}: {error}: {line}", number + 1);
        let sections: Vec<&str> = line.split('|').collect();
        let head: Vec<&str> = sections[0].split_whitespace().collect();
        match head.as_slice() {
            ["kinematics", arm, _dof, theta @ ..] => {
                let theta = parse_numbers(&theta.join(" ")).map_err(context)?;
                let found = match *arm {
                    "ur5" => {
                        report.configurations.0 += 1;
                        check_kinematics(&Ur5, &theta, &sections[1..])
                    }
                    "panda" => {
                        report.configurations.1 += 1;
                        check_kinematics(&Panda, &theta, &sections[1..])
                    }
                    other => Err(format!("unknown arm `{other}`")),
                }
                .map_err(context)?;
                if !found.is_within_bounds() {
                    return Err(context(format!(
                        "f32 deviates from f64 by {:e} (pose) and {:e} (Jacobians), bounds {POSE_BOUND:e} and {JACOBIAN_BOUND:e}",
                        found.pose, found.jacobian
                    )));
                }
                report.deviation = report.deviation.max(found);
            }
            ["ik", "ur5", "6", converged, _iterations] => {
                if *converged != "true" {
                    return Err(context("the solver did not converge".into()));
                }
                let [_, target, solution] = sections.as_slice() else {
                    return Err(context("expected `.. | target θ | solution θ`".into()));
                };
                let as_theta = |text: &str| -> Result<[f64; 6], String> {
                    parse_numbers(text)?
                        .try_into()
                        .map_err(|_| "expected 6 joint values".to_string())
                };
                let target = Ur5.forward_kinematics(&as_theta(target).map_err(context)?);
                let reached = Ur5.forward_kinematics(&as_theta(solution).map_err(context)?);
                let (angle, distance) = pose_distance(&target, &reached);
                let allowed = IK_TOLERANCE + 4.0 * POSE_BOUND;
                if !(angle <= allowed && distance <= allowed) {
                    return Err(context(format!(
                        "the solution is {angle:e} rad and {distance:e} m from the target (allowed {allowed:e})"
                    )));
                }
                report.ik_error = (angle, distance);
                ik_checked = true;
            }
            ["done"] => done = true,
            _ => {}
        }
    }
    if report.configurations.0 == 0 || report.configurations.1 == 0 {
        return Err(format!(
            "expected kinematics lines for both arms, found {} (UR5) and {} (Panda)",
            report.configurations.0, report.configurations.1
        ));
    }
    if !ik_checked {
        return Err("no `ik` line".into());
    }
    if !done {
        return Err("no `done` line: the firmware stopped early".into());
    }
    Ok(report)
}
