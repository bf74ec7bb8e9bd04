//! `parse_dh` on any text, then the cheap algorithms on what it accepts; the same text as a
//! drives file (the other model TOML), applied to the Puma 560.
#![no_main]

mod common;

use libfuzzer_sys::fuzz_target;
use servolab::model::dh::parse_dh;
use servolab::model::drives::{apply_drives, parse_drives};
use servolab::Model;
use std::sync::OnceLock;

fn puma() -> &'static Model {
    static PUMA: OnceLock<Model> = OnceLock::new();
    PUMA.get_or_init(|| servolab::model::builtin::load("puma560").expect("the builtin Puma 560"))
}

fuzz_target!(|bytes: &[u8]| {
    let text = common::text(bytes);
    if let Ok(model) = parse_dh(&text) {
        common::exercise(&model);
    }
    if let Ok(file) = parse_drives(&text) {
        let mut model = puma().clone();
        if apply_drives(&mut model, &file).is_ok() {
            common::exercise(&model);
        }
    }
});
