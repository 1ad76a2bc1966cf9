#!/bin/sh
# check-prose.sh CHECKS_DIR CHAPTER.md... -- TAP lines: every number the
# prose quotes from a computation still agrees with it.  A chapter marks such a
# number as a pandoc span
#     [0.812]{.num check="hcs.alpha_min.k_m_1.d2"}
# and this script finds the row with that check_id in CHECKS_DIR/*.tsv and
# requires its computed value, rounded to the significant digits the prose
# shows, to equal the quoted number.  A number typed by hand therefore cannot
# drift from the code.  An id written paper:ID is looked up in the committed
# paper-quality tables, data/paper/checks/, whatever quality is being checked
# (for numbers from long simulations); ID@ref quotes the row's reference
# column instead of its computed one (the error, for a row whose reference
# is its error).  Support code: explains no physics.
dir=$1; shift
for c in "$@"; do
  grep -o '\[[-+0-9.eE]*\]{\.num check="[^"]*"}' "$c" | while IFS= read -r span; do
    num=$(printf '%s' "$span" | sed 's/^\[\([^]]*\)\].*/\1/')
    id=$(printf '%s' "$span" | sed 's/.*check="\([^"]*\)".*/\1/')
    case "$id" in
      paper:*) id=${id#paper:}; from=data/paper/checks ;;
      *) from=$dir ;;
    esac
    col=4
    case "$id" in *@ref) id=${id%@ref}; col=5 ;; esac
    val=$(cat "$from"/*.tsv 2>/dev/null | awk -F '\t' -v id="$id" -v col=$col '$1 == id { print $col; exit }')
    if [ -z "$val" ]; then echo "not ok - prose $c: $num quotes $id, which no check table has"; continue; fi
    # significant digits shown in the prose number
    digits=$(printf '%s' "$num" | sed 's/[eE].*//; s/[-+.]//g; s/^0*//' | awk '{ print length($0) }')
    if awk -v q="$num" -v v="$val" -v n="$digits" 'BEGIN { f = sprintf("%." n "g", v) + 0; exit !(f == q + 0) }'; then
      echo "ok - prose $c: $num = $id ($val)"
    else
      echo "not ok - prose $c: quotes $num for $id, but the computation gives $val"
    fi
  done
done
