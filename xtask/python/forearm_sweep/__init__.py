"""Parameter studies over forearm_plant.fmu and forearm_lqr.fmu on Dask.

A study file (TOML, see docs/sweeps.md) names what runs (one FMU, or the closed loop of
both), which parameters vary (a grid or random samples with a seed) and what each run
reports (final values of outputs, and the loop's metrics). Modules:

- ``study``: reads and validates a study file against the FMUs' model descriptions;
- ``sampling``: the study's runs, each with a stable id from its parameters;
- ``worker``: what a Dask worker runs: each FMU unpacked and instantiated once, reset
  between runs (``FmuPool``, installed on every worker by ``FmuPlugin``);
- ``metrics``: settling time, peak tendon strain, peak excitation, final error, overshoot;
- ``results``: one row per run in Parquet part files, resumed and merged;
- ``runner``: the study on a Dask cluster (or serially, in this process);
- ``plots``: the figures of the shipped studies;
- ``summary``: two control laws of a crossed study compared subject by subject
  (``python -m forearm_sweep.summary``);
- ``__main__``: the command line (``python -m forearm_sweep``, ``cargo xtask sweep``).

Workers import ``worker``, ``metrics``, ``demo`` (the fmpy master of the closed loop) and
``fmu_variables``, and need fmpy, numpy and distributed installed, and the compiled master
``forearm_master`` (xtask/pymaster) unless the study runs with ``--master fmpy``; the runner
ships the code and the FMUs to a remote cluster itself.
"""
