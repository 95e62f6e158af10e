//! `cargo xtask fmu`: build the FMUs' libraries in release mode and package each FMU for
//! FMI 3.0 and FMI 2.0 around the same binary.

use crate::root;
use forearm::fmi::description::{Causality, Description, Kind};
use forearm::muscle_set::MuscleSet;
use std::fmt::Write as _;
use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use zip::write::SimpleFileOptions;

/// One FMU: its cargo package, the library that package builds, and its description.
pub struct Fmu {
    pub package: &'static str,
    /// The file stem of the built library (`forearm_plant` of libforearm_plant.so); the FMU
    /// stores it under its model identifier.
    pub library: &'static str,
    pub description: &'static Description,
    /// Sections of the documentation page before the variable table (HTML).
    pub documentation: &'static str,
    /// Whether modelDescription/ holds its descriptions (the project's FMUs), which must
    /// equal the generated ones.
    pub checked_in: bool,
}

/// The thesis's forearm FMUs, plant first.
pub fn fmus() -> [Fmu; 2] {
    [
        Fmu {
            package: "forearm-plant-fmu",
            library: "forearm_plant",
            description: &forearm::fmi::plant::DESCRIPTION,
            documentation: include_str!("../doc/plant.html"),
            checked_in: true,
        },
        Fmu {
            package: "forearm-lqr-fmu",
            library: "forearm_lqr",
            description: &forearm::fmi::lqr::DESCRIPTION,
            documentation: include_str!("../doc/lqr.html"),
            checked_in: true,
        },
    ]
}

/// The reference source of movements, whose outputs drive the controller's `reference.*`
/// inputs in the SSP's reaching loop.
pub fn reference_fmu() -> Fmu {
    Fmu {
        package: "forearm-reference-fmu",
        library: "forearm_reference",
        description: &forearm::fmi::reference::DESCRIPTION,
        documentation: include_str!("../doc/reference.html"),
        checked_in: true,
    }
}

/// Every FMU of the thesis's forearm: the closed loop's two and the reference.
pub fn forearm_fmus() -> [Fmu; 3] {
    let [plant, lqr] = fmus();
    [plant, lqr, reference_fmu()]
}

/// The project's other muscle sets' FMUs (elbow6), plant first, each set's pair in turn.
pub fn set_fmus() -> Vec<Fmu> {
    set_pair(
        &forearm::muscle_set::elbow6_set(),
        ["elbow6-plant-fmu", "elbow6-lqr-fmu"],
        ["elbow6_plant", "elbow6_lqr"],
        true,
    )
}

/// The plant and controller FMUs of `set`, built by `packages` into `libraries`.
fn set_pair(
    set: &MuscleSet,
    packages: [&'static str; 2],
    libraries: [&'static str; 2],
    checked_in: bool,
) -> Vec<Fmu> {
    vec![
        Fmu {
            package: packages[0],
            library: libraries[0],
            description: forearm::fmi::set::plant_description(set),
            documentation: include_str!("../doc/set_plant.html"),
            checked_in,
        },
        Fmu {
            package: packages[1],
            library: libraries[1],
            description: forearm::fmi::set::lqr_description(set),
            documentation: include_str!("../doc/set_lqr.html"),
            checked_in,
        },
    ]
}

/// The FMI versions every FMU is packaged for, from one library that exports both.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Standard {
    Fmi3,
    Fmi2,
}

impl Standard {
    pub const ALL: [Self; 2] = [Self::Fmi3, Self::Fmi2];

    /// What the FMU's file names add to the model identifier.
    pub fn suffix(self) -> &'static str {
        match self {
            Self::Fmi3 => "",
            Self::Fmi2 => "_fmi2",
        }
    }

    fn name(self) -> &'static str {
        match self {
            Self::Fmi3 => "FMI 3.0",
            Self::Fmi2 => "FMI 2.0",
        }
    }

    fn model_description(self, description: &Description) -> String {
        match self {
            Self::Fmi3 => description.to_xml(),
            Self::Fmi2 => description.to_fmi2_xml(),
        }
    }
}

/// The checked-in model description of `fmu` for `standard`.
pub fn model_description_path(fmu: &Fmu, standard: Standard) -> PathBuf {
    root().join("modelDescription").join(format!(
        "{}{}.xml",
        fmu.description.model_identifier,
        standard.suffix()
    ))
}

/// `cargo xtask model-descriptions`: write the model descriptions from the tables.
pub fn write_model_descriptions() -> Result<(), String> {
    write_compiled_sets()?;
    for fmu in forearm_fmus().into_iter().chain(set_fmus()) {
        for standard in Standard::ALL {
            let path = model_description_path(&fmu, standard);
            fs::create_dir_all(path.parent().expect("has a parent")).map_err(|e| e.to_string())?;
            fs::write(&path, standard.model_description(fmu.description))
                .map_err(|e| format!("{}: {e}", path.display()))?;
            println!("wrote {}", path.display());
        }
    }
    Ok(())
}

/// Writes src/muscle_sets/<set>.rs, the Rust the FMU libraries are built with, from each of
/// the project's set files.
fn write_compiled_sets() -> Result<(), String> {
    for name in ["forearm", "elbow6"] {
        let folder = root().join("src/muscle_sets");
        let set =
            MuscleSet::load(&folder.join(format!("{name}.toml"))).map_err(|e| e.to_string())?;
        let path = folder.join(format!("{name}.rs"));
        fs::write(&path, set.to_rust()).map_err(|e| format!("{}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

/// The model description the table generates; for the project's FMUs the checked-in one,
/// which must equal it.
fn checked_model_description(fmu: &Fmu, standard: Standard) -> Result<String, String> {
    if !fmu.checked_in {
        return Ok(standard.model_description(fmu.description));
    }
    let path = model_description_path(fmu, standard);
    let checked = fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    if checked != standard.model_description(fmu.description) {
        return Err(format!(
            "{} differs from the variable table: run `cargo xtask model-descriptions` and commit it",
            path.display()
        ));
    }
    Ok(checked)
}

/// One platform's build of an FMU library: its directory under `binaries/` in each standard.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Platform {
    pub fmi3: &'static str,
    pub fmi2: &'static str,
}

impl Platform {
    pub fn directory(self, standard: Standard) -> &'static str {
        match standard {
            Standard::Fmi3 => self.fmi3,
            Standard::Fmi2 => self.fmi2,
        }
    }
}

/// The platform `cargo xtask fmu` builds for.
pub const NATIVE: Platform = Platform {
    fmi3: "x86_64-linux",
    fmi2: "linux64",
};

/// Builds the FMU libraries and packages every FMU into target/fmu/, for FMI 3
/// (`forearm_plant.fmu`, …) and FMI 2 (`forearm_plant_fmi2.fmu`, …) with the same binary,
/// stripped (its debug info beside it as target/fmu/forearm_plant.so.debug, …).
/// Returns the FMI 3 packages' paths, plant first, which the demo and the figures run.
pub fn package_all() -> Result<Vec<PathBuf>, String> {
    build_and_package(&fmus(), &[])
}

/// [`package_all`] and the reference FMU (`forearm_reference.fmu`, …), in one build;
/// returns the FMI 3 packages' paths: plant, controller, reference.
pub fn package_forearm() -> Result<Vec<PathBuf>, String> {
    build_and_package(&forearm_fmus(), &[])
}

/// `cargo xtask fmu`: the forearm's FMUs and those of the project's other sets.
pub fn package_project() -> Result<(), String> {
    package_forearm()?;
    build_and_package(&set_fmus(), &[]).map(|_| ())
}

/// `cargo xtask fmu --muscles FILE`: the plant and controller FMUs of a user's set,
/// `target/fmu/<name>_plant.fmu` and `<name>_lqr.fmu` (and their FMI 2 versions). Returns the
/// FMI 3 packages' paths, plant first.
pub fn package_user_set(file: &Path) -> Result<Vec<PathBuf>, String> {
    let set = MuscleSet::load(file).map_err(|e| e.to_string())?;
    if ["forearm", "elbow6"].contains(&set.name.as_str()) {
        return Err(format!(
            "{}: name = {:?}: the project's own FMUs have that name; give the set another",
            file.display(),
            set.name
        ));
    }
    let absolute = std::path::absolute(file).map_err(|e| format!("{}: {e}", file.display()))?;
    let fmus = set_pair(
        &set,
        ["set-plant-fmu", "set-lqr-fmu"],
        ["set_plant", "set_lqr"],
        false,
    );
    let environment = [("FOREARM_MUSCLE_SET", absolute.display().to_string())];
    build_and_package(&fmus, &environment)
}

/// Builds the libraries of `fmus` (with `environment` set for cargo) and packages each for
/// FMI 3 and FMI 2 into target/fmu/; returns the FMI 3 packages' paths.
fn build_and_package(fmus: &[Fmu], environment: &[(&str, String)]) -> Result<Vec<PathBuf>, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut command = Command::new(cargo);
    command
        .current_dir(root())
        .args(["build", "--release", "--quiet"]);
    for fmu in fmus {
        command.args(["-p", fmu.package]);
    }
    for (key, value) in environment {
        command.env(key, value);
    }
    let status = command.status().map_err(|e| format!("cargo build: {e}"))?;
    if !status.success() {
        return Err(format!(
            "cargo build of the FMU libraries failed ({status})"
        ));
    }
    let out_dir = root().join("target/fmu");
    fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let mut fmi3 = vec![];
    for fmu in fmus {
        let identifier = fmu.description.model_identifier;
        let built = root().join(format!("target/release/lib{}.so", fmu.library));
        let library = out_dir.join(format!("{identifier}.so"));
        let debug_info = out_dir.join(format!("{identifier}.so.debug"));
        objcopy(&[&built, &debug_info], &["--only-keep-debug"])?;
        let link = format!("--add-gnu-debuglink={}", debug_info.display());
        objcopy(&[&built, &library], &["--strip-all", &link])?;
        let libraries = [(NATIVE, library)];
        fmi3.push(package(fmu, Standard::Fmi3, &libraries, &out_dir)?);
        package(fmu, Standard::Fmi2, &libraries, &out_dir)?;
    }
    Ok(fmi3)
}

/// The path of `name`, one of the LLVM tools rustc ships for its host (rust-objcopy,
/// rust-lld).
pub fn rust_tool(name: &str) -> Result<PathBuf, String> {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let print = |what: &str| {
        let out = Command::new(&rustc)
            .args(["--print", what])
            .output()
            .map_err(|e| format!("{rustc} --print {what}: {e}"))?;
        Ok::<_, String>(String::from_utf8_lossy(&out.stdout).trim().to_owned())
    };
    Ok(PathBuf::from(print("sysroot")?)
        .join("lib/rustlib")
        .join(print("host-tuple")?)
        .join("bin")
        .join(name))
}

/// Runs the Rust toolchain's llvm-objcopy (`rust-objcopy`, shipped with rustc for every
/// host, which reads and writes ELF, PE and Mach-O alike) with `options` on `files`.
pub fn objcopy(files: &[&Path], options: &[&str]) -> Result<(), String> {
    let tool = rust_tool("rust-objcopy")?;
    let status = Command::new(&tool)
        .args(options)
        .args(files)
        .status()
        .map_err(|e| format!("{}: {e}", tool.display()))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "{} {options:?} {files:?} failed ({status})",
            tool.display()
        ))
    }
}

/// Packages `fmu` for `standard` into `out_dir` with one library per platform, each
/// `(platform, file)` stored as `binaries/<platform's directory>/<identifier>.<extension>`.
pub fn package(
    fmu: &Fmu,
    standard: Standard,
    libraries: &[(Platform, PathBuf)],
    out_dir: &Path,
) -> Result<PathBuf, String> {
    let identifier = fmu.description.model_identifier;
    let xml = with_generation_date(&checked_model_description(fmu, standard)?);
    let path = out_dir.join(format!("{identifier}{}.fmu", standard.suffix()));
    let file = fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let page = documentation(fmu, standard);
    let mut entries: Vec<(String, Vec<u8>)> = vec![
        ("modelDescription.xml".into(), xml.into_bytes()),
        ("documentation/index.html".into(), page.into_bytes()),
    ];
    for (platform, library) in libraries {
        let extension = library
            .extension()
            .and_then(|e| e.to_str())
            .ok_or_else(|| format!("{}: no file extension", library.display()))?;
        let binary = fs::read(library).map_err(|e| format!("{}: {e}", library.display()))?;
        let name = format!(
            "binaries/{}/{identifier}.{extension}",
            platform.directory(standard)
        );
        entries.push((name, binary));
    }
    for (name, data) in entries {
        zip.start_file(name.as_str(), options)
            .and_then(|()| zip.write_all(&data).map_err(Into::into))
            .map_err(|e| format!("{}: {name}: {e}", path.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    println!("packaged {}", path.display());
    Ok(path)
}

/// The attribute after which the packaged descriptions carry their generationDateAndTime.
const GENERATION_TOOL: &str = r#"generationTool="forearm (cargo xtask)""#;

/// `xml` with generationDateAndTime set to the date of the commit checked out, in UTC, so
/// that one commit always packages the same bytes (the zip entries carry no time of their
/// own). The checked-in descriptions leave it out: they would drift at every commit. Outside
/// a git checkout the packages leave it out too.
fn with_generation_date(xml: &str) -> String {
    let date = Command::new("git")
        .current_dir(root())
        .env("TZ", "UTC")
        .args([
            "log",
            "-1",
            "--date=format-local:%Y-%m-%dT%H:%M:%SZ",
            "--format=%cd",
        ])
        .output()
        .ok()
        .filter(|out| out.status.success())
        .map(|out| String::from_utf8_lossy(&out.stdout).trim().to_owned())
        .filter(|date| !date.is_empty());
    match date {
        Some(date) => xml.replacen(
            GENERATION_TOOL,
            &format!(r#"{GENERATION_TOOL} generationDateAndTime="{date}""#),
            1,
        ),
        None => xml.to_owned(),
    }
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// What the FMI 2.0 page adds: where its state machine differs from FMI 3.0's.
const FMI2_NOTES: &str = "\n<h2>FMI 2.0</h2>\n<ul>\n<li>The same binary, variables, value \
    references and behaviour as the FMI 3.0 FMU; Float64 variables are Real, Enumerations are \
    read and set with fmi2GetInteger and fmi2SetInteger.</li>\n<li>fmi2SetupExperiment gives \
    startTime and stopTime. Nothing can be read in instantiated, and in Initialization Mode \
    only outputs and calculated parameters. Inputs can be set from instantiated on (FMI 2.0 \
    lets them wait for Initialization Mode; an input set earlier acts from the start).</li>\n<li>After \
    fmi2Discard the FMU is in stepFailed: fmi2GetRealStatus(fmi2LastSuccessfulTime) gives the \
    time it stayed at, and fmi2SetFMUstate of a state saved before the step retries it. After \
    fmi2Error only reading, fmi2SetFMUstate, fmi2Reset and fmi2FreeInstance are \
    allowed.</li>\n<li>Model Exchange (plant): fmi2Instantiate with fmi2ModelExchange, then \
    eventMode after fmi2ExitInitializationMode, fmi2NewDiscreteStates, \
    fmi2EnterContinuousTimeMode; fmi2GetDirectionalDerivative in both interfaces.</li>\n\
    <li>Not provided: input interpolation, output derivatives, asynchronous steps.</li>\n</ul>\n";

/// The documentation page of `fmu` for `standard`: the FMU's own sections (naming that
/// standard's functions), then every variable.
fn documentation(fmu: &Fmu, standard: Standard) -> String {
    let d = fmu.description;
    let mut html = String::new();
    let _ = write!(
        html,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{name}</title>\
         <style>body{{font-family:sans-serif;max-width:60em;margin:auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #999;padding:2px 6px;text-align:left}}code{{white-space:nowrap}}</style>\
         </head><body>\n<h1>{name} <small>({id}{suffix}.fmu, {standard} {interfaces}, version {version})</small></h1>\n\
         <p>{description}</p>\n",
        name = escape(d.model_name),
        id = d.model_identifier,
        suffix = standard.suffix(),
        standard = standard.name(),
        version = d.version,
        description = escape(d.description),
        interfaces = if d.model_exchange.is_some() {
            "Model Exchange and co-simulation"
        } else {
            "co-simulation"
        },
    );
    match standard {
        Standard::Fmi3 => html.push_str(fmu.documentation),
        Standard::Fmi2 => {
            html.push_str(&fmu.documentation.replace("fmi3", "fmi2"));
            html.push_str(FMI2_NOTES);
        }
    }
    html.push_str(
        "\n<h2>Variables</h2>\n<table><tr><th>name</th><th>value reference</th><th>causality</th>\
         <th>unit</th><th>start</th><th>range</th><th>description</th></tr>\n",
    );
    for v in d.variables {
        let causality = match v.causality {
            Causality::Independent => "independent",
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculated parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        };
        let (unit, start, range) = match v.kind {
            Kind::Float64 {
                quantity,
                start,
                min,
                max,
            } => (
                quantity.unit.name.to_owned(),
                start.map_or(String::new(), |s| s.to_string()),
                match (min, max) {
                    (Some(lo), Some(hi)) => format!("[{lo}, {hi}]"),
                    _ => String::new(),
                },
            ),
            Kind::Enumeration {
                declared_type,
                start,
            } => (
                String::new(),
                declared_type.name_of(start).unwrap_or_default().to_owned(),
                declared_type
                    .items
                    .iter()
                    .map(|(item, _)| *item)
                    .collect::<Vec<_>>()
                    .join(", "),
            ),
            Kind::Boolean { start } => (String::new(), start.to_string(), "false, true".into()),
            Kind::Int64 { start, min, max } => {
                (String::new(), start.to_string(), format!("[{min}, {max}]"))
            }
            Kind::String { start } => (String::new(), format!("{start:?}"), "text".into()),
        };
        let _ = writeln!(
            html,
            "<tr><td><code>{}</code></td><td>{}</td><td>{causality}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td></tr>",
            escape(v.name),
            v.value_reference,
            escape(&unit),
            escape(&start),
            escape(&range),
            escape(v.description),
        );
    }
    html.push_str("</table>\n</body></html>\n");
    html
}
