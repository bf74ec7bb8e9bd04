//! The `dynamics` command's JSON-lines state parser, for a 6-joint model; the first byte
//! chooses `first` (a header line is allowed), the rest is the line.
#![no_main]

mod common;

use libfuzzer_sys::fuzz_target;
use servolab::dynamics::states::parse_state;

fuzz_target!(|bytes: &[u8]| {
    let Some((&flag, line)) = bytes.split_first() else { return };
    let first = flag & 1 == 1;
    if let Ok(Some(s)) = parse_state(&common::text(line), 6, first) {
        assert!(s.q.len() == 6 && s.qd.len() == 6 && s.qdd.len() == 6);
        assert!(s.tau.as_ref().is_none_or(|t| t.len() == 6));
        assert!(s.q.iter().chain(&s.qd).chain(&s.qdd).chain(s.tau.iter().flatten()).all(|x| x.is_finite()));
    }
});
