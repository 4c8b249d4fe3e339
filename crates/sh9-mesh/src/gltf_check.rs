//! Checks of a glTF document's ranges and types before the `gltf` crate
//! validates it or reads a byte through it. gltf 1.4 trusts the file in
//! places: `Document::from_json` indexes a primitive's POSITION accessor
//! unchecked, the accessor readers compute `offset + stride * (count - 1)`
//! unchecked and slice buffer data with it, and an image's buffer view is
//! sliced as given. So every range the readers will use is checked here,
//! against the glTF 2.0 specification (section 3.6 "Binary Data Storage"):
//!
//! - a buffer view lies inside its buffer: `byteOffset + byteLength <=
//!   buffer.byteLength`, and its `byteStride`, if any, is 4..=252;
//! - an accessor lies inside its view: `byteOffset + (count - 1) * stride +
//!   elementSize <= view.byteLength`, with `stride >= elementSize` and
//!   `count >= 1`; likewise the two arrays of a sparse accessor;
//! - a primitive's POSITION and NORMAL are `FLOAT` `VEC3`, TEXCOORD_n is
//!   `VEC2` of `FLOAT`, `UNSIGNED_BYTE` or `UNSIGNED_SHORT`, and `indices`
//!   is a `SCALAR` of `UNSIGNED_BYTE`, `UNSIGNED_SHORT` or `UNSIGNED_INT`;
//! - an image has a `uri` or a `bufferView`, and a `mimeType` with a view.
//!
//! Arithmetic is in u128, so no claimed size (up to 2^64) overflows.

use gltf::json::accessor::{ComponentType, Type};
use gltf::json::mesh::Semantic;
use gltf::json::validation::Checked;
use gltf::json::Root;

/// The GLB header's total length, which gltf 1.4 reduces by the 12 header
/// bytes unchecked (`Glb::from_slice`, binary.rs:252: a panic in a debug
/// build, found by the mutation run). Bytes that do not start with the GLB
/// magic are JSON and pass.
pub(crate) fn check_glb_header(bytes: &[u8]) -> Result<(), String> {
    if bytes.len() < 12 || &bytes[..4] != b"glTF" {
        return Ok(());
    }
    let length = u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]);
    if length < 12 {
        return Err(format!(
            "GLB header claims a total length of {length} bytes, less than the 12-byte header"
        ));
    }
    Ok(())
}

/// The first problem found, worded for "{file}: {problem}".
pub(crate) fn check(root: &Root) -> Result<(), String> {
    for (i, v) in root.buffer_views.iter().enumerate() {
        let b = root.buffers.get(v.buffer.value()).ok_or_else(|| {
            format!(
                "buffer view {i} refers to buffer {} of {}",
                v.buffer.value(),
                root.buffers.len()
            )
        })?;
        let end = u128::from(v.byte_offset.map_or(0, |o| o.0)) + u128::from(v.byte_length.0);
        if end > u128::from(b.byte_length.0) {
            return Err(format!(
                "buffer view {i} ends at byte {end}, past the end of buffer {} ({} bytes)",
                v.buffer.value(),
                b.byte_length.0
            ));
        }
        if let Some(s) = v.byte_stride {
            if !(4..=252).contains(&s.0) {
                return Err(format!(
                    "buffer view {i} has byteStride {}, outside 4..=252",
                    s.0
                ));
            }
        }
    }
    for i in 0..root.accessors.len() {
        check_accessor(root, i)?;
    }
    for (mi, mesh) in root.meshes.iter().enumerate() {
        for (pi, prim) in mesh.primitives.iter().enumerate() {
            let at = format!("mesh {mi} primitive {pi}");
            for (semantic, a) in &prim.attributes {
                let what = match semantic {
                    Checked::Valid(Semantic::Positions) => "POSITION".to_string(),
                    Checked::Valid(Semantic::Normals) => "NORMAL".to_string(),
                    Checked::Valid(Semantic::TexCoords(n)) => format!("TEXCOORD_{n}"),
                    _ => "an attribute".to_string(),
                };
                let kind = accessor_kind(root, a.value(), &at, &what)?;
                let ok = match semantic {
                    Checked::Valid(Semantic::Positions | Semantic::Normals) => {
                        kind == (ComponentType::F32, Type::Vec3)
                    }
                    Checked::Valid(Semantic::TexCoords(_)) => {
                        kind.1 == Type::Vec2
                            && matches!(
                                kind.0,
                                ComponentType::F32 | ComponentType::U8 | ComponentType::U16
                            )
                    }
                    _ => true,
                };
                if !ok {
                    return Err(format!(
                        "{at}: {what} is accessor {} of {}, which is not allowed (glTF 2.0 3.7.2.1)",
                        a.value(),
                        describe(kind)
                    ));
                }
            }
            if let Some(a) = &prim.indices {
                let kind = accessor_kind(root, a.value(), &at, "indices")?;
                let ok = kind.1 == Type::Scalar
                    && matches!(
                        kind.0,
                        ComponentType::U8 | ComponentType::U16 | ComponentType::U32
                    );
                if !ok {
                    return Err(format!(
                        "{at}: indices are accessor {} of {}; indices must be unsigned integer scalars",
                        a.value(),
                        describe(kind)
                    ));
                }
            }
        }
    }
    for (i, img) in root.images.iter().enumerate() {
        // gltf 1.4's `Image::source` unwraps the uri when there is no
        // buffer view, and the mimeType when there is one (image.rs:125,
        // 128: a panic found by the coverage-guided run). glTF 2.0 5.18:
        // an image has a `uri` or a `bufferView`, and `mimeType` with the
        // latter.
        match (&img.buffer_view, &img.uri, &img.mime_type) {
            (None, None, _) => return Err(format!("image {i} has neither a uri nor a bufferView")),
            (Some(_), _, None) => {
                return Err(format!(
                    "image {i} has a bufferView but no mimeType (glTF 2.0 5.18)"
                ))
            }
            _ => {}
        }
        if let Some(v) = &img.buffer_view {
            if v.value() >= root.buffer_views.len() {
                return Err(format!(
                    "image {i} refers to buffer view {} of {}",
                    v.value(),
                    root.buffer_views.len()
                ));
            }
        }
    }
    Ok(())
}

fn describe((c, t): (ComponentType, Type)) -> String {
    let c = match c {
        ComponentType::I8 => "BYTE",
        ComponentType::U8 => "UNSIGNED_BYTE",
        ComponentType::I16 => "SHORT",
        ComponentType::U16 => "UNSIGNED_SHORT",
        ComponentType::U32 => "UNSIGNED_INT",
        ComponentType::F32 => "FLOAT",
    };
    let t = match t {
        Type::Scalar => "SCALAR",
        Type::Vec2 => "VEC2",
        Type::Vec3 => "VEC3",
        Type::Vec4 => "VEC4",
        Type::Mat2 => "MAT2",
        Type::Mat3 => "MAT3",
        Type::Mat4 => "MAT4",
    };
    format!("{c} {t}")
}

/// The component type and type of accessor `a`, which a primitive uses.
fn accessor_kind(
    root: &Root,
    a: usize,
    at: &str,
    what: &str,
) -> Result<(ComponentType, Type), String> {
    let acc = root.accessors.get(a).ok_or_else(|| {
        format!(
            "{at}: {what} refers to accessor {a} of {}",
            root.accessors.len()
        )
    })?;
    match (acc.component_type, acc.type_) {
        (Checked::Valid(c), Checked::Valid(t)) => Ok((c.0, t)),
        _ => Err(format!("accessor {a} has an unknown componentType or type")),
    }
}

fn component_size(c: ComponentType) -> u64 {
    match c {
        ComponentType::I8 | ComponentType::U8 => 1,
        ComponentType::I16 | ComponentType::U16 => 2,
        ComponentType::U32 | ComponentType::F32 => 4,
    }
}

/// Bytes of one element (matrices without their column padding, which
/// only makes the check stricter than the readers need).
fn element_size(c: ComponentType, t: Type) -> u64 {
    component_size(c) * t.multiplicity() as u64
}

fn check_accessor(root: &Root, i: usize) -> Result<(), String> {
    let acc = &root.accessors[i];
    let (c, t) = match (acc.component_type, acc.type_) {
        (Checked::Valid(c), Checked::Valid(t)) => (c.0, t),
        _ => return Err(format!("accessor {i} has an unknown componentType or type")),
    };
    let elem = element_size(c, t);
    let count = acc.count.0;
    if count == 0 {
        return Err(format!("accessor {i} has count 0 (glTF 2.0 requires >= 1)"));
    }
    if let Some(v) = &acc.buffer_view {
        let off = acc.byte_offset.map_or(0, |o| o.0);
        check_range(root, v.value(), off, count, elem, &format!("accessor {i}"))?;
    }
    if let Some(s) = &acc.sparse {
        let n = s.count.0;
        if n == 0 || n > count {
            return Err(format!(
                "accessor {i}: sparse count {n} is not in 1..={count}"
            ));
        }
        let isize = match s.indices.component_type {
            Checked::Valid(ic)
                if matches!(
                    ic.0,
                    ComponentType::U8 | ComponentType::U16 | ComponentType::U32
                ) =>
            {
                component_size(ic.0)
            }
            _ => {
                return Err(format!(
                    "accessor {i}: sparse indices are not unsigned integers"
                ))
            }
        };
        let what = format!("accessor {i} sparse indices");
        check_range(
            root,
            s.indices.buffer_view.value(),
            s.indices.byte_offset.0,
            n,
            isize,
            &what,
        )?;
        let what = format!("accessor {i} sparse values");
        check_range(
            root,
            s.values.buffer_view.value(),
            s.values.byte_offset.0,
            n,
            elem,
            &what,
        )?;
    }
    Ok(())
}

/// `count` elements of `elem` bytes from `offset` in view `v` (with its
/// stride, else tightly packed) lie inside the view.
fn check_range(
    root: &Root,
    v: usize,
    offset: u64,
    count: u64,
    elem: u64,
    what: &str,
) -> Result<(), String> {
    let view = root.buffer_views.get(v).ok_or_else(|| {
        format!(
            "{what} refers to buffer view {v} of {}",
            root.buffer_views.len()
        )
    })?;
    let stride = view.byte_stride.map_or(elem, |s| s.0 as u64);
    if stride < elem {
        return Err(format!(
            "{what}: elements of {elem} bytes in buffer view {v} with byteStride {stride}"
        ));
    }
    let end = u128::from(offset) + u128::from(count - 1) * u128::from(stride) + u128::from(elem);
    if end > u128::from(view.byte_length.0) {
        return Err(format!(
            "{what}: {count} elements end at byte {end}, past the end of buffer view {v} ({} bytes)",
            view.byte_length.0
        ));
    }
    Ok(())
}
