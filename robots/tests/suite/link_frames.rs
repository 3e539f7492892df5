//! Every link frame of the Panda at once ([`PandaLinks`]) against the `k`
//! crate's per-link transforms read from the same URDF, and against the
//! hand-written [`Panda`] chain for the flange.

use screwgen::{Chain, Tree};
use screwgen_robots::{Panda, PandaLinks};

const URDF: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/panda.urdf");

#[test]
fn every_link_frame_matches_k() {
    let robot = k::Chain::<f64>::from_urdf_file(URDF).expect("k reads the URDF");
    for seed in 0..5 {
        // Within the limits (k refuses others).
        let limits = Tree::joint_limits(&PandaLinks);
        let theta: [f64; 7] = core::array::from_fn(|i| {
            let [lower, upper] = limits[i].expect("every Panda joint has limits");
            let wave = ((seed as f64 + 1.0) * (i as f64 + 0.5)).sin();
            0.5 * (lower + upper) + 0.45 * (upper - lower) * wave
        });
        robot.set_joint_positions(&theta).unwrap();
        robot.update_transforms();
        let poses = PandaLinks.frame_poses(&theta);
        let spatial = PandaLinks.frame_spatial_jacobians(&theta);
        for (k, name) in PandaLinks::FRAME_NAMES.iter().enumerate() {
            let expected = robot.find_link(name).unwrap().world_transform().unwrap();
            let expected = expected.to_homogeneous();
            let found = poses[k].to_homogeneous();
            let error = (0..16)
                .map(|e| (found[(e / 4, e % 4)] - expected[(e / 4, e % 4)]).abs())
                .fold(0.0, f64::max);
            assert!(error < 1e-12, "{name}: off by {error}");
            // Link k + 1 moves with joints 1..=k + 1 only (link 8 with all 7).
            for column in 0..7 {
                let moves = column <= k;
                assert_eq!(
                    spatial[k].column(column).amax() != 0.0,
                    moves,
                    "{name} {column}"
                );
            }
        }
        let flange = Panda.kinematics(&theta);
        let all = PandaLinks.frame_kinematics(&theta);
        let last = &all[7];
        assert!((last.pose.to_homogeneous() - flange.pose.to_homogeneous()).amax() < 1e-12);
        assert!((last.spatial_jacobian - flange.spatial_jacobian).amax() < 1e-12);
        assert!((last.body_jacobian - flange.body_jacobian).amax() < 1e-12);
    }
}
