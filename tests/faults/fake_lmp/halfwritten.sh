#!/bin/sh
# A write cut in the middle of a line: the last 7 bytes of the output missing.
. "${0%/*}/common.sh"
play_back
f=$damaged_file
head -c $(( $(wc -c < "$f") - 7 )) "$f" > cut.tmp && mv cut.tmp "$f"
