//! Quick timing of the generator on the unit square: `cargo run --release --example mesh_square -- 0.001`.
use p2mesh::{mesh, Curve, Domain, Loop, Options, Segment};
use std::time::Instant;

fn main() {
    let h: f64 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(0.01);
    let pts = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let segments = (0..4)
        .map(|i| Segment {
            curve: Curve::Line { a: pts[i], b: pts[(i + 1) % 4] },
            marker: 1,
            h_start: h,
            h_end: h,
        })
        .collect();
    let d = Domain { loops: vec![Loop { segments }], ..Default::default() };
    let t = Instant::now();
    let m = mesh(&d, &Options::default()).unwrap();
    let dt = t.elapsed().as_secs_f64();
    println!(
        "h={h}: {} nodes, {} elements in {:.3} s ({:.0} ns/element); report {:?}",
        m.node_count(),
        m.element_count(),
        dt,
        dt * 1e9 / m.element_count() as f64,
        (
            m.report.density_nodes,
            m.report.refinement_nodes,
            m.report.space_rejections,
            m.report.refinement_complete
        )
    );
    m.validate().unwrap();
}
