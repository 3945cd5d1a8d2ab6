//! Hostile input through the JS-facing API in headless Chromium (`wasm-pack test --headless
//! --chrome`): every value is built by JavaScript source (cycles, NaN, throwing getters and
//! callbacks, 1 MB strings) exactly as a page could pass it. Each call must throw a JS `Error`
//! with the expected `code` (or, for exceptions raised by the caller's own getters, any
//! exception) — never trap the instance — and after every one the same instance must still mesh
//! the unit square correctly.
#![cfg(target_arch = "wasm32")]

use js_sys::{Function, Reflect};
use p2mesh::wasm;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// Evaluates a JavaScript expression.
fn js(expr: &str) -> JsValue {
    Function::new_no_args(&format!("return ({expr});")).call0(&JsValue::NULL).expect("test JS")
}

/// Calls `wasm::mesh` from JavaScript inside `try`, so that an exception thrown by the caller's
/// own objects (a getter, a proxy) while the binding reads them unwinds to JS, as on a page.
/// Returns `Ok(node count)` or `Err(the thrown value)`.
fn mesh_from_js(domain: &JsValue, options: &JsValue, progress: &JsValue) -> Result<u32, JsValue> {
    let call = Closure::<dyn Fn(JsValue, JsValue, JsValue) -> Result<u32, JsValue>>::new(
        |d: JsValue, o: JsValue, p: JsValue| {
            let progress = p.dyn_into::<Function>().ok();
            let m = wasm::mesh(d, o, progress)?;
            m.validate()?;
            Ok(m.node_count())
        },
    );
    let wrapper = Function::new_with_args(
        "f, d, o, p",
        "try { return { ok: f(d, o, p) }; } catch (e) { return { err: e }; }",
    );
    let args = js_sys::Array::of4(call.as_ref(), domain, options, progress);
    let result = wrapper.apply(&JsValue::NULL, &args).expect("the wrapper catches everything");
    if Reflect::has(&result, &"err".into()).unwrap() {
        return Err(Reflect::get(&result, &"err".into()).unwrap());
    }
    Ok(Reflect::get(&result, &"ok".into()).unwrap().as_f64().unwrap() as u32)
}

fn code(e: &JsValue) -> Option<String> {
    Reflect::get(e, &"code".into()).ok().and_then(|c| c.as_string())
}

/// The instance still works: the unit square with h = 0.25 meshes and validates.
fn still_meshes(after: &str) {
    let n = mesh_from_js(
        &js(r#"{ boundary: ["M0 0 H1 V1 H0 Z"], h: 0.25 }"#),
        &JsValue::UNDEFINED,
        &JsValue::UNDEFINED,
    )
    .unwrap_or_else(|e| panic!("after {after}: the instance no longer meshes: {e:?}"));
    assert!(n >= 16, "after {after}: {n} nodes");
}

const SQUARE: &str = r#"["M0 0 H1 V1 H0 Z"]"#;

#[wasm_bindgen_test]
fn hostile_domains_throw_their_code_and_leave_the_instance_working() {
    let cases: Vec<(String, &[&str])> = vec![
        ("undefined".into(), &["INVALID_DOMAIN"]),
        ("null".into(), &["INVALID_DOMAIN"]),
        ("42".into(), &["INVALID_DOMAIN"]),
        ("'not json'".into(), &["INVALID_DOMAIN"]),
        ("[]".into(), &["INVALID_DOMAIN"]),
        ("{}".into(), &["INVALID_DOMAIN"]),
        ("{ boundary: [] }".into(), &["INVALID_DOMAIN"]),
        ("() => 1".into(), &["INVALID_DOMAIN"]),
        ("{ boundary: [Symbol('x')] }".into(), &["INVALID_DOMAIN"]),
        ("{ boundary: [123n] }".into(), &["INVALID_DOMAIN"]),
        // A cycle: the boundary contains the domain itself.
        (
            "(() => { const o = { boundary: [] }; o.boundary.push(o); return o; })()".into(),
            &["INVALID_DOMAIN"],
        ),
        // 100 000 nested arrays.
        (
            "(() => { let a = []; for (let i = 0; i < 100000; i++) a = [a]; return { boundary: a }; })()"
                .into(),
            &["INVALID_DOMAIN"],
        ),
        // Non-finite numbers JSON cannot carry but JS objects can.
        ("{ boundary: [{ points: [[0, 0], [1, 0], [NaN, 1]] }] }".into(), &["NON_FINITE", "INVALID_DOMAIN"]),
        (
            "{ boundary: [{ points: [[0, 0], [Infinity, 0], [0, 1]] }] }".into(),
            &["NON_FINITE", "INVALID_DOMAIN"],
        ),
        (
            "{ boundary: [{ points: new Float64Array([0, 0, 1, 0, 0, NaN]) }] }".into(),
            &["NON_FINITE", "INVALID_DOMAIN"],
        ),
        (format!("{{ boundary: {SQUARE}, h: Infinity }}"), &["BAD_SPACING"]),
        (format!("{{ boundary: {SQUARE}, h: -0 }}"), &["BAD_SPACING"]),
        (format!("{{ boundary: {SQUARE}, h: 5e-324 }}"), &["TOO_LARGE"]),
        (format!("{{ boundary: {SQUARE}, h: 1e-9 }}"), &["TOO_LARGE"]),
        (format!("{{ boundary: {SQUARE}, hh: 1 }}"), &["UNKNOWN_OPTION"]),
        ("{ boundary: ['M 0 0 L 1e61 0 L 0 1 Z'] }".into(), &["OUT_OF_RANGE"]),
        ("{ boundary: ['M0 0 L1 1 L1 0 L0 1 Z'] }".into(), &["SELF_INTERSECTION"]),
        ("{ boundary: ['M0 0 H1 V1 H0 Z', 'M1 1 H2 V2 H1 Z'] }".into(), &["SELF_INTERSECTION"]),
        ("{ boundary: ['M0 0 L1 0 L2 0 Z'] }".into(), &["DEGENERATE_LOOP"]),
        ("{ boundary: ['M 0 0 L 1 0 X 5'] }".into(), &["INVALID_PATH"]),
        ("{ boundary: ['M 0 0 L 1 0 L 0 1 Z ' + '#'.repeat(1 << 20)] }".into(), &["INVALID_PATH"]),
        ("{ boundary: ['M0 0L1 0L0 1Z'.repeat(2000)] }".into(), &["SELF_INTERSECTION"]),
        (
            "{ boundary: ['M 1 2 '.repeat(150000)] }".into(),
            &["DEGENERATE_LOOP", "INVALID_PATH", "INVALID_DOMAIN"],
        ),
        ("'{\"boundary\": [' + '['.repeat(100000)".into(), &["INVALID_DOMAIN"]),
    ];
    for (expr, want) in &cases {
        let label = &expr[..expr.len().min(90)];
        match mesh_from_js(&js(expr), &JsValue::UNDEFINED, &JsValue::UNDEFINED) {
            Ok(n) => panic!("{label}: expected {want:?}, got a mesh of {n} nodes"),
            Err(e) => {
                assert!(e.is_instance_of::<js_sys::Error>(), "{label}: threw a non-Error {e:?}");
                let c = code(&e);
                assert!(
                    c.as_deref().is_some_and(|c| want.contains(&c)),
                    "{label}: code {c:?}, expected {want:?}"
                );
            }
        }
        still_meshes(label);
    }
}

#[wasm_bindgen_test]
fn hostile_options_throw_their_code() {
    let domain = js(&format!("{{ boundary: {SQUARE}, h: 0.25 }}"));
    for (expr, want) in [
        ("'fast'", "BAD_OPTION"),
        ("[1, 2]", "BAD_OPTION"),
        ("{ minAngle: NaN }", "BAD_OPTION"),
        ("{ minAngle: 35 }", "BAD_OPTION"),
        ("{ maxNodes: 1e20 }", "BAD_OPTION"),
        ("{ maxNodes: -1 }", "BAD_OPTION"),
        ("{ maxNodes: 2.5 }", "BAD_OPTION"),
        ("{ smooth: 1e9 }", "BAD_OPTION"),
        ("{ order: '2' }", "BAD_OPTION"),
        ("{ alpha: Infinity }", "BAD_OPTION"),
        ("{ maxArea: 0 }", "BAD_OPTION"),
        ("{ maxArea: NaN }", "BAD_OPTION"),
        ("{ renumber: 42 }", "BAD_OPTION"),
        ("{ smoth: 2 }", "UNKNOWN_OPTION"),
        ("{ maxArea: 1e-30 }", "TOO_LARGE"),
        ("{ maxNodes: 10 }", "TOO_LARGE"),
        ("{ maxWork: 10 }", "WORK_BUDGET"),
        ("{ maxWork: -1 }", "BAD_OPTION"),
        ("{ maxWork: 1e300 }", "BAD_OPTION"),
    ] {
        match mesh_from_js(&domain, &js(expr), &JsValue::UNDEFINED) {
            Ok(n) => panic!("{expr}: expected {want}, got a mesh of {n} nodes"),
            Err(e) => assert_eq!(code(&e).as_deref(), Some(want), "{expr}: {e:?}"),
        }
        still_meshes(expr);
    }
}

/// Exceptions raised by the caller's own code while the binding runs: a throwing getter on the
/// domain or the options, a proxy that throws on every trap, a progress callback that throws.
/// The exception may reach the caller (it is theirs) but the instance must survive it.
#[wasm_bindgen_test]
fn exceptions_from_the_callers_objects_do_not_break_the_instance() {
    let square = format!("{{ boundary: {SQUARE}, h: 0.25 }}");
    let throwing = [
        (js("{ get boundary() { throw new Error('hostile getter'); } }"), JsValue::UNDEFINED),
        (js("new Proxy({}, { ownKeys() { throw new Error('hostile proxy'); } })"), JsValue::UNDEFINED),
        (js(r#"{ boundary: [{ get path() { throw new Error('deep getter'); } }] }"#), JsValue::UNDEFINED),
        (js(&square), js("{ get minAngle() { throw new Error('hostile option'); } }")),
        (js(&square), js("new Proxy({}, { ownKeys() { throw new Error('hostile options proxy'); } })")),
    ];
    for (k, (domain, options)) in throwing.iter().enumerate() {
        let r = mesh_from_js(domain, options, &JsValue::UNDEFINED);
        assert!(r.is_err(), "case {k}: a mesh from an object that throws when read");
        still_meshes(&format!("throwing case {k}"));
    }
    // A progress callback that throws is ignored: the mesh is made.
    let progress = js("() => { throw new Error('hostile progress'); }");
    let n = mesh_from_js(&js(&square), &JsValue::UNDEFINED, &progress).expect("progress errors are ignored");
    assert!(n >= 16);
    still_meshes("throwing progress callback");
}

/// Legal but hard inputs through the binding: each meshes and validates (6-node too).
#[wasm_bindgen_test]
fn hard_legal_inputs_mesh_and_validate() {
    for expr in [
        "{ boundary: ['M 0 0 L 1 0 L 1 1 L 0.5000005 1 L 0.5000005 0.5 L 0.4999995 0.5 L 0.4999995 1 L 0 1 Z'], h: 0.05 }",
        "{ boundary: ['M 0 0 L 1 0 L 0.9998476951563913 0.01745240643728351 Z'], h: 0.05 }",
        "{ boundary: ['M 1e12 1e12 h 1 v 1 h -1 Z'], h: 0.05 }",
        "{ boundary: ['M 0 0 h 1e-30 v 1e-30 h -1e-30 Z'], h: 1e-31 }",
        "{ boundary: ['M 0 0 h 1e30 v 1e30 h -1e30 Z'], h: 1e29 }",
        "{ boundary: ['M0 0 H4 V4 H0 Z', 'M1.5 2 a 0.5 0.5 0 1 0 1 0 a 0.5 0.5 0 1 0 -1 0 Z'], h: 0.2 }",
    ] {
        for options in ["{}", "{ order: 2 }", "{ minAngle: 34, smooth: 10, smoothBoundary: true }"] {
            let r = mesh_from_js(&js(expr), &js(options), &JsValue::UNDEFINED);
            assert!(r.is_ok(), "{expr} with {options}: {:?}", r.err().map(|e| code(&e)));
        }
        still_meshes(expr);
    }
}
