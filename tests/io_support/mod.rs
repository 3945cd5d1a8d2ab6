//! Hand-built test meshes for the io tests (the mesher is not needed): a structured,
//! slightly perturbed triangulated rectangle, and its 6-node version with mid-side nodes.
#![allow(dead_code)]

use p2mesh::{Mesh, NONE};
use std::collections::BTreeMap;

/// `nx × ny` cells over [-1.1, 2.6] × [0.3, 2.3], interior nodes perturbed so coordinates are
/// not round decimals; cells split along alternating diagonals. Boundary markers: bottom, right,
/// top, left = `markers[0..4]`; each boundary node takes the marker of the edge starting there.
pub fn square(nx: u32, ny: u32, markers: [i32; 4]) -> Mesh {
    let id = |i: u32, j: u32| j * (nx + 1) + i;
    let mut coords = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            let mut x = -1.1 + 3.7 * i as f64 / nx as f64;
            let mut y = 0.3 + 2.0 * j as f64 / ny as f64;
            if i > 0 && i < nx && j > 0 && j < ny {
                x += 0.15 * (3.7 / nx as f64) * ((i * 7 + j * 3) as f64).sin();
                y += 0.15 * (2.0 / ny as f64) * ((i * 5 + j * 11) as f64).cos();
            }
            coords.extend_from_slice(&[x, y]);
        }
    }
    let mut elements = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            if (i + j) % 2 == 0 {
                elements.extend_from_slice(&[a, b, c, a, c, d]);
            } else {
                elements.extend_from_slice(&[a, b, d, b, c, d]);
            }
        }
    }
    let mut boundary = Vec::new();
    let mut bmarkers = Vec::new();
    for i in 0..nx {
        boundary.extend_from_slice(&[id(i, 0), id(i + 1, 0)]);
        bmarkers.push(markers[0]);
    }
    for j in 0..ny {
        boundary.extend_from_slice(&[id(nx, j), id(nx, j + 1)]);
        bmarkers.push(markers[1]);
    }
    for i in (0..nx).rev() {
        boundary.extend_from_slice(&[id(i + 1, ny), id(i, ny)]);
        bmarkers.push(markers[2]);
    }
    for j in (0..ny).rev() {
        boundary.extend_from_slice(&[id(0, j + 1), id(0, j)]);
        bmarkers.push(markers[3]);
    }
    let n = coords.len() / 2;
    let mut node_markers = vec![0; n];
    for (c, &m) in boundary.chunks(2).zip(&bmarkers) {
        node_markers[c[0] as usize] = m;
    }
    let mut mesh = Mesh {
        coords,
        order: 1,
        neighbors: neighbors(&elements, 3),
        elements,
        node_markers,
        boundary_edges: boundary,
        boundary_markers: bmarkers,
        ..Mesh::default()
    };
    mesh.report.refinement_complete = true;
    mesh.validate().expect("hand-built square is valid");
    mesh
}

/// Neighbours by brute force over directed sides.
pub fn neighbors(elements: &[u32], k: usize) -> Vec<u32> {
    let mut side_of: BTreeMap<(u32, u32), u32> = BTreeMap::new();
    for (e, v) in elements.chunks(k).enumerate() {
        for i in 0..3 {
            side_of.insert((v[i], v[(i + 1) % 3]), e as u32);
        }
    }
    let mut nb = Vec::new();
    for v in elements.chunks(k) {
        for i in 0..3 {
            nb.push(side_of.get(&(v[(i + 1) % 3], v[i])).copied().unwrap_or(NONE));
        }
    }
    nb
}

/// The 6-node version of a 3-node mesh: one new node at the midpoint of every side (numbered
/// after the corners, in order of first appearance), boundary edges `[a, b, mid]`.
pub fn quadratic(m: &Mesh) -> Mesh {
    let mut coords = m.coords.clone();
    let mut node_markers = m.node_markers.clone();
    let mut mid_of: BTreeMap<(u32, u32), u32> = BTreeMap::new();
    let mut elements = Vec::new();
    for v in m.elements.chunks(3) {
        let mut mids = [0; 3];
        for i in 0..3 {
            let (a, b) = (v[i], v[(i + 1) % 3]);
            let key = (a.min(b), a.max(b));
            mids[i] = *mid_of.entry(key).or_insert_with(|| {
                let (pa, pb) = (m.point(a), m.point(b));
                coords.extend_from_slice(&[0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1])]);
                node_markers.push(0);
                (coords.len() / 2 - 1) as u32
            });
        }
        elements.extend_from_slice(&[v[0], v[1], v[2], mids[0], mids[1], mids[2]]);
    }
    let mut boundary = Vec::new();
    for (c, &mk) in m.boundary_edges.chunks(2).zip(&m.boundary_markers) {
        let mid = mid_of[&(c[0].min(c[1]), c[0].max(c[1]))];
        node_markers[mid as usize] = mk;
        boundary.extend_from_slice(&[c[0], c[1], mid]);
    }
    let q = Mesh {
        coords,
        order: 2,
        neighbors: m.neighbors.clone(),
        elements,
        node_markers,
        boundary_edges: boundary,
        boundary_markers: m.boundary_markers.clone(),
        ..Mesh::default()
    };
    q.validate().expect("hand-built 6-node mesh is valid");
    q
}

/// The two test meshes every io test uses.
pub fn meshes() -> Vec<(&'static str, Mesh)> {
    let m = square(5, 4, [1, -2, 0, 7]);
    let q = quadratic(&square(3, 3, [3, 1, 4, 1]));
    vec![("3-node", m), ("6-node", q)]
}

/// The imported part of a mesh (what a file can carry), for comparisons.
pub fn assert_same_mesh(a: &Mesh, b: &Mesh, what: &str) {
    let bits = |m: &Mesh| m.coords.iter().map(|c| c.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(a), bits(b), "{what}: coords differ");
    assert_eq!(a.order, b.order, "{what}: order");
    assert_eq!(a.elements, b.elements, "{what}: elements");
    assert_eq!(a.neighbors, b.neighbors, "{what}: neighbors");
    assert_eq!(a.node_markers, b.node_markers, "{what}: node markers");
    assert_eq!(a.boundary_edges, b.boundary_edges, "{what}: boundary edges");
    assert_eq!(a.boundary_markers, b.boundary_markers, "{what}: boundary markers");
}
