"""Friction and tracking: a sweep of the gimbal's friction coefficient MU in
the thesis's model-reference listing (sine input, K1 = 30), the reference
model's MUM staying 0.3, one run per value on all cores, into a pandas table
of the maximum tracking error and the error at the end of the run, and a
plot of the table. (The error is least near MU = 0.15, not at MU = 0: the
predicted torque compensates friction of the reference model's size.)

    PYTHONPATH=build/python /usr/bin/python3 examples/python/mu_sweep.py [OUTDIR]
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


def main(outdir: pathlib.Path) -> None:
    outdir.mkdir(parents=True, exist_ok=True)
    model = intgrl.load(LISTING)
    table = model.sweep(grid={"MU": np.round(np.arange(0.0, 0.41, 0.05), 2)},
                        metrics={"EMAX": "max(abs(THCOM-TH))", "EEND": "final(THCOM-TH)"},
                        set={"K1": 30})
    print(table.to_string(index=False))
    table.to_csv(outdir / "mu_sweep.csv", index=False)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(table["MU"], table["EMAX"], "o-")
    ax.set_xlabel("MU (coefficient of friction)")
    ax.set_ylabel("max |THCOM - TH| (rad)")
    ax.set_title("Model-reference control, sine input, K1 = 30, G1 = 500")
    ax.grid(True, linewidth=0.3)
    fig.tight_layout()
    fig.savefig(outdir / "mu_sweep.png", dpi=100)
    print(f"-> {outdir / 'mu_sweep.csv'}, {outdir / 'mu_sweep.png'}")


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "."))
