//! What every target shares: the bytes as text, and cheap calls on a parsed model.
#![allow(dead_code)] // each target uses part of it

use servolab::{dynamics, kinematics, Data, Model};

/// The input as text: invalid UTF-8 becomes U+FFFD, so every mutation reaches the parser
/// (the library's own file readers reject non-UTF-8 before parsing).
pub fn text(bytes: &[u8]) -> std::borrow::Cow<'_, str> {
    String::from_utf8_lossy(bytes)
}

/// Builds the scratch data and runs the cheap algorithms at q = q̇ = q̈ = τ = 0: whatever
/// the parser accepted must not make them panic.
pub fn exercise(model: &Model) {
    let n = model.nv();
    let zeros = vec![0.0; n];
    let mut data = Data::new(model);
    dynamics::rnea(model, &mut data, &zeros, &zeros, &zeros);
    dynamics::crba(model, &mut data, &zeros);
    dynamics::gravity(model, &mut data, &zeros);
    dynamics::aba(model, &mut data, &zeros, &zeros, &zeros);
    if !model.frames().is_empty() {
        kinematics::frame_jacobian(model, &mut data, &zeros, model.default_tool_frame());
    }
}
