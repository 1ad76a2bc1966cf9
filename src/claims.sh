#!/bin/sh
# claims.sh [--tags] TABLE.tsv... -- decide every claim of chapters/claims.tsv from the
# check tables, by the rule of its kind (chapters/claim-rules.tsv), and print one line per
# claim (tab-separated):
#     id kind labels claim status evidence inherits nrows rows note named
# (evidence: the decisive row, whose status under the rule is the claim's: the row
# claims.tsv names when it is, else the one the rule picks, and named is then the row
# claims.tsv names; inherits: the erratum ids of chapters/errata.tsv that the claim's
# rows show but another claim owns; rows: the first three matching row ids and how many more).  With --tags,
# print instead one line per tagged sentence [...]{.claim ref="ID" status="S"} of the
# prose (chapters/*.md, instructor/*.md, README.md; $CLAIM_TAGS overrides the list):
#     file ref said verdict
# where verdict is the status of claim ID, or of the row ID under the rules.
# Bad input stops with one line naming it, exit 2: a claim whose rows are missing, an
# evidence row in no table or outside its pattern, an ERRATUM row in no erratum, a row cited
# by two claims with different statuses, a tagged sentence citing nothing that exists.
# $CLAIMS and $ERRATA override chapters/claims.tsv and chapters/errata.tsv (tests).
# Support code: explains no physics; the rules are those of chapters/claim-rules.tsv.
mode=claims
if [ "$1" = --tags ]; then mode=tags; shift; fi
claims=${CLAIMS:-chapters/claims.tsv}
errata=${ERRATA:-chapters/errata.tsv}
rules=${RULES:-chapters/claim-rules.tsv}
tags=${CLAIM_TAGS:-$(ls chapters/*.md instructor/*.md README.md 2>/dev/null)}
for f in "$claims" "$errata" "$rules"; do
  [ -r "$f" ] || { echo "claims.sh: cannot read $f" >&2; exit 2; }
done
# The tagged spans, one per line: file, ref, status (a span may run over several lines).
spans=$(for f in $tags; do
  tr '\n' ' ' < "$f" | grep -o '{\.claim [^}]*}' | sed "s|^|$f	|"
done)
cat "$@" | awk -F '\t' -v claims="$claims" -v errata="$errata" -v rules="$rules" -v mode="$mode" -v spans="$spans" '
  function die(msg) { print "claims.sh: " msg > "/dev/stderr"; bad = 1; exit 2 }
  # the p-value of a row: a row named *.p carries it as its value; a chi^2 row in its description
  function pval(r,   s) {
    if (r ~ /\.p$/) return val[r]
    if (match(desc[r], /\(p = [-+0-9.eE]+\)/)) { s = substr(desc[r], RSTART + 5, RLENGTH - 6); return s + 0 }
    return ""
  }
  function haspval(r) { return r ~ /\.p$/ || desc[r] ~ /\(p = [-+0-9.eE]+\)/ }
  # the erratum a row belongs to (its first matching entry), "" for none
  function erratum_of(r,   j) { for (j = 1; j <= ne; j++) if (r ~ epat[j]) return eid[j]; return "" }
  # the status a row gives under the rule of kind k for claim c
  function verdict(r, k, c,   e) {
    if (st[r] == "FAIL") return "FAIL"
    if (k == "simulation" || k == "models") {
      if (!haspval(r)) return "INFO"
      return pval(r) >= 0.01 ? "PASS" : "DOES NOT HOLD"
    }
    if (st[r] == "ERRATUM") {
      e = erratum_of(r)
      if (e == "") die("row " r " is ERRATUM but in no erratum of " errata)
      if (eowner[e] != c) return "inherits " e
      return ekind[e] == "claim" ? "DOES NOT HOLD" : "ERRATUM"
    }
    if (st[r] == "PASS") return "PASS"
    return k == "qualitative" ? "UNDECIDED" : "INFO"
  }
  BEGIN {
    while ((getline line < rules) > 0) if (line !~ /^#/ && line != "") { split(line, a, "\t"); rule[a[1]] = a[2] }
    while ((getline line < errata) > 0) {
      if (line ~ /^#/ || line == "") continue
      if (split(line, a, "\t") != 7) die(errata ": not 7 columns: " substr(line, 1, 40))
      ne++; eid[ne] = a[1]; ekind[a[1]] = a[2]; epat[ne] = a[5]; eowner[a[1]] = a[7]
      if (a[2] != "misprint" && a[2] != "derivation" && a[2] != "claim") die(errata ": erratum " a[1] ": kind " a[2] " is none of misprint, derivation, claim")
    }
  }
  /^#/ { next }
  { if (!($1 in st)) id[++n] = $1; st[$1] = $7; val[$1] = $4; desc[$1] = $3 }
  END {
    if (bad) exit 2
    while ((getline line < claims) > 0) {
      if (line ~ /^#/ || line == "") continue
      nc = split(line, c, "\t")
      if (nc < 6) die(claims ": not 6 or 7 columns: " substr(line, 1, 40))
      cid = c[1]; k = c[2]; pat = c[5]; ev = c[6]; named = ev
      if (cid in kindof) die(claims ": claim " cid " is there twice")
      if (!(k in rule)) die(claims ": claim " cid ": kind " k " has no rule in " rules)
      kindof[cid] = k; ++m; cl[m] = cid
      m_rows = 0; list = ""; worst = ""; inh = ""; delete seen
      npass = 0; nbad = 0; nund = 0; best = ""
      for (i = 1; i <= n; i++) {
        r = id[i]
        if (r !~ pat) continue
        m_rows++; if (m_rows <= 3) list = list (m_rows > 1 ? ", " : "") r
        v = verdict(r, k, cid)
        if (v ~ /^inherits /) { e = substr(v, 10); if (!(e in seen)) { seen[e] = 1; inh = inh (inh == "" ? "" : ",") e }; continue }
        if (v == "INFO") continue
        if (v == "FAIL") worst = "FAIL"
        else if (v == "ERRATUM" || v == "DOES NOT HOLD") { nbad++; if (worst != "FAIL") worst = v }
        else if (v == "UNDECIDED") nund++
        else npass++
        if (k == "models" && haspval(r)) {
          if (best == "" || pval(r) > pval(best) || (pval(r) == pval(best) && val[r] < val[best])) best = r
        } else if (k != "models") decides[cid, r] = 1
      }
      if (m_rows == 0) {
        if (ev != "-") die(claims ": claim " cid ": no check row matches " pat)
        status = "NOT COMPUTED"
      } else {
        if (ev == "-") die(claims ": claim " cid ": rows match " pat " but it names no evidence row")
        if (!(ev in st)) die(claims ": claim " cid ": evidence row " ev " is in no check table")
        if (ev !~ pat) die(claims ": claim " cid ": evidence row " ev " does not match its pattern " pat)
        if (k == "models") {
          if (best == "") die(claims ": claim " cid ": no chi^2 row with a p-value matches " pat)
          status = worst == "FAIL" ? "FAIL" : (pval(best) >= 0.01 ? "PASS" : "DOES NOT HOLD")
          decides[cid, best] = 1
        } else if (worst != "") status = worst
        else if (npass > 0) status = "PASS"
        else if (nund > 0) status = "UNDECIDED"
        else die(claims ": claim " cid ": no row of " pat " decides it (all INFO)")
        # The decisive row: the one claims.tsv names when its status is that of the claim (the paper
        # tier); else (another tier) the row the rule picks: the best model, the smallest p, or
        # the first row of the status of the claim.
        if (k == "models") ev = best
        else if (verdict(ev, k, cid) != status) {
          ev = ""
          for (i = 1; i <= n; i++) {
            r = id[i]
            if (r !~ pat || verdict(r, k, cid) != status) continue
            if (ev == "" || (k == "simulation" && pval(r) < pval(ev))) ev = r
            if (k != "simulation") break
          }
          if (ev == "") die(claims ": claim " cid " is " status " but no row of " pat " is")
        }
      }
      if (m_rows > 3) list = list sprintf(" and %d more", m_rows - 3)
      cstat[cid] = status
      out[m] = cid "\t" k "\t" c[3] "\t" c[4] "\t" status "\t" ev "\t" inh "\t" m_rows "\t" list "\t" c[7] "\t" (ev == named ? "" : named)
    }
    # a row cited by two claims with different statuses
    for (key in decides) {
      split(key, kk, SUBSEP)
      if ((kk[2] in citer) && cstat[citer[kk[2]]] != cstat[kk[1]])
        die("row " kk[2] " decides claim " citer[kk[2]] " (" cstat[citer[kk[2]]] ") and claim " kk[1] " (" cstat[kk[1]] ")")
      citer[kk[2]] = kk[1]
    }
    # every erratum owned by a claim that exists
    for (j in eowner) if (eowner[j] != "-" && !(eowner[j] in kindof)) die(errata ": erratum " j " names claim " eowner[j] ", which " claims " does not have")
    # the tagged sentences
    ns = split(spans, sp, "\n")
    for (i = 1; i <= ns; i++) {
      if (sp[i] == "") continue
      split(sp[i], f, "\t")
      ref = ""; said = ""
      if (match(f[2], /ref="[^"]*"/)) ref = substr(f[2], RSTART + 5, RLENGTH - 6)
      if (match(f[2], /status="[^"]*"/)) said = substr(f[2], RSTART + 8, RLENGTH - 9)
      if (ref == "") die(f[1] ": a tagged sentence " f[2] " has no ref=\"...\"")
      if (said == "") die(f[1] ": the tagged sentence citing " ref " says no status=\"...\"")
      if (ref in cstat) v = cstat[ref]
      else if (ref in st) { v = verdict(ref, haspval(ref) ? "simulation" : "formula", "-"); if (v ~ /^inherits /) v = "ERRATUM" }
      else die(f[1] ": a tagged sentence cites " ref ", which is neither a claim of " claims " nor a check row")
      tagout[++nt] = f[1] "\t" ref "\t" said "\t" v
    }
    if (mode == "tags") { for (i = 1; i <= nt; i++) print tagout[i] }
    else for (i = 1; i <= m; i++) print out[i]
  }'
