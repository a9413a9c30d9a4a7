//! `fmuResourceLocation`: a `file` URI (RFC 3986 / RFC 8089) to the FMU's `resources/` folder.
//!
//! Accepted forms: `file:///abs`, `file:/abs`, `file://localhost/abs` (host case-insensitive),
//! Windows drives `file:///C:/dir`, `file:/C:/dir` and the common non-standard `file://C:/dir`;
//! scheme case-insensitive; a trailing `/` or none. The path is percent-decoded exactly once
//! (`%20` → space, `%7B%7D` → `{}`, UTF-8 sequences byte by byte); a `%` not followed by two
//! hex digits is an error, as is a decoded NUL. A query (`?`) or fragment (`#`) ends the path,
//! as RFC 3986 says (a literal `#` in a folder name must arrive as `%23`). Raw non-ASCII bytes
//! are accepted as they are (some tools do not encode UTF-8). Never chops a fixed prefix.
//! Pure and panic-free on any input (it is fuzzed).
#![forbid(unsafe_code)]

use std::fmt;
use std::path::PathBuf;

/// Why a resource location was not understood.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum UriError {
    /// No `scheme:` prefix (e.g. a plain path).
    NotAUri,
    /// A scheme other than `file`.
    UnsupportedScheme(String),
    /// `file://host/...` with a host other than empty or `localhost`.
    RemoteHost(String),
    /// The path is not absolute (`file:relative`), or empty (`file://`).
    NotAbsolute,
    /// A `%` not followed by two hex digits, at this byte offset of the URI.
    BadEscape(usize),
    /// `%00` in the path.
    NulInPath,
    /// The decoded path is not UTF-8 on a platform whose paths must be.
    NotUtf8,
}

impl fmt::Display for UriError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            UriError::NotAUri => f.write_str("not a URI (no scheme such as file:)"),
            UriError::UnsupportedScheme(s) => {
                write!(f, "unsupported scheme '{s}' (only file: is supported)")
            }
            UriError::RemoteHost(h) => {
                write!(f, "remote host '{h}' (only local file URIs are supported)")
            }
            UriError::NotAbsolute => f.write_str("the path is empty or not absolute"),
            UriError::BadEscape(at) => write!(f, "bad percent escape at offset {at}"),
            UriError::NulInPath => f.write_str("the path contains %00"),
            UriError::NotUtf8 => f.write_str("the decoded path is not valid UTF-8"),
        }
    }
}

impl std::error::Error for UriError {}

/// A decoded, absolute local path in URI form: starts with `/`, no trailing `/` except for
/// a root (`/` or `/C:/`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ResourcePath {
    uri_path: Vec<u8>,
}

impl ResourcePath {
    /// The decoded path as it appears in the URI (`/home/x`, `/C:/x`).
    pub fn as_bytes(&self) -> &[u8] {
        &self.uri_path
    }

    /// The drive letter of a Windows path (`/C:/...` → `C`).
    pub fn drive_letter(&self) -> Option<char> {
        match self.uri_path.as_slice() {
            [b'/', d, b':'] | [b'/', d, b':', b'/', ..] if d.is_ascii_alphabetic() => {
                Some(*d as char)
            }
            _ => None,
        }
    }

    /// The path in Windows form (`C:/x`) if it has a drive letter.
    pub fn windows_form(&self) -> Option<&[u8]> {
        self.drive_letter().map(|_| &self.uri_path[1..])
    }

    /// The path for this platform's file APIs.
    pub fn to_native(&self) -> Result<PathBuf, UriError> {
        #[cfg(unix)]
        {
            use std::os::unix::ffi::OsStringExt;
            Ok(PathBuf::from(std::ffi::OsString::from_vec(
                self.uri_path.clone(),
            )))
        }
        #[cfg(not(unix))]
        {
            let bytes = self.windows_form().unwrap_or(&self.uri_path);
            String::from_utf8(bytes.to_vec())
                .map(PathBuf::from)
                .map_err(|_| UriError::NotUtf8)
        }
    }
}

fn hex(b: u8) -> Option<u8> {
    match b {
        b'0'..=b'9' => Some(b - b'0'),
        b'a'..=b'f' => Some(b - b'a' + 10),
        b'A'..=b'F' => Some(b - b'A' + 10),
        _ => None,
    }
}

/// Percent-decodes `s` once; `offset` is where `s` starts in the URI (for messages).
fn percent_decode(s: &[u8], offset: usize) -> Result<Vec<u8>, UriError> {
    let mut out = Vec::with_capacity(s.len());
    let mut i = 0;
    while i < s.len() {
        let b = s[i];
        if b == b'%' {
            let hi = s.get(i + 1).copied().and_then(hex);
            let lo = s.get(i + 2).copied().and_then(hex);
            match (hi, lo) {
                (Some(hi), Some(lo)) => {
                    let v = hi << 4 | lo;
                    if v == 0 {
                        return Err(UriError::NulInPath);
                    }
                    out.push(v);
                    i += 3;
                }
                _ => return Err(UriError::BadEscape(offset + i)),
            }
        } else {
            out.push(b);
            i += 1;
        }
    }
    Ok(out)
}

fn is_drive(authority: &[u8]) -> bool {
    matches!(authority, [d, b':'] | [d, b'|'] if d.is_ascii_alphabetic())
}

/// Parses a `file` URI into a decoded absolute path.
pub fn parse_file_uri(uri: &[u8]) -> Result<ResourcePath, UriError> {
    // scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":"
    let colon = uri
        .iter()
        .position(|&b| b == b':')
        .ok_or(UriError::NotAUri)?;
    let scheme = &uri[..colon];
    let valid_scheme = scheme.first().is_some_and(|b| b.is_ascii_alphabetic())
        && scheme
            .iter()
            .all(|b| b.is_ascii_alphanumeric() || matches!(b, b'+' | b'-' | b'.'));
    if !valid_scheme {
        return Err(UriError::NotAUri);
    }
    if !scheme.eq_ignore_ascii_case(b"file") {
        return Err(UriError::UnsupportedScheme(
            String::from_utf8_lossy(scheme).into_owned(),
        ));
    }
    let mut start = colon + 1;
    // hier-part ends at a query or fragment
    let end = uri[start..]
        .iter()
        .position(|&b| b == b'?' || b == b'#')
        .map_or(uri.len(), |p| start + p);
    let mut prefix: &[u8] = b"";
    if uri[start..end].starts_with(b"//") {
        let auth_start = start + 2;
        let auth_end = uri[auth_start..end]
            .iter()
            .position(|&b| b == b'/')
            .map_or(end, |p| auth_start + p);
        let authority = &uri[auth_start..auth_end];
        if is_drive(authority) {
            // file://C:/dir (not RFC 8089, but common): the "authority" is the drive.
            start = auth_start;
            prefix = b"/";
        } else {
            let host = percent_decode(authority, auth_start)?;
            if !(host.is_empty() || host.eq_ignore_ascii_case(b"localhost")) {
                return Err(UriError::RemoteHost(
                    String::from_utf8_lossy(&host).into_owned(),
                ));
            }
            start = auth_end;
        }
    }
    let raw = &uri[start..end];
    if prefix.is_empty() && raw.first() != Some(&b'/') {
        return Err(UriError::NotAbsolute);
    }
    let mut path = prefix.to_vec();
    path.extend(percent_decode(raw, start)?);
    // Windows drive written with '|' (old form file:///C|/dir)
    if let [b'/', d, b'|', ..] = path.as_slice() {
        if d.is_ascii_alphabetic() {
            path[2] = b':';
        }
    }
    while path.len() > 1 && path.last() == Some(&b'/') {
        path.pop();
    }
    let p = ResourcePath { uri_path: path };
    if p.uri_path.len() == 3 && p.drive_letter().is_some() {
        // keep the drive root a directory: /C: -> /C:/
        let mut q = p.uri_path;
        q.push(b'/');
        return Ok(ResourcePath { uri_path: q });
    }
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok(uri: &str) -> String {
        String::from_utf8(parse_file_uri(uri.as_bytes()).unwrap().uri_path).unwrap()
    }
    fn err(uri: &str) -> UriError {
        parse_file_uri(uri.as_bytes()).unwrap_err()
    }

    #[test]
    fn the_three_local_forms_agree() {
        for u in [
            "file:///tmp/fmu/resources",
            "file:/tmp/fmu/resources",
            "file://localhost/tmp/fmu/resources",
            "file://LOCALHOST/tmp/fmu/resources",
            "FILE:///tmp/fmu/resources",
            "file:///tmp/fmu/resources/",
            "file:///tmp/fmu/resources//",
        ] {
            assert_eq!(ok(u), "/tmp/fmu/resources", "{u}");
        }
    }

    #[test]
    fn percent_decoding_exactly_once() {
        assert_eq!(
            ok("file:///tmp/my%20fmu/resources"),
            "/tmp/my fmu/resources"
        );
        assert_eq!(
            ok("file:///tmp/%7B8c4e810f-3df3%7D/resources"),
            "/tmp/{8c4e810f-3df3}/resources"
        );
        assert_eq!(ok("file:///tmp/%7b%7d"), "/tmp/{}");
        // "%2520" is a literal "%20" in the folder name: decoded once only
        assert_eq!(ok("file:///tmp/a%2520b"), "/tmp/a%20b");
        assert_eq!(ok("file:///tmp/100%25"), "/tmp/100%");
        assert_eq!(ok("file:///tmp/a%23b"), "/tmp/a#b");
    }

    #[test]
    fn utf8() {
        assert_eq!(ok("file:///tmp/Gr%C3%BC%C3%9Fe/r%C3%A9s"), "/tmp/Grüße/rés");
        // raw UTF-8 (not encoded) is accepted as is
        assert_eq!(ok("file:///tmp/Grüße"), "/tmp/Grüße");
        // invalid UTF-8 after decoding is kept as bytes (POSIX paths are bytes)
        let p = parse_file_uri(b"file:///tmp/%FF").unwrap();
        assert_eq!(p.as_bytes(), b"/tmp/\xff");
    }

    #[test]
    fn windows_drives() {
        for u in [
            "file:///C:/Users/me/fmu/resources",
            "file:/C:/Users/me/fmu/resources",
            "file://localhost/C:/Users/me/fmu/resources",
            "file://C:/Users/me/fmu/resources",
            "file:///C|/Users/me/fmu/resources",
            "file:///C:/Users/me/fmu/resources/",
        ] {
            let p = parse_file_uri(u.as_bytes()).unwrap();
            assert_eq!(p.as_bytes(), b"/C:/Users/me/fmu/resources", "{u}");
            assert_eq!(p.drive_letter(), Some('C'), "{u}");
            assert_eq!(p.windows_form(), Some(&b"C:/Users/me/fmu/resources"[..]));
        }
        let root = parse_file_uri(b"file:///D:/").unwrap();
        assert_eq!(root.as_bytes(), b"/D:/");
        assert_eq!(parse_file_uri(b"file:///D:").unwrap().as_bytes(), b"/D:/");
        assert_eq!(parse_file_uri(b"file:///tmp").unwrap().drive_letter(), None);
        assert_eq!(
            parse_file_uri(b"file:///C:/My%20Files")
                .unwrap()
                .windows_form(),
            Some(&b"C:/My Files"[..])
        );
    }

    #[test]
    fn root_and_query_fragment() {
        assert_eq!(ok("file:///"), "/");
        assert_eq!(ok("file:/"), "/");
        assert_eq!(ok("file:///tmp/res?x=1"), "/tmp/res");
        assert_eq!(ok("file:///tmp/res#frag"), "/tmp/res");
    }

    #[test]
    fn errors() {
        assert_eq!(err("/tmp/resources"), UriError::NotAUri);
        assert_eq!(err("C:/tmp"), UriError::UnsupportedScheme("C".into()));
        assert_eq!(err("1abc:/x"), UriError::NotAUri);
        assert_eq!(err(":/x"), UriError::NotAUri);
        assert_eq!(
            err("http://example.com/r"),
            UriError::UnsupportedScheme("http".into())
        );
        assert_eq!(
            err("file://server/share/r"),
            UriError::RemoteHost("server".into())
        );
        assert_eq!(err("file:relative/path"), UriError::NotAbsolute);
        assert_eq!(err("file:"), UriError::NotAbsolute);
        assert_eq!(err("file://"), UriError::NotAbsolute);
        assert_eq!(err("file://localhost"), UriError::NotAbsolute);
        assert_eq!(err("file:///tmp/%zz"), UriError::BadEscape(12));
        assert_eq!(err("file:///tmp/%2"), UriError::BadEscape(12));
        assert_eq!(err("file:///tmp/%"), UriError::BadEscape(12));
        assert_eq!(err("file:///tmp/a%00b"), UriError::NulInPath);
        assert!(!err("file:///%").to_string().is_empty());
    }

    #[test]
    fn native_path() {
        let p = parse_file_uri(b"file:///tmp/a%20b").unwrap();
        #[cfg(unix)]
        assert_eq!(p.to_native().unwrap(), PathBuf::from("/tmp/a b"));
        let _ = p;
    }

    #[test]
    fn never_panics_on_junk() {
        // a cheap deterministic fuzz: every short byte string over an alphabet of
        // interesting bytes (the real fuzzing is done elsewhere)
        let alphabet: &[u8] = b"fil:/%7Bz|C#?\xc3\x00";
        let mut buf = Vec::new();
        for len in 0..=5u32 {
            let n = alphabet.len().pow(len);
            for mut k in 0..n {
                buf.clear();
                for _ in 0..len {
                    buf.push(alphabet[k % alphabet.len()]);
                    k /= alphabet.len();
                }
                let _ = parse_file_uri(&buf);
                let mut u = b"file:///".to_vec();
                u.extend_from_slice(&buf);
                if let Ok(p) = parse_file_uri(&u) {
                    assert_eq!(p.as_bytes().first(), Some(&b'/'));
                }
            }
        }
    }
}
