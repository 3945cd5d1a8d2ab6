//! The `p2mesh` binary, run as a user would: help texts, errors with codes and exit statuses,
//! `stats` on an MSH file, `renumber` and `mesh` end to end.

#[path = "io_support/mod.rs"]
mod io_support;

use p2mesh::{quality_stats, read_msh, write, Format};
use std::path::PathBuf;
use std::process::{Command, Output};

fn p2mesh(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_p2mesh")).args(args).output().expect("run p2mesh")
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

/// A fresh scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("p2mesh-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn help_documents_every_flag() {
    let top = p2mesh(&["--help"]);
    assert!(top.status.success());
    for cmd in ["mesh", "renumber", "stats"] {
        assert!(stdout(&top).contains(&format!("p2mesh {cmd}")));
    }
    let cases: [(&str, &[&str]); 3] = [
        (
            "mesh",
            &[
                "--order",
                "--min-angle",
                "--max-area",
                "--smooth",
                "--alpha",
                "--max-nodes",
                "--max-work",
                "--renumber",
                "--format",
                "-o, --output",
                "--help",
            ],
        ),
        ("renumber", &["--method", "--format", "-o, --output", "--help"]),
        ("stats", &["--help"]),
    ];
    for (cmd, flags) in cases {
        let o = p2mesh(&[cmd, "--help"]);
        assert!(o.status.success(), "{cmd} --help");
        let text = stdout(&o);
        for f in flags {
            assert!(text.contains(f), "{cmd} --help lacks {f}");
        }
    }
}

#[test]
fn usage_errors_have_codes_and_status_2() {
    let cases: [(&[&str], &str); 10] = [
        (&["frobnicate"], "BAD_OPTION"),
        (&["--frobnicate"], "UNKNOWN_OPTION"),
        (&["stats", "--bogus", "x.msh"], "UNKNOWN_OPTION"),
        (&["mesh", "d.json", "--order", "3"], "BAD_OPTION"),
        (&["mesh", "d.json", "--min-angle"], "BAD_OPTION"),
        (&["mesh", "d.json", "--min-angle", "50"], "BAD_OPTION"),
        (&["mesh", "d.json", "--format", "stl"], "BAD_OPTION"),
        (&["mesh", "d.json", "--alpha", "9"], "BAD_OPTION"),
        (&["mesh", "d.json", "--max-nodes", "-3"], "BAD_OPTION"),
        (&["mesh", "d.json", "--max-work", "1.5"], "BAD_OPTION"),
    ];
    for (args, code) in cases {
        let o = p2mesh(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).starts_with(&format!("p2mesh: error {code}: ")), "{args:?}: {}", stderr(&o));
        assert!(stdout(&o).is_empty());
    }
}

#[test]
fn file_errors_have_codes_and_status_1() {
    let dir = scratch("errors");
    let missing = dir.join("missing.msh");
    let o = p2mesh(&["stats", missing.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).starts_with("p2mesh: error IO: cannot read"), "{}", stderr(&o));
    let bad = dir.join("bad.msh");
    std::fs::write(&bad, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 x\n").unwrap();
    let o = p2mesh(&["stats", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).starts_with("p2mesh: error INVALID_MESH: mesh file, line 5:"), "{}", stderr(&o));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn stats_of_an_msh_file() {
    let dir = scratch("stats");
    for (name, m) in io_support::meshes() {
        for format in [Format::Msh41, Format::Msh22] {
            let path = dir.join(format!("{}.msh", name));
            std::fs::write(&path, write(&m, format).unwrap()).unwrap();
            let o = p2mesh(&["stats", path.to_str().unwrap()]);
            assert!(o.status.success(), "{}", stderr(&o));
            let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
            assert_eq!(v["nodes"].as_u64().unwrap(), m.node_count() as u64);
            assert_eq!(v["elements"].as_u64().unwrap(), m.element_count() as u64);
            assert_eq!(v["order"].as_u64().unwrap(), m.order as u64);
            assert_eq!(v["boundaryEdges"].as_u64().unwrap(), m.boundary_markers.len() as u64);
            let s = quality_stats(&m);
            let q = &v["quality"];
            assert_eq!(q["elements"].as_u64().unwrap(), s.elements as u64);
            let hist: Vec<u64> =
                q["histogram"].as_array().unwrap().iter().map(|x| x.as_u64().unwrap()).collect();
            assert_eq!(hist, s.histogram.iter().map(|&x| x as u64).collect::<Vec<_>>());
            assert!((q["qMin"].as_f64().unwrap() - s.q_min).abs() < 1e-15);
            // The read mesh is the written one.
            assert_eq!(read_msh(&std::fs::read_to_string(&path).unwrap()).unwrap().elements, m.elements);
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `m` with its node ids shuffled (a bad numbering), deterministic.
fn shuffled(m: &p2mesh::Mesh) -> p2mesh::Mesh {
    let n = m.node_count();
    let mut perm: Vec<u32> = (0..n as u32).collect(); // old → new
    let mut s = 99u64;
    for i in (1..n).rev() {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        perm.swap(i, ((s >> 33) % (i as u64 + 1)) as usize);
    }
    let mut out = m.clone();
    for (old, &new) in perm.iter().enumerate() {
        out.coords[2 * new as usize] = m.coords[2 * old];
        out.coords[2 * new as usize + 1] = m.coords[2 * old + 1];
        out.node_markers[new as usize] = m.node_markers[old];
    }
    out.elements = m.elements.iter().map(|&v| perm[v as usize]).collect();
    out.boundary_edges = m.boundary_edges.iter().map(|&v| perm[v as usize]).collect();
    out.validate().unwrap();
    out
}

#[test]
fn renumber_prints_metrics_and_writes_the_mesh() {
    let dir = scratch("renumber");
    for (name, m) in io_support::meshes() {
        let m = shuffled(&m);
        let input = dir.join(format!("{name}.msh"));
        std::fs::write(&input, write(&m, Format::Msh41).unwrap()).unwrap();
        for method in ["paper", "rcm", "sloan", "best"] {
            let output = dir.join(format!("{name}-{method}.msh"));
            let o = p2mesh(&[
                "renumber",
                input.to_str().unwrap(),
                "--method",
                method,
                "-o",
                output.to_str().unwrap(),
            ]);
            assert!(o.status.success(), "{}", stderr(&o));
            let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
            let before = v["before"]["totalProfile"].as_u64().unwrap();
            let after = v["after"]["totalProfile"].as_u64().unwrap();
            assert!(after < before, "{name} {method}: {after} !< {before}");
            // The same as the library, and the written file is the library's renumbered mesh.
            let (lib_mesh, lib) = p2mesh::renumber(&m, method.parse().unwrap()).unwrap();
            assert_eq!(v["method"].as_str().unwrap(), lib.method.as_str());
            assert_eq!(after, lib.after.total_profile);
            assert_eq!(v["after"]["halfBandwidth"].as_u64().unwrap(), lib.after.half_bandwidth);
            let back = read_msh(&std::fs::read_to_string(&output).unwrap()).unwrap();
            io_support::assert_same_mesh(&lib_mesh, &back, &format!("{name} {method}"));
            // `stats` on the output measures the new numbering.
            let s = p2mesh(&["stats", output.to_str().unwrap()]);
            assert!(s.status.success(), "{}", stderr(&s));
            let sv: serde_json::Value = serde_json::from_str(&stdout(&s)).unwrap();
            assert_eq!(sv["profile"]["totalProfile"].as_u64().unwrap(), after);
            assert_eq!(sv["profile"]["envelope"], v["after"]["envelope"]);
        }
        // Without -o only the metrics are printed; -o - is refused.
        let o = p2mesh(&["renumber", input.to_str().unwrap()]);
        assert!(o.status.success());
        assert!(serde_json::from_str::<serde_json::Value>(&stdout(&o)).unwrap()["before"]["totalProfile"]
            .as_u64()
            .is_some());
        let o = p2mesh(&["renumber", input.to_str().unwrap(), "-o", "-"]);
        assert_eq!(o.status.code(), Some(2));
        let o = p2mesh(&["renumber", input.to_str().unwrap(), "--method", "gps"]);
        assert_eq!(o.status.code(), Some(2));
        assert!(stderr(&o).starts_with("p2mesh: error BAD_OPTION: option method:"), "{}", stderr(&o));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn renumber_writes_other_formats() {
    let dir = scratch("renumber-formats");
    let (_, m) = io_support::meshes().remove(1);
    let input = dir.join("q.msh");
    std::fs::write(&input, write(&m, Format::Msh22).unwrap()).unwrap();
    for ext in ["vtk", "vtu", "json", "svg", "node"] {
        let output = dir.join(format!("q.{ext}"));
        let o = p2mesh(&["renumber", input.to_str().unwrap(), "-o", output.to_str().unwrap()]);
        assert!(o.status.success(), "{ext}: {}", stderr(&o));
        let text = std::fs::read_to_string(&output).unwrap();
        assert!(!text.is_empty());
        if ext == "json" {
            let v: serde_json::Value = serde_json::from_str(&text).unwrap();
            assert_eq!(v["elements"].as_array().unwrap().len(), m.elements.len());
        }
    }
    // Triangle's three files side by side.
    for ext in ["ele", "poly"] {
        assert!(dir.join(format!("q.{ext}")).exists(), "q.{ext}");
    }
    // --format overrides the extension.
    let out = dir.join("q.txt");
    let o = p2mesh(&["renumber", input.to_str().unwrap(), "--format=msh2", "-o", out.to_str().unwrap()]);
    assert!(o.status.success());
    assert!(std::fs::read_to_string(&out).unwrap().starts_with("$MeshFormat\n2.2 0 8\n"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// A 4 × 3 plate with a circular hole (two arcs), marker 1 outside (the default for entry 0) and
/// 9 on the hole.
const PLATE: &str = r#"{ "boundary": ["M 0 0 L 4 0 L 4 3 L 0 3 Z",
    { "path": "M 1.2 1.5 A 0.8 0.8 0 0 0 2.8 1.5 A 0.8 0.8 0 0 0 1.2 1.5 Z", "h": 0.2, "marker": 9 }],
  "h": 0.5 }"#;

#[test]
fn mesh_writes_what_the_library_makes() {
    let dir = scratch("mesh");
    let domain = dir.join("plate.json");
    std::fs::write(&domain, PLATE).unwrap();
    let d = p2mesh::Domain::from_json(PLATE).unwrap();
    for (order, method) in [("1", "none"), ("2", "sloan"), ("2", "paper")] {
        let out = dir.join(format!("plate-{order}-{method}.msh"));
        let o = p2mesh(&[
            "mesh",
            domain.to_str().unwrap(),
            "--order",
            order,
            "--min-angle",
            "27",
            "--smooth",
            "2",
            "--renumber",
            method,
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(stdout(&o).is_empty());
        let opts = p2mesh::Options::default()
            .with_order(order.parse().unwrap())
            .with_min_angle(27.0)
            .with_smooth(2)
            .with_renumber(method.parse().unwrap());
        let lib = p2mesh::mesh(&d, &opts).unwrap();
        let back = read_msh(&std::fs::read_to_string(&out).unwrap()).unwrap();
        back.validate().unwrap();
        io_support::assert_same_mesh(&lib, &back, &format!("order {order} {method}"));
        let mut markers = back.boundary_markers.clone();
        markers.sort_unstable();
        markers.dedup();
        assert_eq!(markers, vec![1, 9]);
    }
    // Default: the mesh JSON on stdout, the same mesh as the library's defaults.
    let o = p2mesh(&["mesh", domain.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let lib = p2mesh::mesh(&d, &p2mesh::Options::default()).unwrap();
    assert_eq!(stdout(&o), write(&lib, Format::Json).unwrap());
    // Formats by flag and by extension; Triangle's three files.
    let o = p2mesh(&["mesh", domain.to_str().unwrap(), "--format", "svg"]);
    assert!(stdout(&o).starts_with("<svg"));
    let vtu = dir.join("plate.vtu");
    assert!(p2mesh(&["mesh", domain.to_str().unwrap(), "-o", vtu.to_str().unwrap()]).status.success());
    assert_eq!(std::fs::read_to_string(&vtu).unwrap(), write(&lib, Format::Vtu).unwrap());
    let node = dir.join("tri.node");
    assert!(p2mesh(&["mesh", domain.to_str().unwrap(), "--format", "node", "-o", node.to_str().unwrap()])
        .status
        .success());
    let (n, e, p) = p2mesh::write_triangle(&lib).unwrap();
    assert_eq!(std::fs::read_to_string(&node).unwrap(), n);
    assert_eq!(std::fs::read_to_string(dir.join("tri.ele")).unwrap(), e);
    assert_eq!(std::fs::read_to_string(dir.join("tri.poly")).unwrap(), p);
    let o = p2mesh(&["mesh", domain.to_str().unwrap(), "--format", "node"]);
    assert_eq!(o.status.code(), Some(2), "node needs -o");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn mesh_reports_domain_errors() {
    let dir = scratch("mesh-errors");
    let cases = [
        (r#"{ "boundary": ["M 0 0 L 1 0 L 1 1 Z"], "hh": 1 }"#, "UNKNOWN_OPTION"),
        (r#"{ "boundary": ["M 0 0 L 1 0 Q"] }"#, "INVALID_PATH"),
        ("not json", "INVALID_DOMAIN"),
        (r#"{ "boundary": ["M 0 0 L 2 2 L 2 0 L 0 2 Z"] }"#, "SELF_INTERSECTION"),
    ];
    for (i, (text, code)) in cases.iter().enumerate() {
        let path = dir.join(format!("d{i}.json"));
        std::fs::write(&path, text).unwrap();
        let o = p2mesh(&["mesh", path.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(1), "{text}: {}", stderr(&o));
        assert!(stderr(&o).starts_with(&format!("p2mesh: error {code}: ")), "{text}: {}", stderr(&o));
        assert!(stdout(&o).is_empty());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn mesh_limits_from_the_command_line() {
    let dir = scratch("mesh-limits");
    let path = dir.join("square.json");
    std::fs::write(&path, r#"{ "boundary": ["M 0 0 H 1 V 1 H 0 Z"], "h": 0.05 }"#).unwrap();
    let d = path.to_str().unwrap();
    // The square at h = 0.05 needs a few hundred nodes and a few thousand operations.
    for (args, code) in
        [(&["--max-nodes", "50"][..], "TOO_LARGE"), (&["--max-work", "100"][..], "WORK_BUDGET")]
    {
        let o = p2mesh(&[&["mesh", d][..], args].concat());
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).starts_with(&format!("p2mesh: error {code}: ")), "{args:?}: {}", stderr(&o));
        assert!(stdout(&o).is_empty());
    }
    let o = p2mesh(&["mesh", d, "--max-nodes", "100000", "--max-work", "1e10", "--alpha", "2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("\"elements\""));
    let _ = std::fs::remove_dir_all(&dir);
}
