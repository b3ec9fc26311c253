# The quantities chapter IV of the thesis quotes, measured on one run's CSV.
#
# Input: intgrl's CSV with the columns TIME,TH,THCOM,THE,TX (--vars), one row
# at every SAVE time (0.001 s). Output: NAME=VALUE lines.
#
#   sse        steady-state error: THE at the last row (t = 1 s)
#   th_end     TH at the last row
#   maxerr     max |THCOM - TH| over the PRINT points (every 0.01 s), as the
#              thesis measures it (docs/csmp-language.md section 9)
#   rise95     the first time TH reaches 95 % of the 0.2 rad command,
#              interpolated linearly between SAVE points ("none" if never)
#   overshoot  max TH - 0.2 (negative: no overshoot)
#   lag        the mean delay from each zero crossing of THCOM between 0.35 s
#              and 0.95 s (t = 0.4, 0.6, 0.8 for the 0.4 s period) to TH's
#              next zero crossing in the same direction, interpolated between
#              SAVE points ("none" for a step)
#   maxtx      max |TX|
BEGIN { FS = ","; command = 0.2; level = 0.95 * command }
NR == 1 {
  for (i = 1; i <= NF; ++i) col[$i] = i
  next
}
{
  t = $col["TIME"]; th = $col["TH"]; c = $col["THCOM"]; e = $col["THE"]; tx = $col["TX"]
  hundredths = t * 100
  if (hundredths - int(hundredths + 0.5) < 1e-6 && int(hundredths + 0.5) - hundredths < 1e-6) {
    err = c - th; if (err < 0) err = -err
    if (err > maxerr) maxerr = err
  }
  if (NR == 2 || th > maxth) maxth = th
  a = tx < 0 ? -tx : tx; if (a > maxtx) maxtx = a
  if (NR > 2) {
    if (rise == "" && pth < level && th >= level) rise = pt + (level - pth) / (th - pth) * (t - pt)
    if (pc != c && ((pc < 0 && c >= 0) || (pc > 0 && c <= 0))) {
      ncz++; cz[ncz] = pt + (0 - pc) / (c - pc) * (t - pt); cup[ncz] = c > pc
    }
    if (pth != th && ((pth < 0 && th >= 0) || (pth > 0 && th <= 0))) {
      nhz++; hz[nhz] = pt + (0 - pth) / (th - pth) * (t - pt); hup[nhz] = th > pth
    }
  }
  pt = t; pth = th; pc = c; last_e = e; last_th = th
}
END {
  printf "sse=%.6f\nth_end=%.6f\nmaxerr=%.6f\n", last_e, last_th, maxerr
  printf "rise95=%s\n", rise == "" ? "none" : sprintf("%.4f", rise)
  printf "overshoot=%.6f\nmaxtx=%.4f\n", maxth - command, maxtx
  n = 0; sum = 0
  for (i = 1; i <= ncz; ++i) {
    if (cz[i] < 0.35 || cz[i] > 0.95) continue
    for (j = 1; j <= nhz; ++j) {
      if (hz[j] > cz[i] && hup[j] == cup[i]) { sum += hz[j] - cz[i]; ++n; break }
    }
  }
  printf "lag=%s\n", n == 0 ? "none" : sprintf("%.4f", sum / n)
}
