//! The attribute validator on structured input: chains of every joint kind
//! with numbers, fields and arithmetic in every key, wrong lengths, unknown
//! keys, scalars and snapping, written out as a struct and expanded.
#![no_main]

use screwgen_fuzz::attribute_structured::{run, Chain};

libfuzzer_sys::fuzz_target!(|input: Chain| run(input));
