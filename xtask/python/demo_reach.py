"""A reaching movement through the two FMUs: ``cargo xtask demo --reach``.

Usage: demo_reach.py PLANT_FMU LQR_FMU OUT_DIR. The forearm reaches from θ = 0 to −π/4
(elbow flexion 90° → 135°) along a minimum-jerk path in 0.5 s and holds it 1.5 s, under the
scheduled controller with the feedforward of the holding excitations, in the design that
meets issue 16's targets (``reaching.DESIGNS[-1]``) and the consistent geometry, beside the
fixed gains of θ = 0 for comparison. Writes OUT_DIR/reach.csv (the scheduled run) and
OUT_DIR/reach.png, and prints both runs' metrics.
"""

import sys
from pathlib import Path

import reaching


def main(plant_path: str, lqr_path: str, out_dir: str) -> None:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    design, movement = reaching.DESIGNS[-1], reaching.MOVEMENTS[0]
    runs = []
    for variant in (reaching.FEEDFORWARD, reaching.FIXED):
        columns = reaching.reach(
            plant_path, lqr_path, movement, variant,
            strategy=design.strategy, controller={"r": design.r},
        )
        m = reaching.metrics(columns)
        print(
            f"{variant.name}: RMS error {m['rms_move']:.3f}° over the movement, "
            f"{m['final']:+.4f}° at {reaching.MOVE + reaching.HOLD:g} s, peak tendon strain "
            f"{100 * m['biceps_strain']:.2f} % (biceps), {100 * m['triceps_strain']:.2f} % (triceps)"
        )
        runs.append({"variant": variant, "columns": columns})
    reaching.write_csv(runs[0]["columns"], out / "reach.csv")
    reaching.plot(
        runs,
        f"reach {reaching.movement_label(movement)} in {reaching.MOVE:g} s, {design.name}, "
        "geometry = consistent",
        out / "reach.png",
    )
    print(f"wrote {out / 'reach.csv'} and {out / 'reach.png'}")


if __name__ == "__main__":
    main(*sys.argv[1:])
