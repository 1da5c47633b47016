# Shared setup of the hard cases: $1 salto, $2 compare_checkpoints, $3 source dir.
source "$(dirname "${BASH_SOURCE[0]}")/../integration/common.sh"
HARD=$SRC/cases/hard
CHECK="/usr/bin/python3 $SRC/tests/stability/check_summary.py"
# The integrity every hard case must keep (summary.json particles.audit).
# (A non-finite grain stops the run with exit 3.)
CLEAN=('particles.audit.checks > 0' 'particles.audit.max_depth_below_bed <= 1e-12')
