# Source this file (bash) to work in the SZN-MPC workspace:   source env.sh
#
# It activates .venv (made by `make setup`), puts the ROS 2 Jazzy wheels and this
# workspace's install/ on the ament, CMake, library and Python paths, selects Fast DDS,
# keeps DDS discovery on this machine unless you already chose otherwise, and puts the
# `szn` command on PATH. Re-sourcing is harmless.

_szn_root="$(cd "$(dirname "${BASH_SOURCE[0]:-$0}")" && pwd)"

if [ ! -x "$_szn_root/.venv/bin/python" ]; then
    echo "env.sh: $_szn_root/.venv does not exist yet: run \`make setup\` first" >&2
    unset _szn_root
    return 1 2>/dev/null || exit 1
fi

# Prepend $2 to the colon-separated variable named $1 unless it is already there.
_szn_prepend() {
    case ":${!1:-}:" in
        *":$2:"*) ;;
        *) export "$1=$2${!1:+:${!1}}" ;;
    esac
}

# shellcheck disable=SC1091
source "$_szn_root/.venv/bin/activate"
export SZN_WORKSPACE="$_szn_root"

# The ROS wheels install an ament prefix into the venv itself.
_szn_prepend AMENT_PREFIX_PATH "$VIRTUAL_ENV"
_szn_prepend CMAKE_PREFIX_PATH "$VIRTUAL_ENV"
# The wheels' shared libraries: what ros_wheels_bootstrapper would otherwise compute by
# re-executing every Python process, done once here.
for _szn_libs in "$VIRTUAL_ENV/lib" "$VIRTUAL_ENV"/lib/python3.*/site-packages/ros_*.libs; do
    [ -d "$_szn_libs" ] && _szn_prepend LD_LIBRARY_PATH "$_szn_libs"
done
export _ROS_WHEELS_BOOTSTRAP_COMPLETE=1

export ROS_VERSION=2
export ROS_PYTHON_VERSION=3
export ROS_DISTRO=jazzy
export RMW_IMPLEMENTATION="${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}"
# Tests and demos must never talk to other machines unless the user asks
# (export ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET before sourcing for a multi-host setup).
export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"

# This workspace's packages, once built.
if [ -f "$_szn_root/install/local_setup.bash" ]; then
    # colcon's scripts read unset variables: relax `set -u` while sourcing them.
    case $- in *u*) _szn_nounset=1; set +u ;; *) _szn_nounset= ;; esac
    # shellcheck disable=SC1091
    COLCON_CURRENT_PREFIX="$_szn_root/install" source "$_szn_root/install/local_setup.bash"
    [ -n "$_szn_nounset" ] && set -u
    unset _szn_nounset
fi
_szn_prepend PATH "$_szn_root/install/szn_cli/lib/szn_cli"

unset _szn_root _szn_libs
unset -f _szn_prepend
