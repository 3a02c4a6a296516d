#!/bin/sh
# `ballast --version` prints "ballast <commit> (<build type>, <compiler>)" (app/main.cpp), the same
# commit that summary.json's "build" field holds. Reference: git itself, asked now about the same
# tree: `git describe --always --dirty --abbrev=12`, and for a tree with uncommitted changes
# "-<first 8 hex of the SHA-1 of git diff HEAD>" after it (tools/cmake/BuildInfo.cmake). A tree
# edited after the build fails here: the binary would name a source it was not built from.
# Usage: check_version.sh BALLAST SOURCE_DIR BUILD_TYPE
set -eu
ballast=$1 src=$2 type=$3
if commit=$(git -C "$src" describe --always --dirty --abbrev=12 2>/dev/null); then
  case "$commit" in
    *-dirty) commit="$commit-$(git -C "$src" diff HEAD | sha1sum | cut -c1-8)" ;;
  esac
else
  commit="unknown (not a git checkout)"
fi
line=$("$ballast" --version)
case "$line" in
  "ballast $commit ($type, "*")") echo "ballast --version: $line" ;;
  *) echo "ballast --version printed '$line'; expected 'ballast $commit ($type, <compiler>)'"; exit 1 ;;
esac
