//! The Lie bracket of se(3): the adjoint action of the algebra on itself,
//! which is how Jacobian columns move with the joints before them.

use nalgebra::Matrix6;

use crate::geometry::so3::so3_hat;
use crate::geometry::twist::{angular, from_parts, linear, Twist};
use crate::scalar::real::Real;

/// The small adjoint ad_ξ of a twist ξ = [v; ω], a 6 x 6 matrix on twists
/// [v; ω]:
///
/// ```text
/// ad_ξ = [ ω^  v^ ]
///        [ 0   ω^ ]
/// ```
///
/// It is the derivative of the adjoint: d/dt Ad_{g(t)} = Ad_{g} ad_{ξ^b}
/// for ξ^b = (g⁻¹ ġ)^∨, and ad_ξ η = [ξ, η] is the Lie bracket
/// ([`se3_bracket`]). Prefer [`se3_bracket`] for a single twist.
///
/// # Example
///
/// ```
/// use screwgen::{se3_ad, se3_bracket, Twist};
///
/// let xi = Twist::new(1.0, 0.5, 0.0, 0.2, 0.1, 0.3);
/// let eta = Twist::new(0.0, 0.0, 1.0, 1.0, 0.0, 0.0);
/// assert!((se3_ad(&xi) * eta - se3_bracket(&xi, &eta)).norm() < 1e-15);
/// ```
pub fn se3_ad<T: Real>(twist: &Twist<T>) -> Matrix6<T> {
    let omega_hat = so3_hat(&angular(twist));
    let mut matrix = Matrix6::zeros();
    matrix.fixed_view_mut::<3, 3>(0, 0).copy_from(&omega_hat);
    matrix
        .fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&so3_hat(&linear(twist)));
    matrix.fixed_view_mut::<3, 3>(3, 3).copy_from(&omega_hat);
    matrix
}

/// The Lie bracket [ξ, η] = ad_ξ η = (ξ^ η^ − η^ ξ^)^∨ of two twists
/// ξ = [v; ω], η = [u; w]: [ω × u + v × w; ω × w], without forming a 6 x 6
/// matrix.
///
/// Column i of J^s moves with the joints before it:
/// ∂J^s_i/∂θ_k = [J^s_k, J^s_i] for k < i (and 0 for k ≥ i).
///
/// # Example
///
/// ```
/// use screwgen::{se3_bracket, se3_hat, se3_vee, Twist};
///
/// let xi = Twist::new(1.0, 0.5, 0.0, 0.2, 0.1, 0.3);
/// let eta = Twist::new(0.0, 0.0, 1.0, 1.0, 0.0, 0.0);
/// let commutator = se3_hat(&xi) * se3_hat(&eta) - se3_hat(&eta) * se3_hat(&xi);
/// assert!((se3_bracket(&xi, &eta) - se3_vee(&commutator)).norm() < 1e-15);
/// ```
pub fn se3_bracket<T: Real>(xi: &Twist<T>, eta: &Twist<T>) -> Twist<T> {
    let (v, omega) = (linear(xi), angular(xi));
    let (u, w) = (linear(eta), angular(eta));
    from_parts(&(omega.cross(&u) + v.cross(&w)), &omega.cross(&w))
}
