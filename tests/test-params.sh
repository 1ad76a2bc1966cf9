#!/bin/sh
# test-params.sh -- TAP lines: parameters are prerequisites (Makefile,
# "parameters" and "linking").  In a scratch clone, with chapters 1 and 3 as
# the goals (cheap: their figures and check tables only, at quick quality):
#   - a second make reruns nothing;
#   - one parameter changed in chapters/01-hcs.mk (HCS_N_quick, the grid of
#     hcs scan and hcs physical) remakes exactly the data and figures whose
#     commands use it, nothing of chapter 1 that does not, nothing of chapter 3;
#   - a comment in a .mk reruns nothing;
#   - a commit that changes no source relinks the programs (they name the new
#     revision) and reruns nothing;
#   - a change of chapter 3's code reruns chapter 3's data, not chapter 1's.
# Which files were remade is read from their times (newer than a marker).
# Support code: explains no physics.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
scratch_clone   # shellcheck disable=SC2119
F=figures/quick D=data/quick
goals="$F/hcs_coefficients_d2.png $F/hcs_coefficients_d3.png $F/hcs_cancellation.png $F/hcs_cooling.png \
  $F/hcs_physical.png $D/checks/hcs.tsv $F/el_errors.png $D/checks/elastic.tsv"
mk() { make -C "$r" -j2 --no-print-directory SAN=0 $goals > "$tmp/log" 2>&1; }
mark() { sleep 1; touch "$tmp/marker"; }
# the data and figure files remade since the marker, one line, sorted
remade() { (cd "$r" && find data/quick figures/quick -type f -newer "$tmp/marker" | sort | tr '\n' ' '); }
if ! mk; then
  nok "the first build of chapters 1 and 3 in the clone failed (see its log below)"
  sed 's/^/# /' "$tmp/log" | tail -20
  exit 0
fi
mark; mk
is "a second make remakes nothing" "$(remade)" ""

mark
sed -i 's/^HCS_N_quick := .*/HCS_N_quick := 300/' "$r/chapters/01-hcs.mk"
mk
want="$D/gp/hcs_coefficients_d2.gp $D/gp/hcs_coefficients_d3.gp $D/gp/hcs_physical.gp \
$D/hcs_coefficients_d2.tsv $D/hcs_coefficients_d3.tsv $D/hcs_physical.tsv \
$F/hcs_coefficients_d2.png $F/hcs_coefficients_d2.svg $F/hcs_coefficients_d3.png $F/hcs_coefficients_d3.svg \
$F/hcs_physical.png $F/hcs_physical.svg "
is "HCS_N_quick changed: exactly the data and figures of hcs scan and hcs physical are remade" "$(remade)" "$want"
is "... with the new value" "$(sed -n 's/^# param: --n = //p' "$r/$D/hcs_physical.tsv")" "300"

mark
echo "# a comment changes no command" >> "$r/chapters/03-elastic.mk"
mk
is "a comment in a chapter's .mk remakes nothing" "$(remade)" ""

git -C "$r" -c user.name=test -c user.email=test@localhost commit -qam "test: HCS_N_quick 300"
head=$(git -C "$r" rev-parse --short HEAD)
mark; mk
is "a commit that changes no source remakes nothing" "$(remade)" ""
is "... and the programs were linked again with its revision" "$("$r/build/bin/hcs" --version)" "hcs $head"

mark
fence='```'
printf '\n%sc\n<<el.c>>=\nint el_test_params_marker(void) { return 3; }\n@\n%s\n' "$fence" "$fence" >> "$r/chapters/03-elastic.md"
mk
is "a change of chapter 3's code remakes chapter 3's data and figure only" "$(remade)" \
  "$D/checks/elastic.tsv $D/el_errors.tsv $D/gp/el_errors.gp $F/el_errors.png $F/el_errors.svg "
