#!/bin/sh
# revision.sh -- the build identity compiled into every program and written
# into every data header and checkpoint (Makefile's REV): the
# commit, and for sources that differ from it, "COMMIT+HASH-dirty", where
# HASH is the first 8 hex digits of the sha1 of `git diff HEAD` (the tracked
# sources' changes, binary files included) and of the untracked files under
# chapters/, src/, tests/ and mk/ (which the build compiles).  Two builds
# with different uncommitted changes get different identities, so a
# checkpoint of one is refused by the other; the same changes give the same
# identity.  The paper tier's committed outputs (data/paper, figures/paper,
# paper.md) do not count, or regenerating them would mark the next run
# dirty.  "unknown" outside git.  Support code: explains no physics.
r=$(git rev-parse --short HEAD 2>/dev/null) || { echo unknown; exit 0; }
if git status --porcelain --untracked-files=no -- . ':!data/paper' ':!figures/paper' ':!paper.md' 2>/dev/null | grep -q .; then
  h=$({ git diff HEAD --binary -- . ':!data/paper' ':!figures/paper' ':!paper.md'
        git ls-files -z --others --exclude-standard -- chapters src tests mk | xargs -0r sha1sum; } 2>/dev/null | sha1sum | cut -c1-8)
  r=$r+$h-dirty
fi
echo "$r"
