//! The library's elementary functions all go through `geometry::math` (pure-Rust `libm`), so that
//! a mesh has the same bits natively and in wasm; `tests/js/native.test.mjs` compares the two on
//! the fixtures, and this scan keeps a platform call (`x.sin()`, `y.atan2(x)`, …) from creeping
//! back into code paths the fixtures do not reach. Test modules (`#[cfg(test)]` to the end of a
//! file) may compare against the platform's functions and are not scanned.

use std::fs;
use std::path::Path;

/// `f64` methods that call the platform's C library (the correctly rounded `sqrt`, `abs`,
/// `floor`, `mul_add`… are the same everywhere and not listed).
const PLATFORM: &[&str] = &[
    "sin", "cos", "tan", "sin_cos", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "asinh",
    "acosh", "atanh", "exp", "exp2", "exp_m1", "ln", "ln_1p", "log", "log2", "log10", "powf", "hypot",
    "cbrt",
];

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in fs::read_dir(dir).expect("src is readable") {
        let path = entry.expect("a directory entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

#[test]
fn no_platform_math_outside_geometry_math() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    assert!(files.len() > 20, "the scan sees the sources ({} files)", files.len());
    let mut found = Vec::new();
    for file in &files {
        if file.ends_with("geometry/math.rs") {
            continue;
        }
        let text = fs::read_to_string(file).expect("a source file");
        for (n, line) in text.lines().enumerate() {
            if line.trim_start().starts_with("#[cfg(test)]") {
                break;
            }
            let code = line.split("//").next().unwrap_or("");
            for f in PLATFORM {
                if code.contains(&format!(".{f}(")) {
                    found.push(format!("{}:{}: .{f}( in `{}`", file.display(), n + 1, line.trim()));
                }
            }
        }
    }
    assert!(found.is_empty(), "use geometry::math instead:\n{}", found.join("\n"));
}
