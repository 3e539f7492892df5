//! Identify a payload on the UR5 from joint torques.
//!
//! The arm's own inertials are known (here the random physical ones of
//! `tests/data/dynamics/ur5.urdf`); an unknown rigid payload is bolted to
//! the tool flange. Torques are "measured" along random motions (the
//! model's inverse dynamics with the payload, plus Gaussian noise), the
//! arm's own torques are subtracted, and what is left is linear in the
//! payload's ten parameters in the tool frame:
//!
//! τ − τ_arm = Y_p(θ, θ̇, θ̈, g) π_p,   π_p = [m, m c, I_O]
//!
//! stacked over the samples and solved by least squares. The mass and
//! the centre of mass (tool frame) are printed beside the truth.
//!
//! Run: `cargo run -p screwgen-robots --example identify_payload`

use screwgen::nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use screwgen::{DynChain, Inertial};

/// A small deterministic generator (SplitMix64), uniform and Gaussian.
struct Random(u64);

impl Random {
    fn uniform(&mut self, low: f64, high: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        low + (high - low) * ((z >> 11) as f64 / (1u64 << 53) as f64)
    }

    /// Box–Muller.
    fn gaussian(&mut self, sigma: f64) -> f64 {
        let (u, v) = (self.uniform(1e-12, 1.0), self.uniform(0.0, 1.0));
        sigma * (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/dynamics/ur5.urdf");
    let arm = DynChain::<f64>::from_urdf_file(file, "base_link", "tool0")?;
    let n = arm.dof();
    let gravity = Vector3::new(0.0, 0.0, -9.81);

    // The truth: 2.5 kg, its centre 8 cm out along the tool's z and a
    // little off axis, the inertia of a 10 × 8 × 16 cm box.
    let (mass, size) = (2.5, Vector3::new(0.10, 0.08, 0.16));
    let box_inertia = Matrix3::from_diagonal(&Vector3::new(
        size.y * size.y + size.z * size.z,
        size.x * size.x + size.z * size.z,
        size.x * size.x + size.y * size.y,
    )) * (mass / 12.0);
    let payload = Inertial::new(mass, Vector3::new(0.01, -0.02, 0.08), box_inertia);

    // The arm carrying it (the simulator): the payload, moved to the base
    // frame at θ = 0, added to the last body's parameters.
    let mut joints = arm.joints().to_vec();
    let mut last = joints[n - 1].inertial.to_parameters();
    let carried = payload.transformed(arm.home_pose()).to_parameters();
    last.iter_mut().zip(carried).for_each(|(p, c)| *p += c);
    joints[n - 1].inertial = Inertial::from_parameters(&last);
    let carrying = DynChain::new(joints, *arm.home_pose())?;

    let (samples, noise) = (200, 0.05); // σ = 0.05 N·m per joint
    let mut random = Random(23);
    let mut a = DMatrix::zeros(samples * n, 10);
    let mut b = DVector::zeros(samples * n);
    for s in 0..samples {
        let mut draw =
            |scale: f64| -> Vec<f64> { (0..n).map(|_| random.uniform(-scale, scale)).collect() };
        let (q, qd, qdd) = (draw(std::f64::consts::PI), draw(1.0), draw(2.0));
        let measured: DVector<f64> = carrying.inverse_dynamics(&q, &qd, &qdd, &gravity)
            + DVector::from_fn(n, |_, _| random.gaussian(noise));
        let own = arm.inverse_dynamics(&q, &qd, &qdd, &gravity);
        a.view_mut((s * n, 0), (n, 10))
            .copy_from(&arm.payload_regressor(&q, &qd, &qdd, &gravity));
        b.rows_mut(s * n, n).copy_from(&(measured - own));
    }
    let estimate = a.svd(true, true).solve(&b, 1e-12)?;
    let found = Inertial::from_parameters(&core::array::from_fn(|i| estimate[i]));

    println!("payload on the UR5 from {samples} samples, torque noise σ = {noise} N·m");
    println!(
        "mass:           true {:.4} kg, identified {:.4} kg, error {:.2e} kg",
        payload.mass,
        found.mass,
        (found.mass - payload.mass).abs()
    );
    let (c, c_hat) = (payload.center_of_mass, found.center_of_mass);
    println!(
        "centre of mass: true [{:.4}, {:.4}, {:.4}] m, identified [{:.4}, {:.4}, {:.4}] m, error {:.2e} m",
        c.x,
        c.y,
        c.z,
        c_hat.x,
        c_hat.y,
        c_hat.z,
        (c_hat - c).norm()
    );
    println!(
        "inertia about the centre (tool axes): error {:.2e} kg·m² (norm; the truth's is {:.2e})",
        (found.inertia - payload.inertia).norm(),
        payload.inertia.norm()
    );
    Ok(())
}
