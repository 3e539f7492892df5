//! A fast `atan2` for `f64`, within 2 ulp of `f64::atan2` (tested).
//!
//! With t = min(|y|, |x|) / max(|y|, |x|) ∈ (0, 1] and c = j/32 the nearest
//! table point, atan t = atan c + atan r with r = (t − c) / (1 + t c),
//! |r| ≤ 1/64, where the odd Taylor polynomial to r⁹ is exact below 1e−21;
//! atan c comes from a table (head + tail, computed with 60-digit
//! arithmetic), and the octant is restored with π/2 and π (each with its
//! rounding error added back).
//! Zeros, infinities and NaN go to the platform's `atan2`. About 60
//! instructions against glibc's 140 (which rounds correctly, at that cost);
//! the closed-form inverse kinematics calls it a few dozen times a solve.

/// [head, tail] of atan(j/32), j = 0..=32, padded with zeros to 64 rows
/// (a power of two: the index is masked, never checked).
const TABLE: [[f64; 2]; 64] = [
    [0.0, 0.0],
    [0.031239833430268277, -1.188442711587748e-18],
    [0.06241880999595735, -1.5490756308295046e-18],
    [0.09347678115858947, -6.2844725995420954e-18],
    [0.12435499454676144, -3.1253241424539383e-18],
    [0.15499674192394097, 9.585415594114324e-18],
    [0.18534794999569476, 4.180692268843079e-18],
    [0.21535769969773805, 4.738160130078733e-19],
    [0.24497866312686414, 1.0698755618734451e-17],
    [0.2741674511196588, 8.261353575163773e-18],
    [0.3028848683749714, -1.1010827903001369e-17],
    [0.3310960767041321, -7.952610375793799e-18],
    [0.35877067027057225, -2.4623815582638635e-17],
    [0.38588266939807375, 2.378822732491941e-17],
    [0.4124104415973873, -1.587652227770689e-17],
    [0.43833655985795783, -2.494277030626541e-17],
    [0.4636476090008061, 2.2698777452961687e-17],
    [0.48833395105640554, -1.1373236189329585e-17],
    [0.5123894603107377, -2.5462781472855804e-17],
    [0.5358112379604637, -4.0637956834825575e-18],
    [0.5585993153435624, -5.4556305485916264e-18],
    [0.5807563535676704, -1.441464378193067e-17],
    [0.6022873461349642, 2.950430737228402e-17],
    [0.6231993299340659, 2.672403885140095e-17],
    [0.6435011087932844, 1.5834785051444286e-17],
    [0.6632029927060933, -3.076054864429649e-17],
    [0.6823165548747481, 6.943223671560008e-18],
    [0.7008544078844502, -1.987626234335816e-17],
    [0.7188299996216245, -2.1478388444456983e-17],
    [0.7362574289814281, 3.473937648299457e-17],
    [0.7531512809621944, -2.4256934659182068e-17],
    [0.7695264804056583, -3.704991905602721e-17],
    [core::f64::consts::FRAC_PI_4, 3.061616997868383e-17],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
    [0.0, 0.0],
];

/// π/2 as head + tail.
const FRAC_PI_2: [f64; 2] = [core::f64::consts::FRAC_PI_2, 6.123233995736766e-17];
/// π as head + tail.
const PI: [f64; 2] = [core::f64::consts::PI, 1.2246467991473532e-16];

/// 1.5 · 2^52: adding it rounds a value in [0, 2^51) to an integer, which
/// is then the low bits of the sum.
const ROUNDER: f64 = 6_755_399_441_055_744.0;

/// atan2(y, x): the angle of (x, y) in [−π, π].
#[inline(always)]
pub fn atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay > ax;
    let (low, high) = if swap { (ax, ay) } else { (ay, ax) };
    // Zeros, infinities and NaN (which fails every comparison, and with
    // `swap` false lands in `low` or `high`): the platform.
    if !((low > 0.0) & (high < f64::INFINITY)) {
        return platform_atan2(y, x);
    }
    let t = low / high;
    // t ∈ (0, 1]: j = round(32 t) ∈ 0..=32, in the low bits of the sum.
    let shifted = t * 32.0 + ROUNDER;
    let j = (shifted.to_bits() as usize) & (TABLE.len() - 1);
    let c = (shifted - ROUNDER) * (1.0 / 32.0);
    let r = (low - c * high) / (high + c * low);
    let z = r * r;
    let atan_r = r - r * z * (1.0 / 3.0 - z * (1.0 / 5.0 - z * (1.0 / 7.0 - z * (1.0 / 9.0))));
    let [head, tail] = TABLE[j];
    let angle = head + (tail + atan_r);
    let angle = if swap {
        FRAC_PI_2[0] - angle + FRAC_PI_2[1]
    } else {
        angle
    };
    let angle = if x < 0.0 {
        PI[0] - angle + PI[1]
    } else {
        angle
    };
    // y is neither zero nor NaN here.
    angle.copysign(y)
}

#[cfg(feature = "std")]
#[inline(never)]
fn platform_atan2(y: f64, x: f64) -> f64 {
    y.atan2(x)
}

#[cfg(all(not(feature = "std"), feature = "libm"))]
#[inline(never)]
fn platform_atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

#[cfg(not(any(feature = "std", feature = "libm")))]
#[inline(never)]
fn platform_atan2(y: f64, x: f64) -> f64 {
    <f64 as nalgebra::RealField>::atan2(y, x)
}

#[cfg(all(test, feature = "std"))]
mod tests {
    use super::atan2;
    use crate::test_util::Rng;

    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        let (a, b) = (a.to_bits() as i64, b.to_bits() as i64);
        // Same sign here (the angles compared are never of opposite signs
        // unless both are zero, handled above).
        (a - b).unsigned_abs()
    }

    #[test]
    fn within_two_ulp_of_std_over_all_octants_and_scales() {
        let mut rng = Rng::new(2026);
        let mut worst = 0;
        for _ in 0..2_000_000 {
            let scale = 10f64.powf(rng.uniform(-6.0, 6.0));
            let x = rng.uniform(-1.0, 1.0) * scale;
            let y = rng.uniform(-1.0, 1.0) * 10f64.powf(rng.uniform(-6.0, 6.0));
            let error = ulps(atan2(y, x), y.atan2(x));
            worst = worst.max(error);
            assert!(
                error <= 2,
                "atan2({y:e}, {x:e}): {} vs {}",
                atan2(y, x),
                y.atan2(x)
            );
        }
        println!("worst: {worst} ulp");
    }

    #[test]
    fn near_the_table_points_and_the_diagonals() {
        for j in 0..=32 {
            for k in -50i64..=50 {
                let t = j as f64 / 32.0 + k as f64 * 1e-17;
                for (y, x) in [(t, 1.0), (1.0, t), (-t, 1.0), (t, -1.0), (-1.0, -t)] {
                    let error = ulps(atan2(y, x), y.atan2(x));
                    assert!(error <= 2, "atan2({y:e}, {x:e}): {error} ulp");
                }
            }
        }
    }

    #[test]
    fn special_values_are_the_platforms() {
        let values = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            1e-310,
        ];
        for y in values {
            for x in values {
                let (ours, std) = (atan2(y, x), y.atan2(x));
                assert!(
                    ours.to_bits() == std.to_bits()
                        || (ours.is_nan() && std.is_nan())
                        || ulps(ours, std) <= 2,
                    "atan2({y}, {x}): {ours} vs {std}"
                );
            }
        }
    }
}
