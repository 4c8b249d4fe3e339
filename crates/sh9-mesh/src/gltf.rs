//! glTF 2.0 scenes (`.gltf` + external files, or binary `.glb`) through the
//! `gltf` crate.
//!
//! Read: the default scene (else the first; else every root node), node
//! transforms (composed down the hierarchy; instanced meshes are drawn once
//! per node), triangle primitives with POSITION, NORMAL (smooth normals are
//! computed when absent), the texture coordinate set the base colour texture
//! names (TEXCOORD_0 normally), `baseColorFactor` and `baseColorTexture`
//! with its sampler's wrap modes. Everything else of PBR (metallic,
//! roughness, normal maps, emission, alpha), vertex colours (COLOR_0) and
//! KHR_texture_transform are ignored: the surface is
//! Lambertian with the base colour as albedo.
//!
//! Failures: a file that does not parse or validate, missing buffer data, a
//! range or accessor type the readers cannot use (checked by the private `gltf_check` module), a
//! node that is its own ancestor, a file outside the limits of
//! [`MeshLimits`] or a reference its path policy refuses ([`crate::refs`])
//! is an error; an image that cannot be found or decoded is a warning, and
//! the material falls back to its `baseColorFactor`. Non-triangle
//! primitives (points, lines, strips) are skipped with a warning.

use crate::error::MeshError;
use crate::gltf_data::{self, Folder};
use crate::limits::{Budget, MeshLimits};
use crate::math::{self, Mat4};
use crate::mesh::{DrawItem, Material, Mesh, Scene, TextureImage, Vertex, Wrap};
use crate::refs;
use std::collections::HashMap;
use std::path::Path;

/// Loads a `.gltf` or `.glb` file within the default [`MeshLimits`].
///
/// # Errors
/// As [`load_gltf_with`].
pub fn load_gltf(path: &Path) -> Result<Scene, MeshError> {
    load_gltf_with(path, &MeshLimits::default())
}

/// Loads a `.gltf` or `.glb` file within `limits`; external buffers and
/// images are read from the file's folder under the path policy of
/// [`crate::refs`].
///
/// # Errors
/// [`MeshError::Scene`] when the file cannot be read, is not glTF/GLB, or
/// has a range, accessor type or node cycle the readers cannot use;
/// [`MeshError::Limit`] beyond `limits` (bytes of buffers and images, node
/// instances, triangles); [`MeshError::Reference`] for a buffer or image
/// URI outside the folder or not a regular file;
/// [`MeshError::EmptyScene`] when no node draws a triangle.
pub fn load_gltf_with(path: &Path, limits: &MeshLimits) -> Result<Scene, MeshError> {
    let file = path.display().to_string();
    let mut budget = Budget::new(limits, &file);
    let bytes =
        refs::read_file(path, "the file", &mut budget).map_err(|e| e.into_file_error(&file))?;
    let folder = path.parent().unwrap_or(Path::new("."));
    load(&bytes, Some(folder), &mut budget)
}

/// Loads from bytes within the default [`MeshLimits`]; external URIs are
/// resolved against `base` (none: only embedded data works).
///
/// # Errors
/// As [`load_gltf_with`].
pub fn load_gltf_bytes(bytes: &[u8], base: Option<&Path>, file: &str) -> Result<Scene, MeshError> {
    load_gltf_bytes_with(bytes, base, file, &MeshLimits::default())
}

/// Loads from bytes within `limits` (the bytes themselves count towards
/// [`MeshLimits::max_bytes`]); `file` names the source in messages.
///
/// # Errors
/// As [`load_gltf_with`].
pub fn load_gltf_bytes_with(
    bytes: &[u8],
    base: Option<&Path>,
    file: &str,
    limits: &MeshLimits,
) -> Result<Scene, MeshError> {
    let mut budget = Budget::new(limits, file);
    budget.take_bytes(bytes.len() as u64, "the file")?;
    load(bytes, base, &mut budget)
}

fn load(bytes: &[u8], folder: Folder, budget: &mut Budget) -> Result<Scene, MeshError> {
    let file = budget.file.clone();
    let (document, blob) =
        parse(bytes).map_err(|e| MeshError::scene(&file, format!("malformed glTF: {e}")))?;
    let buffers = gltf_data::load_buffers(document.as_json(), blob, folder, budget)?;
    let mut loader = Loader {
        file: &file,
        folder,
        buffers: &buffers,
        budget,
        scene: Scene::default(),
        images: HashMap::new(),
        textures: HashMap::new(),
        materials: HashMap::new(),
        meshes: HashMap::new(),
    };
    // The accessor readers slice buffer data by the file's offsets, all
    // checked by gltf_check; a panic left in the gltf crate is still an
    // error, not an abort.
    let walked = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        loader.walk(&document)?;
        Ok::<_, MeshError>(loader.scene)
    }));
    let scene = walked.unwrap_or_else(|_| {
        Err(MeshError::scene(
            &file,
            "glTF data the reader could not use",
        ))
    })?;
    scene.validate(&file)?;
    Ok(scene)
}

/// The nodes a scene starts from: the default scene's, else the first
/// scene's, else every node that is nobody's child.
fn roots(document: &gltf::Document) -> Vec<usize> {
    if let Some(s) = document
        .default_scene()
        .or_else(|| document.scenes().next())
    {
        return s.nodes().map(|n| n.index()).collect();
    }
    let mut is_child = vec![false; document.nodes().len()];
    for n in document.nodes() {
        for c in n.children() {
            is_child[c.index()] = true;
        }
    }
    (0..is_child.len()).filter(|&i| !is_child[i]).collect()
}

/// Parses, checks ranges and types ([`crate::gltf_check`]), then validates
/// with the gltf crate (which indexes accessors unchecked, hence the order).
/// Any other panic inside the parser is caught and reported as an error as
/// a last line of defence.
fn parse(bytes: &[u8]) -> Result<(gltf::Document, Option<Vec<u8>>), String> {
    let run = || -> Result<(gltf::Document, Option<Vec<u8>>), String> {
        crate::gltf_check::check_glb_header(bytes)?;
        let gltf::Gltf { document, blob } =
            gltf::Gltf::from_slice_without_validation(bytes).map_err(|e| e.to_string())?;
        crate::gltf_check::check(document.as_json())?;
        let document =
            gltf::Document::from_json(document.into_json()).map_err(|e| e.to_string())?;
        Ok((document, blob))
    };
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(run))
        .unwrap_or_else(|_| Err("the glTF parser failed on this file".to_string()))
}

/// One node on the walk's path: its index, world transform, next child.
struct Frame {
    node: usize,
    world: Mat4,
    next_child: usize,
}

struct Loader<'a> {
    file: &'a str,
    folder: Folder<'a>,
    buffers: &'a [Vec<u8>],
    budget: &'a mut Budget,
    scene: Scene,
    /// glTF image index -> decoded image (None: failed, warned once).
    images: HashMap<usize, Option<TextureImage>>,
    /// (image, wrap s, wrap t) -> scene texture.
    textures: HashMap<(usize, Wrap, Wrap), usize>,
    /// (glTF material index or None, texcoord set) -> scene material.
    materials: HashMap<Option<usize>, (usize, u32)>,
    /// glTF mesh index -> scene meshes (one per primitive).
    meshes: HashMap<usize, Vec<usize>>,
}

fn wrap(m: gltf::texture::WrappingMode) -> Wrap {
    match m {
        gltf::texture::WrappingMode::ClampToEdge => Wrap::ClampToEdge,
        gltf::texture::WrappingMode::MirroredRepeat => Wrap::MirroredRepeat,
        gltf::texture::WrappingMode::Repeat => Wrap::Repeat,
    }
}

impl Loader<'_> {
    /// Walks the node hierarchy from the roots, depth first, without
    /// recursion (a chain of a million nodes must not overflow the stack).
    /// A node met again on its own path is a cycle; a node listed by
    /// several parents is instantiated once per parent, each instance
    /// counted against [`MeshLimits::max_instances`] so that a small file
    /// listing the next node four times over twenty levels (4^20
    /// instances) ends at the limit.
    fn walk(&mut self, document: &gltf::Document) -> Result<(), MeshError> {
        let nodes: Vec<gltf::Node> = document.nodes().collect();
        let children: Vec<Vec<usize>> = nodes
            .iter()
            .map(|n| n.children().map(|c| c.index()).collect())
            .collect();
        let mut on_path = vec![false; nodes.len()];
        let mut path: Vec<Frame> = Vec::new();
        for root in roots(document) {
            path.push(self.visit(&nodes[root], &math::IDENTITY4)?);
            on_path[root] = true;
            while let Some(top) = path.last_mut() {
                let Some(&child) = children[top.node].get(top.next_child) else {
                    on_path[top.node] = false;
                    path.pop();
                    continue;
                };
                top.next_child += 1;
                if on_path[child] {
                    return Err(MeshError::scene(
                        self.file,
                        format!("node {child} is its own ancestor (a cycle in the node hierarchy)"),
                    ));
                }
                let world = top.world;
                path.push(self.visit(&nodes[child], &world)?);
                on_path[child] = true;
            }
        }
        Ok(())
    }

    /// One instance of `node` under `parent`: its draws, counted against
    /// the limits.
    fn visit(&mut self, node: &gltf::Node, parent: &Mat4) -> Result<Frame, MeshError> {
        self.budget.take_instance()?;
        // glTF matrices are column-major: m[col][row].
        let local = node.transform().matrix();
        let local: Mat4 = std::array::from_fn(|r| std::array::from_fn(|c| f64::from(local[c][r])));
        let world = math::mul4(parent, &local);
        if let Some(mesh) = node.mesh() {
            for id in self.mesh(&mesh)? {
                let triangles = self.scene.meshes[id].triangle_count() as u64;
                self.budget.take_triangles(triangles)?;
                self.scene.draws.push(DrawItem {
                    mesh: id,
                    transform: world,
                });
            }
        }
        Ok(Frame {
            node: node.index(),
            world,
            next_child: 0,
        })
    }

    fn mesh(&mut self, mesh: &gltf::Mesh) -> Result<Vec<usize>, MeshError> {
        if let Some(ids) = self.meshes.get(&mesh.index()) {
            return Ok(ids.clone());
        }
        let mut ids = Vec::new();
        for (pi, prim) in mesh.primitives().enumerate() {
            let what = format!("{} (mesh {} primitive {pi})", self.file, mesh.index());
            if prim.mode() != gltf::mesh::Mode::Triangles {
                self.scene.warnings.push(format!(
                    "{what}: {:?} primitives are not drawn",
                    prim.mode()
                ));
                continue;
            }
            let (material, set) = self.material(&prim.material())?;
            let buffers = self.buffers;
            let reader = prim.reader(|b| buffers.get(b.index()).map(|d| &d[..]));
            self.claim_mesh_bytes(&prim, &what)?;
            let Some(positions) = reader.read_positions() else {
                self.scene
                    .warnings
                    .push(format!("{what}: no POSITION, skipped"));
                continue;
            };
            let positions: Vec<[f32; 3]> = positions.collect();
            let normals: Option<Vec<[f32; 3]>> = reader.read_normals().map(|n| n.collect());
            let uvs: Option<Vec<[f32; 2]>> =
                reader.read_tex_coords(set).map(|t| t.into_f32().collect());
            if uvs.is_none() && self.scene.materials[material].texture.is_some() {
                self.scene
                    .warnings
                    .push(format!("{what}: textured material but no TEXCOORD_{set}"));
            }
            let indices: Vec<u32> = match reader.read_indices() {
                Some(i) => i.into_u32().collect(),
                None => (0..positions.len() as u32).collect(),
            };
            let normals = normals.filter(|n| n.len() == positions.len());
            let uvs = uvs.filter(|t| t.len() == positions.len());
            let vertices = positions
                .iter()
                .enumerate()
                .map(|(i, p)| Vertex {
                    position: *p,
                    normal: normals.as_ref().map_or([0.0; 3], |n| n[i]),
                    uv: uvs.as_ref().map_or([0.0; 2], |t| t[i]),
                })
                .collect();
            let mut m = Mesh {
                vertices,
                indices,
                material,
            };
            m.validate(&what)?;
            if !m.has_usable_normals() {
                m.compute_smooth_normals();
            }
            self.scene.meshes.push(m);
            ids.push(self.scene.meshes.len() - 1);
        }
        self.meshes.insert(mesh.index(), ids.clone());
        Ok(ids)
    }

    /// Vertex (32 bytes) and index (4 bytes) memory of a primitive,
    /// claimed from the budget before the readers collect it. Accessors
    /// without a buffer view read as zeros, so their count alone could ask
    /// for any size.
    fn claim_mesh_bytes(&mut self, prim: &gltf::Primitive, what: &str) -> Result<(), MeshError> {
        let vertices = prim
            .get(&gltf::Semantic::Positions)
            .map_or(0, |a| a.count() as u64);
        let indices = prim.indices().map_or(vertices, |a| a.count() as u64);
        let bytes = vertices
            .saturating_mul(32)
            .saturating_add(indices.saturating_mul(4));
        self.budget
            .take_bytes(bytes, &format!("{what}'s vertex and index data"))
    }

    /// Scene material for a glTF material, and the texture coordinate set
    /// its base colour texture reads.
    fn material(&mut self, mat: &gltf::Material) -> Result<(usize, u32), MeshError> {
        if let Some(&m) = self.materials.get(&mat.index()) {
            return Ok(m);
        }
        let pbr = mat.pbr_metallic_roughness();
        let (texture, set) = match pbr.base_color_texture() {
            Some(info) => {
                let tex = info.texture();
                let sampler = tex.sampler();
                let t =
                    self.texture(tex.source(), wrap(sampler.wrap_s()), wrap(sampler.wrap_t()))?;
                (t, info.tex_coord())
            }
            None => (None, 0),
        };
        let name = mat
            .name()
            .map(str::to_string)
            .unwrap_or_else(|| match mat.index() {
                Some(i) => format!("material {i}"),
                None => "default".into(),
            });
        self.scene.materials.push(Material {
            name,
            base_color: pbr.base_color_factor(),
            texture,
        });
        let r = (self.scene.materials.len() - 1, set);
        self.materials.insert(mat.index(), r);
        Ok(r)
    }

    /// The scene texture of `image` with these wrap modes. An image that
    /// cannot be found or decoded is a warning (`None`); one the path
    /// policy refuses or beyond the budget is an error.
    fn texture(
        &mut self,
        image: gltf::Image,
        wrap_u: Wrap,
        wrap_v: Wrap,
    ) -> Result<Option<usize>, MeshError> {
        let key = (image.index(), wrap_u, wrap_v);
        if let Some(&t) = self.textures.get(&key) {
            return Ok(Some(t));
        }
        if !self.images.contains_key(&image.index()) {
            let entry = self.decode_image(&image)?;
            self.images.insert(image.index(), entry);
        }
        let Some(Some(mut t)) = self.images.get(&image.index()).cloned() else {
            return Ok(None);
        };
        // Each (image, wrap) pair is its own copy on the GPU: counted again.
        self.budget
            .take_bytes(t.rgba8.len() as u64, &format!("texture {}", t.name))?;
        t.wrap_u = wrap_u;
        t.wrap_v = wrap_v;
        self.scene.textures.push(t);
        let id = self.scene.textures.len() - 1;
        self.textures.insert(key, id);
        Ok(Some(id))
    }

    fn decode_image(&mut self, image: &gltf::Image) -> Result<Option<TextureImage>, MeshError> {
        let name = match image.source() {
            gltf::image::Source::Uri { uri, .. } if !uri.starts_with("data:") => uri.to_string(),
            _ => format!("image {}", image.index()),
        };
        let bytes = match gltf_data::image_bytes(image, self.buffers, self.folder, self.budget)? {
            Ok(b) => b,
            Err(why) => {
                self.warn_texture(&name, &why);
                return Ok(None);
            }
        };
        match TextureImage::decode_limited(&bytes, &name, self.budget.bytes_left()) {
            Ok(t) => Ok(Some(t)),
            Err(e @ MeshError::Limit { .. }) => Err(e),
            Err(MeshError::Texture { reason, .. }) => {
                self.warn_texture(&name, &reason);
                Ok(None)
            }
            Err(e) => Err(e),
        }
    }

    fn warn_texture(&mut self, name: &str, why: &str) {
        self.scene.warnings.push(format!(
            "{}: texture {name}: {why}; using the base colour factor instead",
            self.file
        ));
    }
}
