//! Reading a description file: bounded, regular files only, UTF-8 with
//! the offset of the first bad byte.

use std::fmt;
use std::io::Read;
use std::path::Path;

/// The largest description file (URDF or TOML) read: 16 MiB. The largest
/// URDFs of real robots are a few hundred kB once meshes are files of
/// their own; a file larger than this is refused before it is read, so a
/// path to `/dev/zero` or a huge log cannot exhaust memory.
///
/// # Example
///
/// ```
/// assert_eq!(screwgen_urdf::MAX_FILE_BYTES, 16 * 1024 * 1024);
/// ```
pub const MAX_FILE_BYTES: u64 = 16 * 1024 * 1024;

/// Why a description file could not be read ([`read_file`]).
///
/// Its `Display` is a phrase to follow "cannot read `path`: ".
///
/// # Example
///
/// ```
/// use screwgen_urdf::{read_file, FileError};
///
/// let error = read_file("no/such/file.urdf".as_ref()).unwrap_err();
/// assert_eq!(error.to_string(), "no such file");
/// assert!(matches!(error, FileError::Io(_)));
/// ```
#[derive(Debug)]
pub enum FileError {
    /// The operating system's error (not found, no permission, ...).
    Io(std::io::Error),
    /// A directory, a device (`/dev/zero`), a pipe: not a regular file.
    NotAFile,
    /// Larger than [`MAX_FILE_BYTES`]; `bytes` is its size (at least).
    TooLarge {
        /// The file's size in bytes (or the bytes read before stopping).
        bytes: u64,
    },
    /// Not UTF-8: the first bad byte is at `offset` (from 0), on `line`
    /// (from 1).
    NotUtf8 {
        /// The byte offset of the first byte that is not UTF-8.
        offset: usize,
        /// Its line, from 1.
        line: usize,
    },
}

impl fmt::Display for FileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FileError::Io(error) if error.kind() == std::io::ErrorKind::NotFound => {
                f.write_str("no such file")
            }
            FileError::Io(error) => {
                let text = error.to_string();
                let mut chars = text.chars();
                if let Some(first) = chars.next() {
                    write!(f, "{}{}", first.to_lowercase(), chars.as_str())?;
                }
                Ok(())
            }
            FileError::NotAFile => f.write_str("it is not a regular file"),
            FileError::TooLarge { bytes } => write!(
                f,
                "it has {bytes} bytes; a description file is at most {MAX_FILE_BYTES} bytes \
                 (16 MiB)"
            ),
            FileError::NotUtf8 { offset, line } => write!(
                f,
                "it is not UTF-8 text: byte {offset} (line {line}) is not valid UTF-8"
            ),
        }
    }
}

impl std::error::Error for FileError {}

/// The text of the file at `path`: a regular file of at most
/// [`MAX_FILE_BYTES`], in UTF-8. What the derive and the run-time loaders
/// read description files with.
///
/// # Errors
///
/// [`FileError`]: the file cannot be opened, is not a regular file, is too
/// large, or is not UTF-8.
///
/// # Example
///
/// ```
/// use screwgen_urdf::{read_file, FileError};
///
/// let path = std::env::temp_dir().join("screwgen-urdf-read-file-doctest.urdf");
/// std::fs::write(&path, b"<robot name=\"r\"/>\n\xff").unwrap();
/// assert_eq!(
///     read_file(&path).unwrap_err().to_string(),
///     "it is not UTF-8 text: byte 18 (line 2) is not valid UTF-8"
/// );
/// # #[cfg(unix)]
/// assert!(matches!(read_file("/dev/zero".as_ref()), Err(FileError::NotAFile)));
/// ```
pub fn read_file(path: &Path) -> Result<String, FileError> {
    let file = std::fs::File::open(path).map_err(FileError::Io)?;
    let metadata = file.metadata().map_err(FileError::Io)?;
    if !metadata.is_file() {
        return Err(FileError::NotAFile);
    }
    if metadata.len() > MAX_FILE_BYTES {
        return Err(FileError::TooLarge {
            bytes: metadata.len(),
        });
    }
    // Bounded even if the file grows while it is read.
    let mut bytes = Vec::with_capacity(metadata.len() as usize);
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(FileError::Io)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(FileError::TooLarge {
            bytes: bytes.len() as u64,
        });
    }
    String::from_utf8(bytes).map_err(|error| {
        let offset = error.utf8_error().valid_up_to();
        let bytes = error.as_bytes();
        let line = bytes[..offset].iter().filter(|&&b| b == b'\n').count() + 1;
        FileError::NotUtf8 { offset, line }
    })
}
