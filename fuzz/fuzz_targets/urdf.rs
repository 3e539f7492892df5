//! The URDF reader and the file validator on arbitrary text: the first line
//! names the base and tip links, the rest is the URDF. A chain that reads
//! is expanded too (symbolic kinematics and emission).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| screwgen_fuzz::urdf::run(data));
