#!/usr/bin/env bash
# Build the Claude Desktop extension (.mcpb) from this repository, with the pinned official
# bundler: stage the manifest, the icon and the Python project (a `uv` bundle: Claude
# Desktop's uv installs the default dependencies; no vehicle extras, so no cflib (GPL-3)
# or pymavlink (LGPL-3) in it), validate the manifest, pack.
#   mcpb/build.sh [OUT_DIR]      (default dist/; needs Node 20+ and npx)
set -euo pipefail
cd "$(dirname "$0")/.."
MCPB="${MCPB:-npx --yes @anthropic-ai/mcpb@2.1.2}"
out="${1:-dist}"
version="$(sed -n 's/^version = "\(.*\)"/\1/p' pyproject.toml)"
stage="$(mktemp -d)"
trap 'rm -rf "$stage"' EXIT

cp mcpb/manifest.json "$stage/manifest.json"
cp stl_preflight/server/icon.png "$stage/icon.png"
cp pyproject.toml README.md "$stage/"
git ls-files stl_preflight | while read -r f; do
    mkdir -p "$stage/$(dirname "$f")"
    cp "$f" "$stage/$f"
done

$MCPB validate "$stage/manifest.json"
mkdir -p "$out"
$MCPB pack "$stage" "$out/stl-preflight-$version.mcpb"
