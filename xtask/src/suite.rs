//! `cargo xtask test`: every test suite of the project, in order, stopping at the first failure.

use crate::root;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Runs `command` in the repository root, its line echoed first; an error names the command.
/// With `report_on_stdout` the line and the command's output go to standard error, for a task
/// whose standard output is its report (the bench).
pub fn run_command(command: &mut Command, report_on_stdout: bool) -> Result<(), String> {
    let mut line = command.get_program().to_string_lossy().into_owned();
    for arg in command.get_args() {
        line.push(' ');
        line.push_str(&arg.to_string_lossy());
    }
    if report_on_stdout {
        eprintln!("==> {line}");
        command.stdout(std::process::Stdio::from(std::io::stderr()));
    } else {
        println!("==> {line}");
    }
    let status = command
        .current_dir(root())
        .status()
        .map_err(|e| format!("{line}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{line} failed ({status})"))
    }
}

/// Runs `program args` in the repository root; an error names the command.
fn step(program: &str, args: &[&str]) -> Result<(), String> {
    run_command(Command::new(program).args(args), false)
}

/// Seconds each fuzz target runs for in the suite (after the build).
const FUZZ_SECONDS: u32 = 30;

/// The cargo-fuzz targets of fuzz/, each run for [`FUZZ_SECONDS`] from its committed seeds.
const FUZZ_TARGETS: [&str; 2] = ["deserialize", "call_sequence"];

pub fn run() -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    step(&cargo, &["fmt", "--all", "--", "--check"])?;
    step(
        &cargo,
        &["fmt", "--manifest-path", "fuzz/Cargo.toml", "--", "--check"],
    )?;
    step(
        &cargo,
        &[
            "clippy",
            "--workspace",
            "--all-targets",
            "--release",
            "--",
            "-D",
            "warnings",
        ],
    )?;
    step(&cargo, &["test", "--workspace", "--release"])?;
    // The memcheck runs, ignored by the plain run: they need valgrind and a minute or two.
    step(
        &cargo,
        &[
            "test",
            "--workspace",
            "--release",
            "--test",
            "memory",
            "--",
            "--ignored",
            "--nocapture",
        ],
    )?;
    let python = python_env()?;
    // tests/python/test_compiled_master.py fails rather than skips without the module.
    run_command(
        Command::new(&python)
            .args(["-m", "pytest", "tests/python", "-q"])
            .env("FOREARM_MASTER_REQUIRED", "1"),
        false,
    )?;
    fuzz(&cargo)?;
    // The distributable FMUs: every platform built and checked as files, then the closed
    // loop run where this machine can (Windows under wine, aarch64 Linux under qemu-user).
    crate::dist::run()?;
    step(
        &cargo,
        &[
            "test",
            "--release",
            "-p",
            "xtask",
            "--",
            "--ignored",
            "every_platform_library",
        ],
    )?;
    crate::cross::run()?;
    println!("all test suites passed");
    Ok(())
}

/// Short runs of the fuzz targets (nightly, cargo-fuzz installed from crates.io on first
/// use). A crash fails the suite; libFuzzer leaves the input in fuzz/artifacts/.
fn fuzz(cargo: &str) -> Result<(), String> {
    let installed = Command::new(cargo)
        .args(["fuzz", "--version"])
        .output()
        .is_ok_and(|out| out.status.success());
    if !installed {
        step(cargo, &["install", "cargo-fuzz", "--locked"])?;
    }
    let max_time = format!("-max_total_time={FUZZ_SECONDS}");
    for target in FUZZ_TARGETS {
        let corpus = format!("fuzz/corpus/{target}");
        let seeds = format!("fuzz/seeds/{target}");
        fs::create_dir_all(root().join(&corpus)).map_err(|e| format!("{corpus}: {e}"))?;
        let mut command = Command::new("rustup");
        command
            .args([
                "run",
                "nightly",
                "cargo",
                "fuzz",
                "run",
                "--fuzz-dir",
                "fuzz",
            ])
            .args([target, &corpus, &seeds, "--", &max_time, "-timeout=10"])
            // The stable toolchain that runs xtask must not leak into the nightly build.
            .env_remove("CARGO")
            .env_remove("RUSTUP_TOOLCHAIN")
            .env_remove("RUSTC");
        run_command(&mut command, false)?;
    }
    Ok(())
}

/// The project's Python virtual environment (`.venv`), created and brought up to
/// `tests/python/requirements.txt` when needed, with the compiled master built into it
/// ([`compiled_master`]). Returns its interpreter.
pub fn python_env() -> Result<String, String> {
    let root = root();
    let requirements = root.join("tests/python/requirements.txt");
    let venv_dir = root.join(".venv");
    let python = venv(&venv_dir, &requirements, true, false)?.expect("installed when asked to");
    compiled_master(&venv_dir)?;
    Ok(path_string(&python))
}

/// The crate of the Python module `forearm_master`, the studies' compiled master.
const COMPILED_MASTER: &str = "xtask/pymaster";

/// Builds `forearm_master` (xtask/pymaster) into `venv` with its maturin (from the
/// requirements), `maturin develop --release`, unless the module is installed there and the
/// venv's stamp holds the fingerprint of the crate's files, the workspace's Cargo.toml and
/// Cargo.lock and the compiler's version as they are: a cheap check, and a rebuild whenever
/// the crate, its dependencies, the build profile or the toolchain change. Maturin's output
/// goes to standard error.
fn compiled_master(venv: &Path) -> Result<(), String> {
    let root = root();
    let stamp = venv.join("forearm_master.installed");
    let files = [root.join("Cargo.toml"), root.join("Cargo.lock")];
    let fingerprint = fingerprint(&root.join(COMPILED_MASTER), &files, &rustc_version()?)?;
    let fresh = fs::read_to_string(&stamp).ok().as_deref() == Some(fingerprint.as_str());
    if fresh && installed(venv, "forearm_master") {
        return Ok(());
    }
    let manifest = root.join(COMPILED_MASTER).join("Cargo.toml");
    run_command(
        Command::new(venv.join("bin/maturin"))
            .args(["develop", "--release", "--manifest-path"])
            .arg(&manifest)
            .env("VIRTUAL_ENV", venv),
        true,
    )?;
    fs::write(&stamp, fingerprint).map_err(|e| format!("{}: {e}", stamp.display()))
}

/// Whether the package `package` (a folder with an `__init__.py`) is in a site-packages of
/// `venv`: gone after a `pip uninstall`, whatever the stamp says.
fn installed(venv: &Path, package: &str) -> bool {
    let Ok(versions) = fs::read_dir(venv.join("lib")) else {
        return false;
    };
    versions.flatten().any(|version| {
        version
            .path()
            .join("site-packages")
            .join(package)
            .join("__init__.py")
            .is_file()
    })
}

/// `rustc -vV` of the compiler cargo runs (`RUSTC`, else `rustc` on the PATH).
fn rustc_version() -> Result<String, String> {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let out = Command::new(&rustc)
        .arg("-vV")
        .output()
        .map_err(|e| format!("{rustc} -vV: {e}"))?;
    if !out.status.success() {
        return Err(format!("{rustc} -vV failed ({})", out.status));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// A hash of the files under `dir` (paths and contents, in path order), of `extra_files` and
/// of `extra`, as hex. std's SipHash with its fixed keys: stable for one toolchain, and a
/// stamp it does not match only costs a rebuild.
fn fingerprint(dir: &Path, extra_files: &[PathBuf], extra: &str) -> Result<String, String> {
    use std::hash::{DefaultHasher, Hash, Hasher};
    let mut files = extra_files.to_vec();
    let mut folders = vec![dir.to_path_buf()];
    while let Some(folder) = folders.pop() {
        for entry in fs::read_dir(&folder).map_err(|e| format!("{}: {e}", folder.display()))? {
            let path = entry
                .map_err(|e| format!("{}: {e}", folder.display()))?
                .path();
            if path.is_dir() {
                folders.push(path);
            } else {
                files.push(path);
            }
        }
    }
    files.sort();
    let mut hasher = DefaultHasher::new();
    extra.hash(&mut hasher);
    for file in &files {
        file.hash(&mut hasher);
        fs::read(file)
            .map_err(|e| format!("{}: {e}", file.display()))?
            .hash(&mut hasher);
    }
    Ok(format!("{:016x}\n", hasher.finish()))
}

/// The interpreter of the virtual environment `venv`, brought up to `requirements` once (a
/// stamp file keeps the requirements it installed). Without `install`, None unless it is
/// up to date already; `report_on_stdout` as for [`run_command`].
pub fn venv(
    venv: &Path,
    requirements: &Path,
    install: bool,
    report_on_stdout: bool,
) -> Result<Option<PathBuf>, String> {
    let python = venv.join("bin/python");
    let wanted =
        fs::read_to_string(requirements).map_err(|e| format!("{}: {e}", requirements.display()))?;
    let stamp = venv.join("requirements.installed");
    if fs::read_to_string(&stamp).ok().as_deref() == Some(wanted.as_str()) {
        return Ok(Some(python));
    }
    if !install {
        return Ok(None);
    }
    if !python.exists() {
        run_command(
            Command::new("python3").arg("-m").arg("venv").arg(venv),
            report_on_stdout,
        )?;
    }
    let pip = |args: &[&str]| {
        let mut command = Command::new(&python);
        command.args(["-m", "pip", "install", "--quiet"]).args(args);
        command
    };
    run_command(&mut pip(&["--upgrade", "pip"]), report_on_stdout)?;
    run_command(pip(&["-r"]).arg(requirements), report_on_stdout)?;
    fs::write(&stamp, wanted).map_err(|e| format!("{}: {e}", stamp.display()))?;
    Ok(Some(python))
}

fn path_string(path: &Path) -> String {
    path.to_string_lossy().into_owned()
}

#[cfg(test)]
mod tests {
    use super::{fingerprint, installed};
    use std::fs;

    #[test]
    fn the_fingerprint_changes_with_a_file_or_the_compiler_and_only_then() {
        let dir = std::env::temp_dir().join(format!("xtask-fingerprint-{}", std::process::id()));
        let nested = dir.join("crate/src");
        fs::create_dir_all(&nested).unwrap();
        let (manifest, lock) = (dir.join("Cargo.toml"), dir.join("Cargo.lock"));
        let source = nested.join("lib.rs");
        fs::write(&manifest, "[workspace]").unwrap();
        fs::write(&lock, "lock").unwrap();
        fs::write(&source, "fn a() {}").unwrap();
        let files = [manifest.clone(), lock.clone()];
        let print = |rustc: &str| fingerprint(&dir.join("crate"), &files, rustc).unwrap();
        let first = print("rustc 1");
        assert_eq!(print("rustc 1"), first);
        let mut seen = vec![first];
        fs::write(&source, "fn b() {}").unwrap();
        seen.push(print("rustc 1"));
        fs::write(&lock, "lock 2").unwrap();
        seen.push(print("rustc 1"));
        fs::write(&manifest, "[workspace] # profile").unwrap();
        seen.push(print("rustc 1"));
        fs::write(nested.join("new.rs"), "").unwrap();
        seen.push(print("rustc 1"));
        seen.push(print("rustc 2"));
        fs::remove_dir_all(&dir).unwrap();
        let distinct: std::collections::HashSet<_> = seen.iter().collect();
        assert_eq!(distinct.len(), seen.len(), "{seen:?}");
    }

    #[test]
    fn a_package_is_installed_while_its_folder_is_in_site_packages() {
        let venv = std::env::temp_dir().join(format!("xtask-installed-{}", std::process::id()));
        let package = venv.join("lib/python3.11/site-packages/forearm_master");
        assert!(!installed(&venv, "forearm_master"));
        fs::create_dir_all(&package).unwrap();
        assert!(!installed(&venv, "forearm_master"), "no __init__.py yet");
        fs::write(package.join("__init__.py"), "").unwrap();
        let found = installed(&venv, "forearm_master");
        fs::remove_dir_all(&venv).unwrap();
        assert!(found);
    }
}
