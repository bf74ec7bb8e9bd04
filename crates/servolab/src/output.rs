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

/// The file in an output directory that lists the files of the last set written there: one
/// line per file, `HASH SIZE DEV INODE CTIME NAME` (HASH the 64-bit FNV-1a of the bytes
/// written, in hex; SIZE in bytes; DEV, INODE and CTIME — the status change time in ns —
/// those of the file as written), so that a later set removes a file only when it is still
/// exactly the one written ([`OutputSet::finish`]).
pub const SET_MANIFEST: &str = ".servolab-files";

/// What [`write_set`] found in the directory besides the set it wrote.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SetReport {
    /// Files of the previous set written there (named in [`SET_MANIFEST`]) that this set
    /// does not write: removed, so that the directory holds one run's files.
    pub removed: Vec<String>,
    /// Other files in the directory, which no set written with [`write_set`] made (left alone;
    /// a front end says so): a user's own, an older run's from before the manifest, or a
    /// previous set's file that was changed or replaced since it was written.
    pub foreign: Vec<String>,
}

/// One file of a set as [`SET_MANIFEST`] lists it.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Entry {
    hash: u64,
    size: u64,
    dev: u64,
    ino: u64,
    ctime: i128,
    name: String,
}

impl Entry {
    /// The manifest's line (without the newline).
    fn line(&self) -> String {
        format!("{:016x} {} {} {} {} {}", self.hash, self.size, self.dev, self.ino, self.ctime, self.name)
    }

    /// An entry of a manifest line; `None` for any line not of that shape (an older
    /// manifest's bare names, a forged or damaged line), which then protects nothing and
    /// removes nothing.
    fn parse(line: &str) -> Option<Self> {
        let mut it = line.splitn(6, ' ');
        let hash = u64::from_str_radix(it.next()?, 16).ok()?;
        let size = it.next()?.parse().ok()?;
        let dev = it.next()?.parse().ok()?;
        let ino = it.next()?.parse().ok()?;
        let ctime = it.next()?.parse().ok()?;
        let name = it.next()?.to_string();
        set_name_ok(&name).then_some(Entry { hash, size, dev, ino, ctime, name })
    }
}

/// Whether `name` can be a file of a set: one plain name inside the directory — not empty,
/// no `/` (nor `\`), not `.` or `..` nor hidden (a leading `.`: the manifest, temporaries),
/// no control character (the manifest is one name a line).
fn set_name_ok(name: &str) -> bool {
    !name.is_empty() && !name.starts_with('.') && !name.contains(['/', '\\']) && !name.chars().any(char::is_control)
}

/// FNV-1a, 64 bits, of `bytes`, continuing from `h` (start: [`FNV_OFFSET`]).
fn fnv1a(mut h: u64, bytes: &[u8]) -> u64 {
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// FNV-1a's offset basis.
const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// What identifies a file as written: device, inode, status change time [ns] (a file made
/// anew, even at a reused inode, or changed in any way since, has another) and size.
type FileId = (u64, u64, i128, u64);

/// The [`FileId`] of a regular file at `path` that is not a symlink, else `None`.
fn regular_id(path: &Path) -> Option<FileId> {
    use std::os::unix::fs::MetadataExt;
    let m = std::fs::symlink_metadata(path).ok()?;
    let ctime = i128::from(m.ctime()) * 1_000_000_000 + i128::from(m.ctime_nsec());
    m.file_type().is_file().then(|| (m.dev(), m.ino(), ctime, m.len()))
}

/// Whether the regular file at `path` is still exactly `e`: the same file (device, inode,
/// status change time), size and bytes (its FNV-1a hash).
fn still_written(path: &Path, e: &Entry) -> bool {
    use std::io::Read;
    if regular_id(path) != Some((e.dev, e.ino, e.ctime, e.size)) {
        return false;
    }
    // O_NOFOLLOW: a symlink swapped in since the check is not read through
    let Ok(mut f) = ({
        use std::os::unix::fs::OpenOptionsExt;
        OpenOptions::new().read(true).custom_flags(libc::O_NOFOLLOW).open(path)
    }) else {
        return false;
    };
    let (mut h, mut buf, mut total) = (FNV_OFFSET, vec![0u8; 1 << 16], 0u64);
    loop {
        match f.read(&mut buf) {
            Ok(0) => break,
            Ok(k) => {
                h = fnv1a(h, &buf[..k]);
                total += k as u64;
            }
            Err(_) => return false,
        }
    }
    total == e.size && h == e.hash
}

/// A run's output set being written into a directory, one file at a time, as one: opening it
/// takes an exclusive lock on the directory (`flock`; a second set into the same directory
/// waits until this one is finished, so their files never interleave); each file is written
/// with [`write_atomic`]; [`finish`](Self::finish) removes the previous set's files this one
/// did not write and replaces the list ([`SET_MANIFEST`]) with this set's. A set dropped
/// unfinished (an error part way) keeps the files written so far and the previous list.
///
/// The previous set's files are removed only when each is still exactly the file that set
/// wrote: a plain name inside the directory ([`SET_MANIFEST`]'s rule: no `/`, no `..`, not
/// hidden), a regular file (a symlink is never followed nor removed) with the device, inode,
/// status change time, size and bytes (FNV-1a) listed. A file the user wrote, edited or replaced under a listed
/// name, or a name in a forged list, is left alone and reported as foreign.
pub struct OutputSet {
    dir: PathBuf,
    _lock: File,
    /// The previous set's list.
    before: Vec<Entry>,
    /// This set's files so far, each with its entry when it is a regular file it wrote.
    written: Vec<(String, Option<Entry>)>,
}

impl OutputSet {
    /// Creates `dir` when missing and locks it for a new set, waiting while another set is
    /// being written there (`waiting` is called once first, for a front end to say so).
    ///
    /// Errors: an error naming the directory.
    pub fn open(dir: &Path, waiting: impl FnOnce()) -> Result<Self, Error> {
        let io = |source| Error::Io { path: dir.to_path_buf(), source };
        std::fs::create_dir_all(dir).map_err(io)?;
        let lock = File::open(dir).map_err(io)?;
        match lock.try_lock() {
            Ok(()) => {}
            Err(std::fs::TryLockError::WouldBlock) => {
                waiting();
                lock.lock().map_err(io)?;
            }
            Err(std::fs::TryLockError::Error(e)) => return Err(io(e)),
        }
        let manifest = dir.join(SET_MANIFEST);
        // the previous list, if it is a regular file (never read through a symlink)
        let text = match std::fs::symlink_metadata(&manifest) {
            Ok(m) if m.is_file() => std::fs::read_to_string(&manifest).unwrap_or_default(),
            _ => String::new(),
        };
        let before = text.lines().filter_map(Entry::parse).collect();
        Ok(OutputSet { dir: dir.to_path_buf(), _lock: lock, before, written: Vec::new() })
    }

    /// The directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Writes `bytes` as the set's file `name` ([`write_atomic`]). A name that is not a plain
    /// file name of the directory is refused.
    ///
    /// Errors: an error naming the file.
    pub fn write(&mut self, name: &str, bytes: &[u8]) -> Result<(), Error> {
        self.write_with(name, |w| w.write_all(bytes))
    }

    /// [`write`](Self::write) of what `fill` writes ([`write_atomic_with`]: buffered, the file
    /// appearing only when `fill` returns `Ok`), for a file too large to hold in memory first
    /// (a large study's `summary.json`); the bytes are hashed for the set's list as they pass.
    ///
    /// Errors: an error naming the file.
    pub fn write_with(
        &mut self,
        name: &str,
        fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    ) -> Result<(), Error> {
        let path = self.dir.join(name);
        if !set_name_ok(name) {
            let e = std::io::Error::new(ErrorKind::InvalidInput, "not a plain file name inside the directory");
            return Err(Error::Io { path, source: e });
        }
        let (mut hash, mut len) = (FNV_OFFSET, 0u64);
        write_atomic_with(&path, |w| {
            let mut hashing = Hashing { inner: w, hash: &mut hash, len: &mut len };
            fill(&mut hashing)
        })
        .map_err(|source| Error::Io { path: path.clone(), source })?;
        self.written.retain(|(n, _)| n != name);
        // listed (so a later set may remove it) only when it is the regular file just written,
        // not a device or a symlink's target written in place
        let entry = regular_id(&path).filter(|&(.., size)| size == len).map(|(dev, ino, ctime, size)| Entry {
            hash,
            size,
            dev,
            ino,
            ctime,
            name: name.to_string(),
        });
        self.written.push((name.to_string(), entry));
        Ok(())
    }

    /// Whether the set has written `name`.
    pub fn has(&self, name: &str) -> bool {
        self.written.iter().any(|(n, _)| n == name)
    }

    /// Ends the set: removes the previous set's files that this one did not write and that
    /// are still exactly as written (see [`OutputSet`]), replaces the list with this set's,
    /// releases the lock and reports what else the directory holds.
    ///
    /// Errors: an error naming the file.
    pub fn finish(self) -> Result<SetReport, Error> {
        let io_at = |path: PathBuf| move |source| Error::Io { path, source };
        let dir = &self.dir;
        let mut report = SetReport::default();
        for old in self.before.iter().filter(|e| !self.has(&e.name)) {
            let path = dir.join(&old.name);
            if still_written(&path, old) {
                std::fs::remove_file(&path).map_err(io_at(path.clone()))?;
                report.removed.push(old.name.clone());
            }
        }
        let listed: String =
            self.written.iter().filter_map(|(_, e)| e.as_ref()).map(|e| format!("{}\n", e.line())).collect();
        let manifest = dir.join(SET_MANIFEST);
        write_atomic(&manifest, listed.as_bytes()).map_err(io_at(manifest.clone()))?;
        if let Ok(entries) = std::fs::read_dir(dir) {
            for e in entries.flatten() {
                let name = e.file_name().to_string_lossy().into_owned();
                // the temporaries of a write in progress (`.NAME.….tmp`) are not a set's files
                let temporary = name.starts_with('.') && name.ends_with(".tmp");
                if name != SET_MANIFEST && !temporary && !self.has(&name) && e.file_type().is_ok_and(|t| t.is_file()) {
                    report.foreign.push(name);
                }
            }
        }
        report.foreign.sort();
        Ok(report)
    }
}

/// A writer that passes its bytes on and keeps their FNV-1a hash and count.
struct Hashing<'a> {
    inner: &'a mut dyn Write,
    hash: &'a mut u64,
    len: &'a mut u64,
}

impl Write for Hashing<'_> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let n = self.inner.write(buf)?;
        *self.hash = fnv1a(*self.hash, &buf[..n]);
        *self.len += n as u64;
        Ok(n)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}

/// Writes a run's output set (file name, contents) into `dir` (created when missing) as one
/// [`OutputSet`]: under the directory's lock (a second run into the same directory waits for
/// the first to finish writing), each file with [`write_atomic`], then the previous set's
/// files that this set does not write removed — only those still exactly as that set wrote
/// them — and the list replaced by this set's. So the directory never holds files of two
/// runs under the names of one set, and [`SetReport::foreign`] lists anything else there.
///
/// Errors: an error naming the file (or the directory).
pub fn write_set(dir: &Path, files: &[(String, Vec<u8>)]) -> Result<SetReport, Error> {
    let mut set = OutputSet::open(dir, || {})?;
    for (name, bytes) in files {
        set.write(name, bytes)?;
    }
    set.finish()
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

    /// main's `write_set` removed whatever regular file the previous list named: a forged
    /// `.servolab-files` naming a user's files (or a list left from a set whose file the user
    /// has since replaced) deleted them. Now a file is removed only when it is still exactly
    /// the file a set wrote (device, inode, size, bytes); names outside the directory, hidden
    /// ones and symlinks never are.
    #[test]
    fn a_forged_or_stale_list_never_removes_a_users_file() {
        let d = tmpdir("forged-list");
        let out = d.join("out");
        let outside = d.join("outside.txt");
        std::fs::write(&outside, b"precious").unwrap();
        std::fs::create_dir_all(&out).unwrap();
        std::fs::write(out.join("notes.txt"), b"mine").unwrap();
        std::fs::write(out.join(".hidden"), b"mine").unwrap();
        std::os::unix::fs::symlink(&outside, out.join("link.txt")).unwrap();
        // a forged list: bare names (main's format), and lines of the new shape with made-up
        // numbers, naming the user's files, a path outside, `..`, a hidden file and a symlink
        let forged = "notes.txt\n../outside.txt\n..\n.hidden\nlink.txt\n\
                      0000000000000000 4 1 1 1 notes.txt\n0000000000000000 8 1 1 1 ../outside.txt\n\
                      0000000000000000 8 1 1 1 link.txt\n0000000000000000 4 1 1 1 .hidden\n";
        std::fs::write(out.join(SET_MANIFEST), forged).unwrap();
        let r = write_set(&out, &[("a.csv".into(), b"1".to_vec())]).unwrap();
        assert!(r.removed.is_empty(), "{r:?}");
        assert_eq!(std::fs::read(out.join("notes.txt")).unwrap(), b"mine");
        assert_eq!(std::fs::read(out.join(".hidden")).unwrap(), b"mine");
        assert_eq!(std::fs::read(&outside).unwrap(), b"precious");
        assert!(std::fs::symlink_metadata(out.join("link.txt")).unwrap().file_type().is_symlink());
        assert_eq!(r.foreign, [".hidden", "notes.txt"]); // a symlink is not a file of anyone's set
                                                         // a forged line with the user's file's true device, inode, time and size but not its bytes
        let (dev, ino, ctime, len) = regular_id(&out.join("notes.txt")).unwrap();
        let line =
            Entry { hash: fnv1a(FNV_OFFSET, b"other"), size: len, dev, ino, ctime, name: "notes.txt".into() }.line();
        std::fs::write(out.join(SET_MANIFEST), format!("{line}\n")).unwrap();
        let r = write_set(&out, &[("a.csv".into(), b"1".to_vec())]).unwrap();
        assert!(r.removed.is_empty(), "{r:?}");
        assert_eq!(std::fs::read(out.join("notes.txt")).unwrap(), b"mine");
        std::fs::remove_dir_all(&d).unwrap();
    }

    /// A set's own file, untouched, is removed by the next set that does not write it; one the
    /// user edited in place or replaced (a new inode, even with the same bytes) is kept.
    #[test]
    fn only_the_previous_sets_untouched_files_are_removed() {
        // the set's directory inside a private one: "../x" must not appear beside it
        let top = tmpdir("set-own");
        let d = top.join("set");
        std::fs::create_dir(&d).unwrap();
        let files: Vec<(String, Vec<u8>)> =
            ["a.csv", "b.csv", "c.csv", "d.csv"].iter().map(|n| (n.to_string(), n.as_bytes().to_vec())).collect();
        assert_eq!(write_set(&d, &files).unwrap(), SetReport::default());
        std::fs::write(d.join("b.csv"), b"edited").unwrap(); // in place: other bytes
        std::fs::remove_file(d.join("c.csv")).unwrap();
        // past the kernel's coarse clock tick (≤ 10 ms): the new file's change time differs
        // even when it gets the freed inode back
        std::thread::sleep(std::time::Duration::from_millis(50));
        std::fs::write(d.join("c.csv"), b"c.csv").unwrap(); // replaced: the same bytes, a new file
        let r = write_set(&d, &[("e.csv".into(), b"e".to_vec())]).unwrap();
        assert_eq!(r.removed, ["a.csv", "d.csv"]);
        assert_eq!(r.foreign, ["b.csv", "c.csv"]);
        assert_eq!(names(&d), [SET_MANIFEST, "b.csv", "c.csv", "e.csv"]);
        // the new list names e.csv only; a name that is not a plain file name is refused
        let list = std::fs::read_to_string(d.join(SET_MANIFEST)).unwrap();
        assert!(list.lines().count() == 1 && list.ends_with(" e.csv\n"), "{list}");
        let mut set = OutputSet::open(&d, || {}).unwrap();
        for bad in ["../x", "a/b", ".x", "..", "", "a\nb"] {
            assert!(set.write(bad, b"x").is_err(), "{bad:?}");
        }
        drop(set);
        assert!(!top.join("x").exists());
        std::fs::remove_dir_all(&top).unwrap();
    }

    /// A second set into a directory waits for the first (held open here) and says so once.
    #[test]
    fn a_second_set_waits_for_the_first() {
        let d = tmpdir("set-wait");
        let first = OutputSet::open(&d, || panic!("nothing to wait for")).unwrap();
        let (tx, rx) = std::sync::mpsc::channel();
        let d2 = d.clone();
        let second = std::thread::spawn(move || {
            let mut set = OutputSet::open(&d2, || tx.send(()).unwrap()).unwrap();
            set.write("b.csv", b"b").unwrap();
            set.finish().unwrap()
        });
        rx.recv_timeout(std::time::Duration::from_secs(30)).expect("the second set says it waits");
        let mut first = first;
        first.write("a.csv", b"a").unwrap();
        assert!(!d.join("b.csv").exists(), "the second set wrote while the first held the lock");
        assert!(first.finish().unwrap().removed.is_empty());
        let r = second.join().unwrap();
        assert_eq!(r.removed, ["a.csv"]);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_directory_target_is_an_error() {
        let d = tmpdir("dir-target");
        assert!(write_atomic(&d, b"x").is_err());
        std::fs::remove_dir_all(&d).unwrap();
    }
}
