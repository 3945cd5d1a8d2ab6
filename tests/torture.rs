//! Torture corpus: hostile but legal-looking inputs, each with the outcome it must have — a mesh
//! that validates and conserves the polygons' area, or one specific error code — and a time
//! bound, so a hang or a blow-up fails the test instead of stalling it.
//!
//! Fixtures are JSON domains in `tests/fixtures/torture/` (named after what they test); the
//! inputs that are too big to store (1 MB path strings) or that the JSON reader cannot express
//! (raw `Segment`s) are built here. Native only (it times itself; wasm has no clock).
#![cfg(not(target_arch = "wasm32"))]

use p2mesh::{mesh, Curve, Domain, Error, Loop, Mesh, Options, Segment};
use serde_json::Value;
use std::time::{Duration, Instant};

/// What an input must give.
#[derive(Debug)]
enum Expect {
    /// A mesh that validates and whose area equals the even–odd area of the input polygons.
    Valid,
    /// This error code.
    Code(&'static str),
}
use Expect::{Code, Valid};

/// Generous even in a debug build on a loaded machine; the failures it catches are hangs and
/// quadratic blow-ups (minutes), not slowness.
const TIME_LIMIT: Duration = Duration::from_secs(60);

fn seg(curve: Curve, marker: i32, h_start: f64, h_end: f64) -> Segment {
    Segment::new(curve, marker, h_start, h_end)
}

fn polygon(pts: &[[f64; 2]], h: f64) -> Loop {
    let n = pts.len();
    Loop { segments: (0..n).map(|i| seg(Curve::Line { a: pts[i], b: pts[(i + 1) % n] }, 1, h, h)).collect() }
}

fn square(x0: f64, y0: f64, s: f64) -> Vec<[f64; 2]> {
    vec![[x0, y0], [x0 + s, y0], [x0 + s, y0 + s], [x0, y0 + s]]
}

/// Shoelace area about the first vertex (keeps its precision far from the origin).
fn shoelace(p: &[[f64; 2]]) -> f64 {
    let o = p[0];
    (0..p.len())
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % p.len()]);
            0.5 * ((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))
        })
        .sum()
}

fn contains(poly: &[[f64; 2]], q: [f64; 2]) -> bool {
    let mut inside = false;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if (a[1] > q[1]) != (b[1] > q[1]) && q[0] < a[0] + (q[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]) {
            inside = !inside;
        }
    }
    inside
}

/// Even–odd area of non-crossing polygons, and the area of their bounding box.
fn even_odd_area(polys: &[Vec<[f64; 2]>]) -> (f64, f64) {
    let mut total = 0.0;
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for (i, p) in polys.iter().enumerate() {
        for q in p {
            for k in 0..2 {
                lo[k] = lo[k].min(q[k]);
                hi[k] = hi[k].max(q[k]);
            }
        }
        let depth = polys.iter().enumerate().filter(|&(j, q)| j != i && contains(q, p[0])).count();
        let a = shoelace(p).abs();
        total += if depth % 2 == 0 { a } else { -a };
    }
    (total, (hi[0] - lo[0]) * (hi[1] - lo[1]))
}

/// The polygons of a domain made of straight segments only.
fn domain_polygons(d: &Domain) -> Option<Vec<Vec<[f64; 2]>>> {
    d.loops
        .iter()
        .map(|l| {
            l.segments
                .iter()
                .map(|s| match s.curve {
                    Curve::Line { a, .. } => Some(a),
                    _ => None,
                })
                .collect()
        })
        .collect()
}

/// Meshes and checks the outcome; `what` names the case in failures.
fn check(what: &str, d: &Domain, options: &Options, expect: &Expect) -> Option<Mesh> {
    let start = Instant::now();
    let r = mesh(d, options);
    let took = start.elapsed();
    assert!(took < TIME_LIMIT, "{what}: took {took:?}");
    match (expect, r) {
        (Valid, Ok(m)) => {
            m.validate().unwrap_or_else(|e| panic!("{what}: {e}"));
            if let Some(polys) = domain_polygons(d) {
                let (exact, bbox) = even_odd_area(&polys);
                let got = m.linear_area();
                assert!(
                    (got - exact).abs() <= 1e-9 * bbox,
                    "{what}: mesh area {got:e}, the polygons enclose {exact:e}"
                );
            }
            assert!(m.node_count() <= options.max_nodes as usize, "{what}: node cap passed");
            Some(m)
        }
        (Valid, Err(e)) => panic!("{what}: expected a mesh, got {} ({e})", e.code()),
        (Code(c), Ok(m)) => panic!("{what}: expected {c}, got a mesh of {} nodes", m.node_count()),
        (Code(c), Err(e)) => {
            assert_eq!(e.code(), *c, "{what}: {e}");
            None
        }
    }
}

fn fixture(name: &str) -> String {
    let path = format!("{}/tests/fixtures/torture/{name}.json", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The polygons written in a fixture (`points` entries), with consecutive repeats dropped.
fn fixture_polygons(text: &str) -> Vec<Vec<[f64; 2]>> {
    let v: Value = serde_json::from_str(text).unwrap();
    v["boundary"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            let mut p: Vec<[f64; 2]> = e["points"]
                .as_array()
                .unwrap()
                .iter()
                .map(|q| [q[0].as_f64().unwrap(), q[1].as_f64().unwrap()])
                .collect();
            p.dedup();
            while p.len() > 1 && p.first() == p.last() {
                p.pop();
            }
            p
        })
        .collect()
}

const FIXTURES: &[(&str, Expect)] = &[
    ("circle-points-64", Valid),
    ("cocircular-grid-of-holes", Valid),
    ("nearly-collinear-sampled-arc", Valid),
    ("sliver-triangle", Valid),
    ("needle-slot", Valid),
    ("angle-1-degree", Valid),
    ("comb-sharp-angles", Valid),
    ("tiny-1e-30", Valid),
    ("huge-1e30", Valid),
    ("far-from-origin-1e12", Valid),
    ("duplicate-vertices", Valid),
    ("nearly-duplicate-vertices", Valid),
    ("loops-touching-at-a-point", Code("SELF_INTERSECTION")),
    ("hole-touching-outer-boundary", Code("SELF_INTERSECTION")),
    ("overlapping-holes", Code("SELF_INTERSECTION")),
    ("bow-tie", Code("SELF_INTERSECTION")),
    ("huge-element-count", Code("TOO_LARGE")),
];

#[test]
fn fixtures_give_a_valid_mesh_or_their_error() {
    for (name, expect) in FIXTURES {
        let text = fixture(name);
        let d = Domain::from_json(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        if let Some(m) = check(name, &d, &Options::default(), expect) {
            // Independent of the reader: the area of the polygons as written in the file.
            let (exact, bbox) = even_odd_area(&fixture_polygons(&text));
            let got = m.linear_area();
            assert!((got - exact).abs() <= 1e-9 * bbox, "{name}: mesh area {got:e}, file polygons {exact:e}");
        }
    }
}

#[test]
fn every_scale_from_1e_minus_30_to_1e30() {
    // An L-shape with a hole, scaled by 10^k and shifted by 10^k·offset.
    for k in (-30..=30).step_by(5) {
        let s = 10f64.powi(k);
        for off in [0.0, 1e6, -1e12] {
            let outer: Vec<[f64; 2]> =
                [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]]
                    .iter()
                    .map(|p| [(p[0] + off) * s, (p[1] + off) * s])
                    .collect();
            let hole: Vec<[f64; 2]> =
                square(0.25 + off, 0.25 + off, 0.5).iter().map(|p| [p[0] * s, p[1] * s]).collect();
            let d = Domain {
                loops: vec![polygon(&outer, 0.1 * s), polygon(&hole, 0.05 * s)],
                ..Default::default()
            };
            check(&format!("scale 1e{k} offset {off}"), &d, &Options::default(), &Valid);
        }
    }
}

#[test]
fn coordinates_beyond_the_supported_range_are_out_of_range() {
    for s in [1e61, 1e100, 1e300] {
        let d = Domain { loops: vec![polygon(&square(0.0, 0.0, s), 0.1 * s)], ..Default::default() };
        check(&format!("side {s:e}"), &d, &Options::default(), &Code("OUT_OF_RANGE"));
    }
}

#[test]
fn non_finite_input_is_non_finite() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut pts = square(0.0, 0.0, 1.0);
        pts[2][1] = bad;
        let d = Domain { loops: vec![polygon(&pts, 0.1)], ..Default::default() };
        check(&format!("coordinate {bad}"), &d, &Options::default(), &Code("NON_FINITE"));
    }
}

#[test]
fn bad_spacings_are_bad_spacing() {
    for h in [0.0, -1.0, f64::NAN, f64::INFINITY, f64::MIN_POSITIVE / 4.0] {
        let d = Domain { loops: vec![polygon(&square(0.0, 0.0, 1.0), h)], ..Default::default() };
        let r = mesh(&d, &Options::default());
        // A subnormal h is positive and finite: it must be refused as too large, not attempted.
        let want = if h > 0.0 && h.is_finite() { "TOO_LARGE" } else { "BAD_SPACING" };
        assert_eq!(r.map(|m| m.node_count()).map_err(|e| e.code()), Err(want), "h = {h:e}");
    }
}

#[test]
fn repeated_vertex_in_a_segment_list_is_zero_length() {
    let mut pts = square(0.0, 0.0, 1.0);
    pts.insert(2, pts[1]);
    let d = Domain { loops: vec![polygon(&pts, 0.1)], ..Default::default() };
    check("repeated vertex", &d, &Options::default(), &Code("ZERO_LENGTH"));
}

#[test]
fn collapsed_loops_are_degenerate() {
    for pts in [
        vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]],
        vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [1.0, 1.0]],
        vec![[0.0, 0.0], [1.0, 0.0]],
    ] {
        let d = Domain { loops: vec![polygon(&pts, 0.1)], ..Default::default() };
        let r = mesh(&d, &Options::default());
        let code = r.as_ref().map(|m| m.node_count()).map_err(|e| e.code());
        // Back-and-forth segments overlap themselves; either reading is a correct refusal.
        assert!(matches!(code, Err("DEGENERATE_LOOP") | Err("SELF_INTERSECTION")), "{pts:?}: {code:?}");
    }
    let d = Domain::default();
    assert_eq!(
        mesh(&d, &Options::default()).map(|m| m.node_count()).map_err(|e| e.code()),
        Err("INVALID_DOMAIN")
    );
}

#[test]
fn touching_and_overlapping_curved_loops_are_self_intersection() {
    let ring = |c, r| circle(c, r, 0.05);
    let outer = polygon(&square(0.0, 0.0, 4.0), 0.2);
    // Two holes tangent at (2, 2).
    let tangent = Domain {
        loops: vec![outer.clone(), ring([1.5, 2.0], 0.5), ring([2.5, 2.0], 0.5)],
        ..Default::default()
    };
    check("tangent circles", &tangent, &Options::default(), &Code("SELF_INTERSECTION"));
    // Overlapping by 1e-3.
    let overlap = Domain {
        loops: vec![outer.clone(), ring([1.5, 2.0], 0.5), ring([2.499, 2.0], 0.5)],
        ..Default::default()
    };
    check("overlapping circles", &overlap, &Options::default(), &Code("SELF_INTERSECTION"));
    // Apart by 1e-4 of the size: legal, and must mesh.
    let close =
        Domain { loops: vec![outer, ring([1.5, 2.0], 0.5), ring([2.5004, 2.0], 0.5)], ..Default::default() };
    check("circles 4e-4 apart", &close, &Options::default(), &Valid);
}

fn circle(c: [f64; 2], r: f64, h: f64) -> Loop {
    circle_from(c, r, h, 0.0)
}

/// A circle of two half arcs, starting at angle `theta0` (radians).
fn circle_from(c: [f64; 2], r: f64, h: f64, theta0: f64) -> Loop {
    let half = |th: f64| {
        seg(
            Curve::Arc { center: c, rx: r, ry: r, phi: 0.0, theta0: th, dtheta: std::f64::consts::PI },
            2,
            h,
            h,
        )
    };
    Loop { segments: vec![half(theta0), half(theta0 + std::f64::consts::PI)] }
}

/// A touching domain must be SELF_INTERSECTION near `at`, and the same domain pulled apart by a
/// small gap a valid mesh (so the check is about contact, not closeness).
fn touching_and_apart(what: &str, touching: &Domain, at: [f64; 2], apart: &Domain) {
    match mesh(touching, &Options::default()) {
        Err(Error::SelfIntersection { at: p, .. }) => {
            assert!((p[0] - at[0]).hypot(p[1] - at[1]) < 0.1, "{what}: reported at {p:?}, touches at {at:?}")
        }
        other => panic!("{what}: expected SELF_INTERSECTION, got {:?}", other.map(|m| m.node_count())),
    }
    let m = check(&format!("{what}, pulled apart"), apart, &Options::default(), &Valid).unwrap();
    assert!((m.linear_area() - apart.area()).abs() < 0.01 * apart.area(), "{what}: area");
}

/// Finding: a circular hole tangent to a straight side at a point where no boundary node falls
/// was meshed as if it were apart (the chords are apart: the circle's chords cut inside it).
#[test]
fn regression_hole_tangent_to_a_side_between_nodes() {
    let with_hole = |cy: f64| Domain {
        loops: vec![polygon(&square(0.0, 0.0, 4.0), 0.2), circle([2.0, cy], 0.5, 0.05)],
        ..Default::default()
    };
    check("hole tangent to the outer side", &with_hole(0.5), &Options::default(), &Code("SELF_INTERSECTION"));
    touching_and_apart("hole tangent to a side", &with_hole(0.5), [2.0, 0.0], &with_hole(0.53));
}

/// An arc that dips across a straight side between two nodes of each: no chord crosses (the
/// circle's nodes sit at 22.5° + k·45°, its chord above the side), the exact curves do.
#[test]
fn arc_crossing_a_line_between_nodes_is_self_intersection() {
    let with_hole = |cy: f64| Domain {
        loops: vec![
            polygon(&square(0.0, 0.0, 4.0), 1.0),
            circle_from([1.5, cy], 0.35, 1.0, std::f64::consts::PI / 8.0),
        ],
        ..Default::default()
    };
    let b = p2mesh::discretize(
        &Domain { loops: vec![with_hole(0.34).loops[1].clone()], ..Default::default() },
        100,
    )
    .unwrap();
    assert!(b.loops[0].iter().all(|n| n.point[1] > 0.0), "the circle's nodes and chords stay above y = 0");
    touching_and_apart("arc dipping 0.01 across a side", &with_hole(0.34), [1.5, 0.0], &with_hole(0.37));
}

/// Two quadratic Béziers of one loop that touch tangentially at (2, 1), between nodes.
#[test]
fn two_beziers_touching_is_self_intersection() {
    let lens = |cy: f64| {
        Domain::from_json(&format!(r#"{{"boundary": ["M0 0 Q 2 2 4 0 L 4 3 Q 2 {cy} 0 3 Z"], "h": 0.3}}"#))
            .unwrap()
    };
    touching_and_apart("two Béziers touching", &lens(-1.0), [2.0, 1.0], &lens(-0.9));
}

/// Holes tangent to a curved outer boundary, where neither curve has a node: inside a circle
/// (whose chords cut across the hole, so the chord repair finds it), and below an arc that bulges
/// into the domain (whose chords lie outside it: only the exact curves meet).
#[test]
fn hole_tangent_to_a_curved_outer_boundary_is_self_intersection() {
    let d = |r: f64| Domain {
        loops: vec![
            circle_from([0.0, 0.0], 2.0, 0.2, 10f64.to_radians()),
            circle_from([1.0, 0.0], r, 0.1, 100f64.to_radians()),
        ],
        ..Default::default()
    };
    touching_and_apart("hole tangent inside a circle", &d(1.0), [2.0, 0.0], &d(0.96));
    // The arc from (4, 4) to (0, 4) about (2, 5.5) dips to (2, 3); the hole's top is (2, 2.5 + r).
    let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    let d = |r: f64| {
        let (x0, y0, x1, y1) = (2.0 + r * c, 2.5 + r * s, 2.0 - r * c, 2.5 - r * s);
        Domain::from_json(&format!(
            r#"{{"boundary": [{{"path": "M0 0 H4 V4 A 2.5 2.5 0 0 0 0 4 Z", "h": 0.2}},
                {{"path": "M{x0} {y0} A {r} {r} 0 1 1 {x1} {y1} A {r} {r} 0 1 1 {x0} {y0} Z", "h": 0.05}}]}}"#
        ))
        .unwrap()
    };
    assert!(
        (d(0.5).area() - (16.0 - 2.7956 - std::f64::consts::PI * 0.25)).abs() < 1e-3,
        "{}",
        d(0.5).area()
    );
    touching_and_apart("hole tangent below an inward arc", &d(0.5), [2.0, 3.0], &d(0.47));
}

/// Finding: nothing refuses coordinates below the range the error text names (1e-40): a unit
/// square scaled by 1e-80 … 1e-160 is reported as SELF_INTERSECTION, and by 1e-200 as
/// DEGENERATE_LOOP, because the exact predicates' products underflow. Either OUT_OF_RANGE or
/// (after rescaling) a valid mesh is right; a wrong code is not.
#[test]
fn regression_tiny_domain_is_out_of_range_not_self_intersection() {
    for s in [1e-80, 1e-120, 1e-200, 1e-300] {
        let d = Domain { loops: vec![polygon(&square(0.0, 0.0, s), 0.1 * s)], ..Default::default() };
        match mesh(&d, &Options::default()) {
            Ok(m) => {
                check(&format!("side {s:e}"), &d, &Options::default(), &Valid);
                m.validate().unwrap();
            }
            Err(e) => assert_eq!(e.code(), "OUT_OF_RANGE", "side {s:e}: {e}"),
        }
    }
}

#[test]
fn tiny_spacing_is_too_large_and_quick() {
    // The boundary alone would need 4e9 nodes: refused before any is placed.
    let d = Domain { loops: vec![polygon(&square(0.0, 0.0, 1.0), 1e-9)], ..Default::default() };
    check("h = 1e-9", &d, &Options::default(), &Code("TOO_LARGE"));
    // A boundary of 400 nodes, an interior of 2.3e6 nodes against a cap of 100 000: refused by
    // the estimate before the interior is filled.
    let d = Domain { loops: vec![polygon(&square(0.0, 0.0, 1.0), 1e-2)], ..Default::default() };
    let start = Instant::now();
    check("h = 1e-2, cap 1000", &d, &Options::default().with_max_nodes(1000), &Code("TOO_LARGE"));
    assert!(start.elapsed() < Duration::from_secs(5));
    // A tiny area bound with a sane h.
    let d = Domain { loops: vec![polygon(&square(0.0, 0.0, 1.0), 0.1)], ..Default::default() };
    check(
        "maxArea 1e-12",
        &d,
        &Options::default().with_max_area(Some(1e-12)).with_max_nodes(50_000),
        &Code("TOO_LARGE"),
    );
    // The node cap is honoured exactly when meshing succeeds.
    let d = Domain { loops: vec![polygon(&square(0.0, 0.0, 1.0), 0.02)], ..Default::default() };
    let m = mesh(&d, &Options::default().with_max_nodes(10_000)).unwrap();
    assert!(m.node_count() <= 10_000);
}

/// Finding: the boundary nodes are inserted one after the other along each loop, and each node
/// of a straight side lies in the circumcircles of every triangle fanned from the previous side
/// to the enclosing triangle, so building the boundary triangulation is quadratic in the number
/// of boundary nodes (measured: 400 → 15 ms, 3 200 → 0.9 s in a debug build). The pre-flight
/// estimate only runs after that, so `h = 1e-4` on a unit square (40 000 boundary nodes, 2e8
/// estimated nodes against the default cap of 1e7) takes minutes to say `TOO_LARGE`, and a
/// boundary near the cap (1e6 nodes) effectively hangs.
#[test]
fn regression_boundary_insertion_quadratic_before_estimate() {
    let d = Domain::from_json(&fixture("huge-interior-count")).unwrap();
    check("h = 1e-4 on a unit square", &d, &Options::default(), &Code("TOO_LARGE"));
    // Fuzz input `json_domain/timeout-7ae2bbce…`: 18 500 boundary nodes under a cap of 20 000;
    // the stack of the hang is open_cavity ← insert_free ← build.
    let d = Domain::from_json(r#"{"boundary": [{"points": [[924, 1], [2, 1], [0, 4], [0, 0]]}], "h": 0.1}"#)
        .unwrap();
    let start = Instant::now();
    check("long thin quadrilateral", &d, &Options::default().with_max_nodes(20_000), &Code("TOO_LARGE"));
    assert!(start.elapsed() < Duration::from_secs(2), "{:?}", start.elapsed());
}

#[test]
fn one_megabyte_path_strings() {
    // A 1 MB path of 26 000 vertices on a circle: a legal domain whose spacing (the default,
    // diagonal / 20) is far coarser than its segments; it must mesh, and quickly.
    let n = 26_000;
    let mut path = String::with_capacity(1 << 20);
    for k in 0..n {
        let th = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
        path.push_str(if k == 0 { "M" } else { "L" });
        path.push_str(&format!("{:.17} {:.17}", th.cos(), th.sin()));
    }
    path.push('Z');
    assert!(path.len() > 1_000_000, "{}", path.len());
    let d = Domain::from_value(&serde_json::json!({ "boundary": [path] })).unwrap();
    check("26 000-vertex circle", &d, &Options::default(), &Valid);

    // 1 MB of junk after a valid start: an INVALID_PATH at the first bad byte.
    let junk = format!("M 0 0 L 1 0 L 1 1 Z {}", "#".repeat(1 << 20));
    let r = Domain::from_value(&serde_json::json!({ "boundary": [junk] }));
    assert_eq!(r.as_ref().map_err(|e| e.code()).err(), Some("INVALID_PATH"));
    if let Err(Error::InvalidPath { offset, .. }) = r {
        assert_eq!(offset, 20);
    }

    // One number of a million digits.
    let long = format!("M 0 0 L 1.{}1 0 L 1 1 Z", "0".repeat(1 << 20));
    let d = Domain::from_value(&serde_json::json!({ "boundary": [long] }));
    match d {
        Ok(d) => {
            check("million-digit number", &d, &Options::default(), &Valid);
        }
        Err(e) => assert_eq!(e.code(), "INVALID_PATH", "{e}"),
    }

    // 60 000 copies of the same triangle: identical loops overlap.
    let copies = "M0 0L1 0L0 1Z".repeat(60_000);
    let start = Instant::now();
    let d = Domain::from_value(&serde_json::json!({ "boundary": [copies] }));
    let code = d.and_then(|d| mesh(&d, &Options::default())).map(|m| m.node_count()).map_err(|e| e.code());
    assert_eq!(code, Err("SELF_INTERSECTION"));
    assert!(start.elapsed() < TIME_LIMIT, "{:?}", start.elapsed());

    // 1 MB of only moves: no loop at all.
    let moves = "M 1 2 ".repeat(150_000);
    let code =
        Domain::from_value(&serde_json::json!({ "boundary": [moves] })).map(|_| ()).map_err(|e| e.code());
    assert!(matches!(code, Err("DEGENERATE_LOOP") | Err("INVALID_PATH") | Err("INVALID_DOMAIN")), "{code:?}");
}

#[test]
fn hostile_json_documents() {
    let deep = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    for (text, code) in [
        ("", "INVALID_DOMAIN"),
        ("null", "INVALID_DOMAIN"),
        ("{}", "INVALID_DOMAIN"),
        (r#"{"boundary": []}"#, "INVALID_DOMAIN"),
        (r#"{"boundary": [7]}"#, "INVALID_DOMAIN"),
        (r#"{"boundary": ["M 0 0 L 1 0 L 0 1 Z"], "hh": 1}"#, "UNKNOWN_OPTION"),
        (r#"{"boundary": ["M 0 0 L 1 0 L 0 1 Z"], "h": -1}"#, "BAD_SPACING"),
        (r#"{"boundary": ["M 0 0 L 1 0 L 0 1 Z"], "h": 1e400}"#, "INVALID_DOMAIN"),
        (r#"{"boundary": [{"points": [[0, 0], [1, 0], [0, 1e999]]}]}"#, "INVALID_DOMAIN"),
        (deep.as_str(), "INVALID_DOMAIN"),
    ] {
        let r = Domain::from_json(text).map(|_| ()).map_err(|e| e.code());
        assert_eq!(r, Err(code), "{}", &text[..text.len().min(80)]);
    }
}

/// Fuzz input `mesh_domain/crash-346a8570…` (a false alarm that fixed the harness): a triangle
/// at 1e12 with boundary smoothing on. Boundary nodes slid along its slanted sides cannot lie
/// exactly on them at that magnitude (the coordinate grid there is 1.2e-4), so the mesh area is
/// 7e-6 off 21; the check must allow the rounding (half an ulp of the largest coordinate times
/// the perimeter), and no more.
#[test]
fn regression_fuzz_far_triangle_with_boundary_smoothing() {
    let p = [[1e12 + 6.0, 1e12 + 2.0], [1e12 + 3.0, 1e12 + 8.0], [1e12, 1e12]];
    let loop_ = Loop {
        segments: (0..3)
            .map(|i| seg(Curve::Line { a: p[i], b: p[(i + 1) % 3] }, 1, 2.0, 0.0078125))
            .collect(),
    };
    let d = Domain { loops: vec![loop_], ..Default::default() };
    let options =
        Options { min_angle: 0.0, smooth: 1, smooth_boundary: true, max_nodes: 20_000, ..Options::default() };
    let m = mesh(&d, &options).unwrap();
    m.validate().unwrap();
    let perimeter = 6f64.hypot(2.0) + 3f64.hypot(6.0) + 3f64.hypot(8.0);
    let rounding = 4.0 * f64::EPSILON * (1e12 + 8.0) * perimeter;
    assert!((m.linear_area() - 21.0).abs() <= rounding, "{}", m.linear_area());
    // Without boundary smoothing the nodes are computed on the sides: the same bound holds.
    let m = mesh(&d, &Options { smooth_boundary: false, ..options }).unwrap();
    assert!((m.linear_area() - 21.0).abs() <= rounding, "{}", m.linear_area());
}

/// Fuzz input `json_domain/slow-unit-8cd29409…` (12 s under the sanitizer on a loaded machine,
/// 50 ms natively): a 5e-8 edge collinear with a side of length 0.5 and h = 0.01. It must mesh,
/// quickly, with its exact area.
#[test]
fn regression_fuzz_tiny_collinear_edge() {
    let text =
        r#"{"boundary": [{"points": [[0, 0], [1, 0], [1, 1], [0.50000005, 1], [0.50, 1]]}], "h": 0.01}"#;
    let d = Domain::from_json(text).unwrap();
    let m = check("5e-8 collinear edge", &d, &Options::default().with_max_nodes(20_000), &Valid).unwrap();
    assert!(m.node_count() > 1000);
}

/// Fuzz input `svg_path/crash-2fe1f1e8…`: the path `M 0 05 L 4 0 L 2 2 Z`, a triangle with a 5°
/// corner at (0, 5), default options. Refinement used to split the two sides at that corner
/// until nodes sat 1e-15 from it; translated back to the user's frame three such nodes rounded to
/// the same y, and the mesh had zero-area elements that `Mesh::validate` rejected. Fixed on main
/// by the concentric-shell splits (29917b4).
#[test]
fn regression_fuzz_five_degree_corner_gives_flat_elements() {
    let d = Domain::from_json(r#"{"boundary": ["M 0 05 L 4 0 L 2 2 Z"]}"#).unwrap();
    check("5° corner, defaults", &d, &Options::default(), &Valid);
    check("5° corner, minAngle 20", &d, &Options::default().with_min_angle(20.0), &Valid);
}

#[test]
fn five_degree_corner_without_refinement_meshes() {
    let d = Domain::from_json(r#"{"boundary": ["M 0 05 L 4 0 L 2 2 Z"]}"#).unwrap();
    check("5° corner, minAngle 0", &d, &Options::default().with_min_angle(0.0), &Valid);
}

/// Fuzz input `mesh_domain/crash-7d572061…`: a 0.01-wide loop (line, cubic whose last control
/// point equals its end, line) at 1e9 from the origin, spacing graded 0.016 → 6.25e-5, minAngle
/// 34. At the origin the same loop meshes, but refinement leaves edges of 8e-13 by the sharp
/// corner; at 1e9 (coordinate grid 1.2e-7) the output rounds such elements flat, and the mesh
/// is returned with an element that is not counter-clockwise. minAngle 25 meshes it.
#[test]
fn regression_fuzz_far_cusp_at_34_degrees_gives_flat_elements() {
    let o = 1e9;
    let a = [o + 0.009, o + 0.002];
    let c = [[o + 0.01, o + 0.01], [o + 0.009, o + 0.003], [o, o], [o, o]];
    let segments = vec![
        seg(Curve::Line { a, b: c[0] }, 1, 0.016, 6.25e-5),
        seg(Curve::Cubic { p: c }, 1, 0.016, 6.25e-5),
        seg(Curve::Line { a: c[3], b: a }, 1, 0.016, 6.25e-5),
    ];
    let d = Domain { loops: vec![Loop { segments }], ..Default::default() };
    for min_angle in [25.0, 34.0] {
        let options = Options { min_angle, smooth: 0, max_nodes: 20_000, ..Options::default() };
        // Refinement stops at the coordinates' precision; a mesh that would still round flat is
        // refused with PRECISION_LOSS, never returned.
        match mesh(&d, &options) {
            Ok(m) => m.validate().unwrap_or_else(|e| panic!("minAngle {min_angle}: {e}")),
            Err(e) => assert_eq!(e.code(), "PRECISION_LOSS", "minAngle {min_angle}: {e}"),
        }
    }
}

/// The work budget counts operations, so it stops at the same point every run: a budget of
/// half the work a mesh needs is WORK_BUDGET (naming the count and the limit), the exact work is
/// enough, and the default is far above it.
#[test]
fn work_budget_is_a_deterministic_typed_error() {
    let d = Domain { loops: vec![polygon(&square(0.0, 0.0, 1.0), 0.02)], ..Default::default() };
    let full = mesh(&d, &Options::default()).unwrap();
    let work = full.report.work;
    assert!(work > full.node_count() as u64, "work {work} for {} nodes", full.node_count());
    assert!(work < p2mesh::DEFAULT_MAX_WORK / 10_000);
    let exact = mesh(&d, &Options::default().with_max_work(work)).unwrap();
    assert_eq!(exact.coords, full.coords);
    for budget in [0, 10, work / 2, work - 1] {
        match mesh(&d, &Options::default().with_max_work(budget)) {
            Err(Error::WorkBudget { used, limit }) => {
                assert_eq!(limit, budget);
                assert!(used > budget && used <= work, "used {used}, budget {budget}, full {work}");
            }
            other => panic!("budget {budget}: expected WORK_BUDGET, got {:?}", other.map(|m| m.node_count())),
        }
    }
    // 6-node meshes count the curved repairs' insertions too.
    let disk = Domain::from_json(r#"{"boundary": ["M 1 0 A 1 1 0 1 1 -1 0 A 1 1 0 1 1 1 0 Z"], "h": 0.05}"#)
        .unwrap();
    let q = mesh(&disk, &Options::default().with_order(2)).unwrap();
    let err = mesh(&disk, &Options::default().with_order(2).with_max_work(q.report.work / 3)).unwrap_err();
    assert_eq!(err.code(), "WORK_BUDGET", "{err}");
}
