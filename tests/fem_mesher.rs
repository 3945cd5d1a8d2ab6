//! The generator's meshes are FE-ready: 6-node meshes with mid-nodes on the exact curves,
//! positive Jacobians, and torsion constants converging at the reference rates.
#![allow(clippy::needless_range_loop)]

mod fem_meshes;

use fem_meshes::{renumber, slope, sweep_order};
use p2mesh::solver::torsion;
use p2mesh::{
    curved_element_ok, mesh, to_quadratic_with_repairs, Curve, Domain, Loop, Mesh, Options, Segment,
};
use std::f64::consts::PI;

fn circle(c: [f64; 2], r: f64, h: f64, marker: i32) -> Loop {
    let half = |th0: f64| Segment {
        curve: Curve::Arc { center: c, rx: r, ry: r, phi: 0.0, theta0: th0, dtheta: PI },
        marker,
        h_start: h,
        h_end: h,
    };
    Loop { segments: vec![half(0.0), half(PI)] }
}

fn disk_mesh(h: f64) -> Mesh {
    let d = Domain { loops: vec![circle([0.0, 0.0], 1.0, h, 1)], ..Default::default() };
    mesh(&d, &Options::default()).expect("the unit disk meshes")
}

fn p2_checked(m3: &Mesh) -> Mesh {
    let (m, repaired) = to_quadratic_with_repairs(m3).expect("6-node mesh");
    m.validate().unwrap();
    for e in 0..m.element_count() {
        let v = m.element(e);
        let p = [0, 1, 2, 3, 4, 5].map(|k| m.point(v[k]));
        assert!(curved_element_ok(&p), "element {e}");
    }
    eprintln!("{} nodes, {} repairs {repaired:?}", m.node_count(), m.report.curved_repairs);
    m
}

/// Mean boundary edge length: the h the boundary error sees.
fn boundary_h(m: &Mesh) -> f64 {
    let nb = m.boundary_markers.len() as f64;
    2.0 * PI / nb
}

#[test]
fn generated_disk_converges_at_the_reference_rates() {
    let (mut hb, mut e1, mut e2) = (Vec::new(), Vec::new(), Vec::new());
    for h in [0.2, 0.1, 0.05] {
        let m3 = disk_mesh(h);
        let m = p2_checked(&m3);
        for c in m.boundary_edges.chunks_exact(3) {
            let p = m.point(c[2]);
            assert!((p[0].hypot(p[1]) - 1.0).abs() < 1e-14, "boundary mid-node off the circle");
        }
        let j1 = torsion(&m3).unwrap().j;
        let j2 = torsion(&renumber(&m, &sweep_order(&m))).unwrap().j;
        hb.push(boundary_h(&m3));
        eprintln!(
            "h {h}: {} corners, {} boundary edges (mean length {:.4}); P1 error {:e}, P2 error {:e}",
            m3.node_count(),
            m3.boundary_markers.len(),
            boundary_h(&m3),
            j1 - PI / 2.0,
            j2 - PI / 2.0
        );
        assert!(j1 < PI / 2.0, "P1 on the inscribed polygon is below J");
        e1.push((j1 - PI / 2.0).abs());
        e2.push((j2 - PI / 2.0).abs());
    }
    let (s1, s2) = (slope(&hb, &e1), slope(&hb, &e2));
    assert!((1.6..2.5).contains(&s1), "P1 slope {s1}: {e1:?}");
    assert!(s2 > 3.5, "P2 slope {s2}: {e2:?}");
    // REFERENCES: below 1e-6 at h = 0.1, about 5e-8 at h = 0.05, i.e. about 0.01 h⁴ with h the
    // boundary spacing; asserted with a margin: 0.02 h⁴.
    for (h, e) in hb.iter().zip(&e2) {
        assert!(*e < 0.02 * h.powi(4), "P2 error {e:e} at boundary spacing {h}");
    }
}

#[test]
fn plate_with_a_hole_gets_mid_nodes_on_both_circles() {
    let square = Loop {
        segments: (0..4)
            .map(|i| {
                let c = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
                Segment {
                    curve: Curve::Line { a: c[i], b: c[(i + 1) % 4] },
                    marker: 1,
                    h_start: 0.4,
                    h_end: 0.4,
                }
            })
            .collect(),
    };
    let d = Domain { loops: vec![square, circle([2.0, 2.0], 1.0, 0.2, 7)], ..Default::default() };
    let m3 = mesh(&d, &Options::default()).unwrap();
    let m = p2_checked(&m3);
    let mut on_hole = 0;
    for (j, c) in m.boundary_edges.chunks_exact(3).enumerate() {
        let (a, b, k) = (m.point(c[0]), m.point(c[1]), m.point(c[2]));
        assert_eq!(m.node_markers[c[2] as usize], m.boundary_markers[j]);
        if m.boundary_markers[j] == 7 {
            on_hole += 1;
            assert!(((k[0] - 2.0).hypot(k[1] - 2.0) - 1.0).abs() < 1e-14);
        } else {
            assert_eq!(k, [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])]);
        }
    }
    assert!(on_hole >= 12, "{on_hole} hole edges");
    // The curved area is the exact area to O(h⁴); the polygon misses the segments.
    let area: f64 = (0..m.element_count())
        .map(|e| {
            let v = m.element(e);
            let p = [0, 1, 2, 3, 4, 5].map(|k| m.point(v[k]));
            p2mesh::jacobian_bezier_coeffs(&p).iter().sum::<f64>() / 12.0
        })
        .sum();
    let exact = 16.0 - PI;
    assert!((area - exact).abs() < 1e-3 && (area - exact).abs() < 0.05 * (m3.linear_area() - exact).abs());
}

#[test]
fn bezier_boundary_mid_nodes_sit_on_the_curve() {
    let (a, b, c, d) = ([0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]);
    let seg = |curve, marker| Segment { curve, marker, h_start: 0.25, h_end: 0.25 };
    let bulge = Curve::Cubic { p: [b, [3.0, 0.5], [3.0, 1.5], c] };
    let d_shape = Loop {
        segments: vec![
            seg(Curve::Line { a, b }, 1),
            seg(bulge, 2),
            seg(Curve::Line { a: c, b: d }, 3),
            seg(Curve::Line { a: d, b: a }, 4),
        ],
    };
    let dom = Domain { loops: vec![d_shape], ..Default::default() };
    let m3 = mesh(&dom, &Options::default()).unwrap();
    let m = p2_checked(&m3);
    let mut on_bulge = 0;
    for (j, e) in m.boundary_edges.chunks_exact(3).enumerate() {
        let s = m.boundary_spans[j];
        let k = m.point(e[2]);
        if m.boundary_markers[j] == 2 {
            on_bulge += 1;
            assert!(matches!(m.curves[s.curve as usize], Curve::Cubic { .. }));
            assert_eq!(k, m.curves[s.curve as usize].point(0.5 * (s.t0 + s.t1)));
            let (p, q) = (m.point(e[0]), m.point(e[1]));
            assert!(
                (k[0] - 0.5 * (p[0] + q[0])).hypot(k[1] - 0.5 * (p[1] + q[1])) > 1e-4,
                "curved, not the chord"
            );
        }
    }
    assert!(on_bulge >= 8, "{on_bulge}");
    // P2 on the curved boundary converges much faster than P1: successive P2 values agree
    // far better than successive P1 values.
    let j = |h: f64, p2: bool| {
        let seg = |curve, marker| Segment { curve, marker, h_start: h, h_end: h };
        let l = Loop {
            segments: vec![
                seg(Curve::Line { a, b }, 1),
                seg(bulge, 2),
                seg(Curve::Line { a: c, b: d }, 3),
                seg(Curve::Line { a: d, b: a }, 4),
            ],
        };
        let m3 = mesh(&Domain { loops: vec![l], ..Default::default() }, &Options::default()).unwrap();
        let m = if p2 { p2_checked(&m3) } else { m3 };
        torsion(&renumber(&m, &sweep_order(&m))).unwrap().j
    };
    let (d1, d2) = ((j(0.2, false) - j(0.1, false)).abs(), (j(0.2, true) - j(0.1, true)).abs());
    assert!(d2 < 0.05 * d1, "P1 change {d1:e}, P2 change {d2:e}");
}
