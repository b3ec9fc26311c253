#!/bin/bash
# The thesis's parameter studies (chapter IV), one `intgrl sweep` each:
# results tables and plots into OUTDIR (default examples/studies/out).
#
#   examples/studies/studies.sh build/intgrl [OUTDIR]
set -euo pipefail
INTGRL=${1:-build/intgrl}
OUT=${2:-examples/studies/out}
THESIS=$(dirname "$0")/../thesis
mkdir -p "$OUT"

# 1. Fig. 4.8's question: max tracking error of the PD sine response against
#    the gain K1, one line per friction coefficient MU.
"$INTGRL" sweep "$THESIS/appendix_a_pd_sine.csmp" --list MU=0.1,0.2,0.3 --grid K1=5:100:20 \
  --metric 'MAXE=max(abs(THE))' --out "$OUT/k1_mu_sine.csv" --plot MAXE --outdir "$OUT/k1_mu_sine"

# 1b. Fig. 4.8 itself: the position (steady-state) error of the PD step
#    response at 1 s against K1, one line per MU.
"$INTGRL" sweep "$THESIS/appendix_a_pd_step.csmp" --list MU=0.1,0.2,0.3 --grid K1=2:40:39 \
  --metric 'EPOS=final(abs(THE))' --metric 'TRISE=cross(TH,0.95*0.2)' \
  --out "$OUT/k1_mu_step.csv" --plot EPOS --outdir "$OUT/k1_mu_step"

# 2. Figs. 4.23-4.25: the model-reference controller's max error against
#    its gain G1, for K1 = 15 and 30.
"$INTGRL" sweep "$THESIS/appendix_b_sine.csmp" --list K1=15,30 --grid G1=30:3000:34 \
  --metric 'MAXE=max(abs(THE))' --out "$OUT/g1.csv" --plot MAXE --outdir "$OUT/g1"

# 3. Figs. 4.26-4.29: a wrong friction prediction: max error against the
#    actual MU, one line per predicted MUM (G1 = 3000 as in the captions).
"$INTGRL" sweep "$THESIS/appendix_b_sine.csmp" --set G1=3000 --list MUM=0.1,0.3,0.5 --grid MU=0.1:0.5:9 \
  --metric 'MAXE=max(abs(THE))' --out "$OUT/mum_mu.csv" --plot MAXE --outdir "$OUT/mum_mu"

# 4. Monte Carlo: MU uniform in [0.1, 0.5] and the spring DELTA lognormal
#    around the listing's 0.05 (median e^-3 = 0.0498), 1000 Latin hypercube
#    draws of the PD sine case; the distribution of its max error.
"$INTGRL" sweep "$THESIS/appendix_a_pd_sine.csmp" --random 'MU=uniform(0.1,0.5)' \
  --random 'DELTA=lognormal(-3,0.4)' --samples 1000 --lhs --seed 1 \
  --metric 'MAXE=max(abs(THE))' --out "$OUT/monte_carlo.csv" --plot MAXE --outdir "$OUT/monte_carlo"
