//! What the integration tests that load the packaged FMUs share.

use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;

/// Set by a test that re-runs its own binary (under valgrind): the parent has packaged the
/// FMUs already, so the child must not build.
pub const PACKAGED: &str = "FOREARM_FMUS_PACKAGED";

/// The path of `target/fmu/{identifier}.fmu`, packaged once per test binary by `cargo xtask
/// fmu` (seconds when the build is up to date).
pub fn packaged(identifier: &str) -> PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    let dir = DIR.get_or_init(|| {
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        if std::env::var_os(PACKAGED).is_none() {
            let status = Command::new(env!("CARGO"))
                .args(["run", "--quiet", "--release", "-p", "xtask", "--", "fmu"])
                .current_dir(&root)
                .status()
                .expect("cargo runs");
            assert!(status.success(), "cargo xtask fmu failed");
        }
        root.join("target/fmu")
    });
    let path = dir.join(format!("{identifier}.fmu"));
    assert!(path.is_file(), "{} is missing", path.display());
    path
}
