//! The names of the layouts: one list, used by every parser (CLI, Python,
//! wasm), by the help texts and by the unknown-layout error, so that a name
//! the help shows is a name the parser takes.

use super::LayoutKind;
use std::fmt;

/// Each layout with its canonical name first (written in JSON and
/// messages), then the aliases accepted on input.
pub const LAYOUT_NAMES: [(LayoutKind, &[&str]); 6] = [
    (
        LayoutKind::LatLong,
        &["latlong", "equirect", "equirectangular"],
    ),
    (LayoutKind::Angular, &["angular", "probe", "lightprobe"]),
    (
        LayoutKind::MirrorBall,
        &["mirrorball", "ball", "mirror-ball", "sphere", "spheremap"],
    ),
    (LayoutKind::VCross, &["vcross", "vertical-cross"]),
    (LayoutKind::HCross, &["hcross", "horizontal-cross"]),
    (LayoutKind::Faces, &["faces", "cube", "cubemap"]),
];

impl LayoutKind {
    /// The canonical name and the aliases, canonical first.
    pub fn names(self) -> &'static [&'static str] {
        LAYOUT_NAMES
            .iter()
            .find(|(k, _)| *k == self)
            .map_or(&[], |(_, n)| n)
    }

    /// The layout named `s` (canonical name or alias, any case).
    pub fn from_name(s: &str) -> Option<Self> {
        let s = s.to_ascii_lowercase();
        LAYOUT_NAMES
            .iter()
            .find(|(_, names)| names.contains(&s.as_str()))
            .map(|(k, _)| *k)
    }

    /// Every layout with its aliases, for help texts and errors:
    /// `latlong (or equirect, equirectangular), angular (or probe, ...), ...`.
    pub fn names_text() -> String {
        LAYOUT_NAMES
            .iter()
            .map(|(_, n)| match n.split_first() {
                Some((c, [])) => (*c).to_owned(),
                Some((c, rest)) => format!("{c} (or {})", rest.join(", ")),
                None => String::new(),
            })
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// A layout name that is in no list.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownLayout(pub String);

impl fmt::Display for UnknownLayout {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown layout '{}' (expected {})",
            self.0,
            LayoutKind::names_text()
        )
    }
}

impl std::error::Error for UnknownLayout {}

impl std::str::FromStr for LayoutKind {
    type Err = UnknownLayout;
    fn from_str(s: &str) -> Result<Self, UnknownLayout> {
        LayoutKind::from_name(s).ok_or_else(|| UnknownLayout(s.to_owned()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_parses_to_its_layout_and_no_name_is_shared() {
        let mut seen = std::collections::HashSet::new();
        for (kind, names) in LAYOUT_NAMES {
            assert_eq!(names[0], kind.name(), "canonical name first");
            for n in names {
                assert!(seen.insert(*n), "{n} names two layouts");
                assert_eq!(LayoutKind::from_name(n), Some(kind));
                assert_eq!(n.to_uppercase().parse::<LayoutKind>(), Ok(kind));
            }
        }
        assert_eq!(LAYOUT_NAMES.len(), LayoutKind::ALL.len());
    }

    /// Regression (issue 16, point 6): the help said "ball", the parser refused it.
    #[test]
    fn ball_is_a_mirror_ball() {
        assert_eq!("ball".parse::<LayoutKind>(), Ok(LayoutKind::MirrorBall));
    }

    #[test]
    fn the_error_lists_every_name() {
        let msg = "nope".parse::<LayoutKind>().unwrap_err().to_string();
        assert!(msg.starts_with("unknown layout 'nope' (expected latlong (or "));
        for (_, names) in LAYOUT_NAMES {
            for n in names {
                assert!(msg.contains(n), "{n} missing from {msg}");
            }
        }
    }
}
