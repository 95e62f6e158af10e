//! `cargo xtask fmu`: build the FMUs' libraries in release mode and package them.

use crate::root;
use forearm::fmi::description::{Causality, Description, Kind};
use std::fmt::Write as _;
use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use zip::write::SimpleFileOptions;

/// One FMU of the project: its cargo package and its description.
pub struct Fmu {
    pub package: &'static str,
    pub description: &'static Description,
    /// Sections of the documentation page before the variable table (HTML).
    pub documentation: &'static str,
}

pub fn fmus() -> [Fmu; 2] {
    [
        Fmu {
            package: "forearm-plant-fmu",
            description: &forearm::fmi::plant::DESCRIPTION,
            documentation: include_str!("../doc/plant.html"),
        },
        Fmu {
            package: "forearm-lqr-fmu",
            description: &forearm::fmi::lqr::DESCRIPTION,
            documentation: include_str!("../doc/lqr.html"),
        },
    ]
}

/// The checked-in model description of `fmu`.
pub fn model_description_path(fmu: &Fmu) -> PathBuf {
    root()
        .join("modelDescription")
        .join(format!("{}.xml", fmu.description.model_identifier))
}

/// `cargo xtask model-descriptions`: write the model descriptions from the tables.
pub fn write_model_descriptions() -> Result<(), String> {
    for fmu in fmus() {
        let path = model_description_path(&fmu);
        fs::create_dir_all(path.parent().expect("has a parent")).map_err(|e| e.to_string())?;
        fs::write(&path, fmu.description.to_xml())
            .map_err(|e| format!("{}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

/// The checked-in model description, which must equal the one the table generates.
fn checked_model_description(fmu: &Fmu) -> Result<String, String> {
    let path = model_description_path(fmu);
    let checked = fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    if checked != fmu.description.to_xml() {
        return Err(format!(
            "{} differs from the variable table: run `cargo xtask model-descriptions` and commit it",
            path.display()
        ));
    }
    Ok(checked)
}

/// Builds and packages every FMU into target/fmu/; returns their paths.
pub fn package_all() -> Result<Vec<PathBuf>, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut command = Command::new(cargo);
    command
        .current_dir(root())
        .args(["build", "--release", "--quiet"]);
    for fmu in fmus() {
        command.args(["-p", fmu.package]);
    }
    let status = command.status().map_err(|e| format!("cargo build: {e}"))?;
    if !status.success() {
        return Err(format!(
            "cargo build of the FMU libraries failed ({status})"
        ));
    }
    let out_dir = root().join("target/fmu");
    fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    fmus().iter().map(|fmu| package(fmu, &out_dir)).collect()
}

fn package(fmu: &Fmu, out_dir: &Path) -> Result<PathBuf, String> {
    let identifier = fmu.description.model_identifier;
    let xml = checked_model_description(fmu)?;
    let library = root().join(format!("target/release/lib{identifier}.so"));
    let binary = fs::read(&library).map_err(|e| format!("{}: {e}", library.display()))?;
    let path = out_dir.join(format!("{identifier}.fmu"));
    let file = fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let page = documentation(fmu);
    let entries: [(String, &[u8]); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes()),
        (format!("binaries/x86_64-linux/{identifier}.so"), &binary),
        ("documentation/index.html".into(), page.as_bytes()),
    ];
    for (name, data) in entries {
        zip.start_file(name.as_str(), options)
            .and_then(|()| zip.write_all(data).map_err(Into::into))
            .map_err(|e| format!("{}: {name}: {e}", path.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    println!("packaged {}", path.display());
    Ok(path)
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The documentation page: the FMU's own sections, then every variable.
fn documentation(fmu: &Fmu) -> String {
    let d = fmu.description;
    let mut html = String::new();
    let _ = write!(
        html,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{name}</title>\
         <style>body{{font-family:sans-serif;max-width:60em;margin:auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #999;padding:2px 6px;text-align:left}}code{{white-space:nowrap}}</style>\
         </head><body>\n<h1>{name} <small>({id}.fmu, FMI 3.0 co-simulation, version {version})</small></h1>\n\
         <p>{description}</p>\n",
        name = escape(d.model_name),
        id = d.model_identifier,
        version = d.version,
        description = escape(d.description),
    );
    html.push_str(fmu.documentation);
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
