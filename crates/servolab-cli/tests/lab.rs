//! `servolab lab`: the binary prints its URL, serves the API from the folder it was started
//! in, writes a program exactly as `servolab teach` does, and stops cleanly on Ctrl-C.

mod common;
use common::{repo, tmpdir};

use serde_json::{json, Value};
use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// `servolab lab ARGS… --port 0` started in the repository; its child and its base URL's
/// host:port (read from the first line it prints).
fn lab(args: &[&str]) -> (Child, String) {
    let (child, first) =
        start(Command::new(env!("CARGO_BIN_EXE_servolab")).arg("lab").args(args).args(["--port", "0"]));
    let url = first.trim().strip_prefix("servolab lab: http://").unwrap_or_else(|| panic!("printed {first:?}"));
    (child, url.trim_end_matches('/').to_string())
}

/// `cmd` (a `servolab lab …`) started in the repository, its output piped: the child and the
/// first line it prints.
fn start(cmd: &mut Command) -> (Child, String) {
    let mut child = cmd.current_dir(repo("")).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("runs");
    let mut first = String::new();
    BufReader::new(child.stdout.as_mut().unwrap()).read_line(&mut first).unwrap();
    (child, first)
}

/// One HTTP/1.1 request (Connection: close): the status and the body.
fn request(host: &str, method: &str, path: &str, body: &str) -> (u16, String) {
    let mut s = TcpStream::connect(host).unwrap();
    s.set_read_timeout(Some(Duration::from_secs(60))).unwrap();
    write!(
        s,
        "{method} {path} HTTP/1.1\r\nHost: {host}\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
        body.len()
    )
    .unwrap();
    let mut raw = String::new();
    s.read_to_string(&mut raw).unwrap();
    let (head, body) = raw.split_once("\r\n\r\n").unwrap();
    (head.split_whitespace().nth(1).unwrap().parse().unwrap(), body.to_string())
}

fn interrupt(child: &mut Child) -> std::process::ExitStatus {
    let pid = child.id().to_string();
    assert!(Command::new("kill").args(["-INT", &pid]).status().unwrap().success());
    stopped(child)
}

/// The child's exit status once it has ended after a Ctrl-C, within 10 s (killed, and the
/// test failed, if not).
fn stopped(child: &mut Child) -> std::process::ExitStatus {
    let start = Instant::now();
    loop {
        if let Some(s) = child.try_wait().unwrap() {
            return s;
        }
        if start.elapsed() > Duration::from_secs(10) {
            child.kill().unwrap();
            panic!("still running 10 s after Ctrl-C");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[test]
fn lab_prints_its_url_serves_the_folder_and_stops_on_ctrl_c() {
    let (mut child, host) = lab(&["examples/scenarios/single-joint.toml"]);
    assert!(host.starts_with("127.0.0.1:"), "{host}");
    let (status, body) = request(&host, "GET", "/api/models", "");
    assert_eq!(status, 200);
    let v: Value = serde_json::from_str(&body).unwrap();
    assert_eq!(v["initial"], json!({"scenario": "examples/scenarios/single-joint.toml"}));
    assert!(v["scenarios"].as_array().unwrap().contains(&json!("examples/scenarios/single-joint.toml")));
    let (status, _) = request(&host, "GET", "/../../etc/passwd", "");
    assert_eq!(status, 404);
    let st = interrupt(&mut child);
    assert_eq!(st.code(), Some(0), "{st:?}");
    let mut rest = String::new();
    child.stdout.take().unwrap().read_to_string(&mut rest).unwrap();
    assert!(rest.contains("servolab lab: stopped"), "{rest}");
}

/// A Ctrl-C right after the URL stops the lab, also when its parent ignores SIGINT, as a
/// shell does for a background job (the listener used to be made after the URL was
/// printed, and a signal in between was lost: the lab ran on, 14 times out of 20).
#[cfg(unix)]
#[test]
fn ctrl_c_right_after_the_url_stops_the_lab() {
    for _ in 0..10 {
        let shell = format!("trap '' INT; exec {} lab --port 0", env!("CARGO_BIN_EXE_servolab"));
        let (mut child, first) = start(Command::new("bash").args(["-c", &shell]));
        assert!(first.starts_with("servolab lab: http://127.0.0.1:"), "{first}");
        // at once (`kill` as a process takes a millisecond to start, longer than the window)
        let pid = libc::pid_t::try_from(child.id()).unwrap();
        // SAFETY: a signal to the child this test started and has not yet waited for
        assert_eq!(unsafe { libc::kill(pid, libc::SIGINT) }, 0);
        let status = stopped(&mut child);
        assert!(status.success(), "{status}");
    }
}

#[test]
fn lab_on_another_host_warns() {
    let (mut child, first) =
        start(Command::new(env!("CARGO_BIN_EXE_servolab")).args(["lab", "--host", "0.0.0.0", "--port", "0"]));
    assert!(first.starts_with("servolab lab: http://0.0.0.0:"), "{first}");
    interrupt(&mut child);
    let mut err = String::new();
    child.stderr.take().unwrap().read_to_string(&mut err).unwrap();
    assert!(err.starts_with("warning: --host 0.0.0.0: the lab is reachable from other machines"), "{err}");
}

#[test]
fn lab_with_a_bad_host_is_one_line_and_exit_2() {
    let out = Command::new(env!("CARGO_BIN_EXE_servolab"))
        .args(["lab", "--host", "nowhere", "--port", "0"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("error: --host: expected an IP address"), "{err}");
}

#[test]
fn api_program_is_byte_for_byte_what_teach_writes() {
    let (mut child, host) = lab(&[]);
    let body = json!({"model": "builtin:planar2", "motion": {"max_velocity": 2.0}, "points": [
        {"name": "a", "q": [0.1, 0.2]},
        {"name": "b", "q": [0.30000000000000004, -0.2], "dwell": 0.5},
    ]});
    let (status, reply) = request(&host, "POST", "/api/program", &body.to_string());
    interrupt(&mut child);
    assert_eq!(status, 200, "{reply}");
    let from_lab = serde_json::from_str::<Value>(&reply).unwrap()["toml"].as_str().unwrap().to_string();
    // the same program on the teach pendant
    let dir = tmpdir("lab-teach");
    let out = dir.join("p.toml");
    let mut teach = Command::new(env!("CARGO_BIN_EXE_servolab"))
        .args(["teach", "builtin:planar2", "--out", out.to_str().unwrap()])
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let script = "vmax 2\nj 1=0.1\nj 2=0.2\nr a\nj 1=0.30000000000000004\nj 2=-0.2\nr b dwell=0.5\nq\n";
    teach.stdin.take().unwrap().write_all(script.as_bytes()).unwrap();
    let st = teach.wait_with_output().unwrap();
    assert!(st.status.success(), "{}", String::from_utf8_lossy(&st.stderr));
    assert_eq!(from_lab, std::fs::read_to_string(&out).unwrap());
}
