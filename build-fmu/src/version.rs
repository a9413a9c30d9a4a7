//! The FMI version an archive is laid out for: the one fact the archive writer
//! ([`crate::package`]) and the documentation pages ([`crate::docs`]) share, so that
//! neither imports the other.

/// The FMI version an archive is laid out for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiVersion {
    /// `binaries/<folder>/` (`linux64`, `win64`, `aarch64-linux`), icon `model.png`.
    V2,
    /// `binaries/<platform tuple>/` (`x86_64-linux`, `x86_64-windows`, `aarch64-linux`),
    /// icon `terminalsAndIcons/icon.png` (FMI 3.0 section 2.5.1).
    V3,
}

impl FmiVersion {
    /// The archive entry of the icon.
    pub fn icon_entry(self) -> &'static str {
        match self {
            FmiVersion::V2 => "model.png",
            FmiVersion::V3 => "terminalsAndIcons/icon.png",
        }
    }
}
