//! The scalar types a chain is evaluated in.

/// A real scalar screwgen computes in: `f64` or `f32`.
///
/// It is nalgebra's [`RealField`](nalgebra::RealField) plus `Copy`, with a
/// `sin_cos` that works with `std` and, without it, through `libm`. For `f64`
/// it is screwgen's own fused kernel (one shared range reduction, within 2 ulp
/// of `f64::sin_cos`); for `f32` it is std's `sin_cos`, or without std libm's
/// fused `sincosf` (one range reduction for both, within 1 ulp, tested).
pub trait Real: nalgebra::RealField + Copy {
    /// `(sin x, cos x)`.
    fn sin_cos_of(self) -> (Self, Self);

    /// atan2(self, x): the angle of the point (x, self) in [−π, π]. For
    /// `f64` screwgen's table kernel (within 2 ulp of `f64::atan2`, tested,
    /// about 60 instructions against glibc's 140); otherwise nalgebra's `atan2`.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::Real;
    ///
    /// assert!((1.0f64.atan2_of(-1.0) - 0.75 * core::f64::consts::PI).abs() < 1e-15);
    /// ```
    #[inline(always)]
    fn atan2_of(self, x: Self) -> Self {
        nalgebra::RealField::atan2(self, x)
    }
}

impl Real for f64 {
    /// screwgen's fused kernel: one range reduction for both, within
    /// 2 ulp of `f64::sin_cos` (tested) and about a third faster.
    #[inline(always)]
    fn sin_cos_of(self) -> (Self, Self) {
        crate::scalar::trig::sin_cos(self)
    }

    #[inline(always)]
    fn atan2_of(self, x: Self) -> Self {
        crate::scalar::atan::atan2(self, x)
    }
}

impl Real for f32 {
    #[inline(always)]
    fn sin_cos_of(self) -> (Self, Self) {
        #[cfg(feature = "std")]
        {
            self.sin_cos()
        }
        #[cfg(all(not(feature = "std"), feature = "libm"))]
        {
            libm_sin_cos(self)
        }
        #[cfg(not(any(feature = "std", feature = "libm")))]
        {
            <Self as nalgebra::ComplexField>::sin_cos(self)
        }
    }
}

/// `(sin x, cos x)` from libm's fused `sincosf`: one range reduction and one
/// call per joint on an MCU, where separate `sinf` and `cosf` reduce twice.
/// Within 1 ulp of the exact values (tested over random, huge and
/// near-multiple-of-π/2 arguments).
#[cfg(any(test, all(not(feature = "std"), feature = "libm")))]
#[inline(always)]
fn libm_sin_cos(x: f32) -> (f32, f32) {
    libm::sincosf(x)
}

/// The constant `value` in `T`.
#[inline(always)]
pub(crate) fn constant<T: Real>(value: f64) -> T {
    nalgebra::convert(value)
}

/// `value` as an `f64`, for error messages (NaN if it has no `f64` form).
pub(crate) fn to_f64<T: Real>(value: T) -> f64 {
    nalgebra::try_convert(value).unwrap_or(f64::NAN)
}

/// Whether `T` carries about as many digits as `f64` (more than 10).
pub(crate) fn is_double_precision<T: Real>() -> bool {
    constant::<T>(1.0 + 1e-10) != T::one()
}

/// The machine epsilon of `T` (of `f64` or of `f32`).
pub(crate) fn epsilon<T: Real>() -> T {
    if is_double_precision::<T>() {
        constant(f64::EPSILON)
    } else {
        constant(f64::from(f32::EPSILON))
    }
}

/// The tolerance of screwgen's checks (unit axes, orthonormal rotations):
/// `1e-9` for `f64`, `1e-5` for `f32` (a few hundred of its ulps, enough for
/// axes and rotations written with 7 significant digits).
pub(crate) fn tolerance<T: Real>() -> T {
    if is_double_precision::<T>() {
        constant(1e-9)
    } else {
        constant(1e-5)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tolerance_depends_on_precision() {
        assert_eq!(tolerance::<f64>(), 1e-9);
        assert_eq!(tolerance::<f32>(), 1e-5);
    }

    #[test]
    fn sin_cos_matches_known_values() {
        // (x, sin x, cos x), from a table.
        let table: [(f64, f64, f64); 3] = [
            (0.0, 0.0, 1.0),
            (0.5, 0.479_425_538_604_203, 0.877_582_561_890_372_7),
            (-2.0, -0.909_297_426_825_681_7, -0.416_146_836_547_142_4),
        ];
        for (x, sin, cos) in table {
            let (s, c) = x.sin_cos_of();
            assert!((s - sin).abs() < 1e-15 && (c - cos).abs() < 1e-15);
            let (s, c) = (x as f32).sin_cos_of();
            assert!((s - sin as f32).abs() < 1e-6 && (c - cos as f32).abs() < 1e-6);
        }
    }

    /// |value − exact| in ulps of `f32` at `exact`.
    fn f32_ulps(value: f32, exact: f64) -> f64 {
        let magnitude = (exact.abs() as f32).max(f32::MIN_POSITIVE);
        let ulp = f64::from(f32::from_bits(magnitude.to_bits() + 1) - magnitude);
        (f64::from(value) - exact).abs() / ulp
    }

    #[test]
    fn libm_sin_cos_is_within_one_ulp_of_std_in_f64() {
        // The oracle: std's f64 sin and cos of the same (exactly widened)
        // argument, accurate to about 1e-16 relative, far below an f32 ulp.
        let mut worst = 0.0f64;
        let mut check = |x: f32| {
            let (sin, cos) = libm_sin_cos(x);
            let (exact_sin, exact_cos) = f64::from(x).sin_cos();
            let error = f32_ulps(sin, exact_sin).max(f32_ulps(cos, exact_cos));
            assert!(error <= 1.0, "x = {x:e}: {error} ulp");
            worst = worst.max(error);
        };
        let mut rng = crate::test_util::Rng::new(9);
        for range in [1.0, 10.0, 1e4, 1e8, 1e30, f64::from(f32::MAX)] {
            for _ in 0..200_000 {
                check(rng.uniform(-range, range) as f32);
            }
        }
        // Around multiples of π/2, where one of the two nearly vanishes and a
        // sloppy range reduction loses every digit: each nearest f32 and its
        // 16 neighbours on each side.
        for k in -20_000i32..=20_000 {
            let centre = (f64::from(k) * core::f64::consts::FRAC_PI_2) as f32;
            for step in -16i64..=16 {
                let bits = i64::from(centre.abs().to_bits()) + step;
                if let Ok(bits) = u32::try_from(bits) {
                    check(f32::from_bits(bits).copysign(centre));
                }
            }
        }
        for x in [0.0, -0.0, f32::MIN_POSITIVE, 1e-30, 1e-6] {
            check(x);
        }
        assert!(worst > 0.0, "the oracle is not the same function");
    }

    #[test]
    fn to_f64_is_exact_for_f32() {
        assert_eq!(to_f64(0.25f32), 0.25);
        assert!(to_f64(f32::NAN).is_nan());
    }
}
