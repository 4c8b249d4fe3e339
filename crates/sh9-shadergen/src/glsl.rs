//! GLSL ES 3.00 (WebGL2) from the WGSL by naga's GLSL back end, written as a
//! TypeScript module for `web/src/gpu/webgl2.ts`.
//!
//! naga writes each entry point as its own shader and names the resources
//! itself: a uniform buffer becomes a block (`Uniforms_block_0Vertex`, one
//! name per stage), a texture and its sampler one `sampler2D`, a vertex input
//! `_p2vs_location0`. The module records those names with the WGSL binding
//! each stands for, so the WebGL2 path binds by binding number and never
//! spells a generated name.
//!
//! Options, as wgpu's own GL back end uses them: `ADJUST_COORDINATE_SPACE`
//! flips clip-space y and maps z from WebGPU's [0, 1] to GL's [-1, 1], so a
//! target's row 0 is the image's top row as in WebGPU and `@builtin(position)`
//! (gl_FragCoord) counts rows from the top; the flip reverses the winding, so
//! the host sets `frontFace(CW)` and presents the target flipped.

use std::fmt::Write as _;

use naga::back::glsl::{Options, PipelineOptions, Version, WriterFlags};
use naga::proc::BoundsCheckPolicies;
use naga::ShaderStage;

use crate::module::Source;

/// A generated program: a vertex and a fragment entry point.
struct Program<'a> {
    /// The TypeScript constant.
    name: &'static str,
    doc: &'static str,
    vertex: (&'a Source, &'static str),
    fragment: (&'a Source, &'static str),
}

/// One stage's GLSL and the names naga chose, each with its WGSL binding.
struct Stage {
    glsl: String,
    blocks: Vec<(String, u32)>,
    samplers: Vec<(String, u32)>,
}

fn stage(src: &Source, entry: &str, shader_stage: ShaderStage) -> Result<Stage, String> {
    let options = Options {
        version: Version::Embedded {
            version: 300,
            is_webgl: true,
        },
        writer_flags: WriterFlags::ADJUST_COORDINATE_SPACE,
        ..Options::default()
    };
    let pipeline = PipelineOptions {
        shader_stage,
        entry_point: entry.to_string(),
        multiview: None,
    };
    let (module, info) = src.only(entry)?;
    let mut glsl = String::new();
    let err = |e: naga::back::glsl::Error| format!("{}: {entry}: GLSL: {e}", src.path);
    let mut writer = naga::back::glsl::Writer::new(
        &mut glsl,
        &module,
        &info,
        &options,
        &pipeline,
        BoundsCheckPolicies::default(),
    )
    .map_err(err)?;
    let reflection = writer.write().map_err(err)?;
    let binding = |h: naga::Handle<naga::GlobalVariable>| -> Result<u32, String> {
        match &module.global_variables[h].binding {
            Some(b) if b.group == 0 => Ok(b.binding),
            _ => Err(format!(
                "{}: {entry}: a resource outside @group(0), which WebGL2 binding here does not handle",
                src.path
            )),
        }
    };
    let mut blocks = Vec::new();
    for (h, name) in &reflection.uniforms {
        blocks.push((name.clone(), binding(*h)?));
    }
    let mut samplers = Vec::new();
    for (name, m) in &reflection.texture_mapping {
        samplers.push((name.clone(), binding(m.texture)?));
    }
    blocks.sort();
    samplers.sort();
    Ok(Stage {
        glsl,
        blocks,
        samplers,
    })
}

/// A GLSL source as a template literal (naga writes no backquote, `${` or
/// backslash; refused if it ever does rather than escaped wrongly).
fn literal(glsl: &str) -> Result<String, String> {
    if glsl.contains('`') || glsl.contains("${") || glsl.contains('\\') {
        return Err("naga's GLSL contains a character a template literal would change".into());
    }
    Ok(format!("`{glsl}`"))
}

fn entries(list: &[(String, u32)]) -> String {
    let items: Vec<String> = list
        .iter()
        .map(|(n, b)| format!("{{ name: '{n}', binding: {b} }}"))
        .collect();
    format!("[{}]", items.join(", "))
}

fn program(out: &mut String, p: &Program) -> Result<(), String> {
    let vs = stage(p.vertex.0, p.vertex.1, ShaderStage::Vertex)?;
    let fs = stage(p.fragment.0, p.fragment.1, ShaderStage::Fragment)?;
    let mut blocks = vs.blocks.clone();
    blocks.extend(fs.blocks.iter().cloned());
    let mut samplers = vs.samplers.clone();
    samplers.extend(fs.samplers.iter().cloned());
    let _ = writeln!(out, "\n/** {} */", p.doc);
    let _ = writeln!(out, "export const {}: GlslProgram = {{", p.name);
    let _ = writeln!(
        out,
        "  entryPoints: '{}:{} + {}:{}',",
        p.vertex.0.path, p.vertex.1, p.fragment.0.path, p.fragment.1
    );
    let _ = writeln!(out, "  blocks: {},", entries(&blocks));
    let _ = writeln!(out, "  samplers: {},", entries(&samplers));
    let _ = writeln!(out, "  vertex: {},", literal(&vs.glsl)?);
    let _ = writeln!(out, "  fragment: {},", literal(&fs.glsl)?);
    let _ = writeln!(out, "}};");
    Ok(())
}

const HEADER: &str = "\
// GENERATED FILE, do not edit: `cargo run -p sh9-shadergen` writes it from
// crates/sh9-render/src/shaders/sh9.wgsl and web/src/gpu/background.wgsl
// with naga's GLSL back end (GLSL ES 3.00, WebGL2, ADJUST_COORDINATE_SPACE:
// clip y flipped and z mapped to [-1, 1], so render targets hold the image
// top row first, as in WebGPU). scripts/test.d/15-shaders.sh fails when it
// is stale. The names are naga's; each comes with the WGSL @binding (group 0)
// it stands for.

/** A WebGL2 program: naga's GLSL for two WGSL entry points. */
export interface GlslProgram {
  /** The WGSL entry points it was generated from. */
  readonly entryPoints: string;
  /** Uniform blocks (one per stage that reads the buffer). */
  readonly blocks: readonly { readonly name: string; readonly binding: number }[];
  /** Samplers: the texture's binding (a sampled texture and its sampler are one sampler2D). */
  readonly samplers: readonly { readonly name: string; readonly binding: number }[];
  readonly vertex: string;
  readonly fragment: string;
}
";

/// The whole module.
pub fn typescript(sh9: &Source, background: &Source) -> Result<String, String> {
    let programs = [
        Program {
            name: "SURFACE",
            doc: "The lit surface: sh9.wgsl vs_main + fs_main (attributes at locations 0, 1, 2: position, normal, uv).",
            vertex: (sh9, "vs_main"),
            fragment: (sh9, "fs_main"),
        },
        Program {
            name: "BACKGROUND",
            doc: "The background draw: sh9.wgsl vs_background + fs_background (one texel of background_tex per pixel).",
            vertex: (sh9, "vs_background"),
            fragment: (sh9, "fs_background"),
        },
        Program {
            name: "ENV_LOOKUP",
            doc: "The environment lookup into background_tex: sh9.wgsl vs_background + background.wgsl fs_env.",
            vertex: (sh9, "vs_background"),
            fragment: (background, "fs_env"),
        },
    ];
    let mut out = String::from(HEADER);
    for p in &programs {
        program(&mut out, p)?;
    }
    Ok(out)
}
