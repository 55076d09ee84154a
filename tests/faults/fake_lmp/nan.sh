#!/bin/sh
# A value that is not finite: the last value of line 10 of the output replaced by "-nan".
. "${0%/*}/common.sh"
play_back
sed -i '10s/ [^ ]*$/ -nan/' "$damaged_file"
