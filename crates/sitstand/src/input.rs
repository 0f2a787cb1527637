//! Reading input files: regular files only, each kind with a size limit.
//!
//! Every file sitstand reads from a path a user gave — a configuration, a muscle table, a motion
//! or force recording, an OpenSim model, a sensitivity run's results — is read through
//! [`read_text`], so that no input can make it read without end or block:
//!
//! - Only regular files (or symbolic links to them) are read. A folder, a character device
//!   (`/dev/zero`, `/dev/urandom`), a FIFO, a socket or a block device is refused before it is
//!   opened, and checked again on the opened file (on Unix the file is opened non-blocking, so a
//!   FIFO swapped in between the two checks cannot block the open either).
//! - Each kind of file has a size limit ([`Limit`]); a larger file is refused from its metadata,
//!   before any byte is read, and at most `max_bytes + 1` bytes are ever read (a file that grows
//!   while it is read is refused too).
//! - The text must be UTF-8; the error names the byte offset where it is not.
//!
//! The limits are generous for real inputs (docs/reliability.md gives the reasons): a
//! configuration is a few kilobytes, the embedded muscle table 60 kB, a ten-minute recording of a
//! full-body model at 100 Hz about 25 MB.
//!
//! ```
//! use sitstand::input::{read_text, InputError, CONFIG};
//!
//! let e = read_text(std::path::Path::new("/dev/zero"), &CONFIG).unwrap_err();
//! assert!(matches!(e, InputError::NotRegular { .. }));
//! assert_eq!(
//!     e.to_string(),
//!     "configuration file '/dev/zero' is a character device, not a regular file"
//! );
//! ```

use std::io::Read;
use std::path::Path;

/// What a file is and how large it may be.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limit {
    /// The kind of file, as messages name it ("motion file").
    pub what: &'static str,
    /// Largest size accepted, in bytes.
    pub max_bytes: u64,
}

const MIB: u64 = 1 << 20;

/// A scenario file (`--config`): the embedded default is 12 kB.
pub const CONFIG: Limit = Limit {
    what: "configuration file",
    max_bytes: MIB,
};
/// A muscle table (`muscles.table`): the embedded one is 60 kB.
pub const MUSCLE_TABLE: Limit = Limit {
    what: "muscle table",
    max_bytes: 16 * MIB,
};
/// A motion or storage file of joint angles: a ten-minute full-body recording at 100 Hz is about
/// 25 MB. (Its rows are limited too: [`crate::interop::sto::MAX_MOTION_ROWS`].)
pub const MOTION: Limit = Limit {
    what: "motion file",
    max_bytes: 128 * MIB,
};
/// A ground-reaction (force-plate) file: sampled faster than motions, up to 2 kHz.
pub const FORCE: Limit = Limit {
    what: "force file",
    max_bytes: 256 * MIB,
};
/// An OpenSim model (`.osim`): the Rajagopal models are about 0.9 MB.
pub const MODEL: Limit = Limit {
    what: "model file",
    max_bytes: 64 * MIB,
};
/// A file of an earlier run read back (a sensitivity run's results, a result folder's manifest).
pub const RESULT: Limit = Limit {
    what: "result file",
    max_bytes: 512 * MIB,
};

/// A file that cannot be read as input; every message names the kind of file and its path.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum InputError {
    #[error("cannot read {what} '{path}': {message}")]
    Io {
        what: &'static str,
        path: String,
        message: String,
        /// The file does not exist.
        not_found: bool,
    },
    #[error("{what} '{path}' is {kind}, not a regular file")]
    NotRegular {
        what: &'static str,
        path: String,
        kind: &'static str,
    },
    #[error("{what} '{path}' is {size} bytes; allowed: at most {max_bytes} bytes ({})", human(*max_bytes))]
    TooLarge {
        what: &'static str,
        path: String,
        /// Its size (at least; reading stopped there).
        size: u64,
        max_bytes: u64,
    },
    #[error("{what} '{path}' is not UTF-8 text (invalid byte at offset {offset})")]
    NotText {
        what: &'static str,
        path: String,
        offset: usize,
    },
}

impl InputError {
    /// Whether the file does not exist (some callers treat a missing file as "none given").
    pub fn is_not_found(&self) -> bool {
        matches!(
            self,
            InputError::Io {
                not_found: true,
                ..
            }
        )
    }
}

fn human(bytes: u64) -> String {
    if bytes >= MIB && bytes % MIB == 0 {
        format!("{} MiB", bytes / MIB)
    } else {
        format!("{} kiB", bytes.div_ceil(1024))
    }
}

/// The kind of a file that is not a regular one, as messages name it.
fn kind_of(t: &std::fs::FileType) -> Option<&'static str> {
    if t.is_file() {
        return None;
    }
    if t.is_dir() {
        return Some("a folder");
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_char_device() {
            return Some("a character device");
        }
        if t.is_block_device() {
            return Some("a block device");
        }
        if t.is_fifo() {
            return Some("a FIFO (named pipe)");
        }
        if t.is_socket() {
            return Some("a socket");
        }
    }
    Some("not a regular file")
}

fn open(path: &Path) -> std::io::Result<std::fs::File> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        // A FIFO opened for reading would block until a writer appears.
        options.custom_flags(libc::O_NONBLOCK);
    }
    options.open(path)
}

/// The bytes of the regular file at `path`, at most `limit.max_bytes` of them.
pub fn read_bytes(path: &Path, limit: &Limit) -> Result<Vec<u8>, InputError> {
    let shown = || path.display().to_string();
    let io = |e: std::io::Error| InputError::Io {
        what: limit.what,
        path: shown(),
        message: e.to_string(),
        not_found: e.kind() == std::io::ErrorKind::NotFound,
    };
    let check = |m: &std::fs::Metadata| -> Result<(), InputError> {
        if let Some(kind) = kind_of(&m.file_type()) {
            return Err(InputError::NotRegular {
                what: limit.what,
                path: shown(),
                kind,
            });
        }
        if m.len() > limit.max_bytes {
            return Err(InputError::TooLarge {
                what: limit.what,
                path: shown(),
                size: m.len(),
                max_bytes: limit.max_bytes,
            });
        }
        Ok(())
    };
    check(&std::fs::metadata(path).map_err(io)?)?;
    let file = open(path).map_err(io)?;
    check(&file.metadata().map_err(io)?)?;
    let mut bytes = Vec::new();
    file.take(limit.max_bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > limit.max_bytes {
        return Err(InputError::TooLarge {
            what: limit.what,
            path: shown(),
            size: bytes.len() as u64,
            max_bytes: limit.max_bytes,
        });
    }
    Ok(bytes)
}

/// The UTF-8 text of the regular file at `path`, at most `limit.max_bytes` long.
pub fn read_text(path: &Path, limit: &Limit) -> Result<String, InputError> {
    let bytes = read_bytes(path, limit)?;
    String::from_utf8(bytes).map_err(|e| InputError::NotText {
        what: limit.what,
        path: path.display().to_string(),
        offset: e.utf8_error().valid_up_to(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regular_files_within_the_limit_are_read() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.toml");
        std::fs::write(&p, "x = 1\n").unwrap();
        assert_eq!(read_text(&p, &CONFIG).unwrap(), "x = 1\n");
        let small = Limit {
            what: "test file",
            max_bytes: 3,
        };
        let e = read_text(&p, &small).unwrap_err();
        assert_eq!(
            e.to_string(),
            format!(
                "test file '{}' is 6 bytes; allowed: at most 3 bytes (1 kiB)",
                p.display()
            )
        );
    }

    #[test]
    fn folders_devices_and_missing_files_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let e = read_text(dir.path(), &CONFIG).unwrap_err();
        assert!(
            matches!(
                e,
                InputError::NotRegular {
                    kind: "a folder",
                    ..
                }
            ),
            "{e}"
        );
        let e = read_text(&dir.path().join("none"), &CONFIG).unwrap_err();
        assert!(e.is_not_found(), "{e}");
        #[cfg(unix)]
        for dev in ["/dev/zero", "/dev/urandom", "/dev/null"] {
            let e = read_text(Path::new(dev), &MOTION).unwrap_err();
            assert!(matches!(e, InputError::NotRegular { .. }), "{e}");
        }
    }

    #[test]
    fn binary_data_is_not_text() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("b");
        std::fs::write(&p, b"ab\xffcd").unwrap();
        let e = read_text(&p, &CONFIG).unwrap_err();
        assert!(matches!(e, InputError::NotText { offset: 2, .. }), "{e}");
    }
}
