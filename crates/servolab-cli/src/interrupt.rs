//! Ctrl-C (SIGINT) and SIGTERM (and SIGHUP) for the long commands (`run`, `sweep`,
//! `compare`): the first signal sets a flag that the runs check, so the finished results are
//! written (a `run`'s trace up to the interruption, a sweep's finished variants; a sweep's
//! plotting stops at the next plot) and the command ends with [`EXIT_CODE`]; a second quits at
//! once (the outputs being written atomically, it leaves no half-written file under a final
//! name).

use std::sync::atomic::{AtomicBool, Ordering};

/// The exit code of a command cut short by Ctrl-C (128 + SIGINT, as a shell reports it).
pub const EXIT_CODE: u8 = 130;

static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// The flag that the first Ctrl-C sets, its handler installed on the first call. Without a
/// handler (it could not be installed), Ctrl-C keeps its default: the process ends.
pub fn flag() -> &'static AtomicBool {
    static INSTALL: std::sync::Once = std::sync::Once::new();
    INSTALL.call_once(|| {
        let _ = ctrlc::set_handler(|| {
            if INTERRUPTED.swap(true, Ordering::SeqCst) {
                eprintln!("\ninterrupted again: quitting without writing");
                std::process::exit(EXIT_CODE.into());
            }
            eprintln!("\ninterrupting: stopping the runs, then writing what finished (Ctrl-C again to quit now)");
        });
    });
    &INTERRUPTED
}

/// Whether Ctrl-C or SIGTERM came (the handler installed by [`flag`]).
pub fn interrupted() -> bool {
    flag().load(Ordering::SeqCst)
}

/// Clears the flag once the runs have stopped (their results record the interruption), so
/// that the next signal stops what follows (a study's plotting) rather than quitting at once.
pub fn rearm() {
    INTERRUPTED.store(false, Ordering::SeqCst);
}

/// A command that Ctrl-C cut short after writing what was finished: `main` prints the
/// message as it is (no `error:`) and exits with [`EXIT_CODE`].
#[derive(Debug)]
pub struct Interrupted(pub String);

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Interrupted {}
