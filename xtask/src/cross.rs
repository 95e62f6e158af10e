//! `cargo xtask cross`: the cross-built libraries run. The closed loop of the distributable
//! FMUs in target/fmu-dist/ (`cargo xtask dist`), mastered by `cargo xtask loop` built for the
//! platform, so that the `fmi` importer loads that platform's library from the same FMUs:
//! x86_64-windows under wine, aarch64-linux under qemu-user. Each loop must match the
//! native one of the same FMUs (their x86_64-linux library) within [`TOLERANCE`].

use crate::dist::{self, TARGETS, Target, Tools};
use crate::{master, root, suite};
use std::fs;
use std::path::Path;
use std::process::Command;

/// The loop compared: `cargo xtask loop`'s defaults, the thesis's perturbation under the
/// full-state controller for 3 s at a 1 ms communication step.
const STRATEGY: &str = "full_state";
const DURATION: f64 = 3.0;
const STEP: f64 = 1e-3;

/// The largest difference from the native loop, relative to the largest magnitude of the
/// column (1.5 rad for the angle, a few hundred N for the forces). The platforms' libm
/// (glibc's on both Linux, mingw-w64's on Windows) may round exp, pow and trigonometric
/// functions differently by an ulp; the loop is stable, so such differences stay near
/// 1e-12 relative (measured on Windows) instead of growing. A wrong library, step or
/// sample would differ by orders of magnitude more.
const TOLERANCE: f64 = 1e-9;

/// Runs the native loop, then the Windows and aarch64 ones, and compares them.
pub fn run() -> Result<(), String> {
    let tools = Tools::install()?;
    let fmus = dist::dist_dir();
    let out = root().join("target/cross");
    fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let native_csv = out.join("x86_64-linux.csv");
    master::run(STRATEGY, DURATION, STEP, Some(&fmus), &native_csv)?;
    let native = read_csv(&native_csv)?;
    for target in TARGETS
        .iter()
        .filter(|t| ["x86_64-pc-windows-gnu", "aarch64-unknown-linux-gnu"].contains(&t.triple))
    {
        // Without the planner: it links the build machine's IPOPT.
        tools.build(target, &["-p", "xtask", "--no-default-features"], "release")?;
        let csv = out.join(format!("{}.csv", target.platform.fmi3));
        let mut command = runner(&tools, target)?;
        command
            .args(["loop", "--strategy", STRATEGY, "--fmus"])
            .arg(&fmus)
            .arg("--out")
            .arg(&csv)
            .args(["--duration", &DURATION.to_string()])
            .args(["--step", &STEP.to_string()]);
        suite::run_command(&mut command, false)?;
        compare(&native, &read_csv(&csv)?, target.platform.fmi3)?;
    }
    Ok(())
}

/// The command that runs the `target` build of xtask on this machine.
fn runner(tools: &Tools, target: &Target) -> Result<Command, String> {
    let folder = root().join("target").join(target.triple).join("release");
    if target.triple.contains("windows") {
        // Wine's state lives with the other tools, outside the repository.
        let prefix = dist::tools_dir()?.join("wine");
        let stand_in = folder.join("bcryptprimitives.dll");
        let source = root().join("tests/wine/bcryptprimitives.c");
        suite::run_command(
            tools
                .zig()
                .args(["cc", "-target", "x86_64-windows-gnu", "-shared", "-o"])
                .arg(&stand_in)
                .arg(&source)
                .arg("-lbcrypt"),
            false,
        )?;
        let mut command = Command::new("wine");
        command
            .arg(folder.join("xtask.exe"))
            .env("WINEPREFIX", prefix)
            .env("WINEDEBUG", "-all")
            // No Mono or Gecko install dialog: the master needs neither.
            .env("WINEDLLOVERRIDES", "mscoree,mshtml=");
        Ok(command)
    } else {
        let mut command = Command::new("qemu-aarch64");
        command
            .args(["-L", "/usr/aarch64-linux-gnu"])
            .arg(folder.join("xtask"));
        Ok(command)
    }
}

/// A loop's CSV: its column names and rows.
struct Table {
    columns: Vec<String>,
    rows: Vec<Vec<f64>>,
}

fn read_csv(path: &Path) -> Result<Table, String> {
    let text = fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut lines = text.lines();
    let columns = lines
        .next()
        .ok_or_else(|| format!("{}: empty", path.display()))?
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|line| {
            line.split(',')
                .map(|v| v.parse::<f64>())
                .collect::<Result<Vec<_>, _>>()
                .map_err(|e| format!("{}: {line:?}: {e}", path.display()))
        })
        .collect::<Result<_, _>>()?;
    Ok(Table { columns, rows })
}

/// Fails unless `other` has the rows, times and columns of `native` and every value within
/// [`TOLERANCE`]; prints the largest differences.
fn compare(native: &Table, other: &Table, platform: &str) -> Result<(), String> {
    if native.columns != other.columns || native.rows.len() != other.rows.len() {
        return Err(format!(
            "{platform}: {} rows of {:?}, native {} rows of {:?}",
            other.rows.len(),
            other.columns,
            native.rows.len(),
            native.columns
        ));
    }
    let mut worst = vec![];
    for (c, name) in native.columns.iter().enumerate() {
        let scale = native.rows.iter().map(|r| r[c].abs()).fold(0.0, f64::max);
        let (mut largest, mut at) = (0.0_f64, 0.0);
        for (n, o) in native.rows.iter().zip(&other.rows) {
            let difference = (n[c] - o[c]).abs();
            if difference.is_nan() {
                return Err(format!("{platform}: {name} is NaN at t = {} s", n[0]));
            }
            if difference > largest {
                (largest, at) = (difference, n[0]);
            }
        }
        let relative = largest / scale.max(f64::MIN_POSITIVE);
        if largest > 0.0 {
            println!(
                "{platform}: {name}: largest difference {largest:e} at t = {at} s \
                 ({relative:e} of its largest magnitude)"
            );
        }
        if relative > TOLERANCE {
            worst.push(format!("{name} by {largest:e} at t = {at} s"));
        }
    }
    if worst.is_empty() {
        println!(
            "{platform}: the closed loop matches the native one within {TOLERANCE:e} \
             (columns not listed: identical)"
        );
        Ok(())
    } else {
        Err(format!(
            "{platform}: the closed loop leaves the native one: {}",
            worst.join(", ")
        ))
    }
}
