//! `servolab lab [MODEL | SCENARIO.toml] [--port 8765] [--host 127.0.0.1] [--open]`: the
//! browser lab, a local web server over the library (crates/servolab-lab), until Ctrl-C.

use anyhow::Result;
use servolab_lab::{serve, LabOptions, DEFAULT_PORT};

/// `servolab lab`
#[derive(clap::Args)]
pub struct Args {
    /// A model (builtin:NAME, a .urdf or DH .toml under this folder) or a scenario file the
    /// page opens with.
    pub start: Option<String>,
    /// The port to listen on (0: any free port).
    #[arg(long, default_value_t = DEFAULT_PORT)]
    pub port: u16,
    /// The address to listen on. Anything but 127.0.0.1 (or ::1) lets other machines reach
    /// the lab and the files under this folder: a warning is printed.
    #[arg(long, default_value = "127.0.0.1")]
    pub host: String,
    /// Open the page in the default browser (xdg-open, open or start).
    #[arg(long)]
    pub open: bool,
}

fn open_browser(url: &str) {
    let cmd = if cfg!(target_os = "macos") {
        "open"
    } else if cfg!(windows) {
        "explorer"
    } else {
        "xdg-open"
    };
    if let Err(e) = std::process::Command::new(cmd).arg(url).spawn() {
        eprintln!("warning: --open: cannot run {cmd}: {e}; open {url} by hand");
    }
}

pub fn run(a: Args) -> Result<()> {
    if a.host != "127.0.0.1" && a.host != "::1" && a.host != "localhost" {
        eprintln!(
            "warning: --host {}: the lab is reachable from other machines, with every model, scenario and \
             program file under this folder",
            a.host
        );
    }
    let host = if a.host == "localhost" { "127.0.0.1".to_string() } else { a.host.clone() };
    let opts = LabOptions { root: ".".into(), initial: a.start.clone(), host, port: a.port };
    let open = a.open;
    serve(opts, |addr| {
        let url = format!("http://{addr}/");
        println!("servolab lab: {url}");
        println!("(Ctrl-C stops it)");
        if open {
            open_browser(&url);
        }
    })?;
    println!("servolab lab: stopped");
    Ok(())
}
