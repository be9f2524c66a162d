#!/usr/bin/env bash
# The installation (issue 16 item 4), as a user meets it:
#   1. `cmake --install` into a fresh prefix lays out every part (docs/INSTALL.md), and its
#      Python package imports from there (PYTHONPATH) and runs a trial equal to the installed
#      `bikeofc trial`'s;
#   2. a project of its own finds the core there with find_package(bikeofc), builds, and runs
#      a trial bit for bit equal to the installed `bikeofc trial`'s;
#   3. `cpack -G DEB` makes the Debian package; installed with dpkg in a chroot (an overlay
#      over this machine's root, so the machine itself is untouched), `bikeofc run` runs the
#      quick spec, the systemd units' own command lines start a coordinator and a worker that
#      run a submitted spec as the service user, `import bikeofc` reads a database with
#      Debian's python3, and `dpkg --purge` leaves nothing behind (no bytecode either).
# Part 3 needs root (mount namespaces, overlayfs, chroot); without it the test reports
# SKIPPED (exit 77) after parts 1 and 2.
#
#   tests/install/package_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(readlink -f "$1")
source=$(readlink -f "$2")
work=$(mktemp -d /tmp/bikeofc-install-test-XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
step() { echo "== $*"; }

step "1. cmake --install into a fresh prefix"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
for file in bin/bikeofc bin/bikeofc-coordinator bin/bikeofc-worker share/man/man1/bikeofc.1 \
  share/bash-completion/completions/bikeofc share/zsh/site-functions/_bikeofc \
  share/bikeofc/schema/experiment.schema.json share/bikeofc/examples/quick.json \
  share/bikeofc/examples/maris2023/all.json share/bikeofc/deploy/bin/bikeofc-launch \
  share/bikeofc/deploy/cyclonedds-loopback.xml share/doc/bikeofc/examples/read_results.py \
  lib/systemd/system/bikeofc-coordinator@.service lib/systemd/system/bikeofc-worker@.service \
  lib/cmake/bikeofc/bikeofcConfig.cmake include/bikeofc/core/trial.hpp lib/libbikeofc_core.a; do
  [ -e "$prefix/$file" ] || fail "cmake --install did not install $file"
done
for unit in coordinator worker; do
  grep -qx "ExecStart=$prefix/share/bikeofc/deploy/bin/bikeofc-launch /etc/bikeofc/%i.env $unit" \
    "$prefix/lib/systemd/system/bikeofc-$unit@.service" ||
    fail "the $unit unit does not start this prefix's launcher"
done
"$prefix/bin/bikeofc" --version | grep -q "core" || fail "the installed bikeofc --version names no core"

python_built=0
if ls "$build"/python/bikeofc/_bikeofc.*.so >/dev/null 2>&1; then python_built=1; fi  # not in a sanitizer build
step "1b. the Python package in the prefix"
if [ "$python_built" -eq 1 ]; then
reference_trial_json=$("$prefix/bin/bikeofc" trial --format jsonl | head -n 1)
python_dir=$prefix/lib/python3/dist-packages
ls "$python_dir"/bikeofc/_bikeofc.*.so >/dev/null 2>&1 || fail "cmake --install did not install the Python module"
[ -e "$python_dir/bikeofc/__init__.pyi" ] || fail "cmake --install did not install the type stub"
[ ! -e "$python_dir/bikeofc/_build_paths.py" ] || fail "the build tree's paths were installed"
# Its sweeps run this prefix's bikeofc; its trial is the installed bikeofc trial's, bit for bit.
(cd "$work" && env -u BIKEOFC_EXECUTABLE PYTHONPATH="$python_dir" /usr/bin/python3 -B - "$prefix" "$reference_trial_json" <<'PYTHON') ||
import json, os, sys
import bikeofc
prefix, reference = sys.argv[1], json.loads(sys.argv[2])
assert bikeofc.__file__.startswith(prefix), bikeofc.__file__
assert bikeofc.executable() == os.path.join(prefix, "bin", "bikeofc"), bikeofc.executable()
row = bikeofc.trial().iloc[0]
for name in ("rms_cog_lean", "max_curvature", "skid"):
    assert row[name] == reference[name], (name, row[name], reference[name])
print("python: import bikeofc from the prefix, trial equal to the installed bikeofc's")
PYTHON
  fail "the installed Python package does not work"
else
  echo "(this build has no Python package)"
fi

step "2. find_package(bikeofc) from a project of its own"
cmake -S "$source/docs/examples/cmake-consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  >"$work/consumer.log" 2>&1 || { cat "$work/consumer.log"; fail "the consumer did not configure"; }
cmake --build "$work/consumer" >>"$work/consumer.log" 2>&1 ||
  { cat "$work/consumer.log"; fail "the consumer did not build"; }
consumer=$("$work/consumer/one-trial")
reference=$("$prefix/bin/bikeofc" trial --json)
echo "consumer: $consumer"
echo "bikeofc:  $reference"
field() { sed -n "s/.*\"$1\":\\([^,}]*\\).*/\\1/p" <<<"$2"; }
for name in rms_cog_lean max_curvature skid; do
  a=$(field "$name" "$consumer") b=$(field "$name" "$reference")
  [ -n "$a" ] && awk -v a="$a" -v b="$b" 'BEGIN { exit !(a == b) }' ||
    fail "the consumer's $name ($a) is not the installed bikeofc's ($b)"
done

if [ "$(id -u)" -ne 0 ] || ! command -v unshare >/dev/null || ! command -v dpkg >/dev/null; then
  echo "SKIPPED: the package part needs root, unshare and dpkg"
  exit 77
fi

step "3. the Debian package"
(cd "$build" && cpack -G DEB -B "$work/package" >"$work/cpack.log" 2>&1) ||
  { cat "$work/cpack.log"; fail "cpack -G DEB failed"; }
deb=$(ls "$work"/package/bikeofc_*.deb)
dpkg-deb --field "$deb" Depends | grep -q libddsc || fail "the package does not depend on Cyclone DDS"

# A DDS domain of its own for the services, leased as the runner tests lease theirs.
domain=
for id in $(shuf -i 1-230); do
  exec {lock}>"/tmp/bikeofc-test-domain-$id.lock"
  if flock -n "$lock"; then domain=$id; break; fi
  exec {lock}>&-
done
[ -n "$domain" ] || fail "no free DDS domain id"

# The chroot: this machine's root as the lower layer of an overlay whose upper layer (every
# change the package makes) is a tmpfs of this test, in a mount namespace of its own.
unshare --mount --propagation private bash -s "$work" "$deb" "$domain" "$python_built" <<'CHROOT'
set -euo pipefail
work=$1 deb=$2 domain=$3 python_built=$4
fail() { echo "FAIL: $*" >&2; exit 1; }
layers=$work/layers
mkdir -p "$layers"
mount -t tmpfs tmpfs "$layers"
mkdir -p "$layers/upper" "$layers/work" "$layers/root"
mount -t overlay overlay -o "lowerdir=/,upperdir=$layers/upper,workdir=$layers/work" "$layers/root"
root=$layers/root
for dir in proc sys dev; do mount --rbind "/$dir" "$root/$dir"; done
mount -t tmpfs tmpfs "$root/tmp"
mkdir -p "$root/tmp/package"
cp "$deb" "$root/tmp/package/"
in_root() { chroot "$root" "$@"; }

echo "-- dpkg -i"
in_root dpkg -i "/tmp/package/$(basename "$deb")" >"$work/dpkg-install.log" 2>&1 ||
  { cat "$work/dpkg-install.log"; fail "dpkg -i failed"; }
in_root getent passwd bikeofc >/dev/null || fail "the package made no service account"

echo "-- bikeofc run on the shipped quick spec"
in_root /usr/bin/bikeofc run /usr/share/bikeofc/examples/quick.json --db /tmp/quick.db \
  >"$work/run.log" 2>&1 || { cat "$work/run.log"; fail "bikeofc run of the quick spec failed"; }
grep -q 'done, 24 of 24 trials stored' "$work/run.log" || { cat "$work/run.log"; fail "the quick spec did not finish"; }

if [ "$python_built" -eq 1 ]; then
echo "-- import bikeofc with Debian's python3, reading the run's database"
# (bytecode written, as a root user's import writes it: the purge below must remove it)
in_root /usr/bin/python3 -c "
import bikeofc
points = bikeofc.open('/tmp/quick.db').experiment(1).points()
assert points.trials.tolist() == [8, 8, 8], points
print('python: import bikeofc from the package, 3 points of 8 trials')
" >"$work/python.log" 2>&1 || { cat "$work/python.log"; fail "import bikeofc from the package failed"; }
cat "$work/python.log"
fi

echo "-- the services, started by their units' command lines as the service user"
mkdir -p "$root/etc/bikeofc"
cat >"$root/etc/bikeofc/pkgtest.env" <<ENV
BIKEOFC_DEPLOYMENT=pkgtest-$domain
BIKEOFC_DOMAIN=$domain
BIKEOFC_DDS_INTERFACE=lo
BIKEOFC_DDS_PEERS="127.0.0.1"
BIKEOFC_INSECURE=true
BIKEOFC_DATABASE=/var/lib/bikeofc/pkgtest.db
BIKEOFC_WORKER_THREADS=2
ENV
in_root install -d -o bikeofc -g bikeofc -m 0750 /var/lib/bikeofc  # systemd's StateDirectory=
pids=()
stop_services() { for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done; wait || true; }
trap stop_services EXIT
for unit in coordinator worker; do
  command=$(sed -n 's/^ExecStart=//p' "$root/usr/lib/systemd/system/bikeofc-$unit@.service")
  command=${command//%i/pkgtest}
  [ -n "$command" ] || fail "the $unit unit has no ExecStart"
  # shellcheck disable=SC2086 # the unit's command line, split as systemd splits it
  chroot --userspec=bikeofc:bikeofc "$root" $command >"$work/$unit.log" 2>&1 &
  pids+=($!)
done
launch=/usr/share/bikeofc/deploy/bin/bikeofc-launch
in_root "$launch" /etc/bikeofc/pkgtest.env bikeofc submit /usr/share/bikeofc/examples/quick.json \
  --timeout 30 >"$work/submit.log" 2>&1 ||
  { cat "$work/submit.log" "$work/coordinator.log" "$work/worker.log"; fail "submit to the packaged coordinator failed"; }
for _ in $(seq 120); do
  if in_root "$launch" /etc/bikeofc/pkgtest.env bikeofc status --format json 2>/dev/null |
    grep -q '"status":"done"'; then break; fi
  sleep 0.5
done
in_root "$launch" /etc/bikeofc/pkgtest.env bikeofc status --format json | grep -q '"status":"done"' ||
  { cat "$work/coordinator.log" "$work/worker.log"; fail "the packaged services did not finish the quick spec"; }
stop_services
trap - EXIT
[ "$(in_root stat -c %U /var/lib/bikeofc/pkgtest.db)" = bikeofc ] || fail "the database is not the service user's"

echo "-- dpkg --purge"
rm -rf "$root/etc/bikeofc"  # the administrator's file of this test, not the package's
in_root dpkg --purge bikeofc >"$work/dpkg-purge.log" 2>&1 ||
  { cat "$work/dpkg-purge.log"; fail "dpkg --purge failed"; }
umount "$root/tmp"

# Leftovers: every file the upper layer holds must be unchanged from this machine's, or
# dpkg's and man-db's own bookkeeping; no directory may be new, no file removed.
leftovers=()
while IFS= read -r -d '' path; do
  relative=${path#"$layers/upper/"}
  case $relative in
    var/lib/dpkg/* | var/log/* | var/cache/* | etc/*- | etc/.pwd.lock | tmp | tmp/*) continue ;;
  esac
  if [ -c "$path" ] && [ "$(stat -c %t%T "$path")" = 00 ]; then
    leftovers+=("removed: /$relative")
  elif [ -d "$path" ]; then
    [ -d "/$relative" ] || leftovers+=("new directory: /$relative")
  elif ! cmp -s "$path" "/$relative"; then
    leftovers+=("$([ -e "/$relative" ] && echo changed || echo new): /$relative")
  fi
done < <(find "$layers/upper" -mindepth 1 -print0)
if [ "${#leftovers[@]}" -ne 0 ]; then printf '%s\n' "${leftovers[@]}" >&2; fail "dpkg --purge left these"; fi
echo "-- no leftovers"
CHROOT
echo "PASS"
