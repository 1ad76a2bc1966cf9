#!/bin/sh
# test-ssh.sh -- TAP lines: tools/ed/parallel.sh --sshloginfile over a real ssh
# (chapter 6, Section @sec:ed-realizations; issue 31).  An sshd from Debian's
# openssh-server (installed when missing, as root) listens on a free port of
# 127.0.0.1 with a host key, an authorized key and a configuration of its own
# in a temporary folder; it is stopped at exit, failure included.  The
# sshloginfile names it ("2/ssh -p PORT -i KEY ... root@127.0.0.1"), so GNU
# parallel starts every realization through ssh; sshd's log must show the
# logins.  The summaries of seeds 1..3 and their merge must equal, value for
# value (time lines aside), the same seeds run here one after the other and
# `ed merge`, as in tests/test-ed-parallel.sh.  Not root, no GNU parallel, or
# no sshd to be had: one SKIP line with the reason.  A few seconds.
# Support code: explains no physics.
set -u
# shellcheck source=SCRIPTDIR/lib.sh
. "$(dirname "$0")/lib.sh"
export WB_BIN
par=tools/ed/parallel.sh

if ! command -v parallel > /dev/null 2>&1; then skip "GNU parallel is not installed (make deps): no test over ssh"; exit 0; fi
if [ "$(id -u)" != 0 ]; then skip "not root: no sshd started (openssh-server needs root to install, and root's login here)"; exit 0; fi
wb_tmpdir
if [ ! -x /usr/sbin/sshd ] || ! command -v ssh > /dev/null || ! command -v ssh-keygen > /dev/null; then
  policy=""   # no service of the package may start: Debian's policy-rc.d says so
  if [ ! -e /usr/sbin/policy-rc.d ]; then printf '#!/bin/sh\nexit 101\n' > /usr/sbin/policy-rc.d; chmod +x /usr/sbin/policy-rc.d; policy=1; fi
  { DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends openssh-server ||
    { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends openssh-server; }; } > "$tmp/apt.log" 2>&1
  rc=$?
  [ -n "$policy" ] && rm -f /usr/sbin/policy-rc.d
  if [ $rc != 0 ] || [ ! -x /usr/sbin/sshd ]; then skip "apt-get could not install openssh-server (exit $rc: $(tail -1 "$tmp/apt.log")): no test over ssh"; exit 0; fi
fi

s=$tmp/ssh
mkdir -p "$s"
rundir=""
on_exit() {
  [ -s "$s/sshd.pid" ] && kill "$(cat "$s/sshd.pid")" 2> /dev/null
  [ -n "$rundir" ] && rmdir /run/sshd 2> /dev/null
  return 0
}
# sshd wants its privilege separation folder; made (and removed) only if missing
[ -d /run/sshd ] || { mkdir -p /run/sshd && chmod 755 /run/sshd && rundir=1; }
ssh-keygen -q -t ed25519 -N '' -f "$s/host_key" && ssh-keygen -q -t ed25519 -N '' -f "$s/id" &&
  cp "$s/id.pub" "$s/authorized_keys" && chmod 600 "$s/authorized_keys"
check $? "a host key and a login key of the test"
port=""
i=0
while [ -z "$port" ] && [ $i -lt 20 ]; do
  p=$(awk 'BEGIN { srand(); print 20000 + int(rand() * 40000) }')
  ss -Htln "sport = :$p" 2> /dev/null | grep -q . || port=$p
  i=$((i + 1)); [ -n "$port" ] || sleep 1
done
cat > "$s/sshd_config" <<EOF
# sshd of tests/test-ssh.sh: 127.0.0.1 only, keys only
Port $port
ListenAddress 127.0.0.1
HostKey $s/host_key
AuthorizedKeysFile $s/authorized_keys
PidFile $s/sshd.pid
PubkeyAuthentication yes
PasswordAuthentication no
KbdInteractiveAuthentication no
PermitRootLogin prohibit-password
UsePAM no
StrictModes no
LogLevel INFO
EOF
/usr/sbin/sshd -f "$s/sshd_config" -E "$s/sshd.log"
rc=$?
sshopt="-p $port -i $s/id -o BatchMode=yes -o IdentitiesOnly=yes -o StrictHostKeyChecking=no -o UserKnownHostsFile=$s/known_hosts -o LogLevel=ERROR"
i=0
# shellcheck disable=SC2086 # sshopt is a list of options
while [ $rc = 0 ] && [ $i -lt 10 ] && ! ssh $sshopt root@127.0.0.1 true 2> "$s/ssh.err"; do sleep 1; i=$((i + 1)); done
# shellcheck disable=SC2086
if [ $rc = 0 ] && ssh $sshopt root@127.0.0.1 true 2>> "$s/ssh.err"; then ok "sshd listens on 127.0.0.1:$port and takes the test's key"
else skip "no sshd could be started here (sshd exit $rc; $(tail -1 "$s/sshd.log" 2> /dev/null) $(tail -1 "$s/ssh.err"))"; exit 0; fi

opts="--d 2 --alpha 0.85 --density 0.025 --L1 2 --L2 1 --collisions-per-particle 50 --transient 5"
# shellcheck disable=SC2086 # opts is a list of options
serial_ref "$tmp/serial" 3 $opts
check $? "the serial reference: 3 realizations and ed merge"

echo "2/ssh $sshopt root@127.0.0.1" > "$s/login"
before=$(grep -c "Accepted publickey" "$s/sshd.log")
# shellcheck disable=SC2086
"$par" "$tmp/over ssh" 3 --sshloginfile "$s/login" -- $opts > "$tmp/log" 2>&1
check $? "parallel.sh --sshloginfile (sshd on 127.0.0.1:$port) exits 0"
logins=$(( $(grep -c "Accepted publickey" "$s/sshd.log") - before ))
if [ "$logins" -ge 3 ]; then ok "the realizations went through ssh: sshd logged $logins logins"
else nok "sshd logged $logins logins for 3 realizations ($(tail -1 "$tmp/log"))"; fi
bad=""
for k in 1 2 3; do same "$tmp/over ssh/r$k.tsv" "$tmp/serial/r$k.tsv" || bad="$bad $k"; done
if [ -z "$bad" ]; then ok "over ssh, seeds 1..3 give the serial summaries"
else nok "over ssh, seed(s)$bad differ from the serial run"; fi
same "$tmp/over ssh/merged.tsv" "$tmp/serial/merged.tsv"
check $? "over ssh, merged.tsv equals ed merge of the serial files"

on_exit
if [ -s "$s/sshd.pid" ] && kill -0 "$(cat "$s/sshd.pid")" 2> /dev/null; then sleep 1; fi
if [ -s "$s/sshd.pid" ] && kill -0 "$(cat "$s/sshd.pid")" 2> /dev/null; then nok "the test's sshd still runs"
else ok "the test's sshd is stopped"; fi
