//! `solve_ik` on arbitrary 3-joint chains, targets, initial guesses and
//! options (iterations bounded by 64, any patience and restarts). It
//! returns (libFuzzer's timeout catches a hang), and `Ok` means θ finite,
//! within the limits, the iteration and restart counts within the options,
//! and converged only within the tolerances.
#![no_main]

use screwgen_fuzz::ik::{run, Input};

libfuzzer_sys::fuzz_target!(|input: Input| run(input));
