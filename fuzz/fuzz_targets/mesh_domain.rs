//! The full pipeline on small hostile domains (see `p2mesh_fuzz::decode` for the byte layout):
//! every input gives a mesh that passes the checks of `p2mesh_fuzz::check_mesh`, or a typed
//! error that is not `Internal`. Set `P2MESH_FUZZ_SHOW=1` to print the decoded domain.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let case = p2mesh_fuzz::decode(data);
    if std::env::var_os("P2MESH_FUZZ_SHOW").is_some() {
        eprintln!("{:?}\n{:?}", case.domain, case.options);
    }
    match p2mesh::mesh(&case.domain, &case.options) {
        Ok(m) => {
            if let Err(why) = p2mesh_fuzz::check_mesh(&case.domain, &case.options, &m) {
                panic!("bad mesh: {why}");
            }
        }
        Err(p2mesh::Error::Internal { message }) => panic!("internal error: {message}"),
        Err(_) => {}
    }
});
