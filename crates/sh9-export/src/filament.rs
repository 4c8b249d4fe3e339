//! Filament: the pre-scaled irradiance SH that `cmgen --sh-shader` prints and
//! `IndirectLight::Builder::irradiance(3, sh)` takes, one `(r, g, b);` line
//! per coefficient in sh9's order.
//!
//! cmgen (tools/cmgen, libs/ibl CubemapSH.cpp): `computeSH(.., irradiance =
//! true)` projects with a Condon-Shortley basis (`computeShBasis`: `Pmm =
//! (1 - 2m) Pmm`) times `Kml`, multiplies band l by `computeTruncatedCosSh(l)`
//! (`pi, 2pi/3, pi/4`), then `preprocessSHForShader` multiplies by
//! `A[i] / pi` with `A = [1/(2 sqrt pi), -sqrt3/(2 sqrt pi), sqrt3/(2 sqrt pi),
//! -sqrt3/(2 sqrt pi), sqrt15/(2 sqrt pi), -sqrt15/(2 sqrt pi), sqrt5/(4 sqrt pi),
//! -sqrt15/(2 sqrt pi), sqrt15/(4 sqrt pi)]`. The two minus signs cancel, so
//! each line is `A_l K_i L_i / pi` with sh9's positive constants: the
//! polynomial of E/pi that Filament's `Irradiance_SphericalHarmonics(n)`
//! sums as `sh[0] + sh[1] y + sh[2] z + sh[3] x + sh[4] yx + sh[5] yz +
//! sh[6] (3z^2 - 1) + sh[7] zx + sh[8] (x^2 - y^2)` (cmgen's
//! `renderPreScaledSH3Bands`). Frame: [`crate::frames::FILAMENT`].
//!
//! cmgen windows the SH by default (`--sh-window auto`, sinc^4): to match a
//! default cmgen run, export with `--window sinc4 --window-cutoff auto`
//! (sh9's search is exact, cmgen's is a 16-step bisection with a Newton
//! minimum, so the cutoffs can differ slightly).

use crate::convention::poly_coeffs;
use crate::frames::{to_frame, FILAMENT};
use crate::Source;
use std::f64::consts::PI;

/// The nine pre-scaled values (E/pi polynomial) in Filament's frame.
pub fn values(src: &Source) -> [[f64; 3]; 9] {
    poly_coeffs(&to_frame(&src.coeffs, &FILAMENT), 1.0 / PI)
}

/// The commented `cmgen --sh-shader` text of `src`: a header stating frame,
/// sign and scale, then nine `(r, g, b);` lines in sh9's order.
pub fn export(src: &Source) -> String {
    let mut s = String::new();
    s.push_str(&format!(
        "// sh9 {} Filament export of {}\n",
        env!("CARGO_PKG_VERSION"),
        src.name
    ));
    s.push_str("// As printed by `cmgen --sh-shader`: pass the nine float3 to IndirectLight::Builder::irradiance(3, sh).\n");
    s.push_str(&format!(
        "// frame: {} = {}\n",
        FILAMENT.name, FILAMENT.description
    ));
    s.push_str("// sign: cmgen's Condon-Shortley basis times its signed pre-scale constants = plain monomial coefficients (no sign left).\n");
    s.push_str("// scale: E/pi pre-scaled (A_l * K_lm * L_lm / pi): Filament's Irradiance_SphericalHarmonics(n) is the Lambertian radiance for albedo 1.\n");
    for n in &src.notes {
        s.push_str(&format!("// {n}\n"));
    }
    for (i, v) in values(src).iter().enumerate() {
        s.push_str(&format!(
            "({:18.15}, {:18.15}, {:18.15}); // {}, irradiance, pre-scaled base\n",
            v[0],
            v[1],
            v[2],
            sh9::basis::NAMES[i]
        ));
    }
    s
}
