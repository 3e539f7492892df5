//! Three made-up 6R arms with no closed form and none of the pairs a 1D search
//! needs, for the 2D-search class of `analytic_ik` (IK-Geo's `gen_six_dof`):
//! the robots suite checks their solutions and the ik-geo benchmark times
//! them against ik-geo's `gen_six_dof` on the same chains.

use screwgen::Kinematics;

/// Six axes in random directions (seed 25) through points on a random walk
/// of 0.15 to 0.35 m steps: no two axes parallel or meeting.
///
/// ```
/// use screwgen::{AnalyticIk, Chain};
/// use screwgen_robots::RandomSixR;
///
/// let target = RandomSixR.forward_kinematics(&[0.3, -0.4, 0.2, -1.9, 0.1, 1.6]);
/// let solutions = RandomSixR.analytic_ik(&target, &[]);
/// assert!(solutions.exact_count() > 0);
/// ```
#[derive(Kinematics)]
#[chain(
    revolute(omega = [-0.21913709750850846, 0.7601344681357691, 0.6116980651003384], q = [0.0, 0.0, 0.0]),
    revolute(omega = [0.8235194308433103, -0.4441758426354568, -0.35287897053039646], q = [-0.0928, 0.1206, 0.0443]),
    revolute(omega = [0.7480870477269357, 0.027738103689648443, 0.6630206381606077], q = [-0.1482, 0.1853, -0.2301]),
    revolute(omega = [-0.04954499811411044, -0.6410785637809433, 0.7658743814898341], q = [-0.0896, 0.3378, -0.38]),
    revolute(omega = [-0.6730302567070243, -0.7347071525766811, -0.08506276217912635], q = [-0.0163, 0.1213, -0.3354]),
    revolute(omega = [0.5535069645795938, -0.6779000119781583, -0.4838198155531635], q = [-0.1897, 0.1468, -0.3293]),
    g0(translation = [0.0038, -0.0236, -0.3756]),
    analytic_ik,
)]
pub struct RandomSixR;

/// The UR5 with its axes tilted by 3 to 6 degrees and its joints moved by
/// 10 to 20 mm (a badly built or badly calibrated one): axes 2, 3, 4 no
/// longer parallel, axes 1 and 2, 5 and 6 no longer meeting, nothing within
/// the 1e-3 tolerance a calibrated arm gets.
///
/// ```
/// use screwgen::{AnalyticIk, Chain};
/// use screwgen_robots::SkewedUr5;
///
/// let target = SkewedUr5.forward_kinematics(&[0.3, -0.4, 0.7, 0.2, -0.5, 0.4]);
/// let solutions = SkewedUr5.analytic_ik(&target, &[]);
/// assert!(solutions.exact_count() > 0);
/// ```
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0.0, 0.0, 1.0], q = [0.0, 0.0, 0.089159]),
    revolute(omega = [0.05986545392310671, 0.9977575653851118, 0.029932726961553354], q = [0.0, 0.13585, 0.099159]),
    revolute(omega = [0.0, 0.996815278536125, -0.07974522228289], q = [0.425, 0.01615, 0.109159]),
    revolute(omega = [0.04981602045910108, 0.9963204091820215, 0.06974242864274151], q = [0.81725, 0.01615, 0.074159]),
    revolute(omega = [0.0895666500845517, -0.03980740003757854, -0.9951850009394633], q = [0.82925, 0.10915, 0.0]),
    revolute(omega = [0.0, 0.9950371902099893, 0.09950371902099893], q = [0.81725, 0.0, 0.014509]),
    g0(translation = [0.81725, 0.19145, 0.014509]),
    analytic_ik,
)]
pub struct SkewedUr5;

/// Six axes in random directions (seed 2026) through points on a random
/// walk of 0.3 to 0.9 m steps: a general 6R arm three times the size of
/// [`RandomSixR`], 2 m across.
///
/// ```
/// use screwgen::{AnalyticIk, Chain};
/// use screwgen_robots::LargeRandomSixR;
///
/// let theta = [0.3, -0.4, 0.2, -1.9, 0.1, 1.6];
/// let target = LargeRandomSixR.forward_kinematics(&theta);
/// let solutions = LargeRandomSixR.analytic_ik(&target, &[]);
/// assert!(solutions.exact_count() > 0);
/// ```
#[derive(Kinematics)]
#[chain(
    revolute(omega = [0.3758642901362452, 0.3490688252457427, -0.8584153951566419], q = [0.0, 0.0, 0.0]),
    revolute(omega = [-0.7022562141214881, -0.26062621647993145, -0.6625029698130496], q = [-0.039, 0.0601, 0.3544]),
    revolute(omega = [0.04414710252397081, 0.6970905986054592, 0.7156226174979524], q = [-0.2971, 0.0647, -0.3613]),
    revolute(omega = [-0.42892930022602566, -0.9025106074114225, -0.038655645350674145], q = [0.0524, 0.2428, -0.7746]),
    revolute(omega = [-0.49998055625236737, -0.042788883719637134, -0.8649789331536352], q = [0.5442, 0.4813, -1.4354]),
    revolute(omega = [-0.18384434487879375, -0.61792221867578, 0.7644431885515685], q = [0.7655, 0.0757, -1.3243]),
    g0(translation = [0.8873, -0.369, -1.0879]),
    analytic_ik,
)]
pub struct LargeRandomSixR;
