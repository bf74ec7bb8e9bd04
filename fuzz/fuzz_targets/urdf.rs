//! `parse_urdf` on any text, then the cheap algorithms on what it accepts.
#![no_main]

mod common;

use libfuzzer_sys::fuzz_target;
use servolab::model::urdf::parse_urdf;

fuzz_target!(|bytes: &[u8]| {
    if let Ok(model) = parse_urdf(&common::text(bytes), &Default::default()) {
        common::exercise(&model);
    }
});
