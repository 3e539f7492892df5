//! sin and cos of simba's SIMD lane types, computed in registers: the `wide`
//! ones (`WideF64x4`, `WideF32x4`, `WideF32x8`), whose instructions are chosen
//! when screwgen is compiled, and the plain-array ones (`AutoF64x4`,
//! `AutoF64x8`, `AutoF32x8`, `AutoF32x16`), which the compiler vectorises for
//! the instruction set of the function they are inlined into (the batch
//! API's AVX2 and AVX-512 kernels).

use simba::simd::{AutoF32x16, AutoF32x8, SimdBool, SimdValue, WideF32x4, WideF32x8, WideF64x4};
#[cfg(not(any(target_arch = "x86", target_arch = "x86_64")))]
use simba::simd::{AutoF64x4, AutoF64x8};

use crate::scalar::simd_real::SimdReal;
use crate::scalar::trig::{PIO2_PARTS, ROUNDER};

/// sin and cos in lanes: x = n π/2 + r (three-part Cody–Waite reduction,
/// n rounded with the 1.5 · 2^52 trick so that no lane leaves the
/// registers), minimax polynomials on [−π/4, π/4], and the quadrant chosen
/// by masks. Lanes with |x| > 1e5 (or NaN) are recomputed one by one with
/// the scalar kernel.
#[inline(always)]
fn lanes_sin_cos<T>(x: T, reduction: &Reduction) -> (T, T)
where
    T: SimdReal + SimdValue,
    T::Element: SimdReal + Copy,
{
    lanes_sin_cos_with(x, reduction, |a, b, c| a * b + c)
}

/// [`lanes_sin_cos`] with the polynomials' steps a · b + c computed by
/// `mul_add` (fused, where the CPU has FMA: one rounding instead of two).
#[inline(always)]
fn lanes_sin_cos_with<T>(x: T, reduction: &Reduction, mul_add: impl Fn(T, T, T) -> T) -> (T, T)
where
    T: SimdReal + SimdValue,
    T::Element: SimdReal + Copy,
{
    let c = |v: f64| -> T { nalgebra::convert(v) };
    let rounder = c(reduction.rounder);
    let (limit, reduction) = (reduction.limit, reduction.parts);
    let n = (x * c(core::f64::consts::FRAC_2_PI) + rounder) - rounder;
    let r = ((x - n * c(reduction[0])) - n * c(reduction[1])) - n * c(reduction[2]);
    let z = r * r;
    // Horner's rule, highest coefficient first: p ← z · p + c.
    let horner = |coefficients: [f64; 6]| {
        coefficients[1..]
            .iter()
            .fold(c(coefficients[0]), |p, &k| mul_add(z, p, c(k)))
    };
    let sin = mul_add(
        r * z,
        horner([
            1.58969099521155e-10,
            -2.5050760253406863e-08,
            2.755731370707007e-06,
            -0.0001984126982985795,
            0.00833333333332249,
            -0.16666666666666632,
        ]),
        r,
    );
    let cos = mul_add(
        z * z,
        horner([
            -1.1359647557788195e-11,
            2.087572321298175e-09,
            -2.7557314351390663e-07,
            2.480158728947673e-05,
            -0.001388888888887411,
            0.0416666666666666,
        ]),
        c(1.0) - c(0.5) * z,
    );
    // The quadrant n mod 4 as q = n − 4 round(n / 4) ∈ {−2, −1, 0, 1, 2}.
    let q = n - c(4.0) * ((n * c(0.25) + rounder) - rounder);
    let odd = q.simd_abs().simd_eq(c(1.0));
    let sin_negative = q.simd_ge(c(2.0)) | q.simd_le(c(-1.0));
    let cos_negative = q.simd_abs().simd_eq(c(2.0)) | q.simd_eq(c(1.0));
    let s = cos.select(odd, sin);
    let k = sin.select(odd, cos);
    let s = (-s).select(sin_negative, s);
    let k = (-k).select(cos_negative, k);
    if x.simd_abs().simd_le(c(limit)).all() {
        (s, k)
    } else {
        lane_by_lane(x)
    }
}

/// sin and cos of every lane with the scalar kernel: the rare path, kept out
/// of line so that the kernels it would be inlined into stay small.
#[cold]
#[inline(never)]
fn lane_by_lane<T>(x: T) -> (T, T)
where
    T: SimdReal + SimdValue,
    T::Element: SimdReal + Copy,
{
    let (mut s, mut k) = (x, x);
    for lane in 0..T::LANES {
        let (ls, lc) = x.extract(lane).simd_sin_cos_of();
        s.replace(lane, ls);
        k.replace(lane, lc);
    }
    (s, k)
}

/// The range reduction of one precision.
struct Reduction {
    /// π/2 in three parts, the leading ones short enough that n · part is exact.
    parts: [f64; 3],
    /// 1.5 · 2^(mantissa bits): adding and subtracting it rounds to an integer.
    rounder: f64,
    /// The largest |x| the parts reduce accurately.
    limit: f64,
}

const REDUCTION_F64: Reduction = Reduction {
    parts: [PIO2_PARTS[0], PIO2_PARTS[1], PIO2_PARTS[2]],
    rounder: ROUNDER,
    limit: 1e5,
};
const REDUCTION_F32: Reduction = Reduction {
    parts: [
        1.570_312_5,
        4.837_512_969_970_703e-4,
        7.549_789_954_891_882e-8,
    ],
    rounder: 12_582_912.0,
    limit: 1e3,
};

/// `impl SimdReal` for lane types of one precision.
macro_rules! lanes_sin_cos_impls {
    ($reduction:ident: $($lanes:ty),*) => {$(
        impl SimdReal for $lanes {
            #[inline(always)]
            fn simd_sin_cos_of(self) -> (Self, Self) {
                lanes_sin_cos(self, &$reduction)
            }
        }
    )*};
}

lanes_sin_cos_impls!(REDUCTION_F64: WideF64x4);
#[cfg(not(any(target_arch = "x86", target_arch = "x86_64")))]
lanes_sin_cos_impls!(REDUCTION_F64: AutoF64x4, AutoF64x8);
lanes_sin_cos_impls!(REDUCTION_F32: WideF32x4, WideF32x8, AutoF32x8, AutoF32x16);

/// The plain-array `f64` lanes on x86, which the batch API's AVX2 and
/// AVX-512 kernels compute in: `AutoF64x4`'s polynomials with FMA when the
/// CPU has it (asked once, then one cached test per call), else as
/// elsewhere; `AutoF64x8` as elsewhere.
#[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
mod x86 {
    use simba::simd::{AutoF64x4, AutoF64x8, AutoSimd};

    #[cfg(target_arch = "x86")]
    use core::arch::x86::{__m256d, _mm256_fmadd_pd};
    #[cfg(target_arch = "x86_64")]
    use core::arch::x86_64::{__m256d, _mm256_fmadd_pd};

    use super::{lanes_sin_cos, lanes_sin_cos_with, REDUCTION_F64};
    use crate::scalar::simd_real::SimdReal;

    /// Whether the CPU has FMA: compiled in, or reported by it.
    #[inline(always)]
    fn has_fma() -> bool {
        #[cfg(feature = "std")]
        {
            cfg!(target_feature = "fma") || std::is_x86_feature_detected!("fma")
        }
        #[cfg(not(feature = "std"))]
        {
            cfg!(target_feature = "fma")
        }
    }

    /// a · b + c of four lanes, fused.
    ///
    /// Always inlined and without a `#[target_feature]` of its own: only the
    /// intrinsic carries `fma`, so that inlined into the batch API's AVX2 +
    /// FMA kernel the whole lane sin/cos is inlined too and `vfmadd`s are
    /// emitted in place (a `#[target_feature]` function can only be
    /// `#[inline]`, and LLVM kept the fused sin/cos out of line, its calls
    /// spilling every live register). Elsewhere the intrinsic is called out
    /// of line.
    ///
    /// # Safety
    /// The CPU has FMA.
    #[inline(always)]
    unsafe fn fused(a: [f64; 4], b: [f64; 4], c: [f64; 4]) -> [f64; 4] {
        // SAFETY: `__m256d` and `[f64; 4]` have the same size and every bit
        // pattern is valid for both; the caller's CPU has FMA (and so AVX).
        unsafe {
            let [a, b, c] = [a, b, c].map(|v| core::mem::transmute::<[f64; 4], __m256d>(v));
            core::mem::transmute::<__m256d, [f64; 4]>(_mm256_fmadd_pd(a, b, c))
        }
    }

    /// sin and cos of four lanes with FMA.
    ///
    /// # Safety
    /// The CPU has FMA.
    #[inline(always)]
    unsafe fn sin_cos_x4(x: AutoF64x4) -> (AutoF64x4, AutoF64x4) {
        // SAFETY: the caller's CPU has FMA.
        lanes_sin_cos_with(x, &REDUCTION_F64, |a, b, c| {
            AutoSimd(unsafe { fused(a.0, b.0, c.0) })
        })
    }

    /// Without FMA: kept out of line, so that the kernels, which run only
    /// where the CPU has FMA, stay small.
    #[cold]
    #[inline(never)]
    fn unfused<T: SimdReal + simba::simd::SimdValue<Element = f64>>(x: T) -> (T, T) {
        lanes_sin_cos(x, &REDUCTION_F64)
    }

    /// `lane_mul_add` and `lane_neg_mul_add` of plain-array lanes, with
    /// `std`: `lanewise_mul_add` (one `vfmadd` a lane in FMA code).
    macro_rules! lanewise_fma {
        () => {
            #[cfg(feature = "std")]
            #[inline(always)]
            fn lane_mul_add(self, b: Self, c: Self) -> Self {
                lanewise_mul_add(self, b, c)
            }

            #[cfg(feature = "std")]
            #[inline(always)]
            fn lane_neg_mul_add(self, b: Self, c: Self) -> Self {
                lanewise_mul_add(-self, b, c)
            }
        };
    }

    /// `impl SimdReal` for plain-array lanes with `$fused` as their FMA kernel.
    macro_rules! fused_or_not {
        ($($lanes:ty: $fused:ident),*) => {$(
            impl SimdReal for $lanes {
                #[inline(always)]
                fn simd_sin_cos_of(self) -> (Self, Self) {
                    if has_fma() {
                        // SAFETY: the CPU has FMA.
                        unsafe { $fused(self) }
                    } else {
                        unfused(self)
                    }
                }

                lanewise_fma!();
            }
        )*};
    }

    fused_or_not!(AutoF64x4: sin_cos_x4);

    // Eight lanes' sin/cos stays unfused: two halves of four with FMA were
    // not inlined into the AVX-512 kernel, which then ran 5x slower (timed).
    impl SimdReal for AutoF64x8 {
        #[inline(always)]
        fn simd_sin_cos_of(self) -> (Self, Self) {
            lanes_sin_cos(self, &REDUCTION_F64)
        }

        lanewise_fma!();
    }

    /// a · b + c lane by lane with `f64::mul_add`: inlined into the batch
    /// kernels (compiled with FMA) the lanes become one `vfmadd` (or
    /// `vfnmadd` for −a).
    #[cfg(feature = "std")]
    #[inline(always)]
    fn lanewise_mul_add<const L: usize>(
        a: AutoSimd<[f64; L]>,
        b: AutoSimd<[f64; L]>,
        c: AutoSimd<[f64; L]>,
    ) -> AutoSimd<[f64; L]> {
        let mut lanes = c.0;
        for (k, lane) in lanes.iter_mut().enumerate() {
            *lane = a.0[k].mul_add(b.0[k], *lane);
        }
        AutoSimd(lanes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scalar::real::Real;
    use crate::test_util::ulps;

    /// The worst error in ulp of `sin_cos` on 800 000 arguments up to 2e5
    /// (beyond 1e5 the scalar kernel's lane-by-lane path).
    fn worst_ulps(sin_cos: impl Fn([f64; 4]) -> ([f64; 4], [f64; 4])) -> f64 {
        let mut worst: f64 = 0.0;
        let mut state = 0x1234_5678_9abc_def1u64;
        for round in 0..200_000 {
            let xs: [f64; 4] = core::array::from_fn(|_| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                let u = (state >> 11) as f64 / (1u64 << 53) as f64;
                let width = [1.0, 7.0, 100.0, 2e5][round % 4];
                (2.0 * u - 1.0) * width
            });
            let (s, c) = sin_cos(xs);
            for (k, &x) in xs.iter().enumerate() {
                let (es, ec) = x.sin_cos();
                worst = worst.max(ulps(s[k], es)).max(ulps(c[k], ec));
            }
        }
        worst
    }

    #[test]
    fn lanes_sin_cos_within_two_ulp_of_std() {
        let worst = worst_ulps(|xs| {
            let (s, c) = WideF64x4(wide::f64x4::from(xs)).simd_sin_cos_of();
            (s.0.to_array(), c.0.to_array())
        });
        assert!(worst <= 2.0, "worst {worst} ulp");
    }

    /// The plain-array lanes, fused where this CPU has FMA (and through the
    /// unfused kernel in either case).
    #[test]
    fn auto_lanes_sin_cos_within_two_ulp_of_std() {
        use simba::simd::{AutoF64x4, AutoF64x8, AutoSimd};
        let four = worst_ulps(|xs| {
            let (s, c) = AutoF64x4::from(xs).simd_sin_cos_of();
            (s.0, c.0)
        });
        let eight = worst_ulps(|xs| {
            let x = AutoSimd(core::array::from_fn(|k| {
                xs[k % 4] * if k < 4 { 1.0 } else { -1.0 }
            }));
            let (s, c): (AutoF64x8, AutoF64x8) = x.simd_sin_cos_of();
            for k in 0..4 {
                assert_eq!(s.0[k + 4], -s.0[k], "sin is odd");
                assert_eq!(c.0[k + 4], c.0[k], "cos is even");
            }
            (
                core::array::from_fn(|k| s.0[k]),
                core::array::from_fn(|k| c.0[k]),
            )
        });
        let unfused = worst_ulps(|xs| {
            let (s, c) = lanes_sin_cos(AutoF64x4::from(xs), &REDUCTION_F64);
            (s.0, c.0)
        });
        assert!(
            four <= 2.0 && eight <= 2.0 && unfused <= 2.0,
            "worst {four}, {eight}, {unfused} ulp"
        );
    }

    #[test]
    fn f32_lanes_sin_cos_are_accurate() {
        let xs = [-3.0f32, -0.5, 0.0, 0.25, 1.0, 2.0, 3.1, 6.2];
        let (s, c) = WideF32x8(wide::f32x8::from(xs)).simd_sin_cos_of();
        for (k, &x) in xs.iter().enumerate() {
            let (es, ec) = (f64::from(x).sin(), f64::from(x).cos());
            assert!((f64::from(s.extract(k)) - es).abs() < 3e-7, "sin {x}");
            assert!((f64::from(c.extract(k)) - ec).abs() < 3e-7, "cos {x}");
        }
    }

    #[test]
    fn special_lanes_fall_back() {
        let x = WideF64x4(wide::f64x4::from([f64::NAN, 1e9, 0.5, -2.0]));
        let (s, c) = x.simd_sin_cos_of();
        assert!(s.extract(0).is_nan());
        assert_eq!(s.extract(1), 1e9f64.sin_cos_of().0);
        assert_eq!(c.extract(3), (-2.0f64).sin_cos_of().1);
    }
}
