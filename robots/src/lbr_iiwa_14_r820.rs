//! KUKA LBR iiwa 14 R820, a 7R lightweight arm with a spherical shoulder and wrist.
//!
//! Source: KUKA Roboter GmbH, "LBR iiwa 7 R800, LBR iiwa 14 R820
//! Specification" (Spez LBR iiwa), section "Axis data, LBR iiwa 14 R820"
//! (ranges of motion) and the dimension drawing of the LBR iiwa 14 R820: the
//! axes A2, A4, A6 sit 360 mm, 360 + 420 mm and 360 + 420 + 400 mm above the
//! mounting surface, and the flange face (without a media flange) is 126 mm
//! beyond A6. KUKA publishes these lengths, not a DH table; the standard-DH table
//! used here (the usual one for this arm, z_i along A(i+1)) is
//!
//! | joint | θ offset | a (m) | d (m) | α (rad) |
//! |---|---|---|---|---|
//! | A1 | 0 | 0 | 0.36 | -π/2 |
//! | A2 | 0 | 0 | 0 | π/2 |
//! | A3 | 0 | 0 | 0.42 | π/2 |
//! | A4 | 0 | 0 | 0 | -π/2 |
//! | A5 | 0 | 0 | 0.4 | -π/2 |
//! | A6 | 0 | 0 | 0 | π/2 |
//! | A7 | 0 | 0 | 0.126 | 0 |
//!
//! whose joint directions are KUKA's: A1, A3, A5, A7 about +z, A2 and A6
//! about +y, A4 about -y in the upright zero position.
//!
//! Ranges of motion (specification): A1, A3, A5 ±170°; A2, A4, A6 ±120°; A7 ±175°.
//!
//! Frames: the base frame is the robot's base (mounting-surface) frame, z up
//! along A1; the tool frame is the flange frame (DH frame 7), 1.306 m above
//! the base at θ = 0 with the base orientation. The PoE description below
//! was computed from the table at θ = 0.

use screwgen::Kinematics;

/// The KUKA LBR iiwa 14 R820, base frame = mounting-surface frame, tool frame = flange.
///
/// At θ = 0 the arm stands straight up: A1, A3, A5, A7 turn about +z through
/// the base axis; A2 about +y at z = 0.36 m, A4 about -y at z = 0.78 m, A6
/// about +y at z = 1.18 m. The flange is at (0, 0, 1.306) m with the base
/// orientation.
///
/// Data: KUKA's published link lengths and axis ranges (see the module source).
///
/// ```
/// use screwgen::Chain;
/// use screwgen_robots::LbrIiwa14R820;
///
/// let pose = LbrIiwa14R820.forward_kinematics(&[0.0; 7]);
/// assert!((pose.translation.z - 1.306).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Kinematics)]
#[chain(
    revolute(
        omega = [0, 0, 1],
        q = [0, 0, 0],
        name = "a1",
        limits = [-2.9670597283903604, 2.9670597283903604],
    ),
    revolute(
        omega = [0, 1, 0],
        q = [0, 0, 0.36],
        name = "a2",
        limits = [-2.0943951023931953, 2.0943951023931953],
    ),
    revolute(
        omega = [0, 0, 1],
        q = [0, 0, 0],
        name = "a3",
        limits = [-2.9670597283903604, 2.9670597283903604],
    ),
    revolute(
        omega = [0, -1, 0],
        q = [0, 0, 0.36 + 0.42],
        name = "a4",
        limits = [-2.0943951023931953, 2.0943951023931953],
    ),
    revolute(
        omega = [0, 0, 1],
        q = [0, 0, 0],
        name = "a5",
        limits = [-2.9670597283903604, 2.9670597283903604],
    ),
    revolute(
        omega = [0, 1, 0],
        q = [0, 0, 0.36 + 0.42 + 0.4],
        name = "a6",
        limits = [-2.0943951023931953, 2.0943951023931953],
    ),
    revolute(
        omega = [0, 0, 1],
        q = [0, 0, 0],
        name = "a7",
        limits = [-3.0543261909900767, 3.0543261909900767],
    ),
    g0(
        rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
        translation = [0, 0, 0.36 + 0.42 + 0.4 + 0.126],
    ),
    analytic_ik(free = ["a3"]),
)]
pub struct LbrIiwa14R820;
