//! `cargo xtask bench`, section "Studies": the Monte Carlo study on Dask through the compiled
//! master (`forearm_master`, xtask/pymaster) on 1 and 2 workers and through fmpy, and one
//! closed loop from Python through the compiled master, timed by xtask/python/bench_sweep.py.

use crate::bench::{Report, python_json};
use serde_json::Value;

/// The issue 18 targets this section measures.
const TARGET_RUNS_PER_S: f64 = 300.0;
const TARGET_STUDY_MINUTES: f64 = 10.0;

/// What the targets take from this section.
pub struct StudyFigures {
    /// Runs per second of the 2-worker compiled study, wall time.
    pub runs_per_s: f64,
    /// The same with a core to each worker (the workers' processor time per run).
    pub runs_per_s_a_core_each: f64,
    /// Minutes of a 100 000-subject study at `runs_per_s`.
    pub minutes_100000: f64,
}

fn number(value: &Value, path: &[&str]) -> Result<f64, String> {
    path.iter()
        .try_fold(value, |v, key| v.get(key))
        .and_then(Value::as_f64)
        .ok_or_else(|| format!("bench_sweep.py gave no {}", path.join(".")))
}

/// Runs bench_sweep.py on the packaged FMUs and reports its figures.
pub fn study_section(report: &mut Report) -> Result<StudyFigures, String> {
    let figures = python_json("xtask/python/bench_sweep.py", &[])?;
    let get = |path: &[&str]| number(&figures, path);
    report.heading(
        "8. Studies: xtask/studies/monte_carlo.toml (400 subjects, full-state LQR, 3 s at \
         1 ms) on a Dask LocalCluster",
    );
    report.table(&[
        "master",
        "workers",
        "runs",
        "wall s",
        "runs/s",
        "workers busy in runs",
        "worker CPU ms per run",
        "runs/s with a core each",
    ]);
    for (name, key, workers) in [
        ("compiled (`forearm_master`)", "compiled_1_worker", 1),
        ("compiled (`forearm_master`)", "compiled_2_workers", 2),
        ("fmpy", "fmpy_2_workers", 2),
    ] {
        report.row(&[
            name.into(),
            workers.to_string(),
            format!("{:.0}", get(&[key, "runs"])?),
            format!("{:.2}", get(&[key, "seconds"])?),
            format!("{:.1}", get(&[key, "runs_per_s"])?),
            format!("{:.0} %", 100.0 * get(&[key, "busy"])?),
            format!("{:.2}", 1e3 * get(&[key, "worker_cpu_per_run_s"])?),
            format!("{:.1}", get(&[key, "runs_per_s_a_core_each"])?),
        ]);
    }
    let equal = figures["fmpy_2_workers"]["rows_equal_compiled"] == Value::Bool(true);
    let loop_cpu = get(&["closed_loop", "cpu", "median_s"])?;
    let load = (
        get(&["load_average_before"])?,
        get(&["load_average_after"])?,
    );
    report.line(format!(
        "\nThe fmpy rows {} the compiled master's rows of the same subjects bit for bit. One \
         closed loop through `forearm_master.closed_loop` from Python: {:.2} ms of processor \
         time, {:.0} × real time. Wall-clock rates count the machine's other load (load \
         average {:.1} before, {:.1} after); the last column is the rate with a core to each \
         worker, from the workers' own processor time.",
        if equal { "equal" } else { "DIFFER FROM" },
        loop_cpu * 1e3,
        3.0 / loop_cpu,
        load.0,
        load.1,
    ));
    Ok(StudyFigures {
        runs_per_s: get(&["compiled_2_workers", "runs_per_s"])?,
        runs_per_s_a_core_each: get(&["compiled_2_workers", "runs_per_s_a_core_each"])?,
        minutes_100000: get(&["estimate_100000", "minutes"])?,
    })
}

/// The target lines of this section, for the report's "Targets (issue 18)".
pub fn targets(report: &mut Report, study: &StudyFigures) {
    let check = |met: bool| if met { "met" } else { "NOT met" };
    report.line(format!(
        "- Monte Carlo on Dask, 2 workers: {:.0} runs/s wall ({:.0} with a core each; target \
         ≥ {TARGET_RUNS_PER_S:.0}: {}); 100 000 subjects in {:.1} minutes at that rate \
         (target < {TARGET_STUDY_MINUTES:.0}: {})",
        study.runs_per_s,
        study.runs_per_s_a_core_each,
        check(study.runs_per_s >= TARGET_RUNS_PER_S),
        study.minutes_100000,
        check(study.minutes_100000 < TARGET_STUDY_MINUTES),
    ));
}
