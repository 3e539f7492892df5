//! # screwgen-robots
//!
//! A catalog of serial robot arms described for `#[derive(screwgen::Kinematics)]`,
//! one module per robot, each citing the published data it was built from.
//!
//! Every robot is a product-of-exponentials chain
//! g_e(θ) = exp(ξ_1 θ_1) ... exp(ξ_n θ_n) g0, with twists ξ = [v; ω] (linear
//! part first) taken at θ = 0 in the base frame. The real arms (UR5, UR10,
//! Franka Emika Panda, KUKA LBR iiwa 14 R820, Omron/Adept Cobra s600) are unit
//! structs with constant geometry; their PoE descriptions were computed from
//! the manufacturer's Denavit–Hartenberg table at θ = 0, so that the base
//! frame is the DH base frame, the tool frame is the DH flange frame, and the
//! joint variables are the table's (θ_i, or d_i for a prismatic joint, with
//! the table's zero). The two teaching
//! examples ([`PlanarRR`], [`StanfordArm`]) keep their link lengths as fields.
//!
//! | type | joints | source |
//! |---|---|---|
//! | [`PlanarRR`] | RR | lecture notes, example 1 |
//! | [`StanfordArm`] | RRPRRR | lecture notes, example 2, with the errata |
//! | [`Ur5`] | 6R | Universal Robots, DH parameters (CB3 UR5) |
//! | [`Ur10`] | 6R | Universal Robots, DH parameters (CB3 UR10) |
//! | [`Panda`] | 7R | Franka Emika FCI documentation, modified DH incl. flange |
//! | [`LbrIiwa14R820`] | 7R | KUKA LBR iiwa 14 R820 specification |
//! | [`CobraS600`] | RRPR | Omron/Adept Cobra s600 specifications |
//!
//! And whole robots, kinematic trees with several frames at once
//! (`screwgen::Tree`), generated from URDF files with `frames = [..]`:
//!
//! | type | joints | frames | source |
//! |---|---|---|---|
//! | [`G1`] | 29R | both hands, both feet, head | Unitree `g1_29dof.urdf` |
//! | [`PandaLinks`] | 7R | `panda_link1` to `panda_link8` | `urdf/panda.urdf` |
//! | [`Robotiq2f85`] | 1R + 5 mimic | both pads, both spring links | `google-research/ravens` |
//!
//! ```
//! use screwgen::Chain;
//! use screwgen_robots::Ur5;
//!
//! let pose = Ur5.forward_kinematics(&[0.0; 6]);
//! // The UR5 flange at the zero configuration, in the DH base frame.
//! assert!((pose.translation.x - (-0.81725)).abs() < 1e-12);
//! assert_eq!(Ur5::JOINT_NAMES[0], "shoulder_pan");
//! ```
//!
//! ## Description files
//!
//! The real arms are also described by URDF files in `urdf/` (`ur5.urdf`,
//! `ur10.urdf`, `panda.urdf`, `iiwa14.urdf`, `cobra_s600.urdf`), written
//! from the same published data with the same base and tool frames, and the
//! UR5 by `toml/ur5.toml` in the chain schema (the run-time evaluator's
//! serde format). The derive reads them at compile time; the tests check
//! that each gives the hand-written chain, and the URDFs against the `k`
//! crate's forward kinematics (`tests/suite/description_files.rs`):
//!
//! ```
//! use screwgen::{Chain, Kinematics};
//! use screwgen_robots::{Panda, Ur5};
//!
//! /// Paths are relative to the crate's Cargo.toml.
//! #[derive(Kinematics)]
//! #[chain(urdf = "urdf/panda.urdf", base = "panda_link0", tip = "panda_link8")]
//! struct PandaFromUrdf;
//!
//! #[derive(Kinematics)]
//! #[chain(file = "toml/ur5.toml")]
//! struct Ur5FromToml;
//!
//! let theta = [0.1, -0.4, 0.3, -1.9, 0.2, 1.4, -0.5];
//! let difference = PandaFromUrdf.forward_kinematics(&theta).to_homogeneous()
//!     - Panda.forward_kinematics(&theta).to_homogeneous();
//! assert!(difference.amax() < 1e-12);
//! assert_eq!(PandaFromUrdf::JOINT_NAMES[0], "panda_joint1"); // the URDF's names
//!
//! let theta = [0.3, -1.1, 0.8, 0.2, -0.6, 1.0];
//! let difference = Ur5FromToml.body_jacobian(&theta) - Ur5.body_jacobian(&theta);
//! assert!(difference.amax() < 1e-12);
//! ```
#![no_std]
#![warn(missing_docs)]

mod cobra_s600;
mod general_arms;
mod lbr_iiwa_14_r820;
mod panda;
mod planar_rr;
mod search_arms;
mod stanford;
mod trees;
mod ur10;
mod ur5;

pub use cobra_s600::CobraS600;
pub use general_arms::{LargeRandomSixR, RandomSixR, SkewedUr5};
pub use lbr_iiwa_14_r820::LbrIiwa14R820;
pub use panda::Panda;
pub use planar_rr::PlanarRR;
pub use search_arms::{OffsetPanda, ParallelElbow};
pub use stanford::StanfordArm;
pub use trees::{Baxter, PandaLinks, Robotiq2f85, G1};
pub use ur10::Ur10;
pub use ur5::Ur5;
