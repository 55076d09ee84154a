#!/bin/sh
# A number that is not one: the last value of line 10 of the output replaced by "1.2abc".
. "${0%/*}/common.sh"
play_back
sed -i '10s/ [^ ]*$/ 1.2abc/' "$damaged_file"
