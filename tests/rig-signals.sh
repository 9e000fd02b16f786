#!/bin/sh
. "$top_srcdir/tests/lib/ptest.sh"
done_testing
