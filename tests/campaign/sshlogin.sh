#!/usr/bin/env bash
# sshlogin.sh SOURCE_DIR SITL: campaign.sh --sshlogin through a real ssh server. An sshd of the
# test's own (openssh-server) on a free port of 127.0.0.1, run as the test's user with its own
# config file, host key and client key, all in a temporary folder (no system file read or
# written but the binaries; as root, sshd also wants its privilege-separation folder /run/sshd,
# made only when missing and removed again). GNU parallel reaches it by an ssh config naming it
# (PARALLEL_SSH="ssh -F FILE", --sshlogin HOST, as a user would have it in ~/.ssh/config), flies a
# few hover seeds there, and the runs, merged, equal a local --batch of the same seeds line for
# line (wall-clock figures aside); the server's log shows a login per run.
# Skipped with the reason where sshd is missing or cannot start.
set -u
src=$1 sitl=$2
dir=$(mktemp -d /tmp/dc-ssh.XXXXXX)
made_privsep=0
sshd_pid=""
cleanup() {
    [ -z "$sshd_pid" ] || kill "$sshd_pid" 2> /dev/null
    [ "$made_privsep" = 0 ] || rmdir /run/sshd 2> /dev/null
    rm -rf "$dir"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
skip() { "$src/tests/skip_or_fail.sh" "$1"; exit $?; }

sshd=$(command -v sshd || echo /usr/sbin/sshd)
[ -x "$sshd" ] || skip "sshd not installed (Debian openssh-server, scripts/install-deps.sh)"
command -v ssh > /dev/null && command -v ssh-keygen > /dev/null || skip "ssh or ssh-keygen not installed (openssh-client)"
command -v parallel > /dev/null || skip "GNU parallel not installed (scripts/install-deps.sh)"

ssh-keygen -q -t ed25519 -N "" -C dc-test-host -f "$dir/host_key" || fail "ssh-keygen (host key)"
ssh-keygen -q -t ed25519 -N "" -C dc-test-client -f "$dir/client_key" || fail "ssh-keygen (client key)"
cp "$dir/client_key.pub" "$dir/authorized_keys"
chmod 600 "$dir/authorized_keys"
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
user=$(id -un)
cat > "$dir/sshd_config" <<CONF
ListenAddress 127.0.0.1
Port $port
HostKey $dir/host_key
PidFile $dir/sshd.pid
AuthorizedKeysFile $dir/authorized_keys
AllowUsers $user
PermitRootLogin prohibit-password
PubkeyAuthentication yes
PasswordAuthentication no
KbdInteractiveAuthentication no
UsePAM no
StrictModes no
LogLevel INFO
CONF
cat > "$dir/ssh_config" <<CONF
Host dc-campaign-host
    HostName 127.0.0.1
    Port $port
    User $user
    IdentityFile $dir/client_key
    IdentitiesOnly yes
    UserKnownHostsFile $dir/known_hosts
    StrictHostKeyChecking accept-new
    BatchMode yes
CONF
if [ "$(id -u)" = 0 ] && [ ! -d /run/sshd ]; then
    mkdir -m 755 /run/sshd 2> /dev/null && made_privsep=1
fi
"$sshd" -t -f "$dir/sshd_config" 2> "$dir/sshd.log" || skip "sshd refuses its test config: $(tail -n 1 "$dir/sshd.log")"
"$sshd" -D -f "$dir/sshd_config" -E "$dir/sshd.log" &
sshd_pid=$!
up=0
for _ in $(seq 50); do
    if ssh -F "$dir/ssh_config" dc-campaign-host true 2> "$dir/ssh.err"; then up=1; break; fi
    kill -0 "$sshd_pid" 2> /dev/null || break
    sleep 0.1
done
[ "$up" = 1 ] || skip "no ssh login to a test sshd on 127.0.0.1:$port: $(tail -n 1 "$dir/ssh.err") $(tail -n 1 "$dir/sshd.log")"
logins_before=$(grep -c "Accepted publickey" "$dir/sshd.log")

seeds=4
"$sitl" --mission hover --seed 11 --batch $seeds --json > "$dir/local.jsonl" || fail "the local batch"
python3 "$src/scripts/campaign_merge.py" --without-timing "$dir/local.jsonl" > "$dir/local.merged" || fail "merge of the batch"
PARALLEL_SSH="ssh -F $dir/ssh_config" "$src/scripts/campaign.sh" --condition 'hover|--mission hover' --seeds $seeds \
    --start 11 --sitl "$sitl" --jobs 2 --sshlogin dc-campaign-host --raw "$dir/remote.jsonl" > "$dir/remote.md" \
    2> "$dir/remote.err" || fail "campaign.sh --sshlogin: $(tail -n 3 "$dir/remote.err")"
python3 "$src/scripts/campaign_merge.py" --without-timing --bare "$dir/remote.jsonl" > "$dir/remote.merged" ||
    fail "merge of the runs over ssh"
[ "$(grep -c . "$dir/remote.merged")" -eq $seeds ] || fail "$(grep -c . "$dir/remote.merged") runs over ssh, $seeds expected"
diff "$dir/remote.merged" "$dir/local.merged" > "$dir/diff" || fail "the runs over ssh differ from the local ones: $(head -c 600 "$dir/diff")"
grep -q "^| hover | $seeds/$seeds (100.0 %) |" "$dir/remote.md" || fail "no success row in the report: $(head -n 5 "$dir/remote.md")"
logins=$(($(grep -c "Accepted publickey" "$dir/sshd.log") - logins_before))
[ "$logins" -ge $seeds ] || fail "the ssh server saw $logins logins for $seeds runs: $(tail -n 5 "$dir/sshd.log")"
echo "ok: $seeds runs through sshd on 127.0.0.1:$port ($logins logins), equal to the local runs"
