//! The URDF tree reader on arbitrary text, through both front ends: the
//! first line names the base link and the frames, the rest is the URDF.
//! The derive's path (`tree_from_text`) and the run-time loader's
//! (`read_tree` then `checked`) must accept the same files and give the
//! same numbers, bit for bit; every error must point inside the text.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| screwgen_fuzz::urdf_tree::run(data));
