//! The firmware's arms: the catalog's UR5 and Panda from their URDFs, in
//! `f32`. The host check (`examples/firmware-check`) compiles this same file
//! (`#[path]`), so both evaluate the same derive; both manifests are two
//! levels below the repository root, so the URDF paths resolve alike.

use screwgen::Kinematics;

/// The catalog's UR5, base flange to tool flange, in `f32`, with its
/// closed-form inverse kinematics (`screwgen::AnalyticIk`) and its dynamics
/// (`screwgen::Dynamics`). The URDF is `robots/tests/data/dynamics/ur5.urdf`:
/// the catalog's `robots/urdf/ur5.urdf` (kinematics only) with the
/// inertials the dynamics tests check against Pinocchio 4.1 (the same
/// joints, so the same kinematics).
#[derive(Kinematics)]
#[chain(
    urdf = "../../robots/tests/data/dynamics/ur5.urdf",
    base = "base_link",
    tip = "tool0",
    scalar = f32,
    analytic_ik,
    dynamics
)]
pub struct Ur5;

/// The catalog's Franka Emika Panda (`robots/urdf/panda.urdf`), link 0 to the
/// flange, in `f32`.
#[derive(Kinematics)]
#[chain(
    urdf = "../../robots/urdf/panda.urdf",
    base = "panda_link0",
    tip = "panda_link8",
    scalar = f32
)]
pub struct Panda;
