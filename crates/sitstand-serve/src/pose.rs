//! MediaPipe's pose estimator for the recording page, served from a folder on this machine.
//!
//! The recording page estimates a video's pose in the browser with npm `@mediapipe/pose`
//! ([`VERSION`], Apache-2.0): `pose.js`, its WebAssembly runtime and the BlazePose models
//! (≈ 45 MB in all, 15 MB of it for the full model and the runtime). They are not in the
//! repository nor compiled into the binary — a binary 3–10 times larger for every user, and a
//! rebuild whenever they change — but read at run time from a folder that
//! `scripts/pose-assets.sh` fills from npm (the pinned version, its checksum verified). The
//! folder is, first found:
//!
//! 1. `sitstand serve --pose-assets DIR`;
//! 2. `$SITSTAND_POSE_ASSETS`;
//! 3. `pose-assets/` beside the executable (where `scripts/pose-assets.sh` puts it by default:
//!    `target/release/pose-assets/`);
//! 4. `../share/sitstand/pose-assets/` from the executable (an installed layout).
//!
//! A folder counts when it holds `pose.js`. Only the names of [`FILES`] are ever served (under
//! `/pose/NAME`): no path from a request reaches the file system, so there is no traversal.
//! Without the folder the page says how to get it, and everything else works.

use std::path::{Path, PathBuf};

/// The npm package's version the page is written for (`scripts/pose-assets.sh` installs it).
pub const VERSION: &str = "0.5.1675469404";

/// The environment variable naming the folder.
pub const ENV: &str = "SITSTAND_POSE_ASSETS";

/// The files of `@mediapipe/pose` served, with their content types.
pub const FILES: &[(&str, &str)] = &[
    ("pose.js", "text/javascript; charset=utf-8"),
    (
        "pose_solution_packed_assets_loader.js",
        "text/javascript; charset=utf-8",
    ),
    (
        "pose_solution_simd_wasm_bin.js",
        "text/javascript; charset=utf-8",
    ),
    (
        "pose_solution_wasm_bin.js",
        "text/javascript; charset=utf-8",
    ),
    ("pose_solution_simd_wasm_bin.wasm", "application/wasm"),
    ("pose_solution_wasm_bin.wasm", "application/wasm"),
    (
        "pose_solution_packed_assets.data",
        "application/octet-stream",
    ),
    (
        "pose_solution_simd_wasm_bin.data",
        "application/octet-stream",
    ),
    ("pose_web.binarypb", "application/octet-stream"),
    ("pose_landmark_lite.tflite", "application/octet-stream"),
    ("pose_landmark_full.tflite", "application/octet-stream"),
    ("pose_landmark_heavy.tflite", "application/octet-stream"),
];

/// How long a browser may keep a pose file (s): they change only with [`VERSION`].
pub const MAX_AGE_S: u64 = 7 * 24 * 3600;

/// Where the pose files are, if anywhere, and how that was decided.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct PoseAssets {
    /// The folder, when it holds `pose.js`.
    pub dir: Option<PathBuf>,
    /// Where it came from (`--pose-assets`, `$SITSTAND_POSE_ASSETS`, beside the executable), or
    /// the places looked at when none was found.
    pub source: String,
}

/// Why a folder given explicitly cannot be used.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{what} {dir}: no pose.js there; run scripts/pose-assets.sh DIR to install @mediapipe/pose {VERSION} from npm (docs/video.md, In the browser)")]
pub struct NoAssets {
    pub what: &'static str,
    pub dir: String,
}

fn holds_pose(dir: &Path) -> bool {
    dir.join("pose.js").is_file()
}

impl PoseAssets {
    /// The folder, looked up in the documented order. `flag` (`--pose-assets`) and the
    /// environment variable, when given, must hold `pose.js` (an error says so); the places
    /// beside the executable are only tried.
    pub fn locate(
        flag: Option<&Path>,
        env: Option<&str>,
        exe: Option<&Path>,
    ) -> Result<PoseAssets, NoAssets> {
        if let Some(d) = flag {
            return if holds_pose(d) {
                Ok(PoseAssets {
                    dir: Some(d.to_path_buf()),
                    source: "--pose-assets".into(),
                })
            } else {
                Err(NoAssets {
                    what: "--pose-assets",
                    dir: d.display().to_string(),
                })
            };
        }
        if let Some(d) = env.filter(|d| !d.is_empty()) {
            let d = PathBuf::from(d);
            return if holds_pose(&d) {
                Ok(PoseAssets {
                    dir: Some(d),
                    source: format!("${ENV}"),
                })
            } else {
                Err(NoAssets {
                    what: "$SITSTAND_POSE_ASSETS",
                    dir: d.display().to_string(),
                })
            };
        }
        let mut looked = Vec::new();
        if let Some(bin) = exe.and_then(Path::parent) {
            for d in [
                bin.join("pose-assets"),
                bin.join("../share/sitstand/pose-assets"),
            ] {
                if holds_pose(&d) {
                    return Ok(PoseAssets {
                        dir: Some(d),
                        source: "beside the executable".into(),
                    });
                }
                looked.push(d.display().to_string());
            }
        }
        Ok(PoseAssets {
            dir: None,
            source: format!(
                "not found (no --pose-assets, no ${ENV}; looked in {})",
                if looked.is_empty() {
                    "no folder".to_string()
                } else {
                    looked.join(", ")
                }
            ),
        })
    }

    /// The path and content type of a served file, or `None` for any other name (or when the
    /// folder is missing).
    pub fn file(&self, name: &str) -> Option<(PathBuf, &'static str)> {
        let dir = self.dir.as_ref()?;
        FILES
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(n, kind)| (dir.join(n), *kind))
    }

    pub fn available(&self) -> bool {
        self.dir.is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_listed_names_are_served() {
        let tmp = tempfile::tempdir().unwrap();
        std::fs::write(tmp.path().join("pose.js"), "//").unwrap();
        let p = PoseAssets::locate(Some(tmp.path()), None, None).unwrap();
        assert!(p.available());
        let (path, kind) = p.file("pose_solution_wasm_bin.wasm").unwrap();
        assert_eq!(kind, "application/wasm");
        assert_eq!(path, tmp.path().join("pose_solution_wasm_bin.wasm"));
        for bad in [
            "../Cargo.toml",
            "..",
            "",
            "pose.js/../../etc/passwd",
            "%2e%2e",
            "/etc/passwd",
            "POSE.JS",
        ] {
            assert!(p.file(bad).is_none(), "{bad}");
        }
    }

    #[test]
    fn lookup_order_and_errors() {
        let tmp = tempfile::tempdir().unwrap();
        let empty = tmp.path().join("empty");
        std::fs::create_dir(&empty).unwrap();
        let e = PoseAssets::locate(Some(&empty), None, None).unwrap_err();
        assert!(e.to_string().starts_with("--pose-assets "), "{e}");
        assert!(e.to_string().contains("scripts/pose-assets.sh"), "{e}");
        let e = PoseAssets::locate(None, Some(empty.to_str().unwrap()), None).unwrap_err();
        assert!(e.to_string().contains("SITSTAND_POSE_ASSETS"), "{e}");
        // Beside the executable.
        let beside = tmp.path().join("pose-assets");
        std::fs::create_dir(&beside).unwrap();
        let exe = tmp.path().join("sitstand");
        let none = PoseAssets::locate(None, None, Some(&exe)).unwrap();
        assert!(!none.available());
        assert!(none.source.contains("pose-assets"), "{}", none.source);
        std::fs::write(beside.join("pose.js"), "//").unwrap();
        let found = PoseAssets::locate(None, Some(""), Some(&exe)).unwrap();
        assert_eq!(found.dir.as_deref(), Some(beside.as_path()));
    }
}
