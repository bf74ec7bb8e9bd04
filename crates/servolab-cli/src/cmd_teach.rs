//! `servolab teach MODEL --out PROGRAM.toml [--start Q1,Q2,…] [--frame NAME] [--drives FILE]`
//!
//! The teach pendant on a terminal or a script: one command per line on stdin (the commands
//! of `servolab::program::teach::HELP`), replies on stdout, the program saved atomically to
//! `--out` after every change (before the session waits for the next command: the lines of a
//! script already read ahead are carried out first, then saved once). A terminal gets a prompt and errors that do not stop the
//! session; a script gets `teach: line N: …` on stderr for each failed line and exit code 2
//! at the end, the points recorded being saved all the same.

use crate::args::load_model;
use crate::args::parse_list;
use crate::output::{print, write_atomic};
use anyhow::{bail, Context, Result};
use servolab::program::teach::Pendant;
use servolab::program::{load_program, Program};
use std::io::{BufRead, IsTerminal, Read};
use std::path::{Component, Path, PathBuf};

/// `servolab teach`
#[derive(clap::Args)]
pub struct Args {
    /// A .urdf file, a DH table .toml file, or builtin:NAME.
    pub model: String,
    #[command(flatten)]
    pub check: crate::args::InertiaArg,
    /// The program file to write; an existing program for MODEL is continued.
    #[arg(long)]
    pub out: PathBuf,
    /// Start configuration, one value per joint [rad or m] (default: the continued program's
    /// last point, else 0 moved into the limits).
    #[arg(long, allow_hyphen_values = true)]
    pub start: Option<String>,
    /// The tool frame to jog and record (default: the last link or tool of the chain).
    #[arg(long)]
    pub frame: Option<String>,
    /// A drives file for the model, written into the program for playback.
    #[arg(long)]
    pub drives: Option<PathBuf>,
}

pub fn run(a: Args) -> Result<()> {
    let model = load_model(&a.model, None, a.drives.as_deref(), a.check)?;
    let frame = match &a.frame {
        Some(name) => match model.frame_index(name) {
            Some(f) => Some(f),
            None => {
                let names: Vec<&str> = model.frames().iter().map(|f| f.name.as_str()).collect();
                bail!("--frame: no frame '{name}' in {}; the frames are: {}", a.model, names.join(", "))
            }
        },
        None => None,
    };
    let start = match &a.start {
        Some(s) => Some(parse_list(s).map_err(|m| anyhow::anyhow!("--start: {m}"))?),
        None => None,
    };
    let out = &a.out;
    if out.is_dir() {
        bail!("--out {}: is a directory; expected a program file name", out.display());
    }
    let out_dir = match out.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let out_dir = out_dir
        .canonicalize()
        .with_context(|| format!("--out {}: the directory {} does not exist", out.display(), out_dir.display()))?;
    // the program's model and drives keys: relative to the program file
    let model_key =
        if a.model.starts_with("builtin:") { a.model.clone() } else { relative_key(Path::new(&a.model), &out_dir)? };
    let drives_key = match &a.drives {
        Some(d) => Some(relative_key(d, &out_dir)?),
        None => None,
    };

    let existed = out.exists();
    let program = if existed {
        // continue it; a file that is not a program for this model is refused and left alone
        let (mut program, _) = load_program(out, Some(&model))?;
        if let Some(f) = frame {
            let name = &model.frames()[f].name;
            if *name != program.frame {
                bail!(
                    "--frame {name}: {} was taught with frame '{}'; give --frame {} or another --out",
                    out.display(),
                    program.frame,
                    program.frame
                );
            }
        }
        if !same_model(&program.model, &model_key, &out_dir) {
            eprintln!("note: {}: model '{}' becomes '{model_key}'", out.display(), program.model);
            program.model = model_key;
        }
        if drives_key.is_some() {
            program.drives = drives_key;
        }
        let n = program.points.len();
        let last = program.points.last().map(|p| format!(", the last '{}'", p.name)).unwrap_or_default();
        print(&format!("continuing {}: {} point{}{last}\n", out.display(), n, if n == 1 { "" } else { "s" }));
        program
    } else {
        let mut program = Program::new(model_key, &model, frame.unwrap_or(model.default_tool_frame()));
        program.drives = drives_key;
        program
    };
    let mut pendant = Pendant::new(&model, program, start.as_deref()).map_err(|m| anyhow::anyhow!("{m}"))?;

    let terminal = std::io::stdin().is_terminal();
    if terminal {
        print(&format!(
            "servolab teach: {} ({} joints), tool frame {}, program {}; h for help, q to save and quit\n",
            model.name(),
            model.nv(),
            pendant.program().frame,
            out.display()
        ));
    }
    let mut session = Session { out, existed, written: false, dirty: false };
    let mut failures = 0usize;
    let mut first_failure: Option<String> = None;
    // our own buffer, so that what is already read ahead can be seen: a change is saved before
    // the session waits for the next command, not before each of a script's buffered lines
    // (which rewrote the whole program per line: O(n²) for n points)
    let mut stdin = std::io::BufReader::with_capacity(1 << 16, std::io::stdin().lock());
    let mut buf = Vec::new();
    let mut line_no = 0usize;
    loop {
        if terminal {
            print("teach> ");
        }
        buf.clear();
        // one line at a time, each bounded: `cat /dev/zero | servolab teach` must not fill memory
        let cap = servolab::input::MAX_LINE_BYTES;
        let n = (&mut stdin)
            .take(cap + 1)
            .read_until(b'\n', &mut buf)
            .context("reading the commands from standard input")?;
        if n as u64 > cap {
            bail!("standard input: line {}: longer than the limit of 16 MB ({cap} bytes)", line_no + 1);
        }
        if n == 0 {
            if terminal {
                print("\n");
            }
            break;
        }
        line_no += 1;
        let line = String::from_utf8_lossy(&buf);
        match pendant.execute(&line) {
            Ok(reply) => {
                if !reply.text.is_empty() {
                    print(&format!("{}\n", reply.text));
                }
                if reply.changed {
                    session.dirty = true;
                }
                // saved now when asked, or when no further command is waiting already
                if reply.save || (session.dirty && stdin.buffer().is_empty()) {
                    if let Err(e) = session.save(pendant.program(), reply.save) {
                        if !terminal {
                            return Err(e);
                        }
                        eprintln!("error: {e:#}");
                    }
                }
                if reply.quit {
                    break;
                }
            }
            Err(m) if terminal => eprintln!("error: {m}"),
            Err(m) => {
                // the first failure waits: alone, it becomes the one error line at the end
                let line = format!("teach: line {line_no}: {m}");
                if let Some(first) = first_failure.take() {
                    eprintln!("{first}");
                    eprintln!("{line}");
                } else if failures == 0 {
                    first_failure = Some(line);
                } else {
                    eprintln!("{line}");
                }
                failures += 1;
            }
        }
    }
    if session.dirty {
        session.save(pendant.program(), false)?;
    }
    let n = pendant.program().points.len();
    if session.written || existed {
        print(&format!("{}: {n} point{}\n", out.display(), if n == 1 { "" } else { "s" }));
    } else {
        print(&format!("no points recorded: {} not written\n", out.display()));
    }
    if let Some(first) = first_failure {
        bail!(
            "{first}; 1 of {line_no} command lines failed; {} has the {n} point{} recorded",
            out.display(),
            if n == 1 { "" } else { "s" }
        );
    }
    if failures > 0 {
        bail!(
            "{failures} of {line_no} command lines failed (see above); {} has the {n} point{} recorded",
            out.display(),
            if n == 1 { "" } else { "s" }
        );
    }
    Ok(())
}

/// The output file's state over the session.
struct Session<'a> {
    out: &'a Path,
    /// Whether the file was there at the start.
    existed: bool,
    /// Whether this session wrote it.
    written: bool,
    /// Whether the program changed since the last save.
    dirty: bool,
}

impl Session<'_> {
    /// Writes the program atomically. A program with no points is no valid file: the file
    /// goes (it held only points the operator has since undone or deleted).
    fn save(&mut self, program: &Program, asked: bool) -> Result<()> {
        if program.points.is_empty() {
            if self.out.exists() && (self.written || self.existed) {
                std::fs::remove_file(self.out).with_context(|| format!("{}: cannot remove", self.out.display()))?;
                print(&format!("no points left: removed {}\n", self.out.display()));
            }
            self.existed = false;
            self.written = false;
        } else {
            write_atomic(self.out, program.to_toml().as_bytes())?;
            self.written = true;
            if asked {
                let n = program.points.len();
                print(&format!("saved {n} point{} to {}\n", if n == 1 { "" } else { "s" }, self.out.display()));
            }
        }
        self.dirty = false;
        Ok(())
    }
}

/// `path` as the program file in `dir` should name it: relative to `dir` when they share
/// more than the root, else absolute.
fn relative_key(path: &Path, dir: &Path) -> Result<String> {
    let abs = path.canonicalize().with_context(|| format!("{}: cannot resolve the path", path.display()))?;
    Ok(relative(&abs, dir).unwrap_or(abs).to_string_lossy().into_owned())
}

/// `target` relative to `base` (both absolute, normalised), or `None` when they share no
/// more than the root (`/tmp/p` and `/home/m` are better named absolutely).
fn relative(target: &Path, base: &Path) -> Option<PathBuf> {
    let t: Vec<Component> = target.components().collect();
    let b: Vec<Component> = base.components().collect();
    let common = t.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let root = t.iter().take_while(|c| matches!(c, Component::RootDir | Component::Prefix(_))).count();
    if root == 0 || common <= root {
        return None;
    }
    let mut out = PathBuf::new();
    for _ in common..b.len() {
        out.push("..");
    }
    for c in &t[common..] {
        out.push(c);
    }
    Some(out)
}

/// Whether a program's `model` key names the same model as `key` (both relative to `dir`).
fn same_model(old: &str, key: &str, dir: &Path) -> bool {
    if old == key {
        return true;
    }
    if old.starts_with("builtin:") || key.starts_with("builtin:") {
        return false;
    }
    match (dir.join(old).canonicalize(), dir.join(key).canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::relative;
    use std::path::{Path, PathBuf};

    #[test]
    fn paths_are_relative_when_they_share_more_than_the_root() {
        let r = |t: &str, b: &str| relative(Path::new(t), Path::new(b));
        assert_eq!(r("/w/models/arm.toml", "/w/programs"), Some(PathBuf::from("../models/arm.toml")));
        assert_eq!(r("/w/arm.toml", "/w"), Some(PathBuf::from("arm.toml")));
        assert_eq!(r("/w/a/b/arm.urdf", "/w/c/d"), Some(PathBuf::from("../../a/b/arm.urdf")));
        assert_eq!(r("/work/arm.urdf", "/tmp/x"), None);
        assert_eq!(r("arm.urdf", "/tmp"), None);
    }
}
