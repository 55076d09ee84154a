#!/bin/sh
# A row with a column too few (the last number of line 10 of the output removed).
. "${0%/*}/common.sh"
play_back
sed -i '10s/ [^ ]*$//' "$damaged_file"
