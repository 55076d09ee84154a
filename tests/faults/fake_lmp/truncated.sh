#!/bin/sh
# A run cut short: the correlation (profile, averages) file ends inside a window, its header
# announcing more rows than follow.
. "${0%/*}/common.sh"
play_back
f=$damaged_file
head -n 30 "$f" > cut.tmp && mv cut.tmp "$f"
