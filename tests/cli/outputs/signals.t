# A long run killed by SIGINT, SIGTERM or SIGHUP at a random point (issue
# 18 item 7): it ends by that signal (or 128 + n), leaves no temporary, and
# the previous good output is untouched.  Stages (a long sweep, and a stage
# reading from a slow pipe) and seat-pipeline (SIGHUP, SIGPIPE; its
# SIGINT/SIGTERM path is its own).  `env --default-signal` undoes the SIG_IGN a
# non-interactive shell gives background jobs for SIGINT.
fail() { echo "FAIL: $*"; exit 1; }
no_tmp() { ! ls -a | grep -q '\.tmp\.' || fail "$1: a temporary left: $(ls -a | grep '\.tmp\.')"; }
env --default-signal=INT true 2>/dev/null || { echo "env --default-signal missing"; exit 77; }
n=$(od -An -N2 -tu2 /dev/urandom | tr -d ' ')
pause() { # a random point between 0.2 and 1.0 s
    n=$(( (n * 1103 + 12345) % 65536 ))
    sleep "0.$(( 2 + n % 9 ))"
}
wait_tmp() { # until the run holds its temporary (up to 10 s), then a random pause
    i=0
    until ls -a | grep -q "$1"; do
        i=$((i + 1)); [ $i -le 100 ] || fail "no temporary $1 while running"
        sleep 0.1
    done
    pause
}
check_ended() { # what pid status sig
    [ "$3" -eq $((128 + $4)) ] || fail "$1: status $3, want $((128 + $4))"
    cmp -s out.csv good.csv || fail "$1: the previous out.csv changed"
    no_tmp "$1"
}
echo 'previous good output' > good.csv
for pair in INT:2 TERM:15 HUP:1; do
    sig=${pair%:*} num=${pair#*:}
    cp good.csv out.csv
    env --default-signal=INT seat-segment --recline 90:180:0.0001 -o out.csv & pid=$!
    wait_tmp '\.out\.csv\.tmp\.'
    kill -$sig $pid; wait $pid; st=$?
    check_ended "segment $sig" $pid $st $num

    # A stage waiting on a slow producer.
    rm -f slow; mkfifo slow
    { seat-segment --recline 100:120:10; sleep 30; } > slow & producer=$!
    env --default-signal=INT seat-forces -o out.csv < slow & pid=$!
    wait_tmp '\.out\.csv\.tmp\.'
    kill -$sig $pid; wait $pid; st=$?
    kill $producer 2>/dev/null; wait $producer 2>/dev/null
    check_ended "forces $sig" $pid $st $num
done

# seat-pipeline: SIGHUP and SIGPIPE during a sweep into an archive.
cp good.csv out.h5
for pair in HUP:1 PIPE:13; do
    sig=${pair%:*} num=${pair#*:}
    env --default-signal=INT seat-pipeline --recline 90:180:0.001 --no-maps -o out.h5 & pid=$!
    wait_tmp '\.out\.h5\.tmp\.'
    kill -$sig $pid; wait $pid; st=$?
    [ $st = $((128 + num)) ] || fail "pipeline $sig: status $st, want $((128 + num))"
    cmp -s out.h5 good.csv || fail "pipeline $sig: out.h5 changed"
    no_tmp "pipeline $sig"
done
# ... and its own SIGTERM path still leaves nothing.
env --default-signal=INT seat-pipeline --recline 90:180:0.001 --no-maps -o out.h5 & pid=$!
wait_tmp '\.out\.h5\.tmp\.'
kill -TERM $pid; wait $pid; st=$?
[ $st = 143 ] || fail "pipeline TERM: status $st, want 143"
cmp -s out.h5 good.csv || fail "pipeline TERM: out.h5 changed"
no_tmp "pipeline TERM"
exit 0
