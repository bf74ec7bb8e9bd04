//! `parse_scenario` on any text, with an empty base directory (so file references fail
//! fast); `builtin:` models are resolved fully, tuning included.
#![no_main]

mod common;

use libfuzzer_sys::fuzz_target;
use servolab::scenario::parse_scenario;
use std::path::PathBuf;
use std::sync::OnceLock;

/// More workspace samples than this is slow by request (tuning runs CRBA per sample), not
/// a hang: such inputs are skipped.
const MAX_SAMPLES: i64 = 10_000;

fn base_dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("servolab-fuzz-scenario-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("a scratch directory");
        dir
    })
}

/// `controller.tune.samples`, if the text is TOML and gives it as an integer.
fn samples(text: &str) -> Option<i64> {
    let table: toml::Table = text.parse().ok()?;
    table.get("controller")?.get("tune")?.get("samples")?.as_integer()
}

fuzz_target!(|bytes: &[u8]| {
    let text = common::text(bytes);
    if samples(&text).is_some_and(|s| s > MAX_SAMPLES) {
        return;
    }
    if let Ok(scenario) = parse_scenario(&text, base_dir()) {
        common::exercise(&scenario.model);
    }
});
