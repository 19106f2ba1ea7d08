# SPDX-License-Identifier: GPL-3.0-or-later
# Reading CSV by column name, for the figure scripts (sourced: . scripts/csvcol.sh).
# A column that is not there stops the script with a message naming it and
# the file: a figure never draws a column it took by position.
#
# cols FILE|- NAME...  the named columns of a CSV with a header line, in that
#                      order, header first; a column named like a scalar of
#                      the document is headed LIST.NAME (docs/cli.md), so
#                      NAME matches LIST.NAME when no column is NAME itself
# val FILE|- NAME      the first row's NAME
# dcol FILE NAME       the column number of NAME in a whitespace-separated
#                      data file headed by a line "# name name ...", for
#                      gnuplot's "using" (make paper's data files)
cols() {
  _f=$1
  shift
  awk -F, -v want="$*" -v file="$_f" '
    NR == 1 {
      n = split(want, w, " ")
      for (i = 1; i <= n; i++) {
        c[i] = 0
        for (j = 1; j <= NF; j++) if ($j == w[i]) { c[i] = j; break }
        for (j = 1; j <= NF && !c[i]; j++) if ($j ~ ("[.]" w[i] "$")) c[i] = j
        if (!c[i]) { printf "csvcol: no column \"%s\" in %s (columns: %s)\n", w[i], file, $0 > "/dev/stderr"; bad = 1; exit 3 }
      }
    }
    { line = ""; for (i = 1; i <= n; i++) line = line (i > 1 ? "," : "") (NR == 1 ? w[i] : $(c[i])); print line }
    END { if (NR == 0 && !bad) { printf "csvcol: %s is empty (no header)\n", file > "/dev/stderr"; exit 3 } }
  ' "$_f"
}
val() {
  _v=$(cols "$1" "$2" | sed -n 2p) && [ -n "$_v" ] || { echo "csvcol: no value of \"$2\" in $1" >&2; exit 3; }
  echo "$_v"
}
dcol() {
  awk -v n="$2" -v file="$1" 'NR == 1 && $1 == "#" {for (i = 2; i <= NF; i++) if ($i == n) {print i - 1; found = 1; exit}}
    {exit} END {if (!found) {printf "csvcol: no column \"%s\" in %s\n", n, file > "/dev/stderr"; exit 3}}' "$1" || exit 3
}
