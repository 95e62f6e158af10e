//! `cargo xtask test`: every test suite of the project, in order, stopping at the first failure.

use crate::root;
use std::fs;
use std::path::Path;
use std::process::Command;

/// Runs `program args` in the repository root; an error names the command.
fn step(program: &str, args: &[&str]) -> Result<(), String> {
    let line = format!("{program} {}", args.join(" "));
    println!("==> {line}");
    let status = Command::new(program)
        .args(args)
        .current_dir(root())
        .status()
        .map_err(|e| format!("{line}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{line} failed ({status})"))
    }
}

pub fn run() -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    step(&cargo, &["fmt", "--all", "--", "--check"])?;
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
    let python = python_env()?;
    step(&python, &["-m", "pytest", "tests/python", "-q"])?;
    println!("all test suites passed");
    Ok(())
}

/// The project's Python virtual environment (`.venv`), created and brought up to
/// `tests/python/requirements.txt` when needed. Returns its interpreter.
pub fn python_env() -> Result<String, String> {
    let root = root();
    let venv = root.join(".venv");
    let python = venv.join("bin/python");
    let requirements = root.join("tests/python/requirements.txt");
    let wanted = fs::read_to_string(&requirements)
        .map_err(|e| format!("{}: {e}", requirements.display()))?;
    let stamp = venv.join("requirements.installed");
    if fs::read_to_string(&stamp).ok().as_deref() == Some(wanted.as_str()) {
        return Ok(path_string(&python));
    }
    if !python.exists() {
        step("python3", &["-m", "venv", &path_string(&venv)])?;
    }
    let python = path_string(&python);
    step(
        &python,
        &["-m", "pip", "install", "--quiet", "--upgrade", "pip"],
    )?;
    step(
        &python,
        &[
            "-m",
            "pip",
            "install",
            "--quiet",
            "-r",
            &path_string(&requirements),
        ],
    )?;
    fs::write(&stamp, wanted).map_err(|e| format!("{}: {e}", stamp.display()))?;
    Ok(python)
}

fn path_string(path: &Path) -> String {
    path.to_string_lossy().into_owned()
}
