"""OpenSim Moco's plan of the issue-17 reach on OpenSim's arm26, shoulder locked: the Moco
peer of the project's elbow6 muscle set.

arm26.osim is not in the repository: give its path with --osim or the environment variable
ARM26_OSIM (opensim-org/opensim-models Models/Arm26/arm26.osim). The model is processed:
r_shoulder welded (ModOpReplaceJointsWithWelds), its six Thelen2003Muscle actuators replaced
by DeGrooteFregly2016Muscle (arm26's Fo, lo, lts, as elbow6 carries them), then given the
rules elbow6 adds (moco_plan.carry_project_muscle_constants: vmax = 7 lo/s, 0.01 s / 0.05 s
activation, no pennation, no passive fibre force, the damping of elbow6.toml, tendon strain
0.033 at Fo), and the thesis's joint moment Mp of (4.1) on the elbow, as elbow6 has it
(xtask/python/elbow6/opensim_arm26.py's JOINT_MOMENT).

Angles: elbow6's theta = pi/2 - q, q = r_elbow_flex (xtask/python/elbow6/arm26.py), so theta
0 -> -pi/4 is q pi/2 -> 3 pi/4 (135 degrees, past arm26's range of 130 degrees and elbow6's
fitted paths: the coordinate's bounds are widened to reach it).

The problem, the solver settings and the outputs are moco_plan.py's; CSV columns
<muscle>.excitation in elbow6's order. Run with the OpenSim venv:

  ARM26_OSIM=/path/to/arm26.osim /work/opensim-venv/bin/python \
      xtask/python/planning/moco_arm26.py --intervals 25 --out target/moco_arm26.csv
"""

import os
import sys
import time
import tomllib
from pathlib import Path

import opensim as osim

import moco_plan

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT / "xtask" / "python" / "elbow6"))
import arm26  # noqa: E402  (elbow6's names and angle convention)
from opensim_arm26 import JOINT_MOMENT  # noqa: E402

ELBOW6 = ROOT / "src" / "muscle_sets" / "elbow6.toml"


def build(osim_path, tendon):
    """arm26 processed as the module's doc says."""
    processor = osim.ModelProcessor(str(osim_path))
    shoulder = osim.StdVectorString()
    shoulder.append("r_shoulder")
    processor.append(osim.ModOpReplaceJointsWithWelds(shoulder))
    processor.append(osim.ModOpReplaceMusclesWithDeGrooteFregly2016())
    model = processor.process()
    damping = {m["name"]: m["damping"] for m in tomllib.loads(ELBOW6.read_text())["muscle"]}
    for muscle in moco_plan.dgf_muscles(model):
        moco_plan.carry_project_muscle_constants(muscle, damping[muscle.getName()], tendon)
    moment = osim.ExpressionBasedCoordinateForce(arm26.ELBOW, JOINT_MOMENT)
    moment.setName("thesis_joint_moment")
    model.addForce(moment)
    model.finalizeConnections()
    model.initSystem()
    return model


def main():
    parser = moco_plan.cli(__doc__.splitlines()[0])
    parser.add_argument("--osim", default=os.environ.get("ARM26_OSIM"),
                        help="arm26.osim (default: $ARM26_OSIM)")
    args = parser.parse_args()
    if not args.osim or not Path(args.osim).is_file():
        parser.error(f"arm26.osim not found: --osim / ARM26_OSIM = {args.osim!r}")
    started = time.perf_counter()
    osim.Logger.setLevelString("error")
    model = build(args.osim, args.tendon)
    spec = {
        "from": args.theta0, "to": args.theta1, "duration": args.duration,
        "intervals": args.intervals, "tol": args.tol, "tendon": args.tendon,
        "end": args.end, "order": list(arm26.MUSCLES),
        "excitations": [f"{name}.excitation" for name in arm26.MUSCLES],
        "started": started,
        "problem": {
            "model": "arm26 (r_shoulder welded) with DeGrooteFregly2016Muscle, elbow6 rules",
            "osim": str(args.osim),
            "osim_git_blob": arm26.git_blob_sha1(args.osim),
            "angle_mapping": "theta = pi/2 - q (q = r_elbow_flex)",
        },
    }
    header, rows, summary = moco_plan.plan(
        model, arm26.ELBOW, arm26.flexion_from_theta, arm26.theta_from_flexion, spec
    )
    return moco_plan.finish(args.out, header, rows, summary)


if __name__ == "__main__":
    sys.exit(main())
