"""The thesis's Figs. 4.23 and 4.24: model-reference (predictor-corrector)
control of the gimbal, sine input, with the reference model's gain G1 = 30
and G1 = 500 (K1 = 30 in both). Plots TH against the command THCOM and the
tracking error, and prints the maximum error on the 0.01 s PRINT grid, which
the thesis gives as 0.09086 rad and 0.02417 rad.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/thesis_fig_4_23_4_24.py [OUTDIR]
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import intgrl  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
LISTING = HERE.parent / "thesis" / "appendix_b_sine.csmp"
FIGURES = [("4.23", {"K1": 30, "G1": 30}, 0.09086), ("4.24", {"K1": 30, "G1": 500}, 0.02417)]


def main(outdir: pathlib.Path) -> None:
    outdir.mkdir(parents=True, exist_ok=True)
    model = intgrl.load(LISTING)
    for figure, settings, printed in FIGURES:
        r = model.run(set=settings)
        on_grid = r.print_points
        error = r["THCOM"] - r["TH"]
        emax = float(np.max(np.abs(error[on_grid])))
        fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
        top.plot(r.time, r["THCOM"], "--", label="THCOM (command)")
        top.plot(r.time, r["TH"], label="TH (gimbal)")
        top.set_ylabel("angle (rad)")
        top.legend(loc="upper right")
        top.set_title(f"Fig. {figure}: K1 = {settings['K1']}, G1 = {settings['G1']}")
        bottom.plot(r.time, error, color="tab:red")
        bottom.set_ylabel("THCOM - TH (rad)")
        bottom.set_xlabel("TIME (s)")
        bottom.axhline(0.0, color="black", linewidth=0.5)
        fig.tight_layout()
        path = outdir / f"fig_{figure.replace('.', '_')}.png"
        fig.savefig(path, dpi=100)
        plt.close(fig)
        print(f"Fig. {figure}: max |THCOM-TH| = {emax:.6f} rad (thesis {printed:.5f}) -> {path}")


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "."))
