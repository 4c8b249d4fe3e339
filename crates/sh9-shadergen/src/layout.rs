//! The byte layout of uniform structs as naga computes it (WGSL's uniform
//! address-space rules, which the std140 blocks of the GLSL match).

use naga::proc::Layouter;
use serde_json::{json, Value};

use crate::module::Source;

/// One JSON document: for each (source, struct), its size and each member's
/// name, offset and size in bytes.
pub fn json(structs: &[(&Source, &str)]) -> Result<String, String> {
    let mut out = serde_json::Map::new();
    out.insert(
        "_generated".into(),
        json!("by crates/sh9-shadergen from the WGSL (naga's layouter); do not edit: cargo run -p sh9-shadergen"),
    );
    for (src, name) in structs {
        out.insert(name.to_string(), layout_of(src, name)?);
    }
    let mut text = serde_json::to_string_pretty(&Value::Object(out)).map_err(|e| e.to_string())?;
    text.push('\n');
    Ok(text)
}

fn layout_of(src: &Source, name: &str) -> Result<Value, String> {
    let mut layouter = Layouter::default();
    layouter
        .update(src.module.to_ctx())
        .map_err(|e| format!("{}: layout: {e}", src.path))?;
    let ty = src.struct_type(name)?;
    let naga::TypeInner::Struct { members, span } = &src.module.types[ty].inner else {
        return Err(format!("{}: {name} is not a struct", src.path));
    };
    let members: Vec<Value> = members
        .iter()
        .map(|m| {
            json!({
                "name": m.name.as_deref().unwrap_or(""),
                "offset": m.offset,
                "size": layouter[m.ty].size,
            })
        })
        .collect();
    Ok(json!({ "source": src.path, "size": span, "members": members }))
}
