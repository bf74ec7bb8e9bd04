//! A counting global allocator for the tests that prove a hot path allocates nothing, or
//! that memory grows as it should. Include it with
//! `#[path = "common/counting_alloc.rs"] mod counting_alloc;` — it installs itself as the
//! test binary's global allocator.
#![allow(dead_code)] // each test file uses its own subset

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicIsize, AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
/// Bytes requested (allocations and the new sizes of reallocations) while watching.
static BYTES: AtomicUsize = AtomicUsize::new(0);
/// Bytes live now (allocated minus freed) while watching, and the most there were.
static LIVE: AtomicIsize = AtomicIsize::new(0);
static PEAK: AtomicIsize = AtomicIsize::new(0);
thread_local! {
    static WATCHING: Cell<bool> = const { Cell::new(false) };
}

fn grow(by: isize) {
    let live = LIVE.fetch_add(by, Ordering::SeqCst) + by;
    PEAK.fetch_max(live, Ordering::SeqCst);
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if WATCHING.with(|w| w.get()) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
            BYTES.fetch_add(layout.size(), Ordering::SeqCst);
            grow(layout.size() as isize);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        if WATCHING.with(|w| w.get()) {
            grow(-(layout.size() as isize));
        }
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if WATCHING.with(|w| w.get()) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
            BYTES.fetch_add(new_size, Ordering::SeqCst);
            grow(new_size as isize - layout.size() as isize);
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Number of allocations `f` makes on this thread.
pub fn allocations(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    WATCHING.with(|w| w.set(true));
    f();
    WATCHING.with(|w| w.set(false));
    ALLOCATIONS.load(Ordering::SeqCst) - before
}

/// What `f` asked of the allocator on this thread.
#[derive(Clone, Copy, Debug)]
pub struct Usage {
    /// Allocations and reallocations.
    pub allocations: usize,
    /// Bytes requested in all (a reallocation counts its new size).
    pub bytes: usize,
    /// The most bytes live at once, over what was live before `f`.
    pub peak: usize,
    /// Bytes still live when `f` returned (what its result holds, for a constructor).
    pub retained: usize,
}

/// The allocations, bytes and peak of `f` on this thread, and its result. Watch one thing
/// at a time: the live and peak counters are shared by all threads that watch.
pub fn usage<T>(f: impl FnOnce() -> T) -> (T, Usage) {
    let (count, bytes) = (ALLOCATIONS.load(Ordering::SeqCst), BYTES.load(Ordering::SeqCst));
    LIVE.store(0, Ordering::SeqCst);
    PEAK.store(0, Ordering::SeqCst);
    WATCHING.with(|w| w.set(true));
    let out = f();
    WATCHING.with(|w| w.set(false));
    let u = Usage {
        allocations: ALLOCATIONS.load(Ordering::SeqCst) - count,
        bytes: BYTES.load(Ordering::SeqCst) - bytes,
        peak: PEAK.load(Ordering::SeqCst).max(0) as usize,
        retained: LIVE.load(Ordering::SeqCst).max(0) as usize,
    };
    (out, u)
}
