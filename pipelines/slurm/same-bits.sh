#!/usr/bin/env bash
# Do two pipeline outputs hold the same bits? Usage: pipelines/slurm/same-bits.sh A B [FILE...]
# A and B are two RUNS directories (or two files). With FILEs (paths relative to A and B)
# only those are compared; else every file under A, and B must hold exactly the same names.
#
# What may differ is where and when a file was made, nothing else:
#   *.h5   every dataset and attribute, bit for bit (h5diff, no tolerance), except the
#          /provenance group (command line, host, start and end times, input paths and
#          their checksums, which hash the inputs' own provenance)
#   *.pdf  all bytes but the /CreationDate line (cairo stamps the time)
#   other  all bytes, with the directory A or B replaced by one name (tables name the file
#          they were made from in their first line)
# Prints each difference; exit 0 when none, 1 otherwise.
set -eu -o pipefail
[ $# -ge 2 ] || { echo "usage: $0 A B [FILE...]" >&2; exit 1; }
a=${1%/} b=${2%/}; shift 2
fail=0
differ() { echo "same-bits: DIFFERENT: $*" >&2; fail=1; }

strip() {  # file dir: the bytes that must agree
  case $1 in
    *.pdf) LC_ALL=C sed -e '/\/CreationDate (D:/d' "$1" ;;
    *) LC_ALL=C sed -e "s#$2#RUNS#g" "$1" ;;
  esac
}

compare() {  # fa fb label
  if [ ! -e "$2" ]; then differ "$3: only in $a"; return; fi
  case $1 in
    *.h5)
      local out rc=0
      out=$(h5diff -r --exclude-path /provenance "$1" "$2" 2>&1) || rc=$?
      # h5diff: 0 same, 1 different, 2 error (unreadable file, not HDF5)
      [ $rc = 0 ] || differ "$3 (h5diff exit $rc): $(grep -vE '^(attribute: |dataset: |group  : |0 differences found|$)' <<<"$out" | head -n 4 | tr '\n' ' ')" ;;
    *)
      cmp -s <(strip "$1" "$a") <(strip "$2" "$b") || differ "$3" ;;
  esac
}

if [ -f "$a" ]; then
  compare "$a" "$b" "$a vs $b"
elif [ $# -gt 0 ]; then
  for f in "$@"; do
    if [ -e "$a/$f" ]; then compare "$a/$f" "$b/$f" "$f"; else differ "$f: not in $a"; fi
  done
else
  [ -d "$a" ] && [ -d "$b" ] || { echo "same-bits: $a or $b is not a directory" >&2; exit 1; }
  la=$(cd "$a" && find . -type f | sort) lb=$(cd "$b" && find . -type f | sort)
  [ -n "$la" ] || differ "$a holds no files"
  while read -r f; do [ -n "$f" ] && differ "${f#./}: only in $b"; done < <(comm -13 <(echo "$la") <(echo "$lb"))
  while read -r f; do [ -n "$f" ] && compare "$a/${f#./}" "$b/${f#./}" "${f#./}"; done <<<"$la"
fi
[ $fail = 0 ] && echo "same-bits: $a and $b: the same bits$( [ $# -gt 0 ] && echo " ($# files)")"
exit $fail
