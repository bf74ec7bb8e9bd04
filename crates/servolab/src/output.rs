//! Writing results to files atomically (a temporary, then a rename), so an interrupted run
//! never leaves a half-written file under the final name — and safely: the temporary is
//! created exclusively (never through a symlink planted at its name), a target that is not a
//! regular file (`/dev/null`, `/dev/stdout`, a FIFO) is written in place instead of being
//! replaced, and nothing the run did not create is ever removed.

use crate::Error;
use std::fs::{File, OpenOptions};
use std::io::{ErrorKind, Write};
use std::path::{Path, PathBuf};

/// Writes `bytes` to `path`.
///
/// - `path` missing, or a regular file: the bytes go to a temporary file in the same
///   directory, which is synced and renamed onto `path`, so a reader (or a run killed at any
///   moment) sees the old file or the new one, never a cut one. On Linux the temporary is
///   unnamed (`O_TMPFILE`) until it is complete, so a run killed while writing (SIGKILL,
///   power loss) leaves nothing behind; elsewhere, or on a file system without `O_TMPFILE`,
///   it is `.NAME.XXXXXXXXXXXXXXXX.tmp` with 64 random bits, created with `O_EXCL` (a file or
///   symlink already at that name is never opened, the next name is tried).
/// - `path` a symlink: the file it points to is written as above (the symlink stays).
/// - `path` a device, a FIFO or a socket (or a symlink to one, as `/dev/stdout`): written in
///   place, never replaced.
///
/// The only file ever removed is this call's own temporary, when the write fails.
///
/// Errors: the directory cannot take the file; `path` is a directory, a dangling symlink or
/// has no file name; any I/O error.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    write_atomic_with(path, |w| w.write_all(bytes))
}

/// [`write_atomic`] of what `fill` writes (buffered), for output too large to hold in memory
/// (`servolab dynamics` streams its lines): the file appears under `path` only when `fill`
/// returns `Ok`; an error from `fill` leaves nothing behind and is returned.
pub fn write_atomic_with(path: &Path, fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> std::io::Result<()> {
    let target = match std::fs::symlink_metadata(path) {
        Err(e) if e.kind() == ErrorKind::NotFound => path.to_path_buf(),
        Err(e) => return Err(e),
        Ok(m) => {
            let resolved = if m.file_type().is_symlink() {
                match std::fs::canonicalize(path) {
                    Ok(p) => p,
                    Err(e) if e.kind() == ErrorKind::NotFound => {
                        return Err(std::io::Error::new(
                            ErrorKind::NotFound,
                            "a symlink to a file that does not exist (not written through)",
                        ))
                    }
                    Err(e) => return Err(e),
                }
            } else {
                path.to_path_buf()
            };
            let meta = std::fs::metadata(&resolved)?;
            if meta.is_dir() {
                return Err(std::io::Error::new(ErrorKind::InvalidInput, "a directory, not a file"));
            }
            if !meta.is_file() {
                // a device, FIFO or socket: in place, as a shell's `>` does
                let mut f = std::io::BufWriter::with_capacity(1 << 16, OpenOptions::new().write(true).open(&resolved)?);
                return fill(&mut f).and_then(|_| f.flush());
            }
            resolved
        }
    };
    let dir = match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let Some(name) = target.file_name() else {
        return Err(std::io::Error::new(ErrorKind::InvalidInput, "not a file name"));
    };
    let name = name.to_string_lossy();
    let (file, tmp) = create_temporary(&dir, &name)?;
    let result = (|| -> std::io::Result<()> {
        let mut w = std::io::BufWriter::with_capacity(1 << 16, file);
        fill(&mut w)?;
        let file = w.into_inner().map_err(std::io::IntoInnerError::into_error)?;
        file.sync_all()?;
        let tmp = match &tmp {
            Temporary::Named(p) => p.clone(),
            Temporary::Unnamed => link_unnamed(&file, &dir, &name)?,
        };
        std::fs::rename(&tmp, &target).inspect_err(|_| {
            let _ = std::fs::remove_file(&tmp); // this call's own link, nobody else's
        })
    })();
    if result.is_err() {
        if let Temporary::Named(p) = &tmp {
            let _ = std::fs::remove_file(p); // created by this call (O_EXCL)
        }
    }
    result
}

/// Where the bytes are written before the rename.
enum Temporary {
    /// `O_TMPFILE`: no name until it is linked.
    Unnamed,
    /// A name this call created with `O_EXCL`.
    Named(PathBuf),
}

/// A fresh temporary file in `dir` for the target `name`: unnamed where the system can,
/// else a new random name made with `O_EXCL`.
fn create_temporary(dir: &Path, name: &str) -> std::io::Result<(File, Temporary)> {
    #[cfg(target_os = "linux")]
    {
        use std::os::unix::fs::OpenOptionsExt;
        let mut o = OpenOptions::new();
        o.write(true).mode(0o666).custom_flags(libc::O_TMPFILE);
        // the link that names it at the end goes through /proc/self/fd
        if Path::new("/proc/self/fd").is_dir() {
            if let Ok(f) = o.open(dir) {
                return Ok((f, Temporary::Unnamed));
            }
        }
        // EOPNOTSUPP/EISDIR/EINVAL: no O_TMPFILE here; fall back to a name
    }
    let mut last = None;
    for _ in 0..16 {
        let tmp = dir.join(temporary_name(name));
        // create_new is O_CREAT | O_EXCL: it fails on any existing entry, a symlink included,
        // and never follows one
        match OpenOptions::new().write(true).create_new(true).open(&tmp) {
            Ok(f) => return Ok((f, Temporary::Named(tmp))),
            Err(e) if e.kind() == ErrorKind::AlreadyExists => last = Some(e),
            Err(e) => return Err(e),
        }
    }
    Err(last.unwrap_or_else(|| std::io::Error::new(ErrorKind::AlreadyExists, "no free temporary name")))
}

/// `.NAME.XXXXXXXXXXXXXXXX.tmp`, the X 64 bits from the standard library's randomly keyed
/// SipHash of the time, the process and a counter.
fn temporary_name(name: &str) -> String {
    use std::hash::{BuildHasher, Hasher};
    use std::sync::atomic::{AtomicU64, Ordering};
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let mut h = std::collections::hash_map::RandomState::new().build_hasher();
    h.write_u64(COUNTER.fetch_add(1, Ordering::Relaxed));
    h.write_u32(std::process::id());
    let now = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).unwrap_or_default();
    h.write_u128(now.as_nanos());
    format!(".{name}.{:016x}.tmp", h.finish())
}

/// Gives the complete unnamed temporary `file` a fresh name in `dir` (linkat never replaces
/// nor follows what is at the new name); returns it.
#[cfg(target_os = "linux")]
fn link_unnamed(file: &File, dir: &Path, name: &str) -> std::io::Result<PathBuf> {
    use std::ffi::CString;
    use std::os::unix::ffi::OsStrExt;
    use std::os::unix::io::AsRawFd;
    let from = CString::new(format!("/proc/self/fd/{}", file.as_raw_fd())).expect("no NUL");
    let mut last = None;
    for _ in 0..16 {
        let tmp = dir.join(temporary_name(name));
        let to = CString::new(tmp.as_os_str().as_bytes())
            .map_err(|_| std::io::Error::new(ErrorKind::InvalidInput, "a NUL in the path"))?;
        // SAFETY: both paths are NUL-terminated C strings that outlive the call.
        let rc = unsafe {
            libc::linkat(libc::AT_FDCWD, from.as_ptr(), libc::AT_FDCWD, to.as_ptr(), libc::AT_SYMLINK_FOLLOW)
        };
        if rc == 0 {
            return Ok(tmp);
        }
        let e = std::io::Error::last_os_error();
        if e.kind() != ErrorKind::AlreadyExists {
            return Err(e);
        }
        last = Some(e);
    }
    Err(last.unwrap_or_else(|| std::io::Error::new(ErrorKind::AlreadyExists, "no free temporary name")))
}

#[cfg(not(target_os = "linux"))]
fn link_unnamed(_: &File, _: &Path, _: &str) -> std::io::Result<PathBuf> {
    unreachable!("unnamed temporaries are made on Linux only")
}

/// Checks, before a run's work, that `dir` can become its output directory: `dir` — or,
/// when it does not exist yet, its nearest existing ancestor — is a directory in which a file
/// can be made. So an output directory that cannot be written (a path through a regular file,
/// a read-only folder) is bad input up front, not an error after the simulation. Nothing is
/// created: the probe is this call's own temporary (unnamed on Linux), gone when it returns.
///
/// Errors: [`Error::Io`] naming `dir`.
pub fn check_output_dir(dir: &Path) -> Result<(), Error> {
    let io = |source| Error::Io { path: dir.to_path_buf(), source };
    let mut at = if dir.as_os_str().is_empty() { Path::new(".") } else { dir };
    loop {
        match std::fs::metadata(at) {
            Ok(m) if m.is_dir() => break,
            Ok(_) => {
                return Err(io(std::io::Error::new(
                    ErrorKind::InvalidInput,
                    format!("{} is not a directory", at.display()),
                )))
            }
            Err(e) if e.kind() == ErrorKind::NotFound => match at.parent() {
                Some(p) if !p.as_os_str().is_empty() => at = p,
                _ => {
                    at = Path::new(".");
                }
            },
            Err(e) => return Err(io(e)),
        }
    }
    let (file, tmp) = create_temporary(at, "servolab-probe").map_err(io)?;
    drop(file);
    if let Temporary::Named(p) = tmp {
        let _ = std::fs::remove_file(p); // created by this call (O_EXCL)
    }
    Ok(())
}

/// Creates `dir` and writes each (file name, contents) of `files` into it with
/// [`write_atomic`]; an error names the file (or the directory).
pub fn write_files(dir: &Path, files: &[(String, Vec<u8>)]) -> Result<(), Error> {
    std::fs::create_dir_all(dir).map_err(|source| Error::Io { path: dir.to_path_buf(), source })?;
    for (name, bytes) in files {
        let path = dir.join(name);
        write_atomic(&path, bytes).map_err(|source| Error::Io { path, source })?;
    }
    Ok(())
}

/// The file in an output directory that lists the files of the last set written there (one
/// name a line).
pub const SET_MANIFEST: &str = ".servolab-files";

/// What [`write_set`] found in the directory besides the set it wrote.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SetReport {
    /// Files of the previous set written there (named in [`SET_MANIFEST`]) that this set
    /// does not write: removed, so that the directory holds one run's files.
    pub removed: Vec<String>,
    /// Other files in the directory, which no set written with [`write_set`] made (left alone;
    /// a front end says so): a user's own, or an older run's from before the manifest.
    pub foreign: Vec<String>,
}

/// Writes a run's output set (file name, contents) into `dir` (created when missing) as one:
/// holding an exclusive lock on the directory (`flock`; a second run into the same directory
/// waits for the first to finish writing: their files never interleave), each file with
/// [`write_atomic`], then the files that the previous set's list ([`SET_MANIFEST`]) names and
/// this set does not write are removed — only those, and only regular files: what a set of
/// servolab's wrote — and the list is replaced (atomically too) by this set's names. So the
/// directory never holds files of two runs under the names of one set, and
/// [`SetReport::foreign`] lists anything else there.
///
/// Errors: an error naming the file (or the directory).
pub fn write_set(dir: &Path, files: &[(String, Vec<u8>)]) -> Result<SetReport, Error> {
    let io_at = |path: PathBuf| move |source| Error::Io { path, source };
    std::fs::create_dir_all(dir).map_err(io_at(dir.to_path_buf()))?;
    let lock = File::open(dir).map_err(io_at(dir.to_path_buf()))?;
    lock.lock().map_err(io_at(dir.to_path_buf()))?;
    let manifest = dir.join(SET_MANIFEST);
    // the previous list, if it is a regular file (never read through a symlink)
    let before = match std::fs::symlink_metadata(&manifest) {
        Ok(m) if m.is_file() => std::fs::read_to_string(&manifest).unwrap_or_default(),
        _ => String::new(),
    };
    for (name, bytes) in files {
        let path = dir.join(name);
        write_atomic(&path, bytes).map_err(|source| Error::Io { path, source })?;
    }
    let ours = |n: &str| files.iter().any(|(f, _)| f == n);
    let mut report = SetReport::default();
    for old in before.lines().filter(|n| !n.is_empty() && !n.contains('/') && !n.starts_with('.') && !ours(n)) {
        let path = dir.join(old);
        if std::fs::symlink_metadata(&path).is_ok_and(|m| m.is_file()) {
            std::fs::remove_file(&path).map_err(io_at(path.clone()))?;
            report.removed.push(old.to_string());
        }
    }
    let listed: String = files.iter().map(|(f, _)| format!("{f}\n")).collect();
    write_atomic(&manifest, listed.as_bytes()).map_err(io_at(manifest.clone()))?;
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            // the temporaries of a write in progress (`.NAME.….tmp`) are not a set's files
            let temporary = name.starts_with('.') && name.ends_with(".tmp");
            if name != SET_MANIFEST && !temporary && !ours(&name) && e.file_type().is_ok_and(|t| t.is_file()) {
                report.foreign.push(name);
            }
        }
    }
    report.foreign.sort();
    drop(lock);
    Ok(report)
}

#[cfg(all(test, target_os = "linux"))]
mod tests {
    use super::*;

    fn tmpdir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("servolab-output-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> =
            std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        v.sort();
        v
    }

    #[test]
    fn writes_and_replaces_a_regular_file_leaving_no_temporary() {
        let d = tmpdir("regular");
        let p = d.join("a.csv");
        write_atomic(&p, b"one").unwrap();
        write_atomic(&p, b"two").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        assert_eq!(names(&d), ["a.csv"]);
        std::fs::remove_dir_all(&d).unwrap();
    }

    /// The named fallback's temporaries are fresh random names: two are never equal, and a
    /// name planted in advance (old scheme `.NAME.tmpPID`) is never the one used.
    #[test]
    fn temporary_names_are_unpredictable() {
        let a = temporary_name("trace.csv");
        let b = temporary_name("trace.csv");
        assert_ne!(a, b);
        assert!(a.starts_with(".trace.csv.") && a.ends_with(".tmp") && a.len() == ".trace.csv.".len() + 20);
        assert_ne!(a, format!(".trace.csv.tmp{}", std::process::id()));
    }

    /// A symlink planted where the old writer put its temporary (`.NAME.tmpPID`), and at
    /// every name the fallback could pick, is never written through: the file outside the
    /// directory keeps its bytes.
    #[test]
    fn a_symlink_at_the_temporary_name_is_not_followed() {
        let d = tmpdir("trap-tmp");
        let outside = d.join("outside.txt");
        std::fs::write(&outside, b"precious").unwrap();
        let out = d.join("out");
        std::fs::create_dir_all(&out).unwrap();
        std::os::unix::fs::symlink(&outside, out.join(format!(".trace.csv.tmp{}", std::process::id()))).unwrap();
        write_atomic(&out.join("trace.csv"), b"data").unwrap();
        assert_eq!(std::fs::read(&outside).unwrap(), b"precious");
        assert_eq!(std::fs::read(out.join("trace.csv")).unwrap(), b"data");
        // the named fallback itself: O_EXCL refuses a planted symlink instead of following it
        let planted = out.join(".x.planted.tmp");
        std::os::unix::fs::symlink(&outside, &planted).unwrap();
        let e = OpenOptions::new().write(true).create_new(true).open(&planted).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::AlreadyExists);
        assert_eq!(std::fs::read(&outside).unwrap(), b"precious");
        std::fs::remove_dir_all(&d).unwrap();
    }

    /// A target that is a symlink keeps being one; the file it points to gets the bytes.
    #[test]
    fn a_symlink_target_is_kept_and_its_file_written() {
        let d = tmpdir("trap-link");
        let real = d.join("real.json");
        std::fs::write(&real, b"old").unwrap();
        let link = d.join("summary.json");
        std::os::unix::fs::symlink(&real, &link).unwrap();
        write_atomic(&link, b"new").unwrap();
        assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
        assert_eq!(std::fs::read(&real).unwrap(), b"new");
        // a dangling symlink is refused, not written through nor replaced
        let dangling = d.join("dangling.json");
        std::os::unix::fs::symlink(d.join("missing"), &dangling).unwrap();
        assert!(write_atomic(&dangling, b"x").is_err());
        assert!(std::fs::symlink_metadata(&dangling).unwrap().file_type().is_symlink());
        assert!(!d.join("missing").exists());
        std::fs::remove_dir_all(&d).unwrap();
    }

    /// `/dev/null` stays the character device (the old writer renamed a regular file over it,
    /// breaking it for the whole machine when run as root); a symlink to it too.
    #[test]
    fn dev_null_is_written_in_place() {
        use std::os::unix::fs::FileTypeExt;
        write_atomic(Path::new("/dev/null"), b"discarded").unwrap();
        assert!(std::fs::metadata("/dev/null").unwrap().file_type().is_char_device());
        let d = tmpdir("trap-devnull");
        let link = d.join("out.jsonl");
        std::os::unix::fs::symlink("/dev/null", &link).unwrap();
        write_atomic(&link, b"discarded").unwrap();
        assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
        assert!(std::fs::metadata("/dev/null").unwrap().file_type().is_char_device());
        assert_eq!(names(&d), ["out.jsonl"]);
        assert!(names(Path::new("/dev")).iter().all(|n| !n.starts_with(".null.")));
        std::fs::remove_dir_all(&d).unwrap();
    }

    /// A FIFO is written in place (a reader gets the bytes) and stays a FIFO.
    #[test]
    fn a_fifo_is_written_in_place() {
        use std::os::unix::fs::FileTypeExt;
        let d = tmpdir("trap-fifo");
        let fifo = d.join("pipe");
        let c = std::ffi::CString::new(fifo.to_string_lossy().as_bytes()).unwrap();
        // SAFETY: a NUL-terminated path.
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
        let reader = {
            let fifo = fifo.clone();
            std::thread::spawn(move || std::fs::read(fifo).unwrap())
        };
        write_atomic(&fifo, b"through the pipe").unwrap();
        assert_eq!(reader.join().unwrap(), b"through the pipe");
        assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
        assert_eq!(names(&d), ["pipe"]);
        std::fs::remove_dir_all(&d).unwrap();
    }

    /// Files that look like temporaries — the old scheme's `.NAME.tmpPID` of a dead process
    /// or of a live one in another PID namespace, and the new scheme's shape — are a user's
    /// (or another run's): never removed.
    #[test]
    fn files_that_look_like_temporaries_are_left_alone() {
        let d = tmpdir("trap-lookalike");
        let keep = [".trace.csv.tmp999999", ".trace.csv.tmp1", ".trace.csv.0123456789abcdef.tmp"];
        for k in keep {
            std::fs::write(d.join(k), b"mine").unwrap();
        }
        write_atomic(&d.join("trace.csv"), b"data").unwrap();
        write_files(&d, &[("trace.csv".into(), b"again".to_vec())]).unwrap();
        for k in keep {
            assert_eq!(std::fs::read(d.join(k)).unwrap(), b"mine", "{k}");
        }
        assert_eq!(names(&d).len(), keep.len() + 1);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn an_output_directory_is_checked_before_any_work() {
        let d = tmpdir("prepare");
        check_output_dir(&d.join("a/b")).unwrap();
        check_output_dir(&d).unwrap();
        assert!(names(&d).is_empty(), "nothing created, the probe is gone");
        std::fs::write(d.join("file"), b"x").unwrap();
        assert!(check_output_dir(&d.join("file")).is_err());
        assert!(check_output_dir(&d.join("file/sub")).is_err());
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_directory_target_is_an_error() {
        let d = tmpdir("dir-target");
        assert!(write_atomic(&d, b"x").is_err());
        std::fs::remove_dir_all(&d).unwrap();
    }
}
