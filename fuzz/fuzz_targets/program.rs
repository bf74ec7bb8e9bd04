//! `parse_program` on any text against the Puma 560; what parses is scheduled, written
//! with `to_toml` and must read back equal (the round trip).
#![no_main]

mod common;

use libfuzzer_sys::fuzz_target;
use servolab::program::parse_program;
use servolab::Model;
use std::sync::OnceLock;

fn puma() -> &'static Model {
    static PUMA: OnceLock<Model> = OnceLock::new();
    PUMA.get_or_init(|| servolab::model::builtin::load("puma560").expect("the builtin Puma 560"))
}

fuzz_target!(|bytes: &[u8]| {
    let text = common::text(bytes);
    let Ok(program) = parse_program(&text, puma()) else { return };
    let _ = program.schedule();
    let written = program.to_toml();
    let mut back = match parse_program(&written, puma()) {
        Ok(p) => p,
        Err(e) => panic!("to_toml's output does not parse back: {e}\n--- input\n{text}\n--- written\n{written}"),
    };
    // the header lines are where the writer put them, not where the input had them
    let mut expected = program;
    for p in expected.points.iter_mut().chain(back.points.iter_mut()) {
        p.line = None;
    }
    assert_eq!(back, expected, "the round trip through to_toml changed the program\n--- written\n{written}");
});
