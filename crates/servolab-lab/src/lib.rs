//! The servolab browser lab: a local HTTP server with the embedded single-page app and a
//! JSON API over the servolab library, with the same keys as the command line's `--json`.
//!
//! Every handler calls the library (the functions and JSON builders the CLI and the Python
//! bindings use); none holds numerics. Safety: the lab binds 127.0.0.1 unless told
//! otherwise, serves only its embedded assets and, through the API, model, drives,
//! scenario and program files under the folder it was started in ([`files::Root`]),
//! refuses bodies over [`MAX_BODY`] (413) and bad input (400 with the CLI's one-line
//! message), and keeps serving after each of them. A client that disconnects mid-sweep
//! cancels the sweep.

pub mod assets;
pub mod body;
pub mod design;
pub mod error;
pub mod files;
pub mod sim;
pub mod sweep;

use axum::extract::DefaultBodyLimit;
use axum::routing::{get, post};
use axum::Router;
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

pub use error::ApiError;

/// The largest request body the API reads [bytes]; a larger one is answered 413.
pub const MAX_BODY: usize = 1 << 20;

/// The default port of `servolab lab`.
pub const DEFAULT_PORT: u16 = 8765;

/// How the lab is started.
#[derive(Clone, Debug)]
pub struct LabOptions {
    /// The folder whose model, scenario and program files the API may read.
    pub root: PathBuf,
    /// What `servolab lab ARG` was given: a model source or a scenario file.
    pub initial: Option<String>,
    /// The address to bind (default 127.0.0.1).
    pub host: String,
    /// The port (0: any free one).
    pub port: u16,
}

impl Default for LabOptions {
    fn default() -> Self {
        Self { root: PathBuf::from("."), initial: None, host: "127.0.0.1".into(), port: DEFAULT_PORT }
    }
}

/// Counters of what the lab did, for `GET /api/status` and tests.
#[derive(Debug, Default)]
pub struct Stats {
    /// API requests answered (any status).
    pub requests: AtomicUsize,
    /// Sweeps started.
    pub sweeps_started: AtomicUsize,
    /// Sweeps whose client went away before the end (cancelled).
    pub sweeps_cancelled: AtomicUsize,
    /// Sweeps still running.
    pub sweeps_running: AtomicUsize,
    /// Sweep variants that ran to their end or were stopped part-way.
    pub sweep_variants_run: AtomicUsize,
}

impl Stats {
    /// The counters as JSON.
    pub fn json(&self) -> serde_json::Value {
        let n = |a: &AtomicUsize| a.load(Ordering::SeqCst);
        serde_json::json!({
            "requests": n(&self.requests),
            "sweeps_started": n(&self.sweeps_started),
            "sweeps_cancelled": n(&self.sweeps_cancelled),
            "sweeps_running": n(&self.sweeps_running),
            "sweep_variants_run": n(&self.sweep_variants_run),
        })
    }
}

/// What every handler shares.
pub struct Lab {
    /// The folder the lab reads files under.
    pub root: files::Root,
    /// What the lab was started with.
    pub initial: Option<String>,
    /// The counters.
    pub stats: Arc<Stats>,
    /// Set when the server stops: running sweeps cancel.
    pub stopping: Arc<AtomicBool>,
}

/// Why the lab could not start.
#[derive(Debug, thiserror::Error)]
pub enum LabError {
    /// The folder to serve cannot be opened.
    #[error("{}: cannot open the lab's folder: {source}", path.display())]
    Root {
        /// The folder.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The address is not an IP address.
    #[error("--host: expected an IP address such as 127.0.0.1, found '{0}'")]
    Host(String),
    /// Binding failed (the port is taken, …).
    #[error("cannot listen on {addr}: {source}")]
    Bind {
        /// The address.
        addr: String,
        /// The OS error.
        source: std::io::Error,
    },
    /// The server failed while running.
    #[error("the lab's server failed: {0}")]
    Serve(std::io::Error),
}

/// A lab bound to its address, not serving yet.
pub struct BoundLab {
    /// The address it listens on (the real port when 0 was asked).
    pub addr: SocketAddr,
    /// Its counters.
    pub stats: Arc<Stats>,
    stopping: Arc<AtomicBool>,
    listener: tokio::net::TcpListener,
    router: Router,
}

/// The router of the lab: the page, its assets and the API.
pub fn router(lab: Arc<Lab>) -> Router {
    let api = Router::new()
        .route("/api/models", get(design::models))
        .route("/api/model", get(design::model))
        .route("/api/status", get(design::status))
        .route("/api/kinematics", post(design::kinematics))
        .route("/api/tune", post(design::tune))
        .route("/api/ik", post(design::ik))
        .route("/api/run", post(sim::run))
        .route("/api/compare", post(sim::compare))
        .route("/api/playback", post(sim::playback))
        .route("/api/program", post(sim::program))
        .route("/api/sweep", post(sweep::sweep))
        .layer(axum::middleware::from_fn_with_state(lab.clone(), count));
    Router::new()
        .route("/", get(assets::index))
        .route("/assets/{*name}", get(assets::asset))
        .merge(api)
        .fallback(not_found)
        .layer(DefaultBodyLimit::max(MAX_BODY))
        .with_state(lab)
}

async fn count(
    axum::extract::State(lab): axum::extract::State<Arc<Lab>>,
    req: axum::extract::Request,
    next: axum::middleware::Next,
) -> axum::response::Response {
    lab.stats.requests.fetch_add(1, Ordering::Relaxed);
    next.run(req).await
}

async fn not_found(method: axum::http::Method, uri: axum::http::Uri) -> axum::response::Response {
    use axum::response::IntoResponse;
    if method == axum::http::Method::GET {
        if let Some(r) = assets::top_level(uri.path()) {
            return r;
        }
    }
    ApiError::not_found(format!("no such path: {}", uri.path())).into_response()
}

/// Binds the lab's address (inside a tokio runtime). `opts.port` 0 takes a free port;
/// [`BoundLab::addr`] says which.
pub async fn bind(opts: LabOptions) -> Result<BoundLab, LabError> {
    let root = files::Root::new(&opts.root).map_err(|source| LabError::Root { path: opts.root.clone(), source })?;
    let ip: std::net::IpAddr = opts.host.parse().map_err(|_| LabError::Host(opts.host.clone()))?;
    let addr = SocketAddr::new(ip, opts.port);
    let listener = tokio::net::TcpListener::bind(addr)
        .await
        .map_err(|source| LabError::Bind { addr: addr.to_string(), source })?;
    let addr = listener.local_addr().map_err(LabError::Serve)?;
    let stats = Arc::new(Stats::default());
    let stopping = Arc::new(AtomicBool::new(false));
    let lab = Arc::new(Lab { root, initial: opts.initial, stats: stats.clone(), stopping: stopping.clone() });
    Ok(BoundLab { addr, stats, stopping, listener, router: router(lab) })
}

impl BoundLab {
    /// Serves until `stop` completes, then cancels running sweeps and ends once open
    /// requests are answered (at most 3 s later).
    pub async fn run(self, stop: impl std::future::Future<Output = ()> + Send + 'static) -> Result<(), LabError> {
        let stopping = self.stopping.clone();
        let (tx, rx) = tokio::sync::oneshot::channel::<()>();
        let server = axum::serve(self.listener, self.router).with_graceful_shutdown(async move {
            stop.await;
            stopping.store(true, Ordering::SeqCst);
            let _ = tx.send(());
        });
        let grace = async move {
            if rx.await.is_ok() {
                tokio::time::sleep(std::time::Duration::from_secs(3)).await;
            } else {
                std::future::pending::<()>().await;
            }
        };
        tokio::select! {
            r = server => r.map_err(LabError::Serve),
            () = grace => Ok(()),
        }
    }
}

/// Runs the lab until Ctrl-C: binds, listens for Ctrl-C, calls `started(addr)` (the CLI
/// prints the URL), serves.
///
/// The listener comes before `started`, so a Ctrl-C right after the URL is printed stops the
/// lab. (Made on the first poll, as `tokio::signal::ctrl_c()` makes it, it left a window in
/// which the signal took its default action, or none where the parent had it ignored, as a
/// shell does for a background job: the lab then ran on.)
pub fn serve(opts: LabOptions, started: impl FnOnce(SocketAddr)) -> Result<(), LabError> {
    let rt = tokio::runtime::Builder::new_multi_thread().enable_all().build().map_err(LabError::Serve)?;
    rt.block_on(async move {
        let bound = bind(opts).await?;
        #[cfg(unix)]
        let mut interrupt =
            tokio::signal::unix::signal(tokio::signal::unix::SignalKind::interrupt()).map_err(LabError::Serve)?;
        started(bound.addr);
        bound
            .run(async move {
                #[cfg(unix)]
                interrupt.recv().await;
                #[cfg(not(unix))]
                let _ = tokio::signal::ctrl_c().await;
            })
            .await
    })
}
