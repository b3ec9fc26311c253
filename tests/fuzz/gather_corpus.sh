#!/usr/bin/env bash
# Gathers the fuzz seed corpus into DIR without keeping copies in the
# repository: the example listings, the regression inputs of
# tests/fuzz/regressions/, and every listing the unit and CLI tests write as a raw
# string literal R"(...)".
#   tests/fuzz/gather_corpus.sh build-fuzz/corpus
set -euo pipefail
out=${1:?usage: gather_corpus.sh DIR}
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
find "$root/examples" -name '*.csmp' -exec cp {} "$out/" \;
if [ -d "$root/tests/fuzz/regressions" ]; then
  find "$root/tests/fuzz/regressions" -type f -exec cp {} "$out/" \;
fi
for f in "$root"/tests/unit/*.cpp "$root"/tests/cli/*.cpp; do
  awk -v out="$out" -v stem="$(basename "$f" .cpp)" '
    function flush() { n++; printf "%s", body > (out "/" stem "_" n ".csmp"); close(out "/" stem "_" n ".csmp") }
    {
      line = $0
      while (line != "") {
        if (!inside) {
          i = index(line, "R\"(")
          if (i == 0) break
          line = substr(line, i + 3); inside = 1; body = ""
        } else {
          j = index(line, ")\"")
          if (j == 0) { body = body line "\n"; break }
          body = body substr(line, 1, j - 1); flush(); inside = 0
          line = substr(line, j + 2)
        }
      }
    }' "$f"
done
echo "gather_corpus: $(ls "$out" | wc -l) inputs in $out"
