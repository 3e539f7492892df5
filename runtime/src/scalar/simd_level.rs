//! The instruction set a batch of configurations is evaluated with, chosen
//! when the program runs.
//!
//! `wide`'s lane types pick their instructions when screwgen is compiled: on
//! the default x86-64 target that is SSE2, two `f64` per register, whatever
//! the CPU. The batch API instead compiles its kernel three times, portable,
//! AVX2 + FMA (4 `f64` lanes) and AVX-512F (8 lanes), and picks one here from
//! what the CPU reports.

/// An instruction set for the batch API, and with it its lane width.
///
/// [`SimdLevel::detect`] is the widest this CPU runs (found once, then
/// cached); [`SimdLevel::avx2`] and [`SimdLevel::avx512`] are `Some` only where
/// the CPU has them, so that a level in hand is always safe to run. The batch
/// functions (`forward_kinematics_batch` ...) use [`SimdLevel::detect`];
/// their `_with` forms take a level, for tests and benchmarks of each width.
///
/// | level | instructions | `f64` lanes |
/// |---|---|---|
/// | [`SimdLevel::PORTABLE`] | what screwgen was compiled for (`wide`'s `f64x4`: SSE2 on the default x86-64 target, NEON on aarch64) | 4 |
/// | [`SimdLevel::avx2`] | AVX2 and FMA (x86 and x86-64) | 4 |
/// | [`SimdLevel::avx512`] | AVX-512F (x86 and x86-64) | 8 |
///
/// Without `std` the CPU cannot be asked: a level other than the portable
/// one is available only if screwgen was compiled for it (for example with
/// `-C target-feature=+avx2,+fma` or `-C target-cpu=native`).
///
/// # Example
///
/// ```
/// use screwgen::SimdLevel;
///
/// let best = SimdLevel::detect();
/// assert!(best.lanes() >= SimdLevel::PORTABLE.lanes());
/// if let Some(avx2) = SimdLevel::avx2() {
///     assert_eq!((avx2.lanes(), avx2.name()), (4, "avx2"));
/// }
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SimdLevel(pub(crate) Level);

/// The instruction sets, private so that only an available one can be named.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Level {
    /// `wide`'s `f64x4` as compiled.
    Portable,
    /// AVX2 and FMA, 4 `f64` lanes.
    Avx2,
    /// AVX-512F, 8 `f64` lanes.
    Avx512,
}

impl SimdLevel {
    /// `wide`'s `f64x4` lanes, with the instructions screwgen was compiled for:
    /// runs everywhere.
    pub const PORTABLE: SimdLevel = SimdLevel(Level::Portable);

    /// AVX2 and FMA, 4 `f64` lanes, if this CPU has them (x86 and x86-64).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::SimdLevel;
    ///
    /// let level = SimdLevel::avx2().unwrap_or(SimdLevel::PORTABLE);
    /// assert_eq!(level.lanes(), 4);
    /// ```
    pub fn avx2() -> Option<SimdLevel> {
        has_avx2().then_some(SimdLevel(Level::Avx2))
    }

    /// AVX-512F, 8 `f64` lanes, if this CPU has it (x86 and x86-64).
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::SimdLevel;
    ///
    /// if let Some(level) = SimdLevel::avx512() {
    ///     assert_eq!(level.lanes(), 8);
    /// }
    /// ```
    pub fn avx512() -> Option<SimdLevel> {
        has_avx512().then_some(SimdLevel(Level::Avx512))
    }

    /// The widest level this CPU runs: AVX-512F, else AVX2 and FMA, else the
    /// portable one. The CPU is asked once; later calls read the cached answer.
    ///
    /// # Example
    ///
    /// ```
    /// use screwgen::SimdLevel;
    ///
    /// let best = SimdLevel::detect();
    /// assert!(best == SimdLevel::PORTABLE || Some(best) == SimdLevel::avx2() || Some(best) == SimdLevel::avx512());
    /// ```
    pub fn detect() -> SimdLevel {
        SimdLevel(detected())
    }

    /// Configurations evaluated per kernel call: 4 or 8.
    ///
    /// # Example
    ///
    /// ```
    /// assert_eq!(screwgen::SimdLevel::PORTABLE.lanes(), 4);
    /// ```
    pub const fn lanes(self) -> usize {
        match self.0 {
            Level::Portable | Level::Avx2 => 4,
            Level::Avx512 => 8,
        }
    }

    /// `"portable"`, `"avx2"` or `"avx512"`, for reports and benchmark names.
    ///
    /// # Example
    ///
    /// ```
    /// assert_eq!(screwgen::SimdLevel::PORTABLE.name(), "portable");
    /// ```
    pub const fn name(self) -> &'static str {
        match self.0 {
            Level::Portable => "portable",
            Level::Avx2 => "avx2",
            Level::Avx512 => "avx512",
        }
    }
}

/// Whether AVX2 and FMA may be used: compiled in, or reported by the CPU.
fn has_avx2() -> bool {
    #[cfg(all(feature = "std", any(target_arch = "x86", target_arch = "x86_64")))]
    {
        std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")
    }
    #[cfg(not(all(feature = "std", any(target_arch = "x86", target_arch = "x86_64"))))]
    {
        cfg!(all(
            any(target_arch = "x86", target_arch = "x86_64"),
            target_feature = "avx2",
            target_feature = "fma"
        ))
    }
}

/// Whether AVX-512F (with AVX2 and FMA) may be used.
fn has_avx512() -> bool {
    #[cfg(all(feature = "std", any(target_arch = "x86", target_arch = "x86_64")))]
    {
        has_avx2() && std::is_x86_feature_detected!("avx512f")
    }
    #[cfg(not(all(feature = "std", any(target_arch = "x86", target_arch = "x86_64"))))]
    {
        has_avx2()
            && cfg!(all(
                any(target_arch = "x86", target_arch = "x86_64"),
                target_feature = "avx512f"
            ))
    }
}

/// The widest level, probed once: 0 is "not yet asked".
#[cfg(all(feature = "std", any(target_arch = "x86", target_arch = "x86_64")))]
fn detected() -> Level {
    use core::sync::atomic::{AtomicU8, Ordering};
    static CACHE: AtomicU8 = AtomicU8::new(0);
    let code = match CACHE.load(Ordering::Relaxed) {
        0 => {
            let code = if has_avx512() {
                3
            } else if has_avx2() {
                2
            } else {
                1
            };
            CACHE.store(code, Ordering::Relaxed);
            code
        }
        code => code,
    };
    match code {
        3 => Level::Avx512,
        2 => Level::Avx2,
        _ => Level::Portable,
    }
}

/// The widest level, known when screwgen was compiled.
#[cfg(not(all(feature = "std", any(target_arch = "x86", target_arch = "x86_64"))))]
fn detected() -> Level {
    if has_avx512() {
        Level::Avx512
    } else if has_avx2() {
        Level::Avx2
    } else {
        Level::Portable
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn detect_is_the_widest_available_level() {
        let widest = SimdLevel::avx512()
            .or_else(SimdLevel::avx2)
            .unwrap_or(SimdLevel::PORTABLE);
        assert_eq!(SimdLevel::detect(), widest);
        // The cached answer.
        assert_eq!(SimdLevel::detect(), widest);
    }
}
