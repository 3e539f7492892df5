//! The computations behind the five methods of [`Dynamics`](crate::Dynamics),
//! written once for the four evaluators: each takes the bodies (a chain's
//! joints or a tree's [`TreeBodies`](crate::dynamics::bodies::TreeBodies)),
//! a work array as long as the bodies (on the stack for `PoeChain` and
//! `PoeTree`, on the heap for `DynChain` and `DynTree`) and θ's dimension
//! `D` (`Const<N>` or `Dyn`), and returns a fresh `N`-vector or `N × N`
//! matrix of that dimension: `SVector` / `SMatrix` or `DVector` / `DMatrix`.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OMatrix, OVector, Vector3, U1};

use crate::dynamics::bodies::{Bodies, Work};
use crate::dynamics::cholesky::cholesky_solve;
use crate::dynamics::error::DynamicsError;
use crate::dynamics::mass_matrix::mass_matrix;
use crate::dynamics::newton_euler::inverse_dynamics;
use crate::scalar::real::Real;

/// τ = M(θ) θ̈ + C(θ, θ̇) θ̇ + g(θ) by recursive Newton–Euler, with θ̇ = 0
/// or θ̈ = 0 where `theta_dot` or `theta_ddot` is `None` (so g(θ) and the
/// bias torques too), `dof` values.
pub(crate) fn torques<T, B, D>(
    bodies: &B,
    work: &mut [Work<T>],
    dof: D,
    theta: &[T],
    theta_dot: Option<&[T]>,
    theta_ddot: Option<&[T]>,
    gravity: &Vector3<T>,
) -> OVector<T, D>
where
    T: Real,
    B: Bodies<T> + ?Sized,
    D: Dim,
    DefaultAllocator: Allocator<D>,
{
    let mut tau = OVector::<T, D>::zeros_generic(dof, U1);
    inverse_dynamics(
        bodies,
        work,
        theta,
        theta_dot,
        theta_ddot,
        gravity,
        tau.as_mut_slice(),
    );
    tau
}

/// M(θ), `dof × dof`, by the composite-rigid-body algorithm.
pub(crate) fn mass<T, B, D>(
    bodies: &B,
    work: &mut [Work<T>],
    dof: D,
    theta: &[T],
) -> OMatrix<T, D, D>
where
    T: Real,
    B: Bodies<T> + ?Sized,
    D: Dim,
    DefaultAllocator: Allocator<D, D>,
{
    let mut mass = OMatrix::<T, D, D>::zeros_generic(dof, dof);
    mass_matrix(bodies, work, theta, mass.as_mut_slice());
    mass
}

/// θ̈ = M⁻¹ (τ − C θ̇ − g) from M(θ) and the bias torques C θ̇ + g, M
/// factored by Cholesky.
pub(crate) fn forward<T, D>(
    mut mass: OMatrix<T, D, D>,
    bias: OVector<T, D>,
    tau: &[T],
) -> Result<OVector<T, D>, DynamicsError>
where
    T: Real,
    D: Dim,
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    let (dof, _) = bias.shape_generic();
    let mut rhs = OVector::<T, D>::from_column_slice_generic(dof, U1, tau) - bias;
    cholesky_solve(mass.as_mut_slice(), rhs.as_mut_slice())?;
    Ok(rhs)
}
