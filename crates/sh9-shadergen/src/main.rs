//! Generates the viewer's WebGL2 shaders and the uniform layout from the
//! WGSL, so that the WGSL files stay the only shader source:
//!
//! - `web/src/gpu/glsl.gen.ts`: GLSL ES 3.00 for WebGL2 (naga's GLSL back
//!   end) of `crates/sh9-render/src/shaders/sh9.wgsl` (the lit surface and
//!   the background draw) and of `web/src/gpu/background.wgsl` (the
//!   environment lookup), with the names naga gave the uniform blocks,
//!   samplers and attributes;
//! - `web/src/gpu/uniforms.gen.json`: the byte offsets and sizes of the
//!   uniform structs as naga lays them out, which the page's unit tests
//!   check its packing against.
//!
//! ```text
//! cargo run -p sh9-shadergen            # writes both files
//! cargo run -p sh9-shadergen -- --check # exit 1 when either is stale
//! ```
//!
//! `scripts/test.d/15-shaders.sh` runs `--check`.
#![forbid(unsafe_code)]

mod glsl;
mod layout;
mod module;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// A generated file: its path from the repository root and its text.
struct Generated {
    path: &'static str,
    text: String,
}

fn generate(root: &Path) -> Result<Vec<Generated>, String> {
    let sh9 = module::Source::read(root, module::SH9_WGSL)?;
    let background = module::Source::read(root, module::BACKGROUND_WGSL)?;
    Ok(vec![
        Generated {
            path: "web/src/gpu/glsl.gen.ts",
            text: glsl::typescript(&sh9, &background)?,
        },
        Generated {
            path: "web/src/gpu/uniforms.gen.json",
            text: layout::json(&[(&sh9, "Uniforms"), (&background, "Params")])?,
        },
    ])
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let check = match args.as_slice() {
        [] => false,
        [a] if a == "--check" => true,
        _ => {
            eprintln!("usage: sh9-shadergen [--check]");
            return ExitCode::from(2);
        }
    };
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let files = match generate(&root) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("sh9-shadergen: {e}");
            return ExitCode::FAILURE;
        }
    };
    let mut stale = 0;
    for f in &files {
        let path = root.join(f.path);
        let current = std::fs::read_to_string(&path).ok();
        if current.as_deref() == Some(f.text.as_str()) {
            if check {
                eprintln!("sh9-shadergen: {} is current with the WGSL", f.path);
            }
            continue;
        }
        if check {
            eprintln!(
                "sh9-shadergen: {} is stale (the WGSL changed): run `cargo run -p sh9-shadergen` and commit it",
                f.path
            );
            stale += 1;
        } else if let Err(e) = std::fs::write(&path, &f.text) {
            eprintln!("sh9-shadergen: {}: {e}", f.path);
            return ExitCode::FAILURE;
        } else {
            eprintln!("sh9-shadergen: wrote {}", f.path);
        }
    }
    if stale > 0 {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The committed files are what the WGSL generates now (the same check
    /// as `--check` in scripts/test.d/15-shaders.sh, here for `cargo test`).
    #[test]
    fn generated_files_are_current() {
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
        for f in generate(&root).unwrap() {
            let have = std::fs::read_to_string(root.join(f.path)).unwrap();
            assert!(
                have == f.text,
                "{} is stale: run `cargo run -p sh9-shadergen`",
                f.path
            );
        }
    }

    /// Every program names a uniform block and GLSL ES 3.00, and the GL
    /// coordinate adjustment is in each vertex shader.
    #[test]
    fn programs_are_webgl2_with_the_coordinate_adjustment() {
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
        let sh9 = module::Source::read(&root, module::SH9_WGSL).unwrap();
        let bg = module::Source::read(&root, module::BACKGROUND_WGSL).unwrap();
        let ts = glsl::typescript(&sh9, &bg).unwrap();
        assert_eq!(ts.matches("vertex: `#version 300 es").count(), 3);
        assert_eq!(ts.matches("fragment: `#version 300 es").count(), 3);
        assert_eq!(
            ts.matches("gl_Position.yz = vec2(-gl_Position.y").count(),
            3
        );
        assert!(ts.contains("Params_block_0Fragment"));
    }
}
