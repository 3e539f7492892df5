//! Inverse velocity (exact, damped, redundant) and statics on arbitrary
//! finite and non-finite input: non-finite input is an error; finite input
//! is `Ok` with finite results, or an error that says why (singular, or a
//! result out of range), never `Ok` with ∞ or NaN.
#![no_main]

use screwgen_fuzz::solve::{run, Input};

libfuzzer_sys::fuzz_target!(|input: Input| run(input));
