//! Refinement at high angle bounds on the fixtures: `cargo run --release --example angle_sweep`.
use p2mesh::{mesh, Domain, Options};
use std::time::Instant;

fn main() {
    for name in [
        "square",
        "l-shape",
        "disk",
        "annulus",
        "plate-with-holes",
        "comb-sharp-angles",
        "airfoil-far-field",
        "bezier-relative",
        "paper-fig2-graded",
        "upsetting-cylinder",
    ] {
        let d = Domain::from_json(&std::fs::read_to_string(format!("tests/fixtures/{name}.json")).unwrap())
            .unwrap();
        for angle in [20.0, 28.6, 34.0] {
            let t = Instant::now();
            let m = mesh(&d, &Options::default().with_min_angle(angle)).unwrap();
            let q = p2mesh::quality_stats(&m);
            println!("{name:20} {angle:5.1}°: {:7} elements, min angle {:6.2}, complete {}, unresolved {:4}, {:.3} s",
                m.element_count(), q.min_angle, m.report.refinement_complete, m.report.unresolved.len(), t.elapsed().as_secs_f64());
        }
    }
}
