//! The exporter's error type: every failure names what went wrong and where.

use std::fmt;
use std::path::PathBuf;

/// Why the exporter could not do its job.
#[derive(Debug)]
pub enum Error {
    /// A model's variable table or metadata breaks an FMI 2.0 rule. All problems found in
    /// one model are reported together.
    Invalid {
        model: String,
        problems: Vec<String>,
    },
    /// Reading or writing a file failed.
    Io {
        path: PathBuf,
        action: &'static str,
        source: std::io::Error,
    },
    /// Serializing or parsing XML failed.
    Xml(String),
    /// Writing the zip archive failed.
    Zip(String),
    /// `cargo build` of the library failed or could not be started.
    Build(String),
    /// Bad command line.
    Usage(String),
    /// Generated files differ from the committed ones (`--check`).
    Stale(Vec<String>),
}

impl Error {
    /// An I/O error with the action and the path it concerns.
    pub fn io(action: &'static str, path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            action,
            source,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Invalid { model, problems } => {
                write!(
                    f,
                    "model {model}: {} problem(s) in the variable table or metadata:",
                    problems.len()
                )?;
                for p in problems {
                    write!(f, "\n  - {p}")?;
                }
                Ok(())
            }
            Error::Io {
                path,
                action,
                source,
            } => write!(f, "cannot {action} {}: {source}", path.display()),
            Error::Xml(m) => write!(f, "XML: {m}"),
            Error::Zip(m) => write!(f, "zip: {m}"),
            Error::Build(m) => write!(f, "building the library: {m}"),
            Error::Usage(m) => write!(f, "{m}"),
            Error::Stale(files) => {
                write!(f, "generated files are out of date:")?;
                for p in files {
                    write!(f, "\n  - {p}")?;
                }
                write!(
                    f,
                    "\nregenerate with: cargo run -p build-fmu -- --write-xml modelDescription"
                )
            }
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}

pub type Result<T> = std::result::Result<T, Error>;
