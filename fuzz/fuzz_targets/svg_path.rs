//! SVG path data: the bytes (lossily as UTF-8) become the one boundary path of a JSON domain.
//! Parsing must give a domain or a typed error; a parsed domain goes through the mesher with the
//! fuzz node cap and must give a valid mesh or a typed error that is not `Internal`.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let path = String::from_utf8_lossy(data);
    let value = serde_json::json!({ "boundary": [path] });
    p2mesh_fuzz::check_domain_result(p2mesh::Domain::from_value(&value));
});
