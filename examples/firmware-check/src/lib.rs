//! The host side of the firmware example (`examples/firmware`): the same
//! catalog arms in `f64` as the oracle, the bound on the `f32` error that the
//! guide states (docs/guide/firmware.md), and the check of what the firmware printed under QEMU.
//!
//! The bound comes from [`measure`]: the largest |f32 − f64| of every entry of
//! g_e, J^s and J^b over 10⁴ random configurations within the joint limits,
//! with both evaluations at the same (f32-representable) θ, so only the f32
//! arithmetic and sin/cos are measured. The closed-form UR5 IK's bound comes
//! from [`measure_analytic`]: every `f32` solution of 10⁴ targets against the
//! `f64` one of its branch. The UR5's dynamics' bound comes from
//! [`measure_dynamics`]: g(θ) and τ over 10⁴ random states.

use screwgen::nalgebra::{SVector, Vector3};
use screwgen::{
    AnalyticIk, Branch, Chain, Dynamics, IkSolutionEntry, Kinematics, PoseAndJacobians, Se3,
};

// The workspace's seeded generator (configurations within the limits).
use screwgen_testkit::Rng;

/// The firmware's UR5 URDF (the catalog's kinematics, the inertials of
/// `robots/tests/data/dynamics/ur5.urdf`) in `f64`, with its closed-form
/// inverse kinematics and its dynamics: the oracle.
#[derive(Kinematics)]
#[chain(
    urdf = "../../robots/tests/data/dynamics/ur5.urdf",
    base = "base_link",
    tip = "tool0",
    analytic_ik,
    dynamics
)]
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
// `#[path]`: the firmware is a workspace of its own, built for a Cortex-M
// target, so its arms cannot be a dependency; both builds read one file.
#[path = "../../firmware/src/arms.rs"]
pub mod single;

/// Bound on |f32 − f64| of each entry of g_e (the rotation, and the
/// translation in metres) for UR5 and Panda: about three times the largest
/// deviation [`measure`] finds (2.4e−7, Panda; docs/guide/firmware.md has the table).
pub const POSE_BOUND: f64 = 1.0e-6;

/// Bound on |f32 − f64| of each entry of J^s and J^b (linear rows in metres
/// per radian, angular rows dimensionless): about three times the largest
/// deviation [`measure`] finds (2.9e−7, Panda).
pub const JACOBIAN_BOUND: f64 = 1.0e-6;

/// Bound on |f32 − f64| of each entry of the UR5's gravity torques g(θ) and
/// inverse dynamics τ (N·m), over the states of [`measure_dynamics`]
/// (|τ| up to 193 N·m): about 3.5 times the largest deviation it finds,
/// 5.6e−5 N·m, a relative 3e−7 (docs/guide/firmware.md has the table).
pub const TORQUE_BOUND: f64 = 2.0e-4;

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
    let mut rng = Rng::new(seed);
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

/// The largest |f32 − f64| of the entries of the UR5's g(θ) and τ (N·m).
///
/// # Example
///
/// ```
/// use screwgen_firmware_check::{TorqueDeviation, TORQUE_BOUND};
///
/// let a = TorqueDeviation { gravity: 1e-6, inverse: 3e-6 };
/// assert!(a.is_within_bounds());
/// assert!(!TorqueDeviation { inverse: 2.0 * TORQUE_BOUND, ..a }.is_within_bounds());
/// assert!(!TorqueDeviation { gravity: f64::NAN, ..a }.is_within_bounds());
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TorqueDeviation {
    /// Over the N entries of g(θ).
    pub gravity: f64,
    /// Over the N entries of τ.
    pub inverse: f64,
}

impl TorqueDeviation {
    /// The entry-wise larger of the two (NaN wins).
    pub fn max(self, other: TorqueDeviation) -> TorqueDeviation {
        TorqueDeviation {
            gravity: larger(self.gravity, other.gravity),
            inverse: larger(self.inverse, other.inverse),
        }
    }

    /// Whether both are within [`TORQUE_BOUND`] (false for NaN).
    pub fn is_within_bounds(&self) -> bool {
        self.gravity <= TORQUE_BOUND && self.inverse <= TORQUE_BOUND
    }
}

/// What [`measure_dynamics`] found.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DynamicsMeasurement {
    /// The largest deviation.
    pub deviation: TorqueDeviation,
    /// The largest |τ| (and |g(θ)|) entry in `f64` over the states (N·m):
    /// the scale the deviation is relative to.
    pub largest_torque: f64,
}

/// The UR5's g(θ) and τ at one state in `f32` (`single::Ur5`) against
/// `f64` ([`Ur5`]), the `f64` state the `f32` one widened.
fn dynamics_deviation(
    theta: &[f32; 6],
    theta_dot: &[f32; 6],
    theta_ddot: &[f32; 6],
    gravity: &[f32; 3],
) -> (TorqueDeviation, f64) {
    let widen = |v: &[f32; 6]| v.map(f64::from);
    let g32 = Vector3::from(*gravity);
    let g64 = g32.cast::<f64>();
    let hold = Ur5.gravity_torques(&widen(theta), &g64);
    let tau = Ur5.inverse_dynamics(&widen(theta), &widen(theta_dot), &widen(theta_ddot), &g64);
    let entries = |v: SVector<f32, 6>| v.iter().map(|&x| f64::from(x)).collect::<Vec<_>>();
    let deviation = TorqueDeviation {
        gravity: largest_difference(
            &entries(single::Ur5.gravity_torques(theta, &g32)),
            hold.iter().copied(),
        ),
        inverse: largest_difference(
            &entries(single::Ur5.inverse_dynamics(theta, theta_dot, theta_ddot, &g32)),
            tau.iter().copied(),
        ),
    };
    (deviation, hold.amax().max(tau.amax()))
}

/// The largest deviation of the `f32` UR5's gravity torques and inverse
/// dynamics from the `f64` ones over `samples` states (seeded): θ within
/// the limits, θ̇ uniform within ±3.15 rad/s (the UR5's velocity limit),
/// θ̈ within ±10 rad/s², gravity of 9.81 m/s² in a uniformly random
/// direction; each drawn in `f64` and rounded to `f32`, both evaluations at
/// the same numbers.
///
/// # Example
///
/// ```
/// use screwgen_firmware_check::measure_dynamics;
///
/// let found = measure_dynamics(100, 3);
/// assert!(found.deviation.is_within_bounds());
/// assert!(found.deviation.inverse > 0.0); // f32 is not f64
/// ```
pub fn measure_dynamics(samples: usize, seed: u64) -> DynamicsMeasurement {
    let mut rng = Rng::new(seed);
    let limits = Ur5.joint_limits();
    let mut found = DynamicsMeasurement::default();
    for _ in 0..samples {
        let theta = rng.within(&limits).map(|angle| angle as f32);
        let theta_dot: [f32; 6] = core::array::from_fn(|_| rng.uniform(-3.15, 3.15) as f32);
        let theta_ddot: [f32; 6] = core::array::from_fn(|_| rng.uniform(-10.0, 10.0) as f32);
        // A uniform direction: z uniform in [−1, 1], the azimuth uniform.
        let z = rng.uniform(-1.0, 1.0);
        let azimuth = rng.uniform(0.0, core::f64::consts::TAU);
        let r = (1.0 - z * z).sqrt();
        let gravity = [r * azimuth.cos(), r * azimuth.sin(), z].map(|c| (9.81 * c) as f32);
        let (deviation, largest) = dynamics_deviation(&theta, &theta_dot, &theta_ddot, &gravity);
        found.deviation = found.deviation.max(deviation);
        found.largest_torque = found.largest_torque.max(largest);
    }
    found
}

/// The angle of the rotation between the orientations of `a` and `b` and the
/// distance between their origins.
fn pose_distance(a: &Se3<f64>, b: &Se3<f64>) -> (f64, f64) {
    let relative = a.rotation.transpose() * b.rotation;
    let cos = ((relative.trace() - 1.0) / 2.0).clamp(-1.0, 1.0);
    (cos.acos(), (a.translation - b.translation).norm())
}

/// Bound on |θ_f32 − θ_f64| × σ_min (radians, modulo 2π) of every joint of
/// every closed-form UR5 solution, the `f32` one matched to the `f64` one of
/// the same target by its branch, where σ_min is the smallest singular value
/// of J^s at the `f64` solution (mixed units, as J^s): the angle error grows
/// as 1/σ_min towards a singularity (θ5 = 0, a stretched elbow, the wrist
/// centre on axis 1), where either precision divides by a small number.
/// About four times the largest [`measure_analytic`] finds (2.6e−7).
pub const ANALYTIC_ANGLE_SCALE: f64 = 1.0e-6;

/// Bound on the pose error of a closed-form `f32` UR5 solution: the rotation
/// angle (rad) and the distance (m) between the `f64` forward kinematics of
/// its angles and of the matched `f64` solution's (for an exact solution,
/// the target itself to 1e−10). About 2.7 times the largest
/// [`measure_analytic`] finds (1.9e−5).
pub const ANALYTIC_POSE_BOUND: f64 = 5.0e-5;

/// How far `f32` closed-form solutions are from their `f64` ones.
///
/// # Example
///
/// ```
/// use screwgen_firmware_check::AnalyticDeviation;
///
/// let a = AnalyticDeviation { angle: 1e-3, scaled_angle: 3e-7, pose: 3e-6 };
/// assert!(a.is_within_bounds());
/// assert!(!AnalyticDeviation { scaled_angle: 1e-5, ..a }.is_within_bounds());
/// assert!(!AnalyticDeviation { pose: f64::NAN, ..a }.is_within_bounds());
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AnalyticDeviation {
    /// The largest |θ_f32 − θ_f64| over the joints (rad, modulo 2π).
    pub angle: f64,
    /// The largest |θ_f32 − θ_f64| × σ_min(J^s(θ_f64)).
    pub scaled_angle: f64,
    /// The larger of the rotation angle (rad) and the distance (m) between
    /// the poses the two solutions reach (by `f64` forward kinematics).
    pub pose: f64,
}

/// The larger, NaN if either is.
fn larger(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.max(b)
    }
}

impl AnalyticDeviation {
    /// The entry-wise larger of the two (NaN wins).
    pub fn max(self, other: AnalyticDeviation) -> AnalyticDeviation {
        AnalyticDeviation {
            angle: larger(self.angle, other.angle),
            scaled_angle: larger(self.scaled_angle, other.scaled_angle),
            pose: larger(self.pose, other.pose),
        }
    }

    /// Whether the scaled angle and the pose are within
    /// [`ANALYTIC_ANGLE_SCALE`] and [`ANALYTIC_POSE_BOUND`] (false for NaN).
    pub fn is_within_bounds(&self) -> bool {
        self.scaled_angle <= ANALYTIC_ANGLE_SCALE && self.pose <= ANALYTIC_POSE_BOUND
    }
}

/// |a − b| modulo 2π.
fn angle_difference(a: f64, b: f64) -> f64 {
    let turn = core::f64::consts::TAU;
    let difference = a - b;
    (difference - turn * (difference / turn).round()).abs()
}

/// Matches every `f32` solution (widened) to the `f64` solution of the same
/// target with its branch: the same number of solutions, each branch once,
/// the same exact/least-squares flag; then how far apart they are.
///
/// # Example
///
/// ```
/// use screwgen::{AnalyticIk, Branch, Chain};
/// use screwgen_firmware_check::{compare_solutions, Ur5};
///
/// let target = Ur5.forward_kinematics(&[0.3, -1.1, 1.4, -0.6, 1.2, 0.4]);
/// let solutions = Ur5.analytic_ik(&target, &[]);
/// let same = compare_solutions(solutions.entries(), solutions.entries()).unwrap();
/// assert_eq!(same.angle, 0.0);
/// let mut moved = solutions.entries().to_vec();
/// moved[0].theta[5] += 1e-3;
/// assert!(!compare_solutions(&moved, solutions.entries()).unwrap().is_within_bounds());
/// assert!(compare_solutions(&solutions.entries()[1..], solutions.entries()).is_err());
/// ```
pub fn compare_solutions(
    single: &[IkSolutionEntry<f64, 6>],
    reference: &[IkSolutionEntry<f64, 6>],
) -> Result<AnalyticDeviation, String> {
    Ok(matched_deviations(single, reference)?
        .into_iter()
        .fold(AnalyticDeviation::default(), |a, (b, _)| a.max(b)))
}

/// [`compare_solutions`] per solution: its deviation and the matched `f64` one.
fn matched_deviations<'a>(
    single: &[IkSolutionEntry<f64, 6>],
    reference: &'a [IkSolutionEntry<f64, 6>],
) -> Result<Vec<(AnalyticDeviation, &'a IkSolutionEntry<f64, 6>)>, String> {
    if single.len() != reference.len() {
        return Err(format!(
            "{} solutions in f32, {} in f64",
            single.len(),
            reference.len()
        ));
    }
    let mut used = vec![false; reference.len()];
    let mut found = Vec::with_capacity(single.len());
    for entry in single {
        let Some(k) =
            (0..reference.len()).find(|&k| !used[k] && reference[k].branch == entry.branch)
        else {
            return Err(format!(
                "branch {:?} not among the f64 solutions",
                entry.branch
            ));
        };
        used[k] = true;
        let matched = &reference[k];
        if matched.exact != entry.exact {
            return Err(format!(
                "branch {:?}: exact {} in f32, {} in f64",
                entry.branch, entry.exact, matched.exact
            ));
        }
        let angle = (0..6)
            .map(|i| angle_difference(entry.theta[i], matched.theta[i]))
            .fold(0.0, larger);
        let sigma = Ur5.spatial_jacobian(&matched.theta).singular_values().min();
        let (rotation, distance) = pose_distance(
            &Ur5.forward_kinematics(&entry.theta),
            &Ur5.forward_kinematics(&matched.theta),
        );
        found.push((
            AnalyticDeviation {
                angle,
                scaled_angle: angle * sigma,
                pose: larger(rotation, distance),
            },
            matched,
        ));
    }
    Ok(found)
}

/// The `f64` target for `f32` pose numbers: the rotation projected onto the
/// nearest rotation matrix (the `f32` one is orthonormal to about 1e−7 only,
/// and the `f64` closed form would call every solution of it least-squares),
/// the translation as is.
///
/// # Example
///
/// ```
/// use screwgen::nalgebra::{Matrix3, Vector3};
/// use screwgen::Se3;
/// use screwgen_firmware_check::oracle_target;
///
/// let almost = Se3::from_parts(Matrix3::identity() * (1.0 + 1e-7), Vector3::x());
/// let target = oracle_target(&almost);
/// assert!((target.rotation - Matrix3::identity()).amax() < 1e-12);
/// assert_eq!(target.translation, Vector3::x());
/// ```
pub fn oracle_target(pose: &Se3<f64>) -> Se3<f64> {
    let rotation = screwgen::nalgebra::Rotation3::from_matrix_eps(
        &pose.rotation,
        1e-15,
        100,
        screwgen::nalgebra::Rotation3::identity(),
    );
    Se3::from_parts(rotation.into_inner(), pose.translation)
}

/// The `f64` entries of `f32` solutions.
fn widen_entries(entries: &[IkSolutionEntry<f32, 6>]) -> Vec<IkSolutionEntry<f64, 6>> {
    entries
        .iter()
        .map(|e| IkSolutionEntry {
            theta: e.theta.map(f64::from),
            exact: e.exact,
            branch: e.branch,
        })
        .collect()
}

/// What [`measure_analytic`] found.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct AnalyticMeasurement {
    /// Targets solved.
    pub targets: usize,
    /// Solutions compared.
    pub solutions: usize,
    /// Targets whose `f32` and `f64` solution sets did not match (count,
    /// branches or flags: a target within rounding of a singularity).
    pub mismatched: usize,
    /// The largest, over the unmatched targets, of the smallest σ_min(J^s)
    /// of their `f64` solutions: how close to a singularity they all are.
    pub mismatched_smallest_singular_value: f64,
    /// The largest deviation over the matched targets.
    pub deviation: AnalyticDeviation,
    /// The largest pose deviation of an exact solution and of a
    /// least-squares one.
    pub pose_exact_and_least_squares: (f64, f64),
    /// The largest angle deviations, sorted descending (the ten worst).
    pub worst_angles: Vec<f64>,
}

/// The closed-form UR5 solutions in `f32` (`single::Ur5`) against `f64`
/// ([`Ur5`]) over `samples` targets: the poses (in `f32`) of configurations
/// drawn within the limits (seeded), each solved in both precisions from
/// the same `f32` numbers.
///
/// # Example
///
/// ```
/// use screwgen_firmware_check::measure_analytic;
///
/// let found = measure_analytic(100, 15);
/// assert!(found.solutions >= 700);
/// assert!(found.deviation.pose > 0.0); // f32 is not f64
/// ```
pub fn measure_analytic(samples: usize, seed: u64) -> AnalyticMeasurement {
    let mut rng = Rng::new(seed);
    let limits = Ur5.joint_limits();
    let mut found = AnalyticMeasurement::default();
    let mut angles = Vec::new();
    for _ in 0..samples {
        let theta32 = rng.within(&limits).map(|angle| angle as f32);
        let target32 = single::Ur5.forward_kinematics(&theta32);
        let target64 = oracle_target(&Se3::from_parts(
            target32.rotation.cast(),
            target32.translation.cast(),
        ));
        let solutions32 = single::Ur5.analytic_ik(&target32, &[]);
        let solutions64 = Ur5.analytic_ik(&target64, &[]);
        found.targets += 1;
        match matched_deviations(&widen_entries(solutions32.entries()), solutions64.entries()) {
            Ok(matched) => {
                found.solutions += matched.len();
                let mut largest = AnalyticDeviation::default();
                for (deviation, entry) in matched {
                    largest = largest.max(deviation);
                    let pose = if entry.exact {
                        &mut found.pose_exact_and_least_squares.0
                    } else {
                        &mut found.pose_exact_and_least_squares.1
                    };
                    *pose = pose.max(deviation.pose);
                }
                found.deviation = found.deviation.max(largest);
                angles.push(largest.angle);
            }
            Err(_) => {
                found.mismatched += 1;
                let sigma = solutions64
                    .iter()
                    .map(|theta| Ur5.spatial_jacobian(theta).singular_values().min())
                    .fold(f64::INFINITY, f64::min);
                found.mismatched_smallest_singular_value =
                    found.mismatched_smallest_singular_value.max(sigma);
            }
        }
    }
    angles.sort_by(|a, b| b.total_cmp(a));
    angles.truncate(10);
    found.worst_angles = angles;
    found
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
    /// `analytic` targets and `solution` lines checked.
    pub analytic: (usize, usize),
    /// The largest deviation of their solutions from the `f64` ones.
    pub analytic_deviation: AnalyticDeviation,
    /// `dynamics` lines checked.
    pub dynamics: usize,
    /// The largest deviation of their g(θ) and τ from the `f64` ones.
    pub torque_deviation: TorqueDeviation,
}

/// One `analytic` target as printed: its line, its pose numbers, the count
/// it announced, and its `solution` lines.
struct PrintedTarget {
    line: usize,
    pose: Vec<f64>,
    count: usize,
    solutions: Vec<IkSolutionEntry<f64, 6>>,
}

/// `true` or `false`.
fn parse_flag(text: &str) -> Result<bool, String> {
    text.parse()
        .map_err(|_| format!("not `true` or `false`: `{text}`"))
}

/// A branch stage's root: `1`, `-1` or `0`.
fn parse_root(text: &str) -> Result<i8, String> {
    match text.parse() {
        Ok(root @ -1..=1) => Ok(root),
        _ => Err(format!("not a branch root: `{text}`")),
    }
}

/// Checks one printed target's solutions against the `f64` closed form of
/// the same pose.
fn check_analytic(target: &PrintedTarget) -> Result<AnalyticDeviation, String> {
    let context = |error: String| format!("the analytic target on line {}: {error}", target.line);
    let numbers: [f64; 12] = target.pose.as_slice().try_into().map_err(|_| {
        context(format!(
            "expected 12 pose numbers, found {}",
            target.pose.len()
        ))
    })?;
    if target.solutions.len() != target.count {
        return Err(context(format!(
            "announced {} solutions, printed {}",
            target.count,
            target.solutions.len()
        )));
    }
    let pose = Se3::from_parts(
        screwgen::nalgebra::Matrix3::from_row_slice(&numbers[..9]),
        screwgen::nalgebra::Vector3::from_column_slice(&numbers[9..]),
    );
    let reference = Ur5.analytic_ik(&oracle_target(&pose), &[]);
    let found = compare_solutions(&target.solutions, reference.entries()).map_err(context)?;
    if !found.is_within_bounds() {
        return Err(context(format!(
            "f32 solutions {:e} rad from the f64 ones ({:e} times σ_min, bound {ANALYTIC_ANGLE_SCALE:e}), \
             reaching {:e} (rad and m) from them (bound {ANALYTIC_POSE_BOUND:e})",
            found.angle, found.scaled_angle, found.pose
        )));
    }
    Ok(found)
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

/// One printed `dynamics` line's sections, `θ | θ̇ | θ̈ | gravity | g(θ) | τ`,
/// against the `f64` UR5 at the same state.
fn check_dynamics(sections: &[&str]) -> Result<TorqueDeviation, String> {
    let [theta, theta_dot, theta_ddot, gravity, hold, tau] = sections else {
        return Err("expected `θ | θ̇ | θ̈ | gravity | g(θ) | τ`".into());
    };
    let six = |text: &str| -> Result<[f32; 6], String> {
        let values = parse_numbers(text)?;
        let found = values.len();
        let values: Vec<f32> = values.into_iter().map(|v| v as f32).collect();
        values
            .try_into()
            .map_err(|_| format!("expected 6 values, found {found}"))
    };
    let gravity: [f32; 3] = parse_numbers(gravity)?
        .into_iter()
        .map(|v| v as f32)
        .collect::<Vec<_>>()
        .try_into()
        .map_err(|_| "expected 3 gravity components".to_string())?;
    let (theta, theta_dot, theta_ddot) = (six(theta)?, six(theta_dot)?, six(theta_ddot)?);
    let (hold, tau) = (six(hold)?.map(f64::from), six(tau)?.map(f64::from));
    let g64 = Vector3::from(gravity).cast::<f64>();
    let widen = |v: &[f32; 6]| v.map(f64::from);
    Ok(TorqueDeviation {
        gravity: largest_difference(
            &hold,
            Ur5.gravity_torques(&widen(&theta), &g64).iter().copied(),
        ),
        inverse: largest_difference(
            &tau,
            Ur5.inverse_dynamics(
                &widen(&theta),
                &widen(&theta_dot),
                &widen(&theta_ddot),
                &g64,
            )
            .iter()
            .copied(),
        ),
    })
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
/// of the `f64` oracle at the same θ, at least one line per arm, every
/// `dynamics` line's g(θ) and τ within [`TORQUE_BOUND`] of the `f64` UR5's
/// at the same state (at least one line), the `ik`
/// line converged with its solution's f64 pose within the solver's
/// tolerance (plus the f32 error) of the target's, every `analytic` target's
/// `solution` lines matched to the `f64` closed form of the same pose
/// within [`ANALYTIC_ANGLE_SCALE`] and [`ANALYTIC_POSE_BOUND`] (exact and
/// least-squares ones among them), and the final `done`.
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
    let mut targets: Vec<PrintedTarget> = Vec::new();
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
            ["dynamics", "ur5", "6", theta @ ..] => {
                let mut all = vec![theta.join(" ")];
                all.extend(sections[1..].iter().map(|s| s.to_string()));
                let all: Vec<&str> = all.iter().map(String::as_str).collect();
                let found = check_dynamics(&all).map_err(context)?;
                if !found.is_within_bounds() {
                    return Err(context(format!(
                        "f32 torques deviate from f64 by {:e} (g) and {:e} (τ) N·m, bound {TORQUE_BOUND:e}",
                        found.gravity, found.inverse
                    )));
                }
                report.torque_deviation = report.torque_deviation.max(found);
                report.dynamics += 1;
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
            ["analytic", "ur5", _k, count] => {
                let count = count
                    .parse()
                    .map_err(|_| context(format!("not a count: `{count}`")))?;
                let pose =
                    parse_numbers(sections.get(1).copied().unwrap_or_default()).map_err(context)?;
                targets.push(PrintedTarget {
                    line: number + 1,
                    pose,
                    count,
                    solutions: Vec::new(),
                });
            }
            ["solution", "ur5", _k, exact, shoulder, elbow, wrist] => {
                let Some(target) = targets.last_mut() else {
                    return Err(context("a solution before any `analytic` line".into()));
                };
                let branch = Branch {
                    shoulder: parse_root(shoulder).map_err(context)?,
                    elbow: parse_root(elbow).map_err(context)?,
                    wrist: parse_root(wrist).map_err(context)?,
                };
                let theta: [f64; 6] = parse_numbers(sections.get(1).copied().unwrap_or_default())
                    .map_err(context)?
                    .try_into()
                    .map_err(|_| context("expected 6 joint values".into()))?;
                target.solutions.push(IkSolutionEntry {
                    theta,
                    exact: parse_flag(exact).map_err(context)?,
                    branch,
                });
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
    for target in &targets {
        report.analytic_deviation = report.analytic_deviation.max(check_analytic(target)?);
        report.analytic.0 += 1;
        report.analytic.1 += target.solutions.len();
    }
    let least_squares = targets
        .iter()
        .flat_map(|t| &t.solutions)
        .filter(|s| !s.exact)
        .count();
    if report.analytic.1 == 0 || least_squares == 0 || least_squares == report.analytic.1 {
        return Err(format!(
            "expected exact and least-squares analytic solutions, found {} in all, {least_squares} least-squares",
            report.analytic.1
        ));
    }
    if report.dynamics == 0 {
        return Err("no `dynamics` line".into());
    }
    if !ik_checked {
        return Err("no `ik` line".into());
    }
    if !done {
        return Err("no `done` line: the firmware stopped early".into());
    }
    Ok(report)
}
