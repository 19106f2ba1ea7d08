#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# CLI tests of `sqwell sweep` (docs/sweep.md): rows equal to the commands
# run alone, the same bytes whatever --jobs, kill -9 and resume, a failing
# task reported in its row, plans refused before anything runs, and the
# ensemble means against an independent computation (awk).  Usage:
# tests/cli_sweep.sh CLI [MPIRUN_BINARY]: with the second argument (the
# sqwell-mpi binary) the same plans also run under mpirun -n 2 and -n 3.
. "$(dirname "$0")/cli_lib.sh"
MPI_BIN=${2:-}
case $S in /*) ;; *) S=$PWD/$S ;; esac
case $MPI_BIN in /* | "") ;; *) MPI_BIN=$PWD/$MPI_BIN ;; esac
cd "$tmp" || exit 1
# a field of a JSON row: num FILE TASK KEY (the task's line)
field() { grep "\"task\": $2," "$1" | grep -o "\"$3\": [^,}]*" | head -n 1 | sed 's/^[^:]*: //'; }
# the first value of KEY in a document: first FILE KEY
first() { grep -o "\"$2\": [^,}]*" "$1" | head -n 1 | sed 's/^[^:]*: //'; }

cat >theory.plan <<'P'
# Bagnold at two e and two rates
command = bagnold
e = 0.99, 0.9
gammadot = 0.1, 1
P
"$S" sweep --plan theory.plan >theory.json 2>err; rc=$?
[ "$rc" -eq 0 ] && ok || bad "theory sweep exit $rc: $(cat err)"
# task 3 is e = 0.9, gammadot = 1 (the last axis varies fastest)
"$S" --e 0.9 bagnold --gammadot 1 --format json >alone.json
want=$(first alone.json T)
got=$(field theory.json 3 T)
[ -n "$want" ] && [ "$got" = "$want" ] && ok || bad "task 3 T '$got', sqwell bagnold alone says '$want'"
[ "$(grep -c '"status": "ok"' theory.json)" -eq 4 ] && ok || bad "theory: 4 ok rows"

# md runs a third as long under a runner (valgrind: this plan runs five
# times; the checks are the same)
mdt=30; [ -n "${SQW_RUNNER:-}" ] && mdt=12
printf 'command = md\ncells = 3\ntime = %s\nsample = 2\ndiscard = %s\ngammadot = 0.5, 1\nseed = 1..3\n' "$mdt" $((mdt / 3)) >md.plan
"$S" sweep --plan md.plan --jobs 1 --output j1.json 2>err1; rc1=$?
"$S" sweep --plan md.plan --jobs 2 --output j2.json 2>err2; rc2=$?
[ "$rc1" -eq 0 ] && [ "$rc2" -eq 0 ] && ok || bad "md sweeps exit $rc1 $rc2: $(cat err1 err2)"
cmp -s j1.json j2.json && ok || bad "--jobs 1 and --jobs 2 differ"
[ ! -e j1.json.journal ] && ! ls -A | grep -q '\.tmp$' && ok || bad "journal or temporary left after success"
[ "$(grep -c '"status": "ok"' j1.json)" -eq 6 ] && ok || bad "md: 6 ok rows"
# a row is what md alone prints (task 4: gammadot 1, seed 2)
"$S" md --cells 3 --time "$mdt" --sample 2 --discard $((mdt / 3)) --gammadot 1 --seed 2 --format json >alone.json
want=$(first alone.json T)
got=$(field j1.json 4 T)
[ -n "$want" ] && [ "$got" = "$want" ] && ok || bad "md task 4 T '$got', md alone '$want'"
# the point of gammadot 1: mean, t-error and chi2 of its 3 seeds, by awk
# (Student's t at 68.27 % for 2 degrees of freedom: (2p-1)/sqrt(2p(1-p)))
# (a seed without a plateau counts with its T_err_estimate)
for k in 3 4 5; do
  e=$(field j1.json $k T_err); [ "$e" = null ] && e=$(field j1.json $k T_err_estimate)
  echo "$(field j1.json $k T) $e"
done >seeds
line=$(grep '"points"' -A 3 j1.json | grep '"gammadot": 1,')
echo "$line" >point
pm=$(first point T) pe=$(first point T_err) pc=$(first point T_chi2)
awk -v pm="$pm" -v pe="$pe" -v pc="$pc" '
  { x[NR] = $1; e[NR] = $2; s += $1 }
  END { m = s / NR; nul = 0
        for (i = 1; i <= NR; i++) { v += (x[i] - m)^2; if (e[i] == "null") nul = 1; else c += (x[i] - m)^2 / e[i]^2 }
        v /= NR - 1; p = 0.841344746068543; t = (2*p - 1) / sqrt(2*p*(1 - p))
        err = t * sqrt(v / NR); chi = c / (NR - 1)
        # a run without an error bar (no plateau) leaves chi2 undefined
        bad = (m - pm)^2 > (1e-12 * m)^2 || (err - pe)^2 > (1e-9 * err)^2 ||
              (nul ? pc != "null" : (chi - pc)^2 > (1e-9 * chi)^2)
        if (bad) { printf "mean %.17g/%s err %.17g/%s chi2 %.17g/%s\n", m, pm, err, pe, chi, pc; exit 1 } }' seeds \
  && ok || bad "ensemble point of gammadot 1 against awk"

# a journal write that fails (past ulimit -f: EFBIG, as a full disk's
# ENOSPC) stops the sweep with exit 3 and a message naming the journal and
# the reason (it said "out of memory or a failed journal write"); the same
# command without the limit resumes to the same bytes
rm -f jf.json jf.json.journal
sh -c 'ulimit -f 1; "$0" "$@"' "$S" sweep --plan md.plan --output jf.json 2>jferr; rc=$?
[ "$rc" -eq 3 ] && grep -q "cannot write the journal 'jf.json.journal' (File too large)" jferr && [ ! -e jf.json ] &&
  ! ls -A | grep -q '\.tmp$' && ok || bad "a failed journal write: exit $rc: $(cat jferr)"
"$S" sweep --plan md.plan --output jf.json 2>jferr && cmp -s jf.json j1.json && ok || bad "resume after a failed journal write: $(cat jferr)"
# kill -9 in the middle, then the same command again: the same bytes
"$S" sweep --plan md.plan --output k.json 2>/dev/null &
pid=$!
i=0
# (the journal: a header line, then a row a line)
while [ "$i" -lt 1200 ] && [ "$(cat k.json.journal 2>/dev/null | wc -l)" -lt 3 ]; do sleep 0.1; i=$((i + 1)); done
kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
n=$(($(cat k.json.journal 2>/dev/null | wc -l) - 1))
[ ! -e k.json ] && [ "$n" -ge 2 ] && [ "$n" -lt 6 ] && ok || bad "killed sweep: output exists or journal has $n lines"
"$S" sweep --plan md.plan --output k.json 2>kerr; rc=$?
[ "$rc" -eq 0 ] && grep -q "resuming: $n of 6" kerr && ok || bad "resume exit $rc: $(cat kerr)"
cmp -s k.json j1.json && ok || bad "resumed output differs from the straight one"
# SIGTERM and SIGHUP in the middle: exit 128 + N, the journal kept (a row
# for each task done, none for the one under way), no temporary (a task's
# document nor the result), no result; the same command resumes to the
# same bytes (SIGHUP killed it by its default action before)
# (natively a plan of longer tasks: md.plan's finish in a fraction of a
# second, before the signal; under a runner md.plan is slow enough)
sigplan=md.plan sigref=j1.json
if [ -z "${SQW_RUNNER:-}" ]; then
  printf 'command = md\ncells = 3\ntime = 300\nsample = 2\ndiscard = 100\ngammadot = 0.5, 1\nseed = 1..3\n' >sig.plan
  "$S" sweep --plan sig.plan --output sref.json 2>/dev/null
  sigplan=sig.plan sigref=sref.json
fi
for sig in TERM:143 HUP:129; do
  name=${sig%%:*} want=${sig##*:}
  rm -f t.json t.json.journal
  "$S" sweep --plan "$sigplan" --output t.json 2>terr &
  pid=$!
  i=0
  while [ "$i" -lt 1200 ] && [ "$(cat t.json.journal 2>/dev/null | wc -l)" -lt 3 ]; do sleep 0.1; i=$((i + 1)); done
  kill -"$name" "$pid" 2>/dev/null; wait "$pid"; rc=$?
  n=$(($(cat t.json.journal 2>/dev/null | wc -l) - 1))
  [ "$rc" -eq "$want" ] && [ ! -e t.json ] && [ "$n" -ge 2 ] && ! ls -A | grep -q '\.tmp$' &&
    grep -q "stopped by SIG$name" terr && ok ||
    bad "SIG$name: exit $rc (want $want), journal $n rows, $(ls -A | grep tmp) $(cat terr)"
  "$S" sweep --plan "$sigplan" --output t.json 2>terr; rc=$?
  [ "$rc" -eq 0 ] && grep -q "resuming: $n of 6" terr && cmp -s t.json "$sigref" && ok ||
    bad "SIG$name: resume exit $rc: $(cat terr)"
done
# --checkpoint-every: md tasks killed part-way continue from their
# checkpoints (OUTPUT.task-N.ck), and the result is the same bytes; a
# checkpoint that is not the task's (damaged) is dropped and the task run
# from its start; none is left after success
# (a third as long under a runner, valgrind: the same checks, minutes less)
ckt=60; [ -n "${SQW_RUNNER:-}" ] && ckt=20
printf 'command = md\ncells = 3\ntime = %s\nsample = 1\ngammadot = 0.5, 1\nseed = 1..2\n' "$ckt" >ck.plan
"$S" sweep --plan ck.plan --output c0.json 2>/dev/null
"$S" sweep --plan ck.plan --output c1.json --checkpoint-every 5 2>/dev/null &
pid=$!
i=0
while [ "$i" -lt 1200 ] && ! ls c1.json.task-*.ck >/dev/null 2>&1; do sleep 0.05; i=$((i + 1)); done
sleep 0.2
kill -9 "$pid" 2>/dev/null && killed=yes || killed=no
wait "$pid" 2>/dev/null
left=$(ls c1.json.task-*.ck 2>/dev/null | wc -l)
"$S" sweep --plan ck.plan --output c1.json --checkpoint-every 5 2>cerr; rc=$?
[ "$killed" = yes ] && [ "$left" -ge 1 ] && [ "$rc" -eq 0 ] && grep -q "continue.* from c1.json.task-N.ck" cerr && ok ||
  bad "checkpointed sweep: killed $killed, $left checkpoints, exit $rc: $(grep sweep cerr)"
[ -s c0.json ] && cmp -s c0.json c1.json && ok || bad "a sweep resumed from md checkpoints differs from the straight one"
ls c1.json.task-* >/dev/null 2>&1 && bad "checkpoints left after success: $(ls c1.json.task-*)" || ok
# stopped by SIGTERM instead: the message names the checkpoints it keeps
# (it said only "N of M tasks done"), and they are on disk
"$S" sweep --plan ck.plan --output c3.json --checkpoint-every 5 2>c3err &
pid=$!
i=0
while [ "$i" -lt 1200 ] && ! ls c3.json.task-*.ck >/dev/null 2>&1; do sleep 0.05; i=$((i + 1)); done
kill -TERM "$pid" 2>/dev/null; wait "$pid"; rc=$?
left=$(ls c3.json.task-*.ck 2>/dev/null | wc -l)
[ "$rc" -eq 143 ] && [ "$left" -ge 1 ] &&
  grep -q "stopped by SIGTERM: .*: the same command resumes; the md tasks under way ($left) keep their checkpoints FILE.task-N.ck" c3err && ok ||
  bad "SIGTERM of a checkpointed sweep: exit $rc, $left checkpoints: $(cat c3err)"
"$S" sweep --plan ck.plan --output c3.json --checkpoint-every 5 2>/dev/null && cmp -s c0.json c3.json && ok ||
  bad "a sweep stopped by SIGTERM and resumed from its md checkpoints differs"
printf 'SQWMDCK\nnot really' >c2.json.task-1.ck
"$S" sweep --plan ck.plan --output c2.json --checkpoint-every 5 2>/dev/null && cmp -s c0.json c2.json &&
  [ ! -e c2.json.task-1.ck ] && ok || bad "a damaged task checkpoint was not dropped"
expect_fail 2 "needs --output" sweep --plan ck.plan --checkpoint-every 5
# a journal line cut mid-row (kill during the write) is not a done task
printf '{"task": 0, "key": "md --cells 3' >cut.json.journal
"$S" sweep --plan md.plan --output cut.json 2>cerr && cmp -s cut.json j1.json && ok ||
  bad "a cut journal line: $(cat cerr)"

# the journal belongs to its plan, version and format: a task list killed
# after its first task (its file o_a.csv), then resumed with another plan,
# another version's header, no header, or an injected row
# (its md task long enough to be killed in; a fifth as long under a runner)
lt=1500; [ -n "${SQW_RUNNER:-}" ] && lt=300
lkey="md --cells 3 --time $lt --sample 3 --discard $((lt / 5))"
printf 'task o_a.csv = --format csv bagnold --gammadot 1\ntask = %s\n' "$lkey" >l1.plan
sed 's/o_a.csv/o_b.csv/' l1.plan >l2.plan
"$S" sweep --plan l1.plan --output l.json 2>/dev/null &
pid=$!
i=0
while [ "$i" -lt 1200 ] && [ "$(cat l.json.journal 2>/dev/null | wc -l)" -lt 2 ]; do sleep 0.1; i=$((i + 1)); done
kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
cp l.json.journal l.saved
[ ! -e l.json ] && [ "$(wc -l <l.saved)" -eq 2 ] && ok || bad "killed task list: journal $(wc -l <l.saved) lines"
# the output's name changed: another plan, refused (it was resumed, o_b.csv never written)
"$S" sweep --plan l2.plan --output l.json >/dev/null 2>lerr; rc=$?
# (the message names the field that differs with both values: it printed
# "written by sqwell 0.5.0 ...; this is 0.5.0" for equal versions)
pa=$(sed -n '1s/.*"plan": "\([0-9a-f]*\)".*/\1/p' l.saved)
[ "$rc" -eq 2 ] && grep -q "belongs to another sweep (plan \"$pa\" there, \"[0-9a-f]*\" here)" lerr &&
  ! grep -q "plan \"$pa\" there, \"$pa\" here" lerr && [ ! -e o_b.csv ] && [ ! -e l.json ] && ok ||
  bad "a changed task output resumed: exit $rc: $(cat lerr)"
cmp -s l.json.journal l.saved && ok || bad "a refused resume changed the journal"
# rows of another version: refused, naming it
sed '1s/"version": "[^"]*"/"version": "0.3.0"/' l.saved >l.json.journal
"$S" sweep --plan l1.plan --output l.json >/dev/null 2>lerr; rc=$?
[ "$rc" -eq 2 ] && grep -q "(version \"0.3.0\" there, \"$("$S" version --format json | sed -n 's/.*"version": "\([^"]*\)".*/\1/p')\" here)" lerr && ! grep -q "plan \"" lerr &&
  ok || bad "another version's journal: exit $rc: $(cat lerr)"
# a header-only journal (stopped before its first row): nothing done yet,
# resumed as such; an empty one (stopped before its header): started afresh
head -n 1 l.saved >l.json.journal
"$S" sweep --plan l1.plan --output l.json >/dev/null 2>lerr; rc=$?
[ "$rc" -eq 0 ] && grep -q "resuming: 0 of 2 tasks done in l.json.journal (nothing done yet)" lerr && [ -s l.json ] &&
  ok || bad "a header-only journal: exit $rc: $(cat lerr)"
rm -f l.json; : >l.json.journal
"$S" sweep --plan l1.plan --output l.json >/dev/null 2>lerr; rc=$?
[ "$rc" -eq 0 ] && grep -q "l.json.journal is empty (a sweep stopped before it wrote its header): starting afresh" lerr &&
  [ -s l.json ] && ok || bad "an empty journal: exit $rc: $(cat lerr)"
rm -f l.json
# 100000 bad lines: the first 3 and one line with the count (100000 lines of messages)
{ cat l.saved; awk 'BEGIN { for (i = 0; i < 100000; i++) print "junk" }'; } >l.json.journal
"$S" sweep --plan l1.plan --output l.json >/dev/null 2>lerr; rc=$?
[ "$rc" -eq 0 ] && [ "$(grep -c ': ignored: ' lerr)" -eq 3 ] && grep -q "l.json.journal: 100000 lines ignored in all (the first 3 above)" lerr &&
  [ "$(wc -l <lerr)" -le 6 ] && ok || bad "100000 bad journal lines: exit $rc, $(wc -l <lerr) lines: $(head -c 400 lerr)"
rm -f l.json
# no header (0.4.0's rows as they were): refused
tail -n +2 l.saved | sed 's/^[0-9a-f]* //' >l.json.journal
"$S" sweep --plan l1.plan --output l.json >/dev/null 2>lerr; rc=$?
[ "$rc" -eq 2 ] && grep -q "no header" lerr && ok || bad "a journal without header: exit $rc: $(cat lerr)"
# an injected row (no checksum, a made-up T) is ignored with a message, its task runs
{ cat l.saved; printf '{"task": 1, "key": "%s", "status": "ok", "exit": 0, "message": "", "T": 12345}\n' "$lkey"; } >l.json.journal
"$S" sweep --plan l1.plan --output l.json >/dev/null 2>lerr; rc=$?
[ "$rc" -eq 0 ] && grep -q "l.json.journal:3: ignored" lerr && grep -q "resuming: 1 of 2" lerr &&
  ! grep -q 12345 l.json && [ -s o_a.csv ] && ok || bad "an injected journal row: exit $rc: $(cat lerr)"
# the same row with the checksum of a genuine one: still ignored
sed -n 2p l.saved | cut -d' ' -f1 >sum
{ cat l.saved; printf '%s {"task": 1, "key": "%s", "status": "ok", "T": 12345}\n' "$(cat sum)" "$lkey"; } >l.json.journal
"$S" sweep --plan l1.plan --output l.json >/dev/null 2>lerr; rc=$?
[ "$rc" -eq 0 ] && grep -q "checksum" lerr && ! grep -q 12345 l.json && ok || bad "a row with a borrowed checksum: exit $rc: $(cat lerr)"

# tasks on threads of one process writing snapshots and frames into one
# folder at once: every temporary its own (they shared .sqw-PID-TAG.tmp)
printf 'task = md --cells 3 --time 12 --sample 1 --snapshot par1.xyz --snapshot-every 1 --ck par1.csv\ntask = md --cells 3 --time 12 --sample 1 --seed 2 --snapshot par2.xyz --snapshot-every 1 --ck par2.csv\n' >par.plan
"$S" sweep --plan par.plan --jobs 2 --output par.json 2>parerr; rc=$?
[ "$rc" -eq 0 ] && [ "$(grep -c '"status": "ok"' par.json)" -eq 2 ] && [ -s par1.xyz.000012 ] && [ -s par2.xyz.000012 ] &&
  ! ls .sqw-* >/dev/null 2>&1 && ok || bad "parallel snapshots in one folder: exit $rc: $(grep -o '"message": "[^"]*"' par.json | sort -u)"
# the frames F.NNNNNN of --snapshot F --snapshot-every are outputs too:
# no task file, --ck, plan, result or journal may be one of them
printf 'task fr8.000002 = --e 0.9 bagnold --gammadot 1\ntask = md --cells 2 --time 5 --snapshot fr8 --snapshot-every 1\n' >fr1.plan
expect_fail 2 "output 'fr8.000002' is a frame of task 1's --snapshot 'fr8'" sweep --plan fr1.plan
printf 'task = md --cells 2 --time 5 --snapshot fr7 --snapshot-every 1\ntask = md --cells 2 --time 5 --ck fr7.000001\n' >fr2.plan
expect_fail 2 "output 'fr7.000001' is a frame of task 0's --snapshot" sweep --plan fr2.plan
printf 'task = md --cells 2 --time 5 --snapshot frp --snapshot-every 1\n' >frp.000002
cp frp.000002 frp.keep
expect_fail 2 "the plan 'frp.000002' is a frame of task 0's --snapshot" sweep --plan frp.000002
cmp -s frp.000002 frp.keep && ok || bad "a plan that is a frame was overwritten"
printf 'task = md --cells 2 --time 5 --snapshot fro.json --snapshot-every 1\n' >fr4.plan
expect_fail 2 "the result 'fro.json.000003' is a frame of task 0's --snapshot" sweep --plan fr4.plan --output fro.json.000003
# two tasks writing one file under two names, or through md's own outputs
printf 'task ./same2.csv = bagnold --gammadot 1\ntask same2.csv = bagnold --gammadot 2\n' >a1
expect_fail 2 "written by two tasks" sweep --plan a1
printf 'command = md\ncells = 3\ntime = 10\nsnapshot = shared.xyz\nseed = 1, 2\n' >a2
expect_fail 2 "written by two tasks" sweep --plan a2
[ ! -e shared.xyz ] && ok || bad "a refused plan wrote shared.xyz"
printf 'task = md --cells 3 --time 10 --ck a3.out\n' >a3
expect_fail 2 "is the result" sweep --plan a3 --output a3.out
"$S" sweep --plan a3 >a3.out 2>a3.err; rc=$?
[ "$rc" -eq 2 ] && grep -q "standard output\|output document goes to" a3.err && ok || bad "a task's file as the sweep's stdout: exit $rc"
# the result's journal a link to the plan: the plan was truncated
cp theory.plan keep.plan; ln -s keep.plan jl.json.journal
expect_fail 2 "journal 'jl.json.journal' is the plan" sweep --plan keep.plan --output jl.json
cmp -s keep.plan theory.plan && ok || bad "the plan was overwritten through its journal link"
printf 'task a5.txt = bagnold --gammadot 1\n' >a5
"$S" sweep --plan a5 >a5.txt 2>a5.err; rc=$?
[ "$rc" -eq 2 ] && grep -q "a5.txt' is the standard output" a5.err && ok || bad "a task's whole file as the sweep's stdout: exit $rc"
# a task that fails on its file: its row carries md's message (it went to
# stderr); a folder that does not exist is refused before (below), so the
# write fails at a file size limit (6 blocks: the row fits, the snapshot not)
printf 'task = md --cells 3 --time 10 --sample 1 --snapshot a4.xyz\n' >a4
(ulimit -f 6 && "$S" sweep --plan a4 >a4.json 2>/dev/null); rc=$?
[ "$rc" -eq 3 ] && grep -q '"message": "--snapshot: error writing .a4.xyz. (File too large)' a4.json && ok ||
  bad "a failed md task's message: exit $rc: $(grep -o '"message": "[^"]*"' a4.json)"

# a task that fails when it runs is a row, the others go on, exit 3
cat >fail.plan <<'P'
command = steady
T = 0.001, 1
P
"$S" sweep --plan fail.plan >f.json 2>ferr; rc=$?
[ "$rc" -eq 3 ] && grep -q '"failed": 1' f.json && [ "$(grep -c '"status": "ok"' f.json)" -eq 1 ] && ok ||
  bad "failing task: exit $rc: $(cat ferr)"
grep '"task": 0,' f.json | grep -q 'no steady state' && ok || bad "the failed row says why"

# plans refused before anything runs, naming the line or the task
printf 'e = 0.9\n' >p1; expect_fail 2 "no 'command" sweep --plan p1
printf 'command = md\nbogus line\n' >p2; expect_fail 2 "p2:2" sweep --plan p2
printf 'command = md\ne = 0.9\ne = 0.8\n' >p3; expect_fail 2 "e given twice" sweep --plan p3
printf 'command = md\ngammadot = 0.1, -1\n' >p4; expect_fail 2 "task 1 (md --gammadot -1)" sweep --plan p4
grep -q -- "--gammadot = -1 is out of range" "$tmp/err" && ok || bad "p4: the option's message"
printf 'command = md\nfoo = 1\n' >p5; expect_fail 2 "unknown option --foo" sweep --plan p5
printf 'command = sweep\n' >p6; expect_fail 2 "cannot be swept" sweep --plan p6
printf 'command = md\nseed = 5..1\n' >p7; expect_fail 2 "a..b" sweep --plan p7
printf 'command = md\ncells = 3\nseed = 1..1000\ngammadot = 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 2\ne = 0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1, 0.99\nlambda = 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9, 2\n' >p8
expect_fail 2 "more than 100000 tasks" sweep --plan p8
expect_fail 2 "plan" sweep --plan /nonexistent/plan
expect_fail 2 "jobs" sweep --plan md.plan --jobs 0
# CSV: one table, a list column, tasks then points
"$S" --format csv sweep --plan theory.plan >t.csv
[ "$(head -n 1 t.csv | cut -d, -f1)" = list ] && [ "$(grep -c '^tasks,' t.csv)" -eq 4 ] &&
  [ "$(grep -c '^points,' t.csv)" -eq 4 ] && ok || bad "CSV layout: $(head -n 2 t.csv)"

# explicit tasks: any command lines, a task's whole document into its file
cat >list.plan <<'P'
task md_s1.csv = --format csv md --cells 3 --time 20 --sample 2 --seed 1
task md_s2.csv = --format csv md --cells 3 --time 20 --sample 2 --seed 2
task = --e 0.9 bagnold --gammadot 1
P
"$S" sweep --plan list.plan --jobs 2 >list.json 2>lerr; rc=$?
[ "$rc" -eq 0 ] && ok || bad "task list: exit $rc: $(cat lerr)"
"$S" --format csv md --cells 3 --time 20 --sample 2 --seed 2 >alone.csv
cmp -s md_s2.csv alone.csv && [ ! -e md_s2.csv.part ] && ok || bad "a task's file is not what md alone prints"
grep '"task": 1,' list.json | grep -q '"output": "md_s2.csv"' && ok || bad "the row names its output"
"$S" --e 0.9 bagnold --gammadot 1 --format json >b.json
[ "$(field list.json 2 T)" = "$(first b.json T)" ] && ok || bad "the bagnold task's T"
# the two md tasks differ only in the seed: one point of 2 seeds
grep -A 3 '"points"' list.json | grep '"command": "md"' | grep -q '"seeds": 2' && ok || bad "seed point of a task list"
printf 'command = md\ntask = bagnold\n' >p9; expect_fail 2 "not both" sweep --plan p9
printf 'task = summary\n' >p10; expect_fail 2 "cannot be swept" sweep --plan p10

# refused before anything runs: what a hostile user tried (a device as the
# result, a range at the ends of long long, a run listed twice, two tasks
# writing one file, options that would be ignored, the plan as its result)
mkdir outdir
expect_fail 2 "not a regular file" sweep --plan theory.plan --output outdir
[ ! -e outdir.journal ] && ok || bad "a refused output left a journal"
expect_fail 2 "is the plan" sweep --plan theory.plan --output theory.plan
# a task's --checkpoint is one of its outputs: as the plan it overwrote it
printf 'task t1 = md --cells 2 --time 5 --checkpoint ckp.plan\n' >ckp.plan
cp ckp.plan ckp.orig
expect_fail 2 "output 'ckp.plan' is the plan" sweep --plan ckp.plan --output ckp.json
cmp -s ckp.plan ckp.orig && ok || bad "a refused --checkpoint changed the plan"
# outputs named like the sweep's own files (a temporary .sqw-PID-H-TAG.tmp,
# a checkpoint OUTPUT.task-N.ck) were deleted after "ok" rows
printf 'task .sqw-1-task-1.tmp = --format json md --cells 2 --time 5\ntask t1 = --format csv md --cells 2 --time 5 --seed 2\n' >own1.plan
expect_fail 2 "output '.sqw-1-task-1.tmp' is a name the sweep writes itself" sweep --plan own1.plan --output own1.json
printf 'task own2.json.task-1.ck = --format json md --cells 2 --time 5\ntask t2 = md --cells 2 --time 5 --seed 3\n' >own2.plan
expect_fail 2 "output 'own2.json.task-1.ck' is a name the sweep writes itself" sweep --plan own2.plan --output own2.json --checkpoint-every 1
# a plan's name reaches the terminal quoted, never as a control sequence
"$S" sweep --plan "$(printf '\033[31mnoplan')" >/dev/null 2>esc.err
grep -q 'x1b\[31mnoplan' esc.err && ! grep -q "$(printf '\033')" esc.err && ok || bad "an escape in the plan's name: $(od -c esc.err | head -2)"
# a plan that is a FIFO is refused at once (the open waited forever)
mkfifo fifo.plan
timeout 60 "$S" sweep --plan fifo.plan >/dev/null 2>fifo.err; rc=$?
[ "$rc" -eq 2 ] && grep -q "not a regular file" fifo.err && ok || bad "a FIFO plan: exit $rc $(cat fifo.err)"
printf 'command = bagnold\ngammadot = 1\nseed = 9223372036854775806..9223372036854775807\n' >r1
"$S" sweep --plan r1 >/dev/null 2>r1.err; rc=$?
[ "$rc" -eq 2 ] && grep -q "seed" r1.err && ok || bad "a range at LLONG_MAX: exit $rc $(cat r1.err)"
printf 'command = md\nseed = -9223372036854775808..-9223372036854775807\n' >r2
expect_fail 2 "seed" sweep --plan r2
printf 'command = md\ncells = 3\nseed = 1, 1\n' >d1; expect_fail 2 "are one task" sweep --plan d1
# one value spelled twice is one task too (0.9 and 0.90, 1e-1 and 0.1, the
# options in another order): each was run twice and counted as two seeds
printf 'command = bagnold\ne = 0.9, 0.90\ngammadot = 1\n' >d1b
expect_fail 2 "tasks 0 'bagnold --e 0.9 --gammadot 1' and 1 'bagnold --e 0.90 --gammadot 1' are one task" sweep --plan d1b
printf 'command = bagnold\ngammadot = 1e-1, 0.1\n' >d1c; expect_fail 2 "are one task" sweep --plan d1c
printf 'task = bagnold --gammadot 1 --e 0.9\ntask = --e 0.90 bagnold --gammadot=1.0\n' >d1d
expect_fail 2 "are one task" sweep --plan d1d
printf 'command = bagnold\ngammadot = 0.1, 0.10000000000000001, 0.2\n' >d1e; expect_fail 2 "are one task" sweep --plan d1e
printf 'command = bagnold\ngammadot = 0.1, 0.1000000000000001\n' >d1f
"$S" sweep --plan d1f >/dev/null 2>&1 && ok || bad "two values a double tells apart were one task"
# a command that computes nothing is no task ('task = version' was run and averaged)
printf 'task = version\n' >d1g; expect_fail 2 "cannot be swept" sweep --plan d1g
printf 'task same.csv = md --cells 3 --time 8 --seed 1\ntask same.csv = md --cells 3 --time 8 --seed 2\n' >d2
expect_fail 2 "written by two tasks" sweep --plan d2
printf 'task outdir = md --cells 3 --time 8\n' >d3; expect_fail 2 "not a regular file" sweep --plan d3
expect_fail 2 "ignored" --e 0.5 sweep --plan theory.plan
expect_fail 2 "ignored" --lambda 1.2 --format csv sweep --plan theory.plan
printf 'task = --help\n' >d4; expect_fail 2 "cannot be swept" sweep --plan d4
printf 'task = --e 0.9\n' >d5; expect_fail 2 "cannot be swept" sweep --plan d5
# seed ensembles of one point that share a seed (seeds 1-2 and 2-3) were
# one point of "2 independent seeds"; disjoint ones (1-2, 3-4) are fine
printf 'task = md --cells 2 --time 10 --seeds 2 --seed 1\ntask = md --cells 2 --time 10 --seeds 2 --seed 2\n' >ov1
expect_fail 2 "ov1: tasks 0 and 1 both run seed 2 (--seed S --seeds M runs S, ..., S+M-1)" sweep --plan ov1
printf 'command = md\ncells = 2\ntime = 10\nseeds = 3\nseed = 1, 3\n' >ov2
expect_fail 2 "ov2: tasks 0 and 1 both run seed 3" sweep --plan ov2
printf 'task = md --cells 2 --time 10 --seeds 2 --seed 1\ntask = md --cells 2 --time 10 --seeds 2 --seed 3\ntask = md --cells 2 --time 10 --seeds 2 --seed 2 --gammadot 0.2\n' >ov3
"$S" sweep --plan ov3 >ov3.json 2>err && grep -q '"seeds": 2' ov3.json && ok || bad "disjoint seed ensembles refused: $(cat err)"
# a stray word is named by the command's own parse (it was "cannot be swept")
printf 'task = bagnold --gammadot 0.1 extra\n' >d6
expect_fail 2 "d6: task 0 (bagnold --gammadot 0.1 extra): unexpected argument 'extra' after command bagnold" sweep --plan d6
printf 'task = version extra\n' >d7; expect_fail 2 "unexpected argument 'extra' after command version" sweep --plan d7

# a result stdout cannot take: exit 3 with the reason (a large one failed
# in the document's write and exited 3 without a word; a small one only at
# the final flush, which said it)
awk 'BEGIN { printf "command = bagnold\ngammadot = "; for (i = 0; i < 100; i++) printf "%s%.3f", i ? ", " : "", 0.1 + 0.001 * i; print "" }' >full.plan
"$S" sweep --plan full.plan >/dev/full 2>err; rc=$?
[ "$rc" -eq 3 ] && grep -q "^sqwell: cannot write the output (No space left on device)" err && ok ||
  bad "sweep >/dev/full: exit $rc: $(cat err)"
"$S" sweep --plan full.plan 2>err >&-; rc=$?
[ "$rc" -eq 3 ] && grep -q "^sqwell: cannot write the output (Bad file descriptor)" err && ok ||
  bad "sweep with stdout closed: exit $rc: $(cat err)"
# an output in a folder that does not exist: refused before anything runs
# (the task ran, and failed only at its output; md alone refuses it at once)
printf 'task = --e 0.9 bagnold --gammadot 2\ntask nodir/a.json = bagnold --gammadot 0.1\n' >nd1
expect_fail 2 "nd1: task 1: output 'nodir/a.json': cannot write there (No such file or directory)" sweep --plan nd1 --output nd1.json
printf 'task a.json = md --cells 2 --time 10 --snapshot nodir/s.xyz\n' >nd2
expect_fail 2 "nd2: task 0: output 'nodir/s.xyz': cannot write there" sweep --plan nd2
[ ! -e nd1.json ] && [ ! -e a.json ] && ! ls -A | grep -q '^\.sqw-' && ok || bad "a refused plan left files: $(ls -A)"
# names the folder cannot take are refused before anything runs (they
# failed at the rename, after the task or the whole sweep): a task's output,
# the result's journal FILE.journal and an md task's FILE.task-N.ck
n253=$(printf '%0253d' 0); n247=$(printf '%0247d' 0); n249=$(printf '%0249d' 0)
printf 'task = --e 0.9 bagnold --gammadot 2\ntask %s.csv = --e 0.9 bagnold --gammadot 1\n' "$n253" >nl1
expect_fail 2 "task 1: output" sweep --plan nl1 --output nl1.json
[ ! -e nl1.json ] && [ ! -e "$n253.csv" ] && ok || bad "a refused plan left outputs"
printf 'task = --e 0.9 bagnold --gammadot 1\n' >nl2
expect_fail 2 "its journal FILE.journal would have a name of 257 bytes" sweep --plan nl2 --output "$n249"
[ ! -e "$n249" ] && ok || bad "a refused --output was written"
printf 'task = md --cells 2 --time 8 --sample 1 --discard 2\n' >nl3
expect_fail 2 "FILE.task-N.ck would have a name of 257 bytes" sweep --plan nl3 --output "$n247" --checkpoint-every 1
# the same name with no checkpointed md task, and one byte shorter with it: run
"$S" sweep --plan nl2 --output "$n247" --checkpoint-every 1 2>err && [ -s "$n247" ] && ok ||
  bad "a 247-byte --output with no md task was refused: $(cat err)"
n245=$(printf '%0245d' 0)
"$S" sweep --plan nl3 --output "$n245" --checkpoint-every 1 2>err && [ -s "$n245" ] && ok ||
  bad "a 245-byte --output with FILE.task-0.ck of 255 bytes was refused: $(cat err)"

if [ -n "$MPI_BIN" ]; then
  for np in 2 3; do
    mpirun --allow-run-as-root --oversubscribe -n "$np" "$MPI_BIN" sweep --plan md.plan --output m$np.json 2>merr; rc=$?
    [ "$rc" -eq 0 ] && cmp -s m$np.json j1.json && ok || bad "mpirun -n $np: exit $rc or rows differ: $(cat merr)"
  done
  mpirun --allow-run-as-root --oversubscribe -n 2 "$MPI_BIN" sweep --plan fail.plan --output mf.json 2>/dev/null; rc=$?
  [ "$rc" -eq 3 ] && grep -q '"failed": 1' mf.json && ok || bad "mpirun failing task: exit $rc"
  # killed under MPI, resumed by the threaded driver: the same bytes
  mpirun --allow-run-as-root --oversubscribe -n 3 "$MPI_BIN" sweep --plan md.plan --output mk.json 2>/dev/null &
  pid=$!
  i=0
  while [ "$i" -lt 1200 ] && [ "$(cat mk.json.journal 2>/dev/null | wc -l)" -lt 3 ]; do sleep 0.1; i=$((i + 1)); done
  kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
  pkill -9 -f "sweep --plan md.plan --output mk.json" 2>/dev/null
  "$S" sweep --plan md.plan --output mk.json 2>/dev/null && cmp -s mk.json j1.json && ok ||
    bad "MPI kill and threaded resume differ"
fi
summary
