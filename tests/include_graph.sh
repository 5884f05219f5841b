#!/usr/bin/env bash
# Checks every #include "..." of the project's own code (common/, environment/, uav_agent/,
# bs_agent/, launcher/, fuzz/) against the layer table layers.txt: a file may include files of its
# own layer and of the layers its layer uses, directly or through the layers those use. The link
# checks of the build see only calls into non-inline code; this sees types, inline functions and
# templates too. Prints every other arrow as `FILE:LINE: FROM -> TO (INCLUDE)` and exits 1.
#
#   tests/include_graph.sh [SOURCE_DIR]     (default: the checkout this script is in)
set -euo pipefail
root=${1:-$(dirname "$0")/..}
cd "$root"

folders=(common environment uav_agent bs_agent launcher fuzz)
mapfile -t files < <(find "${folders[@]}" -type f \( -name '*.h' -o -name '*.cc' \) | sort)

# grep prints FILE:LINE:TEXT; -H also for a single file. `|| true`: no include at all is no error.
{ grep -HnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "${files[@]}" || true; } |
  awk -v table=layers.txt -v nfiles="${#files[@]}" '
    function fail(text) { print "include_graph: " table ": " text > "/dev/stderr"; bad_table = 1 }
    # The layer owning `path`: the one of the longest folder that is `path` or a prefix of it.
    function layer_of(path,    best, len, f) {
      best = ""; len = -1
      for (f in owner) {
        if ((path == f || substr(path, 1, length(f) + 1) == f "/") && length(f) > len) {
          best = owner[f]; len = length(f)
        }
      }
      return best
    }
    BEGIN {
      while ((getline row < table) > 0) {
        sub(/#.*/, "", row); sub(/^[ \t]+/, "", row); sub(/[ \t]+$/, "", row)
        if (row == "") continue
        n = split(row, w, /[ \t]+/)
        if (n < 2) { fail("layer " w[1] " has no folder"); continue }
        layers[w[1]] = 1
        owner[w[2]] = w[1]
        for (i = 3; i <= n; ++i) uses[w[1], w[i]] = 1
      }
      close(table)
      for (key in uses) {
        split(key, kv, SUBSEP)
        if (!(kv[2] in layers)) fail("layer " kv[1] " uses " kv[2] ", which is no layer")
      }
      # may[a, b]: a may include b. The closure of "uses" (a few dozen layers: a plain fixpoint).
      for (key in uses) may[key] = 1
      do {
        grew = 0
        for (key in may) {
          split(key, kv, SUBSEP)
          for (c in layers) {
            if (((kv[2], c) in may) && !((kv[1], c) in may)) { may[kv[1], c] = 1; grew = 1 }
          }
        }
      } while (grew)
      for (a in layers) if ((a, a) in may) fail("layer " a " uses itself through a cycle")
      if (bad_table) exit 2
    }
    {
      # FILE:LINE:#include "PATH"
      file = $0; sub(/:.*/, "", file)
      rest = substr($0, length(file) + 2)
      line = rest; sub(/:.*/, "", line)
      inc = rest; sub(/^[^"]*"/, "", inc); sub(/".*/, "", inc)
      ++includes
      from = layer_of(file); to = layer_of(inc)
      if (from == "") {
        print file ":" line ": " file " is in no layer of " table
      } else if (to == "") {
        print file ":" line ": " from " -> ? (" inc " is in no layer of " table ")"
      } else if (from == to || ((from, to) in may)) {
        next
      } else {
        print file ":" line ": " from " -> " to " (" inc ")"
      }
      ++forbidden
    }
    END {
      if (bad_table) exit 2
      if (forbidden) {
        print "include_graph: " forbidden " of " includes " includes go where " table \
              " does not allow"
        exit 1
      }
      print "include_graph: " nfiles " files, " includes " includes, every one allowed by " table
    }'
