#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Every citation of the specification in the tree must name a section that
# exists.  Lists each "PHYSICS.md section N", "SIMULATION.md s.N",
# "docs/physics.md sections 5-7, 9" ... with the section it resolves to in
# docs/physics.md or docs/simulation.md (a "## N." heading), and fails on a
# section or a document that does not exist.  A spec path that leaves the
# tree (../shared/PHYSICS.md) is listed as a WARN line.
# Usage: scripts/cite-check.sh [FILE...]
#   default FILEs: the tracked files of lib/ include/ cli/ tests/ bench/ paper/
#   fuzz/ examples/ scripts/ docs/, README.md and sqwell.1 (not this script,
#   whose comments are examples)
# Prints "N passed, M failed" (one count per cited section, plus one for the
# parser's own sample).
set -u
cd "$(dirname "$0")/.." || exit 1
if [ $# -eq 0 ]; then
  set -- $(git ls-files lib include cli tests bench paper fuzz examples python scripts docs README.md sqwell.1 2>/dev/null |
           grep -v -e '^fuzz/corpus/' -e '^scripts/cite-check.sh$')
  [ $# -gt 0 ] || set -- $(find lib include cli tests docs README.md -type f 2>/dev/null)
fi
exec perl -e '
use strict; use warnings;
my %docs = (physics => "docs/physics.md", simulation => "docs/simulation.md");
my %have;   # doc => { section => 1 }
for my $k (keys %docs) {
  open(my $fh, "<", $docs{$k}) or next;
  while (<$fh>) { $have{$k}{$1} = 1 if /^## (\d+)\./; }
}
# Between words of a citation: blanks, newlines and comment leaders.
my $gap = qr{(?:\s|\*(?!/)|//|\#)+};
my $num = qr{\d+(?:-\d+)?};
# An item after a comma must end the list (punctuation, "and", end of line):
# in "section 5, 2 roots" the 2 is not a section.
my $comma_end = qr{(?=[),;:]|\.(?!\d)|$|\s+and\b|[ \t]*\n)};
# Returns [doc, [sections], offset] for each citation in $text.
sub cites {
  my ($text) = @_;
  my @out;
  while ($text =~ m{\b((?:[\w./-]*/)?(physics|simulation)\.md)$gap(?:sections?$gap|s\.\s*|\xc2\xa7\s*)($num(?:\s*,\s*(?:and$gap)?(?:s\.\s*)?$num$comma_end|$gap(?:and)$gap(?:s\.\s*)?$num\b)*)}gi) {
    my ($name, $doc, $list, $at) = ($1, lc $2, $3, $-[0]);
    my @s;
    for my $it (split /\s*(?:,|\band\b|s\.)\s*/, $list) {
      next unless length $it;
      if ($it =~ /^(\d+)-(\d+)$/) { push @s, $1 .. $2 } else { push @s, $it }
    }
    push @out, [$doc, \@s, $at, $name];
  }
  return @out;
}
my ($pass, $fail) = (0, 0);
# The parser on a sample whose answer is known: a checker must be able to fail.
{
  my $sample = "a (PHYSICS.md section 2) b PHYSICS.md sections 5-6, c SIMULATION.md\n * section 4\n"
             . "d (PHYSICS.md s.3, s.6, s.7) e docs/physics.md sections 3 and 4, f physics.md s.9:\n"
             . "g PHYSICS.md sections 5-7, 9) h PHYSICS.md; section numbers i PHYSICS.md section 5, 2 roots";
  my $got = join " ", map { "$_->[0]:" . join(",", @{$_->[1]}) } cites($sample);
  my $want = "physics:2 physics:5,6 simulation:4 physics:3,6,7 physics:3,4 physics:9 physics:5,6,7,9 physics:5";
  if ($got eq $want) { $pass++; print "ok   the parser reads its sample right\n"; }
  else { $fail++; print "FAIL: the parser reads its sample as \"$got\", not \"$want\"\n"; }
}
for my $file (@ARGV) {
  open(my $fh, "<", $file) or next;
  local $/; my $text = <$fh>; close $fh;
  next if $text =~ /\0/;
  for my $c (cites($text)) {
    my ($doc, $secs, $at, $name) = @$c;
    my $line = 1 + (substr($text, 0, $at) =~ tr/\n//);
    for my $s (@$secs) {
      if (!$have{$doc}) { $fail++; print "FAIL: $file:$line cites $name section $s, but $docs{$doc} does not exist\n"; }
      elsif (!$have{$doc}{$s}) { $fail++; print "FAIL: $file:$line cites $name section $s, which $docs{$doc} does not have\n"; }
      else { $pass++; print "ok   $file:$line $name section $s -> $docs{$doc} \"## $s.\"\n"; }
    }
  }
  while ($text =~ m{((?:\.\./|/)[\w./-]*shared/(?:PHYSICS|SIMULATION)\.md)}g) {
    my $line = 1 + (substr($text, 0, $-[0]) =~ tr/\n//);
    print "WARN: $file:$line points at $1, outside the tree: cite docs/ instead\n";
  }
}
print "$pass passed, $fail failed\n";
exit($fail ? 1 : 0);
' "$@"
