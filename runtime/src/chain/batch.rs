//! Batches of configurations evaluated four at a time in `WideF64x4` lanes.

use nalgebra::SMatrix;
use simba::simd::WideF64x4;

use crate::chain::error::BatchLengthError;
use crate::chain::lane_chain::LaneChain;
use crate::geometry::se3::Se3;

/// Four configurations as lanes: joint i of configuration k in lane k of
/// entry i. A short last chunk repeats its last configuration.
fn pack<const N: usize>(chunk: &[[f64; N]]) -> [WideF64x4; N] {
    core::array::from_fn(|joint| {
        let lane = |k: usize| chunk[k.min(chunk.len() - 1)][joint];
        WideF64x4(wide::f64x4::new([lane(0), lane(1), lane(2), lane(3)]))
    })
}

/// Entry e of lane k into entry e of output k, one entry (all lanes) at a time.
fn unpack<'a>(lanes: &[WideF64x4], outputs: impl Iterator<Item = &'a mut [f64]>) {
    for (k, output) in outputs.enumerate() {
        for (slot, lane) in output.iter_mut().zip(lanes) {
            *slot = lane.0.to_array()[k];
        }
    }
}

fn check(configurations: usize, outputs: usize) -> Result<(), BatchLengthError> {
    if configurations == outputs {
        Ok(())
    } else {
        Err(BatchLengthError {
            configurations,
            outputs,
        })
    }
}

/// g_e of every configuration, four at a time in `WideF64x4` lanes.
///
/// # Errors
/// When `thetas` and `poses` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{forward_kinematics_batch, Chain, Kinematics, Se3};
///
/// #[derive(Kinematics)]
/// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), g0(translation = [1, 0, 0]))]
/// struct Link;
///
/// let thetas: Vec<[f64; 1]> = (0..10).map(|i| [0.1 * i as f64]).collect();
/// let mut poses = vec![Se3::identity(); 10];
/// forward_kinematics_batch(&Link, &thetas, &mut poses)?;
/// let expected = Link.forward_kinematics(&thetas[7]);
/// assert!((poses[7].translation - expected.translation).norm() < 1e-15);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn forward_kinematics_batch<C: LaneChain<N>, const N: usize>(
    chain: &C,
    thetas: &[[f64; N]],
    poses: &mut [Se3<f64>],
) -> Result<(), BatchLengthError> {
    check(thetas.len(), poses.len())?;
    for (chunk, out) in thetas.chunks(4).zip(poses.chunks_mut(4)) {
        let lanes = chain.forward_kinematics_lanes(&pack(chunk));
        unpack(
            lanes.rotation.as_slice(),
            out.iter_mut().map(|p| p.rotation.as_mut_slice()),
        );
        unpack(
            lanes.translation.as_slice(),
            out.iter_mut().map(|p| p.translation.as_mut_slice()),
        );
    }
    Ok(())
}

/// J^s of every configuration, four at a time in `WideF64x4` lanes.
///
/// # Errors
/// When `thetas` and `jacobians` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{spatial_jacobian_batch, Chain, Kinematics};
/// use screwgen::nalgebra::SMatrix;
///
/// #[derive(Kinematics)]
/// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), revolute(omega = [0, 0, 1], q = [1, 0, 0]))]
/// struct Planar;
///
/// let thetas = [[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]];
/// let mut jacobians = [SMatrix::<f64, 6, 2>::zeros(); 3];
/// spatial_jacobian_batch(&Planar, &thetas, &mut jacobians)?;
/// assert!((jacobians[2] - Planar.spatial_jacobian(&thetas[2])).amax() < 1e-15);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn spatial_jacobian_batch<C: LaneChain<N>, const N: usize>(
    chain: &C,
    thetas: &[[f64; N]],
    jacobians: &mut [SMatrix<f64, 6, N>],
) -> Result<(), BatchLengthError> {
    check(thetas.len(), jacobians.len())?;
    for (chunk, out) in thetas.chunks(4).zip(jacobians.chunks_mut(4)) {
        let lanes = chain.spatial_jacobian_lanes(&pack(chunk));
        unpack(lanes.as_slice(), out.iter_mut().map(|j| j.as_mut_slice()));
    }
    Ok(())
}
