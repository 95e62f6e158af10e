//! `cargo xtask cross-check`: the FMUs laid out as FMI Cross-Check results of an exporting
//! tool (modelica/fmi-cross-check, rules 9.1.4–9.1.5):
//! `fmus/<FMI version>/<cs|me>/<platform>/ForearmFMU/<version>/<model>/` holding the FMU,
//! `<model>_in.csv`, `<model>_ref.csv`, `<model>_ref.opt` and a README.md, for every
//! interface the model description declares and every platform under the FMU's `binaries/`.
//! The CSVs come from xtask/python/cross_check.py (independent references, not the FMUs).

use crate::fmu::{self, Standard};
use crate::{root, suite};
use std::fs;
use std::io::Read as _;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The tool name of the tree (the rules' {Tool_Name}).
const TOOL: &str = "ForearmFMU";

/// The rules' {Platform} names (FMI 1.0 and 2.0). FMI 2 binaries of other platforms (such as
/// aarch64-linux) have no directory there and are left out, with a note; the rules do not
/// cover FMI 3.0 yet, whose directories take the FMU's own platform tuples.
const FMI2_PLATFORMS: [&str; 6] = ["c-code", "darwin64", "linux32", "linux64", "win32", "win64"];

/// Writes the tree under `out` from the packages in `fmu_dir` (`target/fmu/`, freshly
/// packaged, when None), for the `platforms` of their binaries (all when empty; FMI 3 and
/// FMI 2 names alike, e.g. x86_64-linux and linux64). Returns the model directories written.
pub fn run(
    fmu_dir: Option<&Path>,
    platforms: &[String],
    out: &Path,
) -> Result<Vec<PathBuf>, String> {
    let fmu_dir = match fmu_dir {
        Some(dir) => dir.to_path_buf(),
        None => {
            fmu::package_all()?;
            root().join("target/fmu")
        }
    };
    let references = out.join("references.tmp");
    write_references(&references)?;
    let mut written = vec![];
    let mut used = vec![];
    for fmu in fmu::fmus() {
        let identifier = fmu.description.model_identifier;
        for standard in Standard::ALL {
            let package = fmu_dir.join(format!("{identifier}{}.fmu", standard.suffix()));
            let contents = Contents::read(&package)?;
            for interface in contents.interfaces() {
                let wanted = contents
                    .platforms
                    .iter()
                    .filter(|p| platforms.is_empty() || platforms.contains(p));
                for platform in wanted {
                    if standard == Standard::Fmi2 && !FMI2_PLATFORMS.contains(&platform.as_str()) {
                        println!(
                            "{}: binaries/{platform}/ left out: not a platform of the rules",
                            package.display()
                        );
                        continue;
                    }
                    let dir = out
                        .join("fmus")
                        .join(version(standard))
                        .join(interface)
                        .join(platform)
                        .join(TOOL)
                        .join(fmu.description.version)
                        .join(identifier);
                    write_model_dir(&dir, &package, &references, &fmu, interface)?;
                    written.push(dir);
                    used.push(platform.clone());
                }
            }
        }
    }
    fs::remove_dir_all(&references).map_err(|e| format!("{}: {e}", references.display()))?;
    if let Some(missing) = platforms.iter().find(|p| !used.contains(p)) {
        return Err(format!(
            "no package in {} has binaries/{missing}/",
            fmu_dir.display()
        ));
    }
    println!(
        "wrote {} cross-check model directories under {}",
        written.len(),
        out.join("fmus").display()
    );
    Ok(written)
}

/// The rules' {FMI_Version}.
fn version(standard: Standard) -> &'static str {
    match standard {
        Standard::Fmi3 => "3.0",
        Standard::Fmi2 => "2.0",
    }
}

/// Runs xtask/python/cross_check.py in the project's virtual environment.
fn write_references(dir: &Path) -> Result<(), String> {
    let python = suite::python_env()?;
    let script = root().join("xtask/python/cross_check.py");
    suite::run_command(Command::new(python).arg(&script).arg(dir), false)
}

/// What the rules need to know of a package: its interfaces and platforms.
struct Contents {
    co_simulation: bool,
    model_exchange: bool,
    platforms: Vec<String>,
}

impl Contents {
    fn read(package: &Path) -> Result<Self, String> {
        let error = |e: &dyn std::fmt::Display| format!("{}: {e}", package.display());
        let file = fs::File::open(package).map_err(|e| error(&e))?;
        let mut archive = zip::ZipArchive::new(file).map_err(|e| error(&e))?;
        let names: Vec<String> = archive
            .file_names()
            .map(|name| name.map(String::from))
            .collect::<Result<_, _>>()
            .map_err(|e| error(&e))?;
        let mut platforms: Vec<String> = names
            .iter()
            .filter_map(|name| name.strip_prefix("binaries/")?.split_once('/'))
            .map(|(platform, _)| platform.to_string())
            .collect();
        platforms.sort();
        platforms.dedup();
        if platforms.is_empty() {
            return Err(error(&"no binaries/<platform>/ in the package"));
        }
        let mut xml = String::new();
        archive
            .by_name("modelDescription.xml")
            .map_err(|e| error(&e))?
            .read_to_string(&mut xml)
            .map_err(|e| error(&e))?;
        Ok(Self {
            co_simulation: xml.contains("<CoSimulation "),
            model_exchange: xml.contains("<ModelExchange "),
            platforms,
        })
    }

    /// The rules' {FMI_Type} directories of the interfaces the package declares.
    fn interfaces(&self) -> Vec<&'static str> {
        [("cs", self.co_simulation), ("me", self.model_exchange)]
            .into_iter()
            .filter_map(|(name, declared)| declared.then_some(name))
            .collect()
    }
}

fn write_model_dir(
    dir: &Path,
    package: &Path,
    references: &Path,
    fmu: &fmu::Fmu,
    interface: &str,
) -> Result<(), String> {
    let identifier = fmu.description.model_identifier;
    let error = |path: &Path, e: std::io::Error| format!("{}: {e}", path.display());
    fs::create_dir_all(dir).map_err(|e| error(dir, e))?;
    let copy = |from: &Path, name: String| {
        let to = dir.join(name);
        fs::copy(from, &to).map(|_| ()).map_err(|e| error(&to, e))
    };
    copy(package, format!("{identifier}.fmu"))?;
    for suffix in ["_in.csv", "_ref.csv"] {
        copy(
            &references.join(format!("{identifier}{suffix}")),
            format!("{identifier}{suffix}"),
        )?;
    }
    let opt = dir.join(format!("{identifier}_ref.opt"));
    fs::write(&opt, options(fmu, interface)).map_err(|e| error(&opt, e))?;
    let readme = dir.join("README.md");
    fs::write(&readme, readme_text(fmu, interface)).map_err(|e| error(&readme, e))
}

/// `<model>_ref.opt`: the default experiment; in Co-Simulation its communication step and
/// the plant's internal tolerance (its `rtol` start), in Model Exchange a variable-step
/// solver (StepSize 0) at a tolerance that a stiff solver such as CVode's BDF meets. No
/// SolverType: fmpy's reader takes every value as a number.
fn options(fmu: &fmu::Fmu, interface: &str) -> String {
    let (start, stop, step) = fmu.description.default_experiment;
    let (step, rtol) = match interface {
        "me" => (0.0, 1e-8),
        _ => (step, 1e-6),
    };
    format!(
        "StartTime, {start:?}\nStopTime, {stop:?}\nStepSize, {step:?}\nRelTol, {rtol:e}\n\
         OutputIntervalLength, 0.001\n"
    )
}

fn readme_text(fmu: &fmu::Fmu, interface: &str) -> String {
    let description = fmu.description;
    let experiment = if description.model_exchange.is_some() {
        "All parameters at their start values: the arm starts held at its operating point \
         θ = 0 (`initialization = equilibrium`). `forearm_plant_in.csv` gives full biceps \
         excitation for 0.1 s, then the excitation that holds the operating point: the arm \
         swings, the tendons turn slack or taut seven times, and it settles back.\n\n\
         The reference is not the FMU's output: it is the project's independent Python model \
         (`tests/python/reference_model.py`, written from the specification, scipy DOP853 at \
         rtol 1e-10, each tendon slack/taut switch located as an event)."
    } else {
        "All parameters at their start values (full-state LQR). `forearm_lqr_in.csv` gives \
         the sensor signals y1 … y8 of the plant's cross-check swing.\n\n\
         The reference is not the FMU's output: it is the law u = sat(un − K (C⁻¹y − xn)) \
         with K, xn, un from the project's independent design (`tests/python/test_closed_loop.py`: \
         Jacobians of the Python reference model by central differences, Riccati equation \
         by scipy)."
    };
    let interface = match interface {
        "me" => {
            "Model Exchange. The model is stiff: use a stiff solver (CVode BDF) at a relative \
             tolerance of 1e-6 or tighter, 1e-8 in the options here (see the project README's \
             Model Exchange section)."
        }
        _ if description.model_exchange.is_some() => "Co-Simulation, communication step 1 ms.",
        _ => {
            "Co-Simulation, communication step 1 ms. u is a direct feedthrough of y: an \
             importer that records the outputs after each step sees u one step after the y \
             that made it."
        }
    };
    format!(
        "# {name} ({identifier})\n\n{text}\n\n{interface}\n\n## Experiment\n\n{experiment}\n\n\
         Regenerate this tree with `cargo xtask cross-check` in the forearm FMU project.\n",
        name = description.model_name,
        identifier = description.model_identifier,
        text = description.description,
    )
}
