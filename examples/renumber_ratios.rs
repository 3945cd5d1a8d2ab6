//! Prints the paper's renumbering ratios on the fixture shapes at a few hundred nodes:
//! `cargo run --release --example renumber_ratios`.
use p2mesh::{mesh, Domain, Method, Options};

fn main() {
    for (name, scale) in [
        ("plate-with-holes", 2.2),
        ("l-shape", 1.6),
        ("annulus", 1.8),
        ("paper-fig2-graded", 2.0),
        ("upsetting-cylinder", 0.7),
        ("disk", 1.0),
        ("comb-sharp-angles", 1.0),
    ] {
        let text = std::fs::read_to_string(format!("tests/fixtures/{name}.json")).unwrap();
        let mut d = Domain::from_json(&text).unwrap();
        for l in &mut d.loops {
            for s in &mut l.segments {
                s.h_start *= scale;
                s.h_end *= scale;
            }
        }
        for sp in &mut d.sizes {
            sp.h *= scale;
        }
        let own = mesh(&d, &Options::default().with_renumber(Method::None)).unwrap();
        for method in [Method::Paper, Method::Rcm, Method::Sloan] {
            let (_, r) = p2mesh::renumber(&own, method).unwrap();
            println!(
                "{name:20} {:5} nodes {:6}: profile x{:.2} bandwidth x{:.2}",
                own.node_count(),
                method.as_str(),
                r.before.total_profile as f64 / r.after.total_profile as f64,
                r.before.half_bandwidth as f64 / r.after.half_bandwidth as f64
            );
        }
    }
}
