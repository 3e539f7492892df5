//! Batches of configurations evaluated in SIMD lanes, at the widest width the
//! CPU runs.
//!
//! One generic kernel per function packs L configurations into lanes, runs
//! the chain's [`LaneChain`] code and unpacks the lanes. It is compiled three
//! times: with `wide`'s `f64x4` (the portable level: the instructions
//! screwgen was compiled for), and on x86 inside `#[target_feature]`
//! functions with simba's plain-array `AutoF64x4` (AVX2 + FMA) and
//! `AutoF64x8` (AVX-512F). `wide` chooses its instructions with
//! `cfg(target_feature)` when it is compiled, so its types would stay SSE2
//! inside an AVX2 function; the plain arrays are vectorised by the compiler
//! for the function they are inlined into. [`SimdLevel::detect`] picks the
//! kernel when the program runs.

use core::marker::PhantomData;

use nalgebra::SMatrix;
use simba::simd::{SimdValue, WideF64x4};

use crate::chain::error::BatchLengthError;
use crate::chain::lanes::lane_chain::{LaneChain, LanePose};
use crate::chain::lanes::lane_tree::{inlined_array, FramePoses, JacobianColumns, LaneTree};
use crate::chain::serial::chain_trait::PoseAndJacobians;
use crate::geometry::se3::Se3;
#[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
use crate::scalar::simd_level::Level;
use crate::scalar::simd_level::SimdLevel;
use crate::scalar::simd_real::SimdReal;

/// A lane type the batch kernels pack `f64` configurations into.
pub(crate) trait BatchLanes: SimdReal + SimdValue<Element = f64> {
    /// Whether [`pack`] reads configurations four joints at a time with
    /// [`gather_block`](Self::gather_block) (faster where that is a register
    /// transpose) rather than joint by joint.
    const PACK_BLOCKS: bool = true;

    /// The value whose lane k is `lane(k)`.
    fn gather(lane: impl Fn(usize) -> f64) -> Self;

    /// `block` transposed: `row(k, [lane k of block[0], .., of block[3]])`
    /// for every lane k, computed with shuffles of whole registers (not one
    /// extract and one store per number).
    ///
    /// # Safety
    /// The CPU runs the instructions of this lane type's kernel: AVX for
    /// `AutoF64x4` and `AutoF64x8` (the AVX2 and AVX-512 kernels call it).
    unsafe fn transpose(block: [Self; 4], row: impl FnMut(usize, [f64; 4]));

    /// Two entries of every lane: `row(k, [lane k of pair[0], lane k of
    /// pair[1]])` for every lane k, with shuffles of whole registers where
    /// the lane type has them.
    ///
    /// # Safety
    /// As [`transpose`](Self::transpose).
    #[inline(always)]
    unsafe fn transpose_pair(pair: [Self; 2], mut row: impl FnMut(usize, [f64; 2])) {
        for k in 0..Self::LANES {
            // SAFETY: k < `LANES`.
            row(k, unsafe {
                [pair[0].extract_unchecked(k), pair[1].extract_unchecked(k)]
            });
        }
    }

    /// The inverse of [`transpose`](Self::transpose): lane k of entry e is
    /// `row(k)[e]`.
    ///
    /// # Safety
    /// As [`transpose`](Self::transpose).
    unsafe fn gather_block(row: impl Fn(usize) -> [f64; 4]) -> [Self; 4];

    /// Lane k from `lanes[k]` (`lanes` holds at least `LANES` numbers): one
    /// vector load.
    fn load_lanes(lanes: &[f64]) -> Self;

    /// Lane k into `lanes[k]` (`lanes` holds at least `LANES` numbers): one
    /// vector store.
    fn store_lanes(self, lanes: &mut [f64]);
}

/// One configuration at a time: the kernels' path for batches shorter than
/// their lane width.
impl BatchLanes for f64 {
    #[inline(always)]
    fn gather(lane: impl Fn(usize) -> f64) -> Self {
        lane(0)
    }

    #[inline(always)]
    unsafe fn transpose(block: [Self; 4], mut row: impl FnMut(usize, [f64; 4])) {
        row(0, block);
    }

    #[inline(always)]
    unsafe fn transpose_pair(pair: [Self; 2], mut row: impl FnMut(usize, [f64; 2])) {
        row(0, pair);
    }

    #[inline(always)]
    unsafe fn gather_block(row: impl Fn(usize) -> [f64; 4]) -> [Self; 4] {
        row(0)
    }

    #[inline(always)]
    fn load_lanes(lanes: &[f64]) -> Self {
        lanes[0]
    }

    #[inline(always)]
    fn store_lanes(self, lanes: &mut [f64]) {
        lanes[0] = self;
    }
}

impl BatchLanes for WideF64x4 {
    // `wide`'s SSE2 pairs gain nothing from the blocks (callgrind counts 10 %
    // more instructions with them).
    const PACK_BLOCKS: bool = false;

    #[inline(always)]
    fn gather(lane: impl Fn(usize) -> f64) -> Self {
        WideF64x4(wide::f64x4::from(core::array::from_fn(lane)))
    }

    #[inline(always)]
    unsafe fn transpose(block: [Self; 4], mut row: impl FnMut(usize, [f64; 4])) {
        let [a, b, c, d] = block.map(|lanes| lanes.0.to_array());
        for k in 0..4 {
            row(k, [a[k], b[k], c[k], d[k]]);
        }
    }

    #[inline(always)]
    unsafe fn gather_block(row: impl Fn(usize) -> [f64; 4]) -> [Self; 4] {
        let rows = [row(0), row(1), row(2), row(3)];
        [0, 1, 2, 3].map(|e| Self::gather(|k| rows[k][e]))
    }

    #[inline(always)]
    fn load_lanes(lanes: &[f64]) -> Self {
        WideF64x4(wide::f64x4::from([lanes[0], lanes[1], lanes[2], lanes[3]]))
    }

    #[inline(always)]
    fn store_lanes(self, lanes: &mut [f64]) {
        lanes[..4].copy_from_slice(&self.0.to_array());
    }
}

/// The 4 x 4 transpose of four lanes of four `f64` in AVX registers: two
/// unpacks and two 128-bit permutes per pair of rows.
///
/// Written in `asm!`, which the optimiser cannot see into: with intrinsics
/// (or plain indexing) it folds the shuffles into the lanes' arithmetic, and
/// then vectorises that arithmetic across entries (the wrong way, mostly
/// scalar) instead of across lanes.
///
/// # Safety
/// The CPU has AVX.
#[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
#[target_feature(enable = "avx")]
#[inline]
unsafe fn transpose_avx(block: [[f64; 4]; 4]) -> [[f64; 4]; 4] {
    #[cfg(target_arch = "x86")]
    use core::arch::x86::__m256d;
    #[cfg(target_arch = "x86_64")]
    use core::arch::x86_64::__m256d;
    // SAFETY: `__m256d` and `[f64; 4]` have the same size and every bit
    // pattern is valid for both.
    let [a, b, c, d] =
        block.map(|lanes| unsafe { core::mem::transmute::<[f64; 4], __m256d>(lanes) });
    let (r0, r1, r2, r3): (__m256d, __m256d, __m256d, __m256d);
    // SAFETY: register-only AVX instructions (the caller's CPU has AVX), no
    // memory, stack or flags.
    unsafe {
        core::arch::asm!(
            "vunpcklpd {ab_even}, {a}, {b}",
            "vunpckhpd {ab_odd}, {a}, {b}",
            "vunpcklpd {cd_even}, {c}, {d}",
            "vunpckhpd {cd_odd}, {c}, {d}",
            "vperm2f128 {r0}, {ab_even}, {cd_even}, 0x20",
            "vperm2f128 {r1}, {ab_odd}, {cd_odd}, 0x20",
            "vperm2f128 {r2}, {ab_even}, {cd_even}, 0x31",
            "vperm2f128 {r3}, {ab_odd}, {cd_odd}, 0x31",
            a = in(ymm_reg) a,
            b = in(ymm_reg) b,
            c = in(ymm_reg) c,
            d = in(ymm_reg) d,
            ab_even = out(ymm_reg) _,
            ab_odd = out(ymm_reg) _,
            cd_even = out(ymm_reg) _,
            cd_odd = out(ymm_reg) _,
            r0 = lateout(ymm_reg) r0,
            r1 = lateout(ymm_reg) r1,
            r2 = lateout(ymm_reg) r2,
            r3 = lateout(ymm_reg) r3,
            options(pure, nomem, nostack, preserves_flags),
        );
    }
    // SAFETY: as above.
    [r0, r1, r2, r3].map(|lanes| unsafe { core::mem::transmute::<__m256d, [f64; 4]>(lanes) })
}

/// Lane k's pair `[a_k, b_k]` of two lanes of four `f64`, for the four
/// lanes: two unpacks in AVX registers (`[a0, b0, a2, b2]` and `[a1, b1, a3,
/// b3]`), each pair one half of one. In `asm!` for the reason given at
/// [`transpose_avx`]; without closures or `map`, which may stay out of line
/// (compiled without the kernel's instructions).
///
/// # Safety
/// The CPU has AVX.
#[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
#[target_feature(enable = "avx")]
#[inline]
unsafe fn pairs_avx(a: [f64; 4], b: [f64; 4]) -> [[f64; 2]; 4] {
    #[cfg(target_arch = "x86")]
    use core::arch::x86::__m256d;
    #[cfg(target_arch = "x86_64")]
    use core::arch::x86_64::__m256d;
    // SAFETY: `__m256d` and `[f64; 4]` have the same size and every bit
    // pattern is valid for both.
    let (a, b) = unsafe {
        (
            core::mem::transmute::<[f64; 4], __m256d>(a),
            core::mem::transmute::<[f64; 4], __m256d>(b),
        )
    };
    let (even, odd): (__m256d, __m256d);
    // SAFETY: register-only AVX instructions (the caller's CPU has AVX), no
    // memory, stack or flags.
    unsafe {
        core::arch::asm!(
            "vunpcklpd {even}, {a}, {b}",
            "vunpckhpd {odd}, {a}, {b}",
            a = in(ymm_reg) a,
            b = in(ymm_reg) b,
            // Written before `a` and `b` are read again: not one of theirs.
            even = out(ymm_reg) even,
            odd = lateout(ymm_reg) odd,
            options(pure, nomem, nostack, preserves_flags),
        );
    }
    // SAFETY: as above.
    let (even, odd) = unsafe {
        (
            core::mem::transmute::<__m256d, [f64; 4]>(even),
            core::mem::transmute::<__m256d, [f64; 4]>(odd),
        )
    };
    [
        [even[0], even[1]],
        [odd[0], odd[1]],
        [even[2], even[3]],
        [odd[2], odd[3]],
    ]
}

#[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
impl BatchLanes for simba::simd::AutoF64x4 {
    #[inline(always)]
    fn gather(lane: impl Fn(usize) -> f64) -> Self {
        simba::simd::AutoSimd(core::array::from_fn(lane))
    }

    #[inline(always)]
    unsafe fn transpose(block: [Self; 4], mut row: impl FnMut(usize, [f64; 4])) {
        // SAFETY: the caller's CPU has AVX.
        let rows = unsafe { transpose_avx(block.map(|lanes| lanes.0)) };
        for (k, lanes) in rows.into_iter().enumerate() {
            row(k, lanes);
        }
    }

    #[inline(always)]
    unsafe fn transpose_pair(pair: [Self; 2], mut row: impl FnMut(usize, [f64; 2])) {
        // SAFETY: the caller's CPU has AVX.
        let pairs = unsafe { pairs_avx(pair[0].0, pair[1].0) };
        for (k, lanes) in pairs.into_iter().enumerate() {
            row(k, lanes);
        }
    }

    #[inline(always)]
    unsafe fn gather_block(row: impl Fn(usize) -> [f64; 4]) -> [Self; 4] {
        // SAFETY: the caller's CPU has AVX.
        unsafe { transpose_avx([row(0), row(1), row(2), row(3)]) }.map(simba::simd::AutoSimd)
    }

    #[inline(always)]
    fn load_lanes(lanes: &[f64]) -> Self {
        simba::simd::AutoSimd([lanes[0], lanes[1], lanes[2], lanes[3]])
    }

    #[inline(always)]
    fn store_lanes(self, lanes: &mut [f64]) {
        lanes[..4].copy_from_slice(&self.0);
    }
}

#[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
impl BatchLanes for simba::simd::AutoF64x8 {
    #[inline(always)]
    fn gather(lane: impl Fn(usize) -> f64) -> Self {
        simba::simd::AutoSimd(core::array::from_fn(lane))
    }

    #[inline(always)]
    unsafe fn transpose(block: [Self; 4], mut row: impl FnMut(usize, [f64; 4])) {
        // Lanes 0..4 and 4..8 as two 4 x 4 transposes.
        // Written out: `core::array::from_fn` and `<[_; N]>::map` may stay
        // out of line, compiled without the kernel's features.
        let half = |s: usize| {
            let lane = |v: &Self| [v.0[s], v.0[s + 1], v.0[s + 2], v.0[s + 3]];
            [
                lane(&block[0]),
                lane(&block[1]),
                lane(&block[2]),
                lane(&block[3]),
            ]
        };
        // SAFETY: the caller's CPU has AVX (AVX-512F implies it).
        let rows = unsafe { [transpose_avx(half(0)), transpose_avx(half(4))] };
        for (k, lanes) in rows.into_iter().flatten().enumerate() {
            row(k, lanes);
        }
    }

    #[inline(always)]
    unsafe fn transpose_pair(pair: [Self; 2], mut row: impl FnMut(usize, [f64; 2])) {
        // Lanes 0..4 and 4..8 as two halves, as in `transpose`.
        let [a, b] = [pair[0].0, pair[1].0];
        // SAFETY: the caller's CPU has AVX (AVX-512F implies it).
        let pairs = unsafe {
            [
                pairs_avx([a[0], a[1], a[2], a[3]], [b[0], b[1], b[2], b[3]]),
                pairs_avx([a[4], a[5], a[6], a[7]], [b[4], b[5], b[6], b[7]]),
            ]
        };
        for (k, lanes) in pairs.into_iter().flatten().enumerate() {
            row(k, lanes);
        }
    }

    #[inline(always)]
    unsafe fn gather_block(row: impl Fn(usize) -> [f64; 4]) -> [Self; 4] {
        // SAFETY: the caller's CPU has AVX (AVX-512F implies it).
        let [low, high] = unsafe {
            [
                transpose_avx([row(0), row(1), row(2), row(3)]),
                transpose_avx([row(4), row(5), row(6), row(7)]),
            ]
        };
        let entry = |e: usize| {
            let (low, high) = (low[e], high[e]);
            simba::simd::AutoSimd([
                low[0], low[1], low[2], low[3], high[0], high[1], high[2], high[3],
            ])
        };
        [entry(0), entry(1), entry(2), entry(3)]
    }

    #[inline(always)]
    fn load_lanes(lanes: &[f64]) -> Self {
        let lanes = &lanes[..8];
        simba::simd::AutoSimd([
            lanes[0], lanes[1], lanes[2], lanes[3], lanes[4], lanes[5], lanes[6], lanes[7],
        ])
    }

    #[inline(always)]
    fn store_lanes(self, lanes: &mut [f64]) {
        lanes[..8].copy_from_slice(&self.0);
    }
}

/// `T::LANES` configurations as lanes: joint i of configuration k in lane k
/// of entry i, four joints at a time transposed in registers (the last four
/// overlapping the ones before when N is not a multiple of four).
///
/// # Safety
/// As [`BatchLanes::transpose`]: the CPU runs `T`'s instructions.
#[inline(always)]
pub(crate) unsafe fn pack<T: BatchLanes, const N: usize>(chunk: &[[f64; N]]) -> [T; N] {
    let chunk = &chunk[..T::LANES];
    if N < 4 || !T::PACK_BLOCKS {
        return inlined_array(T::zero(), |joint| T::gather(|k| chunk[k][joint]));
    }
    let mut lanes = [T::zero(); N];
    let mut start = 0;
    loop {
        let row = |k: usize| {
            let theta = &chunk[k];
            [
                theta[start],
                theta[start + 1],
                theta[start + 2],
                theta[start + 3],
            ]
        };
        // SAFETY: the caller's CPU runs `T`'s instructions.
        let block = unsafe { T::gather_block(row) };
        lanes[start..start + 4].copy_from_slice(&block);
        if start + 4 == N {
            return lanes;
        }
        start = (start + 4).min(N - 4);
    }
}

/// Entry e of lane k into `entries(outputs[k])[e]` for the `T::LANES`
/// outputs: four entries (all lanes) at a time transposed in registers and
/// stored as one row of four per output, the last one to three entries lane
/// by lane.
///
/// # Safety
/// As [`BatchLanes::transpose`]: the CPU runs `T`'s instructions.
#[inline(always)]
pub(crate) unsafe fn unpack<T: BatchLanes, O>(
    lanes: &[T],
    outputs: &mut [O],
    entries: impl Fn(&mut O) -> &mut [f64],
) {
    let outputs = &mut outputs[..T::LANES];
    let blocks = lanes.chunks_exact(4);
    let rest = blocks.remainder();
    for (index, block) in blocks.enumerate() {
        let start = 4 * index;
        let block = [block[0], block[1], block[2], block[3]];
        // SAFETY: the caller's CPU runs `T`'s instructions.
        unsafe {
            T::transpose(block, |k, row| {
                entries(&mut outputs[k])[start..start + 4].copy_from_slice(&row);
            });
        }
    }
    let start = lanes.len() - rest.len();
    for (k, output) in outputs.iter_mut().enumerate() {
        for (slot, lane) in entries(output)[start..].iter_mut().zip(rest) {
            // SAFETY: k < `T::LANES`.
            *slot = unsafe { lane.extract_unchecked(k) };
        }
    }
}

/// Err unless there is one output per configuration.
pub(crate) fn check(configurations: usize, outputs: usize) -> Result<(), BatchLengthError> {
    if configurations == outputs {
        Ok(())
    } else {
        Err(BatchLengthError {
            configurations,
            outputs,
        })
    }
}

/// One batch function: evaluates a chunk of at most `T::LANES`
/// configurations in lanes of `T` and writes one output per configuration.
pub(crate) trait Job<const N: usize> {
    /// What one configuration gives (a pose, a Jacobian, every frame's ...).
    type Output;
    /// `chunk` (`T::LANES` configurations) in lanes of `T` into `outputs`
    /// (as long as `chunk`).
    ///
    /// # Safety
    /// As [`BatchLanes::transpose`]: the CPU runs `T`'s instructions.
    unsafe fn run<T: BatchLanes>(&self, chunk: &[[f64; N]], outputs: &mut [Self::Output]);
}

/// A job of a chain that packs the chunk's θ once and hands the lanes to
/// `$body` (`|chain, lanes, outputs| ..`, under the caller's safety
/// contract) with the chain and the chunk's outputs.
macro_rules! chain_job {
    ($(#[$doc:meta])* $name:ident, $output:ty, |$chain:ident, $lanes:ident, $outputs:ident| $body:expr) => {
        $(#[$doc])*
        pub(crate) struct $name<'a, C: ?Sized>(pub(crate) &'a C);

        impl<C: LaneChain<N> + ?Sized, const N: usize> Job<N> for $name<'_, C> {
            type Output = $output;
            #[inline(always)]
            unsafe fn run<T: BatchLanes>(&self, chunk: &[[f64; N]], $outputs: &mut [$output]) {
                let $chain = self.0;
                // SAFETY: the caller's CPU runs `T`'s instructions.
                let $lanes: [T; N] = unsafe { pack::<T, N>(chunk) };
                $body
            }
        }
    };
}

chain_job!(
    /// g_e of a chain.
    ChainPoses, Se3<f64>, |chain, lanes, outputs| {
        // SAFETY: the caller's CPU runs `T`'s instructions.
        unsafe { unpack_pose(&chain.forward_kinematics_lanes(&lanes), outputs, |pose| pose) }
    }
);

chain_job!(
    /// J^s of a chain.
    ChainJacobians, SMatrix<f64, 6, N>, |chain, lanes, outputs| {
        let jacobian = chain.spatial_jacobian_lanes(&lanes);
        // SAFETY: the caller's CPU runs `T`'s instructions.
        unsafe { unpack(jacobian.as_slice(), outputs, SMatrix::as_mut_slice) }
    }
);

chain_job!(
    /// J^b of a chain.
    ChainBodyJacobians, SMatrix<f64, 6, N>, |chain, lanes, outputs| {
        let jacobian = chain.body_jacobian_lanes(&lanes);
        // SAFETY: the caller's CPU runs `T`'s instructions.
        unsafe { unpack(jacobian.as_slice(), outputs, SMatrix::as_mut_slice) }
    }
);

chain_job!(
    /// g_e, J^s and J^b of a chain from one packing of θ.
    ChainKinematics, PoseAndJacobians<f64, N>, |chain, lanes, outputs| {
        let pose = chain.forward_kinematics_lanes(&lanes);
        let spatial = chain.spatial_jacobian_lanes(&lanes);
        let body = chain.body_jacobian_lanes(&lanes);
        // SAFETY: the caller's CPU runs `T`'s instructions.
        unsafe {
            unpack_pose(&pose, outputs, |all| &mut all.pose);
            unpack(spatial.as_slice(), outputs, |all| all.spatial_jacobian.as_mut_slice());
            unpack(body.as_slice(), outputs, |all| all.body_jacobian.as_mut_slice());
        }
    }
);

/// Every frame's pose of a tree.
pub(crate) struct TreePoses<'a, R: ?Sized, const F: usize>(pub(crate) &'a R);

impl<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize> Job<N> for TreePoses<'_, R, F> {
    type Output = [Se3<f64>; F];
    #[inline(always)]
    unsafe fn run<T: BatchLanes>(&self, chunk: &[[f64; N]], outputs: &mut [[Se3<f64>; F]]) {
        // SAFETY: the caller's CPU runs `T`'s instructions.
        let theta = unsafe { pack::<T, N>(chunk) };
        let mut outputs = PosesOut::<T, F>(&mut outputs[..T::LANES], PhantomData);
        if T::LANES > 4 {
            // Eight lanes (AVX-512F): each pose's transposes split it into
            // halves of four, and interleaved with the arithmetic they made
            // the `PandaLinks` batch slower (32 ns a configuration against
            // 27 with every pose stored after the last, on an EPYC Zen 5).
            for (frame, pose) in self.0.frame_poses_lanes(&theta).iter().enumerate() {
                outputs.pose(frame, pose);
            }
        } else {
            self.0.frame_poses_lanes_each(&theta, outputs);
        }
    }
}

/// Every frame's pose in lanes into the `T::LANES` outputs of a chunk, each
/// as it is handed over ([`unpack_pose`]). Its `pose` runs only inside the
/// batch kernels, as [`ColumnsOut`]'s `column`.
struct PosesOut<'a, T, const F: usize>(&'a mut [[Se3<f64>; F]], PhantomData<T>);

impl<T: BatchLanes, const F: usize> FramePoses<T> for PosesOut<'_, T, F> {
    #[inline(always)]
    fn pose(&mut self, frame: usize, pose: &LanePose<T>) {
        // SAFETY: a value of `T` exists only inside the kernel of its lane
        // type (`Job::run`), where the CPU runs its instructions.
        unsafe { unpack_pose(pose, self.0, |poses| &mut poses[frame]) };
    }
}

/// Every frame's J^s of a tree.
pub(crate) struct TreeJacobians<'a, R: ?Sized, const F: usize>(pub(crate) &'a R);

impl<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize> Job<N>
    for TreeJacobians<'_, R, F>
{
    type Output = [SMatrix<f64, 6, N>; F];
    #[inline(always)]
    unsafe fn run<T: BatchLanes>(
        &self,
        chunk: &[[f64; N]],
        outputs: &mut [[SMatrix<f64, 6, N>; F]],
    ) {
        // SAFETY: the caller's CPU runs `T`'s instructions.
        let theta = unsafe { pack::<T, N>(chunk) };
        let outputs = &mut outputs[..T::LANES];
        self.0.frame_spatial_jacobian_columns_lanes(
            &theta,
            ColumnsOut::<T, N, F>(outputs, PhantomData),
        );
    }
}

/// The columns of every frame's J^s in lanes into the `T::LANES` outputs of
/// a chunk: each distinct column transposed once (four rows and a pair) and
/// stored into every frame it belongs to, a zero column stored as zeros.
/// Its `column` runs only inside the batch kernels: the `T` of a value
/// exists only where the CPU runs its instructions.
struct ColumnsOut<'a, T, const N: usize, const F: usize>(
    &'a mut [[SMatrix<f64, 6, N>; F]],
    PhantomData<T>,
);

impl<T: BatchLanes, const N: usize, const F: usize> JacobianColumns<T> for ColumnsOut<'_, T, N, F> {
    #[inline(always)]
    fn column(&mut self, frames: &[usize], coordinate: usize, values: Option<&[T; 6]>) {
        // SAFETY: a value of `T` exists only inside the kernel of its lane
        // type (`Job::run`), where the CPU runs its instructions.
        unsafe { unpack_column(values, self.0, |all| all, frames, coordinate) };
    }
}

/// One configuration's every frame pose and J^s, as
/// `Tree::frame_poses_and_spatial_jacobians` returns them.
type PosesAndJacobians<const N: usize, const F: usize> = ([Se3<f64>; F], [SMatrix<f64, 6, N>; F]);

/// Every frame's pose and J^s of a tree: `Tree::frame_poses_and_spatial_jacobians`
/// in lanes, from one body.
pub(crate) struct TreePosesAndJacobians<'a, R: ?Sized, const F: usize>(pub(crate) &'a R);

impl<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize> Job<N>
    for TreePosesAndJacobians<'_, R, F>
{
    type Output = PosesAndJacobians<N, F>;
    #[inline(always)]
    unsafe fn run<T: BatchLanes>(&self, chunk: &[[f64; N]], outputs: &mut [Self::Output]) {
        // SAFETY: the caller's CPU runs `T`'s instructions.
        let theta = unsafe { pack::<T, N>(chunk) };
        let mut out = BothOut::<T, N, F>(&mut outputs[..T::LANES], PhantomData);
        self.0
            .frame_poses_and_spatial_jacobian_columns_lanes(&theta, &mut out);
    }
}

/// [`PosesOut`] and [`ColumnsOut`] in one writer, into the poses and the
/// Jacobians of the `T::LANES` outputs of a chunk.
struct BothOut<'a, T, const N: usize, const F: usize>(
    &'a mut [PosesAndJacobians<N, F>],
    PhantomData<T>,
);

impl<T: BatchLanes, const N: usize, const F: usize> FramePoses<T> for BothOut<'_, T, N, F> {
    #[inline(always)]
    fn pose(&mut self, frame: usize, pose: &LanePose<T>) {
        // SAFETY: as `PosesOut::pose`.
        unsafe { unpack_pose(pose, self.0, |(poses, _)| &mut poses[frame]) };
    }
}

impl<T: BatchLanes, const N: usize, const F: usize> JacobianColumns<T> for BothOut<'_, T, N, F> {
    #[inline(always)]
    fn column(&mut self, frames: &[usize], coordinate: usize, values: Option<&[T; 6]>) {
        // SAFETY: as `ColumnsOut::column`.
        unsafe { unpack_column(values, self.0, |(_, all)| all, frames, coordinate) };
    }
}

/// Column `coordinate` of J^s in lanes into `jacobians(outputs[k])[frame]`
/// for every frame in `frames` and the `T::LANES` outputs: transposed once
/// (four rows and a pair) and stored into every frame, zeros when `values`
/// is `None`.
///
/// # Safety
/// As [`BatchLanes::transpose`]: the CPU runs `T`'s instructions.
#[inline(always)]
unsafe fn unpack_column<T: BatchLanes, O, const N: usize, const F: usize>(
    values: Option<&[T; 6]>,
    outputs: &mut [O],
    jacobians: impl Fn(&mut O) -> &mut [SMatrix<f64, 6, N>; F],
    frames: &[usize],
    coordinate: usize,
) {
    let (outputs, start) = (&mut outputs[..T::LANES], 6 * coordinate);
    let Some(&[v0, v1, v2, v3, w0, w1]) = values else {
        for all in outputs.iter_mut() {
            let all = jacobians(all);
            for &frame in frames {
                all[frame].as_mut_slice()[start..start + 6].fill(0.0);
            }
        }
        return;
    };
    // SAFETY: the caller's CPU runs `T`'s instructions.
    unsafe {
        T::transpose([v0, v1, v2, v3], |k, row| {
            let all = jacobians(&mut outputs[k]);
            for &frame in frames {
                all[frame].as_mut_slice()[start..start + 4].copy_from_slice(&row);
            }
        });
        T::transpose_pair([w0, w1], |k, pair| {
            let all = jacobians(&mut outputs[k]);
            for &frame in frames {
                all[frame].as_mut_slice()[start + 4..start + 6].copy_from_slice(&pair);
            }
        });
    }
}

/// A pose in lanes into `pose(outputs[k])` for the `T::LANES` outputs: R's
/// nine entries (column-major) and p's three as three blocks of four, the
/// third `[R_22, p_0, p_1, p_2]`.
///
/// # Safety
/// As [`BatchLanes::transpose`]: the CPU runs `T`'s instructions.
#[inline(always)]
unsafe fn unpack_pose<T: BatchLanes, O>(
    lanes: &LanePose<T>,
    outputs: &mut [O],
    pose: impl Fn(&mut O) -> &mut Se3<f64>,
) {
    let outputs = &mut outputs[..T::LANES];
    let r = lanes.rotation.as_slice();
    let p = lanes.translation.as_slice();
    // SAFETY: the caller's CPU runs `T`'s instructions.
    unsafe {
        T::transpose([r[0], r[1], r[2], r[3]], |k, row| {
            pose(&mut outputs[k]).rotation.as_mut_slice()[..4].copy_from_slice(&row);
        });
        T::transpose([r[4], r[5], r[6], r[7]], |k, row| {
            pose(&mut outputs[k]).rotation.as_mut_slice()[4..8].copy_from_slice(&row);
        });
        T::transpose([r[8], p[0], p[1], p[2]], |k, [last, x, y, z]| {
            let pose = pose(&mut outputs[k]);
            pose.rotation.as_mut_slice()[8] = last;
            pose.translation = nalgebra::Vector3::new(x, y, z);
        });
    }
}

/// `job` over every chunk of `T::LANES` configurations. When the length is
/// not a multiple of the width, the last chunk overlaps the one before (its
/// first configurations are evaluated again, to the same outputs), so that
/// every chunk is whole; a batch shorter than one chunk runs one
/// configuration at a time, in `f64`.
///
/// # Safety
/// As [`BatchLanes::transpose`]: the CPU runs `T`'s instructions.
#[inline(always)]
unsafe fn run_in<T: BatchLanes, J: Job<N> + ?Sized, const N: usize>(
    job: &J,
    thetas: &[[f64; N]],
    outputs: &mut [J::Output],
) {
    let (length, width) = (thetas.len().min(outputs.len()), T::LANES);
    if length < width {
        for (theta, output) in thetas.chunks(1).zip(outputs.chunks_mut(1)) {
            // SAFETY: `f64` needs no instructions beyond the compiled ones.
            unsafe { job.run::<f64>(theta, output) };
        }
        return;
    }
    let mut start = 0;
    loop {
        let end = start + width;
        // SAFETY: the caller's CPU runs `T`'s instructions.
        unsafe { job.run::<T>(&thetas[start..end], &mut outputs[start..end]) };
        if end == length {
            break;
        }
        start = end.min(length - width);
    }
}

/// A whole batch's work written once for any lane type `T`: what
/// [`run_at_level`] compiles three times (portable, AVX2 + FMA, AVX-512F).
/// The per-configuration batches and the blocks
/// ([`batch_blocks`](crate::batch::blocks)) both go through it.
pub(crate) trait InLanes {
    /// Does the work in lanes of `T`.
    ///
    /// # Safety
    /// As [`BatchLanes::transpose`]: the CPU runs `T`'s instructions.
    unsafe fn run_in<T: BatchLanes>(self);
}

/// The kernels compiled for AVX2 + FMA and for AVX-512F.
#[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
mod x86 {
    use simba::simd::{AutoF64x4, AutoF64x8};

    use super::InLanes;

    /// `work` in 4 lanes, compiled with AVX2 and FMA.
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn avx2<W: InLanes>(work: W) {
        // SAFETY: this function runs only where the CPU has AVX2 (and so AVX).
        unsafe { work.run_in::<AutoF64x4>() }
    }

    /// `work` in 8 lanes, compiled with AVX-512F.
    #[target_feature(enable = "avx512f,avx2,fma")]
    pub(super) fn avx512<W: InLanes>(work: W) {
        // SAFETY: this function runs only where the CPU has AVX-512F (and so AVX).
        unsafe { work.run_in::<AutoF64x8>() }
    }
}

/// `work` with the kernel of `level`.
pub(crate) fn run_at_level<W: InLanes>(level: SimdLevel, work: W) {
    match level.0 {
        #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
        // SAFETY: a `SimdLevel` other than the portable one exists only when
        // the CPU has its features (`SimdLevel::avx2`, `SimdLevel::avx512`).
        Level::Avx2 => unsafe { x86::avx2(work) },
        #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
        // SAFETY: as above.
        Level::Avx512 => unsafe { x86::avx512(work) },
        // SAFETY: `WideF64x4` runs the instructions screwgen was compiled for.
        _ => unsafe { work.run_in::<WideF64x4>() },
    }
}

/// One output per configuration: [`run_in`] as [`InLanes`].
struct Configurations<'a, J: Job<N> + ?Sized, const N: usize> {
    job: &'a J,
    thetas: &'a [[f64; N]],
    outputs: &'a mut [J::Output],
}

impl<J: Job<N> + ?Sized, const N: usize> InLanes for Configurations<'_, J, N> {
    #[inline(always)]
    unsafe fn run_in<T: BatchLanes>(self) {
        // SAFETY: the caller's CPU runs `T`'s instructions.
        unsafe { run_in::<T, J, N>(self.job, self.thetas, self.outputs) }
    }
}

/// `job` over every configuration with the kernel of `level`, after checking
/// that there is one output per configuration.
pub(crate) fn dispatch<J: Job<N> + ?Sized, const N: usize>(
    level: SimdLevel,
    job: &J,
    thetas: &[[f64; N]],
    outputs: &mut [J::Output],
) -> Result<(), BatchLengthError> {
    check(thetas.len(), outputs.len())?;
    run_at_level(
        level,
        Configurations {
            job,
            thetas,
            outputs,
        },
    );
    Ok(())
}

/// g_e of every configuration, in lanes of the widest instruction set this
/// CPU runs ([`SimdLevel::detect`]: 8 configurations at a time with
/// AVX-512F, 4 with AVX2 or the portable `wide` lanes).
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
pub fn forward_kinematics_batch<C: LaneChain<N> + ?Sized, const N: usize>(
    chain: &C,
    thetas: &[[f64; N]],
    poses: &mut [Se3<f64>],
) -> Result<(), BatchLengthError> {
    forward_kinematics_batch_with(SimdLevel::detect(), chain, thetas, poses)
}

/// [`forward_kinematics_batch`] in lanes of a given level.
///
/// # Errors
/// When `thetas` and `poses` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{forward_kinematics_batch_with, Chain, Kinematics, Se3, SimdLevel};
///
/// #[derive(Kinematics)]
/// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), g0(translation = [1, 0, 0]))]
/// struct Link;
///
/// let thetas: Vec<[f64; 1]> = (0..10).map(|i| [0.1 * i as f64]).collect();
/// let mut poses = vec![Se3::identity(); 10];
/// forward_kinematics_batch_with(SimdLevel::PORTABLE, &Link, &thetas, &mut poses)?;
/// let expected = Link.forward_kinematics(&thetas[7]);
/// assert!((poses[7].translation - expected.translation).norm() < 1e-15);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn forward_kinematics_batch_with<C: LaneChain<N> + ?Sized, const N: usize>(
    level: SimdLevel,
    chain: &C,
    thetas: &[[f64; N]],
    poses: &mut [Se3<f64>],
) -> Result<(), BatchLengthError> {
    crate::batch::Batch::at_level(level).forward_kinematics(chain, thetas, poses)
}

/// J^s of every configuration, in lanes of the widest instruction set this
/// CPU runs ([`SimdLevel::detect`]: 8 configurations at a time with
/// AVX-512F, 4 with AVX2 or the portable `wide` lanes).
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
pub fn spatial_jacobian_batch<C: LaneChain<N> + ?Sized, const N: usize>(
    chain: &C,
    thetas: &[[f64; N]],
    jacobians: &mut [SMatrix<f64, 6, N>],
) -> Result<(), BatchLengthError> {
    spatial_jacobian_batch_with(SimdLevel::detect(), chain, thetas, jacobians)
}

/// [`spatial_jacobian_batch`] in lanes of a given level.
///
/// # Errors
/// When `thetas` and `jacobians` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{spatial_jacobian_batch_with, Chain, Kinematics, SimdLevel};
/// use screwgen::nalgebra::SMatrix;
///
/// #[derive(Kinematics)]
/// #[chain(revolute(omega = [0, 0, 1], q = [0, 0, 0]), revolute(omega = [0, 0, 1], q = [1, 0, 0]))]
/// struct Planar;
///
/// let level = SimdLevel::avx2().unwrap_or(SimdLevel::PORTABLE);
/// let thetas = [[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]];
/// let mut jacobians = [SMatrix::<f64, 6, 2>::zeros(); 3];
/// spatial_jacobian_batch_with(level, &Planar, &thetas, &mut jacobians)?;
/// assert!((jacobians[2] - Planar.spatial_jacobian(&thetas[2])).amax() < 1e-15);
/// # Ok::<(), screwgen::BatchLengthError>(())
/// ```
pub fn spatial_jacobian_batch_with<C: LaneChain<N> + ?Sized, const N: usize>(
    level: SimdLevel,
    chain: &C,
    thetas: &[[f64; N]],
    jacobians: &mut [SMatrix<f64, 6, N>],
) -> Result<(), BatchLengthError> {
    crate::batch::Batch::at_level(level).spatial_jacobian(chain, thetas, jacobians)
}

/// Every frame's pose g_k for every configuration, `poses[c][k]` =
/// g_k(`thetas[c]`), in lanes of the widest instruction set this CPU runs
/// ([`SimdLevel::detect`]): the planning use, every link of many
/// configurations (for collision checks) at once.
///
/// # Errors
/// When `thetas` and `poses` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{frame_poses_batch, Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::{Matrix3, Vector3};
///
/// let at = |x: f64| Se3::from_parts(Matrix3::identity(), Vector3::new(x, 0.0, 0.0));
/// // A planar RR arm with a frame on each link.
/// let arm = PoeTree::<f64, 2, 2>::new(
///     [
///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None),
///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::x()), Some(0)),
///     ],
///     [TreeFrame::new(Some(0), at(1.0)), TreeFrame::new(Some(1), at(2.0))],
/// )?;
/// let thetas: Vec<[f64; 2]> = (0..10).map(|i| [0.1 * i as f64, -0.2]).collect();
/// let mut poses = vec![[Se3::identity(); 2]; 10];
/// frame_poses_batch(&arm, &thetas, &mut poses)?;
/// let expected = arm.frame_poses(&thetas[7]);
/// assert!((poses[7][1].translation - expected[1].translation).norm() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_poses_batch<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize>(
    tree: &R,
    thetas: &[[f64; N]],
    poses: &mut [[Se3<f64>; F]],
) -> Result<(), BatchLengthError> {
    frame_poses_batch_with(SimdLevel::detect(), tree, thetas, poses)
}

/// [`frame_poses_batch`] in lanes of a given level.
///
/// # Errors
/// When `thetas` and `poses` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{frame_poses_batch_with, Joint, PoeTree, Se3, SimdLevel, Tree, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::Vector3;
///
/// let slide = PoeTree::<f64, 1, 1>::new(
///     [TreeJoint::new(Joint::prismatic(Vector3::x()), None)],
///     [TreeFrame::new(Some(0), Se3::identity())],
/// )?;
/// let mut poses = [[Se3::identity(); 1]; 3];
/// frame_poses_batch_with(SimdLevel::PORTABLE, &slide, &[[0.1], [0.2], [0.3]], &mut poses)?;
/// assert!((poses[2][0].translation.x - 0.3).abs() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_poses_batch_with<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize>(
    level: SimdLevel,
    tree: &R,
    thetas: &[[f64; N]],
    poses: &mut [[Se3<f64>; F]],
) -> Result<(), BatchLengthError> {
    crate::batch::Batch::at_level(level).frame_poses(tree, thetas, poses)
}

/// Every frame's J^s_k for every configuration, `jacobians[c][k]` =
/// J^s_k(`thetas[c]`) (6 x N, rows [v; ω]), in lanes of the widest
/// instruction set this CPU runs ([`SimdLevel::detect`]).
///
/// # Errors
/// When `thetas` and `jacobians` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{frame_spatial_jacobians_batch, Joint, PoeTree, Se3, Tree, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::{SMatrix, Vector3};
///
/// let tree = PoeTree::<f64, 2, 2>::new(
///     [
///         TreeJoint::new(Joint::revolute(Vector3::z(), Vector3::zeros()), None),
///         TreeJoint::new(Joint::prismatic(Vector3::x()), Some(0)),
///     ],
///     [TreeFrame::new(Some(0), Se3::identity()), TreeFrame::new(Some(1), Se3::identity())],
/// )?;
/// let thetas = [[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]];
/// let mut jacobians = [[SMatrix::<f64, 6, 2>::zeros(); 2]; 3];
/// frame_spatial_jacobians_batch(&tree, &thetas, &mut jacobians)?;
/// let expected = tree.frame_spatial_jacobians(&thetas[2]);
/// assert!((jacobians[2][1] - expected[1]).amax() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_spatial_jacobians_batch<R: LaneTree<N, F> + ?Sized, const N: usize, const F: usize>(
    tree: &R,
    thetas: &[[f64; N]],
    jacobians: &mut [[SMatrix<f64, 6, N>; F]],
) -> Result<(), BatchLengthError> {
    frame_spatial_jacobians_batch_with(SimdLevel::detect(), tree, thetas, jacobians)
}

/// [`frame_spatial_jacobians_batch`] in lanes of a given level.
///
/// # Errors
/// When `thetas` and `jacobians` differ in length.
///
/// # Example
///
/// ```
/// use screwgen::{frame_spatial_jacobians_batch_with, Joint, PoeTree, Se3, SimdLevel, TreeFrame, TreeJoint};
/// use screwgen::nalgebra::{SMatrix, Vector3};
///
/// let slide = PoeTree::<f64, 1, 1>::new(
///     [TreeJoint::new(Joint::prismatic(Vector3::x()), None)],
///     [TreeFrame::new(Some(0), Se3::identity())],
/// )?;
/// let mut jacobians = [[SMatrix::<f64, 6, 1>::zeros(); 1]; 2];
/// frame_spatial_jacobians_batch_with(SimdLevel::PORTABLE, &slide, &[[0.1], [0.2]], &mut jacobians)?;
/// assert_eq!(jacobians[1][0].as_slice(), &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_spatial_jacobians_batch_with<
    R: LaneTree<N, F> + ?Sized,
    const N: usize,
    const F: usize,
>(
    level: SimdLevel,
    tree: &R,
    thetas: &[[f64; N]],
    jacobians: &mut [[SMatrix<f64, 6, N>; F]],
) -> Result<(), BatchLengthError> {
    crate::batch::Batch::at_level(level).frame_spatial_jacobians(tree, thetas, jacobians)
}
