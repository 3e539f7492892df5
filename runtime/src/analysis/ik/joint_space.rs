//! What the solver asks of a chain, for joint vectors of any nalgebra
//! dimension: `Const<N>` for a [`Chain<N>`] (arrays, no heap), `Dyn` for a
//! [`DynChain`](crate::DynChain) (feature `std`). One solver runs on both.

use nalgebra::allocator::Allocator;
use nalgebra::{Const, DefaultAllocator, Dim, OMatrix, OVector, U6};

use crate::chain::serial::chain_trait::Chain;
use crate::geometry::se3::Se3;
use crate::scalar::real::Real;

/// A chain of `D` joints as the solver sees it: θ is an `OVector<T, D>`
/// (one value per joint), Jacobians are 6 x D with rows [v; ω].
pub(super) trait JointSpace<T: Real, D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<U6, D>,
{
    /// The number of joints, as a dimension.
    fn dimension(&self) -> D;

    /// g_e(θ).
    fn pose(&self, theta: &OVector<T, D>) -> Se3<T>;

    /// J^s(θ).
    fn spatial(&self, theta: &OVector<T, D>) -> OMatrix<T, U6, D>;

    /// J^b(θ).
    fn body(&self, theta: &OVector<T, D>) -> OMatrix<T, U6, D>;
}

/// A [`Chain<N>`] as it is: θ is the vector's one column, an `[T; N]`.
impl<C, T, const N: usize> JointSpace<T, Const<N>> for C
where
    C: Chain<N, Scalar = T> + ?Sized,
    T: Real,
{
    #[inline]
    fn dimension(&self) -> Const<N> {
        Const
    }

    #[inline]
    fn pose(&self, theta: &OVector<T, Const<N>>) -> Se3<T> {
        let [theta] = &theta.data.0;
        self.forward_kinematics(theta)
    }

    #[inline]
    fn spatial(&self, theta: &OVector<T, Const<N>>) -> OMatrix<T, U6, Const<N>> {
        let [theta] = &theta.data.0;
        self.spatial_jacobian(theta)
    }

    #[inline]
    fn body(&self, theta: &OVector<T, Const<N>>) -> OMatrix<T, U6, Const<N>> {
        let [theta] = &theta.data.0;
        self.body_jacobian(theta)
    }
}

#[cfg(feature = "std")]
mod dynamic {
    use nalgebra::{DVector, Dyn, Matrix6xX};

    use super::JointSpace;
    use crate::chain::serial::dyn_chain::DynChain;
    use crate::geometry::se3::Se3;
    use crate::scalar::real::Real;

    /// A [`DynChain`]: θ is a `DVector` of `dof()` values (checked before
    /// the solver starts).
    impl<T: Real> JointSpace<T, Dyn> for DynChain<T> {
        fn dimension(&self) -> Dyn {
            Dyn(self.dof())
        }

        fn pose(&self, theta: &DVector<T>) -> Se3<T> {
            self.forward_kinematics(theta.as_slice())
        }

        fn spatial(&self, theta: &DVector<T>) -> Matrix6xX<T> {
            self.spatial_jacobian_6xn(theta.as_slice())
        }

        fn body(&self, theta: &DVector<T>) -> Matrix6xX<T> {
            self.body_jacobian_6xn(theta.as_slice())
        }
    }
}
