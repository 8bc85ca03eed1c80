#!/usr/bin/env bash
# The version a granseis build records (gs-* --version, every file's /provenance, the identity a
# resume checks): `git describe` of the last commit that changed what the binaries are built
# from (lib/, tools/, the Makefile; not the READMEs and other markdown inside them), with
# "-dirty" while those differ from it (edits or new files). A commit of docs (lib/dem/README.md
# too), configs, pipelines or results keeps the version, so it leaves the
# binaries, the stages built with them and the runs they can resume as they were; a commit of
# code changes it, so a checkpoint made before the change is not resumed after it.
# Outside a git checkout: "unknown".
set -u
paths=(lib tools Makefile ':(exclude)*.md')
commit=$(git log -1 --format=%H -- "${paths[@]}" 2>/dev/null) && [[ -n $commit ]] || { echo unknown; exit 0; }
version=$(git describe --always --tags "$commit")
if ! git diff --quiet HEAD -- "${paths[@]}" || [[ -n $(git ls-files --others --exclude-standard -- "${paths[@]}") ]]; then
  version+=-dirty
fi
echo "$version"
