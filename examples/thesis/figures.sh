#!/usr/bin/env bash
# Regenerates the figures of the thesis's chapter IV from the example
# listings, and the table of the numbers its text quotes next to intgrl's.
#
#   examples/thesis/figures.sh [INTGRL [OUTDIR]]      (defaults: build/intgrl, figures)
#   FIGURES_FORMAT=svg examples/thesis/figures.sh ...  (png, svg or pdf; default png)
#   FIGURES_ONLY="4.1 4.23" examples/thesis/figures.sh ... (only these figures, and their rows)
#
# For every figure whose parameters the caption states, the listing named in
# examples/thesis/README.md is copied with its live GRAPH and LABEL cards
# replaced by a GRAPH card in the thesis's style (TH solid, THCOM short
# dashes, THE long dashes on TH's axis; TX medium dashes on its own axis) and
# LABEL cards holding the caption, then run with the caption's parameters as
# --set values. Written to OUTDIR:
#   fig4_NN.<format>       the figures, titled with their captions
#   quantities.md, .csv    the quoted numbers, thesis against intgrl
#   csv/fig4_NN.csv        TIME, TH, THCOM, THE, TX on the SAVE grid (0.001 s)
#   csv/fig4_NN.q          the quantities measured on it (figures_quantities.awk)
# Needs only bash, awk and the intgrl binary.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
bin=${1:-build/intgrl}
out=${2:-figures}
format=${FIGURES_FORMAT:-png}
only=${FIGURES_ONLY:-}
wanted() { [ -z "$only" ] || [[ " $only " == *" $1 "* ]]; }
mkdir -p "$out/csv" "$out/work"

# figure | listing | --set values | input (step, sine; "table" = no figure) | caption
figures=(
  "4.1|appendix_a_pd_step|MU=0 SM=0|step|Figure 4.1 Balanced System, PD Control. No Friction"
  "4.2|appendix_a_pd_step|MU=0.1|step|Figure 4.2 MU = 0.1, K1 = 15.0, K2 = 0.5, DELTA = 0.05"
  "4.3|appendix_a_pd_step|MU=0.2|step|Figure 4.3 MU = 0.2, K1 = 15.0, K2 = 0.5, DELTA = 0.05"
  "4.4|appendix_a_pd_step||step|Figure 4.4 MU = 0.3, K1 = 15.0, K2 = 0.5, DELTA = 0.05"
  "4.5|appendix_a_pid_step|MU=0.1|step|Figure 4.5 MU = 0.1, K1 = 15.0, K2 = 0.5, DELTA = 0.05, PID Control TI = 1.0"
  "4.6|appendix_a_pid_step|MU=0.2|step|Figure 4.6 MU = 0.2, K1 = 15.0, K2 = 0.5, DELTA = 0.05, PID Control TI = 1.0 (OCR: 1.9)"
  "4.7|appendix_a_pid_step||step|Figure 4.7 MU = 0.3, K1 = 15.0, K2 = 0.5, DELTA = 0.05, PID Control TI = 1.0"
  "4.9|appendix_a_pd_step|K1=2|step|Figure 4.9 MU = 0.3, K1 = 2.0, DELTA = 0.05"
  "4.10|appendix_a_pd_step|K1=5|step|Figure 4.10 MU = 0.3, K1 = 5.0, DELTA = 0.05"
  "4.11|appendix_a_pd_step||step|Figure 4.11 MU = 0.3, K1 = 15.0, DELTA = 0.05"
  "4.12|appendix_a_pd_sine||table|Figure 4.12 (caption lost; K1 = 15.0, Sin Input inferred)"
  "4.13|appendix_a_pd_sine|K1=30|sine|Figure 4.13 MU = 0.3, K1 = 30.0, DELTA = 0.05, Sin Input"
  "4.14|appendix_a_pd_sine|K1=1000|sine|Figure 4.14 MU = 0.3, K1 = 1000.0, DELTA = 0.05, Sin Input"
  "4.15|appendix_a_pd_step|K1=5 DELTA=0.001|step|Figure 4.15 MU = 0.3, K1 = 5.0, DELTA = 0.001"
  "4.16|appendix_a_pd_step|K1=5 DELTA=0.01|step|Figure 4.16 MU = 0.3, K1 = 5.0 (OCR: -5.0), DELTA = 0.01"
  "4.17|appendix_a_pd_step|K1=5 DELTA=0.1|step|Figure 4.17 MU = 0.3, K1 = 5.0, DELTA = 0.1"
  "4.18|appendix_a_pd_sine|MU=0 SM=0|sine|Figure 4.18 Balanced System, PD Control, No Friction, Sin Input"
  "4.19|appendix_a_pd_sine|K1=5 DELTA=0.01|table|Figure 4.19 (caption lost; K1 = 5.0, DELTA = 0.01, Sin Input inferred)"
  "4.20|appendix_a_pd_sine|K1=5 DELTA=0.1|sine|Figure 4.20 MU = 0.3, K1 = 5.0, DELTA = 0.1. Sin Input"
  "4.21|appendix_a_pid_step|MU=0.1 TI=2|step|Figure 4.21 MU = 0.1 (garbled in the OCR), K1 = 15.0, DELTA = 0.05, PID Control, TI = 2"
  "4.22|appendix_a_pid_step|MU=0.1 TI=3|step|Figure 4.22 MU = 0.1, K1 = 15.0, DELTA = 0.05, PID Control, TI = 3"
  "4.23|appendix_b_sine|K1=30 G1=30|sine|Figure 4.23 MU = 0.3, K1 = 30.0, DELTA = 0.05, MUM = 0.3, DELTAM = 0.05, G1 = 30.0"
  "4.24|appendix_b_sine|K1=30|sine|Figure 4.24 MU = 0.3, K1 = 30.0, DELTA = 0.05, MUM = 0.3, DELTAM = 0.05, G1 = 500.0"
  "4.25|appendix_b_sine|G1=3000|sine|Figure 4.25 MU = 0.3, K1 = 15.0, DELTA = 0.05, MUM = 0.3, DELTAM = 0.05, G1 = 3000.0"
  "4.26|appendix_b_sine|G1=3000 MU=0.1|sine|Figure 4.26 MU = 0.1, K1 = 15.0, DELTA = 0.05, MUM = 0.3, DELTAM = 0.05, G1 = 3000.0"
  "4.27|appendix_b_sine|G1=3000 MU=0.2|sine|Figure 4.27 MU = 0.2, K1 = 15.0, DELTA = 0.05, MUM = 0.3, DELTAM = 0.05, G1 = 3000.0"
  "4.28|appendix_b_sine|G1=3000 MU=0.4|sine|Figure 4.28 MU = 0.4, K1 = 15.0, DELTA = 0.05, MUM = 0.3, DELTAM = 0.05, G1 = 3000.0"
  "4.29|appendix_b_sine|G1=3000 MU=0.5|sine|Figure 4.29 MU = 0.5, K1 = 15.0, DELTA = 0.05, MUM = 0.3, DELTAM = 0.05, G1 = 3000.0"
  "4.30|appendix_a_pd_step|ZM=3864|step|Figure 4.30 MU = 0.3, K1 = 15.0, DELTA = 0.05, PD Control. ZM = 3864.0, Y0 = 0.1, Z0 = 0.2"
  "4.31|appendix_a_pd_step|ZM=3864 Y0=0.2 Z0=0.4|step|Figure 4.31 MU = 0.3, K1 = 15.0, DELTA = 0.05, PD Control, ZM = 3864.0, Y0 = 0.2, Z0 = 0.4"
  "4.32|appendix_a_pd_step|ZM=3864 Y0=0.2 Z0=0.6|step|Figure 4.32 MU = 0.3, K1 = 15.0, DELTA = 0.05, PD Control, ZM = 3864.0, Y0 = 0.2, Z0 = 0.6"
  "4.33|appendix_a_pd_step|ZM=3864|step|Figure 4.33 MU = 0.3, K1 = 15.0, DELTA = 0.05, ZM = 3864.0, PD Control, step response"
  "4.34|appendix_a_pd_sine|ZM=3864|sine|Figure 4.34 MU = 0.3, K1 = 15.0, DELTA = 0.05, ZM = 3864.0 (OCR: 3364.0), PD Control, sin response"
  "4.35|appendix_b_step|ZM=3864|step|Figure 4.35 MU = 0.3, K1 = 15.0, DELTA = 0.05, ZM = 3864.0, M-F Control, step response"
  "4.36|appendix_b_sine|ZM=3864|sine|Figure 4.36 MU = 0.3, K1 = 15.0, DELTA = 0.05, ZM = 3864.0, M-F Control, sin response"
)

# The GRAPH card of a figure: TH's axis as on the listing's own cards, 0 to
# 0.32 rad for a step and -0.3 to 0.3 rad for a sine.
graph_card() {
  local th_axis="LO=0.0,SC=.04,NI=8"
  [ "$1" = sine ] && th_axis="LO=-.3,SC=.1,NI=6"
  printf "GRAPH (FIG,DE=TEK618) TIME(LE=8,UNIT='SEC') TH(%s, ...\n" "$th_axis"
  printf "      UN='RAD') THCOM(AX=OMIT,LI=4) THE(AX=OMIT,LI=2) TX(LI=3,UN='LB-IN')\n"
}

# The listing with its live GRAPH and LABEL cards (and their continuation
# cards) dropped and `cards` inserted before END.
rewrite_listing() {
  awk -v cards="$2" '
    skipping { skipping = ($0 ~ /\.\.\.[ ]*$/); next }
    /^(GRAPH|LABEL)/ { skipping = ($0 ~ /\.\.\.[ ]*$/); next }
    /^END *$/ && !done { print cards; done = 1 }
    { print }
  ' "$1"
}

stem_of() { echo "fig4_$(printf '%02d' "${1#4.}")"; }

for entry in "${figures[@]}"; do
  IFS='|' read -r fig listing sets input caption <<<"$entry"
  wanted "$fig" || continue
  stem=$(stem_of "$fig")
  work="$out/work/$stem"
  mkdir -p "$work"
  set_args=()
  for s in $sets; do set_args+=(--set "$s"); done
  provenance="intgrl run $listing.csmp${sets:+ --set ${sets// / --set }}"
  plot_args=()
  if [ "$input" != table ]; then
    cards="$(graph_card "$input")"$'\n'"LABEL (FIG) $caption"$'\n'"LABEL (FIG) $provenance"
    plot_args=(--outdir "$work" --plot-format "$format")
  else
    cards=""
  fi
  rewrite_listing "$here/$listing.csmp" "$cards" >"$work/$listing.csmp"
  "$bin" run "$work/$listing.csmp" --quiet "${set_args[@]}" "${plot_args[@]}" \
    --csv "$out/csv/$stem.csv" --vars TH,THCOM,THE,TX
  if [ "$input" != table ]; then mv "$work/${listing}_FIG.$format" "$out/$stem.$format"; fi
  awk -f "$here/figures_quantities.awk" "$out/csv/$stem.csv" >"$out/csv/$stem.q"
done

# q FIG NAME: a measured quantity.
q() { awk -F= -v k="$2" '$1 == k { print $2 }' "$out/csv/$(stem_of "$1").q"; }

# The value of a quantity as the table shows it.
shown() {
  local fig=$1 key=$2 v
  case $key in
    sse_pct) v=$(q "$fig" sse); awk -v v="$v" 'BEGIN { printf "%.2f %%", v / 0.2 * 100 }' ;;
    tx_vs_412) awk -v a="$(q "$fig" maxtx)" -v b="$(q 4.12 maxtx)" \
                 'BEGIN { printf "%+.0f %% (max abs TX %.2f vs %.2f lb-in)", (a / b - 1) * 100, a, b }' ;;
    overshoot) v=$(q "$fig" overshoot)
               awk -v v="$v" 'BEGIN { if (v > 0) printf "%.5f (%.2f %%)", v, v / 0.2 * 100;
                                      else printf "none (max TH = %.5f)", 0.2 + v }' ;;
    rise95) v=$(q "$fig" "$key"); [ "$v" = none ] && echo none || awk -v v="$v" 'BEGIN { printf "%.4f s", v }' ;;
    lag) v=$(q "$fig" "$key"); [ "$v" = none ] && echo none || awk -v v="$v" 'BEGIN { printf "%.3f s", v }' ;;
    *) awk -v v="$(q "$fig" "$key")" 'BEGIN { printf "%.5f", v }' ;;
  esac
}

# figure | quantity | thesis | key (figures_quantities.awk, or a derived one above)
quoted=(
  "4.1|95 % rise time|0.12 s|rise95"
  "4.1|steady-state error|none|sse"
  "4.2|steady-state error|0.00667|sse"
  "4.3|steady-state error|0.01333|sse"
  "4.4|steady-state error|0.02|sse"
  "4.5|overshoot|0.00188 (0.94 %)|overshoot"
  "4.5|TH at t = 1 s (sec. IV.E)|0.20104|th_end"
  "4.5|95 % rise time (mu not stated)|0.24 s|rise95"
  "4.6|95 % rise time (mu not stated)|0.24 s|rise95"
  "4.7|95 % rise time (mu not stated)|0.24 s|rise95"
  "4.7|steady-state error (\"worst\")|0.00424|sse"
  "4.9|steady-state error, % of the 0.2 rad command|73.88 %|sse_pct"
  "4.11|steady-state error, % of the 0.2 rad command|10 %|sse_pct"
  "4.12|max error (caption lost; K1 = 15 sine inferred)|0.12559|maxerr"
  "4.14|max error|0.01764|maxerr"
  "4.14|time lag (\"phase shift\")|< 0.01 s|lag"
  "4.14|torque against K1 = 15 (Fig. 4.12)|+65 %|tx_vs_412"
  "4.18|max error|0.12092|maxerr"
  "4.18|time lag|0.04 s|lag"
  "4.19|max error (caption lost; DELTA = 0.01 inferred)|0.18527|maxerr"
  "4.19|time lag (caption lost)|0.07 s|lag"
  "4.20|max error|0.14129|maxerr"
  "4.20|time lag|0.04 s|lag"
  "4.21|overshoot|none|overshoot"
  "4.21|steady-state error|smaller than with TI = 3|sse"
  "4.22|overshoot|none|overshoot"
  "4.22|steady-state error|larger than with TI = 2|sse"
  "4.23|max error|0.09086|maxerr"
  "4.23|time lag|0.03 s|lag"
  "4.24|max error|0.02417|maxerr"
  "4.25|max error (sec. IV.F/G)|0.01|maxerr"
  "4.25|time lag|< 0.01 s|lag"
  "4.26|max error|0.01692|maxerr"
  "4.27|max error|0.01862|maxerr"
  "4.28|max error|0.01368|maxerr"
  "4.29|max error|0.01845|maxerr"
)

{
  echo "# Chapter IV: the numbers the thesis quotes, and intgrl's"
  echo
  echo "Regenerated by \`examples/thesis/figures.sh\`. Errors and TH in rad. Max error: max |THCOM - TH|"
  echo "over the PRINT points (every 0.01 s); rise time: first time TH reaches 95 % of the 0.2 rad"
  echo "command, interpolated on the SAVE grid (0.001 s); steady-state error: THE at t = 1 s; time lag:"
  echo "mean delay from THCOM's zero crossings at t = 0.4, 0.6, 0.8 s to TH's next crossing the same"
  echo "way (see figures_quantities.awk). The listing and \`--set\` values of each figure are in"
  echo "examples/thesis/README.md."
  echo
  echo "| Fig | Quantity | Thesis | intgrl |"
  echo "|---|---|---|---|"
} >"$out/quantities.md"
echo "figure,quantity,thesis,intgrl" >"$out/quantities.csv"
for row in "${quoted[@]}"; do
  IFS='|' read -r fig quantity thesis key <<<"$row"
  wanted "$fig" || continue
  [ "$key" = tx_vs_412 ] && ! wanted 4.12 && continue
  value=$(shown "$fig" "$key")
  echo "| $fig | $quantity | $thesis | $value |" >>"$out/quantities.md"
  printf '%s,"%s","%s","%s"\n' "$fig" "${quantity//\"/\"\"}" "${thesis//\"/\"\"}" "${value//\"/\"\"}" \
    >>"$out/quantities.csv"
done
rm -rf "$out/work"
echo "figures.sh: $(ls "$out"/fig4_*."$format" | wc -l) figures and quantities.md in $out"
