//! The lab's API over real HTTP: each test starts its own server on an ephemeral port
//! (rooted at the repository), talks to it with a minimal HTTP/1.1 client over a TcpStream
//! (raw paths, so `..` reaches the server as sent), and compares the answers with the
//! library's own functions and with closed forms.

#[path = "../../servolab/tests/common/chain.rs"]
mod chain;

use serde_json::{json, Value};
use servolab_lab::{bind, LabOptions, Stats};
use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap()
}

/// A lab on 127.0.0.1:0 rooted at the repository, served from a thread of its own.
fn start() -> (SocketAddr, Arc<Stats>) {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let rt = tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build().unwrap();
        rt.block_on(async move {
            let opts = LabOptions { root: repo(), initial: None, host: "127.0.0.1".into(), port: 0 };
            let b = bind(opts).await.unwrap();
            tx.send((b.addr, b.stats.clone())).unwrap();
            b.run(std::future::pending()).await.unwrap();
        });
    });
    rx.recv().unwrap()
}

struct Reply {
    status: u16,
    headers: String,
    body: Vec<u8>,
}

impl Reply {
    fn json(&self) -> Value {
        serde_json::from_slice(&self.body)
            .unwrap_or_else(|e| panic!("not JSON ({e}): {}", String::from_utf8_lossy(&self.body)))
    }
    fn error(&self) -> String {
        self.json()["error"].as_str().unwrap_or_else(|| panic!("no error: {}", self.json())).to_string()
    }
}

/// Decodes a chunked body.
fn unchunk(mut raw: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    loop {
        let Some(eol) = raw.windows(2).position(|w| w == b"\r\n") else { return out };
        let size = usize::from_str_radix(std::str::from_utf8(&raw[..eol]).unwrap().trim(), 16).unwrap();
        if size == 0 {
            return out;
        }
        out.extend_from_slice(&raw[eol + 2..eol + 2 + size]);
        raw = &raw[eol + 2 + size + 2..];
    }
}

fn parse(raw: &[u8]) -> Reply {
    let end = raw.windows(4).position(|w| w == b"\r\n\r\n").expect("a header block");
    let headers = String::from_utf8_lossy(&raw[..end]).to_string();
    let status = headers.split_whitespace().nth(1).unwrap().parse().unwrap();
    let rest = &raw[end + 4..];
    let body =
        if headers.to_ascii_lowercase().contains("transfer-encoding: chunked") { unchunk(rest) } else { rest.to_vec() };
    Reply { status, headers, body }
}

/// One request with `Connection: close`; the path is sent exactly as given.
fn request(addr: SocketAddr, method: &str, path: &str, body: &[u8]) -> Reply {
    let mut s = TcpStream::connect(addr).unwrap();
    s.set_read_timeout(Some(Duration::from_secs(120))).unwrap();
    let head = format!(
        "{method} {path} HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\
         Connection: close\r\n\r\n",
        body.len()
    );
    s.write_all(head.as_bytes()).unwrap();
    // the server may answer (413) before reading all of a large body
    let _ = s.write_all(body);
    let mut raw = Vec::new();
    let _ = s.read_to_end(&mut raw);
    parse(&raw)
}

fn get(addr: SocketAddr, path: &str) -> Reply {
    request(addr, "GET", path, b"")
}

fn post(addr: SocketAddr, path: &str, body: &Value) -> Reply {
    request(addr, "POST", path, body.to_string().as_bytes())
}

fn ok(r: Reply) -> Value {
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    r.json()
}

/// `v` without the keys only the lab adds.
fn without(mut v: Value, keys: &[&str]) -> Value {
    for k in keys {
        v.as_object_mut().unwrap().remove(*k);
    }
    v
}

#[test]
fn models_lists_builtins_and_files_under_the_folder() {
    let (addr, _) = start();
    let v = ok(get(addr, "/api/models"));
    assert!(v["builtins"].as_array().unwrap().contains(&json!("builtin:puma560")));
    assert!(v["models"].as_array().unwrap().contains(&json!("examples/urdf/ur5_robot.urdf")));
    assert!(v["scenarios"].as_array().unwrap().contains(&json!("examples/scenarios/single-joint.toml")));
    assert!(v["programs"].as_array().unwrap().contains(&json!("examples/programs/puma-pick-place.toml")));
    assert!(v["drives"].as_array().unwrap().contains(&json!("examples/drives/ur5-drives.toml")));
    // the page and its assets
    let page = get(addr, "/");
    assert_eq!(page.status, 200);
    assert!(page.headers.contains("text/html"));
    // the embedded files by name, top level or under /assets/
    assert_eq!(get(addr, "/index.html").body, page.body);
    assert_eq!(get(addr, "/assets/index.html").body, page.body);
}

#[test]
fn model_is_the_model_json_of_the_cli() {
    let (addr, _) = start();
    let v = ok(get(addr, "/api/model?source=examples/urdf/ur5_robot.urdf&drives=examples/drives/ur5-drives.toml"));
    let opts = servolab::model::LoadOptions {
        drives: Some(repo().join("examples/drives/ur5-drives.toml")),
        ..Default::default()
    };
    let m = servolab::model::load(repo().join("examples/urdf/ur5_robot.urdf").to_str().unwrap(), &opts).unwrap();
    assert_eq!(v, servolab::report::model::json(&m));
}

#[test]
fn tune_of_a_bare_plant_gives_kp_omega_squared_j_over_k_and_the_cli_object() {
    let (addr, _) = start();
    // K / (J s² + B s) with J = 0.01 kg·m², B = 0, K = 1 N·m/V; ω = 20 rad/s, ζ = 1 (default)
    let (j, k, w) = (0.01, 1.0, 20.0);
    let v = ok(post(addr, "/api/tune", &json!({"inertia": j, "damping": 0.0, "gain": k, "omega": w})));
    // K_p = ω² J / K, K_d = (2 ζ ω J − B) / K (docs/theory.md §3)
    assert!((v["kp"].as_f64().unwrap() - w * w * j / k).abs() < 1e-12, "{}", v["kp"]);
    assert!((v["kd"].as_f64().unwrap() - 2.0 * w * j / k).abs() < 1e-12, "{}", v["kd"]);
    // the same query through the library is `tune --json`
    let q = servolab::study::tune::TuneQuery {
        inertia: Some(j),
        damping: Some(0.0),
        gain: Some(k),
        omega: Some(w),
        ..Default::default()
    };
    let d = servolab::study::tune::design_joint(&q.request(None, &|f| f.name().to_string()).unwrap()).unwrap();
    assert_eq!(without(v.clone(), &["curves", "server_ms"]), servolab::report::tune::json(&d));
    // the PD curve is the critically damped step, 1 − e^{−ωt}(1 + ωt)
    let t = v["curves"]["time"].as_array().unwrap();
    let pd = v["curves"]["pd"].as_array().unwrap();
    assert_eq!(t.len(), 301);
    assert_eq!(v["curves"]["pid"].as_array().unwrap().len(), 301);
    for (t, y) in t.iter().zip(pd) {
        let (t, y) = (t.as_f64().unwrap(), y.as_f64().unwrap());
        let exact = 1.0 - (-w * t).exp() * (1.0 + w * t);
        assert!((y - exact).abs() < 1e-9, "t = {t}: {y} vs {exact}");
    }
    assert!(v["server_ms"].as_f64().unwrap() >= 0.0);
}

#[test]
fn run_of_single_joint_is_the_run_json_with_a_trace() {
    let (addr, _) = start();
    let v = ok(post(addr, "/api/run", &json!({"scenario": "examples/scenarios/single-joint.toml", "max_points": 101})));
    let s = servolab::scenario::load_scenario(&repo().join("examples/scenarios/single-joint.toml")).unwrap();
    let out = servolab::sim::Simulator::new(&s).run();
    let rows = servolab::study::summarize(&s, &out);
    let expected = servolab::report::run::run_json(&s.name, &s, &out, &rows);
    assert_eq!(without(v.clone(), &["trace", "server_ms", "warnings"]), expected);
    assert_eq!(v["name"], "single-joint");
    let trace = v["trace"].as_object().unwrap();
    for col in ["time", "q_joint1", "qd_joint1", "ref_joint1", "error_joint1", "voltage_joint1", "current_joint1"] {
        assert_eq!(trace[col].as_array().unwrap().len(), 101, "{col}");
    }
    // thinned evenly with the ends kept: 0 … duration
    assert_eq!(trace["time"][0], 0.0);
    assert!((trace["time"][100].as_f64().unwrap() - 1.0).abs() < 1e-9);
    // the first sample is the trace's: q = 0, error = the 0.05 rad step
    assert_eq!(trace["error_joint1"][0], 0.05);
}

#[test]
fn run_takes_overrides_and_toml_text() {
    let (addr, _) = start();
    let v = ok(post(
        addr,
        "/api/run",
        &json!({"scenario": "examples/scenarios/single-joint.toml", "overrides": {"simulation.duration": 0.5}}),
    ));
    assert_eq!(v["duration"], 0.5);
    let text = std::fs::read_to_string(repo().join("examples/scenarios/single-joint.toml"))
        .unwrap()
        .replace("model = \"one-joint.toml\"", "model = \"examples/scenarios/one-joint.toml\"");
    let w = ok(post(addr, "/api/run", &json!({"scenario": text})));
    // the same run; text has no file, so the default name
    assert_eq!(w["name"], "scenario");
    assert_eq!(
        w["joints"],
        ok(post(addr, "/api/run", &json!({"scenario": "examples/scenarios/single-joint.toml"})))["joints"]
    );
}

/// The lines of an NDJSON body.
fn lines(r: &Reply) -> Vec<Value> {
    String::from_utf8_lossy(&r.body).lines().map(|l| serde_json::from_str(l).unwrap()).collect()
}

#[test]
fn sweep_streams_total_then_each_variant_then_finished() {
    let (addr, stats) = start();
    let r = post(
        addr,
        "/api/sweep",
        &json!({"scenario": "examples/scenarios/single-joint.toml", "grid": {"controller.tune.omega": [20, 30, 40]}}),
    );
    assert_eq!(r.status, 200);
    assert!(r.headers.contains("application/x-ndjson"));
    let l = lines(&r);
    assert_eq!(l.len(), 5, "{l:?}");
    assert_eq!(l[0]["total"], 3);
    assert_eq!(l[0]["variants"].as_array().unwrap().len(), 3);
    let mut done: Vec<u64> = l[1..4].iter().map(|x| x["done"].as_u64().unwrap()).collect();
    done.sort();
    assert_eq!(done, [1, 2, 3]);
    for x in &l[1..4] {
        let omega = x["variant"]["params"]["controller.tune.omega"].as_f64().unwrap();
        // ζ = 0.7 on the exact single joint: K_p ∝ ω² (docs/theory.md §3), so K_p/ω² is one number
        let kp = x["variant"]["joints"][0]["kp"].as_f64().unwrap();
        assert!((kp / (omega * omega) - 6.22192543314019 / 900.0).abs() < 1e-9, "{kp} at ω = {omega}");
        let t = x["trace"].as_object().unwrap();
        for c in ["time", "q", "error", "voltage"] {
            assert!(!t[c].as_array().unwrap().is_empty(), "{c}");
        }
    }
    assert_eq!(l[4]["finished"], true);
    assert_eq!(l[4]["summary"]["variants"], 3);
    assert_eq!(l[4]["summary"]["completed"], 3);
    assert_eq!(stats.sweeps_cancelled.load(std::sync::atomic::Ordering::SeqCst), 0);
}

#[test]
fn a_client_that_disconnects_mid_sweep_cancels_it() {
    use std::sync::atomic::Ordering::SeqCst;
    let (addr, stats) = start();
    let n = 200;
    let omegas: Vec<f64> = (0..n).map(|k| 20.0 + 0.1 * k as f64).collect();
    let text = std::fs::read_to_string(repo().join("examples/scenarios/single-joint.toml"))
        .unwrap()
        .replace("model = \"one-joint.toml\"", "model = \"examples/scenarios/one-joint.toml\"")
        .replace("duration = 1.0 ", "duration = 5.0 ");
    let body = json!({"scenario": text, "grid": {"controller.tune.omega": omegas}}).to_string();
    let mut s = TcpStream::connect(addr).unwrap();
    let head = format!("POST /api/sweep HTTP/1.1\r\nHost: x\r\nContent-Length: {}\r\n\r\n", body.len());
    s.write_all(head.as_bytes()).unwrap();
    s.write_all(body.as_bytes()).unwrap();
    // read until the first line (the total) has come, then go away
    let mut got = Vec::new();
    let mut buf = [0u8; 4096];
    while !String::from_utf8_lossy(&got).contains("\"total\"") {
        let k = s.read(&mut buf).unwrap();
        assert!(k > 0, "closed before the first line");
        got.extend_from_slice(&buf[..k]);
    }
    drop(s);
    let t0 = Instant::now();
    while stats.sweeps_running.load(SeqCst) > 0 {
        assert!(t0.elapsed() < Duration::from_secs(60), "the sweep went on");
        std::thread::sleep(Duration::from_millis(20));
    }
    let ran = stats.sweep_variants_run.load(SeqCst);
    println!("cancelled after {ran} of {n} variants, {:.0} ms after the disconnect", t0.elapsed().as_secs_f64() * 1e3);
    assert_eq!(stats.sweeps_cancelled.load(SeqCst), 1);
    assert!(ran < n, "all {n} variants ran");
    // and the server goes on
    assert_eq!(get(addr, "/api/models").status, 200);
}

#[test]
fn ik_of_a_pose_from_kinematics_is_reached_and_is_the_cli_object() {
    let (addr, _) = start();
    let q = [0.1, 0.6, -2.8, 0.2, 0.5, 0.3];
    let k = ok(post(addr, "/api/kinematics", &json!({"model": "builtin:puma560", "q": q})));
    let tool = k["tool_frame"].as_str().unwrap().to_string();
    let frame = k["frames"].as_array().unwrap().iter().find(|f| f["name"] == tool.as_str()).unwrap().clone();
    let pose = &frame["pose"];
    assert_eq!(pose.as_array().unwrap().len(), 4);
    assert_eq!(pose[3], json!([0.0, 0.0, 0.0, 1.0]));
    let p = [pose[0][3].as_f64().unwrap(), pose[1][3].as_f64().unwrap(), pose[2][3].as_f64().unwrap()];
    // the same pose as the library's frame_pose
    let m = servolab::model::load("builtin:puma560", &Default::default()).unwrap();
    let mut data = servolab::Data::new(&m);
    let f = m.frame_index(&tool).unwrap();
    let expected = servolab::kinematics::frame_pose(&m, &mut data, &q, f);
    for (r, x) in p.iter().enumerate() {
        assert!((x - expected.trans[r]).abs() < 1e-12);
    }
    assert_eq!(k["joints"].as_array().unwrap().len(), 6);
    // IK back to that position
    let v = ok(post(addr, "/api/ik", &json!({"model": "builtin:puma560", "target": p})));
    assert_eq!(v["reached"], true, "{v}");
    assert!(v["position_error"].as_f64().unwrap() < 1e-6);
    let a = servolab::ik::solve_query(&m, &servolab::ik::IkQuery { target: &p, frame: None, seed: None }).unwrap();
    assert_eq!(v, servolab::report::ik::json(&m, &a));
}

#[test]
fn compare_gives_compare_json_and_the_traces_at_speed_one() {
    let (addr, _) = start();
    let v = ok(post(
        addr,
        "/api/compare",
        &json!({"scenario": "examples/scenarios/single-joint.toml", "controllers": "pid,pd-gravity"}),
    ));
    assert_eq!(v["scenario"], "single-joint");
    let c = v["controllers"].as_array().unwrap();
    assert_eq!(c.len(), 2);
    for x in c {
        for key in ["controller", "rms_error", "max_error", "peak_voltage", "saturated_fraction", "max_disturbance"] {
            assert!(x.get(key).is_some(), "{key} in {x}");
        }
    }
    let traces = v["traces"].as_object().unwrap();
    assert!(traces["pid"]["time"].as_array().unwrap().len() > 10);
    assert!(traces["pd-gravity"].get("error_joint1").is_some());
}

#[test]
fn playback_of_the_example_program_reports_each_point() {
    let (addr, _) = start();
    let path = repo().join("examples/programs/puma-pick-place.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let v = ok(post(addr, "/api/playback", &json!({"program": text})));
    let (prog, model) = servolab::program::load_program(&path, None).unwrap();
    let setup = servolab::study::playback::default_setup(&prog, model, "program").unwrap();
    let out = servolab::study::playback::play(&setup, &prog).unwrap();
    assert_eq!(without(v.clone(), &["trace", "server_ms"]), servolab::report::playback::summary_json(&prog, &out));
    for p in v["points"].as_array().unwrap() {
        for key in ["name", "arrival", "joint_error", "tool_error", "peak_voltage", "reached"] {
            assert!(p.get(key).is_some(), "{key} in {p}");
        }
    }
    assert!(v["trace"]["time"].as_array().unwrap().len() > 10);
}

#[test]
fn program_is_the_teach_text_and_parses_back() {
    let (addr, _) = start();
    let body = json!({"model": "builtin:planar2", "points": [
        {"name": "a", "q": [0.1, 0.2]},
        {"name": "b", "q": [0.30000000000000004, -0.2], "dwell": 0.5},
    ], "motion": {"max_velocity": 2.0}});
    let v = ok(post(addr, "/api/program", &body));
    let text = v["toml"].as_str().unwrap();
    let m = servolab::model::load("builtin:planar2", &Default::default()).unwrap();
    let p = servolab::program::parse_program(text, &m).unwrap();
    assert_eq!(p.points.len(), 2);
    assert_eq!(p.points[0].q, [0.1, 0.2]);
    // written in round-trip form: the very same f64
    assert_eq!(p.points[1].q, [0.30000000000000004, -0.2]);
    assert_eq!(p.points[1].dwell, 0.5);
    assert_eq!(p.motion.max_velocity, [2.0, 2.0]);
    // the writer's own output for the parsed program is the text (teach's format)
    assert_eq!(p.to_toml(), text);
    // a tool pose is recorded with each point, as teach records it
    assert!(p.points[0].tool.is_some());
}

#[test]
fn bad_requests_are_refused_and_the_server_keeps_serving() {
    let (addr, _) = start();
    for path in [
        "/../../etc/passwd",
        "/%2e%2e/%2e%2e/etc/passwd",
        "/assets/..%2f..%2fCargo.toml",
        "/assets/../../Cargo.toml",
        "/assets/%2e%2e/%2e%2e/Cargo.toml",
        "/Cargo.toml",
        "/api/nothing",
    ] {
        let r = get(addr, path);
        assert_eq!(r.status, 404, "{path}");
        assert!(!String::from_utf8_lossy(&r.body).contains("[workspace]"), "{path}");
        assert!(!r.error().is_empty());
    }
    // a 2 MB body
    let big = vec![b' '; 2 << 20];
    assert_eq!(request(addr, "POST", "/api/tune", &big).status, 413);
    // malformed JSON: 400 with one line
    let r = request(addr, "POST", "/api/tune", b"{\"omega\": 3");
    assert_eq!(r.status, 400);
    let e = r.error();
    assert!(e.starts_with("request body: expected a JSON object") && !e.contains('\n'), "{e}");
    // a value of the wrong type names its key
    let r = post(addr, "/api/tune", &json!({"omega": "x"}));
    assert_eq!(r.status, 400);
    assert!(r.error().starts_with("omega: "), "{}", r.error());
    // a library check names its keyword as Python does (J must be > 0)
    let r = post(addr, "/api/tune", &json!({"inertia": -1.0, "gain": 1.0, "omega": 10.0}));
    assert_eq!(r.status, 400);
    assert!(r.error().starts_with("inertia: "), "{}", r.error());
    // an unknown key
    let r = post(addr, "/api/tune", &json!({"omegaa": 10.0}));
    assert_eq!(r.status, 400);
    assert!(r.error().starts_with("omegaa: unknown key"), "{}", r.error());
    // files outside the folder, as paths and inside scenario text
    for scenario in ["../../../../etc/passwd", "/etc/passwd", "examples/../../../../../etc/hostname"] {
        let r = post(addr, "/api/run", &json!({"scenario": scenario}));
        assert_eq!(r.status, 404, "{scenario}");
        assert!(r.error().starts_with("scenario: no file"), "{}", r.error());
    }
    let r = post(addr, "/api/run", &json!({"scenario": "model = \"/etc/passwd\"\n"}));
    assert_eq!(r.status, 404);
    assert!(r.error().starts_with("model: no file"), "{}", r.error());
    let r = get(addr, "/api/model?source=/etc/passwd");
    assert_eq!(r.status, 404);
    let r = post(addr, "/api/ik", &json!({"model": "../../../../../../etc/passwd", "target": [0, 0, 0]}));
    assert_eq!(r.status, 404);
    // a symlink out of the folder is refused as well
    let link = repo().join("target").join("servolab-lab-test-link.urdf");
    let _ = std::fs::create_dir_all(link.parent().unwrap());
    let _ = std::fs::remove_file(&link);
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink("/etc/hostname", &link).unwrap();
        let r = get(addr, "/api/model?source=target/servolab-lab-test-link.urdf");
        assert_eq!(r.status, 404);
        let _ = std::fs::remove_file(&link);
    }
    // the run guards of the library: 1e6 s at dt = 1e-4 s is 1e10 steps
    let r = post(
        addr,
        "/api/run",
        &json!({"scenario": "examples/scenarios/single-joint.toml", "overrides": {"simulation.duration": 1e6}}),
    );
    assert_eq!(r.status, 400);
    assert!(r.error().contains("simulation"), "{}", r.error());
    // a bad override key
    let r =
        post(addr, "/api/run", &json!({"scenario": "examples/scenarios/single-joint.toml", "overrides": {"nope": 1}}));
    assert_eq!(r.status, 400);
    assert!(r.error().contains("nope"), "{}", r.error());
    // after all of them
    assert_eq!(get(addr, "/api/models").status, 200);
    assert_eq!(ok(post(addr, "/api/tune", &json!({"inertia": 1.0, "gain": 1.0, "omega": 1.0})))["kp"], 1.0);
}

#[test]
fn latency_of_a_design_and_of_a_one_second_puma_pid_run() {
    let (addr, _) = start();
    let best = |body: &Value, path: &str| -> f64 {
        (0..5).map(|_| ok(post(addr, path, body))["server_ms"].as_f64().unwrap()).fold(f64::INFINITY, f64::min)
    };
    let design = best(&json!({"model": "builtin:puma560", "joint": 2, "omega": 20.0, "zeta": 1.0}), "/api/tune");
    let bare = best(&json!({"inertia": 0.01, "gain": 1.0, "omega": 20.0}), "/api/tune");
    let run = best(
        &json!({"scenario": "examples/scenarios/puma-pid-step.toml", "overrides": {"simulation.duration": 1.0}}),
        "/api/run",
    );
    println!("server time: design (Puma joint 2) {design:.2} ms, design (bare plant) {bare:.2} ms, 1 s Puma PID run {run:.1} ms");
}

/// The lab's sweep had only its 2000-variant cap: 2000 variants of a large model were run
/// whatever their results' size (the CLI refuses past 2 GiB). It now applies the CLI's bound
/// (`servolab::study::sweep::check_sweep_bytes`) before any variant runs: 400, the CLI's one
/// line naming `grid`, and the server keeps serving.
#[test]
fn a_lab_sweep_past_the_clis_memory_bound_is_refused_before_it_runs() {
    use servolab::study::sweep::{MAX_SWEEP_BYTES, VARIANT_BYTES_FIXED, VARIANT_BYTES_PER_JOINT};
    // the fewest joints whose 2000 variants pass the bound (the library's own estimate)
    let n = ((MAX_SWEEP_BYTES / 2000.0 - VARIANT_BYTES_FIXED) / VARIANT_BYTES_PER_JOINT).ceil() as usize + 1;
    let urdf = chain::chain_urdf(n);
    let name = format!("servolab-lab-test-chain-{}.urdf", std::process::id());
    let file = repo().join("target").join(&name);
    std::fs::create_dir_all(file.parent().unwrap()).unwrap();
    std::fs::write(&file, urdf).unwrap();
    let scenario = chain::chain_scenario(&format!("target/{name}"));
    let (addr, stats) = start();
    let t0 = Instant::now();
    let r = post(addr, "/api/sweep", &json!({"scenario": scenario, "grid": {"controller.kp": "1:10:2000"}}));
    let _ = std::fs::remove_file(&file);
    assert_eq!(r.status, 400, "{}", String::from_utf8_lossy(&r.body));
    let e = r.error();
    assert!(e.starts_with("grid: expected a sweep whose results fit in 2 GiB"), "{e}");
    assert!(e.contains(&format!("found 2000 variants of {n} joints")) && !e.contains('\n'), "{e}");
    assert_eq!(stats.sweep_variants_run.load(std::sync::atomic::Ordering::SeqCst), 0, "a variant ran");
    assert!(t0.elapsed() < Duration::from_secs(120));
    assert_eq!(ok(post(addr, "/api/tune", &json!({"inertia": 1.0, "gain": 1.0, "omega": 1.0})))["kp"], 1.0);
}
