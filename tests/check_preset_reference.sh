#!/bin/sh
# The key tables of docs/presets.md are the output of
# `playground --print-preset-reference`: this fails, with the difference, when
# they are not (scripts/update_preset_reference.sh rewrites them).
set -eu
bin=$1
doc=$2
ref=$(mktemp)
inside=$(mktemp)
trap 'rm -f "$ref" "$inside"' EXIT
"$bin" --print-preset-reference > "$ref"
awk '/^<!-- END preset-reference -->$/ { on = 0 } on { print } /^<!-- BEGIN preset-reference -->$/ { on = 1 }' "$doc" > "$inside"
if ! grep -q '^<!-- BEGIN preset-reference -->$' "$doc"; then
  echo "$doc: no <!-- BEGIN preset-reference --> marker"; exit 1
fi
if ! diff -u "$inside" "$ref"; then
  echo "docs/presets.md differs from playground --print-preset-reference: run scripts/update_preset_reference.sh"
  exit 1
fi
echo "docs/presets.md holds the reference ($(wc -l < "$ref") lines)"
