//! `cargo xtask sweep`: a parameter study of the packaged FMUs on Dask, described by a study
//! file (`xtask/studies/*.toml`, format in docs/sweeps.md), run by the Python package
//! `xtask/python/forearm_sweep` in the project's virtual environment, by default through the
//! compiled master `forearm_master` (xtask/pymaster), which [`suite::python_env`] builds into it.

use crate::{fmu, root, suite};
use clap::Args;
use std::ffi::OsString;
use std::path::PathBuf;
use std::process::Command;

#[derive(Args)]
pub struct Sweep {
    /// The study file (TOML).
    study: PathBuf,
    /// Address of a running Dask scheduler (tcp://host:port); default: a LocalCluster here.
    #[arg(long, conflicts_with = "workers")]
    scheduler: Option<String>,
    /// Worker processes of the LocalCluster (default: one per CPU).
    #[arg(long)]
    workers: Option<usize>,
    /// Results folder (default out/sweeps/NAME).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Run the study's failed runs again.
    #[arg(long)]
    retry_failed: bool,
    /// Write the study's plot here (default OUT/NAME.png).
    #[arg(long)]
    plot: Option<PathBuf>,
    /// What runs the FMUs: the compiled master (the Rust module forearm_master) or fmpy, the
    /// reference; both give the same results bit for bit.
    #[arg(long, value_parser = ["compiled", "fmpy"], default_value = "compiled")]
    master: String,
}

/// Packages the FMUs, brings up the virtual environment and runs the study.
pub fn run(args: &Sweep) -> Result<(), String> {
    let fmus = fmu::package_all()?;
    let [plant, lqr] = fmus.as_slice() else {
        return Err(format!(
            "expected the plant and controller FMUs, packaged {fmus:?}"
        ));
    };
    let python = suite::python_env()?;
    let mut command = Command::new(python);
    command
        .env("PYTHONPATH", root().join("xtask/python"))
        .args(["-m", "forearm_sweep"])
        .arg(&args.study)
        .arg("--plant")
        .arg(plant)
        .arg("--lqr")
        .arg(lqr)
        .args(["--master", &args.master]);
    let options: [(&str, Option<OsString>); 4] = [
        ("--scheduler", args.scheduler.clone().map(Into::into)),
        ("--workers", args.workers.map(|n| n.to_string().into())),
        ("--out", args.out.clone().map(Into::into)),
        ("--plot", args.plot.clone().map(Into::into)),
    ];
    for (flag, value) in options {
        if let Some(value) = value {
            command.arg(flag).arg(value);
        }
    }
    if args.retry_failed {
        command.arg("--retry-failed");
    }
    let status = command
        .status()
        .map_err(|e| format!("python -m forearm_sweep: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "the study {} failed ({status})",
            args.study.display()
        ))
    }
}
