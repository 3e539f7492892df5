//! Trees evaluated in SIMD lanes: every frame of many configurations per
//! call, and [`PoeTree`]'s lane evaluator.

use nalgebra::{Matrix3, SMatrix, Scalar, Vector3};

use crate::chain::lanes::lane_chain::{compose, joint_exp, splat, splat_pose, LanePose};
use crate::chain::tree::poe_tree::PoeTree;
use crate::scalar::real::Real;
use crate::scalar::simd_real::SimdReal;

/// A tree that evaluates in SIMD lanes, one configuration per lane: the
/// lane form of [`Tree`](crate::Tree), as [`LaneChain`](crate::LaneChain)
/// is of [`Chain`](crate::Chain).
///
/// The formulas are those of [`Tree`](crate::Tree):
/// g_k(θ) = Π_{j ∈ path(k)} exp(ξ_j θ_j) g0_k and J^s_k (6 x N, rows
/// [v; ω], exactly zero columns for joints off the path), here with every number a lane type `T` holding one configuration
/// per lane. [`PoeTree`] implements it with loops over its joints (one
/// `sin_cos` per joint in lanes, then the prefix products); generated trees
/// implement it with unrolled code. With the `simd` feature,
/// `frame_poses_batch` and `frame_spatial_jacobians_batch` evaluate slices of
/// configurations in lanes at the widest width the CPU runs.
///
/// # Example
///
/// ```
/// use screwgen::{Joint, LaneTree, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// let tree = PoeTree::<f64, 1, 1>::new(
///     [TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None)],
///     [TreeFrame::new(Some(0), Se3::from_parts(Matrix3::identity(), Vector3::x()))],
/// )?;
/// // f64 is a lane type of width one.
/// let [tip] = tree.frame_poses_lanes(&[0.5f64]);
/// assert!((tip.translation - tree.frame_poses(&[0.5])[0].translation).norm() < 1e-15);
/// # Ok::<(), screwgen::TreeError>(())
/// ```
pub trait LaneTree<const N: usize, const F: usize> {
    /// g_k(θ) for every frame k in every lane, in the order of the frames.
    fn frame_poses_lanes<T: SimdReal>(&self, theta: &[T; N]) -> [LanePose<T>; F];

    /// g_k(θ) of every frame in lanes handed over one frame at a time,
    /// `poses.pose(k, &g_k)` ([`FramePoses`], which closures implement),
    /// each frame exactly once, in no particular order.
    ///
    /// This is what the batches write from: a generated tree hands each
    /// pose over as soon as its last entry is computed, so that it is
    /// stored while the next frames are computed, instead of every pose
    /// being kept (in registers, or spilled to the stack) until the last
    /// is done. The default hands over the poses of
    /// [`frame_poses_lanes`](Self::frame_poses_lanes) in order.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, LanePose, LaneTree, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::{Matrix3, Vector3};
    ///
    /// let tree = PoeTree::<f64, 1, 2>::new(
    ///     [TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None)],
    ///     [
    ///         TreeFrame::new(None, Se3::identity()),
    ///         TreeFrame::new(Some(0), Se3::from_parts(Matrix3::identity(), Vector3::x())),
    ///     ],
    /// )?;
    /// let mut tips = [Vector3::zeros(); 2];
    /// let poses = |k: usize, pose: &LanePose<f64>| tips[k] = pose.translation;
    /// tree.frame_poses_lanes_each(&[0.5], poses);
    /// assert_eq!(tips[1], tree.frame_poses(&[0.5])[1].translation);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    #[inline(always)]
    fn frame_poses_lanes_each<T: SimdReal>(&self, theta: &[T; N], mut poses: impl FramePoses<T>) {
        for (k, pose) in self.frame_poses_lanes(theta).iter().enumerate() {
            poses.pose(k, pose);
        }
    }

    /// J^s_k(θ) for every frame k in every lane, each 6 x N with rows
    /// [v; ω]; the column of a joint that does not move frame k is zero.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, LaneTree, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::Vector3;
    ///
    /// let tree = PoeTree::<f64, 2, 2>::new(
    ///     [
    ///         TreeJoint::new(Joint::prismatic(Vector3::x()), None),
    ///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::y()), Some(0)),
    ///     ],
    ///     [TreeFrame::new(Some(0), Se3::identity()), TreeFrame::new(Some(1), Se3::identity())],
    /// )?;
    /// let theta = [0.2, -0.4];
    /// let lanes = tree.frame_spatial_jacobians_lanes(&theta);
    /// let scalar = tree.frame_spatial_jacobians(&theta);
    /// assert!((lanes[1] - scalar[1]).amax() < 1e-15);
    /// assert_eq!(lanes[0].column(1).amax(), 0.0);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    fn frame_spatial_jacobians_lanes<T: SimdReal>(&self, theta: &[T; N]) -> [SMatrix<T, 6, N>; F];

    /// J^s_k(θ) of every frame in lanes, handed over column by column
    /// instead of as F matrices: `column(frames, coordinate, values)` says
    /// that column `coordinate` of J^s_k is `values` (rows [v; ω]) for every
    /// frame k in `frames`, or zero when `values` is `None`. Every column of
    /// every frame is named exactly once.
    ///
    /// This is what the batches write from: a tree's frames share the
    /// columns of the joints they have in common, and the columns of the
    /// joints off a frame's path are zero, so a generated tree names each
    /// distinct column once with every frame it belongs to (the Panda's
    /// eight link frames: 7 columns and 7 groups of zero columns, against
    /// 56 columns), and the batch transposes and stores each once. The
    /// default hands over the columns of
    /// [`frame_spatial_jacobians_lanes`](Self::frame_spatial_jacobians_lanes)
    /// one frame at a time.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{Joint, LaneTree, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::{SMatrix, Vector3, Vector6};
    ///
    /// let tree = PoeTree::<f64, 2, 2>::new(
    ///     [
    ///         TreeJoint::new(Joint::prismatic(Vector3::x()), None),
    ///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::y()), Some(0)),
    ///     ],
    ///     [TreeFrame::new(Some(0), Se3::identity()), TreeFrame::new(Some(1), Se3::identity())],
    /// )?;
    /// let theta = [0.2, -0.4];
    /// let mut jacobians = [SMatrix::<f64, 6, 2>::from_element(f64::NAN); 2];
    /// let columns = |frames: &[usize], coordinate: usize, values: Option<&[f64; 6]>| {
    ///     for &k in frames {
    ///         let column = values.copied().unwrap_or([0.0; 6]);
    ///         jacobians[k].set_column(coordinate, &Vector6::from(column));
    ///     }
    /// };
    /// tree.frame_spatial_jacobian_columns_lanes(&theta, columns);
    /// assert_eq!(jacobians, tree.frame_spatial_jacobians(&theta));
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    #[inline(always)]
    fn frame_spatial_jacobian_columns_lanes<T: SimdReal>(
        &self,
        theta: &[T; N],
        mut columns: impl JacobianColumns<T>,
    ) {
        let jacobians = self.frame_spatial_jacobians_lanes(theta);
        for (k, jacobian) in jacobians.iter().enumerate() {
            for coordinate in 0..N {
                let values = inlined_array(T::zero(), |row| jacobian[(row, coordinate)]);
                columns.column(&[k], coordinate, Some(&values));
            }
        }
    }

    /// [`frame_poses_lanes_each`](Self::frame_poses_lanes_each) and
    /// [`frame_spatial_jacobian_columns_lanes`](Self::frame_spatial_jacobian_columns_lanes)
    /// at once, both handed to the one writer `out`: every pose and every
    /// column of J^s exactly once, in no particular order.
    ///
    /// This is what the batch of poses and J^s together writes from: a
    /// generated tree computes the products both need once, and hands over
    /// each pose and each distinct column as soon as it is computed. The
    /// default hands over the poses of
    /// [`frame_poses_lanes`](Self::frame_poses_lanes), then the columns of
    /// [`frame_spatial_jacobians_lanes`](Self::frame_spatial_jacobians_lanes).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::{FramePoses, JacobianColumns, Joint, LanePose, LaneTree, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
    /// use screwgen::nalgebra::{SMatrix, Vector3, Vector6};
    ///
    /// /// Every frame's pose and J^s.
    /// struct Both([Se3<f64>; 2], [SMatrix<f64, 6, 2>; 2]);
    ///
    /// impl FramePoses<f64> for Both {
    ///     fn pose(&mut self, frame: usize, pose: &LanePose<f64>) {
    ///         self.0[frame] = Se3::from_parts(pose.rotation, pose.translation);
    ///     }
    /// }
    ///
    /// impl JacobianColumns<f64> for Both {
    ///     fn column(&mut self, frames: &[usize], coordinate: usize, values: Option<&[f64; 6]>) {
    ///         for &k in frames {
    ///             let column = Vector6::from(values.copied().unwrap_or([0.0; 6]));
    ///             self.1[k].set_column(coordinate, &column);
    ///         }
    ///     }
    /// }
    ///
    /// let tree = PoeTree::<f64, 2, 2>::new(
    ///     [
    ///         TreeJoint::new(Joint::prismatic(Vector3::x()), None),
    ///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::y()), Some(0)),
    ///     ],
    ///     [TreeFrame::new(Some(0), Se3::identity()), TreeFrame::new(Some(1), Se3::identity())],
    /// )?;
    /// let theta = [0.2, -0.4];
    /// let mut both = Both([Se3::identity(); 2], [SMatrix::from_element(f64::NAN); 2]);
    /// tree.frame_poses_and_spatial_jacobian_columns_lanes(&theta, &mut both);
    /// let (poses, jacobians) = tree.frame_poses_and_spatial_jacobians(&theta);
    /// assert_eq!(both.1, jacobians);
    /// assert!((both.0[1].translation - poses[1].translation).norm() < 1e-15);
    /// # Ok::<(), screwgen::TreeError>(())
    /// ```
    #[inline(always)]
    fn frame_poses_and_spatial_jacobian_columns_lanes<T: SimdReal>(
        &self,
        theta: &[T; N],
        out: &mut (impl FramePoses<T> + JacobianColumns<T>),
    ) {
        for (k, pose) in self.frame_poses_lanes(theta).iter().enumerate() {
            out.pose(k, pose);
        }
        let jacobians = self.frame_spatial_jacobians_lanes(theta);
        for (k, jacobian) in jacobians.iter().enumerate() {
            for coordinate in 0..N {
                let values = inlined_array(T::zero(), |row| jacobian[(row, coordinate)]);
                out.column(&[k], coordinate, Some(&values));
            }
        }
    }
}

/// What [`LaneTree::frame_poses_lanes_each`] hands the poses to: any
/// `FnMut(usize, &LanePose<T>)`, or a type whose [`pose`](Self::pose) is
/// `#[inline(always)]` (as for [`JacobianColumns`]).
///
/// # Example
///
/// ```
/// use screwgen::{FramePoses, LanePose};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// /// The heights of the frames.
/// struct Heights([f64; 2]);
///
/// impl FramePoses<f64> for Heights {
///     #[inline(always)]
///     fn pose(&mut self, frame: usize, pose: &LanePose<f64>) {
///         self.0[frame] = pose.translation.z;
///     }
/// }
///
/// let mut heights = Heights([0.0; 2]);
/// let up = LanePose { rotation: Matrix3::identity(), translation: Vector3::z() };
/// heights.pose(1, &up);
/// assert_eq!(heights.0, [0.0, 1.0]);
/// ```
pub trait FramePoses<T: Scalar> {
    /// g_k of frame k = `frame` is `pose`.
    fn pose(&mut self, frame: usize, pose: &LanePose<T>);
}

impl<T: Scalar, F: FnMut(usize, &LanePose<T>)> FramePoses<T> for F {
    #[inline(always)]
    fn pose(&mut self, frame: usize, pose: &LanePose<T>) {
        self(frame, pose);
    }
}

/// What [`LaneTree::frame_spatial_jacobian_columns_lanes`] hands the
/// columns of J^s to: any `FnMut(&[usize], usize, Option<&[T; 6]>)`, or a
/// type whose [`column`](Self::column) is `#[inline(always)]` (the batch
/// kernels' writers: a closure's body is inlined only if the optimiser
/// finds it small, and one left out of line is compiled without the
/// kernel's instruction set).
///
/// # Example
///
/// ```
/// use screwgen::JacobianColumns;
///
/// /// Counts the zero columns.
/// struct Zeros(usize);
///
/// impl JacobianColumns<f64> for Zeros {
///     #[inline(always)]
///     fn column(&mut self, frames: &[usize], _: usize, values: Option<&[f64; 6]>) {
///         if values.is_none() {
///             self.0 += frames.len();
///         }
///     }
/// }
///
/// let mut zeros = Zeros(0);
/// zeros.column(&[0, 1], 3, None);
/// assert_eq!(zeros.0, 2);
/// ```
pub trait JacobianColumns<T> {
    /// Column `coordinate` of J^s_k is `values` (rows [v; ω]) for every
    /// frame k in `frames`, zero when `values` is `None`.
    fn column(&mut self, frames: &[usize], coordinate: usize, values: Option<&[T; 6]>);
}

impl<T, F: FnMut(&[usize], usize, Option<&[T; 6]>)> JacobianColumns<T> for F {
    #[inline(always)]
    fn column(&mut self, frames: &[usize], coordinate: usize, values: Option<&[T; 6]>) {
        self(frames, coordinate, values);
    }
}

/// `[f(0), f(1), ..]` built with a loop that is always inlined: unlike
/// `core::array::from_fn`, whose closure the compiler may keep out of line,
/// compiled without the `#[target_feature]`s of the batch kernel it is
/// called from (and so in SSE2 inside the AVX2 kernel).
#[inline(always)]
pub(crate) fn inlined_array<E: Copy, const M: usize>(
    first: E,
    mut f: impl FnMut(usize) -> E,
) -> [E; M] {
    let mut array = [first; M];
    for (index, slot) in array.iter_mut().enumerate() {
        *slot = f(index);
    }
    array
}

impl<S: Real, const N: usize, const F: usize, const J: usize> PoeTree<S, N, F, J> {
    /// Every joint's angle in lanes: θ[coordinate], or for a mimic joint
    /// multiplier · θ[coordinate] + offset.
    #[inline(always)]
    fn lane_angles<T: SimdReal>(&self, theta: &[T; N]) -> [T; J] {
        inlined_array(T::zero(), |j| {
            let (coordinate, mimic) = self.coupling(j);
            match mimic {
                Some((multiplier, offset)) => {
                    theta[coordinate] * splat(multiplier) + splat::<S, T>(offset)
                }
                None => theta[coordinate],
            }
        })
    }

    /// Joint j's motion exp(ξ_j θ_j) in lanes ([`joint_exp`]).
    #[inline(always)]
    fn lane_exp<T: SimdReal>(&self, j: usize, angle: T) -> LanePose<T> {
        joint_exp(&self.joints()[j].joint, angle)
    }

    /// Every joint's prefix product P_j = P_parent(j) exp(ξ_j θ_j) in lanes.
    #[inline(always)]
    fn lane_prefixes<T: SimdReal>(&self, angles: &[T; J]) -> [LanePose<T>; J] {
        let mut prefixes = [LanePose {
            rotation: Matrix3::identity(),
            translation: Vector3::zeros(),
        }; J];
        for j in 0..J {
            let motion = self.lane_exp(j, angles[j]);
            prefixes[j] = match self.joints()[j].parent {
                Some(parent) => compose(&prefixes[parent], &motion),
                None => motion,
            };
        }
        prefixes
    }
}

impl<S: Real, const N: usize, const F: usize, const J: usize> LaneTree<N, F>
    for PoeTree<S, N, F, J>
{
    /// P_parent(k) g0_k from the prefix products in lanes.
    #[inline(always)]
    fn frame_poses_lanes<T: SimdReal>(&self, theta: &[T; N]) -> [LanePose<T>; F] {
        let prefixes = self.lane_prefixes(&self.lane_angles(theta));
        let origin = LanePose {
            rotation: Matrix3::identity(),
            translation: Vector3::zeros(),
        };
        inlined_array(origin, |k| {
            let frame = &self.frames()[k];
            let home = splat_pose(&frame.home_pose);
            match frame.parent {
                Some(parent) => compose(&prefixes[parent], &home),
                None => home,
            }
        })
    }

    /// Ad_{P_parent(j)} ξ_j = [R v + p × R ω; R ω] summed into the columns
    /// of each frame's path.
    #[inline(always)]
    fn frame_spatial_jacobians_lanes<T: SimdReal>(&self, theta: &[T; N]) -> [SMatrix<T, 6, N>; F] {
        let prefixes = self.lane_prefixes(&self.lane_angles(theta));
        let twists: [[T; 6]; J] = inlined_array([T::zero(); 6], |j| {
            let twist = self.joints()[j].joint.twist();
            let linear: Vector3<T> =
                Vector3::new(splat(twist[0]), splat(twist[1]), splat(twist[2]));
            let angular: Vector3<T> =
                Vector3::new(splat(twist[3]), splat(twist[4]), splat(twist[5]));
            let (linear, angular) = match self.joints()[j].parent {
                Some(parent) => {
                    let prefix = &prefixes[parent];
                    let angular = prefix.rotation * angular;
                    let linear = prefix.rotation * linear + prefix.translation.cross(&angular);
                    (linear, angular)
                }
                None => (linear, angular),
            };
            [
                linear[0], linear[1], linear[2], angular[0], angular[1], angular[2],
            ]
        });
        let zero = SMatrix::<T, 6, N>::from_element(T::zero());
        inlined_array(zero, |k| {
            let mut jacobian = zero;
            let mut current = self.frames()[k].parent;
            while let Some(j) = current {
                let (coordinate, mimic) = self.coupling(j);
                let weight: Option<T> = mimic.map(|(multiplier, _)| splat(multiplier));
                for (row, &entry) in twists[j].iter().enumerate() {
                    let entry = weight.map_or(entry, |weight| entry * weight);
                    jacobian[(row, coordinate)] += entry;
                }
                current = self.joints()[j].parent;
            }
            jacobian
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::joint::Joint;
    use crate::chain::tree::poe_tree::{Mimic, TreeFrame, TreeJoint};
    use crate::chain::tree::tree_trait::Tree;
    use crate::geometry::se3::Se3;
    use crate::test_util::Lcg;

    /// A branched tree with every joint kind, a mimic joint and a frame on
    /// the base: a waist, a helical and a revolute joint on it, a slide on
    /// the revolute one, and a slide mirroring that slide.
    fn branched() -> PoeTree<f64, 4, 5, 5> {
        let unit = |x: f64, y: f64, z: f64| Vector3::new(x, y, z).normalize();
        let at = |x: f64, y: f64, z: f64| {
            Se3::from_parts(
                crate::geometry::so3::so3_exp(&Vector3::new(0.3, -0.2, 0.5)),
                Vector3::new(x, y, z),
            )
        };
        PoeTree::new(
            [
                TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None),
                TreeJoint::new(
                    Joint::helical(unit(1.0, 0.2, 0.1), Vector3::new(0.1, 0.4, 0.3), 0.05),
                    Some(0),
                ),
                TreeJoint::new(
                    Joint::revolute(unit(0.0, 1.0, 0.3), Vector3::new(0.5, 0.0, 0.2)),
                    Some(0),
                ),
                TreeJoint::new(Joint::prismatic(unit(0.2, 0.1, 1.0)), Some(2)),
                TreeJoint::new(Joint::prismatic(unit(-0.2, 0.1, -1.0)), Some(2))
                    .mimicking(Mimic::new(3, -1.5, 0.1)),
            ],
            [
                TreeFrame::new(None, at(0.0, 0.0, 0.1)),
                TreeFrame::new(Some(1), at(0.2, 0.5, 0.3)),
                TreeFrame::new(Some(2), at(0.6, 0.0, 0.2)),
                TreeFrame::new(Some(3), at(0.6, 0.1, 0.4)),
                TreeFrame::new(Some(4), at(0.6, -0.1, 0.4)),
            ],
        )
        .unwrap()
    }

    #[test]
    fn one_lane_agrees_with_the_scalar_tree() {
        let tree = branched();
        let mut rng = Lcg::new(17);
        for _ in 0..200 {
            let theta: [f64; 4] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
            let expected = tree.frame_kinematics(&theta);
            let poses = tree.frame_poses_lanes(&theta);
            let jacobians = tree.frame_spatial_jacobians_lanes(&theta);
            for k in 0..5 {
                assert!((poses[k].rotation - expected[k].pose.rotation).amax() < 1e-14);
                assert!((poses[k].translation - expected[k].pose.translation).amax() < 1e-14);
                assert!((jacobians[k] - expected[k].spatial_jacobian).amax() < 1e-14);
            }
        }
    }

    #[cfg(feature = "simd")]
    #[test]
    fn wide_lanes_agree_with_the_scalar_tree() {
        use simba::simd::{SimdValue, WideF64x4};
        let tree = branched();
        let mut rng = Lcg::new(29);
        for _ in 0..50 {
            let thetas: [[f64; 4]; 4] =
                core::array::from_fn(|_| core::array::from_fn(|_| rng.uniform(-3.0, 3.0)));
            let lanes: [WideF64x4; 4] = core::array::from_fn(|joint| {
                WideF64x4(wide::f64x4::from(core::array::from_fn(|k| {
                    thetas[k][joint]
                })))
            });
            let poses = tree.frame_poses_lanes(&lanes);
            let jacobians = tree.frame_spatial_jacobians_lanes(&lanes);
            for (lane, theta) in thetas.iter().enumerate() {
                let expected = tree.frame_kinematics(theta);
                for k in 0..5 {
                    let pose = &poses[k];
                    for (found, want) in pose.rotation.iter().zip(expected[k].pose.rotation.iter())
                    {
                        assert!((found.extract(lane) - want).abs() < 1e-14);
                    }
                    for (found, want) in pose
                        .translation
                        .iter()
                        .zip(expected[k].pose.translation.iter())
                    {
                        assert!((found.extract(lane) - want).abs() < 1e-14);
                    }
                    for (found, want) in
                        jacobians[k].iter().zip(expected[k].spatial_jacobian.iter())
                    {
                        assert!((found.extract(lane) - want).abs() < 1e-14);
                    }
                }
            }
        }
    }
}
