#!/usr/bin/env bash
# Proves the README's set-up on a bare Debian 12: a fresh minbase bookworm root (debootstrap,
# cached as a tarball), a clean clone of the repository at HEAD in /root/suiboku, and
#   readme:  `scripts/demo.sh` then `scripts/test.sh` run there, each timed, their output checked;
#   package: `cd build && cpack -G DEB` in that root, then a second fresh root that installs the
#            .deb with `apt-get install ./suiboku_*.deb` and runs suiboku-cli paint, plan and draw
#            on dobot-sim.
# The roots get what a real machine has: /proc, /sys (read-only), /dev, /dev/pts, a tmpfs
# /dev/shm, the host's resolv.conf, the Debian installer's sources (bookworm, -updates,
# -security) and /etc/hosts; a policy-rc.d stops packages starting daemons in the chroot.
# Runs as root in its own mount namespace (unshare) when it can; everything is unmounted on exit
# and a root is only deleted once nothing is mounted under it.
#
# Usage: scripts/fresh_root_check.sh [--stage readme|package|all|root] [-o OUTDIR] [--keep]
#          [--repo PATH] [--deb FILE] [--refresh-cache]
#   --stage     readme, package or all (default all). `package` alone reuses a readme root kept
#               by an earlier --keep run, or builds one (bootstrap.sh, build.sh). `root` only
#               makes the root with the clone and checks its mounts and apt-get update (a
#               minute; with --keep, a root to chroot into).
#   -o OUTDIR   logs, the .deb, the sim's paper and the roots (default /tmp/fresh-root-check)
#   --keep      keep the roots (OUTDIR/roots/) for inspection
#   --repo PATH the repository to clone (default: the one holding this script)
#   --deb FILE  package stage: install FILE instead of building a package
#   --refresh-cache  make the minbase tarball again
# Environment: FRESH_ROOT_CACHE (default /var/cache/suiboku-fresh-root), FRESH_ROOT_MIRROR
# (default http://deb.debian.org/debian), FRESH_ROOT_SECURITY (default
# http://deb.debian.org/debian-security), FRESH_ROOT_TIME_SCALE (dobot-sim, default 1000).

# The commands run in the chroot are single-quoted on purpose: they expand there.
# shellcheck disable=SC2016
set -euo pipefail

self=$(realpath "${BASH_SOURCE[0]}")
say() { echo "fresh_root: $*"; }
die() { echo "fresh_root: error: $*" >&2; exit 1; }

stage=all
out=/tmp/fresh-root-check
keep=0
repo=$(cd "$(dirname "$self")/.." && pwd)
deb_given=
refresh=0
usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$self"; }
args=("$@")
while [[ $# -gt 0 ]]; do
  case $1 in
    --stage) [[ $# -ge 2 ]] || die "--stage needs a value"; stage=$2; shift 2 ;;
    -o) [[ $# -ge 2 ]] || die "-o needs a value"; out=$2; shift 2 ;;
    --keep) keep=1; shift ;;
    --repo) [[ $# -ge 2 ]] || die "--repo needs a value"; repo=$2; shift 2 ;;
    --deb) [[ $# -ge 2 ]] || die "--deb needs a value"; deb_given=$2; shift 2 ;;
    --refresh-cache) refresh=1; shift ;;
    -h | --help) usage; exit 0 ;;
    *) usage >&2; die "unknown argument: $1" ;;
  esac
done
case $stage in readme | package | all | root) ;; *) die "--stage must be readme, package, all or root" ;; esac
[[ $EUID -eq 0 ]] || die "must run as root (debootstrap, mount and chroot need it)"
command -v debootstrap >/dev/null ||
  die "debootstrap is not installed (apt-get install debootstrap); it makes the fresh root"
for tool in chroot mount umount git tar flock realpath; do
  command -v "$tool" >/dev/null || die "$tool is not installed"
done
if [[ -n $deb_given ]]; then
  [[ -f $deb_given ]] || die "--deb: no file $deb_given"
  deb_given=$(realpath "$deb_given")
fi
repo=$(realpath "$repo")
git -C "$repo" rev-parse --verify -q HEAD >/dev/null || die "--repo: $repo is not a git repository"

# A private mount namespace: whatever happens to this script, its mounts never reach the host's.
if [[ -z ${FRESH_ROOT_IN_NS:-} ]] && command -v unshare >/dev/null &&
  unshare --mount --propagation private true 2>/dev/null; then
  exec env FRESH_ROOT_IN_NS=1 unshare --mount --propagation private -- bash "$self" "${args[@]}"
fi

mkdir -p "$out"
out=$(realpath "$out")
roots=$out/roots
cache=${FRESH_ROOT_CACHE:-/var/cache/suiboku-fresh-root}
mirror=${FRESH_ROOT_MIRROR:-http://deb.debian.org/debian}
security=${FRESH_ROOT_SECURITY:-http://deb.debian.org/debian-security}
time_scale=${FRESH_ROOT_TIME_SCALE:-1000}
for p in "$out" "$cache"; do
  [[ $p != *[[:space:]]* ]] || die "paths with spaces are not supported: '$p'"
done
mkdir -p "$roots" "$cache"
exec 9>"$out/.lock"
flock -n 9 || die "another fresh_root_check.sh is using $out"
tarball=$cache/bookworm-minbase-$(dpkg --print-architecture).tar

# --- mounts and roots -------------------------------------------------------------------------

# Mount points at or below $1, deepest first.
mounts_under() {
  local d
  d=$(realpath -m "$1")
  awk -v d="$d" '$2 == d || index($2, d "/") == 1 { print $2 }' /proc/mounts | sort -r
}

# Ends the processes whose root is the chroot $1 (a dobot-sim or Xvfb left behind).
kill_in_root() {
  local root pid pids=() sig
  root=$(realpath -m "$1")
  for sig in TERM KILL; do
    pids=()
    for pid in /proc/[0-9]*; do
      [[ $(readlink "$pid/root" 2>/dev/null) == "$root" ]] && pids+=("${pid#/proc/}")
    done
    [[ ${#pids[@]} -eq 0 ]] && return 0
    kill -"$sig" "${pids[@]}" 2>/dev/null || true
    sleep 2
  done
}

unmount_under() {
  local m pass
  for pass in 1 2 3; do
    [[ -z $(mounts_under "$1") ]] && return 0
    while read -r m; do
      [[ -n $m ]] || continue
      if [[ $pass -lt 3 ]]; then umount "$m" 2>/dev/null || true; else umount -l "$m" || true; fi
    done < <(mounts_under "$1")
  done
  [[ -z $(mounts_under "$1") ]]
}

# Deletes root $1 (only under $roots), never while anything is mounted below it.
remove_root() {
  local root
  root=$(realpath -m "$1")
  [[ $root == "$roots"/?* ]] || die "refusing to delete $root: not under $roots"
  [[ -e $root ]] || return 0
  kill_in_root "$root"
  unmount_under "$root" || true
  if [[ -n $(mounts_under "$root") ]]; then
    echo "fresh_root: error: still mounted under $root, not deleting it:" >&2
    mounts_under "$root" >&2
    return 1
  fi
  # --one-file-system: even a mount missed above (none can be) would be skipped, not emptied.
  rm -rf --one-file-system -- "$root"
}

used_roots=()  # unmounted on exit and, without --keep, deleted
reused_root=  # a root kept by an earlier run: unmounted, never deleted
cleanup() {
  local rc=$? root
  trap - EXIT INT TERM
  [[ $rc -lt 128 ]] || echo "fresh_root: interrupted; unmounting and cleaning up" >&2
  for root in "${used_roots[@]}"; do
    kill_in_root "$root" || true
    unmount_under "$root" || echo "fresh_root: error: could not unmount under $root" >&2
  done
  if [[ $keep -eq 1 ]]; then
    for root in "${used_roots[@]}"; do
      [[ -d $root ]] && say "kept $root (unmounted: mount /proc, /dev, ... again to chroot into it)"
    done
  else
    for root in "${used_roots[@]}"; do
      [[ $root == "$reused_root" ]] || remove_root "$root" || rc=1
    done
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

make_cache() {
  local build=$roots/debootstrap t0
  used_roots+=("$build")
  remove_root "$build"
  say "making the minbase bookworm root with debootstrap from $mirror (log: $out/debootstrap.log)"
  t0=$(date +%s)
  if ! debootstrap --variant=minbase bookworm "$build" "$mirror" >"$out/debootstrap.log" 2>&1; then
    tail -n 30 "$out/debootstrap.log" >&2
    die "debootstrap failed (log: $out/debootstrap.log)"
  fi
  unmount_under "$build" || die "debootstrap left mounts under $build"
  rm -f "$build"/var/cache/apt/archives/*.deb  # apt-get clean: the base's packages, 30 MB
  tar --numeric-owner --xattrs --xattrs-include='*' -C "$build" -cpf "$tarball.tmp" .
  mv "$tarball.tmp" "$tarball"
  remove_root "$build"
  say "minbase root cached in $(($(date +%s) - t0)) s: $tarball ($(du -h "$tarball" | cut -f1))"
}

# A fresh root at $roots/$1 from the cached tarball, mounted like a real machine.
new_root() {
  local root=$roots/$1 t0
  used_roots+=("$root")
  remove_root "$root"
  t0=$(date +%s)
  mkdir -p "$root"
  tar --numeric-owner --xattrs --xattrs-include='*' -C "$root" -xpf "$tarball"
  cat >"$root/etc/apt/sources.list" <<EOF
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb $security bookworm-security main
EOF
  [[ -s $root/etc/hosts ]] || printf '127.0.0.1\tlocalhost\n::1\t\tlocalhost ip6-localhost ip6-loopback\n' >"$root/etc/hosts"
  printf '#!/bin/sh\n# fresh_root_check.sh: no daemons in the chroot\nexit 101\n' >"$root/usr/sbin/policy-rc.d"
  chmod 755 "$root/usr/sbin/policy-rc.d"
  mount_root "$root"
  say "fresh root $root ready in $(($(date +%s) - t0)) s"
}

mount_root() {
  local root=$1
  unmount_under "$root" || die "could not unmount under $root"
  rm -f "$root/etc/resolv.conf"
  cp -L /etc/resolv.conf "$root/etc/resolv.conf"
  mount -t proc proc "$root/proc"
  mount --bind /sys "$root/sys"
  mount -o remount,bind,ro "$root/sys"
  mount --bind /dev "$root/dev"
  mount --bind /dev/pts "$root/dev/pts"
  mount -t tmpfs -o mode=1777,nosuid,nodev shm "$root/dev/shm"
}

# Runs the bash command $2 in root $1 with a clean login environment.
in_root() {
  chroot "$1" /usr/bin/env -i HOME=/root \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    TERM=dumb LANG=C.UTF-8 bash -lc "$2"
}

# in_root_wait ROOT COMMAND LOG: in_root in the background, waited for, so that a SIGTERM to this
# script is handled at once (the clean-up then ends what runs in the root); its exit status.
in_root_wait() {
  local pid rc=0
  in_root "$1" "$2" >>"$3" 2>&1 </dev/null 9>&- &
  pid=$!
  wait "$pid" || rc=$?
  return "$rc"
}

# run_or_die LABEL LOG ROOT COMMAND LINES: runs COMMAND in ROOT, its output added to LOG; when it
# fails, the last LINES lines of LOG, and the script ends.
run_or_die() {
  local label=$1 log=$2 root=$3 cmd=$4 lines=$5 rc=0
  in_root_wait "$root" "$cmd" "$log" || rc=$?
  [[ $rc -eq 0 ]] && return 0
  echo "fresh_root: $label FAILED (exit $rc); the end of $log:" >&2
  tail -n "$lines" "$log" >&2
  exit 1
}

# step NAME LOG ROOT COMMAND: runs, times and logs COMMAND; a failure ends the script.
step() {
  local name=$1 log=$2 root=$3 cmd=$4 t0
  say "running $name (log: $log)"
  t0=$(date +%s)
  : >"$log"
  run_or_die "$name" "$log" "$root" "$cmd" 40
  say "$name passed in $(($(date +%s) - t0)) s"
}

# check NAME ROOT COMMAND: one line per check; the output goes to $out/checks.log.
check() {
  local name=$1 root=$2 cmd=$3
  echo "=== $name: $cmd" >>"$out/checks.log"
  run_or_die "check $name" "$out/checks.log" "$root" "$cmd" 30
  say "check ok: $name"
}

clone_repo() {
  local root=$1
  git -c safe.directory="$repo" clone -q --no-hardlinks "$repo" "$root/root/suiboku"
  say "cloned $repo at $(git -C "$root/root/suiboku" log -1 --format='%h %s') into $root/root/suiboku"
  if [[ -n $(git -C "$repo" status --porcelain --untracked-files=no) ]]; then
    say "note: $repo has uncommitted changes; they are not in the clone (HEAD only)"
  fi
}

# --- stages -----------------------------------------------------------------------------------

# demo.sh's last lines and files, as the README shows them.
check_demo_output() {
  local root=$1 readme=$1/root/suiboku/README.md prefix file n=0
  while IFS='|' read -r prefix file; do
    grep -qF -- "$prefix" "$out/demo.log" || die "demo.sh did not print '$prefix' (README)"
    [[ -s $root/root/suiboku/out/$file ]] || die "demo.sh made no out/$file (README)"
    n=$((n + 1))
  done < <(sed -n 's|^\(demo: .*->\) …/out/\([^ ]*\).*|\1\|\2|p' "$readme")
  [[ $n -gt 0 ]] || die "found no 'demo:' lines in the README"
  say "check ok: demo.sh printed the README's $n lines and made their files"
  rm -rf "$out/demo-out"
  cp -r "$root/root/suiboku/out" "$out/demo-out"
}

stage_readme() {
  local root=$roots/readme
  new_root readme
  clone_repo "$root"
  step demo.sh "$out/demo.log" "$root" 'cd /root/suiboku && scripts/demo.sh'
  check_demo_output "$root"
  step test.sh "$out/test.log" "$root" 'cd /root/suiboku && scripts/test.sh'
  { grep -E 'tests passed|tests failed' "$out/test.log" || true; } | tail -n 1 | sed 's/^/fresh_root: ctest: /'
}

# The readme root to package from: this run's, one kept earlier, or a new one built here.
build_root_for_package() {
  local root=$roots/readme
  if [[ $stage == all ]]; then
    return 0
  fi
  if [[ -f $root/root/suiboku/build/CPackConfig.cmake ]]; then
    used_roots+=("$root")
    reused_root=$root
    mount_root "$root"
    say "reusing the built root $root (kept by an earlier --keep run)"
    return 0
  fi
  new_root readme
  clone_repo "$root"
  step bootstrap.sh "$out/bootstrap.log" "$root" 'cd /root/suiboku && scripts/bootstrap.sh'
  step build.sh "$out/build.log" "$root" 'cd /root/suiboku && scripts/build.sh'
}

make_deb() {
  local root=$roots/readme debs
  build_root_for_package
  rm -f "$root"/root/suiboku/build/suiboku_*.deb
  step 'cpack -G DEB' "$out/cpack.log" "$root" 'cd /root/suiboku/build && cpack -G DEB'
  debs=("$root"/root/suiboku/build/suiboku_*.deb)
  [[ ${#debs[@]} -eq 1 && -f ${debs[0]} ]] || die "cpack made no single build/suiboku_*.deb"
  rm -f "$out"/suiboku_*.deb
  cp "${debs[0]}" "$out/"
  deb=$out/$(basename "${debs[0]}")
  say "package: $deb ($(du -h "$deb" | cut -f1))"
}

stage_package() {
  local root=$roots/package name version
  deb=$deb_given
  [[ -n $deb ]] || make_deb
  new_root package
  name=$(basename "$deb")
  cp "$deb" "$root/tmp/$name"
  step "apt-get install ./$name" "$out/apt-install.log" "$root" \
    "export DEBIAN_FRONTEND=noninteractive; cd /tmp && apt-get update && apt-get install -y ./$name"
  : >"$out/checks.log"
  check 'dpkg: suiboku is installed' "$root" \
    'dpkg-query -W -f="\${Status}" suiboku | grep -qx "install ok installed"'
  version=$(in_root "$root" 'dpkg-query -W -f="\${Version}" suiboku')
  say "installed suiboku $version and $(grep -c '^Setting up ' "$out/apt-install.log") packages"
  check 'suiboku, suiboku-cli and dobot-sim in /usr/bin, every library found' "$root" \
    'for p in suiboku suiboku-cli dobot-sim; do [ "$(command -v $p)" = /usr/bin/$p ] || exit 1
       ! ldd /usr/bin/$p | grep "not found" || exit 1; done'
  check 'suiboku-cli paint /usr/share/suiboku/models/bunny.ply -o /tmp/b.suiboku' "$root" \
    'suiboku-cli paint /usr/share/suiboku/models/bunny.ply -o /tmp/b.suiboku && test -s /tmp/b.suiboku'
  check 'suiboku-cli info /tmp/b.suiboku' "$root" 'suiboku-cli info /tmp/b.suiboku'
  check 'suiboku-cli plan /tmp/b.suiboku -o /tmp/p.json' "$root" \
    'suiboku-cli plan /tmp/b.suiboku -o /tmp/p.json && test -s /tmp/p.json'
  cat >"$root/root/draw_check.sh" <<EOF
set -euo pipefail
cd /tmp
rm -f paper.png trace.json sim.out b.suiboku.journal
dobot-sim --time-scale $time_scale --paper /tmp/paper.png --trace /tmp/trace.json >/tmp/sim.out &
sim=\$!
for _ in \$(seq 100); do [ "\$(wc -l </tmp/sim.out)" -ge 1 ] && break; sleep 0.1; done
port=\$(head -n 1 /tmp/sim.out)
echo "dobot-sim (pid \$sim) on '\$port'"
case \$port in /dev/pts/*) ;; *) kill \$sim; echo "dobot-sim printed no pseudo-terminal"; exit 1 ;; esac
rc=0
timeout 1200 suiboku-cli draw /tmp/b.suiboku --port "\$port" || rc=\$?
kill -TERM \$sim  # dobot-sim writes its paper and trace on SIGTERM
for _ in \$(seq 600); do kill -0 \$sim 2>/dev/null || break; sleep 0.1; done
if kill -0 \$sim 2>/dev/null; then kill -KILL \$sim; wait \$sim || true; echo "dobot-sim ignored SIGTERM for 60 s"; exit 1; fi
wait \$sim || { echo "dobot-sim exited \$?"; exit 1; }
[ \$rc -eq 0 ] || { echo "suiboku-cli draw exited \$rc"; exit 1; }
echo "dobot-sim wrote /tmp/paper.png (\$(stat -c %s /tmp/paper.png) bytes) and /tmp/trace.json"
EOF
  check "dobot-sim --time-scale $time_scale --paper /tmp/paper.png; suiboku-cli draw /tmp/b.suiboku --port PTY" \
    "$root" 'bash /root/draw_check.sh'
  check 'dobot-sim wrote its paper, a non-empty PNG' "$root" \
    'test -s /tmp/paper.png && [ "$(head -c 8 /tmp/paper.png | od -An -tx1 | tr -d " ")" = 89504e470d0a1a0a ]'
  cp "$root/tmp/paper.png" "$out/package-sim-paper.png"
  say "the simulated paper: $out/package-sim-paper.png"
  # The desktop integration as a file manager sees it (the tools are the desktop's, installed
  # here only to ask them).
  step "apt-get install desktop-file-utils xdg-utils libfile-mimeinfo-perl" \
    "$out/apt-desktop.log" "$root" "export DEBIAN_FRONTEND=noninteractive;
      apt-get install -y --no-install-recommends desktop-file-utils xdg-utils libfile-mimeinfo-perl"
  check 'desktop-file-validate /usr/share/applications/suiboku.desktop: clean' "$root" \
    'out=$(desktop-file-validate /usr/share/applications/suiboku.desktop 2>&1) && [ -z "$out" ]'
  check 'xdg-mime query filetype of a .ply: model/x-ply' "$root" \
    'cp /usr/share/suiboku/models/bunny.ply /tmp/bunny.ply
     t=$(xdg-mime query filetype /tmp/bunny.ply); echo "$t"; [ "$t" = model/x-ply ]'
  check 'xdg-mime query default model/x-ply: suiboku.desktop' "$root" \
    't=$(xdg-mime query default model/x-ply); echo "$t"; [ "$t" = suiboku.desktop ]'
  check 'man suiboku-cli, man dobot-sim, man suiboku' "$root" \
    'for p in suiboku suiboku-cli dobot-sim; do test -s /usr/share/man/man1/$p.1.gz || exit 1; done'
}

# Only the root: the clone, the mounts, a pseudo-terminal, the archive.
stage_root() {
  local root=$roots/readme
  new_root readme
  clone_repo "$root"
  : >"$out/checks.log"
  check 'the clone is at /root/suiboku' "$root" 'test -x /root/suiboku/scripts/demo.sh'
  check '/proc, /sys, /dev, /dev/pts and /dev/shm are mounted' "$root" \
    'for m in /proc /sys /dev /dev/pts /dev/shm; do grep -q " $m " /proc/mounts || exit 1; done'
  check 'a pseudo-terminal opens (script(1))' "$root" 'script -qec "tty" /dev/null | grep "^/dev/pts/"'
  check '/dev/shm is writable' "$root" 'echo x >/dev/shm/fresh_root && rm /dev/shm/fresh_root'
  check 'apt-get update reaches the archive' "$root" 'apt-get update'
}

# --- main -------------------------------------------------------------------------------------

say "repository $repo, output $out, cache $cache"
if [[ $refresh -eq 1 || ! -s $tarball ]]; then
  make_cache
else
  say "minbase root from the cache: $tarball ($(date -r "$tarball" '+%F %T'))"
fi
deb=
case $stage in
  root) stage_root ;;
  readme) stage_readme ;;
  package) stage_package ;;
  all)
    stage_readme
    stage_package
    ;;
esac
say "all $stage checks passed"
