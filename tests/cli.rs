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
    let cases: [(&[&str], &str); 7] = [
        (&["frobnicate"], "BAD_OPTION"),
        (&["--frobnicate"], "UNKNOWN_OPTION"),
        (&["stats", "--bogus", "x.msh"], "UNKNOWN_OPTION"),
        (&["mesh", "d.json", "--order", "3"], "BAD_OPTION"),
        (&["mesh", "d.json", "--min-angle"], "BAD_OPTION"),
        (&["mesh", "d.json", "--min-angle", "50"], "BAD_OPTION"),
        (&["mesh", "d.json", "--format", "stl"], "BAD_OPTION"),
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
