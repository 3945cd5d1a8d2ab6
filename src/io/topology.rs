//! Builds a full [`Mesh`] from imported nodes and elements: orientation fixed to counter-clockwise,
//! neighbours, boundary edges (sides without neighbour) with markers, node markers.

use crate::error::{Error, Result};
use crate::geometry::{orient, Orientation};
use crate::mesh::{Mesh, NONE};
use crate::sort::{pair_key, sort_keyed};

/// Imported element data. `lines[e]` is the file line of element `e`, for error messages.
pub(crate) struct Imported {
    pub coords: Vec<f64>,
    pub order: u8,
    pub elements: Vec<u32>,
    pub lines: Vec<usize>,
    /// Marked edges `(a, b, marker)` (corner ids, either direction) in priority order: the first
    /// one on a boundary side gives its marker; edges that are not boundary sides are ignored.
    pub marked_edges: Vec<(u32, u32, i32)>,
}

/// The marker of boundary sides that no marked edge covers.
pub(crate) const DEFAULT_MARKER: i32 = 1;

fn bad(line: usize, message: String) -> Error {
    Error::InvalidMesh { line, message }
}

/// Orients, connects and marks `im` into a mesh that passes [`Mesh::validate`].
pub(crate) fn assemble(im: Imported) -> Result<Mesh> {
    let Imported { coords, order, mut elements, lines, marked_edges } = im;
    let k = if order == 2 { 6 } else { 3 };
    let n = coords.len() / 2;
    let ne = elements.len() / k;
    let line_of = |e: usize| lines.get(e).copied().unwrap_or(0);
    let pt = |i: u32| [coords[2 * i as usize], coords[2 * i as usize + 1]];
    if elements.iter().any(|&v| v as usize >= n) {
        return Err(Error::Internal { message: "imported element refers to a missing node".into() });
    }
    // Orientation.
    for e in 0..ne {
        let v = &mut elements[k * e..k * e + k];
        let distinct = |v: &[u32]| (0..v.len()).all(|i| (i + 1..v.len()).all(|j| v[i] != v[j]));
        if !distinct(v) {
            return Err(bad(line_of(e), "the triangle repeats a node".to_string()));
        }
        match orient(pt(v[0]), pt(v[1]), pt(v[2])) {
            Orientation::Ccw => {}
            Orientation::Cw => {
                v.swap(1, 2);
                if k == 6 {
                    v.swap(3, 5);
                }
            }
            Orientation::Collinear => {
                return Err(bad(line_of(e), "the triangle has collinear corners (zero area)".to_string()))
            }
        }
    }
    // Neighbours from sorted undirected sides: (pair_key(min, max), 3 e + i), as the shared sort
    // takes them (3 ne fits in u32, checked here).
    let too_many_sides =
        || Error::TooLarge { requested: 3 * ne as u64, limit: u32::MAX as u64, what: "element sides" };
    if 3 * ne as u64 > u32::MAX as u64 {
        return Err(too_many_sides());
    }
    let mut sides: Vec<(u64, u32)> = Vec::new();
    sides.try_reserve_exact(3 * ne).map_err(|_| too_many_sides())?;
    for e in 0..ne {
        let v = &elements[k * e..k * e + 3];
        for i in 0..3 {
            let (a, b) = (v[i], v[(i + 1) % 3]);
            sides.push((pair_key(a.min(b), a.max(b)), (3 * e + i) as u32));
        }
    }
    sort_keyed(&mut sides);
    let side = |s: usize| (sides[s].1 / 3, (sides[s].1 % 3) as u8);
    let mut neighbors = vec![NONE; 3 * ne];
    let mut open: Vec<(u32, u8)> = Vec::new();
    let mut s = 0;
    while s < sides.len() {
        let mut t = s + 1;
        while t < sides.len() && sides[t].0 == sides[s].0 {
            t += 1;
        }
        let (e, i) = side(s);
        match t - s {
            1 => open.push((e, i)),
            2 => {
                let (f, j) = side(s + 1);
                let (ve, vf) = (&elements[k * e as usize..][..k], &elements[k * f as usize..][..k]);
                if ve[i as usize] == vf[j as usize] {
                    return Err(bad(
                        line_of(f as usize),
                        format!(
                            "this triangle overlaps the one on line {}: both use a side in the same direction",
                            line_of(e as usize)
                        ),
                    ));
                }
                if k == 6 && ve[3 + i as usize] != vf[3 + j as usize] {
                    return Err(bad(
                        line_of(f as usize),
                        format!(
                            "this triangle and the one on line {} have different mid-nodes on their shared side",
                            line_of(e as usize)
                        ),
                    ));
                }
                neighbors[3 * e as usize + i as usize] = f;
                neighbors[3 * f as usize + j as usize] = e;
            }
            _ => {
                let f = side(s + 2).0;
                return Err(bad(
                    line_of(f as usize),
                    "this triangle is the third one on a side (the mesh is not conforming)".to_string(),
                ));
            }
        }
        s = t;
    }
    // Boundary edges: marked ones in marked-edge order, then the rest in element / side order.
    // (pair_key(min, max), rank); the rank fits in u32 as the marked edges come from a file
    // whose elements fit (checked).
    if marked_edges.len() >= u32::MAX as usize {
        return Err(Error::TooLarge {
            requested: marked_edges.len() as u64,
            limit: u32::MAX as u64,
            what: "marked edges",
        });
    }
    let mut marked: Vec<(u64, u32)> = marked_edges
        .iter()
        .enumerate()
        .map(|(r, &(a, b, _))| (pair_key(a.min(b), a.max(b)), r as u32))
        .collect();
    sort_keyed(&mut marked);
    // (pair_key(rank or u32::MAX when unmarked, 3 e + i), marker), in rank then side order.
    let mut keyed: Vec<(u64, u32)> = open
        .iter()
        .map(|&(e, i)| {
            let v = &elements[k * e as usize..][..3];
            let (a, b) = (v[i as usize], v[(i as usize + 1) % 3]);
            let key = pair_key(a.min(b), a.max(b));
            let first = marked.partition_point(|m| m.0 < key);
            let (rank, marker) = match marked.get(first) {
                Some(m) if m.0 == key => (m.1, marked_edges[m.1 as usize].2),
                _ => (u32::MAX, DEFAULT_MARKER),
            };
            (pair_key(rank, 3 * e + i as u32), marker as u32)
        })
        .collect();
    sort_keyed(&mut keyed);
    let mut boundary_edges = Vec::with_capacity(keyed.len() * (order as usize + 1));
    let mut boundary_markers = Vec::with_capacity(keyed.len());
    let mut node_markers = vec![0i32; n];
    let mut has_marker = vec![false; n];
    for &(key, marker) in &keyed {
        let (e, i, marker) = (key as u32 / 3, key as u32 % 3, marker as i32);
        let v = &elements[k * e as usize..][..k];
        let (a, b) = (v[i as usize], v[(i as usize + 1) % 3]);
        boundary_edges.extend_from_slice(&[a, b]);
        if k == 6 {
            let m = v[3 + i as usize];
            boundary_edges.push(m);
            node_markers[m as usize] = marker;
            has_marker[m as usize] = true;
        }
        boundary_markers.push(marker);
        // A node takes the marker of the boundary edge that starts there.
        if !has_marker[a as usize] {
            node_markers[a as usize] = marker;
            has_marker[a as usize] = true;
        }
    }
    let mesh = Mesh {
        coords,
        order,
        elements,
        neighbors,
        node_markers,
        boundary_edges,
        boundary_markers,
        ..Mesh::default()
    };
    mesh.validate().map_err(|e| bad(0, format!("the mesh is not valid: {e}")))?;
    Ok(mesh)
}
