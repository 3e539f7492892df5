//! Rigid-body oracles written from the definitions, independent of
//! screwgen's own mathematics: the so(3) and se(3) hat and vee maps, 4 × 4
//! homogeneous transforms, the adjoint (twists ordered [v; ω]), rotations
//! about the coordinate axes, and the matrix exponential by its series.
//!
//! ```
//! use nalgebra::{Matrix4, Vector3, Vector6};
//! use screwgen_testkit::se3::{adjoint, expm, hat, homogeneous, rot_z, vee};
//!
//! // exp of a twist about z through the origin is the rotation about z.
//! let xi = Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.3);
//! let g = expm(&hat(&xi));
//! screwgen_testkit::assert_close(&g, &homogeneous(&rot_z(0.3), &Vector3::zeros()), 1e-15, "g");
//! screwgen_testkit::assert_close(&vee(&hat(&xi)), &xi, 0.0, "vee");
//! // Ad_g ξ = (g ξ^ g⁻¹)^∨.
//! let moved = adjoint(&g) * xi;
//! screwgen_testkit::assert_close(&moved, &xi, 1e-15, "Ad");
//! let _: Matrix4<f64> = g;
//! ```

use nalgebra::{Matrix3, Matrix4, Matrix6, SMatrix, Vector3, Vector6};

/// The skew-symmetric matrix w^ with w^ x = w × x.
pub fn skew(w: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0)
}

/// The 4 × 4 matrix of the twist [v; ω]: [[ω^, v], [0, 0]].
pub fn hat(twist: &Vector6<f64>) -> Matrix4<f64> {
    let v = Vector3::new(twist[0], twist[1], twist[2]);
    let w = Vector3::new(twist[3], twist[4], twist[5]);
    let mut m = Matrix4::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&skew(&w));
    m.fixed_view_mut::<3, 1>(0, 3).copy_from(&v);
    m
}

/// The inverse of [`hat`] on the se(3) part of a 4 × 4 matrix: [v; ω] with
/// v the top-right column and ω = (m32, m13, m21). The skew part is
/// symmetrized first, so a finite-difference estimate is read fairly.
pub fn vee(m: &Matrix4<f64>) -> Vector6<f64> {
    Vector6::new(
        m[(0, 3)],
        m[(1, 3)],
        m[(2, 3)],
        0.5 * (m[(2, 1)] - m[(1, 2)]),
        0.5 * (m[(0, 2)] - m[(2, 0)]),
        0.5 * (m[(1, 0)] - m[(0, 1)]),
    )
}

/// The rotation block R of g = [[R, p], [0, 1]].
pub fn rotation_of(g: &Matrix4<f64>) -> Matrix3<f64> {
    g.fixed_view::<3, 3>(0, 0).into_owned()
}

/// The translation p of g = [[R, p], [0, 1]].
pub fn translation_of(g: &Matrix4<f64>) -> Vector3<f64> {
    g.fixed_view::<3, 1>(0, 3).into_owned()
}

/// [[R, p], [0, 1]].
pub fn homogeneous(rotation: &Matrix3<f64>, translation: &Vector3<f64>) -> Matrix4<f64> {
    let mut g = Matrix4::identity();
    g.fixed_view_mut::<3, 3>(0, 0).copy_from(rotation);
    g.fixed_view_mut::<3, 1>(0, 3).copy_from(translation);
    g
}

/// g⁻¹ = [[Rᵀ, −Rᵀ p], [0, 1]] for a rigid motion g = [[R, p], [0, 1]].
pub fn rigid_inverse(g: &Matrix4<f64>) -> Matrix4<f64> {
    let rt = rotation_of(g).transpose();
    homogeneous(&rt, &(-(rt * translation_of(g))))
}

/// Ad_g = [[R, p^ R], [0, R]] for twists ordered [v; ω].
pub fn adjoint(g: &Matrix4<f64>) -> Matrix6<f64> {
    let r = rotation_of(g);
    let p = translation_of(g);
    let mut ad = Matrix6::zeros();
    ad.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    ad.fixed_view_mut::<3, 3>(0, 3).copy_from(&(skew(&p) * r));
    ad.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
    ad
}

/// The rotation by `angle` about x.
pub fn rot_x(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// The rotation by `angle` about y.
pub fn rot_y(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// The rotation by `angle` about z.
pub fn rot_z(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// The matrix exponential by its Taylor series Σ Mᵏ/k!, truncated at 30
/// terms, with scaling and squaring so the series is taken for ‖M‖ ≤ 1/2.
pub fn expm<const D: usize>(matrix: &SMatrix<f64, D, D>) -> SMatrix<f64, D, D> {
    let mut squarings = 0;
    let mut scaled = *matrix;
    while scaled.amax() * D as f64 > 0.5 {
        scaled /= 2.0;
        squarings += 1;
    }
    let mut sum = SMatrix::<f64, D, D>::identity();
    let mut term = SMatrix::<f64, D, D>::identity();
    for k in 1..30 {
        term = term * scaled / k as f64;
        sum += term;
    }
    for _ in 0..squarings {
        sum = sum * sum;
    }
    sum
}
