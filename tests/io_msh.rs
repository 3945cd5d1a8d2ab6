//! The MSH reader against both MSH writers, hand-written Gmsh-style files and broken files.

mod io_support;

use io_support::{assert_same_mesh, meshes, square};
use p2mesh::{read_msh, write, Error, Format, Mesh};

fn line_of(err: Error) -> usize {
    match err {
        Error::InvalidMesh { line, .. } => line,
        other => panic!("expected InvalidMesh, got {other:?}"),
    }
}

#[test]
fn round_trips_both_versions_and_orders() {
    for (name, mesh) in meshes() {
        for format in [Format::Msh41, Format::Msh22] {
            let text = write(&mesh, format).unwrap();
            let back = read_msh(&text).unwrap_or_else(|e| panic!("{name} {format:?}: {e}"));
            back.validate().unwrap();
            assert_same_mesh(&mesh, &back, &format!("{name} {format:?}"));
            // Writing the read mesh again gives the same bytes.
            assert_eq!(write(&back, format).unwrap(), text, "{name} {format:?}: second write differs");
        }
    }
}

#[test]
fn physical_groups_are_written() {
    let mesh = square(2, 2, [1, -2, 0, 7]);
    let text = write(&mesh, Format::Msh41).unwrap();
    // Positive markers keep their tag; 0 and -2 get tags above the largest positive marker (7).
    for line in
        ["1 7 \"marker 7\"", "1 1 \"marker 1\"", "1 8 \"marker -2\"", "1 9 \"marker 0\"", "2 1 \"domain\""]
    {
        assert!(text.contains(line), "missing {line:?} in\n{text}");
    }
    let text2 = write(&mesh, Format::Msh22).unwrap();
    assert!(text2.starts_with("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n5\n"));
    // Every boundary edge is a type-1 line in its physical group.
    let elements = &text2[text2.find("$Elements").unwrap()..];
    let lines = elements.lines().filter(|l| l.split(' ').nth(1) == Some("1")).count();
    assert_eq!(lines, mesh.boundary_markers.len());
}

/// A file in the shape Gmsh itself writes: entities with bounding boxes, nodes in several
/// blocks (points, parametric curve nodes, surface), point elements, physical tags without
/// names, an unused node, a $Comments-like unknown section, and triangles given clockwise.
const GMSH_STYLE_41: &str = "$MeshFormat
4.1 0 8
$EndMeshFormat
$Comments
anything \"unbalanced
$EndComments
$PhysicalNames
1
1 5 \"wall\"
$EndPhysicalNames
$Entities
2 1 1 0
1 0 0 0 0
2 1 0 0 0
1 0 0 0 1 0 0 1 11 2 1 -2
1 0 0 0 1 1 0 1 3 1 1
$EndEntities
$Nodes
4 6 1 10
0 1 0 1
1
0 0 0
0 2 0 1
2
1 0 0
1 1 1 1
5
0.5 0 0 0.5
2 1 0 3
3
4
10
1 1 0
0 1 0
7 7 0
$EndNodes
$Elements
3 6 1 6
0 1 15 1
1 1
1 1 1 2
2 1 5
3 5 2
2 1 2 3
4 1 3 5
5 1 4 3
6 5 2 3
$EndElements
";

#[test]
fn reads_gmsh_style_file() {
    let m = read_msh(GMSH_STYLE_41).unwrap();
    m.validate().unwrap();
    // Node 10 (7, 7) is unused and dropped; tags 1, 2, 3, 4, 5 become ids 0..5.
    assert_eq!(m.coords, vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 0.5, 0.0]);
    assert_eq!(m.order, 1);
    // Clockwise triangles [1,3,5] and [1,4,3] are turned: [1,5,3], [1,3,4]; [5,2,3] is kept.
    assert_eq!(m.elements, vec![0, 4, 2, 0, 2, 3, 4, 1, 2]);
    // Lines 1–5 and 5–2 (physical curve 11, no name) come first, then the unmarked sides
    // (marker 1) in element / side order: 2→3 and 3→0 (element 1), 1→2 (element 2).
    assert_eq!(m.boundary_edges, vec![0, 4, 4, 1, 2, 3, 3, 0, 1, 2]);
    assert_eq!(m.boundary_markers, vec![11, 11, 1, 1, 1]);
    assert_eq!(m.node_markers, vec![11, 1, 1, 1, 11]);
}

const SIX_NODE_22: &str = "$MeshFormat
2.2 0 8
$EndMeshFormat
$Nodes
6
1 0 0 0
2 2 0 0
3 0 2 0
4 1 0 0
5 1 1 0
6 0 1 0
$EndNodes
$Elements
2
1 8 2 4 1 1 2 4
2 9 2 1 1 1 3 2 6 5 4
$EndElements
";

#[test]
fn reads_six_node_clockwise_22() {
    let m = read_msh(SIX_NODE_22).unwrap();
    m.validate().unwrap();
    assert_eq!(m.order, 2);
    // [1,3,2,6,5,4] is clockwise; turned it is [1,2,3,4,5,6].
    assert_eq!(m.elements, vec![0, 1, 2, 3, 4, 5]);
    // The bottom line (physical 4) comes first, with its mid-node.
    assert_eq!(m.boundary_edges[..3], [0, 1, 3]);
    assert_eq!(m.boundary_markers, vec![4, 1, 1]);
    assert_eq!(m.node_markers, vec![4, 1, 1, 4, 1, 1]);
}

#[test]
fn bad_files_name_the_line() {
    let ok = SIX_NODE_22;
    let cases: Vec<(String, usize)> = vec![
        ("hello".into(), 1),
        ("$MeshFormat\n3.0 0 8\n$EndMeshFormat\n".into(), 2),
        ("$MeshFormat\n4.1 1 8\n$EndMeshFormat\n".into(), 2),
        (ok.replace("3 0 2 0", "3 0 x 0"), 8),
        (ok.replace("3 0 2 0", "3 0 2 1"), 8),
        (ok.replace("2 9 2 1 1 1 3 2 6 5 4", "2 9 2 1 1 1 3 2 6 5 44"), 16),
        (ok.replace("2 9 2 1 1", "2 4 2 1 1"), 16),
        (ok.replace("2 9 2 1 1 1 3 2 6 5 4", "2 9 2 1 1 1 3 1 6 5 4"), 16),
        (ok.replace("2 9 2 1 1 1 3 2 6 5 4\n", ""), 16),
        (ok[..ok.len() - 30].to_string(), 16),
        (ok.replace("$EndNodes", "$EndNode"), 12),
        // Collinear corners.
        (ok.replace("3 0 2 0", "3 4 0 0"), 16),
        // Duplicate node tag.
        (ok.replace("4 1 0 0", "3 1 0 0"), 9),
    ];
    for (text, line) in cases {
        let err = read_msh(&text).expect_err(&text);
        assert_eq!(err.code(), "INVALID_MESH");
        assert_eq!(line_of(err), line, "{text}");
    }
}

#[test]
fn overlapping_triangles_are_rejected() {
    let text = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 1 1 0\n\
                $EndNodes\n$Elements\n2\n1 2 0 1 2 3\n2 2 0 1 2 4\n$EndElements\n";
    assert_eq!(line_of(read_msh(text).unwrap_err()), 14);
}

/// Tiny deterministic generator for the corruption test.
fn lcg(state: &mut u64) -> u64 {
    *state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    *state >> 33
}

#[test]
fn truncated_and_corrupted_files_never_panic() {
    for (_, mesh) in meshes() {
        for format in [Format::Msh41, Format::Msh22] {
            let text = write(&mesh, format).unwrap();
            let cuts: Vec<usize> = (0..text.len()).filter(|&i| text.is_char_boundary(i)).step_by(7).collect();
            for &cut in &cuts {
                if let Ok(m) = read_msh(&text[..cut]) {
                    m.validate().unwrap();
                }
            }
            let mut s = 12345u64;
            let alphabet = b"0123456789 -.\n$e\"x";
            for _ in 0..300 {
                let mut bytes = text.clone().into_bytes();
                for _ in 0..3 {
                    let at = (lcg(&mut s) as usize) % bytes.len();
                    bytes[at] = alphabet[(lcg(&mut s) as usize) % alphabet.len()];
                }
                let t = String::from_utf8(bytes).unwrap();
                if let Ok(m) = read_msh(&t) {
                    m.validate().unwrap();
                }
            }
        }
    }
}

#[test]
fn huge_counts_do_not_allocate() {
    let text = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n999999999999\n1 0 0 0\n";
    assert_eq!(read_msh(text).unwrap_err().code(), "INVALID_MESH");
    let text = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 99999999999 1 2\n2 1 0 99999999999\n1\n";
    assert_eq!(read_msh(text).unwrap_err().code(), "INVALID_MESH");
}

#[test]
fn empty_mesh_round_trip_is_an_error_not_a_panic() {
    let empty = Mesh { order: 1, ..Mesh::default() };
    for format in [Format::Msh41, Format::Msh22] {
        let text = write(&empty, format).unwrap();
        assert_eq!(read_msh(&text).unwrap_err().code(), "INVALID_MESH");
    }
}

/// Files written by Gmsh 4.15 itself (fixtures made by `gmsh` from PyPI): a 2 × 1 plate with a
/// hole of radius 0.25 at (0.7, 0.5); physical curve 3 "wall" (the rectangle), physical curve 5
/// without a name (the hole), physical surface 11 "plate"; 3-node and 6-node, MSH 4.1 and 2.2.
fn fixture(name: &str) -> Mesh {
    let path = format!("{}/tests/fixtures/{name}", env!("CARGO_MANIFEST_DIR"));
    let m = read_msh(&std::fs::read_to_string(&path).unwrap()).unwrap_or_else(|e| panic!("{name}: {e}"));
    m.validate().unwrap();
    m
}

#[test]
fn reads_files_written_by_gmsh() {
    for p in [1, 2] {
        let m = fixture(&format!("gmsh-plate-hole-p{p}-v41.msh"));
        let m22 = fixture(&format!("gmsh-plate-hole-p{p}-v22.msh"));
        assert_same_mesh(&m, &m22, &format!("P{p}: 4.1 vs 2.2"));
        assert_eq!(m.order, p);
        let on_hole = |i: u32| {
            let q = m.point(i);
            ((q[0] - 0.7).hypot(q[1] - 0.5) - 0.25).abs() < 1e-9
        };
        let on_rect = |i: u32| {
            let q = m.point(i);
            q[0] == 0.0 || q[0] == 2.0 || q[1] == 0.0 || q[1] == 1.0
        };
        let be = p as usize + 1;
        let mut seen = [0; 2];
        for (c, &mk) in m.boundary_edges.chunks(be).zip(&m.boundary_markers) {
            match mk {
                3 => {
                    assert!(c.iter().all(|&v| on_rect(v)));
                    seen[0] += 1;
                }
                5 => {
                    assert!(c.iter().all(|&v| on_hole(v)), "P{p}: hole edge {c:?} (mid-nodes on the circle)");
                    seen[1] += 1;
                }
                other => panic!("P{p}: marker {other}"),
            }
            assert_eq!(m.node_markers[c[0] as usize], mk);
        }
        assert!(seen[0] >= 6 && seen[1] >= 6, "{seen:?}");
        // The area lies between the plate minus the circle and the plate minus its inscribed
        // polygon (corner triangles of P2 elements are straight too).
        let hole = std::f64::consts::PI * 0.25 * 0.25;
        let a = m.linear_area();
        assert!(a > 2.0 - hole && a < 2.0 - hole + 0.05, "P{p}: area {a}");
        // The writers round-trip what Gmsh wrote.
        for format in [Format::Msh41, Format::Msh22] {
            assert_same_mesh(&m, &read_msh(&write(&m, format).unwrap()).unwrap(), "rewrite");
        }
    }
}
