#!/usr/bin/env bash
# The German translation must cover every user-visible string (run `update_translations`
# after changing UI text, then translate the new entries).
set -euo pipefail
ts=$1
messages=$(grep -c "<message>" "$ts")
unfinished=$(grep -c 'type="unfinished"' "$ts" || true)
empty=$(grep -cE '<translation( [^>]*)?/>|<translation></translation>' "$ts" || true)
echo "$messages messages, $unfinished unfinished, $empty empty"
[ "$messages" -gt 150 ] && [ "$unfinished" -eq 0 ] && [ "$empty" -eq 0 ]
