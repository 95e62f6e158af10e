//! `cargo xtask ssp`: the closed loop as SSP 1.0 packages (System Structure and
//! Parameterization): the FMUs, their connections and a parameter set, for SSP tools (fmpy's
//! `simulate_ssp`, fmu-manipulation-toolbox's `fmucontainer`). Each system comes with the
//! FMI 2.0 FMUs (`target/fmu/<system>.ssp`) and with the FMI 3 ones (`<system>_fmi3.ssp`).
//!
//! - `forearm_loop`: plant and controller from the thesis's perturbed start. The parameter
//!   set starts the plant at x0 = xn + z0 (initialization = explicit), xn the operating point
//!   the controller designs at, computed here by the same library code the controller FMU
//!   runs, so the start is the one `cargo xtask demo` reads from the controller.
//! - `forearm_reach`: the reaching movement of issue 16. `forearm_reference` sends a
//!   minimum-jerk reference from θ = 0 to θ = −π/4 in 0.5 s to the controller's
//!   `reference.angle` and `reference.velocity`; the controller (joint-position weight,
//!   r = 1e-5) schedules its gains and holding excitations along it (`scheduling = true`,
//!   `feedforward = true`); the plant starts at rest at its operating point θ = 0
//!   (initialization = equilibrium); both use `geometry = consistent`, whose paths are the
//!   moment arms' integrals (the thesis's biceps is non-conservative past θ ≈ −0.405 rad).

use crate::{fmu, root};
use forearm::FormulationKind;
use forearm::Params;
use forearm::control::linearize::state_vector;
use forearm::control::lqr::PERTURBATION;
use forearm::fmi::description::Enumeration;
use forearm::fmi::lqr::STRATEGY;
use forearm::fmi::plant::{GEOMETRY, INITIALIZATION};
use forearm::operating_point::operating_point;
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

/// The plant outputs the system exposes beside the coupled signals.
const RECORDED: [&str; 5] = [
    "elbow.angle",
    "biceps.tendon_force",
    "triceps.tendon_force",
    "biceps.activation",
    "triceps.activation",
];
/// What the reaching system exposes beside the plant's RECORDED outputs.
const REFERENCE_ANGLE: &str = "reference.angle";
/// The reference inputs of the controller that the reference FMU's outputs drive.
const REFERENCE: [&str; 2] = [REFERENCE_ANGLE, "reference.velocity"];
/// The reach: minimum jerk from 0 to −π/4 rad in 0.5 s, then held to 2 s.
const REACH_TARGET: f64 = -PI / 4.0;
const REACH_DURATION: f64 = 0.5;
/// The controller's strategy and r for the reach: the design `cargo xtask demo --reach` runs
/// (xtask/python/reaching.py, `DESIGNS[-1]`), which meets issue 16's tracking targets.
const REACH_DESIGN: (&str, f64) = ("joint_position", 1e-5);

/// Packages the FMUs and writes every SSP package; returns their paths (FMI 2, FMI 3 of each
/// system in turn).
pub fn write_all() -> Result<Vec<PathBuf>, String> {
    fmu::package_forearm()?;
    write_packages(&root().join("target/fmu"))
}

/// Writes every SSP package into `dir` around the FMUs packaged there; returns their paths
/// (FMI 2, FMI 3 of each system in turn).
pub fn write_packages(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut paths = vec![];
    for system in [perturbed_loop()?, reach()] {
        let ssd = system.structure();
        for (suffix, out) in [("_fmi2", ".ssp"), ("", "_fmi3.ssp")] {
            let path = dir.join(format!("{}{out}", system.name));
            let fmus: Vec<(&str, PathBuf)> = system
                .components
                .iter()
                .map(|c| (c.name, dir.join(format!("forearm_{}{suffix}.fmu", c.name))))
                .collect();
            write_package(&path, &ssd, &fmus)?;
            println!("packaged {}", path.display());
            paths.push(path);
        }
    }
    Ok(paths)
}

/// One parameter of a set: (component.variable, SSV type, value).
type Parameter = (String, &'static str, String);

/// A connector of a component: (component, connector name).
type End = (&'static str, String);

/// A component: `resources/forearm_<name>.fmu` with the connectors the system uses.
struct Component {
    name: &'static str,
    inputs: Vec<String>,
    outputs: Vec<String>,
}

/// An SSP system: its components, the connections between them, the connectors it exposes
/// (each a component's output of the same name) and one parameter set.
struct System {
    name: &'static str,
    description: &'static str,
    parameter_set: &'static str,
    parameters: Vec<Parameter>,
    components: Vec<Component>,
    /// ((component, output), (component, input)).
    connections: Vec<(End, End)>,
    /// (component, output) exposed as the system's output of that name.
    exposed: Vec<(&'static str, &'static str)>,
    stop_time: &'static str,
}

fn names(names: &[&str]) -> Vec<String> {
    names.iter().map(|n| (*n).to_owned()).collect()
}

/// The plant and the controller, y1…y8 from the plant to the controller and u1, u2 back,
/// the recorded plant outputs exposed; the controller takes `extra_inputs` besides y.
fn closed_loop(extra_inputs: &[&str]) -> (Vec<Component>, Vec<(End, End)>) {
    let signals: Vec<String> = (1..=8).map(|k| format!("y{k}")).collect();
    let excitations = names(&["u1", "u2"]);
    let mut plant_outputs = signals.clone();
    plant_outputs.extend(names(&RECORDED));
    let mut lqr_inputs = signals.clone();
    lqr_inputs.extend(names(extra_inputs));
    let components = vec![
        Component {
            name: "plant",
            inputs: excitations.clone(),
            outputs: plant_outputs,
        },
        Component {
            name: "lqr",
            inputs: lqr_inputs,
            outputs: excitations.clone(),
        },
    ];
    let mut connections = vec![];
    for y in signals {
        connections.push((("plant", y.clone()), ("lqr", y)));
    }
    for u in excitations {
        connections.push((("lqr", u.clone()), ("plant", u)));
    }
    (components, connections)
}

/// The recorded plant outputs as the system's.
fn recorded() -> Vec<(&'static str, &'static str)> {
    RECORDED.iter().map(|name| ("plant", *name)).collect()
}

/// The parameter of `component`'s enumeration `variable` at `item`.
fn item(component: &str, variable: &str, enumeration: &Enumeration, item: &str) -> Parameter {
    let value = enumeration
        .value_of(item)
        .unwrap_or_else(|| panic!("{item} is an item of {}", enumeration.name));
    (
        format!("{component}.{variable}"),
        "Integer",
        value.to_string(),
    )
}

/// A Float64 parameter, written as the shortest text that reads back to the same bits.
fn real(name: &str, value: f64) -> Parameter {
    (name.into(), "Real", format!("{value:?}"))
}

/// The closed loop from the thesis's perturbed start.
fn perturbed_loop() -> Result<System, String> {
    let (components, connections) = closed_loop(&[]);
    Ok(System {
        name: "forearm_loop",
        description: "forearm_plant under forearm_lqr (full-state LQR, r = 0.01) from the \
                      thesis's perturbation xn + z0",
        parameter_set: "perturbed_start",
        parameters: perturbed_start()?,
        components,
        connections,
        exposed: recorded(),
        stop_time: "3",
    })
}

/// The SSD's parameter set of the perturbed start.
fn perturbed_start() -> Result<Vec<Parameter>, String> {
    let p = Params::default();
    let op = operating_point(&p, 0.0).map_err(|e| e.to_string())?;
    let xn: [f64; 8] = state_vector(&op.state);
    let mut set = vec![
        item("lqr", "strategy", &STRATEGY, "full_state"),
        item("plant", "initialization", &INITIALIZATION, "explicit"),
    ];
    let names = forearm::Params::default().names();
    for k in 0..8 {
        let name = FormulationKind::ForceVelocity.state_name(&names, k);
        set.push(real(
            &format!("plant.initial.{name}"),
            xn[k] + PERTURBATION[k],
        ));
    }
    Ok(set)
}

/// The reaching movement: the reference FMU drives the scheduled controller.
fn reach() -> System {
    let (mut components, mut connections) = closed_loop(&REFERENCE);
    components.insert(
        0,
        Component {
            name: "reference",
            inputs: vec![],
            outputs: names(&REFERENCE),
        },
    );
    for name in REFERENCE {
        connections.push((("reference", name.to_owned()), ("lqr", name.to_owned())));
    }
    let mut exposed = recorded();
    exposed.push(("reference", REFERENCE_ANGLE));
    let parameters = vec![
        real("reference.start_angle", 0.0),
        real("reference.target_angle", REACH_TARGET),
        real("reference.start_time", 0.0),
        real("reference.duration", REACH_DURATION),
        item("lqr", "strategy", &STRATEGY, REACH_DESIGN.0),
        real("lqr.r", REACH_DESIGN.1),
        // fmpy's simulate_ssp reads any Boolean text as true (it tests value != 0.0): only
        // true is written (feedforward is true by default: written to say so).
        ("lqr.scheduling".into(), "Boolean", "true".into()),
        ("lqr.feedforward".into(), "Boolean", "true".into()),
        item("lqr", "geometry", &GEOMETRY, "consistent"),
        item("plant", "geometry", &GEOMETRY, "consistent"),
        item("plant", "initialization", &INITIALIZATION, "equilibrium"),
        real("plant.initial.elbow.angle", 0.0),
    ];
    System {
        name: "forearm_reach",
        description: "forearm_plant under forearm_lqr (joint-position LQR, r = 1e-5, gains and \
                      holding excitations scheduled along the reference) following \
                      forearm_reference's minimum-jerk reach from rest at 0 to -pi/4 rad in \
                      0.5 s, consistent geometry",
        parameter_set: "reach",
        parameters,
        components,
        connections,
        exposed,
        stop_time: "2",
    }
}

impl System {
    /// SystemStructure.ssd: the exposed connectors, the parameter set, the components and
    /// their connections.
    fn structure(&self) -> String {
        let mut x = format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
             <ssd:SystemStructureDescription \
             xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
             xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
             xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
             version=\"1.0\" name=\"{name}\">\n\
             \x20 <ssd:System name=\"{name}\" description=\"{description}\">\n\
             \x20   <ssd:Connectors>\n",
            name = self.name,
            description = self.description,
        );
        for (_, name) in &self.exposed {
            let _ = writeln!(
                x,
                "      <ssd:Connector name=\"{name}\" kind=\"output\"><ssc:Real/></ssd:Connector>"
            );
        }
        let _ = write!(
            x,
            "    </ssd:Connectors>\n    <ssd:ParameterBindings>\n      <ssd:ParameterBinding>\n\
             \x20       <ssd:ParameterValues>\n\
             \x20         <ssv:ParameterSet version=\"1.0\" name=\"{}\">\n\
             \x20           <ssv:Parameters>\n",
            self.parameter_set
        );
        for (name, kind, value) in &self.parameters {
            let _ = writeln!(
                x,
                "              <ssv:Parameter name=\"{name}\"><ssv:{kind} value=\"{value}\"/></ssv:Parameter>"
            );
        }
        x.push_str(
            "            </ssv:Parameters>\n          </ssv:ParameterSet>\n\
             \x20       </ssd:ParameterValues>\n      </ssd:ParameterBinding>\n\
             \x20   </ssd:ParameterBindings>\n    <ssd:Elements>\n",
        );
        for c in &self.components {
            let _ = writeln!(
                x,
                "      <ssd:Component name=\"{name}\" type=\"application/x-fmu-sharedlibrary\" \
                 source=\"resources/forearm_{name}.fmu\">\n        <ssd:Connectors>",
                name = c.name
            );
            for (kind, names) in [("input", &c.inputs), ("output", &c.outputs)] {
                for n in names {
                    let _ = writeln!(
                        x,
                        "          <ssd:Connector name=\"{n}\" kind=\"{kind}\"><ssc:Real/></ssd:Connector>"
                    );
                }
            }
            x.push_str("        </ssd:Connectors>\n      </ssd:Component>\n");
        }
        x.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
        let exposed = self
            .exposed
            .iter()
            .map(|(component, name)| ((*component, (*name).to_owned()), ("", (*name).to_owned())));
        for ((from, output), (to, input)) in self.connections.iter().cloned().chain(exposed) {
            let end = if to.is_empty() {
                String::new()
            } else {
                format!("endElement=\"{to}\" ")
            };
            let _ = writeln!(
                x,
                "      <ssd:Connection startElement=\"{from}\" startConnector=\"{output}\" \
                 {end}endConnector=\"{input}\"/>"
            );
        }
        let _ = write!(
            x,
            "    </ssd:Connections>\n  </ssd:System>\n\
             \x20 <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{}\"/>\n\
             </ssd:SystemStructureDescription>\n",
            self.stop_time
        );
        x
    }
}

/// The SSP archive: SystemStructure.ssd and each (component, FMU) as
/// resources/forearm_<component>.fmu.
fn write_package(path: &Path, ssd: &str, fmus: &[(&str, PathBuf)]) -> Result<(), String> {
    let file = fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let zip_error = |e: zip::result::ZipError| format!("{}: {e}", path.display());
    let io_error = |e: std::io::Error| format!("{}: {e}", path.display());
    zip.start_file("SystemStructure.ssd", options)
        .map_err(zip_error)?;
    zip.write_all(ssd.as_bytes()).map_err(io_error)?;
    for (name, fmu) in fmus {
        let bytes = fs::read(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        zip.start_file(format!("resources/forearm_{name}.fmu"), options)
            .map_err(zip_error)?;
        zip.write_all(&bytes).map_err(io_error)?;
    }
    zip.finish().map_err(zip_error)?;
    Ok(())
}
