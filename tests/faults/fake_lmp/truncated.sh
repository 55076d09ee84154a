#!/bin/sh
# A run cut short: the correlation (profile, averages) file keeps the first half of its lines, so
# it ends inside a window (its header announcing more rows than follow) or blocks short.
. "${0%/*}/common.sh"
play_back
f=$damaged_file
head -n $(( $(wc -l < "$f") / 2 )) "$f" > cut.tmp && mv cut.tmp "$f"
