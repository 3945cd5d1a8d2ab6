//! The largest mesh the wasm build can make within its 4 GiB, tested natively near its edge.
//!
//! A counting global allocator (this test binary only) records the peak of live heap bytes and
//! the largest single allocation while a unit square is meshed at a spacing that gives close to
//! [`WASM_DEFAULT_MAX_NODES`] nodes. wasm32's limits: 4 GiB of linear memory in all, and no
//! single allocation above 2 GiB. Native pointers and `usize` are twice as wide as wasm32's, so
//! the native peak bounds the wasm one; the headroom below covers the allocator's fragmentation
//! in a memory that only grows.
//!
//! `P2MESH_MEMORY_NODES` overrides the target node count (e.g. for a quick run, or to measure
//! a larger mesh); the per-node figures are printed with `--nocapture`.
#![cfg(not(target_arch = "wasm32"))]

use p2mesh::{mesh, Domain, Options, WASM_DEFAULT_MAX_NODES, WASM_DEFAULT_MAX_NODES_ORDER2};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};
use std::sync::Mutex;

struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);
static LARGEST: AtomicUsize = AtomicUsize::new(0);

impl Counting {
    fn grew(size: usize) {
        let now = LIVE.fetch_add(size, Relaxed) + size;
        PEAK.fetch_max(now, Relaxed);
        LARGEST.fetch_max(size, Relaxed);
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            Counting::grew(layout.size());
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        LIVE.fetch_sub(layout.size(), Relaxed);
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            LIVE.fetch_sub(layout.size(), Relaxed);
            Counting::grew(new_size);
        }
        p
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The tests measure one mesh at a time.
static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

const GIB: f64 = (1u64 << 30) as f64;
/// wasm32's linear memory, less a quarter for fragmentation and the JS side's copies.
const WASM_HEAP_BUDGET: f64 = 0.75 * 4.0 * GIB;
/// One allocation above 2 GiB traps in wasm32.
const WASM_LARGEST_ALLOCATION: f64 = 2.0 * GIB;

struct Measured {
    corner_nodes: usize,
    nodes: usize,
    peak: usize,
    largest: usize,
}

/// Meshes the unit square with about `target` corner nodes under the wasm default cap of
/// `order` and measures the heap.
fn measure(target: usize, order: u8) -> Measured {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    // About 1.39 / h² nodes in the unit square (area / (0.75 h²) less the boundary's share).
    let h = (1.39 / target as f64).sqrt();
    let d = Domain::from_json(&format!(r#"{{"boundary": ["M0 0 H1 V1 H0 Z"], "h": {h}}}"#)).unwrap();
    let options = Options { max_nodes: cap(order) as u32, ..Options::default() }.with_order(order);
    let base = LIVE.load(Relaxed);
    PEAK.store(base, Relaxed);
    LARGEST.store(0, Relaxed);
    let m = mesh(&d, &options).unwrap_or_else(|e| panic!("{target} nodes, order {order}: {e}"));
    let peak = PEAK.load(Relaxed) - base;
    let corner_nodes = {
        let mut corner = vec![false; m.node_count()];
        for e in 0..m.element_count() {
            for &v in &m.element(e)[..3] {
                corner[v as usize] = true;
            }
        }
        corner.iter().filter(|&&c| c).count()
    };
    let r = Measured { corner_nodes, nodes: m.node_count(), peak, largest: LARGEST.load(Relaxed) };
    // The mesh is real: it validates and covers the square.
    m.validate().unwrap();
    assert!((m.linear_area() - 1.0).abs() < 1e-9, "area {}", m.linear_area());
    eprintln!(
        "order {order}: {} corner nodes ({} in all), peak heap {:.0} MB = {:.0} B per corner node, \
         largest allocation {:.0} MB",
        r.corner_nodes,
        r.nodes,
        r.peak as f64 / 1e6,
        r.peak as f64 / r.corner_nodes as f64,
        r.largest as f64 / 1e6
    );
    r
}

/// The wasm build's default node cap (corner nodes) for elements of `order`.
fn cap(order: u8) -> usize {
    if order == 1 {
        WASM_DEFAULT_MAX_NODES as usize
    } else {
        WASM_DEFAULT_MAX_NODES_ORDER2 as usize
    }
}

fn target_nodes(default: usize) -> usize {
    std::env::var("P2MESH_MEMORY_NODES").ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

/// A 3-node mesh of 90% of the wasm default cap fits in wasm32's memory with headroom, and its
/// largest allocation is below wasm32's 2 GiB.
#[test]
fn three_node_mesh_near_the_wasm_cap_fits_in_wasm_memory() {
    let cap = cap(1);
    let r = measure(target_nodes(cap * 9 / 10), 1);
    assert!(r.corner_nodes <= cap);
    assert!(r.corner_nodes as f64 >= 0.5 * target_nodes(cap * 9 / 10) as f64, "{} nodes", r.corner_nodes);
    // Scaled to the cap itself (memory grows linearly with the node count).
    let at_cap = r.peak as f64 * cap as f64 / r.corner_nodes as f64;
    assert!(at_cap < WASM_HEAP_BUDGET, "{:.2} GiB at the cap", at_cap / GIB);
    assert!((r.largest as f64) * (cap as f64 / r.corner_nodes as f64) < WASM_LARGEST_ALLOCATION);
}

/// The same for curved 6-node elements (four times the nodes; the 3-node mesh is kept
/// meanwhile), measured at a quarter of their cap to keep the test short and scaled linearly.
#[test]
fn six_node_mesh_near_the_wasm_cap_fits_in_wasm_memory() {
    let cap = cap(2);
    let r = measure(target_nodes(cap / 4), 2);
    assert!(r.nodes > 3 * r.corner_nodes, "{} of {} nodes", r.corner_nodes, r.nodes);
    let at_cap = r.peak as f64 * cap as f64 / r.corner_nodes as f64;
    assert!(at_cap < WASM_HEAP_BUDGET, "{:.2} GiB at the cap", at_cap / GIB);
    assert!((r.largest as f64) * (cap as f64 / r.corner_nodes as f64) < WASM_LARGEST_ALLOCATION);
}
