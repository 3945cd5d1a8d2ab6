//! The JSON domain reader on arbitrary text (seeded with real domains and a dictionary of its
//! keys): a domain or a typed error, and a domain meshes or fails with a typed error.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    p2mesh_fuzz::check_domain_result(p2mesh::Domain::from_json(text));
});
