#!/bin/sh
# test-claims.sh -- TAP: the claims of chapters/claims.tsv, decided from the committed
# paper tables (data/paper/checks) by src/claims.sh, against the rows themselves:
# every claim's evidence row has the claim's status, read here from the row's own
# status column and p-value (not through src/claims.sh's rule code); the claims the
# issue found misleading quote the row that decides them; every tagged sentence of the
# prose ([...]{.claim ref="ID" status="S"}) says what the rows say; bad input (a claim
# whose rows are missing, an evidence row of another status, a row deciding two claims
# with different statuses, a tagged sentence citing nothing) stops src/claims.sh and
# src/report.sh with one line naming it.
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
wb_tmpdir
tabs=$(ls data/paper/checks/*.tsv)
# shellcheck disable=SC2086
src/claims.sh $tabs > "$tmp/claims" 2> "$tmp/err"; rc=$?
check $rc "src/claims.sh decides every claim from the paper tables ($(cat "$tmp/err"))"
n=$(grep -v '^#' chapters/claims.tsv | grep -c .)
is "one decision per claim of chapters/claims.tsv" "$(wc -l < "$tmp/claims" | tr -d ' ')" "$n"
cat $tabs | grep -v '^#' > "$tmp/rows"

# The evidence row's own status (column 7), or for a chi^2 row its p-value, is the claim's.
bad=$(awk -F '\t' 'NR == FNR { st[$1] = $7; d[$1] = $3; v[$1] = $4; next }
  { c = $1; k = $2; s = $5; e = $6
    if (s == "NOT COMPUTED") next
    p = ""; if (e ~ /\.p$/) p = v[e]; else if (match(d[e], /\(p = [-+0-9.eE]+\)/)) p = substr(d[e], RSTART + 5, RLENGTH - 6) + 0
    if (k == "simulation" || k == "models") want = (p == "") ? "no p-value" : (p >= 0.01 ? "PASS" : "DOES NOT HOLD")
    else want = (st[e] == "INFO") ? "UNDECIDED" : (st[e] == "ERRATUM" && s == "DOES NOT HOLD") ? s : st[e]
    if (want != s) print c " is " s ", its row " e " gives " want }' "$tmp/rows" "$tmp/claims")
[ -z "$bad" ]; check $? "every claim's evidence row has the claim's status: ${bad:-all}"
# A PASS quoted against a reference of 0 compares a quantity that is zero: its tolerance is not 0,
# unless the quantity is computed exactly zero (an exact zero checked exactly, as rho phi is).
bad=$(awk -F '\t' 'NR == FNR { r[$1] = $5; tol[$1] = $6; val[$1] = $4; next } $5 == "PASS" && ($2 == "formula" || $2 == "qualitative") && r[$6] + 0 == 0 && tol[$6] + 0 == 0 && val[$6] + 0 != 0 { print $1 }' "$tmp/rows" "$tmp/claims")
[ -z "$bad" ]; check $? "no PASS claim quotes a bare number against a reference of 0: ${bad:-none}"

# In the paper tier the decisive row is the one claims.tsv names (src/claims.sh picks another only where it is not decisive).
bad=$(awk -F '\t' '$11 != "" { print $1 " (" $11 " named, " $6 " decisive)" }' "$tmp/claims")
[ -z "$bad" ]; check $? "every claim quotes the row chapters/claims.tsv names: ${bad:-all}"
# Another tier (here the paper tables with a decisive row made INFO) quotes the row the rule picks, and says so.
awk -F '\t' -v OFS='\t' '$1 == "rep.fig2.squares_size.0.85" { $7 = "INFO"; sub(/p = [-+0-9.eE]+/, "p = 0.001", $3) } { print }' data/paper/checks/repro.tsv > "$tmp/repro.tsv"
# shellcheck disable=SC2086
src/claims.sh $(echo $tabs | tr ' ' '
' | grep -v repro.tsv) "$tmp/repro.tsv" | awk -F '\t' '$1 == "fig2.no_size" { print $5 ", " $6 ", " $11 }' > "$tmp/swap"
is "a claim whose named row is not decisive in a tier quotes the decisive one" "$(cat "$tmp/swap")" "DOES NOT HOLD, rep.fig2.squares_size.0.85, rep.fig2.size.1"
claim() { awk -F '\t' -v c="$1" -v f="$2" '$1 == c { print $f }' "$tmp/claims"; }
is "Appendix A: ERRATUM, decided by the printed J's kappa" "$(claim appA.coeffs 5) $(claim appA.coeffs 6)" "ERRATUM hcs.J.printed.kappa.d2"
is "k_m: PASS against the root of kappa - mu = d eta/2, alpha_end in its note" "$(claim km.stable 5) $(claim km.stable 6) $(claim km.stable 10 | grep -o 'fh.stability.alpha_end.d2' | head -1)" "PASS fh.stability.beta_km.d2 fh.stability.alpha_end.d2"
is "Eq. (54) holds and inherits the Eq. (20) misprint" "$(claim elastic.small_k 5) $(claim elastic.small_k 7)" "PASS ceps2"
is "Eq. (60) holds and inherits the a33 misprint" "$(claim weak.forms 5) $(claim weak.forms 7)" "PASS a33"
is "Eq. (71) against Fig. 1 is decided by Eq. (71)'s own chi^2 row" "$(claim fig1.f1c_agrees 5) $(claim fig1.f1c_agrees 6)" "DOES NOT HOLD rep.fig1.chi2.within_closed"
is "the coloured structure factors against ed --modes do not hold (p < 0.01)" "$(claim modes.coloured 5)" "DOES NOT HOLD"
# The past-the-minimum claim is decided where the models differ: Eq. (71) rises from 5 x 1 to 6 x 1, the convective flux falls.
rise=$(awk -F '\t' '$1 == "rep.beyond.closed.6x1_minus_5x1" { print ($4 > 0) } $1 == "rep.beyond.convective.6x1_minus_5x1" { print ($4 < 0) }' "$tmp/rows" | paste -sd' ')
is "from 5 x 1 to 6 x 1 Eq. (71) rises and the convective flux falls (the row tells them apart)" "$rise" "1 1"
is "the simulated decrease past the minimum is decided by the 5 x 1 -> 6 x 1 row" "$(claim force.decreasing 6)" "rep.beyond.ed.6x1_minus_5x1.pull"
# The which-model claims: the best model's p-value is the largest of its rows.
best=$(awk -F '\t' '$1 ~ /^rep\.fig1\.chi2\.within_(closed|exact|convective|total|convective_white|convective_printed)$/ { if (b == "" || $4 < v) { b = $1; v = $4 } } END { print b }' "$tmp/rows")
is "the best model of Fig. 1 is the smallest chi^2/dof of its rows" "$(claim fig1.models 6)" "$best"
# Every erratum owned by a claim of kind claim makes that claim DOES NOT HOLD; every other owner is ERRATUM.
bad=$(awk -F '\t' 'NR == FNR { s[$1] = $5; next } /^#/ || $7 == "-" || $7 == "" { next }
  { want = $2 == "claim" ? "DOES NOT HOLD" : "ERRATUM"; if (s[$7] != want) print $1 " (" $7 " is " s[$7] ")" }' "$tmp/claims" chapters/errata.tsv)
[ -z "$bad" ]; check $? "every erratum's owning claim has the erratum's status: ${bad:-all}"

# The tagged sentences of the prose: each says the status of the claim or row it cites.
src/claims.sh --tags $tabs > "$tmp/tags" 2> "$tmp/err"; check $? "every tagged sentence cites a claim or a row ($(cat "$tmp/err"))"
ntag=$(wc -l < "$tmp/tags" | tr -d ' ')
[ "$ntag" -ge 10 ]; check $? "the prose tags its conclusion sentences ($ntag tagged)"
awk -F '\t' '{ print ($3 == $4 ? "ok" : "not ok") " - tagged sentence in " $1 " cites " $2 ": it says " $3 ", the rows say " $4 }' "$tmp/tags" > "$tmp/tagtap"
bad=$(grep -c '^not ok' "$tmp/tagtap"); [ "$bad" = 0 ]; check $? "every tagged sentence agrees with the rows ($bad do not: $(grep '^not ok' "$tmp/tagtap" | head -3 | paste -sd';'))"

# Bad input: one line, naming it, exit 2 (src/claims.sh) and no report (src/report.sh).
bad_input() { # NAME WANT-IN-MESSAGE [ENV=VALUE...]
  what=$1; want=$2; shift 2
  # shellcheck disable=SC2086
  env "$@" src/claims.sh $tabs > /dev/null 2> "$tmp/e"; rc=$?
  [ "$rc" = 2 ] && [ "$(wc -l < "$tmp/e" | tr -d ' ')" = 1 ] && grep -qF "$want" "$tmp/e"
  check $? "$what: exit 2 ($rc), one line naming $want: $(cat "$tmp/e")"
  # shellcheck disable=SC2086
  env "$@" src/report.sh paper "" $tabs > "$tmp/out" 2> "$tmp/e"; rc=$?
  [ "$rc" != 0 ] && [ "$(wc -l < "$tmp/e" | tr -d ' ')" = 1 ] && grep -qF "$want" "$tmp/e"
  check $? "$what: make report stops ($rc) with that one line"
}
cp chapters/claims.tsv "$tmp/c1"; printf 'no.rows\tformula\teq:km\tA claim of rows nobody computed\t^nothing\\.here\\.\tnothing.here.d2\t\n' >> "$tmp/c1"
bad_input "a claim whose rows are missing" "claim no.rows" CLAIMS="$tmp/c1"
sed 's/\thcs\.J\.printed\.kappa\.d2\t/\thcs.J.printed.kappa.d4\t/' chapters/claims.tsv > "$tmp/c2"
bad_input "an evidence row that no table has" "claim appA.coeffs: evidence row hcs.J.printed.kappa.d4 is in no check table" CLAIMS="$tmp/c2"
cp chapters/claims.tsv "$tmp/c3"; printf 'two.claims\tsimulation\tfig:2\tA claim sharing a row\t^rep\\.(fig2\\.size\\.1|modes\\.a0\\.85\\.chi2\\.coloured)$\trep.modes.a0.85.chi2.coloured\t\n' >> "$tmp/c3"
bad_input "a row cited by two claims with different statuses" "row rep.fig2.size.1 decides claim" CLAIMS="$tmp/c3"
printf 'The gas [is fine]{.claim ref="no.such.claim" status="PASS"}.\n' > "$tmp/prose.md"
bad_input "a tagged sentence whose claim does not exist" "cites no.such.claim" CLAIM_TAGS="$tmp/prose.md"

# The report: what the rows decided, in printed numbers only.
src/report.sh paper "" $tabs > "$tmp/paper.md" 2> "$tmp/err"; check $? "src/report.sh writes the report from the paper tables"
raw=$(grep -oE '(^|[^`a-z_])(eq|sec|fig|appen):[A-Za-z0-9_]+' "$tmp/paper.md" | sort -u | head -5 | paste -sd' ')
[ -z "$raw" ]; check $? "the report prints no raw paper label: ${raw:-none}"
! grep -q 'Eq\. (f1c)\|value: its chi\^2/dof\.\|+- 0\.$\|+- 0 ' "$tmp/paper.md"; check $? "the report prints no empty value, no +- 0 and no Eq. (f1c)"
grep -qF 'rep.modes.perp_excess.white`): ' "$tmp/paper.md" && grep -q 'perp_excess.white`): .*1\.324 +- 0\.015' "$tmp/paper.md"
check $? "the transverse excess is printed with its error (1.324 +- 0.015)"
grep -q '^- .*Fig. 1.*: \*\*DOES NOT HOLD\*\*\. The best model is .*p = .*no model fits at p >= 0.01' "$tmp/paper.md"
check $? "the report answers which model: the best, its chi^2/dof and p, and that none fits Fig. 1"
# Every verdict quotes its numbers, recomputed here from the rows: a chi^2/dof
# row gives chi^2/dof, and its description the dof and p; a p-value row NAME.p
# gives p, and its chi^2 row NAME.chi2 the chi^2 and (its reference) the dof.
bad=$(grep '^- .*The best model is ' "$tmp/paper.md" | sed 's/.*(`\([^`]*\)`): chi^2\/dof \([^ ]*\) over \([^ ]*\) dof, p = \([^;]*\);.*/\1 \2 \3 \4/' |
  while read -r row x n p; do
    cat data/paper/checks/*.tsv | awk -F '\t' -v row="$row" -v x="$x" -v n="$n" -v p="$p" '
      /^#/ { next } { v[$1] = $4; r[$1] = $5; d[$1] = $3 }
      END { c = row; if (row ~ /\.p$/) { sub(/\.p$/, ".chi2", c); wx = v[c] / r[c]; wn = r[c]; wp = v[row] }
            else { wx = v[row]; wn = d[row]; sub(/ dof.*$/, "", wn); sub(/^.* /, "", wn)
                   wp = d[row]; sub(/^.*\(p = /, "", wp); sub(/\).*$/, "", wp) }
            if (x == "" || n == "" || p == "" || sprintf("%.3g", wx) != x || wn + 0 != n + 0 || sprintf("%.3g", wp) != sprintf("%.3g", p)) print row }'
  done | paste -sd' ')
n=$(grep -c '^- .*The best model is ' "$tmp/paper.md")
[ "$n" -ge 4 ] && [ -z "$bad" ]; check $? "the $n verdicts quote chi^2/dof, dof and p as their rows give them: ${bad:-all}"
# The first screen's tally is the claims table's, counted here from its rows.
tally=$(sed -n '/^## The paper.s claims, one by one/,/^## /p' "$tmp/paper.md" | awk -F ' \\| ' '/^\| / && $4 ~ /^\*\*/ { n++; s = $4
    if (s ~ /^\*\*PASS\*\*/) p++; else if (s ~ /^\*\*ERRATUM\*\*/) e++; else if (s ~ /^\*\*DOES NOT HOLD\*\*/) d++; else if (s ~ /^\*\*UNDECIDED\*\*/) u++ }
  END { printf "%d claims of the paper, each decided below by the rule of its kind from its decisive row: %d hold.*, %d are misprints or errors of derivation (ERRATUM), %d do not hold, %d undecided", n, p, e, d, u }')
grep -q "^\*\*In short\.\*\* $tally" "$tmp/paper.md"; check $? "the report's first screen counts the claims as its table does ($tally)"
for h in "### Misprints" "### Errors of derivation" "### Claims that do not hold"; do
  grep -qx "$h" "$tmp/paper.md"; check $? "the report has the list '$h'"
done
sed -n '/^### Misprints/,/^### Errors/p' "$tmp/paper.md" | grep -q 'f1c_chain\|decreasing'; [ $? != 0 ]; check $? "the misprints list holds neither the error of derivation nor the refuted claim"
sed -n '/^### Claims that do not hold/,/^##/p' "$tmp/paper.md" | grep -q 'decreasing function of L1'; check $? "the refuted 'decreasing function' claim is in the claims that do not hold"
grep -q 'PASS\*\*; inherits erratum Eq. (20) (ceps2)' "$tmp/paper.md"; check $? "Eq. (54): PASS; inherits erratum Eq. (20)"
order=$(for h in $(sed -n 's/^### \([a-z0-9_-]*\)$/\1/p' paper.md); do [ -f "data/paper/checks/$h.tsv" ] && echo "data/paper/checks/$h.tsv"; done)
# shellcheck disable=SC2086
src/report.sh paper "" $order > "$tmp/ordered.md" 2> /dev/null
sed -n '/^## Limits/q;p' paper.md > "$tmp/committed"; sed -n '/^## Limits/q;p' "$tmp/ordered.md" | sed 's/^No source file has changed.*//; s/^Sources changed since.*//' > "$tmp/fresh"
sed -i 's/^No source file has changed.*//; s/^Sources changed since.*//' "$tmp/committed"
cmp -s "$tmp/committed" "$tmp/fresh"; check $? "the committed paper.md's claims, lists and verdicts are what src/report.sh writes from the committed tables"
# The book renders a tagged sentence as its plain text (pandoc: a span, no markup left).
if command -v pandoc > /dev/null 2>&1; then
  html=$(printf 'A [sentence with [0.5]{.num check="x"} inside]{.claim ref="fig1.models" status="DOES NOT HOLD"} ends.\n' | pandoc -f markdown -t html | tr '\n' ' ')
  case "$html" in *'{.claim'*|*'[sentence'*) false ;; *'<span class="claim"'*'sentence with'*'inside</span> ends.'*) true ;; *) false ;; esac
  check $? "the book renders a tagged sentence as plain text: $html"
else
  skip "pandoc is not installed"
fi
