//! The dual-arm Baxter ([`Baxter`], both grippers and the head of one tree)
//! against the `k` crate's per-link transforms read from the same URDF, and
//! against central finite differences of its own poses for J^s.

use screwgen::Tree;
use screwgen_robots::Baxter;

const URDF: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/baxter.urdf");

/// The twist ξ with ξ^ = Ġ G⁻¹, [v; ω].
fn vee(m: &screwgen::nalgebra::Matrix4<f64>) -> [f64; 6] {
    [
        m[(0, 3)],
        m[(1, 3)],
        m[(2, 3)],
        m[(2, 1)],
        m[(0, 2)],
        m[(1, 0)],
    ]
}

#[test]
fn both_grippers_and_the_head_match_k_and_differences() {
    let robot = k::Chain::<f64>::from_urdf_file(URDF).expect("k reads the URDF");
    let limits = Tree::joint_limits(&Baxter);
    for seed in 0..6 {
        let theta: [f64; 15] = core::array::from_fn(|i| {
            let [lower, upper] = limits[i].expect("every Baxter joint has limits");
            let wave = ((seed as f64 + 1.3) * (i as f64 + 0.7)).sin();
            0.5 * (lower + upper) + 0.45 * (upper - lower) * wave
        });
        // k orders its joints as it walks the URDF; set them by name.
        for (name, &value) in Baxter::JOINT_NAMES.iter().zip(&theta) {
            let node = robot.find(name).expect("k has the joint");
            node.set_joint_position(value).unwrap();
        }
        robot.update_transforms();
        let (poses, spatial) = Baxter.frame_poses_and_spatial_jacobians(&theta);
        for (frame, name) in Baxter::FRAME_NAMES.iter().enumerate() {
            let expected = robot.find_link(name).unwrap().world_transform().unwrap();
            // k's nalgebra is another version: compare entry by entry.
            let (found, expected) = (poses[frame].to_homogeneous(), expected.to_homogeneous());
            let error = (0..16)
                .map(|e| (found[(e / 4, e % 4)] - expected[(e / 4, e % 4)]).abs())
                .fold(0.0, f64::max);
            // The URDF writes π/2 as 1.57079632679 (4.9e-12 short): screwgen
            // snaps the resulting 4.9e-12 entries to the exact 0 and 1 they
            // stand for, k keeps them, and seven such joints differ by ~2e-11.
            assert!(error < 1e-10, "{name}: pose off by {error}");
            // J^s column i: (∂g/∂θ_i) g⁻¹, by central differences.
            let inverse = poses[frame].to_homogeneous().try_inverse().unwrap();
            for i in 0..15 {
                let h = 1e-6;
                let (mut plus, mut minus) = (theta, theta);
                plus[i] += h;
                minus[i] -= h;
                let derivative = (Baxter.frame_poses(&plus)[frame].to_homogeneous()
                    - Baxter.frame_poses(&minus)[frame].to_homogeneous())
                    / (2.0 * h);
                let twist = vee(&(derivative * inverse));
                for (row, value) in twist.iter().enumerate() {
                    let found = spatial[frame][(row, i)];
                    assert!((found - value).abs() < 1e-8, "{name}: J^s[{row}, {i}]");
                }
            }
        }
        // The arms share no joint: each gripper ignores the head and the other arm.
        let [right, left, head] = spatial;
        for i in 0..15 {
            let (is_head, is_right) = (i == 0, (1..8).contains(&i));
            assert_eq!(
                right.column(i).amax() == 0.0,
                !is_right,
                "right, column {i}"
            );
            assert_eq!(
                left.column(i).amax() == 0.0,
                is_head || is_right,
                "left, column {i}"
            );
            assert_eq!(head.column(i).amax() == 0.0, !is_head, "head, column {i}");
        }
    }
}
