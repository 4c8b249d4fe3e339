//! # sh9-export — the nine coefficients in the form each engine reads
//!
//! Pure text and number generation (no file, terminal or GPU I/O), so the
//! browser viewer can call it from WebAssembly as well as the `sh9` CLI.
//!
//! Input: raw `L_lm` (RH2001 eq. 4) in sh9's probe frame
//! ([`sh9::Frame::Probe`]), sh9's basis (no Condon-Shortley phase, order
//! `L00 L1-1 L10 L11 L2-2 L2-1 L20 L21 L22`). Each [`Format`] states, in its
//! output and in `docs/conventions.md`, three things: the **frame** (which
//! direction the numbers assume; [`frames`]), the **sign convention** (with or
//! without the Condon-Shortley phase `(-1)^m`; [`convention`]) and the
//! **scale** (raw `L_lm`, irradiance `E`, or `E / pi`).
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![warn(clippy::missing_errors_doc, clippy::missing_panics_doc)]

pub mod babylon;
pub mod convention;
pub mod filament;
pub mod frames;
pub mod gltf;
pub mod matrix;
pub mod num;
pub mod shader;
pub mod threejs;
pub mod unity;

use sh9::{Frame, ShCoeffs};

/// The export formats (sh9's own `table` and `json` live in the CLI).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    /// GLSL functions `irradiance(n)` and `irradiance_matrix(n)` returning
    /// E, in the caller's frame ([`shader::glsl`]).
    Glsl,
    /// The same functions in HLSL ([`shader::hlsl`]).
    Hlsl,
    /// The same functions in WGSL ([`shader::wgsl`]).
    Wgsl,
    /// `sh9.threejs/1` JSON: 27 raw `L_lm` for `SphericalHarmonics3`, three.js
    /// frame ([`threejs`]).
    ThreeJs,
    /// `sh9.babylon/1` JSON: Babylon's harmonics (Condon-Shortley phase,
    /// raw `L_lm`) and polynomial (E/pi), Babylon frame ([`babylon`]).
    Babylon,
    /// The nine `(r, g, b);` lines `cmgen --sh-shader` prints (E/pi
    /// pre-scaled), Filament frame ([`filament`]).
    Filament,
    /// `sh9.unity/1` JSON: `SphericalHarmonicsL2` values (E/pi
    /// pre-multiplied) and the `unity_SH*` constants, Unity frame ([`unity`]).
    Unity,
    /// A glTF `EXT_lights_image_based` light (`pi L_lm` with the
    /// Condon-Shortley phase), in the caller's frame ([`gltf`]).
    Gltf,
    /// `sh9.matrix/1` JSON: the three 4x4 matrices of RH2001 eq. 12
    /// (irradiance E), in the caller's frame ([`matrix`]).
    Matrix,
}

impl Format {
    /// Every format, in the order help and the viewer list them.
    pub const ALL: [Format; 9] = [
        Format::Glsl,
        Format::Hlsl,
        Format::Wgsl,
        Format::ThreeJs,
        Format::Babylon,
        Format::Filament,
        Format::Unity,
        Format::Gltf,
        Format::Matrix,
    ];

    /// The format's name as the front ends take it (`--format`, Python's
    /// `export(format=)`).
    pub fn name(self) -> &'static str {
        match self {
            Format::Glsl => "glsl",
            Format::Hlsl => "hlsl",
            Format::Wgsl => "wgsl",
            Format::ThreeJs => "threejs",
            Format::Babylon => "babylon",
            Format::Filament => "filament",
            Format::Unity => "unity",
            Format::Gltf => "gltf",
            Format::Matrix => "matrix",
        }
    }

    /// The format a name stands for, any case, with the aliases "three",
    /// "three.js", "babylonjs", "babylon.js", "ext_lights_image_based".
    /// `None` for any other name.
    pub fn from_name(s: &str) -> Option<Self> {
        let s = s.to_ascii_lowercase();
        let s = match s.as_str() {
            "three" | "three.js" => "threejs",
            "babylonjs" | "babylon.js" => "babylon",
            "ext_lights_image_based" => "gltf",
            other => other,
        };
        Format::ALL.into_iter().find(|f| f.name() == s)
    }

    /// True for the formats whose frame is fixed by the engine; the others
    /// (shaders, matrix, glTF) are written in the frame the caller asks for.
    pub fn has_engine_frame(self) -> bool {
        matches!(
            self,
            Format::ThreeJs | Format::Babylon | Format::Filament | Format::Unity
        )
    }

    /// True when the output is a JSON document.
    pub fn is_json(self) -> bool {
        matches!(
            self,
            Format::ThreeJs | Format::Babylon | Format::Unity | Format::Gltf | Format::Matrix
        )
    }
}

/// What to export.
#[derive(Clone, Debug)]
pub struct Source<'a> {
    /// Where the coefficients came from (a file name), written as a comment.
    pub name: &'a str,
    /// Raw `L_lm` in the probe frame.
    pub coeffs: ShCoeffs,
    /// Frame for the formats without an engine frame (see
    /// [`Format::has_engine_frame`]); ignored by the others.
    pub frame: Frame,
    /// Extra provenance lines (window, rotation applied ...), written as
    /// comments or a `notes` field.
    pub notes: Vec<String>,
}

/// The export of `src` in `format`, ending with a newline.
pub fn export(format: Format, src: &Source) -> String {
    match format {
        Format::Glsl => shader::glsl(src),
        Format::Hlsl => shader::hlsl(src),
        Format::Wgsl => shader::wgsl(src),
        Format::ThreeJs => threejs::export(src),
        Format::Babylon => babylon::export(src),
        Format::Filament => filament::export(src),
        Format::Unity => unity::export(src),
        Format::Gltf => gltf::export(src),
        Format::Matrix => matrix::export(src),
    }
}

/// JSON text of a document, pretty-printed, with a final newline.
pub(crate) fn json_text(v: &serde_json::Value) -> String {
    let mut s = serde_json::to_string_pretty(v).unwrap_or_else(|_| "{}".into());
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for f in Format::ALL {
            assert_eq!(Format::from_name(f.name()), Some(f));
        }
        assert_eq!(Format::from_name("three.js"), Some(Format::ThreeJs));
        assert_eq!(Format::from_name("nope"), None);
    }
}
