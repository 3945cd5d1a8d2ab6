//! 6-node meshes from 3-node meshes (paper §4): one mid-node per edge in the paper's creation
//! order, boundary mid-nodes on the exact curve, the Bézier Jacobian check and its repair, and the
//! round trip through `linearize`.

mod fem_meshes;

use fem_meshes::{assemble, disk, rectangle, triangle};
use p2mesh::{
    curved_element_ok, jacobian_bezier_coeffs, linearize, make_quadratic, to_quadratic,
    to_quadratic_with_repairs, Curve, CurveSpan, Mesh, Point, NONE,
};
use std::f64::consts::PI;

fn mid(a: Point, b: Point) -> Point {
    [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])]
}

fn element_points(m: &Mesh, e: usize) -> [Point; 6] {
    let v = m.element(e);
    [0, 1, 2, 3, 4, 5].map(|k| m.point(v[k]))
}

#[test]
fn disk_mid_nodes_follow_the_papers_algorithm_and_the_circle() {
    let m3 = disk(6, true);
    let m = to_quadratic(&m3).unwrap();
    m.validate().unwrap();
    assert_eq!(m.order, 2);
    let (n0, ne, nb) = (m3.node_count(), m3.element_count(), m3.boundary_edges.len() / 2);
    // One node per edge: interior edges are shared by two elements, boundary edges by one.
    assert_eq!(m.node_count(), n0 + (3 * ne + nb) / 2);
    assert_eq!(m.coords[..2 * n0], m3.coords[..]);
    assert_eq!(m.neighbors, m3.neighbors);
    assert_eq!(m.report.curved_repairs, 0);
    // Creation order: scanning elements and sides, a side creates the next id when its neighbour
    // is NONE or has a larger number; otherwise it reuses the neighbour's.
    let mut next = n0 as u32;
    for e in 0..ne {
        let v = m.element(e);
        assert_eq!(v[..3], m3.element(e)[..]);
        for i in 0..3 {
            let nb = m.neighbors[3 * e + i];
            if nb == NONE || nb as usize > e {
                assert_eq!(v[3 + i], next, "element {e} side {i}");
                next += 1;
            } else {
                assert!(v[3 + i] < next);
            }
            let (a, b, c) = (m.point(v[i]), m.point(v[(i + 1) % 3]), m.point(v[3 + i]));
            if nb == NONE {
                // On the unit circle, at the angle halfway between the corners.
                assert!((c[0].hypot(c[1]) - 1.0).abs() < 1e-15, "boundary mid-node off the circle");
                let (ta, tb, tc) = (a[1].atan2(a[0]), b[1].atan2(b[0]), c[1].atan2(c[0]));
                let half = 0.5 * (tb - ta).rem_euclid(2.0 * PI);
                assert!(((tc - ta).rem_euclid(2.0 * PI) - half).abs() < 1e-13);
                assert_eq!(m.node_markers[v[3 + i] as usize], 1);
            } else {
                assert_eq!(c, mid(a, b), "interior mid-node at the edge midpoint (eq. 6)");
                assert_eq!(m.node_markers[v[3 + i] as usize], 0);
            }
        }
        assert!(curved_element_ok(&element_points(&m, e)), "element {e}");
    }
    assert_eq!(next as usize, m.node_count());
    // Boundary edges become [a, b, mid] in their old order, with the element's mid-node.
    assert_eq!(m.boundary_edges.len(), 3 * nb);
    for (j, c) in m.boundary_edges.chunks_exact(3).enumerate() {
        assert_eq!(c[..2], m3.boundary_edges[2 * j..2 * j + 2]);
        let p = m.point(c[2]);
        assert!((p[0].hypot(p[1]) - 1.0).abs() < 1e-15);
    }
    assert_eq!(m.boundary_markers, m3.boundary_markers);
    assert_eq!(m.boundary_spans, m3.boundary_spans);
    // The curved area (∫ det J = Σ Bézier coefficients / 12 per element) approaches π at h⁴,
    // far closer than the inscribed polygon.
    let curved: f64 =
        (0..ne).map(|e| jacobian_bezier_coeffs(&element_points(&m, e)).iter().sum::<f64>() / 12.0).sum();
    let poly = m3.linear_area();
    assert!(PI - poly > 0.01, "polygon area {poly}");
    assert!((PI - curved).abs() < 1e-4 && (PI - curved).abs() < 0.01 * (PI - poly), "curved area {curved}");
}

#[test]
fn straight_boundaries_and_imported_meshes_get_chord_midpoints() {
    for m3 in
        [rectangle(2.0, 1.0, 4, 2, true), rectangle(2.0, 1.0, 4, 2, false), disk(4, false), triangle(1.0, 3)]
    {
        let m = to_quadratic(&m3).unwrap();
        m.validate().unwrap();
        for e in 0..m.element_count() {
            let p = element_points(&m, e);
            for i in 0..3 {
                assert_eq!(p[3 + i], mid(p[i], p[(i + 1) % 3]));
            }
            // Straight-sided: the Jacobian is constant, twice the area.
            let area2 = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
            for c in jacobian_bezier_coeffs(&p) {
                assert!((c - area2).abs() <= 1e-12 * area2);
            }
        }
    }
}

#[test]
fn linearize_undoes_to_quadratic() {
    for m3 in [disk(5, true), rectangle(1.0, 3.0, 3, 5, true), triangle(2.0, 4)] {
        let m = to_quadratic(&m3).unwrap();
        let back = linearize(&m);
        back.validate().unwrap();
        assert_eq!(back, m3);
        assert_eq!(linearize(&m3), m3, "a 3-node mesh is returned as it is");
    }
    // Compact renumbering when mid-nodes are not last: swap a corner and a mid-node id.
    let m = to_quadratic(&triangle(1.0, 2)).unwrap();
    let n = m.node_count() as u32;
    let (c, k) = (0u32, n - 1); // corner 0 and the last mid-node
    let swap = |v: u32| {
        if v == c {
            k
        } else if v == k {
            c
        } else {
            v
        }
    };
    let mut coords = m.coords.clone();
    coords.swap(0, 2 * k as usize);
    coords.swap(1, 2 * k as usize + 1);
    let mut markers = m.node_markers.clone();
    markers.swap(0, k as usize);
    let s = Mesh {
        coords,
        node_markers: markers,
        elements: m.elements.iter().map(|&v| swap(v)).collect(),
        boundary_edges: m.boundary_edges.iter().map(|&v| swap(v)).collect(),
        ..m.clone()
    };
    s.validate().unwrap();
    let l = linearize(&s);
    l.validate().unwrap();
    assert_eq!(l.node_count(), 6);
    assert!((l.linear_area() - m.linear_area()).abs() < 1e-15);
}

/// Evaluates Σ B_α c_α at barycentric `l`, coefficients in [v0, v1, v2, e01, e12, e20] order.
fn bezier(c: &[f64; 6], l: [f64; 3]) -> f64 {
    c[0] * l[0] * l[0]
        + c[1] * l[1] * l[1]
        + c[2] * l[2] * l[2]
        + 2.0 * (c[3] * l[0] * l[1] + c[4] * l[1] * l[2] + c[5] * l[2] * l[0])
}

/// det ∂x/∂(ξ, η) of the P2 map, straight from the shape function derivatives.
fn det_direct(p: &[Point; 6], xi: f64, eta: f64) -> f64 {
    let l0 = 1.0 - xi - eta;
    let dxi = [-(4.0 * l0 - 1.0), 4.0 * xi - 1.0, 0.0, 4.0 * (l0 - xi), 4.0 * eta, -4.0 * eta];
    let deta = [-(4.0 * l0 - 1.0), 0.0, 4.0 * eta - 1.0, -4.0 * xi, 4.0 * xi, 4.0 * (l0 - eta)];
    let mut j = [0.0; 4];
    for a in 0..6 {
        j[0] += p[a][0] * dxi[a];
        j[1] += p[a][0] * deta[a];
        j[2] += p[a][1] * dxi[a];
        j[3] += p[a][1] * deta[a];
    }
    j[0] * j[3] - j[1] * j[2]
}

#[test]
fn bezier_coefficients_reproduce_the_jacobian() {
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..200 {
        let mut p = [[0.0; 2]; 6];
        for q in p.iter_mut() {
            *q = [4.0 * rnd() - 2.0, 4.0 * rnd() - 2.0];
        }
        let c = jacobian_bezier_coeffs(&p);
        // Corner coefficients are the corner values.
        assert!((c[0] - det_direct(&p, 0.0, 0.0)).abs() < 1e-12);
        assert!((c[1] - det_direct(&p, 1.0, 0.0)).abs() < 1e-12);
        assert!((c[2] - det_direct(&p, 0.0, 1.0)).abs() < 1e-12);
        for _ in 0..10 {
            let (a, b) = (rnd(), rnd());
            let (xi, eta) = if a + b > 1.0 { (1.0 - a, 1.0 - b) } else { (a, b) };
            let want = det_direct(&p, xi, eta);
            let got = bezier(&c, [1.0 - xi - eta, xi, eta]);
            assert!((got - want).abs() < 1e-11, "{got} vs {want}");
        }
        // All coefficients positive ⇒ positive everywhere (convex hull of the Bézier net).
        if c.iter().all(|&x| x > 0.0) {
            for k in 0..=10 {
                for l in 0..=(10 - k) {
                    assert!(det_direct(&p, k as f64 / 10.0, l as f64 / 10.0) > 0.0);
                }
            }
        }
    }
}

/// The circular arc from `a` through its midpoint `m` to `b`.
fn arc_through(a: Point, m: Point, b: Point) -> Curve {
    let (bx, by, cx, cy) = (m[0] - a[0], m[1] - a[1], b[0] - a[0], b[1] - a[1]);
    let d = 2.0 * (bx * cy - by * cx);
    let ux = (cy * (bx * bx + by * by) - by * (cx * cx + cy * cy)) / d;
    let uy = (bx * (cx * cx + cy * cy) - cx * (bx * bx + by * by)) / d;
    let center = [a[0] + ux, a[1] + uy];
    let r = ux.hypot(uy);
    let ang = |p: Point| (p[1] - center[1]).atan2(p[0] - center[0]);
    let mut half = ang(m) - ang(a);
    while half > PI {
        half -= 2.0 * PI;
    }
    while half <= -PI {
        half += 2.0 * PI;
    }
    Curve::Arc { center, rx: r, ry: r, phi: 0.0, theta0: ang(a), dtheta: 2.0 * half }
}

/// One triangle whose three sides lie on `curves[0..3]`.
fn one_triangle(p: [Point; 3], curves: Vec<Curve>) -> Mesh {
    let coords = p.iter().flatten().copied().collect();
    assemble(coords, vec![[0, 1, 2]], curves, &|a, _| Some(CurveSpan { curve: a, t0: 0.0, t1: 1.0 }))
}

#[test]
fn a_folding_curved_side_goes_back_to_the_chord_and_is_reported() {
    let (a, b, c) = ([0.0, 0.0], [1.0, 0.0], [0.5, 0.8]);
    // Side 0 bulges inward past the opposite corner; side 2 bulges gently outward.
    let bad = arc_through(a, [0.5, 0.9], b);
    let m2 = mid(c, a);
    let gentle_mid = [m2[0] - 0.02 * 0.8, m2[1] + 0.02 * 0.5];
    let gentle = arc_through(c, gentle_mid, a);
    assert!((bad.point(0.5)[1] - 0.9).abs() < 1e-12 && (gentle.point(0.5)[0] - gentle_mid[0]).abs() < 1e-12);
    let m3 = one_triangle([a, b, c], vec![bad, Curve::Line { a: b, b: c }, gentle]);
    let (m, repaired) = to_quadratic_with_repairs(&m3).unwrap();
    m.validate().unwrap();
    assert_eq!(repaired, vec![0], "only the folding side is straightened");
    assert_eq!(m.report.curved_repairs, 1);
    let p = element_points(&m, 0);
    assert_eq!(p[3], mid(a, b));
    assert!((p[5][0] - gentle_mid[0]).abs() < 1e-12 && (p[5][1] - gentle_mid[1]).abs() < 1e-12);
    assert!(curved_element_ok(&p));
    // Both sides gently outward: nothing to repair.
    let out0 = arc_through(a, [0.5, -0.05], b);
    let (m, repaired) =
        to_quadratic_with_repairs(&one_triangle([a, b, c], vec![out0, Curve::Line { a: b, b: c }, gentle]))
            .unwrap();
    assert!(repaired.is_empty() && m.report.curved_repairs == 0);
    assert!((m.point(m.element(0)[3])[1] + 0.05).abs() < 1e-12);
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    // The copy and the conversion in place refuse alike, and the one in place leaves the mesh
    // as it was.
    let code = |m: &Mesh| {
        let code = to_quadratic(m).unwrap_err().code();
        let mut in_place = m.clone();
        assert_eq!(make_quadratic(&mut in_place).unwrap_err().code(), code);
        assert_eq!(&in_place, m);
        code
    };
    assert_eq!(code(&Mesh::default()), "INVALID_MESH");
    let m3 = disk(3, true);
    assert_eq!(code(&to_quadratic(&m3).unwrap()), "INVALID_MESH", "already 6-node");
    let mut m = m3.clone();
    m.boundary_spans.pop();
    assert_eq!(code(&m), "INVALID_MESH");
    let mut m = m3.clone();
    m.boundary_spans[0].curve = 7;
    assert_eq!(code(&m), "INVALID_MESH");
    let mut m = m3.clone();
    m.elements.swap(0, 1); // clockwise
    assert_eq!(code(&m), "INVALID_MESH");
    let mut m = m3.clone();
    m.elements[5] = 1_000_000;
    assert_eq!(code(&m), "INVALID_MESH");
    let mut m = m3.clone();
    m.neighbors[0] = 999;
    assert_eq!(code(&m), "INVALID_MESH");
    // Two CCW triangles on the same directed side 0→1, every side listed as a boundary edge:
    // only the conformity check (a directed side used once) can see the overlap.
    let overlap = Mesh {
        coords: vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0],
        order: 1,
        elements: vec![0, 1, 2, 0, 1, 3],
        neighbors: vec![NONE; 6],
        node_markers: vec![1; 4],
        boundary_edges: vec![0, 1, 1, 2, 2, 0, 0, 1, 1, 3, 3, 0],
        boundary_markers: vec![1; 6],
        ..Default::default()
    };
    assert!(overlap.validate().unwrap_err().to_string().contains("used twice"));
    assert_eq!(code(&overlap), "INVALID_MESH");
    // A span whose curve gives NaN falls back to the chord instead of poisoning the mesh.
    let mut m = m3.clone();
    m.curves[0] =
        Curve::Arc { center: [0.0, 0.0], rx: f64::NAN, ry: 1.0, phi: 0.0, theta0: 0.0, dtheta: 1.0 };
    let q = to_quadratic(&m).unwrap();
    q.validate().unwrap();
    // An empty 3-node mesh has an empty 6-node mesh; linearize never panics on garbage.
    let empty = Mesh { order: 1, ..Default::default() };
    assert_eq!(to_quadratic(&empty).unwrap().order, 2);
    let garbage =
        Mesh { order: 2, elements: vec![5, 9, 1, 2, 3, 4], coords: vec![0.0; 4], ..Default::default() };
    assert!(linearize(&garbage).validate().is_err());
}

/// In place or as a copy, the same 6-node mesh and the same repairs: on the curved disk, a
/// rectangle, the triangle whose curved side folds it, and generated meshes with holes, curves
/// and a sharp corner.
#[test]
fn in_place_conversion_is_the_copy() {
    let (a, b, c) = ([0.0, 0.0], [1.0, 0.0], [0.5, 0.8]);
    let folding = one_triangle(
        [a, b, c],
        vec![arc_through(a, [0.5, 0.9], b), Curve::Line { a: b, b: c }, Curve::Line { a: c, b: a }],
    );
    let generated = |json: &str| {
        let options = p2mesh::Options { renumber: p2mesh::Method::None, ..Default::default() };
        p2mesh::mesh(&p2mesh::Domain::from_json(json).unwrap(), &options).unwrap()
    };
    let meshes = [
        disk(6, true),
        rectangle(2.0, 1.0, 5, 3, true),
        folding,
        generated(
            r#"{ "boundary": ["M0 0 H4 V3 H0 Z", "M1 1.5 A0.6 0.6 0 1 0 2.2 1.5 A0.6 0.6 0 1 0 1 1.5 Z", "M3 1 L3.5 2 L2.9 2.2 Z"], "h": 0.08 }"#,
        ),
        generated(r#"{ "boundary": ["M0 0 L2 0 L0.05 0.3 Z"], "h": 0.05 }"#),
    ];
    for m3 in meshes {
        let (copy, repaired) = to_quadratic_with_repairs(&m3).unwrap();
        let mut in_place = m3.clone();
        assert_eq!(make_quadratic(&mut in_place).unwrap(), repaired);
        assert_eq!(in_place, copy);
        in_place.validate().unwrap();
        assert_eq!(linearize(&in_place), m3);
    }
}

/// Every way a neighbour can fail to name its element back is an error that says which, on the
/// 3- and the 6-node mesh, however far into the mesh the fault is.
#[test]
fn validate_names_each_adjacency_fault() {
    let m3 = disk(8, true);
    let m6 = to_quadratic(&m3).unwrap();
    let msg = |m: &Mesh| m.validate().unwrap_err().to_string();
    for m in [&m3, &m6] {
        m.validate().unwrap();
        let k = m.nodes_per_element();
        // The first side whose neighbour comes later (so the fault is reported at e), well into
        // the mesh.
        let half = m.element_count() / 2;
        let (e, i) = (half..m.element_count())
            .flat_map(|e| (0..3).map(move |i| (e, i)))
            .find(|&(e, i)| m.neighbors[3 * e + i] != NONE && m.neighbors[3 * e + i] as usize > e)
            .unwrap();
        let f = m.neighbors[3 * e + i] as usize;
        let j = (0..3).find(|&j| m.neighbors[3 * f + j] == e as u32).unwrap();
        // Named back, but on another side of f (the first fault may be at f's other neighbour).
        let mut bad = m.clone();
        bad.neighbors.swap(3 * f + j, 3 * f + (j + 1) % 3);
        assert!(msg(&bad).contains("not symmetric"), "{}", msg(&bad));
        // e names an element that does not share the side.
        let mut bad = m.clone();
        bad.neighbors[3 * e + i] = (0..m.element_count() as u32)
            .find(|&g| {
                m.elements[k * g as usize..k * g as usize + 3].iter().all(|v| !m.element(e).contains(v))
            })
            .unwrap();
        assert!(msg(&bad).contains(&format!("element {e} side {i}")), "{}", msg(&bad));
        assert!(msg(&bad).contains("does not share it"), "{}", msg(&bad));
        // f shares the side but names another element there.
        let mut bad = m.clone();
        bad.neighbors[3 * f + j] = NONE;
        assert!(msg(&bad).contains(&format!("element {e} side {i}")), "{}", msg(&bad));
        assert!(msg(&bad).contains("not symmetric"), "{}", msg(&bad));
        if k == 6 {
            // The same side with different mid-nodes.
            let mut bad = m.clone();
            bad.elements[6 * f + 3 + j] = bad.elements[6 * e + 3 + i] ^ 1;
            assert!(msg(&bad).contains(&format!("element {e} side {i}")), "{}", msg(&bad));
            assert!(msg(&bad).contains("mid-node differs"), "{}", msg(&bad));
        }
    }
}
