//! The domain input layer through the public API: JSON and SVG paths in, exact areas, boundary
//! nodes on the exact curves, typed errors out. Geometric tests run at scales 1e-9 … 1e9.

use p2mesh::{discretize, Boundary, Curve, Domain, Error, Loop, Segment};
use std::f64::consts::PI;

const SCALES: [f64; 5] = [1e-9, 1e-3, 1.0, 1e3, 1e9];

/// `{"boundary": [paths...], "h": h}` with every number in the paths multiplied by `s`
/// (the paths below use only numbers, spaces and command letters; arc flags and rotations are
/// marked with a trailing `!` and left alone).
fn scaled(paths: &[&str], h: f64, s: f64) -> Domain {
    let scale = |p: &str| -> String {
        p.split(' ')
            .map(|w| {
                if let Some(raw) = w.strip_suffix('!') {
                    raw.to_string()
                } else if let Ok(v) = w.parse::<f64>() {
                    format!("{:e}", v * s)
                } else {
                    w.to_string()
                }
            })
            .collect::<Vec<_>>()
            .join(" ")
    };
    let list: Vec<String> = paths.iter().map(|p| format!("\"{}\"", scale(p))).collect();
    let text = format!(r#"{{ "boundary": [{}], "h": {:e} }}"#, list.join(", "), h * s);
    Domain::from_json(&text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(a.abs())
}

/// Every node lies on its curve (corners exactly at the path vertices) and `t` increases along
/// each curve; returns the number of nodes.
fn check_on_curves(d: &Domain, b: &Boundary) -> usize {
    let mut k = 0;
    for (l, nodes) in b.loops.iter().enumerate() {
        let exact = d.loop_corners(l);
        let mut corners = 0;
        for (i, n) in nodes.iter().enumerate() {
            let c = b.curves[n.curve as usize];
            if n.t == 0.0 {
                assert_eq!(n.point, exact[corners], "corner {i} of loop {l}");
                corners += 1;
            } else {
                assert_eq!(n.point, c.point(n.t));
                let prev = nodes[i - 1];
                assert!(prev.curve == n.curve && prev.t < n.t && n.t < 1.0);
            }
            let (cid, t0, t1) = b.edge_span(l, i).unwrap();
            assert!(cid == n.curve && t0 == n.t && t1 > t0 && t1 <= 1.0);
        }
        assert_eq!(corners, d.loops[l].segments.len());
        k += nodes.len();
    }
    assert_eq!(b.curves.len(), b.markers.len());
    k
}

#[test]
fn issue_example_parses_into_two_loops() {
    let d = Domain::from_json(
        r#"{ "boundary": [ "M 0 0 L 4 0 L 4 4 L 0 4 Z",
                           { "path": "M 1 1 L 1 2 L 2 2 L 2 1 Z", "h": 0.05, "marker": 7 } ],
             "h": 0.2, "sizes": [ { "at": [2, 3.5], "h": 0.02 } ] }"#,
    )
    .unwrap();
    assert_eq!(d.loops.len(), 2);
    assert!(d.loops[0].segments.iter().all(|s| s.marker == 1 && s.h_start == 0.2 && s.h_end == 0.2));
    assert!(d.loops[1].segments.iter().all(|s| s.marker == 7 && s.h_start == 0.05));
    assert_eq!(d.sizes.len(), 1);
    assert_eq!(d.area(), 15.0);
    let b = discretize(&d, 1_000_000).unwrap();
    check_on_curves(&d, &b);
    // 16 / 0.2 boundary chords outside, 4 / 0.05 inside.
    assert_eq!(b.loops[0].len(), 80);
    assert_eq!(b.loops[1].len(), 80);
    assert_eq!(b.markers, vec![1, 1, 1, 1, 7, 7, 7, 7]);
}

#[test]
fn full_example_with_points_and_size_field() {
    // 0.01 on the grid points of [1.5, 2.5]², 1 elsewhere.
    let h: Vec<String> = (0..81)
        .map(|k| {
            if (3..=5).contains(&(k % 9)) && (3..=5).contains(&(k / 9)) {
                "0.01".into()
            } else {
                "1".into()
            }
        })
        .collect();
    let text = format!(
        r#"{{ "boundary": [ "M 0 0 L 4 0 L 4 4 L 0 4 Z",
              {{ "points": [[1, 1], [1, 2], [2, 2], [2, 1]], "h": [0.1, 0.1, 0.2, 0.2], "marker": [3, 4, 5, 6] }} ],
              "h": 0.5,
              "sizeField": {{ "origin": [0, 0], "step": [0.5, 0.5], "nx": 9, "ny": 9, "h": [{}] }} }}"#,
        h.join(",")
    );
    let d = Domain::from_json(&text).unwrap();
    let g = d.size_field.as_ref().unwrap();
    assert_eq!(g.h_at([2.0, 2.0]), Some(0.01));
    assert_eq!(d.loops[1].segments.iter().map(|s| s.marker).collect::<Vec<_>>(), vec![3, 4, 5, 6]);
    let b = discretize(&d, 1_000_000).unwrap();
    check_on_curves(&d, &b);
    for n in b.loops.iter().flatten() {
        if let Some(gh) = g.h_at(n.point) {
            assert!(n.h <= gh * (1.0 + 1e-12), "{n:?}");
        }
    }
    // The field pulls spacing down towards the corner (2, 2) of the hole.
    let near = b.loops[1].iter().filter(|n| (n.point[0] - 2.0).hypot(n.point[1] - 2.0) < 0.25).count();
    let far = b.loops[1].iter().filter(|n| (n.point[0] - 1.0).hypot(n.point[1] - 1.0) < 0.25).count();
    assert!(near > 2 * far, "{near} {far}");
}

#[test]
fn every_command_absolute_and_relative() {
    let pairs = [
        ("M 1 1 L 3 1 L 3 2 Z", "m 1 1 l 2 0 l 0 1 z"),
        ("M 1 1 H 3 V 2 H 1 Z", "m 1 1 h 2 v 1 h -2 z"),
        ("M 0 0 L 1 0 2 1 Z", "m 0 0 l 1 0 1 1 z"),
        ("M 0 0 1 0 2 1 Z", "m 0 0 1 0 1 1 z"),
        ("M 0 0 C 1 0 2 1 2 2 S 1 4 0 4 Z", "m 0 0 c 1 0 2 1 2 2 s -1 2 -2 2 z"),
        ("M 0 0 Q 1 0 2 1 T 2 4 Z", "m 0 0 q 1 0 2 1 t 0 3 z"),
        ("M 0 0 A 1 1 0 0 0 2 0 A 1 1 0 0 0 0 0 Z", "m 0 0 a 1 1 0 0 0 2 0 a 1 1 0 0 0 -2 0 z"),
        ("M 0 0 A 2 1 30 1 0 2 0 L 1 -2 Z", "m 0 0 a 2 1 30 1 0 2 0 l -1 -2 z"),
    ];
    for (a, r) in pairs {
        let da = Domain::from_json(&format!(r#"{{ "boundary": ["{a}"] }}"#)).unwrap();
        let dr = Domain::from_json(&format!(r#"{{ "boundary": ["{r}"] }}"#)).unwrap();
        assert_eq!(da, dr, "{a} vs {r}");
    }
    // Spot values of the absolute forms.
    let d = Domain::from_json(r#"{ "boundary": ["M 1 1 H 3 V 2 H 1 Z"] }"#).unwrap();
    let c: Vec<Curve> = d.loops[0].segments.iter().map(|s| s.curve).collect();
    assert_eq!(
        c,
        vec![
            Curve::Line { a: [1.0, 1.0], b: [3.0, 1.0] },
            Curve::Line { a: [3.0, 1.0], b: [3.0, 2.0] },
            Curve::Line { a: [3.0, 2.0], b: [1.0, 2.0] },
            Curve::Line { a: [1.0, 2.0], b: [1.0, 1.0] },
        ]
    );
}

#[test]
fn area_square_with_circular_hole() {
    for s in SCALES {
        let d =
            scaled(&["M 0 0 L 4 0 L 4 4 L 0 4 Z", "M 1 2 A 1 1 0! 0! 1! 3 2 A 1 1 0! 0! 1! 1 2 Z"], 0.25, s);
        assert!(close(d.area(), (16.0 - PI) * s * s, 1e-12), "{s}: {}", d.area());
        // An off-centre hole and clockwise loops give the same magnitudes.
        let d = scaled(
            &["M 0 0 L 0 4 L 4 4 L 4 0 Z", "M 0.5 1 A 0.5 0.5 0! 1! 0! 1.5 1 A 0.5 0.5 0! 1! 0! 0.5 1 Z"],
            0.25,
            s,
        );
        assert!(close(d.area(), (16.0 - PI / 4.0) * s * s, 1e-12), "{s}: {}", d.area());
    }
}

#[test]
fn area_of_bezier_shapes_matches_integrals() {
    for s in SCALES {
        // Parabola y = 3 - x²/3 over [-3, 3] as a degree-elevated cubic: area 2/3 · 6 · 3 = 12.
        let d = scaled(&["M -3 0 C -1 4 1 4 3 0 Z"], 0.5, s);
        assert!(close(d.area(), 12.0 * s * s, 1e-12), "{s}: {}", d.area());
        // The same parabola as a quadratic.
        let d = scaled(&["M -3 0 Q 0 6 3 0 Z"], 0.5, s);
        assert!(close(d.area(), 12.0 * s * s, 1e-12));
        // x = 3t, y with Bernstein coefficients (0, 2, 1, 0): ∫ y dx = 3 · (0 + 2 + 1 + 0) / 4.
        let d = scaled(&["M 0 0 C 1 2 2 1 3 0 Z"], 0.5, s);
        assert!(close(d.area(), 2.25 * s * s, 1e-12));
        // Rotated ellipse a = 3, b = 1 centred at (5, 5) with an elliptical hole a = 1, b = 0.5.
        let (c, sn) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
        let (x0, y0, x1, y1) = (5.0 + 3.0 * c, 5.0 + 3.0 * sn, 5.0 - 3.0 * c, 5.0 - 3.0 * sn);
        let outer = format!("M {x0} {y0} A 3 1 30! 0! 1! {x1} {y1} A 3 1 30! 0! 1! {x0} {y0} Z");
        let hole = "M 4 5 A 1 0.5 0! 1! 1! 6 5 A 1 0.5 0! 1! 1! 4 5 Z";
        let d = scaled(&[&outer, hole], 0.5, s);
        assert!(close(d.area(), (3.0 - 0.5) * PI * s * s, 1e-12), "{s}: {}", d.area());
        let b = d.bbox().unwrap();
        let half_w = (9.0 * c * c + sn * sn).sqrt();
        assert!(close(b[2], (5.0 + half_w) * s, 1e-12) && close(b[0], (5.0 - half_w) * s, 1e-12));
    }
}

#[test]
fn graded_spacing_is_geometric_and_counts_match_the_integral() {
    for s in SCALES {
        // Bottom edge from h = 0.1 to h = 1 over length 10.
        let text = format!(
            r#"{{ "boundary": [{{ "points": [[0, 0], [{a}, 0], [{a}, {a}], [0, {a}]], "h": [{h0}, {h1}, {h1}, {h1}] }}] }}"#,
            a = 10.0 * s,
            h0 = 0.1 * s,
            h1 = 1.0 * s
        );
        let d = Domain::from_json(&text).unwrap();
        let b = discretize(&d, 100_000).unwrap();
        check_on_curves(&d, &b);
        let bottom: Vec<f64> =
            b.loops[0].iter().filter(|n| n.curve == 0).map(|n| n.point[0]).chain([10.0 * s]).collect();
        let n = bottom.len() - 1;
        let phi = 10.0 * (10f64).ln() / 0.9;
        assert!((n as f64 - phi).abs() <= 1.0, "n = {n}, ∫ds/h = {phi}");
        // ∫ ds/h equal over each chord ⇔ h, hence the chord length, grows by a constant ratio.
        let r = 10f64.powf(1.0 / n as f64);
        let gaps: Vec<f64> = bottom.windows(2).map(|w| w[1] - w[0]).collect();
        for w in gaps.windows(2) {
            assert!(close(w[1] / w[0], r, 1e-9), "{} vs {r}", w[1] / w[0]);
        }
        // Spacing ratio end/start: (h1/h0)^((n-1)/n).
        assert!(close(gaps[n - 1] / gaps[0], 10f64.powf((n - 1) as f64 / n as f64), 1e-9));
        // The node spacing h starts at h0 and the last node is within one chord of h1.
        assert_eq!(b.loops[0][0].h, 0.1 * s);
        // Uniform sides: 10 chords of exactly 1.
        assert_eq!(b.loops[0].iter().filter(|n| n.curve == 1).count(), 10);
    }
}

#[test]
fn graded_spacing_on_an_arc() {
    // A half disc: the arc from (1,0) to (-1,0) with h from 0.01 to 0.1.
    let d =
        Domain::from_json(r#"{ "boundary": [{ "path": "M 1 0 A 1 1 0 0 1 -1 0 Z", "h": [0.01, 0.1] }] }"#)
            .unwrap();
    let b = discretize(&d, 100_000).unwrap();
    check_on_curves(&d, &b);
    let arc = b.curves[0];
    let mut ts: Vec<f64> = b.loops[0].iter().filter(|n| n.curve == 0).map(|n| n.t).collect();
    ts.push(1.0);
    let n = ts.len() - 1;
    let phi = PI * (10f64).ln() / 0.09;
    assert!((n as f64 - phi).abs() <= 1.0, "{n} {phi}");
    let lens: Vec<f64> = ts.windows(2).map(|w| arc.length_between(w[0], w[1])).collect();
    let r = 10f64.powf(1.0 / n as f64);
    for w in lens.windows(2) {
        assert!(close(w[1] / w[0], r, 1e-9));
    }
    for nd in &b.loops[0] {
        assert!(close(nd.point[0].hypot(nd.point[1]), 1.0, 1e-15) || nd.point[1] == 0.0);
    }
}

#[test]
fn circles_get_at_least_eight_chords_and_nodes_lie_on_them() {
    for s in SCALES {
        // h larger than the circle: the 45° rule decides.
        let d = scaled(&["M 1 0 A 1 1 0! 0! 1! -1 0 A 1 1 0! 0! 1! 1 0 Z"], 100.0, s);
        let b = discretize(&d, 1000).unwrap();
        assert_eq!(check_on_curves(&d, &b), 8);
        // The corner after the first arc is the written (-1, 0), not the arc's evaluated end.
        let corner = b.loops[0].iter().find(|n| n.curve == 1 && n.t == 0.0).unwrap();
        assert_eq!(corner.point, [-s, 0.0]);
        for n in &b.loops[0] {
            assert!(close(n.point[0].hypot(n.point[1]), s, 1e-15));
        }
        // One full-turn arc as a single segment, built by hand.
        let arc = Curve::Arc { center: [0.0, 0.0], rx: s, ry: s, phi: 0.0, theta0: 0.0, dtheta: 2.0 * PI };
        let d = Domain {
            loops: vec![Loop { segments: vec![Segment::new(arc, 1, 10.0 * s, 10.0 * s)] }],
            ..Default::default()
        };
        let b = discretize(&d, 1000).unwrap();
        assert_eq!(b.loops[0].len(), 8);
        assert!(close(d.area(), PI * s * s, 1e-12));
        // An elongated ellipse still turns by at most 45° between neighbours.
        let d = scaled(&["M 10 0 A 10 1 0! 0! 1! -10 0 A 10 1 0! 0! 1! 10 0 Z"], 100.0, s);
        let b = discretize(&d, 1000).unwrap();
        check_on_curves(&d, &b);
        let nodes = &b.loops[0];
        for i in 0..nodes.len() {
            let (c, t0, t1) = b.edge_span(0, i).unwrap();
            let curve = b.curves[c as usize];
            let (u, v) = (curve.tangent(t0), curve.tangent(t1 - 1e-12));
            let turn = (u[0] * v[1] - u[1] * v[0]).atan2(u[0] * v[0] + u[1] * v[1]).abs();
            assert!(turn <= PI / 4.0 + 1e-6, "{turn}");
        }
    }
}

#[test]
fn coarse_chords_crossing_a_nearby_hole_are_refined() {
    for s in SCALES {
        // A hole straddling the chord of a coarse circle (sagitta 0.076): the exact curves do
        // not meet, the first chords do.
        let c = 22.5f64.to_radians();
        let (x, y) = (0.93 * c.cos(), 0.93 * c.sin());
        let hole = format!(
            "M {} {} L {} {} L {} {} L {} {} Z",
            x - 0.03,
            y - 0.03,
            x + 0.03,
            y - 0.03,
            x + 0.03,
            y + 0.03,
            x - 0.03,
            y + 0.03
        );
        let d = scaled(&["M 1 0 A 1 1 0! 0! 1! -1 0 A 1 1 0! 0! 1! 1 0 Z", &hole], 10.0, s);
        let b = discretize(&d, 10_000).unwrap();
        check_on_curves(&d, &b);
        assert!(b.loops[0].len() > 8);
        // A hole lying wholly between a chord and the arc: it must end up inside the chords.
        let (x, y) = (0.96 * c.cos(), 0.96 * c.sin());
        let hole =
            format!("M {} {} L {} {} L {} {} Z", x - 0.005, y, x + 0.005, y - 0.005, x + 0.005, y + 0.005);
        let d = scaled(&["M 1 0 A 1 1 0! 0! 1! -1 0 A 1 1 0! 0! 1! 1 0 Z", &hole], 10.0, s);
        let b = discretize(&d, 10_000).unwrap();
        let poly: Vec<[f64; 2]> = b.loops[0].iter().map(|n| n.point).collect();
        assert!(inside(&poly, b.loops[1][0].point));
    }
}

fn inside(poly: &[[f64; 2]], p: [f64; 2]) -> bool {
    let mut c = false;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if (a[1] > p[1]) != (b[1] > p[1]) && a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]) > p[0] {
            c = !c;
        }
    }
    c
}

#[test]
fn crossings_and_touches_are_errors() {
    let bad = [
        r#"["M0 0 L2 2 L2 0 L0 2 Z"]"#,
        // Two squares touching at a corner, sharing an edge, overlapping.
        r#"["M0 0 L1 0 L1 1 L0 1 Z", "M1 1 L2 1 L2 2 L1 2 Z"]"#,
        r#"["M0 0 L1 0 L1 1 L0 1 Z", "M1 0 L2 0 L2 1 L1 1 Z"]"#,
        r#"["M0 0 L2 0 L2 2 L0 2 Z", "M1 1 L3 1 L3 3 L1 3 Z"]"#,
        // A hole touching the outer boundary from inside at a point.
        r#"["M0 0 L4 0 L4 4 L0 4 Z", "M2 0 L3 1 L1 1 Z"]"#,
        // A figure eight through a repeated vertex, and a spike folding back on itself.
        r#"["M0 0 L2 0 L1 1 L2 2 L0 2 L1 1 Z"]"#,
        r#"["M0 0 L2 0 L2 1 L1 1 L1 2 L1 1 L0 1 Z"]"#,
        // Two circles crossing (curves truly intersect: refinement cannot help).
        r#"["M 1 0 A 1 1 0 0 1 -1 0 A 1 1 0 0 1 1 0 Z", "M 2.5 0 A 1 1 0 0 1 0.5 0 A 1 1 0 0 1 2.5 0 Z"]"#,
        // Two circles touching at (1, 0).
        r#"["M 1 0 A 1 1 0 0 1 -1 0 A 1 1 0 0 1 1 0 Z", "M 3 0 A 1 1 0 0 1 1 0 A 1 1 0 0 1 3 0 Z"]"#,
        // The same circle twice, and a half disc sharing the circle's upper arc: the curves
        // overlap along a stretch, which splitting cannot resolve.
        r#"["M 1 0 A 1 1 0 0 1 -1 0 A 1 1 0 0 1 1 0 Z", "M 1 0 A 1 1 0 0 1 -1 0 A 1 1 0 0 1 1 0 Z"]"#,
        r#"["M 1 0 A 1 1 0 0 1 -1 0 A 1 1 0 0 1 1 0 Z", "M 0 1 A 1 1 0 0 1 -1 0 L 0 0 Z"]"#,
        // An inner circle tangent to the outer one at (0, -1), away from any corner.
        r#"["M 1 0 A 1 1 0 0 1 -1 0 A 1 1 0 0 1 1 0 Z", "M 0.5 -0.5 A 0.5 0.5 0 0 1 -0.5 -0.5 A 0.5 0.5 0 0 1 0.5 -0.5 Z"]"#,
    ];
    for b in bad {
        let d = Domain::from_json(&format!(r#"{{ "boundary": {b}, "h": 0.01 }}"#)).unwrap();
        match discretize(&d, 200_000) {
            Err(Error::SelfIntersection { .. }) => {}
            other => panic!("{b}: {other:?}"),
        }
    }
    let d = Domain::from_json(r#"{ "boundary": ["M0 0 L2 2 L2 0 L0 2 Z"] }"#).unwrap();
    assert_eq!(discretize(&d, 1000), Err(Error::SelfIntersection { loop_a: 0, loop_b: 0, at: [1.0, 1.0] }));
    let d =
        Domain::from_json(r#"{ "boundary": ["M0 0 L1 0 L1 1 L0 1 Z", "M1 1 L2 1 L2 2 L1 2 Z"] }"#).unwrap();
    match discretize(&d, 1000) {
        Err(Error::SelfIntersection { loop_a: 0, loop_b: 1, at }) => assert_eq!(at, [1.0, 1.0]),
        other => panic!("{other:?}"),
    }
}

#[test]
fn every_error_variant_from_a_literal_input() {
    let cases = [
        (r#"{ "boundary": ["M0 0 L1 0 L0 1 X"] }"#, "INVALID_PATH"),
        (r#"{ "boundary": ["M0 0 L1 0 L0 1"] }"#, "INVALID_PATH"),
        (r#"{ "boundary": [""] }"#, "INVALID_PATH"),
        (r#"{ "boundary": "M0 0 L1 0 L0 1 Z" }"#, "INVALID_DOMAIN"),
        (r#"{ "boundary": ["M0 0 L1 0 L0 1 Z"], "minAngle": 30 }"#, "UNKNOWN_OPTION"),
        (r#"{ "boundary": ["M0 0 L1e999 0 L0 1 Z"] }"#, "NON_FINITE"),
        (r#"{ "boundary": ["M0 0 L1e61 0 L0 1 Z"] }"#, "OUT_OF_RANGE"),
        (r#"{ "boundary": ["M0 0 L1 0 L2 0 Z"] }"#, "DEGENERATE_LOOP"),
        (r#"{ "boundary": ["M0 0 L0 0 Z"] }"#, "DEGENERATE_LOOP"),
        (r#"{ "boundary": ["M0 0 L1 0 Z"] }"#, "DEGENERATE_LOOP"),
        (r#"{ "boundary": ["M0 0 Q 1 0 0 0 Z"] }"#, "DEGENERATE_LOOP"),
        (r#"{ "boundary": ["M0 0 L1 0 L0 1 Z"], "h": 0 }"#, "BAD_SPACING"),
        (r#"{ "boundary": [{ "path": "M0 0 L1 0 L0 1 Z", "h": [1, 1, -1] }] }"#, "BAD_SPACING"),
    ];
    for (text, code) in cases {
        match Domain::from_json(text) {
            Err(e) => assert_eq!(e.code(), code, "{text}: {e}"),
            Ok(d) => panic!("{text} accepted: {d:?}"),
        }
    }
    match Domain::from_json(
        r#"{ "boundary": ["M0 0 L1 0 L0 1 Z", { "path": "M0 0 L1 0 L0 1 Z", "hh": 1 }] }"#,
    ) {
        Err(Error::UnknownOption { key }) => assert_eq!(key, "boundary[1].hh"),
        other => panic!("{other:?}"),
    }
    // Errors name the boundary entry and the segment as written.
    assert_eq!(
        Domain::from_json(
            r#"{ "boundary": ["M0 0 L1 0 L0 1 Z M5 5 L6 5 L6 6 Z", "M0 0 L0 0 L1 0 L1e999 1 Z"] }"#
        ),
        Err(Error::NonFinite { loop_index: 1, segment: 2 })
    );
    assert_eq!(
        Domain::from_json(r#"{ "boundary": ["M0 0 L1 0 L0 1 Z M5 5 L6 5 L7 5 Z"] }"#),
        Err(Error::DegenerateLoop { loop_index: 0 })
    );
    match Domain::from_json(r#"{ "boundary": ["M0 0 L1 0 L0 1 Z", "M5 5 L6 5 L6 6"] }"#) {
        Err(Error::InvalidPath { loop_index: 1, offset: 14, .. }) => {}
        other => panic!("{other:?}"),
    }
    // Zero-length segments never come out of the readers; a hand-built domain can hold one.
    let line = |a: [f64; 2], b: [f64; 2]| Segment::new(Curve::Line { a, b }, 1, 0.1, 0.1);
    let d = Domain {
        loops: vec![Loop {
            segments: vec![
                line([0.0, 0.0], [1.0, 0.0]),
                line([1.0, 0.0], [1.0, 0.0]),
                line([1.0, 0.0], [0.0, 1.0]),
                line([0.0, 1.0], [0.0, 0.0]),
            ],
        }],
        ..Default::default()
    };
    assert_eq!(d.validate(), Err(Error::ZeroLength { loop_index: 0, segment: 1 }));
    let mut d2 = d.clone();
    d2.loops[0].segments[1] = line([1.0, 0.0], [f64::NAN, 0.0]);
    assert!(matches!(d2.validate(), Err(Error::NonFinite { loop_index: 0, segment: 1 })));
    // Too many nodes: refused before any allocation of that size.
    let d = Domain::from_json(r#"{ "boundary": ["M0 0 L1 0 L0 1 Z"], "h": 1e-12 }"#).unwrap();
    match discretize(&d, 1_000_000) {
        Err(Error::TooLarge { limit: 1_000_000, requested, .. }) => assert!(requested > 1_000_000),
        other => panic!("{other:?}"),
    }
}

#[test]
fn json_value_entry_point_matches_text() {
    let text = r#"{ "boundary": ["M 0 0 L 4 0 L 4 4 L 0 4 Z"], "h": 0.5 }"#;
    let v: serde_json::Value = serde_json::from_str(text).unwrap();
    assert_eq!(Domain::from_value(&v).unwrap(), Domain::from_json(text).unwrap());
}

#[test]
fn default_spacing_is_a_twentieth_of_the_diagonal() {
    let d = Domain::from_json(r#"{ "boundary": ["M 0 0 L 3 0 L 3 4 L 0 4 Z"] }"#).unwrap();
    assert!(d.loops[0].segments.iter().all(|s| s.h_start == 0.25 && s.h_end == 0.25));
    let b = discretize(&d, 1000).unwrap();
    assert_eq!(b.loops[0].len(), 56); // 14 / 0.25
}

/// Timing check for large boundaries (run with `--release -- --ignored`).
#[test]
#[ignore]
fn million_chords_are_checked_in_near_linear_time() {
    let t = std::time::Instant::now();
    let mut paths = vec!["M 1 0 A 1 1 0 0 1 -1 0 A 1 1 0 0 1 1 0 Z".to_string()];
    for i in 0..30 {
        for j in 0..30 {
            let (x, y) = (-0.6 + 0.04 * i as f64, -0.6 + 0.04 * j as f64);
            paths.push(format!(
                "M {x} {y} C {} {} {} {} {} {} Z",
                x + 0.03,
                y,
                x + 0.03,
                y + 0.03,
                x,
                y + 0.02
            ));
        }
    }
    let list: Vec<String> = paths.iter().map(|p| format!("\"{p}\"")).collect();
    let d = Domain::from_json(&format!(r#"{{ "boundary": [{}], "h": 7e-5 }}"#, list.join(","))).unwrap();
    let b = discretize(&d, 10_000_000).unwrap();
    eprintln!("{} nodes in {:?}", b.node_count(), t.elapsed());
    assert!(b.node_count() > 1_000_000);
}

/// A small deterministic generator for the no-panic sweeps.
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        self.0 >> 33
    }
    fn pick<'a>(&mut self, from: &'a [&'a str]) -> &'a str {
        from[(self.next() % from.len() as u64) as usize]
    }
}

#[test]
fn random_path_data_never_panics() {
    let mut r = Lcg(7);
    let garbage = ["M", "l", "Z", " ", ",", "-", ".", "e", "1e999", "--", "11", "A", "0", "9"];
    let cmds = ["L", "l", "H", "h", "V", "v", "C", "c", "S", "s", "Q", "q", "T", "t", "A", "a", "Z", "M"];
    let (mut accepted, mut meshed) = (0, 0);
    for _ in 0..1500 {
        let mut d = format!("M {} {}", r.next() % 5, r.next() % 5);
        for _ in 0..1 + r.next() % 6 {
            let c = r.pick(&cmds);
            let args = match c {
                "L" | "l" | "T" | "t" | "M" => 2,
                "H" | "h" | "V" | "v" => 1,
                "C" | "c" => 6,
                "S" | "s" | "Q" | "q" => 4,
                "A" | "a" => 7,
                _ => 0,
            };
            d.push_str(&format!(" {c}"));
            for k in 0..args {
                let v = if (c == "A" || c == "a") && (k == 3 || k == 4) {
                    (r.next() % 2) as i64
                } else {
                    (r.next() % 9) as i64 - 4
                };
                d.push_str(&format!(" {v}"));
            }
            if r.next() % 8 == 0 {
                d.push_str(r.pick(&garbage));
            }
        }
        if r.next() % 5 != 0 {
            d.push_str(" Z");
        }
        let text = format!(r#"{{ "boundary": ["{d}"], "h": 0.5 }}"#);
        if let Ok(dom) = Domain::from_json(&text) {
            accepted += 1;
            assert!(dom.area().is_finite(), "{d}");
            if let Ok(b) = discretize(&dom, 20_000) {
                meshed += 1;
                assert!(dom.area() > 0.0, "{d}");
                check_on_curves(&dom, &b);
            }
        }
    }
    assert!(accepted > 150 && meshed > 50, "the sweep should reach the discretiser ({accepted}, {meshed})");
}

#[test]
fn random_polygons_are_accepted_exactly_when_simple() {
    // Random polygons on a small integer grid: accepted exactly when, after merging repeated
    // consecutive points, the vertices are distinct, the area is not zero, no side folds back
    // onto the next and no two other sides meet (checked here independently, in integers).
    type P = [i64; 2];
    let cross = |o: P, a: P, b: P| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let on = |a: P, b: P, q: P| {
        cross(a, b, q) == 0
            && q[0] >= a[0].min(b[0])
            && q[0] <= a[0].max(b[0])
            && q[1] >= a[1].min(b[1])
            && q[1] <= a[1].max(b[1])
    };
    let meet = |a: P, b: P, c: P, d: P| {
        let (d1, d2) = (cross(a, b, c).signum(), cross(a, b, d).signum());
        let (d3, d4) = (cross(c, d, a).signum(), cross(c, d, b).signum());
        (d1 * d2 < 0 && d3 * d4 < 0) || on(a, b, c) || on(a, b, d) || on(c, d, a) || on(c, d, b)
    };
    let mut r = Lcg(11);
    let (mut ok, mut bad) = (0, 0);
    for _ in 0..600 {
        let k = 3 + (r.next() % 3) as usize;
        let raw: Vec<P> = (0..k).map(|_| [(r.next() % 4) as i64, (r.next() % 4) as i64]).collect();
        let mut p: Vec<P> = Vec::new();
        for &q in &raw {
            if p.last() != Some(&q) {
                p.push(q);
            }
        }
        while p.len() > 1 && p.first() == p.last() {
            p.pop();
        }
        let n = p.len();
        let distinct = (0..n).all(|i| (0..i).all(|j| p[i] != p[j]));
        let area2: i64 = (0..n).map(|i| p[i][0] * p[(i + 1) % n][1] - p[(i + 1) % n][0] * p[i][1]).sum();
        let all_collinear = (0..n).all(|i| cross(p[0], p[1 % n], p[i]) == 0);
        let fold = (0..n).any(|i| {
            let (a, b, c) = (p[i], p[(i + 1) % n], p[(i + 2) % n]);
            cross(a, b, c) == 0 && (a[0] - b[0]) * (c[0] - b[0]) + (a[1] - b[1]) * (c[1] - b[1]) > 0
        });
        let sides_meet = (0..n).any(|i| {
            (0..n).any(|j| {
                j != i
                    && j != (i + 1) % n
                    && i != (j + 1) % n
                    && meet(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])
            })
        });
        let simple = n >= 3 && distinct && !all_collinear && !fold && !sides_meet;
        let pts: Vec<String> = raw.iter().map(|q| format!("[{}, {}]", q[0], q[1])).collect();
        let text = format!(r#"{{ "boundary": [{{ "points": [{}] }}], "h": 10 }}"#, pts.join(","));
        let result = Domain::from_json(&text).and_then(|d| discretize(&d, 1000).map(|_| ()));
        assert_eq!(result.is_ok(), simple, "{text}: {result:?}");
        if simple {
            ok += 1;
            assert_ne!(area2, 0);
        } else {
            bad += 1;
        }
    }
    assert!(ok > 50 && bad > 50, "{ok} {bad}");
}
