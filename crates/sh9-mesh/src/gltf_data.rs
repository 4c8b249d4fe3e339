//! The bytes behind a glTF document: its buffers (the GLB binary chunk, a
//! `data:` URI or a file next to the `.gltf`) and its encoded images. Files
//! are read through [`crate::refs`] (regular files in the mesh's folder,
//! within the load's byte budget); the `gltf` crate's own importer, which
//! reads any path it is given to the end, is not used.

use crate::error::MeshError;
use crate::limits::Budget;
use crate::refs::{self, Refusal};
use gltf::json::Root;
use std::path::Path;

/// Where external files are looked up: the mesh's folder, or none for a
/// document loaded from bytes alone.
pub(crate) type Folder<'a> = Option<&'a Path>;

/// The payload of a `data:` URI (RFC 2397), which glTF requires to be
/// base64 (glTF 2.0 section 3.6.1.2).
fn data_uri(uri: &str, budget: &mut Budget, what: &str) -> Result<Vec<u8>, String> {
    let (head, payload) = uri
        .split_once(',')
        .ok_or_else(|| format!("{what}: data URI without a ','"))?;
    if !head.ends_with(";base64") {
        return Err(format!("{what}: data URI is not base64"));
    }
    // Decoded size: 3 bytes per 4 characters, claimed before decoding.
    budget
        .take_bytes(payload.len() as u64 / 4 * 3, what)
        .map_err(|e| e.to_string())?;
    base64::decode(payload).map_err(|e| format!("{what}: bad base64 in data URI: {e}"))
}

/// The bytes a URI names: a `data:` payload or a file in the folder.
fn uri_bytes(
    uri: &str,
    folder: Folder,
    budget: &mut Budget,
    what: &str,
) -> Result<Vec<u8>, MeshError> {
    let file = budget.file.clone();
    if uri.starts_with("data:") {
        return data_uri(uri, budget, what).map_err(|r| MeshError::scene(&file, r));
    }
    let refused = |refusal| MeshError::Reference {
        file: file.clone(),
        reference: uri.to_string(),
        refusal,
    };
    if uri.contains("://") {
        return Err(refused(Refusal::NotAPath(
            "a URL; only relative file names are read",
        )));
    }
    let name = refs::percent_decode(uri).map_err(refused)?;
    let Some(folder) = folder else {
        return Err(MeshError::scene(
            &file,
            format!("{what} is the external file '{uri}', but the glTF was given as bytes without a folder"),
        ));
    };
    refs::read_reference(folder, &name, budget)
}

/// Every buffer's bytes, each exactly its `byteLength` long.
pub(crate) fn load_buffers(
    root: &Root,
    mut blob: Option<Vec<u8>>,
    folder: Folder,
    budget: &mut Budget,
) -> Result<Vec<Vec<u8>>, MeshError> {
    let file = budget.file.clone();
    let mut out = Vec::with_capacity(root.buffers.len());
    for (i, b) in root.buffers.iter().enumerate() {
        let what = format!("buffer {i}");
        let mut data = match (&b.uri, i) {
            (Some(uri), _) => uri_bytes(uri, folder, budget, &what)?,
            (None, 0) => blob.take().ok_or_else(|| {
                MeshError::scene(
                    &file,
                    "buffer 0 has no uri and there is no GLB binary chunk",
                )
            })?,
            (None, _) => {
                return Err(MeshError::scene(
                    &file,
                    format!("{what} has no uri (only the first buffer may be the GLB chunk)"),
                ))
            }
        };
        let want = b.byte_length.0;
        if (data.len() as u64) < want {
            return Err(MeshError::scene(
                &file,
                format!(
                    "{what} holds {} bytes, fewer than its byteLength {want}",
                    data.len()
                ),
            ));
        }
        data.truncate(want as usize);
        out.push(data);
    }
    Ok(out)
}

/// The encoded bytes of image `image` (PNG or JPEG, decoded by the caller).
/// A policy refusal or an exceeded budget is an error; a missing file or a
/// malformed URI is `Ok(Err(reason))`, a warning for the caller.
pub(crate) fn image_bytes(
    image: &gltf::Image,
    buffers: &[Vec<u8>],
    folder: Folder,
    budget: &mut Budget,
) -> Result<Result<Vec<u8>, String>, MeshError> {
    match image.source() {
        gltf::image::Source::View { view, .. } => {
            // In range: gltf_check checked the view against its buffer and
            // load_buffers made each buffer exactly byteLength long.
            let slice = buffers
                .get(view.buffer().index())
                .and_then(|b| b.get(view.offset()..view.offset() + view.length()));
            Ok(slice
                .map(<[u8]>::to_vec)
                .ok_or_else(|| "image buffer view outside its buffer".to_string()))
        }
        gltf::image::Source::Uri { uri, .. } => {
            let what = format!("image {}", image.index());
            match uri_bytes(uri, folder, budget, &what) {
                Ok(b) => Ok(Ok(b)),
                Err(MeshError::Reference {
                    refusal: Refusal::Unreadable(why),
                    ..
                }) => Ok(Err(why)),
                Err(e @ (MeshError::Reference { .. } | MeshError::Limit { .. })) => Err(e),
                Err(e) => Ok(Err(e.to_string())),
            }
        }
    }
}
