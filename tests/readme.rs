//! The README's Rust quick start, compiled and run (the crate has `doctest = false`, so the README
//! is not a doc-test); the first test keeps the README's text and this copy the same.

const README: &str = include_str!("../README.md");

/// The body of the README's Rust quick start, line for line.
const QUICK_START: &str = r#####"use p2mesh::{mesh, Domain, Options};

let domain = Domain::from_json(r#"{ "boundary": ["M0 0 H4 V4 H0 Z"], "h": 0.2 }"#)?;
let m = mesh(&domain, &Options::default().with_min_angle(30.0).with_order(2))?;
m.validate()?;
println!("{} nodes, {} elements", m.node_count(), m.element_count());"#####;

#[test]
fn readme_shows_this_quick_start() {
    assert!(README.contains(QUICK_START), "README.md's Rust quick start differs from tests/readme.rs");
}

#[test]
fn readme_rust_quick_start_runs() -> Result<(), p2mesh::Error> {
    use p2mesh::{mesh, Domain, Options};

    let domain = Domain::from_json(r#"{ "boundary": ["M0 0 H4 V4 H0 Z"], "h": 0.2 }"#)?;
    let m = mesh(&domain, &Options::default().with_min_angle(30.0).with_order(2))?;
    m.validate()?;
    println!("{} nodes, {} elements", m.node_count(), m.element_count());
    assert_eq!(m.order, 2);
    assert!(m.element_count() > 500, "h = 0.2 on a 4 × 4 square: {} elements", m.element_count());
    Ok(())
}
