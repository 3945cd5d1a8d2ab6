//! Native micro-benchmark of the renumbering methods on a structured triangle grid of about
//! 10^6 nodes, numbered row by row and then randomly (a seeded shuffle). Times are the best of three, on-CPU time
//! where Linux reports it (the machine may be shared), else wall-clock.
//!
//! `cargo run --release --example bench_renumber [side]` (default side 1000 → 10^6 nodes).

use std::time::Instant;

use p2mesh::renumber::{element_order, metrics, node_order, renumber, Graph, Method};
use p2mesh::Mesh;

fn grid_elements(side: u32, label: &[u32]) -> Vec<u32> {
    let id = |i: u32, j: u32| label[(j * side + i) as usize];
    let mut elements = Vec::with_capacity(6 * (side as usize - 1).pow(2));
    for j in 0..side - 1 {
        for i in 0..side - 1 {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            elements.extend([a, b, c, a, c, d]);
        }
    }
    elements
}

fn shuffled(n: usize, mut state: u64) -> Vec<u32> {
    let mut p: Vec<u32> = (0..n as u32).collect();
    for i in (1..n).rev() {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        p.swap(i, ((state >> 33) % (i as u64 + 1)) as usize);
    }
    p
}

/// Nanoseconds this thread has spent on a CPU (Linux `/proc/self/schedstat`), if readable: on a
/// shared machine it leaves out the time spent waiting for a core.
fn cpu_ns() -> Option<u64> {
    std::fs::read_to_string("/proc/self/schedstat").ok()?.split_whitespace().next()?.parse().ok()
}

/// The result and the best of three times, in seconds: on-CPU time where Linux reports it,
/// else wall-clock.
fn time<T>(f: impl Fn() -> T) -> (T, f64) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..3 {
        let (t, c) = (Instant::now(), cpu_ns());
        let r = f();
        let wall = t.elapsed().as_secs_f64();
        let secs = match (c, cpu_ns()) {
            (Some(a), Some(b)) => (b.saturating_sub(a)) as f64 * 1e-9,
            _ => wall,
        };
        best = best.min(secs);
        out = Some(r);
    }
    (out.expect("three runs"), best)
}

fn main() {
    let side: u32 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(1000).max(2);
    let n = (side * side) as usize;
    for (name, label) in [("row-by-row", (0..n as u32).collect::<Vec<_>>()), ("shuffled", shuffled(n, 1))] {
        let elements = grid_elements(side, &label);
        let (graph, t_graph) = time(|| Graph::from_elements(&elements, 3, n).expect("grid graph"));
        println!(
            "{side}x{side} grid, {name}: {n} nodes, {} elements, {} edges; graph {:.3} s",
            elements.len() / 3,
            graph.edge_count(),
            t_graph
        );
        let identity: Vec<u32> = (0..n as u32).collect();
        let (before, t_metrics) = time(|| metrics(&graph, &identity));
        println!("  metrics {:.3} s; before: B {} E {}", t_metrics, before.half_bandwidth, before.envelope);
        for m in [Method::Rcm, Method::Sloan, Method::Paper] {
            let (order, t) = time(|| node_order(&graph, m, None));
            let after = metrics(&graph, &order);
            let (_, t_el) = time(|| element_order(&elements, 3, &order));
            println!(
                "  {:5} {:.3} s ({:.3} µs/node); B {} E {} max wf {}; element order {:.3} s",
                m.as_str(),
                t,
                t * 1e6 / n as f64,
                after.half_bandwidth,
                after.envelope,
                after.max_wavefront,
                t_el
            );
        }
        let mut coords = vec![0.0; 2 * n];
        for (old, &l) in label.iter().enumerate() {
            coords[2 * l as usize] = (old as u32 % side) as f64;
            coords[2 * l as usize + 1] = (old as u32 / side) as f64;
        }
        let mesh = Mesh { coords, order: 1, elements, ..Default::default() };
        for m in [Method::Rcm, Method::Best] {
            let (r, t) = time(|| renumber(&mesh, m).expect("renumber"));
            println!(
                "  renumber(mesh, {}) {:.3} s → {}, total profile {} → {}, max front {}",
                m.as_str(),
                t,
                r.1.method.as_str(),
                r.1.before.total_profile,
                r.1.after.total_profile,
                r.1.max_front
            );
        }
    }
}
