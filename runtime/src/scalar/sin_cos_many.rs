//! The sines and cosines of one configuration's angles, several at a time.
//!
//! A tree's generated code needs sin θ_j and cos θ_j of every joint before
//! its arithmetic. One at a time that is N scalar kernels; in AVX2 lanes it
//! is ⌈N / 4⌉ evaluations of the lane kernel (`lane_trig.rs`), 8 instead of
//! 29 for a humanoid. `SinCosMany` is what the generated bodies are
//! generic over: `ScalarTrig` (every build, the scalar kernel one angle at
//! a time, exactly the values of `Real::sin_cos_of`) and, with `simd` on
//! x86, `LaneTrig` (four angles per evaluation; compiled as AVX2 and FMA
//! when inlined into a function with those features), `WideTrig` (eight
//! per evaluation, for the whole bodies compiled for AVX-512), and `DetectedTrig`,
//! what the `Tree` methods use: `LaneTrig` inside such a function where
//! `lanes_in_one_configuration` says yes, `ScalarTrig` otherwise.

#[cfg(all(feature = "simd", any(target_arch = "x86", target_arch = "x86_64")))]
use simba::simd::AutoF64x4;

use crate::scalar::real::Real;
#[cfg(all(feature = "simd", any(target_arch = "x86", target_arch = "x86_64")))]
use crate::scalar::simd_real::SimdReal;

/// sin and cos of an array of angles: the sines, then the cosines.
pub trait SinCosMany {
    /// `(sin angles[i], cos angles[i])` for every `i`.
    fn sin_cos_many<const M: usize>(angles: &[f64; M]) -> ([f64; M], [f64; M]);
}

/// One angle at a time with screwgen's scalar kernel (`Real::sin_cos_of`):
/// the values of the per-joint calls, bit for bit.
#[derive(Clone, Copy, Debug)]
pub struct ScalarTrig;

impl SinCosMany for ScalarTrig {
    #[inline(always)]
    fn sin_cos_many<const M: usize>(angles: &[f64; M]) -> ([f64; M], [f64; M]) {
        let (mut sines, mut cosines) = ([0.0; M], [0.0; M]);
        for (i, &angle) in angles.iter().enumerate() {
            (sines[i], cosines[i]) = angle.sin_cos_of();
        }
        (sines, cosines)
    }
}

/// Four angles per evaluation of the lane kernel (`AutoF64x4`: AVX2 and FMA
/// instructions when inlined into a function compiled with them, correct but
/// slower anywhere else). Within 2 ulp of `f64::sin_cos`, as the scalar
/// kernel is, so within 4 ulp of `ScalarTrig`. The last four angles are
/// evaluated together even when they overlap the four before (no padding),
/// fewer than four are padded with zeros.
#[cfg(all(feature = "simd", any(target_arch = "x86", target_arch = "x86_64")))]
#[derive(Clone, Copy, Debug)]
pub struct LaneTrig;

#[cfg(all(feature = "simd", any(target_arch = "x86", target_arch = "x86_64")))]
impl SinCosMany for LaneTrig {
    #[inline(always)]
    fn sin_cos_many<const M: usize>(angles: &[f64; M]) -> ([f64; M], [f64; M]) {
        let (mut sines, mut cosines) = ([0.0; M], [0.0; M]);
        if M < 4 {
            let mut x = [0.0; 4];
            x[..M].copy_from_slice(angles);
            let (s, c) = AutoF64x4::from(x).simd_sin_cos_of();
            sines.copy_from_slice(&s.0[..M]);
            cosines.copy_from_slice(&c.0[..M]);
            return (sines, cosines);
        }
        let mut start = 0;
        while start < M {
            // The last chunk overlaps the one before when M is no multiple of 4.
            let at = start.min(M - 4);
            let mut x = [0.0; 4];
            x.copy_from_slice(&angles[at..at + 4]);
            let (s, c) = AutoF64x4::from(x).simd_sin_cos_of();
            sines[at..at + 4].copy_from_slice(&s.0);
            cosines[at..at + 4].copy_from_slice(&c.0);
            start += 4;
        }
        (sines, cosines)
    }
}

/// Eight angles per evaluation of the lane kernel (`AutoF64x8`, without
/// FMA: AVX-512 instructions when inlined into a function compiled for it,
/// which is where the `Tree` methods use it, a whole body in AVX-512).
/// Within 2 ulp of `f64::sin_cos`, as `LaneTrig` is. The last eight angles
/// are evaluated together even when they overlap the eight before, fewer
/// than eight are padded with zeros: the Panda's 7 joints in one
/// evaluation instead of two, the G1's 29 in four instead of eight.
#[cfg(all(feature = "simd", any(target_arch = "x86", target_arch = "x86_64")))]
#[derive(Clone, Copy, Debug)]
pub struct WideTrig;

#[cfg(all(feature = "simd", any(target_arch = "x86", target_arch = "x86_64")))]
impl SinCosMany for WideTrig {
    #[inline(always)]
    fn sin_cos_many<const M: usize>(angles: &[f64; M]) -> ([f64; M], [f64; M]) {
        use simba::simd::AutoF64x8;
        let (mut sines, mut cosines) = ([0.0; M], [0.0; M]);
        if M < 8 {
            let mut x = [0.0; 8];
            x[..M].copy_from_slice(angles);
            let (s, c) = AutoF64x8::from(x).simd_sin_cos_of();
            sines.copy_from_slice(&s.0[..M]);
            cosines.copy_from_slice(&c.0[..M]);
            return (sines, cosines);
        }
        let mut start = 0;
        while start < M {
            // The last chunk overlaps the one before when M is no multiple of 8.
            let at = start.min(M - 8);
            let mut x = [0.0; 8];
            x.copy_from_slice(&angles[at..at + 8]);
            let (s, c) = AutoF64x8::from(x).simd_sin_cos_of();
            sines[at..at + 8].copy_from_slice(&s.0);
            cosines[at..at + 8].copy_from_slice(&c.0);
            start += 8;
        }
        (sines, cosines)
    }
}

/// What the `Tree` methods of a generated `f64` tree compute their sines and
/// cosines with: `LaneTrig` in a function of its own compiled for AVX2 and
/// FMA where `lanes_in_one_configuration` says so (the body around it
/// compiled as the caller is), `ScalarTrig` otherwise, and always
/// `ScalarTrig` without `simd` and `std` or off x86.
#[derive(Clone, Copy, Debug)]
pub struct DetectedTrig;

impl SinCosMany for DetectedTrig {
    #[inline(always)]
    fn sin_cos_many<const M: usize>(angles: &[f64; M]) -> ([f64; M], [f64; M]) {
        #[cfg(all(
            feature = "simd",
            feature = "std",
            any(target_arch = "x86", target_arch = "x86_64")
        ))]
        {
            /// # Safety
            /// The CPU has AVX2 and FMA.
            #[target_feature(enable = "avx2,fma")]
            unsafe fn avx2<const M: usize>(angles: &[f64; M]) -> ([f64; M], [f64; M]) {
                LaneTrig::sin_cos_many(angles)
            }
            if lanes_in_one_configuration() {
                // SAFETY: the CPU has AVX2 and FMA (asked by
                // `lanes_in_one_configuration`).
                return unsafe { avx2(angles) };
            }
        }
        ScalarTrig::sin_cos_many(angles)
    }
}

/// Whether the generated code of one configuration should take its lane
/// path: screwgen has `simd` and `std`, and this CPU has AVX2 and FMA
/// (`SimdLevel::detect`: asked once, then cached). `false` everywhere else,
/// at compile time where no CPU can be asked, so that no_std builds keep
/// their scalar code alone.
#[inline(always)]
pub fn lanes_in_one_configuration() -> bool {
    #[cfg(all(
        feature = "simd",
        feature = "std",
        any(target_arch = "x86", target_arch = "x86_64")
    ))]
    {
        use crate::scalar::simd_level::SimdLevel;
        SimdLevel::detect() != SimdLevel::PORTABLE
    }
    #[cfg(not(all(
        feature = "simd",
        feature = "std",
        any(target_arch = "x86", target_arch = "x86_64")
    )))]
    {
        false
    }
}

/// Whether the generated code of one configuration should run whole in a
/// function compiled for AVX-512 (`sg::one_configuration`): screwgen has
/// `simd` and `std`, and this CPU has AVX-512 F and VL besides AVX2 and FMA
/// (`SimdLevel::detect`, and VL asked of the CPU; both cached). `false`
/// everywhere else.
#[inline(always)]
pub fn whole_body_in_avx512() -> bool {
    #[cfg(all(
        feature = "simd",
        feature = "std",
        any(target_arch = "x86", target_arch = "x86_64")
    ))]
    {
        use crate::scalar::simd_level::{Level, SimdLevel};
        SimdLevel::detect() == SimdLevel(Level::Avx512) && std::is_x86_feature_detected!("avx512vl")
    }
    #[cfg(not(all(
        feature = "simd",
        feature = "std",
        any(target_arch = "x86", target_arch = "x86_64")
    )))]
    {
        false
    }
}

#[cfg(all(
    test,
    feature = "simd",
    any(target_arch = "x86", target_arch = "x86_64")
))]
mod tests {
    use super::*;
    use crate::test_util::ulps;

    fn check<const M: usize>(angles: [f64; M]) {
        let (s, c) = LaneTrig::sin_cos_many(&angles);
        let (ws, wc) = WideTrig::sin_cos_many(&angles);
        let (ss, sc) = ScalarTrig::sin_cos_many(&angles);
        for i in 0..M {
            let (bs, bc) = angles[i].sin_cos_of();
            assert_eq!(
                (ss[i].to_bits(), sc[i].to_bits()),
                (bs.to_bits(), bc.to_bits())
            );
            if angles[i].is_nan() {
                assert!(s[i].is_nan() && c[i].is_nan());
                assert!(ws[i].is_nan() && wc[i].is_nan());
                continue;
            }
            let (es, ec) = angles[i].sin_cos();
            assert!(
                ulps(s[i], es) <= 2.0 && ulps(c[i], ec) <= 2.0,
                "{}",
                angles[i]
            );
            assert!(
                ulps(ws[i], es) <= 2.0 && ulps(wc[i], ec) <= 2.0,
                "{}",
                angles[i]
            );
        }
    }

    #[test]
    fn lanes_agree_with_std_for_every_length() {
        let angle = |i: usize| ((i * 37 + 11) as f64 * 0.731).sin() * 7.0;
        check::<1>(core::array::from_fn(angle));
        check::<3>(core::array::from_fn(angle));
        check::<4>(core::array::from_fn(angle));
        check::<7>(core::array::from_fn(angle));
        check::<8>(core::array::from_fn(angle));
        check::<9>(core::array::from_fn(angle));
        check::<15>(core::array::from_fn(angle));
        check::<29>(core::array::from_fn(angle));
        check::<32>(core::array::from_fn(angle));
        check::<5>([f64::NAN, 1e9, -0.0, 1e-12, 3.0]);
    }
}
