//! The thread pool the studies (sweep, Monte Carlo, compare) run their runs on, and the
//! one way they use it, [`par_map`]. A pool that cannot start — `RAYON_NUM_THREADS` above
//! the process limit, `ulimit -u` or `ulimit -v` reached — is not a panic (rayon's global
//! pool panics): fewer threads are tried, halving down to one, and when no thread can start
//! at all the runs go one after the other on the calling thread.

use rayon::prelude::*;
use std::sync::OnceLock;

/// Most threads the pool starts, whatever `RAYON_NUM_THREADS` asks: past this many each
/// thread only adds start-up time (100,000 asked took more than a minute to start).
pub const MAX_THREADS: usize = 256;

static POOL: OnceLock<Option<rayon::ThreadPool>> = OnceLock::new();

/// Most threads per core: the runs are CPU-bound, so threads past a few per core add only
/// memory — each maps a 2 MiB stack, and glibc gives busy threads their own 64 MiB malloc
/// arenas (up to 8 per core). Under `ulimit -v` the 256 threads once allowed on 2 cores
/// left no room for a new thread's signal stack, and the process aborted.
pub const MAX_THREADS_PER_CORE: usize = 8;

/// The threads asked for: `RAYON_NUM_THREADS` when it is a number ≥ 1, else the available
/// parallelism; at most [`MAX_THREADS_PER_CORE`] per core and [`MAX_THREADS`] in all.
fn wanted() -> usize {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let env = std::env::var("RAYON_NUM_THREADS").ok().and_then(|v| v.trim().parse::<usize>().ok()).filter(|&n| n > 0);
    env.unwrap_or(cores).min(MAX_THREADS_PER_CORE * cores).min(MAX_THREADS)
}

/// The studies' pool, started on first use with [`wanted`] threads, or fewer when those
/// cannot start; `None` when not even one can.
pub fn pool() -> Option<&'static rayon::ThreadPool> {
    POOL.get_or_init(|| {
        let mut n = wanted();
        loop {
            if let Ok(p) = rayon::ThreadPoolBuilder::new().num_threads(n).build() {
                return Some(p);
            }
            if n == 1 {
                return None;
            }
            n /= 2;
        }
    })
    .as_ref()
}

/// The number of threads [`par_map`] runs on (1 when the runs go on the calling thread).
pub fn threads() -> usize {
    pool().map_or(1, |p| p.current_num_threads())
}

/// `f(i, &items[i])` for every item, in parallel on [`pool`] (on the calling thread, in
/// order, when no pool could start); the results in the order of `items`.
pub fn par_map<T: Sync, R: Send>(items: &[T], f: impl Fn(usize, &T) -> R + Sync + Send) -> Vec<R> {
    match pool() {
        Some(p) => p.install(|| items.par_iter().enumerate().map(|(i, x)| f(i, x)).collect()),
        None => items.iter().enumerate().map(|(i, x)| f(i, x)).collect(),
    }
}
