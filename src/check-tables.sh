#!/bin/sh
# check-tables.sh TABLE.tsv... -- TAP lines, one per equation-check row: a
# FAIL row, a missing table or an empty one is "not ok"; PASS, ERRATUM and
# INFO rows are "ok" (the status is in the description).
# Support code: explains no physics.
for t in "$@"; do
  if [ ! -s "$t" ]; then echo "not ok - $t: missing or empty"; continue; fi
  awk -F '\t' -v t="$t" '
    /^#/ { next }
    { rows++; line = sprintf("%s [%s] %s: computed %s, reference %s, tol %s", $1, $2, $3, $4, $5, $6)
      if ($7 == "FAIL") print "not ok - " line " FAIL"
      else if ($7 == "PASS" || $7 == "ERRATUM" || $7 == "INFO") print "ok - " line " " $7
      else print "not ok - " line ": unknown status " $7 }
    END { if (!rows) print "not ok - " t ": no check rows" }' "$t"
done
