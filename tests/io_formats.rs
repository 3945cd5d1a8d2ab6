//! The text writers (VTK, VTU, Triangle, JSON, SVG) parsed back by small independent parsers.

mod io_support;

use io_support::meshes;
use p2mesh::{element_quality, quality_stats, write, write_triangle, Format, Mesh, NONE};

fn nums<T: std::str::FromStr>(s: &str) -> Vec<T>
where
    T::Err: std::fmt::Debug,
{
    s.split_whitespace().map(|t| t.parse::<T>().unwrap()).collect()
}

fn bits(xs: &[f64]) -> Vec<u64> {
    xs.iter().map(|x| x.to_bits()).collect()
}

/// The text between `start` (exclusive) and the next `end`.
fn between<'a>(s: &'a str, start: &str, end: &str) -> &'a str {
    let a = s.find(start).unwrap_or_else(|| panic!("no {start}")) + start.len();
    let b = a + s[a..].find(end).unwrap();
    &s[a..b]
}

fn xy_of(xyz: &[f64]) -> Vec<f64> {
    assert_eq!(xyz.len() % 3, 0);
    xyz.chunks(3)
        .flat_map(|p| {
            assert_eq!(p[2], 0.0);
            [p[0], p[1]]
        })
        .collect()
}

#[test]
fn vtk_legacy() {
    for (name, m) in meshes() {
        let text = write(&m, Format::Vtk).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "# vtk DataFile Version 4.2");
        assert_eq!(lines[2], "ASCII");
        let n = m.node_count();
        let ne = m.element_count();
        let k = m.nodes_per_element();
        assert_eq!(lines[4], format!("POINTS {n} double"));
        let pts: Vec<f64> = nums(&lines[5..5 + n].join(" "));
        assert_eq!(bits(&xy_of(&pts)), bits(&m.coords), "{name}");
        let c = 5 + n;
        assert_eq!(lines[c], format!("CELLS {ne} {}", ne * (k + 1)));
        let cells: Vec<u32> = nums(&lines[c + 1..c + 1 + ne].join(" "));
        let conn: Vec<u32> = cells
            .chunks(k + 1)
            .flat_map(|r| {
                assert_eq!(r[0] as usize, k);
                r[1..].to_vec()
            })
            .collect();
        assert_eq!(conn, m.elements, "{name}: VTK node order equals ours");
        let t = c + 1 + ne;
        assert_eq!(lines[t], format!("CELL_TYPES {ne}"));
        let want = if m.order == 2 { "22" } else { "5" };
        assert!(lines[t + 1..t + 1 + ne].iter().all(|l| *l == want));
        let q: Vec<f64> = nums(between(&text, "LOOKUP_TABLE default\n", "POINT_DATA"));
        assert_eq!(bits(&q), bits(&element_quality(&m)));
        let markers: Vec<i32> = nums(text.rsplit("LOOKUP_TABLE default\n").next().unwrap());
        assert_eq!(markers, m.node_markers);
    }
}

#[test]
fn vtu_xml() {
    for (name, m) in meshes() {
        let text = write(&m, Format::Vtu).unwrap();
        let k = m.nodes_per_element();
        assert!(text.contains(&format!(
            "NumberOfPoints=\"{}\" NumberOfCells=\"{}\"",
            m.node_count(),
            m.element_count()
        )));
        let pts: Vec<f64> =
            nums(between(&text, "NumberOfComponents=\"3\" format=\"ascii\">", "</DataArray>"));
        assert_eq!(bits(&xy_of(&pts)), bits(&m.coords), "{name}");
        let conn: Vec<u32> = nums(between(&text, "Name=\"connectivity\" format=\"ascii\">", "</DataArray>"));
        assert_eq!(conn, m.elements);
        let offsets: Vec<usize> = nums(between(&text, "Name=\"offsets\" format=\"ascii\">", "</DataArray>"));
        assert_eq!(offsets, (1..=m.element_count()).map(|e| e * k).collect::<Vec<_>>());
        let types: Vec<u8> = nums(between(&text, "Name=\"types\" format=\"ascii\">", "</DataArray>"));
        assert!(types.iter().all(|&t| t == if k == 6 { 22 } else { 5 }));
        let q: Vec<f64> = nums(between(&text, "Name=\"quality\" format=\"ascii\">", "</DataArray>"));
        assert_eq!(bits(&q), bits(&element_quality(&m)));
        let mk: Vec<i32> = nums(between(&text, "Name=\"marker\" format=\"ascii\">", "</DataArray>"));
        assert_eq!(mk, m.node_markers);
        // Well nested: every opened tag is closed.
        for tag in ["VTKFile", "UnstructuredGrid", "Piece", "PointData", "CellData", "Points", "Cells"] {
            assert_eq!(text.matches(&format!("<{tag}")).count(), text.matches(&format!("</{tag}>")).count());
        }
    }
}

/// Data lines of a Triangle file: comments (`#`) and blank lines removed, split into tokens.
fn triangle_rows(s: &str) -> Vec<Vec<&str>> {
    s.lines()
        .map(|l| l.split('#').next().unwrap().split_whitespace().collect::<Vec<_>>())
        .filter(|r| !r.is_empty())
        .collect()
}

#[test]
fn triangle_files() {
    for (name, m) in meshes() {
        let (node, ele, poly) = write_triangle(&m).unwrap();
        assert_eq!(write(&m, Format::TriangleNode).unwrap(), node);
        // .node: header, then "i x y marker", numbered from 1.
        let rows = triangle_rows(&node);
        assert_eq!(rows[0], vec![m.node_count().to_string().as_str(), "2", "0", "1"]);
        let mut coords = Vec::new();
        let mut markers = Vec::new();
        for (i, r) in rows[1..].iter().enumerate() {
            assert_eq!(r.len(), 4);
            assert_eq!(r[0].parse::<usize>().unwrap(), i + 1);
            coords.push(r[1].parse::<f64>().unwrap());
            coords.push(r[2].parse::<f64>().unwrap());
            markers.push(r[3].parse::<i32>().unwrap());
        }
        assert_eq!(bits(&coords), bits(&m.coords), "{name}");
        assert_eq!(markers, m.node_markers);
        // .ele: corners CCW, then (for -o2) the mid-nodes opposite corners 1, 2, 3.
        let rows = triangle_rows(&ele);
        let k = m.nodes_per_element();
        assert_eq!(rows[0], vec![m.element_count().to_string().as_str(), &k.to_string(), "0"]);
        let pt = |id: &str| {
            let i = id.parse::<usize>().unwrap() - 1;
            [coords[2 * i], coords[2 * i + 1]]
        };
        for (e, r) in rows[1..].iter().enumerate() {
            assert_eq!(r.len(), k + 1);
            assert_eq!(r[0].parse::<usize>().unwrap(), e + 1);
            let ids: Vec<u32> = r[1..4].iter().map(|s| s.parse::<u32>().unwrap() - 1).collect();
            assert_eq!(ids, m.element(e)[..3].to_vec());
            if k == 6 {
                for j in 0..3 {
                    // Node 4 + j is the midpoint of the side opposite corner j (our test meshes
                    // have straight sides with exact midpoints).
                    let (a, b) = (pt(r[1 + (j + 1) % 3]), pt(r[1 + (j + 2) % 3]));
                    let mid = pt(r[4 + j]);
                    assert_eq!(mid, [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])], "{name} element {e}");
                }
            }
        }
        // .poly: no nodes (they are in .node), the boundary edges with markers, no holes.
        let rows = triangle_rows(&poly);
        assert_eq!(rows[0], vec!["0", "2", "0", "1"]);
        let nb = m.boundary_markers.len();
        assert_eq!(rows[1], vec![nb.to_string().as_str(), "1"]);
        let be = m.order as usize + 1;
        for (i, r) in rows[2..2 + nb].iter().enumerate() {
            let v: Vec<i64> = r.iter().map(|s| s.parse::<i64>().unwrap()).collect();
            let c = &m.boundary_edges[be * i..be * i + 2];
            assert_eq!(v, vec![i as i64 + 1, c[0] as i64 + 1, c[1] as i64 + 1, m.boundary_markers[i] as i64]);
        }
        assert_eq!(rows[2 + nb], vec!["0"]);
        assert_eq!(rows.len(), 3 + nb);
    }
}

#[test]
fn json_mesh() {
    for (name, m) in meshes() {
        let text = write(&m, Format::Json).unwrap();
        assert_eq!(write(&m, Format::Json).unwrap(), text, "deterministic");
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        // serde_json's own float parser (without its `float_roundtrip` feature) can be off by
        // one ulp, so the number tokens are parsed with Rust's exact `str::parse`.
        let f64s = |key: &str| -> Vec<f64> {
            let body = between(&text, &format!("\"{key}\":["), "]");
            let xs: Vec<f64> = body.split(',').map(|t| t.parse::<f64>().unwrap()).collect();
            assert_eq!(xs.len(), v[key].as_array().unwrap().len());
            xs
        };
        let stat = |key: &str| -> f64 {
            let rest = between(&text, &format!("\"{key}\":"), ",");
            rest.parse::<f64>().unwrap()
        };
        let i64s = |key: &str| -> Vec<i64> {
            v[key].as_array().unwrap().iter().map(|x| x.as_i64().unwrap()).collect()
        };
        assert_eq!(bits(&f64s("coords")), bits(&m.coords), "{name}");
        assert_eq!(v["order"].as_u64().unwrap(), m.order as u64);
        assert_eq!(i64s("elements"), m.elements.iter().map(|&x| x as i64).collect::<Vec<_>>());
        let nb: Vec<i64> = m.neighbors.iter().map(|&e| if e == NONE { -1 } else { e as i64 }).collect();
        assert_eq!(i64s("neighbors"), nb);
        assert!(nb.contains(&-1));
        assert_eq!(i64s("nodeMarkers"), m.node_markers.iter().map(|&x| x as i64).collect::<Vec<_>>());
        assert_eq!(i64s("boundaryEdges"), m.boundary_edges.iter().map(|&x| x as i64).collect::<Vec<_>>());
        assert_eq!(i64s("boundaryMarkers"), m.boundary_markers.iter().map(|&x| x as i64).collect::<Vec<_>>());
        assert_eq!(bits(&f64s("quality")), bits(&element_quality(&m)));
        let s = quality_stats(&m);
        let st = &v["stats"];
        assert_eq!(st["elements"].as_u64().unwrap(), m.element_count() as u64);
        assert_eq!(st["nodes"].as_u64().unwrap(), m.node_count() as u64);
        assert_eq!(stat("qMin").to_bits(), s.q_min.to_bits());
        assert_eq!(stat("qMean").to_bits(), s.q_mean.to_bits());
        assert_eq!(stat("minAngle").to_bits(), s.min_angle.to_bits());
        assert_eq!(stat("maxAngle").to_bits(), s.max_angle.to_bits());
        assert_eq!(st["histogram"].as_array().unwrap().len(), 10);
        assert_eq!(st["angleHistogram"].as_array().unwrap().len(), 18);
        let worst: Vec<u32> =
            st["worst"].as_array().unwrap().iter().map(|x| x.as_u64().unwrap() as u32).collect();
        assert_eq!(worst, s.worst);
        let keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
        let mut want = vec![
            "coords",
            "elements",
            "order",
            "neighbors",
            "nodeMarkers",
            "boundaryEdges",
            "boundaryMarkers",
            "quality",
            "stats",
        ];
        want.sort_unstable();
        let mut keys = keys;
        keys.sort_unstable();
        assert_eq!(keys, want);
    }
}

/// One drawn side: start, Bézier control point (None for a straight side), end.
type Side = ([f64; 2], Option<[f64; 2]>, [f64; 2]);

/// Parses the `d` of the two SVG paths into sides.
fn svg_paths(text: &str) -> Vec<Vec<Side>> {
    text.match_indices("<path d=\"")
        .map(|(i, p)| {
            let d = &text[i + p.len()..];
            let d = &d[..d.find('"').unwrap()];
            let mut segs = Vec::new();
            for piece in d.split('M').filter(|s| !s.is_empty()) {
                let (start, rest, quad) = if let Some((a, b)) = piece.split_once('Q') {
                    (a, b, true)
                } else {
                    let (a, b) = piece.split_once('L').unwrap();
                    (a, b, false)
                };
                let p: Vec<f64> = nums(start);
                let r: Vec<f64> = nums(rest);
                if quad {
                    segs.push(([p[0], p[1]], Some([r[0], r[1]]), [r[2], r[3]]));
                } else {
                    segs.push(([p[0], p[1]], None, [r[0], r[1]]));
                }
            }
            segs
        })
        .collect()
}

fn unique_sides(m: &Mesh) -> (usize, usize) {
    let interior = m.neighbors.iter().filter(|&&e| e != NONE).count() / 2;
    (interior, m.boundary_markers.len())
}

#[test]
fn svg_picture() {
    for (name, m) in meshes() {
        let text = write(&m, Format::Svg).unwrap();
        assert!(text.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
        assert!(text.trim_end().ends_with("</svg>"));
        let paths = svg_paths(&text);
        assert_eq!(paths.len(), 2, "{name}: interior and boundary paths");
        let (interior, boundary) = unique_sides(&m);
        assert_eq!(paths[0].len(), interior, "{name}: each interior side once");
        assert_eq!(paths[1].len(), boundary, "{name}: each boundary edge once");
        assert!(text.contains("stroke-width=\"2\""));
        // y is flipped: every drawn point is (x, -y) of a node (or a control point).
        let flipped: Vec<[f64; 2]> = m.coords.chunks(2).map(|p| [p[0], -p[1]]).collect();
        for (a, c, b) in paths.iter().flatten() {
            assert!(flipped.contains(a) && flipped.contains(b), "{name}: endpoint not a node");
            match (m.order, c) {
                (1, None) => {}
                (2, Some(c)) => {
                    // The Bézier at t = 1/2 is (a + 2c + b) / 4: it must be a (flipped) node,
                    // the mid-node of this side; here straight sides, so the midpoint itself.
                    let half = [(a[0] + 2.0 * c[0] + b[0]) / 4.0, (a[1] + 2.0 * c[1] + b[1]) / 4.0];
                    let mid = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
                    assert!((half[0] - mid[0]).abs() < 1e-12 && (half[1] - mid[1]).abs() < 1e-12);
                    assert!(flipped
                        .iter()
                        .any(|p| (p[0] - half[0]).abs() < 1e-12 && (p[1] - half[1]).abs() < 1e-12));
                }
                _ => panic!("{name}: wrong segment kind"),
            }
        }
        // The viewBox holds every node.
        let vb: Vec<f64> = nums(between(&text, "viewBox=\"", "\""));
        for p in &flipped {
            assert!(p[0] >= vb[0] && p[0] <= vb[0] + vb[2] && p[1] >= vb[1] && p[1] <= vb[1] + vb[3]);
        }
    }
}

#[test]
fn svg_curved_side_passes_through_its_mid_node() {
    // One 6-node element whose side 0 bulges: mid-node (0.5, -0.25) off the chord.
    let m = Mesh {
        coords: vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.5, -0.25, 0.5, 0.5, 0.0, 0.5],
        order: 2,
        elements: vec![0, 1, 2, 3, 4, 5],
        neighbors: vec![NONE; 3],
        node_markers: vec![1; 6],
        boundary_edges: vec![0, 1, 3, 1, 2, 4, 2, 0, 5],
        boundary_markers: vec![1, 1, 1],
        ..Mesh::default()
    };
    m.validate().unwrap();
    let paths = svg_paths(&write(&m, Format::Svg).unwrap());
    let (a, c, b) = paths[1][0];
    let c = c.unwrap();
    assert_eq!(c, [0.5, 0.5]); // 2·(0.5, 0.25) − (0.5, 0): y flipped
    let half = [(a[0] + 2.0 * c[0] + b[0]) / 4.0, (a[1] + 2.0 * c[1] + b[1]) / 4.0];
    assert_eq!(half, [0.5, 0.25]);
}
