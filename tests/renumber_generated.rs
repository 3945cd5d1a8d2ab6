//! Renumbering meshes from the generator (a plate with a hole, graded towards the hole), against
//! the paper's Table 1 / §5.3 ratios and the published Sloan / RCM comparisons (REFERENCES.md).

use p2mesh::renumber::{metrics, Graph};
use p2mesh::{mesh, renumber, Curve, Domain, Loop, Mesh, Method, Options, Segment};

/// A 4 × 2 plate with a hole of radius 0.5 (clockwise), spacing `h` outside and `h_hole` on the
/// hole.
fn plate(h: f64, h_hole: f64) -> Domain {
    let pts = [[0.0, 0.0], [4.0, 0.0], [4.0, 2.0], [0.0, 2.0]];
    let outer = Loop {
        segments: (0..4)
            .map(|i| Segment {
                curve: Curve::Line { a: pts[i], b: pts[(i + 1) % 4] },
                marker: 1,
                h_start: h,
                h_end: h,
            })
            .collect(),
    };
    let arc = Curve::Arc {
        center: [1.2, 1.0],
        rx: 0.5,
        ry: 0.5,
        phi: 0.0,
        theta0: 0.0,
        dtheta: -std::f64::consts::TAU,
    };
    let hole = Loop { segments: vec![Segment { curve: arc, marker: 2, h_start: h_hole, h_end: h_hole }] };
    Domain { loops: vec![outer, hole], ..Default::default() }
}

fn generated(order: u8, h: f64, h_hole: f64) -> Mesh {
    let options = Options::default().with_order(order).with_renumber(Method::None);
    let m = mesh(&plate(h, h_hole), &options).expect("plate mesh");
    m.validate().expect("generated mesh is valid");
    m
}

#[test]
fn paper_ratios_on_a_three_node_plate() {
    // Paper, Table 1 (3-node meshes of 118–267 nodes, against the generator's own order): half
    // bandwidth down 7.2–11.9×, total profile down 3.6–7.4×. We ask for the weakest of those.
    let m = generated(1, 0.25, 0.1);
    assert!((200..1000).contains(&m.node_count()), "{} nodes", m.node_count());
    let (out, r) = renumber(&m, Method::Paper).unwrap();
    out.validate().unwrap();
    assert!(r.after.half_bandwidth * 7 <= r.before.half_bandwidth, "{r:?}");
    assert!(r.after.total_profile * 7 <= r.before.total_profile * 2, "{r:?}");
    // The element order follows: the front of the renumbered mesh is close to the wavefront.
    assert!(r.max_front <= r.after.max_wavefront + 2, "{r:?}");
}

#[test]
fn paper_ratios_on_a_six_node_plate() {
    // Paper, §5.3 (6-node mesh of 225 nodes): profile ×5.70, half bandwidth ×5.33.
    let m = generated(2, 0.4, 0.2);
    assert!((200..1000).contains(&m.node_count()), "{} nodes", m.node_count());
    let (out, r) = renumber(&m, Method::Paper).unwrap();
    out.validate().unwrap();
    assert!(r.after.half_bandwidth * 5 <= r.before.half_bandwidth, "{r:?}");
    assert!(r.after.total_profile * 4 <= r.before.total_profile, "{r:?}");
}

#[test]
fn sloan_rcm_paper_ranking_on_generated_meshes() {
    for (order, h, h_hole) in [(1u8, 0.1, 0.04), (2, 0.2, 0.08)] {
        let m = generated(order, h, h_hole);
        let mut env = Vec::new();
        for method in [Method::Sloan, Method::Rcm, Method::Paper] {
            let (out, r) = renumber(&m, method).unwrap();
            out.validate().unwrap();
            // `after` is the metrics of the output's own numbering.
            let g = Graph::from_elements(&out.elements, out.nodes_per_element(), out.node_count()).unwrap();
            let ident: Vec<u32> = (0..out.node_count() as u32).collect();
            assert_eq!(metrics(&g, &ident), r.after);
            env.push(r.after.envelope);
        }
        // Sloan below RCM (8–16 % on 2D triangle meshes), reversal below forward numbering.
        assert!(env[0] * 100 <= env[1] * 97, "order {order}: sloan {} rcm {}", env[0], env[1]);
        assert!(env[1] < env[2], "order {order}: rcm {} paper {}", env[1], env[2]);
        let (_, best) = renumber(&m, Method::Best).unwrap();
        assert_eq!(best.method, Method::Sloan);
        assert_eq!(best.after.envelope, env[0]);
    }
}
