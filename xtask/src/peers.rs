//! The peer simulators of `cargo xtask bench --peers`: OpenSim and MuJoCo (MyoSuite)
//! running the active scenario, measured by `xtask/python/peers/bench_peers.py` in a
//! virtual environment of their own, `target/bench-venv` (the project's `.venv` is left
//! alone).

use crate::bench::Sample;
use crate::root;
use crate::suite::venv;
use serde_json::Value;
use std::fs;
use std::path::PathBuf;
use std::process::{Command, Stdio};

/// Runs of each peer; their median, minimum and maximum CPU times are reported.
const REPEATS: u32 = 5;

/// One peer's figures, as `bench_peers.py` reports them.
#[derive(Debug, Clone, PartialEq)]
pub struct Peer {
    /// `opensim`, `mujoco` or `mujoco_gym`.
    pub name: String,
    pub version: String,
    /// What was simulated, in words.
    pub simulated: String,
    pub integrator: String,
    /// The integrator's accuracy (error-controlled peers).
    pub accuracy: Option<f64>,
    /// The fixed step in s (fixed-step peers).
    pub timestep: Option<f64>,
    pub states: u64,
    pub steps: u64,
    /// CPU time of one run.
    pub cpu_seconds: Sample,
    pub repeats: u64,
    /// What the CPU time covers.
    pub timed: String,
    /// Forearm angle θ at 3 s in rad (model.md's convention: π/2 hanging).
    pub final_angle: f64,
}

/// A peer's row: its figures, or why it could not run.
#[derive(Debug, Clone, PartialEq)]
pub enum PeerRow {
    Present(Peer),
    Absent { name: String, reason: String },
}

/// The figures of all peers from one run of `bench_peers.py`.
#[derive(Debug, Clone, PartialEq)]
pub struct Peers {
    pub rows: Vec<PeerRow>,
}

/// Installs the peers first when `install`; otherwise uses `target/bench-venv` only if a
/// complete install of the current requirements is there, and returns `Ok(None)` if not.
pub fn measure(install: bool) -> Result<Option<Peers>, String> {
    let Some(python) = bench_env(install)? else {
        eprintln!(
            "peers: no up-to-date target/bench-venv (`cargo xtask bench --peers` installs it)"
        );
        return Ok(None);
    };
    let script = root().join("xtask/python/peers/bench_peers.py");
    let output = Command::new(&python)
        .arg(&script)
        .args(["--repeats", &REPEATS.to_string()])
        .current_dir(target_dir()?)
        .stderr(Stdio::inherit())
        .output()
        .map_err(|e| format!("{}: {e}", python.display()))?;
    if !output.status.success() {
        return Err(format!("{} failed ({})", script.display(), output.status));
    }
    let stdout = String::from_utf8_lossy(&output.stdout);
    parse(&stdout)
        .map(Some)
        .map_err(|e| format!("{}: {e}", script.display()))
}

/// `<root>/target`, created if missing (the venv and the scripts' working directory).
fn target_dir() -> Result<PathBuf, String> {
    let target = root().join("target");
    fs::create_dir_all(&target).map_err(|e| format!("{}: {e}", target.display()))?;
    Ok(target)
}

/// The interpreter of `target/bench-venv`, brought up to the peers' requirements when
/// `install`; pip's output goes to standard error (standard output is the bench's table).
fn bench_env(install: bool) -> Result<Option<PathBuf>, String> {
    let requirements = root().join("xtask/python/peers/requirements.txt");
    venv(
        &target_dir()?.join("bench-venv"),
        &requirements,
        install,
        true,
    )
}

/// Reads the JSON object `bench_peers.py` prints.
fn parse(json: &str) -> Result<Peers, String> {
    let document: Value = serde_json::from_str(json).map_err(|e| format!("not JSON: {e}"))?;
    let peers = document
        .get("peers")
        .and_then(Value::as_object)
        .ok_or("no \"peers\" object")?;
    let rows = peers
        .iter()
        .map(|(name, value)| match value.get("absent") {
            Some(reason) => Ok(PeerRow::Absent {
                name: name.clone(),
                reason: reason.as_str().unwrap_or("unknown").to_owned(),
            }),
            None => peer(value)
                .map(PeerRow::Present)
                .map_err(|e| format!("peer {name}: {e}")),
        })
        .collect::<Result<_, String>>()?;
    Ok(Peers { rows })
}

fn peer(value: &Value) -> Result<Peer, String> {
    let text = |key: &str| {
        value
            .get(key)
            .and_then(Value::as_str)
            .map(str::to_owned)
            .ok_or(format!("no text {key:?}"))
    };
    let count = |key: &str| {
        value
            .get(key)
            .and_then(Value::as_u64)
            .ok_or(format!("no count {key:?}"))
    };
    let number = |value: &Value, key: &str| {
        value
            .get(key)
            .and_then(Value::as_f64)
            .ok_or(format!("no number {key:?}"))
    };
    let cpu = value.get("cpu_seconds").ok_or("no \"cpu_seconds\"")?;
    Ok(Peer {
        name: text("name")?,
        version: text("version")?,
        simulated: text("simulated")?,
        integrator: text("integrator")?,
        accuracy: value.get("accuracy").and_then(Value::as_f64),
        timestep: value.get("timestep").and_then(Value::as_f64),
        states: count("states")?,
        steps: count("steps")?,
        cpu_seconds: Sample {
            median: number(cpu, "median")?,
            min: number(cpu, "min")?,
            max: number(cpu, "max")?,
        },
        repeats: count("repeats")?,
        timed: text("timed")?,
        final_angle: number(value, "final_angle")?,
    })
}

/// Issue 17's side by side, in this run: the project's planner (this xtask's `optimize`)
/// against OpenSim Moco on the peer elbow with the thesis's paths, the reach θ = 0 → −π/4 in
/// 0.5 s on 25 and 50 intervals at tolerance 1e-4, three alternating repeats
/// (xtask/python/planning/compare_moco.py). Returns its Markdown report, or `Ok(None)`
/// without an up-to-date target/bench-venv.
#[cfg(feature = "planning")]
pub fn planning(install: bool) -> Result<Option<String>, String> {
    let Some(python) = bench_env(install)? else {
        return Ok(None);
    };
    let xtask = std::env::current_exe().map_err(|e| format!("xtask's own path: {e}"))?;
    let dir = target_dir()?.join("bench-planning");
    let project = format!(
        "{} optimize --from {{theta0}} --to {{theta1}} --duration {{duration}} --intervals {{K}} \
         --tol {{tol}} --out {{dir}}/project_{{K}}.csv",
        xtask.display()
    );
    let script = root().join("xtask/python/planning/compare_moco.py");
    let status = Command::new(&python)
        .arg(&script)
        .arg("--dir")
        .arg(&dir)
        .args(["--geometry", "thesis", "--tol", "1e-4", "--repeats", "3"])
        .arg("--moco-python")
        .arg(&python)
        .arg("--project-cmd")
        .arg(project)
        .stdout(Stdio::null())
        .status()
        .map_err(|e| format!("{}: {e}", script.display()))?;
    if !status.success() {
        return Err(format!("compare_moco.py failed: {status}"));
    }
    let report = dir.join("compare_moco.md");
    fs::read_to_string(&report)
        .map(Some)
        .map_err(|e| format!("{}: {e}", report.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    const SAMPLE: &str = r#"{
      "repeats": 5,
      "peers": {
        "opensim": {
          "name": "opensim", "version": "4.6", "simulated": "1-dof elbow",
          "integrator": "RungeKuttaMerson", "accuracy": 1e-06, "timestep": null,
          "states": 8, "steps": 987,
          "cpu_seconds": {"median": 0.106, "min": 0.105, "max": 0.107},
          "repeats": 5, "timed": "integrate", "final_angle": 1.4994,
          "start_geometry": {}
        },
        "mujoco_gym": {"absent": "myoElbowPose1D6MFixed-v0: ImportError"}
      }
    }"#;

    #[test]
    fn peers_json_parses_into_rows() {
        let peers = parse(SAMPLE).unwrap();
        assert_eq!(peers.rows.len(), 2);
        let PeerRow::Present(opensim) = &peers.rows[1] else {
            panic!("opensim should be present: {:?}", peers.rows[1]);
        };
        assert_eq!(opensim.integrator, "RungeKuttaMerson");
        assert_eq!(opensim.accuracy, Some(1e-6));
        assert_eq!(opensim.timestep, None);
        assert_eq!((opensim.states, opensim.steps), (8, 987));
        assert_eq!(opensim.cpu_seconds.median, 0.106);
        assert_eq!(
            peers.rows[0],
            PeerRow::Absent {
                name: "mujoco_gym".into(),
                reason: "myoElbowPose1D6MFixed-v0: ImportError".into()
            }
        );
    }

    #[test]
    fn malformed_peers_are_errors() {
        assert!(parse("no json").is_err());
        assert!(parse(r#"{"peers": 1}"#).is_err());
        let missing = r#"{"peers": {"mujoco": {"name": "mujoco"}}}"#;
        assert!(parse(missing).unwrap_err().contains("peer mujoco"));
    }
}
