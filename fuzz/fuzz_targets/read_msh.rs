//! The Gmsh MSH importer on arbitrary text: a mesh that passes `Mesh::validate` or a typed error
//! (never `Internal`, never a panic).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    match p2mesh::read_msh(&text) {
        Ok(m) => {
            if let Err(e) = m.validate() {
                panic!("read_msh returned a mesh that does not validate: {e}");
            }
        }
        Err(p2mesh::Error::Internal { message }) => panic!("internal error: {message}"),
        Err(_) => {}
    }
});
