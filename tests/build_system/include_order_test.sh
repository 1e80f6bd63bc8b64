#!/usr/bin/env bash
# The module's private folders include one another in one direction only: each includes only
# the folders listed after it in engine/komorebi/src/README.md (module, frame, methods,
# passes, casters, plan), so the README's order is the include order. Lists every include
# that reaches a folder listed before its own, and fails if there is one.
set -u
src="$1/engine/komorebi/src"
order=(module frame methods passes casters plan)
bad=0
for ((i = 0; i < ${#order[@]}; ++i)); do
  for ((j = 0; j < i; ++j)); do
    if hits=$(grep -n "^#include \"${order[j]}/" "$src/${order[i]}"/*.cpp "$src/${order[i]}"/*.hpp 2>/dev/null); then
      echo "FAIL: ${order[i]}/ reaches up into ${order[j]}/:"
      echo "$hits"
      bad=1
    fi
  done
done
for dir in "$src"/*/; do
  name=$(basename "$dir")
  if [[ ! " ${order[*]} " == *" $name "* ]]; then echo "FAIL: $name/ is in no place of the order"; bad=1; fi
done
[ $bad = 0 ] && echo "ok: ${order[*]}"
exit $bad
