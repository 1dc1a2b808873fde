#!/bin/sh
# t0150-output-set.sh - the output folder holds exactly the earlier set or
# exactly the new one, whatever happens to the command writing it: kills at
# points of the commit (strace fault injection) and at random times, two
# ships written into one folder at once, a held lock with and without
# --no-wait, a file-size limit, -o naming a file, failed runs that must
# create nothing, the symbolic-link fallback killed at each of its renames,
# files written into the folder during a commit, modes, and a folder an
# earlier release wrote (docs/output.md).
#
# "One complete set" is checked byte for byte: every file's SHA-256 under
# the folder against a reference folder that the same command wrote without
# interruption (renders are deterministic under SOURCE_DATE_EPOCH).  The
# sanitizer build runs 6 of the 20 kill points: the commit's code is the
# same, and each killed run costs a whole simulation.
. "$(dirname "$0")/lib.sh"

SOURCE_DATE_EPOCH=1700000000
export SOURCE_DATE_EPOCH
A=samples/abs-vlcc.yaml
B=tests/ships/product-tanker.yaml
# run's status for each: the product tanker fails a mandatory criterion (1)
stA=0
stB=1

# LeakSanitizer cannot run under ptrace: the sanitizer build's leak check
# is off for the traced runs (the untraced ones keep it)
traced() {
	ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" strace "$@"
}
snap() { # the folder $1 as "sha256  ./file" lines, sorted
	(cd "$1" && find . \( -type f -o -type l \) -print0 | LC_ALL=C sort -z |
		xargs -0 sha256sum)
}
leftovers() { # hidden entries of the folder $1/$2 beside it
	ls -A "$1" | grep "^\.$2\.wh-"
}

# the references: each ship's set, with a file of the user's beside it
for s in A B; do
	mkdir -p "$tmp/ref$s/D"
	echo "the user's notes" >"$tmp/ref$s/D/notes.txt"
	eval ship=\$$s st=\$st$s
	t0=$(date +%s)
	status_is "reference run of ship $s" "$st" "$bin" run "$ship" -q -o "$tmp/ref$s/D"
	snap "$tmp/ref$s/D" >"$tmp/snap$s"
	took=$(($(date +%s) - t0)) # the last: ship B's, for the meeting below
done
check "the two references differ" sh -c "! cmp -s '$tmp/snapA' '$tmp/snapB'"
check "a reference keeps the user's file" test -s "$tmp/refA/D/notes.txt"
check "a reference has its manifest" grep -qx 'results	results.json' "$tmp/refA/D/.wheelhouse-set"
check "the manifest leaves out the user's file" sh -c "! grep -q notes.txt '$tmp/refA/D/.wheelhouse-set'"
check "nothing is left beside a reference" sh -c "[ -z \"\$(leftovers '$tmp/refA' D)\" ]"

state() { # which complete set the folder $1 holds: A, B, or "mixed"
	snap "$1" >"$tmp/now"
	if cmp -s "$tmp/now" "$tmp/snapA"; then echo A
	elif cmp -s "$tmp/now" "$tmp/snapB"; then echo B
	else echo mixed; fi
}

# ---- kills ------------------------------------------------------------------
if ! strace -f -o /dev/null true 2>/dev/null; then
	echo "# skip: strace cannot trace here; no kill, lock or fault tests"
else
	mkdir "$tmp/k"
	cp -a "$tmp/refA/D" "$tmp/k/D"
	# how many fsync and unlinkat calls a whole run of each ship makes into
	# the other's set: "last" kills at the sync of the folder after the swap
	# (the new set is in place, the old one not yet removed)
	for s in A B; do
		if [ $s = A ]; then o=B; else o=A; fi
		cp -a "$tmp/ref$o/D" "$tmp/k/count"
		eval ship=\$$s
		traced -f -o "$tmp/trace" -e trace=fsync,unlinkat "$bin" run "$ship" -q \
			-o "$tmp/k/count" >/dev/null 2>&1
		eval "f$s=$(grep -c 'fsync(' "$tmp/trace")"
		eval "u$s=$(grep -c 'unlinkat(' "$tmp/trace")"
		rm -rf "$tmp/k/count"
	done
	points="fsync:1 fsync:3 fsync:8 fsync:15 fsync:last fsync:last-1 fsync:last-2
		fsync:last-3 unlinkat:last-1 unlinkat:last-5 mkdirat:1 mkdirat:2 linkat:1
		renameat2:1 unlinkat:last unlinkat:last-2 flock:1 mkdirat:3 random random"
	case "$bin" in
	*/asan/*) points="fsync:3 fsync:last linkat:1 renameat2:1 unlinkat:last-1 random" ;;
	esac
	mixed=0 old=0 new=0 i=0 missed=0
	for p in $points; do
		i=$((i + 1))
		was=$(state "$tmp/k/D")
		if [ "$was" = A ]; then ship=$B f=$fB u=$uB; else ship=$A f=$fA u=$uA; fi
		if [ "$p" = random ]; then
			"$bin" run "$ship" -q -o "$tmp/k/D" >/dev/null 2>&1 &
			pid=$!
			sleep "$(awk "BEGIN { srand($i); printf \"%.2f\", 0.5 + 3 * rand() }")"
			kill -9 "$pid" 2>/dev/null
			wait "$pid" 2>/dev/null
		else
			sc=${p%:*}
			when=${p#*:}
			case "$when" in
			last*) [ "$sc" = fsync ] && calls=$f || calls=$u
				when=$((calls ${when#last})) ;;
			esac
			traced -f -o /dev/null -e trace="$sc" -e inject="$sc:signal=KILL:when=$when" \
				"$bin" run "$ship" -q -o "$tmp/k/D" >/dev/null 2>&1
			st=$?
			# killed (137), not run to its end: the point was reached
			[ $st -eq 137 ] || { missed=$((missed + 1)); echo "# $p: status $st"; }
		fi
		now=$(state "$tmp/k/D")
		case "$now" in
		"$was") old=$((old + 1)) ;;
		mixed) mixed=$((mixed + 1)); echo "# kill at $p left a mixed set" ;;
		*) new=$((new + 1)) ;;
		esac
	done
	check "no kill left a mixed or incomplete set ($i kills)" test "$mixed" -eq 0
	check "some kills left the earlier set ($old)" test "$old" -gt 0
	check "some kills left the new set ($new)" test "$new" -gt 0
	check "every injected kill struck ($missed missed)" test "$missed" -eq 0
	was=$(state "$tmp/k/D")
	if [ "$was" = A ]; then ship=$B goal=B; else ship=$A goal=A; fi
	eval st=\$st$goal
	status_is "the next run after the kills" "$st" "$bin" run "$ship" -q -o "$tmp/k/D"
	check "it leaves its complete set" test "$(state "$tmp/k/D")" = "$goal"
	check "and no temporary, staging folder or lock beside it" \
		sh -c "[ -z \"\$(leftovers '$tmp/k' D)\" ]"

	# an error at the swap changes nothing and leaves nothing
	cp -a "$tmp/refA/D" "$tmp/k/E"
	traced -f -o /dev/null -e trace=renameat2 -e inject=renameat2:error=EIO \
		"$bin" run "$B" -q -o "$tmp/k/E" >"$tmp/out" 2>"$tmp/err"
	check "an I/O error at the swap exits 74" test $? -eq 74
	check "it says what it could not replace" grep -q "cannot replace '$tmp/k/E': Input/output error (nothing was changed)" "$tmp/err"
	check "the earlier set is intact" test "$(state "$tmp/k/E")" = A
	check "nothing is left beside it" sh -c "[ -z \"\$(leftovers '$tmp/k' E)\" ]"

	# a file system without RENAME_EXCHANGE: the link fallback, same result
	traced -f -o /dev/null -e trace=renameat2 -e inject=renameat2:error=EINVAL \
		"$bin" run "$B" -q -o "$tmp/k/E" >/dev/null 2>&1
	check "without RENAME_EXCHANGE the run still succeeds" test $? -eq $stB
	check "the folder is then a link to a generation" sh -c "readlink '$tmp/k/E' | grep -q '^\.E\.wh-gen-'"
	check "holding the new set" test "$(state "$tmp/k/E")" = B

	# a file system refusing O_CREAT beyond a size: a full disk
	cp -a "$tmp/refB/D" "$tmp/k/F"
	(ulimit -f 200 && exec "$bin" run "$A" -q -o "$tmp/k/F") >/dev/null 2>"$tmp/err"
	check "a full disk exits 73" test $? -eq 73
	check "it names the file it could not write" grep -q "cannot write '$tmp/k/F/.*': File too large" "$tmp/err"
	check "the earlier set is intact after a full disk" test "$(state "$tmp/k/F")" = B
	check "nothing is left beside it after a full disk" sh -c "[ -z \"\$(leftovers '$tmp/k' F)\" ]"
	(ulimit -f 200 && exec "$bin" run "$A" -q -o "$tmp/k/new/1/2/3/4/5/6/7/8/9/10/G") >/dev/null 2>&1
	check "a full disk creates no folder, however deep" test ! -e "$tmp/k/new"

	# the link path, killed at each of its three renames (the stage to its
	# generation; DIR aside, the one moment DIR is absent; the link onto
	# DIR): the next commit, even a failing one, finds one complete set
	for w in 1 2 3; do
		rm -rf "$tmp/k/L" "$tmp/k"/.L.wh-*
		cp -a "$tmp/refA/D" "$tmp/k/L"
		WHEELHOUSE_NO_EXCHANGE=1 traced -f -o /dev/null -e trace=renameat \
			-e inject="renameat:signal=KILL:when=$w" "$bin" run "$B" -q -o "$tmp/k/L" >/dev/null 2>&1
		check "the link path killed at rename $w" test $? -eq 137
		(ulimit -f 1 && exec "$bin" simulate "$A" -q -o "$tmp/k/L") >/dev/null 2>&1
		check "after it, a failing commit exits 73" test $? -eq 73
		l=$(state "$tmp/k/L")
		check "and leaves one complete set ($l)" sh -c "[ '$l' = A ] || [ '$l' = B ]"
		"$bin" run "$A" -q -o "$tmp/k/L" >/dev/null 2>&1
		check "then a run leaves its set" test "$(state "$tmp/k/L")" = A
		check "and nothing beside it" sh -c "[ -z \"\$(leftovers '$tmp/k' L)\" ]"
	done

	# what others write into DIR while the set is being built is kept, and
	# DIR's own mode, its folders' modes and a FIFO of the user's survive
	rm -rf "$tmp/k/W"
	cp -a "$tmp/refA/D" "$tmp/k/W"
	chmod 2750 "$tmp/k/W"
	mkdir "$tmp/k/W/private"
	chmod 700 "$tmp/k/W/private"
	pmode=$(stat -c %a "$tmp/k/W/private") # 2700: setgid comes from W
	mkfifo "$tmp/k/W/fifo"
	traced -f -o /dev/null -e trace=renameat2 -e inject=renameat2:delay_enter=3000000 \
		"$bin" simulate "$A" -q -o "$tmp/k/W" >/dev/null 2>&1 &
	w=$!
	j=0
	while [ ! -s "$tmp/k/.W.wh-lock" ] && [ $j -lt 600 ]; do sleep 0.1; j=$((j + 1)); done
	sleep 1 # inside the delayed swap
	echo "the surveyor's" >"$tmp/k/W/survey.txt"
	mkdir "$tmp/k/W/mine" && echo y >"$tmp/k/W/mine/y"
	wait $w
	check "a file written during the commit is kept" test -s "$tmp/k/W/survey.txt"
	check "and a folder written during it" test -s "$tmp/k/W/mine/y"
	check "the user's file before it too" test -s "$tmp/k/W/notes.txt"
	check "the folder keeps its mode" test "$(stat -c %a "$tmp/k/W")" = 2750
	check "a folder of the user's keeps its mode" test "$(stat -c %a "$tmp/k/W/private")" = "$pmode"
	check "a FIFO of the user's is kept" test -p "$tmp/k/W/fifo"
	check "the earlier run's poster went with its results" test ! -e "$tmp/k/W/poster.png"

	# a held lock: --no-wait fails naming the holder; without it, a wait
	mkdir "$tmp/l"
	cp -a "$tmp/refA/D" "$tmp/l/D"
	traced -f -o /dev/null -e trace=renameat2 -e inject=renameat2:delay_enter=10000000 \
		"$bin" run "$B" -q -o "$tmp/l/D" >/dev/null 2>&1 &
	holder=$!
	j=0
	while [ ! -s "$tmp/l/.D.wh-lock" ] && [ $j -lt 600 ]; do sleep 0.1; j=$((j + 1)); done
	lockpid=$(cat "$tmp/l/.D.wh-lock" 2>/dev/null)
	status_is "--no-wait against a held lock exits 73" 73 \
		"$bin" poster "$A" -r "$tmp/refA/D/results.json" --format pdf -q --no-wait -o "$tmp/l/D"
	check "naming the holder's pid" grep -q "'$tmp/l/D' is being written by another wheelhouse (pid ${lockpid:-none})" "$tmp/err"
	check "the holder's pid is a wheelhouse" sh -c "grep -q wheelhouse /proc/${lockpid:-none}/cmdline"
	status_is "without --no-wait it waits" 0 \
		"$bin" poster "$B" -r "$tmp/refB/D/results.json" --format pdf -q -o "$tmp/l/D"
	check "and says whom it waits for" grep -q "waiting for pid ${lockpid:-none}, which is writing into" "$tmp/err"
	wait "$holder"
	check "the holder succeeded" test $? -eq $stB
	# the waiter's poster (PDF only) over the holder's set: the rest is the
	# holder's, and the poster's PNG, of the same document, is gone
	snap "$tmp/l/D" | grep -v -e ' ./poster.pdf$' -e ' ./.wheelhouse-set$' >"$tmp/l1"
	grep -v -e ' ./poster.p[dn][fg]$' -e ' ./.wheelhouse-set$' "$tmp/snapB" >"$tmp/l2"
	check "the waiter's poster is drawn over the holder's set" cmp -s "$tmp/l1" "$tmp/l2"
	check "the waiter's poster is there" test -s "$tmp/l/D/poster.pdf"
	check "nothing is left beside it after the wait" sh -c "[ -z \"\$(leftovers '$tmp/l' D)\" ]"
fi

# ---- two ships at once --------------------------------------------------------
mkdir "$tmp/c"
cp -a "$tmp/refA/D" "$tmp/c/D"
"$bin" run "$A" -q -o "$tmp/c/D" >/dev/null 2>"$tmp/c/e1" &
p1=$!
"$bin" run "$B" -q -o "$tmp/c/D" >/dev/null 2>"$tmp/c/e2" &
p2=$!
wait $p1
s1=$?
wait $p2
s2=$?
check "two runs into one folder both succeed" test "$s1$s2" = "$stA$stB"
c=$(state "$tmp/c/D")
check "the folder holds one complete set ($c)" sh -c "[ '$c' = A ] || [ '$c' = B ]"
check "and nothing beside it" sh -c "[ -z \"\$(leftovers '$tmp/c' D)\" ]"
if strace -f -o /dev/null true 2>/dev/null; then
	# the first holds the lock at its swap for twice as long as a whole run
	# of the second takes here, so that the second meets it there
	traced -f -o /dev/null -e trace=renameat2 \
		-e inject=renameat2:delay_enter=$(((2 * took + 3) * 1000000)) \
		"$bin" run "$A" -q -o "$tmp/c/D" >/dev/null 2>"$tmp/c/e1" &
	p1=$!
	j=0
	while [ ! -s "$tmp/c/.D.wh-lock" ] && [ $j -lt 600 ]; do sleep 0.1; j=$((j + 1)); done
	"$bin" run "$B" -q -o "$tmp/c/D" >/dev/null 2>"$tmp/c/e2"
	s2=$?
	wait $p1
	s1=$?
	check "two runs that meet in the commit both succeed" test "$s1$s2" = "$stA$stB"
	check "the second waited for the first" grep -q "waiting for pid" "$tmp/c/e2"
	check "the folder holds the second's complete set" test "$(state "$tmp/c/D")" = B
fi

# ---- a folder an earlier release wrote (no manifest) --------------------------
cp -a "$tmp/refA/D" "$tmp/c/old"
rm "$tmp/c/old/.wheelhouse-set"
"$bin" run "$B" -q -o "$tmp/c/old" >/dev/null 2>&1
check "new results replace an earlier release's files too" test "$(state "$tmp/c/old")" = B

# ---- what must fail and create nothing ------------------------------------------
: >"$tmp/afile"
status_is "-o naming a file exits 73" 73 "$bin" simulate "$A" -q -o "$tmp/afile"
check "saying it is not a folder" grep -q "cannot write into '$tmp/afile': it exists and is not a folder" "$tmp/err"
check "the file is untouched" test ! -s "$tmp/afile"
status_is "-o below a file exits 73" 73 "$bin" simulate "$A" -q -o "$tmp/afile/sub"
sed 's/^  lpp: 349.8 m/  lpp: -349.8 m/' "$A" >"$tmp/bad.yaml"
status_is "a bad vessel file exits 65" 65 "$bin" run "$tmp/bad.yaml" -q -o "$tmp/none/deep/D"
check "and creates no folder" test ! -e "$tmp/none"
sed 's/^      Nr: .*/      Nr:        0.9/' "$A" >"$tmp/div.yaml"
status_is "a diverging model exits 70" 70 "$bin" run "$tmp/div.yaml" -q -o "$tmp/none/D"
check "and creates no folder either" test ! -e "$tmp/none"
mkdir "$tmp/here"
status_is "-o . (the working directory) exits 64" 64 sh -c "cd '$tmp/here' && exec '$(pwd)/$bin' simulate '$(pwd)/$A' -q -o ."
check "saying why" grep -q "it holds the working directory" "$tmp/err"
check "and writes nothing there" test -z "$(ls -A "$tmp/here")"
if [ "$(id -u)" -ne 0 ]; then
	mkdir "$tmp/ro"
	chmod 555 "$tmp/ro"
	status_is "a folder that cannot be written exits 73" 73 "$bin" simulate "$A" -q -o "$tmp/ro/D"
	check "saying so" grep -q "Permission denied" "$tmp/err"
	chmod 755 "$tmp/ro"
fi

# ---- the link fallback, forced ----------------------------------------------------
mkdir "$tmp/f"
cp -a "$tmp/refB/D" "$tmp/f/D"
WHEELHOUSE_NO_EXCHANGE=1 "$bin" run "$A" -q -o "$tmp/f/D" >/dev/null 2>&1
check "the fallback turns a folder into a generation link" test -L "$tmp/f/D"
check "holding the new set" test "$(state "$tmp/f/D")" = A
check "with only its generation beside it" test "$(leftovers "$tmp/f" D | grep -c .)" -eq 1
WHEELHOUSE_NO_EXCHANGE=1 "$bin" run "$B" -q -o "$tmp/f/D" >/dev/null 2>&1
check "a second fallback commit switches the link" test "$(state "$tmp/f/D")" = B
check "and removes the earlier generation" test "$(leftovers "$tmp/f" D | grep -c .)" -eq 1
"$bin" run "$A" -q -o "$tmp/f/D" >/dev/null 2>&1
check "an exchange makes the link a folder again" sh -c "[ -d '$tmp/f/D' ] && [ ! -L '$tmp/f/D' ]"
check "holding its set" test "$(state "$tmp/f/D")" = A
check "and no generation is left" sh -c "[ -z \"\$(leftovers '$tmp/f' D)\" ]"

t_done
