//! Structured test meshes built independently of the mesher: a polar disk with exact arc spans,
//! rectangles and an equilateral triangle, plus node renumbering.
#![allow(clippy::needless_range_loop)]
#![allow(dead_code)]

use p2mesh::{Curve, CurveSpan, Mesh, NONE};
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// Builds a 3-node mesh from CCW triangles: neighbours from matching sides, boundary edges in
/// element scan order with marker 1, `span(a, b)` for their spans (all or none).
pub fn assemble(
    coords: Vec<f64>,
    tris: Vec<[u32; 3]>,
    curves: Vec<Curve>,
    span: &dyn Fn(u32, u32) -> Option<CurveSpan>,
) -> Mesh {
    let mut side: BTreeMap<(u32, u32), (usize, usize)> = BTreeMap::new();
    for (e, t) in tris.iter().enumerate() {
        for i in 0..3 {
            side.insert((t[i], t[(i + 1) % 3]), (e, i));
        }
    }
    let mut neighbors = vec![NONE; 3 * tris.len()];
    let mut boundary_edges = Vec::new();
    let mut boundary_spans = Vec::new();
    let n = coords.len() / 2;
    let mut node_markers = vec![0; n];
    for (e, t) in tris.iter().enumerate() {
        for i in 0..3 {
            let (a, b) = (t[i], t[(i + 1) % 3]);
            match side.get(&(b, a)) {
                Some(&(f, _)) => neighbors[3 * e + i] = f as u32,
                None => {
                    boundary_edges.extend_from_slice(&[a, b]);
                    node_markers[a as usize] = 1;
                    node_markers[b as usize] = 1;
                    if let Some(s) = span(a, b) {
                        boundary_spans.push(s);
                    }
                }
            }
        }
    }
    let nb = boundary_edges.len() / 2;
    assert!(boundary_spans.is_empty() || boundary_spans.len() == nb);
    let mesh = Mesh {
        coords,
        order: 1,
        elements: tris.iter().flatten().copied().collect(),
        neighbors,
        node_markers,
        boundary_edges,
        boundary_markers: vec![1; nb],
        boundary_spans,
        curves,
        ..Default::default()
    };
    mesh.validate().expect("test mesh is valid");
    mesh
}

/// Unit disk, `n` rings of 6k nodes (h ≈ 1/n). With `exact`, the boundary edges carry spans on
/// the unit circle (one arc, t = angle / 2π); without, the mesh has no curves (imported-style).
pub fn disk(n: u32, exact: bool) -> Mesh {
    let ring_start = |k: u32| if k == 0 { 0 } else { 1 + 3 * k * (k - 1) };
    let mut coords = vec![0.0, 0.0];
    for k in 1..=n {
        let m = 6 * k;
        for j in 0..m {
            let a = 2.0 * PI * j as f64 / m as f64;
            let r = k as f64 / n as f64;
            coords.extend_from_slice(&[r * a.cos(), r * a.sin()]);
        }
    }
    let mut tris = Vec::new();
    for j in 0..6 {
        tris.push([0, 1 + j, 1 + (j + 1) % 6]);
    }
    for k in 2..=n {
        let (mi, mo) = (6 * (k - 1), 6 * k);
        let (si, so) = (ring_start(k - 1), ring_start(k));
        let (mut i, mut o) = (0u32, 0u32);
        while i < mi || o < mo {
            if o < mo && (i == mi || (o + 1) * mi <= (i + 1) * mo) {
                tris.push([si + i % mi, so + o, so + (o + 1) % mo]);
                o += 1;
            } else {
                tris.push([si + i, so + o % mo, si + (i + 1) % mi]);
                i += 1;
            }
        }
    }
    let so = ring_start(n);
    let mo = 6 * n;
    let curves = if exact {
        vec![Curve::Arc { center: [0.0, 0.0], rx: 1.0, ry: 1.0, phi: 0.0, theta0: 0.0, dtheta: 2.0 * PI }]
    } else {
        vec![]
    };
    let span = move |a: u32, b: u32| {
        exact.then(|| {
            let (ja, jb) = (a - so, b - so);
            assert_eq!(jb, (ja + 1) % mo);
            CurveSpan { curve: 0, t0: ja as f64 / mo as f64, t1: (ja + 1) as f64 / mo as f64 }
        })
    };
    assemble(coords, tris, curves, &span)
}

/// Rectangle [0, w] × [0, h] with nx × ny cells, each cut by alternating diagonals. With `lines`,
/// the four sides are `Curve::Line`s with spans.
pub fn rectangle(w: f64, h: f64, nx: u32, ny: u32, lines: bool) -> Mesh {
    let id = |i: u32, j: u32| j * (nx + 1) + i;
    let mut coords = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            coords.extend_from_slice(&[w * i as f64 / nx as f64, h * j as f64 / ny as f64]);
        }
    }
    let mut tris = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            if (i + j) % 2 == 0 {
                tris.push([a, b, c]);
                tris.push([a, c, d]);
            } else {
                tris.push([a, b, d]);
                tris.push([b, c, d]);
            }
        }
    }
    let corners = [[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]];
    let curves: Vec<Curve> = if lines {
        (0..4).map(|s| Curve::Line { a: corners[s], b: corners[(s + 1) % 4] }).collect()
    } else {
        vec![]
    };
    let span = move |a: u32, b: u32| {
        lines.then(|| {
            let (ia, ja, ib, jb) = (a % (nx + 1), a / (nx + 1), b % (nx + 1), b / (nx + 1));
            let (nxf, nyf) = (nx as f64, ny as f64);
            if ja == 0 && jb == 0 {
                CurveSpan { curve: 0, t0: ia as f64 / nxf, t1: ib as f64 / nxf }
            } else if ia == nx && ib == nx {
                CurveSpan { curve: 1, t0: ja as f64 / nyf, t1: jb as f64 / nyf }
            } else if ja == ny && jb == ny {
                CurveSpan { curve: 2, t0: 1.0 - ia as f64 / nxf, t1: 1.0 - ib as f64 / nxf }
            } else {
                CurveSpan { curve: 3, t0: 1.0 - ja as f64 / nyf, t1: 1.0 - jb as f64 / nyf }
            }
        })
    };
    assemble(coords, tris, curves, &span)
}

/// Equilateral triangle of side `s` on the x axis, cut into n² equilateral triangles.
pub fn triangle(s: f64, n: u32) -> Mesh {
    let row_start = |j: u32| (0..j).map(|r| n + 1 - r).sum::<u32>();
    let id = |i: u32, j: u32| row_start(j) + i;
    let mut coords = Vec::new();
    for j in 0..=n {
        for i in 0..=(n - j) {
            let x = s * (i as f64 + 0.5 * j as f64) / n as f64;
            let y = s * j as f64 * 3f64.sqrt() / 2.0 / n as f64;
            coords.extend_from_slice(&[x, y]);
        }
    }
    let mut tris = Vec::new();
    for j in 0..n {
        for i in 0..(n - j) {
            tris.push([id(i, j), id(i + 1, j), id(i, j + 1)]);
            if i + 1 < n - j {
                tris.push([id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
    }
    assemble(coords, tris, vec![], &|_, _| None)
}

/// The mesh with node `v` renamed `new_id[v]` (a permutation).
pub fn renumber(mesh: &Mesh, new_id: &[u32]) -> Mesh {
    let n = mesh.node_count();
    assert_eq!(new_id.len(), n);
    let mut coords = vec![0.0; 2 * n];
    let mut node_markers = vec![0; n];
    for v in 0..n {
        let w = new_id[v] as usize;
        coords[2 * w] = mesh.coords[2 * v];
        coords[2 * w + 1] = mesh.coords[2 * v + 1];
        node_markers[w] = mesh.node_markers[v];
    }
    let map = |ids: &[u32]| ids.iter().map(|&v| new_id[v as usize]).collect::<Vec<u32>>();
    let out = Mesh {
        coords,
        node_markers,
        elements: map(&mesh.elements),
        boundary_edges: map(&mesh.boundary_edges),
        ..mesh.clone()
    };
    out.validate().expect("renumbered mesh is valid");
    out
}

/// A good order for the profile: nodes sorted by x, then y (a sweep across the domain).
pub fn sweep_order(mesh: &Mesh) -> Vec<u32> {
    let n = mesh.node_count();
    let mut by: Vec<usize> = (0..n).collect();
    by.sort_by(|&a, &b| {
        let (pa, pb) = (mesh.point(a as u32), mesh.point(b as u32));
        pa[0].total_cmp(&pb[0]).then(pa[1].total_cmp(&pb[1]))
    });
    let mut new_id = vec![0u32; n];
    for (k, &v) in by.iter().enumerate() {
        new_id[v] = k as u32;
    }
    new_id
}

/// Least-squares slope of log(err) against log(h).
pub fn slope(h: &[f64], err: &[f64]) -> f64 {
    let x: Vec<f64> = h.iter().map(|v| v.ln()).collect();
    let y: Vec<f64> = err.iter().map(|v| v.ln()).collect();
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}
