//! Renders the demo benchmark's plate (about 20 000 elements, 800 × 600, quality fill) for
//! profiling the renderer under callgrind:
//! `cargo run --release --example render_plate -- [order] [repeats]`.
use p2mesh::{mesh, render_rgba, Domain, Options, RenderStyle};
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let order: u8 = args.next().and_then(|s| s.parse().ok()).unwrap_or(1);
    let repeats: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(1);
    let plate = r#"{ "boundary": ["M0 0 H4 V4 H0 Z", "M3 2 A1 1 0 1 0 1 2 A1 1 0 1 0 3 2 Z"], "h": 0.042 }"#;
    let domain = Domain::from_json(plate).expect("the plate parses");
    let m = mesh(&domain, &Options::default().with_order(order)).expect("the plate meshes");
    let style = RenderStyle::default();
    let t = Instant::now();
    let mut checksum = 0u64;
    for _ in 0..repeats {
        let img = render_rgba(&m, 800, 600, &style).expect("the plate renders");
        checksum = img.iter().fold(checksum, |h, &b| h.wrapping_mul(31).wrapping_add(b as u64));
    }
    let dt = t.elapsed().as_secs_f64() / repeats as f64;
    if let Ok(path) = std::env::var("RENDER_PLATE_OUT") {
        // Raw RGBA, 800 × 600 (e.g. `convert -size 800x600 -depth 8 rgba:FILE out.png`).
        let img = render_rgba(&m, 800, 600, &style).expect("the plate renders");
        std::fs::write(path, img).expect("the image is written");
    }
    println!(
        "{} elements, order {order}: {:.2} ms per render, checksum {checksum:016x}",
        m.element_count(),
        dt * 1e3
    );
}
