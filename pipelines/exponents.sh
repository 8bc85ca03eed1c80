#!/usr/bin/env bash
# Formats a study's fitted exponents (gs-stats summary.txt, gs-spectrum table header) beside
# the paper's values. Only formats: every number is computed by the C++ tools.
#   pipelines/exponents.sh STUDY SUMMARY.txt [SPECTRUM.txt]
set -eu -o pipefail
study=$1 summary=$2 spectrum=${3:-}
val() {  # name -> "value ± error" (or "-" when absent / nan)
  awk -v k="$1" '$1 == k { if ($2 == "nan") print "-"; else if ($3 == "nan") printf "%.3g\n", $2; else printf "%.3g ± %.2g\n", $2, $3; f = 1 } END { if (!f) print "-" }' "$summary"
}
range() {
  awk -v k="$1" '$1 == k && $4 != "nan" { printf "[%.3g, %.3g]", $4, $5 }' "$summary"
}
first_sc=$(awk '$1 ~ /^tau_exponent_sc/ { sub(/^tau_exponent_sc/, "", $1); print $1; exit }' "$summary")
printf '# %s: fitted exponents beside the paper (Sultan, Karimi & Davidsen)\n' "$study"
printf '# %-32s %-10s %-24s %s\n' quantity paper "this run" "fit range"
row() { printf '  %-32s %-10s %-24s %s\n' "$1" "$2" "$(val "$3")" "$(range "$3")"; }
printf '  %-32s %-10s %s\n' events "-" "$(awk '$1 == "events" { print $2 }' "$summary")"
row "beta      P(S) ~ S^-beta" 1.5 beta
row "b-value   (c0 = 2/3)" 0.75 b_value
row "gamma     T ~ S^(1/gamma)" 1.2 gamma
row "tau exp.  P(tau), S_c=$first_sc" 1.1 "tau_exponent_sc$first_sc"
row "tau_w exp. P(tau_w)" 1.1 "tau_w_exponent_sc$first_sc"
row "c(0)      corr(S_i, tau_w)" "≈ -0.3" c0
row "alpha     N_as ~ S^alpha" 0.7 alpha
row "alpha shuffled" 0.7 alpha_shuffled
row "beta - 1  (independence)" 0.5 alpha_independent_beta_minus_1
for k in $(awk '$1 ~ /^omori_p_class[0-9]+$/ && $2 != "nan" { print $1 }' "$summary"); do
  row "p         Omori, ${k#omori_p_}" 0.65 "$k"
done
row "Bath e^(1/(beta-1)) (theory)" "7.39" bath_predicted_e_pow_1_over_beta_minus_1
if [ -n "$spectrum" ] && [ -e "$spectrum" ]; then
  d=$(grep -m1 -o 'fit delta = [^ ]* +- [^ ]* over \[[^]]*\]' "$spectrum" | awk '{ printf "%.3g ± %.2g   %s %s Hz", $4, $6, $8, $9 }')
  printf '  %-32s %-10s %s\n' "delta     PSD ~ f^-delta" 2.2 "${d:--}"
fi
