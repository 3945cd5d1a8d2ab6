//! The whole pipeline: generation, 6-node elements with repair, renumbering.
use p2mesh::renumber::{metrics, Graph};
mod common;

use common::{circle, polygon};
use p2mesh::{mesh, Domain, Method, Options};

fn plate() -> Domain {
    Domain {
        loops: vec![
            polygon(&[[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]], 0.4, 1),
            circle([1.2, 1.2], 0.6, 0.15, 2),
            circle([2.8, 2.8], 0.5, 0.15, 3),
        ],
        ..Default::default()
    }
}

#[test]
fn six_node_plate_is_valid_with_mid_nodes_on_the_holes() {
    let m = mesh(&plate(), &Options::default().with_order(2)).unwrap();
    m.validate().unwrap();
    assert_eq!(m.order, 2);
    for (k, e) in m.boundary_edges.chunks_exact(3).enumerate() {
        let mid = m.point(e[2]);
        match m.boundary_markers[k] {
            2 => assert!(((mid[0] - 1.2f64).hypot(mid[1] - 1.2) - 0.6).abs() < 1e-12),
            3 => assert!(((mid[0] - 2.8f64).hypot(mid[1] - 2.8) - 0.5).abs() < 1e-12),
            _ => {}
        }
    }
    // Every curved element has a positive Jacobian everywhere (Bézier bound).
    for e in 0..m.element_count() {
        let v = m.element(e);
        let p: [[f64; 2]; 6] = std::array::from_fn(|i| m.point(v[i]));
        assert!(p2mesh::jacobian_bezier_coeffs(&p).iter().all(|&c| c > 0.0), "element {e}");
    }
}

fn fixture(name: &str, scale: f64) -> Domain {
    let text = std::fs::read_to_string(format!("{}/tests/fixtures/{name}.json", env!("CARGO_MANIFEST_DIR")))
        .unwrap();
    let mut d = Domain::from_json(&text).unwrap();
    for l in &mut d.loops {
        for s in &mut l.segments {
            s.h_start *= scale;
            s.h_end *= scale;
        }
    }
    d
}

#[test]
fn paper_renumbering_reproduces_the_papers_reductions() {
    // Meshes of a few hundred nodes, as in the paper's Table 1 (219-267 nodes there, profile
    // reductions x3.6-x7.35, half bandwidth to 1/8-1/11). Profile ratios depend on how scattered
    // the generator's own numbering is; on these shapes the paper's method gives x5 or more, and
    // the half bandwidth falls at least eight-fold on every shape.
    for (name, scale, profile_min) in [
        ("plate-with-holes", 2.2, 5.0),
        ("annulus", 1.8, 5.0),
        ("disk", 1.0, 5.0),
        ("l-shape", 1.6, 4.0),
        ("upsetting-cylinder", 0.7, 3.5),
    ] {
        let d = fixture(name, scale);
        let own = mesh(&d, &Options::default().with_renumber(Method::None)).unwrap();
        assert!((150..1000).contains(&own.node_count()), "{name}: {} nodes", own.node_count());
        let (renumbered, report) = p2mesh::renumber(&own, Method::Paper).unwrap();
        renumbered.validate().unwrap();
        let profile_ratio = report.before.total_profile as f64 / report.after.total_profile as f64;
        let band_ratio = report.before.half_bandwidth as f64 / report.after.half_bandwidth as f64;
        eprintln!(
            "{name}: {} nodes: profile x{profile_ratio:.2}, half bandwidth x{band_ratio:.2}",
            own.node_count()
        );
        assert!(profile_ratio >= profile_min, "{name}: profile x{profile_ratio:.2}");
        assert!(band_ratio >= 8.0, "{name}: half bandwidth x{band_ratio:.2}");
        // The default ordering is the smallest profile of the three methods.
        let best = mesh(&d, &Options::default()).unwrap();
        let g = Graph::from_elements(&best.elements, 3, best.node_count()).unwrap();
        let identity: Vec<u32> = (0..best.node_count() as u32).collect();
        let best_profile = metrics(&g, &identity).total_profile;
        for method in [Method::Paper, Method::Rcm, Method::Sloan] {
            assert!(best_profile <= p2mesh::renumber(&own, method).unwrap().1.after.total_profile);
        }
    }
}

#[test]
fn sliding_boundary_nodes_stay_on_their_curves() {
    let o = Options { smooth_boundary: true, smooth: 5, ..Options::default() };
    let d = plate();
    let m = mesh(&d, &o).unwrap();
    m.validate().unwrap();
    assert!(m.report.smoothing_moves > 0);
    for (k, e) in m.boundary_edges.chunks_exact(2).enumerate() {
        for &v in e {
            let p = m.point(v);
            match m.boundary_markers[k] {
                2 => assert!(((p[0] - 1.2f64).hypot(p[1] - 1.2) - 0.6).abs() < 1e-12),
                3 => assert!(((p[0] - 2.8f64).hypot(p[1] - 2.8) - 0.5).abs() < 1e-12),
                _ => assert!(
                    p[0].abs() < 1e-12
                        || p[1].abs() < 1e-12
                        || (p[0] - 4.0).abs() < 1e-12
                        || (p[1] - 4.0).abs() < 1e-12
                ),
            }
        }
        let span = m.boundary_spans[k];
        let c = m.curves[span.curve as usize];
        let (a, b) = (m.point(e[0]), m.point(e[1]));
        let (ca, cb) = (c.point(span.t0), c.point(span.t1));
        assert!(
            (ca[0] - a[0]).hypot(ca[1] - a[1]) < 1e-12 && (cb[0] - b[0]).hypot(cb[1] - b[1]) < 1e-12,
            "span {k} off its nodes"
        );
    }
    // Same area as without sliding, to the chord tolerance.
    let fixed = mesh(&d, &Options::default()).unwrap();
    assert!((m.linear_area() - fixed.linear_area()).abs() < 0.02);
}

#[test]
fn curved_elements_that_would_fold_are_refined_near_the_curve() {
    // A thin ring with coarse spacing: curved sides on such thin elements distort them badly.
    let d = Domain::from_json(
        r#"{"boundary": ["M 1.03 0 A 1.03 1.03 0 1 1 -1.03 0 A 1.03 1.03 0 1 1 1.03 0 Z",
                         "M 1 0 A 1 1 0 1 0 -1 0 A 1 1 0 1 0 1 0 Z"], "h": 0.35}"#,
    )
    .unwrap();
    let m = mesh(&d, &Options::default().with_order(2).with_min_angle(0.0).with_smooth(0)).unwrap();
    m.validate().unwrap();
    assert!(m.report.curved_splits > 0, "the coarse thin ring should need splits: {:?}", m.report);
    for e in 0..m.element_count() {
        let v = m.element(e);
        let p: [[f64; 2]; 6] = std::array::from_fn(|i| m.point(v[i]));
        assert!(p2mesh::curved_element_ok(&p), "element {e} is not a valid curved element");
    }
}
