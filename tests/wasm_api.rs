//! The JS-facing API (`p2mesh::wasm`) in real headless Chromium: `wasm-pack test --headless
//! --chrome`. Values are built on the JS side (`JSON.parse`, `Reflect`) so the binding sees
//! exactly what a page passes.
#![cfg(target_arch = "wasm32")]

use js_sys::{Reflect, JSON};
use p2mesh::wasm;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

const SQUARE: &str = r#"{ "boundary": ["M0 0 H1 V1 H0 Z"], "h": 0.25 }"#;

fn js(text: &str) -> JsValue {
    JSON::parse(text).expect("test JSON")
}

fn get(v: &JsValue, key: &str) -> JsValue {
    Reflect::get(v, &key.into()).unwrap()
}

/// The `code` of a thrown error, after checking that it is a JS `Error` with a message.
fn code_of(err: JsValue) -> String {
    assert!(err.is_instance_of::<js_sys::Error>(), "errors are JS Error objects");
    let message = get(&err, "message").as_string().unwrap();
    assert!(message.len() > 5, "a readable message: {message}");
    get(&err, "code").as_string().expect("a string code")
}

fn mesh_err(domain: &str, options: &str) -> JsValue {
    match wasm::mesh(js(domain), js(options), None) {
        Ok(_) => panic!("expected an error for {domain} / {options}"),
        Err(e) => e,
    }
}

#[wasm_bindgen_test]
fn version_is_the_crate_version() {
    assert_eq!(wasm::version(), env!("CARGO_PKG_VERSION"));
}

#[wasm_bindgen_test]
fn unknown_option_key_is_rejected_with_its_name() {
    let e = mesh_err(SQUARE, r#"{ "minAngle": 20, "smoth": 2 }"#);
    assert_eq!(get(&e, "key").as_string().as_deref(), Some("smoth"));
    assert_eq!(code_of(e), "UNKNOWN_OPTION");
}

#[wasm_bindgen_test]
fn bad_option_values_name_the_option() {
    for (options, name) in [
        (r#"{ "minAngle": 40 }"#, "minAngle"),
        (r#"{ "order": 4 }"#, "order"),
        (r#"{ "smooth": 2.5 }"#, "smooth"),
        (r#"{ "renumber": "fastest" }"#, "renumber"),
        (r#"{ "maxNodes": 1 }"#, "maxNodes"),
        (r#""fast""#, "options"),
    ] {
        let e = mesh_err(SQUARE, options);
        assert_eq!(get(&e, "option").as_string().as_deref(), Some(name), "{options}");
        assert_eq!(code_of(e), "BAD_OPTION");
    }
}

#[wasm_bindgen_test]
fn non_finite_spacing_is_bad_spacing() {
    let domain = js(r#"{ "boundary": ["M0 0 H1 V1 H0 Z"] }"#);
    Reflect::set(&domain, &"h".into(), &f64::NAN.into()).unwrap();
    let e = wasm::mesh(domain, JsValue::UNDEFINED, None).err().expect("an error");
    assert_eq!(code_of(e), "BAD_SPACING");
}

#[wasm_bindgen_test]
fn cyclic_domain_is_an_error_not_a_stack_overflow() {
    let domain = js(SQUARE);
    Reflect::set(&domain, &"again".into(), &domain).unwrap();
    let e = wasm::mesh(domain, JsValue::UNDEFINED, None).err().expect("an error");
    assert_eq!(code_of(e), "INVALID_DOMAIN");
}

const README_DOMAIN: &str =
    r#"{ "boundary": ["M0 0 H4 V4 H0 Z", "M3 2 A1 1 0 1 0 1 2 A1 1 0 1 0 3 2 Z"], "h": 0.2 }"#;
const README_OPTIONS: &str = r#"{ "order": 2, "minAngle": 25, "smooth": 5, "renumber": "sloan" }"#;

fn mesh_ok(domain: &str, options: &str) -> wasm::JsMesh {
    match wasm::mesh(js(domain), js(options), None) {
        Ok(m) => m,
        Err(e) => panic!("mesh failed: {:?}", get(&e, "message").as_string()),
    }
}

#[wasm_bindgen_test]
fn readme_domain_gives_consistent_typed_arrays() {
    let m = mesh_ok(README_DOMAIN, README_OPTIONS);
    let (n, ne) = (m.node_count(), m.element_count());
    assert_eq!(m.order(), 2);
    assert_eq!(m.coords().length(), 2 * n);
    assert_eq!(m.elements().length(), 6 * ne);
    assert_eq!(m.neighbors().length(), 3 * ne);
    assert_eq!(m.node_markers().length(), n);
    let open = m.neighbors().to_vec().iter().filter(|&&x| x == -1).count() as u32;
    assert_eq!(open * 3, m.boundary_edges().length(), "one boundary edge per side without neighbour");
    assert!(m.elements().to_vec().iter().all(|&v| v < n));
    m.inner().validate().expect("a valid mesh");
    assert_eq!(m.quality().length(), ne);
}

#[wasm_bindgen_test]
fn errors_leave_the_module_working() {
    for (domain, code) in [
        (r#"{ "boundary": ["M0 0 H4 V4 H0 Z", "M 3 2 A 1 1 0 1"], "h": 0.2 }"#, "INVALID_PATH"),
        (r#"{ "boundary": ["M0 0 L1 1 L1 0 L0 1 Z"], "h": 0.1 }"#, "SELF_INTERSECTION"),
        (r#"{ "boundary": ["M0 0 H1 V1 H0 Z"], "h": 0 }"#, "BAD_SPACING"),
        (r#"{ "boundry": ["M0 0 H1 V1 H0 Z"] }"#, "UNKNOWN_OPTION"),
    ] {
        assert_eq!(code_of(mesh_err(domain, "{}")), code, "{domain}");
        let m = mesh_ok(SQUARE, "{}");
        m.inner().validate().expect("the next mesh is valid");
    }
    let e = mesh_err(SQUARE, r#"{ "maxNodes": 10, "minAngle": 30 }"#);
    assert_eq!(code_of(e), "TOO_LARGE");
}

#[wasm_bindgen_test]
fn progress_reports_each_stage_in_order() {
    let f = js_sys::Function::new_with_args("p", "(globalThis.__p2stages ||= []).push(p.stage)");
    let m = wasm::mesh(js(README_DOMAIN), js(README_OPTIONS), Some(f)).unwrap_or_else(|_| panic!("mesh"));
    let stages: Vec<String> = js_sys::Array::from(&get(&js_sys::global().into(), "__p2stages"))
        .iter()
        .filter_map(|s| s.as_string())
        .collect();
    assert_eq!(stages, ["domain", "mesh", "renumber", "done"]);
    drop(m);
}

#[wasm_bindgen_test]
fn exports_and_pixels_in_the_browser() {
    let m = mesh_ok(README_DOMAIN, README_OPTIONS);
    let msh = m.to_msh(JsValue::UNDEFINED).unwrap_or_else(|_| panic!("toMsh"));
    assert!(msh.starts_with("$MeshFormat\n4.1"));
    let back = wasm::from_msh(&msh).unwrap_or_else(|_| panic!("fromMsh"));
    assert_eq!(back.elements().to_vec(), m.elements().to_vec());
    let px = m.render(40.0, 30.0, JsValue::UNDEFINED).unwrap_or_else(|_| panic!("render"));
    assert_eq!(px.length(), 40 * 30 * 4);
    let bad = m.render(40.0, 30.0, js(r#"{ "zoom": 2, "edgeColour": "red" }"#)).expect_err("a bad key");
    assert_eq!(code_of(bad), "UNKNOWN_OPTION");
    let json = m.to_json().unwrap_or_else(|_| panic!("toJSON"));
    assert_eq!(get(&json, "order").as_f64(), Some(2.0));
}
