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
        (r#"{ "renumber": "best" }"#, "renumber"),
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
