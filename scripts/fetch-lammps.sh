#!/usr/bin/env bash
# Fetch, verify and unpack the LAMMPS source this project builds on: Debian's `lammps`
# source package of the trixie suite, version 20250204+dfsg.1 (LAMMPS 4 Feb 2025).
#
# The tarball and the unpacked tree are cached outside the clone (EDEM_CACHE, default
# ~/.cache/edem-lammps), so a second clone reuses them. On success the path of the
# unpacked tree is the only thing printed on stdout; progress goes to stderr.
#
# The deb-src entry is derived from this machine's own apt sources and used through a
# private apt state inside the cache: the system's apt configuration is not changed.
set -euo pipefail

readonly VERSION=20250204+dfsg.1
readonly DEBIAN_REVISION=2
readonly TARBALL="lammps_${VERSION}.orig.tar.xz"
readonly SHA256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
readonly TREE_NAME=lammps-4Feb2025

cache=${EDEM_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/edem-lammps}
tree="$cache/$TREE_NAME"
marker="$tree/.edem-verified-$SHA256"

log() { printf 'fetch-lammps: %s\n' "$*" >&2; }

if [ -f "$marker" ]; then
  printf '%s\n' "$tree"
  exit 0
fi
mkdir -p "$cache"

checksum_ok() { [ -f "$1" ] && echo "$SHA256  $1" | sha256sum --check --status; }

# The first Debian mirror this machine's apt sources name (deb822 or one-line format).
debian_mirror() {
  local f uri
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    uri=$(awk 'tolower($1)=="uris:" && $2 ~ /debian\/?$/ {print $2; exit}' "$f")
    [ -n "$uri" ] && { printf '%s\n' "$uri"; return 0; }
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    uri=$(awk '$1=="deb" || $1=="deb-src" {for (i=2;i<=NF;i++) if ($i ~ /^[a-z]+:\/\// && $i ~ /debian\/?$/) {print $i; exit}}' "$f")
    [ -n "$uri" ] && { printf '%s\n' "$uri"; return 0; }
  done
  return 1
}

download_tarball() {
  local mirror apt_dir
  mirror=$(debian_mirror) || { log "no Debian mirror found in /etc/apt sources"; return 1; }
  apt_dir="$cache/apt"
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/archives/partial"
  cat > "$apt_dir/trixie-src.sources" <<SRC
Types: deb-src
URIs: $mirror
Suites: trixie
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  local apt_opts=(-o "Dir::Etc::SourceList=$apt_dir/trixie-src.sources"
                  -o "Dir::Etc::SourceParts=-"
                  -o "Dir::State::Lists=$apt_dir/lists"
                  -o "Dir::Cache=$apt_dir"
                  -o "APT::Sandbox::User=root")
  log "reading the trixie source index from $mirror"
  apt-get "${apt_opts[@]}" -qq update >&2
  log "downloading $TARBALL"
  # The mirror may lack this version's .dsc ("404 Not Found" above is then expected): apt-get
  # exits non-zero after the orig tarball arrived. The checksum decides, not apt's status.
  (cd "$cache" && apt-get "${apt_opts[@]}" -qq source --download-only \
      "lammps=${VERSION}-${DEBIAN_REVISION}" >&2) || true
}

if ! checksum_ok "$cache/$TARBALL"; then
  rm -f "$cache/$TARBALL"
  download_tarball
  if ! checksum_ok "$cache/$TARBALL"; then
    log "ERROR: $TARBALL missing or its sha256 is not $SHA256"
    exit 1
  fi
fi
log "sha256 verified; unpacking into $cache"
rm -rf "$tree" "$cache/unpack.tmp"
mkdir -p "$cache/unpack.tmp"
tar -xf "$cache/$TARBALL" -C "$cache/unpack.tmp"
mv "$cache/unpack.tmp/$TREE_NAME" "$tree"
rmdir "$cache/unpack.tmp"
touch "$marker"
printf '%s\n' "$tree"
